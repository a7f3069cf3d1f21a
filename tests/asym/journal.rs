//! The journal bearing (paper §9): exact rigid and first-order forces, the exact
//! small-eccentricity series, and the Fourier-spectral numerics, each against the others.

use asym::exact::{Integer, Rational};
use asym::numeric::dd::Dd;
use asym::numeric::journal::{solve, JournalNumericError, JournalParams};
use asym::perturb::journal::*;
use std::f64::consts::PI;

/// The eccentricities of the issue, and the near-contact extreme.
const ECCENTRICITIES: [f64; 7] = [1e-3, 0.053, 0.3, 0.7, 0.9, 0.99, 0.999];

fn bearing() -> JournalBearing {
    JournalBearing::derive().unwrap()
}

/// Trapezoid rule on a period: exact to rounding for analytic periodic integrands once the
/// nodes resolve the pole distance arccosh(1/ε).
fn periodic_integral(f: impl Fn(f64) -> f64, n: usize) -> f64 {
    (0..n)
        .map(|j| f(2.0 * PI * j as f64 / n as f64))
        .sum::<f64>()
        * 2.0
        * PI
        / n as f64
}

#[test]
fn gap_integrals_match_quadrature() {
    for &e in &ECCENTRICITIES {
        for m in 0..=8u32 {
            let exact = gap_integral(m).eval(e);
            let q = periodic_integral(|t| (1.0 + e * t.cos()).powi(-(m as i32)), 1 << 15);
            assert!(
                (exact - q).abs() <= 1e-12 * exact,
                "I_{m}({e}): {exact} vs {q}"
            );
            // J₁ = 2π(1 − 1/√(1 − ε²))/ε mixes root parities: outside the class.
            if m >= 2 {
                let exact = gap_cos_integral(m).unwrap().eval(e);
                let q =
                    periodic_integral(|t| t.cos() * (1.0 + e * t.cos()).powi(-(m as i32)), 1 << 15);
                let scale = gap_integral(m).eval(e);
                assert!(
                    (exact - q).abs() <= 1e-12 * scale,
                    "J_{m}({e}): {exact} vs {q}"
                );
            }
        }
    }
}

#[test]
fn closed_forms_are_the_sommerfeld_load_and_the_elastic_lift() {
    let j = bearing();
    let v = &asym::notation::Symbol::new(
        "εx",
        "\\varepsilon_x",
        "epsilon_x",
        "horizontal eccentricity",
    );
    let sympy = |f: &EccentricityFunction| f.to_expr(v).to_sympy();
    assert_eq!(
        sympy(&j.load_constant[0]),
        "12*(1 - epsilon_x**2)/(2 + epsilon_x**2)"
    );
    assert_eq!(
        sympy(j.sommerfeld_force()),
        "12*pi*epsilon_x/((2 + epsilon_x**2)*sqrt(1 - epsilon_x**2))"
    );
    assert_eq!(
        sympy(j.lift_coefficient()),
        "36*pi*epsilon_x*(4 - epsilon_x**2)/((2 + epsilon_x**2)**2*(1 - epsilon_x**2)**(7/2))"
    );
    assert!(j.force_x[0].is_zero() && j.force_z[1].is_zero() && j.load_constant[1].is_zero());
}

/// The closed forms (Legendre integrals + the adjoint identity) against the exact double
/// series (trigonometric polynomials over Q, forces read off the pressure): every
/// coefficient equal, exactly.
#[test]
fn closed_forms_equal_the_exact_eccentricity_series() {
    const K: usize = 24;
    let j = bearing();
    let s = SmallEccentricitySeries::derive(K, 1);
    assert_eq!(j.load_constant[0].taylor(K).unwrap(), s.load[0]);
    assert_eq!(j.sommerfeld_force().taylor(K).unwrap(), s.force_z[0]);
    assert_eq!(j.lift_coefficient().taylor(K).unwrap(), s.force_x[1]);
    assert!(s.force_x[0].iter().all(Rational::is_zero));
    assert!(s.force_z[1].iter().all(Rational::is_zero));
    assert!(s.load[1].iter().all(Rational::is_zero));
    // Leading terms: C_j = 36π ε + 81π ε³ + …, F_z = 6π ε + …
    assert_eq!(s.force_x[1][1], Rational::from(36));
    assert_eq!(s.force_x[1][3], Rational::from(81));
    assert_eq!(s.force_z[0][1], Rational::from(6));
}

#[test]
fn rigid_pressure_solves_reynolds_with_zero_mean() {
    let j = bearing();
    for &e in &[0.053, 0.5, 0.9] {
        let c0 = j.load_constant[0].eval(e);
        let mean = periodic_integral(|t| rigid_pressure(e, t), 4096);
        assert!(mean.abs() < 1e-12, "∫p₀ = {mean}");
        for k in 0..50 {
            let t = 2.0 * PI * k as f64 / 50.0 + 0.01;
            let dt = 1e-5;
            let fd = (rigid_pressure(e, t + dt) - rigid_pressure(e, t - dt)) / (2.0 * dt);
            let h = 1.0 + e * t.cos();
            let want = c0 / h.powi(3) - 6.0 / (h * h);
            assert!(
                (fd - want).abs() < 1e-6 * (1.0 + want.abs()),
                "p₀'({t}) at ε = {e}"
            );
        }
        let fz = -periodic_integral(|t| rigid_pressure(e, t) * t.sin(), 4096);
        let exact = j.sommerfeld_force().eval(e);
        assert!((fz - exact).abs() < 1e-12 * exact);
    }
}

