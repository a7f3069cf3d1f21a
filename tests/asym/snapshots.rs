//! Snapshots of what a user reads: the CLI's four formats and the LaTeX of p1.

use crate::in_snapshots;
use insta_cmd::{assert_cmd_snapshot, get_cargo_bin};
use std::process::Command;

fn derive(format: &str) -> Command {
    let mut c = Command::new(get_cargo_bin("asym"));
    c.args(["derive", "thin-layer", "--orders", "5", "--format", format]);
    c
}

#[test]
fn thin_layer_text() {
    in_snapshots!({ assert_cmd_snapshot!("thin_layer_text", derive("text")) });
}
#[test]
fn thin_layer_markdown() {
    in_snapshots!({ assert_cmd_snapshot!("thin_layer_markdown", derive("markdown")) });
}
#[test]
fn thin_layer_latex() {
    in_snapshots!({ assert_cmd_snapshot!("thin_layer_latex", derive("latex")) });
}
#[test]
fn thin_layer_json() {
    in_snapshots!({ assert_cmd_snapshot!("thin_layer_json", derive("json")) });
}

#[test]
fn p1_latex() {
    let s = asym::perturb::ThinLayerSeries::derive(1, |_, _| {}).unwrap();
    in_snapshots!({
        insta::assert_snapshot!("p1_latex", asym::export::formula::latex(&s.pressure[1]))
    });
}

#[test]
fn lift_series_through_order_25_is_backend_independent() {
    // The same snapshot is checked by the default and the `gmp` builds.
    let s = asym::perturb::ThinLayerSeries::derive(25, |_, _| {}).unwrap();
    let lines: Vec<String> = s
        .lift_over_pi
        .iter()
        .enumerate()
        .map(|(k, q)| format!("L_{k}/π = {q}"))
        .collect();
    in_snapshots!({ insta::assert_snapshot!("lift_through_25", lines.join("\n")) });
}

fn degenerate(n: &str, format: &str) -> Command {
    let mut c = Command::new(get_cargo_bin("asym"));
    c.args(["derive", "degenerate", "--n", n, "--format", format]);
    c
}

#[test]
fn degenerate_n2_text_and_latex() {
    // The numeric second and third orders carry rounding-level digits and bounds; those are
    // tested against tolerances elsewhere, so the snapshot masks them and keeps the exact rest.
    insta::with_settings!({
        snapshot_path => concat!(env!("CARGO_MANIFEST_DIR"), "/snapshots"),
        prepend_module_to_snapshot => false,
        filters => vec![
            // A numeric value and its error, in text (1.5e-13) or LaTeX (1.5\times10^{-13}).
            (
                r"-?[0-9][0-9.]*(e-?[0-9]+|\\times10\^\{-?[0-9]+\})? (±|\\pm) [0-9.]+(e-?[0-9]+|\\times10\^\{-?[0-9]+\})",
                "[numeric ± bound]",
            ),
        ],
    }, {
        assert_cmd_snapshot!("degenerate_n2_text", degenerate("2", "text"));
        assert_cmd_snapshot!("degenerate_n2_latex", degenerate("2", "latex"));
    });
    in_snapshots!({
        assert_cmd_snapshot!("degenerate_general_text", degenerate("general", "text"));
    });
}
