//! Univariate polynomials over $\mathbb{Q}$, stored fraction-free.

use super::integer::Integer;
use super::kronecker;
use super::rational::Rational;

/// A polynomial $P(y) = c \cdot \sum_i a_i y^i$ over $\mathbb{Q}$.
///
/// Stored as a rational *content* $c$ times a *primitive* integer polynomial (coefficients
/// $a_i \in \mathbb{Z}$ with $\gcd_i a_i = 1$ and positive leading coefficient). The form is
/// canonical, and by Gauss's lemma the product of primitive polynomials is primitive, so a
/// product costs one integer polynomial product and no gcd at all: the reason for this
/// representation. The zero polynomial has no coefficients and content $0$.
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct Poly {
    content: Rational,
    prim: Vec<Integer>,
}

impl Default for Poly {
    fn default() -> Self {
        Poly::zero()
    }
}

impl Poly {
    pub fn zero() -> Self {
        Poly {
            content: Rational::zero(),
            prim: Vec::new(),
        }
    }
    /// The constant $c$.
    pub fn constant(c: Rational) -> Self {
        Poly::monomial(c, 0)
    }
    /// $c\,y^k$.
    pub fn monomial(c: Rational, k: usize) -> Self {
        if c.is_zero() {
            return Poly::zero();
        }
        let mut prim = vec![Integer::zero(); k + 1];
        prim[k] = Integer::one();
        Poly { content: c, prim }
    }
    /// From coefficients $[a_0, a_1, \dots]$.
    pub fn from_coeffs(coeffs: &[Rational]) -> Self {
        let mut den = Integer::one();
        for c in coeffs {
            if !c.is_zero() {
                den = den.lcm(c.denom());
            }
        }
        let ints: Vec<Integer> = coeffs
            .iter()
            .map(|c| c.numer() * &den.div_exact(c.denom()))
            .collect();
        Poly::from_integer_scaled(ints, Rational::new(Integer::one(), den))
    }
    pub fn from_i64(coeffs: &[i64]) -> Self {
        let v: Vec<Rational> = coeffs.iter().map(|&c| Rational::from(c)).collect();
        Poly::from_coeffs(&v)
    }
    /// $s \cdot \sum_i a_i y^i$ for integers $a_i$, normalised.
    pub(crate) fn from_integer_scaled(mut a: Vec<Integer>, s: Rational) -> Self {
        while a.last().is_some_and(Integer::is_zero) {
            a.pop();
        }
        if a.is_empty() || s.is_zero() {
            return Poly::zero();
        }
        let mut g = Integer::zero();
        for x in &a {
            if !x.is_zero() {
                g = g.gcd(x);
                if g.is_one() {
                    break;
                }
            }
        }
        if a.last().is_some_and(Integer::is_negative) {
            g.neg_in_place();
        }
        if !g.is_one() {
            for x in a.iter_mut() {
                *x = x.div_exact(&g);
            }
        }
        Poly {
            content: &s * &Rational::from_integer(g),
            prim: a,
        }
    }
    pub fn is_zero(&self) -> bool {
        self.prim.is_empty()
    }
    /// Degree; `None` for the zero polynomial.
    pub fn degree(&self) -> Option<usize> {
        self.prim.len().checked_sub(1)
    }
    /// Number of stored coefficients (degree + 1, or 0).
    pub fn len(&self) -> usize {
        self.prim.len()
    }
    pub fn is_empty(&self) -> bool {
        self.prim.is_empty()
    }
    /// Index of the lowest non-zero coefficient; `None` for zero.
    pub fn valuation(&self) -> Option<usize> {
        self.prim.iter().position(|c| !c.is_zero())
    }
    /// The coefficient of $y^i$.
    pub fn coeff(&self, i: usize) -> Rational {
        match self.prim.get(i) {
            Some(a) if !a.is_zero() => &self.content * &Rational::from_integer(a.clone()),
            _ => Rational::zero(),
        }
    }
    /// All coefficients $[a_0, \dots, a_{\deg}]$.
    pub fn coeffs(&self) -> Vec<Rational> {
        (0..self.prim.len()).map(|i| self.coeff(i)).collect()
    }
    /// The content $c$ (sign included) and primitive part.
    pub fn content(&self) -> &Rational {
        &self.content
    }
    pub fn primitive(&self) -> &[Integer] {
        &self.prim
    }
    /// Largest number of bits in a primitive coefficient: a measure of the algebra's cost.
    pub fn max_bits(&self) -> u64 {
        self.prim.iter().map(Integer::bits).max().unwrap_or(0)
    }

