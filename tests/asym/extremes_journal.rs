//! The journal bearing at the extremes of its domain (issue 12, items 3, 4, 7 and the journal
//! part of 15): εx ∈ [0, 1), εz ∈ (−1, 1), εx² + εz² < 1 exactly on the decimals given.
//!
//! Every value the report states as exact (error 0) must be the correctly rounded `f64` of the
//! exact value at the input. The references are independent of the ball arithmetic the report
//! uses:
//! - at rational t the recursion solved exactly at that point ([`RationalPoint`], no closed
//!   form, no interpolation), so the check is bit for bit;
//! - at decimal inputs, below ε = 1e-3 the exact small-ε series in rational arithmetic, above it
//!   the closed forms in double-double with 1 − ε² taken from the exact input.
//!
//! Cases: `PROPTEST_CASES` (default 16) per property, plus every domain edge.

use asym::exact::{Integer, Poly, Rational};
use asym::numeric::dd::Dd;
use asym::perturb::journal::ball::{eval_eccentricity, eval_t, rounded_at, BallError};
use asym::perturb::journal::*;
use asym::scene::journal::{report, JournalError};
use asym::study::journal::decimal_rational;
use proptest::prelude::*;
use std::sync::OnceLock;

fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(16)
}

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: cases(),
        ..ProptestConfig::default()
    }
}

struct Forms {
    j: JournalBearing,
    h: HigherOrders,
    series: SmallEccentricitySeries,
}

fn forms() -> &'static Forms {
    static F: OnceLock<Forms> = OnceLock::new();
    F.get_or_init(|| Forms {
        j: JournalBearing::derive().unwrap(),
        h: HigherOrders::derive().unwrap(),
        series: SmallEccentricitySeries::derive(SERIES_ORDER, 3),
    })
}

/// Through ε¹²: below ε = 1e-3 the omitted terms are below 1e-36 of the value.
const SERIES_ORDER: usize = 12;

fn without_pi_t(f: &TFunction) -> TFunction {
    TFunction {
        pi_power: 0,
        ..f.clone()
    }
}

fn without_pi(f: &EccentricityFunction) -> EccentricityFunction {
    EccentricityFunction::new(
        0,
        f.eps_power(),
        f.numerator().clone(),
        f.denominator().to_vec(),
        f.root_power(),
    )
}

// ---------------------------------------------------------------------------------------
// Bit for bit at rational t, from the exact recursion at that point.

/// $t$ log-uniform towards both ends: $t = m\,2^{-k}$ (ε down to ~1e-30; below that the
/// exact solve at t grows slow, and the series checks below take over) and $1 - t = m\,2^{-k}$
/// ($1 - \varepsilon \approx (1-t)^2/2$ down to ~1e-38; at the closest, F_r,3 ~ (1 − ε)^(−17/2)
/// leaves the f64 range, which must then be said, not printed as inf).
fn t_strategy() -> impl Strategy<Value = Rational> {
    let small = (1u64..1024, 0u64..90)
        .prop_map(|(m, k)| Rational::new(Integer::from(m), Integer::one().shl(k + 10)));
    let near_one = (1u64..1024, 0u64..52).prop_map(|(m, k)| {
        &Rational::one() - &Rational::new(Integer::from(m), Integer::one().shl(k + 10))
    });
    prop_oneof![small, near_one]
}

/// The value is the correctly rounded truth; "beyond the f64 range" only when the truth is.
fn agree(name: &str, t: &Rational, v: Result<f64, BallError>, truth: &Rational) {
    match v {
        Ok(v) => {
            assert!(v.is_finite(), "{name} at t = {t}: {v}");
            assert_eq!(v, truth.to_f64(), "{name} at t = {t}");
        }
        Err(BallError::Overflow) => {
            assert!(
                truth.to_f64().is_infinite(),
                "{name} at t = {t}: overflow claimed"
            )
        }
        Err(e) => panic!("{name} at t = {t}: {e}"),
    }
}

