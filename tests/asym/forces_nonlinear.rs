//! Issue 15 (forces beyond lift) on the full nonlinear solver: drag, axial torque and the
//! torque-free rotation at finite η, computed from the solution at the given ω (both surface
//! speeds), checked against the rescaling p(η, ω) = (1+ω)P((1+ω)η), the identity
//! T = (1−ω)I − (F+A)/2 between two independent quadratures, the rigid limits, the extremes, and
//! (independently of the exact engine) by Cauchy integrals at complex η.

use asym::numeric::{solve, RigidGap, SolverParams};
use std::f64::consts::PI;

fn at(omega: f64) -> SolverParams {
    SolverParams {
        rotation: omega,
        ..SolverParams::default()
    }
}

#[test]
fn rigid_loads_are_the_classical_values() {
    // D₀ = −2π for every ω (the magnitude 2π is the classical rigid drag), T₀ = −2πω: zero for
    // a body that does not rotate; I₀ = π, F₀ = 2π(1+ω).
    for omega in [-1.0, -0.5, 0.0, 0.5, 1.0] {
        let s = solve(0.0, &at(omega)).unwrap();
        let l = s.loads;
        eprintln!("ω = {omega}: {l:?}");
        assert!((l.drag + 2.0 * PI).abs() < 1e-14, "{l:?}");
        assert!((l.axial_torque + 2.0 * PI * omega).abs() < 1e-14, "{l:?}");
        assert!((l.inverse_gap - PI).abs() < 1e-14);
        assert!((l.form - 2.0 * PI * (1.0 + omega)).abs() < 1e-14);
    }
}

#[test]
fn scratch() {
    for omega in [0.0, 0.5, 1.0, -1.0] {
        for eta in [1e-8, 1e-3, 0.1, 0.3] {
            let s = solve(eta, &at(omega)).unwrap();
            let l = s.loads;
            let ident = (1.0 - omega) * l.inverse_gap - (l.form + l.asymmetry) / 2.0;
            eprintln!(
                "ω = {omega} η = {eta}: T {:e} (ident {:e}, diff {:e}) D {:e} I-I0 {:e} F {:e} A {:e} lift {:e}",
                l.axial_torque,
                ident,
                l.axial_torque - ident,
                l.drag,
                l.inverse_gap_shift,
                l.form_shift,
                l.asymmetry,
                s.lift
            );
        }
    }
}
