//! The journal bearing (paper §9) as a report: exact forces of every order reported at a given
//! eccentricity, the closed forms, series and asymptotes, the paper's claims, and sweeps.
//! Every formula is a formula of the one notation ([`crate::notation`]).

use crate::exact::{PiMultiple, Rational};
use crate::export::plot::{Curve, CurveStyle, Plot};
use crate::export::{model_line, Fact, Quantity, Report, Series, Statement};
use crate::export::{Cell, Column, Record, Table};
use crate::notation::{Expr, Function, Symbol};
use crate::numeric::journal::{solve, JournalNumeric, JournalNumericError, JournalParams};
use crate::perturb::journal::ball::{
    self, eval_eccentricity, eval_t, rounded_at, Ball, BallError, EccentricityPoint,
};
use crate::perturb::journal::{
    ClassError, EccentricityFunction, HigherOrders, JournalBearing, RigidTorque,
    SmallEccentricitySeries, SurdSum, TFunction, TorqueOrders, SOMMERFELD_T,
};
use crate::study::dimensional::{Monomial, Symbol as Physical};
use crate::study::journal::{
    asymptotes, contact_coefficient, decimal_rational, paper_fits, Asymptotes,
};
use crate::value::{Check, Claim};
use std::f64::consts::PI;

/// Highest order in $\eta$ reported (orders 2 and 3 numerically).
pub const ORDERS: usize = 3;
/// Order in $\varepsilon$ of the exact small-eccentricity series printed in the report.
const SERIES_ORDER: usize = 11;