fn dd_rel(a: f64, b: Dd) -> f64 {
    (Dd::new(a) - b).abs().to_f64() / b.abs().to_f64()
}

/// Two methods sharing no code path: the spectral numerics (forces read off the computed
/// pressure) against the closed forms evaluated in double-double.
#[test]
fn spectral_numerics_agree_with_the_closed_forms_up_to_contact() {
    let j = bearing();
    for &e in &ECCENTRICITIES {
        let r = solve(e, 0.0, &JournalParams::default()).unwrap();
        for (num, exact) in [
            (&r.force_x[1], j.lift_coefficient()),
            (&r.force_z[0], j.sommerfeld_force()),
            (&r.load[0], &j.load_constant[0]),
        ] {
            let x = exact.eval_dd(Dd::new(e));
            let err = (Dd::new(num.value()) - x).abs().to_f64();
            assert!(
                err <= num.error(),
                "ε = {e}: {} vs {x:?}, bound {}",
                num.value(),
                num.error()
            );
            assert!(
                num.error() <= 1e-9 * x.abs().to_f64(),
                "ε = {e}: bound {} too loose",
                num.error()
            );
        }
        // Zero by the η-parity: within their bounds, and the bounds small against the scale.
        for z in [&r.force_x[0], &r.force_z[1], &r.force_x[2], &r.force_z[3]] {
            assert!(
                z.value().abs() <= z.error(),
                "ε = {e}: {} not within {}",
                z.value(),
                z.error()
            );
        }
        assert!(
            dd_rel(
                r.force_x[1].value(),
                j.lift_coefficient().eval_dd(Dd::new(e))
            ) < 1e-12
        );
    }
}

/// Higher orders: the numerics against partial sums of the exact ε-series, where the
/// series converges fast.
#[test]
fn higher_orders_agree_with_the_exact_series_at_small_eccentricity() {
    let s = SmallEccentricitySeries::derive(17, 3);
    for &e in &[1e-3, 0.053] {
        let r = solve(e, 0.0, &JournalParams::default()).unwrap();
        let sum = |c: &[Rational], pi: bool| -> f64 {
            let v: f64 = c
                .iter()
                .enumerate()
                .map(|(n, q)| q.to_f64() * e.powi(n as i32))
                .sum();
            if pi {
                PI * v
            } else {
                v
            }
        };
        for (num, series, pi) in [
            (&r.force_z[2], &s.force_z[2], true),
            (&r.force_x[3], &s.force_x[3], true),
            (&r.load[2], &s.load[2], false),
            (&r.load[3], &s.load[3], false),
        ] {
            let v = sum(series, pi);
            // Truncation after ε¹⁷ is below 1e-16 relative here.
            assert!(
                (num.value() - v).abs() <= num.error() + 1e-13 * v.abs(),
                "ε = {e}: {} vs {v}",
                num.value()
            );
        }
    }
    assert_eq!(s.force_z[2][1], Rational::from(-216));
    assert_eq!(s.force_x[3][1], Rational::from(-1296));
}

/// The problem is rotation invariant: at (εx, εz) the force is the εz = 0 force turned by
/// φ = atan2(εz, εx). The numerics do not rotate; they solve the tilted gap as given.
#[test]
fn tilted_eccentricity_is_the_rotated_problem() {
    let j = bearing();
    let (ex, ez): (f64, f64) = (0.6, -0.5);
    let (e, phi) = ((ex * ex + ez * ez).sqrt(), f64::atan2(ez, ex));
    let r = solve(ex, ez, &JournalParams::default()).unwrap();
    let (fr0, ft0) = (0.0, j.sommerfeld_force().eval(e));
    let (fr1, ft1) = (j.lift_coefficient().eval(e), 0.0);
    for (k, (fr, ft)) in [(fr0, ft0), (fr1, ft1)].into_iter().enumerate() {
        let fx = fr * phi.cos() - ft * phi.sin();
        let fz = fr * phi.sin() + ft * phi.cos();
        let scale = fr.abs() + ft.abs();
        assert!((r.force_x[k].value() - fx).abs() <= r.force_x[k].error() + 1e-13 * scale);
        assert!((r.force_z[k].value() - fz).abs() <= r.force_z[k].error() + 1e-13 * scale);
    }
}

