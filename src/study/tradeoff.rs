//! `asym resum thin-layer` (Padé and Domb–Sykes from the exact series) and
//! `asym tradeoff thin-layer` (error and measured cost of each way to get the lift).

use std::time::{Duration, Instant};

use crate::exact::Rational;
use crate::export::plot::{Curve, CurveStyle, Plot};
use crate::export::{Cell, Column, Record, Report, Table};
use crate::numeric::nonlinear::{solve_refined, LiftMaximum, NonlinearError, RefinedParams};
use crate::numeric::pade::{domb_sykes, odd_lift_coefficients, DombSykes, Pade, PadeF64};
use crate::numeric::{solve, Mapping, RigidGap, SolverParams};
use crate::perturb::ThinLayerLift;

/// $\sum_{k \le K} L_k \eta^k$ from the exact $L_k/\pi$.
#[derive(Debug, Clone)]
pub struct TruncatedSeries {
    /// $L_{2j+1}$ as `f64`, $2j+1 \le K$ (the even ones vanish).
    odd: Vec<f64>,
}

impl TruncatedSeries {
    pub fn new(lift_over_pi: &[Rational], orders: usize) -> Self {
        let odd = odd_lift_coefficients(&lift_over_pi[..=orders.min(lift_over_pi.len() - 1)])
            .iter()
            .map(|q| q.to_f64() * std::f64::consts::PI)
            .collect();
        TruncatedSeries { odd }
    }
    /// $\eta \sum_j L_{2j+1} \eta^{2j}$ by Horner's rule in $\eta^2$.
    pub fn lift(&self, eta: f64) -> f64 {
        let w = eta * eta;
        eta * self.odd.iter().rev().fold(0.0, |acc, &c| acc * w + c)
    }
}

fn round_sig(v: f64, digits: i32) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    // Through the decimal string, so that the value prints with exactly these digits.
    format!("{:.*e}", (digits - 1).max(0) as usize, v)
        .parse()
        .unwrap_or(v)
}

/// The Padé part of the resummation study.
pub struct PadeRow {
    pub m: usize,
    /// $[m/m]$ and $[m-1/m]$.
    pub diagonal: PadeF64,
    pub subdiagonal: PadeF64,
}

/// Everything `asym resum thin-layer` reports.
pub struct Resummation {
    pub orders: usize,
    pub domb_sykes: DombSykes,
    pub pade: Vec<PadeRow>,
    /// The full solver's maximum and its lift at η = 1, 2 (the comparison).
    pub solver_maximum: LiftMaximum,
    pub solver_lift: [(f64, f64); 2],
}

/// Highest series order `asym resum` accepts, the lift's: the Padé rows are solved in
/// floating point of growing precision ([`crate::numeric::pade_float`]); the exact
/// elimination they replace grew like $K^7$ (16.5 s at $K = 81$, and $K = 150$ did not finish
/// in two minutes).
pub const MAX_RESUM_ORDER: usize = crate::perturb::MAX_ORDER;