/// Every exact order at ε = 2t/(1 + t²), through the report's evaluation path, against the
/// exact rationals of the recursion solved at t; returns the number of values compared.
fn check_rational_point(t: &Rational) -> usize {
    let f = forms();
    let p = RationalPoint::derive(t, 3);
    let u = &p.eps * &p.eps;
    let class = [
        ("F_t,0/π", without_pi(f.j.sommerfeld_force()), &p.force_z[0]),
        ("C_j/π", without_pi(f.j.lift_coefficient()), &p.force_x[1]),
        ("C₀", f.j.load_constant[0].clone(), &p.load[0]),
    ];
    for (name, form, truth) in &class {
        agree(
            name,
            t,
            rounded_at(&u, &|q| eval_eccentricity(form, q)),
            truth,
        );
    }
    let higher = [
        ("F_t,2/π", without_pi_t(&f.h.force_t2), &p.force_z[2]),
        ("C₂", f.h.load2.clone(), &p.load[2]),
        ("F_r,3/π", without_pi_t(&f.h.force_r3), &p.force_x[3]),
    ];
    for (name, form, truth) in &higher {
        agree(name, t, rounded_at(&u, &|q| eval_t(form, q)), truth);
    }
    class.len() + higher.len()
}

proptest! {
    #![proptest_config(config())]
    #[test]
    fn exact_orders_are_correctly_rounded_at_rational_points(t in t_strategy()) {
        check_rational_point(&t);
    }
}

#[test]
fn exact_orders_are_correctly_rounded_at_the_rational_edges() {
    let pow2 = |k: u64| Rational::new(Integer::one(), Integer::one().shl(k));
    // ε ≈ 2⁻¹²⁹; 1 − t = 2⁻⁵⁵ (1 − ε ≈ 2⁻¹¹¹, F_r,3 ≈ −20·2⁹⁴³) and 2⁻⁶⁰ (F_r,3 beyond the
    // f64 range); ε = 4/5 and ε = 3/5.
    for t in [
        pow2(130),
        &Rational::one() - &pow2(55),
        &Rational::one() - &pow2(60),
        Rational::ratio(1, 2),
        Rational::ratio(1, 3),
    ] {
        check_rational_point(&t);
    }
}

// ---------------------------------------------------------------------------------------
// At decimal inputs, through `report`.

/// A rational as a double-double (relative error ~1e-32 while it is a normal f64 of 2⁻⁹⁶⁹ or more).
fn dd(q: &Rational) -> Dd {
    let hi = q.to_f64();
    Dd::new(hi) + Dd::new((q - &Rational::from_f64_exact(hi)).to_f64())
}

fn dd_poly(p: &Poly, x: Dd) -> Dd {
    p.coeffs()
        .iter()
        .rev()
        .fold(Dd::ZERO, |acc, c| acc * x + dd(c))
}

/// The reference at ε² = u with 1 − ε² formed exactly: ε, s, t and 1 − t in double-double.
/// A tiny u is first scaled by 4ᵏ so that √u keeps its digits (`eps_scaled` = 2ᵏ ε).
struct DdPoint {
    eps: Dd,
    eps_scaled: Dd,
    scale_bits: u64,
    s: Dd,
    t: Dd,
    one_minus_t: Dd,
}

fn dd_point(u: &Rational) -> DdPoint {
    let w = &Rational::one() - u;
    let k = if u.is_zero() {
        0
    } else {
        u.denom().bits().saturating_sub(u.numer().bits()) / 2
    };
    let scaled = Rational::new(u.numer().shl(2 * k), u.denom().clone());
    let eps_scaled = dd(&scaled).sqrt();
    let eps = unscale(eps_scaled, k);
    let s = dd(&w).sqrt();
    let one_minus_eps = dd(&w) / (Dd::ONE + eps);
    DdPoint {
        eps,
        eps_scaled,
        scale_bits: k,
        s,
        t: eps / (Dd::ONE + s),
        one_minus_t: (s + one_minus_eps) / (Dd::ONE + s),
    }
}

/// The direction cosine c/ε of an exact c (εx or εz), from the scaled ε.
fn dd_direction(c: &Rational, p: &DdPoint) -> Dd {
    let scaled = Rational::new(c.numer().shl(p.scale_bits), c.denom().clone());
    dd(&scaled) / p.eps_scaled
}

