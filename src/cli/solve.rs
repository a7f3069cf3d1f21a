//! `asym solve`, `asym sweep`, `asym resum` and `asym tradeoff`: the full nonlinear problem,
//! its maximum, the resummed series and the measured speed–accuracy trade.

use super::output;
use super::range::{Flag, IntegerFlag, Spacing, Sweep, POINTS_FLAG};
use super::{CliError, OutputArgs};
use asym::numeric::nonlinear::{
    free_rotation_from, maximize_lift, solve_refined, solve_refined_from, MaximumParams,
    NonlinearError, RefinedParams, RefinedSolution,
};
use asym::numeric::thin_layer::sensitivity;
use asym::numeric::RigidGap;
use asym::perturb::ThinLayerLift;
use asym::study::sweep::{Maximum, MaximumAbsent, MaximumStudy};
use asym::study::tradeoff::Resummation;
use clap::{Args, Subcommand};
use std::path::PathBuf;

/// Points of a sweep when `--points` is not given.
const DEFAULT_SWEEP_POINTS: usize = 25;

const ETA: Flag = Flag::new("--eta", RefinedParams::SOFTNESS);
const OMEGA: Flag = Flag::new("--omega", asym::forces::Rotation::OMEGA);

/// `--forces`, `--omega`, `--free-rotation` of `solve` and `sweep`.
#[derive(Args, Debug, Clone)]
pub struct ForcesArgs {
    /// Also report the drag D and the axial torque T on the body (and the moments I, F, A),
    /// by quadrature of the solution at the given ω.
    #[arg(long)]
    pub forces: bool,
    #[arg(long, value_name = "W", value_parser = OMEGA.value_parser(), allow_hyphen_values = true,
        help = OMEGA.help(false))]
    pub omega: Option<f64>,
}

const TOLERANCE: Flag = Flag::new("--tolerance", RefinedParams::TOLERANCE);
/// `--max-nodes`: its least value depends on the default ladder.
fn max_nodes() -> IntegerFlag {
    IntegerFlag::new("--max-nodes", RefinedParams::default().max_nodes_domain())
}
/// `--n` of `solve degenerate`.
const GAP_EXPONENT: IntegerFlag = IntegerFlag::new("--n", RigidGap::EXPONENT);
/// `--orders` of `resum`.
const RESUM_ORDERS: IntegerFlag = IntegerFlag::new("--orders", Resummation::ORDERS);

/// Accuracy controls shared by `solve` and `sweep`.
#[derive(Args, Debug, Clone)]
pub struct AccuracyArgs {
    #[arg(long, value_name = "T", default_value = "1e-10", value_parser = TOLERANCE.value_parser(), allow_hyphen_values = true,
        help = format!("{} Estimated by the refinement study, never below the rounding floor N·ε of an N-node grid; where the grids needed make that floor larger than the target, exit 1 says so.", TOLERANCE.help(false)))]
    pub tolerance: f64,
    #[arg(long, value_name = "N", default_value = "4097", value_parser = max_nodes().parser::<usize>(), allow_hyphen_values = true,
        help = max_nodes().help("Largest grid of the refinement study (exit 1 with what was reached if the tolerance is not met by then; the least is three grids from 33 nodes, the fewest that give an error estimate and can converge; grids are only added while needed)"))]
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
    #[arg(long, value_name = "E", value_parser = ETA.value_parser(), allow_hyphen_values = true,
        help = ETA.help(false))]
    pub eta: f64,
    #[command(flatten)]
    pub forces: ForcesArgs,
    /// Also find the torque-free rotation rate ω* (T(η, ω*) = 0) with the drag and lift there
    /// (implies --forces; not with --omega, since ω is then the unknown).
    #[arg(long)]
    pub free_rotation: bool,
    #[command(flatten)]
    pub accuracy: AccuracyArgs,
    #[command(flatten)]
    pub output: OutputArgs,
}