/// Where building a journal report failed.
#[derive(Debug, thiserror::Error)]
pub enum JournalError {
    #[error(transparent)]
    Class(#[from] ClassError),
    #[error(transparent)]
    Numeric(#[from] JournalNumericError),
    /// Bad input: the exact $\varepsilon_x^2 + \varepsilon_z^2$ of the decimals given is not below 1.
    #[error("εx = {eps_x}, εz = {eps_z}: the gap closes (εx² + εz² {sum}, not below 1); εx accepts {x} and εz {z}, with εx² + εz² < 1",
        x = crate::perturb::journal::JournalBearing::EPS_X.accepted(),
        z = crate::perturb::journal::JournalBearing::EPS_Z.accepted())]
    GapCloses {
        eps_x: String,
        eps_z: String,
        sum: String,
    },
    #[error("evaluating an exact form at the input")]
    Rounding(#[from] BallError),
    #[error("the closed forms of orders 2 and 3 could not be recovered from their exact values")]
    Reconstruction,
}

/// $\varepsilon^2 = \varepsilon_x^2 + \varepsilon_z^2$ exactly, for the decimals the inputs read as.
pub fn exact_square(eps_x: f64, eps_z: f64) -> Rational {
    let (ex, ez) = (decimal_rational(eps_x), decimal_rational(eps_z));
    &(&ex * &ex) + &(&ez * &ez)
}

/// The exact $\varepsilon^2$ of the input, or why the gap closes. The check is exact: in `f64`
/// $0.5376^2 + 0.8432^2$ is $1 - 2^{-52}$, while the decimals give exactly 1.
pub fn open_gap(eps_x: f64, eps_z: f64) -> Result<Rational, JournalError> {
    let closes = |sum: String| JournalError::GapCloses {
        eps_x: crate::export::number(eps_x),
        eps_z: crate::export::number(eps_z),
        sum,
    };
    if !eps_x.is_finite() || !eps_z.is_finite() {
        return Err(closes("is not finite".into()));
    }
    let u = exact_square(eps_x, eps_z);
    let excess = &u - &Rational::one();
    match excess.signum() {
        -1 => Ok(u),
        0 => Err(closes("= 1 exactly".into())),
        _ => Err(closes(format!(
            "= 1 + {}",
            crate::export::number(excess.to_f64())
        ))),
    }
}

/// The direction cosine $c/\varepsilon$ ($c = \varepsilon_x$ or $\pm\varepsilon_z$), with
/// `at_zero` its value by convention at $\varepsilon = 0$ ($\varphi = 0$).
fn direction(c: &Rational, at_zero: i64, p: &EccentricityPoint) -> Result<Ball, BallError> {
    if p.u.is_zero() {
        return Ok(Ball::integer(at_zero, p.prec));
    }
    Ball::rational(c, p.prec).div(&p.eps)
}

/// The correctly rounded value of $F(t)$, times a direction cosine $(c, \text{value at } \varepsilon = 0)$.
fn t_value(
    f: &TFunction,
    factor: Option<(&Rational, i64)>,
    u: &Rational,
) -> Result<f64, BallError> {
    rounded_at(u, &|p| {
        let v = eval_t(f, p)?;
        match factor {
            None => Ok(v),
            Some((c, z)) => Ok(v.mul(&direction(c, z, p)?)),
        }
    })
}

/// The correctly rounded value of a class function at $\varepsilon^2 = u$.
fn class_value(f: &EccentricityFunction, u: &Rational) -> Result<f64, BallError> {
    rounded_at(u, &|p| eval_eccentricity(f, p))
}

/// How orders 2 and 3 are known: their forms in $t$ are derived exactly — interpolated through
/// exact values with a proved bound on the degree (`HigherOrders::degree_bounds`) — and
/// evaluated in ball arithmetic.
const INTERPOLATED: &str = "exact rational function of t (Newton interpolation through exact values, as many as a proved degree bound requires), evaluated at the exact input in ball arithmetic and correctly rounded";

/// The eccentricity, the variable of every closed form.
const EPS: Symbol = Symbol::EPSILON;

/// The names of the coefficients, for the left-hand sides of statements.
fn flux_constant_name() -> Expr {
    Symbol::lhs("C₀(ε)", "C_0(\\varepsilon)")
}
fn sommerfeld_name() -> Expr {
    Symbol::lhs("F_t,0(ε)", "F_{t,0}(\\varepsilon)")
}
fn lift_name() -> Expr {
    Symbol::lhs("C_j(ε)", "C_j(\\varepsilon)")
}
fn force_t2_name() -> Expr {
    Symbol::lhs("F_t,2", "F_{t,2}")
}
fn load2_name() -> Expr {
    Symbol::lhs("C₂", "C_2")
}
fn force_r3_name() -> Expr {
    Symbol::lhs("F_r,3", "F_{r,3}")
}

/// $t = \varepsilon/(1 + \sqrt{1-\varepsilon^2})$.
fn sommerfeld_t() -> Expr {
    let e = Expr::symbol(EPS);
    Expr::quotient(
        e.clone(),
        Expr::one() + Expr::sqrt(Expr::one() - Expr::powi(e, 2)),
    )
}

/// The correctly rounded `f64` of $\pi^a\sum_i q_i\sqrt{r_i}$ (a radicand may exceed the `f64` range).
fn rounded(v: &SurdSum) -> Result<f64, BallError> {
    ball::correctly_rounded(&|prec| {
        let pi = Ball::pi(prec).powi(v.pi_power);
        let mut sum = Ball::integer(0, prec);
        for (q, r) in &v.terms {
            let term = Ball::rational(q, prec)
                .mul(&pi)
                .mul(&Ball::sqrt_of(&Rational::from_integer(r.clone()), prec));
            sum = sum.add(&term);
        }
        Ok(sum)
    })
}

/// An exact value at the input with its correctly rounded `f64`.
fn exact(v: &SurdSum) -> Result<Quantity, JournalError> {
    if v.is_zero() {
        return Ok(exact_zero());
    }
    Ok(Quantity::Closed {
        expr: v.to_expr(),
        value: rounded(v)?,
        method: "exact",
    })
}

/// An exact function of $\varepsilon$ with an odd power of $\varepsilon$, times the component
/// $c$ over $\varepsilon$: $c\,F(\varepsilon)/\varepsilon$ at $\varepsilon^2 = u$.
fn component(f: &EccentricityFunction, c: &Rational, u: &Rational) -> SurdSum {
    let (q, radicand) = f
        .div_eps(1)
        .at_square(u)
        .expect("forces are odd in ε: F/ε is a function of ε²");
    SurdSum::new(f.pi_power(), [(&q * c, radicand)])
}

/// A closed form in $t$ at $\varepsilon^2 = u$, exactly: $c\,F/\varepsilon$ for a force (odd
/// in $t$), $c\,F$ for a flux constant (even).
fn t_exact(f: &TFunction, c: &Rational, u: &Rational) -> SurdSum {
    let (_, v) = f
        .reduced_at_square(u)
        .expect("the closed forms pair 1 − t with 1 + t: each has one parity in t");
    SurdSum::new(f.pi_power, v.terms()).scale(c)
}

/// A closed form of order 2 or 3 at the input: its exact value in $\pi\,\mathbb Q(\sqrt{1-\varepsilon^2})$
/// and the value of the ball evaluation of its form in $t$, correctly rounded.
fn closed_t(v: &SurdSum, value: f64) -> Quantity {
    if v.is_zero() {
        return exact_zero();
    }
    Quantity::Closed {
        expr: v.to_expr(),
        value,
        method: INTERPOLATED,
    }
}

fn exact_zero() -> Quantity {
    Quantity::Number(PiMultiple::rational(Rational::zero()))
}

/// $\varepsilon$ for people: near contact as $1 - (1-\varepsilon)$, whose digits the `f64` of
/// $\varepsilon$ would lose (it may even round to 1).
fn eps_text(a: &Asymptotes) -> String {
    if a.gap < 1e-4 {
        format!("1 − {}", crate::export::number(a.gap))
    } else {
        crate::export::number(a.eps)
    }
}

/// $K(1-\varepsilon)^{x}$ with $K = q\,\sqrt2^{[\cdot]}\pi^a$: a contact law.
fn contact_law(q: &Rational, sqrt2: bool, pi_power: u32, exponent: &Rational) -> Expr {
    Expr::product([
        Expr::rational(q),
        if sqrt2 {
            Expr::sqrt(Expr::int(2))
        } else {
            Expr::one()
        },
        Expr::powi(Expr::Pi, i64::from(pi_power)),
        Expr::powq(Expr::one() - Expr::symbol(EPS), exponent),
    ])
}

/// $q\,\pi\,\varepsilon$: a small-eccentricity slope times $\varepsilon$.
fn slope_law(slope: &Rational) -> Expr {
    Expr::product([Expr::rational(slope), Expr::Pi, Expr::symbol(EPS)])
}

/// $\pi^a\sum_n c_n\varepsilon^n + O(\varepsilon^K)$: a truncated Taylor series.
fn series_expr(c: &[Rational], pi: bool) -> Expr {
    let e = || Expr::symbol(EPS);
    let sum = Expr::sum(
        c.iter()
            .enumerate()
            .map(|(n, q)| Expr::rational(q) * Expr::powi(e(), n as i64)),
    );
    let body = if pi { Expr::Pi * sum } else { sum };
    body + Expr::order(Expr::powi(e(), c.len() as i64))
}

/// The first non-zero Taylor order of $F/\pi^a$ above `after`, for the $O(\cdot)$ of a law.
fn next_order(f: &EccentricityFunction, after: usize) -> i64 {
    let c = f.taylor(after + 12).expect("analytic at ε = 0");
    c.iter()
        .enumerate()
        .skip(after + 1)
        .find(|(_, q)| !q.is_zero())
        .map_or(after as i64 + 13, |(n, _)| n as i64)
}

/// Dimensional force per unit length of journal: $F = \mathcal F\,p^*R$ with
/// $p^* = \mu R^2\omega/h_0^2$, and $\eta = \mu\omega R^2H_l/((2G+\lambda)h_0^3)$ (paper eqs. jbndim, jbeta).
const SCALE_TIMES_RADIUS: &[(Physical, i64)] = &[
    (Physical::Viscosity, 1),
    (Physical::AngularVelocity, 1),
    (Physical::Radius, 3),
    (Physical::Gap, -2),
];
/// $p^* = \mu R^2\omega/h_0^2$.
const PRESSURE_SCALE: &[(Physical, i64)] = &[
    (Physical::Viscosity, 1),
    (Physical::AngularVelocity, 1),
    (Physical::Radius, 2),
    (Physical::Gap, -2),
];
const SOFTNESS: &[(Physical, i64)] = &[
    (Physical::Viscosity, 1),
    (Physical::AngularVelocity, 1),
    (Physical::Radius, 2),
    (Physical::LayerThickness, 1),
    (Physical::LayerModulus, -1),
    (Physical::Gap, -3),
];

fn monomial(factors: &[(Physical, i64)]) -> Monomial {
    let f: Vec<(Physical, Rational)> = factors
        .iter()
        .map(|(s, e)| (*s, Rational::from(*e)))
        .collect();
    Monomial::new(Rational::one(), 0, 0, &f)
}

/// The same product as a formula.
fn physical(factors: &[(Physical, i64)]) -> Expr {
    Expr::product(factors.iter().map(|(s, e)| Expr::powi(s.expr(), *e)))
}

/// The facts, the checks against the paper and the notes every journal report carries.
type SharedFacts = (Vec<Fact>, Vec<Check>, Vec<String>);

/// Facts common to a single eccentricity and a sweep: closed forms, series, asymptotes,
/// the paper's claims, the dimensional force.
fn shared_facts(j: &JournalBearing, higher: &HigherOrders) -> Result<SharedFacts, JournalError> {
    let cj = j.lift_coefficient();
    let fs = j.sommerfeld_force();
    let c0 = &j.load_constant[0];
    let mut facts = Vec::new();
    facts.push(
        Fact::list(
            "closed_forms",
            "Closed forms in the eccentricity ε = √(εx² + εz²): flux constant, Sommerfeld force, elastic lift",
            vec![
                Statement::new(flux_constant_name(), c0.to_expr(&EPS)).labelled("C_0"),
                Statement::new(sommerfeld_name(), fs.to_expr(&EPS)).labelled("F_t0"),
                Statement::new(lift_name(), cj.to_expr(&EPS)).labelled("C_j"),
            ],
        )
        .with_remark("equal, coefficient by coefficient through ε²⁴, to the exact double series in η and ε derived with no closed-form integral (tests); confirmed by the Fourier-spectral numerics to ~1e-13 for ε up to 0.999"),
    );

    let t = SOMMERFELD_T;
    let named = [
        ("F_t,2", force_t2_name(), "F_t2", &higher.force_t2),
        ("C₂", load2_name(), "C_2", &higher.load2),
        ("F_r,3", force_r3_name(), "F_r3", &higher.force_r3),
    ];
    let mut statements =
        vec![Statement::new(Expr::symbol(t.clone()), sommerfeld_t()).labelled("t")];
    statements.extend(
        named
            .iter()
            .map(|(_, lhs, label, f)| Statement::new(lhs.clone(), f.to_expr(&t)).labelled(*label)),
    );
    facts.push(
        Fact::list(
            "higher_order_closed_forms",
            "Orders 2 and 3 in closed form, rational in the Sommerfeld variable t",
            statements,
        )
        .with_remark(format!(
            "exact: the same recursion run on shapes N(t)·Π fᵢ(t)^eᵢ (fᵢ = 1 − t, 1 + t, 1 + t², t⁴ + 4t² + 1) proves that each cleared numerator has degree at most {} (F_t,2), {} (C₂), {} (F_r,3), so Newton interpolation through that many exact values at rational t plus one determines it; {} further exact values are reproduced as a check; Taylor coefficients equal the exact ε-series below, and values agree with the spectral numerics to ~1e-13 up to ε = 0.999 (tests)",
            higher.degree_bounds[0],
            higher.degree_bounds[1],
            higher.degree_bounds[2],
            higher.confirmed_at
        )),
    );

    // The series in the order of the closed forms: flux constant, forces, by order in η.
    let s = small_eccentricity_series();
    let series = [
        (flux_constant_name(), "C_0", &s.load[0], false),
        (sommerfeld_name(), "F_t0", &s.force_z[0], true),
        (lift_name(), "C_j", &s.force_x[1], true),
        (force_t2_name(), "F_t2", &s.force_z[2], true),
        (load2_name(), "C_2", &s.load[2], false),
        (force_r3_name(), "F_r3", &s.force_x[3], true),
    ];
    facts.push(
        Fact::list(
            "eccentricity_series",
            format!(
                "Exact small-eccentricity series (rational coefficients, through ε{})",
                crate::exact::pi_multiple::superscript(SERIES_ORDER as u32)
            ),
            series
                .iter()
                .map(|(lhs, label, c, pi)| {
                    Statement::new(lhs.clone(), series_expr(c, *pi)).labelled(*label)
                })
                .collect(),
        )
        .with_remark("derived independently (trigonometric polynomials in θ over Q, forces read off the pressure); equal term by term to the Taylor series of the closed forms (tests)"),
    );

    // Asymptotes, exact: the small-ε laws with their order, the contact laws K(1 − ε)^x.
    let (kq, ks2, kexp, kval) = contact_coefficient(cj);
    let (sq, ss2, sexp, sval) = contact_coefficient(fs);
    let slope = cj.taylor(1).expect("analytic")[1].clone();
    let fs_slope = fs.taylor(1).expect("analytic")[1].clone();
    let small = |f: &EccentricityFunction, slope: &Rational| {
        slope_law(slope) + Expr::order(Expr::powi(Expr::symbol(EPS), next_order(f, 1)))
    };
    let mut laws = vec![
        Statement::new(lift_name(), small(cj, &slope)).labelled("C_j (eps -> 0)"),
        Statement::asymptotic(lift_name(), contact_law(&kq, ks2, cj.pi_power(), &kexp))
            .labelled("C_j (eps -> 1)"),
        Statement::new(sommerfeld_name(), small(fs, &fs_slope)).labelled("F_t0 (eps -> 0)"),
        Statement::asymptotic(
            sommerfeld_name(),
            contact_law(&sq, ss2, fs.pi_power(), &sexp),
        )
        .labelled("F_t0 (eps -> 1)"),
    ];
    let mut contact_values = vec![format!("{kval:.6} (C_j)"), format!("{sval:.6} (F_t,0)")];
    for (text, lhs, label, f) in &named {
        let (q, r2, x) = f.contact_asymptote();
        laws.push(
            Statement::asymptotic(lhs.clone(), contact_law(&q, r2, f.pi_power, &x))
                .labelled(format!("{label} (eps -> 1)")),
        );
        let v = q.to_f64() * PI.powi(f.pi_power as i32) * if r2 { 2f64.sqrt() } else { 1.0 };
        contact_values.push(format!("{v:.6} ({text})"));
    }
    facts.push(
        Fact::list("asymptotes", "Leading behaviour at both ends (exact)", laws).with_remark(
            format!(
                "the contact coefficients K of K(1 − ε)^x are {}",
                contact_values.join(", ")
            ),
        ),
    );

    // The paper's claims, against the roots, slopes and fits computed in the study.
    let fits = paper_fits(j)?;
    let root = fits.root;
    let root_digits = format!("{:.17}", root.hi);
    let at_paper = fits.sommerfeld_at_0053;
    let slope_f = pi_multiple_f64(&slope, 1, false);
    let cubic = Expr::product([
        Expr::rational(&fits.cubic_over_pi),
        Expr::Pi,
        Expr::powi(
            Expr::symbol(Symbol::fixed(
                "εx",
                "\\varepsilon_x",
                "epsilon_x",
                "horizontal eccentricity",
            )),
            3,
        ),
    ]);
    let tangent = fits.tangent;
    let exps: Vec<String> = fits
        .local_exponents
        .iter()
        .map(|(e, x)| format!("{x:.3} at εx = {e}"))
        .collect();
    let root_error = (root.lo.abs() + f64::EPSILON * root.hi).max(f64::from_bits(1));
    let contact_text = contact_law(&kq, ks2, cj.pi_power(), &kexp).to_text();
    let mut checks = vec![
        Check::against(
            Claim::rounded("§9", "L_z = 1 at εx = 0.053", 0.053, 3),
            crate::value::Estimate::estimate(
                root.hi,
                root_error,
                "double-double bisection on the exact Sommerfeld force F_t,0(ε) = 1",
            ),
        )
        .with_evidence(format!(
            "the Sommerfeld force {} equals 1 at εx = {root_digits}…; at εx = 0.053 it is {at_paper:.6}",
            fs.to_expr(&EPS).to_text()
        )),
        Check::against(
            Claim::rounded("§9", "C_j = 115 εx + O(εx²): the slope 115", 115.0, 0),
            super::exact_value(slope_f),
        )
        .with_evidence(format!(
            "the exact slope is {} = {slope_f:.6}; 115 is {:.1} % high, and the correction is O(εx³) ({}), not O(εx²)",
            (Expr::rational(&slope) * Expr::Pi).to_text(),
            100.0 * (115.0 / slope_f - 1.0),
            cubic.to_text()
        )),
        Check::against(
            Claim::exact("§9", "C_j ≈ 12.3 (1 − εx)^−3 as εx → 1: the exponent −3", -3.0),
            super::exact_value(kexp.to_f64()),
        )
        .with_evidence(format!(
            "exactly, C_j ~ {contact_text} = {kval:.4}(1 − ε)^({kexp}) (ε = εx here); the true C_j over the paper's form is {} and grows as (1 − εx)^({}). The local exponent d ln C_j/d ln(1 − εx) is {}, and passes −3 at εx = {tangent:.4}, where the paper's form is off by {:.1} %: 12.3 (1 − εx)^−3 is a local fit around εx ≈ {tangent:.2}, not the limit",
            fits.ratios
                .iter()
                .map(|(e, r)| format!("{r:.3} at {e}"))
                .collect::<Vec<_>>()
                .join(", "),
            &kexp + &Rational::from(3),
            exps.join(", "),
            100.0 * (fits.ratio_at_tangent - 1.0)
        )),
    ];
    checks.extend(thin_layer_identity(&[
        (named[0].0, named[0].3),
        (named[1].0, named[1].3),
        (named[2].0, named[2].3),
    ]));
    let mut paper_notes = vec![
        "sign convention: the paper writes L = ∫ p (cos θ, sin θ) dθ and calls it the force on the inner cylinder; with its Reynolds equation and v_θ = −1 at r = R that integral is −F, the negative of the film's force on the inner cylinder F = −∮ p n. Its stated L_z = +1 and L_x > 0 are the signs of F, which this report gives".to_string(),
    ];

    // Dimensional force: F_dim = F p* R, with F_1 = C_j η.
    let lift_units: Vec<(Physical, i64)> = {
        let mut m: Vec<(Physical, i64)> = Vec::new();
        for (s, e) in SCALE_TIMES_RADIUS.iter().chain(SOFTNESS) {
            match m.iter_mut().find(|(t, _)| t == s) {
                Some((_, k)) => *k += e,
                None => m.push((*s, *e)),
            }
        }
        m
    };
    let lift_dim = monomial(&lift_units);
    let f_r = Expr::symbol(Symbol::fixed(
        "F_r",
        "F_r",
        "F_r",
        "dimensional elastic lift per unit length, along the line of centres (N/m)",
    ));
    let f_t = Expr::symbol(Symbol::fixed(
        "F_t",
        "F_t",
        "F_t",
        "dimensional Sommerfeld force per unit length, across the line of centres (N/m)",
    ));
    let p_star = Expr::symbol(Symbol::fixed(
        "p*",
        "p^*",
        "p_star",
        "pressure scale mu*omega*R^2/h_0^2 (Pa)",
    ));
    facts.push(
        Fact::list(
            "dimensional_force",
            "Dimensional force per unit length (Table 1, journal row), leading order in each direction",
            vec![
                Statement::new(f_r, cj.to_expr(&EPS) * physical(&lift_units)).labelled("F_r"),
                Statement::new(f_t, fs.to_expr(&EPS) * physical(SCALE_TIMES_RADIUS)).labelled("F_t"),
                Statement::new(p_star, physical(PRESSURE_SCALE)).labelled("p_star"),
                Statement::new(Expr::symbol(Symbol::ETA), physical(SOFTNESS)).labelled("eta"),
            ],
        )
        .with_remark("F_r is C_j(ε)·η·p*R (the elastic lift, along the line of centres), F_t is F_t,0(ε)·p*R (the rigid Sommerfeld force, across it); the surface displacement is H_l p*/(2G + λ) = η h₀"),
    );
    // §9's formula, μ²ω²R⁵H_l/((2G + λ)h₀⁵), and Table 1's, which prints μ to the first power.
    let section9: &[(Physical, i64)] = &[
        (Physical::Viscosity, 2),
        (Physical::AngularVelocity, 2),
        (Physical::Radius, 5),
        (Physical::LayerThickness, 1),
        (Physical::LayerModulus, -1),
        (Physical::Gap, -5),
    ];
    checks.push(
        Check::against(
            Claim::exact(
                "§9",
                format!("F_r = C_j {}", physical(section9).to_text()),
                monomial(section9).at_primes(),
            ),
            super::exact_value(lift_dim.at_primes()),
        )
        .with_evidence(super::AT_PRIMES),
    );
    let table1: &[(Physical, i64)] = &[
        (Physical::Viscosity, 1),
        (Physical::AngularVelocity, 2),
        (Physical::Radius, 5),
        (Physical::LayerThickness, 1),
        (Physical::LayerModulus, -1),
        (Physical::Gap, -5),
    ];
    let row = Check::against(
        Claim::exact(
            "Table 1, journal row",
            "C_j μω²R²H_lR³/((2G + λ)h₀⁵)",
            monomial(table1).at_primes(),
        ),
        super::exact_value(lift_dim.at_primes()),
    );
    checks.push(
        if monomial(table1).mul(&monomial(&[(Physical::Viscosity, 1)])) == lift_dim {
            row.explained_as_slip("a typo: μ¹ for μ² (dimensionally a speed, not a force per length); §9's own formula has μ²")
        } else {
            row.with_evidence(super::AT_PRIMES)
        },
    );
    paper_notes.extend([
        "F = −∮ p n dθ is the film's force on the inner cylinder; r is the direction of the outer cylinder's centre (εx, εz)/ε, t is r turned by +90°. At εz = 0, F_x = F_r (the lift) and F_z = F_t".into(),
        "orders 0 and 1 are exact (algebraic in ε) and given exactly at the input (the decimals as given); orders 2 and 3 are exact rational functions of t = ε/(1 + √(1 − ε²)) (interpolated through exact values with a proved degree bound; also confirmed by the ε-series and the numerics), given exactly at the input as elements of π·Q(√(1 − ε²)) and evaluated in ball arithmetic, correctly rounded; the zeros F_r,0, F_t,1, C₁, F_r,2, F_t,3, C₃ follow from the symmetry (η, p(θ)) → (−η, −p(−θ)) (F_r odd, F_t and C even in η) and are confirmed by the numerics".into(),
    ]);
    Ok((facts, checks, paper_notes))
}

/// The cross-engine identity: near contact the journal's film is locally a thin layer under a
/// parabolic gap, so the contact coefficients of F_t,2, C₂ and F_r,3 are the thin layer's Γ₂,
/// C₂ and L₃ scaled by 4, 2 and 4 — times √2 for the half-integer powers of 1 − ε, which
/// come from 1 − t ~ √(2(1 − ε)) (the claim computed by the thin-layer engine).
fn thin_layer_identity(named: &[(&str, &TFunction); 3]) -> Vec<Check> {
    let s = crate::perturb::ThinLayerSeries::derive(3, |_, _| {})
        .expect("the rigid series has no singular step");
    let four = Rational::from(4);
    let thin = [
        (
            "4√2 Γ₂",
            pi_multiple_f64(&(&four * &s.torque_over_pi[2]), 1, true),
        ),
        ("2 C₂", (&Rational::from(2) * &s.flux_constant[2]).to_f64()),
        (
            "4√2 L₃",
            pi_multiple_f64(&(&four * &s.lift_over_pi[3]), 1, true),
        ),
    ];
    named
        .iter()
        .zip(thin)
        .map(|((name, f), (scaled, value))| {
            let (q, r2, x) = f.contact_asymptote();
            let k = pi_multiple_f64(&q, f.pi_power, r2);
            Check::against(
                Claim::exact(
                    "thin-layer engine",
                    format!("{name} ~ K (1 − ε)^({x}) near contact, K = the thin layer's {scaled}"),
                    value,
                ),
                super::exact_value(k),
            )
        })
        .collect()
}

/// The correctly rounded `f64` of $q\,\pi^k$ (times $\sqrt2$ if `sqrt2`): the value of a
/// check whose error is stated as zero, rounded once from an enclosure, not from a product of
/// rounded factors (which missed 4√2 Γ₂ = −273√2π/160 and 4√2 L₃ by an ulp).
fn pi_multiple_f64(q: &Rational, pi_power: u32, sqrt2: bool) -> f64 {
    if q.is_zero() {
        return 0.0;
    }
    let enclose = |prec: u64| -> Result<Ball, BallError> {
        let v = Ball::rational(q, prec).mul(&Ball::pi(prec).powi(pi_power));
        Ok(if sqrt2 {
            v.mul(&Ball::sqrt_of(&Rational::from(2), prec))
        } else {
            v
        })
    };
    // A nonzero rational times π^k (k ≥ 1) or √2 is irrational, never a rounding midpoint, so
    // Ziv's loop ends; with neither factor the value is the rational, rounded exactly.
    ball::correctly_rounded(&enclose)
        .unwrap_or_else(|_| enclose(ball::MAX_PRECISION).map_or(f64::NAN, |b| b.midpoint_f64()))
}

/// The horizontal and vertical eccentricities, as the model names them.
const EPS_X: Symbol = Symbol::fixed(
    "εx",
    "\\varepsilon_x",
    "epsilon_x",
    "horizontal offset of the outer centre, in units of the clearance",
);
const EPS_Z: Symbol = Symbol::fixed(
    "εz",
    "\\varepsilon_z",
    "epsilon_z",
    "vertical offset of the outer centre, in units of the clearance",
);

/// The model equations, from the one notation: Reynolds in θ, the gap, periodicity, zero
/// mean pressure, and the force.
fn model(forces: bool) -> Vec<(String, String)> {
    use super::model::{self as m, sym};
    let theta = || sym(Symbol::THETA);
    let two_pi = || Expr::int(2) * Expr::Pi;
    let flux = Expr::int(6) * sym(m::H)
        + Expr::powi(sym(m::H), 3) * Expr::derivative(sym(m::P), Symbol::THETA);
    let reynolds = Statement::new(Expr::derivative(flux, Symbol::THETA), Expr::zero());
    let rigid = Expr::one()
        + sym(EPS_X) * Expr::call(Function::Cos, theta())
        + sym(EPS_Z) * Expr::call(Function::Sin, theta());
    let periodic = Statement::new(
        Expr::named(m::P, [theta() + two_pi()]),
        Expr::named(m::P, [theta()]),
    );
    let mean = Statement::new(
        Expr::integral(sym(m::P), Symbol::THETA, Expr::zero(), two_pi()),
        Expr::zero(),
    );
    let force = |name: &'static str, latex: &'static str, f: Function| {
        Statement::new(
            Symbol::lhs(name, latex),
            -Expr::integral(
                sym(m::P) * Expr::call(f, theta()),
                Symbol::THETA,
                Expr::zero(),
                two_pi(),
            ),
        )
    };
    let mut lines = vec![
        model_line(&[reynolds, m::gap(rigid, sym(m::P))]),
        model_line(&[periodic, mean]),
        model_line(&[
            force("F_x", "F_x", Function::Cos),
            force("F_z", "F_z", Function::Sin),
        ]),
    ];
    if forces {
        // The shear stresses on the journal (θ-component, units μωR/h₀) and on the outer
        // cylinder (in the journal's sense), and the torques they exert.
        let h = || sym(m::H);
        let hp = || {
            Expr::quotient(
                h() * Expr::derivative(sym(m::P), Symbol::THETA),
                Expr::int(2),
            )
        };
        let over_h = || Expr::quotient(Expr::one(), h());
        let torque = |name: &'static str, latex: &'static str, integrand: Expr| {
            Statement::new(
                Symbol::lhs(name, latex),
                Expr::integral(integrand, Symbol::THETA, Expr::zero(), two_pi()),
            )
        };
        lines.push(model_line(&[
            torque("M", "M", over_h() - hp()),
            torque("M_o", "M_o", over_h() + hp()),
        ]));
    }
    lines
}

fn method(forces: bool) -> Vec<String> {
    let mut lines = vec![
        "Integrated once, $h^3p' = C - 6h$; periodicity fixes $C$, volume conservation the constant in $p$. The problem is rotation invariant, so it is solved at $\\varepsilon = \\sqrt{\\varepsilon_x^2+\\varepsilon_z^2}$ along the line of centres and turned by $\\varphi = \\operatorname{atan2}(\\varepsilon_z, \\varepsilon_x)$.".into(),
        "Rigid: all integrals are $I_m = \\int_0^{2\\pi}(1+\\varepsilon\\cos\\theta)^{-m}d\\theta = 2\\pi\\,Q_{m-1}(\\varepsilon^2)(1-\\varepsilon^2)^{-(2m-1)/2}$ with $Q_n(u) = s^nP_n(1/s)$, $s^2 = 1-u$ (Legendre), and $J_m = (I_{m-1}-I_m)/\\varepsilon$: $C_0 = 6I_2/I_3$, $F_{t,0} = 6J_2 - C_0J_3$.".into(),
        "First order: $p_1' = C_1h_0^{-3} + p_0(12h_0^{-3} - 3C_0h_0^{-4})$ and $\\sin\\theta\\,(12h_0^{-3} - 3C_0h_0^{-4}) = -p_0''/\\varepsilon$, so $C_j = \\int p_1'\\sin\\theta\\,d\\theta = \\frac1\\varepsilon\\int_0^{2\\pi}(p_0')^2d\\theta = (C_0^2I_6 - 12C_0I_5 + 36I_4)/\\varepsilon$.".into(),
        "Orders 2 and 3: with the Sommerfeld substitution $1+\\varepsilon\\cos\\theta = s^2/(1-\\varepsilon\\cos\\psi)$ every $p_k$ is a trigonometric polynomial in $\\psi$, and $\\int_0^{2\\pi}\\cos n\\psi\\,d\\psi/(1-\\varepsilon\\cos\\psi) = 2\\pi t^n/s$ with $t = \\varepsilon/(1+s)$; at rational $t$ ($\\varepsilon = 2t/(1+t^2)$, $s = (1-t^2)/(1+t^2)$) every order is an exact rational (times $\\pi$), and $F_{t,2}$, $C_2$, $F_{r,3}$ are derived as rational functions of $t$: the recursion run on the shapes $N(t)\\prod_i f_i(t)^{e_i}$ bounds the degree of each cleared numerator, and Newton interpolation through one more exact value than that bound determines it (further values re-check it). The closed forms are derived so once and stored (`src/perturb/journal/closed_forms.txt`); the tests re-derive them and fail if the stored forms differ, so a command evaluates them without re-deriving.".into(),
        "Checks: an exact double series in $\\eta$ and $\\varepsilon$ (trigonometric polynomials over $\\mathbb Q$, forces read off the pressure, no closed-form integral) equals the closed forms' Taylor coefficients; a Fourier-spectral solve in $\\theta$ (FFT, nodes doubled until the forces settle; error estimate = twice the change from half the nodes + rounding) gives orders 0–3 at any $\\varepsilon < 1$.".into(),
    ];
    if forces {
        lines.extend([
            "Friction torque. Across the film (distance $y$ from the journal, $v_\\theta = -1$ at $y = 0$, $0$ at $y = h$), $v_\\theta = \\tfrac12p'(y^2 - yh) - (1 - y/h)$, so the film's shear traction on the journal is $\\partial_yv_\\theta|_0 = 1/h - hp'/2$ and on the outer cylinder $-\\partial_yv_\\theta|_h = -(1/h + hp'/2)$, in units of $\\mu\\omega R/h_0$ (the lubrication scalings of §9: $p^* = \\mu\\omega R^2/h_0^2$). The pressure acts through each cylinder's axis; the shear traction times the arm $R$ over the circumference $R\\,d\\theta$ gives the torque per unit length in units of $\\mu\\omega R^3/h_0$: $M = \\int_0^{2\\pi}(1/h - hp'/2)\\,d\\theta$ on the journal, positive against its rotation, and $M_o = \\int_0^{2\\pi}(1/h + hp'/2)\\,d\\theta$ on the outer cylinder in the journal's sense. Their difference, $-\\int hp'\\,d\\theta = \\int p\\,\\partial_\\theta h\\,d\\theta = \\varepsilon_xF_z - \\varepsilon_zF_x$ ($= \\varepsilon F_t$), is the couple of the pressure force about the offset axes: the film's moment balance.".into(),
            "With $hp' = C/h^2 - 6/h$, $M = \\int(4/h - C/(2h^2))\\,d\\theta$ and $M_o = \\int(C/(2h^2) - 2/h)\\,d\\theta$: rigid, $M_0 = 4I_1 - \\tfrac12C_0I_2 = 4\\pi(1+2\\varepsilon^2)/((2+\\varepsilon^2)\\sqrt{1-\\varepsilon^2})$ and $M_{o,0} = 4\\pi\\sqrt{1-\\varepsilon^2}/(2+\\varepsilon^2)$, the classical full-Sommerfeld torques (Petrov's $2\\pi$ at $\\varepsilon = 0$). Softly, in the Sommerfeld variable, $\\int d\\theta/h = s^{-1}\\int\\gamma\\,d\\psi$ and $\\int d\\theta/h^2 = s^{-3}\\int D\\gamma^2\\,d\\psi$ are finite sums at every order, so $M_2$ and $M_{o,2}$ are derived as $F_{t,2}$ is (rational functions of $t$, proved degree bounds, Newton interpolation); $M_1 = M_3 = 0$ since $(\\eta, p(\\theta)) \\mapsto (-\\eta, -p(-\\theta))$ leaves $\\int f(h)\\,d\\theta$ unchanged. The Fourier-spectral check reads the torques off $1/h \\mp hp'/2$ on its grid, not off these identities.".into(),
        ]);
    }
    lines
}

/// The exact small-ε series printed in every report, derived once per process.
fn small_eccentricity_series() -> &'static SmallEccentricitySeries {
    static SERIES: std::sync::OnceLock<SmallEccentricitySeries> = std::sync::OnceLock::new();
    SERIES.get_or_init(|| SmallEccentricitySeries::derive(SERIES_ORDER, ORDERS))
}

