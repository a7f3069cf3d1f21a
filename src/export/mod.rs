//! Every output format is rendered from one [`Report`]: the scene's results, exact or numeric.

pub mod formula;
mod json;
mod latex;
mod markdown;
pub mod plot;
mod table;
mod text;

pub use json::SCHEMA;
pub use table::{Cell, Column, Record, Table};

use crate::exact::csc::PiCsc;
use crate::exact::{GapFunction, PiMultiple};
use crate::notation::{self, Expr, Symbol};
use crate::value::{Check, ErrorKind, Estimate};

/// One computed quantity: an exact number, an exact function of $x$, or an [`Estimate`]
/// (value, absolute error, whether that error is a proved bound or an estimate, and the
/// method that produced it). Every exact quantity is a formula of the one notation
/// ([`Expr`]), so its text, LaTeX and SymPy forms cannot disagree.
#[derive(Clone, Debug)]
pub enum Quantity {
    Number(PiMultiple),
    /// An exact $q\,\pi\csc(r\pi)$ (degenerate contacts).
    Csc(PiCsc),
    Function(GapFunction),
    /// An exact function of $x$ with no closed form in the class (e.g. an integral).
    Expression(Expr),
    Estimate(Estimate),
    /// A number outside the $q\pi^k$ and $q\pi\csc$ classes (e.g. algebraic in an
    /// eccentricity), as a formula with its correctly rounded `f64` value, and how the
    /// formula is known (`exact`, or e.g. interpolated and verified at further points).
    Closed {
        expr: Expr,
        value: f64,
        method: &'static str,
    },
}

impl Quantity {
    /// The exact formula, or `None` for a numerical result.
    pub fn expr(&self) -> Option<Expr> {
        match self {
            Quantity::Number(c) => Some(c.to_expr()),
            Quantity::Csc(c) => Some(c.to_expr()),
            Quantity::Function(f) => Some(formula::expr(f)),
            Quantity::Expression(e) | Quantity::Closed { expr: e, .. } => Some(e.clone()),
            Quantity::Estimate(_) => None,
        }
    }
    pub fn text(&self) -> String {
        match (self, self.expr()) {
            (Quantity::Estimate(e), _) => estimate_text(e),
            (_, Some(e)) => e.to_text(),
            (_, None) => unreachable!("every quantity but an estimate has a formula"),
        }
    }
    pub fn latex(&self) -> String {
        match (self, self.expr()) {
            (Quantity::Estimate(e), _) => estimate_latex(e),
            (_, Some(e)) => e.to_latex(),
            (_, None) => unreachable!("every quantity but an estimate has a formula"),
        }
    }
    /// `lhs = q` as rows of an `align*` environment that fit the page (see
    /// [`notation::latex::rows`]).
    pub fn latex_rows(&self, lhs: &str) -> Vec<String> {
        match (self, self.expr()) {
            (Quantity::Estimate(e), _) => vec![format!("{lhs} &= {}", estimate_latex(e))],
            (_, Some(e)) => notation::latex::rows(lhs, &e),
            (_, None) => unreachable!("every quantity but an estimate has a formula"),
        }
    }
    /// SymPy syntax, or `None` for a numeric result.
    pub fn sympy(&self) -> Option<String> {
        self.expr().map(|e| e.to_sympy())
    }
    /// The symbols the exact formula uses (without building the formula where the kind of
    /// quantity says: a number has none, a class function has $x$).
    pub fn symbols(&self) -> Vec<Symbol> {
        match self {
            Quantity::Number(_) | Quantity::Csc(_) | Quantity::Estimate(_) => Vec::new(),
            Quantity::Function(f) if f.is_zero() => Vec::new(),
            Quantity::Function(_) => vec![Symbol::X],
            Quantity::Expression(e) | Quantity::Closed { expr: e, .. } => e.symbols(),
        }
    }
    /// The `f64` value of a number (`None` for a function of $x$).
    pub fn value(&self) -> Option<f64> {
        match self {
            Quantity::Number(c) => Some(c.to_f64()),
            Quantity::Csc(c) => Some(c.to_f64()),
            Quantity::Function(_) | Quantity::Expression(_) => None,
            Quantity::Estimate(e) => Some(e.value()),
            Quantity::Closed { value, .. } => Some(*value),
        }
    }
    /// The absolute error: zero for exact results.
    pub fn error(&self) -> f64 {
        match self {
            Quantity::Estimate(e) => e.error(),
            _ => 0.0,
        }
    }
    /// How the error is known: an exact result's zero error is a bound.
    pub fn error_kind(&self) -> ErrorKind {
        match self {
            Quantity::Estimate(e) => e.kind(),
            _ => ErrorKind::Bound,
        }
    }
    /// The method that produced the quantity: `exact` for a closed form.
    pub fn method(&self) -> &str {
        match self {
            Quantity::Estimate(e) => e.method(),
            Quantity::Closed { method, .. } => method,
            _ => "exact",
        }
    }
    /// The estimate, for a numerical result.
    pub fn estimate(&self) -> Option<&Estimate> {
        match self {
            Quantity::Estimate(e) => Some(e),
            _ => None,
        }
    }
    pub fn is_zero(&self) -> bool {
        match self {
            Quantity::Number(c) => c.is_zero(),
            Quantity::Csc(c) => c.is_zero(),
            Quantity::Function(f) => f.is_zero(),
            Quantity::Expression(e) => e.is_zero(),
            Quantity::Estimate(e) => e.value() == 0.0,
            Quantity::Closed { value, .. } => *value == 0.0,
        }
    }
}

