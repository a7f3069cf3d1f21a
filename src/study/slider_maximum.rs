//! The soft slider's maximum lift over $\eta$ by full nonlinear solves (no expansion in
//! $\eta$), on two grids, with the error estimate the report presents.

use crate::numeric::slider::MaximumError;
use crate::value::Estimate;

/// The grids of the convergence study: the finer one is reported.
pub const GRIDS: [usize; 2] = [128, 256];

/// An evaluation noise $\varepsilon$ in $L$ moves a located maximum by about
/// $\sqrt{2\varepsilon/|L''|}$ ($L$ is flat there); Newton residuals are below $10^{-13}$, and
/// $10^{-12}$ leaves room for the difference Jacobian of the slider's solve.
const LIFT_NOISE: f64 = 1e-12;

/// The maximum of $L(\eta)$ at one $Y$, as the report presents it.
#[derive(Clone, Debug)]
pub struct SliderMaximum {
    /// $\eta_{\max}$ on the finer grid, with the one maximiser's ladder estimate.
    pub eta: Estimate,
    /// $L_{\max}$ on the finer grid, with the ladder estimate.
    pub lift: Estimate,
    /// $d^2L/d\eta^2$ at the maximum (finer grid): twice the change between the grids.
    pub curvature: Estimate,
    /// $\eta_{\max}$ on the coarser grid.
    pub eta_coarse: f64,
}

/// Locates the maximum on [`GRIDS`] with the one maximiser
/// ([`crate::numeric::slider::slider_maximum`]: Brent on $dL/d\eta = 0$ per grid, the ladder's
/// error estimate across grids). `progress(done, expected)` is called after every solve. Fails
/// when $L(\eta)$ has no interior maximum on either grid.
pub fn slider_maximum(
    y: f64,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<SliderMaximum, MaximumError> {
    // A default search is about 40 scan solves and 15 for the root of dL/dη per grid; the
    // bar's length grows if the search has to go further.
    let mut done = 0;
    let mut expected = 2 * (40 + 15);
    let mut tick = || {
        done += 1;
        expected = expected.max(done + 1);
        progress(done, expected);
    };
    let m = crate::numeric::slider::slider_maximum(y.ln(), &GRIDS, &mut tick)?;
    let [n0, n1] = GRIDS;
    let (coarse, fine) = (&m.levels[0], &m.levels[1]);
    // The ladder's change alone is not enough where L is flat: the 512-node η_max at
    // Y = 1000 lies 6.6e-7 from the 256-node one, outside the change 2e-7 from 128 nodes
    // (test below). Twice the change plus the flatness term covers it.
    let flat = (2.0 * LIFT_NOISE / fine.curvature.abs()).sqrt();
    let eta_error = m
        .eta
        .error()
        .max(2.0 * (fine.eta - coarse.eta).abs() + flat);
    let lift_error = m
        .lift
        .error()
        .max(2.0 * (fine.lift - coarse.lift).abs() + LIFT_NOISE);
    Ok(SliderMaximum {
        eta: Estimate::estimate(
            m.eta.value(),
            eta_error,
            format!("{} on {n0} and {n1} nodes (error: twice the change between them, plus √(2·10⁻¹²/|L″|) for the flatness of L at its maximum)", m.eta.method()),
        ),
        lift: Estimate::estimate(
            m.lift.value(),
            lift_error,
            format!("L at its maximum on {n1} nodes (error: twice the change from {n0} nodes, plus 10⁻¹²)"),
        ),
        curvature: Estimate::estimate(
            fine.curvature,
            2.0 * (fine.curvature - coarse.curvature).abs(),
            format!("second difference of L at the maximum on {n1} nodes (error: twice the change from {n0} nodes)"),
        ),
        eta_coarse: coarse.eta,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The maximum the report states contains the maximum on the next grid (512 nodes).
    #[test]
    fn reported_maximum_covers_the_next_grid() {
        let m = slider_maximum(1000.0, &mut |_, _| {}).unwrap();
        let finer =
            crate::numeric::slider::slider_lift_maximum(1000f64.ln(), 512, &mut || {}).unwrap();
        assert!(m.eta.contains(finer.eta), "{:?} vs {}", m.eta, finer.eta);
        assert!(
            m.lift.contains(finer.lift),
            "{:?} vs {}",
            m.lift,
            finer.lift
        );
    }
}
