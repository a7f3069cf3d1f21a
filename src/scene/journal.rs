//! The journal bearing (paper §9) as a report: exact rigid and first-order forces at a given
//! eccentricity, higher orders numerically, asymptotes, the paper's claims, and sweeps.

use crate::exact::pi_multiple::latex_fraction;
use crate::exact::{Integer, PiMultiple, Rational};
use crate::export::plot::{Curve, CurveStyle, Plot};
use crate::export::{Cell, Column, Record, Table};
use crate::export::{Fact, Quantity, Report, Series};
use crate::numeric::journal::{solve, JournalNumeric, JournalNumericError, JournalParams};
use crate::perturb::journal::ball::{
    self, eval_eccentricity, eval_t, rounded_at, Ball, BallError, EccentricityPoint,
};
use crate::perturb::journal::{
    ClassError, EccentricityFunction, HigherOrders, JournalBearing, SmallEccentricitySeries,
    TFunction,
};
use crate::study::dimensional::{Monomial, Symbol};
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

/// A closed form in $t$ at the input, times a rotation factor, with its correctly rounded
/// value. `factor` is (SymPy, text, LaTeX) of the rotation factor.
fn closed_t(
    f: &TFunction,
    factor: (&str, &str, &str),
    value: f64,
    e_sympy: &str,
    name: (&str, &str),
) -> Quantity {
    let e = e_sympy;
    let sympy = f
        .to_sympy()
        .replace('t', &format!("(({e})/(1 + sqrt(1 - ({e})**2)))"));
    let (pre_t, pre_l, pre_s) = if factor.0 == "1" {
        (String::new(), String::new(), String::new())
    } else {
        (
            format!("{} ", factor.1),
            format!("{}\\,", factor.2),
            format!("({})*", factor.0),
        )
    };
    Quantity::Closed {
        text: format!("{pre_t}{}(ε)", name.0),
        latex: format!("{pre_l}{}(\\varepsilon)", name.1),
        sympy: format!("{pre_s}({sympy})"),
        value,
        method: INTERPOLATED,
    }
}

/// $q\,\pi^a\sqrt r$: an exact value at a rational eccentricity.
#[derive(Clone, Debug, PartialEq)]
struct Surd {
    q: Rational,
    pi: u32,
    radicand: Integer,
}

/// Longest exact value printed digit by digit for people; a longer one (ε = 1e-160 gives
/// rationals of hundreds of digits) is named by its closed form, and given in full in SymPy.
const LONGEST_EXACT_TEXT: usize = 80;

impl Surd {
    /// The correctly rounded `f64` of $q\,\pi^a\sqrt r$ (the radicand may exceed the `f64` range).
    fn to_f64(&self) -> Result<f64, BallError> {
        let r = Rational::from_integer(self.radicand.clone());
        ball::correctly_rounded(&|prec| {
            Ok(Ball::rational(&self.q, prec)
                .mul(&Ball::pi(prec).powi(self.pi))
                .mul(&Ball::sqrt_of(&r, prec)))
        })
    }
    /// The exact value; `name` (text, LaTeX) stands in for digits too long to read.
    fn quantity(&self, value: f64, name: (&str, &str)) -> Quantity {
        if self.q.is_zero() || self.radicand.is_zero() {
            return exact_zero();
        }
        let pm = PiMultiple::new(self.q.clone(), self.pi);
        let long =
            pm.to_text().chars().count() + self.radicand.to_string().len() > LONGEST_EXACT_TEXT;
        let root = |s: String| {
            if self.radicand.is_one() {
                s
            } else {
                format!("{s}*sqrt({})", self.radicand)
            }
        };
        if long {
            return Quantity::Closed {
                text: name.0.to_string(),
                latex: name.1.to_string(),
                sympy: root(pm.to_sympy()),
                value,
                method: "exact",
            };
        }
        if self.radicand.is_one() {
            return Quantity::Closed {
                text: pm.to_text(),
                latex: pm.to_latex(),
                sympy: pm.to_sympy(),
                value,
                method: "exact",
            };
        }
        let r = &self.radicand;
        let pi_sym = match self.pi {
            0 => String::new(),
            1 => "\\pi".into(),
            k => format!("\\pi^{{{k}}}"),
        };
        Quantity::Closed {
            text: format!("{} √{r}", pm.to_text()),
            latex: latex_fraction(&self.q, &format!("{pi_sym}\\sqrt{{{r}}}")),
            sympy: format!("{}*sqrt({r})", pm.to_sympy()),
            value,
            method: "exact",
        }
    }
}

