//! Helpers shared by the command-line tests.
#![allow(dead_code)]

use assert_cmd::Command;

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