#[derive(Args, Debug)]
pub struct DegenerateSolveArgs {
    #[arg(long = "n", value_name = "N", value_parser = GAP_EXPONENT.parser::<u32>(), allow_hyphen_values = true,
        help = GAP_EXPONENT.help("The exponent n of the rigid gap 1 + x^(2n)"))]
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
    #[arg(long, value_name = "A..B", value_parser = ETA.sweep_parser(), allow_hyphen_values = true,
        help = ETA.help(true))]
    pub eta: Sweep,
    #[arg(long, value_name = "N", value_parser = POINTS_FLAG.parser::<usize>(), allow_hyphen_values = true,
        help = POINTS_FLAG.help("Number of points of the range (default 25; refused with a single value)"))]
    pub points: Option<usize>,
    /// Spacing of the points (log falls back to linear when the range starts at 0).
    #[arg(long, value_enum, default_value = "log")]
    pub spacing: SpacingArg,
    /// Also draw L(η) to this SVG file (written atomically, after the report).
    #[arg(long, value_name = "FILE.svg", value_parser = output::parse_plot_path)]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub forces: ForcesArgs,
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
    #[arg(long, value_name = "K", default_value = "41", value_parser = RESUM_ORDERS.parser::<usize>(), allow_hyphen_values = true,
        help = RESUM_ORDERS.help("Orders K of the exact series used (Padé up to [K/4 / K/4]; the exact table takes about a minute at the top order)"))]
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
    #[arg(long, value_name = "N", default_value = "9", value_parser = POINTS_FLAG.parser::<usize>(), allow_hyphen_values = true,
        help = POINTS_FLAG.help("Number of log-spaced softness values from 1e-3 to 10"))]
    pub points: usize,
    /// Also draw error against η for every method to this SVG file (written atomically, after
    /// the report).
    #[arg(long, value_name = "FILE.svg", value_parser = output::parse_plot_path)]
    pub plot: Option<PathBuf>,
    /// Also measure the drag D and the axial torque T (ω = 0) by the exact series and the
    /// one-grid solver against refined solves: a table, and with --plot their error curves
    /// (D solid, T dashed) on the same axes as the lift's.
    #[arg(long)]
    pub forces: bool,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// A failed computation names what it reached (exit 1); bad parameters exit 2.
