//! The nonlinear solver at the extremes of its declared domain (issue 12, items 1, 6, 9, 10,
//! 13, 14): softness η log-uniform over [5e-324, 1e4] and the gap exponent n over 1..=12,
//! every result compared with an independent reference — the exact series at small η (the
//! thin layer's L₁…L₂₁, the degenerate contacts' exact L₁ with the numerical L₂, L₃), a solve
//! on a different map of the line at large η — asserting: finite; |truth − value| ≤ stated
//! error (+ the reference's own error); and `Ok` (exit 0) everywhere in the domain.
//!
//! Default 16 cases per property (large-η ones a quarter, degenerate an eighth: each costs up
//! to seconds);
//! `PROPTEST_CASES=N` overrides. `--nocapture` prints the worst ratio of true to stated error.

use asym::numeric::degenerate::higher_orders;
use asym::numeric::nonlinear::{
    solve_refined, solve_refined_from, Refined, RefinedParams, RefinedSolution, LINEAR_BELOW,
    MAX_NODES,
};
use asym::numeric::{Mapping, RigidGap};
use asym::perturb::degenerate::DegenerateFirstOrder;
use asym::perturb::ThinLayerSeries;
use proptest::prelude::*;
use std::f64::consts::PI;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::OnceLock;

use crate::asym;

/// The smallest positive f64 (subnormal), the lower edge of the declared domain.
const TINIEST: f64 = 5e-324;
/// The upper edge of the declared domain of η.
const ETA_MAX: f64 = 1e4;

fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn config(default: u32) -> ProptestConfig {
    ProptestConfig {
        cases: cases(default),
        ..ProptestConfig::default()
    }
}

/// Worst |truth − value| / stated error seen, per property (f64 bits).
static WORST: [AtomicU64; 4] = [
    AtomicU64::new(0),
    AtomicU64::new(0),
    AtomicU64::new(0),
    AtomicU64::new(0),
];

/// Asserts the estimate is finite and within its stated error of `truth` (itself known to
/// `truth_error`); returns and records the ratio of the true error to the stated one.
fn check(what: &str, slot: usize, r: &Refined, truth: f64, truth_error: f64) -> f64 {
    assert!(
        r.value().is_finite() && r.error().is_finite() && r.error() >= 0.0,
        "{what}: not finite: {r:?}"
    );
    let off = (truth - r.value()).abs();
    assert!(
        off <= r.error() + truth_error,
        "{what}: |truth − value| = {off:e} exceeds the stated error {:e} (+ reference {truth_error:e}); \
         value {:e}, truth {truth:e}",
        r.error(),
        r.value()
    );
    let ratio = if r.error() > 0.0 {
        off / r.error()
    } else {
        0.0
    };
    let prev = f64::from_bits(WORST[slot].load(Ordering::Relaxed));
    if ratio > prev {
        WORST[slot].store(ratio.to_bits(), Ordering::Relaxed);
        eprintln!("{what}: new worst ratio true/stated error {ratio:.3}");
    }
    ratio
}

fn params(gap: RigidGap) -> RefinedParams {
    RefinedParams {
        rigid_gap: gap,
        ..RefinedParams::default()
    }
}

/// The thin layer's exact lift coefficients L_k (k ≤ 21) as f64.
fn thin_layer_series() -> &'static Vec<f64> {
    static S: OnceLock<Vec<f64>> = OnceLock::new();
    S.get_or_init(|| {
        ThinLayerSeries::derive(21, |_, _| {})
            .unwrap()
            .lift_over_pi
            .iter()
            .map(|l| l.to_f64() * PI)
            .collect()
    })
}

/// L(η) by the exact series through η²¹ and an estimate of its error: the last term kept
/// (the terms fall by (η/0.299)² per order, ≤ 0.03 at η ≤ 0.05) plus rounding.
fn series_reference(eta: f64) -> (f64, f64) {
    let l = thin_layer_series();
    // L/η = Σ L_k η^{k−1}: no subnormal products until the final multiplication.
    let over_eta: f64 = l
        .iter()
        .enumerate()
        .skip(1)
        .map(|(k, c)| c * eta.powi(k as i32 - 1))
        .sum();
    let last = (l[21] * eta.powi(20)).abs() * 2.0;
    let value = over_eta * eta;
    (
        value,
        (last + 4.0 * f64::EPSILON * over_eta.abs()) * eta + f64::from_bits(1),
    )
}

