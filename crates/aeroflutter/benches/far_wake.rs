//! The cost of a step against the step, with the free far wake and with
//! the far wake amalgamated (`aero.far_wake = "amalgamate"`), in one run:
//! the limit cycle of `paper/fig14_lco.toml` (V = 2.90, 4 deg, pitch of
//! about 1 rad, its wake rolled up) and the calm decaying response of the
//! default case at V = 2.0, 8000 steps each.
//!
//! Prints the mean time per step in windows of 500 steps and the wake's
//! size, and writes every step's time to `target/far_wake_steps.csv`
//! (columns `case,far_wake,step,wake_vortices,step_time_s`). Run with
//! `cargo bench -p aeroflutter --bench far_wake` (`FAR_WAKE_STEPS=n` for
//! another length).

use aeroflutter::aero::lattice::{Amalgamation, FarWake};
use aeroflutter::{Case, Simulation};
use std::io::Write;
use std::time::Instant;

/// The limit cycle's case: Table 1 at V = 2.90, preset angle 4 degrees.
fn limit_cycle() -> Case {
    let mut case = Case::table1();
    case.reduced_velocity = 2.90;
    case.preset_angle = 4f64.to_radians();
    case.max_pitch = 179f64.to_radians();
    case
}

/// The calm case: Table 1 at V = 2.0 (a decaying response).
fn calm() -> Case {
    Case::table1()
}

/// Each step's time (s) and the wake's size after it.
fn run(mut case: Case, far_wake: FarWake, steps: usize) -> Vec<(usize, f64)> {
    case.steps = steps;
    case.aero.far_wake = far_wake;
    let mut sim = Simulation::new(case).expect("a valid case");
    (0..steps)
        .map(|_| {
            let t = Instant::now();
            sim.step().expect("the step runs");
            let dt = t.elapsed().as_secs_f64();
            (sim.lattice().map_or(0, |a| a.wake().len()), dt)
        })
        .collect()
}

fn main() {
    let steps: usize = std::env::var("FAR_WAKE_STEPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(8000);
    let amalgamate = FarWake::Amalgamate(Amalgamation {
        beyond_chords: 20.0,
        tolerance: 0.1,
        ..Amalgamation::DEFAULT
    });
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../target/far_wake_steps.csv"
    );
    let mut csv = std::fs::File::create(path).expect("target/ is writable");
    writeln!(csv, "case,far_wake,step,wake_vortices,step_time_s").unwrap();
    println!("# time per step (ms), mean over windows of 500 steps; wake size at the window's end");
    let mut totals = Vec::new();
    for (name, case) in [("limit_cycle", limit_cycle()), ("calm", calm())] {
        for (label, far) in [("free", FarWake::Free), ("amalgamate", amalgamate)] {
            let times = run(case.clone(), far, steps);
            let total: f64 = times.iter().map(|t| t.1).sum();
            totals.push((name, label, total));
            print!("{name:>11} {label:>10}:");
            for w in times.chunks(500) {
                let mean = w.iter().map(|t| t.1).sum::<f64>() / w.len() as f64;
                print!(" {:.2}({})", 1e3 * mean, w.last().unwrap().0);
            }
            println!();
            for (k, (m, t)) in times.iter().enumerate() {
                writeln!(csv, "{name},{label},{},{m},{t:.6e}", k + 1).unwrap();
            }
        }
    }
    println!("# totals over {steps} steps");
    for (name, label, total) in &totals {
        println!("{name:>11} {label:>10}: {total:.2} s");
    }
    let get = |n: &str, l: &str| {
        totals
            .iter()
            .find(|t| t.0 == n && t.1 == l)
            .map_or(f64::NAN, |t| t.2)
    };
    println!(
        "limit cycle / calm: free {:.2}, amalgamated {:.2}; amalgamated / free: limit cycle {:.3}, calm {:.3}",
        get("limit_cycle", "free") / get("calm", "free"),
        get("limit_cycle", "amalgamate") / get("calm", "amalgamate"),
        get("limit_cycle", "amalgamate") / get("limit_cycle", "free"),
        get("calm", "amalgamate") / get("calm", "free"),
    );
}