/// The resummation through the lift series: Domb–Sykes, every Padé $[m/m]$ and $[m-1/m]$, and
/// the solver's values to compare with. `progress(done, total)` follows the Padé rows.
pub fn resummation(
    lift_over_pi: &[Rational],
    solver_maximum: LiftMaximum,
    mut progress: impl FnMut(usize, usize),
) -> Result<Resummation, NonlinearError> {
    let orders = lift_over_pi.len() - 1;
    let f = odd_lift_coefficients(lift_over_pi);
    let ds = domb_sykes(&f).ok_or_else(|| NonlinearError::InvalidParameter {
        name: "orders",
        reason: format!("Domb–Sykes needs at least 11 orders, got {orders}"),
    })?;
    // The rows are independent and their cost grows with m (elimination on m × m numbers whose
    // precision grows with m): dealt out over the cores in turn, large and small to each.
    let rows = (f.len() - 1) / 2;
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .clamp(1, rows.max(1));
    let (tick, ticks) = std::sync::mpsc::channel::<()>();
    let f = &f;
    let mut pade: Vec<PadeRow> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|start| {
                let tick = tick.clone();
                s.spawn(move || {
                    (1..=rows)
                        .rev()
                        .skip(start)
                        .step_by(threads)
                        .filter_map(|m| {
                            // Floating point at the precision where two runs agree, the
                            // exact elimination only where none up to 2^16 bits does.
                            let approximant =
                                |l: usize| match crate::numeric::pade_float::pade_f64(f, l, m) {
                                    Ok(Some(p)) => Ok(p),
                                    Ok(None) => Pade::new_f64(f, l, m),
                                    Err(e) => Err(e),
                                };
                            let row = match (approximant(m), approximant(m - 1)) {
                                (Ok(diagonal), Ok(subdiagonal)) => Some(PadeRow {
                                    m,
                                    diagonal,
                                    subdiagonal,
                                }),
                                _ => None,
                            };
                            let _ = tick.send(());
                            row
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        drop(tick);
        let mut done = 0;
        progress(done, rows);
        while ticks.recv().is_ok() {
            done += 1;
            progress(done, rows);
        }
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("a Padé row does not panic"))
            .collect()
    });
    pade.sort_by_key(|r| r.m);
    let params = RefinedParams {
        relative_tolerance: 1e-13,
        ..RefinedParams::default()
    };
    let l1 = solve_refined(1.0, &params)?.lift.value();
    let l2 = solve_refined(2.0, &params)?.lift.value();
    Ok(Resummation {
        orders,
        domb_sykes: ds,
        pade,
        solver_maximum,
        solver_lift: [(1.0, l1), (2.0, l2)],
    })
}

fn rel_err(a: f64, b: f64) -> Cell {
    Cell::Value(round_sig((a / b - 1.0).abs(), 2))
}

/// The report for `asym resum thin-layer --orders K`.
pub fn resum_report(r: &Resummation) -> Report {
    let mut rep = Report::new(
        "thin-layer",
        format!(
            "Thin compressible layer: resummation of the exact lift series through η^{}",
            r.orders
        ),
    );
    rep.command = "resum";
    rep.parameters.push(("orders", serde_json::json!(r.orders)));
    rep.model = {
        use crate::export::{model_line, Statement};
        use crate::notation::{Expr, Symbol};
        let s = Expr::symbol;
        let (eta, w, j) = (
            Symbol::ETA,
            Symbol::fixed("w", "w", "w", "w = eta^2"),
            Symbol::fixed("j", "j", "j", "index"),
        );
        let f = Symbol::fixed("F", "F", "F", "the lift over pi eta, a series in w");
        let f_j = Symbol::fixed("f_j", "f_j", "f_j", "its coefficients, L_(2j+1)/pi");
        let rationals = Symbol::fixed("ℚ", "\\mathbb{Q}", "QQ", "the rational numbers");
        vec![model_line(&[
            Statement::new(
                Symbol::lhs("L(η)", "L(\\eta)"),
                Expr::product([
                    Expr::Pi,
                    s(eta.clone()),
                    Expr::named(f.clone(), [Expr::powi(s(eta), 2)]),
                ]),
            ),
            Statement::new(
                Expr::named(f, [s(w.clone())]),
                Expr::series(s(f_j.clone()) * Expr::powi_symbol(s(w), j.clone()), j),
            ),
            Statement::element_of(s(f_j), s(rationals)),
        ])]
    };
    rep.method = vec![
        "The lift is odd in $\\eta$, so the series is resummed in $w = \\eta^2$. Padé $[l/m]$: \
         $P/Q$ with $Q F - P = O(w^{l+m+1})$ from the exact $f_j$, the linear system solved \
         by Gaussian elimination in binary floating point at the precision where runs at $P$ \
         and $2P$ bits agree to $2^{-60}$ in every coefficient (an estimate; through $K = 61$ \
         the tests find every `f64` coefficient equal to the exact elimination's, correctly \
         rounded)."
            .into(),
        "Domb–Sykes: the ratios $r_j = f_j/f_{j-1} = w_0^{-1}(1 - (1+\\nu)/j + O(j^{-2}))$ are \
         extrapolated to $1/j \\to 0$ (quadratic in $1/j$ through the last three); the error is \
         $J/2$ times the change from the previous three (the extrapolants converge like $J^{-3}$). The radius in $\\eta$ is $\\sqrt{|w_0|}$."
            .into(),
    ];
    let ds = &r.domb_sykes;
    rep.records.push(Record {
        key: "singularity",
        title: "Nearest singularity (Domb–Sykes)".into(),
        fields: vec![
            (
                Column::new("w0", "w₀ = η₀²", "w_0"),
                Cell::Estimate(crate::value::Estimate::estimate(ds.singularity_w, ds.inverse_singularity_error * ds.singularity_w * ds.singularity_w, "Domb–Sykes extrapolation of the ratios (error: change from the previous three)")),
            ),
            (
                Column::new("radius", "radius of convergence in η", "\\rho"),
                Cell::Estimate(crate::value::Estimate::estimate(ds.radius, ds.radius_error, "Domb–Sykes extrapolation of the ratios (error: change from the previous three)")),
            ),
            (
                Column::new("exponent", "exponent ν in (1 − w/w₀)^ν", "\\nu"),
                Cell::Estimate(crate::value::Estimate::estimate(ds.exponent, ds.exponent_error, "Domb–Sykes extrapolation of the ratios (error: change from the previous three)")),
            ),
            (
                Column::new("location", "nearest singularities", "\\eta_0"),
                Cell::Text(if ds.singularity_w < 0.0 {
                    format!("η = ±{:.6} i", ds.radius)
                } else {
                    format!("η = ±{:.6}", ds.radius)
                }),
            ),
        ],
    });
    let (e1, l1) = r.solver_lift[0];
    let (e2, l2) = r.solver_lift[1];
    // No maximum of the approximant in 0.5 ≤ η ≤ 20: a number that does not exist, said so
    // in words for people and as `{"value": null, "reason": …}` in JSON (once "none" as a
    // number's string).
    let none = || Cell::Unavailable("no maximum".into());
    let rows = r
        .pade
        .iter()
        .map(|p| {
            let dmax = p.diagonal.lift_maximum(0.5, 20.0);
            let smax = p.subdiagonal.lift_maximum(0.5, 20.0);
            let pole = p.subdiagonal.poles().first().map_or(f64::NAN, |z| z.re);
            vec![
                Cell::Count(p.m as u64),
                rel_err(p.diagonal.lift(e1), l1),
                rel_err(p.diagonal.lift(e2), l2),
                dmax.map_or_else(none, |(e, _)| Cell::Value(round_sig(e, 8))),
                rel_err(p.subdiagonal.lift(e1), l1),
                rel_err(p.subdiagonal.lift(e2), l2),
                smax.map_or_else(none, |(e, _)| Cell::Value(round_sig(e, 8))),
                smax.map_or_else(none, |(_, l)| Cell::Value(round_sig(l, 8))),
                Cell::Value(round_sig(pole, 8)),
            ]
        })
        .collect();
    rep.tables.push(Table {
        key: "pade",
        title: "Padé approximants against the full solver (relative errors of L)".into(),
        columns: vec![
            Column::new("m", "m", "m"),
            Column::new("diagonal_error_eta1", "[m/m] at η=1", "[m/m]_{\\eta=1}"),
            Column::new("diagonal_error_eta2", "[m/m] at η=2", "[m/m]_{\\eta=2}"),
            Column::new("diagonal_eta_max", "[m/m] η_max", "[m/m]\\ \\eta_{\\max}"),
            Column::new(
                "subdiagonal_error_eta1",
                "[m−1/m] at η=1",
                "[m-1/m]_{\\eta=1}",
            ),
            Column::new(
                "subdiagonal_error_eta2",
                "[m−1/m] at η=2",
                "[m-1/m]_{\\eta=2}",
            ),
            Column::new(
                "subdiagonal_eta_max",
                "[m−1/m] η_max",
                "[m-1/m]\\ \\eta_{\\max}",
            ),
            Column::new(
                "subdiagonal_lift_max",
                "[m−1/m] L_max",
                "[m-1/m]\\ L_{\\max}",
            ),
            Column::new("nearest_pole_w", "nearest pole w", "w_{\\text{pole}}"),
        ],
        rows,
    });
    rep.tables.push(Table {
        key: "domb_sykes",
        title: "Domb–Sykes ratios r_j = f_j / f_(j−1)".into(),
        columns: vec![
            Column::new("j", "j", "j"),
            Column::new("inverse_j", "1/j", "1/j"),
            Column::new("ratio", "r_j", "r_j"),
        ],
        rows: ds
            .ratios
            .iter()
            .map(|&(j, q)| {
                vec![
                    Cell::Count(j as u64),
                    Cell::Value(round_sig(1.0 / j as f64, 6)),
                    Cell::Value(round_sig(q, 10)),
                ]
            })
            .collect(),
    });
    let sm = &r.solver_maximum;
    rep.records.push(Record {
        key: "solver_maximum",
        title: "Maximum by the full solver (for comparison)".into(),
        fields: vec![
            (
                Column::new("eta", "η_max", "\\eta_{\\max}"),
                Cell::Estimate(crate::value::Estimate::estimate(
                    sm.eta.value(),
                    sm.eta.error(),
                    "full solver, root of dL/dη on a ladder of grids (error: refinement estimate)",
                )),
            ),
            (
                Column::new("lift", "L_max", "L_{\\max}"),
                Cell::Estimate(crate::value::Estimate::estimate(
                    sm.lift.value(),
                    sm.lift.error(),
                    "full solver, root of dL/dη on a ladder of grids (error: refinement estimate)",
                )),
            ),
        ],
    });
    if let Some(last) = r.pade.last() {
        let d = last.diagonal.lift_maximum(0.5, 20.0);
        let s = last.subdiagonal.lift_maximum(0.5, 20.0);
        rep.notes.push(format!(
            "diagonal [m/m] makes L ∝ η as η → ∞ while the true lift decays (about η^(−2/5)): \
             {} up to m = {}.",
            match d {
                None => "no diagonal approximant has a maximum on [0.5, 20]".to_string(),
                Some((e, _)) => format!("the [m/m] maximum is at η = {e:.6} for the largest m"),
            },
            last.m
        ));
        if let Some((e, l)) = s {
            let maxima: Vec<f64> = r
                .pade
                .iter()
                .filter_map(|p| p.subdiagonal.lift_maximum(0.5, 20.0).map(|m| m.0))
                .collect();
            let rising = maxima.windows(2).all(|w| w[1] > w[0]) && e < sm.eta.value();
            rep.notes.push(format!(
                "subdiagonal [m−1/m] (L ∝ 1/η at infinity) turns over: at m = {} it predicts \
                 η_max = {e:.6}, L_max = {l:.6} against the solver's {:.10} and {:.10}; {}",
                last.m,
                sm.eta.value(),
                sm.lift.value(),
                if rising {
                    "the prediction rises monotonically with m towards the solver's value, \
                     slowly (the branch cut at w₀ < 0 is what limits Padé)."
                } else {
                    "the predictions are not monotone in m."
                }
            ));
        }
    }
    rep.notes.push(format!(
        "the poles of the approximants lie on the negative w axis, accumulating towards w₀ ≈ {:.6}: \
         a branch cut, as the Domb–Sykes exponent ν ≈ {:.3} (square root: ν = 1/2) says.",
        ds.singularity_w, ds.exponent
    ));
    rep
}

/// One way of getting $L(\eta)$, in order of operation count.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Method {
    OneTerm,
    Series(usize),
    Pade(usize, usize),
    Solve(usize),
    /// The refined solve (grid ladder) to this relative tolerance.
    Refined(f64),
}

/// The methods the trade-off compares, cheapest (by operation count) first.
pub const METHODS: [(Method, &str); 12] = [
    (Method::OneTerm, "one_term"),
    (Method::Series(3), "series_3"),
    (Method::Series(9), "series_9"),
    (Method::Pade(2, 2), "pade_2_2"),
    (Method::Series(21), "series_21"),
    (Method::Pade(5, 5), "pade_5_5"),
    (Method::Series(41), "series_41"),
    (Method::Pade(9, 10), "pade_9_10"),
    (Method::Pade(10, 10), "pade_10_10"),
    (Method::Solve(33), "solve_33"),
    (Method::Solve(65), "solve_65"),
    (Method::Refined(1e-10), "refined_1e-10"),
];

impl Method {
    pub fn label(&self) -> String {
        match self {
            Method::OneTerm => format!("{} η", crate::scene::thin_layer_lift1().to_text()),
            Method::Series(k) => format!("series K={k}"),
            Method::Pade(l, m) => format!("Padé [{l}/{m}]"),
            Method::Solve(n) => format!("solve N={n}"),
            Method::Refined(t) => format!("refined {t:e}"),
        }
    }
    fn latex(&self) -> String {
        match self {
            Method::OneTerm => format!("{}\\,\\eta", crate::scene::thin_layer_lift1().to_latex()),
            Method::Series(k) => format!("K={k}"),
            Method::Pade(l, m) => format!("[{l}/{m}]"),
            Method::Solve(n) => format!("N={n}"),
            Method::Refined(t) => format!("\\text{{refined }}{t:e}"),
        }
    }
}

/// Measured cost: median and half the spread of the runs, in microseconds.
#[derive(Debug, Clone, Copy)]
pub struct Cost {
    pub median_us: f64,
    pub spread_us: f64,
}

fn time_per_call(mut f: impl FnMut() -> f64) -> Cost {
    // Batches long enough to time (>= 0.2 ms), five of them.
    let mut reps = 1usize;
    loop {
        let t = Instant::now();
        for _ in 0..reps {
            std::hint::black_box(f());
        }
        if t.elapsed() >= Duration::from_micros(200) || reps >= 1 << 24 {
            break;
        }
        reps *= 4;
    }
    let mut samples: Vec<f64> = (0..5)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..reps {
                std::hint::black_box(f());
            }
            t.elapsed().as_secs_f64() * 1e6 / reps as f64
        })
        .collect();
    samples.sort_by(f64::total_cmp);
    // Half the interquartile range: a descheduled batch does not swamp the spread.
    Cost {
        median_us: samples[2],
        spread_us: 0.5 * (samples[3] - samples[1]),
    }
}

