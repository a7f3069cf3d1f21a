//! Every order of the journal bearing exactly, through the Sommerfeld substitution.
//!
//! With $1 + \varepsilon\cos\theta = s^2/D$, $D = 1 - \varepsilon\cos\psi$, $s = \sqrt{1-\varepsilon^2}$
//! (so $\sin\theta = s\sin\psi/D$, $d\theta = s\,d\psi/D$), write $g = 1/h = (D/s^2)\,\gamma$ with
//! $\gamma = 1/(1 + \eta\,(D/s^2)\,p)$. Then $h^3p' = C - 6h$ becomes
//! $$\frac{dp}{d\psi} = C\,\frac{D^2}{s^5}\,\gamma^3 - 6\,\frac{D}{s^3}\,\gamma^2,\qquad
//!   \gamma_0 = 1,\quad \gamma_k = -\frac{D}{s^2}\sum_{j=1}^{k} p_{j-1}\gamma_{k-j},$$
//! so every $p_k$ is a trigonometric polynomial in $\psi$. The weight of $\int d\theta$ is
//! $s/D$, and $\int_0^{2\pi}\cos n\psi\,d\psi/D = 2\pi t^n/s$ with $t = \varepsilon/(1+s)$, so
//! volume conservation and the forces
//! $F_x = \int p'\sin\theta\,d\theta = \int \frac{dp}{d\psi}\,\frac{s\sin\psi}{D}\,d\psi$,
//! $F_z = -\int \frac{dp}{d\psi}\,\frac{\cos\psi - \varepsilon}{D}\,d\psi$ are finite sums.
//! With the rational parametrisation $\varepsilon = 2t/(1+t^2)$, $s = (1-t^2)/(1+t^2)$,
//! a rational $t$ makes every quantity of every order an exact rational (times $\pi$ for the forces).

use super::shape::Shape;
use super::surd::Quadratic;
use super::trig::{Coefficient, TrigPoly};
use crate::exact::{Poly, Rational};
use crate::notation::{Expr, Symbol};

/// Exact orders $0..=K$ at $\varepsilon = 2t/(1+t^2)$, $t \in \mathbb{Q} \cap (0, 1)$.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RationalPoint {
    pub t: Rational,
    pub eps: Rational,
    /// $C_k$.
    pub load: Vec<Rational>,
    /// $F_{x,k}/\pi$ (along the line of centres).
    pub force_x: Vec<Rational>,
    /// $F_{z,k}/\pi$ (across it).
    pub force_z: Vec<Rational>,
    /// $M_k/\pi$: the friction torque on the journal, $M = \int_0^{2\pi}(1/h - hp'/2)\,d\theta$
    /// (against its rotation; units $\mu\omega R^3/h_0$ per unit length).
    pub torque: Vec<Rational>,
    /// $M_{o,k}/\pi$: the torque on the outer cylinder about its own axis, in the journal's
    /// sense of rotation, $M_o = \int_0^{2\pi}(1/h + hp'/2)\,d\theta$.
    pub outer_torque: Vec<Rational>,
}

/// The numbers the recursion runs on: rationals at one $t$, or [`Shape`]s of functions of $t$.
trait Arithmetic: Coefficient {
    fn constant(q: Rational) -> Self;
    /// $1/x$; `None` where the arithmetic cannot divide by `x`.
    fn recip(&self) -> Option<Self>;
}

impl Arithmetic for Rational {
    fn constant(q: Rational) -> Self {
        q
    }
    fn recip(&self) -> Option<Self> {
        (!self.is_zero()).then(|| Rational::recip(self))
    }
}

impl Arithmetic for Shape {
    fn constant(q: Rational) -> Self {
        if q.is_zero() {
            Shape::Zero
        } else {
            Shape::form(0, [0; 4])
        }
    }
    fn recip(&self) -> Option<Self> {
        Shape::recip(self)
    }
}

/// The substitution's building blocks in one arithmetic: $t$, $\varepsilon$, $s$, $1+t^2$,
/// $t^4+4t^2+1$.
struct Substitution<C> {
    t: C,
    eps: C,
    s: C,
    one_plus_t2: C,
    quartic: C,
}

impl Substitution<Rational> {
    fn at(t: &Rational) -> Self {
        let one = Rational::one();
        let t2 = t * t;
        let one_plus_t2 = &one + &t2;
        Substitution {
            t: t.clone(),
            eps: &(&Rational::from(2) * t) / &one_plus_t2,
            s: &(&one - &t2) / &one_plus_t2,
            quartic: &(&t2 * &(&t2 + &Rational::from(4))) + &one,
            one_plus_t2,
        }
    }
}

