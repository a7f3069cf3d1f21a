//! Every formula of every markdown output renders with KaTeX, as a markdown viewer would show
//! it: each `$…$` and `$$…$$` of every `--format markdown` output of the README's tour and of
//! every file in `derivations/`, through `scripts/katex_check.mjs` with `throwOnError: true`
//! and `strict: "error"` (so that prose set as math, Unicode text in math and a `\\` that does
//! nothing in a display fail too).
//!
//! KaTeX is the npm package, installed into `node_modules` by `npm install` at the repository
//! root (`package.json`). Locally the test says loudly when node or KaTeX is missing and passes;
//! with `ASYM_REQUIRE_TOOLS=1` (set by `.ci/run`) it fails.

use crate::latex_documents::tools_required;
use std::path::{Path, PathBuf};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The checker's verdict on `files`: `None` when node or KaTeX is missing (said loudly, and a
/// failure when the tools are required), else the number of formulas and the failures.
fn katex_check(files: &[PathBuf]) -> Option<(u64, Vec<String>)> {
    let run = std::process::Command::new("node")
        .arg(root().join("scripts/katex_check.mjs"))
        .args(files)
        .current_dir(root())
        .output();
    let missing = match &run {
        Err(e) => Some(format!("node is not installed ({e})")),
        Ok(out) if out.status.code() == Some(2) => {
            Some(String::from_utf8_lossy(&out.stderr).trim().to_string())
        }
        Ok(_) => None,
    };
    if let Some(why) = missing {
        assert!(!tools_required(), "ASYM_REQUIRE_TOOLS is set but {why}");
        eprintln!("\n*** {why}: the markdown formulas were NOT rendered with KaTeX ***\n");
        return None;
    }
    let out = run.unwrap();
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "katex_check.mjs wrote no report ({e}): {}",
            String::from_utf8_lossy(&out.stderr)
        )
    });
    let failures = report["failures"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| {
            format!(
                "{}:{}: {} in `{}`",
                f["file"].as_str().unwrap_or_default(),
                f["line"],
                f["error"].as_str().unwrap_or_default(),
                f["tex"].as_str().unwrap_or_default()
            )
        })
        .collect();
    Some((report["formulas"].as_u64().unwrap(), failures))
}

#[test]
fn every_markdown_formula_renders_with_katex() {
    let dir = tempfile::tempdir().unwrap();
    // The tour's markdown, run once for every document test; each file is named by its
    // command, so that a failure says which it is.
    let mut files: Vec<PathBuf> = crate::tour::outputs("markdown")
        .iter()
        .enumerate()
        .map(|(i, (command, markdown))| {
            let path = dir
                .path()
                .join(format!("{i:02}-{}.md", command.replace([' ', '/'], "_")));
            std::fs::write(&path, markdown).unwrap();
            path
        })
        .collect();
    let mut derivations: Vec<PathBuf> = std::fs::read_dir(root().join("derivations"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    derivations.sort();
    assert!(!derivations.is_empty());
    files.append(&mut derivations);
    let Some((formulas, failures)) = katex_check(&files) else {
        return;
    };
    assert!(
        formulas > 1000,
        "only {formulas} formulas found: is the extraction broken?"
    );
    assert!(
        failures.is_empty(),
        "{} of {formulas} formulas fail in KaTeX:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn the_katex_check_rejects_what_a_reader_would_see_broken() {
    // The faults the markdown once had, each of which the check must catch.
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.md");
    std::fs::write(
        &bad,
        "prose set as math: $\\text{≤1e-13}$\n\n\
         $$\n\\text{sign: L = ∫ p dθ}\n$$\n\n\
         $$\na = 1,\\\\ b = 2\n$$\n\n\
         an unknown command $\\frob{x}$ and an unclosed $x\n\n\
         `$not math$` and $\\frac{1}{2}$ are fine\n",
    )
    .unwrap();
    let Some((formulas, failures)) = katex_check(&[bad]) else {
        return;
    };
    assert_eq!(formulas, 6, "{failures:?}");
    assert_eq!(failures.len(), 5, "{failures:?}");
}
