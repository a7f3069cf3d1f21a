//! The torque-free rotation of the Winkler layer's cylinder at any softness: the rate
//! $\omega^*(\eta)$ at which the axial torque $T(\eta, \omega) = \int\tau\,dx$ vanishes, a root in
//! $\omega$ with a nested nonlinear solve per evaluation (each at the given $\omega$, with both
//! surface speeds; never the rescaling).
//!
//! On each grid of the ladder that the non-rotating solve used ([`solve_refined`]), the secant
//! method on $T(\omega)$ runs from $\omega_0 = 0$ and the linear estimate
//! $\omega_1 = T(0)/(I + F/2)$ (from $T \approx (1-\omega) I - (1+\omega) F/2$ at fixed moments),
//! each solve warm-started from the previous one on the same grid and map; $T$ is smooth and
//! nearly linear in $\omega$, so a handful of solves reach rounding. The root is then the
//! discrete root of that grid to the secant's last step; over the grids the ladder's estimate
//! ([`ladder_estimate`]: $d_k^2/d_{k-1}$, at least the finest grid's spectral tail and the
//! rounding floor $N\varepsilon|\omega^*|$: the torque keeps its relative accuracy as
//! $\eta \to 0$), never below the secant's last step. An estimate, not a bound.

use serde::Serialize;

use super::ladder::{
    ladder_estimate, rounding_scale, solve_refined, NonlinearError, RefinedParams, RefinedSolution,
    LINEAR_BELOW,
};
use crate::numeric::thin_layer::{solve_from, SolveError, SolverParams, ThinLayerSolution};
use crate::value::Estimate;

/// Secant steps allowed per grid.
pub const MAX_SECANT_STEPS: usize = 40;

/// The root on one grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FreeRotationLevel {
    pub nodes: usize,
    /// $\omega^*$ on this grid.
    pub rotation_rate: f64,
    /// $T(\eta, \omega^*)$ left by the last secant step.
    pub torque: f64,
    /// The secant's last step $|\omega_{k+1} - \omega_k|$.
    pub last_step: f64,
    /// Nonlinear solves (torque evaluations) on this grid.
    pub solves: usize,
    /// $D(\eta, \omega^*)$.
    pub drag: f64,
    /// $L(\eta, \omega^*)$.
    pub lift: f64,
}

/// The torque-free rotation at one softness.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FreeRotation {
    pub softness: f64,
    /// $\omega^*$ with $T(\eta, \omega^*) = 0$.
    pub rotation_rate: Estimate,
    /// The drag of the freely rotating body, $D(\eta, \omega^*)$.
    pub drag: Estimate,
    /// The lift of the freely rotating body, $L(\eta, \omega^*)$.
    pub lift: Estimate,
    pub levels: Vec<FreeRotationLevel>,
    /// `Some(η_s)`: solved at $\eta_s$ and scaled as in [`solve_refined`] ($\omega^*$ even in
    /// $\eta$, $\omega^*(\eta) = (\eta/\eta_s)^2\omega^*(\eta_s)$ to far below rounding).
    pub scaled_from: Option<f64>,
}

/// The method of [`free_rotation`], as a reader sees it.
pub const FREE_ROTATION_METHOD: &str = "secant method on the axial torque T(η, ω) = ∫τ dx (each evaluation a nonlinear solve at that ω) on every grid of the refinement study; error: d_k²/d_{k−1} of the roots' changes between grids, at least the finest grid's spectral tail, rounding floor and last secant step";

/// $\omega^*(\eta)$ by the secant method on each grid of the non-rotating ladder (module docs).
/// `params.rotation` is ignored (the rotation is the unknown).
pub fn free_rotation(eta: f64, params: &RefinedParams) -> Result<FreeRotation, NonlinearError> {
    if eta != 0.0 && eta.abs() < LINEAR_BELOW {
        let eta_s = LINEAR_BELOW.copysign(eta);
        let mut f = free_rotation(eta_s, params)?;
        let r = eta / eta_s;
        let rigid = ThinLayerSolution::rigid_loads(params.rigid_gap, 0.0).drag;
        f.rotation_rate = f.rotation_rate.scaled(r * r);
        f.drag = Estimate::estimate(
            rigid + (f.drag.value() - rigid) * r * r,
            f.drag.error(),
            f.drag.method(),
        );
        f.lift = f.lift.scaled(r);
        f.softness = eta;
        f.scaled_from = Some(eta_s);
        return Ok(f);
    }
    let base = solve_refined(
        eta,
        &RefinedParams {
            rotation: 0.0,
            ..params.clone()
        },
    )?;
    free_rotation_from(&base, params)
}

