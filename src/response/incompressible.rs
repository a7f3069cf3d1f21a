//! The bonded incompressible layer of relative thickness $\zeta = H_l/\sqrt{2h_0R}$ (paper §6).
//!
//! A line load on an incompressible layer bonded to a rigid base, free of shear on top, gives
//! (eq. 6.7 restricted to $k_y = 0$, in the scalings of eq. 6.10)
//! $$ \hat K(k) = \frac{2\pi}{|k|}\,\varphi(2\zeta|k|),\qquad
//!    \varphi(u) = \frac{\sinh u - u}{1 + u^2/2 + \cosh u}, $$
//! so that $C_i(\zeta) = L_1 = \pi^2\int_0^\infty k^3 e^{-2k}\varphi(2\zeta k)\,dk$.
//!
//! **Thick layer, $\zeta \to \infty$.** $\varphi \to 1$: the half-space, $C_i \to 3\pi^2/8$.
//! With $u = 2\zeta k$,
//! $C_i - \frac{3\pi^2}{8} = -\frac{\pi^2}{16\zeta^4}\int_0^\infty u^3 e^{-u/\zeta}[1-\varphi(u)]\,du$,
//! and expanding $e^{-u/\zeta}$,
//! $$ C_i \sim \frac{3\pi^2}{8} - \frac{\pi^2}{16}\sum_{j\ge0}\frac{(-1)^j m_{3+j}}{j!\,\zeta^{4+j}},\qquad
//!    m_n = \int_0^\infty u^n\,\frac{1 + u + u^2/2 + e^{-u}}{1 + u^2/2 + \cosh u}\,du , $$
//! i.e. $C_i = \frac{3\pi^2}{8}\left(1 - \frac{m_3/6}{\zeta^4}\right) + O(\zeta^{-5})$ with
//! $m_3/6 = 25.06\ldots$. (Replacing the denominator by $e^u/2$ and dropping $e^{-u}$ gives
//! $m_3 \approx 2\int u^3(1+u+u^2/2)e^{-u}du = 180$, the paper's $30/\zeta^4$.)
//!
//! **Thin layer, $\zeta \to 0$.** $\varphi(u) = \sum_{j\ge0} c_j u^{2j+3}$ with rational $c_j$
//! ($c_0 = 1/12$), so
//! $$ C_i \sim \pi^2\sum_{j\ge0} c_j\,\frac{(2j+6)!}{16}\,\zeta^{2j+3} = \frac{15\pi^2}{4}\zeta^3 - \frac{189\pi^2}{2}\zeta^5 + \dots $$
//! an asymptotic (divergent) series: $\varphi$ has poles at $u = \pm 1.478i$.
//!
//! **Numerics.** $\varphi$ is evaluated without overflow or cancellation: a Taylor series of
//! $\sinh u - u$ for $u < 2$, and for $u \ge 2$ the $e^{-u}$-scaled form
//! $\varphi = (1 - e^{-2u} - 2ue^{-u})/(1 + e^{-2u} + (2+u^2)e^{-u})$.

use super::{ParameterError, Response};
use crate::exact::Rational;
use crate::numeric::wavenumber::gauss_legendre_f64;
use crate::value::Estimate;
use std::f64::consts::PI;

/// An incompressible layer of relative thickness $\zeta$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IncompressibleLayer {
    zeta: f64,
}

impl Default for IncompressibleLayer {
    /// $\zeta = 1$, the paper's nonlinear example.
    fn default() -> Self {
        IncompressibleLayer { zeta: 1.0 }
    }
}

impl IncompressibleLayer {
    /// Refuses $\zeta$ outside [`IncompressibleLayer::ZETA`].
    pub fn new(zeta: f64) -> Result<Self, ParameterError> {
        Self::ZETA.check(zeta)?;
        Ok(IncompressibleLayer { zeta })
    }
    pub fn zeta(&self) -> f64 {
        self.zeta
    }
    /// $C_i(\zeta) = L_1$, with its error bound.
    pub fn lift_coefficient(&self) -> Estimate {
        self.first_order_lift()
    }
    /// $C_i(\zeta)$ where it is a normal `f64` ($\zeta \ge$ [`ZETA_MIN`]); below, the reason,
    /// with the value from the thin-layer law.
    pub fn checked_lift_coefficient(&self) -> Result<Estimate, BelowDoubleRange> {
        if self.zeta >= ZETA_MIN {
            Ok(self.lift_coefficient())
        } else {
            Err(BelowDoubleRange { zeta: self.zeta })
        }
    }
}

