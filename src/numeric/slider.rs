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
use super::grid_series::{series_on, SpectralGrid};
use crate::contact::DegenerateContact;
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
    let mut s = series_on(&Grid::new(n), &DegenerateContact::cylinder(), &kernel, 3);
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

/// The slider's second-order load moments $F_2$, $I_2$ (drag and torque start at $\eta^2$: the
/// half-space is symmetric, $F_1 = I_1 = 0$, and $A_k = 0$ by the identity for symmetric kernels)
/// at $\log Y$ = `log_y`, each with an error estimate.
///
/// The grid engine's moments ([`super::grid_series::loads_on`]) converge like $N^{-3}$ (the
/// $\log(1+x^2)$ terms of $h_2$; measured: the change halves by 8.00 per doubling from $N = 256$
/// to $8192$, in $F_2$, $I_2$ and in $A_2$, whose exact value is 0), so they are extrapolated:
/// $R(N) = v(2N) + [v(2N) - v(N)]/7$ from $N = 8192$ and from $N = 4096$; the value is the first,
/// the error their difference plus a rounding floor $10^{-13}(1 + |v|)$ (an estimate: the rate is
/// measured, not proved). Both are linear in $\log Y$: the $\log Y$ part of $h_2 = K_Y[p_1]$ is the
/// constant $L_1\log Y$, whose moments are $-\pi$ and $-\pi/2$, so
/// $F_2(Y) = F_2(1) - \frac{3\pi^3}{8}\log Y$, $I_2(Y) = I_2(1) - \frac{3\pi^3}{16}\log Y$.
pub fn slider_loads2(log_y: f64) -> [Estimate; 2] {
    use super::grid_series::grid_loads;
    let kernel = GridKernel::HalfSpace { log_y };
    let at = |n: usize| {
        let l = grid_loads(&DegenerateContact::cylinder(), &kernel, 2, n).1;
        [l.form[2], l.inverse_gap[2]]
    };
    let (a, b, c) = (at(4096), at(8192), at(16384));
    let one = |i: usize, name: &str| {
        let fine = c[i] + (c[i] - b[i]) / 7.0;
        let coarse = b[i] + (b[i] - a[i]) / 7.0;
        Estimate::estimate(
            fine,
            (fine - coarse).abs() + 1e-13 * (1.0 + fine.abs()),
            format!("{name} from the grid engine's second order, Fourier spectral in θ = arctan x, extrapolated from N = 8192 and 16384 at the measured rate N⁻³ (error: change from the extrapolation from N = 4096 and 8192, plus a rounding floor)"),
        )
    };
    [one(0, "F₂"), one(1, "I₂")]
}

// The solver half: the slider as a problem of the one nonlinear solver
// (`numeric::nonlinear`): its Newton, continuation and maximiser.
use super::nonlinear::continuation::{continuation, ContinuationError, ContinuationParams};
use super::nonlinear::maximum::{ladder_maximum, maximize, MaximizerError, MaximizerParams};
use super::nonlinear::newton::NewtonParams;
use super::nonlinear::problem::{sensitivity_by_central_differences, DiscreteProblem};
use crate::value::Estimate as Measured;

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
    #[error("the Jacobian at η = {eta} is singular (a fold of the solution branch)")]
    Singular { eta: f64 },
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

/// The slider as a discretised problem: $R(p, \eta) = p - F(p)$ at the nodes, Jacobian and
/// $\partial R/\partial\eta$ by forward differences (the default of [`DiscreteProblem`]).
struct SliderProblem<'a> {
    grid: &'a Grid,
    log_y: f64,
}

impl SliderProblem<'_> {
    fn reynolds(&self, p: &[f64], eta: f64) -> Result<(Vec<f64>, f64), SliderSolveError> {
        self.grid
            .reynolds(p, eta, self.log_y)
            .map_err(|min_gap| SliderSolveError::GapClosed { eta, min_gap })
    }
    /// $L = \int F(p)\,dx$.
    fn lift(&self, p: &[f64], eta: f64) -> Result<f64, SliderSolveError> {
        Ok(self.grid.integral(&self.reynolds(p, eta)?.0))
    }
}

