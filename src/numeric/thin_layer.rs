//! The Winkler problem: the full nonlinear thin compressible (Winkler) layer under a
//! sliding body with rigid gap $h_0 = 1 + x^{2n}$ ($n = 1$: the cylinder) on one grid, as a
//! [`DiscreteProblem`] of the one nonlinear solver ([`crate::numeric::nonlinear`], where this
//! module is also `nonlinear::winkler`): its residual, analytic Jacobian and
//! $\partial R/\partial\eta$; the Newton iteration, the continuation and the maximiser are
//! the shared ones. The refinement ladder over grids is `nonlinear::ladder`.
//!
//! # Equations
//!
//! The dimensionless steady Reynolds equation on the line is
//! $$ h^3 p'(x) = C - 6h, \qquad h(x) = 1 + x^{2n} + \eta\, p(x), \qquad p(\pm\infty) = 0, $$
//! with softness $\eta$ (real or complex) and load constant $C$ fixed by
//! solvability. The outputs are the lift $L = \int_{\mathbb R} p\,dx$ and the
//! torque $\Gamma = \int_{\mathbb R} x\,p\,dx$.
//!
//! The line is mapped onto a period, $x = b + a\tan\theta$ ([`Mapping`]: scale
//! $a > 0$, shift $b$), so that both ends $x = \pm\infty$ are the one point
//! $\theta = \pm\pi/2$ and nothing is truncated. With $c = \cos\theta$,
//! $s = \sin\theta$, $X = bc + as$ ($x = X/c$) and
//! $g = c^{2n} h = g_0 + \eta c^{2n} p$, $g_0 = c^{2n} + X^{2n}$,
//! $$ \frac{dp}{d\theta} = f(\theta, p, C) = a\,\frac{C c^{6n-2} - 6 c^{4n-2} g}{g^3}, $$
//! whose solution is a smooth $\pi$-periodic function of $\theta$, zero at
//! $\theta = \pm\pi/2$.
//!
//! # Discretisation
//!
//! The unknowns are the deviations from the rigid solution
//! $p_0 = \alpha x/h_0^2 = \alpha X c^{4n-1}/g_0^2$, $C_0 = 24n/(4n-1)$,
//! $\alpha = 6/(4n-1)$ ($p_0 = 2x/(1+x^2)^2$, $C_0 = 8$ for $n = 1$):
//! $q = p - p_0$ at the $N$ nodes of an equispaced periodic grid (odd $N$) and
//! $\delta C = C - C_0$. Because $p_0' = f_0 = f(\theta, p_0, C_0)$ holds exactly, the
//! collocation equations are written as
//! $$ D q = f - f_0 = a\,c^{6n-2} K, \quad
//!    K = \frac{\delta C}{g^3} - \eta p \left( \frac{C_0 c^{2n} (g^2+g g_0+g_0^2)}{g^3 g_0^3}
//!        - \frac{6(g+g_0)}{g^2 g_0^2} \right), $$
//! where $D$ is the Fourier spectral derivative. $K$ contains no
//! cancellation, so $q$ and $\delta C$ keep full relative accuracy however
//! small $\eta$ is. The node $\theta = -\pi/2$ carries $q = 0$; the remaining
//! $N - 1$ nodal values and $\delta C$ are the $N$ Newton unknowns (the mean of
//! the $N$ equations is the solvability condition that fixes $\delta C$).
//!
//! Integrating by parts ($\int p_0\,dx = 0$; $x q \to 0$, $x^2 q \to 0$ at infinity) gives
//! integrands that are trigonometric-polynomial multiples of $K$ and need no
//! division by $\cos\theta$, so the lift of a tiny softness is not a difference of large numbers:
//! $$ L = -\int (x-b)\, q'\,dx = -a^2\int_{-\pi/2}^{\pi/2} s c^{6n-3} K \, d\theta, \qquad
//!    \Gamma = \Gamma_0 - \tfrac{a}{2} \int X^2 c^{6n-4} K \, d\theta , $$
//! evaluated with the (spectrally accurate) periodic trapezoid rule;
//! $\Gamma_0 = \int x p_0\,dx = \tfrac{\alpha}{n}(1 - \tfrac{3}{2n})\,\pi/\sin\tfrac{3\pi}{2n}$ ($\pi$ for $n = 1$).
//!
//! # Sensitivities
//!
//! At a solution $R(z, \eta) = 0$ the derivative $\dot z = dz/d\eta$ solves
//! $J \dot z = -\partial_\eta R$ with the Newton Jacobian $J$ (implicit differentiation), so
//! $dL/d\eta$ and $dC/d\eta$ cost one more factorisation: they drive the tangent predictor
//! of the continuation and the optimiser that locates the maximum lift.

use faer::{c64, Mat};
use serde::Serialize;

use super::grid::PeriodicGrid;
use super::nonlinear::continuation::{continuation, ContinuationError, ContinuationParams};
use super::nonlinear::newton::{newton, NewtonParams};
pub use super::nonlinear::problem::Softness;
use super::nonlinear::problem::{self, DiscreteProblem};

/// Newton must shrink the residual by at least this factor per iteration
/// (until the tolerance is reached); slower progress is treated as failure.
const CONTRACTION: f64 = 0.5;

/// Rigid-limit load constant $C(0)$ of the parabolic gap.
pub const RIGID_LOAD_CONSTANT: f64 = 8.0;
/// Rigid-limit torque $\Gamma(0) = \int x\, p_0\, dx = \pi$ of the parabolic gap.
pub const RIGID_TORQUE: f64 = std::f64::consts::PI;

/// The rigid gap $h_0 = 1 + x^{2n}$: $n = 1$ is the parabolic (cylinder) contact, $n \ge 2$
/// the degenerate contacts of the paper's §4.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct RigidGap {
    exponent: u32,
}

impl RigidGap {
    /// Largest exponent accepted: $c^{6n}$ underflows near the ends beyond this.
    pub const MAX_EXPONENT: u32 = 12;
    /// $h_0 = 1 + x^2$.
    pub const PARABOLIC: RigidGap = RigidGap { exponent: 1 };