impl Substitution<Shape> {
    /// $t$, $2t/(1+t^2)$, $(1-t)(1+t)/(1+t^2)$, and the two factors, as shapes.
    fn shapes() -> Self {
        Substitution {
            t: Shape::form(1, [0; 4]),
            eps: Shape::form(1, [0, 0, -1, 0]),
            s: Shape::form(0, [1, 1, -1, 0]),
            one_plus_t2: Shape::form(0, [0, 0, 1, 0]),
            quartic: Shape::form(0, [0, 0, 0, 1]),
        }
    }
}

/// The recursion's outputs in one arithmetic, and the identity it relies on.
struct Orders<C> {
    load: Vec<C>,
    force_x: Vec<C>,
    force_z: Vec<C>,
    /// $M_k/\pi$ and $M_{o,k}/\pi$ (see [`RationalPoint`]).
    torque: Vec<C>,
    outer_torque: Vec<C>,
    /// $\frac1{2\pi}\int w_3\,d\psi$ as computed and by its closed form
    /// $(t^4+4t^2+1)/((1+t^2)^2s^5)$ (the recursion divides by the latter).
    mean_w3: (C, C),
}

/// $\sum_n a_n t^n$: $\frac{s}{2\pi}\int_0^{2\pi} f\,d\psi/D$ for $f = \sum a_n\cos n\psi + \dots$.
fn weighted_mean<C: Arithmetic>(f: &TrigPoly<C>, t: &C) -> C {
    let mut acc = C::zero();
    let mut tn = C::constant(Rational::one());
    for n in 0..=f.degree() {
        acc.add_assign(&f.cos_coeff(n).mul(&tn));
        tn = tn.mul(t);
    }
    acc
}

fn sum_mul<C: Arithmetic>(terms: &[(&TrigPoly<C>, &TrigPoly<C>)]) -> TrigPoly<C> {
    terms
        .iter()
        .fold(TrigPoly::zero(), |acc, (a, b)| acc.add(&a.mul(b)))
}

/// $c \sin\psi$.
fn sin<C: Arithmetic>(c: &C) -> TrigPoly<C> {
    // sin ψ from the derivative of −cos ψ.
    TrigPoly::cos(1, c.times(&Rational::from(-1))).derivative()
}

