//! Command-line interface: one definition per flag, driving `--help`.

mod journal;
mod kernels;
mod material;
mod output;
mod range;
mod reproduce;
mod scene;
mod solve;

use asym::export::Format;
use asym::perturb::degenerate::DegenerateFirstOrder;
use asym::perturb::{ThinLayerLift, ThinLayerSeries};
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

const VERSION: &str = if cfg!(feature = "gmp") {
    concat!(
        env!("CARGO_PKG_VERSION"),
        " (exact arithmetic: GMP via rug)"
    )
} else {
    concat!(env!("CARGO_PKG_VERSION"), " (exact arithmetic: num-bigint)")
};

/// Exact small-softness asymptotics of soft lubrication.
#[derive(Parser, Debug)]
#[command(name = "asym", version = VERSION, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Derive the small-η expansion of a scene exactly.
    Derive {
        #[command(subcommand)]
        scene: Scene,
    },
    /// Solve the full nonlinear problem at one softness (no expansion in η).
    Solve {
        #[command(subcommand)]
        scene: solve::SolveScene,
    },
    /// The full solution over a range of softness, and the maximum of the lift.
    Sweep {
        #[command(subcommand)]
        scene: solve::SweepScene,
    },
    /// Resum the exact series: Padé approximants and the nearest singularity.
    Resum {
        #[command(subcommand)]
        scene: solve::ResumScene,
    },
    /// Error and measured cost of each method (series, Padé, full solve) across η.
    Tradeoff {
        #[command(subcommand)]
        scene: solve::TradeoffScene,
    },
    /// Every number the paper states beside ours: the verdict and the command that reproduces it.
    Reproduce(reproduce::ReproduceArgs),
    /// A physical scene (TOML, SI units): the model it requires, and the forces with units and errors.
    Scene(scene::SceneArgs),
}

#[derive(Subcommand, Debug)]
pub enum Scene {
    /// Thin compressible (Winkler) layer, h = 1 + x² + η p (paper §3).
    ThinLayer(ThinLayerArgs),
    /// Degenerate contact on a thin layer, h = 1 + x^(2n) + η p: exact first order (paper §4).
    Degenerate(DegenerateArgs),
    /// Soft slider on an elastic half-space: exact p1, L1 = 3π²/8, L3(Y) (paper §5).
    SoftSlider(kernels::SoftSliderArgs),
    /// Bonded incompressible layer: C_i(ζ), its limits, sweeps and plots (paper §6).
    Incompressible(kernels::IncompressibleArgs),
    /// Bonded compressible layer of any Poisson ratio: C_b(ζ, ν) between the Winkler, incompressible and half-space limits.
    BondedLayer(kernels::BondedLayerArgs),
    /// Thin poroelastic layer: C_p(γ), its limits, the lift with (1 − α) (paper §7).
    Poroelastic(kernels::PoroelasticArgs),
    /// Sphere on a thin compressible layer, h = 1 + r^(2n) + η p in three dimensions: p0 and the exact L1 for every n (paper §10, Table 2 rows A and B).
    Sphere(SphereArgs),
    /// Journal bearing on a thin layer, h = 1 + εx cos θ + εz sin θ + η p, periodic (paper §9).
    Journal(journal::JournalArgs),
    #[command(flatten)]
    Material(material::MaterialArgs),
}

/// `--n` of `derive sphere`.
const SPHERE_N: range::IntegerFlag =
    range::IntegerFlag::new("--n", asym::perturb::sphere::SphereFirstOrder::N);

