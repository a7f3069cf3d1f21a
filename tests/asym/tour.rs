//! The README's tour, as the document tests run it: every command and scene a user meets,
//! in the shapes they run them (ranges with few points, so that the whole tour stays quick).
//!
//! One list, shared by the tests that check what users read: LaTeX through pdflatex and
//! lualatex (`latex_documents`), markdown through KaTeX, JSON `exact` through SymPy and every
//! JSON output against the schema. A command added to the README is added here once.

/// Each entry is the argument list after `asym`, without `--format`.
pub const TOUR: &[&[&str]] = &[
    &["derive", "thin-layer", "--orders", "5"],
    &["derive", "thin-layer", "--orders", "25"],
    &["derive", "thin-layer", "--orders", "41", "--lift-only"],
    &["derive", "degenerate", "--n", "2"],
    &["derive", "degenerate", "--n", "3"],
    &["derive", "degenerate", "--n", "7"],
    &["derive", "degenerate", "--n", "general"],
    &["derive", "soft-slider", "--y", "1000"],
    &["derive", "soft-slider", "--maximum"],
    &["derive", "incompressible", "--zeta", "0.5"],
    &[
        "derive",
        "incompressible",
        "--zeta",
        "1e-3..1e3",
        "--points",
        "5",
    ],
    &["derive", "poroelastic", "--gamma", "1", "--alpha", "0.3"],
    &[
        "derive",
        "poroelastic",
        "--gamma",
        "1e-2..1e2",
        "--points",
        "5",
    ],
    &["derive", "viscoelastic", "--de", "1"],
    &[
        "derive",
        "viscoelastic",
        "--de",
        "1e-3..1e3",
        "--points",
        "5",
    ],
    &["derive", "journal", "--eps-x", "0.3"],
    &["derive", "journal", "--eps-x", "0.3", "--eps-z", "0.2"],
    &[
        "derive",
        "journal",
        "--eps-x",
        "0.01..0.999",
        "--points",
        "5",
    ],
    &["solve", "thin-layer", "--eta", "2"],
    &["solve", "degenerate", "--n", "3", "--eta", "1"],
    &["sweep", "thin-layer", "--eta", "1..3", "--points", "5"],
    &["resum", "thin-layer", "--orders", "21"],
    &["tradeoff", "thin-layer", "--points", "3"],
];

/// `tour` entry `args` with `--format format`, as one argument list.
pub fn with_format<'a>(args: &[&'a str], format: &'a str) -> Vec<&'a str> {
    [args, &["--format", format][..]].concat()
}
