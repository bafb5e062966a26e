//! Gusts as a user meets them: `simulate` with a gust (its column, its
//! summary, the turbulence field), `response` (its outputs against
//! Sears's function), and bad input naming its key.

mod common;

use common::{aeroflutter, json, refused_naming_the_key};

/// A 1-cosine gust on the free section: `gust_w` in the history, the
/// gust's peak and RMS in `summary.json`; von Karman turbulence writes
/// `gust.csv`.
#[test]
fn simulate_with_a_gust() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("g");
    aeroflutter()
        .args([
            "simulate",
            "--quiet",
            "--set",
            "gust.kind=one_minus_cosine",
            "--set",
            "gust.length_chords=5",
            "--set",
            "gust.arrival_s=10",
            "--set",
            "flow.reduced_velocity=1.6",
            "--set",
            "run.steps=1500",
            "--out",
        ])
        .arg(&out)
        .assert()
        .success();
    let csv = std::fs::read_to_string(out.join("history.csv")).unwrap();
    assert!(csv.lines().next().unwrap().ends_with(",gust_w"));
    let g = &json(&out.join("summary.json"))["gust"];
    assert_eq!(g["gust_peak"].as_f64(), Some(0.01));
    assert_eq!(g["from_step"].as_u64(), Some(100));
    assert!(g["peak"]["cl"].as_f64().unwrap() > 0.0);
    let out = dir.path().join("t");
    aeroflutter()
        .args([
            "simulate",
            "--quiet",
            "--set",
            "gust.kind=von_karman",
            "--set",
            "flow.reduced_velocity=1.6",
            "--set",
            "run.steps=200",
            "--out",
        ])
        .arg(&out)
        .assert()
        .success();
    let field = std::fs::read_to_string(out.join("gust.csv")).unwrap();
    assert!(field.starts_with("xi_over_c,s,w"));
    assert!(field.lines().count() > 400);
}

/// `response` of the fixed plate to a gust: its files, and the lift
/// against Sears's function at 20 elements with second-order loads (within
/// 1 % for k <= 1).
#[test]
fn response_writes_the_transfer_functions() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    aeroflutter()
        .args([
            "response",
            "--quiet",
            "--frequencies",
            "0.1,0.5,1",
            "--set",
            "motion.kind=fixed",
            "--set",
            "aero.load_scheme=second_order",
            "--out",
        ])
        .arg(&out)
        .assert()
        .success();
    for f in ["response.json", "response.csv", "response.png"] {
        assert!(out.join(f).metadata().is_ok_and(|m| m.len() > 0), "{f}");
    }
    let doc = json(&out.join("response.json"));
    assert_eq!(doc["held"], true);
    for p in doc["points"].as_array().unwrap() {
        let (cl, exact) = (&p["cl"], &p["cl_exact"]);
        let ratio = cl["magnitude"].as_f64().unwrap() / exact["magnitude"].as_f64().unwrap();
        let dphase = cl["phase_deg"].as_f64().unwrap() - exact["phase_deg"].as_f64().unwrap();
        assert!((ratio - 1.0).abs() < 0.01 && dphase.abs() < 1.0, "{p}");
    }
}

/// Bad gust and response input: exit 2 naming the key or the option,
/// nothing written.
#[test]
fn bad_gust_input_names_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&str, &[&str], &str); 7] = [
        ("simulate", &["--set", "gust.kind=gale"], "gust.kind"),
        (
            "simulate",
            &[
                "--set",
                "gust.kind=one_minus_cosine",
                "--set",
                "gust.length_chords=-1",
            ],
            "gust.length_chords",
        ),
        (
            "simulate",
            &[
                "--set",
                "gust.kind=von_karman",
                "--set",
                "gust.scale_chords=0",
            ],
            "gust.scale_chords",
        ),
        (
            "simulate",
            &[
                "--set",
                "gust.kind=sinusoidal",
                "--set",
                "gust.reduced_frequency=0",
            ],
            "gust.reduced_frequency",
        ),
        ("response", &["--set", "aero.model=wagner"], "aero.model"),
        ("response", &["--input", "heave"], "--input"),
        ("response", &["--frequencies=0,2"], "--frequencies"),
    ];
    refused_naming_the_key(dir.path(), &cases, &["summary.json", "response.json"]);
}

/// A downward gust: its peaks carry their signs (the lift down, `peak.cl
/// < 0`; they were magnitudes), and the summary prints them.
#[test]
fn gust_peaks_carry_their_sign_and_are_printed() {
    let dir = tempfile::tempdir().unwrap();
    let out = aeroflutter()
        .args(["simulate", "--set", "gust.kind=one_minus_cosine"])
        .args([
            "--set",
            "gust.amplitude=-0.01",
            "--set",
            "gust.length_chords=5",
        ])
        .args([
            "--set",
            "gust.arrival_s=10",
            "--set",
            "flow.reduced_velocity=1.6",
        ])
        .args([
            "--set",
            "run.steps=600",
            "--set",
            "initial.pitch_deg=0",
            "--out",
        ])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success());
    let g = &json(&dir.path().join("summary.json"))["gust"];
    let cl = g["peak"]["cl"].as_f64().unwrap();
    assert!(cl < -0.01, "{g}");
    assert!(g["peak_increment"]["cl"].as_f64().unwrap() < 0.0, "{g}");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let line = stdout
        .lines()
        .find(|l| l.contains("gust (from step"))
        .expect("a gust line");
    assert!(line.contains(&format!("peak c_l {cl:+.4}")), "{line}");
}
