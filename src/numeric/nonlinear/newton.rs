//! The one Newton iteration for a [`DiscreteProblem`].
//!
//! $z \leftarrow z - \lambda J^{-1} R$ with damping $\lambda$ (1: full steps), until
//! $\|R\|_\infty$ is at most the tolerance. Two safeguards, both optional:
//! - a required contraction $\|R_{k+1}\| \le \rho\|R_k\|$ before the tolerance is met: started
//!   inside the basin of the continued solution Newton contracts at every step, and a growing
//!   residual means the iterate is wandering and may settle on a spurious discrete branch (seen
//!   for the Winkler layer at $\eta = 2$ with $N \le 65$), so the caller should take a shorter
//!   continuation step instead;
//! - one chord step past the tolerance with the last factorisation (polishing): it keeps the
//!   relative accuracy of solutions whose residual is already tiny after one step (at softness
//!   $10^{-30}$ the residual is $O(\eta^2)$ after one step), at the cost of one solve.

use faer::linalg::solvers::PartialPivLu;
use faer::prelude::Solve;
use faer::Mat;
use serde::Serialize;

use super::problem::{max_norm, DiscreteProblem, Softness};

/// Controls of [`newton`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NewtonParams {
    /// Stop once the max-norm of the residual is at most this (absolute).
    pub tolerance: f64,
    /// Newton steps allowed (the polishing step is not counted against it).
    pub max_iterations: usize,
    /// Step fraction $\lambda \in (0, 1]$.
    pub damping: f64,
    /// `Some(ρ)`: fail once a step shrinks the residual by less than the factor ρ (before the
    /// tolerance is met); `None`: iterate up to `max_iterations` whatever the residual does.
    pub contraction: Option<f64>,
    /// Take one chord step past the tolerance (module docs).
    pub polish: bool,
}

impl Default for NewtonParams {
    fn default() -> Self {
        NewtonParams {
            tolerance: 1e-12,
            max_iterations: 25,
            damping: 1.0,
            contraction: Some(0.5),
            polish: true,
        }
    }
}

/// A converged iterate.
pub struct Converged<T: Softness> {
    pub z: Vec<T>,
    /// $\|R\|_\infty$ at `z`.
    pub residual: f64,
    /// Linear solves (Newton steps and the polishing step).
    pub iterations: usize,
    /// The last Jacobian factorisation (at the iterate before the last step; `None` when `z`
    /// was already a solution). Good enough for a tangent predictor.
    pub lu: Option<PartialPivLu<T>>,
}

/// Why the iteration stopped without a solution.
#[derive(Debug, Clone, PartialEq)]
pub enum NewtonStop<E> {
    /// The residual is NaN or infinite.
    NotFinite,
    /// A step shrank the residual by less than the required contraction.
    NotContracting,
    /// `max_iterations` steps did not reach the tolerance.
    IterationLimit,
    /// The converged iterate was refused by [`DiscreteProblem::accepts`].
    Rejected,
    /// The problem could not evaluate its residual or Jacobian.
    Problem(E),
}

/// Where Newton failed: after `iteration` steps, at residual `residual`.
#[derive(Debug, Clone, PartialEq)]
pub struct NewtonFailure<E> {
    pub iteration: usize,
    pub residual: f64,
    pub stop: NewtonStop<E>,
}

impl<E: std::fmt::Debug> std::fmt::Display for NewtonFailure<E> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let why = match &self.stop {
            NewtonStop::NotFinite => "the residual is not finite".to_string(),
            NewtonStop::NotContracting => "the residual stopped contracting".to_string(),
            NewtonStop::IterationLimit => "the iteration limit is reached".to_string(),
            NewtonStop::Rejected => "the converged iterate is not admissible".to_string(),
            NewtonStop::Problem(e) => format!("{e:?}"),
        };
        write!(
            f,
            "Newton failed at step {}: {why} (residual {:e})",
            self.iteration, self.residual
        )
    }
}

