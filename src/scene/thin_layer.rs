//! The thin compressible layer (paper §3): exact series to any order, as a report.

use crate::exact::modular::LAZY_PRIME_BITS;
use crate::exact::{PiMultiple, Rational};
use crate::export::formula;
use crate::export::{model_line, Fact, Quantity, Report, Series, Statement};
use crate::forces::{lift_at, LoadMoments, Rotation};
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
        &[(Symbol::Gap, half.clone()), (Symbol::Radius, half)],
    );
    pressure.mul(&length).mul(&softness())
}

/// $\eta = \sqrt2\,\mu V H_l R^{1/2}/((2G+\lambda)h_0^{5/2})$ (eq. 3.3).
fn softness() -> Monomial {
    let r = |n: i64, d: i64| Rational::ratio(n, d);
    Monomial::new(
        Rational::one(),
        0,
        1,
        &[
            (Symbol::Viscosity, Rational::one()),
            (Symbol::Speed, Rational::one()),
            (Symbol::LayerThickness, Rational::one()),
            (Symbol::Radius, r(1, 2)),
            (Symbol::Gap, r(-5, 2)),
            (Symbol::LayerModulus, Rational::from(-1)),
        ],
    )
}

/// The unit of the drag per unit length, $\mu V\sqrt{2R/h_0}$ ($P\ell$ with $P = \mu V\ell/h_0^2$,
/// $\ell = \sqrt{2Rh_0}$, equally the shear scale $\mu V/h_0$ times $\ell$).
fn drag_unit() -> Monomial {
    let r = |n: i64, d: i64| Rational::ratio(n, d);
    Monomial::new(
        Rational::one(),
        0,
        1,
        &[
            (Symbol::Viscosity, Rational::one()),
            (Symbol::Speed, Rational::one()),
            (Symbol::Radius, r(1, 2)),
            (Symbol::Gap, r(-1, 2)),
        ],
    )
}

/// The unit of the axial torque per unit length, $\mu V R\sqrt{2R/h_0}$ (the drag's, times the
/// arm $R$).
fn torque_unit() -> Monomial {
    drag_unit().mul(&Monomial::new(
        Rational::one(),
        0,
        0,
        &[(Symbol::Radius, Rational::one())],
    ))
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
            dim.at_primes_estimate(),
        )
        .with_evidence(super::AT_PRIMES),
    ]
}

/// The paper's eq. (3.19), $p = \frac{2x}{(1+x^2)^2} + \eta\,\frac{3(3-5x^2)}{5(1+x^2)^5}$,
/// term by term against ours: in $t = 1/(1+x^2)$ the paper's terms are $2x\,t^2$ and
/// $\frac{24}{5}t^5 - 3t^4$, compared exactly in the class (a difference that is not zero
/// is shown as its largest value on a grid of $x$).
fn pressure_checks(pressure: &[crate::exact::GapFunction]) -> Vec<Check> {
    use crate::exact::{GapFunction, Poly};
    let p0 = GapFunction::odd_part(Poly::monomial(Rational::from(2), 2)).expect("2x t² decays");
    let p1 = GapFunction::t_power(Rational::ratio(24, 5), 5)
        .add(&GapFunction::t_power(Rational::from(-3), 4));
    [
        ("p₀ = 2x/(1 + x²)²: ours minus the paper's", p0),
        ("p₁ = 3(3 − 5x²)/(5(1 + x²)⁵): ours minus the paper's", p1),
    ]
    .into_iter()
    .zip(pressure)
    .map(|((statement, paper), ours)| {
        let difference = ours.sub(&paper);
        let ours = if difference.is_zero() {
            super::exact_value(0.0)
        } else {
            let largest = (-64..=64)
                .map(|i| difference.eval_f64(f64::from(i) / 16.0).abs())
                .fold(0.0, f64::max);
            crate::value::Estimate::estimate(
                largest,
                0.0,
                "largest |ours − paper's| on x = −4..4 (step 1/16)",
            )
        };
        Check::against(Claim::exact("§3, eq. (3.19)", statement, 0.0), ours)
    })
    .collect()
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
        .with_remark("For a body spinning at Ω (rolling sense) V stands for V + ΩR, the sum of the surface speeds (the paper's V − ωR is a slip: derivations/forces.md)"),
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
    report_with(s, &Motion::default())
}