/// Paper §9: "L_z = 1, ε_x = 0.053". The exact root, to 30 digits, and the load at 0.053.
#[test]
fn unit_sommerfeld_load_eccentricity() {
    let j = bearing();
    let root = eccentricity_for(j.sommerfeld_force(), 1.0);
    assert!(
        (j.sommerfeld_force().eval_dd(root) - Dd::ONE)
            .abs()
            .to_f64()
            < 1e-28
    );
    assert!((root.to_f64() - 0.053_051_489_962_187).abs() < 1e-15);
    // The paper's three digits hold; 0.053 itself gives a load 0.1 % short of 1.
    assert!((root.to_f64() - 0.053).abs() < 5.2e-5);
    let at = j.sommerfeld_force().eval(0.053);
    assert!((at - 0.999_029_422_672_296).abs() < 1e-13, "{at}");
}

#[test]
fn asymptotes_at_both_ends() {
    let j = bearing();
    let cj = j.lift_coefficient();
    // Contact: C_j ~ (3/4)√2 π (1 − ε)^(−7/2), not 12.3 (1 − ε)^(−3).
    let (q, sqrt2, exponent) = cj.contact_asymptote();
    assert_eq!(
        (q.clone(), sqrt2, exponent),
        (Rational::ratio(3, 4), true, Rational::ratio(-7, 2))
    );
    let k = q.to_f64() * 2f64.sqrt() * PI;
    for &d in &[1e-3, 1e-5, 1e-7] {
        let ratio = cj.eval(1.0 - d) * d.powf(3.5) / k;
        assert!((ratio - 1.0).abs() < 3.0 * d, "1 − ε = {d}: ratio {ratio}");
    }
    // The paper's near-contact form is off by ×8.6 at ε = 0.999 and the ratio keeps growing.
    let paper = |e: f64| 12.3 * (1.0 - e).powi(-3);
    assert!(cj.eval(0.999) / paper(0.999) > 8.0);
    // Sommerfeld force at contact: 2√2 π (1 − ε)^(−1/2).
    let (q, sqrt2, exponent) = j.sommerfeld_force().contact_asymptote();
    assert_eq!(
        (q, sqrt2, exponent),
        (Rational::from(2), true, Rational::ratio(-1, 2))
    );
    // Small ε: 36π = 113.097…, not 115.
    assert_eq!(cj.taylor(1).unwrap()[1], Rational::from(36));
    assert!((cj.eval(1e-6) / 1e-6 - 36.0 * PI).abs() < 1e-6);
}

#[test]
fn exact_value_at_a_rational_eccentricity() {
    // ε = 3/10: 1 − ε² = 91/100, so C_j = q π √91 with q rational.
    let cj = bearing().lift_coefficient().clone();
    let (q, r) = cj.at_rational(&Rational::ratio(3, 10));
    assert_eq!(r, Integer::from(91));
    let v = q.to_f64() * PI * 91f64.sqrt();
    assert!((v - cj.eval(0.3)).abs() < 1e-13 * v);
    // ε = 3/5: 1 − ε² = (4/5)², rational.
    let (q, r) = cj.at_rational(&Rational::ratio(3, 5));
    assert_eq!(r, Integer::one());
    assert!((q.to_f64() * PI - cj.eval(0.6)).abs() < 1e-13 * cj.eval(0.6));
}

#[test]
fn numerics_refuse_a_closed_gap_and_report_an_unmet_tolerance() {
    assert!(matches!(
        solve(0.8, 0.6, &JournalParams::default()),
        Err(JournalNumericError::GapCloses(_))
    ));
    assert!(matches!(
        solve(f64::NAN, 0.0, &JournalParams::default()),
        Err(JournalNumericError::GapCloses(_))
    ));
    let tight = JournalParams {
        max_nodes: 256,
        ..Default::default()
    };
    match solve(0.999, 0.0, &tight) {
        Err(JournalNumericError::NotConverged { nodes, reached, .. }) => {
            assert_eq!(nodes, 256);
            assert!(reached > 1e-11);
        }
        other => panic!("expected NotConverged, got {other:?}"),
    }
}

#[test]
fn sums_across_root_parities_leave_the_class() {
    let a = gap_integral(2);
    let c0 = bearing().load_constant[0].clone();
    assert!(matches!(
        a.add(&EccentricityFunction::constant(Rational::one(), 1)),
        Err(ClassError::RootParity(..))
    ));
    assert!(matches!(a.add(&c0), Err(ClassError::PiPower(..))));
    assert!(matches!(
        gap_cos_integral(1),
        Err(ClassError::RootParity(..))
    ));
}

// ---- The command line ----

use insta_cmd::{assert_cmd_snapshot, get_cargo_bin};
use std::process::Command;

fn journal(args: &[&str]) -> Command {
    let mut c = Command::new(get_cargo_bin("asym"));
    c.args(["derive", "journal"]).args(args);
    c
}

fn run(args: &[&str]) -> std::process::Output {
    journal(args).output().unwrap()
}

