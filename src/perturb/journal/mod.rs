//! The journal bearing (paper §9): a conforming, periodic contact, exactly.
//!
//! Dimensionless, with the outer centre at $(\varepsilon_x, \varepsilon_z)$ from the inner one,
//! $$\partial_\theta\bigl(6h + h^3\partial_\theta p\bigr) = 0,\qquad
//!   h = 1 + \varepsilon_x\cos\theta + \varepsilon_z\sin\theta + \eta\,p,\qquad
//!   p(\theta + 2\pi) = p(\theta),\qquad \int_0^{2\pi} p\,d\theta = 0.$$
//! Integrated once, $h^3 p' = C - 6h$; periodicity $\int_0^{2\pi}p'\,d\theta = 0$ fixes the
//! load constant $C$, volume conservation fixes the constant in $p$. The force the film
//! exerts on the inner cylinder is
//! $$\mathbf F = -\int_0^{2\pi} p\,(\cos\theta, \sin\theta)\,d\theta
//!   = \int_0^{2\pi} p'\,(\sin\theta, -\cos\theta)\,d\theta.$$
//! The problem is invariant under rotation, so $(\varepsilon_x, \varepsilon_z) = \varepsilon
//! (\cos\varphi, \sin\varphi)$ is the case $\varepsilon_z = 0$ turned by $\varphi$; and
//! $(\eta, p(\theta)) \mapsto (-\eta, -p(-\theta))$ maps solutions to solutions, so at
//! $\varepsilon_z = 0$ the force along the line of centres, $F_x$, is odd in $\eta$ and the
//! Sommerfeld force $F_z$ is even.
//!
//! **Rigid.** With $h_0 = 1 + \varepsilon\cos\theta$ every integral is one of
//! $I_m = \int_0^{2\pi} h_0^{-m}\,d\theta = 2\pi\,Q_{m-1}(\varepsilon^2)\,(1-\varepsilon^2)^{-(2m-1)/2}$,
//! $Q_n(u) = s^nP_n(1/s)$, $s^2 = 1-u$ ($P_n$ Legendre), or
//! $J_m = \int_0^{2\pi} h_0^{-m}\cos\theta\,d\theta = (I_{m-1} - I_m)/\varepsilon$. So
//! $C_0 = 6I_2/I_3$ and $F_{z,0} = 6J_2 - C_0J_3$ exactly.
//!
//! **First order.** $p_1' = C_1h_0^{-3} + p_0\,(12h_0^{-3} - 3C_0h_0^{-4})$, and
//! $\sin\theta\,(12h_0^{-3} - 3C_0h_0^{-4}) = -p_0''/\varepsilon$, so
//! $$C_j = F_{x,1} = \int_0^{2\pi} p_1'\sin\theta\,d\theta = -\frac1\varepsilon\int_0^{2\pi} p_0p_0''\,d\theta
//!   = \frac1\varepsilon\int_0^{2\pi}(p_0')^2\,d\theta = \frac{C_0^2I_6 - 12C_0I_5 + 36I_4}{\varepsilon}:$$
//! the horizontal elastic force is the rigid film's dissipation-like integral divided by
//! $\varepsilon$ — algebraic in $\varepsilon$.
//! [`series::SmallEccentricitySeries`] derives the same quantities with no closed-form
//! integral and no adjoint identity, as an exact check.

pub mod ball;
pub mod eccentricity;
pub mod series;
pub mod shape;
pub mod sommerfeld;
pub mod stored;
pub mod surd;
pub mod trig;

pub use eccentricity::{ClassError, EccentricityFunction};
pub use series::SmallEccentricitySeries;
pub use sommerfeld::{HigherOrders, RationalPoint, TFunction, TorqueOrders, SOMMERFELD_T};
pub use surd::{Quadratic, SurdSum};
pub use trig::TrigPoly;

use crate::exact::{Poly, Rational};
use crate::numeric::dd::Dd;

