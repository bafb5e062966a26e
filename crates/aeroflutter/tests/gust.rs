//! Gusts (`[gust]`) on a fixed flat plate against the exact theory of
//! `theory::gust`: Kussner's function after a sharp-edged gust, Sears'
//! function for a sinusoidal gust, and the peak lift of 1-cosine gusts by
//! Duhamel's integral of Kussner's function; the Wagner model's Kussner
//! states against Jones's fit they implement.

mod common;

use aeroflutter::aero::gust::{Gust, GustShape};
use aeroflutter::aero::lattice::LoadScheme;
use aeroflutter::theory::gust::{KussnerTable, kussner, kussner_jones, sears_leading_edge};
use aeroflutter::{AeroModel, Case, Motion};
use rayon::prelude::*;
use std::f64::consts::PI;

/// A plate of `n` elements held at zero incidence, `semichords` long a
/// run, in a gust of `shape` and amplitude `w` whose front reaches the
/// leading edge after `arrival` semichords; the frozen (classical) wake.
fn fixed_plate(n: usize, shape: GustShape, w: f64, arrival: f64, semichords: f64) -> Case {
    let mut case = common::prescribed(Motion::Fixed, n, 0.0, 0);
    let b = 0.5 * n as f64;
    case.steps = (semichords * b).ceil() as usize;
    case.aero.load_scheme = LoadScheme::SecondOrder;
    case.gust = Gust {
        shape,
        amplitude: w,
        arrival: arrival * b,
        convect_wake: false,
    };
    case
}

/// The lift over `2 pi W` against the semichords since the front
/// reached the leading edge.
fn lift_curve(case: &Case) -> (Vec<f64>, Vec<f64>) {
    let h = common::run(case.clone());
    let b = case.semichord();
    let s = h.time.iter().map(|t| (t - case.gust.arrival) / b).collect();
    let cl =
        h.cl.iter()
            .map(|c| c / (2.0 * PI * case.gust.amplitude))
            .collect();
    (s, cl)
}

fn at(s: &[f64], y: &[f64], x: f64) -> f64 {
    let i = s.iter().position(|&v| v >= x).unwrap();
    let f = (x - s[i - 1]) / (s[i] - s[i - 1]);
    y[i - 1] + f * (y[i] - y[i - 1])
}

/// After a sharp-edged gust the lift follows Kussner's function: within
/// 1 % at 40 elements for s >= 1 (s = 1, 2, 5, 10, 20), converging with
/// the element count (the largest error, at s = 2 where the front leaves
/// the trailing edge, halves with each doubling).
#[test]
fn sharp_edged_gust_follows_kussner() {
    let points = [1.0, 2.0, 5.0, 10.0, 20.0];
    let errors: Vec<Vec<f64>> = [20, 40, 80]
        .par_iter()
        .map(|&n| {
            let (s, cl) = lift_curve(&fixed_plate(n, GustShape::SharpEdged, 1e-3, 1.0, 22.0));
            points
                .iter()
                .map(|&x| at(&s, &cl, x) / kussner(x) - 1.0)
                .collect()
        })
        .collect();
    for (n, e) in [20, 40, 80].iter().zip(&errors) {
        eprintln!("{n} elements: relative error at s = {points:?}: {e:.5?}");
    }
    assert!(errors[1].iter().all(|e| e.abs() < 0.01), "{:?}", errors[1]);
    assert!(errors[2][1].abs() < 0.6 * errors[1][1].abs());
    assert!(errors[1][1].abs() < 0.6 * errors[0][1].abs());
}

