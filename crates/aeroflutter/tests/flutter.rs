//! The UVLM flutter speed against the classical (Theodorsen) value, its
//! convergence in the number of elements, and the +/- preset-angle symmetry.

use aeroflutter::Case;
use aeroflutter::analysis::flutter::{FlutterOptions, flutter_search};
use aeroflutter::theory::flutter::vg_flutter;

fn search(
    elements: usize,
    time_step: f64,
    preset_deg: f64,
    tolerance: f64,
) -> aeroflutter::analysis::flutter::FlutterResult {
    let mut case = Case::table1();
    case.aero.elements = elements;
    case.aero.time_step = time_step;
    case.preset_angle = preset_deg.to_radians();
    let options = FlutterOptions {
        tolerance,
        ..FlutterOptions::default()
    };
    let t = std::time::Instant::now();
    let r = flutter_search(&case, &options, &|p| {
        eprintln!(
            "  Nel {elements} preset {preset_deg}: V = {:.5} zeta = {:+.6} (log-dec {:?}) w/wa = {:.5} residual {:.1e} cycles {:.1} steps {}",
            p.reduced_velocity, p.damping, p.log_decrement_damping, p.frequency, p.residual, p.cycles, p.steps
        );
    })
    .expect("flutter found");
    eprintln!(
        "Nel {elements}, dtau {time_step}, preset {preset_deg}: V_F = {:.5} in {:?}, w/wa = {:.4}, {} evaluations, {:.1} s",
        r.flutter_speed,
        r.bracket,
        r.flutter_frequency,
        r.points.len(),
        t.elapsed().as_secs_f64()
    );
    r
}

/// Table 1 at preset angle 0: the UVLM flutter speed at 20 elements is within
/// 0.5 % of the classical V-g value (2.0907) and inside the paper's bracket
/// 2.08-2.10; doubling the elements (40, with the same physical time step)
/// moves it by less than 0.3 %.
#[test]
fn flutter_speed_matches_theodorsen_and_converges_in_elements() {
    let classical = vg_flutter(&Case::table1().section).unwrap();
    let r20 = search(20, 1.0, 0.0, 1e-3);
    let v20 = r20.flutter_speed;
    assert!(
        (v20 / classical.reduced_velocity - 1.0).abs() < 0.005,
        "V_F(20) = {v20}"
    );
    assert!((2.08..=2.10).contains(&v20), "V_F(20) = {v20}");
    assert!(
        (r20.flutter_frequency / classical.frequency - 1.0).abs() < 0.02,
        "{r20:?}"
    );
    assert!(r20.bracket.1 - r20.bracket.0 <= 1e-3);
    let r40 = search(40, 2.0, 0.0, 1e-3);
    let change = (r40.flutter_speed / v20 - 1.0).abs();
    eprintln!(
        "V_F: 20 elements {v20:.5}, 40 elements {:.5}, change {:.3} %",
        r40.flutter_speed,
        100.0 * change
    );
    assert!(change < 0.003, "20 -> 40 elements changes V_F by {change}");
}

/// Preset angles +4 and -4 degrees give the same flutter speed to the
/// search tolerance (the problem is mirror-symmetric), here at 10 elements.
#[test]
fn flutter_speed_is_symmetric_in_the_preset_angle() {
    let p = search(10, 1.0, 4.0, 1e-4);
    let m = search(10, 1.0, -4.0, 1e-4);
    assert!(
        (p.flutter_speed - m.flutter_speed).abs() <= 1e-4,
        "{} vs {}",
        p.flutter_speed,
        m.flutter_speed
    );
    assert!(p.bracket.1 - p.bracket.0 <= 1e-4);
}

/// Two speeds at once (the default) against Brent's method one evaluation
/// after the other, from the eigen prediction, on a section away from the
/// paper's (mass ratio 100, frequency ratio 0.2, 10 elements): the same
/// flutter speed to 1e-6, and fewer rounds of evaluations.
#[test]
fn pairs_of_evaluations_find_brents_flutter_speed() {
    let mut case = Case::table1();
    case.aero.elements = 10;
    case.section.mass_ratio = 100.0;
    case.section.frequency_ratio = 0.2;
    let e = aeroflutter::linear::eigen_flutter(&case, &Default::default()).unwrap();
    let run = |parallel: bool| {
        let options = FlutterOptions {
            prediction: Some((e.flutter_speed, e.flutter_frequency)),
            parallel,
            ..FlutterOptions::default()
        };
        flutter_search(&case, &options, &|_| {}).unwrap()
    };
    let (pairs, brent) = (run(true), run(false));
    eprintln!(
        "pairs: V_F {:.8} ({} evaluations, bracket {:?}); Brent: V_F {:.8} ({} evaluations, bracket {:?}); eigen {:.8}",
        pairs.flutter_speed,
        pairs.points.len(),
        pairs.bracket,
        brent.flutter_speed,
        brent.points.len(),
        brent.bracket,
        e.flutter_speed
    );
    assert!((pairs.flutter_speed - brent.flutter_speed).abs() < 1e-6);
    assert!(pairs.bracket.1 - pairs.bracket.0 <= 1e-4);
    // Rounds: pairs evaluate two at a time.
    assert!(
        pairs.points.len() / 2 < brent.points.len(),
        "{} {}",
        pairs.points.len(),
        brent.points.len()
    );
}