    /// $h_0 = 1 + x^{2n}$ for $n$ in [`RigidGap::EXPONENT`].
    pub fn degenerate(n: u32) -> Result<RigidGap, SolveError> {
        match Self::EXPONENT.check(n) {
            Ok(exponent) => Ok(RigidGap { exponent }),
            Err(e) => Err(SolveError::InvalidParameter {
                name: "n",
                reason: format!("must be {}, got {n}", e.accepted),
            }),
        }
    }
    pub fn exponent(&self) -> u32 {
        self.exponent
    }
    /// $\alpha = 6/(4n-1)$ in $p_0 = \alpha x / h_0^2$.
    pub fn rigid_pressure_amplitude(&self) -> f64 {
        6.0 / (4.0 * self.exponent as f64 - 1.0)
    }
    /// $C_0 = 24n/(4n-1)$ (8 for $n = 1$).
    pub fn rigid_load_constant(&self) -> f64 {
        let n = self.exponent as f64;
        24.0 * n / (4.0 * n - 1.0)
    }
    /// $\Gamma_0 = \int x p_0\,dx = \frac{\alpha}{n} (1 - \tfrac{3}{2n})\,\pi / \sin\tfrac{3\pi}{2n}$
    /// ($\pi$ for $n = 1$), from $\int x^2 h_0^{-2} dx = \tfrac1n B(\tfrac{3}{2n}, 2 - \tfrac{3}{2n})$.
    pub fn rigid_torque(&self) -> f64 {
        if self.exponent == 1 {
            return RIGID_TORQUE;
        }
        let n = self.exponent as f64;
        let a = 3.0 / (2.0 * n);
        self.rigid_pressure_amplitude() / n * (1.0 - a) * std::f64::consts::PI
            / (a * std::f64::consts::PI).sin()
    }
    /// $I_0 = \int dx/h_0 = \frac{1}{n}\,\pi/\sin\frac{\pi}{2n}$ ($\pi$ for $n = 1$), from
    /// $\int_{\mathbb R} dx/(1 + x^{2n}) = \frac1n B(\tfrac{1}{2n}, 1 - \tfrac{1}{2n})$.
    pub fn rigid_inverse_gap(&self) -> f64 {
        if self.exponent == 1 {
            return std::f64::consts::PI;
        }
        let n = self.exponent as f64;
        std::f64::consts::PI / (n * (std::f64::consts::PI / (2.0 * n)).sin())
    }
    /// $F_0 = \int h_0' p_0\,dx = 2n\alpha\int x^{2n} h_0^{-2}\,dx = \alpha I_0$ ($2\pi$ for
    /// $n = 1$), from $\int x^{2n}(1+x^{2n})^{-2}dx = \frac{1}{2n^2}\,\pi/\sin\frac{\pi}{2n}$.
    pub fn rigid_form(&self) -> f64 {
        if self.exponent == 1 {
            return 2.0 * std::f64::consts::PI;
        }
        self.rigid_pressure_amplitude() * self.rigid_inverse_gap()
    }
    /// $J_{m,0} = \int h_0^{-m}dx = \frac1n B(a, m - a)/\Gamma(m)\cdot\Gamma(m)$, $a = \tfrac{1}{2n}$:
    /// $\frac1n (1-a)\,\pi/\sin\pi a$ for $m = 2$, $\frac{1}{2n}(2-a)(1-a)\,\pi/\sin\pi a$ for
    /// $m = 3$ ($\pi/2$ and $3\pi/8$ for $n = 1$).
    fn rigid_gap_moments(&self) -> (f64, f64) {
        let n = self.exponent as f64;
        let a = 1.0 / (2.0 * n);
        let base = std::f64::consts::PI / (n * (std::f64::consts::PI * a).sin());
        (base * (1.0 - a), base * (2.0 - a) * (1.0 - a) / 2.0)
    }
    /// $h_0(x)$.
    pub fn at(&self, x: f64) -> f64 {
        1.0 + x.powi(2 * self.exponent as i32)
    }
}

impl Default for RigidGap {
    fn default() -> Self {
        RigidGap::PARABOLIC
    }
}

/// The map $x = b + a \tan\theta$ of the line onto one period: nodes are densest (spacing
/// $a\pi/N$) around $x = b$. Stretching ($a > 1$) and shifting the centre towards the
/// inlet resolve the wide, asymmetric pressure of large softness with far fewer nodes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Mapping {
    /// $a > 0$.
    pub scale: f64,
    /// $b$.
    pub shift: f64,
}

impl Default for Mapping {
    fn default() -> Self {
        Mapping {
            scale: 1.0,
            shift: 0.0,
        }
    }
}

