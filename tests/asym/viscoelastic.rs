//! The Kelvin–Voigt viscoelastic layer H − De H′ = p: L₁(De) by every route against references
//! that share no code with them (an x-space memory integral, the test's own wavenumber
//! quadrature, the closed form with f(z) by its own quadrature, 30-digit mpmath values), its
//! exact laws at both ends, the extremes of De, and the command line.

use crate::kernels::{gauss, panels};
use asym::exact::{PiMultiple, Rational};
use asym::response::viscoelastic::{large_de_coefficients, small_de_coefficient};
use asym::response::{exact_first_order, ViscoelasticLayer, Winkler};
use asym::scene::material::Material;
use asym::value::ErrorKind;
use proptest::prelude::*;
use std::f64::consts::PI;
use std::sync::OnceLock;

fn layer(de: f64) -> ViscoelasticLayer {
    ViscoelasticLayer::at(de).unwrap()
}

fn rule(n: usize) -> &'static [(f64, f64)] {
    static R24: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    static R32: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    match n {
        24 => R24.get_or_init(|| gauss(24)),
        _ => R32.get_or_init(|| gauss(32)),
    }
}

/// (π/2)∫₀^∞ k⁴e^{−2k}/(1 + k²De²) dk by the test's own panels (doubling from 1/(8De) and from
/// 1/8, up to k = 60 where the tail is below e⁻¹¹⁶), with the 24- and 32-point rules: the
/// 32-point value and the change as its error.
fn reference(de: f64) -> (f64, f64) {
    let mut edges = vec![0.0, 60.0];
    for s in [1.0 / de, 1.0] {
        let mut e = (s / 8.0).clamp(1e-300, 60.0);
        while e < 60.0 {
            edges.push(e);
            e *= 2.0;
        }
    }
    edges.sort_by(f64::total_cmp);
    edges.dedup();
    let g = |k: f64| {
        let kd = k * de;
        k.powi(4) * (-2.0 * k).exp() / (1.0 + kd * kd)
    };
    let (a, b) = (panels(&g, &edges, rule(24)), panels(&g, &edges, rule(32)));
    (PI / 2.0 * b, PI / 2.0 * ((a - b).abs() + 1e-15 * b))
}

/// 30-digit values, mpmath: the closed form (π/2)[a²/4 − a⁴/2 + a⁵f(2a)] with f by Ci and Si
/// at 50 digits for De ≥ 0.05, the integral with breakpoints at 1/De below.
#[allow(clippy::excessive_precision)]
const MPMATH: [(f64, f64); 13] = [
    (1e-8, 1.1780972450961715808505574466),
    (1e-4, 1.17809715673889145222884669296),
    (0.01, 1.17721490639034614343693833163),
    (0.05, 1.15674079107678162642300856869),
    (0.1, 1.09997510684441044921159477411),
    (0.3, 0.773854203442861936211091699919),
    (1.0, 0.234081621499088171695573161579),
    (3.0, 0.038863095745804691161214737489),
    (10.0, 0.00386630863700784815137374266998),
    (1e3, 0.000000392698298747104955169812008676),
    (1e6, 3.92699081697938759111791521531e-13),
    (1e8, 3.92699081698724076268016550566e-17),
    (1e150, 3.9269908169872415480783042291e-301),
];

#[test]
fn lift_at_de_zero_is_three_pi_over_eight_exactly() {
    // The series' first coefficient is exactly 3π/8, the thin layer's L₁ from the exact class
    // engine (a different computation: the Winkler response and the order-η recursion).
    let c0 = small_de_coefficient(0);
    assert_eq!(c0, PiMultiple::new(Rational::ratio(3, 8), 1));
    assert_eq!(c0, exact_first_order(&Winkler).unwrap().lift1);
    let l = layer(0.0).lift();
    assert_eq!(l.kind(), ErrorKind::Bound);
    assert_eq!(l.value(), c0.to_f64(), "{l:?}");
    assert!(l.error() <= f64::EPSILON * l.value());
    // The report carries it exactly.
    let j = crate::asym_json(&["derive", "viscoelastic", "--de", "0", "--format", "json"]);
    assert_eq!(j["series"]["lift"]["entries"][1]["exact"], "3*pi/8");
    assert_eq!(j["series"]["lift"]["entries"][1]["error"], 0.0);
    // And De → 0 approaches it continuously, within the stated errors.
    for de in [5e-324, 1e-300, 1e-100, 1e-20] {
        let l = layer(de).lift();
        assert!(l.contains(c0.to_f64()), "De = {de}: {l:?}");
    }
}

