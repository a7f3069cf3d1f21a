//! The refinement ladder of the Winkler layer at real softness: nested grids with error
//! estimates (value::Estimate, kind estimate), continuation along sweeps, and the maximum of
//! the lift (by the one maximiser, [`super::maximum`]).
//!
//! A solve runs on a ladder of grids $N_0, 2N_0 - 1, 4N_0 - 3, \dots$ (each level starts
//! Newton from the previous level's pressure, interpolated), so the cold start — continuation
//! from the rigid solution where it is needed — happens on the cheap coarsest grid. With
//! exponential convergence $e_N \approx C\rho^N$ the differences $d_k$ between successive
//! levels satisfy $d_k \approx e_{k-1}$ and $e_k/e_{k-1} \le e_{k-1}/e_{k-2}$ (doubling
//! $N$ squares the ratio), so
//! $$ \operatorname{err}_k = \frac{d_k^2}{d_{k-1}} \quad (d_k < d_{k-1}), $$
//! else $d_k$, is an upper estimate of the error of the finest level once the convergence is
//! geometric. Before that (a grid that does not yet resolve a steep feature can converge
//! erratically: at $n = 2$, $\eta = 10^3$ the change from 129 to 257 nodes is $7\times10^{-9}$
//! but the error at 257 is $1.5\times10^{-8}$) the rule can be fooled, so the estimate is never
//! below the finest grid's spectral tail times the value (the relative size of its highest
//! resolved Fourier modes, which bounds the truncation error in practice), nor below the
//! rounding floor $N\varepsilon|v|$ of an $N$-node grid (for the lift $\varepsilon(N|L| + \sqrt N M)$,
//! $M$ the magnitude of the quadrature's terms: see `lift_scale`): the spectral derivative has norm
//! $\sim N$, so rounding in the collocation equations reaches the solution amplified about
//! $N$ times (measured: solves of one problem on 257 to 4097 nodes scatter by up to
//! $270\,\varepsilon$ relative at $\eta = 10^4$, $60\,\varepsilon$ at $\eta = 100$). Levels are
//! added until the estimate meets the requested relative tolerance for the lift; once the
//! floor alone exceeds it, more nodes cannot help and the solve stops and says so.
//!
//! At $0 < |\eta| <$ [`LINEAR_BELOW`] the products $\eta p$ would enter the subnormal range and
//! lose their digits, so the problem is solved at $\eta_s = \pm$[`LINEAR_BELOW`] and scaled: the
//! lift and $x_{\min}$ are odd in $\eta$ and the shifts $C - C_0$, $\Gamma - \Gamma_0$, $h_{\min} - 1$
//! even ($p(x; -\eta) = -p(-x; \eta)$ for every even $h_0$), each a power series, so
//! $L(\eta) = (\eta/\eta_s) L(\eta_s)\,(1 + O(\eta_s^2))$ with $\eta_s^2 = 10^{-300}$: the scaling is
//! exact to far below rounding, and the only added error is the final rounding of the
//! (possibly subnormal) result.

use serde::Serialize;

use super::maximum::{ladder_maximum, maximize, MaximizerError, MaximizerParams};
use crate::numeric::thin_layer::{
    sensitivity, solve, solve_from, GapMinimum, Mapping, RigidGap, SolveError, SolverParams,
    ThinLayerSolution,
};
use crate::value::Estimate;

/// Largest grid of a refinement ladder (LU cost grows like $N^3$: 4097 nodes take ~3 s).
pub const MAX_NODES: usize = 4097;

/// Below this $|\eta|$ the solve runs at $\pm$`LINEAR_BELOW` and is scaled (module docs).
pub const LINEAR_BELOW: f64 = 1e-150;

/// What the rounding of the loads (and of $\omega^*$) is relative to, at least:
/// $(1 + |\omega|)\min(|\eta|, 1)$ ([`RefinedLoads`]).
pub fn rounding_scale(omega: f64, eta: f64) -> f64 {
    (1.0 + omega.abs()) * eta.abs().min(1.0)
}

/// The rounding floor $N\varepsilon|v|$ of a value $v$ computed on an $N$-node grid.
fn rounding_floor(nodes: usize, v: f64) -> f64 {
    nodes as f64 * f64::EPSILON * v.abs()
}

