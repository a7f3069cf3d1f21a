//! The journal bearing order by order in $\eta$, Fourier-spectral in $\theta$, with an error estimate.
//!
//! On $N$ equispaced nodes $\theta_j = 2\pi j/N$ every quantity is periodic and analytic, so
//! the trapezoid rule and the spectral antiderivative (divide the $k$-th Fourier coefficient
//! by $ik$) converge geometrically, at the rate $e^{-k\,\operatorname{arccosh}(1/\varepsilon)}$
//! set by the complex zeros of $h_0 = 1 + \varepsilon\cos(\theta-\varphi)$: near contact
//! ($\varepsilon \to 1$, $\operatorname{arccosh}(1/\varepsilon) \approx \sqrt{2(1-\varepsilon)}$)
//! the pressure concentrates in a window of width $\sqrt{2(1-\varepsilon)}$ and the node count
//! doubles until the forces settle. The recursion is that of the exact series
//! ($p' = Cg^3 - 6g^2$, $g = 1/h$ expanded pointwise in $\eta$), but the forces are read
//! directly off the pressure, $\mathbf F_k = -\int p_k(\cos\theta, \sin\theta)\,d\theta$, with
//! no closed-form integral and no adjoint identity, and $\varepsilon_z \ne 0$ is handled
//! as given, not by rotation.
//!
//! Error estimate (evidence, not a proof): twice the change between $N$ and $2N$ nodes (the $2N$ value is reported; the
//! change estimates the error of the coarser value, the convergence is geometric, and the factor
//! covers the rounding carried by both grids), plus a rounding
//! floor $u\,(64\log_2 N\int|p_k|\,d\theta + 4\sqrt N\int|\text{terms of }p_k'|\,d\theta)$, the
//! second for the FFT's rounding of terms that cancel (near contact they are
//! $(1-\varepsilon)^{-3}$ at the peak). Very near contact the higher orders reach a
//! rounding plateau (relative changes ~1e-10) before the tolerance: once the changes stop
//! falling geometrically below $10^{-8}$, the estimate is twice the larger of the last two changes.

use super::fft::fft;
use crate::value::Estimate;
use num_complex::Complex64;
use std::f64::consts::PI;

/// Relative change under doubling below which a stalled sequence counts as settled on the
/// rounding plateau (reached only near contact, at the higher orders).
const PLATEAU_TOL: f64 = 1e-8;

/// Parameters of the spectral solve.
#[derive(Clone, Debug)]
pub struct JournalParams {
    /// Highest order in $\eta$ (0 = rigid).
    pub orders: usize,
    /// Relative tolerance on each force, against $\int|p_k|\,d\theta$.
    pub rel_tol: f64,
    pub min_nodes: usize,
    pub max_nodes: usize,
}

impl Default for JournalParams {
    fn default() -> Self {
        JournalParams {
            orders: 3,
            rel_tol: 1e-11,
            min_nodes: 64,
            max_nodes: 1 << 18,
        }
    }
}

/// Below this eccentricity (other than 0) the solve is refused: $1 + \varepsilon\cos\theta$
/// carries $\varepsilon$ to only $u/\varepsilon$ relative accuracy, every order is of size
/// $\varepsilon$ while the terms that cancel in $p_k'$ are of size 1, and at $\varepsilon \lesssim 10^{-16}$
/// both grids return exactly 0, a change of 0 and an error of 0.
pub const SMALLEST_ECCENTRICITY: f64 = 1e-3;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum JournalNumericError {
    #[error("ε = {0:e} is below {SMALLEST_ECCENTRICITY:e}: in f64 the rounding of 1 + ε cos θ swamps forces of size ε (use the exact small-ε series)")]
    Unresolved(f64),
    #[error("ε = 1 − {0:e} rounds to 1 in f64: the spectral solve needs 1 − ε of at least 2⁻⁵³")]
    RoundsToContact(f64),
    #[error("1 − ε = {gap:e} is below {closest:e}: the pressure peak, √(2(1 − ε)) wide, needs more than the 262144 nodes allowed (not attempted)")]
    TooCloseToContact { gap: f64, closest: f64 },
    #[error("the gap closes: εx² + εz² = {0} must be below 1 (and both finite)")]
    GapCloses(f64),
    #[error("the spectral solve did not settle by {nodes} nodes: the forces still changed by {reached:.1e} (relative), wanted {wanted:.1e}")]
    NotConverged {
        nodes: usize,
        reached: f64,
        wanted: f64,
    },
}