impl Mapping {
    /// A map suited to real softness $\eta$ and gap exponent $n$: for large $\eta$ the
    /// pressure spreads over $|x| \sim \eta^{1/5}$ (from $h \sim x^2 \sim \eta p$ and
    /// $h^2 p \sim x$) and develops an inlet boundary layer near $x \approx -1.1\,\eta^{1/5}$;
    /// the map, $a = \max(1, 0.8\,\eta^{1/5})$, $b = -0.6\,\eta^{1/5}$, is centred towards
    /// the inlet (the constants come from a scan of the spectral tail at $\eta = 1$ to $10^3$:
    /// at $\eta = 10^3$ it needs 257 nodes for $10^{-13}$ where $x = \tan\theta$ needs over
    /// 1000). Small softness ($|\eta| \le 0.3$) keeps the symmetric map $x = \tan\theta$, for
    /// which odd integrands cancel exactly. For $h_0 = 1 + x^{2n}$ the same balance gives the
    /// spread $\eta^{1/(6n-1)}$, used with the same constants for $|\eta| > 1$ (at $n = 2, 3$
    /// and $\eta = 10$ to $10^3$ it halves the nodes the refinement needs, or better).
    pub fn for_softness(gap: RigidGap, eta: f64) -> Mapping {
        let e = eta.abs();
        let threshold = if gap.exponent == 1 { 0.3 } else { 1.0 };
        if e <= threshold || !e.is_finite() {
            return Mapping::default();
        }
        let spread = e.powf(1.0 / (6.0 * gap.exponent as f64 - 1.0));
        Mapping {
            scale: (0.8 * spread).max(1.0),
            shift: -eta.signum() * 0.6 * spread,
        }
    }
    /// $x(\theta)$ (infinite at $\theta = \pm\pi/2$).
    pub fn x(&self, theta: f64) -> f64 {
        self.shift + self.scale * theta.tan()
    }
    /// $\theta(x) \in (-\pi/2, \pi/2)$.
    pub fn theta(&self, x: f64) -> f64 {
        ((x - self.shift) / self.scale).atan()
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
    /// $D q - f + f_0$ is below this (absolute; the residual is $O(1)$ for
    /// $|\eta| = O(1)$, and a polishing step is always taken after the
    /// threshold is crossed so that tiny $|\eta|$ is not under-resolved).
    pub tolerance: f64,
    /// Newton iterations allowed per solve (per continuation step).
    pub max_iterations: usize,
    /// Continuation steps allowed when Newton from the start fails; 0 disables
    /// continuation. From the rigid solution the path is $\eta\,\phi(u)/|\eta|$ with
    /// $\phi(u) = u$ up to $|\eta| = 1$ and $\phi = e^{u-1}$ beyond (geometric steps in
    /// $|\eta|$); from another solution it is the segment between the two softnesses.
    pub max_continuation_steps: usize,
    /// Largest accepted [`ThinLayerSolution::spectral_tail`]; a solution
    /// (or continuation step) above it is reported as
    /// [`SolveError::Underresolved`]. The errors of lift and load constant
    /// are typically 1-10 % of the tail, so the default $10^{-8}$ keeps them
    /// near $10^{-9}$ or below; use `f64::INFINITY` to accept anything.
    pub max_spectral_tail: f64,
    /// The map of the line onto the period.
    pub mapping: Mapping,
    /// The rigid gap $h_0$.
    pub rigid_gap: RigidGap,
    /// $\omega = \Omega R/V$, the body's rotation (positive in the rolling sense): the
    /// entrainment is $1 + \omega$, so $h^3 p' = C - 6(1+\omega)h$. Solved as given, not by
    /// the rescaling $p(\eta, \omega) = (1+\omega)P((1+\omega)\eta)$ (which is a test).
    pub rotation: f64,
}

impl SolverParams {
    /// The Newton controls: undamped, contracting by [`CONTRACTION`] per step, polished.
    pub fn newton(&self) -> NewtonParams {
        NewtonParams {
            tolerance: self.tolerance,
            max_iterations: self.max_iterations,
            damping: 1.0,
            contraction: Some(CONTRACTION),
            polish: true,
        }
    }
    /// The continuation controls: quarter steps of the path to start, halved down to 1/4096.
    pub fn continuation(&self) -> ContinuationParams {
        ContinuationParams {
            max_steps: self.max_continuation_steps,
            ..ContinuationParams::default()
        }
    }
}

impl Default for SolverParams {
    fn default() -> Self {
        SolverParams {
            nodes: 129,
            tolerance: 1e-12,
            max_iterations: 25,
            max_continuation_steps: 200,
            max_spectral_tail: 1e-8,
            mapping: Mapping::default(),
            rigid_gap: RigidGap::PARABOLIC,
            rotation: 0.0,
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
        /// Last softness on the path at which a converged solution exists.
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
    #[error("the Jacobian at softness {softness} is singular (a fold of the solution branch)")]
    Singular { softness: c64 },
}

impl SolveError {
    /// The residual the iteration reached, where one was reached.
    pub fn residual(&self) -> Option<f64> {
        match self {
            SolveError::NoConvergence { residual, .. }
            | SolveError::ContinuationStalled { residual, .. } => Some(*residual),
            _ => None,
        }
    }
}

/// A converged solution.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ThinLayerSolution<T> {
    pub softness: T,
    /// $L = \int p\,dx$.
    pub lift: T,
    /// $C$ in $h^3 p' = C - 6h$.
    pub load_constant: T,
    /// $C - C_0$, computed directly (no cancellation against $C_0$; its absolute
    /// error is $10^{-16}$ to $10^{-13}$ times $|\eta|$, as it is $O(\eta^2)$ beneath
    /// $O(\eta)$ odd terms that cancel only to rounding).
    pub load_constant_shift: T,
    /// $\Gamma = \int x\,p\,dx$.
    pub torque: T,
    /// $\Gamma - \Gamma_0$, computed directly (accuracy as for
    /// `load_constant_shift`).
    pub torque_shift: T,
    /// $\sum_j |w_j K_j|$, the magnitude of the terms of the lift quadrature: rounding in
    /// the lift is relative to this, not to $|L|$ (at large $\eta$ the terms cancel).
    pub lift_magnitude: f64,
    /// Max-norm of the collocation residual at the returned iterate.
    pub residual: f64,
    /// Linear solves (Newton steps plus the final chord polishing step),
    /// summed over continuation steps and abandoned attempts.
    pub iterations: usize,
    /// Successful continuation steps (0: Newton converged from the start).
    pub continuation_steps: usize,
    /// $\max_{|k| > 3K/4} |\hat p_k| / \max_j |p_j|$ for the discrete Fourier
    /// coefficients $\hat p_k$ of the nodal pressure ($N = 2K+1$): the size of
    /// the highest resolved modes, an a-posteriori resolution indicator
    /// (rounding level, $\sim 10^{-16}$, when fully resolved).
    pub spectral_tail: f64,
    /// Nodes $\theta_j = -\pi/2 + j\pi/N$; $x_j = b + a\tan\theta_j$ ($x_0 = \pm\infty$).
    pub theta: Vec<f64>,
    /// $p(\theta_j)$.
    pub pressure: Vec<T>,
    /// The map $x(\theta)$ of this solution.
    pub mapping: Mapping,
    /// The rigid gap.
    pub rigid_gap: RigidGap,
    /// $\omega$ of the solve ([`SolverParams::rotation`]).
    pub rotation: f64,
    /// The loads on the body at this $\omega$, by quadrature on the solution's grid.
    pub loads: Loads<T>,
}

/// The loads on the body of one solution at rotation $\omega$, each a quadrature of the
/// solution on its own grid (module docs, "Loads"): the moments $I = \int dx/h$,
/// $F = \int h_0' p\,dx$, $A = \eta\int (K[p])' p\,dx$ ($K[p] = p$ here), the shear
/// $\tau = (1-\omega)/h + h p'/2$ integrated to the axial torque $T = \int\tau\,dx$ and the
/// drag $D = -\int (p h_0' + \tau)\,dx$. Every shift from the rigid value is computed
/// directly (no cancellation against the rigid value; its rounding is relative to $|\eta|$).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Loads<T> {
    /// $I = \int dx/h$.
    pub inverse_gap: T,
    /// $I - I_0$.
    pub inverse_gap_shift: T,
    /// $F = \int h_0' p\,dx$ (at this $\omega$: it carries the entrainment).
    pub form: T,
    /// $F - (1+\omega) F_0$.
    pub form_shift: T,
    /// $A = \eta\int p' p\,dx$ (zero for the Winkler layer up to rounding: a check).
    pub asymmetry: T,
    /// $T = \int \tau\,dx$, directly from the shear (not from $I$, $F$, $A$).
    pub axial_torque: T,
    /// $T - T_0$, $T_0 = (1-\omega) I_0 - (1+\omega) F_0/2$.
    pub axial_torque_shift: T,
    /// $D = -F - T$.
    pub drag: T,
    /// $D - D_0$, $D_0 = -(1+\omega) F_0 - T_0$.
    pub drag_shift: T,
}

impl ThinLayerSolution<f64> {
    /// The loads of the rigid solution at rotation $\omega$: $I_0$, $(1+\omega)F_0$, $A = 0$,
    /// $T_0 = (1-\omega)I_0 - (1+\omega)F_0/2$, $D_0 = -(1+\omega)F_0 - T_0$ (shifts zero).
    pub fn rigid_loads(gap: RigidGap, omega: f64) -> Loads<f64> {
        let (i0, f0, e) = (gap.rigid_inverse_gap(), gap.rigid_form(), 1.0 + omega);
        let t0 = rigid_torque_at(i0, f0, omega);
        Loads {
            inverse_gap: i0,
            inverse_gap_shift: 0.0,
            form: e * f0,
            form_shift: 0.0,
            asymmetry: 0.0,
            axial_torque: t0,
            axial_torque_shift: 0.0,
            drag: -e * f0 - t0,
            drag_shift: 0.0,
        }
    }
}

impl<T: Softness> ThinLayerSolution<T> {
    pub fn nodes(&self) -> usize {
        self.theta.len()
    }

    /// The pressure at angle $\theta$ by trigonometric interpolation of the nodal values
    /// (the periodic Dirichlet kernel $\sin N\phi / (N \sin\phi)$), exact for the modes
    /// the grid resolves.
    pub fn pressure_at_angle(&self, theta: f64) -> T {
        trigonometric_interpolant(&self.theta, &self.pressure, theta)
    }

