//! The bonded compressible layer: a layer of thickness $H_l$ and Poisson ratio $\nu$ bonded to a
//! rigid base, free of shear on top (plane strain). It spans every regime between the paper's
//! limits: the Winkler layer (§3) as $kH_l \to 0$ for $\nu < 1/2$, the incompressible layer (§6)
//! at $\nu = 1/2$ for every $kH_l$, and the half-space (§5) as $kH_l \to \infty$.
//!
//! ## The symbol
//! Navier's equations $G\nabla^2\mathbf u + (\lambda + G)\nabla(\nabla\cdot\mathbf u) = 0$ in
//! $-H_l < z < 0$, with $\mathbf u = 0$ on the base, $\sigma_{xz} = 0$ and $\sigma_{zz} = -p$ on
//! top, give for $p = \hat p\,e^{ikx}$ the surface deflection $w = \hat C(k)\,\hat p$ with
//! $$ \hat C(k) = \frac{1-\nu}{G\,|k|}\,F(2|k|H_l),\qquad
//!    F(s) = \frac{\kappa\sinh s - s}{\kappa\cosh s + s^2/2 + (1 + \kappa^2)/2},\qquad \kappa = 3 - 4\nu . $$
//! (Checked against a direct solve of Navier's equations by Chebyshev collocation,
//! [`crate::numeric::elastic_layer`], which shares nothing with this closed form.)
//! With $x$ in units of $\ell = \sqrt{2h_0R}$ and $p$ in the §2 scale, the gap is
//! $h = 1 + x^2 + \eta K[p]$ with
//! $$ \hat K(k) = \frac{2\pi}{|k|}\,F(2\zeta|k|),\qquad \zeta = \frac{H_l}{\ell},\qquad
//!    \eta = \frac{(1-\nu)\,\mu VR}{\pi G h_0^2} , $$
//! so that at $\nu = 1/2$ ($\kappa = 1$, $F = \varphi$) it is the paper's incompressible kernel
//! and softness exactly, and as $\zeta \to \infty$ ($F \to 1$) the half-space's $2\pi/|k|$.
//!
//! ## Limits of $C_b(\zeta, \nu) = L_1 = \pi^2\int_0^\infty k^3e^{-2k}F(2\zeta k)\,dk$
//! Write $c = 1 - 2\nu \in [0, 3)$, so $\kappa = 1 + 2c$. $F$ is odd in $s$ with rational Taylor
//! coefficients in $c$, $F = \sum_j f_j s^{2j+1}$, $f_0 = c/(1+c)^2$; term by term
//! $$ C_b \sim \pi^2\sum_{j\ge0} f_j\,\frac{(2j+4)!}{16}\,\zeta^{2j+1}
//!    = \frac{3\pi^2}{8}\,\frac{(1-2\nu)\,\zeta}{(1-\nu)^2} + O(\zeta^3) , $$
//! whose first term is the Winkler layer's $3\pi/8$ times its softness: $\eta\hat K \to
//! \eta\,\pi(1-2\nu)\zeta/(1-\nu)^2 = \sqrt2\,\mu VH_lR^{1/2}/((\lambda+2G)h_0^{5/2})$, the §3
//! softness. The next term is the incompressible one ($f_1 = 1/12$ at $c = 0$); the two are equal
//! at the crossover $\zeta_\times = \sqrt{|a_0/a_1|}$, $\zeta_\times \approx \sqrt{2(1-2\nu)/5}$ for
//! $\nu \to 1/2$ ($a_0 \approx 3c/2$, $a_1 \approx 15/4$): a layer is "thin" in the Winkler sense only for $\zeta \ll \zeta_\times$
//! (Chandler & Vella 2020's compressibility condition). Thick: as for the incompressible
//! layer, $C_b \sim \frac{3\pi^2}{8} - \frac{\pi^2}{16}\left(m_3/\zeta^4 - m_4/\zeta^5 + \dots\right)$
//! with $m_n = \int_0^\infty u^n[1 - F(u)]\,du$.
//!
//! ## Bounds used for the error
//! $0 \le F(s) \le 1$ ($\kappa \ge 1$ and $\sinh < \cosh$), and
//! $F(s) \le \frac{c\,s}{(1+c)^2} + \frac{s^3}{6}$: the denominator is at least
//! $\kappa + (1+\kappa^2)/2 = 2(1+c)^2$ and at least $\kappa\cosh s$, while
//! $\sinh s - s \le \frac{s^3}{6}\cosh s$ term by term. So $C_b \le 3\pi^2/8$ for every layer.
//!
//! ## Numerics
//! The numerator is evaluated as $2cs + \kappa(\sinh s - s)$, both terms non-negative, with
//! $\sinh s - s$ from its series for $s < 2$: no cancellation, even for $\nu \to 1/2$ where $c$
//! is tiny. For $s \ge 2$, numerator and denominator are scaled by $2e^{-s}$ (no overflow).

