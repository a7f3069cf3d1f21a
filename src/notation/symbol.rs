//! The named quantities a formula may hold, each with one spelling per format and a meaning.
//!
//! SymPy names are chosen so that plain `sympy.sympify` reads each as a plain symbol: never a
//! Python keyword (`lambda` → `lamda`), never a SymPy function (`zeta` → `zeta_`, `gamma` →
//! `gamma_`, `beta` → `beta_`), never an intermediate name left free. Every JSON document
//! carries the table of the symbols it uses ([`Symbol::meaning`]).

use std::borrow::Cow;

/// A named quantity: how it is written in text, LaTeX and SymPy, and what it means.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Symbol {
    text: Cow<'static, str>,
    latex: Cow<'static, str>,
    sympy: Cow<'static, str>,
    meaning: Cow<'static, str>,
}

impl Symbol {
    /// A symbol known at compile time.
    pub const fn fixed(
        text: &'static str,
        latex: &'static str,
        sympy: &'static str,
        meaning: &'static str,
    ) -> Symbol {
        Symbol {
            text: Cow::Borrowed(text),
            latex: Cow::Borrowed(latex),
            sympy: Cow::Borrowed(sympy),
            meaning: Cow::Borrowed(meaning),
        }
    }
    /// A symbol built at run time (e.g. a subscripted coefficient).
    ///
    /// # Panics
    /// If the SymPy name is not an identifier that `sympify` reads as a plain symbol (a
    /// caller's bug: the names are the program's, never the user's).
    pub fn new(
        text: impl Into<Cow<'static, str>>,
        latex: impl Into<Cow<'static, str>>,
        sympy: impl Into<Cow<'static, str>>,
        meaning: impl Into<Cow<'static, str>>,
    ) -> Symbol {
        let s = Symbol {
            text: text.into(),
            latex: latex.into(),
            sympy: sympy.into(),
            meaning: meaning.into(),
        };
        assert!(
            is_safe_name(&s.sympy),
            "{:?} is not a safe SymPy name",
            s.sympy
        );
        s
    }
    /// The left-hand side of a statement (`L(η)`, `x₀`): a name for display, never part of an
    /// `exact` string, so it needs no SymPy spelling of its own.
    pub fn lhs(text: &'static str, latex: &'static str) -> crate::notation::Expr {
        crate::notation::Expr::Symbol(Symbol::fixed(text, latex, "lhs", "left-hand side"))
    }
    pub fn text(&self) -> &str {
        &self.text
    }
    pub fn latex(&self) -> &str {
        &self.latex
    }
    pub fn sympy(&self) -> &str {
        &self.sympy
    }
    pub fn meaning(&self) -> &str {
        &self.meaning
    }

    /// The position $x$ along the wall, scaled by the contact length.
    pub const X: Symbol = Symbol::fixed(
        "x",
        "x",
        "x",
        "position along the wall, in units of the contact length",
    );
    /// The position across the motion (the sphere's second coordinate).
    pub const ACROSS: Symbol = Symbol::fixed(
        "y",
        "y",
        "y",
        "position across the motion, in units of the contact length",
    );
    /// The distance from the sphere's axis.
    pub const RADIAL: Symbol = Symbol::fixed(
        "r",
        "r",
        "r",
        "distance from the axis, r^2 = x^2 + y^2, in units of the contact length",
    );
    /// $t = 1/(1 + x^2)$, the variable of the class functions.
    pub const T: Symbol = Symbol::fixed("t", "t", "t", "t = 1/(1 + x^2)");
    /// The softness.
    pub const ETA: Symbol = Symbol::fixed(
        "η",
        "\\eta",
        "eta",
        "softness (dimensionless compliance of the solid)",
    );
    /// The exponent of the degenerate gap $1 + x^{2n}$.
    pub const N: Symbol = Symbol::fixed(
        "n",
        "n",
        "n",
        "exponent of the degenerate gap h0 = 1 + x^(2n)",
    );
    /// The journal's eccentricity.
    pub const EPSILON: Symbol = Symbol::fixed(
        "ε",
        "\\varepsilon",
        "epsilon",
        "eccentricity of the journal (1 = contact)",
    );
    /// The journal's angle.
    pub const THETA: Symbol = Symbol::fixed("θ", "\\theta", "theta", "angle around the journal");
    /// The incompressible layer's thickness ratio.
    pub const ZETA: Symbol = Symbol::fixed(
        "ζ",
        "\\zeta",
        "zeta_",
        "layer thickness over contact length, zeta = H_l/l",
    );
    /// The poroelastic layer's time-scale ratio.
    pub const GAMMA: Symbol = Symbol::fixed(
        "γ",
        "\\gamma",
        "gamma_",
        "poroelastic time-scale ratio gamma",
    );
    /// The poroelastic layer's fluid fraction parameter.
    pub const ALPHA: Symbol = Symbol::fixed(
        "α",
        "\\alpha",
        "alpha",
        "poroelastic parameter alpha (fraction of the load carried by the fluid)",
    );
    /// The poroelastic closed form's variable.
    pub const BETA: Symbol = Symbol::fixed(
        "β",
        "\\beta",
        "beta_",
        "beta = 1/gamma, the variable of the poroelastic closed form",
    );
    /// The soft slider's modulus ratio.
    pub const Y: Symbol = Symbol::fixed("Y", "Y", "Y", "modulus ratio of the soft slider");
    /// The Deborah number of the Kelvin–Voigt layer.
    pub const DE: Symbol = Symbol::fixed(
        "De",
        "\\mathrm{De}",
        "De",
        "Deborah number of the Kelvin-Voigt layer",
    );
    /// A variable of integration.
    pub const S: Symbol = Symbol::fixed("s", "s", "s", "variable of integration");
    /// The wavenumber of a Fourier symbol.
    pub const K: Symbol = Symbol::fixed("k", "k", "k", "wavenumber");