/// Orders $0..=K$ of the recursion of the module docs, written once for both arithmetics.
/// `None` only where the arithmetic cannot divide ($s = 0$; a non-monomial divisor of a shape).
/// With `torques`, also the friction torques (empty otherwise: [`HigherOrders`] does not pay
/// for them).
fn recursion<C: Arithmetic>(
    sub: &Substitution<C>,
    orders: usize,
    torques: bool,
) -> Option<Orders<C>> {
    let one = || C::constant(Rational::one());
    let minus_one = Rational::from(-1);
    let s = &sub.s;
    let s2 = s.mul(s);
    let s3 = s2.mul(s);
    let s5 = s3.mul(&s2);
    let d = TrigPoly::constant(one()).add(&TrigPoly::cos(1, sub.eps.times(&minus_one)));
    let d_over_s2 = d.scale(&s2.recip()?);
    let w3 = d.mul(&d).scale(&s5.recip()?);
    let w2 = d.scale(&s3.recip()?);
    let sin1 = sin(s);
    let cos_minus_eps = TrigPoly::cos(1, one()).add(&TrigPoly::constant(sub.eps.times(&minus_one)));
    // (1/2π)∫ D² dψ = 1 + ε²/2 = (t⁴ + 4t² + 1)/(1 + t²)².
    let closed_mean_w3 = sub
        .quartic
        .mul(&sub.one_plus_t2.mul(&sub.one_plus_t2).recip()?)
        .mul(&s5.recip()?);
    let mean_w3_inverse = closed_mean_w3.recip()?;

    let mut gamma: Vec<TrigPoly<C>> = vec![TrigPoly::constant(one())];
    let mut gamma2: Vec<TrigPoly<C>> = Vec::new();
    let mut gamma3: Vec<TrigPoly<C>> = Vec::new();
    let mut p: Vec<TrigPoly<C>> = Vec::new();
    let (mut load, mut fx, mut fz) = (Vec::new(), Vec::new(), Vec::new());
    let (mut torque, mut outer_torque) = (Vec::new(), Vec::new());
    // (1/2π)∫ D γ²_k dψ, for ∫ dθ/h² = (1/s³)∫ D γ² dψ.
    let mut mean_d_gamma2: Vec<C> = Vec::new();
    let two_over_s = s.recip()?.times(&Rational::from(2));
    for k in 0..=orders {
        if k > 0 {
            let terms: Vec<_> = (1..=k).map(|j| (&p[j - 1], &gamma[k - j])).collect();
            gamma.push(d_over_s2.mul(&sum_mul(&terms)).times(&minus_one));
        }
        let g2: Vec<_> = (0..=k).map(|i| (&gamma[i], &gamma[k - i])).collect();
        gamma2.push(sum_mul(&g2));
        let g3: Vec<_> = (0..=k).map(|i| (&gamma2[i], &gamma[k - i])).collect();
        gamma3.push(sum_mul(&g3));
        // R = Σ_{i<k} C_i w3 γ³_{k−i} − 6 w2 γ²_k.
        let mut r = w2.mul(&gamma2[k]).times(&Rational::from(-6));
        for (i, c) in load.iter().enumerate() {
            r = r.add(&w3.mul(&gamma3[k - i]).scale(c));
        }
        let c = r.mean().mul(&mean_w3_inverse).times(&minus_one);
        let dp = r.add(&w3.scale(&c));
        let mut pk = dp.antiderivative();
        // ∫ p dθ = 0: shift by the weighted mean.
        let shift = weighted_mean(&pk, &sub.t);
        pk = pk.add(&TrigPoly::constant(shift.times(&minus_one)));
        fx.push(weighted_mean(&dp.mul(&sin1), &sub.t).mul(&two_over_s));
        fz.push(
            weighted_mean(&dp.mul(&cos_minus_eps), &sub.t)
                .mul(&two_over_s)
                .times(&minus_one),
        );
        load.push(c);
        p.push(pk);
        if !torques {
            continue;
        }
        // With hp' = C/h² − 6/h: 1/h − hp'/2 = 4/h − C/(2h²) and 1/h + hp'/2 = C/(2h²) − 2/h,
        // where ∫dθ/h = (1/s)∫γ dψ and ∫dθ/h² = (1/s³)∫Dγ² dψ: over π,
        // (2/s)·(4γ̄_k − Σᵢ Cᵢ·mean(Dγ²)_{k−i}/(2s²)) and (2/s)·(Σᵢ Cᵢ·mean(Dγ²)_{k−i}/(2s²) − 2γ̄_k).
        mean_d_gamma2.push(d.mul(&gamma2[k]).mean());
        let mut second = C::zero();
        for (i, c) in load.iter().enumerate() {
            second.add_assign(&c.mul(&mean_d_gamma2[k - i]));
        }
        let second = second.mul(&s2.recip()?).times(&Rational::ratio(1, 2));
        let first = gamma[k].mean();
        torque.push(
            first
                .times(&Rational::from(4))
                .add(&second.times(&minus_one))
                .mul(&two_over_s),
        );
        outer_torque.push(
            second
                .add(&first.times(&Rational::from(-2)))
                .mul(&two_over_s),
        );
    }
    Some(Orders {
        load,
        force_x: fx,
        force_z: fz,
        torque,
        outer_torque,
        mean_w3: (w3.mean(), closed_mean_w3),
    })
}

impl RationalPoint {
    /// Orders $0..=K$ in $\eta$ at the rational point $t$, $0 < t < 1$.
    ///
    /// # Panics
    /// At $t = \pm 1$ (contact, $s = 0$), outside the domain.
    pub fn derive(t: &Rational, orders: usize) -> Self {
        Self::derive_checked(t, orders, true).0
    }

    /// The orders and whether the closed form of $\bar w_3$ the recursion divides by equals
    /// the computed mean at this $t$.
    fn derive_checked(t: &Rational, orders: usize, torques: bool) -> (Self, bool) {
        let sub = Substitution::at(t);
        let o = recursion(&sub, orders, torques).expect("0 < t < 1: s ≠ 0");
        let identity = o.mean_w3.0 == o.mean_w3.1;
        (
            RationalPoint {
                t: t.clone(),
                eps: sub.eps,
                load: o.load,
                force_x: o.force_x,
                force_z: o.force_z,
                torque: o.torque,
                outer_torque: o.outer_torque,
            },
            identity,
        )
    }
}

/// A closed form $\pi^a\,N(t)/\prod_i D_i(t)^{m_i}$ in $t = \varepsilon/(1+\sqrt{1-\varepsilon^2})$,
/// with the $D_i$ among $1-t$, $1+t$, $1+t^2$, $t^4+4t^2+1$ (the factors of $s$, $\varepsilon$
/// and $2+\varepsilon^2$).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TFunction {
    pub pi_power: u32,
    pub numer: Poly,
    pub denom: Vec<(Poly, u32)>,
}

/// Interpolation nodes are $t_i = i/1024$.
const NODE_DENOMINATOR: i64 = 1024;

