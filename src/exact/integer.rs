//! Arbitrary-precision integers: the ground ring of every exact computation.

use super::backend::{self as b, Big};

/// An arbitrary-precision signed integer.
///
/// A thin wrapper over the selected backend (num-bigint by default, GMP with feature `gmp`);
/// the wrapper exists so that no code outside [`crate::exact`] names a bignum library, and
/// so that both backends are held to one API and one set of tests.
#[derive(Clone, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Integer(pub(crate) Big);

impl Default for Integer {
    fn default() -> Self {
        Integer::zero()
    }
}

impl Integer {
    /// $0$.
    pub fn zero() -> Self {
        Integer(b::zero())
    }
    /// $1$.
    pub fn one() -> Self {
        Integer(b::one())
    }
    pub fn is_zero(&self) -> bool {
        b::is_zero(&self.0)
    }
    pub fn is_one(&self) -> bool {
        *self == Integer::one()
    }
    /// $-1$, $0$ or $1$.
    pub fn signum(&self) -> i32 {
        b::signum(&self.0)
    }
    pub fn is_negative(&self) -> bool {
        self.signum() < 0
    }
    pub fn abs(&self) -> Self {
        Integer(b::abs(&self.0))
    }
    /// Greatest common divisor, non-negative; $\gcd(0, 0) = 0$.
    pub fn gcd(&self, other: &Self) -> Self {
        Integer(b::gcd(&self.0, &other.0))
    }
    /// Least common multiple, non-negative.
    pub fn lcm(&self, other: &Self) -> Self {
        if self.is_zero() || other.is_zero() {
            return Integer::zero();
        }
        let g = self.gcd(other);
        (&self.div_exact(&g) * other).abs()
    }
    /// `self / d`, for a `d` known to divide `self` exactly (cheaper than general division).
    pub fn div_exact(&self, d: &Self) -> Self {
        debug_assert!(
            self.is_divisible_by(d),
            "div_exact: {self} / {d} is not exact"
        );
        Integer(b::div_exact(&self.0, &d.0))
    }
    pub fn is_divisible_by(&self, d: &Self) -> bool {
        b::is_divisible(&self.0, &d.0)
    }
    /// Truncating division: $a = q d + r$, $|r| < |d|$, $r$ with the sign of $a$.
    pub fn div_rem(&self, d: &Self) -> (Self, Self) {
        let (q, r) = b::div_rem(&self.0, &d.0);
        (Integer(q), Integer(r))
    }
    pub fn pow(&self, e: u32) -> Self {
        Integer(b::pow(&self.0, e))
    }
    /// $a \cdot 2^k$.
    pub fn shl(&self, k: u64) -> Self {
        Integer(b::shl(&self.0, k))
    }
    /// $\operatorname{sgn}(a) \lfloor |a| / 2^k \rfloor$.
    pub fn shr_magnitude(&self, k: u64) -> Self {
        Integer(b::shr_magnitude(&self.0, k))
    }
    /// Number of significant bits of $|a|$ ($0$ for $0$).
    pub fn bits(&self) -> u64 {
        b::bits(&self.0)
    }
    pub fn to_i64(&self) -> Option<i64> {
        b::to_i64(&self.0)
    }
    /// The name of the bignum backend this build uses.
    pub fn backend_name() -> &'static str {
        b::NAME
    }
    /// Magnitude as little-endian 64-bit limbs, and whether the value is negative.
    pub(crate) fn to_limbs(&self) -> (bool, Vec<u64>) {
        b::to_limbs(&self.0)
    }
    pub(crate) fn from_limbs(negative: bool, limbs: &[u64]) -> Self {
        Integer(b::from_limbs(negative, limbs))
    }
    /// The low 64 bits of $|a|$.
    pub(crate) fn low_u64(&self) -> u64 {
        b::to_u64_low(&self.0)
    }
    pub(crate) fn neg_in_place(&mut self) {
        b::neg_assign(&mut self.0);
    }
}

