//! The full nonlinear solver at finite softness: agreement with the exact series at small η,
//! spectral convergence, the extremes η = 1e-8 and η = 1e3 (against an independent shooting
//! method), the maximum of the lift, and the Padé / Domb–Sykes resummation.

use asym::numeric::nonlinear::{maximize_lift, solve_refined, MaximumParams, RefinedParams};
use asym::numeric::pade::{domb_sykes, odd_lift_coefficients, Pade};
use asym::numeric::{sensitivity, solve, Mapping, RigidGap, SolverParams};
use asym::perturb::degenerate::DegenerateFirstOrder;
use asym::perturb::ThinLayerSeries;
use std::f64::consts::PI;

fn series_lift(s: &ThinLayerSeries, eta: f64) -> f64 {
    s.lift_over_pi
        .iter()
        .enumerate()
        .map(|(k, l)| l.to_f64() * PI * eta.powi(k as i32))
        .sum()
}

#[test]
fn tiny_softness_lift_has_full_relative_accuracy() {
    // L = 3π/8 η − 2283π/2048 η³ + …: at η = 1e-8 the cubic term is 1e-16 relative, so the
    // lift must match 3π/8 η to rounding — no cancellation between the large odd pressures.
    let s = ThinLayerSeries::derive(3, |_, _| {}).unwrap();
    for eta in [1e-8, 1e-5, 1e-3] {
        let r = solve_refined(eta, &RefinedParams::default()).unwrap();
        let exact = series_lift(&s, eta);
        let rel = (r.lift.value() / exact - 1.0).abs();
        eprintln!(
            "η = {eta:e}: lift {:?}, relative difference {rel:e}",
            r.lift
        );
        // The series through η³ is wrong by O(η⁵): at 1e-3 that is ~1e-11 relative.
        assert!(rel < 1e-12 + 50.0 * eta.powi(4), "η = {eta}: {rel:e}");
        assert!(r.lift.relative_error() < 1e-10);
        assert!((r.lift.value() - exact).abs() <= r.lift.error() + 50.0 * eta.powi(5));
        // C − 8 = 957/160 η² to O(η⁴).
        let dc = r.load_constant_shift.value() / (957.0 / 160.0 * eta * eta) - 1.0;
        // (The next term is C₄η⁴ ≈ −3.6 · (957/160) η⁴; the shift's absolute rounding is ~εη.)
        assert!(
            dc.abs() < 5.0 * eta * eta + 1e-14 / eta,
            "η = {eta}: C − 8 relative {dc:e}"
        );
    }
}

#[test]
fn full_solution_matches_the_exact_series_to_truncation_error() {
    // Through η^21 the series is wrong by about L_23 η^23 ~ (η/0.299)^23 · L_1-ish: at η = 0.1
    // ~1e-11, at η = 0.05 ~1e-18 relative. The difference must be below the first omitted
    // term's size and must shrink at least like η^23 when η halves.
    let s = ThinLayerSeries::derive(23, |_, _| {}).unwrap();
    let mut prev = None;
    for eta in [0.1, 0.05] {
        let r = solve_refined(eta, &RefinedParams::default()).unwrap();
        let truncated = series_lift(
            &ThinLayerSeries {
                lift_over_pi: s.lift_over_pi[..22].to_vec(),
                ..s.clone()
            },
            eta,
        );
        let omitted = (s.lift_over_pi[23].to_f64() * PI * eta.powi(23)).abs();
        let diff = (r.lift.value() - truncated).abs();
        eprintln!("η = {eta}: |full − series_21| = {diff:e}, |L_23 η^23| = {omitted:e}");
        assert!(
            diff <= 2.0 * omitted + 2.0 * r.lift.error() + 1e-16,
            "η = {eta}"
        );
        if let Some(p) = prev {
            assert!(p / diff.max(1e-18) > 1e3, "{p:e} -> {diff:e}");
        }
        prev = Some(diff);
    }
}

