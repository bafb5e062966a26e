//! Benchmarks of the wake, in one run: direct-kernel throughput (the plain
//! scalar loop, per-target vectorised sums and the symmetric kernel, on 1
//! and 2 threads) and the time of a whole free-response step (20 elements)
//! against the wake size, direct and FMM, with log-log slopes and the
//! crossover.
//!
//! Run with `cargo bench -p aeroflutter --bench step` (`STEP_BENCH=kernel`
//! or `STEP_BENCH=steps` for one part).

use aeroflutter::aero::lattice::kernel::velocity_at_scalar;
use aeroflutter::aero::lattice::{CoreModel, Sources, VortexKernel, Wake, WakeMethod};
use aeroflutter::{Case, Simulation};
use std::hint::black_box;
use std::time::Instant;

/// A wake-like sheet of `n` vortices behind a 20-element plate, oldest
/// first: one vortex per unit step, a wave of amplitude 2 elements, and a
/// rolled-up vortex every tenth (the same local structure at every `n`, so
/// that times against `n` measure the method and not the geometry).
fn synthetic_wake(n: usize) -> Wake {
    let mut w = Wake::with_capacity(n + 64);
    for i in 0..n {
        let k = (n - 1 - i) as f64; // distance behind the edge, in steps
        let (mut x, mut y) = (20.25 + k, 2.0 * (0.05 * k).sin());
        if i % 10 == 0 {
            let t = 0.07 * i as f64;
            x += 0.3 * t.cos();
            y += 0.3 * t.sin();
        }
        w.push(x, y, 1e-3 * (0.05 * k).cos());
    }
    w
}

