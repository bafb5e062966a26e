//! Two threads for the small parallel sections of one time step.
//!
//! Below a few thousand wake vortices each parallel section of a step
//! lasts tens of microseconds, less than it takes a sleeping rayon worker
//! to wake up (measured: a 2000-step run went from 0.66 s to 0.8-1.0 s
//! when its sections were handed to rayon). The team is one helper thread
//! that spins between sections for a short while (so that the next
//! section of the same step finds it awake) and parks after that.
//!
//! [`join`] runs two closures, one on the caller and one on the helper,
//! and returns when both are done. The work is split by the caller in a
//! fixed way, so the results do not depend on whether the helper took its
//! half: with one rayon thread (`RAYON_NUM_THREADS=1`), while another
//! caller holds the helper, or when the helper cannot be started, both
//! halves run on the caller, in order. Inside a rayon worker (a parallel
//! sweep, whose other workers hold the other cores) the halves also run on
//! the caller.

use std::cell::UnsafeCell;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicBool, AtomicU8, AtomicUsize, Ordering};
use std::thread::Thread;
use std::time::{Duration, Instant};

/// How long the helper spins for the next section before it parks.
const SPIN: Duration = Duration::from_micros(300);

const IDLE: u8 = 0;
const POSTED: u8 = 1;
const DONE: u8 = 2;

/// A job handed to the helper: a type-erased `FnOnce` behind a pointer to
/// the caller's stack, valid until the caller sees `DONE` (it waits for
/// that before returning, even when its own half panics).
struct Job {
    call: unsafe fn(*mut ()),
    data: *mut (),
}

struct Team {
    /// Held by the caller that owns the helper for one `join`.
    busy: AtomicBool,
    state: AtomicU8,
    /// Whether the helper is parked (and must be unparked).
    parked: AtomicBool,
    job: UnsafeCell<Option<Job>>,
    /// A panic of the helper's half, re-raised on the caller.
    panic: UnsafeCell<Option<Box<dyn std::any::Any + Send>>>,
    helper: OnceLock<Option<Thread>>,
}

// SAFETY: `job` and `panic` are only touched by the caller that holds
// `busy` (before posting and after `DONE`) and by the helper between
// `POSTED` and `DONE`; the state transitions order those accesses.
unsafe impl Sync for Team {}

static TEAM: Team = Team {
    busy: AtomicBool::new(false),
    state: AtomicU8::new(IDLE),
    parked: AtomicBool::new(false),
    job: UnsafeCell::new(None),
    panic: UnsafeCell::new(None),
    helper: OnceLock::new(),
};

fn helper() -> Option<&'static Thread> {
    TEAM.helper
        .get_or_init(|| {
            std::thread::Builder::new()
                .name("aeroflutter-team".into())
                .spawn(helper_loop)
                .ok()
                .map(|h| h.thread().clone())
        })
        .as_ref()
}

fn helper_loop() {
    loop {
        let since = Instant::now();
        while TEAM.state.load(Ordering::Acquire) != POSTED {
            if since.elapsed() > SPIN {
                TEAM.parked.store(true, Ordering::SeqCst);
                if TEAM.state.load(Ordering::SeqCst) != POSTED {
                    std::thread::park();
                }
                TEAM.parked.store(false, Ordering::SeqCst);
            } else {
                std::hint::spin_loop();
            }
        }
        // SAFETY: between POSTED and DONE the helper owns `job` and `panic`.
        let job = unsafe { (*TEAM.job.get()).take() };
        if let Some(job) = job {
            // SAFETY: the caller keeps `data` alive until DONE.
            let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| unsafe {
                (job.call)(job.data);
            }));
            if let Err(p) = result {
                // SAFETY: as above.
                unsafe { *TEAM.panic.get() = Some(p) };
            }
        }
        TEAM.state.store(DONE, Ordering::Release);
    }
}

/// Waits for the helper's half in `Drop`, so that the caller's stack (which
/// the job points into) outlives the job even if the caller's half panics.
struct Wait;

impl Drop for Wait {
    fn drop(&mut self) {
        while TEAM.state.load(Ordering::Acquire) != DONE {
            std::hint::spin_loop();
        }
        TEAM.state.store(IDLE, Ordering::Release);
        TEAM.busy.store(false, Ordering::Release);
    }
}

