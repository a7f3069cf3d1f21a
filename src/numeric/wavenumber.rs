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
//! rounding floor.

use super::degenerate::Estimate;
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

/// Panel edges on $[0, K_{\max}]$: $0$, then doubling from each scale (and from 1, the scale
/// of $e^{-2k}$), so every panel is at most as wide as its distance from the origin.
pub fn panel_edges(scales: &[f64]) -> Vec<f64> {
    let mut edges = vec![0.0, K_MAX];
    for &s in scales.iter().chain(std::iter::once(&1.0)) {
        if !(s.is_finite() && s > 0.0) {
            continue;
        }
        let mut e = s.min(K_MAX);
        // Start below the scale so the first panel [0, e] is already resolved.
        e /= 4.0;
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

/// $\int_0^\infty g(k)\,dk$ for $g(k) = k^4 e^{-2k}\hat K(k)$ with `symbol` $=\hat K$,
/// panels from `scales`, and `tail_bound` $\ge \sup_{k \ge K_{\max}} |\hat K(k)|$.
pub fn moment_integral(symbol: &dyn Fn(f64) -> f64, scales: &[f64], tail_bound: f64) -> (f64, f64) {
    let edges = panel_edges(scales);
    let g = |k: f64| k.powi(4) * (-2.0 * k).exp() * symbol(k);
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
    let error = diff + tail_bound * moment4_tail(K_MAX) + 4.0 * f64::EPSILON * abs;
    (fine, error)
}

/// $L_1 = \frac{\pi}{2}\int_0^\infty k^4 e^{-2k}\hat K(k)\,dk$ with its error bound.
pub fn first_order_lift(
    symbol: &dyn Fn(f64) -> f64,
    scales: &[f64],
    tail_bound: f64,
    what: &str,
) -> Estimate {
    let (v, e) = moment_integral(symbol, scales, tail_bound);
    let half_pi = std::f64::consts::FRAC_PI_2;
    Estimate {
        value: half_pi * v,
        error: half_pi * e + 2.0 * f64::EPSILON * (half_pi * v).abs(),
        method: format!(
            "wavenumber integral L₁ = (π/2)∫₀^∞ k⁴e^(−2k) K̂(k) dk ({what}), composite Gauss–Legendre (40 points per panel; error: change from 20 points, plus tail beyond k = {K_MAX})"
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn winkler_and_half_space_symbols_give_the_exact_lifts() {
        let pi = std::f64::consts::PI;
        let w = first_order_lift(&|_| 1.0, &[], 1.0, "Winkler");
        assert!((w.value - 3.0 * pi / 8.0).abs() < 1e-15, "{w:?}");
        assert!(w.error < 1e-13);
        let h = first_order_lift(&|k| 2.0 * pi / k, &[], 1.0, "half-space");
        assert!((h.value - 3.0 * pi * pi / 8.0).abs() < 1e-14, "{h:?}");
    }

    #[test]
    fn panels_cover_the_range_without_slivers() {
        for s in [[1e-6], [1e-3], [0.3], [1.0], [7.0], [1e3], [1e9]] {
            let e = panel_edges(&s);
            assert_eq!(e[0], 0.0);
            assert_eq!(*e.last().unwrap(), K_MAX);
            for w in e.windows(2) {
                assert!(w[1] > w[0], "{e:?}");
                // Each panel is no wider than twice its left edge (or is the first).
                assert!(w[0] == 0.0 || w[1] - w[0] <= 2.0 * w[0] + 1e-12, "{e:?}");
            }
        }
    }
}
