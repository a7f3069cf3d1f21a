//! The thin poroelastic layer (paper §7): $C_p(\gamma)$, its limits, the lift with $(1-\alpha)$.

use crate::exact::{PiMultiple, Rational};
use crate::export::plot::{Curve, CurveStyle, Plot};
use crate::export::{
    model_line, Cell, Column, Fact, Quantity, Record, Report, Series, Statement, Table,
};
use crate::notation::{Expr, Function, Symbol as Name};
use crate::response::poroelastic::{fast_limit, slow_limit};
use crate::response::PoroelasticLayer;
use crate::study::dimensional::{Monomial, Symbol};
use crate::value::{Check, Claim, Estimate};
use std::f64::consts::PI;

/// $C_p(\gamma)$: a proved bound from the small-β expansion, an estimate from the quadrature.
fn coefficient(gamma: f64) -> Estimate {
    of_layer(&PoroelasticLayer::new(gamma, 0.0).expect("γ validated at the edge"))
}

fn of_layer(layer: &PoroelasticLayer) -> Estimate {
    // Proved (kind bound) below the small-β threshold, an estimate from the quadrature above.
    layer.lift_coefficient()
}

/// The paper's two limits (§7) and its dimensional lift (Table 1), checked. The limits are
/// reached from $C_p$ at one $\gamma$ through proved one-sided bounds: $C_p$ increases with
/// $\gamma$, $C_p(\gamma) - C_p(0) \le \beta^2/\pi$ and $C_p(\infty) - C_p(\gamma) \le 360/(\pi^5\gamma^2)$
/// (from $k^6/(\beta^2+k^2) \le k^4$ and $\le k^6/\beta^2$).
fn paper_checks() -> Vec<Check> {
    let widened = |c: Estimate, shift: f64, what: &str| {
        Estimate::new(
            c.value() + shift / 2.0,
            c.error() + shift.abs() / 2.0,
            c.kind(),
            format!("{}; {what}", c.method()),
        )
    };
    let g_small = 1e-6;
    let beta = g_small * PI * PI / 4.0;
    let fast = widened(
        coefficient(g_small),
        -beta * beta / PI,
        "C_p(0) from C_p(10⁻⁶) − β²/π ≤ C_p(0) ≤ C_p(10⁻⁶)",
    );
    let g_big = 1e4;
    let slow = widened(
        coefficient(g_big),
        360.0 / (PI.powi(5) * g_big * g_big),
        "C_p(∞) from C_p(10⁴) ≤ C_p(∞) ≤ C_p(10⁴) + 360/(π⁵γ²)",
    );
    let m = lift_scale();
    // The paper's row: C_p(γ)(1 − α) μ²V²H_l R^{3/2}/((2G + λ) h₀^{7/2}), prefactor 1.
    let paper_row = Monomial::layer_lift(Rational::one(), 0, 0);
    let dimensional = Check::against(
        Claim::exact(
            "§7, Table 1",
            format!("L = C_p(γ)(1 − α) {}", paper_row.symbols_text()),
            paper_row.at_primes(),
        ),
        m.at_primes_estimate(),
    );
    let ratio = m.at_primes() / paper_row.at_primes();
    let dimensional = if (ratio - 2.0 * std::f64::consts::SQRT_2).abs() < 1e-12 {
        dimensional.explained_as_slip(format!("{}; ours is larger by exactly 2√2 = p₀l_cη/(μ²V²H_l R^(3/2)/((2G + λ) h₀^(7/2))), the factor the paper's own thin-layer row carries ((3π/8)·2√2 = 3√2π/4)", super::AT_PRIMES))
    } else {
        dimensional.with_evidence(super::AT_PRIMES)
    };
    vec![
        Check::against(
            Claim::exact(
                "§7",
                "γ → 0: η → (1 − 8/π²)(1 − α)η, i.e. C_p(0) = (3π/8)(1 − 8/π²)",
                3.0 * PI / 8.0 * (1.0 - 8.0 / (PI * PI)),
            ),
            fast,
        ),
        Check::against(
            Claim::exact(
                "§7",
                "γ → ∞: η → (1 − α)η, i.e. C_p(∞) = 3π/8 (the thin layer)",
                3.0 * PI / 8.0,
            ),
            slow,
        ),
        dimensional,
        trend_check(),
    ]
}

