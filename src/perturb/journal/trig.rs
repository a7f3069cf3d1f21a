//! Trigonometric polynomials: the coefficients of the small-eccentricity expansion of the
//! journal bearing (over $\mathbb{Q}$), and the same algebra over any [`Coefficient`] ring (the
//! degree bounds of [`super::sommerfeld`] run the exact recursion on shapes of rational
//! functions).

use crate::exact::{Integer, Rational};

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
    /// The product of two trigonometric polynomials over this ring; a ring with a cheaper
    /// route than summing coefficient products one by one overrides it.
    fn trig_mul(a: &TrigPoly<Self>, b: &TrigPoly<Self>) -> TrigPoly<Self> {
        let half = Rational::ratio(1, 2);
        let (mut cos, mut sin) = (Vec::new(), Vec::new());
        products(
            a.parts(),
            b.parts(),
            Self::is_zero,
            |x, y, to_sin, at, negative| {
                let mut v = x.mul(y).times(&half);
                if negative {
                    v = v.times(&Rational::from(-1));
                }
                add_at(if to_sin { &mut sin } else { &mut cos }, at, &v);
            },
        );
        trim(&mut cos);
        trim(&mut sin);
        TrigPoly { cos, sin }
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
    /// Fraction-free: both factors over their common denominators, the products summed as
    /// integers, and one normalisation per coefficient of the result (summing rationals one
    /// by one cost a gcd per product, most of a journal derivation).
    fn trig_mul(a: &TrigPoly<Self>, b: &TrigPoly<Self>) -> TrigPoly<Self> {
        let cleared = |p: &TrigPoly<Self>| {
            let mut den = Integer::one();
            for c in p.cos.iter().chain(&p.sin).filter(|c| !c.is_zero()) {
                den = den.lcm(c.denom());
            }
            let ints = |v: &[Rational]| -> Vec<Integer> {
                v.iter()
                    .map(|c| c.numer() * &den.div_exact(c.denom()))
                    .collect()
            };
            ([ints(&p.cos), ints(&p.sin)], den)
        };
        let ((x, dx), (y, dy)) = (cleared(a), cleared(b));
        let len = a.degree() + b.degree() + 1;
        let (mut cos, mut sin) = (vec![Integer::zero(); len], vec![Integer::zero(); len]);
        products(
            [&x[0], &x[1]],
            [&y[0], &y[1]],
            Integer::is_zero,
            |u, v, to_sin, at, negative| {
                let target = if to_sin { &mut sin[at] } else { &mut cos[at] };
                let p = u * v;
                if negative {
                    *target -= &p;
                } else {
                    *target += &p;
                }
            },
        );
        // Each sum is twice the coefficient (the halves of the product formulas).
        let den = &(&dx * &dy) * &Integer::from(2);
        let back = |v: Vec<Integer>| -> Vec<Rational> {
            v.into_iter()
                .map(|n| Rational::new(n, den.clone()))
                .collect()
        };
        let mut r = TrigPoly {
            cos: back(cos),
            sin: back(sin),
        };
        trim(&mut r.cos);
        trim(&mut r.sin);
        r
    }
}

