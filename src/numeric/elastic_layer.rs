//! The surface compliance of a bonded elastic layer by a direct solve of Navier's equations:
//! the second method behind [`crate::response::bonded_layer`]'s closed-form symbol.
//!
//! A layer $-H < z < 0$ of shear modulus $G$ and Poisson ratio $\nu$ ($\lambda = 2\nu G/(1-2\nu)$),
//! bonded to a rigid base and free of shear on top, is loaded by $p = \hat p\,e^{ikx}$. With
//! $\mathbf u = (iU(z), W(z))\,e^{ikx}$, Navier's equations
//! $G\nabla^2\mathbf u + (\lambda + G)\nabla(\nabla\cdot\mathbf u) = 0$ become
//! $$ GU'' - (\lambda + 2G)k^2U + (\lambda + G)kW' = 0,\qquad
//!    (\lambda + 2G)W'' - Gk^2W - (\lambda + G)kU' = 0 , $$
//! with $U = W = 0$ at $z = -H$ and, at $z = 0$, $\sigma_{xz} \propto U' + kW = 0$ and
//! $\sigma_{zz} = (\lambda + 2G)W' - \lambda kU = -\hat p$. The compliance is $-W(0)/\hat p$ (the
//! gap opens where the surface moves down). Solved by Chebyshev collocation on $N + 1$
//! Gauss–Lobatto nodes in $z$, the boundary conditions replacing the equations at the two
//! ends, and one dense LU (faer). No formula of the closed form enters.

use faer::linalg::solvers::PartialPivLu;
use faer::prelude::Solve;
use faer::Mat;

/// Chebyshev differentiation matrix on $\xi_j = \cos(j\pi/N)$, $j = 0..N$ (Trefethen,
/// *Spectral Methods in MATLAB*, `cheb`), the diagonal from the negative row sums.
fn chebyshev_differentiation(n: usize) -> (Vec<f64>, Vec<Vec<f64>>) {
    let x: Vec<f64> = (0..=n)
        .map(|j| (std::f64::consts::PI * j as f64 / n as f64).cos())
        .collect();
    let c = |j: usize| {
        let end = if j == 0 || j == n { 2.0 } else { 1.0 };
        if j % 2 == 0 {
            end
        } else {
            -end
        }
    };
    let mut d = vec![vec![0.0; n + 1]; n + 1];
    for i in 0..=n {
        for j in 0..=n {
            if i != j {
                d[i][j] = c(i) / c(j) / (x[i] - x[j]);
            }
        }
        d[i][i] = -d[i].iter().sum::<f64>();
    }
    (x, d)
}

/// $-W(0)\,G/(\hat p H)$: the dimensionless surface compliance of the layer at wavenumber
/// $kH$ = `k_h` and Poisson ratio `nu` ($< 1/2$: the displacement formulation needs a finite
/// $\lambda$), on `nodes` + 1 collocation points.
pub fn surface_compliance(k_h: f64, nu: f64, nodes: usize) -> f64 {
    assert!(
        nu < 0.5 && nu > -1.0,
        "ν = {nu}: the displacement form needs −1 < ν < 1/2"
    );
    assert!(nodes >= 4, "at least 4 collocation intervals");
    let n = nodes;
    let (_, d) = chebyshev_differentiation(n);
    // z = (ξ − 1)/2 ∈ [−1, 0] in units of H: d/dz = 2 d/dξ.
    let dz: Vec<Vec<f64>> = d
        .iter()
        .map(|r| r.iter().map(|v| 2.0 * v).collect())
        .collect();
    let dz2: Vec<Vec<f64>> = (0..=n)
        .map(|i| {
            (0..=n)
                .map(|j| (0..=n).map(|m| dz[i][m] * dz[m][j]).sum())
                .collect()
        })
        .collect();
    let lambda = 2.0 * nu / (1.0 - 2.0 * nu);
    let (m, l1, k) = (lambda + 2.0, lambda + 1.0, k_h);
    let size = 2 * (n + 1);
    let (u, w) = (|j: usize| j, |j: usize| n + 1 + j);
    let mut a = Mat::<f64>::zeros(size, size);
    let mut rhs = Mat::<f64>::zeros(size, 1);
    for i in 0..=n {
        let (ru, rw) = (u(i), w(i));
        if i == n {
            // The bonded base.
            a[(ru, u(i))] = 1.0;
            a[(rw, w(i))] = 1.0;
        } else if i == 0 {
            // The free top: no shear, the pressure.
            for j in 0..=n {
                a[(ru, u(j))] += dz[0][j];
                a[(rw, w(j))] += m * dz[0][j];
            }
            a[(ru, w(0))] += k;
            a[(rw, u(0))] -= lambda * k;
            rhs[(rw, 0)] = -1.0;
        } else {
            for j in 0..=n {
                a[(ru, u(j))] += dz2[i][j];
                a[(ru, w(j))] += l1 * k * dz[i][j];
                a[(rw, w(j))] += m * dz2[i][j];
                a[(rw, u(j))] -= l1 * k * dz[i][j];
            }
            a[(ru, u(i))] -= m * k * k;
            a[(rw, w(i))] -= k * k;
        }
    }
    let lu: PartialPivLu<f64> = a.partial_piv_lu();
    let x = lu.solve(&rhs);
    -x[(w(0), 0)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn differentiation_is_exact_on_polynomials() {
        let (x, d) = chebyshev_differentiation(8);
        for i in 0..=8 {
            let dv: f64 = (0..=8).map(|j| d[i][j] * x[j].powi(5)).sum();
            assert!((dv - 5.0 * x[i].powi(4)).abs() < 1e-12);
        }
    }

    #[test]
    fn the_long_wave_limit_is_the_uniaxial_strain_of_the_layer() {
        // kH → 0: the layer is in uniaxial strain, w = pH/(λ + 2G) = pH(1 − 2ν)/(2G(1 − ν)).
        for nu in [-0.5, 0.0, 0.3, 0.45] {
            let expected = (1.0 - 2.0 * nu) / (2.0 * (1.0 - nu));
            let got = surface_compliance(1e-6, nu, 24);
            assert!(
                (got / expected - 1.0).abs() < 1e-9,
                "ν = {nu}: {got} vs {expected}"
            );
        }
    }
}
