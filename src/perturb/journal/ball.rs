//! Ball arithmetic on dyadic numbers: a value is $m \pm r$ with $m = a\,2^e$ exact and
//! $r \ge 0$ an upper bound, so every result is a proved enclosure.
//!
//! Used to evaluate the journal's exact forms at an input whose square root has no exact
//! value (the eccentricity $\varepsilon = \sqrt{\varepsilon_x^2 + \varepsilon_z^2}$, the
//! Sommerfeld variable $t = \varepsilon/(1 + \sqrt{1-\varepsilon^2})$): near contact $1-t$ and
//! $1-\varepsilon$ are formed from the exact $1 - \varepsilon^2$, never by cancellation, and the
//! printed `f64` is the correctly rounded value of the exact one (Ziv's strategy: raise the
//! working precision until both ends of the ball round to the same `f64`). Dyadic midpoints
//! (integer mantissa and binary exponent) need no gcd, so a whole sweep stays cheap; the range
//! of exponents is unlimited, so $\varepsilon = 10^{-300}$ or $5\cdot10^{-324}$ are no special case.

use super::{EccentricityFunction, TFunction};
use crate::exact::{Integer, Poly, Rational};
use std::sync::OnceLock;

/// $a\,2^e$.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Dyadic {
    m: Integer,
    e: i64,
}

/// Mantissa bits kept in radii (upper bounds, so a few bits are plenty).
const RAD_BITS: u64 = 30;

impl Dyadic {
    fn zero() -> Self {
        Dyadic {
            m: Integer::zero(),
            e: 0,
        }
    }
    fn int(m: Integer) -> Self {
        Dyadic { m, e: 0 }
    }
    fn pow2(e: i64) -> Self {
        Dyadic {
            m: Integer::one(),
            e,
        }
    }
    fn is_zero(&self) -> bool {
        self.m.is_zero()
    }
    fn abs(&self) -> Self {
        Dyadic {
            m: self.m.abs(),
            e: self.e,
        }
    }
    fn neg(&self) -> Self {
        Dyadic {
            m: -&self.m,
            e: self.e,
        }
    }
    /// Exact sum.
    fn add(&self, o: &Self) -> Self {
        if self.is_zero() {
            return o.clone();
        }
        if o.is_zero() {
            return self.clone();
        }
        let e = self.e.min(o.e);
        let a = self.m.shl((self.e - e) as u64);
        let b = o.m.shl((o.e - e) as u64);
        Dyadic { m: &a + &b, e }
    }
    fn sub(&self, o: &Self) -> Self {
        self.add(&o.neg())
    }
    /// Exact product.
    fn mul(&self, o: &Self) -> Self {
        Dyadic {
            m: &self.m * &o.m,
            e: self.e + o.e,
        }
    }
    /// The exponent of the leading bit plus one: $|x| < 2^{\text{top}}$.
    fn top(&self) -> i64 {
        self.m.bits() as i64 + self.e
    }
    /// Truncated towards zero to `bits` significant bits, and an upper bound of the error.
    fn truncate(&self, bits: u64) -> (Self, Self) {
        let have = self.m.bits();
        if have <= bits {
            return (self.clone(), Dyadic::zero());
        }
        let drop = have - bits;
        let m = self.m.shr_magnitude(drop);
        let e = self.e + drop as i64;
        (Dyadic { m, e }, Dyadic::pow2(e))
    }
    /// An upper bound of the non-negative `self` with at most [`RAD_BITS`] bits.
    fn up(&self) -> Self {
        let (t, err) = self.truncate(RAD_BITS);
        if err.is_zero() {
            t
        } else {
            Dyadic {
                m: &t.m + &Integer::one(),
                e: t.e,
            }
        }
    }
    /// A lower bound of the non-negative `self` with at most [`RAD_BITS`] bits.
    fn down(&self) -> Self {
        self.truncate(RAD_BITS).0
    }
    fn signum(&self) -> i32 {
        self.m.signum()
    }
    /// `self > o`.
    fn gt(&self, o: &Self) -> bool {
        self.sub(o).signum() > 0
    }
    fn to_rational(&self) -> Rational {
        if self.e >= 0 {
            Rational::from_integer(self.m.shl(self.e as u64))
        } else {
            Rational::new(self.m.clone(), Integer::one().shl((-self.e) as u64))
        }
    }
    /// $a/b$ for non-negative dyadics, truncated to about `bits` significant bits; `up`
    /// rounds up instead (an upper bound). Also whether the quotient is exact.
    fn quotient(a: &Self, b: &Self, bits: u64, up: bool) -> (Self, bool) {
        if a.is_zero() {
            return (Dyadic::zero(), true);
        }
        let shift = (bits as i64 + 2 + b.m.bits() as i64 - a.m.bits() as i64).max(0);
        let (q, r) = a.m.shl(shift as u64).div_rem(&b.m);
        let e = a.e - shift - b.e;
        let exact = r.is_zero();
        let q = if up && !exact {
            &q + &Integer::one()
        } else {
            q
        };
        (Dyadic { m: q, e }, exact)
    }
}