/// The size the lift's rounding is relative to: $|L| + M/\sqrt N$ with $M = \sum_j |w_j K_j|$,
/// so that the floor is $\varepsilon(N|L| + \sqrt N M)$: at large $\eta$ the terms of the
/// quadrature cancel ($M/|L| \approx 20$ at $\eta = 100$, 250 at $10^4$), and rounding in
/// them adds up like a random walk (measured: at $\eta = 7\times10^3$ solutions on 513 to
/// 4097 nodes and three maps scatter by $3\times10^{-13}$ relative, $N\varepsilon$ alone is
/// $1.1\times10^{-13}$).
fn lift_scale(s: &ThinLayerSolution<f64>) -> f64 {
    s.lift.abs() + s.lift_magnitude / (s.nodes() as f64).sqrt()
}

/// A value of the ladder with its estimated error: the one result type, kind
/// [`ErrorKind::Estimate`](crate::value::ErrorKind::Estimate) (the error is a ladder difference,
/// not a proof). The old name, kept for callers.
pub type Refined = Estimate;

/// The method of a ladder estimate, as a reader sees it.
pub const LADDER_METHOD: &str = "Fourier collocation in θ on nested grids N, 2N − 1, … (error estimate: d_k²/d_{k−1} of the changes between grids, at least the finest grid's spectral tail and rounding floor)";

/// The finest of a sequence of refinements with the estimate of the module docs (`tail`: the
/// finest grid's relative spectral tail, 0 to ignore it; `nodes`: the finest grid, for the
/// rounding floor; `scale`: the size the rounding is relative to, at least the value — more for
/// a small difference computed beneath larger terms). `None` for a single level: no estimate
/// exists without a second grid.
pub fn ladder_estimate(values: &[f64], tail: f64, nodes: usize, scale: f64) -> Option<Estimate> {
    let v = *values.last().expect("at least one level");
    let floor = rounding_floor(nodes, scale.max(v.abs())) + tail * v.abs();
    let d: Vec<f64> = values.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
    let error = match d.as_slice() {
        [] => return None,
        [only] => *only,
        [.., prev, last] if last < prev => last * last / prev,
        [.., last] => *last,
    };
    Some(Estimate::estimate(v, error.max(floor), LADDER_METHOD))
}

/// Controls of [`solve_refined`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RefinedParams {
    /// Target relative error of the lift (estimated).
    pub relative_tolerance: f64,
    /// Nodes of the coarsest level (odd).
    pub coarsest_nodes: usize,
    /// No level beyond this many nodes.
    pub max_nodes: usize,
    /// At least this many levels (3 gives the first real error estimate).
    pub min_levels: usize,
    /// `None`: [`Mapping::for_softness`].
    pub mapping: Option<Mapping>,
    pub rigid_gap: RigidGap,
    /// Newton residual tolerance (absolute).
    pub newton_tolerance: f64,
    /// $\omega = \Omega R/V$ ([`SolverParams::rotation`]): solved as given.
    pub rotation: f64,
}

impl Default for RefinedParams {
    fn default() -> Self {
        RefinedParams {
            relative_tolerance: 1e-10,
            coarsest_nodes: 33,
            max_nodes: MAX_NODES,
            min_levels: 3,
            mapping: None,
            rigid_gap: RigidGap::PARABOLIC,
            newton_tolerance: 1e-12,
            rotation: 0.0,
        }
    }
}

/// One grid of the ladder.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Level {
    pub nodes: usize,
    pub lift: f64,
    pub load_constant: f64,
    pub gap_minimum: GapMinimum,
    pub spectral_tail: f64,
    pub residual: f64,
    pub iterations: usize,
    pub continuation_steps: usize,
}

/// A solve with error estimates from the ladder of grids.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RefinedSolution {
    pub softness: f64,
    /// $L$.
    pub lift: Estimate,
    /// $C$.
    pub load_constant: Estimate,
    /// $C - C_0$ (full relative accuracy at small $\eta$).
    pub load_constant_shift: Estimate,
    /// $\Gamma$.
    pub torque: Estimate,
    /// $\min_x h$.
    pub minimum_gap: Estimate,
    /// Where $h$ is smallest.
    pub minimum_gap_position: Estimate,
    /// $\omega$ of the solve.
    pub rotation: f64,
    /// Drag, axial torque and the moments behind them, at this $\omega$.
    pub loads: RefinedLoads,
    pub levels: Vec<Level>,
    /// `Some(η_s)`: $|\eta|$ was below [`LINEAR_BELOW`]; the ladder was solved at $\eta_s$ and the
    /// results scaled (module docs). `levels`, `finest` and `ladder` are at $\eta_s$.
    pub scaled_from: Option<f64>,
    /// The finest level's solution.
    #[serde(skip)]
    pub finest: ThinLayerSolution<f64>,
    /// All levels' solutions, coarsest first (warm starts for a neighbouring softness).
    #[serde(skip)]
    pub ladder: Vec<ThinLayerSolution<f64>>,
}

