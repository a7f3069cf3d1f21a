//! `asym sweep thin-layer`: the lift over a range of softness by the full solver with
//! continuation, and its maximum located by an optimiser with a convergence study.

use crate::export::plot::{Curve, CurveStyle, Plot};
use crate::export::{Cell, Column, Record, Report, Table};
use crate::numeric::nonlinear::{LiftMaximum, Refined, RefinedParams, RefinedSolution};
use crate::value::{Check, Claim};

/// The paper's location of the maximum lift (§3, figure 3a), as it prints it.
pub const PAPER_ETA_MAX: f64 = 2.06;

/// The paper's $\eta_{\max}$ against ours: the verdict follows from the numbers, with the
/// two-decimal rounding of ours as evidence.
pub fn eta_max_check(eta: &crate::value::Estimate) -> Check {
    Check::against(
        Claim::rounded("§3 and figure 3(a)", "η_max = 2.06", PAPER_ETA_MAX, 2),
        eta.clone(),
    )
    .with_evidence(format!(
        "ours rounds to {:.2} ({:.3} to three decimals)",
        eta.value(),
        eta.value()
    ))
}

/// The maximum found by the optimiser on two ladders of grids (the second one finer).
pub struct MaximumStudy {
    pub maximum: LiftMaximum,
    pub check: LiftMaximum,
}

/// Why a sweep has no maximum to search for.
#[derive(Debug, Clone, PartialEq)]
pub enum MaximumAbsent {
    /// A single softness: nothing to compare.
    OnePoint,
    /// No interior sample is a peak and the slopes $dL/d\eta$ at the ends are not $+$ then $-$.
    Slopes {
        from: f64,
        to: f64,
        at_from: f64,
        at_to: f64,
    },
}

/// The outcome of the maximum search of a sweep.
// `Found` holds two `LiftMaximum`s (η and L as `value::Estimate`s, with their methods).
#[allow(clippy::large_enum_variant)]
pub enum Maximum {
    Found(MaximumStudy),
    /// The samples bracket a maximum but the optimiser failed (the reason).
    SearchFailed(String),
    Absent(MaximumAbsent),
}

impl Maximum {
    pub fn found(&self) -> Option<&MaximumStudy> {
        match self {
            Maximum::Found(st) => Some(st),
            _ => None,
        }
    }
}

// Seam with the solver: its refined values are estimates (refinement ladders, not proofs).
fn estimated(r: &Refined, method: &str) -> crate::value::Estimate {
    crate::value::Estimate::estimate(r.value(), r.error(), method)
}

fn estimate(r: &Refined, method: &str) -> Cell {
    Cell::Estimate(estimated(r, method))
}

const LADDER: &str =
    "full solver on a ladder of grids (error: refinement estimate from the last grids)";
const MAXIMUM: &str =
    "root of dL/dη on a ladder of grids (error: refinement estimate of the roots)";