/// `v ± ε (bound)` or `v ± ε (estimate)`: the reader always sees how the error is known.
pub fn estimate_text(e: &Estimate) -> String {
    format!(
        "{} ± {:.1e} ({})",
        digits_within(e.value(), e.error()),
        e.error(),
        e.kind().word()
    )
}

/// [`estimate_text`] in LaTeX (math mode).
pub fn estimate_latex(e: &Estimate) -> String {
    format!(
        "{} \\pm {}\\ (\\text{{{}}})",
        table::latex_number(&digits_within(e.value(), e.error())),
        table::latex_number(&format!("{:.1e}", e.error())),
        e.kind().word()
    )
}

/// `value` with the significant digits its error supports (through the error's leading
/// digit, plus one guard digit), so that a tiny value keeps its digits: `3.70110e-17 ± 6.0e-30`,
/// never `0.00000000000000004`. Fixed notation inside $[10^{-4}, 10^{8})$, scientific outside,
/// as [`number`] does; never more than the 17 digits an `f64` holds.
fn digits_within(value: f64, error: f64) -> String {
    if value == 0.0 || !value.is_finite() || !(error > 0.0 && error.is_finite()) {
        return number(value);
    }
    let magnitude = value.abs().log10().floor() as i64;
    let last = error.log10().floor() as i64 - 1;
    let significant = (magnitude - last + 1).clamp(1, 17);
    if (1e-4..1e8).contains(&value.abs()) {
        let decimals = (significant - 1 - magnitude).max(0) as usize;
        format!("{value:.decimals$}")
    } else {
        let decimals = (significant - 1) as usize;
        format!("{value:.decimals$e}")
    }
}

/// A number as people read it: the shortest decimal that round-trips, in scientific notation
/// outside $[10^{-4}, 10^{8})$ (so $\eta = 10^{-320}$ is `1e-320`, not 320 digits). Use it for
/// every parameter shown in a title or a message.
pub fn number(v: f64) -> String {
    text::decimal(v)
}

