//! Padé approximants in binary floating point of any precision, for `f64` coefficients at
//! high order.
//!
//! The exact route ([`super::pade::Pade::new_f64`]) eliminates on the cleared integer
//! Toeplitz matrix, whose entries carry the whole common denominator of $f_0 \dots f_{l+m}$
//! (tens of thousands of bits at $K = 81$) and whose minors grow $m$ times larger: its cost
//! grows like $K^7$. What a resummation reads are `f64` coefficients, so here the same system
//! $\sum_{i=1}^m q_i f_{k-i} = -f_k$, $k = l+1 \dots l+m$, is solved by Gaussian elimination
//! with partial pivoting in floating point of $P$ bits (an integer mantissa and a binary
//! exponent, every operation rounded toward zero to $P$ bits), and $p_k = \sum_i q_i f_{k-i}$.
//!
//! **Error.** The system is ill conditioned (a Toeplitz matrix of a series with a finite
//! radius loses about a fixed number of bits per row), so no fixed precision is safe. The
//! solve is run at $P$ and at $2P$ bits; the result is accepted when every coefficient of the
//! two agrees to $2^{-60}$ relative (the $2P$ run's error being far below the $P$ run's, their
//! difference bounds the $P$ run's error, an estimate, not a proof), and $P$ doubles
//! otherwise. The tests compare with the exact route coefficient by coefficient.

use super::pade::{toeplitz_system, PadeError, PadeF64};
use crate::exact::integer::pow2;
use crate::exact::{Integer, Rational};

/// $m\,2^e$ with $|m| < 2^P$ (rounded toward zero on every operation).
#[derive(Clone, Debug)]
struct Float {
    mantissa: Integer,
    exponent: i64,
}

impl Float {
    fn zero() -> Float {
        Float {
            mantissa: Integer::zero(),
            exponent: 0,
        }
    }
    /// Rounds `mantissa · 2^exponent` to `bits` bits.
    fn rounded(mantissa: Integer, exponent: i64, bits: u64) -> Float {
        let excess = mantissa.bits().saturating_sub(bits);
        if excess == 0 {
            return Float { mantissa, exponent };
        }
        Float {
            mantissa: mantissa.shr_magnitude(excess),
            exponent: exponent + excess as i64,
        }
    }
    fn of(x: &Rational, bits: u64) -> Float {
        if x.is_zero() {
            return Float::zero();
        }
        // n/d with the quotient carrying `bits` bits.
        let (n, d) = (x.numer(), x.denom());
        let shift = bits as i64 + d.bits() as i64 - n.bits() as i64 + 1;
        let (q, _) = if shift >= 0 {
            n.shl(shift as u64).div_rem(d)
        } else {
            n.div_rem(&d.shl((-shift) as u64))
        };
        Float::rounded(q, -shift, bits)
    }
    fn is_zero(&self) -> bool {
        self.mantissa.is_zero()
    }
    /// $\log_2 |x|$, roughly: for pivoting.
    fn magnitude(&self) -> i64 {
        if self.is_zero() {
            i64::MIN
        } else {
            self.mantissa.bits() as i64 + self.exponent
        }
    }
    fn mul(&self, y: &Float, bits: u64) -> Float {
        Float::rounded(
            &self.mantissa * &y.mantissa,
            self.exponent + y.exponent,
            bits,
        )
    }
    fn sub(&self, y: &Float, bits: u64) -> Float {
        if y.is_zero() {
            return self.clone();
        }
        if self.is_zero() {
            return Float {
                mantissa: -&y.mantissa,
                exponent: y.exponent,
            };
        }
        // Align to the smaller exponent, but no further than `bits` + 2 below the larger
        // magnitude: lower bits cannot reach the rounded result.
        let floor = self.magnitude().max(y.magnitude()) - bits as i64 - 2;
        let e = self.exponent.min(y.exponent).max(floor);
        let align = |x: &Float| {
            if x.exponent >= e {
                x.mantissa.shl((x.exponent - e) as u64)
            } else {
                x.mantissa.shr_magnitude((e - x.exponent) as u64)
            }
        };
        Float::rounded(&align(self) - &align(y), e, bits)
    }
    fn add(&self, y: &Float, bits: u64) -> Float {
        let minus = Float {
            mantissa: -&y.mantissa,
            exponent: y.exponent,
        };
        self.sub(&minus, bits)
    }
    fn div(&self, y: &Float, bits: u64) -> Float {
        let shift = bits as i64 + y.mantissa.bits() as i64 - self.mantissa.bits() as i64 + 1;
        let n = if shift >= 0 {
            self.mantissa.shl(shift as u64)
        } else {
            self.mantissa.shr_magnitude((-shift) as u64)
        };
        let (q, _) = n.div_rem(&y.mantissa);
        Float::rounded(q, self.exponent - y.exponent - shift, bits)
    }
    fn to_f64(&self) -> f64 {
        if self.is_zero() {
            return 0.0;
        }
        // The top 64 bits, then the binary exponent.
        let b = self.mantissa.bits();
        let drop = b.saturating_sub(64);
        let top = self.mantissa.shr_magnitude(drop);
        let v = crate::exact::integer::ratio_to_f64(&top, &Integer::one());
        v * pow2(self.exponent + drop as i64)
    }
}