    /// The pressure at $x$ (by [`Self::pressure_at_angle`]).
    pub fn pressure_at(&self, x: f64) -> T {
        self.pressure_at_angle(self.mapping.theta(x))
    }
}

/// $T_0(\omega) = (1-\omega)I_0 - (1+\omega)F_0/2$, written as $(I_0 - F_0/2) - \omega(I_0 + F_0/2)$:
/// the first form rounds $1 \pm \omega$ and cancels $O(1)$ terms to $-2\pi\omega$ for the cylinder,
/// an absolute error $\sim\varepsilon$ that at a small torque-free $\omega^*$ (η = 10⁻³:
/// $\omega^* = 8\times10^{-8}$) moved the root by $10^{-10}$ relative; here $I_0 - F_0/2 = \pi - \pi$
/// is exactly zero.
fn rigid_torque_at(i0: f64, f0: f64, omega: f64) -> f64 {
    (i0 - f0 / 2.0) - omega * (i0 + f0 / 2.0)
}

/// The trigonometric interpolant of nodal values `v` on the odd periodic grid `theta` at
/// angle $\theta$ (the periodic Dirichlet kernel $\sin N\phi / (N \sin\phi)$).
fn trigonometric_interpolant<T: Softness>(nodes: &[f64], v: &[T], theta: f64) -> T {
    let nf = nodes.len() as f64;
    let mut sum = T::from_real(0.0);
    for (tj, &vj) in nodes.iter().zip(v) {
        let phi = theta - tj;
        let sp = phi.sin();
        let w = if sp.abs() < 1e-14 {
            // phi is a multiple of pi: the kernel is (+-1)^{N-1} = 1 (N odd).
            1.0
        } else {
            (nf * phi).sin() / (nf * sp)
        };
        sum += vj * w;
    }
    sum
}

/// Where the gap $h = h_0 + \eta p$ of a real solution is narrowest.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct GapMinimum {
    /// $x$ at the minimum.
    pub position: f64,
    /// $h_{\min}$.
    pub gap: f64,
}

impl ThinLayerSolution<f64> {
    /// The minimum of $h(x) = h_0(x) + \eta p(x)$: the smallest nodal gap, refined by
    /// Newton's method on $dh/d\theta = 0$ with the Fourier interpolant of $p$ (so the
    /// position is as accurate as the pressure, not the square root of it).
    pub fn gap_minimum(&self) -> GapMinimum {
        let n = self.nodes();
        let eta = self.softness;
        let gap = self.rigid_gap;
        let m = self.mapping;
        let k_max = n / 2;
        // Real Fourier series p(theta) = sum_k A_k cos(2k phi) + B_k sin(2k phi),
        // phi = theta + pi/2, from the nodal values.
        let mut a = vec![0.0; k_max + 1];
        let mut b = vec![0.0; k_max + 1];
        for (j, &pj) in self.pressure.iter().enumerate() {
            let phi = std::f64::consts::PI * j as f64 / n as f64;
            for k in 0..=k_max {
                let (s, c) = (2.0 * k as f64 * phi).sin_cos();
                a[k] += pj * c;
                b[k] += pj * s;
            }
        }
        for k in 0..=k_max {
            let f = if k == 0 { 1.0 } else { 2.0 } / n as f64;
            a[k] *= f;
            b[k] *= f;
        }
        let derivatives = |theta: f64| -> (f64, f64, f64) {
            let phi = theta + std::f64::consts::FRAC_PI_2;
            let (mut p, mut dp, mut ddp) = (0.0, 0.0, 0.0);
            for k in 0..=k_max {
                let w = 2.0 * k as f64;
                let (s, c) = (w * phi).sin_cos();
                p += a[k] * c + b[k] * s;
                dp += w * (-a[k] * s + b[k] * c);
                ddp -= w * w * (a[k] * c + b[k] * s);
            }
            (p, dp, ddp)
        };
        let h_of = |theta: f64| -> (f64, f64, f64) {
            let x = m.x(theta);
            let sec2 = 1.0 + theta.tan().powi(2);
            let xt = m.scale * sec2;
            let xtt = 2.0 * m.scale * sec2 * theta.tan();
            let e = 2 * gap.exponent as i32;
            let h0 = gap.at(x);
            let h0x = e as f64 * x.powi(e - 1);
            let h0xx = (e * (e - 1)) as f64 * x.powi(e - 2);
            let (p, dp, ddp) = derivatives(theta);
            (
                h0 + eta * p,
                h0x * xt + eta * dp,
                h0xx * xt * xt + h0x * xtt + eta * ddp,
            )
        };
        let (mut j_best, mut h_best) = (1, f64::INFINITY);
        for j in 1..n {
            let h = gap.at(m.x(self.theta[j])) + eta * self.pressure[j];
            if h < h_best {
                (j_best, h_best) = (j, h);
            }
        }
        let step = std::f64::consts::PI / n as f64;
        let (lo, hi) = (self.theta[j_best] - step, self.theta[j_best] + step);
        let mut theta = self.theta[j_best];
        for _ in 0..30 {
            let (_, d1, d2) = h_of(theta);
            if d2 <= 0.0 {
                break;
            }
            let next = (theta - d1 / d2).clamp(lo, hi);
            let done = (next - theta).abs() < 1e-15;
            theta = next;
            if done {
                break;
            }
        }
        let (h, _, _) = h_of(theta);
        if h <= h_best {
            GapMinimum {
                position: m.x(theta),
                gap: h,
            }
        } else {
            GapMinimum {
                position: m.x(self.theta[j_best]),
                gap: h_best,
            }
        }
    }
}

/// $dL/d\eta$ and $dC/d\eta$ at a solution, by implicit differentiation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sensitivity<T> {
    pub lift: T,
    pub load_constant: T,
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
/// Newton starts from the rigid solution $(p_0, C_0)$; if it does not
/// converge, the solution is continued along the path described at
/// [`SolverParams::max_continuation_steps`], with adaptive steps and a tangent predictor
/// (implicit differentiation). The discrete problem has
/// spurious solutions (for real $\eta = 2$ and $N \le 65$, undamped Newton
/// from $p_0$ finds one with a negative gap), so a Newton run is accepted
/// only if
/// - its residual shrinks by at least a factor 2 per iteration until the
///   tolerance is met (a wandering iterate is abandoned, and continuation
///   takes shorter steps),
/// - for real $\eta$, the gap $g = c^{2n} h$ is positive at every node,
/// - the [`spectral_tail`](ThinLayerSolution::spectral_tail) of the result,
///   and of every continuation step, is below
///   [`max_spectral_tail`](SolverParams::max_spectral_tail).
///
/// The solution returned is thus the one connected to $p_0$ along the path.
/// Close to the imaginary axis the solution loses smoothness in $\theta$
/// as $|\eta|$ approaches about $0.28$ (the Taylor series in $\eta$ has
/// square-root branch points at $\pm 0.299\,i$); there the solve fails
/// with [`SolveError::Underresolved`] or
/// [`SolveError::ContinuationStalled`] rather than return a number.
pub fn solve<T: Softness>(
    softness: T,
    params: &SolverParams,
) -> Result<ThinLayerSolution<T>, SolveError> {
    solve_impl(softness, params, None)
}

/// As [`solve`], but Newton starts from `start` (a solution at any softness, on any grid
/// and map: its pressure is interpolated onto this grid), and continuation, if needed,
/// runs from `start.softness` to `softness` in a straight line.
pub fn solve_from<T: Softness>(
    softness: T,
    params: &SolverParams,
    start: &ThinLayerSolution<T>,
) -> Result<ThinLayerSolution<T>, SolveError> {
    solve_impl(softness, params, Some(start))
}

