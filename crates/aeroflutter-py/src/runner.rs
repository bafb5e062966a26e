//! Long calls: the job runs on a worker thread without the GIL while the
//! calling thread waits, checks for signals every 50 ms (Ctrl-C stops the
//! job at its next time step through [`aeroflutter::cancel`] and raises
//! `KeyboardInterrupt`) and passes the progress to a Python callback.

use aeroflutter::jobs::Progress;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Condvar, Mutex};
use std::time::Duration;

/// Progress counters the worker fills and the calling thread reads.
#[derive(Default)]
pub struct Counters {
    total: AtomicU64,
    done: AtomicU64,
    message: Mutex<String>,
}

impl Progress for Counters {
    fn set_total(&self, total: u64) {
        self.total.store(total, Ordering::Relaxed);
    }
    fn advance(&self, n: u64) {
        self.done.fetch_add(n, Ordering::Relaxed);
    }
    fn message(&self, text: &str) {
        if let Ok(mut m) = self.message.lock() {
            text.clone_into(&mut m);
        }
    }
}

impl Counters {
    fn report(&self, callback: &Bound<'_, PyAny>) {
        let message = self.message.lock().map(|m| m.clone()).unwrap_or_default();
        // A failing progress callback must not stop the job.
        let _ = callback.call1((
            self.done.load(Ordering::Relaxed),
            self.total.load(Ordering::Relaxed),
            message,
        ));
    }
}

/// Runs `job` without the GIL and returns its result; `progress`, if
/// given, is called as `progress(done, total, message)` from the calling
/// thread.
pub fn blocking<R: Send>(
    py: Python<'_>,
    progress: Option<&Bound<'_, PyAny>>,
    job: impl FnOnce(&Counters) -> R + Send,
) -> PyResult<R> {
    let counters = Counters::default();
    let done = (Mutex::new(false), Condvar::new());
    std::thread::scope(|scope| {
        let counters = &counters;
        let done = &done;
        let worker = scope.spawn(move || {
            let r = job(counters);
            if let Ok(mut d) = done.0.lock() {
                *d = true;
            }
            done.1.notify_all();
            r
        });
        let mut interrupted: Option<PyErr> = None;
        loop {
            let finished = py.detach(|| match done.0.lock() {
                Ok(d) => done
                    .1
                    .wait_timeout_while(d, Duration::from_millis(50), |d| !*d)
                    .map(|(d, _)| *d)
                    .unwrap_or(true),
                Err(_) => true,
            });
            if interrupted.is_none()
                && let Err(e) = py.check_signals()
            {
                aeroflutter::cancel::request();
                interrupted = Some(e);
            }
            if let Some(cb) = progress {
                counters.report(cb);
            }
            if finished || worker.is_finished() {
                break;
            }
        }
        let result = py.detach(|| worker.join());
        if let Some(e) = interrupted {
            aeroflutter::cancel::clear();
            return Err(e);
        }
        result.map_err(|_| {
            pyo3::exceptions::PyRuntimeError::new_err("aeroflutter: the computation panicked")
        })
    })
}
