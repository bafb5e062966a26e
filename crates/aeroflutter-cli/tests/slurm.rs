//! `aeroflutter study submit` on a real single-node Slurm. These tests
//! need the test cluster (`scripts/slurm.sh up`, which `scripts/test.sh`
//! starts, with `MaxArraySize = 4`): they are ignored by a plain `cargo
//! test` and run by `scripts/test.sh` with `--ignored`, which fails loudly
//! without a cluster.

use assert_cmd::Command;
use std::path::Path;
use std::time::{Duration, Instant};

fn aeroflutter() -> Command {
    Command::cargo_bin("aeroflutter").unwrap()
}

fn cluster() {
    let conf = std::env::var("SLURM_CONF")
        .expect("SLURM_CONF is not set: start the test cluster with scripts/slurm.sh up DIR");
    assert!(Path::new(&conf).exists(), "{conf} missing");
    let out = std::process::Command::new("sinfo")
        .args(["-h", "-o", "%T"])
        .output()
        .expect("sinfo");
    let state = String::from_utf8_lossy(&out.stdout).trim().to_string();
    assert!(
        state == "idle" || state == "mixed" || state == "allocated",
        "the test cluster's node is {state:?}"
    );
}

fn job_ids(dir: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(dir.join("slurm/jobs.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| j["job_id"].as_str().unwrap().to_string())
        .collect()
}

fn queued(ids: &[String]) -> usize {
    let out = std::process::Command::new("squeue")
        .args(["-h", "-r", "-o", "%i", "-j", &ids.join(",")])
        .output()
        .unwrap();
    String::from_utf8_lossy(&out.stdout).lines().count()
}

/// Waits until none of the study's jobs is queued or running.
fn wait_for(dir: &Path, timeout: Duration) {
    let ids = job_ids(dir);
    let start = Instant::now();
    while queued(&ids) > 0 {
        assert!(
            start.elapsed() < timeout,
            "jobs {ids:?} still queued after {timeout:?}"
        );
        std::thread::sleep(Duration::from_millis(300));
    }
}

fn plan(text: &str, tmp: &Path, name: &str) -> std::path::PathBuf {
    let s = tmp.join(format!("{name}.toml"));
    std::fs::write(&s, text).unwrap();
    let dir = tmp.join(name);
    aeroflutter()
        .args(["study", "plan"])
        .arg(&s)
        .arg("--out")
        .arg(&dir)
        .arg("--quiet")
        .assert()
        .success();
    dir
}

fn step(dir: &Path, args: &[&str]) -> std::process::Output {
    aeroflutter()
        .args(["study", args[0]])
        .arg(dir)
        .args(&args[1..])
        .output()
        .unwrap()
}

const SIX: &str = r#"
[study]
analysis = "flutter"
method = "eigen"

[set]
aero.elements = 10

[grid]
section.frequency_ratio = [0.4, 0.8]
flow.preset_angle_deg = [0.0, 3.0, 6.0]
"#;

/// Six points as an array of three tasks (chunk 2), gathered: the same
/// table, byte for byte, as the same study run locally.
#[test]
#[ignore = "needs the test cluster: scripts/test.sh"]
fn an_array_study_equals_the_local_run() {
    cluster();
    let tmp = tempfile::tempdir().unwrap();
    let (slurm, local) = (
        plan(SIX, tmp.path(), "slurm"),
        plan(SIX, tmp.path(), "local"),
    );
    let out = step(
        &slurm,
        &["submit", "--slurm", "--chunk", "2", "--max-parallel", "2"],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let script = std::fs::read_to_string(slurm.join("slurm/array.sbatch")).unwrap();
    assert!(script.contains("#SBATCH --array=0-2%2"), "{script}");
    assert_eq!(job_ids(&slurm).len(), 1);
    wait_for(&slurm, Duration::from_secs(180));
    assert!(step(&slurm, &["status"]).status.success());
    assert!(step(&slurm, &["gather"]).status.success());
    assert!(step(&local, &["run", "--all"]).status.success());
    assert!(step(&local, &["gather"]).status.success());
    let a = std::fs::read(slurm.join("results.csv")).unwrap();
    assert_eq!(a, std::fs::read(local.join("results.csv")).unwrap());
    assert_eq!(String::from_utf8(a).unwrap().matches(",done,").count(), 6);
    // One log pair per task.
    let logs = std::fs::read_dir(slurm.join("slurm/logs")).unwrap().count();
    assert_eq!(logs, 6);
}

/// A task cancelled mid-run (scancel) leaves its finished points whole;
/// the study resubmitted completes without recomputing them.
#[test]
#[ignore = "needs the test cluster: scripts/test.sh"]
fn a_cancelled_study_resubmitted_completes_without_recomputing() {
    cluster();
    let tmp = tempfile::tempdir().unwrap();
    let text = r#"
[study]
analysis = "simulate"

[set]
run.steps = 4000

[grid]
flow.reduced_velocity = [1.9, 2.0, 2.05, 2.1]
"#;
    let dir = plan(text, tmp.path(), "cancel");
    // Two tasks of two points, one at a time: the first is cancelled
    // while it computes its second point.
    let out = step(
        &dir,
        &["submit", "--slurm", "--chunk", "2", "--max-parallel", "1"],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let first = job_ids(&dir);
    let start = Instant::now();
    while !dir.join("points/0/result.json").exists() {
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "point 0 never finished"
        );
        std::thread::sleep(Duration::from_millis(100));
    }
    let scancel = std::process::Command::new("scancel")
        .args(&first)
        .status()
        .unwrap();
    assert!(scancel.success());
    wait_for(&dir, Duration::from_secs(60));
    let finished: Vec<(usize, Vec<u8>)> = (0..4)
        .filter_map(|i| {
            std::fs::read(dir.join(format!("points/{i}/result.json")))
                .ok()
                .map(|b| (i, b))
        })
        .collect();
    assert!(
        !finished.is_empty() && finished.len() < 4,
        "{}",
        finished.len()
    );
    assert!(!step(&dir, &["status"]).status.success());
    // Resubmitted: only the tasks with missing points go.
    let out = step(&dir, &["submit", "--slurm", "--chunk", "2"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    wait_for(&dir, Duration::from_secs(180));
    assert!(step(&dir, &["status"]).status.success());
    for (i, bytes) in &finished {
        assert_eq!(
            bytes,
            &std::fs::read(dir.join(format!("points/{i}/result.json"))).unwrap(),
            "point {i} was recomputed"
        );
    }
    assert!(step(&dir, &["gather"]).status.success());
}

/// Ten one-point tasks against the test cluster's MaxArraySize = 4: three
/// arrays (4, 4, 2), each task at its offset; every point done.
#[test]
#[ignore = "needs the test cluster: scripts/test.sh"]
fn arrays_are_split_above_max_array_size() {
    cluster();
    let tmp = tempfile::tempdir().unwrap();
    let text = r#"
[study]
analysis = "theodorsen"

[grid]
section.frequency_ratio = "0.1:1.0:0.1"
"#;
    let dir = plan(text, tmp.path(), "split");
    let out = step(&dir, &["submit", "--slurm"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("slurm/jobs.json")).unwrap())
            .unwrap();
    assert_eq!(v["max_array_size"], 4);
    let jobs = v["jobs"].as_array().unwrap();
    let shape: Vec<(u64, usize)> = jobs
        .iter()
        .map(|j| {
            (
                j["offset"].as_u64().unwrap(),
                j["tasks"].as_array().unwrap().len(),
            )
        })
        .collect();
    assert_eq!(shape, [(0, 4), (4, 4), (8, 2)]);
    wait_for(&dir, Duration::from_secs(180));
    assert!(step(&dir, &["status"]).status.success());
    assert!(step(&dir, &["gather"]).status.success());
    let local = plan(text, tmp.path(), "split-local");
    assert!(step(&local, &["run", "--all"]).status.success());
    assert!(step(&local, &["gather"]).status.success());
    assert_eq!(
        std::fs::read(dir.join("results.csv")).unwrap(),
        std::fs::read(local.join("results.csv")).unwrap()
    );
}
