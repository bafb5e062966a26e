//! Study overheads, in one run: a 100-point `theodorsen` study run by
//! `aeroflutter study run --all` on one and on two cores, against the
//! analysis alone (the library call, in this process) for the same points.
//!
//!     cargo bench -p aeroflutter-cli --bench study
//!
//! Builds the binary first (`cargo build --release -p aeroflutter-cli`).

use std::path::PathBuf;
use std::process::Command;
use std::time::Instant;

fn binary() -> PathBuf {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let status = Command::new(env!("CARGO"))
        .args(["build", "--release", "-p", "aeroflutter-cli", "--quiet"])
        .current_dir(&root)
        .status()
        .expect("cargo build");
    assert!(status.success());
    root.join("target/release/aeroflutter")
}

fn main() {
    let exe = binary();
    let tmp = std::env::temp_dir().join(format!("aeroflutter-study-bench-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    std::fs::create_dir_all(&tmp).unwrap();
    let study = tmp.join("s.toml");
    std::fs::write(
        &study,
        "[study]\nanalysis = \"theodorsen\"\n[grid]\nsection.frequency_ratio = \"0.1:1.0:0.1\"\nsection.mass_ratio = \"10:100:10\"\n",
    )
    .unwrap();
    // The analysis alone, in this process, for the same 100 sections.
    let mut sections = Vec::new();
    for w in 1..=10 {
        for m in 1..=10 {
            sections.push((0.1 * w as f64, 10.0 * m as f64));
        }
    }
    let t = Instant::now();
    for &(w, m) in &sections {
        let r = aeroflutter::config::load_text(
            None,
            &[
                format!("section.frequency_ratio={w}"),
                format!("section.mass_ratio={m}"),
            ],
        )
        .unwrap();
        std::hint::black_box(aeroflutter::jobs::theodorsen::theodorsen(&r));
    }
    let alone = t.elapsed().as_secs_f64();
    let mut walls = Vec::new();
    for jobs in ["1", "2"] {
        let dir = tmp.join(format!("d{jobs}"));
        let t = Instant::now();
        let plan = Command::new(&exe)
            .args(["study", "plan"])
            .arg(&study)
            .arg("--out")
            .arg(&dir)
            .arg("--quiet")
            .status()
            .unwrap();
        assert!(plan.success());
        let planned = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let run = Command::new(&exe)
            .args(["study", "run"])
            .arg(&dir)
            .args(["--all", "--quiet", "--jobs", jobs])
            .status()
            .unwrap();
        assert!(run.success());
        let ran = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let gather = Command::new(&exe)
            .args(["study", "gather"])
            .arg(&dir)
            .arg("--quiet")
            .status()
            .unwrap();
        assert!(gather.success());
        let gathered = t.elapsed().as_secs_f64();
        walls.push((jobs, planned, ran, gathered));
    }
    println!("100-point theodorsen study (frequency ratio x mass ratio):");
    println!(
        "  the analysis alone, in-process, 1 thread: {:.3} s ({:.1} ms a point)",
        alone,
        10.0 * alone
    );
    for (jobs, planned, ran, gathered) in &walls {
        println!(
            "  --jobs {jobs}: plan {planned:.3} s, run {ran:.3} s, gather {gathered:.3} s, total {:.3} s",
            planned + ran + gathered
        );
    }
    let one = walls[0].2;
    println!(
        "  overhead per point beyond the analysis (one core): {:.1} ms",
        10.0 * (one - alone)
    );
    println!("  two cores against one: {:.2}x", one / walls[1].2);
    let _ = std::fs::remove_dir_all(&tmp);
}
