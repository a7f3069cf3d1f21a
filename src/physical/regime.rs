//! Which model a scene needs: the simplest one that is valid, with the reason, and every
//! rejected candidate with its own.
//!
//! For an elastic coating on a cylinder the bonded layer ([`crate::response::BondedLayer`]) is
//! the exact plane-strain first order for every thickness and Poisson ratio; a simpler model is
//! valid when its first-order lift (in physical units: softness × coefficient) is within
//! [`MODEL_TOLERANCE`] of the bonded layer's. Simplest first: the thin compressible (Winkler)
//! layer, which also has every higher order and the full nonlinear solution, then the
//! incompressible layer and the half-space (one parameter each), then the bonded layer.

use super::groups::Groups;
use super::input::{SceneFile, Shape};
use crate::response::{BondedLayer, IncompressibleLayer};
use std::f64::consts::PI;

/// How close a simpler model's first-order lift must be to the bonded layer's.
pub const MODEL_TOLERANCE: f64 = 0.01;

/// A model, named by the `asym derive` scene that computes it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Model {
    ThinLayer,
    Incompressible,
    SoftSlider,
    BondedLayer,
    Poroelastic,
    Viscoelastic,
    Journal,
    Sphere,
}

impl Model {
    /// The scene command (`thin-layer`, …).
    pub fn command(self) -> &'static str {
        match self {
            Model::ThinLayer => "thin-layer",
            Model::Incompressible => "incompressible",
            Model::SoftSlider => "soft-slider",
            Model::BondedLayer => "bonded-layer",
            Model::Poroelastic => "poroelastic",
            Model::Viscoelastic => "viscoelastic",
            Model::Journal => "journal",
            Model::Sphere => "sphere",
        }
    }
    /// Whether the response is even in $k$ (lift odd in $\eta$, so the first-order truncation is
    /// relatively $O(\eta^2)$); the causal poroelastic and viscoelastic kernels are not.
    pub fn is_symmetric(self) -> bool {
        !matches!(self, Model::Poroelastic | Model::Viscoelastic)
    }
}

/// The chosen model, why, and the rejected candidates with their reasons.
#[derive(Clone, Debug, PartialEq)]
pub struct Regime {
    pub model: Model,
    pub reason: String,
    pub rejected: Vec<(Model, String)>,
}

/// Why no model is given.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RegimeError {
    /// The body has no model in the toolkit yet.
    #[error("a {shape} is not available yet in scene files: {why}")]
    NotAvailable { shape: &'static str, why: String },
    /// The inputs need a model the toolkit does not have.
    #[error("no model here fits this scene: {0}")]
    NoModel(String),
}

fn percent(r: f64) -> String {
    format!("{:.2} %", 100.0 * r)
}

/// The first-order lift per unit $p_s\ell$ of each elastic candidate, and the bonded layer's.
struct Elastic {
    bonded: f64,
    winkler: Option<f64>,
    incompressible: Option<f64>,
    half_space: f64,
}

fn elastic(g: &Groups, zeta: f64) -> Elastic {
    let nu = g.nu.to_f64();
    let layer = BondedLayer::with_exact_ratio(zeta, &g.nu)
        .unwrap_or_else(|_| BondedLayer::new(zeta, nu).expect("ν and ζ validated on input"));
    let bonded = g.eta_bonded * layer.lift_coefficient().value();
    Elastic {
        bonded,
        winkler: g.eta_winkler.map(|e| e * 3.0 * PI / 8.0),
        incompressible: IncompressibleLayer::new(zeta)
            .ok()
            .and_then(|l| l.checked_lift_coefficient().ok())
            .map(|c| g.eta_incompressible * c.value()),
        half_space: g.eta_bonded * 3.0 * PI * PI / 8.0,
    }
}

/// `(relative difference, within tolerance)` of a candidate's lift against the bonded layer's.
fn against(candidate: f64, bonded: f64) -> f64 {
    (candidate / bonded - 1.0).abs()
}

