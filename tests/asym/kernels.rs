//! Kernel responses: the first-order lift of every material model by the wavenumber
//! integral, confirmed by an x-space computation that shares no code with it, exact limits,
//! and the extremes of each parameter.

use asym::exact::{GapFunction, Poly, Rational};
use asym::response::incompressible::{self, one_minus_phi, phi, thick_expansion, thin_expansion};
use asym::response::poroelastic::{self, PoroelasticLayer};
use asym::response::{
    exact_first_order, HalfSpace, IncompressibleLayer, Response, ThinIncompressible, Winkler,
};
use std::f64::consts::PI;

const ZETAS: [f64; 7] = [1e-3, 1e-2, 0.1, 1.0, 10.0, 100.0, 1e3];
const GAMMAS: [f64; 5] = [1e-4, 1e-2, 1.0, 1e2, 1e4];

// ---------------------------------------------------------------------------------------
// An independent x-space toolkit (no code shared with asym::numeric or asym::response).

/// Gauss–Legendre nodes on [−1, 1] by Newton on the Legendre recurrence (f64).
pub(crate) fn gauss(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut d = 0.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 1..n {
                    let p2 = ((2 * k + 1) as f64 * x * p1 - k as f64 * p0) / (k + 1) as f64;
                    p0 = p1;
                    p1 = p2;
                }
                d = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / d;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * d * d))
        })
        .collect()
}

/// ∫ f over the panels between consecutive `edges`, 24-point Gauss–Legendre per panel.
pub(crate) fn panels(f: &dyn Fn(f64) -> f64, edges: &[f64], rule: &[(f64, f64)]) -> f64 {
    edges
        .windows(2)
        .map(|w| {
            let (m, h) = (0.5 * (w[0] + w[1]), 0.5 * (w[1] - w[0]));
            rule.iter().map(|&(x, wt)| wt * f(m + h * x)).sum::<f64>() * h
        })
        .sum()
}

fn weight(x: f64) -> f64 {
    12.0 * x * (1.0 - x * x) / (1.0 + x * x).powi(4)
}
fn p0(x: f64) -> f64 {
    2.0 * x / (1.0 + x * x).powi(2)
}
fn dp0(x: f64) -> f64 {
    (2.0 - 6.0 * x * x) / (1.0 + x * x).powi(3)
}

/// L₁ = ∫ W h₁ dx = 2∫₀^X W h₁ dx for an odd h₁, by Gauss–Legendre on panels doubling from
/// x = 1/8 to X = 256 (each feature of h₁, e.g. at x ~ ζ, is then resolved at its own
/// scale). The neglected tail is below 2∫_X^∞ 12x⁻⁵·2π/x dx < 3e-11 (|h₁| ≤ 2π/x).
fn lift_of_odd_gap(h1: &dyn Fn(f64) -> f64) -> f64 {
    let rule = gauss(24);
    let mut edges = vec![0.0];
    let mut e = 0.125;
    while e <= 256.0 {
        edges.push(e);
        e *= 2.0;
    }
    2.0 * panels(&|x| weight(x) * h1(x), &edges, &rule)
}

/// The incompressible symbol, written out directly (naive where that is safe).
fn incompressible_symbol(zeta: f64, k: f64) -> f64 {
    let u = 2.0 * zeta * k;
    let ratio = if u < 1e-2 {
        // (sinh u − u)/(1 + u²/2 + cosh u) = u³/12 (1 − 9u²/20 + …)
        u * u * u / 12.0 * (1.0 - 0.45 * u * u + 0.0 * u)
            + u.powi(7) * incompressible::phi_taylor(3)[2].to_f64()
    } else if u < 300.0 {
        (u.sinh() - u) / (1.0 + u * u / 2.0 + u.cosh())
    } else {
        1.0
    };
    2.0 * PI * ratio / k
}

/// h₁(x) = ∫₀^∞ K̂(k) k e^{−k} sin(kx) dk, the inverse transform of K̂ p̂₀, per x.
fn inverse_transform(symbol: &dyn Fn(f64) -> f64, scale: f64, x: f64, rule: &[(f64, f64)]) -> f64 {
    // Geometric panels from the symbol's scale up to 1, then uniform ones; every panel is
    // then split to be no wider than half a period of sin(kx).
    let mut coarse = vec![0.0];
    let mut e = scale.min(1.0) / 8.0;
    while e < 1.0 {
        coarse.push(e);
        e *= 2.0;
    }
    let mut e = 1.0;
    while e < 38.0 {
        coarse.push(e);
        e += 0.5;
    }
    coarse.push(38.0);
    let step = PI / x.abs().max(1e-9);
    let mut edges = vec![0.0];
    for w in coarse.windows(2) {
        let pieces = ((w[1] - w[0]) / step).ceil().max(1.0) as usize;
        for i in 1..=pieces {
            edges.push(w[0] + (w[1] - w[0]) * i as f64 / pieces as f64);
        }
    }
    panels(
        &|k| symbol(k) * k * (-k).exp() * (k * x).sin(),
        &edges,
        rule,
    )
}

fn x_space_incompressible(zeta: f64) -> f64 {
    let rule = gauss(16);
    let scale = 1.0 / (2.0 * zeta);
    lift_of_odd_gap(&|x| inverse_transform(&|k| incompressible_symbol(zeta, k), scale, x, &rule))
}

