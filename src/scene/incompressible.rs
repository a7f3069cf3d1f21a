//! The bonded incompressible layer (paper §6): $C_i(\zeta)$, its two limits, and sweeps.

use crate::exact::{PiMultiple, Rational};
use crate::export::plot::{Curve, CurveStyle, Plot};
use crate::export::{Cell, Column, Fact, Quantity, Record, Report, Series, Statement, Table};
use crate::notation::{Expr, Function, Symbol as Name};
use crate::response::incompressible::{thick_moment, thin_series, BelowDoubleRange};
use crate::response::IncompressibleLayer;
use crate::value::{Check, Claim, Estimate};
use std::f64::consts::PI;

use super::half_space_lift1_value as half_space;

/// The limits that every report prints: exact thin coefficients and the thick coefficient.
struct Limits {
    thin: Vec<Rational>,
    /// $c = m_3/6$ in $C_i = \frac{3\pi^2}{8}(1 - c/\zeta^4)$.
    thick: Estimate,
    /// $m_4$, for the next thick term $+\frac{\pi^2}{16}m_4/\zeta^5$.
    m4: Estimate,
}

impl Limits {
    fn new() -> Limits {
        let m3 = thick_moment(3);
        Limits {
            thin: thin_series(2),
            thick: Estimate::new(m3.value() / 6.0, m3.error() / 6.0, m3.kind(), m3.method()),
            m4: thick_moment(4),
        }
    }
    /// The asymptote where its first correction is below half (else `None`): the thin law
    /// for $|a_1/a_0|\zeta^2 < 1/2$, the thick law for $c/\zeta^4 < 1/2$.
    fn thin_cell(&self, z: f64) -> Cell {
        let next = (self.thin[1].to_f64() / self.thin[0].to_f64()).abs() * z * z;
        if next < 0.5 {
            Cell::Value(self.thin_at(z))
        } else {
            Cell::Absent
        }
    }
    fn thick_cell(&self, z: f64) -> Cell {
        if self.thick.value() / z.powi(4) < 0.5 {
            Cell::Value(self.thick_at(z))
        } else {
            Cell::Absent
        }
    }
    fn thin_at(&self, z: f64) -> f64 {
        PI * PI * self.thin[0].to_f64() * z.powi(3)
    }
    /// The thin law's coefficient $a_0$ in $C_i \sim a_0\zeta^3$ (computed: $15\pi^2/4$).
    fn thin_coefficient(&self) -> PiMultiple {
        PiMultiple::new(self.thin[0].clone(), 2)
    }
    /// `(15π²/4) ζ³`, from the computed coefficient.
    fn thin_label(&self) -> String {
        format!("({}) ζ³", self.thin_coefficient().to_text())
    }
    fn thin_label_latex(&self) -> String {
        format!("{}\\,\\zeta^3", self.thin_coefficient().to_latex())
    }
    fn thick_at(&self, z: f64) -> f64 {
        half_space() * (1.0 - self.thick.value() / z.powi(4))
    }
}

fn coefficient(zeta: f64) -> Estimate {
    IncompressibleLayer::new(zeta)
        .expect("ζ validated at the edge")
        .lift_coefficient()
}

