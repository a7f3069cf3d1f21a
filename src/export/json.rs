//! The machine contract (DESIGN.md §4), written down as `schema/report.schema.json` (JSON
//! Schema draft 2020-12) and validated for every command's output in the tests.
//!
//! One object per report, with a fixed set of top-level keys and one shape per kind of thing:
//! - `schema` the contract's version ([`SCHEMA`]), `command`, `scene`, `title`;
//! - `parameters`: numbers as numbers, a range as `{from, to, points, spacing}` ([`range`]);
//! - `symbols`: what each name in an `exact` string means, `{name: {meaning, latex, text}}`;
//! - `series`: `{key: {title, symbol, definition, entries}}`, every entry with `order`,
//!   `exact` (SymPy syntax, or `null`: never `""`), `latex`, `value` (`null` for a function),
//!   `error`, `error_kind` (`bound`: proved; `estimate`: numerical evidence) and `method`;
//! - `facts`: `{key: {title, statements, remark}}`, each statement `{label, exact, latex,
//!   text}` (`label` `null` for a fact of one statement);
//! - `checks`: the comparisons with published claims as data (source, statement, claimed
//!   value and precision, ours with its error, kind and method, the computed verdict, the
//!   evidence);
//! - `tables` `{key: {title, columns, rows}}` and `records` `{key: {title, columns, values}}`,
//!   each cell a number, `null`, a count, a string (text columns only) or an object whose
//!   `value` is the number ([`Cell::json`](super::table::Cell));
//! - `notes`.
//!
//! [`range`]: super::range

use super::Report;
use serde_json::{json, Map, Value};

/// The contract's version, the `schema` key of every report: bumped when a key changes
/// meaning or shape, so that a consumer can refuse what it does not know.
pub const SCHEMA: &str = "asym-report/1";

pub(super) fn render(r: &Report) -> String {
    serde_json::to_string_pretty(&value(r)).expect("JSON of plain values") + "\n"
}

/// The report as a JSON value, in the contract's shape.
pub(super) fn value(r: &Report) -> Value {
    let mut root = Map::new();
    root.insert("schema".into(), json!(SCHEMA));
    root.insert("command".into(), json!(r.command));
    root.insert("scene".into(), json!(r.scene));
    root.insert("title".into(), json!(r.title));
    let params: Map<String, Value> = r
        .parameters
        .iter()
        .map(|(k, v)| (k.to_string(), v.clone()))
        .collect();
    root.insert("parameters".into(), Value::Object(params));
    // What each name in an `exact` string means, so that no symbol is left undefined.
    let symbols: Map<String, Value> = r
        .symbols()
        .iter()
        .map(|s| {
            (
                s.sympy().to_string(),
                json!({"meaning": s.meaning(), "latex": s.latex(), "text": s.text()}),
            )
        })
        .collect();
    root.insert("symbols".into(), Value::Object(symbols));
    let series: Map<String, Value> = r
        .series
        .iter()
        .map(|s| {
            // Each formula built once and rendered twice, entries over the cores: building a
            // class function's formula (its parts over their denominators) and writing its
            // integers in decimal are the costly parts of a large report.
            let entries: Vec<Value> = crate::parallel::map_indices(s.entries.len(), 2, |k| {
                let q = &s.entries[k];
                let formula = q.expr();
                json!({
                    "order": k,
                    "exact": exact(formula.as_ref().map(|e| e.to_sympy())),
                    "latex": formula.as_ref().map_or_else(|| q.latex(), |e| e.to_latex()),
                    "value": q.value().map_or(Value::Null, number),
                    "error": number(q.error()),
                    "error_kind": q.error_kind().word(),
                    "method": q.method(),
                })
            });
            let body = json!({
                "title": s.title,
                "symbol": s.latex_symbol,
                "definition": s.definition,
                "entries": entries,
            });
            (s.key.to_string(), body)
        })
        .collect();
    root.insert("series".into(), Value::Object(series));
    let facts: Map<String, Value> = r
        .facts
        .iter()
        .map(|f| {
            // One shape for a fact of one statement or of several (the notation tree's
            // `Fact::statements`, each labelled where there are several): a list.
            let statements: Vec<Value> = f
                .statements
                .iter()
                .map(|s| {
                    json!({
                        "label": s.label,
                        "exact": exact(Some(s.sympy())),
                        "latex": s.latex(),
                        "text": s.text(),
                    })
                })
                .collect();
            let body = json!({
                "title": f.title,
                "statements": statements,
                "remark": f.remark,
            });
            (f.key.to_string(), body)
        })
        .collect();
    root.insert("facts".into(), Value::Object(facts));
    let checks: Vec<Value> = r
        .checks
        .iter()
        .map(|c| {
            json!({
                "source": c.claim.source,
                "statement": c.claim.statement,
                "claimed": number(c.claim.value),
                "precision": number(c.claim.precision),
                "ours": number(c.ours.value()),
                "error": number(c.ours.error()),
                "error_kind": c.ours.kind().word(),
                "method": c.ours.method(),
                "verdict": c.verdict,
                "evidence": c.evidence,
            })
        })
        .collect();
    root.insert("checks".into(), Value::Array(checks));
    let tables: Map<String, Value> = r
        .tables
        .iter()
        .map(|t| (t.key.to_string(), t.json()))
        .collect();
    root.insert("tables".into(), Value::Object(tables));
    let records: Map<String, Value> = r
        .records
        .iter()
        .map(|rec| (rec.key.to_string(), rec.json()))
        .collect();
    root.insert("records".into(), Value::Object(records));
    root.insert("notes".into(), json!(r.notes));
    for (k, v) in &r.extra {
        root.insert((*k).into(), v.clone());
    }
    Value::Object(root)
}

/// An `exact` string, or `null` when there is none: an empty string never stands for "no
/// exact value" (it did in the checks' facts of two scenes).
fn exact(s: Option<String>) -> Value {
    match s {
        Some(s) if !s.trim().is_empty() => Value::String(s),
        _ => Value::Null,
    }
}

/// JSON has no NaN or infinity: such a number is `null`.
fn number(v: f64) -> Value {
    serde_json::Number::from_f64(v)
        .map(Value::Number)
        .unwrap_or(Value::Null)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::export::{Quantity, Series};

    #[test]
    fn no_exact_value_is_null_never_an_empty_string() {
        assert_eq!(exact(Some(String::new())), Value::Null);
        assert_eq!(exact(None), Value::Null);
        assert_eq!(exact(Some("3*pi/8".into())), json!("3*pi/8"));
    }

    #[test]
    fn a_function_entry_has_a_null_value_not_a_missing_key() {
        let mut r = Report::new("thin-layer", "t");
        let f = Quantity::Expression(crate::notation::Expr::symbol(crate::notation::Symbol::X));
        r.series.push(Series::pressure("p", vec![f]));
        let v = value(&r);
        let entry = &v["series"]["pressure"]["entries"][0];
        assert!(entry.as_object().unwrap().contains_key("value"), "{entry}");
        assert!(entry["value"].is_null());
        assert_eq!(v["schema"], SCHEMA);
    }
}
