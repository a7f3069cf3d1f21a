//! LaTeX (math mode), within the subset KaTeX also renders, and long formulas broken into
//! rows that fit the page.
//!
//! TeX never breaks a display formula by itself, and an `align*` row wider than the line
//! overflows the page (an $L_{81}$ of 8031 characters once ran 4789pt into the margin). So
//! [`rows`] lays a formula out itself: it estimates widths, and where a formula is too wide it
//! breaks at the sum's signs, between the factors of a product, inside the digits of a long
//! integer, and writes a fraction with a long numerator as $\frac{c}{D}\bigl(\dots\bigr)$ — or,
//! when even the denominator is too wide, as $\bigl(\dots\bigr)\big/\bigl(\dots\bigr)$.

use super::{term_sign, write_list, Expr, Function, Precedence};

pub fn render(e: &Expr) -> String {
    let mut s = String::new();
    write(e, &mut s);
    s
}

fn write(e: &Expr, o: &mut String) {
    match e {
        Expr::Integer(n) => o.push_str(&n.to_string()),
        Expr::Rational(q) => {
            if q.is_negative() {
                o.push('-');
            }
            o.push_str(&format!("\\frac{{{}}}{{{}}}", q.numer().abs(), q.denom()));
        }
        Expr::Decimal(v) => o.push_str(&decimal(*v)),
        Expr::Infinity => o.push_str("\\infty"),
        Expr::EulerGamma => o.push_str("\\gamma_{\\mathrm{E}}"),
        Expr::Pi => o.push_str("\\pi"),
        Expr::Symbol(s) => o.push_str(s.latex()),
        Expr::Sum(terms) => {
            for (i, t) in terms.iter().enumerate() {
                o.push_str(sign(i, t));
                wrap(&t.split_sign().1, Precedence::Product, o);
            }
        }
        Expr::Neg(inner) => {
            o.push('-');
            wrap(inner, Precedence::Product, o);
        }
        Expr::Product(_) | Expr::Quotient(..) => match e.as_fraction() {
            Some((up, down)) => {
                o.push_str("\\frac{");
                fraction_part(&up, o);
                o.push_str("}{");
                fraction_part(&down, o);
                o.push('}');
            }
            None => match e {
                Expr::Product(f) => factors(f, o),
                _ => unreachable!("a quotient always has a denominator"),
            },
        },
        Expr::Power(base, exponent) => {
            wrap(base, Precedence::Atom, o);
            o.push_str("^{");
            match exponent.as_rational() {
                // An exponent reads as `7/2`, not as a display fraction.
                Some(q) if !q.is_integer() => o.push_str(&q.to_string()),
                _ => write(exponent, o),
            }
            o.push('}');
        }
        Expr::Sqrt(inner) => {
            o.push_str("\\sqrt{");
            write(inner, o);
            o.push('}');
        }
        Expr::Apply(f, args) => {
            o.push_str(name(*f));
            o.push_str("\\left(");
            write_list(args, o, write);
            o.push_str("\\right)");
        }
        Expr::Integral {
            integrand,
            variable,
            lower,
            upper,
        } => {
            o.push_str("\\int_{");
            write(lower, o);
            o.push_str("}^{");
            write(upper, o);
            o.push_str("} ");
            wrap(integrand, Precedence::Product, o);
            o.push_str("\\,d");
            o.push_str(variable.latex());
        }
        Expr::Order(inner) => {
            o.push_str("O\\left(");
            write(inner, o);
            o.push_str("\\right)");
        }
        Expr::Call(f, args) => {
            o.push_str(f.latex());
            o.push('(');
            write_list(args, o, write);
            o.push(')');
        }
        Expr::Derivative(inner, v) => match &**inner {
            Expr::Symbol(s) => o.push_str(&format!("\\frac{{d{}}}{{d{}}}", s.latex(), v.latex())),
            e => {
                o.push_str(&format!("\\frac{{d}}{{d{}}}\\left(", v.latex()));
                write(e, o);
                o.push_str("\\right)");
            }
        },
        Expr::Abs(inner) => {
            o.push_str("\\left|");
            write(inner, o);
            o.push_str("\\right|");
        }
        Expr::Series(term, k) => {
            o.push_str(&format!("\\sum_{{{}}} ", k.latex()));
            wrap(term, Precedence::Product, o);
        }
    }
}

