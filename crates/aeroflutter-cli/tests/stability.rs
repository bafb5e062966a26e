//! `aeroflutter stability` and `flutter --method` as a user meets them:
//! outputs and their keys, the eigen and time-domain flutter speeds side by
//! side, the warning for an unconverged section, and bad input.

mod common;

use assert_cmd::Command;
use common::HEAVY_SECTION;

fn aeroflutter() -> Command {
    Command::cargo_bin("aeroflutter").expect("binary built")
}

fn read_json(path: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn stability_writes_branches_flutter_mode_and_error_bars() {
    let dir = tempfile::tempdir().unwrap();
    aeroflutter()
        .args(["stability", "--quiet", "--preset-angles", "0,6", "--out"])
        .arg(dir.path())
        .assert()
        .success();
    for f in [
        "stability.json",
        "stability.csv",
        "root_locus.png",
        "stability_damping.png",
    ] {
        assert!(dir.path().join(f).exists(), "{f}");
    }
    let doc = read_json(&dir.path().join("stability.json"));
    let results = doc["results"].as_array().unwrap();
    assert_eq!(results.len(), 2);
    let r0 = &results[0];
    let vf = r0["flutter_speed"].as_f64().unwrap();
    // The paper's section: inside the paper's 2.08-2.10, 0.3 % below Theodorsen.
    assert!((2.08..2.10).contains(&vf), "{vf}");
    for key in [
        "flutter_frequency",
        "extrapolated_flutter_speed",
        "estimated_error",
        "observed_order",
    ] {
        assert!(r0[key].is_number(), "{key}");
    }
    assert_eq!(r0["converged"], true);
    assert!(r0["mode"]["plunge_over_pitch"].is_number());
    let branches = r0["branches"].as_array().unwrap();
    assert_eq!(branches.len(), 2 * 41);
    for key in ["reduced_velocity", "damping", "frequency", "branch"] {
        assert!(branches[0][key].is_number(), "{key}");
    }
    assert_eq!(branches[0]["eigenvalue"].as_array().unwrap().len(), 2);
    // Flutter speed grows with the preset angle.
    assert!(results[1]["flutter_speed"].as_f64().unwrap() > vf);
    let csv = std::fs::read_to_string(dir.path().join("stability.csv")).unwrap();
    assert!(csv.starts_with("preset_angle_deg,branch,reduced_velocity,damping,frequency"));
    assert_eq!(csv.lines().count(), 1 + 2 * 2 * 41);
}

#[test]
fn flutter_both_methods_agree_and_carry_error_bars() {
    let dir = tempfile::tempdir().unwrap();
    aeroflutter()
        .args([
            "flutter",
            "--quiet",
            "--method",
            "both",
            "--set",
            "aero.elements=10",
        ])
        .args(["--set", "flutter.tolerance=1e-4", "--out"])
        .arg(dir.path())
        .assert()
        .success();
    let doc = read_json(&dir.path().join("flutter.json"));
    let results = doc["results"].as_array().unwrap();
    let methods: Vec<&str> = results
        .iter()
        .map(|r| r["method"].as_str().unwrap())
        .collect();
    assert_eq!(methods, ["time", "eigen"]);
    for r in results {
        assert!(r["estimated_error"].is_number() && r["converged"].is_boolean());
    }
    let c = &doc["comparison"][0];
    let rel = c["relative_difference"].as_f64().unwrap();
    eprintln!("time - eigen at 10 elements: {rel:.2e}");
    assert!(rel.abs() < 5e-4, "{rel}");
    // The search started from the eigen prediction: few runs.
    assert!(results[0]["evaluations"].as_u64().unwrap() <= 6);
}

#[test]
fn an_unconverged_section_is_flagged_with_the_elements_needed() {
    let dir = tempfile::tempdir().unwrap();
    let out = aeroflutter()
        .args([
            "flutter",
            "--method",
            "eigen",
            "--set",
            "section.frequency_ratio=1.2",
            "--out",
        ])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("warning") && err.contains("aero.elements="),
        "{err}"
    );
    let doc = read_json(&dir.path().join("flutter.json"));
    assert_eq!(doc["results"][0]["converged"], false);
    let e = doc["results"][0]["estimated_error"].as_f64().unwrap();
    assert!(e > 0.1, "{e}");
}