#[derive(Args, Debug)]
pub struct SphereArgs {
    #[arg(long = "n", value_name = "N", default_value = "1", value_parser = SPHERE_N.parser::<u32>(), allow_hyphen_values = true,
        help = SPHERE_N.help("The exponent n of the axisymmetric gap 1 + r^(2n) (n = 1: the sphere; other responses than winkler need n = 1)"))]
    pub n: u32,
    /// The layer's response (default winkler: every n, exact; the others by the
    /// three-dimensional wavenumber integral, exact where it is a Gamma-function product).
    #[arg(long, value_enum)]
    pub response: Option<SphereResponseArg>,
    /// The relative thickness ζ = H_l/√(2h₀R) of an incompressible or bonded layer.
    #[arg(long, value_name = "Z", value_parser = kernels::ZETA.value_parser(), allow_hyphen_values = true)]
    pub zeta: Option<f64>,
    /// The Poisson ratio of a bonded layer, −1 < ν ≤ 1/2, read as an exact decimal.
    #[arg(long, value_name = "N", value_parser = kernels::parse_exact_nu, allow_hyphen_values = true)]
    pub nu: Option<asym::exact::Rational>,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// `--response` of `derive sphere`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum SphereResponseArg {
    Winkler,
    ThinIncompressible,
    HalfSpace,
    Incompressible,
    BondedLayer,
}

impl SphereArgs {
    /// The response asked for, or why the flags do not fit it (exit 2).
    fn response(&self) -> Result<Option<asym::perturb::sphere::SphereResponse>, CliError> {
        use asym::perturb::sphere::SphereResponse as R;
        use SphereResponseArg as A;
        let bad = |m: &str| Err(CliError::BadInput(m.into()));
        let Some(kind) = self.response else {
            if self.zeta.is_some() || self.nu.is_some() {
                return bad("--zeta and --nu need --response incompressible or bonded-layer");
            }
            return Ok(None);
        };
        if kind != A::Winkler && self.n != 1 {
            use clap::ValueEnum;
            let word = kind
                .to_possible_value()
                .map_or(String::new(), |v| v.get_name().to_string());
            return bad(&format!("--n {} with --response {word}: only the Winkler layer is derived for every n; the three-dimensional wavenumber weight of the other responses is derived for the sphere (n = 1)", self.n));
        }
        let needs_zeta = matches!(kind, A::Incompressible | A::BondedLayer);
        match (needs_zeta, self.zeta, kind == A::BondedLayer, &self.nu) {
            (true, None, _, _) => {
                return bad(
                    "--response incompressible and bonded-layer need --zeta Z (ζ = H_l/√(2h₀R))",
                )
            }
            (false, Some(_), _, _) => {
                return bad("--zeta belongs to --response incompressible or bonded-layer")
            }
            (_, _, true, None) => {
                return bad("--response bonded-layer needs --nu N (−1 < ν ≤ 1/2)")
            }
            (_, _, false, Some(_)) => return bad("--nu belongs to --response bonded-layer"),
            _ => {}
        }
        let layer_error = |e: asym::domain::DomainError| CliError::BadInput(e.to_string());
        Ok(Some(match kind {
            A::Winkler => R::Winkler,
            A::ThinIncompressible => R::ThinIncompressible,
            A::HalfSpace => R::HalfSpace,
            A::Incompressible => R::Incompressible(
                asym::response::IncompressibleLayer::new(self.zeta.expect("checked"))
                    .map_err(layer_error)?,
            ),
            A::BondedLayer => R::Bonded(
                asym::response::BondedLayer::with_exact_ratio(
                    self.zeta.expect("checked"),
                    self.nu.as_ref().expect("checked"),
                )
                .map_err(layer_error)?,
            ),
        }))
    }
}

#[derive(Args, Debug)]
pub struct DegenerateArgs {
    #[arg(long = "n", value_name = "N", value_parser = parse_n, allow_hyphen_values = true,
        help = EXPONENT.help("The exponent n of the rigid gap 1 + x^(2n) (n = 1 is the parabolic thin layer; `general` gives the formulas in n)"))]
    pub n: Exponent,
    /// Also the drag and the shear torque on the sliding body (orders 0 and 1, exact).
    #[arg(long)]
    pub forces: bool,
    #[arg(long, value_name = "W", value_parser = parse_omega, allow_hyphen_values = true,
        help = "Spin over sliding ω = ΩR/V; only 0 here: the paper's §4 and this model treat a sliding body (a spinning non-circular body makes the gap unsteady)")]
    pub omega: Option<asym::exact::Rational>,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// `--n N` or `--n general`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Exponent {
    Value(i64),
    General,
}

