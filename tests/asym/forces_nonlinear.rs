//! Issue 15 (forces beyond lift) on the full nonlinear solver: drag, axial torque and the
//! torque-free rotation at finite η, computed from the solution at the given ω (both surface
//! speeds), checked against the rescaling p(η, ω) = (1+ω)P((1+ω)η), the identity
//! T = (1−ω)I − (F+A)/2 between two independent quadratures, the rigid limits, the extremes,
//! and (independently of the exact engine) by Cauchy integrals at complex η.

use asym::numeric::nonlinear::{free_rotation, solve_refined, RefinedParams, RefinedSolution};
use asym::numeric::{solve, taylor_coefficients, CauchyCircle, RigidGap, SolverParams};
use std::f64::consts::PI;

fn at(omega: f64) -> SolverParams {
    SolverParams {
        rotation: omega,
        ..SolverParams::default()
    }
}

fn refined(eta: f64, omega: f64) -> RefinedSolution {
    solve_refined(
        eta,
        &RefinedParams {
            rotation: omega,
            ..RefinedParams::default()
        },
    )
    .unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn rigid_loads_are_the_classical_values() {
    // D₀ = −2π for every ω (the magnitude 2π is the classical rigid drag), T₀ = −2πω: zero for
    // a body that does not rotate; I₀ = π, F₀ = 2π(1+ω).
    for omega in [-1.0, -0.5, 0.0, 0.5, 1.0] {
        let l = solve(0.0, &at(omega)).unwrap().loads;
        assert!((l.drag + 2.0 * PI).abs() < 1e-14, "ω = {omega}: {l:?}");
        assert!((l.axial_torque + 2.0 * PI * omega).abs() < 1e-14, "{l:?}");
        assert!((l.inverse_gap - PI).abs() < 1e-14);
        assert!((l.form - 2.0 * PI * (1.0 + omega)).abs() < 1e-14);
    }
    // The degenerate gaps' closed forms I₀ = π/(n sin(π/2n)), F₀ = αI₀ against a quadrature
    // of ∫dx/h₀ and ∫h₀′p₀ dx that shares nothing with them.
    for n in [2u32, 3, 5] {
        let gap = RigidGap::degenerate(n).unwrap();
        let m = 2 * n as i32;
        let alpha = gap.rigid_pressure_amplitude();
        let i0 = crate::quadrature(|x| 1.0 / (1.0 + x.powi(m)), 4000);
        let f0 = crate::quadrature(
            |x| {
                let h = 1.0 + x.powi(m);
                m as f64 * x.powi(m - 1) * alpha * x / (h * h)
            },
            4000,
        );
        assert!(rel(gap.rigid_inverse_gap(), i0) < 1e-13, "n = {n}");
        assert!(rel(gap.rigid_form(), f0) < 1e-13, "n = {n}");
        let p = SolverParams {
            rigid_gap: gap,
            // p₀ of a high exponent is not resolved on 129 nodes; only its loads matter here.
            max_spectral_tail: f64::INFINITY,
            ..SolverParams::default()
        };
        let l = solve(0.0, &p).unwrap().loads;
        assert!((l.drag + f0 + l.axial_torque).abs() < 1e-13);
        assert!(rel(l.axial_torque, i0 - f0 / 2.0) < 1e-13);
    }
}

#[test]
fn rotation_is_a_rescaling_of_the_direct_solve() {
    // Solved with both surface speeds at ω, the solution must be (1+ω) P at softness (1+ω)η,
    // P the non-rotating solution: nothing in the solver assumes it.
    for (eta, omega) in [(0.05, 0.5), (0.3, 1.0), (1.0, -0.5), (2.0, 0.25)] {
        let e = 1.0 + omega;
        let direct = refined(eta, omega);
        let rest = refined(e * eta, 0.0);
        let tol = |a: &asym::value::Estimate, b: &asym::value::Estimate, s: f64| {
            a.error() + s * b.error() + 1e-12 * a.value().abs().max(1.0)
        };
        assert!(
            (direct.lift.value() - e * rest.lift.value()).abs() <= tol(&direct.lift, &rest.lift, e),
            "η = {eta}, ω = {omega}: {:?} vs {:?}",
            direct.lift,
            rest.lift
        );
        let (d, r) = (&direct.loads, &rest.loads);
        assert!(
            (d.inverse_gap.value() - r.inverse_gap.value()).abs()
                <= tol(&d.inverse_gap, &r.inverse_gap, 1.0)
        );
        assert!((d.form.value() - e * r.form.value()).abs() <= tol(&d.form, &r.form, e));
        let torque = (1.0 - omega) * r.inverse_gap.value() - e * r.form.value() / 2.0;
        assert!(
            (d.axial_torque.value() - torque).abs() <= d.axial_torque.error() + 1e-11,
            "η = {eta}, ω = {omega}: T {:?} against {torque}",
            d.axial_torque
        );
        for x in [-2.0, -0.3, 0.0, 0.7, 3.0] {
            let (pd, pr) = (direct.finest.pressure_at(x), rest.finest.pressure_at(x));
            assert!((pd - e * pr).abs() < 1e-9, "p({x}): {pd} vs {}", e * pr);
        }
    }
}

#[test]
fn torque_from_the_shear_equals_the_moment_identity() {
    // T = ∫τ dx is one quadrature (of the shear), I, F, A three others: T = (1−ω)I − (F+A)/2
    // must hold to rounding at every η and ω, and A (zero for the Winkler layer, whose K
    // commutes with d/dx and is self-adjoint) is computed, not assumed.
    for omega in [-0.9, 0.0, 0.5, 1.0] {
        for eta in [1e-3, 0.2, 1.0, 10.0, 100.0] {
            let s = refined(eta, omega);
            let l = &s.finest.loads;
            let identity = (1.0 - omega) * l.inverse_gap - (l.form + l.asymmetry) / 2.0;
            let scale = l.inverse_gap.abs() + l.form.abs();
            // The torque's δC comes from solvability, the moments' from the collocation: they
            // agree to the discretisation error, which the ladder's estimates carry.
            let r = &s.loads;
            let discretisation = r.axial_torque.error()
                + (1.0 - omega).abs() * r.inverse_gap.error()
                + r.form.error() / 2.0;
            assert!(
                (l.axial_torque - identity).abs()
                    < 1e-13 * scale * (s.nodes() as f64).sqrt() + discretisation,
                "η = {eta}, ω = {omega}: T {} against {identity}",
                l.axial_torque
            );
            assert!(l.asymmetry.abs() < 1e-12 * scale, "A = {}", l.asymmetry);
            // The drag is the pressure's and the shear's x-force: D = −F − T.
            assert!((l.drag + l.form + l.axial_torque).abs() < 1e-13 * scale);
        }
    }
}

#[test]
fn no_entrainment_is_pure_couette_shear() {
    // ω = −1: the surfaces move in opposite directions at equal speed, nothing is entrained,
    // p ≡ 0 at every softness, τ = 2/h₀: T = 2I₀ = 2π, D = −2π, L = 0 — exactly.
    for eta in [1e-8, 1.0, 1e3, 1e4] {
        let s = refined(eta, -1.0);
        assert_eq!(s.lift.value(), 0.0, "η = {eta}");
        assert!(s.finest.pressure.iter().all(|&p| p == 0.0));
        assert!((s.loads.axial_torque.value() - 2.0 * PI).abs() < 1e-14);
        assert!((s.loads.drag.value() + 2.0 * PI).abs() < 1e-14);
    }
}

#[test]
fn tiny_softness_keeps_the_torques_relative_accuracy() {
    // At ω = 0 the torque is O(η²) (T₀ = 0) beneath O(1) terms of the shear: a quadrature of
    // τ itself would be rounding noise ~1e-16 at η = 1e-8 (relative error 1). The shifts are
    // integrated directly, and δC by solvability with its odd part dropped (the Newton unknown
    // C − C₀ carries an absolute rounding ~εη: with it T(1e-30) was 6e-45 against
    // T₂η² = 5e-61), so T/η² at η = 1e-8 and 1e-30 matches η = 1e-4 (T₄η²/T₂ ~ 1e-8 there).
    let exact = exact_moments(4);
    let torque = exact.axial_torque(&rotation(0, 1));
    let (t2, t4) = (torque[2].to_f64() * PI, torque[4].to_f64() * PI);
    for eta in [1e-4, 1e-8, 1e-30] {
        let s = refined(eta, 0.0);
        let t = &s.loads.axial_torque;
        let series = t2 * eta * eta + t4 * eta.powi(4);
        eprintln!(
            "T₂ = {t2:.16e}; η = {eta:e}: T/η² = {:.16e}, {t:?}",
            t.value() / (eta * eta)
        );
        assert!(
            rel(t.value(), series) < 1e-13,
            "η = {eta}: {t:?} vs {series}"
        );
        assert!(t.relative_error() < 1e-10, "{t:?}");
    }
    // The torque-free rotation at η = 1e-30: ω* = ω₂η² = (21/256)·1e-60 to rounding.
    let f = free_rotation(1e-30, &RefinedParams::default()).unwrap();
    let w2 = 21.0 / 256.0;
    assert!(
        rel(f.rotation_rate.value() / 1e-60, w2) < 1e-10,
        "{:?}",
        f.rotation_rate
    );
    assert!((f.rotation_rate.value() - w2 * 1e-60).abs() <= f.rotation_rate.error() + 1e-70);
    // The drag at rest is O(1): full accuracy at every η.
    assert!((refined(1e-30, 0.0).loads.drag.value() + 2.0 * PI).abs() < 1e-14);
    // Below the ladder's linear threshold (η p subnormal) the even shift is scaled by η².
    let s = refined(1e-160, 0.5);
    assert!((s.loads.axial_torque.value() + PI).abs() < 1e-14);
    assert!((s.loads.drag.value() + 2.0 * PI).abs() < 1e-14);
}

#[test]
fn large_softness_loads_are_finite_and_converged() {
    // η = 1e3 and 1e4 (the domain's top) at rest and η = 5e3 rolling (effective softness 1e4):
    // no overflow, the identity holds, and the ladder's estimates are small and honest.
    for (eta, omega) in [(1e3, 0.0), (1e4, 0.0), (5e3, 1.0)] {
        let s = refined(eta, omega);
        let l = &s.loads;
        eprintln!(
            "η = {eta}, ω = {omega}: D {:?}, T {:?}",
            l.drag, l.axial_torque
        );
        for v in [&l.drag, &l.axial_torque, &l.inverse_gap, &l.form] {
            assert!(v.is_finite() && v.relative_error() < 1e-8, "{v:?}");
        }
        // The drag falls as the layer softens (the gap opens): |D| < 2π, D < 0.
        assert!(l.drag.value() < 0.0 && l.drag.value() > -2.0 * PI);
    }
}

#[test]
fn free_rotation_converges_under_refinement_with_an_honest_error() {
    // At η = O(1) the default ladder's ω* against a finer ladder's: the difference must lie
    // inside the default's error estimate, and T(η, ω*) must be zero on the finest grid.
    // η = 1e3: the first secant step in ω is too large for Newton on the coarse grids (it
    // failed with "continuation … stalled"); it is taken in halves.
    for eta in [0.5, 2.0, 1e3] {
        let coarse = free_rotation(eta, &RefinedParams::default()).unwrap();
        let fine = free_rotation(
            eta,
            &RefinedParams {
                coarsest_nodes: 129,
                relative_tolerance: 1e-12,
                ..RefinedParams::default()
            },
        )
        .unwrap();
        let (c, f) = (&coarse.rotation_rate, &fine.rotation_rate);
        eprintln!(
            "η = {eta}: ω* {c:?} (finer {f:?}), levels {:?}",
            coarse.levels
        );
        assert!((c.value() - f.value()).abs() <= c.error(), "{c:?} vs {f:?}");
        assert!(c.error() < 1e-9 && c.value() > 0.0);
        let last = coarse.levels.last().unwrap();
        // The secant stops at steps of a few ulps of max(ω, η) (T carries O(εη) noise), so
        // the torque left at the root scales with η: 3e-10 at η = 1e3, where dT/dω ≈ 700.
        assert!(
            last.torque.abs() < 1e-12 * eta.max(1.0),
            "T(ω*) = {}",
            last.torque
        );
        // The freely rotating body: solved directly at ω*, its torque vanishes.
        let at_root = refined(eta, c.value());
        assert!(at_root.loads.axial_torque.value().abs() < 1e-9);
    }
}

/// The coefficients of T(η, ω) = Σ T_k(ω) ηᵏ and D(η, ω) at fixed ω by Cauchy integrals of
/// full solves at complex η on |η| = r (a method sharing no code with the exact engine). The
/// series in η at ω has radius 0.299/(1+ω): r = 0.1/(1+ω) keeps aliasing (r/R)^32 ~ 1e-15.
fn cauchy_loads(omega: f64) -> asym::numeric::cauchy::LoadTaylor {
    let e = 1.0 + omega;
    let circle = CauchyCircle {
        radius: 0.1 / e.max(1.0),
        points: 32,
        conjugate_symmetry: true,
    };
    let params = SolverParams {
        nodes: 65,
        rotation: omega,
        ..SolverParams::default()
    };
    taylor_coefficients(&circle, &params).unwrap().loads
}

#[test]
fn cauchy_coefficients_obey_the_rotation_law_and_parity() {
    // Independently at each ω: T_k(ω) = (1+ω)^k [(1−ω) I_k − (1+ω) F_k/2] and
    // D_k(ω) = −(1+ω)^{k+1} F_k − T_k(ω) with the ω = 0 coefficients; odd orders vanish.
    let rest = cauchy_loads(0.0);
    let (ri, rf) = (rest.inverse_gap.estimates(), rest.form.estimates());
    assert!((rest.drag.coefficients[0] + 2.0 * PI).abs() < 1e-13);
    assert!(rest.axial_torque.coefficients[0].abs() < 1e-13);
    for omega in [0.5, 1.0] {
        let moving = cauchy_loads(omega);
        let (mt, md) = (moving.axial_torque.estimates(), moving.drag.estimates());
        let e: f64 = 1.0 + omega;
        for k in 0..8 {
            let (ik, fk) = (ri[k].value(), rf[k].value());
            let tk = e.powi(k as i32) * ((1.0 - omega) * ik - e * fk / 2.0);
            let dk = -e.powi(k as i32 + 1) * fk - tk;
            let got_t = mt[k].value();
            let got_d = md[k].value();
            let law_error = e.powi(k as i32 + 1) * (ri[k].error() + rf[k].error());
            let tol = 10.0 * (mt[k].error() + md[k].error() + law_error) + 1e-13;
            eprintln!(
                "ω = {omega}, k = {k}: T_k {got_t:e} (law {tk:e}), D_k {got_d:e} (law {dk:e})"
            );
            assert!((got_t - tk).abs() < tol, "k = {k}");
            assert!((got_d - dk).abs() < tol, "k = {k}");
            if k % 2 == 1 {
                assert!(got_t.abs() < tol && got_d.abs() < tol, "odd order {k}");
            }
        }
    }
}

/// The exact moments F_k, I_k, A_k (over π) of the thin layer from the recursion, through `k`.
fn exact_moments(k: usize) -> asym::forces::LoadMoments<asym::exact::Rational> {
    use asym::perturb::recursion::{derive_with, Questions};
    let s = derive_with(
        &asym::contact::Cylinder,
        &asym::response::Winkler,
        k,
        Questions { loads: true },
        |_| {},
    )
    .unwrap();
    let l = s.loads.unwrap();
    asym::forces::LoadMoments::new(l.form, l.inverse_gap, l.asymmetry).unwrap()
}

fn rotation(n: i64, d: i64) -> asym::forces::Rotation {
    asym::forces::Rotation::new(asym::exact::Rational::ratio(n, d)).unwrap()
}

#[test]
fn cauchy_integrals_confirm_the_exact_drag_and_torque() {
    // The exact D_k(ω), T_k(ω) (rationals × π, from the recursion and the lead's load
    // formulas) against Cauchy integrals of full solves at complex η, solved at that ω with
    // both surface speeds: no code in common with the exact engine.
    let exact = exact_moments(8);
    for (n, d) in [(0, 1), (1, 2), (1, 1)] {
        let w = rotation(n, d);
        let omega = w.to_f64();
        let numeric = cauchy_loads(omega);
        let (drag, torque) = (exact.drag(&w), exact.axial_torque(&w));
        let (nd, nt) = (numeric.drag.estimates(), numeric.axial_torque.estimates());
        for k in 0..=8 {
            for (name, ex, num) in [("D", &drag[k], &nd[k]), ("T", &torque[k], &nt[k])] {
                let v = ex.to_f64() * PI;
                let diff = (num.value() - v).abs();
                eprintln!(
                    "ω = {omega}, {name}_{k}: exact {v:.15e}, Cauchy {:.15e} ± {:.1e}",
                    num.value(),
                    num.error()
                );
                assert!(
                    diff <= 3.0 * num.error() + 1e-14 * v.abs(),
                    "ω = {omega}, {name}_{k}: {v} vs {num:?}"
                );
                // Many digits where the coefficient is not zero by parity.
                if k % 2 == 0 && v != 0.0 {
                    assert!(
                        diff <= 1e-8 * v.abs(),
                        "ω = {omega}, {name}_{k}: only {:.1e} relative",
                        diff / v.abs()
                    );
                }
            }
        }
    }
    // The rigid classical values, exactly: D₀ = −2π at every ω, T₀ = 0 at rest.
    assert_eq!(exact.drag(&rotation(0, 1))[0].to_f64(), -2.0);
    assert!(exact.axial_torque(&rotation(0, 1))[0].is_zero());
}

/// ω*(η) as a power series from float moment series (I, F, A at ω = 0, true values) by the
/// torque balance ω = (I − B)/(I + B) at ζ = (1+ω)η, B = (F + A)/2, iterated on truncated
/// series (each pass fixes one more order): this test's own series arithmetic, not the
/// library's Lagrange inversion.
fn rotation_rate_series(i: &[f64], f: &[f64], a: &[f64]) -> Vec<f64> {
    let k = i.len() - 1;
    let mul = |x: &[f64], y: &[f64]| -> Vec<f64> {
        (0..=k)
            .map(|n| (0..=n).map(|j| x[j] * y[n - j]).sum())
            .collect()
    };
    let div = |x: &[f64], y: &[f64]| -> Vec<f64> {
        let mut q = vec![0.0; k + 1];
        for n in 0..=k {
            let s: f64 = (1..=n).map(|j| y[j] * q[n - j]).sum();
            q[n] = (x[n] - s) / y[0];
        }
        q
    };
    let mut w = vec![0.0; k + 1];
    for _ in 0..=k {
        // ζ = η(1 + w(η)).
        let mut zeta = vec![0.0; k + 1];
        zeta[1] = 1.0;
        zeta[2..=k].copy_from_slice(&w[1..k]);
        let (mut iz, mut bz) = (vec![0.0; k + 1], vec![0.0; k + 1]);
        let mut power = vec![0.0; k + 1];
        power[0] = 1.0;
        for j in 0..=k {
            let b = (f[j] + a[j]) / 2.0;
            for n in 0..=k {
                iz[n] += i[j] * power[n];
                bz[n] += b * power[n];
            }
            power = mul(&power, &zeta);
        }
        let num: Vec<f64> = iz.iter().zip(&bz).map(|(x, y)| x - y).collect();
        let den: Vec<f64> = iz.iter().zip(&bz).map(|(x, y)| x + y).collect();
        w = div(&num, &den);
    }
    w
}

#[test]
fn free_rotation_series_is_confirmed_independently() {
    // ω*_k exact (the lead's Lagrange inversion of the recursion's moments) against (a) the
    // same balance solved on Cauchy moments by this test's own series arithmetic, and (b) the
    // full solver's torque-free ω*(η) at small η, a root in ω of full solves.
    let exact = exact_moments(16);
    let rates = exact.rotation_rate().unwrap();
    assert!(rates[0].is_zero() && rates[1].is_zero(), "ω* starts at η²");
    // ω*₂ = (I₂ − Γ₂)/(2π) for the cylinder (over π: I₂ − F₂/2, divided by 2).
    let w2 = rates[2].to_f64();
    let (i2, f2) = (exact.inverse_gap[2].to_f64(), exact.form[2].to_f64());
    assert!((w2 - (i2 - f2 / 2.0) / 2.0).abs() < 1e-15, "ω*₂ = {w2}");
    let rest = cauchy_loads(0.0);
    let take = |t: &asym::numeric::cauchy::TaylorCoefficients| t.coefficients[..=8].to_vec();
    let numeric = rotation_rate_series(
        &take(&rest.inverse_gap),
        &take(&rest.form),
        &take(&rest.asymmetry),
    );
    for k in 0..=8 {
        let v = rates[k].to_f64();
        eprintln!(
            "ω*_{k}: exact {v:.15e}, from Cauchy moments {:.15e}",
            numeric[k]
        );
        // Nonzero orders to 1e-9 relative; the odd ones (zero by parity) to the circle's
        // noise, which grows like r^{-k}.
        let tol = if v == 0.0 {
            1e-10 * 4f64.powi(k as i32)
        } else {
            1e-9 * v.abs()
        };
        assert!(
            (numeric[k] - v).abs() <= tol,
            "ω*_{k}: {} vs {v}",
            numeric[k]
        );
    }
    let sum = |eta: f64| -> f64 {
        rates
            .iter()
            .enumerate()
            .map(|(k, r)| r.to_f64() * eta.powi(k as i32))
            .sum()
    };
    for eta in [1e-3, 0.02, 0.05] {
        let f = free_rotation(eta, &RefinedParams::default()).unwrap();
        let series = sum(eta);
        // Truncated after η¹⁶: the orders alternate and grow by about 6 per two, so twice the
        // last term bounds the rest (1e-17 at η = 0.05).
        let truncation = 2.0 * (rates[16].to_f64() * eta.powi(16)).abs();
        eprintln!("η = {eta}: ω* {:?}, series {series:e}", f.rotation_rate);
        assert!(
            (f.rotation_rate.value() - series).abs() <= f.rotation_rate.error() + truncation,
            "η = {eta}: {:?} vs {series}",
            f.rotation_rate
        );
        assert!(f.rotation_rate.relative_error() < 1e-9);
    }
}

#[test]
fn rotation_extremes_of_the_domain() {
    // ω = ±10 (the domain's ends): the entrainment 11 or −9 makes the effective softness
    // (1+ω)η large or negative; the direct solve must still be the rescaled one.
    for omega in [10.0, -10.0] {
        let e = 1.0 + omega;
        let direct = refined(0.5, omega);
        let rest = refined((e * 0.5f64).abs(), 0.0);
        // Negative effective softness: p(x; −ζ) = −p(−x; ζ), so L(−ζ) = −L(ζ), I and F even.
        let s = e.signum();
        assert!(
            rel(direct.lift.value(), e * s * rest.lift.value()) < 1e-9,
            "ω = {omega}: {:?} vs {:?}",
            direct.lift,
            rest.lift
        );
        assert!(
            rel(
                direct.loads.inverse_gap.value(),
                rest.loads.inverse_gap.value()
            ) < 1e-9
        );
        assert!(rel(direct.loads.form.value(), e * rest.loads.form.value()) < 1e-9);
    }
}

#[test]
fn solve_reports_forces_with_units_and_the_paper_slip() {
    let v = crate::asym_json(&[
        "solve",
        "thin-layer",
        "--eta",
        "0.5",
        "--forces",
        "--omega",
        "0.5",
        "--format",
        "json",
    ]);
    let f = &v["records"]["forces"]["values"];
    let drag = f["drag"]["value"].as_f64().unwrap();
    let torque = f["axial_torque"]["value"].as_f64().unwrap();
    assert_eq!(f["drag"]["error_kind"], "estimate");
    assert!(f["drag"]["error"].as_f64().unwrap() < 1e-9);
    assert!(f["drag_unit"].as_str().unwrap().contains("μV√(2R/h₀)"));
    assert!(f["axial_torque_unit"]
        .as_str()
        .unwrap()
        .contains("μVR√(2R/h₀)"));
    // Against the library at the same ω.
    let s = refined(0.5, 0.5);
    assert!((drag - s.loads.drag.value()).abs() < 1e-12);
    assert!((torque - s.loads.axial_torque.value()).abs() < 1e-12);
    let checks = v["checks"].as_array().unwrap();
    let slip = checks
        .iter()
        .find(|c| c["source"].as_str().unwrap_or("").contains("fscale"))
        .expect("the rotation-scaling check");
    assert_eq!(slip["verdict"], "paper_slip", "{slip}");
    let ours = slip["ours"].as_f64().unwrap();
    assert_eq!(
        slip["claimed"].as_f64().unwrap(),
        0.25,
        "the paper's (1 − ω)²"
    );
    assert!(
        (ours - 2.25).abs() < 1e-9,
        "L(η,ω)/L(η,0) = {ours}, (1+ω)² = 2.25"
    );
}

#[test]
fn free_rotation_on_the_command_line() {
    let v = crate::asym_json(&[
        "solve",
        "thin-layer",
        "--eta",
        "1",
        "--free-rotation",
        "--format",
        "json",
    ]);
    let r = &v["records"]["free_rotation"]["values"]["rotation_rate"];
    let lib = free_rotation(1.0, &RefinedParams::default()).unwrap();
    assert!((r["value"].as_f64().unwrap() - lib.rotation_rate.value()).abs() < 1e-14);
    assert_eq!(r["error_kind"], "estimate");
}

#[test]
fn bad_rotation_input_exits_2_naming_value_and_range() {
    for (args, needles) in [
        (
            &["solve", "thin-layer", "--eta", "1", "--omega", "11"][..],
            &["11", "10"][..],
        ),
        (
            &[
                "solve",
                "degenerate",
                "--n",
                "2",
                "--eta",
                "1",
                "--omega",
                "0.5",
            ][..],
            &["--omega 0.5", "not modelled"][..],
        ),
        (
            &[
                "solve",
                "degenerate",
                "--n",
                "2",
                "--eta",
                "1",
                "--free-rotation",
            ][..],
            &["not modelled"][..],
        ),
        (
            &[
                "solve",
                "thin-layer",
                "--eta",
                "1",
                "--omega",
                "0.5",
                "--free-rotation",
            ][..],
            &["--omega 0.5", "--free-rotation"][..],
        ),
        (
            &[
                "sweep",
                "thin-layer",
                "--eta",
                "1..2",
                "--points",
                "2",
                "--omega",
                "nan",
            ][..],
            &["nan"][..],
        ),
    ] {
        let out = crate::asym(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        for n in needles {
            assert!(err.contains(n), "{args:?}: {err}");
        }
    }
}

#[test]
fn degenerate_and_sweep_forces_on_the_command_line() {
    // The degenerate contact at rest: D = −F − T with the moments reported alongside.
    let v = crate::asym_json(&[
        "solve",
        "degenerate",
        "--n",
        "2",
        "--eta",
        "1",
        "--forces",
        "--format",
        "json",
    ]);
    let f = &v["records"]["forces"]["values"];
    let val = |k: &str| f[k]["value"].as_f64().unwrap();
    assert!((val("drag") + val("form") + val("axial_torque")).abs() < 1e-12);
    assert!((val("axial_torque") - (val("inverse_gap") - val("form") / 2.0)).abs() < 1e-12);
    // A sweep with --omega has the drag and torque columns, checked against the library row
    // by row.
    let v = crate::asym_json(&[
        "sweep",
        "thin-layer",
        "--eta",
        "0.5..1",
        "--points",
        "2",
        "--omega",
        "1",
        "--format",
        "json",
    ]);
    let rows = v["tables"]["sweep"]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    for (row, eta) in rows.iter().zip([0.5, 1.0]) {
        let s = refined(eta, 1.0);
        let (d, tq) = (
            row["drag"]["value"].as_f64().unwrap(),
            row["axial_torque"]["value"].as_f64().unwrap(),
        );
        assert!((d - s.loads.drag.value()).abs() < 1e-9, "{row}");
        assert!((tq - s.loads.axial_torque.value()).abs() < 1e-9, "{row}");
        // Rolling without slip: the Couette shear (1 − ω)/h is gone, so T = −F/2 (A = 0)
        // and D = −F/2 = T.
        assert!((d - tq).abs() < 1e-9, "rolling: D = T, got {d} and {tq}");
    }
}

#[test]
fn forces_snapshots() {
    // What a user reads: text and LaTeX of a rotating solve with its loads and the paper-slip
    // check, and the text of a torque-free solve (digits beyond the sixth masked).
    let forces = [
        "solve",
        "thin-layer",
        "--eta",
        "0.5",
        "--forces",
        "--omega",
        "0.5",
    ];
    crate::masked_snapshot("solve_thin_layer_forces_text", &forces);
    let latex = [&forces[..], &["--format", "latex"]].concat();
    crate::masked_snapshot("solve_thin_layer_forces_latex", &latex);
    crate::masked_snapshot(
        "solve_thin_layer_free_rotation_text",
        &["solve", "thin-layer", "--eta", "1", "--free-rotation"],
    );
}

#[test]
fn tradeoff_and_sweep_plot_the_forces() {
    let dir = std::env::temp_dir().join(format!("asym-forces-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("tradeoff.svg");
    let v = crate::asym_json(&[
        "tradeoff",
        "thin-layer",
        "--points",
        "2",
        "--forces",
        "--plot",
        svg.to_str().unwrap(),
        "--format",
        "json",
    ]);
    let rows = v["tables"]["force_errors"]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    // At η = 1e-3 the series through η²⁰ is exact to the reference's accuracy, the two-term
    // one is wrong by D₄η⁴/D₀ ~ 1e-12; at η = 10 (beyond the radius 0.3) the series diverges
    // and only the solver is accurate.
    let err = |row: &serde_json::Value, key: &str| -> Option<f64> { row[key].as_f64() };
    let small = &rows[0];
    assert!(
        small["drag_series_20"].get("at_most").is_some()
            || err(small, "drag_series_20").unwrap() < 1e-12,
        "{small}"
    );
    let d2 = err(small, "drag_series_2").unwrap();
    assert!(d2 > 1e-14 && d2 < 1e-10, "{small}");
    let large = &rows[1];
    assert!(err(large, "drag_solve_65").unwrap_or(0.0) < 1e-6, "{large}");
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(plot.contains("D: series K=2") && plot.contains("T: solve N=65"));
    let svg = dir.join("sweep.svg");
    crate::asym_ok(&[
        "sweep",
        "thin-layer",
        "--eta",
        "1..2",
        "--points",
        "2",
        "--forces",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(
        plot.contains("axial torque") && plot.contains("drag"),
        "{plot}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn sweep_maximum_at_a_rotation_is_the_rotating_bodys() {
    // With --omega the maximum of L(η, ω) is searched at that ω (solved as given): it must sit
    // at η_max(0)/(1+ω) with L_max(ω) = (1+ω) L_max(0), by the rescaling.
    let max = |w: &str| {
        let v = crate::asym_json(&[
            "sweep",
            "thin-layer",
            "--eta",
            "0.5..3",
            "--points",
            "5",
            "--omega",
            w,
            "--format",
            "json",
        ]);
        let m = &v["records"]["maximum"]["values"];
        (
            m["eta"]["value"].as_f64().unwrap(),
            m["lift"]["value"].as_f64().unwrap(),
        )
    };
    let (eta0, l0) = max("0");
    let (eta1, l1) = max("1");
    assert!(rel(eta1, eta0 / 2.0) < 1e-8, "{eta1} vs {}", eta0 / 2.0);
    assert!(rel(l1, 2.0 * l0) < 1e-10, "{l1} vs {}", 2.0 * l0);
}
