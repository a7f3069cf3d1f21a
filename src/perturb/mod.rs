//! Order-by-order perturbation engines in the softness $\eta$.
//!
//! - [`recursion`]: the one exact recursion of $h^3p' = C - 6h$, generic over the contact
//!   ([`crate::contact::ExactContact`]) and the response ([`crate::response::ClassResponse`]);
//!   [`ThinLayerSeries`] (cylinder × Winkler, every order), [`degenerate::DegenerateFirstOrder`]
//!   ($1 + x^{2n}$ × Winkler, first order) and [`crate::response::exact_first_order`] (cylinder ×
//!   half-space or thin incompressible) are uses of it;
//! - [`modular_lift`]: the same recursion for the cylinder's scalars modulo word-size primes, an
//!   independent implementation kept as the fast engine at high order and as a check;
//! - [`journal`]: the journal bearing's exact ε-series, an independent engine and check.

pub mod degenerate;
pub mod journal;
pub mod modular_lift;
pub(crate) mod modular_series;
pub mod recursion;
pub mod sphere;
pub mod thin_layer;

pub use modular_lift::ThinLayerLift;
pub use thin_layer::{ThinLayerSeries, MAX_ORDER};
