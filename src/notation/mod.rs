//! One notation: every formula a user reads is an [`Expr`], and each format has one renderer.
//!
//! The exact objects of the toolkit (rationals, $q\pi^k$, $q\pi\csc(r\pi)$ with its radicals,
//! the class functions of $x$, the journal's functions of $\varepsilon$, the dimensional
//! monomials) convert into this tree; [`text`], [`latex`] and [`sympy`] render it. No renderer
//! knows where an expression came from, so the three notations cannot drift apart: the
//! SymPy string parses to the expression the LaTeX shows.
//!
//! The tree is kept small and unsimplified: constructors only flatten nested sums and
//! products, drop zero terms and unit factors, and fold the numerical coefficient of a
//! product to its front. What an expression *means* is fixed here; how it reads is each
//! renderer's business (a product with a rational coefficient $\frac{a}{b}\,\pi$ reads as
//! $\frac{a\pi}{b}$, negative powers go below the fraction bar).

pub mod latex;
pub mod symbol;
pub mod sympy;
pub mod text;

pub use symbol::Symbol;

use crate::exact::{Integer, Rational};

/// A formula. Numbers are exact ([`Expr::Integer`], [`Expr::Rational`]) except
/// [`Expr::Decimal`], a floating-point constant inside an asymptotic law, rendered as the
/// shortest decimal that round-trips.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    Integer(Integer),
    /// $p/q$ in lowest terms with $q > 1$ (an integer is always [`Expr::Integer`]).
    Rational(Rational),
    Decimal(f64),
    Pi,
    /// $\infty$, as a limit of integration.
    Infinity,
    /// The Euler–Mascheroni constant $\gamma_E$.
    EulerGamma,
    Symbol(Symbol),
    /// $\sum_i t_i$, at least two terms.
    Sum(Vec<Expr>),
    /// $\prod_i f_i$, at least two factors; a numerical coefficient, if any, comes first.
    Product(Vec<Expr>),
    Neg(Box<Expr>),
    /// $a / b$.
    Quotient(Box<Expr>, Box<Expr>),
    /// $b^e$.
    Power(Box<Expr>, Box<Expr>),
    Sqrt(Box<Expr>),
    Apply(Function, Vec<Expr>),
    /// $\int_a^b f\,dv$.
    Integral {
        integrand: Box<Expr>,
        variable: Symbol,
        lower: Box<Expr>,
        upper: Box<Expr>,
    },
    /// The order symbol $O(e)$ of a truncated series.
    Order(Box<Expr>),
    /// A named function applied, $p(x)$ (the unknowns of a model).
    Call(Symbol, Vec<Expr>),
    /// $\frac{d}{dv} e$.
    Derivative(Box<Expr>, Symbol),
    /// $|e|$.
    Abs(Box<Expr>),
    /// $\sum_k e$ over an index.
    Series(Box<Expr>, Symbol),
}

/// The functions a formula may apply, each with its one spelling per format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Function {
    Sin,
    Cos,
    Csc,
    Log,
    Exp,
    /// The sine integral $\operatorname{Si}$.
    Si,
    /// The cosine integral $\operatorname{Ci}$.
    Ci,
    /// Euler's $\Gamma$.
    Gamma,
    /// The Beta function $B(a, b)$.
    Beta,
    Sinh,
    Cosh,
}

impl Expr {
    pub fn int(n: i64) -> Expr {
        Expr::Integer(Integer::from(n))
    }
    pub fn integer(n: &Integer) -> Expr {
        Expr::Integer(n.clone())
    }
    /// A rational number, as an [`Expr::Integer`] when it is one.
    pub fn rational(q: &Rational) -> Expr {
        if q.is_integer() {
            Expr::Integer(q.numer().clone())
        } else {
            Expr::Rational(q.clone())
        }
    }
    pub fn ratio(n: i64, d: i64) -> Expr {
        Expr::rational(&Rational::ratio(n, d))
    }
    pub fn zero() -> Expr {
        Expr::int(0)
    }
    pub fn one() -> Expr {
        Expr::int(1)
    }
    pub fn symbol(s: Symbol) -> Expr {
        Expr::Symbol(s)
    }
    pub fn decimal(v: f64) -> Expr {
        Expr::Decimal(v)
    }

