//! The generic scene of a first-order kernel material: a response with one parameter, its
//! first-order lift $L_1$ by every route it has, its exact small- and large-parameter laws, a
//! sweep and its plot.
//!
//! A material implements [`Material`] (name, parameter and its domain, $L_1$ with its error,
//! the laws, notes); [`report`] and [`sweep`] turn it into a [`Report`], and the CLI
//! (`src/cli/material.rs`) gives it a subcommand from one registration line. Nothing here is
//! specific to a material.

use crate::domain::{Domain, DomainError};
use crate::exact::PiMultiple;
use crate::export::plot::{Curve, CurveStyle, Plot};
use crate::export::{Cell, Column, Fact, Quantity, Report, Series, Statement, Table};
use crate::notation::{Expr, Symbol as Name};
use crate::value::Estimate;

/// A material's one real parameter and where it may lie: the closed interval
/// `[lower, upper]`, declared once (it drives the check, the messages and `--help`).
#[derive(Clone, Copy, Debug)]
pub struct Parameter {
    /// JSON key, e.g. `de`.
    pub key: &'static str,
    /// Command-line flag, e.g. `--de`.
    pub flag: &'static str,
    pub latex: &'static str,
    pub sympy: &'static str,
    /// The admissible range, declared once on the material's type in [`crate::domain`]; its
    /// symbol (`De`) and description name the parameter in text, messages and `--help`.
    pub domain: Domain,
    /// A typical range, for messages (`1e-3..1e3`).
    pub sweep_example: &'static str,
}

impl Parameter {
    /// The parameter as a formula's symbol.
    pub fn expr(&self) -> Expr {
        Expr::symbol(Name::fixed(
            self.domain.symbol,
            self.latex,
            self.sympy,
            self.domain.what,
        ))
    }
    /// Plain-text symbol, e.g. `De`.
    pub fn symbol(&self) -> &'static str {
        self.domain.symbol
    }
    /// What it is, for messages and plots.
    pub fn what(&self) -> &'static str {
        self.domain.what
    }
    /// Whether `v` is a finite number in the domain.
    pub fn contains(&self, v: f64) -> bool {
        self.domain.contains(v)
    }
    /// The domain in words.
    pub fn accepted(&self) -> String {
        self.domain.accepted()
    }
    /// `v` if it is in the domain, else the error naming the value and the domain.
    pub fn check(&self, v: f64) -> Result<f64, MaterialError> {
        Ok(self.domain.check(v)?)
    }
}

