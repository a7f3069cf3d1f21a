//! The whole thin-layer series, every coefficient of every $p_k(x)$, by multimodular
//! arithmetic: the recursion of [`super::modular_lift`] run modulo word primes with each $p_k$
//! kept, and every coefficient rebuilt once at the end.
//!
//! The exact engine ([`super::recursion`]) multiplies big-integer polynomials at every order:
//! each product goes to residues, through transforms, and back by Chinese remaindering, so
//! the conversions cost more than the arithmetic. Here nothing is converted until the end:
//! order $k$ costs a few pointwise passes per prime, and each coefficient of each $p_k$ is
//! reconstructed exactly once.
//!
//! **Denominators.** The coefficients of one $p_k$ share most of their denominator. The first
//! nonzero one is found by rational reconstruction, which fixes a running denominator $d$;
//! every other coefficient $c$ is then the *integer* $d\,c$, rebuilt by the CRT in the
//! symmetric range (half the primes a fraction would need). When $d\,c$ is not an integer
//! its reconstruction fails its certificate, and it is rebuilt as a fraction whose
//! denominator joins $d$.
//!
//! **Certificate.** As for the scalars: every value is rebuilt from a prefix of the primes and
//! accepted only if it agrees with [`CHECK_PRIMES`] further primes that played no part in
//! finding it. When the primes run short, more are run, and only the values not yet
//! accepted are tried again. Tests compare the result with the exact engine term by term.

use super::modular_lift::{
    reconstruct_pending, until_reconstructed, Garner, Keep, Residues, CHECK_PRIMES,
};
use super::thin_layer::{ThinLayerError, ThinLayerSeries};
use crate::exact::crt::MixedRadix;
use crate::exact::modular::LAZY_PRIME_BITS;
use crate::exact::poly::Poly;
use crate::exact::reconstruct::rational_reconstruction;
use crate::exact::{GapFunction, Integer, Rational};

/// Bits a prime contributes, with a margin for the primes below $2^{50}$.
const BITS_PER_PRIME: f64 = LAZY_PRIME_BITS as f64 - 0.5;

/// The whole series through order `orders` ([`ThinLayerSeries::derive_with`]);
/// `progress(done, expected)` counts primes.
pub(crate) fn derive(
    orders: usize,
    forces: bool,
    mut progress: impl FnMut(usize, usize),
) -> Result<ThinLayerSeries, ThinLayerError> {
    let series = if forces { 4 } else { 3 };
    let mut accepted: Vec<Option<Rational>> = vec![None; series * (orders + 1)];
    let mut pressure: Vec<Option<GapFunction>> = vec![None; orders + 1];
    let mut scalars: Vec<Residues> = Vec::new();
    let mut kept: Vec<Vec<Vec<u64>>> = Vec::new();
    let (mut garner, mut radix) = (Garner::default(), MixedRadix::default());
    let keep = Keep {
        forces,
        pressure: true,
    };
    until_reconstructed(orders, keep, &mut progress, |primes, fresh| {
        for e in fresh {
            scalars.push(e.scalars);
            kept.push(e.pressure);
        }
        garner.extend(primes);
        radix.extend(primes);
        reconstruct_pending(&garner, &scalars, series, &mut accepted);
        rebuild_pending(&radix, &kept, &mut pressure);
        let scalar = accepted.iter().position(Option::is_none);
        let term = pressure.iter().position(Option::is_none);
        match (scalar.map(|i| i % (orders + 1)), term) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    })?;
    let mut values = accepted
        .into_iter()
        .map(|v| v.expect("every value was accepted"));
    let mut take = || (&mut values).take(orders + 1).collect::<Vec<_>>();
    let (lift, flux, torque) = (take(), take(), take());
    let loads = if forces {
        let two = Rational::from(2);
        let form = torque.iter().map(|g| g * &two).collect();
        let asymmetry = vec![Rational::zero(); orders + 1];
        Some(
            crate::forces::LoadMoments::new(form, take(), asymmetry)
                .map_err(|e| ThinLayerError::Forces(e.to_string()))?,
        )
    } else {
        None
    };
    Ok(ThinLayerSeries {
        pressure: pressure
            .into_iter()
            .map(|p| p.expect("every pressure term was accepted"))
            .collect(),
        flux_constant: flux,
        lift_over_pi: lift,
        torque_over_pi: torque,
        loads,
    })
}

