//! Rendering class functions $E(t) + x\,O(t)$, $t = 1/(1+x^2)$, as rational functions of $x$.
//!
//! Each part is brought over its own denominator: $\sum_{m=v}^{M} e_m t^m =
//! N(x^2)/(1+x^2)^M$ with $N(u) = \sum_m e_m (1+u)^{M-m}$, then $N = c \cdot P$ with $P$ a
//! primitive integer polynomial whose lowest coefficient is positive. This is the form the
//! paper writes, e.g. $p_1 = 3(3-5x^2)/(5(1+x^2)^5)$.

use crate::exact::{GapFunction, Integer, Poly, Rational};
use crate::notation::{Expr, Symbol};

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
        // Σ_k a_k t^k = Σ_k a_k (1 + u)^{m−k} / (1 + u)^m with u = x^{2n}: Horner in (1 + u)
        // on the primitive integer coefficients, so that no step normalises a fraction (the
        // rational version spent most of a large report in gcds); the content rides along
        // and one normalisation at the end makes the result canonical.
        let a = part.primitive();
        let mut n: Vec<Integer> = vec![a[v].clone()];
        for coefficient in &a[v + 1..=m] {
            // n ← n·(1 + u) + a_k
            n.push(Integer::zero());
            for i in (1..n.len()).rev() {
                let below = n[i - 1].clone();
                n[i] += &below;
            }
            n[0] += coefficient;
        }
        let n = Poly::from_integer_scaled(n, part.content().clone());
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

/// One part $c\,x^s P(x^{2n}) / (1+x^{2n})^M$ as a formula in the variable `var`.
fn term_expr(t: &Term, var: &Symbol) -> Expr {
    let x = || Expr::symbol(var.clone());
    let poly = Expr::sum(t.poly.iter().enumerate().map(|(j, c)| {
        let power = i64::from(t.two_n * j as u32 + t.x_power);
        Expr::integer(c) * Expr::powi(x(), power)
    }));
    let gap = Expr::one() + Expr::powi(x(), i64::from(t.two_n));
    Expr::product([
        Expr::rational(&t.content),
        poly,
        Expr::powi(gap, -i64::from(t.gap_power)),
    ])
}

/// $\sum_s x^s A_s(t)$, $t = 1/(1+x^{2n})$, as a formula in the variable `var`: each part over
/// its own denominator, in the form the paper writes.
pub fn parts_expr(f: &Parts, var: &Symbol) -> Expr {
    Expr::sum(terms(f).iter().map(|t| term_expr(t, var)))
}

/// A class function of $x$ as a formula.
pub fn expr(f: &GapFunction) -> Expr {
    parts_expr(&Parts::of_gap_function(f), &Symbol::X)
}
/// Plain text, e.g. `3(3 − 5x²)/(5(1 + x²)⁵)`.
pub fn text(f: &GapFunction) -> String {
    expr(f).to_text()
}
/// SymPy syntax, e.g. `3*(3 - 5*x**2)/(5*(1 + x**2)**5)`.
pub fn sympy(f: &GapFunction) -> String {
    expr(f).to_sympy()
}
/// LaTeX, e.g. `\frac{3\left(3 - 5x^{2}\right)}{5\left(1 + x^{2}\right)^{5}}`.
pub fn latex(f: &GapFunction) -> String {
    expr(f).to_latex()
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
