//! The model equations the scenes share, as formulas of the one notation: the Reynolds
//! equation, its first integral, the far field and the gap. A scene states its model from
//! these and its own response, so its text and LaTeX cannot drift apart.

use crate::export::{model_line, Statement};
use crate::notation::{Expr, Symbol};

pub const P: Symbol = Symbol::fixed(
    "p",
    "p",
    "p",
    "pressure, in units of the lubrication pressure scale",
);
pub const H: Symbol = Symbol::fixed("h", "h", "h", "gap, in units of h0");
pub const C: Symbol = Symbol::fixed("C", "C", "C_flux", "flux constant of h^3 p' = C - 6h");
const FAR: Symbol = Symbol::fixed("±∞", "\\pm\\infty", "oo", "both ends of the line");
pub const X_PRIME: Symbol = Symbol::fixed("x′", "x'", "x_", "variable of integration");
pub const K_INDEX: Symbol = Symbol::fixed("k", "k", "k", "order of the expansion");

pub fn sym(s: Symbol) -> Expr {
    Expr::symbol(s)
}

/// $\frac{d}{dx}\left(6h + h^3 \frac{dp}{dx}\right) = 0$.
pub fn reynolds() -> Statement {
    let flux = Expr::int(6) * sym(H) + Expr::powi(sym(H), 3) * Expr::derivative(sym(P), Symbol::X);
    Statement::new(Expr::derivative(flux, Symbol::X), Expr::zero())
}

/// $h^3 p' = C - 6h$, the Reynolds equation integrated once.
pub fn integrated() -> Statement {
    Statement::new(
        Expr::powi(sym(H), 3) * Expr::derivative(sym(P), Symbol::X),
        sym(C) - Expr::int(6) * sym(H),
    )
}

/// $p(\pm\infty) = 0$.
pub fn far_field() -> Statement {
    Statement::new(Expr::named(P, [sym(FAR)]), Expr::zero())
}

/// $h = h_0(x) + \eta\,H$: the rigid gap plus the softness times the deformation.
pub fn gap(rigid: Expr, deformation: Expr) -> Statement {
    Statement::new(sym(H), rigid + sym(Symbol::ETA) * deformation)
}

/// $1 + x^{2n}$ for a given exponent (the parabola at $n = 1$).
pub fn rigid_gap(n: Expr) -> Expr {
    Expr::one() + Expr::pow(sym(Symbol::X), Expr::int(2) * n)
}

/// $X = \sum_k \eta^k X_k$.
pub fn expansion(name: Symbol, term: Symbol) -> Statement {
    Statement::new(
        sym(name),
        Expr::series(
            Expr::powi_symbol(sym(Symbol::ETA), K_INDEX) * sym(term),
            K_INDEX,
        ),
    )
}

/// The thin compressible layer's model: $h = h_0 + \eta p$, Reynolds, the far field.
pub fn winkler(rigid: Expr) -> Vec<(String, String)> {
    vec![model_line(&[integrated(), gap(rigid, sym(P)), far_field()])]
}

/// $\hat p(k)$, the pressure's Fourier transform, in a layer's symbol.
pub const P_HAT: Symbol = Symbol::fixed(
    "p̂(k)",
    "\\hat p(k)",
    "p_hat",
    "the pressure's Fourier transform",
);

/// A bonded layer's model: the gap with its kernel $K[p]$ and the kernel's symbol
/// $\widehat{K[p]} = $ `symbol` (extra statements after it, e.g. $\kappa = 3 - 4\nu$), then
/// Reynolds, the far field, $\zeta = H_l/\sqrt{2h_0R}$ and the layer's softness `eta`.
pub fn layer(
    kernel: Symbol,
    kernel_hat: Symbol,
    symbol: Expr,
    extra: Vec<Statement>,
    eta: Expr,
) -> Vec<(String, String)> {
    let n = sym;
    let mut first = vec![
        gap(rigid_gap(Expr::one()), sym(kernel)),
        Statement::new(sym(kernel_hat), symbol),
    ];
    first.extend(extra);
    vec![
        model_line(&first),
        model_line(&[
            reynolds(),
            far_field(),
            Statement::new(
                sym(Symbol::ZETA),
                n(Symbol::LAYER_THICKNESS)
                    * Expr::powi(
                        Expr::sqrt(Expr::product([
                            Expr::int(2),
                            n(Symbol::GAP),
                            n(Symbol::RADIUS),
                        ])),
                        -1,
                    ),
            ),
            Statement::new(sym(Symbol::ETA), eta),
        ]),
    ]
}
