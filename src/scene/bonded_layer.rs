//! The bonded compressible layer: $C_b(\zeta, \nu)$ over the whole $(\zeta, \nu)$ plane, its three
//! limits (Winkler, incompressible, half-space), the crossover between the first two, and the
//! dimensional lift.

use crate::exact::{PiMultiple, Rational};
use crate::export::plot::{Curve, CurveStyle, Plot};
use crate::export::{Cell, Column, Fact, Quantity, Record, Report, Series, Statement, Table};
use crate::notation::{Expr, Function, Symbol as Name};
use crate::response::bonded_layer::{crossover, thick_moment, thin_series, BelowDoubleRange};
use crate::response::{BondedLayer, IncompressibleLayer};
use crate::value::Estimate;
use std::f64::consts::PI;

/// The most curves a plot over $\nu$ draws (one per Poisson ratio); more are thinned evenly.
const MAX_CURVES: usize = 10;

use super::half_space_lift1_value as half_space;

/// The exact Poisson ratio of a point: as typed for a single value, the `f64` itself (a dyadic
/// rational) for the points of a range.
fn exact_ratio(nu: f64) -> Rational {
    Rational::from_f64_exact(nu)
}

/// What every report states about one Poisson ratio's limits.
struct Limits {
    nu: Rational,
    /// $a_0, a_1, a_2$ of $C_b \sim \pi^2\sum_j a_j\zeta^{2j+1}$.
    thin: Vec<Rational>,
    crossover: Option<f64>,
    /// $c = m_3/6$ in $C_b \sim \frac{3\pi^2}{8}(1 - c/\zeta^4)$.
    thick: Estimate,
}

impl Limits {
    fn new(nu: &Rational, compressibility: f64) -> Limits {
        let m3 = thick_moment(3, compressibility);
        Limits {
            nu: nu.clone(),
            thin: thin_series(nu, 3),
            crossover: crossover(nu),
            thick: Estimate::new(m3.value() / 6.0, m3.error() / 6.0, m3.kind(), m3.method()),
        }
    }
    /// The Winkler law $a_0\pi^2\zeta$, where its first correction is below half of it.
    fn winkler_cell(&self, z: f64) -> Cell {
        match self.crossover {
            Some(zx) if z < zx / 2f64.sqrt() => Cell::Value(PI * PI * self.thin[0].to_f64() * z),
            _ => Cell::Absent,
        }
    }
    /// The first two nonzero thin terms, where the third is below a tenth of the first.
    fn thin_cell(&self, z: f64) -> Cell {
        let terms: Vec<f64> = self
            .thin
            .iter()
            .enumerate()
            .map(|(j, a)| PI * PI * a.to_f64() * z.powi(2 * j as i32 + 1))
            .collect();
        let (head, last) = (terms[0] + terms[1], terms[2]);
        if head > 0.0 && last.abs() < 0.1 * head {
            Cell::Value(head)
        } else {
            Cell::Absent
        }
    }
    fn thick_cell(&self, z: f64) -> Cell {
        if self.thick.value() / z.powi(4) < 0.1 {
            Cell::Value(half_space() * (1.0 - self.thick.value() / z.powi(4)))
        } else {
            Cell::Absent
        }
    }
}

fn model() -> Vec<(String, String)> {
    use super::model::{self as m, sym};
    let k = || Expr::abs(sym(Name::K));
    let zeta = || sym(Name::ZETA);
    let nu = || sym(Name::POISSON_RATIO);
    let kappa_name = Name::fixed("κ", "\\kappa", "kappa", "kappa = 3 - 4 nu");
    let kappa = || sym(kappa_name.clone());
    let s = || Expr::product([Expr::int(2), zeta(), k()]);
    let kernel = Name::fixed(
        "K_ζν[p]",
        "K_{\\zeta\\nu}[p]",
        "K_zeta_nu_p",
        "the layer's response to the pressure",
    );
    let kernel_hat = Name::fixed(
        "K̂_ζν[p](k)",
        "\\widehat{K_{\\zeta\\nu}[p]}(k)",
        "K_zeta_nu_p_hat",
        "its Fourier transform",
    );
    let symbol = Expr::product([
        Expr::int(2),
        Expr::Pi,
        Expr::powi(k(), -1),
        kappa() * Expr::call(Function::Sinh, s()) - s(),
        Expr::powi(
            kappa() * Expr::call(Function::Cosh, s())
                + Expr::product([
                    Expr::int(2),
                    Expr::powi(zeta(), 2),
                    Expr::powi(sym(Name::K), 2),
                ])
                + Expr::ratio(1, 2) * (Expr::one() + Expr::powi(kappa(), 2)),
            -1,
        ),
        sym(m::P_HAT),
    ]);
    let n = |x: Name| sym(x);
    m::layer(
        kernel,
        kernel_hat,
        symbol,
        vec![Statement::new(kappa(), Expr::int(3) - Expr::int(4) * nu())],
        Expr::product([
            Expr::one() - nu(),
            n(Name::VISCOSITY),
            n(Name::SPEED),
            n(Name::RADIUS),
            Expr::powi(Expr::Pi, -1),
            Expr::powi(n(Name::SHEAR_MODULUS), -1),
            Expr::powi(n(Name::GAP), -2),
        ]),
    )
}