/// `--n` of `derive degenerate`.
const EXPONENT: range::IntegerFlag = range::IntegerFlag {
    or: Some("general"),
    ..range::IntegerFlag::new("--n", DegenerateFirstOrder::N)
};

fn parse_n(s: &str) -> Result<Exponent, String> {
    if s.trim() == "general" {
        return Ok(Exponent::General);
    }
    EXPONENT.parse(s).map(Exponent::Value)
}

#[derive(Args, Debug)]
pub struct ThinLayerArgs {
    #[arg(long, value_name = "K", default_value = "5", value_parser = ORDERS.parser::<usize>(), allow_hyphen_values = true,
        help = ORDERS.help("Highest order K of the expansion in η: the lift through η^K and, without --lift-only, every pressure term p_k(x)"))]
    pub orders: usize,
    /// Only the lift, load and torque coefficients, without the pressure terms p_k(x): faster
    /// at high order (through η^101 in seconds) and a far smaller report.
    #[arg(long)]
    pub lift_only: bool,
    /// Also the drag D_k and the torque about the body's axis T_k, exact (rationals × π), at
    /// the spin of --omega.
    #[arg(long)]
    pub forces: bool,
    #[arg(long, value_name = "W", value_parser = parse_omega, allow_hyphen_values = true,
        help = OMEGA.help(false) + " Read exactly: a decimal (0.3 is 3/10) or a fraction (1/3). Every coefficient is reported at this spin (default 0).")]
    pub omega: Option<asym::exact::Rational>,
    /// Also the torque-free rotation rate ω*_k (exact rationals), the spin of a body free to
    /// turn; implies --forces.
    #[arg(long)]
    pub free_rotation: bool,
    #[command(flatten)]
    pub output: OutputArgs,
}

impl ThinLayerArgs {
    /// The spin and the forces asked for; `--free-rotation` implies `--forces` (the rate is
    /// where the torque vanishes, so the torque is computed anyway).
    fn motion(&self) -> Result<asym::scene::thin_layer::Motion, CliError> {
        let rotation = match &self.omega {
            Some(w) => asym::forces::Rotation::new(w.clone())
                .map_err(|e| CliError::BadInput(format!("--omega {w}: {e}")))?,
            None => asym::forces::Rotation::none(),
        };
        Ok(asym::scene::thin_layer::Motion {
            rotation,
            forces: self.forces || self.free_rotation,
            free_rotation: self.free_rotation,
        })
    }
}

/// `--omega`: the spin's declared domain.
const OMEGA: range::Flag = range::Flag::new("--omega", asym::forces::Rotation::OMEGA);

/// `--omega W`: a decimal (`0.3`, `-1.25e-1`) or a fraction (`1/3`), read exactly, inside
/// [`asym::forces::Rotation::OMEGA`] (checked exactly, not after rounding).
pub(crate) fn parse_omega(s: &str) -> Result<asym::exact::Rational, String> {
    use asym::exact::Rational;
    let t = s.trim();
    let refuse = |why: &str| {
        format!(
            "{t:?} {why}: --omega ({}) accepts {}",
            OMEGA.domain.what,
            OMEGA.accepted()
        )
    };
    let q = exact_decimal(t).map_err(refuse)?;
    // The declared ends, compared exactly: a value a hair beyond an end must not round onto it.
    use asym::domain::Bound;
    let outside = |b: Bound, below: bool| match b {
        Bound::None => false,
        Bound::Open(v) | Bound::Closed(v) => {
            let end = Rational::from_f64_exact(v);
            let open = matches!(b, Bound::Open(_));
            match (below, open) {
                (true, false) => q < end,
                (true, true) => q <= end,
                (false, false) => q > end,
                (false, true) => q >= end,
            }
        }
    };
    if outside(OMEGA.domain.lower, true) || outside(OMEGA.domain.upper, false) {
        return Err(refuse("is out of range"));
    }
    asym::forces::Rotation::new(q.clone()).map_err(|e| refuse(&format!("is refused ({e})")))?;
    Ok(q)
}