/// The report for `asym derive thin-layer --orders K [--forces] [--omega W] [--free-rotation]`:
/// every coefficient at the spin asked for; the checks against the paper on the $\omega = 0$
/// ones (the paper's problem).
pub fn report_with(unspun: &ThinLayerSeries, motion: &Motion) -> Report {
    let rotation = &motion.rotation;
    let e = rotation.entrainment();
    let spun = ThinLayerSeries {
        pressure: unspun
            .pressure
            .iter()
            .enumerate()
            .map(|(k, p)| p.scale(&e.pow(k as u32 + 1)))
            .collect(),
        flux_constant: lift_at(&unspun.flux_constant, rotation),
        lift_over_pi: lift_at(&unspun.lift_over_pi, rotation),
        torque_over_pi: lift_at(&unspun.torque_over_pi, rotation),
        loads: None,
    };
    let s = &spun;
    let k_max = s.orders();
    let mut facts = Vec::new();

    // Zero of the pressure near the origin: p₀(x) + η p₁(x) = 0 at x₀ = −η p₁(0)/p₀′(0).
    // At ω = −1 nothing is entrained and the pressure vanishes everywhere: no zero to show.
    let slope = s.pressure[0].derivative().value_at_origin();
    if slope.is_zero() {
        facts.push(Fact::new(
            "pressure_zero",
            "No pressure: at ω = −1 the surfaces move in opposite directions at equal speeds and entrain nothing",
            Statement::new(Name::lhs("p", "p"), Expr::int(0)),
        ));
    } else {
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
    }
    let x0_unspun = -(&unspun.pressure[1].value_at_origin()
        / &unspun.pressure[0].derivative().value_at_origin());
    let mut checks = vec![Check::against(
        Claim::exact("§3", "p(−9η/10) = 0: the zero at x₀/η = −9/10", -0.9),
        super::exact_value(x0_unspun.to_f64()),
    )];
    checks.extend(pressure_checks(&unspun.pressure));
    checks.extend(scalar_checks(&unspun.lift_over_pi));

    let (scalar, violations) = scalar_facts(&s.lift_over_pi, &s.flux_constant, &s.torque_over_pi);
    facts.extend(scalar);
    let mut notes = vec![symmetry_note(
        &violations,
        &format!("were computed, not assumed, and hold exactly through order {k_max}"),
    )];
    notes.push("all coefficients are exact; `value` is the correctly rounded f64".into());

    let mut r = Report {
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
        extra: Vec::new(),
        notes,
    };
    with_motion(
        &mut r,
        unspun.loads.as_ref(),
        motion,
        "were computed in the class, not assumed",
    );
    r
}