/// An enclosure $m \pm r$ of a real number, carried at a working precision (bits).
#[derive(Clone, Debug)]
pub struct Ball {
    mid: Dyadic,
    rad: Dyadic,
    prec: u64,
}

/// Why a ball could not be turned into a number.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum BallError {
    #[error("a divisor's enclosure contains zero")]
    DivisionByZero,
    #[error("the value could not be rounded to f64 by {0} bits of working precision")]
    NotRounded(u64),
    #[error("the value is beyond the f64 range (1.8e308): the input is too close to contact for an f64 result")]
    Overflow,
}

impl Ball {
    /// The exact rational `q` (rounded to the working precision if it is not dyadic).
    pub fn rational(q: &Rational, prec: u64) -> Ball {
        let n = Dyadic::int(q.numer().clone());
        let d = Dyadic::int(q.denom().clone());
        if q.denom().is_one() {
            return Ball {
                mid: n,
                rad: Dyadic::zero(),
                prec,
            };
        }
        let neg = n.signum() < 0;
        // The quotient is truncated: the error is below one unit of its last place.
        let (mag, exact) = Dyadic::quotient(&n.abs(), &d, prec, false);
        let rad = if exact {
            Dyadic::zero()
        } else {
            Dyadic::pow2(mag.e)
        };
        Ball {
            mid: if neg { mag.neg() } else { mag },
            rad,
            prec,
        }
    }
    pub fn integer(n: i64, prec: u64) -> Ball {
        Ball {
            mid: Dyadic::int(Integer::from(n)),
            rad: Dyadic::zero(),
            prec,
        }
    }
    fn tidy(mid: Dyadic, rad: Dyadic, prec: u64) -> Ball {
        let (mid, err) = mid.truncate(prec);
        Ball {
            mid,
            rad: rad.add(&err).up(),
            prec,
        }
    }
    pub fn is_exact(&self) -> bool {
        self.rad.is_zero()
    }
    pub fn add(&self, o: &Ball) -> Ball {
        let prec = self.prec.max(o.prec);
        Ball::tidy(self.mid.add(&o.mid), self.rad.add(&o.rad), prec)
    }
    pub fn sub(&self, o: &Ball) -> Ball {
        self.add(&o.neg())
    }
    pub fn neg(&self) -> Ball {
        Ball {
            mid: self.mid.neg(),
            rad: self.rad.clone(),
            prec: self.prec,
        }
    }
    pub fn mul(&self, o: &Ball) -> Ball {
        let prec = self.prec.max(o.prec);
        let a = self.mid.abs().up();
        let b = o.mid.abs().up();
        let rad = a
            .mul(&o.rad)
            .add(&b.mul(&self.rad))
            .add(&self.rad.mul(&o.rad));
        Ball::tidy(self.mid.mul(&o.mid), rad, prec)
    }
    /// `self / o`, or an error if the enclosure of `o` contains zero.
    pub fn div(&self, o: &Ball) -> Result<Ball, BallError> {
        let prec = self.prec.max(o.prec);
        let b = o.mid.abs();
        if !b.gt(&o.rad) {
            return Err(BallError::DivisionByZero);
        }
        let neg = (self.mid.signum() < 0) != (o.mid.signum() < 0);
        let (q, exact) = Dyadic::quotient(&self.mid.abs(), &b, prec, false);
        let q_err = if exact {
            Dyadic::zero()
        } else {
            Dyadic::pow2(q.e)
        };
        // |x/y − a/b| ≤ (r|b| + |a|s) / (|b|(|b| − s)) for |x − a| ≤ r, |y − b| ≤ s.
        let top = self
            .rad
            .mul(&b.up())
            .add(&self.mid.abs().up().mul(&o.rad))
            .up();
        let bottom = b.down().mul(&b.sub(&o.rad).down());
        let prop = Dyadic::quotient(&top, &bottom, RAD_BITS, true).0;
        Ok(Ball::tidy(
            if neg { q.neg() } else { q },
            prop.add(&q_err),
            prec,
        ))
    }
    pub fn scale(&self, q: &Rational) -> Ball {
        self.mul(&Ball::rational(q, self.prec))
    }
    pub fn powi(&self, k: u32) -> Ball {
        let mut acc = Ball::integer(1, self.prec);
        for _ in 0..k {
            acc = acc.mul(self);
        }
        acc
    }
    /// $\sqrt q$ for an exact rational $q \ge 0$.
    ///
    /// # Panics
    /// If $q < 0$ (callers pass squares and $1 - \varepsilon^2 > 0$).
    pub fn sqrt_of(q: &Rational, prec: u64) -> Ball {
        assert!(!q.is_negative(), "sqrt_of a negative rational");
        if q.is_zero() {
            return Ball::integer(0, prec);
        }
        let (n, d) = (q.numer(), q.denom());
        // s = ⌊√(q·4^k)⌋ = ⌊√⌊n·4^k/d⌋⌋ has about prec + 2 bits.
        let k = (2 * prec as i64 + 4 + d.bits() as i64 - n.bits() as i64 + 1).div_euclid(2);
        let (num, den) = if k >= 0 {
            (n.shl(2 * k as u64), d.clone())
        } else {
            (n.clone(), d.shl((-2 * k) as u64))
        };
        let (floor, rem) = num.div_rem(&den);
        let s = isqrt(&floor);
        if rem.is_zero() && &s * &s == floor {
            return Ball {
                mid: Dyadic { m: s, e: -k },
                rad: Dyadic::zero(),
                prec,
            };
        }
        // √(q·4^k) ∈ [s, s + 1): midpoint s + 1/2, radius 1/2.
        let two_s_plus_1 = &s.shl(1) + &Integer::one();
        Ball::tidy(
            Dyadic {
                m: two_s_plus_1,
                e: -k - 1,
            },
            Dyadic::pow2(-k - 1),
            prec,
        )
    }
    /// $\sin x$ by its Taylor series $\sum_k (-1)^k x^{2k+1}/(2k+1)!$, summed until a term is
    /// below $2^{-\text{prec}}$ relative to $|x|$ (fast for $|x| \le 2$, where the terms shrink
    /// from the first; canonical cosecant arguments are in $(0, \pi/2]$).
    ///
    /// Rigorous: each term is enclosed by ball arithmetic over the whole input ball, and the
    /// Lagrange remainder of the series stopped before the term $x^{2k+1}/(2k+1)!$ is at most
    /// that term's magnitude (every derivative of $\sin$ is bounded by 1), so the term's upper
    /// bound is added to the radius instead of the term.
    pub fn sin(&self) -> Ball {
        let prec = self.prec;
        if self.mid.is_zero() && self.rad.is_zero() {
            return Ball::integer(0, prec);
        }
        // Terms below 2^floor are negligible: relative to |x| when |x| < 1 (sin x ≈ x), absolute
        // otherwise.
        let floor = self.mid.top().min(0) - prec as i64 - 4;
        let x2 = self.mul(self);
        let mut term = self.clone();
        let mut sum = Ball::integer(0, prec);
        let mut k: i64 = 0;
        loop {
            let bound = term.mid.abs().add(&term.rad).up();
            if bound.is_zero() || bound.top() < floor {
                return Ball::tidy(sum.mid, sum.rad.add(&bound), prec);
            }
            sum = sum.add(&term);
            k += 1;
            // x^{2k+1}/(2k+1)! = −x^{2k−1}/(2k−1)! · x²/((2k)(2k+1)), with the sign alternating.
            term = term
                .mul(&x2)
                .scale(&Rational::ratio(-1, (2 * k) * (2 * k + 1)));
        }
    }
    /// $\pi$ (from one enclosure at the highest working precision, computed once).
    pub fn pi(prec: u64) -> Ball {
        let p = PI.get_or_init(|| pi_fixed(MAX_PRECISION + 64));
        Ball::tidy(p.mid.clone(), p.rad.clone(), prec)
    }
    /// The correctly rounded `f64` of the enclosed number, when both ends of the ball round to
    /// the same `f64`.
    pub fn to_f64(&self) -> Result<f64, BallError> {
        let lo = self.mid.sub(&self.rad).to_rational().to_f64();
        let hi = self.mid.add(&self.rad).to_rational().to_f64();
        if lo.is_infinite() || hi.is_infinite() {
            return Err(BallError::Overflow);
        }
        if lo == hi {
            // + 0.0: no −0.
            Ok(lo + 0.0)
        } else {
            Err(BallError::NotRounded(self.prec))
        }
    }
    /// The midpoint, exactly.
    pub fn midpoint(&self) -> Rational {
        self.mid.to_rational()
    }
    /// The `f64` nearest the midpoint (a fallback where [`Ball::to_f64`] cannot decide).
    pub fn midpoint_f64(&self) -> f64 {
        self.midpoint().to_f64()
    }
    /// Upper bound of $|x - m|$ relative to $|m|$, as an `f64` (for tests and diagnostics).
    pub fn relative_radius(&self) -> f64 {
        if self.mid.is_zero() {
            return if self.rad.is_zero() { 0.0 } else { f64::MAX };
        }
        let top = self.rad.top() - self.mid.top() + 1;
        2f64.powi(top.clamp(-1074, 1023) as i32)
    }
}