/// The loads of [`crate::numeric::thin_layer::Loads`] with the ladder's error estimates.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RefinedLoads {
    /// $D = -\int (p h_0' + \tau)\,dx$ (units $\mu V\sqrt{2R/h_0}$ per unit length).
    pub drag: Estimate,
    /// $T = \int\tau\,dx$ (units $\mu V R\sqrt{2R/h_0}$ per unit length).
    pub axial_torque: Estimate,
    /// $I = \int dx/h$.
    pub inverse_gap: Estimate,
    /// $F = \int h_0' p\,dx$.
    pub form: Estimate,
    /// $A = \eta\int K[p]' p\,dx$.
    pub asymmetry: Estimate,
}

impl RefinedLoads {
    /// From the levels of a ladder (coarse to fine). The loads' rounding is relative to
    /// $(1 + |\omega|)\min(|\eta|, 1)$ at least: at small $\eta$ their shifts are $O(\eta^2)$ but
    /// carry the absolute rounding $\sim\varepsilon\eta$ of the unknowns (the $O(\eta^2)$ odd part of
    /// $q = p - p_0$ and $C - C_0$ sit beneath $O(\eta)$ terms that cancel only to rounding):
    /// measured, $T(\eta = 10^{-30}) = 6\times10^{-45}$ where $T_2\eta^2 = 5\times10^{-61}$, i.e.
    /// $30\,\varepsilon\eta$; the torque of a non-rotating body is $O(\eta^2)$, so its relative error
    /// grows like $\varepsilon/\eta$ below $\eta \approx 10^{-4}$, and the estimate says so.
    fn of_ladder(ladder: &[ThinLayerSolution<f64>], eta: f64) -> Option<RefinedLoads> {
        let finest = ladder.last()?;
        let (tail, n) = (finest.spectral_tail, finest.nodes());
        let scale = rounding_scale(finest.rotation, eta);
        let refine_at = |f: &dyn Fn(&crate::numeric::thin_layer::Loads<f64>) -> f64, scale| {
            let values: Vec<f64> = ladder.iter().map(|s| f(&s.loads)).collect();
            ladder_estimate(&values, tail, n, scale)
        };
        let refine =
            |f: &dyn Fn(&crate::numeric::thin_layer::Loads<f64>) -> f64| refine_at(f, scale);
        Some(RefinedLoads {
            drag: refine(&|l| l.drag)?,
            // The torque's shift keeps its relative accuracy (thin_layer's loads): its rounding
            // is relative to itself and to the O(η) parts of I that enter it only at ω ≠ 0.
            axial_torque: refine_at(&|l| l.axial_torque, finest.rotation.abs() * scale)?,
            inverse_gap: refine(&|l| l.inverse_gap)?,
            form: refine(&|l| l.form)?,
            asymmetry: refine(&|l| l.asymmetry)?,
        })
    }
}

impl RefinedSolution {
    pub fn mapping(&self) -> Mapping {
        self.finest.mapping
    }
    pub fn nodes(&self) -> usize {
        self.finest.nodes()
    }
}

/// Where a refined computation failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NonlinearError {
    #[error(transparent)]
    Solve(#[from] SolveError),
    #[error(
        "at softness {softness:e} the tolerance {target:e} was not reached: after {levels} grids \
         up to {nodes} nodes the estimated relative lift error is {reached:.2e} (Newton residual \
         {residual:.1e}); {advice}"
    )]
    Tolerance {
        softness: f64,
        levels: usize,
        nodes: usize,
        reached: f64,
        target: f64,
        residual: f64,
        /// What would help (more nodes, or a looser tolerance when rounding dominates).
        advice: String,
    },
    #[error(
        "at softness {softness:e} only one grid ({nodes} nodes) could be solved under the node \
         limit {max_nodes}, and an error estimate needs two: allow at least {next} nodes"
    )]
    NoEstimate {
        softness: f64,
        nodes: usize,
        max_nodes: usize,
        next: usize,
    },
    #[error(
        "an error estimate needs two grids, but no grid up to {nodes} nodes could be \
         solved{besides} ({advice}): {source}"
    )]
    NoGrid {
        /// Which one grid was solved, if any (" besides the 33-node one").
        besides: String,
        nodes: usize,
        advice: &'static str,
        #[source]
        source: SolveError,
    },
    #[error("invalid parameter `{name}`: {reason}")]
    InvalidParameter { name: &'static str, reason: String },
    #[error("the lift has no interior maximum in [{from}, {to}]: {reason}")]
    NoMaximum { from: f64, to: f64, reason: String },
}