/// The candidate denominator factors.
pub(super) fn t_factors() -> Vec<Poly> {
    vec![
        Poly::from_i64(&[1, -1]),
        Poly::from_i64(&[1, 1]),
        Poly::from_i64(&[1, 0, 1]),
        Poly::from_i64(&[1, 0, 4, 0, 1]),
    ]
}

impl TFunction {
    pub fn eval(&self, t: &Rational) -> Rational {
        let mut v = self.numer.eval(t);
        for (d, m) in &self.denom {
            v = &v / &d.eval(t).pow(*m);
        }
        v
    }
    pub fn eval_f64(&self, t: f64) -> f64 {
        let h = |p: &Poly| p.coeffs_f64().iter().rev().fold(0.0, |a, c| a * t + c);
        let mut v = h(&self.numer);
        for (d, m) in &self.denom {
            v /= h(d).powi(*m as i32);
        }
        v * std::f64::consts::PI.powi(self.pi_power as i32)
    }
    /// Recovers $F$ from its exact values $F(t_i)$, given its [`Shape`]: with the shape's
    /// multiplier $\prod f_i^{m_i}$, $N = F\prod f_i^{m_i}$ is a polynomial of degree at most
    /// $D$ (the shape's bound), so Newton interpolation through the $D + 1$ nodes
    /// $t_i = i/1024$ determines it exactly. `confirm` further nodes re-check the whole chain
    /// (their divided differences must vanish); `None` if one does not — a bug in the bound.
    /// Returns the closed form and $D$.
    pub fn reconstruct(
        f: &dyn Fn(&Rational) -> Rational,
        pi_power: u32,
        shape: &Shape,
        confirm: usize,
    ) -> Option<(TFunction, usize)> {
        let factors = t_factors();
        let (exponents, bound) = shape.cleared()?;
        let q = |t: &Rational| -> Rational {
            factors
                .iter()
                .zip(exponents)
                .fold(Rational::one(), |acc, (d, m)| &acc * &d.eval(t).pow(m))
        };
        // Nodes t_i = i/NODE_DENOMINATOR, the same for every function, so that callers can
        // share one exact solve per node.
        let big = NODE_DENOMINATOR;
        if bound + confirm + 1 >= big as usize {
            return None;
        }
        let mut xs: Vec<Rational> = Vec::new();
        let mut table: Vec<Rational> = Vec::new(); // the current diagonal of divided differences
        let mut coeffs: Vec<Rational> = Vec::new(); // Newton coefficients
        for i in 1..=(bound + confirm + 1) as i64 {
            let x = Rational::ratio(i, big);
            let mut v = &f(&x) * &q(&x);
            // Update the divided-difference diagonal with the new node.
            let mut diag = vec![v.clone()];
            for (k, prev) in table.iter().enumerate() {
                v = &(&v - prev) / &(&x - &xs[xs.len() - 1 - k]);
                diag.push(v.clone());
            }
            xs.push(x);
            let top = diag.last().cloned().unwrap_or_else(Rational::zero);
            table = diag;
            if coeffs.len() > bound && !top.is_zero() {
                return None;
            }
            coeffs.push(top);
        }
        coeffs.truncate(bound + 1);
        // Newton form → monomials: N = c₀ + (t − x₀)(c₁ + (t − x₁)(c₂ + …)).
        let mut n = Poly::zero();
        for k in (0..coeffs.len()).rev() {
            let lin = Poly::from_coeffs(&[-&xs[k], Rational::one()]);
            n = n.mul(&lin).add(&Poly::constant(coeffs[k].clone()));
        }
        let mut denom = Vec::new();
        for (d, m) in factors.into_iter().zip(exponents) {
            let mut m = m;
            while m > 0 {
                match super::eccentricity::div_exact(&n, &d) {
                    Some(r) => {
                        n = r;
                        m -= 1;
                    }
                    None => break,
                }
            }
            if m > 0 {
                denom.push((d, m));
            }
        }
        Some((
            TFunction {
                pi_power,
                numer: n,
                denom,
            },
            bound,
        ))
    }
}

/// $t(\varepsilon) = \varepsilon/(1+\sqrt{1-\varepsilon^2}) = \varepsilon/2 + \varepsilon^3/8 + \dots$
/// through $\varepsilon^K$, exactly: the root of $\varepsilon t^2 - 2t + \varepsilon = 0$ at the origin.
fn t_series(order: usize) -> Vec<Rational> {
    // t satisfies ε t² − 2t + ε = 0, i.e. t = (ε + ε t²)/2; iterate to a fixed point.
    let mut t = vec![Rational::zero(); order + 1];
    for _ in 0..=order {
        let t2 = series_mul(&t, &t, order);
        let mut next = vec![Rational::zero(); order + 1];
        let half = Rational::ratio(1, 2);
        if order >= 1 {
            next[1] = half.clone();
        }
        for n in 0..order {
            next[n + 1] += &(&t2[n] * &half);
        }
        t = next;
    }
    t
}

