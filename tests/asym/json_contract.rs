//! One JSON contract for every command, written as `schema/report.schema.json` (JSON Schema
//! draft 2020-12) and checked here against every command's `--format json` output: through
//! Python's `jsonschema` (`scripts/validate_json.py`), and by Rust-side walks that need no
//! Python (numbers are numbers, `exact` is `null` or a formula, rows match their columns).
//!
//! Locally the schema test says loudly when python3 or its `jsonschema` package is missing
//! and passes; with `ASYM_REQUIRE_TOOLS=1` (set by `.ci/run`) it fails instead.

use serde_json::Value;
use std::sync::OnceLock;

/// Commands beyond the tour whose JSON takes a shape of its own: the default slider, a
/// poroelastic γ below the quadrature's reach, a linearly spaced journal sweep and solver
/// sweep, the rigid viscoelastic limit, an even degenerate exponent.
const MORE: &[&[&str]] = &[
    &["derive", "soft-slider"],
    &["derive", "poroelastic", "--gamma", "1e-7", "--alpha", "0.3"],
    &["derive", "journal", "--eps-x", "0.1..0.9", "--points", "3"],
    &["derive", "viscoelastic", "--de", "0"],
    &["derive", "degenerate", "--n", "4"],
    &[
        "sweep",
        "thin-layer",
        "--eta",
        "1..3",
        "--points",
        "3",
        "--spacing",
        "linear",
    ],
];

/// The top-level keys of every report, in order (the schema's `required`, checked below).
const TOP_LEVEL: [&str; 12] = [
    "schema",
    "command",
    "scene",
    "title",
    "parameters",
    "symbols",
    "series",
    "facts",
    "checks",
    "tables",
    "records",
    "notes",
];

/// The further top-level keys of `asym scene`, after [`TOP_LEVEL`]; the forces among them are
/// `{value, error, error_kind, unit, meaning, method}`.
const SCENE_EXTRA: [&str; 4] = ["inputs", "groups", "regime", "warnings"];
const SCENE_FORCES: [&str; 11] = [
    "lift_per_length",
    "lift",
    "drag_per_length",
    "drag",
    "torque_per_length",
    "torque",
    "minimum_gap",
    "gap",
    "sommerfeld_force_per_length",
    "sommerfeld_force",
    "free_rotation_rate",
];

/// Keys whose values are numbers (or `null`) wherever they occur: never a string such as
/// `"≤1e-13"`, `"none"` or `"0.01..0.9"`.
const NUMERIC_KEYS: [&str; 9] = [
    "value",
    "error",
    "from",
    "to",
    "points",
    "precision",
    "claimed",
    "ours",
    "at_most",
];

const SCHEMA_PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/schema/report.schema.json");

/// Every command's JSON, run once for all the tests of this module (in parallel threads):
/// `(command line, stdout)`.
fn outputs() -> &'static [(String, String)] {
    static OUTPUTS: OnceLock<Vec<(String, String)>> = OnceLock::new();
    OUTPUTS.get_or_init(|| {
        let mut all = crate::tour::outputs("json").to_vec();
        all.extend(crate::tour::run_all(MORE, "json"));
        all
    })
}

fn require_tools() -> bool {
    std::env::var("ASYM_REQUIRE_TOOLS").is_ok_and(|v| v == "1")
}

