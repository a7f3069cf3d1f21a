//! The sphere on a thin compressible layer (paper §10, Table 2 rows A and B): $p_0$, the
//! adjoint weight, $L_1$ exactly for every $n$, its check by the direct problem, and the
//! dimensional lift with its prefactor.

use crate::exact::csc::PiCsc;
use crate::exact::Rational;
use crate::export::{model_line, Cell, Column, Fact, Quantity, Record, Report, Series, Statement};
use crate::notation::{Expr, Function, Symbol as Name};
use crate::perturb::sphere::{SphereFirstOrder, SphereResponse};

use super::model::sym;

/// $1 + r^{2n}$ for the exponent `two_n` (an integer, or the symbol $2n$).
fn rigid(two_n: Expr) -> Expr {
    Expr::one() + Expr::pow(sym(Name::RADIAL), two_n)
}

/// $p_0 = \frac{6x}{(4n+1)(1 + r^{2n})^2}$ with `n` an expression.
fn pressure(n: Expr, two_n: Expr) -> Expr {
    Expr::product([
        Expr::int(6),
        sym(Name::X),
        Expr::powi(Expr::int(4) * n + Expr::one(), -1),
        Expr::powi(rigid(two_n), -2),
    ])
}

fn model(n: u32) -> Vec<(String, String)> {
    use super::model as m;
    let two_n = Expr::int(2 * i64::from(n));
    vec![
        model_line(&[
            m::gap(rigid(two_n), m::sym(m::P)),
            Statement::new(
                Expr::powi(sym(Name::RADIAL), 2),
                Expr::powi(sym(Name::X), 2) + Expr::powi(sym(Name::ACROSS), 2),
            ),
        ]),
        model_line(&[m::far_field()]),
    ]
}

fn method() -> Vec<String> {
    vec![
        "Three-dimensional Reynolds equation for sliding along $x$: $\\nabla\\cdot(h^3\\nabla p) = -6\\,\\partial_xh$ with $h = h_0(r) + \\eta p$ (the thin compressible layer), $x, y$ in units of the contact length, $p$ of the §2 pressure scale; the lift is $L = \\iint p\\,dA$.".into(),
        "Order 0: $p_0 = g(r)\\cos\\varphi$ with $\\frac1r(rh_0^3g')' - h_0^3g/r^2 = -6h_0'$; for $h_0 = 1 + r^{2n}$, $rh_0'' = (2n-1)h_0'$ and $g = ar/h_0^2$ solves it with $a = 6/(4n+1)$.".into(),
        "Order 1 by an adjoint: with $q' = r/(2h_0^3)$ ($\\nabla\\cdot(h_0^3\\nabla q) = 1$), $L_1 = \\iint W h_1\\,dA$ with $W = 3h_0^2\\nabla q\\cdot\\nabla p_0 + 6\\partial_xq$, a weight of $h_0$ alone, for any linear response; for the Winkler layer $h_1 = p_0$ and the integral is a sum of Beta functions $B(s + j, 6 - s - j)$, $s = 2/n$, hence a rational times $\\pi^2\\csc(2\\pi/n)$ ($n \\ge 3$) or times $\\pi$ ($n = 1, 2$).".into(),
        "Check, sharing nothing with the adjoint: the axisymmetric mode $P_0$ of $p_1$ solves $\\frac1r(rh_0^3P_0')' = S_0$, integrated once in closed form, so $L_1 = 2\\pi\\int P_0r\\,dr = \\pi\\int_0^\\infty r^2(3h_0^2gg'/2 + 3g)/h_0^3\\,dr$, evaluated by composite Gauss–Legendre clustered at the wall $r = 1$.".into(),
    ]
}

/// $L_1(n)$ for general $n$, with the Beta function.
fn general_lift() -> Expr {
    let n = || sym(Name::N);
    let s = || Expr::int(2) * Expr::powi(n(), -1);
    Expr::product([
        Expr::int(36),
        Expr::Pi,
        Expr::powi(n(), -1),
        Expr::powi(Expr::int(4) * n() + Expr::one(), -2),
        Expr::apply(Function::Beta, [s(), Expr::int(6) - s()]),
        (n() + Expr::one())
            + Expr::product([
                Expr::one() - Expr::int(2) * n(),
                s(),
                Expr::powi(Expr::int(5) - s(), -1),
            ]),
    ])
}