fn solve_impl<T: Softness>(
    softness: T,
    params: &SolverParams,
    start: Option<&ThinLayerSolution<T>>,
) -> Result<ThinLayerSolution<T>, SolveError> {
    validate(params)?;
    let sc = softness.to_complex();
    if !(sc.re.is_finite() && sc.im.is_finite()) {
        return Err(SolveError::InvalidParameter {
            name: "softness",
            reason: format!("must be finite, got {sc}"),
        });
    }
    if let Some(s) = start {
        if s.rigid_gap != params.rigid_gap {
            return Err(SolveError::InvalidParameter {
                name: "start",
                reason: "the starting solution has a different rigid gap".into(),
            });
        }
    }
    let grid = PeriodicGrid::new(params.nodes);
    let problem = Problem::new(&grid, params.mapping, params.rigid_gap)
        .with_rotation(params.rotation)
        .with_max_tail(params.max_spectral_tail);
    let newton_params = params.newton();
    let initial = match start {
        None => vec![T::from_real(0.0); params.nodes],
        Some(s) => problem.interpolate(s),
    };
    let underresolved = |spectral_tail| SolveError::Underresolved {
        softness: sc,
        nodes: params.nodes,
        spectral_tail,
    };

    // From the rigid solution at large real softness the rigid gap
    // g0 + eta c^2 p0 already changes sign and Newton only wanders (~20 iterations
    // to fail), so go straight to continuation unless that is disabled.
    let mut iterations = 0;
    if params.max_continuation_steps == 0 || problem.is_physical(softness, &initial) {
        match newton(&problem, softness, initial.clone(), &newton_params) {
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
                    iterations: fail.iteration,
                })
            }
            Err(fail) => iterations = fail.iteration,
        }
    }
    let path = match start {
        None => Path::cold(softness),
        Some(s) => Path::Segment {
            from: s.softness,
            to: softness,
        },
    };
    let c = continuation(
        &problem,
        &|tau| path.at(tau),
        initial,
        &newton_params,
        &params.continuation(),
    )
    .map_err(|e| match e {
        ContinuationError::Stalled {
            target,
            reached,
            steps,
            ref last,
        } => SolveError::ContinuationStalled {
            target: target.to_complex(),
            reached: reached.to_complex(),
            steps,
            residual: last.as_ref().map_or(f64::NAN, |f| f.residual),
        },
        ContinuationError::Refused { error, .. } => error,
    })?;
    // Every point of the path was checked to be resolved (`check_step`).
    let tail = problem.spectral_tail(&c.z);
    Ok(problem.solution(
        softness,
        &c.z,
        c.residual,
        iterations + c.iterations,
        c.steps,
        tail,
    ))
}

/// $dL/d\eta$ and $dC/d\eta$ at a solution (on its own grid and map), by implicit
/// differentiation: one Jacobian factorisation at the solution.
pub fn sensitivity<T: Softness>(
    solution: &ThinLayerSolution<T>,
) -> Result<Sensitivity<T>, SolveError> {
    let grid = PeriodicGrid::new(solution.nodes());
    let problem =
        Problem::new(&grid, solution.mapping, solution.rigid_gap).with_rotation(solution.rotation);
    let z = problem.unknowns(solution);
    let eta = solution.softness;
    let singular = || SolveError::Singular {
        softness: eta.to_complex(),
    };
    let lu = problem.jacobian_matrix(eta, &z).partial_piv_lu();
    let dz = problem::tangent(&lu, &problem.eta_derivative(eta, &z)).ok_or_else(singular)?;
    let dl = problem.lift_derivative(eta, &z, &dz);
    if !dl.modulus().is_finite() {
        return Err(singular());
    }
    Ok(Sensitivity {
        lift: dl,
        load_constant: dz[0],
    })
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
    let fine = solve_from(softness, &fine_params, &coarse)?;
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
    let m = params.mapping;
    if !(m.scale.is_finite() && m.scale > 0.0 && m.shift.is_finite()) {
        return Err(SolveError::InvalidParameter {
            name: "mapping",
            reason: format!(
                "scale must be positive and finite and shift finite, got scale {} shift {}",
                m.scale, m.shift
            ),
        });
    }
    RigidGap::degenerate(params.rigid_gap.exponent)?;
    if !params.rotation.is_finite() {
        return Err(SolveError::InvalidParameter {
            name: "rotation",
            reason: format!("ω must be finite, got {}", params.rotation),
        });
    }
    Ok(())
}

/// A continuation path $\eta(\tau)$, $\tau \in [0, 1]$.
enum Path<T> {
    /// From 0: $|\eta|$ linear up to 1, then geometric. `unit` is $\eta/|\eta|$ and `span`
    /// the parameter length $u_{\max}$ of $\phi(u)$.
    Cold { unit: T, span: f64 },
    /// The segment between two softnesses.
    Segment { from: T, to: T },
}

impl<T: Softness> Path<T> {
    fn cold(eta: T) -> Self {
        let r = eta.modulus();
        if r == 0.0 {
            return Path::Segment { from: eta, to: eta };
        }
        let span = if r <= 1.0 { r } else { 1.0 + r.ln() };
        Path::Cold {
            unit: eta * (1.0 / r),
            span,
        }
    }
    /// $\eta(\tau)$ and $d\eta/d\tau$.
    fn at(&self, tau: f64) -> (T, T) {
        match *self {
            Path::Cold { unit, span } => {
                let u = tau * span;
                if u <= 1.0 {
                    (unit * u, unit * span)
                } else {
                    let e = (u - 1.0).exp();
                    (unit * e, unit * (e * span))
                }
            }
            Path::Segment { from, to } => (from + (to - from) * tau, to - from),
        }
    }
}

/// The Winkler layer as a discretised problem: grid-, map- and gap-dependent,
/// softness-independent data.
pub(crate) struct Problem<'a> {
    grid: &'a PeriodicGrid,
    mapping: Mapping,
    gap: RigidGap,
    c0: f64,
    /// $c^{2n}$.
    c2n: Vec<f64>,
    /// $c^{6n-2}$ (weight of $K$ and of $C$ in $f$).
    wf: Vec<f64>,
    /// $c^{4n-2}$.
    wg: Vec<f64>,
    /// $g_0 = c^{2n} + X^{2n}$.
    g0: Vec<f64>,
    /// $p_0(\theta_j)$ (times the entrainment $1 + \omega$).
    p0: Vec<f64>,
    /// $X_j = b c_j + a s_j$ ($x_j = X_j/c_j$).
    xc: Vec<f64>,
    /// $\omega$.
    rotation: f64,
    /// $1 + \omega$: the rigid solution is $(1+\omega)(p_0, C_0)$.
    entrainment: f64,
    /// $a^2 s c^{6n-3} \cdot \pi/N$: lift weight of $K$.
    lift_w: Vec<f64>,
    /// $\tfrac a2 X^2 c^{6n-4} \cdot \pi/N$: torque weight of $K$.
    torque_w: Vec<f64>,
    /// $e^{-2\pi i m/N}$, $m = 0..N$.
    twiddle: Vec<c64>,
    /// Largest spectral tail accepted at a continuation point.
    max_tail: f64,
}