fn series_mul(a: &[Rational], b: &[Rational], order: usize) -> Vec<Rational> {
    let mut c = vec![Rational::zero(); order + 1];
    for (i, x) in a.iter().enumerate().take(order + 1) {
        if x.is_zero() {
            continue;
        }
        for (j, y) in b.iter().enumerate().take(order + 1 - i) {
            c[i + j] += &(x * y);
        }
    }
    c
}

fn series_of_poly(p: &Poly, t: &[Rational], order: usize) -> Vec<Rational> {
    // Horner in the series ring.
    let mut acc = vec![Rational::zero(); order + 1];
    for c in p.coeffs().iter().rev() {
        acc = series_mul(&acc, t, order);
        acc[0] += c;
    }
    acc
}

fn series_recip(a: &[Rational]) -> Vec<Rational> {
    let mut q = vec![Rational::zero(); a.len()];
    q[0] = a[0].recip();
    for n in 1..a.len() {
        let mut acc = Rational::zero();
        for k in 1..=n {
            acc += &(&a[k] * &q[n - k]);
        }
        q[n] = -&(&acc / &a[0]);
    }
    q
}

impl TFunction {
    /// The value at $\varepsilon$ in floating point, with $1 - t = (s + 1 - \varepsilon)/(1 + s)$
    /// formed without cancellation near contact.
    pub fn eval_eps(&self, eps: f64) -> f64 {
        let s = ((1.0 - eps) * (1.0 + eps)).sqrt();
        let t = eps / (1.0 + s);
        let one_minus_t = (s + (1.0 - eps)) / (1.0 + s);
        let h = |p: &Poly| p.coeffs_f64().iter().rev().fold(0.0, |a, c| a * t + c);
        let mut v = h(&self.numer);
        for (d, m) in &self.denom {
            let dv = if *d == Poly::from_i64(&[1, -1]) {
                one_minus_t
            } else {
                h(d)
            };
            v /= dv.powi(*m as i32);
        }
        v * std::f64::consts::PI.powi(self.pi_power as i32)
    }
    /// Taylor coefficients in $\varepsilon$ of $F/\pi^a$ through $\varepsilon^K$, exact.
    pub fn taylor(&self, order: usize) -> Vec<Rational> {
        let t = t_series(order);
        let mut v = series_of_poly(&self.numer, &t, order);
        for (d, m) in &self.denom {
            let r = series_recip(&series_of_poly(d, &t, order));
            for _ in 0..*m {
                v = series_mul(&v, &r, order);
            }
        }
        v
    }
    /// $F \sim K(1-\varepsilon)^{-m/2}$ as $\varepsilon \to 1$, where $m$ is the power of $1-t$
    /// and $1 - t \sim \sqrt{2(1-\varepsilon)}$: $K = \pi^a N(1)/\prod_{D_i \ne 1-t} D_i(1)^{m_i}\,2^{-m/2}$,
    /// returned as $(q, \sqrt2\text{?}, -m/2)$ with $K = q\,\pi^a\sqrt2^{[\cdot]}$.
    pub fn contact_asymptote(&self) -> (Rational, bool, Rational) {
        let one = Rational::one();
        let mut q = self.numer.eval(&one);
        let mut m = 0u32;
        for (d, k) in &self.denom {
            if *d == Poly::from_i64(&[1, -1]) {
                m = *k;
            } else {
                q = &q / &d.eval(&one).pow(*k);
            }
        }
        let sqrt2 = m % 2 == 1;
        let half = if sqrt2 { m.div_ceil(2) } else { m / 2 };
        (
            &q / &Rational::from(2).pow(half),
            sqrt2,
            Rational::ratio(-(m as i64), 2),
        )
    }
    /// The closed form as a formula in `var` (the Sommerfeld variable [`SOMMERFELD_T`]), in the
    /// form the paper would write: $c\,\pi^a N(t)/\prod_i D_i(t)^{m_i}$, $N$ primitive.
    pub fn to_expr(&self, var: &Symbol) -> Expr {
        if self.numer.is_zero() {
            return Expr::zero();
        }
        let poly =
            |c: &[Rational]| {
                Expr::sum(c.iter().enumerate().map(|(k, a)| {
                    Expr::rational(a) * Expr::powi(Expr::symbol(var.clone()), k as i64)
                }))
            };
        let primitive: Vec<Rational> = self
            .numer
            .primitive()
            .iter()
            .map(|a| Rational::from_integer(a.clone()))
            .collect();
        let mut factors = vec![
            Expr::rational(self.numer.content()),
            Expr::powi(Expr::Pi, i64::from(self.pi_power)),
            poly(&primitive),
        ];
        // The candidate factors (1 − t, 1 + t, 1 + t², 1 + 4t² + t⁴) are written as they are.
        for (d, m) in &self.denom {
            factors.push(Expr::powi(poly(&d.coeffs()), -i64::from(*m)));
        }
        Expr::product(factors)
    }