/// The thinnest layer with a numeric $C_i$: $C_i(10^{-100}) \approx 3.7\cdot10^{-299}$ is still a
/// normal `f64`; a thinner layer's $C_i \approx (15\pi^2/4)\zeta^3$ underflows to subnormals
/// (lost digits) and then to 0.
pub const ZETA_MIN: f64 = 1e-100;

/// $C_i(\zeta)$ for $\zeta <$ [`ZETA_MIN`] is too small for `f64` arithmetic.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("at ζ = {} the coefficient C_i(ζ) = (15π²/4)ζ³(1 − (126/5)ζ² + …) ≈ {} is too small for double precision: below ζ = {} the quadrature's values underflow (smallest normal double 2.2e-308) and digits would be lost, so no value with an error bound is given (L = C_i η at first order). Give ζ ≥ {} for a numeric value", crate::export::number(self.zeta), thin_law_text(self.zeta), crate::export::number(ZETA_MIN), crate::export::number(ZETA_MIN))]
pub struct BelowDoubleRange {
    pub zeta: f64,
}

/// $(15\pi^2/4)\zeta^3$ as `m.mme-N`, through its decimal logarithm (the value underflows `f64`).
fn thin_law_text(zeta: f64) -> String {
    let log10 = (15.0 * PI * PI / 4.0).log10() + 3.0 * zeta.log10();
    let exponent = log10.floor();
    let mantissa = 10f64.powf(log10 - exponent);
    format!("{mantissa:.2}e{exponent}")
}

/// $\varphi(u) = (\sinh u - u)/(1 + u^2/2 + \cosh u)$ for $u \ge 0$.
///
/// $0 \le \varphi(u) \le \min(1, u^3/12)$: the numerator $\sum_{n\ge1}u^{2n+1}/(2n+1)!$ is at most
/// $\frac{u^3}{12}$ times the denominator, term by term ($u^3$: $\frac16 = \frac{2}{12}$; $u^{2n+1}$,
/// $n \ge 2$: $\frac{1}{(2n+1)!} \le \frac{1}{12\,(2n-2)!}$ as $(2n+1)(2n)(2n-1) \ge 60$).
pub fn phi(u: f64) -> f64 {
    if u < 2.0 {
        // sinh u − u by its series: no cancellation.
        super::bonded_layer::sinh_minus_identity(u) / (1.0 + 0.5 * u * u + u.cosh())
    } else if u < 750.0 {
        let e = (-u).exp();
        (1.0 - e * e - 2.0 * u * e) / (1.0 + e * e + (2.0 + u * u) * e)
    } else {
        // 1 − φ < 3u²e^{−u} underflows, and u² itself may overflow (∞·0 would be NaN).
        1.0
    }
}

/// $1 - \varphi(u) = (1 + u + u^2/2 + e^{-u})/(1 + u^2/2 + \cosh u)$, scaled by $e^{-u}$ so that it
/// neither overflows nor cancels.
pub fn one_minus_phi(u: f64) -> f64 {
    if u >= 750.0 {
        // Below the smallest subnormal, and u² may overflow (∞·0 would be NaN).
        return 0.0;
    }
    let e = (-u).exp();
    2.0 * e * (1.0 + u + 0.5 * u * u + e) / (1.0 + e * e + (2.0 + u * u) * e)
}

