//! The thin poroelastic layer (paper §7, eq. 7.31): with $\beta = \gamma\pi^2/4$,
//! $$ h = 1 + x^2 + \eta(1-\alpha)\Big[p + \frac{8}{\pi^2}\int_x^\infty e^{-\beta(x'-x)}\,p'(x')\,dx'\Big], $$
//! $\gamma$ the ratio of the translational to the poroelastic time and $\alpha$ the fluid
//! fraction. For $e^{ikx}$ the memory integral gives $ik/(\beta - ik)$, so
//! $$ \hat K(k) = 1 + \frac{8}{\pi^2}\,\frac{ik}{\beta - ik}
//!   = 1 - \frac{8}{\pi^2}\frac{k^2}{\beta^2 + k^2} + \frac{8}{\pi^2}\frac{i\beta k}{\beta^2+k^2}, $$
//! whose odd (causal) part does not contribute to $L_1$. With $L = (1-\alpha)\,C_p(\gamma)\,\eta$,
//! $$ C_p(\gamma) = \frac{3\pi}{8} - \frac{4}{\pi}\int_0^\infty \frac{k^6 e^{-2k}}{\beta^2 + k^2}\,dk , $$
//! strictly increasing in $\gamma$ from $C_p(0) = \frac{3\pi}{8}(1 - \frac{8}{\pi^2}) = \frac{3\pi}{8} - \frac{3}{\pi}$
//! to $C_p(\infty) = \frac{3\pi}{8}$, with
//! $C_p = C_p(0) + \frac{\pi^3}{16}\gamma^2 + O(\gamma^4)$ and
//! $C_p = \frac{3\pi}{8} - \frac{360}{\pi^5\gamma^2} + O(\gamma^{-4})$.
//!
//! **Small β, with a proved remainder.** Write $I(\beta) = \int_0^\infty k^6e^{-2k}/(\beta^2+k^2)\,dk$,
//! so $C_p = \frac{3\pi}{8} - \frac4\pi I$. Dividing out $k^2 + \beta^2$ twice,
//! $$ \frac{k^6}{\beta^2+k^2} = k^4 - \beta^2k^2 + \beta^4 - \frac{\beta^6}{\beta^2+k^2}, $$
//! and $\int_0^\infty k^ne^{-2k}dk = n!/2^{n+1}$ give
//! $I = \frac34 - \frac{\beta^2}{4} + \frac{\beta^4}{2} - \beta^6 F$ with
//! $F = \int_0^\infty e^{-2k}/(\beta^2+k^2)\,dk \in \big(0, \frac{\pi}{2\beta}\big)$ (drop $e^{-2k}$), so
//! $$ C_p = C_p(0) + \frac{\beta^2}{\pi} - \frac{2\beta^4}{\pi} + \theta\,2\beta^5,\qquad 0 < \theta < 1 . $$
//! Below $\beta = 10^{-4}$ this is used with the midpoint $\theta = \tfrac12$ and error $\beta^5 \le 10^{-20}$:
//! the quadrature's $\beta^2 + k^2$ underflows to $0/0$ near $\beta \approx 10^{-160}$.

use super::{ParameterError, Response};
use crate::domain::{Bound, Domain};
use crate::value::Estimate;
use std::f64::consts::PI;

/// A poroelastic layer with time ratio $\gamma \ge 0$ and fluid fraction $0 \le \alpha < 1$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoroelasticLayer {
    gamma: f64,
    alpha: f64,
    /// $1 - \alpha$, kept apart: for $\alpha$ typed as $1 - 10^{-16}$ the nearest `f64` to
    /// $\alpha$ is $1 - 1.1\cdot10^{-16}$, and $1 - \alpha$ in `f64` would be 11 % off.
    solid: f64,
}

impl Default for PoroelasticLayer {
    fn default() -> Self {
        PoroelasticLayer {
            gamma: 1.0,
            alpha: 0.0,
            solid: 1.0,
        }
    }
}