#[test]
fn bad_input_exits_2_and_writes_nothing() {
    for args in [
        vec!["--speeds", "0:2:0.1"],
        vec!["--speeds", "2.0"],
        vec!["--speeds", "2:1:0.1"],
        vec!["--set", "linear.wake_length=0"],
        vec!["--set", "flutter.error_tolerance=-1"],
        vec!["--speeds", "1:3:0.5", "--set", "section.elastic_axis=0.5"],
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out_dir = dir.path().join("out");
        let out = aeroflutter()
            .arg("stability")
            .args(&args)
            .arg("--out")
            .arg(&out_dir)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(!out_dir.exists(), "{args:?} wrote output");
    }
}

#[test]
fn a_too_short_linear_wake_is_flagged() {
    let dir = tempfile::tempdir().unwrap();
    let out = aeroflutter()
        .args([
            "stability",
            "--set",
            "linear.wake_length=0.5",
            "--set",
            "linear.wake_wavelengths=0",
            "--set",
            "linear.far_wake=false",
        ])
        .arg("--out")
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("explicit wake of 0.5 chords at flutter (linear.wake_length = 0.5, linear.wake_wavelengths = 0) is too short"),
        "{err}"
    );
    let doc = read_json(&dir.path().join("stability.json"));
    assert!(
        doc["results"][0]["notes"][0]
            .as_str()
            .unwrap()
            .contains("too short")
    );
}