/// Precisions tried, in bits, until the value rounds.
pub const START_PRECISION: u64 = 128;
pub const MAX_PRECISION: u64 = 8192;

static PI: OnceLock<Ball> = OnceLock::new();

/// Evaluates `f` at rising working precision until its enclosure determines the correctly
/// rounded `f64` (Ziv). A division by zero or an overflow is returned at once.
pub fn correctly_rounded(f: &dyn Fn(u64) -> Result<Ball, BallError>) -> Result<f64, BallError> {
    let mut prec = START_PRECISION;
    loop {
        match f(prec)?.to_f64() {
            Ok(v) => return Ok(v),
            Err(BallError::NotRounded(_)) if prec < MAX_PRECISION => prec *= 2,
            Err(e) => return Err(e),
        }
    }
}

/// $\lfloor\sqrt n\rfloor$ by Newton's iteration from above.
fn isqrt(n: &Integer) -> Integer {
    if n.is_zero() {
        return Integer::zero();
    }
    let mut x = Integer::one().shl(n.bits().div_ceil(2));
    loop {
        let (q, _) = n.div_rem(&x);
        let (y, _) = (&x + &q).div_rem(&Integer::from(2i64));
        if y >= x {
            return x;
        }
        x = y;
    }
}

/// $\pi$ to `bits` fractional bits by Machin's formula $\pi = 16\arctan\frac15 - 4\arctan\frac1{239}$
/// in fixed point, with the truncation errors summed into the radius.
fn pi_fixed(bits: u64) -> Ball {
    // Σ (−1)^k 2^bits / ((2k+1) x^(2k+1)): each truncated division errs by < 1, the power by
    // < 2 (its errors shrink by x² per step), the omitted tail by less than its first term.
    let atan_inv = |x: i64| -> (Integer, i64) {
        let x2 = Integer::from(x * x);
        let mut power = Integer::one().shl(bits).div_rem(&Integer::from(x)).0;
        let mut sum = Integer::zero();
        let mut k = 0i64;
        loop {
            let term = power.div_rem(&Integer::from(2 * k + 1)).0;
            if term.is_zero() {
                return (sum, k + 1);
            }
            if k % 2 == 0 {
                sum += &term;
            } else {
                sum -= &term;
            }
            power = power.div_rem(&x2).0;
            k += 1;
        }
    };
    let (a5, n5) = atan_inv(5);
    let (a239, n239) = atan_inv(239);
    let m = &(&a5 * &Integer::from(16i64)) - &(&a239 * &Integer::from(4i64));
    let err = 3 * (16 * n5 + 4 * n239);
    Ball {
        mid: Dyadic {
            m,
            e: -(bits as i64),
        },
        rad: Dyadic {
            m: Integer::from(err),
            e: -(bits as i64),
        }
        .up(),
        prec: bits,
    }
}

