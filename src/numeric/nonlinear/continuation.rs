//! The one continuation in the parameter $\eta$ for a [`DiscreteProblem`].
//!
//! The path $\eta(\tau)$, $\tau \in [0, 1]$, runs from a solved point to the target. Each step
//! predicts $z(\tau + \Delta\tau)$ — by the tangent $\dot z = -J^{-1}\partial_\eta R\;d\eta/d\tau$
//! when the problem supplies $\partial_\eta R$, else by the secant through the last two points
//! (the first step starts from the last point) — and corrects with [`newton`]. A failed
//! correction halves $\Delta\tau$; a step that converged in few iterations doubles it (up to
//! [`ContinuationParams::max_step`]). The path stalls, with the last $\eta$ reached, when the step
//! falls below [`ContinuationParams::min_step`] or the attempts run out.

use faer::linalg::solvers::PartialPivLu;
use serde::Serialize;

use super::newton::{newton, NewtonFailure, NewtonParams, NewtonStop};
use super::problem::{tangent, DiscreteProblem, Softness};

/// Controls of [`continuation`]; steps are in the path parameter $\tau \in [0, 1]$.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContinuationParams {
    /// The first step.
    pub initial_step: f64,
    /// No step longer than this.
    pub max_step: f64,
    /// The path stalls when a halved step falls below this.
    pub min_step: f64,
    /// Attempted steps allowed (successful or not).
    pub max_steps: usize,
    /// A step converged in at most this many Newton iterations doubles the next one.
    pub fast_iterations: usize,
}

impl Default for ContinuationParams {
    fn default() -> Self {
        ContinuationParams {
            initial_step: 0.25,
            max_step: f64::INFINITY,
            min_step: 1.0 / 4096.0,
            max_steps: 200,
            fast_iterations: 4,
        }
    }
}

/// The end of a path.
pub struct Continued<T: Softness> {
    pub z: Vec<T>,
    /// Newton residual at `z`.
    pub residual: f64,
    /// Linear solves over all attempts (successful or not).
    pub iterations: usize,
    /// Successful steps.
    pub steps: usize,
}

/// Where a continuation failed.
#[derive(Debug, Clone, PartialEq)]
pub enum ContinuationError<T, E> {
    /// The step shrank below the minimum, or the attempts ran out, at `reached` (the last
    /// $\eta$ of the path with a converged solution) on the way to `target`; `last` is the last
    /// failed Newton correction.
    Stalled {
        target: T,
        reached: T,
        steps: usize,
        last: Option<NewtonFailure<E>>,
    },
    /// [`DiscreteProblem::check_step`] refused the converged point at `at`.
    Refused { at: T, error: E },
}

impl<T, E> ContinuationError<T, E> {
    /// The residual of the last failed correction (NaN if none failed).
    pub fn residual(&self) -> f64 {
        match self {
            ContinuationError::Stalled { last, .. } => {
                last.as_ref().map_or(f64::NAN, |f| f.residual)
            }
            ContinuationError::Refused { .. } => f64::NAN,
        }
    }
    /// The problem's own error behind the last failed correction, if that was the cause.
    pub fn problem_error(&self) -> Option<&E> {
        match self {
            ContinuationError::Stalled {
                last:
                    Some(NewtonFailure {
                        stop: NewtonStop::Problem(e),
                        ..
                    }),
                ..
            } => Some(e),
            ContinuationError::Refused { error, .. } => Some(error),
            _ => None,
        }
    }
}

/// The tangent $dz/d\tau$ at a solution, if the problem supplies $\partial_\eta R$ and
/// the Jacobian is regular there.
fn slope<T: Softness, P: DiscreteProblem<T> + ?Sized>(
    problem: &P,
    eta: T,
    deta: T,
    z: &[T],
    lu: Option<PartialPivLu<T>>,
) -> Option<Vec<T>> {
    let dr = problem.parameter_derivative(eta, z)?;
    let lu = match lu {
        Some(f) => f,
        None => problem.jacobian(eta, z).ok()?.partial_piv_lu(),
    };
    tangent(&lu, &dr).map(|dz| dz.into_iter().map(|v| v * deta).collect())
}