/// Rebuilds every $p_k$ not yet accepted, in increasing order, stopping at the first that the
/// primes so far cannot certify (the later ones are larger still). Returns how many remain.
fn rebuild_pending(
    radix: &MixedRadix,
    kept: &[Vec<Vec<u64>>],
    pressure: &mut [Option<GapFunction>],
) -> usize {
    let available = kept.len() - CHECK_PRIMES;
    // Bits of the largest value of the last order rebuilt, to size the next one's prefix.
    let mut last: Option<(usize, u64)> = None;
    for k in 0..pressure.len() {
        if let Some(p) = &pressure[k] {
            last = Some((k, size_bits(p)));
            continue;
        }
        let expected = match last {
            Some((j, bits)) => {
                let growth = ((k + 1) as f64 / (j + 1) as f64).powi(2);
                bits as f64 * growth * 1.05 + 64.0
            }
            None => 64.0,
        };
        // The guessed denominator's excess over the true one: about lcm(1, …, 3k + 3).
        let excess = 1.5 * (3 * k + 3) as f64 + 24.0;
        let mut used = (((expected + excess) / BITS_PER_PRIME).ceil() as usize).clamp(1, available);
        let guess = denominator_guess(k.checked_sub(1).and_then(|j| pressure[j].as_ref()), k);
        let rebuilt = loop {
            match rebuild(radix, kept, k, used, &guess) {
                Some(p) => break Some(p),
                None if used == available => break None,
                None => used = (used + used / 4 + 1).min(available),
            }
        };
        match rebuilt {
            Some(p) => {
                last = Some((k, size_bits(&p)));
                pressure[k] = Some(p);
            }
            None => break,
        }
    }
    pressure.iter().filter(|p| p.is_none()).count()
}

/// The one nonzero part of $p_k$ ($E$ or $O$: every term has one parity).
fn single_part(p: &GapFunction) -> &Poly {
    if p.even().is_zero() {
        p.odd()
    } else {
        p.even()
    }
}

/// Bits of the largest numerator and the denominator of $p_k$ together: what its
/// reconstruction needed.
fn size_bits(p: &GapFunction) -> u64 {
    let part = single_part(p);
    let c = part.content();
    part.max_bits() + c.numer().bits() + c.denom().bits()
}

