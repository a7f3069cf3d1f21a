//! `asym derive soft-slider | incompressible | bonded-layer | poroelastic`: arguments and runs.

use super::range::{Flag, Spacing, Sweep, POINTS_FLAG};
use super::{output, CliError, OutputArgs};
use asym::response::{BondedLayer, HalfSpace, IncompressibleLayer, PoroelasticLayer};
use clap::Args;
use std::path::PathBuf;

const Y: Flag = Flag::new("--y", HalfSpace::Y);
pub(super) const ZETA: Flag = Flag::new("--zeta", IncompressibleLayer::ZETA);
const NU: Flag = Flag::new("--nu", BondedLayer::NU);
const GAMMA: Flag = Flag::new("--gamma", PoroelasticLayer::GAMMA);
const ALPHA: Flag = Flag::new("--alpha", PoroelasticLayer::ALPHA);

/// The fluid fraction as typed: its nearest `f64` and $1 - \alpha$ correctly rounded from the
/// exact decimal, so that α = 0.9999999999999999 scales the lift by 10⁻¹⁶ (not by
/// 1 − fl(α) = 1.1·10⁻¹⁶) and α = 0.99999999999999999, whose `f64` is 1, is still accepted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FluidFraction {
    pub alpha: f64,
    pub solid: f64,
}

fn parse_alpha(s: &str) -> Result<FluidFraction, String> {
    use asym::exact::Rational;
    let t = s.trim();
    let Some(q) = asym::exact::Rational::from_decimal(t) else {
        return ALPHA.parse_value(t).map(|alpha| FluidFraction {
            alpha,
            solid: 1.0 - alpha,
        });
    };
    let solid = &Rational::one() - &q;
    if q.is_negative() || solid.signum() <= 0 {
        return Err(format!(
            "{t} is out of range: {} ({}) accepts {}",
            ALPHA.flag,
            ALPHA.domain.what,
            ALPHA.accepted()
        ));
    }
    Ok(FluidFraction {
        alpha: q.to_f64(),
        solid: solid.to_f64(),
    })
}

/// `--forces [--omega W] [--free-rotation]` on the kernel scenes.
#[derive(Args, Debug, Clone, Default)]
pub struct ForcesArgs {
    /// Also the drag D_k and the axial torque T_k at their first nonvanishing order (per unit
    /// length, in units μV√(2R/h₀) and μVR√(2R/h₀), the scene's own softness as η).
    #[arg(long)]
    pub forces: bool,
    /// The spin ω = ΩR/V, positive in the rolling sense (ω = 1: rolling without slip), read as
    /// an exact decimal (0.3 = 3/10); accepted in [−10, 10]. Needs --forces.
    #[arg(
        long,
        value_name = "W",
        allow_hyphen_values = true,
        requires = "forces"
    )]
    pub omega: Option<String>,
    /// Also the torque-free spin ω*_k of a body free to rotate. Needs --forces.
    #[arg(long, requires = "forces")]
    pub free_rotation: bool,
}

impl ForcesArgs {
    /// The request, or why ω is refused (exit 2): not a decimal, or outside its domain.
    pub fn request(&self) -> Result<Option<asym::scene::material::ForcesRequest>, CliError> {
        use asym::forces::Rotation;
        if !self.forces {
            return Ok(None);
        }
        let rotation = match &self.omega {
            None => Rotation::none(),
            Some(w) => {
                let q = asym::exact::Rational::from_decimal(w.trim()).ok_or_else(|| {
                    CliError::BadInput(format!(
                        "--omega {w}: not a decimal number; ω ({}) accepts {}",
                        Rotation::OMEGA.what,
                        Rotation::OMEGA.accepted()
                    ))
                })?;
                Rotation::new(q).map_err(|e| CliError::BadInput(format!("--omega {w}: {e}")))?
            }
        };
        Ok(Some(asym::scene::material::ForcesRequest {
            rotation,
            free_rotation: self.free_rotation,
        }))
    }
}

