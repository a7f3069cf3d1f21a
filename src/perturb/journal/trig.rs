//! Trigonometric polynomials: the coefficients of the small-eccentricity expansion of the
//! journal bearing (over $\mathbb{Q}$), and the same algebra over any [`Coefficient`] ring (the
//! degree bounds of [`super::sommerfeld`] run the exact recursion on shapes of rational
//! functions).

use crate::exact::Rational;

/// What the coefficients of a [`TrigPoly`] must do: a commutative ring with rational scalars.
pub trait Coefficient: Clone + PartialEq + std::fmt::Debug {
    fn zero() -> Self;
    /// Whether this is the zero of the ring (for a shape: structurally zero).
    fn is_zero(&self) -> bool;
    // a + b
    fn add(&self, o: &Self) -> Self;
    // a · b
    fn mul(&self, o: &Self) -> Self;
    // q · a for a rational constant q
    fn times(&self, q: &Rational) -> Self;
    fn add_assign(&mut self, o: &Self) {
        *self = self.add(o);
    }
}

impl Coefficient for Rational {
    fn zero() -> Self {
        Rational::zero()
    }
    fn is_zero(&self) -> bool {
        Rational::is_zero(self)
    }
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
    fn times(&self, q: &Rational) -> Self {
        self * q
    }
    fn add_assign(&mut self, o: &Self) {
        *self += o;
    }
}

/// $f(\theta) = \sum_{n\ge0} a_n \cos n\theta + \sum_{n\ge1} b_n \sin n\theta$, exact.
///
/// Trailing zeros are trimmed, so equal polynomials compare equal.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TrigPoly<C = Rational> {
    cos: Vec<C>,
    /// `sin[0]` is always zero.
    sin: Vec<C>,
}

impl<C> Default for TrigPoly<C> {
    fn default() -> Self {
        TrigPoly {
            cos: Vec::new(),
            sin: Vec::new(),
        }
    }
}

fn trim<C: Coefficient>(v: &mut Vec<C>) {
    while v.last().is_some_and(C::is_zero) {
        v.pop();
    }
}

fn add_at<C: Coefficient>(v: &mut Vec<C>, i: usize, x: &C) {
    if v.len() <= i {
        v.resize(i + 1, C::zero());
    }
    v[i].add_assign(x);
}