/// Newton's method for `problem` at `eta` from `z` (module docs).
pub fn newton<T: Softness, P: DiscreteProblem<T> + ?Sized>(
    problem: &P,
    eta: T,
    mut z: Vec<T>,
    params: &NewtonParams,
) -> Result<Converged<T>, NewtonFailure<P::Error>> {
    let n = problem.size();
    let mut iterations = 0;
    let fail = |iteration, residual, stop| NewtonFailure {
        iteration,
        residual,
        stop,
    };
    let mut r = problem
        .residual(eta, &z)
        .map_err(|e| fail(0, f64::NAN, NewtonStop::Problem(e)))?;
    let mut norm = max_norm(&r);
    let mut polished = false;
    let mut lu: Option<PartialPivLu<T>> = None;
    loop {
        if !norm.is_finite() {
            return Err(fail(iterations, norm, NewtonStop::NotFinite));
        }
        if norm <= params.tolerance {
            if polished || norm == 0.0 || !params.polish {
                if !problem.accepts(eta, &z) {
                    return Err(fail(iterations, norm, NewtonStop::Rejected));
                }
                return Ok(Converged {
                    z,
                    residual: norm,
                    iterations,
                    lu,
                });
            }
            // The chord step (its error is the product of two already tiny steps).
            polished = true;
        } else if iterations >= params.max_iterations {
            return Err(fail(iterations, norm, NewtonStop::IterationLimit));
        }
        let factors = match lu {
            Some(ref f) if polished => f,
            _ => {
                let j = problem
                    .jacobian(eta, &z)
                    .map_err(|e| fail(iterations, norm, NewtonStop::Problem(e)))?;
                lu.insert(j.partial_piv_lu())
            }
        };
        let mut step = Mat::from_fn(n, 1, |i, _| r[i]);
        factors.solve_in_place(&mut step);
        if params.damping == 1.0 {
            for (i, zi) in z.iter_mut().enumerate() {
                *zi -= step[(i, 0)];
            }
        } else {
            for (i, zi) in z.iter_mut().enumerate() {
                *zi -= step[(i, 0)] * params.damping;
            }
        }
        iterations += 1;
        let previous = norm;
        r = problem
            .residual(eta, &z)
            .map_err(|e| fail(iterations, f64::NAN, NewtonStop::Problem(e)))?;
        norm = max_norm(&r);
        if let Some(rho) = params.contraction {
            let contracted = norm <= rho * previous; // false for NaN
            if !polished && !contracted {
                return Err(fail(iterations, norm, NewtonStop::NotContracting));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::nonlinear::problem::tests::Circle;
    use crate::numeric::nonlinear::problem::DiscreteProblem;
    use faer::c64;

    /// $R(z) = z^3 - \eta$ over the complex numbers, Jacobian by differences.
    struct Cube;
    impl DiscreteProblem<c64> for Cube {
        type Error = ();
        fn size(&self) -> usize {
            1
        }
        fn residual(&self, eta: c64, z: &[c64]) -> Result<Vec<c64>, ()> {
            Ok(vec![z[0] * z[0] * z[0] - eta])
        }
    }

    #[test]
    fn converges_quadratically_to_a_known_root() {
        let p = NewtonParams::default();
        let s = newton(&Circle, 2.0, vec![1.3, 0.8], &p).unwrap();
        assert!((s.z[0] - 1.0).abs() < 1e-15 && (s.z[1] - 1.0).abs() < 1e-15);
        assert!(s.residual <= p.tolerance);
        // Quadratic convergence from a start 30 % off: a handful of steps (+ polish).
        assert!(s.iterations <= 7, "{}", s.iterations);
        let c = newton(&Cube, c64::new(0.0, 8.0), vec![c64::new(1.5, 1.0)], &p).unwrap();
        // The cube root of 8i nearest the start: 2 e^{iπ/6}.
        let root = c64::from_polar(2.0, std::f64::consts::PI / 6.0);
        assert!((c.z[0] - root).norm() < 1e-12, "{:?}", c.z[0]);
    }

    #[test]
    fn damping_slows_but_converges() {
        let full = newton(&Circle, 2.0, vec![1.3, 0.8], &NewtonParams::default()).unwrap();
        let half = NewtonParams {
            damping: 0.5,
            contraction: None,
            max_iterations: 200,
            ..NewtonParams::default()
        };
        let damped = newton(&Circle, 2.0, vec![1.3, 0.8], &half).unwrap();
        assert!((damped.z[0] - 1.0).abs() < 1e-12);
        assert!(damped.iterations > full.iterations);
    }

    #[test]
    fn failures_say_where() {
        let one = NewtonParams {
            max_iterations: 1,
            ..NewtonParams::default()
        };
        let f = newton(&Circle, 2.0, vec![1.3, 0.8], &one).err().unwrap();
        assert_eq!(
            (f.iteration, f.stop.clone()),
            (1, NewtonStop::IterationLimit)
        );
        assert!(f.residual > 1e-3);
        assert!(f.to_string().contains("at step 1"), "{f}");
        // No real root of z0² + z1² = −1: the residual cannot contract.
        let g = newton(&Circle, -1.0, vec![1.0, 1.0], &NewtonParams::default())
            .err()
            .unwrap();
        assert_eq!(g.stop, NewtonStop::NotContracting);
    }
}
