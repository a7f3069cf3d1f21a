//! Word-size modular arithmetic for exact integer polynomial products: NTT primes,
//! Montgomery multiplication, number-theoretic transforms and Chinese remaindering.
//!
//! An integer polynomial product is computed modulo enough primes $p_i < 2^{62}$ that the
//! product $\prod p_i$ exceeds twice a proven bound on the result's coefficients, then
//! reconstructed exactly by the CRT. The point is not the single product: a transform,
//! once taken, is reused by every later order of a convolution, and a whole sum
//! $\sum_j m_j A_j B_{k-j}$ costs one pointwise pass per term and one inverse transform.

use super::integer::Integer;
use std::sync::Mutex;

/// Transform lengths up to $2^{24}$: each prime is $c\cdot 2^{24} + 1$.
const TWO_ADICITY: u32 = 24;

/// A prime $p = c\,2^{24} + 1 < 2^{62}$ with its Montgomery constants ($R = 2^{64}$).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Prime {
    pub p: u64,
    /// $-p^{-1} \bmod 2^{64}$.
    pinv: u64,
    /// $R^2 \bmod p$.
    r2: u64,
    /// A primitive $2^{24}$-th root of unity, Montgomery form.
    root: u64,
}

impl Prime {
    /// $a b R^{-1} \bmod p$ for $a b < p R$.
    #[inline(always)]
    pub fn mul(&self, a: u64, b: u64) -> u64 {
        let t = a as u128 * b as u128;
        let m = (t as u64).wrapping_mul(self.pinv);
        let u = ((t + m as u128 * self.p as u128) >> 64) as u64;
        if u >= self.p {
            u - self.p
        } else {
            u
        }
    }
    #[inline(always)]
    pub fn add(&self, a: u64, b: u64) -> u64 {
        let s = a + b;
        if s >= self.p {
            s - self.p
        } else {
            s
        }
    }
    #[inline(always)]
    pub fn sub(&self, a: u64, b: u64) -> u64 {
        if a >= b {
            a - b
        } else {
            a + self.p - b
        }
    }
    pub fn enter(&self, a: u64) -> u64 {
        self.mul(a % self.p, self.r2)
    }
    pub fn leave(&self, a: u64) -> u64 {
        self.mul(a, 1)
    }
    fn pow(&self, mut base: u64, mut e: u64) -> u64 {
        let mut r = self.enter(1);
        while e > 0 {
            if e & 1 == 1 {
                r = self.mul(r, base);
            }
            base = self.mul(base, base);
            e >>= 1;
        }
        r
    }
    fn inverse(&self, a: u64) -> u64 {
        self.pow(a, self.p - 2)
    }

    /// $x \bmod p$ in Montgomery form, from the sign and little-endian limbs of $|x|$.
    ///
    /// Horner in base $R = 2^{64}$: $y \leftarrow yR + l$, where $yR \bmod p$ is one
    /// Montgomery product with $R^2$ and $l \bmod p$ needs no division because every prime
    /// here lies within $2^{40}$ of $2^{62}$: $l - \lfloor l/2^{62} \rfloor p < 2p$.
    pub fn residue_of_limbs(&self, negative: bool, limbs: &[u64]) -> u64 {
        let mut y = 0u64;
        for &l in limbs.iter().rev() {
            let mut l = l - (l >> 62) * self.p;
            if l >= self.p {
                l -= self.p;
            }
            y = self.add(self.mul(y, self.r2), l);
        }
        // y is the residue in normal form; one more product puts it in Montgomery form.
        let y = self.mul(y, self.r2);
        if negative {
            self.sub(0, y)
        } else {
            y
        }
    }
    #[cfg(test)]
    pub fn residue(&self, x: &Integer) -> u64 {
        let (neg, limbs) = x.to_limbs();
        self.residue_of_limbs(neg, &limbs)
    }

