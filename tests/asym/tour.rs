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
    &[
        "derive",
        "thin-layer",
        "--orders",
        "5",
        "--forces",
        "--free-rotation",
    ],
    &[
        "derive",
        "thin-layer",
        "--orders",
        "41",
        "--lift-only",
        "--forces",
        "--omega",
        "0.3",
    ],
    &["derive", "degenerate", "--n", "2"],
    &["derive", "degenerate", "--n", "2", "--forces"],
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
    &["derive", "bonded-layer", "--zeta", "0.5", "--nu", "0.3"],
    &["derive", "sphere"],
    &["derive", "sphere", "--n", "3"],
    &["derive", "sphere", "--response", "half-space"],
    &[
        "derive",
        "sphere",
        "--response",
        "bonded-layer",
        "--zeta",
        "0.5",
        "--nu",
        "0.3",
    ],
    &["scene", "scenes/hydrogel-cylinder.toml"],
    &["scene", "scenes/cartilage.toml"],
    &["scene", "scenes/lined-journal.toml"],
    &["scene", "scenes/sphere-coating.toml"],
    &[
        "scene",
        "scenes/pdms-coating.toml",
        "--sweep",
        "motion.speed=1e-3..1e-2",
        "--points",
        "3",
    ],
    &[
        "derive",
        "bonded-layer",
        "--zeta",
        "1e-3..1e3",
        "--nu",
        "0..0.5",
        "--points",
        "3",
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
        "0.5",
        "--forces",
        "--omega",
        "0.3",
        "--free-rotation",
    ],
    &[
        "derive",
        "poroelastic",
        "--gamma",
        "1",
        "--forces",
        "--free-rotation",
    ],
    &["derive", "soft-slider", "--forces", "--omega", "1"],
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
    &["derive", "journal", "--eps-x", "0.3", "--forces"],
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
    &[
        "solve",
        "thin-layer",
        "--eta",
        "0.5",
        "--forces",
        "--omega",
        "0.5",
    ],
    &["solve", "thin-layer", "--eta", "1", "--free-rotation"],
    &["solve", "degenerate", "--n", "2", "--eta", "1", "--forces"],
    &[
        "sweep",
        "thin-layer",
        "--eta",
        "1..3",
        "--points",
        "3",
        "--forces",
        "--omega",
        "1",
    ],
    &["sweep", "thin-layer", "--eta", "1..3", "--points", "5"],
    &["resum", "thin-layer", "--orders", "21"],
    &["tradeoff", "thin-layer", "--points", "3"],
    &["reproduce"],
];

/// `tour` entry `args` with `--format format`, as one argument list.
pub fn with_format<'a>(args: &[&'a str], format: &'a str) -> Vec<&'a str> {
    [args, &["--format", format][..]].concat()
}

/// `(command line, standard output)` of every [`TOUR`] entry with `--format format`, run once
/// per test binary (the entries in parallel threads) and shared by every test that reads that
/// format: the tour is the slowest part of the suite, so it is never run twice for one format.
pub fn outputs(format: &'static str) -> &'static [(String, String)] {
    use std::sync::OnceLock;
    static TEXT: OnceLock<Vec<(String, String)>> = OnceLock::new();
    static MARKDOWN: OnceLock<Vec<(String, String)>> = OnceLock::new();
    static LATEX: OnceLock<Vec<(String, String)>> = OnceLock::new();
    static JSON: OnceLock<Vec<(String, String)>> = OnceLock::new();
    let cell = match format {
        "text" => &TEXT,
        "markdown" => &MARKDOWN,
        "latex" => &LATEX,
        "json" => &JSON,
        other => panic!("not a format: {other}"),
    };
    cell.get_or_init(|| run_all(TOUR, format))
}

/// `asym <args> --format format` for each entry, in parallel threads, each asserted to succeed.
pub fn run_all(commands: &[&[&str]], format: &str) -> Vec<(String, String)> {
    std::thread::scope(|scope| {
        let runs: Vec<_> = commands
            .iter()
            .map(|args| {
                scope.spawn(move || {
                    let out = crate::asym(&with_format(args, format));
                    assert!(
                        out.status.success(),
                        "{args:?} --format {format}: {}",
                        String::from_utf8_lossy(&out.stderr)
                    );
                    (args.join(" "), String::from_utf8(out.stdout).unwrap())
                })
            })
            .collect();
        runs.into_iter().map(|r| r.join().unwrap()).collect()
    })
}
