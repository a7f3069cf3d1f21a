//! The thin-layer lift, load and torque series by multimodular arithmetic: the whole
//! recursion of [`super::thin_layer`] run modulo hundreds of word-size primes, and only the
//! scalars a user asked for rebuilt as exact rationals.
//!
//! The exact engine carries every pressure term $p_k$ with coefficients of $\sim 0.6k^2$
//! digits, so order $k$ costs $2k$ big-number polynomial products and the series costs
//! $\sim K^5$. Modulo a prime $q$ every coefficient is one word, and each term is kept as its
//! values at the $N$-th roots of unity ($N > 3K+3$, the largest $t$-degree of a product), where
//! the products of a convolution are pointwise: order $k$ costs $2kN$ word products and four
//! transforms, the whole recursion $\sim K^2 N$ per prime. The residues of $L_k/\pi$, $C_k$
//! and $\Gamma_k/\pi$ from enough primes determine them by Chinese remaindering and rational
//! reconstruction ([`rational_reconstruction`]).
//!
//! **Forces** ([`ThinLayerLift::derive_with`] with `forces`): the drag and the axial torque
//! need one more moment, $I = \int dx/h$. With $h = g/t$ it is $\int t\,u\,dx$ for $u = 1/g$,
//! whose terms follow from $g\,u = 1$: $u_0 = 1$, $u_k = -\sum_{j=1}^{k} g_j\,u_{k-j}$, one more
//! pointwise convolution and one inverse transform per order (about a third more work, paid
//! only when asked). $u_k$ has $t$-degree at most $3k$ (as $g_k$), within the points of order $k$.
//!
//! **Certificate.** No a-priori bound on the size of $L_k$ is used. A value is reconstructed
//! from all primes but the last [`CHECK_PRIMES`], and accepted only if it agrees with each of
//! those: a wrong fraction $a/b$ would have to satisfy $a \equiv b\,L_k$ modulo
//! [`CHECK_PRIMES`] further primes of $62$ bits that played no part in finding it.
//! Tests compare the result with the exact engine, term by term, on both backends.

use super::thin_layer::ThinLayerError;
use crate::exact::modular::{
    garner_digits, lazy_primes, mixed_radix_limbs, NttPlan, Prime, LAZY_PRIME_BITS,
};
use crate::exact::reconstruct::rational_reconstruction;
use crate::exact::{Integer, Rational};

/// Primes held back from each reconstruction to check it.
pub const CHECK_PRIMES: usize = 8;

/// The scalar coefficients of the thin-layer expansion through order $K$, exact.
#[derive(Clone, Debug, PartialEq)]
pub struct ThinLayerLift {
    /// $L_k/\pi$, $k = 0..=K$.
    pub lift_over_pi: Vec<Rational>,
    /// $C_k$.
    pub flux_constant: Vec<Rational>,
    /// $\Gamma_k/\pi$.
    pub torque_over_pi: Vec<Rational>,
    /// $I_k/\pi$ where $I = \int dx/h = \sum_k I_k\eta^k$, when the forces were asked for
    /// ([`ThinLayerLift::derive_with`]).
    pub inverse_gap_over_pi: Option<Vec<Rational>>,
    /// How many primes the reconstruction needed, checks included.
    pub moduli: usize,
}

/// The residues of one prime, Montgomery form: `[lift, load, torque(, inverse gap)][k]`.
pub(crate) type Residues = Vec<Vec<u64>>;

/// What one prime's run of the recursion keeps.
pub(crate) struct Expansion {
    /// The scalars, [`Residues`].
    pub scalars: Residues,
    /// With [`Keep::pressure`], the coefficients of $p_k$ in $t$ (of $E$ for even $p_k$, of
    /// $O$ in $x\,O(t)$ for odd), $3k + 4$ of them (Montgomery form); otherwise empty.
    pub pressure: Vec<Vec<u64>>,
}

/// What a run of the recursion keeps besides the lift, load and torque.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Keep {
    /// $I_k$, the drag's and the axial torque's moment.
    pub forces: bool,
    /// Every coefficient of every $p_k$.
    pub pressure: bool,
}

