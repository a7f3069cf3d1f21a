//! The function class of the thin-layer expansion: rational functions of $x$ built on the
//! reciprocal rigid gap $t = 1/(1+x^2)$.

use super::integer::Integer;
use super::poly::Poly;
use super::rational::Rational;

/// Where a calculus operation left the function class.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ClassError {
    /// $x\,O(t)$ with $O(0) \ne 0$ does not decay; it is not in the class.
    #[error("odd part x·O(t) has O(0) = {0} ≠ 0: it does not decay at |x| → ∞")]
    OddPartNotDecaying(Rational),
    /// A constant term $E(0) \ne 0$: the integrand does not decay.
    #[error("even part has E(0) = {0} ≠ 0: the integrand tends to a constant at |x| → ∞")]
    EvenPartNotDecaying(Rational),
    /// $\int_{\mathbb{R}} f\,dx \ne 0$: no antiderivative vanishes at both ends.
    #[error("the integral over the line is ({0})·π ≠ 0, so no antiderivative decays at both ends")]
    NonZeroIntegral(Rational),
    /// An odd integrand decaying only like $1/x$: its integral and antiderivative diverge.
    #[error("odd part decays only like 1/x (coefficient {0} of x·t): not integrable")]
    OddPartNotIntegrable(Rational),
    /// An operation whose result is not in the class (a product without the factor $t$ it
    /// needs, a transform the class is not closed under, constants that do not combine).
    #[error("{0}")]
    LeavesClass(&'static str),
}

/// Parity under $x \to -x$.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parity {
    Even,
    Odd,
}

/// $f(x) = E(t) + x\,O(t)$ with $t = 1/(1+x^2)$, $E, O \in \mathbb{Q}[t]$ and $O(0) = 0$.
///
/// The class is closed under sums, products and $d/dx$ (using $x^2 = (1-t)/t$ and
/// $dt/dx = -2xt^2$), it holds every pressure term of the thin-layer expansion, and its
/// integrals over $\mathbb{R}$ are rational multiples of $\pi$:
/// $$\int_{\mathbb{R}} t^m\,dx = \pi \binom{2m-2}{m-1} 4^{1-m}, \qquad m \ge 1.$$
#[derive(Clone, PartialEq, Eq, Default)]
pub struct GapFunction {
    even: Poly,
    odd: Poly,
}

impl GapFunction {
    /// $E(t) + x\,O(t)$; refuses an odd part that does not decay.
    pub fn new(even: Poly, odd: Poly) -> Result<Self, ClassError> {
        if !odd.coeff(0).is_zero() {
            return Err(ClassError::OddPartNotDecaying(odd.coeff(0)));
        }
        Ok(GapFunction { even, odd })
    }
    /// The even function $E(t)$.
    pub fn even_part(e: Poly) -> Self {
        GapFunction {
            even: e,
            odd: Poly::zero(),
        }
    }
    /// The odd function $x\,O(t)$; refuses $O(0) \neq 0$.
    pub fn odd_part(o: Poly) -> Result<Self, ClassError> {
        GapFunction::new(Poly::zero(), o)
    }
    /// $c\,t^m$.
    pub fn t_power(c: Rational, m: usize) -> Self {
        GapFunction::even_part(Poly::monomial(c, m))
    }
    pub fn zero() -> Self {
        GapFunction::default()
    }
    pub fn even(&self) -> &Poly {
        &self.even
    }
    pub fn odd(&self) -> &Poly {
        &self.odd
    }
    pub fn is_zero(&self) -> bool {
        self.even.is_zero() && self.odd.is_zero()
    }
    /// The parity, or `None` for the zero function and for mixed functions.
    pub fn parity(&self) -> Option<Parity> {
        match (self.even.is_zero(), self.odd.is_zero()) {
            (false, true) => Some(Parity::Even),
            (true, false) => Some(Parity::Odd),
            _ => None,
        }
    }
    /// Largest primitive coefficient, in bits.
    pub fn max_bits(&self) -> u64 {
        self.even.max_bits().max(self.odd.max_bits())
    }
    /// Highest power of $t$.
    pub fn t_degree(&self) -> usize {
        self.even
            .degree()
            .unwrap_or(0)
            .max(self.odd.degree().unwrap_or(0))
    }

