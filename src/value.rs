//! The one result type carried from the engines to the renderers.
//!
//! A computed number is either exact (a closed form, carried by its own exact type) or an
//! [`Estimate`]: a value, an absolute error and how that error is known. The two kinds of
//! error are never confused in what a user reads:
//!
//! - [`ErrorKind::Bound`]: proved, $|v_{\rm true} - v| \le \varepsilon$ (interval arithmetic, an
//!   analytic tail bound, a series remainder);
//! - [`ErrorKind::Estimate`]: the usual numerical evidence (the change between two grids or two
//!   rules, a Richardson step, a rounding floor) with no proof behind it.
//!
//! A comparison with a published number is a [`Check`]: where the claim is made, what it says,
//! our value, and a [`Verdict`] computed from them, so that JSON can say pass or fail.

use serde::Serialize;

/// How the error of an [`Estimate`] is known.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ErrorKind {
    /// Proved: the true value lies within the error of the value.
    Bound,
    /// Numerical evidence without proof.
    Estimate,
}

impl ErrorKind {
    /// The word a reader sees: "bound" or "estimate".
    pub fn word(self) -> &'static str {
        match self {
            ErrorKind::Bound => "bound",
            ErrorKind::Estimate => "estimate",
        }
    }
    /// The weaker of two kinds: a result built from an estimate is an estimate.
    pub fn and(self, other: ErrorKind) -> ErrorKind {
        if self == ErrorKind::Bound && other == ErrorKind::Bound {
            ErrorKind::Bound
        } else {
            ErrorKind::Estimate
        }
    }
}

/// A number with an absolute error, the kind of that error and the method that produced it.
///
/// In canonical form by construction: the error is a non-negative number (possibly $+\infty$
/// for "no accuracy"), never NaN.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Estimate {
    value: f64,
    error: f64,
    kind: ErrorKind,
    method: String,
}

impl Estimate {
    /// `value` within a proved `error`.
    pub fn bound(value: f64, error: f64, method: impl Into<String>) -> Estimate {
        Estimate::new(value, error, ErrorKind::Bound, method)
    }
    /// `value` with an estimated (unproved) `error`.
    #[allow(clippy::self_named_constructors)]
    pub fn estimate(value: f64, error: f64, method: impl Into<String>) -> Estimate {
        Estimate::new(value, error, ErrorKind::Estimate, method)
    }
    /// A NaN error becomes $+\infty$ and a negative one its magnitude: an error is a distance.
    pub fn new(value: f64, error: f64, kind: ErrorKind, method: impl Into<String>) -> Estimate {
        let error = if error.is_nan() {
            f64::INFINITY
        } else {
            error.abs()
        };
        Estimate {
            value,
            error,
            kind,
            method: method.into(),
        }
    }
    pub fn value(&self) -> f64 {
        self.value
    }
    /// The absolute error.
    pub fn error(&self) -> f64 {
        self.error
    }
    pub fn kind(&self) -> ErrorKind {
        self.kind
    }
    pub fn method(&self) -> &str {
        &self.method
    }
    /// The same number with another description of how it was obtained.
    pub fn with_method(mut self, method: impl Into<String>) -> Estimate {
        self.method = method.into();
        self
    }
    /// Weakens a bound to an estimate (e.g. when an unproved step is applied to it).
    pub fn as_estimate(mut self) -> Estimate {
        self.kind = ErrorKind::Estimate;
        self
    }
    /// $\varepsilon/|v|$ (zero for an exact zero, $\infty$ for a zero with an error).
    pub fn relative_error(&self) -> f64 {
        if self.error == 0.0 {
            0.0
        } else {
            self.error / self.value.abs()
        }
    }
    /// Whether `x` is within the error of the value.
    pub fn contains(&self, x: f64) -> bool {
        (x - self.value).abs() <= self.error
    }
    /// Whether the value and the error are finite numbers.
    pub fn is_finite(&self) -> bool {
        self.value.is_finite() && self.error.is_finite()
    }
    // λ(v ± ε) = λv ± (|λ|ε + rounding of λv): half an ulp, at least the smallest subnormal.
    /// $\lambda v$ with its error and the rounding of the product; the kind is kept (a bound
    /// stays a bound because the rounding is added).
    pub fn scaled(&self, lambda: f64) -> Estimate {
        let value = self.value * lambda;
        let rounding = (f64::EPSILON * value.abs()).max(f64::from_bits(1));
        Estimate {
            value,
            error: self.error * lambda.abs() + rounding,
            kind: self.kind,
            method: self.method.clone(),
        }
    }
    // (a ± ε) + (b ± δ) = (a + b) ± (ε + δ + rounding of the sum).
    /// The sum with the errors added and the rounding of the sum; the weaker kind.
    pub fn plus(&self, other: &Estimate) -> Estimate {
        let value = self.value + other.value;
        let rounding = f64::EPSILON * value.abs();
        Estimate {
            value,
            error: self.error + other.error + rounding,
            kind: self.kind.and(other.kind),
            method: self.method.clone(),
        }
    }
}

