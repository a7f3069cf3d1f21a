//! The thin compressible layer (paper §3): exact series to any order, as a report.

use crate::exact::modular::LAZY_PRIME_BITS;
use crate::exact::{PiMultiple, Rational};
use crate::export::formula;
use crate::export::{model_line, Fact, Quantity, Report, Series, Statement};
use crate::notation::{Expr, Symbol as Name};
use crate::perturb::modular_lift::CHECK_PRIMES;
use crate::perturb::{ThinLayerLift, ThinLayerSeries};
use crate::study::dimensional::{Monomial, Symbol};
use crate::value::{Check, Claim};

/// Scalings of §2–3: pressure $p_0 = \sqrt{2R}\,\mu V / h_0^{3/2}$, contact length
/// $l_c = \sqrt{2 h_0 R}$, softness $\eta = \sqrt2\,\mu V H_l R^{1/2} / ((2G+\lambda) h_0^{5/2})$
/// (eq. 3.3), with $V$ standing for $V - \omega R$.
fn lift_scale() -> Monomial {
    let half = Rational::ratio(1, 2);
    let r = |n: i64, d: i64| Rational::ratio(n, d);
    let pressure = Monomial::new(
        Rational::one(),
        0,
        1,
        &[
            (Symbol::Viscosity, Rational::one()),
            (Symbol::Speed, Rational::one()),
            (Symbol::Radius, half.clone()),
            (Symbol::Gap, r(-3, 2)),
        ],
    );
    let length = Monomial::new(
        Rational::one(),
        0,
        1,
        &[(Symbol::Gap, half.clone()), (Symbol::Radius, half.clone())],
    );
    let softness = Monomial::new(
        Rational::one(),
        0,
        1,
        &[
            (Symbol::Viscosity, Rational::one()),
            (Symbol::Speed, Rational::one()),
            (Symbol::LayerThickness, Rational::one()),
            (Symbol::Radius, half),
            (Symbol::Gap, r(-5, 2)),
            (Symbol::LayerModulus, Rational::from(-1)),
        ],
    );
    pressure.mul(&length).mul(&softness)
}

/// Table 1, row "thin layer, compressible", as printed in the paper.
fn paper_table_1() -> Monomial {
    Monomial::layer_lift(Rational::ratio(3, 4), 1, 1)
}

fn numbers(v: &[Rational], pi_power: u32) -> Vec<Quantity> {
    v.iter()
        .map(|q| Quantity::Number(PiMultiple::new(q.clone(), pi_power)))
        .collect()
}

/// The model equations, from the one notation.
fn model() -> Vec<(String, String)> {
    use super::model::{self as m, sym};
    let p_k = Name::fixed("p_k", "p_k", "p_k", "order k of the pressure");
    let c_k = Name::fixed("C_k", "C_k", "C_k", "order k of the flux constant");
    vec![
        model_line(&[
            m::reynolds(),
            m::gap(m::rigid_gap(Expr::one()), sym(m::P)),
            m::far_field(),
        ]),
        model_line(&[
            m::integrated(),
            m::expansion(m::P, p_k),
            m::expansion(m::C, c_k),
        ]),
    ]
}

/// Lift, pressure (when the engine kept it), load and torque series.
fn scalar_series(
    lift: &[Rational],
    load: &[Rational],
    torque: &[Rational],
    pressure: Option<&[crate::exact::GapFunction]>,
) -> Vec<Series> {
    let mut series = vec![Series::lift(
        "L = \\int_{-\\infty}^{\\infty} p\\,dx = \\sum_k L_k\\,\\eta^k",
        numbers(lift, 1),
    )];
    if let Some(p) = pressure {
        series.push(Series::pressure(
            "p(x) = \\sum_k p_k(x)\\,\\eta^k",
            p.iter().cloned().map(Quantity::Function).collect(),
        ));
    }
    series.push(Series::flux_constant(
        "h^3 p' = C - 6h,\\qquad C = \\sum_k C_k\\,\\eta^k",
        numbers(load, 0),
    ));
    series.push(Series::torque(
        "\\Gamma = \\int_{-\\infty}^{\\infty} x\\,p\\,dx = \\sum_k \\Gamma_k\\,\\eta^k",
        numbers(torque, 1),
    ));
    series
}

