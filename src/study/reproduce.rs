//! `asym reproduce`: every number the paper states, beside ours.
//!
//! Nothing here computes a value of its own: each scene's report is built through the library,
//! as its command builds it, and its checks against the paper ([`Check`]) are collected with
//! the command that reproduces them and the line of the paper's source that states the claim.
//! The claims no model of this crate can reach (the cylindrical shell, most spheres of
//! Table 2) are listed as not reproduced, with the reason, rather than left out.

use crate::export::{Cell, Column, Report, Table};
use crate::value::{Check, Verdict};

/// The paper's source file, whose line numbers the rows cite.
pub const PAPER: &str = "skotheim-mahadevan-2005-soft-lubrication.tex";

/// A claim of the paper that a scene checks: the command whose report holds the check, a
/// fragment of the check's source or statement that identifies it (typed words of the claim,
/// never one of our rendered formulas, which may change), and the source lines stating it.
#[derive(Clone, Copy, Debug)]
pub struct Citation {
    pub command: &'static str,
    pub statement: &'static str,
    pub lines: &'static str,
}

const fn cite(command: &'static str, statement: &'static str, lines: &'static str) -> Citation {
    Citation {
        command,
        statement,
        lines,
    }
}

const THIN_LAYER: &str = "asym derive thin-layer";
const DEGENERATE_2: &str = "asym derive degenerate --n 2";
const DEGENERATE_3: &str = "asym derive degenerate --n 3";
const DEGENERATE_N: &str = "asym derive degenerate --n general";
const SLIDER: &str = "asym derive soft-slider --maximum";
const INCOMPRESSIBLE: &str = "asym derive incompressible --zeta 1";
const POROELASTIC: &str = "asym derive poroelastic --gamma 1";
const JOURNAL: &str = "asym derive journal --eps-x 0.053";
const SWEEP: &str = "asym sweep thin-layer --eta 1..3 --points 5";
const ROTATING: &str = "asym solve thin-layer --eta 1e-6 --omega 0.5";

/// Every claim of the paper that a scene checks, in the paper's order. A check of a scene
/// whose source is the paper but which is missing here is an error ([`reproduce`] says so),
/// and so is an entry here that matches no check: the list and the scenes cannot drift apart.
pub const CITATIONS: &[Citation] = &[
    cite(ROTATING, "ω′ is scaled away", "122, 143"),
    cite(THIN_LAYER, "p₀ = 2x/(1 + x²)²", "318"),
    cite(THIN_LAYER, "p₁ = 3(3 − 5x²)/(5(1 + x²)⁵)", "318"),
    cite(THIN_LAYER, "L = (3π/8) η", "322, 1651"),
    cite(THIN_LAYER, "Table 1, thin layer", "327, 1908"),
    cite(THIN_LAYER, "p(−9η/10) = 0", "335"),
    cite(SWEEP, "η_max = 2.06", "342, 1648"),
    cite(DEGENERATE_2, "L₁ = 351π/(784√2)", "395, 403, 1914"),
    cite(DEGENERATE_3, "L₁ ≈ 0.8859", "395, 405, 1917"),
    cite(
        DEGENERATE_2,
        "Table 1, degenerate contact n = 2",
        "403, 1914",
    ),
    cite(
        DEGENERATE_3,
        "Table 1, degenerate contact n = 3",
        "405, 1917",
    ),
    cite(DEGENERATE_2, "p₀ = 6x/(7(1 + x⁴)²)", "422"),
    cite(DEGENERATE_3, "p₀ = 6x/(11(1 + x⁶)²)", "423"),
    cite(DEGENERATE_N, "p₀(n) = 6x/((4n − 1)", "424"),
    cite(DEGENERATE_2, "Γ = 3π/(14√2)", "422"),
    cite(DEGENERATE_3, "Γ = π/11", "423"),
    cite(
        DEGENERATE_2,
        "Γ = 3π(2n − 3) csc(3π/2n)/(n²(4n − 1)) at n = 2",
        "424",
    ),
    cite(
        DEGENERATE_3,
        "Γ = 3π(2n − 3) csc(3π/2n)/(n²(4n − 1)) at n = 3",
        "424",
    ),
    cite(DEGENERATE_N, "Γ(n) = 3π(2n − 3) csc(3π/2n)", "424"),
    cite(SLIDER, "h = 1 + x² + η 2πx/(1 + x²)", "482"),
    cite(SLIDER, "p₁ = 2π(2x² − 1)/(1 + x²)⁴", "486, 491"),
    cite(SLIDER, "L₁ = 3π²/8", "495, 1724"),
    cite(SLIDER, "the prefactor 3π/8", "499"),
    cite(SLIDER, "the prefactor 3π²/8", "1922"),
    cite(SLIDER, "η_max = 0.25 at Y = 1000", "509, 516"),
    cite(INCOMPRESSIBLE, "the prefactor 1/(2π)", "636, 1926"),
    cite(INCOMPRESSIBLE, "C_i → 3π²/8", "638–639"),
    cite(INCOMPRESSIBLE, "the coefficient 30", "686"),
    cite(INCOMPRESSIBLE, "C_i ~ ζ³", "696–698"),
    cite(POROELASTIC, "γ → ∞", "1061–1066"),
    cite(POROELASTIC, "γ → 0", "1067–1071"),
    cite(POROELASTIC, "the sign of dC_p/dγ", "1085–1087"),
    cite(POROELASTIC, "L = C_p(γ)(1 − α)", "1091, 1931"),
    cite(JOURNAL, "L_z = 1 at εx = 0.053", "1357"),
    cite(JOURNAL, "F_r = C_j", "1378"),
    cite(JOURNAL, "the slope 115", "1380"),
    cite(JOURNAL, "12.3 (1 − εx)^−3", "1382"),
    cite(JOURNAL, "Table 1, journal", "1940"),
];

