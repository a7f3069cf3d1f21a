//! The forces on the body of a scene, with units and errors: the chosen model evaluated at the
//! scene's softness, or at the gap that carries the given load.
//!
//! - The thin compressible layer is solved in full ([`crate::numeric::nonlinear::solve_refined`]):
//!   lift, drag, axial torque, the minimum gap and (for a body not driven to spin) the
//!   torque-free spin rate at any softness, each with its error.
//! - Every other model gives its first order, $L = C_1\eta$, with the coefficient's error and a
//!   stated estimate of the truncation: relatively $3\eta^2$ for an even kernel (the lift is odd
//!   in $\eta$; 3 is the Winkler layer's $|L_3/L_1| = 2283/768$ rounded up) and $3\eta$ for the
//!   causal poroelastic and viscoelastic kernels. Beyond $\eta = $ [`FIRST_ORDER_REACH`] no value
//!   is given.

use super::groups::Groups;
use super::input::{GapSpec, SceneFile};
use super::regime::{choose, Model, Regime, RegimeError};
use crate::value::{ErrorKind, Estimate};

/// The largest softness at which a first-order model's value is given.
pub const FIRST_ORDER_REACH: f64 = 0.1;

/// The smallest lift given a value: $2^{-968} \approx 4\cdot10^{-292}$, 2⁵⁴ above the smallest
/// normal `f64`, so that the products behind it kept their digits.
pub const MIN_FORCE: f64 = 4e-292;

/// One atmosphere (Pa): the suction the film may sustain before a liquid cavitates.
pub const ATMOSPHERE: f64 = 1.013_25e5;

/// A force (or length) with its unit and error.
#[derive(Clone, Debug, PartialEq)]
pub struct Force {
    pub key: &'static str,
    pub meaning: &'static str,
    pub value: f64,
    pub error: f64,
    pub kind: ErrorKind,
    pub unit: &'static str,
    pub method: String,
}

/// What a scene gives: its groups, the model chosen and why, the forces and the warnings.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    pub groups: Groups,
    pub regime: Regime,
    /// The softness the model was evaluated at, and its name (`η_W`, …).
    pub softness: (f64, &'static str),
    /// The dimensionless lift $L$ (in units $p_s\ell$).
    pub lift: Estimate,
    pub forces: Vec<Force>,
    pub warnings: Vec<String>,
}

