//! Independent pieces of work spread over the machine's cores.
//!
//! The primes of a multimodular computation and the exact solves at the nodes of an
//! interpolation are independent of one another; this is the one place that splits such work
//! into contiguous chunks, one thread each, and puts the results back in order.

/// `(0..n).map(f)`, the range cut into one contiguous chunk per core (serially below `min_len`
/// items, where threads cost more than they save). The results are in index order.
pub fn map_indices<T: Send>(n: usize, min_len: usize, f: impl Fn(usize) -> T + Sync) -> Vec<T> {
    let threads = std::thread::available_parallelism().map_or(1, |t| t.get());
    if n < min_len.max(2) || threads <= 1 {
        return (0..n).map(f).collect();
    }
    let chunk = n.div_ceil(threads);
    let f = &f;
    std::thread::scope(|s| {
        let handles: Vec<_> = (0..n)
            .step_by(chunk)
            .map(|start| {
                s.spawn(move || (start..(start + chunk).min(n)).map(f).collect::<Vec<_>>())
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("a worker thread panicked"))
            .collect()
    })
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
