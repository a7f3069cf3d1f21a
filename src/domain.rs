//! Where each parameter may lie, declared once, as data on the type it belongs to.
//!
//! A [`Domain`] (real) or [`IntegerDomain`] is the one statement of a parameter's admissible
//! range: the library checks values against it ([`Domain::check`], a typed [`DomainError`]
//! naming the value and the range), and the command line parses flags and writes their
//! `--help` from it, so that the check, the message and the help cannot disagree.
//!
//! The declarations are gathered here, one `impl` block per type, so that every range of the
//! toolkit can be read in one place. A new parameter adds one associated constant here (e.g.
//! `impl ViscoelasticLayer { pub const DE: Domain = … }`), checks with `Self::DE.check(de)?`
//! in its constructor, and its flag is `Flag::new("--de", ViscoelasticLayer::DE)` in
//! `src/cli/` (parser: `.value_parser()` or `.sweep_parser()`, help: `.help(sweep)`).
//!
//! | type | parameter | range |
//! |---|---|---|
//! | [`HalfSpace::Y`] | cylinder-length parameter $Y$ | $Y > 0$ |
//! | [`IncompressibleLayer::ZETA`] | relative thickness $\zeta$ | $\zeta > 0$ |
//! | [`BondedLayer::ZETA`], [`BondedLayer::NU`] | relative thickness $\zeta$, Poisson ratio $\nu$ | $\zeta > 0$, $-1 < \nu \le 1/2$ |
//! | [`PoroelasticLayer::GAMMA`], [`PoroelasticLayer::ALPHA`] | time ratio $\gamma$, fluid fraction $\alpha$ | $\gamma \ge 0$, $0 \le \alpha < 1$ |
//! | [`ThinLayerLift::ORDERS`] | highest order $K$ (lift only, or every $p_k$) | $1..=150$ |
//! | [`DegenerateContact::N`] (= [`DegenerateFirstOrder::N`]) | exponent $n$ of $1 + x^{2n}$ (exact) | $1..=200$ |
//! | [`JournalContact::ECCENTRICITY`] | eccentricity of $1 + \varepsilon\cos\theta$ | $[0, 1)$ |
//! | [`RigidGap::EXPONENT`] | exponent $n$ of $1 + x^{2n}$ (solver) | $1..=12$ |
//! | [`RefinedParams::SOFTNESS`], [`RefinedParams::TOLERANCE`] | $\eta$, relative error of the lift | $[0, 10^4]$, $[10^{-13}, 10^{-2}]$ |
//! | [`Resummation::ORDERS`] | orders of the resummed series | $11..=150$ |
//! | [`ViscoelasticLayer::DE`] | Deborah number $\mathrm{De}$ | $[0, 10^{150}]$ |
//! | [`JournalBearing::EPS_X`], [`JournalBearing::EPS_Z`] | eccentricities | $[0, 1)$, $(-1, 1)$ |
//! | [`Rotation::OMEGA`] | spin over sliding $\omega = \Omega R/V$ | $[-10, 10]$ |
//! | [`crate::physical::input::SCHEMA`] | every key of a scene file (radius, speed, h₀, …) | each key's own range, declared with the key |

use crate::contact::{DegenerateContact, JournalContact};
use crate::forces::Rotation;
use crate::numeric::nonlinear::{smallest_max_nodes, RefinedParams, MAX_NODES};
use crate::numeric::RigidGap;
use crate::perturb::degenerate::{DegenerateFirstOrder, MAX_N};
use crate::perturb::journal::JournalBearing;
use crate::perturb::{ThinLayerLift, MAX_ORDER};
use crate::response::{
    BondedLayer, HalfSpace, IncompressibleLayer, PoroelasticLayer, ViscoelasticLayer,
};
use crate::study::tradeoff::{Resummation, MAX_RESUM_ORDER};

/// One end of a real parameter's domain.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bound {
    /// No end on this side (the parameter is still finite).
    None,
    /// The end itself is excluded (e.g. $\zeta > 0$).
    Open(f64),
    /// The end itself is allowed (e.g. $\gamma \ge 0$).
    Closed(f64),
}