/// One model's answer: the softness it ran at (value and name), the dimensionless lift and
/// the forces.
struct Evaluated {
    softness: (f64, &'static str),
    lift: Estimate,
    forces: Vec<Force>,
}

/// Why a scene gives no forces (exit 1: the input is valid, the computation cannot answer).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SceneFailure {
    #[error(transparent)]
    Regime(#[from] RegimeError),
    #[error("{0}")]
    Beyond(String),
}

fn estimate_force(
    key: &'static str,
    meaning: &'static str,
    e: &Estimate,
    scale: f64,
    unit: &'static str,
) -> Force {
    Force {
        key,
        meaning,
        value: e.value() * scale,
        error: e.error() * scale.abs(),
        kind: e.kind(),
        unit,
        method: e.method().to_string(),
    }
}

/// The scene's forces: at its gap, or at the gap that carries its load.
pub fn evaluate(s: &SceneFile) -> Result<Outcome, SceneFailure> {
    match &s.gap {
        GapSpec::Gap(h) => at_gap(s, h.value),
        // A sphere's load is a force; a line contact's is shared along its length.
        GapSpec::Load(w) if s.shape == super::input::Shape::Sphere => carried(s, w.value),
        GapSpec::Load(w) => carried(s, w.value / s.length.as_ref().map_or(1.0, |l| l.value)),
        GapSpec::LoadPerLength(w) => carried(s, w.value),
    }
}

/// The forces at gap `h0`.
pub fn at_gap(s: &SceneFile, h0: f64) -> Result<Outcome, SceneFailure> {
    let g = Groups::new(s, h0);
    let regime = choose(s, &g)?;
    let mut warnings = Vec::new();
    let Evaluated {
        softness,
        lift,
        mut forces,
    } = match regime.model {
        Model::ThinLayer => thin_layer(s, &g, &mut warnings)?,
        Model::Journal => journal(s, &g, &mut warnings)?,
        Model::Sphere => sphere(&g, &mut warnings)?,
        model => first_order(s, &g, model, &mut warnings)?,
    };
    // Forces of absurdly small scenes leave the f64 range: a 0 or a subnormal would be read as
    // an answer, so they are refused with the reason.
    if let Some(f) = forces
        .iter()
        .find(|f| f.key.starts_with("lift") && (f.value.is_nan() || f.value.abs() < MIN_FORCE))
    {
        return Err(SceneFailure::Beyond(format!(
            "the {} is {:e} {}, below the range where double precision keeps its digits ({:e}): the scene's scales are too small to give a value with an error",
            f.meaning, f.value, f.unit, MIN_FORCE
        )));
    }
    if let Some(l) = &s.length {
        let totals: Vec<Force> = forces
            .iter()
            .filter_map(|f| {
                let (key, meaning, unit) = match f.key {
                    "lift_per_length" => ("lift", "lift on the whole body", "N"),
                    "drag_per_length" => ("drag", "drag on the whole body", "N"),
                    "torque_per_length" => ("torque", "torque about the body's axis", "N m"),
                    "sommerfeld_force_per_length" => (
                        "sommerfeld_force",
                        "rigid (Sommerfeld) load on the whole journal",
                        "N",
                    ),
                    _ => return None,
                };
                Some(Force {
                    key,
                    meaning,
                    value: f.value * l.value,
                    error: f.error * l.value,
                    unit,
                    ..f.clone()
                })
            })
            .collect();
        forces.extend(totals);
    }
    general_warnings(&g, s.eccentricity.as_ref().map(|e| e.value), &mut warnings);
    Ok(Outcome {
        groups: g,
        regime,
        softness,
        lift,
        forces,
        warnings,
    })
}

fn general_warnings(g: &Groups, eccentricity: Option<f64>, w: &mut Vec<String>) {
    let ratio = g.h0 / g.radius;
    if ratio > 0.01 {
        w.push(format!("h₀/R = {}: lubrication theory assumes h₀ ≪ R; expect relative corrections of order h₀/R", crate::export::number(ratio)));
    }
    if let Some(re) = g.gap_reynolds.filter(|&re| re > 0.1) {
        w.push(format!(
            "the gap Reynolds number {} is not small: the film's inertia, neglected here, matters",
            crate::export::number(re)
        ));
    }
    // The rigid pressure 2x/(1 + x²)² dips to −3√3/8 of the scale at x = −1/√3; the journal's
    // full-film (Sommerfeld) pressure 6ε sin θ(2 + ε cos θ)/((2 + ε²)(1 + ε cos θ)²) in units p*
    // is antisymmetric too, its lobe found on a fine grid of θ.
    let suction = match (g.journal_force_unit, eccentricity) {
        (Some(f), Some(e)) => {
            let peak = (0..3600)
                .map(|i| {
                    let t = std::f64::consts::PI * i as f64 / 3600.0;
                    let h = 1.0 + e * t.cos();
                    6.0 * e * t.sin() * (2.0 + e * t.cos()) / ((2.0 + e * e) * h * h)
                })
                .fold(0.0, f64::max);
            peak * f / g.radius
        }
        _ => 3.0 * 3f64.sqrt() / 8.0 * g.lift_unit / g.contact_length,
    };
    if suction > ATMOSPHERE {
        w.push(format!("the rigid film's suction lobe reaches {:.3e} Pa below ambient, beyond one atmosphere: a liquid film may cavitate there, which this model (full film, no cavitation) ignores", suction));
    }
}

/// The thin compressible layer, solved in full at its softness and spin.
fn thin_layer(
    s: &SceneFile,
    g: &Groups,
    warnings: &mut Vec<String>,
) -> Result<Evaluated, SceneFailure> {
    use crate::numeric::nonlinear::{solve_refined, RefinedParams};
    let v = s.speed.as_ref().map_or(0.0, |v| v.value);
    let spin = s.rotation.as_ref().map_or(0.0, |o| o.value) * g.radius / v;
    if !crate::forces::Rotation::OMEGA.contains(spin) {
        return Err(SceneFailure::Beyond(format!("the spin ΩR/V = {} is outside the thin-layer solver's range [−10, 10]: the sliding speed is no longer the natural scale", crate::export::number(spin))));
    }
    // The solver scales with the sliding speed V and takes the spin ω = ΩR/V separately.
    let eta = g
        .eta_winkler
        .expect("a thin layer has a thickness and ν < 1/2")
        * v
        / g.entrainment;
    if !RefinedParams::SOFTNESS.contains(eta) {
        return Err(SceneFailure::Beyond(format!("the softness η = {} is beyond the full solver's range (η ≤ 10⁴): the coating is too soft for this gap and speed", crate::export::number(eta))));
    }
    let params = RefinedParams {
        rotation: spin,
        ..RefinedParams::default()
    };
    let sol = solve_refined(eta, &params).map_err(|e| {
        SceneFailure::Beyond(format!(
            "the full thin-layer solution at η = {} failed: {e}",
            crate::export::number(eta)
        ))
    })?;
    if eta > 0.2991 {
        warnings.push(format!("η = {} is beyond the radius of the small-η series (0.2991, the branch points ±0.2991i): the forces are from the full nonlinear solution", crate::export::number(eta)));
    }
    let unit = 2.0 * g.viscosity * v * g.radius / g.h0;
    let shear = g.viscosity * v * (2.0 * g.radius / g.h0).sqrt();
    let forces = vec![
        estimate_force(
            "lift_per_length",
            "lift per unit length",
            &sol.lift,
            unit,
            "N/m",
        ),
        estimate_force(
            "drag_per_length",
            "drag per unit length (against the motion when negative)",
            &sol.loads.drag,
            shear,
            "N/m",
        ),
        estimate_force(
            "torque_per_length",
            "torque per unit length about the body's axis, rolling sense",
            &sol.loads.axial_torque,
            shear * g.radius,
            "N",
        ),
        estimate_force(
            "minimum_gap",
            "smallest gap of the deformed film",
            &sol.minimum_gap,
            g.h0,
            "m",
        ),
    ];
    let mut forces = forces;
    if s.rotation.is_none() {
        // A body not driven to spin: the rate at which it would turn if free to (zero torque).
        use crate::numeric::nonlinear::free_rotation_from;
        let free = free_rotation_from(&sol, &params).map_err(|e| {
            SceneFailure::Beyond(format!(
                "the torque-free spin at η = {}: {e}",
                crate::export::number(eta)
            ))
        })?;
        forces.push(estimate_force(
            "free_rotation_rate",
            "spin Ω* at which a body free to rotate feels no torque, rolling sense",
            &free.rotation_rate,
            v / g.radius,
            "rad/s",
        ));
    }
    Ok(Evaluated {
        softness: (eta, "η_W"),
        lift: sol.lift.clone(),
        forces,
    })
}

/// A first-order model: $L = C_1\eta$ with the coefficient's error and the truncation estimate.
fn first_order(
    s: &SceneFile,
    g: &Groups,
    model: Model,
    warnings: &mut Vec<String>,
) -> Result<Evaluated, SceneFailure> {
    use crate::response::{BondedLayer, IncompressibleLayer, PoroelasticLayer, ViscoelasticLayer};
    use crate::scene::material::Material;
    let below = |e: String| SceneFailure::Beyond(e);
    let zeta = g.zeta.unwrap_or(f64::INFINITY);
    let (eta, name, c) = match model {
        Model::Incompressible => (
            g.eta_incompressible,
            "η_i",
            IncompressibleLayer::new(zeta)
                .expect("ζ > 0")
                .checked_lift_coefficient()
                .map_err(|e| below(e.to_string()))?,
        ),
        Model::SoftSlider => {
            let l1 = crate::scene::half_space_lift1();
            (
                g.eta_bonded,
                "η_b",
                Estimate::bound(
                    l1.to_f64(),
                    0.5 * f64::EPSILON * l1.to_f64(),
                    format!("exact: L₁ = {} (the half-space, §5)", l1.to_text()),
                ),
            )
        }
        Model::BondedLayer => (
            g.eta_bonded,
            "η_b",
            BondedLayer::with_exact_ratio(zeta, &g.nu)
                .expect("ζ and ν validated")
                .checked_lift_coefficient()
                .map_err(|e| below(e.to_string()))?,
        ),
        Model::Poroelastic => {
            let gamma = g.gamma.expect("a poroelastic coating has γ");
            let alpha = s.coating.fluid_fraction.as_ref().expect("validated").value;
            let layer = PoroelasticLayer::new(gamma, alpha)
                .map_err(|e| below(format!("the poroelastic layer: {e}")))?;
            (
                g.eta_winkler.expect("thin compressible"),
                "η_W",
                layer.lift(),
            )
        }
        Model::Viscoelastic => {
            let de = g.deborah.expect("a viscoelastic coating has De");
            let layer = <ViscoelasticLayer as Material>::at(de)
                .map_err(|e| below(format!("the viscoelastic layer: {e}")))?;
            (
                g.eta_winkler.expect("thin compressible"),
                "η_W",
                layer.lift(),
            )
        }
        Model::ThinLayer | Model::Journal | Model::Sphere => {
            unreachable!("solved by their own routes")
        }
    };
    if eta > FIRST_ORDER_REACH {
        return Err(SceneFailure::Beyond(format!("the softness {name} = {} is beyond the reach of the first-order {} model (η ≤ {}): no value is given, since its higher orders are not computed and the lift is no longer linear in η (the thin compressible layer's series already fails at η ≈ 0.3). A stiffer coating, a larger gap or a lower speed brings it back", crate::export::number(eta), model.command(), FIRST_ORDER_REACH)));
    }
    let truncation = if model.is_symmetric() {
        3.0 * eta * eta
    } else {
        3.0 * eta
    };
    let why = if model.is_symmetric() {
        "relatively 3η² (the kernel is even, so the lift is odd in η; 3 bounds the Winkler layer's |L₃/L₁| = 2.97)"
    } else {
        "relatively 3η (a causal kernel: the lift has an η² term)"
    };
    if truncation > 1e-3 {
        warnings.push(format!("first order in {name} = {}: the neglected higher orders are estimated at {:.1e} of the lift, {why}; they are included in the error", crate::export::number(eta), truncation));
    }
    let lift = Estimate::estimate(
        c.value() * eta,
        (c.error() + c.value().abs() * truncation) * eta,
        format!(
            "first order L = C₁η with C₁ = {} ± {:.1e} ({}), truncation estimated {why}",
            c.value(),
            c.error(),
            c.method()
        ),
    );
    let forces = vec![estimate_force(
        "lift_per_length",
        "lift per unit length",
        &lift,
        g.lift_unit,
        "N/m",
    )];
    warnings.push(format!("the {} model gives the lift only; drag, torque and the minimum gap (h₀(1 + O(η²)) at first order) come from the thin compressible layer's full solution", model.command()));
    Ok(Evaluated {
        softness: (eta, name),
        lift,
        forces,
    })
}

/// The lined journal (§9) at its eccentricity: the elastic lift along the line of centres and
/// the rigid Sommerfeld load across it, from the exact closed forms.
fn journal(
    s: &SceneFile,
    g: &Groups,
    warnings: &mut Vec<String>,
) -> Result<Evaluated, SceneFailure> {
    let eps = s.eccentricity.as_ref().expect("validated").value;
    let eta = g.eta_journal.expect("a thin compressible lining");
    if eta > FIRST_ORDER_REACH {
        return Err(SceneFailure::Beyond(format!(
            "the softness η_j = {} is beyond the reach of the first-order journal model (η ≤ {})",
            crate::export::number(eta),
            FIRST_ORDER_REACH
        )));
    }
    let report = crate::scene::journal::report(eps, 0.0).map_err(|e| {
        SceneFailure::Beyond(format!(
            "the journal at ε = {}: {e}",
            crate::export::number(eps)
        ))
    })?;
    let entry = |series: &str, k: usize| {
        report
            .series(series)
            .and_then(|s| s.entries.get(k))
            .and_then(|q| q.value().map(|v| (v, q.error())))
            .expect("the journal report has its lift and Sommerfeld series")
    };
    let (cj, cj_err) = entry("lift", 1);
    let (fz, fz_err) = entry("force_z", 0);
    let truncation = 3.0 * eta * eta;
    if truncation > 1e-3 {
        warnings.push(format!("first order in η_j = {}: the neglected higher orders are estimated at {truncation:.1e} of each force (relatively 3η², the lift and the Sommerfeld load being odd and even in η); they are included in the error", crate::export::number(eta)));
    }
    let unit = g.journal_force_unit.expect("a journal");
    let lift = Estimate::estimate(cj * eta, (cj_err + cj.abs() * truncation) * eta, format!("first order F_r = C_j(ε)η_j with C_j = {cj} exact (correctly rounded), truncation estimated relatively 3η²"));
    let rigid = Estimate::estimate(
        fz,
        fz_err + fz.abs() * truncation,
        "rigid Sommerfeld load F_t,0(ε), exact (correctly rounded); its first correction is O(η²)",
    );
    let forces = vec![
        estimate_force(
            "lift_per_length",
            "elastic lift per unit length along the line of centres",
            &lift,
            unit,
            "N/m",
        ),
        estimate_force(
            "sommerfeld_force_per_length",
            "rigid (Sommerfeld) load per unit length across the line of centres",
            &rigid,
            unit,
            "N/m",
        ),
    ];
    Ok(Evaluated {
        softness: (eta, "η_j"),
        lift,
        forces,
    })
}

/// The gap that carries `load` per unit length: from $h_0 = R/10$ down by halves until the lift
/// reaches it, then bisection in $\log h_0$ to $10^{-12}$; the gap's error from the lift's through
/// the local slope $d\ln F/d\ln h_0$.
fn carried(s: &SceneFile, load: f64) -> Result<Outcome, SceneFailure> {
    let lift = |h: f64| -> Result<(Outcome, f64), SceneFailure> {
        let o = at_gap(s, h)?;
        let f = o
            .forces
            .iter()
            .find(|f| f.key == lift_key(s))
            .expect("every model gives the lift")
            .value;
        Ok((o, f))
    };
    let mut hi = s.radius.value / 10.0;
    let (_, f_hi) = lift(hi)?;
    if f_hi >= load {
        return Err(SceneFailure::Beyond(format!("the load per unit length {} N/m is carried with a gap above R/10 = {} m (the lift there is already {:.3e} N/m): a lubricated soft contact needs h₀ ≪ R", crate::export::number(load), crate::export::number(hi), f_hi)));
    }
    let mut lo = hi;
    let mut best = (hi, f_hi);
    loop {
        lo /= 2.0;
        match lift(lo) {
            Ok((_, f)) if f >= load => break,
            Ok((_, f)) => {
                if f < best.1 && lo < hi / 4.0 {
                    return Err(SceneFailure::Beyond(format!("no gap carries {} N/m: the lift stops rising as the gap closes, at {:.4e} N/m near h₀ = {:.3e} m", crate::export::number(load), best.1, best.0)));
                }
                if f > best.1 {
                    best = (lo, f);
                }
                hi = lo;
            }
            Err(e) => return Err(SceneFailure::Beyond(format!("no gap within the model carries {} N/m: the largest lift found is {:.4e} N/m at h₀ = {:.4e} m, and closing the gap further fails: {e}", crate::export::number(load), best.1, best.0))),
        }
    }
    // Bisection in log h₀ between lo (lift ≥ load) and hi (lift < load).
    for _ in 0..200 {
        if (hi / lo).ln() < 1e-13 {
            break;
        }
        let mid = (lo * hi).sqrt();
        if lift(mid)?.1 >= load {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let h0 = (lo * hi).sqrt();
    let (mut o, f) = lift(h0)?;
    let (_, f2) = lift(h0 * (1.0 + 1e-4))?;
    let slope = (f2 / f).ln() / (1.0 + 1e-4f64).ln();
    let rel = o
        .forces
        .iter()
        .find(|f| f.key == lift_key(s))
        .map_or(0.0, |f| f.error / f.value.abs());
    let gap_error = h0 * (rel / slope.abs() + (hi / lo - 1.0));
    o.forces.insert(
        0,
        Force {
            key: "gap",
            meaning: "the gap h₀ that carries the load",
            value: h0,
            error: gap_error,
            kind: ErrorKind::Estimate,
            unit: "m",
            method: format!("bisection in log h₀ on the lift; error from the lift's relative error {rel:.1e} through the slope d ln F/d ln h₀ = {slope:.4}"),
        },
    );
    Ok(o)
}

/// The lift the load is compared with: the force on a sphere, the force per length on a line.
fn lift_key(s: &SceneFile) -> &'static str {
    if s.shape == super::input::Shape::Sphere {
        "lift"
    } else {
        "lift_per_length"
    }
}

/// The sphere on a thin compressible layer at first order: $F = p_s\ell^2L_1\eta_W$ with the
/// exact $L_1 = 12\pi/125$ and the truncation estimated as for the even line-contact kernels.
fn sphere(g: &Groups, warnings: &mut Vec<String>) -> Result<Evaluated, SceneFailure> {
    let eta = g.eta_winkler.expect("a thin compressible coating");
    if eta > FIRST_ORDER_REACH {
        return Err(SceneFailure::Beyond(format!("the softness η_W = {} is beyond the reach of the first-order sphere model (η ≤ {}): its higher orders and the full 3-D solution are not built yet", crate::export::number(eta), FIRST_ORDER_REACH)));
    }
    let l1 = crate::perturb::sphere::SphereFirstOrder::derive(1)
        .expect("n = 1 is in range")
        .lift1;
    let c = l1.to_f64();
    let truncation = 3.0 * eta * eta;
    if truncation > 1e-3 {
        warnings.push(format!("first order in η_W = {}: the neglected higher orders are estimated at {truncation:.1e} of the lift (relatively 3η², by analogy with the line contact: the lift is odd in η); they are included in the error", crate::export::number(eta)));
    }
    warnings
        .push("the sphere model gives the lift only (no drag, torque or minimum gap yet)".into());
    let lift = Estimate::estimate(
        c * eta,
        c * truncation * eta,
        format!(
            "first order L = L₁η with L₁ = {} exact, truncation estimated relatively 3η²",
            l1.to_text()
        ),
    );
    // p_s ℓ² = (2μUR/h₀)·ℓ.
    let forces = vec![estimate_force(
        "lift",
        "lift on the sphere",
        &lift,
        g.lift_unit * g.contact_length,
        "N",
    )];
    Ok(Evaluated {
        softness: (eta, "η_W"),
        lift,
        forces,
    })
}
