//! The soft slider on an elastic half-space (paper §5): exact first order, $L_3(Y)$.

use crate::exact::{PiMultiple, Rational};
use crate::export::formula;
use crate::export::{model_line, Cell, Column, Fact, Quantity, Record, Report, Series, Statement};
use crate::notation::{Expr, Function, Symbol as Name};
use crate::value::{Check, Claim};

pub use crate::study::soft_slider::{log_y_slope, SoftSlider};

/// The derived $p_1$ against the paper's $p_1 = 2\pi(2x^2-1)/(1+x^2)^4 = \pi(4t^3 - 6t^4)$,
/// compared at the contact, $x = 0$ (where the paper's is $-2\pi$); a sign flip is named.
fn pressure1_against_paper(f: &crate::response::ExactFirstOrder) -> Check {
    use crate::exact::GapFunction;
    let pi = |q: Rational| PiMultiple::new(q, f.pi_power + 1);
    let paper = GapFunction::t_power(Rational::from(4), 3)
        .add(&GapFunction::t_power(Rational::from(-6), 4));
    let ours = PiMultiple::new(f.pressure1.value_at_origin(), f.pi_power);
    let check = Check::against(
        Claim::exact(
            "§5",
            "p₁ = 2π(2x² − 1)/(1 + x²)⁴, at the contact p₁(0) = −2π",
            PiMultiple::new(paper.value_at_origin(), 1).to_f64(),
        ),
        super::exact_value(ours.to_f64()),
    );
    if f.pi_power == 1 && f.pressure1 == paper.scale(&Rational::from(-1)) {
        let paper_lift = paper.integral_over_pi().map(|q| pi(q).to_text());
        check.explained_as_slip(format!(
            "the paper's p₁ is exactly the negative of the derived one: its integral is {}, not the {} it states; the sign of its order-η term 24πx(x² − 1)/(1 + x²)² is flipped in the same way",
            paper_lift.unwrap_or_else(|e| format!("(not integrable: {e})")),
            f.lift1.to_text()
        ))
    } else {
        check
    }
}

/// $\pi f(x)$: the slider's pressures carry one power of $\pi$ outside the class.
fn pi_times_expr(f: &crate::exact::GapFunction) -> Expr {
    Expr::product([Expr::Pi, formula::expr(f)])
}

/// The paper's first-order gap $h = 1 + x^2 + \eta\,\frac{2\pi x}{1+x^2}$ (§5) against ours,
/// $h_1 = \pi^a \times$ (a function of the class), compared exactly: $2\pi x\,t$ with
/// $t = 1/(1+x^2)$.
fn gap1_against_paper(f: &crate::response::ExactFirstOrder) -> Check {
    use crate::exact::{GapFunction, Poly};
    let paper = GapFunction::odd_part(Poly::monomial(Rational::from(2), 1)).expect("2x t decays");
    let same = f.pi_power == 1 && f.gap1 == paper;
    let ours = if same {
        super::exact_value(0.0)
    } else {
        let scale = std::f64::consts::PI.powi(f.pi_power as i32);
        let largest = (-64..=64)
            .map(|i| {
                let x = f64::from(i) / 16.0;
                (scale * f.gap1.eval_f64(x) - std::f64::consts::PI * paper.eval_f64(x)).abs()
            })
            .fold(0.0, f64::max);
        crate::value::Estimate::estimate(
            largest,
            0.0,
            "largest |ours − paper's| on x = −4..4 (step 1/16)",
        )
    };
    Check::against(
        Claim::exact(
            "§5",
            "h = 1 + x² + η 2πx/(1 + x²): the order-η gap, ours minus the paper's",
            0.0,
        ),
        ours,
    )
}

fn pi_times(f: &crate::exact::GapFunction) -> Quantity {
    Quantity::Expression(pi_times_expr(f))
}

