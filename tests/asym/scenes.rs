//! Physical scenes (`asym scene FILE`): every example of `scenes/` against the paper's Table 1
//! formula (or our corrected form) evaluated by hand from the inputs, the choice of model, the
//! refusals of malformed files with key, line and column, consistent changes of units, the
//! load that fixes the gap, sweeps and `--set`.

use asym::physical::input::SceneFile;
use asym::physical::{evaluate, Model, Outcome};
use asym::response::{IncompressibleLayer, PoroelasticLayer};
use serde_json::Value;
use std::f64::consts::PI;

fn path(name: &str) -> String {
    format!("{}/scenes/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn read(name: &str) -> String {
    std::fs::read_to_string(path(name)).unwrap()
}

fn outcome(name: &str, set: &[&str]) -> Outcome {
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    let scene = SceneFile::parse(&read(name), &set).unwrap();
    evaluate(&scene).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn force(o: &Outcome, key: &str) -> (f64, f64) {
    let f = o
        .forces
        .iter()
        .find(|f| f.key == key)
        .unwrap_or_else(|| panic!("no {key}"));
    (f.value, f.error)
}

/// `value` agrees with `expected` to the stated error (plus rounding of the hand formula).
fn agrees(value: (f64, f64), expected: f64, what: &str) {
    let diff = (value.0 - expected).abs();
    assert!(
        diff <= value.1 + 1e-13 * expected.abs(),
        "{what}: {} ± {:e} against {expected} by hand (off by {diff:e})",
        value.0,
        value.1
    );
}

#[test]
fn the_hydrogel_cylinder_is_a_thin_compressible_layer_solved_in_full() {
    // R = 0.01, V = 0.05, h₀ = 5e-6, μ = 1e-3, H_l = 2e-5, E = 1e4, ν = 0.3.
    let (r, v, h0, mu, hl, e, nu): (f64, f64, f64, f64, f64, f64, f64) =
        (0.01, 0.05, 5e-6, 1e-3, 2e-5, 1e4, 0.3);
    let g = e / (2.0 * (1.0 + nu));
    let m = 2.0 * g * (1.0 - nu) / (1.0 - 2.0 * nu);
    let eta = 2f64.sqrt() * mu * v * hl * f64::sqrt(r) / (m * h0.powf(2.5));
    let o = outcome("hydrogel-cylinder.toml", &[]);
    assert_eq!(o.regime.model, Model::ThinLayer);
    assert!((o.softness.0 / eta - 1.0).abs() < 1e-14);
    // The full solution at the scene's η, as `asym solve thin-layer --eta η` gives it (a
    // second process), times 2μVR/h₀.
    let solve = crate::asym_json(&[
        "solve",
        "thin-layer",
        "--eta",
        &format!("{eta:e}"),
        "--format",
        "json",
    ]);
    let l = solve["records"]["solution"]["values"]["lift"]["value"]
        .as_f64()
        .unwrap();
    agrees(
        force(&o, "lift_per_length"),
        l * 2.0 * mu * v * r / h0,
        "lift per length",
    );
    // Free to turn (no motion.rotation given), it spins at Ω* = ω*V/R with ω* from
    // `asym solve thin-layer --eta η --free-rotation`.
    let free = crate::asym_json(&[
        "solve",
        "thin-layer",
        "--eta",
        &format!("{eta:e}"),
        "--free-rotation",
        "--format",
        "json",
    ]);
    let w = free["records"]["free_rotation"]["values"]["rotation_rate"]["value"]
        .as_f64()
        .unwrap();
    agrees(
        force(&o, "free_rotation_rate"),
        w * v / r,
        "torque-free spin",
    );
    // Slowly (η → 0) it is Table 1's first-order row, (3√2π/4)μ²V²H_lR^(3/2)/((2G + λ)h₀^(7/2)).
    let slow = outcome("hydrogel-cylinder.toml", &["motion.speed=1e-5"]);
    let v = 1e-5;
    let eta = eta * 1e-5 / 0.05;
    let table1 =
        3.0 * 2f64.sqrt() * PI / 4.0 * mu * mu * v * v * hl * r.powf(1.5) / (m * h0.powf(3.5));
    let (f, err) = force(&slow, "lift_per_length");
    assert!(
        (f / table1 - 1.0).abs() < 3.0 * eta * eta + 1e-12,
        "{f} ± {err} vs {table1}"
    );
    // The drag and torque are there, with the whole-body forces times the length 0.05 m.
    let (d, _) = force(&o, "drag_per_length");
    assert!(d < 0.0);
    assert_eq!(force(&o, "drag").0, d * 0.05);
    assert!(force(&o, "minimum_gap").0 > 0.0);
}

#[test]
fn the_pdms_coating_is_the_incompressible_layer() {
    let (r, v, h0, mu, hl, e, nu): (f64, f64, f64, f64, f64, f64, f64) =
        (0.005, 0.01, 2e-6, 0.01, 1e-4, 1e6, 0.4999);
    let g = e / (2.0 * (1.0 + nu));
    let zeta = hl / (2.0 * h0 * r).sqrt();
    let o = outcome("pdms-coating.toml", &[]);
    assert_eq!(o.regime.model, Model::Incompressible);
    // §6 with our prefactor: L = (C_i(ζ)/π)μ²V²R²/(Gh₀³) (the paper's 1/(2π) drops a 2).
    let ci = IncompressibleLayer::new(zeta)
        .unwrap()
        .lift_coefficient()
        .value();
    let by_hand = ci / PI * mu * mu * v * v * r * r / (g * h0.powi(3));
    agrees(
        force(&o, "lift_per_length"),
        by_hand,
        "PDMS lift per length",
    );
    // The bonded layer was the judge: the thin layer was rejected, with the reason.
    assert!(o
        .regime
        .rejected
        .iter()
        .any(|(m, why)| *m == Model::ThinLayer && why.contains("not thin")));
}

#[test]
fn the_rubber_roller_is_the_half_space() {
    // ν = 1/2, no thickness; U = V + ΩR = 0.005 + 0.1·0.02.
    let (r, u, h0, mu, e): (f64, f64, f64, f64, f64) = (0.02, 0.005 + 0.1 * 0.02, 1e-5, 0.1, 2e6);
    let g = e / 3.0;
    let o = outcome("rubber-roller.toml", &[]);
    assert_eq!(o.regime.model, Model::SoftSlider);
    // §5 with our prefactor 3π/8 (the paper prints 3π²/8): (λ + 2G)/(λ + G) → 1 at ν = 1/2.
    let by_hand = 3.0 * PI / 8.0 * mu * mu * u * u * r * r / (g * h0.powi(3));
    agrees(
        force(&o, "lift_per_length"),
        by_hand,
        "roller lift per length",
    );
}

#[test]
fn the_cartilage_layer_is_poroelastic() {
    let (r, v, h0, mu, hl, e, nu, k, alpha): (f64, f64, f64, f64, f64, f64, f64, f64, f64) =
        (0.05, 0.01, 5e-6, 1e-2, 5e-5, 1e6, 0.1, 1e-18, 0.8);
    let g = e / (2.0 * (1.0 + nu));
    let m = 2.0 * g * (1.0 - nu) / (1.0 - 2.0 * nu);
    let ell = (2.0 * r * h0).sqrt();
    // γ = τ/τ_p with τ = ℓ/V and τ_p = μαH_l²/(k(2G + λ)) (the paper's eq. pegamma without its μ).
    let gamma = k * m * ell / (mu * alpha * hl * hl * v);
    let o = outcome("cartilage.toml", &[]);
    assert_eq!(o.regime.model, Model::Poroelastic);
    let listed = o.groups.list();
    let gamma_listed = listed.iter().find(|g| g.key == "gamma").unwrap().value;
    assert!((gamma_listed / gamma - 1.0).abs() < 1e-14);
    // §7 and Table 1 with our factor 2√2: L = 2√2(1 − α)C_p(γ)μ²V²H_lR^(3/2)/((2G + λ)h₀^(7/2)).
    let cp = PoroelasticLayer::new(gamma, alpha)
        .unwrap()
        .lift_coefficient()
        .value();
    let by_hand = 2.0 * 2f64.sqrt() * (1.0 - alpha) * cp * mu * mu * v * v * hl * r.powf(1.5)
        / (m * h0.powf(3.5));
    agrees(
        force(&o, "lift_per_length"),
        by_hand,
        "cartilage lift per length",
    );
}

#[test]
fn the_lined_journal_is_section_9() {
    let (r, w, h0, mu, hl, e, nu, eps): (f64, f64, f64, f64, f64, f64, f64, f64) =
        (0.02, 100.0, 5e-5, 0.02, 5e-4, 5e7, 0.3, 0.5);
    let g = e / (2.0 * (1.0 + nu));
    let m = 2.0 * g * (1.0 - nu) / (1.0 - 2.0 * nu);
    let o = outcome("lined-journal.toml", &[]);
    assert_eq!(o.regime.model, Model::Journal);
    // F_r = C_j(ε) μ²ω²R⁵H_l/((2G + λ)h₀⁵) with C_j = 36πε(4 − ε²)/((2 + ε²)²(1 − ε²)^(7/2)) (§9;
    // the paper's Table 1 prints μ, not μ²).
    let cj = 36.0 * PI * eps * (4.0 - eps * eps)
        / ((2.0 + eps * eps).powi(2) * (1.0 - eps * eps).powf(3.5));
    let by_hand = cj * mu * mu * w * w * r.powi(5) * hl / (m * h0.powi(5));
    agrees(
        force(&o, "lift_per_length"),
        by_hand,
        "journal lift per length",
    );
    // The rigid Sommerfeld load 12πε/((2 + ε²)√(1 − ε²)) μωR³/h₀².
    let sommerfeld =
        12.0 * PI * eps / ((2.0 + eps * eps) * (1.0 - eps * eps).sqrt()) * mu * w * r.powi(3)
            / (h0 * h0);
    agrees(
        force(&o, "sommerfeld_force_per_length"),
        sommerfeld,
        "Sommerfeld load",
    );
}

#[test]
fn the_viscoelastic_coating_is_the_kelvin_voigt_layer() {
    use asym::scene::material::Material;
    let (r, v, h0, mu, hl, e, nu, tau): (f64, f64, f64, f64, f64, f64, f64, f64) =
        (0.01, 0.1, 1e-5, 1e-3, 1e-5, 2e5, 0.3, 5e-3);
    let g = e / (2.0 * (1.0 + nu));
    let m = 2.0 * g * (1.0 - nu) / (1.0 - 2.0 * nu);
    let de = tau * v / (2.0 * r * h0).sqrt();
    let o = outcome("viscoelastic-coating.toml", &[]);
    assert_eq!(o.regime.model, Model::Viscoelastic);
    let l1 = <asym::response::ViscoelasticLayer as Material>::at(de)
        .unwrap()
        .lift()
        .value();
    let by_hand = 2.0 * 2f64.sqrt() * l1 * mu * mu * v * v * hl * r.powf(1.5) / (m * h0.powf(3.5));
    agrees(
        force(&o, "lift_per_length"),
        by_hand,
        "viscoelastic lift per length",
    );
}

#[test]
fn the_sphere_on_a_thin_coating_is_table_2_row_a_with_its_prefactor() {
    let (r, v, h0, mu, hl, e, nu): (f64, f64, f64, f64, f64, f64, f64) =
        (0.005, 0.01, 2e-6, 1e-3, 1e-5, 1e5, 0.3);
    let g = e / (2.0 * (1.0 + nu));
    let m = 2.0 * g * (1.0 - nu) / (1.0 - 2.0 * nu);
    let o = outcome("sphere-coating.toml", &[]);
    assert_eq!(o.regime.model, Model::Sphere);
    // F = 4L₁μ²V²H_lR²/((2G + λ)h₀³) with L₁ = 12π/125 (`asym derive sphere`).
    let by_hand = 48.0 * PI / 125.0 * mu * mu * v * v * hl * r * r / (m * h0.powi(3));
    agrees(force(&o, "lift"), by_hand, "sphere lift");
    assert!(o.forces.iter().all(|f| f.key != "lift_per_length"));
    // A load in N fixes the gap; a load per length or a length is refused for a sphere.
    let (f, _) = force(&o, "lift");
    let text = read("sphere-coating.toml");
    let loaded = text.replace("h0 = 2e-6", &format!("load = {f:e}"));
    let carried = evaluate(&SceneFile::parse(&loaded, &[]).unwrap()).unwrap();
    let (h, err) = force(&carried, "gap");
    assert!(
        (h - h0).abs() <= err && err < 0.01 * h0,
        "{h} ± {err} vs {h0}"
    );
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("s.toml");
    std::fs::write(&bad, text.replace("h0 = 2e-6", "load_per_length = 1")).unwrap();
    crate::asym_refuses(
        &["scene", bad.to_str().unwrap()],
        "a sphere carries a load in N",
    );
    std::fs::write(
        &bad,
        text.replace("radius = 0.005", "radius = 0.005\nlength = 0.01"),
    )
    .unwrap();
    crate::asym_refuses(&["scene", bad.to_str().unwrap()], "a sphere has no length");
    // A thick coating on a sphere has no model yet: exit 1, saying so.
    let out = crate::asym(&[
        "scene",
        &path("sphere-coating.toml"),
        "--set",
        "coating.thickness=1e-3",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("a sphere is not available yet") && err.contains("not one"),
        "{err}"
    );
    // The shell has no model at all yet.
    let shell = text.replace("shape = \"sphere\"", "shape = \"shell\"");
    std::fs::write(&bad, shell).unwrap();
    let out = crate::asym(&["scene", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("a shell is not available yet"));
}

#[test]
fn malformed_files_are_refused_with_key_line_and_column() {
    let good = read("hydrogel-cylinder.toml");
    let cases: &[(&str, &str, &str)] = &[
        ("radius = 0.01 ", "radus = 0.01 ", "line 4, column 1: body.radus: unknown key `radus`; did you mean `radius`?"),
        ("radius = 0.01 ", "radius = \"big\" ", "line 4, column 10: body.radius: expected a number"),
        ("radius = 0.01 ", "radius = -0.01 ", "body.radius: -0.01 is out of range: radius R of the body (m) accepts a number > 0"),
        ("viscosity = 1e-3", "", "fluid.viscosity: missing: dynamic viscosity μ (Pa s) is required"),
        ("h0 = 5e-6", "h0 = 0.02", "line 9, column 6: gap.h0: 0.02 m is not smaller than the radius R = 0.01 m"),
        ("[fluid]", "[fluidd]", "unknown table `fluidd`; did you mean `fluid`?"),
        ("poisson_ratio = 0.3", "poisson_ratio = 0.7", "coating.poisson_ratio: 0.7 is out of range: Poisson ratio ν accepts a number in (-1, 0.5]"),
        ("poisson_ratio = 0.3", "poisson_ratio = 0.3\nshear_modulus = 1e4", "give two elastic constants"),
        ("[body]", "[body", "file: not valid TOML"),
        ("speed = 0.05 ", "speed = inf ", "motion.speed: inf is not a finite number"),
        ("h0 = 5e-6", "h0 = 5e-6\nload = 1", "give one of h0, load and load_per_length"),
        ("shape = \"cylinder\"", "shape = \"cilinder\"", "unknown shape `cilinder`; did you mean `cylinder`?"),
    ];
    let dir = tempfile::tempdir().unwrap();
    for (from, to, says) in cases {
        assert!(good.contains(from), "{from}");
        let f = dir.path().join("bad.toml");
        std::fs::write(&f, good.replacen(from, to, 1)).unwrap();
        crate::asym_refuses(&["scene", f.to_str().unwrap()], says);
    }
    // A model that needs ν < 1/2, asked for with ν = 1/2.
    let journal = read("lined-journal.toml").replace("poisson_ratio = 0.3", "poisson_ratio = 0.5");
    let f = dir.path().join("journal.toml");
    std::fs::write(&f, journal).unwrap();
    crate::asym_refuses(
        &["scene", f.to_str().unwrap()],
        "coating.poisson_ratio: ν = 1/2 is out of range for the lined journal",
    );
    // --set and --sweep are checked as strictly.
    let good_path = path("hydrogel-cylinder.toml");
    crate::asym_refuses(
        &["scene", &good_path, "--set", "motion.sped=1"],
        "unknown key `sped`; did you mean `speed`?",
    );
    crate::asym_refuses(
        &["scene", &good_path, "--set", "motion.speed=abc"],
        "is not a TOML value",
    );
    crate::asym_refuses(
        &["scene", &good_path, "--sweep", "motion.speed=1..0.1"],
        "is not a range A..B",
    );
    crate::asym_refuses(
        &["scene", &good_path, "--sweep", "body.shape=1..2"],
        "is not a numeric input",
    );
    crate::asym_refuses(&["scene", &good_path, "--points", "5"], "need --sweep");
    crate::asym_refuses(
        &["scene", "/nonexistent/scene.toml"],
        "cannot read the scene file",
    );
}

/// The scene with every input in a consistent change of units: lengths in mm (so speeds in
/// mm/s, viscosity and moduli in kg/(mm s) and kg/(mm s²), densities in kg/mm³, permeability
/// in mm²; times unchanged).
fn in_millimetres(text: &str) -> String {
    let scale = |key: &str| -> Option<f64> {
        Some(match key {
            "radius" | "length" | "h0" | "thickness" | "speed" => 1e3,
            "viscosity" | "youngs_modulus" | "shear_modulus" | "lame_lambda" => 1e-3,
            "density" => 1e-9,
            "permeability" => 1e6,
            _ => return None,
        })
    };
    text.lines()
        .map(|l| {
            let Some((k, rest)) = l.split_once('=') else {
                return l.to_string();
            };
            let value = rest.split('#').next().unwrap().trim();
            match (scale(k.trim()), value.parse::<f64>()) {
                (Some(s), Ok(v)) => format!("{} = {:e}", k.trim(), v * s),
                _ => l.to_string(),
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn consistent_changes_of_units_change_no_group_and_scale_every_force() {
    for name in [
        "hydrogel-cylinder.toml",
        "pdms-coating.toml",
        "cartilage.toml",
        "viscoelastic-coating.toml",
        "lined-journal.toml",
    ] {
        let si = evaluate(&SceneFile::parse(&read(name), &[]).unwrap()).unwrap();
        let mm = evaluate(&SceneFile::parse(&in_millimetres(&read(name)), &[]).unwrap()).unwrap();
        assert_eq!(si.regime.model, mm.regime.model, "{name}");
        for (a, b) in si.groups.list().iter().zip(mm.groups.list()) {
            let expected = match a.unit {
                "" => 1.0,
                "m" => 1e3,
                "m/s" => 1e3,
                "Pa" => 1e-3,
                u => panic!("unit {u}"),
            };
            assert!(
                (b.value / (a.value * expected) - 1.0).abs() < 1e-12,
                "{name}: {} {} vs {}",
                a.key,
                a.value,
                b.value
            );
        }
        for (a, b) in si.forces.iter().zip(&mm.forces) {
            // N/m = kg/s² unchanged; N = kg m/s² ×1e3; N m ×1e6; m ×1e3.
            let expected = match a.unit {
                "N/m" => 1.0,
                "N" => 1e3,
                "N m" => 1e6,
                "m" => 1e3,
                "rad/s" => 1.0,
                u => panic!("unit {u}"),
            };
            assert!(
                (b.value / (a.value * expected) - 1.0).abs() < 1e-9,
                "{name}: {} {} vs {}",
                a.key,
                a.value,
                b.value
            );
        }
    }
}

#[test]
fn a_load_fixes_the_gap_that_carries_it() {
    // The gap's error follows the lift's: 1e-14 for the full thin-layer solution, ~1 % for the
    // first-order incompressible layer (its truncation estimate), over the slope d ln F/d ln h₀.
    for (name, relative) in [
        ("hydrogel-cylinder.toml", 1e-10),
        ("pdms-coating.toml", 1e-2),
    ] {
        let at_gap = outcome(name, &[]);
        let (f, _) = force(&at_gap, "lift_per_length");
        let text = read(name);
        let h0_line = text
            .lines()
            .find(|l| l.trim_start().starts_with("h0"))
            .unwrap();
        let loaded = text.replace(h0_line, &format!("load_per_length = {f:e}"));
        let o = evaluate(&SceneFile::parse(&loaded, &[]).unwrap()).unwrap();
        let (h0, err) = force(&o, "gap");
        let given = at_gap.groups.h0;
        assert!(
            (h0 - given).abs() <= err.max(1e-10 * given),
            "{name}: {h0} ± {err:e} vs {given}"
        );
        assert!(err < relative * given, "{name}: {err:e}");
    }
    // More load than any gap carries within a first-order model: exit 1 with the reason.
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("heavy.toml");
    std::fs::write(
        &f,
        read("pdms-coating.toml").replace("h0 = 2e-6", "load_per_length = 1e6"),
    )
    .unwrap();
    let out = crate::asym(&["scene", f.to_str().unwrap()]);
    assert_eq!(
        out.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("no gap within the model carries"));
}

#[test]
fn a_first_order_model_beyond_its_reach_gives_no_number() {
    // The PDMS coating ten times softer: η_i ≈ 0.6 > 0.1.
    let out = crate::asym(&[
        "scene",
        &path("pdms-coating.toml"),
        "--set",
        "coating.youngs_modulus=1e5",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("beyond the reach of the first-order incompressible model"),
        "{err}"
    );
    // The thin layer has its full solution: far beyond the series' radius it still answers,
    // and says the series would not.
    let j = crate::asym_json(&[
        "scene",
        &path("hydrogel-cylinder.toml"),
        "--set",
        "motion.speed=5",
        "--format",
        "json",
    ]);
    let warnings = j["warnings"].as_array().unwrap();
    assert!(warnings.iter().any(|w| w
        .as_str()
        .unwrap()
        .contains("beyond the radius of the small-η series")));
    assert!(j["lift_per_length"]["value"].as_f64().unwrap() > 0.0);
    assert_eq!(j["lift_per_length"]["unit"], "N/m");
}

#[test]
fn the_json_has_the_scene_keys() {
    let j = crate::asym_json(&["scene", &path("cartilage.toml"), "--format", "json"]);
    assert_eq!(j["command"], "scene");
    assert_eq!(j["regime"]["model"], "poroelastic");
    assert!(j["regime"]["reason"].as_str().unwrap().contains("thin"));
    assert_eq!(j["regime"]["rejected"][0]["model"], "thin-layer");
    assert_eq!(j["inputs"]["body.radius"]["value"], 0.05);
    assert_eq!(j["inputs"]["body.radius"]["unit"], "m");
    assert!(j["groups"]["gamma"]["value"].as_f64().unwrap() > 0.0);
    for k in ["lift_per_length", "lift"] {
        let f: &Value = &j[k];
        assert!(
            f["value"].as_f64().unwrap() > 0.0 && f["error"].as_f64().unwrap() > 0.0,
            "{k}"
        );
        assert_eq!(f["error_kind"], "estimate");
    }
    assert!(!j["warnings"].as_array().unwrap().is_empty());
}

#[test]
fn a_sweep_tabulates_the_lift_and_names_the_model_of_each_point() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("s.svg");
    // Coating thickness from thin (Winkler) to thick: the model changes along the sweep.
    let j = crate::asym_json(&[
        "scene",
        &path("hydrogel-cylinder.toml"),
        "--set",
        "coating.youngs_modulus=1e7",
        "--sweep",
        "coating.thickness=1e-6..1e-2",
        "--points",
        "9",
        "--plot",
        svg.to_str().unwrap(),
        "--format",
        "json",
    ]);
    let rows = j["tables"]["sweep"]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 9);
    let models: Vec<&str> = rows
        .iter()
        .map(|r| r["model"].as_str().unwrap_or(""))
        .collect();
    assert_eq!(models[0], "thin-layer");
    assert_eq!(*models.last().unwrap(), "soft-slider", "{models:?}");
    assert!(models.contains(&"bonded-layer"), "{models:?}");
    let lift: Vec<f64> = rows
        .iter()
        .map(|r| r["lift_per_length"]["value"].as_f64().unwrap())
        .collect();
    // A thicker coating is softer, until the half-space, where the thickness no longer enters.
    assert!(lift.windows(2).all(|w| w[1] >= w[0]), "{lift:?}");
    assert!(lift[0] < lift[8] / 100.0, "{lift:?}");
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
}

#[test]
fn scene_text_snapshot() {
    crate::masked_snapshot(
        "scene_hydrogel_text",
        &["scene", "scenes/hydrogel-cylinder.toml"],
    );
}

#[test]
fn absurd_scales_give_a_value_or_the_reason_never_a_panic_or_a_zero() {
    let hydrogel = path("hydrogel-cylinder.toml");
    for set in [
        "body.radius=1e300",
        "gap.h0=1e-300",
        "fluid.viscosity=1e300",
        "coating.youngs_modulus=1e-300",
        "coating.youngs_modulus=1e300",
        "coating.thickness=1e-300",
        "coating.thickness=1e300",
        "motion.speed=1e-300",
        "motion.speed=1e300",
        "coating.poisson_ratio=-0.9999999999",
        "coating.poisson_ratio=0.4999999999999",
        "motion.rotation=-1e300",
        "fluid.density=1e300",
    ] {
        let out = crate::asym(&["scene", &hydrogel, "--set", set, "--format", "json"]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!err.contains("panicked"), "{set}: {err}");
        match out.status.code() {
            Some(0) => {
                let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
                let f = &j["lift_per_length"];
                let (v, e) = (f["value"].as_f64().unwrap(), f["error"].as_f64().unwrap());
                assert!(
                    v.is_finite() && v > 0.0 && e.is_finite() && e < v,
                    "{set}: {f}"
                );
            }
            Some(1) => assert!(!err.trim().is_empty(), "{set}: exit 1 without a reason"),
            c => panic!("{set}: exit {c:?}: {err}"),
        }
    }
    // The lift of a crawling body underflows f64: refused, not printed as 0 ± 0.
    let out = crate::asym(&["scene", &hydrogel, "--set", "motion.speed=1e-300"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr)
        .contains("below the range where double precision keeps its digits"));
}
