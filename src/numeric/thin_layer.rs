//! Full nonlinear solver for the thin compressible (Winkler) layer under a
//! sliding cylinder.
//!
//! # Equations
//!
//! The dimensionless steady Reynolds equation on the line is
//! $$ h^3 p'(x) = C - 6h, \qquad h(x) = 1 + x^2 + \eta\, p(x), \qquad p(\pm\infty) = 0, $$
//! with softness $\eta$ (real or complex) and load constant $C$ fixed by
//! solvability. The outputs are the lift $L = \int_{\mathbb R} p\,dx$ and the
//! torque $\Gamma = \int_{\mathbb R} x\,p\,dx$.
//!
//! With $x = \tan\theta$, $c = \cos\theta$, $s = \sin\theta$ and
//! $g = 1 + \eta c^2 p$ (so $h = g/c^2$) the equation becomes
//! $$ \frac{dp}{d\theta} = f(\theta, p, C) = \frac{C c^4 - 6 c^2 g}{g^3}, $$
//! whose solution is a smooth $\pi$-periodic function of $\theta$; both ends
//! $x = \pm\infty$ map to $\theta = \pm\pi/2$, where $p = 0$.
//!
//! # Discretisation
//!
//! The unknowns are the deviations from the rigid solution
//! $p_0 = 2 s c^3$, $C_0 = 8$:
//! $q = p - p_0$ at the $N$ nodes of an equispaced periodic grid (odd $N$) and
//! $\delta C = C - 8$. Because $p_0' = f_0 = 8c^4 - 6c^2$ holds exactly, the
//! collocation equations are written as
//! $$ D q = f - f_0 = c^4 K, \quad
//!    K = \frac{\delta C}{g^3} - \eta p \left( \frac{8 c^2 (1+g+g^2)}{g^3} - \frac{6(1+g)}{g^2} \right), $$
//! where $D$ is the Fourier spectral derivative. $K$ contains no
//! cancellation, so $q$ and $\delta C$ keep full relative accuracy however
//! small $\eta$ is. The node $\theta = -\pi/2$ carries $q = 0$; the remaining
//! $N - 1$ nodal values and $\delta C$ are the $N$ Newton unknowns (the mean of
//! the $N$ equations is the solvability condition that fixes $\delta C$).
//!
//! Integrating by parts ($x p \to 0$, $x^2 p \to 0$ at infinity) gives
//! integrands that are trigonometric-polynomial multiples of $K$ and need no
//! division by $\cos\theta$:
//! $$ L = -\int_{-\pi/2}^{\pi/2} \tan\theta\, p_\theta \, d\theta = -\int s c^3 K \, d\theta, \qquad
//!    \Gamma = \pi - \tfrac12 \int s^2 c^2 K \, d\theta , $$
//! evaluated with the (spectrally accurate) periodic trapezoid rule.

use std::fmt::Debug;
use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

use faer::linalg::solvers::PartialPivLu;
use faer::prelude::Solve;
use faer::{c64, Mat};
use serde::Serialize;

use super::grid::PeriodicGrid;

/// Newton must shrink the residual by at least this factor per iteration
/// (until the tolerance is reached); slower progress is treated as failure.
const CONTRACTION: f64 = 0.5;

/// Rigid-limit load constant $C(0)$.
pub const RIGID_LOAD_CONSTANT: f64 = 8.0;
/// Rigid-limit torque $\Gamma(0) = \int x\, p_0\, dx = \pi$.
pub const RIGID_TORQUE: f64 = std::f64::consts::PI;

mod sealed {
    pub trait Sealed {}
    impl Sealed for f64 {}
    impl Sealed for faer::c64 {}
}

/// Scalar type of the softness $\eta$: `f64` (real arithmetic throughout,
/// about four times cheaper) or [`c64`] (complex $\eta$, e.g. for Cauchy
/// integrals in the $\eta$ plane).
pub trait Softness:
    sealed::Sealed
    + faer::traits::ComplexField
    + Copy
    + Debug
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Add<f64, Output = Self>
    + AddAssign
    + Sub<Output = Self>
    + SubAssign
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Mul<f64, Output = Self>
{
    /// Embed a real number.
    fn from_real(x: f64) -> Self;
    /// The value as a complex number (exact).
    fn to_complex(self) -> c64;
    /// $|z|$.
    fn modulus(self) -> f64;
}

impl Softness for f64 {
    #[inline]
    fn from_real(x: f64) -> Self {
        x
    }
    #[inline]
    fn to_complex(self) -> c64 {
        c64::new(self, 0.0)
    }
    #[inline]
    fn modulus(self) -> f64 {
        self.abs()
    }
}

