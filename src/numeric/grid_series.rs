//! The grid engine: the order-by-order expansion of $h^3p' = C - 6h$ in the softness $\eta$,
//! to any order, for any contact $h_0$ and any linear response $K$ that acts on a grid.
//!
//! This is the same recursion as the exact engine ([`crate::perturb::thin_layer`]), in floating
//! point on samples: with $h = h_0 + \sum_{k\ge1}\eta^k h_k$, $h_k = K[p_{k-1}]$, $t = 1/h_0$ and
//! $h = g/t$, $g = 1 + \sum_{k\ge1}\eta^k g_k$, $g_k = t\,h_k$, the equation reads
//! $g^3 p' = C t^3 - 6t^2 g$, and order $k$ is
//! $$ p_k' = C_k t^3 - 6t^2 g_k - \sum_{j=1}^{k} G_j\,p_{k-j}',\qquad g_0 = G_0 = 1, $$
//! with $G = g^3$ by J.C.P. Miller's recurrence $kG_k = \sum_{j=1}^k (4j-k)\,g_j G_{k-j}$.
//! $C_k$ is fixed by solvability ($\int p_k'\,dx = 0$) and $p_k$ is the decaying
//! antiderivative; $L_k = \int p_k\,dx = -\int x\,p_k'\,dx$ (by parts: $x p_k \to 0$).
//!
//! ## The grid
//! With $x = \tan\theta$ every term is a $\pi$-periodic function of $\theta$, sampled at the $N$
//! midpoints $\theta_j = -\frac\pi2 + (j+\frac12)\frac\pi N$ ($N$ a power of 2) and handled in its
//! Fourier series in $e^{2ik\theta}$ by the radix-2 FFT of `numeric::fft`: integrals over the line are
//! trapezoid sums of $f\sec^2\theta$, antiderivatives divide the coefficients of $f\sec^2\theta$
//! by $2ik$. For a contact $h_0 = 1 + x^{2n}$ and a response that keeps the terms smooth
//! (Winkler) the convergence is spectral; the half-space's $\log(1+x^2)$ terms are only finitely
//! smooth at $\theta = \pm\frac\pi2$, so there it is algebraic (fast: they come with high powers
//! of $\cos\theta$).
//!
//! ## The seams
//! A contact enters only through $t = 1/h_0$ at the nodes ([`GridContact`]); a response only
//! through its action on grid samples ([`GridResponse`]), which receives $p_k$ and the pointwise
//! $p_k'$: the half-space action needs $p'$ to keep its rounding at the level of the samples
//! ([`SpectralGrid::half_space_from_slope`]). This module implements them for
//! $h_0 = 1 + x^{2n}$ ([`DegenerateContact`]) and for [`GridKernel`] and every response with a
//! [`GridResponse`] (Winkler, the half-space, the thin incompressible layer).

use super::fft::fft;
use crate::contact::DegenerateContact;
use num_complex::Complex64;
use std::f64::consts::PI;

/// Samples of smooth $\pi$-periodic functions of $\theta = \arctan x$ at the midpoint nodes,
/// with the FFT operations of the spectral method.
#[derive(Clone, Debug)]
pub struct SpectralGrid {
    pub(crate) n: usize,
    /// The node spacing $\pi/N$ (the trapezoid weight).
    h: f64,
    pub(crate) x: Vec<f64>,
    /// $1/(1+x^2) = \cos^2\theta$: the parabolic contact's $t$, and the profile through which
    /// the half-space kernel splits off the mean of a pressure.
    pub(crate) t: Vec<f64>,
    /// $dx/d\theta = \sec^2\theta$.
    sec2: Vec<f64>,
    /// $\log(1+x^2) = -2\log|\cos\theta|$.
    log_gap: Vec<f64>,
    /// Wavenumber of FFT slot $m$ (in $e^{2ik\theta}$), the Nyquist slot as 0.
    wave: Vec<i64>,
    /// $e^{2ik\theta_0} = (-1)^k e^{i\pi k/N}$ for slot $m$, the phase reduced exactly.
    shift: Vec<Complex64>,
}

