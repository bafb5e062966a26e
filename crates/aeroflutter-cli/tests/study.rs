//! `aeroflutter study`: planning, local runs (all, chunked, resumed),
//! failures, gathering, and bad input. (The Slurm tests are in
//! `slurm.rs`.)

use assert_cmd::Command;
use std::path::Path;

fn aeroflutter() -> Command {
    Command::cargo_bin("aeroflutter").unwrap()
}

fn write_study(dir: &Path, name: &str, text: &str) -> std::path::PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn plan(study: &Path, out: &Path) -> assert_cmd::assert::Assert {
    aeroflutter()
        .args(["study", "plan"])
        .arg(study)
        .arg("--out")
        .arg(out)
        .arg("--quiet")
        .assert()
}

fn study(args: &[&str], dir: &Path) -> assert_cmd::assert::Assert {
    aeroflutter()
        .args(["study", args[0]])
        .arg(dir)
        .args(&args[1..])
        .arg("--quiet")
        .assert()
}

const THEODORSEN: &str = r#"
[study]
analysis = "theodorsen"

[grid]
section.frequency_ratio = "0.2:1.2:0.2"
"#;

fn csv_column(text: &str, name: &str) -> Vec<String> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let j = header.iter().position(|h| *h == name).unwrap();
    lines
        .map(|l| l.split(',').nth(j).unwrap().to_string())
        .collect()
}

/// A six-point Theodorsen study: each flutter speed equals the one
/// `aeroflutter theodorsen` gives for that frequency ratio on its own,
/// and 0.6 gives the classical value.
#[test]
fn a_study_gathers_what_each_analysis_gives_alone() {
    let tmp = tempfile::tempdir().unwrap();
    let s = write_study(tmp.path(), "s.toml", THEODORSEN);
    let dir = tmp.path().join("d");
    plan(&s, &dir).success();
    let plan_json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("plan.json")).unwrap()).unwrap();
    assert_eq!(plan_json["points"].as_array().unwrap().len(), 6);
    assert_eq!(
        std::fs::read_to_string(dir.join("study.toml")).unwrap(),
        THEODORSEN
    );
    study(&["run", "--all"], &dir).success();
    study(&["status"], &dir).success();
    study(&["gather"], &dir).success();
    let csv = std::fs::read_to_string(dir.join("results.csv")).unwrap();
    // The grid's key first, then the headline in its fixed order.
    assert_eq!(
        csv.lines().next().unwrap(),
        "index,section.frequency_ratio,status,flutter_speed,reduced_frequency,flutter_frequency,pk_flutter_speed"
    );
    let ratios = csv_column(&csv, "section.frequency_ratio");
    let speeds = csv_column(&csv, "flutter_speed");
    assert_eq!(ratios, ["0.2", "0.4", "0.6", "0.8", "1.0", "1.2"]);
    for (w, v) in ratios.iter().zip(&speeds) {
        let out = aeroflutter()
            .args(["theodorsen", "--json", "--set"])
            .arg(format!("section.frequency_ratio={w}"))
            .arg("--out")
            .arg(tmp.path().join("t"))
            .output()
            .unwrap();
        let alone: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(
            v.parse::<f64>().unwrap(),
            alone["flutter_speed"].as_f64().unwrap(),
            "{w}"
        );
    }
    let at_06: f64 = speeds[2].parse().unwrap();
    assert!((at_06 - 2.0907).abs() < 1e-4, "{at_06}");
    assert!(dir.join("study.png").exists());
    let result: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("points/2/result.json")).unwrap())
            .unwrap();
    assert_eq!(result["overrides"]["section.frequency_ratio"], 0.6);
    assert!(dir.join("points/2/theodorsen.json").exists());
    assert!(dir.join("points/2/case.toml").exists());
}