impl Softness for c64 {
    #[inline]
    fn from_real(x: f64) -> Self {
        c64::new(x, 0.0)
    }
    #[inline]
    fn to_complex(self) -> c64 {
        self
    }
    #[inline]
    fn modulus(self) -> f64 {
        self.norm()
    }
}

/// Discretisation and iteration controls.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SolverParams {
    /// Number of grid nodes $N$ on the period $\theta \in [-\pi/2, \pi/2)$.
    /// Must be odd (and $\ge 5$ so that $p_0$ is resolved); $N = 2K + 1$
    /// resolves Fourier modes $e^{2ik\theta}$ with $|k| \le K$.
    pub nodes: usize,
    /// Newton stops once the max-norm of the collocation residual
    /// $D q - c^4 K$ is below this (absolute; the residual is $O(1)$ for
    /// $|\eta| = O(1)$, and a polishing step is always taken after the
    /// threshold is crossed so that tiny $|\eta|$ is not under-resolved).
    pub tolerance: f64,
    /// Newton iterations allowed per solve (per continuation step).
    pub max_iterations: usize,
    /// Continuation steps allowed along the ray $t\eta$, $0 \le t \le 1$, when
    /// Newton from the rigid solution fails; 0 disables continuation.
    pub max_continuation_steps: usize,
    /// Largest accepted [`ThinLayerSolution::spectral_tail`]; a solution
    /// (or continuation step) above it is reported as
    /// [`SolveError::Underresolved`]. The errors of lift and load constant
    /// are typically 1-10 % of the tail, so the default $10^{-8}$ keeps them
    /// near $10^{-9}$ or below; use `f64::INFINITY` to accept anything.
    pub max_spectral_tail: f64,
}

impl Default for SolverParams {
    fn default() -> Self {
        SolverParams {
            nodes: 129,
            tolerance: 1e-12,
            max_iterations: 25,
            max_continuation_steps: 200,
            max_spectral_tail: 1e-8,
        }
    }
}

/// Where and why a solve failed. Softness values are reported as complex
/// numbers whatever the scalar type of the solve.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolveError {
    #[error("invalid parameter `{name}`: {reason}")]
    InvalidParameter { name: &'static str, reason: String },
    #[error(
        "Newton iteration at softness {softness} did not converge: residual {residual:e} \
         after {iterations} iterations"
    )]
    NoConvergence {
        softness: c64,
        residual: f64,
        iterations: usize,
    },
    #[error(
        "continuation towards softness {target} stalled at {reached} after {steps} steps \
         (last Newton residual {residual:e})"
    )]
    ContinuationStalled {
        target: c64,
        /// Last softness on the ray at which a converged solution exists.
        reached: c64,
        steps: usize,
        residual: f64,
    },
    #[error(
        "solution at softness {softness} is under-resolved on {nodes} nodes \
         (spectral tail {spectral_tail:e}); increase `nodes`"
    )]
    Underresolved {
        softness: c64,
        nodes: usize,
        spectral_tail: f64,
    },
}

/// A converged solution.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ThinLayerSolution<T> {
    pub softness: T,
    /// $L = \int p\,dx$.
    pub lift: T,
    /// $C$ in $h^3 p' = C - 6h$.
    pub load_constant: T,
    /// $C - 8$, computed directly (no cancellation against 8; its absolute
    /// error is $10^{-16}$ to $10^{-13}$ times $|\eta|$, as it is $O(\eta^2)$ beneath
    /// $O(\eta)$ odd terms that cancel only to rounding).
    pub load_constant_shift: T,
    /// $\Gamma = \int x\,p\,dx$.
    pub torque: T,
    /// $\Gamma - \pi$, computed directly (accuracy as for
    /// `load_constant_shift`).
    pub torque_shift: T,
    /// Max-norm of the collocation residual at the returned iterate.
    pub residual: f64,
    /// Linear solves (Newton steps plus the final chord polishing step),
    /// summed over continuation steps and abandoned attempts.
    pub iterations: usize,
    /// Successful continuation steps (0: Newton converged from $p_0$).
    pub continuation_steps: usize,
    /// $\max_{|k| > 3K/4} |\hat p_k| / \max_j |p_j|$ for the discrete Fourier
    /// coefficients $\hat p_k$ of the nodal pressure ($N = 2K+1$): the size of
    /// the highest resolved modes, an a-posteriori resolution indicator
    /// (rounding level, $\sim 10^{-16}$, when fully resolved).
    pub spectral_tail: f64,
    /// Nodes $\theta_j = -\pi/2 + j\pi/N$; $x_j = \tan\theta_j$ ($x_0 = \pm\infty$).
    pub theta: Vec<f64>,
    /// $p(\theta_j)$.
    pub pressure: Vec<T>,
}

