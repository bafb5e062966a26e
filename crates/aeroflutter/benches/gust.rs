//! The cost of a gust against the same run without one, measured in one
//! run (the runs interleaved, best of three each):
//!
//! ```text
//! cargo bench -p aeroflutter --bench gust
//! ```
//!
//! The gust is a few operations per control point and bound vortex, and
//! with `convect_wake` one per wake vortex.

use aeroflutter::aero::gust::{Gust, GustShape};
use aeroflutter::{Case, Simulation};
use std::time::Instant;

fn time_run(case: &Case) -> f64 {
    let mut sim = Simulation::new(case.clone()).unwrap();
    let t = Instant::now();
    for _ in 0..case.steps {
        sim.step().unwrap();
    }
    t.elapsed().as_secs_f64()
}

fn main() {
    println!("# aeroflutter gust benchmark (one run; best of 3, interleaved)");
    println!("| gust | 3000 steps without (s) | with (s) | with / without |");
    println!("|---|---|---|---|");
    let mut base = Case::table1();
    base.reduced_velocity = 1.67;
    base.steps = 3000;
    let n = base.aero.elements as f64;
    for (name, shape, convect) in [
        (
            "1-cosine, 10 chords, frozen wake",
            GustShape::OneMinusCosine { length: 10.0 * n },
            false,
        ),
        (
            "1-cosine, 10 chords, convected wake",
            GustShape::OneMinusCosine { length: 10.0 * n },
            true,
        ),
        (
            "von Karman, frozen wake",
            GustShape::VonKarman(std::sync::Arc::new(
                aeroflutter::aero::turbulence::von_karman(
                    10.0 * n,
                    3000.0 + 2.0 * n,
                    1,
                    2.0 * aeroflutter::aero::turbulence::MAX_REDUCED_FREQUENCY / n,
                ),
            )),
            false,
        ),
        (
            "von Karman, convected wake",
            GustShape::VonKarman(std::sync::Arc::new(
                aeroflutter::aero::turbulence::von_karman(
                    10.0 * n,
                    3000.0 + 2.0 * n,
                    1,
                    2.0 * aeroflutter::aero::turbulence::MAX_REDUCED_FREQUENCY / n,
                ),
            )),
            true,
        ),
    ] {
        let mut gusty = base.clone();
        gusty.gust = Gust {
            shape,
            amplitude: 1e-3,
            arrival: 200.0,
            convect_wake: convect,
        };
        let (mut without, mut with) = (f64::INFINITY, f64::INFINITY);
        for _ in 0..3 {
            without = without.min(time_run(&base));
            with = with.min(time_run(&gusty));
        }
        println!(
            "| {name} | {without:.3} | {with:.3} | {:.3} |",
            with / without
        );
    }
}
