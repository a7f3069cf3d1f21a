//! Products of integer polynomials by Kronecker substitution.
//!
//! $A(y)B(y)$ is read off from the single integer product $A(2^s)B(2^s)$ when every
//! coefficient of the product is below $2^{s-1}$ in magnitude: the slots of $s$ bits do not
//! overlap, and a balanced (signed) reading of each slot recovers the coefficient. One big
//! multiplication replaces $\deg A \cdot \deg B$ small ones, which lets the backend's fast
//! multiplication (Toom–Cook in num-bigint, FFT in GMP) do the work.

use super::integer::Integer;

/// Below this many coefficient products the schoolbook product is faster.
const SCHOOLBOOK_LIMIT: usize = 64;

/// $c_k = \sum_{i+j=k} a_i b_j$.
pub(crate) fn mul(a: &[Integer], b: &[Integer]) -> Vec<Integer> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    if a.len().min(b.len()) <= 2 || a.len() * b.len() <= SCHOOLBOOK_LIMIT {
        schoolbook(a, b)
    } else {
        kronecker(a, b)
    }
}

pub(crate) fn schoolbook(a: &[Integer], b: &[Integer]) -> Vec<Integer> {
    let mut c = vec![Integer::zero(); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        if x.is_zero() {
            continue;
        }
        for (j, y) in b.iter().enumerate() {
            if !y.is_zero() {
                c[i + j] += &(x * y);
            }
        }
    }
    c
}

pub(crate) fn kronecker(a: &[Integer], b: &[Integer]) -> Vec<Integer> {
    let max_bits = |v: &[Integer]| v.iter().map(Integer::bits).max().unwrap_or(0);
    let n = a.len().min(b.len()) as u64;
    // |c_k| ≤ n · max|a| · max|b| < 2^(bits_a + bits_b + log2 n); one more bit for the sign.
    let need = max_bits(a) + max_bits(b) + (64 - n.leading_zeros() as u64) + 1;
    let slot = need.div_ceil(64) as usize;
    let pa = pack(a, slot);
    let pb = pack(b, slot);
    let prod = &pa * &pb;
    unpack(&prod, a.len() + b.len() - 1, slot)
}

/// $\sum_i m_i\, a_i(y)\, b_i(y)$ for integer polynomials $a_i, b_i$ and integers $m_i$.
///
/// Packing is linear, so the packed products can be summed as plain integers and unpacked
/// once: a convolution sum costs one big multiplication per term and a single
/// normalisation, instead of a polynomial normalisation per term.
pub(crate) fn dot(terms: &[(&[Integer], &[Integer], &Integer)]) -> Vec<Integer> {
    let terms: Vec<_> = terms
        .iter()
        .filter(|(a, b, m)| !a.is_empty() && !b.is_empty() && !m.is_zero())
        .collect();
    let Some(len) = terms.iter().map(|(a, b, _)| a.len() + b.len() - 1).max() else {
        return Vec::new();
    };
    let work: usize = terms.iter().map(|(a, b, _)| a.len() * b.len()).sum();
    if work <= SCHOOLBOOK_LIMIT {
        let mut acc = vec![Integer::zero(); len];
        for (a, b, m) in &terms {
            for (i, c) in schoolbook(a, b).into_iter().enumerate() {
                acc[i] += &(&c * *m);
            }
        }
        return acc;
    }
    let max_bits = |v: &[Integer]| v.iter().map(Integer::bits).max().unwrap_or(0);
    let bits_of = |n: u64| 64 - n.leading_zeros() as u64;
    let need = terms
        .iter()
        .map(|(a, b, m)| {
            max_bits(a) + max_bits(b) + m.bits() + bits_of(a.len().min(b.len()) as u64)
        })
        .max()
        .unwrap_or(0)
        + bits_of(terms.len() as u64)
        + 1;
    let slot = need.div_ceil(64) as usize;
    let mut acc = Integer::zero();
    for (a, b, m) in &terms {
        // The multiplier goes on the shorter factor, where it is cheapest.
        let (short, long) = if a.len() <= b.len() { (a, b) } else { (b, a) };
        let mut ps = pack(short, slot);
        if !m.is_one() {
            ps *= *m;
        }
        acc += &(&ps * &pack(long, slot));
    }
    unpack(&acc, len, slot)
}