impl Response for IncompressibleLayer {
    fn name(&self) -> String {
        format!(
            "incompressible layer ζ = {}, K̂ = 2πφ(2ζk)/k",
            crate::export::number(self.zeta)
        )
    }
    fn symbol(&self, k: f64) -> f64 {
        2.0 * PI * phi(2.0 * self.zeta * k) / k
    }
    fn scales(&self) -> Vec<f64> {
        // φ changes character at u = 2ζk ~ 1 and has poles at u = ±1.478i.
        vec![1.0 / (2.0 * self.zeta)]
    }
    fn symbol_bound_beyond(&self, k: f64) -> f64 {
        // 0 ≤ φ < 1.
        2.0 * PI / k
    }
    fn tail_bound(&self) -> f64 {
        // 0 ≤ φ(u) ≤ min(1, u³/12) (see [`phi`]), so |K̂| ≤ 2π/k and also
        // ≤ (2π/k)(2ζk)³/12 = (4π/3)ζ³k²: the second keeps the bound relative for thin layers.
        use crate::numeric::wavenumber::{moment4_tail, moment6_tail, K_MAX};
        let thick = 2.0 * PI / K_MAX * moment4_tail(K_MAX);
        let thin = 4.0 * PI / 3.0 * self.zeta.powi(3) * moment6_tail(K_MAX);
        thick.min(thin)
    }
}

/// The rational Taylor coefficients $c_0, c_1, \dots$ of $\varphi(u) = \sum_j c_j u^{2j+3}$.
pub fn phi_taylor(terms: usize) -> Vec<Rational> {
    // φ/u³ = N(v)/D(v), v = u²: N = Σ_{n≥0} v^n/(2n+3)!, D = 2 + v + Σ_{n≥2} v^n/(2n)!.
    let fact = |n: usize| (1..=n as i64).fold(Rational::one(), |a, i| &a * &Rational::from(i));
    let num: Vec<Rational> = (0..terms).map(|n| fact(2 * n + 3).recip()).collect();
    let den: Vec<Rational> = (0..terms)
        .map(|n| match n {
            0 => Rational::from(2),
            1 => Rational::one(),
            _ => fact(2 * n).recip(),
        })
        .collect();
    crate::exact::poly::series_quotient(&num, &den)
}

/// The thin-layer series $C_i \sim \pi^2\sum_j a_j\zeta^{2j+3}$: the rationals $a_j = c_j (2j+6)!/16$.
pub fn thin_series(terms: usize) -> Vec<Rational> {
    let fact = |n: usize| (1..=n as i64).fold(Rational::one(), |a, i| &a * &Rational::from(i));
    phi_taylor(terms)
        .into_iter()
        .enumerate()
        .map(|(j, c)| &(&c * &fact(2 * j + 6)) / &Rational::from(16))
        .collect()
}

/// $m_n = \int_0^\infty u^n[1 - \varphi(u)]\,du$, with an error estimate.
pub fn thick_moment(n: u32) -> Estimate {
    // 1 − φ ≤ 2e^{−u}(1 + u + u²/2 + 1) ≤ 2u²e^{−u} beyond u = 256.
    complement_moment(n, &one_minus_phi, "1 − φ(u)")
}

/// $\int_0^\infty u^n g(u)\,du$ for a kernel's complement $g = 1 - \varphi$ (named `what`), by
/// composite Gauss–Legendre on doubling panels up to $u = 256$, with an error estimate. The tail
/// bound beyond 256 assumes $0 \le g(u) \le 2u^2e^{-u}$ there (each caller states why).
pub(crate) fn complement_moment(n: u32, g: &dyn Fn(f64) -> f64, what: &str) -> Estimate {
    let rule40 = gauss_legendre_f64(40);
    let rule20 = gauss_legendre_f64(20);
    let mut edges = vec![0.0, 0.5];
    while *edges.last().unwrap() < 256.0 {
        let l = *edges.last().unwrap();
        edges.push(2.0 * l);
    }
    let f = |u: f64| u.powi(n as i32) * g(u);
    let (mut fine, mut diff, mut abs) = (0.0, 0.0, 0.0);
    for w in edges.windows(2) {
        let (mid, half) = (0.5 * (w[0] + w[1]), 0.5 * (w[1] - w[0]));
        let q =
            |r: &[(f64, f64)]| r.iter().map(|&(x, wt)| wt * f(mid + half * x)).sum::<f64>() * half;
        let (a, b) = (q(&rule40), q(&rule20));
        fine += a;
        abs += a.abs();
        diff += (a - b).abs();
    }
    // Tail beyond U = 256: g ≤ 2u²e^{−u} and ∫_U^∞ u^{n+2}e^{−u} ≤ 2U^{n+2}e^{−U}.
    let u = 256.0f64;
    let tail = 4.0 * u.powi(n as i32 + 2) * (-u).exp();
    Estimate::estimate(
        fine,
        diff + tail + 8.0 * f64::EPSILON * abs,
        format!("m_{n} = ∫₀^∞ u^{n} ({what}) du, composite Gauss–Legendre (error estimate: 40 against 20 points, plus a proved tail bound)"),
    )
}