/// Chunks run in any order give the same table, byte for byte, as one
/// run of all points; a second run skips every finished point.
#[test]
fn chunks_resume_and_skip_finished_points() {
    let tmp = tempfile::tempdir().unwrap();
    let text = r#"
[study]
analysis = "flutter"
method = "eigen"

[set]
aero.elements = 10

[grid]
section.frequency_ratio = [0.4, 0.6]
flow.preset_angle_deg = [0.0, 4.0, 8.0]
"#;
    let s = write_study(tmp.path(), "s.toml", text);
    let (all, chunked) = (tmp.path().join("all"), tmp.path().join("chunked"));
    plan(&s, &all).success();
    plan(&s, &chunked).success();
    study(&["run", "--all", "--jobs", "2"], &all).success();
    for i in ["2", "0", "1"] {
        study(&["run", "--index", i, "--chunk", "2"], &chunked).success();
    }
    study(&["gather"], &all).success();
    study(&["gather"], &chunked).success();
    let a = std::fs::read(all.join("results.csv")).unwrap();
    assert_eq!(a, std::fs::read(chunked.join("results.csv")).unwrap());
    let text = String::from_utf8(a).unwrap();
    assert_eq!(text.lines().count(), 7);
    // The grid's keys, the status, the answer and its error bar first,
    // elements_needed among them.
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    assert_eq!(
        header[..11],
        [
            "index",
            "section.frequency_ratio",
            "flow.preset_angle_deg",
            "status",
            "method",
            "flutter_speed",
            "flutter_frequency",
            "extrapolated_flutter_speed",
            "estimated_error",
            "observed_order",
            "converged"
        ]
    );
    assert_eq!(header[11], "elements_needed", "{header:?}");
    // The preset angle varies fastest; V_F rises with it at each ratio.
    let v: Vec<f64> = csv_column(&text, "flutter_speed")
        .iter()
        .map(|x| x.parse().unwrap())
        .collect();
    assert!(
        v[0] < v[1] && v[1] < v[2] && v[3] < v[4] && v[4] < v[5],
        "{v:?}"
    );
    // A rerun computes nothing and leaves every result as it was.
    let before = std::fs::read(all.join("points/3/result.json")).unwrap();
    let out = aeroflutter()
        .args(["study", "run"])
        .arg(&all)
        .arg("--all")
        .output()
        .unwrap();
    assert!(out.status.success());
    assert!(
        String::from_utf8_lossy(&out.stdout).contains("0 computed, 6 already done"),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert_eq!(
        before,
        std::fs::read(all.join("points/3/result.json")).unwrap()
    );
    assert!(heat_maps(&all) > 0);
    // An index past the last chunk is bad input.
    study(&["run", "--index", "3", "--chunk", "2"], &chunked).code(2);
}

fn heat_maps(dir: &Path) -> usize {
    std::fs::read_dir(dir)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .file_name()
                .to_string_lossy()
                .starts_with("heatmap_")
        })
        .count()
}

/// A point that fails at run time writes error.json; the others finish;
/// status and gather exit 1 and still write the table.
#[test]
fn failed_points_are_recorded_and_the_study_goes_on() {
    let tmp = tempfile::tempdir().unwrap();
    let text = r#"
[study]
analysis = "simulate"

[set]
aero.elements = 10
run.steps = 600
run.max_pitch_deg = 2.0

[grid]
flow.reduced_velocity = [1.8, 3.5]
"#;
    let s = write_study(tmp.path(), "s.toml", text);
    let dir = tmp.path().join("d");
    plan(&s, &dir).success();
    study(&["run", "--all"], &dir).code(1);
    let error: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("points/1/error.json")).unwrap())
            .unwrap();
    assert_eq!(error["exit_code"], 1);
    assert!(
        error["message"].as_str().unwrap().contains("diverged"),
        "{error}"
    );
    assert!(dir.join("points/0/result.json").exists());
    study(&["status"], &dir).code(1);
    study(&["gather"], &dir).code(1);
    let csv = std::fs::read_to_string(dir.join("results.csv")).unwrap();
    assert_eq!(csv_column(&csv, "status"), ["done", "failed"]);
    assert_eq!(csv_column(&csv, "trend")[0], "decaying");
}