/// The report for `asym sweep thin-layer --eta A..B --points N`.
pub fn report(
    points: &[RefinedSolution],
    maximum: &Maximum,
    params: &RefinedParams,
    forces: bool,
) -> Report {
    let study = maximum.found();
    let (from, to) = (
        points.first().map_or(f64::NAN, |p| p.softness),
        points.last().map_or(f64::NAN, |p| p.softness),
    );
    let mut r = Report::new(
        "thin-layer",
        format!(
            "Thin compressible layer: lift L(η) for η from {} to {}",
            crate::export::number(from),
            crate::export::number(to)
        ),
    );
    r.command = "sweep";
    let etas: Vec<f64> = points.iter().map(|p| p.softness).collect();
    r.parameters.push(("eta", crate::export::range(&etas)));
    r.parameters
        .push(("tolerance", serde_json::json!(params.relative_tolerance)));
    r.model = super::solve::model(params.rigid_gap);
    r.method = super::solve::method(params);
    r.method.push(
        "Continuation along the sweep: every grid of each point starts from the same grid's \
         solution at the previous point. The maximum: on each grid of a ladder, Brent's method \
         on $dL/d\\eta = 0$, with $dL/d\\eta$ from implicit differentiation of the discrete \
         equations ($J\\,\\dot z = -\\partial_\\eta R$, one extra factorisation); the estimate is \
         the refinement rule applied to the ladder's roots, and a second, finer ladder checks it."
            .into(),
    );
    let mut columns = vec![
        Column::new("eta", "η", "\\eta"),
        Column::new("lift", "L", "L"),
        Column::new("flux_constant", "C", "C"),
        Column::new("minimum_gap", "h_min", "h_{\\min}"),
    ];
    if forces {
        r.parameters
            .push(("omega", serde_json::json!(params.rotation)));
        r.method.push(super::solve::loads_method());
        r.notes.push(format!(
            "Drag D in units of {}, axial torque T in units of {}, at ω = {}.",
            super::solve::DRAG_UNIT,
            super::solve::TORQUE_UNIT,
            crate::export::number(params.rotation)
        ));
        columns.push(Column::new("drag", "D", "D"));
        columns.push(Column::new("axial_torque", "T", "T"));
    }
    columns.push(Column::new("nodes", "N", "N"));
    r.tables.push(Table {
        key: "sweep",
        title: "L(η) by the full solver".into(),
        columns,
        rows: points
            .iter()
            .map(|p| {
                let mut row = vec![
                    Cell::Value(p.softness),
                    estimate(&p.lift, LADDER),
                    estimate(&p.load_constant, LADDER),
                    estimate(&p.minimum_gap, LADDER),
                ];
                if forces {
                    row.push(estimate(&p.loads.drag, LADDER));
                    row.push(estimate(&p.loads.axial_torque, LADDER));
                }
                row.push(Cell::Count(p.nodes() as u64));
                row
            })
            .collect(),
    });
    match study {
        Some(st) => {
            let m = &st.maximum;
            r.records.push(Record {
                key: "maximum",
                title: "Maximum of the lift".into(),
                fields: vec![
                    (
                        Column::new("eta", "η_max", "\\eta_{\\max}"),
                        estimate(&m.eta, MAXIMUM),
                    ),
                    (
                        Column::new("lift", "L_max", "L_{\\max}"),
                        estimate(&m.lift, MAXIMUM),
                    ),
                    (
                        Column::new("error", "error of η_max", "\\Delta\\eta_{\\max}"),
                        Cell::Value(m.eta.error()),
                    ),
                    (
                        Column::new("curvature", "d²L/dη² at the maximum", "L''"),
                        // Central difference of dL/dη with step 10⁻³η_max (numeric::nonlinear).
                        Cell::Estimate(crate::value::Estimate::estimate(
                            m.curvature,
                            1e-6 * m.curvature.abs(),
                            "central difference of dL/dη, step 10⁻³η_max (error: its relative error, about 10⁻⁶)",
                        )),
                    ),
                ],
            });
            let rows = st
                .maximum
                .levels
                .iter()
                .chain(&st.check.levels)
                .map(|l| {
                    vec![
                        Cell::Count(l.nodes as u64),
                        Cell::Value(l.eta),
                        Cell::Value(l.lift),
                        Cell::Count(l.evaluations as u64),
                    ]
                })
                .collect();
            r.tables.push(Table {
                key: "maximum_convergence",
                title: "Convergence of the maximum (root of dL/dη on each grid)".into(),
                columns: vec![
                    Column::new("nodes", "N", "N"),
                    Column::new("eta", "η_max", "\\eta_{\\max}"),
                    Column::new("lift", "L_max", "L_{\\max}"),
                    Column::new("evaluations", "dL/dη evaluations", "\\text{evals}"),
                ],
                rows,
            });
            let diff = (st.check.eta.value() - m.eta.value()).abs();
            let inside = from <= m.eta.value() && m.eta.value() <= to;
            r.notes.push(format!(
                "the maximum lies {} the swept range [{}, {}] (searched in [{}, {}]).",
                if inside { "inside" } else { "outside" },
                crate::export::number(from),
                crate::export::number(to),
                crate::export::number(st.maximum.bracket.0),
                crate::export::number(st.maximum.bracket.1),
            ));
            r.notes.push(format!(
                "maximum: η_max = {} ± {:.1e}, L_max = {} ± {:.1e}; the finer ladder (N up to {}) \
                 gives η_max = {} (difference {diff:.1e}), so at least {} digits of η_max are \
                 defensible.",
                m.eta.value(),
                m.eta.error(),
                m.lift.value(),
                m.lift.error(),
                st.check.levels.last().map_or(0, |l| l.nodes),
                st.check.eta.value(),
                defensible_digits(m.eta.value(), diff.max(m.eta.error())),
            ));
            r.checks.push(eta_max_check(&estimated(&m.eta, MAXIMUM)));
            r.notes.push(
                "soft slider (paper: η_max = 0.25 at Y = 1000): `asym derive soft-slider --maximum` \
                 locates it by full nonlinear solves."
                    .into(),
            );
        }
        None => r.notes.extend(absent_note(maximum)),
    }
    r
}

