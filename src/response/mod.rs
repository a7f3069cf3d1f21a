//! Linear responses of a soft solid to the film pressure: $h = 1 + x^2 + \eta\,K[p]$.
//!
//! Each material model is one type; a scene asks of it only what it needs:
//!
//! - every model is translation invariant and gives the even part of its Fourier symbol,
//!   $\hat K(k)$ ([`Response`]), from which the first-order lift is one wavenumber integral;
//! - the models whose first-order gap $K[p_0]$ stays in the exact class $E(t) + x\,O(t)$,
//!   $t = 1/(1+x^2)$ — Winkler, the half-space (soft slider) and the thin incompressible
//!   limit — also give it exactly ([`ClassResponse`]), and [`exact_first_order`] derives
//!   $C_1$, $p_1$ and $L_1$ exactly from it.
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

pub mod first_order;
pub mod half_space;
pub mod incompressible;
pub mod poroelastic;
pub mod thin_incompressible;
pub mod winkler;

pub use first_order::{exact_first_order, ClassResponse, ExactFirstOrder};
pub use half_space::HalfSpace;
pub use incompressible::IncompressibleLayer;
pub use poroelastic::PoroelasticLayer;
pub use thin_incompressible::ThinIncompressible;
pub use winkler::Winkler;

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

    /// $L_1 = \frac{\pi}{2}\int_0^\infty k^4 e^{-2k}\hat K(k)\,dk$, with an error bound.
    fn first_order_lift(&self) -> Estimate {
        crate::numeric::wavenumber::first_order_lift(
            &|k| self.symbol(k),
            &self.scales(),
            self.tail_bound(),
            &self.name(),
        )
    }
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

/// Where a response's parameters are out of their domain.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParameterError {
    #[error("{name} = {} is out of range: {name} accepts {range}", crate::export::number(*.value))]
    OutOfRange {
        name: &'static str,
        value: f64,
        range: &'static str,
    },
}

pub(crate) fn check(
    name: &'static str,
    value: f64,
    ok: bool,
    range: &'static str,
) -> Result<(), ParameterError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(ParameterError::OutOfRange { name, value, range })
    }
}