/// Bad studies: exit 2 naming the point and the key, nothing written or
/// overwritten.
#[test]
fn bad_studies_are_refused_before_anything_runs() {
    let tmp = tempfile::tempdir().unwrap();
    let cases = [
        (
            "[study]\nanalysis = \"theodorsen\"\n[grid]\nsection.frequncy_ratio = [0.2, 0.4]\n",
            "did you mean `section.frequency_ratio`",
        ),
        ("[study]\nanalysis = \"theodorsen\"\n", "the grid is empty"),
        (
            "[study]\nanalysis = \"theodorsen\"\n[grid]\nsection.frequency_ratio = \"0.2:1.0:0\"\n",
            "the step is 0",
        ),
        (
            "[study]\nanalysis = \"theodorsen\"\n[grid]\nsection.frequency_ratio = \"1.0:0.2:0.1\"\n",
            "wrong sign",
        ),
        (
            "[study]\nanalysis = \"theodorsen\"\n[grid]\nsection.mass_ratio = [10.0, -1.0]\n",
            "point 1 (section.mass_ratio = -1.0)",
        ),
        (
            "[study]\nanalysis = \"theodorsen\"\n[grid]\nsection.mass_ratio = []\n",
            "the list is empty",
        ),
        (
            "[study]\nanalysis = \"flutter\"\nmethod = \"fast\"\n[grid]\nsection.mass_ratio = [10.0]\n",
            "study.method",
        ),
        (
            "[study]\nanalysis = \"theodorsen\"\nspeeds = [2.0]\n[grid]\nsection.mass_ratio = [10.0]\n",
            "study.speeds: not an option of theodorsen",
        ),
        (
            "[study]\nanalysis = \"theodorsen\"\n[zip]\nsection.mass_ratio = [10.0, 20.0]\nsection.elastic_axis = [-0.4]\n",
            "equally many",
        ),
        (
            "[study]\nanalysis = \"wobble\"\n[grid]\nsection.mass_ratio = [10.0]\n",
            "study.analysis",
        ),
    ];
    for (i, (text, needle)) in cases.iter().enumerate() {
        let s = write_study(tmp.path(), &format!("bad{i}.toml"), text);
        let dir = tmp.path().join(format!("bad{i}"));
        let out = aeroflutter()
            .args(["study", "plan"])
            .arg(&s)
            .arg("--out")
            .arg(&dir)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{text}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{text}: {err}");
        assert!(!dir.exists(), "{text}: something was written");
    }
    // A different study into a planned directory: refused, plan unchanged.
    let good = write_study(tmp.path(), "good.toml", THEODORSEN);
    let dir = tmp.path().join("planned");
    plan(&good, &dir).success();
    let before = std::fs::read(dir.join("plan.json")).unwrap();
    let other = write_study(
        tmp.path(),
        "other.toml",
        &THEODORSEN.replace("0.2:1.2:0.2", "0.2:1.0:0.2"),
    );
    let out = aeroflutter()
        .args(["study", "plan"])
        .arg(&other)
        .arg("--out")
        .arg(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("different study"));
    assert_eq!(before, std::fs::read(dir.join("plan.json")).unwrap());
    // The same study again is accepted and changes nothing.
    plan(&good, &dir).success();
    assert_eq!(before, std::fs::read(dir.join("plan.json")).unwrap());
    // Running a directory that is not a study.
    study(&["run", "--all"], &tmp.path().join("nothing")).code(2);
}