/// The poroelastic gap h₁ = p₀ + (8/π²)∫ₓ^∞ e^{−β(s−x)} p₀′(s) ds, by quadrature in s.
fn poroelastic_gap(beta: f64, x: f64, rule: &[(f64, f64)]) -> f64 {
    let edges = crate::memory_edges(x, x + (60.0 / beta).max(1e5), 1.0 / beta);
    let memory = panels(&|s| (-beta * (s - x)).exp() * dp0(s), &edges, rule);
    p0(x) + 8.0 / (PI * PI) * memory
}

fn x_space_poroelastic(gamma: f64, nodes: usize) -> f64 {
    let beta = gamma * PI * PI / 4.0;
    let rule = gauss(24);
    let h = PI / nodes as f64;
    (0..nodes)
        .map(|j| {
            let th = -PI / 2.0 + (j as f64 + 0.5) * h;
            let (x, c) = (th.tan(), th.cos());
            weight(x) * poroelastic_gap(beta, x, &rule) / (c * c)
        })
        .sum::<f64>()
        * h
}

// ---------------------------------------------------------------------------------------

#[test]
fn wavenumber_lift_reproduces_the_exact_thin_layer_and_slider_values() {
    let w = Winkler.first_order_lift();
    assert!(
        (w.value() - 3.0 * PI / 8.0).abs() <= w.error().max(1e-15),
        "{w:?}"
    );
    let s = HalfSpace::default().first_order_lift();
    assert!(
        (s.value() - 3.0 * PI * PI / 8.0).abs() <= s.error().max(4e-15),
        "{s:?}"
    );
    let t = ThinIncompressible.first_order_lift();
    assert!(
        (t.value() - 45.0 * PI / 16.0).abs() <= t.error().max(1e-14),
        "{t:?}"
    );
    for e in [w, s, t] {
        assert!(e.error() < 1e-13, "{e:?}");
    }
}

#[test]
fn exact_first_order_of_each_class_response() {
    // Winkler: the thin-layer p₁ = 3(3 − 5x²)/(5(1+x²)⁵) and L₁ = 3π/8.
    let w = exact_first_order(&Winkler).unwrap();
    let series = asym::perturb::ThinLayerSeries::derive(1, |_, _| {}).unwrap();
    assert_eq!(w.pressure1, series.pressure[1]);
    assert_eq!(w.lift1.coeff(), &Rational::ratio(3, 8));
    assert_eq!(w.lift1.pi_power(), 1);
    // Soft slider: h₁ = 2πx/(1+x²), p₁ = 2π(1 − 2x²)/(1+x²)⁴ = π(6t⁴ − 4t³), L₁ = 3π²/8.
    // The paper prints p₁ = 2π(2x² − 1)/(1+x²)⁴, whose integral is −3π²/8: a sign slip.
    let s = exact_first_order(&HalfSpace::default()).unwrap();
    let p1 = GapFunction::even_part(Poly::from_coeffs(&[
        Rational::zero(),
        Rational::zero(),
        Rational::zero(),
        Rational::from(-4),
        Rational::from(6),
    ]));
    assert_eq!(s.pressure1, p1);
    assert_eq!(s.pi_power, 1);
    assert_eq!(s.lift1.coeff(), &Rational::ratio(3, 8));
    assert_eq!(s.lift1.pi_power(), 2);
    // …against the paper's formula with the sign corrected, evaluated independently.
    for x in [-3.0f64, -0.7, 0.0, 0.4, 2.5] {
        let paper = 2.0 * PI * (2.0 * x * x - 1.0) / (1.0 + x * x).powi(4);
        assert!((PI * s.pressure1.eval_f64(x) + paper).abs() < 1e-14);
    }
    let rule = gauss(24);
    let edges: Vec<f64> = (-400..=400).map(|i| i as f64 / 4.0).collect();
    let paper_lift = panels(
        &|x| 2.0 * PI * (2.0 * x * x - 1.0) / (1.0 + x * x).powi(4),
        &edges,
        &rule,
    );
    assert!(
        (paper_lift + 3.0 * PI * PI / 8.0).abs() < 1e-9,
        "{paper_lift}"
    );
    // Thin incompressible: h₁ = −p₀″, L₁ = 45π/16.
    let t = exact_first_order(&ThinIncompressible).unwrap();
    assert_eq!(t.lift1.coeff(), &Rational::ratio(45, 16));
    assert_eq!(t.lift1.pi_power(), 1);
}

#[test]
fn x_space_lift_of_the_class_responses_matches_the_exact_values() {
    // The inverse transform of K̂ p̂₀ and the x-space weight, for the three exact cases.
    let rule = gauss(24);
    let slider = lift_of_odd_gap(&|x| inverse_transform(&|k| 2.0 * PI / k, 1.0, x, &rule));
    assert!((slider - 3.0 * PI * PI / 8.0).abs() < 3e-11, "{slider}");
    let winkler = lift_of_odd_gap(&p0);
    assert!((winkler - 3.0 * PI / 8.0).abs() < 1e-14);
    let thin = lift_of_odd_gap(&|x| inverse_transform(&|k| k * k, 1.0, x, &rule));
    assert!((thin - 45.0 * PI / 16.0).abs() < 1e-11, "{thin}");
}