    fn new(p: u64) -> Option<Prime> {
        let mut pinv = 1u64;
        for _ in 0..6 {
            pinv = pinv.wrapping_mul(2u64.wrapping_sub(p.wrapping_mul(pinv)));
        }
        let r_mod = ((1u128 << 64) % p as u128) as u64;
        let r2 = ((r_mod as u128 * r_mod as u128) % p as u128) as u64;
        let mut pr = Prime {
            p,
            pinv: pinv.wrapping_neg(),
            r2,
            root: 0,
        };
        if !pr.is_prime() {
            return None;
        }
        let minus_one = pr.enter(p - 1);
        for x in 2u64.. {
            let w = pr.pow(pr.enter(x), (p - 1) >> TWO_ADICITY);
            if pr.pow(w, 1 << (TWO_ADICITY - 1)) == minus_one {
                pr.root = w;
                return Some(pr);
            }
        }
        unreachable!("a non-residue exists")
    }

    /// Deterministic Miller–Rabin for 64-bit integers.
    fn is_prime(&self) -> bool {
        let n = self.p;
        let d = (n - 1) >> (n - 1).trailing_zeros();
        let one = self.enter(1);
        let minus_one = self.enter(n - 1);
        'bases: for a in [2u64, 325, 9375, 28178, 450775, 9780504, 1795265022] {
            let a = a % n;
            if a == 0 {
                continue;
            }
            let mut x = self.pow(self.enter(a), d);
            if x == one || x == minus_one {
                continue;
            }
            let mut e = d;
            while e < n - 1 {
                x = self.mul(x, x);
                if x == minus_one {
                    continue 'bases;
                }
                e <<= 1;
            }
            return false;
        }
        true
    }
}

static PRIMES: Mutex<Vec<Prime>> = Mutex::new(Vec::new());

/// The first `count` primes of the form $c\,2^{24}+1$ below $2^{62}$, largest first.
pub(crate) fn primes(count: usize) -> Vec<Prime> {
    let mut list = PRIMES.lock().expect("prime table");
    let mut c = match list.last() {
        Some(q) => (q.p >> TWO_ADICITY) - 1,
        None => ((1u64 << 62) >> TWO_ADICITY) - 1,
    };
    while list.len() < count {
        // residue_of_limbs relies on p > 2^62 − 2^40.
        assert!(
            (1u64 << 62) - (c << TWO_ADICITY) < 1 << 40,
            "prime table exhausted"
        );
        if let Some(q) = Prime::new((c << TWO_ADICITY) + 1) {
            list.push(q);
        }
        c -= 1;
    }
    list[..count].to_vec()
}

/// In-place cyclic NTT of length `a.len()` (a power of two), Montgomery form throughout.
/// The inverse includes the factor $1/n$.
pub(crate) fn ntt(a: &mut [u64], q: &Prime, inverse: bool) {
    let n = a.len();
    debug_assert!(n.is_power_of_two() && n.trailing_zeros() <= TWO_ADICITY);
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            a.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let mut w_len = q.pow(q.root, (1u64 << TWO_ADICITY) / len as u64);
        if inverse {
            w_len = q.inverse(w_len);
        }
        let half = len / 2;
        let mut twiddles = Vec::with_capacity(half);
        let mut w = q.enter(1);
        for _ in 0..half {
            twiddles.push(w);
            w = q.mul(w, w_len);
        }
        for chunk in a.chunks_exact_mut(len) {
            let (lo, hi) = chunk.split_at_mut(half);
            for ((x, y), &w) in lo.iter_mut().zip(hi.iter_mut()).zip(&twiddles) {
                let u = *x;
                let v = q.mul(*y, w);
                *x = q.add(u, v);
                *y = q.sub(u, v);
            }
        }
        len <<= 1;
    }
    if inverse {
        let n_inv = q.inverse(q.enter(n as u64));
        for x in a.iter_mut() {
            *x = q.mul(*x, n_inv);
        }
    }
}

