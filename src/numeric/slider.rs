//! The soft slider to third order, numerically: $L_3(Y)$ for the half-space kernel
//! $K_Y[p](x) = \int p(x')\log\frac{Y}{(x-x')^2}dx'$.
//!
//! The expansion is the grid engine's ([`super::grid_series`]) on $h_0 = 1 + x^2$ with the
//! half-space's grid action ([`SpectralGrid::half_space`]: the Hilbert transform on the line as the
//! conjugate function on the circle), and $L_3 = -\int x\,p_3'\,dx$. The terms carrying
//! $\log(1+x^2) = -2\log\cos\theta$ are only finitely smooth at $\theta = \pm\pi/2$, so
//! convergence is algebraic (fast: they come with high powers of $\cos\theta$); the error
//! estimate is the change to the neighbouring grids plus a rounding floor.

pub use super::grid_series::GridKernel;
use super::grid_series::{series_on, PowerContact, SpectralGrid};
use crate::value::Estimate;

/// The slider's grid: the solver below uses its $t = 1/(1+x^2)$ and its half-space action.
type Grid = SpectralGrid;

/// $L_1$, $L_2$, $L_3$ (and $C_1$, $C_2$) of the slider on an $N$-node grid.
#[derive(Clone, Debug)]
pub struct SliderOrders {
    pub lift: [f64; 4],
    pub load: [f64; 3],
    /// $p_1$ at the nodes, with the nodes (for checks against the exact $p_1$).
    pub nodes: Vec<f64>,
    pub pressure1: Vec<f64>,
}

/// The slider expansion through $\eta^3$ at $\log Y$ = `log_y`, on `n` (a power of 2) nodes.
pub fn slider_orders(log_y: f64, n: usize) -> SliderOrders {
    expansion_orders(GridKernel::HalfSpace { log_y }, n)
}

/// $K_Y[f]$ at the `n` nodes for $f$ given as a function of $x$: the nodes and the values.
pub fn half_space_on_grid(f: &dyn Fn(f64) -> f64, log_y: f64, n: usize) -> (Vec<f64>, Vec<f64>) {
    let g = Grid::new(n);
    let v: Vec<f64> = g.x.iter().map(|&x| f(x)).collect();
    let k = g.half_space(&v, log_y);
    (g.x, k)
}

/// The expansion through $\eta^3$ on $h_0 = 1 + x^2$ for either grid kernel, on `n` (a power
/// of 2) nodes.
pub fn expansion_orders(kernel: GridKernel, n: usize) -> SliderOrders {
    let mut s = series_on(&Grid::new(n), &PowerContact { n: 1 }, &kernel, 3);
    SliderOrders {
        lift: [s.lift[0], s.lift[1], s.lift[2], s.lift[3]],
        load: [s.load[0], s.load[1], s.load[2]],
        pressure1: s.pressure.swap_remove(1),
        nodes: s.nodes,
    }
}

/// $L_3$ at $\log Y$ = `log_y` with an error estimate, from $N = 2048$ nodes.
///
/// The estimate is the larger change to the neighbouring grids ($1024$ and $4096$ nodes) plus a
/// rounding floor $10^{-13}(1 + |L_3|)$. Measured against the exact law
/// $L_3(Y) = L_3(1) - \frac{27\pi^4}{64}\log Y$ over $|\log Y| \le 745$: the truncation error at
/// $N = 1024$ is below $10^{-11}$, and the rounding at $N \le 4096$ is below $2\cdot10^{-14}|L_3|$
/// (it grows with $|\log Y|$ through $L_3$: the order-3 products carry $h_2 \ni L_1\log Y$).
pub fn slider_lift3(log_y: f64) -> Estimate {
    let l = |n: usize| slider_orders(log_y, n).lift[3];
    let (a, b, c) = (l(1024), l(2048), l(4096));
    let floor = 1e-13 * (1.0 + b.abs());
    Estimate::estimate(
        b,
        (b - a).abs().max((c - b).abs()) + floor,
        "Fourier spectral in θ = arctan x (Hilbert transform as the conjugate function), N = 2048 (error: largest change to N = 1024 and N = 4096, plus a rounding floor)",
    )
}

/// A full nonlinear solution of the soft slider at one softness (no expansion in $\eta$).
#[derive(Clone, Debug)]
pub struct SliderSolution {
    pub eta: f64,
    /// $L = \int p\,dx$.
    pub lift: f64,
    /// $C$ in $h^3p' = C - 6h$.
    pub load: f64,
    /// $\max_j |p_j - F(p)_j|$ at the last Newton iterate.
    pub residual: f64,
    pub nodes: usize,
    pressure: Vec<f64>,
}

