//! `asym reproduce`: every number the paper states beside ours, with a computed verdict and
//! the command that reproduces it.

use serde_json::Value;
use std::f64::consts::PI;
use std::sync::OnceLock;

/// `asym reproduce --format json`, run once for the module (it builds every scene).
fn reproduction() -> &'static Value {
    static JSON: OnceLock<Value> = OnceLock::new();
    JSON.get_or_init(|| crate::asym_json(&crate::tour::with_format(&["reproduce"], "json")))
}

fn checks() -> &'static [Value] {
    reproduction()["checks"]
        .as_array()
        .expect("checks is a list")
}

/// The one check whose statement contains `fragment`.
fn check(fragment: &str) -> &'static Value {
    let found: Vec<&Value> = checks()
        .iter()
        .filter(|c| c["statement"].as_str().unwrap().contains(fragment))
        .collect();
    assert_eq!(found.len(), 1, "checks stating {fragment:?}: {found:#?}");
    found[0]
}

fn number(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// The claims the issue lists by name, each of which must be checked with a verdict.
const LISTED: &[&str] = &[
    "p₀ = 2x/(1 + x²)²",
    "p₁ = 3(3 − 5x²)/(5(1 + x²)⁵)",
    "p(−9η/10) = 0",
    "L = (3π/8) η",
    "351π/(784√2)",
    "0.8859",
    "p₀ = 6x/(7(1 + x⁴)²)",
    "p₀ = 6x/(11(1 + x⁶)²)",
    "p₀(n) = 6x/((4n − 1)",
    "Γ = 3π/(14√2)",
    "Γ = π/11",
    "Γ(n) = 3π(2n − 3) csc(3π/2n)",
    "h = 1 + x² + η 2πx/(1 + x²)",
    "L₁ = 3π²/8",
    "the prefactor 3π/8",
    "the prefactor 3π²/8",
    "η_max = 2.06",
    "η_max = 0.25",
    "C_i → 3π²/8",
    "30/ζ⁴",
    "C_i ~ ζ³",
    "C_p(0)",
    "C_p(∞)",
    "dC_p/dγ",
    "115 εx",
    "12.3 (1 − εx)^−3",
    "L_z = 1 at εx = 0.053",
];

#[test]
fn the_tour_runs_it() {
    assert!(crate::tour::TOUR.contains(&&["reproduce"][..]));
}

#[test]
fn every_listed_claim_appears_with_a_verdict_and_a_command() {
    for fragment in LISTED {
        let c = check(fragment);
        let verdict = c["verdict"].as_str().unwrap();
        assert!(
            ["agrees", "differs", "paper_slip"].contains(&verdict),
            "{fragment}: {verdict}"
        );
    }
    // Every row of the checks has its reproduction row: the paper's line and a command.
    let rows = reproduction()["tables"]["reproduction"]["rows"]
        .as_array()
        .unwrap();
    assert_eq!(rows.len(), checks().len());
    for (row, c) in rows.iter().zip(checks()) {
        assert_eq!(row["source"], c["source"]);
        assert_eq!(row["verdict"].as_str().unwrap(), verdict_word(c));
        assert!(row["command"].as_str().unwrap().starts_with("asym "));
        let lines = row["lines"].as_str().unwrap();
        assert!(
            lines.chars().next().is_some_and(|d| d.is_ascii_digit()),
            "{row}"
        );
        assert!(!row["method"].as_str().unwrap().is_empty());
    }
    // Table 1 has a checked lift for each row but the shell; Table 2 is listed, not invented.
    for row in [
        "Table 1, thin layer",
        "Table 1, degenerate contact n = 2",
        "Table 1, degenerate contact n = 3",
        "Table 1, half-space",
        "§6 and Table 1",
        "§7, Table 1",
        "Table 1, journal",
    ] {
        assert!(
            checks()
                .iter()
                .any(|c| c["source"].as_str().unwrap().starts_with(row)),
            "{row}"
        );
    }
    let missing = reproduction()["tables"]["not_reproduced"]["rows"]
        .as_array()
        .unwrap();
    let table2: Vec<&Value> = missing
        .iter()
        .filter(|m| m["source"].as_str().unwrap().starts_with("Table 2"))
        .collect();
    assert_eq!(table2.len(), 9, "Table 2 has nine rows");
    // Rows A–D are derived by `asym derive sphere` with their prefactors (the paper gives no
    // number there to compare); the others have no model yet.
    for m in &table2 {
        let reason = m["reason"].as_str().unwrap();
        let source = m["source"].as_str().unwrap();
        if [
            "Table 2, thin layer",
            "Table 2, degenerate contact",
            "Table 2, soft slider",
            "Table 2, incompressible, thickness ≳ √(Rh₀)",
            "Table 2, incompressible, thickness ≪ √(Rh₀)",
        ]
        .contains(&source)
        {
            assert!(reason.contains("asym derive sphere"), "{source}: {reason}");
        } else {
            assert!(reason.starts_with("not reproduced"), "{source}: {reason}");
        }
    }
    assert!(missing
        .iter()
        .any(|m| m["source"] == "Table 1, cylindrical shell"));
}

/// The words of the table for a verdict key of the checks.
fn verdict_word(c: &Value) -> &'static str {
    match c["verdict"].as_str().unwrap() {
        "agrees" => "agrees",
        "differs" => "differs",
        "paper_slip" => "paper slip",
        v => panic!("not a verdict: {v}"),
    }
}