fn model() -> Vec<(String, String)> {
    use super::model::{self as m, sym};
    let k = || Expr::abs(sym(Name::K));
    let zeta = || sym(Name::ZETA);
    let two_zeta_k = || Expr::product([Expr::int(2), zeta(), k()]);
    let kernel = Name::fixed(
        "K_ζ[p]",
        "K_\\zeta[p]",
        "K_zeta_p",
        "the layer's response to the pressure",
    );
    let kernel_hat = Name::fixed(
        "K̂_ζ[p](k)",
        "\\widehat{K_\\zeta[p]}(k)",
        "K_zeta_p_hat",
        "its Fourier transform",
    );
    let symbol = Expr::product([
        Expr::int(2),
        Expr::Pi,
        Expr::powi(k(), -1),
        Expr::call(Function::Sinh, two_zeta_k()) - two_zeta_k(),
        Expr::powi(
            Expr::one()
                + Expr::product([
                    Expr::int(2),
                    Expr::powi(zeta(), 2),
                    Expr::powi(sym(Name::K), 2),
                ])
                + Expr::call(Function::Cosh, two_zeta_k()),
            -1,
        ),
        sym(m::P_HAT),
    ]);
    let s = |n: Name| sym(n);
    m::layer(
        kernel,
        kernel_hat,
        symbol,
        vec![],
        Expr::product([
            s(Name::VISCOSITY),
            s(Name::SPEED),
            s(Name::RADIUS),
            Expr::ratio(1, 2),
            Expr::powi(Expr::Pi, -1),
            Expr::powi(s(Name::SHEAR_MODULUS), -1),
            Expr::powi(s(Name::GAP), -2),
        ]),
    )
}

fn method() -> Vec<String> {
    vec![
        "The first-order lift of any linear response is $L_1 = \\int W\\,K[p_0]\\,dx$ with $W = 12x(1-x^2)/(1+x^2)^4$ (integrate $h^3p' = C - 6h$ by parts at order $\\eta$); Parseval with $\\hat p_0 = -i\\pi k e^{-|k|}$, $\\hat W = -\\frac{i\\pi}{2}k^3e^{-|k|}$ gives $L_1 = \\frac\\pi2\\int_0^\\infty k^4e^{-2k}\\hat K(k)\\,dk$, which reproduces $3\\pi/8$ ($\\hat K = 1$) and $3\\pi^2/8$ ($\\hat K = 2\\pi/|k|$).".into(),
        "Here $C_i(\\zeta) = \\pi^2\\int_0^\\infty k^3e^{-2k}\\varphi(2\\zeta k)\\,dk$ with $\\varphi(u) = (\\sinh u - u)/(1 + u^2/2 + \\cosh u)$, evaluated by a series for $u < 2$ (no cancellation in $\\sinh u - u$) and in $e^{-u}$-scaled form beyond (no overflow), and integrated by composite Gauss–Legendre on panels doubling from $k = 1/(8\\zeta)$; the error is estimated by the 40- against 20-point change plus a bound on the tail ($0 \\le \\varphi(u) \\le \\min(1, u^3/12)$, so that it stays relative for thin layers). Below $\\zeta = 10^{-100}$, $C_i < 4\\cdot10^{-299}$ and the quadrature's values underflow: no value is given.".into(),
        "Thin layer: $\\varphi(u) = \\sum_j c_j u^{2j+3}$ with rational $c_j$ gives $C_i \\sim \\pi^2\\sum_j c_j\\frac{(2j+6)!}{16}\\zeta^{2j+3}$ (asymptotic: $\\varphi$ has poles at $u = \\pm1.478i$). Thick layer: with $u = 2\\zeta k$, $C_i - \\frac{3\\pi^2}{8} = -\\frac{\\pi^2}{16\\zeta^4}\\int_0^\\infty u^3e^{-u/\\zeta}[1 - \\varphi(u)]\\,du$, so $C_i \\sim \\frac{3\\pi^2}{8} - \\frac{\\pi^2}{16}\\left(\\frac{m_3}{\\zeta^4} - \\frac{m_4}{\\zeta^5} + \\dots\\right)$ with $m_n = \\int_0^\\infty u^n[1-\\varphi(u)]\\,du$.".into(),
    ]
}

