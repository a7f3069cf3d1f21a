//! A discretised nonlinear problem $R(z, \eta) = 0$: the unknowns $z$ (nodal values of a
//! pressure and whatever constants close the problem) at a parameter $\eta$ (the softness).
//!
//! A problem supplies its residual; its Jacobian $J = \partial R/\partial z$ and the parameter
//! derivative $\partial R/\partial\eta$ are exact where the problem knows them (the Winkler
//! layer) and forward differences otherwise (the soft slider). The solvers in
//! [`newton`](super::newton), [`continuation`](super::continuation) and
//! [`maximum`](super::maximum) see a problem only through this trait.

use std::fmt::Debug;
use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

use faer::linalg::solvers::PartialPivLu;
use faer::prelude::Solve;
use faer::{c64, Mat};

mod sealed {
    pub trait Sealed {}
    impl Sealed for f64 {}
    impl Sealed for faer::c64 {}
}

/// Scalar type of the softness $\eta$ and of the unknowns: `f64` (real arithmetic throughout,
/// about four times cheaper) or [`c64`] (complex $\eta$, e.g. for Cauchy integrals in the
/// $\eta$ plane).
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

/// A discretised problem $R(z, \eta) = 0$ with $z \in T^{n}$, $n$ = [`size`](Self::size).
pub trait DiscreteProblem<T: Softness> {
    /// Why the residual cannot be evaluated at an iterate (the slider's gap closed), or why a
    /// converged point of a continuation path is refused (the Winkler layer's grid does not
    /// resolve it).
    type Error: Debug + Clone;

    /// The number of unknowns.
    fn size(&self) -> usize;

    /// $R(z, \eta)$.
    fn residual(&self, eta: T, z: &[T]) -> Result<Vec<T>, Self::Error>;

    /// $J = \partial R/\partial z$; by default forward differences
    /// ([`jacobian_by_differences`]).
    fn jacobian(&self, eta: T, z: &[T]) -> Result<Mat<T>, Self::Error> {
        jacobian_by_differences(self, eta, z)
    }

    /// $\partial R/\partial\eta$ where the problem knows it exactly (`None`: continuation
    /// predicts by secant instead of by the tangent).
    fn parameter_derivative(&self, _eta: T, _z: &[T]) -> Option<Vec<T>> {
        None
    }

    /// Whether a converged iterate is a solution of the continuous problem (for the Winkler
    /// layer: a positive gap at every node; a discrete solution with a negative gap has jumped
    /// across the singularity $h = 0$ between nodes).
    fn accepts(&self, _eta: T, _z: &[T]) -> bool {
        true
    }

    /// Run at every converged point of a continuation path: an error stops the path (an
    /// under-resolved intermediate solution can steer the path onto a spurious branch).
    fn check_step(&self, _eta: T, _z: &[T]) -> Result<(), Self::Error> {
        Ok(())
    }
}

/// Relative step of the forward differences: $h_j = 10^{-7}\max(|z_j|, 10^{-3})$, about
/// $\sqrt{\varepsilon}$ relative, so that truncation ($\sim h$) and rounding ($\sim\varepsilon/h$)
/// are balanced.
pub const DIFFERENCE_STEP: f64 = 1e-7;

fn difference_step<T: Softness>(v: T) -> f64 {
    DIFFERENCE_STEP * v.modulus().max(1e-3)
}

/// $J_{ij} = (R_i(z + h_j e_j) - R_i(z))/h_j$.
pub fn jacobian_by_differences<T: Softness, P: DiscreteProblem<T> + ?Sized>(
    problem: &P,
    eta: T,
    z: &[T],
) -> Result<Mat<T>, P::Error> {
    let n = problem.size();
    let r = problem.residual(eta, z)?;
    let mut jac = Mat::<T>::zeros(n, n);
    let mut shifted = z.to_vec();
    for j in 0..n {
        let step = difference_step(z[j]);
        shifted[j] = z[j] + step;
        let rq = problem.residual(eta, &shifted)?;
        shifted[j] = z[j];
        let h = T::from_real(step);
        for i in 0..n {
            jac[(i, j)] = (rq[i] - r[i]) / h;
        }
    }
    Ok(jac)
}

/// $\partial R/\partial\eta \approx (R(z, \eta + h) - R(z, \eta))/h$, for problems whose
/// [`DiscreteProblem::parameter_derivative`] is `None`.
pub fn parameter_derivative_by_differences<T: Softness, P: DiscreteProblem<T> + ?Sized>(
    problem: &P,
    eta: T,
    z: &[T],
) -> Result<Vec<T>, P::Error> {
    let step = difference_step(eta);
    let r = problem.residual(eta, z)?;
    let rq = problem.residual(eta + step, z)?;
    let h = T::from_real(step);
    Ok(r.iter().zip(&rq).map(|(&a, &b)| (b - a) / h).collect())
}

/// $J_{ij} = (R_i(z + h_j e_j) - R_i(z - h_j e_j))/2h_j$: twice the residuals of
/// [`jacobian_by_differences`], truncation $O(h^2)$ instead of $O(h)$ (for a sensitivity, where
/// the Jacobian's error goes straight into $dz/d\eta$, not only into Newton's rate).
pub fn jacobian_by_central_differences<T: Softness, P: DiscreteProblem<T> + ?Sized>(
    problem: &P,
    eta: T,
    z: &[T],
) -> Result<Mat<T>, P::Error> {
    let n = problem.size();
    let mut jac = Mat::<T>::zeros(n, n);
    let mut shifted = z.to_vec();
    for j in 0..n {
        let step = CENTRAL_STEP * z[j].modulus().max(1e-3);
        shifted[j] = z[j] + step;
        let up = problem.residual(eta, &shifted)?;
        shifted[j] = z[j] + (-step);
        let down = problem.residual(eta, &shifted)?;
        shifted[j] = z[j];
        let h = T::from_real(2.0 * step);
        for i in 0..n {
            jac[(i, j)] = (up[i] - down[i]) / h;
        }
    }
    Ok(jac)
}