#[test]
fn degenerate_n2_matches_first_and_third_order() {
    // h0 = 1 + x⁴: L = L1 η + L3 η³ + O(η⁵) with L1 = 351√2π/1568 exactly and L3 from the
    // independent order-by-order spectral solve; the remainder must scale like η⁵.
    let d = DegenerateFirstOrder::derive(2).unwrap();
    let l1 = d.lift[1][0].to_f64();
    let h = asym::numeric::degenerate::higher_orders_adaptive(
        asym::contact::DegenerateContact::new(2).unwrap(),
    );
    let l3 = h.lift3.value();
    let gap = RigidGap::degenerate(2).unwrap();
    let params = RefinedParams {
        rigid_gap: gap,
        ..RefinedParams::default()
    };
    let mut rem = Vec::new();
    for eta in [0.04, 0.02, 0.01] {
        let r = solve_refined(eta, &params).unwrap();
        let lin = (r.lift.value() / (l1 * eta) - 1.0).abs();
        let remainder = r.lift.value() - l1 * eta - l3 * eta.powi(3);
        eprintln!(
            "n = 2, η = {eta}: lift {:?}, remainder {remainder:e}",
            r.lift
        );
        assert!(lin < 10.0 * eta * eta, "first order: {lin:e}");
        rem.push(remainder);
        // C0 = 48/7 and C − C0 = O(η²).
        assert!((r.load_constant.value() - 48.0 / 7.0).abs() < 50.0 * eta * eta);
    }
    for w in rem.windows(2) {
        let ratio = w[0] / w[1];
        assert!(
            (ratio - 32.0).abs() < 4.0,
            "remainder ratio {ratio} (η⁵ gives 32)"
        );
    }
}

/// Errors of the lift on successive grids against a much finer one.
fn grid_errors(eta: f64, mapping: Mapping, nodes: &[usize]) -> Vec<f64> {
    let p = |n| SolverParams {
        nodes: n,
        mapping,
        max_spectral_tail: f64::INFINITY,
        ..SolverParams::default()
    };
    let fine = solve(eta, &p(2 * nodes[nodes.len() - 1] + 1)).unwrap();
    nodes
        .iter()
        .map(|&n| {
            let s = asym::numeric::solve_from(eta, &p(n), &fine).unwrap();
            (s.lift - fine.lift).abs()
        })
        .collect()
}

#[test]
fn refinement_study_shows_exponential_convergence() {
    // e_N ≈ C ρ^N: ln e falls linearly in N at a steady rate (algebraic convergence would show
    // a rate decaying like ln N / N). At η = 1e3 the stretched, shifted map keeps the rate.
    for (eta, nodes) in [(1.0, [17usize, 33, 49, 65]), (1000.0, [65, 97, 129, 161])] {
        let m = Mapping::for_softness(RigidGap::PARABOLIC, eta);
        let e = grid_errors(eta, m, &nodes);
        let rates: Vec<f64> = e
            .windows(2)
            .zip(nodes.windows(2))
            .map(|(e, n)| (e[0] / e[1]).ln() / (n[1] - n[0]) as f64)
            .collect();
        eprintln!("η = {eta}: N {nodes:?} errors {e:?} rates {rates:?}");
        for r in &rates {
            assert!(*r > 0.05, "η = {eta}: rates {rates:?}");
            assert!(
                *r > 0.5 * rates[0] && *r < 2.0 * rates[0],
                "rates {rates:?}"
            );
        }
    }
    // The map matters: at η = 1e3 the plain x = tan θ needs far more nodes.
    let plain = grid_errors(1000.0, Mapping::default(), &[129]);
    let mapped = grid_errors(
        1000.0,
        Mapping::for_softness(RigidGap::PARABOLIC, 1000.0),
        &[129],
    );
    eprintln!("η = 1e3, N = 129: plain map {plain:?}, stretched {mapped:?}");
    assert!(mapped[0] < 1e-3 * plain[0]);
}

