//! `asym`: parse, run, map errors to exit codes (0 success, 1 failed computation, 2 bad input).
//!
//! The command line is the binary's own: clap, indicatif and anyhow are used here and in
//! [`cli`] only; the library reports typed errors and progress through callbacks.

mod cli;

use clap::error::ErrorKind;
use clap::Parser;

fn main() {
    let args = match cli::Cli::try_parse() {
        Ok(args) => args,
        // Help and version go to stdout with exit code 0; a bare `asym` shows help (code 2).
        Err(e)
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) =>
        {
            e.exit()
        }
        Err(e) => {
            eprintln!("asym: error: {}", usage_error(&e));
            std::process::exit(2);
        }
    };
    if let Err(e) = cli::run(args) {
        eprintln!("asym: error: {e:#}");
        std::process::exit(e.exit_code());
    }
}

/// Clap's message on one line under the one `asym: error:` prefix: its own `error:` prefix,
/// the usage block and the "For more information" trailer dropped; tips (a similar flag that
/// exists) kept.
fn usage_error(e: &clap::Error) -> String {
    let rendered = e.render().to_string();
    let parts: Vec<String> = rendered
        .split("\n\n")
        .map(str::trim)
        .filter(|p| !p.is_empty() && !p.starts_with("Usage:") && !p.starts_with("For more"))
        .map(|p| {
            let p = p.strip_prefix("error: ").unwrap_or(p);
            p.split('\n').map(str::trim).collect::<Vec<_>>().join(" ")
        })
        .collect();
    format!("{} (see --help)", parts.join("; "))
}