/// A claim of the paper that no model here reaches, and why.
#[derive(Clone, Copy, Debug)]
pub struct Unreached {
    pub source: &'static str,
    pub lines: &'static str,
    pub statement: &'static str,
    pub reason: &'static str,
}

const NO_SHELL: &str =
    "not reproduced: no cylindrical-shell model (the clamped elastica of §8 is not implemented)";
const NO_SPHERE: &str =
    "not reproduced: no sphere model for this row yet (issue 14; `asym derive sphere` has the elastic rows)";

/// The claims listed as not reproduced, in the paper's order.
pub const UNREACHED: &[Unreached] = &[
    Unreached {
        source: "§8",
        lines: "1224–1229",
        statement: "L = C_s(h₀/R) η, linear for η < 100",
        reason: NO_SHELL,
    },
    Unreached {
        source: "Table 1, cylindrical shell",
        lines: "1934–1935",
        statement: "displacement 3√2π² μV(λ + 2G)R^(7/2)/(G(λ + G)h_s³h₀^(1/2)); lift 6√2π² C_s μ²V²(λ + 2G)R^(9/2)/(G(λ + G)h_s³h₀^(5/2))",
        reason: NO_SHELL,
    },
    Unreached {
        source: "Table 1, surface displacement column",
        lines: "1908–1939",
        statement: "the displacement scale of each row",
        reason: "not compared: each is η h₀ by the paper's own definition of η for its row (eqs. 3.3, 4.6, 5.6, 6.12, 7.32, 9.10), a scaling rather than a result; the lifts of the same rows are compared above",
    },
    Unreached {
        source: "Table 2, thin layer",
        lines: "1955",
        statement: "L_s ~ μ²V²H_l R²/(h₀³(2G + λ))",
        reason: "no number to compare (the paper writes ~): `asym derive sphere` derives these powers with their prefactor, F = 4L₁μ²V²H_lR²/((2G + λ)h₀³) with L₁ = 12π/125 exactly",
    },
    Unreached {
        source: "Table 2, degenerate contact",
        lines: "1960",
        statement: "L_s ~ μ²V²H_l R^(4 − 2/n) h₀^(−5 + 2/n)/(2G + λ)",
        reason: "no number to compare (the paper writes ~): `asym derive sphere --n N` derives these powers with their prefactor L₁(n), a rational times π²csc(2π/n), exactly for every n",
    },
    Unreached {
        source: "Table 2, soft slider",
        lines: "1965",
        statement: "L_s ~ (μ²V²/G) R^(5/2)/h₀^(5/2)",
        reason: "no number to compare (the paper writes ~): `asym derive sphere --response half-space` derives these powers with their prefactor, F = 2√2(1 − ν)L₁μ²V²R^(5/2)/(Gh₀^(5/2)) with L₁ = 243π³/25600 exactly",
    },
    Unreached {
        source: "Table 2, incompressible, thickness ≳ √(Rh₀)",
        lines: "1969",
        statement: "L_s ~ (μ²V²/G) R^(5/2)/h₀^(5/2)",
        reason: "no number to compare (the paper writes ~): `asym derive sphere --response incompressible --zeta Z` gives F = √2 L₁(ζ)μ²V²R^(5/2)/(Gh₀^(5/2)) with L₁(ζ) numeric (→ 243π³/25600 as ζ → ∞)",
    },
    Unreached {
        source: "Table 2, incompressible, thickness ≪ √(Rh₀)",
        lines: "1974",
        statement: "L_s ~ (μ²V²/G) H_l R^(3/2)/h₀^(5/2)",
        reason: "Table 2 prints μ²V²H_lR^(3/2)/(Gh₀^(5/2)), but §10, eq. (10.18) (line 1482) gives (μ²V²/G)H_l³R/h₀⁴ for the same case, and `asym derive sphere --response thin-incompressible` derives the latter with its prefactor, F = (432π/875)μ²V²H_l³R/(Gh₀⁴): the table row is a slip",
    },
    Unreached {
        source: "Table 2, poroelastic",
        lines: "1980",
        statement: "L_s ~ μ²V²H_l R²/((2G + λ)h₀³)",
        reason: NO_SPHERE,
    },
    Unreached {
        source: "Table 2, shell, h_s ≫ h₀",
        lines: "1983",
        statement: "L_s ~ (μ²V²/G) R⁴/(h_s^(5/2)h₀^(3/2))",
        reason: NO_SPHERE,
    },
    Unreached {
        source: "Table 2, shell, h_s ≲ h₀",
        lines: "1988",
        statement: "L_s ~ (μ²V²/G) R^(5/2)/(h_s h₀^(3/2))",
        reason: NO_SPHERE,
    },
    Unreached {
        source: "Table 2, journal bearing (ball and socket)",
        lines: "1992",
        statement: "L_s ~ μω²R²H_l R⁴/((2G + λ)h₀⁵)",
        reason: NO_SPHERE,
    },
];