    pub fn add(&self, g: &Self) -> Self {
        GapFunction {
            even: self.even.add(&g.even),
            odd: self.odd.add(&g.odd),
        }
    }
    pub fn sub(&self, g: &Self) -> Self {
        GapFunction {
            even: self.even.sub(&g.even),
            odd: self.odd.sub(&g.odd),
        }
    }
    /// $\alpha f + \beta g$.
    pub fn linear_combination(&self, alpha: &Rational, g: &Self, beta: &Rational) -> Self {
        GapFunction {
            even: self.even.linear_combination(alpha, &g.even, beta),
            odd: self.odd.linear_combination(alpha, &g.odd, beta),
        }
    }
    pub fn scale(&self, c: &Rational) -> Self {
        GapFunction {
            even: self.even.scale(c),
            odd: self.odd.scale(c),
        }
    }
    /// $t^k f$.
    pub fn times_t_power(&self, k: usize) -> Self {
        GapFunction {
            even: self.even.shift_up(k),
            odd: self.odd.shift_up(k),
        }
    }

    // (E₁ + xO₁)(E₂ + xO₂) = E₁E₂ + x²O₁O₂ + x(E₁O₂ + O₁E₂), with x² = (1 − t)/t.
    // O₁O₂ is divisible by t² (both factors vanish at t = 0), so x²O₁O₂ stays polynomial.
    pub fn mul(&self, g: &Self) -> Self {
        let mut even = self.even.mul(&g.even);
        let oo = self.odd.mul(&g.odd);
        if !oo.is_zero() {
            let oo_t = oo.shift_down(1).expect("O₁O₂ vanishes at t = 0");
            even = even.add(&oo_t).sub(&oo);
        }
        let odd = self.even.mul(&g.odd).add(&self.odd.mul(&g.even));
        GapFunction { even, odd }
    }