fn limit_facts(l: &Limits) -> Vec<Fact> {
    let a0 = PiMultiple::new(l.thin[0].clone(), 2);
    let a1 = PiMultiple::new(-&l.thin[1], 2);
    let z_small = 1e-3;
    let ratio = coefficient(z_small).value() / l.thin_at(z_small);
    let z_big = 1e3;
    let big = coefficient(z_big);
    let z_mid = 100.0;
    let mid = coefficient(z_mid);
    let measured = (1.0 - mid.value() / half_space()) * z_mid.powi(4);
    let zeta = || Expr::symbol(Name::ZETA);
    let c = Name::new(
        "c",
        "c",
        "c_4",
        format!(
            "c = m_3/6 = {:.12} ± {:.1e} ({}), numeric",
            l.thick.value(),
            l.thick.error(),
            l.thick.kind().word()
        ),
    );
    let m4 = Name::new(
        "m₄",
        "m_4",
        "m_4",
        format!(
            "m_4 = {:.10} ± {:.1e} ({}), numeric",
            l.m4.value(),
            l.m4.error(),
            l.m4.kind().word()
        ),
    );
    vec![
        Fact::new(
            "thin_limit",
            "Thin layer, ζ → 0 (geometric stiffening)",
            Statement::new(
                ci(),
                a0.to_expr() * Expr::powi(zeta(), 3) - a1.to_expr() * Expr::powi(zeta(), 5)
                    + Expr::order(Expr::powi(zeta(), 7)),
            ),
        )
        .with_remark(format!(
            "C_i(10⁻³)/(({a0})·10⁻⁹) = {ratio:.8}. The paper (§6) writes lim_(ζ→∞) C_i ~ ζ³: the ζ³ law holds as ζ → 0 (thin layer), with coefficient {a0}; it is the thin incompressible limit h = 1 + x² − (4π/3)ζ³η p″",
            a0 = a0.to_text()
        )),
        Fact::new(
            "thick_limit",
            "Thick layer, ζ → ∞ (half-space)",
            Statement::new(
                ci(),
                Expr::product([
                    Expr::ratio(3, 8),
                    Expr::powi(Expr::Pi, 2),
                    Expr::one() - Expr::symbol(c.clone()) * Expr::powi(zeta(), -4),
                ]) + Expr::product([
                    Expr::ratio(1, 16),
                    Expr::powi(Expr::Pi, 2),
                    Expr::symbol(m4.clone()),
                    Expr::powi(zeta(), -5),
                ]) + Expr::order(Expr::powi(zeta(), -6)),
            ),
        )
        .with_remark(format!(
            "c = m₃/6 = {:.12} ± {:.1e}, m₄ = {:.10} ± {:.1e} ({}); C_i(10³) = {:.12} against the half-space L₁ = {} = {:.12}; at ζ = 100, (1 − C_i/L₁)·ζ⁴ = {measured:.4}",
            l.thick.value(),
            l.thick.error(),
            l.m4.value(),
            l.m4.error(),
            l.thick.kind().word(),
            big.value(),
            super::half_space_lift1().to_text(),
            half_space(),
        )),
    ]
}

/// The paper's thick-layer coefficient and its dimensional prefactor, checked.
fn paper_checks(l: &Limits) -> Vec<Check> {
    // The paper's kernel approximation (1 + u²/2 + cosh u → e^u/2, e^(−u) dropped) turns
    // 1 − φ(u) into 2(1 + u + u²/2)e^(−u), whose m₃/6 is 2(3! + 4! + 5!/2)/6.
    let approximated = 2.0 * (6.0 + 24.0 + 120.0 / 2.0) / 6.0;
    let thick = Check::against(
        Claim::exact("§6", "C_i ~ (3π²/8)(1 − 30/ζ⁴): the coefficient 30", 30.0),
        l.thick.clone(),
    );
    let thick = if thick.claim.value == approximated {
        thick.explained_as_slip(format!("{approximated} is m₃/6 of the paper's approximated kernel (1 + u²/2 + cosh u replaced by e^u/2, e^(−u) dropped); the exact kernel gives m₃/6 = {:.4}. The paper also assigns this limit to ζ → 0; it is ζ → ∞", l.thick.value()))
    } else {
        thick
    };
    // lift = p₀ l_c η C_i with p₀ l_c = 2μVR/h₀ and η = μVR/(2πG h₀²) (eq. 6.12).
    let ours = 2.0 / (2.0 * PI);
    let paper = 1.0 / (2.0 * PI);
    let dimensional = Check::against(
        Claim::exact(
            "§6 and Table 1",
            "L = (C_i(ζ)/(2π)) μ²V²R²/(G h₀³): the prefactor 1/(2π)",
            paper,
        ),
        super::exact_value(ours),
    );
    let dimensional = if ours / paper == 2.0 {
        dimensional.explained_as_slip(
            "a dropped factor 2: p₀ l_c = 2μVR/h₀ times η = μVR/(2πG h₀²) gives 1/π",
        )
    } else {
        dimensional
    };
    vec![thick, dimensional, thick_layer_limit(l), thin_layer_power()]
}

