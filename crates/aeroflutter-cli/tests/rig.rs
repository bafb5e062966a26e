//! Rigs in SI units from the command line: the Bristol rig's cases, their
//! outputs in m/s, Hz, mm and degrees, speeds in m/s, and bad rigs.

mod common;
use common::{aeroflutter, json, refused_naming_the_key};

fn case(name: &str) -> String {
    format!("{}/../../cases/{name}.toml", env!("CARGO_MANIFEST_DIR"))
}

/// The rig's eigen flutter speed in m/s (with its error bar in m/s) is
/// the reduced one times `b w_alpha`, on both Bristol cases and the
/// Conner section; the summary prints it.
#[test]
fn flutter_speeds_in_metres_per_second() {
    for (name, lo, hi) in [
        ("bristol_rig1", 17.0, 19.0),
        ("bristol_rig2", 21.0, 26.0),
        ("conner1997", 20.0, 30.0),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out = aeroflutter()
            .args(["flutter", "--method", "eigen", &case(name), "--out"])
            .arg(dir.path())
            .output()
            .unwrap();
        assert!(out.status.success(), "{name}");
        let doc = json(&dir.path().join("flutter.json"));
        let r = &doc["results"][0];
        let (v, u) = (
            r["flutter_speed"].as_f64().unwrap(),
            r["flutter_speed_m_s"].as_f64().unwrap(),
        );
        let rig = &doc["inputs"]["rig"];
        let (ia, ka, b) = (
            rig["pitch_inertia_kg_m2"].as_f64().unwrap(),
            rig["pitch_stiffness_nm_rad"].as_f64().unwrap(),
            rig["semichord_m"].as_f64().unwrap(),
        );
        let w_a = (ka / ia).sqrt();
        assert!((u - v * b * w_a).abs() < 1e-9 * u, "{name}: {u} {v}");
        assert!((lo..hi).contains(&u), "{name}: {u} m/s");
        let hz = r["flutter_frequency_hz"].as_f64().unwrap();
        let w = r["flutter_frequency"].as_f64().unwrap();
        assert!((hz - w * w_a / (2.0 * std::f64::consts::PI)).abs() < 1e-9 * hz);
        assert!(r["extrapolated_flutter_speed_m_s"].as_f64().unwrap() > 0.0);
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(stdout.contains("m/s") && stdout.contains("Hz"), "{stdout}");
    }
}