/// $P(x)$ by Horner's rule.
pub fn poly_at(p: &Poly, x: &Ball) -> Ball {
    p.coeffs()
        .iter()
        .rev()
        .fold(Ball::integer(0, x.prec), |acc, c| {
            acc.mul(x).add(&Ball::rational(c, x.prec))
        })
}

/// The eccentricity at an exact $\varepsilon^2 = u \in [0, 1)$, enclosed at one precision:
/// $\varepsilon$, $s = \sqrt{1-u}$, $t = \varepsilon/(1+s)$, and $1-\varepsilon = (1-u)/(1+\varepsilon)$,
/// $1-t = (s + 1 - \varepsilon)/(1+s)$ without cancellation.
#[derive(Clone, Debug)]
pub struct EccentricityPoint {
    pub u: Rational,
    pub prec: u64,
    pub eps: Ball,
    pub s: Ball,
    pub t: Ball,
    pub one_minus_eps: Ball,
    pub one_minus_t: Ball,
}

impl EccentricityPoint {
    /// `None` unless $0 \le u < 1$.
    pub fn new(u: &Rational, prec: u64) -> Option<Self> {
        let w = &Rational::one() - u;
        if u.is_negative() || w.signum() <= 0 {
            return None;
        }
        let one = Ball::integer(1, prec);
        let eps = Ball::sqrt_of(u, prec);
        let s = Ball::sqrt_of(&w, prec);
        let one_plus_s = one.add(&s);
        // 1 + s ≥ 1 and 1 + ε ≥ 1: these divisions cannot fail.
        let t = eps.div(&one_plus_s).ok()?;
        let one_minus_eps = Ball::rational(&w, prec).div(&one.add(&eps)).ok()?;
        let one_minus_t = s.add(&one_minus_eps).div(&one_plus_s).ok()?;
        Some(EccentricityPoint {
            u: u.clone(),
            prec,
            eps,
            s,
            t,
            one_minus_eps,
            one_minus_t,
        })
    }
}