/// A different map of the line for an independent discretisation of the same problem.
fn other_map(gap: RigidGap, eta: f64) -> Mapping {
    let m = Mapping::for_softness(gap, eta);
    Mapping {
        scale: 1.25 * m.scale,
        shift: 0.8 * m.shift - 0.05,
    }
}

/// The solution on another map (tolerance 1e-11): the reference at large η.
fn other_map_solve(gap: RigidGap, eta: f64) -> RefinedSolution {
    solve_refined(
        eta,
        &RefinedParams {
            relative_tolerance: 1e-11,
            mapping: Some(other_map(gap, eta)),
            ..params(gap)
        },
    )
    .unwrap_or_else(|e| panic!("reference at n = {}, η = {eta:e}: {e}", gap.exponent()))
}

/// The degenerate contact's L₁ (exact), L₂ and L₃ (numerical, with their errors).
fn degenerate_coefficients(n: u32) -> (f64, f64, f64, f64) {
    let first = DegenerateFirstOrder::derive(n as i64).unwrap();
    let l1: f64 = first.lift[1].iter().map(|c| c.to_f64()).sum();
    let h = higher_orders(
        asym::contact::DegenerateContact::new(n as i64).unwrap(),
        128,
    );
    (
        l1,
        h.lift2.value(),
        h.lift3.value(),
        h.lift2.error() + h.lift3.error(),
    )
}

fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.log10()..=hi.log10()).prop_map(|u| 10f64.powf(u).max(TINIEST))
}

fn thin_layer_small(eta: f64) {
    let s = solve_refined(eta, &params(RigidGap::PARABOLIC))
        .unwrap_or_else(|e| panic!("η = {eta:e}: {e}"));
    let (truth, err) = series_reference(eta);
    check(&format!("thin layer, η = {eta:e}"), 0, &s.lift, truth, err);
    // The next point of a sweep, warm-started from this one (the path `sweep` takes).
    let next = (1.7 * eta).min(0.05);
    let t = solve_refined_from(next, &params(RigidGap::PARABOLIC), &s)
        .unwrap_or_else(|e| panic!("η = {next:e} from {eta:e}: {e}"));
    let (truth, err) = series_reference(next);
    check(
        &format!("thin layer, η = {next:e} from {eta:e}"),
        0,
        &t.lift,
        truth,
        err,
    );
}

fn thin_layer_large(eta: f64) {
    let gap = RigidGap::PARABOLIC;
    let s = solve_refined(eta, &params(gap)).unwrap_or_else(|e| panic!("η = {eta:e}: {e}"));
    let r = other_map_solve(gap, eta);
    check(
        &format!("thin layer, η = {eta:e}"),
        1,
        &s.lift,
        r.lift.value(),
        r.lift.error(),
    );
    secondary(&format!("thin layer, η = {eta:e}"), &s, &r);
}

/// The load constant and the minimum gap against the other map's solution.
fn secondary(what: &str, s: &RefinedSolution, r: &RefinedSolution) {
    for (name, a, b) in [
        ("C", &s.load_constant, &r.load_constant),
        ("h_min", &s.minimum_gap, &r.minimum_gap),
    ] {
        let off = (a.value() - b.value()).abs();
        assert!(
            a.value().is_finite() && off <= a.error() + b.error(),
            "{what}: {name} = {:e} ± {:e}, other map {:e} ± {:e}",
            a.value(),
            a.error(),
            b.value(),
            b.error()
        );
    }
}