/// $[l/m]$ at `bits` bits of precision.
fn solve(f: &[Float], l: usize, m: usize, bits: u64) -> Result<PadeF64, PadeError> {
    let mut a = toeplitz_system(f, l, m, Float::zero(), |x| Float::zero().sub(x, bits))?;
    for c in 0..m {
        let pivot = (c..m)
            .max_by_key(|&r| a[r][c].magnitude())
            .filter(|&r| !a[r][c].is_zero())
            .ok_or(PadeError::Singular { l, m })?;
        a.swap(c, pivot);
        let (top, rest) = a.split_at_mut(c + 1);
        let p = &top[c];
        for row in rest.iter_mut() {
            if row[c].is_zero() {
                continue;
            }
            let factor = row[c].div(&p[c], bits);
            for j in c + 1..=m {
                row[j] = row[j].sub(&factor.mul(&p[j], bits), bits);
            }
            row[c] = Float::zero();
        }
    }
    let mut q = vec![Float::zero(); m];
    for i in (0..m).rev() {
        let mut acc = a[i][m].clone();
        for j in i + 1..m {
            acc = acc.sub(&a[i][j].mul(&q[j], bits), bits);
        }
        q[i] = acc.div(&a[i][i], bits);
    }
    let one = Float::of(&Rational::one(), bits);
    let mut weights = vec![one];
    weights.extend(q);
    let numerator: Vec<f64> = (0..=l)
        .map(|k| {
            let mut s = Float::zero();
            for (i, w) in weights.iter().enumerate().take(k + 1) {
                s = s.add(&w.mul(&f[k - i], bits), bits);
            }
            s.to_f64()
        })
        .collect();
    Ok(PadeF64 {
        numerator,
        denominator: weights.iter().map(Float::to_f64).collect(),
    })
}

/// Whether two approximants agree to $2^{-60}$ relative in every coefficient.
fn agree(a: &PadeF64, b: &PadeF64) -> bool {
    let close = |x: &f64, y: &f64| (x - y).abs() <= 2f64.powi(-60) * x.abs().max(y.abs());
    a.numerator
        .iter()
        .zip(&b.numerator)
        .all(|(x, y)| close(x, y))
        && a.denominator
            .iter()
            .zip(&b.denominator)
            .all(|(x, y)| close(x, y))
}

/// Precision past which the floating route gives up (and the caller may take the exact one).
const MAX_BITS: u64 = 1 << 16;

/// $[l/m]$ of $\sum_j f_j w^j$ with `f64` coefficients, solved in floating point at the
/// precision at which two runs ($P$ and $2P$ bits) agree (module notes); `Ok(None)` when no
/// precision up to $2^{16}$ bits does.
pub fn pade_f64(f: &[Rational], l: usize, m: usize) -> Result<Option<PadeF64>, PadeError> {
    // The system's shape (and its refusal of too short a series) before any rounding.
    toeplitz_system(f, l, m, Rational::zero(), |x| -x)?;
    let mut bits = 128 + 16 * m as u64;
    let rounded =
        |bits: u64| -> Vec<Float> { f[..=l + m].iter().map(|x| Float::of(x, bits)).collect() };
    let mut low = solve(&rounded(bits), l, m, bits)?;
    while bits < MAX_BITS {
        let high = solve(&rounded(2 * bits), l, m, 2 * bits)?;
        if agree(&low, &high) {
            return Ok(Some(high));
        }
        low = high;
        bits *= 2;
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::pade::Pade;

    #[test]
    fn floats_round_trip_and_combine() {
        let bits = 200;
        let x = Float::of(&Rational::ratio(-7, 3), bits);
        let y = Float::of(&Rational::ratio(5, 11), bits);
        assert!((x.to_f64() + 7.0 / 3.0).abs() < 1e-15);
        assert!((x.mul(&y, bits).to_f64() + 35.0 / 33.0).abs() < 1e-15);
        assert!((x.add(&y, bits).to_f64() + 7.0 / 3.0 - 5.0 / 11.0).abs() < 1e-15);
        assert!((x.div(&y, bits).to_f64() + 77.0 / 15.0).abs() < 1e-14);
        let big = Float::of(&Rational::from_integer(Integer::from(3).pow(900)), bits);
        assert_eq!(big.mul(&big.div(&big, bits), bits).to_f64(), f64::INFINITY);
        let tiny = Float::of(
            &Rational::new(Integer::one(), Integer::from(3).pow(200)),
            bits,
        );
        assert!((tiny.to_f64() / 3f64.powi(-200) - 1.0).abs() < 1e-14);
    }

    #[test]
    fn agrees_with_the_exact_route_on_an_arbitrary_series() {
        let f: Vec<Rational> = (0..13i64)
            .map(|k| Rational::ratio((k * 37 % 23) - 11, 1 + (k * k * 7) % 19))
            .collect();
        for (l, m) in [(0, 1), (1, 1), (2, 3), (5, 6), (6, 6), (4, 0)] {
            let exact = Pade::new(&f, l, m).unwrap().to_f64();
            let fast = pade_f64(&f, l, m).unwrap().unwrap();
            for (a, b) in exact
                .numerator
                .iter()
                .chain(&exact.denominator)
                .zip(fast.numerator.iter().chain(&fast.denominator))
            {
                assert!(
                    (a - b).abs() <= 4.0 * f64::EPSILON * a.abs(),
                    "[{l}/{m}]: {a} {b}"
                );
            }
        }
    }
}
