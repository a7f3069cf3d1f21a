//! `asym scene FILE [--set key=value …] [--sweep key=A..B --points N --plot F.svg]`.

use super::range::{Spacing, Sweep, POINTS_FLAG};
use super::{output, CliError, OutputArgs};
use asym::physical::input::{SceneFile, SCHEMA};
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct SceneArgs {
    /// The scene file: TOML in SI units ([body], [motion], [gap], [fluid], [coating]; see the
    /// README and scenes/ for the schema and examples).
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    /// Override one input, table.key=value in TOML syntax (e.g. --set motion.speed=0.02);
    /// repeatable.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Sweep one numeric input over a range, table.key=A..B (log-spaced when A > 0).
    #[arg(long, value_name = "KEY=A..B")]
    pub sweep: Option<String>,
    #[arg(long, value_name = "N", value_parser = POINTS_FLAG.parser::<usize>(), allow_hyphen_values = true,
        help = POINTS_FLAG.help("Number of points of --sweep (default 25)"))]
    pub points: Option<usize>,
    /// Also draw the lift against the swept input to FILE (SVG; needs --sweep).
    #[arg(long, value_name = "FILE.svg", value_parser = output::parse_plot_path)]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// The unit of a numeric key, from the schema's description `… (m)`.
fn unit_of(table: &str, key: &str) -> Option<String> {
    let what = SCHEMA
        .iter()
        .find(|(t, _)| *t == table)?
        .1
        .iter()
        .find(|k| k.name == key && k.domain.is_some())?
        .what;
    Some(
        what.rsplit_once('(')
            .and_then(|(_, u)| u.strip_suffix(')'))
            .filter(|u| !u.contains(' ') || *u == "Pa s")
            .unwrap_or("")
            .to_string(),
    )
}

fn parse(file: &std::path::Path, text: &str, set: &[String]) -> Result<SceneFile, CliError> {
    SceneFile::parse(text, set).map_err(|e| CliError::BadInput(format!("{}: {e}", file.display())))
}

pub fn run(a: SceneArgs) -> Result<(), CliError> {
    let text = std::fs::read_to_string(&a.file).map_err(|e| {
        CliError::BadInput(format!(
            "cannot read the scene file {}: {e}",
            a.file.display()
        ))
    })?;
    let Some(spec) = &a.sweep else {
        if a.points.is_some() || a.plot.is_some() {
            return Err(CliError::BadInput(
                "--points and --plot need --sweep table.key=A..B (e.g. --sweep motion.speed=1e-3..1)".into(),
            ));
        }
        let scene = parse(&a.file, &text, &a.set)?;
        let outcome = asym::physical::evaluate(&scene).map_err(|e| CliError::Failed(e.into()))?;
        let report = asym::scene::physical::report(&scene, &outcome);
        return output::emit(&report.render(a.output.format), a.output.output.as_deref());
    };
    let form = "--sweep takes table.key=A..B with A < B (e.g. --sweep motion.speed=1e-3..1)";
    let (key, range) = spec
        .split_once('=')
        .ok_or_else(|| CliError::BadInput(format!("{spec:?}: {form}")))?;
    let key = key.trim();
    let (table, name) = key
        .split_once('.')
        .ok_or_else(|| CliError::BadInput(format!("{key:?} is not table.key: {form}")))?;
    let unit = unit_of(table, name).ok_or_else(|| {
        CliError::BadInput(format!(
            "{key:?} is not a numeric input of the scene schema: {form}"
        ))
    })?;
    let (from, to) = range
        .split_once("..")
        .and_then(|(x, y)| Some((x.trim().parse::<f64>().ok()?, y.trim().parse::<f64>().ok()?)))
        .filter(|(x, y)| x.is_finite() && y.is_finite() && x < y)
        .ok_or_else(|| {
            CliError::BadInput(format!(
                "{range:?} is not a range A..B of numbers with A < B: {form}"
            ))
        })?;
    let sweep = Sweep::Range { from, to };
    let spacing = if from > 0.0 {
        Spacing::Log
    } else {
        Spacing::Linear
    };
    // Twelve significant digits, as the other sweeps (log spacing lands on 0.009999999999999995).
    let values: Vec<f64> = sweep
        .points(a.points.unwrap_or(25), spacing)
        .into_iter()
        .map(|v| format!("{v:.11e}").parse().expect("a formatted f64 parses"))
        .collect();
    // Every point's inputs are checked first (exit 2 before any computation).
    let scenes: Vec<SceneFile> = values
        .iter()
        .map(|v| {
            let mut set = a.set.clone();
            set.push(format!("{key}={v:e}"));
            parse(&a.file, &text, &set)
        })
        .collect::<Result<_, _>>()?;
    let bar = output::progress(scenes.len() as u64, "scene sweep", "points");
    let points: Vec<asym::scene::physical::SweepPoint> = values
        .iter()
        .zip(&scenes)
        .map(|(v, s)| {
            let o = asym::physical::evaluate(s).map_err(|e| e.to_string());
            bar.inc(1);
            (*v, o)
        })
        .collect();
    bar.finish_and_clear();
    let (report, plot) = asym::scene::physical::sweep(key, &unit, &points);
    output::emit_with_plot(
        &report.render(a.output.format),
        a.output.output.as_deref(),
        a.plot.as_deref().zip(Some(&plot)),
    )
}