impl PoroelasticLayer {
    /// Refuses $\gamma$ outside [`PoroelasticLayer::GAMMA`] and $\alpha$ outside
    /// [`PoroelasticLayer::ALPHA`].
    pub fn new(gamma: f64, alpha: f64) -> Result<Self, ParameterError> {
        Self::GAMMA.check(gamma)?;
        Self::ALPHA.check(alpha)?;
        Ok(PoroelasticLayer {
            gamma,
            alpha,
            solid: 1.0 - alpha,
        })
    }
    /// The layer with fluid fraction α known through `alpha` (its nearest `f64`, which may
    /// round to 1) and `solid` $= 1 - \alpha$ (correctly rounded from the exact decimal α the
    /// user typed). Refuses $\gamma$ outside [`PoroelasticLayer::GAMMA`], `solid` outside
    /// [`PoroelasticLayer::SOLID_FRACTION`] or further than rounding from `1 − alpha`.
    pub fn from_fractions(gamma: f64, alpha: f64, solid: f64) -> Result<Self, ParameterError> {
        Self::GAMMA.check(gamma)?;
        Self::SOLID_FRACTION.check(solid)?;
        // α's nearest f64 may be 1 when 1 − α is not 0, so α itself is judged through 1 − α:
        // it must lie within rounding of 1 − `solid`.
        let near = 2.0 * f64::EPSILON;
        let rounded = Domain {
            lower: Bound::Closed((1.0 - solid - near).max(0.0)),
            upper: Bound::Closed((1.0 - solid + near).min(1.0)),
            ..Self::ALPHA
        };
        rounded.check(alpha)?;
        Ok(PoroelasticLayer {
            gamma,
            alpha,
            solid,
        })
    }
    /// $1 - \alpha$, the solid fraction that scales the lift.
    pub fn solid_fraction(&self) -> f64 {
        self.solid
    }
    pub fn gamma(&self) -> f64 {
        self.gamma
    }
    pub fn alpha(&self) -> f64 {
        self.alpha
    }
    /// $\beta = \gamma\pi^2/4$, the decay rate of the memory kernel.
    pub fn beta(&self) -> f64 {
        self.gamma * PI * PI / 4.0
    }
    /// $C_p(\gamma) = L_1/(1-\alpha)$, with its error bound: the small-β expansion with its
    /// proved remainder for $\beta < 10^{-4}$, the wavenumber quadrature beyond.
    pub fn lift_coefficient(&self) -> Estimate {
        let b = self.beta();
        if b < SERIES_BELOW_BETA {
            fast_motion(b)
        } else {
            self.first_order_lift()
        }
    }
    /// $L_1 = (1-\alpha)\,C_p(\gamma)$.
    pub fn lift(&self) -> Estimate {
        self.lift_coefficient().scaled(self.solid)
    }
}

impl PoroelasticLayer {
    /// The odd (causal) part of the symbol, $\kappa(k) = (1-\alpha)\frac{8}{\pi^2}\frac{\beta k}{\beta^2+k^2}$
    /// with the layer's factor $1 - \alpha$, as $1/(\beta/k + k/\beta)$: no overflow of $\beta^2$,
    /// and exactly 0 at $\beta = 0$.
    pub fn odd_symbol(&self, k: f64) -> f64 {
        let b = self.beta();
        self.solid * 8.0 / (PI * PI) / (b / k + k / b)
    }