/// Errors and costs of every method.
pub struct Tradeoff {
    pub etas: Vec<f64>,
    /// The reference lift (refined solve, relative tolerance 1e-13) with its error estimate.
    pub reference: Vec<crate::value::Estimate>,
    /// `errors[i][j]`: relative error of method j at η_i (`None`: the method failed there).
    pub errors: Vec<Vec<Option<f64>>>,
    /// Per method: cost per evaluation (median over η for the solver) and setup cost.
    pub costs: Vec<(Cost, Option<Cost>)>,
    pub series_orders: usize,
}

/// $L(\eta)$ by one method (`None` where it fails).
type Evaluator = Box<dyn Fn(f64) -> Option<f64>>;

/// Evaluate every method at every η (log-spaced), timing each.
/// Errors and costs of every method at `etas`; `progress(done, total)` follows the reference
/// solves, which take most of the time.
pub fn measure(
    etas: &[f64],
    mut progress: impl FnMut(usize, usize),
) -> Result<Tradeoff, NonlinearError> {
    let k_max = 41;
    let t = Instant::now();
    // The lift coefficients alone, by the multimodular engine (no pressure terms needed).
    let series =
        ThinLayerLift::derive(k_max, |_, _| {}).map_err(|e| NonlinearError::InvalidParameter {
            name: "orders",
            reason: e.to_string(),
        })?;
    let derive_us = t.elapsed().as_secs_f64() * 1e6;
    let f = odd_lift_coefficients(&series.lift_over_pi);
    let reference: Vec<crate::value::Estimate> = etas
        .iter()
        .enumerate()
        .map(|(i, &eta)| {
            progress(i, etas.len());
            solve_refined(
                eta,
                &RefinedParams {
                    relative_tolerance: 1e-13,
                    ..RefinedParams::default()
                },
            )
            .map(|s| {
                crate::value::Estimate::estimate(
                    s.lift.value(),
                    s.lift.error(),
                    "refined solve, relative tolerance 1e-13 (error: refinement estimate)",
                )
            })
        })
        .collect::<Result<_, _>>()?;
    let mut errors = vec![vec![None; METHODS.len()]; etas.len()];
    let mut costs = Vec::new();
    for (j, (method, _)) in METHODS.iter().enumerate() {
        let (eval, setup): (Evaluator, Option<Cost>) = match *method {
            Method::OneTerm => {
                let l1 = crate::scene::thin_layer_lift1().to_f64();
                (Box::new(move |eta: f64| Some(l1 * eta)), None)
            }
            Method::Series(k) => {
                let s = TruncatedSeries::new(&series.lift_over_pi, k);
                (
                    Box::new(move |eta| Some(s.lift(eta))),
                    Some(Cost {
                        median_us: derive_us,
                        spread_us: 0.0,
                    }),
                )
            }
            Method::Pade(l, m) => {
                let build = time_per_call(|| {
                    Pade::new(&f, l, m).map_or(f64::NAN, |p| p.numerator.len() as f64)
                });
                let p = Pade::new(&f, l, m)
                    .map_err(|e| NonlinearError::InvalidParameter {
                        name: "pade",
                        reason: e.to_string(),
                    })?
                    .to_f64();
                (
                    Box::new(move |eta| Some(p.lift(eta))),
                    Some(Cost {
                        median_us: derive_us + build.median_us,
                        spread_us: build.spread_us,
                    }),
                )
            }
            Method::Solve(n) => (
                Box::new(move |eta: f64| {
                    let p = SolverParams {
                        nodes: n,
                        max_spectral_tail: f64::INFINITY,
                        mapping: Mapping::for_softness(RigidGap::PARABOLIC, eta),
                        ..SolverParams::default()
                    };
                    solve(eta, &p).ok().map(|s| s.lift)
                }),
                None,
            ),
            Method::Refined(tol) => (
                Box::new(move |eta: f64| {
                    let p = RefinedParams {
                        relative_tolerance: tol,
                        ..RefinedParams::default()
                    };
                    solve_refined(eta, &p).ok().map(|s| s.lift.value())
                }),
                None,
            ),
        };
        let mut times = Vec::new();
        for (i, &eta) in etas.iter().enumerate() {
            let lref = reference[i].value();
            errors[i][j] = eval(eta).map(|l| (l / lref - 1.0).abs());
            if matches!(method, Method::Solve(_) | Method::Refined(_)) {
                times.push(time_per_call(|| eval(eta).unwrap_or(f64::NAN)));
            }
        }
        let cost = if times.is_empty() {
            time_per_call(|| eval(std::hint::black_box(0.5)).unwrap_or(0.0))
        } else {
            times.sort_by(|a, b| a.median_us.total_cmp(&b.median_us));
            let mid = times[times.len() / 2];
            Cost {
                median_us: mid.median_us,
                spread_us: 0.5 * (times[times.len() - 1].median_us - times[0].median_us),
            }
        };
        costs.push((cost, setup));
    }
    Ok(Tradeoff {
        etas: etas.to_vec(),
        reference,
        errors,
        costs,
        series_orders: k_max,
    })
}

