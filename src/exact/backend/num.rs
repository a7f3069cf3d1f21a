//! Pure-Rust backend: num-bigint.

use num_bigint::{BigInt, BigUint, Sign};
use num_integer::Integer as _;
use num_traits::{One, Signed, ToPrimitive, Zero};

pub(crate) type Big = BigInt;

/// Name shown by `asym --version` and in benchmark labels.
pub(crate) const NAME: &str = "num-bigint";

pub(crate) fn from_i64(v: i64) -> Big {
    BigInt::from(v)
}
pub(crate) fn zero() -> Big {
    BigInt::zero()
}
pub(crate) fn one() -> Big {
    BigInt::one()
}
pub(crate) fn is_zero(a: &Big) -> bool {
    a.is_zero()
}
pub(crate) fn signum(a: &Big) -> i32 {
    match a.sign() {
        Sign::Minus => -1,
        Sign::NoSign => 0,
        Sign::Plus => 1,
    }
}
pub(crate) fn add(a: &Big, b: &Big) -> Big {
    a + b
}
pub(crate) fn sub(a: &Big, b: &Big) -> Big {
    a - b
}
pub(crate) fn mul(a: &Big, b: &Big) -> Big {
    a * b
}
pub(crate) fn add_assign(a: &mut Big, b: &Big) {
    *a += b;
}
pub(crate) fn sub_assign(a: &mut Big, b: &Big) {
    *a -= b;
}
pub(crate) fn mul_assign(a: &mut Big, b: &Big) {
    *a *= b;
}
pub(crate) fn neg(a: &Big) -> Big {
    -a
}
pub(crate) fn neg_assign(a: &mut Big) {
    *a = -std::mem::take(a);
}
pub(crate) fn abs(a: &Big) -> Big {
    a.abs()
}
/// Quotient and remainder of truncating division (remainder has the sign of `a`).
pub(crate) fn div_rem(a: &Big, b: &Big) -> (Big, Big) {
    a.div_rem(b)
}
/// `a / b` where `b` is known to divide `a`.
pub(crate) fn div_exact(a: &Big, b: &Big) -> Big {
    a / b
}
/// num-bigint's binary gcd shifts the larger operand bit by bit, which is quadratic in its
/// length even when the other operand is tiny (a content numerator against a denominator of
/// thousands of digits). One Euclidean step first brings both to the smaller size.
pub(crate) fn gcd(a: &Big, b: &Big) -> Big {
    let (a, b) = (a.magnitude(), b.magnitude());
    let (big, small) = if a.bits() >= b.bits() { (a, b) } else { (b, a) };
    if small.is_zero() {
        return BigInt::from(big.clone());
    }
    if big.bits() > small.bits() + 64 {
        return BigInt::from((big % small).gcd(small));
    }
    BigInt::from(big.gcd(small))
}
pub(crate) fn is_divisible(a: &Big, b: &Big) -> bool {
    a.is_multiple_of(b)
}
pub(crate) fn pow(a: &Big, e: u32) -> Big {
    num_traits::Pow::pow(a, e)
}
pub(crate) fn shl(a: &Big, bits: u64) -> Big {
    a << bits
}
/// Shift right, rounding toward zero on the magnitude.
pub(crate) fn shr_magnitude(a: &Big, bits: u64) -> Big {
    let (s, m) = (a.sign(), a.magnitude() >> bits);
    BigInt::from_biguint(s, m)
}
pub(crate) fn bits(a: &Big) -> u64 {
    a.bits()
}
pub(crate) fn to_u64_low(a: &Big) -> u64 {
    a.magnitude().iter_u64_digits().next().unwrap_or(0)
}
pub(crate) fn to_i64(a: &Big) -> Option<i64> {
    a.to_i64()
}
pub(crate) fn to_string_radix10(a: &Big) -> String {
    a.to_str_radix(10)
}
pub(crate) fn parse(s: &str) -> Option<Big> {
    BigInt::parse_bytes(s.as_bytes(), 10)
}
/// Magnitude as little-endian 64-bit limbs, and whether the value is negative.
pub(crate) fn to_limbs(a: &Big) -> (bool, Vec<u64>) {
    (a.sign() == Sign::Minus, a.magnitude().to_u64_digits())
}
pub(crate) fn from_limbs(negative: bool, limbs: &[u64]) -> Big {
    let mut digits = Vec::with_capacity(2 * limbs.len());
    for &l in limbs {
        digits.push(l as u32);
        digits.push((l >> 32) as u32);
    }
    let m = BigUint::new(digits);
    let sign = if m.is_zero() {
        Sign::NoSign
    } else if negative {
        Sign::Minus
    } else {
        Sign::Plus
    };
    BigInt::from_biguint(sign, m)
}
