//! First-order lift and torque of the degenerate contacts for every n = 1..50 together, and the
//! higher orders L₂, L₃, C₂ from the grid engine (adaptive to 1e-10) at n = 2, 4, 8.
//!
//! `cargo bench --bench degenerate` (and `--features gmp`).

use asym::numeric::degenerate::higher_orders_adaptive;
use asym::perturb::degenerate::DegenerateFirstOrder;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn all_n(c: &mut Criterion) {
    c.bench_function("degenerate/first_order_n_1_to_50", |b| {
        b.iter(|| {
            (1..=50)
                .map(|n| DegenerateFirstOrder::derive(n).expect("derive"))
                .collect::<Vec<_>>()
        })
    });
}

fn higher_orders(c: &mut Criterion) {
    for n in [2u32, 4, 8] {
        c.bench_function(&format!("degenerate/higher_orders_adaptive_n_{n}"), |b| {
            let contact = asym::contact::DegenerateContact::new(n as i64).unwrap();
            b.iter(|| higher_orders_adaptive(black_box(contact)))
        });
    }
}

criterion_group!(benches, all_n, higher_orders);
criterion_main!(benches);