/// §7: "increasing γ increases the gap thickness and lowers the pressure without increasing
/// the asymmetry, thus decreasing the lift", as the sign of the change of $C_p$ over a decade
/// ladder of γ: +1 when every step rises beyond both errors, −1 when every step falls, else 0.
fn trend_check() -> Check {
    let gammas = [1e-2, 1e-1, 1.0, 1e1, 1e2];
    let values: Vec<Estimate> = gammas.iter().map(|&g| coefficient(g)).collect();
    let step = |w: &[Estimate]| {
        let d = w[1].value() - w[0].value();
        if d.abs() <= w[0].error() + w[1].error() {
            0.0
        } else {
            d.signum()
        }
    };
    let steps: Vec<f64> = values.windows(2).map(step).collect();
    let sign = if steps.iter().all(|&s| s == steps[0]) {
        steps[0]
    } else {
        0.0
    };
    let listed: Vec<String> = gammas
        .iter()
        .zip(&values)
        .map(|(g, c)| format!("C_p({}) = {:.6}", crate::export::number(*g), c.value()))
        .collect();
    Check::against(
        Claim::exact(
            "§7",
            "increasing γ … thus decreasing the lift: the sign of dC_p/dγ, −1",
            -1.0,
        ),
        Estimate::estimate(
            sign,
            0.0,
            "the sign of the steps of C_p over γ = 10⁻², 10⁻¹, 1, 10, 10² (a step counts when it exceeds both values' errors)",
        ),
    )
    .with_evidence(format!(
        "{}: C_p rises with γ, from (3π/8)(1 − 8/π²) at γ → 0 (as C_p(0) + π³γ²/16) to 3π/8 at γ → ∞; the γ-term 2γ/(1 + x²) of the paper's gap is even in x and adds nothing to the lift at O(γ)",
        listed.join(", ")
    ))
}

/// Small-γ law $C_p(0) + \pi^3\gamma^2/16$ and large-γ law $3\pi/8 - 360/(\pi^5\gamma^2)$.
fn small(g: f64) -> f64 {
    fast_limit() + PI.powi(3) * g * g / 16.0
}
fn large(g: f64) -> f64 {
    slow_limit() - 360.0 / (PI.powi(5) * g * g)
}

fn model() -> Vec<(String, String)> {
    use super::model::{self as m, sym};
    let x = || sym(Name::X);
    let alpha = || sym(Name::ALPHA);
    let p_prime = Name::fixed("p′", "p'", "p_prime", "pressure gradient");
    let memory = Expr::call(
        Function::Exp,
        -Expr::product([
            Expr::ratio(1, 4),
            sym(Name::GAMMA),
            Expr::powi(Expr::Pi, 2),
            sym(m::X_PRIME) - x(),
        ]),
    ) * Expr::named(p_prime, [sym(m::X_PRIME)]);
    let deformation = (Expr::one() - alpha())
        * (sym(m::P)
            + Expr::product([
                Expr::int(8),
                Expr::powi(Expr::Pi, -2),
                Expr::integral(memory, m::X_PRIME, x(), Expr::Infinity),
            ]));
    let cp = Name::fixed(
        "C_p(γ)",
        "C_p(\\gamma)",
        "C_p",
        "first-order lift coefficient",
    );
    let eta = || sym(Name::ETA);
    vec![
        model_line(&[m::gap(m::rigid_gap(Expr::one()), deformation)]),
        model_line(&[
            m::reynolds(),
            m::far_field(),
            Statement::new(
                Name::lhs("L", "L"),
                Expr::product([Expr::one() - alpha(), sym(cp), eta()])
                    + Expr::order(Expr::powi(eta(), 2)),
            ),
        ]),
    ]
}