/// `[±]digits[.digits][e[±]digits]` or `n/d` as an exact rational; exponents beyond ±400
/// are refused (no spin in range needs them).
fn exact_decimal(t: &str) -> Result<asym::exact::Rational, &'static str> {
    const NOT_A_NUMBER: &str = "is not a number read exactly (a decimal such as 0.3 or -1.5e-1, or a fraction such as 1/3)";
    exact_decimal_digits(t).ok_or(NOT_A_NUMBER)?
}

/// [`exact_decimal`]'s parsing: `None` when `t` is not a number at all.
fn exact_decimal_digits(t: &str) -> Option<Result<asym::exact::Rational, &'static str>> {
    if t.contains('/') {
        return t.parse().ok().map(Ok);
    }
    // The exponent's own refusal, before the decimal (which would only say "not a number").
    if let Some(i) = t.find(['e', 'E']) {
        if t[i + 1..].parse::<i32>().ok()?.unsigned_abs() > 400 {
            return Some(Err("has an exponent beyond ±400"));
        }
    }
    asym::exact::Rational::from_decimal(t).map(Ok)
}

#[derive(Args, Debug)]
pub struct OutputArgs {
    /// Output format.
    #[arg(long, default_value = "text", value_parser = format_parser())]
    pub format: Format,
    /// Write to FILE (atomically) instead of standard output.
    #[arg(long, short = 'o', value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// `--orders` of `derive thin-layer`, with or without `--lift-only`.
const ORDERS: range::IntegerFlag = range::IntegerFlag::new("--orders", ThinLayerLift::ORDERS);

/// `--format`: the library's formats by name.
fn format_parser() -> impl clap::builder::TypedValueParser<Value = Format> {
    use clap::builder::TypedValueParser;
    clap::builder::PossibleValuesParser::new(Format::ALL.map(Format::name)).map(|name| {
        name.parse::<Format>()
            .expect("a possible value names a format")
    })
}

/// A failure at the edge, sorted by exit code.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// Exit code 2: the input was wrong.
    #[error("{0}")]
    BadInput(String),
    /// Exit code 1: a computation failed or could not be written.
    #[error(transparent)]
    Failed(#[from] anyhow::Error),
}

impl CliError {
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::BadInput(_) => 2,
            CliError::Failed(_) => 1,
        }
    }
}

impl Command {
    /// The files the command will write (`-o`, `--plot`) with their flags, so that a bad
    /// destination is refused before a long computation rather than after it.
    fn destinations(&self) -> Vec<(&std::path::Path, &'static str)> {
        let (output, plot) = match self {
            Command::Derive { scene } => match scene {
                Scene::ThinLayer(a) => (&a.output, None),
                Scene::Degenerate(a) => (&a.output, None),
                Scene::SoftSlider(a) => (&a.output, None),
                Scene::Incompressible(a) => (&a.output, a.sweep.plot.as_deref()),
                Scene::Poroelastic(a) => (&a.output, a.sweep.plot.as_deref()),
                Scene::BondedLayer(a) => (&a.output, a.sweep.plot.as_deref()),
                Scene::Sphere(a) => (&a.output, None),
                Scene::Journal(a) => (&a.output, a.plot.as_deref()),
                Scene::Material(a) => (&a.output, a.sweep.plot.as_deref()),
            },
            Command::Solve { scene } => match scene {
                solve::SolveScene::ThinLayer(a) => (&a.output, None),
                solve::SolveScene::Degenerate(a) => (&a.solve.output, None),
            },
            Command::Sweep {
                scene: solve::SweepScene::ThinLayer(a),
            } => (&a.output, a.plot.as_deref()),
            Command::Resum {
                scene: solve::ResumScene::ThinLayer(a),
            } => (&a.output, None),
            Command::Tradeoff {
                scene: solve::TradeoffScene::ThinLayer(a),
            } => (&a.output, a.plot.as_deref()),
            Command::Reproduce(a) => (&a.output, None),
            Command::Scene(a) => (&a.output, a.plot.as_deref()),
        };
        let mut d: Vec<_> = output
            .output
            .iter()
            .map(|p| (p.as_path(), "-o/--output"))
            .collect();
        d.extend(plot.map(|p| (p, "--plot")));
        d
    }
}