#[test]
fn incompressible_coefficient_agrees_with_the_x_space_method_at_every_decade() {
    for zeta in ZETAS {
        let c = IncompressibleLayer::new(zeta).unwrap().lift_coefficient();
        let x = x_space_incompressible(zeta);
        let rel = (c.value() - x).abs() / c.value();
        assert!(
            rel < 1e-10,
            "ζ = {zeta}: wavenumber {c:?}, x-space {x}, rel {rel:e}"
        );
        // The claimed bound is below the relative target and is not violated.
        assert!(c.error() < 1e-10 * c.value(), "ζ = {zeta}: {c:?}");
        assert!(
            (c.value() - x).abs() <= c.error() + 1e-11 * c.value(),
            "ζ = {zeta}: {c:?} vs {x}"
        );
    }
}

#[test]
// The references are quoted to the digits they were computed with.
#[allow(clippy::excessive_precision)]
fn incompressible_coefficient_matches_30_digit_reference_values() {
    // Computed independently with mpmath (30 digits, tanh-sinh quadrature) from the same
    // integral π²∫k³e^{−2k}φ(2ζk)dk.
    for (zeta, reference) in [
        (1e-3, 3.70100838647732800739050150497e-8),
        (0.1, 0.0301806227279869076105535082905),
        (1.0, 2.1079812878915833657883443213),
        (10.0, 3.6958430084529034912917081098),
        (1e3, 3.70110165031629693145098858922),
    ] {
        let c = IncompressibleLayer::new(zeta).unwrap().lift_coefficient();
        let err = (c.value() - reference).abs();
        assert!(err <= c.error(), "ζ = {zeta}: {c:?}, true error {err:e}");
        assert!(err < 1e-12 * reference, "ζ = {zeta}: {err:e}");
    }
}

#[test]
// The references are quoted to the digits they were computed with.
#[allow(clippy::excessive_precision)]
fn incompressible_limits_at_both_ends() {
    // Thin, ζ → 0: (15π²/4)ζ³ − (189π²/2)ζ⁵ + …, with rational coefficients.
    let a = incompressible::thin_series(3);
    assert_eq!(a[0], Rational::ratio(15, 4));
    // …which is the thin incompressible response −(4π/3)ζ³p″ with its exact L₁ = 45π/16:
    // (15π²/4)ζ³ = (4π/3)ζ³ · 45π/16.
    let thin = exact_first_order(&ThinIncompressible).unwrap().lift1;
    assert_eq!(&(thin.coeff() * &Rational::ratio(4, 3)), &a[0]);
    let c = IncompressibleLayer::new(1e-3)
        .unwrap()
        .lift_coefficient()
        .value();
    assert!((c / (4.0 * PI / 3.0 * 1e-9) / (45.0 * PI / 16.0) - 1.0).abs() < 3e-5);
    assert_eq!(a[1], Rational::ratio(-189, 2));
    for zeta in [1e-3, 3e-3, 1e-2] {
        let c = IncompressibleLayer::new(zeta).unwrap().lift_coefficient();
        let three = thin_expansion(zeta, 2);
        let next = (a[2].to_f64() * zeta.powi(7) * PI * PI).abs();
        assert!(
            (c.value() - three).abs() < 2.0 * next + c.error(),
            "ζ = {zeta}"
        );
        // …and the two-term law alone is off by about the third term.
        assert!(
            (c.value() - 15.0 * PI * PI / 4.0 * zeta.powi(3)).abs()
                > 0.5 * 94.5 * PI * PI * zeta.powi(5)
        );
    }
    // Thick, ζ → ∞: 3π²/8 (1 − (m₃/6)/ζ⁴) + O(ζ⁻⁵), m₃/6 = 25.0636…, not the paper's 30.
    let m3 = incompressible::thick_moment(3);
    assert!(
        (m3.value() / 6.0 - 25.063_660_158_376_08).abs() < 1e-12,
        "{m3:?}"
    );
    assert!(m3.error() < 1e-11);
    for zeta in [100.0, 1e3] {
        let c = IncompressibleLayer::new(zeta).unwrap().lift_coefficient();
        let approx = thick_expansion(zeta, 2);
        let next = 200.0 * PI * PI * 1e3 / zeta.powi(7);
        assert!(
            (c.value() - approx).abs() < next + c.error(),
            "ζ = {zeta}: {} vs {approx}",
            c.value()
        );
        let coefficient = (1.0 - c.value() / (3.0 * PI * PI / 8.0)) * zeta.powi(4);
        assert!(
            (coefficient - 25.06).abs() < 0.2 * 1e3 / zeta,
            "ζ = {zeta}: {coefficient}"
        );
        assert!((coefficient - 30.0).abs() > 4.0);
    }
    // The paper's 30 is what the kernel approximated as in its eq. (6.13) gives:
    // 2∫u³(1 + u + u²/2)e^{−u}du = 2(6 + 24 + 60) = 180 = 6·30.
    let rule = gauss(24);
    let edges: Vec<f64> = (0..=40).map(|i| 5.0 * i as f64).collect();
    let approx = panels(
        &|u| 2.0 * u.powi(3) * (1.0 + u + u * u / 2.0) * (-u).exp(),
        &edges,
        &rule,
    );
    assert!((approx - 180.0).abs() < 1e-9);
}