/// Closer to contact than this the f64 spectral solve cannot settle within its node limit
/// (at 1 − ε = 1e-7 the forces still change by 1e-9 at 262144 nodes), so it is not attempted.
const SPECTRAL_CLOSEST_GAP: f64 = 5e-7;

/// The closed forms of orders 2 and 3, as derived by [`HigherOrders::derive`] (the recursion
/// solved exactly at about 180 rational points) and stored: the tests re-derive them and
/// require the stored file to match ([`crate::perturb::journal::stored`]).
fn higher_orders() -> Result<&'static HigherOrders, JournalError> {
    crate::perturb::journal::stored::stored()
        .map(|(higher, _)| higher)
        .ok_or(JournalError::Reconstruction)
}

/// The spectral check, or why it could not settle; other failures are errors.
fn checked_numerics(
    a: &Asymptotes,
) -> Result<Result<JournalNumeric, JournalNumericError>, JournalError> {
    if a.eps >= 1.0 {
        // The exact ε is below 1, but its f64 rounds to 1: nothing for the numerics to resolve.
        return Ok(Err(JournalNumericError::RoundsToContact(a.gap)));
    }
    if a.gap < SPECTRAL_CLOSEST_GAP {
        return Ok(Err(JournalNumericError::TooCloseToContact {
            gap: a.gap,
            closest: SPECTRAL_CLOSEST_GAP,
        }));
    }
    match solve(a.eps, 0.0, &JournalParams::default()) {
        Ok(n) => Ok(Ok(n)),
        Err(
            why @ (JournalNumericError::NotConverged { .. } | JournalNumericError::Unresolved(_)),
        ) => Ok(Err(why)),
        Err(e) => Err(e.into()),
    }
}

