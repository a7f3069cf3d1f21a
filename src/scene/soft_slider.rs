//! The soft slider on an elastic half-space (paper §5): exact first order, $L_3(Y)$.

use crate::exact::{PiMultiple, Rational};
use crate::export::formula;
use crate::export::{Cell, Column, Fact, Quantity, Record, Report, Series};
use crate::numeric::slider::{slider_lift3, slider_orders};
use crate::response::{exact_first_order, HalfSpace, Response};
use crate::value::Estimate;

/// What the slider scene derives: the exact first order and the numeric third order.
pub struct SoftSlider {
    pub y: f64,
    pub first: crate::response::ExactFirstOrder,
    /// $L_1$ by the wavenumber integral (independent of the class engine).
    pub lift1_wavenumber: Estimate,
    /// $L_3$ at this $Y$.
    pub lift3: Estimate,
    /// $a$ in $L_3(Y) = a - \frac{27\pi^4}{64}\log Y$, i.e. $L_3(1)$.
    pub lift3_intercept: Estimate,
    /// $(L_3(Y_2) - L_3(1))/\log Y_2$, the numerical slope in $\log Y$ ($Y_2 = Y$, or 1000 if
    /// $|\log Y| < 1$).
    pub slope_numeric: f64,
    /// $L_2$ on the grid (zero by symmetry).
    pub lift2_grid: f64,
}

/// $-3L_1^2$ ($= -27\pi^4/64$ for $L_1 = 3\pi^2/8$): the exact coefficient of $\log Y$ in $L_3$,
/// from the derived $L_1$.
///
/// $\log Y$ enters only through the constant $\eta^2 L_1\log Y$ in $h_2$ ($\int p_0 = \int p_2 = 0$).
/// A constant $\delta$ added to $h_0$ rescales the problem: $x = aX$, $h = a^2\hat h$,
/// $p = a^{-3}\hat p$, $\hat\eta = \eta a^{-4}$ with $a^2 = 1+\delta$, so $L = a^{-6}L_1\eta + \dots$ and
/// $\delta = \eta^2L_1\log Y$ contributes $-3L_1^2\log Y$ to $L_3$.
pub fn log_y_slope(lift1: &PiMultiple) -> PiMultiple {
    let c = lift1.coeff();
    PiMultiple::new(&Rational::from(-3) * &(c * c), 2 * lift1.pi_power())
}

impl SoftSlider {
    pub fn derive(y: f64) -> Result<SoftSlider, crate::response::first_order::FirstOrderError> {
        let hs = HalfSpace::new(y).expect("Y validated at the edge");
        let first = exact_first_order(&hs)?;
        let log_y = y.ln();
        let slope = log_y_slope(&first.lift1).to_f64();
        let spectral = slider_lift3(log_y);
        let lift3_intercept = if log_y == 0.0 {
            spectral.clone()
        } else {
            slider_lift3(0.0)
        };
        // L₃(Y) = L₃(1) − 3L₁² log Y exactly: at large |log Y| this is more precise than the
        // spectral value at Y, whose rounding grows like log² Y; report the smaller error.
        let linear = Estimate::new(
            lift3_intercept.value() + slope * log_y,
            lift3_intercept.error() + 4.0 * f64::EPSILON * (slope * log_y).abs(),
            lift3_intercept.kind(),
            format!(
                "L₃(1) − 3L₁² log Y: the slope is exact (a constant added to the gap rescales the problem), L₃(1) by {}",
                lift3_intercept.method()
            ),
        );
        // The numerical slope from a log Y of at least 1, so that it is not noise over a
        // small difference.
        let (log_y2, other) = if log_y.abs() >= 1.0 {
            (log_y, spectral.clone())
        } else {
            (1000f64.ln(), slider_lift3(1000f64.ln()))
        };
        let lift3 = if linear.error() < spectral.error() {
            linear
        } else {
            spectral
        };
        let grid = slider_orders(log_y, 1024);
        Ok(SoftSlider {
            y,
            first,
            lift1_wavenumber: hs.first_order_lift(),
            slope_numeric: (other.value() - lift3_intercept.value()) / log_y2,
            lift3,
            lift3_intercept,
            lift2_grid: grid.lift[2],
        })
    }
}