/// Runs a parsed command line.
pub fn run(cli: Cli) -> Result<(), CliError> {
    output::check_destinations(&cli.command.destinations())?;
    match cli.command {
        Command::Solve { scene } => solve::run_solve(scene),
        Command::Sweep { scene } => solve::run_sweep(scene),
        Command::Resum { scene } => solve::run_resum(scene),
        Command::Tradeoff { scene } => solve::run_tradeoff(scene),
        Command::Reproduce(a) => reproduce::run(a),
        Command::Scene(a) => scene::run(a),
        Command::Derive { scene } => match scene {
            Scene::ThinLayer(a) if a.lift_only => {
                let motion = a.motion()?;
                let bar = output::progress(0, "thin-layer", "primes");
                let lift = asym::perturb::ThinLayerLift::derive_with(
                    a.orders,
                    motion.needs_loads(),
                    output::primes_progress(&bar),
                )
                .map_err(|e| CliError::Failed(e.into()))?;
                bar.finish_and_clear();
                let report = asym::scene::thin_layer::lift_report_with(&lift, &motion);
                output::emit(&report.render(a.output.format), a.output.output.as_deref())
            }
            Scene::ThinLayer(a) => {
                let motion = a.motion()?;
                let bar = output::progress(0, "thin-layer", "primes");
                let series = ThinLayerSeries::derive_with(
                    a.orders,
                    motion.needs_loads(),
                    output::primes_progress(&bar),
                )
                .map_err(|e| CliError::Failed(e.into()))?;
                bar.finish_and_clear();
                let report = asym::scene::thin_layer::report_with(&series, &motion);
                output::emit(&report.render(a.output.format), a.output.output.as_deref())
            }
            Scene::SoftSlider(a) => kernels::run_soft_slider(a),
            Scene::Incompressible(a) => kernels::run_incompressible(a),
            Scene::Poroelastic(a) => kernels::run_poroelastic(a),
            Scene::BondedLayer(a) => kernels::run_bonded_layer(a),
            Scene::Sphere(a) => {
                use asym::perturb::sphere::SphereResponse;
                let report = match a.response()? {
                    Some(r) if r != SphereResponse::Winkler => {
                        asym::scene::sphere::response_report(&r)
                            .map_err(|e| CliError::Failed(e.into()))?
                    }
                    // The Winkler layer (the default) has its exact report for every n.
                    _ => {
                        let s = asym::perturb::sphere::SphereFirstOrder::derive(a.n)
                            .map_err(|e| CliError::BadInput(format!("--n: {e}")))?;
                        asym::scene::sphere::report(&s)
                    }
                };
                output::emit(&report.render(a.output.format), a.output.output.as_deref())
            }
            Scene::Journal(a) => journal::run(a),
            Scene::Material(a) => material::run(a),
            Scene::Degenerate(a) => {
                use asym::perturb::degenerate::{DegenerateFirstOrder, DegenerateGeneral};
                if let Some(w) = a.omega.as_ref().filter(|w| !w.is_zero()) {
                    return Err(CliError::BadInput(format!(
                        "--omega {w} with `derive degenerate`: only ω = 0 is modelled here. The paper's §4 and this model treat a sliding body; a spinning body whose surface is not a circle (1 + x^(2n), n ≥ 2) changes the gap in time, which the steady Reynolds equation does not describe. For a spinning cylinder use `derive thin-layer --forces --omega {w}`"
                    )));
                }
                if a.forces && a.n == Exponent::General {
                    return Err(CliError::BadInput(
                        "--forces with --n general: the drag and the shear torque are derived for one exponent at a time; give --n N (N from 1 to 200)".into(),
                    ));
                }
                let failed =
                    |e: asym::perturb::degenerate::DegenerateError| CliError::Failed(e.into());
                let report = match a.n {
                    Exponent::Value(n) => asym::scene::degenerate::report_with(
                        &DegenerateFirstOrder::derive(n).map_err(failed)?,
                        a.forces,
                    ),
                    Exponent::General => asym::scene::degenerate::general_report(
                        &DegenerateGeneral::derive().map_err(failed)?,
                    ),
                };
                output::emit(&report.render(a.output.format), a.output.output.as_deref())
            }
        },
    }
}