fn degenerate_small(n: u32, eta: f64) {
    let gap = RigidGap::degenerate(n).unwrap();
    let s =
        solve_refined(eta, &params(gap)).unwrap_or_else(|e| panic!("n = {n}, η = {eta:e}: {e}"));
    let (l1, l2, l3, e23) = degenerate_coefficients(n);
    // L/η = L₁ + L₂η + L₃η², the rest O(η³) (η ≤ 1e-7: below 1e-21 relative).
    let over_eta = l1 + l2 * eta + l3 * eta * eta;
    let truth = over_eta * eta;
    let err = (e23 * eta + 1e3 * eta.powi(3) + 4.0 * f64::EPSILON * l1) * eta + f64::from_bits(1);
    check(
        &format!("degenerate n = {n}, η = {eta:e}"),
        2,
        &s.lift,
        truth,
        err,
    );
}

fn degenerate_large(n: u32, eta: f64) {
    let gap = RigidGap::degenerate(n).unwrap();
    let s =
        solve_refined(eta, &params(gap)).unwrap_or_else(|e| panic!("n = {n}, η = {eta:e}: {e}"));
    let r = other_map_solve(gap, eta);
    check(
        &format!("degenerate n = {n}, η = {eta:e}"),
        3,
        &s.lift,
        r.lift.value(),
        r.lift.error(),
    );
    secondary(&format!("degenerate n = {n}, η = {eta:e}"), &s, &r);
}

proptest! {
    #![proptest_config(config(16))]

    #[test]
    fn thin_layer_lift_is_right_to_its_stated_error_at_small_softness(
        eta in log_uniform(TINIEST, 0.05)
    ) {
        thin_layer_small(eta);
    }

    #[test]
    fn degenerate_lift_is_right_to_its_stated_error_at_small_softness(
        n in 2u32..=12, eta in log_uniform(TINIEST, 1e-7)
    ) {
        degenerate_small(n, eta);
    }
}

proptest! {
    // Each case is two full solves (up to ~0.1 s).
    #![proptest_config(config(16).with_cases_divided(4))]

    #[test]
    fn thin_layer_lift_is_right_to_its_stated_error_at_large_softness(
        eta in log_uniform(0.05, ETA_MAX)
    ) {
        thin_layer_large(eta);
    }
}

proptest! {
    // Each case is two full solves (up to a second or two each at n = 12, η = 1e4).
    #![proptest_config(config(16).with_cases_divided(8))]

    #[test]
    fn degenerate_lift_is_right_to_its_stated_error_at_large_softness(
        n in 1u32..=12, eta in log_uniform(1.0, ETA_MAX)
    ) {
        degenerate_large(n, eta);
    }
}

trait Divided {
    fn with_cases_divided(self, by: u32) -> Self;
}
impl Divided for ProptestConfig {
    /// A fraction of the cases, at least 2.
    fn with_cases_divided(mut self, by: u32) -> Self {
        self.cases = (self.cases / by).max(2);
        self
    }
}

#[test]
fn every_domain_edge_is_right_to_its_stated_error() {
    // The edges of η: the smallest subnormal, both sides of the switch to scaling, and 1e4
    // (the thin layer and the steepest contact, n = 12).
    let below = LINEAR_BELOW * (1.0 - f64::EPSILON);
    for eta in [TINIEST, 1e-320, 1e-300, below, LINEAR_BELOW, 0.05] {
        thin_layer_small(eta);
    }
    for eta in [TINIEST, below, LINEAR_BELOW, 1e-7] {
        degenerate_small(2, eta);
        degenerate_small(12, eta);
    }
    thin_layer_large(ETA_MAX);
    degenerate_large(12, ETA_MAX);
    // η = 0 is the rigid solution, exactly.
    let s = solve_refined(0.0, &params(RigidGap::PARABOLIC)).unwrap();
    assert_eq!((s.lift.value(), s.lift.error()), (0.0, 0.0));
}

// ---- Regression tests, one per defect of issue 12 owned here. ----

fn json(args: &[&str]) -> serde_json::Value {
    crate::asym_json(args)
}

/// The number `key` of a record's values or a table's row: a plain number, or an estimate's
/// value; `<key>_error` is the estimate's error.
fn f(v: &serde_json::Value, key: &str) -> f64 {
    let x = match key.strip_suffix("_error") {
        Some(base) => &v[base]["error"],
        None if v[key].is_object() => &v[key]["value"],
        None => &v[key],
    };
    x.as_f64()
        .unwrap_or_else(|| panic!("{key} is not a number in {v}"))
}

