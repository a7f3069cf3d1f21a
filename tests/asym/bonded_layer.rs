//! The bonded compressible layer: its closed-form symbol against a direct solve of Navier's
//! equations, its lift C_b(ζ, ν) against an independent quadrature of that direct solve, and
//! its three limits (incompressible at ν = 1/2, Winkler for thin layers, half-space for thick
//! ones), at the extremes of both parameters.

use crate::kernels::{gauss, panels};
use asym::exact::Rational;
use asym::numeric::elastic_layer::surface_compliance;
use asym::response::bonded_layer::{
    compliance_ratio, crossover, one_minus_compliance_ratio, thick_expansion, thin_series,
    BelowDoubleRange, BondedLayer,
};
use asym::response::IncompressibleLayer;
use std::f64::consts::PI;

const HALF_SPACE: f64 = 3.0 * PI * PI / 8.0;

fn layer(zeta: f64, nu: f64) -> BondedLayer {
    BondedLayer::new(zeta, nu).unwrap()
}

/// The closed-form compliance −W(0)G/(p̂H) = (1 − ν)F(2kH)/(kH).
fn closed_form(k_h: f64, nu: f64) -> f64 {
    (1.0 - nu) * compliance_ratio(2.0 * k_h, 1.0 - 2.0 * nu) / k_h
}

#[test]
fn the_symbol_is_the_direct_solution_of_navier_equations() {
    // Chebyshev collocation of the displacement equations, converged in the number of nodes,
    // against the closed form, from long waves (uniaxial strain) to short ones (half-space).
    let mut worst: f64 = 0.0;
    for nu in [-0.9f64, -0.3, 0.0, 0.25, 0.3, 0.45, 0.49] {
        for k_h in [1e-3, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0] {
            // 32 intervals resolve e^{±kz} for kH ≤ 10 to 1e-20; what is left is the rounding
            // of the N⁴-conditioned second-derivative matrix (measured up to 2e-11), times
            // λ/G = 2ν/(1 − 2ν) as ν → 1/2 (the displacement form's locking).
            let tol = 1e-10 * (1.0 + 2.0 * nu.abs() / (1.0 - 2.0 * nu));
            let direct = surface_compliance(k_h, nu, 32);
            let finer = surface_compliance(k_h, nu, 40);
            let exact = closed_form(k_h, nu);
            assert!(
                (direct - finer).abs() < tol * exact,
                "not converged at ν = {nu}, kH = {k_h}"
            );
            let rel = (direct / exact - 1.0).abs();
            worst = worst.max(rel);
            assert!(
                rel < tol,
                "ν = {nu}, kH = {k_h}: direct {direct} vs closed form {exact}"
            );
        }
    }
    eprintln!("worst relative difference, collocation against the closed form: {worst:.1e}");
}

/// C_b = (π/2)∫k⁴e^{−2k}K̂ dk with K̂ = (2π/k)·[compliance in units (1 − ν)/(Gk)] from the
/// collocation solve, by the tests' own Gauss–Legendre on panels doubling from 1/(16ζ).
fn lift_from_direct_solve(zeta: f64, nu: f64) -> f64 {
    let rule = gauss(24);
    let mut edges = vec![0.0];
    let mut e = (1.0 / (16.0 * zeta)).min(0.05);
    while e < 40.0 {
        edges.push(e);
        e *= 2.0;
    }
    edges.push(40.0);
    // K̂(k) = 2π F(2ζk)/k and F(2kH) = kH·compliance/(1 − ν), with kH = ζk in the scaled units.
    let symbol = |k: f64| {
        let k_h = zeta * k;
        let f = k_h * surface_compliance(k_h, nu, 32) / (1.0 - nu);
        2.0 * PI * f / k
    };
    0.5 * PI * panels(&|k| k.powi(4) * (-2.0 * k).exp() * symbol(k), &edges, &rule)
}

