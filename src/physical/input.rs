//! A scene file: TOML in SI units, one documented schema ([`SCHEMA`]), read with the position of
//! every value so that each refusal names the key, its line and column, and the accepted range.
//!
//! ```toml
//! [body]
//! shape = "cylinder"        # cylinder | sphere | journal | shell
//! radius = 0.01             # m
//! length = 0.1              # m (optional: without it only forces per unit length)
//! eccentricity = 0.3        # journal only: ε of the gap h₀(1 + ε cos θ)
//! [motion]
//! speed = 0.01              # m/s, parallel to the wall (not for a journal)
//! rotation = 0.0            # rad/s about the body's axis, rolling sense (a journal's spin)
//! [gap]
//! h0 = 1e-5                 # m; or load = … (N, needs length) or load_per_length = … (N/m)
//! [fluid]
//! viscosity = 1e-3          # Pa s
//! density = 1000            # kg/m³ (optional: the gap Reynolds number)
//! [coating]
//! thickness = 1e-5          # m (absent: a thick solid, the half-space)
//! youngs_modulus = 1e6      # Pa; or shear_modulus, with poisson_ratio or lame_lambda
//! poisson_ratio = 0.3
//! permeability = 1e-18      # m² (poroelastic; with fluid_fraction)
//! fluid_fraction = 0.8
//! relaxation_time = 1e-3    # s (Kelvin–Voigt viscoelastic)
//! ```

use crate::domain::{Bound, Domain};
use crate::exact::Rational;
use std::collections::BTreeMap;
use toml::de::{DeTable, DeValue};

/// Where a value came from: the file (1-based line and column), a `--set`, or nowhere.
#[derive(Clone, Debug, PartialEq)]
pub enum Origin {
    File { line: usize, column: usize },
    Set(String),
    Missing,
}

/// A refused scene: the key (`coating.poisson_ratio`), where it is, and why.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{}{key}: {message}", origin_prefix(.origin))]
pub struct SceneError {
    pub key: String,
    pub origin: Origin,
    pub message: String,
}

fn origin_prefix(o: &Origin) -> String {
    match o {
        Origin::File { line, column } => format!("line {line}, column {column}: "),
        Origin::Set(s) => format!("--set {s}: "),
        Origin::Missing => String::new(),
    }
}

/// One key of the schema: its name, what it is (with its unit) and its range.
pub struct Key {
    pub name: &'static str,
    pub what: &'static str,
    pub domain: Option<Domain>,
}

const fn key(name: &'static str, what: &'static str, domain: Option<Domain>) -> Key {
    Key { name, what, domain }
}