/// Where a real parameter may lie: finite, and between its two ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Domain {
    /// The symbol, as in messages: `ζ`.
    pub symbol: &'static str,
    /// What the parameter is, with its definition: `relative layer thickness ζ = H_l/√(2h₀R)`.
    pub what: &'static str,
    pub lower: Bound,
    pub upper: Bound,
}

/// Where an integer parameter may lie: from `lower` to `upper`, both included.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct IntegerDomain {
    /// The symbol, as in messages: `n`.
    pub symbol: &'static str,
    /// What the parameter is.
    pub what: &'static str,
    pub lower: i64,
    pub upper: i64,
}

/// A value outside its parameter's declared domain.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{symbol} = {value} is out of range: {symbol} ({what}) accepts {accepted}")]
pub struct DomainError {
    pub symbol: &'static str,
    pub what: &'static str,
    /// The value refused, as it would be written (compactly: `1e-300`, never 300 digits).
    pub value: String,
    /// The accepted range in words, from the declaration ([`Domain::accepted`]).
    pub accepted: String,
}

impl ViscoelasticLayer {
    /// $L_1 \approx \pi/(8\mathrm{De}^2)$ stays a normal `f64` (above $2.2\cdot10^{-308}$) up to
    /// $\mathrm{De} \approx 1.3\cdot10^{153}$; beyond it would underflow.
    pub const DE: Domain = Domain::new(
        "De",
        "Deborah number De = τV/ℓ (relaxation time × speed / horizontal scale √(2Rh₀))",
        Bound::Closed(0.0),
        Bound::Closed(1e150),
    );
}

impl Rotation {
    /// Beyond $|\omega| = 10$ the sliding speed is no longer the natural scale: a spin-driven
    /// contact wants $\Omega R$ for its unit. (At order 150 the factor $(1+\omega)^{k+1}$ then
    /// stays below $10^{157}$, so the coefficients' values remain finite `f64`s.)
    pub const OMEGA: Domain = Domain::new(
        "ω",
        "spin over sliding ω = ΩR/V, positive in the rolling sense (ω = 1: rolling without slip)",
        Bound::Closed(-10.0),
        Bound::Closed(10.0),
    );
}

impl Domain {
    pub const fn new(symbol: &'static str, what: &'static str, lower: Bound, upper: Bound) -> Self {
        Domain {
            symbol,
            what,
            lower,
            upper,
        }
    }

    /// Whether `v` is finite and inside.
    pub fn contains(&self, v: f64) -> bool {
        let above = match self.lower {
            Bound::None => true,
            Bound::Open(l) => v > l,
            Bound::Closed(l) => v >= l,
        };
        let below = match self.upper {
            Bound::None => true,
            Bound::Open(u) => v < u,
            Bound::Closed(u) => v <= u,
        };
        v.is_finite() && above && below
    }

    /// `v` itself when it is inside, or the error naming it and the range.
    pub fn check(&self, v: f64) -> Result<f64, DomainError> {
        if self.contains(v) {
            Ok(v)
        } else {
            Err(DomainError {
                symbol: self.symbol,
                what: self.what,
                value: crate::export::number(v),
                accepted: self.accepted(),
            })
        }
    }

    /// The accepted range in words, e.g. `a number > 0` or `a number in [0, 1)`; the ends are
    /// written compactly (`1e-300`, never 300 digits).
    pub fn accepted(&self) -> String {
        use crate::export::number;
        match (self.lower, self.upper) {
            (Bound::None, Bound::None) => "a finite number".into(),
            (Bound::Open(l), Bound::None) => format!("a number > {}", number(l)),
            (Bound::Closed(l), Bound::None) => format!("a number ≥ {}", number(l)),
            (Bound::None, Bound::Open(u)) => format!("a number < {}", number(u)),
            (Bound::None, Bound::Closed(u)) => format!("a number ≤ {}", number(u)),
            (lower, upper) => {
                let l = match lower {
                    Bound::Open(v) => format!("({}", number(v)),
                    Bound::Closed(v) => format!("[{}", number(v)),
                    Bound::None => unreachable!("matched above"),
                };
                let u = match upper {
                    Bound::Open(v) => format!("{})", number(v)),
                    Bound::Closed(v) => format!("{}]", number(v)),
                    Bound::None => unreachable!("matched above"),
                };
                format!("a number in {l}, {u}")
            }
        }
    }
}

