//! The `aeroflutter` binary as a user meets it: outputs, bad input,
//! divergence.

use assert_cmd::Command;
use std::path::Path;

fn aeroflutter() -> Command {
    Command::cargo_bin("aeroflutter").expect("binary built")
}

fn stderr_of(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn simulate_writes_every_output() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    aeroflutter()
        .args([
            "simulate",
            "--quiet",
            "--set",
            "run.steps=120",
            "--set",
            "output.wake_every=40",
            "--out",
        ])
        .arg(&out)
        .assert()
        .success();
    for f in [
        "history.csv",
        "history.npz",
        "wake.csv",
        "wake.npz",
        "summary.json",
        "case.resolved.toml",
        "history.png",
        "wake.png",
    ] {
        let p = out.join(f);
        assert!(
            p.metadata().map(|m| m.len() > 0).unwrap_or(false),
            "{f} missing or empty"
        );
    }
    let csv = std::fs::read_to_string(out.join("history.csv")).unwrap();
    let mut lines = csv.lines();
    assert!(
        lines
            .next()
            .unwrap()
            .starts_with("step,time,h,alpha,h_dot,alpha_dot,cn,cm,cl,iterations")
    );
    assert_eq!(lines.count(), 121);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["status"], "completed");
    for k in ["h", "alpha", "cl", "cm"] {
        assert!(
            summary["mean"][k].is_number() && summary["amplitude"][k].is_number(),
            "{k}"
        );
    }
    assert!(summary["max_corrector_iterations"].as_u64().unwrap() >= 1);
    assert!(summary["steps_per_second"].as_f64().unwrap() > 0.0);
    // The resolved case runs again as a case file and reproduces the run.
    let out2 = dir.path().join("again");
    aeroflutter()
        .arg("simulate")
        .arg(out.join("case.resolved.toml"))
        .args(["--quiet", "--out"])
        .arg(&out2)
        .assert()
        .success();
    let a = std::fs::read_to_string(out.join("history.csv")).unwrap();
    let b = std::fs::read_to_string(out2.join("history.csv")).unwrap();
    assert_eq!(a, b, "same case, same bits");
}

fn assert_bad_input(args: &[&str], case_text: Option<&str>, expect: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let mut cmd = aeroflutter();
    cmd.arg("simulate");
    if let Some(text) = case_text {
        let p = dir.path().join("case.toml");
        std::fs::write(&p, text).unwrap();
        cmd.arg(p);
    }
    let output = cmd.args(args).arg("--out").arg(&out).output().unwrap();
    let err = stderr_of(&output);
    assert_eq!(
        output.status.code(),
        Some(2),
        "exit code for {args:?}: {err}"
    );
    for e in expect {
        assert!(err.contains(e), "message for {args:?} lacks `{e}`: {err}");
    }
    assert!(!err.contains("panicked"), "{err}");
    assert!(
        !Path::new(&out).exists(),
        "no output may be written on bad input"
    );
}

/// `aero.model`: an unknown model, and a key the Wagner model would
/// ignore (each named), are bad input; the Wagner model runs with the
/// defaults of those keys and writes no wake.
#[test]
fn aero_model_is_checked_and_wagner_runs_without_a_wake() {
    assert_bad_input(
        &["--set", "aero.model=vortex"],
        None,
        &["aero.model", "\"uvlm\"", "\"wagner\""],
    );
    assert_bad_input(
        &[
            "--set",
            "aero.model=wagner",
            "--set",
            "aero.core_radius=0.1",
            "--set",
            "aero.wake_method=fmm",
        ],
        None,
        &["aero.core_radius", "aero.wake_method", "ignores it"],
    );
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    aeroflutter()
        .args(["simulate", "--quiet", "--set", "aero.model=wagner"])
        .arg("--out")
        .arg(&out)
        .assert()
        .success();
    assert!(out.join("history.csv").exists() && !out.join("wake.csv").exists());
    // A wake length for a model without a wake is bad input too.
    let r = aeroflutter()
        .args([
            "lco",
            "--quiet",
            "--set",
            "aero.model=wagner",
            "--wake-length",
            "10",
        ])
        .arg("--out")
        .arg(dir.path().join("lco"))
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    assert!(stderr_of(&r).contains("--wake-length") && !dir.path().join("lco").exists());
    // The paper's study is the vortex lattice's: refused up front.
    let out = dir.path().join("reproduce");
    let r = aeroflutter()
        .args([
            "reproduce",
            "--quick",
            "--quiet",
            "--set",
            "aero.model=wagner",
        ])
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    assert!(stderr_of(&r).contains("aero.model") && !out.exists());
}

