//! The generated derivation files must match what the tool generates now.

use insta_cmd::get_cargo_bin;
use std::process::Command;

/// The command that regenerates each file, and the file.
pub const DERIVATIONS: &[(&[&str], &str)] = &[
    (
        &[
            "derive",
            "thin-layer",
            "--orders",
            "9",
            "--format",
            "markdown",
        ],
        "derivations/thin-layer.md",
    ),
    // Its measured costs are value ± spread cells, masked like the other numeric lines.
    (
        &["tradeoff", "thin-layer", "--format", "markdown"],
        "derivations/tradeoff-thin-layer.md",
    ),
    (
        &["derive", "soft-slider", "--format", "markdown"],
        "derivations/soft-slider.md",
    ),
    (
        &[
            "derive",
            "incompressible",
            "--zeta",
            "1e-3..1e3",
            "--points",
            "13",
            "--format",
            "markdown",
        ],
        "derivations/incompressible.md",
    ),
    (
        &[
            "derive",
            "bonded-layer",
            "--zeta",
            "1e-3..1e3",
            "--nu",
            "0..0.5",
            "--points",
            "7",
            "--format",
            "markdown",
        ],
        "derivations/bonded-layer.md",
    ),
    (
        &[
            "derive",
            "poroelastic",
            "--gamma",
            "1e-4..1e4",
            "--points",
            "17",
            "--format",
            "markdown",
        ],
        "derivations/poroelastic.md",
    ),
    (
        &[
            "derive", "journal", "--eps-x", "0.053", "--format", "markdown",
        ],
        "derivations/journal.md",
    ),
    (
        &[
            "derive", "journal", "--eps-x", "0.053", "--forces", "--format", "markdown",
        ],
        "derivations/journal-forces.md",
    ),
    (
        &["derive", "sphere", "--format", "markdown"],
        "derivations/sphere.md",
    ),
    (
        &["reproduce", "--format", "markdown"],
        "derivations/reproduction.md",
    ),
];

#[test]
fn derivation_files_are_fresh() {
    for (args, file) in DERIVATIONS {
        let out = Command::new(get_cargo_bin("asym"))
            .args(*args)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(0));
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
        let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            exact_lines(&on_disk) == exact_lines(&String::from_utf8_lossy(&out.stdout)),
            "{file} is stale: regenerate with `cargo run --release -- {} -o {file}`",
            args.join(" ")
        );
    }
}

/// The file without its numeric lines (value ± bound): those carry rounding-level digits that
/// may differ between optimisation levels, and are checked against tolerances elsewhere.
pub(crate) fn exact_lines(s: &str) -> Vec<&str> {
    s.lines()
        .filter(|l| !l.contains('±') && !l.contains("\\pm"))
        .collect()
}