impl<T: Softness> ThinLayerSolution<T> {
    pub fn nodes(&self) -> usize {
        self.theta.len()
    }
}

/// Difference between the solutions on $N$ and $2N - 1$ nodes (doubling the
/// number of resolved Fourier modes while keeping $N$ odd). With exponential
/// convergence the differences bound the error of the coarse solution and
/// are very pessimistic for the fine one, whose values are the ones to use.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RefinementEstimate<T> {
    pub coarse: ThinLayerSolution<T>,
    pub fine: ThinLayerSolution<T>,
    pub lift_error: f64,
    pub load_constant_error: f64,
    pub torque_error: f64,
}

/// Solve the thin-layer problem at softness $\eta$ (real `f64` or complex
/// [`c64`]).
///
/// Newton starts from the rigid solution $(p_0, C = 8)$; if it does not
/// converge, the solution is continued along the ray $t\eta$, $0 \le t \le 1$,
/// with adaptive steps and a secant predictor. The discrete problem has
/// spurious solutions (for real $\eta = 2$ and $N \le 65$, undamped Newton
/// from $p_0$ finds one with a negative gap), so a Newton run is accepted
/// only if
/// - its residual shrinks by at least a factor 2 per iteration until the
///   tolerance is met (a wandering iterate is abandoned, and continuation
///   takes shorter steps),
/// - for real $\eta$, the gap $g = 1 + \eta c^2 p$ is positive at every node,
/// - the [`spectral_tail`](ThinLayerSolution::spectral_tail) of the result,
///   and of every continuation step, is below
///   [`max_spectral_tail`](SolverParams::max_spectral_tail).
///
/// The solution returned is thus the one connected to $p_0$ along the ray.
/// Close to the imaginary axis the solution loses smoothness in $\theta$
/// as $|\eta|$ approaches about $0.28$ (the Taylor series in $\eta$ has
/// square-root branch points at $\pm 0.299\,i$); there the solve fails
/// with [`SolveError::Underresolved`] or
/// [`SolveError::ContinuationStalled`] rather than return a number.
pub fn solve<T: Softness>(
    softness: T,
    params: &SolverParams,
) -> Result<ThinLayerSolution<T>, SolveError> {
    validate(params)?;
    let sc = softness.to_complex();
    if !(sc.re.is_finite() && sc.im.is_finite()) {
        return Err(SolveError::InvalidParameter {
            name: "softness",
            reason: format!("must be finite, got {sc}"),
        });
    }
    let grid = PeriodicGrid::new(params.nodes);
    let problem = Problem::new(&grid);
    let zero = vec![T::from_real(0.0); params.nodes];
    let underresolved = |spectral_tail| SolveError::Underresolved {
        softness: sc,
        nodes: params.nodes,
        spectral_tail,
    };

    // For real |eta| >~ 1.93 the rigid gap 1 + 2 eta s c^5 already changes
    // sign and Newton from there only wanders (~20 iterations to fail), so
    // go straight to continuation unless that is disabled.
    let mut iterations = 0;
    if params.max_continuation_steps == 0 || problem.is_physical(softness, &zero) {
        match problem.newton(softness, zero.clone(), params) {
            Ok(ok) => {
                let tail = problem.spectral_tail(&ok.z);
                if tail <= params.max_spectral_tail {
                    return Ok(problem.solution(
                        softness,
                        &ok.z,
                        ok.residual,
                        ok.iterations,
                        0,
                        tail,
                    ));
                }
                if params.max_continuation_steps == 0 {
                    return Err(underresolved(tail));
                }
                // A rough converged solution may be a spurious discrete
                // branch: let continuation decide.
                iterations = ok.iterations;
            }
            Err(fail) if params.max_continuation_steps == 0 => {
                return Err(SolveError::NoConvergence {
                    softness: sc,
                    residual: fail.residual,
                    iterations: fail.iterations,
                })
            }
            Err(fail) => iterations = fail.iterations,
        }
    }
    let c = problem.continuation(softness, zero, iterations, params)?;
    Ok(problem.solution(
        softness,
        &c.z,
        c.residual,
        c.iterations,
        c.steps,
        c.spectral_tail,
    ))
}

