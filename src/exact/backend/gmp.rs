//! GMP backend through rug (feature `gmp`).

use rug::integer::Order;
use rug::ops::{DivRounding, NegAssign, Pow};
use rug::{Assign, Integer};

pub(crate) type Big = Integer;

/// Name shown by `asym --version` and in benchmark labels.
pub(crate) const NAME: &str = "gmp (rug)";

pub(crate) fn from_i64(v: i64) -> Big {
    Integer::from(v)
}
pub(crate) fn zero() -> Big {
    Integer::new()
}
pub(crate) fn one() -> Big {
    Integer::from(1)
}
pub(crate) fn is_zero(a: &Big) -> bool {
    a.is_zero()
}
pub(crate) fn signum(a: &Big) -> i32 {
    match a.cmp0() {
        std::cmp::Ordering::Less => -1,
        std::cmp::Ordering::Equal => 0,
        std::cmp::Ordering::Greater => 1,
    }
}
pub(crate) fn add(a: &Big, b: &Big) -> Big {
    Integer::from(a + b)
}
pub(crate) fn sub(a: &Big, b: &Big) -> Big {
    Integer::from(a - b)
}
pub(crate) fn mul(a: &Big, b: &Big) -> Big {
    Integer::from(a * b)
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
    Integer::from(-a)
}
pub(crate) fn neg_assign(a: &mut Big) {
    a.neg_assign();
}
pub(crate) fn abs(a: &Big) -> Big {
    Integer::from(a.abs_ref())
}
/// Quotient and remainder of truncating division (remainder has the sign of `a`).
pub(crate) fn div_rem(a: &Big, b: &Big) -> (Big, Big) {
    let q = Integer::from(a.div_trunc(b));
    let r: Integer = a - &q * b.clone();
    (q, r)
}
/// `a / b` where `b` is known to divide `a`.
pub(crate) fn div_exact(a: &Big, b: &Big) -> Big {
    Integer::from(a.div_exact_ref(b))
}
pub(crate) fn gcd(a: &Big, b: &Big) -> Big {
    Integer::from(a.gcd_ref(b))
}
pub(crate) fn is_divisible(a: &Big, b: &Big) -> bool {
    a.is_divisible(b)
}
pub(crate) fn pow(a: &Big, e: u32) -> Big {
    Integer::from(a.pow(e))
}
pub(crate) fn shl(a: &Big, bits: u64) -> Big {
    let mut r = a.clone();
    r <<= u32::try_from(bits).expect("shift fits in u32");
    r
}
/// Shift right, rounding toward zero on the magnitude.
pub(crate) fn shr_magnitude(a: &Big, bits: u64) -> Big {
    let neg = a.cmp0() == std::cmp::Ordering::Less;
    let mut m = a.clone().abs();
    m >>= u32::try_from(bits).expect("shift fits in u32");
    if neg {
        m.neg_assign();
    }
    m
}
pub(crate) fn bits(a: &Big) -> u64 {
    u64::from(a.significant_bits())
}
pub(crate) fn to_u64_low(a: &Big) -> u64 {
    a.to_digits::<u64>(Order::Lsf).first().copied().unwrap_or(0)
}
pub(crate) fn to_i64(a: &Big) -> Option<i64> {
    a.to_i64()
}
pub(crate) fn to_string_radix10(a: &Big) -> String {
    a.to_string_radix(10)
}
pub(crate) fn parse(s: &str) -> Option<Big> {
    let mut r = Integer::new();
    match Integer::parse(s) {
        Ok(p) => {
            r.assign(p);
            Some(r)
        }
        Err(_) => None,
    }
}
/// Magnitude as little-endian 64-bit limbs, and whether the value is negative.
pub(crate) fn to_limbs(a: &Big) -> (bool, Vec<u64>) {
    (
        a.cmp0() == std::cmp::Ordering::Less,
        a.to_digits::<u64>(Order::Lsf),
    )
}
pub(crate) fn from_limbs(negative: bool, limbs: &[u64]) -> Big {
    let mut r = Integer::from_digits(limbs, Order::Lsf);
    if negative {
        r.neg_assign();
    }
    r
}