impl DiscreteProblem<f64> for SliderProblem<'_> {
    type Error = SliderSolveError;
    fn size(&self) -> usize {
        self.grid.n
    }
    fn residual(&self, eta: f64, p: &[f64]) -> Result<Vec<f64>, SliderSolveError> {
        let (fp, _) = self.reynolds(p, eta)?;
        Ok(p.iter().zip(&fp).map(|(a, b)| a - b).collect())
    }
}

/// Newton for the slider, with the controls its own Newton had before the unification: full
/// steps to a residual of $10^{-13}$, at most 30 of them, no contraction test and no polishing.
const SLIDER_NEWTON: NewtonParams = NewtonParams {
    tolerance: 1e-13,
    max_iterations: 30,
    damping: 1.0,
    contraction: None,
    polish: false,
};

/// Longest continuation step in η: a previous solution this close is a good start.
const SLIDER_STEP: f64 = 0.05;

/// Solves the soft slider $h^3 p' = C - 6h$, $h = 1 + x^2 + \eta K_Y[p]$, on `n` nodes by
/// the one Newton ([`super::nonlinear::newton`]) on $p = F(p)$ (Jacobian by differences, LU by
/// faer), continued in η ([`super::nonlinear::continuation`], steps of at most 0.05, halved up
/// to four times on failure, secant predictor) from the rigid solution or from `start`.
pub fn solve_slider(
    log_y: f64,
    eta: f64,
    n: usize,
    start: Option<&SliderSolution>,
) -> Result<SliderSolution, SliderSolveError> {
    let g = Grid::new(n);
    let problem = SliderProblem { grid: &g, log_y };
    let (p, at) = match start {
        Some(s) if s.nodes == n => (s.pressure.clone(), s.eta),
        _ => {
            let p0: Vec<f64> =
                g.x.iter()
                    .map(|&x| 2.0 * x / (1.0 + x * x).powi(2))
                    .collect();
            (p0, 0.0)
        }
    };
    let steps = ((eta - at).abs() / SLIDER_STEP).ceil().max(1.0);
    let step = 1.0 / steps;
    let params = ContinuationParams {
        initial_step: step,
        max_step: step,
        min_step: step / 16.0,
        max_steps: steps as usize + 16,
        fast_iterations: 0,
    };
    // τ = 1 is exactly the target.
    let path = |tau: f64| {
        let e = if tau >= 1.0 {
            eta
        } else {
            at + (eta - at) * tau
        };
        (e, eta - at)
    };
    let done = continuation(&problem, &path, p, &SLIDER_NEWTON, &params).map_err(|e| {
        match (e.problem_error(), &e) {
            (Some(cause), _) => cause.clone(),
            (None, ContinuationError::Stalled { reached, last, .. }) => {
                SliderSolveError::NoConvergence {
                    eta: *reached,
                    residual: e.residual(),
                    iterations: last.as_ref().map_or(0, |f| f.iteration),
                }
            }
            (None, ContinuationError::Refused { error, .. }) => error.clone(),
        }
    })?;
    let (fp, c) = problem.reynolds(&done.z, eta)?;
    Ok(SliderSolution {
        eta,
        lift: g.integral(&fp),
        load: c,
        residual: done.residual,
        nodes: n,
        pressure: fp,
    })
}