/// A class function: the rational factor exactly at u, the roots in double-double.
fn dd_class(f: &EccentricityFunction, u: &Rational, p: &DdPoint) -> Dd {
    let mut q = f.numerator().eval(u);
    for (d, m) in f.denominator() {
        q = &q / &d.eval(u).pow(*m);
    }
    let mut v = dd(&q) * Dd::PI.powi(f.pi_power());
    let b = f.eps_power();
    v = if b >= 0 {
        v * p.eps.powi(b as u32)
    } else {
        v / p.eps.powi((-b) as u32)
    };
    let j = f.root_power();
    if j >= 0 {
        v / p.s.powi(j as u32)
    } else {
        v * p.s.powi((-j) as u32)
    }
}

fn dd_t(f: &TFunction, p: &DdPoint) -> Dd {
    let one_minus_t = Poly::from_i64(&[1, -1]);
    let mut v = dd_poly(&f.numer, p.t);
    for (d, m) in &f.denom {
        let dv = if *d == one_minus_t {
            p.one_minus_t
        } else {
            dd_poly(d, p.t)
        };
        v = v / dv.powi(*m);
    }
    v * Dd::PI.powi(f.pi_power)
}

/// $2^k F/\pi$... times π: an odd series $F = \pi\varepsilon\sum_m c_{2m+1}u^m$ at $\varepsilon^2 = u$,
/// kept scaled by $2^k$ (see [`DdPoint`]); [`unscale`] brings it down.
fn dd_series_odd(c: &[Rational], u: &Rational, p: &DdPoint) -> Dd {
    let mut acc = Rational::zero();
    let mut pw = Rational::one();
    for cn in c.iter().skip(1).step_by(2) {
        acc += &(cn * &pw);
        pw = &pw * u;
    }
    assert!(c.iter().step_by(2).all(Rational::is_zero), "an odd series");
    dd(&acc) * Dd::PI * p.eps_scaled
}

/// $2^{-k}x$, in steps (2f64.powi(−1073) is 1/2¹⁰⁷³ = 1/inf = 0).
fn unscale(x: Dd, k: u64) -> Dd {
    let mut x = x;
    let mut left = k as i32;
    while left > 0 {
        let step = left.min(500);
        x = x * Dd::new(2f64.powi(-step));
        left -= step;
    }
    x
}

/// The exact small-ε series of a line-of-centres quantity at a decimal ε (εz = 0), times π^a.
fn dd_series(c: &[Rational], eps: &Rational, pi: bool) -> Dd {
    let mut acc = Rational::zero();
    let mut pw = Rational::one();
    for cn in c {
        acc += &(cn * &pw);
        pw = &pw * eps;
    }
    let v = dd(&acc);
    if pi {
        v * Dd::PI
    } else {
        v
    }
}

/// Distance from `v` to the next `f64` away from zero (one unit in the last place).
fn ulp(v: f64) -> f64 {
    let a = v.abs();
    f64::from_bits(a.to_bits() + 1) - a
}

/// |truth − value| ≤ stated error (0: correctly rounded, half an ulp), with the reference
/// `truth` known to `rel` relative and to the least subnormal absolutely.
fn assert_within(name: &str, value: f64, error: f64, truth: Dd, rel: f64, at: &str) -> f64 {
    assert!(value.is_finite(), "{name} at {at}: {value}");
    let diff = (Dd::new(value) - truth).abs().to_f64();
    // The reference's lower part loses digits below 2⁻¹⁰²² · 2⁵³: a few least subnormals.
    let slack = rel * truth.abs().to_f64() + 8.0 * f64::from_bits(1);
    let allowed = if error == 0.0 {
        0.5 * ulp(value)
    } else {
        error
    };
    assert!(
        diff <= allowed + slack,
        "{name} at {at}: value {value} ± {error}, reference {}, off by {diff:.3e}",
        truth.to_f64()
    );
    if allowed > 0.0 {
        diff / allowed
    } else {
        0.0
    }
}

/// The worst ratio seen (×1e6, as an integer), printed by the tests with `--nocapture`.
static WORST: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

fn record(ratio: f64) {
    WORST.fetch_max((ratio * 1e6) as u64, std::sync::atomic::Ordering::Relaxed);
}