impl ThinLayerLift {
    /// Computes $L_k$, $C_k$, $\Gamma_k$ for $k \le K$ = `orders`; `progress(done, expected)`
    /// reports primes processed against the current estimate of primes needed.
    pub fn derive(
        orders: usize,
        progress: impl FnMut(usize, usize),
    ) -> Result<ThinLayerLift, ThinLayerError> {
        Self::derive_with(orders, false, progress)
    }

    /// As [`ThinLayerLift::derive`], and with `forces` also $I_k = [\eta^k]\int dx/h$ (the
    /// drag's and the torque's moment besides $F_k = 2\Gamma_k$).
    pub fn derive_with(
        orders: usize,
        forces: bool,
        mut progress: impl FnMut(usize, usize),
    ) -> Result<ThinLayerLift, ThinLayerError> {
        Self::ORDERS
            .check(orders)
            .map_err(ThinLayerError::OrderOutOfRange)?;
        let series = if forces { 4 } else { 3 };
        let mut accepted: Vec<Option<Rational>> = vec![None; series * (orders + 1)];
        let mut residues: Vec<Residues> = Vec::new();
        let mut garner = Garner::default();
        let keep = Keep {
            forces,
            pressure: false,
        };
        let moduli = until_reconstructed(orders, keep, &mut progress, |primes, fresh| {
            residues.extend(fresh.into_iter().map(|e| e.scalars));
            garner.extend(primes);
            reconstruct_pending(&garner, &residues, series, &mut accepted);
            accepted
                .iter()
                .position(Option::is_none)
                .map(|i| i % (orders + 1))
        })?;
        let mut values = accepted
            .into_iter()
            .map(|v| v.expect("every value was accepted"));
        let mut take = || (&mut values).take(orders + 1).collect::<Vec<_>>();
        Ok(ThinLayerLift {
            lift_over_pi: take(),
            flux_constant: take(),
            torque_over_pi: take(),
            inverse_gap_over_pi: forces.then(take),
            moduli,
        })
    }
}

impl ThinLayerLift {
    /// The load moments over π, when derived with the forces: $F_k = 2\Gamma_k$ (the
    /// cylinder's $h_b' = 2x$), $I_k$, and $A_k = 0$ by the identity $\int p'p\,dx = 0$ of the
    /// Winkler layer (the symmetric response: [`crate::response::ClassResponse::is_symmetric`]).
    pub fn load_moments(&self) -> Option<crate::forces::LoadMoments<Rational>> {
        let inverse_gap = self.inverse_gap_over_pi.clone()?;
        let two = Rational::from(2);
        let form = self.torque_over_pi.iter().map(|g| g * &two).collect();
        let asymmetry = vec![Rational::zero(); inverse_gap.len()];
        crate::forces::LoadMoments::new(form, inverse_gap, asymmetry).ok()
    }
}

/// Runs the recursion modulo more and more primes until the values are rebuilt: `absorb`
/// takes the primes so far and the expansions of the fresh ones, and returns the first order
/// still pending (`None` when every value is accepted). Each round asks for the estimate
/// ([`expected_primes`]) and then a quarter more; far beyond the estimate it gives up with
/// [`ThinLayerError::Unreconstructed`] rather than grow without end. Returns the number of
/// primes used.
pub(crate) fn until_reconstructed(
    orders: usize,
    keep: Keep,
    progress: &mut impl FnMut(usize, usize),
    mut absorb: impl FnMut(&[Prime], Vec<Expansion>) -> Option<usize>,
) -> Result<usize, ThinLayerError> {
    let mut primes: Vec<Prime> = Vec::new();
    // Numerator and denominator of L_k together take about 4.1 k² bits (measured through
    // k = 150); start a little above that, and let the values say if more is needed.
    let mut wanted = expected_primes(orders);
    loop {
        progress(primes.len(), wanted);
        let start = primes.len();
        primes = lazy_primes(wanted);
        let fresh = expand_in_parallel(&primes[start..], orders, keep, |n| {
            progress(start + n, wanted)
        })?;
        let Some(order) = absorb(&primes, fresh) else {
            progress(primes.len(), primes.len());
            return Ok(primes.len());
        };
        if primes.len() > 4 * expected_primes(orders) {
            return Err(ThinLayerError::Unreconstructed {
                order,
                primes: primes.len(),
            });
        }
        // Too few primes for the largest values: at least a quarter more.
        wanted = primes.len() + (primes.len() / 4).max(CHECK_PRIMES + 8);
    }
}

