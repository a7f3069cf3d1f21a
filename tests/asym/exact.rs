//! The exact scalars: canonical form, parsing, correctly rounded conversion.

use asym::exact::{Integer, Rational};
use proptest::prelude::*;

#[test]
fn rationals_are_canonical_by_construction() {
    let q = Rational::new(Integer::from(6), Integer::from(-4));
    assert_eq!(q.numer(), &Integer::from(-3));
    assert_eq!(q.denom(), &Integer::from(2));
    assert_eq!(q, Rational::ratio(-3, 2));
    assert_eq!(q.to_string(), "-3/2");
    assert_eq!(Rational::ratio(0, -7), Rational::zero());
    assert_eq!("12/-8".parse::<Rational>().ok(), None, "sign only in front");
    assert_eq!("-12/8".parse::<Rational>().unwrap(), Rational::ratio(-3, 2));
    assert!("1/0".parse::<Rational>().is_err());
    assert!("x".parse::<Integer>().is_err());
}

#[test]
fn huge_rationals_convert_to_the_nearest_double() {
    // 3^2000 / 3^1999 = 3: the conversion must not overflow through either part.
    let q = Rational::new(Integer::from(3).pow(2000), Integer::from(3).pow(1999));
    assert_eq!(q.to_f64(), 3.0);
    let tiny = Rational::new(Integer::one(), Integer::from(2).pow(1074));
    assert_eq!(tiny.to_f64(), f64::from_bits(1), "smallest subnormal");
    let big = Rational::new(Integer::from(10).pow(400), Integer::one());
    assert_eq!(big.to_f64(), f64::INFINITY);
    // 1/3 and 2/3 round to the same doubles as IEEE division.
    assert_eq!(Rational::ratio(1, 3).to_f64(), 1.0 / 3.0);
    assert_eq!(Rational::ratio(-2, 3).to_f64(), -2.0 / 3.0);
}

proptest! {
    // IEEE division of integers below 2^53 is correctly rounded: the exact conversion must
    // agree bit for bit, including halfway cases.
    #[test]
    fn to_f64_is_correctly_rounded(n in -(1i64 << 53)..(1i64 << 53), d in 1i64..(1i64 << 53)) {
        prop_assert_eq!(Rational::ratio(n, d).to_f64(), n as f64 / d as f64);
    }

    #[test]
    fn field_identities(a in -1000i64..1000, b in 1i64..1000, c in -1000i64..1000, d in 1i64..1000) {
        let x = Rational::ratio(a, b);
        let y = Rational::ratio(c, d);
        prop_assert_eq!(&(&x + &y) - &y, x.clone());
        prop_assert_eq!(&x * &y, Rational::ratio(a * c, b * d));
        if c != 0 {
            prop_assert_eq!(&(&x * &y) / &y, x.clone());
        }
        prop_assert_eq!((&x + &y).to_string().parse::<Rational>().unwrap(), &x + &y);
    }
}

/// $a b^{-1} \bmod m$ by the plain extended Euclidean algorithm (independent of the Lehmer
/// blocks inside `rational_reconstruction`).
fn residue_mod(q: &Rational, m: &Integer) -> Integer {
    let (mut r0, mut r1) = (m.clone(), q.denom().div_rem(m).1);
    let (mut s0, mut s1) = (Integer::zero(), Integer::one());
    while !r1.is_zero() {
        let (k, r) = r0.div_rem(&r1);
        let s = &s0 - &(&k * &s1);
        (r0, r1) = (r1, r);
        (s0, s1) = (s1, s);
    }
    let (_, mut r) = (q.numer() * &s0).div_rem(m);
    if r.is_negative() {
        r = &r + m;
    }
    r
}

/// An integer from 64-bit limbs, for random big values.
fn from_words(words: &[u64], negative: bool) -> Integer {
    let mut x = Integer::zero();
    for &w in words {
        x = &(&x * &Integer::from(u64::MAX)) + &Integer::from(w);
    }
    if negative {
        -x
    } else {
        x
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Rational reconstruction returns every fraction within its bound, of any size, through
    /// both the Lehmer blocks (large values) and plain steps (the last ~128 bits): the basis
    /// of the multimodular lift engine.
    #[test]
    fn reconstruction_recovers_random_fractions(
        num in proptest::collection::vec(any::<u64>(), 1..12),
        den in proptest::collection::vec(any::<u64>(), 1..12),
        negative in any::<bool>(),
    ) {
        let q = Rational::new(from_words(&num, negative), from_words(&den, false) + Integer::one());
        // A modulus with both |a| and |b| below its bound 2^⌊(bits(M) − 2)/2⌋: a power of a
        // large prime.
        let bits = 2 * q.numer().bits().max(q.denom().bits()) + 4;
        let m = Integer::from(1_000_000_007i64).pow((bits / 29 + 1) as u32);
        let r = residue_mod(&q, &m);
        prop_assert_eq!(asym::exact::reconstruct::rational_reconstruction(&r, &m), Some(q));
    }
}
