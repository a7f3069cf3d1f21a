//! The sphere on a thin compressible layer (paper §10, Table 2 rows A and B): the rigid pressure
//! against the three-dimensional Reynolds equation by finite differences, the adjoint weight
//! against its construction from q and p₀, and L₁ against a Cartesian quadrature of the
//! weighted gap that shares no code with the library.

use crate::kernels::{gauss, panels};
use asym::exact::csc::PiCsc;
use asym::exact::Rational;
use asym::perturb::sphere::SphereFirstOrder;
use std::f64::consts::PI;

fn h0(n: u32, x: f64, y: f64) -> f64 {
    1.0 + (x * x + y * y).powi(n as i32)
}

fn p0(n: u32, x: f64, y: f64) -> f64 {
    6.0 * x / ((4.0 * n as f64 + 1.0) * h0(n, x, y).powi(2))
}

#[test]
fn the_rigid_pressure_solves_the_three_dimensional_reynolds_equation() {
    // ∇·(h³∇p) + 6∂ₓh = 0, by central differences of the fluxes (step d, error O(d²)).
    let d = 1e-4;
    for n in [1u32, 2, 3, 5] {
        for &(x, y) in &[
            (0.3, 0.2),
            (-0.7, 0.5),
            (1.1, -0.4),
            (0.05, 1.3),
            (2.0, 0.7),
        ] {
            let flux_x = |x: f64, y: f64| {
                let h = h0(n, x, y);
                h.powi(3) * (p0(n, x + d, y) - p0(n, x - d, y)) / (2.0 * d)
            };
            let flux_y = |x: f64, y: f64| {
                let h = h0(n, x, y);
                h.powi(3) * (p0(n, x, y + d) - p0(n, x, y - d)) / (2.0 * d)
            };
            let div = (flux_x(x + d, y) - flux_x(x - d, y)) / (2.0 * d)
                + (flux_y(x, y + d) - flux_y(x, y - d)) / (2.0 * d);
            let source = 6.0 * (h0(n, x + d, y) - h0(n, x - d, y)) / (2.0 * d);
            assert!(
                (div + source).abs() < 1e-5 * (1.0 + source.abs()),
                "n = {n}, ({x}, {y}): ∇·(h³∇p₀) = {div}, −6∂ₓh₀ = {}",
                -source
            );
        }
    }
}

#[test]
fn the_weight_is_built_from_the_adjoint_and_the_rigid_pressure() {
    // W = 3h₀²∇q·∇p₀ + 6∂ₓq with q′(r) = r/(2h₀³), ∇p₀ by central differences.
    let d = 1e-5;
    for n in [1u32, 2, 4] {
        let s = SphereFirstOrder::derive(n).unwrap();
        for &(x, y) in &[(0.4, 0.1), (0.9, -0.6), (1.5, 0.2)] {
            let r = f64::hypot(x, y);
            let h = h0(n, x, y);
            let dq = r / (2.0 * h.powi(3));
            let (qx, qy) = (dq * x / r, dq * y / r);
            let px = (p0(n, x + d, y) - p0(n, x - d, y)) / (2.0 * d);
            let py = (p0(n, x, y + d) - p0(n, x, y - d)) / (2.0 * d);
            let w = 3.0 * h * h * (qx * px + qy * py) + 6.0 * qx;
            let library = s.weight_mode(r) * x / r;
            assert!(
                (w - library).abs() < 1e-8,
                "n = {n}, ({x}, {y}): {w} vs {library}"
            );
        }
    }
}

/// ∬ W p₀ dA over the plane by tensor Gauss–Legendre on Cartesian panels (a square of half
/// width 1024; the integrand decays like r^(−8) at n = 1, so the tail is below
/// (72π/25)·1024⁻⁶/6 ≈ 8e-19).
fn cartesian_lift(n: u32) -> f64 {
    let s = SphereFirstOrder::derive(n).unwrap();
    let rule = gauss(16);
    let mut edges = vec![0.0];
    let mut e: f64 = 1.0 / 16.0;
    while e < 1024.0 {
        edges.push(e);
        e *= if e < 2.0 { 1.25 } else { 2.0 };
    }
    edges.push(1024.0);
    // The integrand is even in x and in y: four times the quadrant.
    4.0 * panels(
        &|x| {
            panels(
                &|y| {
                    let r = f64::hypot(x, y);
                    s.weight_mode(r) * x / r * p0(n, x, y)
                },
                &edges,
                &rule,
            )
        },
        &edges,
        &rule,
    )
}

