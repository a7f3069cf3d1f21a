//! The journal bearing expanded in the eccentricity: an exact double series in $\eta$ and
//! $\varepsilon$ with trigonometric-polynomial coefficients, derived with no closed-form
//! integral at all.
//!
//! With $h_0 = 1 + \varepsilon\cos\theta$, $g = 1/h$ and $h = h_0 + \eta\sum_k \eta^k p_k$,
//! $$g = \sum_k \eta^k G_k,\quad G_0 = \sum_j (-\varepsilon\cos\theta)^j,\quad
//!   G_k = -G_0 \sum_{j=1}^{k} p_{j-1}\,G_{k-j},$$
//! and $h^3p' = C - 6h$ reads $p' = C g^3 - 6 g^2$ order by order:
//! $p_k' = C_k G_0^3 + R_k$ with $R_k$ known from lower orders. Periodicity
//! $\int_0^{2\pi} p_k'\,d\theta = 0$ fixes $C_k = -\langle R_k\rangle/\langle G_0^3\rangle$,
//! volume conservation $\int_0^{2\pi} p_k\,d\theta = 0$ fixes the constant of $p_k$, and the
//! force on the inner cylinder is $F_k = -\int_0^{2\pi} p_k\,(\cos\theta, \sin\theta)\,d\theta
//! = -\pi\,(a_1, b_1)[p_k]$ — read off the pressure, not through any adjoint identity.
//! Every coefficient of $\varepsilon^n$ is a trigonometric polynomial over $\mathbb{Q}$ of
//! degree $\le n+1$, so the result is exact.

use super::trig::TrigPoly;
use crate::exact::Rational;

/// A truncated series $\sum_{n \le K} \varepsilon^n f_n(\theta)$.
type EpsTrig = Vec<TrigPoly>;

fn mul(a: &[TrigPoly], b: &[TrigPoly], k: usize) -> EpsTrig {
    let mut out = vec![TrigPoly::zero(); k + 1];
    for (i, ai) in a.iter().enumerate().take(k + 1) {
        if ai.is_zero() {
            continue;
        }
        for (j, bj) in b.iter().enumerate().take(k + 1 - i) {
            if !bj.is_zero() {
                out[i + j] = out[i + j].add(&ai.mul(bj));
            }
        }
    }
    out
}

fn add(a: &[TrigPoly], b: &[TrigPoly]) -> EpsTrig {
    a.iter().zip(b).map(|(x, y)| x.add(y)).collect()
}

/// $(\sum c_i \varepsilon^i)\,f$.
fn times_series(c: &[Rational], f: &[TrigPoly], k: usize) -> EpsTrig {
    let mut out = vec![TrigPoly::zero(); k + 1];
    for (i, ci) in c.iter().enumerate().take(k + 1) {
        if ci.is_zero() {
            continue;
        }
        for (j, fj) in f.iter().enumerate().take(k + 1 - i) {
            out[i + j] = out[i + j].add(&fj.scale(ci));
        }
    }
    out
}

fn series_div(a: &[Rational], b: &[Rational]) -> Vec<Rational> {
    let mut q = vec![Rational::zero(); a.len()];
    for n in 0..a.len() {
        let mut acc = a[n].clone();
        for k in 1..=n {
            acc -= &(&b[k] * &q[n - k]);
        }
        q[n] = &acc / &b[0];
    }
    q
}

/// The exact double series through $\eta^{M}$ and $\varepsilon^{K}$.
#[derive(Clone, Debug)]
pub struct SmallEccentricitySeries {
    /// $K$.
    pub eps_order: usize,
    /// `load[k][n]`: coefficient of $\eta^k\varepsilon^n$ in $C$.
    pub load: Vec<Vec<Rational>>,
    /// `force_x[k][n]`: coefficient of $\eta^k\varepsilon^n$ in $F_x/\pi$.
    pub force_x: Vec<Vec<Rational>>,
    /// `force_z[k][n]`: coefficient of $\eta^k\varepsilon^n$ in $F_z/\pi$.
    pub force_z: Vec<Vec<Rational>>,
    /// `pressure[k][n]`: coefficient of $\eta^k\varepsilon^n$ in $p$.
    pub pressure: Vec<Vec<TrigPoly>>,
}

impl SmallEccentricitySeries {
    /// Orders $\eta^0..\eta^{M}$, each through $\varepsilon^K$.
    pub fn derive(eps_order: usize, eta_order: usize) -> Self {
        let k = eps_order;
        // G₀ = Σ (−ε cos θ)^j.
        let mut g0: EpsTrig = vec![TrigPoly::constant(Rational::one())];
        let minus_cos = TrigPoly::cos(1, Rational::from(-1));
        for j in 1..=k {
            let next = g0[j - 1].mul(&minus_cos);
            g0.push(next);
        }
        let g0_3 = mul(&mul(&g0, &g0, k), &g0, k);
        let mean_g0_3: Vec<Rational> = g0_3.iter().map(TrigPoly::mean).collect();

        let mut gs: Vec<EpsTrig> = vec![g0.clone()];
        let mut g2s: Vec<EpsTrig> = Vec::new();
        let mut g3s: Vec<EpsTrig> = Vec::new();
        let mut load: Vec<Vec<Rational>> = Vec::new();
        let mut fx: Vec<Vec<Rational>> = Vec::new();
        let mut fz: Vec<Vec<Rational>> = Vec::new();
        let mut pressure: Vec<EpsTrig> = Vec::new();
        for order in 0..=eta_order {
            if order > 0 {
                // G_order = −G₀ Σ_{j=1}^{order} p_{j−1} G_{order−j}.
                let mut s = vec![TrigPoly::zero(); k + 1];
                for j in 1..=order {
                    s = add(&s, &mul(&pressure[j - 1], &gs[order - j], k));
                }
                let g = mul(&g0, &s, k)
                    .iter()
                    .map(|t| t.scale(&Rational::from(-1)))
                    .collect();
                gs.push(g);
            }
            let mut g2 = vec![TrigPoly::zero(); k + 1];
            for i in 0..=order {
                g2 = add(&g2, &mul(&gs[i], &gs[order - i], k));
            }
            g2s.push(g2);
            let mut g3 = vec![TrigPoly::zero(); k + 1];
            for i in 0..=order {
                g3 = add(&g3, &mul(&g2s[i], &gs[order - i], k));
            }
            g3s.push(g3);
            // R = Σ_{i<order} C_i (g³)_{order−i} − 6 (g²)_order.
            let mut r: EpsTrig = g2s[order]
                .iter()
                .map(|t| t.scale(&Rational::from(-6)))
                .collect();
            for (i, ci) in load.iter().enumerate() {
                r = add(&r, &times_series(ci, &g3s[order - i], k));
            }
            let mean_r: Vec<Rational> = r.iter().map(|t| -t.mean()).collect();
            let c = series_div(&mean_r, &mean_g0_3);
            let dp = add(&r, &times_series(&c, &g0_3, k));
            let p: EpsTrig = dp.iter().map(TrigPoly::antiderivative).collect();
            let minus = |x: Rational| -x;
            fx.push(p.iter().map(|t| minus(t.cos_coeff(1))).collect());
            fz.push(p.iter().map(|t| minus(t.sin_coeff(1))).collect());
            load.push(c);
            pressure.push(p);
        }
        SmallEccentricitySeries {
            eps_order,
            load,
            force_x: fx,
            force_z: fz,
            pressure,
        }
    }
}