fn method() -> Vec<String> {
    vec![
        "The first-order lift of any linear response is $L_1 = \\frac\\pi2\\int_0^\\infty k^4e^{-2k}\\hat K(k)\\,dk$ (adjoint weight $W = 12x(1-x^2)/(1+x^2)^4$ and Parseval). The memory integral maps $e^{ikx}$ to $\\frac{ik}{\\beta - ik}e^{ikx}$, $\\beta = \\gamma\\pi^2/4$; its odd (causal) part does not lift at first order, and the even part of the symbol is $1 - \\frac{8}{\\pi^2}\\frac{k^2}{\\beta^2+k^2}$.".into(),
        "Hence $C_p(\\gamma) = \\frac{3\\pi}{8} - \\frac4\\pi\\int_0^\\infty\\frac{k^6e^{-2k}}{\\beta^2+k^2}dk$, integrated by composite Gauss–Legendre on panels doubling from $\\beta/4$ (the poles at $k = \\pm i\\beta$); the error is estimated by the 40- against 20-point change plus a bound on the tail. Below $\\beta = 10^{-4}$ (where $\\beta^2 + k^2$ would underflow near $\\beta = 10^{-160}$) it is the expansion $C_p = \\frac{3\\pi}{8} - \\frac3\\pi + \\frac{\\beta^2}{\\pi} - \\frac{2\\beta^4}{\\pi} + \\theta\\,2\\beta^5$, $0 < \\theta < 1$, from $\\frac{k^6}{\\beta^2+k^2} = k^4 - \\beta^2k^2 + \\beta^4 - \\frac{\\beta^6}{\\beta^2+k^2}$ and $\\int_0^\\infty \\frac{e^{-2k}}{\\beta^2+k^2}dk < \\frac{\\pi}{2\\beta}$: a proved bound. The integrand decreases in $\\beta$, so $C_p$ increases strictly with $\\gamma$.".into(),
        "Limits: $\\gamma \\to 0$ gives $\\frac{3\\pi}{8}(1 - \\frac{8}{\\pi^2}) = \\frac{3\\pi}{8} - \\frac3\\pi$, and $\\frac4\\pi\\beta^2\\int_0^\\infty\\frac{k^4e^{-2k}}{\\beta^2+k^2}dk \\to \\beta^2/\\pi$ gives the correction $+\\frac{\\pi^3}{16}\\gamma^2$; $\\gamma \\to \\infty$ gives $\\frac{3\\pi}{8}$ with $-\\frac4\\pi\\cdot\\frac{6!}{2^7}\\beta^{-2} = -\\frac{360}{\\pi^5\\gamma^2}$.".into(),
    ]
}

fn lift_scale() -> Monomial {
    // p₀ l_c η = 2μVR/h₀ · √2 μV H_l R^{1/2}/((2G+λ) h₀^{5/2}) (eqs. 2.7, 7.32).
    let r = |n: i64, d: i64| Rational::ratio(n, d);
    Monomial::new(
        Rational::from(2),
        0,
        1,
        &[
            (Symbol::Viscosity, Rational::from(2)),
            (Symbol::Speed, Rational::from(2)),
            (Symbol::LayerThickness, Rational::one()),
            (Symbol::Radius, r(3, 2)),
            (Symbol::Gap, r(-7, 2)),
            (Symbol::LayerModulus, Rational::from(-1)),
        ],
    )
}

