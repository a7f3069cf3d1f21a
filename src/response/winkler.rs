//! The thin compressible (Winkler) layer: $K[p] = p$, $\hat K = 1$ (paper §3).

use super::{ClassResponse, Response, ThetaGrid};
use crate::exact::{ClassError, ClassFunction};

/// The local "mattress" response $h_1 = p$.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Winkler;

impl Response for Winkler {
    fn name(&self) -> String {
        "Winkler layer, K̂ = 1".into()
    }
    fn symbol(&self, _k: f64) -> f64 {
        1.0
    }
    fn symbol_bound_beyond(&self, _k: f64) -> f64 {
        1.0
    }
    fn on_grid(&self, _grid: &dyn ThetaGrid, p: &[f64]) -> Option<Vec<f64>> {
        Some(p.to_vec())
    }
}

impl ClassResponse for Winkler {
    fn pi_power(&self) -> u32 {
        0
    }
    fn act<F: ClassFunction>(&self, p: &F) -> Result<F, ClassError> {
        Ok(p.clone())
    }
}