#[test]
fn small_de_coefficients_are_the_moments_of_the_weight() {
    // (π/2)∫k^{4+2j}e^{−2k}dk = (π/2)(4+2j)!/2^{5+2j}: 3π/8, −45π/16, 315π/8, −14175π/16, …
    let want = [(3, 8), (-45, 16), (315, 8), (-14175, 16)];
    for (j, (n, d)) in want.into_iter().enumerate() {
        assert_eq!(
            small_de_coefficient(j as u32),
            PiMultiple::new(Rational::ratio(n, d), 1)
        );
    }
    // They are the Taylor coefficients of the computed L₁: (L₁ − 3π/8)/De² → −45π/16.
    for de in [1e-3, 1e-4] {
        let (r, e) = reference(de);
        let slope = (r - 3.0 * PI / 8.0) / (de * de);
        let want = -45.0 * PI / 16.0 + 315.0 * PI / 8.0 * de * de;
        assert!(
            (slope - want).abs() < 2e3 * de.powi(4) + (e + 4e-16) / (de * de),
            "De = {de}: {slope} vs {want}"
        );
    }
}

#[test]
fn small_de_series_agrees_with_the_computed_lift_at_the_small_end() {
    for de in [1e-8, 1e-6, 1e-4, 1e-3, 1e-2, 0.03, 0.05, 0.1] {
        let s = layer(de).small_de_lift().unwrap();
        let q = layer(de).wavenumber_lift();
        assert_eq!(s.kind(), ErrorKind::Bound);
        assert!(
            (s.value() - q.value()).abs() <= s.error() + q.error(),
            "De = {de}: series {s:?} vs wavenumber {q:?}"
        );
        // Truncated after the first J terms, the series is within the first omitted term.
        for terms in 1..4u32 {
            let partial: f64 = (0..terms)
                .map(|j| small_de_coefficient(j).to_f64() * de.powi(2 * j as i32))
                .sum();
            let omitted = (small_de_coefficient(terms).to_f64() * de.powi(2 * terms as i32)).abs();
            assert!(
                (partial - q.value()).abs() <= omitted + q.error() + 4e-16,
                "De = {de}, {terms} terms"
            );
        }
    }
    // Where the series is used for L₁ its bound is proved and tiny.
    let l = layer(0.01).lift();
    assert_eq!(l.kind(), ErrorKind::Bound);
    assert!(l.error() < 1e-15 * l.value(), "{l:?}");
}

#[test]
fn large_de_coefficients_are_exact() {
    // g = Cin·sin + Si·cos = z − (11/36)z³ + …, so C₀ = −1, C₁ = 11/9; A₀ = 1/4, A₁ = −1/2;
    // B₀ = 1, B₁ = −2/3.
    let c = large_de_coefficients(2);
    let q = Rational::ratio;
    assert_eq!(c[0], (q(1, 4), q(1, 1), q(-1, 1)));
    assert_eq!(c[1], (q(-1, 2), q(-2, 3), q(11, 9)));
    // g_m against the Taylor series of g evaluated numerically at a small z.
    let cs = large_de_coefficients(8);
    let z: f64 = 0.3;
    let (si, cin) = (
        panels(&|t| (z * t).sin() / t, &[0.0, 0.5, 1.0], rule(32)),
        panels(&|t| (1.0 - (z * t).cos()) / t, &[0.0, 0.5, 1.0], rule(32)),
    );
    let g = cin * z.sin() + si * z.cos();
    let series: f64 = cs
        .iter()
        .enumerate()
        .map(|(m, (_, _, cm))| -cm.to_f64() / 4f64.powi(m as i32) * z.powi(2 * m as i32 + 1))
        .sum();
    assert!((g - series).abs() < 1e-15, "{g} vs {series}");
}

