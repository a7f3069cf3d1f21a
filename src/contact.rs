//! The undeformed gap $h_0$: one axis of a scene (the other is the [`crate::response::Response`]).
//!
//! A contact is the rigid shape the soft solid deforms. Every engine asks of it what it needs:
//!
//! - all: $h_0$ itself, as a function ([`Contact::gap`]);
//! - the exact engine ([`crate::perturb::recursion`]): the exact class of functions of $x$ built on
//!   $t = 1/h_0$ in which the pressure terms live, through [`ExactContact`] — the cylinder
//!   ($n = 1$, the thin layer's class with its fast paths) and the degenerate contacts
//!   $1 + x^{2n}$ for every $n$;
//! - the grid engines: the gap on their nodes.
//!
//! **Design.** [`Contact`] is an enum of the known geometries, so that a scene, a report or a
//! command names its contact by value and its parameter ranges are declared once, here. An
//! engine that is exact for a geometry implements [`ExactContact`] on that geometry's own type
//! (the associated class differs per geometry). The sphere $1 + r^2$ (axisymmetric, in $r$) and an
//! elastic shell join as further variants, each with its own type and, where its pressure terms
//! stay in a closed class, its own [`ExactContact`] implementation.

use crate::exact::{ClassError, ClassFunction, GapFunction, Poly, Rational};
use crate::perturb::degenerate::DegenerateFn;

/// The undeformed gap of a scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Contact {
    /// $h_0 = 1 + x^{2n}$ on the line ($n = 1$: the cylinder).
    Degenerate(DegenerateContact),
    /// The periodic journal-bearing gap.
    Journal(JournalContact),
}

impl Contact {
    /// $h_0$ at the point `x` (the line's $x$, or the journal's angle $\theta$).
    pub fn gap(&self, x: f64) -> f64 {
        match self {
            Contact::Degenerate(d) => d.gap(x),
            Contact::Journal(j) => j.gap(x),
        }
    }
    /// Whether the contact is periodic (the journal) rather than on the whole line.
    pub fn is_periodic(&self) -> bool {
        matches!(self, Contact::Journal(_))
    }
}

/// Where a contact parameter is outside its declared range ([`DegenerateContact::N`],
/// [`JournalContact::ECCENTRICITY`] in [`crate::domain`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ContactError {
    #[error(transparent)]
    OutOfRange(#[from] crate::domain::DomainError),
}

/// $h_0 = 1 + x^{2n}$: the cylinder for $n = 1$, flatter contacts (paper §4) for $n \ge 2$.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DegenerateContact {
    n: u32,
}

impl DegenerateContact {
    /// Refuses $n$ outside [`DegenerateContact::N`].
    pub fn new(n: i64) -> Result<Self, ContactError> {
        let n = Self::N.check(n)?;
        Ok(DegenerateContact { n: n as u32 })
    }
    /// The cylinder, $h_0 = 1 + x^2$.
    pub fn cylinder() -> Self {
        DegenerateContact { n: 1 }
    }
    pub fn n(&self) -> u32 {
        self.n
    }
    pub fn gap(&self, x: f64) -> f64 {
        1.0 + x.powi(2 * self.n as i32)
    }
}

/// $h_0 = 1 + \varepsilon\cos\theta$, the journal bearing's gap over the clearance (periodic in
/// $\theta$; its exact ε-series lives in [`crate::perturb::journal`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JournalContact {
    eccentricity: f64,
}

impl JournalContact {
    /// Refuses $\varepsilon$ outside [`JournalContact::ECCENTRICITY`] and non-finite values.
    pub fn new(eccentricity: f64) -> Result<Self, ContactError> {
        let eccentricity = Self::ECCENTRICITY.check(eccentricity)?;
        Ok(JournalContact { eccentricity })
    }
    pub fn eccentricity(&self) -> f64 {
        self.eccentricity
    }
    pub fn gap(&self, theta: f64) -> f64 {
        1.0 + self.eccentricity * theta.cos()
    }
}

/// A contact whose pressure terms the exact engine can carry: the class of functions of $x$ on
/// $t = 1/h_0$ and its constructors.
pub trait ExactContact {
    type Class: ClassFunction;
    /// $c\,t^m$ in the class.
    fn t_power(&self, c: Rational, m: usize) -> Self::Class;
    /// $\int h_0'\,f\,dx$: for $f = p$, the pressure's push on the tilted surface of the body
    /// ([`crate::forces`]).
    fn form_integral(
        &self,
        f: &Self::Class,
    ) -> Result<<Self::Class as ClassFunction>::Integral, ClassError>;
    /// The same from $f'$ alone, for an $f$ that left the class: $-\int h_0 f'\,dx$ (by parts;
    /// $f$ decays, and $\int f' = 0$ lets $h_0 - 1$ stand for $h_0$).
    fn form_by_parts(
        &self,
        df: &Self::Class,
    ) -> Result<<Self::Class as ClassFunction>::Integral, ClassError>;
}

/// The cylinder in the thin layer's class $E(t) + x\,O(t)$ (with its fast paths).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Cylinder;

impl ExactContact for Cylinder {
    type Class = GapFunction;
    fn t_power(&self, c: Rational, m: usize) -> GapFunction {
        GapFunction::t_power(c, m)
    }
    // h₀′ = 2x.
    fn form_integral(&self, f: &GapFunction) -> Result<Rational, ClassError> {
        let xf = ClassFunction::times_x(f)?;
        Ok(&ClassFunction::integral(&xf)? * &Rational::from(2))
    }
    // −∫(1 + x²) f′ = −∫x² f′.
    fn form_by_parts(&self, df: &GapFunction) -> Result<Rational, ClassError> {
        let xxdf = ClassFunction::times_x(&ClassFunction::times_x(df)?)?;
        Ok(-ClassFunction::integral(&xxdf)?)
    }
}

impl ExactContact for DegenerateContact {
    type Class = DegenerateFn;
    fn t_power(&self, c: Rational, m: usize) -> DegenerateFn {
        DegenerateFn::from_parts(self.n, vec![Poly::monomial(c, m)])
    }
    // h₀′ = 2n x^(2n−1).
    fn form_integral(&self, f: &DegenerateFn) -> Result<Vec<(Rational, Rational)>, ClassError> {
        let slope = DegenerateFn::monomial(
            self.n,
            Rational::from(2 * self.n as i64),
            2 * self.n as usize - 1,
            0,
        );
        ClassFunction::integral(&ClassFunction::mul(&slope, f)?)
    }
    // −∫x^(2n) f′, with x^(2n) = x · x^(2n−1) (the class reduces x^(2n) = (1 − t)/t, which
    // needs the factor t that every p_k′ has).
    fn form_by_parts(&self, df: &DegenerateFn) -> Result<Vec<(Rational, Rational)>, ClassError> {
        let x_top = DegenerateFn::monomial(self.n, Rational::from(-1), 2 * self.n as usize - 1, 0);
        let product = ClassFunction::mul(&x_top, df)?;
        ClassFunction::integral(&ClassFunction::times_x(&product)?)
    }
}

impl From<Cylinder> for Contact {
    fn from(_: Cylinder) -> Contact {
        Contact::Degenerate(DegenerateContact::cylinder())
    }
}

impl From<DegenerateContact> for Contact {
    fn from(d: DegenerateContact) -> Contact {
        Contact::Degenerate(d)
    }
}

impl From<JournalContact> for Contact {
    fn from(j: JournalContact) -> Contact {
        Contact::Journal(j)
    }
}
