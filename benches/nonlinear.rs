//! Cost of the full nonlinear solver: one refined solve from a cold start at η = 0.1, 1, 10,
//! 100, 1000 (relative lift error 1e-10, estimated by the grid ladder); one point of a sweep with
//! continuation from its neighbour; and the maximum of the lift to ten digits.
//!
//! `cargo bench --bench nonlinear -- --warm-up-time 1 --measurement-time 3`

use asym::numeric::nonlinear::{
    maximize_lift, solve_refined, solve_refined_from, MaximumParams, RefinedParams,
};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use std::time::Duration;

fn cold_solves(c: &mut Criterion) {
    let mut g = c.benchmark_group("nonlinear/solve_cold_1e-10");
    g.sample_size(20);
    g.warm_up_time(Duration::from_millis(500));
    let p = RefinedParams::default();
    for eta in [0.1, 1.0, 10.0, 100.0, 1000.0] {
        g.bench_with_input(BenchmarkId::from_parameter(eta), &eta, |b, &eta| {
            b.iter(|| solve_refined(eta, &p).expect("solve"))
        });
    }
    g.finish();
}

fn sweep_point(c: &mut Criterion) {
    // A 25-point log sweep over 0.01..10 steps η by a factor 1.33 between points.
    let mut g = c.benchmark_group("nonlinear/sweep_point");
    g.sample_size(20);
    g.warm_up_time(Duration::from_millis(500));
    let p = RefinedParams::default();
    for eta in [0.1, 1.0, 10.0] {
        let previous = solve_refined(eta / 1.33, &p).expect("solve");
        g.bench_with_input(BenchmarkId::from_parameter(eta), &eta, |b, &eta| {
            b.iter(|| solve_refined_from(eta, &p, &previous).expect("solve"))
        });
    }
    g.finish();
}

fn maximum(c: &mut Criterion) {
    let mut g = c.benchmark_group("nonlinear/maximum");
    g.sample_size(10);
    g.warm_up_time(Duration::from_millis(500));
    let p = MaximumParams::default();
    g.bench_function("eta_max_ten_digits", |b| {
        b.iter(|| maximize_lift(1.0, 4.0, &p).expect("maximum"))
    });
    // From a sweep's bracket, as `asym sweep` calls it.
    g.bench_function("eta_max_from_sweep_bracket", |b| {
        b.iter(|| maximize_lift(1.78, 3.16, &p).expect("maximum"))
    });
    g.finish();
}

criterion_group!(benches, cold_solves, sweep_point, maximum);
criterion_main!(benches);