/// The schema: each table and its keys, in the order they are documented.
pub const SCHEMA: &[(&str, &[Key])] = &[
    (
        "body",
        &[
            key("shape", "cylinder, sphere, journal or shell", None),
            key(
                "radius",
                "radius R of the body (m)",
                Some(Domain::new(
                    "R",
                    "radius R of the body (m)",
                    Bound::Open(0.0),
                    Bound::None,
                )),
            ),
            key(
                "length",
                "length of the body along its axis (m)",
                Some(Domain::new(
                    "l",
                    "length of the body along its axis (m)",
                    Bound::Open(0.0),
                    Bound::None,
                )),
            ),
            key(
                "eccentricity",
                "eccentricity ε of a journal's gap h₀(1 + ε cos θ)",
                Some(Domain::new(
                    "ε",
                    "eccentricity ε of a journal's gap h₀(1 + ε cos θ)",
                    Bound::Closed(0.0),
                    Bound::Open(1.0),
                )),
            ),
            key(
                "shell_thickness",
                "thickness of a shell's wall (m)",
                Some(Domain::new(
                    "h_s",
                    "thickness of a shell's wall (m)",
                    Bound::Open(0.0),
                    Bound::None,
                )),
            ),
        ],
    ),
    (
        "motion",
        &[
            key(
                "speed",
                "sliding speed V parallel to the wall (m/s)",
                Some(Domain::new(
                    "V",
                    "sliding speed V parallel to the wall (m/s)",
                    Bound::Open(0.0),
                    Bound::None,
                )),
            ),
            key(
                "rotation",
                "spin Ω about the body's axis, rolling sense (rad/s)",
                Some(Domain::new(
                    "Ω",
                    "spin Ω about the body's axis, rolling sense (rad/s)",
                    Bound::None,
                    Bound::None,
                )),
            ),
        ],
    ),
    (
        "gap",
        &[
            key(
                "h0",
                "gap h₀ at closest approach (m; a journal's mean clearance)",
                Some(Domain::new(
                    "h₀",
                    "gap h₀ at closest approach (m)",
                    Bound::Open(0.0),
                    Bound::None,
                )),
            ),
            key(
                "load",
                "load to carry (N; needs body.length)",
                Some(Domain::new(
                    "W",
                    "load to carry (N)",
                    Bound::Open(0.0),
                    Bound::None,
                )),
            ),
            key(
                "load_per_length",
                "load per unit length to carry (N/m)",
                Some(Domain::new(
                    "W/l",
                    "load per unit length to carry (N/m)",
                    Bound::Open(0.0),
                    Bound::None,
                )),
            ),
        ],
    ),
    (
        "fluid",
        &[
            key(
                "viscosity",
                "dynamic viscosity μ (Pa s)",
                Some(Domain::new(
                    "μ",
                    "dynamic viscosity μ (Pa s)",
                    Bound::Open(0.0),
                    Bound::None,
                )),
            ),
            key(
                "density",
                "density ρ (kg/m³)",
                Some(Domain::new(
                    "ρ",
                    "density ρ (kg/m³)",
                    Bound::Open(0.0),
                    Bound::None,
                )),
            ),
        ],
    ),
    (
        "coating",
        &[
            key(
                "thickness",
                "thickness H_l of the coating (m)",
                Some(Domain::new(
                    "H_l",
                    "thickness H_l of the coating (m)",
                    Bound::Open(0.0),
                    Bound::None,
                )),
            ),
            key(
                "youngs_modulus",
                "Young's modulus E (Pa)",
                Some(Domain::new(
                    "E",
                    "Young's modulus E (Pa)",
                    Bound::Open(0.0),
                    Bound::None,
                )),
            ),
            key(
                "shear_modulus",
                "shear modulus G (Pa)",
                Some(Domain::new(
                    "G",
                    "shear modulus G (Pa)",
                    Bound::Open(0.0),
                    Bound::None,
                )),
            ),
            key(
                "poisson_ratio",
                "Poisson ratio ν",
                Some(crate::response::BondedLayer::NU),
            ),
            key(
                "lame_lambda",
                "first Lamé parameter λ (Pa)",
                Some(Domain::new(
                    "λ",
                    "first Lamé parameter λ (Pa)",
                    Bound::None,
                    Bound::None,
                )),
            ),
            key(
                "permeability",
                "permeability k of a poroelastic coating (m²)",
                Some(Domain::new(
                    "k",
                    "permeability k (m²)",
                    Bound::Open(0.0),
                    Bound::None,
                )),
            ),
            key(
                "fluid_fraction",
                "fluid volume fraction α of a poroelastic coating",
                Some(Domain::new(
                    "α",
                    "fluid volume fraction α",
                    Bound::Open(0.0),
                    Bound::Open(1.0),
                )),
            ),
            key(
                "relaxation_time",
                "Kelvin–Voigt relaxation time τ of a viscoelastic coating (s)",
                Some(Domain::new(
                    "τ",
                    "relaxation time τ (s)",
                    Bound::Closed(0.0),
                    Bound::None,
                )),
            ),
        ],
    ),
];

/// A number as read: its value, its text (an exact decimal where it is one), where it is.
#[derive(Clone, Debug, PartialEq)]
pub struct Number {
    pub value: f64,
    pub text: String,
    pub origin: Origin,
}

impl Number {
    /// The exact rational of the decimal as typed (`0.3` is 3/10), else of the `f64`.
    pub fn exact(&self) -> Rational {
        Rational::from_decimal(&self.text).unwrap_or_else(|| Rational::from_f64_exact(self.value))
    }
}

/// The body's shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    Cylinder,
    Sphere,
    Journal,
    Shell,
}