/// Forces and load constants by order in $\eta$, each with an error estimate.
#[derive(Clone, Debug)]
pub struct JournalNumeric {
    pub load: Vec<Estimate>,
    pub force_x: Vec<Estimate>,
    pub force_z: Vec<Estimate>,
    /// The friction torque on the journal by order, $M_k$ (against its rotation), read off the
    /// shear stress $1/h - hp'/2$ on the grid: $h$ and $p'$ as computed, expanded in $\eta$.
    /// Its change under doubling enters its estimate but not the stopping rule (which is the
    /// forces', so that the forces are as before).
    pub torque: Vec<Estimate>,
    /// The torque on the outer cylinder about its own axis, in the journal's sense, from
    /// $1/h + hp'/2$.
    pub outer_torque: Vec<Estimate>,
    /// Nodes of the reported (finer) grid.
    pub nodes: usize,
}

/// The zero-mean periodic antiderivative of `f` (whose mean is zero).
fn antiderivative(f: &[f64]) -> Vec<f64> {
    let n = f.len();
    let mut a: Vec<Complex64> = f.iter().map(|&x| Complex64::new(x, 0.0)).collect();
    fft(&mut a, false);
    for (k, c) in a.iter_mut().enumerate() {
        let kk = if k <= n / 2 {
            k as i64
        } else {
            k as i64 - n as i64
        };
        // The mean and the Nyquist mode (no consistent derivative on the grid) are dropped.
        *c = if kk == 0 || 2 * k == n {
            Complex64::new(0.0, 0.0)
        } else {
            *c / Complex64::new(0.0, kk as f64)
        };
    }
    fft(&mut a, true);
    a.iter().map(|c| c.re / n as f64).collect()
}

struct OrderValues {
    load: f64,
    load_scale: f64,
    fx: f64,
    fz: f64,
    scale: f64,
    /// $\int$ of the magnitudes of the terms that cancel in $p_k'$ (near contact
    /// $C_0h_0^{-3}$ and $6h_0^{-2}$ are of size $(1-\varepsilon)^{-3}$ at the peak while $p_0'$ is
    /// far smaller): the size of what the FFT rounds.
    cancel: f64,
    torque: f64,
    outer_torque: f64,
    /// $\int(|1/h|_k + |hp'|_k/2)\,d\theta$: the size of the torque integrands.
    torque_scale: f64,
}

fn mean(f: &[f64]) -> f64 {
    f.iter().sum::<f64>() / f.len() as f64
}

