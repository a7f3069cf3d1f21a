//! `asym scene FILE`: a physical scene's inputs, groups, regime and forces as a report (records
//! and notes for people; the top-level keys `inputs`, `groups`, `regime`, the forces and
//! `warnings` in JSON), and sweeps of one input.

use crate::export::plot::{Curve, CurveStyle, Plot};
use crate::export::{Cell, Column, Record, Report, Table};
use crate::physical::input::{GapSpec, Number};
use crate::physical::{Force, Outcome, SceneFile};
use crate::value::Estimate;
use serde_json::{json, Map, Value};

/// The inputs as given: `(table.key, number, unit)`.
pub fn inputs(s: &SceneFile) -> Vec<(&'static str, &Number, &'static str)> {
    let mut v: Vec<(&'static str, &Number, &'static str)> = vec![("body.radius", &s.radius, "m")];
    let optional: [(&'static str, &Option<Number>, &'static str); 7] = [
        ("body.length", &s.length, "m"),
        ("body.eccentricity", &s.eccentricity, ""),
        ("body.shell_thickness", &s.shell_thickness, "m"),
        ("motion.speed", &s.speed, "m/s"),
        ("motion.rotation", &s.rotation, "rad/s"),
        ("fluid.density", &s.density, "kg/m³"),
        ("coating.thickness", &s.coating.thickness, "m"),
    ];
    for (k, n, u) in optional {
        if let Some(n) = n {
            v.push((k, n, u));
        }
    }
    match &s.gap {
        GapSpec::Gap(n) => v.push(("gap.h0", n, "m")),
        GapSpec::Load(n) => v.push(("gap.load", n, "N")),
        GapSpec::LoadPerLength(n) => v.push(("gap.load_per_length", n, "N/m")),
    }
    v.push(("fluid.viscosity", &s.viscosity, "Pa s"));
    let c = &s.coating;
    for (k, n, u) in [
        ("coating.permeability", &c.permeability, "m²"),
        ("coating.fluid_fraction", &c.fluid_fraction, ""),
        ("coating.relaxation_time", &c.relaxation_time, "s"),
    ] {
        if let Some(n) = n {
            v.push((k, n, u));
        }
    }
    v
}

fn force_estimate(f: &Force) -> Estimate {
    Estimate::new(f.value, f.error, f.kind, f.method.clone())
}

fn heading(f: &Force) -> String {
    format!("{} ({})", f.meaning, f.unit)
}

/// The force's heading in LaTeX: its key in words (ASCII, so that `\text{…}` needs no Unicode)
/// and its unit.
fn heading_latex(f: &Force) -> String {
    format!("\\text{{{} ({})}}", f.key.replace('_', " "), f.unit)
}

fn force_json(f: &Force) -> Value {
    json!({
        "value": f.value,
        "error": f.error,
        "error_kind": f.kind.word(),
        "unit": f.unit,
        "meaning": f.meaning,
        "method": f.method,
    })
}

/// The report of one scene.
pub fn report(s: &SceneFile, o: &Outcome) -> Report {
    let model = o.regime.model.command();
    let mut r = Report::new(
        "scene",
        format!(
            "Scene: a {} on a soft coating — model {model}",
            s.shape.word()
        ),
    );
    r.command = "scene";
    let given = inputs(s);
    r.parameters = given.iter().map(|(k, n, _)| (*k, json!(n.value))).collect();
    r.parameters.push(("body.shape", json!(s.shape.word())));
    let elastic = format!(
        "G = {} Pa, ν = {} (from {})",
        crate::export::number(s.coating.shear_modulus),
        s.coating.poisson_ratio,
        s.coating.given_as
    );
    r.records = vec![
        Record {
            key: "regime",
            title: "The model this scene requires".into(),
            fields: vec![
                (
                    Column::new("model", "model", "\\text{model}"),
                    Cell::Text(model.into()),
                ),
                (
                    Column::new("reason", "why", "\\text{why}"),
                    Cell::Text(o.regime.reason.clone()),
                ),
                (
                    Column::new("elastic", "coating", "\\text{coating}"),
                    Cell::Text(elastic),
                ),
                (
                    Column::new(
                        "softness",
                        format!("softness {}", o.softness.1),
                        format!("\\text{{softness }}{}", softness_latex(o.softness.1)),
                    ),
                    Cell::Value(o.softness.0),
                ),
                (
                    Column::new("lift", "dimensionless lift L", "L"),
                    Cell::Estimate(o.lift.clone()),
                ),
            ],
        },
        Record {
            key: "forces",
            title: "Forces on the body".into(),
            fields: o
                .forces
                .iter()
                .map(|f| {
                    (
                        Column::new(f.key, heading(f), heading_latex(f)),
                        Cell::Estimate(force_estimate(f)),
                    )
                })
                .collect(),
        },
    ];
    r.tables = vec![
        Table {
            key: "rejected",
            title: "Models considered and rejected".into(),
            columns: vec![
                Column::new("model", "model", "\\text{model}"),
                Column::new("reason", "why not", "\\text{why not}"),
            ],
            rows: o
                .regime
                .rejected
                .iter()
                .map(|(m, why)| vec![Cell::Text(m.command().into()), Cell::Text(why.clone())])
                .collect(),
        },
        Table {
            key: "groups",
            title: "Dimensionless groups and scales".into(),
            columns: vec![
                Column::new("symbol", "group", "\\text{group}"),
                Column::new("value", "value", "\\text{value}"),
                Column::new("unit", "unit", "\\text{unit}"),
                Column::new("meaning", "meaning", "\\text{meaning}"),
            ],
            rows: o
                .groups
                .list()
                .into_iter()
                .map(|g| {
                    vec![
                        Cell::Text(g.symbol.into()),
                        Cell::Value(g.value),
                        Cell::Text(g.unit.into()),
                        Cell::Text(g.meaning.into()),
                    ]
                })
                .collect(),
        },
    ];
    r.tables.retain(|t| !t.rows.is_empty());
    r.notes = o.warnings.iter().map(|w| format!("warning: {w}")).collect();
    r.notes.push("every value is computed from the inputs in SI units; each force carries its error (JSON: `error`, with `error_kind` bound or estimate)".into());
    // The machine view.
    let inputs_json: Map<String, Value> = given
        .iter()
        .map(|(k, n, u)| ((*k).to_string(), json!({"value": n.value, "unit": u})))
        .collect();
    let groups_json: Map<String, Value> = o
        .groups
        .list()
        .into_iter()
        .map(|g| {
            (
                g.key.to_string(),
                json!({"value": g.value, "unit": g.unit, "symbol": g.symbol, "meaning": g.meaning}),
            )
        })
        .collect();
    r.extra = vec![
        ("inputs", Value::Object(inputs_json)),
        ("groups", Value::Object(groups_json)),
        (
            "regime",
            json!({
                "model": model,
                "reason": o.regime.reason,
                "rejected": o.regime.rejected.iter().map(|(m, why)| json!({"model": m.command(), "reason": why})).collect::<Vec<_>>(),
                "softness": {"value": o.softness.0, "symbol": o.softness.1},
            }),
        ),
    ];
    for f in &o.forces {
        r.extra.push((f.key, force_json(f)));
    }
    r.extra.push(("warnings", json!(o.warnings)));
    r
}