/// The sign in front of term `i` of a sum.
fn sign(i: usize, t: &Expr) -> &'static str {
    term_sign(i, t.split_sign().0, false)
}

/// A numerator or denominator: a lone sum needs no parentheses under or over the bar.
fn fraction_part(f: &[Expr], o: &mut String) {
    match f {
        [] => o.push('1'),
        [single] => write(single, o),
        f => factors(f, o),
    }
}

/// Factors side by side; `\cdot` before a number, a thin space after a radical.
fn factors(f: &[Expr], o: &mut String) {
    for (i, g) in f.iter().enumerate() {
        if i > 0 {
            if matches!(g, Expr::Integer(_) | Expr::Rational(_) | Expr::Decimal(_)) {
                o.push_str(" \\cdot ");
            } else if matches!(f[i - 1], Expr::Sqrt(_)) || matches!(g, Expr::Apply(..)) {
                o.push_str("\\,");
            }
        }
        let mut factor = String::new();
        wrap(g, Precedence::Power, &mut factor);
        // `\pi x`: a control word needs a space before a letter.
        if o.ends_with(|c: char| c.is_ascii_alphabetic())
            && factor.starts_with(|c: char| c.is_ascii_alphabetic())
        {
            o.push(' ');
        }
        o.push_str(&factor);
    }
}

fn wrap(e: &Expr, context: Precedence, o: &mut String) {
    if e.precedence() < context {
        o.push_str("\\left(");
        write(e, o);
        o.push_str("\\right)");
    } else {
        write(e, o);
    }
}

fn name(f: Function) -> &'static str {
    match f {
        Function::Sin => "\\sin",
        Function::Cos => "\\cos",
        Function::Csc => "\\csc",
        Function::Log => "\\log",
        Function::Exp => "\\exp",
        Function::Si => "\\operatorname{Si}",
        Function::Ci => "\\operatorname{Ci}",
        Function::Gamma => "\\Gamma",
        Function::Beta => "\\mathrm{B}",
        Function::Sinh => "\\sinh",
        Function::Cosh => "\\cosh",
    }
}

/// A floating-point number as it is typeset: `1.5\times10^{-13}`, never `1.5e-13`.
pub fn decimal(v: f64) -> String {
    let s = crate::export::number(v);
    match s.split_once('e') {
        Some((mantissa, exponent)) => {
            let exponent = exponent.trim_start_matches('+');
            if mantissa == "1" {
                format!("10^{{{exponent}}}")
            } else if mantissa == "-1" {
                format!("-10^{{{exponent}}}")
            } else {
                format!("{mantissa}\\times10^{{{exponent}}}")
            }
        }
        None => s,
    }
}

/// The width of a row's content that fits the page, in digit widths (a digit of the 10pt
/// Computer Modern is 5pt; an article's text is 345pt wide, less the left side and the
/// alignment's indent).
pub const ROW_BUDGET: f64 = 52.0;

/// `lhs = e` as the rows of an `align*` environment (each row holds its own `&`), broken so
/// that no row is wider than [`ROW_BUDGET`]: join them with `\\`.
pub fn rows(lhs: &str, e: &Expr) -> Vec<String> {
    related_rows(lhs, "=", e)
}

/// `lhs relation e` as [`rows`] does it, for any relation (`=`, `\sim`, `\in`).
pub fn related_rows(lhs: &str, relation: &str, e: &Expr) -> Vec<String> {
    let mut pieces = Vec::new();
    flatten(e, &mut pieces);
    let mut rows: Vec<String> = Vec::new();
    let mut current = String::new();
    let mut width = 0.0;
    for p in pieces {
        if p.break_before && !current.is_empty() && width + p.width > ROW_BUDGET {
            rows.push(std::mem::take(&mut current));
            width = 0.0;
        }
        current.push_str(&p.tex);
        width += p.width;
    }
    rows.push(current);
    rows.iter()
        .enumerate()
        .map(|(i, r)| {
            if i == 0 {
                format!("{lhs} &{relation} {r}")
            } else {
                format!("&\\quad {r}")
            }
        })
        .collect()
}

