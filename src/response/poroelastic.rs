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

use super::{check, ParameterError, Response};
use crate::numeric::degenerate::Estimate;
use std::f64::consts::PI;

/// A poroelastic layer with time ratio $\gamma \ge 0$ and fluid fraction $0 \le \alpha < 1$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoroelasticLayer {
    gamma: f64,
    alpha: f64,
}

impl Default for PoroelasticLayer {
    fn default() -> Self {
        PoroelasticLayer {
            gamma: 1.0,
            alpha: 0.0,
        }
    }
}

impl PoroelasticLayer {
    /// Refuses $\gamma < 0$, $\alpha \notin [0, 1)$ and non-finite values.
    pub fn new(gamma: f64, alpha: f64) -> Result<Self, ParameterError> {
        check("γ", gamma, gamma >= 0.0, "a finite number ≥ 0")?;
        check(
            "α",
            alpha,
            (0.0..1.0).contains(&alpha),
            "a number in [0, 1)",
        )?;
        Ok(PoroelasticLayer { gamma, alpha })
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
    /// $C_p(\gamma) = L_1/(1-\alpha)$, with its error bound.
    pub fn lift_coefficient(&self) -> Estimate {
        self.first_order_lift()
    }
    /// $L_1 = (1-\alpha)\,C_p(\gamma)$.
    pub fn lift(&self) -> Estimate {
        let c = self.lift_coefficient();
        let s = 1.0 - self.alpha;
        Estimate {
            value: s * c.value,
            error: s * c.error + f64::EPSILON * (s * c.value).abs(),
            method: c.method,
        }
    }
}

impl Response for PoroelasticLayer {
    fn name(&self) -> String {
        format!(
            "poroelastic layer γ = {}, K̂ = 1 − (8/π²) k²/(β² + k²)",
            self.gamma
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