/// A swept parameter as the JSON contract writes every range: `{"from": a, "to": b,
/// "points": n, "spacing": "log" | "linear"}` (once `"0.01..0.9"` strings in one scene,
/// `zeta_from`/`zeta_to` in another, `from`/`to` in a third).
///
/// The spacing is read off the points themselves (equal ratios: `log`; equal steps:
/// `linear`), so that it states what was evaluated; two points are both, and read `linear`.
pub fn range(points: &[f64]) -> serde_json::Value {
    let (from, to) = (points[0], points[points.len() - 1]);
    // Steps compared with the whole span, so that rounding (even of a subnormal end such as
    // 1e-320, with a few bits of precision) never hides the spacing.
    let even = |xs: &[f64]| {
        let span = (xs[xs.len() - 1] - xs[0]).abs();
        let step = (xs[xs.len() - 1] - xs[0]) / (xs.len() - 1) as f64;
        xs.windows(2)
            .all(|w| (w[1] - w[0] - step).abs() <= 1e-6 * span)
    };
    let logs: Vec<f64> = points.iter().map(|p| p.ln()).collect();
    let log = points.len() > 2 && points.iter().all(|&p| p > 0.0) && !even(points) && even(&logs);
    let spacing = if log { "log" } else { "linear" };
    serde_json::json!({
        "from": from,
        "to": to,
        "points": points.len(),
        "spacing": spacing,
    })
}

/// A coefficient series $\sum_k X_k \eta^k$, one entry per order, zeros included.
#[derive(Clone, Debug)]
pub struct Series {
    /// JSON key: `lift`, `pressure`, `flux_constant`, `torque`, `drag`, `axial_torque`,
    /// `rotation_rate`.
    pub key: &'static str,
    /// Heading for people.
    pub title: String,
    /// Plain-text symbol of the coefficient (`L`, `p`, `C`, `Γ`).
    pub symbol: &'static str,
    pub latex_symbol: &'static str,
    /// What the coefficients are, in LaTeX (e.g. `L = \int p\,dx = \sum_k L_k \eta^k`).
    pub definition: String,
    pub entries: Vec<Quantity>,
}

impl Series {
    /// The four series every scene reports, each with its one key, heading and symbol.
    fn standard(key: &'static str, definition: &str, entries: Vec<Quantity>) -> Series {
        let (title, symbol, latex_symbol) = match key {
            "lift" => ("Lift coefficients", "L", "L"),
            "pressure" => ("Pressure terms", "p", "p"),
            // C in h³p′ = C − 6h is the flux constant, not a load.
            "flux_constant" => ("Flux constants C_k", "C", "C"),
            "torque" => ("Pressure-torque coefficients", "Γ", "\\Gamma"),
            "drag" => ("Drag coefficients", "D", "D"),
            "axial_torque" => ("Axial-torque coefficients", "T", "T"),
            "rotation_rate" => ("Torque-free rotation rate", "ω*", "\\omega^*"),
            _ => unreachable!("not a standard series: {key}"),
        };
        Series {
            key,
            title: title.into(),
            symbol,
            latex_symbol,
            definition: definition.into(),
            entries,
        }
    }
    /// $L_k$, the lift coefficients.
    pub fn lift(definition: &str, entries: Vec<Quantity>) -> Series {
        Series::standard("lift", definition, entries)
    }
    /// $p_k(x)$, the pressure terms.
    pub fn pressure(definition: &str, entries: Vec<Quantity>) -> Series {
        Series::standard("pressure", definition, entries)
    }
    /// $C_k$, the flux constants of $h^3p' = C - 6h$.
    pub fn flux_constant(definition: &str, entries: Vec<Quantity>) -> Series {
        Series::standard("flux_constant", definition, entries)
    }
    /// $\Gamma_k$, the pressure-torque coefficients.
    pub fn torque(definition: &str, entries: Vec<Quantity>) -> Series {
        Series::standard("torque", definition, entries)
    }
    /// $D_k$, the force along the wall ([`crate::forces`]).
    pub fn drag(definition: &str, entries: Vec<Quantity>) -> Series {
        Series::standard("drag", definition, entries)
    }
    /// $T_k$, the torque about the body's axis ([`crate::forces`]).
    pub fn axial_torque(definition: &str, entries: Vec<Quantity>) -> Series {
        Series::standard("axial_torque", definition, entries)
    }
    /// $\omega^*_k$, the spin of a torque-free body ([`crate::forces`]).
    pub fn rotation_rate(definition: &str, entries: Vec<Quantity>) -> Series {
        Series::standard("rotation_rate", definition, entries)
    }
}