/// Runs `report` at (εx, εz) and checks every order against the references; returns the
/// worst ratio of true error to stated error (counting half an ulp for an exact value).
fn check_report(eps_x: f64, eps_z: f64) -> f64 {
    let at = format!("εx = {eps_x:e}, εz = {eps_z:e}");
    let (ex, ez) = (decimal_rational(eps_x), decimal_rational(eps_z));
    let u = &(&ex * &ex) + &(&ez * &ez);
    let r = match report(eps_x, eps_z) {
        Ok(r) => r,
        Err(JournalError::GapCloses { .. }) => {
            // Bad input only when the exact sum is not below 1.
            assert!(u >= Rational::one(), "refused at {at} with εx² + εz² < 1");
            return 0.0;
        }
        Err(e) => panic!("{at}: {e}"),
    };
    assert!(u < Rational::one(), "accepted at {at} with εx² + εz² ≥ 1");
    let f = forms();
    let series = |k: usize| {
        r.series
            .iter()
            .find(|s| s.key == ["lift", "force_x", "force_z", "flux_constant"][k])
            .unwrap()
    };
    let entry = |k: usize, i: usize| {
        let q = &series(k).entries[i];
        (q.value().unwrap(), q.error())
    };
    let p = dd_point(&u);
    let small = u < Rational::ratio(1, 1_000_000);
    // Line-of-centres references: (C_j, F_t,0, F_t,2, F_r,3, C₀, C₂). Below ε = 1e-3 the
    // forces (odd in ε) are kept as 2ᵏ F and scaled down only at the end, so that a subnormal
    // result is rounded once.
    let (cj, ft0, ft2, fr3, c0, c2, rel) = if small {
        let s = &f.series;
        (
            dd_series_odd(&s.force_x[1], &u, &p),
            dd_series_odd(&s.force_z[0], &u, &p),
            dd_series_odd(&s.force_z[2], &u, &p),
            dd_series_odd(&s.force_x[3], &u, &p),
            dd_series(&s.load[0], &ex, false),
            dd_series(&s.load[2], &ex, false),
            1e-28,
        )
    } else {
        (
            dd_class(f.j.lift_coefficient(), &u, &p),
            dd_class(f.j.sommerfeld_force(), &u, &p),
            dd_t(&f.h.force_t2, &p),
            dd_t(&f.h.force_r3, &p),
            dd_class(&f.j.load_constant[0], &u, &p),
            dd_t(&f.h.load2, &p),
            // Powers up to (1 − t)⁻¹⁷ of a double-double: ~1e-30 each.
            1e-27,
        )
    };
    let k = if small { p.scale_bits } else { 0 };
    let odd = |x: Dd| unscale(x, k);
    let mut worst: f64 = 0.0;
    let mut check = |name: &str, (v, e): (f64, f64), truth: Dd| {
        worst = worst.max(assert_within(name, v, e, truth, rel, &at));
    };
    // Parity zeros are exact.
    for (k, i) in [(0, 0), (0, 2), (3, 1), (3, 3)] {
        assert_eq!(entry(k, i), (0.0, 0.0), "parity zero {k}/{i} at {at}");
    }
    check("L_1 = C_j", entry(0, 1), odd(cj));
    check("L_3 = F_r,3", entry(0, 3), odd(fr3));
    check("C_0", entry(3, 0), c0);
    check("C_2", entry(3, 2), c2);
    // Cartesian components: cos φ = εx/ε, sin φ = εz/ε.
    let (c, s) = if u.is_zero() {
        (Dd::ONE, Dd::ZERO)
    } else {
        (dd_direction(&ex, &p), dd_direction(&ez, &p))
    };
    check("Fx_0 = −sin φ F_t,0", entry(1, 0), odd(-(s * ft0)));
    check("Fz_0 = cos φ F_t,0", entry(2, 0), odd(c * ft0));
    check("Fx_1 = cos φ C_j", entry(1, 1), odd(c * cj));
    check("Fz_1 = sin φ C_j", entry(2, 1), odd(s * cj));
    check("Fx_2 = −sin φ F_t,2", entry(1, 2), odd(-(s * ft2)));
    check("Fz_2 = cos φ F_t,2", entry(2, 2), odd(c * ft2));
    check("Fx_3 = cos φ F_r,3", entry(1, 3), odd(c * fr3));
    check("Fz_3 = sin φ F_r,3", entry(2, 3), odd(s * fr3));
    record(worst);
    eprintln!(
        "extremes_journal: {at}: worst |reference − value| / (half an ulp) = {worst:.3}; so far {:.3}",
        WORST.load(std::sync::atomic::Ordering::Relaxed) as f64 / 1e6
    );
    worst
}