impl Shape {
    pub fn word(self) -> &'static str {
        match self {
            Shape::Cylinder => "cylinder",
            Shape::Sphere => "sphere",
            Shape::Journal => "journal",
            Shape::Shell => "shell",
        }
    }
}

/// What fixes the gap: the gap itself or the load it must carry.
#[derive(Clone, Debug, PartialEq)]
pub enum GapSpec {
    Gap(Number),
    Load(Number),
    LoadPerLength(Number),
}

/// A scene file, read and checked key by key (ranges and combinations); the physics of which
/// model applies is decided later ([`super::regime`]).
#[derive(Clone, Debug, PartialEq)]
pub struct SceneFile {
    pub shape: Shape,
    pub radius: Number,
    pub length: Option<Number>,
    pub eccentricity: Option<Number>,
    pub shell_thickness: Option<Number>,
    pub speed: Option<Number>,
    pub rotation: Option<Number>,
    pub gap: GapSpec,
    pub viscosity: Number,
    pub density: Option<Number>,
    pub coating: Coating,
}

/// The coating's elastic constants, normalised to $G$ and $\nu$ (exact where typed), and its
/// optional thickness and time-dependent properties.
#[derive(Clone, Debug, PartialEq)]
pub struct Coating {
    pub thickness: Option<Number>,
    /// $G$ (Pa).
    pub shear_modulus: f64,
    /// $\nu$, exact: as typed, or from $\lambda/(2(\lambda + G))$ of the typed values.
    pub poisson_ratio: Rational,
    /// How the constants were given, e.g. `youngs_modulus and poisson_ratio`.
    pub given_as: &'static str,
    pub permeability: Option<Number>,
    pub fluid_fraction: Option<Number>,
    pub relaxation_time: Option<Number>,
}

impl Coating {
    pub fn nu(&self) -> f64 {
        self.poisson_ratio.to_f64()
    }
    /// $1 - 2\nu$, correctly rounded from the exact ratio.
    pub fn compressibility(&self) -> f64 {
        (&Rational::one() - &(&Rational::from(2) * &self.poisson_ratio)).to_f64()
    }
    /// $\lambda = 2G\nu/(1 - 2\nu)$ (`None` at $\nu = 1/2$).
    pub fn lame_lambda(&self) -> Option<f64> {
        let c = self.compressibility();
        (c > 0.0).then(|| 2.0 * self.shear_modulus * self.nu() / c)
    }
    /// The uniaxial-strain modulus $\lambda + 2G = 2G(1-\nu)/(1-2\nu)$ (`None` at $\nu = 1/2$).
    pub fn uniaxial_modulus(&self) -> Option<f64> {
        let c = self.compressibility();
        (c > 0.0).then(|| 2.0 * self.shear_modulus * (1.0 - self.nu()) / c)
    }
}

/// The text's line and column (1-based, in characters) of a byte offset.
fn position(text: &str, offset: usize) -> Origin {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    Origin::File { line, column }
}

/// Levenshtein distance, for "did you mean" on misspelt keys.
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

/// `unknown key …; did you mean …? (accepted: …)`.
fn unknown(name: &str, accepted: &[&str], what: &str) -> String {
    let best = accepted
        .iter()
        .map(|k| (distance(name, k), *k))
        .min()
        .filter(|(d, k)| *d <= 2.max(k.len() / 3));
    let hint = best.map_or(String::new(), |(_, k)| format!("; did you mean `{k}`?"));
    format!(
        "unknown {what} `{name}`{hint} ({what}s accepted here: {})",
        accepted.join(", ")
    )
}

/// A value of the file or of a `--set`, with where it is.
struct Found<'a> {
    value: &'a DeValue<'a>,
    origin: Origin,
}

/// The file's tables, with the `--set` values laid over them.
struct Layers<'a> {
    file: &'a DeTable<'a>,
    text: &'a str,
    overrides: BTreeMap<(String, String), (DeValue<'a>, String)>,
}

