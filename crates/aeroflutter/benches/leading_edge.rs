//! The cost of leading-edge shedding (`aero.leading_edge = "lesp"`)
//! against the attached run of the same steps, measured in one run:
//!
//! ```text
//! cargo bench -p aeroflutter --bench leading_edge
//! ```
//!
//! A shedding step adds one vortex at each edge, so the wake grows about
//! twice as fast; the bound solve gains a 2 x 2 system.

use aeroflutter::aero::lattice::LeadingEdge;
use aeroflutter::{Case, Motion, Simulation};
use std::time::Instant;

/// Seconds for `steps` steps of `case`, and the wake at the end.
fn time_run(case: &Case, steps: usize) -> (f64, usize) {
    let mut sim = Simulation::new(case.clone()).unwrap();
    let t = Instant::now();
    for _ in 0..steps {
        sim.step().unwrap();
    }
    (t.elapsed().as_secs_f64(), sim.wake().len())
}

fn main() {
    println!("# aeroflutter leading-edge shedding benchmark (one run)");
    println!("| case | steps | attached (s) | wake | lesp (s) | wake | shedding / attached |");
    println!("|---|---|---|---|---|---|---|");
    let mut held = Case::table1();
    held.motion = Motion::Fixed;
    held.preset_angle = 20f64.to_radians();
    let mut free = Case::table1();
    free.preset_angle = 4f64.to_radians();
    free.reduced_velocity = 2.21;
    free.max_pitch = 179f64.to_radians();
    for (name, mut case) in [
        ("plate held at 20 deg", held),
        ("Table 1 section, 4 deg, V = 2.21", free),
    ] {
        let steps = 3000;
        case.steps = steps;
        case.aero.core.radius = 0.5;
        case.aero.wake_length = 60.0;
        let (ta, wa) = time_run(&case, steps);
        case.aero.leading_edge = LeadingEdge::Lesp { critical: 0.19 };
        let (tl, wl) = time_run(&case, steps);
        println!(
            "| {name} | {steps} | {ta:.2} | {wa} | {tl:.2} | {wl} | {:.2} |",
            tl / ta
        );
    }
}