#[test]
fn the_lift_coefficient_agrees_with_a_quadrature_of_the_direct_solve() {
    for (zeta, nu) in [
        (0.05, 0.3),
        (0.3, 0.0),
        (1.0, 0.3),
        (1.0, 0.45),
        (3.0, -0.5),
    ] {
        let c = layer(zeta, nu).lift_coefficient();
        let direct = lift_from_direct_solve(zeta, nu);
        let diff = (c.value() - direct).abs();
        assert!(
            diff < 1e-10 * c.value(),
            "ζ = {zeta}, ν = {nu}: {c:?} vs direct {direct}"
        );
        assert!(c.error() < 1e-12 * c.value(), "ζ = {zeta}, ν = {nu}: {c:?}");
    }
}

#[test]
fn at_one_half_it_is_the_incompressible_layer_at_every_thickness() {
    // Two implementations (F at c = 0 against φ), agreeing to 1e-12 from ζ = 1e-3 to 1e3.
    let mut zeta = 1e-3;
    while zeta <= 1e3 * 1.0001 {
        let b = layer(zeta, 0.5).lift_coefficient();
        let i = IncompressibleLayer::new(zeta).unwrap().lift_coefficient();
        let rel = (b.value() / i.value() - 1.0).abs();
        assert!(
            rel < 1e-12,
            "ζ = {zeta}: bonded {b:?} vs incompressible {i:?}"
        );
        zeta *= 10f64.powf(0.25);
    }
    // The thin series at ν = 1/2 is the incompressible one: no Winkler term, then 15/4, −189/2.
    let a = thin_series(&Rational::ratio(1, 2), 3);
    assert_eq!(a[0], Rational::zero());
    assert_eq!(a[1], Rational::ratio(15, 4));
    assert_eq!(a[2], Rational::ratio(-189, 2));
    assert_eq!(crossover(&Rational::ratio(1, 2)), None);
}

#[test]
fn thin_compressible_layers_are_the_winkler_layer() {
    // a₀π²ζ = (3π²/8)(1 − 2ν)ζ/(1 − ν)², exactly; e.g. ν = 3/10 gives 15/49.
    assert_eq!(
        thin_series(&Rational::ratio(3, 10), 1)[0],
        Rational::ratio(15, 49)
    );
    assert_eq!(thin_series(&Rational::zero(), 1)[0], Rational::ratio(3, 8));
    for (num, den) in [(-9, 10), (-1, 2), (0, 1), (3, 10), (9, 20), (49, 100)] {
        let nu = Rational::ratio(num, den);
        let v = nu.to_f64();
        let a = thin_series(&nu, 3);
        let expected = Rational::ratio(3, 8) * (Rational::one() - Rational::from(2) * nu.clone())
            / ((Rational::one() - nu.clone()) * (Rational::one() - nu.clone()));
        assert_eq!(a[0], expected, "ν = {nu}");
        // Below the crossover the series is the coefficient to its next term's size.
        let zx = crossover(&nu).unwrap();
        for zeta in [1e-4 * zx, 1e-2 * zx] {
            let c = layer(zeta, v).lift_coefficient().value();
            let two = PI * PI * (a[0].to_f64() * zeta + a[1].to_f64() * zeta.powi(3));
            // At ν = 0 the ζ³ term vanishes (a₁ = 0) and the crossover is set by ζ⁵.
            if num == 0 {
                assert_eq!(a[1], Rational::zero());
            }
            let next = PI * PI * a[2].to_f64().abs() * zeta.powi(5);
            assert!(
                (c - two).abs() <= 2.0 * next + 1e-14 * c,
                "ν = {nu}, ζ = {zeta}: {c} vs {two} (next term {next:e})"
            );
        }
    }
}

