//! Degenerate contacts h₀ = 1 + x^{2n}: exact first order against the paper, the thin layer,
//! a closed form in n derived by hand, and direct quadrature of the defining integrals.

use asym::exact::csc::PiCsc;
use asym::exact::Rational;
use asym::numeric::dd::{gauss_legendre, integrate, Dd};
use asym::perturb::degenerate::DegenerateFirstOrder;
use asym::perturb::ThinLayerSeries;
use std::f64::consts::PI;

fn lift1(n: i64) -> PiCsc {
    DegenerateFirstOrder::derive(n).unwrap().lift[1][0].clone()
}

#[test]
fn n_equal_1_is_the_thin_layer() {
    let d = DegenerateFirstOrder::derive(1).unwrap();
    let s = ThinLayerSeries::derive(1, |_, _| {}).unwrap();
    assert_eq!(d.flux_constant[0], s.flux_constant[0]);
    assert_eq!(d.flux_constant[1], s.flux_constant[1]);
    assert_eq!(lift1(1).to_text(), "3π/8");
    assert_eq!(d.torque[0][0].to_f64(), s.torque_over_pi[0].to_f64() * PI);
    assert_eq!(
        asym::export::formula::parts_expr(
            &asym::export::formula::Parts {
                two_n: 2,
                parts: d.pressure.parts().collect()
            },
            &asym::notation::Symbol::X
        )
        .to_text(),
        asym::export::formula::text(&s.pressure[0])
    );
}

#[test]
fn paper_values_n2_exact() {
    // 351π/(784√2) = (351/1568)·π·√2 and csc(π/4) = √2.
    assert_eq!(
        lift1(2),
        PiCsc::new(Rational::ratio(351, 1568), &Rational::ratio(1, 4))
    );
}

/// Closed forms in n, derived by hand from the same Beta integrals (independently of the
/// engine's class arithmetic):
/// L₁ = 3(5n−2)(2n−3)(4n−3)(6n−3)(8n−3) π csc(3π/2n) / (40 n⁵ (4n−1)²),
/// Γ₀ = 3(2n−3) π csc(3π/2n) / (n²(4n−1)) (the paper's formula), C₀ = 24n/(4n−1).
#[test]
fn closed_forms_in_n_match_the_engine_for_n_1_to_60() {
    for n in 1..=60i64 {
        let d = DegenerateFirstOrder::derive(n).unwrap();
        let arg = Rational::ratio(3, 2 * n);
        let l = Rational::new(
            (3 * (5 * n - 2) * (2 * n - 3) * (4 * n - 3) * (6 * n - 3) * (8 * n - 3)).into(),
            (40 * n.pow(5) * (4 * n - 1).pow(2)).into(),
        );
        assert_eq!(d.lift[1], vec![PiCsc::new(l, &arg)], "L₁, n = {n}");
        let g = Rational::ratio(3 * (2 * n - 3), n * n * (4 * n - 1));
        assert_eq!(d.torque[0], vec![PiCsc::new(g, &arg)], "Γ₀, n = {n}");
        assert_eq!(
            d.flux_constant[0],
            Rational::ratio(24 * n, 4 * n - 1),
            "C₀, n = {n}"
        );
    }
}