fn facts(alpha: f64, solid: f64) -> Vec<Fact> {
    // The slow-motion limit is the thin layer's L₁, from the exact engine.
    let fast = super::thin_layer_lift1();
    let m = lift_scale();
    let g_small = 1e-4;
    let g_big = 1e4;
    let (cs, cb) = (coefficient(g_small), coefficient(g_big));
    let gamma = || Expr::symbol(Name::GAMMA);
    let cp = || {
        Expr::symbol(Name::new(
            "C_p(γ)",
            "C_p(\\gamma)",
            "C_p",
            "first-order lift coefficient C_p(gamma) of the poroelastic layer, numeric (see lift)",
        ))
    };
    let lhs = || Name::lhs("C_p(γ)", "C_p(\\gamma)");
    // β = γπ²/4 written out, so that no intermediate name is left free.
    let beta = || Expr::product([Expr::ratio(1, 4), Expr::powi(Expr::Pi, 2), gamma()]);
    let z = || Expr::int(2) * beta();
    let f = Expr::call(Function::Ci, z()) * Expr::call(Function::Sin, z())
        - (Expr::call(Function::Si, z()) - Expr::quotient(Expr::Pi, Expr::int(2)))
            * Expr::call(Function::Cos, z());
    let bracket = Expr::ratio(3, 4) - Expr::ratio(1, 4) * Expr::powi(beta(), 2)
        + Expr::ratio(1, 2) * Expr::powi(beta(), 4)
        - Expr::powi(beta(), 5) * f;
    let closed = fast.to_expr() - Expr::product([Expr::int(4), Expr::powi(Expr::Pi, -1), bracket]);
    vec![
        Fact::new(
            "fast_limit",
            "Fast motion, γ → 0 (fluid has no time to flow)",
            Statement::new(
                lhs(),
                fast.to_expr() - Expr::int(3) / Expr::Pi
                    + Expr::product([Expr::ratio(1, 16), Expr::powi(Expr::Pi, 3), Expr::powi(gamma(), 2)])
                    + Expr::order(Expr::powi(gamma(), 4)),
            ),
        )
        .with_remark(format!("= (3π/8)(1 − 8/π²) + … at γ = 0; C_p(10⁻⁴) = {:.12} against {} − 3/π = {:.12}", cs.value(), fast.to_text(), fast_limit())),
        Fact::new(
            "slow_limit",
            "Slow motion, γ → ∞ (fluid in equilibrium: Winkler)",
            Statement::new(
                lhs(),
                fast.to_expr()
                    - Expr::product([Expr::int(360), Expr::powi(Expr::Pi, -5), Expr::powi(gamma(), -2)])
                    + Expr::order(Expr::powi(gamma(), -4)),
            ),
        )
        .with_remark(format!("C_p(10⁴) = {:.12} against {} = {:.12}", cb.value(), fast.to_text(), slow_limit())),
        Fact::new(
            "closed_form",
            "Closed form (sine and cosine integrals)",
            Statement::new(lhs(), closed),
        )
        .with_remark("with β = γπ²/4 and f(z) = Ci(z) sin z − (Si(z) − π/2) cos z = ∫₀^∞ e^(−zt)/(1 + t²) dt at z = 2β, this is 3π/8 − (4/π)[3/4 − β²/4 + β⁴/2 − β⁵ f(2β)]: from k⁶ = (k² + β²)(k⁴ − β²k² + β⁴) − β⁶ and ∫₀^∞ e^(−2k)/(β² + k²) dk = f(2β)/β; exact, but it cancels catastrophically for large β, so the values above come from the wavenumber quadrature (the tests check the two against each other)"),
        Fact::new(
            "dimensional_lift",
            "Dimensional lift per unit length, leading order",
            Statement::new(
                Name::lhs("L", "L"),
                Expr::product([Expr::one() - Expr::symbol(Name::ALPHA), cp(), m.to_expr()]),
            ),
        )
        .with_remark(format!("with α = {}: L = {} C_p(γ) · {}; for a body spinning at Ω (rolling sense) V stands for V + ΩR, the sum of the surface speeds (the paper's V − ωR is a slip: derivations/forces.md)", alpha_text(alpha, solid), solid_text(solid), m.to_text())),
    ]
}

/// α for a reader: near 1 as `1 − (1 − α)`, since the nearest `f64` to α = 1 − 10⁻¹⁷ is 1.
fn alpha_text(alpha: f64, solid: f64) -> String {
    if solid < 1e-3 {
        format!("1 − {}", crate::export::number(solid))
    } else {
        crate::export::number(alpha)
    }
}

/// 1 − α to six decimals, or compactly where six decimals would hide it.
fn solid_text(solid: f64) -> String {
    if solid >= 1e-3 {
        format!("{solid:.6}")
    } else {
        crate::export::number(solid)
    }
}

/// The parameters α (and 1 − α where `1.0 - alpha` would not reproduce it).
fn alpha_parameters(alpha: f64, solid: f64) -> Vec<(&'static str, serde_json::Value)> {
    let mut p = vec![("alpha", serde_json::json!(alpha))];
    if solid != 1.0 - alpha {
        p.push(("one_minus_alpha", serde_json::json!(solid)));
    }
    p
}