fn method() -> Vec<String> {
    vec![
        "A layer of thickness $H_l$, shear modulus $G$ and Poisson ratio $\\nu$, bonded to a rigid base and free of shear on top (plane strain): Navier's equations for $p = \\hat p e^{ikx}$ give the surface deflection $\\frac{1-\\nu}{G|k|}F(2|k|H_l)\\hat p$ with $F(s) = (\\kappa\\sinh s - s)/(\\kappa\\cosh s + s^2/2 + (1+\\kappa^2)/2)$, $\\kappa = 3 - 4\\nu$. In the §2 scalings this is $\\hat K = \\frac{2\\pi}{|k|}F(2\\zeta|k|)$ with the softness $\\eta = (1-\\nu)\\mu VR/(\\pi Gh_0^2)$, which at $\\nu = 1/2$ is the paper's incompressible kernel and softness (§6). The closed form is confirmed in the tests by a Chebyshev-collocation solve of Navier's equations (to $3\\cdot10^{-11}$) and $C_b$ by a quadrature of that solve (to $10^{-10}$).".into(),
        "$C_b(\\zeta, \\nu) = L_1 = \\frac\\pi2\\int_0^\\infty k^4e^{-2k}\\hat K\\,dk = \\pi^2\\int_0^\\infty k^3e^{-2k}F(2\\zeta k)\\,dk$, by composite Gauss–Legendre on panels doubling from $k = 1/(8\\zeta)$; the error is estimated by the 40- against 20-point change plus a proved tail bound ($0 \\le F(s) \\le \\min(1, cs/(1+c)^2 + s^3/6)$ with $c = 1 - 2\\nu$, so that it stays relative for thin layers). The numerator is evaluated as $2cs + \\kappa(\\sinh s - s)$ (no cancellation as $\\nu \\to 1/2$) and both parts are scaled by $e^{-s}$ for $s \\ge 2$ (no overflow). $0 < C_b \\le 3\\pi^2/8$ for every layer.".into(),
        "Thin layer: $F(s) = \\sum_j f_js^{2j+1}$ with rational $f_j(\\nu)$ gives $C_b \\sim \\pi^2\\sum_j f_j\\frac{(2j+4)!}{16}\\zeta^{2j+1}$, whose first term $\\frac{3\\pi^2}{8}\\frac{(1-2\\nu)\\zeta}{(1-\\nu)^2}$ is the Winkler layer's $3\\pi/8$ at its own softness $\\sqrt2\\mu VH_lR^{1/2}/((\\lambda+2G)h_0^{5/2})$ (§3). Thick layer: $C_b \\sim \\frac{3\\pi^2}{8}(1 - c_4/\\zeta^4)$ with $c_4 = m_3/6$, $m_n = \\int_0^\\infty u^n[1 - F(u)]\\,du$.".into(),
    ]
}

fn cb() -> Expr {
    Expr::symbol(Name::new(
        "C_b(ζ, ν)",
        "C_b(\\zeta, \\nu)",
        "C_b",
        "first-order lift coefficient C_b(zeta, nu) of the bonded layer, numeric (see lift)",
    ))
}

