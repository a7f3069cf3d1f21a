//! Convolution sums of integer polynomials with cached transforms.
//!
//! A term $A_j$ of a series enters every later order's convolution. Its residues modulo
//! the NTT primes and their transforms are computed once and kept in a [`Spectrum`]; the sum
//! $\sum_j m_j A_j B_{k-j}$ then costs, per prime, one pointwise multiply-accumulate per term
//! and a single inverse transform, and the exact coefficients come back by the CRT from a
//! proven bound. This replaces one big multiplication per term (the Kronecker path in
//! [`super::kronecker`], kept as the reference) and works the same on both backends, since
//! it runs on 64-bit words.

use super::gap_function::GapFunction;
use super::integer::Integer;
use super::modular::{ntt, primes, Crt, Prime};
use super::poly::Poly;
use super::rational::Rational;
use std::sync::Mutex;

/// Transforms of one integer polynomial modulo the first `per_prime.len()` primes, at
/// transform length `n`.
#[derive(Default, Debug)]
pub struct Spectrum {
    n: usize,
    per_prime: Vec<Vec<u64>>,
}

impl Spectrum {
    /// Make sure transforms exist for `qs` at length `n`, reusing what is there.
    fn ensure(&mut self, a: &[Integer], qs: &[Prime], n: usize) {
        if self.n != n {
            self.per_prime.clear();
            self.n = n;
        }
        let have = self.per_prime.len();
        if have >= qs.len() {
            return;
        }
        let todo = &qs[have..];
        let limbs: Vec<(bool, Vec<u64>)> = a.iter().map(Integer::to_limbs).collect();
        let transform = |q: &Prime| {
            let mut v = vec![0u64; n];
            for (x, (neg, l)) in v.iter_mut().zip(&limbs) {
                *x = q.residue_of_limbs(*neg, l);
            }
            ntt(&mut v, q, false);
            v
        };
        let fresh: Vec<Vec<u64>> = if todo.len() >= 4 && a.len() > 16 {
            let mid = todo.len() / 2;
            std::thread::scope(|s| {
                let h = s.spawn(|| todo[mid..].iter().map(transform).collect::<Vec<_>>());
                let mut lo: Vec<Vec<u64>> = todo[..mid].iter().map(transform).collect();
                lo.extend(h.join().expect("transform thread"));
                lo
            })
        } else {
            todo.iter().map(transform).collect()
        };
        self.per_prime.extend(fresh);
    }
}

/// A cached class of polynomials: the spectrum of a polynomial's primitive part.
pub type SpectrumCell = Mutex<Spectrum>;

/// $\sum_i w_i P_i Q_i$ exactly, with the transforms of $P_i$ and $Q_i$ taken from (and
/// added to) their caches. Equal to [`Poly::dot`] by construction (tested).
pub fn cached_dot(terms: &[(&Poly, &SpectrumCell, &Poly, &SpectrumCell, &Rational)]) -> Poly {
    let pairs: Vec<(&Poly, &Poly, &Rational)> = terms.iter().map(|t| (t.0, t.2, t.4)).collect();
    let Some((live, multipliers, l)) = Poly::dot_multipliers(&pairs) else {
        return Poly::zero();
    };
    let bits_of = |n: u64| 64 - n.leading_zeros() as u64;
    let mut out_len = 0;
    let mut bound = 0u64;
    for (&i, m) in live.iter().zip(&multipliers) {
        let (a, b) = (terms[i].0, terms[i].2);
        out_len = out_len.max(a.len() + b.len() - 1);
        bound = bound
            .max(a.max_bits() + b.max_bits() + m.bits() + bits_of(a.len().min(b.len()) as u64));
    }
    bound += bits_of(live.len() as u64);
    // Each prime exceeds 2^61; the product must exceed twice the bound.
    let count = (bound + 2).div_ceil(61) as usize;
    let qs = primes(count);
    let n = out_len.next_power_of_two();

    let mut guards = Vec::with_capacity(2 * live.len());
    for &i in &live {
        let mut ga = terms[i].1.lock().expect("spectrum");
        ga.ensure(terms[i].0.primitive(), &qs, n);
        let mut gb = terms[i].3.lock().expect("spectrum");
        gb.ensure(terms[i].2.primitive(), &qs, n);
        guards.push((ga, gb));
    }
    let spectra: Vec<(&Spectrum, &Spectrum)> = guards.iter().map(|(a, b)| (&**a, &**b)).collect();

    // Per prime: Σ m_i Â_i ⊙ B̂_i, one inverse transform, the first out_len residues.
    let m_limbs: Vec<(bool, Vec<u64>)> = multipliers.iter().map(Integer::to_limbs).collect();
    let accumulate = |pi: usize| {
        let q = &qs[pi];
        let mut acc = vec![0u64; n];
        for ((a, b), (neg, m)) in spectra.iter().zip(&m_limbs) {
            let mm = q.residue_of_limbs(*neg, m);
            let (fa, fb) = (&a.per_prime[pi], &b.per_prime[pi]);
            for ((x, &u), &v) in acc.iter_mut().zip(fa).zip(fb) {
                *x = q.add(*x, q.mul(q.mul(u, v), mm));
            }
        }
        ntt(&mut acc, q, true);
        acc.truncate(out_len);
        acc
    };
    let residues: Vec<Vec<u64>> = crate::parallel::map_indices(count, 4, accumulate);

    let crt = Crt::new(&qs);
    let reconstruct = |c: usize| {
        let v: Vec<u64> = residues.iter().map(|r| r[c]).collect();
        crt.reconstruct(&v)
    };
    let coeffs = crate::parallel::map_indices(out_len, 4, reconstruct);
    drop(guards);
    Poly::from_integer_scaled(coeffs, Rational::new(Integer::one(), l))
}