#[test]
fn the_known_verdicts_hold() {
    // 0.8859 (n = 3) is a slip in the last digit of the exact 273π/968 = 0.886007…
    let l1 = check("0.8859");
    assert_eq!(l1["verdict"], "paper_slip");
    // (273π/968 in f64 arithmetic is within a few ulp of the correctly rounded value ours is.)
    assert!((number(&l1["ours"]) - 273.0 * PI / 968.0).abs() < 1e-15);
    assert!(l1["evidence"].as_str().unwrap().contains("273π/968"));
    assert_eq!(number(&l1["error"]), 0.0);
    // 115 εx differs from the exact slope 36π.
    let slope = check("115 εx");
    assert_eq!(slope["verdict"], "differs");
    assert!((number(&slope["ours"]) - 36.0 * PI).abs() < 1e-12);
    // η_max = 2.06 differs from ours, 2.0537…, which rounds to 2.05.
    let eta = check("η_max = 2.06");
    assert_eq!(eta["verdict"], "differs");
    assert_eq!(eta["error_kind"], "estimate");
    let ours = number(&eta["ours"]);
    assert!((ours - 2.0537).abs() < 1e-4, "{ours}");
    assert!(number(&eta["error"]) < 1e-6);
    // The slider's η_max = 0.25 agrees; the thin layer's 3π/8 agrees exactly.
    assert_eq!(check("η_max = 0.25")["verdict"], "agrees");
    let l = check("L = (3π/8) η");
    assert_eq!(l["verdict"], "agrees");
    assert!((number(&l["ours"]) - 3.0 * PI / 8.0).abs() < 1e-15);
    // C_p rises with γ, against the paper's "decreasing the lift".
    let trend = check("dC_p/dγ");
    assert_eq!(trend["verdict"], "differs");
    assert_eq!(number(&trend["ours"]), 1.0);
    // The two limits of C_i: 3π²/8 for a thick layer, ζ³ for a thin one.
    for fragment in ["C_i → 3π²/8", "C_i ~ ζ³"] {
        assert_eq!(check(fragment)["verdict"], "agrees", "{fragment}");
    }
    // The summary counts what the rows say.
    let note = reproduction()["notes"][0].as_str().unwrap();
    let count = |v: &str| checks().iter().filter(|c| c["verdict"] == v).count();
    assert!(
        note.starts_with(&format!(
            "{} claims checked: {} agree, {} differ, {} are slips",
            checks().len(),
            count("agrees"),
            count("differs"),
            count("paper_slip")
        )),
        "{note}"
    );
}

/// Each cheap command a row names, run, shows the same claim with the same value (exactly
/// for an exact value, to its error for an estimate). The soft slider's maximum and the
/// sweep take seconds of nonlinear solves and are left to their own modules.
#[test]
fn each_listed_command_shows_its_number() {
    let rows = reproduction()["tables"]["reproduction"]["rows"]
        .as_array()
        .unwrap();
    let mut commands: Vec<&str> = rows
        .iter()
        .map(|r| r["command"].as_str().unwrap())
        .filter(|c| !c.contains("--maximum") && !c.starts_with("asym sweep"))
        .collect();
    commands.dedup();
    commands.sort();
    commands.dedup();
    assert!(commands.len() >= 6, "{commands:?}");
    let outputs: Vec<(&str, Value)> = std::thread::scope(|s| {
        let handles: Vec<_> = commands
            .iter()
            .map(|&command| {
                s.spawn(move || {
                    let mut args: Vec<&str> = command.split(' ').skip(1).collect();
                    args.extend(["--format", "json"]);
                    (command, crate::asym_json(&args))
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let mut compared = 0;
    for (row, c) in rows.iter().zip(checks()) {
        let Some((_, out)) = outputs.iter().find(|(cmd, _)| *cmd == row["command"]) else {
            continue;
        };
        let theirs = out["checks"]
            .as_array()
            .unwrap()
            .iter()
            .find(|k| k["statement"] == c["statement"])
            .unwrap_or_else(|| panic!("{} has no check {}", row["command"], c["statement"]));
        let (a, b) = (number(&theirs["ours"]), number(&c["ours"]));
        let tolerance = number(&c["error"]) + number(&theirs["error"]);
        assert!(
            (a - b).abs() <= tolerance,
            "{}: {a} against {b}",
            c["statement"]
        );
        assert_eq!(theirs["verdict"], c["verdict"]);
        compared += 1;
    }
    assert!(compared >= 20, "only {compared} rows compared");
}

#[test]
fn every_format_renders_the_rows() {
    let r = asym::study::reproduce::reproduce().expect("every scene builds");
    let report = asym::study::reproduce::report(&r);
    for format in [
        asym::export::Format::Text,
        asym::export::Format::Markdown,
        asym::export::Format::Latex,
    ] {
        let out = report.render(format);
        // LaTeX may escape the dashes of options; the scene names stay as they are.
        for command in ["derive thin-layer", "derive journal", "sweep thin-layer"] {
            assert!(out.contains(command), "{format:?} lacks {command}");
        }
        assert!(out.contains("sphere model"), "{format:?}");
        assert!(out.contains("paper slip"), "{format:?}");
    }
}