/// §6: "C(ζ) → 3π²/8, the result for an infinitely thick layer", from $C_i(10^3)$ and its
/// thick-layer correction $\frac{3\pi^2}{8} c/\zeta^4$ (an asymptotic estimate).
fn thick_layer_limit(l: &Limits) -> Check {
    let z = 1e3;
    let c = coefficient(z);
    let shift = half_space() * l.thick.value() / z.powi(4);
    let ours = Estimate::estimate(
        c.value() + shift,
        c.error() + shift,
        format!("{}; C_i(∞) from C_i(10³) + (3π²/8)c/ζ⁴", c.method()),
    );
    Check::against(
        Claim::exact(
            "§6",
            "C_i → 3π²/8, the infinitely thick layer",
            3.0 * PI * PI / 8.0,
        ),
        ours,
    )
    .with_evidence(
        "the paper writes the limit as ζ → 0; with its ζ = H_l/√(2h₀R) the thick layer is ζ → ∞",
    )
}

/// §6: "$\lim C_i(\zeta) \sim \zeta^3$" for the thin layer, as the local exponent
/// $d\ln C_i/d\ln\zeta$ between $\zeta = 10^{-3}$ and $2\cdot10^{-3}$; the error is its
/// change to the next pair plus the coefficients' relative errors.
fn thin_layer_power() -> Check {
    let exponent = |z: f64| {
        let (a, b) = (coefficient(z), coefficient(2.0 * z));
        let value = (b.value() / a.value()).ln() / 2f64.ln();
        (value, (a.relative_error() + b.relative_error()) / 2f64.ln())
    };
    let (e1, r1) = exponent(1e-3);
    let (e2, _) = exponent(2e-3);
    Check::against(
        Claim::exact("§6", "C_i ~ ζ³ for a thin layer: the exponent 3", 3.0),
        Estimate::estimate(
            e1,
            (e1 - e2).abs() + r1,
            "local exponent ln(C_i(2ζ)/C_i(ζ))/ln 2 at ζ = 10⁻³ (error: change to ζ = 2·10⁻³ plus the quadrature's relative errors)",
        ),
    )
    .with_evidence("the paper writes lim_(ζ→∞) C_i ~ ζ³; the ζ³ law is the thin layer's, ζ → 0")
}

/// $C_i(\zeta)$: the incompressible layer's first-order lift, numeric (the report's `lift`).
fn ci() -> Expr {
    Expr::symbol(Name::new(
        "C_i(ζ)",
        "C_i(\\zeta)",
        "C_i",
        "first-order lift coefficient C_i(zeta) of the incompressible layer, numeric (see lift)",
    ))
}

fn dimensional_fact() -> Fact {
    let s = |n: Name| Expr::symbol(n);
    Fact::new(
        "dimensional_lift",
        "Dimensional lift per unit length, leading order",
        Statement::new(
            Name::lhs("L", "L"),
            Expr::product([
                ci(),
                Expr::powi(Expr::Pi, -1),
                Expr::powi(s(Name::VISCOSITY), 2),
                Expr::powi(s(Name::SPEED), 2),
                Expr::powi(s(Name::RADIUS), 2),
                Expr::powi(s(Name::SHEAR_MODULUS), -1),
                Expr::powi(s(Name::GAP), -3),
            ]),
        ),
    )
    .with_remark("lift = p₀ l_c η C_i with p₀ l_c = 2μVR/h₀ and η = μVR/(2πG h₀²) (eq. 6.12); for a body spinning at Ω (rolling sense) V stands for V + ΩR, the sum of the surface speeds (the paper's V − ωR is a slip: derivations/forces.md)")
}