fn softness_latex(name: &str) -> &'static str {
    match name {
        "η_W" => "\\eta_W",
        "η_i" => "\\eta_i",
        "η_b" => "\\eta_b",
        "η_j" => "\\eta_j",
        _ => "\\eta",
    }
}

/// One point of a sweep: the value of the swept key and the outcome or why there is none.
pub type SweepPoint = (f64, Result<Outcome, String>);

/// The report of a sweep of `key` and its plot (lift per length against the key).
pub fn sweep(key: &str, unit: &str, points: &[SweepPoint]) -> (Report, Plot) {
    let mut r = Report::new("scene", format!("Scene sweep: the forces against {key}"));
    r.command = "scene";
    let from = points.first().map_or(0.0, |p| p.0);
    let values: Vec<f64> = points.iter().map(|p| p.0).collect();
    r.parameters = vec![
        ("swept", json!(key)),
        ("sweep", crate::export::range(&values)),
    ];
    let lift = |o: &Outcome, k: &str| o.forces.iter().find(|f| f.key == k).map(force_estimate);
    let has_total = points
        .iter()
        .any(|(_, o)| o.as_ref().is_ok_and(|o| lift(o, "lift").is_some()));
    let mut columns = vec![
        Column::new(
            "value",
            format!("{key} ({unit})"),
            format!("\\text{{{key}}}"),
        ),
        Column::new("model", "model", "\\text{model}"),
        Column::new("softness", "softness η", "\\eta"),
        Column::new(
            "lift_per_length",
            "lift per length (N/m)",
            "\\text{lift per length (N/m)}",
        ),
    ];
    if has_total {
        columns.push(Column::new("lift", "lift (N)", "\\text{lift (N)}"));
    }
    let rows = points
        .iter()
        .map(|(v, o)| {
            let mut row = vec![Cell::Value(*v)];
            match o {
                Ok(o) => {
                    row.push(Cell::Text(o.regime.model.command().into()));
                    row.push(Cell::Value(o.softness.0));
                    row.push(lift(o, "lift_per_length").map_or(Cell::Absent, Cell::Estimate));
                    if has_total {
                        row.push(lift(o, "lift").map_or(Cell::Absent, Cell::Estimate));
                    }
                }
                Err(why) => {
                    row.push(Cell::Unavailable(why.clone()));
                    row.push(Cell::Absent);
                    row.push(Cell::Absent);
                    if has_total {
                        row.push(Cell::Absent);
                    }
                }
            }
            row
        })
        .collect();
    r.tables = vec![Table {
        key: "sweep",
        title: format!("Lift against {key}"),
        columns,
        rows,
    }];
    let failed = points.iter().filter(|(_, o)| o.is_err()).count();
    if failed > 0 {
        r.notes.push(format!(
            "{failed} of {} points give no value; each row says why",
            points.len()
        ));
    }
    let positive = from > 0.0;
    let plot = Plot {
        title: format!("Lift per unit length against {key}"),
        x_label: format!("{key} ({unit})"),
        y_label: "lift per length (N/m)".into(),
        x_log: positive,
        y_log: true,
        curves: vec![Curve {
            label: "lift per length".into(),
            points: points
                .iter()
                .filter_map(|(v, o)| {
                    o.as_ref()
                        .ok()
                        .and_then(|o| lift(o, "lift_per_length"))
                        .map(|e| (*v, e.value()))
                })
                .collect(),
            style: CurveStyle::Line,
        }],
    };
    (r, plot)
}
