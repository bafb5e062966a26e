//! Helpers shared by the command-line tests.
#![allow(dead_code)]

use assert_cmd::Command;

/// A heavier, low-frequency-ratio section than the paper's (a new user's:
/// mu 30, r_a 0.45, a -0.3, x_a 0.15, wbar 0.35), as `--set` overrides.
pub const HEAVY_SECTION: [&str; 5] = [
    "section.mass_ratio=30",
    "section.radius_of_gyration=0.45",
    "section.elastic_axis=-0.3",
    "section.cg_offset=0.15",
    "section.frequency_ratio=0.35",
];

/// Ramesh et al.'s Case 3A (pitch 76.33 deg about the third chord, plunge
/// one chord, pitch leading by 90 deg, k = 0.377) with leading-edge
/// shedding, as `--set` values.
pub const CASE_3A: [&str; 8] = [
    "motion.kind=harmonic_pitch_plunge",
    "motion.pitch_amplitude_deg=76.33",
    "motion.plunge_amplitude_chords=1",
    "motion.phase_deg=90",
    "motion.reduced_frequency=0.377",
    "section.elastic_axis=-0.3333333333",
    "aero.leading_edge=lesp",
    "run.max_pitch_deg=90",
];

/// The binary under test.
pub fn aeroflutter() -> Command {
    Command::cargo_bin("aeroflutter").expect("binary built")
}

/// The JSON document at `path`.
pub fn json(path: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Each `(command, args, key)` exits 2 with `key` in its message and
/// writes none of `outputs` into its own directory under `dir`.
pub fn refused_naming_the_key(
    dir: &std::path::Path,
    cases: &[(&str, &[&str], &str)],
    outputs: &[&str],
) {
    for (i, (command, args, key)) in cases.iter().enumerate() {
        let out = dir.join(format!("o{i}"));
        let o = aeroflutter()
            .arg(command)
            .args(*args)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{command} {args:?}: {stderr}");
        assert!(stderr.contains(key), "{command} {args:?}: {stderr}");
        for f in outputs {
            assert!(!out.join(f).exists(), "{command} {args:?} wrote {f}");
        }
    }
}

/// The CSV's column `name` as numbers.
pub fn csv_column(path: &std::path::Path, name: &str) -> Vec<f64> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let j = header
        .iter()
        .position(|h| *h == name)
        .unwrap_or_else(|| panic!("{name}"));
    lines
        .map(|l| l.split(',').nth(j).unwrap().parse().unwrap())
        .collect()
}