fn paper_notes() -> Vec<String> {
    vec![
        "the paper's figure caption for C_i writes ζ = √(h₀R)/H_l; the text's definition, used here, is ζ = H_l/√(2h₀R) (thick layers have large ζ)".into(),
        "the expansions in ζ are asymptotic, not convergent: the thin one has factorially growing coefficients (poles of φ at u = ±1.478i), the thick one comes from expanding e^(−u/ζ)".into(),
    ]
}

/// The report for `asym derive incompressible --zeta Z`.
pub fn report(zeta: f64) -> Result<Report, BelowDoubleRange> {
    let c = IncompressibleLayer::new(zeta)
        .expect("ζ validated at the edge")
        .checked_lift_coefficient()?;
    let l = Limits::new();
    let mut r = Report::new(
        "incompressible",
        "Bonded incompressible layer: h = 1 + x² + η K_ζ[p]",
    );
    r.parameters = vec![("zeta", serde_json::json!(zeta))];
    r.model = model();
    r.method = method();
    r.series = vec![Series::lift(
        "L = \\int p\\,dx = C_i(\\zeta)\\,\\eta + O(\\eta^2)",
        vec![
            Quantity::Number(PiMultiple::rational(Rational::zero())),
            Quantity::Estimate(c.clone()),
        ],
    )];
    r.facts = limit_facts(&l);
    r.facts.push(dimensional_fact());
    r.checks = paper_checks(&l);
    r.records = vec![Record {
        key: "asymptotes",
        title: format!("The two limits at ζ = {}", crate::export::number(zeta)),
        fields: vec![
            (
                Column::new("C_i", "C_i(ζ)", "C_i(\\zeta)"),
                Cell::Estimate(c.clone()),
            ),
            (
                Column::new("thin", l.thin_label(), l.thin_label_latex()),
                l.thin_cell(zeta),
            ),
            (
                Column::new(
                    "thick",
                    "(3π²/8)(1 − c/ζ⁴)",
                    "\\tfrac{3\\pi^2}{8}(1 - c/\\zeta^4)",
                ),
                l.thick_cell(zeta),
            ),
            (
                Column::new(
                    "half_space",
                    format!("half-space {}", super::half_space_lift1().to_text()),
                    format!(
                        "\\text{{half-space }}{}",
                        super::half_space_lift1().to_latex()
                    ),
                ),
                Cell::Value(half_space()),
            ),
        ],
    }];
    r.notes = paper_notes();
    r.notes
        .push("an asymptote is shown (—) only where its first correction is below one half".into());
    Ok(r)
}

