//! The one result type in every command's JSON: each numeric entry says its value, its error,
//! how that error is known (`bound` or `estimate`) and the method; each comparison with the
//! paper is a check whose verdict is computed from the numbers.

use asym::value::{Check, Claim, Estimate, Verdict};
use serde_json::Value;

/// One invocation of every command that has a JSON form (small sizes, so that it runs fast).
const COMMANDS: &[&[&str]] = &[
    &["derive", "thin-layer", "--orders", "5"],
    &["derive", "thin-layer", "--orders", "7", "--lift-only"],
    &["derive", "degenerate", "--n", "2"],
    &["derive", "degenerate", "--n", "3"],
    &["derive", "degenerate", "--n", "general"],
    &["derive", "soft-slider"],
    &["derive", "incompressible", "--zeta", "1"],
    &[
        "derive",
        "incompressible",
        "--zeta",
        "0.1..10",
        "--points",
        "3",
    ],
    &["derive", "bonded-layer", "--zeta", "1", "--nu", "0.3"],
    &["derive", "sphere", "--n", "2"],
    &["derive", "bonded-layer", "--zeta", "0.1..10", "--nu", "0.5"],
    &["derive", "poroelastic", "--gamma", "1", "--alpha", "0.3"],
    &["derive", "poroelastic", "--gamma", "1e-7", "--alpha", "0.3"],
    &[
        "derive",
        "poroelastic",
        "--gamma",
        "0.1..10",
        "--points",
        "3",
    ],
    &["derive", "journal", "--eps-x", "0.3", "--eps-z", "0.2"],
    &["derive", "journal", "--eps-x", "0.1..0.9", "--points", "3"],
    &["solve", "thin-layer", "--eta", "1"],
    &["sweep", "thin-layer", "--eta", "1..3", "--points", "5"],
    &["resum", "thin-layer", "--orders", "21"],
    &["tradeoff", "thin-layer", "--points", "3"],
];

fn json(args: &[&str]) -> Value {
    crate::asym_json(&[args, &["--format", "json"]].concat())
}

fn is_kind(v: &Value) -> bool {
    v == "bound" || v == "estimate"
}

/// Every entry of a coefficient series (an object with `order`) and every estimate (an
/// object with `error_kind`: a table cell or a check) of `v`, recursively, carries the same
/// keys.
fn numeric_entries_are_complete(v: &Value, path: &str, entries: &mut usize) {
    match v {
        Value::Object(o) => {
            if o.contains_key("order") {
                *entries += 1;
                for key in ["value", "error", "error_kind", "method", "exact", "latex"] {
                    assert!(o.contains_key(key), "{path}: no `{key}` in {v}");
                }
                // A number has a value; a function (of x, or of n) has `null`, and is exact.
                let value = &o["value"];
                assert!(value.is_number() || value.is_null(), "{path}: {v}");
                if value.is_null() {
                    assert!(o["exact"].is_string(), "{path}: {v}");
                }
            }
            if o.contains_key("error_kind") {
                *entries += 1;
                assert!(is_kind(&o["error_kind"]), "{path}: {v}");
                assert!(
                    o.get("method").is_some_and(Value::is_string),
                    "{path}: no method in {v}"
                );
                assert!(
                    o.get("error").is_some_and(Value::is_number),
                    "{path}: no error in {v}"
                );
            }
            for (k, x) in o {
                numeric_entries_are_complete(x, &format!("{path}.{k}"), entries);
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                numeric_entries_are_complete(x, &format!("{path}[{i}]"), entries);
            }
        }
        _ => {}
    }
}

#[test]
fn every_numeric_entry_says_how_its_error_is_known_and_every_check_has_a_verdict() {
    for args in COMMANDS {
        let v = json(args);
        let mut entries = 0;
        numeric_entries_are_complete(&v, &args.join(" "), &mut entries);
        assert!(entries > 0, "{args:?}: no numeric entry");
        let checks = v["checks"]
            .as_array()
            .unwrap_or_else(|| panic!("{args:?}: no checks"));
        for c in checks {
            for key in [
                "source",
                "statement",
                "claimed",
                "precision",
                "ours",
                "error",
                "error_kind",
                "method",
                "verdict",
                "evidence",
            ] {
                assert!(c.get(key).is_some(), "{args:?}: no `{key}` in {c}");
            }
            assert!(
                ["agrees", "differs", "paper_slip"].contains(&c["verdict"].as_str().unwrap()),
                "{args:?}: {c}"
            );
            assert!(is_kind(&c["error_kind"]), "{args:?}: {c}");
            // Both sides are finite numbers (JSON null would be a NaN or an infinity).
            for key in ["claimed", "precision", "ours", "error"] {
                assert!(c[key].is_number(), "{args:?}: `{key}` in {c}");
            }
        }
    }
}