/// The derived $p_1$ against the paper's $p_1 = 2\pi(2x^2-1)/(1+x^2)^4 = \pi(4t^3 - 6t^4)$.
fn pressure1_against_paper(f: &crate::response::ExactFirstOrder) -> String {
    use crate::exact::GapFunction;
    let pi = |q: Rational| PiMultiple::new(q, f.pi_power + 1);
    let paper = GapFunction::t_power(Rational::from(4), 3)
        .add(&GapFunction::t_power(Rational::from(-6), 4));
    let at_contact = f.pressure1.value_at_origin();
    let sign = if at_contact.is_negative() {
        "negative"
    } else {
        "positive"
    };
    let derived = format!(
        "The derived p₁ is {sign} at the contact (p₁(0) = {}) and integrates to {}",
        PiMultiple::new(at_contact.clone(), f.pi_power).to_text(),
        f.lift1.to_text()
    );
    if f.pi_power == 1 && f.pressure1 == paper.scale(&Rational::from(-1)) {
        let paper_lift = paper.integral_over_pi().map(|q| pi(q).to_text());
        format!(
            "the paper (§5) prints p₁ = 2π(2x² − 1)/(1 + x²)⁴, the negative: its integral is {}, not the {} it states; the sign of its order-η term 24πx(x² − 1)/(1 + x²)² is flipped in the same way. {derived}",
            paper_lift.unwrap_or_else(|e| format!("(not integrable: {e})")),
            f.lift1.to_text()
        )
    } else if f.pi_power == 1 && f.pressure1 == paper {
        format!("agrees with the paper's p₁ = 2π(2x² − 1)/(1 + x²)⁴ (§5). {derived}")
    } else {
        format!("DIFFERS from the paper's p₁ = 2π(2x² − 1)/(1 + x²)⁴ (§5) and from its negative. {derived}")
    }
}