/// Adaptive Simpson on [a, b] to absolute tolerance `tol`.
fn simpson(f: &dyn Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> f64 {
    /// One panel: its ends and midpoint as (x, f(x)), and its Simpson estimate.
    fn rec(f: &dyn Fn(f64) -> f64, p: [(f64, f64); 3], whole: f64, tol: f64, depth: u32) -> f64 {
        let [(a, fa), (m, fm), (b, fb)] = p;
        let (lm, rm) = (0.5 * (a + m), 0.5 * (m + b));
        let (flm, frm) = (f(lm), f(rm));
        let left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
        let right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
        if depth == 0 || (left + right - whole).abs() <= 15.0 * tol {
            return left + right + (left + right - whole) / 15.0;
        }
        rec(f, [(a, fa), (lm, flm), (m, fm)], left, tol / 2.0, depth - 1)
            + rec(
                f,
                [(m, fm), (rm, frm), (b, fb)],
                right,
                tol / 2.0,
                depth - 1,
            )
    }
    let m = 0.5 * (a + b);
    let (fa, fm, fb) = (f(a), f(m), f(b));
    rec(
        f,
        [(a, fa), (m, fm), (b, fb)],
        (b - a) / 6.0 * (fa + 4.0 * fm + fb),
        tol,
        50,
    )
}

/// ∫₀^∞ by [0, 1] plus x = 1/u on (0, 1], where the wall of 1 + x^{2n} at x = 1 is resolved
/// adaptively.
fn half_line(f: &dyn Fn(f64) -> f64, tol: f64) -> f64 {
    let g = |u: f64| if u == 0.0 { 0.0 } else { f(1.0 / u) / (u * u) };
    simpson(f, 0.0, 1.0, tol) + simpson(&g, 0.0, 1.0, tol)
}

#[test]
fn first_order_confirmed_by_quadrature_including_steep_walls() {
    // p₀ = α x t², p₀′ = α((1−4n)t² + 4n t³), p₁′ = −6t³p₀ − 3t p₀p₀′ written directly from
    // the equations (the paper's p₀), evaluated in floating point; L₁ = −∫x p₁′, Γ₀ = ∫x p₀.
    for n in (1..=12).chain([25, 50]) {
        let nf = n as f64;
        let alpha = 6.0 / (4.0 * nf - 1.0);
        let t = move |x: f64| 1.0 / (1.0 + x.powi(2 * n));
        let p0 = move |x: f64| alpha * x * t(x).powi(2);
        let dp0 = move |x: f64| alpha * ((1.0 - 4.0 * nf) * t(x).powi(2) + 4.0 * nf * t(x).powi(3));
        let dp1 = move |x: f64| -6.0 * t(x).powi(3) * p0(x) - 3.0 * t(x) * p0(x) * dp0(x);
        // Both integrands are even: twice the half line.
        let l1 = -2.0 * half_line(&|x| x * dp1(x), 1e-15);
        let g0 = 2.0 * half_line(&|x| x * p0(x), 1e-15);
        let d = DegenerateFirstOrder::derive(n as i64).unwrap();
        let (el, eg) = (d.lift[1][0].to_f64(), d.torque[0][0].to_f64());
        assert!(
            (l1 - el).abs() <= 1e-12 * el.abs(),
            "n = {n}: L₁ exact {el}, quadrature {l1}"
        );
        assert!(
            (g0 - eg).abs() <= 1e-12 * eg.abs(),
            "n = {n}: Γ₀ exact {eg}, quadrature {g0}"
        );
    }
}

#[test]
fn bad_n_exits_2() {
    for bad in ["0", "-2", "2.5", "201", "x"] {
        let out = std::process::Command::new(insta_cmd::get_cargo_bin("asym"))
            .args(["derive", "degenerate", "--n", bad])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "--n {bad}: {err}");
        assert!(err.contains("from 1 to 200"), "--n {bad}: {err}");
    }
}

#[test]
fn n3_text_says_where_the_paper_differs() {
    let out = std::process::Command::new(insta_cmd::get_cargo_bin("asym"))
        .args(["derive", "degenerate", "--n", "3"])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    // The check's row (claim, ours, verdict) and its evidence: the exact value and its rounding.
    let row: Vec<&str> = text.lines().filter(|l| l.contains("L₁ ≈ 0.8859")).collect();
    assert_eq!(row.len(), 1, "{text}");
    // A slip in the paper's last digit, as the evidence says.
    assert!(row[0].trim_end().ends_with("paper slip"), "{}", row[0]);
    assert!(
        text.lines()
            .any(|l| l.contains("273π/968") && l.contains("rounds to 0.8860")),
        "{text}"
    );
}

#[test]
fn general_closed_forms_are_derived_and_print_factored() {
    let g = asym::perturb::degenerate::DegenerateGeneral::derive().unwrap();
    assert_eq!(
        g.load0.to_expr(&asym::notation::Symbol::N).to_text(),
        "24n/(4n − 1)"
    );
    assert_eq!(
        g.pressure0.to_expr(&asym::notation::Symbol::N).to_text(),
        "6/(4n − 1)"
    );
    assert_eq!(
        g.torque0.to_expr(&asym::notation::Symbol::N).to_text(),
        "3(2n − 3)/(n²(4n − 1))"
    );
    println!("{}", g.lift1.to_expr(&asym::notation::Symbol::N).to_text());
    // At each tested n, the formulas reproduce the per-n results (beyond the fitted range too).
    for n in [1i64, 2, 3, 4, 7, 12, 25, 50, 75, 200] {
        let d = DegenerateFirstOrder::derive(n).unwrap();
        let arg = Rational::ratio(3, 2 * n);
        let x = Rational::from(n);
        assert_eq!(
            d.lift[1],
            vec![PiCsc::new(g.lift1.eval(&x), &arg)],
            "L₁, n = {n}"
        );
        assert_eq!(
            d.torque[0],
            vec![PiCsc::new(g.torque0.eval(&x), &arg)],
            "Γ₀, n = {n}"
        );
        assert_eq!(d.flux_constant[0], g.load0.eval(&x), "C₀, n = {n}");
    }
}

