//! Equispaced periodic grid on $\theta \in [-\pi/2, \pi/2)$ (period $\pi$) with
//! the Fourier pseudo-spectral derivative and the trapezoid rule.
//!
//! Only odd node counts are supported: for even $N$ the spectral derivative
//! annihilates the Nyquist mode as well as the constants, so the discrete
//! problem $D p = f$ would carry a second solvability condition that the
//! single unknown $C$ cannot satisfy.

use std::f64::consts::PI;

/// Nodes $\theta_j = -\pi/2 + j\pi/N$, $j = 0..N$, with their sines and cosines
/// and the circulant differentiation matrix.
#[derive(Debug, Clone)]
pub(crate) struct PeriodicGrid {
    n: usize,
    theta: Vec<f64>,
    sin: Vec<f64>,
    cos: Vec<f64>,
    /// Circulant $D_{ij} = d_{(i-j) \bmod N}$ with
    /// $d_m = (-1)^m / \sin(m\pi/N)$, $d_0 = 0$, stored densely (row-major)
    /// for contiguous mat-vecs.
    dense: Vec<f64>,
}

impl PeriodicGrid {
    /// `n` must be odd and at least 3; callers validate.
    pub(crate) fn new(n: usize) -> Self {
        debug_assert!(n % 2 == 1 && n >= 3);
        let nf = n as f64;
        let mut theta = vec![0.0; n];
        let mut sin = vec![0.0; n];
        let mut cos = vec![0.0; n];
        for j in 0..n {
            // theta_j = k pi / (2N) with k = 2j - N odd; computing from the
            // signed integer makes node N-j the exact mirror of node j, so
            // odd integrands cancel pairwise to the last bit.
            let k = 2 * j as i64 - n as i64;
            let sign = if k < 0 { -1.0 } else { 1.0 };
            let ka = k.unsigned_abs() as f64;
            theta[j] = sign * ka * PI / (2.0 * nf);
            // alpha = pi/2 - |theta|; sin(alpha) keeps full relative accuracy
            // of cos(theta) near the poles, where it multiplies 1/cos terms.
            let alpha = (nf - ka) * PI / (2.0 * nf);
            cos[j] = alpha.sin();
            sin[j] = sign * alpha.cos();
        }
        // Node 0 is theta = -pi/2, identified with +pi/2 (x = +-infinity).
        cos[0] = 0.0;
        sin[0] = -1.0;

        let mut diff = vec![0.0; n];
        for m in 1..=n / 2 {
            let sign = if m % 2 == 0 { 1.0 } else { -1.0 };
            let d = sign / (m as f64 * PI / nf).sin();
            diff[m] = d;
            // d_{N-m} = -d_m for odd N (antisymmetric circulant).
            diff[n - m] = -d;
        }
        let mut dense = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                dense[i * n + j] = diff[(i + n - j) % n];
            }
        }
        PeriodicGrid {
            n,
            theta,
            sin,
            cos,
            dense,
        }
    }

    pub(crate) fn len(&self) -> usize {
        self.n
    }

    pub(crate) fn theta(&self) -> &[f64] {
        &self.theta
    }

    pub(crate) fn sin(&self) -> &[f64] {
        &self.sin
    }

    pub(crate) fn cos(&self) -> &[f64] {
        &self.cos
    }

    /// Row $i$ of the spectral differentiation matrix in $\theta$.
    #[inline]
    pub(crate) fn diff_row(&self, i: usize) -> &[f64] {
        &self.dense[i * self.n..(i + 1) * self.n]
    }

    /// Trapezoid weight $\pi/N$ (spectrally accurate for smooth
    /// $\pi$-periodic integrands).
    pub(crate) fn weight(&self) -> f64 {
        PI / self.n as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nodes_are_mirror_symmetric() {
        let g = PeriodicGrid::new(33);
        for j in 1..33 {
            assert_eq!(g.theta()[j], -g.theta()[33 - j]);
            assert_eq!(g.sin()[j], -g.sin()[33 - j]);
            assert_eq!(g.cos()[j], g.cos()[33 - j]);
        }
    }

    #[test]
    fn derivative_of_trigonometric_polynomial_is_exact() {
        // f = sin(2 theta) + cos(4 theta) sin(2 theta) is pi-periodic of
        // degree 3 in e^{2 i theta}; N = 9 resolves it.
        let g = PeriodicGrid::new(9);
        let f: Vec<f64> = g
            .theta()
            .iter()
            .map(|t| (2.0 * t).sin() + (4.0 * t).cos() * (2.0 * t).sin())
            .collect();
        for i in 0..9 {
            let t = g.theta()[i];
            let exact = 2.0 * (2.0 * t).cos() - 4.0 * (4.0 * t).sin() * (2.0 * t).sin()
                + 2.0 * (4.0 * t).cos() * (2.0 * t).cos();
            let d: f64 = (0..9).map(|j| g.diff_row(i)[j] * f[j]).sum();
            assert!((d - exact).abs() < 1e-13, "node {i}: {d} vs {exact}");
        }
    }

    #[test]
    fn trapezoid_integrates_cos_powers() {
        let g = PeriodicGrid::new(11);
        let c4: f64 = g.cos().iter().map(|c| c.powi(4)).sum::<f64>() * g.weight();
        assert!((c4 - 3.0 * PI / 8.0).abs() < 1e-15);
    }
}
