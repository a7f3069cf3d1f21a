//! The exact class action of a response, and the exact first order it gives.
//!
//! A response acts exactly on a contact's function class when $K[f] = \pi^a A[f]$ with $A$ a
//! rational class operation ([`ClassResponse`]): Winkler ($A = 1$), the thin incompressible
//! layer ($A = -d^2/dx^2$), and the half-space on the cylinder's class
//! ($K[f] = -2\pi\,\mathcal H[F]$, $F' = f$). The one exact recursion
//! ([`crate::perturb::recursion`]) runs on it; its first order, for the cylinder, is
//! $$ p_1' = C_1 t^3 - 6t^3 h_1 - 3t\,h_1 p_0' ,\qquad h_1 = K[p_0], $$
//! so $p_1 = \pi^a g$ and $C_1 = \pi^a c$ with $g$ in the class and $c$ rational: solvability
//! $\int p_1' = 0$ fixes $c$ (using $\int t^3 = 3\pi/8$), $p_1$ is the decaying antiderivative,
//! and $L_1 = \pi^{a+1}\cdot\frac1\pi\int g\,dx$.

use crate::contact::Cylinder;
use crate::exact::{ClassError, ClassFunction, GapFunction, PiMultiple, Rational};
use crate::perturb::recursion::{self, RecursionError};

/// A response with an exact action on the function classes of the exact engine.
pub trait ClassResponse {
    /// $a$ in $K[f] = \pi^a A[f]$.
    fn pi_power(&self) -> u32;
    /// $A[f] = K[f]/\pi^a$ for a class function $f$, or why it leaves the class.
    fn act<F: ClassFunction>(&self, f: &F) -> Result<F, ClassError>;
    /// Whether $K$ is self-adjoint and commutes with $d/dx$ (an even, real symbol), so that
    /// $\int K[f]'\,f\,dx = 0$ for every $f$ and the load moment $A$ of [`crate::forces`]
    /// vanishes identically. A response that is not (a causal kernel) has it computed.
    fn is_symmetric(&self) -> bool {
        false
    }
    /// $K[p] = \pi^a f$ on the cylinder's class: the class function $f$ and the power $a$.
    fn first_order_gap(&self, p: &GapFunction) -> Result<(GapFunction, u32), ClassError>
    where
        Self: Sized,
    {
        Ok((self.act(p)?, self.pi_power()))
    }
}

/// $h_1$, $C_1$, $p_1$ and $L_1$, exactly; every one is $\pi^a$ times a class quantity.
#[derive(Clone, Debug)]
pub struct ExactFirstOrder {
    pub pressure0: GapFunction,
    /// $C_0$, the flux constant of $h^3p' = C - 6h$ at order 0.
    pub flux_constant0: Rational,
    /// $h_1/\pi^a$.
    pub gap1: GapFunction,
    /// $C_1/\pi^a$.
    pub flux_constant1: Rational,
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
    #[error("first order: {0}")]
    Recursion(#[from] RecursionError),
}

/// Derives the first order for `response` on the cylinder exactly, by the one recursion.
pub fn exact_first_order<R: ClassResponse + ?Sized>(
    response: &R,
) -> Result<ExactFirstOrder, FirstOrderError> {
    let mut s = recursion::derive(&Cylinder, response, 1, |_| {})?;
    let a = s.pi_power;
    let pressure1 = s
        .pressure
        .pop()
        .ok_or(RecursionError::LeftClass { order: 1 })?;
    let pressure0 = s
        .pressure
        .pop()
        .ok_or(RecursionError::LeftClass { order: 0 })?;
    // g₁ = t h₁, so h₁ = g₁/t: the response of p₀ once more (cheap) rather than a division.
    let gap1 = response
        .act(&pressure0)
        .map_err(|source| RecursionError::Class {
            order: 1,
            stage: "the response K[p₀]",
            source,
        })?;
    Ok(ExactFirstOrder {
        pressure0,
        flux_constant0: s.flux_constant[0].clone(),
        gap1,
        flux_constant1: s.flux_constant[1].clone(),
        pressure1,
        pi_power: a,
        lift1: PiMultiple::new(s.lift[1].clone(), a + 1),
    })
}