fn lift_name() -> Expr {
    Expr::symbol(Name::new(
        "L₁",
        "L_1",
        "L_1",
        "first-order lift coefficient of the sphere",
    ))
}

/// The dimensional force at first order: $4L_1$ for the sphere ($n = 1$, profile
/// $h_0 + \rho^2/(2R)$), $L_1$ with §4's $R^{4-2/n}h_0^{2/n-5}$ for $n \ge 2$.
fn dimensional(s: &SphereFirstOrder) -> Fact {
    let n = i64::from(s.n);
    let q = |v: &Rational| Expr::powq(sym(Name::RADIUS), v);
    let lift = if s.n == 1 {
        s.lift1.scaled(&Rational::from(4)).to_expr()
    } else {
        s.lift1.to_expr()
    };
    let rhs = Expr::product([
        lift,
        Expr::powi(sym(Name::VISCOSITY), 2),
        Expr::powi(sym(Name::SPEED), 2),
        sym(Name::LAYER_THICKNESS),
        q(&(&Rational::from(4) - &Rational::ratio(2, n))),
        Expr::powq(
            sym(Name::GAP),
            &(&Rational::ratio(2, n) - &Rational::from(5)),
        ),
        Expr::powi(
            Expr::int(2) * sym(Name::SHEAR_MODULUS) + sym(Name::LAME),
            -1,
        ),
    ]);
    let remark = if s.n == 1 {
        "the force on the sphere: p_s ℓ² L₁ η with ℓ = √(2Rh₀), p_s = μVℓ/h₀², η = H_l p_s/((2G + λ)h₀); Table 2 row A gives these powers with no prefactor"
    } else {
        "with §4's profile h₀ + ρ^(2n)/R^(2n−1) (contact length l* = h₀^(1/2n) R^(1 − 1/2n)): p* l*² L₁ η; Table 2 row B gives these powers with no prefactor"
    };
    Fact::new(
        "dimensional_lift",
        "Dimensional lift on the body, leading order",
        Statement::new(Name::lhs("F", "F"), rhs),
    )
    .with_remark(remark)
}

/// The report of `asym derive sphere --n N`.
pub fn report(s: &SphereFirstOrder) -> Report {
    let n = s.n;
    let mut r = Report::new(
        "sphere",
        format!(
            "Sphere on a thin compressible layer (three dimensions): h = 1 + r^{} + η p",
            2 * n
        ),
    );
    r.parameters = vec![("n", serde_json::json!(n))];
    r.model = model(n);
    r.method = method();
    let p0 = Expr::product([
        Expr::rational(&s.pressure_coefficient),
        sym(Name::X),
        Expr::powi(rigid(Expr::int(2 * i64::from(n))), -2),
    ]);
    r.series = vec![
        Series::lift(
            "L = \\iint p\\,dA = \\sum_k L_k\\,\\eta^k",
            vec![Quantity::Csc(PiCsc::zero()), Quantity::Csc(s.lift1.clone())],
        ),
        Series::pressure("p = p_0 + O(\\eta)", vec![Quantity::Expression(p0)]),
    ];
    let two_n = || Expr::int(2) * sym(Name::N);
    r.facts = vec![
        Fact::new(
            "rigid_pressure",
            "Rigid pressure for every n",
            Statement::new(
                Name::lhs("p₀", "p_0"),
                pressure(sym(Name::N), two_n()),
            ),
        )
        .with_remark("the three-dimensional twin of the line contact's 6x/((4n − 1)(1 + x^(2n))²) (paper §4)"),
        Fact::new(
            "lift_weight",
            "First-order lift of any linear response H: L₁ = ∬ W H[p₀] dA",
            Statement::new(
                Name::lhs("W", "W"),
                Expr::product([
                    Expr::int(12),
                    sym(Name::X),
                    (sym(Name::N) + Expr::one())
                        + (Expr::one() - Expr::int(2) * sym(Name::N))
                            * Expr::pow(sym(Name::RADIAL), two_n()),
                    Expr::powi(Expr::int(4) * sym(Name::N) + Expr::one(), -1),
                    Expr::powi(rigid(two_n()), -4),
                ]),
            ),
        ),
        Fact::new(
            "lift_general",
            "First-order lift of the Winkler layer for every n",
            Statement::new(lift_name(), general_lift()),
        )
        .with_remark("a rational times π²csc(2π/n) for n ≥ 3 (reflection formula), times π for n = 1 (12π/125) and n = 2 (π/10)"),
        dimensional(s),
    ];
    let direct = s.direct_lift();
    let exact = s.lift1.to_f64();
    r.records = vec![Record {
        key: "check",
        title: "L₁ exact against the direct problem".into(),
        fields: vec![
            (
                Column::new("closed_form", "closed form L₁", "L_1"),
                Cell::Value(exact),
            ),
            (
                Column::new("direct", "direct problem", "\\text{direct}"),
                Cell::Estimate(direct.clone()),
            ),
            (
                Column::new("difference", "difference", "\\text{difference}"),
                Cell::Value((direct.value() - exact).abs()),
            ),
        ],
    }];
    r.notes = vec![
        "the paper's §10 gives the sphere's lift by scaling only (Table 2: \"∼\"); the prefactors here are new".into(),
        "only the Winkler (thin compressible) layer at first order so far; the other responses, higher orders and the full 3-D solve are not built yet".into(),
    ];
    r
}