fn to_dd(q: &Rational) -> Dd {
    let hi = q.to_f64();
    Dd::new(hi) + Dd::new((q - &Rational::from_f64_exact(hi)).to_f64())
}

/// q π csc(aπ) in double-double.
fn pi_csc_dd(a: &Rational, q: &Rational) -> Dd {
    let two = Rational::from(2);
    let mut b = a.clone();
    while b >= two {
        b = &b - &two;
    }
    let mut sign = 1.0;
    if b > Rational::one() {
        b = &b - &Rational::one();
        sign = -1.0;
    }
    if b > Rational::ratio(1, 2) {
        b = &Rational::one() - &b;
    }
    let s = (to_dd(&b) * Dd::PI).sin_small() * Dd::new(sign);
    to_dd(q) * Dd::PI / s
}

#[test]
fn first_order_confirmed_to_25_digits_by_double_double_quadrature() {
    // Gauss–Legendre in double-double (~32 digits) on panels no wider than the distance to the
    // complex poles of 1/(1 + x^{2n}) near x = 1 (about π/2n), on [0, 1] and, with x = 1/u, on
    // (0, 1] again. The integrands are written from the equations, not from the engine.
    let rule = gauss_legendre(30);
    for n in (1..=12).chain([25, 50]) {
        let d = DegenerateFirstOrder::derive(n as i64).unwrap();
        let alpha = Dd::new(6.0) / Dd::new(4.0 * n as f64 - 1.0);
        let nf = Dd::new(n as f64);
        // Integrands as functions of x and t = 1/(1 + x^{2n}); t is formed stably on each side
        // of the wall (x^{2n} overflows for x = 1/u at n = 50).
        let p0 = move |x: Dd, t: Dd| alpha * x * t.powi(2);
        let dp0 = move |t: Dd| {
            alpha * ((Dd::ONE - Dd::new(4.0) * nf) * t.powi(2) + Dd::new(4.0) * nf * t.powi(3))
        };
        let dp1 = move |x: Dd, t: Dd| {
            Dd::new(-6.0) * t.powi(3) * p0(x, t) - Dd::new(3.0) * t * p0(x, t) * dp0(t)
        };
        let panels = (2 * n as usize).max(8);
        let whole_line = |f: &dyn Fn(Dd, Dd) -> Dd| {
            let near = integrate(
                &|x: Dd| f(x, Dd::ONE / (Dd::ONE + x.powi(2 * n))),
                Dd::ZERO,
                Dd::ONE,
                panels,
                &rule,
            );
            let far = integrate(
                &|u: Dd| {
                    let y = u.powi(2 * n);
                    f(Dd::ONE / u, y / (Dd::ONE + y)) / (u * u)
                },
                Dd::ZERO,
                Dd::ONE,
                panels,
                &rule,
            );
            Dd::new(2.0) * (near + far)
        };
        let l1 = -whole_line(&|x, t| x * dp1(x, t));
        let g0 = whole_line(&|x, t| x * p0(x, t));
        // C₀ = 6∫t²/∫t³ by the same quadrature, against the engine's exact rational.
        let c0 = Dd::new(6.0) * whole_line(&|_, t| t.powi(2)) / whole_line(&|_, t| t.powi(3));
        let c0_rel = ((c0 - to_dd(&d.flux_constant[0])) / c0).abs().to_f64();
        assert!(c0_rel < 1e-25, "n = {n}: C₀ relative difference {c0_rel:e}");
        let sum =
            |v: &[(Rational, Rational)]| v.iter().fold(Dd::ZERO, |s, (a, q)| s + pi_csc_dd(a, q));
        let (el, eg) = (sum(&d.lift1_raw), sum(&d.torque0_raw));
        let rel = |x: Dd, y: Dd| ((x - y) / y).abs().to_f64();
        eprintln!(
            "n = {n}: L₁ = {:.16e} {:+.3e}; relative differences L₁ {:.1e}, Γ₀ {:.1e}",
            el.hi,
            el.lo,
            rel(l1, el),
            rel(g0, eg)
        );
        assert!(
            rel(l1, el) < 1e-25,
            "n = {n}: L₁ relative difference {:e}",
            rel(l1, el)
        );
        assert!(
            rel(g0, eg) < 1e-25,
            "n = {n}: Γ₀ relative difference {:e}",
            rel(g0, eg)
        );
    }
}