/// Sections away from the paper's: no plunge stiffness (the pitch branch
/// alone), and a section that diverges statically before it flutters
/// (reported as such, not as an error).
#[test]
fn unusual_sections_are_reported_plainly() {
    let dir = tempfile::tempdir().unwrap();
    aeroflutter()
        .args([
            "stability",
            "--quiet",
            "--set",
            "section.frequency_ratio=0",
            "--out",
        ])
        .arg(dir.path())
        .assert()
        .success();
    let doc = read_json(&dir.path().join("stability.json"));
    assert!(doc["results"][0]["flutter_speed"].as_f64().unwrap() > 1.0);
    let dir = tempfile::tempdir().unwrap();
    let out = aeroflutter()
        .args(["stability", "--set", "section.cg_offset=0", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("static divergence speed V_D = 5.0000"));
    let doc = read_json(&dir.path().join("stability.json"));
    assert!(doc["results"][0]["flutter_speed"].is_null());
}

/// Where the refinement levels find crossings that move with the
/// resolution (w_h / w_alpha = 1.5 at 6 degrees: a nearly neutral branch),
/// the tool says that no error estimate can be made instead of printing
/// one, and the result is not `converged`.
#[test]
fn disagreeing_levels_give_no_error_estimate() {
    let tmp = tempfile::tempdir().unwrap();
    let out = assert_cmd::Command::cargo_bin("aeroflutter")
        .unwrap()
        .args([
            "flutter",
            "--method",
            "eigen",
            "--preset-angles",
            "6",
            "--set",
            "section.frequency_ratio=1.5",
            "--quiet",
            "--out",
        ])
        .arg(tmp.path())
        .output()
        .unwrap();
    assert!(out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no error estimate can be made"), "{err}");
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(tmp.path().join("flutter.json")).unwrap())
            .unwrap();
    assert_eq!(doc["results"][0]["converged"], false);
}

/// At 15 deg the paper's section flutters and restabilises a little above
/// (a bubble of damping below zero): `stability` lists both crossings in
/// `unstable_intervals`, the time-domain damping agrees on the sign inside
/// and outside it, and `flutter` warns that the section restabilises.
#[test]
fn restabilisation_is_an_interval_with_both_ends() {
    let dir = tempfile::tempdir().unwrap();
    let run = |args: &[&str]| {
        let out = aeroflutter()
            .args(args)
            .arg("--out")
            .arg(dir.path())
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8_lossy(&out.stderr).to_string()
    };
    run(&[
        "stability",
        "--preset-angles",
        "15",
        "--speeds",
        "2.8:3.6:0.1",
        "--quiet",
    ]);
    let doc = read_json(&dir.path().join("stability.json"));
    let row = &doc["results"][0];
    let intervals = row["unstable_intervals"].as_array().unwrap();
    assert_eq!(intervals.len(), 1, "{intervals:?}");
    let (on, off) = (
        intervals[0]["onset_speed"].as_f64().unwrap(),
        intervals[0]["restabilisation_speed"].as_f64().unwrap(),
    );
    assert!(
        (3.0..3.1).contains(&on) && (3.2..3.35).contains(&off),
        "{on} {off}"
    );
    // No extrapolation at either end: the second-order scheme is not in its
    // asymptotic range at 15 deg (below).
    assert!(intervals[0]["restabilisation_extrapolated_speed"].is_null());
    assert!(intervals[0]["onset_extrapolated_speed"].is_null());
    assert!(row["divergence_speed"].as_f64().unwrap() > 3.6);
    // The reference scheme is not in its asymptotic range at 15 deg.
    assert_eq!(row["error_estimate_reliable"], false);
    // The time domain: growing inside the interval, damped above it.
    run(&[
        "damping",
        "--preset-angles",
        "15",
        "--speeds",
        "3.15,3.45",
        "--quiet",
    ]);
    let damping = read_json(&dir.path().join("damping.json"));
    let zeta: Vec<f64> = damping["results"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["damping"].as_f64().unwrap())
        .collect();
    assert!(zeta[0] < 0.0 && zeta[1] > 0.0, "{zeta:?}");
    let err = run(&[
        "flutter",
        "--method",
        "eigen",
        "--preset-angles",
        "15",
        "--quiet",
    ]);
    assert!(
        err.contains("restabilises within the search range"),
        "{err}"
    );
    let flutter = read_json(&dir.path().join("flutter.json"));
    let r = flutter["results"][0]["restabilisation_speed"]
        .as_f64()
        .unwrap();
    assert!((r - off).abs() < 1e-6, "{r} vs {off}");
}

/// Pitch freeplay: the eigen analyses are of the stiff section and say so,
/// with the describing function's onset of limit cycles in the JSON.
#[test]
fn freeplay_is_analysed_as_the_stiff_section_and_said() {
    let dir = tempfile::tempdir().unwrap();
    let out = aeroflutter()
        .args([
            "flutter",
            "--method",
            "eigen",
            "--set",
            "structure.pitch_freeplay_deg=1",
            "--quiet",
            "--out",
        ])
        .arg(dir.path())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(err.contains("has no single linear flutter speed"), "{err}");
    assert!(err.contains("inside the freeplay"), "{err}");
    let doc = read_json(&dir.path().join("flutter.json"));
    let f = &doc["freeplay"];
    let stiff = f["stiff_flutter_speed"].as_f64().unwrap();
    assert!((stiff - doc["results"][0]["flutter_speed"].as_f64().unwrap()).abs() < 1e-9);
    let onset = f["describing_function_onset_speed"].as_f64().unwrap();
    assert!(onset < 0.5 * stiff, "{onset} {stiff}");
    assert_eq!(f["equilibrium_in_freeplay"], true);
    // The time-domain search is of the stiff section too, and says so.
    let time = tempfile::tempdir().unwrap();
    let out = aeroflutter()
        .args([
            "flutter",
            "--set",
            "structure.pitch_freeplay_deg=1",
            "--quiet",
            "--out",
        ])
        .arg(time.path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc = read_json(&time.path().join("flutter.json"));
    let v = doc["results"][0]["flutter_speed"].as_f64().unwrap();
    assert!((v / stiff - 1.0).abs() < 1e-4, "{v} vs {stiff}");
    assert!(
        doc["freeplay"]["time_domain_meaning"]
            .as_str()
            .unwrap()
            .contains("without the dead zone")
    );
}

/// The attached-flow envelope: at 12 deg the static equilibrium at flutter
/// stands at 15.6 deg, where the flat plate's LESP (sin 15.6 deg = 0.269)
/// exceeds the critical 0.19: the result says so; at 0 deg it holds. A
/// critical value that is not positive is bad input naming the key.
#[test]
fn the_leading_edge_suction_envelope_is_flagged() {
    let dir = tempfile::tempdir().unwrap();
    let out = aeroflutter()
        .args(["stability", "--preset-angles", "0,12", "--quiet", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(
        err.contains("the leading edge would separate here: LESP 0.269"),
        "{err}"
    );
    let doc = read_json(&dir.path().join("stability.json"));
    let rows = doc["results"].as_array().unwrap();
    assert_eq!(rows[0]["attached_flow_valid"], true);
    assert_eq!(rows[1]["attached_flow_valid"], false);
    let incidence = rows[1]["equilibrium_angle_deg"]
        .as_f64()
        .unwrap()
        .to_radians();
    let lesp = rows[1]["equilibrium_lesp"].as_f64().unwrap();
    assert!((lesp - incidence.sin()).abs() < 1e-12, "{lesp}");
    for bad in ["0", "-0.1"] {
        let out = aeroflutter()
            .args([
                "simulate",
                "--set",
                &format!("aero.lesp_critical={bad}"),
                "--out",
            ])
            .arg(dir.path().join("bad"))
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2));
        assert!(String::from_utf8_lossy(&out.stderr).contains("aero.lesp_critical"));
    }
}

/// `aero.leading_edge`: an unknown value, and "lesp" with the Wagner model
/// (which has no vortex wake to shed into), exit 2 naming the key; a
/// shedding run writes the leading-edge vortices to `wake.csv` and counts
/// its shedding steps in `summary.json`, without the attached-flow
/// warning.
#[test]
fn leading_edge_key() {
    let dir = tempfile::tempdir().unwrap();
    for sets in [
        vec!["aero.leading_edge=separated"],
        vec!["aero.leading_edge=lesp", "aero.model=wagner"],
    ] {
        let mut cmd = aeroflutter();
        cmd.arg("simulate");
        for s in sets {
            cmd.args(["--set", s]);
        }
        let out = cmd
            .arg("--out")
            .arg(dir.path().join("bad"))
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2));
        assert!(String::from_utf8_lossy(&out.stderr).contains("aero.leading_edge"));
        assert!(!dir.path().join("bad").join("summary.json").exists());
    }
    let run = dir.path().join("lesp");
    let out = aeroflutter()
        .args([
            "simulate",
            "--set",
            "motion.kind=fixed",
            "--set",
            "flow.preset_angle_deg=20",
            "--set",
            "aero.elements=10",
            "--set",
            "aero.core_radius=0.5",
            "--set",
            "aero.leading_edge=lesp",
            // (Free, so that every shed vortex is still there to count:
            // shedding's merge starts 5 chords behind the edge.)
            "--set",
            "aero.far_wake=free",
            "--set",
            "run.steps=100",
            "--set",
            "output.wake_every=50",
            "--quiet",
            "--out",
        ])
        .arg(&run)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(!err.contains("would separate"), "{err}");
    let doc = read_json(&run.join("summary.json"));
    assert_eq!(doc["leading_edge"], "lesp");
    assert_eq!(doc["attached_flow_valid"], false);
    let shed = doc["leading_edge_shedding_steps"].as_u64().unwrap();
    assert!(shed > 90, "{shed}");
    let wake = std::fs::read_to_string(run.join("wake.csv")).unwrap();
    assert!(wake.lines().next().unwrap().ends_with(",origin"));
    let le = wake.lines().filter(|l| l.ends_with(",le")).count();
    assert_eq!(le as u64, shed);
    // The snapshots flag them too.
    let npz = std::fs::read(run.join("wake.npz")).unwrap();
    assert!(npz.windows(16).any(|w| w == b"leading_edge.npy"));
}

