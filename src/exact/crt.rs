//! Chinese remaindering of many values over one list of primes, by Garner's mixed radix
//! written as dot products.
//!
//! The integer $X \in [0, P_r)$, $P_j = p_0 \cdots p_{j-1}$, with $X \equiv v_i \pmod{p_i}$ has
//! the mixed-radix digits $a_i \in [0, p_i)$ of $X = \sum_{i<r} a_i P_i$:
//! $$ a_i = \Bigl(v_i - \sum_{j<i} a_j\,(P_j \bmod p_i)\Bigr)\,P_i^{-1} \bmod p_i . $$
//! The textbook recurrence $t \leftarrow (t - a_j)\,p_j^{-1}$ is the same digit as a chain of
//! $i$ dependent products, which waits on the multiplier's latency at every step; the dot
//! product has independent terms, summed unreduced in a `u128` (below $2^{100}$ each for
//! primes below $2^{50}$) and reduced once. For a reconstruction from thousands of primes
//! that is several times faster.
//!
//! The digits also answer, without building $X$, what a certificate needs: $X \bmod q$ for a
//! held-out prime $q$ (one more dot product against $P_j \bmod q$), and whether $X$ lies in the
//! upper half of the range (so that the symmetric representative is $X - P_r$): the digits of
//! $\lfloor P_r/2 \rfloor$ are $(p_j - 1)/2$ for every $j$, since
//! $\sum_j \frac{p_j-1}{2}P_j = \frac12\sum_j (P_{j+1} - P_j) = \frac{P_r - 1}{2}$.

use super::integer::Integer;
use super::modular::{mixed_radix_limbs, Prime};

/// Terms a `u128` accumulator takes before one Montgomery reduction: each product is below
/// $2^{100}$ and the sum must stay below $p\,2^{64} \ge 2^{113}$.
const TERMS_PER_REDUCTION: usize = 1 << 12;

/// Values whose digits [`MixedRadix::digits_of_many`] computes together.
const BATCH: usize = 4;

/// The tables of the mixed radix over a growing list of primes below $2^{50}$.
#[derive(Default)]
pub(crate) struct MixedRadix {
    primes: Vec<Prime>,
    /// `partial[i][j]` $= P_j \bmod p_i$ (Montgomery form), $j \le i$.
    partial: Vec<Vec<u64>>,
    /// $P_i^{-1} \bmod p_i$ (Montgomery form).
    inverse: Vec<u64>,
    /// `modulus[r]` $= P_r$.
    modulus: Vec<Integer>,
}

impl MixedRadix {
    /// Extends the tables to `primes`, of which the primes already held must be a prefix.
    pub fn extend(&mut self, primes: &[Prime]) {
        if self.modulus.is_empty() {
            self.modulus.push(Integer::one());
        }
        debug_assert!(self.primes.iter().zip(primes).all(|(a, b)| a.p == b.p));
        for (i, qi) in primes.iter().enumerate().skip(self.primes.len()) {
            // P_{j+1} = P_j p_j, all modulo p_i.
            let mut row = Vec::with_capacity(i + 1);
            let mut acc = qi.enter(1);
            for qj in &primes[..i] {
                row.push(acc);
                acc = qi.mul(acc, qi.enter(qj.p % qi.p));
            }
            row.push(acc);
            self.inverse.push(qi.inverse(acc));
            self.partial.push(row);
            let m = &self.modulus[i] * &Integer::from(qi.p);
            self.modulus.push(m);
            self.primes.push(*qi);
        }
    }

    pub fn primes(&self) -> &[Prime] {
        &self.primes
    }

    /// $P_r$.
    pub fn modulus(&self, r: usize) -> &Integer {
        &self.modulus[r]
    }

    /// $\sum_{j<r} a_j (P_j \bmod p_i)$ modulo $p_i$, normal form, for normal-form digits.
    fn dot(&self, i: usize, digits: &[u64]) -> u64 {
        let q = &self.primes[i];
        let row = &self.partial[i];
        let mut total = 0u64;
        for (a, w) in digits
            .chunks(TERMS_PER_REDUCTION)
            .zip(row.chunks(TERMS_PER_REDUCTION))
        {
            // Four accumulators, so that the additions do not wait on one carry chain.
            let mut s = [0u128; 4];
            let w = &w[..a.len()];
            let (a4, w4) = (a.chunks_exact(4), w.chunks_exact(4));
            let (ra, rw) = (a4.remainder(), w4.remainder());
            for (a, w) in a4.zip(w4) {
                for l in 0..4 {
                    s[l] += a[l] as u128 * w[l] as u128;
                }
            }
            for (&a, &w) in ra.iter().zip(rw) {
                s[0] += a as u128 * w as u128;
            }
            let s = (s[0] + s[1]) + (s[2] + s[3]);
            total = q.add(total, q.redc(s));
        }
        total
    }

    /// The digits $a_0 \dots a_{r-1}$ (normal form) of the residues $v_0 \dots v_{r-1}$
    /// (Montgomery form), into `digits`.
    pub fn digits(&self, v: &[u64], r: usize, digits: &mut Vec<u64>) {
        digits.clear();
        for (i, &vi) in v[..r].iter().enumerate() {
            let q = &self.primes[i];
            let t = q.sub(q.leave(vi), self.dot(i, digits));
            digits.push(q.mul(t, self.inverse[i]));
        }
    }

