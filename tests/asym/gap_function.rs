//! The class E(t) + x·O(t): calculus closed in the class, refusals outside it, exact integrals.

use asym::exact::{ClassError, GapFunction, Parity, Poly, Rational};
use proptest::prelude::*;

fn poly(c: &[i64], shift: usize) -> Poly {
    Poly::from_i64(c).shift_up(shift)
}

#[test]
fn beta_integrals_match_quadrature() {
    // ∫ t^m dx = π binom(2m−2, m−1) / 4^(m−1).
    for m in 1..=40usize {
        let f = GapFunction::t_power(Rational::one(), m);
        let exact = f.integral_over_pi().unwrap().to_f64() * std::f64::consts::PI;
        let numeric = crate::quadrature(|x| (1.0 / (1.0 + x * x)).powi(m as i32), 400);
        assert!(
            (exact - numeric).abs() <= 1e-14 * exact,
            "m = {m}: exact {exact}, quadrature {numeric}"
        );
    }
}

#[test]
fn refuses_what_it_cannot_integrate() {
    // ∫ t² dx = π/2 ≠ 0: no antiderivative decays at both ends.
    let t2 = GapFunction::t_power(Rational::one(), 2);
    assert_eq!(
        t2.decaying_antiderivative(),
        Err(ClassError::NonZeroIntegral(Rational::ratio(1, 2)))
    );
    // x t decays like 1/x: not integrable.
    let xt = GapFunction::odd_part(poly(&[1], 1)).unwrap();
    assert!(matches!(
        xt.decaying_antiderivative(),
        Err(ClassError::OddPartNotIntegrable(_))
    ));
    assert!(matches!(
        xt.integral_over_pi(),
        Err(ClassError::OddPartNotIntegrable(_))
    ));
    // A constant does not decay; x·1 is not even in the class.
    let one = GapFunction::t_power(Rational::one(), 0);
    assert!(matches!(
        one.decaying_antiderivative(),
        Err(ClassError::EvenPartNotDecaying(_))
    ));
    assert!(matches!(
        GapFunction::odd_part(Poly::from_i64(&[1])),
        Err(ClassError::OddPartNotDecaying(_))
    ));
}

#[test]
fn pressure_at_leading_order_integrates_to_itself() {
    // p0′ = 8t³ − 6t² has zero integral; its decaying antiderivative is 2x t².
    let dp0 = GapFunction::even_part(Poly::from_i64(&[0, 0, -6, 8]));
    let p0 = dp0.decaying_antiderivative().unwrap();
    assert_eq!(p0, GapFunction::odd_part(poly(&[2], 2)).unwrap());
    assert_eq!(p0.derivative(), dp0);
    assert_eq!(p0.moment_over_pi().unwrap(), Rational::one());
}

/// A random even part with E(0) = 0, and a random odd part with O divisible by t².
fn arb_parts() -> impl Strategy<Value = (Vec<i64>, Vec<i64>)> {
    (
        prop::collection::vec(-50i64..50, 0..12),
        prop::collection::vec(-50i64..50, 0..12),
    )
}

fn build(e: &[i64], o: &[i64]) -> GapFunction {
    GapFunction::new(poly(e, 1), poly(o, 2)).unwrap()
}

/// Remove the integral of the even part by subtracting a multiple of t (∫ t dx = π).
fn with_zero_integral(f: &GapFunction) -> GapFunction {
    let i = f.integral_over_pi().unwrap();
    f.sub(&GapFunction::t_power(i, 1))
}

proptest! {
    #[test]
    fn antiderivative_differentiates_back((e, o) in arb_parts()) {
        let f = with_zero_integral(&build(&e, &o));
        let big_f = f.decaying_antiderivative().unwrap();
        prop_assert_eq!(big_f.derivative(), f);
    }

    #[test]
    fn products_and_derivatives_respect_parity((e1, o1) in arb_parts(), (e2, o2) in arb_parts()) {
        let even1 = build(&e1, &[]);
        let odd1 = build(&[], &o1);
        let even2 = build(&e2, &[]);
        let odd2 = build(&[], &o2);
        let expect = |f: &GapFunction, p: Parity| f.is_zero() || f.parity() == Some(p);
        prop_assert!(expect(&even1.mul(&even2), Parity::Even));
        prop_assert!(expect(&odd1.mul(&odd2), Parity::Even));
        prop_assert!(expect(&even1.mul(&odd2), Parity::Odd));
        prop_assert!(expect(&even1.derivative(), Parity::Odd));
        prop_assert!(expect(&odd1.derivative(), Parity::Even));
        // The product is the product of the functions: check pointwise in floating point.
        let f = build(&e1, &o1);
        let g = build(&e2, &o2);
        let fg = f.mul(&g);
        for x in [-3.0, -0.7, 0.0, 0.4, 2.5, 40.0] {
            let (a, b) = (fg.eval_f64(x), f.eval_f64(x) * g.eval_f64(x));
            prop_assert!((a - b).abs() <= 1e-9 * (1.0 + b.abs()), "x = {}: {} vs {}", x, a, b);
        }
        // Leibniz's rule, exactly.
        prop_assert_eq!(fg.derivative(), f.derivative().mul(&g).add(&f.mul(&g.derivative())));
        // The fraction-free dot product equals the sum of products.
        let w = Rational::ratio(-3, 7);
        let dot = GapFunction::dot(&[(&f, &g, Rational::one()), (&g, &g, w.clone())]);
        prop_assert_eq!(dot, fg.add(&g.mul(&g).scale(&w)));
    }

    #[test]
    fn integrals_match_quadrature((e, o) in arb_parts()) {
        // E divisible by t² so that the moment's odd part x·E is integrable too.
        let f = GapFunction::new(poly(&e, 2), poly(&o, 2)).unwrap();
        let exact = f.integral_over_pi().unwrap().to_f64() * std::f64::consts::PI;
        let numeric = crate::quadrature(|x| f.eval_f64(x), 200);
        prop_assert!((exact - numeric).abs() <= 1e-11 * (1.0 + exact.abs()));
        let m = f.moment_over_pi().unwrap().to_f64() * std::f64::consts::PI;
        let mq = crate::quadrature(|x| x * f.eval_f64(x), 200);
        prop_assert!((m - mq).abs() <= 1e-11 * (1.0 + m.abs()));
    }
}
