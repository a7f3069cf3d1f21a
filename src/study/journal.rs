//! The journal bearing's asymptotes, local exponents, and the roots and fits that the paper's
//! claims (§9) are compared with: computed here from the exact engine, presented by
//! [`crate::scene::journal`].

use crate::exact::{Integer, Rational};
use crate::numeric::dd::Dd;
use crate::perturb::journal::ball::{self, rounded_at, Ball, BallError};
use crate::perturb::journal::{eccentricity_for, EccentricityFunction, JournalBearing};
use std::f64::consts::PI;

/// The shortest decimal that reads back as `x`, as an exact rational (`0.053` → 53/1000).
pub fn decimal_rational(x: f64) -> Rational {
    let s = format!("{x}");
    let (neg, s) = s
        .strip_prefix('-')
        .map_or((false, s.as_str()), |t| (true, t));
    let (int, frac) = s.split_once('.').unwrap_or((s, ""));
    let num: Integer = format!("{int}{frac}")
        .parse()
        .expect("digits of a finite f64");
    let den = Integer::from(10i64).pow(frac.len() as u32);
    let q = Rational::new(num, den);
    if neg {
        -q
    } else {
        q
    }
}

/// The asymptotes of $C_j$ and the paper's forms, evaluated at $\varepsilon$.
pub struct Asymptotes {
    /// $\varepsilon$ and $1 - \varepsilon$, correctly rounded from the exact input (near
    /// contact $1-\varepsilon$ is not the difference of two `f64`s, and may be below $2^{-53}$).
    pub eps: f64,
    pub gap: f64,
    pub small: f64,
    pub contact: f64,
    pub paper_small: f64,
    pub paper_contact: f64,
    /// $d\ln C_j/d\ln(1-\varepsilon)$; none at $\varepsilon = 0$, where it tends to $-\infty$,
    /// nor where it exceeds the `f64` range.
    pub local_exponent: Option<f64>,
}

/// The contact law $F \sim K(1-\varepsilon)^{x}$ of `f`: $(q, \sqrt2?, x, K)$ with
/// $K = q\pi^a\sqrt2^{[\cdot]}$.
pub fn contact_coefficient(f: &EccentricityFunction) -> (Rational, bool, Rational, f64) {
    let (q, sqrt2, exponent) = f.contact_asymptote();
    let k = q.to_f64() * PI.powi(f.pi_power() as i32) * if sqrt2 { 2f64.sqrt() } else { 1.0 };
    (q, sqrt2, exponent, k)
}

/// $d\ln C_j/d\ln(1-\varepsilon)$ at $\varepsilon^2 = u > 0$, exactly differentiated and correctly rounded.
pub fn local_exponent_at(cj: &EccentricityFunction, u: &Rational) -> Result<f64, BallError> {
    rounded_at(u, &|p| ball::local_exponent(cj, p))
}

/// The asymptotes of $C_j$ and the paper's forms at $\varepsilon^2 = u$ (exact input).
pub fn asymptotes(j: &JournalBearing, u: &Rational) -> Result<Asymptotes, BallError> {
    let cj = j.lift_coefficient();
    let slope = cj.taylor(1).expect("C_j is analytic at 0")[1].clone();
    let (_, _, exponent, k) = contact_coefficient(cj);
    let e = rounded_at(u, &|p| Ok(p.eps.clone()))?;
    // From the exact ε, not its f64 (which for a subnormal ε is far from it).
    let small = rounded_at(u, &|p| Ok(p.eps.scale(&slope).mul(&Ball::pi(p.prec))))?;
    let paper_small = rounded_at(u, &|p| Ok(p.eps.scale(&Rational::from(115))))?;
    let d = rounded_at(u, &|p| Ok(p.one_minus_eps.clone()))?;
    // At ε = 0 it tends to −∞; below ε ≈ 5.6e-309 it is −(1 − ε)/ε + … beyond the f64 range.
    let local_exponent = if u.is_zero() {
        None
    } else {
        match local_exponent_at(cj, u) {
            Ok(v) => Some(v),
            Err(BallError::Overflow) => None,
            Err(e) => return Err(e),
        }
    };
    Ok(Asymptotes {
        eps: e,
        gap: d,
        small,
        contact: k * d.powf(exponent.to_f64()),
        paper_small,
        paper_contact: 12.3 * d.powi(-3),
        local_exponent,
    })
}

/// What the paper's claims about $C_j$ and $L_z$ are compared with.
#[derive(Clone, Debug)]
pub struct PaperFits {
    /// The $\varepsilon$ where the Sommerfeld force $F_{t,0}$ equals 1 (double-double bisection).
    pub root: Dd,
    /// $F_{t,0}(0.053)$.
    pub sommerfeld_at_0053: f64,
    /// The coefficient of $\pi\varepsilon^3$ in $C_j$ (the correction to the linear law).
    pub cubic_over_pi: Rational,
    /// Where the local exponent $d\ln C_j/d\ln(1-\varepsilon)$ passes $-3$ (bisection on
    /// $[0.5, 0.999]$, where it falls monotonically from $-2.74$ to $-7/2$).
    pub tangent: f64,
    /// $C_j/(12.3(1-\varepsilon)^{-3})$ at a few $\varepsilon$.
    pub ratios: Vec<(f64, f64)>,
    /// The same ratio at [`PaperFits::tangent`].
    pub ratio_at_tangent: f64,
    /// The local exponent at $\varepsilon = 0.9, 0.99, 0.999$.
    pub local_exponents: Vec<(f64, f64)>,
}

/// The roots, exponents and ratios of [`PaperFits`].
pub fn paper_fits(j: &JournalBearing) -> Result<PaperFits, BallError> {
    let cj = j.lift_coefficient();
    let fs = j.sommerfeld_force();
    let square = |e: f64| &decimal_rational(e) * &decimal_rational(e);
    let tangent = {
        let (mut lo, mut hi) = (0.5f64, 0.999);
        for _ in 0..100 {
            let m = 0.5 * (lo + hi);
            if local_exponent_at(cj, &square(m))? > -3.0 {
                lo = m;
            } else {
                hi = m;
            }
        }
        0.5 * (lo + hi)
    };
    let ratio = |e: f64| cj.eval(e) / (12.3 * (1.0 - e).powi(-3));
    let local_exponents = [0.9, 0.99, 0.999]
        .into_iter()
        .map(|e| Ok((e, local_exponent_at(cj, &square(e))?)))
        .collect::<Result<_, BallError>>()?;
    Ok(PaperFits {
        root: eccentricity_for(fs, 1.0),
        sommerfeld_at_0053: fs.eval(0.053),
        cubic_over_pi: cj.taylor(3).expect("C_j is analytic at 0")[3].clone(),
        tangent,
        ratios: [0.5, 0.7, 0.9, 0.99, 0.999]
            .into_iter()
            .map(|e| (e, ratio(e)))
            .collect(),
        ratio_at_tangent: ratio(tangent),
        local_exponents,
    })
}