/// The result of `asym solve`, a record like every other.
fn solution(v: &serde_json::Value) -> &serde_json::Value {
    &v["records"]["solution"]["values"]
}

/// Item 1: the lift at tiny η was −1.99e-59 ± 1.2e-73 (η = 1e-60), and wrong by 5e-11 …
/// 1.3e-3 relative from 1e-35 to 1e-55.
#[test]
fn item1_tiny_softness_lift_is_three_pi_over_eight_eta() {
    for eta in ["1e-35", "1e-45", "1e-60", "1e-100", "1e-320", "5e-324"] {
        let v = json(&["solve", "thin-layer", "--eta", eta, "--format", "json"]);
        let e: f64 = eta.parse().unwrap();
        let (truth, err) = series_reference(e);
        let (value, stated) = (f(solution(&v), "lift"), f(solution(&v), "lift_error"));
        assert!(
            (value - truth).abs() <= stated + err,
            "η = {eta}: L = {value:e} ± {stated:e}, truth {truth:e}"
        );
        assert!(
            stated <= 1e-12 * truth + f64::from_bits(2),
            "η = {eta}: ± {stated:e}"
        );
    }
    let v = json(&[
        "sweep",
        "thin-layer",
        "--eta",
        "1e-320..1",
        "--points",
        "5",
        "--format",
        "json",
    ]);
    let rows = v["tables"]["sweep"]["rows"]
        .as_array()
        .expect("sweep table");
    assert_eq!(rows.len(), 5);
    for row in rows {
        let eta = f(row, "eta");
        let (truth, err) = if eta <= 0.05 {
            series_reference(eta)
        } else {
            let r = other_map_solve(RigidGap::PARABOLIC, eta);
            (r.lift.value(), r.lift.error())
        };
        let (value, stated) = (f(row, "lift"), f(row, "lift_error"));
        assert!(
            (value - truth).abs() <= stated + err,
            "sweep η = {eta:e}: L = {value:e} ± {stated:e}, truth {truth:e}"
        );
    }
}

/// Item 1 (degenerate contacts at tiny η: exit 1 at 1e-100 before).
#[test]
fn item1_degenerate_tiny_softness_gives_the_first_order_lift() {
    for eta in ["1e-100", "1e-320"] {
        let v = json(&[
            "solve",
            "degenerate",
            "--n",
            "3",
            "--eta",
            eta,
            "--format",
            "json",
        ]);
        let e: f64 = eta.parse().unwrap();
        let (l1, ..) = degenerate_coefficients(3);
        let (value, stated) = (f(solution(&v), "lift"), f(solution(&v), "lift_error"));
        let truth = l1 * e;
        assert!(
            (value - truth).abs() <= stated + 4.0 * f64::EPSILON * truth + f64::from_bits(1),
            "η = {eta}: L = {value:e} ± {stated:e}, truth {truth:e}"
        );
    }
}

/// Item 6: at η = 100 the stated ±2.7e-16 was below the true error 1.9e-15; at η = 1e4
/// ±1.1e-16 against finer grids differing by 1.45e-13 relative. The stated error must cover
/// the solutions of the same problem on finer grids and on another map.
#[test]
fn item6_stated_error_covers_finer_grids_and_another_map() {
    for eta in [100.0, 1e4] {
        let gap = RigidGap::PARABOLIC;
        let s = solve_refined(eta, &params(gap)).unwrap();
        for nodes in [1025usize, 2049] {
            for map in [Mapping::for_softness(gap, eta), other_map(gap, eta)] {
                // Started from the reported solution (a cold start on 2049 nodes would
                // repeat the whole continuation at ~0.3 s per factorisation).
                let fine = asym::numeric::solve_from(
                    eta,
                    &asym::numeric::SolverParams {
                        nodes,
                        mapping: map,
                        rigid_gap: gap,
                        max_spectral_tail: f64::INFINITY,
                        ..asym::numeric::SolverParams::default()
                    },
                    &s.finest,
                )
                .unwrap();
                assert!(
                    (fine.lift - s.lift.value()).abs() <= s.lift.error(),
                    "η = {eta}: L = {:e} ± {:e}, but {nodes} nodes on {map:?} give {:e}",
                    s.lift.value(),
                    s.lift.error(),
                    fine.lift
                );
            }
        }
    }
}

