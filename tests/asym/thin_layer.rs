//! The thin-layer engine against the paper's closed forms and its own identities.

use asym::exact::{GapFunction, Poly, Rational};
use asym::perturb::ThinLayerSeries;
use std::sync::OnceLock;

/// One expansion shared by the tests of this module (order 40: every identity below is
/// checked through it).
fn series() -> &'static ThinLayerSeries {
    static S: OnceLock<ThinLayerSeries> = OnceLock::new();
    S.get_or_init(|| ThinLayerSeries::derive(40, |_, _| {}).unwrap())
}

#[test]
fn paper_results_section_3() {
    let s = series();
    // p0 = 2x/(1+x²)² = 2x t².
    assert_eq!(
        s.pressure[0],
        GapFunction::odd_part(Poly::monomial(Rational::from(2), 2)).unwrap()
    );
    // p1 = 3(3 − 5x²)/(5(1+x²)^5) = (3/5)(8t − 5) t⁴.
    let p1 = GapFunction::even_part(
        Poly::from_coeffs(&[Rational::from(-3), Rational::ratio(24, 5)]).shift_up(4),
    );
    assert_eq!(s.pressure[1], p1);
    assert_eq!(
        asym::export::formula::text(&s.pressure[1]),
        "3(3 − 5x²)/(5(1 + x²)⁵)"
    );
    // L = 3π/8 η + …
    assert_eq!(s.lift_over_pi[0], Rational::zero());
    assert_eq!(s.lift_over_pi[1], Rational::ratio(3, 8));
    assert_eq!(s.flux_constant[0], Rational::from(8));
    assert_eq!(s.torque_over_pi[0], Rational::one());
    // Beyond the paper: the next terms, exact (confirmed independently in `independent`).
    assert_eq!(s.lift_over_pi[3], Rational::ratio(-2283, 2048));
    assert_eq!(s.flux_constant[2], Rational::ratio(957, 160));
    assert_eq!(s.torque_over_pi[2], Rational::ratio(-273, 640));
}

#[test]
fn pressure_zero_moves_to_minus_nine_tenths_eta() {
    let s = series();
    let slope = s.pressure[0].derivative().value_at_origin();
    assert_eq!(slope, Rational::from(2));
    assert_eq!(
        -(&s.pressure[1].value_at_origin() / &slope),
        Rational::ratio(-9, 10)
    );
}

#[test]
fn symmetry_zeros_hold_through_order_40() {
    let s = series();
    for k in 0..=40 {
        if k % 2 == 0 {
            assert!(s.lift_over_pi[k].is_zero(), "L_{k} ≠ 0");
            assert!(s.pressure[k].odd().is_zero() || s.pressure[k].even().is_zero());
            assert!(s.pressure[k].even().is_zero(), "p_{k} should be odd");
        } else {
            assert!(s.torque_over_pi[k].is_zero(), "Γ_{k} ≠ 0");
            assert!(s.flux_constant[k].is_zero(), "C_{k} ≠ 0");
            assert!(s.pressure[k].odd().is_zero(), "p_{k} should be even");
            assert!(!s.lift_over_pi[k].is_zero(), "L_{k} vanished");
        }
    }
}

#[test]
fn every_order_solves_its_equation_exactly() {
    // Re-assemble h³p′ − (C − 6h) from the computed terms with plain products (no Miller
    // recurrence, no fraction-free dot products) and check that each order vanishes.
    let s = series();
    let k_max = 12;
    let t = |k: usize| GapFunction::t_power(Rational::one(), k);
    // h_k as class functions times t (h = g/t): g_0 = 1, g_k = t p_{k−1}.
    let g: Vec<GapFunction> = (0..=k_max)
        .map(|k| {
            if k == 0 {
                t(0)
            } else {
                s.pressure[k - 1].times_t_power(1)
            }
        })
        .collect();
    let dp: Vec<GapFunction> = s.pressure.iter().map(GapFunction::derivative).collect();
    for k in 0..=k_max {
        // [g³ p′]_k = Σ_{a+b+c+d=k} g_a g_b g_c p′_d
        let mut lhs = GapFunction::zero();
        for a in 0..=k {
            for b in 0..=k - a {
                for c in 0..=k - a - b {
                    let d = k - a - b - c;
                    lhs = lhs.add(&g[a].mul(&g[b]).mul(&g[c]).mul(&dp[d]));
                }
            }
        }
        let rhs = t(3)
            .scale(&s.flux_constant[k])
            .sub(&g[k].times_t_power(2).scale(&Rational::from(6)));
        assert_eq!(lhs, rhs, "order {k}");
    }
}

#[test]
fn adjoint_lift_agrees_with_direct_integral() {
    // L_k = ∫ p_k dx = −∫ x p_k′ dx (integration by parts): two different integrands.
    let s = series();
    for k in 0..=40 {
        let adjoint = -s.pressure[k].derivative().moment_over_pi().unwrap();
        assert_eq!(adjoint, s.lift_over_pi[k], "order {k}");
    }
}

#[test]
fn exact_integrals_match_quadrature_of_the_terms() {
    // The lift and torque integrals by the θ-trapezoid rule on f64 evaluations of p_k.
    let s = series();
    for k in 0..=9 {
        let lift = s.lift_over_pi[k].to_f64() * std::f64::consts::PI;
        let q = crate::quadrature(|x| s.pressure[k].eval_f64(x), 400);
        assert!(
            (lift - q).abs() <= 1e-11 * (1.0 + lift.abs()),
            "L_{k}: {lift} vs {q}"
        );
        let torque = s.torque_over_pi[k].to_f64() * std::f64::consts::PI;
        let q = crate::quadrature(|x| x * s.pressure[k].eval_f64(x), 400);
        assert!((torque - q).abs() <= 1e-11 * (1.0 + torque.abs()), "Γ_{k}");
    }
}

#[test]
fn orders_outside_the_range_are_refused() {
    assert!(ThinLayerSeries::derive(0, |_, _| {}).is_err());
    assert!(ThinLayerSeries::derive(asym::perturb::MAX_ORDER + 1, |_, _| {}).is_err());
}
