//! Degenerate contacts $h_0 = 1 + x^{2n}$ (paper §4): the exact first order as a report.

use crate::exact::csc::PiCsc;
use crate::exact::pi_multiple::superscript;
use crate::exact::ratfun::RationalFunction;
use crate::exact::Rational;
use crate::export::formula::{parts_expr, Parts};
use crate::export::{Fact, Quantity, Report, Series, Statement};
use crate::notation::{Expr, Function, Symbol as Name};
use crate::numeric::degenerate::higher_orders_adaptive;
use crate::perturb::degenerate::{DegenerateFirstOrder, DegenerateFn, DegenerateGeneral};
use crate::study::dimensional::{Monomial, Symbol};
use crate::value::Estimate;
use crate::value::{Check, Claim};

fn parts(f: &DegenerateFn) -> Parts<'_> {
    Parts {
        two_n: 2 * f.n(),
        parts: f.parts().collect(),
    }
}

fn constant(v: &[PiCsc]) -> Quantity {
    Quantity::Csc(v.first().cloned().unwrap_or_else(PiCsc::zero))
}

/// Table 1, degenerate rows: $L = L_1\,p^{*2} H_l l^* / ((2G+\lambda) h_0)$ with
/// $p^* = \mu V R^{1-1/2n} h_0^{-2+1/2n}$ and $l^* = h_0^{1/2n} R^{1-1/2n}$ (§4).
fn lift_symbols(n: u32) -> Monomial {
    let n = n as i64;
    let r = |a: i64, b: i64| Rational::ratio(a, b);
    Monomial::new(
        Rational::one(),
        0,
        0,
        &[
            (Symbol::Viscosity, Rational::from(2)),
            (Symbol::Speed, Rational::from(2)),
            (Symbol::LayerThickness, Rational::one()),
            // R: 2(1 − 1/2n) + (1 − 1/2n) = 3 − 3/(2n); h₀: 2(−2 + 1/2n) + 1/2n − 1 = −5 + 3/(2n).
            (Symbol::Radius, &Rational::from(3) - &r(3, 2 * n)),
            (Symbol::Gap, &r(3, 2 * n) - &Rational::from(5)),
            (Symbol::LayerModulus, Rational::from(-1)),
        ],
    )
}

fn numeric(e: &Estimate) -> Quantity {
    Quantity::Estimate(e.clone())
}

/// The value of a sum of $q\pi\csc(r\pi)$ terms, correctly rounded (rounded once, not
/// term by term).
fn csc_sum(v: &[PiCsc]) -> f64 {
    PiCsc::sum_to_f64(v)
}

/// §4: $p_0 = \frac{6x}{(4n-1)(1+x^{2n})^2}$ (stated for $n = 2$, $3$ and general $m$): ours,
/// exactly of the form $c\,x\,t^2$ with $t = 1/(1+x^{2n})$, compared by its prefactor $c$.
fn leading_pressure_check(p0: &DegenerateFn, n: u32) -> Check {
    let paper = Rational::ratio(6, 4 * n as i64 - 1);
    let statement = match n {
        2 => "p₀ = 6x/(7(1 + x⁴)²) (n = 2): the prefactor 6/7".to_string(),
        3 => "p₀ = 6x/(11(1 + x⁶)²) (n = 3): the prefactor 6/11".to_string(),
        _ => format!("p₀ = 6x/((4n − 1)(1 + x^(2n))²) at n = {n}: the prefactor {paper}"),
    };
    let parts: Vec<(u32, &crate::exact::Poly)> = p0.parts().collect();
    let ours = match parts.as_slice() {
        [(1, a)] if a.degree() == Some(2) && a.valuation() == Some(2) => {
            super::exact_value(a.coeff(2).to_f64())
        }
        _ => Estimate::estimate(
            f64::NAN,
            f64::INFINITY,
            "our p₀ is not of the paper's form c·x/(1 + x^(2n))²",
        ),
    };
    Check::against(Claim::exact("§4", statement, paper.to_f64()), ours)
}

/// The report for `asym derive degenerate --n N`.
pub fn report(d: &DegenerateFirstOrder) -> Report {
    report_with(d, false)
}

