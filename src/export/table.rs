//! Tabulated results: a sweep over a parameter ([`Table`]) or one set of named values
//! ([`Record`]), each cell a plain number, an [`Estimate`] (value, error, its kind and
//! method), or text.

use super::text::decimal;
use crate::value::Estimate;

/// One column (or field): its JSON key and its headings for people.
#[derive(Clone, Debug)]
pub struct Column {
    pub key: &'static str,
    pub heading: String,
    /// Heading in LaTeX (math mode content, e.g. `\eta`).
    pub latex: String,
}

impl Column {
    pub fn new(key: &'static str, heading: impl Into<String>, latex: impl Into<String>) -> Column {
        Column {
            key,
            heading: heading.into(),
            latex: latex.into(),
        }
    }
}

/// One value in a table.
#[derive(Clone, Debug, PartialEq)]
pub enum Cell {
    /// A value known to rounding (an input, or an exact result's `f64`).
    Value(f64),
    /// A computed value with its absolute error, the error's kind and the method.
    Estimate(Estimate),
    Text(String),
    /// A count (nodes, iterations): an integer in JSON.
    Count(u64),
    /// No value here (e.g. an asymptote outside its range): `null` in JSON, a dash for people.
    Absent,
    /// A magnitude known only to be at most this (e.g. an error below the reference's own
    /// accuracy): `{"value": null, "at_most": b}` in JSON, `≤b` for people.
    AtMost(f64),
    /// A yes-or-no answer (e.g. whether a route agrees): `true`/`false` in JSON, never the
    /// strings `"yes"`/`"NO"`; for people `yes`, or `NO` in capitals so that it stands out.
    Flag(bool),
    /// No number, for the reason given (`diverges`, `ε rounds to 1`): `{"value": null,
    /// "reason": …}` in JSON, so that a numeric column never holds a string.
    Unavailable(String),
}

impl Cell {
    /// Plain text: an estimate shows the digits its error supports and the error's kind.
    pub fn text(&self) -> String {
        match self {
            Cell::Estimate(e) => super::estimate_text(e),
            _ => self.bare_text(),
        }
    }
    /// Plain text without the error's kind (a table says it once, under the table).
    fn bare_text(&self) -> String {
        match self {
            Cell::Value(v) => decimal(*v),
            Cell::Estimate(e) => {
                format!(
                    "{} ± {:.1e}",
                    super::digits_within(e.value(), e.error()),
                    e.error()
                )
            }
            Cell::Text(t) | Cell::Unavailable(t) => t.clone(),
            Cell::Count(n) => n.to_string(),
            Cell::Absent => "—".into(),
            Cell::AtMost(b) => format!("≤{b:e}"),
            Cell::Flag(f) => flag_word(*f).into(),
        }
    }
    pub fn latex(&self) -> String {
        match self {
            Cell::Estimate(e) => super::estimate_latex(e),
            _ => self.bare_latex(),
        }
    }
    pub(super) fn bare_latex(&self) -> String {
        match self {
            Cell::Value(v) => latex_number(&decimal(*v)),
            Cell::Estimate(e) => format!(
                "{} \\pm {}",
                latex_number(&super::digits_within(e.value(), e.error())),
                latex_number(&format!("{:.1e}", e.error()))
            ),
            Cell::Text(t) | Cell::Unavailable(t) => format!("\\text{{{t}}}"),
            Cell::Count(n) => n.to_string(),
            Cell::Absent => "\\text{—}".into(),
            Cell::AtMost(b) => format!("\\le {}", latex_number(&format!("{b:e}"))),
            Cell::Flag(f) => format!("\\text{{{}}}", flag_word(*f)),
        }
    }
    /// The cell in JSON: a number (or `null`), an integer count, a string in a text column,
    /// or an object whose `value` is the number: an estimate as `{value, error, error_kind,
    /// method}` (the same keys as a series entry), a bound as `{value: null, at_most}`, a
    /// missing number as `{value: null, reason}`.
    pub(super) fn json(&self) -> serde_json::Value {
        use serde_json::json;
        match self {
            Cell::Value(v) => json_number(*v),
            Cell::Estimate(e) => json!({
                "value": json_number(e.value()),
                "error": json_number(e.error()),
                "error_kind": e.kind().word(),
                "method": e.method(),
            }),
            Cell::Text(t) => json!(t),
            Cell::Count(n) => json!(n),
            Cell::Absent => serde_json::Value::Null,
            Cell::AtMost(b) => json!({"value": null, "at_most": json_number(*b)}),
            Cell::Unavailable(reason) => json!({"value": null, "reason": reason}),
            Cell::Flag(f) => json!(f),
        }
    }
}

