//! Issue 15 for the journal bearing: the friction torque on the journal (and on the outer,
//! coated cylinder), exact in ε at every order the engine computes, against the classical
//! rigid torques, the Fourier-spectral numerics (shear stress read off the grid), the torque
//! balance, the thin-layer engine near contact, and through the CLI.

use asym::exact::Rational;
use asym::numeric::journal::{solve, JournalParams};
use asym::perturb::journal::*;
use std::f64::consts::PI;

fn torques() -> &'static TorqueOrders {
    static T: std::sync::OnceLock<TorqueOrders> = std::sync::OnceLock::new();
    T.get_or_init(|| TorqueOrders::derive().expect("every step of the proof holds"))
}

fn rigid() -> RigidTorque {
    JournalBearing::derive().unwrap().rigid_torque().unwrap()
}

/// Rational t ∈ (0, 1) off the interpolation nodes i/1024, up to t = 99/100 (1 − ε ≈ 5e-5).
fn nodes() -> Vec<Rational> {
    [(1, 7), (2, 5), (5, 9), (10, 11), (99, 100)]
        .into_iter()
        .map(|(a, b)| Rational::ratio(a, b))
        .collect()
}

/// ε² at t = ε/(1 + √(1 − ε²)): ε = 2t/(1 + t²).
fn eps_square(t: &Rational) -> Rational {
    let e = &(&Rational::from(2) * t) / &(&Rational::one() + &(t * t));
    &e * &e
}

/// q√r as a rational square (q² r): the exact value of a surd, sign aside.
fn square(v: &(Rational, asym::exact::Integer)) -> Rational {
    &(&v.0 * &v.0) * &Rational::from_integer(v.1.clone())
}

#[test]
fn rigid_torques_are_the_classical_full_sommerfeld_torques() {
    // M₀ = 4π(1 + 2ε²)/((2 + ε²)√(1 − ε²)) and M_o,0 = 4π√(1 − ε²)/(2 + ε²) (e.g. Pinkus &
    // Sternlicht; Petrov's 2π at ε = 0), compared squared, exactly, at rational ε².
    let r = rigid();
    assert_eq!(r.journal.pi_power(), 1);
    assert_eq!(r.outer.pi_power(), 1);
    for (a, b) in [(0, 1), (1, 100), (9, 100), (1, 2), (99, 100), (9999, 10000)] {
        let u = Rational::ratio(a, b);
        let one = Rational::one();
        let two_u = &Rational::from(2) + &u;
        let w = &one - &u;
        let m = r.journal.at_square(&u).unwrap();
        let mo = r.outer.at_square(&u).unwrap();
        assert!(m.0 > Rational::zero() && mo.0 > Rational::zero());
        let n = &one + &(&Rational::from(2) * &u);
        let classical_m = &(&(&Rational::from(16) * &n) * &n) / &(&(&two_u * &two_u) * &w);
        let classical_mo = &(&Rational::from(16) * &w) / &(&two_u * &two_u);
        assert_eq!(square(&m), classical_m, "M₀ at ε² = {u}");
        assert_eq!(square(&mo), classical_mo, "M_o,0 at ε² = {u}");
    }
    // Petrov: M₀(0) = M_o,0(0) = 2π.
    assert_eq!(r.journal.taylor(0).unwrap()[0], Rational::from(2));
    assert_eq!(r.outer.taylor(0).unwrap()[0], Rational::from(2));
}

