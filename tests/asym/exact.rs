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