/// Levels that agree far below the tolerance are an estimate: on the
/// paper's section every preset angle from 0 to 12 deg gets one (at 10
/// and 12 deg the second-order levels show no order, 1.0 and 0.5 clamped,
/// and the tool once refused, advising a refinement that refused again),
/// and so does a heavier section at 6 deg; flutter.csv and flutter.png
/// then carry them, and no estimate leaves elements_needed null.
#[test]
fn converged_levels_give_an_estimate_at_every_preset_angle() {
    let cases: [(&[&str], &str); 2] = [(&[], "0,2,4,6,8,10,12"), (&HEAVY_SECTION, "6")];
    for (sets, angles) in cases {
        let dir = tempfile::tempdir().unwrap();
        let mut c = aeroflutter();
        c.args(["flutter", "--method", "eigen", "--preset-angles", angles]);
        for s in sets {
            c.args(["--set", s]);
        }
        let out = c.arg("--out").arg(dir.path()).output().unwrap();
        assert!(out.status.success());
        let (stdout, stderr) = (
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr),
        );
        assert!(!stderr.contains("no error estimate"), "{stderr}");
        assert!(!stdout.contains("no reliable error estimate"), "{stdout}");
        let doc = read_json(&dir.path().join("flutter.json"));
        let csv = std::fs::read_to_string(dir.path().join("flutter.csv")).unwrap();
        let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
        let jx = header
            .iter()
            .position(|h| *h == "extrapolated_flutter_speed")
            .unwrap();
        for (k, r) in doc["results"].as_array().unwrap().iter().enumerate() {
            assert_eq!(r["error_estimate_reliable"], true, "{r}");
            let e = r["estimated_error"].as_f64().unwrap();
            assert!(e < 0.005, "{e}");
            assert_eq!(r["converged"], true);
            assert_eq!(r["elements_needed"], 20);
            let kind = r["error_estimate_kind"].as_str().unwrap();
            assert!(["extrapolation", "levels_agree"].contains(&kind), "{kind}");
            let line: Vec<&str> = csv.lines().nth(k + 1).unwrap().split(',').collect();
            let x: f64 = line[jx].parse().unwrap();
            assert_eq!(x, r["extrapolated_flutter_speed"].as_f64().unwrap());
            // The second-order levels lie within the estimate (to 5 % of it).
            let v = r["flutter_speed"].as_f64().unwrap();
            for l in r["reference_levels"].as_array().unwrap() {
                let lv = l["flutter_speed"].as_f64().unwrap();
                assert!(((lv - v) / v).abs() <= e * 1.05, "{lv} {v} {e}");
            }
        }
        if angles.contains("10") {
            let r10 = &doc["results"][5];
            assert_eq!(r10["error_estimate_kind"], "levels_agree", "{r10}");
            assert!(stdout.contains("converged within"), "{stdout}");
        }
    }
    // Where the levels disagree: no estimate, and no element count.
    let dir = tempfile::tempdir().unwrap();
    aeroflutter()
        .args([
            "flutter",
            "--quiet",
            "--method",
            "eigen",
            "--preset-angles",
            "6",
        ])
        .args(["--set", "section.frequency_ratio=1.5", "--out"])
        .arg(dir.path())
        .assert()
        .success();
    let doc = read_json(&dir.path().join("flutter.json"));
    let r = &doc["results"][0];
    assert_eq!(r["error_estimate_kind"], "none", "{r}");
    assert!(
        r["elements_needed"].is_null() && r["estimated_error"].is_null(),
        "{r}"
    );
}

