//! Dimensional results: products of physical symbols with rational exponents.
//!
//! A scene's dimensionless lift becomes a force per unit length through its scalings
//! (pressure scale $p_0$, contact length $l_c$) and its softness $\eta$. Keeping those as
//! exact monomials lets the tool assemble Table 1 of the paper rather than quote it.

use crate::exact::pi_multiple::{latex_fraction, superscript};
use crate::exact::{PiMultiple, Rational};

/// A physical symbol, with its text and LaTeX spellings.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Symbol {
    Viscosity,
    Speed,
    LayerThickness,
    Radius,
    Gap,
    /// The layer's effective modulus $2G + \lambda$.
    LayerModulus,
    /// The journal's angular velocity $\omega$.
    AngularVelocity,
}

impl Symbol {
    /// A distinct prime per symbol, at which [`Monomial::at_primes`] evaluates.
    pub fn test_prime(self) -> f64 {
        match self {
            Symbol::Viscosity => 2.0,
            Symbol::Speed => 3.0,
            Symbol::LayerThickness => 5.0,
            Symbol::Radius => 7.0,
            Symbol::Gap => 11.0,
            Symbol::LayerModulus => 13.0,
            Symbol::AngularVelocity => 17.0,
        }
    }
    fn text(self) -> &'static str {
        match self {
            Symbol::Viscosity => "μ",
            Symbol::Speed => "V",
            Symbol::LayerThickness => "H_l",
            Symbol::Radius => "R",
            Symbol::Gap => "h₀",
            Symbol::LayerModulus => "(2G + λ)",
            Symbol::AngularVelocity => "ω",
        }
    }
    fn latex(self) -> &'static str {
        match self {
            Symbol::Viscosity => "\\mu",
            Symbol::Speed => "V",
            Symbol::LayerThickness => "H_l",
            Symbol::Radius => "R",
            Symbol::Gap => "h_0",
            Symbol::LayerModulus => "(2G+\\lambda)",
            Symbol::AngularVelocity => "\\omega",
        }
    }
    fn sympy(self) -> &'static str {
        match self {
            Symbol::Viscosity => "mu",
            Symbol::Speed => "V",
            Symbol::LayerThickness => "H_l",
            Symbol::Radius => "R",
            Symbol::Gap => "h_0",
            Symbol::LayerModulus => "(2*G + lambda)",
            Symbol::AngularVelocity => "omega",
        }
    }
}

/// Symbols with their exponents.
type Factors = Vec<(Symbol, Rational)>;

/// $q\,\pi^a\,\sqrt{2}^{\,b} \prod_i s_i^{e_i}$ with rational exponents $e_i$.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Monomial {
    coeff: Rational,
    pi_power: u32,
    /// $b \in \{0, 1\}$ after normalisation: even powers of $\sqrt2$ live in `coeff`.
    sqrt2: bool,
    factors: Vec<(Symbol, Rational)>,
}

impl Monomial {
    /// $q\,\pi^a\,\sqrt2^{\,b}\,\mu^2V^2H_l R^{3/2}/(G\,h_0^{7/2})$: the form of the lift per unit
    /// length of every thin compressible (Winkler-type) layer in the paper's Table 1.
    pub fn layer_lift(q: Rational, pi_power: u32, sqrt2_power: u32) -> Monomial {
        Monomial::new(
            q,
            pi_power,
            sqrt2_power,
            &[
                (Symbol::Viscosity, Rational::from(2)),
                (Symbol::Speed, Rational::from(2)),
                (Symbol::LayerThickness, Rational::one()),
                (Symbol::Radius, Rational::ratio(3, 2)),
                (Symbol::Gap, Rational::ratio(-7, 2)),
                (Symbol::LayerModulus, Rational::from(-1)),
            ],
        )
    }

    /// $q\,\pi^a\,\sqrt2^{\,b}\prod s_i^{e_i}$.
    pub fn new(
        q: Rational,
        pi_power: u32,
        sqrt2_power: u32,
        factors: &[(Symbol, Rational)],
    ) -> Self {
        let mut m = Monomial {
            coeff: q,
            pi_power,
            sqrt2: false,
            factors: Vec::new(),
        };
        m.absorb_sqrt2(sqrt2_power);
        for (s, e) in factors {
            m.push_factor(*s, e.clone());
        }
        m
    }
    fn absorb_sqrt2(&mut self, k: u32) {
        let total = k + u32::from(self.sqrt2);
        self.coeff = &self.coeff * &Rational::from(2i64.pow(total / 2));
        self.sqrt2 = total % 2 == 1;
    }
    fn push_factor(&mut self, s: Symbol, e: Rational) {
        match self.factors.iter_mut().find(|(t, _)| *t == s) {
            Some((_, x)) => *x = &*x + &e,
            None => self.factors.push((s, e)),
        }
        self.factors.retain(|(_, x)| !x.is_zero());
        self.factors.sort_by_key(|(s, _)| *s);
    }
    /// The product of two monomials.
    pub fn mul(&self, other: &Monomial) -> Monomial {
        let mut m = Monomial {
            coeff: &self.coeff * &other.coeff,
            pi_power: self.pi_power + other.pi_power,
            sqrt2: self.sqrt2,
            factors: self.factors.clone(),
        };
        m.absorb_sqrt2(u32::from(other.sqrt2));
        for (s, e) in &other.factors {
            m.push_factor(*s, e.clone());
        }
        m
    }
    /// The value with every symbol set to its own prime ([`Symbol::test_prime`]). By unique
    /// factorisation (and $\pi$ transcendental) two monomials with different powers or
    /// coefficients take different values there, so comparing these numbers compares the
    /// monomials: the form in which a table of the paper becomes a [`Claim`].
    ///
    /// [`Claim`]: crate::value::Claim
    pub fn at_primes(&self) -> f64 {
        let mut v = self.coeff.to_f64() * std::f64::consts::PI.powi(self.pi_power as i32);
        if self.sqrt2 {
            v *= std::f64::consts::SQRT_2;
        }
        for (s, e) in &self.factors {
            v *= s.test_prime().powf(e.to_f64());
        }
        v
    }
    /// The monomial times a dimensionless constant $q\pi^k$.
    pub fn times(&self, c: &PiMultiple) -> Monomial {
        self.mul(&Monomial::new(c.coeff().clone(), c.pi_power(), 0, &[]))
    }