/// A sinusoidal gust's lift against Sears' function (phase referred to
/// the gust at the leading edge) at k = 0.1, 0.5, 1 and 2, at 20, 40 and
/// 80 elements and extrapolated (Richardson, second order, from 40 and
/// 80): the extrapolated amplitude within 0.5 % and phase within 1 deg
/// for k <= 1.
#[test]
fn sinusoidal_gust_follows_sears() {
    let ks = [0.1, 0.5, 1.0, 2.0];
    let runs: Vec<(f64, usize)> = ks
        .iter()
        .flat_map(|&k| [20usize, 40, 80].map(|n| (k, n)))
        .collect();
    let fits: Vec<(num_complex::Complex64, num_complex::Complex64)> = runs
        .par_iter()
        .map(|&(k, n)| {
            let shape = GustShape::Sinusoidal {
                frequency: 2.0 * k / n as f64,
            };
            let periods = 6.0;
            let case = fixed_plate(n, shape, 1e-3, 0.0, periods * 2.0 * PI / k);
            let (s, cl) = lift_curve(&case);
            // The last two periods: cl = a sin(k s) + b cos(k s) + c.
            let from = s
                .iter()
                .position(|&x| x >= s[s.len() - 1] - 4.0 * PI / k)
                .unwrap();
            let (a, b) = common::fit_harmonic(&s[from..], &cl[from..], k);
            let linear = linear_gust(&case, k, true).cl / (2.0 * PI);
            (num_complex::Complex64::new(a, b), linear)
        })
        .collect();
    let (fits, linear): (Vec<_>, Vec<_>) = fits.into_iter().unzip();
    for (i, &k) in ks.iter().enumerate() {
        let exact = sears_leading_edge(k);
        let f: Vec<_> = fits[3 * i..3 * i + 3].to_vec();
        // The second-order load scheme converges at second order.
        let extrapolated = (4.0 * f[2] - f[1]) / 3.0;
        let amp = |z: num_complex::Complex64| z.norm() / exact.norm() - 1.0;
        let phase = |z: num_complex::Complex64| (z.arg() - exact.arg()).to_degrees();
        eprintln!(
            "k = {k}: |S| {:.5} at {:.3} deg; 20/40/80 elements: amplitude {:+.4} {:+.4} {:+.4}, \
             phase {:+.3} {:+.3} {:+.3} deg; extrapolated {:+.5}, {:+.3} deg",
            exact.norm(),
            exact.arg().to_degrees(),
            amp(f[0]),
            amp(f[1]),
            amp(f[2]),
            phase(f[0]),
            phase(f[1]),
            phase(f[2]),
            amp(extrapolated),
            phase(extrapolated)
        );
        if k <= 1.0 {
            assert!(amp(extrapolated).abs() < 0.005, "k = {k}");
            assert!(phase(extrapolated).abs() < 1.0, "k = {k}");
        }
        // The linear model's gust transfer function: the same numbers, and
        // the time domain's at each element count.
        let l: Vec<_> = linear[3 * i..3 * i + 3].to_vec();
        let lx = (4.0 * l[2] - l[1]) / 3.0;
        let apart: Vec<f64> = (0..3).map(|j| (l[j] - f[j]).norm() / f[j].norm()).collect();
        eprintln!(
            "    linear model: amplitude {:+.4} {:+.4} {:+.4}, phase {:+.3} {:+.3} {:+.3} deg; \
             extrapolated {:+.5}, {:+.3} deg; from the time domain {apart:?}",
            amp(l[0]),
            amp(l[1]),
            amp(l[2]),
            phase(l[0]),
            phase(l[1]),
            phase(l[2]),
            amp(lx),
            phase(lx)
        );
        assert!(apart.iter().all(|&d| d < 1e-3), "k = {k}: {apart:?}");
        if k <= 1.0 {
            assert!(amp(lx).abs() < 0.005 && phase(lx).abs() < 1.0, "k = {k}");
        }
    }
}

/// The linear model's harmonic gust response of `case` at reduced
/// frequency `k` (the explicit wake three wavelengths long).
fn linear_gust(case: &Case, k: f64, held: bool) -> aeroflutter::linear::frequency::Response {
    use aeroflutter::linear::frequency::{Input, response};
    use aeroflutter::linear::{LinearModel, LinearOptions};
    let v = case.reduced_velocity;
    let options = LinearOptions::default().for_mode(v, k * v);
    let model = LinearModel::new(case, v, &options).unwrap();
    response(&model, Input::Gust, held, k)
}

/// The peak lift of 1-cosine gusts of 1 to 50 chords against Duhamel's
/// integral of the exact Kussner function, within 1 % at 40 elements.
#[test]
fn one_minus_cosine_peak_lift() {
    let n = 40;
    let lengths = [1.0, 2.0, 5.0, 10.0, 50.0];
    let table = KussnerTable::new(2.0 * 50.0 + 6.0, 0.05);
    let peaks: Vec<(f64, f64)> = lengths
        .par_iter()
        .map(|&chords| {
            let length = chords * n as f64;
            let shape = GustShape::OneMinusCosine { length };
            let run = 2.0 * chords + 6.0;
            let (_, cl) = lift_curve(&fixed_plate(n, shape, 1e-3, 1.0, run + 1.0));
            let lattice = cl.iter().fold(0.0f64, |m, &c| m.max(c));
            // The theory: w(xi) in semichords, 2 chords a unit length.
            let l = 2.0 * chords;
            let w = |xi: f64| {
                if xi <= l {
                    0.5 * (1.0 - (2.0 * PI * xi / l).cos())
                } else {
                    0.0
                }
            };
            let theory = (0..=400)
                .map(|i| table.gust_lift(w, i as f64 / 400.0 * run, 2000) / (2.0 * PI))
                .fold(0.0f64, f64::max);
            (lattice, theory)
        })
        .collect();
    for (l, (lattice, theory)) in lengths.iter().zip(&peaks) {
        eprintln!(
            "1-cosine of {l} chords: peak lift / (2 pi W) {lattice:.5}, theory {theory:.5} ({:+.4})",
            lattice / theory - 1.0
        );
        assert!((lattice / theory - 1.0).abs() < 0.01);
    }
}

