//! The coupled free response of the Table 1 section at preset angle 0, 20
//! elements: below the classical flutter speed (Theodorsen: V_F = 2.0907)
//! a perturbation decays, above it it grows.

mod common;

use aeroflutter::Case;
use common::{amplitude, run};

/// Pitch amplitude in the third and in the last quarter of a 2400-step run
/// (about 15 cycles of the flutter mode).
fn growth(reduced_velocity: f64) -> (f64, f64, usize) {
    let mut case = Case::table1();
    case.reduced_velocity = reduced_velocity;
    case.steps = 2400;
    let h = run(case);
    let q = h.len() / 4;
    let third = amplitude(&h.alpha[2 * q..3 * q]);
    let last = amplitude(&h.alpha[3 * q..]);
    let most = *h.iterations.iter().max().unwrap();
    assert!(h.converged.iter().all(|&c| c), "every corrector converged");
    (third, last, most)
}

#[test]
fn response_decays_below_and_grows_above_flutter() {
    let (a, b, it) = growth(2.0);
    eprintln!(
        "V = 2.0: pitch amplitude {a:e} -> {b:e} (ratio {}), max iterations {it}",
        b / a
    );
    assert!(b < 0.95 * a, "V = 2.0 should decay: {a:e} -> {b:e}");
    let (a, b, it) = growth(2.2);
    eprintln!(
        "V = 2.2: pitch amplitude {a:e} -> {b:e} (ratio {}), max iterations {it}",
        b / a
    );
    assert!(b > 1.05 * a, "V = 2.2 should grow: {a:e} -> {b:e}");
}