#[test]
fn bad_input_is_rejected_with_the_key_and_its_range() {
    assert_bad_input(
        &["--set", "section.mass_ratio=-1"],
        None,
        &["section.mass_ratio", "> 0"],
    );
    assert_bad_input(
        &["--set", "aero.elements=0"],
        None,
        &["aero.elements", "from 2 to 2000"],
    );
    assert_bad_input(
        &["--set", "section.radius_of_gyration=0.2"],
        None,
        &["section.radius_of_gyration", "cg_offset", "singular"],
    );
    assert_bad_input(
        &[],
        Some("[section]\nmass_ratoi = 3\n"),
        &["section.mass_ratoi", "did you mean `section.mass_ratio`"],
    );
    assert_bad_input(
        &["--set", "flow.reduced_velocity=fast"],
        None,
        &["flow.reduced_velocity", "expected a number"],
    );
    assert_bad_input(
        &[],
        Some("[flow\nreduced_velocity = 2\n"),
        &["not valid TOML"],
    );
    assert_bad_input(
        &["--set", "motion.kind=wobble"],
        None,
        &["motion.kind", "harmonic_pitch"],
    );
    // Several problems are reported together.
    assert_bad_input(
        &[
            "--set",
            "aero.time_step=0",
            "--set",
            "aero.shed_fraction=2",
            "--set",
            "flow.preset_angle_deg=95",
        ],
        None,
        &[
            "aero.time_step",
            "aero.shed_fraction",
            "flow.preset_angle_deg",
        ],
    );
}

#[test]
fn a_diverging_run_stops_names_the_step_and_keeps_its_history() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let output = aeroflutter()
        .args([
            "simulate",
            "--quiet",
            "--set",
            "flow.reduced_velocity=3.0",
            "--set",
            "run.max_pitch_deg=3",
            "--set",
            "run.steps=3000",
            "--set",
            "aero.elements=8",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    let err = stderr_of(&output);
    assert_eq!(output.status.code(), Some(1), "{err}");
    assert!(
        err.contains("diverged at step") && err.contains("alpha"),
        "{err}"
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["status"], "diverged");
    let done = summary["steps_completed"].as_u64().unwrap();
    assert!(done > 10 && done < 3000, "{done}");
    let rows = std::fs::read_to_string(out.join("history.csv"))
        .unwrap()
        .lines()
        .count();
    assert_eq!(
        rows as u64,
        done + 2,
        "header, initial row and every completed step"
    );
}

/// Cases the time step cannot resolve are refused before they run (exit
/// 2, the key to change named, nothing written); a marginal one warns.
#[test]
fn under_resolved_cases_are_refused_and_marginal_ones_warned() {
    for (set, key) in [
        ("flow.reduced_velocity=1e-9", "aero.time_step"),
        ("aero.time_step=1e6", "aero.time_step"),
        ("section.mass_ratio=1e-12", "section.mass_ratio"),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out_dir = dir.path().join("out");
        let out = Command::cargo_bin("aeroflutter")
            .unwrap()
            .args(["simulate", "--set", set, "--out"])
            .arg(&out_dir)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{set}: {err}");
        assert!(err.contains(key), "{set}: {err}");
        assert!(!out_dir.exists(), "{set}: output written");
    }
    let dir = tempfile::tempdir().unwrap();
    let out = Command::cargo_bin("aeroflutter")
        .unwrap()
        .args([
            "simulate",
            "--set",
            "flow.reduced_velocity=0.4",
            "--set",
            "run.steps=50",
            "--out",
        ])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success());
    assert!(
        String::from_utf8_lossy(&out.stderr)
            .contains("warning: the faster structural period spans only")
    );
}

/// A prescribed harmonic pitch is measured over whole periods (its mean
/// once read 5.9e-2 rad for a zero-mean sine over a part period) and
/// described by its loads, not as a "response" that is steady.
#[test]
fn a_prescribed_motion_is_measured_over_whole_periods() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::cargo_bin("aeroflutter")
        .unwrap()
        .args(["simulate", "--set", "motion.kind=harmonic_pitch"])
        .args([
            "--set",
            "motion.pitch_amplitude_deg=5",
            "--set",
            "run.steps=1000",
        ])
        .args(["--set", "aero.elements=10", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success());
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(!stdout.contains("the response"), "{stdout}");
    assert!(
        stdout.contains("prescribed motion (harmonic pitch 5 deg at k = 0.2)"),
        "{stdout}"
    );
    assert!(stdout.contains("whole period"), "{stdout}");
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap())
            .unwrap();
    let (mean, amplitude) = (
        doc["mean"]["alpha"].as_f64().unwrap(),
        doc["amplitude"]["alpha"].as_f64().unwrap(),
    );
    assert!((amplitude - 5f64.to_radians()).abs() < 1e-4, "{amplitude}");
    assert!(
        mean.abs() < 1e-3 * amplitude,
        "mean {mean} of amplitude {amplitude}"
    );
    // The window is a whole number of periods (pi Nel / k = 157.08 steps).
    let w = &doc["statistics_window"];
    let span = (w["to_step"].as_f64().unwrap() - w["from_step"].as_f64().unwrap()) + 1.0;
    let periods = span / (std::f64::consts::PI * 10.0 / 0.2);
    assert!(
        (periods - periods.round()).abs() < 0.01 && periods.round() >= 1.0,
        "{periods}"
    );
}