#[test]
fn torques_of_every_order_agree_with_the_recursion_and_balance_exactly() {
    let r = rigid();
    let t = torques();
    for tt in nodes() {
        let p = RationalPoint::derive(&tt, 3);
        let u = eps_square(&tt);
        // Order 0: the recursion (∫4/h − C/(2h²) in ψ) against the closed form in ε.
        let (m0, root) = r.journal.at_square(&u).unwrap();
        assert!(root.is_one(), "√(1 − ε²) is rational at rational t");
        assert_eq!(p.torque[0], m0, "t = {tt}");
        let (mo0, _) = r.outer.at_square(&u).unwrap();
        assert_eq!(p.outer_torque[0], mo0, "t = {tt}");
        // Order 2: the interpolated closed form reproduces the exact value off its nodes.
        assert_eq!(p.torque[2], t.torque2.eval(&tt), "t = {tt}");
        assert_eq!(p.outer_torque[2], t.outer_torque2.eval(&tt), "t = {tt}");
        // Orders 1 and 3 vanish (η → −η, p(θ) → −p(−θ) leaves ∫f(h)dθ unchanged), computed.
        for k in [1, 3] {
            assert!(
                p.torque[k].is_zero() && p.outer_torque[k].is_zero(),
                "t = {tt}, k = {k}"
            );
        }
        // The moment balance about the journal's axis: M_k − M_o,k = ε F_t,k, from forces
        // read off p' (not off the torques' 1/h moments).
        for k in 0..=3 {
            assert_eq!(
                &p.torque[k] - &p.outer_torque[k],
                &p.eps * &p.force_z[k],
                "t = {tt}, k = {k}"
            );
        }
    }
    // Softness lowers the friction torque on the journal and raises that on the outer
    // cylinder (at every node above): their difference εF_t,2 is negative.
    for tt in nodes() {
        assert!(t.torque2.eval(&tt) < Rational::zero());
        assert!(t.outer_torque2.eval(&tt) > Rational::zero());
    }
}

#[test]
fn degree_bounds_are_proved_and_used() {
    let t = torques();
    // The bound against the shape's multiplier is tested in perturb::journal::sommerfeld
    // (the shapes are the recursion's own); here: the reduced numerator fits it, and the
    // interpolation used more exact values than the bound needs.
    for (f, d) in [
        (&t.torque2, t.degree_bounds[0]),
        (&t.outer_torque2, t.degree_bounds[1]),
    ] {
        assert!(f.numer.degree().unwrap() <= d);
        assert_eq!(f.pi_power, 1);
    }
    assert!(t.confirmed_at >= 2);
}

#[test]
fn torques_agree_with_the_spectral_numerics_to_many_digits() {
    let r = rigid();
    let t = torques();
    for e in [1e-3, 0.053, 0.3, 0.7, 0.9, 0.99, 0.999] {
        let n = solve(e, 0.0, &JournalParams::default()).unwrap();
        for (k, exact, num) in [
            (0, r.journal.eval(e), &n.torque[0]),
            (2, t.torque2.eval_eps(e), &n.torque[2]),
            (0, r.outer.eval(e), &n.outer_torque[0]),
            (2, t.outer_torque2.eval_eps(e), &n.outer_torque[2]),
        ] {
            let d = (exact - num.value()).abs();
            assert!(
                d <= num.error() + 1e-12 * exact.abs(),
                "ε = {e}, order {k}: exact {exact} vs spectral {} ± {}",
                num.value(),
                num.error()
            );
            // Many digits: the estimate itself is small.
            assert!(
                num.error() <= 1e-9 * exact.abs(),
                "ε = {e}: error {}",
                num.error()
            );
        }
        // The odd orders vanish in the numerics too, within their estimates.
        for k in [1, 3] {
            assert!(n.torque[k].value().abs() <= n.torque[k].error() + 1e-12 * r.journal.eval(e));
        }
    }
    // Rotation invariance: off the line of centres (εz ≠ 0) the torques are those at
    // ε = √(εx² + εz²) — the numerics take εz as given.
    let (ex, ez) = (0.3, 0.4);
    let n = solve(ex, ez, &JournalParams::default()).unwrap();
    let e = 0.5;
    assert!((n.torque[0].value() - r.journal.eval(e)).abs() <= n.torque[0].error() + 1e-12);
    assert!(
        (n.torque[2].value() - t.torque2.eval_eps(e)).abs()
            <= n.torque[2].error() + 1e-11 * t.torque2.eval_eps(e).abs()
    );
}