/// As [`free_rotation`], from a non-rotating refined solution (its ladder of grids).
pub fn free_rotation_from(
    base: &RefinedSolution,
    params: &RefinedParams,
) -> Result<FreeRotation, NonlinearError> {
    let eta = base.softness;
    let mut levels = Vec::with_capacity(base.ladder.len());
    let mut finest_state: Option<ThinLayerSolution<f64>> = None;
    let last = base.ladder.len().saturating_sub(1);
    for (i, s) in base.ladder.iter().enumerate() {
        match root_on_grid(s, params) {
            Ok((level, state)) => {
                levels.push(level);
                finest_state = Some(state);
            }
            // A coarse grid of a large softness can be too rough for Newton to follow ω (its
            // solution only seeded the finer ones): the estimate then rests on the finer grids.
            Err(_) if i < last => continue,
            Err(e) => return Err(e),
        }
    }
    if levels.len() < 2 {
        return Err(NonlinearError::NoEstimate {
            softness: eta,
            nodes: levels.last().map_or(0, |l| l.nodes),
            max_nodes: params.max_nodes,
            next: 2 * levels.last().map_or(0, |l| l.nodes) - 1,
        });
    }
    let finest = finest_state.expect("two levels at least");
    let (tail, n) = (finest.spectral_tail, finest.nodes());
    let last_step = levels.last().map_or(0.0, |l| l.last_step);
    let omegas: Vec<f64> = levels.iter().map(|l| l.rotation_rate).collect();
    let scale = rounding_scale(omegas.last().copied().unwrap_or(0.0), eta);
    // The torque keeps its relative accuracy as η → 0, so does its root: the floor is relative.
    let rate = ladder_estimate(&omegas, tail, n, 0.0).expect("two grids");
    let rotation_rate = Estimate::estimate(
        rate.value(),
        rate.error().max(last_step),
        FREE_ROTATION_METHOD,
    );
    // The drag and lift at ω*: the ladder of each grid's value at its own root, plus what the
    // root's error moves them by (dD/dω ≈ −(1+ω)dF/dω − dT/dω is O(1); bounded by the slope
    // between the two finest grids' values where they differ, else by 2π|δω|).
    let carry = |values: Vec<f64>, what: &str| -> Estimate {
        let e = ladder_estimate(&values, tail, n, scale).expect("two grids");
        Estimate::estimate(
            e.value(),
            e.error() + 2.0 * std::f64::consts::PI * rotation_rate.error(),
            format!("{what} at the torque-free ω* ({FREE_ROTATION_METHOD})"),
        )
    };
    let drag = carry(levels.iter().map(|l| l.drag).collect(), "drag");
    let lift = carry(levels.iter().map(|l| l.lift).collect(), "lift");
    Ok(FreeRotation {
        softness: eta,
        rotation_rate,
        drag,
        lift,
        levels,
        scaled_from: None,
    })
}

/// The secant method on $T(\omega)$ on the grid and map of `s` (a solution at $\omega = 0$).
fn root_on_grid(
    s: &ThinLayerSolution<f64>,
    params: &RefinedParams,
) -> Result<(FreeRotationLevel, ThinLayerSolution<f64>), NonlinearError> {
    let at = |omega: f64| SolverParams {
        nodes: s.nodes(),
        tolerance: params.newton_tolerance,
        max_spectral_tail: f64::INFINITY,
        mapping: s.mapping,
        rigid_gap: s.rigid_gap,
        rotation: omega,
        ..SolverParams::default()
    };
    let eta = s.softness;
    let mut solves = 0;
    let mut torque_at =
        |omega: f64, from: &ThinLayerSolution<f64>| -> Result<ThinLayerSolution<f64>, SolveError> {
            solves += 1;
            continue_in_rotation(eta, from, omega, &at, 0)
        };
    let (mut w0, mut t0) = (0.0, s.loads.axial_torque);
    let mut state = s.clone();
    if t0 == 0.0 {
        let level = level_of(&state, 0.0, 0.0, 0);
        return Ok((level, state));
    }
    let mut w1 = t0 / (s.loads.inverse_gap + s.loads.form / 2.0);
    state = torque_at(w1, &state)?;
    let mut t1 = state.loads.axial_torque;
    let mut last_step = (w1 - w0).abs();
    for _ in 0..MAX_SECANT_STEPS {
        if t1 == 0.0 || t1 == t0 {
            break;
        }
        let w2 = w1 - t1 * (w1 - w0) / (t1 - t0);
        if !w2.is_finite() {
            break;
        }
        let step = (w2 - w1).abs();
        let next = torque_at(w2, &state)?;
        (w0, t0) = (w1, t1);
        (w1, t1) = (w2, next.loads.axial_torque);
        state = next;
        last_step = step;
        // Rounding: a step of a few ulps of ω (or of the O(εη) noise in T) is all that is left.
        if step <= 4.0 * f64::EPSILON * w1.abs().max(eta.abs()) {
            break;
        }
    }
    let solves_done = solves;
    Ok((level_of(&state, w1, last_step, solves_done), state))
}

/// Depth of the halving of a step in $\omega$ that Newton cannot take at once.
const MAX_ROTATION_HALVINGS: usize = 8;

/// The solution at `omega` from one at another rotation, same softness and grid: Newton from
/// `from`; if that fails (a large step at large $\eta$, where the pressure moves with the
/// entrainment), the step is halved and taken in two, recursively (continuation in $\omega$).
fn continue_in_rotation(
    eta: f64,
    from: &ThinLayerSolution<f64>,
    omega: f64,
    at: &dyn Fn(f64) -> SolverParams,
    depth: usize,
) -> Result<ThinLayerSolution<f64>, SolveError> {
    match solve_from(eta, &at(omega), from) {
        Ok(s) => Ok(s),
        Err(e) if depth >= MAX_ROTATION_HALVINGS => Err(e),
        Err(_) => {
            let mid = 0.5 * (from.rotation + omega);
            let half = continue_in_rotation(eta, from, mid, at, depth + 1)?;
            continue_in_rotation(eta, &half, omega, at, depth + 1)
        }
    }
}

fn level_of(
    state: &ThinLayerSolution<f64>,
    omega: f64,
    last_step: f64,
    solves: usize,
) -> FreeRotationLevel {
    FreeRotationLevel {
        nodes: state.nodes(),
        rotation_rate: omega,
        torque: state.loads.axial_torque,
        last_step,
        solves,
        drag: state.loads.drag,
        lift: state.lift,
    }
}
