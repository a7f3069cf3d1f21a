//! Rendering class functions $E(t) + x\,O(t)$, $t = 1/(1+x^2)$, as rational functions of $x$.
//!
//! Each part is brought over its own denominator: $\sum_{m=v}^{M} e_m t^m =
//! N(x^2)/(1+x^2)^M$ with $N(u) = \sum_m e_m (1+u)^{M-m}$, then $N = c \cdot P$ with $P$ a
//! primitive integer polynomial whose lowest coefficient is positive. This is the form the
//! paper writes, e.g. $p_1 = 3(3-5x^2)/(5(1+x^2)^5)$.

use crate::exact::pi_multiple::superscript;
use crate::exact::{GapFunction, Integer, Poly, Rational};

/// One part $c \cdot x^s P(x^{2n}) / (1+x^{2n})^M$.
struct Term {
    content: Rational,
    x_power: u32,
    two_n: u32,
    /// Primitive integer coefficients of $P(u)$, lowest first.
    poly: Vec<Integer>,
    gap_power: u32,
}

/// The parts $x^s A_s(t)$ of a function, with $t = 1/(1+x^{2n})$.
pub struct Parts<'a> {
    /// $2n$: the power of $x$ in the rigid gap.
    pub two_n: u32,
    pub parts: Vec<(u32, &'a Poly)>,
}

impl<'a> Parts<'a> {
    fn of_gap_function(f: &'a GapFunction) -> Self {
        Parts {
            two_n: 2,
            parts: vec![(0, f.even()), (1, f.odd())],
        }
    }
}

fn terms(f: &Parts) -> Vec<Term> {
    let mut out = Vec::new();
    for &(s, part) in &f.parts {
        let (Some(v), Some(m)) = (part.valuation(), part.degree()) else {
            continue;
        };
        let one_plus_u = Poly::from_i64(&[1, 1]);
        let mut n = Poly::constant(part.coeff(v));
        for k in v + 1..=m {
            n = n.mul(&one_plus_u).add(&Poly::constant(part.coeff(k)));
        }
        let mut content = n.content().clone();
        let mut poly = n.primitive().to_vec();
        if poly
            .iter()
            .find(|c| !c.is_zero())
            .is_some_and(Integer::is_negative)
        {
            content = -content;
            poly = poly.iter().map(|c| -c).collect();
        }
        out.push(Term {
            content,
            x_power: s,
            two_n: f.two_n,
            poly,
            gap_power: m as u32,
        });
    }
    out
}

/// The three notations differ only in these tokens.
struct Style {
    times: &'static str,
    pow: fn(&str, u32) -> String,
    frac: fn(&str, &str) -> String,
    paren: fn(&str) -> String,
    minus: &'static str,
    is_latex: bool,
}

const TEXT: Style = Style {
    times: "",
    pow: |b, k| format!("{b}{}", superscript(k)),
    frac: |n, d| format!("{n}/{d}"),
    paren: |s| format!("({s})"),
    minus: "−",
    is_latex: false,
};
const SYMPY: Style = Style {
    times: "*",
    pow: |b, k| format!("{b}**{k}"),
    frac: |n, d| format!("{n}/{d}"),
    paren: |s| format!("({s})"),
    minus: "-",
    is_latex: false,
};
const LATEX: Style = Style {
    times: "",
    pow: |b, k| format!("{b}^{{{k}}}"),
    frac: |n, d| format!("\\frac{{{n}}}{{{d}}}"),
    paren: |s| format!("\\left({s}\\right)"),
    minus: "-",
    is_latex: true,
};

fn x_pow(st: &Style, k: u32) -> String {
    match k {
        0 => String::new(),
        1 => "x".to_string(),
        k => (st.pow)("x", k),
    }
}

/// $x^s P(x^2)$ in ascending powers, and whether it is a single monomial.
fn numerator_poly(st: &Style, t: &Term) -> (String, bool) {
    let mut s = String::new();
    let nonzero: Vec<(usize, &Integer)> = t
        .poly
        .iter()
        .enumerate()
        .filter(|(_, c)| !c.is_zero())
        .collect();
    for (idx, (j, c)) in nonzero.iter().enumerate() {
        let xp = x_pow(st, t.two_n * *j as u32 + t.x_power);
        let a = c.abs();
        let mag = match (a.is_one(), xp.is_empty()) {
            (true, false) => xp,
            (_, true) => a.to_string(),
            (false, false) => format!("{a}{}{xp}", st.times),
        };
        if idx == 0 {
            if c.is_negative() {
                s.push_str(st.minus);
            }
            s.push_str(&mag);
        } else {
            s.push_str(match (c.is_negative(), st.minus) {
                (false, _) => " + ",
                (true, "−") => " − ",
                (true, _) => " - ",
            });
            s.push_str(&mag);
        }
    }
    (s, nonzero.len() == 1)
}