impl SpectralGrid {
    /// `n` midpoint nodes; `n` must be a power of 2, at least 4.
    pub fn new(n: usize) -> SpectralGrid {
        assert!(
            n.is_power_of_two() && n >= 4,
            "the θ grid needs a power of 2 ≥ 4 nodes, not {n}"
        );
        let h = PI / n as f64;
        let mut g = SpectralGrid {
            n,
            h,
            x: Vec::with_capacity(n),
            t: Vec::with_capacity(n),
            sec2: Vec::with_capacity(n),
            log_gap: Vec::with_capacity(n),
            wave: Vec::with_capacity(n),
            shift: Vec::with_capacity(n),
        };
        for j in 0..n {
            let th = -PI / 2.0 + (j as f64 + 0.5) * h;
            let (s, c) = th.sin_cos();
            g.x.push(s / c);
            g.t.push(c * c);
            g.sec2.push(1.0 / (c * c));
            g.log_gap.push(-2.0 * c.abs().ln());
        }
        let ni = n as i64;
        for m in 0..ni {
            let k = if 2 * m == ni {
                0
            } else if 2 * m < ni {
                m
            } else {
                m - ni
            };
            g.wave.push(k);
            let s = if k % 2 == 0 { 1.0 } else { -1.0 };
            g.shift
                .push(Complex64::from_polar(s, PI * (k as f64 / n as f64)));
        }
        g
    }
    pub fn len(&self) -> usize {
        self.n
    }
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }
    /// The nodes $x_j = \tan\theta_j$.
    pub fn nodes(&self) -> &[f64] {
        &self.x
    }
    /// Coefficients $c_k$ of $f = \sum_k c_k e^{2ik\theta}$ (slot order of the FFT), the
    /// Nyquist coefficient dropped.
    fn coefficients(&self, f: &[f64]) -> Vec<Complex64> {
        let mut a: Vec<Complex64> = f.iter().map(|&v| Complex64::new(v, 0.0)).collect();
        fft(&mut a, false);
        // θ_j = −π/2 + (j + ½)h: e^{−2ikθ_j} = (−1)^k e^{−iπk/N} e^{−2πijk/N}.
        let scale = 1.0 / self.n as f64;
        for (m, c) in a.iter_mut().enumerate() {
            *c *= self.shift[m].conj() * scale;
        }
        a[self.n / 2] = Complex64::new(0.0, 0.0);
        a
    }
    /// Values at the nodes of $\sum_k c_k e^{2ik\theta}$, less its value at $\theta = \pm\pi/2$
    /// ($x = \pm\infty$, one point of the circle): the function normalised to vanish there.
    fn values_vanishing_at_infinity(&self, c: &[Complex64]) -> Vec<f64> {
        let end: f64 = c
            .iter()
            .zip(&self.wave)
            .map(|(v, k)| if k % 2 == 0 { v.re } else { -v.re })
            .sum();
        self.values_less(c, end)
    }
    /// Values at the nodes of $\sum_k c_k e^{2ik\theta}$, less `end`.
    fn values_less(&self, c: &[Complex64], end: f64) -> Vec<f64> {
        let mut a: Vec<Complex64> = c.iter().zip(&self.shift).map(|(v, s)| v * s).collect();
        fft(&mut a, true);
        a.iter().map(|v| v.re - end).collect()
    }
    /// $\int_{\mathbb R} f\,dx$ (trapezoid in $\theta$).
    pub fn integral(&self, f: &[f64]) -> f64 {
        f.iter().zip(&self.sec2).map(|(a, j)| a * j).sum::<f64>() * self.h
    }
    /// $-\int_{\mathbb R} x\,f\,dx$: the lift $\int p\,dx$ from $f = p'$.
    pub fn moment(&self, f: &[f64]) -> f64 {
        -f.iter()
            .zip(&self.sec2)
            .zip(&self.x)
            .map(|((a, j), x)| a * j * x)
            .sum::<f64>()
            * self.h
    }
    /// $F = \int_{-\infty}^x f\,dx$ for $f$ of zero integral.
    pub fn antiderivative(&self, f: &[f64]) -> Vec<f64> {
        let g: Vec<f64> = f.iter().zip(&self.sec2).map(|(a, j)| a * j).collect();
        let mut c = self.coefficients(&g);
        for (v, &k) in c.iter_mut().zip(&self.wave) {
            *v = if k == 0 {
                Complex64::new(0.0, 0.0)
            } else {
                *v / Complex64::new(0.0, 2.0 * k as f64)
            };
        }
        self.values_vanishing_at_infinity(&c)
    }
    /// $df/dx = \cos^2\theta\,df/d\theta$ (spectral in $\theta$).
    pub fn derivative(&self, f: &[f64]) -> Vec<f64> {
        let mut c = self.coefficients(f);
        for (v, &k) in c.iter_mut().zip(&self.wave) {
            *v *= Complex64::new(0.0, 2.0 * k as f64);
        }
        self.values_less(&c, 0.0)
            .into_iter()
            .zip(&self.t)
            .map(|(d, c2)| d * c2)
            .collect()
    }
    /// The trigonometric interpolant of the samples `f` at the point `x` (off the nodes: to
    /// compare grids whose nodes differ).
    pub fn interpolate(&self, f: &[f64], x: f64) -> f64 {
        let c = self.coefficients(f);
        let th = x.atan();
        c.iter()
            .zip(&self.wave)
            .map(|(v, &k)| (v * Complex64::from_polar(1.0, 2.0 * k as f64 * th)).re)
            .sum()
    }
    /// The Hilbert transform on the line, $\frac1\pi\,\mathrm{p.v.}\!\int F(y)/(x-y)\,dy$: the
    /// conjugate function on the circle (the Cayley map $x = \tan\theta$ sends the upper
    /// half-plane to the disc with $w = -e^{2i\theta}$), $\mathcal H \to -i\,\mathrm{sgn}\,k$,
    /// normalised to vanish at $x = \pm\infty$.
    pub fn hilbert(&self, f: &[f64]) -> Vec<f64> {
        let mut c = self.coefficients(f);
        for (v, &k) in c.iter_mut().zip(&self.wave) {
            *v *= Complex64::new(0.0, -(k.signum() as f64));
        }
        self.values_vanishing_at_infinity(&c)
    }
    /// The half-space kernel $K_Y[f](x) = \int f(x')\log\frac{Y}{(x-x')^2}dx'$ at the nodes, from
    /// $f$ alone (for a function given by its samples; the expansion uses
    /// [`SpectralGrid::half_space_from_slope`], whose rounding does not grow with $N$).
    ///
    /// For a zero-mean $f = F'$, $K[f] = -2\pi\,\mathcal H[F]$ (symbol $2\pi/|k|$); in the
    /// coefficients of $f\sec^2\theta$ the antiderivative ($1/2ik$) and the conjugate function
    /// ($-i\,\mathrm{sgn}\,k$) combine to $-2\pi\cdot(-1/2|k|) = \pi/|k|$, one FFT each way. A mean
    /// $\mu$ is split off through $K_Y[t] = \pi\log Y - \pi\log(1+x^2)$, $t = 1/(1+x^2)$.
    pub fn half_space(&self, f: &[f64], log_y: f64) -> Vec<f64> {
        let mu = self.integral(f);
        // (f − μt/π)·sec²θ = f sec²θ − μ/π.
        let g: Vec<f64> = f
            .iter()
            .zip(&self.sec2)
            .map(|(v, j)| v * j - mu / PI)
            .collect();
        let mut c = self.coefficients(&g);
        for (v, &k) in c.iter_mut().zip(&self.wave) {
            *v = if k == 0 {
                Complex64::new(0.0, 0.0)
            } else {
                *v * (PI / k.unsigned_abs() as f64)
            };
        }
        self.values_vanishing_at_infinity(&c)
            .into_iter()
            .zip(&self.log_gap)
            .map(|(kv, lg)| kv + mu * (log_y - lg))
            .collect()
    }
}