#[test]
fn torques_at_both_ends() {
    let r = rigid();
    let t = torques();
    // ε → 0: M₂ = O(ε²) (no pressure at ε = 0, h = 1); its ε² coefficient from the t-form's
    // Taylor series equals the recursion's values at tiny rational t (t = 10⁻⁶, ε = 2t/(1 + t²)).
    let c = t.torque2.taylor(4);
    assert!(c[0].is_zero() && c[1].is_zero() && c[3].is_zero());
    assert!(!c[2].is_zero());
    let tiny = Rational::ratio(1, 1_000_000);
    let p = RationalPoint::derive(&tiny, 2);
    let u = eps_square(&tiny);
    let ratio = (&p.torque[2] / &u).to_f64();
    assert!(
        (ratio / c[2].to_f64() - 1.0).abs() < 1e-10,
        "{ratio} vs {}",
        c[2]
    );
    // ε → 1: M₀ ~ 2√2π(1 − ε)^(−1/2), M_o,0 ~ (4√2π/3)(1 − ε)^(1/2); orders 2 like (1 − ε)^(−11/2).
    let (q_m0, s_m0, x_m0) = r.journal.contact_asymptote();
    assert_eq!((s_m0, x_m0), (true, Rational::ratio(-1, 2)));
    let (q, sqrt2, x) = r.outer.contact_asymptote();
    assert_eq!(x, Rational::ratio(1, 2));
    assert!(sqrt2);
    let k_outer = q.to_f64() * PI * 2f64.sqrt();
    assert!((k_outer - 4.0 * 2f64.sqrt() * PI / 3.0).abs() < 1e-14 * k_outer);
    let (qm, sm, xm) = t.torque2.contact_asymptote();
    let (qo, so, xo) = t.outer_torque2.contact_asymptote();
    assert_eq!((xm.clone(), sm), (Rational::ratio(-11, 2), true));
    assert_eq!((xo, so), (Rational::ratio(-11, 2), true));
    // The closed forms tend to their contact laws (1 − ε = 1e-7: relative correction ~ √(1 − ε)).
    let d: f64 = 1e-7;
    let law = |q: &Rational, x: &Rational| q.to_f64() * PI * 2f64.sqrt() * d.powf(x.to_f64());
    let e = 1.0 - d;
    assert!((t.torque2.eval_eps(e) / law(&qm, &xm) - 1.0).abs() < 1e-2);
    assert!((r.journal.eval(e) / (2.0 * 2f64.sqrt() * PI * d.powf(-0.5)) - 1.0).abs() < 1e-3);
    // Near contact the film is the thin layer's under the parabolic gap (1 − ε)(1 + x²),
    // θ − π = √(2(1 − ε)) x, η_thin = √2 η (1 − ε)^(−5/2): M_k ~ √2·2^(k/2)(I_k + F_k/2) and
    // M_o,k ~ √2·2^(k/2)(I_k − F_k/2) times (1 − ε)^(−1/2 − 5k/2), with the thin layer's
    // load moments I_k = [η^k]∫dx/h and F_k = ∫h₀′p_k (its own recursion, asym::forces).
    use asym::perturb::recursion::{derive_with, Questions};
    let thin = derive_with(
        &asym::contact::Cylinder,
        &asym::response::Winkler,
        2,
        Questions { loads: true },
        |_| {},
    )
    .unwrap();
    let loads = thin.loads.unwrap();
    let half = Rational::ratio(1, 2);
    let (i, f) = (&loads.inverse_gap, &loads.form);
    // Order 0 (K = q π √2): q = I₀ + F₀/2 (2 = 1 + 1), and for the outer I₀ − F₀/2 = 0: its
    // leading (1 − ε)^(−1/2) cancels, leaving (1 − ε)^(1/2) above.
    assert_eq!(q_m0, &i[0] + &(&f[0] * &half));
    assert!((&i[0] - &(&f[0] * &half)).is_zero());
    // Order 2: √2·2 (I₂ ± F₂/2) = q√2 ⇒ q = 2(I₂ ± F₂/2), exactly.
    let two = Rational::from(2);
    assert_eq!(qm, &two * &(&i[2] + &(&f[2] * &half)), "M₂ at contact");
    assert_eq!(qo, &two * &(&i[2] - &(&f[2] * &half)), "M_o,2 at contact");
}