/// `submit --dry-run` writes the array script (split at the cluster's
/// MaxArraySize, 1001 without a cluster) and submits nothing.
#[test]
fn submit_dry_run_writes_the_array_script() {
    let tmp = tempfile::tempdir().unwrap();
    let s = write_study(tmp.path(), "s.toml", THEODORSEN);
    let dir = tmp.path().join("d");
    plan(&s, &dir).success();
    let out = aeroflutter()
        .args(["study", "submit"])
        .arg(&dir)
        .args([
            "--slurm",
            "--dry-run",
            "--chunk",
            "4",
            "--max-parallel",
            "3",
            "--time",
            "00:10:00",
            "--partition",
            "short",
            "--sbatch-arg=--mem=1G",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let script = std::fs::read_to_string(dir.join("slurm/array.sbatch")).unwrap();
    for line in [
        "#SBATCH --array=0-1%3",
        "#SBATCH --partition=short",
        "#SBATCH --time=00:10:00",
        "#SBATCH --mem=1G",
        "--chunk 4",
        "%A_%a.out",
        "%A_%a.err",
    ] {
        assert!(script.contains(line), "{line} not in\n{script}");
    }
    assert!(!dir.join("slurm/jobs.json").exists());
    assert!(script.contains("#SBATCH --cpus-per-task=1"), "{script}");
    assert!(script.contains("must be on a file system"), "{script}");
    // The defaults; a binary found through PATH; a warning for a binary
    // under the home directory (here: HOME set to the binary's folder).
    let exe = assert_cmd::cargo::cargo_bin("aeroflutter");
    let out = aeroflutter()
        .args(["study", "submit"])
        .arg(&dir)
        .args([
            "--slurm",
            "--dry-run",
            "--binary",
            "aeroflutter",
            "--cpus-per-task",
            "2",
        ])
        .env("HOME", exe.parent().unwrap())
        .output()
        .unwrap();
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("for 6 tasks of 1 point each"));
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let script = std::fs::read_to_string(dir.join("slurm/array.sbatch")).unwrap();
    for line in [
        "#SBATCH --time=01:00:00",
        "#SBATCH --cpus-per-task=2",
        "exec aeroflutter study run",
    ] {
        assert!(script.contains(line), "{line} not in\n{script}");
    }
    let out = aeroflutter()
        .args(["study", "submit"])
        .arg(&dir)
        .args(["--slurm", "--dry-run"])
        .env("HOME", exe.parent().unwrap())
        .output()
        .unwrap();
    assert!(out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("under the home directory") && stderr.contains("--binary"),
        "{stderr}"
    );
    let bad = aeroflutter()
        .args(["study", "submit"])
        .arg(&dir)
        .args(["--slurm", "--dry-run", "--time", "ten minutes"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
}

/// A study over `aero.leading_edge`: the key takes its string values, and
/// `results.csv` carries the trust columns of each run (the largest LESP,
/// whether the flow stayed attached, the steps that shed, the far-wake
/// rule).
#[test]
fn a_study_over_the_leading_edge_model() {
    let tmp = tempfile::tempdir().unwrap();
    let text = r#"
[study]
analysis = "simulate"

[set]
aero.elements = 10
aero.core_radius = 0.5
run.steps = 100
motion.kind = "fixed"
flow.preset_angle_deg = 20.0

[grid]
aero.leading_edge = ["attached", "lesp"]
"#;
    let s = write_study(tmp.path(), "s.toml", text);
    let dir = tmp.path().join("d");
    plan(&s, &dir).success();
    study(&["run", "--all"], &dir).success();
    study(&["gather"], &dir).success();
    let csv = std::fs::read_to_string(dir.join("results.csv")).unwrap();
    assert_eq!(csv_column(&csv, "aero.leading_edge"), ["attached", "lesp"]);
    assert_eq!(csv_column(&csv, "attached_flow_valid"), ["false", "false"]);
    assert_eq!(csv_column(&csv, "far_wake"), ["amalgamate", "amalgamate"]);
    let shed = csv_column(&csv, "leading_edge_shedding_steps");
    assert_eq!(shed[0], "0");
    assert!(shed[1].parse::<u32>().unwrap() > 90, "{shed:?}");
    let lesp: Vec<f64> = csv_column(&csv, "lesp_max")
        .iter()
        .map(|v| v.parse().unwrap())
        .collect();
    assert!(lesp[0] > 0.3 && (lesp[1] - 0.19).abs() < 1e-12, "{lesp:?}");
}

/// `harvester.load` is a grid key like any other, and the limit cycles'
/// mean power and voltage amplitude reach `results.csv`; a smaller load
/// (a longer time constant) on Lee's section gives less power at this
/// frequency (the closed-form optimum is beta = w, about 0.55).
#[test]
fn a_study_over_the_harvesters_load() {
    let tmp = tempfile::tempdir().unwrap();
    let text = r#"
[study]
analysis = "lco"

[set]
aero.model = "wagner"
section.mass_ratio = 100.0
section.frequency_ratio = 0.2
section.elastic_axis = -0.5
section.cg_offset = 0.25
structure.pitch_cubic = 3.0
flow.reduced_velocity = 7.5
harvester.dof = "plunge"
harvester.coupling = 0.05

[grid]
harvester.load = [0.05, 0.5]
"#;
    let s = write_study(tmp.path(), "s.toml", text);
    let dir = tmp.path().join("d");
    plan(&s, &dir).success();
    study(&["run", "--all"], &dir).success();
    study(&["gather"], &dir).success();
    let csv = std::fs::read_to_string(dir.join("results.csv")).unwrap();
    assert_eq!(csv_column(&csv, "harvester.load"), ["0.05", "0.5"]);
    let power: Vec<f64> = csv_column(&csv, "mean_power")
        .iter()
        .map(|v| v.parse().unwrap())
        .collect();
    assert!(power[0] > 0.0 && power[1] > 2.0 * power[0], "{power:?}");
    assert_eq!(csv_column(&csv, "voltage_amplitude").len(), 2);
}

/// A warning printed while a study runs names its point: the index and
/// the overrides (a quoted dotted key in the grid, valid TOML, accepted).
#[test]
fn warnings_during_a_study_name_their_point() {
    let tmp = tempfile::tempdir().unwrap();
    let s = write_study(
        tmp.path(),
        "s.toml",
        "[study]\nanalysis = \"simulate\"\n[set]\nrun.steps = 300\naero.elements = 8\n[grid]\n\"flow.preset_angle_deg\" = [0.0, 14.0]\n",
    );
    let dir = tmp.path().join("d");
    plan(&s, &dir).success();
    let out = aeroflutter()
        .args(["study", "run"])
        .arg(&dir)
        .arg("--all")
        .output()
        .unwrap();
    assert!(out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("warning: study point 1 (flow.preset_angle_deg = 14.0): simulate: the leading edge would separate"),
        "{stderr}"
    );
    assert!(!stderr.contains("study point 0"), "{stderr}");
}
