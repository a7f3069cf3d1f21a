//! First-order lift of a linear response as a one-dimensional wavenumber integral.
//!
//! For $h = 1 + x^2 + \eta K[p]$ with $K$ translation invariant and even symbol $\hat K(k)$,
//! the first-order lift is $L_1 = \int W\,K[p_0]\,dx$ with the adjoint weight
//! $W = 12x(1-x^2)/(1+x^2)^4$ (see [`crate::response`]). With
//! $\hat f(k) = \int f e^{-ikx}dx$: $\hat p_0 = -i\pi k e^{-|k|}$,
//! $\hat W = -\tfrac{i\pi}{2} k^3 e^{-|k|}$, and Parseval gives
//! $$ L_1 = \frac{\pi}{2}\int_0^\infty k^4 e^{-2k}\,\hat K(k)\,dk . $$
//! The integrand is smooth and decays exponentially; its only other scale is where
//! $\hat K$ changes character (a layer thickness, a relaxation rate), supplied by the
//! response. Composite Gauss–Legendre on panels that double in width from each such scale
//! converges geometrically; the error estimate is the panel-wise difference between the
//! 20- and 40-point rules (the 40-point value is reported) plus the truncated tail and a
//! rounding floor. The tail is bounded analytically (proved); the rule difference is
//! numerical evidence, not a proof, so the whole is an [`ErrorKind::Estimate`](crate::value::ErrorKind).
//!
//! ## The first-order load moments: the odd part of the symbol
//! Drag and torque (see [`crate::forces`]) need, beside the lift, $F = \int h_b'P\,dx$,
//! $I = \int dx/h$ and $A = \eta\int K[P]'P\,dx$. At first order each is $\int w\,h_1\,dx$ with
//! $h_1 = K[p_0]$ and an EVEN weight $w$, fixed by $h_0 = 1 + x^2$ alone ($t = 1/h_0$):
//! - $I_1 = -\int t^2h_1$, so $w_I = -t^2$;
//! - $A_1 = \int h_1'p_0 = -\int h_1p_0'$, so $w_A = -p_0' = 6t^2 - 8t^3$;
//! - $F_1 = 2\int xp_1 = -\int x^2p_1'$ with $p_1' = C_1t^3 - G\,h_1$, $G = 6t^3 + 3tp_0' = 24t^4 - 12t^3$
//!   and solvability $C_1\int t^3 = \int G h_1$; with $\int x^2t^3 = \pi/8$, $\int t^3 = 3\pi/8$:
//!   $F_1 = \int (x^2 - \tfrac13)G\,h_1$, i.e. $w_F = -12t^2 + 40t^3 - 32t^4$ (using $x^2t = 1 - t$).
//!
//! With $\widehat{t^2} = \frac\pi2(1+|k|)e^{-|k|}$, $\widehat{t^3} = \frac\pi8(3 + 3|k| + k^2)e^{-|k|}$,
//! $\widehat{t^4} = \frac{\pi}{48}(15 + 15|k| + 6k^2 + |k|^3)e^{-|k|}$ and $\hat p_0 = -i\pi ke^{-|k|}$,
//! Parseval pairs the even real $\hat w$ with $\hat K\hat p_0$: the even part of $\hat K$ gives an odd
//! integrand and drops, and with $\hat K = \hat K_e + i\kappa$ ($\kappa$ odd),
//! $\int w\,h_1 = \int_0^\infty \hat w(k)\,k\,\kappa(k)\,e^{-k}dk$. Hence
//! $$ F_1 = \pi\int_0^\infty\big(-k - k^2 + k^3 - \tfrac23k^4\big)e^{-2k}\kappa\,dk,\quad
//!    I_1 = -\frac\pi2\int_0^\infty (k + k^2)e^{-2k}\kappa\,dk,\quad
//!    A_1 = -\pi\int_0^\infty k^3e^{-2k}\kappa\,dk . $$
//! A symmetric kernel ($\kappa = 0$) has $F_1 = I_1 = A_1 = 0$: its drag and torque start at
//! $\eta^2$. Checks: $\hat K = ik$ ($K = d/dx$, $\kappa = k$) gives $F_1 = -9\pi/8$, $I_1 = -5\pi/16$,
//! $A_1 = -3\pi/4$, and $\hat K = i/k$ ($K[p_0] = t$) gives $-3\pi/4$, $-3\pi/8$, $-\pi/4$, each
//! also from the $t$-moments $\int t^n dx$ directly.