/// An independent second method: shoot on C with classical RK4 in θ (x = b + a tan θ) for
/// dp/dθ = a (C c⁴ − 6c² g)/g³, p(−π/2) = 0, integrating the lift dL/dθ = −a tan θ dp/dθ along;
/// C is found by the secant method so that p(π/2) = 0. Shares no code with the collocation
/// solver (no spectral derivative, no Newton on the grid).
fn shooting_lift(eta: f64, mapping: Mapping, c_guess: f64, steps: usize) -> (f64, f64) {
    shooting_lift_n(1, eta, mapping, c_guess, steps)
}

/// [`shooting_lift`] for h₀ = 1 + x^(2n): g = c^(2n) h, dp/dθ = a (C c^(6n−2) − 6 c^(4n−2) g)/g³.
fn shooting_lift_n(n: i32, eta: f64, mapping: Mapping, c_guess: f64, steps: usize) -> (f64, f64) {
    let (a, b) = (mapping.scale, mapping.shift);
    let rhs = |th: f64, p: f64, load: f64| -> (f64, f64) {
        let (s, c) = th.sin_cos();
        let c = if (th.abs() - PI / 2.0).abs() < 1e-15 {
            0.0
        } else {
            c
        };
        let xc = b * c + a * s;
        let c2n = c.powi(2 * n);
        let g = c2n + xc.powi(2 * n) + eta * c2n * p;
        let dp = a * (load * c.powi(6 * n - 2) - 6.0 * c.powi(4 * n - 2) * g) / g.powi(3);
        // L = ∫p dx = −∫(x − b) p' dx = −∫ a tan θ dp/dθ dθ: no division of p by c², which
        // would amplify the integration error of p near θ = ±π/2.
        let dl = if c == 0.0 { 0.0 } else { -a * s / c * dp };
        (dp, dl)
    };
    let shoot = |load: f64| -> (f64, f64) {
        let h = PI / steps as f64;
        let (mut p, mut l) = (0.0, 0.0);
        for i in 0..steps {
            let t = -PI / 2.0 + i as f64 * h;
            let k1 = rhs(t, p, load);
            let k2 = rhs(t + h / 2.0, p + h / 2.0 * k1.0, load);
            let k3 = rhs(t + h / 2.0, p + h / 2.0 * k2.0, load);
            let k4 = rhs(t + h, p + h * k3.0, load);
            p += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
            l += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        }
        (p, l)
    };
    let (mut c0, mut c1) = (c_guess * (1.0 - 1e-3), c_guess);
    let (mut f0, _) = shoot(c0);
    let mut out = shoot(c1);
    for _ in 0..50 {
        let f1 = out.0;
        if f1 == 0.0 || (c1 - c0).abs() < 1e-14 * c1.abs() {
            break;
        }
        let c2 = c1 - f1 * (c1 - c0) / (f1 - f0);
        (c0, f0, c1) = (c1, f1, c2);
        out = shoot(c1);
    }
    (c1, out.1)
}

#[test]
fn large_softness_agrees_with_an_independent_shooting_method() {
    let eta = 1000.0;
    let r = solve_refined(eta, &RefinedParams::default()).unwrap();
    eprintln!(
        "η = 1e3: lift {:?}, C {:?}, levels {:?}",
        r.lift,
        r.load_constant,
        r.levels.iter().map(|l| l.nodes).collect::<Vec<_>>()
    );
    assert!(r.lift.relative_error() < 1e-10);
    let m = r.mapping();
    let (c_a, l_a) = shooting_lift(eta, m, r.load_constant.value(), 20_000);
    let (c_b, l_b) = shooting_lift(eta, m, r.load_constant.value(), 40_000);
    // RK4: the error of the finer run is about (l_a − l_b)/15.
    let rk_err = (l_a - l_b).abs() / 15.0;
    eprintln!("shooting: C {c_b} (coarse {c_a}), L {l_b} (coarse {l_a}), RK4 error ~{rk_err:e}");
    assert!(rk_err < 1e-10 * l_b.abs());
    let rel = (r.lift.value() / l_b - 1.0).abs();
    assert!(rel < 1e-8, "relative lift difference {rel:e}");
    assert!((r.load_constant.value() / c_b - 1.0).abs() < 1e-8);
    // At η = 1e3 the gap is strongly asymmetric: its minimum sits well upstream.
    assert!(r.minimum_gap_position.value() < -3.0);
    assert!(r.minimum_gap.value() > 10.0);
    // Rigorously positive gap everywhere on the finest grid.
    let f = &r.finest;
    for (t, p) in f.theta.iter().zip(&f.pressure).skip(1) {
        let x = m.x(*t);
        assert!(1.0 + x * x + eta * p > 0.0);
    }
}

