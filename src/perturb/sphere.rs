//! The sphere on a thin compressible (Winkler) layer at first order, and the axisymmetric
//! degenerate gaps $h_0 = 1 + r^{2n}$ (paper §10, Table 2 rows A and B, which give only "∼").
//!
//! With $x, y$ in units of the contact length, $h$ of $h_0$ and $p$ of the §2 pressure scale,
//! the steady Reynolds equation for sliding along $x$ is
//! $$ \nabla\cdot(h^3\nabla p) = -6\,\partial_x h,\qquad h = h_0(r) + \eta H[p],\quad r^2 = x^2 + y^2 , $$
//! and the lift is $L = \iint p\,dA = \sum_k L_k\eta^k$.
//!
//! **Order 0.** For $h_0 = 1 + r^{2n}$ try $p_0 = g(r)\cos\varphi$: the mode equation is
//! $\frac1r(rh_0^3g')' - h_0^3g/r^2 = -6h_0'$, and $g = a\,r/h_0^2$ gives
//! $a(-3h_0' - 2rh_0'') = -6h_0'$; with $rh_0'' = (2n-1)h_0'$, $a = 6/(4n+1)$:
//! $$ p_0 = \frac{6x}{(4n+1)(1 + r^{2n})^2} , $$
//! the three-dimensional twin of the paper's line-contact $6x/((4n-1)(1+x^{2n})^2)$ (at $n = 1$,
//! $p_0 = 6x/(5(1+r^2)^2)$). $L_0 = 0$ by symmetry.
//!
//! **Order 1, by an adjoint.** $p_1$ solves
//! $\nabla\cdot(h_0^3\nabla p_1) = -\nabla\cdot(3h_0^2h_1\nabla p_0) - 6\partial_xh_1$ with $h_1 = H[p_0]$. Let $q(r)$ solve $\nabla\cdot(h_0^3\nabla q) = 1$, i.e.
//! $q' = r/(2h_0^3)$; two integrations by parts (the boundary terms vanish as $p_1$ decays) give
//! $$ L_1 = \iint W\,h_1\,dA,\qquad W = 3h_0^2\nabla q\cdot\nabla p_0 + 6\,\partial_xq
//!   = \frac{12\,x\,[(n+1) + (1-2n)r^{2n}]}{(4n+1)(1+r^{2n})^4} , $$
//! a weight fixed by $h_0$ alone, for every linear response $H$. For the Winkler layer $h_1 = p_0$,
//! and with $u = r^{2n}$, $\int_0^\infty r^3(1+u)^{-6}u^j\,dr = \frac1{2n}B(s + j, 6 - s - j)$,
//! $s = 2/n$:
//! $$ L_1 = \frac{36\pi}{n(4n+1)^2}\,B(s, 6-s)\left[(n+1) + \frac{(1-2n)\,s}{5-s}\right],\qquad
//!    B(s, 6-s) = \frac{\pi\,(1-s)(2-s)(3-s)(4-s)(5-s)}{120\,\sin\pi s} , $$
//! a rational times $\pi^2\csc(2\pi/n)$ for $n \ge 3$ and a rational times $\pi$ for $n = 1, 2$
//! ($s$ an integer, $B$ rational): $L_1 = 12\pi/125$ at $n = 1$, $\pi/10$ at $n = 2$.
//!
//! **Dimensional lift.** With the sphere's paraboloid $h_0 + \rho^2/(2R)$, $\ell = \sqrt{2Rh_0}$,
//! $p_s = \mu V\ell/h_0^2$ and $\eta = H_lp_s/((2G+\lambda)h_0)$, the force is
//! $p_s\ell^2L_1\eta = 4L_1\,\mu^2V^2H_lR^2/((2G+\lambda)h_0^3) = \frac{48\pi}{125}\frac{\mu^2V^2H_lR^2}{(2G+\lambda)h_0^3}$,
//! Table 2 row A's powers with their prefactor. For $n \ge 2$, with §4's profile
//! $h_0 + \rho^{2n}/R^{2n-1}$ and $l^* = h_0^{1/2n}R^{1-1/2n}$, it is
//! $L_1\mu^2V^2H_lR^{4-2/n}h_0^{2/n-5}/(2G+\lambda)$: row B's powers.