/// Decimal inputs log-uniform over the domain: εx = m·10⁻ᵏ down to the subnormals (εz = 0,
/// where the series reference is exact), and ε = 1 − δ with δ log-uniform in [1.2e-16, 1e-3],
/// turned by a random angle (some of those land on or beyond contact: then exit 2 is required).
fn input_strategy() -> impl Strategy<Value = (f64, f64)> {
    let small = (1u32..1000, 6i32..327).prop_map(|(m, k)| {
        let x: f64 = format!("{m}e-{k}").parse().unwrap();
        (x, 0.0)
    });
    let moderate = (-16.0f64..-3.0, prop_oneof![Just(0.0), -1.5f64..1.5]).prop_map(|(lg, phi)| {
        let e = 1.0 - 10f64.powf(lg).max(1.2e-16);
        let x: f64 = format!("{:.17}", e * phi.cos()).parse().unwrap();
        let z: f64 = if phi == 0.0 { 0.0 } else { e * phi.sin() };
        (x, z)
    });
    let middle = (-3.0f64..-0.3).prop_map(|lg| (10f64.powf(lg), 0.0));
    prop_oneof![small, moderate, middle]
}

proptest! {
    #![proptest_config(config())]
    #[test]
    fn report_values_are_correctly_rounded_across_the_domain((x, z) in input_strategy()) {
        check_report(x, z);
    }
}

#[test]
fn report_values_are_correctly_rounded_at_the_domain_edges() {
    let mut worst: f64 = 0.0;
    for (x, z) in [
        (0.0, 0.0),
        (5e-324, 0.0),
        (1e-300, 0.0),
        (1e-160, 0.0),
        (1e-3, 0.0),
        (0.5, 0.0),
        (0.999999999999, 0.0),
        (0.9999999999999999, 0.0),
        (5e-324, 5e-324),
        (3e-300, -4e-300),
        (0.6, -0.7999999999999999),
        // εx² + εz² = 1 − 1.5e-18 exactly, but 1 in f64.
        (0.68, 0.7332121111929344),
        // Exactly 1: refused.
        (0.5376, 0.8432),
        (0.6, 0.8),
    ] {
        worst = worst.max(check_report(x, z));
    }
    assert!(worst <= 1.0, "worst ratio {worst}");
}

// ---------------------------------------------------------------------------------------
// Regressions through the command line.

fn journal(args: &[&str]) -> std::process::Output {
    crate::asym(&[&["derive", "journal"], args].concat())
}

/// The values printed for people (`name = … ≈ value`): the JSON parser of the tests may be
/// off by an ulp, the f64 parser of the standard library is not.
fn text_values(args: &[&str]) -> Vec<(String, f64)> {
    let out = crate::asym_ok(&[&["derive", "journal"], args].concat());
    parse_values(&String::from_utf8(out.stdout).unwrap())
}

fn parse_values(text: &str) -> Vec<(String, f64)> {
    text.lines()
        .filter_map(|l| {
            let (name, rest) = l.trim_start().split_once(" = ")?;
            let (_, v) = rest.rsplit_once("≈ ")?;
            Some((name.trim().to_string(), v.trim().parse().ok()?))
        })
        .collect()
}

fn value_of(values: &[(String, f64)], name: &str) -> f64 {
    values
        .iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("{name} not printed"))
        .1
}

fn json(args: &[&str]) -> serde_json::Value {
    crate::asym_json(&[&["derive", "journal"], args, &["--format", "json"]].concat())
}