/// Primes for the largest values at order $K$, with the checks.
pub(crate) fn expected_primes(orders: usize) -> usize {
    (expected_bits(orders) / (LAZY_PRIME_BITS as f64 - 0.5)).ceil() as usize + CHECK_PRIMES
}

/// Bits of numerator and denominator together of the largest value at order $k$: about
/// $4.1k^2$, measured through $k = 150$; a little more is asked for.
fn expected_bits(k: usize) -> f64 {
    4.5 * (k * k) as f64 + 64.0
}

/// Tries every value not yet accepted, in increasing order within each series, stopping a
/// series at its first failure (its later values are larger still). Each value is rebuilt
/// from the shortest prefix of primes its expected size needs (the previous value of its
/// series, scaled by $k^2$), and checked against the next [`CHECK_PRIMES`]. Returns how many
/// values remain.
pub(crate) fn reconstruct_pending(
    garner: &Garner,
    residues: &[Residues],
    series_count: usize,
    accepted: &mut [Option<Rational>],
) -> usize {
    let available = residues.len() - CHECK_PRIMES;
    let per_series = accepted.len() / series_count;
    for series in 0..series_count {
        let mut last_size: Option<(usize, u64)> = None; // (order, bits) of the last nonzero value
        for k in 0..per_series {
            let slot = series * per_series + k;
            if let Some(x) = &accepted[slot] {
                if !x.is_zero() {
                    last_size = Some((k, x.numer().bits() + x.denom().bits()));
                }
                continue;
            }
            let of = |r: &Residues| r[series][k];
            if residues.iter().all(|r| of(r) == 0) {
                accepted[slot] = Some(Rational::zero());
                continue;
            }
            let expected = match last_size {
                // Sizes grow like k²; C₀ sits at k = 0, hence the max(1).
                Some((j, bits)) => {
                    let growth = (k as f64 / j.max(1) as f64).powi(2);
                    bits as f64 * growth * 1.05 + 64.0
                }
                None => expected_bits(k),
            };
            let per_prime = LAZY_PRIME_BITS as f64 - 0.5;
            let mut used = ((expected / per_prime).ceil() as usize).clamp(1, available);
            let v: Vec<u64> = residues.iter().map(of).collect();
            let value = loop {
                let (x, modulus) = garner.prefix(&v, used);
                let checks = &garner.primes[used..used + CHECK_PRIMES];
                match rational_reconstruction(&x, &modulus) {
                    Some(x) if agrees(&x, checks, &v[used..used + CHECK_PRIMES]) => break Some(x),
                    _ if used == available => break None,
                    _ => used = (used + used / 4 + 1).min(available),
                }
            };
            match value {
                Some(x) => {
                    last_size = Some((k, x.numer().bits() + x.denom().bits()));
                    accepted[slot] = Some(x);
                }
                None => break,
            }
        }
    }
    accepted.iter().filter(|v| v.is_none()).count()
}

/// $a \equiv b\,r_i \pmod{q_i}$ for each checking prime.
fn agrees(x: &Rational, primes: &[Prime], residues: &[u64]) -> bool {
    primes.iter().zip(residues).all(|(q, &r)| {
        let (a, b) = (q.residue_normal(x.numer()), q.residue_normal(x.denom()));
        // r is the residue in Montgomery form; its Montgomery product with the normal-form b
        // is b·r in normal form, to compare with a.
        b != 0 && q.mul(b, r) == a
    })
}

/// Chinese remaindering by Garner's mixed-radix form, for any prefix of the primes so far:
/// the digits of $X \bmod p_0\cdots p_{r-1}$ depend only on the first $r$ residues.
#[derive(Default)]
pub(crate) struct Garner {
    primes: Vec<Prime>,
    /// `inv[i][j]` $= p_j^{-1} \bmod p_i$ (Montgomery form), $j < i$.
    inv: Vec<Vec<u64>>,
    /// `modulus[r]` $= p_0 \cdots p_{r-1}$.
    modulus: Vec<Integer>,
}