    /// $\sum_i w_i f_i g_i$ with each parity block accumulated and normalised once.
    pub fn dot(terms: &[(&GapFunction, &GapFunction, Rational)]) -> Self {
        fn block<'a>(
            terms: &'a [(&GapFunction, &GapFunction, Rational)],
            pick: impl Fn(&'a GapFunction, &'a GapFunction) -> (&'a Poly, &'a Poly),
        ) -> Poly {
            let v: Vec<(&Poly, &Poly, &Rational)> = terms
                .iter()
                .map(|(f, g, w)| {
                    let (a, b) = pick(f, g);
                    (a, b, w)
                })
                .collect();
            Poly::dot(&v)
        }
        let ee = block(terms, |f, g| (&f.even, &g.even));
        let oo = block(terms, |f, g| (&f.odd, &g.odd));
        let eo = block(terms, |f, g| (&f.even, &g.odd));
        let oe = block(terms, |f, g| (&f.odd, &g.even));
        let mut even = ee;
        if !oo.is_zero() {
            let oo_t = oo.shift_down(1).expect("O₁O₂ vanishes at t = 0");
            even = even.add(&oo_t).sub(&oo);
        }
        GapFunction {
            even,
            odd: eo.add(&oe),
        }
    }

    // d/dx E(t) = −2x t² E′(t);   d/dx [x O(t)] = O(t) − 2t(1 − t) O′(t).
    pub fn derivative(&self) -> Self {
        let odd = self
            .even
            .derivative()
            .shift_up(2)
            .scale(&Rational::from(-2));
        let od = self.odd.derivative().shift_up(1);
        let even = self
            .odd
            .add(&od.shift_up(1).sub(&od).scale(&Rational::from(2)));
        GapFunction { even, odd }
    }

    /// $\frac{1}{\pi}\int_{\mathbb{R}} f\,dx$, exactly.
    ///
    /// The odd part integrates to zero by antisymmetry once it is absolutely integrable
    /// ($O$ divisible by $t^2$); otherwise the integral does not exist and is refused.
    pub fn integral_over_pi(&self) -> Result<Rational, ClassError> {
        let o1 = self.odd.coeff(1);
        if !o1.is_zero() {
            return Err(ClassError::OddPartNotIntegrable(o1));
        }
        even_integral_over_pi(&self.even)
    }

    /// $\frac{1}{\pi}\int_{\mathbb{R}} x f\,dx$ (the first moment, e.g. a pressure torque).
    pub fn moment_over_pi(&self) -> Result<Rational, ClassError> {
        self.times_x()?.integral_over_pi()
    }

    // x(E + xO) = (1 − t)O/t + xE; requires E(0) = 0 so that xE decays.
    /// $x f$; refuses when $E(0) \ne 0$.
    pub fn times_x(&self) -> Result<Self, ClassError> {
        let e0 = self.even.coeff(0);
        if !e0.is_zero() {
            return Err(ClassError::EvenPartNotDecaying(e0));
        }
        let o_t = self.odd.shift_down(1).expect("O(0) = 0 by invariant");
        let even = o_t.sub(&self.odd);
        GapFunction::new(even, self.even.clone())
    }

    /// The antiderivative $F$ with $F' = f$ that vanishes at both ends $x \to \pm\infty$.
    ///
    /// Exists exactly when $E(0) = 0$, $\int E\,dx = 0$ and $O$ is divisible by $t^2$; an
    /// integrand that fails any of these is refused with the reason, never integrated wrongly.
    pub fn decaying_antiderivative(&self) -> Result<Self, ClassError> {
        let e0 = self.even.coeff(0);
        if !e0.is_zero() {
            return Err(ClassError::EvenPartNotDecaying(e0));
        }
        let o1 = self.odd.coeff(1);
        if !o1.is_zero() {
            return Err(ClassError::OddPartNotIntegrable(o1));
        }
        let odd = antiderivative_of_even(&self.even)?;
        let even = antiderivative_of_odd(&self.odd);
        GapFunction::new(even, odd)
    }

    /// $f(0)$ exactly ($x = 0$ is $t = 1$).
    pub fn value_at_origin(&self) -> Rational {
        self.even.eval(&Rational::one())
    }

    /// $f(x)$ in floating point (coefficients rounded once; for plots and cross-checks).
    pub fn eval_f64(&self, x: f64) -> f64 {
        let t = 1.0 / (1.0 + x * x);
        horner(&self.even.coeffs_f64(), t) + x * horner(&self.odd.coeffs_f64(), t)
    }
}

fn horner(c: &[f64], t: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &a| acc * t + a)
}

impl std::fmt::Debug for GapFunction {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "E(t) = {:?}, O(t) = {:?}", self.even, self.odd)
    }
}

/// $\frac1\pi \int_{\mathbb{R}} E(t)\,dx = \sum_m e_m \binom{2m-2}{m-1} 4^{1-m}$, as one integer
/// sum over the common denominator $4^{M-1}$.
fn even_integral_over_pi(e: &Poly) -> Result<Rational, ClassError> {
    let e0 = e.coeff(0);
    if !e0.is_zero() {
        return Err(ClassError::EvenPartNotDecaying(e0));
    }
    let Some(deg) = e.degree() else {
        return Ok(Rational::zero());
    };
    let a = e.primitive();
    // Σ a_m binom(2m−2, m−1)·4^(deg−m) over 4^(deg−1): the binomial is updated in place and
    // the power of four is a shift.
    let mut sum = Integer::zero();
    let mut binom = Integer::one(); // binom(0, 0)
    for (m, a_m) in a.iter().enumerate().skip(1) {
        if m > 1 {
            // binom(2m−2, m−1) = binom(2m−4, m−2)·(2m−2)(2m−3)/(m−1)²
            let k = (m - 1) as i64;
            binom =
                (&binom * &Integer::from((2 * k) * (2 * k - 1))).div_exact(&Integer::from(k * k));
        }
        if !a_m.is_zero() {
            let w = &binom * &Integer::one().shl(2 * (deg - m) as u64);
            sum += &(a_m * &w);
        }
    }
    let den = Integer::one().shl(2 * (deg - 1) as u64);
    Ok(e.content() * &Rational::new(sum, den))
}