/// Why a nonlinear slider solve failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SliderSolveError {
    #[error("the gap closed (min h = {min_gap:.3e}) at η = {eta}")]
    GapClosed { eta: f64, min_gap: f64 },
    #[error("Newton did not converge at η = {eta}: residual {residual:.3e} after {iterations} iterations")]
    NoConvergence {
        eta: f64,
        residual: f64,
        iterations: usize,
    },
}

impl Grid {
    /// The Reynolds map $F$: the pressure that the gap $h = 1 + x^2 + \eta K_Y[p]$ produces,
    /// $F(p) = \int_{-\infty}^x (C - 6h)/h^3$, with $C = 6\int h^{-2}/\int h^{-3}$ so that it
    /// vanishes at both ends. A solution is a fixed point $p = F(p)$. Returns $F(p)$ and $C$.
    fn reynolds(&self, p: &[f64], eta: f64, log_y: f64) -> Result<(Vec<f64>, f64), f64> {
        let k = self.half_space(p, log_y);
        // h·t = 1 + η t K_Y[p] keeps the arithmetic in O(1) numbers at large |x|.
        let ht: Vec<f64> = k
            .iter()
            .zip(&self.t)
            .map(|(kv, t)| 1.0 + eta * t * kv)
            .collect();
        let min = ht.iter().cloned().fold(f64::INFINITY, f64::min);
        if min <= 0.0 || !min.is_finite() {
            return Err(min);
        }
        // h^{-m} = t^m (ht)^{-m}.
        let inv2: Vec<f64> = ht
            .iter()
            .zip(&self.t)
            .map(|(g, t)| t * t / (g * g))
            .collect();
        let inv3: Vec<f64> = inv2
            .iter()
            .zip(&ht)
            .zip(&self.t)
            .map(|((a, g), t)| a * t / g)
            .collect();
        let c = 6.0 * self.integral(&inv2) / self.integral(&inv3);
        // (C − 6h)/h³ = C h⁻³ − 6 h⁻².
        let f: Vec<f64> = inv3
            .iter()
            .zip(&inv2)
            .map(|(a3, a2)| c * a3 - 6.0 * a2)
            .collect();
        Ok((self.antiderivative(&f), c))
    }
}

/// Solves the soft slider $h^3 p' = C - 6h$, $h = 1 + x^2 + \eta K_Y[p]$, on `n` nodes by
/// Newton's method on $p = F(p)$ (Jacobian by differences, LU by faer), continued in $\eta$
/// from the rigid solution or from `start`.
pub fn solve_slider(
    log_y: f64,
    eta: f64,
    n: usize,
    start: Option<&SliderSolution>,
) -> Result<SliderSolution, SliderSolveError> {
    let g = Grid::new(n);
    let (mut p, mut at) = match start {
        Some(s) if s.nodes == n => (s.pressure.clone(), s.eta),
        _ => {
            let p0: Vec<f64> =
                g.x.iter()
                    .map(|&x| 2.0 * x / (1.0 + x * x).powi(2))
                    .collect();
            (p0, 0.0)
        }
    };
    // Continuation in steps small enough that the previous solution is a good start.
    let steps = ((eta - at).abs() / 0.05).ceil().max(1.0) as usize;
    let mut last = None;
    for s in 1..=steps {
        let e = at + (eta - at) * s as f64 / steps as f64;
        let sol = newton(&g, log_y, e, p)?;
        p = sol.pressure.clone();
        last = Some(sol);
    }
    at = eta;
    let mut sol = last.expect("at least one step");
    sol.eta = at;
    Ok(sol)
}

fn newton(
    g: &Grid,
    log_y: f64,
    eta: f64,
    mut p: Vec<f64>,
) -> Result<SliderSolution, SliderSolveError> {
    use faer::prelude::Solve;
    let n = g.n;
    let closed = |min_gap: f64| SliderSolveError::GapClosed { eta, min_gap };
    let mut residual = f64::INFINITY;
    for it in 0..30 {
        let (fp, c) = g.reynolds(&p, eta, log_y).map_err(closed)?;
        let r: Vec<f64> = p.iter().zip(&fp).map(|(a, b)| a - b).collect();
        residual = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if residual < 1e-13 {
            return Ok(SliderSolution {
                eta,
                lift: g.integral(&fp),
                load: c,
                residual,
                nodes: n,
                pressure: fp,
            });
        }
        // J = I − ∂F/∂p, by forward differences.
        let mut jac = faer::Mat::<f64>::zeros(n, n);
        for j in 0..n {
            let step = 1e-7 * p[j].abs().max(1e-3);
            let mut q = p.clone();
            q[j] += step;
            let (fq, _) = g.reynolds(&q, eta, log_y).map_err(closed)?;
            for i in 0..n {
                jac[(i, j)] = f64::from(i == j) - (fq[i] - fp[i]) / step;
            }
        }
        let mut rhs = faer::Mat::from_fn(n, 1, |i, _| r[i]);
        jac.partial_piv_lu().solve_in_place(&mut rhs);
        for i in 0..n {
            p[i] -= rhs[(i, 0)];
        }
        if it == 29 {
            break;
        }
    }
    Err(SliderSolveError::NoConvergence {
        eta,
        residual,
        iterations: 30,
    })
}