/// The units of the §4 scalings ($x$ by $l^* = h_0^{1/2n}R^{1-1/2n}$, $p$ by
/// $p^* = \mu V R^{1-1/2n}/h_0^{2-1/2n}$): the drag per unit length in units of
/// $p^*h_0 = \mu V l^*/h_0 = \mu V (R/h_0)^{1-1/2n}$, and the shear torque $R\int\tau$ in units of
/// $R$ times that.
fn drag_unit(n: u32) -> Monomial {
    let a = &Rational::one() - &Rational::ratio(1, 2 * n as i64);
    Monomial::new(
        Rational::one(),
        0,
        0,
        &[
            (Symbol::Viscosity, Rational::one()),
            (Symbol::Speed, Rational::one()),
            (Symbol::Radius, a.clone()),
            (Symbol::Gap, -a),
        ],
    )
}

/// The drag and shear torque of `--forces` (orders 0 and 1, sliding), with their units.
fn forces_series(d: &DegenerateFirstOrder) -> (Vec<Series>, Vec<Fact>, Vec<String>) {
    let n = d.n;
    let f = &d.forces;
    let series = vec![
        Series::drag(
            "D = -\\int \\bigl(p\\,h_0' + \\tau\\bigr)\\,dx = D_0 + D_1\\eta + O(\\eta^2),\\quad \\tau = \\frac1h + \\frac{h\\,p'}{2}\\quad\\text{(sliding; per unit length, in units of } \\mu V (R/h_0)^{1-1/2n}\\text{)}",
            vec![constant(&f.drag[0]), constant(&f.drag[1])],
        ),
        Series::axial_torque(
            "T = \\int \\tau\\,dx = T_0 + T_1\\eta + O(\\eta^2)\\quad\\text{(the shear torque } R\\!\\int\\!\\tau \\text{ about the centre of curvature, in units of } \\mu V R\\,(R/h_0)^{1-1/2n}\\text{)}",
            vec![constant(&f.shear_torque[0]), constant(&f.shear_torque[1])],
        ),
    ];
    let mut facts = Vec::new();
    let unit = drag_unit(n);
    let arm = Monomial::new(Rational::one(), 0, 0, &[(Symbol::Radius, Rational::one())]);
    for (key, title, lhs, v, unit) in [
        (
            "dimensional_drag",
            "Dimensional drag per unit length, rigid order (sliding)",
            Name::lhs("D", "D"),
            &f.drag[0],
            unit.clone(),
        ),
        (
            "dimensional_axial_torque",
            "Dimensional shear torque per unit length, rigid order (sliding)",
            Name::lhs("T", "T"),
            &f.shear_torque[0],
            unit.mul(&arm),
        ),
    ] {
        if let Some(c) = v.first() {
            facts.push(Fact::new(
                key,
                title,
                Statement::new(lhs, c.to_expr() * unit.to_expr()),
            ));
        }
    }
    let notes = vec![
        String::from("--forces: the body is not a circle for n ≥ 2, so the torque shown is the shear torque R∫τ dx about the centre of curvature (arm R, to leading order in h₀/R); the pressure torque Γ (units μV R^(3−3/2n) h₀^(3/2n−2)) exceeds it by (R/h₀)^(1−1/n) (§4), = 1 at n = 1 where the pressure acts through the axis"),
        "D₁ and T₁ are computed (odd integrands) and vanish by the symmetry x → −x, η → −η; D₂ needs p₂, outside the exact class".into(),
    ];
    (series, facts, notes)
}

