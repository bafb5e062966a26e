//! Benchmarks of the direct wake: kernel throughput (vectorised against the
//! plain scalar loop, in the same run) and whole time steps of the free
//! response at 1000, 4000 and 8000 wake vortices with 20 elements, on 1 and
//! 2 threads.
//!
//! Run with `cargo bench -p aeroflutter --bench step`.

use aeroflutter::uvlm::kernel::velocity_at_scalar;
use aeroflutter::uvlm::{Sources, VortexKernel, Wake};
use aeroflutter::{Case, Simulation};
use std::hint::black_box;
use std::time::Instant;

/// A wake-like sheet of `n` vortices behind a 20-element plate, oldest first.
fn synthetic_wake(n: usize) -> Wake {
    let mut w = Wake::with_capacity(n + 64);
    for i in 0..n {
        let k = (n - 1 - i) as f64; // distance behind the edge, in steps
        w.push(
            20.25 + k,
            2.0 * (0.05 * k).sin() * (1.0 + 0.002 * k),
            1e-3 * (0.05 * k).cos(),
        );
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

fn kernel_throughput() {
    println!("## Kernel: wake self-induction, pairs per second (one thread)");
    println!("| N | core | vectorised | scalar loop | ratio |");
    println!("|---|---|---|---|---|");
    for n in [1000usize, 4000, 16000] {
        let w = synthetic_wake(n);
        let s = w.sources();
        for kernel in [
            VortexKernel {
                model: aeroflutter::uvlm::CoreModel::LambOseen,
                radius: 0.05,
            },
            VortexKernel {
                model: aeroflutter::uvlm::CoreModel::Algebraic,
                radius: 0.05,
            },
        ] {
            let targets = n.min(4000);
            let pairs = (targets * n) as f64;
            let tv = best(3, || {
                let mut acc = 0.0;
                for i in 0..targets {
                    let (u, v) = kernel.velocity_at(w.x[i], w.y[i], s);
                    acc += u + v;
                }
                black_box(acc);
            });
            let ts = best(3, || {
                let mut acc = 0.0;
                for i in 0..targets {
                    let (u, v) = velocity_at_scalar(&kernel, w.x[i], w.y[i], Sources { ..s });
                    acc += u + v;
                }
                black_box(acc);
            });
            println!(
                "| {n} | {:?} | {:.3e} | {:.3e} | {:.2} |",
                kernel.model,
                pairs / tv,
                pairs / ts,
                ts / tv
            );
        }
    }
}

fn steps_per_second() {
    println!();
    println!("## Free-response steps per second (Table 1, 20 elements, direct wake)");
    println!("| wake vortices | 1 thread | 2 threads | speed-up |");
    println!("|---|---|---|---|");
    for n in [1000usize, 4000, 8000] {
        let mut rates = Vec::new();
        for threads in [1usize, 2] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let rate = pool.install(|| {
                let mut case = Case::table1();
                case.steps = 1_000_000;
                let mut sim = Simulation::new(case).unwrap();
                for _ in 0..8 {
                    sim.step().unwrap();
                }
                sim.replace_wake(synthetic_wake(n));
                let steps = 20;
                let t = best(1, || {
                    for _ in 0..steps {
                        black_box(sim.step().unwrap());
                    }
                });
                steps as f64 / t
            });
            rates.push(rate);
        }
        println!(
            "| {n} | {:.1} | {:.1} | {:.2} |",
            rates[0],
            rates[1],
            rates[1] / rates[0]
        );
    }
}

fn main() {
    // `cargo bench` passes `--bench`; any other argument filters nothing here.
    println!("# aeroflutter direct-wake benchmark");
    kernel_throughput();
    steps_per_second();
}