/// Continuation of the Bristol rig 1 with the Wagner model: a subcritical
/// Hopf point near 18 m/s whose unstable branch folds back near 14.7 m/s
/// into stable cycles; stable and unstable cycles coexist between the
/// fold and the Hopf speed (speeds given in m/s).
#[test]
fn the_bristol_rig_is_subcritical_with_a_fold() {
    let dir = tempfile::tempdir().unwrap();
    aeroflutter()
        .args(["continuation", &case("bristol_rig1"), "--quiet"])
        .args([
            "--set",
            "aero.model=wagner",
            "--speeds",
            "12:20m/s",
            "--out",
        ])
        .arg(dir.path())
        .assert()
        .success();
    let doc = json(&dir.path().join("continuation.json"));
    let run = &doc["runs"][0];
    assert_eq!(run["character"], "subcritical", "{run}");
    let text = std::fs::read_to_string(dir.path().join("continuation.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| header.iter().position(|h| *h == n).unwrap();
    let (js, ju, jh, jf) = (
        col("stable"),
        col("speed_m_s"),
        col("plunge_amplitude_mm"),
        col("frequency_hz"),
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            l.split(',')
                .map(|x| x.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    let fold = rows.iter().map(|r| r[ju]).fold(f64::INFINITY, f64::min);
    assert!((14.0..15.5).contains(&fold), "fold at {fold} m/s");
    let stable = |s: f64| {
        rows.iter()
            .filter(move |r| r[js] == s && (fold..18.0).contains(&r[ju]))
    };
    assert!(stable(0.0).count() >= 3 && stable(1.0).count() >= 3);
    // The stable cycles are the larger ones at a speed.
    let big = stable(1.0).map(|r| r[jh]).fold(0.0, f64::max);
    let small = stable(0.0).map(|r| r[jh]).fold(f64::INFINITY, f64::min);
    assert!(big > small);
    assert!(rows.iter().all(|r| (2.0..3.0).contains(&r[jf])));
}

/// A cycle of the rig's asymmetric (quadratic) pitch spring in mm and
/// degrees: its largest and smallest pitch differ in size.
#[test]
fn an_asymmetric_cycle_in_millimetres_and_degrees() {
    let dir = tempfile::tempdir().unwrap();
    aeroflutter()
        .args(["lco", &case("bristol_rig1"), "--quiet"])
        .args(["--set", "aero.model=wagner", "--set", "flow.speed_m_s=16"])
        .args(["--set", "initial.pitch_deg=5", "--out"])
        .arg(dir.path())
        .assert()
        .success();
    let doc = json(&dir.path().join("lco.json"));
    assert_eq!(doc["settled"], true);
    assert!((doc["speed_m_s"].as_f64().unwrap() - 16.0).abs() < 1e-9);
    let (max, min) = (
        doc["alpha_max_deg"].as_f64().unwrap(),
        doc["alpha_min_deg"].as_f64().unwrap(),
    );
    assert!(
        max > 0.0 && min < 0.0 && (max + min).abs() > 0.5,
        "{max} {min}"
    );
    let amp = doc["amplitude"]["alpha_deg"].as_f64().unwrap();
    assert!(
        (amp - 0.5 * (max - min)).abs() < 0.05 * amp,
        "{amp} {max} {min}"
    );
    let h_mm = doc["amplitude"]["h_mm"].as_f64().unwrap();
    let h_over_b = doc["amplitude"]["h_over_b"].as_f64().unwrap();
    assert!((h_mm - 150.0 * h_over_b).abs() < 1e-9 * h_mm);
    assert!((2.0..3.0).contains(&doc["frequency_hz"].as_f64().unwrap()));
}

/// Bad rigs, and speeds in m/s without one, are refused naming the keys.
#[test]
fn bad_rigs_are_refused_naming_the_keys() {
    let dir = tempfile::tempdir().unwrap();
    let rig = case("bristol_rig1");
    let r = rig.as_str();
    refused_naming_the_key(
        dir.path(),
        &[
            (
                "simulate",
                &[r, "--set", "rig.heave_mass_kg=2"],
                "rig.heave_mass_kg",
            ),
            (
                "simulate",
                &[r, "--set", "rig.wing_mass_kg=0"],
                "rig.wing_mass_kg",
            ),
            (
                "simulate",
                &[r, "--set", "rig.pitch_inertia_kg_m2=-1"],
                "rig.pitch_inertia_kg_m2",
            ),
            (
                "simulate",
                &[r, "--set", "rig.pitch_stiffness_nm_rad=0"],
                "rig.pitch_stiffness_nm_rad",
            ),
            (
                "simulate",
                &[r, "--set", "rig.heave_stiffness_n_m=-5"],
                "rig.heave_stiffness_n_m",
            ),
            (
                "simulate",
                &[r, "--set", "rig.air_density_kg_m3=0"],
                "rig.air_density_kg_m3",
            ),
            (
                "simulate",
                &[r, "--set", "rig.semichord_m=0"],
                "rig.semichord_m",
            ),
            (
                "simulate",
                &[r, "--set", "rig.static_unbalance_kg_m=2"],
                "rig.static_unbalance_kg_m",
            ),
            (
                "simulate",
                &[r, "--set", "section.mass_ratio=30"],
                "section.mass_ratio",
            ),
            (
                "simulate",
                &[r, "--set", "structure.pitch_cubic=1"],
                "structure.pitch_cubic",
            ),
            (
                "simulate",
                &[r, "--set", "flow.reduced_velocity=3"],
                "flow.reduced_velocity",
            ),
            (
                "simulate",
                &["--set", "flow.speed_m_s=15"],
                "flow.speed_m_s",
            ),
            ("stability", &["--speeds", "10:20:1m/s"], "--speeds"),
            (
                "simulate",
                &["--set", "section.heave_mass_ratio=0.5"],
                "section.heave_mass_ratio",
            ),
        ],
        &["history.csv", "stability.json", "summary.json"],
    );
}