impl<'a> Layers<'a> {
    fn table(&self, name: &str) -> Option<(&'a DeTable<'a>, Origin)> {
        self.file
            .iter()
            .find(|(k, _)| k.get_ref().as_ref() == name)
            .and_then(|(k, v)| {
                v.get_ref()
                    .as_table()
                    .map(|t| (t, position(self.text, k.span().start)))
            })
    }
    fn get(&'a self, table: &str, name: &str) -> Option<Found<'a>> {
        if let Some((v, set)) = self.overrides.get(&(table.to_string(), name.to_string())) {
            return Some(Found {
                value: v,
                origin: Origin::Set(set.clone()),
            });
        }
        let (t, _) = self.table(table)?;
        t.iter()
            .find(|(k, _)| k.get_ref().as_ref() == name)
            .map(|(_, v)| Found {
                value: v.get_ref(),
                origin: position(self.text, v.span().start),
            })
    }
}

fn refuse(table: &str, name: &str, origin: Origin, message: impl Into<String>) -> SceneError {
    SceneError {
        key: format!("{table}.{name}"),
        origin,
        message: message.into(),
    }
}

fn schema_keys(table: &str) -> &'static [Key] {
    SCHEMA
        .iter()
        .find(|(t, _)| *t == table)
        .map(|(_, k)| *k)
        .expect("a table of the schema")
}

/// A number: a TOML integer or float (never a string), finite, inside its domain.
fn number(layers: &Layers, table: &str, name: &str) -> Result<Option<Number>, SceneError> {
    let Some(found) = layers.get(table, name) else {
        return Ok(None);
    };
    let spec = schema_keys(table)
        .iter()
        .find(|k| k.name == name)
        .expect("a key of the schema");
    let (text, value) = match found.value {
        DeValue::Integer(i) => {
            let digits = i.as_str().replace('_', "");
            let v = if i.radix() == 10 {
                digits.parse::<f64>().ok()
            } else {
                let body = digits.get(2..).unwrap_or("");
                i64::from_str_radix(body, i.radix()).ok().map(|n| n as f64)
            };
            (digits, v)
        }
        DeValue::Float(f) => {
            let t = f.as_str().replace('_', "");
            let v = t.parse::<f64>().ok();
            (t, v)
        }
        other => {
            return Err(refuse(
                table,
                name,
                found.origin,
                format!(
                    "expected a number ({}), found a {}",
                    spec.what,
                    other.type_str()
                ),
            ))
        }
    };
    let Some(value) = value.filter(|v| v.is_finite()) else {
        return Err(refuse(
            table,
            name,
            found.origin,
            format!("{text} is not a finite number ({})", spec.what),
        ));
    };
    if let Some(d) = spec.domain {
        if !d.contains(value) {
            return Err(refuse(
                table,
                name,
                found.origin,
                format!(
                    "{text} is out of range: {} accepts {}",
                    spec.what,
                    d.accepted()
                ),
            ));
        }
    }
    Ok(Some(Number {
        value,
        text,
        origin: found.origin,
    }))
}

fn required(layers: &Layers, table: &str, name: &str, why: &str) -> Result<Number, SceneError> {
    number(layers, table, name)?.ok_or_else(|| {
        let spec = schema_keys(table)
            .iter()
            .find(|k| k.name == name)
            .expect("a key");
        let origin = layers.table(table).map_or(Origin::Missing, |(_, o)| o);
        refuse(
            table,
            name,
            origin,
            format!("missing: {} is required{why}", spec.what),
        )
    })
}