/// $dL/d\eta$ at a solution by implicit differentiation: $\dot p = -J^{-1}\partial_\eta R$
/// ([`sensitivity`], differences for both), then the derivative of $L(p, \eta) = \int F(p)$
/// along $(\dot p, 1)$ by a central difference (step $10^{-6}\max(\eta, 10^{-3})$: rounding
/// $\sim 10^{-10}$, truncation $\sim 10^{-12}$).
pub fn slider_lift_slope(log_y: f64, s: &SliderSolution) -> Result<f64, SliderSolveError> {
    let g = Grid::new(s.nodes);
    let problem = SliderProblem { grid: &g, log_y };
    let eta = s.eta;
    let dp = sensitivity_by_central_differences(&problem, eta, &s.pressure)?
        .ok_or(SliderSolveError::Singular { eta })?;
    let h = 1e-6 * eta.abs().max(1e-3);
    let along =
        |t: f64| -> Vec<f64> { s.pressure.iter().zip(&dp).map(|(p, d)| p + t * d).collect() };
    let up = problem.lift(&along(h), eta + h)?;
    let down = problem.lift(&along(-h), eta - h)?;
    Ok((up - down) / (2.0 * h))
}

/// The largest η the maximum search goes to; the lift of the slider has its maximum well
/// below (η ≈ 0.25 at Y = 1000, ≈ 0.7 at Y = 3) or the gap closes first (Y ≤ 1).
pub const ETA_SEARCH_CEILING: f64 = 10.0;

/// The maximum of $L(\eta)$ on one grid.
#[derive(Clone, Debug, PartialEq)]
pub struct LiftMaximum {
    pub eta: f64,
    pub lift: f64,
    /// $d^2L/d\eta^2$ at `eta` by a central difference of $dL/d\eta$: negative.
    pub curvature: f64,
    /// The root-finder's own error estimate for `eta` on this grid (its tolerance plus the
    /// scatter of $dL/d\eta$ over $|L''|$: see [`super::nonlinear::maximum::Stationary::error`]).
    pub root_error: f64,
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
    #[error("the search for the maximum of L(η) (root of dL/dη) ended at η = {eta}, the end of its bracket [{from}, {to}], or at d²L/dη² = {curvature:e} ≥ 0: not a maximum")]
    NotAMaximum {
        eta: f64,
        from: f64,
        to: f64,
        curvature: f64,
    },
    #[error(
        "dL/dη does not change sign from + to − in the scan's bracket [{from}, {to}]: {reason}"
    )]
    NotBracketed { from: f64, to: f64, reason: String },
    #[error("the maximum needs at least two grids, increasing, for an error estimate; got {0:?}")]
    Grids(Vec<usize>),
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
/// In the bracket, the one maximiser ([`maximize`]: Brent's method on $dL/d\eta = 0$, with
/// $dL/d\eta$ from [`slider_lift_slope`]); the result is a maximum only if it lies strictly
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
    let params = MaximizerParams {
        tolerance: 1e-10 * to,
        ..MaximizerParams::default()
    };
    // Each solve starts from the last one (the scan's best point first).
    let mut state = scan[best].clone();
    let stationary = {
        let mut slope = |eta: f64| -> Result<f64, SliderSolveError> {
            let s = solve_slider(log_y, eta, n, Some(&state))?;
            on_solve();
            let d = slider_lift_slope(log_y, &s)?;
            state = s;
            Ok(d)
        };
        maximize(&mut slope, (from, to), (from, to), &params)
    }
    .map_err(|e| match e {
        MaximizerError::Evaluation(e) => MaximumError::Solve(e),
        other => MaximumError::NotBracketed {
            from,
            to,
            reason: other.to_string(),
        },
    })?;
    let (eta, curvature) = (stationary.at, stationary.curvature);
    let top = solve_slider(log_y, eta, n, Some(&state))?;
    on_solve();
    let margin = 100.0 * params.tolerance;
    if !(stationary.is_interior_maximum(from + margin, to - margin)) {
        return Err(MaximumError::NotAMaximum {
            eta,
            from,
            to,
            curvature,
        });
    }
    Ok(LiftMaximum {
        eta,
        lift: top.lift,
        curvature,
        root_error: stationary.error,
        step,
        bracket: (from, to),
    })
}