impl<'a> Problem<'a> {
    pub(crate) fn new(grid: &'a PeriodicGrid, mapping: Mapping, gap: RigidGap) -> Self {
        let n = grid.len();
        let e = gap.exponent as i32;
        let (a, b) = (mapping.scale, mapping.shift);
        let w = grid.weight();
        let alpha = gap.rigid_pressure_amplitude();
        let mut c2n = Vec::with_capacity(n);
        let mut wf = Vec::with_capacity(n);
        let mut wg = Vec::with_capacity(n);
        let mut g0 = Vec::with_capacity(n);
        let mut p0 = Vec::with_capacity(n);
        let mut lift_w = Vec::with_capacity(n);
        let mut torque_w = Vec::with_capacity(n);
        let mut xs = Vec::with_capacity(n);
        for i in 0..n {
            let (s, c) = (grid.sin()[i], grid.cos()[i]);
            // b c vanishes exactly for b = 0, keeping the symmetric map mirror-exact.
            let xc = if b == 0.0 { a * s } else { b * c + a * s };
            let cc = c.powi(2 * e);
            let gg = cc + xc.powi(2 * e);
            c2n.push(cc);
            wf.push(c.powi(6 * e - 2));
            wg.push(c.powi(4 * e - 2));
            g0.push(gg);
            p0.push(alpha * xc * c.powi(4 * e - 1) / (gg * gg));
            xs.push(xc);
            lift_w.push(a * a * s * c.powi(6 * e - 3) * w);
            torque_w.push(0.5 * a * xc * xc * c.powi(6 * e - 4) * w);
        }
        let twiddle = (0..n)
            .map(|m| c64::from_polar(1.0, -2.0 * std::f64::consts::PI * m as f64 / n as f64))
            .collect();
        Problem {
            grid,
            mapping,
            gap,
            c0: gap.rigid_load_constant(),
            c2n,
            wf,
            wg,
            g0,
            p0,
            xc: xs,
            rotation: 0.0,
            entrainment: 1.0,
            lift_w,
            torque_w,
            twiddle,
            max_tail: f64::INFINITY,
        }
    }