/// $p_k$ from the first `used` primes, each coefficient certified on the next
/// [`CHECK_PRIMES`]; `None` when they do not suffice.
///
/// `guess` is a multiple, hoped for, of the common denominator $D_k$ of the coefficients
/// ([`denominator_guess`]). Each $y_m = $ `guess`$\cdot c_m$ is then an integer, rebuilt by the
/// CRT in the symmetric range straight from the residues times `guess`, and certified on
/// the held-out primes. A coefficient whose $y_m$ fails its certificate is rebuilt as a
/// fraction $a/b$ of it, and $b$ joins the denominator: the guess only saves work, it is
/// never trusted.
fn rebuild(
    radix: &MixedRadix,
    kept: &[Vec<Vec<u64>>],
    k: usize,
    used: usize,
    guess: &Integer,
) -> Option<GapFunction> {
    let all = used + CHECK_PRIMES;
    let primes = &radix.primes()[..all];
    let held_out = &primes[used..];
    let modulus = radix.modulus(used);
    let len = kept[0][k].len();
    // d modulo every prime (Montgomery form), and the residues of d c_m.
    let residues_of = |d: &Integer| -> Vec<u64> {
        primes
            .iter()
            .map(|q| q.enter(q.residue_normal(d)))
            .collect()
    };
    let scaled = |m: usize, d_mod: &[u64]| -> Vec<u64> {
        kept[..all]
            .iter()
            .zip(primes)
            .zip(d_mod)
            .map(|((r, q), &d)| q.mul(r[k][m], d))
            .collect()
    };
    let guess_mod = residues_of(guess);
    // Coefficients in groups whose digits come together (one pass over the CRT table).
    const GROUP: usize = 8;
    let first: Vec<Option<Integer>> = crate::parallel::map_indices(len.div_ceil(GROUP), 1, |g| {
        let values: Vec<Vec<u64>> = (g * GROUP..(g * GROUP + GROUP).min(len))
            .map(|m| scaled(m, &guess_mod))
            .collect();
        let columns: Vec<&[u64]> = values.iter().map(Vec::as_slice).collect();
        let digits = radix.digits_of_many(&columns, used);
        values
            .iter()
            .zip(digits)
            .map(|(v, digits)| {
                let negative = radix.upper_half(&digits);
                radix
                    .agrees(&digits, negative, v, used..all)
                    .then(|| radix.integer(&digits, negative))
            })
            .collect::<Vec<_>>()
    })
    .into_iter()
    .flatten()
    .collect();
    // The failures in order, each a fraction whose denominator joins d; a numerator found
    // over an earlier d is scaled by the factors that joined after it.
    let mut d = guess.clone();
    let mut d_mod = guess_mod;
    let mut numerators: Vec<(Integer, usize)> = Vec::with_capacity(len);
    let mut factors: Vec<Integer> = vec![Integer::one()];
    for (m, found) in first.into_iter().enumerate() {
        if let Some(y) = found {
            numerators.push((y, 0));
            continue;
        }
        let v = scaled(m, &d_mod);
        let mut digits = Vec::with_capacity(used);
        radix.digits(&v, used, &mut digits);
        let negative = radix.upper_half(&digits);
        if radix.agrees(&digits, negative, &v, used..all) {
            numerators.push((radix.integer(&digits, negative), factors.len() - 1));
            continue;
        }
        let f = rational_reconstruction(&radix.integer(&digits, false), modulus)?;
        let (a, b) = (f.numer(), f.denom());
        let certified = held_out.iter().zip(&v[used..]).all(|(q, &r)| {
            let (ra, rb) = (q.residue_normal(a), q.residue_normal(b));
            rb != 0 && q.mul(rb, r) == ra
        });
        if !certified {
            return None;
        }
        d = &d * b;
        let b_mod = residues_of(b);
        for ((x, q), &bq) in d_mod.iter_mut().zip(primes).zip(&b_mod) {
            *x = q.mul(*x, bq);
        }
        factors.push(b.clone());
        numerators.push((a.clone(), factors.len() - 1));
    }
    let mut after: Vec<Integer> = vec![Integer::one(); factors.len()];
    for j in (0..factors.len() - 1).rev() {
        after[j] = &after[j + 1] * &factors[j + 1];
    }
    let numerators: Vec<Integer> = numerators
        .into_iter()
        .map(|(y, j)| if after[j].is_one() { y } else { &y * &after[j] })
        .collect();
    let part = Poly::from_integer_scaled(numerators, Rational::new(Integer::one(), d));
    // p_k is even exactly when k is odd (p₀ = 2x t² is odd).
    if k % 2 == 1 {
        Some(GapFunction::even_part(part))
    } else {
        GapFunction::odd_part(part).ok()
    }
}

