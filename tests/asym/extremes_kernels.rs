//! The kernels and the soft slider at the extremes of their domains (issue 12, items 2, 5, 12).
//!
//! γ, α, ζ and Y are drawn log-uniformly over each whole declared domain, plus every domain
//! edge; each coefficient is compared with a reference that shares no code with the value
//! (the test's own Gauss–Legendre rule and panels, expansions with their remainders), and must
//! be finite and within its stated error (plus the reference's own rounding). `PROPTEST_CASES`
//! raises the number of random cases (default 16 per property).

use crate::asym;
use crate::kernels::{gauss, panels};
use asym::numeric::slider::slider_lift3;
use asym::response::incompressible::{BelowDoubleRange, ZETA_MIN};
use asym::response::poroelastic::SERIES_BELOW_BETA;
use asym::response::{IncompressibleLayer, PoroelasticLayer, Response};
use proptest::prelude::*;
use std::f64::consts::PI;
use std::sync::OnceLock;

const EPS: f64 = f64::EPSILON;

fn rule24() -> &'static [(f64, f64)] {
    static R: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    R.get_or_init(|| gauss(24))
}

/// A value, its stated error, a reference and the reference's own uncertainty: finite, and
/// within the stated error. Returns |truth − value| / stated error.
fn within(what: &str, value: f64, error: f64, reference: f64, reference_error: f64) -> f64 {
    assert!(
        value.is_finite() && error.is_finite() && error >= 0.0,
        "{what}: {value} ± {error}"
    );
    let off = (value - reference).abs();
    assert!(
        off <= error + reference_error,
        "{what}: {value} ± {error:e}, reference {reference} ± {reference_error:e}: off by {off:e}"
    );
    if error > 0.0 {
        off / error
    } else {
        0.0
    }
}

// ---------------------------------------------------------------------------------------
// Poroelastic: C_p(γ) = 3π/8 − (4/π) I(β), I(β) = ∫₀^∞ k⁶e^{−2k}/(β² + k²) dk, β = γπ²/4.

/// f(z) = ∫₀^∞ e^{−zt}/(1 + t²) dt by panels doubling from t = 1/8 out to 60/z.
fn laplace_of_lorentzian(z: f64) -> f64 {
    if z < 1e-200 {
        // f(z) = π/2 − O(z log z): it multiplies β⁵ < 1e-1000 here.
        return PI / 2.0;
    }
    let mut edges = vec![0.0];
    let mut e = 0.125f64.min(0.125 / z);
    while e < 60.0 / z + 1e6 {
        edges.push(e);
        e *= 2.0;
    }
    panels(&|t| (-z * t).exp() / (1.0 + t * t), &edges, rule24())
}

/// C_p(γ) and its own uncertainty, by a method chosen for β:
/// - β ≤ 1: the exact form 3π/8 − (4/π)[3/4 − β²/4 + β⁴/2 − β⁵f(2β)] (no cancellation there);
/// - 1 < β < 10³: the integral I(β) on uniform panels of width 1/2 up to k = 40 (poles at
///   k = ±iβ are further away than the panel width);
/// - β ≥ 10³: 1/(β² + k²) = Σ_{j<5} (−1)^j k^{2j}/β^{2j+2} + R, |R| ≤ k^{10}/β^{12}, so
///   I = Σ_{j<5} (−1)^j (2j+6)!/(2^{2j+7}β^{2j+2}) ± 16!/(2^{17}β^{12}) (proved).
fn poroelastic_reference(gamma: f64) -> (f64, f64) {
    let b = gamma * PI * PI / 4.0;
    let c0 = 3.0 * PI / 8.0;
    if b <= 1.0 {
        let f = laplace_of_lorentzian(2.0 * b);
        let terms = [0.75, b * b / 4.0, b.powi(4) / 2.0, b.powi(5) * f];
        let bracket = terms[0] - terms[1] + terms[2] - terms[3];
        let value = c0 - 4.0 / PI * bracket;
        let size: f64 = terms.iter().sum::<f64>() * 4.0 / PI + c0;
        (value, 4.0 * EPS * size + 1e-14 * terms[3])
    } else if b < 1e3 {
        let edges: Vec<f64> = (0..=80).map(|i| 0.5 * i as f64).collect();
        let i = panels(
            &|k| k.powi(6) * (-2.0 * k).exp() / (b * b + k * k),
            &edges,
            rule24(),
        );
        (c0 - 4.0 / PI * i, 4.0 * EPS * (c0 + 4.0 / PI * i))
    } else {
        let fact = |n: u32| (1..=n).map(f64::from).product::<f64>();
        let mut i = 0.0;
        for j in 0..5u32 {
            let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
            let n = 2 * j + 6;
            // (2j+6)!/2^{2j+7} β^{−2j−2}, with β^{−2} first (β² may overflow).
            i += sign * fact(n) / 2f64.powi(n as i32 + 1) * (1.0 / b).powi(2 * j as i32 + 2);
        }
        let remainder = 4.0 / PI * fact(16) / 2f64.powi(17) * (1.0 / b).powi(12);
        (c0 - 4.0 / PI * i, remainder + 4.0 * EPS * c0)
    }
}