/// The largest η the maximum search goes to; the lift of the slider has its maximum well
/// below (η ≈ 0.25 at Y = 1000, ≈ 0.7 at Y = 3) or the gap closes first (Y ≤ 1).
pub const ETA_SEARCH_CEILING: f64 = 10.0;

/// The maximum of $L(\eta)$ on one grid.
#[derive(Clone, Debug, PartialEq)]
pub struct LiftMaximum {
    pub eta: f64,
    pub lift: f64,
    /// $d^2L/d\eta^2$ at `eta` by a central difference of step `step/4`: negative.
    pub curvature: f64,
    /// The scan step whose neighbours of the best point bracketed the maximum.
    pub step: f64,
    /// The bracket $(\eta_{i-1}, \eta_{i+1})$ around the scan's best point $\eta_i$.
    pub bracket: (f64, f64),
}

/// η to six decimals without trailing zeros (scan points are multiples of the step).
fn trim(eta: f64) -> String {
    let s = format!("{eta:.6}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// Why no maximum of the lift is reported.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MaximumError {
    #[error("no interior maximum of the lift L(η) in the searched range: on {nodes} nodes L increases over all {points} scanned softnesses up to η = {} (L = {lift_there:.6}), and {beyond}", trim(*searched_to))]
    NoInteriorMaximum {
        nodes: usize,
        points: usize,
        searched_to: f64,
        lift_there: f64,
        beyond: String,
    },
    #[error("the search for a maximum of L(η) found no solution at any softness down to η = {eta}: {source}")]
    NoSolution { eta: f64, source: SliderSolveError },
    #[error("the golden-section search for the maximum of L(η) ended at η = {eta}, the end of its bracket [{from}, {to}], or at d²L/dη² = {curvature:e} ≥ 0: not a maximum")]
    NotAMaximum {
        eta: f64,
        from: f64,
        to: f64,
        curvature: f64,
    },
    #[error(transparent)]
    Solve(#[from] SliderSolveError),
}

/// The softness of largest lift and that lift on `n` nodes, calling `on_solve` after every
/// full solve (for a progress bar).
///
/// A scan $\eta_i = i\,\Delta$ with continuation ($\Delta = 0.025$, up to 40 points, stopping eight
/// points past its best: $L(\eta)$ is taken to rise to one maximum and then fall) brackets the
/// maximum between the neighbours of its best point; the scan goes on past $40\Delta$ while
/// $L$ still increases (up to [`ETA_SEARCH_CEILING`] or until the solve fails, as when the
/// gap closes: then there is no interior maximum, an error), and restarts with $\Delta/20$ when
/// the best point is the first one (or the first solve fails), which happens at large $Y$.
/// Golden-section search in the bracket; the result is a maximum only if it lies strictly
/// inside the bracket with $d^2L/d\eta^2 < 0$.
pub fn slider_lift_maximum(
    log_y: f64,
    n: usize,
    on_solve: &mut dyn FnMut(),
) -> Result<LiftMaximum, MaximumError> {
    let mut step = 0.025;
    let (best, scan, step) = 'refine: loop {
        let mut scan: Vec<SliderSolution> = Vec::new();
        let mut failure = None;
        for i in 1.. {
            let eta = step * i as f64;
            if eta > ETA_SEARCH_CEILING * (1.0 + 1e-12) {
                break;
            }
            match solve_slider(log_y, eta, n, scan.last()) {
                Ok(s) => {
                    on_solve();
                    scan.push(s);
                }
                Err(e) => {
                    failure = Some(e);
                    break;
                }
            }
            let last = scan.len() - 1;
            let top = (0..scan.len())
                .max_by(|&a, &b| scan[a].lift.total_cmp(&scan[b].lift))
                .expect("a point");
            // Past 40 points only while L still increases; eight points below the best
            // already bracket it (L(η) rises to one maximum and then falls).
            if (i >= 40 && top < last) || last - top >= 8 {
                break;
            }
        }
        let too_fine = step < 1e-6;
        let top = (0..scan.len()).max_by(|&a, &b| scan[a].lift.total_cmp(&scan[b].lift));
        match top {
            None | Some(0) if !too_fine => {
                step /= 20.0;
                continue 'refine;
            }
            None => {
                return Err(MaximumError::NoSolution {
                    eta: step,
                    source: failure.expect("the scan stopped at a failure"),
                })
            }
            Some(t) if t + 1 == scan.len() => {
                let beyond = match failure {
                    Some(e) => format!(
                        "beyond it the solve fails ({e}): the lift grows until the solutions end"
                    ),
                    None => "the search stops there (its ceiling): try the series L₁η + L₃η³, or a larger Y, whose maximum is at smaller η".to_string(),
                };
                return Err(MaximumError::NoInteriorMaximum {
                    nodes: n,
                    points: scan.len(),
                    searched_to: scan[t].eta,
                    lift_there: scan[t].lift,
                    beyond,
                });
            }
            Some(t) => break (t, scan, step),
        }
    };
    let (from, to) = if best == 0 {
        (0.0, scan[1].eta)
    } else {
        (scan[best - 1].eta, scan[best + 1].eta)
    };
    let warm = &scan[best];
    let mut lift = |eta: f64| {
        let l = solve_slider(log_y, eta, n, Some(warm)).map(|s| s.lift);
        on_solve();
        l
    };
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    let (mut a, mut b) = (from, to);
    let (mut c, mut d) = (b - ratio * (b - a), a + ratio * (b - a));
    let (mut fc, mut fd) = (lift(c)?, lift(d)?);
    let tol = 1e-9 * to;
    while b - a > tol {
        if fc > fd {
            (b, d, fd) = (d, c, fc);
            c = b - ratio * (b - a);
            fc = lift(c)?;
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + ratio * (b - a);
            fd = lift(d)?;
        }
    }
    let eta = 0.5 * (a + b);
    let top = lift(eta)?;
    let h = step / 4.0;
    let curvature = (lift(eta + h)? - 2.0 * top + lift(eta - h)?) / (h * h);
    let inside = eta - from > 100.0 * tol && to - eta > 100.0 * tol;
    // A NaN curvature is not a maximum either.
    let concave = curvature < 0.0;
    if !inside || !concave {
        return Err(MaximumError::NotAMaximum {
            eta,
            from,
            to,
            curvature,
        });
    }
    Ok(LiftMaximum {
        eta,
        lift: top,
        curvature,
        step,
        bracket: (from, to),
    })
}

#[cfg(test)]
mod nonlinear_tests {
    use super::*;

    /// The maximum search: at Y = 1e300 (64 nodes) the maximum (η ≈ 0.026) lies near the
    /// first point of the default scan, so the scan must refine; at Y = 1 (128 nodes; 64 are
    /// too few beyond η ≈ 1) the lift increases until the solutions end, so there is no
    /// interior maximum (the old search reported the bracket end η = 1).
    #[test]
    fn maximum_search_refines_at_large_y_and_refuses_a_bracket_end() {
        let mut solves = 0;
        let m = slider_lift_maximum(1e300f64.ln(), 64, &mut || solves += 1).unwrap();
        assert!(m.step < 0.025, "{m:?}");
        assert!(m.bracket.0 < m.eta && m.eta < m.bracket.1, "{m:?}");
        assert!(m.curvature < 0.0 && (0.02..0.03).contains(&m.eta), "{m:?}");
        let side = |e: f64| solve_slider(1e300f64.ln(), e, 64, None).unwrap().lift;
        let h = 0.1 * m.step;
        assert!(
            side(m.eta - h) < m.lift && side(m.eta + h) < m.lift,
            "{m:?}"
        );
        assert!(solves > 40);
        match slider_lift_maximum(0.0, 128, &mut || {}) {
            Err(MaximumError::NoInteriorMaximum {
                searched_to, nodes, ..
            }) => {
                assert!(searched_to > 1.0 && nodes == 128, "{searched_to}")
            }
            other => panic!("{other:?}"),
        }
    }

    /// Small η: the full solve minus L₁η + L₃η³ (the order-by-order expansion: the same grid
    /// operators, but the linearised order equations instead of the fixed point) scales
    /// exactly like η⁵ — the same L₅ ≈ 5.84·10⁴ (Y = 1000) at η = 0.001,
    /// 0.002 and 0.004 — so the two agree through third order.
    #[test]
    fn full_solve_matches_the_expansion_at_small_softness() {
        let log_y = 1000f64.ln();
        let orders = slider_orders(log_y, 256);
        let l5: Vec<f64> = [0.001, 0.002, 0.004]
            .iter()
            .map(|&eta: &f64| {
                let s = solve_slider(log_y, eta, 256, None).unwrap();
                (s.lift - orders.lift[1] * eta - orders.lift[3] * eta.powi(3)) / eta.powi(5)
            })
            .collect();
        for v in &l5 {
            assert!((v / l5[0] - 1.0).abs() < 0.01, "{l5:?}");
        }
        assert!((5.5e4..6.2e4).contains(&l5[0]), "{l5:?}");
    }
}
