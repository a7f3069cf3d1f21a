//! `asym derive journal`: the journal bearing (paper §9) at one eccentricity or over a sweep.

use super::range::{Flag, Spacing, Sweep, POINTS_FLAG};
use super::{output, CliError, OutputArgs};
use asym::perturb::journal::JournalBearing;
use asym::scene::journal::{open_gap, report_with, sweep_report_with, JournalError};
use clap::Args;
use std::path::PathBuf;

/// Points of a sweep when `--points` is not given.
const DEFAULT_POINTS: usize = 25;

const EPS_X: Flag = Flag::new("--eps-x", JournalBearing::EPS_X);
const EPS_Z: Flag = Flag::new("--eps-z", JournalBearing::EPS_Z);

#[derive(Args, Debug)]
pub struct JournalArgs {
    #[arg(long = "eps-x", value_name = "E|A..B", value_parser = EPS_X.sweep_parser(), allow_hyphen_values = true,
        help = format!("{} With --eps-z, εx² + εz² < 1 (checked exactly on the decimals).", EPS_X.help(true)))]
    pub eps_x: Sweep,
    #[arg(long = "eps-z", value_name = "E", default_value = "0", value_parser = EPS_Z.value_parser(), allow_hyphen_values = true,
        help = format!("{} With --eps-x, εx² + εz² < 1.", EPS_Z.help(false)))]
    pub eps_z: f64,
    #[arg(long, value_name = "N", value_parser = POINTS_FLAG.parser::<usize>(), allow_hyphen_values = true,
        help = POINTS_FLAG.help("Number of points of a sweep A..B (default 25; log-spaced when the sweep spans two decades; refused with a single value)"))]
    pub points: Option<usize>,
    /// Draw the sweep (C_j with its asymptotes and the paper's forms) to an SVG file; a sweep
    /// starting at εx ≥ 0.5 is drawn against 1 − εx on logarithmic axes.
    #[arg(long, value_name = "FILE.svg", value_parser = output::parse_plot_path)]
    pub plot: Option<PathBuf>,
    /// Also the friction torque on the journal (series `axial_torque`, against its rotation)
    /// and on the outer cylinder (`outer_torque`), exact in ε; in a sweep, as columns (and
    /// the plot draws them).
    #[arg(long)]
    pub forces: bool,
    /// Not for the journal: its rotation is the driving speed (refused, with the reason).
    #[arg(long, value_name = "W", allow_hyphen_values = true)]
    pub omega: Option<String>,
    /// Not for the journal: it is driven at ω, not free to turn (refused, with the reason).
    #[arg(long = "free-rotation")]
    pub free_rotation: bool,
    #[command(flatten)]
    pub output: OutputArgs,
}

fn failed(e: JournalError) -> CliError {
    match e {
        e @ JournalError::GapCloses { .. } => CliError::BadInput(e.to_string()),
        e => CliError::Failed(e.into()),
    }
}

/// Runs `asym derive journal`.
pub fn run(a: JournalArgs) -> Result<(), CliError> {
    // Refused before any work: the journal's ω is not a parameter of the scaled problem.
    if let Some(w) = &a.omega {
        return Err(CliError::BadInput(format!(
            "--omega {w}: not meaningful for the journal bearing: its rotation ω is the driving speed, already the scale of every result (pressure μωR²/h₀², torque μωR³/h₀ per unit length, η ∝ ω), so there is no separate rotation to set; drop --omega (use --forces for the friction torque)"
        )));
    }
    if a.free_rotation {
        return Err(CliError::BadInput(
            "--free-rotation: not meaningful for the journal bearing: the journal is driven at ω against the friction torque M₀ > 0 (there is no torque-free rotation to find); drop --free-rotation (use --forces for the torque)".into(),
        ));
    }
    let top = match a.eps_x {
        Sweep::Single(v) => v,
        Sweep::Range { to, .. } => to,
    };
    // Exactly, on the decimals given (the largest εx of a sweep decides): in f64,
    // 0.5376² + 0.8432² rounds below 1 while the decimals give 1.
    open_gap(top, a.eps_z).map_err(failed)?;
    match a.eps_x {
        Sweep::Single(v) => {
            // As for the other sweeps (`incompressible`, `poroelastic`): flags that only make
            // sense for a range are refused, not ignored.
            if a.points.is_some() {
                return Err(CliError::BadInput(format!(
                    "--points needs a range A..B: give --eps-x as A..B (e.g. --eps-x 0.1..0.9), not the single value {}",
                    asym::export::number(v)
                )));
            }
            if a.plot.is_some() {
                return Err(CliError::BadInput(format!(
                    "--plot draws a sweep: give --eps-x A..B (a range, both ends {}), not the single value {}",
                    EPS_X.accepted(),
                    asym::export::number(v)
                )));
            }
            let r = report_with(v, a.eps_z, a.forces).map_err(failed)?;
            output::emit(&r.render(a.output.format), a.output.output.as_deref())
        }
        Sweep::Range { from, to } => {
            let spacing = if from > 0.0 && to / from >= 100.0 {
                Spacing::Log
            } else {
                Spacing::Linear
            };
            let points = a.eps_x.points(a.points.unwrap_or(DEFAULT_POINTS), spacing);
            let (r, plot) = sweep_report_with(&points, a.eps_z, a.forces).map_err(failed)?;
            output::emit_with_plot(
                &r.render(a.output.format),
                a.output.output.as_deref(),
                a.plot.as_deref().map(|p| (p, &plot)),
            )
        }
    }
}