/// A run of LaTeX that may start a new row when `break_before` is set.
struct Piece {
    tex: String,
    width: f64,
    break_before: bool,
}

fn piece(tex: String, width: f64, break_before: bool) -> Piece {
    Piece {
        tex,
        width,
        break_before,
    }
}

fn prefix(pieces: &mut [Piece], from: usize, tex: &str, width: f64) {
    if let Some(p) = pieces.get_mut(from) {
        p.tex.insert_str(0, tex);
        p.width += width;
    }
}

fn suffix(pieces: &mut [Piece], tex: &str, width: f64) {
    if let Some(p) = pieces.last_mut() {
        p.tex.push_str(tex);
        p.width += width;
    }
}

/// `e` as pieces with break points, each piece within the budget where `e` allows.
fn flatten(e: &Expr, out: &mut Vec<Piece>) {
    if width(e) <= ROW_BUDGET {
        out.push(piece(render(e), width(e), false));
        return;
    }
    match e {
        Expr::Sum(terms) => {
            for (i, t) in terms.iter().enumerate() {
                let start = out.len();
                let magnitude = t.split_sign().1;
                if magnitude.precedence() < Precedence::Product {
                    out.push(piece("\\left(".into(), 0.6, false));
                    flatten(&magnitude, out);
                    suffix(out, "\\right)", 0.6);
                } else {
                    flatten(&magnitude, out);
                }
                prefix(out, start, sign(i, t), 2.6);
                if i > 0 {
                    out[start].break_before = true;
                }
            }
        }
        Expr::Neg(inner) => {
            let start = out.len();
            flatten(inner, out);
            prefix(out, start, "-", 1.6);
        }
        Expr::Integer(n) => {
            let digits = n.to_string();
            let chunk = ROW_BUDGET as usize - 4;
            let bytes: Vec<char> = digits.chars().collect();
            for (i, c) in bytes.chunks(chunk).enumerate() {
                let s: String = c.iter().collect();
                let w = s.len() as f64;
                out.push(piece(s, w, i > 0));
            }
        }
        Expr::Product(_) | Expr::Quotient(..) => match e.as_fraction() {
            Some((up, down)) => {
                let den = {
                    let mut d = String::new();
                    fraction_part(&down, &mut d);
                    d
                };
                let den_width = factors_width(&down);
                // Small factors of the numerator stay over the bar; the wide ones follow it.
                let (small, wide): (Vec<Expr>, Vec<Expr>) =
                    up.into_iter().partition(|f| width(f) <= ROW_BUDGET / 3.0);
                if den_width + factors_width(&small) + 4.0 <= ROW_BUDGET {
                    let mut num = String::new();
                    fraction_part(&small, &mut num);
                    let lead = format!("\\frac{{{num}}}{{{den}}}");
                    let lead_width = den_width.max(factors_width(&small)) + 1.0;
                    out.push(piece(lead, lead_width, false));
                    bracketed_factors(&wide, out);
                } else {
                    let mut numerator = small;
                    numerator.extend(wide);
                    bracketed_factors(&numerator, out);
                    out.push(piece("\\Big/".into(), 1.5, true));
                    bracketed_factors(&down, out);
                }
            }
            None => match e {
                Expr::Product(f) => bracketed_factors(f, out),
                _ => unreachable!("a quotient always has a denominator"),
            },
        },
        Expr::Integral {
            integrand,
            variable,
            lower,
            upper,
        } => {
            let start = out.len();
            flatten(integrand, out);
            let mut head = String::from("\\int_{");
            write(lower, &mut head);
            head.push_str("}^{");
            write(upper, &mut head);
            head.push_str("} \\Bigl(");
            prefix(out, start, &head, 4.0);
            suffix(out, &format!("\\Bigr)\\,d{}", variable.latex()), 2.0);
        }
        _ => out.push(piece(render(e), width(e), false)),
    }
}