/// Adds what `motion` asks for to a thin-layer report: the spin as a parameter, and the forces'
/// series, facts, checks and notes from the load moments.
fn with_motion(
    r: &mut Report,
    moments: Option<&LoadMoments<Rational>>,
    motion: &Motion,
    zeros_found: &str,
) {
    let omega = motion.rotation.omega();
    if !omega.is_zero() || motion.needs_loads() {
        // The parameter is the value (the schema's numbers); the exact spin is a fact.
        r.parameters
            .push(("omega", serde_json::json!(omega.to_f64())));
        r.facts.insert(
            0,
            Fact::new(
                "spin",
                "Spin over sliding, as given (exact)",
                Statement::new(Name::lhs("ω", "\\omega"), Expr::rational(omega)),
            ),
        );
    }
    if !omega.is_zero() {
        // The paper's "V stands for V − ωR" is its slip; here V is the sliding speed and the
        // spin is in the coefficient, (1 + ω)² at leading order.
        for f in r.facts.iter_mut().filter(|f| f.key == "dimensional_lift") {
            f.remark = Some(format!(
                "V is the sliding speed; at ω = {omega} the entrainment V + ωR brings the factor (1 + ω)² = {} into the coefficient (the paper's V − ωR is a slip)",
                motion.rotation.entrainment().pow(2)
            ));
        }
        r.notes.push(format!(
            "every coefficient is at ω = {omega}: (1 + ω)^(k+1) = ({})^(k+1) times the one at ω = 0 (the entrainment is V + ωR; the paper's V − ωR is a slip); the checks against the paper compare the ω = 0 coefficients",
            motion.rotation.entrainment()
        ));
    }
    if motion.forces {
        r.parameters.push(("forces", serde_json::json!(true)));
    }
    if motion.free_rotation {
        r.parameters
            .push(("free_rotation", serde_json::json!(true)));
    }
    if !motion.needs_loads() {
        return;
    }
    let Some(moments) = moments else {
        r.notes
            .push("the load moments were not computed, so no drag or torque is shown".into());
        return;
    };
    r.method.push(
        "Loads: with $u = 1/g$, $u_0 = 1$, $u_k = -\\sum_{j=1}^{k} g_j\\,u_{k-j}$, the inverse gap is $I_k = \\int t\\,u_k\\,dx$; the form moment is $F_k = \\int h_b' p_k\\,dx = 2\\Gamma_k$; then $T_k(\\omega) = (1+\\omega)^k\\bigl[(1-\\omega)I_k - (1+\\omega)F_k/2\\bigr]$, $D_k(\\omega) = -(1+\\omega)^{k+1}F_k - T_k(\\omega)$, and the torque-free spin solves $T(\\eta, \\omega^*) = 0$ order by order.".into(),
    );
    let part = forces_part(moments, motion);
    r.series.extend(part.series);
    r.facts.extend(part.facts);
    r.checks.extend(part.checks);
    r.notes.push(if part.violations.is_empty() {
        format!("the zeros of the forces required by the symmetry x → −x, η → −η (D_k, T_k, ω*_k for odd k) {zeros_found}")
    } else {
        format!(
            "SYMMETRY VIOLATED: {} should vanish but do not",
            part.violations.join(", ")
        )
    });
    r.notes.extend(part.notes);
}

/// The report for `asym derive thin-layer --orders K --lift-only`: the scalar coefficients
/// from the multimodular engine, without the pressure terms.
pub fn lift_report(l: &ThinLayerLift) -> Report {
    lift_report_with(l, &Motion::default())
}

/// [`lift_report`] at the spin asked for, with the forces when asked.
pub fn lift_report_with(unspun: &ThinLayerLift, motion: &Motion) -> Report {
    let rotation = &motion.rotation;
    let l = &ThinLayerLift {
        lift_over_pi: lift_at(&unspun.lift_over_pi, rotation),
        flux_constant: lift_at(&unspun.flux_constant, rotation),
        torque_over_pi: lift_at(&unspun.torque_over_pi, rotation),
        inverse_gap_over_pi: None,
        moduli: unspun.moduli,
    };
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
    r.checks = scalar_checks(&unspun.lift_over_pi);
    r.notes = notes;
    if motion.needs_loads() {
        r.method.push("With the forces, the series $u = 1/g$ ($u_k = -\\sum_{j \\ge 1} g_j u_{k-j}$) runs modulo the same primes and $I_k/\\pi$ is rebuilt and certified like the others.".into());
    }
    with_motion(
        &mut r,
        unspun.load_moments().as_ref(),
        motion,
        "are built into this engine (each term has one parity); without --lift-only they are computed",
    );
    r
}

/// What `--forces`, `--omega W` and `--free-rotation` ask of a thin-layer report.
#[derive(Clone, Debug, PartialEq)]
pub struct Motion {
    /// $\omega = \Omega R/V$; every coefficient is reported at it.
    pub rotation: Rotation,
    /// The drag and the axial torque (needs the load moments).
    pub forces: bool,
    /// The torque-free rotation rate $\omega^*_k$ (needs the load moments).
    pub free_rotation: bool,
}

impl Default for Motion {
    fn default() -> Self {
        Motion {
            rotation: Rotation::none(),
            forces: false,
            free_rotation: false,
        }
    }
}

impl Motion {
    /// Whether the engine must compute the load moments.
    pub fn needs_loads(&self) -> bool {
        self.forces || self.free_rotation
    }
}

