//! Results of finished sweep cases, kept in `OUT/cases/` so that a rerun
//! of the same sweep (after an interruption or a crash) skips them.
//!
//! A case's key is a 64-bit FNV-1a hash of a JSON description of
//! everything it depends on (the resolved case file and the case's own
//! parameters); its result is stored as `cases/<kind>-<key>.json`, written
//! atomically, so a file under that name is always whole.

use crate::output;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Stored results read back so far by this process.
static REUSED: AtomicUsize = AtomicUsize::new(0);

/// How many stored results this process has read back so far (a command
/// reports the difference over its run).
pub fn reused() -> usize {
    REUSED.load(Ordering::Relaxed)
}

/// `OUT/cases/` as the library's store of finished cases.
pub struct FileStore<'a>(pub &'a Path);

impl aeroflutter::jobs::Store for FileStore<'_> {
    fn load(&self, kind: &str, key: &str) -> Option<String> {
        let text = std::fs::read_to_string(path(self.0, kind, key)).ok()?;
        REUSED.fetch_add(1, Ordering::Relaxed);
        Some(text)
    }
    fn store(&self, kind: &str, key: &str, text: &str) {
        let p = path(self.0, kind, key);
        if let Some(dir) = p.parent()
            && std::fs::create_dir_all(dir).is_ok()
        {
            let _ = output::write_atomic(&p, text.as_bytes());
        }
    }
}

fn path(out: &Path, kind: &str, key: &str) -> PathBuf {
    out.join("cases").join(format!("{kind}-{key}.json"))
}