    /// $F_1$, $I_1$, $A_1$ (drag and torque at first order, [`crate::forces`]) from the odd part
    /// of the symbol ([`crate::numeric::wavenumber`]), with the factor $1 - \alpha$. Exactly 0 at
    /// $\gamma = 0$, where the layer is a Winkler layer of stiffness $1/(1 - 8/\pi^2)$.
    pub fn first_order_loads(&self) -> crate::numeric::wavenumber::FirstOrderLoads {
        use crate::numeric::wavenumber::{first_order_loads, OddBounds};
        let (b, c) = (self.beta(), self.solid * 8.0 / (PI * PI));
        first_order_loads(
            &|k| self.odd_symbol(k),
            &self.scales(),
            OddBounds {
                peak: 0.5 * c,
                slope: c / b,
                decay: c * b,
            },
            &format!(
                "poroelastic layer γ = {}, 1 − α = {}, Im K̂ = (1 − α)(8/π²) βk/(β² + k²)",
                crate::export::number(self.gamma),
                crate::export::number(self.solid)
            ),
        )
    }
}

impl Response for PoroelasticLayer {
    fn name(&self) -> String {
        format!(
            "poroelastic layer γ = {}, K̂ = 1 − (8/π²) k²/(β² + k²)",
            crate::export::number(self.gamma)
        )
    }
    fn symbol(&self, k: f64) -> f64 {
        let b = self.beta();
        1.0 - 8.0 / (PI * PI) * (k * k / (b * b + k * k))
    }
    fn scales(&self) -> Vec<f64> {
        // Poles of the symbol at k = ±iβ.
        if self.beta() > 0.0 {
            vec![self.beta()]
        } else {
            Vec::new()
        }
    }
    fn symbol_bound_beyond(&self, _k: f64) -> f64 {
        1.0
    }
}

/// $C_p(0) = 3\pi/8 - 3/\pi$, exactly (the fast-motion limit).
pub fn fast_limit() -> f64 {
    3.0 * PI / 8.0 - 3.0 / PI
}

/// Where $C_p$ switches from the quadrature to the expansion with remainder $2\beta^5$.
pub const SERIES_BELOW_BETA: f64 = 1e-4;

/// $C_p = C_p(0) + \beta^2/\pi - 2\beta^4/\pi + \theta\,2\beta^5$, $0 < \theta < 1$ (module docs): the
/// midpoint, with the remainder $\beta^5$ and the rounding of $C_p(0)$ as the error bound.
pub fn fast_motion(beta: f64) -> Estimate {
    let b2 = beta * beta;
    let value = fast_limit() + b2 / PI * (1.0 - 2.0 * b2) + beta * b2 * b2;
    Estimate::bound(
        value,
        beta * b2 * b2 + 4.0 * f64::EPSILON * value,
        format!(
            "small-β expansion C_p = 3π/8 − 3/π + β²/π − 2β⁴/π + θ·2β⁵ (0 < θ < 1, proved), β = γπ²/4 < {SERIES_BELOW_BETA:e}"
        ),
    )
}

/// $C_p(\infty) = 3\pi/8$, exactly (the slow-motion, Winkler limit).
pub fn slow_limit() -> f64 {
    3.0 * PI / 8.0
}

/// The small-$\gamma$ expansion $C_p(0) + \beta^2/\pi - 2\beta^4/\pi + 2\beta^5$ (error $O(\beta^6\log\beta)$).
pub fn small_gamma_expansion(gamma: f64) -> f64 {
    let b = gamma * PI * PI / 4.0;
    fast_limit() + b * b / PI - 2.0 * b.powi(4) / PI + 2.0 * b.powi(5)
}

/// The large-$\gamma$ expansion $\frac{3\pi}{8} - \frac4\pi\sum_{j<J}(-1)^j\frac{(2j+6)!}{2^{2j+7}}\beta^{-2j-2}$.
pub fn large_gamma_expansion(gamma: f64, terms: u32) -> f64 {
    let b = gamma * PI * PI / 4.0;
    let mut s = 0.0;
    for j in 0..terms {
        let n = 2 * j + 6;
        let fact: f64 = (1..=n).map(f64::from).product();
        let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
        s += sign * fact / 2f64.powi(n as i32 + 1) / b.powi(2 * j as i32 + 2);
    }
    slow_limit() - 4.0 / PI * s
}