/// Solve on $N$ and $2N - 1$ nodes and report the differences.
pub fn refinement_estimate<T: Softness>(
    softness: T,
    params: &SolverParams,
) -> Result<RefinementEstimate<T>, SolveError> {
    let coarse = solve(softness, params)?;
    let fine_params = SolverParams {
        nodes: 2 * params.nodes - 1,
        ..params.clone()
    };
    let fine = solve(softness, &fine_params)?;
    Ok(RefinementEstimate {
        lift_error: (fine.lift - coarse.lift).modulus(),
        load_constant_error: (fine.load_constant_shift - coarse.load_constant_shift).modulus(),
        torque_error: (fine.torque_shift - coarse.torque_shift).modulus(),
        coarse,
        fine,
    })
}

fn validate(params: &SolverParams) -> Result<(), SolveError> {
    if params.nodes < 5 || params.nodes % 2 == 0 {
        return Err(SolveError::InvalidParameter {
            name: "nodes",
            reason: format!("must be odd and at least 5, got {}", params.nodes),
        });
    }
    if !(params.tolerance.is_finite() && params.tolerance > 0.0) {
        return Err(SolveError::InvalidParameter {
            name: "tolerance",
            reason: format!("must be positive and finite, got {}", params.tolerance),
        });
    }
    if params.max_spectral_tail.is_nan() || params.max_spectral_tail <= 0.0 {
        return Err(SolveError::InvalidParameter {
            name: "max_spectral_tail",
            reason: format!("must be positive, got {}", params.max_spectral_tail),
        });
    }
    if params.max_iterations == 0 {
        return Err(SolveError::InvalidParameter {
            name: "max_iterations",
            reason: "must be at least 1".into(),
        });
    }
    Ok(())
}

struct NewtonOk<T> {
    z: Vec<T>,
    residual: f64,
    iterations: usize,
}

struct NewtonFail {
    residual: f64,
    iterations: usize,
}

struct Continued<T> {
    z: Vec<T>,
    residual: f64,
    iterations: usize,
    steps: usize,
    spectral_tail: f64,
}

/// Grid-dependent, softness-independent data.
struct Problem<'a> {
    grid: &'a PeriodicGrid,
    /// $\cos^2\theta_j$.
    c2: Vec<f64>,
    /// $p_0(\theta_j) = 2 s c^3$.
    p0: Vec<f64>,
    /// $e^{-2\pi i m/N}$, $m = 0..N$.
    twiddle: Vec<c64>,
}

impl<'a> Problem<'a> {
    fn new(grid: &'a PeriodicGrid) -> Self {
        let c2: Vec<f64> = grid.cos().iter().map(|c| c * c).collect();
        let p0 = grid
            .sin()
            .iter()
            .zip(grid.cos())
            .map(|(s, c)| 2.0 * s * c * c * c)
            .collect();
        let n = grid.len();
        let twiddle = (0..n)
            .map(|m| c64::from_polar(1.0, -2.0 * std::f64::consts::PI * m as f64 / n as f64))
            .collect();
        Problem {
            grid,
            c2,
            p0,
            twiddle,
        }
    }

    fn n(&self) -> usize {
        self.grid.len()
    }

    /// Pressure at node `i` from the unknown vector `z = (δC, q_1, …, q_{N-1})`.
    #[inline]
    fn pressure<T: Softness>(&self, z: &[T], i: usize) -> T {
        if i == 0 {
            T::from_real(self.p0[0])
        } else {
            z[i] + self.p0[i]
        }
    }

    /// $K_i$ (see module docs) at every node.
    fn kernel<T: Softness>(&self, eta: T, z: &[T]) -> Vec<T> {
        let delta_c = z[0];
        (0..self.n())
            .map(|i| {
                let c2 = self.c2[i];
                let p = self.pressure(z, i);
                let g = eta * p * c2 + 1.0;
                let ig = T::from_real(1.0) / g;
                let ig2 = ig * ig;
                let ig3 = ig2 * ig;
                let one_g_g2 = g * g + g + 1.0;
                delta_c * ig3 - eta * p * (one_g_g2 * ig3 * (8.0 * c2) - (g + 1.0) * ig2 * 6.0)
            })
            .collect()
    }

    /// Collocation residual $R = D q - c^4 K$ and its max-norm.
    fn residual<T: Softness>(&self, eta: T, z: &[T]) -> (Vec<T>, f64) {
        let n = self.n();
        let k = self.kernel(eta, z);
        let mut r = Vec::with_capacity(n);
        let mut norm = 0.0f64;
        for (i, &ki) in k.iter().enumerate() {
            let mut dq = T::from_real(0.0);
            // z[0] is delta C, not q_0 (which is pinned to 0).
            for (&zj, &d) in z.iter().zip(self.grid.diff_row(i)).skip(1) {
                dq += zj * d;
            }
            let c4 = self.c2[i] * self.c2[i];
            let ri = dq - ki * c4;
            let m = ri.modulus();
            // NaN must poison the norm (f64::max would drop it).
            norm = if m.is_nan() { f64::NAN } else { norm.max(m) };
            r.push(ri);
        }
        (r, norm)
    }