/// Item 3: below ε ≈ 1e-155 the exact value was printed as a 7.7 KB rational with the value NaN
/// (JSON null), and the title carried a 160-digit decimal.
#[test]
fn tiny_eccentricity_prints_finite_correctly_rounded_values() {
    let out = journal(&["--eps-x", "1e-160"]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.lines().next().unwrap().contains("εx = 1e-160,"),
        "{text}"
    );
    assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
    // Only an order's exact value may run long (the exact digits at ε = 10⁻¹⁶⁰, issue 11:
    // formulas, not placeholders); every other line reads at a glance.
    for l in text.lines().filter(|l| l.len() >= 1000) {
        let l = l.trim_start();
        let number = ["L_", "Fx_", "Fz_", "C_"].iter().any(|p| l.starts_with(p));
        assert!(
            (number && l.contains(" ≈ ")) || l.starts_with("p_1 "),
            "a line of a thousand characters: {}",
            l.chars().take(200).collect::<String>()
        );
    }
    let values = parse_values(&text);
    let eps = Rational::new(Integer::one(), Integer::from(10i64).pow(160));
    let s = &forms().series;
    for (name, coeffs, pi) in [
        ("L_1", &s.force_x[1], true),
        ("L_3", &s.force_x[3], true),
        ("Fz_0", &s.force_z[0], true),
        ("Fz_2", &s.force_z[2], true),
        ("C_0", &s.load[0], false),
        ("C_2", &s.load[2], false),
    ] {
        // Stated as exact: no ± on the line (and a NaN fails as not finite).
        let line = text
            .lines()
            .find(|l| l.trim_start().starts_with(&format!("{name} ")))
            .unwrap();
        assert!(!line.contains('±'), "{line}");
        assert_within(
            name,
            value_of(&values, name),
            0.0,
            dd_series(coeffs, &eps, pi),
            1e-28,
            "εx = 1e-160",
        );
    }
}

/// Item 4: orders 2 and 3 near contact were evaluated at the f64 of ε (1 − 1.11e-16 for
/// 0.9999999999999999) with error 0 claimed: off by up to 59 %.
#[test]
fn near_contact_higher_orders_are_right_at_the_input() {
    let f = forms();
    for e in ["0.999999999999", "0.9999999999999999"] {
        let out = journal(&["--eps-x", e]);
        assert_eq!(out.status.code(), Some(0));
        let text = String::from_utf8(out.stdout).unwrap();
        let values = parse_values(&text);
        let x: f64 = e.parse().unwrap();
        let u = &decimal_rational(x) * &decimal_rational(x);
        let p = dd_point(&u);
        for (name, truth) in [
            ("L_3", dd_t(&f.h.force_r3, &p)),
            ("Fz_2", dd_t(&f.h.force_t2, &p)),
            ("C_2", dd_t(&f.h.load2, &p)),
            ("L_1", dd_class(f.j.lift_coefficient(), &u, &p)),
        ] {
            // Stated as exact: no ± on the line.
            let line = text
                .lines()
                .find(|l| l.trim_start().starts_with(&format!("{name} ")))
                .unwrap();
            assert!(!line.contains('±'), "{line}");
            assert_within(name, value_of(&values, name), 0.0, truth, 1e-27, e);
        }
    }
}