/// How a statement's two sides relate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Relation {
    Equals,
    /// Asymptotic equality in a limit the title names ($\sim$).
    Asymptotic,
    /// Membership, $f_j \in \mathbb{Q}$.
    ElementOf,
}

/// One statement $\text{lhs} = \text{rhs}$ (or $\sim$), both sides formulas.
#[derive(Clone, Debug)]
pub struct Statement {
    /// Its name within a fact of several statements (a JSON label, e.g. `C_j`).
    pub label: Option<String>,
    pub lhs: Expr,
    pub relation: Relation,
    pub rhs: Expr,
    /// Whether the right-hand side is the start of a longer series (shown as `+ …`; the SymPy
    /// form holds the terms given).
    pub continues: bool,
}

impl Statement {
    pub fn new(lhs: Expr, rhs: Expr) -> Statement {
        Statement {
            label: None,
            lhs,
            relation: Relation::Equals,
            rhs,
            continues: false,
        }
    }
    /// $\text{lhs} \sim \text{rhs}$.
    pub fn asymptotic(lhs: Expr, rhs: Expr) -> Statement {
        Statement {
            relation: Relation::Asymptotic,
            ..Statement::new(lhs, rhs)
        }
    }
    /// $\text{lhs} \in \text{rhs}$.
    pub fn element_of(lhs: Expr, rhs: Expr) -> Statement {
        Statement {
            relation: Relation::ElementOf,
            ..Statement::new(lhs, rhs)
        }
    }
    /// The statement as the start of a longer series.
    pub fn continued(mut self) -> Statement {
        self.continues = true;
        self
    }
    pub fn labelled(mut self, label: impl Into<String>) -> Statement {
        self.label = Some(label.into());
        self
    }
    fn relation(&self, text: bool) -> &'static str {
        match (self.relation, text) {
            (Relation::Equals, _) => "=",
            (Relation::Asymptotic, true) => "~",
            (Relation::Asymptotic, false) => "\\sim",
            (Relation::ElementOf, true) => "∈",
            (Relation::ElementOf, false) => "\\in",
        }
    }
    pub fn text(&self) -> String {
        let more = if self.continues { " + …" } else { "" };
        format!(
            "{} {} {}{more}",
            self.lhs.to_text(),
            self.relation(true),
            self.rhs.to_text()
        )
    }
    pub fn latex(&self) -> String {
        let more = if self.continues { " + \\dots" } else { "" };
        format!(
            "{} {} {}{more}",
            self.lhs.to_latex(),
            self.relation(false),
            self.rhs.to_latex()
        )
    }
    /// The statement as rows of an `align*` environment that fit the page.
    pub fn latex_rows(&self) -> Vec<String> {
        let mut rows =
            notation::latex::related_rows(&self.lhs.to_latex(), self.relation(false), &self.rhs);
        if self.continues {
            if let Some(last) = rows.last_mut() {
                last.push_str(" + \\dots");
            }
        }
        rows
    }
    /// The right-hand side in SymPy syntax: what the statement gives.
    pub fn sympy(&self) -> String {
        self.rhs.to_sympy()
    }
}

/// A line of a model: statements side by side, as (LaTeX, text), both from the one tree.
pub fn model_line(statements: &[Statement]) -> (String, String) {
    let latex: Vec<String> = statements.iter().map(Statement::latex).collect();
    let text: Vec<String> = statements.iter().map(Statement::text).collect();
    (latex.join(",\\quad "), text.join(", "))
}