/// The report for `asym derive soft-slider --y Y`.
pub fn report(s: &SoftSlider) -> Report {
    let f = &s.first;
    let l1 = &f.lift1;
    let slope = log_y_slope(l1);
    let mut r = Report::new(
        "soft-slider",
        "Soft slider on an elastic half-space: h = 1 + x² + η ∫ p(x′) log[Y/(x − x′)²] dx′",
    );
    r.parameters = vec![("Y", serde_json::json!(s.y))];
    r.model = {
        use super::model::{self as m, sym};
        let x = || sym(Name::X);
        let xp = || sym(m::X_PRIME);
        let s = |n: Name| sym(n);
        let kernel = Expr::named(m::P, [xp()])
            * Expr::call(Function::Log, s(Name::Y) * Expr::powi(x() - xp(), -2));
        let response = Expr::integral(kernel, m::X_PRIME, -Expr::Infinity, Expr::Infinity);
        let (g, lame) = (|| s(Name::SHEAR_MODULUS), || s(Name::LAME));
        let softness = Expr::product([
            s(Name::VISCOSITY),
            s(Name::SPEED),
            lame() + Expr::int(2) * g(),
            s(Name::RADIUS),
            Expr::ratio(1, 2),
            Expr::powi(Expr::Pi, -1),
            Expr::powi(g(), -1),
            Expr::powi(lame() + g(), -1),
            Expr::powi(s(Name::GAP), -2),
        ]);
        let ell = Name::fixed("l", "l", "l", "contact length");
        let y_edge = Name::fixed("y", "y", "y", "slider edge position");
        let modulus_ratio = Expr::product([
            Expr::int(2),
            Expr::powi(s(ell), 2),
            Expr::one() - Expr::powi(s(y_edge), 2),
            Expr::powi(s(Name::RADIUS), -1),
            Expr::powi(s(Name::GAP), -1),
        ]);
        vec![
            model_line(&[
                m::gap(m::rigid_gap(Expr::one()), response),
                m::reynolds(),
                m::far_field(),
            ]),
            model_line(&[
                Statement::new(s(Name::ETA), softness),
                Statement::new(s(Name::Y), modulus_ratio),
            ]),
        ]
    };
    r.method = vec![
        format!(
            "On zero-mean pressures the kernel has symbol $2\\pi/|k|$: $K[F'] = -2\\pi\\,\\mathcal H[F]$. With $p_0 = -\\frac{{d}}{{dx}}\\frac{{1}}{{1+x^2}}$ and $\\mathcal H[\\frac{{1}}{{1+x^2}}] = \\frac{{x}}{{1+x^2}}$, $h_1 = K[p_0] = \\pi\\left({}\\right)$; $\\log Y$ multiplies $\\int p_0 = 0$ and does not enter.",
            formula::latex(&f.gap1)
        ),
        format!(
            "Order $\\eta$: $(1+x^2)^3p_1' = C_1 - 6h_1 - 3(1+x^2)^2h_1p_0'$; in the exact class $E(t) + xO(t)$ (times $\\pi$) solvability gives $C_1 = {}$ and $p_1 = \\pi\\left({}\\right)$, so $L_1 = {}$.",
            PiMultiple::new(f.flux_constant1.clone(), f.pi_power).to_latex(),
            formula::latex(&f.pressure1),
            l1.to_latex()
        ),
        "Orders $\\eta^2, \\eta^3$: $h_2 = K_Y[p_1]$ carries $L_1(\\log Y - \\log(1+x^2))$ and $h_3 = K_Y[p_2]$; the antiderivatives leave the class (∫log(1+x²)/(1+x²)dx is already a Clausen function), so $L_3 = -\\int x p_3'\\,dx$ is computed Fourier-spectrally in $\\theta = \\arctan x$, with the Hilbert transform as the conjugate function on the circle. $L_2 = 0$ by the symmetry $x \\to -x$, $\\eta \\to -\\eta$.".into(),
        format!(
            "The coefficient of $\\log Y$ is exact: a constant $\\delta$ added to the gap rescales the problem ($x = aX$, $p = a^{{-3}}\\hat p$, $\\hat\\eta = a^{{-4}}\\eta$, $a^2 = 1 + \\delta$), so $L = (1+\\delta)^{{-3}}L_1\\eta + \\dots$, and $\\delta = \\eta^2L_1\\log Y$ gives $\\partial L_3/\\partial\\log Y = -3L_1^2 = {}$.",
            slope.to_latex()
        ),
    ];
    r.series = vec![
        Series::lift(
            "L = \\int p\\,dx = \\sum_k L_k\\,\\eta^k",
            vec![
                Quantity::Number(PiMultiple::rational(Rational::zero())),
                Quantity::Number(l1.clone()),
                Quantity::Number(PiMultiple::rational(Rational::zero())),
                Quantity::Estimate(s.lift3.clone()),
            ],
        ),
        Series::pressure(
            "p(x) = \\sum_k p_k(x)\\,\\eta^k",
            vec![
                Quantity::Function(f.pressure0.clone()),
                pi_times(&f.pressure1),
            ],
        ),
    ];
    let intercept = &s.lift3_intercept;
    let ly = s.y.ln();
    let dim_coeff = PiMultiple::new(l1.coeff().clone(), l1.pi_power() - 1);
    let intercept_symbol = Name::new(
        "a",
        "a",
        "a_3",
        format!(
            "intercept L_3(Y = 1) = {:.10} ± {:.1e} ({}), numeric",
            intercept.value(),
            intercept.error(),
            intercept.kind().word()
        ),
    );
    let (g, lame) = (
        || Expr::symbol(Name::SHEAR_MODULUS),
        || Expr::symbol(Name::LAME),
    );
    let dimensional = Expr::product([
        dim_coeff.to_expr(),
        Expr::powi(Expr::symbol(Name::VISCOSITY), 2),
        Expr::powi(Expr::symbol(Name::SPEED), 2),
        lame() + Expr::int(2) * g(),
        Expr::powi(Expr::symbol(Name::RADIUS), 2),
        Expr::powi(g(), -1),
        Expr::powi(lame() + g(), -1),
        Expr::powi(Expr::symbol(Name::GAP), -3),
    ]);
    r.facts = vec![
        Fact::new(
            "first_order_pressure",
            "First-order pressure",
            Statement::new(Name::lhs("p₁", "p_1"), pi_times_expr(&f.pressure1)),
        )
        .with_remark(format!(
            "p₁ is {} at the contact (p₁(0) = {}) and integrates to {}",
            if f.pressure1.value_at_origin().is_negative() { "negative" } else { "positive" },
            PiMultiple::new(f.pressure1.value_at_origin(), f.pi_power).to_text(),
            f.lift1.to_text()
        )),
        Fact::new(
            "first_order_lift",
            "First-order lift",
            Statement::new(Name::lhs("L₁", "L_1"), l1.to_expr()),
        ),
        Fact::new(
            "lift3_of_y",
            "Third-order lift as a function of Y",
            Statement::new(
                Name::lhs("L₃(Y)", "L_3(Y)"),
                Expr::symbol(intercept_symbol)
                    + slope.to_expr() * Expr::call(Function::Log, Expr::symbol(Name::Y)),
            ),
        )
        .with_remark(format!(
            "a = {:.10} ± {:.1e}; at Y = {}: L₃ = {:.10} ± {:.1e}. L₃ is exactly linear in log Y (log Y enters only through the constant η²L₁ log Y in h₂); the exact slope −3L₁² = {} = {:.12} is {} by the spectral values, slope {:.12}. The intercept a = L₃(1) is numeric",
            intercept.value(),
            intercept.error(),
            crate::export::number(s.y),
            s.lift3.value(),
            s.lift3.error(),
            slope.to_text(),
            slope.to_f64(),
            if (s.slope_numeric - slope.to_f64()).abs() < 1e-8 * slope.to_f64().abs() { "confirmed" } else { "NOT confirmed" },
            s.slope_numeric
        )),
        Fact::new(
            "dimensional_lift",
            "Dimensional lift per unit length, leading order",
            Statement::new(Name::lhs("L", "L"), dimensional),
        )
        .with_remark(format!(
            "lift = p₀ l_c η L₁ with p₀ l_c = 2μVR/h₀ and η of eq. (5.5) gives the prefactor {}; for a body spinning at Ω (rolling sense) V stands for V + ΩR, the sum of the surface speeds (the paper's V − ωR is a slip: derivations/forces.md)",
            dim_coeff.to_text(),
        )),
    ];
    let wavenumber = &s.lift1_wavenumber;
    let table = Check::against(
        Claim::exact(
            "Table 1, half-space",
            "L = (3π²/8) μ²V²(λ + 2G)R²/(G(λ + G)h₀³): the prefactor 3π²/8",
            3.0 * std::f64::consts::PI.powi(2) / 8.0,
        ),
        super::exact_value(dim_coeff.to_f64()),
    );
    // The table's number is the dimensionless L₁ itself: explained, if so.
    let is_l1 = Check::against(table.claim.clone(), super::exact_value(l1.to_f64())).agrees();
    let table = if is_l1 {
        table.explained_as_slip(format!(
            "3π²/8 is the dimensionless L₁ = {}, put in place of the dimensional prefactor {}",
            l1.to_text(),
            dim_coeff.to_text()
        ))
    } else {
        table
    };
    r.checks = vec![
        gap1_against_paper(f),
        pressure1_against_paper(f),
        Check::against(
            Claim::exact("§5", "L₁ = 3π²/8", 3.0 * std::f64::consts::PI.powi(2) / 8.0),
            super::exact_value(l1.to_f64()),
        ),
        Check::against(
            Claim {
                source: "wavenumber engine".into(),
                statement: "L₁ = (π/2)∫₀^∞ k⁴e^(−2k)(2π/k) dk, by quadrature".into(),
                value: wavenumber.value(),
                precision: wavenumber.error(),
            },
            super::exact_value(l1.to_f64()),
        )
        .with_evidence(wavenumber.method().to_string()),
        Check::against(
            Claim::exact(
                "§5 text",
                "L = (3π/8) μ²V²(λ + 2G)R²/(G(λ + G)h₀³): the prefactor 3π/8",
                3.0 * std::f64::consts::PI / 8.0,
            ),
            super::exact_value(dim_coeff.to_f64()),
        ),
        table,
    ];
    r.records = vec![Record {
        key: "third_order",
        title: format!("Third order at Y = {}", crate::export::number(s.y)),
        fields: vec![
            (
                Column::new("L3", "L₃(Y)", "L_3(Y)"),
                Cell::Estimate(s.lift3.clone()),
            ),
            (
                Column::new("intercept", "a = L₃(1)", "a = L_3(1)"),
                Cell::Estimate(intercept.clone()),
            ),
            (
                Column::new(
                    "log_y_slope",
                    "∂L₃/∂log Y = −3L₁²",
                    "\\partial L_3/\\partial\\log Y",
                ),
                Cell::Value(slope.to_f64()),
            ),
            (Column::new("log_y", "log Y", "\\log Y"), Cell::Value(ly)),
        ],
    }];
    let eta_peak = (l1.to_f64() / (-3.0 * s.lift3.value())).sqrt();
    r.notes = vec![
        format!("L₂ = 0 and C₁ = 0 are forced by the symmetry x → −x, η → −η; on the spectral grid |L₂| = {:.1e}", s.lift2_grid.abs()),
        if s.lift3.value() < 0.0 {
            format!("the truncated series L₁η + L₃η³ peaks at η = √(L₁/(−3L₃)) = {eta_peak:.4} for Y = {}; the paper's maximum at η = 0.25 (Y = 1000) comes from its full nonlinear solution, which the two-term series does not reach", crate::export::number(s.y))
        } else {
            "L₃ > 0 at this Y: the truncated series has no maximum".into()
        },
        "Y enters only from order η² on, through ∫p₁ = L₁ ≠ 0".into(),
    ];
    r
}