    /// The exact value at $\varepsilon^2 = u \in [0, 1)$, divided by $\varepsilon$ where the
    /// form is odd in $t$: $(k, F/(\pi^a\varepsilon^k))$ with $k \in \{0, 1\}$, an element of
    /// $\mathbb Q(s)$, $s = \sqrt{1-u}$ (since $t^2 = u/(1+s)^2$, $t/\varepsilon = 1/(1+s)$).
    /// `None` if numerator or denominator mixes even and odd powers of $t$ (never for
    /// $F_{t,2}$, $C_2$, $F_{r,3}$, whose denominators pair $1 - t$ with $1 + t$).
    pub fn reduced_at_square(&self, u: &Rational) -> Option<(u32, Quadratic)> {
        let parity = |p: &Poly| -> Option<(usize, Poly)> {
            let c = p.coeffs();
            let k = c.iter().position(|x| !x.is_zero())? % 2;
            if c.iter()
                .enumerate()
                .any(|(i, x)| i % 2 != k && !x.is_zero())
            {
                return None;
            }
            // P(t) = t^k A(t²).
            Some((
                k,
                Poly::from_coeffs(&c.iter().skip(k).step_by(2).cloned().collect::<Vec<_>>()),
            ))
        };
        let mut d = Poly::constant(Rational::one());
        for (f, m) in &self.denom {
            for _ in 0..*m {
                d = d.mul(f);
            }
        }
        let (kn, a) = parity(&self.numer)?;
        let (kd, b) = parity(&d)?;
        let k = kn.checked_sub(kd)?;
        let s = Quadratic::sqrt_of(&(&Rational::one() - u));
        let one = Quadratic::rational(Rational::one(), &s.r);
        let tau = one.add(&s).recip()?;
        let t2 = tau.mul(&tau).scale(u);
        let mut v = Quadratic::eval(&a, &t2).mul(&Quadratic::eval(&b, &t2).recip()?);
        if k == 1 {
            v = v.mul(&tau);
        }
        Some((k as u32, v))
    }
}

/// The Sommerfeld variable of the closed forms of orders 2 and 3.
pub const SOMMERFELD_T: Symbol = Symbol::fixed(
    "t",
    "t",
    "t",
    "Sommerfeld variable t = epsilon/(1 + sqrt(1 - epsilon^2))",
);

/// The orders beyond the first in closed form: $F_{t,2}$, $C_2$, $F_{r,3}$ as functions of
/// $t$, each derived from exact values at rational $t$ and a proved degree bound.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HigherOrders {
    pub force_t2: TFunction,
    pub load2: TFunction,
    pub force_r3: TFunction,
    /// The proved bounds $D$ on the degrees of the cleared numerators of $F_{t,2}$, $C_2$,
    /// $F_{r,3}$ (from [`Shape`]s), each interpolated through $D + 1$ exact values.
    pub degree_bounds: [usize; 3],
    /// Further exact values each closed form reproduces (a check of the chain, not needed for
    /// the proof).
    pub confirmed_at: usize,
}

/// Nodes beyond the degree bound at which every closed form is re-checked.
const CONFIRM: usize = 2;

/// The exact solves at rational nodes $t$ that the reconstructions share (one solve per node
/// serves every closed form), and the proof of the identity the rational recursion divides by:
/// $\overline{w_3} = (t^4+4t^2+1)/((1+t^2)^2 s^5)$ holds at every node solved, and its two
/// sides differ by a function whose cleared numerator has degree at most `identity_bound`
/// (from the [`Shape`] recursion), so agreement at more nodes than that proves it for every t.
struct CheckedNodes {
    order: usize,
    torques: bool,
    identity_bound: usize,
    identity_ok: std::cell::Cell<bool>,
    cache: std::cell::RefCell<std::collections::HashMap<Rational, RationalPoint>>,
}

impl CheckedNodes {
    fn new(shapes: &Orders<Shape>, order: usize, torques: bool) -> Self {
        let identity_bound = shapes
            .mean_w3
            .0
            .add(&shapes.mean_w3.1.times(&Rational::from(-1)))
            .cleared()
            .map_or(0, |(_, d)| d);
        CheckedNodes {
            order,
            torques,
            identity_bound,
            identity_ok: std::cell::Cell::new(true),
            cache: Default::default(),
        }
    }

