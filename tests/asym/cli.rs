//! The command line: bad input exits 2 with a message naming the value and the range.

use crate::asym;

#[test]
fn bad_orders_exit_2_naming_value_and_range() {
    for (bad, needle) in [
        ("0", "0 is out of range"),
        ("-3", "-3 is out of range"),
        ("2.5", "\"2.5\" is not an integer"),
        ("abc", "\"abc\" is not an integer"),
        ("151", "151 is out of range"),
        ("99999999999999999999", "is out of range"),
        ("18446744073709551615", "is out of range"),
    ] {
        let out = asym(&["derive", "thin-layer", "--orders", bad]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "--orders {bad}: {err}");
        assert!(err.contains(needle), "--orders {bad}: {err}");
        assert!(err.contains("from 1 to 150"), "--orders {bad}: {err}");
        assert!(!err.contains("panicked"));
    }
}

#[test]
fn help_states_the_order_limit() {
    let out = asym(&["derive", "thin-layer", "--help"]);
    let help = String::from_utf8_lossy(&out.stdout);
    let limit = format!("from 1 to {}", asym::perturb::MAX_ORDER);
    assert!(help.contains(&limit), "{help}");
}

#[test]
fn unknown_scene_and_format_exit_2() {
    let out = asym(&["derive", "thin-shell"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("thin-shell"));
    let out = asym(&["derive", "thin-layer", "--format", "pdf"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("pdf") && err.contains("text, markdown, latex, json"),
        "{err}"
    );
}

#[test]
fn output_file_is_written_whole() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("series.json");
    let out = asym(&[
        "derive",
        "thin-layer",
        "--orders",
        "3",
        "--format",
        "json",
        "-o",
    ])
    .status;
    assert_eq!(out.code(), Some(2), "-o without a file is bad input");
    let out = asym(&[
        "derive",
        "thin-layer",
        "--orders",
        "3",
        "--format",
        "json",
        "-o",
        path.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0));
    assert!(
        out.stdout.is_empty(),
        "nothing on stdout when writing a file"
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(v["lift"][1]["exact"], "3*pi/8");
    // No temporary file is left behind.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    // A directory that does not exist: bad input, exit 2, no panic.
    let out = asym(&["derive", "thin-layer", "-o", "/nonexistent/dir/x.md"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("/nonexistent/dir/x.md"));
}

#[test]
fn no_progress_bar_when_stderr_is_not_a_terminal() {
    let out = asym(&["derive", "thin-layer", "--orders", "30"]);
    assert_eq!(out.status.code(), Some(0));
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn json_contract() {
    let out = asym(&["derive", "thin-layer", "--orders", "4", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["scene"], "thin-layer");
    assert_eq!(v["parameters"]["orders"], 4);
    for key in ["lift", "pressure", "flux_constant", "torque"] {
        let a = v[key].as_array().unwrap();
        assert_eq!(
            a.len(),
            5,
            "{key}: one entry per order 0..=4, zeros included"
        );
        for (k, e) in a.iter().enumerate() {
            assert_eq!(e["order"], k);
            assert!(e["exact"].is_string() && e["latex"].is_string());
            assert_eq!(e["error"], 0.0);
            assert_eq!(e.get("value").is_some(), key != "pressure", "{key}");
        }
    }
    assert_eq!(v["lift"][2]["exact"], "0");
    assert_eq!(v["lift"][3]["value"], -3.502078138742919);
}

/// `--lift-only` (the multimodular engine) prints the same lift, load and torque entries as
/// the full exact engine, and no pressure terms.
#[test]
fn lift_only_agrees_with_the_full_series_in_json() {
    let json = |extra: &[&str]| {
        let mut args = vec!["derive", "thin-layer", "--orders", "13", "--format", "json"];
        args.extend_from_slice(extra);
        let out = asym(&args);
        assert_eq!(out.status.code(), Some(0), "{args:?}");
        serde_json::from_slice::<serde_json::Value>(&out.stdout).unwrap()
    };
    let (full, lift) = (json(&[]), json(&["--lift-only"]));
    for key in ["lift", "flux_constant", "torque"] {
        assert_eq!(full[key], lift[key], "{key}");
        assert_eq!(lift[key].as_array().unwrap().len(), 14, "{key}");
    }
    assert!(lift.get("pressure").is_none());
    assert_eq!(lift["parameters"]["lift_only"], serde_json::json!(true));
    assert_eq!(full["dimensional_lift"], lift["dimensional_lift"]);
    let bad = asym(&["derive", "thin-layer", "--lift-only", "--orders", "151"]);
    assert_eq!(bad.status.code(), Some(2));
}

/// Negative values in exponent form reach our range check (clap alone would read `-1e-3` as
/// an unknown flag), for every real-valued parameter of every scene.
#[test]
fn negative_exponent_values_get_the_range_message() {
    for args in [
        &["derive", "poroelastic", "--gamma", "-1e-3"][..],
        &["derive", "poroelastic", "--gamma", "1", "--alpha", "-1e-3"],
        &["derive", "incompressible", "--zeta", "-1e3..1"],
        &["derive", "soft-slider", "--y", "-1e3"],
        &["derive", "journal", "--eps-x", "-1e-3"],
        &["solve", "thin-layer", "--eta", "-1e-8"],
    ] {
        let out = asym(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains("is out of range"), "{args:?}: {err}");
        assert!(err.contains("accepts"), "{args:?}: {err}");
    }
}

#[test]
fn the_whole_series_beyond_its_limit_is_refused_at_once_and_says_what_works() {
    // `--orders 150` once ran for over 8 CPU-minutes and 1.9 GiB without finishing.
    let limit = asym::perturb::MAX_SERIES_ORDER;
    for k in [limit + 1, asym::perturb::MAX_ORDER] {
        let out = asym(&["derive", "thin-layer", "--orders", &k.to_string()]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{err}");
        assert!(err.contains(&format!("up to order {limit}")), "{err}");
        assert!(err.contains("--lift-only"), "{err}");
    }
    let e = asym::perturb::ThinLayerSeries::derive(limit + 1, |_| {}).unwrap_err();
    assert!(e.to_string().contains(&limit.to_string()), "{e}");
}

#[test]
fn resum_refuses_orders_whose_pade_table_would_not_finish() {
    // `resum --orders 150` ran for more than two minutes without finishing (K⁷ growth).
    let top = asym::study::tradeoff::MAX_RESUM_ORDER;
    for k in [top + 1, asym::perturb::MAX_ORDER] {
        let out = asym(&["resum", "thin-layer", "--orders", &k.to_string()]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{err}");
        assert!(err.contains(&format!("from 11 to {top}")), "{err}");
    }
    let help = asym(&["resum", "thin-layer", "--help"]);
    assert!(String::from_utf8_lossy(&help.stdout).contains(&format!("from 11 to {top}")));
}

/// Runs `asym` with a pseudo-terminal on stderr (through util-linux `script`), returning what
/// the terminal showed, or `None` where `script` is missing.
fn on_a_terminal(args: &[&str]) -> Option<String> {
    let bin = insta_cmd::get_cargo_bin("asym");
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.txt");
    let command = format!("{} {} -o {}", bin.display(), args.join(" "), out.display());
    let run = std::process::Command::new("script")
        .args(["-qec", &command, "/dev/null"])
        .output()
        .ok()?;
    assert!(
        run.status.success(),
        "{command}: {}",
        String::from_utf8_lossy(&run.stdout)
    );
    Some(String::from_utf8_lossy(&run.stdout).replace('\r', "\n"))
}

#[test]
fn progress_bars_show_on_a_terminal_and_never_flash_zero_of_zero() {
    for (args, label) in [
        (
            &["derive", "thin-layer", "--orders", "60", "--lift-only"][..],
            "primes",
        ),
        (
            &["sweep", "thin-layer", "--eta", "0.1..1", "--points", "12"][..],
            "sweep points",
        ),
        (&["resum", "thin-layer", "--orders", "31"][..], "Padé rows"),
        (
            &["tradeoff", "thin-layer", "--points", "3"][..],
            "reference solves",
        ),
    ] {
        let Some(screen) = on_a_terminal(args) else {
            eprintln!("`script` is not installed: progress bars not checked");
            return;
        };
        assert!(
            screen.contains(label),
            "{args:?}: no {label:?} bar in {screen:?}"
        );
        assert!(
            !screen.contains(" 0/0 "),
            "{args:?} flashed 0/0: {screen:?}"
        );
    }
}
