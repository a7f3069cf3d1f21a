//! Higher orders of the degenerate-contact expansion ($h_0 = 1 + x^{2n}$), numerically.
//!
//! Beyond first order the pressure terms leave the exact class (their antiderivatives are
//! hypergeometric), so $p_1, p_2$ are computed on a grid and $L_2$, $L_3$ by quadrature.
//! With $x = \tan\theta$ every term is a smooth $\pi$-periodic function of $\theta$, so a
//! Fourier pseudo-spectral method converges exponentially: $p_k = \int_{-\infty}^x p_k'$ is
//! the zero-mean antiderivative in $\theta$ of $p_k'\sec^2\theta$ (divide by $2ik$ in Fourier
//! space), and integrals over the line are trapezoid sums. The error bound is the change
//! between $N$ and $2N$ nodes (the finer value is reported), with a rounding floor.
//!
//! The orders are those of $h^3 p' = C - 6h$, $h = h_0 + \eta p$, $t = 1/h_0$:
//! $$p_1' = -6t^3p_0 - 3t\,p_0p_0',\qquad p_2' = t^3(C_2 - 6p_1) - 3t(p_0p_1' + p_1p_0') - 3t^2p_0^2p_0',$$
//! $$p_3' = t^3(C_3 - 6p_2) - 3t\,p_0p_2' - (3t\,p_1 + 3t^2p_0^2)\,p_1' - (3t\,p_2 + 6t^2p_0p_1 + t^3p_0^3)\,p_0'.$$

use num_complex::Complex64;
use std::f64::consts::PI;

/// A number with an absolute error bound and the method that produced it.
#[derive(Clone, Debug, PartialEq)]
pub struct Estimate {
    pub value: f64,
    pub error: f64,
    pub method: String,
}

/// $L_2$, $L_3$ and $C_2$ for $h_0 = 1 + x^{2n}$.
#[derive(Clone, Debug)]
pub struct HigherOrders {
    pub lift2: Estimate,
    pub lift3: Estimate,
    pub load2: Estimate,
}

struct Grid {
    x: Vec<f64>,
    t: Vec<f64>,
    /// $dx/d\theta = \sec^2\theta$.
    jac: Vec<f64>,
    h: f64,
}

impl Grid {
    fn new(n: u32, nodes: usize) -> Grid {
        let h = PI / nodes as f64;
        let (mut x, mut t, mut jac) = (Vec::new(), Vec::new(), Vec::new());
        for j in 0..nodes {
            let th = -PI / 2.0 + (j as f64 + 0.5) * h;
            let (s, c) = th.sin_cos();
            // t = c^{2n}/(c^{2n} + s^{2n}): no overflow of x^{2n} near the ends.
            let (c2n, s2n) = (c.powi(2 * n as i32), s.powi(2 * n as i32));
            x.push(s / c);
            t.push(c2n / (c2n + s2n));
            jac.push(1.0 / (c * c));
        }
        Grid { x, t, jac, h }
    }
    /// $\int_{\mathbb{R}} f\,dx$ (trapezoid in $\theta$).
    fn integral(&self, f: &[f64]) -> f64 {
        f.iter().zip(&self.jac).map(|(a, j)| a * j).sum::<f64>() * self.h
    }
    /// $F(x) = \int_{-\infty}^x f$, for $f$ with zero integral.
    fn antiderivative(&self, f: &[f64]) -> Vec<f64> {
        let m = f.len();
        let g: Vec<f64> = f.iter().zip(&self.jac).map(|(a, j)| a * j).collect();
        // Fourier coefficients in e^{2ikθ}, k = −m/2..m/2, by a direct DFT.
        let theta = |j: usize| -PI / 2.0 + (j as f64 + 0.5) * self.h;
        let ks: Vec<i64> = (0..m as i64)
            .map(|k| if k <= m as i64 / 2 { k } else { k - m as i64 })
            .collect();
        let coef: Vec<Complex64> = ks
            .iter()
            .map(|&k| {
                g.iter()
                    .enumerate()
                    .fold(Complex64::new(0.0, 0.0), |acc, (j, v)| {
                        acc + Complex64::from_polar(*v, -2.0 * k as f64 * theta(j))
                    })
                    / m as f64
            })
            .collect();
        let eval = |th: f64| -> f64 {
            ks.iter()
                .zip(&coef)
                .filter(|(&k, _)| k != 0 && 2 * k.unsigned_abs() as usize != m)
                .map(|(&k, c)| {
                    (c * Complex64::from_polar(1.0, 2.0 * k as f64 * th)
                        / Complex64::new(0.0, 2.0 * k as f64))
                    .re
                })
                .sum()
        };
        let f0 = eval(-PI / 2.0);
        (0..m).map(|j| eval(theta(j)) - f0).collect()
    }
}