    /// $\sum_i t_i$: nested sums flattened, zero terms dropped.
    pub fn sum(terms: impl IntoIterator<Item = Expr>) -> Expr {
        let mut out = Vec::new();
        for t in terms {
            match t {
                Expr::Sum(inner) => out.extend(inner),
                t if t.is_zero() => {}
                t => out.push(t),
            }
        }
        match out.len() {
            0 => Expr::zero(),
            1 => out.pop().expect("one term"),
            _ => Expr::Sum(out),
        }
    }

    /// $\prod_i f_i$: nested products flattened, unit factors dropped, any zero factor
    /// making the product zero, the numerical factors multiplied into one coefficient in
    /// front, and a negative coefficient taken out as a [`Expr::Neg`].
    pub fn product(factors: impl IntoIterator<Item = Expr>) -> Expr {
        let mut coeff = Rational::one();
        let mut rest = Vec::new();
        let mut negate = false;
        let push = |f: Expr, rest: &mut Vec<Expr>, coeff: &mut Rational| match f {
            Expr::Integer(n) => *coeff = &*coeff * &Rational::from_integer(n),
            Expr::Rational(q) => *coeff = &*coeff * &q,
            f => rest.push(f),
        };
        for f in factors {
            let f = match f {
                Expr::Neg(inner) => {
                    negate = !negate;
                    *inner
                }
                f => f,
            };
            match f {
                Expr::Product(inner) => {
                    for g in inner {
                        match g {
                            Expr::Neg(h) => {
                                negate = !negate;
                                push(*h, &mut rest, &mut coeff)
                            }
                            g => push(g, &mut rest, &mut coeff),
                        }
                    }
                }
                f => push(f, &mut rest, &mut coeff),
            }
        }
        if coeff.is_zero() {
            return Expr::zero();
        }
        if coeff.is_negative() {
            negate = !negate;
            coeff = -coeff;
        }
        let mut out = Vec::with_capacity(rest.len() + 1);
        if !coeff.is_one() || rest.is_empty() {
            out.push(Expr::rational(&coeff));
        }
        out.extend(rest);
        let e = if out.len() == 1 {
            out.pop().expect("one factor")
        } else {
            Expr::Product(out)
        };
        if negate {
            Expr::Neg(Box::new(e))
        } else {
            e
        }
    }

    /// $-e$ (a double negation cancels, a number changes sign).
    pub fn negate(self) -> Expr {
        match self {
            Expr::Neg(inner) => *inner,
            Expr::Integer(n) => Expr::Integer(-n),
            Expr::Rational(q) => Expr::Rational(-q),
            e if e.is_zero() => e,
            e => Expr::Neg(Box::new(e)),
        }
    }

    /// $a / b$ (a unit denominator is dropped; numbers divide exactly).
    pub fn quotient(a: Expr, b: Expr) -> Expr {
        match (&a, &b) {
            (_, Expr::Integer(n)) if n.is_one() => a,
            (Expr::Integer(_) | Expr::Rational(_), Expr::Integer(_) | Expr::Rational(_)) => {
                let q = a.as_rational().expect("number");
                let d = b.as_rational().expect("number");
                Expr::rational(&(&q / &d))
            }
            _ if a.is_zero() => Expr::zero(),
            _ => Expr::Quotient(Box::new(a), Box::new(b)),
        }
    }