fn limit_facts(l: &Limits) -> Vec<Fact> {
    let zeta = || Expr::symbol(Name::ZETA);
    let nu_text = l.nu.to_string();
    let mut terms: Vec<Expr> = l
        .thin
        .iter()
        .enumerate()
        .filter(|(_, a)| !a.is_zero())
        .take(2)
        .map(|(j, a)| {
            PiMultiple::new(a.clone(), 2).to_expr() * Expr::powi(zeta(), 2 * j as i64 + 1)
        })
        .collect();
    let next_power = l
        .thin
        .iter()
        .enumerate()
        .filter(|(_, a)| !a.is_zero())
        .nth(2)
        .map_or(7, |(j, _)| 2 * j as i64 + 1);
    terms.push(Expr::order(Expr::powi(zeta(), next_power)));
    let thin_remark = match l.crossover {
        Some(zx) => format!(
            "at ν = {nu_text}: the first term is the Winkler layer (§3) at its own softness; the first correction equals it at the crossover ζ× = {} — a coating is thin in the Winkler sense only for ζ ≪ ζ×; beyond it the layer's finite thickness (for ν → 1/2 its incompressibility, the ζ³ law) governs. As ν → 1/2, ζ× ≈ √(2(1 − 2ν)/5)",
            crate::export::number(zx)
        ),
        None => format!("at ν = {nu_text} there is no Winkler term: the layer is incompressible and C_b is the §6 coefficient C_i(ζ)"),
    };
    let c4 = Name::new(
        "c₄",
        "c_4",
        "c_4",
        format!(
            "c_4 = m_3/6 = {:.12} ± {:.1e} ({}), numeric",
            l.thick.value(),
            l.thick.error(),
            l.thick.kind().word()
        ),
    );
    vec![
        Fact::new(
            "thin_limit",
            "Thin layer, ζ → 0",
            Statement::new(cb(), Expr::sum(terms)),
        )
        .with_remark(thin_remark),
        Fact::new(
            "thick_limit",
            "Thick layer, ζ → ∞ (half-space)",
            Statement::new(
                cb(),
                Expr::product([
                    Expr::ratio(3, 8),
                    Expr::powi(Expr::Pi, 2),
                    Expr::one() - Expr::symbol(c4) * Expr::powi(zeta(), -4),
                ]) + Expr::order(Expr::powi(zeta(), -5)),
            ),
        )
        .with_remark(format!(
            "c₄ = m₃/6 = {:.10} ± {:.1e} at ν = {nu_text}; the half-space L₁ = {} = {:.12}",
            l.thick.value(),
            l.thick.error(),
            super::half_space_lift1().to_text(),
            half_space(),
        )),
    ]
}

fn dimensional_fact() -> Fact {
    let s = |n: Name| Expr::symbol(n);
    Fact::new(
        "dimensional_lift",
        "Dimensional lift per unit length, leading order",
        Statement::new(
            Name::lhs("L", "L"),
            Expr::product([
                Expr::int(2),
                Expr::one() - s(Name::POISSON_RATIO),
                cb(),
                Expr::powi(Expr::Pi, -1),
                Expr::powi(s(Name::VISCOSITY), 2),
                Expr::powi(s(Name::SPEED), 2),
                Expr::powi(s(Name::RADIUS), 2),
                Expr::powi(s(Name::SHEAR_MODULUS), -1),
                Expr::powi(s(Name::GAP), -3),
            ]),
        ),
    )
    .with_remark("lift = p₀ l_c η C_b with p₀ l_c = 2μVR/h₀ and η = (1 − ν)μVR/(πG h₀²); 2(1 − ν) = (λ + 2G)/(λ + G). At ν = 1/2 this is the §6 lift, for ζ → ∞ the half-space's (3π/8)μ²V²(λ + 2G)R²/(G(λ + G)h₀³), and for thin compressible layers the §3 lift (3√2π/4)μ²V²H_lR^(3/2)/((λ + 2G)h₀^(7/2))")
}

fn coefficient(zeta: f64, nu: f64) -> Result<Estimate, BelowDoubleRange> {
    BondedLayer::new(zeta, nu)
        .expect("ζ and ν validated at the edge")
        .checked_lift_coefficient()
}

