//! Linear responses of a soft solid to the film pressure: $h = h_0 + \eta\,K[p]$.
//!
//! A response is one axis of a scene (the other is the [`crate::contact::Contact`]). Each
//! material model is one type and offers what it has, in three forms, one per engine:
//!
//! - its Fourier symbol: every model is translation invariant and gives the even part of
//!   $\hat K(k)$ ([`Response::symbol`]), from which the first-order lift is one wavenumber
//!   integral ([`Response::first_order_lift`]);
//! - its exact action on a contact's function class, $K[f] = \pi^a A[f]$ with $A$ rational
//!   ([`ClassResponse`]) — Winkler and the thin incompressible limit on every class, the
//!   half-space (soft slider) on the cylinder's $E(t) + x\,O(t)$ — which the one exact recursion
//!   ([`crate::perturb::recursion`]) runs on, and [`exact_first_order`] takes $C_1$, $p_1$ and
//!   $L_1$ from;
//! - its action on the grid engine's samples ([`GridResponse`], on
//!   [`crate::numeric::grid_series::SpectralGrid`]) for
//!   the orders and contacts where no exact class action exists.
//!
//! ## The first-order lift of any linear response
//! Integrated once, the Reynolds equation is $h^3p' = C - 6h$. At order $\eta^0$,
//! $p_0 = 2x/(1+x^2)^2$ and $C_0 = 8$; at order $\eta$, with $h_0 = 1 + x^2$ and $h_1 = K[p_0]$,
//! $$ h_0^3 p_1' = C_1 - 6h_1 - 3h_0^2 h_1 p_0' . $$
//! Integrating by parts, $L_1 = \int p_1\,dx = -\int x p_1'\,dx$; the $C_1$ term is odd and
//! drops, so
//! $$ L_1 = \int W(x)\,h_1(x)\,dx,\qquad W = x\,\frac{6 + 3h_0^2p_0'}{h_0^3} = \frac{12x(1-x^2)}{(1+x^2)^4}, $$
//! a weight fixed by $h_0$ alone. With $\hat f(k) = \int f e^{-ikx}dx$,
//! $\hat p_0 = -i\pi k e^{-|k|}$ and $\hat W = -\frac{i\pi}{2}k^3 e^{-|k|}$ (from
//! $W = 24x/h_0^4 - 12x/h_0^3$ and the transforms of $h_0^{-n}$), so Parseval gives
//! $$ L_1 = \frac{1}{2\pi}\int \overline{\hat W}\,\hat K\,\hat p_0\,dk = \frac{\pi}{2}\int_0^\infty k^4 e^{-2k}\,\hat K(k)\,dk . $$
//! Only the even part of $\hat K$ contributes (the odd part of a causal kernel such as the
//! poroelastic one integrates out). Checks: $\hat K = 1$ gives $\frac\pi2\cdot\frac34 = 3\pi/8$
//! (thin layer), $\hat K = 2\pi/|k|$ gives $\frac\pi2\cdot 2\pi\cdot\frac38 = 3\pi^2/8$ (slider).

pub mod bonded_layer;
pub mod first_order;
pub mod half_space;
pub mod incompressible;
pub mod poroelastic;
pub mod thin_incompressible;
pub mod viscoelastic;
pub mod winkler;

pub use bonded_layer::BondedLayer;
pub use first_order::{exact_first_order, ClassResponse, ExactFirstOrder};
pub use half_space::HalfSpace;
pub use incompressible::IncompressibleLayer;
pub use poroelastic::PoroelasticLayer;
pub use thin_incompressible::ThinIncompressible;
pub use viscoelastic::ViscoelasticLayer;
pub use winkler::Winkler;

use crate::numeric::grid_series::SpectralGrid;
use crate::value::Estimate;

/// A translation-invariant linear response $h_1 = K[p]$, through its Fourier symbol.
pub trait Response {
    /// Short name for methods and messages.
    fn name(&self) -> String;
    /// The even part of the symbol, $\tfrac12[\hat K(k) + \hat K(-k)]$, for $k > 0$.
    fn symbol(&self, k: f64) -> f64;
    /// Wavenumbers at which the symbol changes character (quadrature panels start there).
    fn scales(&self) -> Vec<f64> {
        Vec::new()
    }
    /// An upper bound of $|\hat K(k)|$ for $k \ge$ `k` (bounds the truncated tail).
    fn symbol_bound_beyond(&self, k: f64) -> f64;
    /// An upper bound of $\int_{K_{\max}}^\infty k^4e^{-2k}|\hat K(k)|\,dk$, the truncated tail; by
    /// default from [`Response::symbol_bound_beyond`]. A response whose symbol is small
    /// (a thin layer's $\hat K \propto \zeta^3$) bounds it more tightly, so that the error bound
    /// stays relative.
    fn tail_bound(&self) -> f64 {
        use crate::numeric::wavenumber::{moment4_tail, K_MAX};
        self.symbol_bound_beyond(K_MAX) * moment4_tail(K_MAX)
    }

    /// $L_1 = \frac{\pi}{2}\int_0^\infty k^4 e^{-2k}\hat K(k)\,dk$, with an error estimate (kind
    /// [`crate::value::ErrorKind::Estimate`]: the tail is proved, the quadrature rule difference
    /// is not).
    fn first_order_lift(&self) -> Estimate {
        crate::numeric::wavenumber::first_order_lift(
            &|k| self.symbol(k),
            &self.scales(),
            self.tail_bound(),
            &self.name(),
        )
    }
}

/// A response that acts on the samples of the grid engine ([`crate::numeric::grid_series`]),
/// for the orders beyond an exact class: the third form of a response, beside its symbol
/// ([`Response`]) and its exact class action ([`ClassResponse`]).
pub trait GridResponse {
    /// $K[p]$ at the nodes from $p$ and $p'$ there ($p'$ is computed pointwise by the engine, to
    /// full relative precision where $p$ is small; an action may use either).
    fn act_on_grid(&self, grid: &SpectralGrid, pressure: &[f64], slope: &[f64]) -> Vec<f64>;
}

/// The weight of the first-order lift, $W(x) = 12x(1-x^2)/(1+x^2)^4$: $L_1 = \int W\,K[p_0]\,dx$.
pub fn lift_weight(x: f64) -> f64 {
    let t = 1.0 / (1.0 + x * x);
    12.0 * x * (1.0 - x * x) * t.powi(4)
}

/// The rigid-gap pressure $p_0 = 2x/(1+x^2)^2$.
pub fn rigid_pressure(x: f64) -> f64 {
    let t = 1.0 / (1.0 + x * x);
    2.0 * x * t * t
}

/// Where a response's parameters are out of their domain: the value and the range declared
/// on the type ([`crate::domain`]).
pub type ParameterError = crate::domain::DomainError;