fn check_poroelastic(gamma: f64) -> f64 {
    let c = PoroelasticLayer::new(gamma, 0.0)
        .unwrap()
        .lift_coefficient();
    let (r, re) = poroelastic_reference(gamma);
    within(&format!("C_p(γ = {gamma:e})"), c.value(), c.error(), r, re)
}

/// The lift (1 − α)C_p with the solid fraction `solid` = 1 − α.
fn check_poroelastic_lift(gamma: f64, solid: f64) -> f64 {
    let alpha = 1.0 - solid;
    let l = PoroelasticLayer::from_fractions(gamma, alpha, solid)
        .unwrap()
        .lift();
    let (r, re) = poroelastic_reference(gamma);
    within(
        &format!("(1 − α)C_p at γ = {gamma:e}, 1 − α = {solid:e}"),
        l.value(),
        l.error(),
        solid * r,
        solid * re + EPS * solid * r,
    )
}

/// The edges of γ's domain [0, ∞) in `f64`, and both sides of the switch to the series.
fn gamma_edges() -> Vec<f64> {
    let switch = SERIES_BELOW_BETA * 4.0 / (PI * PI);
    vec![
        0.0,
        5e-324,
        f64::MIN_POSITIVE,
        1e-200,
        1e-160,
        switch * (1.0 - 1e-15),
        switch * (1.0 + 1e-15),
        1.0,
        1e154,
        1e300,
        f64::MAX,
    ]
}

// ---------------------------------------------------------------------------------------
// Incompressible: C_i(ζ) = π²∫₀^∞ k³e^{−2k}φ(2ζk) dk, φ(u) = (sinh u − u)/(1 + u²/2 + cosh u).

/// φ written out: Maclaurin series of sinh u − u below u = 1, the plain quotient up to 30,
/// and 1 − φ = 2e^{−u}(1 + u + u²/2 + e^{−u})/(1 + e^{−2u} + (2 + u²)e^{−u}) beyond.
fn phi_reference(u: f64) -> f64 {
    if u < 1.0 {
        let (mut term, mut sum, mut n) = (u * u * u / 6.0, 0.0, 1);
        while term > 1e-18 * sum || sum == 0.0 && term > 0.0 {
            sum += term;
            term *= u * u / (((2 * n + 2) * (2 * n + 3)) as f64);
            n += 1;
        }
        sum / (1.0 + u * u / 2.0 + u.cosh())
    } else if u < 30.0 {
        (u.sinh() - u) / (1.0 + u * u / 2.0 + u.cosh())
    } else if u < 700.0 {
        let e = (-u).exp();
        1.0 - 2.0 * e * (1.0 + u + u * u / 2.0 + e) / (1.0 + e * e + (2.0 + u * u) * e)
    } else {
        1.0
    }
}

/// m_n = ∫₀^∞ u^n(1 − φ(u)) du, on unit panels up to u = 200.
fn thick_moment_reference(n: i32) -> f64 {
    let edges: Vec<f64> = (0..=200).map(f64::from).collect();
    panels(&|u| u.powi(n) * (1.0 - phi_reference(u)), &edges, rule24())
}

fn thick_moments() -> &'static [f64; 4] {
    static M: OnceLock<[f64; 4]> = OnceLock::new();
    M.get_or_init(|| [3, 4, 5, 6].map(thick_moment_reference))
}

/// C_i(ζ) and its uncertainty: for ζ ≥ 10⁴ the thick expansion
/// 3π²/8 − (π²/16)(m₃/ζ⁴ − m₄/ζ⁵ + m₅/(2ζ⁶)) ± (π²/16) m₆/(6ζ⁷) (an estimate: the first omitted
/// term); below, the integral on panels doubling from k = min(1, 1/(2ζ))/32 up to 1, then
/// of width 1/2 up to 40.
fn incompressible_reference(zeta: f64) -> (f64, f64) {
    if zeta >= 1e4 {
        let m = thick_moments();
        let s = m[0] / zeta.powi(4) - m[1] / zeta.powi(5) + m[2] / (2.0 * zeta.powi(6));
        let half_space = 3.0 * PI * PI / 8.0;
        let next = PI * PI / 16.0 * m[3] / (6.0 * zeta.powi(7));
        return (
            half_space - PI * PI / 16.0 * s,
            next + 4.0 * EPS * half_space,
        );
    }
    let mut edges = vec![0.0];
    let mut e = (1.0f64).min(0.5 / zeta) / 32.0;
    while e < 1.0 {
        edges.push(e);
        e *= 2.0;
    }
    edges.extend((2..=80).map(|i| 0.5 * i as f64));
    let v = PI
        * PI
        * panels(
            &|k| k.powi(3) * (-2.0 * k).exp() * phi_reference(2.0 * zeta * k),
            &edges,
            rule24(),
        );
    (v, 8.0 * EPS * v)
}