use crate::value::Estimate;
use std::sync::OnceLock;

/// Where the wavenumber integral is truncated; the tail beyond is bounded analytically.
pub const K_MAX: f64 = 40.0;

/// Gauss–Legendre nodes and weights on $[-1, 1]$ in `f64`.
pub fn gauss_legendre_f64(n: usize) -> Vec<(f64, f64)> {
    super::dd::gauss_legendre(n)
        .into_iter()
        .map(|(x, w)| (x.to_f64(), w.to_f64()))
        .collect()
}

fn rule(n: usize) -> &'static [(f64, f64)] {
    static R20: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    static R40: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    match n {
        20 => R20.get_or_init(|| gauss_legendre_f64(20)),
        40 => R40.get_or_init(|| gauss_legendre_f64(40)),
        _ => unreachable!("only the 20- and 40-point rules are cached"),
    }
}

/// Smallest panel edge. The first panel $[0, k_{\min}]$ contributes at most
/// $\sup|\hat K(k)\,k|\,k_{\min}^4/4$ (every symbol here is $O(1/k)$ at worst), far below any
/// value in `f64`; a response scale below it (γ or 1/ζ near the smallest doubles) is resolved
/// by the panels doubling from $k_{\min}$, whose distance from the poles at $\pm i\,$scale is
/// at least their width. Without the floor a scale of $5\cdot10^{-324}$ gives $e/4 = 0$ and
/// the doubling never ends.
pub const K_MIN: f64 = 1e-300;

/// Panel edges on $[0, K_{\max}]$: $0$, then doubling from each scale (and from 1, the scale
/// of $e^{-2k}$), so every panel is at most as wide as its distance from the origin.
pub fn panel_edges(scales: &[f64]) -> Vec<f64> {
    let mut edges = vec![0.0, K_MAX];
    for &s in scales.iter().chain(std::iter::once(&1.0)) {
        if !(s.is_finite() && s > 0.0) {
            continue;
        }
        // Start below the scale so the first panel [0, e] is already resolved; at most
        // log2(K_MAX/K_MIN) ≈ 1000 edges per scale.
        let mut e = (s.min(K_MAX) / 4.0).max(K_MIN);
        while e < K_MAX {
            edges.push(e);
            e *= 2.0;
        }
    }
    edges.sort_by(|a, b| a.total_cmp(b));
    // Merge edges closer than a quarter of their size: no sliver panels.
    let mut out: Vec<f64> = Vec::with_capacity(edges.len());
    for e in edges {
        match out.last() {
            Some(&l) if e - l < 0.25 * l.max(f64::MIN_POSITIVE) && e != K_MAX => {}
            Some(&l) if e == l => {}
            _ => out.push(e),
        }
    }
    if out.len() >= 2 && out[out.len() - 1] - out[out.len() - 2] < 0.25 * out[out.len() - 2] {
        let last = out.len() - 2;
        out.remove(last);
    }
    out
}

/// $\int_0^\infty k^4 e^{-2k} dk$ beyond $K$: $e^{-2K}(K^4/2 + K^3 + 3K^2/2 + 3K/2 + 3/4)$.
pub fn moment4_tail(k: f64) -> f64 {
    (-2.0 * k).exp() * (k.powi(4) / 2.0 + k.powi(3) + 1.5 * k * k + 1.5 * k + 0.75)
}

/// $\int_K^\infty k^6 e^{-2k} dk = e^{-2K}\sum_{j=0}^{6}\frac{6!}{j!}\frac{K^j}{2^{7-j}}$.
pub fn moment6_tail(k: f64) -> f64 {
    let mut term = 720.0 / 128.0;
    let mut sum = 0.0;
    for j in 0..=6 {
        sum += term;
        // 6!/(j+1)! K^{j+1}/2^{6-j} from 6!/j! K^j/2^{7-j}.
        term *= 2.0 * k / (j + 1) as f64;
    }
    (-2.0 * k).exp() * sum
}