/// The friction torques' closed forms: rigid in ε, order 2 in t.
struct TorqueForms {
    rigid: RigidTorque,
    orders: &'static TorqueOrders,
}

/// $M_2$ and $M_{o,2}$ as derived by [`TorqueOrders::derive`] (the recursion to order 2 at
/// about 80 rational points) and stored with the other soft orders.
fn torque_orders() -> Result<&'static TorqueOrders, JournalError> {
    crate::perturb::journal::stored::stored()
        .map(|(_, torques)| torques)
        .ok_or(JournalError::Reconstruction)
}

fn torque_forms(j: &JournalBearing) -> Result<TorqueForms, JournalError> {
    Ok(TorqueForms {
        rigid: j.rigid_torque()?,
        orders: torque_orders()?,
    })
}

fn torque_name() -> Expr {
    Symbol::lhs("M₀(ε)", "M_0(\\varepsilon)")
}
fn outer_torque_name() -> Expr {
    Symbol::lhs("M_o,0(ε)", "M_{o,0}(\\varepsilon)")
}
fn torque2_name() -> Expr {
    Symbol::lhs("M₂", "M_2")
}
fn outer_torque2_name() -> Expr {
    Symbol::lhs("M_o,2", "M_{o,2}")
}

/// How the torques are defined (LaTeX, as the other series' definitions).
const TORQUE_DEFINITION: &str = "M = \\int_0^{2\\pi}\\Bigl(\\frac1h - \\frac{h\\,p'}{2}\\Bigr)d\\theta = \\sum_k M_k\\eta^k\\ \\text{(on the journal, against its rotation; units } \\mu\\omega R^3/h_0 \\text{ per unit length)}";
const OUTER_TORQUE_DEFINITION: &str = "M_o = \\int_0^{2\\pi}\\Bigl(\\frac1h + \\frac{h\\,p'}{2}\\Bigr)d\\theta = \\sum_k M_{o,k}\\eta^k\\ \\text{(on the outer cylinder about its axis, in the journal's sense)}";