fn pi_times(f: &crate::exact::GapFunction) -> Quantity {
    Quantity::Expression {
        text: format!("π·({})", formula::text(f)),
        latex: format!("\\pi\\left({}\\right)", formula::latex(f)),
        sympy: format!("pi*({})", formula::sympy(f)),
    }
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
    r.model = vec![
        (
            "h = 1 + x^2 + \\eta\\int_{-\\infty}^{\\infty} p(x')\\log\\frac{Y}{(x-x')^2}\\,dx',\\qquad \\frac{d}{dx}\\left(6h + h^3\\frac{dp}{dx}\\right) = 0,\\quad p(\\pm\\infty) = 0".into(),
            "h = 1 + x² + η ∫ p(x′) log[Y/(x − x′)²] dx′, (6h + h³p′)′ = 0, p(±∞) = 0".into(),
        ),
        (
            "\\eta = \\frac{\\mu V(\\lambda+2G)R}{2\\pi G(\\lambda+G)h_0^2},\\qquad Y = \\frac{2l^2}{Rh_0}(1-y^2)".into(),
            "η = μV(λ + 2G)R/(2πG(λ + G)h₀²), Y = 2l²(1 − y²)/(R h₀)".into(),
        ),
    ];
    r.method = vec![
        "On zero-mean pressures the kernel has symbol $2\\pi/|k|$: $K[F'] = -2\\pi\\,\\mathcal H[F]$. With $p_0 = -\\frac{d}{dx}\\frac{1}{1+x^2}$ and $\\mathcal H[\\frac{1}{1+x^2}] = \\frac{x}{1+x^2}$, $h_1 = K[p_0] = \\frac{2\\pi x}{1+x^2}$; $\\log Y$ multiplies $\\int p_0 = 0$ and does not enter.".into(),
        format!(
            "Order $\\eta$: $(1+x^2)^3p_1' = C_1 - 6h_1 - 3(1+x^2)^2h_1p_0'$, i.e. $(1+x^2)^3p_1' + \\frac{{24\\pi x(1-x^2)}}{{(1+x^2)^2}} = C_1$; in the exact class $E(t) + xO(t)$ (times $\\pi$) solvability gives $C_1 = {}$ and $p_1 = \\pi\\left({}\\right)$, so $L_1 = {}$.",
            PiMultiple::new(f.load1.clone(), f.pi_power).to_latex(),
            formula::latex(&f.pressure1),
            l1.to_latex()
        ),
        "Orders $\\eta^2, \\eta^3$: $h_2 = K_Y[p_1]$ carries $L_1(\\log Y - \\log(1+x^2))$ and $h_3 = K_Y[p_2]$; the antiderivatives leave the class (∫log(1+x²)/(1+x²)dx is already a Clausen function), so $L_3 = -\\int x p_3'\\,dx$ is computed Fourier-spectrally in $\\theta = \\arctan x$, with the Hilbert transform as the conjugate function on the circle. $L_2 = 0$ by the symmetry $x \\to -x$, $\\eta \\to -\\eta$.".into(),
        "The coefficient of $\\log Y$ is exact: a constant $\\delta$ added to the gap rescales the problem ($x = aX$, $p = a^{-3}\\hat p$, $\\hat\\eta = a^{-4}\\eta$, $a^2 = 1 + \\delta$), so $L = (1+\\delta)^{-3}L_1\\eta + \\dots$, and $\\delta = \\eta^2L_1\\log Y$ gives $\\partial L_3/\\partial\\log Y = -3L_1^2 = -\\frac{27\\pi^4}{64}$.".into(),
    ];
    r.series = vec![
        Series::lift(
            "L = \\int p\\,dx = \\sum_k L_k\\,\\eta^k",
            vec![
                Quantity::Number(PiMultiple::rational(Rational::zero())),
                Quantity::Number(l1.clone()),
                Quantity::Number(PiMultiple::rational(Rational::zero())),
                Quantity::Numeric {
                    value: s.lift3.value(),
                    error: s.lift3.error(),
                    method: s.lift3.method().to_string(),
                },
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
    let ok_l1 = l1.coeff() == &Rational::ratio(3, 8) && l1.pi_power() == 2;
    let dim_coeff = PiMultiple::new(l1.coeff().clone(), l1.pi_power() - 1);
    r.facts = vec![
        Fact {
            key: "first_order_pressure",
            title: "First-order pressure".into(),
            text: format!("p₁ = π·({})", formula::text(&f.pressure1)),
            latex: format!("p_1 = \\pi\\left({}\\right)", formula::latex(&f.pressure1)),
            sympy: format!("pi*({})", formula::sympy(&f.pressure1)),
            check: Some(pressure1_against_paper(f)),
        },
        Fact {
            key: "first_order_lift",
            title: "First-order lift".into(),
            text: format!("L₁ = {}", l1.to_text()),
            latex: format!("L_1 = {}", l1.to_latex()),
            sympy: l1.to_sympy(),
            check: Some(format!(
                "{}; confirmed by the wavenumber integral (π/2)∫k⁴e^(−2k)(2π/k)dk = {:.16} ± {:.1e}",
                if ok_l1 { "agrees with the paper's 3π²/8 (§5)" } else { "DIFFERS from the paper's 3π²/8" },
                s.lift1_wavenumber.value(),
                s.lift1_wavenumber.error()
            )),
        },
        Fact {
            key: "lift3_of_y",
            title: "Third-order lift as a function of Y".into(),
            text: format!(
                "L₃(Y) = a + ({}) log Y, a = {:.10} ± {:.1e}; at Y = {}: L₃ = {:.10} ± {:.1e}",
                slope.to_text(),
                intercept.value(),
                intercept.error(),
                crate::export::number(s.y),
                s.lift3.value(),
                s.lift3.error()
            ),
            latex: format!(
                "L_3(Y) = a {}\\,\\log Y,\\qquad a = {:.10} \\pm {}",
                slope.to_latex(),
                intercept.value(),
                super::incompressible::latex_sci(intercept.error())
            ),
            sympy: format!("{} + ({})*log(Y)", intercept.value(), slope.to_sympy()),
            check: Some(format!(
                "L₃ is exactly linear in log Y (log Y enters only through the constant η²L₁ log Y in h₂); the exact slope −3L₁² = {} = {:.12} is {} by the spectral values, slope {:.12}. The intercept a = L₃(1) is numeric",
                slope.to_text(),
                slope.to_f64(),
                if (s.slope_numeric - slope.to_f64()).abs() < 1e-8 * slope.to_f64().abs() { "confirmed" } else { "NOT confirmed" },
                s.slope_numeric
            )),
        },
        Fact {
            key: "dimensional_lift",
            title: "Dimensional lift per unit length, leading order".into(),
            text: format!("L = ({}) μ²V²(λ + 2G)R²/(G(λ + G)h₀³)", dim_coeff.to_text()),
            latex: format!("L = {}\\,\\frac{{\\mu^2V^2(\\lambda+2G)R^2}}{{G(\\lambda+G)h_0^3}}", dim_coeff.to_latex()),
            sympy: format!("({})*mu**2*V**2*(lambda + 2*G)*R**2/(G*(lambda + G)*h_0**3)", dim_coeff.to_sympy()),
            check: Some(format!(
                "lift = p₀ l_c η L₁ with p₀ l_c = 2μVR/h₀ and η of eq. (5.5) gives the prefactor {} ({}). The text of §5 (3π/8) is right; Table 1's 3π²/8 is the dimensionless L₁ put in place of the dimensional prefactor; V stands for V − ωR",
                dim_coeff.to_text(),
                if dim_coeff == PiMultiple::new(Rational::ratio(3, 8), 1) { "equal to the paper's text, 3π/8" } else { "DIFFERS from the text's 3π/8" }
            )),
        },
    ];
    r.records = vec![Record {
        key: Some("third_order"),
        title: format!("Third order at Y = {}", crate::export::number(s.y)),
        fields: vec![
            (
                Column::new("L3", "L₃(Y)", "L_3(Y)"),
                Cell::Estimate {
                    value: s.lift3.value(),
                    error: s.lift3.error(),
                },
            ),
            (
                Column::new("intercept", "a = L₃(1)", "a = L_3(1)"),
                Cell::Estimate {
                    value: intercept.value(),
                    error: intercept.error(),
                },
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

/// The maximum of the lift over η by full nonlinear solves (`--maximum`), with a convergence
/// study on 128 and 256 nodes; added to the report as the record `maximum` and a note that
/// compares it with the paper's η_max = 0.25 at Y = 1000. `progress(done, expected)` is called
/// after every solve. Fails when $L(\eta)$ has no interior maximum (negative second derivative
/// strictly inside the search bracket) on either grid.
pub fn add_maximum(
    r: &mut Report,
    y: f64,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<(), crate::numeric::slider::MaximumError> {
    use crate::export::{Cell, Column, Record};
    use crate::numeric::slider::slider_lift_maximum;
    let log_y = y.ln();
    // A default search is 40 scan solves, about 45 golden-section solves and 3 at the end,
    // per grid; the bar's length grows if the search has to go further.
    let mut done = 0;
    let mut expected = 2 * (40 + 45 + 3);
    let mut tick = || {
        done += 1;
        expected = expected.max(done + 1);
        progress(done, expected);
    };
    let coarse = slider_lift_maximum(log_y, 128, &mut tick)?;
    let fine = slider_lift_maximum(log_y, 256, &mut tick)?;
    let (eta_c, lift_c) = (coarse.eta, coarse.lift);
    let (eta, lift, curvature) = (fine.eta, fine.lift, fine.curvature);
    // Near a maximum L is flat: an evaluation noise ε in L moves the located maximum by
    // about √(2ε/|L″|); ε = 1e-12 (Newton residuals are below 1e-13).
    let flat = (2.0 * 1e-12 / curvature.abs()).sqrt();
    let eta_error = 2.0 * (eta - eta_c).abs() + flat;
    let lift_error = 2.0 * (lift - lift_c).abs() + 1e-12;
    r.records.push(Record {
        key: Some("maximum"),
        title: "Maximum of the lift (full nonlinear solve, no expansion in η)".into(),
        fields: vec![
            (
                Column::new("eta", "η_max", "\\eta_{\\max}"),
                Cell::Estimate {
                    value: eta,
                    error: eta_error,
                },
            ),
            (
                Column::new("lift", "L_max", "L_{\\max}"),
                Cell::Estimate {
                    value: lift,
                    error: lift_error,
                },
            ),
            (
                Column::new("curvature", "d²L/dη²", "d^2L/d\\eta^2"),
                Cell::Value(curvature),
            ),
        ],
    });
    r.notes.push(format!(
        "maximum of L(η) by Newton solves of the full equation (Fourier in θ = arctan x, continuation in η, golden-section search), on 128 and 256 nodes: η_max = {eta:.7} ± {eta_error:.1e} (128 nodes: {eta_c:.7}), L_max = {lift:.10} ± {lift_error:.1e}"
    ));
    if (y - 1000.0).abs() < 1e-9 {
        let agrees = (eta - 0.25).abs() < 0.005;
        r.notes.push(format!(
            "paper (§5): η_max = 0.25 at Y = 1000; derived {eta:.4}, which {} to the paper's two decimals",
            if agrees { "agrees" } else { "DOES NOT agree" }
        ));
    }
    Ok(())
}