use super::incompressible::complement_moment;
use super::{ParameterError, Response};
use crate::exact::Rational;
use crate::value::Estimate;
use std::f64::consts::PI;

/// A compressible layer of relative thickness $\zeta$ and Poisson ratio $\nu$, bonded to a
/// rigid base.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BondedLayer {
    zeta: f64,
    nu: f64,
    /// $c = 1 - 2\nu$, kept separately so that a ratio typed close to 1/2 keeps its digits.
    compressibility: f64,
}

impl Default for BondedLayer {
    /// $\zeta = 1$, $\nu = 0.3$.
    fn default() -> Self {
        BondedLayer {
            zeta: 1.0,
            nu: 0.3,
            compressibility: 1.0 - 2.0 * 0.3,
        }
    }
}

impl BondedLayer {
    /// Refuses $\zeta$ outside [`BondedLayer::ZETA`] or $\nu$ outside [`BondedLayer::NU`].
    /// $1 - 2\nu$ is formed in `f64` (exact for $\nu \ge 1/4$).
    pub fn new(zeta: f64, nu: f64) -> Result<Self, ParameterError> {
        Self::ZETA.check(zeta)?;
        Self::NU.check(nu)?;
        Ok(BondedLayer {
            zeta,
            nu,
            compressibility: 1.0 - 2.0 * nu,
        })
    }
    /// From the exact Poisson ratio (a decimal as typed): $\nu$ and $1 - 2\nu$ each correctly
    /// rounded, so that $\nu = 0.49999999999999999$ (whose `f64` is 1/2) keeps $1 - 2\nu = 2\cdot10^{-17}$.
    pub fn with_exact_ratio(zeta: f64, nu: &Rational) -> Result<Self, ParameterError> {
        Self::ZETA.check(zeta)?;
        let c = &Rational::one() - &(&Rational::from(2) * nu);
        // −1 < ν ≤ 1/2 ⇔ 0 ≤ c < 3, decided exactly (ν's f64 may round onto an end).
        if c.is_negative() || c >= Rational::from(3) {
            return Err(crate::domain::DomainError {
                symbol: Self::NU.symbol,
                what: Self::NU.what,
                value: nu.to_string(),
                accepted: Self::NU.accepted(),
            });
        }
        Ok(BondedLayer {
            zeta,
            nu: nu.to_f64(),
            compressibility: c.to_f64(),
        })
    }
    pub fn zeta(&self) -> f64 {
        self.zeta
    }
    pub fn nu(&self) -> f64 {
        self.nu
    }
    /// $c = 1 - 2\nu$.
    pub fn compressibility(&self) -> f64 {
        self.compressibility
    }
    /// $C_b(\zeta, \nu) = L_1$, with its error estimate.
    pub fn lift_coefficient(&self) -> Estimate {
        self.first_order_lift()
    }
    /// $C_b$ where it is safely a normal `f64` (at least [`MIN_LIFT`]); below, the reason.
    pub fn checked_lift_coefficient(&self) -> Result<Estimate, BelowDoubleRange> {
        let c = self.lift_coefficient();
        if c.value() >= MIN_LIFT {
            Ok(c)
        } else {
            Err(BelowDoubleRange {
                zeta: self.zeta,
                nu: self.nu,
                value: c.value(),
            })
        }
    }
}

/// The smallest coefficient given a value: $C_b(10^{-100}, 1/2) \approx 3.7\cdot10^{-299}$ is
/// above it, as for the incompressible layer; below, the quadrature's smallest samples are
/// subnormal and digits would be lost.
pub const MIN_LIFT: f64 = 1e-300;

