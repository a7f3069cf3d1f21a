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