/// Why a sweep reports no maximum (`None` when it found one).
fn absent_note(maximum: &Maximum) -> Option<String> {
    Some(match maximum {
        Maximum::SearchFailed(reason) => format!(
            "the samples bracket a maximum, but the optimiser could not locate it: {reason}"
        ),
        Maximum::Absent(MaximumAbsent::OnePoint) => {
            "a single softness: no maximum search (give a range A..B).".into()
        }
        Maximum::Absent(MaximumAbsent::Slopes {
            from,
            to,
            at_from,
            at_to,
        }) => {
            let (from, to) = (crate::export::number(*from), crate::export::number(*to));
            let side = if *at_from > 0.0 && *at_to > 0.0 {
                format!("L(η) rises at both ends, so any maximum lies above η = {to}")
            } else if *at_from < 0.0 && *at_to < 0.0 {
                format!("L(η) falls at both ends, so the maximum lies below η = {from}")
            } else {
                "no maximum is bracketed".to_string()
            };
            format!(
                "no maximum in [{from}, {to}] found: no sampled point is a peak, and \
                 dL/dη = {at_from:.3e} at η = {from}, {at_to:.3e} at η = {to}; {side} \
                 (between samples a peak narrower than the spacing is not excluded)."
            )
        }
        Maximum::Found(_) => return None,
    })
}

/// Significant digits of `value` that an absolute uncertainty `error` leaves intact.
pub fn defensible_digits(value: f64, error: f64) -> usize {
    if error <= 0.0 || value == 0.0 {
        return 16;
    }
    let d = (value.abs() / error).log10().floor();
    d.clamp(0.0, 16.0) as usize
}

/// L(η) with the maximum and the small-η asymptote.
pub fn plot(points: &[RefinedSolution], study: Option<&MaximumStudy>, forces: bool) -> Plot {
    let mut curves = vec![Curve {
        label: "L(η), full solver".into(),
        points: points
            .iter()
            .map(|p| (p.softness, p.lift.value()))
            .collect(),
        style: CurveStyle::Line,
    }];
    let top = points.iter().map(|p| p.lift.value()).fold(0.0, f64::max);
    let l1 = crate::scene::thin_layer_lift1();
    let asymptote: Vec<(f64, f64)> = points
        .iter()
        .map(|p| (p.softness, l1.to_f64() * p.softness))
        .filter(|&(_, l)| l <= 1.2 * top)
        .collect();
    if asymptote.len() >= 2 {
        curves.push(Curve {
            label: format!("{} η (small η)", l1.to_text()),
            points: asymptote,
            style: CurveStyle::Dashed,
        });
    }
    if forces {
        // |D| and T on the lift's axis: all three are O(1) loads in the same scaled units.
        curves.push(Curve {
            label: "−D (drag), full solver".into(),
            points: points
                .iter()
                .map(|p| (p.softness, -p.loads.drag.value()))
                .collect(),
            style: CurveStyle::Line,
        });
        curves.push(Curve {
            label: "T (axial torque), full solver".into(),
            points: points
                .iter()
                .map(|p| (p.softness, p.loads.axial_torque.value()))
                .collect(),
            style: CurveStyle::Line,
        });
    }
    if let Some(st) = study {
        curves.push(Curve {
            label: format!("maximum η = {:.6}", st.maximum.eta.value()),
            points: vec![(st.maximum.eta.value(), st.maximum.lift.value())],
            style: CurveStyle::Markers,
        });
    }
    let x_log = points.len() >= 2 && points[0].softness > 0.0 && {
        let (a, b) = (points[0].softness, points[points.len() - 1].softness);
        b / a > 50.0
    };
    Plot {
        title: if forces {
            "Thin compressible layer: lift, drag and axial torque against softness".into()
        } else {
            "Thin compressible layer: lift against softness".into()
        },
        x_label: "η".into(),
        y_label: if forces { "L, −D, T" } else { "L" }.into(),
        x_log,
        y_log: false,
        curves,
    }
}