/// Numeric digits at rounding level are masked; the exact results and all words stay.
macro_rules! masked {
    ($body:block) => {
        insta::with_settings!({
            snapshot_path => concat!(env!("CARGO_MANIFEST_DIR"), "/snapshots"),
            prepend_module_to_snapshot => false,
            filters => vec![
                (r"-?[0-9][0-9.]*(e-?[0-9]+)? (±|\\pm) [0-9.]+e[-+]?[0-9]+", "[numeric ± bound]"),
                (r"spectral = -?[0-9.]+e-?[0-9]+", "spectral = [rounding]"),
                // Full-precision f64 values: their last digits may differ between platforms.
                (r"-?[0-9]+\.[0-9]{8,}(e-?[0-9]+)?", "[f64]"),
            ],
        }, $body)
    };
}

#[test]
fn journal_text_and_latex_snapshots() {
    masked!({
        assert_cmd_snapshot!("journal_0053_text", journal(&["--eps-x", "0.053"]));
        assert_cmd_snapshot!(
            "journal_tilted_latex",
            journal(&["--eps-x", "0.6", "--eps-z", "-0.5", "--format", "latex"])
        );
    });
}

#[test]
fn journal_sweep_snapshot() {
    masked!({
        assert_cmd_snapshot!(
            "journal_sweep_text",
            journal(&["--eps-x", "0.1..0.9", "--points", "3"])
        );
    });
}

fn json(args: &[&str]) -> serde_json::Value {
    crate::asym_json(&[&["derive", "journal"], args, &["--format", "json"]].concat())
}

#[test]
fn journal_json_contract() {
    let j = bearing();
    for &e in &[0.053, 0.99, 0.999] {
        let v = json(&["--eps-x", &e.to_string()]);
        assert_eq!(v["scene"], "journal");
        assert_eq!(v["parameters"]["eps_x"], e);
        let lift = v["series"]["lift"]["entries"].as_array().unwrap();
        assert_eq!(lift.len(), 4);
        // Order 1: exact, with an exact SymPy expression and its value.
        assert_eq!(lift[1]["error"], 0.0);
        assert!(lift[1]["exact"].as_str().unwrap().contains("pi"));
        let c = lift[1]["value"].as_f64().unwrap();
        assert!((c - j.lift_coefficient().eval(e)).abs() <= 1e-14 * c);
        // Order 3: the exact value of the closed form in t at this ε (π times an element of
        // Q(√(1 − ε²))), against the spectral numerics.
        let l3_exact = lift[3]["exact"].as_str().unwrap();
        assert_eq!(identifiers(l3_exact), ["pi", "sqrt"], "{l3_exact}");
        let l3 = lift[3]["value"].as_f64().unwrap();
        let n = solve(e, 0.0, &JournalParams::default()).unwrap();
        assert!((l3 - n.force_x[3].value()).abs() <= n.force_x[3].error() + 1e-12 * l3.abs());
        for key in ["force_x", "force_z", "flux_constant"] {
            let entries = v["series"][key]["entries"].as_array().unwrap();
            assert_eq!(entries.len(), 4, "{key}");
        }
        assert_eq!(
            v["series"]["force_x"]["entries"][1]["value"],
            lift[1]["value"]
        );
        let fz = v["series"]["force_z"]["entries"][0]["value"]
            .as_f64()
            .unwrap();
        assert!((fz - j.sommerfeld_force().eval(e)).abs() <= 1e-14 * fz);
        assert_eq!(v["series"]["force_z"]["entries"][1]["value"], 0.0);
        // The lists are labelled, each entry a formula in every notation.
        for key in [
            "closed_forms",
            "higher_order_closed_forms",
            "eccentricity_series",
            "asymptotes",
            "dimensional_force",
        ] {
            let entries = v["facts"][key]["statements"]
                .as_array()
                .unwrap_or_else(|| panic!("{key}"));
            assert!(entries.len() >= 3, "{key}");
            for e in entries {
                assert!(e["label"].is_string(), "{key}: {e}");
                for field in ["exact", "latex", "text"] {
                    assert!(!e[field].as_str().unwrap().is_empty(), "{key}: {e}");
                }
            }
        }
        // The paper's L_z = 1 at εx = 0.053, as data: our root, and a verdict from it.
        let lz = v["checks"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["statement"].as_str().unwrap().contains("L_z = 1"))
            .expect("the L_z = 1 check");
        assert!((lz["ours"].as_f64().unwrap() - 0.05305148996218705).abs() < 1e-16);
        assert_eq!(lz["verdict"], "agrees");
        assert!(v["records"]["asymptotes"]["values"]["paper_contact"].is_number());
    }
}

