//! The one maximiser of a scalar output $Q(\eta)$ of a solution branch, used by the Winkler
//! layer and the soft slider alike.
//!
//! On one grid: Brent's method (inverse quadratic interpolation safeguarded by bisection) on
//! $dQ/d\eta = 0$, with $dQ/d\eta$ by implicit differentiation of the discrete equations
//! ([`sensitivity`](super::problem::sensitivity)), so the root is the discrete maximum to the
//! root-finder's tolerance — where a search on $Q$ itself (golden section) would stop at
//! $\sqrt{2\varepsilon_Q/|Q''|}$, since $Q$ is flat at its maximum. The curvature $Q''$ is a
//! central difference of $dQ/d\eta$.
//!
//! Over a ladder of grids ([`ladder_estimate`]): the finest grid's maximum with the refinement
//! ladder's error estimate (never below the root-finder's tolerance). These errors are
//! estimates, not bounds.

use serde::Serialize;

use super::ladder::ladder_estimate;
use crate::value::Estimate;

/// Controls of [`maximize`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MaximizerParams {
    /// Absolute tolerance on $\eta$ of the root of $dQ/d\eta$.
    pub tolerance: f64,
    /// Brent iterations allowed.
    pub max_iterations: usize,
    /// The curvature's central difference uses the step
    /// `curvature_step` $\cdot\max(\eta, 10^{-3})$ (error $\sim$ its square).
    pub curvature_step: f64,
}

impl Default for MaximizerParams {
    fn default() -> Self {
        MaximizerParams {
            tolerance: 1e-13,
            max_iterations: 100,
            curvature_step: 1e-3,
        }
    }
}

/// A root of $dQ/d\eta$ with the curvature there.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Stationary {
    /// $\eta$ with $dQ/d\eta = 0$ (to the tolerance).
    pub at: f64,
    /// $d^2Q/d\eta^2$ at `at`: negative at a maximum.
    pub curvature: f64,
    /// Evaluations of $dQ/d\eta$.
    pub evaluations: usize,
    /// Estimated error of `at`: the tolerance plus $2\sigma/|Q''|$, with $\sigma$ the largest
    /// deviation of the evaluations of $dQ/d\eta$ near the root (within the geometric mean of
    /// the tolerance and the bracket) from the line $Q''(\eta - \eta_*)$ — the noise of a derivative computed by differences
    /// (the soft slider's), rounding level for an exact one (the Winkler layer's).
    pub error: f64,
}

impl Stationary {
    /// A maximum strictly inside `[from, to]` (a bracket end, or $Q'' \ge 0$ or NaN, is not).
    pub fn is_interior_maximum(&self, from: f64, to: f64) -> bool {
        self.curvature < 0.0 && from < self.at && self.at < to
    }
}

/// Why no stationary point was found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MaximizerError<X> {
    /// $dQ/d\eta$ could not be evaluated (the solve failed).
    #[error("{0}")]
    Evaluation(X),
    /// $dQ/d\eta$ is not positive at the lower end and negative at the upper end.
    #[error("dQ/dη = {at_lower:e} at η = {lower} and {at_upper:e} at η = {upper} (need + then −)")]
    NotBracketed {
        lower: f64,
        at_lower: f64,
        upper: f64,
        at_upper: f64,
    },
    #[error("Brent's method did not converge in {0} steps")]
    NoConvergence(usize),
}

/// The maximum of $Q$ with $dQ/d\eta$ = `derivative`: the root of $dQ/d\eta$ in `[lo, hi]`,
/// widened to `[min, max]` if $dQ/d\eta$ does not change sign from + to − across
/// `[lo, hi]`, and the curvature there (module docs). The evaluations run in order (root
/// search, then $\eta + h$, then $\eta - h$), so a `derivative` may warm-start each solve from
/// the last.
pub fn maximize<X>(
    derivative: &mut dyn FnMut(f64) -> Result<f64, X>,
    (lo, hi): (f64, f64),
    (min, max): (f64, f64),
    params: &MaximizerParams,
) -> Result<Stationary, MaximizerError<X>> {
    let mut samples: Vec<(f64, f64)> = Vec::new();
    let mut f = |eta: f64| {
        let d = derivative(eta).map_err(MaximizerError::Evaluation)?;
        samples.push((eta, d));
        Ok(d)
    };
    let at = brent(&mut f, lo, hi, min, max, params)?;
    let h = params.curvature_step * at.max(1e-3);
    let curvature = (f(at + h)? - f(at - h)?) / (2.0 * h);
    // Near enough that Q‴(η − η*)²/2 is below the tolerance's level: the geometric mean of
    // the tolerance and the bracket.
    let near = (params.tolerance * (hi - lo).abs()).sqrt();
    let scatter = samples[..samples.len() - 2]
        .iter()
        .filter(|(x, _)| (x - at).abs() <= near)
        .map(|(x, d)| (d - curvature * (x - at)).abs())
        .fold(0.0, f64::max);
    Ok(Stationary {
        at,
        curvature,
        evaluations: samples.len(),
        error: params.tolerance + 2.0 * scatter / curvature.abs(),
    })
}