/// The paper's claims about the scalar coefficients (both engines): $L_1 = 3\pi/8$ (§3) and
/// the dimensional lift of Table 1, compared as the monomials' values at primes.
pub fn scalar_checks(lift: &[Rational]) -> Vec<Check> {
    let l1 = PiMultiple::new(lift[1].clone(), 1);
    let dim = lift_scale().times(&l1);
    let table = paper_table_1();
    vec![
        Check::against(
            Claim::exact(
                "§3, eq. (3.20)",
                "L = (3π/8) η",
                3.0 * std::f64::consts::PI / 8.0,
            ),
            super::exact_value(l1.to_f64()),
        ),
        Check::against(
            Claim::exact(
                "Table 1, thin layer, compressible",
                format!("L = {}", table.to_text()),
                table.at_primes(),
            ),
            super::exact_value(dim.at_primes()),
        )
        .with_evidence(super::AT_PRIMES),
    ]
}

/// The facts that follow from the scalar coefficients alone (both engines), and the
/// coefficients that break the symmetry (none, when the engine is right).
fn scalar_facts(
    lift: &[Rational],
    load: &[Rational],
    torque: &[Rational],
) -> (Vec<Fact>, Vec<String>) {
    let k_max = lift.len() - 1;
    let mut facts = Vec::new();
    // The lift series itself, nonzero terms through order K.
    let eta = || Expr::symbol(Name::ETA);
    let terms: Vec<Expr> = lift
        .iter()
        .enumerate()
        .filter(|(_, q)| !q.is_zero())
        .map(|(k, q)| PiMultiple::new(q.clone(), 1).to_expr() * Expr::powi(eta(), k as i64))
        .collect();
    let series = Expr::sum(
        terms
            .into_iter()
            .chain([Expr::order(Expr::powi(eta(), k_max as i64 + 1))]),
    );
    facts.push(Fact::new(
        "lift_series",
        format!("Lift series through order {k_max}"),
        Statement::new(Name::lhs("L(η)", "L(\\eta)"), series),
    ));

    let l1 = PiMultiple::new(lift[1].clone(), 1);
    let dim = lift_scale().times(&l1);
    facts.push(
        Fact::new(
            "dimensional_lift",
            "Dimensional lift per unit length, leading order (Table 1, thin layer, compressible)",
            Statement::new(Name::lhs("L", "L"), dim.to_expr()),
        )
        .with_remark("V stands for V − ωR"),
    );

    // The symmetry x → −x, η → −η forces these zeros; they are computed, and checked here.
    let violations: Vec<String> = (0..=k_max)
        .flat_map(|k| {
            let mut v = Vec::new();
            if k % 2 == 0 && !lift[k].is_zero() {
                v.push(format!("L_{k}"));
            }
            if k % 2 == 1 && !torque[k].is_zero() {
                v.push(format!("Γ_{k}"));
            }
            if k % 2 == 1 && !load[k].is_zero() {
                v.push(format!("C_{k}"));
            }
            v
        })
        .collect();
    (facts, violations)
}

/// The note on the zeros the symmetry forces: `found` says what the engine does with them.
fn symmetry_note(violations: &[String], found: &str) -> String {
    if violations.is_empty() {
        format!("the zeros required by the symmetry x → −x, η → −η (L_k for even k; Γ_k, C_k for odd k) {found}")
    } else {
        format!(
            "SYMMETRY VIOLATED: {} should vanish but do not",
            violations.join(", ")
        )
    }
}