    /// $b^e$ ($e = 1$ is dropped, $e = 0$ gives 1).
    pub fn pow(base: Expr, exponent: Expr) -> Expr {
        match exponent.as_rational() {
            Some(e) if e.is_one() => base,
            Some(e) if e.is_zero() => Expr::one(),
            _ => Expr::Power(Box::new(base), Box::new(exponent)),
        }
    }
    /// $b^k$ for an integer $k$.
    pub fn powi(base: Expr, k: i64) -> Expr {
        Expr::pow(base, Expr::int(k))
    }
    /// $b^k$ for a symbolic exponent $k$.
    pub fn powi_symbol(base: Expr, k: Symbol) -> Expr {
        Expr::Power(Box::new(base), Box::new(Expr::Symbol(k)))
    }
    /// $b^q$ for a rational $q$.
    pub fn powq(base: Expr, q: &Rational) -> Expr {
        Expr::pow(base, Expr::rational(q))
    }
    pub fn sqrt(e: Expr) -> Expr {
        Expr::Sqrt(Box::new(e))
    }
    pub fn apply(f: Function, args: impl IntoIterator<Item = Expr>) -> Expr {
        Expr::Apply(f, args.into_iter().collect())
    }
    pub fn call(f: Function, arg: Expr) -> Expr {
        Expr::Apply(f, vec![arg])
    }
    /// $\int_a^b f\,dv$.
    pub fn integral(integrand: Expr, variable: Symbol, lower: Expr, upper: Expr) -> Expr {
        Expr::Integral {
            integrand: Box::new(integrand),
            variable,
            lower: Box::new(lower),
            upper: Box::new(upper),
        }
    }
    /// $O(e)$.
    pub fn order(e: Expr) -> Expr {
        Expr::Order(Box::new(e))
    }
    /// The named function `f` at `args`.
    pub fn named(f: Symbol, args: impl IntoIterator<Item = Expr>) -> Expr {
        Expr::Call(f, args.into_iter().collect())
    }
    /// $\frac{d}{dv} e$.
    pub fn derivative(e: Expr, v: Symbol) -> Expr {
        Expr::Derivative(Box::new(e), v)
    }
    /// $|e|$.
    pub fn abs(e: Expr) -> Expr {
        Expr::Abs(Box::new(e))
    }
    /// $\sum_k e$.
    pub fn series(e: Expr, index: Symbol) -> Expr {
        Expr::Series(Box::new(e), index)
    }

    /// The number, if this is an exact one.
    pub fn as_rational(&self) -> Option<Rational> {
        match self {
            Expr::Integer(n) => Some(Rational::from_integer(n.clone())),
            Expr::Rational(q) => Some(q.clone()),
            Expr::Neg(inner) => inner.as_rational().map(|q| -q),
            _ => None,
        }
    }
    pub fn is_zero(&self) -> bool {
        match self {
            Expr::Integer(n) => n.is_zero(),
            Expr::Rational(q) => q.is_zero(),
            Expr::Decimal(v) => *v == 0.0,
            _ => false,
        }
    }

    /// Every symbol the expression uses, each once, in order of first use.
    pub fn symbols(&self) -> Vec<Symbol> {
        let mut out = Vec::new();
        self.collect_symbols(&mut out);
        out
    }
    fn collect_symbols(&self, out: &mut Vec<Symbol>) {
        let mut add = |s: &Symbol| {
            if !out.contains(s) {
                out.push(s.clone());
            }
        };
        match self {
            Expr::Symbol(s) => add(s),
            Expr::Integral {
                integrand,
                variable,
                lower,
                upper,
            } => {
                // The variable of integration is bound: not a free symbol of the result.
                let mut inner = Vec::new();
                integrand.collect_symbols(&mut inner);
                for s in inner.iter().filter(|s| *s != variable) {
                    add(s);
                }
                lower.collect_symbols(out);
                upper.collect_symbols(out);
            }
            Expr::Sum(v) | Expr::Product(v) | Expr::Apply(_, v) => {
                for e in v {
                    e.collect_symbols(out);
                }
            }
            Expr::Neg(e) | Expr::Sqrt(e) | Expr::Order(e) | Expr::Abs(e) => e.collect_symbols(out),
            Expr::Call(f, args) => {
                add(f);
                for a in args {
                    a.collect_symbols(out);
                }
            }
            Expr::Derivative(e, v) => {
                e.collect_symbols(out);
                if !out.contains(v) {
                    out.push(v.clone());
                }
            }
            Expr::Series(e, k) => {
                let mut inner = Vec::new();
                e.collect_symbols(&mut inner);
                for s in inner.into_iter().filter(|s| s != k) {
                    if !out.contains(&s) {
                        out.push(s);
                    }
                }
            }
            Expr::Quotient(a, b) | Expr::Power(a, b) => {
                a.collect_symbols(out);
                b.collect_symbols(out);
            }
            Expr::Integer(_)
            | Expr::Rational(_)
            | Expr::Decimal(_)
            | Expr::Pi
            | Expr::Infinity
            | Expr::EulerGamma => {}
        }
    }

