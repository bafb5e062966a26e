//! `aeroflutter harvest` and the `[harvester]` keys as a user meets them:
//! the outputs, the cut-in speed against the load, the power map, and bad
//! input naming its key.

mod common;

use common::{aeroflutter, json, refused_naming_the_key};

/// Lee's section with a hardening pitch spring and a plunge harvester,
/// in the Wagner model.
const LEE: [&str; 16] = [
    "--set",
    "aero.model=wagner",
    "--set",
    "section.mass_ratio=100",
    "--set",
    "section.frequency_ratio=0.2",
    "--set",
    "section.elastic_axis=-0.5",
    "--set",
    "section.cg_offset=0.25",
    "--set",
    "structure.pitch_cubic=3",
    "--set",
    "harvester.dof=plunge",
    "--set",
    "harvester.coupling=0.05",
];

/// Every output is written; the cut-in speeds bracket the section's own
/// flutter speed closely (a small coupling moves it by under 1 %); below
/// cut-in the response decays and harvests nothing, above it every load
/// harvests, and the optimum is one of the loads run.
#[test]
fn harvest_writes_the_cut_in_and_the_power_map() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("h");
    aeroflutter()
        .arg("harvest")
        .args(LEE)
        .args([
            "--loads",
            "0.1,0.3,1",
            "--speeds",
            "6.0,7.5",
            "--quiet",
            "--out",
        ])
        .arg(&out)
        .assert()
        .success();
    for f in [
        "harvest.json",
        "harvest.csv",
        "cut_in.csv",
        "power_map.png",
        "cut_in.png",
    ] {
        assert!(out.join(f).metadata().is_ok_and(|m| m.len() > 0), "{f}");
    }
    let doc = json(&out.join("harvest.json"));
    let v0 = doc["uncoupled_flutter_speed"].as_f64().unwrap();
    let cut_in = doc["cut_in"].as_array().unwrap();
    assert_eq!(cut_in.len(), 3);
    for c in cut_in {
        let v = c["cut_in_speed"].as_f64().unwrap();
        assert!(
            (v / v0 - 1.0).abs() < 0.01 && v > 6.0 && v < 7.5,
            "{v} {v0}"
        );
    }
    let power = doc["power"].as_array().unwrap();
    assert_eq!(power.len(), 6);
    for p in power {
        let (v, w) = (
            p["reduced_velocity"].as_f64().unwrap(),
            p["mean_power"].as_f64().unwrap(),
        );
        if v < 6.1 {
            assert!(p["at_rest"].as_bool().unwrap() && w < 1e-9, "{p}");
        } else {
            assert!(p["settled"].as_bool().unwrap() && w > 1e-4, "{p}");
            // The Wagner model's cycle is converged in its time step: the
            // error bar is tiny (the companions' settling noise).
            let e = p["amplitude_error_discretisation"].as_f64().unwrap();
            assert!(e < 1e-5, "{p}");
        }
    }
    let best = &doc["optimum"][1];
    assert_eq!(best["reduced_velocity"].as_f64(), Some(7.5));
    assert!([0.1, 0.3, 1.0].contains(&best["load"].as_f64().unwrap()));
    let csv = std::fs::read_to_string(out.join("harvest.csv")).unwrap();
    assert!(csv.starts_with("reduced_velocity,load,mean_power,mean_power_w,voltage_amplitude"));
    assert_eq!(csv.lines().count(), 7);
}

/// The harvester's keys out of range, an unknown degree of freedom, a
/// partial set of the physical keys, `harvest` without a harvester and a
/// negative load on its command line: exit 2 naming the key, nothing
/// written.
#[test]
fn bad_harvester_input_names_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&str, &[&str], &str); 6] = [
        (
            "simulate",
            &["--set", "harvester.coupling=-0.1"],
            "harvester.coupling",
        ),
        (
            "simulate",
            &["--set", "harvester.load=-1"],
            "harvester.load",
        ),
        (
            "stability",
            &["--set", "harvester.dof=heave"],
            "harvester.dof",
        ),
        (
            "simulate",
            &["--set", "harvester.semichord_m=0.1"],
            "harvester.capacitance_f",
        ),
        ("harvest", &[], "harvester.dof"),
        (
            "harvest",
            &["--set", "harvester.dof=pitch", "--loads", "0.1,-2"],
            "--loads",
        ),
    ];
    refused_naming_the_key(dir.path(), &cases, &["summary.json", "harvest.json"]);
}

/// `simulate` with a harvester writes `voltage` and `power` in its history
/// and the harvest in `summary.json`, with SI values when the physical
/// keys are given: the watts are the nondimensional power times `K b^2
/// w_alpha`.
#[test]
fn simulate_reports_the_harvest() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    aeroflutter()
        .arg("simulate")
        .args(LEE)
        .args([
            "--set",
            "flow.reduced_velocity=7.5",
            "--set",
            "run.steps=20000",
            "--set",
            "harvester.capacitance_f=1e-7",
            "--set",
            "harvester.stiffness_si=2000",
            "--set",
            "harvester.semichord_m=0.1",
            "--set",
            "harvester.pitch_frequency_rad_s=30",
            "--quiet",
            "--out",
        ])
        .arg(&out)
        .assert()
        .success();
    let header = std::fs::read_to_string(out.join("history.csv")).unwrap();
    assert!(header.lines().next().unwrap().contains(",voltage,power"));
    let h = &json(&out.join("summary.json"))["harvester"];
    let (p, w) = (
        h["mean_power"].as_f64().unwrap(),
        h["mean_power_w"].as_f64().unwrap(),
    );
    assert!(p > 0.0);
    assert!((w / (p * 2000.0 * 0.01 * 30.0) - 1.0).abs() < 1e-12);
    let r = h["resistance_ohm"].as_f64().unwrap();
    assert!((r * 1.0 * 1e-7 * 30.0 - 1.0).abs() < 1e-12, "{r}");
}