/// The outcome of comparing our value with a published claim.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Our value lies within the claim's stated precision (plus our error).
    Agrees,
    /// It does not, and nothing explains why: one of us is wrong.
    Differs,
    /// It does not, and the evidence shows the published value is a slip (a typo, a
    /// rounding, a dropped factor); the check says which.
    PaperSlip,
}

impl Verdict {
    pub fn word(self) -> &'static str {
        match self {
            Verdict::Agrees => "agrees",
            Verdict::Differs => "differs",
            Verdict::PaperSlip => "paper slip",
        }
    }
}

/// A published number: the words that state it and the number they mean, with the precision
/// the words carry (half a unit in the last printed digit for a rounded decimal, 0 for an
/// exact value).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Claim {
    /// Where: a section, equation or table of the paper (`§4, eq. (4.6)`).
    pub source: String,
    /// The claim as the paper prints it (a quotation, not one of our formulas).
    pub statement: String,
    /// The number the statement means.
    pub value: f64,
    /// The precision of the statement.
    pub precision: f64,
}

impl Claim {
    /// A claim printed as a decimal with `decimals` digits after the point: it means
    /// `value` to half a unit in the last digit.
    pub fn rounded(
        source: impl Into<String>,
        statement: impl Into<String>,
        value: f64,
        decimals: i32,
    ) -> Claim {
        Claim {
            source: source.into(),
            statement: statement.into(),
            value,
            precision: 0.5 * 10f64.powi(-decimals),
        }
    }
    /// A claim of an exact value (a closed form), compared to rounding.
    pub fn exact(source: impl Into<String>, statement: impl Into<String>, value: f64) -> Claim {
        Claim {
            source: source.into(),
            statement: statement.into(),
            value,
            precision: 0.0,
        }
    }
}

/// A comparison of our value with a published claim, as data.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Check {
    pub claim: Claim,
    /// Our value and its error (error 0 for an exact value's correctly rounded `f64`).
    pub ours: Estimate,
    pub verdict: Verdict,
    /// Why the verdict is what it is, when the numbers alone do not say (the slip found, the
    /// corrected statement).
    pub evidence: Option<String>,
}

impl Check {
    /// Compares `ours` with `claim`: agreement means
    /// $|v_{\rm ours} - v_{\rm claim}| \le \varepsilon_{\rm ours} + \varepsilon_{\rm claim}$
    /// (plus the rounding of both values).
    pub fn against(claim: Claim, ours: Estimate) -> Check {
        let slack = ours.error()
            + claim.precision
            + 4.0 * f64::EPSILON * (ours.value().abs() + claim.value.abs());
        let verdict = if (ours.value() - claim.value).abs() <= slack {
            Verdict::Agrees
        } else {
            Verdict::Differs
        };
        Check {
            claim,
            ours,
            verdict,
            evidence: None,
        }
    }
    /// A disagreement explained: the published value is a slip, for the reason given. Only a
    /// check that [`Verdict::Differs`] can be one; an agreeing check stays as it is.
    pub fn explained_as_slip(mut self, evidence: impl Into<String>) -> Check {
        if self.verdict == Verdict::Differs {
            self.verdict = Verdict::PaperSlip;
        }
        self.evidence = Some(evidence.into());
        self
    }
    /// Context for the reader (e.g. how many digits agree).
    pub fn with_evidence(mut self, evidence: impl Into<String>) -> Check {
        self.evidence = Some(evidence.into());
        self
    }
    pub fn agrees(&self) -> bool {
        self.verdict == Verdict::Agrees
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_are_distances() {
        let e = Estimate::estimate(1.0, -1e-3, "m");
        assert_eq!(e.error(), 1e-3);
        assert_eq!(Estimate::bound(1.0, f64::NAN, "m").error(), f64::INFINITY);
        assert!(e.contains(1.0009) && !e.contains(1.0011));
    }

    #[test]
    fn kinds_combine_to_the_weaker() {
        let b = Estimate::bound(1.0, 1e-3, "b");
        let e = Estimate::estimate(2.0, 1e-3, "e");
        assert_eq!(b.plus(&b).kind(), ErrorKind::Bound);
        assert_eq!(b.plus(&e).kind(), ErrorKind::Estimate);
        assert_eq!(b.scaled(-2.0).kind(), ErrorKind::Bound);
        assert!(b.scaled(-2.0).contains(-2.0) && b.scaled(-2.0).error() > 2e-3);
    }

    #[test]
    fn verdicts_follow_the_numbers() {
        // 0.8859 printed to four decimals means [0.88585, 0.88595].
        let claim = || Claim::rounded("§4", "L ≈ 0.8859 η", 0.8859, 4);
        let near = Check::against(claim(), Estimate::estimate(0.885_93, 1e-12, "m"));
        assert_eq!(near.verdict, Verdict::Agrees);
        let far = Check::against(claim(), Estimate::estimate(0.886_1, 1e-12, "m"));
        assert_eq!(far.verdict, Verdict::Differs);
        assert_eq!(
            far.explained_as_slip("rounded up twice").verdict,
            Verdict::PaperSlip
        );
        // An agreeing check cannot be relabelled a slip.
        assert_eq!(near.explained_as_slip("x").verdict, Verdict::Agrees);
    }
}
