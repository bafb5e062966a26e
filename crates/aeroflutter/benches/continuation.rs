//! The cost of a branch of limit cycles by continuation in the Wagner
//! model (Lee's section, hardening and softening pitch springs), per 100
//! orbits, and against settling one cycle by time marching; and the
//! vortex lattice's orbit at the paper's V = 2.21, 4 deg from rest by
//! shooting against the `lco` command's settle from rest, in one run:
//!
//! ```text
//! cargo bench -p aeroflutter --bench continuation
//! ```

use aeroflutter::analysis::lco::SettleOptions;
use aeroflutter::continuation::lattice::{
    LatticeOrbit, LatticeShooting, LatticeShootingOptions, Pin,
};
use aeroflutter::continuation::{ContinuationOptions, continue_from_hopf};
use aeroflutter::linear::{LinearOptions, eigen_flutter};
use aeroflutter::{AeroModel, Case, Section, Simulation};
use std::time::Instant;

fn lee(cubic: f64, quintic: f64) -> Case {
    let mut case = Case::table1();
    case.section = Section::LEE;
    case.aero_model = AeroModel::Wagner;
    case.springs.pitch_cubic = cubic;
    case.springs.pitch_quintic = quintic;
    case
}

/// The V = 2.21 orbit of `case` by shooting with `options`, its guess
/// marched from rest to a cycle settled to `settle`: the seconds, the
/// orbit, the steps run, those of the march and those at half the elements
/// (the march's start).
fn shoot_from_rest(
    case: &Case,
    options: LatticeShootingOptions,
    settle: f64,
) -> (f64, LatticeOrbit, usize, usize, usize) {
    let t = Instant::now();
    let mut s = LatticeShooting::new(case, options, case.aero.time_step).unwrap();
    let guess = s
        .march_to_cycle(s.wake_vortices() + 1, settle, 0.82, 400_000)
        .unwrap();
    let march_steps = s.steps_run();
    let orbit = s.shoot(&guess, Pin::Speed(2.21)).unwrap();
    (
        t.elapsed().as_secs_f64(),
        orbit,
        s.steps_run(),
        march_steps,
        s.coarse_steps_run(),
    )
}

