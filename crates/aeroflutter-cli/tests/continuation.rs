//! `aeroflutter continuation` as a user meets it: the outputs, the Hopf
//! point's character, the located events, the time-marched overlay, and
//! bad input naming its option.

mod common;

use common::{aeroflutter, json, refused_naming_the_key};

fn case(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../cases")
        .join(name)
}

/// Every output is written for the hardening case; the character is
/// supercritical; two folds are located to 1e-4; the CSV has a row per
/// orbit with the stable column; a bifurcation directory is overlaid.
#[test]
fn continuation_writes_branches_and_events() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("c");
    let bif = dir.path().join("b");
    std::fs::create_dir_all(&bif).unwrap();
    std::fs::write(
        bif.join("bifurcation.csv"),
        "direction_up,settled,preset_angle_deg,reduced_velocity,frequency,alpha_amplitude\n\
         1,1,0.0,7.0,0.56,0.27\n1,0,0.0,7.5,0.57,0.9\n",
    )
    .unwrap();
    aeroflutter()
        .arg("continuation")
        .arg(case("lee_cubic.toml"))
        .args(["--speeds", "5:12", "--quiet", "--out"])
        .arg(&out)
        .arg("--bifurcation")
        .arg(&bif)
        .assert()
        .success();
    for f in [
        "continuation.json",
        "continuation.csv",
        "continuation.png",
        "floquet.png",
    ] {
        assert!(out.join(f).metadata().is_ok_and(|m| m.len() > 0), "{f}");
    }
    let doc = json(&out.join("continuation.json"));
    assert_eq!(doc["character"], "supercritical");
    let run = &doc["runs"][0];
    assert!(run["hopf"]["lyapunov_coefficient"].as_f64().unwrap() < 0.0);
    let events = run["events"].as_array().unwrap();
    let folds: Vec<&serde_json::Value> = events.iter().filter(|e| e["kind"] == "fold").collect();
    assert_eq!(folds.len(), 2, "{events:?}");
    for f in folds {
        assert!(f["located"].as_bool().unwrap());
        assert!(f["speed_uncertainty"].as_f64().unwrap() < 1e-4);
    }
    let csv = std::fs::read_to_string(out.join("continuation.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    for c in [
        "reduced_velocity",
        "pitch_amplitude",
        "stable",
        "period",
        "frequency",
    ] {
        assert!(header.contains(&c), "{c}");
    }
    let orbits = run["orbits"].as_array().unwrap().len();
    assert_eq!(csv.lines().count(), orbits + 1);
    // Unstable orbits exist (between the folds), and the warning about
    // the model's small-angle aerodynamics is given.
    assert!(
        run["orbits"]
            .as_array()
            .unwrap()
            .iter()
            .any(|o| o["stable"] == false)
    );
    let warnings = doc["warnings"].as_array().unwrap();
    assert!(
        warnings
            .iter()
            .any(|w| w.as_str().unwrap().contains("15 deg"))
    );
}

/// The softening case is subcritical.
#[test]
fn softening_case_is_subcritical() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("c");
    aeroflutter()
        .arg("continuation")
        .arg(case("lee_softening.toml"))
        .args(["--speeds", "5:8", "--quiet", "--out"])
        .arg(&out)
        .assert()
        .success();
    let doc = json(&out.join("continuation.json"));
    assert_eq!(doc["character"], "subcritical");
}

/// Bad input exits 2 naming the option, and writes nothing.
#[test]
fn bad_input_names_the_option() {
    let dir = tempfile::tempdir().unwrap();
    let lee = case("lee_cubic.toml");
    let lee = lee.to_str().unwrap();
    let cases: [(&str, &[&str], &str); 7] = [
        ("continuation", &[lee, "--speeds", "7:9"], "--speeds"),
        ("continuation", &[lee, "--speeds", "9:7"], "--speeds"),
        ("continuation", &[lee, "--speeds", "abc"], "--speeds"),
        ("continuation", &[lee, "--step", "0"], "--step"),
        (
            "continuation",
            &[lee, "--steps-per-period", "8"],
            "--steps-per-period",
        ),
        (
            "continuation",
            &[lee, "--set", "structure.pitch_freeplay_deg=1"],
            "structure.pitch_freeplay_deg",
        ),
        (
            "continuation",
            &[lee, "--bifurcation", "/nonexistent"],
            "--bifurcation",
        ),
    ];
    refused_naming_the_key(
        dir.path(),
        &cases,
        &["continuation.json", "continuation.csv"],
    );
}