#[test]
fn cli_forces_adds_the_friction_torque_series() {
    let v = crate::asym_json(&[
        "derive", "journal", "--eps-x", "0.3", "--forces", "--format", "json",
    ]);
    let r = rigid();
    let t = torques();
    let m = v["series"]["axial_torque"]["entries"].as_array().unwrap();
    assert_eq!(m.len(), 4);
    assert_eq!(m[1]["exact"], "0");
    assert_eq!(m[3]["exact"], "0");
    let m0 = m[0]["value"].as_f64().unwrap();
    assert!((m0 - r.journal.eval(0.3)).abs() <= 1e-15 * m0);
    let m2 = m[2]["value"].as_f64().unwrap();
    assert!((m2 - t.torque2.eval_eps(0.3)).abs() <= 1e-13 * m2.abs());
    let mo = v["series"]["outer_torque"]["entries"].as_array().unwrap();
    assert!((mo[0]["value"].as_f64().unwrap() - r.outer.eval(0.3)).abs() < 1e-14);
    // The balance is stated, and holds.
    let notes = v["notes"].to_string();
    assert!(
        notes.contains("torque balance") && !notes.contains("DISAGREEMENT"),
        "{notes}"
    );
    assert!(!v["notes"].to_string().contains("DISAGREEMENT beyond"));
    // Without --forces, no torque (and the same report otherwise).
    let plain = crate::asym_json(&["derive", "journal", "--eps-x", "0.3", "--format", "json"]);
    assert!(plain["series"]["axial_torque"].is_null());
    assert_eq!(plain["series"]["lift"], v["series"]["lift"]);
    // Text and LaTeX are the snapshots journal_forces_*, markdown derivations/journal-forces.md.
}

#[test]
fn cli_sweep_with_forces_tabulates_and_plots_the_torque() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("torque.svg");
    let v = crate::asym_json(&[
        "derive",
        "journal",
        "--eps-x",
        "0.1..0.9",
        "--points",
        "3",
        "--forces",
        "--format",
        "json",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    let r = rigid();
    let t = torques();
    let rows = v["tables"]["sweep"]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 3);
    for row in rows {
        let e = row["eps"].as_f64().unwrap();
        let m0 = row["axial_torque_0"].as_f64().unwrap();
        let m2 = row["axial_torque_2"].as_f64().unwrap();
        assert!((m0 - r.journal.eval(e)).abs() <= 1e-14 * m0);
        assert!((m2 - t.torque2.eval_eps(e)).abs() <= 1e-12 * m2.abs());
        assert!(row["outer_torque_0"].as_f64().unwrap() > 0.0);
    }
    let text = std::fs::read_to_string(&svg).unwrap();
    // The torque plot, not the lift's.
    assert!(
        text.contains("<svg") && text.contains("friction torque") && !text.contains("paper: 12.3")
    );
}

#[test]
fn cli_refuses_omega_and_free_rotation_for_the_journal() {
    for args in [
        &[
            "derive", "journal", "--eps-x", "0.3", "--forces", "--omega", "0.3",
        ][..],
        &["derive", "journal", "--eps-x", "0.3", "--omega", "-1"][..],
        &[
            "derive",
            "journal",
            "--eps-x",
            "0.3",
            "--forces",
            "--free-rotation",
        ][..],
    ] {
        let out = crate::asym(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains("not meaningful for the journal bearing"),
            "{err}"
        );
        assert!(!err.contains("panicked"));
    }
}

