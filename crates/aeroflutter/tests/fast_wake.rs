//! The fast multipole wake against direct summation in whole runs: the
//! histories and the flutter speed agree to 1e-9 at the highest precision.

mod common;

use aeroflutter::Case;
use aeroflutter::aero::lattice::WakeMethod;
use aeroflutter::analysis::flutter::{FlutterOptions, flutter_search};
use common::run;

fn with(method: WakeMethod, mut case: Case) -> Case {
    case.aero.wake_method = method;
    case.aero.fmm_order = 40;
    case
}

#[test]
fn fmm_histories_match_direct_summation() {
    let mut case = Case::table1();
    case.aero.elements = 10;
    case.steps = 1200;
    case.reduced_velocity = 2.15;
    case.preset_angle = 3f64.to_radians();
    let (d, f) = (
        run(with(WakeMethod::Direct, case.clone())),
        run(with(WakeMethod::Fmm, case)),
    );
    let mut worst: f64 = 0.0;
    for i in 0..d.len() {
        for (a, b) in [
            (d.h[i], f.h[i]),
            (d.alpha[i], f.alpha[i]),
            (d.cn[i], f.cn[i]),
            (d.cm[i], f.cm[i]),
        ] {
            worst = worst.max((a - b).abs() / (1.0 + a.abs()));
        }
    }
    eprintln!("FMM (order 40) against direct over 1200 steps: largest difference {worst:.1e}");
    assert!(worst < 1e-9, "{worst:e}");
}

#[test]
fn fmm_flutter_speed_matches_direct_summation() {
    let mut case = Case::table1();
    case.aero.elements = 10;
    let options = FlutterOptions {
        tolerance: 1e-4,
        ..FlutterOptions::default()
    };
    let d = flutter_search(&with(WakeMethod::Direct, case.clone()), &options, &|_| {}).unwrap();
    case.aero.wake_method = WakeMethod::Fmm;
    let f = flutter_search(&with(WakeMethod::Fmm, case), &options, &|_| {}).unwrap();
    eprintln!(
        "V_F direct {:.12}, FMM {:.12}",
        d.flutter_speed, f.flutter_speed
    );
    assert!((d.flutter_speed - f.flutter_speed).abs() < 1e-9);
}

/// The step's two-thread team ([`aeroflutter::aero::lattice::team`]) splits the
/// wake sums in a fixed way: a run from the main thread (team on) and the
/// same run inside a one-thread pool (both halves on one thread) give the
/// same bits, through the direct sums (two blocks from 256 vortices) and
/// the FMM (from 1000), and so does the same run inside a two-thread pool
/// (where the team stands down).
#[test]
fn the_team_gives_the_same_bits_as_one_thread() {
    let mut case = Case::table1();
    case.steps = 1400;
    case.reduced_velocity = 2.1;
    case.preset_angle = 2f64.to_radians();
    let pool = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
    };
    let team = run(case.clone());
    let serial = pool(1).install(|| run(case.clone()));
    let workers = pool(2).install(|| run(case.clone()));
    for (name, other) in [("one thread", &serial), ("two-thread pool", &workers)] {
        for (a, b) in [
            (&team.alpha, &other.alpha),
            (&team.h, &other.h),
            (&team.cn, &other.cn),
            (&team.cm, &other.cm),
        ] {
            assert!(
                a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits()),
                "{name}"
            );
        }
    }
}