#[derive(Args, Debug)]
pub struct SoftSliderArgs {
    #[arg(long = "y", value_name = "Y", default_value = "1000", value_parser = Y.value_parser(), allow_hyphen_values = true,
        help = format!("{} The paper's long cylinder: 1000.", Y.help(false)))]
    pub y: f64,
    /// Also locate the maximum of the lift over η by full nonlinear solves (5–25 s; exits 1
    /// when L(η) has no interior maximum before the solutions end, as for Y ≲ 2).
    #[arg(long)]
    pub maximum: bool,
    #[command(flatten)]
    pub forces: ForcesArgs,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// A sweep's extra options.
#[derive(Args, Debug)]
pub struct SweepArgs {
    #[arg(long, value_name = "N", value_parser = POINTS_FLAG.parser::<usize>(), allow_hyphen_values = true,
        help = POINTS_FLAG.help("Number of log-spaced points of a range A..B (default 25)"))]
    pub points: Option<usize>,
    /// Also draw the coefficient and its asymptotes to FILE (SVG; needs a range A..B).
    #[arg(long, value_name = "FILE.svg", value_parser = output::parse_plot_path)]
    pub plot: Option<PathBuf>,
}

#[derive(Args, Debug)]
pub struct IncompressibleArgs {
    #[arg(long, value_name = "Z|A..B", value_parser = ZETA.sweep_parser(), allow_hyphen_values = true,
        help = format!("{} Below 1e-100, C_i ≈ (15π²/4)ζ³ is too small for double precision: exit 1.", ZETA.help(true)))]
    pub zeta: Sweep,
    #[command(flatten)]
    pub forces: ForcesArgs,
    #[command(flatten)]
    pub sweep: SweepArgs,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// A Poisson ratio as typed: one exact decimal (its `f64` and the rational itself, so that
/// 1 − 2ν keeps its digits next to 1/2), or a range of `f64`s.
#[derive(Clone, Debug, PartialEq)]
pub enum PoissonSweep {
    Single(asym::exact::Rational),
    Range(Sweep),
}

fn parse_nu(s: &str) -> Result<PoissonSweep, String> {
    use asym::exact::Rational;
    let t = s.trim();
    if t.contains("..") {
        return NU.parse_sweep(t).map(PoissonSweep::Range);
    }
    let Some(q) = asym::exact::Rational::from_decimal(t) else {
        // Not a plain decimal (e.g. `nan`, `1/3`): the common parser says why.
        return NU
            .parse_value(t)
            .map(|v| PoissonSweep::Single(Rational::from_f64_exact(v)));
    };
    // −1 < ν ≤ 1/2, decided on the exact decimal (0.50000000000000001 rounds onto 1/2).
    if q <= Rational::from(-1) || q > Rational::ratio(1, 2) {
        return Err(format!(
            "{t} is out of range: {} ({}) accepts {}",
            NU.flag,
            NU.domain.what,
            NU.accepted()
        ));
    }
    Ok(PoissonSweep::Single(q))
}

/// `--nu N` as a single exact decimal (for `derive sphere --response bonded-layer`).
pub(super) fn parse_exact_nu(s: &str) -> Result<asym::exact::Rational, String> {
    match parse_nu(s)? {
        PoissonSweep::Single(q) => Ok(q),
        PoissonSweep::Range(_) => Err(format!("{s:?}: --nu takes one value here, not a range")),
    }
}

#[derive(Args, Debug)]
pub struct BondedLayerArgs {
    #[arg(long, value_name = "Z|A..B", value_parser = ZETA.sweep_parser(), allow_hyphen_values = true,
        help = ZETA.help(true))]
    pub zeta: Sweep,
    #[arg(long, value_name = "N|A..B", value_parser = parse_nu, allow_hyphen_values = true,
        help = format!("{} A single value is read as an exact decimal (0.3 = 3/10: the thin-layer coefficients are exact rationals, and 1 − 2ν keeps its digits next to 1/2); a range is spaced linearly.", NU.help(true)))]
    pub nu: PoissonSweep,
    #[command(flatten)]
    pub sweep: SweepArgs,
    #[command(flatten)]
    pub output: OutputArgs,
}