/// $F(\varepsilon)$ at the point, for $F$ in the class of [`EccentricityFunction`].
pub fn eval_eccentricity(
    f: &EccentricityFunction,
    p: &EccentricityPoint,
) -> Result<Ball, BallError> {
    if f.is_zero() {
        return Ok(Ball::integer(0, p.prec));
    }
    let u = &p.u;
    // N(u)/∏D(u)^m is an exact rational.
    let mut q = f.numerator().eval(u);
    for (d, m) in f.denominator() {
        let dv = d.eval(u);
        if dv.is_zero() {
            return Err(BallError::DivisionByZero);
        }
        q = &q / &dv.pow(*m);
    }
    let b = f.eps_power();
    // ε^b = u^⌊b/2⌋ ε^(b mod 2).
    let half = b.div_euclid(2);
    if half < 0 && u.is_zero() {
        return Err(BallError::DivisionByZero);
    }
    q = if half >= 0 {
        &q * &u.pow(half as u32)
    } else {
        &q / &u.pow((-half) as u32)
    };
    // (1 − u)^(−j/2) = (1 − u)^(−⌈j/2⌉) s^(j mod 2).
    let w = &Rational::one() - u;
    let j = f.root_power();
    let k = (j + 1).div_euclid(2);
    q = if k >= 0 {
        &q / &w.pow(k as u32)
    } else {
        &q * &w.pow((-k) as u32)
    };
    let mut v = Ball::rational(&q, p.prec);
    if b.rem_euclid(2) == 1 {
        v = v.mul(&p.eps);
    }
    if j.rem_euclid(2) == 1 {
        v = v.mul(&p.s);
    }
    Ok(v.mul(&Ball::pi(p.prec).powi(f.pi_power())))
}