#[test]
fn higher_orders_numeric_match_the_exact_thin_layer_at_n_1() {
    // At n = 1 the exact engine gives L₃ = −2283π/2048 and C₂ = 957/160: the numeric method's
    // true error must lie inside its bound.
    let h =
        asym::numeric::degenerate::higher_orders(asym::contact::DegenerateContact::cylinder(), 128);
    let s = ThinLayerSeries::derive(3, |_, _| {}).unwrap();
    let l3 = s.lift_over_pi[3].to_f64() * PI;
    let c2 = s.flux_constant[2].to_f64();
    eprintln!("L3 {:?} exact {l3}; C2 {:?} exact {c2}", h.lift3, h.load2);
    assert!(
        (h.lift3.value() - l3).abs() <= h.lift3.error(),
        "{:?} vs {l3}",
        h.lift3
    );
    assert!(
        (h.load2.value() - c2).abs() <= h.load2.error(),
        "{:?} vs {c2}",
        h.load2
    );
    assert!(
        h.lift2.value().abs() <= h.lift2.error(),
        "L₂ vanishes: {:?}",
        h.lift2
    );
    assert!(h.lift3.error() < 1e-10 * l3.abs());
    for n in [2, 3] {
        let h = asym::numeric::degenerate::higher_orders(
            asym::contact::DegenerateContact::new(n as i64).unwrap(),
            128,
        );
        eprintln!("n = {n}: L3 {:?}, C2 {:?}", h.lift3, h.load2);
        assert!(
            h.lift3.error() < 1e-9 * h.lift3.value().abs(),
            "n = {n}: {:?}",
            h.lift3
        );
    }
}

#[test]
fn json_contract_for_n_and_general() {
    for arg in ["4", "general"] {
        let out = std::process::Command::new(insta_cmd::get_cargo_bin("asym"))
            .args(["derive", "degenerate", "--n", arg, "--format", "json"])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(0));
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["scene"], "degenerate");
        for key in ["lift", "pressure", "flux_constant", "torque"] {
            let a = v["series"][key]["entries"]
                .as_array()
                .unwrap_or_else(|| panic!("{key} for --n {arg}"));
            for (k, e) in a.iter().enumerate() {
                assert_eq!(e["order"], k);
                assert!(e["latex"].is_string() && e["error"].is_number());
            }
        }
        // L₁ is exact in both; numeric entries have "exact": null and a method.
        assert!(v["series"]["lift"]["entries"][1]["exact"]
            .as_str()
            .unwrap()
            .contains("pi"));
        if arg == "4" {
            assert!(v["series"]["lift"]["entries"][3]["exact"].is_null());
            assert!(v["series"]["lift"]["entries"][3]["method"]
                .as_str()
                .unwrap()
                .contains("spectral"));
            assert!(v["series"]["lift"]["entries"][3]["error"].as_f64().unwrap() > 0.0);
        }
    }
}

/// Whether `v` (a double-double) rounds to `f64` unambiguously: not within `tol` relative of
/// a midpoint between two neighbouring `f64`s.
fn rounds_unambiguously(v: Dd, tol: f64) -> bool {
    let r = v.to_f64();
    let ulp = (r.abs() * f64::EPSILON).max(f64::MIN_POSITIVE);
    let off = (v - Dd::new(r)).to_f64().abs();
    (0.5 * ulp - off).abs() > tol * r.abs()
}

#[test]
fn exact_values_print_as_their_correctly_rounded_f64_for_every_n() {
    // The `value` of an exact result has error 0, so it must be the nearest f64 of the exact
    // number: checked against this file's own double-double reduction of q π csc(aπ) (from
    // the unreduced terms, independent of the canonical forms), for every accepted n.
    let mut checked = 0;
    for n in 1..=200i64 {
        let d = DegenerateFirstOrder::derive(n).unwrap();
        let sum =
            |v: &[(Rational, Rational)]| v.iter().fold(Dd::ZERO, |s, (a, q)| s + pi_csc_dd(a, q));
        for (exact, raw) in [(&d.lift[1], &d.lift1_raw), (&d.torque[0], &d.torque0_raw)] {
            let [c] = exact.as_slice() else {
                panic!("n = {n}: one constant expected, got {exact:?}")
            };
            let reference = sum(raw);
            if rounds_unambiguously(reference, 1e-28) {
                assert_eq!(
                    c.to_f64(),
                    reference.to_f64(),
                    "n = {n}: {c:?} is not the nearest f64 of {reference:?}"
                );
                checked += 1;
            }
        }
    }
    assert!(checked >= 395, "only {checked} of 400 were unambiguous");
}