#[test]
fn journal_sweep_json_and_plot() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("cj.svg");
    let v = json(&[
        "--eps-x",
        "0.001..0.999",
        "--points",
        "7",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    let rows = v["tables"]["sweep"]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 7);
    assert_eq!(v["parameters"]["eps_x"]["spacing"], "log");
    let j = bearing();
    // Log spacing over three decades, both ends included.
    assert_eq!(rows[0]["eps_x"], 0.001);
    assert_eq!(rows[6]["eps_x"], 0.999);
    for r in rows {
        let e = r["eps"].as_f64().unwrap();
        let exact = r["lift"].as_f64().unwrap();
        let spec = r["lift_spectral"]["value"].as_f64().unwrap();
        let bound = r["lift_spectral"]["error"].as_f64().unwrap();
        assert!((exact - j.lift_coefficient().eval(e)).abs() <= 1e-14 * exact);
        assert!((spec - exact).abs() <= bound + 1e-13 * exact, "ε = {e}");
    }
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg") || text.contains("<svg"));
    assert!(text.contains("paper: 12.3"));
    // Near contact the plot is drawn against 1 − εx.
    let near = dir.path().join("near.svg");
    let out = run(&[
        "--eps-x",
        "0.5..0.999",
        "--points",
        "4",
        "--plot",
        near.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0));
    assert!(std::fs::read_to_string(&near).unwrap().contains("1 − εx"));
}

