//! Where output goes: standard output, or a file replaced atomically; progress on a terminal.

use super::CliError;
use anyhow::Context;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

/// A progress bar on stderr when stderr is a terminal, and an invisible one otherwise. With
/// `len = 0` (the total not yet known) it stays invisible until [`set_total`] gives the total,
/// so that it never flashes `0/0`.
pub(super) fn progress(len: u64, what: &str, unit: &str) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let target = if len == 0 {
        ProgressDrawTarget::hidden()
    } else {
        ProgressDrawTarget::stderr()
    };
    let bar = ProgressBar::with_draw_target(Some(len), target);
    bar.set_style(
        ProgressStyle::with_template(&format!(
            "{{msg}} {unit} {{pos}}/{{len}} {{wide_bar}} {{elapsed}}"
        ))
        .expect("valid template"),
    );
    bar.set_message(what.to_string());
    bar
}

/// Sets the total of a bar made by [`progress`], showing it (on a terminal) once the total is
/// known.
pub(super) fn set_total(bar: &ProgressBar, len: u64) {
    if bar.length() == Some(len) {
        return;
    }
    let unsized_until_now = bar.length() == Some(0);
    bar.set_length(len);
    if unsized_until_now && len > 0 && std::io::stderr().is_terminal() {
        bar.set_draw_target(ProgressDrawTarget::stderr());
    }
}

/// A progress callback `(done, expected)` for the multimodular engines, whose estimate of
/// the primes they need can grow as they go.
pub(super) fn primes_progress(bar: &ProgressBar) -> impl FnMut(usize, usize) + '_ {
    move |done, expected| {
        set_total(bar, expected as u64);
        bar.set_position(done as u64);
    }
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
    let target = destination(path, "-o/--output")?;
    write_atomically(&target, content).map_err(CliError::Failed)
}

/// The report, and with it the plot of a sweep: both destinations are checked before anything
/// is written, the report is written first, and the plot only once the report is safe, so
/// that a failed report never leaves a plot of it behind.
pub(super) fn emit_with_plot(
    content: &str,
    path: Option<&Path>,
    plot: Option<(&Path, &asym::export::plot::Plot)>,
) -> Result<(), CliError> {
    let Some((plot_path, plot)) = plot else {
        return emit(content, path);
    };
    let mut files: Vec<(&Path, &str)> = path.map(|p| (p, "-o/--output")).into_iter().collect();
    files.push((plot_path, "--plot"));
    check_destinations(&files)?;
    let plot_target = destination(plot_path, "--plot")?;
    let svg = plot
        .to_svg()
        .map_err(|e| CliError::Failed(anyhow::Error::new(e).context("drawing the plot")))?;
    emit(content, path)?;
    write_atomically(&plot_target, &svg).map_err(CliError::Failed)
}

/// Refuses, before anything is computed, destinations that could never be written (the
/// write itself checks again: the file system may change meanwhile), and a plot that would
/// overwrite the report.
pub(super) fn check_destinations(files: &[(&Path, &str)]) -> Result<(), CliError> {
    let resolved = files
        .iter()
        .map(|(path, flag)| destination(path, flag).map(|real| (*path, real)))
        .collect::<Result<Vec<_>, _>>()?;
    if let [(report, a), (plot, b)] = resolved.as_slice() {
        if same_file(a, b) {
            return Err(CliError::BadInput(format!(
                "-o {} and --plot {} name the same file: the plot would overwrite the report; give them different paths",
                report.display(),
                plot.display()
            )));
        }
    }
    Ok(())
}

/// `--plot FILE`: the plots are SVG, so the file must say so; nothing is inferred from another
/// extension (a `.png` holding SVG would open as a broken image).
pub fn parse_plot_path(s: &str) -> Result<std::path::PathBuf, String> {
    let p = std::path::PathBuf::from(s);
    match p.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("svg") => Ok(p),
        Some(e) => Err(format!(
            "{s:?} ends in .{e}: --plot writes SVG only, to a file ending in .svg"
        )),
        None => Err(format!(
            "{s:?} has no extension: --plot writes SVG only, to a file ending in .svg"
        )),
    }
}

/// Where a write to `path` really lands, refused unless it is a regular file (or a new file
/// in an existing directory): a symlink is followed to the regular file it leads to, so the
/// link survives; directories, FIFOs, devices, sockets and dangling links are refused, since
/// replacing them by a regular file would destroy them.
fn destination(path: &Path, flag: &str) -> Result<PathBuf, CliError> {
    use std::fs;
    let refuse = |why: String| {
        Err(CliError::BadInput(format!(
            "{flag} {}: {why}; {flag} writes a regular file (a new one, or one that exists)",
            path.display()
        )))
    };
    match fs::symlink_metadata(path) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            let dir = parent(path);
            match fs::metadata(dir) {
                Ok(m) if m.is_dir() => Ok(path.to_path_buf()),
                Ok(_) => refuse(format!("{} is not a directory", dir.display())),
                Err(_) => refuse(format!("the directory {} does not exist", dir.display())),
            }
        }
        Err(e) => Err(CliError::Failed(
            anyhow::Error::new(e).context(format!("examining {}", path.display())),
        )),
        Ok(m) if m.file_type().is_symlink() => match fs::canonicalize(path) {
            Ok(real) if fs::metadata(&real).is_ok_and(|m| m.is_file()) => Ok(real),
            Ok(real) => refuse(format!(
                "a symbolic link to {}, which is {}",
                real.display(),
                fs::metadata(&real)
                    .map(|m| kind(&m.file_type()))
                    .unwrap_or("not readable")
            )),
            Err(_) => refuse("a symbolic link that leads to no file".into()),
        },
        Ok(m) if m.is_file() => Ok(path.to_path_buf()),
        Ok(m) => refuse(format!("it is {}", kind(&m.file_type()))),
    }
}

/// What a file that is not a regular file is, in words.
fn kind(t: &std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_dir() {
        "a directory"
    } else if t.is_file() {
        "a regular file"
    } else {
        "not a regular file"
    }
}

fn parent(path: &Path) -> &Path {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

/// Whether two destinations (as [`destination`] resolved them) are one file.
fn same_file(a: &Path, b: &Path) -> bool {
    let identity = |p: &Path| {
        std::fs::canonicalize(parent(p))
            .ok()
            .zip(p.file_name())
            .map(|(d, n)| d.join(n))
    };
    match (identity(a), identity(b)) {
        (Some(x), Some(y)) => x == y,
        _ => a == b,
    }
}

/// Writes `content` to the regular file `path` through a temporary file beside it and a
/// rename: a reader sees the old file or the new one, never half of one, and a failure
/// leaves the old file as it was. An existing file keeps its permissions.
fn write_atomically(path: &Path, content: &str) -> anyhow::Result<()> {
    let dir = parent(path);
    let name = path
        .file_name()
        .with_context(|| format!("{} is not a file name", path.display()))?;
    let tmp = dir.join(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let permissions = std::fs::metadata(path).ok().map(|m| m.permissions());
    let result = (|| {
        let mut f = std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&tmp)?;
        f.write_all(content.as_bytes())?;
        if let Some(p) = permissions {
            f.set_permissions(p)?;
        }
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.with_context(|| format!("writing {}", path.display()))
}
