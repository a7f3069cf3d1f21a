//! The exact function classes of the order-by-order recursion, behind one trait.
//!
//! Every contact $h_0$ whose pressure terms stay exact has a class of functions of $x$ built on
//! $t = 1/h_0$ that is closed under the operations of the recursion
//! ([`crate::perturb::recursion`]): sums, rational multiples, products, $d/dx$, multiplication
//! by $t^k$ and by $x$, the integral over the line (exactly, as a rational multiple of a
//! transcendental constant) and, where it stays in the class, the antiderivative that decays at
//! both ends. Two classes implement it:
//!
//! - [`GapFunction`], $E(t) + x\,O(t)$, $t = 1/(1+x^2)$ (the cylinder, $n = 1$), with the
//!   thin layer's fast paths: fraction-free Kronecker dot products and, from
//!   [`SPECTRAL_FROM`] on, transforms cached across orders ([`crate::exact::spectral`]);
//! - [`DegenerateFn`], $\sum_{s<2n} x^s A_s(t)$, $t = 1/(1+x^{2n})$, for every $n$ (plain
//!   products; its first order is all the recursion reaches for $n \ge 2$, where the
//!   antiderivative of $p_1'$ leaves the class).

use super::gap_function::{ClassError, GapFunction};
use super::rational::Rational;
use super::spectral::{cached_gap_dot, GapSpectra};
use crate::perturb::degenerate::DegenerateFn;

/// From this order on, the cylinder's convolutions use cached transforms ([`cached_gap_dot`]);
/// below it the Kronecker products are cheaper. Both give identical results (tested). With GMP,
/// whose FFT multiplication is fast, the Kronecker products win at every order measured
/// (`cargo bench`), so the `gmp` build never switches.
pub const SPECTRAL_FROM: usize = if cfg!(feature = "gmp") { 1000 } else { 12 };

/// One term $w\,f g$ of a dot product, with the cached spectra of $f$ and $g$.
pub type DotTerm<'a, F> = (
    &'a F,
    &'a <F as ClassFunction>::Spectra,
    &'a F,
    &'a <F as ClassFunction>::Spectra,
    Rational,
);

/// A class of functions closed under the operations of the exact recursion.
pub trait ClassFunction: Clone + Sized {
    /// The exact value of $\int_{\mathbb R} f\,dx$.
    type Integral: Clone + std::fmt::Debug;
    /// Transforms cached by a term across the orders that reuse it (`()` without a fast path).
    type Spectra: Default;