fn notes() -> Vec<String> {
    let (a, b) = (coefficient(0.1), coefficient(10.0));
    vec![
        format!("the paper (§7) says that increasing γ increases the gap thickness and lowers the pressure without increasing the asymmetry, \"thus decreasing the lift\". At first order in η the lift INCREASES with γ, strictly and monotonically, from (3π/8)(1 − 8/π²) = {:.6} to 3π/8 = {:.6} (e.g. C_p(0.1) = {:.6}, C_p(10) = {:.6}): the O(γ) gap term 2γ/(1+x²) is even in x and lifts nothing at first order; the change starts at O(γ²) and is positive", fast_limit(), slow_limit(), a.value(), b.value()),
        "C_p is defined here by L = (1 − α) C_p(γ) η, so that it does not depend on α and tends to the thin-layer L₁ = 3π/8; the paper writes both L = C_p η and a dimensional lift with a separate (1 − α)".into(),
    ]
}

/// The report for `asym derive poroelastic --gamma G --alpha A`, with `solid` $= 1 - \alpha$
/// rounded from the exact α.
pub fn report(gamma: f64, alpha: f64, solid: f64) -> Report {
    let layer =
        PoroelasticLayer::from_fractions(gamma, alpha, solid).expect("validated at the edge");
    let c = of_layer(&layer);
    let l = layer.lift();
    let fast = super::thin_layer_lift1();
    let mut r = Report::new(
        "poroelastic",
        "Thin poroelastic layer: h = 1 + x² + η(1 − α) K_γ[p]",
    );
    r.parameters = vec![("gamma", serde_json::json!(gamma))];
    r.parameters.extend(alpha_parameters(alpha, solid));
    r.model = model();
    r.method = method();
    r.series = vec![Series::lift(
        "L = \\int p\\,dx = (1-\\alpha)\\,C_p(\\gamma)\\,\\eta + O(\\eta^2)",
        vec![
            Quantity::Number(PiMultiple::rational(Rational::zero())),
            Quantity::Estimate(l),
        ],
    )];
    r.facts = facts(alpha, solid);
    r.checks = paper_checks();
    r.records = vec![Record {
        key: "lift_coefficient",
        title: format!(
            "C_p(γ) at γ = {}, and its limits",
            crate::export::number(gamma)
        ),
        fields: vec![
            (
                // Proved for the small-β expansion, estimated for the quadrature: the kind
                // travels with the estimate.
                Column::new("C_p", "C_p(γ)", "C_p(\\gamma)"),
                Cell::Estimate(c),
            ),
            (
                Column::new(
                    "fast",
                    "(3π/8)(1 − 8/π²)",
                    "\\tfrac{3\\pi}{8}(1-\\tfrac{8}{\\pi^2})",
                ),
                Cell::Value(fast_limit()),
            ),
            (
                Column::new("slow", fast.to_text(), fast.to_latex()),
                Cell::Value(slow_limit()),
            ),
        ],
    }];
    r.notes = notes();
    r
}

/// An asymptote's value where its correction is below half the limit it corrects, else "—".
fn asymptote(correction: f64, value: f64, limit: f64) -> Cell {
    if correction.abs() < 0.5 * limit {
        Cell::Value(value)
    } else {
        Cell::Absent
    }
}

