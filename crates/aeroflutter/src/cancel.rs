//! Cancellation of long runs from outside (Ctrl-C, a Python
//! `KeyboardInterrupt`).
//!
//! An interrupt signal belongs to the whole process, and so does this flag:
//! once [`request`] is called, every [`crate::Simulation::step`] returns
//! [`crate::SimulationError::Interrupted`] *before* changing anything, so a
//! simulation stays usable and continues bit for bit after [`clear`]. Every
//! analysis (flutter searches, sweeps, limit cycles) is made of such steps
//! and stops within one step of the request.

use std::sync::atomic::{AtomicBool, Ordering};

static REQUESTED: AtomicBool = AtomicBool::new(false);

/// Asks every running simulation of the process to stop at its next step.
pub fn request() {
    REQUESTED.store(true, Ordering::SeqCst);
}

/// Withdraws the request (call it once the interrupted work has returned).
pub fn clear() {
    REQUESTED.store(false, Ordering::SeqCst);
}

/// Whether a stop has been requested.
pub fn requested() -> bool {
    REQUESTED.load(Ordering::Relaxed)
}