impl<C: Coefficient> TrigPoly<C> {
    pub fn zero() -> Self {
        TrigPoly::default()
    }
    /// The constant $c$.
    pub fn constant(c: C) -> Self {
        let mut t = TrigPoly {
            cos: vec![c],
            sin: Vec::new(),
        };
        trim(&mut t.cos);
        t
    }
    /// $c \cos n\theta$.
    pub fn cos(n: usize, c: C) -> Self {
        let mut cos = vec![C::zero(); n + 1];
        cos[n] = c;
        let mut t = TrigPoly {
            cos,
            sin: Vec::new(),
        };
        trim(&mut t.cos);
        t
    }
    pub fn is_zero(&self) -> bool {
        self.cos.is_empty() && self.sin.is_empty()
    }
    /// $a_n$.
    pub fn cos_coeff(&self, n: usize) -> C {
        self.cos.get(n).cloned().unwrap_or_else(C::zero)
    }
    /// $b_n$.
    pub fn sin_coeff(&self, n: usize) -> C {
        self.sin.get(n).cloned().unwrap_or_else(C::zero)
    }
    /// The mean $\frac{1}{2\pi}\int_0^{2\pi} f\,d\theta = a_0$.
    pub fn mean(&self) -> C {
        self.cos_coeff(0)
    }
    pub fn degree(&self) -> usize {
        self.cos.len().max(self.sin.len()).saturating_sub(1)
    }
    pub fn add(&self, o: &Self) -> Self {
        let mut r = self.clone();
        for (i, x) in o.cos.iter().enumerate() {
            add_at(&mut r.cos, i, x);
        }
        for (i, x) in o.sin.iter().enumerate() {
            add_at(&mut r.sin, i, x);
        }
        trim(&mut r.cos);
        trim(&mut r.sin);
        r
    }
    /// $c f$ for a ring element $c$.
    pub fn scale(&self, q: &C) -> Self {
        if q.is_zero() {
            return TrigPoly::zero();
        }
        TrigPoly {
            cos: self.cos.iter().map(|x| x.mul(q)).collect(),
            sin: self.sin.iter().map(|x| x.mul(q)).collect(),
        }
    }
    /// $q f$ for a rational constant $q$.
    pub fn times(&self, q: &Rational) -> Self {
        if q.is_zero() {
            return TrigPoly::zero();
        }
        TrigPoly {
            cos: self.cos.iter().map(|x| x.times(q)).collect(),
            sin: self.sin.iter().map(|x| x.times(q)).collect(),
        }
    }
    /// The product, by $\cos m\cos n = \tfrac12[\cos(m-n) + \cos(m+n)]$ and its siblings.
    pub fn mul(&self, o: &Self) -> Self {
        let half = Rational::ratio(1, 2);
        let mut cos = Vec::new();
        let mut sin = Vec::new();
        let minus = Rational::from(-1);
        let sin_at = |k: i64, x: &C, sin: &mut Vec<C>| {
            // sin(−k) = −sin k; sin 0 = 0.
            match k.signum() {
                1 => add_at(sin, k as usize, x),
                -1 => add_at(sin, (-k) as usize, &x.times(&minus)),
                _ => {}
            }
        };
        for (m, a) in self.cos.iter().enumerate() {
            if a.is_zero() {
                continue;
            }
            let ah = a.times(&half);
            for (n, c) in o.cos.iter().enumerate() {
                if c.is_zero() {
                    continue;
                }
                let x = ah.mul(c);
                add_at(&mut cos, m.abs_diff(n), &x);
                add_at(&mut cos, m + n, &x);
            }
            for (n, d) in o.sin.iter().enumerate() {
                if d.is_zero() {
                    continue;
                }
                // cos m sin n = ½[sin(n+m) + sin(n−m)].
                let x = ah.mul(d);
                sin_at((n + m) as i64, &x, &mut sin);
                sin_at(n as i64 - m as i64, &x, &mut sin);
            }
        }
        for (m, b) in self.sin.iter().enumerate() {
            if b.is_zero() {
                continue;
            }
            let bh = b.times(&half);
            for (n, c) in o.cos.iter().enumerate() {
                if c.is_zero() {
                    continue;
                }
                let x = bh.mul(c);
                sin_at((m + n) as i64, &x, &mut sin);
                sin_at(m as i64 - n as i64, &x, &mut sin);
            }
            for (n, d) in o.sin.iter().enumerate() {
                if d.is_zero() {
                    continue;
                }
                // sin m sin n = ½[cos(m−n) − cos(m+n)].
                let x = bh.mul(d);
                add_at(&mut cos, m.abs_diff(n), &x);
                add_at(&mut cos, m + n, &x.times(&minus));
            }
        }
        trim(&mut cos);
        trim(&mut sin);
        TrigPoly { cos, sin }
    }
    /// $f'(\theta)$.
    pub fn derivative(&self) -> Self {
        let mut cos = Vec::new();
        let mut sin = Vec::new();
        for (n, a) in self.cos.iter().enumerate().skip(1) {
            add_at(&mut sin, n, &a.times(&Rational::from(-(n as i64))));
        }
        for (n, b) in self.sin.iter().enumerate().skip(1) {
            add_at(&mut cos, n, &b.times(&Rational::from(n as i64)));
        }
        trim(&mut cos);
        trim(&mut sin);
        TrigPoly { cos, sin }
    }
    /// The zero-mean antiderivative of $f - a_0$ (the mean is dropped: callers have fixed it to zero).
    pub fn antiderivative(&self) -> Self {
        let mut cos = Vec::new();
        let mut sin = Vec::new();
        for (n, a) in self.cos.iter().enumerate().skip(1) {
            add_at(&mut sin, n, &a.times(&Rational::ratio(1, n as i64)));
        }
        for (n, b) in self.sin.iter().enumerate().skip(1) {
            add_at(&mut cos, n, &b.times(&Rational::ratio(-1, n as i64)));
        }
        trim(&mut cos);
        trim(&mut sin);
        TrigPoly { cos, sin }
    }
}

impl TrigPoly {
    /// $f(\theta)$ in floating point.
    pub fn eval(&self, theta: f64) -> f64 {
        let c: f64 = self
            .cos
            .iter()
            .enumerate()
            .map(|(n, a)| a.to_f64() * (n as f64 * theta).cos())
            .sum();
        let s: f64 = self
            .sin
            .iter()
            .enumerate()
            .map(|(n, b)| b.to_f64() * (n as f64 * theta).sin())
            .sum();
        c + s
    }
}