/// The maximum of the lift over a ladder of grids, with the ladder's error estimates.
#[derive(Clone, Debug, PartialEq)]
pub struct SliderMaximum {
    /// $\eta_{\max}$ (finest grid) with the ladder's error estimate.
    pub eta: Measured,
    /// $L(\eta_{\max})$ (finest grid) with the ladder's error estimate.
    pub lift: Measured,
    /// $d^2L/d\eta^2$ at the maximum (finest grid).
    pub curvature: f64,
    /// Each grid's maximum, coarsest first.
    pub levels: Vec<LiftMaximum>,
}

/// [`slider_lift_maximum`] on each of `nodes` (increasing, at least two), with the error of
/// the finest grid's maximum estimated by the one ladder rule
/// ([`ladder_maximum`]: the change between grids, at least the root's tolerance). The
/// convergence in $N$ is algebraic but fast (module docs), so the change from $N/2$ to $N$
/// exceeds the error at $N$. An estimate, not a bound.
pub fn slider_maximum(
    log_y: f64,
    nodes: &[usize],
    on_solve: &mut dyn FnMut(),
) -> Result<SliderMaximum, MaximumError> {
    if nodes.len() < 2 || nodes.windows(2).any(|w| w[1] <= w[0]) {
        return Err(MaximumError::Grids(nodes.to_vec()));
    }
    let levels = nodes
        .iter()
        .map(|&n| slider_lift_maximum(log_y, n, on_solve))
        .collect::<Result<Vec<_>, _>>()?;
    let finest = levels.last().expect("two grids");
    let positions: Vec<f64> = levels.iter().map(|l| l.eta).collect();
    let lifts: Vec<f64> = levels.iter().map(|l| l.lift).collect();
    let tolerance = finest.root_error;
    let (eta, lift) = ladder_maximum(
        &positions,
        &lifts,
        0.0,
        *nodes.last().expect("two grids"),
        tolerance,
        "L",
    )
    .expect("two grids");
    Ok(SliderMaximum {
        eta,
        lift,
        curvature: finest.curvature,
        levels,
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

    /// Both problems run through the one Newton: the Winkler layer (analytic Jacobian) and
    /// the slider (Jacobian by differences) are solved by the same `newton::newton`, called
    /// through one generic function, and give what their solvers give; the Winkler layer
    /// with the trait's default difference Jacobian reaches the same root as with its exact one.
    #[test]
    fn both_problems_run_through_the_one_newton() {
        use crate::numeric::grid::PeriodicGrid;
        use crate::numeric::nonlinear::newton::{newton, NewtonParams};
        use crate::numeric::thin_layer::{self, Mapping, Problem, RigidGap, SolverParams};
        use faer::Mat;

        fn run<P: DiscreteProblem<f64>>(
            p: &P,
            eta: f64,
            z: Vec<f64>,
            np: &NewtonParams,
        ) -> Vec<f64> {
            newton(p, eta, z, np).unwrap_or_else(|f| panic!("{f}")).z
        }
        /// Only the residual: the Jacobian is the trait's default, by differences.
        struct Differenced<'a>(&'a Problem<'a>);
        impl DiscreteProblem<f64> for Differenced<'_> {
            type Error = thin_layer::SolveError;
            fn size(&self) -> usize {
                DiscreteProblem::<f64>::size(self.0)
            }
            fn residual(&self, eta: f64, z: &[f64]) -> Result<Vec<f64>, Self::Error> {
                self.0.residual(eta, z)
            }
        }

        // The Winkler layer at η = 0.3 on 33 nodes: the one Newton from the rigid solution.
        let sp = SolverParams {
            nodes: 33,
            max_spectral_tail: f64::INFINITY,
            ..SolverParams::default()
        };
        let grid = PeriodicGrid::new(33);
        let winkler = Problem::new(&grid, Mapping::default(), RigidGap::PARABOLIC);
        let z = run(&winkler, 0.3, vec![0.0; 33], &sp.newton());
        let solved = thin_layer::solve(0.3, &sp).unwrap();
        assert_eq!(solved.continuation_steps, 0);
        let expected = winkler.unknowns(&solved);
        for (a, b) in z.iter().zip(&expected) {
            assert!((a - b).abs() < 1e-15, "{a} vs {b}");
        }
        let exact: Mat<f64> = winkler.jacobian(0.3, &z).unwrap();
        let differenced = Differenced(&winkler).jacobian(0.3, &z).unwrap();
        assert!((0..33).all(|i| (0..33)
            .all(|j| (exact[(i, j)] - differenced[(i, j)]).abs()
                < 1e-5 * (1.0 + exact[(i, j)].abs()))));
        let np = NewtonParams {
            contraction: None,
            tolerance: 1e-12,
            ..sp.newton()
        };
        let zd = run(&Differenced(&winkler), 0.3, vec![0.0; 33], &np);
        for (a, b) in zd.iter().zip(&expected) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }

        // The slider at Y = 1000, η = 0.05 on 64 nodes: the same Newton from p₀.
        let log_y = 1000f64.ln();
        let g = Grid::new(64);
        let slider = SliderProblem { grid: &g, log_y };
        let p0: Vec<f64> =
            g.x.iter()
                .map(|&x| 2.0 * x / (1.0 + x * x).powi(2))
                .collect();
        let p = run(&slider, 0.05, p0, &SLIDER_NEWTON);
        let lift = g.integral(&g.reynolds(&p, 0.05, log_y).unwrap().0);
        assert_eq!(lift, solve_slider(log_y, 0.05, 64, None).unwrap().lift);
    }

    /// The slider's dL/dη by implicit differentiation (central differences for J and ∂R/∂η)
    /// agrees with the Richardson extrapolation of central differences of full solves
    /// (h = 1e-3 and 2e-3; their own error is O(h⁴)): to 3e-7 relative, where forward
    /// differences for J and ∂R/∂η were 3e-6 off.
    #[test]
    fn slider_lift_slope_matches_a_difference_of_solves() {
        let log_y = 1000f64.ln();
        let s = solve_slider(log_y, 0.2, 64, None).unwrap();
        let slope = slider_lift_slope(log_y, &s).unwrap();
        let central = |h: f64| {
            let up = solve_slider(log_y, 0.2 + h, 64, Some(&s)).unwrap().lift;
            let down = solve_slider(log_y, 0.2 - h, 64, Some(&s)).unwrap().lift;
            (up - down) / (2.0 * h)
        };
        let extrapolated = (4.0 * central(1e-3) - central(2e-3)) / 3.0;
        assert!(
            (slope - extrapolated).abs() < 1e-6 * extrapolated.abs(),
            "{slope} vs {extrapolated}"
        );
    }

    /// The ladder maximum on 64 and 128 nodes contains the 256-node maximum within its
    /// estimated errors (η and L), and the errors are estimates, not bounds.
    #[test]
    fn slider_maximum_error_covers_a_finer_grid() {
        let log_y = 1000f64.ln();
        let m = slider_maximum(log_y, &[64, 128], &mut || {}).unwrap();
        let fine = slider_lift_maximum(log_y, 256, &mut || {}).unwrap();
        assert!(m.eta.contains(fine.eta), "{:?} vs {}", m.eta, fine.eta);
        assert!(m.lift.contains(fine.lift), "{:?} vs {}", m.lift, fine.lift);
        assert!(m.eta.error() < 1e-5 && m.lift.error() < 1e-7, "{m:?}");
        assert_eq!(m.eta.kind(), crate::value::ErrorKind::Estimate);
        assert!(matches!(
            slider_maximum(log_y, &[128, 64], &mut || {}),
            Err(MaximumError::Grids(_))
        ));
    }
}
