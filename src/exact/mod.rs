//! Exact arithmetic: integers and rationals (one type each, backend chosen at build time),
//! polynomials over $\mathbb{Q}$, and the function class of the thin-layer expansion.

mod backend;
pub mod class;
pub(crate) mod crt;
pub mod csc;
mod fmt;
pub mod gap_function;
pub mod integer;
mod kronecker;
pub(crate) mod modular;
mod ops;
pub mod pi_multiple;
pub mod poly;
pub mod ratfun;
pub mod rational;
pub mod reconstruct;
pub mod spectral;

pub use class::ClassFunction;
pub use gap_function::{ClassError, GapFunction, Parity};
pub use integer::Integer;
pub use pi_multiple::PiMultiple;
pub use poly::Poly;
pub use rational::Rational;

/// A string that is not an integer or a rational `n/d`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("not an exact number: {0:?}")]
pub struct ParseError(pub String);
