//! Physical scenes: a body, a coating, a fluid and a motion in SI units in; the forces on the
//! body with units and errors out, from the simplest model the scene requires.
//!
//! [`input`] reads and checks a scene file (TOML), [`groups`] forms its dimensionless groups,
//! [`regime`] chooses the model (with the reasons for it and against the others), and
//! [`outcome`] evaluates the forces. Every formula works in any consistent units; the file is
//! in SI.

pub mod groups;
pub mod input;
pub mod outcome;
pub mod regime;

pub use groups::{Group, Groups};
pub use input::{Origin, SceneError, SceneFile, Shape};
pub use outcome::{evaluate, Force, Outcome, SceneFailure};
pub use regime::{Model, Regime, RegimeError};