/// $C_b(\zeta, \nu)$ below [`MIN_LIFT`] is too small for `f64` arithmetic.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("at ζ = {}, ν = {} the coefficient C_b(ζ, ν) ≈ {:.1e} is below {}: the quadrature's values underflow toward subnormal numbers (smallest normal double 2.2e-308) and digits would be lost, so no value with an error estimate is given (thin layers follow C_b ≈ (3π²/8)(1 − 2ν)ζ/(1 − ν)² + (15π²/4)ζ³ near ν = 1/2). Give a thicker layer", crate::export::number(self.zeta), crate::export::number(self.nu), self.value, crate::export::number(MIN_LIFT))]
pub struct BelowDoubleRange {
    pub zeta: f64,
    pub nu: f64,
    pub value: f64,
}

/// $\sinh s - s$ for $0 \le s < 2$ by its series $s^3\sum_n s^{2n}/(2n+3)!$ (16 terms reach
/// $2^{32}/35! \approx 4\cdot10^{-31}$ relative).
pub(crate) fn sinh_minus_identity(s: f64) -> f64 {
    let v = s * s;
    let (mut term, mut sum) = (1.0 / 6.0, 0.0);
    for n in 0..16 {
        sum += term;
        term *= v / (((2 * n + 4) * (2 * n + 5)) as f64);
    }
    s * v * sum
}

/// $F(s) = (\kappa\sinh s - s)/(\kappa\cosh s + s^2/2 + (1+\kappa^2)/2)$ for $s \ge 0$ and
/// $c = 1 - 2\nu \in [0, 3)$, $\kappa = 1 + 2c$.
pub fn compliance_ratio(s: f64, c: f64) -> f64 {
    let kappa = 1.0 + 2.0 * c;
    let constant = 1.0 + 2.0 * c + 2.0 * c * c;
    if s < 2.0 {
        let numerator = 2.0 * c * s + kappa * sinh_minus_identity(s);
        numerator / (kappa * s.cosh() + 0.5 * s * s + constant)
    } else if s < 750.0 {
        let e = (-s).exp();
        (kappa * (1.0 - e * e) - 2.0 * s * e)
            / (kappa * (1.0 + e * e) + (s * s + 2.0 * constant) * e)
    } else {
        // 1 − F < 2s²e^{−s} underflows, and s² may overflow (∞·0 would be NaN).
        1.0
    }
}

/// $1 - F(s) = (\kappa e^{-s} + s + s^2/2 + (1+\kappa^2)/2)/(\kappa\cosh s + s^2/2 + (1+\kappa^2)/2)$,
/// scaled by $2e^{-s}$ so that it neither overflows nor cancels.
pub fn one_minus_compliance_ratio(s: f64, c: f64) -> f64 {
    if s >= 750.0 {
        return 0.0;
    }
    let kappa = 1.0 + 2.0 * c;
    let constant = 1.0 + 2.0 * c + 2.0 * c * c;
    let e = (-s).exp();
    2.0 * e * (kappa * e + s + 0.5 * s * s + constant)
        / (kappa * (1.0 + e * e) + (s * s + 2.0 * constant) * e)
}

impl Response for BondedLayer {
    fn name(&self) -> String {
        format!(
            "bonded layer ζ = {}, ν = {}, K̂ = 2πF(2ζk)/k",
            crate::export::number(self.zeta),
            crate::export::number(self.nu)
        )
    }
    fn symbol(&self, k: f64) -> f64 {
        2.0 * PI * compliance_ratio(2.0 * self.zeta * k, self.compressibility) / k
    }
    fn scales(&self) -> Vec<f64> {
        // F changes character at s = 2ζk ~ 1 (the zeros of its denominator are at |s| ≳ 1.4).
        vec![1.0 / (2.0 * self.zeta)]
    }
    fn symbol_bound_beyond(&self, k: f64) -> f64 {
        2.0 * PI / k
    }
    fn tail_bound(&self) -> f64 {
        // |K̂| ≤ 2π/k, and ≤ (2π/k)(c·2ζk/(1+c)² + (2ζk)³/6) = 4πcζ/(1+c)² + (8π/3)ζ³k²: the
        // second keeps the bound relative for thin layers.
        use crate::numeric::wavenumber::{moment4_tail, moment6_tail, K_MAX};
        let c = self.compressibility;
        let thick = 2.0 * PI / K_MAX * moment4_tail(K_MAX);
        let thin = 4.0 * PI * c * self.zeta / ((1.0 + c) * (1.0 + c)) * moment4_tail(K_MAX)
            + 8.0 * PI / 3.0 * self.zeta.powi(3) * moment6_tail(K_MAX);
        thick.min(thin)
    }
}