/// Where a material's parameter is out of its domain.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MaterialError {
    #[error(transparent)]
    OutOfRange(#[from] DomainError),
    #[error(transparent)]
    Forces(#[from] ForcesError),
    #[error("--forces is not available for the {0} scene: it has no load moments")]
    NoForces(&'static str),
}

/// A factor multiplying a term of a law that is not a power of the parameter (a logarithm),
/// as a formula in the parameter.
#[derive(Clone, Copy, Debug)]
pub struct Factor(pub fn(parameter: Expr) -> Expr);

/// One exact term $q\pi^k\,P^{\,n}\,[\text{factor}]$ of a law in the parameter $P$.
#[derive(Clone, Debug)]
pub struct Term {
    pub coeff: PiMultiple,
    /// The power $n$ of the parameter (negative for a large-parameter law).
    pub power: i32,
    pub factor: Option<Factor>,
}

/// An exact law for $L_1$ at one end of the parameter's domain: its first terms.
#[derive(Clone, Debug)]
pub struct Law {
    /// JSON key.
    pub key: &'static str,
    pub title: String,
    pub terms: Vec<Term>,
    /// Whether the full series converges (else it is asymptotic).
    pub convergent: bool,
    /// Where it comes from and how far it holds.
    pub note: String,
}

impl Law {
    /// The law's terms as a formula in the parameter.
    fn expr(&self, p: &Parameter) -> Expr {
        Expr::sum(self.terms.iter().map(|t| {
            Expr::product([
                t.coeff.to_expr(),
                Expr::powi(p.expr(), i64::from(t.power)),
                t.factor.map_or_else(Expr::one, |f| (f.0)(p.expr())),
            ])
        }))
    }
    /// The law as a [`Fact`] (its `exact` without the omitted terms).
    fn fact(&self, p: &Parameter, check: String) -> Fact {
        let kind = if self.convergent {
            "convergent"
        } else {
            "asymptotic"
        };
        Fact::new(
            self.key,
            self.title.clone(),
            Statement::new(Name::lhs("L₁", "L_1"), self.expr(p)).continued(),
        )
        .with_remark(format!("the series is {kind}. {}. {check}", self.note))
    }
}

/// A first-order kernel material: everything its scene needs.
pub trait Material: Sized {
    /// The scene and subcommand name, e.g. `viscoelastic`.
    const SCENE: &'static str;
    /// The report's title.
    const TITLE: &'static str;
    /// One line for `--help`.
    const ABOUT: &'static str;
    /// The one parameter and its domain.
    const PARAMETER: Parameter;

    /// The material at a parameter value, refused outside [`Material::PARAMETER`]'s domain.
    fn at(value: f64) -> Result<Self, MaterialError>;
    /// The parameter value it was built with.
    fn value(&self) -> f64;
    /// $L_1$ with its error, by the best route at this parameter.
    fn lift(&self) -> Estimate;
    /// $L_1$ exactly, where it is known in closed form at this parameter (a limit).
    fn exact_lift(&self) -> Option<PiMultiple> {
        None
    }
    /// $L_1$ by every route that is useful here, each with a short name (for the report's
    /// cross-check).
    fn routes(&self) -> Vec<(&'static str, Estimate)>;
    /// The small-parameter law at this value with its error, where it is useful.
    fn small_law_at(&self) -> Option<Estimate>;
    /// The large-parameter law at this value with its error, where it is useful.
    fn large_law_at(&self) -> Option<Estimate>;
    /// The model, as (LaTeX, text) display equations.
    fn model() -> Vec<(String, String)>;
    /// The method, paragraph by paragraph.
    fn method() -> Vec<String>;
    /// The exact small-parameter series.
    fn small_law() -> Law;
    /// The exact large-parameter law.
    fn large_law() -> Law;
    fn notes(&self) -> Vec<String>;
    /// The load moments $F_k$, $I_k$, $A_k$ at $\omega = 0$ through the first order at which drag
    /// and torque leave their rigid values, with errors (order 0 the rigid cylinder's), where
    /// the material has them.
    fn load_moments(&self) -> Option<LoadMoments<Estimate>> {
        None
    }
}

/// Two values agree when they differ by no more than their combined error.
fn agree(a: &Estimate, b: &Estimate) -> bool {
    (a.value() - b.value()).abs() <= a.error() + b.error()
}

fn estimate_cell(e: &Estimate) -> Cell {
    Cell::Estimate(e.clone())
}

fn quantity(e: &Estimate) -> Quantity {
    Quantity::Estimate(e.clone())
}

/// How a law compares at `m` with another route to $L_1$ (never with itself: where the law is
/// the reported $L_1$, the comparison is with the next route).
fn law_check<M: Material>(m: &M, law: Option<Estimate>, which: &str) -> String {
    let p = M::PARAMETER;
    let at = format!("{} = {}", p.symbol(), crate::export::number(m.value()));
    let Some(l) = law else {
        return format!("At {at} the {which} is not evaluated (outside its useful range)");
    };
    let routes = m.routes();
    let Some((name, other)) = routes.iter().find(|(_, e)| e.method() != l.method()) else {
        return format!(
            "At {at} the {which} gives {} ± {:.1e} ({}); no other route applies",
            l.value(),
            l.error(),
            l.kind().word()
        );
    };
    format!(
        "At {at} the {which} gives {} ± {:.1e} ({}) against the {name}, {} ± {:.1e} ({}): {}",
        l.value(),
        l.error(),
        l.kind().word(),
        other.value(),
        other.error(),
        other.kind().word(),
        if agree(&l, other) { "agree" } else { "DIFFER" }
    )
}

fn series<M: Material>(m: &M, lift: &Estimate) -> Series {
    Series::lift(
        &format!(
            "L = \\int p\\,dx = L_1({})\\,\\eta + O(\\eta^2)",
            M::PARAMETER.latex
        ),
        vec![
            Quantity::Number(PiMultiple::rational(crate::exact::Rational::zero())),
            m.exact_lift()
                .map_or_else(|| quantity(lift), Quantity::Number),
        ],
    )
}

/// The report for `asym derive <material> --<parameter> V`.
pub fn report<M: Material>(value: f64) -> Result<Report, MaterialError> {
    let p = M::PARAMETER;
    let m = M::at(value)?;
    let lift = m.lift();
    let mut r = Report::new(M::SCENE, M::TITLE);
    r.parameters = vec![(p.key, serde_json::json!(value))];
    r.model = M::model();
    r.method = M::method();
    r.series = vec![series(&m, &lift)];
    r.facts = vec![
        M::small_law().fact(&p, law_check(&m, m.small_law_at(), "series")),
        M::large_law().fact(&p, law_check(&m, m.large_law_at(), "law")),
    ];
    let routes = m.routes();
    r.tables = vec![Table {
        key: "routes",
        title: format!(
            "L₁ at {} = {} by every route",
            p.symbol(),
            crate::export::number(value)
        ),
        columns: vec![
            Column::new("route", "route", "\\text{route}"),
            Column::new("lift", "L₁", "L_1"),
            Column::new("kind", "error is", "\\text{error is}"),
            Column::new("agrees", "agrees with L₁", "\\text{agrees with } L_1"),
        ],
        rows: routes
            .iter()
            .map(|(name, e)| {
                vec![
                    Cell::Text(name.to_string()),
                    estimate_cell(e),
                    Cell::Text(e.kind().word().into()),
                    Cell::Flag(agree(e, &lift)),
                ]
            })
            .collect(),
    }];
    r.notes = m.notes();
    Ok(r)
}

/// The report and plot for a sweep over `points` of the parameter.
pub fn sweep<M: Material>(points: &[f64]) -> Result<(Report, Plot), MaterialError> {
    let p = M::PARAMETER;
    let materials = points
        .iter()
        .map(|&v| M::at(v))
        .collect::<Result<Vec<_>, _>>()?;
    let lifts: Vec<Estimate> = materials.iter().map(|m| m.lift()).collect();
    let small: Vec<Option<Estimate>> = materials.iter().map(|m| m.small_law_at()).collect();
    let large: Vec<Option<Estimate>> = materials.iter().map(|m| m.large_law_at()).collect();
    let mut r = Report::new(
        M::SCENE,
        format!("{} — L₁ over a range of {}", M::TITLE, p.symbol()),
    );
    r.parameters = vec![(p.key, crate::export::range(points))];
    r.model = M::model();
    r.method = M::method();
    let first = materials.first().expect("a sweep has points");
    let small_check = law_check(first, small[0].clone(), "series");
    let last = materials.last().expect("a sweep has points");
    let n = points.len() - 1;
    let large_check = law_check(last, large[n].clone(), "law");
    r.facts = vec![
        M::small_law().fact(&p, small_check),
        M::large_law().fact(&p, large_check),
    ];
    let opt = |e: &Option<Estimate>| e.as_ref().map_or(Cell::Absent, estimate_cell);
    r.tables = vec![Table {
        key: "sweep",
        title: format!("L₁({}) and the two laws", p.symbol()),
        columns: vec![
            Column::new(p.key, p.symbol(), p.latex),
            Column::new("lift", "L₁", "L_1"),
            Column::new("kind", "error is", "\\text{error is}"),
            Column::new("small", "small-end series", "\\text{small-end series}"),
            Column::new("large", "large-end law", "\\text{large-end law}"),
        ],
        rows: points
            .iter()
            .zip(&lifts)
            .zip(small.iter().zip(&large))
            .map(|((&v, l), (s, g))| {
                vec![
                    Cell::Value(v),
                    estimate_cell(l),
                    Cell::Text(l.kind().word().into()),
                    opt(s),
                    opt(g),
                ]
            })
            .collect(),
    }];
    r.notes = first.notes();
    r.notes.push(
        "a law is shown (—) only where it is useful: the small-end series where its proved error is below 10⁻³ of it, the large-end law where it is summed (see its note)"
            .into(),
    );
    let curve = |label: String, vals: &[Option<Estimate>]| Curve {
        label,
        points: points
            .iter()
            .zip(vals)
            .filter_map(|(&v, e)| e.as_ref().map(|e| (v, e.value())))
            .collect(),
        style: CurveStyle::Dashed,
    };
    let plot = Plot {
        title: format!("{}: first-order lift L₁({})", M::TITLE, p.symbol()),
        x_label: p.what().into(),
        y_label: "L₁".into(),
        x_log: points[0] > 0.0,
        y_log: true,
        curves: vec![
            Curve {
                label: format!("L₁({})", p.symbol()),
                points: points
                    .iter()
                    .zip(&lifts)
                    .map(|(&v, l)| (v, l.value()))
                    .collect(),
                style: CurveStyle::Line,
            },
            curve(format!("small-{} series", p.symbol()), &small),
            curve(format!("large-{} law", p.symbol()), &large),
        ],
    };
    Ok((r, plot))
}

// ---------------------------------------------------------------------------------------
// Drag, axial torque and free rotation (`--forces [--omega W] [--free-rotation]`), shared by
// the kernel scenes: each gives its load moments at ω = 0 through its first nonvanishing order,
// with errors; the rigid order 0 is exact (F₀ = 2π, I₀ = π, A₀ = 0).

use crate::forces::{ForcesError, LoadMoments, Rotation};

/// What `--forces` asks of a kernel scene.
#[derive(Clone, Debug, PartialEq)]
pub struct ForcesRequest {
    pub rotation: Rotation,
    /// `--free-rotation`: also the torque-free spin $\omega^*_k$.
    pub free_rotation: bool,
}

/// The rigid cylinder's moments over π: $F_0 = 2$, $I_0 = 1$, $A_0 = 0$.
fn rigid_over_pi() -> LoadMoments<crate::exact::Rational> {
    use crate::exact::Rational;
    LoadMoments {
        form: vec![Rational::from(2)],
        inverse_gap: vec![Rational::one()],
        asymmetry: vec![Rational::zero()],
    }
}

/// The moments through order $K$ with the rigid order 0 in front: `higher[j]` is order $j + 1$
/// as (F, I, A).
pub fn with_rigid(higher: &[(Estimate, Estimate, Estimate)]) -> LoadMoments<Estimate> {
    let pi = std::f64::consts::PI;
    let exact = |v: f64| Estimate::bound(v, 0.5 * f64::EPSILON * v.abs(), "exact (rigid cylinder)");
    let mut m = LoadMoments {
        form: vec![exact(2.0 * pi)],
        inverse_gap: vec![exact(pi)],
        asymmetry: vec![Estimate::bound(0.0, 0.0, "exact (rigid cylinder)")],
    };
    for (f, i, a) in higher {
        m.form.push(f.clone());
        m.inverse_gap.push(i.clone());
        m.asymmetry.push(a.clone());
    }
    m
}

/// $\omega^*_k$ with errors: the values by [`LoadMoments::rotation_rate`] in `f64`, each error
/// the sum over the moments of the change a step of that moment's error makes (the map is a
/// polynomial in the moments over $I_0 + B_0 = 2\pi$, linear at the first nonvanishing order),
/// plus rounding. An estimate.
pub fn rotation_rate_estimate(m: &LoadMoments<Estimate>) -> Result<Vec<Estimate>, ForcesError> {
    let values = |m: &LoadMoments<Estimate>, bump: Option<(usize, usize)>| {
        let pick = |which: usize, v: &[Estimate]| -> Vec<f64> {
            v.iter()
                .enumerate()
                .map(|(k, e)| match bump {
                    Some((w, j)) if w == which && j == k => e.value() + e.error(),
                    _ => e.value(),
                })
                .collect()
        };
        LoadMoments {
            form: pick(0, &m.form),
            inverse_gap: pick(1, &m.inverse_gap),
            asymmetry: pick(2, &m.asymmetry),
        }
        .rotation_rate()
    };
    let base = values(m, None)?;
    let mut error: Vec<f64> = base.iter().map(|v| 4.0 * f64::EPSILON * v.abs()).collect();
    for (which, series) in [&m.form, &m.inverse_gap, &m.asymmetry]
        .into_iter()
        .enumerate()
    {
        for (j, e) in series.iter().enumerate() {
            if e.error() > 0.0 {
                let bumped = values(m, Some((which, j)))?;
                for (err, (b, v)) in error.iter_mut().zip(bumped.iter().zip(&base)) {
                    *err += (b - v).abs();
                }
            }
        }
    }
    Ok(base
        .into_iter()
        .zip(error)
        .map(|(v, e)| {
            Estimate::estimate(
                v,
                e,
                "ω*_k from the load moments (torque-free balance, one division per order); error: the change from each moment's error, plus rounding",
            )
        })
        .collect())
}

/// The series `drag`, `axial_torque` and (with `--free-rotation`) `rotation_rate` of a kernel
/// scene from its moments `m` ($\omega = 0$, orders $0..=K$): order 0 exact (the rigid cylinder,
/// $D_0 = -2\pi$, $T_0 = -2\pi\omega$, $\omega^*_0 = 0$), the orders beyond with their errors.
/// `softness` names the scene's expansion variable in the definitions (LaTeX).
pub fn force_series(
    m: &LoadMoments<Estimate>,
    request: &ForcesRequest,
    softness: &str,
) -> Result<Vec<Series>, ForcesError> {
    let rigid = rigid_over_pi();
    let rot = &request.rotation;
    // Which orders are exactly zero, decided from the inputs (the estimates' arithmetic adds
    // rounding floors): an order whose three moments are exact zeros (a symmetric kernel's odd
    // orders), every order ≥ 1 without entrainment (ω = −1: no pressure at all), and ω*_k while
    // every moment of orders 1..=k vanishes.
    let zero_moments = |k: usize| {
        [&m.form[k], &m.inverse_gap[k], &m.asymmetry[k]]
            .iter()
            .all(|e| e.value() == 0.0 && e.error() == 0.0)
    };
    let no_entrainment = rot.entrainment().is_zero();
    let load_zero = |k: usize| no_entrainment || zero_moments(k);
    let rate_zero = |k: usize| (1..=k).all(zero_moments);
    let first =
        |exact: PiMultiple, rest: Vec<Estimate>, zero: &dyn Fn(usize) -> bool| -> Vec<Quantity> {
            std::iter::once(Quantity::Number(exact))
                .chain(rest.into_iter().enumerate().skip(1).map(|(k, e)| {
                    if zero(k) {
                        Quantity::Number(PiMultiple::rational(crate::exact::Rational::zero()))
                    } else {
                        Quantity::Estimate(e)
                    }
                }))
                .collect()
        };
    // D_k and T_k combine the three moments: say so, with where the moments come from.
    let from_moments = |v: Vec<Estimate>, what: &str| -> Vec<Estimate> {
        v.into_iter()
            .enumerate()
            .map(|(k, e)| {
                let source = m.form[k].method().to_string();
                e.with_method(format!(
                    "{what}_{k}(ω) from the moments F_{k}, I_{k}, A_{k} at ω = 0; F_{k} by {source}"
                ))
            })
            .collect()
    };
    let omega = crate::export::number(rot.to_f64());
    let upto = format!("\\sum_k D_k {softness}^k");
    let mut out = vec![
        Series::drag(
            &format!("D = -\\int (p\\,h_b' + \\tau)\\,dx = {upto},\\ \\omega = {omega}\\ (\\text{{units }}\\mu V\\sqrt{{2R/h_0}}\\text{{ per length}})"),
            first(
                PiMultiple::new(rigid.drag(rot)[0].clone(), 1),
                from_moments(m.drag(rot), "D"),
                &load_zero,
            ),
        ),
        Series::axial_torque(
            &format!("T = \\int \\tau\\,dx = \\sum_k T_k {softness}^k,\\ \\omega = {omega}\\ (\\text{{units }}\\mu V R\\sqrt{{2R/h_0}}\\text{{ per length}})"),
            first(
                PiMultiple::new(rigid.axial_torque(rot)[0].clone(), 1),
                from_moments(m.axial_torque(rot), "T"),
                &load_zero,
            ),
        ),
    ];
    if request.free_rotation {
        let rates = rotation_rate_estimate(m)?;
        out.push(Series::rotation_rate(
            &format!(
                "\\omega^* = \\sum_k \\omega^*_k {softness}^k\\ (\\text{{the spin }}\\Omega R/V\\text{{ at which }} T = 0)"
            ),
            first(
                PiMultiple::rational(crate::exact::Rational::zero()),
                rates,
                &rate_zero,
            ),
        ));
    }
    Ok(out)
}

/// Adds the `--forces` series to a material's report at `value` (see [`force_series`]).
pub fn add_forces<M: Material>(
    r: &mut Report,
    value: f64,
    request: &ForcesRequest,
) -> Result<(), MaterialError> {
    let m = M::at(value)?;
    let moments = m.load_moments().ok_or(MaterialError::NoForces(M::SCENE))?;
    r.series.extend(force_series(&moments, request, "\\eta")?);
    r.notes.push(forces_note(&moments));
    Ok(())
}

/// What the force series are and where their first order comes from.
pub fn forces_note(m: &LoadMoments<Estimate>) -> String {
    let k = m.orders();
    format!(
        "drag D and axial torque T (rolling sense positive) per unit length, in units μV√(2R/h₀) and μVR√(2R/h₀), from the moments F = ∫h_b′p dx, I = ∫dx/h, A = η∫K[p]′p dx of the non-spinning solution: T_k(ω) = (1+ω)^k[(1−ω)I_k − (1+ω)(F_k + A_k)/2], D_k(ω) = −(1+ω)^(k+1)F_k − T_k(ω); order 0 is the rigid cylinder's (D₀ = −2π, T₀ = −2πω), exact; order {k} by {}",
        m.form.last().map_or("", |e| e.method())
    )
}

/// The `--forces` table of a sweep: at each point the first nonvanishing order $K$ of the drag,
/// the axial torque and (with `--free-rotation`) $\omega^*$, with errors. `parameter` is the
/// swept parameter's column, `moments` the moments at each point (orders $0..=K$).
pub fn force_table(
    parameter: Column,
    points: &[f64],
    moments: &[LoadMoments<Estimate>],
    request: &ForcesRequest,
) -> Result<Table, ForcesError> {
    let k = moments.first().map_or(0, |m| m.orders());
    let rot = &request.rotation;
    let mut columns = vec![
        parameter,
        Column::new("drag", format!("D_{k}"), format!("D_{k}")),
        Column::new("axial_torque", format!("T_{k}"), format!("T_{k}")),
    ];
    if request.free_rotation {
        columns.push(Column::new(
            "rotation_rate",
            format!("ω*_{k}"),
            format!("\\omega^*_{k}"),
        ));
    }
    let mut rows = Vec::with_capacity(points.len());
    for (&v, m) in points.iter().zip(moments) {
        let from = |e: &Estimate, what: &str| {
            Cell::Estimate(e.clone().with_method(format!(
                "{what}_{k}(ω) from the moments F_{k}, I_{k}, A_{k} at ω = 0; F_{k} by {}",
                m.form[k].method()
            )))
        };
        let mut row = vec![
            Cell::Value(v),
            from(&m.drag(rot)[k], "D"),
            from(&m.axial_torque(rot)[k], "T"),
        ];
        if request.free_rotation {
            row.push(Cell::Estimate(rotation_rate_estimate(m)?[k].clone()));
        }
        rows.push(row);
    }
    Ok(Table {
        key: "forces",
        title: format!(
            "Drag and axial torque at order η^{k}, ω = {} (per unit length, units μV√(2R/h₀) and μVR√(2R/h₀))",
            crate::export::number(rot.to_f64())
        ),
        columns,
        rows,
    })
}

/// Adds the `--forces` table to a material's sweep over `points` (see [`force_table`]).
pub fn add_sweep_forces<M: Material>(
    r: &mut Report,
    points: &[f64],
    request: &ForcesRequest,
) -> Result<(), MaterialError> {
    let p = M::PARAMETER;
    let moments = points
        .iter()
        .map(|&v| {
            M::at(v)?
                .load_moments()
                .ok_or(MaterialError::NoForces(M::SCENE))
        })
        .collect::<Result<Vec<_>, _>>()?;
    push_force_table(
        r,
        Column::new(p.key, p.symbol(), p.latex),
        points,
        &moments,
        request,
    )?;
    Ok(())
}

/// The sweep's [`force_table`] and, once, the note on how its moments were found.
pub fn push_force_table(
    r: &mut Report,
    parameter: Column,
    points: &[f64],
    moments: &[LoadMoments<Estimate>],
    request: &ForcesRequest,
) -> Result<(), ForcesError> {
    r.tables
        .push(force_table(parameter, points, moments, request)?);
    if let Some(m) = moments.first() {
        r.notes.push(forces_note(m));
    }
    Ok(())
}