#[derive(Args, Debug)]
pub struct PoroelasticArgs {
    #[arg(long, value_name = "G|A..B", value_parser = GAMMA.sweep_parser(), allow_hyphen_values = true,
        help = GAMMA.help(true))]
    pub gamma: Sweep,
    #[arg(long, value_name = "A", default_value = "0", value_parser = parse_alpha, allow_hyphen_values = true,
        help = format!("{} Read as an exact decimal so that 1 − α keeps its digits (α = 0.99999999999999999 scales the lift by 1e-17).", ALPHA.help(false)))]
    pub alpha: FluidFraction,
    #[command(flatten)]
    pub forces: ForcesArgs,
    #[command(flatten)]
    pub sweep: SweepArgs,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// The points of a sweep; `--points` and `--plot` make sense only with a range.
pub(super) fn points(what: &str, s: Sweep, a: &SweepArgs) -> Result<Option<Vec<f64>>, CliError> {
    match s {
        Sweep::Single(_) => {
            if a.points.is_some() || a.plot.is_some() {
                return Err(CliError::BadInput(format!(
                    "--points and --plot need a range: give {what} as A..B (e.g. {what} 1e-3..1e3)"
                )));
            }
            Ok(None)
        }
        // Log spacing lands on 0.009999999999999995 for 1e-2; 12 significant digits are
        // what a reader expects and are far finer than any feature of the coefficients.
        Sweep::Range { .. } => Ok(Some(tidy(s.points(a.points.unwrap_or(25), Spacing::Log)))),
    }
}

pub fn run_soft_slider(a: SoftSliderArgs) -> Result<(), CliError> {
    let s = asym::scene::soft_slider::SoftSlider::derive(a.y)
        .map_err(|e| CliError::Failed(e.into()))?;
    let forces = a.forces.request()?;
    let mut report = asym::scene::soft_slider::report(&s);
    if let Some(f) = &forces {
        asym::scene::soft_slider::add_forces(&mut report, &s, f)
            .map_err(|e| CliError::Failed(e.into()))?;
    }
    if a.maximum {
        let bar = output::progress(0, "soft-slider maximum", "solves");
        let found = asym::study::slider_maximum::slider_maximum(a.y, &mut |done, expected| {
            output::set_total(&bar, expected as u64);
            bar.set_position(done as u64);
        });
        bar.finish_and_clear();
        let maximum = found.map_err(|e| CliError::Failed(e.into()))?;
        asym::scene::soft_slider::add_maximum(&mut report, a.y, &maximum);
    }
    output::emit(&report.render(a.output.format), a.output.output.as_deref())
}

pub fn run_incompressible(a: IncompressibleArgs) -> Result<(), CliError> {
    use asym::scene::incompressible::{report, sweep};
    let forces = a.forces.request()?;
    if forces.is_some() && matches!(a.zeta, Sweep::Range { .. }) {
        // Each point costs three O(N²) grid solutions (≈ 1 s): a sweep would be slow.
        return Err(CliError::BadInput(
            "--forces on the incompressible layer takes a single ζ, not a range: each value needs three grid solutions with an O(N²) convolution".into(),
        ));
    }
    let (report, plot) = match (a.zeta, points("--zeta", a.zeta, &a.sweep)?) {
        (_, Some(p)) => {
            let (r, plot) = sweep(&p).map_err(|e| CliError::Failed(e.into()))?;
            (r, Some(plot))
        }
        (Sweep::Single(z), None) => {
            let mut r = report(z).map_err(|e| CliError::Failed(e.into()))?;
            if let Some(f) = &forces {
                use asym::scene::incompressible::LayerForcesError;
                asym::scene::incompressible::add_forces(&mut r, z, f).map_err(|e| match e {
                    LayerForcesError::Range(e) => CliError::BadInput(e.to_string()),
                    e => CliError::Failed(e.into()),
                })?;
            }
            (r, None)
        }
        (Sweep::Range { .. }, None) => unreachable!("a range always has points"),
    };
    emit_sweep(&report, &a.output, &a.sweep, plot.as_ref())
}