/// One claim of the paper with our check of it and how to reproduce that.
#[derive(Clone, Debug)]
pub struct Row {
    pub check: Check,
    pub citation: Citation,
}

/// Every check against the paper, and the claims not reproduced.
#[derive(Clone, Debug)]
pub struct Reproduction {
    pub rows: Vec<Row>,
    pub unreached: &'static [Unreached],
}

/// A scene failed to build, or its checks and [`CITATIONS`] disagree.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ReproduceError {
    #[error("`{command}` failed: {reason}")]
    Scene {
        command: &'static str,
        reason: String,
    },
    #[error("`{command}` checks a claim of the paper that the reproduction does not cite: {statement:?} ({origin})")]
    Uncited {
        command: &'static str,
        origin: String,
        statement: String,
    },
    #[error("`{command}` has {found} checks matching the cited {statement:?}, not one")]
    Unmatched {
        command: &'static str,
        statement: &'static str,
        found: usize,
    },
}

/// Whether `key` identifies the check: a fragment of its source or of its statement.
fn identifies(key: &str, c: &Check) -> bool {
    c.claim.source.contains(key) || c.claim.statement.contains(key)
}

/// A check whose source is the paper (a section, table or figure), not another engine.
fn is_paper(c: &Check) -> bool {
    let s = c.claim.source.as_str();
    s.starts_with('§') || s.starts_with("Table") || s.starts_with("figure")
}