#[test]
fn the_crossover_is_where_compressibility_stops_mattering() {
    // ζ× = √(a₀/|a₁|) → √(2(1 − 2ν)/5) as ν → 1/2 (a₀ ≈ 3c/2, a₁ ≈ 15/4); at ν = 0.49
    // (c = 1 − 2ν = 0.02), ζ× ≈ 0.089.
    let nu = Rational::ratio(49, 100);
    let zx = crossover(&nu).unwrap();
    assert!((zx / (0.4f64 * 0.02).sqrt() - 1.0).abs() < 0.05, "{zx}");
    let closer = crossover(&Rational::ratio(4999, 10_000)).unwrap();
    assert!(
        (closer / (0.4f64 * 2e-4).sqrt() - 1.0).abs() < 1e-3,
        "{closer}"
    );
    // Well below ζ×, C_b is the Winkler law; well above (still thin), the incompressible one.
    let winkler = |z: f64| PI * PI * thin_series(&nu, 1)[0].to_f64() * z;
    let c = |z: f64| layer(z, 0.49).lift_coefficient().value();
    assert!((c(zx / 100.0) / winkler(zx / 100.0) - 1.0).abs() < 1e-3);
    let incompressible = |z: f64| {
        IncompressibleLayer::new(z)
            .unwrap()
            .lift_coefficient()
            .value()
    };
    let z = 0.5;
    assert!(z > 5.0 * zx);
    assert!((c(z) / incompressible(z) - 1.0).abs() < 0.1);
}

#[test]
fn thick_layers_are_the_half_space() {
    for nu in [-0.9, 0.0, 0.3, 0.5] {
        let c = 1.0 - 2.0 * nu;
        for zeta in [100.0, 300.0, 1e3] {
            let b = layer(zeta, nu).lift_coefficient();
            let law = thick_expansion(zeta, c, 2);
            assert!(
                (b.value() - law).abs() < 1e-12 + 1e-3 * (HALF_SPACE - law),
                "ν = {nu}, ζ = {zeta}: {b:?} vs the thick law {law}"
            );
            assert!(b.value() < HALF_SPACE);
        }
        let far = layer(1e8, nu).lift_coefficient();
        assert!((far.value() - HALF_SPACE).abs() < 1e-13, "{far:?}");
    }
}

#[test]
fn the_dimensional_thin_limit_is_the_winkler_layer_of_section_3() {
    // η_b K̂ → η_b π(1 − 2ν)ζ/(1 − ν)² must be §3's η = √2 μV H_l R^{1/2}/((λ + 2G) h₀^{5/2}),
    // with η_b = (1 − ν)μVR/(πG h₀²) and ζ = H_l/√(2h₀R). Arbitrary SI inputs.
    let (mu, v, r, h0, hl, g, nu): (f64, f64, f64, f64, f64, f64, f64) =
        (2.0e-3, 0.03, 0.011, 7e-6, 3e-6, 4.0e5, 0.3);
    let lambda = 2.0 * nu * g / (1.0 - 2.0 * nu);
    let zeta = hl / (2.0 * h0 * r).sqrt();
    let eta_b = (1.0 - nu) * mu * v * r / (PI * g * h0 * h0);
    let thin = eta_b * PI * (1.0 - 2.0 * nu) * zeta / ((1.0 - nu) * (1.0 - nu));
    let winkler = 2f64.sqrt() * mu * v * hl * r.sqrt() / ((lambda + 2.0 * g) * h0.powf(2.5));
    assert!((thin / winkler - 1.0).abs() < 1e-14, "{thin} vs {winkler}");
}

#[test]
fn the_ratio_neither_overflows_nor_cancels() {
    // Against a direct evaluation where that is safe, the whole range of s and of c.
    for c in [0.0, 1e-12, 0.4, 1.0, 2.999] {
        let kappa = 1.0 + 2.0 * c;
        for s in [1e-3f64, 0.5, 1.9, 2.1, 10.0, 300.0] {
            let direct = (kappa * s.sinh() - s)
                / (kappa * s.cosh() + s * s / 2.0 + (1.0 + kappa * kappa) / 2.0);
            let got = compliance_ratio(s, c);
            // The direct form cancels for small s when c ≈ 0: compare only where it does not.
            if s > 0.4 || c > 0.1 {
                assert!(
                    (got / direct - 1.0).abs() < 1e-13,
                    "s = {s}, c = {c}: {got} vs {direct}"
                );
            }
            let complement = one_minus_compliance_ratio(s, c);
            assert!((got + complement - 1.0).abs() < 1e-15, "s = {s}, c = {c}");
        }
        // The series side of s = 2 agrees with the scaled side.
        let (below, above) = (compliance_ratio(2.0 - 1e-12, c), compliance_ratio(2.0, c));
        assert!((below / above - 1.0).abs() < 1e-11);
        for s in [749.0, 750.0, 1e10, 1e300, f64::MAX] {
            assert!(compliance_ratio(s, c).is_finite() && compliance_ratio(s, c) <= 1.0);
            assert!(one_minus_compliance_ratio(s, c) >= 0.0);
        }
        // Tiny c: F/s keeps c/(1 + c)² to full precision, no cancellation.
        let s = 1e-9;
        let f = compliance_ratio(s, c);
        let expected =
            c / ((1.0 + c) * (1.0 + c)) * s + s.powi(3) / 12.0 * if c == 0.0 { 1.0 } else { 0.0 };
        if c <= 1e-12 {
            assert!(
                f > 0.0 && (f - expected).abs() <= 1e-6 * expected.abs().max(1e-300),
                "{f} vs {expected}"
            );
        }
    }
}