/// The large-De law's first `n` terms at De (the terms of the docs, written out).
fn law_terms(de: f64) -> [f64; 7] {
    let lambda = 0.577_215_664_901_532_9 + (2.0 / de).ln();
    [
        PI / (8.0 * de * de),
        -PI / (4.0 * de.powi(4)),
        PI * PI / (4.0 * de.powi(5)),
        PI * (lambda - 1.0) / de.powi(6),
        -PI * PI / (2.0 * de.powi(7)),
        PI * (-2.0 / 3.0 * lambda + 11.0 / 9.0) / de.powi(8),
        PI * PI / (6.0 * de.powi(9)),
    ]
}

#[test]
fn large_de_law_agrees_with_the_computed_lift_at_the_large_end() {
    for de in [2.0, 10.0, 100.0, 1e3, 1e4, 1e6, 1e8] {
        let q = layer(de).wavenumber_lift();
        let law = layer(de).large_de_lift().unwrap();
        assert_eq!(law.kind(), ErrorKind::Bound);
        assert!(
            (law.value() - q.value()).abs() <= law.error() + q.error(),
            "De = {de}: law {law:?} vs wavenumber {q:?}"
        );
        // The law cut after n terms is within (twice) the first omitted term, down to
        // rounding: the leading π/(8De²), the De⁻⁴ term, the non-analytic De⁻⁵ and De⁻⁶ ln De
        // (from De = 10 on, where the terms decrease by a factor of 10 or more).
        if de < 10.0 {
            continue;
        }
        let t = law_terms(de);
        for n in 1..6 {
            let partial: f64 = t[..n].iter().sum();
            let bound = 2.0 * t[n].abs() + q.error() + 4.0 * f64::EPSILON * q.value();
            assert!(
                (partial - q.value()).abs() <= bound,
                "De = {de}, {n} terms: {partial:e} vs {:e} (omitted {:e})",
                q.value(),
                t[n]
            );
        }
    }
    // The law's exact terms are the ones the report renders.
    let text = ViscoelasticLayer::large_law()
        .terms
        .iter()
        .map(|t| t.coeff.to_text())
        .collect::<Vec<_>>();
    assert_eq!(
        text[..8],
        ["π/8", "−π/4", "π²/4", "π", "−π", "−π²/2", "−2π/3", "11π/9"]
    );
}

#[test]
fn closed_form_in_sine_and_cosine_integrals() {
    // L₁ = (π/2)[a²/4 − a⁴/2 + a⁵f(2a)], f(z) = ∫₀^∞ e^{−zt}/(1+t²)dt by its own quadrature.
    for de in [0.5, 1.0, 2.0, 5.0, 20.0] {
        let a: f64 = 1.0 / de;
        let z = 2.0 * a;
        let mut edges = vec![0.0];
        let mut e = 0.125f64.min(0.125 / z);
        while e < 80.0 / z + 1e6 {
            edges.push(e);
            e *= 2.0;
        }
        let f = panels(&|t| (-z * t).exp() / (1.0 + t * t), &edges, rule(32));
        let closed = PI / 2.0 * (a * a / 4.0 - a.powi(4) / 2.0 + a.powi(5) * f);
        let l = layer(de).lift();
        assert!(
            (l.value() - closed).abs() < 1e-13 * closed + l.error(),
            "De = {de}: {l:?} vs {closed}"
        );
    }
}

#[test]
fn lift_matches_30_digit_reference_values() {
    for (de, truth) in MPMATH {
        for e in [layer(de).lift(), layer(de).wavenumber_lift()] {
            let err = (e.value() - truth).abs();
            assert!(err <= e.error(), "De = {de}: {e:?}, true error {err:e}");
            assert!(e.error() <= 1e-12 * truth, "De = {de}: {e:?}");
        }
    }
}

// ---------------------------------------------------------------------------------------
// The x-space check: the memory integral H(x) = (1/De)∫ₓ^∞ e^{(x−x′)/De} p₀(x′) dx′ and
// L₁ = ∫ W H dx, both by Gauss–Legendre panels, sharing nothing with the wavenumber route.

fn p0(x: f64) -> f64 {
    2.0 * x / (1.0 + x * x).powi(2)
}
fn weight(x: f64) -> f64 {
    12.0 * x * (1.0 - x * x) / (1.0 + x * x).powi(4)
}