/// The dimensional force of a sphere ($n = 1$) for each response, $F = p_s\ell^2L_1\eta$ with
/// $p_s\ell^2 = 2\mu VR\ell/h_0$ and the response's softness $\eta$.
fn response_dimensional(r: &SphereResponse, l1: Expr) -> Fact {
    let s = sym;
    let half = Rational::ratio(5, 2);
    let (rhs, remark) = match r {
        SphereResponse::Winkler => (
            Expr::product([Expr::int(4), l1, Expr::powi(s(Name::VISCOSITY), 2), Expr::powi(s(Name::SPEED), 2), s(Name::LAYER_THICKNESS), Expr::powi(s(Name::RADIUS), 2), Expr::powi(Expr::int(2) * s(Name::SHEAR_MODULUS) + s(Name::LAME), -1), Expr::powi(s(Name::GAP), -3)]),
            "η = √2μVH_lR^(1/2)/((2G + λ)h₀^(5/2)); Table 2 row A's powers",
        ),
        SphereResponse::ThinIncompressible => (
            Expr::product([Expr::ratio(2, 3), l1, Expr::powi(s(Name::VISCOSITY), 2), Expr::powi(s(Name::SPEED), 2), Expr::powi(s(Name::LAYER_THICKNESS), 3), s(Name::RADIUS), Expr::powi(s(Name::SHEAR_MODULUS), -1), Expr::powi(s(Name::GAP), -4)]),
            "a thin incompressible layer deflects by (H_l³/3G)∇²P, i.e. η = (2/3)ζ³μVR/(Gh₀²) for H = −∇²p; the powers of §10 eq. (10.18) (line 1482), where Table 2's row for thickness ≪ √(Rh₀) prints μ²V²H_lR^(3/2)/(Gh₀^(5/2)) (line 1974)",
        ),
        SphereResponse::Incompressible(_) => (
            Expr::product([Expr::sqrt(Expr::int(2)), l1, Expr::powi(s(Name::VISCOSITY), 2), Expr::powi(s(Name::SPEED), 2), Expr::powq(s(Name::RADIUS), &half), Expr::powi(s(Name::SHEAR_MODULUS), -1), Expr::powq(s(Name::GAP), &(-&half))]),
            "η = μVR/(2Gh₀²), the half-space's (1 − ν)μVR/(Gh₀²) at ν = 1/2; Table 2's row for thickness ≳ √(Rh₀) gives these powers",
        ),
        _ => (
            Expr::product([Expr::int(2), Expr::sqrt(Expr::int(2)), Expr::one() - s(Name::POISSON_RATIO), l1, Expr::powi(s(Name::VISCOSITY), 2), Expr::powi(s(Name::SPEED), 2), Expr::powq(s(Name::RADIUS), &half), Expr::powi(s(Name::SHEAR_MODULUS), -1), Expr::powq(s(Name::GAP), &(-&half))]),
            "H = (1/π)∬p/|r − r′|dA′ has symbol 2/k; the paper's kernel (λ + 2G)/(4πG(λ + G))∬P/|ρ − ρ′| (eq. gfcn) is η H with η = (1 − ν)μVR/(Gh₀²), 2(1 − ν) = (λ + 2G)/(λ + G), the soft slider's row of Table 2 gives these powers",
        ),
    };
    Fact::new(
        "dimensional_lift",
        "Dimensional lift on the sphere, leading order",
        Statement::new(Name::lhs("F", "F"), rhs),
    )
    .with_remark(remark)
}

