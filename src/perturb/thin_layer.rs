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
//! class functions rather than the $O(k^2)$ of re-expanding $h^3$.

use crate::exact::{ClassError, GapFunction, Rational};

/// Highest order accepted (the lift through $\eta^{K}$); the cost grows like $K^5$.
pub const MAX_ORDER: usize = 150;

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
    #[error("order {order} requested; accepted orders are 1..={MAX_ORDER}")]
    OrderOutOfRange { order: usize },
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
        if orders == 0 || orders > MAX_ORDER {
            return Err(ThinLayerError::OrderOutOfRange { order: orders });
        }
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

        let mut g: Vec<GapFunction> = vec![GapFunction::t_power(Rational::one(), 0)];
        let mut cube: Vec<GapFunction> = vec![GapFunction::t_power(Rational::one(), 0)];
        let mut dp: Vec<GapFunction> = Vec::with_capacity(orders + 1);
        let mut series = ThinLayerSeries {
            pressure: Vec::with_capacity(orders + 1),
            load_constant: Vec::with_capacity(orders + 1),
            lift_over_pi: Vec::with_capacity(orders + 1),
            torque_over_pi: Vec::with_capacity(orders + 1),
        };
        for k in 0..=orders {
            if k > 0 {
                g.push(series.pressure[k - 1].times_t_power(1));
                cube.push(miller_cube_term(&g, &cube, k));
            }
            // Everything in p_k′ but the unknown C_k t³.
            let convolution: Vec<_> = (1..=k)
                .map(|j| (&cube[j], &dp[k - j], Rational::one()))
                .collect();
            let known = g[k]
                .times_t_power(2)
                .scale(&Rational::from(-6))
                .sub(&GapFunction::dot(&convolution));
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
            dp.push(dp_k);
            progress(k);
        }
        Ok(series)
    }

    /// The highest order computed, $K$.
    pub fn orders(&self) -> usize {
        self.pressure.len() - 1
    }
}

/// $G_k = \frac1k \sum_{j=1}^k (4j - k)\, g_j\, G_{k-j}$ for $G = g^3$, $g_0 = 1$.
fn miller_cube_term(g: &[GapFunction], cube: &[GapFunction], k: usize) -> GapFunction {
    let terms: Vec<_> = (1..=k)
        .map(|j| {
            let w = Rational::ratio(4 * j as i64 - k as i64, k as i64);
            (&g[j], &cube[k - j], w)
        })
        .collect();
    GapFunction::dot(&terms)
}
