//! Independent confirmation of the exact series.
//!
//! The full nonlinear Reynolds equation is solved in floating point — Fourier spectral in
//! θ = arctan x with Newton iteration, no expansion in η and no code shared with the exact
//! engine — at complex softness on a circle |η| = r inside the radius of convergence. The
//! Cauchy integral (a DFT of the samples) then gives the Taylor coefficients of L(η), C(η)
//! and Γ(η). Agreement with the exact rationals to ~1e-9 proves that the exact engine
//! solves the same equation, order by order, through η⁹.

use asym::numeric::{taylor_coefficients, CauchyCircle, SolverParams};
use asym::perturb::ThinLayerSeries;
use std::f64::consts::PI;

#[test]
fn lift_load_and_torque_through_order_9_agree_with_cauchy_integrals_of_full_solves() {
    let exact = ThinLayerSeries::derive(9, |_, _| {}).unwrap();
    let circle = CauchyCircle {
        radius: 0.15,
        points: 32,
        conjugate_symmetry: false,
    };
    let numeric = taylor_coefficients(&circle, &SolverParams::default()).unwrap();
    // Rounding noise ε on the circle becomes ε/r^k in a_k: scale the tolerance accordingly.
    let tol = |k: usize, scale: f64| 1e-13 / circle.radius.powi(k as i32) + 1e-10 * scale;
    for k in 0..=9 {
        let cases = [
            (
                "L",
                exact.lift_over_pi[k].to_f64() * PI,
                numeric.lift.coefficients[k],
            ),
            (
                "C",
                exact.flux_constant[k].to_f64(),
                numeric.load_constant.coefficients[k],
            ),
            (
                "Γ",
                exact.torque_over_pi[k].to_f64() * PI,
                numeric.torque.coefficients[k],
            ),
        ];
        for (name, e, n) in cases {
            assert!(
                (e - n).abs() <= tol(k, e.abs()),
                "{name}_{k}: exact {e:e}, Cauchy {n:e}, difference {:e}",
                (e - n).abs()
            );
        }
    }
}

#[test]
fn truncated_series_matches_full_solves_to_truncation_order() {
    // At small real η the full solve and the exact series through η^K differ by O(η^(K+2))
    // (the lift is odd): the difference must shrink by ~2^(K+2) when η halves.
    let exact = ThinLayerSeries::derive(9, |_, _| {}).unwrap();
    let series = |eta: f64| -> f64 {
        (0..=9)
            .map(|k| exact.lift_over_pi[k].to_f64() * PI * eta.powi(k as i32))
            .sum()
    };
    let p = SolverParams::default();
    let mut last = None;
    for eta in [0.08, 0.04, 0.02] {
        let full = asym::numeric::solve(eta, &p).unwrap().lift;
        let diff = (full - series(eta)).abs();
        if let Some(prev) = last {
            let ratio: f64 = prev / diff;
            assert!(ratio > 2f64.powi(10), "η = {eta}: ratio {ratio}");
        }
        last = Some(diff);
    }
}