/// H(x), on panels doubling away from x′ = x (the exponential's scale De) and from x′ = 0
/// (p₀'s poles at ±i), to x + 60 De, beyond which e^{−60} cuts everything off.
fn memory(de: f64, x: f64) -> f64 {
    let edges = crate::memory_edges(x, x + 60.0 * de, de);
    panels(&|s| (-(s - x) / de).exp() * p0(s), &edges, rule(24)) / de
}

/// ∫ W H dx: unit panels on x ∈ [−(40De + 8), 8] (for x < 0, H is singular on the rays
/// x = ±i − De·s, a distance 1 from the axis), doubling beyond, to |x| = 2¹⁴, where
/// |W H| < 30 x⁻⁸ leaves a tail below 1e-28.
fn x_space_lift(de: f64) -> f64 {
    let left = -(40.0 * de + 8.0).ceil();
    let mut edges: Vec<f64> = (0..=((8.0 - left) as i64))
        .map(|i| left + i as f64)
        .collect();
    let mut e = 16.0;
    while e <= 16384.0 {
        edges.push(e);
        if -e < left {
            edges.push(-e);
        }
        e *= 2.0;
    }
    edges.sort_by(f64::total_cmp);
    panels(&|x| weight(x) * memory(de, x), &edges, rule(24))
}

#[test]
fn x_space_memory_integral_confirms_the_lift_at_three_de() {
    // One De per route of lift(): the small-De series, the wavenumber quadrature, the law.
    for de in [0.05, 1.0, 5.0] {
        let l = layer(de).lift();
        let x = x_space_lift(de);
        let rel = (l.value() - x).abs() / l.value();
        assert!(rel < 1e-12, "De = {de}: {l:?}, x-space {x}, rel {rel:e}");
    }
}

// ---------------------------------------------------------------------------------------
// Extremes: every De of the domain, log-uniform, and its edges.

/// The lift at `de` is finite, within its stated error of the test's own quadrature, and
/// within 1e-12 relative; returns |truth − value| / error.
fn check(de: f64) -> f64 {
    let l = layer(de).lift();
    let (truth, terr) = reference(de);
    assert!(l.is_finite() && l.value() > 0.0, "De = {de}: {l:?}");
    let diff = (l.value() - truth).abs();
    assert!(
        diff <= l.error() + terr,
        "De = {de}: {l:?} vs {truth} ± {terr:e}"
    );
    assert!(l.error() <= 1e-12 * l.value(), "De = {de}: {l:?}");
    // The wavenumber route itself over the whole domain (its panels resolve 1/De).
    let q = layer(de).wavenumber_lift();
    assert!(
        (q.value() - truth).abs() <= q.error() + terr,
        "De = {de}: {q:?}"
    );
    diff / l.error()
}

#[test]
fn domain_edges_and_decades() {
    let mut worst: f64 = 0.0;
    let edges = [5e-324, 1e-300, 1e-8, 0.065, 1.5, 1e8, 1e150];
    let decades = (-8..=8).map(|i| 10f64.powi(i));
    for de in edges.into_iter().chain(decades) {
        worst = worst.max(check(de));
    }
    eprintln!("viscoelastic: worst |truth − value| / error = {worst:.2e}");
}

proptest! {
    #![proptest_config(crate::proptest_config(16))]

    #[test]
    fn lift_over_the_whole_de_domain(de in crate::log_uniform(1e-300, 1e150)) {
        check(de);
    }

    #[test]
    fn lift_where_the_routes_meet(de in crate::log_uniform(1e-2, 1e1)) {
        check(de);
    }
}

// ---------------------------------------------------------------------------------------
// The command line.

#[test]
fn bad_input_exits_2_naming_the_value_and_the_range() {
    for (args, value) in [
        (vec!["--de", "-1"], "-1"),
        (vec!["--de", "nan"], "nan"),
        (vec!["--de", "1e999"], "1e999"),
        (vec!["--de", "1e151"], "1e151"),
        (vec!["--de", "1e-3..1e3", "--points", "0"], "0"),
        (vec!["--de", "1", "--points", "5"], "--points"),
    ] {
        let mut a = vec!["derive", "viscoelastic"];
        a.extend(&args);
        let out = crate::asym(&a);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{a:?}: {err}");
        assert!(err.contains(value), "{a:?}: {err}");
        if args[1] != "1" {
            assert!(
                err.contains("[0, 1e150]") || err.contains("from 2 to 10000"),
                "{a:?}: {err}"
            );
        }
        assert!(!err.contains("panicked"), "{err}");
    }
}