/// $Q_n(u) = s^n P_n(1/s)$ with $s^2 = 1 - u$, by
/// $(n+1)Q_{n+1} = (2n+1)Q_n - n(1-u)Q_{n-1}$, $Q_0 = Q_1 = 1$.
pub fn legendre_q(n: u32) -> Poly {
    let one_minus_u = Poly::from_i64(&[1, -1]);
    let (mut prev, mut cur) = (Poly::from_i64(&[1]), Poly::from_i64(&[1]));
    if n == 0 {
        return prev;
    }
    for k in 1..n {
        let k = k as i64;
        let next = cur
            .scale(&Rational::from(2 * k + 1))
            .sub(&one_minus_u.mul(&prev).scale(&Rational::from(k)))
            .scale(&Rational::ratio(1, k + 1));
        prev = cur;
        cur = next;
    }
    cur
}

/// $I_m = \int_0^{2\pi}(1+\varepsilon\cos\theta)^{-m}\,d\theta = 2\pi\,Q_{m-1}(\varepsilon^2)/(1-\varepsilon^2)^{(2m-1)/2}$ ($I_0 = 2\pi$).
pub fn gap_integral(m: u32) -> EccentricityFunction {
    if m == 0 {
        return EccentricityFunction::constant(Rational::from(2), 1);
    }
    EccentricityFunction::new(
        1,
        0,
        legendre_q(m - 1).scale(&Rational::from(2)),
        Vec::new(),
        2 * m as i32 - 1,
    )
}

/// $J_m = \int_0^{2\pi}\cos\theta\,(1+\varepsilon\cos\theta)^{-m}\,d\theta = (I_{m-1} - I_m)/\varepsilon$, $m \ge 2$
/// ($J_1 = 2\pi(1 - 1/\sqrt{1-\varepsilon^2})/\varepsilon$ mixes root parities and leaves the class).
pub fn gap_cos_integral(m: u32) -> Result<EccentricityFunction, ClassError> {
    assert!(m >= 1, "J_m needs m ≥ 1");
    Ok(gap_integral(m - 1).sub(&gap_integral(m))?.div_eps(1))
}

/// The rigid journal bearing and its first elastic correction, exactly, at $\varepsilon_z = 0$,
/// as functions of $\varepsilon = \varepsilon_x$. Index $k$ is the order in $\eta$.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct JournalBearing {
    /// $C_0$, $C_1$.
    pub load_constant: [EccentricityFunction; 2],
    /// $F_{x,0} = 0$, $F_{x,1} = C_j(\varepsilon)$: the force along the line of centres.
    pub force_x: [EccentricityFunction; 2],
    /// $F_{z,0}$ (Sommerfeld), $F_{z,1} = 0$: the force across it.
    pub force_z: [EccentricityFunction; 2],
}

impl JournalBearing {
    pub fn derive() -> Result<Self, ClassError> {
        let i = gap_integral;
        let six = Rational::from(6);
        let c0 = i(2).div(&i(3))?.scale(&six);
        let fz0 = gap_cos_integral(2)?
            .scale(&six)
            .sub(&c0.mul(&gap_cos_integral(3)?))?;
        // ∫(p₀')² = C₀² I₆ − 12 C₀ I₅ + 36 I₄.
        let dissipation = c0
            .mul(&c0)
            .mul(&i(6))
            .sub(&c0.mul(&i(5)).scale(&Rational::from(12)))?
            .add(&i(4).scale(&Rational::from(36)))?;
        let lift = dissipation.div_eps(1);
        // By the η-parity of the problem C₁ = F_{z,1} = F_{x,0} = 0: p₀ is odd in θ and
        // 12h₀⁻³ − 3C₀h₀⁻⁴ even, so ∫p₁' = C₁I₃ and ∫p₁' cos θ = C₁J₃.
        let zero = EccentricityFunction::zero();
        Ok(JournalBearing {
            load_constant: [c0, zero.clone()],
            force_x: [zero.clone(), lift],
            force_z: [fz0, zero],
        })
    }

    /// $C_j(\varepsilon) = F_{x,1}$.
    pub fn lift_coefficient(&self) -> &EccentricityFunction {
        &self.force_x[1]
    }
    /// The Sommerfeld force $F_{z,0}(\varepsilon)$.
    pub fn sommerfeld_force(&self) -> &EccentricityFunction {
        &self.force_z[0]
    }
}