impl IntegerDomain {
    pub const fn new(symbol: &'static str, what: &'static str, lower: i64, upper: i64) -> Self {
        IntegerDomain {
            symbol,
            what,
            lower,
            upper,
        }
    }

    pub fn contains(&self, n: i64) -> bool {
        (self.lower..=self.upper).contains(&n)
    }

    /// `n` itself (of any integer type) when it is inside, or the error naming it and the
    /// range; a value beyond `i64` is outside every domain.
    pub fn check<T>(&self, n: T) -> Result<T, DomainError>
    where
        T: Copy + TryInto<i64> + std::fmt::Display,
    {
        match n.try_into() {
            Ok(v) if self.contains(v) => Ok(n),
            _ => Err(DomainError {
                symbol: self.symbol,
                what: self.what,
                value: n.to_string(),
                accepted: self.accepted(),
            }),
        }
    }

    /// The accepted values in words: `an integer from 1 to 150`.
    pub fn accepted(&self) -> String {
        format!("an integer from {} to {}", self.lower, self.upper)
    }
}

impl HalfSpace {
    /// The kernel $\log[Y/(x-x')^2]$ needs $Y > 0$.
    pub const Y: Domain = Domain::new(
        "Y",
        "cylinder-length parameter Y = 2l²(1 − y²)/(R h₀)",
        Bound::Open(0.0),
        Bound::None,
    );
}

impl IncompressibleLayer {
    pub const ZETA: Domain = Domain::new(
        "ζ",
        "relative layer thickness ζ = H_l/√(2h₀R)",
        Bound::Open(0.0),
        Bound::None,
    );
}

impl BondedLayer {
    pub const ZETA: Domain = IncompressibleLayer::ZETA;
    /// Stability of an isotropic solid: $-1 < \nu \le 1/2$ ($\nu = 1/2$ is incompressible).
    pub const NU: Domain = Domain::new(
        "ν",
        "Poisson ratio ν of the layer",
        Bound::Open(-1.0),
        Bound::Closed(0.5),
    );
}

impl PoroelasticLayer {
    pub const GAMMA: Domain =
        Domain::new("γ", "time ratio γ = τ/τ_p", Bound::Closed(0.0), Bound::None);
    /// At $\alpha = 1$ the layer is all fluid and carries no load.
    pub const ALPHA: Domain = Domain::new(
        "α",
        "fluid volume fraction α",
        Bound::Closed(0.0),
        Bound::Open(1.0),
    );
    /// $1 - \alpha$ as the user's exact decimal gives it (see
    /// [`PoroelasticLayer::from_fractions`]).
    pub const SOLID_FRACTION: Domain = Domain::new(
        "1 − α",
        "solid volume fraction 1 − α",
        Bound::Open(0.0),
        Bound::Closed(1.0),
    );
}

impl ThinLayerLift {
    /// The thin-layer expansion through $\eta^K$, the lift, load and torque coefficients
    /// alone or the whole series with every $p_k(x)$ ([`MAX_ORDER`]).
    pub const ORDERS: IntegerDomain = IntegerDomain::new(
        "K",
        "highest order of the thin-layer expansion",
        1,
        MAX_ORDER as i64,
    );
}

impl DegenerateContact {
    /// The exponent of $h_0 = 1 + x^{2n}$ for the exact engine ([`MAX_N`]: beyond it
    /// $\csc(3\pi/2n)$ and the class's $2n$ parts grow without physical interest).
    pub const N: IntegerDomain = IntegerDomain::new(
        "n",
        "exponent n of the rigid gap 1 + x^(2n)",
        1,
        MAX_N as i64,
    );
}

impl DegenerateFirstOrder {
    /// The exponent of the exact first order: that of its contact.
    pub const N: IntegerDomain = DegenerateContact::N;
}

impl JournalContact {
    /// The eccentricity of the gap $1 + \varepsilon\cos\theta$ (at $\varepsilon = 1$ it closes).
    pub const ECCENTRICITY: Domain = Domain::new(
        "ε",
        "eccentricity ε of the journal gap 1 + ε cos θ",
        Bound::Closed(0.0),
        Bound::Open(1.0),
    );
}

