//! Order-by-order perturbation engines in the softness $\eta$.

pub mod degenerate;
pub mod journal;
pub mod modular_lift;
pub mod recursion;
pub mod thin_layer;

pub use modular_lift::ThinLayerLift;
pub use thin_layer::{ThinLayerSeries, MAX_ORDER, MAX_SERIES_ORDER};
