//! The machine contract (DESIGN.md §4): `exact` in SymPy syntax or `null`, `value` as the
//! shortest round-trip `f64` (omitted for functions of $x$), `error` an absolute bound.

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
                if let super::Quantity::Numeric { method, .. } = q {
                    e.insert("method".into(), json!(method));
                }
                Value::Object(e)
            })
            .collect();
        root.insert(s.key.into(), Value::Array(entries));
    }
    for f in &r.facts {
        root.insert(
            f.key.into(),
            json!({"exact": f.sympy, "latex": f.latex, "text": f.text, "check": f.check}),
        );
    }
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
    serde_json::to_string_pretty(&Value::Object(root)).expect("JSON of plain values") + "\n"
}