    fn at(&self, t: &Rational) -> RationalPoint {
        self.cache
            .borrow_mut()
            .entry(t.clone())
            .or_insert_with(|| {
                let (p, ok) = RationalPoint::derive_checked(t, self.order, self.torques);
                self.identity_ok.set(self.identity_ok.get() && ok);
                p
            })
            .clone()
    }

    /// Solves the nodes $t_i = i/1024$, $i = 1..=n$, that the reconstructions of `shapes`
    /// will ask for (and enough for the identity), split over the cores: each node is an
    /// independent exact solve, the whole cost of a closed form.
    fn prefetch(&self, shapes: &[&Shape]) {
        let needed = shapes
            .iter()
            .filter_map(|s| s.cleared().map(|(_, bound)| bound + CONFIRM + 1))
            .chain([self.identity_bound + 1])
            .max()
            .unwrap_or(0)
            .min(NODE_DENOMINATOR as usize - 1);
        let nodes: Vec<Rational> = (1..=needed as i64)
            .map(|i| Rational::ratio(i, NODE_DENOMINATOR))
            .collect();
        let (order, torques) = (self.order, self.torques);
        let solved = crate::parallel::map(&nodes, |t| {
            let (p, ok) = RationalPoint::derive_checked(t, order, torques);
            (t.clone(), p, ok)
        });
        let mut cache = self.cache.borrow_mut();
        for (t, p, ok) in solved {
            self.identity_ok.set(self.identity_ok.get() && ok);
            cache.insert(t, p);
        }
    }

    /// The identity held at every node, and at more nodes than its degree bound.
    fn proved_identity(&self) -> bool {
        self.identity_ok.get() && self.cache.borrow().len() > self.identity_bound
    }
}

impl HigherOrders {
    /// `None` only if a step the proof relies on fails: a non-monomial division in the shape
    /// recursion, an extra node off the interpolant, or the closed form of $\bar w_3$ differing
    /// from its computed value at a node (none is ever expected).
    pub fn derive() -> Option<Self> {
        let shapes = recursion(&Substitution::<Shape>::shapes(), 3, false)?;
        let nodes = CheckedNodes::new(&shapes, 3, false);
        nodes.prefetch(&[&shapes.force_z[2], &shapes.load[2], &shapes.force_x[3]]);
        let at = |t: &Rational| nodes.at(t);
        let (force_t2, d_t2) = TFunction::reconstruct(
            &|t| at(t).force_z[2].clone(),
            1,
            &shapes.force_z[2],
            CONFIRM,
        )?;
        let (load2, d_c2) =
            TFunction::reconstruct(&|t| at(t).load[2].clone(), 0, &shapes.load[2], CONFIRM)?;
        let (force_r3, d_r3) = TFunction::reconstruct(
            &|t| at(t).force_x[3].clone(),
            1,
            &shapes.force_x[3],
            CONFIRM,
        )?;
        if !nodes.proved_identity() {
            return None;
        }
        Some(HigherOrders {
            force_t2,
            load2,
            force_r3,
            degree_bounds: [d_t2, d_c2, d_r3],
            confirmed_at: CONFIRM,
        })
    }
}

/// The friction torques beyond the rigid order in closed form: $M_2$ on the journal and
/// $M_{o,2}$ on the outer cylinder, rational functions of $t$ derived as [`HigherOrders`] are
/// (exact values at rational $t$, a proved degree bound). $M_1 = M_3 = 0$ by the symmetry
/// $(\eta, p(\theta)) \mapsto (-\eta, -p(-\theta))$, which leaves every $\int f(h)\,d\theta$
/// unchanged; the recursion confirms both zeros at every node (checked in the tests).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TorqueOrders {
    /// $M_2$, the second-order friction torque on the journal.
    pub torque2: TFunction,
    /// $M_{o,2}$, on the outer cylinder (about its own axis, in the journal's sense of rotation).
    pub outer_torque2: TFunction,
    /// The proved bounds on the degrees of the cleared numerators of $M_2$, $M_{o,2}$.
    pub degree_bounds: [usize; 2],
    /// Further exact values each closed form reproduces.
    pub confirmed_at: usize,
}