#[test]
fn journal_bad_input_exits_2_naming_value_and_range() {
    for (args, needle) in [
        (vec!["--eps-x", "1"], "1 is out of range: --eps-x"),
        (vec!["--eps-x", "1.5"], "[0, 1)"),
        (vec!["--eps-x", "-0.1"], "-0.1 is out of range"),
        (vec!["--eps-x", "NaN"], "NaN is not finite"),
        (vec!["--eps-x", "inf"], "inf is not finite"),
        (vec!["--eps-x", "x"], "\"x\" is not a number"),
        (vec!["--eps-x", "0.5..0.2"], "reversed"),
        (vec!["--eps-x", "0.2..0.2"], "empty"),
        (vec!["--eps-x", "0.2..1"], "1 is out of range"),
        (vec!["--eps-x", "0.1..0.5..0.7"], "not a range"),
        (vec!["--eps-x", "0.5", "--eps-z", "1"], "--eps-z"),
        (
            vec!["--eps-x", "0.5", "--eps-z", "NaN"],
            "NaN is not finite",
        ),
        (vec!["--eps-x", "0.8", "--eps-z", "0.6"], "the gap closes"),
        (vec!["--eps-x", "0.1..0.8", "--eps-z", "-0.7"], "εx² + εz²"),
        (
            vec!["--eps-x", "0.3", "--plot", "x.svg"],
            "--plot draws a sweep",
        ),
        (vec!["--eps-x", "0.1..0.3", "--points", "1"], "--points"),
        (vec![], "--eps-x"),
    ] {
        let out = run(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

#[test]
fn journal_output_file_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("j.md");
    let out = run(&[
        "--eps-x",
        "0.7",
        "--format",
        "markdown",
        "-o",
        f.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0));
    assert!(out.stdout.is_empty());
    let md = std::fs::read_to_string(&f).unwrap();
    assert!(md.starts_with("# Journal bearing"));
}

/// The Sommerfeld substitution (trigonometric polynomials in ψ, exact at rational t) gives
/// C_j and the Sommerfeld force exactly equal to the closed forms, and the parity zeros exactly.
#[test]
fn sommerfeld_substitution_reproduces_the_closed_forms_exactly() {
    let j = bearing();
    for (a, b) in [(1i64, 3i64), (1, 2), (2, 3), (9, 10), (99, 100)] {
        let p = RationalPoint::derive(&Rational::ratio(a, b), 3);
        // s = (1 − t²)/(1 + t²) is rational, so the closed forms are rational multiples of π.
        let (q, r) = j.lift_coefficient().at_rational(&p.eps);
        assert_eq!((q, r), (p.force_x[1].clone(), Integer::one()));
        let (q, r) = j.sommerfeld_force().at_rational(&p.eps);
        assert_eq!((q, r), (p.force_z[0].clone(), Integer::one()));
        let (q, _) = j.load_constant[0].at_rational(&p.eps);
        assert_eq!(q, p.load[0]);
        for z in [
            &p.force_x[0],
            &p.force_z[1],
            &p.load[1],
            &p.force_x[2],
            &p.force_z[3],
            &p.load[3],
        ] {
            assert!(z.is_zero());
        }
    }
}

/// Orders 2 and 3 in closed form: Taylor coefficients equal to the independent exact
/// ε-series, values equal to the spectral numerics up to contact.
#[test]
fn higher_order_closed_forms_against_series_and_numerics() {
    let h = HigherOrders::derive().unwrap();
    const K: usize = 17;
    let s = SmallEccentricitySeries::derive(K, 3);
    assert_eq!(h.force_t2.taylor(K), s.force_z[2]);
    assert_eq!(h.load2.taylor(K), s.load[2]);
    assert_eq!(h.force_r3.taylor(K), s.force_x[3]);
    for &e in &ECCENTRICITIES {
        let r = solve(e, 0.0, &JournalParams::default()).unwrap();
        for (f, n) in [
            (&h.force_t2, &r.force_z[2]),
            (&h.load2, &r.load[2]),
            (&h.force_r3, &r.force_x[3]),
        ] {
            let x = f.eval_eps(e);
            assert!(
                (x - n.value()).abs() <= n.error() + 1e-12 * x.abs(),
                "ε = {e}: {x} vs {} ± {}",
                n.value(),
                n.error()
            );
        }
    }
    // Near contact: F_t,2 ~ −(273/160)√2 π (1 − ε)^(−11/2), C₂ ~ (957/80)(1 − ε)^(−4),
    // F_r,3 ~ −(2283/512)√2 π (1 − ε)^(−17/2).
    for (f, want) in [
        (
            &h.force_t2,
            (Rational::ratio(-273, 160), true, Rational::ratio(-11, 2)),
        ),
        (
            &h.load2,
            (Rational::ratio(957, 80), false, Rational::from(-4)),
        ),
        (
            &h.force_r3,
            (Rational::ratio(-2283, 512), true, Rational::ratio(-17, 2)),
        ),
    ] {
        let got = f.contact_asymptote();
        assert_eq!(got, want);
        let k =
            want.0.to_f64() * PI.powi(f.pi_power as i32) * if want.1 { 2f64.sqrt() } else { 1.0 };
        let d: f64 = 1e-6;
        let ratio = f.eval_eps(1.0 - d) / (k * d.powf(want.2.to_f64()));
        assert!((ratio - 1.0).abs() < 1e-2, "ratio {ratio}");
    }
}

/// The ends of the parameter range on purpose: concentric (every force zero) and a purely
/// vertical eccentricity (the εz = 0 problem turned by 90°).
#[test]
fn journal_concentric_and_vertical_eccentricity() {
    let v = json(&["--eps-x", "0"]);
    for key in ["lift", "force_x", "force_z"] {
        for e in v["series"][key]["entries"].as_array().unwrap() {
            assert_eq!(e["value"], 0.0, "{key} order {}", e["order"]);
        }
    }
    assert_eq!(v["series"]["flux_constant"]["entries"][0]["value"], 6.0);
    let j = bearing();
    let v = json(&["--eps-x", "0", "--eps-z", "-0.3"]);
    let fs = j.sommerfeld_force().eval(0.3);
    let cj = j.lift_coefficient().eval(0.3);
    // φ = −90°: F_x = −F_t sin φ = F_t, F_z = F_r sin φ = −F_r.
    let close = |a: &serde_json::Value, b: f64| (a.as_f64().unwrap() - b).abs() <= 1e-13 * b.abs();
    assert!(close(&v["series"]["force_x"]["entries"][0]["value"], fs));
    assert!(close(&v["series"]["force_z"]["entries"][1]["value"], -cj));
    assert_eq!(v["series"]["force_x"]["entries"][1]["value"], 0.0);
    assert_eq!(v["series"]["force_z"]["entries"][0]["value"], 0.0);
}

/// Within ~1e-7 of contact the spectral check cannot settle; the exact results are still
/// reported, and the output says the check is missing rather than failing.
#[test]
fn journal_beyond_the_spectral_range_still_reports_exactly() {
    let v = json(&["--eps-x", "0.9999999"]);
    // Said in a note, not as a fact with an empty formula.
    assert!(
        v["facts"].get("spectral_check").is_none(),
        "{}",
        v["facts"]["spectral_check"]
    );
    assert!(v["notes"]
        .as_array()
        .unwrap()
        .iter()
        .any(|n| n.as_str().unwrap().contains("spectral check not available")));
    let c = v["series"]["lift"]["entries"][1]["value"].as_f64().unwrap();
    // The report evaluates at the decimal 0.9999999 exactly; the f64 nearest to it differs by
    // up to 1.1e-16, i.e. up to 1.1e-9 relative in 1 − ε, amplified 7/2-fold by (1 − ε²)^(−7/2).
    assert!((c - bearing().lift_coefficient().eval(0.9999999)).abs() <= 5e-9 * c);
}

/// The names a SymPy string uses (functions and symbols), each once, sorted.
fn identifiers(s: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    let mut word = String::new();
    for c in s.chars().chain([' ']) {
        if c.is_ascii_alphanumeric() || c == '_' {
            word.push(c);
        } else {
            if word.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_')
                && !out.contains(&word)
            {
                out.push(word.clone());
            }
            word.clear();
        }
    }
    out.sort();
    out
}

/// Issue 11: the asymptotes read "F_t,2 ~ √2−273π/160 (1 − ε)^(-11/2)" for −273√2π/160 (the
/// √2 pasted before the sign), C_j read "4222800000000π/2995422871441 √91" (what does √91
/// multiply?), and orders 2 and 3 were placeholders `F_r,3(ε)`, `C₂(ε)` instead of values.
#[test]
fn journal_text_reads_as_formulas_without_ambiguity() {
    let out = crate::asym_ok(&["derive", "journal", "--eps-x", "0.3"]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(!text.contains("√2−"), "{text}");
    assert!(text.contains("F_t,2 ~ −273√2·π/"), "{text}");
    assert!(text.contains("F_r,3 ~ −2283√2·π/"), "{text}");
    assert!(text.contains("C_j(ε) ~ 3√2·π/"), "{text}");
    let line = |name: &str| {
        text.lines()
            .find(|l| l.trim_start().starts_with(&format!("{name} ")))
            .unwrap_or_else(|| panic!("{name} not printed"))
    };
    // The radical before π, joined by a dot: √91·π, never π/q √91.
    assert!(
        line("L_1").contains("4222800000000√91·π/2995422871441"),
        "{}",
        line("L_1")
    );
    for name in ["L_3", "Fx_3", "Fz_2", "C_2"] {
        let l = line(name);
        assert!(!l.contains("(ε)") && l.contains("√91"), "{l}");
    }
}

/// Issue 11: `pressure[1].exact` ended in a Python comment and left p_0, h_0 and C_0 free;
/// `spectral_check` had `exact: ""`. Every entry now names θ only (p₁ in closed form), and no
/// `exact` anywhere is empty.
#[test]
fn journal_exact_strings_name_no_free_intermediates() {
    for args in [
        vec!["--eps-x", "0.3"],
        vec!["--eps-x", "0.3", "--eps-z", "0.2"],
    ] {
        let v = json(&args);
        for p in v["series"]["pressure"]["entries"].as_array().unwrap() {
            let s = p["exact"].as_str().unwrap();
            assert!(!s.contains('#'), "{s}");
            let names = identifiers(s);
            assert!(names.contains(&"theta".to_string()), "{s}");
            for n in &names {
                assert!(
                    ["cos", "sin", "sqrt", "theta"].contains(&n.as_str()),
                    "{n} in {s}"
                );
            }
            for free in ["p_0", "h_0", "C_0", "Integral"] {
                assert!(!s.contains(free), "{s}");
            }
        }
        let symbols = v["symbols"].as_object().unwrap();
        let mut exacts = Vec::new();
        collect_exact(&v, &mut exacts);
        assert!(exacts.len() > 40, "{}", exacts.len());
        for s in exacts {
            assert!(!s.is_empty());
            for name in identifiers(&s) {
                let function = ["pi", "sqrt", "sin", "cos", "O"].contains(&name.as_str());
                assert!(
                    function || symbols.contains_key(&name),
                    "{name} undefined in {s}"
                );
            }
        }
    }
}

fn collect_exact(v: &serde_json::Value, out: &mut Vec<String>) {
    match v {
        serde_json::Value::Object(m) => {
            if let Some(serde_json::Value::String(s)) = m.get("exact") {
                out.push(s.clone());
            }
            m.values().for_each(|w| collect_exact(w, out));
        }
        serde_json::Value::Array(a) => a.iter().for_each(|w| collect_exact(w, out)),
        _ => {}
    }
}

/// The four lists carry one label per entry and name the shared quantities alike, in one order.
#[test]
fn journal_lists_are_labelled_in_one_order() {
    let v = json(&["--eps-x", "0.3"]);
    let labels = |key: &str| -> Vec<String> {
        v["facts"][key]["statements"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| e["label"].as_str().unwrap().to_string())
            .collect()
    };
    assert_eq!(labels("closed_forms"), ["C_0", "F_t0", "C_j"]);
    assert_eq!(
        labels("higher_order_closed_forms"),
        ["t", "F_t2", "C_2", "F_r3"]
    );
    assert_eq!(
        labels("eccentricity_series"),
        ["C_0", "F_t0", "C_j", "F_t2", "C_2", "F_r3"]
    );
    let asymptotes = labels("asymptotes");
    assert_eq!(asymptotes.len(), 7);
    assert!(asymptotes
        .iter()
        .all(|l| l.ends_with("(eps -> 0)") || l.ends_with("(eps -> 1)")));
    assert_eq!(labels("dimensional_force"), ["F_r", "F_t", "p_star", "eta"]);
}

/// p₁ in closed form, three ways: its derivative is p₀(12h₀⁻³ − 3C₀h₀⁻⁴) (the first-order
/// Reynolds equation, C₁ = 0), its mean is zero, and the force it exerts, −∫p₁(cos θ, sin θ) dθ,
/// is (C_j, 0) — the lift derived through the adjoint identity, not from p₁.
#[test]
fn first_order_pressure_in_closed_form() {
    let j = bearing();
    let p1 = j.first_order_pressure().unwrap();
    for &e in &[0.053, 0.3, 0.7, 0.9] {
        let c0 = j.load_constant[0].eval(e);
        let n = 1 << 14;
        let scale = p1.eval(e, PI).abs();
        let mean = periodic_integral(|t| p1.eval(e, t), n);
        assert!(mean.abs() < 1e-11 * scale, "ε = {e}: mean {mean}");
        let fx = -periodic_integral(|t| p1.eval(e, t) * t.cos(), n);
        let fz = -periodic_integral(|t| p1.eval(e, t) * t.sin(), n);
        let cj = j.lift_coefficient().eval(e);
        assert!((fx - cj).abs() < 1e-11 * cj, "ε = {e}: {fx} vs {cj}");
        assert!(fz.abs() < 1e-11 * cj, "ε = {e}: F_z,1 = {fz}");
        for k in 0..40 {
            let t = 2.0 * PI * k as f64 / 40.0 + 0.01;
            let dt = 1e-5;
            let fd = (p1.eval(e, t + dt) - p1.eval(e, t - dt)) / (2.0 * dt);
            let h = 1.0 + e * t.cos();
            let want = rigid_pressure(e, t) * (12.0 / h.powi(3) - 3.0 * c0 / h.powi(4));
            assert!(
                (fd - want).abs() < 1e-6 * (1.0 + want.abs()),
                "p₁'({t}) at ε = {e}"
            );
        }
    }
}

/// Orders 2 and 3 exactly at a rational ε: F/ε (or C₂) is π^a(a + b√r) in Q(√(1 − ε²)), equal
/// to the closed form in t evaluated in floating point.
#[test]
fn higher_orders_are_exact_in_the_quadratic_field() {
    let h = HigherOrders::derive().unwrap();
    for (n, d) in [
        (3i64, 10i64),
        (53, 1000),
        (3, 5),
        (7, 10),
        (99, 100),
        (0, 1),
    ] {
        let eps = Rational::ratio(n, d);
        let e = eps.to_f64();
        let u = &eps * &eps;
        for (f, odd) in [(&h.force_t2, true), (&h.load2, false), (&h.force_r3, true)] {
            let (k, v) = f.reduced_at_square(&u).unwrap();
            assert_eq!(k == 1, odd);
            let x = (v.a.to_f64() + v.b.to_f64() * v.r.to_f64().sqrt())
                * PI.powi(f.pi_power as i32)
                * if odd { e } else { 1.0 };
            let want = f.eval_eps(e);
            assert!(
                (x - want).abs() <= 1e-13 * want.abs().max(1e-300),
                "ε = {e}: {x} vs {want}"
            );
        }
    }
}

/// What SymPy makes of the journal's JSON: every `exact` parses with plain `sympify`, names
/// only symbols of the document's table, and equals its error-0 `value` as the correctly
/// rounded f64; p₀ and p₁ solve the Reynolds equation of their order in θ, with zero mean.
const SYMPY_CHECK: &str = r#"
import json, sys
from sympy import sympify, N, Symbol, diff, cos, sin, Rational, Function
import mpmath
doc = json.load(sys.stdin)
names = set(doc["symbols"])
def walk(v):
    if isinstance(v, dict):
        if "exact" in v:
            yield v
        for w in v.values():
            yield from walk(w)
    elif isinstance(v, list):
        for w in v:
            yield from walk(w)
count = 0
for e in walk(doc):
    if e["exact"] is None:
        continue
    x = sympify(e["exact"])
    free = {str(s) for s in x.free_symbols}
    assert free <= names, (free - names, e["exact"][:80])
    if e.get("error") == 0 and "value" in e and not free:
        v = float(N(x, 50))
        assert v == e["value"], (v, e["value"], e["exact"][:80])
    count += 1
th = Symbol("theta")
ex, ez = (Rational(str(doc["parameters"][k])) for k in ("eps_x", "eps_z"))
h = 1 + ex * cos(th) + ez * sin(th)
c0 = sympify(doc["series"]["flux_constant"]["entries"][0]["exact"])
p0, p1 = (sympify(p["exact"]) for p in doc["series"]["pressure"]["entries"])
for r in (diff(p0, th) - (c0 / h**3 - 6 / h**2), diff(p1, th) - p0 * (12 / h**3 - 3 * c0 / h**4)):
    assert max(abs(N(r.subs(th, 0.37 * k))) for k in range(17)) < 1e-10, r
f1 = lambda t: N(p1.subs(th, t))
assert abs(mpmath.quad(lambda t: float(f1(t)), [0, 2 * mpmath.pi])) < 1e-9
print(count)
"#;

#[test]
fn journal_json_means_what_it_says_in_sympy() {
    let python = std::process::Command::new("python3")
        .args(["-c", "import sympy, mpmath"])
        .output();
    if !python.is_ok_and(|o| o.status.success()) {
        assert!(
            std::env::var("ASYM_REQUIRE_TOOLS").as_deref() != Ok("1"),
            "python3 with sympy is required (ASYM_REQUIRE_TOOLS=1)"
        );
        eprintln!(
            "SKIPPED journal_json_means_what_it_says_in_sympy: python3 with sympy is missing"
        );
        return;
    }
    for args in [
        vec!["--eps-x", "0.3"],
        vec!["--eps-x", "0.3", "--eps-z", "0.2"],
    ] {
        let out =
            crate::asym_ok(&[&["derive", "journal"], &args[..], &["--format", "json"]].concat());
        let mut child = std::process::Command::new("python3")
            .args(["-c", SYMPY_CHECK])
            .stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        use std::io::Write;
        child.stdin.take().unwrap().write_all(&out.stdout).unwrap();
        let done = child.wait_with_output().unwrap();
        assert!(
            done.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&done.stderr)
        );
        let checked: usize = String::from_utf8_lossy(&done.stdout)
            .trim()
            .parse()
            .unwrap();
        assert!(checked > 40, "{args:?}: only {checked} exact strings");
    }
}