fn failure(e: NonlinearError) -> CliError {
    if e.is_bad_input() {
        return CliError::BadInput(e.to_string());
    }
    // A tolerance failure names its residual already.
    let reached = match (&e, e.residual()) {
        (NonlinearError::Solve(_) | NonlinearError::NoGrid { .. }, Some(r)) => {
            format!(" (residual reached: {r:e})")
        }
        _ => String::new(),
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
    let omega = args.forces.omega;
    if let (Some(w), false) = (omega, gap == RigidGap::PARABOLIC) {
        return Err(CliError::BadInput(format!(
            "--omega {}: the degenerate contact is solved for a sliding body only (ω = 0; its \
             rotation is not modelled); drop --omega",
            asym::export::number(w)
        )));
    }
    if args.free_rotation && gap != RigidGap::PARABOLIC {
        return Err(CliError::BadInput(
            "--free-rotation: the degenerate contact is solved for a sliding body only (ω = 0; \
             its rotation is not modelled)"
                .into(),
        ));
    }
    if let (Some(w), true) = (omega, args.free_rotation) {
        return Err(CliError::BadInput(format!(
            "--omega {} with --free-rotation: the torque-free rotation finds ω itself; give one \
             of the two",
            asym::export::number(w)
        )));
    }
    let params = RefinedParams {
        rotation: omega.unwrap_or(0.0),
        ..args.accuracy.params(gap)
    };
    let s = solve_refined(args.eta, &params).map_err(failure)?;
    let free_rotation = if args.free_rotation {
        Some(free_rotation_from(&s, &params).map_err(failure)?)
    } else {
        None
    };
    let scaling_check = match omega {
        Some(w) if w != 0.0 => {
            Some(asym::study::solve::rotation_scaling_check(w, &params).map_err(failure)?)
        }
        _ => None,
    };
    let forces = asym::study::solve::Forces {
        forces: args.forces.forces,
        free_rotation,
        scaling_check,
    };
    let report = asym::study::solve::report(&s, &params, &forces);
    output::emit(
        &report.render(args.output.format),
        args.output.output.as_deref(),
    )
}

/// The maximum on the default ladder and a finer check ladder, inside `[from, to]`.
fn maximum_study(from: f64, to: f64, rotation: f64) -> Result<MaximumStudy, NonlinearError> {
    let at = MaximumParams {
        rotation,
        ..MaximumParams::default()
    };
    let maximum = maximize_lift(from, to, &at)?;
    let check = maximize_lift(
        from,
        to,
        &MaximumParams {
            nodes: vec![65, 129, 257],
            ..at
        },
    )?;
    Ok(MaximumStudy { maximum, check })
}

/// The solves of a sweep, each warm-started from the previous point, with a progress bar.
fn solve_points(etas: &[f64], params: &RefinedParams) -> Result<Vec<RefinedSolution>, CliError> {
    let bar = output::progress(etas.len() as u64, "sweep", "points");
    let mut points: Vec<RefinedSolution> = Vec::with_capacity(etas.len());
    for &eta in etas {
        let s = match points.last() {
            Some(prev) => solve_refined_from(eta, params, prev),
            None => solve_refined(eta, params),
        };
        points.push(s.map_err(failure)?);
        bar.inc(1);
    }
    bar.finish_and_clear();
    Ok(points)
}

/// Where the sweep says the maximum is: a bracket to search, or why there is none.
fn maximum_bracket(points: &[RefinedSolution]) -> Result<(f64, f64), MaximumAbsent> {
    let [first, .., last] = points else {
        return Err(MaximumAbsent::OnePoint);
    };
    // An interior sample at least as high as both neighbours brackets a maximum.
    if let Some(i) = (1..points.len() - 1).find(|&i| {
        points[i].lift.value() >= points[i - 1].lift.value()
            && points[i].lift.value() >= points[i + 1].lift.value()
    }) {
        return Ok((points[i - 1].softness, points[i + 1].softness));
    }
    // Otherwise the slopes at the ends decide (exact derivatives of the finest grids).
    let slope = |p: &RefinedSolution| sensitivity(&p.finest).map(|d| d.lift).unwrap_or(f64::NAN);
    let (a, b) = (slope(first), slope(last));
    if a > 0.0 && b < 0.0 {
        return Ok((first.softness, last.softness));
    }
    Err(MaximumAbsent::Slopes {
        from: first.softness,
        to: last.softness,
        at_from: a,
        at_to: b,
    })
}

pub fn run_sweep(scene: SweepScene) -> Result<(), CliError> {
    let SweepScene::ThinLayer(a) = scene;
    let spacing = match a.spacing {
        SpacingArg::Log => Spacing::Log,
        SpacingArg::Linear => Spacing::Linear,
    };
    if let (Sweep::Single(v), Some(_)) = (a.eta, a.points) {
        return Err(CliError::BadInput(format!(
            "--points needs a range: give --eta as A..B, not the single value {}",
            asym::export::number(v)
        )));
    }
    let etas = a
        .eta
        .points(a.points.unwrap_or(DEFAULT_SWEEP_POINTS), spacing);
    let params = RefinedParams {
        rotation: a.forces.omega.unwrap_or(0.0),
        ..a.accuracy.params(RigidGap::PARABOLIC)
    };
    let forces = a.forces.forces || a.forces.omega.is_some();
    let points = solve_points(&etas, &params)?;
    // The optimiser's coarse grids place their discrete maxima up to ~1e-3 away from the
    // true one, so a narrow sweep bracket is widened by 10 % each way for the search (the
    // table is never lost: a failed search is a note and exit 1 after the output).
    let (maximum, search_failure) = match maximum_bracket(&points) {
        Ok((lo, hi)) => {
            let mid = 0.5 * (lo + hi);
            match maximum_study(lo.min(0.9 * mid), hi.max(1.1 * mid), params.rotation) {
                Ok(st) => (Maximum::Found(st), None),
                Err(e) => {
                    let reason = e.to_string();
                    (Maximum::SearchFailed(reason.clone()), Some(e))
                }
            }
        }
        Err(absent) => (Maximum::Absent(absent), None),
    };
    let report = asym::study::sweep::report(&points, &maximum, &params, forces);
    let plot = a
        .plot
        .as_ref()
        .map(|_| asym::study::sweep::plot(&points, maximum.found(), forces));
    output::emit_with_plot(
        &report.render(a.output.format),
        a.output.output.as_deref(),
        a.plot.as_deref().zip(plot.as_ref()),
    )?;
    match search_failure {
        Some(e) => Err(CliError::Failed(anyhow::anyhow!(
            "the table of L(η) is complete, but the maximum it brackets could not be located: {e}"
        ))),
        None => Ok(()),
    }
}

pub fn run_resum(scene: ResumScene) -> Result<(), CliError> {
    let ResumScene::ThinLayer(a) = scene;
    // The bar appears with the first estimate of the primes needed (no "0/0" flash).
    let bar = output::progress(0, "resum", "primes");
    let series = ThinLayerLift::derive(a.orders, |done, expected| {
        output::set_total(&bar, expected as u64);
        bar.set_position(done as u64);
    })
    .map_err(|e| CliError::Failed(e.into()))?;
    bar.finish_and_clear();
    let maximum = maximize_lift(1.0, 4.0, &MaximumParams::default()).map_err(failure)?;
    let bar = output::progress(0, "resum", "Padé rows");
    let r = asym::study::tradeoff::resummation(&series.lift_over_pi, maximum, |done, rows| {
        output::set_total(&bar, rows as u64);
        bar.set_position(done as u64);
    })
    .map_err(failure)?;
    bar.finish_and_clear();
    let report = asym::study::tradeoff::resum_report(&r);
    output::emit(&report.render(a.output.format), a.output.output.as_deref())
}

pub fn run_tradeoff(scene: TradeoffScene) -> Result<(), CliError> {
    let TradeoffScene::ThinLayer(a) = scene;
    let etas = Sweep::Range {
        from: 1e-3,
        to: 10.0,
    }
    .points(a.points, Spacing::Log);
    let bar = output::progress(etas.len() as u64, "tradeoff", "reference solves");
    let t = asym::study::tradeoff::measure(&etas, |done, _| bar.set_position(done as u64))
        .map_err(failure)?;
    bar.finish_and_clear();
    let forces = if a.forces {
        let bar = output::progress(etas.len() as u64, "tradeoff", "force solves");
        let f =
            asym::study::tradeoff::measure_forces(&etas, |done, _| bar.set_position(done as u64))
                .map_err(failure)?;
        bar.finish_and_clear();
        Some(f)
    } else {
        None
    };
    let mut report = asym::study::tradeoff::tradeoff_report(&t);
    if let Some(f) = &forces {
        asym::study::tradeoff::add_forces(&mut report, f);
    }
    let plot = a.plot.as_ref().map(|_| {
        let mut p = asym::study::tradeoff::tradeoff_plot(&t);
        if let Some(f) = &forces {
            p.curves.extend(asym::study::tradeoff::forces_curves(f));
            p.title = "Relative error of the lift, drag (D) and axial torque (T) by method".into();
        }
        p
    });
    output::emit_with_plot(
        &report.render(a.output.format),
        a.output.output.as_deref(),
        a.plot.as_deref().zip(plot.as_ref()),
    )
}