impl NonlinearError {
    /// Bad input (exit code 2) rather than a failed computation.
    pub fn is_bad_input(&self) -> bool {
        matches!(
            self,
            NonlinearError::InvalidParameter { .. }
                | NonlinearError::Solve(SolveError::InvalidParameter { .. })
        )
    }
    /// The residual reached by a failed iteration, if any.
    pub fn residual(&self) -> Option<f64> {
        match self {
            NonlinearError::Solve(e) | NonlinearError::NoGrid { source: e, .. } => e.residual(),
            NonlinearError::Tolerance { residual, .. } => Some(*residual),
            _ => None,
        }
    }
}

/// The refined solve's inputs against their declared domains ([`crate::domain`]: the same
/// declarations drive the command line's checks and `--help`).
fn validate(eta: f64, params: &RefinedParams) -> Result<(), NonlinearError> {
    let bad = |name, e: crate::domain::DomainError| {
        Err(NonlinearError::InvalidParameter {
            name,
            reason: e.to_string(),
        })
    };
    if let Err(e) = RefinedParams::SOFTNESS.check(eta) {
        return bad("eta", e);
    }
    if let Err(e) = RefinedParams::TOLERANCE.check(params.relative_tolerance) {
        return bad("relative_tolerance", e);
    }
    if params.coarsest_nodes < 9 || params.coarsest_nodes % 2 == 0 {
        return Err(NonlinearError::InvalidParameter {
            name: "coarsest_nodes",
            reason: format!("must be odd and at least 9, got {}", params.coarsest_nodes),
        });
    }
    if let Err(e) = params.max_nodes_domain().check(params.max_nodes) {
        return bad("max_nodes", e);
    }
    if !params.rotation.is_finite() {
        return Err(NonlinearError::InvalidParameter {
            name: "omega",
            reason: format!("must be finite, got {}", params.rotation),
        });
    }
    Ok(())
}

/// The finest grid of the shortest ladder that can converge: `min_levels` grids (at least two,
/// for an estimate) from `coarsest_nodes`.
pub fn smallest_max_nodes(params: &RefinedParams) -> usize {
    (1..params.min_levels.max(2)).fold(params.coarsest_nodes, |n, _| 2 * n - 1)
}

fn level_params(params: &RefinedParams, mapping: Mapping, nodes: usize) -> SolverParams {
    SolverParams {
        nodes,
        tolerance: params.newton_tolerance,
        // The coarse levels only seed the fine ones, and their differences are the error
        // estimate: accept rough ones (positivity still guards against spurious branches).
        max_spectral_tail: f64::INFINITY,
        mapping,
        rigid_gap: params.rigid_gap,
        rotation: params.rotation,
        ..SolverParams::default()
    }
}

fn summary(s: &ThinLayerSolution<f64>) -> Level {
    Level {
        nodes: s.nodes(),
        lift: s.lift,
        load_constant: s.load_constant,
        gap_minimum: s.gap_minimum(),
        spectral_tail: s.spectral_tail,
        residual: s.residual,
        iterations: s.iterations,
        continuation_steps: s.continuation_steps,
    }
}

/// Solve at real softness $\eta$ to the relative lift tolerance, from the rigid solution.
pub fn solve_refined(eta: f64, params: &RefinedParams) -> Result<RefinedSolution, NonlinearError> {
    solve_refined_impl(eta, params, None)
}

/// As [`solve_refined`], each level warm-started from the matching level of `previous`
/// (a solution at a nearby softness): continuation along a sweep.
pub fn solve_refined_from(
    eta: f64,
    params: &RefinedParams,
    previous: &RefinedSolution,
) -> Result<RefinedSolution, NonlinearError> {
    solve_refined_impl(eta, params, Some(previous))
}