fn flag_word(f: bool) -> &'static str {
    if f {
        "yes"
    } else {
        "NO"
    }
}

/// JSON has no NaN or infinity: such a value is written as `null`, never silently as a number.
fn json_number(v: f64) -> serde_json::Value {
    serde_json::Number::from_f64(v)
        .map(serde_json::Value::Number)
        .unwrap_or(serde_json::Value::Null)
}

/// A decimal as LaTeX (math mode): `1.5e-3` → `1.5\times10^{-3}`, `1e-13` → `10^{-13}`,
/// `-1e5` → `-10^{5}`; `inf` and `NaN` as $\infty$ and text.
pub(super) fn latex_number(s: &str) -> String {
    match s.trim_start_matches('-') {
        "inf" => return s.replace("inf", "\\infty"),
        "NaN" => return "\\text{NaN}".into(),
        _ => {}
    }
    match s.split_once(['e', 'E']) {
        Some((m, e)) => {
            let e = e.trim_start_matches('+');
            match m {
                "1" => format!("10^{{{e}}}"),
                "-1" => format!("-10^{{{e}}}"),
                m => format!("{m}\\times10^{{{e}}}"),
            }
        }
        None => s.to_string(),
    }
}

/// Rows of values over a sweep, e.g. $C_i(\zeta)$ at log-spaced $\zeta$.
#[derive(Clone, Debug)]
pub struct Table {
    /// JSON key of the list of rows.
    pub key: &'static str,
    pub title: String,
    pub columns: Vec<Column>,
    pub rows: Vec<Vec<Cell>>,
}

/// One set of named values, e.g. the maximum of a sweep (in JSON under `records.<key>`,
/// like every other record: no command puts results at the top level).
#[derive(Clone, Debug)]
pub struct Record {
    pub key: &'static str,
    pub title: String,
    pub fields: Vec<(Column, Cell)>,
}

/// The columns' metadata in JSON: key, heading for people, LaTeX heading.
fn columns_json<'a>(columns: impl Iterator<Item = &'a Column>) -> serde_json::Value {
    columns
        .map(|c| serde_json::json!({"key": c.key, "heading": c.heading, "latex": c.latex}))
        .collect()
}