/// $\sum_i c_i 2^{64 \cdot \mathrm{slot} \cdot i}$, built limb-wise in linear time.
fn pack(c: &[Integer], slot: usize) -> Integer {
    let mut pos = vec![0u64; c.len() * slot];
    let mut neg = vec![0u64; c.len() * slot];
    let mut any_neg = false;
    for (i, x) in c.iter().enumerate() {
        let (is_neg, limbs) = x.to_limbs();
        let dst = if is_neg {
            any_neg = true;
            &mut neg
        } else {
            &mut pos
        };
        dst[i * slot..i * slot + limbs.len()].copy_from_slice(&limbs);
    }
    let p = Integer::from_limbs(false, &pos);
    if any_neg {
        p - Integer::from_limbs(false, &neg)
    } else {
        p
    }
}

/// Inverse of [`pack`] for `count` coefficients of magnitude below $2^{64\,\mathrm{slot}-1}$.
fn unpack(v: &Integer, count: usize, slot: usize) -> Vec<Integer> {
    let (negative, mut limbs) = v.to_limbs();
    limbs.resize(count * slot + 1, 0);
    let mut out = Vec::with_capacity(count);
    let mut carry = 0u64;
    for i in 0..count {
        let s = &mut limbs[i * slot..(i + 1) * slot];
        // Add the borrow from the slot below, which read its value as negative.
        let mut c = carry;
        for l in s.iter_mut() {
            if c == 0 {
                break;
            }
            let (r, o) = l.overflowing_add(c);
            *l = r;
            c = u64::from(o);
        }
        // A slot overflowing to zero (all ones plus one) passes its carry on.
        let top = s[slot - 1] >> 63 == 1;
        let coefficient = if top {
            // slot − 2^(64·slot): magnitude is the two's complement of the slot.
            let mut m: Vec<u64> = s.iter().map(|l| !l).collect();
            for l in m.iter_mut() {
                let (r, o) = l.overflowing_add(1);
                *l = r;
                if !o {
                    break;
                }
            }
            carry = 1;
            Integer::from_limbs(!negative, &m)
        } else {
            carry = c;
            Integer::from_limbs(negative, s)
        };
        out.push(coefficient);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ints(v: &[i64]) -> Vec<Integer> {
        v.iter().map(|&x| Integer::from(x)).collect()
    }

    #[test]
    fn kronecker_matches_schoolbook_with_signs_and_zeros() {
        let a = ints(&[-3, 0, i64::MAX, -1, 7, 0, 0, -i64::MAX]);
        let b = ints(&[5, -1, 0, 0, 2, i64::MIN + 1, 9]);
        assert_eq!(kronecker(&a, &b), schoolbook(&a, &b));
        let big = Integer::from(3).pow(400);
        let a = vec![
            big.clone(),
            -&big,
            Integer::zero(),
            Integer::one(),
            -Integer::one(),
        ];
        let b = vec![-&big, Integer::from(-1), big.clone(), big.clone()];
        assert_eq!(kronecker(&a, &b), schoolbook(&a, &b));
    }

    #[test]
    fn dot_is_the_sum_of_scaled_products() {
        let big = Integer::from(7).pow(300);
        let a: Vec<Integer> = (0..40).map(|i| &big * &Integer::from(i - 17)).collect();
        let b: Vec<Integer> = (0..25).map(|i| Integer::from(3 * i * i - 100)).collect();
        let c: Vec<Integer> = (0..9).map(|i| -&big + Integer::from(i)).collect();
        let m1 = -Integer::from(5).pow(90);
        let m2 = Integer::from(3);
        let got = dot(&[(&a, &b, &m1), (&c, &a, &m2)]);
        let mut want = vec![Integer::zero(); 64];
        for (i, x) in schoolbook(&a, &b).iter().enumerate() {
            want[i] += &(x * &m1);
        }
        for (i, x) in schoolbook(&c, &a).iter().enumerate() {
            want[i] += &(x * &m2);
        }
        assert_eq!(got, want);
    }
}
