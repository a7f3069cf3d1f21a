//! Shapes of rational functions of $t$: the degree bounds that make the journal's closed forms
//! of orders 2 and 3 proved rather than fitted.
//!
//! Every quantity of the Sommerfeld recursion ([`super::sommerfeld`]) is built from
//! $t$, $\varepsilon = 2t/(1+t^2)$, $s = (1-t)(1+t)/(1+t^2)$ and the constant
//! $\bar w_3 = (t^4+4t^2+1)/((1+t^2)^2 s^5)$ by sums, products, rational constants and
//! division by such monomials only. So each is of the form
//! $$ N(t)\,\prod_i f_i(t)^{e_i},\qquad f = (1-t,\; 1+t,\; 1+t^2,\; t^4+4t^2+1),\; e_i \in \mathbb Z, $$
//! with $N$ a polynomial. A [`Shape`] is the pair (a bound on $\deg N$, the exponents); running
//! the same recursion on shapes instead of rationals bounds every output. With the bound,
//! $F\prod_i f_i^{\max(0,-e_i)}$ is a polynomial of known maximal degree $D$, and $D+1$ exact
//! values determine it: interpolation is then a derivation, not a fit.

use super::trig::Coefficient;
use crate::exact::Rational;

/// Degrees of the factors $1-t$, $1+t$, $1+t^2$, $t^4+4t^2+1$.
pub const FACTOR_DEGREES: [usize; 4] = [1, 1, 2, 4];

/// A form's (bound on $\deg N$, exponents $e_i$).
type Parts = (usize, [i32; 4]);

/// $N(t)\prod_i f_i^{e_i}$ with $\deg N \le$ `degree`, or a structural zero.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Shape {
    Zero,
    Form { degree: usize, exponents: [i32; 4] },
}

impl Shape {
    /// A polynomial of degree at most `degree` times the factor powers.
    pub fn form(degree: usize, exponents: [i32; 4]) -> Shape {
        Shape::Form { degree, exponents }
    }
    /// $\prod_i f_i^{m_i}$ with $m_i = \max(0, -e_i)$ clears every denominator; the result is a
    /// polynomial of degree at most the second value. `None` for the zero shape.
    pub fn cleared(&self) -> Option<([u32; 4], usize)> {
        let Shape::Form { degree, exponents } = self else {
            return None;
        };
        let mut multiplier = [0u32; 4];
        let mut bound = *degree;
        for i in 0..4 {
            multiplier[i] = (-exponents[i]).max(0) as u32;
            bound += (exponents[i] + multiplier[i] as i32) as usize * FACTOR_DEGREES[i];
        }
        Some((multiplier, bound))
    }
    /// Both forms' (degree, exponents), or `None` if either is zero.
    fn both(&self, o: &Shape) -> Option<(Parts, Parts)> {
        match (self, o) {
            (
                Shape::Form {
                    degree: da,
                    exponents: ea,
                },
                Shape::Form {
                    degree: db,
                    exponents: eb,
                },
            ) => Some(((*da, *ea), (*db, *eb))),
            _ => None,
        }
    }
    /// $1/x$ for a monomial (degree-0 numerator); `None` otherwise: the recursion never divides
    /// by anything else, and if it did the bound would not apply.
    pub fn recip(&self) -> Option<Shape> {
        match self {
            Shape::Form {
                degree: 0,
                exponents,
            } => Some(Shape::Form {
                degree: 0,
                exponents: exponents.map(|e| -e),
            }),
            _ => None,
        }
    }
}

impl Coefficient for Shape {
    fn zero() -> Self {
        Shape::Zero
    }
    fn is_zero(&self) -> bool {
        *self == Shape::Zero
    }
    // N_a Πf^{a} + N_b Πf^{b} = Πf^{min(a,b)} (N_a Πf^{a−min} + N_b Πf^{b−min}).
    fn add(&self, o: &Self) -> Self {
        let Some(((da, ea), (db, eb))) = self.both(o) else {
            return if self.is_zero() {
                o.clone()
            } else {
                self.clone()
            };
        };
        let mut e = [0i32; 4];
        let (mut ga, mut gb) = (da, db);
        for i in 0..4 {
            e[i] = ea[i].min(eb[i]);
            ga += (ea[i] - e[i]) as usize * FACTOR_DEGREES[i];
            gb += (eb[i] - e[i]) as usize * FACTOR_DEGREES[i];
        }
        Shape::form(ga.max(gb), e)
    }
    // N_a Πf^{a} · N_b Πf^{b} = N_a N_b Πf^{a+b}.
    fn mul(&self, o: &Self) -> Self {
        match self.both(o) {
            Some(((da, ea), (db, eb))) => Shape::form(da + db, [0, 1, 2, 3].map(|i| ea[i] + eb[i])),
            None => Shape::Zero,
        }
    }
    fn times(&self, q: &Rational) -> Self {
        if q.is_zero() {
            Shape::Zero
        } else {
            self.clone()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_factor_out_the_common_powers() {
        // 1/(1−t) + 1/(1+t) = 2/((1−t)(1+t)): numerator of degree ≤ 1 over both factors.
        let a = Shape::form(0, [-1, 0, 0, 0]);
        let b = Shape::form(0, [0, -1, 0, 0]);
        assert_eq!(a.add(&b), Shape::form(1, [-1, -1, 0, 0]));
        assert_eq!(a.mul(&b).recip(), Some(Shape::form(0, [1, 1, 0, 0])));
        assert_eq!(Shape::form(1, [0; 4]).recip(), None);
        // t/(1+t²)³ cleared: multiply by (1+t²)³, a polynomial of degree ≤ 1.
        assert_eq!(
            Shape::form(1, [0, 0, -3, 0]).cleared(),
            Some(([0, 0, 3, 0], 1))
        );
        // (1−t)² t: nothing to clear, degree ≤ 3.
        assert_eq!(
            Shape::form(1, [2, 0, 0, 0]).cleared(),
            Some(([0, 0, 0, 0], 3))
        );
    }
}