fn on_grid(eps_x: f64, eps_z: f64, orders: usize, n: usize) -> Vec<OrderValues> {
    let theta: Vec<f64> = (0..n).map(|j| 2.0 * PI * j as f64 / n as f64).collect();
    let g0: Vec<f64> = theta
        .iter()
        .map(|t| 1.0 / (1.0 + eps_x * t.cos() + eps_z * t.sin()))
        .collect();
    let w = 2.0 * PI / n as f64;
    let g0_3: Vec<f64> = g0.iter().map(|g| g * g * g).collect();
    let mean_g0_3 = mean(&g0_3);
    let mut gs: Vec<Vec<f64>> = vec![g0.clone()];
    let mut g2s: Vec<Vec<f64>> = Vec::new();
    let mut g3s: Vec<Vec<f64>> = Vec::new();
    let mut loads: Vec<f64> = Vec::new();
    let mut ps: Vec<Vec<f64>> = Vec::new();
    let mut dps: Vec<Vec<f64>> = Vec::new();
    let h0: Vec<f64> = g0.iter().map(|g| 1.0 / g).collect();
    let mut out = Vec::new();
    for k in 0..=orders {
        if k > 0 {
            let g: Vec<f64> = (0..n)
                .map(|j| -g0[j] * (1..=k).map(|i| ps[i - 1][j] * gs[k - i][j]).sum::<f64>())
                .collect();
            gs.push(g);
        }
        let g2: Vec<f64> = (0..n)
            .map(|j| (0..=k).map(|i| gs[i][j] * gs[k - i][j]).sum())
            .collect();
        g2s.push(g2);
        let g3: Vec<f64> = (0..n)
            .map(|j| (0..=k).map(|i| g2s[i][j] * gs[k - i][j]).sum())
            .collect();
        g3s.push(g3);
        let r: Vec<f64> = (0..n)
            .map(|j| {
                -6.0 * g2s[k][j]
                    + loads
                        .iter()
                        .enumerate()
                        .map(|(i, c)| c * g3s[k - i][j])
                        .sum::<f64>()
            })
            .collect();
        let c = -mean(&r) / mean_g0_3;
        let load_scale = r.iter().map(|x| x.abs()).sum::<f64>() / n as f64 / mean_g0_3;
        let dp: Vec<f64> = (0..n).map(|j| r[j] + c * g0_3[j]).collect();
        let cancel = w
            * (0..n)
                .map(|j| {
                    6.0 * g2s[k][j].abs()
                        + loads
                            .iter()
                            .enumerate()
                            .map(|(i, ci)| (ci * g3s[k - i][j]).abs())
                            .sum::<f64>()
                        + (c * g0_3[j]).abs()
                })
                .sum::<f64>();
        let p = antiderivative(&dp);
        let fx = -w * (0..n).map(|j| p[j] * theta[j].cos()).sum::<f64>();
        let fz = -w * (0..n).map(|j| p[j] * theta[j].sin()).sum::<f64>();
        let scale = w * p.iter().map(|x| x.abs()).sum::<f64>();
        // (hp')_k = h₀p_k' + Σ_{i=1..k} p_{i−1}p_{k−i}' with h = h₀ + ηp; the shear stress on
        // the journal is 1/h − hp'/2, on the outer cylinder (journal's sense) 1/h + hp'/2.
        let hdp: Vec<f64> = (0..n)
            .map(|j| h0[j] * dp[j] + (1..=k).map(|i| ps[i - 1][j] * dps[k - i][j]).sum::<f64>())
            .collect();
        let torque = w * (0..n).map(|j| gs[k][j] - 0.5 * hdp[j]).sum::<f64>();
        let outer_torque = w * (0..n).map(|j| gs[k][j] + 0.5 * hdp[j]).sum::<f64>();
        let torque_scale = w
            * (0..n)
                .map(|j| gs[k][j].abs() + 0.5 * hdp[j].abs())
                .sum::<f64>();
        dps.push(dp);
        out.push(OrderValues {
            load: c,
            load_scale,
            fx,
            fz,
            scale,
            cancel,
            torque,
            outer_torque,
            torque_scale,
        });
        loads.push(c);
        ps.push(p);
    }
    out
}