/// A function of $\varepsilon^2$ at the input, exactly.
fn even_exact(f: &EccentricityFunction, u: &Rational) -> SurdSum {
    let (q, r) = f.at_square(u).expect("the torques are even in ε");
    SurdSum::new(f.pi_power(), [(q, r)])
}

/// The torque series at the input, and the torque balance $M_k - M_{o,k} = \varepsilon F_{t,k}$
/// checked exactly there (orders 0 and 2; 1 and 3 vanish).
fn torque_at(
    t: &TorqueForms,
    j: &JournalBearing,
    higher: &HigherOrders,
    u: &Rational,
) -> Result<(Vec<Series>, String), JournalError> {
    let one = Rational::one();
    let m0 = even_exact(&t.rigid.journal, u);
    let mo0 = even_exact(&t.rigid.outer, u);
    let m2 = t_exact(&t.orders.torque2, &one, u);
    let mo2 = t_exact(&t.orders.outer_torque2, &one, u);
    // εF_t,k = ε²·(F_t,k/ε).
    let ef0 = component(j.sommerfeld_force(), &one, u).scale(u);
    let ef2 = t_exact(&higher.force_t2, &one, u).scale(u);
    let minus = Rational::from(-1);
    let closes = |m: &SurdSum, mo: &SurdSum, ef: &SurdSum| {
        SurdSum::new(
            1,
            m.terms
                .iter()
                .cloned()
                .chain(mo.scale(&minus).terms)
                .chain(ef.scale(&minus).terms),
        )
        .is_zero()
    };
    let balance = if closes(&m0, &mo0, &ef0) && closes(&m2, &mo2, &ef2) {
        "torque balance: M_k − M_o,k = ε F_t,k (the pressure couple: the film's moment balance about the journal's axis) holds exactly at the input for k = 0 and 2 (M₁ = M₃ = 0 by symmetry)".to_string()
    } else {
        "torque balance: M_k − M_o,k ≠ ε F_t,k at the input: DISAGREEMENT".to_string()
    };
    let entries =
        |m0: &SurdSum, m2: &SurdSum, f2: &TFunction| -> Result<Vec<Quantity>, JournalError> {
            Ok(vec![
                exact(m0)?,
                exact_zero(),
                closed_t(m2, t_value(f2, None, u)?),
                exact_zero(),
            ])
        };
    let series = vec![
        // The key of every scene's axial torque; named M here, the friction torque
        // (positive against the journal's rotation: −T in the other scenes' sense of rotation).
        Series {
            title: "Friction torque on the journal M by order".into(),
            symbol: "M",
            latex_symbol: "M",
            ..Series::axial_torque(TORQUE_DEFINITION, entries(&m0, &m2, &t.orders.torque2)?)
        },
        Series {
            key: "outer_torque",
            title: "Torque on the outer cylinder M_o by order".into(),
            symbol: "Mo",
            latex_symbol: "{M_o}",
            definition: OUTER_TORQUE_DEFINITION.into(),
            entries: entries(&mo0, &mo2, &t.orders.outer_torque2)?,
        },
    ];
    Ok((series, balance))
}

/// Torque per unit length: $M_{\rm dim} = M\,\mu\omega R^3/h_0$.
const TORQUE_SCALE: &[(Physical, i64)] = &[
    (Physical::Viscosity, 1),
    (Physical::AngularVelocity, 1),
    (Physical::Radius, 3),
    (Physical::Gap, -1),
];

/// Near contact the journal's film is the thin layer's (see [`torque_facts`]): the contact
/// coefficients of $M_2$ and $M_{o,2}$ are $2\sqrt2\,(I_2 \pm F_2/2)$ with the thin layer's
/// load moments, computed by its own recursion (`Questions { loads }`).
fn torque_contact_checks(t: &TorqueForms) -> Vec<Check> {
    use crate::perturb::recursion::{derive_with, Questions};
    let Ok(thin) = derive_with(
        &crate::contact::Cylinder,
        &crate::response::Winkler,
        2,
        Questions { loads: true },
        |_| {},
    ) else {
        return Vec::new();
    };
    let Some(loads) = thin.loads else {
        return Vec::new();
    };
    let half = Rational::ratio(1, 2);
    let two = Rational::from(2);
    let (i2, f2) = (&loads.inverse_gap[2], &(&loads.form[2] * &half));
    [
        (
            "M₂",
            &t.orders.torque2,
            &two * &(i2 + f2),
            "2√2 (I₂ + F₂/2)",
        ),
        (
            "M_o,2",
            &t.orders.outer_torque2,
            &two * &(i2 - f2),
            "2√2 (I₂ − F₂/2)",
        ),
    ]
    .into_iter()
    .map(|(name, f, thin_q, scaled)| {
        let (q, r2, x) = f.contact_asymptote();
        Check::against(
            Claim::exact(
                "thin-layer engine",
                format!("{name} ~ K (1 − ε)^({x}) near contact, K = the thin layer's {scaled}"),
                pi_multiple_f64(&thin_q, 1, true),
            ),
            super::exact_value(pi_multiple_f64(&q, f.pi_power, r2)),
        )
    })
    .collect()
}