impl Garner {
    pub(crate) fn extend(&mut self, primes: &[Prime]) {
        if self.modulus.is_empty() {
            self.modulus.push(Integer::one());
        }
        for (i, qi) in primes.iter().enumerate().skip(self.primes.len()) {
            self.inv.push(
                primes[..i]
                    .iter()
                    .map(|qj| qi.inverse(qi.enter(qj.p % qi.p)))
                    .collect(),
            );
            let m = &self.modulus[i] * &Integer::from(qi.p);
            self.modulus.push(m);
            self.primes.push(*qi);
        }
    }

    /// $X \in [0, M_r)$ with $X \equiv v_i \pmod{p_i}$, $i < r$ (residues in Montgomery
    /// form), and $M_r$.
    fn prefix(&self, v: &[u64], r: usize) -> (Integer, Integer) {
        let digits = garner_digits(&self.primes[..r], &self.inv, &v[..r]);
        let limbs = mixed_radix_limbs(&self.primes, &digits);
        (Integer::from_limbs(false, &limbs), self.modulus[r].clone())
    }
}

/// Runs [`expand_modulo`] for each prime, split over the available cores.
pub(crate) fn expand_in_parallel(
    primes: &[Prime],
    orders: usize,
    keep: Keep,
    mut progress: impl FnMut(usize),
) -> Result<Vec<Expansion>, ThinLayerError> {
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(primes.len().max(1));
    if threads <= 1 {
        return primes
            .iter()
            .enumerate()
            .map(|(i, q)| {
                let r = expand_modulo(q, orders, keep);
                progress(i + 1);
                r
            })
            .collect();
    }
    let chunk = primes.len().div_ceil(threads);
    let (tick, ticks) = std::sync::mpsc::channel::<()>();
    std::thread::scope(|s| {
        let handles: Vec<_> = primes
            .chunks(chunk)
            .map(|qs| {
                let tick = tick.clone();
                s.spawn(move || {
                    qs.iter()
                        .map(|q| {
                            let r = expand_modulo(q, orders, keep);
                            let _ = tick.send(());
                            r
                        })
                        .collect::<Result<Vec<_>, _>>()
                })
            })
            .collect();
        // The calling thread reports progress as primes complete; the channel closes when
        // every worker has finished.
        drop(tick);
        let mut done = 0;
        while ticks.recv().is_ok() {
            done += 1;
            progress(done);
        }
        let mut out = Vec::with_capacity(primes.len());
        for h in handles {
            out.extend(h.join().expect("a worker panicked")?);
        }
        Ok(out)
    })
}

/// One term of the class, $E(t)$ or $x\,O(t)$ (every term of the expansion has one parity):
/// its coefficients and its values at the roots of unity, both modulo $q$ (Montgomery form).
struct Term {
    odd: bool,
    values: Vec<u64>,
    /// $4j$ times the values, for $g_j$ in Miller's recurrence (empty otherwise).
    scaled: Vec<u64>,
}

/// The $n$-th roots of unity modulo $q$ at which terms are held, with the transform between
/// coefficients and values, and $x^2 = (1-t)/t$ at each point.
struct Points<'q> {
    q: &'q Prime,
    n: usize,
    plan: NttPlan,
    /// $\omega^{-i} - 1$.
    x_squared: Vec<u64>,
}

