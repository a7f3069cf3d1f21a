//! Double-double arithmetic: a value $\mathrm{hi} + \mathrm{lo}$ with $|\mathrm{lo}| \le
//! \frac12\mathrm{ulp}(\mathrm{hi})$, about 32 significant digits from error-free `f64`
//! transformations (Dekker, Knuth; fused multiply-add for the exact product).
//!
//! It gives the high-precision quadratures that confirm exact results to 25+ digits on both
//! builds, without an MPFR dependency in the default one.

use std::ops::{Add, Div, Mul, Neg, Sub};

#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
pub struct Dd {
    pub hi: f64,
    pub lo: f64,
}

/// $a + b = s + e$ exactly.
#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// $a + b = s + e$ exactly, for $|a| \ge |b|$.
#[inline]
fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

/// $ab = p + e$ exactly.
#[inline]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

impl Dd {
    pub const ZERO: Dd = Dd { hi: 0.0, lo: 0.0 };
    pub const ONE: Dd = Dd { hi: 1.0, lo: 0.0 };
    /// $\pi$ to double-double precision.
    pub const PI: Dd = Dd {
        hi: std::f64::consts::PI,
        lo: 1.224_646_799_147_353_2e-16,
    };

    pub fn new(x: f64) -> Dd {
        Dd { hi: x, lo: 0.0 }
    }
    /// The double-double nearest $q$: its correctly rounded `f64`, plus the rounded remainder.
    pub fn from_rational(q: &crate::exact::Rational) -> Dd {
        let hi = q.to_f64();
        if !hi.is_finite() || hi == 0.0 {
            return Dd::new(hi);
        }
        let lo = (q - &crate::exact::Rational::from_f64_exact(hi)).to_f64();
        Dd { hi, lo }
    }
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }
    pub fn abs(self) -> Dd {
        if self.hi < 0.0 {
            -self
        } else {
            self
        }
    }
    /// $x^k$ by repeated squaring.
    pub fn powi(self, mut k: u32) -> Dd {
        let mut base = self;
        let mut r = Dd::ONE;
        while k > 0 {
            if k & 1 == 1 {
                r = r * base;
            }
            base = base * base;
            k >>= 1;
        }
        r
    }
    pub fn sqrt(self) -> Dd {
        if self.hi <= 0.0 {
            return Dd::ZERO;
        }
        // One Newton step from the f64 root doubles the precision.
        let x = Dd::new(self.hi.sqrt());
        x + (self - x * x) / (Dd::new(2.0) * x)
    }
    /// $\sin x$ for $|x| \le \pi/2$ by its Taylor series (enough terms for 32 digits).
    pub fn sin_small(self) -> Dd {
        let x2 = self * self;
        let mut term = self;
        let mut sum = self;
        for k in 1..30 {
            term = -term * x2 / Dd::new(((2 * k) * (2 * k + 1)) as f64);
            sum = sum + term;
            if term.hi.abs() < 1e-40 * sum.hi.abs() {
                break;
            }
        }
        sum
    }
}

impl From<f64> for Dd {
    fn from(x: f64) -> Dd {
        Dd::new(x)
    }
}
impl Neg for Dd {
    type Output = Dd;
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}
// (a.hi + a.lo) + (b.hi + b.lo): exact sum of the high parts, then the rest, renormalised.
impl Add for Dd {
    type Output = Dd;
    fn add(self, b: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, b.hi);
        let (t, f) = two_sum(self.lo, b.lo);
        let (s, e) = quick_two_sum(s, e + t);
        let (hi, lo) = quick_two_sum(s, e + f);
        Dd { hi, lo }
    }
}
impl Sub for Dd {
    type Output = Dd;
    fn sub(self, b: Dd) -> Dd {
        self + (-b)
    }
}
// a·b = a.hi·b.hi (exact via FMA) + cross terms.
impl Mul for Dd {
    type Output = Dd;
    fn mul(self, b: Dd) -> Dd {
        let (p, e) = two_prod(self.hi, b.hi);
        let e = e + (self.hi * b.lo + self.lo * b.hi);
        let (hi, lo) = quick_two_sum(p, e);
        Dd { hi, lo }
    }
}
// a / b: a first quotient, then one correction from the exact remainder.
impl Div for Dd {
    type Output = Dd;
    fn div(self, b: Dd) -> Dd {
        let q1 = self.hi / b.hi;
        let r = self - b * Dd::new(q1);
        let q2 = r.hi / b.hi;
        let r = r - b * Dd::new(q2);
        let q3 = r.hi / b.hi;
        let (hi, lo) = quick_two_sum(q1, q2);
        Dd { hi, lo } + Dd::new(q3)
    }
}