/// Item 7: the contact check was made in f64, where 0.5376² + 0.8432² = 1 − 2⁻⁵² passes,
/// and the exact evaluation then divided by 1 − ε² = 0 (a panic, exit 101).
#[test]
fn exact_contact_is_bad_input_not_a_panic() {
    for (x, z) in [("0.5376", "0.8432"), ("0.6", "0.8"), ("0.6", "-0.8")] {
        let out = journal(&["--eps-x", x, "--eps-z", z]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{x}, {z}: {err}");
        assert!(err.contains(x) && err.contains(z), "{err}");
        assert!(err.contains("= 1 exactly") && err.contains("< 1"), "{err}");
        // A sweep whose end is at contact, too.
        let out = journal(&["--eps-x", &format!("0.1..{x}"), "--eps-z", z]);
        assert_eq!(
            out.status.code(),
            Some(2),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

/// The converse of item 7: εx² + εz² = 1 − 1.5e-18 exactly rounds to 1 in f64 and was refused
/// as bad input; it is inside the domain.
#[test]
fn just_inside_contact_is_accepted() {
    let c = value_of(
        &text_values(&["--eps-x", "0.68", "--eps-z", "0.7332121111929344"]),
        "L_1",
    );
    // C_j ~ (3√2π/4)(1 − ε)^(−7/2) with 1 − ε = 7.7287e-19 (exactly, to five figures).
    let contact = 3.0 * 2f64.sqrt() * std::f64::consts::PI / 4.0 * 7.7287e-19f64.powf(-3.5);
    assert!((c / contact - 1.0).abs() < 1e-4, "{c} vs {contact}");
}

/// Item 15 (journal): `--points` with a single value was silently ignored.
#[test]
fn points_with_a_single_value_is_refused() {
    let out = journal(&["--eps-x", "0.3", "--points", "5"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--points needs a range A..B"), "{err}");
    // With a range it is used.
    // With a range it is used: journal::journal_sweep_snapshot.
}

/// The spectral check's own bound near contact: at 1 − ε = 5e-5 and 1e-5 the FFT's rounding
/// of the cancelling terms C₀h₀⁻³ − 6h₀⁻² (each ~(1 − ε)⁻³ at the peak) exceeded the stated
/// bound, and the report printed "DISAGREEMENT" against correct exact values.
#[test]
fn spectral_bounds_cover_the_error_near_contact() {
    use asym::numeric::journal::{solve, JournalParams};
    let f = forms();
    for e in [0.99995, 0.99999] {
        let n = solve(e, 0.0, &JournalParams::default()).unwrap();
        let q = Rational::from_f64_exact(e);
        let u = &q * &q;
        let class =
            |g: &EccentricityFunction| rounded_at(&u, &|p| eval_eccentricity(g, p)).unwrap();
        let t = |g: &TFunction| rounded_at(&u, &|p| eval_t(g, p)).unwrap();
        for (name, exact, num) in [
            ("F_t,0", class(f.j.sommerfeld_force()), &n.force_z[0]),
            ("C_j", class(f.j.lift_coefficient()), &n.force_x[1]),
            ("F_t,2", t(&f.h.force_t2), &n.force_z[2]),
            ("F_r,3", t(&f.h.force_r3), &n.force_x[3]),
            ("C₂", t(&f.h.load2), &n.load[2]),
        ] {
            assert!(
                (exact - num.value()).abs() <= num.error(),
                "{name} at ε = {e}: exact {exact}, spectral {} ± {:.1e}",
                num.value(),
                num.error()
            );
        }
    }
}

/// Items 3 and 4 in a sweep: the table's exact columns come from the same exact evaluation
/// (they were f64 evaluations at the f64 point: 59 % off at 0.9999999999999999, and 0 for
/// every column at ε = 1e-300, where εx² underflows).
#[test]
fn sweep_columns_are_right_at_both_ends() {
    let f = forms();
    // One log-spaced sweep of two points, its ends.
    {
        let ends = ["1e-320", "0.9999999999999999"];
        let v = json(&["--eps-x", &ends.join(".."), "--points", "2"]);
        // Two points: the ends (their JSON may parse an ulp off, so they are not read back).
        for (row, end) in v["tables"]["sweep"]["rows"]
            .as_array()
            .unwrap()
            .iter()
            .zip(ends)
        {
            let x: f64 = end.parse().unwrap();
            let u = &decimal_rational(x) * &decimal_rational(x);
            let small = x < 1e-3;
            let p = dd_point(&u);
            let s = &f.series;
            let ex = decimal_rational(x);
            for (key, truth) in [
                (
                    "lift",
                    if small {
                        dd_series(&s.force_x[1], &ex, true)
                    } else {
                        dd_class(f.j.lift_coefficient(), &u, &p)
                    },
                ),
                (
                    "force_t_2",
                    if small {
                        dd_series(&s.force_z[2], &ex, true)
                    } else {
                        dd_t(&f.h.force_t2, &p)
                    },
                ),
                (
                    "force_r_3",
                    if small {
                        dd_series(&s.force_x[3], &ex, true)
                    } else {
                        dd_t(&f.h.force_r3, &p)
                    },
                ),
            ] {
                let value = row[key].as_f64().unwrap();
                // Correct rounding (half an ulp), plus an ulp for the JSON parser of the tests,
                // plus the subnormal resolution of the reference.
                let diff = (Dd::new(value) - truth).abs().to_f64();
                assert!(
                    diff <= 1.5 * ulp(value) + 8.0 * f64::from_bits(1),
                    "{key} at εx = {x:e}: {value} vs {}",
                    truth.to_f64()
                );
            }
        }
    }
}
