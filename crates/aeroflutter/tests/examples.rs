//! The library's examples run and say what they should (`cargo test`
//! builds them beside the test binaries).

use std::process::Command;

fn run_example(name: &str) -> String {
    // target/<profile>/deps/examples-... -> target/<profile>/examples/<name>
    let exe = std::env::current_exe().unwrap();
    let dir = exe.parent().unwrap().parent().unwrap().join("examples");
    let path = dir.join(format!("{name}{}", std::env::consts::EXE_SUFFIX));
    if !path.exists() {
        // Built by a plain `cargo test`; a filtered one may not have.
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let mut build = Command::new(cargo);
        build.args(["build", "-p", "aeroflutter", "--example", name]);
        if dir.parent().and_then(|p| p.file_name()) == Some(std::ffi::OsStr::new("release")) {
            build.arg("--release");
        }
        assert!(build.status().unwrap().success(), "cannot build {name}");
    }
    let out = Command::new(&path)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", path.display()));
    assert!(
        out.status.success(),
        "{name}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn step_by_hand_runs_and_keeps_kelvin() {
    let text = run_example("step_by_hand");
    // "after 2000 steps: N wake vortices, total circulation X": one vortex
    // shed a step, fewer kept (the far wake amalgamated beyond 20 chords,
    // 400 semichords of travel here), and Kelvin's theorem to round-off.
    let line = text
        .lines()
        .find(|l| l.starts_with("after 2000 steps: "))
        .expect(&text);
    let words: Vec<&str> = line.split_whitespace().collect();
    let kept: usize = words[3].parse().expect(line);
    let total: f64 = words[words.len() - 1].parse().expect(line);
    assert!(kept > 100 && kept < 2000, "{line}");
    assert!(total.abs() < 1e-12, "{line}");
}

#[test]
fn flutter_search_finds_the_same_speed_both_ways() {
    let text = run_example("flutter_search");
    let line = text.lines().find(|l| l.starts_with("time:")).expect(&text);
    let pct: f64 = line
        .split(',')
        .nth(1)
        .and_then(|t| t.split_whitespace().next())
        .and_then(|v| v.parse().ok())
        .expect(line);
    assert!(pct.abs() < 0.01, "{line}");
}