    /// Factors with non-negative exponents, and the others with their exponents negated.
    fn split(&self) -> (Factors, Factors) {
        let up = self
            .factors
            .iter()
            .filter(|(_, e)| !e.is_negative())
            .cloned();
        let down = self
            .factors
            .iter()
            .filter(|(_, e)| e.is_negative())
            .map(|(s, e)| (*s, -e));
        (up.collect(), down.collect())
    }

    /// Plain text, e.g. `(3√2π/4) μ²V²H_l R^(3/2) / ((2G + λ) h₀^(7/2))`.
    pub fn to_text(&self) -> String {
        let c = PiMultiple::new(self.coeff.clone(), self.pi_power).to_text();
        let c = if self.sqrt2 {
            insert_sqrt2(&c, "√2")
        } else {
            c
        };
        format!("({c}) {}", self.symbols_text())
    }
    /// The symbols only, e.g. `μ² V² H_l R^(3/2) / (h₀^(7/2) (2G + λ))`.
    pub fn symbols_text(&self) -> String {
        let power = |s: Symbol, e: &Rational| {
            if e.is_one() {
                s.text().to_string()
            } else if e.is_integer() {
                let k = e.numer().to_i64().unwrap_or(0) as u32;
                format!("{}{}", s.text(), superscript(k))
            } else {
                format!("{}^({e})", s.text())
            }
        };
        let (up, down) = self.split();
        let up: Vec<String> = up.iter().map(|(s, e)| power(*s, e)).collect();
        let down: Vec<String> = down.iter().map(|(s, e)| power(*s, e)).collect();
        let mut out = up.join(" ");
        if !down.is_empty() {
            out.push_str(&format!(" / ({})", down.join(" ")));
        }
        out
    }
    /// LaTeX, e.g. `\frac{3\sqrt{2}\pi}{4}\,\frac{\mu^{2}V^{2}H_l R^{3/2}}{(2G+\lambda)h_0^{7/2}}`.
    pub fn to_latex(&self) -> String {
        let sym = match (self.sqrt2, self.pi_power) {
            (false, 0) => String::new(),
            (true, 0) => "\\sqrt{2}".to_string(),
            (s, k) => format!(
                "{}{}",
                if s { "\\sqrt{2}" } else { "" },
                if k == 1 {
                    "\\pi".to_string()
                } else {
                    format!("\\pi^{{{k}}}")
                }
            ),
        };
        let c = latex_fraction(&self.coeff, &sym);
        format!("{c}\\,{}", self.symbols_latex())
    }
    /// The symbols only, in LaTeX.
    pub fn symbols_latex(&self) -> String {
        let power = |s: Symbol, e: &Rational| {
            if e.is_one() {
                s.latex().to_string()
            } else {
                format!("{}^{{{e}}}", s.latex())
            }
        };
        let (up, down) = self.split();
        let up: String = up
            .iter()
            .map(|(s, e)| power(*s, e))
            .collect::<Vec<_>>()
            .join(" ");
        let down: String = down
            .iter()
            .map(|(s, e)| power(*s, e))
            .collect::<Vec<_>>()
            .join(" ");
        if down.is_empty() {
            up
        } else {
            format!("\\frac{{{up}}}{{{down}}}")
        }
    }
    /// SymPy syntax.
    pub fn to_sympy(&self) -> String {
        let mut parts = vec![PiMultiple::new(self.coeff.clone(), self.pi_power).to_sympy()];
        if self.sqrt2 {
            parts.push("sqrt(2)".into());
        }
        parts.push(self.symbols_sympy());
        parts.join("*")
    }
    /// The symbols only, in SymPy syntax.
    pub fn symbols_sympy(&self) -> String {
        let mut parts = Vec::new();
        for (s, e) in &self.factors {
            parts.push(if e.is_one() {
                s.sympy().to_string()
            } else {
                format!("{}**({e})", s.sympy())
            });
        }
        parts.join("*")
    }
}

/// Put `√2` after the leading integer of `3π/4` → `3√2π/4`.
fn insert_sqrt2(c: &str, r: &str) -> String {
    let (sign, body) = c.strip_prefix('-').map_or(("", c), |b| ("-", b));
    let digits: String = body.chars().take_while(char::is_ascii_digit).collect();
    format!("{sign}{digits}{r}{}", &body[digits.len()..])
}