#[test]
fn incompressible_kernel_neither_cancels_nor_overflows() {
    // Small u: sinh u − u computed naively loses everything; the series does not.
    let naive = |u: f64| (u.sinh() - u) / (1.0 + u * u / 2.0 + u.cosh());
    let c: Vec<f64> = incompressible::phi_taylor(8)
        .iter()
        .map(|q| q.to_f64())
        .collect();
    for u in [1e-8f64, 1e-6, 1e-4, 1e-2, 0.1] {
        let series: f64 = (0..8).map(|j| c[j] * u.powi(2 * j as i32 + 3)).sum();
        let rel = (phi(u) - series).abs() / series;
        assert!(rel < 4e-16, "u = {u}: {} vs {series}, rel {rel:e}", phi(u));
    }
    for u in [0.5f64, 1.0, 1.9, 2.5, 10.0] {
        let rel = (phi(u) - naive(u)).abs() / phi(u);
        assert!(rel < 1e-14, "u = {u}: rel {rel:e}");
    }
    assert!(
        (naive(1e-8) * 12.0 / 1e-24 - 1.0).abs() > 0.5,
        "the test would catch cancellation"
    );
    assert!((phi(1e-8) * 12.0 / 1e-24 - 1.0).abs() < 1e-15);
    // Continuity across the switch at u = 2.
    let (a, b) = (phi(2.0 - 1e-12), phi(2.0 + 1e-12));
    assert!((a - b).abs() < 1e-12, "{a} {b}");
    assert!((phi(2.0) - naive(2.0)).abs() < 1e-15);
    // Large u: cosh overflows near 710; the scaled form is finite and tends to 1.
    assert!(naive(800.0).is_nan());
    for u in [50.0f64, 710.0, 1e4, 1e8, f64::MAX / 2.0] {
        assert!(
            phi(u).is_finite() && (phi(u) - 1.0).abs() < 1e-20_f64.max(3.0 * u * u * (-u).exp())
        );
        assert!(one_minus_phi(u).is_finite() && one_minus_phi(u) >= 0.0);
    }
    // …so the thick-layer symbol at the largest wavenumbers is finite.
    let layer = IncompressibleLayer::new(1e3).unwrap();
    assert!((layer.symbol(40.0) - 2.0 * PI / 40.0).abs() < 1e-15);
    assert!(IncompressibleLayer::new(1e6)
        .unwrap()
        .lift_coefficient()
        .value()
        .is_finite());
}

#[test]
fn poroelastic_coefficient_agrees_with_the_x_space_memory_integral() {
    for gamma in GAMMAS {
        let c = PoroelasticLayer::new(gamma, 0.0)
            .unwrap()
            .lift_coefficient();
        let x = x_space_poroelastic(gamma, 600);
        let rel = (c.value() - x).abs() / c.value();
        assert!(
            rel < 1e-10,
            "γ = {gamma}: wavenumber {c:?}, x-space {x}, rel {rel:e}"
        );
        assert!(c.error() < 1e-10 * c.value(), "γ = {gamma}: {c:?}");
    }
}

#[test]
// The references are quoted to the digits they were computed with.
#[allow(clippy::excessive_precision)]
fn poroelastic_coefficient_matches_30_digit_reference_values() {
    // mpmath, 30 digits, from 3π/8 − (4/π)∫k⁶e^{−2k}/(β² + k²)dk with a breakpoint at β.
    for (gamma, reference) in [
        (1e-4, 0.223167605923721017217937211666),
        (1e-2, 0.223361156111125761153480735388),
        (1.0, 0.733000531510928063887287265476),
        (1e2, 1.17797963264717255298357856114),
        (1e4, 1.17809723333222361995271757479),
    ] {
        let c = PoroelasticLayer::new(gamma, 0.0)
            .unwrap()
            .lift_coefficient();
        let err = (c.value() - reference).abs();
        assert!(err <= c.error(), "γ = {gamma}: {c:?}, true error {err:e}");
    }
}

#[test]
fn poroelastic_closed_form_in_sine_and_cosine_integrals() {
    // C_p = 3π/8 − (4/π)[3/4 − β²/4 + β⁴/2 − β⁵ f(2β)], f(z) = ∫₀^∞ e^{−zt}/(1+t²) dt,
    // with f by its own quadrature (graded panels in t).
    let rule = gauss(24);
    for gamma in [1e-4, 1e-2, 0.1, 1.0] {
        let b: f64 = gamma * PI * PI / 4.0;
        let z = 2.0 * b;
        let mut edges = vec![0.0];
        let mut e = 0.125f64.min(0.125 / z);
        while e < 60.0 / z + 1e6 {
            edges.push(e);
            e *= 2.0;
        }
        let f = panels(&|t| (-z * t).exp() / (1.0 + t * t), &edges, &rule);
        let closed =
            3.0 * PI / 8.0 - 4.0 / PI * (0.75 - b * b / 4.0 + b.powi(4) / 2.0 - b.powi(5) * f);
        let c = PoroelasticLayer::new(gamma, 0.0)
            .unwrap()
            .lift_coefficient();
        assert!(
            (c.value() - closed).abs() < 1e-12,
            "γ = {gamma}: {} vs {closed}",
            c.value()
        );
    }
}

