//! Exact constants $q\,\pi^a \csc(r\pi)$: the first-order results of degenerate contacts
//! ($a = 1$) and of the sphere ($a = 2$).
//!
//! $\int_{\mathbb{R}} x^{2j} (1+x^{2n})^{-m} dx = \frac1n B(a, m-a)$ with $a = \frac{2j+1}{2n}$,
//! and $B(a, m-a) = \frac{\prod_{i=1}^{m-1}(i-a)}{(m-1)!}\,\pi\csc(\pi a)$ by the reflection
//! formula, so every such integral is a rational multiple of $\pi\csc(\pi a)$.

use super::rational::Rational;
use super::Integer;
use crate::notation::{Expr, Function};
use crate::perturb::journal::ball::Ball;

/// $q\,\pi\csc(r\pi)$ in canonical form: $0 < r \le \tfrac12$ (using $\csc(\pi - \theta) =
/// \csc\theta$ and $\csc(\theta + \pi) = -\csc\theta$), and the known radical values of
/// $\csc$ folded in, so equal numbers are equal values and print equally.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PiCsc {
    coeff: Rational,
    surd: Surd,
    /// The power $a \ge 1$ of $\pi$ in $q\,\pi^a\csc(r\pi)$: 1 for the line contacts' integrals,
    /// 2 where a further angular integral adds one (the sphere's lift).
    pi_power: u32,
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
        PiCsc {
            coeff,
            surd,
            pi_power: 1,
        }
    }
    /// $q\,\pi^a\csc(r\pi)$ for $a \ge 1$ (see [`PiCsc::new`]).
    pub fn with_pi_power(q: Rational, r: &Rational, a: u32) -> Self {
        assert!(a >= 1, "π^{a}: the power is at least 1");
        PiCsc {
            pi_power: a,
            ..PiCsc::new(q, r)
        }
    }
    /// $0$.
    pub fn zero() -> Self {
        PiCsc {
            coeff: Rational::zero(),
            surd: Surd::One,
            pi_power: 1,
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
        PiCsc {
            coeff,
            surd,
            pi_power: self.pi_power,
        }
    }
    /// Whether `self` and `other` are rational multiples of the same constant (both nonzero).
    pub fn same_constant(&self, other: &PiCsc) -> bool {
        !self.is_zero()
            && !other.is_zero()
            && self.surd == other.surd
            && self.pi_power == other.pi_power
    }
    /// `self + other` when both are multiples of one constant (or either is zero).
    pub fn plus(&self, other: &PiCsc) -> Option<PiCsc> {
        if other.is_zero() {
            return Some(self.clone());
        }
        if self.is_zero() {
            return Some(other.clone());
        }
        if self.surd != other.surd || self.pi_power != other.pi_power {
            return None;
        }
        let coeff = &self.coeff + &other.coeff;
        let surd = if coeff.is_zero() {
            Surd::One
        } else {
            self.surd.clone()
        };
        Some(PiCsc {
            coeff,
            surd,
            pi_power: self.pi_power,
        })
    }
    pub fn coeff(&self) -> &Rational {
        &self.coeff
    }
    pub fn is_zero(&self) -> bool {
        self.coeff.is_zero()
    }
    /// The correctly rounded `f64`: the value of an exact result whose error is stated as zero
    /// must be exactly that, so it is rounded once from a rigorous enclosure (ball arithmetic
    /// at rising precision until both ends round alike, Ziv's strategy), never from a product
    /// of rounded factors (off by an ulp or two) nor from a fixed-precision evaluation (which
    /// cannot decide a value close to a rounding midpoint).
    pub fn to_f64(&self) -> f64 {
        PiCsc::sum_to_f64(std::slice::from_ref(self))
    }
    /// The correctly rounded `f64` of $\sum_i q_i\,\pi\csc(r_i\pi)$, rounded once (a sum of
    /// rounded terms is not the rounded sum).
    pub fn sum_to_f64(terms: &[PiCsc]) -> f64 {
        use crate::perturb::journal::ball::{self, BallError};
        if terms.iter().all(PiCsc::is_zero) {
            return 0.0;
        }
        let enclose = |prec: u64| -> Result<Ball, BallError> {
            terms.iter().try_fold(Ball::integer(0, prec), |acc, t| {
                Ok(acc.add(&t.enclosure(prec)?))
            })
        };
        match ball::correctly_rounded(&enclose) {
            Ok(v) => v,
            // A nonzero sum is π times a nonzero algebraic number, transcendental, so it is no
            // rounding midpoint and Ziv's loop ends (an exact zero rounds to 0 at once: both
            // ends of a ball about 0 far below 2^-1075 round to ±0); only the f64 range stops it.
            Err(BallError::Overflow) => {
                let sign = enclose(ball::START_PRECISION).map_or(1.0, |b| b.midpoint_f64());
                f64::INFINITY.copysign(sign)
            }
            // Unreachable for the reason above; the midpoint at the highest precision is then
            // within 2^-8000 of the value.
            Err(_) => enclose(ball::MAX_PRECISION).map_or(f64::NAN, |b| b.midpoint_f64()),
        }
    }
    /// An enclosure of the value at `prec` bits: $\pi$ by Machin, radicals by integer square
    /// roots, and a general $\csc(r\pi)$ as $1/\sin(r\pi)$ by the alternating Taylor series.
    fn enclosure(&self, prec: u64) -> Result<Ball, crate::perturb::journal::ball::BallError> {
        let pi = Ball::pi(prec);
        let one = Ball::integer(1, prec);
        let root = |k: i64| Ball::sqrt_of(&Rational::from(k), prec);
        let surd = match &self.surd {
            Surd::One => one,
            Surd::Root(k) => root(i64::from(*k)),
            // √(4 ± 2√2) = csc(π/8), csc(3π/8).
            Surd::Nested { plus } => {
                let r = if *plus {
                    Rational::ratio(1, 8)
                } else {
                    Rational::ratio(3, 8)
                };
                one.div(&pi.scale(&r).sin())?
            }
            Surd::SumOfRoots { plus } => {
                if *plus {
                    root(6).add(&root(2))
                } else {
                    root(6).sub(&root(2))
                }
            }
            // Canonical r lies in (0, 1/2]: rπ ≤ π/2, where the series converges fast.
            Surd::Csc(r) => one.div(&pi.scale(r).sin())?,
        };
        let pi_power = (0..self.pi_power).fold(Ball::integer(1, prec), |a, _| a.mul(&pi));
        Ok(Ball::rational(&self.coeff, prec).mul(&pi_power).mul(&surd))
    }
    /// The constant as a formula: $q \cdot \text{radical} \cdot \pi$, or $q\,\pi\csc(r\pi)$.
    pub fn to_expr(&self) -> Expr {
        let q = Expr::rational(&self.coeff);
        let pi = || match self.pi_power {
            1 => Expr::Pi,
            a => Expr::powi(Expr::Pi, i64::from(a)),
        };
        let root = |k: i64| Expr::sqrt(Expr::int(k));
        let factors = match &self.surd {
            Surd::One => vec![q, pi()],
            Surd::Root(k) => vec![q, root(i64::from(*k)), pi()],
            Surd::Nested { plus } => {
                let r = Expr::int(2) * root(2);
                let inner = if *plus {
                    Expr::int(4) + r
                } else {
                    Expr::int(4) - r
                };
                vec![q, Expr::sqrt(inner), pi()]
            }
            Surd::SumOfRoots { plus } => {
                let sum = if *plus {
                    root(6) + root(2)
                } else {
                    root(6) - root(2)
                };
                vec![q, sum, pi()]
            }
            Surd::Csc(r) => vec![
                q,
                pi(),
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

    /// The rational $q$ with $q\,X$ a relative $2^{-150}$ above (`side` = 1) or below (−1) the
    /// midpoint between the `f64` `a > 0` and its successor, for the constant $X$ enclosed at
    /// 1024 bits (its error, $2^{-1000}$, cannot move $qX$ across the midpoint).
    fn next_to_midpoint(a: f64, side: i64, x: &Ball) -> Rational {
        let b = f64::from_bits(a.to_bits() + 1);
        let m =
            &(&Rational::from_f64_exact(a) + &Rational::from_f64_exact(b)) * &Rational::ratio(1, 2);
        let nudge = Rational::new(Integer::from(side), Integer::one().shl(150));
        let target = &m * &(&Rational::one() + &nudge);
        Ball::rational(&target, 1024).div(x).unwrap().midpoint()
    }

    #[test]
    fn values_next_to_a_rounding_midpoint_round_to_their_side() {
        // A relative 2^-150 from a midpoint is beyond a double-double evaluation (≈ 2^-106),
        // which rounds both sides alike, so one of each pair fails there. The constants X are
        // enclosed from closed forms independent of the sine series that `to_f64` uses for
        // csc(π/10) = 1 + √5 and csc(3π/10) = √5 − 1 (csc(π/4) = √2 and csc(π/12) = √6 + √2
        // take the radical paths, csc(π/2) = 1 the plain one).
        let prec = 1024;
        let pi = Ball::pi(prec);
        let root = |k: i64| Ball::sqrt_of(&Rational::from(k), prec);
        let one = Ball::integer(1, prec);
        let cases = [
            (Rational::ratio(1, 2), one.clone()),
            (Rational::ratio(1, 4), root(2)),
            (Rational::ratio(1, 12), root(6).add(&root(2))),
            (Rational::ratio(1, 10), root(5).add(&one)),
            (Rational::ratio(3, 10), root(5).sub(&one)),
        ];
        for (r, csc) in &cases {
            let x = pi.mul(csc);
            for a in [0.9945484128147873f64, 3.7, 1.0e-3, 12345.678] {
                let b = f64::from_bits(a.to_bits() + 1);
                for (side, want) in [(-1, a), (1, b)] {
                    let q = next_to_midpoint(a, side, &x);
                    let got = PiCsc::new(q, r).to_f64();
                    assert_eq!(got, want, "r = {r}, a = {a:e}, side {side}");
                    // The negated constant rounds to the negated value (round to nearest is
                    // symmetric).
                    let q = next_to_midpoint(a, side, &x);
                    assert_eq!(PiCsc::new(-q, r).to_f64(), -want);
                }
            }
        }
    }

    #[test]
    fn sums_of_constants_are_rounded_once() {
        // q π csc(π/10) − q π csc(3π/10) = 2qπ: the sum of the two rounded terms misses the
        // rounded sum next to a midpoint (one of each pair), the enclosure of the sum does not.
        let pi = Ball::pi(1024);
        let two_pi = pi.scale(&Rational::from(2));
        for a in [0.4760231719455392f64, 2.5, 777.0] {
            let b = f64::from_bits(a.to_bits() + 1);
            for (side, want) in [(-1, a), (1, b)] {
                let q = next_to_midpoint(a, side, &two_pi);
                let terms = [
                    PiCsc::new(q.clone(), &Rational::ratio(1, 10)),
                    PiCsc::new(-q.clone(), &Rational::ratio(3, 10)),
                ];
                assert!(!terms[0].same_constant(&terms[1]));
                assert_eq!(PiCsc::sum_to_f64(&terms), want, "a = {a:e}, side {side}");
            }
        }
        assert_eq!(PiCsc::sum_to_f64(&[]), 0.0);
        let q = Rational::ratio(3, 7);
        let r = Rational::ratio(3, 14);
        let pair = [PiCsc::new(q.clone(), &r), PiCsc::new(-q, &r)];
        assert_eq!(PiCsc::sum_to_f64(&pair), 0.0);
    }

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
