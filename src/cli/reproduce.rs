//! `asym reproduce`: every number the paper states, beside ours, in every format.

use super::{output, CliError, OutputArgs};
use clap::Args;

#[derive(Args, Debug)]
pub struct ReproduceArgs {
    #[command(flatten)]
    pub output: OutputArgs,
}

pub fn run(a: ReproduceArgs) -> Result<(), CliError> {
    let bar = output::progress(0, "reproduce", "scenes");
    let r = asym::study::reproduce::reproduce().map_err(|e| CliError::Failed(e.into()))?;
    bar.finish_and_clear();
    let report = asym::study::reproduce::report(&r);
    output::emit(&report.render(a.output.format), a.output.output.as_deref())
}
