//! Drag, axial torque and free rotation of the kernel responses at their first nonvanishing
//! order: the load moments F₁, I₁, A₁ of the causal (asymmetric) kernels — the Kelvin–Voigt
//! and poroelastic layers — by the wavenumber integrals of `asym::numeric::wavenumber` against
//! an x-space computation that shares no code with them (the memory integrals for h₁ = K[p₀],
//! the first-order Reynolds equation solved directly, plain Gauss–Legendre), their exact limits
//! at both ends of each parameter, and the extremes of the parameters.

use crate::kernels::{gauss, panels};
use asym::response::{PoroelasticLayer, ViscoelasticLayer};
use asym::scene::material::Material;
use std::f64::consts::PI;
use std::sync::OnceLock;

fn rule() -> &'static [(f64, f64)] {
    static R: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    R.get_or_init(|| gauss(24))
}

fn t(x: f64) -> f64 {
    1.0 / (1.0 + x * x)
}
fn p0(x: f64) -> f64 {
    2.0 * x * t(x).powi(2)
}
/// d/dx of 2x/(1+x²)², differentiated by hand: 2t² − 8x²t³.
fn dp0(x: f64) -> f64 {
    2.0 * t(x).powi(2) - 8.0 * x * x * t(x).powi(3)
}

/// (F₁, I₁, A₁) for the response h₁ = `h1`(x), straight from the definitions: I₁ = −∫h₁/h₀²,
/// A₁ = ∫h₁′p₀ = −∫h₁p₀′, and F₁ = 2∫x p₁ = −∫x²p₁′ with p₁′ = C₁t³ − 6t³h₁ − 3t h₁p₀′ from the
/// first-order Reynolds equation, C₁ by solvability ∫p₁′ = 0. In θ = arctan x, 48 panels.
fn x_space_moments(h1: &dyn Fn(f64) -> f64) -> [f64; 3] {
    let edges: Vec<f64> = (0..=48).map(|i| -PI / 2.0 + PI * i as f64 / 48.0).collect();
    // The nodes once, with h₁ there: the memory integral is the costly part.
    let mut nodes = Vec::new();
    for w in edges.windows(2) {
        let (m, h) = (0.5 * (w[0] + w[1]), 0.5 * (w[1] - w[0]));
        for &(u, wt) in rule() {
            let th: f64 = m + h * u;
            let x = th.tan();
            let jac = wt * h / th.cos().powi(2);
            nodes.push((x, jac, h1(x)));
        }
    }
    let int = |f: &dyn Fn(f64, f64) -> f64| nodes.iter().map(|&(x, j, h)| j * f(x, h)).sum::<f64>();
    let inverse_gap = -int(&|x, h| t(x).powi(2) * h);
    let asymmetry = -int(&|x, h| h * dp0(x));
    let t3 = int(&|x, _| t(x).powi(3));
    let c1 = int(&|x, h| (6.0 * t(x).powi(3) + 3.0 * t(x) * dp0(x)) * h) / t3;
    let dp1 = |x: f64, h: f64| c1 * t(x).powi(3) - 6.0 * t(x).powi(3) * h - 3.0 * t(x) * h * dp0(x);
    let form = -int(&|x, h| x * x * dp1(x, h));
    [form, inverse_gap, asymmetry]
}

/// The Kelvin–Voigt layer's h₁ = (1/De)∫ₓ^∞ e^{(x−x′)/De} p₀(x′)dx′ = ∫₀^∞ e^{−s} p₀(x + De s) ds.
fn viscoelastic_h1(de: f64) -> impl Fn(f64) -> f64 {
    let width = 0.5 / de.max(1.0);
    let edges: Vec<f64> = (0..=(45.0 / width) as usize)
        .map(|i| i as f64 * width)
        .collect();
    move |x| panels(&|s| (-s).exp() * p0(x + de * s), &edges, rule())
}

/// The poroelastic layer's h₁ = (1−α)[p₀ + (8/π²)∫₀^∞ e^{−βs} p₀′(x + s) ds], β = γπ²/4.
fn poroelastic_h1(gamma: f64, solid: f64) -> impl Fn(f64) -> f64 {
    let beta = gamma * PI * PI / 4.0;
    let reach = (45.0 / beta).min(400.0);
    let width = 0.25f64.min(0.5 / beta);
    let edges: Vec<f64> = (0..=(reach / width).ceil() as usize)
        .map(|i| i as f64 * width)
        .collect();
    move |x| {
        solid
            * (p0(x)
                + 8.0 / (PI * PI) * panels(&|s| (-beta * s).exp() * dp0(x + s), &edges, rule()))
    }
}