/// Errors below this are shown as such: they are at the reference's own accuracy.
const FLOOR: f64 = 1e-13;

fn error_cell(e: Option<f64>) -> Cell {
    match e {
        None => Cell::Unavailable("failed".into()),
        Some(e) if !e.is_finite() => Cell::Unavailable("diverges".into()),
        Some(e) if e < FLOOR => Cell::AtMost(FLOOR),
        Some(e) => Cell::Value(round_sig(e, 2)),
    }
}

/// The report for `asym tradeoff thin-layer`.
pub fn tradeoff_report(t: &Tradeoff) -> Report {
    let mut r = Report::new(
        "thin-layer",
        "Thin compressible layer: accuracy against cost of every way to get L(η)",
    );
    r.command = "tradeoff";
    r.parameters.push(("eta", crate::export::range(&t.etas)));
    r.parameters
        .push(("series_orders", serde_json::json!(t.series_orders)));
    r.model = super::solve::model(RigidGap::PARABOLIC);
    r.method = vec![
        "Reference: the full solver refined to an estimated relative lift error of $10^{-13}$. \
         Methods: the one-term formula $\\tfrac{3\\pi}{8}\\eta$; the exact series truncated at \
         $\\eta^K$ (Horner in $\\eta^2$); Padé approximants $[l/m]$ in $w = \\eta^2$ of $L/\\eta$, \
         built exactly from the same series; the full solver on one grid of $N$ nodes (cold \
         start, continuation where needed, mapped line), and refined on a ladder of grids to an \
         estimated $10^{-10}$."
            .into(),
        "Errors are relative, rounded to two digits; below $10^{-13}$ they are not resolved by \
         the reference. Costs are measured on this machine when the command runs (median of five \
         timed batches, ± half the spread; for the solver, the median over the sampled η): they \
         vary from run to run, the errors do not. Setup is the one-off cost: deriving the exact \
         series (shared by all series and Padé methods) plus, for Padé, building the approximant."
            .into(),
        "The table of cheapest methods takes, for each η and tolerance, the first method in order \
         of operation count (the order of the columns) whose error meets the tolerance."
            .into(),
    ];
    let mut columns = vec![Column::new("eta", "η", "\\eta")];
    columns.extend(
        METHODS
            .iter()
            .map(|(m, key)| Column::new(key, m.label(), m.latex())),
    );
    let rows = t
        .etas
        .iter()
        .zip(&t.errors)
        .map(|(&eta, errs)| {
            let mut row = vec![Cell::Value(round_sig(eta, 6))];
            row.extend(errs.iter().map(|&e| error_cell(e)));
            row
        })
        .collect();
    r.tables.push(Table {
        key: "errors",
        title: "Relative error of L by method".into(),
        columns,
        rows,
    });
    r.tables.push(Table {
        key: "costs",
        title: "Measured cost (microseconds; varies run to run)".into(),
        columns: vec![
            Column::new("method", "method", "\\text{method}"),
            Column::new("cost_us", "per evaluation [µs]", "\\text{per evaluation}"),
            Column::new("setup_us", "setup [µs]", "\\text{setup}"),
        ],
        rows: METHODS
            .iter()
            .zip(&t.costs)
            .map(|((m, _), (c, s))| {
                vec![
                    Cell::Text(m.label()),
                    Cell::Estimate(crate::value::Estimate::estimate(c.median_us, c.spread_us.max(1e-3 * c.median_us), "median of five timed batches (error: half the interquartile range, at least 0.1 %)")),
                    match s {
                        Some(s) => Cell::Estimate(crate::value::Estimate::estimate(s.median_us, s.spread_us.max(1e-3 * s.median_us), "median of five timed batches (error: half the interquartile range, at least 0.1 %)")),
                        None => Cell::Absent,
                    },
                ]
            })
            .collect(),
    });
    let tolerances: [(f64, &str); 3] =
        [(1e-3, "tol_1e-3"), (1e-6, "tol_1e-6"), (1e-10, "tol_1e-10")];
    let mut cols = vec![Column::new("eta", "η", "\\eta")];
    cols.extend(tolerances.iter().map(|(tol, key)| {
        Column::new(
            key,
            format!("tolerance {tol:e}"),
            format!("10^{{{}}}", tol.log10().round()),
        )
    }));
    r.tables.push(Table {
        key: "cheapest",
        title: "Cheapest method meeting a relative tolerance".into(),
        columns: cols,
        rows: t
            .etas
            .iter()
            .zip(&t.errors)
            .map(|(&eta, errs)| {
                let mut row = vec![Cell::Value(round_sig(eta, 6))];
                for (tol, _) in tolerances {
                    let pick = METHODS
                        .iter()
                        .zip(errs)
                        .find(|(_, e)| e.is_some_and(|e| e <= tol))
                        .map_or("none".to_string(), |((m, _), _)| m.label());
                    row.push(Cell::Text(pick));
                }
                row
            })
            .collect(),
    });
    let radius = 0.2991;
    r.notes.push(format!(
        "the series converges only for |η| < {radius} (branch points at ±{radius} i): beyond it \
         more terms make it worse; Padé extends the reach to η ≈ 1-2 at moderate accuracy; above \
         that only the full solver is accurate."
    ));
    r
}