/// Runs `a` on the calling thread and `b` on the helper (or both here, `a`
/// first, when the helper is not available), returning when both are done.
pub fn join<A: FnOnce(), B: FnOnce() + Send>(a: A, b: B) {
    // Inside a rayon worker the other cores are rayon's already (parallel
    // sweeps run one simulation per worker): no helper there.
    let available = rayon::current_num_threads() > 1
        && rayon::current_thread_index().is_none()
        && TEAM
            .busy
            .compare_exchange(false, true, Ordering::Acquire, Ordering::Relaxed)
            .is_ok();
    let Some(thread) = available.then(helper).flatten() else {
        if available {
            TEAM.busy.store(false, Ordering::Release);
        }
        a();
        b();
        return;
    };
    let mut b = Some(b);
    unsafe fn call<B: FnOnce()>(data: *mut ()) {
        // SAFETY: `data` points to the caller's `Option<B>`, alive until DONE.
        let b = unsafe { &mut *(data as *mut Option<B>) };
        if let Some(f) = b.take() {
            f();
        }
    }
    // SAFETY: the caller holds `busy` and the helper is idle: nobody else
    // touches `job` until the state says POSTED.
    unsafe {
        *TEAM.job.get() = Some(Job {
            call: call::<B>,
            data: &mut b as *mut Option<B> as *mut (),
        });
    }
    TEAM.state.store(POSTED, Ordering::SeqCst);
    if TEAM.parked.load(Ordering::SeqCst) {
        thread.unpark();
    }
    let wait = Wait;
    a();
    drop(wait);
    // SAFETY: after DONE (seen in `Wait`) the caller owns `panic` again.
    if let Some(p) = unsafe { (*TEAM.panic.get()).take() } {
        std::panic::resume_unwind(p);
    }
}

/// Runs `f(0)`, ..., `f(count - 1)` on the team's two threads, each
/// thread taking the next index when it is free (so uneven pieces still
/// keep both busy), and returns the results in index order. Each result is
/// `f`'s alone: neither its bits nor its place depend on which thread
/// computed it, or on whether the helper took part.
pub fn share<R: Send>(count: usize, f: impl Fn(usize) -> R + Sync) -> Vec<R> {
    let next = AtomicUsize::new(0);
    let take = || {
        let mut mine = Vec::new();
        loop {
            let k = next.fetch_add(1, Ordering::Relaxed);
            if k >= count {
                return mine;
            }
            mine.push((k, f(k)));
        }
    };
    let (mut first, mut second) = (Vec::new(), Vec::new());
    if count > 1 {
        join(|| first = take(), || second = take());
    } else {
        first = take();
    }
    let mut slots: Vec<Option<R>> = (0..count).map(|_| None).collect();
    for (k, r) in first.into_iter().chain(second) {
        slots[k] = Some(r);
    }
    slots
        .into_iter()
        .map(|r| r.expect("every index was taken once"))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_halves_run_and_see_their_own_data() {
        for k in 0..2000 {
            let (mut x, mut y) = (vec![0usize; 100], vec![0usize; 100]);
            join(
                || x.iter_mut().for_each(|v| *v = k),
                || y.iter_mut().for_each(|v| *v = k + 1),
            );
            assert!(x.iter().all(|&v| v == k) && y.iter().all(|&v| v == k + 1));
            if k % 500 == 0 {
                // Let the helper park now and then.
                std::thread::sleep(Duration::from_millis(2));
            }
        }
    }

    #[test]
    fn shared_pieces_come_back_in_order_whoever_ran_them() {
        for count in [0usize, 1, 2, 7, 64] {
            // Uneven pieces: the later ones take longer.
            let out = share(count, |k| (0..k * 1000).fold(k as u64, |a, b| a ^ b as u64));
            let want: Vec<u64> = (0..count)
                .map(|k| (0..k * 1000).fold(k as u64, |a, b| a ^ b as u64))
                .collect();
            assert_eq!(out, want);
        }
    }

    #[test]
    fn concurrent_callers_fall_back_to_running_both_halves() {
        std::thread::scope(|s| {
            for t in 0..4 {
                s.spawn(move || {
                    for k in 0..500 {
                        let (mut a, mut b) = (0, 0);
                        join(|| a = k + t, || b = k * t);
                        assert_eq!((a, b), (k + t, k * t));
                    }
                });
            }
        });
    }

    #[test]
    fn a_panic_in_the_helpers_half_reaches_the_caller() {
        let r = std::panic::catch_unwind(|| join(|| (), || panic!("helper half")));
        assert!(r.is_err());
        // The team still works afterwards.
        let mut x = 0;
        join(|| (), || x = 3);
        assert_eq!(x, 3);
    }
}
