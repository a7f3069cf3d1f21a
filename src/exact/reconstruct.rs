//! Rational reconstruction: the fraction $a/b$ with small $|a|, |b|$ that a residue modulo
//! $M$ stands for.
//!
//! If $r \equiv a b^{-1} \pmod M$ with $|a|, |b| < B$ and $2B^2 \le M$, then $a/b$ is the
//! only such fraction, and the extended Euclidean algorithm on $(M, r)$ finds it: the first
//! remainder below $B$, over its cofactor (Wang's algorithm). The Euclidean steps are taken
//! in blocks decided on the leading 63 bits (Lehmer's algorithm, Knuth's Algorithm 4.5.2 L),
//! so that the big numbers are touched once per block of about thirty quotients instead of
//! once per quotient.

use super::integer::Integer;
use super::rational::Rational;

/// The bound $B = 2^{\lfloor(\mathrm{bits}(M) - 2)/2\rfloor}$ on numerator and denominator
/// under which reconstruction modulo $M$ is unique ($2B^2 \le 2^{\mathrm{bits}(M)-1} \le M$).
fn bound(modulus: &Integer) -> Integer {
    Integer::one().shl(modulus.bits().saturating_sub(2) / 2)
}

/// The unique $a/b$ with $|a|, |b| < B$ and $a \equiv b r \pmod M$, or `None` when no fraction
/// that small exists (more moduli are needed).
pub fn rational_reconstruction(residue: &Integer, modulus: &Integer) -> Option<Rational> {
    let b = bound(modulus);
    let (_, mut r1) = residue.div_rem(modulus);
    if r1.is_negative() {
        r1 = &r1 + modulus;
    }
    let mut r0 = modulus.clone();
    let (mut s0, mut s1) = (Integer::zero(), Integer::one());
    // A block lowers the remainders by at most the 63 bits it was decided on: while r₁ is
    // this far above B, a block cannot step past the first remainder below B.
    let far = b.bits() + 2 * 64;
    while r1 >= b {
        if r1.bits() > far {
            if let Some([a, bb, c, d]) = lehmer_block(&r0, &r1) {
                let combine = |x: &Integer, y: &Integer, p: i128, q: i128| {
                    &(x * &Integer::from(p)) + &(y * &Integer::from(q))
                };
                (r0, r1) = (combine(&r0, &r1, a, bb), combine(&r0, &r1, c, d));
                (s0, s1) = (combine(&s0, &s1, a, bb), combine(&s0, &s1, c, d));
                continue;
            }
        }
        let (q, r) = r0.div_rem(&r1);
        let s = &s0 - &(&q * &s1);
        (r0, r1) = (r1, r);
        (s0, s1) = (s1, s);
    }
    if s1.abs() >= b || !r1.gcd(&s1).is_one() {
        return None;
    }
    Some(Rational::new(r1, s1))
}

/// The matrix $\begin{pmatrix} A & B \\ C & D \end{pmatrix}$ of as many Euclidean steps
/// on $(u, v)$, $u \ge v > 0$, as the leading 63 bits of $u$ (and the same bits of $v$)
/// determine: the quotient of each step is taken only when the smallest and largest values
/// the hidden low bits allow give the same one. `None` when not even one step is certain.
fn lehmer_block(u: &Integer, v: &Integer) -> Option<[i128; 4]> {
    let shift = u.bits().saturating_sub(63);
    let mut uh = u.shr_magnitude(shift).low_u64() as i128;
    let mut vh = v.shr_magnitude(shift).low_u64() as i128;
    let (mut a, mut b, mut c, mut d) = (1i128, 0i128, 0i128, 1i128);
    loop {
        if vh + c == 0 || vh + d == 0 {
            break;
        }
        let q = (uh + a) / (vh + c);
        if q != (uh + b) / (vh + d) {
            break;
        }
        (a, c) = (c, a - q * c);
        (b, d) = (d, b - q * d);
        (uh, vh) = (vh, uh - q * vh);
    }
    (b != 0).then_some([a, b, c, d])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_small_fraction_comes_back_from_its_residue() {
        let m = Integer::from(1_000_000_007i64) * Integer::from(998_244_353i64);
        for (a, b) in [(3i64, 8i64), (-2283, 2048), (0, 1), (7, 1), (-1, 30011)] {
            // r = a·b⁻¹ mod m, by brute force over the known inverse.
            let q = Rational::ratio(a, b);
            let r = residue_of(&q, &m);
            assert_eq!(rational_reconstruction(&r, &m), Some(q));
        }
    }

    /// A fraction too large for the modulus is not recovered: what comes back (if anything)
    /// is the small fraction the residue also stands for, and it satisfies the congruence.
    /// This is why the multimodular engine checks every value against further primes.
    #[test]
    fn a_fraction_too_large_for_the_modulus_is_not_invented() {
        let m = Integer::from(1_000_003i64);
        // 123457/1000 needs |a| ≈ 1.2e5 > B = 2^9.
        let truth = Rational::ratio(123_457, 1000);
        let r = residue_of(&truth, &m);
        let got = rational_reconstruction(&r, &m);
        assert_ne!(got.as_ref(), Some(&truth));
        if let Some(x) = got {
            let b = bound(&m);
            assert!(x.numer().abs() < b && x.denom() < &b);
            assert!((&(x.denom() * &r) - x.numer()).is_divisible_by(&m));
        }
    }

    /// Large fractions exercise the Lehmer blocks: numerator and denominator of ~600 bits
    /// against a modulus of ~1300 bits.
    #[test]
    fn large_fractions_come_back_through_lehmer_blocks() {
        let m = Integer::from(1_000_000_007i64).pow(43);
        let a = -(Integer::from(3).pow(370) + Integer::from(12345));
        let b = Integer::from(2).pow(200) * Integer::from(5).pow(100) * Integer::from(7).pow(30);
        let q = Rational::new(a, b);
        assert!(q.numer().bits() > 580 && q.denom().bits() > 500);
        let r = residue_of(&q, &m);
        assert_eq!(rational_reconstruction(&r, &m), Some(q));
    }

    /// $a b^{-1} \bmod m$ by the extended Euclid on small numbers (test only).
    fn residue_of(q: &Rational, m: &Integer) -> Integer {
        let (mut r0, mut r1) = (m.clone(), q.denom().div_rem(m).1);
        let (mut s0, mut s1) = (Integer::zero(), Integer::one());
        while !r1.is_zero() {
            let (k, r) = r0.div_rem(&r1);
            let s = &s0 - &(&k * &s1);
            (r0, r1) = (r1, r);
            (s0, s1) = (s1, s);
        }
        let inv = s0;
        let (_, mut r) = (q.numer() * &inv).div_rem(m);
        if r.is_negative() {
            r = &r + m;
        }
        r
    }
}