/// Continue along `path` ($\tau \mapsto (\eta(\tau), d\eta/d\tau)$) from $\tau = 0$, where
/// `start` solves the problem, to $\tau = 1$ (module docs).
pub fn continuation<T: Softness, P: DiscreteProblem<T> + ?Sized>(
    problem: &P,
    path: &dyn Fn(f64) -> (T, T),
    start: Vec<T>,
    newton_params: &NewtonParams,
    params: &ContinuationParams,
) -> Result<Continued<T>, ContinuationError<T, P::Error>> {
    let target = path(1.0).0;
    let mut t = 0.0f64;
    let mut z = start;
    let mut dt = params.initial_step.min(params.max_step);
    let mut residual = 0.0;
    let mut iterations = 0usize;
    let mut attempts = 0usize;
    let mut successes = 0usize;
    let mut last_fail = None;
    let (eta0, deta0) = path(0.0);
    let mut slope_now = slope(problem, eta0, deta0, &z, None);
    // The previous point, for a secant predictor.
    let mut previous: Option<(f64, Vec<T>)> = None;
    while t < 1.0 {
        if attempts >= params.max_steps || dt < params.min_step {
            return Err(ContinuationError::Stalled {
                target,
                reached: path(t).0,
                steps: successes,
                last: last_fail,
            });
        }
        attempts += 1;
        let t_new = (t + dt).min(1.0);
        let guess: Vec<T> = match (&slope_now, &previous) {
            (Some(s), _) => z
                .iter()
                .zip(s)
                .map(|(&a, &d)| a + d * (t_new - t))
                .collect(),
            (None, Some((t_prev, z_prev))) => {
                let w = (t_new - t) / (t - t_prev);
                z.iter()
                    .zip(z_prev)
                    .map(|(&a, &b)| a + (a - b) * w)
                    .collect()
            }
            (None, None) => z.clone(),
        };
        let (eta_new, deta) = path(t_new);
        match newton(problem, eta_new, guess, newton_params) {
            Ok(ok) => {
                iterations += ok.iterations;
                problem
                    .check_step(eta_new, &ok.z)
                    .map_err(|error| ContinuationError::Refused { at: eta_new, error })?;
                successes += 1;
                slope_now = slope(problem, eta_new, deta, &ok.z, ok.lu);
                let fast = ok.iterations <= params.fast_iterations;
                previous = Some((t, std::mem::replace(&mut z, ok.z)));
                t = t_new;
                residual = ok.residual;
                if fast {
                    dt = (2.0 * dt).min(params.max_step);
                }
            }
            Err(fail) => {
                iterations += fail.iteration;
                last_fail = Some(fail);
                dt *= 0.5;
            }
        }
    }
    Ok(Continued {
        z,
        residual,
        iterations,
        steps: successes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// $R(z) = z^3 + z - \eta$: one real root for every η, far from the start at large η.
    struct Cubic {
        exact_tangent: bool,
    }
    impl DiscreteProblem<f64> for Cubic {
        type Error = ();
        fn size(&self) -> usize {
            1
        }
        fn residual(&self, eta: f64, z: &[f64]) -> Result<Vec<f64>, ()> {
            Ok(vec![z[0].powi(3) + z[0] - eta])
        }
        fn parameter_derivative(&self, _eta: f64, _z: &[f64]) -> Option<Vec<f64>> {
            self.exact_tangent.then(|| vec![-1.0])
        }
    }

    #[test]
    fn tangent_and_secant_paths_reach_the_root() {
        // Newton from z = 0 at η = 1000 with a 0.5 contraction requirement fails at once;
        // continuation from the root z = 0 of η = 0 reaches z = 9.96667 (z³ + z = 1000).
        let newton_params = NewtonParams::default();
        assert!(newton(
            &Cubic {
                exact_tangent: true
            },
            1000.0,
            vec![0.0],
            &newton_params
        )
        .is_err());
        let path = |t: f64| (1000.0 * t, 1000.0);
        for exact_tangent in [true, false] {
            let c = continuation(
                &Cubic { exact_tangent },
                &path,
                vec![0.0],
                &newton_params,
                &ContinuationParams::default(),
            )
            .unwrap();
            let z = c.z[0];
            assert!((z.powi(3) + z - 1000.0).abs() < 1e-9, "{z}");
            assert!(c.steps >= 2);
        }
    }

    #[test]
    fn a_stall_says_where() {
        // No root beyond η = 0 for R = z² + η (real z): the path stalls at η = 0.
        struct Fold;
        impl DiscreteProblem<f64> for Fold {
            type Error = ();
            fn size(&self) -> usize {
                1
            }
            fn residual(&self, eta: f64, z: &[f64]) -> Result<Vec<f64>, ()> {
                Ok(vec![z[0] * z[0] + eta])
            }
        }
        let path = |t: f64| (-1.0 + 2.0 * t, 2.0);
        match continuation(
            &Fold,
            &path,
            vec![1.0],
            &NewtonParams::default(),
            &ContinuationParams::default(),
        ) {
            Err(ContinuationError::Stalled {
                reached, target, ..
            }) => {
                assert_eq!(target, 1.0);
                assert!((-0.01..=0.0).contains(&reached), "{reached}");
            }
            other => panic!("{:?}", other.err()),
        }
    }
}