/// [`report`], with the drag and the shear torque when `forces`.
pub fn report_with(d: &DegenerateFirstOrder, forces: bool) -> Report {
    let n = d.n;
    // Beyond first order the terms leave the exact class: L₂, L₃, C₂ numerically, estimated.
    let higher = higher_orders_adaptive(d.contact);
    let p0 = parts(&d.pressure);
    let dp1 = parts(&d.pressure_slope_1);
    // p₁ leaves the class: it is the integral of its slope, in its own variable s.
    let p1 = Quantity::Expression(Expr::integral(
        parts_expr(&dp1, &Name::S),
        Name::S,
        -Expr::Infinity,
        Expr::symbol(Name::X),
    ));
    let l1 = d.lift[1].first().cloned().unwrap_or_else(PiCsc::zero);
    let mut facts = Vec::new();

    // The paper's claims, checked.
    let paper_torque = PiCsc::new(
        Rational::ratio(
            3 * (2 * n as i64 - 3),
            (n as i64).pow(2) * (4 * n as i64 - 1),
        ),
        &Rational::ratio(3, 2 * n as i64),
    );
    let mut checks = vec![Check::against(
        Claim::exact(
            "§4",
            format!(
                "Γ = 3π(2n − 3) csc(3π/2n)/(n²(4n − 1)) at n = {n}: {}",
                paper_torque.to_text()
            ),
            paper_torque.to_f64(),
        ),
        super::exact_value(csc_sum(&d.torque[0])),
    )];
    checks.push(leading_pressure_check(&d.pressure, n));
    match n {
        2 => {
            let paper = PiCsc::new(Rational::ratio(351, 784), &Rational::ratio(1, 4))
                .scaled(&Rational::ratio(1, 2));
            checks.push(Check::against(
                Claim::exact("§4", "L₁ = 351π/(784√2) (n = 2)", paper.to_f64()),
                super::exact_value(l1.to_f64()),
            ));
            // The paper states the n = 2 torque in its own form as well as by the formula in m.
            checks.push(Check::against(
                Claim::exact(
                    "§4",
                    "Γ = 3π/(14√2) (n = 2)",
                    3.0 * std::f64::consts::PI / (14.0 * std::f64::consts::SQRT_2),
                ),
                super::exact_value(csc_sum(&d.torque[0])),
            ));
        }
        3 => {
            let check = Check::against(
                Claim::rounded("§4", "L₁ ≈ 0.8859 (n = 3)", 0.8859, 4),
                super::exact_value(l1.to_f64()),
            );
            // A slip in the last printed digit: ours, rounded to the paper's four decimals,
            // is one unit above it.
            let last_digit_off = ((l1.to_f64() * 1e4).round() - 8859.0).abs() == 1.0;
            let evidence = format!(
                "ours is the exact {} = {:.8}, which rounds to {:.4}",
                l1.to_text(),
                l1.to_f64(),
                l1.to_f64()
            );
            checks.push(if last_digit_off {
                check.explained_as_slip(format!(
                    "{evidence}: the paper's last digit is one unit low (its 0.8859 lies {:.2e} below the exact value, more than the half unit, 5e-5, its four decimals allow)",
                    l1.to_f64() - 0.8859
                ))
            } else {
                check.with_evidence(evidence)
            });
            checks.push(Check::against(
                Claim::exact("§4", "Γ = π/11 (n = 3)", std::f64::consts::PI / 11.0),
                super::exact_value(csc_sum(&d.torque[0])),
            ));
        }
        _ => {}
    }

    let sym = lift_symbols(n);
    facts.push(
        Fact::new(
            "dimensional_lift",
            format!("Dimensional lift per unit length, leading order (Table 1, degenerate contact, n = {n})"),
            Statement::new(Name::lhs("L", "L"), Expr::product([l1.to_expr(), sym.symbols_expr()])),
        )
        .with_remark("V is the sliding speed (pure sliding, ω = 0, §4)"),
    );
    // Table 1 prints R^{9/4}/h₀^{17/4} (n = 2) and R^{5/2}/h₀^{9/2} (n = 3).
    if n == 2 || n == 3 {
        let (r, h) = if n == 2 {
            (Rational::ratio(9, 4), Rational::ratio(-17, 4))
        } else {
            (Rational::ratio(5, 2), Rational::ratio(-9, 2))
        };
        let table = Monomial::new(
            Rational::one(),
            0,
            0,
            &[
                (Symbol::Viscosity, Rational::from(2)),
                (Symbol::Speed, Rational::from(2)),
                (Symbol::LayerThickness, Rational::one()),
                (Symbol::Radius, r),
                (Symbol::Gap, h),
                (Symbol::LayerModulus, Rational::from(-1)),
            ],
        );
        checks.push(
            Check::against(
                Claim::exact(
                    format!("Table 1, degenerate contact n = {n}"),
                    format!("L ∝ {}", table.symbols_text()),
                    table.at_primes(),
                ),
                sym.at_primes_estimate(),
            )
            .with_evidence(super::AT_PRIMES),
        );
    }

    let mut r = Report {
        scene: "degenerate",
        title: format!(
            "Degenerate contact on a thin compressible layer: h = 1 + x{} + η p (n = {n})",
            superscript(2 * n)
        ),
        parameters: vec![("n", serde_json::json!(n))],
        model: super::model::winkler(super::model::rigid_gap(Expr::int(i64::from(n)))),
        method: vec![
            format!("With $t = 1/(1+x^{{{}}})$: $p_0' = C_0 t^3 - 6t^2$ and $p_1' = C_1 t^3 - 6t^3 p_0 - 3t\\,p_0 p_0'$, in the class $\\sum_s x^s A_s(t)$ with $x^{{{}}} = (1-t)/t$.", 2 * n, 2 * n),
            "Integrals are Beta functions: $\\int x^{2j} t^m dx = \\frac1n B(a, m-a) = \\frac1n\\frac{\\prod_{i=1}^{m-1}(i-a)}{(m-1)!}\\,\\pi\\csc\\pi a$, $a = \\frac{2j+1}{2n}$. The lift uses the adjoint form $L_1 = -\\int x\\,p_1'\\,dx$, since $p_1$ leaves the class for $n \\ge 2$.".into(),
        ],
        series: vec![
            Series::lift(
                "L = \\int p\\,dx = L_0 + L_1\\eta + L_2\\eta^2 + L_3\\eta^3 + O(\\eta^4)",
                vec![
                    constant(&d.lift[0]),
                    constant(&d.lift[1]),
                    numeric(&higher.lift2),
                    numeric(&higher.lift3),
                ],
            ),
            Series::pressure(
                "p(x) = p_0(x) + \\eta\\,p_1(x) + O(\\eta^2)",
                vec![
                    Quantity::Expression(parts_expr(&p0, &Name::X)),
                    p1,
                ],
            ),
            Series::flux_constant(
                "h^3 p' = C - 6h,\\quad C = C_0 + C_1\\eta + C_2\\eta^2 + O(\\eta^3)",
                d
                    .flux_constant
                    .iter()
                    .map(|c| Quantity::Number(crate::exact::PiMultiple::rational(c.clone())))
                    .chain([numeric(&higher.load2)])
                    .collect(),
            ),
            Series::torque(
                "\\Gamma = \\int x\\,p\\,dx = \\Gamma_0 + \\Gamma_1\\eta + O(\\eta^2)",
                vec![constant(&d.torque[0]), constant(&d.torque[1])],
            ),
        ],
        facts,
        checks,
        tables: Vec::new(),
        records: Vec::new(),
        command: "derive",
        extra: Vec::new(),
        notes: vec![
            "L₂, L₃ and C₂ are numeric (p₁, p₂ leave the exact class for n ≥ 2), each with an estimated absolute error (the change between two grids) and its method; `--n general` prints C₀, p₀, L₁ and Γ₀ as formulas in n".into(),
            "the zeros L₀, C₁, Γ₁ are computed (odd integrands), not assumed".into(),
        ],
    };
    if forces {
        let (series, facts, notes) = forces_series(d);
        r.parameters.push(("forces", serde_json::json!(true)));
        r.series.extend(series);
        r.facts.extend(facts);
        r.notes.extend(notes);
    }
    r
}

