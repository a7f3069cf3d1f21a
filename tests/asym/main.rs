//! Integration tests: one binary, one module per topic.

mod bonded_layer;
mod cli;
mod degenerate;
mod derivations;
mod exact;
mod extremes_journal;
mod extremes_kernels;
mod extremes_solver;
mod forces;
mod forces_journal;
mod forces_kernels;
mod forces_nonlinear;
mod gap_function;
mod grid_series;
mod independent;
mod journal;
mod json_contract;
mod katex;
mod kernels;
mod latex_documents;
mod modular_lift;
mod nonlinear;
mod output_files;
mod recursion;
mod reproduce;
mod results_json;
mod scenes;
mod snapshots;
mod sphere;
mod thin_layer;
mod tour;
mod viscoelastic;

/// Snapshots live in the top-level `snapshots/` folder, named without the module prefix.
#[macro_export]
macro_rules! in_snapshots {
    ($body:block) => {
        insta::with_settings!({
            snapshot_path => concat!(env!("CARGO_MANIFEST_DIR"), "/snapshots"),
            prepend_module_to_snapshot => false,
        }, $body)
    };
}

/// Runs the `asym` binary with `args`, capturing its output (for the CLI tests of every
/// topic).
pub fn asym(args: &[&str]) -> std::process::Output {
    std::process::Command::new(insta_cmd::get_cargo_bin("asym"))
        .args(args)
        .output()
        .unwrap()
}

/// Runs the `asym` binary with `args` and asserts that it succeeded (exit 0).
pub fn asym_ok(args: &[&str]) -> std::process::Output {
    let out = asym(args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Runs the `asym` binary with `args` and asserts that it refused them as bad input: exit 2,
/// a message on stderr containing `says`, and no panic.
pub fn asym_refuses(args: &[&str], says: &str) {
    let out = asym(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(err.contains(says), "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
}

/// Runs the `asym` binary with `args`, asserts that it succeeded, and parses its standard
/// output as JSON (for the JSON contract tests of every topic).
pub fn asym_json(args: &[&str]) -> serde_json::Value {
    serde_json::from_slice(&asym_ok(args).stdout).unwrap()
}

/// Trapezoid rule in $\theta$ for $\int_{\mathbb{R}} f\,dx$ with $x = \tan\theta$.
///
/// For the rational functions of this crate, $f(\tan\theta)\sec^2\theta$ is a smooth periodic
/// trigonometric polynomial, so the rule is exact up to rounding once $n$ exceeds its degree:
/// an independent check of the exact Beta-function integrals.
pub fn quadrature(f: impl Fn(f64) -> f64, n: usize) -> f64 {
    let h = std::f64::consts::PI / n as f64;
    (0..n)
        .map(|i| {
            let th = -std::f64::consts::FRAC_PI_2 + (i as f64 + 0.5) * h;
            let c = th.cos();
            f(th.tan()) / (c * c)
        })
        .sum::<f64>()
        * h
}

/// The proptest configuration of the extremes suites: `PROPTEST_CASES` cases, or `default`.
pub fn proptest_config(default: u32) -> proptest::prelude::ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default);
    proptest::prelude::ProptestConfig {
        cases,
        ..proptest::prelude::ProptestConfig::default()
    }
}

/// `exp(u)` for `u` uniform on `[ln lo, ln hi]`, clamped into `[lo, hi]`.
pub fn log_uniform(lo: f64, hi: f64) -> impl proptest::prelude::Strategy<Value = f64> {
    use proptest::prelude::Strategy;
    (lo.ln()..=hi.ln()).prop_map(move |u| u.exp().clamp(lo, hi))
}

/// A snapshot of `asym args` as the user reads it, with the digits beyond the sixth and the
/// exponents of error bars masked (they move with the platform's rounding, not the result).
pub fn masked_snapshot(name: &str, args: &[&str]) {
    let mut c = std::process::Command::new(insta_cmd::get_cargo_bin("asym"));
    c.args(args);
    insta::with_settings!({
        snapshot_path => concat!(env!("CARGO_MANIFEST_DIR"), "/snapshots"),
        prepend_module_to_snapshot => false,
        filters => vec![
            (r"(\d\.\d{6})\d+", "$1…"),
            (r"(\d\.\d)e-\d+", "${1}e-…"),
            (r"\\times10\^\{-\d+\}", "\\times10^{-…}"),
        ],
    }, {
        insta_cmd::assert_cmd_snapshot!(name, c);
    });
}

/// Panel edges for a memory integral $\int_x^{\rm end} e^{-(s-x)/\tau} f(s)\,ds$ whose `f` has
/// poles at $s = \pm i$: doubling away from $s = x$ (first step $\min(\tau, 1)/8$, the
/// exponential's scale) and away from $s = 0$ (the poles), sorted, with 0 itself when inside.
pub fn memory_edges(x: f64, end: f64, tau: f64) -> Vec<f64> {
    let mut edges = vec![x, end];
    let mut d = tau.min(1.0) / 8.0;
    while x + d < end {
        edges.push(x + d);
        d *= 2.0;
    }
    for sign in [-1.0, 1.0] {
        let mut d = 0.125;
        while d < end.abs() + 1.0 {
            let s = sign * d;
            if s > x && s < end {
                edges.push(s);
            }
            d *= 2.0;
        }
    }
    if x < 0.0 && end > 0.0 {
        edges.push(0.0);
    }
    edges.sort_by(f64::total_cmp);
    edges.dedup();
    edges
}