/// Best of `repeats` timings of `f`, in seconds.
fn best(repeats: usize, mut f: impl FnMut()) -> f64 {
    (0..repeats)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

fn on_threads<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

fn lamb_oseen() -> VortexKernel {
    VortexKernel {
        model: CoreModel::LambOseen,
        radius: 0.05,
    }
}

/// Seconds for the whole self-induction of `w` (N^2 ordered pairs) by
/// per-target sums (`add_velocities`) and by the symmetric kernel.
fn self_induction_times(kernel: &VortexKernel, w: &Wake, repeats: usize) -> (f64, f64) {
    let n = w.len();
    let (mut u, mut v) = (vec![0.0; n], vec![0.0; n]);
    let per_target = best(repeats, || {
        kernel.add_velocities(&w.x, &w.y, w.sources(), &mut u, &mut v);
        black_box(&u);
    });
    let symmetric = best(repeats, || {
        kernel.add_self_velocities(&w.x, &w.y, &w.gamma, &mut u, &mut v);
        black_box(&u);
    });
    (per_target, symmetric)
}

fn kernel_throughput() {
    println!("## Direct kernel: wake self-induction, ordered pairs (N^2) per second");
    println!(
        "| N | core | scalar loop, 1 thread | vectorised, 1 thread | symmetric, 1 thread | symmetric, 2 threads | vectorised / scalar | symmetric / scalar | second core |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for n in [1000usize, 4000, 16000] {
        let w = synthetic_wake(n);
        let s = w.sources();
        for kernel in [
            lamb_oseen(),
            VortexKernel {
                model: CoreModel::Algebraic,
                radius: 0.05,
            },
        ] {
            // The scalar loop on a subset of targets (it is slow).
            let targets = n.min(2000);
            let ts = best(2, || {
                let mut acc = 0.0;
                for i in 0..targets {
                    let (u, v) = velocity_at_scalar(&kernel, w.x[i], w.y[i], Sources { ..s });
                    acc += u + v;
                }
                black_box(acc);
            }) * (n as f64 / targets as f64);
            let repeats = if n > 4000 { 3 } else { 10 };
            let (tv, t1) = on_threads(1, || self_induction_times(&kernel, &w, repeats));
            let (_, t2) = on_threads(2, || self_induction_times(&kernel, &w, repeats));
            let pairs = (n * n) as f64;
            println!(
                "| {n} | {:?} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {:.2} | {:.2} | {:.2} |",
                kernel.model,
                pairs / ts,
                pairs / tv,
                pairs / t1,
                pairs / t2,
                ts / tv,
                ts / t1,
                t1 / t2
            );
        }
    }
}

/// Seconds per free-response step (Table 1, 20 elements) with a wake of
/// `n` vortices summed by `method`, on `threads` threads.
fn step_time(n: usize, method: WakeMethod, threads: usize) -> f64 {
    // Two threads: the global pool, from the main thread, as the command
    // line runs (inside a pool's worker the step's team stands down).
    let run = |f: &(dyn Fn() -> f64 + Sync)| {
        if threads == 2 && rayon::current_num_threads() == 2 {
            f()
        } else {
            on_threads(threads, f)
        }
    };
    run(&|| {
        let mut case = Case::table1();
        case.steps = 1_000_000;
        case.aero.wake_method = method;
        let mut sim = Simulation::new(case).unwrap();
        for _ in 0..8 {
            sim.step().unwrap();
        }
        sim.replace_wake(synthetic_wake(n));
        // A few steps to warm up, then the best of three short runs.
        let steps = (2_000_000 / n).clamp(2, 40);
        for _ in 0..2 {
            black_box(sim.step().unwrap());
        }
        best(3, || {
            for _ in 0..steps {
                black_box(sim.step().unwrap());
            }
        }) / steps as f64
    })
}

fn step_times() {
    println!();
    println!(
        "## Time per free-response step (Table 1, 20 elements, Lamb-Oseen core, FMM order 24)"
    );
    println!(
        "| wake vortices | direct, 1 thread (ms) | direct, 2 threads (ms) | FMM, 1 thread (ms) | FMM, 2 threads (ms) | direct / FMM (2 threads) |"
    );
    println!("|---|---|---|---|---|---|");
    let mut fmm2 = Vec::new();
    let mut direct2 = Vec::new();
    for n in [
        250usize, 500, 1000, 2000, 4000, 10_000, 16_000, 32_000, 100_000,
    ] {
        let direct = (n <= 32000).then(|| {
            (
                step_time(n, WakeMethod::Direct, 1),
                step_time(n, WakeMethod::Direct, 2),
            )
        });
        let (f1, f2) = (
            step_time(n, WakeMethod::Fmm, 1),
            step_time(n, WakeMethod::Fmm, 2),
        );
        fmm2.push((n, f2));
        let cell = |t: Option<f64>| t.map_or("-".to_string(), |t| format!("{:.3}", 1e3 * t));
        if let Some((_, d2)) = direct {
            direct2.push((n, d2));
        }
        println!(
            "| {n} | {} | {} | {:.3} | {:.3} | {} |",
            cell(direct.map(|d| d.0)),
            cell(direct.map(|d| d.1)),
            1e3 * f1,
            1e3 * f2,
            direct.map_or("-".to_string(), |d| format!("{:.2}", d.1 / f2))
        );
    }
    let slope =
        |a: (usize, f64), b: (usize, f64)| (b.1 / a.1).ln() / (b.0 as f64 / a.0 as f64).ln();
    let at = |v: &[(usize, f64)], n: usize| v.iter().copied().find(|p| p.0 == n).unwrap();
    println!();
    println!(
        "log-log slopes (2 threads): direct 4000 -> 32000: {:.2}; FMM 1000 -> 10000: {:.2}, 10000 -> 100000: {:.2}",
        slope(at(&direct2, 4000), at(&direct2, 32000)),
        slope(at(&fmm2, 1000), at(&fmm2, 10_000)),
        slope(at(&fmm2, 10_000), at(&fmm2, 100_000)),
    );
    let (t10, t100) = (at(&fmm2, 10_000), at(&fmm2, 100_000));
    println!(
        "FMM step t(1e5) / t(1e4) = {:.2} (slope {:.2})",
        t100.1 / t10.1,
        slope(t10, t100)
    );
    let cross = direct2
        .iter()
        .zip(&fmm2)
        .find(|(d, f)| f.1 < d.1)
        .map(|(d, _)| d.0);
    println!("smallest wake measured with the FMM step faster than direct (2 threads): {cross:?}");
}

/// Whole steps with the default wake method (`auto`) at the sizes of the
/// free response's first thousands of steps, on 2 and 1 threads: the
/// table compared before and after a change (run the same bench on both
/// builds, interleaved).
fn auto_step_times() {
    println!();
    println!("## Time per free-response step, wake_method = auto (Table 1, 20 elements)");
    println!("| wake vortices | 2 threads (ms) | 1 thread (ms) | second core |");
    println!("|---|---|---|---|");
    for n in [500usize, 1000, 2000, 4000] {
        let (t2, t1) = (
            step_time(n, WakeMethod::Auto, 2),
            step_time(n, WakeMethod::Auto, 1),
        );
        println!(
            "| {n} | {:.3} | {:.3} | {:.2} |",
            1e3 * t2,
            1e3 * t1,
            t1 / t2
        );
    }
}

fn main() {
    // `STEP_BENCH=kernel`, `=steps` or `=auto` runs one part only.
    let part = std::env::var("STEP_BENCH").unwrap_or_default();
    println!("# aeroflutter wake benchmark (one run)");
    if part.is_empty() || part == "kernel" {
        kernel_throughput();
    }
    if part.is_empty() || part == "steps" {
        step_times();
    }
    if part.is_empty() || part == "auto" {
        auto_step_times();
    }
}