    /// The fluid's viscosity.
    pub const VISCOSITY: Symbol =
        Symbol::fixed("μ", "\\mu", "mu", "dynamic viscosity of the fluid (Pa s)");
    /// The sliding speed.
    pub const SPEED: Symbol = Symbol::fixed("V", "V", "V", "sliding speed (m/s)");
    /// The layer's thickness.
    pub const LAYER_THICKNESS: Symbol =
        Symbol::fixed("H_l", "H_l", "H_l", "thickness of the soft layer (m)");
    /// The body's radius.
    pub const RADIUS: Symbol = Symbol::fixed("R", "R", "R", "radius of the body (m)");
    /// The undeformed gap at the contact.
    pub const GAP: Symbol = Symbol::fixed(
        "h₀",
        "h_0",
        "h_0",
        "undeformed gap at the point of closest approach (m)",
    );
    /// The layer's shear modulus.
    pub const SHEAR_MODULUS: Symbol =
        Symbol::fixed("G", "G", "G", "shear modulus of the layer (Pa)");
    /// The layer's Poisson ratio.
    pub const POISSON_RATIO: Symbol =
        Symbol::fixed("ν", "\\nu", "nu", "Poisson ratio of the layer");
    /// The layer's first Lamé parameter.
    pub const LAME: Symbol = Symbol::fixed(
        "λ",
        "\\lambda",
        "lamda",
        "first Lame parameter of the layer (Pa)",
    );
    /// The journal's angular velocity.
    pub const ANGULAR_VELOCITY: Symbol = Symbol::fixed(
        "ω",
        "\\omega",
        "omega",
        "angular velocity of the journal (rad/s)",
    );
}

/// Names `sympify` would read as something other than a plain symbol: Python keywords and
/// the SymPy functions and constants a physicist's name collides with.
const RESERVED: &[&str] = &[
    "lambda",
    "and",
    "or",
    "not",
    "in",
    "is",
    "if",
    "else",
    "for",
    "def",
    "class",
    "return",
    "import",
    "from",
    "as",
    "with",
    "pass",
    "None",
    "True",
    "False",
    "zeta",
    "gamma",
    "beta",
    "pi",
    "E",
    "I",
    "S",
    "N",
    "O",
    "Q",
    "exp",
    "log",
    "sin",
    "cos",
    "tan",
    "csc",
    "sec",
    "cot",
    "sqrt",
    "Si",
    "Ci",
    "Integral",
    "Rational",
    "Symbol",
    "Function",
    "erf",
    "re",
    "im",
    "sign",
    "Abs",
    "factorial",
    "binomial",
    "li",
    "Li",
    "Ei",
    "Chi",
    "Shi",
    "DiracDelta",
    "Heaviside",
    "polygamma",
    "digamma",
    "loggamma",
    "lowergamma",
    "uppergamma",
    "besselj",
    "hyper",
    "EulerGamma",
    "oo",
    "nan",
    "zoo",
    "C",
    "var",
    "symbols",
    "test",
];

/// Whether `sympify` reads `name` as a plain symbol.
pub fn is_safe_name(name: &str) -> bool {
    let mut chars = name.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !RESERVED.contains(&name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fixed_symbols_have_safe_sympy_names() {
        for s in [
            Symbol::X,
            Symbol::ACROSS,
            Symbol::RADIAL,
            Symbol::T,
            Symbol::ETA,
            Symbol::N,
            Symbol::EPSILON,
            Symbol::THETA,
            Symbol::ZETA,
            Symbol::GAMMA,
            Symbol::ALPHA,
            Symbol::BETA,
            Symbol::Y,
            Symbol::DE,
            Symbol::K,
            Symbol::S,
            Symbol::VISCOSITY,
            Symbol::SPEED,
            Symbol::LAYER_THICKNESS,
            Symbol::RADIUS,
            Symbol::GAP,
            Symbol::SHEAR_MODULUS,
            Symbol::LAME,
            Symbol::POISSON_RATIO,
            Symbol::ANGULAR_VELOCITY,
        ] {
            assert!(is_safe_name(s.sympy()), "{}", s.sympy());
        }
        // The names that broke SymPy once: a keyword and three SymPy functions.
        for bad in ["lambda", "zeta", "gamma", "beta"] {
            assert!(!is_safe_name(bad));
        }
    }
}