#[test]
fn every_command_conforms_to_the_schema() {
    let dir = tempfile::tempdir().unwrap();
    let files: Vec<std::path::PathBuf> = outputs()
        .iter()
        .enumerate()
        .map(|(i, (_, json))| {
            let path = dir.path().join(format!("report{i}.json"));
            std::fs::write(&path, json).unwrap();
            path
        })
        .collect();
    let run = std::process::Command::new("python3")
        .arg(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/scripts/validate_json.py"
        ))
        .arg(SCHEMA_PATH)
        .args(&files)
        .output();
    let missing = match &run {
        Err(e) => Some(format!("python3 cannot be run ({e})")),
        Ok(o) if o.status.code() == Some(2) => Some(format!(
            "python3 lacks jsonschema: {}",
            String::from_utf8_lossy(&o.stderr).trim()
        )),
        Ok(_) => None,
    };
    if let Some(why) = missing {
        assert!(
            !require_tools(),
            "ASYM_REQUIRE_TOOLS=1 but the schema cannot be checked: {why}"
        );
        eprintln!("\n*** {why}: the JSON outputs were NOT validated against the schema ***\n");
        return;
    }
    let o = run.unwrap();
    // Name the command, not the temporary file, in each violation.
    let mut report = String::from_utf8_lossy(&o.stdout).into_owned();
    for (file, (command, _)) in files.iter().zip(outputs()).rev() {
        report = report.replace(&file.display().to_string(), command);
    }
    assert!(
        o.status.success(),
        "outputs that break schema/report.schema.json:\n{report}{}",
        String::from_utf8_lossy(&o.stderr)
    );
    // The schema can fail: each old defect, put back into a valid report, is caught.
    let good: Value = serde_json::from_str(&outputs()[0].1).unwrap();
    let defects = old_defects();
    let bad: Vec<std::path::PathBuf> = defects
        .iter()
        .enumerate()
        .map(|(i, (_, defect))| {
            let mut v = good.clone();
            defect(&mut v);
            let path = dir.path().join(format!("defect{i}.json"));
            std::fs::write(&path, v.to_string()).unwrap();
            path
        })
        .collect();
    let o = std::process::Command::new("python3")
        .arg(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/scripts/validate_json.py"
        ))
        .arg(SCHEMA_PATH)
        .args(&bad)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    let flagged = String::from_utf8_lossy(&o.stdout);
    for ((what, _), path) in defects.iter().zip(&bad) {
        assert!(
            flagged.contains(&format!("{}:", path.display())),
            "the schema lets {what} through:\n{flagged}"
        );
    }
}