impl RigidGap {
    /// The exponent the nonlinear solver accepts ([`RigidGap::MAX_EXPONENT`]).
    pub const EXPONENT: IntegerDomain = IntegerDomain::new(
        "n",
        "exponent n of the rigid gap 1 + x^(2n)",
        1,
        RigidGap::MAX_EXPONENT as i64,
    );
}

impl RefinedParams {
    /// The softness of a full nonlinear solve.
    pub const SOFTNESS: Domain =
        Domain::new("η", "softness η", Bound::Closed(0.0), Bound::Closed(1e4));
    /// Below $10^{-13}$ the rounding floor $N\varepsilon$ of even the 129-node grid
    /// ($2.9\cdot10^{-14}$) and of the grids large softness needs leaves no room: such a
    /// tolerance could never be met.
    pub const TOLERANCE: Domain = Domain::new(
        "tolerance",
        "relative error of the lift",
        Bound::Closed(1e-13),
        Bound::Closed(1e-2),
    );
    /// The largest grid of the refinement study: from the finest grid of the shortest ladder
    /// that can give an error estimate and converge ([`smallest_max_nodes`]) to [`MAX_NODES`].
    pub fn max_nodes_domain(&self) -> IntegerDomain {
        IntegerDomain::new(
            "max_nodes",
            "largest grid of the refinement study",
            smallest_max_nodes(self) as i64,
            MAX_NODES as i64,
        )
    }
}

impl Resummation {
    /// Domb–Sykes needs eleven orders; the exact Padé table's cost sets the top
    /// ([`MAX_RESUM_ORDER`]).
    pub const ORDERS: IntegerDomain = IntegerDomain::new(
        "K",
        "orders of the exact lift series resummed",
        11,
        MAX_RESUM_ORDER as i64,
    );
}

impl JournalBearing {
    /// The gap $1 + \varepsilon_x\cos\theta$ closes at $\varepsilon_x = 1$; with
    /// $\varepsilon_z$, $\varepsilon_x^2 + \varepsilon_z^2 < 1$ is checked besides
    /// (exactly, by `scene::journal::open_gap`).
    pub const EPS_X: Domain = Domain::new(
        "εx",
        "horizontal eccentricity εx",
        Bound::Closed(0.0),
        Bound::Open(1.0),
    );
    /// The vertical eccentricity, of either sign.
    pub const EPS_Z: Domain = Domain::new(
        "εz",
        "vertical eccentricity εz",
        Bound::Open(-1.0),
        Bound::Open(1.0),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refusals_name_the_value_and_the_declared_range() {
        let e = IncompressibleLayer::ZETA.check(-0.5).unwrap_err();
        assert_eq!(e.value, "-0.5");
        assert_eq!(e.accepted, IncompressibleLayer::ZETA.accepted());
        let shown = e.to_string();
        assert!(
            shown.contains("ζ = -0.5") && shown.contains("a number > 0"),
            "{shown}"
        );
        let e = ThinLayerLift::ORDERS.check(151_usize).unwrap_err();
        assert!(e.to_string().contains("K = 151") && e.to_string().contains("from 1 to 150"));
        // Beyond i64: still named, still out of range.
        let e = ThinLayerLift::ORDERS.check(u64::MAX).unwrap_err();
        assert_eq!(e.value, u64::MAX.to_string());
    }

    #[test]
    fn ends_are_judged_as_declared() {
        let alpha = PoroelasticLayer::ALPHA;
        assert_eq!(alpha.check(0.0), Ok(0.0));
        assert!(alpha.check(1.0).is_err());
        assert!(alpha.check(f64::NAN).is_err());
        assert!(PoroelasticLayer::GAMMA.check(f64::INFINITY).is_err());
        assert_eq!(alpha.accepted(), "a number in [0, 1)");
        assert_eq!(JournalBearing::EPS_Z.accepted(), "a number in (-1, 1)");
        assert_eq!(PoroelasticLayer::GAMMA.accepted(), "a number ≥ 0");
        assert_eq!(RefinedParams::SOFTNESS.accepted(), "a number in [0, 10000]");
        assert_eq!(DegenerateFirstOrder::N.check(1), Ok(1));
        assert_eq!(DegenerateFirstOrder::N.check(MAX_N), Ok(MAX_N));
        assert!(DegenerateFirstOrder::N.check(0).is_err());
    }
}