/// $F(t)$ at the point, for a rational function $F$ of $t$ ([`TFunction`]); the factor $1-t$
/// of its denominator is taken from the cancellation-free enclosure.
pub fn eval_t(f: &TFunction, p: &EccentricityPoint) -> Result<Ball, BallError> {
    let mut v = poly_at(&f.numer, &p.t);
    let one_minus_t = Poly::from_i64(&[1, -1]);
    for (d, m) in &f.denom {
        let dv = if *d == one_minus_t {
            p.one_minus_t.clone()
        } else {
            poly_at(d, &p.t)
        };
        v = v.div(&dv.powi(*m))?;
    }
    Ok(v.mul(&Ball::pi(p.prec).powi(f.pi_power)))
}

/// The local exponent $d\ln F/d\ln(1-\varepsilon)$ of a class function at $\varepsilon > 0$:
/// $-(1-\varepsilon)\,b/\varepsilon - 2\varepsilon(1-\varepsilon)\,(N'/N - \sum_i m_iD_i'/D_i)(u)
/// - j\,\varepsilon/(1+\varepsilon)$, from the logarithmic derivative of each factor.
pub fn local_exponent(f: &EccentricityFunction, p: &EccentricityPoint) -> Result<Ball, BallError> {
    let u = &p.u;
    let n = f.numerator().eval(u);
    if n.is_zero() || u.is_zero() {
        return Err(BallError::DivisionByZero);
    }
    let mut r = &f.numerator().derivative().eval(u) / &n;
    for (d, m) in f.denominator() {
        let dv = d.eval(u);
        if dv.is_zero() {
            return Err(BallError::DivisionByZero);
        }
        r -= &(&(&d.derivative().eval(u) / &dv) * &Rational::from(i64::from(*m)));
    }
    let prec = p.prec;
    let one = Ball::integer(1, prec);
    let eps_term = p
        .one_minus_eps
        .scale(&Rational::from(i64::from(f.eps_power())))
        .div(&p.eps)?;
    let poly_term = p
        .eps
        .mul(&p.one_minus_eps)
        .mul(&Ball::rational(&r, prec))
        .scale(&Rational::from(2));
    let root_term = p
        .eps
        .scale(&Rational::from(i64::from(f.root_power())))
        .div(&one.add(&p.eps))?;
    Ok(eps_term.add(&poly_term).add(&root_term).neg())
}

