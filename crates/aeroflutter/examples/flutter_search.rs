//! The flutter speed of a section two ways, from the library: the
//! linearised model's eigenvalues (with the error bar from a refinement
//! in the elements) and the time-domain search on the identified damping
//! started from it.
//!
//! ```text
//! cargo run --release -p aeroflutter --example flutter_search
//! ```

use aeroflutter::Case;
use aeroflutter::analysis::flutter::{FlutterOptions, flutter_search};
use aeroflutter::linear::{LinearOptions, error_bar};

fn main() {
    let mut case = Case::table1();
    case.aero.elements = 10;
    case.preset_angle = 4f64.to_radians();
    let linear = LinearOptions::default();
    let bar = error_bar(&case, &linear, 3, 0.01).expect("a flutter point");
    let f = bar.flutter;
    println!(
        "eigen: V_F = {:.5}, w_F = {:.4} w_alpha, |h/b|/|alpha| = {:.3} at {:.1} deg",
        f.flutter_speed, f.flutter_frequency, f.mode.plunge_over_pitch, f.mode.phase_deg
    );
    println!(
        "       extrapolated {:.5} from {:?} elements, estimated error {:.2} %",
        bar.extrapolated_flutter_speed,
        bar.levels.iter().map(|l| l.0).collect::<Vec<_>>(),
        100.0 * bar.estimated_error
    );
    let options = FlutterOptions {
        tolerance: 1e-4,
        prediction: Some((f.flutter_speed, f.flutter_frequency)),
        ..FlutterOptions::default()
    };
    let r = flutter_search(&case, &options, &|p| {
        println!(
            "  damping run at V = {:.5}: zeta = {:+.3e}",
            p.reduced_velocity, p.damping
        );
    })
    .expect("the search brackets the flutter speed");
    println!(
        "time:  V_F = {:.5} ({} damping runs), {:+.4} % from the eigen value",
        r.flutter_speed,
        r.points.len(),
        100.0 * (r.flutter_speed / f.flutter_speed - 1.0)
    );
}