impl SceneFile {
    /// Reads a scene from TOML `text`, with `overrides` (`table.key=value`, the value in TOML
    /// syntax: `0.02`, `"sphere"`) laid over it.
    pub fn parse(text: &str, overrides: &[String]) -> Result<SceneFile, SceneError> {
        let file = DeTable::parse(text).map_err(|e| SceneError {
            key: "file".into(),
            origin: e
                .span()
                .map_or(Origin::Missing, |s| position(text, s.start)),
            message: format!("not valid TOML: {}", e.message()),
        })?;
        let file = file.get_ref();
        let tables: Vec<&str> = SCHEMA.iter().map(|(t, _)| *t).collect();
        // Every table and key known, every table a table.
        for (k, v) in file.iter() {
            let name: &str = k.get_ref().as_ref();
            let origin = position(text, k.span().start);
            if !tables.contains(&name) {
                return Err(SceneError {
                    key: name.into(),
                    origin,
                    message: unknown(name, &tables, "table"),
                });
            }
            let Some(t) = v.get_ref().as_table() else {
                return Err(SceneError {
                    key: name.into(),
                    origin,
                    message: format!(
                        "expected a table [{name}], found a {}",
                        v.get_ref().type_str()
                    ),
                });
            };
            let keys: Vec<&str> = schema_keys(name).iter().map(|k| k.name).collect();
            for (kk, _) in t.iter() {
                let key: &str = kk.get_ref().as_ref();
                if !keys.contains(&key) {
                    return Err(refuse(
                        name,
                        key,
                        position(text, kk.span().start),
                        unknown(key, &keys, "key"),
                    ));
                }
            }
        }
        let mut layers = Layers {
            file,
            text,
            overrides: BTreeMap::new(),
        };
        for set in overrides {
            let bad = |message: String| SceneError {
                key: set.split('=').next().unwrap_or("").trim().to_string(),
                origin: Origin::Set(set.clone()),
                message,
            };
            let (path, value) = set
                .split_once('=')
                .ok_or_else(|| bad("expected table.key=value, e.g. motion.speed=0.02".into()))?;
            let (table, name) = path.trim().split_once('.').ok_or_else(|| {
                bad(format!(
                    "`{}` is not table.key (tables: {})",
                    path.trim(),
                    tables.join(", ")
                ))
            })?;
            if !tables.contains(&table) {
                return Err(bad(unknown(table, &tables, "table")));
            }
            let keys: Vec<&str> = schema_keys(table).iter().map(|k| k.name).collect();
            if !keys.contains(&name) {
                return Err(bad(unknown(name, &keys, "key")));
            }
            let parsed = DeValue::parse(value.trim()).map_err(|e| {
                bad(format!(
                    "`{}` is not a TOML value: {}",
                    value.trim(),
                    e.message()
                ))
            })?;
            layers.overrides.insert(
                (table.into(), name.into()),
                (parsed.into_inner(), set.clone()),
            );
        }
        Self::read(&layers)
    }

