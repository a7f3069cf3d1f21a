//! The one nonlinear problem: a discretised residual $R(z, \eta)$ per scene and one set of
//! solvers for it.
//!
//! - [`problem`]: the trait [`DiscreteProblem`] (residual, Jacobian exact or by differences,
//!   $\partial R/\partial\eta$ where known) and the scalar type [`Softness`];
//! - [`newton`]: the one damped Newton iteration ([`NewtonParams`]);
//! - [`continuation`]: the one continuation in $\eta$ ([`ContinuationParams`]);
//! - [`maximum`]: the one maximiser of an output along $\eta$ ([`MaximizerParams`]);
//! - [`rotation`]: the torque-free rotation $\omega^*(\eta)$ (a secant root of the axial torque
//!   in $\omega$ on every grid of the ladder);
//! - [`ladder`]: the refinement ladder of the Winkler layer (nested grids with error
//!   estimates, sweeps, the maximum of the lift); its items are re-exported here.
//!
//! The problems: [`winkler`] (the thin compressible layer with $h_0 = 1 + x^{2n}$, analytic
//! Jacobian, real or complex softness; the module `numeric::thin_layer`) and the soft slider
//! ([`crate::numeric::slider`], half-space kernel, Jacobian by differences). Both are solved by
//! the same [`newton::newton`], [`continuation::continuation`] and [`maximum::maximize`].

pub mod continuation;
pub mod ladder;
pub mod maximum;
pub mod newton;
pub mod problem;
pub mod rotation;

pub use crate::numeric::thin_layer as winkler;

/// The soft slider's solver (its expansion in η lives in [`crate::numeric::slider`] too).
pub mod slider {
    pub use crate::numeric::slider::{
        slider_lift_maximum, slider_lift_slope, slider_maximum, solve_slider, LiftMaximum,
        MaximumError, SliderMaximum, SliderSolution, SliderSolveError, ETA_SEARCH_CEILING,
    };
}
pub use continuation::{continuation, ContinuationError, ContinuationParams, Continued};
pub use ladder::*;
pub use maximum::{ladder_maximum, maximize, MaximizerError, MaximizerParams, Stationary};
pub use newton::{newton, Converged, NewtonFailure, NewtonParams, NewtonStop};
pub use problem::{DiscreteProblem, Softness};
pub use rotation::{free_rotation, free_rotation_from, FreeRotation, FreeRotationLevel};