/// An exact function of $\varepsilon$ with an odd power of $\varepsilon$, times the component
/// $c$ over $\varepsilon$: $c\,F(\varepsilon)/\varepsilon$ at $\varepsilon^2 = u$.
fn component(f: &EccentricityFunction, c: &Rational, u: &Rational) -> Surd {
    let (q, radicand) = f
        .div_eps(1)
        .at_square(u)
        .expect("forces are odd in ε: F/ε is a function of ε²");
    Surd {
        q: &q * c,
        pi: f.pi_power(),
        radicand,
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

fn sqrt2_text(q: &Rational, sqrt2: bool, pi: bool) -> (String, String) {
    let pm = PiMultiple::new(q.clone(), u32::from(pi));
    let t = pm.to_text();
    let sym = format!(
        "{}{}",
        if sqrt2 { "\\sqrt{2}" } else { "" },
        if pi { "\\pi" } else { "" }
    );
    if sqrt2 {
        // 3π/4 → 3√2π/4.
        let (sign, body) = t.strip_prefix('-').map_or(("", t.as_str()), |b| ("-", b));
        let digits: String = body.chars().take_while(char::is_ascii_digit).collect();
        let rest = &body[digits.len()..];
        (format!("{sign}{digits}√2{rest}"), latex_fraction(q, &sym))
    } else {
        (t, latex_fraction(q, &sym))
    }
}

/// Dimensional force per unit length of journal: $F = \mathcal F\,p^*R$ with
/// $p^* = \mu R^2\omega/h_0^2$, and $\eta = \mu\omega R^2H_l/((2G+\lambda)h_0^3)$ (paper eqs. jbndim, jbeta).
fn pressure_scale_times_radius() -> Monomial {
    Monomial::new(
        Rational::one(),
        0,
        0,
        &[
            (Symbol::Viscosity, Rational::one()),
            (Symbol::AngularVelocity, Rational::one()),
            (Symbol::Radius, Rational::from(3)),
            (Symbol::Gap, Rational::from(-2)),
        ],
    )
}

fn softness() -> Monomial {
    Monomial::new(
        Rational::one(),
        0,
        0,
        &[
            (Symbol::Viscosity, Rational::one()),
            (Symbol::AngularVelocity, Rational::one()),
            (Symbol::Radius, Rational::from(2)),
            (Symbol::LayerThickness, Rational::one()),
            (Symbol::LayerModulus, Rational::from(-1)),
            (Symbol::Gap, Rational::from(-3)),
        ],
    )
}

const VAR_TEXT: &str = "ε";
const VAR_LATEX: &str = "\\varepsilon";
const VAR_SYMPY: &str = "epsilon";

fn series_text(c: &[Rational], pi: bool) -> (String, String, String) {
    let mut t = Vec::new();
    let mut l = Vec::new();
    let mut s = Vec::new();
    for (n, q) in c.iter().enumerate() {
        if q.is_zero() {
            continue;
        }
        let pw = match n {
            0 => (String::new(), String::new(), String::new()),
            1 => ("ε".into(), "\\varepsilon".into(), "epsilon".into()),
            n => (
                format!("ε{}", crate::exact::pi_multiple::superscript(n as u32)),
                format!("\\varepsilon^{{{n}}}"),
                format!("epsilon**{n}"),
            ),
        };
        t.push(format!("{q} {}", pw.0).trim().to_string());
        l.push(latex_fraction(q, &pw.1));
        s.push(if pw.2.is_empty() {
            format!("({q})")
        } else {
            format!("({q})*{}", pw.2)
        });
    }
    let order = c.len();
    let o_text = format!(
        "O(ε{})",
        crate::exact::pi_multiple::superscript(order as u32)
    );
    let o_latex = format!("O(\\varepsilon^{{{order}}})");
    let (pt, pl, ps) = if pi {
        ("π", "\\pi", "pi*")
    } else {
        ("", "", "")
    };
    (
        format!("{pt}({} + …) + {o_text}", t.join(" + ")).replace("+ -", "− "),
        format!("{pl}\\left({}\\right) + {o_latex}", l.join(" + ")).replace("+ -", "- "),
        format!("{ps}({})", s.join(" + ")),
    )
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
    let line = |name: &str, f: &EccentricityFunction| {
        (
            format!("{name} = {}", f.to_text(VAR_TEXT)),
            format!("{} = {}", name, f.to_latex(VAR_LATEX)),
            f.to_sympy(VAR_SYMPY),
        )
    };
    let forms = [line("C₀(ε)", c0), line("F_t,0(ε)", fs), line("C_j(ε)", cj)];
    let latex_names = [
        "C_0(\\varepsilon)",
        "F_{t,0}(\\varepsilon)",
        "C_j(\\varepsilon)",
    ];
    facts.push(Fact {
        key: "closed_forms",
        title: "Closed forms in the eccentricity ε = √(εx² + εz²): flux constant, Sommerfeld force, elastic lift".into(),
        text: forms.iter().map(|f| f.0.clone()).collect::<Vec<_>>().join("\n  "),
        latex: forms
            .iter()
            .zip(latex_names)
            .map(|(f, n)| format!("{n} = {}", f.1.split_once(" = ").map_or("", |x| x.1)))
            .collect::<Vec<_>>()
            .join(",\\quad "),
        sympy: format!(
            "[{}]",
            forms.iter().map(|f| f.2.clone()).collect::<Vec<_>>().join(", ")
        ),
        remark: Some(
            "equal, coefficient by coefficient through ε²⁴, to the exact double series in η and ε derived with no closed-form integral (tests); confirmed by the Fourier-spectral numerics to ~1e-13 for ε up to 0.999".into(),
        ),
    });

    let named = [
        ("F_t,2", "F_{t,2}", &higher.force_t2),
        ("C₂", "C_2", &higher.load2),
        ("F_r,3", "F_{r,3}", &higher.force_r3),
    ];
    facts.push(Fact {
        key: "higher_order_closed_forms",
        title: "Orders 2 and 3 in closed form, rational in t = ε/(1 + √(1 − ε²)) (Sommerfeld substitution)".into(),
        text: named
            .iter()
            .map(|(n, _, f)| format!("{n} = {}", f.to_text()))
            .collect::<Vec<_>>()
            .join("\n  "),
        latex: named
            .iter()
            .map(|(_, l, f)| format!("{l} = {}", f.to_latex()))
            .collect::<Vec<_>>()
            .join(",\\\\ "),
        sympy: format!(
            "[{}]",
            named.iter().map(|(_, _, f)| f.to_sympy()).collect::<Vec<_>>().join(", ")
        ),
        remark: Some(format!(
            "exact: the same recursion run on shapes N(t)·Π fᵢ(t)^eᵢ (fᵢ = 1 − t, 1 + t, 1 + t², t⁴ + 4t² + 1) proves that each cleared numerator has degree at most {} (F_t,2), {} (C₂), {} (F_r,3), so Newton interpolation through that many exact values at rational t plus one determines it; {} further exact values are reproduced as a check; Taylor coefficients equal the exact ε-series below, and values agree with the spectral numerics to ~1e-13 up to ε = 0.999 (tests)",
            higher.degree_bounds[0],
            higher.degree_bounds[1],
            higher.degree_bounds[2],
            higher.confirmed_at
        )),
    });

    let s = small_eccentricity_series();
    let entries = [
        ("C_j = F_r,1", &s.force_x[1], "C_j"),
        ("F_t,0", &s.force_z[0], "F_{t,0}"),
        ("F_t,2", &s.force_z[2], "F_{t,2}"),
        ("F_r,3", &s.force_x[3], "F_{r,3}"),
        ("C₂", &s.load[2], "C_2"),
    ];
    let rendered: Vec<(String, String, String)> = entries
        .iter()
        .enumerate()
        .map(|(i, (_, c, _))| series_text(c, i < 4))
        .collect();
    facts.push(Fact {
        key: "eccentricity_series",
        title: format!("Exact small-eccentricity series (rational coefficients, through ε{})", crate::exact::pi_multiple::superscript(SERIES_ORDER as u32)),
        text: entries
            .iter()
            .zip(&rendered)
            .map(|((n, _, _), r)| format!("{n} = {}", r.0))
            .collect::<Vec<_>>()
            .join("\n  "),
        latex: entries
            .iter()
            .zip(&rendered)
            .map(|((_, _, l), r)| format!("{l} = {}", r.1))
            .collect::<Vec<_>>()
            .join(",\\\\ "),
        sympy: format!(
            "[{}]",
            rendered.iter().map(|r| r.2.clone()).collect::<Vec<_>>().join(", ")
        ),
        remark: Some("derived independently (trigonometric polynomials in θ over Q, forces read off the pressure); equal term by term to the Taylor series of the closed forms (tests)".into()),
    });

    // Asymptotes, exact.
    let (kq, ks2, kexp, kval) = contact_coefficient(cj);
    let (sq, ss2, sexp, sval) = contact_coefficient(fs);
    let slope = cj.taylor(1).expect("analytic")[1].clone();
    let fs_slope = fs.taylor(1).expect("analytic")[1].clone();
    let (kt, kl) = sqrt2_text(&kq, ks2, true);
    let (st, sl) = sqrt2_text(&sq, ss2, true);
    facts.push(Fact {
        key: "asymptotes",
        title: "Leading behaviour at both ends (exact)".into(),
        text: format!(
            "C_j = {slope}π ε + O(ε³) = {:.6} ε + …  (ε → 0)\n  C_j ~ {kt} (1 − ε)^({kexp}) = {kval:.6} (1 − ε)^({kexp})  (ε → 1)\n  F_t,0 = {fs_slope}π ε + O(ε⁵)  (ε → 0);  F_t,0 ~ {st} (1 − ε)^({sexp}) = {sval:.6} (1 − ε)^({sexp})  (ε → 1)\n  {}",
            slope.to_f64() * PI,
            named
                .iter()
                .map(|(n, _, f)| {
                    let (q, r2, x) = f.contact_asymptote();
                    let (t, _) = sqrt2_text(&q, r2, f.pi_power > 0);
                    let v = q.to_f64() * PI.powi(f.pi_power as i32) * if r2 { 2f64.sqrt() } else { 1.0 };
                    format!("{n} ~ {t} (1 − ε)^({x}) = {v:.6} (1 − ε)^({x})")
                })
                .collect::<Vec<_>>()
                .join("\n  ")
        ),
        latex: format!(
            "C_j = {}\\,\\varepsilon + O(\\varepsilon^3),\\quad C_j \\sim {kl}\\,(1-\\varepsilon)^{{{kexp}}},\\quad F_{{t,0}} \\sim {sl}\\,(1-\\varepsilon)^{{{sexp}}}",
            latex_fraction(&slope, "\\pi")
        ),
        sympy: format!(
            "[{}*pi*epsilon, {}*(1 - epsilon)**({kexp})]",
            slope,
            if ks2 { format!("{kq}*sqrt(2)*pi") } else { format!("{kq}*pi") }
        ),
        remark: None,
    });

    // The paper's claims, against the roots, slopes and fits computed in the study.
    let fits = paper_fits(j)?;
    let root = fits.root;
    let root_digits = format!("{:.17}", root.hi);
    let at_paper = fits.sommerfeld_at_0053;
    let slope_f = pi_multiple_f64(&slope, 1, false);
    let cubic = fits.cubic_over_pi.clone();
    let tangent = fits.tangent;
    let exps: Vec<String> = fits
        .local_exponents
        .iter()
        .map(|(e, x)| format!("{x:.3} at εx = {e}"))
        .collect();
    let root_error = (root.lo.abs() + f64::EPSILON * root.hi).max(f64::from_bits(1));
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
            fs.to_text(VAR_TEXT)
        )),
        Check::against(
            Claim::rounded("§9", "C_j = 115 εx + O(εx²): the slope 115", 115.0, 0),
            super::exact_value(slope_f),
        )
        .with_evidence(format!(
            "the exact slope is {slope}π = {slope_f:.6}; 115 is {:.1} % high, and the correction is O(εx³) ({}π εx³), not O(εx²)",
            100.0 * (115.0 / slope_f - 1.0),
            cubic
        )),
        Check::against(
            Claim::exact("§9", "C_j ≈ 12.3 (1 − εx)^−3 as εx → 1: the exponent −3", -3.0),
            super::exact_value(kexp.to_f64()),
        )
        .with_evidence(format!(
            "exactly, C_j ~ {kt} (1 − εx)^({kexp}) = {kval:.4} (1 − εx)^({kexp}); the true C_j over the paper's form is {} and grows as (1 − εx)^({}). The local exponent d ln C_j/d ln(1 − εx) is {}, and passes −3 at εx = {tangent:.4}, where the paper's form is off by {:.1} %: 12.3 (1 − εx)^−3 is a local fit around εx ≈ {tangent:.2}, not the limit",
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
    checks.extend(thin_layer_identity(&named));
    let mut paper_notes = vec![
        "sign convention: the paper writes L = ∫ p (cos θ, sin θ) dθ and calls it the force on the inner cylinder; with its Reynolds equation and v_θ = −1 at r = R that integral is −F, the negative of the film's force on the inner cylinder F = −∮ p n. Its stated L_z = +1 and L_x > 0 are the signs of F, which this report gives".to_string(),
    ];

    // Dimensional force: F_dim = F p* R, with F_1 = C_j η.
    let lift_dim = pressure_scale_times_radius().mul(&softness());
    let load_dim = pressure_scale_times_radius();
    let table = Monomial::new(
        Rational::one(),
        0,
        0,
        &[
            (Symbol::Viscosity, Rational::from(2)),
            (Symbol::AngularVelocity, Rational::from(2)),
            (Symbol::Radius, Rational::from(5)),
            (Symbol::LayerThickness, Rational::one()),
            (Symbol::LayerModulus, Rational::from(-1)),
            (Symbol::Gap, Rational::from(-5)),
        ],
    );
    facts.push(Fact {
        key: "dimensional_force",
        title: "Dimensional force per unit length (Table 1, journal row), leading order in each direction".into(),
        text: format!(
            "F_r = C_j(ε) {}    (elastic lift, along the line of centres)\n  F_t = F_t,0(ε) {}    (rigid Sommerfeld force, across it)\n  p* = μR²ω/h₀², η = {}, surface displacement H_l p*/(2G + λ) = η h₀",
            lift_dim.symbols_text(),
            load_dim.symbols_text(),
            softness().symbols_text()
        ),
        latex: format!(
            "F_r = C_j(\\varepsilon)\\,{},\\qquad F_t = F_{{t,0}}(\\varepsilon)\\,{}",
            lift_dim.symbols_latex(),
            load_dim.symbols_latex()
        ),
        sympy: format!("C_j*{}", lift_dim.symbols_sympy()),
        remark: None,
    });
    checks.push(
        Check::against(
            Claim::exact(
                "§9",
                format!("F_r = C_j {}", table.symbols_text()),
                table.at_primes(),
            ),
            super::exact_value(lift_dim.at_primes()),
        )
        .with_evidence(super::AT_PRIMES),
    );
    // Table 1 (journal row) prints μ to the first power: C_j μω²R²H_lR³/((2G + λ)h₀⁵).
    let table1 = Monomial::new(
        Rational::one(),
        0,
        0,
        &[
            (Symbol::Viscosity, Rational::one()),
            (Symbol::AngularVelocity, Rational::from(2)),
            (Symbol::Radius, Rational::from(5)),
            (Symbol::LayerThickness, Rational::one()),
            (Symbol::LayerModulus, Rational::from(-1)),
            (Symbol::Gap, Rational::from(-5)),
        ],
    );
    let row = Check::against(
        Claim::exact(
            "Table 1, journal row",
            "C_j μω²R²H_lR³/((2G + λ)h₀⁵)",
            table1.at_primes(),
        ),
        super::exact_value(lift_dim.at_primes()),
    );
    let dropped_mu = Monomial::new(
        Rational::one(),
        0,
        0,
        &[(Symbol::Viscosity, Rational::one())],
    );
    checks.push(if table1.mul(&dropped_mu) == lift_dim {
        row.explained_as_slip("a typo: μ¹ for μ² (dimensionally a speed, not a force per length); §9's own formula has μ²")
    } else {
        row.with_evidence(super::AT_PRIMES)
    });
    paper_notes.extend([
        "F = −∮ p n dθ is the film's force on the inner cylinder; r is the direction of the outer cylinder's centre (εx, εz)/ε, t is r turned by +90°. At εz = 0, F_x = F_r (the lift) and F_z = F_t".into(),
        "orders 0 and 1 are exact (algebraic in ε) and given exactly at the input (the decimals as given); orders 2 and 3 are exact rational functions of t = ε/(1 + √(1 − ε²)) (interpolated through exact values with a proved degree bound; also confirmed by the ε-series and the numerics), evaluated at the exact input in ball arithmetic and correctly rounded; the zeros F_r,0, F_t,1, C₁, F_r,2, F_t,3, C₃ follow from the symmetry (η, p(θ)) → (−η, −p(−θ)) (F_r odd, F_t and C even in η) and are confirmed by the numerics".into(),
    ]);
    Ok((facts, checks, paper_notes))
}

/// The cross-engine identity: near contact the journal's film is locally a thin layer under a
/// parabolic gap, so the contact coefficients of F_t,2, C₂ and F_r,3 are the thin layer's Γ₂,
/// C₂ and L₃ scaled by 4, 2 and 4 — times √2 for the half-integer powers of 1 − ε, which
/// come from 1 − t ~ √(2(1 − ε)) (the claim computed by the thin-layer engine).
fn thin_layer_identity(named: &[(&str, &str, &TFunction); 3]) -> Vec<Check> {
    let s = crate::perturb::ThinLayerSeries::derive(3, |_| {})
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
        .map(|((name, _, f), (scaled, value))| {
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

fn model() -> Vec<(String, String)> {
    vec![(
        "\\partial_\\theta(6h + h^3\\partial_\\theta p) = 0,\\quad h = 1 + \\varepsilon_x\\cos\\theta + \\varepsilon_z\\sin\\theta + \\eta\\,p,\\quad p(\\theta+2\\pi) = p(\\theta),\\quad \\int_0^{2\\pi} p\\,d\\theta = 0,\\quad \\mathbf F = -\\int_0^{2\\pi} p\\,(\\cos\\theta, \\sin\\theta)\\,d\\theta".into(),
        "∂θ(6h + h³ ∂θ p) = 0, h = 1 + εx cos θ + εz sin θ + η p, p 2π-periodic, ∫p dθ = 0, F = −∫ p (cos θ, sin θ) dθ".into(),
    )]
}

fn method() -> Vec<String> {
    vec![
        "Integrated once, $h^3p' = C - 6h$; periodicity fixes $C$, volume conservation the constant in $p$. The problem is rotation invariant, so it is solved at $\\varepsilon = \\sqrt{\\varepsilon_x^2+\\varepsilon_z^2}$ along the line of centres and turned by $\\varphi = \\operatorname{atan2}(\\varepsilon_z, \\varepsilon_x)$.".into(),
        "Rigid: all integrals are $I_m = \\int_0^{2\\pi}(1+\\varepsilon\\cos\\theta)^{-m}d\\theta = 2\\pi\\,Q_{m-1}(\\varepsilon^2)(1-\\varepsilon^2)^{-(2m-1)/2}$ with $Q_n(u) = s^nP_n(1/s)$, $s^2 = 1-u$ (Legendre), and $J_m = (I_{m-1}-I_m)/\\varepsilon$: $C_0 = 6I_2/I_3$, $F_{t,0} = 6J_2 - C_0J_3$.".into(),
        "First order: $p_1' = C_1h_0^{-3} + p_0(12h_0^{-3} - 3C_0h_0^{-4})$ and $\\sin\\theta\\,(12h_0^{-3} - 3C_0h_0^{-4}) = -p_0''/\\varepsilon$, so $C_j = \\int p_1'\\sin\\theta\\,d\\theta = \\frac1\\varepsilon\\int_0^{2\\pi}(p_0')^2d\\theta = (C_0^2I_6 - 12C_0I_5 + 36I_4)/\\varepsilon$.".into(),
        "Orders 2 and 3: with the Sommerfeld substitution $1+\\varepsilon\\cos\\theta = s^2/(1-\\varepsilon\\cos\\psi)$ every $p_k$ is a trigonometric polynomial in $\\psi$, and $\\int_0^{2\\pi}\\cos n\\psi\\,d\\psi/(1-\\varepsilon\\cos\\psi) = 2\\pi t^n/s$ with $t = \\varepsilon/(1+s)$; at rational $t$ ($\\varepsilon = 2t/(1+t^2)$, $s = (1-t^2)/(1+t^2)$) every order is an exact rational (times $\\pi$), and $F_{t,2}$, $C_2$, $F_{r,3}$ are derived as rational functions of $t$: the recursion run on the shapes $N(t)\\prod_i f_i(t)^{e_i}$ bounds the degree of each cleared numerator, and Newton interpolation through one more exact value than that bound determines it (further values re-check it).".into(),
        "Checks: an exact double series in $\\eta$ and $\\varepsilon$ (trigonometric polynomials over $\\mathbb Q$, forces read off the pressure, no closed-form integral) equals the closed forms' Taylor coefficients; a Fourier-spectral solve in $\\theta$ (FFT, nodes doubled until the forces settle; error estimate = twice the change from half the nodes + rounding) gives orders 0–3 at any $\\varepsilon < 1$.".into(),
    ]
}

/// The exact small-ε series printed in every report, derived once per process.
fn small_eccentricity_series() -> &'static SmallEccentricitySeries {
    static SERIES: std::sync::OnceLock<SmallEccentricitySeries> = std::sync::OnceLock::new();
    SERIES.get_or_init(|| SmallEccentricitySeries::derive(SERIES_ORDER, ORDERS))
}

/// Closer to contact than this the f64 spectral solve cannot settle within its node limit
/// (at 1 − ε = 1e-7 the forces still change by 1e-9 at 262144 nodes), so it is not attempted.
const SPECTRAL_CLOSEST_GAP: f64 = 5e-7;

/// The closed forms of orders 2 and 3, recovered once per process (each recovery solves the
/// recursion exactly at about 180 rational points).
fn higher_orders() -> Result<&'static HigherOrders, JournalError> {
    static HIGHER: std::sync::OnceLock<Option<HigherOrders>> = std::sync::OnceLock::new();
    HIGHER
        .get_or_init(HigherOrders::derive)
        .as_ref()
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

/// The report for `asym derive journal --eps-x E [--eps-z E]`.
pub fn report(eps_x: f64, eps_z: f64) -> Result<Report, JournalError> {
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
    // with cos φ = εx/ε, sin φ = εz/ε.
    let minus_ez = -&ez;
    let fx0 = component(fs, &minus_ez, &u);
    let fz0 = component(fs, &ex, &u);
    let fx1 = component(cj, &ex, &u);
    let fz1 = component(cj, &ez, &u);
    // Lift along the line of centres: C_j(ε) = ε·(C_j/ε)(u) = √u (C_j/ε)(u).
    let lift1 = {
        let base = component(cj, &Rational::one(), &u);
        // √u · q√r = (q/d)√(n d r) with u = n/d.
        let (n, d) = (u.numer().clone(), u.denom().clone());
        let inner = &(&n * &d) * &base.radicand;
        let (out, inside) = crate::perturb::journal::eccentricity::square_part(&inner);
        Surd {
            q: &(&base.q * &Rational::from_integer(out)) / &Rational::from_integer(d),
            pi: base.pi,
            radicand: inside,
        }
    };
    // Orders 2 and 3 from their closed forms in t, turned into the Cartesian frame and
    // evaluated at the exact input in ball arithmetic; the parity zeros F_r,2 = F_t,3 = 0 are exact.
    let e_sympy = if eps_z == 0.0 {
        ex.to_string()
    } else {
        format!("sqrt({u})")
    };
    let (cos_s, sin_s): (String, String) = if eps_z == 0.0 {
        ("1".to_string(), "0".to_string())
    } else {
        (format!("{ex}/sqrt({u})"), format!("{ez}/sqrt({u})"))
    };
    let es = e_sympy.as_str();
    let t2 = ("F_t,2", "F_{t,2}");
    let r3 = ("F_r,3", "F_{r,3}");
    let fx2 = if eps_z == 0.0 {
        exact_zero()
    } else {
        let v = t_value(&higher.force_t2, Some((&minus_ez, 0)), &u)?;
        closed_t(
            &higher.force_t2,
            (&format!("-{sin_s}"), "−sin φ", "-\\sin\\varphi"),
            v,
            es,
            t2,
        )
    };
    let cos_f = (cos_s.as_str(), "cos φ", "\\cos\\varphi");
    let fz2 = closed_t(
        &higher.force_t2,
        cos_f,
        t_value(&higher.force_t2, Some((&ex, 1)), &u)?,
        es,
        t2,
    );
    let fx3 = closed_t(
        &higher.force_r3,
        cos_f,
        t_value(&higher.force_r3, Some((&ex, 1)), &u)?,
        es,
        r3,
    );
    let fz3 = if eps_z == 0.0 {
        exact_zero()
    } else {
        let v = t_value(&higher.force_r3, Some((&ez, 0)), &u)?;
        closed_t(
            &higher.force_r3,
            (&sin_s, "sin φ", "\\sin\\varphi"),
            v,
            es,
            r3,
        )
    };
    let lift3_value = t_value(&higher.force_r3, None, &u)?;
    let lift3 = closed_t(&higher.force_r3, ("1", "", ""), lift3_value, es, r3);
    let load2 = closed_t(
        &higher.load2,
        ("1", "", ""),
        t_value(&higher.load2, None, &u)?,
        es,
        ("C₂", "C_2"),
    );
    let exact = |s: &Surd, name: (&str, &str)| -> Result<Quantity, JournalError> {
        Ok(s.quantity(s.to_f64()?, name))
    };
    let c0 = j.load_constant[0]
        .at_square(&u)
        .expect("C₀ is a function of ε²");
    let c0q = Surd {
        q: c0.0,
        pi: 0,
        radicand: c0.1,
    };
    // p₀ = −6 ε sin(θ − φ)(2 + ε cos(θ − φ)) / ((2 + ε²)(1 + ε cos(θ − φ))²), with
    // ε cos(θ − φ) = εx cos θ + εz sin θ and ε sin(θ − φ) = εx sin θ − εz cos θ.
    let xs = crate::export::number(eps_x);
    let (lin_t, lin_l, lin_s, sin_t, sin_l, sin_s) = if eps_z == 0.0 {
        (
            format!("{xs} cos θ"),
            format!("{xs}\\cos\\theta"),
            format!("{ex}*cos(theta)"),
            format!("{xs} sin θ"),
            format!("{xs}\\sin\\theta"),
            format!("{ex}*sin(theta)"),
        )
    } else {
        let (zs, za) = if eps_z < 0.0 {
            ("−", crate::export::number(-eps_z))
        } else {
            ("+", crate::export::number(eps_z))
        };
        let (zm, zb) = if eps_z < 0.0 {
            ("+", crate::export::number(-eps_z))
        } else {
            ("−", crate::export::number(eps_z))
        };
        let (ls, lm) = (zs.replace('−', "-"), zm.replace('−', "-"));
        (
            format!("{xs} cos θ {zs} {za} sin θ"),
            format!("{xs}\\cos\\theta {ls} {za}\\sin\\theta"),
            format!("{ex}*cos(theta) + ({ez})*sin(theta)"),
            format!("{xs} sin θ {zm} {zb} cos θ"),
            format!("{xs}\\sin\\theta {lm} {zb}\\cos\\theta"),
            format!("{ex}*sin(theta) - ({ez})*cos(theta)"),
        )
    };
    let p0 = Quantity::Expression {
        text: format!(
            "−6 ({sin_t})(2 + {lin_t}) / ({} (1 + {lin_t})²)",
            crate::export::number((&Rational::from(2) + &u).to_f64())
        ),
        latex: format!(
            "-\\frac{{6\\,({sin_l})\\,(2 + {lin_l})}}{{(2 + \\varepsilon^2)\\,(1 + {lin_l})^2}}"
        ),
        sympy: format!("-6*({sin_s})*(2 + {lin_s})/((2 + {u})*(1 + {lin_s})**2)"),
    };
    let p1 = Quantity::Expression {
        text: "∫ p₀ (12/h₀³ − 3C₀/h₀⁴) dθ, the constant fixed by ∫p₁ dθ = 0 (C₁ = 0)".into(),
        latex: "\\int p_0\\,(12h_0^{-3} - 3C_0h_0^{-4})\\,d\\theta,\\quad \\int_0^{2\\pi} p_1\\,d\\theta = 0".into(),
        sympy: format!(
            "Integral(p_0*(12/h_0**3 - 3*C_0/h_0**4), theta)  # h_0 = 1 + {ex}*cos(theta) + {ez}*sin(theta)"
        ),
    };
    let (mut facts, checks, mut notes) = shared_facts(&j, higher)?;
    // The exact C_j at this eccentricity, as a check of the spectral value.
    let c_exact = lift1.to_f64()?;
    match &num {
        Ok(num) => {
        let spectral = &num.force_x[1];
        // Every exact order against the spectral numerics (independent of the closed forms),
        // both at the f64 eccentricity the numerics ran at.
        let uc = {
            let q = Rational::from_f64_exact(e);
            &q * &q
        };
        let pairs = [
            ("F_t,0", class_value(fs, &uc)?, &num.force_z[0]),
            ("C_j", class_value(cj, &uc)?, spectral),
            ("F_t,2", t_value(&higher.force_t2, None, &uc)?, &num.force_z[2]),
            ("F_r,3", t_value(&higher.force_r3, None, &uc)?, &num.force_x[3]),
            ("C₂", t_value(&higher.load2, None, &uc)?, &num.load[2]),
        ];
        let agree = pairs
            .iter()
            .all(|(_, x, n)| (x - n.value()).abs() <= n.error() + 1e-12 * x.abs());
        facts.insert(
            0,
            Fact {
                key: "spectral_check",
                title: format!(
                    "Exact orders against the Fourier-spectral numerics ({} nodes; independent of the closed forms)",
                    num.nodes
                ),
                text: pairs
                    .iter()
                    .map(|(name, x, n)| {
                        format!(
                            "{name}: spectral {} ± {:.1e}, exact − spectral = {:.1e}",
                            n.value(),
                            n.error(),
                            x - n.value()
                        )
                    })
                    .collect::<Vec<_>>()
                    .join("\n  "),
                latex: format!("C_j = {} \\pm {:.1e}", spectral.value(), spectral.error()),
                sympy: String::new(),
                remark: Some(if agree {
                    "all agree within the spectral estimates".into()
                } else {
                    "DISAGREEMENT beyond the spectral estimates".into()
                }),
            },
        );
        }
        Err(why) => facts.insert(
            0,
            Fact {
                key: "spectral_check",
                title: "Exact orders against the Fourier-spectral numerics".into(),
                text: format!("not available here: {why}"),
                latex: "\\text{spectral check not available}".into(),
                sympy: String::new(),
                remark: Some("the exact results stand on their own; the numerics check them up to ε ≈ 0.999999".into()),
            },
        ),
    }
    if eps_z != 0.0 {
        notes.push(format!(
            "εz ≠ 0: ε = √(εx² + εz²) = {}, φ = atan2(εz, εx) = {:.12} rad",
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
        model: model(),
        method: method(),
        series: vec![
            Series::lift(
                "F_r = \\mathbf F\\cdot\\hat{\\mathbf r} = \\sum_k F_{r,k}\\,\\eta^k,\\quad F_{r,1} = C_j(\\varepsilon)",
                vec![
                    exact_zero(),
                    exact(&lift1, ("C_j(ε)", "C_j(\\varepsilon)"))?,
                    exact_zero(),
                    lift3,
                ],
            ),
            Series {
                key: "force_x",
                title: "Horizontal force F_x by order".into(),
                symbol: "Fx",
                latex_symbol: "{F_x}",
                definition: "F_x = -\\int_0^{2\\pi} p\\cos\\theta\\,d\\theta = \\sum_k F_{x,k}\\eta^k".into(),
                entries: vec![
                    exact(&fx0, ("−sin φ F_t,0(ε)", "-\\sin\\varphi\\,F_{t,0}(\\varepsilon)"))?,
                    exact(&fx1, ("cos φ C_j(ε)", "\\cos\\varphi\\,C_j(\\varepsilon)"))?,
                    fx2,
                    fx3,
                ],
            },
            Series {
                key: "force_z",
                title: "Vertical force F_z by order".into(),
                symbol: "Fz",
                latex_symbol: "{F_z}",
                definition: "F_z = -\\int_0^{2\\pi} p\\sin\\theta\\,d\\theta = \\sum_k F_{z,k}\\eta^k".into(),
                entries: vec![
                    exact(&fz0, ("cos φ F_t,0(ε)", "\\cos\\varphi\\,F_{t,0}(\\varepsilon)"))?,
                    exact(&fz1, ("sin φ C_j(ε)", "\\sin\\varphi\\,C_j(\\varepsilon)"))?,
                    fz2,
                    fz3,
                ],
            },
            Series::flux_constant(
                "h^3 p' = C - 6h,\\quad C = \\sum_k C_k\\eta^k",
                // C is even in η: C₁ = C₃ = 0.
                vec![
                    exact(&c0q, ("C₀(ε)", "C_0(\\varepsilon)"))?,
                    exact_zero(),
                    load2,
                    exact_zero(),
                ],
            ),
            Series::pressure("p = p_0 + p_1\\eta + O(\\eta^2)", vec![p0, p1]),
        ],
        facts,
        checks,
        tables: Vec::new(),
        records,
        notes,
        command: "derive",
    })
}

/// The report and plot for a sweep `--eps-x A..B` at fixed `eps_z`.
pub fn sweep_report(points: &[f64], eps_z: f64) -> Result<(Report, Plot), JournalError> {
    let j = JournalBearing::derive()?;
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
        ],
        rows,
    };
    let (facts, checks, notes) = shared_facts(&j, higher)?;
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
        model: model(),
        method: method(),
        series: Vec::new(),
        facts,
        checks,
        tables: vec![table],
        records: Vec::new(),
        notes,
        command: "derive",
    };
    let x_log = near_contact || (from > 0.0 && to / from >= 100.0);
    let slope = cj.taylor(1).expect("analytic")[1].clone();
    let (kq, ks2, kexp, _) = contact_coefficient(cj);
    let (kt, _) = sqrt2_text(&kq, ks2, true);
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
                label: format!("{slope}π ε (ε → 0)"),
                points: small,
                style: CurveStyle::Dashed,
            },
            Curve {
                label: format!("{kt} (1 − ε)^({kexp}) (ε → 1)"),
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
    Ok((report, plot))
}

#[cfg(test)]
mod tests {
    use super::*;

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
        let s = crate::perturb::ThinLayerSeries::derive(3, |_| {}).unwrap();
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