    /// The problem with both surface speeds: the body rotates at $\omega$, the entrainment
    /// $1 + \omega$ multiplies the Couette term ($h^3 p' = C - 6(1+\omega)h$) and so the rigid
    /// solution the unknowns deviate from.
    pub(crate) fn with_rotation(mut self, omega: f64) -> Self {
        let e = 1.0 + omega;
        let rescale = e / self.entrainment;
        if rescale.is_finite() {
            self.p0.iter_mut().for_each(|v| *v *= rescale);
        } else {
            // From e = 0 back: rebuild the rigid pressure at unit entrainment first.
            let fresh = Problem::new(self.grid, self.mapping, self.gap);
            self.p0 = fresh.p0.iter().map(|v| v * e).collect();
        }
        self.c0 = e * self.gap.rigid_load_constant();
        self.rotation = omega;
        self.entrainment = e;
        self
    }
    fn with_max_tail(mut self, max_tail: f64) -> Self {
        self.max_tail = max_tail;
        self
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

    /// $\delta C = C - (1+\omega)C_0$ from solvability, $C = 6(1+\omega)J_2/J_3$ with
    /// $J_m = \int h^{-m}dx$, each shift $J_m - J_{m,0}$ integrated with its $O(\eta)$ odd part
    /// (zero exactly) dropped, as for $I$:
    /// $J_2 - J_{2,0} = -\int [2\eta q/h_0^3 - \eta^2p^2(2h+h_0)/(h^2h_0^3)]\,dx$,
    /// $J_3 - J_{3,0} = -\int [3\eta q/h_0^4 - \eta^2p^2(6h_0^2 + 8h_0 d + 3d^2)/(h^3h_0^4)]\,dx$,
    /// $d = \eta p$: $O(\eta^2)$ term by term, so $\delta C$ keeps its relative accuracy as
    /// $\eta \to 0$ (it differs from the collocation's $C$ by the discretisation error only).
    fn accurate_load_shift<T: Softness>(&self, eta: T, z: &[T]) -> T {
        let n2 = 2 * self.gap.exponent as i32;
        let zero = T::from_real(0.0);
        let (mut dj2, mut dj3) = (zero, zero);
        for i in 0..self.n() {
            let c = self.grid.cos()[i];
            let (c2n, g0) = (self.c2n[i], self.g0[i]);
            let p = self.pressure(z, i);
            let q = if i == 0 { zero } else { z[i] };
            let g = self.gap_at(eta, p, i);
            let ig = T::from_real(1.0) / g;
            let ig0 = 1.0 / g0;
            let d = eta * p;
            let (w6, w8, w10) = (c.powi(3 * n2 - 2), c.powi(4 * n2 - 2), c.powi(5 * n2 - 2));
            dj2 += eta * q * (2.0 * w6 * ig0 * ig0 * ig0)
                - d * d * (g * 2.0 + g0) * ig * ig * (w8 * ig0 * ig0 * ig0);
            dj3 += eta * q * (3.0 * w8 * ig0.powi(4))
                - d * d
                    * (d * (8.0 * g0 * c2n) + d * d * (3.0 * c2n * c2n) + 6.0 * g0 * g0)
                    * ig
                    * ig
                    * ig
                    * (w10 * ig0.powi(4));
        }
        let scale = -self.mapping.scale * self.grid.weight();
        let (dj2, dj3) = (dj2 * scale, dj3 * scale);
        let (j2, j3) = self.gap.rigid_gap_moments();
        // δC = 6e (ΔJ2 J3 − J2 ΔJ3) / (J3 (J3 + ΔJ3)).
        (dj2 * j3 - dj3 * j2) * (6.0 * self.entrainment) / ((dj3 + j3) * j3)
    }

    /// The unknowns of a solution on this grid (same map and gap).
    pub(crate) fn unknowns<T: Softness>(&self, s: &ThinLayerSolution<T>) -> Vec<T> {
        let mut z: Vec<T> = (0..self.n())
            .map(|i| s.pressure[i] - T::from_real(self.p0[i]))
            .collect();
        z[0] = s.load_constant_shift;
        z
    }

    /// Initial unknowns from a solution on another grid or map.
    ///
    /// The deviation $q = p - p_0$ is interpolated, not $p$: $q = O(\eta)$, and
    /// interpolating $p = O(1)$ and subtracting $p_0$ would leave an absolute error
    /// $\sim 10^{-16}$ in $q$ that Newton (its residual already below tolerance) never
    /// removes to relative accuracy: at $\eta = 10^{-60}$ that made the lift $-2\times10^{-59}$.
    fn interpolate<T: Softness>(&self, s: &ThinLayerSolution<T>) -> Vec<T> {
        let same_grid = s.mapping == self.mapping && s.nodes() == self.n();
        let deviation = if same_grid {
            Vec::new()
        } else {
            // q at the source nodes (p_0 of the source map); q vanishes at x = ±∞.
            let src = PeriodicGrid::new(s.nodes());
            let source = Problem::new(&src, s.mapping, s.rigid_gap).with_rotation(s.rotation);
            (0..s.nodes())
                .map(|j| {
                    if j == 0 {
                        T::from_real(0.0)
                    } else {
                        s.pressure[j] - T::from_real(source.p0[j])
                    }
                })
                .collect()
        };
        let mut z: Vec<T> = (0..self.n())
            .map(|i| {
                if i == 0 {
                    return T::from_real(0.0);
                }
                if same_grid {
                    return s.pressure[i] - T::from_real(self.p0[i]);
                }
                let x = self.mapping.x(self.grid.theta()[i]);
                trigonometric_interpolant(&s.theta, &deviation, s.mapping.theta(x))
            })
            .collect();
        z[0] = s.load_constant_shift;
        z
    }

    /// $g$, $1/g$ at node `i`.
    #[inline]
    fn gap_at<T: Softness>(&self, eta: T, p: T, i: usize) -> T {
        eta * p * self.c2n[i] + self.g0[i]
    }

    /// $K_i$ (see module docs) at every node.
    fn kernel<T: Softness>(&self, eta: T, z: &[T]) -> Vec<T> {
        let delta_c = z[0];
        (0..self.n())
            .map(|i| {
                let g0 = self.g0[i];
                let p = self.pressure(z, i);
                let g = self.gap_at(eta, p, i);
                let ig = T::from_real(1.0) / g;
                let ig2 = ig * ig;
                let ig3 = ig2 * ig;
                let ig0 = 1.0 / g0;
                let ig02 = ig0 * ig0;
                let sum3 = g * g + g * g0 + g0 * g0;
                delta_c * ig3
                    - eta
                        * p
                        * (sum3 * ig3 * (self.c0 * self.c2n[i] * ig02 * ig0)
                            - (g + g0) * ig2 * (6.0 * self.entrainment * ig02))
            })
            .collect()
    }

    /// Collocation residual $R = D q - a c^{6n-2} K$.
    fn collocation_residual<T: Softness>(&self, eta: T, z: &[T]) -> Vec<T> {
        let n = self.n();
        let k = self.kernel(eta, z);
        let a = self.mapping.scale;
        let mut r = Vec::with_capacity(n);
        for (i, &ki) in k.iter().enumerate() {
            let mut dq = T::from_real(0.0);
            // z[0] is delta C, not q_0 (which is pinned to 0).
            for (&zj, &d) in z.iter().zip(self.grid.diff_row(i)).skip(1) {
                dq += zj * d;
            }
            r.push(dq - ki * (a * self.wf[i]));
        }
        r
    }

    /// $\partial f/\partial p$, $\partial f/\partial C$, $\partial f/\partial \eta$ at each node.
    fn partials<T: Softness>(&self, eta: T, z: &[T]) -> (Vec<T>, Vec<T>, Vec<T>) {
        let n = self.n();
        let a = self.mapping.scale;
        let load = z[0] + self.c0;
        let mut dfdp = Vec::with_capacity(n);
        let mut dfdc = Vec::with_capacity(n);
        let mut dfde = Vec::with_capacity(n);
        for i in 0..n {
            let p = self.pressure(z, i);
            let g = self.gap_at(eta, p, i);
            let ig = T::from_real(1.0) / g;
            let ig3 = ig * ig * ig;
            // df/dg = a (12 c^{4n-2}/g^3 - 3 C c^{6n-2}/g^4); dg/dp = eta c^{2n}, dg/deta = c^{2n} p.
            let dfdg = (ig3 * (12.0 * self.entrainment * self.wg[i])
                - load * ig3 * ig * (3.0 * self.wf[i]))
                * a;
            dfdc.push(ig3 * (a * self.wf[i]));
            dfdp.push(dfdg * eta * self.c2n[i]);
            dfde.push(dfdg * p * self.c2n[i]);
        }
        (dfdp, dfdc, dfde)
    }

    /// The analytic Jacobian of the residual with respect to `z`.
    fn jacobian_matrix<T: Softness>(&self, eta: T, z: &[T]) -> Mat<T> {
        let n = self.n();
        let (dfdp, dfdc, _) = self.partials(eta, z);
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

    /// $\partial R/\partial\eta = -\partial f/\partial\eta$ ($R = D q - (f - f_0)$).
    fn eta_derivative<T: Softness>(&self, eta: T, z: &[T]) -> Vec<T> {
        let (_, _, dfde) = self.partials(eta, z);
        dfde.into_iter().map(|v| -v).collect()
    }

    /// $dL/d\eta$ from the tangent $dz/d\eta$.
    fn lift_derivative<T: Softness>(&self, eta: T, z: &[T], dz: &[T]) -> T {
        let n = self.n();
        let (dfdp, dfdc, dfde) = self.partials(eta, z);
        // L = -a sum_i w tan(theta_i) (f_i - f0_i); every df carries c^{4n-2}, so the
        // division by c is harmless (node 0, c = 0, contributes nothing).
        let a = self.mapping.scale;
        let w = self.grid.weight();
        let mut dl = T::from_real(0.0);
        for i in 1..n {
            let df = dfde[i] + dfdp[i] * dz[i] + dfdc[i] * dz[0];
            let t = self.grid.sin()[i] / self.grid.cos()[i];
            dl -= df * (a * w * t);
        }
        dl
    }

    /// For real softness the physical gap $h = g/c^{2n}$ is positive; a discrete
    /// solution with $g \le 0$ at a node has jumped across the singularity
    /// $h = 0$ of the continuous problem between nodes.
    fn is_physical<T: Softness>(&self, eta: T, z: &[T]) -> bool {
        let eta = eta.to_complex();
        if eta.im != 0.0 {
            return true;
        }
        (0..self.n()).all(|i| {
            let p = self.pressure(z, i).to_complex().re;
            self.g0[i] + eta.re * self.c2n[i] * p > 0.0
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
        let mut lift = T::from_real(0.0);
        let mut lift_magnitude = 0.0;
        let mut torque_shift = T::from_real(0.0);
        for (i, &ki) in k.iter().enumerate() {
            lift_magnitude += (ki * self.lift_w[i]).modulus();
            lift -= ki * self.lift_w[i];
            torque_shift -= ki * self.torque_w[i];
        }
        let pressure = (0..self.n()).map(|i| self.pressure(z, i)).collect();
        // -0 + 0 = +0: a rigid solution's lift prints as 0, not -0.
        let lift = lift + T::from_real(0.0);
        let loads = self.loads(eta, z, &k);
        ThinLayerSolution {
            softness: eta,
            lift,
            load_constant: z[0] + self.c0,
            load_constant_shift: z[0],
            torque: torque_shift + self.gap.rigid_torque() * self.entrainment,
            torque_shift,
            lift_magnitude,
            residual,
            iterations,
            continuation_steps,
            spectral_tail,
            theta: self.grid.theta().to_vec(),
            pressure,
            mapping: self.mapping,
            rigid_gap: self.gap,
            rotation: self.rotation,
            loads,
        }
    }

    /// The loads of the solution `z` with kernel values `k` (see [`Loads`]). In
    /// $\theta$ ($dx = a\,d\theta/c^2$, $h = g/c^{2n}$) every integrand is smooth and periodic:
    /// - $I - I_0 = \int(1/h - 1/h_0)\,dx$ with $1/h - 1/h_0 = -\eta p/(h h_0)$ and
    ///   $p = (1+\omega)p_0 + q$: the part $-(1+\omega)\eta p_0/h_0^2$ is odd in $x$ and
    ///   integrates to zero exactly, so it is dropped; what is left,
    ///   $-\eta q/(h h_0) + (1+\omega)\eta^2 p_0 p/(h_0^2 h)$, is $O(\eta^2)$ term by term (no
    ///   cancellation: full relative accuracy as $\eta \to 0$);
    /// - $F - (1+\omega)F_0 = \int h_0' q\,dx = -\int x^{2n} q'\,dx = -a\int X^{2n} c^{4n-2} K\,d\theta$;
    /// - $T - T_0 = \int (\tau - \tau_0)\,dx$ from the shear itself, with
    ///   $h p' = (C - 6(1+\omega)h)/h^2$:
    ///   $\tau - \tau_0 = \delta C/(2h^2) + \eta p\,\varphi(h)$ … written with
    ///   $g - g_0 = \eta c^{2n} p$ so that the odd $O(\eta)$ part (again zero) is dropped and the
    ///   rest is $O(\eta^2)$ term by term;
    /// - $A = \eta\int p\,(dp/d\theta)\,d\theta$ with $dp/d\theta = f_0 + a c^{6n-2}K$.
    ///
    /// The torque's $\delta C = C - (1+\omega)C_0$ is not the Newton unknown (whose absolute
    /// rounding $\sim\varepsilon\eta$, beneath $O(\eta)$ odd terms, would cap the torque's relative
    /// accuracy at $\sim 30\varepsilon/\eta$: measured $6\times10^{-45}$ for $T_2\eta^2 = 5\times10^{-61}$ at
    /// $\eta = 10^{-30}$) but [`Self::accurate_load_shift`].
    fn loads<T: Softness>(&self, eta: T, z: &[T], k: &[T]) -> Loads<T> {
        let n2 = 2 * self.gap.exponent as i32;
        let a = self.mapping.scale;
        let w = self.grid.weight();
        let e = self.entrainment;
        let omega = self.rotation;
        let zero = T::from_real(0.0);
        let delta_c = self.accurate_load_shift(eta, z);
        let (mut di, mut df, mut dt, mut asym) = (zero, zero, zero, zero);
        for (i, &ki) in k.iter().enumerate() {
            let (c2n, g0, wg, wf) = (self.c2n[i], self.g0[i], self.wg[i], self.wf[i]);
            let p = self.pressure(z, i);
            let q = if i == 0 { zero } else { z[i] };
            let p0 = self.p0[i];
            let g = self.gap_at(eta, p, i);
            let ig = T::from_real(1.0) / g;
            let ig0 = 1.0 / g0;
            // I: -η q c^{4n-2}/(g g0) + η² p0 p c^{6n-2}/(g0² g).
            di += (eta * q * (-wg * ig0) + eta * eta * p * (p0 * wf * ig0 * ig0)) * ig;
            // F: -X^{2n} c^{4n-2} K.
            df -= ki * (self.xc[i].powi(n2) * wg);
            // τ - τ0 = c^{4n-2} [δC/(2g²) + η q φ(g0) - η² c^{2n} p² ψ(g)],
            // φ(g0) = (2 + 4ω)/g0² - e C0 c^{2n}/g0³,
            // ψ(g) = (2 + 4ω)/(g g0²) - ½ e C0 c^{2n} (2g + g0)/(g² g0³).
            let couette = 2.0 + 4.0 * omega;
            let phi0 = couette * ig0 * ig0 - self.c0 * c2n * ig0 * ig0 * ig0;
            let psi = ig * (couette * ig0 * ig0)
                - (g * 2.0 + g0) * ig * ig * (0.5 * self.c0 * c2n * ig0 * ig0 * ig0);
            dt += (delta_c * ig * ig * 0.5 + eta * q * phi0 - eta * eta * p * p * psi * c2n) * wg;
            // A: η p dp/dθ, dp/dθ = f0 + a c^{6n-2} K.
            let f0 = a * (self.c0 * wf - 6.0 * e * wg * g0) * ig0 * ig0 * ig0;
            asym += eta * p * (ki * (a * wf) + f0);
        }
        let inverse_gap_shift = di * (a * w);
        let form_shift = df * (a * w);
        let axial_torque_shift = dt * (a * w);
        let asymmetry = asym * w;
        let (i0, f0) = (self.gap.rigid_inverse_gap(), self.gap.rigid_form());
        let t0 = rigid_torque_at(i0, f0, omega);
        let d0 = -e * f0 - t0;
        let drag_shift = -form_shift - axial_torque_shift;
        // -0 + 0 = +0 (a rigid solution's shifts print as 0).
        Loads {
            inverse_gap: inverse_gap_shift + i0,
            inverse_gap_shift: inverse_gap_shift + 0.0,
            form: form_shift + e * f0,
            form_shift: form_shift + 0.0,
            asymmetry: asymmetry + 0.0,
            axial_torque: axial_torque_shift + t0,
            axial_torque_shift: axial_torque_shift + 0.0,
            drag: drag_shift + d0,
            drag_shift: drag_shift + 0.0,
        }
    }
}

/// The Winkler layer as the one nonlinear problem: analytic Jacobian and $\partial R/\partial\eta$,
/// positivity of the gap as the acceptance test, the spectral tail as the check of every
/// continuation point.
impl<T: Softness> DiscreteProblem<T> for Problem<'_> {
    type Error = SolveError;
    fn size(&self) -> usize {
        self.n()
    }
    fn residual(&self, eta: T, z: &[T]) -> Result<Vec<T>, SolveError> {
        Ok(self.collocation_residual(eta, z))
    }
    fn jacobian(&self, eta: T, z: &[T]) -> Result<Mat<T>, SolveError> {
        Ok(self.jacobian_matrix(eta, z))
    }
    fn parameter_derivative(&self, eta: T, z: &[T]) -> Option<Vec<T>> {
        Some(self.eta_derivative(eta, z))
    }
    fn accepts(&self, eta: T, z: &[T]) -> bool {
        self.is_physical(eta, z)
    }
    fn check_step(&self, eta: T, z: &[T]) -> Result<(), SolveError> {
        let spectral_tail = self.spectral_tail(z);
        if spectral_tail > self.max_tail {
            return Err(SolveError::Underresolved {
                softness: eta.to_complex(),
                nodes: self.n(),
                spectral_tail,
            });
        }
        Ok(())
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
        let pb = Problem::new(&grid, Mapping::default(), RigidGap::PARABOLIC);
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
        let pb = Problem::new(&grid, Mapping::default(), RigidGap::PARABOLIC);
        let eta = c64::new(0.7, 0.2);
        let z: Vec<c64> = (0..11)
            .map(|j| c64::new(0.2 * (j as f64 * 0.7).sin(), 0.1 * (j as f64).cos()))
            .collect();
        let jac = pb.jacobian_matrix(eta, &z);
        let h = 1e-6;
        for j in 0..11 {
            let mut zp = z.clone();
            let mut zm = z.clone();
            zp[j] += h;
            zm[j] -= h;
            let rp = pb.collocation_residual(eta, &zp);
            let rm = pb.collocation_residual(eta, &zm);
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