/// $\int_0^\infty g(k)\,dk$ for $g(k) = k^4 e^{-2k}\hat K(k)$ with `symbol` $=\hat K$,
/// panels from `scales`, and `tail` $\ge \int_{K_{\max}}^\infty k^4e^{-2k}|\hat K(k)|\,dk$.
pub fn moment_integral(symbol: &dyn Fn(f64) -> f64, scales: &[f64], tail: f64) -> (f64, f64) {
    panel_integral(
        &|k: f64| k.powi(4) * (-2.0 * k).exp() * symbol(k),
        scales,
        tail,
    )
}

/// $\int_0^{K_{\max}} g(k)\,dk$ + `tail` as the error's proved part: composite Gauss–Legendre on
/// the panels from `scales` (40 points reported, the change from 20 points as the estimate),
/// plus a rounding floor.
pub fn panel_integral(g: &dyn Fn(f64) -> f64, scales: &[f64], tail: f64) -> (f64, f64) {
    let edges = panel_edges(scales);
    let (mut fine, mut diff, mut abs) = (0.0, 0.0, 0.0);
    for w in edges.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
        let q = |n: usize, abs: &mut f64| {
            rule(n)
                .iter()
                .map(|&(x, wt)| {
                    let v = wt * g(mid + half * x);
                    *abs += v.abs();
                    v
                })
                .sum::<f64>()
                * half
        };
        let mut scratch = 0.0;
        let coarse = q(20, &mut scratch);
        let mut a40 = 0.0;
        let f = q(40, &mut a40);
        abs += a40 * half;
        fine += f;
        diff += (f - coarse).abs();
    }
    let error = diff + tail + 4.0 * f64::EPSILON * abs;
    (fine, error)
}

/// $L_1 = \frac{\pi}{2}\int_0^\infty k^4 e^{-2k}\hat K(k)\,dk$ with its error estimate (the tail
/// part of it is proved, the rule difference is not).
pub fn first_order_lift(
    symbol: &dyn Fn(f64) -> f64,
    scales: &[f64],
    tail: f64,
    what: &str,
) -> Estimate {
    let (v, e) = moment_integral(symbol, scales, tail);
    let half_pi = std::f64::consts::FRAC_PI_2;
    Estimate::estimate(
        half_pi * v,
        half_pi * e + 2.0 * f64::EPSILON * (half_pi * v).abs(),
        format!(
            "wavenumber integral L₁ = (π/2)∫₀^∞ k⁴e^(−2k) K̂(k) dk ({what}), composite Gauss–Legendre (40 points per panel; error estimate: change from 20 points, plus the proved tail bound beyond k = {K_MAX})"
        ),
    )
}

/// $\int_K^\infty k^n e^{-2k}\,dk = e^{-2K}\sum_{j=0}^{n}\frac{n!}{j!}\frac{K^j}{2^{n+1-j}}$.
pub fn moment_tail(n: u32, k: f64) -> f64 {
    // From j = 0 up: n!/2^{n+1}, then each term times 2K/(j + 1) (no 0/0 at K = 0).
    let mut term = (1..=n).map(f64::from).product::<f64>() / 2f64.powi(n as i32 + 1);
    let mut sum = 0.0;
    for j in 0..=n {
        sum += term;
        term *= 2.0 * k / f64::from(j + 1);
    }
    (-2.0 * k).exp() * sum
}

/// What bounds the odd part $\kappa(k) = \mathrm{Im}\,\hat K(k)$ of a causal symbol for all
/// $k > 0$: $|\kappa| \le$ `peak`, $|\kappa| \le$ `slope`$\cdot k$ and $|\kappa| \le$ `decay`$/k$
/// (a Debye-like $\kappa = c\,k s/(s^2 + k^2)$ has $c/2$, $c/s$, $c\,s$). The three together keep
/// the truncated tail small relative to the integral at both ends of the material's range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OddBounds {
    pub peak: f64,
    pub slope: f64,
    pub decay: f64,
}