fn brent<X>(
    f: &mut dyn FnMut(f64) -> Result<f64, MaximizerError<X>>,
    lo: f64,
    hi: f64,
    min: f64,
    max: f64,
    params: &MaximizerParams,
) -> Result<f64, MaximizerError<X>> {
    let tol = params.tolerance;
    let (mut a, mut b) = (lo, hi);
    let mut fa = f(a)?;
    if fa <= 0.0 && a > min {
        a = min;
        fa = f(a)?;
    }
    let mut fb = f(b)?;
    if fb >= 0.0 && b < max {
        b = max;
        fb = f(b)?;
    }
    if !(fa > 0.0 && fb < 0.0) {
        return Err(MaximizerError::NotBracketed {
            lower: a,
            at_lower: fa,
            upper: b,
            at_upper: fb,
        });
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..params.max_iterations {
        if (fb > 0.0) == (fc > 0.0) {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol1 || fb == 0.0 {
            return Ok(b);
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            let min1 = 3.0 * xm * q - (tol1 * q).abs();
            let min2 = (e * q).abs();
            if 2.0 * p < min1.min(min2) {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        fb = f(b)?;
    }
    Err(MaximizerError::NoConvergence(params.max_iterations))
}

/// The maximum over a ladder of grids (coarsest first): where it lies and the value there, each
/// the finest grid's with the ladder's error estimate ([`ladder_estimate`], at least the
/// root-finder's `tolerance` for the position); `tail` and `nodes` are the finest grid's
/// spectral tail and node count (for the estimate's floor), `what` names the output.
/// `None` for fewer than two grids.
pub fn ladder_maximum(
    positions: &[f64],
    values: &[f64],
    tail: f64,
    nodes: usize,
    tolerance: f64,
    what: &str,
) -> Option<(Estimate, Estimate)> {
    let grids = format!("{} grids up to {nodes} nodes", positions.len());
    let at = ladder_estimate(positions, tail, nodes, 0.0)?;
    let at = Estimate::estimate(
        at.value(),
        at.error().max(tolerance),
        format!("root of d{what}/dη by Brent's method on {grids} (error: the grid ladder's change, at least the root's tolerance)"),
    );
    let value = ladder_estimate(values, tail, nodes, 0.0)?.with_method(format!(
        "{what} at its maximum on {grids} (error: the grid ladder's change)"
    ));
    Some((at, value))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_a_known_maximum_and_its_curvature() {
        // Q(η) = η e^{−η}: Q′ = (1 − η) e^{−η}, maximum at η = 1 with Q″ = −1/e.
        let mut q_prime = |eta: f64| Ok::<f64, ()>((1.0 - eta) * (-eta).exp());
        let m = maximize(
            &mut q_prime,
            (0.2, 3.0),
            (0.0, 10.0),
            &MaximizerParams::default(),
        )
        .unwrap();
        assert!((m.at - 1.0).abs() < 1e-13, "{m:?}");
        assert!((m.curvature + (-1.0f64).exp()).abs() < 1e-6, "{m:?}");
        assert!(m.is_interior_maximum(0.0, 10.0));
        assert!(m.evaluations < 20, "{m:?}");
        assert!(m.error < 1e-11, "an exact derivative: {m:?}");
        // A derivative with noise 1e-6 (deterministic, alternating): the root is only known
        // to about 1e-6/|Q″| = 2.7e-6, and the error says so.
        let mut k = 0u32;
        let mut noisy = |eta: f64| {
            k += 1;
            let noise = if k % 2 == 0 { 1e-6 } else { -1e-6 };
            Ok::<f64, ()>((1.0 - eta) * (-eta).exp() + noise)
        };
        let n = maximize(
            &mut noisy,
            (0.2, 3.0),
            (0.0, 10.0),
            &MaximizerParams::default(),
        )
        .unwrap();
        assert!((n.at - 1.0).abs() <= n.error, "{n:?}");
        assert!(n.error > 1e-6 && n.error < 1e-4, "{n:?}");
        // A bracket on the rising side is widened to the limits.
        let w = maximize(
            &mut q_prime,
            (0.2, 0.5),
            (0.0, 10.0),
            &MaximizerParams::default(),
        )
        .unwrap();
        assert!((w.at - 1.0).abs() < 1e-13, "{w:?}");
    }

    #[test]
    fn a_monotone_output_has_no_maximum() {
        let mut rising = |eta: f64| Ok::<f64, ()>(1.0 + eta);
        let e = maximize(
            &mut rising,
            (0.0, 1.0),
            (0.0, 2.0),
            &MaximizerParams::default(),
        )
        .unwrap_err();
        assert!(
            matches!(e, MaximizerError::NotBracketed { upper, .. } if upper == 2.0),
            "{e:?}"
        );
        // A minimum (Q″ > 0) is a stationary point but not a maximum.
        let mut q_prime = |eta: f64| Ok::<f64, ()>(eta - 1.0);
        assert!(maximize(
            &mut q_prime,
            (0.0, 2.0),
            (0.0, 2.0),
            &MaximizerParams::default()
        )
        .is_err());
    }

    #[test]
    fn ladder_maximum_takes_the_finest_grid() {
        let (at, v) = ladder_maximum(
            &[1.1, 1.01, 1.001],
            &[0.3, 0.31, 0.311],
            0.0,
            129,
            1e-13,
            "L",
        )
        .unwrap();
        assert_eq!(at.value(), 1.001);
        // d_k²/d_{k−1} = 0.009²/0.09.
        assert!((at.error() - 0.0009).abs() < 1e-12, "{at:?}");
        assert_eq!(at.kind(), crate::value::ErrorKind::Estimate);
        assert!(v.contains(0.3111));
        assert!(ladder_maximum(&[1.0], &[0.3], 0.0, 33, 1e-13, "L").is_none());
    }
}
