//! The analysis subcommands as a user meets them: `theodorsen`, `damping`,
//! `flutter` (coarse settings: these check the interface; the numbers are
//! validated in the library's tests).

mod common;

use assert_cmd::Command;
use common::{HEAVY_SECTION, csv_column};

fn aeroflutter() -> Command {
    Command::cargo_bin("aeroflutter").expect("binary built")
}

fn read_json(path: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn theodorsen_json_gives_the_classical_flutter_point() {
    let dir = tempfile::tempdir().unwrap();
    let out = aeroflutter()
        .args(["theodorsen", "--json", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(
        (v["flutter_speed"].as_f64().unwrap() - 2.0907).abs() < 5e-4,
        "{v}"
    );
    assert!(
        (v["reduced_frequency"].as_f64().unwrap() - 0.388).abs() < 5e-4,
        "{v}"
    );
    assert!(
        (v["flutter_frequency"].as_f64().unwrap() - 0.812).abs() < 5e-4,
        "{v}"
    );
    assert!(dir.path().join("theodorsen.png").exists());
}

#[test]
fn damping_sweep_writes_json_csv_and_figure() {
    let dir = tempfile::tempdir().unwrap();
    aeroflutter()
        .args([
            "damping",
            "--quiet",
            "--speeds",
            "1.9:2.3:0.4",
            "--preset-angles",
            "0,3",
            "--set",
            "aero.elements=8",
        ])
        .args(["--set", "flutter.cycles=5", "--out"])
        .arg(dir.path())
        .assert()
        .success();
    let doc = read_json(&dir.path().join("damping.json"));
    let rows = doc["results"].as_array().unwrap();
    assert_eq!(rows.len(), 4);
    // Below flutter the mode decays, above it grows.
    for r in rows {
        let v = r["reduced_velocity"].as_f64().unwrap();
        let z = r["damping"].as_f64().unwrap();
        assert!(if v < 2.0 { z > 0.0 } else { z < 0.0 }, "{r}");
        assert!(r["frequency"].as_f64().unwrap() > 0.5);
    }
    let csv = std::fs::read_to_string(dir.path().join("damping.csv")).unwrap();
    assert!(csv.starts_with("preset_angle_deg,reduced_velocity,damping,frequency"));
    assert!(dir.path().join("damping.png").exists());
}

#[test]
fn flutter_search_writes_its_points_and_bracket() {
    let dir = tempfile::tempdir().unwrap();
    aeroflutter()
        .args([
            "flutter",
            "--quiet",
            "--preset-angles",
            "0,-3,3",
            "--set",
            "aero.elements=8",
        ])
        .args([
            "--set",
            "flutter.tolerance=0.005",
            "--set",
            "flutter.cycles=6",
            "--out",
        ])
        .arg(dir.path())
        .assert()
        .success();
    let doc = read_json(&dir.path().join("flutter.json"));
    let res = doc["results"].as_array().unwrap();
    assert_eq!(res.len(), 3);
    for r in res {
        let v = r["flutter_speed"].as_f64().unwrap();
        let b = r["bracket"].as_array().unwrap();
        let (lo, hi) = (b[0].as_f64().unwrap(), b[1].as_f64().unwrap());
        assert!(lo <= v && v <= hi && hi - lo <= 0.005 + 1e-12, "{r}");
        assert!((1.9..2.3).contains(&v), "{r}");
        assert!(!r["points"].as_array().unwrap().is_empty());
        for p in r["points"].as_array().unwrap() {
            for k in ["reduced_velocity", "damping", "frequency"] {
                assert!(p[k].is_number(), "{p}");
            }
        }
    }
    // Mirror symmetry of +3 and -3 degrees.
    let v = |i: usize| res[i]["flutter_speed"].as_f64().unwrap();
    assert!((v(1) - v(2)).abs() < 1e-12, "{} vs {}", v(1), v(2));
    let csv = std::fs::read_to_string(dir.path().join("flutter.csv")).unwrap();
    assert!(
        csv.starts_with(
            "preset_angle_deg,flutter_speed,flutter_frequency,bracket_low,bracket_high"
        )
    );
    assert!(dir.path().join("flutter.png").exists());
}

#[test]
fn analysis_options_are_validated() {
    let dir = tempfile::tempdir().unwrap();
    for (args, key) in [
        (vec!["damping", "--speeds", "2:1:0.1"], "--speeds"),
        (vec!["flutter", "--preset-angles", "0,x"], "--preset-angles"),
        (
            vec!["flutter", "--set", "flutter.tolerance=0"],
            "flutter.tolerance",
        ),
        (
            vec!["flutter", "--preset-angles", "95"],
            "flow.preset_angle_deg",
        ),
    ] {
        let out = aeroflutter()
            .args(&args)
            .arg("--out")
            .arg(dir.path().join("x"))
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(key), "{args:?}: {err}");
        assert!(!dir.path().join("x").exists());
    }
}

#[test]
fn lco_writes_measures_figures_and_animation() {
    let dir = tempfile::tempdir().unwrap();
    aeroflutter()
        .args([
            "lco",
            "--quiet",
            "--set",
            "aero.elements=8",
            "--set",
            "flow.reduced_velocity=2.25",
            "--set",
            "flow.preset_angle_deg=4",
        ])
        .arg("--out")
        .arg(dir.path())
        .assert()
        .success();
    let doc = read_json(&dir.path().join("lco.json"));
    assert_eq!(doc["settled"], true, "{doc}");
    assert!(doc["frequency"].as_f64().unwrap() > 0.5);
    for k in ["h", "alpha", "cl", "cm"] {
        for m in ["amplitude", "mean", "rms"] {
            assert!(doc[m][k].is_number(), "{m}.{k}");
        }
    }
    assert!(doc["amplitude"]["alpha"].as_f64().unwrap() > 0.05);
    // The plunge in semichords beside the lattice's element lengths
    // (8 elements: b = 4 element lengths).
    for m in ["amplitude", "mean", "rms"] {
        let (h, hb) = (
            doc[m]["h"].as_f64().unwrap(),
            doc[m]["h_over_b"].as_f64().unwrap(),
        );
        assert!(
            (hb - h / 4.0).abs() <= 1e-12 * h.abs().max(1.0),
            "{m}: {h} {hb}"
        );
    }
    assert_eq!(doc["units"]["h_over_b"], "semichords b");
    let csv = std::fs::read_to_string(dir.path().join("lco.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let row: Vec<f64> = csv
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    let col = |n: &str| row[header.iter().position(|h| *h == n).unwrap()];
    assert!((col("h_over_b") - col("h") / 4.0).abs() < 1e-12);
    assert!((col("s") - col("time") / 4.0).abs() < 1e-9);
    assert!(!doc["spectral_peaks"].as_array().unwrap().is_empty());
    // A settled one-frequency cycle: periodic, one point in the section.
    assert_eq!(doc["character"], "periodic", "{doc}");
    assert_eq!(doc["character_evidence"]["poincare_clusters"], 1);
    for f in [
        "poincare.csv",
        "poincare.png",
        "lco.csv",
        "lco_time.png",
        "lco_phase.png",
        "lco_spectrum.png",
        "wake_cycle.png",
        "wake.gif",
    ] {
        let p = dir.path().join(f);
        assert!(p.metadata().map(|m| m.len() > 0).unwrap_or(false), "{f}");
    }
    let gif = std::fs::read(dir.path().join("wake.gif")).unwrap();
    assert_eq!(&gif[..3], b"GIF");
}

#[test]
fn bifurcation_sweep_finds_a_supercritical_hopf() {
    let dir = tempfile::tempdir().unwrap();
    aeroflutter()
        .args([
            "bifurcation",
            "--quiet",
            "--speeds",
            "2.0:2.3:0.05",
            "--preset-angles",
            "0",
            "--set",
            "aero.elements=8",
        ])
        .args(["--set", "lco.max_cycles=120", "--out"])
        .arg(dir.path())
        .assert()
        .success();
    let doc = read_json(&dir.path().join("bifurcation.json"));
    let rows = doc["results"].as_array().unwrap();
    assert_eq!(rows.len(), 14, "7 speeds, up and down");
    assert_eq!(
        doc["hopf"][0]["character"], "supercritical",
        "{}",
        doc["hopf"]
    );
    let onset = doc["hopf"][0]["onset_equation_20"].as_f64().unwrap();
    let search = doc["hopf"][0]["flutter_speed_search"].as_f64().unwrap();
    assert!(
        (onset - search).abs() < 0.02,
        "eq. 20 {onset} vs search {search}"
    );
    // Amplitude grows with speed above the onset on the up branch.
    let up: Vec<(f64, f64)> = rows
        .iter()
        .filter(|r| r["direction"] == "up" && r["settled"] == true && r["at_rest"] == false)
        .map(|r| {
            (
                r["reduced_velocity"].as_f64().unwrap(),
                r["measures"]["alpha"]["amplitude"].as_f64().unwrap(),
            )
        })
        .collect();
    assert!(
        up.len() >= 3 && up.windows(2).all(|w| w[1].1 > w[0].1),
        "{up:?}"
    );
    // Each cycle's largest leading-edge suction is kept (it once read 0
    // because the measure windows are dropped): about the pitch amplitude,
    // and past 0.19 the sweep leaves the attached-flow envelope.
    let mut worst: f64 = 0.0;
    for r in rows
        .iter()
        .filter(|r| r["settled"] == true && r["at_rest"] == false)
    {
        let amplitude = r["measures"]["alpha"]["amplitude"].as_f64().unwrap();
        let lesp = r["lesp_max"].as_f64().unwrap();
        assert!(
            lesp > 0.3 * amplitude && lesp < 3.0 * amplitude,
            "{lesp} at {amplitude}"
        );
        worst = worst.max(lesp);
    }
    assert_eq!(doc["attached_flow_valid"], worst < 0.19, "{worst}");
    for f in [
        "bifurcation.csv",
        "bifurcation_amplitude.png",
        "bifurcation_static.png",
        "bifurcation_rms.png",
    ] {
        assert!(dir.path().join(f).exists(), "{f}");
    }
    // One preset angle: no figure against the preset angle.
    assert!(!dir.path().join("amplitude_vs_preset_angle.png").exists());
    // The plunge in semichords too (8 elements: b = 4 element lengths).
    let table = std::fs::read_to_string(dir.path().join("bifurcation.csv")).unwrap();
    let header: Vec<&str> = table.lines().next().unwrap().split(',').collect();
    let (jh, jb) = (
        header.iter().position(|h| *h == "h_amplitude").unwrap(),
        header
            .iter()
            .position(|h| *h == "h_over_b_amplitude")
            .unwrap(),
    );
    for line in table.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let (h, hb): (f64, f64) = (f[jh].parse().unwrap(), f[jb].parse().unwrap());
        assert!((hb - h / 4.0).abs() <= 1e-12 * h.max(1.0), "{line}");
    }
    let r0 = &doc["results"][0]["measures"];
    assert!(r0["h_over_b"]["amplitude"].is_number(), "{r0}");
    // The direction in words (and as 1/0 beside it).
    let csv = std::fs::read_to_string(dir.path().join("bifurcation.csv")).unwrap();
    let mut lines = csv.lines();
    assert!(
        lines
            .next()
            .unwrap()
            .starts_with("direction,direction_up,settled,")
    );
    for line in lines {
        let f: Vec<&str> = line.split(',').collect();
        assert!(
            matches!((f[0], f[1]), ("up", "1") | ("down", "0")),
            "{line}"
        );
    }
}

/// `bifurcation`'s frequency is the cycle's over its own speed's pitch
/// frequency, as `lco`'s: the two agree at five speeds on two sections
/// (Lee's hardening section and a heavier, low-frequency-ratio one, both
/// with the Wagner model and settled tightly). It once divided by the base
/// case's `w_alpha`, off by the ratio of the speeds.
#[test]
fn bifurcation_and_lco_agree_on_the_frequency() {
    let user: Vec<&str> = HEAVY_SECTION
        .iter()
        .copied()
        .chain(["structure.pitch_cubic=3", "aero.model=wagner"])
        .collect();
    let tight = ["lco.tolerance=1e-7", "lco.max_cycles=2000"];
    let root = env!("CARGO_MANIFEST_DIR");
    let lee = format!("{root}/../../cases/lee_cubic.toml");
    let sections: [(Option<&str>, &[&str], [f64; 5]); 2] = [
        (Some(&lee), &[], [6.4, 6.6, 6.8, 7.0, 7.2]),
        (None, &user, [2.7, 2.8, 2.9, 3.0, 3.1]),
    ];
    for (file, sets, speeds) in sections {
        let with = |c: &mut Command| {
            if let Some(f) = file {
                c.arg(f);
            }
            for s in sets.iter().chain(&tight) {
                c.args(["--set", s]);
            }
        };
        let dir = tempfile::tempdir().unwrap();
        let list = speeds.map(|v| v.to_string()).join(",");
        let mut c = aeroflutter();
        c.args([
            "bifurcation",
            "--quiet",
            "--direction",
            "up",
            "--no-flutter",
        ]);
        c.args(["--speeds", &list, "--preset-angles", "0"]);
        with(&mut c);
        c.arg("--out").arg(dir.path()).assert().success();
        let doc = read_json(&dir.path().join("bifurcation.json"));
        assert_eq!(doc["load_spikes"], 0, "the load guard counts none here");
        let csv = std::fs::read_to_string(dir.path().join("bifurcation.csv")).unwrap();
        let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
        let jf = header.iter().position(|h| *h == "frequency").unwrap();
        let je = header
            .iter()
            .position(|h| *h == "amplitude_error_discretisation")
            .unwrap();
        for (k, v) in speeds.iter().enumerate() {
            let row = &doc["results"][k];
            assert_eq!(row["reduced_velocity"].as_f64().unwrap(), *v);
            assert_eq!(row["settled"], true, "{row}");
            let swept = row["frequency"].as_f64().unwrap();
            let line: Vec<&str> = csv.lines().nth(k + 1).unwrap().split(',').collect();
            let tabled: f64 = line[jf].parse().unwrap();
            assert_eq!(swept, tabled, "bifurcation.csv and .json at V = {v}");
            // The Wagner model's only discretisation is its time step,
            // integrated at fourth order: the error bar is the companions'
            // settling noise, tiny.
            let e: f64 = line[je].parse().unwrap();
            assert!(e < 1e-4, "V = {v}: amplitude_error_discretisation {e}");
            let one = tempfile::tempdir().unwrap();
            let mut c = aeroflutter();
            c.args(["lco", "--quiet"]);
            with(&mut c);
            c.args(["--set", &format!("flow.reduced_velocity={v}")]);
            c.arg("--out").arg(one.path()).assert().success();
            let lco = read_json(&one.path().join("lco.json"));
            assert_eq!(lco["settled"], true, "{lco}");
            let alone = lco["frequency"].as_f64().unwrap();
            assert!(
                (swept - alone).abs() < 1e-6,
                "V = {v}: bifurcation {swept}, lco {alone} ({file:?} {sets:?})"
            );
        }
    }
}

/// A section whose response at V = 2.8 grows fast (zeta -0.10) reaches its
/// limit cycle within the fit's window: the damping is refitted on the
/// window's earlier part and agrees with the linearised model (it once
/// read -0.038 with a residual of 1.4e-2, silently); where no refit
/// helps (a 30-cycle window) the run is flagged, warned of and crossed.
#[test]
fn damping_refits_a_failed_fit_and_flags_one_that_stays_poor() {
    let section: Vec<&str> = HEAVY_SECTION
        .iter()
        .copied()
        .chain(["aero.elements=10"])
        .collect();
    let run = |extra: &[&str]| {
        let dir = tempfile::tempdir().unwrap();
        let mut c = aeroflutter();
        c.args(["damping", "--speeds", "2.7,2.8"]);
        for s in section.iter().chain(extra) {
            c.args(["--set", s]);
        }
        let out = c.arg("--out").arg(dir.path()).output().unwrap();
        assert!(out.status.success(), "{out:?}");
        (dir, String::from_utf8(out.stderr).unwrap())
    };
    let (dir, stderr) = run(&[]);
    let csv = dir.path().join("damping.csv");
    let (zeta, linear, reliable) = (
        csv_column(&csv, "damping"),
        csv_column(&csv, "linear_damping"),
        csv_column(&csv, "fit_reliable"),
    );
    for k in 0..2 {
        assert_eq!(reliable[k], 1.0);
        assert!(
            (zeta[k] - linear[k]).abs() < 0.02 * linear[k].abs(),
            "fit {} against the linearised model {}",
            zeta[k],
            linear[k]
        );
    }
    assert!(linear[1] < -0.09, "{linear:?}");
    assert!(!stderr.contains("fit poorly"), "{stderr}");
    let (dir, stderr) = run(&["flutter.cycles=30"]);
    let doc = read_json(&dir.path().join("damping.json"));
    let last = &doc["results"][1];
    assert_eq!(last["fit_reliable"], false, "{last}");
    assert!(last["residual"].as_f64().unwrap() > 1e-3, "{last}");
    assert!(
        stderr.contains("fit poorly") && stderr.contains("V = 2.8"),
        "{stderr}"
    );
    assert_eq!(stderr.matches("warning:").count(), 1, "{stderr}");
    assert_eq!(
        csv_column(&dir.path().join("damping.csv"), "fit_reliable")[1],
        0.0
    );
}

/// `lco` whose run fails (leading-edge shedding at 16 deg past its guard)
/// keeps what it computed: the steps run in lco_history.csv and the
/// failure in lco.json, and says how to raise the guard (it once left an
/// empty directory).
#[test]
fn a_failed_lco_keeps_what_it_computed() {
    let dir = tempfile::tempdir().unwrap();
    let out = aeroflutter()
        .args([
            "lco",
            "--set",
            "aero.leading_edge=lesp",
            "--set",
            "flow.preset_angle_deg=16",
        ])
        .args([
            "--set",
            "flow.reduced_velocity=2.0",
            "--set",
            "aero.elements=10",
            "--out",
        ])
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("lco_history.csv") && err.contains("raise it"),
        "{err}"
    );
    let doc = read_json(&dir.path().join("lco.json"));
    assert_eq!(doc["status"], "failed");
    let steps = doc["steps_recorded"].as_u64().unwrap() as usize;
    assert!(steps > 10, "{doc}");
    let alpha = csv_column(&dir.path().join("lco_history.csv"), "alpha");
    assert_eq!(alpha.len(), steps);
    assert!(alpha.iter().all(|a| a.is_finite()));
}

/// `lco` at `sets` (an argument where one starts with `--`), its
/// `lco.json`.
fn lco_json(sets: &[&str]) -> serde_json::Value {
    let dir = tempfile::tempdir().unwrap();
    let mut cmd = aeroflutter();
    cmd.args(["lco", "--quiet"]);
    let (args, sets): (Vec<&str>, Vec<&str>) = sets.iter().partition(|s| s.starts_with("--"));
    for a in args {
        cmd.args(a.split(' '));
    }
    for s in sets {
        cmd.args(["--set", s]);
    }
    cmd.arg("--out").arg(dir.path()).assert().success();
    read_json(&dir.path().join("lco.json"))
}

#[test]
fn a_cycle_carries_its_discretisation_error_bar() {
    // The paper's V = 2.21, 4 deg cycle at 20 elements, barred by its
    // companions at 5 and 10 and by the whole wake; against independent
    // runs at 40 elements and with the whole free wake.
    let cycle = ["flow.reduced_velocity=2.21", "flow.preset_angle_deg=4"];
    let doc = lco_json(&cycle);
    let fine = lco_json(&[cycle[0], cycle[1], "aero.elements=40", "lco.error_bar=off"]);
    let bar = &doc["error_bar"];
    let levels: Vec<u64> = bar["levels"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l["elements"].as_u64().unwrap())
        .collect();
    assert_eq!(levels, [5, 10, 20]);
    // The attached cycle carries no load spike.
    assert_eq!(doc["load_spikes"], 0);
    // The frequency converges at first order (measured from 20, 40 and 80
    // elements: 1.04), so its error at 20 is twice its change to 40; the
    // estimate is within 1.5 times of that, and flagged reliable.
    let f = |d: &serde_json::Value| d["frequency"].as_f64().unwrap();
    let truth = 2.0 * (f(&doc) - f(&fine)).abs();
    let est = doc["frequency_error_discretisation"].as_f64().unwrap();
    assert!(doc["frequency_error_reliable"] == true, "{bar}");
    assert!(
        est / truth < 1.5 && truth / est < 1.5,
        "{est} against {truth}"
    );
    // The far wake, amalgamated by default with every vortex kept: within
    // its stated effect (1e-3 of the amplitude) of the whole free wake,
    // which the whole uncertainty covers, as it covers 40 elements.
    let free = lco_json(&[
        cycle[0],
        cycle[1],
        "lco.error_bar=off",
        "aero.far_wake=free",
        "--wake-length 0",
    ]);
    let a = |d: &serde_json::Value| d["amplitude"]["alpha"].as_f64().unwrap();
    assert_eq!(doc["far_wake"]["rule"], "amalgamate");
    assert_eq!(doc["wake_length_chords"], 0.0);
    assert!(bar["far_wake"].is_null(), "{bar}");
    let effect = doc["far_wake"]["estimated_relative_effect"]
        .as_f64()
        .unwrap();
    let moved = a(&doc) - a(&free);
    assert!(moved.abs() <= effect * a(&free), "{moved} against {effect}");
    let u = doc["amplitude_uncertainty"].as_f64().unwrap();
    assert!(u >= (a(&doc) - a(&fine)).abs() && u >= moved.abs(), "{u}");
    // A free far wake is cut at 60 chords, and its error bar measures the
    // cut against the whole wake (amalgamated in the companion): the
    // change matches the whole free wake's to 10 %, and is covered.
    let cut = lco_json(&[cycle[0], cycle[1], "aero.far_wake=free"]);
    assert_eq!(cut["wake_length_chords"], 60.0);
    let change = cut["error_bar"]["far_wake"]["amplitude_change"]
        .as_f64()
        .unwrap();
    let free_change = a(&cut) - a(&free);
    assert!(
        (change / free_change - 1.0).abs() < 0.1,
        "{change} against {free_change}"
    );
    assert!(cut["amplitude_uncertainty"].as_f64().unwrap() >= free_change.abs());
}

#[test]
fn a_continuous_model_has_a_tiny_error_bar_and_bad_modes_are_refused() {
    let case = format!("{}/../../cases/lee_cubic.toml", env!("CARGO_MANIFEST_DIR"));
    let run = |extra: &[&str]| {
        let dir = tempfile::tempdir().unwrap();
        aeroflutter()
            .arg("lco")
            .arg(&case)
            .args(["--quiet", "--set", "flow.reduced_velocity=7"])
            .args(extra.iter().flat_map(|s| ["--set", s]))
            .arg("--out")
            .arg(dir.path())
            .assert()
            .success();
        read_json(&dir.path().join("lco.json"))
    };
    let doc = run(&[]);
    let fine = run(&["aero.elements=80", "lco.error_bar=off"]);
    let e = doc["amplitude_error_discretisation"].as_f64().unwrap();
    let moved = (doc["amplitude"]["alpha"].as_f64().unwrap()
        - fine["amplitude"]["alpha"].as_f64().unwrap())
    .abs();
    assert!(e < 1e-6 && moved < 1e-6, "{e} {moved}");
    assert_eq!(doc["error_bar"]["amplitude"]["kind"], "settling_noise");
    assert!(doc["error_bar"]["far_wake"].is_null());
    let out = aeroflutter()
        .args(["lco", "--quiet", "--set", "lco.error_bar=sometimes"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("lco.error_bar") && err.contains("\"full\""),
        "{err}"
    );
}

/// `simulate --check-resolution`: the case again at twice and four times
/// the elements. Ramesh et al.'s Case 3A with shedding at 10 elements: the
/// lift's first-harmonic phase at three levels, every level's lift
/// bounded (below 6 over the measured cycle); the paper's cycle at V = 2.21
/// (attached, 10 elements, the far wake cut at 60 chords as `lco`'s): the
/// frequency's error at 10 elements within 1.5 times of the true one,
/// 0.0176 (`lco` at 10 and 80 elements, extrapolated: 0.8003).
#[test]
fn the_resolution_check_reruns_finer_and_estimates_the_error() {
    let run = |sets: &[&str]| {
        let dir = tempfile::tempdir().unwrap();
        let mut c = aeroflutter();
        c.args(["simulate", "--quiet", "--check-resolution"]);
        for s in sets {
            c.args(["--set", s]);
        }
        c.arg("--out").arg(dir.path()).assert().success();
        read_json(&dir.path().join("summary.json"))["resolution_check"].clone()
    };
    let mut sets = common::CASE_3A.to_vec();
    sets.extend(["aero.elements=10", "run.steps=333"]);
    let check = run(&sets);
    assert_eq!(check["elements"], serde_json::json!([10, 20, 40]));
    // The first cycle's start transient reaches 6.4 at 40 elements; the
    // measured cycle stays below 6.
    for l in check["levels"].as_array().unwrap() {
        assert!(l["cl_max_abs_measured"].as_f64().unwrap() < 6.0, "{l}");
        assert!(l["cl_max_abs"].as_f64().unwrap() < 8.0, "{l}");
    }
    let measure = |c: &serde_json::Value, name: &str| {
        c["measures"]
            .as_array()
            .unwrap()
            .iter()
            .find(|m| m["measure"] == name)
            .unwrap()
            .clone()
    };
    let phase: Vec<f64> = measure(&check, "cl_phase_deg")["values"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    // At 10 elements the phase is not yet in its asymptotic range (111,
    // 114, 98 deg): the check reads no order from increments of opposite
    // signs, and says so.
    let turns = (phase[1] - phase[0]) * (phase[2] - phase[1]) < 0.0;
    let kind = measure(&check, "cl_phase_deg")["error"]["kind"].clone();
    assert_eq!(turns, kind == "none", "{phase:?} {kind}");
    let free = run(&[
        "aero.elements=10",
        "flow.reduced_velocity=2.21",
        "flow.preset_angle_deg=4",
        "run.steps=4000",
        "aero.wake_length=60",
    ]);
    let f = measure(&free, "frequency");
    let e = f["error"]["error"].as_f64().unwrap();
    assert!(e / 0.0176 < 1.5 && 0.0176 / e < 1.5, "{f}");
}
