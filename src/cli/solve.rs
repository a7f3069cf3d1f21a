//! `asym solve`, `asym sweep`, `asym resum` and `asym tradeoff`: the full nonlinear problem,
//! its maximum, the resummed series and the measured speed–accuracy trade.

use super::output;
use super::range::{parse_points, Bound, Domain, Spacing, Sweep};
use super::{CliError, OutputArgs};
use crate::numeric::nonlinear::{
    maximize_lift, solve_refined, sweep, MaximumParams, NonlinearError, RefinedParams,
};
use crate::numeric::RigidGap;
use crate::perturb::{ThinLayerLift, MAX_ORDER};
use crate::scene::sweep::MaximumStudy;
use clap::{Args, Subcommand};
use std::path::PathBuf;

const ETA: Domain = Domain {
    flag: "--eta",
    what: "softness η",
    lower: Bound::Closed(0.0),
    upper: Bound::Closed(1e4),
};

const TOLERANCE: Domain = Domain {
    flag: "--tolerance",
    what: "relative error of the lift",
    lower: Bound::Open(0.0),
    upper: Bound::Closed(1e-2),
};

fn parse_eta(s: &str) -> Result<f64, String> {
    ETA.parse_value(s)
}
fn parse_eta_sweep(s: &str) -> Result<Sweep, String> {
    ETA.parse_sweep(s)
}
fn parse_tolerance(s: &str) -> Result<f64, String> {
    TOLERANCE.parse_value(s)
}
fn parse_max_nodes(s: &str) -> Result<usize, String> {
    let range = "an integer from 33 to 4097";
    match s.trim().parse::<i64>() {
        Ok(n) if (33..=4097).contains(&n) => Ok(n as usize),
        Ok(n) => Err(format!("{n} is out of range: --max-nodes accepts {range}")),
        Err(_) => Err(format!(
            "{s:?} is not an integer: --max-nodes accepts {range}"
        )),
    }
}
fn parse_gap_exponent(s: &str) -> Result<u32, String> {
    let max = RigidGap::MAX_EXPONENT;
    let range = format!("an integer from 1 to {max}");
    match s.trim().parse::<i64>() {
        Ok(n) if (1..=max as i64).contains(&n) => Ok(n as u32),
        Ok(n) => Err(format!("{n} is out of range: --n accepts {range}")),
        Err(_) => Err(format!("{s:?} is not an integer: --n accepts {range}")),
    }
}
fn parse_resum_orders(s: &str) -> Result<usize, String> {
    let range = format!("an integer from 11 to {MAX_ORDER}");
    match s.trim().parse::<i64>() {
        Ok(k) if (11..=MAX_ORDER as i64).contains(&k) => Ok(k as usize),
        Ok(k) => Err(format!("{k} is out of range: --orders accepts {range}")),
        Err(_) => Err(format!("{s:?} is not an integer: --orders accepts {range}")),
    }
}

/// Accuracy controls shared by `solve` and `sweep`.
#[derive(Args, Debug, Clone)]
pub struct AccuracyArgs {
    /// Target relative error of the lift, estimated by the refinement study: a number in
    /// (0, 0.01] (below ~1e-15 it cannot be met: exit 1).
    #[arg(long, value_name = "T", default_value = "1e-10", value_parser = parse_tolerance, allow_hyphen_values = true)]
    pub tolerance: f64,
    /// Largest grid of the refinement study (exit 1 with what was reached if the tolerance is
    /// not met by then): an integer from 33 to 4097.
    #[arg(long, value_name = "N", default_value = "1025", value_parser = parse_max_nodes, allow_hyphen_values = true)]
    pub max_nodes: usize,
}

impl AccuracyArgs {
    fn params(&self, gap: RigidGap) -> RefinedParams {
        RefinedParams {
            relative_tolerance: self.tolerance,
            max_nodes: self.max_nodes,
            rigid_gap: gap,
            ..RefinedParams::default()
        }
    }
}

#[derive(Subcommand, Debug)]
pub enum SolveScene {
    /// Thin compressible layer, h = 1 + x² + η p: lift, load constant and minimum gap.
    ThinLayer(SolveArgs),
    /// Degenerate contact on a thin layer, h = 1 + x^(2n) + η p.
    Degenerate(DegenerateSolveArgs),
}

#[derive(Args, Debug)]
pub struct SolveArgs {
    /// The softness η: a number in [0, 10000].
    #[arg(long, value_name = "E", value_parser = parse_eta, allow_hyphen_values = true)]
    pub eta: f64,
    #[command(flatten)]
    pub accuracy: AccuracyArgs,
    #[command(flatten)]
    pub output: OutputArgs,
}

#[derive(Args, Debug)]
pub struct DegenerateSolveArgs {
    /// The exponent n of the rigid gap 1 + x^(2n): an integer from 1 to 12.
    #[arg(long = "n", value_name = "N", value_parser = parse_gap_exponent, allow_hyphen_values = true)]
    pub n: u32,
    #[command(flatten)]
    pub solve: SolveArgs,
}

#[derive(Subcommand, Debug)]
pub enum SweepScene {
    /// L(η) for the thin compressible layer, and its maximum.
    ThinLayer(SweepArgs),
}

/// How the sweep's points are spaced.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum SpacingArg {
    Log,
    Linear,
}

#[derive(Args, Debug)]
pub struct SweepArgs {
    /// The range A..B of softness (0 ≤ A < B ≤ 10000), or one value.
    #[arg(long, value_name = "A..B", value_parser = parse_eta_sweep, allow_hyphen_values = true)]
    pub eta: Sweep,
    /// Number of points: an integer from 2 to 10000.
    #[arg(long, value_name = "N", default_value = "25", value_parser = parse_points, allow_hyphen_values = true)]
    pub points: usize,
    /// Spacing of the points (log falls back to linear when the range starts at 0).
    #[arg(long, value_enum, default_value = "log")]
    pub spacing: SpacingArg,
    /// Also draw L(η) to this SVG file (written atomically).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub accuracy: AccuracyArgs,
    #[command(flatten)]
    pub output: OutputArgs,
}