    /// $P(y) + Q(y)$.
    pub fn add(&self, other: &Poly) -> Poly {
        self.linear_combination(&Rational::one(), other, &Rational::one())
    }
    /// $P(y) - Q(y)$.
    pub fn sub(&self, other: &Poly) -> Poly {
        self.linear_combination(&Rational::one(), other, &-Rational::one())
    }
    /// $\alpha P + \beta Q$, with one integer pass: both contents are brought to a common
    /// denominator and the shared factor of the two integer multipliers is pulled out first.
    pub fn linear_combination(&self, alpha: &Rational, other: &Poly, beta: &Rational) -> Poly {
        if self.is_zero() || alpha.is_zero() {
            return other.scale(beta);
        }
        if other.is_zero() || beta.is_zero() {
            return self.scale(alpha);
        }
        let ca = alpha * &self.content;
        let cb = beta * &other.content;
        let l = ca.denom().lcm(cb.denom());
        let ma = ca.numer() * &l.div_exact(ca.denom());
        let mb = cb.numer() * &l.div_exact(cb.denom());
        let g = ma.gcd(&mb);
        let (ma, mb) = (ma.div_exact(&g), mb.div_exact(&g));
        let n = self.prim.len().max(other.prim.len());
        let mut out = Vec::with_capacity(n);
        for i in 0..n {
            let mut v = match self.prim.get(i) {
                Some(a) if !a.is_zero() => a * &ma,
                _ => Integer::zero(),
            };
            if let Some(b) = other.prim.get(i) {
                if !b.is_zero() {
                    v += &(b * &mb);
                }
            }
            out.push(v);
        }
        Poly::from_integer_scaled(out, Rational::new(g, l))
    }
    /// $\lambda P$.
    pub fn scale(&self, lambda: &Rational) -> Poly {
        if lambda.is_zero() || self.is_zero() {
            return Poly::zero();
        }
        Poly {
            content: &self.content * lambda,
            prim: self.prim.clone(),
        }
    }
    pub fn neg(&self) -> Poly {
        self.scale(&-Rational::one())
    }
    /// $P \cdot Q$: one primitive integer product (Gauss's lemma keeps it primitive).
    pub fn mul(&self, other: &Poly) -> Poly {
        if self.is_zero() || other.is_zero() {
            return Poly::zero();
        }
        Poly {
            content: &self.content * &other.content,
            prim: kronecker::mul(&self.prim, &other.prim),
        }
    }
    /// $\sum_i w_i P_i Q_i$, normalised once at the end (see [`kronecker::dot`]).
    pub fn dot(terms: &[(&Poly, &Poly, &Rational)]) -> Poly {
        let Some((live, multipliers, l)) = Poly::dot_multipliers(terms) else {
            return Poly::zero();
        };
        let int_terms: Vec<(&[Integer], &[Integer], &Integer)> = live
            .iter()
            .zip(&multipliers)
            .map(|(&i, m)| (terms[i].0.prim.as_slice(), terms[i].1.prim.as_slice(), m))
            .collect();
        Poly::from_integer_scaled(kronecker::dot(&int_terms), Rational::new(Integer::one(), l))
    }

    /// For $\sum_i w_i P_i Q_i$ over a common denominator $\ell$: the indices of the
    /// non-zero terms, their integer multipliers $m_i$ (so that the sum is
    /// $\ell^{-1}\sum_i m_i\,\mathrm{prim}(P_i)\,\mathrm{prim}(Q_i)$), and $\ell$.
    pub(crate) fn dot_multipliers(
        terms: &[(&Poly, &Poly, &Rational)],
    ) -> Option<(Vec<usize>, Vec<Integer>, Integer)> {
        let live: Vec<(usize, Rational)> = terms
            .iter()
            .enumerate()
            .filter(|(_, (p, q, w))| !p.is_zero() && !q.is_zero() && !w.is_zero())
            .map(|(i, (p, q, w))| (i, &(*w * &p.content) * &q.content))
            .collect();
        if live.is_empty() {
            return None;
        }
        let mut l = Integer::one();
        for (_, c) in &live {
            l = l.lcm(c.denom());
        }
        let multipliers = live
            .iter()
            .map(|(_, c)| c.numer() * &l.div_exact(c.denom()))
            .collect();
        Some((live.into_iter().map(|(i, _)| i).collect(), multipliers, l))
    }
    /// $y^k P(y)$.
    pub fn shift_up(&self, k: usize) -> Poly {
        if self.is_zero() {
            return Poly::zero();
        }
        let mut prim = vec![Integer::zero(); k];
        prim.extend(self.prim.iter().cloned());
        Poly {
            content: self.content.clone(),
            prim,
        }
    }
    /// $P(y)/y^k$; `None` unless $y^k$ divides $P$.
    pub fn shift_down(&self, k: usize) -> Option<Poly> {
        if self.is_zero() {
            return Some(Poly::zero());
        }
        if self.valuation().is_some_and(|v| v < k) {
            return None;
        }
        Some(Poly {
            content: self.content.clone(),
            prim: self.prim[k..].to_vec(),
        })
    }
    /// $dP/dy$.
    pub fn derivative(&self) -> Poly {
        if self.prim.len() <= 1 {
            return Poly::zero();
        }
        let d: Vec<Integer> = self.prim[1..]
            .iter()
            .enumerate()
            .map(|(i, a)| a * &Integer::from(i + 1))
            .collect();
        Poly::from_integer_scaled(d, self.content.clone())
    }
    /// $P(y_0)$ exactly.
    pub fn eval(&self, y: &Rational) -> Rational {
        let mut acc = Rational::zero();
        for a in self.prim.iter().rev() {
            acc = &(&acc * y) + &Rational::from_integer(a.clone());
        }
        &acc * &self.content
    }
    /// Coefficients as `f64` (each correctly rounded), lowest first.
    pub fn coeffs_f64(&self) -> Vec<f64> {
        self.coeffs().iter().map(Rational::to_f64).collect()
    }
}

impl std::fmt::Debug for Poly {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Poly{:?}", self.coeffs())
    }
}

/// The first `num.len()` coefficients of the power series $N(v)/D(v)$, from the coefficients of
/// $N$ and $D$ (as many of $D$ as of $N$; $D(0) \ne 0$): $q_n = (N_n - \sum_{j<n} q_jD_{n-j})/D_0$.
pub fn series_quotient(num: &[Rational], den: &[Rational]) -> Vec<Rational> {
    assert!(!den[0].is_zero(), "the series quotient needs D(0) ≠ 0");
    let mut q: Vec<Rational> = Vec::with_capacity(num.len());
    for n in 0..num.len() {
        let mut s = num[n].clone();
        for j in 0..n {
            s = &s - &(&q[j] * &den[n - j]);
        }
        q.push(&s / &den[0]);
    }
    q
}