/// `stability` with no `--speeds` on a light section whose 1.5 V_F lies
/// past its static divergence: the default range stops short of it and
/// says so (it once failed on its own default speeds).
#[test]
fn the_default_speeds_stop_short_of_divergence() {
    let dir = tempfile::tempdir().unwrap();
    let out = aeroflutter()
        .args(["stability", "--set", "section.mass_ratio=5"])
        .args([
            "--set",
            "section.radius_of_gyration=0.45",
            "--set",
            "section.elastic_axis=-0.3",
        ])
        .args([
            "--set",
            "section.cg_offset=0.15",
            "--set",
            "section.frequency_ratio=0.35",
        ])
        .arg("--out")
        .arg(dir.path())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(err.contains("the default speeds stop at"), "{err}");
    let doc = read_json(&dir.path().join("stability.json"));
    let r = &doc["results"][0];
    let vd = r["divergence_speed"].as_f64().unwrap();
    let top = r["branches"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b["reduced_velocity"].as_f64().unwrap())
        .fold(0.0, f64::max);
    assert!(top < vd && top > 0.95 * vd, "{top} {vd}");
    assert!(r["flutter_speed"].as_f64().unwrap() < vd);
}

/// With freeplay the eigen result line is the stiff section's and says
/// so on the line itself, with the speed from which cycles exist.
#[test]
fn the_freeplay_caveat_is_on_the_result_line() {
    let dir = tempfile::tempdir().unwrap();
    let out = aeroflutter()
        .args([
            "flutter",
            "--method",
            "eigen",
            "--set",
            "structure.pitch_freeplay_deg=1",
        ])
        .arg("--out")
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success());
    let stdout = String::from_utf8_lossy(&out.stdout);
    let line = stdout.lines().find(|l| l.contains("eigen:")).unwrap();
    assert!(
        line.contains("without the dead zone") && line.contains("limit cycles exist from V = 0.4"),
        "{line}"
    );
}
