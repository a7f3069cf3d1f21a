//! The journal bearing: exact closed forms, the exact double series, and the spectral solve
//! from moderate eccentricity to near contact.
//!
//! `cargo bench --bench journal` (and `--features gmp`).

use asym::numeric::journal::{solve, JournalParams};
use asym::perturb::journal::{JournalBearing, SmallEccentricitySeries};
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
