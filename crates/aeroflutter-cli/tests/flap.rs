//! A section with a trailing-edge flap from the command line: its history
//! columns, the hinge moved onto an element boundary, and bad input.

mod common;
use common::{aeroflutter, refused_naming_the_key};

const FLAP: [&str; 8] = [
    "--set",
    "flap.hinge=0.5",
    "--set",
    "flap.radius_of_gyration=0.1",
    "--set",
    "flap.frequency_ratio=1.5",
    "--set",
    "flap.initial_deg=2",
];

/// A flapped run writes `beta`, `beta_dot` and `ch` after the two-degree
/// columns, starts from the initial deflection and lets the flap respond
/// (it moves, and its hinge moment is not zero); the hinge moved onto a
/// boundary is said, and written back in `case.resolved.toml`.
#[test]
fn a_flapped_run_writes_the_flap_columns() {
    let dir = tempfile::tempdir().unwrap();
    let out = aeroflutter()
        .args([
            "simulate",
            "--set",
            "run.steps=400",
            "--set",
            "flap.hinge=0.55",
        ])
        .args(&FLAP[2..])
        .arg("--out")
        .arg(dir.path())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(
        stderr.contains("flap.hinge = 0.55 moved to 0.6"),
        "{stderr}"
    );
    let resolved = std::fs::read_to_string(dir.path().join("case.resolved.toml")).unwrap();
    assert!(resolved.contains("hinge = 0.6"), "{resolved}");
    let text = std::fs::read_to_string(dir.path().join("history.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[..3], ["step", "time", "h"]);
    assert_eq!(header[header.len() - 3..], ["beta", "beta_dot", "ch"]);
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let beta = header.len() - 3;
    assert!((rows[0][beta] - 2f64.to_radians()).abs() < 1e-12);
    assert!(rows.iter().all(|r| r.iter().all(|v| v.is_finite())));
    assert!(rows.iter().any(|r| (r[beta] - rows[0][beta]).abs() > 1e-3));
    assert!(rows[1..].iter().all(|r| r[beta + 2] != 0.0));
    // Without a flap the history keeps its 19 columns.
    let plain = tempfile::tempdir().unwrap();
    let out = aeroflutter()
        .args(["simulate", "--quiet", "--set", "run.steps=5", "--out"])
        .arg(plain.path())
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = std::fs::read_to_string(plain.path().join("history.csv")).unwrap();
    assert_eq!(text.lines().next().unwrap().split(',').count(), 19);
}

/// Bad flap input exits 2 naming the key, and writes nothing.
#[test]
fn bad_flap_input_is_refused_naming_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        let mut v = FLAP.to_vec();
        v.extend_from_slice(extra);
        v
    };
    let outside = with(&["--set", "flap.hinge=1.2"]);
    let short = with(&["--set", "flap.hinge=0.85"]);
    let negative = with(&["--set", "flap.radius_of_gyration=-0.1"]);
    let stiffness = with(&["--set", "flap.frequency_ratio=-1"]);
    let shedding = with(&["--set", "aero.leading_edge=lesp"]);
    refused_naming_the_key(
        dir.path(),
        &[
            ("simulate", &outside, "flap.hinge"),
            ("simulate", &short, "flap.hinge"),
            ("simulate", &["--set", "flap.cubic=2"], "flap.cubic"),
            ("simulate", &negative, "flap.radius_of_gyration"),
            ("simulate", &stiffness, "flap.frequency_ratio"),
            ("simulate", &shedding, "flap.hinge"),
            ("flutter", &FLAP, "flap.hinge"),
        ],
        &["history.csv", "case.resolved.toml"],
    );
}
