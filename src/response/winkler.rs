//! The thin compressible (Winkler) layer: $K[p] = p$, $\hat K = 1$ (paper §3).

use super::{ClassResponse, GridResponse, Response};
use crate::exact::{ClassError, ClassFunction};
use crate::numeric::grid_series::SpectralGrid;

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
}

impl ClassResponse for Winkler {
    // K = 1: ∫p′p = ½∫(p²)′ = 0.
    fn is_symmetric(&self) -> bool {
        true
    }
    fn pi_power(&self) -> u32 {
        0
    }
    fn act<F: ClassFunction>(&self, p: &F) -> Result<F, ClassError> {
        Ok(p.clone())
    }
}

// H = p: the identity on samples.
impl GridResponse for Winkler {
    fn act_on_grid(&self, _grid: &SpectralGrid, pressure: &[f64], _slope: &[f64]) -> Vec<f64> {
        pressure.to_vec()
    }
}