/// Gauss–Legendre nodes and weights on $[-1, 1]$ in double-double precision.
pub fn gauss_legendre(n: usize) -> Vec<(Dd, Dd)> {
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        // Tricomi's initial guess, then Newton on P_n in double-double.
        let guess = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut x = Dd::new(guess);
        for _ in 0..8 {
            let (p, d) = legendre(n, x);
            let step = p / d;
            x = x - step;
            if step.hi.abs() < 1e-33 {
                break;
            }
        }
        let (_, d) = legendre(n, x);
        let w = Dd::new(2.0) / ((Dd::ONE - x * x) * d * d);
        out.push((x, w));
    }
    out
}

/// $P_n(x)$ and $P_n'(x)$ by the three-term recurrence.
fn legendre(n: usize, x: Dd) -> (Dd, Dd) {
    let (mut p0, mut p1) = (Dd::ONE, x);
    for k in 1..n {
        let kf = k as f64;
        let p2 = (Dd::new(2.0 * kf + 1.0) * x * p1 - Dd::new(kf) * p0) / Dd::new(kf + 1.0);
        p0 = p1;
        p1 = p2;
    }
    let d = Dd::new(n as f64) * (x * p1 - p0) / (x * x - Dd::ONE);
    (p1, d)
}

/// $\int_a^b f$ by `panels` equal Gauss–Legendre panels with the given rule.
pub fn integrate(f: &dyn Fn(Dd) -> Dd, a: Dd, b: Dd, panels: usize, rule: &[(Dd, Dd)]) -> Dd {
    let width = (b - a) / Dd::new(panels as f64);
    let half = width / Dd::new(2.0);
    let mut sum = Dd::ZERO;
    for k in 0..panels {
        let mid = a + width * Dd::new(k as f64) + half;
        for &(x, w) in rule {
            sum = sum + w * f(mid + half * x);
        }
    }
    sum * half
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arithmetic_carries_32_digits() {
        let third = Dd::ONE / Dd::new(3.0);
        let err = (third * Dd::new(3.0) - Dd::ONE).abs();
        assert!(err.hi < 1e-31, "{err:?}");
        let r2 = Dd::new(2.0).sqrt();
        assert!((r2 * r2 - Dd::new(2.0)).abs().hi < 1e-31);
        // sin(π/6) = 1/2 and sin(π/2) = 1 to double-double precision.
        let s = (Dd::PI / Dd::new(6.0)).sin_small();
        assert!((s - Dd::new(0.5)).abs().hi < 1e-31, "{s:?}");
        let s = (Dd::PI / Dd::new(2.0)).sin_small();
        assert!((s - Dd::ONE).abs().hi < 1e-31, "{s:?}");
    }

    #[test]
    fn gauss_legendre_is_exact_for_polynomials_and_accurate_for_analytic_functions() {
        let rule = gauss_legendre(20);
        // ∫₋₁¹ x^38 = 2/39 exactly for a 20-point rule.
        let v = integrate(&|x| x.powi(38), Dd::new(-1.0), Dd::ONE, 1, &rule);
        assert!((v - Dd::new(2.0) / Dd::new(39.0)).abs().hi < 1e-31, "{v:?}");
        // ∫₀¹ 4/(1+x²) = π.
        let v = integrate(
            &|x| Dd::new(4.0) / (Dd::ONE + x * x),
            Dd::ZERO,
            Dd::ONE,
            4,
            &rule,
        );
        assert!((v - Dd::PI).abs().hi < 1e-30, "{v:?}");
    }
}