    fn add(&self, g: &Self) -> Self;
    fn sub(&self, g: &Self) -> Self;
    fn scale(&self, c: &Rational) -> Self;
    /// $fg$, or why the product leaves the class.
    fn mul(&self, g: &Self) -> Result<Self, ClassError>;
    /// $df/dx$.
    fn derivative(&self) -> Self;
    /// $t^k f$.
    fn times_t_power(&self, k: usize) -> Self;
    /// $x f$, or why it leaves the class (does not decay).
    fn times_x(&self) -> Result<Self, ClassError>;
    /// $\int_{\mathbb R} f\,dx$, exactly; refused when $f$ is not integrable.
    fn integral(&self) -> Result<Self::Integral, ClassError>;
    /// $\lambda I$.
    fn scale_integral(i: &Self::Integral, lambda: &Rational) -> Self::Integral;
    /// $a/b$ for two integrals that are rational multiples of one constant (the solvability
    /// condition of $C_k$); refused when they are not.
    fn integral_ratio(a: &Self::Integral, b: &Self::Integral) -> Result<Rational, ClassError>;
    /// The antiderivative vanishing at both ends: `Ok(None)` when it is not in the class (the
    /// recursion then stops at this order and takes the lift from $p_k'$), an error when it
    /// does not exist (the integrand does not decay or has a nonzero integral).
    fn decaying_antiderivative(&self) -> Result<Option<Self>, ClassError>;
    /// The Hilbert transform on the line, where it maps into the class.
    fn hilbert(&self) -> Result<Self, ClassError>;
    /// $\sum_i w_i f_i g_i$ at recursion order `order` (which picks the fast path).
    fn dot(terms: &[DotTerm<'_, Self>], order: usize) -> Result<Self, ClassError>;
}

impl ClassFunction for GapFunction {
    /// $\frac1\pi\int f\,dx$: every integral of the class is a rational multiple of $\pi$.
    type Integral = Rational;
    type Spectra = GapSpectra;

    fn add(&self, g: &Self) -> Self {
        GapFunction::add(self, g)
    }
    fn sub(&self, g: &Self) -> Self {
        GapFunction::sub(self, g)
    }
    fn scale(&self, c: &Rational) -> Self {
        GapFunction::scale(self, c)
    }
    fn mul(&self, g: &Self) -> Result<Self, ClassError> {
        Ok(GapFunction::mul(self, g))
    }
    fn derivative(&self) -> Self {
        GapFunction::derivative(self)
    }
    fn times_t_power(&self, k: usize) -> Self {
        GapFunction::times_t_power(self, k)
    }
    fn times_x(&self) -> Result<Self, ClassError> {
        GapFunction::times_x(self)
    }
    fn integral(&self) -> Result<Rational, ClassError> {
        self.integral_over_pi()
    }
    fn scale_integral(i: &Rational, lambda: &Rational) -> Rational {
        i * lambda
    }
    fn integral_ratio(a: &Rational, b: &Rational) -> Result<Rational, ClassError> {
        Ok(a / b)
    }
    fn decaying_antiderivative(&self) -> Result<Option<Self>, ClassError> {
        GapFunction::decaying_antiderivative(self).map(Some)
    }
    fn hilbert(&self) -> Result<Self, ClassError> {
        crate::response::half_space::hilbert(self)
    }
    fn dot(
        terms: &[(&Self, &GapSpectra, &Self, &GapSpectra, Rational)],
        order: usize,
    ) -> Result<Self, ClassError> {
        if order >= SPECTRAL_FROM {
            // Each term's spectrum is computed once and reused by every later order, and the
            // work inside each sum is split over two threads.
            let v: Vec<_> = terms
                .iter()
                .map(|(f, fs, g, gs, w)| (*f, *fs, *g, *gs, w.clone()))
                .collect();
            return Ok(cached_gap_dot(&v));
        }
        let v: Vec<_> = terms
            .iter()
            .map(|(f, _, g, _, w)| (*f, *g, w.clone()))
            .collect();
        Ok(GapFunction::dot(&v))
    }
}

impl ClassFunction for DegenerateFn {
    /// $\sum_r q_r\,\pi\csc(a_r\pi)$ as pairs $(a_r, q_r)$, $a_r = (s+1)/2n$ as it arises.
    type Integral = Vec<(Rational, Rational)>;
    type Spectra = ();

    fn add(&self, g: &Self) -> Self {
        DegenerateFn::add(self, g)
    }
    fn sub(&self, g: &Self) -> Self {
        DegenerateFn::add(self, &g.scale(&Rational::from(-1)))
    }
    fn scale(&self, c: &Rational) -> Self {
        DegenerateFn::scale(self, c)
    }
    fn mul(&self, g: &Self) -> Result<Self, ClassError> {
        DegenerateFn::mul(self, g).map_err(Into::into)
    }
    fn derivative(&self) -> Self {
        DegenerateFn::derivative(self)
    }
    fn times_t_power(&self, k: usize) -> Self {
        DegenerateFn::times_t_power(self, k)
    }
    fn times_x(&self) -> Result<Self, ClassError> {
        DegenerateFn::times_x(self).map_err(Into::into)
    }
    fn integral(&self) -> Result<Self::Integral, ClassError> {
        self.integral_raw().map_err(Into::into)
    }
    fn scale_integral(i: &Self::Integral, lambda: &Rational) -> Self::Integral {
        i.iter().map(|(a, q)| (a.clone(), q * lambda)).collect()
    }
    fn integral_ratio(a: &Self::Integral, b: &Self::Integral) -> Result<Rational, ClassError> {
        use super::csc::PiCsc;
        // Canonical constants, so that csc(aπ) and csc((1 − a)π) are recognised as one.
        let single = |v: &Self::Integral| -> Result<Option<PiCsc>, ClassError> {
            let mut total: Option<PiCsc> = None;
            for (r, q) in v {
                let c = PiCsc::new(q.clone(), r);
                total = match total {
                    _ if c.is_zero() => total,
                    None => Some(c),
                    Some(t) => Some(t.plus(&c).ok_or(ClassError::LeavesClass(
                        "an integral mixes two transcendental constants",
                    ))?),
                }
                .filter(|t| !t.is_zero());
            }
            Ok(total)
        };
        let Some(b) = single(b)? else {
            return Err(ClassError::LeavesClass("a solvability weight vanishes"));
        };
        match single(a)? {
            None => Ok(Rational::zero()),
            Some(a) if a.same_constant(&b) => Ok(a.coeff() / b.coeff()),
            Some(_) => Err(ClassError::LeavesClass(
                "solvability: the integral and its weight are multiples of different constants",
            )),
        }
    }
    fn decaying_antiderivative(&self) -> Result<Option<Self>, ClassError> {
        self.decaying_antiderivative_in_class().map_err(Into::into)
    }
    fn hilbert(&self) -> Result<Self, ClassError> {
        if self.n() != 1 {
            return Err(ClassError::LeavesClass(
                "the Hilbert transform maps the class of 1 + x^{2n} into itself only for n = 1",
            ));
        }
        let g = GapFunction::new(self.part(0).clone(), self.part(1).clone())?;
        let h = crate::response::half_space::hilbert(&g)?;
        Ok(DegenerateFn::from_parts(
            1,
            vec![h.even().clone(), h.odd().clone()],
        ))
    }
    fn dot(
        terms: &[(&Self, &(), &Self, &(), Rational)],
        _order: usize,
    ) -> Result<Self, ClassError> {
        let mut out: Option<DegenerateFn> = None;
        for (f, _, g, _, w) in terms {
            let term = f.mul(g)?.scale(w);
            out = Some(match out {
                None => term,
                Some(o) => o.add(&term),
            });
        }
        out.ok_or(ClassError::LeavesClass("an empty convolution has no class"))
    }
}