/// The closed forms, asymptotes and dimensional form of the torques.
fn torque_facts(t: &TorqueForms) -> Vec<Fact> {
    let tv = SOMMERFELD_T;
    let eps = || Expr::symbol(EPS);
    let balance = Statement::new(
        Symbol::lhs("M_k", "M_k") - Symbol::lhs("M_o,k", "M_{o,k}"),
        eps() * Symbol::lhs("F_t,k", "F_{t,k}"),
    )
    .labelled("balance");
    let forms = Fact::list(
        "friction_torque",
        "Friction torque on the journal M (against its rotation) and on the outer cylinder M_o, in closed form (units μωR³/h₀ per unit length)",
        vec![
            Statement::new(torque_name(), t.rigid.journal.to_expr(&EPS)).labelled("M_0"),
            Statement::new(outer_torque_name(), t.rigid.outer.to_expr(&EPS)).labelled("M_o0"),
            Statement::new(torque2_name(), t.orders.torque2.to_expr(&tv)).labelled("M_2"),
            Statement::new(outer_torque2_name(), t.orders.outer_torque2.to_expr(&tv))
                .labelled("M_o2"),
            balance,
        ],
    )
    .with_remark(format!(
        "shear stress on the journal 1/h − hp′/2 (units μωR/h₀), on the outer cylinder −(1/h + hp′/2); with hp′ = C/h² − 6/h, M = ∫(4/h − C/(2h²))dθ and M_o = ∫(C/(2h²) − 2/h)dθ. M₀ and M_o,0 are the classical full-Sommerfeld friction torques (Petrov's 2π at ε = 0); M₁ = M₃ = 0 (the torques are even in η). M₂ and M_o,2: the recursion run on shapes proves cleared numerators of degree at most {} and {}; Newton interpolation through that many exact values at rational t plus one, {} more reproduced as a check; confirmed by the Fourier-spectral numerics (shear stress read off the grid) to ~1e-12 (tests). The pressure acts through each cylinder's axis; M − M_o is the couple of the pressure force about the offset axes, εF_t (exact at every order, tests)",
        t.orders.degree_bounds[0], t.orders.degree_bounds[1], t.orders.confirmed_at
    ));
    // Small ε: Taylor series; contact: K(1 − ε)^x.
    let mut laws = Vec::new();
    for (lhs, f, label) in [
        (torque_name(), &t.rigid.journal, "M_0"),
        (outer_torque_name(), &t.rigid.outer, "M_o0"),
    ] {
        let c = f.taylor(5).expect("analytic at ε = 0");
        laws.push(
            Statement::new(lhs.clone(), series_expr(&c, true))
                .labelled(format!("{label} (eps -> 0)")),
        );
        let (q, r2, x) = f.contact_asymptote();
        laws.push(
            Statement::asymptotic(lhs, contact_law(&q, r2, f.pi_power(), &x))
                .labelled(format!("{label} (eps -> 1)")),
        );
    }
    for (lhs, f, label) in [
        (torque2_name(), &t.orders.torque2, "M_2"),
        (outer_torque2_name(), &t.orders.outer_torque2, "M_o2"),
    ] {
        laws.push(
            Statement::new(lhs.clone(), series_expr(&f.taylor(5), true))
                .labelled(format!("{label} (eps -> 0)")),
        );
        let (q, r2, x) = f.contact_asymptote();
        laws.push(
            Statement::asymptotic(lhs, contact_law(&q, r2, f.pi_power, &x))
                .labelled(format!("{label} (eps -> 1)")),
        );
    }
    let asymptotes = Fact::list("torque_asymptotes", "Friction torques at both ends (exact)", laws)
        .with_remark("near contact the film is locally a thin layer under a parabolic gap (1 − ε)(1 + x²), θ − π = √(2(1 − ε)) x: η_thin = √2η(1 − ε)^(−5/2): M_k ~ √2·2^(k/2)(I_k + F_k/2)(1 − ε)^(−1/2 − 5k/2) and M_o,k ~ √2·2^(k/2)(I_k − F_k/2)(1 − ε)^(−1/2 − 5k/2), with the thin layer's load moments I_k = [η^k]∫dx/h and F_k = ∫h₀′p_k (equal, exactly, to the thin-layer engine's at k = 0 and 2: tests)");
    let m_dim = Expr::symbol(Symbol::fixed(
        "M_dim",
        "M_{\\mathrm{dim}}",
        "M_dim",
        "dimensional friction torque on the journal per unit length (N m/m)",
    ));
    let dimensional = Fact::list(
        "dimensional_torque",
        "Dimensional friction torque per unit length",
        vec![Statement::new(
            m_dim,
            (Symbol::lhs("M₀", "M_0")
                + Symbol::lhs("M₂", "M_2") * Expr::powi(Expr::symbol(Symbol::ETA), 2))
                * physical(TORQUE_SCALE),
        )
        .labelled("M_dim")],
    )
    .with_remark("+ O(η⁴); the torque the drive must supply to keep the journal turning at ω");
    vec![forms, asymptotes, dimensional]
}

/// The report for `asym derive journal --eps-x E [--eps-z E]`.
pub fn report(eps_x: f64, eps_z: f64) -> Result<Report, JournalError> {
    report_with(eps_x, eps_z, false)
}

