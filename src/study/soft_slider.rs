//! The soft slider on an elastic half-space (paper §5): the exact first order and the
//! numeric third order $L_3(Y)$, presented by [`crate::scene::soft_slider`].

use crate::exact::{PiMultiple, Rational};
use crate::numeric::slider::{slider_lift3, slider_orders};
use crate::response::{exact_first_order, HalfSpace, Response};
use crate::value::Estimate;

/// What the slider scene derives: the exact first order and the numeric third order.
pub struct SoftSlider {
    pub y: f64,
    pub first: crate::response::ExactFirstOrder,
    /// $L_1$ by the wavenumber integral (independent of the class engine).
    pub lift1_wavenumber: crate::value::Estimate,
    /// $L_3$ at this $Y$.
    pub lift3: crate::value::Estimate,
    /// $a$ in $L_3(Y) = a - 3L_1^2\log Y$, i.e. $L_3(1)$.
    pub lift3_intercept: crate::value::Estimate,
    /// $(L_3(Y_2) - L_3(1))/\log Y_2$, the numerical slope in $\log Y$ ($Y_2 = Y$, or 1000 if
    /// $|\log Y| < 1$).
    pub slope_numeric: f64,
    /// $L_2$ on the grid (zero by symmetry).
    pub lift2_grid: f64,
}

/// $-3L_1^2$ ($= -27\pi^4/64$ for $L_1 = 3\pi^2/8$): the exact coefficient of $\log Y$ in $L_3$,
/// from the derived $L_1$.
///
/// $\log Y$ enters only through the constant $\eta^2 L_1\log Y$ in $h_2$ ($\int p_0 = \int p_2 = 0$).
/// A constant $\delta$ added to $h_0$ rescales the problem: $x = aX$, $h = a^2\hat h$,
/// $p = a^{-3}\hat p$, $\hat\eta = \eta a^{-4}$ with $a^2 = 1+\delta$, so $L = a^{-6}L_1\eta + \dots$ and
/// $\delta = \eta^2L_1\log Y$ contributes $-3L_1^2\log Y$ to $L_3$.
pub fn log_y_slope(lift1: &PiMultiple) -> PiMultiple {
    let c = lift1.coeff();
    PiMultiple::new(&Rational::from(-3) * &(c * c), 2 * lift1.pi_power())
}

impl SoftSlider {
    pub fn derive(y: f64) -> Result<SoftSlider, crate::response::first_order::FirstOrderError> {
        let hs = HalfSpace::new(y).expect("Y validated at the edge");
        let first = exact_first_order(&hs)?;
        let log_y = y.ln();
        let slope = log_y_slope(&first.lift1).to_f64();
        let spectral = slider_lift3(log_y);
        let lift3_intercept = if log_y == 0.0 {
            spectral.clone()
        } else {
            slider_lift3(0.0)
        };
        // L₃(Y) = L₃(1) − 3L₁² log Y exactly: at large |log Y| this is more precise than the
        // spectral value at Y, whose rounding grows like log² Y; report the smaller error.
        let linear = Estimate::new(
            lift3_intercept.value() + slope * log_y,
            lift3_intercept.error() + 4.0 * f64::EPSILON * (slope * log_y).abs(),
            lift3_intercept.kind(),
            format!(
                "L₃(1) − 3L₁² log Y: the slope is exact (a constant added to the gap rescales the problem), L₃(1) by {}",
                lift3_intercept.method()
            ),
        );
        // The numerical slope from a log Y of at least 1, so that it is not noise over a
        // small difference.
        let (log_y2, other) = if log_y.abs() >= 1.0 {
            (log_y, spectral.clone())
        } else {
            (1000f64.ln(), slider_lift3(1000f64.ln()))
        };
        let lift3 = if linear.error() < spectral.error() {
            linear
        } else {
            spectral
        };
        let grid = slider_orders(log_y, 1024);
        Ok(SoftSlider {
            y,
            first,
            lift1_wavenumber: hs.first_order_lift(),
            slope_numeric: (other.value() - lift3_intercept.value()) / log_y2,
            lift3,
            lift3_intercept,
            lift2_grid: grid.lift[2],
        })
    }
}
