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
//! antiderivative. The powers $G_k$ come from J.C.P. Miller's recurrence for $g^3$,
//! $k G_k = \sum_{j=1}^k (4j - k)\, g_j G_{k-j}$, so each order costs $2k$ products of
//! class functions rather than the $O(k^2)$ of re-expanding $h^3$. Each convolution is one
//! fraction-free dot product with a single normalisation: Kronecker substitution, or with
//! the default backend at higher orders, transforms cached across orders
//! ([`crate::exact::spectral`]).
//!
//! When only the scalars $L_k$, $C_k$, $\Gamma_k$ are wanted, [`super::modular_lift`] runs
//! the same recursion modulo word-size primes and is far faster at high order.

use crate::exact::spectral::{cached_gap_dot, GapSpectra};
use crate::exact::{ClassError, GapFunction, Rational};

/// Highest order accepted for the lift, load and torque coefficients (the lift through
/// $\eta^{K}$, by the multimodular engine).
pub const MAX_ORDER: usize = 150;

/// Highest order accepted for the whole series with every $p_k(x)$: its cost grows like
/// $K^5$ (about 30 s and 0.5 GiB at $K = 101$ on a 2-core machine; $K = 150$ ran for over
/// 8 CPU-minutes and 1.9 GiB without finishing), so beyond this only the coefficients are
/// offered.
pub const MAX_SERIES_ORDER: usize = 101;

/// The exact expansion through order $K$.
#[derive(Clone, Debug)]
pub struct ThinLayerSeries {
    /// $p_k(x)$, $k = 0..=K$.
    pub pressure: Vec<GapFunction>,
    /// $C_k$, the load constant ($h^3 p' = C - 6h$) at each order.
    pub load_constant: Vec<Rational>,
    /// $L_k/\pi$ where $L = \int p\,dx = \sum_k L_k \eta^k$.
    pub lift_over_pi: Vec<Rational>,
    /// $\Gamma_k/\pi$ where $\Gamma = \int x p\,dx = \sum_k \Gamma_k \eta^k$.
    pub torque_over_pi: Vec<Rational>,
}

/// Where the expansion failed (a bug in the engine if it ever happens: the class is closed).
#[derive(Debug, Clone, thiserror::Error)]
pub enum ThinLayerError {
    /// Beyond [`crate::perturb::ThinLayerLift::ORDERS`].
    #[error(transparent)]
    OrderOutOfRange(crate::domain::DomainError),
    /// Beyond [`ThinLayerSeries::ORDERS`], within the lift's.
    #[error("{0} (beyond it, only the lift, load and torque coefficients, up to {MAX_ORDER})")]
    SeriesOrderOutOfRange(crate::domain::DomainError),
    /// A multimodular identity failed modulo a prime ([`super::modular_lift`]): a bug.
    #[error("at order {order}, {stage} fails modulo the prime {prime}")]
    Inconsistent {
        order: usize,
        stage: &'static str,
        prime: u64,
    },
    #[error("at order {order}, {stage}: {source}")]
    Class {
        order: usize,
        stage: &'static str,
        source: ClassError,
    },
}

impl ThinLayerSeries {
    /// Expands through order `orders`, calling `progress(k)` after each completed order.
    pub fn derive(
        orders: usize,
        mut progress: impl FnMut(usize),
    ) -> Result<ThinLayerSeries, ThinLayerError> {
        crate::perturb::ThinLayerLift::ORDERS
            .check(orders)
            .map_err(ThinLayerError::OrderOutOfRange)?;
        Self::ORDERS
            .check(orders)
            .map_err(ThinLayerError::SeriesOrderOutOfRange)?;
        let class = |order: usize, stage: &'static str| {
            move |source: ClassError| ThinLayerError::Class {
                order,
                stage,
                source,
            }
        };
        // ∫ t³ dx = 3π/8: the solvability weight of C_k.
        let t3 = GapFunction::t_power(Rational::one(), 3);
        let t3_weight = t3.integral_over_pi().map_err(class(0, "∫t³"))?;