impl SpectralGrid {
    /// $K_Y[p]$ from $p$ and $p'$ at the nodes, for $p$ decaying faster than $1/x$.
    ///
    /// Same operator as [`SpectralGrid::half_space`], arranged so that rounding is not amplified:
    /// there the coefficients of $p\sec^2\theta$ carry the absolute rounding of $p$ (from its own
    /// antiderivative) times $\sec^2\theta \sim N^2$ at the end nodes, an error $\sim\epsilon N\log N$
    /// in every value of $K_Y[p]$ that then compounds from order to order (measured: $10^{-10}$
    /// in $K_Y[p_0]$ at $N = 16384$, $4\cdot10^{-8}$ in $C_3$, which vanishes). By parts, the
    /// decaying antiderivative of the zero-mean part $p - \mu t/\pi$ is
    /// $$ F = x\,p - A,\qquad A = \int_{-\infty}^x \big(x'p' + \mu t/\pi\big)\,dx',\qquad \mu = \int p = -\int x\,p', $$
    /// where $x\,p'\sec^2\theta$ is as accurate as the pointwise $p'$; and $K_Y[p] = -2\pi\,\mathcal H[F]
    /// + \mu(\log Y - \log(1+x^2))$ with the conjugate function acting on values, no Jacobian.
    pub fn half_space_from_slope(&self, p: &[f64], dp: &[f64], log_y: f64) -> Vec<f64> {
        let mu = self.moment(dp);
        // (x p' + μt/π)·sec²θ = x p' sec²θ + μ/π.
        let g: Vec<f64> = dp
            .iter()
            .zip(&self.sec2)
            .zip(&self.x)
            .map(|((v, j), x)| x * v * j + mu / PI)
            .collect();
        let mut c = self.coefficients(&g);
        for (v, &k) in c.iter_mut().zip(&self.wave) {
            *v = if k == 0 {
                Complex64::new(0.0, 0.0)
            } else {
                *v / Complex64::new(0.0, 2.0 * k as f64)
            };
        }
        let a = self.values_vanishing_at_infinity(&c);
        let f: Vec<f64> = p
            .iter()
            .zip(&self.x)
            .zip(&a)
            .map(|((p, x), a)| x * p - a)
            .collect();
        // The conjugate function of F at θ = ±π/2, which the line's H[F] subtracts to vanish
        // at x = ±∞. As the series' value there it weighs F near the ends by x ~ N, and F's
        // rounding there (that of x·p) becomes an offset ~εN² in every value; as an integral it
        // is (1/π)∫F x t dx = −(1/2π)∫(p − μt/π) log(1+x²) dx (by parts, F′ = p − μt/π)
        // = (1/2π)∫p′Ψ dx + (μ/π) log 2 with Ψ′ = log(1+x²), Ψ = x log(1+x²) − 2x + 2 arctan x
        // (by parts again; ∫t log(1+x²) dx = 2π log 2): a sum of the pointwise p′.
        let psi: Vec<f64> = self
            .x
            .iter()
            .zip(&self.log_gap)
            .map(|(x, lg)| x * lg - 2.0 * x + 2.0 * x.atan())
            .collect();
        // Known limit: for a pressure with an x⁻² tail (any nonzero mean) p′Ψ sec²θ grows like
        // log x at the ends, and this sum converges only like 1/N: `end`, a constant, is off
        // by O(1/N) (3e-2 at N = 256 for p = t). A constant in h_k is absorbed by C_k and drops
        // from L_k by parity, so the lifts are unaffected; the pointwise gap is not. Subtracting
        // the tail exactly fails for the slider's own orders, whose tails carry log x / x².
        let weighted: Vec<f64> = dp.iter().zip(&psi).map(|(a, b)| a * b).collect();
        let end = self.integral(&weighted) / (2.0 * PI) + mu / PI * std::f64::consts::LN_2;
        let mut c = self.coefficients(&f);
        for (v, &k) in c.iter_mut().zip(&self.wave) {
            *v *= Complex64::new(0.0, -(k.signum() as f64));
        }
        self.values_less(&c, end)
            .into_iter()
            .zip(&self.log_gap)
            .map(|(hv, lg)| -2.0 * PI * hv + mu * (log_y - lg))
            .collect()
    }
}