/// The forces' part of a thin-layer report: its series, facts, checks, and the coefficients
/// that break the symmetry (none, when the engine is right).
struct ForcesPart {
    series: Vec<Series>,
    facts: Vec<Fact>,
    checks: Vec<Check>,
    violations: Vec<String>,
    notes: Vec<String>,
}

/// The first order $k$ at which `v` is not zero.
fn first_nonzero(v: &[Rational]) -> Option<usize> {
    v.iter().position(|q| !q.is_zero())
}

/// $X = \text{unit}\cdot X_k\,\eta^k + O(\eta^{k+2})$ with $\eta$ written out (eq. 3.3): the
/// leading dimensional form of a coefficient series.
fn leading_dimensional(
    key: &'static str,
    title: String,
    lhs: Expr,
    v: &[Rational],
    pi_power: u32,
    unit: Monomial,
) -> Option<Fact> {
    let k = first_nonzero(v)?;
    let mut m = unit.times(&PiMultiple::new(v[k].clone(), pi_power));
    for _ in 0..k {
        m = m.mul(&softness());
    }
    // Relative corrections O(η²): the next order has the other parity, which vanishes.
    Some(Fact::new(
        key,
        title,
        Statement::asymptotic(lhs, m.to_expr()),
    ))
}

fn forces_part(moments: &LoadMoments<Rational>, motion: &Motion) -> ForcesPart {
    let rotation = &motion.rotation;
    let omega = rotation.omega().clone();
    let k_max = moments.orders();
    let mut part = ForcesPart {
        series: Vec::new(),
        facts: Vec::new(),
        checks: Vec::new(),
        violations: Vec::new(),
        notes: Vec::new(),
    };
    let drag = moments.drag(rotation);
    let torque = moments.axial_torque(rotation);
    let pi = std::f64::consts::PI;
    if motion.forces {
        part.series.push(Series::drag(
            "D = -\\int_{-\\infty}^{\\infty} \\bigl(p\\,h_b' + \\tau\\bigr)\\,dx = \\sum_k D_k\\,\\eta^k,\\quad \\tau = \\frac{1-\\omega}{h} + \\frac{h\\,p'}{2}\\quad\\text{(per unit length, in units of } \\mu V\\sqrt{2R/h_0}\\text{; positive along the sliding)}",
            numbers(&drag, 1),
        ));
        part.series.push(Series::axial_torque(
            "T = \\int_{-\\infty}^{\\infty} \\tau\\,dx = \\sum_k T_k\\,\\eta^k\\quad\\text{(per unit length, in units of } \\mu V R\\sqrt{2R/h_0}\\text{; positive in the rolling sense)}",
            numbers(&torque, 1),
        ));
        let o = omega.to_f64();
        part.checks.push(Check::against(
            Claim::exact(
                "rigid cylinder (classical lubrication)",
                "D₀ = −2π: the rigid drag, magnitude 2π, whatever the spin",
                -2.0 * pi,
            ),
            super::exact_value(PiMultiple::new(drag[0].clone(), 1).to_f64()),
        ));
        part.checks.push(Check::against(
            Claim::exact(
                "rigid cylinder (classical lubrication)",
                format!("T₀ = −2πω at ω = {omega}: zero for a body that does not spin"),
                // + 0.0: no "−0" at ω = 0.
                -2.0 * pi * o + 0.0,
            ),
            super::exact_value(PiMultiple::new(torque[0].clone(), 1).to_f64()),
        ));
        // Reciprocity of the rigid resistance matrix (V, ΩR) ↦ (D, T/R): in units of the
        // sliding, D = V·D₀(ω) and T/R = V·T₀(ω) with ω = ΩR/V, so ∂D/∂(ΩR) = D₀′(ω) and
        // ∂(T/R)/∂V at fixed Ω is T₀(0) (T₀ is linear in ω). Both are computed here from the
        // moments: D₀ at ω = 1 and 0, T₀ at 0.
        let rigid_drag = |w: i64| {
            moments
                .drag(&Rotation::new(Rational::from(w)).expect("0, 1 are in range"))
                .swap_remove(0)
        };
        let coupling_dv = &rigid_drag(1) - &rigid_drag(0);
        let coupling_tv = moments.axial_torque(&Rotation::none()).swap_remove(0);
        part.checks.push(
            Check::against(
                Claim::exact(
                    "Lorentz reciprocity (rigid order)",
                    "∂D₀/∂ω − ∂T₀/∂(sliding): the resistance matrix of (V, ΩR) is symmetric",
                    0.0,
                ),
                super::exact_value(PiMultiple::new(&coupling_dv - &coupling_tv, 1).to_f64()),
            )
            .with_evidence(format!(
                "∂D₀/∂ω = {} and ∂T₀/∂(sliding) = {}: both off-diagonal entries vanish; the diagonal is 2π, 2π",
                PiMultiple::new(coupling_dv, 1).to_text(),
                PiMultiple::new(coupling_tv, 1).to_text()
            )),
        );
        let (vd, vt) = (drag_unit(), torque_unit());
        part.facts.extend(leading_dimensional(
            "dimensional_drag",
            format!("Dimensional drag per unit length, first nonzero order in η (ω = {omega}; relative corrections O(η²))"),
            Name::lhs("D", "D"),
            &drag,
            1,
            vd,
        ));
        part.facts.extend(leading_dimensional(
            "dimensional_axial_torque",
            format!("Dimensional axial torque per unit length, first nonzero order in η (ω = {omega}; relative corrections O(η²))"),
            Name::lhs("T", "T"),
            &torque,
            1,
            vt,
        ));
        for k in (1..=k_max).step_by(2) {
            if !drag[k].is_zero() {
                part.violations.push(format!("D_{k}"));
            }
            if !torque[k].is_zero() {
                part.violations.push(format!("T_{k}"));
            }
        }
        part.notes.push(format!(
            "drag and axial torque from the load moments F_k = 2Γ_k, I_k = [η^k]∫dx/h and A_k = 0 (the Winkler layer is symmetric: ∫p′p dx = 0), at ω = {omega} by the rescaling p(x; η, ω) = (1 + ω) P(x; (1 + ω)η)"
        ));
    }
    if motion.free_rotation {
        match moments.rotation_rate() {
            Ok(rates) => {
                part.series.push(Series::rotation_rate(
                    "T(\\eta, \\omega^*) = 0,\\qquad \\omega^* = \\frac{\\Omega^* R}{V} = \\sum_k \\omega^*_k\\,\\eta^k\\quad\\text{(the spin of a body free to turn)}",
                    numbers(&rates, 0),
                ));
                for k in (1..=k_max).step_by(2) {
                    if !rates[k].is_zero() {
                        part.violations.push(format!("ω*_{k}"));
                    }
                }
                if let Some(k) = first_nonzero(&rates) {
                    let eta = || Expr::symbol(Name::ETA);
                    part.facts.push(Fact::new(
                        "rotation_rate_leading",
                        format!("Torque-free rotation rate, first nonzero order (k = {k})"),
                        Statement::new(
                            Name::lhs("ω*", "\\omega^*"),
                            Expr::rational(&rates[k]) * Expr::powi(eta(), k as i64)
                                + Expr::order(Expr::powi(eta(), k as i64 + 2)),
                        ),
                    ));
                    let per_time = Monomial::new(
                        Rational::one(),
                        0,
                        0,
                        &[
                            (Symbol::Speed, Rational::one()),
                            (Symbol::Radius, Rational::from(-1)),
                        ],
                    );
                    part.facts.extend(
                        leading_dimensional(
                            "dimensional_rotation_rate",
                            "Dimensional torque-free spin Ω* = ω* V/R, first nonzero order in η (relative corrections O(η²))".into(),
                            Name::lhs("Ω*", "\\Omega^*"),
                            &rates,
                            0,
                            per_time,
                        )
                        .map(|f| f.with_remark("a softness effect: zero for the rigid cylinder")),
                    );
                } else {
                    part.notes.push(format!(
                        "the torque-free rotation rate vanishes through order {k_max}"
                    ));
                }
            }
            Err(e) => part
                .notes
                .push(format!("no torque-free rotation rate: {e}")),
        }
    }
    part
}