        let one = || {
            (
                GapFunction::t_power(Rational::one(), 0),
                GapSpectra::default(),
            )
        };
        let mut conv = Series {
            g: vec![one()],
            cube: vec![one()],
            dp: Vec::with_capacity(orders + 1),
        };
        let mut series = ThinLayerSeries {
            pressure: Vec::with_capacity(orders + 1),
            load_constant: Vec::with_capacity(orders + 1),
            lift_over_pi: Vec::with_capacity(orders + 1),
            torque_over_pi: Vec::with_capacity(orders + 1),
        };
        for k in 0..=orders {
            let convolution = if k == 0 {
                GapFunction::zero()
            } else {
                let g_k = series.pressure[k - 1].times_t_power(1);
                conv.g.push((g_k, GapSpectra::default()));
                let (cube_k, older) = miller_and_older_terms(&conv, k);
                let convolution = older.add(&cube_k.mul(&conv.dp[0].0));
                conv.cube.push((cube_k, GapSpectra::default()));
                convolution
            };
            // Everything in p_k′ but the unknown C_k t³.
            let known = conv.g[k]
                .0
                .times_t_power(2)
                .scale(&Rational::from(-6))
                .sub(&convolution);
            let c_k = -(&known.integral_over_pi().map_err(class(k, "solvability"))? / &t3_weight);
            let dp_k = known.add(&t3.scale(&c_k));
            let p_k = dp_k
                .decaying_antiderivative()
                .map_err(class(k, "antiderivative"))?;
            series
                .lift_over_pi
                .push(p_k.integral_over_pi().map_err(class(k, "lift"))?);
            series
                .torque_over_pi
                .push(p_k.moment_over_pi().map_err(class(k, "torque"))?);
            series.load_constant.push(c_k);
            series.pressure.push(p_k);
            conv.dp.push((dp_k, GapSpectra::default()));
            progress(k);
        }
        Ok(series)
    }

    /// The highest order computed, $K$.
    pub fn orders(&self) -> usize {
        self.pressure.len() - 1
    }
}

/// $G_k$ and $\sum_{j=1}^{k-1} G_j\, p_{k-j}'$, the two convolutions of order $k$ (the
/// second needs only $G_1, \dots, G_{k-1}$; the engine adds $G_k\,p_0'$ itself).
fn miller_and_older_terms(s: &Series, k: usize) -> (GapFunction, GapFunction) {
    let miller_weight = |j: usize| Rational::ratio(4 * j as i64 - k as i64, k as i64);
    if k >= SPECTRAL_FROM {
        // Cached transforms: each term's spectrum is computed once and reused by every later
        // order, and the work inside each sum is split over two threads.
        let miller: Vec<_> = (1..=k)
            .map(|j| {
                (
                    &s.g[j].0,
                    &s.g[j].1,
                    &s.cube[k - j].0,
                    &s.cube[k - j].1,
                    miller_weight(j),
                )
            })
            .collect();
        let older: Vec<_> = (1..k)
            .map(|j| {
                (
                    &s.cube[j].0,
                    &s.cube[j].1,
                    &s.dp[k - j].0,
                    &s.dp[k - j].1,
                    Rational::one(),
                )
            })
            .collect();
        return (cached_gap_dot(&miller), cached_gap_dot(&older));
    }
    let miller: Vec<_> = (1..=k)
        .map(|j| (&s.g[j].0, &s.cube[k - j].0, miller_weight(j)))
        .collect();
    let older: Vec<_> = (1..k)
        .map(|j| (&s.cube[j].0, &s.dp[k - j].0, Rational::one()))
        .collect();
    (GapFunction::dot(&miller), GapFunction::dot(&older))
}

/// From this order on, convolutions use cached transforms ([`cached_gap_dot`]); below it the
/// Kronecker products are cheaper. Both give identical results (tested). With GMP, whose FFT
/// multiplication is fast, the Kronecker products win at every order measured (`cargo bench`),
/// so the `gmp` build never switches.
pub const SPECTRAL_FROM: usize = if cfg!(feature = "gmp") { 1000 } else { 12 };

/// The series the convolutions read, each term with its cached spectra.
#[derive(Default)]
struct Series {
    g: Vec<(GapFunction, GapSpectra)>,
    cube: Vec<(GapFunction, GapSpectra)>,
    dp: Vec<(GapFunction, GapSpectra)>,
}