#[test]
fn json_lift_entry_of_order_one_holds_l1() {
    let j = crate::asym_json(&["derive", "viscoelastic", "--de", "0.5", "--format", "json"]);
    assert_eq!(j["scene"], "viscoelastic");
    assert_eq!(j["parameters"]["de"], 0.5);
    let l1 = &j["series"]["lift"]["entries"][1];
    assert_eq!(l1["order"], 1);
    let truth = 0.524_900_719_847_450_2; // mpmath, 0.524900719847450229766381265199
    let (v, e) = (l1["value"].as_f64().unwrap(), l1["error"].as_f64().unwrap());
    assert!((v - truth).abs() <= e && e < 1e-12, "{l1}");
    assert_eq!(j["series"]["lift"]["entries"][0]["exact"], "0");
    // The laws are exact expressions in SymPy syntax.
    assert!(j["facts"]["small_de"]["statements"][0]["exact"]
        .as_str()
        .unwrap()
        .starts_with("3*pi/8 - 45*pi*De**2/16"));
    assert!(j["facts"]["large_de"]["statements"][0]["exact"]
        .as_str()
        .unwrap()
        .contains("(EulerGamma + log(2/De))"));
    // Every route agrees.
    for row in j["tables"]["routes"]["rows"].as_array().unwrap() {
        assert_eq!(row["agrees"], true, "{row}");
    }
}

#[test]
fn sweep_table_and_plot() {
    let dir = std::env::temp_dir().join(format!("asym-visco-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("l1.svg");
    let j = crate::asym_json(&[
        "derive",
        "viscoelastic",
        "--de",
        "1e-3..1e3",
        "--points",
        "7",
        "--plot",
        svg.to_str().unwrap(),
        "--format",
        "json",
    ]);
    let rows = j["tables"]["sweep"]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 7);
    for row in rows {
        let de = row["de"].as_f64().unwrap();
        let (v, e) = (
            row["lift"]["value"].as_f64().unwrap(),
            row["lift"]["error"].as_f64().unwrap(),
        );
        let (truth, terr) = reference(de);
        assert!((v - truth).abs() <= e + terr, "{row}");
    }
    // The small-De series is shown at the small end, the law at the large end.
    assert!(rows[0]["small"]["value"].is_number() && rows[0]["large"].is_null());
    assert!(rows[6]["large"]["value"].is_number() && rows[6]["small"].is_null());
    assert_eq!(
        j["parameters"]["de"],
        serde_json::json!({"from": 1e-3, "to": 1e3, "points": 7, "spacing": "log"})
    );
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(plot.starts_with("<svg") && plot.contains("large-De law"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn snapshots_text_and_sweep_markdown() {
    crate::masked_snapshot(
        "viscoelastic_text",
        &["derive", "viscoelastic", "--de", "1"],
    );
    crate::masked_snapshot(
        "viscoelastic_sweep_markdown",
        &[
            "derive",
            "viscoelastic",
            "--de",
            "1e-2..1e2",
            "--points",
            "5",
            "--format",
            "markdown",
        ],
    );
}

/// The derivation file, generated by the command it names.
pub(crate) const DERIVATION: (&[&str], &str) = (
    &[
        "derive",
        "viscoelastic",
        "--de",
        "1e-3..1e3",
        "--points",
        "13",
        "--format",
        "markdown",
    ],
    "derivations/viscoelastic.md",
);

#[test]
fn derivation_file_is_fresh() {
    let (args, file) = DERIVATION;
    let out = crate::asym_ok(args);
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        crate::derivations::exact_lines(&on_disk)
            == crate::derivations::exact_lines(&String::from_utf8_lossy(&out.stdout)),
        "{file} is stale: regenerate with `cargo run --release -- {} -o {file}`",
        args.join(" ")
    );
}