/// What breaks the contract in one report, found without Python: each item a path and why.
fn violations(v: &Value) -> Vec<String> {
    let mut found = Vec::new();
    let keys: Vec<&str> = v
        .as_object()
        .map(|o| o.keys().map(String::as_str).collect())
        .unwrap_or_default();
    let (fixed, extra) = keys.split_at(keys.len().min(TOP_LEVEL.len()));
    if fixed != TOP_LEVEL {
        found.push(format!("top level: keys {keys:?}, not {TOP_LEVEL:?}"));
    }
    for k in extra {
        let scene = v["command"] == "scene";
        if !scene || !(SCENE_EXTRA.contains(k) || SCENE_FORCES.contains(k)) {
            found.push(format!("top level: key {k:?} beyond {TOP_LEVEL:?} (only `asym scene` adds {SCENE_EXTRA:?} and its forces)"));
        } else if SCENE_FORCES.contains(k) {
            let f = &v[*k];
            let shaped = f.as_object().is_some_and(|o| {
                o.keys().map(String::as_str).eq([
                    "value",
                    "error",
                    "error_kind",
                    "unit",
                    "meaning",
                    "method",
                ])
            }) && f["value"].is_number()
                && f["error"].as_f64().is_some_and(|e| e >= 0.0)
                && f["unit"].as_str().is_some_and(|u| !u.is_empty());
            if !shaped {
                found.push(format!(
                    "{k}: a force is {{value, error, error_kind, unit, meaning, method}}, not {f}"
                ));
            }
        }
    }
    if v["schema"] != asym::export::SCHEMA {
        found.push(format!("schema: {}", v["schema"]));
    }
    walk(v, "", &mut found);
    // A parameter is a number, a flag, a word (`n = general`) or a range object.
    for (key, p) in v["parameters"].as_object().into_iter().flatten() {
        // A word, or a scene's dotted key (`motion.speed`): a letter first.
        let word = p.as_str().is_some_and(|s| {
            s.starts_with(|c: char| c.is_ascii_lowercase())
                && s.chars().all(|c| {
                    c.is_ascii_lowercase() || c.is_ascii_digit() || matches!(c, '_' | '.' | '-')
                })
        });
        let range = p.as_object().is_some_and(|o| {
            o.keys()
                .map(String::as_str)
                .eq(["from", "to", "points", "spacing"])
                && ["log", "linear"].contains(&o["spacing"].as_str().unwrap_or(""))
        });
        if !(p.is_number() || p.is_boolean() || word || range) {
            found.push(format!("parameters.{key}: {p}"));
        }
    }
    for (key, series) in v["series"].as_object().into_iter().flatten() {
        for (k, e) in series["entries"]
            .as_array()
            .into_iter()
            .flatten()
            .enumerate()
        {
            let keys: Vec<&str> = e.as_object().unwrap().keys().map(String::as_str).collect();
            let expected = [
                "order",
                "exact",
                "latex",
                "value",
                "error",
                "error_kind",
                "method",
            ];
            if keys != expected {
                found.push(format!("series.{key}[{k}]: keys {keys:?}"));
            }
            if e["order"] != k {
                found.push(format!("series.{key}[{k}]: order {}", e["order"]));
            }
        }
    }
    // A fact of several statements labels each one, each label once (the journal's closed
    // forms were an unlabelled list inside one string).
    for (key, fact) in v["facts"].as_object().into_iter().flatten() {
        let statements = fact["statements"].as_array().map_or(&[][..], Vec::as_slice);
        if statements.len() > 1 {
            let labels: Vec<&str> = statements
                .iter()
                .filter_map(|s| s["label"].as_str())
                .collect();
            let distinct: std::collections::BTreeSet<&str> = labels.iter().copied().collect();
            if labels.len() != statements.len() || distinct.len() != labels.len() {
                found.push(format!("facts.{key}: statements labelled {labels:?}"));
            }
        }
    }
    for group in ["tables", "records"] {
        for (key, t) in v[group].as_object().into_iter().flatten() {
            let columns: Vec<&str> = t["columns"]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(|c| c["key"].as_str())
                .collect();
            let rows: Vec<&Value> = match group {
                "tables" => t["rows"].as_array().into_iter().flatten().collect(),
                _ => vec![&t["values"]],
            };
            for (i, row) in rows.iter().enumerate() {
                let keys: Vec<&str> = row
                    .as_object()
                    .map(|o| o.keys().map(String::as_str).collect())
                    .unwrap_or_default();
                if keys != columns {
                    found.push(format!(
                        "{group}.{key}[{i}]: keys {keys:?}, columns {columns:?}"
                    ));
                }
            }
            // A column holding numbers holds no text: "≤1e-13" or "none" in a numeric
            // column was the old way of saying "below the floor" or "absent".
            for c in &columns {
                let cells: Vec<&Value> = rows.iter().map(|r| &r[*c]).collect();
                let numeric = cells.iter().any(|x| x.is_number() || x.is_object());
                // Nor does a yes-or-no column ("yes" and "NO" were strings once).
                let flags = cells.iter().any(|x| x.is_boolean());
                if flags && !cells.iter().all(|x| x.is_boolean()) {
                    found.push(format!("{group}.{key}.{c}: a flag column with non-flags"));
                }
                if numeric {
                    if let Some(s) = cells.iter().find(|x| x.is_string()) {
                        found.push(format!("{group}.{key}.{c}: text {s} in a numeric column"));
                    }
                }
            }
        }
    }
    found
}

/// Numbers under numeric keys, `exact` null or a formula, every error kind a known word.
fn walk(v: &Value, path: &str, found: &mut Vec<String>) {
    match v {
        Value::Object(o) => {
            for (k, x) in o {
                let here = format!("{path}.{k}");
                if NUMERIC_KEYS.contains(&k.as_str()) && !(x.is_number() || x.is_null()) {
                    found.push(format!("{here}: {x} is not a number"));
                }
                if k == "exact"
                    && !(x.is_null() || x.as_str().is_some_and(|s| !s.trim().is_empty()))
                {
                    found.push(format!("{here}: {x} is neither null nor a formula"));
                }
                if k == "error_kind" && !(x == "bound" || x == "estimate") {
                    found.push(format!("{here}: {x}"));
                }
                walk(x, &here, found);
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                walk(x, &format!("{path}[{i}]"), found);
            }
        }
        _ => {}
    }
}

