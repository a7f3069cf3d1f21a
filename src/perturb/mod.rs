//! Order-by-order perturbation engines in the softness $\eta$.

pub mod degenerate;
pub mod journal;
pub mod thin_layer;

pub use thin_layer::{ThinLayerSeries, MAX_ORDER};