fn check_incompressible(zeta: f64) -> f64 {
    let layer = IncompressibleLayer::new(zeta).unwrap();
    if zeta < ZETA_MIN {
        assert_eq!(
            layer.checked_lift_coefficient(),
            Err(BelowDoubleRange { zeta }),
            "ζ = {zeta:e}"
        );
        return 0.0;
    }
    let c = layer.checked_lift_coefficient().unwrap();
    let (r, re) = incompressible_reference(zeta);
    within(&format!("C_i(ζ = {zeta:e})"), c.value(), c.error(), r, re)
}

fn zeta_edges() -> Vec<f64> {
    vec![
        5e-324,
        1e-200,
        ZETA_MIN * (1.0 - 1e-15),
        ZETA_MIN,
        1e-30,
        1e-6,
        0.5,
        1e4,
        1e154,
        1e300,
        f64::MAX,
    ]
}

// ---------------------------------------------------------------------------------------
// Soft slider: L₃(Y) = L₃(1) − (27π⁴/64) log Y exactly, so every Y is checked against the
// intercept and the exact slope; L₁ = 3π²/8 by the wavenumber integral.

fn intercept() -> &'static (f64, f64) {
    static A: OnceLock<(f64, f64)> = OnceLock::new();
    A.get_or_init(|| {
        let a = slider_lift3(0.0);
        (a.value(), a.error())
    })
}

fn check_slider(y: f64) -> f64 {
    let l = slider_lift3(y.ln());
    let &(a, ae) = intercept();
    let slope = -27.0 * PI.powi(4) / 64.0;
    let reference = a + slope * y.ln();
    // The reference carries L₃(1)'s own error (1.3e-11), as large as L₃(Y)'s: the ratio is
    // to the two together.
    let reference_error = ae + 4.0 * EPS * (slope * y.ln()).abs();
    let r3 = within(
        &format!("L₃(Y = {y:e})"),
        l.value(),
        l.error(),
        reference,
        reference_error,
    ) * l.error()
        / (l.error() + reference_error);
    let l1 = asym::response::HalfSpace::new(y)
        .unwrap()
        .first_order_lift();
    let r1 = within(
        &format!("L₁(Y = {y:e})"),
        l1.value(),
        l1.error(),
        3.0 * PI * PI / 8.0,
        EPS * 4.0,
    );
    r3.max(r1)
}

fn y_edges() -> Vec<f64> {
    vec![5e-324, 1e-300, 1.0, 1e300, f64::MAX]
}

// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(crate::proptest_config(16))]

    #[test]
    fn poroelastic_coefficient_over_the_whole_gamma_domain(gamma in crate::log_uniform(5e-324, f64::MAX)) {
        check_poroelastic(gamma);
    }

    #[test]
    fn poroelastic_lift_with_the_solid_fraction_down_to_1e_300(
        gamma in crate::log_uniform(1e-6, 1e6),
        solid in crate::log_uniform(1e-300, 1.0),
    ) {
        check_poroelastic_lift(gamma, solid);
    }

    #[test]
    fn incompressible_coefficient_over_the_whole_zeta_domain(zeta in crate::log_uniform(5e-324, f64::MAX)) {
        check_incompressible(zeta);
    }

    #[test]
    fn slider_third_order_over_the_whole_y_domain(y in crate::log_uniform(5e-324, f64::MAX)) {
        check_slider(y);
    }
}

#[test]
fn every_domain_edge_is_right_to_its_stated_error() {
    for g in gamma_edges() {
        check_poroelastic(g);
        check_poroelastic_lift(g, 1e-300);
        check_poroelastic_lift(g, 1.0);
    }
    for z in zeta_edges() {
        check_incompressible(z);
    }
    for y in y_edges() {
        check_slider(y);
    }
}