/// Error against η, one curve per method (log-log).
pub fn tradeoff_plot(t: &Tradeoff) -> Plot {
    let curves = METHODS
        .iter()
        .enumerate()
        .map(|(j, (m, _))| Curve {
            label: m.label(),
            points: t
                .etas
                .iter()
                .zip(&t.errors)
                // Errors above 10 (a method that has diverged) would only stretch the axis.
                .filter_map(|(&eta, errs)| {
                    errs[j].filter(|e| *e <= 10.0).map(|e| (eta, e.max(1e-16)))
                })
                .collect(),
            style: if matches!(m, Method::Solve(_) | Method::Refined(_)) {
                CurveStyle::Markers
            } else if matches!(m, Method::Pade(..)) {
                CurveStyle::Dashed
            } else {
                CurveStyle::Line
            },
        })
        .collect();
    Plot {
        title: "Relative error of the lift by method".into(),
        x_label: "η".into(),
        y_label: "relative error".into(),
        x_log: true,
        y_log: true,
        curves,
    }
}

/// The ways to get the drag and the axial torque compared by `asym tradeoff thin-layer
/// --forces`: the exact series truncated at $\eta^K$ and the full solver on one grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LoadMethod {
    Series(usize),
    Solve(usize),
}

impl LoadMethod {
    pub fn label(&self) -> String {
        match self {
            LoadMethod::Series(k) => format!("series K={k}"),
            LoadMethod::Solve(n) => format!("solve N={n}"),
        }
    }
}

