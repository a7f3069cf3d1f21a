//! Exact rationals in canonical form.

use super::integer::{ratio_to_f64, Integer};

/// A rational number $n/d$ in canonical form: $d > 0$ and $\gcd(n, d) = 1$.
///
/// The fields are private and every constructor normalises, so equal numbers are equal
/// values (and print equally) by construction.
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct Rational {
    num: Integer,
    den: Integer,
}

impl Default for Rational {
    fn default() -> Self {
        Rational::zero()
    }
}

impl Rational {
    /// $n/d$, normalised.
    ///
    /// # Panics
    /// If $d = 0$ (a division by zero is a bug in the caller, never user input).
    pub fn new(num: Integer, den: Integer) -> Self {
        assert!(!den.is_zero(), "Rational::new: zero denominator");
        let g = num.gcd(&den);
        let (mut num, mut den) = if g.is_one() {
            (num, den)
        } else {
            (num.div_exact(&g), den.div_exact(&g))
        };
        if den.is_negative() {
            num.neg_in_place();
            den.neg_in_place();
        }
        Rational { num, den }
    }
    /// $n/d$ for parts already known to be canonical (checked in debug builds).
    pub(crate) fn from_canonical(num: Integer, den: Integer) -> Self {
        debug_assert!(den.signum() > 0 && num.gcd(&den).is_one());
        Rational { num, den }
    }
    pub fn from_integer(n: Integer) -> Self {
        Rational {
            num: n,
            den: Integer::one(),
        }
    }
    /// $n/d$ from machine integers.
    pub fn ratio(n: i64, d: i64) -> Self {
        Rational::new(Integer::from(n), Integer::from(d))
    }
    pub fn zero() -> Self {
        Rational::from_integer(Integer::zero())
    }
    pub fn one() -> Self {
        Rational::from_integer(Integer::one())
    }
    pub fn numer(&self) -> &Integer {
        &self.num
    }
    pub fn denom(&self) -> &Integer {
        &self.den
    }
    pub fn into_parts(self) -> (Integer, Integer) {
        (self.num, self.den)
    }
    pub fn is_zero(&self) -> bool {
        self.num.is_zero()
    }
    pub fn is_one(&self) -> bool {
        self.num.is_one() && self.den.is_one()
    }
    pub fn is_integer(&self) -> bool {
        self.den.is_one()
    }
    pub fn signum(&self) -> i32 {
        self.num.signum()
    }
    pub fn is_negative(&self) -> bool {
        self.num.is_negative()
    }
    pub fn abs(&self) -> Self {
        Rational {
            num: self.num.abs(),
            den: self.den.clone(),
        }
    }
    /// $1/q$.
    ///
    /// # Panics
    /// If $q = 0$.
    pub fn recip(&self) -> Self {
        Rational::new(self.den.clone(), self.num.clone())
    }
    /// $q^e$ for $e \ge 0$.
    pub fn pow(&self, e: u32) -> Self {
        Rational::from_canonical(self.num.pow(e), self.den.pow(e))
    }
    /// A decimal `[±]digits[.digits][e±n]` as the exact rational it denotes (`0.3` is 3/10);
    /// `None` for anything else, or exponents beyond ±400 (no input in any accepted range
    /// needs them, and 10^n is built exactly).
    pub fn from_decimal(t: &str) -> Option<Self> {
        let (mantissa, exponent) = match t.find(['e', 'E']) {
            Some(i) => (&t[..i], t[i + 1..].parse::<i64>().ok()?),
            None => (t, 0),
        };
        let body = mantissa.strip_prefix(['+', '-']).unwrap_or(mantissa);
        let (int, frac) = body.split_once('.').unwrap_or((body, ""));
        let digits = format!("{int}{frac}");
        if digits.is_empty() || !digits.bytes().all(|c| c.is_ascii_digit()) {
            return None;
        }
        if exponent.abs() > 400 {
            return None;
        }
        let shift = frac.len() as i64 - exponent;
        let mut n: Integer = digits.parse().ok()?;
        if mantissa.starts_with('-') {
            n = -n;
        }
        let ten = Rational::from(10);
        let n = Rational::from_integer(n);
        Some(if shift >= 0 {
            &n / &ten.pow(shift as u32)
        } else {
            &n * &ten.pow((-shift) as u32)
        })
    }
    /// The rational equal to a finite `f64`, exactly (every `f64` is a dyadic rational).
    ///
    /// # Panics
    /// If `x` is not finite (a caller's bug: infinities and NaN are not numbers).
    pub fn from_f64_exact(x: f64) -> Self {
        assert!(x.is_finite(), "{x} is not a finite f64");
        if x == 0.0 {
            return Rational::from(0);
        }
        let bits = x.to_bits();
        let exp = ((bits >> 52) & 0x7ff) as i64;
        let mant = bits & ((1u64 << 52) - 1);
        // value = m · 2^e, with the subnormals' exponent fixed at −1074.
        let (m, e) = if exp == 0 {
            (mant, -1074)
        } else {
            (mant | (1 << 52), exp - 1075)
        };
        let m = Integer::from(m as i64);
        let two = Integer::from(2);
        let q = if e >= 0 {
            Rational::from_integer(&m * &two.pow(e as u32))
        } else {
            Rational::new(m, two.pow((-e) as u32))
        };
        if x < 0.0 {
            -q
        } else {
            q
        }
    }
    /// Nearest `f64` (correctly rounded, identical on both backends).
    pub fn to_f64(&self) -> f64 {
        ratio_to_f64(&self.num, &self.den)
    }
}

impl From<Integer> for Rational {
    fn from(n: Integer) -> Self {
        Rational::from_integer(n)
    }
}
impl From<i64> for Rational {
    fn from(n: i64) -> Self {
        Rational::from_integer(Integer::from(n))
    }
}

impl PartialOrd for Rational {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Rational {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        // Denominators are positive, so cross-multiplication preserves order.
        (&self.num * &other.den).cmp(&(&other.num * &self.den))
    }
}

impl std::str::FromStr for Rational {
    type Err = super::ParseError;
    /// Parses `n` or `n/d`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let err = || super::ParseError(s.to_string());
        match s.split_once('/') {
            None => Ok(Rational::from_integer(s.parse()?)),
            Some((n, d)) => {
                // The sign belongs in front of the numerator only.
                if !d.trim().starts_with(|c: char| c.is_ascii_digit()) {
                    return Err(err());
                }
                let d: Integer = d.parse()?;
                if d.is_zero() {
                    return Err(err());
                }
                Ok(Rational::new(n.parse()?, d))
            }
        }
    }
}