fn render_term(st: &Style, t: &Term) -> (bool, String) {
    let gap = &format!("1 + {}", x_pow(st, t.two_n));
    let (poly, single) = numerator_poly(st, t);
    let q = &t.content;
    let n = q.numer().abs();
    let bare_number = single && poly.chars().all(|c| c.is_ascii_digit());
    // The numerator as a product, with the sum in parentheses when it needs them.
    let (num, num_is_sum) = if bare_number {
        (
            (&n * &poly.parse::<Integer>().expect("integer")).to_string(),
            false,
        )
    } else if n.is_one() {
        (poly, !single)
    } else if single {
        (format!("{n}{}{poly}", st.times), false)
    } else {
        (format!("{n}{}{}", st.times, (st.paren)(&poly)), false)
    };
    let gap_pow = match t.gap_power {
        0 => String::new(),
        1 => (st.paren)(gap),
        k => (st.pow)(&(st.paren)(gap), k),
    };
    let d = q.denom();
    let (den, den_is_product) = match (d.is_one(), gap_pow.is_empty()) {
        (true, true) => (String::new(), false),
        (true, false) => (gap_pow, false),
        (false, true) => (d.to_string(), false),
        (false, false) => (format!("{d}{}{gap_pow}", st.times), true),
    };
    let body = if den.is_empty() {
        num
    } else if st.is_latex {
        (st.frac)(&num, &den)
    } else {
        let num = if num_is_sum { (st.paren)(&num) } else { num };
        let den = if den_is_product {
            (st.paren)(&den)
        } else {
            den
        };
        (st.frac)(&num, &den)
    };
    (q.is_negative(), body)
}

fn render(st: &Style, f: &Parts) -> String {
    let ts = terms(f);
    if ts.is_empty() {
        return "0".to_string();
    }
    let mut out = String::new();
    for (i, t) in ts.iter().enumerate() {
        let (neg, body) = render_term(st, t);
        match (i, neg) {
            (0, true) => out.push_str(st.minus),
            (0, false) => {}
            (_, true) => out.push_str(if st.minus == "−" { " − " } else { " - " }),
            (_, false) => out.push_str(" + "),
        }
        out.push_str(&body);
    }
    out
}

/// Plain text, e.g. `3(3 − 5x²)/(5(1 + x²)⁵)`.
pub fn text(f: &GapFunction) -> String {
    render(&TEXT, &Parts::of_gap_function(f))
}
/// SymPy syntax, e.g. `3*(3 - 5*x**2)/(5*(1 + x**2)**5)`.
pub fn sympy(f: &GapFunction) -> String {
    render(&SYMPY, &Parts::of_gap_function(f))
}
/// LaTeX, e.g. `\frac{3\left(3 - 5x^{2}\right)}{5\left(1 + x^{2}\right)^{5}}`.
pub fn latex(f: &GapFunction) -> String {
    render(&LATEX, &Parts::of_gap_function(f))
}
/// Plain text of $\sum_s x^s A_s(t)$, $t = 1/(1+x^{2n})$.
pub fn parts_text(f: &Parts) -> String {
    render(&TEXT, f)
}
/// SymPy syntax of $\sum_s x^s A_s(t)$.
pub fn parts_sympy(f: &Parts) -> String {
    render(&SYMPY, f)
}
/// LaTeX of $\sum_s x^s A_s(t)$.
pub fn parts_latex(f: &Parts) -> String {
    render(&LATEX, f)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Poly;

    fn p0() -> GapFunction {
        GapFunction::odd_part(Poly::monomial(Rational::from(2), 2)).unwrap()
    }
    fn p1() -> GapFunction {
        GapFunction::even_part(Poly::from_coeffs(&[
            Rational::zero(),
            Rational::zero(),
            Rational::zero(),
            Rational::zero(),
            Rational::from(-3),
            Rational::ratio(24, 5),
        ]))
    }

    #[test]
    fn paper_forms() {
        assert_eq!(text(&p0()), "2x/(1 + x²)²");
        assert_eq!(sympy(&p0()), "2*x/(1 + x**2)**2");
        assert_eq!(latex(&p0()), "\\frac{2x}{\\left(1 + x^{2}\\right)^{2}}");
        assert_eq!(text(&p1()), "3(3 − 5x²)/(5(1 + x²)⁵)");
        assert_eq!(sympy(&p1()), "3*(3 - 5*x**2)/(5*(1 + x**2)**5)");
        assert_eq!(
            latex(&p1()),
            "\\frac{3\\left(3 - 5x^{2}\\right)}{5\\left(1 + x^{2}\\right)^{5}}"
        );
    }
}
