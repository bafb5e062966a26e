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

/// The Conner section with its flap from its rig in SI units: the Wagner
/// model's flutter speed and frequency with the published damping, against
/// the published 23.9 m/s and 6.112 Hz; the classical reference is the
/// three-degree determinant's.
#[test]
fn conner_flap_flutter_in_si_units() {
    let dir = tempfile::tempdir().unwrap();
    let case = format!(
        "{}/../../cases/conner1997_flap.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let out = aeroflutter()
        .args(["flutter", "--quiet", "--method", "eigen", &case, "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc = common::json(&dir.path().join("flutter.json"));
    let r = &doc["results"][0];
    let (u, f) = (
        r["flutter_speed_m_s"].as_f64().unwrap(),
        r["flutter_frequency_hz"].as_f64().unwrap(),
    );
    assert!((u / 23.9 - 1.0).abs() < 0.02, "{u} m/s");
    assert!((f / 6.112 - 1.0).abs() < 0.01, "{f} Hz");
    // Theodorsen's exact C(k), undamped: the Wagner model (Jones's fit)
    // within 1 % of it.
    let v = r["flutter_speed"].as_f64().unwrap();
    let classical = doc["theodorsen"]["flutter_speed"].as_f64().unwrap();
    assert!(
        (v / classical - 1.0).abs() < 0.01,
        "{v} against {classical}"
    );
    // The linearised lattice with the flap as its third coordinate, at the
    // case's 40 elements with the published damping: its extrapolated
    // speed within 2 % of the published one (1.15 % above it: the p-k
    // method with Theodorsen's C(k) gives 24.18 m/s), with a reliable
    // error bar.
    let lattice = dir.path().join("lattice");
    let out = aeroflutter()
        .args(["flutter", "--quiet", "--method", "eigen", &case])
        .args(["--set", "aero.model=uvlm", "--out"])
        .arg(&lattice)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc = common::json(&lattice.join("flutter.json"));
    let r = &doc["results"][0];
    let u = r["extrapolated_flutter_speed_m_s"].as_f64().unwrap();
    let f = r["flutter_frequency_hz"].as_f64().unwrap();
    assert!((u / 23.9 - 1.0).abs() < 0.02, "{u} m/s");
    assert!((f / 6.112 - 1.0).abs() < 0.01, "{f} Hz");
    assert_eq!(r["error_estimate_reliable"], true, "{r}");
    // Only about the unloaded equilibrium: a preset angle or a flap preset
    // is refused, naming the key.
    let lattice = ["--method", "eigen", &case, "--set", "aero.model=uvlm"];
    let preset = [&lattice[..], &["--preset-angles", "0,2"]].concat();
    let flap_preset = [&lattice[..], &["--set", "flap.preset_deg=1"]].concat();
    common::refused_naming_the_key(
        &dir.path().join("x"),
        &[
            ("flutter", &preset[..], "flow.preset_angle_deg"),
            ("flutter", &flap_preset[..], "flap.preset_deg"),
        ],
        &["flutter.json"],
    );
}

/// A driven flap (`flap.motion = "harmonic"`, the section held): the
/// loads' first harmonics per unit deflection in `summary.json`, at 40
/// elements, against Theodorsen's flap theory (k = 0.5, hinge at 75 %
/// chord, elastic axis -0.4): lift and moment within 1 % in amplitude and
/// 1 deg in phase, the hinge moment (first order in the elements, the
/// slowest) within 4 % and 2 deg at this resolution (extrapolated in the elements
/// the lattice is within 0.18 % and 0.06 deg: crates/aeroflutter/tests/flap.rs).
#[test]
fn a_driven_flap_reports_its_load_harmonics() {
    use aeroflutter::theory::flap::flap_coefficients;
    use aeroflutter::theory::theodorsen::theodorsen;
    let dir = tempfile::tempdir().unwrap();
    let out = aeroflutter()
        .args([
            "simulate",
            "--quiet",
            "--set",
            "aero.elements=40",
            "--set",
            "section.elastic_axis=-0.4",
            "--set",
            "flap.hinge=0.5",
            "--set",
            "flap.radius_of_gyration=0.25",
            "--set",
            "flap.motion=harmonic",
            "--set",
            "flap.amplitude_deg=0.5",
            "--set",
            "flap.reduced_frequency=0.5",
            "--set",
            "run.steps=3300",
            "--out",
        ])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc = common::json(&dir.path().join("summary.json"));
    let h = &doc["flap"]["harmonics"];
    let (k, pi) = (0.5, std::f64::consts::PI);
    let th = flap_coefficients(k, -0.4, 0.5, theodorsen(k));
    let expected = [
        pi * k * k * th[0][2],
        0.5 * pi * k * k * th[1][2],
        0.5 * pi * k * k * th[2][2],
    ];
    let tolerances = [(0.01, 1.0), (0.01, 1.0), (0.04, 2.0)];
    for ((name, want), (tolerance, degrees)) in
        ["cl", "cm", "ch"].iter().zip(expected).zip(tolerances)
    {
        let a = h[name]["amplitude"].as_f64().unwrap();
        let p = h[name]["phase_deg"].as_f64().unwrap();
        assert!(
            (a / want.norm() - 1.0).abs() < tolerance,
            "{name}: {a} against {}",
            want.norm()
        );
        let dp = (p - want.arg().to_degrees() + 540.0) % 360.0 - 180.0;
        assert!(
            dp.abs() < degrees,
            "{name}: {p} deg against {}",
            want.arg().to_degrees()
        );
    }
    // A bad flap motion is refused naming its key.
    let o = aeroflutter()
        .args([
            "simulate",
            "--set",
            "flap.hinge=0.5",
            "--set",
            "flap.radius_of_gyration=0.2",
        ])
        .args(["--set", "flap.motion=wiggle", "--out"])
        .arg(dir.path().join("bad"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("flap.motion"));
}

/// The cycles of a free flap: `lco` measures the flap (`lco.json`'s
/// `flap`, `lco.csv`'s `beta`, `beta_dot`, `ch`) and `bifurcation` too
/// (`beta_amplitude`, ...). On the Conner section with its flap's freeplay
/// (half-width 1.06 deg, the Wagner model, 8 m/s), the flap amplitude
/// `lco` reports is the one of a long `simulate` over its last quarter
/// (within `lco.tolerance`), the half peak to peak of its own `lco.csv` (1e-3: the extremes
/// there are not refined) and the one `bifurcation` finds at that speed
/// (1e-3: another settling from another start).
#[test]
fn flap_cycles_are_measured_by_lco_and_bifurcation() {
    let dir = tempfile::tempdir().unwrap();
    let case = format!(
        "{}/../../cases/conner1997_flap.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let sets = [
        "--set",
        "flap.freeplay_deg=1.06",
        "--set",
        "flap.initial_deg=2",
        "--set",
        "flow.speed_m_s=8",
    ];
    let run = |command: &str, extra: &[&str], out: &str| {
        let o = aeroflutter()
            .args([command, "--quiet", &case])
            .args(sets)
            .args(extra)
            .arg("--out")
            .arg(dir.path().join(out))
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    };
    run("lco", &[], "lco");
    let doc = common::json(&dir.path().join("lco/lco.json"));
    let flap = &doc["flap"];
    let amplitude = flap["amplitude"].as_f64().unwrap();
    assert!(
        (flap["amplitude_deg"].as_f64().unwrap() - amplitude.to_degrees()).abs() < 1e-12,
        "{flap}"
    );
    let beta = common::csv_column(&dir.path().join("lco/lco.csv"), "beta");
    let (lo, hi) = beta
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    assert!(
        (0.5 * (hi - lo) / amplitude - 1.0).abs() < 1e-3,
        "{lo} {hi} {amplitude}"
    );
    // The time domain over 100 000 steps, its last quarter.
    run("simulate", &["--set", "run.steps=100000"], "sim");
    let history = common::csv_column(&dir.path().join("sim/history.csv"), "beta");
    let tail = &history[3 * history.len() / 4..];
    let (lo, hi) = tail
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    // Within the cycle's settling tolerance (the flap settles with the
    // pitch the settling watches).
    let tolerance = doc["inputs"]["lco"]["tolerance"].as_f64().unwrap();
    assert!(
        (0.5 * (hi - lo) / amplitude - 1.0).abs() < tolerance,
        "simulate {} against lco {amplitude}",
        0.5 * (hi - lo)
    );
    // No flap columns in a section without a flap; with one, bifurcation's.
    assert!(!doc["flap"].is_null());
    let v = doc["inputs"]["flow"]["reduced_velocity"].as_f64().unwrap();
    let speeds = format!("1.15,{v}");
    run(
        "bifurcation",
        &["--speeds", &speeds, "--preset-angles", "0"],
        "bif",
    );
    let bif = dir.path().join("bif/bifurcation.csv");
    let at = common::csv_column(&bif, "reduced_velocity");
    let amplitudes = common::csv_column(&bif, "beta_amplitude");
    let i = at.iter().position(|s| (s - v).abs() < 1e-9).unwrap();
    assert!(
        (amplitudes[i] / amplitude - 1.0).abs() < 1e-3,
        "bifurcation {} against lco {amplitude}",
        amplitudes[i]
    );
}

/// The Conner section's flap freeplay (the Wagner model with the published
/// damping): followed down in speed from a cycle at V = 1.2, the cycles
/// persist down to an onset at 0.18 of the stiff section's flutter speed
/// (the published simulation's 0.18; the experiment's 0.23), the same for
/// two gaps (freeplay is homogeneous in the gap), with the flap amplitude
/// over the gap the same too (to 2e-3: the settling tolerance and the
/// structure's geometric terms).
#[test]
fn conner_flap_freeplay_onset_of_cycles() {
    let dir = tempfile::tempdir().unwrap();
    let case = format!(
        "{}/../../cases/conner1997_flap.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let stiff = dir.path().join("stiff");
    let o = aeroflutter()
        .args(["flutter", "--quiet", "--method", "eigen", &case, "--out"])
        .arg(&stiff)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v_f = common::json(&stiff.join("flutter.json"))["results"][0]["flutter_speed"]
        .as_f64()
        .unwrap();
    let sweep = |half_width: f64| {
        let out = dir.path().join(format!("gap{half_width}"));
        let o = aeroflutter()
            .args(["bifurcation", "--quiet", &case, "--preset-angles", "0"])
            .args(["--speeds", "0.55:1.2:0.05", "--direction", "down"])
            .args(["--set", &format!("flap.freeplay_deg={half_width}")])
            .args(["--set", &format!("flap.initial_deg={}", 3.0 * half_width)])
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let csv = out.join("bifurcation.csv");
        let speeds = common::csv_column(&csv, "reduced_velocity");
        let over_gap: Vec<f64> = common::csv_column(&csv, "beta_amplitude_deg")
            .iter()
            .map(|a| a / half_width)
            .collect();
        // The lowest speed on the cycles' family (amplitude above the gap).
        let onset = speeds
            .iter()
            .zip(&over_gap)
            .filter(|(_, a)| **a > 1.0)
            .map(|(v, _)| *v)
            .fold(f64::INFINITY, f64::min);
        (onset, over_gap[0])
    };
    let (onset, top) = sweep(1.06);
    let (onset_small, top_small) = sweep(0.53);
    println!(
        "onset {onset} = {:.3} of V_F {v_f:.4}; amplitude over the gap at 1.2: {top:.6}, {top_small:.6}",
        onset / v_f
    );
    assert!((onset / v_f - 0.18).abs() < 0.015, "{onset} of {v_f}");
    assert!((onset - onset_small).abs() < 1e-9, "{onset} {onset_small}");
    assert!((top / top_small - 1.0).abs() < 2e-3, "{top} {top_small}");
}

/// `continuation` takes a smooth flap (a cubic flap spring, the Wagner
/// model) and writes the flap's amplitude (`flap_amplitude`, `flap_mean`
/// in `continuation.csv`): from the Hopf point of the flap's mode it grows
/// with the pitch's, larger than it (the branch against marching is
/// crates/aeroflutter/tests/continuation.rs); a flap's freeplay is refused
/// by name.
#[test]
fn continuation_follows_a_smooth_flap() {
    let dir = tempfile::tempdir().unwrap();
    let flap = [
        "--set",
        "aero.model=wagner",
        "--set",
        "flap.hinge=0.5",
        "--set",
        "flap.frequency_ratio=1.5",
        "--set",
        "flap.static_unbalance=0.0125",
        "--set",
        "flap.radius_of_gyration=0.25",
    ];
    let o = aeroflutter()
        .args(["continuation", "--quiet", "--speeds", "1.7:1.76"])
        .args(flap)
        .args(["--set", "flap.cubic=-20", "--out"])
        .arg(dir.path().join("c"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = dir.path().join("c/continuation.csv");
    let pitch = common::csv_column(&csv, "pitch_amplitude");
    let beta = common::csv_column(&csv, "flap_amplitude");
    assert!(pitch.len() > 5);
    // The flap's mode: the flap moves more than the pitch, and both grow
    // along the branch from the Hopf point.
    for (a, b) in pitch.iter().zip(&beta) {
        assert!(b > a, "pitch {a} flap {b}");
    }
    assert!(beta.windows(2).all(|w| w[1] > w[0]), "{beta:?}");
    let with_freeplay: Vec<&str> = ["--speeds", "1.7:1.76"]
        .into_iter()
        .chain(flap)
        .chain(["--set", "flap.freeplay_deg=0.5"])
        .collect();
    common::refused_naming_the_key(
        &dir.path().join("x"),
        &[("continuation", &with_freeplay[..], "flap.freeplay_deg")],
        &["continuation.json"],
    );
}

/// `stability` tracks a flap's three branches (the linearised lattice at
/// 20 elements and the Wagner model) from the coupled modes in vacuo, and
/// finds on the lowest the flutter speed `flutter --method eigen` finds
/// from the Wagner model's point (two searches: branches tracked along the
/// speed and a root followed from another model's); a preset angle is
/// refused for the lattice, naming the key.
#[test]
fn stability_tracks_a_flaps_three_branches() {
    let dir = tempfile::tempdir().unwrap();
    let case = format!(
        "{}/../../cases/conner1997_flap.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    for model in ["uvlm", "wagner"] {
        let run = |command: &str, out: &str| {
            let o = aeroflutter()
                .args([command, "--quiet", &case, "--set"])
                .arg(format!("aero.model={model}"))
                .args(["--set", "aero.elements=20"])
                .args(if command == "flutter" {
                    &["--method", "eigen"][..]
                } else {
                    &[][..]
                })
                .arg("--out")
                .arg(dir.path().join(out))
                .output()
                .unwrap();
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            common::json(&dir.path().join(out).join(format!("{command}.json")))
        };
        let stability = run("stability", &format!("s{model}"));
        let flutter = run("flutter", &format!("f{model}"));
        let csv = dir.path().join(format!("s{model}/stability.csv"));
        let branches = common::csv_column(&csv, "branch");
        assert_eq!(branches.iter().fold(0.0f64, |m, b| m.max(*b)), 2.0);
        let v = stability["results"][0]["flutter_speed"].as_f64().unwrap();
        let f = flutter["results"][0]["flutter_speed"].as_f64().unwrap();
        println!("{model}: stability {v}, flutter {f}");
        // To the Wagner model's growth-rate search, refined to about 1e-7.
        assert!((v / f - 1.0).abs() < 1e-6, "{model}: {v} against {f}");
    }
    common::refused_naming_the_key(
        &dir.path().join("x"),
        &[(
            "stability",
            &[&case, "--set", "aero.model=uvlm", "--preset-angles", "2"],
            "flow.preset_angle_deg",
        )],
        &["stability.json"],
    );
}

/// A flap's cycle in the vortex lattice carries its discretisation error
/// bar: the companions keep the hinge on the same boundary (the Conner
/// section at 40 elements, hinge after element 30: companions at 8 and 20
/// elements, the multiples of 4 at or below a quarter and a half), and
/// the estimate is made at the first order a hinge's kink leaves. The
/// pitch amplitudes converge monotonically over the three levels.
#[test]
fn a_flap_cycle_in_the_lattice_has_an_error_bar() {
    let dir = tempfile::tempdir().unwrap();
    let case = format!(
        "{}/../../cases/conner1997_flap.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let o = aeroflutter()
        .args(["lco", "--quiet", &case, "--set", "aero.model=uvlm"])
        .args([
            "--set",
            "flap.freeplay_deg=1.06",
            "--set",
            "flap.initial_deg=2",
        ])
        .args(["--set", "flow.speed_m_s=8", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let doc = common::json(&dir.path().join("lco.json"));
    let bar = &doc["error_bar"];
    let levels: Vec<(u64, f64)> = bar["levels"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| {
            (
                l["elements"].as_u64().unwrap(),
                l["amplitude"].as_f64().unwrap(),
            )
        })
        .collect();
    assert_eq!(
        levels.iter().map(|l| l.0).collect::<Vec<_>>(),
        [8, 20, 40],
        "{bar}"
    );
    assert_eq!(bar["formal_order"], 1.0, "{bar}");
    let (d1, d2) = (levels[1].1 - levels[0].1, levels[2].1 - levels[1].1);
    assert!(d1 * d2 > 0.0 && d2.abs() < d1.abs(), "{levels:?}");
    let error = doc["amplitude_error_discretisation"].as_f64().unwrap();
    let amplitude = doc["amplitude"]["alpha"].as_f64().unwrap();
    assert!(
        error > 0.0 && error < 0.1 * amplitude,
        "{error} of {amplitude}"
    );
}