    fn read(l: &Layers) -> Result<SceneFile, SceneError> {
        let shape = match l.get("body", "shape") {
            None => {
                let origin = l.table("body").map_or(Origin::Missing, |(_, o)| o);
                return Err(refuse(
                    "body",
                    "shape",
                    origin,
                    "missing: the body's shape is required (cylinder, sphere, journal or shell)",
                ));
            }
            Some(f) => match f.value.as_str() {
                Some("cylinder") => Shape::Cylinder,
                Some("sphere") => Shape::Sphere,
                Some("journal") => Shape::Journal,
                Some("shell") => Shape::Shell,
                Some(other) => {
                    return Err(refuse(
                        "body",
                        "shape",
                        f.origin,
                        unknown(other, &["cylinder", "sphere", "journal", "shell"], "shape"),
                    ))
                }
                None => {
                    return Err(refuse(
                        "body",
                        "shape",
                        f.origin,
                        format!(
                            "expected a string (cylinder, sphere, journal or shell), found a {}",
                            f.value.type_str()
                        ),
                    ))
                }
            },
        };
        let radius = required(l, "body", "radius", "")?;
        let length = number(l, "body", "length")?;
        let eccentricity = number(l, "body", "eccentricity")?;
        let shell_thickness = number(l, "body", "shell_thickness")?;
        let speed = number(l, "motion", "speed")?;
        let rotation = number(l, "motion", "rotation")?;
        let journal = shape == Shape::Journal;
        if journal {
            if let Some(s) = &speed {
                return Err(refuse("motion", "speed", s.origin.clone(), "a journal turns in its sleeve: give its spin motion.rotation (rad/s) instead of a sliding speed (its surface speed is ΩR)"));
            }
            if rotation.as_ref().map_or(true, |r| r.value == 0.0) {
                let origin = rotation.as_ref().map_or_else(
                    || l.table("motion").map_or(Origin::Missing, |(_, o)| o),
                    |r| r.origin.clone(),
                );
                return Err(refuse(
                    "motion",
                    "rotation",
                    origin,
                    "a journal needs a nonzero spin Ω (rad/s)",
                ));
            }
            if eccentricity.is_none() {
                let origin = l.table("body").map_or(Origin::Missing, |(_, o)| o);
                return Err(refuse(
                    "body",
                    "eccentricity",
                    origin,
                    "missing: a journal needs its eccentricity ε in [0, 1)",
                ));
            }
        } else {
            if speed.is_none() {
                let origin = l.table("motion").map_or(Origin::Missing, |(_, o)| o);
                return Err(refuse(
                    "motion",
                    "speed",
                    origin,
                    "missing: the sliding speed V (m/s) is required",
                ));
            }
            if let Some(e) = &eccentricity {
                return Err(refuse(
                    "body",
                    "eccentricity",
                    e.origin.clone(),
                    format!("only a journal has an eccentricity, not a {}", shape.word()),
                ));
            }
        }
        if let (Some(l), Shape::Sphere) = (&length, shape) {
            return Err(refuse(
                "body",
                "length",
                l.origin.clone(),
                "a sphere has no length along an axis: its forces are totals (N)",
            ));
        }
        if let (Some(s), false) = (&shell_thickness, shape == Shape::Shell) {
            return Err(refuse(
                "body",
                "shell_thickness",
                s.origin.clone(),
                format!("only a shell has a wall thickness, not a {}", shape.word()),
            ));
        }
        let given: Vec<(&str, Number)> = ["h0", "load", "load_per_length"]
            .into_iter()
            .filter_map(|k| number(l, "gap", k).transpose().map(|n| n.map(|n| (k, n))))
            .collect::<Result<_, _>>()?;
        let gap = match &given[..] {
            [] => {
                let origin = l.table("gap").map_or(Origin::Missing, |(_, o)| o);
                return Err(refuse("gap", "h0", origin, "missing: give the gap h0 (m), or the load (N) or load_per_length (N/m) it must carry"));
            }
            [(k, n)] => match *k {
                "h0" => {
                    if n.value >= radius.value {
                        return Err(refuse("gap", "h0", n.origin.clone(), format!("{} m is not smaller than the radius R = {} m: lubrication theory needs h0 ≪ R (accepted: 0 < h0 < R)", n.text, radius.text)));
                    }
                    GapSpec::Gap(n.clone())
                }
                "load" => {
                    if length.is_none() && shape != Shape::Sphere {
                        return Err(refuse("gap", "load", n.origin.clone(), format!("a load in N on a {} needs body.length; or give load_per_length (N/m)", shape.word())));
                    }
                    GapSpec::Load(n.clone())
                }
                _ => {
                    if shape == Shape::Sphere {
                        return Err(refuse(
                            "gap",
                            "load_per_length",
                            n.origin.clone(),
                            "a sphere carries a load in N: give gap.load",
                        ));
                    }
                    GapSpec::LoadPerLength(n.clone())
                }
            },
            [_, (k, n), ..] => {
                return Err(refuse(
                    "gap",
                    k,
                    n.origin.clone(),
                    format!(
                        "give one of h0, load and load_per_length, not {}",
                        given
                            .iter()
                            .map(|(k, _)| *k)
                            .collect::<Vec<_>>()
                            .join(" and ")
                    ),
                ));
            }
        };
        let viscosity = required(l, "fluid", "viscosity", "")?;
        let density = number(l, "fluid", "density")?;
        let coating = Self::coating(l)?;
        // The journal, poroelastic and Kelvin–Voigt models are thin compressible layers: the
        // file that asks for one with ν = 1/2 asks for a model that does not exist.
        let needs = if journal {
            Some("the lined journal (§9)")
        } else if coating.permeability.is_some() {
            Some("the poroelastic layer (§7)")
        } else if coating.relaxation_time.is_some() {
            Some("the Kelvin–Voigt layer")
        } else {
            None
        };
        if let (Some(what), true) = (needs, coating.compressibility() <= 0.0) {
            let at = l
                .get("coating", "poisson_ratio")
                .map_or(Origin::Missing, |f| f.origin);
            return Err(refuse("coating", "poisson_ratio", at, format!("ν = 1/2 is out of range for {what}, a thin compressible layer with no local response at ν = 1/2: it accepts −1 < ν < 1/2")));
        }
        Ok(SceneFile {
            shape,
            radius,
            length,
            eccentricity,
            shell_thickness,
            speed,
            rotation,
            gap,
            viscosity,
            density,
            coating,
        })
    }