#[test]
fn every_layer_lies_between_zero_and_the_half_space() {
    // 0 ≤ F ≤ 1 gives 0 < C_b ≤ 3π²/8; C_b grows with ζ (a thicker layer is softer).
    for nu in [-0.999999, -0.5, 0.0, 0.3, 0.49, 0.499999999, 0.5] {
        let mut last = 0.0;
        for e in -30..=30 {
            let zeta = 10f64.powf(e as f64 / 5.0);
            let c = layer(zeta, nu).lift_coefficient();
            assert!(
                c.value() > 0.0 && c.value() <= HALF_SPACE * (1.0 + 4.0 * f64::EPSILON),
                "ν = {nu}, ζ = {zeta}: {c:?}"
            );
            // Increasing, to rounding where it saturates at the half-space.
            assert!(
                c.value() >= last * (1.0 - 4.0 * f64::EPSILON),
                "ν = {nu}, ζ = {zeta}: not increasing"
            );
            assert!(c.relative_error() < 1e-12, "ν = {nu}, ζ = {zeta}: {c:?}");
            last = c.value();
        }
    }
}

#[test]
fn a_ratio_typed_near_one_half_keeps_its_compressibility() {
    // 0.49999999999999999 rounds to 0.5 in f64; from the exact decimal 1 − 2ν = 2e-17.
    let nu = Rational::new(
        49_999_999_999_999_999i64.into(),
        100_000_000_000_000_000i64.into(),
    );
    let exact = BondedLayer::with_exact_ratio(1e-12, &nu).unwrap();
    assert_eq!(exact.nu(), 0.5);
    assert!((exact.compressibility() / 2e-17 - 1.0).abs() < 1e-15);
    // At ζ = 1e-12 the Winkler term (3π²/8)·2e-17·1e-12/(1/4) = 7.4e-29 exceeds the ζ³ one (3.7e-35).
    let c = exact.lift_coefficient().value();
    let expected = PI * PI * (3.0 / 8.0 * 2e-17 * 1e-12 * 4.0 + 15.0 / 4.0 * 1e-36);
    assert!((c / expected - 1.0).abs() < 1e-9, "{c} vs {expected}");
    // Outside (−1, 1/2], decided exactly.
    let above = Rational::new(
        50_000_000_000_000_001i64.into(),
        100_000_000_000_000_000i64.into(),
    );
    let e = BondedLayer::with_exact_ratio(1.0, &above).unwrap_err();
    assert!(
        e.to_string().contains("accepts a number in (-1, 0.5]"),
        "{e}"
    );
    assert!(BondedLayer::with_exact_ratio(1.0, &Rational::from(-1)).is_err());
    assert!(BondedLayer::new(1.0, 0.5000000000000001).is_err());
    assert!(BondedLayer::new(1.0, -1.0).is_err());
    assert!(BondedLayer::new(0.0, 0.3).is_err());
}