fn solve_refined_impl(
    eta: f64,
    params: &RefinedParams,
    previous: Option<&RefinedSolution>,
) -> Result<RefinedSolution, NonlinearError> {
    validate(eta, params)?;
    if eta != 0.0 && eta.abs() < LINEAR_BELOW {
        let eta_s = LINEAR_BELOW.copysign(eta);
        // A previous point of a sweep is a warm start only if it lives at eta_s too.
        let previous = previous.filter(|p| p.finest.softness == eta_s);
        return Ok(solve_refined_impl(eta_s, params, previous)?.scaled_to(eta));
    }
    // The pressure at ω is (1+ω) times the one at softness (1+ω)η: map for that softness.
    let mapping = params
        .mapping
        .unwrap_or_else(|| Mapping::for_softness(params.rigid_gap, (1.0 + params.rotation) * eta));
    let mut ladder: Vec<ThinLayerSolution<f64>> = Vec::new();
    let mut nodes = params.coarsest_nodes;
    let mut last_failure: Option<SolveError> = None;
    loop {
        let lp = level_params(params, mapping, nodes);
        let warm = previous.and_then(|p| p.ladder.iter().find(|s| s.nodes() == nodes));
        let solved = match (ladder.last(), warm) {
            // The same softness on a coarser grid is the better start; if the coarse
            // solution is too rough to start Newton, continue from the rigid solution.
            // (At eta = 0 the rigid start is exact; interpolation would only add rounding.)
            (Some(coarser), _) if eta != 0.0 => {
                solve_from(eta, &lp, coarser).or_else(|_| solve(eta, &lp))
            }
            (Some(_), _) => solve(eta, &lp),
            (None, Some(w)) => solve_from(eta, &lp, w).or_else(|_| cold_start(eta, &lp)),
            (None, None) => cold_start(eta, &lp),
        };
        match solved {
            Ok(s) => ladder.push(s),
            // A grid too coarse to follow the branch (a cold start, or a level that neither
            // the coarser solution nor the rigid one starts): try the next finer grid.
            Err(e) if 2 * nodes - 1 <= params.max_nodes => {
                last_failure = Some(e);
                nodes = 2 * nodes - 1;
                continue;
            }
            Err(e) => match ladder.len() {
                0 | 1 => {
                    return Err(NonlinearError::NoGrid {
                        besides: ladder.first().map_or(String::new(), |s| {
                            format!(" besides the {}-node one", s.nodes())
                        }),
                        nodes,
                        advice: if nodes < MAX_NODES {
                            "more nodes may let the continuation follow the branch"
                        } else {
                            "the largest grid is reached"
                        },
                        source: last_failure.unwrap_or(e),
                    })
                }
                _ => return Err(tolerance_failure(eta, params, &ladder, false)),
            },
        }
        let lifts: Vec<f64> = ladder.iter().map(|s| s.lift).collect();
        let tail = ladder.last().map_or(f64::INFINITY, |s| s.spectral_tail);
        let scale = ladder.last().map_or(0.0, lift_scale);
        if let Some(estimate) = ladder_estimate(&lifts, tail, nodes, scale) {
            let converged = ladder.len() >= params.min_levels
                && estimate.error() <= params.relative_tolerance * estimate.value().abs();
            if converged {
                break;
            }
            // Once the estimate is the rounding floor itself (the grids agree to rounding)
            // and that exceeds the target, more nodes would only raise it.
            let (rounding, truncation) =
                (rounding_floor(nodes, scale), tail * estimate.value().abs());
            if ladder.len() >= params.min_levels
                && rounding >= truncation
                && estimate.error() <= rounding + truncation
            {
                return Err(tolerance_failure(eta, params, &ladder, true));
            }
        }
        if 2 * nodes - 1 > params.max_nodes {
            if ladder.len() < 2 {
                return Err(NonlinearError::NoEstimate {
                    softness: eta,
                    nodes,
                    max_nodes: params.max_nodes,
                    next: 2 * nodes - 1,
                });
            }
            return Err(tolerance_failure(eta, params, &ladder, false));
        }
        nodes = 2 * nodes - 1;
    }
    let levels: Vec<Level> = ladder.iter().map(summary).collect();
    let finest = ladder.last().expect("converged ladder").clone();
    let (tail, n) = (finest.spectral_tail, finest.nodes());
    let refine = |values: Vec<f64>, scale: f64| {
        ladder_estimate(&values, tail, n, scale).expect("a converged ladder has two levels")
    };
    let of_levels = |f: &dyn Fn(&Level) -> f64| levels.iter().map(f).collect::<Vec<_>>();
    // The shifts C − C₀, Γ − Γ₀ are O(η²) beneath O(η) odd terms that cancel only to
    // rounding: their rounding is relative to η, not to themselves.
    let shift_scale = eta.abs();
    Ok(RefinedSolution {
        softness: eta,
        lift: refine(of_levels(&|l| l.lift), lift_scale(&finest)),
        load_constant: refine(of_levels(&|l| l.load_constant), 0.0),
        load_constant_shift: refine(
            ladder.iter().map(|s| s.load_constant_shift).collect(),
            shift_scale,
        ),
        torque: refine(ladder.iter().map(|s| s.torque).collect(), 0.0),
        minimum_gap: refine(of_levels(&|l| l.gap_minimum.gap), 0.0),
        minimum_gap_position: refine(of_levels(&|l| l.gap_minimum.position), shift_scale),
        rotation: params.rotation,
        loads: RefinedLoads::of_ladder(&ladder, eta).expect("a converged ladder has two levels"),
        levels,
        scaled_from: None,
        finest,
        ladder,
    })
}

