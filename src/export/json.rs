//! The machine contract (DESIGN.md §4): `exact` in SymPy syntax or `null`, `value` as the
//! shortest round-trip `f64` (omitted for functions of $x$), `error` the absolute error,
//! `error_kind` how it is known (`bound`: proved; `estimate`: numerical evidence) and
//! `method` what produced it (`exact` for a closed form), the same keys on every entry;
//! `checks` the comparisons with published claims, each with its computed `verdict`.

use super::Report;
use serde_json::{json, Map, Value};

pub(super) fn render(r: &Report) -> String {
    let mut root = Map::new();
    root.insert("scene".into(), json!(r.scene));
    root.insert("title".into(), json!(r.title));
    let params: Map<String, Value> = r
        .parameters
        .iter()
        .map(|(k, v)| (k.to_string(), v.clone()))
        .collect();
    root.insert("parameters".into(), Value::Object(params));
    for s in &r.series {
        let entries: Vec<Value> = s
            .entries
            .iter()
            .enumerate()
            .map(|(k, q)| {
                let mut e = Map::new();
                e.insert("order".into(), json!(k));
                e.insert("exact".into(), json!(q.sympy()));
                e.insert("latex".into(), json!(q.latex()));
                if let Some(v) = q.value() {
                    e.insert("value".into(), json!(v));
                }
                e.insert("error".into(), json!(q.error()));
                e.insert("error_kind".into(), json!(q.error_kind().word()));
                e.insert("method".into(), json!(q.method()));
                Value::Object(e)
            })
            .collect();
        root.insert(s.key.into(), Value::Array(entries));
    }
    for f in &r.facts {
        root.insert(
            f.key.into(),
            match f.statements.as_slice() {
                [one] => json!({"exact": one.sympy(), "latex": one.latex(), "text": one.text(), "remark": f.remark}),
                list => json!({
                    "entries": list
                        .iter()
                        .map(|s| json!({"label": s.label, "exact": s.sympy(), "latex": s.latex(), "text": s.text()}))
                        .collect::<Vec<_>>(),
                    "remark": f.remark,
                }),
            },
        );
    }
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
    for t in &r.tables {
        root.insert(t.key.into(), t.json());
    }
    for rec in &r.records {
        match rec.key {
            Some(key) => {
                root.insert(key.into(), Value::Object(rec.json_fields()));
            }
            None => root.extend(rec.json_fields()),
        }
    }
    root.insert("notes".into(), json!(r.notes));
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
    serde_json::to_string_pretty(&Value::Object(root)).expect("JSON of plain values") + "\n"
}

/// JSON has no NaN or infinity: such a number is `null`.
fn number(v: f64) -> Value {
    serde_json::Number::from_f64(v)
        .map(Value::Number)
        .unwrap_or(Value::Null)
}
