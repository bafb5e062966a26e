//! Robust runs: checkpoint and resume, interruption by signals, SIGKILL at a
//! random moment, unwritable outputs, corrector policy, memory budget,
//! determinism across thread counts, and reruns of sweeps.

mod common;

use assert_cmd::Command;
use std::path::Path;
use std::time::{Duration, Instant};

fn aeroflutter() -> Command {
    Command::cargo_bin("aeroflutter").expect("binary built")
}

fn binary() -> std::path::PathBuf {
    assert_cmd::cargo::cargo_bin("aeroflutter")
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Every file under its final name is whole: TOML, JSON and CSV parse, PNG
/// and npz end where their formats say.
fn assert_whole_files(dir: &Path) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if name.starts_with('.') || p.is_dir() {
            continue; // temporary files and the cases/ cache
        }
        let bytes = std::fs::read(&p).unwrap();
        match p.extension().and_then(|x| x.to_str()) {
            Some("toml") => {
                toml::from_str::<toml::Table>(std::str::from_utf8(&bytes).unwrap())
                    .unwrap_or_else(|e| panic!("{name}: {e}"));
            }
            Some("json") => {
                serde_json::from_slice::<serde_json::Value>(&bytes)
                    .unwrap_or_else(|e| panic!("{name}: {e}"));
            }
            Some("csv") => {
                let text = std::str::from_utf8(&bytes).unwrap();
                let cols = text.lines().next().unwrap().split(',').count();
                assert!(
                    text.ends_with('\n') && text.lines().all(|l| l.split(',').count() == cols),
                    "{name} truncated"
                );
            }
            Some("png") => assert!(
                bytes.len() > 12 && &bytes[bytes.len() - 8..bytes.len() - 4] == b"IEND",
                "{name} truncated"
            ),
            Some("npz") => assert!(
                bytes.windows(4).any(|w| w == b"PK\x05\x06"),
                "{name} has no zip end record"
            ),
            _ => {}
        }
    }
}

/// With direct summation and with the multipole method (whose tree is
/// rebuilt from the restored wake).
#[test]
fn resumed_run_is_bit_identical_to_an_uninterrupted_one() {
    for method in ["direct", "fmm"] {
        let dir = tempfile::tempdir().unwrap();
        let (a, b) = (dir.path().join("a"), dir.path().join("b"));
        let wake_method = format!("aero.wake_method={method}");
        let base = [
            "simulate",
            "--quiet",
            "--set",
            "run.steps=300",
            "--set",
            "output.wake_every=40",
            "--set",
            "aero.elements=12",
            "--set",
            &wake_method,
        ];
        aeroflutter()
            .args(base)
            .arg("--out")
            .arg(&a)
            .assert()
            .success();
        aeroflutter()
            .args(base)
            .args(["--checkpoint-every", "50", "--stop-after", "170", "--out"])
            .arg(&b)
            .assert()
            .success();
        assert_eq!(json(&b.join("summary.json"))["status"], "stopped");
        assert_eq!(json(&b.join("summary.json"))["complete"], false);
        aeroflutter()
            .args(["simulate", "--quiet", "--resume"])
            .arg(&b)
            .assert()
            .success();
        for f in ["history.csv", "history.npz", "wake.csv", "wake.npz"] {
            assert_eq!(
                std::fs::read(a.join(f)).unwrap(),
                std::fs::read(b.join(f)).unwrap(),
                "{method}: {f} differs after resume"
            );
        }
        assert_eq!(json(&b.join("summary.json"))["status"], "completed");
    }
}