/// Every product of a harmonic of $a$ with one of $b$ (each given as `[cos, sin]`
/// coefficients), with where its half lands:
/// $\cos m\cos n = \tfrac12[\cos(m-n) + \cos(m+n)]$,
/// $\cos m\sin n = \tfrac12[\sin(n+m) + \sin(n-m)]$,
/// $\sin m\sin n = \tfrac12[\cos(m-n) - \cos(m+n)]$, with $\sin(-k) = -\sin k$ and
/// $\sin 0 = 0$. `emit(x, y, to_sin, index, negative)` receives each half-product's
/// destination. The element type is free, so that the rational product runs on cleared
/// integers.
fn products<E>(
    a: [&[E]; 2],
    b: [&[E]; 2],
    is_zero: impl Fn(&E) -> bool,
    mut emit: impl FnMut(&E, &E, bool, usize, bool),
) {
    fn nonzero<'v, E>(v: &'v [E], is_zero: &impl Fn(&E) -> bool) -> Vec<(usize, &'v E)> {
        v.iter().enumerate().filter(|(_, x)| !is_zero(x)).collect()
    }
    let (ac, as_) = (nonzero(a[0], &is_zero), nonzero(a[1], &is_zero));
    let (bc, bs) = (nonzero(b[0], &is_zero), nonzero(b[1], &is_zero));
    let mut sin_at = |x: &E, y: &E, k: i64, negative: bool| match k.signum() {
        1 => emit(x, y, true, k as usize, negative),
        -1 => emit(x, y, true, (-k) as usize, !negative),
        _ => {}
    };
    for &(m, x) in &ac {
        for &(n, y) in &bs {
            sin_at(x, y, (n + m) as i64, false);
            sin_at(x, y, n as i64 - m as i64, false);
        }
    }
    for &(m, x) in &as_ {
        for &(n, y) in &bc {
            sin_at(x, y, (m + n) as i64, false);
            sin_at(x, y, m as i64 - n as i64, false);
        }
    }
    for &(m, x) in &ac {
        for &(n, y) in &bc {
            emit(x, y, false, m.abs_diff(n), false);
            emit(x, y, false, m + n, false);
        }
    }
    for &(m, x) in &as_ {
        for &(n, y) in &bs {
            emit(x, y, false, m.abs_diff(n), false);
            emit(x, y, false, m + n, true);
        }
    }
}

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
    /// The cosine and sine coefficients, for [`products`].
    fn parts(&self) -> [&[C]; 2] {
        [&self.cos, &self.sin]
    }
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
        C::trig_mul(self, o)
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A rational polynomial whose coefficients have unrelated denominators and both signs.
    fn sample(seed: i64, degree: usize) -> TrigPoly {
        let mut p = TrigPoly::zero();
        for n in 0..=degree {
            let c = Rational::ratio((seed * 7 + n as i64 * 13) % 29 - 14, 3 + n as i64 * seed);
            let s = Rational::ratio((seed * 5 + n as i64 * 11) % 23 - 11, 5 + 2 * n as i64);
            p = p.add(&TrigPoly::cos(n, c));
            if n > 0 {
                p = p.add(
                    &TrigPoly::cos(n, s)
                        .derivative()
                        .times(&Rational::ratio(-1, n as i64)),
                );
            }
        }
        p
    }

    #[test]
    fn fraction_free_product_is_the_product_of_the_values() {
        // The rational override against the generic sum of products, exactly, and both
        // against the pointwise product of values.
        for (i, j) in [(1, 2), (3, 5), (4, 4)] {
            let (a, b) = (sample(i, 2 + i as usize), sample(j, 1 + j as usize));
            let fast = a.mul(&b);
            let half = Rational::ratio(1, 2);
            let (mut cos, mut sin) = (Vec::new(), Vec::new());
            products(
                a.parts(),
                b.parts(),
                Rational::is_zero,
                |x, y, to_sin, at, neg| {
                    let v = &(x * y) * &half;
                    let v = if neg { -v } else { v };
                    add_at(if to_sin { &mut sin } else { &mut cos }, at, &v);
                },
            );
            trim(&mut cos);
            trim(&mut sin);
            assert_eq!(fast, TrigPoly { cos, sin });
            for theta in [0.3, 1.7, -2.9] {
                let (x, y, z) = (a.eval(theta), b.eval(theta), fast.eval(theta));
                assert!(
                    (z - x * y).abs() < 1e-12 * (1.0 + (x * y).abs()),
                    "{z} vs {}",
                    x * y
                );
            }
        }
        // cos²θ + sin²θ = 1 exactly.
        let c = TrigPoly::cos(1, Rational::one());
        let s = c.derivative().times(&Rational::from(-1));
        assert_eq!(
            c.mul(&c).add(&s.mul(&s)),
            TrigPoly::constant(Rational::one())
        );
    }
}