#[test]
fn the_exact_lift_is_a_cartesian_quadrature_of_the_weighted_gap() {
    for n in [1u32, 2, 3, 4] {
        let exact = SphereFirstOrder::derive(n).unwrap().lift1.to_f64();
        let q = cartesian_lift(n);
        assert!(
            (q / exact - 1.0).abs() < 1e-10,
            "n = {n}: exact {exact}, quadrature {q}"
        );
    }
    // The closed forms: 12π/125 (the sphere), π/10, and 784√3π²/41067 at n = 3.
    assert_eq!(
        SphereFirstOrder::derive(1).unwrap().lift1,
        PiCsc::new(Rational::ratio(12, 125), &Rational::ratio(1, 2))
    );
    let three = SphereFirstOrder::derive(3).unwrap().lift1;
    let expected = 784.0 * 3f64.sqrt() * PI * PI / 41067.0;
    assert!((three.to_f64() / expected - 1.0).abs() < 1e-15, "{three:?}");
    assert_eq!(three.to_text(), "784√3·π²/41067");
}

#[test]
fn large_exponents_stay_finite_and_agree_with_the_direct_problem() {
    // The wall of 1 + r^(2n) steepens; r^(2n) overflows f64 beyond r ≈ 10^(308/2n).
    for n in [20u32, 100, 200] {
        let s = SphereFirstOrder::derive(n).unwrap();
        let exact = s.lift1.to_f64();
        let direct = s.direct_lift();
        assert!(exact.is_finite() && exact > 0.0);
        assert!(
            (direct.value() / exact - 1.0).abs() < 1e-12,
            "n = {n}: {exact} vs {direct:?}"
        );
    }
}

#[test]
fn derive_sphere_as_a_user_runs_it() {
    let j = crate::asym_json(&["derive", "sphere", "--format", "json"]);
    let l1 = &j["series"]["lift"]["entries"][1];
    assert_eq!(l1["exact"], "12*pi/125");
    assert_eq!(l1["value"].as_f64().unwrap(), 12.0 * PI / 125.0);
    assert_eq!(l1["error"].as_f64().unwrap(), 0.0);
    crate::asym_refuses(
        &["derive", "sphere", "--n", "0"],
        "--n accepts an integer from 1 to 200",
    );
    crate::asym_refuses(
        &["derive", "sphere", "--n", "201"],
        "--n accepts an integer from 1 to 200",
    );
    crate::asym_refuses(&["derive", "sphere", "--n", "x"], "\"x\" is not an integer");
    crate::masked_snapshot("sphere_text", &["derive", "sphere"]);
}

#[test]
fn every_response_as_a_user_runs_it() {
    // Exact where the wavenumber integral is a Gamma-function product, with the check beside.
    for (r, exact, value) in [
        ("thin-incompressible", "648*pi/875", 648.0 * PI / 875.0),
        (
            "half-space",
            "243*pi**3/25600",
            243.0 * PI.powi(3) / 25600.0,
        ),
        ("winkler", "12*pi/125", 12.0 * PI / 125.0),
    ] {
        let j = crate::asym_json(&["derive", "sphere", "--response", r, "--format", "json"]);
        let l1 = &j["series"]["lift"]["entries"][1];
        assert_eq!(l1["exact"], exact, "{r}");
        assert!(
            (l1["value"].as_f64().unwrap() / value - 1.0).abs() < 1e-15,
            "{r}"
        );
    }
    // Numeric for the layers, with its error; the bonded layer at ν = 1/2 is the incompressible one.
    let lift = |args: &[&str]| {
        let j = crate::asym_json(&[&["derive", "sphere", "--format", "json"], args].concat());
        let e = &j["series"]["lift"]["entries"][1];
        (e["value"].as_f64().unwrap(), e["error"].as_f64().unwrap())
    };
    let (inc, err) = lift(&["--response", "incompressible", "--zeta", "1"]);
    assert!(err > 0.0 && err < 1e-13 * inc);
    let (bonded, _) = lift(&["--response", "bonded-layer", "--zeta", "1", "--nu", "0.5"]);
    assert!((bonded / inc - 1.0).abs() < 1e-13);
    crate::asym_refuses(
        &["derive", "sphere", "--response", "half-space", "--n", "2"],
        "derived for the sphere (n = 1)",
    );
    crate::asym_refuses(
        &["derive", "sphere", "--response", "incompressible"],
        "need --zeta",
    );
    crate::asym_refuses(
        &[
            "derive",
            "sphere",
            "--response",
            "bonded-layer",
            "--zeta",
            "1",
        ],
        "needs --nu",
    );
    crate::asym_refuses(
        &["derive", "sphere", "--response", "winkler", "--zeta", "1"],
        "--zeta belongs to",
    );
    crate::asym_refuses(&["derive", "sphere", "--zeta", "1"], "need --response");
    crate::asym_refuses(
        &[
            "derive",
            "sphere",
            "--response",
            "bonded-layer",
            "--zeta",
            "1",
            "--nu",
            "0.6",
        ],
        "accepts a number in (-1, 0.5]",
    );
    crate::asym_refuses(
        &[
            "derive",
            "sphere",
            "--response",
            "bonded-layer",
            "--zeta",
            "1",
            "--nu",
            "0..0.5",
        ],
        "one value here",
    );
}
