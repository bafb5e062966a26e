//! Results of finished sweep cases, kept in `OUT/cases/` so that a rerun
//! of the same sweep (after an interruption or a crash) skips them.
//!
//! A case's key is a 64-bit FNV-1a hash of a JSON description of
//! everything it depends on (the resolved case file and the case's own
//! parameters); its result is stored as `cases/<kind>-<key>.json`, written
//! atomically, so a file under that name is always whole.

use crate::output;
use serde::Serialize;
use serde::de::DeserializeOwned;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Stored results read back so far by this process.
static REUSED: AtomicUsize = AtomicUsize::new(0);

/// How many stored results this process has read back so far (a command
/// reports the difference over its run).
pub fn reused() -> usize {
    REUSED.load(Ordering::Relaxed)
}

/// The key of a case.
pub fn key(description: &impl Serialize) -> String {
    let text = serde_json::to_string(description).unwrap_or_default();
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}

fn path(out: &Path, kind: &str, key: &str) -> PathBuf {
    out.join("cases").join(format!("{kind}-{key}.json"))
}

/// A stored result, if there is a readable one.
pub fn load<T: DeserializeOwned>(out: &Path, kind: &str, key: &str) -> Option<T> {
    let text = std::fs::read_to_string(path(out, kind, key)).ok()?;
    let value = serde_json::from_str(&text).ok()?;
    REUSED.fetch_add(1, Ordering::Relaxed);
    Some(value)
}

/// Stores a result (best effort: a failure only costs a recomputation).
pub fn store<T: Serialize>(out: &Path, kind: &str, key: &str, value: &T) {
    let p = path(out, kind, key);
    if let Some(dir) = p.parent()
        && std::fs::create_dir_all(dir).is_ok()
        && let Ok(text) = serde_json::to_string(value)
    {
        let _ = output::write_atomic(&p, text.as_bytes());
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn keys_are_stable_and_distinguish_inputs() {
        assert_eq!(super::key(&(1.0, "a")), super::key(&(1.0, "a")));
        assert_ne!(super::key(&(1.0, "a")), super::key(&(1.0000001, "a")));
    }
}