#[test]
fn the_thinnest_layers_are_refused_with_the_reason() {
    let ok = layer(1e-100, 0.5).checked_lift_coefficient().unwrap();
    assert!((ok.value() / (15.0 * PI * PI / 4.0 * 1e-300) - 1.0).abs() < 1e-9);
    // C_b(1e-301, 0.3) ≈ (15π²/49)·1e-301 = 3e-301 < 1e-300.
    let small = layer(1e-301, 0.3).checked_lift_coefficient();
    let BelowDoubleRange { value, .. } = small.unwrap_err();
    assert!(value < 1e-300 && value > 2e-301, "{value:e}");
    let compressible = layer(1e-250, 0.3).checked_lift_coefficient().unwrap();
    let expected = PI * PI * 15.0 / 49.0 * 1e-250;
    assert!((compressible.value() / expected - 1.0).abs() < 1e-12);
}

// ---------------------------------------------------------------------------------------
// The command, as a user runs it.

#[test]
fn derive_bonded_layer_reports_the_exact_thin_coefficients_of_the_typed_ratio() {
    let j = crate::asym_json(&[
        "derive",
        "bonded-layer",
        "--zeta",
        "0.5",
        "--nu",
        "0.3",
        "--format",
        "json",
    ]);
    let lift = &j["series"]["lift"]["entries"][1];
    let c = layer(0.5, 0.3).lift_coefficient();
    assert_eq!(lift["value"].as_f64().unwrap(), c.value());
    assert_eq!(lift["error_kind"], "estimate");
    let text = String::from_utf8_lossy(
        &crate::asym_ok(&["derive", "bonded-layer", "--zeta", "0.5", "--nu", "0.3"]).stdout,
    )
    .to_string();
    // ν = 3/10 exactly: a₀ = 15/49 and a₁ = 225/1372.
    assert!(text.contains("15π²ζ/49 + 225π²ζ³/1372"), "{text}");
    assert_eq!(
        thin_series(&Rational::ratio(3, 10), 2)[1],
        Rational::ratio(225, 1372)
    );
}

#[test]
fn derive_bonded_layer_refuses_bad_input_with_the_range() {
    for (v, says) in [
        ("0.6", "0.6 is out of range: --nu (Poisson ratio ν of the layer) accepts a number in (-1, 0.5]"),
        ("-1", "accepts a number in (-1, 0.5]"),
        ("0.50000000000000001", "0.50000000000000001 is out of range"),
        ("abc", "\"abc\" is not a number"),
        ("nan", "nan is not finite"),
        ("0.5..0.1", "is reversed"),
    ] {
        crate::asym_refuses(&["derive", "bonded-layer", "--zeta", "1", "--nu", v], says);
    }
    crate::asym_refuses(
        &["derive", "bonded-layer", "--zeta", "0", "--nu", "0.3"],
        "--zeta",
    );
    crate::asym_refuses(&["derive", "bonded-layer", "--zeta", "1"], "--nu");
    crate::asym_refuses(
        &[
            "derive",
            "bonded-layer",
            "--zeta",
            "1",
            "--nu",
            "0.3",
            "--points",
            "5",
        ],
        "--points and --plot need a range",
    );
    // Too thin for double precision: exit 1 with the reason, no number.
    let out = crate::asym(&["derive", "bonded-layer", "--zeta", "1e-305", "--nu", "0.3"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("below 1e-300") && !err.contains("panicked"),
        "{err}"
    );
    assert!(out.stdout.is_empty());
}

#[test]
fn a_sweep_over_the_plane_tabulates_every_pair_and_plots_one_curve_per_ratio() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("b.svg");
    let svg_arg = svg.to_str().unwrap();
    let j = crate::asym_json(&[
        "derive",
        "bonded-layer",
        "--zeta",
        "1e-2..1e2",
        "--nu",
        "0..0.5",
        "--points",
        "3",
        "--plot",
        svg_arg,
        "--format",
        "json",
    ]);
    let rows = j["tables"]["sweep"]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 9);
    for row in rows {
        let (z, nu, c) = (
            row["zeta"].as_f64().unwrap(),
            row["nu"].as_f64().unwrap(),
            row["C_b"]["value"].as_f64().unwrap(),
        );
        assert_eq!(
            c,
            layer(z, nu).lift_coefficient().value(),
            "ζ = {z}, ν = {nu}"
        );
        assert!(row["C_b"]["error"].as_f64().unwrap() < 1e-12 * c);
    }
    let drawn = std::fs::read_to_string(&svg).unwrap();
    for label in ["ν = 0", "ν = 0.25", "ν = 0.5", "half-space"] {
        assert!(drawn.contains(label), "{label}");
    }
    // ν alone: C_b against ν on linear axes.
    let j = crate::asym_json(&[
        "derive",
        "bonded-layer",
        "--zeta",
        "1",
        "--nu",
        "-0.9..0.5",
        "--points",
        "8",
        "--format",
        "json",
    ]);
    let rows = j["tables"]["sweep"]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 8);
    // At a fixed shear modulus a more compressible layer is softer and lifts more: the lift
    // ∝ (1 − ν)C_b falls as ν rises. C_b alone (in units of the ν-dependent softness) does
    // not: at ζ = 1 it peaks near ν ≈ 0.1.
    let lift: Vec<f64> = rows
        .iter()
        .map(|r| (1.0 - r["nu"].as_f64().unwrap()) * r["C_b"]["value"].as_f64().unwrap())
        .collect();
    assert!(lift.windows(2).all(|w| w[1] < w[0]), "{lift:?}");
    let c: Vec<f64> = rows
        .iter()
        .map(|r| r["C_b"]["value"].as_f64().unwrap())
        .collect();
    assert!(c[3] > c[0] && c[3] > c[7], "{c:?}");
}

