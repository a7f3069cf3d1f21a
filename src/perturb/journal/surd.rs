//! Exact values at a rational eccentricity: sums $\pi^a\sum_i q_i\sqrt{r_i}$.
//!
//! At $\varepsilon^2 = u \in \mathbb Q$ the rigid and first-order forces are $q\,\pi^a\sqrt r$
//! (see [`super::EccentricityFunction::at_square`]), and the closed forms of orders 2 and 3,
//! rational in $t = \varepsilon/(1+s)$, $s = \sqrt{1-u}$, lie in $\pi^a\,\mathbb Q(s)$ once
//! divided by $\varepsilon$ where they are odd ($t^2 = u/(1+s)^2$ and $t/\varepsilon = 1/(1+s)$
//! are in $\mathbb Q(s)$). [`Quadratic`] is that field's arithmetic; [`SurdSum`] the value as a
//! formula.

use super::eccentricity::square_part;
use crate::exact::{Integer, Poly, Rational};
use crate::notation::Expr;

/// $a + b\sqrt r$, with $r$ a positive square-free (below $10^{10}$) integer; $r = 1$ only
/// with $b = 0$.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Quadratic {
    pub a: Rational,
    pub b: Rational,
    pub r: Integer,
}

impl Quadratic {
    pub fn rational(a: Rational, r: &Integer) -> Quadratic {
        Quadratic {
            a,
            b: Rational::zero(),
            r: r.clone(),
        }
    }
    /// $\sqrt w$ for a rational $w \ge 0$: $\sqrt{n/d} = \sqrt{nd}/d$, its square part taken out.
    pub fn sqrt_of(w: &Rational) -> Quadratic {
        let (out, inside) = square_part(&(w.numer() * w.denom()));
        let c = &Rational::from_integer(out) / &Rational::from_integer(w.denom().clone());
        if inside.is_one() {
            Quadratic::rational(c, &inside)
        } else {
            Quadratic {
                a: Rational::zero(),
                b: c,
                r: inside,
            }
        }
    }
    pub fn is_zero(&self) -> bool {
        self.a.is_zero() && self.b.is_zero()
    }
    pub fn add(&self, o: &Quadratic) -> Quadratic {
        Quadratic {
            a: &self.a + &o.a,
            b: &self.b + &o.b,
            r: self.r.clone(),
        }
    }
    pub fn scale(&self, q: &Rational) -> Quadratic {
        Quadratic {
            a: &self.a * q,
            b: &self.b * q,
            r: self.r.clone(),
        }
    }
    pub fn mul(&self, o: &Quadratic) -> Quadratic {
        let r = Rational::from_integer(self.r.clone());
        Quadratic {
            a: &(&self.a * &o.a) + &(&(&self.b * &o.b) * &r),
            b: &(&self.a * &o.b) + &(&self.b * &o.a),
            r: self.r.clone(),
        }
    }
    /// $1/(a + b\sqrt r) = (a - b\sqrt r)/(a^2 - b^2 r)$; `None` for zero. The norm vanishes
    /// only at zero, since $\sqrt r$ is irrational whenever $b \ne 0$.
    pub fn recip(&self) -> Option<Quadratic> {
        let r = Rational::from_integer(self.r.clone());
        let norm = &(&self.a * &self.a) - &(&(&self.b * &self.b) * &r);
        if norm.is_zero() {
            return None;
        }
        Some(Quadratic {
            a: &self.a / &norm,
            b: -&(&self.b / &norm),
            r: self.r.clone(),
        })
    }
    /// $P(x)$ by Horner's rule.
    pub fn eval(p: &Poly, x: &Quadratic) -> Quadratic {
        p.coeffs()
            .iter()
            .rev()
            .fold(Quadratic::rational(Rational::zero(), &x.r), |acc, c| {
                acc.mul(x).add(&Quadratic::rational(c.clone(), &x.r))
            })
    }
    /// The terms $q_i\sqrt{r_i}$ of the value.
    pub fn terms(&self) -> Vec<(Rational, Integer)> {
        vec![
            (self.a.clone(), Integer::one()),
            (self.b.clone(), self.r.clone()),
        ]
    }
}

/// $\pi^a\sum_i q_i\sqrt{r_i}$: an exact value at a rational eccentricity, terms with one
/// radicand combined, zero terms dropped.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SurdSum {
    pub pi_power: u32,
    pub terms: Vec<(Rational, Integer)>,
}