#[test]
fn poroelastic_limits_and_monotonicity() {
    let c = |g: f64| PoroelasticLayer::new(g, 0.0).unwrap().lift_coefficient();
    // γ = 0 exactly: the kernel is (1 − 8/π²) p, a rescaled Winkler layer.
    let fast = c(0.0);
    assert!(
        (fast.value() - (3.0 * PI / 8.0 - 3.0 / PI)).abs() < 1e-15,
        "{fast:?}"
    );
    assert!((poroelastic::fast_limit() - 3.0 * PI / 8.0 * (1.0 - 8.0 / (PI * PI))).abs() < 1e-15);
    for g in [1e-4, 1e-3, 1e-2] {
        let e = (c(g).value() - poroelastic::small_gamma_expansion(g)).abs();
        let b = g * PI * PI / 4.0;
        assert!(
            e < 10.0 * b.powi(6) * (1.0 - b.ln()) + 1e-15,
            "γ = {g}: {e:e}"
        );
    }
    for g in [1e2, 1e3, 1e4] {
        let e = (c(g).value() - poroelastic::large_gamma_expansion(g, 3)).abs();
        let b = g * PI * PI / 4.0;
        assert!(e < 1e5 / b.powi(8) + 1e-15, "γ = {g}: {e:e}");
    }
    // Strictly increasing in γ: the paper's "increasing γ … decreasing the lift" does not hold.
    let mut last = fast.value();
    for i in -40..=40 {
        let g = 10f64.powf(i as f64 / 10.0);
        let v = c(g).value();
        assert!(v > last, "γ = {g}");
        last = v;
    }
    // (1 − α) scales the lift.
    let l = PoroelasticLayer::new(1.0, 0.3).unwrap().lift();
    assert!((l.value() - 0.7 * c(1.0).value()).abs() < 1e-15);
}

#[test]
fn parameters_out_of_range_are_refused() {
    for z in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(IncompressibleLayer::new(z).is_err(), "ζ = {z}");
    }
    for (g, a) in [
        (-1e-9, 0.0),
        (f64::NAN, 0.0),
        (f64::INFINITY, 0.0),
        (1.0, 1.0),
        (1.0, -0.1),
        (1.0, f64::NAN),
    ] {
        assert!(PoroelasticLayer::new(g, a).is_err(), "γ = {g}, α = {a}");
    }
    assert!(HalfSpace::new(0.0).is_err() && HalfSpace::new(f64::NAN).is_err());
}

// ---------------------------------------------------------------------------------------
// Soft slider, third order.

use asym::numeric::slider::{
    expansion_orders, half_space_on_grid, slider_lift3, slider_orders, GridKernel,
};

#[test]
fn spectral_orders_reproduce_the_exact_thin_layer_through_third_order() {
    // The same order equations with K[p] = p must give the exact thin-layer series.
    let exact = asym::perturb::ThinLayerSeries::derive(3, |_, _| {}).unwrap();
    let s = expansion_orders(GridKernel::Winkler, 512);
    for k in 1..=3 {
        let want = exact.lift_over_pi[k].to_f64() * PI;
        assert!(
            (s.lift[k] - want).abs() < 1e-11 * (1.0 + want.abs()),
            "L_{k}: {} vs {want}",
            s.lift[k]
        );
    }
    assert!((s.load[2] - exact.flux_constant[2].to_f64()).abs() < 1e-11);
}

/// `HalfSpace::first_order_gap` is the response of the pressure it is given (it used to return
/// the hand-derived 2πx/(1+x²) whatever the pressure): zero-mean class pressures, even and
/// odd, against the spectral half-space operator on the grid; a pressure of nonzero mean,
/// whose response carries log Y and log(1 + x²), is refused.
#[test]
fn half_space_gap_is_the_response_of_the_given_pressure() {
    use asym::response::ClassResponse;
    let t = |m: usize, c: i64| GapFunction::t_power(Rational::from(c), m);
    let odd = |coeffs: &[i64]| GapFunction::odd_part(Poly::from_i64(coeffs)).unwrap();
    let pressures = [
        // p₀ = 2x t², the rigid pressure.
        odd(&[0, 0, 2]),
        // d/dx of t³ and of x t² (zero mean by construction), and a mixed sum.
        t(3, 1).derivative(),
        odd(&[0, 0, 1]).derivative(),
        t(2, 5).add(&t(4, -3)).add(&odd(&[0, 1, 0, 7])).derivative(),
    ];
    let hs = HalfSpace::new(1000.0).unwrap();
    for p in &pressures {
        let (h, a) = hs.first_order_gap(p).unwrap();
        let (nodes, grid) = half_space_on_grid(&|x| p.eval_f64(x), 1000f64.ln(), 512);
        for (x, k) in nodes.iter().zip(&grid).step_by(7) {
            let exact = PI.powi(a as i32) * h.eval_f64(*x);
            assert!(
                (exact - k).abs() < 1e-11 * (1.0 + k.abs()),
                "p = {p:?}, x = {x}: class {exact} vs grid {k}"
            );
        }
    }
    // ∫ t² dx = π/2 ≠ 0.
    assert!(hs.first_order_gap(&t(2, 1)).is_err());
}

