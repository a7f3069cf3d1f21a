//! The multimodular lift engine against the exact engine: the same rationals, every order.

use asym::perturb::{ThinLayerLift, ThinLayerSeries};

/// Proves that Chinese remaindering and rational reconstruction, with no size bound given,
/// return exactly the exact engine's $L_k$, $C_k$ and $\Gamma_k$ — zeros included — through
/// order 41, where the values have about a thousand digits.
#[test]
fn multimodular_scalars_equal_the_exact_engine_through_order_41() {
    let exact = ThinLayerSeries::derive_exact(41, false, |_| {}).unwrap();
    let modular = ThinLayerLift::derive(41, |_, _| {}).unwrap();
    assert_eq!(modular.lift_over_pi, exact.lift_over_pi);
    assert_eq!(modular.flux_constant, exact.flux_constant);
    assert_eq!(modular.torque_over_pi, exact.torque_over_pi);
}

/// Low orders: a single round of primes, and the smallest accepted K.
#[test]
fn first_orders_and_smallest_k() {
    let one = ThinLayerLift::derive(1, |_, _| {}).unwrap();
    assert_eq!(one.lift_over_pi[1].to_string(), "3/8");
    assert_eq!(one.flux_constant.len(), 2);
    assert!(ThinLayerLift::derive(0, |_, _| {}).is_err());
    assert!(ThinLayerLift::derive(asym::perturb::MAX_ORDER + 1, |_, _| {}).is_err());
}

/// A round of primes too small for the largest values is detected and followed by more
/// primes; progress is reported against a growing estimate and ends complete.
#[test]
fn progress_ends_with_every_prime_accounted_for() {
    let mut last = (0, 0);
    let r = ThinLayerLift::derive(15, |done, expected| last = (done, expected)).unwrap();
    assert_eq!(last, (r.moduli, r.moduli));
    assert_eq!(
        r.lift_over_pi[15],
        ThinLayerSeries::derive(15, |_, _| {}).unwrap().lift_over_pi[15]
    );
}

/// The reach, K = 101, through the change of evaluation points at k = 85 (256 → 512
/// roots of unity). Exactness there is certified by the held-back primes; this test adds an
/// independent check of the last coefficients: a square-root branch point of L(η) at
/// η = ±iρ, ρ ≈ 0.299 (located by complex-η nonlinear solves, which share no code with this
/// engine), makes the odd coefficients obey
/// $L_{k+2}/L_k \to -\rho^{-2}(1 - 3/(k+1))$; at k = 99 that holds to well under 1.5%,
/// while any wrong digit in a reconstructed rational would leave it far off.
#[test]
fn lift_through_101_continues_the_branch_point_pattern() {
    let l = ThinLayerLift::derive(101, |_, _| {}).unwrap();
    let (a, b) = (l.lift_over_pi[99].to_f64(), l.lift_over_pi[101].to_f64());
    let rho = 0.299;
    let predicted = -(1.0 - 3.0 / 100.0) / (rho * rho);
    assert!(
        ((b / a) / predicted - 1.0).abs() < 0.015,
        "L_101/L_99 = {}, branch point predicts {predicted}",
        b / a
    );
    assert!(l.lift_over_pi[100].is_zero() && l.torque_over_pi[101].is_zero());
    assert!(
        l.lift_over_pi[101].denom().bits() > 20_000,
        "full-size rationals"
    );
}

/// The whole series in the value domain (every coefficient of every $p_k$ rebuilt once by
/// CRT, over a guessed common denominator, certified on held-out primes) equals the exact
/// engine's term by term through order 41, with and without the forces' moment.
#[test]
fn multimodular_series_equals_the_exact_engine_through_order_41() {
    let exact = ThinLayerSeries::derive_exact(41, true, |_| {}).unwrap();
    let mut last = (0, 0);
    let modular =
        ThinLayerSeries::derive_with(41, true, |done, expected| last = (done, expected)).unwrap();
    assert_eq!(modular.pressure, exact.pressure);
    assert_eq!(modular.flux_constant, exact.flux_constant);
    assert_eq!(modular.lift_over_pi, exact.lift_over_pi);
    assert_eq!(modular.torque_over_pi, exact.torque_over_pi);
    assert_eq!(modular.loads, exact.loads);
    assert!(
        last.0 == last.1 && last.0 > 100,
        "progress ends complete: {last:?}"
    );
    let plain = ThinLayerSeries::derive(41, |_, _| {}).unwrap();
    assert_eq!(plain.pressure, exact.pressure);
    assert!(plain.loads.is_none());
}

/// The smallest orders, where the first round of primes is a handful and the denominator
/// guess starts from nothing; and the bounds of the accepted range.
#[test]
fn multimodular_series_at_the_smallest_orders() {
    for k in 1..=4 {
        let exact = ThinLayerSeries::derive_exact(k, false, |_| {}).unwrap();
        let modular = ThinLayerSeries::derive(k, |_, _| {}).unwrap();
        assert_eq!(modular.pressure, exact.pressure, "K = {k}");
        assert_eq!(modular.lift_over_pi, exact.lift_over_pi, "K = {k}");
    }
    // p₁ = 3(3 − 5x²)/(5(1 + x²)⁵): in t = 1/(1 + x²), x² = (1 − t)/t, that is 3(8t⁵ − 5t⁴)/5.
    let p1 = &ThinLayerSeries::derive(1, |_, _| {}).unwrap().pressure[1];
    let t =
        |c: i64, m: usize| asym::exact::GapFunction::t_power(asym::exact::Rational::ratio(c, 5), m);
    assert_eq!(*p1, t(24, 5).sub(&t(15, 4)));
    assert!(ThinLayerSeries::derive(0, |_, _| {}).is_err());
    assert!(ThinLayerSeries::derive(asym::perturb::MAX_ORDER + 1, |_, _| {}).is_err());
}