    /// Jacobian of the residual with respect to `z`.
    fn jacobian<T: Softness>(&self, eta: T, z: &[T]) -> Mat<T> {
        let n = self.n();
        let load = z[0] + RIGID_LOAD_CONSTANT;
        // d f / d p = eta c^4 (12/g^3 - 3 C c^2 / g^4); d f / d C = c^4 / g^3.
        let mut dfdp = Vec::with_capacity(n);
        let mut dfdc = Vec::with_capacity(n);
        for i in 0..n {
            let c2 = self.c2[i];
            let c4 = c2 * c2;
            let p = self.pressure(z, i);
            let g = eta * p * c2 + 1.0;
            let ig = T::from_real(1.0) / g;
            let ig3 = ig * ig * ig;
            dfdc.push(ig3 * c4);
            dfdp.push(eta * c4 * (ig3 * 12.0 - load * ig3 * ig * (3.0 * c2)));
        }
        Mat::from_fn(n, n, |i, j| {
            if j == 0 {
                -dfdc[i]
            } else if i == j {
                -dfdp[i]
            } else {
                // D is antisymmetric; reading row j keeps the column-major
                // fill contiguous.
                T::from_real(-self.grid.diff_row(j)[i])
            }
        })
    }

    fn newton<T: Softness>(
        &self,
        eta: T,
        mut z: Vec<T>,
        params: &SolverParams,
    ) -> Result<NewtonOk<T>, NewtonFail> {
        let n = self.n();
        let (mut r, mut norm) = self.residual(eta, &z);
        let mut polished = false;
        let mut iterations = 0;
        let mut lu: Option<PartialPivLu<T>> = None;
        loop {
            let fail = |residual| NewtonFail {
                residual,
                iterations,
            };
            if !norm.is_finite() {
                return Err(fail(norm));
            }
            if norm <= params.tolerance {
                if polished || norm == 0.0 {
                    return if self.is_physical(eta, &z) {
                        Ok(NewtonOk {
                            z,
                            residual: norm,
                            iterations,
                        })
                    } else {
                        Err(fail(norm))
                    };
                }
                // One step past the threshold keeps tiny-eta solutions
                // (residual O(eta^2) after one step) accurate in the relative
                // sense. A chord step with the last factorisation suffices
                // (its error is the product of two already tiny steps).
                polished = true;
            } else if iterations >= params.max_iterations {
                return Err(fail(norm));
            }
            let factors = match lu {
                Some(ref f) if polished => f,
                _ => lu.insert(self.jacobian(eta, &z).partial_piv_lu()),
            };
            let mut step = Mat::from_fn(n, 1, |i, _| r[i]);
            factors.solve_in_place(&mut step);
            for (i, zi) in z.iter_mut().enumerate() {
                *zi -= step[(i, 0)];
            }
            iterations += 1;
            let previous = norm;
            (r, norm) = self.residual(eta, &z);
            // Started inside the basin of the continued solution, Newton
            // contracts at every step; a growing residual means the iterate
            // is wandering and may settle on a spurious discrete branch
            // (seen at eta = 2 with N <= 65), so hand over to continuation.
            let contracted = norm <= CONTRACTION * previous; // false for NaN
            if !polished && !contracted {
                return Err(NewtonFail {
                    residual: norm,
                    iterations,
                });
            }
        }
    }

    /// For real softness the physical gap $h = g/c^2$ is positive; a discrete
    /// solution with $g \le 0$ at a node has jumped across the singularity
    /// $h = 0$ of the continuous problem between nodes.
    fn is_physical<T: Softness>(&self, eta: T, z: &[T]) -> bool {
        let eta = eta.to_complex();
        if eta.im != 0.0 {
            return true;
        }
        (0..self.n()).all(|i| {
            let p = self.pressure(z, i).to_complex().re;
            1.0 + eta.re * self.c2[i] * p > 0.0
        })
    }

