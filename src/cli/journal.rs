//! `asym derive journal`: the journal bearing (paper §9) at one eccentricity or over a sweep.

use super::range::{parse_points, Bound, Domain, Spacing, Sweep};
use super::{output, CliError, OutputArgs};
use crate::scene::journal::{report, sweep_report, JournalError};
use clap::Args;
use std::path::PathBuf;

/// The horizontal eccentricity: the gap $1 + \varepsilon_x\cos\theta$ closes at $\varepsilon_x = 1$.
pub const EPS_X: Domain = Domain {
    flag: "--eps-x",
    what: "horizontal eccentricity εx",
    lower: Bound::Closed(0.0),
    upper: Bound::Open(1.0),
};

/// The vertical eccentricity (either sign).
pub const EPS_Z: Domain = Domain {
    flag: "--eps-z",
    what: "vertical eccentricity εz",
    lower: Bound::Open(-1.0),
    upper: Bound::Open(1.0),
};

fn parse_eps_x(s: &str) -> Result<Sweep, String> {
    EPS_X.parse_sweep(s)
}

fn parse_eps_z(s: &str) -> Result<f64, String> {
    EPS_Z.parse_value(s)
}

#[derive(Args, Debug)]
pub struct JournalArgs {
    /// Horizontal eccentricity εx in [0, 1), or a sweep A..B (A < B).
    #[arg(long = "eps-x", value_name = "E|A..B", value_parser = parse_eps_x, allow_hyphen_values = true)]
    pub eps_x: Sweep,
    /// Vertical eccentricity εz in (−1, 1), with εx² + εz² < 1.
    #[arg(long = "eps-z", value_name = "E", default_value = "0", value_parser = parse_eps_z, allow_hyphen_values = true)]
    pub eps_z: f64,
    /// Number of points of a sweep (2 to 10000); log-spaced when the sweep spans two decades.
    #[arg(long, value_name = "N", default_value = "25", value_parser = parse_points, allow_hyphen_values = true)]
    pub points: usize,
    /// Draw the sweep (C_j with its asymptotes and the paper's forms) to an SVG file; a sweep
    /// starting at εx ≥ 0.5 is drawn against 1 − εx on logarithmic axes.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

fn failed(e: JournalError) -> CliError {
    match e {
        JournalError::GapCloses(u) => CliError::BadInput(format!(
            "the gap closes: εx² + εz² = {u} must be below 1 (--eps-x and --eps-z)"
        )),
        e => CliError::Failed(e.into()),
    }
}

/// Runs `asym derive journal`.
pub fn run(a: JournalArgs) -> Result<(), CliError> {
    let top = match a.eps_x {
        Sweep::Single(v) => v,
        Sweep::Range { to, .. } => to,
    };
    let u = top * top + a.eps_z * a.eps_z;
    if u >= 1.0 {
        return Err(CliError::BadInput(format!(
            "εx = {top}, εz = {}: the gap closes (εx² + εz² = {u} ≥ 1); --eps-x and --eps-z accept values with εx² + εz² < 1",
            a.eps_z
        )));
    }
    match a.eps_x {
        Sweep::Single(v) => {
            if a.plot.is_some() {
                return Err(CliError::BadInput(format!(
                    "--plot draws a sweep: give --eps-x A..B (a range in [0, 1)), not the single value {v}"
                )));
            }
            let r = report(v, a.eps_z).map_err(failed)?;
            output::emit(&r.render(a.output.format), a.output.output.as_deref())
        }
        Sweep::Range { from, to } => {
            let spacing = if from > 0.0 && to / from >= 100.0 {
                Spacing::Log
            } else {
                Spacing::Linear
            };
            let points = a.eps_x.points(a.points, spacing);
            let (r, plot) = sweep_report(&points, a.eps_z).map_err(failed)?;
            if let Some(path) = &a.plot {
                let svg = plot.to_svg().map_err(|e| CliError::Failed(e.into()))?;
                output::emit(&svg, Some(path))?;
            }
            output::emit(&r.render(a.output.format), a.output.output.as_deref())
        }
    }
}