/// `e` against `reference`, itself known to a relative `tolerance` (a limit's neglected order,
/// or the x-space quadrature): agreement, a stated error below 1e-12, and a stated error that
/// contains the difference up to the reference's own (at least its rounding, 1e-14).
fn close(what: &str, e: &asym::value::Estimate, reference: f64, tolerance: f64) {
    assert!(
        (e.value() - reference).abs() <= tolerance.max(1e-12) * reference.abs(),
        "{what}: {} against the reference {reference} (relative {:e}), stated error {:e}",
        e.value(),
        (e.value() - reference).abs() / reference.abs(),
        e.error()
    );
    assert!(
        e.error() <= 1e-12 * e.value().abs(),
        "{what}: stated error {:e} of {}",
        e.error(),
        e.value()
    );
    assert!(
        (e.value() - reference).abs() <= e.error() + tolerance.max(1e-14) * reference.abs(),
        "{what}: the stated error {:e} does not contain the difference {:e}",
        e.error(),
        (e.value() - reference).abs()
    );
}

fn loads(l: &asym::numeric::wavenumber::FirstOrderLoads) -> [&asym::value::Estimate; 3] {
    [&l.form, &l.inverse_gap, &l.asymmetry]
}
const NAMES: [&str; 3] = ["F₁", "I₁", "A₁"];

#[test]
fn viscoelastic_load_moments_agree_with_the_x_space_memory_integral() {
    for de in [0.1, 0.5, 1.0, 3.0] {
        let wave = ViscoelasticLayer::at(de).unwrap().first_order_loads();
        let x = x_space_moments(&viscoelastic_h1(de));
        for ((e, r), name) in loads(&wave).into_iter().zip(x).zip(NAMES) {
            close(&format!("{name} at De = {de}"), e, r, 1e-13);
        }
    }
}

#[test]
fn poroelastic_load_moments_agree_with_the_x_space_memory_integral() {
    for (gamma, solid) in [(0.3, 1.0), (1.0, 0.5), (4.0, 1.0)] {
        let layer = PoroelasticLayer::new(gamma, 1.0 - solid).unwrap();
        let wave = layer.first_order_loads();
        let x = x_space_moments(&poroelastic_h1(gamma, solid));
        for ((e, r), name) in loads(&wave).into_iter().zip(x).zip(NAMES) {
            close(
                &format!("{name} at γ = {gamma}, 1 − α = {solid}"),
                e,
                r,
                1e-13,
            );
        }
    }
}

/// The limits, from the x-space formulas above with h₁ = p₀′ (K → 1 + De d/dx) and h₁ = t
/// (K[p₀] → −∫p₀ = t): the same moments as the wavenumber route's, but computed here from x.
fn derivative_limit() -> [f64; 3] {
    x_space_moments(&dp0)
}
fn antiderivative_limit() -> [f64; 3] {
    x_space_moments(&t)
}

#[test]
fn the_limits_are_the_derivative_and_antiderivative_kernels() {
    // The hand values from ∫tⁿdx = π(2n−3)!!/(2n−2)!!, confirmed by the x-space quadrature.
    for (got, want) in derivative_limit()
        .into_iter()
        .zip([-9.0 / 8.0, -5.0 / 16.0, -3.0 / 4.0])
    {
        assert!((got - want * PI).abs() < 1e-13, "{got} against {want}π");
    }
    for (got, want) in antiderivative_limit()
        .into_iter()
        .zip([-3.0 / 4.0, -3.0 / 8.0, -1.0 / 4.0])
    {
        assert!((got - want * PI).abs() < 1e-13, "{got} against {want}π");
    }
}