/// The thick-layer expansion through $\zeta^{-(4+J)}$, $J$ = `extra`:
/// $C_i \approx \frac{3\pi^2}{8} - \frac{\pi^2}{16}\sum_{j=0}^{J}\frac{(-1)^j m_{3+j}}{j!\,\zeta^{4+j}}$.
pub fn thick_expansion(zeta: f64, extra: u32) -> f64 {
    thick_law(zeta, extra, &|n| thick_moment(n).value())
}

/// $\frac{3\pi^2}{8} - \frac{\pi^2}{16}\sum_{j=0}^{J}\frac{(-1)^j m_{3+j}}{j!\,\zeta^{4+j}}$ for the
/// moments $m_n$ of a kernel's complement (`moment(n)`), $J$ = `extra`.
pub(crate) fn thick_law(zeta: f64, extra: u32, moment: &dyn Fn(u32) -> f64) -> f64 {
    let mut s = 0.0;
    let mut fact = 1.0;
    for j in 0..=extra {
        if j > 0 {
            fact *= j as f64;
        }
        let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
        s += sign * moment(3 + j) / (fact * zeta.powi(4 + j as i32));
    }
    3.0 * PI * PI / 8.0 - PI * PI / 16.0 * s
}

/// The thin-layer expansion through $\zeta^{2J+3}$, $J$ = `extra`.
pub fn thin_expansion(zeta: f64, extra: usize) -> f64 {
    thin_series(extra + 1)
        .iter()
        .enumerate()
        .map(|(j, a)| a.to_f64() * zeta.powi(2 * j as i32 + 3))
        .sum::<f64>()
        * PI
        * PI
}

/// The layer's action on the grid engine's nodes (`numeric::grid_series`), for the moments of
/// order 2 and beyond.
///
/// $\hat K = \frac{2\pi}{|k|}\,\varphi(2\zeta|k|)$ is the half-space's symbol times
/// $\hat M = \varphi(2\zeta|k|) = 1 - \hat G$, so $K[p] = K_{hs}[p - G * p]$ with the smoothing
/// kernel $G(x) = g(|x|/2\zeta)/2\zeta$, $g(s) = \frac1\pi\int_0^\infty [1-\varphi(u)]\cos us\,du$.
/// $\hat G(0) = 1$, so $p - G*p$ has zero mean and the half-space's $\log Y$ drops out (it is
/// passed as 0). $g$ is smooth ($1 - \varphi$ decays like $u^2e^{-u}$) but not exponentially
/// decaying: $1 - \varphi(|u|) = 1 - \sum_j c_j|u|^{2j+3}$ is not analytic at $u = 0$, and each
/// $|u|^{2j+3}$ gives the tail term $-c_j\,\Gamma(2j+4)\cos(\pi(j+2))/(\pi s^{2j+4})$ (asymptotic;
/// the terms shrink like $((2j)^2/(1.478 s)^2)$ to $e^{-1.478s}$ at best). So $g$ is tabulated with
/// $g'$ on $[0, 20]$ (cubic Hermite, step 1/256, quadrature to $u = 50$) and taken from the first
/// ten tail terms beyond. The convolution is the grid's trapezoid sum in $\theta = \arctan x$,
/// $O(N^2)$: the engine's other operations are $O(N\log N)$, so $N \le 4096$ in practice.
#[derive(Clone, Debug)]
pub struct LayerOnGrid {
    zeta: f64,
    /// $g(j\delta)$, $g'(j\delta)$.
    table: Vec<(f64, f64)>,
    /// The tail: $g(s) \approx \sum_j t_j s^{-(2j+4)}$.
    tail: Vec<f64>,
}