impl TorqueOrders {
    /// Order 2 is the first soft correction; the recursion is run to that order only (at
    /// about half the cost of the three-order solves of [`HigherOrders`]). `None` as for
    /// [`HigherOrders::derive`].
    pub fn derive() -> Option<Self> {
        const ORDER: usize = 2;
        let shapes = recursion(&Substitution::<Shape>::shapes(), ORDER, true)?;
        let nodes = CheckedNodes::new(&shapes, ORDER, true);
        nodes.prefetch(&[&shapes.torque[2], &shapes.outer_torque[2]]);
        let at = |t: &Rational| nodes.at(t);
        let (torque2, d_m) =
            TFunction::reconstruct(&|t| at(t).torque[2].clone(), 1, &shapes.torque[2], CONFIRM)?;
        let (outer_torque2, d_o) = TFunction::reconstruct(
            &|t| at(t).outer_torque[2].clone(),
            1,
            &shapes.outer_torque[2],
            CONFIRM,
        )?;
        if !nodes.proved_identity() {
            return None;
        }
        Some(TorqueOrders {
            torque2,
            outer_torque2,
            degree_bounds: [d_m, d_o],
            confirmed_at: CONFIRM,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The degree of the cleared numerator $N\prod f_i^{m_i - \text{left}_i}$ of `f`, which
    /// must not exceed the shape's bound `d`; returns it with the shape's multiplier.
    fn cleared_degree(f: &TFunction, d: usize, shape: &Shape) -> (usize, [u32; 4]) {
        let (multiplier, bound) = shape.cleared().unwrap();
        assert_eq!(bound, d);
        let mut degree = f.numer.degree().unwrap_or(0);
        for (i, factor) in t_factors().iter().enumerate() {
            let left = f
                .denom
                .iter()
                .find(|(p, _)| p == factor)
                .map_or(0, |(_, m)| *m);
            assert!(left <= multiplier[i], "a denominator beyond the shape's");
            degree += (multiplier[i] - left) as usize * factor.degree().unwrap();
        }
        assert!(
            degree <= d,
            "cleared numerator of degree {degree} > bound {d}"
        );
        (degree, multiplier)
    }

    #[test]
    fn closed_forms_follow_from_proved_degree_bounds() {
        let h = HigherOrders::derive().expect("every step of the proof holds");
        let shapes = recursion(&Substitution::<Shape>::shapes(), 3, false).unwrap();
        for (f, d, shape) in [
            (&h.force_t2, h.degree_bounds[0], &shapes.force_z[2]),
            (&h.load2, h.degree_bounds[1], &shapes.load[2]),
            (&h.force_r3, h.degree_bounds[2], &shapes.force_x[3]),
        ] {
            // The cleared numerator N·Πf^(m − remaining) has degree at most the bound.
            cleared_degree(f, d, shape);
        }
        // One bound less would leave the interpolant one node short: the extra node check
        // must then fail for at least one form whose bound is attained.
        let attained = h.degree_bounds[1];
        let short = Shape::form(attained - 1, [-8, -8, 0, -4]);
        let c2 = |t: &Rational| RationalPoint::derive(t, 3).load[2].clone();
        assert!(shapes.load[2].cleared().unwrap().0 == [8, 8, 0, 4]);
        assert!(TFunction::reconstruct(&c2, 0, &short, 1).is_none());
    }

    #[test]
    fn torque_closed_forms_follow_from_proved_degree_bounds() {
        let t = TorqueOrders::derive().expect("every step of the proof holds");
        let shapes = recursion(&Substitution::<Shape>::shapes(), 2, true).unwrap();
        let journal = |tt: &Rational| RationalPoint::derive(tt, 2).torque[2].clone();
        let outer = |tt: &Rational| RationalPoint::derive(tt, 2).outer_torque[2].clone();
        let mut attained = 0;
        for (f, d, shape, values) in [
            (
                &t.torque2,
                t.degree_bounds[0],
                &shapes.torque[2],
                &journal as &dyn Fn(&Rational) -> Rational,
            ),
            (
                &t.outer_torque2,
                t.degree_bounds[1],
                &shapes.outer_torque[2],
                &outer,
            ),
        ] {
            let (degree, multiplier) = cleared_degree(f, d, shape);
            // One degree less leaves the interpolant a node short: the extra-node check fails
            // whenever the bound is attained (it is for M₂).
            if degree == d {
                attained += 1;
                let short = Shape::form(d - 1, multiplier.map(|m| -(m as i32)));
                assert!(TFunction::reconstruct(values, 1, &short, 1).is_none());
            }
        }
        assert!(
            attained > 0,
            "no bound attained: the short-bound check tested nothing"
        );
    }

    #[test]
    fn the_shape_recursion_never_divides_by_a_non_monomial() {
        let shapes = recursion(&Substitution::<Shape>::shapes(), 3, false).unwrap();
        assert_eq!(shapes.load.len(), 4);
        assert!(shapes.load[0] != Shape::Zero);
    }
}
