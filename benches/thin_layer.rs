//! Time to derive the thin-layer expansion through order K, for the backend this build uses.
//!
//! `cargo bench --bench thin_layer` (default, num-bigint) and
//! `cargo bench --bench thin_layer --features gmp` (GMP); compare the two reports.
//!
//! - `lift_through/K`: the lift, load and torque coefficients through η^K, exact, by the
//!   multimodular engine ([`ThinLayerLift`]); sampled by criterion up to K = 81.
//! - `series_through/K`: the whole exact series including every pressure term p_k(x)
//!   ([`ThinLayerSeries::derive`], multimodular: every coefficient rebuilt once by CRT);
//!   `series_exact_through/K`: the same series from the exact engine on big rationals
//!   ([`ThinLayerSeries::derive_exact`], the check); sampled up to K = 41.
//!
//! - `rotation_rate/K/{multimodular,rational}`: the torque-free spin ω*_k through η^K from the
//!   exact load moments (computed once, outside the timing), by the order-by-order torque
//!   balance run modulo primes and rebuilt by CRT, against the same balance in rationals.
//!
//! Larger orders take seconds to minutes, so each is timed over `ASYM_BENCH_RUNS` single runs
//! (default 1) and reported with the peak resident memory of the process so far:
//! `ASYM_BENCH_LIFT` (default `81,101,150`) and `ASYM_BENCH_SERIES` (default `81,101`) list them;
//! at each series order both engines run and must agree term by term, every p_k included.

use asym::exact::Integer;
use asym::perturb::{ThinLayerLift, ThinLayerSeries};
use criterion::{criterion_group, BenchmarkId, Criterion};
use std::time::{Duration, Instant};

fn small_orders(c: &mut Criterion) {
    let mut g = c.benchmark_group(format!("thin_layer/{}", Integer::backend_name()));
    g.sample_size(10);
    g.warm_up_time(Duration::from_millis(500));
    for k in [11usize, 21, 41, 81] {
        g.bench_with_input(BenchmarkId::new("lift_through", k), &k, |b, &k| {
            b.iter(|| ThinLayerLift::derive(k, |_, _| {}).expect("derive"))
        });
    }
    for k in [11usize, 21, 41] {
        g.bench_with_input(BenchmarkId::new("series_through", k), &k, |b, &k| {
            b.iter(|| ThinLayerSeries::derive(k, |_, _| {}).expect("derive"))
        });
        g.bench_with_input(BenchmarkId::new("series_exact_through", k), &k, |b, &k| {
            b.iter(|| ThinLayerSeries::derive_exact(k, false, |_| {}).expect("derive"))
        });
    }
    g.finish();
}

fn free_rotation(c: &mut Criterion) {
    let mut g = c.benchmark_group(format!("thin_layer/{}", Integer::backend_name()));
    g.sample_size(10);
    g.warm_up_time(Duration::from_millis(500));
    for k in [41usize, 81] {
        let moments = ThinLayerLift::derive_with(k, true, |_, _| {})
            .expect("derive")
            .load_moments()
            .expect("moments");
        g.bench_with_input(
            BenchmarkId::new(format!("rotation_rate/{k}"), "multimodular"),
            &moments,
            |b, m| b.iter(|| m.rotation_rate().expect("balance")),
        );
        g.bench_with_input(
            BenchmarkId::new(format!("rotation_rate/{k}"), "rational"),
            &moments,
            |b, m| b.iter(|| m.rotation_rate_direct().expect("balance")),
        );
    }
    g.finish();
}

/// Peak resident set size of this process, from /proc (Linux).
fn peak_rss_mib() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}

/// Orders listed in the environment variable `var` (comma-separated), or `default`.
fn orders_from(var: &str, default: &[usize]) -> Vec<usize> {
    std::env::var(var)
        .ok()
        .map(|s| s.split(',').filter_map(|k| k.trim().parse().ok()).collect())
        .unwrap_or_else(|| default.to_vec())
}

/// Best of `runs` single runs of `derive`, printed with the peak memory so far; returns the
/// last result.
fn time_single_runs<T>(what: &str, k: usize, runs: usize, derive: impl Fn(usize) -> T) -> T {
    let mut best = f64::INFINITY;
    let mut last = None;
    for _ in 0..runs.max(1) {
        let t = Instant::now();
        last = Some(std::hint::black_box(derive(k)));
        best = best.min(t.elapsed().as_secs_f64());
    }
    println!(
        "thin_layer/{}/{what}/{k}: best of {runs} run(s) {best:.2} s, peak RSS so far {:.0} MiB",
        Integer::backend_name(),
        peak_rss_mib().unwrap_or(f64::NAN)
    );
    last.expect("at least one run")
}

fn large_orders() {
    let runs: usize = std::env::var("ASYM_BENCH_RUNS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    // The lift first: its memory is small, so the peak it reports is its own.
    let mut lifts = Vec::new();
    for k in orders_from("ASYM_BENCH_LIFT", &[81, 101, 150]) {
        lifts.push(time_single_runs("lift_through", k, runs, |k| {
            ThinLayerLift::derive(k, |_, _| {}).expect("derive")
        }));
    }
    for k in orders_from("ASYM_BENCH_SERIES", &[81, 101]) {
        let series = time_single_runs("series_through", k, runs, |k| {
            ThinLayerSeries::derive(k, |_, _| {}).expect("derive")
        });
        let exact = time_single_runs("series_exact_through", k, runs, |k| {
            ThinLayerSeries::derive_exact(k, false, |_| {}).expect("derive")
        });
        // The value-domain engine and the exact engine share no arithmetic beyond the
        // integer type; the tests compare them through order 41, this at the large orders.
        assert_eq!(series.pressure, exact.pressure, "p_k through {k}");
        assert_eq!(series.flux_constant, exact.flux_constant);
        assert_eq!(series.lift_over_pi, exact.lift_over_pi);
        assert_eq!(series.torque_over_pi, exact.torque_over_pi);
        println!("  series_through/{k} equals series_exact_through/{k} term by term, every p_k");
        // The two engines share no arithmetic beyond the integer type: where both ran, their
        // coefficients must be identical (the tests check this only through order 41).
        for l in lifts.iter().filter(|l| l.lift_over_pi.len() <= k + 1) {
            let n = l.lift_over_pi.len();
            assert_eq!(
                l.lift_over_pi,
                series.lift_over_pi[..n],
                "lift through {}",
                n - 1
            );
            assert_eq!(l.flux_constant, series.flux_constant[..n]);
            assert_eq!(l.torque_over_pi, series.torque_over_pi[..n]);
            println!(
                "  lift_through/{} equals series_through/{k} term by term",
                n - 1
            );
        }
    }
}

criterion_group!(benches, small_orders, free_rotation);

fn main() {
    benches();
    criterion::Criterion::default()
        .configure_from_args()
        .final_summary();
    // `cargo test --benches` runs this binary in test mode: keep that quick.
    if !std::env::args().any(|a| a == "--bench") {
        return;
    }
    large_orders();
}