/// Whether the thin compressible layer holds for this coating, as a reason either way.
fn thin_compressible(g: &Groups) -> Result<String, String> {
    let Some(zeta) = g.zeta else {
        return Err("it needs a coating thickness".into());
    };
    if g.compressibility <= 0.0 {
        return Err(
            "ν = 1/2: an incompressible layer has no local (Winkler) response, λ + 2G is infinite"
                .into(),
        );
    }
    let e = elastic(g, zeta);
    let w = e.winkler.expect("ν < 1/2 and a thickness");
    let d = against(w, e.bonded);
    let zx = g.crossover.map_or(String::new(), |z| {
        format!(", ζ× = {}", crate::export::number(z))
    });
    if d <= MODEL_TOLERANCE {
        Ok(format!(
            "its first-order lift is within {} of the bonded layer's at ζ = {}{zx}",
            percent(d),
            crate::export::number(zeta)
        ))
    } else {
        Err(format!("its first-order lift differs from the bonded layer's by {} at ζ = {}{zx} (the coating is not thin against the contact)", percent(d), crate::export::number(zeta)))
    }
}

/// The simplest valid model of the scene.
pub fn choose(s: &SceneFile, g: &Groups) -> Result<Regime, RegimeError> {
    match s.shape {
        Shape::Sphere => return sphere(s, g),
        Shape::Shell => {
            return Err(RegimeError::NotAvailable {
                shape: "shell",
                why: "the elastic shell (paper §8) has no model in the toolkit yet".into(),
            })
        }
        Shape::Journal => return journal(s, g),
        Shape::Cylinder => {}
    }
    let c = &s.coating;
    if c.permeability.is_some() || c.relaxation_time.is_some() {
        let (model, what) = if c.permeability.is_some() {
            (Model::Poroelastic, "the poroelastic layer (§7)")
        } else {
            (Model::Viscoelastic, "the Kelvin–Voigt layer")
        };
        return match thin_compressible(g) {
            Ok(why) => Ok(Regime {
                model,
                reason: format!("{what} is a thin compressible layer with a memory, and the coating is thin: {why}"),
                rejected: vec![(Model::ThinLayer, format!("it ignores the coating's {}", if model == Model::Poroelastic { "pore fluid" } else { "relaxation" }))],
            }),
            Err(why) => Err(RegimeError::NoModel(format!("{what} is a thin compressible layer, and this coating is not one: {why}"))),
        };
    }
    let Some(zeta) = g.zeta else {
        return Ok(Regime {
            model: Model::SoftSlider,
            reason: "no coating thickness: a thick solid, the elastic half-space (§5)".into(),
            rejected: [Model::ThinLayer, Model::Incompressible, Model::BondedLayer]
                .into_iter()
                .map(|m| (m, "it needs a coating thickness".to_string()))
                .collect(),
        });
    };
    let e = elastic(g, zeta);
    let mut rejected = Vec::new();
    match thin_compressible(g) {
        Ok(why) => {
            return Ok(Regime {
                model: Model::ThinLayer,
                reason: format!("the simplest model (local response, every order and the full nonlinear solution): {why}"),
                rejected,
            })
        }
        Err(why) => rejected.push((Model::ThinLayer, why)),
    }
    let candidates = [
        (
            Model::Incompressible,
            e.incompressible,
            "the incompressible layer (§6)",
        ),
        (Model::SoftSlider, Some(e.half_space), "the half-space (§5)"),
    ];
    for (model, lift, what) in candidates {
        match lift {
            Some(l) if against(l, e.bonded) <= MODEL_TOLERANCE => {
                return Ok(Regime {
                    model,
                    reason: format!("{what}: its first-order lift is within {} of the bonded layer's at ζ = {}, ν = {}", percent(against(l, e.bonded)), crate::export::number(zeta), g.nu),
                    rejected,
                })
            }
            Some(l) => rejected.push((model, format!("its first-order lift differs from the bonded layer's by {} at ζ = {}, ν = {}", percent(against(l, e.bonded)), crate::export::number(zeta), g.nu))),
            None => rejected.push((model, "its coefficient is below double precision at this thickness".into())),
        }
    }
    Ok(Regime {
        model: Model::BondedLayer,
        reason: format!("no simpler model is within {} of the exact plane-strain first order of a bonded layer of any Poisson ratio", percent(MODEL_TOLERANCE)),
        rejected,
    })
}