/// Item 9: a sweep around the maximum exited 1 with "no interior maximum" and lost the table.
#[test]
fn item9_sweep_around_the_maximum_keeps_the_table_and_finds_it() {
    for (range, points) in [("2.0537..2.0538", "3"), ("2.053..2.054", "10")] {
        let v = json(&[
            "sweep",
            "thin-layer",
            "--eta",
            range,
            "--points",
            points,
            "--format",
            "json",
        ]);
        assert_eq!(
            v["tables"]["sweep"]["rows"].as_array().unwrap().len(),
            points.parse::<usize>().unwrap()
        );
        let m = &v["records"]["maximum"]["values"];
        let (lo, hi) = range.split_once("..").unwrap();
        let eta_max = f(m, "eta");
        assert!(
            lo.parse::<f64>().unwrap() < eta_max && eta_max < hi.parse::<f64>().unwrap(),
            "{range}: η_max = {eta_max}"
        );
        assert!(f(m, "curvature") < 0.0);
    }
    // A one-point sweep says so, and does not claim monotony between samples.
    let out = asym(&["sweep", "thin-layer", "--eta", "2.05"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0));
    assert!(!text.contains("monotone"), "{text}");
    assert!(text.contains("single softness"), "{text}");
    // Item 15: --points with a single value was silently ignored; it is refused.
    let out = asym(&["sweep", "thin-layer", "--eta", "2.05", "--points", "2"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("--points needs a range"), "{err}");
}

/// Item 10: continuation stalled near η = 60–100 for n = 8 at 1e3 and n = 10–12 at η ≥ 100.
#[test]
fn item10_degenerate_contacts_reach_the_documented_softness() {
    // (n = 12 at 1e4 against another map: in `every_domain_edge_is_right_to_its_stated_error`.)
    degenerate_large(8, 1e3);
    for (n, eta) in [("12", "1e4"), ("8", "1e3"), ("10", "100")] {
        let v = json(&[
            "solve",
            "degenerate",
            "--n",
            n,
            "--eta",
            eta,
            "--format",
            "json",
        ]);
        let (value, stated) = (f(solution(&v), "lift"), f(solution(&v), "lift_error"));
        assert!(
            value > 0.0 && stated <= 1e-10 * value,
            "n = {n}, η = {eta}: {value} ± {stated}"
        );
    }
}

/// Items 13 and 14: `--max-nodes 33` was accepted but could never succeed ("estimated
/// relative lift error is inf"); every tolerance failure said "(an estimate needs two grids)",
/// and "allow more nodes" even at the largest grid.
#[test]
fn items13_14_node_limit_domain_and_failure_messages() {
    let mut messages = Vec::new();
    let out = asym(&["solve", "thin-layer", "--eta", "1", "--max-nodes", "33"]);
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains(&format!("from 129 to {MAX_NODES}")), "{err}");
    let above = (MAX_NODES + 2).to_string();
    let out = asym(&["solve", "thin-layer", "--eta", "1", "--max-nodes", &above]);
    assert_eq!(out.status.code(), Some(2));
    // Too few nodes for η = 1e4 at 1e-12: more nodes would help, and the message says so.
    let out = asym(&[
        "solve",
        "thin-layer",
        "--eta",
        "1e4",
        "--max-nodes",
        "257",
        "--tolerance",
        "1e-12",
    ]);
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("allow more nodes"), "{err}");
    messages.push(err);
    // At the rounding floor more nodes would not help: the message says what can be met.
    let out = asym(&[
        "solve",
        "thin-layer",
        "--eta",
        "1e4",
        "--tolerance",
        "1e-13",
    ]);
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(!err.contains("allow more nodes"), "{err}");
    assert!(err.contains("or looser can be met"), "{err}");
    assert!(out.stdout.is_empty());
    messages.push(err);
    for e in &messages {
        assert!(!e.contains("inf") && !e.contains("NaN"), "{e}");
        assert!(!e.contains("an estimate needs two grids)"), "{e}");
    }
}