fn main() {
    println!("# aeroflutter continuation benchmark (Wagner model, one run, best of 3)");
    println!(
        "| case | orbits | events | branch (s) | per 100 orbits (s) | marching 100 periods at 1.2 V_F (s) |"
    );
    println!("|---|---|---|---|---|---|");
    for (name, case) in [
        ("Lee, cubic 3", lee(3.0, 0.0)),
        ("Lee, cubic -400, quintic 240000", lee(-400.0, 240000.0)),
    ] {
        let f = eigen_flutter(&case, &LinearOptions::default()).unwrap();
        let mut options = ContinuationOptions::default();
        options.branch.speeds = (0.5 * f.flutter_speed, 2.0 * f.flutter_speed);
        let mut best = f64::INFINITY;
        let mut last = None;
        for _ in 0..3 {
            let t = Instant::now();
            let c = continue_from_hopf(
                &case,
                f.flutter_speed,
                f.flutter_frequency,
                &options,
                &mut |_| {},
            )
            .unwrap();
            best = best.min(t.elapsed().as_secs_f64());
            last = Some(c);
        }
        let c = last.unwrap();
        let orbits: usize = c.branches.iter().map(|b| b.points.len()).sum();
        let events: usize = c.branches.iter().map(|b| b.events.len()).sum();
        // Marching: 100 periods of the cycle at 1.2 V_F (Hamming's scheme
        // at the case's time step), about what a settle from rest takes.
        let mut m = case.clone();
        m.reduced_velocity = 1.2 * f.flutter_speed;
        let w_alpha = 2.0 / (m.aero.elements as f64 * m.reduced_velocity);
        let period = 2.0 * std::f64::consts::PI / (0.58 * w_alpha);
        m.steps = (100.0 * period / m.aero.time_step) as usize;
        let mut sim = Simulation::new(m.clone()).unwrap();
        let t = Instant::now();
        for _ in 0..m.steps {
            sim.step().unwrap();
        }
        let march = t.elapsed().as_secs_f64();
        println!(
            "| {name} | {orbits} | {events} | {best:.3} | {:.3} | {march:.3} |",
            100.0 * best / orbits as f64
        );
    }
    println!();
    println!("# the vortex lattice: V = 2.21, 4 deg, from rest (one run each)");
    println!(
        "| elements | lco settle (the default: whole wake, far part amalgamated; s) | steps | shooting (free 1.5 chords, frozen beyond, 30 kept and continued; s) | steps (march + map) | lco / shooting |"
    );
    println!("|---|---|---|---|---|---|");
    for elements in [10, 20] {
        let mut case = Case::table1();
        case.aero.elements = elements;
        case.reduced_velocity = 2.21;
        case.preset_angle = 4f64.to_radians();
        // `lco`'s default march: every vortex kept, the far wake merged.
        let marched = case.clone();
        let t = Instant::now();
        let (cycle, _) =
            aeroflutter::sweep::limit_cycle(&marched, &SettleOptions::default(), 40.0).unwrap();
        let lco = t.elapsed().as_secs_f64();
        let (shooting, orbit, steps, march_steps, coarse_steps) =
            shoot_from_rest(&case, LatticeShootingOptions::default(), 0.02);
        // Closed to 1e-5 (a hundredth of lco's settle tolerance), with
        // multipliers.
        let loose_options = LatticeShootingOptions {
            tolerance: 1e-5,
            ..LatticeShootingOptions::default()
        };
        let (loose_time, loose, loose_steps, _, _) = shoot_from_rest(&case, loose_options, 0.02);
        // To the accuracy lco's settle claims (1e-4), without multipliers.
        let quick_options = LatticeShootingOptions {
            tolerance: 1e-4,
            multiplier_periods: 0,
            ..LatticeShootingOptions::default()
        };
        let (quick_time, quick, quick_steps, _, _) = shoot_from_rest(&case, quick_options, 0.05);
        // The same orbit with multipliers, the iterates not combined.
        let plain_options = LatticeShootingOptions {
            anderson: false,
            ..LatticeShootingOptions::default()
        };
        let (plain_time, plain, plain_steps, _, _) = shoot_from_rest(&case, plain_options, 0.02);
        println!(
            "| {elements} | {lco:.3} | {} | {shooting:.3} | {} ({march_steps} marched; {coarse_steps} at {} elements first) | {:.2} |",
            cycle.steps,
            steps,
            elements / 2,
            lco / shooting
        );
        println!(
            "| {elements}: closed to 1e-5, with multipliers | | | {loose_time:.3} | {} ({} iterations; trivial {:.4}, largest other {:.4} +- {:.4}) | {:.2} |",
            loose_steps,
            loose.iterations,
            loose
                .multipliers
                .as_ref()
                .map_or(f64::NAN, |m| m.trivial.norm()),
            loose
                .multipliers
                .as_ref()
                .map_or(f64::NAN, |m| m.others.first().map_or(0.0, |v| v.norm())),
            loose.multiplier_uncertainty,
            lco / loose_time
        );
        println!(
            "| {elements}: to 1e-4, no multipliers, guess marched to 5 % | | | {quick_time:.3} | {} | {:.2} |",
            quick_steps,
            lco / quick_time
        );
        println!(
            "| {elements}: without Anderson's combination | | | {plain_time:.3} | {} ({} iterations, against {}) | {:.2} |",
            plain_steps,
            plain.iterations,
            orbit.iterations,
            lco / plain_time
        );
        println!(
            "<!-- amplitudes: lco {:.6}, shooting {:.6}, quick {:.6}; frequency lco {:.6}, shooting {:.6}; multipliers {:?} +- {:.4} -->",
            cycle.measures[1].amplitude,
            orbit.measures.pitch_amplitude,
            quick.measures.pitch_amplitude,
            cycle.frequency / marched.pitch_frequency(),
            orbit.frequency,
            orbit.multipliers.as_ref().map(|m| (
                m.trivial.norm(),
                m.others.iter().map(|v| v.norm()).collect::<Vec<_>>()
            )),
            orbit.multiplier_uncertainty
        );
    }
}
