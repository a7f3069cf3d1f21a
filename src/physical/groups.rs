//! The dimensionless groups of a scene: the scales of the contact and the softness of every
//! candidate model, from the inputs in any consistent units.
//!
//! With the contact length $\ell = \sqrt{2h_0R}$ and the entrainment speed $U = V + \Omega R$ (both
//! surface speeds, rolling sense), the pressure scale is $p_s = 2\mu UR/(h_0\ell)$ (so that
//! $p_s\ell = 2\mu UR/h_0$ is the unit of lift per length) and:
//! - Winkler (§3): $\eta_W = \sqrt2\,\mu U H_l R^{1/2}/((\lambda + 2G)h_0^{5/2})$;
//! - incompressible (§6): $\eta_i = \mu UR/(2\pi Gh_0^2)$, $\zeta = H_l/\ell$;
//! - half-space (§5) and bonded layer: $\eta_b = (1-\nu)\mu UR/(\pi Gh_0^2)$;
//! - poroelastic (§7, incompressible constituents): $\gamma = \tau/\tau_p = k(\lambda+2G)\ell/(\mu\alpha H_l^2U)$
//!   (the paper's eq. pegamma prints no $\mu$: $\tau_p = \mu H_l^2/(kG)$ needs it);
//! - viscoelastic (Kelvin–Voigt): $\mathrm{De} = \tau U/\ell$;
//! - the gap Reynolds number $\mathrm{Re} = \rho Uh_0^2/(\mu\ell)$ (inertia against viscosity in the film);
//! - journal (§9): $p^* = \mu R^2\Omega/h_0^2$, $\eta_j = \mu\Omega R^2H_l/((\lambda+2G)h_0^3)$.

use super::input::{SceneFile, Shape};
use crate::exact::Rational;
use std::f64::consts::PI;

/// One group: its key, symbol, value, unit (`""` for a pure number) and meaning.
#[derive(Clone, Debug, PartialEq)]
pub struct Group {
    pub key: &'static str,
    pub symbol: &'static str,
    pub value: f64,
    pub unit: &'static str,
    pub meaning: &'static str,
}

/// The groups of a scene at gap `h0`.
#[derive(Clone, Debug, PartialEq)]
pub struct Groups {
    pub h0: f64,
    pub radius: f64,
    pub viscosity: f64,
    /// $\ell = \sqrt{2h_0R}$.
    pub contact_length: f64,
    /// $U = V + \Omega R$ (cylinder), $\Omega R$ (journal).
    pub entrainment: f64,
    /// $p_s\ell = 2\mu UR/h_0$: the unit of lift per length (N/m).
    pub lift_unit: f64,
    pub nu: Rational,
    pub compressibility: f64,
    pub shear_modulus: f64,
    pub thickness: Option<f64>,
    pub zeta: Option<f64>,
    pub crossover: Option<f64>,
    pub eta_winkler: Option<f64>,
    pub eta_incompressible: f64,
    pub eta_bonded: f64,
    pub gamma: Option<f64>,
    pub deborah: Option<f64>,
    pub gap_reynolds: Option<f64>,
    /// Journal: $p^*R = \mu R^3\Omega/h_0^2$, the unit of force per length.
    pub journal_force_unit: Option<f64>,
    pub eta_journal: Option<f64>,
    /// A journal's horizontal scale is its radius, not the contact length.
    pub journal: bool,
}

impl Groups {
    pub fn new(s: &SceneFile, h0: f64) -> Groups {
        let r = s.radius.value;
        let mu = s.viscosity.value;
        let omega = s.rotation.as_ref().map_or(0.0, |o| o.value);
        let ell = (2.0 * h0 * r).sqrt();
        let entrainment = match s.shape {
            Shape::Journal => omega * r,
            _ => s.speed.as_ref().map_or(0.0, |v| v.value) + omega * r,
        };
        let c = &s.coating;
        let g = c.shear_modulus;
        let nu = c.nu();
        let thickness = c.thickness.as_ref().map(|t| t.value);
        let m = c.uniaxial_modulus();
        let zeta = thickness.map(|t| t / ell);
        let journal = s.shape == Shape::Journal;
        let eta_winkler = match (thickness, m) {
            (Some(t), Some(m)) => {
                Some(2f64.sqrt() * mu * entrainment * t * r.sqrt() / (m * h0.powf(2.5)))
            }
            _ => None,
        };
        let gamma = match (&c.permeability, &c.fluid_fraction, thickness, m) {
            (Some(k), Some(a), Some(t), Some(m)) => {
                Some(k.value * m * ell / (mu * a.value * t * t * entrainment))
            }
            _ => None,
        };
        Groups {
            h0,
            radius: r,
            viscosity: mu,
            contact_length: ell,
            entrainment,
            lift_unit: 2.0 * mu * entrainment * r / h0,
            nu: c.poisson_ratio.clone(),
            compressibility: c.compressibility(),
            shear_modulus: g,
            thickness,
            zeta,
            crossover: crate::response::bonded_layer::crossover(&c.poisson_ratio),
            eta_winkler,
            eta_incompressible: mu * entrainment * r / (2.0 * PI * g * h0 * h0),
            eta_bonded: (1.0 - nu) * mu * entrainment * r / (PI * g * h0 * h0),
            gamma,
            deborah: c
                .relaxation_time
                .as_ref()
                .map(|t| t.value * entrainment / ell),
            // The film's length scale: ℓ for a contact, R for a journal.
            gap_reynolds: s.density.as_ref().map(|rho| {
                rho.value * entrainment * h0 * h0 / (mu * if journal { r } else { ell })
            }),
            journal_force_unit: journal.then(|| mu * r.powi(3) * omega.abs() / (h0 * h0)),
            eta_journal: match (journal, thickness, m) {
                (true, Some(t), Some(m)) => Some(mu * omega.abs() * r * r * t / (m * h0.powi(3))),
                _ => None,
            },
            journal,
        }
    }