/// `f(n)·π csc(3π/2n)` as an exact expression in n.
fn csc_formula(f: &RationalFunction) -> Quantity {
    let n = || Expr::symbol(Name::N);
    let angle = Expr::quotient(Expr::int(3) * Expr::Pi, Expr::int(2) * n());
    Quantity::Expression(Expr::product([
        f.to_expr(&Name::N),
        Expr::Pi,
        Expr::call(Function::Csc, angle),
    ]))
}

fn rational_formula(f: &RationalFunction) -> Quantity {
    Quantity::Expression(f.to_expr(&Name::N))
}

/// The report for `asym derive degenerate --n general`: $C_0$, $p_0$, $L_1$ and $\Gamma_0$ as
/// formulas in $n$.
pub fn general_report(g: &DegenerateGeneral) -> Report {
    let zero = || Quantity::Number(crate::exact::PiMultiple::rational(Rational::zero()));
    let x = || Expr::symbol(Name::X);
    let gap = Expr::one() + Expr::pow(x(), Expr::int(2) * Expr::symbol(Name::N));
    let p0 = Quantity::Expression(Expr::product([
        g.pressure0.to_expr(&Name::N),
        x(),
        Expr::powi(gap, -2),
    ]));
    // The paper's Γ(n) = 3π(2n − 3) csc(3π/2n)/(n²(4n − 1)), compared over the fitted range:
    // the largest difference of the rational prefactors, which the claim makes zero.
    let last = g.samples as i64 + 1;
    let largest = (2..=last)
        .map(|n| {
            let ours = g.torque0.eval(&Rational::from(n));
            let paper = Rational::ratio(3 * (2 * n - 3), n * n * (4 * n - 1));
            (&ours - &paper).to_f64().abs()
        })
        .fold(0.0, f64::max);
    // The same for p₀(n) = 6x/((4n − 1)(1 + x^(2n))²): the prefactors, over the same range.
    let largest_p0 = (2..=last)
        .map(|n| {
            let ours = g.pressure0.eval(&Rational::from(n));
            (&ours - &Rational::ratio(6, 4 * n - 1)).to_f64().abs()
        })
        .fold(0.0, f64::max);
    let checks = vec![
        Check::against(
            Claim::exact(
                "§4",
                format!("Γ(n) = 3π(2n − 3) csc(3π/2n)/(n²(4n − 1)): our Γ₀(n)/(π csc(3π/2n)) minus the paper's, largest over n = 2..{last}"),
                0.0,
            ),
            super::exact_value(largest),
        ),
        Check::against(
            Claim::exact(
                "§4",
                format!("p₀(n) = 6x/((4n − 1)(1 + x^(2n))²): our prefactor minus the paper's 6/(4n − 1), largest over n = 2..{last}"),
                0.0,
            ),
            super::exact_value(largest_p0),
        ),
    ];
    Report {
        scene: "degenerate",
        title: "Degenerate contact on a thin compressible layer: h = 1 + x^(2n) + η p, formulas in n".into(),
        parameters: vec![("n", serde_json::json!("general"))],
        model: super::model::winkler(super::model::rigid_gap(Expr::symbol(Name::N))),
        method: vec![format!(
            "Each coefficient is a rational function of $n$ (of degree below 12); it is recovered exactly from the per-$n$ results at {} consecutive $n \\ge 2$ by rational reconstruction and checked against all of them, which proves the identity. Valid for every integer $n \\ge 1$ (at $n = 1$ by evaluation: $\\csc(3\\pi/2) = -1$).",
            g.samples
        )],
        series: vec![
            Series::lift(
                "L = L_1\\eta + O(\\eta^2)",
                vec![zero(), csc_formula(&g.lift1)],
            ),
            Series::pressure(
                "p = p_0 + O(\\eta)",
                vec![p0],
            ),
            Series::flux_constant(
                "C = C_0 + C_1\\eta + O(\\eta^2)",
                vec![rational_formula(&g.load0), zero()],
            ),
            Series::torque(
                "\\Gamma = \\Gamma_0 + \\Gamma_1\\eta + O(\\eta^2)",
                vec![csc_formula(&g.torque0), zero()],
            ),
        ],
        facts: Vec::new(),
        checks,
        tables: Vec::new(),
        records: Vec::new(),
        command: "derive",
        extra: Vec::new(),
        notes: vec!["p₁ has no closed form in the class for n ≥ 2; see `--n N` for its integral form".into()],
    }
}
