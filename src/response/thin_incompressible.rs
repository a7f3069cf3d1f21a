//! The thin incompressible layer: $K[p] = -p''$, $\hat K = k^2$.
//!
//! The $\zeta \to 0$ limit of the bonded incompressible layer ([`super::IncompressibleLayer`]):
//! its symbol $2\pi\,\varphi(2\zeta k)/k$ with $\varphi(u) = u^3/12 + O(u^5)$ tends to
//! $\frac{4\pi}{3}\zeta^3 k^2$, i.e. the classical $u_z = \frac{H_l^3}{3G}\,p''$ of a layer that
//! deforms by shear only. In the softness $\eta_t = \frac{4\pi}{3}\zeta^3\eta$ the gap is
//! $h = 1 + x^2 - \eta_t\,p''$.

use super::{ClassResponse, GridResponse, Response};
use crate::exact::{ClassError, ClassFunction};
use crate::numeric::grid_series::SpectralGrid;

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ThinIncompressible;

impl Response for ThinIncompressible {
    fn name(&self) -> String {
        "thin incompressible layer, K̂ = k²".into()
    }
    fn symbol(&self, k: f64) -> f64 {
        k * k
    }
    fn symbol_bound_beyond(&self, k: f64) -> f64 {
        // Not bounded: the tail bound needs sup over [k, ∞) of k² e^{-k}-weighted growth;
        // the caller multiplies by ∫k⁴e^{−2k}, so give a bound valid against k⁶ e^{−2k}:
        // k² ≤ (k/K)² K² and ∫_K^∞ k⁶e^{−2k} ≤ K²(1 + 6/K)·∫_K^∞ k⁴e^{−2k} for K ≥ 6.
        k * k * (1.0 + 6.0 / k)
    }
}

impl ClassResponse for ThinIncompressible {
    // K = −d²/dx²: self-adjoint and commuting with d/dx.
    fn is_symmetric(&self) -> bool {
        true
    }
    fn pi_power(&self) -> u32 {
        0
    }
    fn act<F: ClassFunction>(&self, p: &F) -> Result<F, ClassError> {
        Ok(p.derivative()
            .derivative()
            .scale(&crate::exact::Rational::from(-1)))
    }
}

// H = −p″: the spectral derivative of the pointwise slope.
impl GridResponse for ThinIncompressible {
    fn act_on_grid(&self, grid: &SpectralGrid, _pressure: &[f64], slope: &[f64]) -> Vec<f64> {
        grid.derivative(slope).iter().map(|v| -v).collect()
    }
}