/// The Taylor coefficients $f_0, f_1, \dots$ of $F(s) = \sum_j f_j s^{2j+1}$ at Poisson ratio $\nu$.
pub fn compliance_taylor(nu: &Rational, terms: usize) -> Vec<Rational> {
    // F/s = N(v)/D(v), v = s²: N = 2c + κ Σ_{n≥1} v^n/(2n+1)!,
    // D = 2(1+c)² + (1+c) v + κ Σ_{n≥2} v^n/(2n)!, with c = 1 − 2ν and κ = 1 + 2c.
    let one = Rational::one();
    let two = Rational::from(2);
    let c = &one - &(&two * nu);
    let kappa = &one + &(&two * &c);
    let fact = |n: usize| (1..=n as i64).fold(Rational::one(), |a, i| &a * &Rational::from(i));
    let num: Vec<Rational> = (0..terms)
        .map(|n| match n {
            0 => &two * &c,
            _ => &kappa / &fact(2 * n + 1),
        })
        .collect();
    let one_plus_c = &one + &c;
    let den: Vec<Rational> = (0..terms)
        .map(|n| match n {
            0 => &two * &(&one_plus_c * &one_plus_c),
            1 => one_plus_c.clone(),
            _ => &kappa / &fact(2 * n),
        })
        .collect();
    crate::exact::poly::series_quotient(&num, &den)
}

/// The thin-layer series $C_b \sim \pi^2\sum_j a_j\zeta^{2j+1}$: the rationals $a_j = f_j(2j+4)!/16$.
pub fn thin_series(nu: &Rational, terms: usize) -> Vec<Rational> {
    let fact = |n: usize| (1..=n as i64).fold(Rational::one(), |a, i| &a * &Rational::from(i));
    compliance_taylor(nu, terms)
        .into_iter()
        .enumerate()
        .map(|(j, f)| &(&f * &fact(2 * j + 4)) / &Rational::from(16))
        .collect()
}

/// $m_n(\nu) = \int_0^\infty u^n[1 - F(u)]\,du$, with an error estimate (the thick-layer
/// coefficients).
pub fn thick_moment(n: u32, compressibility: f64) -> Estimate {
    // 1 − F ≤ 2e^{−u}(κ e^{−u} + u + u²/2 + 1 + 2c + 2c²) ≤ 2u²e^{−u} beyond u = 256 (κ < 7,
    // 1 + 2c + 2c² < 25).
    complement_moment(
        n,
        &|u| one_minus_compliance_ratio(u, compressibility),
        "1 − F(u)",
    )
}

/// The thick-layer expansion through $\zeta^{-(4+J)}$, $J$ = `extra`.
pub fn thick_expansion(zeta: f64, compressibility: f64, extra: u32) -> f64 {
    super::incompressible::thick_law(zeta, extra, &|n| thick_moment(n, compressibility).value())
}

/// The crossover thickness $\zeta_\times = (a_0/|a_j|)^{1/2j}$ where the Winkler term $a_0\zeta$ of
/// the thin series equals its first correction $a_j\zeta^{2j+1}$ ($j = 1$ but at $\nu = 0$, where
/// $a_1 = 0$ and $j = 2$); `None` at $\nu = 1/2$ (no Winkler term).
pub fn crossover(nu: &Rational) -> Option<f64> {
    let a = thin_series(nu, 4);
    if a[0].is_zero() {
        return None;
    }
    let (j, aj) = a.iter().enumerate().skip(1).find(|(_, c)| !c.is_zero())?;
    Some((&a[0] / aj).abs().to_f64().powf(1.0 / (2 * j) as f64))
}