/// A cold start on one grid: from the rigid solution; if that continuation stalls, by
/// stepping stones $\eta_k$ (geometric, ratio 2, from the rigid end of the path), each solved
/// on its own map [`Mapping::for_softness`] and started from the previous one. The map for the
/// target alone can be too narrow for the intermediate softnesses of the path (for the
/// degenerate contacts at $n \ge 8$ and $\eta \ge 10^2$, continuation on it stalls near
/// $\eta = 60$ on every grid).
fn cold_start(eta: f64, lp: &SolverParams) -> Result<ThinLayerSolution<f64>, SolveError> {
    let direct = match solve(eta, lp) {
        Ok(s) => return Ok(s),
        Err(e) => e,
    };
    if eta.abs() <= 1.0 {
        return Err(direct);
    }
    let mut stone = solve(
        eta.signum(),
        &SolverParams {
            mapping: Mapping::for_softness(lp.rigid_gap, eta.signum()),
            ..lp.clone()
        },
    )
    .map_err(|_| direct.clone())?;
    let mut at = 1.0f64;
    while at < eta.abs() {
        let next = (2.0 * at).min(eta.abs());
        let map = if next == eta.abs() {
            lp.mapping
        } else {
            Mapping::for_softness(lp.rigid_gap, next)
        };
        let step = SolverParams {
            mapping: map,
            ..lp.clone()
        };
        stone = match solve_from(next.copysign(eta), &step, &stone) {
            Ok(s) => s,
            // Report the direct attempt, with how far the stepping stones got.
            Err(_) => {
                return Err(match direct {
                    SolveError::ContinuationStalled {
                        target,
                        steps,
                        residual,
                        ..
                    } => SolveError::ContinuationStalled {
                        target,
                        reached: faer::c64::new(at.copysign(eta), 0.0),
                        steps,
                        residual,
                    },
                    other => other,
                })
            }
        };
        at = next;
    }
    Ok(stone)
}

/// The failure of a ladder that did not meet its tolerance, with what would help.
fn tolerance_failure(
    eta: f64,
    params: &RefinedParams,
    ladder: &[ThinLayerSolution<f64>],
    floor_limited: bool,
) -> NonlinearError {
    let last = ladder.last().expect("at least two levels");
    let nodes = last.nodes();
    let lifts: Vec<f64> = ladder.iter().map(|s| s.lift).collect();
    let reached = ladder_estimate(&lifts, last.spectral_tail, nodes, lift_scale(last))
        .map_or(f64::NAN, |r| r.relative_error());
    let advice = if floor_limited {
        format!(
            "the grids agree to the rounding floor of the {nodes}-node grid (about N·ε \
             relative, more where the lift's quadrature cancels), which more nodes would only raise: a tolerance of {:.1e} or looser can be met",
            reached
        )
    } else if params.max_nodes < MAX_NODES {
        format!(
            "allow more nodes (the next grid has {} nodes; the limit is at most {MAX_NODES})",
            2 * nodes - 1
        )
    } else {
        format!(
            "the largest grid ({MAX_NODES} nodes) is reached: a tolerance of {:.1e} or looser \
             can be met",
            reached
        )
    };
    NonlinearError::Tolerance {
        softness: eta,
        levels: ladder.len(),
        nodes,
        reached,
        target: params.relative_tolerance,
        residual: last.residual,
        advice,
    }
}