/// What the grid engine needs of a contact: $t = 1/h_0$ at the nodes.
pub trait GridContact {
    /// $t = 1/h_0(x_j)$, computed without overflow at the far nodes.
    fn inverse_gap(&self, grid: &SpectralGrid) -> Vec<f64>;
}

// t = 1/(1 + r) with r = x^{2n}, or r/(1 + r) with r = x^{−2n} beyond |x| = 1: no overflow.
impl GridContact for DegenerateContact {
    fn inverse_gap(&self, grid: &SpectralGrid) -> Vec<f64> {
        let two_n = 2 * self.n() as i32;
        grid.x
            .iter()
            .map(|&x| {
                if x.abs() <= 1.0 {
                    1.0 / (1.0 + x.powi(two_n))
                } else {
                    let r = x.recip().powi(two_n);
                    r / (1.0 + r)
                }
            })
            .collect()
    }
}

pub use crate::response::GridResponse;

/// The responses with a grid action here.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GridKernel {
    /// $K_Y$ with the given $\log Y$.
    HalfSpace { log_y: f64 },
    /// $K[p] = p$: the thin layer, whose exact series checks the order equations.
    Winkler,
}

impl GridResponse for GridKernel {
    fn act_on_grid(&self, grid: &SpectralGrid, pressure: &[f64], slope: &[f64]) -> Vec<f64> {
        match *self {
            GridKernel::HalfSpace { log_y } => grid.half_space_from_slope(pressure, slope, log_y),
            GridKernel::Winkler => pressure.to_vec(),
        }
    }
}