// d/dx [x F(t)] = F − 2tF′ + 2t²F′, so at t^m: (1 − 2m) f_m + 2(m − 1) f_{m−1} = e_m.
// Solved downward from the top, fraction-free: φ_m = ψ_m / D_m with D_{m−1} = 2(m−1) D_m.
// The equation at m = 1, −f₁ = e₁, is the solvability condition ∫E dx = 0.
fn antiderivative_of_even(e: &Poly) -> Result<Poly, ClassError> {
    let Some(deg) = e.degree() else {
        return Ok(Poly::zero());
    };
    let a = e.primitive();
    if deg == 1 {
        return Err(ClassError::NonZeroIntegral(even_integral_over_pi(e)?));
    }
    // psi[m] with denominators d[m] = Π_{j=m}^{deg−1} 2j, for m = deg−1 down to 1.
    let mut psi = vec![Integer::zero(); deg];
    let mut d = vec![Integer::one(); deg + 1];
    for m in (1..deg).rev() {
        d[m] = &d[m + 1] * &Integer::from(2 * m);
    }
    // φ_{deg−1} = a_deg / (2(deg−1)):  ψ_{deg−1} = a_deg, D_{deg−1} = 2(deg−1).
    psi[deg - 1] = a[deg].clone();
    for m in (2..deg).rev() {
        // φ_{m−1} = (a_m + (2m−1) φ_m) / (2(m−1))  ⇒  ψ_{m−1} = a_m D_m + (2m−1) ψ_m.
        psi[m - 1] = &(&a[m] * &d[m]) + &(&psi[m] * &Integer::from(2 * m - 1));
    }
    // Solvability: a₁ + φ₁ = 0  ⇔  a₁ D₁ + ψ₁ = 0.
    if !(&(&a[1] * &d[1]) + &psi[1]).is_zero() {
        return Err(ClassError::NonZeroIntegral(even_integral_over_pi(e)?));
    }
    // Common denominator D₁: φ_m = ψ_m (D₁/D_m) / D₁ and D₁/D_m = Π_{j=1}^{m−1} 2j.
    let mut out = vec![Integer::zero(); deg];
    let mut lift = Integer::one();
    for m in 1..deg {
        if m > 1 {
            lift = &lift * &Integer::from(2 * (m - 1));
        }
        out[m] = &psi[m] * &lift;
    }
    Ok(Poly::from_integer_scaled(
        out,
        e.content() * &Rational::new(Integer::one(), d[1].clone()),
    ))
}

// d/dx G(t) = −2x t² G′(t), so O = −2t²G′: g_m = −o_{m+1} / (2m), with G(0) = 0 for decay.
fn antiderivative_of_odd(o: &Poly) -> Poly {
    let Some(deg) = o.degree() else {
        return Poly::zero();
    };
    let a = o.primitive();
    // Common denominator: lcm(1, …, deg−1), so each g_m is an integer multiple of it.
    let mut l = Integer::one();
    for m in 1..deg {
        l = l.lcm(&Integer::from(m));
    }
    let mut out = vec![Integer::zero(); deg];
    for m in 1..deg {
        if !a[m + 1].is_zero() {
            out[m] = -(&a[m + 1] * &l.div_exact(&Integer::from(m)));
        }
    }
    Poly::from_integer_scaled(
        out,
        o.content() * &Rational::new(Integer::one(), &l * &Integer::from(2)),
    )
}
