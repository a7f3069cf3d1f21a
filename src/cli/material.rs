//! `asym derive <material> --<parameter> V|A..B [--points N] [--plot FILE]`: one subcommand per
//! registered kernel material, built from its [`Material`] declaration (name, parameter,
//! domain), so that a new material needs one line in [`MATERIALS`].

use super::kernels::{emit_sweep, points, ForcesArgs, SweepArgs};
use super::range::{Flag, Sweep};
use super::{CliError, OutputArgs};
use asym::export::plot::Plot;
use asym::export::Report;
use asym::scene::material::{Material, MaterialError, Parameter};
use clap::error::ErrorKind;
use clap::{Arg, ArgMatches, Args, Command, FromArgMatches, Subcommand};
use std::marker::PhantomData;

/// The registered materials, one line each.
const MATERIALS: &[&dyn Registered] = &[&Entry::<asym::response::ViscoelasticLayer>(PhantomData)];

/// What the CLI needs of a material, object-safe.
trait Registered: Sync {
    fn scene(&self) -> &'static str;
    fn about(&self) -> &'static str;
    fn parameter(&self) -> Parameter;
    fn report(
        &self,
        value: f64,
        forces: Option<&asym::scene::material::ForcesRequest>,
    ) -> Result<Report, MaterialError>;
    fn sweep(
        &self,
        points: &[f64],
        forces: Option<&asym::scene::material::ForcesRequest>,
    ) -> Result<(Report, Plot), MaterialError>;
}

struct Entry<M>(PhantomData<fn() -> M>);

impl<M: Material> Registered for Entry<M> {
    fn scene(&self) -> &'static str {
        M::SCENE
    }
    fn about(&self) -> &'static str {
        M::ABOUT
    }
    fn parameter(&self) -> Parameter {
        M::PARAMETER
    }
    fn report(
        &self,
        value: f64,
        forces: Option<&asym::scene::material::ForcesRequest>,
    ) -> Result<Report, MaterialError> {
        let mut r = asym::scene::material::report::<M>(value)?;
        if let Some(f) = forces {
            asym::scene::material::add_forces::<M>(&mut r, value, f)?;
        }
        Ok(r)
    }
    fn sweep(
        &self,
        points: &[f64],
        forces: Option<&asym::scene::material::ForcesRequest>,
    ) -> Result<(Report, Plot), MaterialError> {
        let (mut r, plot) = asym::scene::material::sweep::<M>(points)?;
        if let Some(f) = forces {
            asym::scene::material::add_sweep_forces::<M>(&mut r, points, f)?;
        }
        Ok((r, plot))
    }
}

/// The parameter's flag for parsing and `--help`, from the material's one declaration.
fn flag(p: &Parameter) -> Flag {
    Flag::new(p.flag, p.domain)
}

/// A parsed `asym derive <material> …`.
pub struct MaterialArgs {
    material: &'static dyn Registered,
    value: Sweep,
    pub forces: ForcesArgs,
    pub sweep: SweepArgs,
    pub output: OutputArgs,
}

impl std::fmt::Debug for MaterialArgs {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MaterialArgs")
            .field("material", &self.material.scene())
            .field("value", &self.value)
            .field("sweep", &self.sweep)
            .field("output", &self.output)
            .finish()
    }
}

impl FromArgMatches for MaterialArgs {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let Some((name, sub)) = m.subcommand() else {
            return Err(clap::Error::new(ErrorKind::MissingSubcommand));
        };
        let material = MATERIALS
            .iter()
            .copied()
            .find(|e| e.scene() == name)
            .ok_or_else(|| clap::Error::new(ErrorKind::InvalidSubcommand))?;
        let value = *sub
            .get_one::<Sweep>("value")
            .ok_or_else(|| clap::Error::new(ErrorKind::MissingRequiredArgument))?;
        Ok(MaterialArgs {
            material,
            value,
            forces: ForcesArgs::from_arg_matches(sub)?,
            sweep: SweepArgs::from_arg_matches(sub)?,
            output: OutputArgs::from_arg_matches(sub)?,
        })
    }
    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        *self = MaterialArgs::from_arg_matches(m)?;
        Ok(())
    }
}

impl Subcommand for MaterialArgs {
    fn augment_subcommands(mut cmd: Command) -> Command {
        for e in MATERIALS {
            let p = e.parameter();
            let d = flag(&p);
            let value = Arg::new("value")
                .long(p.flag.trim_start_matches("--"))
                .value_name("V|A..B")
                .required(true)
                .allow_hyphen_values(true)
                .value_parser(move |s: &str| d.parse_sweep(s))
                .help(d.help(true));
            // The flattened argument groups bring their own `about`; the material's comes last.
            let sub = OutputArgs::augment_args(SweepArgs::augment_args(ForcesArgs::augment_args(
                Command::new(e.scene()).arg(value),
            )));
            cmd = cmd.subcommand(sub.about(e.about()));
        }
        cmd
    }
    fn augment_subcommands_for_update(cmd: Command) -> Command {
        MaterialArgs::augment_subcommands(cmd)
    }
    fn has_subcommand(name: &str) -> bool {
        MATERIALS.iter().any(|e| e.scene() == name)
    }
}

/// Runs `asym derive <material> …`.
pub fn run(a: MaterialArgs) -> Result<(), CliError> {
    let flag = a.material.parameter().flag;
    let refused = |e: MaterialError| CliError::BadInput(e.to_string());
    let forces = a.forces.request()?;
    let (report, plot) = match (a.value, points(flag, a.value, &a.sweep)?) {
        (_, Some(p)) => {
            let (r, plot) = a.material.sweep(&p, forces.as_ref()).map_err(refused)?;
            (r, Some(plot))
        }
        (Sweep::Single(v), None) => (
            a.material.report(v, forces.as_ref()).map_err(refused)?,
            None,
        ),
        (Sweep::Range { .. }, None) => unreachable!("a range always has points"),
    };
    emit_sweep(&report, &a.output, &a.sweep, plot.as_ref())
}