/// The correctly rounded `f64` of `g` at $\varepsilon^2 = u$, raising the precision as needed.
pub fn rounded_at(
    u: &Rational,
    g: &dyn Fn(&EccentricityPoint) -> Result<Ball, BallError>,
) -> Result<f64, BallError> {
    correctly_rounded(&|prec| {
        let p = EccentricityPoint::new(u, prec).ok_or(BallError::DivisionByZero)?;
        g(&p)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pi_encloses_the_known_digits() {
        // π = 3.14159265358979323846264338327950288…
        let p = Ball::pi(256);
        let lo = Rational::new(
            "314159265358979323846264338327950288".parse().unwrap(),
            Integer::from(10i64).pow(35),
        );
        let hi = &lo + &Rational::new(Integer::one(), Integer::from(10i64).pow(35));
        let m = p.mid.to_rational();
        assert!(m > lo && m < hi);
        assert_eq!(p.to_f64(), Ok(std::f64::consts::PI));
    }

    #[test]
    fn square_roots_round_correctly() {
        for (q, want) in [
            (Rational::from(2), std::f64::consts::SQRT_2),
            (Rational::ratio(1, 4), 0.5),
            (Rational::ratio(9, 16), 0.75),
        ] {
            assert_eq!(Ball::sqrt_of(&q, 128).to_f64(), Ok(want));
        }
        // 1e-320 is subnormal as an f64; its square root is not.
        let tiny = Rational::new(Integer::one(), Integer::from(10i64).pow(320));
        assert_eq!(Ball::sqrt_of(&tiny, 128).to_f64(), Ok(1e-160));
    }

    #[test]
    fn sine_encloses_closed_forms() {
        // sin(π/6) = 1/2, sin(π/10) = (√5 − 1)/4, sin(3π/10) = (√5 + 1)/4, sin(π/2) = 1: each
        // enclosure must contain the closed form (its ball, at the same precision).
        let pi = Ball::pi(256);
        let root5 = Ball::sqrt_of(&Rational::from(5), 256);
        let one = Ball::integer(1, 256);
        let quarter = Rational::ratio(1, 4);
        for (r, want) in [
            (
                Rational::ratio(1, 6),
                Ball::rational(&Rational::ratio(1, 2), 256),
            ),
            (Rational::ratio(1, 10), root5.sub(&one).scale(&quarter)),
            (Rational::ratio(3, 10), root5.add(&one).scale(&quarter)),
            (Rational::ratio(1, 2), one.clone()),
        ] {
            let s = pi.scale(&r).sin();
            let gap = s.sub(&want);
            // |s − want| ≤ rad(s) + rad(want) is what "both enclose the same number" allows.
            assert!(
                !gap.mid.abs().gt(&s.rad.add(&want.rad).up()),
                "sin({r}π) misses its closed form"
            );
            assert!(s.relative_radius() < 1e-70, "sin({r}π) is too wide");
            assert_eq!(s.to_f64(), want.to_f64());
        }
        // Tiny and zero arguments: sin x = x − x³/6 + …, relative accuracy kept.
        let tiny = Ball::rational(
            &Rational::new(Integer::one(), Integer::from(10i64).pow(200)),
            128,
        );
        assert_eq!(tiny.sin().to_f64(), Ok(1e-200));
        assert_eq!(Ball::integer(0, 128).sin().to_f64(), Ok(0.0));
    }

    #[test]
    fn division_encloses_and_refuses_zero() {
        let third = Ball::integer(1, 128).div(&Ball::integer(3, 128)).unwrap();
        assert_eq!(third.to_f64(), Ok(1.0 / 3.0));
        let zero =
            Ball::sqrt_of(&Rational::from(2), 64).sub(&Ball::sqrt_of(&Rational::from(2), 64));
        assert_eq!(
            Ball::integer(1, 64).div(&zero).unwrap_err(),
            BallError::DivisionByZero
        );
    }
}