impl OddBounds {
    /// A bound of $\int_{K_{\max}}^\infty |q(k)|\,e^{-2k}|\kappa(k)|\,dk$ for the polynomial
    /// $q = \sum_j c_j k^j$ (`coefficients`, $c_0 = 0$).
    pub fn tail(&self, coefficients: &[f64]) -> f64 {
        coefficients
            .iter()
            .enumerate()
            .filter(|(_, c)| **c != 0.0)
            .map(|(j, c)| {
                let j = j as u32;
                let mut b =
                    (self.peak * moment_tail(j, K_MAX)).min(self.slope * moment_tail(j + 1, K_MAX));
                if j >= 1 {
                    b = b.min(self.decay * moment_tail(j - 1, K_MAX));
                }
                c.abs() * b
            })
            .sum()
    }
}

/// The first-order load moments of a response, at $\omega = 0$ (see the section above).
#[derive(Clone, Debug)]
pub struct FirstOrderLoads {
    /// $F_1 = \int h_b' p_1\,dx = 2\int x\,p_1\,dx$.
    pub form: Estimate,
    /// $I_1 = [\eta]\int dx/h = -\int h_1/h_0^2\,dx$.
    pub inverse_gap: Estimate,
    /// $A_1 = \int K[p_0]'\,p_0\,dx$.
    pub asymmetry: Estimate,
}

impl FirstOrderLoads {
    /// The moments as (F₁, I₁, A₁), for [`crate::scene::material::with_rigid`].
    pub fn order(&self) -> (Estimate, Estimate, Estimate) {
        (
            self.form.clone(),
            self.inverse_gap.clone(),
            self.asymmetry.clone(),
        )
    }
}

/// The weight polynomials $q(k)$ (coefficients of $k^0, k^1, \dots$, over π) of
/// $M = \pi\int_0^\infty q(k)\,e^{-2k}\kappa(k)\,dk$ for $F_1$, $I_1$, $A_1$.
pub const FORM_WEIGHT: [f64; 5] = [0.0, -1.0, -1.0, 1.0, -2.0 / 3.0];
pub const INVERSE_GAP_WEIGHT: [f64; 3] = [0.0, -0.5, -0.5];
pub const ASYMMETRY_WEIGHT: [f64; 4] = [0.0, 0.0, 0.0, -1.0];