    /// Plain text (Unicode), e.g. `3(3 − 5x²)/(5(1 + x²)⁵)`.
    pub fn to_text(&self) -> String {
        text::render(self)
    }
    /// LaTeX (math mode), e.g. `\frac{3\pi}{8}`.
    pub fn to_latex(&self) -> String {
        latex::render(self)
    }
    /// SymPy syntax that plain `sympy.sympify` parses, e.g. `3*pi/8`. The order term of a
    /// truncated series is left out: SymPy's `O` is an order at 0, which would be wrong for
    /// the large-parameter laws ($O(\zeta^{-6})$ as $\zeta \to \infty$), so the export holds
    /// the terms given and the text says where the series stops.
    pub fn to_sympy(&self) -> String {
        sympy::render(&self.without_order())
    }
    /// The expression with the order terms of a sum dropped.
    pub fn without_order(&self) -> Expr {
        match self {
            Expr::Sum(terms) => Expr::sum(
                terms
                    .iter()
                    .filter(|t| !matches!(t, Expr::Order(_)))
                    .cloned(),
            ),
            e => e.clone(),
        }
    }
}

impl From<&Rational> for Expr {
    fn from(q: &Rational) -> Expr {
        Expr::rational(q)
    }
}
impl From<&Integer> for Expr {
    fn from(n: &Integer) -> Expr {
        Expr::integer(n)
    }
}
impl From<i64> for Expr {
    fn from(n: i64) -> Expr {
        Expr::int(n)
    }
}
impl From<Symbol> for Expr {
    fn from(s: Symbol) -> Expr {
        Expr::Symbol(s)
    }
}

// a + b = Σ(a, b)
impl std::ops::Add for Expr {
    type Output = Expr;
    fn add(self, rhs: Expr) -> Expr {
        Expr::sum([self, rhs])
    }
}
// a − b = a + (−b)
impl std::ops::Sub for Expr {
    type Output = Expr;
    fn sub(self, rhs: Expr) -> Expr {
        Expr::sum([self, rhs.negate()])
    }
}
// a · b = Π(a, b)
impl std::ops::Mul for Expr {
    type Output = Expr;
    fn mul(self, rhs: Expr) -> Expr {
        Expr::product([self, rhs])
    }
}
// a / b
impl std::ops::Div for Expr {
    type Output = Expr;
    fn div(self, rhs: Expr) -> Expr {
        Expr::quotient(self, rhs)
    }
}
// −a
impl std::ops::Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        self.negate()
    }
}

/// The sign in front of term `i` of a sum (`unicode`: the true minus `−` people read, else
/// the ASCII `-` of LaTeX and SymPy): nothing or a minus before the first term, a spaced
/// plus or minus before the others.
pub(crate) fn term_sign(i: usize, negative: bool, unicode: bool) -> &'static str {
    match (i, negative, unicode) {
        (0, false, _) => "",
        (0, true, false) => "-",
        (0, true, true) => "−",
        (_, false, _) => " + ",
        (_, true, false) => " - ",
        (_, true, true) => " − ",
    }
}

/// `a, b, c`: a function's arguments, each written by the format's `write`.
pub(crate) fn write_list(items: &[Expr], o: &mut String, write: fn(&Expr, &mut String)) {
    for (i, a) in items.iter().enumerate() {
        if i > 0 {
            o.push_str(", ");
        }
        write(a, o);
    }
}