/// The report for a sweep `--zeta A..B --points N`, and its plot.
pub fn sweep(points: &[f64]) -> Result<(Report, Plot), BelowDoubleRange> {
    let values: Vec<Estimate> = points
        .iter()
        .map(|&z| {
            IncompressibleLayer::new(z)
                .expect("ζ validated at the edge")
                .checked_lift_coefficient()
        })
        .collect::<Result<_, _>>()?;
    let l = Limits::new();
    let mut r = Report::new(
        "incompressible",
        "Bonded incompressible layer: C_i(ζ) over a range of ζ",
    );
    r.parameters = vec![("zeta", crate::export::range(points))];
    r.model = model();
    r.method = method();
    r.facts = limit_facts(&l);
    r.facts.push(dimensional_fact());
    r.checks = paper_checks(&l);
    r.tables = vec![Table {
        key: "sweep",
        title: "C_i(ζ) and its asymptotes".into(),
        columns: vec![
            Column::new("zeta", "ζ", "\\zeta"),
            Column::new("C_i", "C_i(ζ)", "C_i(\\zeta)"),
            Column::new("thin", l.thin_label(), l.thin_label_latex()),
            Column::new(
                "thick",
                "(3π²/8)(1−c/ζ⁴)",
                "\\tfrac{3\\pi^2}{8}(1-c/\\zeta^4)",
            ),
        ],
        rows: points
            .iter()
            .zip(&values)
            .map(|(&z, c)| {
                vec![
                    Cell::Value(z),
                    Cell::Estimate(c.clone()),
                    l.thin_cell(z),
                    l.thick_cell(z),
                ]
            })
            .collect(),
    }];
    r.notes = paper_notes();
    r.notes
        .push("an asymptote is shown (—) only where its first correction is below one half".into());
    r.notes.push(format!("each C_i carries its own error estimate (the `error` of its cell in JSON); the largest relative error estimate in this sweep is {:.1e}", values.iter().filter(|c| c.value() > 0.0).map(|c| c.error() / c.value()).fold(0.0, f64::max)));
    // Asymptotes drawn where they are within a factor 2 of the curve's scale.
    let plot = Plot {
        title: "Incompressible layer: first-order lift coefficient C_i(ζ)".into(),
        x_label: "ζ = H_l/√(2h₀R)".into(),
        y_label: "C_i".into(),
        x_log: true,
        y_log: true,
        curves: vec![
            Curve {
                label: "C_i(ζ)".into(),
                points: points
                    .iter()
                    .zip(&values)
                    .map(|(&z, c)| (z, c.value()))
                    .collect(),
                style: CurveStyle::Line,
            },
            Curve {
                label: format!("thin: {}", l.thin_label()),
                points: points
                    .iter()
                    .filter(|&&z| l.thin_at(z) < 2.0 * half_space())
                    .map(|&z| (z, l.thin_at(z)))
                    .collect(),
                style: CurveStyle::Dashed,
            },
            Curve {
                label: format!("thick: (3π²/8)(1 − {:.2}/ζ⁴)", l.thick.value()),
                points: points
                    .iter()
                    .filter(|&&z| l.thick_at(z) > 0.5 * half_space())
                    .map(|&z| (z, l.thick_at(z)))
                    .collect(),
                style: CurveStyle::Dashed,
            },
        ],
    };
    Ok((r, plot))
}

/// Why `--forces` gives no drag and torque for the layer.
#[derive(Debug, thiserror::Error)]
pub enum LayerForcesError {
    #[error(transparent)]
    Range(#[from] crate::response::incompressible::OutsideForcesRange),
    #[error(transparent)]
    Forces(#[from] crate::forces::ForcesError),
}

/// The layer's load moments through order 2: orders 0 (rigid) and 1 exact (the kernel is even,
/// so $F_1 = I_1 = A_1 = 0$, and $A_2 = 0$ by the symmetric-kernel identity), $F_2$, $I_2$ by
/// [`IncompressibleLayer::second_order_moments`].
pub fn load_moments(
    zeta: f64,
) -> Result<crate::forces::LoadMoments<Estimate>, crate::response::incompressible::OutsideForcesRange>
{
    let layer = IncompressibleLayer::new(zeta).expect("ζ validated at the edge");
    let [f2, i2, _a2] = layer.second_order_moments()?;
    let zero = || Estimate::bound(0.0, 0.0, "exact: the layer's kernel is even (symmetric)");
    Ok(crate::scene::material::with_rigid(&[
        (zero(), zero(), zero()),
        (f2, i2, zero()),
    ]))
}

/// `--forces`: the drag, axial torque and (on request) torque-free spin series through order 2.
pub fn add_forces(
    r: &mut Report,
    zeta: f64,
    request: &crate::scene::material::ForcesRequest,
) -> Result<(), LayerForcesError> {
    use crate::scene::material::{force_series, forces_note};
    let moments = load_moments(zeta)?;
    r.series.extend(force_series(&moments, request, "\\eta")?);
    r.notes.push(forces_note(&moments));
    Ok(())
}