/// The rigid friction torques, exactly: on the journal
/// $M_0 = \int_0^{2\pi}(1/h_0 - h_0p_0'/2)\,d\theta = 4I_1 - \tfrac12C_0I_2$ and on the outer
/// cylinder $M_{o,0} = \int_0^{2\pi}(1/h_0 + h_0p_0'/2)\,d\theta = \tfrac12C_0I_2 - 2I_1$
/// (with $h_0p_0' = C_0/h_0^2 - 6/h_0$), in units of $\mu\omega R^3/h_0$ per unit length.
/// Their difference is the pressure couple $-\int h_0p_0'\,d\theta = \varepsilon F_{t,0}$.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RigidTorque {
    /// $M_0(\varepsilon)$ (Petrov at $\varepsilon = 0$: $2\pi$).
    pub journal: EccentricityFunction,
    /// $M_{o,0}(\varepsilon)$.
    pub outer: EccentricityFunction,
}

impl JournalBearing {
    /// The rigid torques of [`RigidTorque`] from the closed forms of $C_0$ and $I_m$.
    pub fn rigid_torque(&self) -> Result<RigidTorque, ClassError> {
        let half_c0_i2 = self.load_constant[0]
            .mul(&gap_integral(2))
            .scale(&Rational::ratio(1, 2));
        let i1 = gap_integral(1);
        Ok(RigidTorque {
            journal: i1.scale(&Rational::from(4)).sub(&half_c0_i2)?,
            outer: half_c0_i2.sub(&i1.scale(&Rational::from(2)))?,
        })
    }
}

/// The first-order pressure in closed form,
/// $p_1 = a_3h_0^{-3} + a_4h_0^{-4} + a_5h_0^{-5} + K$ with $h_0 = 1 + \varepsilon\cos\theta$.
///
/// From $p_1' = p_0\,(12h_0 - 3C_0)/h_0^4$ ($C_1 = 0$), $p_0 = -6\varepsilon\sin\theta\,(1+h_0)/((2+\varepsilon^2)h_0^2)$
/// and $dh_0 = -\varepsilon\sin\theta\,d\theta$: $p_1 = \frac{6}{2+\varepsilon^2}\int(1+h)(12h - 3C_0)h^{-6}\,dh$,
/// so $a_3 = -24/(2+\varepsilon^2)$, $a_4 = -\frac92(4 - C_0)/(2+\varepsilon^2)$,
/// $a_5 = \frac{18}{5}C_0/(2+\varepsilon^2)$, and $\int_0^{2\pi}p_1\,d\theta = 0$ gives
/// $K = -(a_3I_3 + a_4I_4 + a_5I_5)/(2\pi)$.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FirstOrderPressure {
    /// $a_3, a_4, a_5$: the coefficients of $h_0^{-3}, h_0^{-4}, h_0^{-5}$.
    pub coefficients: [EccentricityFunction; 3],
    /// $K$, the constant that makes the mean zero.
    pub constant: EccentricityFunction,
}

impl FirstOrderPressure {
    /// The value at $(\varepsilon, \theta)$ in floating point.
    pub fn eval(&self, eps: f64, theta: f64) -> f64 {
        let h = 1.0 + eps * theta.cos();
        self.coefficients
            .iter()
            .zip(3..)
            .map(|(a, m)| a.eval(eps) * h.powi(-m))
            .sum::<f64>()
            + self.constant.eval(eps)
    }
}

impl JournalBearing {
    /// $p_1(\theta; \varepsilon)$ in closed form (see [`FirstOrderPressure`]).
    pub fn first_order_pressure(&self) -> Result<FirstOrderPressure, ClassError> {
        let c0 = &self.load_constant[0];
        let two_plus_u = Poly::from_i64(&[2, 1]);
        let over = |q: Rational| {
            EccentricityFunction::new(0, 0, Poly::constant(q), vec![(two_plus_u.clone(), 1)], 0)
        };
        let a3 = over(Rational::from(-24));
        let a4 = EccentricityFunction::constant(Rational::from(4), 0)
            .sub(c0)?
            .mul(&over(Rational::ratio(-9, 2)));
        let a5 = c0.mul(&over(Rational::ratio(18, 5)));
        let mean = a3
            .mul(&gap_integral(3))
            .add(&a4.mul(&gap_integral(4)))?
            .add(&a5.mul(&gap_integral(5)))?;
        let constant = mean
            .div(&EccentricityFunction::constant(Rational::from(2), 1))?
            .scale(&Rational::from(-1));
        Ok(FirstOrderPressure {
            coefficients: [a3, a4, a5],
            constant,
        })
    }
}