impl Table {
    /// `{title, columns, rows}`: every table and sweep has this one shape, each row an
    /// object keyed by the columns' keys.
    pub(super) fn json(&self) -> serde_json::Value {
        let rows: Vec<serde_json::Value> = self
            .rows
            .iter()
            .map(|row| {
                let object: serde_json::Map<String, serde_json::Value> = self
                    .columns
                    .iter()
                    .zip(row)
                    .map(|(c, cell)| (c.key.to_string(), cell.json()))
                    .collect();
                serde_json::Value::Object(object)
            })
            .collect();
        serde_json::json!({
            "title": self.title,
            "columns": columns_json(self.columns.iter()),
            "rows": rows,
        })
    }
    /// Columns padded to their widest cell, for a terminal.
    pub(super) fn text(&self) -> String {
        let cells: Vec<Vec<String>> = self
            .rows
            .iter()
            .map(|r| r.iter().map(Cell::bare_text).collect())
            .collect();
        let widths: Vec<usize> = self
            .columns
            .iter()
            .enumerate()
            .map(|(j, c)| {
                cells
                    .iter()
                    .map(|r| r.get(j).map_or(0, |s| s.chars().count()))
                    .chain([c.heading.chars().count()])
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        let line = |items: Vec<&str>| {
            let padded: Vec<String> = items
                .iter()
                .zip(&widths)
                .map(|(s, w)| format!("{s}{}", " ".repeat(w - s.chars().count())))
                .collect();
            format!("  {}\n", padded.join("  ").trim_end())
        };
        let mut o = line(self.columns.iter().map(|c| c.heading.as_str()).collect());
        for r in &cells {
            o += &line(r.iter().map(String::as_str).collect());
        }
        for l in self.legend() {
            o += &format!("  {l}\n");
        }
        o
    }
    /// One line per column of estimates: the kind of its errors and the method (the JSON
    /// carries them cell by cell).
    pub(super) fn legend(&self) -> Vec<String> {
        self.columns
            .iter()
            .enumerate()
            .filter_map(|(j, c)| {
                let mut kinds: Vec<&str> = Vec::new();
                let mut methods: Vec<&str> = Vec::new();
                for row in &self.rows {
                    if let Some(Cell::Estimate(e)) = row.get(j) {
                        if !kinds.contains(&e.kind().word()) {
                            kinds.push(e.kind().word());
                        }
                        if !methods.contains(&e.method()) {
                            methods.push(e.method());
                        }
                    }
                }
                if kinds.is_empty() {
                    return None;
                }
                let method = match methods.as_slice() {
                    [m] => (*m).to_string(),
                    _ => format!("{} methods, named cell by cell in the JSON", methods.len()),
                };
                Some(format!(
                    "± in {}: {} — {method}",
                    c.heading,
                    kinds.join(" or ")
                ))
            })
            .collect()
    }
    pub(super) fn markdown(&self) -> String {
        let mut o = format!(
            "| {} |\n|{}\n",
            self.columns
                .iter()
                .map(|c| format!("${}$", c.latex))
                .collect::<Vec<_>>()
                .join(" | "),
            "---|".repeat(self.columns.len())
        );
        for r in &self.rows {
            // Text is prose, set as text: `$\text{≤1e-13}$` is prose set as math.
            let cells: Vec<String> = r
                .iter()
                .map(|c| match c {
                    Cell::Text(t) => t.replace('|', "\\|"),
                    Cell::Absent => "—".into(),
                    c => format!("${}$", c.bare_latex()),
                })
                .collect();
            o += &format!("| {} |\n", cells.join(" | "));
        }
        for l in self.legend() {
            o += &format!("\n{l}\n");
        }
        o
    }
}

impl Record {
    /// `{title, columns, values}`: a table's shape with its one row as `values`.
    pub(super) fn json(&self) -> serde_json::Value {
        let values: serde_json::Map<String, serde_json::Value> = self
            .fields
            .iter()
            .map(|(c, cell)| (c.key.to_string(), cell.json()))
            .collect();
        serde_json::json!({
            "title": self.title,
            "columns": columns_json(self.fields.iter().map(|(c, _)| c)),
            "values": values,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_estimate_is_one_object_with_the_keys_of_a_series_entry() {
        let cell = Cell::Estimate(Estimate::estimate(0.5, 1e-9, "two grids")).json();
        // Once flattened into `lift_error`, `lift_error_kind`, … beside `lift`.
        assert_eq!(
            cell,
            serde_json::json!({"value": 0.5, "error": 1e-9, "error_kind": "estimate", "method": "two grids"})
        );
    }

    #[test]
    fn counts_are_integers_and_absent_values_null_in_json() {
        assert_eq!(Cell::Count(33).json(), serde_json::json!(33));
        assert_eq!(Cell::Absent.json(), serde_json::Value::Null);
        assert_eq!(Cell::Absent.text(), "—");
    }

    #[test]
    fn a_bound_or_a_missing_number_is_never_a_string_in_json() {
        // Once `"≤1e-13"` and `"none"` in numeric columns.
        assert_eq!(
            Cell::AtMost(1e-13).json(),
            serde_json::json!({"value": null, "at_most": 1e-13})
        );
        assert_eq!(Cell::AtMost(1e-13).text(), "≤1e-13");
        assert_eq!(
            Cell::Unavailable("diverges".into()).json(),
            serde_json::json!({"value": null, "reason": "diverges"})
        );
    }

    #[test]
    fn a_non_finite_value_is_null_in_json() {
        assert_eq!(Cell::Value(f64::NAN).json(), serde_json::Value::Null);
    }

    #[test]
    fn latex_numbers_use_times_ten() {
        assert_eq!(Cell::Value(1.5e-9).latex(), "1.5\\times10^{-9}");
        // Once typeset as `1.5e − 13`, and `1e-13` as a mantissa of one.
        assert_eq!(latex_number("1.5e-13"), "1.5\\times10^{-13}");
        assert_eq!(latex_number("1e-13"), "10^{-13}");
        assert_eq!(latex_number("-1e300"), "-10^{300}");
        assert_eq!(latex_number("0.25"), "0.25");
        assert_eq!(latex_number(&decimal(f64::NEG_INFINITY)), "-\\infty");
    }
}