#[test]
fn degenerate_large_softness_error_estimate_is_honest() {
    // n = 2, η = 1e3: on the plain map x = tan θ the change from 129 to 257 nodes (7e-9) is
    // smaller than the error at 257 (1.5e-8), which would fool a pure difference rule; the
    // spectral-tail floor keeps the estimate honest. Checked against shooting.
    let gap = RigidGap::degenerate(2).unwrap();
    let eta = 1000.0;
    for mapping in [Some(Mapping::default()), None] {
        let r = solve_refined(
            eta,
            &RefinedParams {
                rigid_gap: gap,
                mapping,
                ..RefinedParams::default()
            },
        )
        .unwrap();
        let (_, l) = shooting_lift_n(2, eta, r.mapping(), r.load_constant.value(), 40_000);
        let diff = (r.lift.value() - l).abs();
        eprintln!(
            "n = 2, η = 1e3, map {:?}: lift {:?}, shooting {l}, difference {diff:e}",
            r.mapping(),
            r.lift
        );
        assert!(
            diff <= r.lift.error() + 1e-12 * l,
            "{diff:e} > {:e}",
            r.lift.error()
        );
        assert!(r.lift.relative_error() < 1e-10);
    }
}

#[test]
fn lift_is_accurate_across_eleven_decades() {
    // η = 1e-8 .. 1e3: the refined solve's estimated relative lift error is below 1e-10 and
    // the true one (against the series at small η, shooting elsewhere) below 1e-8.
    let s = ThinLayerSeries::derive(21, |_, _| {}).unwrap();
    for eta in [1e-8, 1e-6, 1e-4, 1e-2, 0.1, 1.0, 10.0, 100.0, 1000.0] {
        let r = solve_refined(eta, &RefinedParams::default()).unwrap();
        assert!(r.lift.relative_error() < 1e-10, "η = {eta}: {:?}", r.lift);
        let truth = if eta <= 1e-2 {
            series_lift(&s, eta)
        } else {
            shooting_lift(eta, r.mapping(), r.load_constant.value(), 20_000).1
        };
        let rel = (r.lift.value() / truth - 1.0).abs();
        eprintln!(
            "η = {eta:e}: lift {:.16e}, relative difference {rel:e}",
            r.lift.value()
        );
        assert!(rel < 1e-12, "η = {eta}: {rel:e}");
    }
}

#[test]
fn moderate_softness_agrees_with_shooting_and_the_known_value() {
    // L(2) ≈ 0.518826613112 (previous session, x = tan θ on 257 nodes).
    let r = solve_refined(2.0, &RefinedParams::default()).unwrap();
    assert!(
        (r.lift.value() - 0.518826613112).abs() < 1e-12,
        "{:?}",
        r.lift
    );
    let (_, l) = shooting_lift(2.0, r.mapping(), r.load_constant.value(), 20_000);
    assert!((r.lift.value() / l - 1.0).abs() < 1e-10);
}

#[test]
fn sensitivity_matches_finite_differences() {
    let p = SolverParams {
        nodes: 129,
        mapping: Mapping::for_softness(RigidGap::PARABOLIC, 2.0),
        ..SolverParams::default()
    };
    let s = solve(2.0, &p).unwrap();
    let d = sensitivity(&s).unwrap();
    let h = 1e-5;
    let up = asym::numeric::solve_from(2.0 + h, &p, &s).unwrap();
    let down = asym::numeric::solve_from(2.0 - h, &p, &s).unwrap();
    let fd = (up.lift - down.lift) / (2.0 * h);
    let fd_c = (up.load_constant - down.load_constant) / (2.0 * h);
    assert!((d.lift - fd).abs() < 1e-9, "{} vs {fd}", d.lift);
    assert!((d.load_constant - fd_c).abs() < 1e-8);
}