fn spawn_long_run(out: &Path) -> std::process::Child {
    std::process::Command::new(binary())
        .args([
            "simulate",
            "--quiet",
            "--set",
            "run.steps=200000",
            "--set",
            "aero.elements=8",
            "--checkpoint-every",
            "25",
            "--out",
        ])
        .arg(out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap()
}

fn wait_for(path: &Path) {
    let t = Instant::now();
    while !path.exists() {
        assert!(
            t.elapsed() < Duration::from_secs(60),
            "{} never appeared",
            path.display()
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[test]
fn sigkill_at_random_moments_never_leaves_a_truncated_file() {
    let dir = tempfile::tempdir().unwrap();
    // Pseudo-random delays from the clock, different each run of the test.
    let seed = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .subsec_nanos() as u64;
    for k in 0..4u64 {
        let out = dir.path().join(format!("k{k}"));
        let mut child = spawn_long_run(&out);
        wait_for(&out.join("case.resolved.toml"));
        let delay = 50 + (seed.wrapping_mul(2654435761).wrapping_add(k * 7919) % 900);
        std::thread::sleep(Duration::from_millis(delay));
        child.kill().unwrap(); // SIGKILL
        child.wait().unwrap();
        assert_whole_files(&out);
        // Whatever checkpoint survived resumes.
        if out.join("checkpoint.json").exists() {
            let step = json(&out.join("checkpoint.json"))["checkpoint"]["current"]["step"]
                .as_u64()
                .unwrap();
            aeroflutter()
                .args(["simulate", "--quiet", "--stop-after"])
                .arg((step + 5).to_string())
                .arg("--resume")
                .arg(&out)
                .assert()
                .success();
            assert_whole_files(&out);
            assert_eq!(
                json(&out.join("summary.json"))["steps_completed"]
                    .as_u64()
                    .unwrap(),
                step + 5
            );
        }
    }
}

fn interrupt_with(signal: &str) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let child = spawn_long_run(&out);
    wait_for(&out.join("checkpoint.json"));
    let status = std::process::Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let output = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(130), "{signal}: {err}");
    assert!(
        err.contains("interrupted at step") && err.contains("--resume"),
        "{err}"
    );
    let summary = json(&out.join("summary.json"));
    assert_eq!(summary["status"], "interrupted");
    assert_eq!(summary["complete"], false);
    let done = summary["steps_completed"].as_u64().unwrap();
    let rows = std::fs::read_to_string(out.join("history.csv"))
        .unwrap()
        .lines()
        .count() as u64;
    assert_eq!(rows, done + 2);
    let ck = json(&out.join("checkpoint.json"));
    assert_eq!(
        ck["checkpoint"]["current"]["step"].as_u64().unwrap(),
        done,
        "checkpoint at the interruption"
    );
    assert_whole_files(&out);
}

#[test]
fn sigint_writes_what_was_computed_and_exits_non_zero() {
    interrupt_with("-INT");
}

#[test]
fn sigterm_writes_what_was_computed_and_exits_non_zero() {
    interrupt_with("-TERM");
}

/// An output path that cannot be a directory fails before any work: bad
/// input (exit 2).
#[test]
fn an_unwritable_output_directory_is_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("a-file");
    std::fs::write(&file, "x").unwrap();
    let out = aeroflutter()
        .args(["simulate", "--quiet", "--set", "run.steps=5", "--out"])
        .arg(file.join("sub"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot create the output directory"));
    // An existing directory that cannot be written to (sysfs refuses new
    // files even to root): exit 2 as well, not 1 after the run.
    let sys = Path::new("/sys");
    if sys.is_dir() && std::fs::File::create(sys.join(".aeroflutter-probe")).is_err() {
        let out = aeroflutter()
            .args([
                "simulate",
                "--quiet",
                "--set",
                "run.steps=5",
                "--out",
                "/sys",
            ])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2));
        assert!(
            String::from_utf8_lossy(&out.stderr).contains("the output directory is not writable"),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

#[test]
fn corrector_policy_warns_or_fails() {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "simulate",
        "--quiet",
        "--set",
        "run.steps=20",
        "--set",
        "run.max_corrector_iterations=1",
    ];
    aeroflutter()
        .args(args)
        .arg("--out")
        .arg(dir.path().join("w"))
        .assert()
        .success();
    assert!(
        json(&dir.path().join("w/summary.json"))["unconverged_steps"]
            .as_u64()
            .unwrap()
            > 0
    );
    let out = aeroflutter()
        .args(args)
        .args(["--set", "run.on_corrector_failure=fail", "--out"])
        .arg(dir.path().join("f"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("corrector did not converge at step 1"),
        "{err}"
    );
    assert_eq!(
        json(&dir.path().join("f/summary.json"))["status"],
        "diverged"
    );
}

#[test]
fn a_run_beyond_the_memory_budget_is_refused_up_front() {
    let dir = tempfile::tempdir().unwrap();
    let out = aeroflutter()
        .args(["simulate", "--set", "run.steps=50000000", "--out"])
        .arg(dir.path().join("o"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("run.memory_budget_mb") && err.contains("MB"),
        "{err}"
    );
    assert!(!dir.path().join("o").exists());
}

#[test]
fn outputs_are_identical_with_one_and_two_threads() {
    let dir = tempfile::tempdir().unwrap();
    // 700 steps: the wake sums go parallel beyond about 450 vortices.
    for t in ["1", "2"] {
        aeroflutter()
            .env("RAYON_NUM_THREADS", t)
            .args([
                "simulate",
                "--quiet",
                "--set",
                "run.steps=700",
                "--set",
                "flow.preset_angle_deg=3",
                "--out",
            ])
            .arg(dir.path().join(t))
            .assert()
            .success();
    }
    for f in ["history.csv", "wake.csv"] {
        assert_eq!(
            std::fs::read(dir.path().join("1").join(f)).unwrap(),
            std::fs::read(dir.path().join("2").join(f)).unwrap(),
            "{f}"
        );
    }
}

#[test]
fn a_rerun_sweep_skips_finished_cases() {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "damping",
        "--quiet",
        "--speeds",
        "1.9,2.3",
        "--set",
        "aero.elements=8",
        "--set",
        "flutter.cycles=5",
        "--out",
    ];
    let t = Instant::now();
    aeroflutter().args(args).arg(dir.path()).assert().success();
    let first = t.elapsed();
    let cached = std::fs::read_dir(dir.path().join("cases")).unwrap().count();
    assert_eq!(cached, 2);
    let before = std::fs::read_to_string(dir.path().join("damping.csv")).unwrap();
    let t = Instant::now();
    aeroflutter().args(args).arg(dir.path()).assert().success();
    let second = t.elapsed();
    assert_eq!(
        before,
        std::fs::read_to_string(dir.path().join("damping.csv")).unwrap()
    );
    // A changed input is a different case.
    aeroflutter()
        .args(args)
        .arg(dir.path())
        .args(["--set", "section.mass_ratio=25"])
        .assert()
        .success();
    assert_eq!(
        std::fs::read_dir(dir.path().join("cases")).unwrap().count(),
        4
    );
    eprintln!("damping sweep: first run {first:?}, rerun {second:?}");
}

/// Ctrl-C in `bifurcation` keeps the finished points of an unfinished
/// branch (with the state after the last), says so and how to continue
/// (exit 130); the rerun continues from them and gives the uninterrupted
/// run's table, bit for bit.
#[test]
fn an_interrupted_bifurcation_keeps_its_points_and_continues_from_them() {
    let dir = tempfile::tempdir().unwrap();
    let args = |out: &Path| {
        let mut c = std::process::Command::new(binary());
        c.args([
            "bifurcation",
            "--quiet",
            "--no-flutter",
            "--speeds",
            "2.10:2.25:0.05",
            "--preset-angles",
            "0",
            "--direction",
            "up",
            "--set",
            "aero.elements=8",
            "--set",
            "lco.max_cycles=60",
            "--out",
        ])
        .arg(out);
        c
    };
    let whole = dir.path().join("whole");
    assert!(args(&whole).status().unwrap().success());
    let cut = dir.path().join("cut");
    let child = args(&cut)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Stop it once the first point is kept.
    let t = Instant::now();
    let kept = || {
        std::fs::read_dir(cut.join("cases")).is_ok_and(|d| {
            d.flatten()
                .any(|e| e.file_name().to_string_lossy().starts_with("branch_point-"))
        })
    };
    while !kept() {
        assert!(t.elapsed() < Duration::from_secs(120), "no point was kept");
        std::thread::sleep(Duration::from_millis(20));
    }
    let status = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let output = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(130), "{err}");
    assert!(
        err.contains("bifurcation: interrupted;")
            && err.contains("finished points kept in")
            && err.contains("rerun the same command"),
        "{err}"
    );
    // Stopped inside the branch: its points so far are kept on their own.
    assert!(!err.contains("(0 of them"), "{err}");
    assert!(!cut.join("bifurcation.csv").exists());
    assert!(args(&cut).status().unwrap().success());
    assert_eq!(
        std::fs::read(whole.join("bifurcation.csv")).unwrap(),
        std::fs::read(cut.join("bifurcation.csv")).unwrap(),
        "the continued run's table differs from the uninterrupted one"
    );
}

/// An initial pitch beyond the run's own guard is bad input naming both
/// keys (it was accepted, then "diverged at step 1").
#[test]
fn an_initial_pitch_beyond_the_guard_is_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let out = assert_cmd::Command::cargo_bin("aeroflutter")
        .unwrap()
        .args(["simulate", "--set", "initial.pitch_deg=1047", "--out"])
        .arg(dir.path().join("run"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("initial.pitch_deg") && err.contains("run.max_pitch_deg"),
        "{err}"
    );
    assert!(!dir.path().join("run").exists());
}

/// The load guard: a plate held at 16 deg shedding from its leading edge
/// with the attached flow's vortex core (0.05) and the paper's single
/// Euler step of the wake (its vortices are flung through the control
/// points) spikes, and the run says so; the default run carries no spike.
#[test]
fn load_spikes_are_counted_and_warned_of() {
    let dir = tempfile::tempdir().unwrap();
    let run = |name: &str, sets: &[&str]| {
        let out = dir.path().join(name);
        let mut c = aeroflutter();
        c.args(["simulate", "--quiet", "--set", "run.steps=300"]);
        for s in sets {
            c.args(["--set", s]);
        }
        let o = c.arg("--out").arg(&out).output().unwrap();
        assert!(o.status.success());
        (
            json(&out.join("summary.json")),
            String::from_utf8_lossy(&o.stderr).to_string(),
        )
    };
    let (spiky, err) = run(
        "spiky",
        &[
            "motion.kind=fixed",
            "flow.preset_angle_deg=16",
            "aero.leading_edge=lesp",
            "aero.core_model=lamb_oseen",
            "aero.core_radius=0.05",
            "aero.near_wake_scheme=euler",
            "aero.convection_substeps=1",
        ],
    );
    assert!(spiky["load_spikes"].as_u64().unwrap() > 0, "{spiky}");
    assert!(spiky["load_spike_first_step"].as_u64().is_some());
    assert!(spiky["load_spike_worst_ratio"].as_f64().unwrap() > 10.0);
    assert!(err.contains("load_spikes"), "{err}");
    let (calm, err) = run("calm", &[]);
    assert_eq!(calm["load_spikes"], 0);
    assert!(calm["load_spike_first_step"].is_null());
    assert!(!err.contains("load_spikes"), "{err}");
    // Ramesh et al.'s Case 3A at the default step turns by 2.9 deg a step:
    // shedding warns and names the step of a third of a degree (0.116).
    let (_, err) = run("case3a", &common::CASE_3A);
    assert!(
        err.contains("turns by up to 2.88 deg") && err.contains("aero.time_step = 0.116"),
        "{err}"
    );
}

/// Shedding's keys out of range: a negative core, a merge tolerance
/// outside (0, 1], an unknown rule for a cell's signs or one set with a
/// free far wake (the far wake is amalgamated by default with shedding,
/// so its keys apply): exit 2 naming the key, nothing written.
#[test]
fn bad_shedding_keys_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let lesp = "aero.leading_edge=lesp";
    common::refused_naming_the_key(
        dir.path(),
        &[
            (
                "simulate",
                &["--set", lesp, "--set", "aero.core_radius=-1"],
                "aero.core_radius",
            ),
            (
                "simulate",
                &["--set", lesp, "--set", "aero.amalgamate_tolerance=5"],
                "aero.amalgamate_tolerance",
            ),
            (
                "lco",
                &["--set", lesp, "--set", "aero.amalgamate_tolerance=0"],
                "aero.amalgamate_tolerance",
            ),
            (
                "simulate",
                &["--set", lesp, "--set", "aero.amalgamate_signs=mixed"],
                "aero.amalgamate_signs",
            ),
            (
                "simulate",
                &[
                    "--set",
                    "aero.far_wake=free",
                    "--set",
                    "aero.amalgamate_signs=net",
                ],
                "aero.amalgamate_signs",
            ),
        ],
        &["summary.json", "lco.json"],
    );
}
