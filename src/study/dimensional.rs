//! Dimensional results: products of physical symbols with rational exponents.
//!
//! A scene's dimensionless lift becomes a force per unit length through its scalings
//! (pressure scale $p_0$, contact length $l_c$) and its softness $\eta$. Keeping those as
//! exact monomials lets the tool assemble Table 1 of the paper rather than quote it.

use crate::exact::{PiMultiple, Rational};
use crate::notation::Expr;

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
    /// The symbol as a formula of the one notation (the layer modulus is the sum $2G + \lambda$).
    pub fn expr(self) -> Expr {
        use crate::notation::Symbol as S;
        match self {
            Symbol::Viscosity => Expr::symbol(S::VISCOSITY),
            Symbol::Speed => Expr::symbol(S::SPEED),
            Symbol::LayerThickness => Expr::symbol(S::LAYER_THICKNESS),
            Symbol::Radius => Expr::symbol(S::RADIUS),
            Symbol::Gap => Expr::symbol(S::GAP),
            Symbol::LayerModulus => {
                Expr::int(2) * Expr::symbol(S::SHEAR_MODULUS) + Expr::symbol(S::LAME)
            }
            Symbol::AngularVelocity => Expr::symbol(S::ANGULAR_VELOCITY),
        }
    }
}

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
    /// [`Monomial::at_primes`] as our side of a check: a floating-point evaluation, so not the
    /// correctly rounded value of the exact product; its error is estimated from the
    /// operations (a power and a product per factor, each within a few ulp).
    pub fn at_primes_estimate(&self) -> crate::value::Estimate {
        let v = self.at_primes();
        let operations = 2.0 * self.factors.len() as f64 + 4.0;
        crate::value::Estimate::estimate(
            v,
            4.0 * operations * f64::EPSILON * v.abs(),
            "the monomial evaluated in floating point at distinct primes",
        )
    }
    /// The monomial times a dimensionless constant $q\pi^k$.
    pub fn times(&self, c: &PiMultiple) -> Monomial {
        self.mul(&Monomial::new(c.coeff().clone(), c.pi_power(), 0, &[]))
    }

    /// The monomial as a formula: $q\sqrt2^{\,b}\pi^a \prod_i s_i^{e_i}$.
    pub fn to_expr(&self) -> Expr {
        let sqrt2 = if self.sqrt2 {
            Expr::sqrt(Expr::int(2))
        } else {
            Expr::one()
        };
        Expr::product([
            Expr::rational(&self.coeff),
            sqrt2,
            Expr::powi(Expr::Pi, i64::from(self.pi_power)),
            self.symbols_expr(),
        ])
    }
    /// The symbols only, e.g. $\mu^2V^2H_lR^{3/2}/(h_0^{7/2}(2G + \lambda))$.
    pub fn symbols_expr(&self) -> Expr {
        Expr::product(self.factors.iter().map(|(s, e)| Expr::powq(s.expr(), e)))
    }
    /// Plain text, e.g. `3√2·πμ²V²H_l R^(3/2)/(4h₀^(7/2)(2G + λ))`.
    pub fn to_text(&self) -> String {
        self.to_expr().to_text()
    }
    /// The symbols only, in plain text.
    pub fn symbols_text(&self) -> String {
        self.symbols_expr().to_text()
    }
    /// LaTeX.
    pub fn to_latex(&self) -> String {
        self.to_expr().to_latex()
    }
    /// SymPy syntax.
    pub fn to_sympy(&self) -> String {
        self.to_expr().to_sympy()
    }
}