/// $F_1$, $I_1$, $A_1$ from the odd part $\kappa$ of the symbol (`odd`, for $k > 0$), by the
/// wavenumber integrals $\pi\int_0^\infty q(k)e^{-2k}\kappa(k)\,dk$ with the weights above, each
/// with its error estimate (the tail is proved through `bounds`, the rule difference is not).
pub fn first_order_loads(
    odd: &dyn Fn(f64) -> f64,
    scales: &[f64],
    bounds: OddBounds,
    what: &str,
) -> FirstOrderLoads {
    let pi = std::f64::consts::PI;
    let one = |q: &[f64], name: &str, formula: &str| {
        let poly = |k: f64| q.iter().rev().fold(0.0, |acc, c| acc * k + c);
        let (v, e) = panel_integral(
            &|k: f64| poly(k) * (-2.0 * k).exp() * odd(k),
            scales,
            bounds.tail(q),
        );
        Estimate::estimate(
            pi * v,
            pi * e + 2.0 * f64::EPSILON * (pi * v).abs(),
            format!(
                "wavenumber integral {name} = π∫₀^∞ {formula} e^(−2k) Im K̂(k) dk ({what}), composite Gauss–Legendre (40 points per panel; error estimate: change from 20 points, plus the proved tail bound beyond k = {K_MAX})"
            ),
        )
    };
    FirstOrderLoads {
        form: one(&FORM_WEIGHT, "F₁", "(−k − k² + k³ − 2k⁴/3)"),
        inverse_gap: one(&INVERSE_GAP_WEIGHT, "I₁", "(−k − k²)/2"),
        asymmetry: one(&ASYMMETRY_WEIGHT, "A₁", "(−k³)"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn winkler_and_half_space_symbols_give_the_exact_lifts() {
        let pi = std::f64::consts::PI;
        let tail = moment4_tail(K_MAX);
        let w = first_order_lift(&|_| 1.0, &[], tail, "Winkler");
        assert!((w.value() - 3.0 * pi / 8.0).abs() < 1e-15, "{w:?}");
        assert!(w.error() < 1e-13);
        let h = first_order_lift(&|k| 2.0 * pi / k, &[], tail, "half-space");
        assert!((h.value() - 3.0 * pi * pi / 8.0).abs() < 1e-14, "{h:?}");
    }

    #[test]
    fn load_moments_of_the_derivative_and_antiderivative_kernels() {
        // κ = k (K = d/dx) and κ = 1/k (K[p₀] = t): the values from ∫tⁿ dx by hand.
        let pi = std::f64::consts::PI;
        let inf = f64::INFINITY;
        type Case<'a> = (&'a dyn Fn(f64) -> f64, OddBounds, [f64; 3]);
        let cases: [Case; 2] = [
            (
                &|k| k,
                OddBounds {
                    peak: inf,
                    slope: 1.0,
                    decay: inf,
                },
                [-9.0 / 8.0, -5.0 / 16.0, -3.0 / 4.0],
            ),
            (
                &|k| 1.0 / k,
                OddBounds {
                    peak: inf,
                    slope: inf,
                    decay: 1.0,
                },
                [-3.0 / 4.0, -3.0 / 8.0, -1.0 / 4.0],
            ),
        ];
        for (odd, bounds, want) in cases {
            let l = first_order_loads(odd, &[], bounds, "test");
            for (e, w) in [l.form, l.inverse_gap, l.asymmetry].iter().zip(want) {
                assert!((e.value() - w * pi).abs() < 1e-14, "{e:?} against {w}π");
                assert!(e.error() < 1e-13 && e.contains(w * pi), "{e:?}");
            }
        }
    }

    #[test]
    fn moment_tails_agree_with_the_fixed_ones() {
        for k in [0.0, 1.0, K_MAX] {
            assert!((moment_tail(4, k) - moment4_tail(k)).abs() <= 1e-15 * moment4_tail(k));
            assert!((moment_tail(6, k) - moment6_tail(k)).abs() <= 1e-15 * moment6_tail(k));
        }
        // ∫₀^∞ kⁿe^{−2k} = n!/2^{n+1}.
        assert_eq!(moment_tail(0, 0.0), 0.5);
        assert_eq!(moment_tail(3, 0.0), 6.0 / 16.0);
    }

    #[test]
    fn tail_moments_match_their_closed_forms_at_zero() {
        // ∫₀^∞ k⁴e^{−2k} = 4!/2⁵, ∫₀^∞ k⁶e^{−2k} = 6!/2⁷.
        assert!((moment4_tail(0.0) - 0.75).abs() < 1e-15);
        assert!((moment6_tail(0.0) - 5.625).abs() < 1e-15);
        // Against a direct 40-point Gauss–Legendre sum on [K, K + 30].
        let (k, span) = (K_MAX, 30.0);
        let direct: f64 = rule(40)
            .iter()
            .map(|&(x, w)| {
                let t = k + span * 0.5 * (x + 1.0);
                w * t.powi(6) * (-2.0 * t).exp()
            })
            .sum::<f64>()
            * span
            * 0.5;
        assert!(
            (moment6_tail(k) - direct).abs() < 1e-12 * direct,
            "{direct:e}"
        );
    }

    #[test]
    fn panels_cover_the_range_without_slivers() {
        for s in [
            [5e-324],
            [1e-310],
            [1e-300],
            [1e-6],
            [1e-3],
            [0.3],
            [1.0],
            [7.0],
            [1e3],
            [1e9],
            [f64::MAX],
        ] {
            let e = panel_edges(&s);
            assert_eq!(e[0], 0.0);
            assert_eq!(*e.last().unwrap(), K_MAX);
            assert!(e.len() < 1100, "{} edges for {s:?}", e.len());
            for w in e.windows(2) {
                assert!(w[1] > w[0], "{e:?}");
                // Each panel is no wider than twice its left edge (or is the first).
                assert!(w[0] == 0.0 || w[1] - w[0] <= 2.0 * w[0] + 1e-12, "{e:?}");
            }
        }
    }
}
