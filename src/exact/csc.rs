//! Exact constants $q\,\pi \csc(r\pi)$: the first-order results of degenerate contacts.
//!
//! $\int_{\mathbb{R}} x^{2j} (1+x^{2n})^{-m} dx = \frac1n B(a, m-a)$ with $a = \frac{2j+1}{2n}$,
//! and $B(a, m-a) = \frac{\prod_{i=1}^{m-1}(i-a)}{(m-1)!}\,\pi\csc(\pi a)$ by the reflection
//! formula, so every such integral is a rational multiple of $\pi\csc(\pi a)$.

use super::rational::Rational;
use super::Integer;
use crate::notation::{Expr, Function};

/// $q\,\pi\csc(r\pi)$ in canonical form: $0 < r \le \tfrac12$ (using $\csc(\pi - \theta) =
/// \csc\theta$ and $\csc(\theta + \pi) = -\csc\theta$), and the known radical values of
/// $\csc$ folded in, so equal numbers are equal values and print equally.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PiCsc {
    coeff: Rational,
    surd: Surd,
}

/// $\csc(r\pi)$ for canonical $r$: a radical where one is simple, else kept as a cosecant.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Surd {
    One,
    /// $\sqrt{k}$.
    Root(u32),
    /// $\sqrt{4 + 2\sqrt2}$ ($r = 1/8$) or $\sqrt{4 - 2\sqrt2}$ ($r = 3/8$).
    Nested {
        plus: bool,
    },
    /// $\sqrt6 + \sqrt2$ ($r = 1/12$) or $\sqrt6 - \sqrt2$ ($r = 5/12$).
    SumOfRoots {
        plus: bool,
    },
    /// $\csc(r\pi)$ itself.
    Csc(Rational),
}