#[test]
fn half_space_operator_on_the_grid_matches_x_space_quadrature() {
    // K_Y[p₁] for the exact p₁ (mean 3π²/8, so the log(1+x²) and log Y parts are exercised),
    // against ∫p₁(x′) log(Y/(x − x′)²) dx′ by quadrature graded toward the log singularity.
    let p1 = |x: f64| 2.0 * PI * (1.0 - 2.0 * x * x) / (1.0 + x * x).powi(4);
    let log_y = 1000f64.ln();
    let (nodes, values) = half_space_on_grid(&p1, log_y, 512);
    let rule = gauss(24);
    for j in [200usize, 240, 255, 300, 400, 480] {
        let x = nodes[j];
        // Graded toward the log singularity at x and toward p₁'s poles at ±i (near s = 0).
        let mut edges = vec![x, 0.0];
        let mut d = 2f64.powi(-40);
        while d < 1e6 {
            edges.extend([x - d, x + d]);
            if d >= 0.125 {
                edges.extend([-d, d]);
            }
            d *= 2.0;
        }
        edges.sort_by(|a, b| a.total_cmp(b));
        let direct = panels(
            &|s| p1(s) * (log_y - 2.0 * (x - s).abs().ln()),
            &edges,
            &rule,
        );
        assert!(
            (values[j] - direct).abs() < 1e-11,
            "x = {x}: grid {} vs {direct}",
            values[j]
        );
    }
    // First order on the grid: K[p₀] = 2πx/(1+x²) and p₁ as derived exactly.
    let s = slider_orders(log_y, 512);
    for (x, p) in s.nodes.iter().zip(&s.pressure1) {
        assert!((p - p1(*x)).abs() < 1e-12, "x = {x}");
    }
    assert!((s.lift[1] - 3.0 * PI * PI / 8.0).abs() < 1e-12);
    assert!(s.lift[2].abs() < 1e-10, "L₂ = {}", s.lift[2]);
}

#[test]
fn third_order_lift_is_linear_in_log_y_with_the_exact_slope() {
    let first = exact_first_order(&HalfSpace::new(1000.0).unwrap()).unwrap();
    let slope = asym::scene::soft_slider::log_y_slope(&first.lift1).to_f64();
    assert!((slope + 27.0 * PI.powi(4) / 64.0).abs() < 1e-12);
    let l: Vec<_> = [0.0, 3.0, 1000f64.ln()]
        .iter()
        .map(|&ly| slider_lift3(ly))
        .collect();
    for (e, ly) in l.iter().zip([0.0, 3.0, 1000f64.ln()]).skip(1) {
        let predicted = l[0].value() + slope * ly;
        assert!(
            (e.value() - predicted).abs() <= e.error() + l[0].error(),
            "log Y = {ly}: {e:?} vs {predicted}"
        );
    }
    // The estimate covers the change to a grid finer than any of its three.
    for e in &l {
        assert!(e.error() < 1e-7 * e.value().abs(), "{e:?}");
    }
    let finer = slider_orders(0.0, 16384).lift[3];
    assert!(
        (finer - l[0].value()).abs() <= l[0].error(),
        "{finer} vs {:?}",
        l[0]
    );
    // Y = 1000, the paper's value.
    assert!((l[2].value() + 355.835_325_5).abs() < 1e-6, "{:?}", l[2]);
    assert!((l[0].value() + 71.964_850_569).abs() < 2e-9, "{:?}", l[0]);
}

// ---------------------------------------------------------------------------------------
// The command line.

use crate::asym;

#[test]
fn bad_kernel_parameters_exit_2_naming_value_flag_and_range() {
    for (args, needles) in [
        (
            vec!["incompressible", "--zeta", "0"],
            vec!["0 is out of range", "--zeta", "a number > 0"],
        ),
        (
            vec!["incompressible", "--zeta", "-1"],
            vec!["-1 is out of range", "a number > 0"],
        ),
        (
            vec!["incompressible", "--zeta", "NaN"],
            vec!["NaN is not finite"],
        ),
        (
            vec!["incompressible", "--zeta", "inf"],
            vec!["inf is not finite"],
        ),
        (
            vec!["incompressible", "--zeta", "abc"],
            vec!["\"abc\" is not a number"],
        ),
        (
            vec!["incompressible", "--zeta", "10..1"],
            vec!["reversed", "A..B"],
        ),
        (vec!["incompressible", "--zeta", "1..1"], vec!["empty"]),
        (vec!["incompressible", "--zeta", "1.."], vec!["not a range"]),
        (
            vec!["incompressible", "--zeta", "0..1"],
            vec!["out of range"],
        ),
        (
            vec!["incompressible", "--zeta", "1e-3..1e3", "--points", "1"],
            vec!["--points", "from 2 to 10000"],
        ),
        (
            vec!["incompressible", "--zeta", "1", "--points", "5"],
            vec!["need a range"],
        ),
        (
            vec!["incompressible", "--zeta", "1", "--plot", "x.svg"],
            vec!["need a range"],
        ),
        (
            vec!["poroelastic", "--gamma", "-1"],
            vec!["-1 is out of range", "--gamma", "a number ≥ 0"],
        ),
        (vec!["poroelastic", "--gamma=-1e-300"], vec!["out of range"]),
        (vec!["poroelastic", "--gamma", "-1e-3"], vec!["-1"]),
        (
            vec!["poroelastic", "--gamma", "1", "--alpha", "1"],
            vec!["--alpha", "a number in [0, 1)"],
        ),
        (
            vec!["poroelastic", "--gamma", "1", "--alpha", "-0.1"],
            vec!["out of range", "[0, 1)"],
        ),
        (
            vec!["poroelastic", "--gamma", "1", "--alpha", "nan"],
            vec!["not finite"],
        ),
        (
            vec!["poroelastic", "--gamma", "1e4..1e-4"],
            vec!["reversed"],
        ),
        (vec!["soft-slider", "--y", "0"], vec!["--y", "a number > 0"]),
        (vec!["soft-slider", "--y", "-5"], vec!["-5 is out of range"]),
        (vec!["soft-slider", "--y", "infinity"], vec!["not finite"]),
    ] {
        let mut full = vec!["derive"];
        full.extend(args.iter());
        let out = asym(&full);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        for n in needles {
            assert!(err.contains(n), "{args:?}: {err} should contain {n}");
        }
        assert!(!err.contains("panicked"), "{err}");
    }
}