/// Chinese remaindering in the symmetric range: the integer $X$, $|X| < \frac12\prod p_i$,
/// with $X \equiv v_i \pmod{p_i}$ (residues in Montgomery form). Garner's mixed-radix form.
pub(crate) struct Crt {
    primes: Vec<Prime>,
    /// `inv[i][j]` = $p_j^{-1} \bmod p_i$ (Montgomery form), $j < i$.
    inv: Vec<Vec<u64>>,
    /// $\prod p_i$ and half of it, as limbs.
    modulus: Integer,
    half: Integer,
}

impl Crt {
    pub fn new(primes: &[Prime]) -> Crt {
        let inv = primes
            .iter()
            .enumerate()
            .map(|(i, qi)| {
                primes[..i]
                    .iter()
                    .map(|qj| qi.inverse(qi.enter(qj.p % qi.p)))
                    .collect()
            })
            .collect();
        let mut modulus = Integer::one();
        for q in primes {
            modulus = &modulus * &Integer::from(q.p);
        }
        let half = modulus.shr_magnitude(1);
        Crt {
            primes: primes.to_vec(),
            inv,
            modulus,
            half,
        }
    }

    pub fn reconstruct(&self, v: &[u64]) -> Integer {
        let r = self.primes.len();
        // Mixed-radix digits: X = a_0 + a_1 p_0 + a_2 p_0 p_1 + …
        let mut digits: Vec<u64> = Vec::with_capacity(r);
        for ((qi, &vi), inv) in self.primes.iter().zip(v).zip(&self.inv) {
            let mut t = qi.leave(vi);
            // t ← (t − a_j) / p_j mod p_i. A normal-form value times a Montgomery-form one
            // is in normal form, so no conversions are needed inside the loop.
            for (a_j, inv_j) in digits.iter().zip(inv) {
                let d = qi.sub(t, a_j % qi.p);
                t = qi.mul(d, *inv_j);
            }
            digits.push(t);
        }
        // Horner from the top digit, on raw limbs: X = a_{r−1}; X ← X·p_i + a_i.
        let mut limbs: Vec<u64> = Vec::with_capacity(r + 1);
        for i in (0..r).rev() {
            let (p, a) = (self.primes[i].p, digits[i]);
            let mut carry = a as u128;
            for l in limbs.iter_mut() {
                let t = *l as u128 * p as u128 + carry;
                *l = t as u64;
                carry = t >> 64;
            }
            if carry > 0 {
                limbs.push(carry as u64);
            }
        }
        let x = Integer::from_limbs(false, &limbs);
        if x > self.half {
            &x - &self.modulus
        } else {
            x
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ntt_product_and_crt_reconstruct_signed_integers() {
        let qs = primes(6);
        for q in &qs {
            assert_eq!(q.p % (1 << TWO_ADICITY), 1);
            assert!(q.p < 1 << 62);
        }
        // Residues of a signed big integer reconstruct it.
        let x = -(Integer::from(3).pow(200) + Integer::from(12345));
        let crt = Crt::new(&qs);
        let v: Vec<u64> = qs.iter().map(|q| q.residue(&x)).collect();
        assert_eq!(crt.reconstruct(&v), x);
        // A cyclic convolution of length 8 by NTT equals the direct one.
        let q = &qs[0];
        let a: Vec<u64> = (1..=8).map(|i| q.enter(i)).collect();
        let b: Vec<u64> = (1..=8).map(|i| q.enter(i * i)).collect();
        let (mut fa, mut fb) = (a.clone(), b.clone());
        ntt(&mut fa, q, false);
        ntt(&mut fb, q, false);
        let mut c: Vec<u64> = fa.iter().zip(&fb).map(|(x, y)| q.mul(*x, *y)).collect();
        ntt(&mut c, q, true);
        for k in 0..8u64 {
            let direct: u64 = (0..8u64)
                .map(|i| (i + 1) * ((k + 8 - i) % 8 + 1).pow(2))
                .sum();
            assert_eq!(q.leave(c[k as usize]), direct % q.p);
        }
    }
}