impl<'q> Points<'q> {
    /// Enough points for the products of order `k`, whose $t$-degree is at most $3k + 3$.
    fn for_order(q: &'q Prime, k: usize) -> Points<'q> {
        let n = (3 * k + 4).next_power_of_two();
        let w_inv = q.inverse(q.root_of_unity(n));
        let mut x_squared = Vec::with_capacity(n);
        let mut w = q.enter(1);
        for _ in 0..n {
            x_squared.push(q.sub(w, q.enter(1)));
            w = q.mul(w, w_inv);
        }
        Points {
            q,
            n,
            plan: NttPlan::new(q, n),
            x_squared,
        }
    }
    fn transform(&self, c: &[u64]) -> Vec<u64> {
        let mut v = vec![0u64; self.n];
        let m = c.len().min(self.n);
        debug_assert!(c[m..].iter().all(|&x| x == 0), "degree below n");
        v[..m].copy_from_slice(&c[..m]);
        self.plan.forward(&mut v);
        v
    }
    fn back(&self, mut v: Vec<u64>) -> Vec<u64> {
        self.plan.inverse(&mut v);
        v
    }
    /// The same polynomial at the points of `wider`.
    fn widen(&self, values: &mut Vec<u64>, wider: &Points) {
        let c = self.back(std::mem::take(values));
        *values = wider.transform(&c);
    }
    /// $\sum_j A_j B_{k-j}$ pointwise, the odd·odd products carrying $x^2 = (1 - t)/t$.
    /// Products are summed unreduced in `u128` (each below $2^{100}$, at most $K + 1 \le 151$
    /// of them, far below $p\,2^{64}$) and reduced once per point.
    fn dot(&self, pairs: &mut dyn Iterator<Item = (bool, &[u64], &[u64])>) -> Vec<u64> {
        let (q, n) = (self.q, self.n);
        let (mut even, mut odd_odd) = (vec![0u128; n], vec![0u128; n]);
        for (both_odd, a, b) in pairs {
            let acc = if both_odd { &mut odd_odd } else { &mut even };
            for ((s, &x), &y) in acc.iter_mut().zip(a).zip(b) {
                *s += x as u128 * y as u128;
            }
        }
        even.iter()
            .zip(&odd_odd)
            .zip(&self.x_squared)
            .map(|((&e, &o), &f)| q.add(q.redc(e), q.mul(q.redc(o), f)))
            .collect()
    }
}

/// The recursion of [`super::thin_layer`] modulo one prime; see the module notes.
///
/// The number of points grows with the order (a power of two above $3k + 3$), so that
/// early orders are not paid at the size the last one needs; on growing, every stored term
/// is carried to the new points.
fn expand_modulo(q: &Prime, orders: usize, keep: Keep) -> Result<Expansion, ThinLayerError> {
    let forces = keep.forces;
    let top = 3 * orders + 3; // highest t-degree of any product
    let mut points = Points::for_order(q, 0);
    let inconsistent = |order: usize, stage: &'static str| ThinLayerError::Inconsistent {
        order,
        stage,
        prime: q.p,
    };
    let zero = 0u64;
    let enter = |v: i64| {
        let r = q.enter(v.unsigned_abs());
        if v < 0 {
            q.sub(zero, r)
        } else {
            r
        }
    };
    // 1/m for the antiderivatives and Miller's recurrence.
    let inv: Vec<u64> = (0..=2 * top + 2)
        .map(|m| {
            if m == 0 {
                0
            } else {
                q.inverse(q.enter(m as u64))
            }
        })
        .collect();
    // ∫ t^m dx / π = binom(2m−2, m−1)/4^(m−1): w_m = w_{m−1} (2m−3)/(2(m−1)).
    let mut weight = vec![0u64; top + 3];
    weight[1] = q.enter(1);
    for m in 2..weight.len() {
        weight[m] = q.mul(
            q.mul(weight[m - 1], enter(2 * m as i64 - 3)),
            inv[2 * (m - 1)],
        );
    }
    let integral = |c: &[u64]| {
        c.iter()
            .zip(&weight)
            .skip(1)
            .fold(zero, |s, (&a, &w)| q.add(s, q.mul(a, w)))
    };
    let one = q.enter(1);
    let constant = |odd: bool, n: usize| Term {
        odd,
        values: vec![one; n],
        scaled: Vec::new(),
    };
    let mut g: Vec<Term> = vec![constant(false, points.n)]; // g_0 = 1
    let mut cube: Vec<Term> = vec![constant(false, points.n)]; // G_0 = 1
    let mut dp: Vec<Term> = Vec::with_capacity(orders + 1);
    // u = 1/g, only with the forces (u_0 = 1).
    let mut inverse: Vec<Term> = Vec::new();
    if forces {
        inverse.push(constant(false, points.n));
    }
    let mut pressure: Vec<u64> = Vec::new(); // coefficients of p_{k−1}
    let mut out: Residues = vec![vec![0; orders + 1]; if forces { 4 } else { 3 }];
    let mut kept: Vec<Vec<u64>> = Vec::new();