#[test]
fn json_carries_value_and_error_for_every_numeric_coefficient() {
    let out = asym(&[
        "derive",
        "incompressible",
        "--zeta",
        "1",
        "--format",
        "json",
    ]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let l1 = &v["series"]["lift"]["entries"][1];
    assert!(l1["exact"].is_null());
    let direct = IncompressibleLayer::new(1.0).unwrap().lift_coefficient();
    assert_eq!(l1["value"].as_f64().unwrap(), direct.value());
    assert!(l1["error"].as_f64().unwrap() > 0.0 && l1["error"].as_f64().unwrap() < 1e-12);
    assert_eq!(
        v["series"]["lift"]["entries"][0]["error"].as_f64(),
        Some(0.0)
    );

    let out = asym(&[
        "derive",
        "poroelastic",
        "--gamma",
        "1e-4..1e4",
        "--points",
        "5",
        "--alpha",
        "0.5",
        "--format",
        "json",
    ]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = v["tables"]["sweep"]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 5);
    assert_eq!(rows[0]["gamma"].as_f64(), Some(1e-4));
    assert_eq!(rows[4]["gamma"].as_f64(), Some(1e4));
    for r in rows {
        let (c, e, l) = (
            r["C_p"]["value"].as_f64().unwrap(),
            r["C_p"]["error"].as_f64().unwrap(),
            r["lift"]["value"].as_f64().unwrap(),
        );
        assert!(e > 0.0 && e < 1e-12 * c.max(1.0));
        assert!((l - 0.5 * c).abs() < 1e-15);
    }

    let out = asym(&["derive", "soft-slider", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        v["series"]["lift"]["entries"][1]["exact"].as_str(),
        Some("3*pi**2/8")
    );
    let l3 = &v["series"]["lift"]["entries"][3];
    assert!(l3["exact"].is_null() && l3["error"].as_f64().unwrap() > 0.0);
    let slope = v["records"]["third_order"]["values"]["log_y_slope"]
        .as_f64()
        .unwrap();
    assert!((slope + 27.0 * PI.powi(4) / 64.0).abs() < 1e-13);
}

#[test]
fn sweeps_write_a_plot_with_the_asymptotes() {
    let dir = tempfile::tempdir().unwrap();
    for (scene, flag, range, needles) in [
        (
            "incompressible",
            "--zeta",
            "1e-3..1e3",
            vec![
                "C_i(ζ)",
                "thin: (15π²/4) ζ³",
                "thick: (3π²/8)(1 − 25.06/ζ⁴)",
            ],
        ),
        (
            "poroelastic",
            "--gamma",
            "1e-4..1e4",
            vec!["C_p(γ)", "γ → 0", "γ → ∞"],
        ),
    ] {
        let path = dir.path().join(format!("{scene}.svg"));
        let out = asym(&[
            "derive",
            scene,
            flag,
            range,
            "--points",
            "13",
            "--plot",
            path.to_str().unwrap(),
        ]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        for n in needles {
            assert!(svg.contains(n), "{scene}: {n}");
        }
        // The table went to standard output.
        let text = String::from_utf8_lossy(&out.stdout);
        assert_eq!(
            text.lines()
                .filter(|l| l.trim_start().starts_with(|c: char| c.is_ascii_digit()))
                .count(),
            13,
            "{text}"
        );
    }
}

// ---------------------------------------------------------------------------------------
// What a user reads. Long decimals are cut to 7 digits (their last places could move with
// the platform's libm); the values themselves are tested against tolerances above.

#[test]
fn soft_slider_text() {
    crate::masked_snapshot("soft_slider_text", &["derive", "soft-slider"]);
}

#[test]
fn incompressible_latex_and_json() {
    crate::masked_snapshot(
        "incompressible_latex",
        &[
            "derive",
            "incompressible",
            "--zeta",
            "1",
            "--format",
            "latex",
        ],
    );
    crate::masked_snapshot(
        "incompressible_sweep_json",
        &[
            "derive",
            "incompressible",
            "--zeta",
            "0.01..100",
            "--points",
            "5",
            "--format",
            "json",
        ],
    );
}

#[test]
fn poroelastic_text_and_sweep_markdown() {
    crate::masked_snapshot(
        "poroelastic_text",
        &["derive", "poroelastic", "--gamma", "1", "--alpha", "0.25"],
    );
    crate::masked_snapshot(
        "poroelastic_sweep_markdown",
        &[
            "derive",
            "poroelastic",
            "--gamma",
            "1e-2..1e2",
            "--points",
            "5",
            "--format",
            "markdown",
        ],
    );
}

// ---------------------------------------------------------------------------------------
// The incompressible kernel itself, re-derived: a Fourier mode of the bonded layer.

/// Solves a 4×4 system by Gaussian elimination with partial pivoting.
fn solve4(mut a: [[f64; 5]; 4]) -> [f64; 4] {
    for c in 0..4 {
        let p = (c..4)
            .max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))
            .unwrap();
        a.swap(c, p);
        let pivot = a[c];
        for (r, row) in a.iter_mut().enumerate() {
            if r != c {
                let m = row[c] / pivot[c];
                for (x, p) in row.iter_mut().zip(pivot).skip(c) {
                    *x -= m * p;
                }
            }
        }
    }
    [
        a[0][4] / a[0][0],
        a[1][4] / a[1][1],
        a[2][4] / a[2][2],
        a[3][4] / a[3][3],
    ]
}

#[test]
fn incompressible_kernel_is_the_surface_response_of_a_bonded_layer() {
    // Plane strain, incompressible, mode e^{ikx}: u_x = i u_z′/k, p = G(u_z‴ − k²u_z′)/k², and
    // u_z is biharmonic: u_z = a cosh kz + b sinh kz + c z cosh kz + d z sinh kz on −H < z < 0.
    // Bonded base u = 0 at z = −H; top free of shear (u_z″ + k²u_z = 0) with σ_zz = −f.
    // The paper's eq. (6.7) then claims u_z(0) = f(2Hk − sinh 2Hk)/(2Gk(1 + 2H²k² + cosh 2Hk)).
    let (g, f) = (1.0f64, 1.0f64);
    for (k, h) in [
        (0.3f64, 0.5f64),
        (1.0, 1.0),
        (2.0, 0.7),
        (0.05, 3.0),
        (5.0, 2.0),
        (1.0, 0.01),
    ] {
        let z = -h;
        let (ch, sh) = ((k * z).cosh(), (k * z).sinh());
        // Values and first derivatives of the four basis functions at z = −H.
        let val = [ch, sh, z * ch, z * sh];
        let der = [k * sh, k * ch, ch + k * z * sh, sh + k * z * ch];
        // At z = 0: (u, u′, u″, u‴) of each basis function.
        let at0 = [
            [1.0, 0.0, k * k, 0.0],
            [0.0, k, 0.0, k.powi(3)],
            [0.0, 1.0, 0.0, 3.0 * k * k],
            [0.0, 0.0, 2.0 * k, 0.0],
        ];
        let mut m = [[0.0; 5]; 4];
        for j in 0..4 {
            m[0][j] = val[j];
            m[1][j] = der[j];
            m[2][j] = at0[j][2] + k * k * at0[j][0];
            m[3][j] = -(at0[j][3] - k * k * at0[j][1]) / (k * k) + 2.0 * at0[j][1];
        }
        m[3][4] = -f / g;
        let c = solve4(m);
        let surface: f64 = (0..4).map(|j| c[j] * at0[j][0]).sum();
        let u = 2.0 * h * k;
        let paper = f * (u - u.sinh()) / (2.0 * g * k * (1.0 + u * u / 2.0 + u.cosh()));
        assert!(
            (surface - paper).abs() < 1e-12 * paper.abs().max(1e-300),
            "k = {k}, H = {h}: {surface} vs {paper}"
        );
        // …which is −φ(2Hk)/(2Gk): the symbol 2πφ(2ζk)/k in the paper's scalings.
        assert!((surface + phi(u) / (2.0 * g * k)).abs() < 1e-12 * paper.abs());
    }
}

/// `--maximum`: the slider's maximum lift by full nonlinear solves (no expansion in η), with
/// its bound, against the paper's η_max = 0.25 at Y = 1000. The solver itself is checked
/// against the order-by-order expansion at small η (unit test in numeric::slider).
#[test]
fn soft_slider_maximum_by_full_solves() {
    let out = asym(&["derive", "soft-slider", "--maximum", "--format", "json"]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let m = &v["records"]["maximum"]["values"];
    let (eta, err) = (
        m["eta"]["value"].as_f64().unwrap(),
        m["eta"]["error"].as_f64().unwrap(),
    );
    assert!((0.2527..0.2529).contains(&eta), "{m}");
    assert!(err > 0.0 && err < 1e-4, "{m}");
    assert!(
        m["curvature"]["value"].as_f64().unwrap() < 0.0,
        "a maximum: {m}"
    );
    let lift = m["lift"]["value"].as_f64().unwrap();
    assert!((0.2585..0.2586).contains(&lift), "{m}");
    // The paper's η_max = 0.25 as data, the verdict computed from our estimate.
    let check = v["checks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["statement"].as_str().unwrap().contains("η_max"))
        .expect("the η_max check");
    assert_eq!(check["verdict"], "agrees", "{check}");
    assert_eq!(check["error_kind"], "estimate", "{check}");
}