/// A derived result with a closed form, e.g. the dimensional lift or the pressure zero: one
/// statement, or a labelled list of them (the journal's closed forms).
#[derive(Clone, Debug)]
pub struct Fact {
    pub key: &'static str,
    pub title: String,
    pub statements: Vec<Statement>,
    /// How the fact was obtained or confirmed (not a comparison with the paper: those are
    /// [`Report::checks`]).
    pub remark: Option<String>,
}

impl Fact {
    /// A fact of one statement.
    pub fn new(key: &'static str, title: impl Into<String>, statement: Statement) -> Fact {
        Fact {
            key,
            title: title.into(),
            statements: vec![statement],
            remark: None,
        }
    }
    /// A fact of several labelled statements.
    pub fn list(key: &'static str, title: impl Into<String>, statements: Vec<Statement>) -> Fact {
        Fact {
            key,
            title: title.into(),
            statements,
            remark: None,
        }
    }
    pub fn with_remark(mut self, remark: impl Into<String>) -> Fact {
        self.remark = Some(remark.into());
        self
    }
    /// The statements in plain text, one per line.
    pub fn text(&self) -> String {
        self.statements
            .iter()
            .map(Statement::text)
            .collect::<Vec<_>>()
            .join("\n  ")
    }
    /// The statements in LaTeX, side by side.
    pub fn latex(&self) -> String {
        self.statements
            .iter()
            .map(Statement::latex)
            .collect::<Vec<_>>()
            .join(",\\quad ")
    }
    /// The SymPy form of a one-statement fact (a list's entries each have their own).
    pub fn sympy(&self) -> Option<String> {
        match self.statements.as_slice() {
            [one] => Some(one.sympy()),
            _ => None,
        }
    }
    /// The symbols the statements' right-hand sides (their `exact` strings) use, each once.
    pub fn symbols(&self) -> Vec<Symbol> {
        let mut out: Vec<Symbol> = Vec::new();
        for s in &self.statements {
            for sym in s.rhs.symbols() {
                if !out.contains(&sym) {
                    out.push(sym);
                }
            }
        }
        out
    }
}

/// Everything a scene reports, in the order it is read.
#[derive(Clone, Debug)]
pub struct Report {
    /// Scene name as on the command line (`thin-layer`).
    pub scene: &'static str,
    pub title: String,
    /// The inputs, each a JSON number, flag or word, or a swept range made by [`range`].
    pub parameters: Vec<(&'static str, serde_json::Value)>,
    /// The model, as display equations (LaTeX) with a plain-text twin.
    pub model: Vec<(String, String)>,
    /// The method, paragraph by paragraph (markdown with `$…$`).
    pub method: Vec<String>,
    pub series: Vec<Series>,
    pub facts: Vec<Fact>,
    /// Comparisons with published claims, each with its computed verdict.
    pub checks: Vec<Check>,
    /// Sweeps over a parameter, one row per point.
    pub tables: Vec<Table>,
    /// Named sets of values (e.g. the maximum of a sweep).
    pub records: Vec<Record>,
    pub notes: Vec<String>,
    /// The command that produced the report, without options (`derive`, `solve`, …), named
    /// in the header of generated files.
    pub command: &'static str,
    /// Further top-level JSON keys of one command (`scene`: `inputs`, `groups`, `regime`, the
    /// forces, `warnings`), each declared in the schema; people read the same content in the
    /// report's records, tables and notes.
    pub extra: Vec<(&'static str, serde_json::Value)>,
}

/// Output formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Text,
    Markdown,
    Latex,
    Json,
}

impl Format {
    /// Every format, in the order they are offered.
    pub const ALL: [Format; 4] = [Format::Text, Format::Markdown, Format::Latex, Format::Json];

    /// The name by which the format is asked for (`--format markdown`).
    pub fn name(self) -> &'static str {
        match self {
            Format::Text => "text",
            Format::Markdown => "markdown",
            Format::Latex => "latex",
            Format::Json => "json",
        }
    }
}