/// Where the tabulated $g$ ends and the tail begins, and the table's step.
const TABLE_END: f64 = 20.0;
const TABLE_STEP: f64 = 1.0 / 256.0;

impl LayerOnGrid {
    pub fn new(layer: &IncompressibleLayer) -> LayerOnGrid {
        let rule = gauss_legendre_f64(20);
        // Nodes and weights·(1 − φ)/π on panels of width 1/4 up to u = 50 (1 − φ < 6e-19 there).
        let mut nodes: Vec<(f64, f64)> = Vec::new();
        let panels = 200;
        for i in 0..panels {
            let (a, b) = (i as f64 * 0.25, (i + 1) as f64 * 0.25);
            let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
            for &(x, w) in &rule {
                let u = mid + half * x;
                nodes.push((u, w * half * one_minus_phi(u) / PI));
            }
        }
        let count = (TABLE_END / TABLE_STEP).round() as usize;
        let table = (0..=count)
            .map(|j| {
                let s = j as f64 * TABLE_STEP;
                nodes.iter().fold((0.0, 0.0), |(g, dg), &(u, w)| {
                    let (sn, cs) = (u * s).sin_cos();
                    (g + w * cs, dg - w * u * sn)
                })
            })
            .collect();
        let fact = |n: usize| (1..=n).fold(1.0f64, |a, i| a * i as f64);
        let tail = phi_taylor(10)
            .iter()
            .enumerate()
            .map(|(j, c)| {
                // −c_j Γ(2j+4) cos(π(j+2))/π = −c_j (2j+3)! (−1)^j/π.
                let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
                -c.to_f64() * fact(2 * j + 3) * sign / PI
            })
            .collect();
        LayerOnGrid {
            zeta: layer.zeta(),
            table,
            tail,
        }
    }

    /// $g(s)$, $s \ge 0$.
    pub fn smoothing(&self, s: f64) -> f64 {
        if s >= TABLE_END {
            let v = 1.0 / (s * s);
            self.tail.iter().rev().fold(0.0, |a, t| a * v + t) * v * v
        } else {
            let r = s / TABLE_STEP;
            let j = (r.floor() as usize).min(self.table.len() - 2);
            let u = r - j as f64;
            let ((g0, d0), (g1, d1)) = (self.table[j], self.table[j + 1]);
            let (u2, u3) = (u * u, u * u * u);
            (2.0 * u3 - 3.0 * u2 + 1.0) * g0
                + (u3 - 2.0 * u2 + u) * TABLE_STEP * d0
                + (-2.0 * u3 + 3.0 * u2) * g1
                + (u3 - u2) * TABLE_STEP * d1
        }
    }
}

impl crate::response::GridResponse for LayerOnGrid {
    fn act_on_grid(
        &self,
        grid: &crate::numeric::grid_series::SpectralGrid,
        pressure: &[f64],
        slope: &[f64],
    ) -> Vec<f64> {
        let x = &grid.x;
        let n = x.len();
        let h = PI / n as f64;
        let scale = 1.0 / (2.0 * self.zeta);
        // (p − G*p)(x_i) = −∫G(x_i − y)[p(y) − p(x_i) − p′(x_i)(y − x_i)]dy, exactly, as ∫G = 1 and
        // G is even: the sum sees only the part of p that G actually smooths, so the coarse nodes
        // at large |x| (spacing π(1+x²)/N, wider than G's 2ζ) do not alias p itself. The same
        // for p′ with p″ from the spectral derivative.
        let curvature = grid.derivative(slope);
        let (mut p, mut dp) = (vec![0.0; n], vec![0.0; n]);
        let w: Vec<f64> = x.iter().map(|v| h * (1.0 + v * v)).collect();
        for i in 0..n {
            for j in i + 1..n {
                let d = x[j] - x[i];
                let gij = self.smoothing(d.abs() * scale) * scale;
                p[i] -= gij * (pressure[j] - pressure[i] - slope[i] * d) * w[j];
                dp[i] -= gij * (slope[j] - slope[i] - curvature[i] * d) * w[j];
                p[j] -= gij * (pressure[i] - pressure[j] + slope[j] * d) * w[i];
                dp[j] -= gij * (slope[i] - slope[j] + curvature[j] * d) * w[i];
            }
        }
        grid.half_space_from_slope(&p, &dp, 0.0)
    }
}

