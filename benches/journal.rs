//! The journal bearing: exact closed forms, the exact double series, and the spectral solve
//! from moderate eccentricity to near contact.
//!
//! `cargo bench --bench journal` (and `--features gmp`).

use asym::exact::Rational;
use asym::numeric::journal::{solve, JournalParams};
use asym::perturb::journal::{
    HigherOrders, JournalBearing, RationalPoint, SmallEccentricitySeries,
};
use criterion::{criterion_group, criterion_main, Criterion};

fn exact(c: &mut Criterion) {
    c.bench_function("journal/closed_forms", |b| {
        b.iter(|| JournalBearing::derive().expect("derive"))
    });
    c.bench_function("journal/eccentricity_series_eps24_eta1", |b| {
        b.iter(|| SmallEccentricitySeries::derive(24, 1))
    });
    c.bench_function("journal/eccentricity_series_eps11_eta3", |b| {
        b.iter(|| SmallEccentricitySeries::derive(11, 3))
    });
    c.bench_function("journal/sommerfeld_rational_point_orders_0_to_3", |b| {
        b.iter(|| RationalPoint::derive(&Rational::ratio(9, 10), 3))
    });
    let mut slow = c.benchmark_group("journal_slow");
    slow.sample_size(10);
    slow.bench_function("higher_order_closed_forms", |b| {
        b.iter(|| HigherOrders::derive().expect("reconstruct"))
    });
    slow.finish();
}

fn spectral(c: &mut Criterion) {
    for e in [0.3, 0.99, 0.999, 0.9999] {
        c.bench_function(&format!("journal/spectral_orders_0_to_3_eps_{e}"), |b| {
            b.iter(|| solve(e, 0.0, &JournalParams::default()).expect("solve"))
        });
    }
}

criterion_group!(benches, exact, spectral);
criterion_main!(benches);