fn orders(n: u32, nodes: usize) -> (f64, f64, f64) {
    let g = Grid::new(n, nodes);
    let nf = n as f64;
    let alpha = 6.0 / (4.0 * nf - 1.0);
    let m = g.x.len();
    let p0: Vec<f64> = (0..m).map(|i| alpha * g.x[i] * g.t[i].powi(2)).collect();
    let dp0: Vec<f64> = (0..m)
        .map(|i| alpha * ((1.0 - 4.0 * nf) * g.t[i].powi(2) + 4.0 * nf * g.t[i].powi(3)))
        .collect();
    let dp1: Vec<f64> = (0..m)
        .map(|i| -6.0 * g.t[i].powi(3) * p0[i] - 3.0 * g.t[i] * p0[i] * dp0[i])
        .collect();
    let p1 = g.antiderivative(&dp1);
    let t3: Vec<f64> = g.t.iter().map(|t| t.powi(3)).collect();
    let rest2: Vec<f64> = (0..m)
        .map(|i| {
            let t = g.t[i];
            -6.0 * t.powi(3) * p1[i]
                - 3.0 * t * (p0[i] * dp1[i] + p1[i] * dp0[i])
                - 3.0 * t * t * p0[i] * p0[i] * dp0[i]
        })
        .collect();
    let c2 = -g.integral(&rest2) / g.integral(&t3);
    let dp2: Vec<f64> = (0..m).map(|i| rest2[i] + c2 * t3[i]).collect();
    let p2 = g.antiderivative(&dp2);
    let dp3: Vec<f64> = (0..m)
        .map(|i| {
            let t = g.t[i];
            -6.0 * t.powi(3) * p2[i]
                - 3.0 * t * p0[i] * dp2[i]
                - (3.0 * t * p1[i] + 3.0 * t * t * p0[i] * p0[i]) * dp1[i]
                - (3.0 * t * p2[i] + 6.0 * t * t * p0[i] * p1[i] + t.powi(3) * p0[i].powi(3))
                    * dp0[i]
        })
        .collect();
    let c3 = -g.integral(&dp3) / g.integral(&t3);
    let dp3: Vec<f64> = (0..m).map(|i| dp3[i] + c3 * t3[i]).collect();
    let l2 = g.integral(&p2);
    let xdp3: Vec<f64> = (0..m).map(|i| -g.x[i] * dp3[i]).collect();
    (l2, g.integral(&xdp3), c2)
}

/// $L_2$, $L_3$, $C_2$ with nodes doubled from 64 until the bound on $L_3$ falls below
/// $10^{-10}|L_3|$ (or 2048 nodes are reached; the bound then says what was achieved).
pub fn higher_orders_adaptive(n: u32) -> HigherOrders {
    let mut nodes = 64;
    loop {
        let h = higher_orders(n, nodes);
        if h.lift3.error <= 1e-10 * h.lift3.value.abs() || nodes >= 2048 {
            return h;
        }
        nodes *= 2;
    }
}

/// $L_2$, $L_3$, $C_2$ with error bounds from $N = $ `nodes` against $2N$.
pub fn higher_orders(n: u32, nodes: usize) -> HigherOrders {
    let (l2a, l3a, c2a) = orders(n, nodes);
    let (l2b, l3b, c2b) = orders(n, 2 * nodes);
    let method = format!(
        "Fourier spectral in θ = arctan x, N = {} (error: change from N = {nodes})",
        2 * nodes
    );
    // Rounding floor: the sums run over O(N) terms of size O(|value| + 1).
    let floor = |v: f64| 1e-13 * (1.0 + v.abs());
    let est = |a: f64, b: f64| Estimate {
        value: b,
        error: (a - b).abs() + floor(b),
        method: method.clone(),
    };
    HigherOrders {
        lift2: est(l2a, l2b),
        lift3: est(l3a, l3b),
        load2: est(c2a, c2b),
    }
}