/// The methods of [`measure_forces`], cheapest first.
pub const LOAD_METHODS: [LoadMethod; 5] = [
    LoadMethod::Series(2),
    LoadMethod::Series(6),
    LoadMethod::Series(20),
    LoadMethod::Solve(33),
    LoadMethod::Solve(65),
];

/// The JSON keys of the drag and torque columns of each [`LOAD_METHODS`] entry.
const LOAD_KEYS: [(&str, &str); 5] = [
    ("drag_series_2", "torque_series_2"),
    ("drag_series_6", "torque_series_6"),
    ("drag_series_20", "torque_series_20"),
    ("drag_solve_33", "torque_solve_33"),
    ("drag_solve_65", "torque_solve_65"),
];

/// Relative errors of the drag and the axial torque (at rest, ω = 0) by method.
pub struct ForcesTradeoff {
    pub etas: Vec<f64>,
    /// The refined solve's drag and torque (relative lift tolerance $10^{-13}$).
    pub reference: Vec<(crate::value::Estimate, crate::value::Estimate)>,
    /// `errors[i][j]`: (drag, torque) relative errors of method j at η_i (`None`: failed).
    pub errors: Vec<Vec<Option<(f64, f64)>>>,
}

/// The drag and torque by every [`LOAD_METHODS`] entry at `etas`, against refined solves; the
/// series from the exact moments of the recursion (`perturb::recursion`, `forces`).
pub fn measure_forces(
    etas: &[f64],
    mut progress: impl FnMut(usize, usize),
) -> Result<ForcesTradeoff, NonlinearError> {
    use crate::forces::{LoadMoments, Rotation};
    use crate::perturb::recursion::{derive_with, Questions};
    let k_max = 20;
    let bad = |e: String| NonlinearError::InvalidParameter {
        name: "orders",
        reason: e,
    };
    let s = derive_with(
        &crate::contact::Cylinder,
        &crate::response::Winkler,
        k_max,
        Questions { loads: true },
        |_| {},
    )
    .map_err(|e| bad(e.to_string()))?;
    let loads = s
        .loads
        .ok_or_else(|| bad("the recursion returned no loads".into()))?;
    let moments = LoadMoments::new(loads.form, loads.inverse_gap, loads.asymmetry)
        .map_err(|e| bad(e.to_string()))?;
    let rest = Rotation::none();
    let pi = std::f64::consts::PI;
    let to_f64 = |v: Vec<Rational>| -> Vec<f64> { v.iter().map(|q| q.to_f64() * pi).collect() };
    let (drag, torque) = (
        to_f64(moments.drag(&rest)),
        to_f64(moments.axial_torque(&rest)),
    );
    let sum = |c: &[f64], k: usize, eta: f64| -> f64 {
        c[..=k].iter().rev().fold(0.0, |acc, &v| acc * eta + v)
    };
    let mut reference = Vec::with_capacity(etas.len());
    let mut errors = Vec::with_capacity(etas.len());
    for (i, &eta) in etas.iter().enumerate() {
        progress(i, etas.len());
        let r = solve_refined(
            eta,
            &RefinedParams {
                relative_tolerance: 1e-13,
                ..RefinedParams::default()
            },
        )?;
        let (dref, tref) = (r.loads.drag.value(), r.loads.axial_torque.value());
        let rel = |d: f64, t: f64| ((d / dref - 1.0).abs(), (t / tref - 1.0).abs());
        let row = LOAD_METHODS
            .iter()
            .map(|m| match *m {
                LoadMethod::Series(k) => Some(rel(sum(&drag, k, eta), sum(&torque, k, eta))),
                LoadMethod::Solve(n) => {
                    let p = SolverParams {
                        nodes: n,
                        max_spectral_tail: f64::INFINITY,
                        mapping: Mapping::for_softness(RigidGap::PARABOLIC, eta),
                        ..SolverParams::default()
                    };
                    solve(eta, &p)
                        .ok()
                        .map(|s| rel(s.loads.drag, s.loads.axial_torque))
                }
            })
            .collect();
        errors.push(row);
        reference.push((r.loads.drag, r.loads.axial_torque));
    }
    Ok(ForcesTradeoff {
        etas: etas.to_vec(),
        reference,
        errors,
    })
}