/// The scenes that compare with the paper say so as data, and the verdicts follow the numbers.
#[test]
fn paper_comparisons_are_checks_with_computed_verdicts() {
    let verdict = |v: &Value, needle: &str| -> String {
        let found: Vec<&Value> = v["checks"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|c| c["statement"].as_str().unwrap().contains(needle))
            .collect();
        assert_eq!(found.len(), 1, "{needle}: {}", v["checks"]);
        found[0]["verdict"].as_str().unwrap().to_string()
    };
    let thin = json(&["derive", "thin-layer", "--orders", "3"]);
    assert_eq!(verdict(&thin, "3π/8"), "agrees");
    assert_eq!(verdict(&thin, "−9η/10"), "agrees");
    assert_eq!(verdict(&thin, "R^(3/2)"), "agrees");
    let n3 = json(&["derive", "degenerate", "--n", "3"]);
    assert_eq!(verdict(&n3, "0.8859"), "paper_slip");
    let n2 = json(&["derive", "degenerate", "--n", "2"]);
    assert_eq!(verdict(&n2, "351π/(784√2)"), "agrees");
    let slider = json(&["derive", "soft-slider"]);
    assert_eq!(verdict(&slider, "p₁ = 2π(2x² − 1)"), "paper_slip");
    assert_eq!(verdict(&slider, "L₁ = 3π²/8"), "agrees");
    assert_eq!(verdict(&slider, "the prefactor 3π²/8"), "paper_slip");
    assert_eq!(verdict(&slider, "the prefactor 3π/8"), "agrees");
    let journal = json(&["derive", "journal", "--eps-x", "0.5"]);
    // Orders 2–3 are exact closed forms derived by interpolation with a proved degree bound,
    // and say how; orders 0–1 are exact.
    assert_eq!(journal["series"]["lift"]["entries"][1]["method"], "exact");
    for (key, k) in [("lift", 3), ("force_z", 2), ("flux_constant", 2)] {
        let method = journal["series"][key]["entries"][k]["method"]
            .as_str()
            .unwrap();
        assert!(
            method.contains("interpolation") && method.contains("proved degree bound"),
            "{method}"
        );
    }
    let forms = &journal["facts"]["higher_order_closed_forms"]["remark"];
    let bounds = asym::perturb::journal::HigherOrders::derive()
        .unwrap()
        .degree_bounds;
    assert!(
        forms
            .to_string()
            .contains(&format!("at most {} (F_t,2)", bounds[0])),
        "{forms}"
    );
    assert_eq!(verdict(&journal, "the slope 115"), "differs");
    assert_eq!(verdict(&journal, "the exponent −3"), "differs");
    // The cross-engine identity: contact asymptotes of the journal = scaled thin-layer
    // coefficients, computed by the other engine.
    for scaled in ["4√2 Γ₂", "2 C₂", "4√2 L₃"] {
        assert_eq!(verdict(&journal, scaled), "agrees", "{scaled}");
    }
    let poro = json(&["derive", "poroelastic", "--gamma", "1", "--alpha", "0.3"]);
    assert_eq!(verdict(&poro, "γ → 0"), "agrees");
    assert_eq!(verdict(&poro, "γ → ∞"), "agrees");
    assert_eq!(verdict(&poro, "C_p(γ)(1 − α) μ²"), "paper_slip");
}

/// A verdict is computed: the thin layer's checks turn to `differs` when the engine's L₁ is
/// perturbed (the old report string-matched its own note), and a perturbed claim is caught.
#[test]
fn a_perturbed_value_or_claim_differs() {
    use asym::exact::Rational;
    let exact = |k: usize| {
        asym::perturb::ThinLayerSeries::derive(k, |_, _| {})
            .unwrap()
            .lift_over_pi
    };
    let right = asym::scene::thin_layer::scalar_checks(&exact(3));
    assert!(right.iter().all(Check::agrees), "{right:?}");
    let mut wrong = exact(3);
    wrong[1] = &wrong[1] + &Rational::ratio(1, 1_000_000);
    let checks = asym::scene::thin_layer::scalar_checks(&wrong);
    assert!(
        checks.iter().all(|c| c.verdict == Verdict::Differs),
        "{checks:?}"
    );
    // The claim perturbed in its last digit, against an exact value.
    let l1 = 3.0 * std::f64::consts::PI / 8.0;
    let claim = Claim::rounded("§3", "L ≈ 1.1781 η", 1.1782, 4);
    assert_eq!(
        Check::against(claim, Estimate::bound(l1, 0.0, "exact")).verdict,
        Verdict::Differs
    );
}

/// The lift-only report names the primes the lift engine uses (below 2^50), not 62 bits.
#[test]
fn the_modular_report_names_the_primes_it_uses() {
    let v = json(&["derive", "thin-layer", "--orders", "7", "--lift-only"]);
    let notes = v["notes"].to_string();
    assert!(notes.contains("primes below 2^50"), "{notes}");
    assert!(!notes.contains("62 bits"), "{notes}");
}