impl SurdSum {
    pub fn new(pi_power: u32, terms: impl IntoIterator<Item = (Rational, Integer)>) -> SurdSum {
        let mut out: Vec<(Rational, Integer)> = Vec::new();
        for (q, r) in terms {
            if q.is_zero() || r.is_zero() {
                continue;
            }
            match out.iter_mut().find(|(_, s)| *s == r) {
                Some((p, _)) => *p = &*p + &q,
                None => out.push((q, r)),
            }
        }
        out.retain(|(q, _)| !q.is_zero());
        // The rational part first, then by radicand.
        out.sort_by(|x, y| x.1.cmp(&y.1));
        SurdSum {
            pi_power,
            terms: out,
        }
    }
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }
    /// The value times $c$.
    pub fn scale(&self, c: &Rational) -> SurdSum {
        SurdSum::new(
            self.pi_power,
            self.terms.iter().map(|(q, r)| (q * c, r.clone())),
        )
    }
    /// The value times $\sqrt w$, $w \ge 0$ rational: $q\sqrt r\sqrt{n/d} = (q/d)\sqrt{rnd}$,
    /// square parts taken out.
    pub fn times_sqrt(&self, w: &Rational) -> SurdSum {
        SurdSum::new(
            self.pi_power,
            self.terms.iter().map(|(q, r)| {
                let (out, inside) = square_part(&(&(r * w.numer()) * w.denom()));
                let c = &Rational::from_integer(out) / &Rational::from_integer(w.denom().clone());
                (q * &c, inside)
            }),
        )
    }
    /// The value as a formula: $q\sqrt r\,\pi^a$ for one term (the radical before $\pi$, so it
    /// never reads as $\sqrt{r\pi}$), $\pi^a(q_1 + q_2\sqrt{r_2})$ for several.
    pub fn to_expr(&self) -> Expr {
        let term = |(q, r): &(Rational, Integer)| {
            if r.is_one() {
                Expr::rational(q)
            } else {
                Expr::rational(q) * Expr::sqrt(Expr::integer(r))
            }
        };
        let pi = Expr::powi(Expr::Pi, i64::from(self.pi_power));
        match self.terms.as_slice() {
            [] => Expr::zero(),
            [one] => term(one) * pi,
            many => pi * Expr::sum(many.iter().map(term)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_arithmetic_of_a_square_root() {
        // s = √(91/100) = √91/10; (1 + s)(1 − s) = 9/100.
        let s = Quadratic::sqrt_of(&Rational::ratio(91, 100));
        assert_eq!(
            (s.b.clone(), s.r.clone()),
            (Rational::ratio(1, 10), 91.into())
        );
        let one = Quadratic::rational(Rational::one(), &s.r);
        let p = one.add(&s).mul(&one.add(&s.scale(&Rational::from(-1))));
        assert_eq!(p, Quadratic::rational(Rational::ratio(9, 100), &s.r));
        let inv = one.add(&s).recip().unwrap();
        assert_eq!(inv.mul(&one.add(&s)), one);
        // A rational square root folds into the rational part: √(16/25) = 4/5.
        assert_eq!(
            Quadratic::sqrt_of(&Rational::ratio(16, 25)),
            Quadratic::rational(Rational::ratio(4, 5), &Integer::one())
        );
    }

    #[test]
    fn a_surd_sum_reads_with_the_radical_before_pi() {
        let v = SurdSum::new(1, [(Rational::ratio(-273, 160), Integer::from(2))]);
        assert_eq!(v.to_expr().to_text(), "−273√2·π/160");
        assert_eq!(v.to_expr().to_sympy(), "-273*sqrt(2)*pi/160");
        // √(9/100)·(1 + √91) = 3/10 + 3√91/10.
        let w = SurdSum::new(
            0,
            [(Rational::one(), 1.into()), (Rational::one(), 91.into())],
        )
        .times_sqrt(&Rational::ratio(9, 100));
        assert_eq!(
            w.terms,
            [
                (Rational::ratio(3, 10), Integer::one()),
                (Rational::ratio(3, 10), Integer::from(91))
            ]
        );
        assert_eq!(w.to_expr().to_sympy(), "3/10 + 3*sqrt(91)/10");
    }
}
