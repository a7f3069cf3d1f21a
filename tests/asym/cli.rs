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
        let accepted = asym::perturb::ThinLayerLift::ORDERS.accepted();
        assert!(err.contains(&accepted), "--orders {bad}: {err}");
        assert!(!err.contains("panicked"));
    }
}

#[test]
fn help_states_the_order_limit() {
    let out = asym(&["derive", "thin-layer", "--help"]);
    let help = String::from_utf8_lossy(&out.stdout);
    let limit = asym::perturb::ThinLayerLift::ORDERS.accepted();
    assert!(help.contains(&limit), "{help}");
    assert!(limit.contains(&format!("to {}", asym::perturb::MAX_ORDER)));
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
    assert_eq!(v["series"]["lift"]["entries"][1]["exact"], "3*pi/8");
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
        let a = v["series"][key]["entries"].as_array().unwrap();
        assert_eq!(
            a.len(),
            5,
            "{key}: one entry per order 0..=4, zeros included"
        );
        for (k, e) in a.iter().enumerate() {
            assert_eq!(e["order"], k);
            assert!(e["exact"].is_string() && e["latex"].is_string());
            assert_eq!(e["error"], 0.0);
            // A function of x has a null value, never a missing key.
            assert_eq!(e["value"].is_number(), key != "pressure", "{key}");
            assert!(e["value"].is_number() || e["value"].is_null(), "{key}");
        }
    }
    assert_eq!(v["series"]["lift"]["entries"][2]["exact"], "0");
    assert_eq!(
        v["series"]["lift"]["entries"][3]["value"],
        -3.502078138742919
    );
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
        let entries = |v: &serde_json::Value| v["series"][key]["entries"].clone();
        assert_eq!(entries(&full), entries(&lift), "{key}");
        assert_eq!(entries(&lift).as_array().unwrap().len(), 14, "{key}");
    }
    assert!(lift["series"].get("pressure").is_none());
    assert_eq!(lift["parameters"]["lift_only"], serde_json::json!(true));
    assert_eq!(
        full["facts"]["dimensional_lift"],
        lift["facts"]["dimensional_lift"]
    );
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
fn the_whole_series_is_accepted_up_to_the_lifts_limit_and_refused_beyond() {
    // The whole series once had its own, lower limit (101: K = 150 ran for over 8
    // CPU-minutes and 1.9 GiB without finishing); the value-domain engine runs it to the
    // lift's. One past it is refused at once, with the range.
    let top = asym::perturb::MAX_ORDER;
    let out = asym(&["derive", "thin-layer", "--orders", &(top + 1).to_string()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains(&format!("{}", top + 1)) && err.contains(&top.to_string()),
        "{err}"
    );
    let e = asym::perturb::ThinLayerSeries::derive(top + 1, |_, _| {}).unwrap_err();
    assert!(e.to_string().contains(&top.to_string()), "{e}");
}

#[test]
fn resum_accepts_the_lifts_orders_and_refuses_beyond() {
    // `resum --orders 150` once ran for more than two minutes without finishing (the exact
    // Padé table's K⁷ growth), and was refused above 81; the floating rows reach the lift's
    // limit. One past it, and below Domb–Sykes' 11, are refused with the range.
    let top = asym::study::tradeoff::MAX_RESUM_ORDER;
    assert_eq!(top, asym::perturb::MAX_ORDER);
    for k in [top + 1, 10] {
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

/// Every `--help` states each flag's range as the library declares it ([`asym::domain`]):
/// the text is `Domain::accepted()` of the type the parameter belongs to, never typed again.
#[test]
fn help_of_each_command_shows_the_library_domains() {
    use asym::numeric::nonlinear::RefinedParams;
    use asym::numeric::RigidGap;
    use asym::perturb::degenerate::DegenerateFirstOrder;
    use asym::perturb::journal::JournalBearing;
    use asym::perturb::ThinLayerLift;
    use asym::response::{HalfSpace, IncompressibleLayer, PoroelasticLayer};
    use asym::study::tradeoff::Resummation;
    let max_nodes = RefinedParams::default().max_nodes_domain();
    let real = |d: asym::domain::Domain| vec![d.accepted(), d.what.to_string()];
    let integer = |d: asym::domain::IntegerDomain| vec![d.accepted()];
    for (command, wanted) in [
        (
            &["derive", "thin-layer"][..],
            integer(ThinLayerLift::ORDERS),
        ),
        (
            &["derive", "degenerate"],
            vec![format!(
                "{}, or `general`",
                DegenerateFirstOrder::N.accepted()
            )],
        ),
        (&["derive", "soft-slider"], real(HalfSpace::Y)),
        (
            &["derive", "incompressible"],
            real(IncompressibleLayer::ZETA),
        ),
        (
            &["derive", "poroelastic"],
            [real(PoroelasticLayer::GAMMA), real(PoroelasticLayer::ALPHA)].concat(),
        ),
        (
            &["derive", "journal"],
            [real(JournalBearing::EPS_X), real(JournalBearing::EPS_Z)].concat(),
        ),
        (
            &["solve", "thin-layer"],
            [
                real(RefinedParams::SOFTNESS),
                real(RefinedParams::TOLERANCE),
                integer(max_nodes),
            ]
            .concat(),
        ),
        (
            &["solve", "degenerate"],
            [integer(RigidGap::EXPONENT), real(RefinedParams::SOFTNESS)].concat(),
        ),
        (
            &["sweep", "thin-layer"],
            [real(RefinedParams::SOFTNESS), integer(max_nodes)].concat(),
        ),
        (&["resum", "thin-layer"], integer(Resummation::ORDERS)),
    ] {
        let mut args = command.to_vec();
        args.push("--help");
        let out = crate::asym_ok(&args);
        let help = String::from_utf8_lossy(&out.stdout);
        for text in wanted {
            assert!(
                help.contains(&text),
                "{command:?} --help lacks {text:?}:\n{help}"
            );
        }
    }
}

/// Out-of-range values given to the library itself (not through the command line) are
/// refused with a typed error naming the value and the declared range.
#[test]
fn library_errors_name_the_value_and_the_declared_range() {
    use asym::domain::{Domain, IntegerDomain};
    use asym::numeric::RigidGap;
    use asym::perturb::degenerate::DegenerateFirstOrder;
    use asym::perturb::{ThinLayerLift, ThinLayerSeries};
    use asym::response::{HalfSpace, IncompressibleLayer, PoroelasticLayer};
    let real = |e: String, value: &str, d: Domain| {
        assert!(e.contains(&format!("{} = {value}", d.symbol)), "{e}");
        assert!(e.contains(&d.accepted()), "{e}");
    };
    let integer = |e: String, value: &str, d: IntegerDomain| {
        assert!(e.contains(&format!("{} = {value}", d.symbol)), "{e}");
        assert!(e.contains(&d.accepted()), "{e}");
    };
    real(
        HalfSpace::new(-2.5).unwrap_err().to_string(),
        "-2.5",
        HalfSpace::Y,
    );
    real(
        IncompressibleLayer::new(0.0).unwrap_err().to_string(),
        "0",
        IncompressibleLayer::ZETA,
    );
    real(
        PoroelasticLayer::new(-1.0, 0.0).unwrap_err().to_string(),
        "-1",
        PoroelasticLayer::GAMMA,
    );
    real(
        PoroelasticLayer::new(1.0, 1.0).unwrap_err().to_string(),
        "1",
        PoroelasticLayer::ALPHA,
    );
    real(
        PoroelasticLayer::from_fractions(1.0, 0.5, 0.0)
            .unwrap_err()
            .to_string(),
        "0",
        PoroelasticLayer::SOLID_FRACTION,
    );
    for n in [0, 201, -7] {
        let e = DegenerateFirstOrder::derive(n).unwrap_err().to_string();
        integer(e, &n.to_string(), DegenerateFirstOrder::N);
    }
    for k in [0, 151] {
        let e = ThinLayerLift::derive(k, |_, _| {}).unwrap_err().to_string();
        integer(e.clone(), &k.to_string(), ThinLayerLift::ORDERS);
        let e = ThinLayerSeries::derive(k, |_, _| {})
            .unwrap_err()
            .to_string();
        integer(e, &k.to_string(), ThinLayerLift::ORDERS);
    }
    let e = RigidGap::degenerate(13).unwrap_err().to_string();
    assert!(
        e.contains("13") && e.contains(&RigidGap::EXPONENT.accepted()),
        "{e}"
    );
}

/// The library is the library: clap, indicatif and anyhow are the binary's (`src/main.rs`,
/// `src/cli/`), never used by the modules of `src/lib.rs`.
#[test]
fn the_library_uses_no_clap_indicatif_or_anyhow() {
    let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let binary = [src.join("main.rs"), src.join("cli")];
    let mut files = vec![src.clone()];
    let mut offenders = Vec::new();
    let mut seen = 0;
    while let Some(path) = files.pop() {
        if binary.iter().any(|b| path.starts_with(b)) {
            continue;
        }
        if path.is_dir() {
            files.extend(std::fs::read_dir(&path).unwrap().map(|e| e.unwrap().path()));
            continue;
        }
        if path.extension().and_then(|e| e.to_str()) != Some("rs") {
            continue;
        }
        seen += 1;
        let text = std::fs::read_to_string(&path).unwrap();
        for (i, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            let uses = ["clap", "indicatif", "anyhow"].iter().any(|krate| {
                [
                    format!("{krate}::"),
                    format!("use {krate}"),
                    format!("{krate}!"),
                ]
                .iter()
                .any(|p| code.contains(p.as_str()))
            });
            let declares_cli = code.trim_start().starts_with("pub mod cli")
                || code.trim_start().starts_with("mod cli");
            if uses || declares_cli {
                offenders.push(format!("{}:{}: {line}", path.display(), i + 1));
            }
        }
    }
    assert!(
        seen > 20,
        "only {seen} library files found under {}",
        src.display()
    );
    assert!(offenders.is_empty(), "{}", offenders.join("\n"));
}

/// `--format` offers exactly the library's formats, by the names the library gives them, and
/// each name parses back to its format (the library owns the names; clap only lists them).
#[test]
fn formats_are_the_library_formats_by_name() {
    use asym::export::Format;
    let out = crate::asym_ok(&["derive", "thin-layer", "--help"]);
    let help = String::from_utf8_lossy(&out.stdout);
    let names: Vec<&str> = Format::ALL.iter().map(|f| f.name()).collect();
    let listed = format!("[possible values: {}]", names.join(", "));
    assert!(help.contains(&listed), "{help}");
    for f in Format::ALL {
        assert_eq!(f.name().parse::<Format>(), Ok(f));
    }
    let e = "pdf".parse::<Format>().unwrap_err().to_string();
    assert!(e.contains("pdf") && e.contains(&names.join(", ")), "{e}");
}