    /// Continue from $t = 0$ to $t = 1$ along $t\eta$.
    fn continuation<T: Softness>(
        &self,
        eta: T,
        start: Vec<T>,
        mut iterations: usize,
        params: &SolverParams,
    ) -> Result<Continued<T>, SolveError> {
        const MIN_STEP: f64 = 1.0 / 4096.0;
        let mut t = 0.0f64;
        let mut z = start;
        let mut previous: Option<(f64, Vec<T>)> = None;
        let mut dt = 0.25f64;
        let mut residual = 0.0;
        let mut attempts = 0usize;
        let mut successes = 0usize;
        let mut last_fail = f64::NAN;
        let mut spectral_tail = 0.0;
        while t < 1.0 {
            if attempts >= params.max_continuation_steps || dt < MIN_STEP {
                return Err(SolveError::ContinuationStalled {
                    target: eta.to_complex(),
                    reached: eta.to_complex() * t,
                    steps: successes,
                    residual: last_fail,
                });
            }
            attempts += 1;
            let t_new = (t + dt).min(1.0);
            let guess = match &previous {
                Some((tp, zp)) => {
                    let w = (t_new - t) / (t - tp);
                    z.iter().zip(zp).map(|(&a, &b)| a + (a - b) * w).collect()
                }
                None => z.clone(),
            };
            match self.newton(eta * t_new, guess, params) {
                Ok(ok) => {
                    iterations += ok.iterations;
                    // Every point of the path must be resolved: an
                    // under-resolved intermediate solution can steer the
                    // path onto a spurious branch.
                    spectral_tail = self.spectral_tail(&ok.z);
                    if spectral_tail > params.max_spectral_tail {
                        return Err(SolveError::Underresolved {
                            softness: eta.to_complex() * t_new,
                            nodes: self.n(),
                            spectral_tail,
                        });
                    }
                    successes += 1;
                    previous = Some((t, std::mem::replace(&mut z, ok.z)));
                    t = t_new;
                    residual = ok.residual;
                    // Few iterations mean the predictor was good: lengthen.
                    if ok.iterations <= 5 {
                        dt *= 2.0;
                    }
                }
                Err(fail) => {
                    iterations += fail.iterations;
                    last_fail = fail.residual;
                    dt *= 0.5;
                }
            }
        }
        Ok(Continued {
            z,
            residual,
            iterations,
            steps: successes,
            spectral_tail,
        })
    }

    /// See [`ThinLayerSolution::spectral_tail`]. On the nodes
    /// $\theta_j = -\pi/2 + j\pi/N$, $|\hat p_k| = |N^{-1}\sum_j p_j e^{-2\pi i kj/N}|$.
    fn spectral_tail<T: Softness>(&self, z: &[T]) -> f64 {
        let n = self.n();
        let kmax = n / 2;
        let p: Vec<c64> = (0..n).map(|i| self.pressure(z, i).to_complex()).collect();
        let scale = p.iter().map(|v| v.norm()).fold(0.0, f64::max);
        if scale == 0.0 {
            return 0.0;
        }
        let mut tail = 0.0f64;
        for k in (0..=kmax).filter(|k| 4 * k > 3 * kmax) {
            // Modes +k and -k (index n - k) together.
            for kk in [k, n - k] {
                let mut sum = c64::new(0.0, 0.0);
                for (j, pj) in p.iter().enumerate() {
                    sum += pj * self.twiddle[(kk * j) % n];
                }
                tail = tail.max(sum.norm() / n as f64);
            }
        }
        tail / scale
    }

