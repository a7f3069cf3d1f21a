//! # asym
//!
//! Exact small-softness asymptotics of soft lubrication (Skotheim & Mahadevan 2005), with
//! error-bounded numerics where no closed form exists.
//!
//! A body slides past a soft solid through a viscous fluid; the steady Reynolds equation,
//! integrated once, is $h^3 p' = C - 6h$ with the gap $h = h_0(x) + \eta\,H[p](x)$. The crate
//! expands it order by order in the softness $\eta$ and carries every coefficient exactly.
//!
//! - [`exact`]: integers and rationals (num-bigint, or GMP with feature `gmp`), polynomials,
//!   and [`exact::GapFunction`], the class $E(t) + x\,O(t)$, $t = 1/(1+x^2)$, in which every
//!   thin-layer pressure term lives, with its calculus and exact integrals ($\mathbb{Q}\pi$).
//! - [`perturb`]: the order-by-order engines ([`perturb::ThinLayerSeries`], the multimodular
//!   [`perturb::ThinLayerLift`], degenerate contacts, the journal bearing).
//! - [`response`]: material responses $H[p]$ (Winkler, half-space, incompressible and
//!   poroelastic layers) and their first-order lifts.
//! - [`numeric`]: the full nonlinear solver (spectral on a mapped line), Padé and Domb–Sykes
//!   resummation, Taylor coefficients by Cauchy integrals at complex $\eta$, quadrature.
//! - [`scene`]: a scene's results, with its dimensional form, as an [`export::Report`].
//! - [`export`]: text, markdown, LaTeX and JSON, all rendered from one report.
//! - [`domain`]: each parameter's admissible range, declared once on its type, read by the
//!   library's checks and by the command line's parsing and `--help`.
//! - [`forces`]: the drag, the torque about the body's axis and the torque-free spin, from three
//!   moments of the solution, at any spin $\omega = \Omega R/V$.
//! - [`value`]: the one result type: an [`value::Estimate`] (value, error, proved bound or
//!   estimate, method) and a [`value::Check`] against a published claim.
//!
//! The `asym` command line is the binary's own module tree (`src/main.rs`, `src/cli/`), as in
//! ripgrep: the library's API has typed errors and no clap, indicatif or anyhow types, and
//! reports progress through callbacks.
//!
//! ```
//! use asym::perturb::ThinLayerSeries;
//! use asym::exact::Rational;
//! let s = ThinLayerSeries::derive(3, |_, _| {}).unwrap();
//! assert_eq!(s.lift_over_pi[1], Rational::ratio(3, 8)); // L = 3π/8 η + …
//! ```

pub mod contact;
pub mod domain;
pub mod exact;
pub mod export;
pub mod forces;
pub mod notation;
pub mod numeric;
pub mod parallel;
pub mod perturb;
pub mod physical;
pub mod response;
pub mod scene;
pub mod study;
pub mod value;