#[test]
fn maximum_of_the_lift_is_located_to_ten_digits() {
    let m = maximize_lift(1.0, 4.0, &MaximumParams::default()).unwrap();
    eprintln!("{m:?}");
    // The paper's 2.06 is the rounded location; ours is 2.05374 ± 1e-9 or better.
    assert!(m.eta.error() < 1e-9 * m.eta.value(), "{:?}", m.eta);
    assert!((m.eta.value() - 2.0537378259).abs() < 1e-9);
    assert!((m.lift.value() - 0.5188663790).abs() < 1e-9);
    assert!(m.curvature < 0.0);
    // Independent check without derivatives: golden section on L itself on a finer grid.
    let p = SolverParams {
        nodes: 161,
        mapping: Mapping::for_softness(RigidGap::PARABOLIC, 2.0),
        ..SolverParams::default()
    };
    let mut state = solve(2.0, &p).unwrap();
    let mut lift = |eta: f64| {
        state = asym::numeric::solve_from(eta, &p, &state).unwrap();
        state.lift
    };
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut a, mut b) = (1.9, 2.2);
    let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
    let (mut f1, mut f2) = (lift(x1), lift(x2));
    while b - a > 1e-7 {
        if f1 > f2 {
            b = x2;
            (x2, f2) = (x1, f1);
            x1 = b - g * (b - a);
            f1 = lift(x1);
        } else {
            a = x1;
            (x1, f1) = (x2, f2);
            x2 = a + g * (b - a);
            f2 = lift(x2);
        }
    }
    let golden = 0.5 * (a + b);
    eprintln!("golden section: η_max = {golden}");
    // Function values locate a maximum only to ~sqrt(ε): agree to 1e-6.
    assert!((golden - m.eta.value()).abs() < 1e-6);
}

#[test]
fn pade_and_domb_sykes_of_the_exact_series() {
    let s = ThinLayerSeries::derive(41, |_, _| {}).unwrap();
    let f = odd_lift_coefficients(&s.lift_over_pi);
    assert_eq!(f.len(), 21);
    let ds = domb_sykes(&f).unwrap();
    eprintln!(
        "Domb–Sykes: w0 = {} ± , radius {} ± {:e}, ν = {} ± {:e}",
        ds.singularity_w, ds.radius, ds.radius_error, ds.exponent, ds.exponent_error
    );
    // Nearest singularities on the imaginary η axis (w0 < 0), radius ≈ 0.299, square root.
    assert!(ds.singularity_w < 0.0);
    assert!((ds.radius - 0.2991).abs() < 2e-4, "{}", ds.radius);
    assert!((ds.exponent - 0.5).abs() < 0.02, "{}", ds.exponent);
    // Padé error at η = 1 (outside the disc of convergence) falls with m.
    let full = solve_refined(1.0, &RefinedParams::default())
        .unwrap()
        .lift
        .value();
    let mut last = f64::INFINITY;
    for m in [2, 4, 6, 8, 10] {
        let p = Pade::diagonal(&f, m).unwrap().to_f64();
        let err = (p.lift(1.0) - full).abs();
        eprintln!("[{m}/{m}] at η = 1: error {err:e}");
        assert!(err < 0.3 * last, "m = {m}: {err:e} after {last:e}");
        last = err;
        // The poles sit on the negative w axis (the branch cut), not on the physical axis.
        assert!(!p.real_pole_below(100.0));
    }
    assert!(last < 1e-4);
    // [m/m] grows like η at infinity and has no maximum at these orders; [m−1/m] decays like
    // 1/η and turns over, its maximum rising towards the solver's 2.0537 as m grows.
    assert!(Pade::diagonal(&f, 10)
        .unwrap()
        .to_f64()
        .lift_maximum(0.5, 20.0)
        .is_none());
    let maxima: Vec<f64> = (6..=10)
        .map(|m| {
            Pade::new(&f, m - 1, m)
                .unwrap()
                .to_f64()
                .lift_maximum(0.5, 20.0)
                .unwrap()
                .0
        })
        .collect();
    eprintln!("[m−1/m] η_max, m = 6..10: {maxima:?}");
    assert!(maxima.windows(2).all(|w| w[1] > w[0]));
    assert!(maxima[4] > 1.85 && maxima[4] < 2.0537);
    // Domb–Sykes from fewer orders brackets the value from more within its error.
    let ds_short = domb_sykes(&f[..16]).unwrap();
    assert!(
        (ds_short.radius - ds.radius).abs() <= ds_short.radius_error,
        "J = 15: {} ± {:e} vs J = 20: {}",
        ds_short.radius,
        ds_short.radius_error,
        ds.radius
    );
}