/// The rigid pressure (Sommerfeld), $p_0 = -\dfrac{6\varepsilon\sin\theta\,(2+\varepsilon\cos\theta)}{(2+\varepsilon^2)(1+\varepsilon\cos\theta)^2}$:
/// odd in $\theta$, so of zero mean, with $p_0' = C_0h_0^{-3} - 6h_0^{-2}$ (checked in the tests).
pub fn rigid_pressure(eps: f64, theta: f64) -> f64 {
    let h = 1.0 + eps * theta.cos();
    -6.0 * eps * theta.sin() * (2.0 + eps * theta.cos()) / ((2.0 + eps * eps) * h * h)
}

/// A rational to double-double precision.
fn dd_of(q: &Rational) -> Dd {
    let hi = q.to_f64();
    // q − hi exactly: hi = m·2^e is a dyadic rational.
    let (m, e) = dyadic(hi);
    let hi_q = if e >= 0 {
        Rational::from_integer(
            &crate::exact::Integer::from(m) * &crate::exact::Integer::one().shl(e as u64),
        )
    } else {
        Rational::new(
            crate::exact::Integer::from(m),
            crate::exact::Integer::one().shl((-e) as u64),
        )
    };
    Dd::new(hi) + Dd::new((q - &hi_q).to_f64())
}

fn dyadic(x: f64) -> (i64, i64) {
    if x == 0.0 {
        return (0, 0);
    }
    let bits = x.to_bits();
    let sign = if bits >> 63 == 0 { 1 } else { -1 };
    let exp = ((bits >> 52) & 0x7ff) as i64;
    let mant = if exp == 0 {
        (bits & 0xf_ffff_ffff_ffff) << 1
    } else {
        (bits & 0xf_ffff_ffff_ffff) | 0x10_0000_0000_0000
    };
    (sign * mant as i64, exp - 1075)
}

fn poly_dd(p: &Poly, u: Dd) -> Dd {
    p.coeffs()
        .iter()
        .rev()
        .fold(Dd::ZERO, |acc, c| acc * u + dd_of(c))
}

impl EccentricityFunction {
    /// The value at $\varepsilon$ in double-double arithmetic (about 32 digits).
    pub fn eval_dd(&self, eps: Dd) -> Dd {
        if self.is_zero() {
            return Dd::ZERO;
        }
        let u = eps * eps;
        let w = (Dd::ONE - eps) * (Dd::ONE + eps);
        let mut v = poly_dd(self.numerator(), u);
        for (d, m) in self.denominator() {
            v = v / poly_dd(d, u).powi(*m);
        }
        v = v * Dd::PI.powi(self.pi_power());
        let b = self.eps_power();
        v = if b >= 0 {
            v * eps.powi(b as u32)
        } else {
            v / eps.powi((-b) as u32)
        };
        let j = self.root_power();
        let root = w.sqrt();
        if j >= 0 {
            v / root.powi(j as u32)
        } else {
            v * root.powi((-j) as u32)
        }
    }
}

/// The eccentricity at which an increasing $F(\varepsilon)$ on $(0, 1)$ reaches `target`, by
/// bisection in double-double arithmetic (about 30 digits).
pub fn eccentricity_for(f: &EccentricityFunction, target: f64) -> Dd {
    let (mut lo, mut hi) = (Dd::ZERO, Dd::new(1.0 - 1e-15));
    let t = Dd::new(target);
    for _ in 0..110 {
        let mid = (lo + hi) * Dd::new(0.5);
        if (f.eval_dd(mid) - t).hi < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    (lo + hi) * Dd::new(0.5)
}