/// A format name that is none of [`Format::ALL`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0:?} is not a format: the formats are {names}", names = Format::ALL.map(Format::name).join(", "))]
pub struct UnknownFormat(pub String);

impl std::str::FromStr for Format {
    type Err = UnknownFormat;
    fn from_str(s: &str) -> Result<Format, UnknownFormat> {
        Format::ALL
            .into_iter()
            .find(|f| f.name() == s)
            .ok_or_else(|| UnknownFormat(s.to_string()))
    }
}

impl Report {
    /// An empty report of `asym derive <scene>`, to be filled field by field.
    pub fn new(scene: &'static str, title: impl Into<String>) -> Report {
        Report {
            scene,
            title: title.into(),
            parameters: Vec::new(),
            model: Vec::new(),
            method: Vec::new(),
            series: Vec::new(),
            facts: Vec::new(),
            checks: Vec::new(),
            tables: Vec::new(),
            records: Vec::new(),
            notes: Vec::new(),
            command: "derive",
            extra: Vec::new(),
        }
    }
    pub fn render(&self, format: Format) -> String {
        match format {
            Format::Text => text::render(self),
            Format::Markdown => markdown::render(self),
            Format::Latex => latex::render(self),
            Format::Json => json::render(self),
        }
    }
    /// The parameters for people, as the headers of the text and markdown name them:
    /// `eta = 2.0`, a range as `zeta = 0.001..1000 (5 points, log spacing)`.
    pub fn parameters_text(&self) -> String {
        self.parameters
            .iter()
            .map(
                |(k, v)| match (v.get("from"), v.get("to"), v.get("points")) {
                    (Some(from), Some(to), Some(points)) => format!(
                        "{k} = {}..{} ({points} points, {} spacing)",
                        number(from.as_f64().unwrap_or(f64::NAN)),
                        number(to.as_f64().unwrap_or(f64::NAN)),
                        v["spacing"].as_str().unwrap_or("unknown")
                    ),
                    _ => format!("{k} = {v}"),
                },
            )
            .collect::<Vec<_>>()
            .join(", ")
    }
    /// Every symbol the report's formulas use, each once, for the document's symbols table.
    pub fn symbols(&self) -> Vec<Symbol> {
        let mut out: Vec<Symbol> = Vec::new();
        let all = self
            .series
            .iter()
            .flat_map(|s| s.entries.iter().flat_map(Quantity::symbols))
            .chain(self.facts.iter().flat_map(Fact::symbols));
        for sym in all {
            if !out.contains(&sym) {
                out.push(sym);
            }
        }
        out
    }
    pub fn series(&self, key: &str) -> Option<&Series> {
        self.series.iter().find(|s| s.key == key)
    }
    /// The checks against published claims as a table for people (source, claim, ours,
    /// verdict); the evidence follows it in each renderer.
    fn checks_table(&self) -> Table {
        let columns = vec![
            Column::new("source", "source", "\\text{source}"),
            Column::new("statement", "claim", "\\text{claim}"),
            Column::new("claimed", "claimed", "\\text{claimed}"),
            Column::new("ours", "ours", "\\text{ours}"),
            Column::new("verdict", "verdict", "\\text{verdict}"),
        ];
        let rows = self
            .checks
            .iter()
            .map(|c| {
                vec![
                    Cell::Text(c.claim.source.clone()),
                    Cell::Text(c.claim.statement.clone()),
                    Cell::Text(claimed(c)),
                    Cell::Text(check_ours(c)),
                    Cell::Text(c.verdict.word().into()),
                ]
            })
            .collect();
        Table {
            key: "checks",
            title: CHECKS_TITLE.into(),
            columns,
            rows,
        }
    }
}

/// The heading of the checks in every format: most are the paper's claims, some another
/// engine's independent value (the source says which).
const CHECKS_TITLE: &str = "Checks against the paper and independent engines";