/// Item 2: below γ ≈ 1e-160 the quadrature's β² + k² underflowed (L₁ = NaN, JSON null),
/// and at γ = 5e-324 the panel doubling started from 0 and never ended.
#[test]
fn poroelastic_gamma_near_zero_is_finite_and_right() {
    for g in ["1e-200", "1e-170", "5e-324"] {
        let out = asym(&["derive", "poroelastic", "--gamma", g, "--format", "json"]);
        assert_eq!(out.status.code(), Some(0), "γ = {g}");
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let l1 = &v["series"]["lift"]["entries"][1];
        let (value, error) = (l1["value"].as_f64(), l1["error"].as_f64());
        let (value, error) = (value.expect("a number"), error.expect("a number"));
        let (r, re) = poroelastic_reference(g.parse().unwrap());
        assert!((value - r).abs() <= error + re, "γ = {g}: {l1}");
        // The record's title names γ compactly (it printed 200 zeros).
        let text = asym(&["derive", "poroelastic", "--gamma", g]);
        let text = String::from_utf8_lossy(&text.stdout);
        assert!(
            text.contains(&format!("at γ = {g}, and")),
            "γ = {g}: {text}"
        );
    }
    let out = asym(&[
        "derive",
        "poroelastic",
        "--gamma",
        "5e-324..1e-300",
        "--points",
        "3",
    ]);
    assert_eq!(out.status.code(), Some(0));
    assert!(!String::from_utf8_lossy(&out.stdout).contains("NaN"));
}

/// Item 2 (α near 1): 1 − α from the exact decimal, not from the nearest f64 to α
/// (1 − fl(0.9999999999999999) = 1.11e-16, 11 % off); α = 1 − 1e-17, whose f64 is 1, is
/// accepted; α = 1 is still refused.
#[test]
fn poroelastic_alpha_near_one_scales_by_the_exact_solid_fraction() {
    let c = PoroelasticLayer::new(1.0, 0.0)
        .unwrap()
        .lift_coefficient()
        .value();
    for (alpha, solid) in [
        ("0.9999999999999999", 1e-16),
        ("0.99999999999999999", 1e-17),
    ] {
        let out = asym(&[
            "derive",
            "poroelastic",
            "--gamma",
            "1",
            "--alpha",
            alpha,
            "--format",
            "json",
        ]);
        assert_eq!(out.status.code(), Some(0), "α = {alpha}");
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let l1 = v["series"]["lift"]["entries"][1]["value"].as_f64().unwrap();
        let err = v["series"]["lift"]["entries"][1]["error"].as_f64().unwrap();
        assert!(
            (l1 - solid * c).abs() <= err,
            "α = {alpha}: {l1:e} ± {err:e}"
        );
    }
    let out = asym(&["derive", "poroelastic", "--gamma", "1", "--alpha", "1"]);
    assert_eq!(out.status.code(), Some(2));
}

/// ζ below 1e-100 exits 1 with the thin-layer value and what would help; 1e-6 is right to its
/// error (the old tail bound, 6e-30, exceeded C_i itself below ζ ≈ 1e-4 relative to it).
#[test]
fn incompressible_thin_layers_are_right_or_refused_with_the_reason() {
    let out = asym(&["derive", "incompressible", "--zeta", "1e-300"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("3.70e-899") && err.contains("ζ ≥ 1e-100"),
        "{err}"
    );
    for z in [1e-6, 1e-30, 1e-100] {
        let c = IncompressibleLayer::new(z).unwrap().lift_coefficient();
        assert!(c.error() < 1e-14 * c.value(), "ζ = {z:e}: {c:?}");
        check_incompressible(z);
    }
}

/// Item 5: at Y = 1 the lift increases until the solutions end (η ≈ 1.9); the old search
/// reported the end of its bracket, η = 1, as the maximum (with d²L/dη² > 0).
#[test]
fn soft_slider_without_an_interior_maximum_exits_1() {
    let out = asym(&["derive", "soft-slider", "--y", "1", "--maximum"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no interior maximum"), "{err}");
    assert!(out.stdout.is_empty());
}

/// The worst ratio of true to stated error over many log-uniform cases per command (for the
/// slider's L₃, to the stated errors of L₃(Y) and L₃(1) together; run with
/// `--ignored --nocapture`; the figures go in the report).
#[test]
#[ignore]
fn survey_of_error_ratios() {
    let n: usize = std::env::var("SURVEY_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(2000);
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut uniform = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut draw = |lo: f64, hi: f64| {
        let u = lo.ln() + (hi.ln() - lo.ln()) * uniform();
        u.exp().clamp(lo, hi)
    };
    let mut worst = [0.0f64; 4];
    for i in 0..n {
        worst[0] = worst[0].max(check_poroelastic(draw(5e-324, f64::MAX)));
        worst[1] = worst[1].max(check_poroelastic_lift(draw(1e-6, 1e6), draw(1e-300, 1.0)));
        worst[2] = worst[2].max(check_incompressible(draw(5e-324, f64::MAX)));
        if i % 20 == 0 {
            worst[3] = worst[3].max(check_slider(draw(5e-324, f64::MAX)));
        }
    }
    println!(
        "{n} cases: worst |truth − value|/stated: C_p {:.3}, (1−α)C_p {:.3}, C_i {:.3}; {} slider cases: {:.3}",
        worst[0],
        worst[1],
        worst[2],
        n.div_ceil(20),
        worst[3]
    );
}
