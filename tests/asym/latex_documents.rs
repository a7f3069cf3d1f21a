//! Every `--format latex` document compiles with pdflatex, as a user would run it.
//!
//! Locally the test says loudly when pdflatex is missing and passes; with
//! `ASYM_REQUIRE_TEX=1` (set by `.ci/run`, which installs TeX Live) it fails instead.

use crate::asym;

/// A quick run of every command and scene, in the shapes users run them.
const DOCUMENTS: &[&[&str]] = &[
    &["derive", "thin-layer", "--orders", "5"],
    &["derive", "thin-layer", "--orders", "41", "--lift-only"],
    &["derive", "degenerate", "--n", "2"],
    &["derive", "degenerate", "--n", "7"],
    &["derive", "degenerate", "--n", "general"],
    &["derive", "soft-slider", "--y", "1000"],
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

fn pdflatex_available() -> bool {
    std::process::Command::new("pdflatex")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

#[test]
fn every_latex_document_compiles_with_pdflatex() {
    if !pdflatex_available() {
        assert!(
            std::env::var_os("ASYM_REQUIRE_TEX").is_none(),
            "ASYM_REQUIRE_TEX is set but pdflatex is missing"
        );
        eprintln!("\n*** pdflatex is not installed: the LaTeX documents were NOT compiled ***\n");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let failures: Vec<String> = std::thread::scope(|scope| {
        let runs: Vec<_> = DOCUMENTS
            .iter()
            .enumerate()
            .map(|(i, args)| {
                let dir = dir.path();
                scope.spawn(move || {
                    let out = asym(&[args, &["--format", "latex"][..]].concat());
                    assert!(
                        out.status.success(),
                        "{args:?}: {}",
                        String::from_utf8_lossy(&out.stderr)
                    );
                    let tex = dir.join(format!("doc{i}.tex"));
                    std::fs::write(&tex, &out.stdout).unwrap();
                    let run = std::process::Command::new("pdflatex")
                        .args(["-interaction=nonstopmode", "-halt-on-error"])
                        .arg(format!("-output-directory={}", dir.display()))
                        .arg(&tex)
                        .output()
                        .unwrap();
                    let log = String::from_utf8_lossy(&run.stdout);
                    (!run.status.success()).then(|| {
                        let error: Vec<&str> = log
                            .lines()
                            .skip_while(|l| !l.starts_with('!'))
                            .take(4)
                            .collect();
                        format!("{args:?}: {}", error.join(" / "))
                    })
                })
            })
            .collect();
        runs.into_iter().filter_map(|r| r.join().unwrap()).collect()
    });
    assert!(
        failures.is_empty(),
        "documents that do not compile:\n{}",
        failures.join("\n")
    );
}