/// The report for a sweep `--gamma A..B --points N`, and its plot.
pub fn sweep(points: &[f64], alpha: f64, solid: f64) -> (Report, Plot) {
    let mut r = Report::new(
        "poroelastic",
        "Thin poroelastic layer: C_p(γ) over a range of γ",
    );
    r.parameters = vec![("gamma", crate::export::range(points))];
    r.parameters.extend(alpha_parameters(alpha, solid));
    r.model = model();
    r.method = method();
    r.facts = facts(alpha, solid);
    r.checks = paper_checks();
    let values: Vec<Estimate> = points.iter().map(|&g| coefficient(g)).collect();
    r.tables = vec![Table {
        key: "sweep",
        title: "C_p(γ), the lift (1 − α) C_p, and the asymptotes".into(),
        columns: vec![
            Column::new("gamma", "γ", "\\gamma"),
            Column::new("C_p", "C_p(γ)", "C_p(\\gamma)"),
            Column::new("lift", "(1−α)C_p", "(1-\\alpha)C_p"),
            Column::new("small", "C_p(0)+π³γ²/16", "C_p(0)+\\pi^3\\gamma^2/16"),
            Column::new(
                "large",
                "3π/8−360/(π⁵γ²)",
                "\\tfrac{3\\pi}{8}-\\tfrac{360}{\\pi^5\\gamma^2}",
            ),
        ],
        rows: points
            .iter()
            .zip(&values)
            .map(|(&g, c)| {
                vec![
                    Cell::Value(g),
                    Cell::Estimate(c.clone()),
                    // The product rounds unless 1 − α = 1.
                    Cell::Estimate(if solid == 1.0 {
                        c.clone()
                    } else {
                        c.scaled(solid)
                    }),
                    asymptote(small(g) - fast_limit(), small(g), fast_limit()),
                    asymptote(slow_limit() - large(g), large(g), slow_limit()),
                ]
            })
            .collect(),
    }];
    r.notes = notes();
    r.notes.push(
        "an asymptote is shown (—) only where its correction is below half the limit it corrects"
            .into(),
    );
    let within = |v: f64| v > 0.0 && v < 2.0 * slow_limit();
    let plot = Plot {
        title: "Poroelastic layer: first-order lift coefficient C_p(γ)".into(),
        x_label: "γ (translational / poroelastic time)".into(),
        y_label: "C_p".into(),
        x_log: true,
        y_log: false,
        curves: vec![
            Curve {
                label: "C_p(γ)".into(),
                points: points
                    .iter()
                    .zip(&values)
                    .map(|(&g, c)| (g, c.value()))
                    .collect(),
                style: CurveStyle::Line,
            },
            Curve {
                label: "γ → 0: 3π/8 − 3/π + π³γ²/16".into(),
                points: points
                    .iter()
                    .filter(|&&g| within(small(g)) && g < 1.0)
                    .map(|&g| (g, small(g)))
                    .collect(),
                style: CurveStyle::Dashed,
            },
            Curve {
                label: "γ → ∞: 3π/8 − 360/(π⁵γ²)".into(),
                points: points
                    .iter()
                    .filter(|&&g| within(large(g)) && g > 0.3)
                    .map(|&g| (g, large(g)))
                    .collect(),
                style: CurveStyle::Dashed,
            },
            Curve {
                label: "γ = 0 limit 3π/8 − 3/π".into(),
                points: vec![
                    (points[0], fast_limit()),
                    (points[points.len() - 1], fast_limit()),
                ],
                style: CurveStyle::Dashed,
            },
            Curve {
                label: "γ = ∞ limit 3π/8".into(),
                points: vec![
                    (points[0], slow_limit()),
                    (points[points.len() - 1], slow_limit()),
                ],
                style: CurveStyle::Dashed,
            },
        ],
    };
    (r, plot)
}

/// Adds the `--forces` series to [`report`]: the moments at first order from the odd (causal)
/// part of the symbol ([`PoroelasticLayer::first_order_loads`]), with the factor $1 - \alpha$.
pub fn add_forces(
    r: &mut Report,
    gamma: f64,
    alpha: f64,
    solid: f64,
    request: &crate::scene::material::ForcesRequest,
) -> Result<(), crate::forces::ForcesError> {
    use crate::scene::material::{force_series, forces_note, with_rigid};
    let layer =
        PoroelasticLayer::from_fractions(gamma, alpha, solid).expect("validated at the edge");
    let m = with_rigid(&[layer.first_order_loads().order()]);
    r.series.extend(force_series(&m, request, "\\eta")?);
    r.notes.push(forces_note(&m));
    Ok(())
}

/// Adds the `--forces` table to [`sweep`] over `points` of γ.
pub fn add_sweep_forces(
    r: &mut Report,
    points: &[f64],
    alpha: f64,
    solid: f64,
    request: &crate::scene::material::ForcesRequest,
) -> Result<(), crate::forces::ForcesError> {
    use crate::scene::material::{push_force_table, with_rigid};
    let moments: Vec<_> = points
        .iter()
        .map(|&g| {
            let layer =
                PoroelasticLayer::from_fractions(g, alpha, solid).expect("validated at the edge");
            with_rigid(&[layer.first_order_loads().order()])
        })
        .collect();
    push_force_table(
        r,
        Column::new("gamma", "γ", "\\gamma"),
        points,
        &moments,
        request,
    )
}
