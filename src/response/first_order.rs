//! The exact first order for responses whose $K[p_0]$ lies in the class $E(t) + x\,O(t)$.
//!
//! With $h_1 = \pi^a f$, $f$ in the class, the order-$\eta$ equation
//! $h_0^3p_1' = C_1 - 6h_1 - 3h_0^2h_1p_0'$ reads, in $t = 1/(1+x^2)$,
//! $$ p_1' = C_1 t^3 - 6t^3 h_1 - 3t\,h_1 p_0' , $$
//! so $p_1 = \pi^a g$ and $C_1 = \pi^a c$ with $g$ in the class and $c$ rational: solvability
//! $\int p_1' = 0$ fixes $c$ (using $\int t^3 = 3\pi/8$), $p_1$ is the decaying antiderivative,
//! and $L_1 = \pi^{a+1}\cdot\frac1\pi\int g\,dx$.

use crate::exact::{ClassError, GapFunction, PiMultiple, Rational};
use crate::perturb::ThinLayerSeries;

/// A response whose first-order gap $K[p_0]$ is in the exact class.
pub trait ClassResponse {
    /// $K[p] = \pi^a f$ for a class pressure $p$ (the first order needs $p = p_0$): the class
    /// function $f$ and the power $a$, or why $K[p]$ leaves the class.
    fn first_order_gap(&self, p: &GapFunction) -> Result<(GapFunction, u32), ClassError>;
}

/// $h_1$, $C_1$, $p_1$ and $L_1$, exactly; every one is $\pi^a$ times a class quantity.
#[derive(Clone, Debug)]
pub struct ExactFirstOrder {
    pub pressure0: GapFunction,
    pub load0: Rational,
    /// $h_1/\pi^a$.
    pub gap1: GapFunction,
    /// $C_1/\pi^a$.
    pub load1: Rational,
    /// $p_1/\pi^a$.
    pub pressure1: GapFunction,
    /// $a$.
    pub pi_power: u32,
    /// $L_1 = \int p_1\,dx$.
    pub lift1: PiMultiple,
}

/// Where the exact first order failed (the class is closed, so this signals a bug).
#[derive(Debug, Clone, thiserror::Error)]
pub enum FirstOrderError {
    #[error("rigid-gap order: {0}")]
    RigidGap(String),
    #[error("first order, {stage}: {source}")]
    Class {
        stage: &'static str,
        source: ClassError,
    },
}

/// Derives the first order for `response` exactly.
pub fn exact_first_order(response: &dyn ClassResponse) -> Result<ExactFirstOrder, FirstOrderError> {
    let s =
        ThinLayerSeries::derive(1, |_| {}).map_err(|e| FirstOrderError::RigidGap(e.to_string()))?;
    let p0 = s.pressure[0].clone();
    let dp0 = p0.derivative();
    let class = |stage: &'static str| move |source| FirstOrderError::Class { stage, source };
    let (h1, a) = response
        .first_order_gap(&p0)
        .map_err(class("first-order gap K[p₀]"))?;
    let t3 = GapFunction::t_power(Rational::one(), 3);
    // Everything in p₁′ but C₁t³: −6t³h₁ − 3t h₁ p₀′.
    let known = h1
        .times_t_power(3)
        .scale(&Rational::from(-6))
        .sub(&h1.mul(&dp0).times_t_power(1).scale(&Rational::from(3)));
    let c1 = -(&known.integral_over_pi().map_err(class("solvability"))?
        / &t3.integral_over_pi().map_err(class("∫t³"))?);
    let dp1 = known.add(&t3.scale(&c1));
    let p1 = dp1
        .decaying_antiderivative()
        .map_err(class("antiderivative"))?;
    let l1 = p1.integral_over_pi().map_err(class("lift"))?;
    Ok(ExactFirstOrder {
        pressure0: p0,
        load0: s.load_constant[0].clone(),
        gap1: h1,
        load1: c1,
        pressure1: p1,
        pi_power: a,
        lift1: PiMultiple::new(l1, a + 1),
    })
}