#[test]
fn viscoelastic_moments_at_the_ends_of_de() {
    // De → 0: K̂ = 1 + ik De + O(De²), so M₁/De → the derivative kernel's (relative O(De²)).
    let d = derivative_limit();
    for de in [1e-7, 1e-100, 1e-300] {
        let l = ViscoelasticLayer::at(de).unwrap().first_order_loads();
        for ((e, r), name) in loads(&l).into_iter().zip(d).zip(NAMES) {
            // The neglected order: Im K̂ − k De = −k³De³/(1 + k²De²).
            close(&format!("{name} at De = {de:e}"), e, r * de, 10.0 * de * de);
        }
    }
    // De → ∞: Im K̂ → 1/(k De), so De·M₁ → the antiderivative kernel's (relative O(1/De)).
    let a = antiderivative_limit();
    for de in [1e13, 1e100, 1e150] {
        let l = ViscoelasticLayer::at(de).unwrap().first_order_loads();
        for ((e, r), name) in loads(&l).into_iter().zip(a).zip(NAMES) {
            // The neglected order: Im K̂ − 1/(k De) = −1/(k De(1 + k²De²)), relative (2π/3)/De
            // for F₁ (from q ≈ −k near k = 0).
            close(&format!("{name} at De = {de:e}"), e, r / de, 3.0 / de);
        }
    }
    // De = 0 is the Winkler layer, symmetric: every moment vanishes exactly.
    let w = ViscoelasticLayer::at(0.0).unwrap().first_order_loads();
    for e in loads(&w) {
        assert_eq!((e.value(), e.error()), (0.0, 0.0), "{e:?}");
    }
}

#[test]
fn poroelastic_moments_at_the_ends_of_gamma() {
    let c = 8.0 / (PI * PI);
    // γ → 0: Im K̂ = c βk/(β² + k²) → c β/k, M₁ → c β × the antiderivative kernel's (relative O(β)).
    let a = antiderivative_limit();
    for (gamma, solid) in [(1e-14, 1.0), (1e-200, 0.25)] {
        let beta = gamma * PI * PI / 4.0;
        let l = PoroelasticLayer::new(gamma, 1.0 - solid)
            .unwrap()
            .first_order_loads();
        for ((e, r), name) in loads(&l).into_iter().zip(a).zip(NAMES) {
            // The neglected order: c β³/(k(β² + k²)), relative O(β).
            close(
                &format!("{name} at γ = {gamma:e}"),
                e,
                solid * c * beta * r,
                4.0 * beta,
            );
        }
    }
    // γ → ∞: Im K̂ → c k/β, M₁ → (c/β) × the derivative kernel's (relative O(1/β²)).
    let d = derivative_limit();
    for gamma in [1e8, 1e200] {
        let beta = gamma * PI * PI / 4.0;
        let l = PoroelasticLayer::new(gamma, 0.0)
            .unwrap()
            .first_order_loads();
        for ((e, r), name) in loads(&l).into_iter().zip(d).zip(NAMES) {
            // The neglected order: c k³/(β(β² + k²)), relative O(1/β²).
            close(
                &format!("{name} at γ = {gamma:e}"),
                e,
                c / beta * r,
                20.0 / (beta * beta),
            );
        }
    }
    // γ = 0: a Winkler layer of stiffness 1/(1 − 8/π²), symmetric: exactly zero.
    let w = PoroelasticLayer::new(0.0, 0.0).unwrap().first_order_loads();
    for e in loads(&w) {
        assert_eq!((e.value(), e.error()), (0.0, 0.0), "{e:?}");
    }
}

// ---------------------------------------------------------------------------------------
// The symmetric kernels: drag and torque start at η², from the grid engine.

use asym::contact::DegenerateContact;
use asym::numeric::grid_series::{grid_loads, GridKernel};
use asym::numeric::slider::slider_loads2;

#[test]
fn grid_moments_of_the_rigid_and_symmetric_first_orders() {
    // Order 0 is the rigid cylinder's F₀ = 2π, I₀ = π; order 1 vanishes for a symmetric kernel
    // (computed, not assumed), and A_k for every k.
    for kernel in [
        GridKernel::Winkler,
        GridKernel::HalfSpace {
            log_y: 1000f64.ln(),
        },
    ] {
        let (_, l) = grid_loads(&DegenerateContact::cylinder(), &kernel, 3, 1024);
        assert!((l.form[0] - 2.0 * PI).abs() < 1e-13, "{kernel:?}: {l:?}");
        assert!((l.inverse_gap[0] - PI).abs() < 1e-13, "{kernel:?}: {l:?}");
        for k in [1, 3] {
            assert!(
                l.form[k].abs() < 1e-11 && l.inverse_gap[k].abs() < 1e-11,
                "{kernel:?}: {l:?}"
            );
        }
        // The half-space's A₂ converges like N⁻³ (6e-8 at N = 1024; 9e-10 at 4096).
        for a in &l.asymmetry {
            assert!(
                a.abs() < 1e-7 * (1.0 + l.form[2].abs()),
                "{kernel:?}: {l:?}"
            );
        }
        assert!(
            l.form[2].abs() > 0.1 && l.inverse_gap[2].abs() > 0.1,
            "{l:?}"
        );
    }
}