/// The vortex lattice (10 elements, the paper's V = 2.21 at 4 deg): the
/// branch through the cycle by its pitch, supercritical, the cycles stable
/// away from the Hopf point, no first Lyapunov coefficient (the character
/// is read from the small cycles' side); bad input names its option.
#[test]
fn lattice_branch_and_its_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("c");
    let base = [
        "--set",
        "aero.elements=10",
        "--set",
        "flow.reduced_velocity=2.21",
        "--set",
        "flow.preset_angle_deg=4",
    ];
    aeroflutter()
        .arg("continuation")
        .args(base)
        .args(["--speeds", "2.1:2.24", "--step", "0.1", "--quiet", "--out"])
        .arg(&out)
        .assert()
        .success();
    let doc = json(&out.join("continuation.json"));
    assert_eq!(doc["model"], "UVLM");
    assert_eq!(doc["character"], "supercritical");
    let run = &doc["runs"][0];
    assert!(run["hopf"]["lyapunov_coefficient"].is_null());
    let orbits = run["orbits"].as_array().unwrap();
    assert!(orbits.len() >= 4, "{}", orbits.len());
    let at = orbits
        .iter()
        .find(|o| (o["reduced_velocity"].as_f64().unwrap() - 2.21).abs() < 1e-9)
        .expect("the orbit at the case's speed");
    assert!(at["stable"].as_bool().unwrap() && at["stability_certain"].as_bool().unwrap());
    // Within the frozen far wake's estimated effect (2 %) of the cycle
    // that marching the whole free wake settles to at 10 elements
    // (`lco`: 0.40947 rad), and the document says which wake ran.
    let a = at["pitch_amplitude"].as_f64().unwrap();
    assert!((a / 0.40947 - 1.0).abs() < 0.02, "{a}");
    assert_eq!(doc["far_wake"]["rule"], "frozen");
    assert_eq!(doc["far_wake"]["estimated_relative_effect"], 0.02);
    // Its error bar: from the same branch at 5 elements (10 is too few
    // for a quarter), two levels, so the order is assumed and the
    // estimate flagged; it covers the 20-element orbit (0.39019), and the
    // uncertainty adds the far wake's 2 %.
    let levels = at["error_bar"]["levels"].as_array().unwrap();
    assert_eq!(levels.len(), 2);
    assert_eq!(at["amplitude_error_reliable"], false);
    let e = at["amplitude_error_discretisation"].as_f64().unwrap();
    assert!(e > (a - 0.39019).abs(), "{e}");
    let u = at["amplitude_uncertainty"].as_f64().unwrap();
    assert!(u >= e + 0.02 * a - 1e-12, "{u}");
    let mut cases: Vec<(&str, Vec<&str>, &str)> = Vec::new();
    for extra in [
        vec!["--wake-length", "3"],
        vec!["--wake-length", "0"],
        vec!["--free-wake", "0.1"],
        vec!["--free-wake", "40"],
        vec!["--speeds", "2.3:2.5"],
    ] {
        let key = extra[0];
        let mut args = base.to_vec();
        args.extend(extra);
        cases.push(("continuation", args, key));
    }
    let cases: Vec<(&str, &[&str], &str)> = cases
        .iter()
        .map(|(c, a, k)| (*c, a.as_slice(), *k))
        .collect();
    refused_naming_the_key(dir.path(), &cases, &["continuation.json"]);
}
