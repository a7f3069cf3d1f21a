//! The elastic half-space, line contact (soft slider, paper §5):
//! $K[p](x) = \int p(x')\log\frac{Y}{(x-x')^2}\,dx'$, with symbol $\hat K = 2\pi/|k|$ on
//! zero-mean pressures (the $\log Y$ part multiplies $\int p$ and first acts at order $\eta^2$).

use super::{ClassResponse, GridResponse, ParameterError, Response};
use crate::exact::{ClassError, ClassFunction, GapFunction, Poly, Rational};
use crate::numeric::grid_series::SpectralGrid;

/// A half-space with length parameter $Y = 2l^2(1-y^2)/(Rh_0)$ (eq. 5.5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfSpace {
    y: f64,
}

impl Default for HalfSpace {
    /// $Y = 1000$, the paper's "very long cylinder".
    fn default() -> Self {
        HalfSpace { y: 1000.0 }
    }
}

impl HalfSpace {
    /// Refuses $Y$ outside [`HalfSpace::Y`].
    pub fn new(y: f64) -> Result<Self, ParameterError> {
        Self::Y.check(y)?;
        Ok(HalfSpace { y })
    }
    pub fn y(&self) -> f64 {
        self.y
    }
}

impl Response for HalfSpace {
    fn name(&self) -> String {
        "half-space, K̂ = 2π/|k|".into()
    }
    fn symbol(&self, k: f64) -> f64 {
        2.0 * std::f64::consts::PI / k
    }
    fn symbol_bound_beyond(&self, k: f64) -> f64 {
        2.0 * std::f64::consts::PI / k
    }
}

// K_Y from p and its pointwise slope, the conjugate function normalised at infinity as an
// integral (the grid's precise form; see `SpectralGrid::half_space_from_slope`).
impl GridResponse for HalfSpace {
    fn act_on_grid(&self, grid: &SpectralGrid, pressure: &[f64], slope: &[f64]) -> Vec<f64> {
        grid.half_space_from_slope(pressure, slope, self.y().ln())
    }
}

impl ClassResponse for HalfSpace {
    // K̂ = 2π/|k|: real and even.
    fn is_symmetric(&self) -> bool {
        true
    }
    fn pi_power(&self) -> u32 {
        1
    }
    /// $K[p] = -2\pi\,\mathcal H[F]$ with $F$ the decaying antiderivative of $p$ (which needs
    /// $\int p = 0$: otherwise $\log Y$ and $\log(1+x^2)$ enter and $K[p]$ leaves the class).
    /// For $p_0 = -\frac{d}{dx}t$: $K[p_0] = 2\pi\,\mathcal H[t] = 2\pi\,x\,t$. Returned with one power
    /// of $\pi$. Only the cylinder's class is closed under $\mathcal H$.
    fn act<F: ClassFunction>(&self, p: &F) -> Result<F, ClassError> {
        let f = p.decaying_antiderivative()?.ok_or(ClassError::LeavesClass(
            "the antiderivative of the pressure leaves the class",
        ))?;
        Ok(f.hilbert()?.scale(&Rational::from(-2)))
    }
}

/// The Hilbert transform $\mathcal H[f](x) = \frac1\pi\,\mathrm{p.v.}\!\int\frac{f(y)}{x-y}\,dy$ of a class
/// function $f = E(t) + x\,O(t)$ with $E(0) = 0$.
///
/// $g_n = \big(\frac{i}{x+i}\big)^n = \big((1 + ix)\,t\big)^n = R_n(t) + i\,x\,S_n(t)$ is analytic in the upper
/// half-plane and decays, so $\mathcal H[R_n] = x S_n$ and $\mathcal H[x S_n] = -R_n$. From
/// $g_n = g_{n-1}\,g_1$ and $x^2 t = 1 - t$: $R_n = t R_{n-1} - (1-t) S_{n-1}$, $S_n = t(R_{n-1} + S_{n-1})$,
/// $R_0 = 1$, $S_0 = 0$; both have degree $n$, leading coefficient $2^{n-1}$ and no constant term,
/// so $E = \sum a_n R_n$ and $O = \sum b_n S_n$ by elimination from the top degree.
pub fn hilbert(f: &GapFunction) -> Result<GapFunction, ClassError> {
    let e = f.even();
    if !e.coeff(0).is_zero() {
        return Err(ClassError::EvenPartNotDecaying(e.coeff(0)));
    }
    let degree = e.degree().unwrap_or(0).max(f.odd().degree().unwrap_or(0));
    let t = Poly::monomial(Rational::one(), 1);
    let one_minus_t = Poly::from_i64(&[1, -1]);
    let (mut r, mut s) = (vec![Poly::constant(Rational::one())], vec![Poly::zero()]);
    for n in 1..=degree {
        r.push(t.mul(&r[n - 1]).sub(&one_minus_t.mul(&s[n - 1])));
        s.push(t.mul(&r[n - 1].add(&s[n - 1])));
    }
    // Coefficients of p in the basis b[1..=degree] (each b[n] of degree n).
    let expand = |p: &Poly, b: &[Poly]| -> Vec<Rational> {
        let mut rest = p.clone();
        let mut c = vec![Rational::zero(); degree + 1];
        for n in (1..=degree).rev() {
            let top = rest.coeff(n);
            if !top.is_zero() {
                let a = &top / &b[n].coeff(n);
                rest = rest.sub(&b[n].scale(&a));
                c[n] = a;
            }
        }
        debug_assert!(rest.is_zero(), "no constant term is left");
        c
    };
    let (a, b) = (expand(e, &r), expand(f.odd(), &s));
    let mut even = Poly::zero();
    let mut odd = Poly::zero();
    for n in 1..=degree {
        even = even.sub(&r[n].scale(&b[n]));
        odd = odd.add(&s[n].scale(&a[n]));
    }
    GapFunction::new(even, odd)
}
