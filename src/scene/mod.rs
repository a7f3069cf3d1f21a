//! Scenes: a contact, a response and the questions asked, turned into a [`Report`].
//!
//! [`Report`]: crate::export::Report

//!
//! Scenes compute nothing themselves: the engines and [`crate::study`] return results, and a
//! scene turns them into a report. The nonlinear studies (`solve`, `sweep`, `resum`,
//! `tradeoff`) and the dimensional monomials live in [`crate::study`].

pub mod bonded_layer;
pub mod degenerate;
pub mod incompressible;
pub mod journal;
pub mod material;
pub mod model;
pub mod physical;
pub mod poroelastic;
pub mod soft_slider;
pub mod sphere;
pub mod thin_layer;

use crate::value::Estimate;

/// An exact result's correctly rounded `f64`, as our side of a [`Check`](crate::value::Check):
/// error 0 (the comparison allows for rounding).
pub(crate) fn exact_value(v: f64) -> Estimate {
    Estimate::bound(v, 0.0, "exact")
}

/// Evidence of a check of a dimensional formula compared through
/// [`Monomial::at_primes`](crate::study::dimensional::Monomial::at_primes).
pub(crate) const AT_PRIMES: &str = "both sides evaluated at μ = 2, V = 3, H_l = 5, R = 7, h₀ = 11, 2G + λ = 13, ω = 17: distinct primes, so equal values mean equal powers and prefactors";

/// $L_1$ of the thin compressible layer, from the exact engine (the $3\pi/8$ that reports
/// compare with, computed rather than typed).
pub(crate) fn thin_layer_lift1() -> crate::exact::PiMultiple {
    thin_layer_lift(1)
}

/// $L_k$ of the thin compressible layer, from the exact engine.
pub(crate) fn thin_layer_lift(k: usize) -> crate::exact::PiMultiple {
    let s = crate::perturb::ThinLayerSeries::derive(k, |_, _| {})
        .expect("the rigid series has no singular step");
    crate::exact::PiMultiple::new(s.lift_over_pi[k].clone(), 1)
}

/// $L_1$ of the elastic half-space (symbol $2\pi/|k|$), from the exact class engine: the
/// $\zeta \to \infty$ limit of the bonded layers. $Y$ does not enter at first order.
pub(crate) fn half_space_lift1() -> crate::exact::PiMultiple {
    let hs = crate::response::HalfSpace::new(1.0).expect("Y = 1 is admissible");
    crate::response::exact_first_order(&hs)
        .expect("the half-space first order is in the class")
        .lift1
}

/// The half-space $L_1 = 3\pi^2/8$ as an `f64`: the $\zeta \to \infty$ limit of the bonded layers.
pub(crate) fn half_space_lift1_value() -> f64 {
    half_space_lift1().to_f64()
}
