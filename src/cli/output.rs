//! Where output goes: standard output, or a file replaced atomically; progress on a terminal.

use super::CliError;
use anyhow::Context;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::{IsTerminal, Write};
use std::path::Path;

/// A progress bar on stderr when stderr is a terminal, and an invisible one otherwise.
pub(super) fn progress(len: u64, what: &str, unit: &str) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template(&format!(
            "{{msg}} {unit} {{pos}}/{{len}} {{wide_bar}} {{elapsed}}"
        ))
        .expect("valid template"),
    );
    bar.set_message(what.to_string());
    bar
}

/// Print, or write to `path` through a temporary file and a rename so that a reader never
/// sees half a file.
pub(super) fn emit(content: &str, path: Option<&Path>) -> Result<(), CliError> {
    let Some(path) = path else {
        let mut out = std::io::stdout().lock();
        return match out.write_all(content.as_bytes()).and_then(|_| out.flush()) {
            // A closed pipe (`asym … | head`) is the reader's choice, not an error.
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
            r => r
                .context("writing to standard output")
                .map_err(CliError::Failed),
        };
    };
    write_atomically(path, content).map_err(CliError::Failed)
}

fn write_atomically(path: &Path, content: &str) -> anyhow::Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let name = path
        .file_name()
        .with_context(|| format!("{} is not a file name", path.display()))?;
    let tmp = dir.join(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(content.as_bytes())?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.with_context(|| format!("writing {}", path.display()))
}