/// The maximum of the lift over η by full nonlinear solves (`--maximum`, computed by
/// [`slider_maximum`](crate::study::slider_maximum::slider_maximum)), added to the report as the
/// record `maximum`, a note, and at Y = 1000 a check against the paper's η_max = 0.25.
pub fn add_maximum(r: &mut Report, y: f64, m: &crate::study::slider_maximum::SliderMaximum) {
    let [coarse, fine] = crate::study::slider_maximum::GRIDS;
    r.records.push(Record {
        key: "maximum",
        title: "Maximum of the lift (full nonlinear solve, no expansion in η)".into(),
        fields: vec![
            (
                Column::new("eta", "η_max", "\\eta_{\\max}"),
                Cell::Estimate(m.eta.clone()),
            ),
            (
                Column::new("lift", "L_max", "L_{\\max}"),
                Cell::Estimate(m.lift.clone()),
            ),
            (
                Column::new("curvature", "d²L/dη²", "d^2L/d\\eta^2"),
                Cell::Estimate(m.curvature.clone()),
            ),
        ],
    });
    r.notes.push(format!(
        "maximum of L(η) by Newton solves of the full equation (Fourier in θ = arctan x, continuation in η, Brent's method on dL/dη = 0), on {coarse} and {fine} nodes: η_max = {:.7} ± {:.1e} ({coarse} nodes: {:.7}), L_max = {:.10} ± {:.1e}",
        m.eta.value(),
        m.eta.error(),
        m.eta_coarse,
        m.lift.value(),
        m.lift.error()
    ));
    if (y - 1000.0).abs() < 1e-9 {
        r.checks.push(Check::against(
            Claim::rounded("§5", "η_max = 0.25 at Y = 1000", 0.25, 2),
            m.eta.clone(),
        ));
    }
}

/// Adds the `--forces` series to [`report`]: the half-space is symmetric, so $F_1 = I_1 = 0$
/// and $A_k = 0$ (the identity), and drag and torque leave their rigid values at $\eta^2$, from
/// the grid engine's $F_2$, $I_2$ ([`crate::numeric::slider::slider_loads2`]).
pub fn add_forces(
    r: &mut Report,
    s: &SoftSlider,
    request: &crate::scene::material::ForcesRequest,
) -> Result<(), crate::forces::ForcesError> {
    use crate::scene::material::{force_series, forces_note, with_rigid};
    use crate::value::Estimate;
    let zero = || Estimate::bound(0.0, 0.0, "exact: zero for a symmetric kernel");
    let [f2, i2] = crate::numeric::slider::slider_loads2(s.y.ln());
    let m = with_rigid(&[(zero(), zero(), zero()), (f2, i2, zero())]);
    r.series.extend(force_series(&m, request, "\\eta")?);
    r.notes.push(forces_note(&m));
    Ok(())
}