/// Cached spectra of both parts of a [`GapFunction`] $E(t) + x\,O(t)$.
#[derive(Default, Debug)]
pub struct GapSpectra {
    even: SpectrumCell,
    odd: SpectrumCell,
}

/// [`GapFunction::dot`] with cached transforms: $\sum_i w_i f_i g_i$.
pub fn cached_gap_dot(
    terms: &[(
        &GapFunction,
        &GapSpectra,
        &GapFunction,
        &GapSpectra,
        Rational,
    )],
) -> GapFunction {
    type Pick = for<'a> fn(&'a GapFunction, &'a GapSpectra) -> (&'a Poly, &'a SpectrumCell);
    let even: Pick = |f, s| (f.even(), &s.even);
    let odd: Pick = |f, s| (f.odd(), &s.odd);
    let block = |left: Pick, right: Pick| {
        let v: Vec<_> = terms
            .iter()
            .map(|(f, fs, g, gs, w)| {
                let (a, sa) = left(f, fs);
                let (b, sb) = right(g, gs);
                (a, sa, b, sb, w)
            })
            .collect();
        cached_dot(&v)
    };
    let ee = block(even, even);
    let oo = block(odd, odd);
    let eo = block(even, odd);
    let oe = block(odd, even);
    // x² O₁O₂ = (1 − t) O₁O₂ / t, as in GapFunction::mul.
    let mut e = ee;
    if !oo.is_zero() {
        let oo_t = oo.shift_down(1).expect("O₁O₂ vanishes at t = 0");
        e = e.add(&oo_t).sub(&oo);
    }
    GapFunction::new(e, eo.add(&oe)).expect("odd products vanish at t = 0")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly(seed: i64, len: usize, scale: &Integer) -> Poly {
        let c: Vec<Rational> = (0..len as i64)
            .map(|i| {
                let v = Integer::from((seed * 7919 + i * i * 104729) % 1000003 - 500001);
                Rational::new(&v * scale, Integer::from(seed.abs() + i + 1))
            })
            .collect();
        Poly::from_coeffs(&c)
    }

    #[test]
    fn cached_dot_equals_kronecker_dot_across_growing_sizes() {
        // The same spectra are reused while the sizes (and so the prime count and transform
        // length) grow, as in the engine.
        let big = Integer::from(3).pow(700);
        let ps: Vec<Poly> = (0..6)
            .map(|i| poly(i + 1, 10 + 30 * i as usize, &big.pow(i as u32)))
            .collect();
        let qs: Vec<Poly> = (0..6)
            .map(|i| poly(-(i + 2), 50 - 7 * i as usize, &big))
            .collect();
        let ps_spec: Vec<SpectrumCell> = ps.iter().map(|_| SpectrumCell::default()).collect();
        let qs_spec: Vec<SpectrumCell> = qs.iter().map(|_| SpectrumCell::default()).collect();
        for upto in 1..=6 {
            let w: Vec<Rational> = (0..upto)
                .map(|j| Rational::ratio(4 * j as i64 - 3, 7))
                .collect();
            let cached: Vec<_> = (0..upto)
                .map(|j| {
                    (
                        &ps[j],
                        &ps_spec[j],
                        &qs[upto - 1 - j],
                        &qs_spec[upto - 1 - j],
                        &w[j],
                    )
                })
                .collect();
            let plain: Vec<_> = (0..upto)
                .map(|j| (&ps[j], &qs[upto - 1 - j], &w[j]))
                .collect();
            assert_eq!(cached_dot(&cached), Poly::dot(&plain), "upto = {upto}");
        }
    }
}
