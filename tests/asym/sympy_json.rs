//! Every JSON `exact` of the README's tour, pasted into SymPy as a user would: plain
//! `sympy.sympify(s)`, no locals (scripts/check_sympy.py holds the checks, one run over all
//! documents).
//!
//! Locally the tests say loudly when python3 or SymPy is missing and pass; with
//! `ASYM_REQUIRE_TOOLS=1` (set by `.ci/run`, which installs SymPy) they fail instead.

use serde_json::{json, Value};
use std::sync::OnceLock;

const SCRIPT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scripts/check_sympy.py");

/// Beyond the tour, for the rounding of exact values: the degenerate contacts whose values
/// were once an ulp off (n = 4) and more cosecant constants (n = 5 gives csc(3π/10), n = 9
/// csc(π/6), n = 12 csc(π/8)). (The tour's journal points, one with εz, cover the journal:
/// each journal run costs seconds.)
const MORE_VALUES: &[&[&str]] = &[
    &["derive", "degenerate", "--n", "4"],
    &["derive", "degenerate", "--n", "5"],
    &["derive", "degenerate", "--n", "6"],
    &["derive", "degenerate", "--n", "9"],
    &["derive", "degenerate", "--n", "12"],
];

/// Whether python3 with SymPy runs here; if not, says so loudly, and panics when
/// `ASYM_REQUIRE_TOOLS=1`.
fn sympy_available() -> bool {
    let ok = std::process::Command::new("python3")
        .args(["-c", "import sympy, mpmath"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        assert!(
            std::env::var("ASYM_REQUIRE_TOOLS").as_deref() != Ok("1"),
            "ASYM_REQUIRE_TOOLS=1 but python3 with sympy is missing (pip install sympy)"
        );
        eprintln!(
            "\n*** python3 with SymPy is not installed: the JSON `exact` strings were NOT checked ***\n"
        );
    }
    ok
}

/// `asym <args> --format json` for every entry, in parallel threads, as a bundle for the
/// script: `[{"command": ..., "document": ...}]`, each document asym's standard output
/// verbatim. (Not through `serde_json::Value`: without its `float_roundtrip` feature
/// serde_json parses some decimals an ulp off, e.g. 0.9945484128147873 as …872, which would
/// blame asym for the test's rounding.)
fn bundle(commands: &[&[&str]]) -> String {
    pack(&crate::tour::run_all(commands, "json"))
}

/// `(command, stdout)` pairs as the script's bundle.
fn pack(docs: &[(String, String)]) -> String {
    let docs: Vec<String> = docs
        .iter()
        .map(|(command, doc)| {
            format!(
                "{{\"command\": {}, \"document\": {doc}}}",
                Value::String(command.clone())
            )
        })
        .collect();
    format!("[{}]", docs.join(",\n"))
}

/// The tour's documents, run once for all the tests of this module.
fn tour() -> &'static str {
    static TOUR_JSON: OnceLock<String> = OnceLock::new();
    TOUR_JSON.get_or_init(|| pack(crate::tour::outputs("json")))
}

/// Runs the script on the JSON text `bundle` with `extra` arguments: its exit code and its
/// report.
fn check(bundle: &str, extra: &[&str]) -> (Option<i32>, String) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bundle.json");
    std::fs::write(&path, bundle).unwrap();
    let out = std::process::Command::new("python3")
        .arg(SCRIPT)
        .args(extra)
        .arg("--bundle")
        .arg(&path)
        .output()
        .unwrap();
    let report = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    (out.status.code(), report)
}

/// The script's verdict on the tour, run once for the tests of this module.
fn tour_report() -> &'static (Option<i32>, String) {
    static REPORT: OnceLock<(Option<i32>, String)> = OnceLock::new();
    REPORT.get_or_init(|| check(tour(), &[]))
}

/// The rows of a report's failure table whose check is one of `checks`.
fn rows<'a>(report: &'a str, checks: &[&str]) -> Vec<&'a str> {
    report
        .lines()
        .filter(|l| {
            let cols: Vec<&str> = l.split(" | ").map(str::trim).collect();
            cols.len() == 4 && checks.contains(&cols[2])
        })
        .collect()
}

/// The number before `what` in the script's summary line.
fn count(report: &str, what: &str) -> usize {
    report
        .split(what)
        .next()
        .and_then(|s| s.split_whitespace().last())
        .and_then(|n| n.parse().ok())
        .unwrap_or(0)
}

/// The whole contract: every `exact` of the tour parses with plain sympify to one expression,
/// with no Python keyword, comment, SymPy function standing for a parameter, or undefined
/// function, its free symbols listed in the document's `symbols` table, and equal to `value`
/// to its error (correctly rounded when the error is 0).
#[test]
fn every_exact_of_the_tour_parses_with_plain_sympify() {
    if !sympy_available() {
        return;
    }
    let (code, report) = tour_report();
    assert_eq!(
        *code,
        Some(0),
        "SymPy rejects exports of the tour:\n{report}"
    );
}