use crate::domain::{DomainError, IntegerDomain};
use crate::exact::csc::PiCsc;
use crate::exact::Rational;

/// The sphere's first order on a Winkler layer for the gap $1 + r^{2n}$.
#[derive(Clone, Debug, PartialEq)]
pub struct SphereFirstOrder {
    pub n: u32,
    /// $a$ in $p_0 = a\,x/(1 + r^{2n})^2$: $6/(4n+1)$.
    pub pressure_coefficient: Rational,
    /// $L_1$, exact.
    pub lift1: PiCsc,
}

impl SphereFirstOrder {
    /// The exponent $n$ of $1 + r^{2n}$: as for the line contacts (their exact engine's range).
    pub const N: IntegerDomain = IntegerDomain::new(
        "n",
        "exponent n of the axisymmetric gap h0 = 1 + r^(2n)",
        1,
        200,
    );

    pub fn derive(n: u32) -> Result<SphereFirstOrder, DomainError> {
        Self::N.check(n)?;
        let ni = i64::from(n);
        let s = Rational::ratio(2, ni);
        let one = Rational::one();
        // (n + 1) + (1 − 2n)s/(5 − s).
        let bracket = &Rational::from(ni + 1)
            + &(&(&Rational::from(1 - 2 * ni) * &s) / &(&Rational::from(5) - &s));
        let prefactor = &Rational::ratio(36, ni * (4 * ni + 1) * (4 * ni + 1)) * &bracket;
        let lift1 = if s.is_integer() {
            // n = 1, 2: B(s, 6 − s) = Γ(s)Γ(6 − s)/5! is rational, L₁ a rational times π.
            let si = s.numer().to_i64().expect("s is 1 or 2");
            let fact = |k: i64| (1..=k).fold(Rational::one(), |a, i| &a * &Rational::from(i));
            let beta = &(&fact(si - 1) * &fact(5 - si)) / &fact(5);
            PiCsc::new(&prefactor * &beta, &Rational::ratio(1, 2))
        } else {
            // B(s, 6 − s) = π (1 − s)…(5 − s) csc(πs)/120: L₁ = q π² csc(πs).
            let product = (1..=5).fold(one.clone(), |a, i| &a * &(&Rational::from(i) - &s));
            let q = &(&prefactor * &product) / &Rational::from(120);
            PiCsc::with_pi_power(q, &s, 2)
        };
        Ok(SphereFirstOrder {
            n,
            pressure_coefficient: Rational::ratio(6, 4 * ni + 1),
            lift1,
        })
    }

    /// $g(r)$ of $p_0 = g(r)\cos\varphi$: $a\,r/(1 + r^{2n})^2$.
    pub fn pressure_mode(&self, r: f64) -> f64 {
        let h = 1.0 + r.powi(2 * self.n as i32);
        self.pressure_coefficient.to_f64() * r / (h * h)
    }

    /// The adjoint weight $W(r)/\cos\varphi = 12r[(n+1) + (1-2n)r^{2n}]/((4n+1)(1+r^{2n})^4)$.
    pub fn weight_mode(&self, r: f64) -> f64 {
        let n = self.n as f64;
        let u = r.powi(2 * self.n as i32);
        12.0 * r * ((n + 1.0) + (1.0 - 2.0 * n) * u) / ((4.0 * n + 1.0) * (1.0 + u).powi(4))
    }
}

