//! Where `-o` and `--plot` write: regular files only, atomically, keeping what is there
//! intact when the destination is not a regular file.

use crate::asym;
use std::os::unix::fs::{FileTypeExt, PermissionsExt};
use std::path::Path;

/// A quick command whose output is known to be nonempty.
fn derive_to(path: &Path) -> std::process::Output {
    asym(&[
        "derive",
        "degenerate",
        "--n",
        "2",
        "-o",
        path.to_str().unwrap(),
    ])
}

fn refused(out: &std::process::Output, needle: &str) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains(needle), "{err} should say {needle:?}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn a_symlink_to_a_regular_file_is_written_through_and_survives() {
    let dir = tempfile::tempdir().unwrap();
    let (file, link) = (dir.path().join("real.txt"), dir.path().join("link.txt"));
    std::fs::write(&file, "old").unwrap();
    std::os::unix::fs::symlink(&file, &link).unwrap();
    let out = derive_to(&link);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    assert!(std::fs::read_to_string(&file).unwrap().contains("351"));
}

#[test]
fn a_dangling_symlink_a_directory_and_a_missing_directory_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let link = dir.path().join("dangling.txt");
    std::os::unix::fs::symlink(dir.path().join("nowhere"), &link).unwrap();
    refused(&derive_to(&link), "leads to no file");
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    refused(&derive_to(dir.path()), "a directory");
    refused(
        &derive_to(&dir.path().join("missing").join("out.txt")),
        "does not exist",
    );
}

#[test]
fn a_fifo_is_refused_and_left_a_fifo() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("pipe");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    if !made.is_ok_and(|s| s.success()) {
        eprintln!("mkfifo unavailable: FIFO case not run");
        return;
    }
    refused(&derive_to(&fifo), "FIFO");
    assert!(std::fs::symlink_metadata(&fifo)
        .unwrap()
        .file_type()
        .is_fifo());
}

#[test]
fn a_device_behind_a_symlink_is_refused_and_not_replaced() {
    // Through a link, so that even a broken build could only replace the link, never the
    // device itself.
    let dir = tempfile::tempdir().unwrap();
    let link = dir.path().join("null");
    std::os::unix::fs::symlink("/dev/null", &link).unwrap();
    refused(&derive_to(&link), "character device");
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    assert!(std::fs::metadata("/dev/null")
        .unwrap()
        .file_type()
        .is_char_device());
}

#[test]
fn an_existing_file_keeps_its_mode() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("out.txt");
    std::fs::write(&file, "old").unwrap();
    std::fs::set_permissions(&file, std::fs::Permissions::from_mode(0o640)).unwrap();
    let out = derive_to(&file);
    assert!(out.status.success());
    let mode = std::fs::metadata(&file).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o640);
    assert!(std::fs::read_to_string(&file).unwrap().contains("351"));
    // No temporary file is left beside it.
    let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(names.len(), 1);
}

#[test]
fn usage_errors_are_one_line_under_one_prefix() {
    let out = asym(&["derive", "thin-layer", "--order", "3"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.starts_with("asym: error: ") && !err.contains("\nerror:"),
        "{err}"
    );
    assert!(err.contains("'--orders'"), "the tip survives: {err}");
}

/// A quick sweep with a plot.
fn sweep_with_plot(plot: &Path, out: Option<&Path>) -> std::process::Output {
    let mut args = vec![
        "derive",
        "incompressible",
        "--zeta",
        "1..10",
        "--points",
        "3",
        "--plot",
        plot.to_str().unwrap(),
    ];
    if let Some(o) = out {
        args.extend(["-o", o.to_str().unwrap()]);
    }
    asym(&args)
}

#[test]
fn a_plot_is_svg_and_says_so_by_its_name() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["out.png", "out", "out.svg.txt"] {
        let plot = dir.path().join(name);
        refused(&sweep_with_plot(&plot, None), "to a file ending in .svg");
        assert!(!plot.exists(), "{name} written");
    }
    let plot = dir.path().join("OUT.SVG");
    let out = sweep_with_plot(&plot, None);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(std::fs::read_to_string(&plot).unwrap().starts_with("<svg"));
}

#[test]
fn the_plot_never_overwrites_the_report_nor_outlives_it() {
    let dir = tempfile::tempdir().unwrap();
    let same = dir.path().join("both.svg");
    refused(&sweep_with_plot(&same, Some(&same)), "name the same file");
    assert!(!same.exists());
    // Through a symlink it is the same file too.
    let link = dir.path().join("link.svg");
    std::fs::write(&same, "old").unwrap();
    std::os::unix::fs::symlink(&same, &link).unwrap();
    refused(&sweep_with_plot(&link, Some(&same)), "name the same file");
    assert_eq!(std::fs::read_to_string(&same).unwrap(), "old");
    // The report cannot be written: no plot is left behind either.
    let plot = dir.path().join("plot.svg");
    let report = dir.path().join("missing").join("report.txt");
    let out = sweep_with_plot(&plot, Some(&report));
    assert_ne!(out.status.code(), Some(0));
    assert!(!plot.exists(), "a plot of a report that failed");
}

#[test]
fn a_destination_that_cannot_be_written_is_refused_before_the_computation() {
    // A 10 000-point sweep takes tens of seconds; a bad -o used to be found only after it.
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("missing").join("sweep.json");
    let mut child = std::process::Command::new(insta_cmd::get_cargo_bin("asym"))
        .args([
            "sweep",
            "thin-layer",
            "--eta",
            "0.01..10",
            "--points",
            "10000",
            "-o",
        ])
        .arg(&missing)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let start = std::time::Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if start.elapsed() > std::time::Duration::from_secs(20) {
            child.kill().unwrap();
            panic!("the sweep ran before its destination was checked");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    assert_eq!(status.code(), Some(2));
    let mut err = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().unwrap(), &mut err).unwrap();
    assert!(err.contains("does not exist"), "{err}");
}