impl From<i64> for Integer {
    fn from(v: i64) -> Self {
        Integer(b::from_i64(v))
    }
}
impl From<i32> for Integer {
    fn from(v: i32) -> Self {
        Integer(b::from_i64(i64::from(v)))
    }
}
impl From<u32> for Integer {
    fn from(v: u32) -> Self {
        Integer(b::from_i64(i64::from(v)))
    }
}
impl From<usize> for Integer {
    fn from(v: usize) -> Self {
        Integer::from(u64::try_from(v).expect("usize fits in u64"))
    }
}
impl From<i128> for Integer {
    fn from(v: i128) -> Self {
        let m = v.unsigned_abs();
        Integer::from_limbs(v < 0, &[m as u64, (m >> 64) as u64])
    }
}
impl From<u64> for Integer {
    fn from(v: u64) -> Self {
        Integer::from_limbs(false, &[v])
    }
}

impl std::str::FromStr for Integer {
    type Err = super::ParseError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let t = s.trim();
        let body = t.strip_prefix(['-', '+']).unwrap_or(t);
        if body.is_empty() || !body.bytes().all(|c| c.is_ascii_digit()) {
            return Err(super::ParseError(s.to_string()));
        }
        b::parse(t.strip_prefix('+').unwrap_or(t))
            .map(Integer)
            .ok_or_else(|| super::ParseError(s.to_string()))
    }
}

/// Correctly rounded (round-half-to-even) value of $n / d$ as `f64`, for $d > 0$.
///
/// Computed from integer operations only, so that both backends print identical decimals.
pub(crate) fn ratio_to_f64(n: &Integer, d: &Integer) -> f64 {
    debug_assert!(d.signum() > 0);
    if n.is_zero() {
        return 0.0;
    }
    let neg = n.is_negative();
    let n = n.abs();
    // Scale so that the integer quotient has 65 or 66 significant bits: 53 for the mantissa,
    // the rest (with the remainder as a sticky bit) for correct rounding.
    let shift = 66i64 - (n.bits() as i64 - d.bits() as i64);
    let (num, den) = if shift >= 0 {
        (n.shl(shift as u64), d.clone())
    } else {
        (n, d.shl((-shift) as u64))
    };
    let (q, r) = num.div_rem(&den);
    let qbits = q.bits() as i64;
    // Binary exponent of the result's leading bit.
    let e = qbits - 1 - shift;
    let q = q.low_u64() as u128 | ((q.shr_magnitude(64).low_u64() as u128) << 64);
    let sticky = !r.is_zero();
    let value = round_to_f64(q, qbits as u32, e, sticky);
    if neg {
        -value
    } else {
        value
    }
}

/// Round the integer `q` (of `qbits` significant bits, leading bit of weight $2^e$) to `f64`.
fn round_to_f64(q: u128, qbits: u32, e: i64, sticky: bool) -> f64 {
    // Number of mantissa bits available: 53 for normal numbers, fewer when subnormal.
    let keep: i64 = if e >= -1022 { 53 } else { 53 - (-1022 - e) };
    if keep <= 0 {
        // Below half the smallest subnormal, or exactly representable as rounding to it.
        let half_min = e == -1075 && keep == 0;
        return if half_min && (q.count_ones() > 1 || sticky) {
            f64::from_bits(1)
        } else {
            0.0
        };
    }
    let drop = qbits as i64 - keep;
    let (mut m, round_up) = if drop > 0 {
        let m = q >> drop;
        let rem = q & ((1u128 << drop) - 1);
        let half = 1u128 << (drop - 1);
        let up = rem > half || (rem == half && (sticky || m & 1 == 1));
        (m, up)
    } else {
        (q << (-drop), false)
    };
    let mut e = e;
    if round_up {
        m += 1;
        if m >> keep != 0 {
            m >>= 1;
            e += 1;
        }
    }
    if e > 1023 {
        return f64::INFINITY;
    }
    // m has `keep` bits with weight of its top bit 2^e; value = m * 2^(e - keep + 1).
    let m = m as f64;
    m * pow2(e - keep + 1)
}

/// $2^k$ as `f64`, split so that each factor stays inside the normal range.
pub(crate) fn pow2(k: i64) -> f64 {
    let mut v = 1.0f64;
    let mut k = k;
    while k > 1000 {
        v *= 2f64.powi(1000);
        k -= 1000;
    }
    while k < -1000 {
        v *= 2f64.powi(-1000);
        k += 1000;
    }
    v * 2f64.powi(k as i32)
}

impl Integer {
    /// Nearest `f64` (round-half-to-even).
    pub fn to_f64(&self) -> f64 {
        ratio_to_f64(self, &Integer::one())
    }
}