fn notes() -> Vec<String> {
    vec![
        "the paper has no compressible layer of finite thickness: it treats the thin compressible (§3) and the incompressible (§6) layers separately; this response joins them".into(),
        "C_b is in units of the layer's own softness η ∝ (1 − ν)/G; at a fixed shear modulus the lift ∝ 2(1 − ν)C_b falls as ν rises (a more compressible layer is softer), while C_b alone need not be monotone in ν (at ζ = 1 it peaks near ν ≈ 0.1)".into(),
        "an asymptote is shown (—) only where it is accurate: the Winkler law below ζ×/√2, the two-term thin law where its third term is below a tenth, the thick law where its correction is below a tenth".into(),
    ]
}

/// The report for `asym derive bonded-layer --zeta Z --nu N`; `nu` as typed (exact), the layer
/// built from it.
pub fn report(layer: &BondedLayer, nu: &Rational) -> Result<Report, BelowDoubleRange> {
    let zeta = layer.zeta();
    let c = layer.checked_lift_coefficient()?;
    let l = Limits::new(nu, layer.compressibility());
    let mut r = Report::new(
        "bonded-layer",
        "Bonded compressible layer: h = 1 + x² + η K_ζν[p]",
    );
    r.parameters = vec![
        ("zeta", serde_json::json!(zeta)),
        ("nu", serde_json::json!(layer.nu())),
    ];
    r.model = model();
    r.method = method();
    r.series = vec![Series::lift(
        "L = \\int p\\,dx = C_b(\\zeta, \\nu)\\,\\eta + O(\\eta^2)",
        vec![
            Quantity::Number(PiMultiple::rational(Rational::zero())),
            Quantity::Estimate(c.clone()),
        ],
    )];
    r.facts = limit_facts(&l);
    r.facts.push(dimensional_fact());
    let incompressible = IncompressibleLayer::new(zeta)
        .expect("ζ validated")
        .checked_lift_coefficient()
        .ok();
    r.records = vec![Record {
        key: "limits",
        title: format!(
            "The limits at ζ = {}, ν = {}",
            crate::export::number(zeta),
            l.nu
        ),
        fields: vec![
            (
                Column::new("C_b", "C_b(ζ, ν)", "C_b(\\zeta, \\nu)"),
                Cell::Estimate(c.clone()),
            ),
            (
                Column::new(
                    "winkler",
                    "Winkler a₀π²ζ",
                    "\\text{Winkler }a_0\\pi^2\\zeta",
                ),
                l.winkler_cell(zeta),
            ),
            (
                Column::new("thin", "thin, two terms", "\\text{thin, two terms}"),
                l.thin_cell(zeta),
            ),
            (
                Column::new(
                    "incompressible",
                    "incompressible C_i(ζ)",
                    "\\text{incompressible }C_i(\\zeta)",
                ),
                incompressible.map_or(Cell::Absent, Cell::Estimate),
            ),
            (
                Column::new(
                    "thick",
                    "(3π²/8)(1 − c₄/ζ⁴)",
                    "\\tfrac{3\\pi^2}{8}(1 - c_4/\\zeta^4)",
                ),
                l.thick_cell(zeta),
            ),
            (
                Column::new(
                    "crossover",
                    "crossover ζ×",
                    "\\text{crossover }\\zeta_\\times",
                ),
                l.crossover.map_or(Cell::Absent, Cell::Value),
            ),
        ],
    }];
    r.notes = notes();
    Ok(r)
}

