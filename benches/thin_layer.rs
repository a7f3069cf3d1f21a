//! Time to derive the thin-layer series through order K, for the backend this build uses.
//!
//! `cargo bench --bench thin_layer` (default, num-bigint) and
//! `cargo bench --bench thin_layer --features gmp` (GMP); compare the two reports.
//! Orders up to 41 are sampled by criterion; orders 81 and 101 take seconds to minutes, so
//! each is timed over `ASYM_BENCH_RUNS` single runs (default 1) and reported with the peak
//! resident memory of the process.

use asym::exact::Integer;
use asym::perturb::ThinLayerSeries;
use criterion::{criterion_group, BenchmarkId, Criterion};
use std::time::{Duration, Instant};

fn small_orders(c: &mut Criterion) {
    let mut g = c.benchmark_group(format!("thin_layer/{}", Integer::backend_name()));
    g.sample_size(10);
    g.warm_up_time(Duration::from_millis(500));
    for k in [11usize, 21, 41] {
        g.bench_with_input(BenchmarkId::new("lift_through", k), &k, |b, &k| {
            b.iter(|| ThinLayerSeries::derive(k, |_| {}).expect("derive"))
        });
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

fn large_orders() {
    let runs: usize = std::env::var("ASYM_BENCH_RUNS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    let orders: Vec<usize> = std::env::var("ASYM_BENCH_LARGE")
        .ok()
        .map(|s| s.split(',').filter_map(|k| k.trim().parse().ok()).collect())
        .unwrap_or_else(|| vec![81, 101]);
    for k in orders {
        let mut best = f64::INFINITY;
        for _ in 0..runs {
            let t = Instant::now();
            let s = ThinLayerSeries::derive(k, |_| {}).expect("derive");
            best = best.min(t.elapsed().as_secs_f64());
            std::hint::black_box(s);
        }
        println!(
            "thin_layer/{}/lift_through/{k}: best of {runs} run(s) {best:.2} s, peak RSS {:.0} MiB",
            Integer::backend_name(),
            peak_rss_mib().unwrap_or(f64::NAN)
        );
    }
}

criterion_group!(benches, small_orders);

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