#[test]
fn slider_second_order_moments_follow_their_exact_log_y_law() {
    // F₂(Y) − F₂(1) = −(3π³/8) log Y, I₂(Y) − I₂(1) = −(3π³/16) log Y: the log Y part of h₂ is the
    // constant L₁ log Y = (3π²/8) log Y, whose weights integrate to −π and −π/2.
    let base = slider_loads2(0.0);
    for e in &base {
        assert!(e.error() < 1e-12 * e.value().abs(), "{e:?}");
    }
    for log_y in [-30.0, 1000f64.ln(), 300.0] {
        let at = slider_loads2(log_y);
        let slopes = [-3.0 * PI.powi(3) / 8.0, -3.0 * PI.powi(3) / 16.0];
        for ((e, b), s) in at.iter().zip(&base).zip(slopes) {
            let want = b.value() + s * log_y;
            assert!(
                (e.value() - want).abs() <= e.error() + b.error() + 1e-13 * want.abs(),
                "log Y = {log_y}: {e:?} against {want}"
            );
        }
    }
}

// ---------------------------------------------------------------------------------------
// The exact engine on model kernels: the limits' values and the grid engine's moments.

use asym::contact::Cylinder;
use asym::exact::{ClassError, ClassFunction, Rational};
use asym::perturb::recursion::{derive_with, Questions};
use asym::response::{ClassResponse, ThinIncompressible, Winkler};

/// K = d/dx, the Kelvin–Voigt layer's De → 0 slope and the poroelastic γ → ∞ one.
struct Derivative;
impl ClassResponse for Derivative {
    fn pi_power(&self) -> u32 {
        0
    }
    fn act<F: ClassFunction>(&self, f: &F) -> Result<F, ClassError> {
        Ok(f.derivative())
    }
}

/// K[f] = −∫_{−∞}^x f (symbol i/k), the De → ∞ and γ → 0 ends; K[p₀] = t.
struct Antiderivative;
impl ClassResponse for Antiderivative {
    fn pi_power(&self) -> u32 {
        0
    }
    fn act<F: ClassFunction>(&self, f: &F) -> Result<F, ClassError> {
        let a = f
            .decaying_antiderivative()?
            .ok_or(ClassError::LeavesClass("no decaying antiderivative"))?;
        Ok(a.scale(&Rational::from(-1)))
    }
}

fn exact_first_order_moments<R: ClassResponse>(r: &R) -> [f64; 3] {
    let s = derive_with(&Cylinder, r, 1, Questions { loads: true }, |_| {}).unwrap();
    let l = s.loads.unwrap();
    // Over π, like every coefficient of the class (a = 0 here).
    [&l.form[1], &l.inverse_gap[1], &l.asymmetry[1]].map(|q| q.to_f64() * PI)
}

#[test]
fn the_exact_engine_confirms_the_limit_kernels() {
    for (exact, x) in [
        (exact_first_order_moments(&Derivative), derivative_limit()),
        (
            exact_first_order_moments(&Antiderivative),
            antiderivative_limit(),
        ),
    ] {
        for ((e, v), name) in exact.into_iter().zip(x).zip(NAMES) {
            assert!(
                (e - v).abs() < 1e-13 * e.abs(),
                "{name}: exact {e} against x-space {v}"
            );
        }
    }
    // And so the wavenumber weights, through the viscoelastic layer's ends.
    let small = ViscoelasticLayer::at(1e-9).unwrap().first_order_loads();
    for (e, x) in loads(&small)
        .into_iter()
        .zip(exact_first_order_moments(&Derivative))
    {
        assert!(
            (e.value() / 1e-9 - x).abs() < 1e-12 * x.abs(),
            "{e:?} against {x}"
        );
    }
}