pub fn run_bonded_layer(a: BondedLayerArgs) -> Result<(), CliError> {
    use asym::scene::bonded_layer::{report, sweep};
    let failed = |e: asym::response::bonded_layer::BelowDoubleRange| CliError::Failed(e.into());
    let (report, plot) = match (&a.nu, a.zeta) {
        (PoissonSweep::Single(nu), Sweep::Single(z)) => {
            if a.sweep.points.is_some() || a.sweep.plot.is_some() {
                return Err(CliError::BadInput(
                    "--points and --plot need a range: give --zeta or --nu as A..B (e.g. --zeta 1e-3..1e3)".into(),
                ));
            }
            let layer = BondedLayer::with_exact_ratio(z, nu)
                .map_err(|e| CliError::BadInput(format!("--nu: {e}")))?;
            (report(&layer, nu).map_err(failed)?, None)
        }
        (nu, zeta) => {
            let n = a.sweep.points.unwrap_or(25);
            let zetas = match zeta {
                Sweep::Single(z) => vec![z],
                range => tidy(range.points(n, Spacing::Log)),
            };
            let nus = match nu {
                PoissonSweep::Single(q) => vec![q.to_f64()],
                PoissonSweep::Range(range) => tidy(range.points(n, Spacing::Linear)),
            };
            let (r, plot) = sweep(&zetas, &nus).map_err(failed)?;
            (r, Some(plot))
        }
    };
    emit_sweep(&report, &a.output, &a.sweep, plot.as_ref())
}

/// Range points to 12 significant digits (see [`points`]).
fn tidy(v: Vec<f64>) -> Vec<f64> {
    v.into_iter()
        .map(|v| format!("{v:.11e}").parse().expect("a formatted f64 parses"))
        .collect()
}

pub fn run_poroelastic(a: PoroelasticArgs) -> Result<(), CliError> {
    use asym::scene::poroelastic::{report, sweep};
    let forces = a.forces.request()?;
    let (report, plot) = match (a.gamma, points("--gamma", a.gamma, &a.sweep)?) {
        (_, Some(p)) => {
            let (mut r, plot) = sweep(&p, a.alpha.alpha, a.alpha.solid);
            if let Some(f) = &forces {
                asym::scene::poroelastic::add_sweep_forces(
                    &mut r,
                    &p,
                    a.alpha.alpha,
                    a.alpha.solid,
                    f,
                )
                .map_err(|e| CliError::Failed(e.into()))?;
            }
            (r, Some(plot))
        }
        (Sweep::Single(g), None) => {
            let mut r = report(g, a.alpha.alpha, a.alpha.solid);
            if let Some(f) = &forces {
                asym::scene::poroelastic::add_forces(&mut r, g, a.alpha.alpha, a.alpha.solid, f)
                    .map_err(|e| CliError::Failed(e.into()))?;
            }
            (r, None)
        }
        (Sweep::Range { .. }, None) => unreachable!("a range always has points"),
    };
    emit_sweep(&report, &a.output, &a.sweep, plot.as_ref())
}

/// The report, and the plot when `--plot` asked for one (written only after the report).
pub(super) fn emit_sweep(
    report: &asym::export::Report,
    out: &super::OutputArgs,
    sweep: &SweepArgs,
    plot: Option<&asym::export::plot::Plot>,
) -> Result<(), CliError> {
    output::emit_with_plot(
        &report.render(out.format),
        out.output.as_deref(),
        sweep.plot.as_deref().zip(plot),
    )
}