/// $\partial R/\partial\eta$ by a central difference (see [`jacobian_by_central_differences`]).
pub fn parameter_derivative_by_central_differences<T: Softness, P: DiscreteProblem<T> + ?Sized>(
    problem: &P,
    eta: T,
    z: &[T],
) -> Result<Vec<T>, P::Error> {
    let step = CENTRAL_STEP * eta.modulus().max(1e-3);
    let up = problem.residual(eta + step, z)?;
    let down = problem.residual(eta + (-step), z)?;
    let h = T::from_real(2.0 * step);
    Ok(up.iter().zip(&down).map(|(&a, &b)| (a - b) / h).collect())
}

/// Relative step of central differences, about $\varepsilon^{1/3}$.
pub const CENTRAL_STEP: f64 = 1e-5;

/// The tangent of [`tangent`] with $J$ and $\partial R/\partial\eta$ by central differences,
/// for problems that have no exact ones and need an accurate $dz/d\eta$.
pub fn sensitivity_by_central_differences<T: Softness, P: DiscreteProblem<T> + ?Sized>(
    problem: &P,
    eta: T,
    z: &[T],
) -> Result<Option<Vec<T>>, P::Error> {
    let lu = jacobian_by_central_differences(problem, eta, z)?.partial_piv_lu();
    let dr = parameter_derivative_by_central_differences(problem, eta, z)?;
    Ok(tangent(&lu, &dr))
}

/// The max-norm of a residual; a NaN anywhere makes it NaN (`f64::max` drops a NaN: the
/// thin layer's own norm, `norm = if m.is_nan() { NaN } else { norm.max(m) }`, forgot a NaN
/// as soon as a finite entry followed it).
pub fn max_norm<T: Softness>(r: &[T]) -> f64 {
    let mut norm = 0.0f64;
    for v in r {
        let m = v.modulus();
        if m.is_nan() {
            return f64::NAN;
        }
        norm = norm.max(m);
    }
    norm
}

/// The tangent $\dot z = dz/d\eta = -J^{-1}\,\partial R/\partial\eta$ at a solution, with the
/// factorised Jacobian `lu` and a given $\partial R/\partial\eta$ (implicit differentiation);
/// `None` if it is not finite (a fold of the branch: $J$ singular).
pub fn tangent<T: Softness>(lu: &PartialPivLu<T>, parameter_derivative: &[T]) -> Option<Vec<T>> {
    let n = parameter_derivative.len();
    let mut rhs = Mat::from_fn(n, 1, |i, _| -parameter_derivative[i]);
    lu.solve_in_place(&mut rhs);
    let dz: Vec<T> = (0..n).map(|i| rhs[(i, 0)]).collect();
    dz.iter().all(|v| v.modulus().is_finite()).then_some(dz)
}

/// The tangent of [`tangent`] with $J$ and $\partial R/\partial\eta$ from the problem (exact
/// where it supplies them, by differences otherwise).
pub fn sensitivity<T: Softness, P: DiscreteProblem<T> + ?Sized>(
    problem: &P,
    eta: T,
    z: &[T],
) -> Result<Option<Vec<T>>, P::Error> {
    let lu = problem.jacobian(eta, z)?.partial_piv_lu();
    let dr = match problem.parameter_derivative(eta, z) {
        Some(d) => d,
        None => parameter_derivative_by_differences(problem, eta, z)?,
    };
    Ok(tangent(&lu, &dr))
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// $R(z) = (z_0^2 + z_1^2 - \eta,\ z_0 - z_1)$: the root $z_0 = z_1 = \sqrt{\eta/2}$
    /// (Jacobian by the default differences).
    pub(crate) struct Circle;
    impl DiscreteProblem<f64> for Circle {
        type Error = ();
        fn size(&self) -> usize {
            2
        }
        fn residual(&self, eta: f64, z: &[f64]) -> Result<Vec<f64>, ()> {
            Ok(vec![z[0] * z[0] + z[1] * z[1] - eta, z[0] - z[1]])
        }
    }

    #[test]
    fn differences_match_the_exact_jacobian_and_tangent() {
        let z = [0.7, -0.3];
        let j = jacobian_by_differences(&Circle, 1.0, &z).unwrap();
        let exact = [[1.4, -0.6], [1.0, -1.0]];
        for (i, row) in exact.iter().enumerate() {
            for (k, v) in row.iter().enumerate() {
                assert!((j[(i, k)] - v).abs() < 1e-6, "({i},{k}): {}", j[(i, k)]);
            }
        }
        let d = parameter_derivative_by_differences(&Circle, 1.0, &z).unwrap();
        assert!((d[0] + 1.0).abs() < 1e-7 && d[1] == 0.0, "{d:?}");
        // At the root z = (√½, √½) of η = 1: dz/dη = 1/(4 z) = (1/(2√2), 1/(2√2)).
        let r = 0.5f64.sqrt();
        let dz = sensitivity(&Circle, 1.0, &[r, r]).unwrap().unwrap();
        for v in dz {
            assert!((v - 0.25 / r).abs() < 1e-6, "{v}");
        }
    }

    #[test]
    fn max_norm_is_poisoned_by_nan() {
        assert_eq!(max_norm(&[1.0, -3.0]), 3.0);
        assert!(max_norm(&[f64::NAN, 1.0]).is_nan());
        assert!(max_norm(&[1.0, f64::NAN]).is_nan());
    }
}