    /// [`MixedRadix::digits`] of several values at once (`v[c]` the residues of value `c`):
    /// the same digits, with each row of the table read once for [`BATCH`] values rather
    /// than once per value. For thousands of primes the table outgrows the caches, and
    /// reading it is what a single reconstruction waits on.
    pub fn digits_of_many(&self, v: &[&[u64]], r: usize) -> Vec<Vec<u64>> {
        let mut out: Vec<Vec<u64>> = v.iter().map(|_| Vec::with_capacity(r)).collect();
        for (vs, outs) in v.chunks(BATCH).zip(out.chunks_mut(BATCH)) {
            let [d0, d1, d2, d3] = outs else {
                for (vc, d) in vs.iter().zip(outs.iter_mut()) {
                    self.digits(vc, r, d);
                }
                continue;
            };
            for i in 0..r {
                let q = &self.primes[i];
                let row = &self.partial[i][..i];
                let mut sums = [0u64; BATCH];
                let mut start = 0;
                for w in row.chunks(TERMS_PER_REDUCTION) {
                    let end = start + w.len();
                    let (a0, a1, a2, a3) = (
                        &d0[start..end],
                        &d1[start..end],
                        &d2[start..end],
                        &d3[start..end],
                    );
                    let mut acc = [0u128; BATCH];
                    for j in 0..w.len() {
                        let w = w[j] as u128;
                        acc[0] += a0[j] as u128 * w;
                        acc[1] += a1[j] as u128 * w;
                        acc[2] += a2[j] as u128 * w;
                        acc[3] += a3[j] as u128 * w;
                    }
                    for (s, a) in sums.iter_mut().zip(acc) {
                        *s = q.add(*s, q.redc(a));
                    }
                    start = end;
                }
                for ((d, vc), s) in [&mut *d0, &mut *d1, &mut *d2, &mut *d3]
                    .into_iter()
                    .zip(vs)
                    .zip(sums)
                {
                    let t = q.sub(q.leave(vc[i]), s);
                    d.push(q.mul(t, self.inverse[i]));
                }
            }
        }
        out
    }

    /// Whether $X \ge \lceil P_r/2 \rceil$, i.e. its symmetric representative is $X - P_r$.
    pub fn upper_half(&self, digits: &[u64]) -> bool {
        for (a, q) in digits.iter().zip(&self.primes).rev() {
            let half = (q.p - 1) / 2;
            if *a != half {
                return *a > half;
            }
        }
        false
    }

    /// Whether the symmetric representative ($X$, or $X - P_r$ when `negative`) agrees with
    /// the residues `v` (Montgomery form) at the primes `held_out`, none of them among the
    /// first $r$: the certificate of a reconstruction.
    pub fn agrees(
        &self,
        digits: &[u64],
        negative: bool,
        v: &[u64],
        held_out: std::ops::Range<usize>,
    ) -> bool {
        let r = digits.len();
        debug_assert!(held_out.start >= r, "held-out primes");
        held_out.into_iter().all(|i| {
            let q = &self.primes[i];
            let mut x = self.dot(i, digits);
            if negative {
                x = q.sub(x, q.leave(self.partial[i][r]));
            }
            x == q.leave(v[i])
        })
    }

    /// $X$, or $X - P_r$ when `negative`.
    pub fn integer(&self, digits: &[u64], negative: bool) -> Integer {
        let x = Integer::from_limbs(false, &mixed_radix_limbs(&self.primes, digits));
        if negative {
            &x - &self.modulus[digits.len()]
        } else {
            x
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::modular::lazy_primes;

    #[test]
    fn digits_rebuild_signed_integers_and_predict_held_out_residues() {
        let primes = lazy_primes(40);
        let mut crt = MixedRadix::default();
        crt.extend(&primes[..10]);
        crt.extend(&primes);
        let big = Integer::from(7).pow(400) + Integer::from(12345);
        let residues = |x: &Integer| -> Vec<u64> {
            primes
                .iter()
                .map(|q| q.enter(q.residue_normal(x)))
                .collect()
        };
        let mut digits = Vec::new();
        for x in [
            big.clone(),
            Integer::zero() - &big,
            Integer::from(-1),
            Integer::zero(),
        ] {
            let v = residues(&x);
            // 7^400 has 1123 bits: 24 primes of 50 bits hold it with the sign.
            crt.digits(&v, 24, &mut digits);
            let negative = crt.upper_half(&digits);
            assert_eq!(negative, x.is_negative(), "{x}");
            assert_eq!(crt.integer(&digits, negative), x);
            assert!(crt.agrees(&digits, negative, &v, 24..40));
        }
        // Several at once: the same digits.
        let values: Vec<Vec<u64>> = (1..=6i64)
            .map(|s| residues(&(&big * &Integer::from(s * 1000 - 3500))))
            .collect();
        let columns: Vec<&[u64]> = values.iter().map(Vec::as_slice).collect();
        for (v, many) in values.iter().zip(crt.digits_of_many(&columns, 30)) {
            crt.digits(v, 30, &mut digits);
            assert_eq!(many, digits);
        }
        // Too few primes: the representative is wrong, and the held-out residues say so.
        let v = residues(&big);
        crt.digits(&v, 20, &mut digits);
        let negative = crt.upper_half(&digits);
        assert!(!crt.agrees(&digits, negative, &v, 20..28));
    }
}
