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
        self.redc(a as u128 * b as u128)
    }
    /// Montgomery reduction: $t R^{-1} \bmod p$ for $t < p R$ (e.g. a sum of products).
    #[inline(always)]
    pub fn redc(&self, t: u128) -> u64 {
        let m = (t as u64).wrapping_mul(self.pinv);
        let u = ((t + m as u128 * self.p as u128) >> 64) as u64;
        self.reduce_once(u)
    }
    /// $u \bmod p$ for $u < 2p$, without a branch: when $u < p$, $u - p$ wraps above $u$.
    /// (The outcome of a comparison of residues is unpredictable, and a mispredicted branch
    /// costs more than the product itself.)
    #[inline(always)]
    fn reduce_once(&self, u: u64) -> u64 {
        u.min(u.wrapping_sub(self.p))
    }
    #[inline(always)]
    pub fn add(&self, a: u64, b: u64) -> u64 {
        self.reduce_once(a + b)
    }
    #[inline(always)]
    pub fn sub(&self, a: u64, b: u64) -> u64 {
        // a − b wraps above 2^64 − p exactly when a < b, and adding p brings it back.
        let d = a.wrapping_sub(b);
        d.min(d.wrapping_add(self.p))
    }
    pub fn enter(&self, a: u64) -> u64 {
        self.mul(a % self.p, self.r2)
    }
    pub fn leave(&self, a: u64) -> u64 {
        self.mul(a, 1)
    }
    /// $b^e$ (Montgomery form in and out).
    pub fn pow(&self, mut base: u64, mut e: u64) -> u64 {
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
    /// The primitive $n$-th root of unity $\omega_n$ that [`ntt`] of length $n$ evaluates at:
    /// entry $i$ of a transform is the polynomial's value at $\omega_n^i$.
    pub fn root_of_unity(&self, n: usize) -> u64 {
        debug_assert!(n.is_power_of_two() && n.trailing_zeros() <= TWO_ADICITY);
        self.pow(self.root, (1u64 << TWO_ADICITY) / n as u64)
    }
    /// $a^{-1}$ (Montgomery form in and out); $a \ne 0$.
    pub fn inverse(&self, a: u64) -> u64 {
        self.pow(a, self.p - 2)
    }

    /// $x \bmod p$ in Montgomery form, from the sign and little-endian limbs of $|x|$.
    ///
    /// Horner in base $R = 2^{64}$: $y \leftarrow yR + l$, where $yR \bmod p$ is one
    /// Montgomery product with $R^2$ and $l \bmod p$ needs no division because every prime
    /// here lies within $2^{40}$ of $2^{62}$: $l - \lfloor l/2^{62} \rfloor p < 2p$.
    ///
    /// The Horner chain is one dependent product per limb, so a long number waits on the
    /// product's latency limb by limb; four limbs at a time,
    /// $y \leftarrow yR^4 + l_3R^3 + l_2R^2 + l_1R + l_0$, leave one dependent product per
    /// four limbs (the other three are independent and share one reduction: $3p^2 < pR$).
    pub fn residue_of_limbs(&self, negative: bool, limbs: &[u64]) -> u64 {
        let reduced = |l: u64| {
            let l = l - (l >> 62) * self.p;
            self.reduce_once(l)
        };
        // mul(a, R^(k+1) mod p) = a R^k mod p.
        let (c2, c3) = (self.r2, self.mul(self.r2, self.r2));
        let (c4, c5) = (
            self.mul(c3, self.r2),
            self.mul(self.mul(c3, self.r2), self.r2),
        );
        let split = limbs.len() % 4;
        let mut y = 0u64;
        for &l in limbs[limbs.len() - split..].iter().rev() {
            y = self.add(self.mul(y, c2), reduced(l));
        }
        for chunk in limbs[..limbs.len() - split].rchunks_exact(4) {
            let (l0, l1, l2, l3) = (
                reduced(chunk[0]),
                reduced(chunk[1]),
                reduced(chunk[2]),
                reduced(chunk[3]),
            );
            let low = self
                .redc(l3 as u128 * c4 as u128 + l2 as u128 * c3 as u128 + l1 as u128 * c2 as u128);
            y = self.add(self.add(self.mul(y, c5), low), l0);
        }
        // y is the residue in normal form; one more product puts it in Montgomery form.
        let y = self.mul(y, self.r2);
        if negative {
            self.sub(0, y)
        } else {
            y
        }
    }
    /// $x \bmod p$ in normal form, for any prime of this family (no closeness to $2^{62}$
    /// assumed, unlike [`Prime::residue_of_limbs`]).
    pub fn residue_normal(&self, x: &Integer) -> u64 {
        let (neg, limbs) = x.to_limbs();
        let p = self.p as u128;
        let y = limbs
            .iter()
            .rev()
            .fold(0u128, |y, &l| ((y << 64) | l as u128) % p) as u64;
        if neg && y != 0 {
            self.p - y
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

/// Primes below $2^{50}$ for lazy accumulation: a product of two residues is below
/// $2^{100}$, so up to $2^{13}$ of them sum in a `u128` below $p\,2^{64}$, the bound under which
/// one Montgomery reduction ([`Prime::redc`]) finishes the whole sum.
pub(crate) const LAZY_PRIME_BITS: u32 = 50;

static LAZY_PRIMES: Mutex<Vec<Prime>> = Mutex::new(Vec::new());

/// The first `count` primes $c\,2^{24}+1 < 2^{50}$, largest first; see [`LAZY_PRIME_BITS`].
/// Big integers are reduced modulo them only with [`Prime::residue_normal`].
pub(crate) fn lazy_primes(count: usize) -> Vec<Prime> {
    let mut list = LAZY_PRIMES.lock().expect("prime table");
    let mut c = match list.last() {
        Some(q) => (q.p >> TWO_ADICITY) - 1,
        None => ((1u64 << LAZY_PRIME_BITS) >> TWO_ADICITY) - 1,
    };
    while list.len() < count {
        // Far more than any order needs: about 2^26 / ln 2^50 ≈ 1.9 million such primes.
        assert!(c > 1 << 20, "prime table exhausted");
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
    let plan = NttPlan::new(q, a.len());
    if inverse {
        plan.inverse(a);
    } else {
        plan.forward(a);
    }
}

/// The bit-reversal permutation that starts an in-place radix-2 transform.
pub(crate) fn bit_reverse<T>(a: &mut [T]) {
    let n = a.len();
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
}

/// A transform of one length modulo one prime with its twiddle factors computed once, for
/// engines that take thousands of transforms of the same length.
pub(crate) struct NttPlan {
    prime: Prime,
    /// Per stage (length 2, 4, …, n), the powers $\omega_{len}^i$, $i < len/2$, forward and
    /// inverse, stored one stage after another.
    forward: Vec<u64>,
    inverse: Vec<u64>,
    n_inv: u64,
    n: usize,
}

impl NttPlan {
    pub fn new(prime: &Prime, n: usize) -> NttPlan {
        assert!(n.is_power_of_two() && n.trailing_zeros() <= TWO_ADICITY);
        let q = prime;
        let (mut forward, mut inverse) = (Vec::with_capacity(n), Vec::with_capacity(n));
        let mut len = 2;
        while len <= n {
            let w = q.root_of_unity(len);
            let w_inv = q.inverse(w);
            let (mut a, mut b) = (q.enter(1), q.enter(1));
            for _ in 0..len / 2 {
                forward.push(a);
                inverse.push(b);
                a = q.mul(a, w);
                b = q.mul(b, w_inv);
            }
            len <<= 1;
        }
        NttPlan {
            prime: *q,
            forward,
            inverse,
            n_inv: q.inverse(q.enter(n as u64)),
            n,
        }
    }
    /// The same transform as [`ntt`]: entry $i$ becomes the value at $\omega_n^i$.
    pub fn forward(&self, a: &mut [u64]) {
        self.run(a, &self.forward);
    }
    /// The inverse, including the factor $1/n$.
    pub fn inverse(&self, a: &mut [u64]) {
        self.run(a, &self.inverse);
        for x in a.iter_mut() {
            *x = self.prime.mul(*x, self.n_inv);
        }
    }
    fn run(&self, a: &mut [u64], twiddles: &[u64]) {
        let (n, q) = (self.n, &self.prime);
        assert_eq!(a.len(), n, "transform length");
        bit_reverse(a);
        let (mut len, mut offset) = (2, 0);
        while len <= n {
            let half = len / 2;
            let w = &twiddles[offset..offset + half];
            for chunk in a.chunks_exact_mut(len) {
                let (lo, hi) = chunk.split_at_mut(half);
                for ((x, y), &w) in lo.iter_mut().zip(hi.iter_mut()).zip(w) {
                    let u = *x;
                    let v = q.mul(*y, w);
                    *x = q.add(u, v);
                    *y = q.sub(u, v);
                }
            }
            offset += half;
            len <<= 1;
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
        let digits = garner_digits(&self.primes, &self.inv, v);
        let x = Integer::from_limbs(false, &mixed_radix_limbs(&self.primes, &digits));
        if x > self.half {
            &x - &self.modulus
        } else {
            x
        }
    }
}

/// Garner's mixed-radix digits $a_i$ of $X = a_0 + a_1 p_0 + a_2 p_0 p_1 + \dots$ from the
/// residues $v_i$ (Montgomery form) modulo the first `v.len()` primes; `inv[i][j]`
/// $= p_j^{-1} \bmod p_i$ (Montgomery form), $j < i$. Digits are in normal form.
pub(crate) fn garner_digits(primes: &[Prime], inv: &[Vec<u64>], v: &[u64]) -> Vec<u64> {
    let mut digits: Vec<u64> = Vec::with_capacity(v.len());
    for ((qi, &vi), inv) in primes.iter().zip(v).zip(inv) {
        let mut t = qi.leave(vi);
        // t ← (t − a_j)/p_j mod p_i. A normal-form value times a Montgomery-form one is in
        // normal form, so no conversions are needed inside the loop.
        for (&a_j, inv_j) in digits.iter().zip(inv) {
            // a_j < p_j: below 2p_i for primes of one bit size (both families here), where
            // one conditional subtraction replaces the division; any other prime divides.
            let a = if a_j < 2 * qi.p {
                qi.reduce_once(a_j)
            } else {
                a_j % qi.p
            };
            t = qi.mul(qi.sub(t, a), *inv_j);
        }
        digits.push(t);
    }
    digits
}

/// The little-endian limbs of $X \in [0, p_0 \cdots p_{r-1})$ from its mixed-radix digits,
/// by Horner from the top digit: $X = a_{r-1}$; $X \leftarrow X p_i + a_i$.
pub(crate) fn mixed_radix_limbs(primes: &[Prime], digits: &[u64]) -> Vec<u64> {
    let mut limbs: Vec<u64> = Vec::with_capacity(digits.len() + 1);
    for (q, &a) in primes[..digits.len()].iter().zip(digits).rev() {
        let mut carry = a as u128;
        for l in limbs.iter_mut() {
            let t = *l as u128 * q.p as u128 + carry;
            *l = t as u64;
            carry = t >> 64;
        }
        if carry > 0 {
            limbs.push(carry as u64);
        }
    }
    limbs
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn residues_of_long_integers_agree_with_plain_division() {
        // Every length modulo 4 (the chunked Horner's remainder), limbs with the top bits set.
        for q in &primes(3) {
            for len in 0..=13usize {
                let limbs: Vec<u64> = (0..len as u64)
                    .map(|i| u64::MAX - i.wrapping_mul(0x9E37_79B9_7F4A_7C15))
                    .collect();
                for negative in [false, true] {
                    let x = Integer::from_limbs(negative, &limbs);
                    assert_eq!(
                        q.leave(q.residue_of_limbs(negative, &limbs)),
                        q.residue_normal(&x),
                        "{len} limbs, negative {negative}"
                    );
                }
            }
        }
    }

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
        // The planned transform is the DFT X_k = Σ_j x_j ω^{jk}, computed here independently
        // of the plan and of Montgomery arithmetic: O(n²) in plain u128 arithmetic mod p, with
        // ω checked to be a primitive 16th root of unity. It also inverts.
        let n = 16usize;
        let plan = NttPlan::new(q, n);
        let mulmod = |a: u64, b: u64| ((a as u128 * b as u128) % q.p as u128) as u64;
        let powmod = |b: u64, e: usize| (0..e).fold(1u64, |acc, _| mulmod(acc, b));
        let omega = q.leave(q.root_of_unity(n));
        assert_eq!(powmod(omega, n), 1);
        assert_eq!(powmod(omega, n / 2), q.p - 1, "ω is primitive");
        let plain: Vec<u64> = (0..n as u64).map(|i| i * i + 3).collect();
        let naive: Vec<u64> = (0..n)
            .map(|k| {
                (0..n).fold(0u64, |acc, j| {
                    ((acc as u128 + mulmod(plain[j], powmod(omega, j * k % n)) as u128)
                        % q.p as u128) as u64
                })
            })
            .collect();
        let x: Vec<u64> = plain.iter().map(|&v| q.enter(v)).collect();
        let (mut y, mut z) = (x.clone(), x.clone());
        ntt(&mut y, q, false);
        plan.forward(&mut z);
        let planned: Vec<u64> = z.iter().map(|&v| q.leave(v)).collect();
        assert_eq!(planned, naive, "planned NTT against the naive DFT");
        assert_eq!(y, z, "ntt() is the planned transform");
        plan.inverse(&mut z);
        assert_eq!(z, x);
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