impl RefinedSolution {
    /// This solution at $\eta_s$ scaled to $\eta$, $|\eta| < |\eta_s|$ (module docs): odd
    /// quantities by $r = \eta/\eta_s$, the even shifts by $r^2$.
    fn scaled_to(mut self, eta: f64) -> RefinedSolution {
        let r = eta / self.softness;
        let r2 = r * r;
        let gap = self.finest.rigid_gap;
        let shift = self.load_constant_shift.scaled(r2);
        let even = |total: &Estimate, rigid: f64| {
            Estimate::estimate(
                rigid + (total.value() - rigid) * r2,
                total.error(),
                total.method(),
            )
        };
        self.scaled_from = Some(self.softness);
        self.softness = eta;
        self.lift = self.lift.scaled(r);
        self.minimum_gap_position = self.minimum_gap_position.scaled(r);
        self.load_constant = even(&self.load_constant, gap.rigid_load_constant());
        self.torque = even(&self.torque, gap.rigid_torque());
        self.minimum_gap = even(&self.minimum_gap, 1.0);
        self.load_constant_shift = shift;
        // Every load is its rigid value plus an even shift (the rescaling keeps the parity).
        let rigid = ThinLayerSolution::rigid_loads(gap, self.rotation);
        let l = &mut self.loads;
        l.drag = even(&l.drag, rigid.drag);
        l.axial_torque = even(&l.axial_torque, rigid.axial_torque);
        l.inverse_gap = even(&l.inverse_gap, rigid.inverse_gap);
        l.form = even(&l.form, rigid.form);
        l.asymmetry = even(&l.asymmetry, 0.0);
        self
    }
}

/// Solve at each softness in order, each warm-started from the previous one.
pub fn sweep(etas: &[f64], params: &RefinedParams) -> Result<Vec<RefinedSolution>, NonlinearError> {
    let mut out: Vec<RefinedSolution> = Vec::with_capacity(etas.len());
    for &eta in etas {
        let s = match out.last() {
            Some(prev) => solve_refined_from(eta, params, prev)?,
            None => solve_refined(eta, params)?,
        };
        out.push(s);
    }
    Ok(out)
}

/// The maximum of $L(\eta)$ on one grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MaximumLevel {
    pub nodes: usize,
    pub eta: f64,
    pub lift: f64,
    /// Evaluations of $dL/d\eta$ (one Newton solve and one factorisation each).
    pub evaluations: usize,
    /// Spectral tail of the solution at the maximum.
    pub spectral_tail: f64,
}

/// The maximum of the lift with error estimates from a ladder of grids.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LiftMaximum {
    pub eta: Estimate,
    pub lift: Estimate,
    /// $d^2L/d\eta^2$ at the maximum (finest grid: central difference of $dL/d\eta$ with
    /// step $10^{-3}\eta_{\max}$, relative error about $10^{-6}$).
    pub curvature: f64,
    pub levels: Vec<MaximumLevel>,
    /// The bracket searched.
    pub bracket: (f64, f64),
}

/// Controls of [`maximize_lift`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MaximumParams {
    /// Grids of the ladder (odd, increasing); the finest value is reported.
    pub nodes: Vec<usize>,
    /// Absolute tolerance on $\eta$ of the root-finder on each grid.
    pub eta_tolerance: f64,
    /// Map for every solve (`None`: [`Mapping::for_softness`] at the bracket's midpoint, times
    /// the entrainment $1 + \omega$).
    pub mapping: Option<Mapping>,
    pub rigid_gap: RigidGap,
    /// $\omega$: the maximum of $L(\eta, \omega)$ over $\eta$ at this rotation, solved as given.
    pub rotation: f64,
}

impl Default for MaximumParams {
    fn default() -> Self {
        MaximumParams {
            nodes: vec![33, 65, 129],
            eta_tolerance: 1e-13,
            mapping: None,
            rigid_gap: RigidGap::PARABOLIC,
            rotation: 0.0,
        }
    }
}

/// $dL/d\eta$ at $\eta$ on a fixed grid, continuing from `state`.
struct DerivativeOracle {
    params: SolverParams,
    state: ThinLayerSolution<f64>,
    evaluations: usize,
}

impl DerivativeOracle {
    fn eval(&mut self, eta: f64) -> Result<f64, NonlinearError> {
        let s = solve_from(eta, &self.params, &self.state)?;
        let d = sensitivity(&s)?;
        self.state = s;
        self.evaluations += 1;
        Ok(d.lift)
    }
}