/// The Wagner model's gust states reproduce Jones's fit of Kussner's
/// function they implement (to 1e-3 of the steady lift, the front ramped
/// over one step), which is within 5 % of the exact function from half a
/// semichord on.
#[test]
fn wagner_model_takes_kussner_from_jones() {
    let mut case = fixed_plate(20, GustShape::SharpEdged, 1e-3, 1.0, 40.0);
    case.aero_model = AeroModel::Wagner;
    case.aero.load_scheme = LoadScheme::Paper;
    let (s, cl) = lift_curve(&case);
    for x in [0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 35.0] {
        let v = at(&s, &cl, x);
        eprintln!(
            "Wagner model: s = {x}: {v:.5}, Jones {:.5}, exact {:.5}",
            kussner_jones(x),
            kussner(x)
        );
        assert!((v - kussner_jones(x)).abs() < 1e-3, "s = {x}: {v}");
        assert!((v / kussner(x) - 1.0).abs() < 0.05, "s = {x}: {v}");
    }
}

/// The linear model's held responses to a prescribed harmonic pitch
/// (about the elastic axis) and plunge against Theodorsen's loads,
/// extrapolated from 40 and 80 elements (second order): within 0.5 % and
/// 1 deg for k <= 1. And the free section's response to a small gust at
/// 0.8 V_F: its lift, plunge and pitch equal the time domain's at 20
/// elements to 1e-3.
#[test]
fn linear_model_against_theodorsen_and_the_free_time_domain() {
    use aeroflutter::linear::frequency::{Input, response};
    use aeroflutter::linear::{LinearModel, LinearOptions};
    use aeroflutter::theory::harmonic_lift;
    use num_complex::Complex64;
    for k in [0.1, 0.5, 1.0] {
        for (input, pitch, plunge) in [
            (
                Input::Pitch,
                Complex64::new(1.0, 0.0),
                Complex64::new(0.0, 0.0),
            ),
            (
                Input::Plunge,
                Complex64::new(0.0, 0.0),
                Complex64::new(1.0, 0.0),
            ),
        ] {
            let cl: Vec<Complex64> = [40, 80]
                .iter()
                .map(|&n| {
                    let case = fixed_plate(n, GustShape::None, 0.0, 0.0, 1.0);
                    let options = LinearOptions::default().for_mode(2.0, 2.0 * k);
                    let model = LinearModel::new(&case, 2.0, &options).unwrap();
                    response(&model, input, true, k).cl
                })
                .collect();
            let x = (4.0 * cl[1] - cl[0]) / 3.0;
            let exact = harmonic_lift(k, Case::table1().section.elastic_axis, pitch, plunge);
            let (amp, phase) = (
                x.norm() / exact.norm() - 1.0,
                (x / exact).arg().to_degrees(),
            );
            eprintln!(
                "{input:?} k = {k}: Theodorsen {exact:.5}, linear model {x:.5} ({amp:+.5}, {phase:+.4} deg)"
            );
            assert!(amp.abs() < 0.005 && phase.abs() < 1.0);
        }
    }
    // The free section at 0.8 V_F (Table 1, V = 1.67) in a sinusoidal
    // gust of k = 0.3, 1e-4 U.
    let mut case = Case::table1();
    case.reduced_velocity = 1.67;
    case.initial.alpha = 0.0;
    let k = 0.3;
    let n = case.aero.elements;
    case.gust = Gust {
        shape: GustShape::Sinusoidal {
            frequency: 2.0 * k / n as f64,
        },
        amplitude: 1e-4,
        arrival: 0.0,
        convect_wake: false,
    };
    let period = 2.0 * PI / k;
    case.steps = (30.0 * period * case.semichord()) as usize;
    let h = common::run(case.clone());
    let b = case.semichord();
    let s: Vec<f64> = h.time.iter().map(|t| t / b).collect();
    let from = s
        .iter()
        .position(|&x| x >= s[s.len() - 1] - 4.0 * period)
        .unwrap();
    let fit = |y: &[f64]| {
        let (a, c) = common::fit_harmonic(&s[from..], &y[from..], k);
        Complex64::new(a, c) / 1e-4
    };
    let h_over_b: Vec<f64> = h.h.iter().map(|x| x / b).collect();
    let linear = linear_gust(&case, k, false);
    for (name, time, lin) in [
        ("cl", fit(&h.cl), linear.cl),
        ("h_over_b", fit(&h_over_b), linear.h_over_b),
        ("alpha", fit(&h.alpha), linear.alpha),
    ] {
        let d = (time - lin).norm() / time.norm();
        eprintln!("free section, {name}: time domain {time:.5}, linear model {lin:.5} ({d:.1e})");
        assert!(d < 1e-3, "{name}");
    }
}
