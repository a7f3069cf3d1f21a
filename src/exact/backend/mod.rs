//! The one place where the bignum library is named.
//!
//! Each backend provides the same small set of primitives on [`Big`], the signed integer
//! type the exact scalars wrap. Everything above this module is backend-agnostic, so the
//! default build (pure Rust: num-bigint) and `--features gmp` (GMP through rug) run the
//! same algorithms and must produce identical exact results.

#[cfg(not(feature = "gmp"))]
mod num;
#[cfg(not(feature = "gmp"))]
pub(crate) use self::num::*;

#[cfg(feature = "gmp")]
mod gmp;
#[cfg(feature = "gmp")]
pub(crate) use self::gmp::*;