#[test]
fn grid_moments_match_the_exact_engine_for_winkler_and_the_thin_incompressible_layer() {
    const K: usize = 4;
    let ask = Questions { loads: true };
    let winkler = derive_with(&Cylinder, &Winkler, K, ask, |_| {}).unwrap();
    let thin = derive_with(&Cylinder, &ThinIncompressible, K, ask, |_| {}).unwrap();
    let (_, gw) = grid_loads(&DegenerateContact::cylinder(), &Winkler, K, 256);
    let (_, gt) = grid_loads(&DegenerateContact::cylinder(), &ThinIncompressible, K, 512);
    for (exact, grid, name) in [(winkler, gw, "Winkler"), (thin, gt, "thin incompressible")] {
        let l = exact.loads.unwrap();
        // The series' size: A_k and the odd orders are 0 exactly, their grid rounding is that
        // of the largest moments (the thin layer's grow fast: −p″ of −p″ of …).
        let size = 1.0
            + (0..=K)
                .map(|k| (l.form[k].to_f64() * PI).abs() + (l.inverse_gap[k].to_f64() * PI).abs())
                .fold(0.0, f64::max);
        for k in 0..=K {
            for (e, g, what) in [
                (&l.form[k], grid.form[k], "F"),
                (&l.inverse_gap[k], grid.inverse_gap[k], "I"),
                (&l.asymmetry[k], grid.asymmetry[k], "A"),
            ] {
                let e = e.to_f64() * PI;
                assert!(
                    (e - g).abs() < 1e-12 * size,
                    "{name} {what}_{k}: exact {e} against the grid's {g}"
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// The command line: `--forces [--omega W] [--free-rotation]`.

/// D_k(ω), T_k(ω) and ω*_k at the first order from (F₁, I₁, A₁), by the formulas of the issue
/// written out here (not through asym::forces).
fn first_order_loads_at(moments: [f64; 3], omega: f64) -> (f64, f64, f64) {
    let [f, i, a] = moments;
    let b = 0.5 * (f + a);
    let torque = (1.0 + omega) * ((1.0 - omega) * i - (1.0 + omega) * b);
    let drag = -(1.0 + omega).powi(2) * f - torque;
    (drag, torque, (i - b) / (2.0 * PI))
}

fn entry(json: &serde_json::Value, key: &str, order: usize) -> (f64, f64) {
    let e = &json["series"][key]["entries"][order];
    assert_eq!(e["order"], order, "{key}: {e}");
    (e["value"].as_f64().unwrap(), e["error"].as_f64().unwrap())
}

fn agrees(what: &str, (value, error): (f64, f64), reference: f64) {
    assert!(
        (value - reference).abs() <= error + 1e-13 * reference.abs()
            && error <= 1e-12 * reference.abs().max(1e-300),
        "{what}: {value} ± {error:e} against {reference}"
    );
}

#[test]
fn viscoelastic_and_poroelastic_forces_on_the_command_line() {
    let cases: [(&[&str], [f64; 3]); 2] = [
        (
            &["derive", "viscoelastic", "--de", "0.5"],
            x_space_moments(&viscoelastic_h1(0.5)),
        ),
        (
            &["derive", "poroelastic", "--gamma", "1", "--alpha", "0.5"],
            x_space_moments(&poroelastic_h1(1.0, 0.5)),
        ),
    ];
    for (scene, moments) in cases {
        for omega in ["0", "0.3", "1", "-10", "10"] {
            let args = [
                scene,
                &[
                    "--forces",
                    "--omega",
                    omega,
                    "--free-rotation",
                    "--format",
                    "json",
                ],
            ]
            .concat();
            let j = crate::asym_json(&args);
            let w: f64 = omega.parse().unwrap();
            // Order 0: the rigid cylinder, exactly.
            assert_eq!(
                j["series"]["drag"]["entries"][0]["exact"], "-2*pi",
                "{args:?}"
            );
            assert_eq!(entry(&j, "axial_torque", 0).0, -2.0 * PI * w, "{args:?}");
            let (drag, torque, rate) = first_order_loads_at(moments, w);
            agrees(&format!("D₁ {args:?}"), entry(&j, "drag", 1), drag);
            agrees(
                &format!("T₁ {args:?}"),
                entry(&j, "axial_torque", 1),
                torque,
            );
            agrees(
                &format!("ω*₁ {args:?}"),
                entry(&j, "rotation_rate", 1),
                rate,
            );
            for key in ["drag", "axial_torque", "rotation_rate"] {
                assert_eq!(
                    j["series"][key]["entries"].as_array().unwrap().len(),
                    2,
                    "{key}"
                );
            }
        }
        // No entrainment (ω = −1): no pressure, so every order beyond the rigid one is 0 exactly.
        let j =
            crate::asym_json(&[scene, &["--forces", "--omega", "-1", "--format", "json"]].concat());
        for key in ["drag", "axial_torque"] {
            assert_eq!(j["series"][key]["entries"][1]["exact"], "0", "{key}");
        }
        assert_eq!(entry(&j, "axial_torque", 0).0, 2.0 * PI);
        // Without --free-rotation there is no rotation_rate.
        assert!(j["series"]["rotation_rate"].is_null());
    }
}

#[test]
fn soft_slider_forces_start_at_second_order() {
    let j = crate::asym_json(&[
        "derive",
        "soft-slider",
        "--y",
        "1000",
        "--forces",
        "--free-rotation",
        "--format",
        "json",
    ]);
    let [f2, i2] = slider_loads2(1000f64.ln());
    for key in ["drag", "axial_torque", "rotation_rate"] {
        let e = &j["series"][key]["entries"][1];
        assert_eq!(
            e["exact"], "0",
            "{key}: order 1 vanishes for a symmetric kernel: {e}"
        );
    }
    // At ω = 0: T₂ = I₂ − F₂/2, D₂ = −F₂ − T₂, ω*₂ = (I₂ − F₂/2)/(2π) (A₂ = 0).
    let t2 = i2.value() - 0.5 * f2.value();
    let err = i2.error() + 0.5 * f2.error();
    for (key, want) in [
        ("axial_torque", t2),
        ("drag", -f2.value() - t2),
        ("rotation_rate", t2 / (2.0 * PI)),
    ] {
        let (v, e) = entry(&j, key, 2);
        assert!(
            (v - want).abs() <= 1e-13 * want.abs() && e <= 2.0 * err + 1e-13 * want.abs(),
            "{key}: {v} ± {e:e} against {want}"
        );
        assert!(e < 1e-11 * want.abs(), "{key}: {v} ± {e:e}");
    }
}

#[test]
fn forces_refuse_what_they_cannot_do_with_exit_2() {
    for (args, says) in [
        (
            &[
                "derive",
                "viscoelastic",
                "--de",
                "1",
                "--forces",
                "--omega",
                "11",
            ][..],
            "ω",
        ),
        (
            &[
                "derive",
                "viscoelastic",
                "--de",
                "1",
                "--forces",
                "--omega",
                "fast",
            ][..],
            "not a decimal",
        ),
        (
            &["derive", "poroelastic", "--gamma", "1", "--omega", "0.5"][..],
            "--forces",
        ),
        (
            &["derive", "incompressible", "--zeta", "0.05", "--forces"][..],
            "[0.1, 10]",
        ),
    ] {
        crate::asym_refuses(args, says);
    }
}

#[test]
fn a_sweep_carries_the_force_columns_of_its_points() {
    // Each row equals the single-value run at that point, and the ends reach the extremes of De.
    let j = crate::asym_json(&[
        "derive",
        "viscoelastic",
        "--de",
        "1e-100..1e100",
        "--points",
        "3",
        "--forces",
        "--omega",
        "0.5",
        "--free-rotation",
        "--format",
        "json",
    ]);
    let rows = j["tables"]["forces"]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 3);
    for row in rows {
        let de = row["de"].as_f64().unwrap();
        let one = crate::asym_json(&[
            "derive",
            "viscoelastic",
            "--de",
            &format!("{de:e}"),
            "--forces",
            "--omega",
            "0.5",
            "--free-rotation",
            "--format",
            "json",
        ]);
        for key in ["drag", "axial_torque", "rotation_rate"] {
            let (v, e) = entry(&one, key, 1);
            assert_eq!(
                row[key]["value"].as_f64().unwrap(),
                v,
                "{key} at De = {de:e}"
            );
            assert!(
                v != 0.0 && v.is_finite() && e <= 1e-12 * v.abs(),
                "{key} at De = {de:e}: {v} ± {e:e}"
            );
        }
    }
}

#[test]
fn the_slider_extrapolation_holds_on_the_moment_known_to_vanish() {
    // A₂ = 0 exactly (symmetric kernel); the grid gives it with the same N⁻³ error as F₂, I₂, so
    // the extrapolation of slider_loads2 applied to A₂ must land within its own stated error.
    let a = |n: usize| {
        grid_loads(
            &DegenerateContact::cylinder(),
            &GridKernel::HalfSpace {
                log_y: 1000f64.ln(),
            },
            2,
            n,
        )
        .1
        .asymmetry[2]
    };
    let (x, y, z) = (a(4096), a(8192), a(16384));
    let (fine, coarse) = (z + (z - y) / 7.0, y + (y - x) / 7.0);
    let f2 = slider_loads2(1000f64.ln())[0].value();
    let error = (fine - coarse).abs() + 1e-13 * (1.0 + f2.abs());
    assert!(
        fine.abs() <= error,
        "A₂ extrapolated to {fine:e}, stated error {error:e}"
    );
    // And it removes most of the raw error (the raw A₂ at N = 16384 is ~1e-11).
    assert!(
        fine.abs() < 0.3 * z.abs().max(1e-14),
        "{fine:e} against raw {z:e}"
    );
}

#[test]
fn snapshots_of_the_forces_in_text_and_latex() {
    crate::masked_snapshot(
        "viscoelastic_forces_text",
        &[
            "derive",
            "viscoelastic",
            "--de",
            "0.5",
            "--forces",
            "--omega",
            "0.3",
            "--free-rotation",
        ],
    );
    crate::masked_snapshot(
        "poroelastic_forces_latex",
        &[
            "derive",
            "poroelastic",
            "--gamma",
            "1",
            "--alpha",
            "0.3",
            "--forces",
            "--free-rotation",
            "--format",
            "latex",
        ],
    );
    crate::masked_snapshot(
        "soft_slider_forces_text",
        &[
            "derive",
            "soft-slider",
            "--forces",
            "--omega",
            "1",
            "--free-rotation",
        ],
    );
}

// ---------------------------------------------------------------------------------------
// The bonded incompressible layer at order 2: its action on the grid engine
// (`LayerOnGrid`: the half-space after a smoothing convolution).

use asym::response::incompressible::{IncompressibleLayer, LayerOnGrid};

fn layer(zeta: f64) -> IncompressibleLayer {
    IncompressibleLayer::new(zeta).unwrap()
}

#[test]
fn the_layer_on_the_grid_gives_the_wavenumber_integral_lift() {
    // L₁ = ∫p₁ from the x-space convolution against C_i(ζ), the k-space quadrature: no shared code.
    use asym::numeric::grid_series::grid_series;
    for zeta in [0.3, 1.0, 3.0] {
        let l = layer(zeta);
        let grid = grid_series(
            &DegenerateContact::cylinder(),
            &LayerOnGrid::new(&l),
            1,
            4096,
        );
        let c = l.lift_coefficient().value();
        assert!(
            (grid.lift[1] - c).abs() < 3e-9 * c,
            "ζ = {zeta}: grid L₁ = {} against C_i = {c}",
            grid.lift[1]
        );
    }
}

#[test]
fn the_smoothing_kernel_has_unit_mass_and_its_table_meets_its_tail() {
    let g = LayerOnGrid::new(&layer(1.0));
    // Where the table hands over to the asymptotic tail (s = 20), both agree.
    let (below, above) = (g.smoothing(20.0 - 1e-9), g.smoothing(20.0));
    assert!(
        (below - above).abs() < 1e-12,
        "g(20⁻) = {below}, g(20) = {above}"
    );
    assert!(above < 0.0, "the tail −1/(2πs⁴) is negative: {above}");
    // ∫G = Ĝ(0) = 1 − φ(0) = 1: 2∫₀^∞ g = 1, by panels to s = 4000 (tail ≈ 1/(6πs³) < 1e-12).
    let mut edges = vec![0.0];
    while *edges.last().unwrap() < 4000.0 {
        let l: f64 = *edges.last().unwrap();
        edges.push(if l < 1.0 { l + 0.125 } else { l * 1.25 });
    }
    let mass = 2.0 * panels(&|s| g.smoothing(s), &edges, rule());
    assert!((mass - 1.0).abs() < 1e-9, "∫G = {mass}");
}

#[test]
fn the_layer_second_order_asymmetry_vanishes_within_its_error() {
    // A₂ = 0 exactly for the even kernel: the grid's extrapolated A₂ is a test of the error
    // estimate (the true error is known), and F₂, I₂ are resolved to 3e-8 relatively.
    for zeta in [0.3, 1.0] {
        let [f, i, a] = layer(zeta).second_order_moments().unwrap();
        assert!(a.value().abs() <= a.error(), "ζ = {zeta}: A₂ = {a:?}");
        assert!(a.error() < 1e-6 * f.value().abs(), "ζ = {zeta}: A₂ = {a:?}");
        assert!(f.error() < 3e-8 * f.value().abs(), "ζ = {zeta}: F₂ = {f:?}");
        assert!(i.error() < 3e-8 * i.value().abs(), "ζ = {zeta}: I₂ = {i:?}");
    }
}

#[test]
fn the_thick_layer_second_order_follows_the_half_space_log_law() {
    // ζ → ∞: the layer is the half-space with log Y = 2 log ζ + const, and the half-space's
    // order 2 carries log Y only through the constant gap L₁ log Y (∫p₀ = 0): as F = F₀/√(1+c),
    // I = π/√(1+c) for h = 1 + c + x², dF₂/dlog ζ = −2π·(3π²/8) and dI₂/dlog ζ = −(3π²/8)π.
    let [f5, i5, _] = layer(5.0).second_order_moments().unwrap();
    let [f10, i10, _] = layer(10.0).second_order_moments().unwrap();
    let l1 = 3.0 * PI * PI / 8.0;
    let df = (f10.value() - f5.value()) / 2f64.ln();
    let di = (i10.value() - i5.value()) / 2f64.ln();
    // The layer's own corrections are O(ζ⁻⁴ log ζ) relatively (C_i(5) is 4% below 3π²/8).
    assert!(
        (df / (-2.0 * PI * l1) - 1.0).abs() < 0.01,
        "dF₂/dlog ζ = {df}"
    );
    assert!((di / (-PI * l1) - 1.0).abs() < 0.03, "dI₂/dlog ζ = {di}");
}

#[test]
fn the_thin_layer_second_order_approaches_the_thin_incompressible_limit() {
    // ζ → 0: K → (4π/3)ζ³(−d²/dx²), so F₂, I₂ → ((4π/3)ζ³)² times the exact thin-layer values.
    let exact = derive_with(
        &Cylinder,
        &ThinIncompressible,
        2,
        Questions { loads: true },
        |_| {},
    )
    .unwrap()
    .loads
    .unwrap();
    let (f_thin, i_thin) = (
        exact.form[2].to_f64() * PI,
        exact.inverse_gap[2].to_f64() * PI,
    );
    let ratio = |zeta: f64| {
        let kappa = 4.0 * PI / 3.0 * zeta.powi(3);
        let [f, i, _] = layer(zeta).second_order_moments().unwrap();
        (
            f.value() / (kappa * kappa * f_thin),
            i.value() / (kappa * kappa * i_thin),
        )
    };
    let (r1, r2) = (ratio(0.1), ratio(0.2));
    // Approaching 1 from below as ζ decreases (the layer is softer than its thin law, as C_i).
    assert!(
        r1.0 < 1.0 && r1.0 > r2.0 && r1.0 > 0.5,
        "F ratios {r1:?}, {r2:?}"
    );
    assert!(
        r1.1 < 1.0 && r1.1 > r2.1 && r1.1 > 0.5,
        "I ratios {r1:?}, {r2:?}"
    );
}

#[test]
fn derive_incompressible_forces_reports_its_second_order_moments() {
    // The CLI's D₂, T₂, ω*₂ at ω = 3/10 against the formulas written out here, with the
    // library's F₂, I₂ (A₂ = 0 exactly); orders 1 are exact zeros.
    let zeta = 1.0;
    let [f, i, _] = layer(zeta).second_order_moments().unwrap();
    let j = crate::asym_json(&[
        "derive",
        "incompressible",
        "--zeta",
        "1",
        "--forces",
        "--omega",
        "0.3",
        "--free-rotation",
        "--format",
        "json",
    ]);
    let omega: f64 = 0.3;
    let b = 0.5 * f.value();
    let z = (1.0 + omega).powi(2);
    let torque = z * ((1.0 - omega) * i.value() - (1.0 + omega) * b);
    let drag = -(1.0 + omega).powi(3) * f.value() - torque;
    for (key, reference) in [("drag", drag), ("axial_torque", torque)] {
        let (v, e) = entry(&j, key, 2);
        assert!(
            (v - reference).abs() <= e + 1e-12 * reference.abs(),
            "{key}: {v} ± {e} against {reference}"
        );
        assert!(e < 1e-8 * reference.abs(), "{key}: error {e}");
        assert_eq!(entry(&j, key, 1), (0.0, 0.0), "{key}₁");
    }
    let (w, e) = entry(&j, "rotation_rate", 2);
    let reference = (i.value() - b) / (2.0 * PI);
    assert!(
        (w - reference).abs() <= e + 1e-12 * reference,
        "ω*₂ = {w} ± {e} against {reference}"
    );
    // Outside the range the method reaches, and on a range of ζ: exit 2 with the reason.
    for (args, says) in [
        (
            &["derive", "incompressible", "--zeta", "20", "--forces"][..],
            "ζ = 20",
        ),
        (
            &["derive", "incompressible", "--zeta", "0.5..2", "--forces"][..],
            "single ζ",
        ),
    ] {
        crate::asym_refuses(args, says);
    }
}
