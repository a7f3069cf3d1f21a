//! The elastic half-space, line contact (soft slider, paper §5):
//! $K[p](x) = \int p(x')\log\frac{Y}{(x-x')^2}\,dx'$, with symbol $\hat K = 2\pi/|k|$ on
//! zero-mean pressures (the $\log Y$ part multiplies $\int p$ and first acts at order $\eta^2$).

use super::{check, ClassResponse, ParameterError, Response};
use crate::exact::{GapFunction, Poly, Rational};

/// A half-space with length parameter $Y = 2l^2(1-y^2)/(Rh_0)$ (eq. 5.5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfSpace {
    y: f64,
}

impl Default for HalfSpace {
    /// $Y = 1000$, the paper's "very long cylinder".
    fn default() -> Self {
        HalfSpace { y: 1000.0 }
    }
}

impl HalfSpace {
    /// Refuses $Y \le 0$ and non-finite $Y$ (the kernel $\log[Y/(x-x')^2]$ needs $Y > 0$).
    pub fn new(y: f64) -> Result<Self, ParameterError> {
        check("Y", y, y > 0.0, "a finite number > 0")?;
        Ok(HalfSpace { y })
    }
    pub fn y(&self) -> f64 {
        self.y
    }
}

impl Response for HalfSpace {
    fn name(&self) -> String {
        "half-space, K̂ = 2π/|k|".into()
    }
    fn symbol(&self, k: f64) -> f64 {
        2.0 * std::f64::consts::PI / k
    }
    fn symbol_bound_beyond(&self, k: f64) -> f64 {
        2.0 * std::f64::consts::PI / k
    }
}

impl ClassResponse for HalfSpace {
    /// $K[p_0] = 2\pi x/(1+x^2) = 2\pi\,x\,t$: with $p_0 = -\frac{d}{dx}t$ and $K = -2\pi\,\mathcal H\!\int$,
    /// $K[p_0] = 2\pi\,\mathcal H[t]$, and $\mathcal H[1/(1+x^2)] = x/(1+x^2)$. ($\int p_0 = 0$, so $\log Y$
    /// does not enter.) Returned as $x\,t$ with one power of $\pi$ (and the factor 2 in the class part).
    fn first_order_gap(&self, p0: &GapFunction) -> (GapFunction, u32) {
        debug_assert!(p0.integral_over_pi().map(|v| v.is_zero()).unwrap_or(false));
        let xt = GapFunction::odd_part(Poly::monomial(Rational::from(2), 1)).expect("x t decays");
        (xt, 1)
    }
}
