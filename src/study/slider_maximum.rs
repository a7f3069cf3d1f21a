//! The soft slider's maximum lift over $\eta$ by full nonlinear solves (no expansion in
//! $\eta$), on two grids, with the error estimate the report presents.

use crate::numeric::slider::{slider_lift_maximum, MaximumError};
use crate::value::Estimate;

/// The grids of the convergence study: the finer one is reported.
pub const GRIDS: [usize; 2] = [128, 256];

/// An evaluation noise $\varepsilon$ in $L$ moves a located maximum by about
/// $\sqrt{2\varepsilon/|L''|}$ (L is flat there); Newton residuals are below $10^{-13}$.
const LIFT_NOISE: f64 = 1e-12;

/// The maximum of $L(\eta)$ at one $Y$.
#[derive(Clone, Debug)]
pub struct SliderMaximum {
    /// $\eta_{\max}$: twice the change between the grids plus the flatness term.
    pub eta: Estimate,
    /// $L_{\max}$: twice the change between the grids plus the noise level.
    pub lift: Estimate,
    /// $d^2L/d\eta^2$ at the maximum (finer grid): twice the change between the grids.
    pub curvature: Estimate,
    /// $\eta_{\max}$ on the coarser grid.
    pub eta_coarse: f64,
}

/// Locates the maximum on [`GRIDS`] and estimates its error. `progress(done, expected)` is
/// called after every solve. Fails when $L(\eta)$ has no interior maximum on either grid.
pub fn slider_maximum(
    y: f64,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<SliderMaximum, MaximumError> {
    let log_y = y.ln();
    // A default search is 40 scan solves, about 45 golden-section solves and 3 at the end,
    // per grid; the bar's length grows if the search has to go further.
    let mut done = 0;
    let mut expected = 2 * (40 + 45 + 3);
    let mut tick = || {
        done += 1;
        expected = expected.max(done + 1);
        progress(done, expected);
    };
    let coarse = slider_lift_maximum(log_y, GRIDS[0], &mut tick)?;
    let fine = slider_lift_maximum(log_y, GRIDS[1], &mut tick)?;
    let flat = (2.0 * LIFT_NOISE / fine.curvature.abs()).sqrt();
    let [n0, n1] = GRIDS;
    Ok(SliderMaximum {
        eta: Estimate::estimate(
            fine.eta,
            2.0 * (fine.eta - coarse.eta).abs() + flat,
            format!("golden-section maximum of the full solution on {n1} nodes (error: twice the change from {n0} nodes, plus √(2·10⁻¹²/|L″|) for the flatness of L at its maximum)"),
        ),
        lift: Estimate::estimate(
            fine.lift,
            2.0 * (fine.lift - coarse.lift).abs() + LIFT_NOISE,
            format!("L at the maximum on {n1} nodes (error: twice the change from {n0} nodes, plus 10⁻¹²)"),
        ),
        curvature: Estimate::estimate(
            fine.curvature,
            2.0 * (fine.curvature - coarse.curvature).abs(),
            format!("second difference of L at the maximum on {n1} nodes (error: twice the change from {n0} nodes)"),
        ),
        eta_coarse: coarse.eta,
    })
}
