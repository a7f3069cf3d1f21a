//! The thin compressible (Winkler) layer, $h = 1 + x^2 + \eta p$, expanded to any order.
//!
//! Integrated once, the Reynolds equation is $h^3 p' = C - 6h$. Writing $t = 1/(1+x^2)$ and
//! $h = g/t$ with $g = 1 + \eta\, t p$, it becomes
//! $$ g^3\, p' = t^3 C - 6 t^2 g . $$
//! With $p = \sum_k \eta^k p_k$, $C = \sum_k \eta^k C_k$ and $G = g^3 = \sum_k \eta^k G_k$
//! ($G_0 = 1$), order $k$ reads
//! $$ p_k' = C_k t^3 - 6 t^2 g_k - \sum_{j=1}^{k} G_j\, p_{k-j}', \qquad g_0 = 1,\; g_k = t\,p_{k-1}, $$
//! a linear equation whose right side is known from lower orders. $C_k$ is fixed by
//! solvability, $\int p_k'\,dx = 0$ (using $\int t^3 dx = 3\pi/8$), and $p_k$ is the decaying
//! antiderivative. This is the one exact recursion ([`super::recursion`]) for the cylinder
//! ([`crate::contact::Cylinder`]) and the Winkler response, with the class's fast paths
//! (Miller's recurrence for $g^3$; Kronecker dot products, and at higher orders with the
//! default backend transforms cached across orders, [`crate::exact::spectral`]).
//!
//! When only the scalars $L_k$, $C_k$, $\Gamma_k$ are wanted, [`super::modular_lift`] runs
//! the same recursion modulo word-size primes and is far faster at high order.

use super::recursion::{self, Questions, RecursionError};
use crate::contact::Cylinder;
use crate::exact::{ClassError, GapFunction, Rational};
use crate::forces::LoadMoments;
use crate::response::Winkler;

pub use crate::exact::class::SPECTRAL_FROM;

/// Highest order accepted, for the lift, load and torque coefficients alone
/// ([`crate::perturb::ThinLayerLift`]) and for the whole series with every $p_k(x)$
/// ([`ThinLayerSeries`]; about 70 s and 1.1 GiB at $K = 150$ on a 2-core machine).
pub const MAX_ORDER: usize = 150;

/// The exact expansion through order $K$.
#[derive(Clone, Debug)]
pub struct ThinLayerSeries {
    /// $p_k(x)$, $k = 0..=K$.
    pub pressure: Vec<GapFunction>,
    /// $C_k$, the flux constant of $h^3 p' = C - 6h$ at each order.
    pub flux_constant: Vec<Rational>,
    /// $L_k/\pi$ where $L = \int p\,dx = \sum_k L_k \eta^k$.
    pub lift_over_pi: Vec<Rational>,
    /// $\Gamma_k/\pi$ where $\Gamma = \int x p\,dx = \sum_k \Gamma_k \eta^k$.
    pub torque_over_pi: Vec<Rational>,
    /// The load moments over π ($F_k = 2\Gamma_k$, $I_k$, $A_k$), when derived with the forces
    /// ([`ThinLayerSeries::derive_with`]).
    pub loads: Option<LoadMoments<Rational>>,
}

/// Where the expansion failed (a bug in the engine if it ever happens: the class is closed).
#[derive(Debug, Clone, thiserror::Error)]
pub enum ThinLayerError {
    /// Beyond [`crate::perturb::ThinLayerLift::ORDERS`].
    #[error(transparent)]
    OrderOutOfRange(crate::domain::DomainError),
    /// A multimodular identity failed modulo a prime ([`super::modular_lift`]): a bug.
    #[error("at order {order}, {stage} fails modulo the prime {prime}")]
    Inconsistent {
        order: usize,
        stage: &'static str,
        prime: u64,
    },
    /// The residues of far more primes than the values' sizes call for still do not
    /// determine them (a bug in the engine, or a wrong estimate of the sizes).
    #[error(
        "the residues modulo {primes} primes do not determine the coefficients of order {order}"
    )]
    Unreconstructed { order: usize, primes: usize },
    #[error("at order {order}, {stage}: {source}")]
    Class {
        order: usize,
        stage: &'static str,
        source: ClassError,
    },
    #[error(transparent)]
    Recursion(RecursionError),
    /// The load moments could not be assembled (a bug: the engines give equal lengths).
    #[error("the load moments: {0}")]
    Forces(String),
}

impl From<RecursionError> for ThinLayerError {
    fn from(e: RecursionError) -> Self {
        match e {
            RecursionError::Class {
                order,
                stage,
                source,
            } => ThinLayerError::Class {
                order,
                stage,
                source,
            },
            e => ThinLayerError::Recursion(e),
        }
    }
}

impl ThinLayerSeries {
    /// Expands through order `orders`; `progress(done, expected)` counts primes
    /// ([`super::modular_series`]).
    pub fn derive(
        orders: usize,
        progress: impl FnMut(usize, usize),
    ) -> Result<ThinLayerSeries, ThinLayerError> {
        Self::derive_with(orders, false, progress)
    }

    /// As [`ThinLayerSeries::derive`], and with `forces` the load moments as well ($I_k$
    /// through $u = 1/g$; $A_k = 0$ by the identity $\int p'p\,dx = 0$ of the Winkler layer).
    ///
    /// The recursion runs modulo word primes and every coefficient is rebuilt once
    /// ([`super::modular_series`]); [`ThinLayerSeries::derive_exact`] is the same series from
    /// the exact engine, kept as its check.
    pub fn derive_with(
        orders: usize,
        forces: bool,
        progress: impl FnMut(usize, usize),
    ) -> Result<ThinLayerSeries, ThinLayerError> {
        Self::check_orders(orders)?;
        super::modular_series::derive(orders, forces, progress)
    }

    /// The same series from the one exact recursion ([`super::recursion`]) on big rationals,
    /// calling `progress(k)` after each completed order: slower at high order, and the
    /// independent check of [`ThinLayerSeries::derive_with`].
    pub fn derive_exact(
        orders: usize,
        forces: bool,
        progress: impl FnMut(usize),
    ) -> Result<ThinLayerSeries, ThinLayerError> {
        Self::check_orders(orders)?;
        let questions = Questions { loads: forces };
        let s = recursion::derive_with(&Cylinder, &Winkler, orders, questions, progress)?;
        let loads = match s.loads {
            Some(l) => Some(
                LoadMoments::new(l.form, l.inverse_gap, l.asymmetry)
                    .map_err(|e| ThinLayerError::Forces(e.to_string()))?,
            ),
            None => None,
        };
        Ok(ThinLayerSeries {
            loads,
            pressure: s.pressure,
            flux_constant: s.flux_constant,
            lift_over_pi: s.lift,
            torque_over_pi: s.torque,
        })
    }

    fn check_orders(orders: usize) -> Result<(), ThinLayerError> {
        crate::perturb::ThinLayerLift::ORDERS
            .check(orders)
            .map(|_| ())
            .map_err(ThinLayerError::OrderOutOfRange)
    }

    /// The highest order computed, $K$.
    pub fn orders(&self) -> usize {
        self.pressure.len() - 1
    }
}
