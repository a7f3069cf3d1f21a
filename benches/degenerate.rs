//! First-order lift and torque of the degenerate contacts for every n = 1..50 together.
//!
//! `cargo bench --bench degenerate` (and `--features gmp`).

use asym::perturb::degenerate::DegenerateFirstOrder;
use criterion::{criterion_group, criterion_main, Criterion};

fn all_n(c: &mut Criterion) {
    c.bench_function("degenerate/first_order_n_1_to_50", |b| {
        b.iter(|| {
            (1..=50)
                .map(|n| DegenerateFirstOrder::derive(n).expect("derive"))
                .collect::<Vec<_>>()
        })
    });
}

criterion_group!(benches, all_n);
criterion_main!(benches);