/// A multiple, hoped for, of $p_k$'s common denominator $D_k$ from $D_{k-1}$: the
/// denominators are smooth, and each order's grows by each prime up to $3k + 2$ about once
/// (and by irregular powers of 2 and 3), from the divisions of the antiderivative and the
/// solvability constant; so $D_{k-1}\,\mathrm{lcm}(1, \dots, 3k + 3)\,2^{16}3^4$. It costs
/// its excess in bits (about $1.44(3k + 3) + 22$) in the size of the integers, and saves every
/// rational reconstruction it covers.
fn denominator_guess(previous: Option<&GapFunction>, k: usize) -> Integer {
    let previous = previous.map_or_else(Integer::one, |p| single_part(p).content().denom().clone());
    let mut lcm = Integer::one();
    for n in 2..=(3 * k + 3) as u64 {
        let n = Integer::from(n);
        if !lcm.is_divisible_by(&n) {
            lcm = lcm.lcm(&n);
        }
    }
    &(&previous * &lcm) * &Integer::from((1i64 << 16) * 81)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::modular::lazy_primes;
    use crate::perturb::modular_lift::expand_in_parallel;

    /// The residues of the recursion through `orders` modulo the first `count` primes, with
    /// their tables.
    fn residues(orders: usize, count: usize) -> (MixedRadix, Vec<Vec<Vec<u64>>>) {
        let primes = lazy_primes(count);
        let keep = Keep {
            forces: false,
            pressure: true,
        };
        let kept = expand_in_parallel(&primes, orders, keep, |_| {})
            .unwrap()
            .into_iter()
            .map(|e| e.pressure)
            .collect();
        let mut radix = MixedRadix::default();
        radix.extend(&primes);
        (radix, kept)
    }

    /// The guess only saves work: with no guess at all (d = 1), every coefficient whose
    /// d·c_m is not an integer takes the fraction path, the denominator is assembled from
    /// the failures, and the result is the exact engine's p_k all the same. Too few primes
    /// give `None`, never a wrong p_k.
    #[test]
    fn without_a_denominator_guess_the_fractions_rebuild_the_same_terms() {
        const K: usize = 12;
        let exact = ThinLayerSeries::derive_exact(K, false, |_| {}).unwrap();
        let (radix, kept) = residues(K, 60);
        for k in [0, 1, 5, 11, 12] {
            let none = rebuild(&radix, &kept, k, 60 - CHECK_PRIMES, &Integer::one());
            assert_eq!(
                none.as_ref(),
                Some(&exact.pressure[k]),
                "p_{k} without a guess"
            );
            let guess = denominator_guess(k.checked_sub(1).map(|j| &exact.pressure[j]), k);
            let guessed = rebuild(&radix, &kept, k, 60 - CHECK_PRIMES, &guess);
            assert_eq!(
                guessed.as_ref(),
                Some(&exact.pressure[k]),
                "p_{k} with the guess"
            );
        }
        // With fewer primes, each coefficient is the exact one or the certificate refuses:
        // never a wrong term. (A fraction needs only its own size, so a prefix too short
        // for the integers over the guessed denominator may still rebuild p₁₂ as fractions.)
        let guess = denominator_guess(Some(&exact.pressure[11]), 12);
        let mut refused = 0;
        for used in 1..=20 {
            for g in [Integer::one(), guess.clone()] {
                match rebuild(&radix, &kept, 12, used, &g) {
                    Some(p) => assert_eq!(p, exact.pressure[12], "{used} primes"),
                    None => refused += 1,
                }
            }
        }
        assert!(refused >= 10, "the short prefixes are refused ({refused})");
    }

    /// The guess covers the true common denominator at every order through 41 (so that the
    /// fraction path is the exception): D_k divides D_{k−1}·lcm(1, …, 3k + 3)·2¹⁶3⁴.
    #[test]
    fn the_denominator_guess_covers_every_order_through_41() {
        let exact = ThinLayerSeries::derive_exact(41, false, |_| {}).unwrap();
        for k in 1..=41 {
            let part = single_part(&exact.pressure[k]);
            let guess = denominator_guess(Some(&exact.pressure[k - 1]), k);
            assert!(
                guess.is_divisible_by(part.content().denom()),
                "D_{k} = {} against {guess}",
                part.content().denom()
            );
        }
    }
}