/// The checks of the report each command builds, through the library.
fn scene_checks(command: &'static str) -> Result<Vec<Check>, ReproduceError> {
    let failed = |e: &dyn std::fmt::Display| ReproduceError::Scene {
        command,
        reason: e.to_string(),
    };
    use crate::perturb::degenerate::{DegenerateFirstOrder, DegenerateGeneral};
    use crate::scene;
    let report = match command {
        THIN_LAYER => {
            let s =
                crate::perturb::ThinLayerSeries::derive(5, |_, _| {}).map_err(|e| failed(&e))?;
            scene::thin_layer::report(&s)
        }
        DEGENERATE_2 | DEGENERATE_3 => {
            let n = if command == DEGENERATE_2 { 2 } else { 3 };
            scene::degenerate::report(&DegenerateFirstOrder::derive(n).map_err(|e| failed(&e))?)
        }
        DEGENERATE_N => {
            scene::degenerate::general_report(&DegenerateGeneral::derive().map_err(|e| failed(&e))?)
        }
        SLIDER => {
            let y = 1000.0;
            let s = scene::soft_slider::SoftSlider::derive(y).map_err(|e| failed(&e))?;
            let mut r = scene::soft_slider::report(&s);
            let m =
                super::slider_maximum::slider_maximum(y, &mut |_, _| {}).map_err(|e| failed(&e))?;
            scene::soft_slider::add_maximum(&mut r, y, &m);
            r
        }
        INCOMPRESSIBLE => scene::incompressible::report(1.0).map_err(|e| failed(&e))?,
        POROELASTIC => scene::poroelastic::report(1.0, 0.0, 1.0),
        JOURNAL => scene::journal::report(0.053, 0.0).map_err(|e| failed(&e))?,
        SWEEP => {
            // The sweep's samples bracket the maximum in [1.5, 2.5]; the optimiser's root
            // is the sweep's η_max (to its error).
            use crate::numeric::nonlinear::{maximize_lift, MaximumParams};
            let m = maximize_lift(1.5, 2.5, &MaximumParams::default()).map_err(|e| failed(&e))?;
            return Ok(vec![super::sweep::eta_max_check(&m.eta)]);
        }
        ROTATING => {
            // Two full solves at η = 1e-6, spinning at ω = 1/2 and at rest: the lift ratio
            // tells the paper's (1 − ω)² from the equations' (1 + ω)².
            use crate::numeric::nonlinear::RefinedParams;
            let check = super::solve::rotation_scaling_check(0.5, &RefinedParams::default())
                .map_err(|e| failed(&e))?;
            return Ok(vec![check]);
        }
        _ => unreachable!("every cited command is built here: {command}"),
    };
    Ok(report.checks)
}

/// The commands cited, each once, in the order first cited.
fn commands() -> Vec<&'static str> {
    let mut v: Vec<&'static str> = Vec::new();
    for c in CITATIONS {
        if !v.contains(&c.command) {
            v.push(c.command);
        }
    }
    v
}

/// Builds every cited scene (in parallel: the nonlinear ones take seconds) and pairs each of
/// its checks against the paper with its citation.
pub fn reproduce() -> Result<Reproduction, ReproduceError> {
    let commands = commands();
    let built: Vec<Result<Vec<Check>, ReproduceError>> = std::thread::scope(|s| {
        let handles: Vec<_> = commands
            .iter()
            .map(|&c| s.spawn(move || scene_checks(c)))
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a scene does not panic"))
            .collect()
    });
    let mut rows = Vec::new();
    for (&command, checks) in commands.iter().zip(built) {
        let checks: Vec<Check> = checks?.into_iter().filter(is_paper).collect();
        let cited: Vec<&Citation> = CITATIONS.iter().filter(|c| c.command == command).collect();
        for c in &cited {
            let found = checks.iter().filter(|k| identifies(c.statement, k)).count();
            if found != 1 {
                return Err(ReproduceError::Unmatched {
                    command,
                    statement: c.statement,
                    found,
                });
            }
        }
        for check in checks {
            let citation = cited
                .iter()
                .find(|c| identifies(c.statement, &check))
                .ok_or_else(|| ReproduceError::Uncited {
                    command,
                    origin: check.claim.source.clone(),
                    statement: check.claim.statement.clone(),
                })?;
            rows.push(Row {
                check,
                citation: **citation,
            });
        }
    }
    // The paper's order: by the first line cited.
    rows.sort_by_key(|r| first_line(r.citation.lines));
    Ok(Reproduction {
        rows,
        unreached: UNREACHED,
    })
}

fn first_line(lines: &str) -> u32 {
    lines
        .split(|c: char| !c.is_ascii_digit())
        .find(|s| !s.is_empty())
        .and_then(|s| s.parse().ok())
        .unwrap_or(u32::MAX)
}