/// The claim's number with its precision (none for an exact claim).
fn claimed(c: &Check) -> String {
    if c.claim.precision == 0.0 {
        number(c.claim.value)
    } else {
        let p = number(c.claim.precision);
        let p = if p.len() <= 8 {
            p
        } else {
            format!("{:.1e}", c.claim.precision)
        };
        format!("{} ± {p}", number(c.claim.value))
    }
}

/// Our side of a check: exact values (error 0) as the rounded number, estimates with their
/// error and its kind.
fn check_ours(c: &Check) -> String {
    if c.ours.error() == 0.0 {
        number(c.ours.value())
    } else {
        estimate_text(&c.ours)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn estimates_keep_their_significant_digits_at_every_magnitude() {
        // Tiny values were once shown in fixed point: 3.7e-17 read 0.00000000000000004.
        assert_eq!(
            digits_within(3.7011016503e-17, 6.0e-30),
            "3.70110165030000e-17"
        );
        assert_eq!(digits_within(-1.2345e-40, 1e-45), "-1.234500e-40");
        assert_eq!(digits_within(1.2345e12, 0.5), "1.23450000000000e12");
        // The normal range reads as before: decimals through the error's digit and one guard.
        assert_eq!(digits_within(8.0, 8.2e-15), "8.0000000000000000");
        assert_eq!(digits_within(0.51882661311221, 1.1e-13), "0.51882661311221");
        // Never more digits than an f64 holds, and an error larger than the value keeps one.
        assert_eq!(digits_within(1.0 / 3.0, 1e-30), "0.33333333333333331");
        assert_eq!(digits_within(2e-20, 1e-10), "2e-20");
        assert_eq!(digits_within(0.0, 1e-10), "0");
    }

    #[test]
    fn a_range_says_its_ends_its_points_and_its_spacing() {
        let r = range(&[1e-3, 1e-1, 10.0]);
        assert_eq!(
            r,
            serde_json::json!({"from": 1e-3, "to": 10.0, "points": 3, "spacing": "log"})
        );
        assert_eq!(range(&[1.0, 2.0, 3.0])["spacing"], "linear");
        assert_eq!(range(&[-1.0, 0.0, 1.0])["spacing"], "linear");
        // A subnormal end holds a few bits: its ratio to the next point is far from the
        // others', its logarithm is not.
        let (a, b) = (1e-320f64.ln(), 0.0);
        let tiny: Vec<f64> = (0..5)
            .map(|i| {
                if i == 0 {
                    1e-320
                } else {
                    (a + (b - a) * i as f64 / 4.0).exp()
                }
            })
            .collect();
        assert_eq!(range(&tiny)["spacing"], "log");
    }

    #[test]
    fn a_range_reads_as_its_ends_for_people() {
        let mut r = Report::new("incompressible", "t");
        r.parameters = vec![("zeta", range(&[1e-3, 1.0, 1e3])), ("n", 3.into())];
        assert_eq!(
            r.parameters_text(),
            "zeta = 0.001..1000 (3 points, log spacing), n = 3"
        );
    }

    #[test]
    fn a_truncated_law_says_so_in_every_notation() {
        let law = Statement::new(
            Expr::symbol(Symbol::fixed("L", "L", "L", "lift")),
            Expr::ratio(3, 8) * Expr::Pi,
        )
        .continued();
        assert!(law.text().ends_with(" + …"));
        assert!(law.latex().ends_with(" + \\dots"));
        assert!(law.latex_rows().last().unwrap().ends_with(" + \\dots"));
        assert_eq!(law.sympy(), "3*pi/8");
    }

    #[test]
    fn parameters_read_compactly() {
        assert_eq!(number(1e-320), "1e-320");
        assert_eq!(number(5e-324), "5e-324");
        assert_eq!(number(0.25), "0.25");
        assert_eq!(number(1e300), "1e300");
    }
}
