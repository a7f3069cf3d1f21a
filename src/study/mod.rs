//! Studies: computations whose results the scenes and commands present.
//!
//! - [`solve`], [`sweep`]: the full nonlinear solution at one softness or over a range, with
//!   its refinement study and maximum (`asym solve`, `asym sweep`);
//! - [`tradeoff`]: resummation of the exact series and the measured cost of each way to get
//!   the lift (`asym resum`, `asym tradeoff`);
//! - [`soft_slider`], [`slider_maximum`]: the soft slider's $L_3(Y)$, and its maximum lift
//!   with its error estimate;
//! - [`journal`]: the journal bearing's asymptotes, local exponents and the roots and fits
//!   the paper's claims are compared with;
//! - [`dimensional`]: exact monomials of physical symbols (Table 1 of the paper).

pub mod dimensional;
pub mod journal;
pub mod reproduce;
pub mod slider_maximum;
pub mod soft_slider;
pub mod solve;
pub mod sweep;
pub mod tradeoff;