    fn solution<T: Softness>(
        &self,
        eta: T,
        z: &[T],
        residual: f64,
        iterations: usize,
        continuation_steps: usize,
        spectral_tail: f64,
    ) -> ThinLayerSolution<T> {
        let k = self.kernel(eta, z);
        let w = self.grid.weight();
        let mut lift = T::from_real(0.0);
        let mut torque_shift = T::from_real(0.0);
        for (i, &ki) in k.iter().enumerate() {
            let s = self.grid.sin()[i];
            let c2 = self.c2[i];
            let c = self.grid.cos()[i];
            lift -= ki * (s * c * c2 * w);
            torque_shift -= ki * (0.5 * s * s * c2 * w);
        }
        let pressure = (0..self.n()).map(|i| self.pressure(z, i)).collect();
        ThinLayerSolution {
            softness: eta,
            lift,
            load_constant: z[0] + RIGID_LOAD_CONSTANT,
            load_constant_shift: z[0],
            torque: torque_shift + RIGID_TORQUE,
            torque_shift,
            residual,
            iterations,
            continuation_steps,
            spectral_tail,
            theta: self.grid.theta().to_vec(),
            pressure,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn kernel_matches_direct_right_hand_side() {
        // c^4 K must equal f(p, C) - f0 computed naively (at moderate eta,
        // where the naive form has no damaging cancellation).
        let grid = PeriodicGrid::new(15);
        let pb = Problem::new(&grid);
        let eta = c64::new(0.4, -0.3);
        let z: Vec<c64> = (0..15)
            .map(|j| c64::new(0.1 * (j as f64).sin(), 0.05 * (j as f64).cos()))
            .collect();
        let k = pb.kernel(eta, &z);
        for (i, &ki) in k.iter().enumerate() {
            let c = grid.cos()[i];
            let c2 = c * c;
            let p = pb.pressure(&z, i);
            let g = eta * p * c2 + 1.0;
            let load = z[0] + 8.0;
            let f = (load * c2 * c2 - g * c2 * 6.0) / (g * g * g);
            let f0 = 8.0 * c2 * c2 - 6.0 * c2;
            assert!((f - f0 - ki * (c2 * c2)).norm() < 1e-14);
        }
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let grid = PeriodicGrid::new(11);
        let pb = Problem::new(&grid);
        let eta = c64::new(0.7, 0.2);
        let z: Vec<c64> = (0..11)
            .map(|j| c64::new(0.2 * (j as f64 * 0.7).sin(), 0.1 * (j as f64).cos()))
            .collect();
        let jac = pb.jacobian(eta, &z);
        let h = 1e-6;
        for j in 0..11 {
            let mut zp = z.clone();
            let mut zm = z.clone();
            zp[j] += h;
            zm[j] -= h;
            let (rp, _) = pb.residual(eta, &zp);
            let (rm, _) = pb.residual(eta, &zm);
            for i in 0..11 {
                let fd = (rp[i] - rm[i]) / (2.0 * h);
                assert!((fd - jac[(i, j)]).norm() < 1e-8, "({i},{j})");
            }
        }
    }

    #[test]
    fn rigid_limit_is_exact() {
        let sol = solve(0.0, &SolverParams::default()).unwrap();
        assert_eq!(sol.iterations, 0);
        assert_eq!(sol.residual, 0.0);
        assert!((sol.load_constant - 8.0).abs() < 1e-13);
        assert!(sol.lift.abs() < 1e-13);
        assert!((sol.torque - PI).abs() < 1e-13);
        for (p, t) in sol.pressure.iter().zip(&sol.theta) {
            assert!((p - 2.0 * t.sin() * t.cos().powi(3)).abs() < 1e-15);
        }
        let solc = solve(c64::new(0.0, 0.0), &SolverParams::default()).unwrap();
        assert!((solc.load_constant - 8.0).norm() < 1e-13);
        assert!(solc.lift.norm() < 1e-13);
        assert!((solc.torque - PI).norm() < 1e-13);
    }

    #[test]
    fn pressure_decays_like_two_over_x_cubed() {
        // h^3 p' -> -6 x^2 at large x, so p ~ 2/x^3 = 2 cos^3 for any eta.
        let sol = solve(0.5, &SolverParams::default()).unwrap();
        let n = sol.nodes();
        let (t, p) = (sol.theta[n - 1], sol.pressure[n - 1]);
        let c = (std::f64::consts::FRAC_PI_2 - t).sin();
        assert!((p / (2.0 * c.powi(3)) - 1.0).abs() < 1e-3);
    }

    #[test]
    fn small_softness_lift_is_linear() {
        let eta = 1e-6;
        let sol = solve(eta, &SolverParams::default()).unwrap();
        let expected = 3.0 * PI / 8.0 * eta - 2283.0 / 2048.0 * PI * eta.powi(3);
        let rel = (sol.lift / expected - 1.0).abs();
        eprintln!("eta = {eta:e}: relative lift error {rel:e}");
        assert!(rel < 1e-12, "relative lift error {rel:e}");
        let rel_c = (sol.load_constant_shift / (957.0 / 160.0 * eta * eta) - 1.0).abs();
        assert!(rel_c < 1e-9, "relative C - 8 error {rel_c:e}");
        // Odd symmetry of the lift survives to the last bits.
        let neg = solve(-eta, &SolverParams::default()).unwrap();
        assert!((neg.lift + sol.lift).abs() < 1e-15 * sol.lift.abs().max(1e-300) * 1e3);
    }

    #[test]
    fn tiny_softness_keeps_relative_accuracy() {
        for eta in [1e-10, 1e-30] {
            let sol = solve(eta, &SolverParams::default()).unwrap();
            let rel = (sol.lift / (3.0 * PI / 8.0 * eta) - 1.0).abs();
            let rel_c = (sol.load_constant_shift / (957.0 / 160.0 * eta * eta) - 1.0).abs();
            let rel_g = (sol.torque_shift / (-1.3400856163026609 * eta * eta) - 1.0).abs();
            eprintln!("eta = {eta:e}: relative errors lift {rel:e}, C - 8 {rel_c:e}, torque - pi {rel_g:e}");
            // The O(eta^2) shifts sit under O(eta) odd terms whose exact
            // cancellation is only up to rounding: absolute error ~ eps*eta.
            assert!(rel < 1e-13, "lift {rel:e}");
            assert!(rel_c * eta < 1e-12 && rel_g * eta < 1e-12);
        }
    }

    #[test]
    fn real_and_complex_paths_agree() {
        let p = SolverParams::default();
        let r = solve(0.3, &p).unwrap();
        let c = solve(c64::new(0.3, 0.0), &p).unwrap();
        assert!((c.lift - r.lift).norm() < 1e-13);
        assert!((c.load_constant - r.load_constant).norm() < 1e-13);
        assert_eq!(c.lift.im, 0.0);
    }

    #[test]
    fn conjugate_symmetry() {
        let p = SolverParams::default();
        let a = solve(c64::new(0.1, 0.15), &p).unwrap();
        let b = solve(c64::new(0.1, -0.15), &p).unwrap();
        assert!((a.lift - b.lift.conj()).norm() < 1e-13);
        assert!((a.load_constant - b.load_constant.conj()).norm() < 1e-13);
        assert!((a.torque - b.torque.conj()).norm() < 1e-13);
    }

    #[test]
    fn parity_in_softness() {
        // p(x; -eta) = -p(-x; eta): lift odd, C and torque even.
        let p = SolverParams::default();
        let a = solve(0.25, &p).unwrap();
        let b = solve(-0.25, &p).unwrap();
        assert!((a.lift + b.lift).abs() < 1e-13);
        assert!((a.load_constant - b.load_constant).abs() < 1e-13);
        assert!((a.torque - b.torque).abs() < 1e-13);
    }

    fn assert_geometric_convergence(eta: f64, nodes: &[usize]) {
        let reference = solve(
            eta,
            &SolverParams {
                nodes: 2 * nodes[nodes.len() - 1] + 1,
                max_spectral_tail: f64::INFINITY,
                ..SolverParams::default()
            },
        )
        .unwrap();
        let errors: Vec<f64> = nodes
            .iter()
            .map(|&n| {
                let s = solve(
                    eta,
                    &SolverParams {
                        nodes: n,
                        max_spectral_tail: f64::INFINITY,
                        ..SolverParams::default()
                    },
                )
                .unwrap();
                (s.lift - reference.lift).abs() + (s.load_constant - reference.load_constant).abs()
            })
            .collect();
        // Exponential convergence e^{-aN}: the rate a between successive
        // grids is positive and roughly constant (algebraic convergence
        // would show a rate falling like log(N)/N).
        let rates: Vec<f64> = errors
            .windows(2)
            .zip(nodes.windows(2))
            .map(|(e, n)| (e[0] / e[1]).ln() / (n[1] - n[0]) as f64)
            .collect();
        eprintln!("eta = {eta}: N = {nodes:?}, errors = {errors:?}, rates = {rates:?}");
        for r in &rates {
            assert!(*r > 0.1, "rates {rates:?}");
            assert!(
                *r > 0.7 * rates[0] && *r < 1.5 * rates[0],
                "rates {rates:?}"
            );
        }
        assert!(errors[errors.len() - 1] < 1e-9, "errors {errors:?}");
    }

    #[test]
    fn spectral_convergence_moderate_softness() {
        assert_geometric_convergence(0.3, &[9, 17, 33, 65]);
    }

    #[test]
    fn spectral_convergence_large_softness() {
        assert_geometric_convergence(2.0, &[17, 33, 65, 129]);
    }

    #[test]
    fn refinement_estimate_is_small_and_consistent() {
        let est = refinement_estimate(0.3, &SolverParams::default()).unwrap();
        assert_eq!(est.fine.nodes(), 257);
        assert!(est.lift_error < 1e-12);
        assert!(est.load_constant_error < 1e-12);
        assert!(est.torque_error < 1e-12);
    }

    #[test]
    fn invalid_parameters_are_rejected() {
        let even = SolverParams {
            nodes: 128,
            ..SolverParams::default()
        };
        assert!(matches!(
            solve(0.1, &even),
            Err(SolveError::InvalidParameter { name: "nodes", .. })
        ));
        assert!(matches!(
            solve(f64::NAN, &SolverParams::default()),
            Err(SolveError::InvalidParameter {
                name: "softness",
                ..
            })
        ));
    }

    #[test]
    fn failure_is_reported_not_hidden() {
        // A single Newton iteration with continuation disabled cannot reach
        // 1e-12 at eta = 0.5.
        let p = SolverParams {
            max_iterations: 1,
            max_continuation_steps: 0,
            ..SolverParams::default()
        };
        match solve(0.5, &p) {
            Err(SolveError::NoConvergence { residual, .. }) => assert!(residual > 1e-12),
            other => panic!("expected NoConvergence, got {other:?}"),
        }
    }
}
