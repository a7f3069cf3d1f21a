//! Exact real constants of the form $q\,\pi^k$.

use super::integer::Integer;
use super::rational::Rational;
use crate::notation::Expr;

/// $q\,\pi^k$ with $q \in \mathbb{Q}$ and $k \ge 0$: every lift, load and torque coefficient of
/// the thin-layer expansion has this form.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PiMultiple {
    coeff: Rational,
    pi_power: u32,
}

/// $\pi$ to 60 decimals, enough to round $q\pi^k$ correctly to `f64` for small $k$.
const PI_DIGITS: &str = "3141592653589793238462643383279502884197169399375105820974944";

impl PiMultiple {
    /// $q\,\pi^k$ (zero is always stored with $k = 0$, so equal numbers compare equal).
    pub fn new(coeff: Rational, pi_power: u32) -> Self {
        let pi_power = if coeff.is_zero() { 0 } else { pi_power };
        PiMultiple { coeff, pi_power }
    }
    pub fn rational(q: Rational) -> Self {
        PiMultiple::new(q, 0)
    }
    pub fn coeff(&self) -> &Rational {
        &self.coeff
    }
    pub fn pi_power(&self) -> u32 {
        self.pi_power
    }
    pub fn is_zero(&self) -> bool {
        self.coeff.is_zero()
    }
    /// The nearest `f64`: $q$ times a 200-bit rational enclosure of $\pi^k$, rounded once.
    pub fn to_f64(&self) -> f64 {
        let digits = PI_DIGITS.len() as u32 - 1;
        let pi = Rational::new(
            PI_DIGITS.parse::<Integer>().expect("π digits parse"),
            Integer::from(10).pow(digits),
        );
        (&self.coeff * &pi.pow(self.pi_power)).to_f64()
    }
    /// The number as a formula, $q\,\pi^k$.
    pub fn to_expr(&self) -> Expr {
        Expr::product([
            Expr::rational(&self.coeff),
            Expr::powi(Expr::Pi, i64::from(self.pi_power)),
        ])
    }
    /// Plain text: `3π/8`, `−2283π/2048`, `957/160` (with a true minus sign).
    pub fn to_text(&self) -> String {
        self.to_expr().to_text()
    }
    /// SymPy: `3*pi/8`.
    pub fn to_sympy(&self) -> String {
        self.to_expr().to_sympy()
    }
    /// LaTeX: `\frac{3\pi}{8}`.
    pub fn to_latex(&self) -> String {
        self.to_expr().to_latex()
    }
}

/// `q·sym` as a LaTeX fraction, with the sign in front.
pub fn latex_fraction(q: &Rational, sym: &str) -> String {
    if q.is_zero() {
        return "0".to_string();
    }
    let sign = if q.is_negative() { "-" } else { "" };
    let n = q.numer().abs();
    let num = match (n.is_one(), sym.is_empty()) {
        (true, false) => sym.to_string(),
        _ => format!("{n}{sym}"),
    };
    if q.is_integer() {
        format!("{sign}{num}")
    } else {
        format!("{sign}\\frac{{{num}}}{{{}}}", q.denom())
    }
}

/// Unicode superscript digits of a string of decimal digits.
pub fn superscript_digits(digits: &str) -> String {
    const SUP: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    digits
        .chars()
        .map(|c| SUP[c.to_digit(10).expect("digit") as usize])
        .collect()
}

/// Unicode superscript digits for exponents in plain text.
pub fn superscript(k: u32) -> String {
    const SUP: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    k.to_string()
        .chars()
        .map(|c| SUP[c.to_digit(10).expect("digit") as usize])
        .collect()
}