impl SphereFirstOrder {
    /// $L_1$ from the direct problem rather than the adjoint: the $\cos 0\varphi$ mode $P_0$ of
    /// $p_1$ solves $\frac1r(rh_0^3P_0')' = S_0$, whose source integrates once in closed form,
    /// $rh_0^3P_0' = -3r(h_0^2gg'/2 + g)$, so $L_1 = 2\pi\int_0^\infty P_0\,r\,dr =
    /// \pi\int_0^\infty r^2(3h_0^2gg'/2 + 3g)/h_0^3\,dr$. Integrated by composite Gauss–Legendre
    /// on panels clustered at the wall $r = 1$ of $1 + r^{2n}$ (width $1/(2n)$) and doubling away
    /// from it, to $r = 10^4$; error: 40- against 20-point change plus the tail beyond (the
    /// integrand decays like $r^{3-10n}$) and a rounding floor. An estimate.
    pub fn direct_lift(&self) -> crate::value::Estimate {
        use crate::numeric::wavenumber::gauss_legendre_f64;
        let n = self.n as i32;
        let a = self.pressure_coefficient.to_f64();
        // In t = 1/(1 + r^(2n)) (ut = 1 − t), which neither overflows nor divides ∞ by ∞ where
        // r^(2n) leaves the f64 range: g = art², g′ = a(t³ − (4n − 1)(1 − t)t²).
        let integrand = |r: f64| {
            let t = 1.0 / (1.0 + r.powi(2 * n));
            let g = a * r * t * t;
            let dg = a * (t * t * t - (4.0 * self.n as f64 - 1.0) * (1.0 - t) * t * t);
            std::f64::consts::PI * r * r * (1.5 * g * dg * t + 3.0 * g * t * t * t)
        };
        let w = 1.0 / (2.0 * self.n as f64);
        let mut edges = vec![0.0, 1.0, 1e4];
        let mut d = w / 4.0;
        while d < 1.0 {
            edges.push(1.0 - d);
            d *= 2.0;
        }
        let mut d = w / 4.0;
        while 1.0 + d < 1e4 {
            edges.push(1.0 + d);
            d *= 2.0;
        }
        edges.sort_by(|x, y| x.total_cmp(y));
        edges.dedup();
        let (r40, r20) = (gauss_legendre_f64(40), gauss_legendre_f64(20));
        let (mut fine, mut diff, mut abs) = (0.0, 0.0, 0.0);
        for e in edges.windows(2) {
            let (mid, half) = (0.5 * (e[0] + e[1]), 0.5 * (e[1] - e[0]));
            let q = |rule: &[(f64, f64)]| {
                rule.iter()
                    .map(|&(x, wt)| wt * integrand(mid + half * x))
                    .sum::<f64>()
                    * half
            };
            let (f, c) = (q(&r40), q(&r20));
            fine += f;
            abs += f.abs();
            diff += (f - c).abs();
        }
        // Beyond 10⁴ the integrand is below π·3a·r^(3−10n)·(1 + …) ≤ 10 r^(−7): tail < 2e-24.
        let tail = 10.0 * 1e4f64.powi(-6) / 6.0;
        crate::value::Estimate::estimate(
            fine,
            diff + tail + 8.0 * f64::EPSILON * abs,
            "direct problem: L₁ = π∫₀^∞ r²(3h₀²gg′/2 + 3g)/h₀³ dr from the axisymmetric mode of p₁ (no adjoint), composite Gauss–Legendre clustered at r = 1 (error estimate: 40 against 20 points, plus the tail beyond r = 10⁴)",
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_exact_lift_is_the_direct_problem_s_for_every_n() {
        let one = SphereFirstOrder::derive(1).unwrap();
        assert_eq!(
            one.lift1,
            PiCsc::new(Rational::ratio(12, 125), &Rational::ratio(1, 2))
        );
        let two = SphereFirstOrder::derive(2).unwrap();
        assert_eq!(
            two.lift1,
            PiCsc::new(Rational::ratio(1, 10), &Rational::ratio(1, 2))
        );
        for n in [1, 2, 3, 4, 5, 7, 12, 50, 200] {
            let s = SphereFirstOrder::derive(n).unwrap();
            let exact = s.lift1.to_f64();
            let direct = s.direct_lift();
            assert!(
                (direct.value() - exact).abs() <= direct.error() + 1e-15 * exact,
                "n = {n}: {exact} vs {direct:?}"
            );
            assert!(
                (direct.value() / exact - 1.0).abs() < 1e-12,
                "n = {n}: {exact} vs {direct:?}"
            );
        }
        assert!(SphereFirstOrder::derive(0).is_err());
        assert!(SphereFirstOrder::derive(201).is_err());
    }
}

/// $K_0(t)$ for $t > 0$ by the trapezoidal rule on $K_0(t) = \int_0^\infty e^{-t\cosh u}\,du$: the
/// integrand is entire and decays in the strip $|\mathrm{Im}\,u| < \pi/2$, so a step $1/8$ leaves
/// $e^{-4\pi^2} \approx 10^{-17}$; for large $t$ it is a peak of width $1/\sqrt t$, which a step
/// $0.5/\sqrt t$ resolves to $e^{-2\pi^2/0.25} \approx 10^{-34}$. Summed until the terms underflow;
/// all terms are positive, no cancellation.
pub fn bessel_k0(t: f64) -> f64 {
    assert!(t > 0.0, "K₀({t}) needs t > 0");
    let h = 0.125f64.min(0.5 / t.sqrt());
    let mut sum = 0.5 * (-t).exp();
    let mut j = 1.0;
    loop {
        let e = t * (j * h).cosh();
        if e > 745.0 {
            break;
        }
        sum += (-e).exp();
        j += 1.0;
    }
    h * sum
}

/// The sphere's first-order lift for any radial symbol $\hat K(|\mathbf k|)$ of $h_1 = K[p_0]$
/// ($n = 1$): with the two-dimensional transforms of $p_0 = \frac65 x(1+r^2)^{-2}$ and of $W$,
/// $\hat f = -2\pi i\cos\theta_k\int_0^\infty \phi(r)r^2J_1(kr)\,dr$ for $f = x\,\phi(r)$ and
/// $\int_0^\infty r^2J_1(kr)(1+r^2)^{-m}dr = k^{m-1}K_{2-m}(k)/(2^{m-1}(m-1)!)$, Parseval gives
/// $\pi\int_0^\infty \hat K\,\Phi_W\Phi_p\,k\,dk$ with $\Phi_p = \frac35kK_0$ and
/// $\Phi_W = \frac{12}{5}(k^3K_2/16 - k^2K_1/8) = \frac{3}{20}k^3K_0$ ($K_2 = K_0 + 2K_1/k$), so
/// $$ L_1 = \frac{9\pi}{100}\int_0^\infty k^5K_0(k)^2\,\hat K(k)\,dk , $$
/// the three-dimensional twin of the line contact's $\frac\pi2\int_0^\infty k^4e^{-2k}\hat K\,dk$.
/// $\hat K = 1$ gives $\frac{9\pi}{100}\cdot\frac{16}{15} = \frac{12\pi}{125}$, the adjoint's value.
/// Composite Gauss–Legendre on the line contacts' panels; the tail beyond $k = 40$ is bounded by
/// $K_0(k) \le \sqrt{\pi/2k}\,e^{-k}$, i.e. by $\frac\pi2$ times `tail_2d`, a bound of
/// $\int_{40}^\infty k^4e^{-2k}|\hat K|\,dk$. An estimate (the rule difference is not a proof).
pub fn wavenumber_lift(
    symbol: &dyn Fn(f64) -> f64,
    scales: &[f64],
    tail_2d: f64,
    what: &str,
) -> crate::value::Estimate {
    use std::f64::consts::PI;
    let (v, e) = crate::numeric::wavenumber::panel_integral(
        &|k: f64| {
            let k0 = bessel_k0(k);
            k.powi(5) * k0 * k0 * symbol(k)
        },
        scales,
        0.5 * PI * tail_2d,
    );
    let c = 9.0 * PI / 100.0;
    crate::value::Estimate::estimate(
        c * v,
        c * e + 2.0 * f64::EPSILON * (c * v).abs(),
        format!("three-dimensional wavenumber integral L₁ = (9π/100)∫₀^∞ k⁵K₀(k)² K̂(k) dk ({what}), composite Gauss–Legendre (40 points per panel; error estimate: change from 20 points, plus the proved tail bound beyond k = 40)"),
    )
}

/// A sphere's $L_1$ too small for `f64` arithmetic (a layer thinner than about $10^{-100}$).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the sphere's L₁ for the {response} is {value:.1e}, below 1e-300: the quadrature's values underflow toward subnormal numbers and digits would be lost, so no value with an error estimate is given (thin layers follow L₁ ≈ (4/3)ζ³·648π/875 when incompressible, 4cζ/(1 + c)²·12π/125 when compressible, c = 1 − 2ν). Give a thicker layer")]
pub struct BelowDoubleRange {
    pub response: String,
    pub value: f64,
}

/// A linear response of the sphere's layer, by its radial symbol: $h_1 = K[p]$ with $\hat K$ a
/// function of $|\mathbf k|$ (the same per-mode response as the plane-strain layer).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SphereResponse {
    /// $\hat K = 1$ (thin compressible layer).
    Winkler,
    /// $\hat K = k^2$, $H = -\nabla^2 p$ (the thin incompressible limit).
    ThinIncompressible,
    /// $\hat K = 2/k$, $H = \frac1\pi\iint p/|\mathbf r - \mathbf r'|\,dA'$ (Boussinesq).
    HalfSpace,
    /// $\hat K = \frac2k\varphi(2\zeta k)$.
    Incompressible(crate::response::IncompressibleLayer),
    /// $\hat K = \frac2kF(2\zeta k;\nu)$.
    Bonded(crate::response::BondedLayer),
}

impl SphereResponse {
    /// The response's word on the command line (`--response half-space`).
    pub fn word(&self) -> &'static str {
        match self {
            SphereResponse::Winkler => "winkler",
            SphereResponse::ThinIncompressible => "thin-incompressible",
            SphereResponse::HalfSpace => "half-space",
            SphereResponse::Incompressible(_) => "incompressible",
            SphereResponse::Bonded(_) => "bonded-layer",
        }
    }
    pub fn name(&self) -> String {
        match self {
            SphereResponse::Winkler => "Winkler layer, K̂ = 1".into(),
            SphereResponse::ThinIncompressible => "thin incompressible layer, K̂ = k²".into(),
            SphereResponse::HalfSpace => "half-space, K̂ = 2/k".into(),
            SphereResponse::Incompressible(l) => format!(
                "incompressible layer ζ = {}, K̂ = 2φ(2ζk)/k",
                crate::export::number(l.zeta())
            ),
            SphereResponse::Bonded(l) => format!(
                "bonded layer ζ = {}, ν = {}, K̂ = 2F(2ζk)/k",
                crate::export::number(l.zeta()),
                crate::export::number(l.nu())
            ),
        }
    }
    /// $L_1$ by the wavenumber integral.
    pub fn lift(&self) -> crate::value::Estimate {
        use crate::numeric::wavenumber::{moment4_tail, moment6_tail, K_MAX};
        use crate::response::Response;
        use std::f64::consts::PI;
        let what = self.name();
        match self {
            SphereResponse::Winkler => wavenumber_lift(&|_| 1.0, &[], moment4_tail(K_MAX), &what),
            SphereResponse::ThinIncompressible => {
                wavenumber_lift(&|k| k * k, &[], moment6_tail(K_MAX), &what)
            }
            SphereResponse::HalfSpace => {
                wavenumber_lift(&|k| 2.0 / k, &[], 2.0 / K_MAX * moment4_tail(K_MAX), &what)
            }
            // The line contact's symbols are 2π/k times the same ratio: divide by π.
            SphereResponse::Incompressible(l) => wavenumber_lift(
                &|k| l.symbol(k) / PI,
                &l.scales(),
                l.tail_bound() / PI,
                &what,
            ),
            SphereResponse::Bonded(l) => wavenumber_lift(
                &|k| l.symbol(k) / PI,
                &l.scales(),
                l.tail_bound() / PI,
                &what,
            ),
        }
    }
    /// $L_1$ where it is safely a normal `f64` (at least
    /// [`crate::response::bonded_layer::MIN_LIFT`], as for the line contacts); below, the reason.
    pub fn checked_lift(&self) -> Result<crate::value::Estimate, BelowDoubleRange> {
        let l = self.lift();
        if l.value().abs() >= crate::response::bonded_layer::MIN_LIFT {
            Ok(l)
        } else {
            Err(BelowDoubleRange {
                response: self.name(),
                value: l.value(),
            })
        }
    }
    /// $L_1$ exactly where the integral is a Gamma-function product:
    /// $\int_0^\infty t^{\lambda-1}K_0(t)^2dt = 2^{\lambda-3}\Gamma(\lambda/2)^4/\Gamma(\lambda)$ gives
    /// $12\pi/125$ ($\lambda = 6$), $648\pi/875$ ($\lambda = 8$) and, with
    /// $\Gamma(5/2)^4 = 81\pi^2/256$, $243\pi^3/25600$ for the half-space ($\lambda = 5$).
    pub fn exact_lift(&self) -> Option<crate::exact::PiMultiple> {
        use crate::exact::PiMultiple;
        match self {
            SphereResponse::Winkler => Some(PiMultiple::new(Rational::ratio(12, 125), 1)),
            SphereResponse::ThinIncompressible => {
                Some(PiMultiple::new(Rational::ratio(648, 875), 1))
            }
            SphereResponse::HalfSpace => Some(PiMultiple::new(Rational::ratio(243, 25600), 3)),
            _ => None,
        }
    }
}