#[test]
fn every_command_keeps_the_contract_without_python() {
    let broken: Vec<String> = outputs()
        .iter()
        .flat_map(|(command, json)| {
            let v: Value =
                serde_json::from_str(json).unwrap_or_else(|e| panic!("{command}: not JSON: {e}"));
            violations(&v)
                .into_iter()
                .map(move |why| format!("{command}: {why}"))
        })
        .collect();
    assert!(broken.is_empty(), "contract broken:\n{}", broken.join("\n"));
}

/// A defect of the old output, put back into a valid report (the tour's first).
type Defect = (&'static str, fn(&mut Value));

/// The old output's defects (issue 11), each as an edit of a valid report: both checks, the
/// schema and the Rust walks, must catch every one.
fn old_defects() -> Vec<Defect> {
    vec![
        ("a range as a string", |v| {
            v["parameters"]["eps_x"] = "0.01..0.9".into()
        }),
        ("a range without its points and spacing", |v| {
            v["parameters"]["zeta"] = serde_json::json!({"from": 1e-3, "to": 1e3})
        }),
        ("no exact value as \"\"", |v| {
            v["facts"]["dimensional_lift"]["statements"][0]["exact"] = "".into()
        }),
        ("results at the top level", |v| v["lift"] = 1.0.into()),
        ("a function's value left out", |v| {
            v["series"]["pressure"]["entries"][0]
                .as_object_mut()
                .unwrap()
                .remove("value");
        }),
        ("a precision as a string", |v| {
            v["checks"][0]["precision"] = "none".into()
        }),
        ("an estimate's error as a string", |v| {
            v["series"]["lift"]["entries"][1]["error"] = "≤1e-13".into()
        }),
    ]
}

/// The walks catch what the old output did: each defect of the issue, and those the schema,
/// knowing no column types, cannot see (text in a numeric column, a flag as a word, an
/// estimate flattened into `<key>_error` beside its column).
#[test]
fn the_rust_checks_catch_the_old_defects() {
    let good = serde_json::from_str::<Value>(&outputs()[0].1).unwrap();
    assert!(violations(&good).is_empty());
    let mut defects = old_defects();
    defects.push(("text in a numeric column", |v| {
        v["tables"]["errors"] = serde_json::json!({
            "title": "t",
            "columns": [{"key": "eta", "heading": "η", "latex": "\\eta"}],
            "rows": [{"eta": 1.0}, {"eta": "≤1e-13"}],
        })
    }));
    defects.push(("a flag as a word", |v| {
        v["tables"]["routes"] = serde_json::json!({
            "title": "t",
            "columns": [{"key": "agrees", "heading": "agrees", "latex": "a"}],
            "rows": [{"agrees": true}, {"agrees": "NO"}],
        })
    }));
    defects.push(("an unlabelled list of statements", |v| {
        let one = v["facts"]["dimensional_lift"]["statements"][0].clone();
        v["facts"]["dimensional_lift"]["statements"] = serde_json::json!([one.clone(), one]);
    }));
    defects.push(("an estimate flattened into <key>_error", |v| {
        v["records"]["solution"] = serde_json::json!({
            "title": "t",
            "columns": [{"key": "lift", "heading": "L", "latex": "L"}],
            "values": {"lift": 0.5, "lift_error": 1e-9},
        })
    }));
    for (what, defect) in defects {
        let mut v = good.clone();
        defect(&mut v);
        assert!(!violations(&v).is_empty(), "the walks let {what} through");
    }
}

/// The schema file and the renderer agree on the version and on the top-level keys.
#[test]
fn the_schema_file_names_the_version_and_keys_the_renderer_writes() {
    let schema: Value = serde_json::from_str(&std::fs::read_to_string(SCHEMA_PATH).unwrap())
        .expect("schema/report.schema.json is JSON");
    assert_eq!(
        schema["$schema"],
        "https://json-schema.org/draft/2020-12/schema"
    );
    assert_eq!(
        schema["properties"]["schema"]["const"],
        asym::export::SCHEMA
    );
    assert_eq!(schema["required"], serde_json::json!(TOP_LEVEL));
    assert_eq!(schema["additionalProperties"], false);
    // The symbols table the notation tree fills is required, with its shape.
    assert_eq!(
        schema["$defs"]["symbol"]["required"],
        serde_json::json!(["meaning", "latex"])
    );
}