impl PiCsc {
    /// $q\,\pi\csc(r\pi)$.
    ///
    /// # Panics
    /// If $r$ is an integer (the cosecant is infinite: a caller's bug).
    pub fn new(q: Rational, r: &Rational) -> Self {
        // r mod 2 in [0, 2).
        let two = Rational::from(2);
        let k = (r.numer() * &Integer::one())
            .div_rem(&(r.denom() * &Integer::from(2)))
            .0;
        let mut r = r - &(&two * &Rational::from_integer(k));
        if r.is_negative() {
            r = &r + &two;
        }
        assert!(!r.is_integer(), "csc({r}π) is infinite");
        let mut q = q;
        if r > Rational::one() {
            q = -q;
            r = &r - &Rational::one();
        }
        if r > Rational::ratio(1, 2) {
            r = &Rational::one() - &r;
        }
        let (factor, surd) = match (r.numer().to_i64(), r.denom().to_i64()) {
            (Some(1), Some(2)) => (Rational::one(), Surd::One),
            (Some(1), Some(3)) => (Rational::ratio(2, 3), Surd::Root(3)),
            (Some(1), Some(4)) => (Rational::one(), Surd::Root(2)),
            (Some(1), Some(6)) => (Rational::from(2), Surd::One),
            (Some(1), Some(8)) => (Rational::one(), Surd::Nested { plus: true }),
            (Some(3), Some(8)) => (Rational::one(), Surd::Nested { plus: false }),
            (Some(1), Some(12)) => (Rational::one(), Surd::SumOfRoots { plus: true }),
            (Some(5), Some(12)) => (Rational::one(), Surd::SumOfRoots { plus: false }),
            _ => (Rational::one(), Surd::Csc(r)),
        };
        let coeff = &q * &factor;
        let surd = if coeff.is_zero() { Surd::One } else { surd };
        PiCsc { coeff, surd }
    }
    /// $0$.
    pub fn zero() -> Self {
        PiCsc {
            coeff: Rational::zero(),
            surd: Surd::One,
        }
    }
    /// $\lambda \cdot$ self.
    pub fn scaled(&self, lambda: &Rational) -> Self {
        let coeff = &self.coeff * lambda;
        let surd = if coeff.is_zero() {
            Surd::One
        } else {
            self.surd.clone()
        };
        PiCsc { coeff, surd }
    }
    /// Whether `self` and `other` are rational multiples of the same constant (both nonzero).
    pub fn same_constant(&self, other: &PiCsc) -> bool {
        !self.is_zero() && !other.is_zero() && self.surd == other.surd
    }
    /// `self + other` when both are multiples of one constant (or either is zero).
    pub fn plus(&self, other: &PiCsc) -> Option<PiCsc> {
        if other.is_zero() {
            return Some(self.clone());
        }
        if self.is_zero() {
            return Some(other.clone());
        }
        if self.surd != other.surd {
            return None;
        }
        let coeff = &self.coeff + &other.coeff;
        let surd = if coeff.is_zero() {
            Surd::One
        } else {
            self.surd.clone()
        };
        Some(PiCsc { coeff, surd })
    }
    pub fn coeff(&self) -> &Rational {
        &self.coeff
    }
    pub fn is_zero(&self) -> bool {
        self.coeff.is_zero()
    }
    /// The nearest `f64`, from a double-double evaluation (about 31 digits) rounded once: the
    /// value of an exact result whose error is stated as zero must be its correctly rounded
    /// `f64`, which an `f64` product of three rounded factors misses by an ulp or two. (Only a
    /// value within about $10^{-30}$ relative of a rounding midpoint could round otherwise.)
    pub fn to_f64(&self) -> f64 {
        use crate::numeric::dd::Dd;
        let two = Dd::new(2.0);
        let surd = match &self.surd {
            Surd::One => Dd::ONE,
            Surd::Root(k) => Dd::new(f64::from(*k)).sqrt(),
            Surd::Nested { plus } => {
                let r = two * two.sqrt();
                (Dd::new(4.0) + if *plus { r } else { -r }).sqrt()
            }
            Surd::SumOfRoots { plus } => {
                Dd::new(6.0).sqrt() + if *plus { two.sqrt() } else { -two.sqrt() }
            }
            // Canonical r lies in (0, 1/2], where the Taylor series of sin converges fast.
            Surd::Csc(r) => Dd::ONE / (Dd::from_rational(r) * Dd::PI).sin_small(),
        };
        (Dd::from_rational(&self.coeff) * Dd::PI * surd).to_f64()
    }
    /// The constant as a formula: $q \cdot \text{radical} \cdot \pi$, or $q\,\pi\csc(r\pi)$.
    pub fn to_expr(&self) -> Expr {
        let q = Expr::rational(&self.coeff);
        let root = |k: i64| Expr::sqrt(Expr::int(k));
        let factors = match &self.surd {
            Surd::One => vec![q, Expr::Pi],
            Surd::Root(k) => vec![q, root(i64::from(*k)), Expr::Pi],
            Surd::Nested { plus } => {
                let r = Expr::int(2) * root(2);
                let inner = if *plus {
                    Expr::int(4) + r
                } else {
                    Expr::int(4) - r
                };
                vec![q, Expr::sqrt(inner), Expr::Pi]
            }
            Surd::SumOfRoots { plus } => {
                let sum = if *plus {
                    root(6) + root(2)
                } else {
                    root(6) - root(2)
                };
                vec![q, sum, Expr::Pi]
            }
            Surd::Csc(r) => vec![
                q,
                Expr::Pi,
                Expr::call(Function::Csc, Expr::rational(r) * Expr::Pi),
            ],
        };
        Expr::product(factors)
    }
    /// Plain text, e.g. `351√2·π/1568`.
    pub fn to_text(&self) -> String {
        self.to_expr().to_text()
    }
    /// LaTeX, e.g. `\frac{351\sqrt{2}\,\pi}{1568}`.
    pub fn to_latex(&self) -> String {
        self.to_expr().to_latex()
    }
    /// SymPy, e.g. `351*sqrt(2)*pi/1568`.
    pub fn to_sympy(&self) -> String {
        self.to_expr().to_sympy()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn canonical_forms_make_equal_numbers_equal() {
        // csc(3π/4) = csc(π/4) = √2; csc(3π/2) = −1; csc(5π/4) = −√2.
        let q = Rational::ratio(351, 1568);
        assert_eq!(
            PiCsc::new(q.clone(), &Rational::ratio(3, 4)),
            PiCsc::new(q.clone(), &Rational::ratio(1, 4))
        );
        assert_eq!(
            PiCsc::new(q.clone(), &Rational::ratio(3, 4)).to_text(),
            "351√2·π/1568"
        );
        assert_eq!(
            PiCsc::new(Rational::ratio(3, 8), &Rational::ratio(3, 2)).to_text(),
            "−3π/8"
        );
        assert_eq!(
            PiCsc::new(Rational::one(), &Rational::ratio(5, 4)).to_sympy(),
            "-sqrt(2)*pi"
        );
        for (r, v) in [
            (1, 3),
            (1, 6),
            (1, 8),
            (3, 8),
            (1, 12),
            (5, 12),
            (3, 10),
            (7, 9),
        ] {
            let c = PiCsc::new(Rational::ratio(3, 7), &Rational::ratio(r, v));
            let direct = 3.0 / 7.0 * std::f64::consts::PI
                / (r as f64 / v as f64 * std::f64::consts::PI).sin();
            assert!(
                (c.to_f64() - direct).abs() < 1e-14,
                "{r}/{v}: {} vs {direct}",
                c.to_f64()
            );
        }
    }
}
