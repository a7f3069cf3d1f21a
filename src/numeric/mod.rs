//! Floating-point numerics where no closed form exists: the full nonlinear
//! thin-layer problem at finite (real or complex) softness, and Taylor
//! coefficients in the softness extracted from it by Cauchy integrals.
//!
//! These serve as independent checks of the exact small-softness series and
//! as the way to evaluate lift, load constant and torque beyond the series'
//! radius of convergence.

mod grid;
pub mod grid_series;

pub mod cauchy;
pub mod dd;
pub mod degenerate;
pub mod elastic_layer;
mod fft;
pub mod journal;
pub mod nonlinear;
pub mod pade;
pub mod pade_float;
pub mod thin_layer;

pub use cauchy::{
    lift_taylor_coefficients, load_constant_taylor_coefficients, taylor_coefficients,
    taylor_from_circle, torque_taylor_coefficients, CauchyCircle, TaylorCoefficients,
    ThinLayerTaylor,
};
pub use faer::c64;
pub use thin_layer::{
    refinement_estimate, sensitivity, solve, solve_from, GapMinimum, Mapping, RefinementEstimate,
    RigidGap, Sensitivity, Softness, SolveError, SolverParams, ThinLayerSolution,
};
pub mod slider;
pub mod wavenumber;