/// How tightly a form binds, for parenthesisation: a sum binds loosest, an atom tightest.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Precedence {
    Sum,
    Product,
    Power,
    Atom,
}

impl Expr {
    /// The precedence of the expression's outermost form, as every renderer sees it: a
    /// negative number and a rational read as a product (`−3`, `3/8`), a product with a
    /// denominator as a quotient.
    pub(crate) fn precedence(&self) -> Precedence {
        match self {
            Expr::Sum(_) | Expr::Series(..) => Precedence::Sum,
            Expr::Product(_) | Expr::Neg(_) | Expr::Quotient(..) | Expr::Rational(_) => {
                Precedence::Product
            }
            Expr::Integer(n) if n.is_negative() => Precedence::Product,
            Expr::Decimal(v) if *v < 0.0 || v.to_string().contains('e') => Precedence::Product,
            Expr::Power(..) => Precedence::Power,
            _ => Precedence::Atom,
        }
    }

    /// The expression as a sign and a magnitude: `−a` is `(true, a)`.
    pub(crate) fn split_sign(&self) -> (bool, Expr) {
        match self {
            Expr::Neg(inner) => (true, (**inner).clone()),
            Expr::Integer(n) if n.is_negative() => (true, Expr::Integer(-n.clone())),
            Expr::Rational(q) if q.is_negative() => (true, Expr::Rational(-q.clone())),
            Expr::Decimal(v) if *v < 0.0 => (true, Expr::Decimal(-v)),
            Expr::Product(f) => match f.first() {
                Some(Expr::Integer(n)) if n.is_negative() => {
                    let mut f = f.clone();
                    f[0] = Expr::Integer(-n.clone());
                    (true, Expr::Product(f))
                }
                Some(Expr::Rational(q)) if q.is_negative() => {
                    let mut f = f.clone();
                    f[0] = Expr::Rational(-q.clone());
                    (true, Expr::Product(f))
                }
                _ => (false, self.clone()),
            },
            Expr::Quotient(a, b) => {
                let (s, a) = a.split_sign();
                (s, Expr::Quotient(Box::new(a), b.clone()))
            }
            e => (false, e.clone()),
        }
    }

    /// A product (or a single factor) as its numerator and denominator factors: the
    /// rational coefficient's parts, and the factors with negative numerical exponents
    /// moved below the bar with the exponent negated. `None` when nothing goes below.
    pub(crate) fn as_fraction(&self) -> Option<(Vec<Expr>, Vec<Expr>)> {
        let factors: Vec<Expr> = match self {
            Expr::Product(f) => f.clone(),
            Expr::Rational(_) => vec![self.clone()],
            Expr::Power(..) | Expr::Quotient(..) => vec![self.clone()],
            _ => return None,
        };
        let mut up = Vec::new();
        let mut down = Vec::new();
        for f in factors {
            match &f {
                Expr::Rational(q) => {
                    if !q.numer().is_one() {
                        up.push(Expr::Integer(q.numer().clone()));
                    }
                    down.push(Expr::Integer(q.denom().clone()));
                }
                Expr::Power(b, e) => match e.as_rational() {
                    Some(q) if q.is_negative() => {
                        down.push(Expr::pow((**b).clone(), Expr::rational(&-q)));
                    }
                    _ => up.push(f.clone()),
                },
                // A quotient's parts join the bar's sides factor by factor: 3π/(2n), not
                // (3π)/(2n).
                Expr::Quotient(a, b) => {
                    for (part, side) in [(&**a, &mut up), (&**b, &mut down)] {
                        match part {
                            Expr::Product(f) => side.extend(f.iter().cloned()),
                            e => side.push(e.clone()),
                        }
                    }
                }
                _ => up.push(f.clone()),
            }
        }
        (!down.is_empty()).then_some((up, down))
    }
}

#[cfg(test)]
mod tests;