/// The layers whose order-2 moments the grid route reaches to its stated accuracy: below
/// $\zeta = 0.1$ the smoothing kernel (width $2\zeta$) is narrower than the nodes at moderate
/// $|x|$ and the refinement stalls (at $\zeta = 0.03$, $F_2$ still moves by $10^{-3}$ relatively
/// from $N = 2048$ to 4096); above $\zeta = 10$ the nodes' reach and the $N^{-5/2}$ rate break
/// down (at $\zeta = 300$ the values wander by 5%).
pub const FORCES_ZETA: (f64, f64) = (0.1, 10.0);

/// $\zeta$ outside [`FORCES_ZETA`] for the order-2 moments.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("--forces on the incompressible layer needs ζ in [{}, {}], not ζ = {}: its second-order drag and torque come from a grid convolution with the layer's smoothing kernel (width 2ζ), which does not converge to a stated accuracy outside that range (thinner layers approach the thin limit K = (4π/3)ζ³(−d²/dx²), whose F₂, I₂ scale as ζ⁶; thicker ones the half-space: asym derive soft-slider --forces)", crate::export::number(FORCES_ZETA.0), crate::export::number(FORCES_ZETA.1), crate::export::number(self.zeta))]
pub struct OutsideForcesRange {
    pub zeta: f64,
}

impl IncompressibleLayer {
    /// The second-order load moments $F_2$, $I_2$ and (a check: zero for this symmetric kernel)
    /// $A_2$ of the non-spinning cylinder, from the grid engine with [`LayerOnGrid`] at
    /// $N = 1024, 2048, 4096$, extrapolated at the measured rate $N^{-5/2}$ from the two finest;
    /// the error is the change from the extrapolation from the two coarsest, plus a rounding floor.
    pub fn second_order_moments(&self) -> Result<[Estimate; 3], OutsideForcesRange> {
        if !(FORCES_ZETA.0..=FORCES_ZETA.1).contains(&self.zeta) {
            return Err(OutsideForcesRange { zeta: self.zeta });
        }
        use crate::contact::DegenerateContact;
        use crate::numeric::grid_series::grid_loads;
        let action = LayerOnGrid::new(self);
        let at = |n: usize| {
            let l = grid_loads(&DegenerateContact::cylinder(), &action, 2, n).1;
            [l.form[2], l.inverse_gap[2], l.asymmetry[2]]
        };
        let (a, b, c) = (at(1024), at(2048), at(4096));
        let ratio = 2f64.powf(2.5) - 1.0;
        let one = |i: usize, name: &str| {
            let fine = c[i] + (c[i] - b[i]) / ratio;
            let coarse = b[i] + (b[i] - a[i]) / ratio;
            Estimate::estimate(
                fine,
                (fine - coarse).abs() + 1e-12 * (c[i].abs() + b[i].abs()),
                format!("{name} from the grid engine's second order with the layer as the half-space after a smoothing convolution, Fourier spectral in θ = arctan x, extrapolated from N = 2048 and 4096 at the measured rate N^(−5/2) (error: change from the extrapolation from N = 1024 and 2048, plus a rounding floor)"),
            )
        };
        Ok([one(0, "F₂"), one(1, "I₂"), one(2, "A₂")])
    }
}
