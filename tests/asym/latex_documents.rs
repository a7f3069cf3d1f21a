//! Every `--format latex` document compiles with pdflatex and with lualatex, as a user would
//! run them: every command of the README's tour (`tour::TOUR`) and every derivation of
//! `derivations/` (its regenerate command with `--format latex`). No errors, and no line
//! wider than the page by more than 10pt (`Overfull \hbox` in the log).
//!
//! Locally the test says loudly when an engine is missing and passes; with
//! `ASYM_REQUIRE_TOOLS=1` (or the older `ASYM_REQUIRE_TEX=1`), set by `.ci/run`, it fails.

use crate::asym;
use crate::tour::{with_format, TOUR};

/// The widest overflow a document may have, in points: TeX's own tolerance for a visible
/// overflow is a few points; anything wider runs into the margin.
const OVERFULL_LIMIT_PT: f64 = 10.0;

const ENGINES: &[&str] = &["pdflatex", "lualatex"];

pub(crate) fn tools_required() -> bool {
    ["ASYM_REQUIRE_TOOLS", "ASYM_REQUIRE_TEX"]
        .iter()
        .any(|v| std::env::var_os(v).is_some_and(|s| !s.is_empty() && s != "0"))
}

fn available(engine: &str) -> bool {
    std::process::Command::new(engine)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

/// The derivations' commands with `--format latex` (the tour's documents come from
/// `tour::outputs`, run once for every document test).
fn derivation_documents() -> Vec<Vec<&'static str>> {
    let tour: Vec<Vec<&str>> = TOUR.iter().map(|a| with_format(a, "latex")).collect();
    let mut docs: Vec<Vec<&str>> = Vec::new();
    let derivations = crate::derivations::DERIVATIONS
        .iter()
        .map(|(args, _)| *args)
        .chain([crate::viscoelastic::DERIVATION.0]);
    for args in derivations {
        let args: Vec<&str> = args
            .iter()
            .map(|&a| if a == "markdown" { "latex" } else { a })
            .collect();
        if !docs.contains(&args) && !tour.contains(&args) {
            docs.push(args);
        }
    }
    docs
}

/// The overflows of a TeX log, in points.
fn overfull_boxes(log: &str) -> Vec<f64> {
    log.lines()
        .filter_map(|l| l.strip_prefix("Overfull \\hbox ("))
        .filter_map(|l| l.split_once("pt too wide").map(|(w, _)| w))
        .filter_map(|w| w.parse().ok())
        .collect()
}

/// `None` when `tex` compiles cleanly with `engine` in `dir`, else what went wrong.
fn compile(engine: &str, dir: &std::path::Path, name: &str, tex: &[u8]) -> Option<String> {
    let dir = dir.join(engine);
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(format!("{name}.tex"));
    std::fs::write(&file, tex).unwrap();
    let run = std::process::Command::new(engine)
        .args(["-interaction=nonstopmode", "-halt-on-error"])
        .arg(format!("-output-directory={}", dir.display()))
        .arg(&file)
        .output()
        .unwrap();
    let log = std::fs::read_to_string(dir.join(format!("{name}.log")))
        .unwrap_or_else(|_| String::from_utf8_lossy(&run.stdout).into_owned());
    if !run.status.success() {
        let error: Vec<&str> = log
            .lines()
            .skip_while(|l| !l.starts_with('!'))
            .take(4)
            .collect();
        return Some(format!("does not compile: {}", error.join(" / ")));
    }
    let widest = overfull_boxes(&log).into_iter().fold(0.0, f64::max);
    (widest > OVERFULL_LIMIT_PT).then(|| format!("a line {widest:.0}pt wider than the page"))
}

#[test]
fn every_latex_document_compiles_with_pdflatex_and_lualatex() {
    let engines: Vec<&str> = ENGINES.iter().copied().filter(|e| available(e)).collect();
    for missing in ENGINES.iter().filter(|e| !engines.contains(e)) {
        assert!(
            !tools_required(),
            "ASYM_REQUIRE_TOOLS is set but {missing} is missing"
        );
        eprintln!(
            "\n*** {missing} is not installed: the LaTeX documents were NOT compiled with it ***\n"
        );
    }
    if engines.is_empty() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let derivations: Vec<(String, Vec<u8>)> = std::thread::scope(|scope| {
        let runs: Vec<_> = derivation_documents()
            .into_iter()
            .map(|args| {
                scope.spawn(move || {
                    let out = asym(&args);
                    assert!(
                        out.status.success(),
                        "{args:?}: {}",
                        String::from_utf8_lossy(&out.stderr)
                    );
                    (args.join(" "), out.stdout)
                })
            })
            .collect();
        runs.into_iter().map(|r| r.join().unwrap()).collect()
    });
    let docs: Vec<(&str, &[u8])> = crate::tour::outputs("latex")
        .iter()
        .map(|(c, tex)| (c.as_str(), tex.as_bytes()))
        .chain(
            derivations
                .iter()
                .map(|(c, tex)| (c.as_str(), tex.as_slice())),
        )
        .collect();
    let failures: Vec<String> = std::thread::scope(|scope| {
        let runs: Vec<_> = docs
            .iter()
            .enumerate()
            .map(|(i, &(command, tex))| {
                let (dir, engines) = (dir.path(), &engines);
                scope.spawn(move || {
                    engines
                        .iter()
                        .filter_map(|e| {
                            compile(e, dir, &format!("doc{i}"), tex)
                                .map(|why| format!("{e} `asym {command}`: {why}"))
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        runs.into_iter().flat_map(|r| r.join().unwrap()).collect()
    });
    assert!(
        failures.is_empty(),
        "LaTeX documents that fail:\n{}",
        failures.join("\n")
    );
}

#[test]
fn the_log_parser_finds_overfull_boxes() {
    // The check is only as good as its reading of the log.
    let log = "x\nOverfull \\hbox (1370.1234pt too wide) in paragraph at lines 5--6\n\
               Overfull \\hbox (0.5pt too wide) detected at line 9\nUnderfull \\hbox (badness 10000)\n";
    assert_eq!(overfull_boxes(log), vec![1370.1234, 0.5]);
}

#[test]
fn a_document_too_wide_for_the_page_fails() {
    // The check must be able to fail: a formula of 400 digits on one line.
    let Some(engine) = ENGINES.iter().find(|e| available(e)) else {
        assert!(
            !tools_required(),
            "ASYM_REQUIRE_TOOLS is set but no TeX engine is installed"
        );
        eprintln!("\n*** no TeX engine: the failing-document check did NOT run ***\n");
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let tex = format!(
        "\\documentclass{{article}}\\begin{{document}}\\[ {} \\]\\end{{document}}\n",
        "1234567890".repeat(40)
    );
    let why = compile(engine, dir.path(), "wide", tex.as_bytes());
    assert!(why.is_some_and(|w| w.contains("wider than the page")));
    let why = compile(
        engine,
        dir.path(),
        "broken",
        b"\\documentclass{article}\\begin{document}$x^\\end{document}",
    );
    assert!(why.is_some_and(|w| w.contains("does not compile")));
}
