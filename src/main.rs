//! `asym`: parse, run, map errors to exit codes (0 success, 1 failed computation, 2 bad input).

use clap::Parser;

fn main() {
    // Clap reports its own usage errors with exit code 2 and help/version with 0.
    let cli = asym::cli::Cli::parse();
    if let Err(e) = asym::cli::run(cli) {
        eprintln!("asym: error: {e:#}");
        std::process::exit(e.exit_code());
    }
}
