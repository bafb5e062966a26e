//! The figures against a few rules, on every kind the commands draw: no
//! `-0` or `300.` tick labels, every legend in the corner that covers the
//! fewest data points (the binary logs what it drew with
//! `AEROFLUTTER_FIGURE_LOG`), and the figure list of each command.

use assert_cmd::Command;
use std::path::Path;

fn run(log: &Path, out: &Path, args: &[&str]) {
    let status = Command::cargo_bin("aeroflutter")
        .unwrap()
        .env("AEROFLUTTER_FIGURE_LOG", log)
        .args(args)
        .args(["--quiet", "--out"])
        .arg(out)
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&status.stderr)
    );
}

#[test]
fn every_figure_kind_follows_the_rules() {
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("figures.jsonl");
    let out = |n: &str| dir.path().join(n);
    let cases = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases");
    run(
        &log,
        &out("sim"),
        &[
            "simulate",
            "--set",
            "aero.elements=8",
            "--set",
            "run.steps=800",
            "--set",
            "flow.reduced_velocity=2.2",
        ],
    );
    run(
        &log,
        &out("stab"),
        &[
            "stability",
            "--set",
            "aero.elements=8",
            "--preset-angles",
            "0,4",
        ],
    );
    run(&log, &out("theo"), &["theodorsen"]);
    run(
        &log,
        &out("flut"),
        &[
            "flutter",
            "--method",
            "eigen",
            "--preset-angles",
            "0,4,8",
            "--set",
            "aero.elements=10",
        ],
    );
    run(
        &log,
        &out("damp"),
        &[
            "damping",
            "--speeds",
            "1.9:2.2:0.1",
            "--set",
            "aero.elements=8",
        ],
    );
    run(
        &log,
        &out("lco"),
        &[
            "lco",
            "--set",
            "aero.elements=8",
            "--set",
            "flow.reduced_velocity=2.25",
        ],
    );
    run(
        &log,
        &out("bif"),
        &[
            "bifurcation",
            "--no-flutter",
            "--speeds",
            "2.1:2.25:0.05",
            "--preset-angles",
            "0,4",
            "--set",
            "aero.elements=8",
            "--set",
            "lco.max_cycles=60",
        ],
    );
    run(
        &log,
        &out("cont"),
        &[
            "continuation",
            cases.join("lee_cubic.toml").to_str().unwrap(),
            "--speeds",
            "5:9",
        ],
    );
    // A study over two keys: study.png and the heat maps.
    let spec = dir.path().join("s.toml");
    std::fs::write(
        &spec,
        "[study]\nanalysis = \"stability\"\n[set]\naero.elements = 8\n[grid]\nsection.frequency_ratio = [0.4, 0.6, 0.8]\nsection.mass_ratio = [10.0, 20.0, 100.0]\n",
    )
    .unwrap();
    let study = out("study");
    for args in [
        vec![
            "study".to_string(),
            "plan".into(),
            spec.display().to_string(),
            "--out".into(),
            study.display().to_string(),
        ],
        vec![
            "study".into(),
            "run".into(),
            study.display().to_string(),
            "--all".into(),
        ],
        vec!["study".into(), "gather".into(), study.display().to_string()],
    ] {
        let o = Command::cargo_bin("aeroflutter")
            .unwrap()
            .env("AEROFLUTTER_FIGURE_LOG", &log)
            .args(&args)
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    let text = std::fs::read_to_string(&log).unwrap();
    let mut files = Vec::new();
    let mut problems = Vec::new();
    for line in text.lines() {
        let v: serde_json::Value = serde_json::from_str(line).unwrap();
        let file = v["file"].as_str().unwrap().to_string();
        for t in v["ticks"].as_array().unwrap() {
            let t = t.as_str().unwrap();
            let negative_zero = t
                .strip_prefix('-')
                .is_some_and(|r| r.chars().all(|c| c == '0' || c == '.'));
            if negative_zero || t.ends_with('.') {
                problems.push(format!("{file}: tick label {t:?}"));
            }
        }
        for l in v["legends"].as_array().unwrap() {
            if l["points_under"] != l["fewest_possible"] {
                problems.push(format!(
                    "{file}: legend over {} points where {} would do",
                    l["points_under"], l["fewest_possible"]
                ));
            }
        }
        files.push(file);
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
    for f in [
        "history.png",
        "wake.png",
        "root_locus.png",
        "stability_damping.png",
        "theodorsen.png",
        "flutter.png",
        "damping.png",
        "lco_time.png",
        "lco_phase.png",
        "lco_spectrum.png",
        "poincare.png",
        "wake_cycle.png",
        "bifurcation_amplitude.png",
        "bifurcation_static.png",
        "amplitude_vs_preset_angle.png",
        "continuation.png",
        "floquet.png",
        "study.png",
        "heatmap_flutter_speed.png",
        "heatmap_extrapolated_flutter_speed.png",
    ] {
        assert!(
            files.iter().any(|x| x.ends_with(f)),
            "{f} not drawn (or not logged)"
        );
    }
    // Every figure with curves has a legend placed by the rule.
    let with_legends = text
        .lines()
        .filter(|l| l.contains("\"points_under\""))
        .count();
    assert!(with_legends >= 15, "{with_legends} figures with legends");
}