/// The expansion through order $K$ on one grid: $p_k$, $p_k'$ at the nodes, $L_k$ and $C_k$
/// for $k = 0..=K$.
#[derive(Clone, Debug)]
pub struct GridSeries {
    /// The nodes $x_j$.
    pub nodes: Vec<f64>,
    /// $p_k(x_j)$.
    pub pressure: Vec<Vec<f64>>,
    /// $p_k'(x_j)$.
    pub slope: Vec<Vec<f64>>,
    /// $L_k = -\int x\,p_k'\,dx$.
    pub lift: Vec<f64>,
    /// $C_k$.
    pub load: Vec<f64>,
}

impl GridSeries {
    /// The highest order $K$.
    pub fn order(&self) -> usize {
        self.lift.len() - 1
    }
}

/// The expansion of $h^3p' = C - 6h$, $h = h_0 + \eta K[p]$, through $\eta^{K}$ (`order`) on
/// `nodes` (a power of 2) midpoint nodes in $\theta = \arctan x$.
pub fn grid_series(
    contact: &(impl GridContact + ?Sized),
    response: &(impl GridResponse + ?Sized),
    order: usize,
    nodes: usize,
) -> GridSeries {
    let grid = SpectralGrid::new(nodes);
    series_on(&grid, contact, response, order)
}

/// [`grid_series`] on a given grid.
pub fn series_on(
    grid: &SpectralGrid,
    contact: &(impl GridContact + ?Sized),
    response: &(impl GridResponse + ?Sized),
    order: usize,
) -> GridSeries {
    let m = grid.len();
    let t = contact.inverse_gap(grid);
    let t2: Vec<f64> = t.iter().map(|v| v * v).collect();
    let t3: Vec<f64> = t2.iter().zip(&t).map(|(a, b)| a * b).collect();
    let w3 = grid.integral(&t3);
    // g_j (j ≥ 1) and G_j (j ≥ 0) of g = 1 + Σ η^j g_j, G = g³; index 0 of `g` is unused.
    let mut g: Vec<Vec<f64>> = vec![Vec::new()];
    let mut cube: Vec<Vec<f64>> = vec![vec![1.0; m]];
    let mut out = GridSeries {
        nodes: grid.x.clone(),
        pressure: Vec::with_capacity(order + 1),
        slope: Vec::with_capacity(order + 1),
        lift: Vec::with_capacity(order + 1),
        load: Vec::with_capacity(order + 1),
    };
    for k in 0..=order {
        // rest = −6t² g_k − Σ_{j=1}^{k} G_j p'_{k−j}   (g_0 = 1).
        let mut rest: Vec<f64> = if k == 0 {
            t2.iter().map(|v| -6.0 * v).collect()
        } else {
            let h = response.act_on_grid(grid, &out.pressure[k - 1], &out.slope[k - 1]);
            let gk: Vec<f64> = h.iter().zip(&t).map(|(a, b)| a * b).collect();
            g.push(gk);
            // Miller: k G_k = Σ_{j=1}^{k} (4j − k) g_j G_{k−j}.
            let mut gcube = vec![0.0; m];
            for (j, gj) in g.iter().enumerate().skip(1) {
                let w = (4 * j) as f64 - k as f64;
                for ((c, a), b) in gcube.iter_mut().zip(gj).zip(&cube[k - j]) {
                    *c += w * a * b;
                }
            }
            let kf = k as f64;
            gcube.iter_mut().for_each(|c| *c /= kf);
            cube.push(gcube);
            let mut rest: Vec<f64> = g[k].iter().zip(&t2).map(|(a, b)| -6.0 * a * b).collect();
            for (j, cj) in cube.iter().enumerate().skip(1) {
                for ((r, a), b) in rest.iter_mut().zip(cj).zip(&out.slope[k - j]) {
                    *r -= a * b;
                }
            }
            rest
        };
        let c = -grid.integral(&rest) / w3;
        rest.iter_mut().zip(&t3).for_each(|(r, b)| *r += c * b);
        out.lift.push(grid.moment(&rest));
        out.load.push(c);
        out.pressure.push(grid.antiderivative(&rest));
        out.slope.push(rest);
    }
    out
}