#[cfg(test)]
mod wavenumber_tests {
    use super::*;
    use crate::response::{BondedLayer, IncompressibleLayer};

    #[test]
    // The references are quoted to the digits they were computed with.
    #[allow(clippy::excessive_precision)]
    fn bessel_k0_matches_reference_values() {
        // Reference values (mpmath besselk at 25 digits, rounded to 17).
        for (t, k0) in [
            (1e-6, 13.931442073626419),
            (0.1, 2.4270690247020166),
            (1.0, 0.42102443824070833),
            (10.0, 1.7780062316167652e-5),
            (100.0, 4.6566282291759020e-45),
        ] {
            let v = bessel_k0(t);
            // A few ulps: the sum of up to thousands of positive terms.
            assert!((v / k0 - 1.0).abs() < 2e-15, "K₀({t}) = {v} vs {k0}");
        }
    }

    #[test]
    fn the_wavenumber_lift_is_the_exact_one_for_every_closed_form() {
        for r in [
            SphereResponse::Winkler,
            SphereResponse::ThinIncompressible,
            SphereResponse::HalfSpace,
        ] {
            let exact = r.exact_lift().unwrap().to_f64();
            let w = r.lift();
            assert!(
                (w.value() - exact).abs() <= w.error() + 1e-15 * exact,
                "{}: {exact} vs {w:?}",
                r.name()
            );
            assert!(
                (w.value() / exact - 1.0).abs() < 1e-13,
                "{}: {exact} vs {w:?}",
                r.name()
            );
        }
        // And the adjoint's closed form for the Winkler sphere.
        let adjoint = SphereFirstOrder::derive(1).unwrap().lift1.to_f64();
        assert!((SphereResponse::Winkler.lift().value() / adjoint - 1.0).abs() < 1e-13);
    }