/// The report for `asym derive journal --eps-x E [--eps-z E] [--forces]`: with `forces`, the
/// friction torques on the journal and the outer cylinder too.
pub fn report_with(eps_x: f64, eps_z: f64, forces: bool) -> Result<Report, JournalError> {
    let j = JournalBearing::derive()?;
    // The input is the decimals given: the contact check and every value are exact on them.
    let u = open_gap(eps_x, eps_z)?;
    let (ex, ez) = (decimal_rational(eps_x), decimal_rational(eps_z));
    let a = asymptotes(&j, &u)?;
    let e = a.eps;
    // The numerics only check the exact results: if they cannot settle (ε within ~1e-6 of
    // contact) or cannot resolve ε at all, the report says so instead of failing.
    let num = checked_numerics(&a)?;
    let higher = higher_orders()?;
    let cj = j.lift_coefficient();
    let fs = j.sommerfeld_force();

    // Exact Cartesian components: F_x = F_r cos φ − F_t sin φ, F_z = F_r sin φ + F_t cos φ,
    // with cos φ = εx/ε, sin φ = εz/ε: each is a component times F/ε, a function of ε².
    let minus_ez = -&ez;
    let fx0 = component(fs, &minus_ez, &u);
    let fz0 = component(fs, &ex, &u);
    let fx1 = component(cj, &ex, &u);
    let fz1 = component(cj, &ez, &u);
    // Along the line of centres: F_r = ε·(F_r/ε)(u), ε = √u.
    let lift1 = component(cj, &Rational::one(), &u).times_sqrt(&u);
    // Orders 2 and 3 from their closed forms in t, exactly, and evaluated at the exact input
    // in ball arithmetic; the parity zeros F_r,2 = F_t,3 = 0 are exact.
    let t2 = &higher.force_t2;
    let r3 = &higher.force_r3;
    let fx2 = closed_t(
        &t_exact(t2, &minus_ez, &u),
        t_value(t2, Some((&minus_ez, 0)), &u)?,
    );
    let fz2 = closed_t(&t_exact(t2, &ex, &u), t_value(t2, Some((&ex, 1)), &u)?);
    let fx3 = closed_t(&t_exact(r3, &ex, &u), t_value(r3, Some((&ex, 1)), &u)?);
    let fz3 = closed_t(&t_exact(r3, &ez, &u), t_value(r3, Some((&ez, 0)), &u)?);
    let lift3 = closed_t(
        &t_exact(r3, &Rational::one(), &u).times_sqrt(&u),
        t_value(r3, None, &u)?,
    );
    let load2 = closed_t(
        &t_exact(&higher.load2, &Rational::one(), &u),
        t_value(&higher.load2, None, &u)?,
    );
    let (c0, c0_root) = j.load_constant[0]
        .at_square(&u)
        .expect("C₀ is a function of ε²");
    let c0q = SurdSum::new(0, [(c0.clone(), c0_root)]);

    // The pressure at the input, in θ: with ε cos(θ − φ) = εx cos θ + εz sin θ and
    // ε sin(θ − φ) = εx sin θ − εz cos θ, h₀ = 1 + ε cos(θ − φ) and
    // p₀ = −6 ε sin(θ − φ)(2 + ε cos(θ − φ)) / ((2 + ε²) h₀²).
    let theta = || Expr::symbol(Symbol::THETA);
    let cos = || Expr::call(Function::Cos, theta());
    let sin = || Expr::call(Function::Sin, theta());
    let along = Expr::rational(&ex) * cos() + Expr::rational(&ez) * sin();
    let across = Expr::rational(&ex) * sin() - Expr::rational(&ez) * cos();
    let h0 = || Expr::one() + along.clone();
    let two_plus_u = &Rational::from(2) + &u;
    let p0 = Quantity::Expression(Expr::product([
        Expr::int(-6),
        Expr::rational(&two_plus_u.recip()),
        across,
        Expr::int(2) + along.clone(),
        Expr::powi(h0(), -2),
    ]));
    // p₁ = a₃h₀⁻³ + a₄h₀⁻⁴ + a₅h₀⁻⁵ + K in closed form (perturb::journal::FirstOrderPressure).
    let first = j.first_order_pressure()?;
    let at = |f: &EccentricityFunction| -> SurdSum {
        let (q, r) = f.at_square(&u).expect("a function of ε²");
        SurdSum::new(f.pi_power(), [(q, r)])
    };
    let p1 = Quantity::Expression(Expr::sum(
        first
            .coefficients
            .iter()
            .zip(3..)
            .map(|(c, m)| at(c).to_expr() * Expr::powi(h0(), -m))
            .chain([at(&first.constant).to_expr()]),
    ));

    let (mut facts, mut checks, mut notes) = shared_facts(&j, higher)?;
    let torque = forces.then(|| torque_forms(&j)).transpose()?;
    let mut torque_series = Vec::new();
    if let Some(t) = &torque {
        let (series, balance) = torque_at(t, &j, higher, &u)?;
        torque_series = series;
        facts.extend(torque_facts(t));
        checks.extend(torque_contact_checks(t));
        notes.push(balance);
    }
    let c_exact = rounded(&lift1)?;
    let mut tables = Vec::new();
    match &num {
        Ok(num) => {
            // Every exact order against the spectral numerics (independent of the closed
            // forms), both at the f64 eccentricity the numerics ran at.
            let uc = {
                let q = Rational::from_f64_exact(e);
                &q * &q
            };
            // Named in words: a table cell is prose, not a formula.
            let mut pairs = vec![
                ("Sommerfeld force, order 0", class_value(fs, &uc)?, &num.force_z[0]),
                ("elastic lift, order 1", class_value(cj, &uc)?, &num.force_x[1]),
                ("force across, order 2", t_value(t2, None, &uc)?, &num.force_z[2]),
                ("force along, order 3", t_value(r3, None, &uc)?, &num.force_x[3]),
                ("flux constant, order 2", t_value(&higher.load2, None, &uc)?, &num.load[2]),
            ];
            if let Some(t) = &torque {
                // Read off the shear stress 1/h ∓ hp'/2 on the grid, not off ∫4/h − C/(2h²).
                pairs.extend([
                    ("friction torque on the journal, order 0", class_value(&t.rigid.journal, &uc)?, &num.torque[0]),
                    ("friction torque on the journal, order 2", t_value(&t.orders.torque2, None, &uc)?, &num.torque[2]),
                    ("torque on the outer cylinder, order 0", class_value(&t.rigid.outer, &uc)?, &num.outer_torque[0]),
                    ("torque on the outer cylinder, order 2", t_value(&t.orders.outer_torque2, None, &uc)?, &num.outer_torque[2]),
                ]);
            }
            let agree = pairs
                .iter()
                .all(|(_, x, n)| (x - n.value()).abs() <= n.error() + 1e-12 * x.abs());
            let col = |k: &'static str, h: &str, l: &str| Column::new(k, h, l);
            tables.push(Table {
                key: "spectral_check",
                title: format!(
                    "Exact orders against the Fourier-spectral numerics ({} nodes; independent of the closed forms)",
                    num.nodes
                ),
                columns: vec![
                    col("quantity", "quantity", "\\text{quantity}"),
                    col("exact_value", "exact", "\\text{exact}"),
                    col("spectral", "spectral", "\\text{spectral}"),
                    col("difference", "exact − spectral", "\\text{exact} - \\text{spectral}"),
                ],
                rows: pairs
                    .iter()
                    .map(|(name, x, n)| {
                        vec![
                            Cell::Text((*name).into()),
                            Cell::Value(*x),
                            Cell::Estimate((*n).clone()),
                            Cell::Value(x - n.value()),
                        ]
                    })
                    .collect(),
            });
            notes.insert(
                0,
                if agree {
                    "spectral check: every exact order agrees with the Fourier-spectral numerics within their estimates".into()
                } else {
                    "spectral check: DISAGREEMENT beyond the spectral estimates".into()
                },
            );
        }
        Err(why) => notes.insert(
            0,
            format!("spectral check not available here ({why}): the exact results stand on their own; the numerics check them up to ε ≈ 0.999999"),
        ),
    }
    if eps_z != 0.0 {
        notes.push(format!(
            "εz ≠ 0: the forces are the εz = 0 forces at ε = √(εx² + εz²) = {} turned by φ = atan2(εz, εx) = {:.12} rad",
            eps_text(&a),
            eps_z.atan2(eps_x)
        ));
    }
    let col = |k: &'static str, h: &str, l: &str| Column::new(k, h, l);
    let records = vec![Record {
        key: "asymptotes",
        title: format!(
            "C_j at ε = {}: the exact value against the asymptotes and the paper's forms",
            eps_text(&a)
        ),
        fields: vec![
            (col("lift", "C_j (exact)", "C_j"), Cell::Value(c_exact)),
            (
                col(
                    "small_eccentricity",
                    "small-ε asymptote",
                    "C_j^{(\\varepsilon\\to0)}",
                ),
                Cell::Value(a.small),
            ),
            (
                col("contact", "contact asymptote", "C_j^{(\\varepsilon\\to1)}"),
                Cell::Value(a.contact),
            ),
            (
                col("paper_small", "paper: 115 ε", "115\\varepsilon"),
                Cell::Value(a.paper_small),
            ),
            (
                col(
                    "paper_contact",
                    "paper: 12.3 (1 − ε)^(−3)",
                    "12.3(1-\\varepsilon)^{-3}",
                ),
                Cell::Value(a.paper_contact),
            ),
            (
                col(
                    "local_exponent",
                    "d ln C_j / d ln(1 − ε)",
                    "\\frac{d\\ln C_j}{d\\ln(1-\\varepsilon)}",
                ),
                a.local_exponent.map_or(Cell::Absent, Cell::Value),
            ),
        ],
    }];
    Ok(Report {
        scene: "journal",
        title: format!(
            "Journal bearing on a thin compressible layer (paper §9): εx = {}, εz = {}",
            crate::export::number(eps_x),
            crate::export::number(eps_z)
        ),
        parameters: vec![
            ("eps_x", serde_json::json!(eps_x)),
            ("eps_z", serde_json::json!(eps_z)),
        ],
        model: model(forces),
        method: method(forces),
        series: vec![
            Series::lift(
                "F_r = \\mathbf F\\cdot\\hat{\\mathbf r} = \\sum_k F_{r,k}\\,\\eta^k,\\quad F_{r,1} = C_j(\\varepsilon)",
                vec![exact_zero(), exact(&lift1)?, exact_zero(), lift3],
            ),
            Series {
                key: "force_x",
                title: "Horizontal force F_x by order".into(),
                symbol: "Fx",
                latex_symbol: "{F_x}",
                definition: "F_x = -\\int_0^{2\\pi} p\\cos\\theta\\,d\\theta = \\sum_k F_{x,k}\\eta^k".into(),
                entries: vec![exact(&fx0)?, exact(&fx1)?, fx2, fx3],
            },
            Series {
                key: "force_z",
                title: "Vertical force F_z by order".into(),
                symbol: "Fz",
                latex_symbol: "{F_z}",
                definition: "F_z = -\\int_0^{2\\pi} p\\sin\\theta\\,d\\theta = \\sum_k F_{z,k}\\eta^k".into(),
                entries: vec![exact(&fz0)?, exact(&fz1)?, fz2, fz3],
            },
            Series::flux_constant(
                "h^3 p' = C - 6h,\\quad C = \\sum_k C_k\\eta^k",
                // C is even in η: C₁ = C₃ = 0.
                vec![exact(&c0q)?, exact_zero(), load2, exact_zero()],
            ),
            Series::pressure("p = p_0 + p_1\\eta + O(\\eta^2)", vec![p0, p1]),
        ]
        .into_iter()
        .chain(torque_series)
        .collect(),
        facts,
        checks,
        tables,
        records,
        notes,
        command: "derive",
        extra: Vec::new(),
    })
}

/// The report and plot for a sweep `--eps-x A..B` at fixed `eps_z`.
pub fn sweep_report(points: &[f64], eps_z: f64) -> Result<(Report, Plot), JournalError> {
    sweep_report_with(points, eps_z, false)
}