impl Reproduction {
    /// How many rows have the verdict.
    pub fn count(&self, v: Verdict) -> usize {
        self.rows.iter().filter(|r| r.check.verdict == v).count()
    }
}

/// How ours was obtained, in words: an exact value says so.
fn method(c: &Check) -> String {
    match c.ours.method() {
        "exact" => "exact (closed form from the exact engine; the correctly rounded f64)".into(),
        m => format!("{m} ({} error)", c.ours.kind().word()),
    }
}

/// The report of `asym reproduce`.
pub fn report(r: &Reproduction) -> Report {
    let mut report = Report::new("reproduce", "Every number the paper states, beside ours");
    report.command = "reproduce";
    // The paper is what the command reads, not an input: it is named in the notes.
    report.parameters = Vec::new();
    report.method = vec![
        "Each scene's report is built through the library exactly as its command builds it, and its checks against the paper are collected: the paper's claim as it prints it (with its section, equation or table and the line of the paper's source), our value (exact where a closed form exists, otherwise with its error and whether that error is a proved bound or an estimate), how ours was obtained, and the verdict computed from the two: *agrees* when they differ by no more than our error plus the claim's printed precision, *differs* otherwise, and *paper slip* where the disagreement is explained (a typo, a rounding, a dropped factor; the evidence says which).".into(),
        "The command in each row reproduces the number: run it and its checks show the same claim and the same value. Claims that no model here reaches are listed after, with the reason.".into(),
    ];
    report.checks = r.rows.iter().map(|row| row.check.clone()).collect();
    report.tables = vec![
        Table {
            key: "reproduction",
            title: "How each claim is reproduced".into(),
            columns: vec![
                Column::new("item", "#", "\\#"),
                Column::new("source", "source", "\\text{source}"),
                Column::new("lines", "paper line", "\\text{paper line}"),
                Column::new("verdict", "verdict", "\\text{verdict}"),
                Column::new("method", "how ours was obtained", "\\text{method}"),
                Column::new("command", "command", "\\text{command}"),
            ],
            rows: r
                .rows
                .iter()
                .enumerate()
                .map(|(i, row)| {
                    vec![
                        Cell::Count(i as u64 + 1),
                        Cell::Text(row.check.claim.source.clone()),
                        Cell::Text(row.citation.lines.into()),
                        Cell::Text(row.check.verdict.word().into()),
                        Cell::Text(method(&row.check)),
                        Cell::Text(row.citation.command.into()),
                    ]
                })
                .collect(),
        },
        Table {
            key: "not_reproduced",
            title: "Claims not reproduced".into(),
            columns: vec![
                Column::new("source", "source", "\\text{source}"),
                Column::new("lines", "paper line", "\\text{paper line}"),
                Column::new("statement", "claim", "\\text{claim}"),
                Column::new("reason", "reason", "\\text{reason}"),
            ],
            rows: r
                .unreached
                .iter()
                .map(|u| {
                    vec![
                        Cell::Text(u.source.into()),
                        Cell::Text(u.lines.into()),
                        Cell::Text(u.statement.into()),
                        Cell::Text(u.reason.into()),
                    ]
                })
                .collect(),
        },
    ];
    report.notes = vec![format!(
        "{} claims checked: {} agree, {} differ, {} are slips of the paper; {} not reproduced",
        r.rows.len(),
        r.count(Verdict::Agrees),
        r.count(Verdict::Differs),
        r.count(Verdict::PaperSlip),
        r.unreached.len()
    ), format!("the paper: Skotheim & Mahadevan, Soft lubrication: the elastohydrodynamics of nonconforming and conforming contacts (2005), source {PAPER}")];
    report
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_ordered_by_their_first_cited_line() {
        assert_eq!(first_line("322, 1651"), 322);
        assert_eq!(first_line("1061–1066"), 1061);
        assert_eq!(first_line(""), u32::MAX);
    }

    #[test]
    fn every_cited_command_is_one_the_reproduction_builds() {
        // scene_checks panics on an unknown command; the list of commands is the cited ones.
        assert!(commands().len() >= 9);
        assert!(commands().iter().all(|c| c.starts_with("asym ")));
    }
}