/// The report for `asym derive thin-layer --orders K`.
pub fn report(s: &ThinLayerSeries) -> Report {
    let k_max = s.orders();
    let mut facts = Vec::new();

    // Zero of the pressure near the origin: p₀(x) + η p₁(x) = 0 at x₀ = −η p₁(0)/p₀′(0).
    let slope = s.pressure[0].derivative().value_at_origin();
    let x0 = -(&s.pressure[1].value_at_origin() / &slope);
    facts.push(Fact::new(
        "pressure_zero",
        "Zero of the pressure near the contact, p(x₀) = 0",
        Statement::new(
            Name::lhs("x₀", "x_0"),
            Expr::rational(&x0) * Expr::symbol(Name::ETA)
                + Expr::order(Expr::powi(Expr::symbol(Name::ETA), 2)),
        ),
    ));
    let mut checks = vec![Check::against(
        Claim::exact("§3", "p(−9η/10) = 0: the zero at x₀/η = −9/10", -0.9),
        super::exact_value(x0.to_f64()),
    )];
    checks.extend(scalar_checks(&s.lift_over_pi));

    let (scalar, violations) = scalar_facts(&s.lift_over_pi, &s.flux_constant, &s.torque_over_pi);
    facts.extend(scalar);
    let mut notes = vec![symmetry_note(
        &violations,
        &format!("were computed, not assumed, and hold exactly through order {k_max}"),
    )];
    notes.push("all coefficients are exact; `value` is the correctly rounded f64".into());

    Report {
        scene: "thin-layer",
        title: "Thin compressible layer (Winkler): h = 1 + x² + η p".into(),
        parameters: vec![("orders", serde_json::json!(k_max))],
        model: model(),
        method: vec![
            "With $t = 1/(1+x^2)$ and $g = 1 + \\eta\\, t p$ (so $h = g/t$), order $k$ of $g^3 p' = t^3 C - 6t^2 g$ reads $p_k' = C_k t^3 - 6t^2 g_k - \\sum_{j=1}^{k} G_j\\, p_{k-j}'$ with $g_0 = 1$, $g_k = t\\,p_{k-1}$ and $G = g^3 = \\sum_k G_k \\eta^k$ from $k G_k = \\sum_{j=1}^{k}(4j-k)\\,g_j G_{k-j}$.".into(),
            "Every term is $E(t) + x\\,O(t)$ with $E, O \\in \\mathbb{Q}[t]$. The flux constant $C_k$ is fixed by solvability, $\\int p_k'\\,dx = 0$, using $\\int t^m dx = \\pi\\binom{2m-2}{m-1}4^{1-m}$ (so $\\int t^3 dx = 3\\pi/8$); $p_k$ is then the antiderivative that vanishes at both ends, and $L_k = \\int p_k\\,dx$, $\\Gamma_k = \\int x\\,p_k\\,dx$ are rational multiples of $\\pi$.".into(),
            format!(
                "Order $\\eta^0$: $(1+x^2)^3 p_0' = C_0 - 6(1+x^2)$; solvability gives $C_0 = {}$ and $p_0 = {}$.",
                s.flux_constant[0],
                formula::latex(&s.pressure[0])
            ),
            format!(
                "Order $\\eta^1$: $(1+x^2)^3 p_1' = C_1 - 6p_0 - 3(1+x^2)^2 p_0\\,p_0'$; solvability gives $C_1 = {}$ and $p_1 = {}$, so $L_1 = \\int p_1\\,dx = {}$.",
                s.flux_constant[1],
                formula::latex(&s.pressure[1]),
                PiMultiple::new(s.lift_over_pi[1].clone(), 1).to_latex()
            ),
        ],
        series: scalar_series(
            &s.lift_over_pi,
            &s.flux_constant,
            &s.torque_over_pi,
            Some(&s.pressure),
        ),
        facts,
        checks,
        tables: Vec::new(),
        records: Vec::new(),
        command: "derive",
        notes,
    }
}

/// The report for `asym derive thin-layer --orders K --lift-only`: the scalar coefficients
/// from the multimodular engine, without the pressure terms.
pub fn lift_report(l: &ThinLayerLift) -> Report {
    let k_max = l.lift_over_pi.len() - 1;
    let (facts, violations) = scalar_facts(&l.lift_over_pi, &l.flux_constant, &l.torque_over_pi);
    // This engine keeps each term with one parity, so these zeros are its structure, not a
    // result; the full engine (without --lift-only) computes and checks them.
    let mut notes = vec![symmetry_note(&violations, "are built into this engine, which keeps each term with one parity; `asym derive thin-layer` without --lift-only computes and checks them")];
    notes.push(format!(
        "computed modulo {} primes below 2^{LAZY_PRIME_BITS} and rebuilt by rational reconstruction; each value agrees with {} further primes not used to find it",
        l.moduli, CHECK_PRIMES
    ));
    notes.push("all coefficients are exact; `value` is the correctly rounded f64".into());
    let mut r = Report::new(
        "thin-layer",
        "Thin compressible layer (Winkler): h = 1 + x² + η p — lift, load and torque",
    );
    r.parameters = vec![
        ("orders", serde_json::json!(k_max)),
        ("lift_only", serde_json::json!(true)),
    ];
    r.model = model();
    r.method = vec![
        "The recursion of the exact engine (order $k$: $p_k' = C_k t^3 - 6t^2 g_k - \\sum_{j=1}^{k} G_j\\, p_{k-j}'$, $t = 1/(1+x^2)$, $g_k = t\\,p_{k-1}$, $G = g^3$) is run modulo word-size primes, each term held as its values at roots of unity so that every product is pointwise. Only $L_k/\\pi$, $C_k$ and $\\Gamma_k/\\pi$ are rebuilt, by Chinese remaindering and rational reconstruction.".into(),
    ];
    r.series = scalar_series(&l.lift_over_pi, &l.flux_constant, &l.torque_over_pi, None);
    r.facts = facts;
    r.checks = scalar_checks(&l.lift_over_pi);
    r.notes = notes;
    r
}