    fn coating(l: &Layers) -> Result<Coating, SceneError> {
        let origin = l.table("coating").map_or(Origin::Missing, |(_, o)| o);
        let e = number(l, "coating", "youngs_modulus")?;
        let g = number(l, "coating", "shear_modulus")?;
        let nu = number(l, "coating", "poisson_ratio")?;
        let lambda = number(l, "coating", "lame_lambda")?;
        let pair = "give two elastic constants: youngs_modulus or shear_modulus, with poisson_ratio or lame_lambda";
        let (shear_modulus, poisson_ratio, given_as) = match (&e, &g, &nu, &lambda) {
            (Some(e), None, Some(n), None) => {
                let q = n.exact();
                // G = E/(2(1 + ν)).
                (
                    e.value / (2.0 * (1.0 + q.to_f64())),
                    q,
                    "youngs_modulus and poisson_ratio",
                )
            }
            (None, Some(g), Some(n), None) => {
                (g.value, n.exact(), "shear_modulus and poisson_ratio")
            }
            (None, Some(g), None, Some(lam)) => {
                // ν = λ/(2(λ + G)); −1 < ν ≤ 1/2 ⇔ λ > −2G/3.
                if lam.value <= -2.0 * g.value / 3.0 {
                    return Err(refuse("coating", "lame_lambda", lam.origin.clone(), format!("{} Pa is out of range: with G = {} Pa, λ must exceed −2G/3 = {} Pa (Poisson ratio above −1)", lam.text, g.text, crate::export::number(-2.0 * g.value / 3.0))));
                }
                let nu = lam.value / (2.0 * (lam.value + g.value));
                (
                    g.value,
                    Rational::from_f64_exact(nu),
                    "shear_modulus and lame_lambda",
                )
            }
            (None, None, None, None) => {
                return Err(SceneError {
                    key: "coating".into(),
                    origin,
                    message: format!("missing: the coating's elastic constants; {pair}"),
                })
            }
            _ => {
                let typed: Vec<&str> = [
                    ("youngs_modulus", &e),
                    ("shear_modulus", &g),
                    ("poisson_ratio", &nu),
                    ("lame_lambda", &lambda),
                ]
                .iter()
                .filter(|(_, v)| v.is_some())
                .map(|(k, _)| *k)
                .collect();
                let at = [&e, &g, &nu, &lambda]
                    .iter()
                    .find_map(|v| v.as_ref().map(|n| n.origin.clone()))
                    .unwrap_or(origin);
                return Err(SceneError {
                    key: "coating".into(),
                    origin: at,
                    message: format!("{pair}; found {}", typed.join(", ")),
                });
            }
        };
        let permeability = number(l, "coating", "permeability")?;
        let fluid_fraction = number(l, "coating", "fluid_fraction")?;
        match (&permeability, &fluid_fraction) {
            (Some(p), None) => return Err(refuse(
                "coating",
                "fluid_fraction",
                p.origin.clone(),
                "a poroelastic coating (permeability given) needs its fluid_fraction α in (0, 1)",
            )),
            (None, Some(f)) => {
                return Err(refuse(
                    "coating",
                    "permeability",
                    f.origin.clone(),
                    "a poroelastic coating (fluid_fraction given) needs its permeability k (m²)",
                ))
            }
            _ => {}
        }
        let relaxation_time = number(l, "coating", "relaxation_time")?;
        if let (Some(t), Some(_)) = (&relaxation_time, &permeability) {
            return Err(refuse(
                "coating",
                "relaxation_time",
                t.origin.clone(),
                "a coating is poroelastic or viscoelastic here, not both",
            ));
        }
        Ok(Coating {
            thickness: number(l, "coating", "thickness")?,
            shear_modulus,
            poisson_ratio,
            given_as,
            permeability,
            fluid_fraction,
            relaxation_time,
        })
    }
}
