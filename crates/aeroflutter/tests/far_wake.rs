//! The far-wake amalgamation (`aero.far_wake = "amalgamate"`) against the
//! free wake in whole runs: its error on the motion and the loads falls
//! with its tolerance, the wake's size stops growing, and the flutter
//! speed moves by less than the search's tolerance.

mod common;

use aeroflutter::aero::lattice::{Amalgamation, FarWake};
use aeroflutter::analysis::flutter::{FlutterOptions, flutter_search};
use aeroflutter::{Case, History, Simulation};

fn amalgamated(mut case: Case, beyond_chords: f64, tolerance: f64) -> Case {
    case.aero.far_wake = FarWake::Amalgamate(Amalgamation {
        beyond_chords,
        tolerance,
        ..Amalgamation::DEFAULT
    });
    case
}

/// Table 1 at 10 elements and V = 2.1 (just above flutter, a growing
/// oscillation of a few degrees), 3000 steps: 300 chords of wake.
fn growing() -> Case {
    let mut case = Case::table1();
    case.aero.far_wake = FarWake::Free;
    case.aero.elements = 10;
    case.reduced_velocity = 2.1;
    case.steps = 3000;
    case
}

/// Largest difference of pitch and normal force over the run, relative to
/// the free run's largest |alpha| and |cn|.
fn difference(a: &History, b: &History) -> (f64, f64) {
    let big = |x: &[f64]| x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let diff = |x: &[f64], y: &[f64]| {
        x.iter()
            .zip(y)
            .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()))
    };
    (
        diff(&a.alpha, &b.alpha) / big(&a.alpha),
        diff(&a.cn, &b.cn) / big(&a.cn),
    )
}

#[test]
fn amalgamation_error_falls_with_its_tolerance_and_distance() {
    let free = common::run(growing());
    let mut errors = Vec::new();
    for (beyond, tol) in [(10.0, 0.2), (20.0, 0.1), (40.0, 0.05)] {
        let a = common::run(amalgamated(growing(), beyond, tol));
        let (ea, ecn) = difference(&free, &a);
        eprintln!("beyond {beyond} chords, tolerance {tol}: alpha {ea:.2e}, cn {ecn:.2e}");
        errors.push(ea.max(ecn));
    }
    // The defaults' error is a small fraction of the motion, and the
    // finer settings' smaller.
    assert!(errors[1] < 2e-3, "{errors:?}");
    assert!(errors[2] < errors[1] && errors[1] < errors[0], "{errors:?}");
}

#[test]
fn the_amalgamated_wake_stops_growing() {
    let case = amalgamated(growing(), 20.0, 0.1);
    let mut sim = Simulation::new(case).unwrap();
    let mut sizes = Vec::new();
    for step in 1..=3000 {
        sim.step().unwrap();
        if step % 500 == 0 {
            sizes.push(sim.lattice().unwrap().wake().len());
        }
    }
    eprintln!("wake sizes every 500 steps: {sizes:?}");
    // 20 chords of 10 elements: 200 free vortices, then a few per column.
    assert!(sizes[5] < 400, "{sizes:?}");
    // Over the last 1500 steps (150 chords) it grows by under a quarter.
    assert!((sizes[5] as f64) < 1.25 * sizes[2] as f64, "{sizes:?}");
    // Kelvin's theorem still holds: the merging keeps the circulation.
    let total = sim.lattice().unwrap().total_circulation();
    assert!(total.abs() < 1e-10, "{total:e}");
}

#[test]
fn amalgamation_keeps_the_flutter_speed() {
    let mut case = Case::table1();
    case.aero.far_wake = FarWake::Free;
    case.aero.elements = 10;
    let options = FlutterOptions {
        tolerance: 1e-4,
        ..FlutterOptions::default()
    };
    let free = flutter_search(&case, &options, &|_| {}).unwrap();
    // Merging from 5 chords, so that the damping runs' far wake is merged.
    let merged = flutter_search(&amalgamated(case, 5.0, 0.1), &options, &|_| {}).unwrap();
    eprintln!(
        "V_F free {:.7}, amalgamated beyond 5 chords {:.7}",
        free.flutter_speed, merged.flutter_speed
    );
    assert!((free.flutter_speed - merged.flutter_speed).abs() < 2.0 * options.tolerance);
}

/// The lattice shooting's frozen far wake: a vortex older than the newest
/// `free_vortices` moves with the freestream alone (one step's travel
/// downstream, exactly level), the newer ones with the flow they feel.
#[test]
fn frozen_far_wake_moves_with_the_freestream_alone() {
    let mut case = Case::table1();
    case.aero.elements = 10;
    case.reduced_velocity = 2.21;
    case.aero.far_wake = FarWake::Frozen { free_vortices: 40 };
    let mut sim = Simulation::new(case.clone()).unwrap();
    for _ in 0..300 {
        sim.step().unwrap();
    }
    let before = sim.checkpoint().aero.unwrap().wake;
    sim.step().unwrap();
    let after = sim.checkpoint().aero.unwrap().wake;
    // One vortex shed a step: vortex k of before is vortex k of after.
    let n = before.len();
    let dt = case.aero.time_step;
    for k in 0..n {
        let (dx, dy) = (after.x[k] - before.x[k], after.y[k] - before.y[k]);
        if k + 40 < n + 1 {
            assert!(
                (dx - dt).abs() < 1e-12 && dy == 0.0,
                "vortex {k}: {dx} {dy}"
            );
        } else {
            assert!((dx - dt).abs() + dy.abs() > 1e-9, "vortex {k} free");
        }
    }
}