/// Locate $\max_\eta L(\eta)$ inside `[from, to]`: on each grid of the ladder, the one
/// maximiser ([`maximize`]: Brent's method on $dL/d\eta = 0$, with $dL/d\eta$ by implicit
/// differentiation of the discrete equations, exact for the discretisation, so the root is the
/// discrete maximum to the root-finder's tolerance). Each grid's bracket is narrowed around
/// the coarser grid's root; the error is the ladder's ([`ladder_maximum`]).
pub fn maximize_lift(
    from: f64,
    to: f64,
    params: &MaximumParams,
) -> Result<LiftMaximum, NonlinearError> {
    if !(from.is_finite() && to.is_finite() && 0.0 <= from && from < to) {
        return Err(NonlinearError::InvalidParameter {
            name: "bracket",
            reason: format!("need 0 ≤ from < to, both finite; got [{from}, {to}]"),
        });
    }
    if params.nodes.len() < 2 || params.nodes.windows(2).any(|w| w[1] <= w[0]) {
        return Err(NonlinearError::InvalidParameter {
            name: "nodes",
            reason: format!(
                "need an increasing ladder of at least two grids (for an error estimate), got {:?}",
                params.nodes
            ),
        });
    }
    let mid = 0.5 * (from + to);
    let mapping = params
        .mapping
        .unwrap_or_else(|| Mapping::for_softness(params.rigid_gap, (1.0 + params.rotation) * mid));
    let maximizer = MaximizerParams {
        tolerance: params.eta_tolerance,
        ..MaximizerParams::default()
    };
    let mut levels: Vec<MaximumLevel> = Vec::new();
    let mut curvature = f64::NAN;
    let mut root_error = params.eta_tolerance;
    let mut seed: Option<ThinLayerSolution<f64>> = None;
    let (mut lo, mut hi) = (from, to);
    for &nodes in &params.nodes {
        let sp = SolverParams {
            nodes,
            max_spectral_tail: f64::INFINITY,
            mapping,
            rigid_gap: params.rigid_gap,
            rotation: params.rotation,
            ..SolverParams::default()
        };
        let start = match &seed {
            Some(s) => solve_from(lo, &sp, s)?,
            None => solve(lo, &sp)?,
        };
        let mut oracle = DerivativeOracle {
            params: sp,
            state: start,
            evaluations: 0,
        };
        let stationary = maximize(
            &mut |eta| oracle.eval(eta),
            (lo, hi),
            (from, to),
            &maximizer,
        )
        .map_err(|e| match e {
            MaximizerError::Evaluation(e) => e,
            MaximizerError::NotBracketed {
                lower,
                at_lower,
                upper,
                at_upper,
            } => NonlinearError::NoMaximum {
                from,
                to,
                reason: format!(
                    "dL/dη = {at_lower:e} at η = {lower} and {at_upper:e} at η = {upper} (need + then −)"
                ),
            },
            other => NonlinearError::NoMaximum {
                from,
                to,
                reason: other.to_string(),
            },
        })?;
        let root = stationary.at;
        curvature = stationary.curvature;
        root_error = stationary.error;
        let at_max = solve_from(root, &oracle.params, &oracle.state)?;
        levels.push(MaximumLevel {
            nodes,
            eta: root,
            lift: at_max.lift,
            evaluations: oracle.evaluations,
            spectral_tail: at_max.spectral_tail,
        });
        // The next grid's root lies within a few times this grid's change of it.
        let change = match levels.len() {
            1 => 0.05 * root,
            _ => (levels[levels.len() - 1].eta - levels[levels.len() - 2].eta).abs(),
        };
        let half = (4.0 * change).max(1e-6 * root);
        lo = (root - half).max(from);
        hi = (root + half).min(to);
        seed = Some(at_max);
    }
    // A maximum only with L'' < 0 strictly inside the bracket (not a bracket end).
    let root = levels.last().map_or(f64::NAN, |l| l.eta);
    if !(curvature < 0.0 && from < root && root < to) {
        return Err(NonlinearError::NoMaximum {
            from,
            to,
            reason: format!("the root η = {root} of dL/dη has d²L/dη² = {curvature:e}"),
        });
    }
    let tail = levels.last().map_or(0.0, |l| l.spectral_tail);
    let finest = levels.last().map_or(0, |l| l.nodes);
    let positions: Vec<f64> = levels.iter().map(|l| l.eta).collect();
    let lifts: Vec<f64> = levels.iter().map(|l| l.lift).collect();
    let (eta, lift) = ladder_maximum(&positions, &lifts, tail, finest, root_error, "L")
        .expect("validated: two grids or more");
    Ok(LiftMaximum {
        eta,
        lift,
        curvature,
        levels,
        bracket: (from, to),
    })
}