#[test]
fn bonded_layer_text_and_sweep_markdown() {
    crate::masked_snapshot(
        "bonded_layer_text",
        &["derive", "bonded-layer", "--zeta", "0.5", "--nu", "0.3"],
    );
    crate::masked_snapshot(
        "bonded_layer_sweep_markdown",
        &[
            "derive",
            "bonded-layer",
            "--zeta",
            "1e-2..1e2",
            "--nu",
            "0..0.5",
            "--points",
            "3",
            "--format",
            "markdown",
        ],
    );
}

// ---------------------------------------------------------------------------------------
// The whole domain, at random: every accepted (ζ, ν) gives a value right to its estimate or
// the refusal with its reason.

proptest::proptest! {
    #![proptest_config(crate::proptest_config(64))]

    #[test]
    fn every_accepted_layer_is_bounded_and_honest_or_refused(
        zeta in crate::log_uniform(5e-324, f64::MAX),
        nu in -0.999_999f64..=0.5,
    ) {
        let l = layer(zeta, nu);
        match l.checked_lift_coefficient() {
            Ok(c) => {
                // 0 < C_b ≤ 3π²/8, its error small and relative.
                proptest::prop_assert!(c.value() > 0.0 && c.value() <= HALF_SPACE * (1.0 + 4.0 * f64::EPSILON), "ζ = {zeta}, ν = {nu}: {c:?}");
                proptest::prop_assert!(c.relative_error() < 1e-12, "ζ = {zeta}, ν = {nu}: {c:?}");
                // Between its thin law (two positive-or-not terms, within their next term) and
                // the half-space: for thin layers the series, for thick ones the thick law.
                let nu_q = Rational::from_f64_exact(nu);
                let a = thin_series(&nu_q, 3);
                let series = PI * PI * (a[0].to_f64() * zeta + a[1].to_f64() * zeta.powi(3));
                if zeta < 1e-3 && series.is_normal() {
                    let next = PI * PI * a[2].to_f64().abs() * zeta.powi(5);
                    proptest::prop_assert!((c.value() - series).abs() <= 2.0 * next + 1e-13 * c.value(), "ζ = {zeta}, ν = {nu}: {c:?} vs {series}");
                }
                if zeta > 1e3 {
                    let law = thick_expansion(zeta, 1.0 - 2.0 * nu, 2);
                    proptest::prop_assert!((c.value() - law).abs() < 1e-12 + 1e-3 * (HALF_SPACE - law), "ζ = {zeta}, ν = {nu}: {c:?} vs {law}");
                }
            }
            Err(e) => {
                // Refused only where the value is below 1e-300, and saying so.
                proptest::prop_assert!(e.value < 1e-300, "ζ = {zeta}, ν = {nu}: {e}");
                proptest::prop_assert!(e.to_string().contains("below 1e-300"));
            }
        }
    }
}