/// Forces $F_{x,k}, F_{z,k}$ and load constants $C_k$ for $k = 0..$`orders`, adaptively.
pub fn solve(
    eps_x: f64,
    eps_z: f64,
    params: &JournalParams,
) -> Result<JournalNumeric, JournalNumericError> {
    let e2 = eps_x * eps_x + eps_z * eps_z;
    if e2.is_nan() || e2 >= 1.0 || !eps_x.is_finite() || !eps_z.is_finite() {
        return Err(JournalNumericError::GapCloses(e2));
    }
    let e = eps_x.hypot(eps_z);
    if e > 0.0 && e < SMALLEST_ECCENTRICITY {
        return Err(JournalNumericError::Unresolved(e));
    }
    let mut n = params.min_nodes.next_power_of_two().max(8);
    let mut coarse = on_grid(eps_x, eps_z, params.orders, n);
    // Per quantity (C_k, F_x,k, F_z,k for each k): the change at the previous doubling.
    let mut previous: Option<(Vec<f64>, f64)> = None;
    loop {
        let fine = on_grid(eps_x, eps_z, params.orders, 2 * n);
        let mut changes = Vec::new();
        let mut relative = Vec::new();
        for (a, b) in coarse.iter().zip(&fine) {
            let s = b.scale.max(f64::MIN_POSITIVE);
            let ls = b.load_scale.max(f64::MIN_POSITIVE);
            for (d, sc) in [
                ((a.load - b.load).abs(), ls),
                ((a.fx - b.fx).abs(), s),
                ((a.fz - b.fz).abs(), s),
            ] {
                changes.push(d);
                relative.push(d / sc);
            }
        }
        let worst = relative.iter().copied().fold(0.0, f64::max);
        // The torques' changes, after the forces' (indices 3(K+1)..): in the estimates only.
        let forces_len = changes.len();
        for (a, b) in coarse.iter().zip(&fine) {
            changes.push((a.torque - b.torque).abs());
            changes.push((a.outer_torque - b.outer_torque).abs());
        }
        // Converged to tolerance; or, near contact at high order, settled on the rounding
        // plateau: resolved (changes already small) and no longer falling geometrically.
        // On the plateau the estimate is twice the larger of the last two changes.
        let plateau = previous
            .as_ref()
            .map(|(_, prev_worst)| worst <= PLATEAU_TOL && worst * 10.0 > *prev_worst);
        let settled = worst <= params.rel_tol || plateau == Some(true);
        if settled {
            // Rounding: 64 u log₂N ∫|p_k|, plus 4 u √N times the size of the cancelling terms
            // (the FFT's rounding error grows like √N times the largest entries; without it the
            // bound fell short of the true error for 1 − ε ≤ 5e-5).
            let floor = |scale: f64, cancel: f64| {
                let nodes = (2 * n) as f64;
                f64::EPSILON * (64.0 * nodes.log2() * scale + 4.0 * nodes.sqrt() * cancel)
            };
            let on_plateau = worst > params.rel_tol;
            let bound = |i: usize| {
                if on_plateau {
                    let p = previous.as_ref().map_or(0.0, |p| p.0[i]);
                    2.0 * changes[i].max(p)
                } else {
                    // Twice the change: the change also carries the rounding of both grids.
                    2.0 * changes[i]
                }
            };
            let method = format!(
                "Fourier-spectral in θ, {} nodes, error estimate = {}",
                2 * n,
                if on_plateau {
                    "2 × larger of the last two changes under doubling (rounding plateau) + rounding"
                } else {
                    "2 × change from N/2 nodes + rounding"
                }
            );
            // Evidence from grid doubling, not a proof: an estimate.
            let est = |v: f64, i: usize, scale: f64, cancel: f64| {
                // + 0.0: no −0 in the output.
                Estimate::estimate(v + 0.0, bound(i) + floor(scale, cancel), method.clone())
            };
            return Ok(JournalNumeric {
                load: fine
                    .iter()
                    .enumerate()
                    .map(|(k, b)| est(b.load, 3 * k, b.load_scale, b.load_scale))
                    .collect(),
                force_x: fine
                    .iter()
                    .enumerate()
                    .map(|(k, b)| est(b.fx, 3 * k + 1, b.scale, b.cancel))
                    .collect(),
                force_z: fine
                    .iter()
                    .enumerate()
                    .map(|(k, b)| est(b.fz, 3 * k + 2, b.scale, b.cancel))
                    .collect(),
                torque: fine
                    .iter()
                    .enumerate()
                    .map(|(k, b)| est(b.torque, forces_len + 2 * k, b.torque_scale, b.torque_scale))
                    .collect(),
                outer_torque: fine
                    .iter()
                    .enumerate()
                    .map(|(k, b)| {
                        est(
                            b.outer_torque,
                            forces_len + 2 * k + 1,
                            b.torque_scale,
                            b.torque_scale,
                        )
                    })
                    .collect(),
                nodes: 2 * n,
            });
        }
        if 2 * n >= params.max_nodes {
            return Err(JournalNumericError::NotConverged {
                nodes: 2 * n,
                reached: worst,
                wanted: params.rel_tol,
            });
        }
        previous = Some((changes, worst));
        n *= 2;
        coarse = fine;
    }
}