    #[test]
    fn the_layers_reach_their_limits() {
        let hs = SphereResponse::HalfSpace.exact_lift().unwrap().to_f64();
        let thin = SphereResponse::ThinIncompressible
            .exact_lift()
            .unwrap()
            .to_f64();
        let winkler = SphereResponse::Winkler.exact_lift().unwrap().to_f64();
        let inc = |z: f64| {
            SphereResponse::Incompressible(IncompressibleLayer::new(z).unwrap())
                .lift()
                .value()
        };
        // Thick: the half-space; thin: (2/k)(2ζk)³/12 = (4/3)ζ³k², the thin limit times (4/3)ζ³.
        assert!((inc(1e4) / hs - 1.0).abs() < 1e-10);
        let z = 1e-4;
        assert!((inc(z) / (4.0 / 3.0 * z.powi(3) * thin) - 1.0).abs() < 1e-6);
        // The bonded layer: the incompressible one at ν = 1/2; Winkler 4cζ/(1 + c)² for thin ones.
        let bonded = |z: f64, nu: f64| {
            SphereResponse::Bonded(BondedLayer::new(z, nu).unwrap())
                .lift()
                .value()
        };
        assert!((bonded(0.7, 0.5) / inc(0.7) - 1.0).abs() < 1e-13);
        let c = 1.0 - 2.0 * 0.3;
        assert!(
            (bonded(z, 0.3) / (4.0 * c * z / ((1.0 + c) * (1.0 + c)) * winkler) - 1.0).abs() < 1e-6
        );
        assert!((bonded(1e4, 0.3) / hs - 1.0).abs() < 1e-10);
    }
}