/// The load moments of a grid series at $\omega = 0$, per order $k = 0..=K$ (the inputs of
/// [`crate::forces`]): $F_k = \int h_b'p_k\,dx$, $I_k = [\eta^k]\int dx/h$,
/// $A_k = [\eta^k]\,\eta\int K[P]'P\,dx$.
#[derive(Clone, Debug, PartialEq)]
pub struct GridLoads {
    pub form: Vec<f64>,
    pub inverse_gap: Vec<f64>,
    pub asymmetry: Vec<f64>,
}

/// The load moments of `series` (computed on `grid` for `contact` and `response`).
///
/// - $F_k = \int h_b'p_k = -\int (h_b - 1)\,p_k'$ (by parts; $\int p_k' = 0$), with
///   $h_b - 1 = (1 - t)/t$ and the pointwise $p_k'$, so no derivative of the samples is taken;
/// - $1/h = t/g$ with $g = 1 + \sum_j\eta^j g_j$, $g_j = t\,h_j$, $h_j = K[p_{j-1}]$ (the action once
///   more): $r = 1/g$ by $r_0 = 1$, $r_k = -\sum_{j=1}^k g_jr_{k-j}$, and $I_k = \int t\,r_k$;
/// - $A_k = \sum_{j=0}^{k-1}\int h_{j+1}'p_{k-1-j} = -\sum_j\int h_{j+1}\,p_{k-1-j}'$ (by parts: $h$
///   grows at most like $\log x$, $p$ decays like $x^{-3}$ or faster).
pub fn loads_on(
    grid: &SpectralGrid,
    contact: &(impl GridContact + ?Sized),
    response: &(impl GridResponse + ?Sized),
    series: &GridSeries,
) -> GridLoads {
    let t = contact.inverse_gap(grid);
    let order = series.order();
    let raised: Vec<f64> = t.iter().map(|v| (1.0 - v) / v).collect();
    let form = series
        .slope
        .iter()
        .map(|s| {
            let f: Vec<f64> = s.iter().zip(&raised).map(|(a, b)| -a * b).collect();
            grid.integral(&f)
        })
        .collect();
    // h_j (index j ≥ 1), g_j = t h_j.
    let h: Vec<Vec<f64>> = std::iter::once(Vec::new())
        .chain(
            (1..=order)
                .map(|j| response.act_on_grid(grid, &series.pressure[j - 1], &series.slope[j - 1])),
        )
        .collect();
    let g: Vec<Vec<f64>> = h
        .iter()
        .map(|hj| hj.iter().zip(&t).map(|(a, b)| a * b).collect())
        .collect();
    let m = grid.len();
    let mut r: Vec<Vec<f64>> = vec![vec![1.0; m]];
    for k in 1..=order {
        let mut rk = vec![0.0; m];
        for j in 1..=k {
            for ((v, a), b) in rk.iter_mut().zip(&g[j]).zip(&r[k - j]) {
                *v -= a * b;
            }
        }
        r.push(rk);
    }
    let inverse_gap = r
        .iter()
        .map(|rk| {
            let f: Vec<f64> = rk.iter().zip(&t).map(|(a, b)| a * b).collect();
            grid.integral(&f)
        })
        .collect();
    let asymmetry = (0..=order)
        .map(|k| {
            (0..k)
                .map(|j| {
                    let f: Vec<f64> = h[j + 1]
                        .iter()
                        .zip(&series.slope[k - 1 - j])
                        .map(|(a, b)| -a * b)
                        .collect();
                    grid.integral(&f)
                })
                .sum()
        })
        .collect();
    GridLoads {
        form,
        inverse_gap,
        asymmetry,
    }
}

/// The load moments through order `order` on `nodes` nodes: [`grid_series`] and [`loads_on`].
pub fn grid_loads(
    contact: &(impl GridContact + ?Sized),
    response: &(impl GridResponse + ?Sized),
    order: usize,
    nodes: usize,
) -> (GridSeries, GridLoads) {
    let grid = SpectralGrid::new(nodes);
    let s = series_on(&grid, contact, response, order);
    let l = loads_on(&grid, contact, response, &s);
    (s, l)
}