// ---- The command line: `asym solve`, `sweep`, `resum`, `tradeoff`. ----

use crate::asym;

#[test]
fn bad_input_exits_2_naming_the_value_and_range() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["solve", "thin-layer", "--eta", "-1"],
            "-1 is out of range",
        ),
        (
            &["solve", "thin-layer", "--eta", "NaN"],
            "NaN is not finite",
        ),
        (
            &["solve", "thin-layer", "--eta", "inf"],
            "inf is not finite",
        ),
        (
            &["solve", "thin-layer", "--eta", "soft"],
            "\"soft\" is not a number",
        ),
        (
            &["solve", "thin-layer", "--eta", "2e4"],
            "2e4 is out of range",
        ),
        (
            &["solve", "thin-layer", "--eta", "1", "--tolerance", "0"],
            "0 is out of range",
        ),
        (
            &["solve", "thin-layer", "--eta", "1", "--max-nodes", "33"],
            "33 is out of range",
        ),
        (
            &["solve", "degenerate", "--n", "0", "--eta", "1"],
            "0 is out of range",
        ),
        (&["sweep", "thin-layer", "--eta", "10..0.01"], "is reversed"),
        (&["sweep", "thin-layer", "--eta", "1..1"], "is empty"),
        (&["sweep", "thin-layer", "--eta", "..3"], "is not a range"),
        (
            &["sweep", "thin-layer", "--eta", "-1..3"],
            "-1 is out of range",
        ),
        (
            &["sweep", "thin-layer", "--eta", "0.1..3", "--points", "1"],
            "1 is out of range",
        ),
        (
            &["resum", "thin-layer", "--orders", "10"],
            "10 is out of range",
        ),
        (
            &["tradeoff", "thin-layer", "--points", "x"],
            "\"x\" is not an integer",
        ),
    ];
    for (args, needle) in cases {
        let out = asym(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert!(out.stdout.is_empty());
    }
}

#[test]
fn a_solve_that_cannot_meet_its_tolerance_exits_1_with_the_residual() {
    // Too few grids for η = 1e4 at 1e-12, or a tolerance below the rounding floor of the
    // grids η = 1e4 needs: the message says how far it got, and nothing goes to stdout.
    for args in [
        &[
            "solve",
            "thin-layer",
            "--eta",
            "1e4",
            "--max-nodes",
            "129",
            "--tolerance",
            "1e-12",
        ][..],
        &[
            "solve",
            "thin-layer",
            "--eta",
            "1e4",
            "--tolerance",
            "1e-13",
        ][..],
    ] {
        let out = asym(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains("residual"), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}: no silent number");
    }
}

fn json(args: &[&str]) -> serde_json::Value {
    crate::asym_json(args)
}

