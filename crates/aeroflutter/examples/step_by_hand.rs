//! A run stepped by hand: the library's `Simulation` advanced one time
//! step at a time, the caller deciding what to record.
//!
//! ```text
//! cargo run --release -p aeroflutter --example step_by_hand
//! ```

use aeroflutter::{Case, Simulation};

fn main() {
    // The paper's Table 1 section at V = 2.1, just above flutter, with 10
    // elements to keep it quick; the other settings are the defaults.
    let mut case = Case::table1();
    case.reduced_velocity = 2.1;
    case.aero.elements = 10;
    case.steps = 2000;
    let mut sim = Simulation::new(case.clone()).expect("a valid case");
    for w in sim.warnings() {
        eprintln!("warning: {w}");
    }
    let b = case.semichord();
    println!("    step   s = Ut/b   h / b        alpha [rad]   cl");
    for _ in 0..case.steps {
        let r = sim.step().expect("the run stays bounded");
        if r.step.is_multiple_of(250) {
            println!(
                "{:>8}   {:>8.1}   {:+.4e}   {:+.4e}   {:+.4e}",
                r.step,
                r.time / b,
                r.h / b,
                r.alpha,
                r.cl
            );
        }
    }
    let last = sim.current();
    // Kelvin's theorem: bound plus wake circulation stays zero.
    assert!(last.total_circulation.abs() < 1e-10);
    println!(
        "after {} steps: {} wake vortices, total circulation {:.1e}",
        last.step,
        sim.wake().len(),
        last.total_circulation
    );
}
