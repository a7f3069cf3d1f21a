//! Independent pieces of work spread over the machine's cores.
//!
//! The primes of a multimodular computation, the coefficients of a reconstruction, the exact
//! solves at the nodes of an interpolation and the formulas of a report are independent of
//! one another; this is the one place that spreads such work over threads and puts the
//! results back in order. The items are handed out one at a time from a shared counter, so
//! that items of very different cost (the formula of p₈₁ against that of p₁) still keep every
//! core busy.

use std::sync::atomic::{AtomicUsize, Ordering};

/// `(0..n).map(f)` over the cores (serially below `min_len` items, where threads cost more
/// than they save). The results are in index order.
pub fn map_indices<T: Send>(n: usize, min_len: usize, f: impl Fn(usize) -> T + Sync) -> Vec<T> {
    let threads = std::thread::available_parallelism()
        .map_or(1, |t| t.get())
        .min(n);
    if n < min_len.max(2) || threads <= 1 {
        return (0..n).map(f).collect();
    }
    let next = AtomicUsize::new(0);
    let (f, next) = (&f, &next);
    let done: Vec<Vec<(usize, T)>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|_| {
                s.spawn(move || {
                    let mut mine = Vec::new();
                    loop {
                        let i = next.fetch_add(1, Ordering::Relaxed);
                        if i >= n {
                            break mine;
                        }
                        mine.push((i, f(i)));
                    }
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a worker thread panicked"))
            .collect()
    });
    let mut slots: Vec<Option<T>> = (0..n).map(|_| None).collect();
    for (i, t) in done.into_iter().flatten() {
        slots[i] = Some(t);
    }
    slots
        .into_iter()
        .map(|t| t.expect("every index was computed"))
        .collect()
}

/// `items.iter().map(f)` over the cores, as [`map_indices`].
pub fn map<I: Sync, T: Send>(items: &[I], f: impl Fn(&I) -> T + Sync) -> Vec<T> {
    map_indices(items.len(), 2, |i| f(&items[i]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_come_back_in_order_for_every_length() {
        for n in 0..40 {
            let v = map_indices(n, 4, |i| i * i);
            assert_eq!(v, (0..n).map(|i| i * i).collect::<Vec<_>>());
        }
        assert_eq!(map(&[3, 1, 2], |x| x + 1), vec![4, 2, 3]);
    }
}