/// The report of `asym derive sphere --response R` ($n = 1$).
pub fn response_report(
    r: &SphereResponse,
) -> Result<Report, crate::perturb::sphere::BelowDoubleRange> {
    let mut rep = Report::new(
        "sphere",
        format!(
            "Sphere (three dimensions) on a {}: first-order lift",
            r.name()
        ),
    );
    rep.parameters = vec![
        ("n", serde_json::json!(1)),
        ("response", serde_json::json!(r.word())),
    ];
    match r {
        SphereResponse::Incompressible(l) => {
            rep.parameters.push(("zeta", serde_json::json!(l.zeta())))
        }
        SphereResponse::Bonded(l) => {
            rep.parameters.push(("zeta", serde_json::json!(l.zeta())));
            rep.parameters.push(("nu", serde_json::json!(l.nu())));
        }
        _ => {}
    }
    let kernel = Name::fixed(
        "K[p]",
        "K[p]",
        "K_p",
        "the layer's response to the pressure",
    );
    rep.model = vec![
        model_line(&[
            super::model::gap(rigid(Expr::int(2)), Expr::symbol(kernel)),
            Statement::new(
                Expr::powi(sym(Name::RADIAL), 2),
                Expr::powi(sym(Name::X), 2) + Expr::powi(sym(Name::ACROSS), 2),
            ),
        ]),
        model_line(&[super::model::far_field()]),
    ];
    rep.method = vec![
        "Three-dimensional Reynolds equation $\\nabla\\cdot(h^3\\nabla p) = -6\\,\\partial_xh$ with $h = 1 + r^2 + \\eta K[p]$; the adjoint weight $W = \\frac{12}{5}x(2 - r^2)(1+r^2)^{-4}$ gives $L_1 = \\iint W\\,K[p_0]\\,dA$ for any linear response (see `asym derive sphere`).".into(),
        "With the transforms of $p_0 = \\frac65x(1+r^2)^{-2}$ and $W$ (order-one Hankel transforms, $\\int_0^\\infty r^2J_1(kr)(1+r^2)^{-m}dr = k^{m-1}K_{2-m}(k)/(2^{m-1}(m-1)!)$), Parseval gives $L_1 = \\frac{9\\pi}{100}\\int_0^\\infty k^5K_0(k)^2\\hat K(k)\\,dk$: $\\hat K = 1$ reproduces the adjoint's $12\\pi/125$. Integrated by composite Gauss–Legendre with $K_0$ by the trapezoidal rule on $\\int_0^\\infty e^{-k\\cosh u}du$; the error is the 40- against 20-point change plus a proved tail ($K_0(k) \\le \\sqrt{\\pi/2k}\\,e^{-k}$). Where $\\hat K$ is a power of $k$, $\\int_0^\\infty t^{\\lambda-1}K_0^2dt = 2^{\\lambda-3}\\Gamma(\\lambda/2)^4/\\Gamma(\\lambda)$ gives $L_1$ exactly.".into(),
    ];
    let w = r.checked_lift()?;
    let exact = r.exact_lift();
    let entry = match &exact {
        Some(e) => Quantity::Number(e.clone()),
        None => Quantity::Estimate(w.clone()),
    };
    rep.series = vec![Series::lift(
        "L = \\iint p\\,dA = L_1\\,\\eta + O(\\eta^2)",
        vec![Quantity::Csc(PiCsc::zero()), entry],
    )];
    let l1 = match &exact {
        Some(e) => e.to_expr(),
        None => lift_name(),
    };
    rep.facts = vec![response_dimensional(r, l1)];
    let mut fields = vec![(
        Column::new("wavenumber", "wavenumber integral", "\\text{wavenumber}"),
        Cell::Estimate(w.clone()),
    )];
    if let Some(e) = &exact {
        fields.insert(
            0,
            (
                Column::new("closed_form", "closed form L₁", "L_1"),
                Cell::Value(e.to_f64()),
            ),
        );
        fields.push((
            Column::new("difference", "difference", "\\text{difference}"),
            Cell::Value((w.value() - e.to_f64()).abs()),
        ));
    }
    rep.records = vec![Record {
        key: "check",
        title: "L₁ by the wavenumber integral".into(),
        fields,
    }];
    rep.notes = vec![
        "the paper's §10 gives these lifts by scaling only (Table 2: \"∼\"); the prefactors here are new".into(),
        "first order only; the full three-dimensional solve is not built yet".into(),
    ];
    Ok(rep)
}