/// The report for a sweep over $\zeta$, $\nu$ or both (every pair of the two lists), and its
/// plot: $C_b(\zeta)$ per $\nu$ on log axes, or $C_b(\nu)$ when only $\nu$ varies.
pub fn sweep(zetas: &[f64], nus: &[f64]) -> Result<(Report, Plot), BelowDoubleRange> {
    let limits: Vec<Limits> = nus
        .iter()
        .map(|&nu| Limits::new(&exact_ratio(nu), 1.0 - 2.0 * nu))
        .collect();
    let pairs: Vec<(usize, f64)> = (0..nus.len())
        .flat_map(|i| zetas.iter().map(move |&z| (i, z)))
        .collect();
    let values: Vec<Estimate> = crate::parallel::map_indices(pairs.len(), 8, |j| {
        let (i, z) = pairs[j];
        coefficient(z, nus[i])
    })
    .into_iter()
    .collect::<Result<_, _>>()?;
    let mut r = Report::new(
        "bonded-layer",
        "Bonded compressible layer: C_b(ζ, ν) over the (ζ, ν) plane",
    );
    let axis = |v: &[f64]| {
        if v.len() == 1 {
            serde_json::json!(v[0])
        } else {
            crate::export::range(v)
        }
    };
    r.parameters = vec![("zeta", axis(zetas)), ("nu", axis(nus))];
    r.model = model();
    r.method = method();
    r.facts = vec![dimensional_fact()];
    if let [only] = &limits[..] {
        r.facts.splice(0..0, limit_facts(only));
    }
    r.tables = vec![Table {
        key: "sweep",
        title: "C_b(ζ, ν) and its limits".into(),
        columns: vec![
            Column::new("zeta", "ζ", "\\zeta"),
            Column::new("nu", "ν", "\\nu"),
            Column::new("C_b", "C_b(ζ, ν)", "C_b(\\zeta, \\nu)"),
            Column::new(
                "winkler",
                "Winkler a₀π²ζ",
                "\\text{Winkler }a_0\\pi^2\\zeta",
            ),
            Column::new("thin", "thin, two terms", "\\text{thin, two terms}"),
            Column::new(
                "thick",
                "(3π²/8)(1−c₄/ζ⁴)",
                "\\tfrac{3\\pi^2}{8}(1-c_4/\\zeta^4)",
            ),
        ],
        rows: pairs
            .iter()
            .zip(&values)
            .map(|(&(i, z), c)| {
                vec![
                    Cell::Value(z),
                    Cell::Value(nus[i]),
                    Cell::Estimate(c.clone()),
                    limits[i].winkler_cell(z),
                    limits[i].thin_cell(z),
                    limits[i].thick_cell(z),
                ]
            })
            .collect(),
    }];
    r.notes = notes();
    r.notes.push(format!(
        "each C_b carries its own error estimate (the `error` of its cell in JSON); the largest relative error estimate in this sweep is {:.1e}",
        values.iter().map(Estimate::relative_error).fold(0.0, f64::max)
    ));
    let plot = if zetas.len() > 1 {
        let shown = thinned(nus.len());
        if shown.len() < nus.len() {
            r.notes.push(format!(
                "the plot draws {} of the {} Poisson ratios, evenly spaced; the table has them all",
                shown.len(),
                nus.len()
            ));
        }
        let mut curves: Vec<Curve> = shown
            .iter()
            .map(|&i| Curve {
                label: format!("ν = {}", crate::export::number(nus[i])),
                points: zetas
                    .iter()
                    .enumerate()
                    .map(|(j, &z)| (z, values[i * zetas.len() + j].value()))
                    .collect(),
                style: CurveStyle::Line,
            })
            .collect();
        curves.push(Curve {
            label: format!("half-space {}", super::half_space_lift1().to_text()),
            points: vec![
                (zetas[0], half_space()),
                (zetas[zetas.len() - 1], half_space()),
            ],
            style: CurveStyle::Dashed,
        });
        Plot {
            title: "Bonded layer: first-order lift coefficient C_b(ζ, ν)".into(),
            x_label: "ζ = H_l/√(2h₀R)".into(),
            y_label: "C_b".into(),
            x_log: true,
            y_log: true,
            curves,
        }
    } else {
        Plot {
            title: format!(
                "Bonded layer: C_b(ζ, ν) at ζ = {}",
                crate::export::number(zetas[0])
            ),
            x_label: "Poisson ratio ν".into(),
            y_label: "C_b".into(),
            x_log: false,
            y_log: false,
            curves: vec![Curve {
                label: "C_b".into(),
                points: nus
                    .iter()
                    .zip(&values)
                    .map(|(&n, c)| (n, c.value()))
                    .collect(),
                style: CurveStyle::Line,
            }],
        }
    };
    Ok((r, plot))
}

/// At most [`MAX_CURVES`] indices out of `n`, evenly spaced, both ends included.
fn thinned(n: usize) -> Vec<usize> {
    if n <= MAX_CURVES {
        return (0..n).collect();
    }
    let last = (MAX_CURVES - 1) as f64;
    let mut v: Vec<usize> = (0..MAX_CURVES)
        .map(|i| ((n - 1) as f64 * i as f64 / last).round() as usize)
        .collect();
    v.dedup();
    v
}