/// Factors in a row, each wide sum between `\Bigl(`…`\Bigr)` (a `\left`…`\right` pair may
/// not span rows), breaks allowed between factors.
fn bracketed_factors(f: &[Expr], out: &mut Vec<Piece>) {
    for (i, g) in f.iter().enumerate() {
        let start = out.len();
        if g.precedence() < Precedence::Power {
            if width(g) <= ROW_BUDGET {
                let mut s = String::new();
                wrap(g, Precedence::Power, &mut s);
                out.push(piece(s, width(g) + 1.2, false));
            } else {
                out.push(piece("\\Bigl(".into(), 0.8, false));
                flatten(g, out);
                suffix(out, "\\Bigr)", 0.8);
            }
        } else {
            flatten(g, out);
        }
        if i > 0 {
            let joint = if matches!(g, Expr::Integer(_)) {
                " \\cdot "
            } else {
                "\\,"
            };
            prefix(out, start, joint, 0.6);
            out[start].break_before = true;
        }
    }
}

fn factors_width(f: &[Expr]) -> f64 {
    if f.is_empty() {
        1.0
    } else {
        f.iter()
            .map(|g| {
                width(g)
                    + if g.precedence() < Precedence::Power {
                        1.2
                    } else {
                        0.3
                    }
            })
            .sum()
    }
}

/// The number of decimal digits of `n`, from its bit length (exact to one digit, and free of
/// the decimal conversion that a thousand-digit coefficient would cost at every level).
fn digits(n: &crate::exact::Integer) -> f64 {
    (n.bits() as f64 * std::f64::consts::LOG10_2).floor() + 1.0
}

/// The typeset width of `e` in digit widths, estimated from its form (display style: a
/// fraction is as wide as the wider of its parts).
pub fn width(e: &Expr) -> f64 {
    match e {
        Expr::Integer(n) => digits(n),
        Expr::Rational(q) => digits(q.numer()).max(digits(q.denom())) + 1.0,
        Expr::Decimal(v) => decimal(*v).len() as f64 * 0.7,
        Expr::Pi | Expr::Infinity => 1.2,
        Expr::EulerGamma => 1.8,
        Expr::Symbol(s) => s.text().chars().count() as f64 * 1.1,
        Expr::Sum(terms) => terms
            .iter()
            .map(|t| {
                let m = t.split_sign().1;
                width(&m)
                    + 2.6
                    + if m.precedence() < Precedence::Product {
                        1.2
                    } else {
                        0.0
                    }
            })
            .sum(),
        Expr::Neg(inner) => width(inner) + 1.6,
        Expr::Product(f) => match e.as_fraction() {
            Some((up, down)) => factors_width(&up).max(factors_width(&down)) + 1.0,
            None => factors_width(f),
        },
        Expr::Quotient(a, b) => width(a).max(width(b)) + 1.0,
        Expr::Power(b, x) => {
            width(b)
                + 0.7 * width(x)
                + if b.precedence() < Precedence::Atom {
                    1.2
                } else {
                    0.0
                }
        }
        Expr::Sqrt(inner) => width(inner) + 1.6,
        Expr::Apply(_, args) => 3.0 + args.iter().map(width).sum::<f64>() + 1.2,
        Expr::Integral {
            integrand,
            lower,
            upper,
            ..
        } => 4.0 + 0.7 * width(lower).max(width(upper)) + width(integrand),
        Expr::Order(inner) => 3.0 + width(inner),
        Expr::Call(f, args) => {
            f.text().chars().count() as f64 + args.iter().map(width).sum::<f64>() + 1.2
        }
        Expr::Derivative(inner, _) => width(inner) + 3.0,
        Expr::Abs(inner) => width(inner) + 1.0,
        Expr::Series(term, _) => width(term) + 2.5,
    }
}