/// The forces part of the trade-off report: one table of relative errors of D and T by method.
pub fn add_forces(r: &mut Report, f: &ForcesTradeoff) {
    r.method.push(
        "Forces (`--forces`): the drag $D$ and the axial torque $T$ of the non-rotating body \
         (units of $\\mu V\\sqrt{2R/h_0}$ and $\\mu V R\\sqrt{2R/h_0}$ per unit length) by the exact \
         series truncated at $\\eta^K$ (coefficients from the recursion's load moments) and by \
         the full solver on one grid, against the refined solve."
            .into(),
    );
    let mut columns = vec![Column::new("eta", "η", "\\eta")];
    for (m, (drag, torque)) in LOAD_METHODS.iter().zip(LOAD_KEYS) {
        columns.push(Column::new(
            drag,
            format!("D, {}", m.label()),
            format!("D\\ {}", m.label()),
        ));
        columns.push(Column::new(
            torque,
            format!("T, {}", m.label()),
            format!("T\\ {}", m.label()),
        ));
    }
    let rows = f
        .etas
        .iter()
        .zip(&f.errors)
        .map(|(&eta, errs)| {
            let mut row = vec![Cell::Value(round_sig(eta, 6))];
            for e in errs {
                row.push(error_cell(e.map(|p| p.0)));
                row.push(error_cell(e.map(|p| p.1)));
            }
            row
        })
        .collect();
    r.tables.push(Table {
        key: "force_errors",
        title: "Relative error of the drag D and the axial torque T by method (ω = 0)".into(),
        columns,
        rows,
    });
}

/// The forces' curves for the trade-off plot: relative error of D (lines) and T (dashed).
pub fn forces_curves(f: &ForcesTradeoff) -> Vec<Curve> {
    let mut curves = Vec::new();
    for (j, m) in LOAD_METHODS.iter().enumerate() {
        for (what, style, pick) in [
            ("D", CurveStyle::Line, 0usize),
            ("T", CurveStyle::Dashed, 1usize),
        ] {
            curves.push(Curve {
                label: format!("{what}: {}", m.label()),
                points: f
                    .etas
                    .iter()
                    .zip(&f.errors)
                    .filter_map(|(&eta, errs)| {
                        errs[j]
                            .map(|e| if pick == 0 { e.0 } else { e.1 })
                            .filter(|e| *e <= 10.0)
                            .map(|e| (eta, e.max(1e-16)))
                    })
                    .collect(),
                style,
            });
        }
    }
    curves
}