#[derive(Subcommand, Debug)]
pub enum ResumScene {
    /// Padé approximants and Domb–Sykes analysis of the exact thin-layer lift series.
    ThinLayer(ResumArgs),
}

#[derive(Args, Debug)]
pub struct ResumArgs {
    /// Orders K of the exact series used: an integer from 11 to 150 (Padé up to [K/4 / K/4]).
    #[arg(long, value_name = "K", default_value = "41", value_parser = parse_resum_orders, allow_hyphen_values = true)]
    pub orders: usize,
    #[command(flatten)]
    pub output: OutputArgs,
}

#[derive(Subcommand, Debug)]
pub enum TradeoffScene {
    /// Error and measured cost of the series, Padé and full solves for the thin layer.
    ThinLayer(TradeoffArgs),
}

#[derive(Args, Debug)]
pub struct TradeoffArgs {
    /// Number of log-spaced softness values from 1e-3 to 10: an integer from 2 to 10000.
    #[arg(long, value_name = "N", default_value = "9", value_parser = parse_points, allow_hyphen_values = true)]
    pub points: usize,
    /// Also draw error against η for every method to this SVG file (written atomically).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// A failed computation names what it reached (exit 1); bad parameters exit 2.
fn failure(e: NonlinearError) -> CliError {
    if e.is_bad_input() {
        return CliError::BadInput(e.to_string());
    }
    let reached = match e.residual() {
        Some(r) => format!(" (residual reached: {r:e})"),
        None => String::new(),
    };
    CliError::Failed(anyhow::anyhow!("{e}{reached}"))
}

pub fn run_solve(scene: SolveScene) -> Result<(), CliError> {
    let (args, gap) = match scene {
        SolveScene::ThinLayer(a) => (a, RigidGap::PARABOLIC),
        SolveScene::Degenerate(d) => (
            d.solve,
            RigidGap::degenerate(d.n).map_err(|e| CliError::BadInput(e.to_string()))?,
        ),
    };
    let params = args.accuracy.params(gap);
    let s = solve_refined(args.eta, &params).map_err(failure)?;
    let report = crate::scene::solve::report(&s, &params);
    output::emit(
        &report.render(args.output.format),
        args.output.output.as_deref(),
    )
}

/// The maximum on the default ladder and a finer check ladder, inside `[from, to]`.
fn maximum_study(from: f64, to: f64) -> Result<MaximumStudy, NonlinearError> {
    let maximum = maximize_lift(from, to, &MaximumParams::default())?;
    let check = maximize_lift(
        from,
        to,
        &MaximumParams {
            nodes: vec![65, 129, 257],
            ..MaximumParams::default()
        },
    )?;
    Ok(MaximumStudy { maximum, check })
}

pub fn run_sweep(scene: SweepScene) -> Result<(), CliError> {
    let SweepScene::ThinLayer(a) = scene;
    let spacing = match a.spacing {
        SpacingArg::Log => Spacing::Log,
        SpacingArg::Linear => Spacing::Linear,
    };
    let etas = a.eta.points(a.points, spacing);
    let params = a.accuracy.params(RigidGap::PARABOLIC);
    let points = sweep(&etas, &params).map_err(failure)?;
    // An interior sample at least as high as both neighbours brackets a maximum.
    let interior = (1..points.len().saturating_sub(1)).find(|&i| {
        points[i].lift.value >= points[i - 1].lift.value
            && points[i].lift.value >= points[i + 1].lift.value
    });
    let study = match interior {
        Some(i) => {
            Some(maximum_study(points[i - 1].softness, points[i + 1].softness).map_err(failure)?)
        }
        None => None,
    };
    let report = crate::scene::sweep::report(&points, study.as_ref(), &params);
    if let Some(path) = &a.plot {
        let svg = crate::scene::sweep::plot(&points, study.as_ref())
            .to_svg()
            .map_err(|e| CliError::Failed(e.into()))?;
        output::emit(&svg, Some(path))?;
    }
    output::emit(&report.render(a.output.format), a.output.output.as_deref())
}

pub fn run_resum(scene: ResumScene) -> Result<(), CliError> {
    let ResumScene::ThinLayer(a) = scene;
    let series =
        ThinLayerLift::derive(a.orders, |_, _| {}).map_err(|e| CliError::Failed(e.into()))?;
    let maximum = maximize_lift(1.0, 4.0, &MaximumParams::default()).map_err(failure)?;
    let r = crate::scene::tradeoff::resummation(&series.lift_over_pi, maximum).map_err(failure)?;
    let report = crate::scene::tradeoff::resum_report(&r);
    output::emit(&report.render(a.output.format), a.output.output.as_deref())
}

pub fn run_tradeoff(scene: TradeoffScene) -> Result<(), CliError> {
    let TradeoffScene::ThinLayer(a) = scene;
    let etas = Sweep::Range {
        from: 1e-3,
        to: 10.0,
    }
    .points(a.points, Spacing::Log);
    let t = crate::scene::tradeoff::measure(&etas).map_err(failure)?;
    let report = crate::scene::tradeoff::tradeoff_report(&t);
    if let Some(path) = &a.plot {
        let svg = crate::scene::tradeoff::tradeoff_plot(&t)
            .to_svg()
            .map_err(|e| CliError::Failed(e.into()))?;
        output::emit(&svg, Some(path))?;
    }
    output::emit(&report.render(a.output.format), a.output.output.as_deref())
}