/// Every value with error 0 is the correctly rounded f64 of its exact value, and every other
/// value is within its error of it (the tour, and more degenerate contacts).
#[test]
fn every_error_zero_value_is_the_correctly_rounded_f64() {
    if !sympy_available() {
        return;
    }
    let (_, report) = tour_report();
    let wrong = rows(report, &["value", "rounding"]);
    assert!(
        wrong.is_empty(),
        "values of the tour:\n{}",
        wrong.join("\n")
    );
    // The checks did run: the tour has a few hundred exact values with error 0.
    let rounded = count(report, "error-0 values checked");
    assert!(
        rounded > 200,
        "only {rounded} values were checked:\n{report}"
    );
    let (code, report) = check(&bundle(MORE_VALUES), &["--only", "value,rounding"]);
    assert_eq!(code, Some(0), "values beyond the tour:\n{report}");
    let rounded = count(&report, "error-0 values checked");
    assert!(
        rounded >= 20,
        "only {rounded} values were checked:\n{report}"
    );
}

/// Exact values longer than Python's 4300-digit limit on integer literals (the journal's
/// third order at εx = 1e-160 has 4479-digit integers) still parse with plain sympify, to the
/// value they state.
#[test]
fn integers_of_thousands_of_digits_parse_with_plain_sympify() {
    if !sympy_available() {
        return;
    }
    let (code, report) = check(&bundle(&[&["derive", "journal", "--eps-x", "1e-160"]]), &[]);
    assert_eq!(code, Some(0), "{report}");
}

/// The checker itself: each defect the issue found is reported under its check, and a clean
/// document passes (so the tests above can fail).
#[test]
fn the_checker_reports_each_defect() {
    if !sympy_available() {
        return;
    }
    let symbols = json!({
        "x": { "meaning": "position", "latex": "x" },
        "lamda": { "meaning": "Lamé's first parameter", "latex": "\\lambda" },
        "zeta_": { "meaning": "thickness ratio", "latex": "\\zeta", "parameter": "zeta" },
        "zeta": { "meaning": "thickness ratio, misnamed", "latex": "\\zeta" },
    });
    let entry =
        |exact: Value, value: Value| json!({ "exact": exact, "value": value, "error": 0.0 });
    let cases: Vec<(&str, Value)> = vec![
        ("keyword", entry(json!("2*G + lambda"), Value::Null)),
        ("sympy name", entry(json!("zeta**3"), Value::Null)),
        (
            "undefined function",
            entry(json!("C_i(zeta_)/pi"), Value::Null),
        ),
        ("empty", entry(json!(""), Value::Null)),
        ("list", entry(json!(["1", "2"]), Value::Null)),
        ("parse", entry(json!("[1, 2]"), Value::Null)),
        ("comment", entry(json!("x**2  # x = 1"), Value::Null)),
        ("free symbol", entry(json!("p_0*x"), Value::Null)),
        // The degenerate L₁ (n = 2) as it was printed before double-double: an ulp high.
        (
            "rounding",
            entry(json!("351*sqrt(2)*pi/1568"), json!(0.9945484128147875)),
        ),
        ("value", entry(json!("3*pi/8"), json!(1.1781))),
        // A parameter bound through the symbols table: 15π²/4 ζ³ at ζ = 1/2, a little off.
        ("value", entry(json!("15*pi**2/4*zeta_**3"), json!(4.63))),
    ];
    // One document per defect, named after the check that must report it; one run for all.
    let docs: Vec<Value> = cases
        .iter()
        .enumerate()
        .map(|(i, (want, e))| {
            json!({
                "command": format!("case{i}-{want}"),
                "document": {
                    "parameters": { "zeta": 0.5 },
                    "symbols": symbols,
                    "lift": [ { "order": 1, "inner": [ e ] } ],
                },
            })
        })
        .collect();
    let (code, report) = check(&Value::Array(docs).to_string(), &[]);
    assert_eq!(code, Some(1), "defects not reported:\n{report}");
    let table = rows(&report, &cases.iter().map(|(w, _)| *w).collect::<Vec<_>>());
    for (i, (want, _)) in cases.iter().enumerate() {
        let label = format!("case{i}-{want}");
        assert!(
            table.iter().any(|l| {
                let cols: Vec<&str> = l.split(" | ").map(str::trim).collect();
                cols[0] == label && cols[1] == "lift[0].inner[0].exact" && cols[2] == *want
            }),
            "{label}: not reported as `{want}`\n{report}"
        );
    }
    // The clean forms of the same entries pass, a parameter substituted through the table.
    let clean = json!({
        "parameters": { "zeta": 0.5 },
        "symbols": symbols,
        "a": entry(json!("2*G_ + lamda"), Value::Null),
        "b": entry(json!("351*sqrt(2)*pi/1568"), json!(0.9945484128147873)),
        "c": entry(json!("15*pi**2/4*zeta_**3"), json!(4.6263770630106364)),
        "d": [ entry(Value::Null, json!(1.5)), entry(json!("Integral(2*s/(1 + s**2)**2, (s, -oo, x))"), Value::Null) ],
    });
    let mut clean_symbols = symbols.clone();
    clean_symbols["G_"] = json!({ "meaning": "shear modulus", "latex": "G" });
    let mut clean = clean;
    clean["symbols"] = clean_symbols;
    let (code, report) = check(
        &json!([{ "command": "clean", "document": clean }]).to_string(),
        &[],
    );
    assert_eq!(code, Some(0), "a clean document fails:\n{report}");
    assert_eq!(count(&report, "error-0 values checked"), 2, "{report}");
}