#[test]
fn solve_json_contract() {
    let v = json(&["solve", "thin-layer", "--eta", "2", "--format", "json"]);
    // The result is a record like every other, not keys at the top level.
    let r = &v["records"]["solution"]["values"];
    assert_eq!(r["eta"], 2.0);
    let lift = r["lift"]["value"].as_f64().unwrap();
    assert!((lift - 0.518826613112).abs() < 1e-11);
    assert!(r["error"].as_f64().unwrap() < 1e-10 * lift);
    assert!(r["flux_constant"]["value"].as_f64().unwrap() > 8.0);
    assert!(r["minimum_gap"]["value"].as_f64().unwrap() > 1.0);
    assert!(r["minimum_gap_position"]["value"].as_f64().unwrap() < 0.0);
    assert!(v["tables"]["levels"]["rows"].as_array().unwrap().len() >= 3);
    assert!(v.get("lift").is_none());
    let d = json(&[
        "solve",
        "degenerate",
        "--n",
        "2",
        "--eta",
        "0.5",
        "--format",
        "json",
    ]);
    assert_eq!(d["parameters"]["n"], 2);
    let lift = &d["records"]["solution"]["values"]["lift"]["value"];
    assert!((lift.as_f64().unwrap() - 0.3058314621748).abs() < 1e-11);
}

#[test]
fn sweep_json_contract_and_plot() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("lift.svg");
    let v = json(&[
        "sweep",
        "thin-layer",
        "--eta",
        "0.01..10",
        "--points",
        "9",
        "--plot",
        svg.to_str().unwrap(),
        "--format",
        "json",
    ]);
    // The sweep is `tables.sweep`, as in every scene (it was `points` here, `sweep` there).
    let points = v["tables"]["sweep"]["rows"].as_array().unwrap();
    assert_eq!(points.len(), 9);
    assert_eq!(points[0]["eta"], 0.01);
    assert!(points
        .iter()
        .all(|p| p["lift"]["value"].as_f64().unwrap() > 0.0));
    assert_eq!(
        v["parameters"]["eta"],
        serde_json::json!({"from": 0.01, "to": 10.0, "points": 9, "spacing": "log"})
    );
    let m = &v["records"]["maximum"]["values"];
    assert!((m["eta"]["value"].as_f64().unwrap() - 2.0537378259).abs() < 1e-9);
    assert!((m["lift"]["value"].as_f64().unwrap() - 0.518866379).abs() < 1e-9);
    assert!(m["error"].as_f64().unwrap() < 1e-9);
    // The paper's 2.06 is a check whose verdict follows from our η_max (2.0537…): it differs
    // at the paper's two decimals; nothing is typed as "the correct rounding".
    let check = v["checks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["statement"] == "η_max = 2.06")
        .expect("the η_max check");
    assert_eq!(check["verdict"], "differs", "{check}");
    assert_eq!(check["claimed"], 2.06);
    let drawn = std::fs::read_to_string(&svg).unwrap();
    assert!(drawn.starts_with("<svg") && drawn.contains("</svg>"));
    // A range without an interior maximum says so instead of inventing one.
    let v = json(&[
        "sweep",
        "thin-layer",
        "--eta",
        "0.01..1",
        "--points",
        "5",
        "--format",
        "json",
    ]);
    assert!(v["records"].get("maximum").is_none());
    assert!(v["notes"].to_string().contains("no maximum in"));
}

#[test]
fn solve_and_resum_snapshots() {
    // Digits that could change in the last place across platforms are masked; the structure,
    // the headings and the well-converged leading digits are checked.
    insta::with_settings!({
        snapshot_path => concat!(env!("CARGO_MANIFEST_DIR"), "/snapshots"),
        prepend_module_to_snapshot => false,
        filters => vec![
            (r"(±|\\pm) [0-9.]+(e-?[0-9]+|\\times10\^\{-?[0-9]+\})", "$1 [bound]"),
            (r"\b([0-9]+\.[0-9]{6})[0-9]{3,}", "$1…"),
            // Rounding-level quantities (errors, spectral tails) vary in every digit.
            (r"\b[0-9]+(\.[0-9]+…?)?e-(1[0-9]|[2-9][0-9])\b", "[tiny]"),
        ],
    }, {
        insta_cmd::assert_cmd_snapshot!("solve_thin_layer_eta2_text", {
            let mut c = std::process::Command::new(insta_cmd::get_cargo_bin("asym"));
            c.args(["solve", "thin-layer", "--eta", "2"]);
            c
        });
        insta_cmd::assert_cmd_snapshot!("resum_thin_layer_k21_markdown", {
            let mut c = std::process::Command::new(insta_cmd::get_cargo_bin("asym"));
            c.args(["resum", "thin-layer", "--orders", "21", "--format", "markdown"]);
            c
        });
    });
}