/// The sweep; with `forces` the friction torques are columns too, and the plot draws them
/// (with their contact asymptotes) instead of C_j.
pub fn sweep_report_with(
    points: &[f64],
    eps_z: f64,
    forces: bool,
) -> Result<(Report, Plot), JournalError> {
    let j = JournalBearing::derive()?;
    let torque = forces.then(|| torque_forms(&j)).transpose()?;
    let mut torque_curves: [Vec<(f64, f64)>; 4] = Default::default();
    let higher = higher_orders()?;
    let cj = j.lift_coefficient();
    let fs = j.sommerfeld_force();
    let mut rows = Vec::new();
    let mut exact_curve = Vec::new();
    let mut spectral_curve = Vec::new();
    let mut small = Vec::new();
    let mut contact = Vec::new();
    let mut paper_small = Vec::new();
    let mut paper_contact = Vec::new();
    let near_contact = points.first().is_some_and(|&p| p >= 0.5);
    for &ex in points {
        // Each point is the decimal it prints as, evaluated exactly (see `report`).
        let u = open_gap(ex, eps_z)?;
        let a = asymptotes(&j, &u)?;
        let e = a.eps;
        let num = checked_numerics(&a)?;
        let c = class_value(cj, &u)?;
        let spectral_cell = match &num {
            Ok(n) => Cell::Estimate(n.force_x[1].clone()),
            Err(JournalNumericError::Unresolved(_)) => Cell::Unavailable("ε < 1e-3".into()),
            Err(JournalNumericError::RoundsToContact(_)) => {
                Cell::Unavailable("ε rounds to 1".into())
            }
            Err(JournalNumericError::TooCloseToContact { .. }) => {
                Cell::Unavailable("1 − ε < 5e-7".into())
            }
            Err(_) => Cell::Unavailable("not settled".into()),
        };
        rows.push(vec![
            Cell::Value(ex),
            Cell::Value(e),
            Cell::Value(c),
            spectral_cell,
            Cell::Value(class_value(fs, &u)?),
            Cell::Value(t_value(&higher.force_t2, None, &u)?),
            Cell::Value(t_value(&higher.force_r3, None, &u)?),
            a.local_exponent.map_or(Cell::Absent, Cell::Value),
            Cell::Value(a.paper_small),
            Cell::Value(a.paper_contact),
        ]);
        if let Some(t) = &torque {
            let m0 = class_value(&t.rigid.journal, &u)?;
            let m2 = t_value(&t.orders.torque2, None, &u)?;
            let row = rows.last_mut().expect("pushed above");
            row.extend([
                Cell::Value(m0),
                Cell::Value(m2),
                Cell::Value(class_value(&t.rigid.outer, &u)?),
                Cell::Value(t_value(&t.orders.outer_torque2, None, &u)?),
            ]);
            let x = if near_contact { 1.0 - ex } else { ex };
            let d = a.gap;
            let law = |f: (Rational, bool, Rational), pi: u32| {
                let (q, r2, x) = f;
                pi_multiple_f64(&q, pi, r2) * d.powf(x.to_f64())
            };
            // M₂ < 0 (softness lowers the friction): drawn as −M₂ on the logarithmic axis.
            torque_curves[0].push((x, m0));
            torque_curves[1].push((x, law(t.rigid.journal.contact_asymptote(), 1)));
            torque_curves[2].push((x, -m2));
            torque_curves[3].push((x, -law(t.orders.torque2.contact_asymptote(), 1)));
        }
        // A sweep on the near-contact side is drawn against 1 − εx, where the power laws
        // are straight lines on logarithmic axes.
        let x = if near_contact { 1.0 - ex } else { ex };
        exact_curve.push((x, c));
        if let Ok(n) = &num {
            spectral_curve.push((x, n.force_x[1].value()));
        }
        small.push((x, a.small));
        contact.push((x, a.contact));
        paper_small.push((x, a.paper_small));
        paper_contact.push((x, a.paper_contact));
    }
    let col = |k: &'static str, h: &str, l: &str| Column::new(k, h, l);
    let table = Table {
        key: "sweep",
        title: format!(
            "C_j and the higher orders over εx (εz = {}); ε = √(εx² + εz²)",
            crate::export::number(eps_z)
        ),
        columns: vec![
            col("eps_x", "εx", "\\varepsilon_x"),
            col("eps", "ε", "\\varepsilon"),
            col("lift", "C_j exact", "C_j"),
            col("lift_spectral", "C_j spectral", "C_j^{\\mathrm{spec}}"),
            col("force_t_0", "F_t,0", "F_{t,0}"),
            col("force_t_2", "F_t,2", "F_{t,2}"),
            col("force_r_3", "F_r,3", "F_{r,3}"),
            col(
                "local_exponent",
                "d ln C_j/d ln(1−ε)",
                "\\frac{d\\ln C_j}{d\\ln(1-\\varepsilon)}",
            ),
            col("paper_small", "paper 115ε", "115\\varepsilon"),
            col(
                "paper_contact",
                "paper 12.3(1−ε)^−3",
                "12.3(1-\\varepsilon)^{-3}",
            ),
        ]
        .into_iter()
        .chain(torque.iter().flat_map(|_| {
            [
                col("axial_torque_0", "M₀", "M_0"),
                col("axial_torque_2", "M₂", "M_2"),
                col("outer_torque_0", "M_o,0", "M_{o,0}"),
                col("outer_torque_2", "M_o,2", "M_{o,2}"),
            ]
        }))
        .collect(),
        rows,
    };
    let (mut facts, mut checks, notes) = shared_facts(&j, higher)?;
    if let Some(t) = &torque {
        facts.extend(torque_facts(t));
        checks.extend(torque_contact_checks(t));
    }
    let (from, to) = (points[0], points[points.len() - 1]);
    let report = Report {
        scene: "journal",
        title: format!(
            "Journal bearing on a thin compressible layer (paper §9): sweep εx = {}..{}, εz = {}",
            crate::export::number(from),
            crate::export::number(to),
            crate::export::number(eps_z)
        ),
        parameters: vec![
            ("eps_x", crate::export::range(points)),
            ("eps_z", serde_json::json!(eps_z)),
        ],
        model: model(forces),
        method: method(forces),
        series: Vec::new(),
        facts,
        checks,
        tables: vec![table],
        records: Vec::new(),
        notes,
        command: "derive",
        extra: Vec::new(),
    };
    let x_log = near_contact || (from > 0.0 && to / from >= 100.0);
    let slope = cj.taylor(1).expect("analytic")[1].clone();
    let (kq, ks2, kexp, _) = contact_coefficient(cj);
    let contact_label = contact_law(&kq, ks2, cj.pi_power(), &kexp).to_text();
    let plot = Plot {
        title: format!(
            "Journal bearing: first-order elastic lift C_j (εz = {})",
            crate::export::number(eps_z)
        ),
        x_label: if near_contact { "1 − εx" } else { "εx" }.into(),
        y_label: "C_j".into(),
        x_log,
        y_log: true,
        curves: vec![
            Curve {
                label: "C_j exact".into(),
                points: exact_curve,
                style: CurveStyle::Line,
            },
            Curve {
                label: "C_j spectral".into(),
                points: spectral_curve,
                style: CurveStyle::Markers,
            },
            Curve {
                label: format!("{} (ε → 0)", slope_law(&slope).to_text()),
                points: small,
                style: CurveStyle::Dashed,
            },
            Curve {
                label: format!("{contact_label} (ε → 1)"),
                points: contact,
                style: CurveStyle::Dashed,
            },
            Curve {
                label: "paper: 115 ε".into(),
                points: paper_small,
                style: CurveStyle::Dashed,
            },
            Curve {
                label: "paper: 12.3 (1 − ε)^(−3)".into(),
                points: paper_contact,
                style: CurveStyle::Dashed,
            },
        ],
    };
    let plot = match &torque {
        None => plot,
        Some(t) => {
            let [m0, m0_contact, m2, m2_contact] = torque_curves;
            let label = |f: (Rational, bool, Rational), pi: u32| {
                let (q, r2, x) = f;
                contact_law(&q, r2, pi, &x).to_text()
            };
            Plot {
                title: format!(
                    "Journal bearing: friction torque on the journal, M₀ and −M₂ (εz = {})",
                    crate::export::number(eps_z)
                ),
                x_label: plot.x_label,
                y_label: "M₀, −M₂ (units μωR³/h₀ per unit length)".into(),
                x_log,
                y_log: true,
                curves: vec![
                    Curve {
                        label: "M₀ exact".into(),
                        points: m0,
                        style: CurveStyle::Line,
                    },
                    Curve {
                        label: format!(
                            "M₀ ~ {} (ε → 1)",
                            label(t.rigid.journal.contact_asymptote(), 1)
                        ),
                        points: m0_contact,
                        style: CurveStyle::Dashed,
                    },
                    Curve {
                        label: "−M₂ exact".into(),
                        points: m2,
                        style: CurveStyle::Line,
                    },
                    Curve {
                        label: format!(
                            "−M₂, with M₂ ~ {} (ε → 1)",
                            label(t.orders.torque2.contact_asymptote(), 1)
                        ),
                        points: m2_contact,
                        style: CurveStyle::Dashed,
                    },
                ],
            }
        }
    };
    Ok((report, plot))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Integer;

    /// $q\pi\sqrt2$ between rational brackets of π and √2 that are independent of the ball
    /// arithmetic (40 digits), when both ends round to one `f64`.
    fn bracketed(q: &Rational) -> Option<f64> {
        let ten40 = Integer::from(10i64).pow(40);
        let pi_lo = Rational::new(
            "31415926535897932384626433832795028841971".parse().unwrap(),
            ten40.clone(),
        );
        let root = "14142135623730950488016887242096980785696"
            .parse::<Integer>()
            .unwrap();
        // ⌊√2·10⁴⁰⌋, checked here rather than trusted.
        let two = &Integer::from(2i64) * &(&ten40 * &ten40);
        let next = &root + &Integer::one();
        assert!(&root * &root <= two && &next * &next > two);
        let ulp = Rational::new(Integer::one(), ten40.clone());
        let (s_lo, s_hi) = (
            Rational::new(root, ten40.clone()),
            Rational::new(next, ten40),
        );
        let pi_hi = &pi_lo + &ulp;
        let a = &(q * &pi_lo) * &s_lo;
        let b = &(q * &pi_hi) * &s_hi;
        (a.to_f64() == b.to_f64()).then(|| a.to_f64())
    }

    #[test]
    fn check_values_are_rounded_once() {
        // The thin-layer identity's constants 4√2 Γ₂ and 4√2 L₃ (as multiples of π√2): the f64
        // product 4·√2·(q as f64)·π printed −7.580669013232713 for −7.580669013232712.
        let s = crate::perturb::ThinLayerSeries::derive(3, |_, _| {}).unwrap();
        let four = Rational::from(4);
        for q in [
            &four * &s.torque_over_pi[2],
            &four * &s.lift_over_pi[3],
            Rational::ratio(3, 4),
            Rational::ratio(-1, 3),
        ] {
            let want = bracketed(&q).expect("40 digits decide these");
            assert_eq!(pi_multiple_f64(&q, 1, true), want, "q = {q}");
        }
        assert_eq!(pi_multiple_f64(&Rational::zero(), 1, true), 0.0);
        assert_eq!(pi_multiple_f64(&Rational::ratio(1, 3), 0, false), 1.0 / 3.0);
    }
}