    /// Every group that is defined for this scene, in a fixed order.
    pub fn list(&self) -> Vec<Group> {
        if self.journal {
            let mut v = vec![
                Group {
                    key: "h0",
                    symbol: "h₀",
                    value: self.h0,
                    unit: "m",
                    meaning: "mean clearance",
                },
                Group {
                    key: "h0_over_r",
                    symbol: "h₀/R",
                    value: self.h0 / self.radius,
                    unit: "",
                    meaning: "clearance over radius (lubrication needs ≪ 1)",
                },
                Group {
                    key: "entrainment",
                    symbol: "U",
                    value: self.entrainment,
                    unit: "m/s",
                    meaning: "surface speed ΩR",
                },
            ];
            if let Some(f) = self.journal_force_unit {
                v.push(Group {
                    key: "pressure_scale",
                    symbol: "p*",
                    value: f / self.radius,
                    unit: "Pa",
                    meaning: "journal pressure scale μR²Ω/h₀²",
                });
            }
            if let Some(zx) = self.crossover {
                v.push(Group { key: "crossover", symbol: "ζ×", value: zx, unit: "", meaning: "thickness (over the pressure's scale) below which the lining acts as a Winkler layer" });
            }
            if let Some(e) = self.eta_journal {
                v.push(Group {
                    key: "eta_journal",
                    symbol: "η_j",
                    value: e,
                    unit: "",
                    meaning: "softness of the lined journal μΩR²H_l/((λ + 2G)h₀³)",
                });
            }
            if let Some(re) = self.gap_reynolds {
                v.push(Group {
                    key: "gap_reynolds",
                    symbol: "Re",
                    value: re,
                    unit: "",
                    meaning: "gap Reynolds number ρUh₀²/(μR) (lubrication needs ≪ 1)",
                });
            }
            return v;
        }
        let mut v = vec![
            Group {
                key: "h0",
                symbol: "h₀",
                value: self.h0,
                unit: "m",
                meaning: "gap at closest approach",
            },
            Group {
                key: "contact_length",
                symbol: "ℓ",
                value: self.contact_length,
                unit: "m",
                meaning: "contact length √(2h₀R)",
            },
            Group {
                key: "h0_over_r",
                symbol: "h₀/R",
                value: self.h0 / self.radius,
                unit: "",
                meaning: "gap over radius (lubrication needs ≪ 1)",
            },
            Group {
                key: "entrainment",
                symbol: "U",
                value: self.entrainment,
                unit: "m/s",
                meaning: "entrainment speed V + ΩR (a journal: ΩR)",
            },
            Group {
                key: "pressure_scale",
                symbol: "p_s",
                value: self.lift_unit / self.contact_length,
                unit: "Pa",
                meaning: "film pressure scale 2μUR/(h₀ℓ)",
            },
        ];
        if let Some(z) = self.zeta {
            v.push(Group {
                key: "zeta",
                symbol: "ζ",
                value: z,
                unit: "",
                meaning: "coating thickness over contact length H_l/ℓ",
            });
        }
        if let Some(zx) = self.crossover {
            v.push(Group { key: "crossover", symbol: "ζ×", value: zx, unit: "", meaning: "thickness below which the coating acts as a Winkler layer (its thin series' first two terms equal)" });
        }
        if let Some(e) = self.eta_winkler {
            v.push(Group {
                key: "eta_winkler",
                symbol: "η_W",
                value: e,
                unit: "",
                meaning:
                    "softness of the thin compressible layer √2μUH_lR^(1/2)/((λ + 2G)h₀^(5/2))",
            });
        }
        v.push(Group {
            key: "eta_incompressible",
            symbol: "η_i",
            value: self.eta_incompressible,
            unit: "",
            meaning: "softness of the incompressible layer μUR/(2πGh₀²)",
        });
        v.push(Group {
            key: "eta_bonded",
            symbol: "η_b",
            value: self.eta_bonded,
            unit: "",
            meaning: "softness of the half-space and the bonded layer (1 − ν)μUR/(πGh₀²)",
        });
        if let Some(g) = self.gamma {
            v.push(Group {
                key: "gamma",
                symbol: "γ",
                value: g,
                unit: "",
                meaning: "poroelastic time ratio k(λ + 2G)ℓ/(μαH_l²U)",
            });
        }
        if let Some(d) = self.deborah {
            v.push(Group {
                key: "deborah",
                symbol: "De",
                value: d,
                unit: "",
                meaning: "Deborah number τU/ℓ",
            });
        }
        if let Some(re) = self.gap_reynolds {
            v.push(Group {
                key: "gap_reynolds",
                symbol: "Re",
                value: re,
                unit: "",
                meaning: "gap Reynolds number ρUh₀²/(μℓ) (lubrication needs ≪ 1)",
            });
        }
        v
    }
}