/// The one Newton and the one maximiser through the public API, on problems with known
/// answers: a 3×3 system with the root (1, 2, 3) (Jacobian by the trait's default
/// differences), the continuation of its η-family, and the maximum of η e^{−η} at η = 1.
#[test]
fn one_newton_one_continuation_one_maximiser_on_known_problems() {
    use asym::numeric::nonlinear::{
        continuation, maximize, newton, ContinuationParams, DiscreteProblem, MaximizerParams,
        NewtonParams,
    };
    /// R(z, η) = (z₀ + z₁ + z₂ − 6η, z₀z₁ − 2η², z₀z₁z₂ − 6η³): root η(1, 2, 3).
    struct Symmetric;
    impl DiscreteProblem<f64> for Symmetric {
        type Error = ();
        fn size(&self) -> usize {
            3
        }
        fn residual(&self, eta: f64, z: &[f64]) -> Result<Vec<f64>, ()> {
            Ok(vec![
                z[0] + z[1] + z[2] - 6.0 * eta,
                z[0] * z[1] - 2.0 * eta * eta,
                z[0] * z[1] * z[2] - 6.0 * eta.powi(3),
            ])
        }
    }
    let s = newton(
        &Symmetric,
        1.0,
        vec![1.1, 1.9, 3.1],
        &NewtonParams::default(),
    )
    .unwrap();
    for (v, t) in s.z.iter().zip([1.0, 2.0, 3.0]) {
        assert!((v - t).abs() < 1e-12, "{:?}", s.z);
    }
    // From η = 1 to η = 50 along the family (secant predictor: no ∂R/∂η given).
    let path = |t: f64| (1.0 + 49.0 * t, 49.0);
    let c = continuation(
        &Symmetric,
        &path,
        s.z,
        &NewtonParams::default(),
        &ContinuationParams::default(),
    )
    .unwrap();
    for (v, t) in c.z.iter().zip([50.0, 100.0, 150.0]) {
        assert!((v - t).abs() < 1e-9 * t, "{:?}", c.z);
    }
    let mut q_prime = |eta: f64| Ok::<f64, ()>((1.0 - eta) * (-eta).exp());
    let m = maximize(
        &mut q_prime,
        (0.1, 5.0),
        (0.0, 5.0),
        &MaximizerParams::default(),
    )
    .unwrap();
    assert!((m.at - 1.0).abs() <= m.error.max(1e-13), "{m:?}");
    assert!((m.curvature + (-1.0f64).exp()).abs() < 1e-6, "{m:?}");
}

/// The resummation's Padé rows are solved in floating point at the precision where two runs
/// agree (`asym::numeric::pade_float`); through K = 41 (rows up to [10/10]) every coefficient
/// of every [m/m] and [m−1/m] equals the exact elimination's, correctly rounded, to a few
/// ulp, and so do the rows of K = 61 the exact route still reaches in seconds.
#[test]
fn floating_pade_rows_equal_the_exact_ones_to_a_few_ulp() {
    use asym::numeric::pade_float::pade_f64;
    let lift = asym::perturb::ThinLayerLift::derive(61, |_, _| {}).unwrap();
    let f = odd_lift_coefficients(&lift.lift_over_pi);
    let mut worst = 0.0f64;
    for m in 1..=(f.len() - 1) / 2 {
        for l in [m, m - 1] {
            let exact = Pade::new_f64(&f, l, m).unwrap();
            let float = pade_f64(&f, l, m)
                .unwrap()
                .expect("a precision that agrees");
            for (a, b) in exact
                .numerator
                .iter()
                .chain(&exact.denominator)
                .zip(float.numerator.iter().chain(&float.denominator))
            {
                let ulps = (a - b).abs() / (f64::EPSILON * a.abs());
                worst = worst.max(ulps);
                assert!(ulps <= 4.0, "[{l}/{m}]: exact {a}, floating {b}");
            }
        }
    }
    println!("worst difference {worst} ulp");
}