fn journal(args: &[&str]) -> std::process::Command {
    let mut c = std::process::Command::new(insta_cmd::get_cargo_bin("asym"));
    c.args(["derive", "journal"]).args(args);
    c
}

/// As the journal's own snapshots: rounding-level digits masked, exact results and words kept.
#[test]
fn journal_forces_text_and_latex_snapshots() {
    insta::with_settings!({
        snapshot_path => concat!(env!("CARGO_MANIFEST_DIR"), "/snapshots"),
        prepend_module_to_snapshot => false,
        filters => vec![
            (r"-?[0-9][0-9.]*(e-?[0-9]+)? (±|\\pm) [0-9.]+e[-+]?[0-9]+", "[numeric ± bound]"),
            (r"spectral = -?[0-9.]+e-?[0-9]+", "spectral = [rounding]"),
            (r"-?[0-9]+\.[0-9]{8,}(e-?[0-9]+)?", "[f64]"),
        ],
    }, {
        insta_cmd::assert_cmd_snapshot!("journal_forces_0053_text", journal(&["--eps-x", "0.053", "--forces"]));
        insta_cmd::assert_cmd_snapshot!(
            "journal_forces_tilted_latex",
            journal(&["--eps-x", "0.6", "--eps-z", "-0.5", "--forces", "--format", "latex"])
        );
    });
}

/// The ends of the eccentricity range through the CLI: concentric (Petrov exactly, every soft
/// order exactly zero, since p ≡ 0) and 1 − ε = 1e-12 (beyond the numerics: exact values,
/// the balance, the contact law to the precision of its O(1 − ε) correction).
#[test]
fn cli_forces_at_both_ends_of_the_eccentricity() {
    let v = crate::asym_json(&[
        "derive", "journal", "--eps-x", "0", "--forces", "--format", "json",
    ]);
    for key in ["axial_torque", "outer_torque"] {
        let e = v["series"][key]["entries"].as_array().unwrap();
        assert_eq!(e[0]["exact"], "2*pi", "{key}: Petrov");
        for (k, entry) in e.iter().enumerate().skip(1) {
            assert_eq!(entry["exact"], "0", "{key}, order {k}");
        }
    }
    let d: f64 = 1e-12;
    let v = crate::asym_json(&[
        "derive",
        "journal",
        "--eps-x",
        "0.999999999999",
        "--forces",
        "--format",
        "json",
    ]);
    let m = v["series"]["axial_torque"]["entries"].as_array().unwrap();
    let mo = v["series"]["outer_torque"]["entries"].as_array().unwrap();
    let m0 = m[0]["value"].as_f64().unwrap();
    let law = 2.0 * 2f64.sqrt() * PI / d.sqrt();
    assert!((m0 / law - 1.0).abs() < 1e-9, "{m0} vs {law}");
    let mo0 = mo[0]["value"].as_f64().unwrap();
    let law_o = 4.0 * 2f64.sqrt() * PI / 3.0 * d.sqrt();
    assert!((mo0 / law_o - 1.0).abs() < 1e-9, "{mo0} vs {law_o}");
    let (m2, mo2) = (
        m[2]["value"].as_f64().unwrap(),
        mo[2]["value"].as_f64().unwrap(),
    );
    assert!(m2.is_finite() && m2 < 0.0 && mo2 > 0.0);
    let (qm, _, _) = torques().torque2.contact_asymptote();
    let law2 = qm.to_f64() * PI * 2f64.sqrt() * d.powf(-5.5);
    assert!((m2 / law2 - 1.0).abs() < 1e-4, "{m2} vs {law2}");
    let notes = v["notes"].to_string();
    assert!(notes.contains("holds exactly at the input"), "{notes}");
}