    for k in 0..=orders {
        if 3 * k + 4 > points.n {
            let wider = Points::for_order(q, k);
            for t in g
                .iter_mut()
                .chain(cube.iter_mut())
                .chain(dp.iter_mut())
                .chain(inverse.iter_mut())
            {
                points.widen(&mut t.values, &wider);
            }
            for (j, t) in g.iter_mut().enumerate() {
                let four_j = enter(4 * j as i64);
                t.scaled = t.values.iter().map(|&v| q.mul(v, four_j)).collect();
            }
            points = wider;
        }
        // g_k = t p_{k−1}, odd exactly when k is.
        let g_k = if k == 0 {
            vec![one]
        } else {
            let mut c = vec![0u64; pressure.len() + 1];
            c[1..].copy_from_slice(&pressure);
            let values = points.transform(&c);
            let four_k = enter(4 * k as i64);
            g.push(Term {
                odd: k % 2 == 1,
                scaled: values.iter().map(|&v| q.mul(v, four_k)).collect(),
                values,
            });
            c
        };
        // Coefficient arrays run to the top degree of the last order; values to the points.
        let mut convolution = vec![0u64; top + 1];
        if k > 0 {
            // Miller: k G_k = Σ_{j=1}^{k} (4j − k) g_j G_{k−j}, as two unweighted sums over the
            // stored 4j·g_j and g_j: G_k = (Σ 4j g_j G_{k−j})/k − Σ g_j G_{k−j}.
            let pair = |a: &'_ Term, b: &'_ Term| a.odd && b.odd;
            let weighted = points.dot(&mut (1..=k).map(|j| {
                (
                    pair(&g[j], &cube[k - j]),
                    g[j].scaled.as_slice(),
                    cube[k - j].values.as_slice(),
                )
            }));
            let plain = points.dot(&mut (1..=k).map(|j| {
                (
                    pair(&g[j], &cube[k - j]),
                    g[j].values.as_slice(),
                    cube[k - j].values.as_slice(),
                )
            }));
            let values = weighted
                .iter()
                .zip(&plain)
                .map(|(&w, &p)| q.sub(q.mul(w, inv[k]), p))
                .collect();
            cube.push(Term {
                odd: k % 2 == 1,
                values,
                scaled: Vec::new(),
            });
            convolution = points.back(points.dot(&mut (1..=k).map(|j| {
                (
                    pair(&cube[j], &dp[k - j]),
                    cube[j].values.as_slice(),
                    dp[k - j].values.as_slice(),
                )
            })));
            convolution.resize(top + 1, 0);
        }
        // p_k′ = C_k t³ − 6 t² g_k − Σ_j G_j p_{k−j}′.
        let mut known: Vec<u64> = convolution.iter().map(|&c| q.sub(zero, c)).collect();
        // g_k has t-degree 3k, so t² g_k fits below the top degree.
        for (m, &c) in g_k.iter().enumerate().take(3 * k + 1) {
            known[m + 2] = q.sub(known[m + 2], q.mul(c, enter(6)));
        }
        let dp_odd = k % 2 == 1;
        let load = if dp_odd {
            // An odd integrand integrates to zero once it decays faster than 1/x.
            if known[0] != 0 || known[1] != 0 {
                return Err(inconsistent(k, "odd integrand not integrable"));
            }
            zero
        } else {
            if known[0] != 0 {
                return Err(inconsistent(k, "even integrand not decaying"));
            }
            // Solvability: ∫ p_k′ dx = 0 fixes C_k, with ∫ t³ dx = 3π/8 = weight[3]·π.
            let c = q.sub(zero, q.mul(integral(&known), q.inverse(weight[3])));
            known[3] = q.add(known[3], c);
            c
        };
        let mut p_k = vec![0u64; top + 1];
        if dp_odd {
            // d/dx G(t) = −2x t² G′(t): g_m = −o_{m+1}/(2m).
            for m in 1..top {
                p_k[m] = q.sub(zero, q.mul(known[m + 1], inv[2 * m]));
            }
        } else {
            // d/dx[x F(t)] at t^m: (1 − 2m) f_m + 2(m − 1) f_{m−1} = e_m, solved downward;
            // at m = 1 it is the solvability condition just imposed.
            for m in (2..=top).rev() {
                let rhs = q.add(known[m], q.mul(enter(2 * m as i64 - 1), p_k[m]));
                p_k[m - 1] = q.mul(rhs, inv[2 * (m - 1)]);
            }
            if q.add(known[1], p_k[1]) != 0 {
                return Err(inconsistent(k, "solvability"));
            }
        }
        // p_k is even when its derivative is odd; L_k = ∫p_k, Γ_k = ∫x p_k, with
        // x·xO = (1 − t) O/t.
        let (lift, torque) = if dp_odd {
            (integral(&p_k), zero)
        } else {
            if p_k[1] != 0 {
                return Err(inconsistent(k, "torque integrand not decaying"));
            }
            let moment: Vec<u64> = (0..top).map(|m| q.sub(p_k[m + 1], p_k[m])).collect();
            (zero, integral(&moment))
        };
        out[0][k] = lift;
        out[1][k] = load;
        out[2][k] = torque;
        if keep.pressure {
            // p_k′ has t-degree 3k + 3 at most, p_k one less.
            kept.push(p_k[..(3 * k + 4).min(top + 1)].to_vec());
        }
        if forces {
            // I_0 = ∫t dx = π (weight[1] = 1); then u_k = −Σ_{j≥1} g_j u_{k−j}, of parity k,
            // and I_k = ∫ t u_k: zero for odd k, the odd integrand decaying like x t².
            out[3][k] = if k == 0 {
                weight[1]
            } else {
                let pair = |a: &Term, b: &Term| a.odd && b.odd;
                let sum = points.dot(&mut (1..=k).map(|j| {
                    (
                        pair(&g[j], &inverse[k - j]),
                        g[j].values.as_slice(),
                        inverse[k - j].values.as_slice(),
                    )
                }));
                let values: Vec<u64> = sum.iter().map(|&v| q.sub(zero, v)).collect();
                let moment = if k % 2 == 1 {
                    zero
                } else {
                    let c = points.back(values.clone());
                    if c[0] != 0 || c[3 * k + 1..].iter().any(|&x| x != 0) {
                        return Err(inconsistent(k, "1/g outside its degrees"));
                    }
                    // ∫ t·u_k dx: t^m of u_k weighs as t^(m+1).
                    c.iter()
                        .zip(&weight[1..])
                        .fold(zero, |s, (&a, &w)| q.add(s, q.mul(a, w)))
                };
                inverse.push(Term {
                    odd: k % 2 == 1,
                    values,
                    scaled: Vec::new(),
                });
                moment
            };
        }
        dp.push(Term {
            odd: dp_odd,
            values: points.transform(&known),
            scaled: Vec::new(),
        });
        pressure = p_k;
        pressure.truncate(top);
    }
    Ok(Expansion {
        scalars: out,
        pressure: kept,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Values that never come out (here: an `absorb` that always says an order is pending)
    /// end in an error naming the order and the primes tried, after a bounded number of
    /// rounds, not in a loop that grows without end.
    #[test]
    fn the_prime_loop_gives_up_far_beyond_its_estimate() {
        let keep = Keep::default();
        let mut rounds = 0;
        let mut last = (0, 0);
        let e = until_reconstructed(
            2,
            keep,
            &mut |done, expected| last = (done, expected),
            |_, _| {
                rounds += 1;
                Some(1)
            },
        )
        .unwrap_err();
        match e {
            ThinLayerError::Unreconstructed { order, primes } => {
                assert_eq!(order, 1);
                assert!(primes > 4 * expected_primes(2) && primes < 8 * expected_primes(2));
            }
            e => panic!("{e}"),
        }
        assert!((2..20).contains(&rounds), "{rounds} rounds");
        assert!(last.0 <= last.1);
    }
}