/// A lined journal: the thin compressible layer of §9, valid when the lining is thin against the
/// scale of the pressure, $R\sqrt{1-\varepsilon}$: compared with the bonded layer's compliance
/// at the wavenumber $k = 1/(R\sqrt{1-\varepsilon})$.
fn journal(s: &SceneFile, g: &Groups) -> Result<Regime, RegimeError> {
    let c = &s.coating;
    if c.permeability.is_some() || c.relaxation_time.is_some() {
        return Err(RegimeError::NoModel(
            "the journal bearing (§9) is modelled with an elastic thin compressible lining only"
                .into(),
        ));
    }
    let Some(h) = g.thickness else {
        return Err(RegimeError::NoModel(
            "the journal bearing (§9) needs the lining's thickness (coating.thickness)".into(),
        ));
    };
    if g.compressibility <= 0.0 {
        return Err(RegimeError::NoModel("the journal's model is a thin compressible lining; at ν = 1/2 it has no local response".into()));
    }
    let eps = s.eccentricity.as_ref().map_or(0.0, |e| e.value);
    let k = 1.0 / (g.radius * (1.0 - eps).sqrt());
    let nu = g.nu.to_f64();
    let winkler = h * g.compressibility / (2.0 * g.shear_modulus * (1.0 - nu));
    let bonded = (1.0 - nu)
        * crate::response::bonded_layer::compliance_ratio(2.0 * k * h, g.compressibility)
        / (g.shear_modulus * k);
    let d = against(winkler, bonded);
    if d <= MODEL_TOLERANCE {
        Ok(Regime {
            model: Model::Journal,
            reason: format!("a thin compressible lining (§9): its local compliance is within {} of the bonded layer's at the pressure's scale R√(1 − ε)", percent(d)),
            rejected: vec![],
        })
    } else {
        Err(RegimeError::NoModel(format!("the journal's lining is not thin against the pressure's scale R√(1 − ε) = {} m: its local compliance differs from the bonded layer's by {} (no journal model of a thick lining yet)", crate::export::number(1.0 / k), percent(d))))
    }
}

/// A sphere: so far only its thin compressible (Winkler) layer at first order
/// ([`crate::perturb::sphere`]). Whether the coating is thin is judged by the line contact's
/// comparison with the bonded layer at the same $\zeta$ (an isotropic layer's response to
/// $e^{i\mathbf k\cdot\mathbf x}$ depends on $|\mathbf k|$ alone and is the plane-strain one; the
/// three-dimensional wavenumber weight that would make the judgement exact is not built yet).
fn sphere(s: &SceneFile, g: &Groups) -> Result<Regime, RegimeError> {
    let c = &s.coating;
    if c.permeability.is_some() || c.relaxation_time.is_some() {
        return Err(RegimeError::NotAvailable {
            shape: "sphere",
            why: "only the elastic thin compressible layer has a sphere model so far (paper §10 rows C–G are scalings here too)".into(),
        });
    }
    match thin_compressible(g) {
        Ok(why) => Ok(Regime {
            model: Model::Sphere,
            reason: format!("the sphere on a thin compressible layer (Table 2 row A, with its prefactor): {why} (the line contact's criterion)"),
            rejected: vec![],
        }),
        Err(why) => Err(RegimeError::NotAvailable {
            shape: "sphere",
            why: format!("only the thin compressible layer has a sphere model so far, and this coating is not one: {why}"),
        }),
    }
}
