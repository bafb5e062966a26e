//! Benchmark of the flutter analyses:
//!
//! 1. the eigen flutter speed of the linearised UVLM (one at 20 elements;
//!    with its error bar from 20, 40 and 80 elements; the whole
//!    `stability` analysis for preset angles 0 to 12 degrees: 41 speeds
//!    of branch tracking, the flutter point and its error bar, in parallel
//!    across angles);
//! 2. the time-domain search (Brent on the identified damping) started
//!    from Theodorsen's bracket (+-3 %) and from the eigen prediction
//!    (+-0.5 %): damping runs and time, one search after the other;
//! 3. the whole time-domain V_F(alpha0) curve, 0 to 12 degrees.
//!
//! Run with `cargo bench -p aeroflutter --bench flutter`.

use aeroflutter::Case;
use aeroflutter::analysis::flutter::{FlutterOptions, flutter_search};
use aeroflutter::linear::stability::{error_bar_from, flutter_in};
use aeroflutter::linear::{LinearOptions, eigen_flutter, error_bar, track_branches};
use rayon::prelude::*;
use std::time::Instant;

fn best_of<T>(n: usize, mut f: impl FnMut() -> T) -> (T, f64) {
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..n {
        let t = Instant::now();
        let r = f();
        best = best.min(t.elapsed().as_secs_f64());
        out = Some(r);
    }
    (out.expect("n >= 1"), best)
}

fn main() {
    println!(
        "# aeroflutter flutter benchmark ({} threads)",
        rayon::current_num_threads()
    );
    let lin = LinearOptions::default();
    let case = Case::table1();
    let (f, t) = best_of(5, || eigen_flutter(&case, &lin).unwrap());
    println!(
        "eigen flutter speed (preset 0, 20 elements): V_F = {:.6}, {:.1} ms (best of 5)",
        f.flutter_speed,
        1e3 * t
    );
    let (e, t) = best_of(5, || error_bar(&case, &lin, 3, 0.01).unwrap());
    println!(
        "with its error bar (20, 40, 80 elements): extrapolated {:.6}, {:.1} ms (best of 5)",
        e.extrapolated_flutter_speed,
        1e3 * t
    );
    let (n, t) = best_of(3, || {
        (0..=6)
            .into_par_iter()
            .map(|i| {
                let mut c = Case::table1();
                c.preset_angle = (2.0 * i as f64).to_radians();
                let f = eigen_flutter(&c, &lin).unwrap();
                let speeds: Vec<f64> = (0..41)
                    .map(|k| f.flutter_speed * (0.5 + k as f64 / 40.0))
                    .collect();
                let points = track_branches(&c, &speeds, &lin).unwrap();
                let g = flutter_in(&c, &lin, &points).unwrap().unwrap();
                error_bar_from(&c, &lin, 3, 0.01, g).unwrap();
                points.len()
            })
            .sum::<usize>()
    });
    println!(
        "stability 0 to 12 deg (7 angles x {} speeds, flutter points, error bars to 80 elements): {:.3} s (best of 3)",
        n / 7,
        t
    );

    time_domain_searches(&lin);
    brent_against_pairs(&lin);
    whole_curve();
}

/// The time-domain search from the Theodorsen bracket against from the eigen prediction, at 0, 6 and 12 degrees.
fn time_domain_searches(lin: &LinearOptions) {
    println!("time-domain search (tolerance 1e-4), Theodorsen bracket vs eigen prediction:");
    for deg in [0.0, 6.0, 12.0] {
        let mut c = Case::table1();
        c.preset_angle = f64::to_radians(deg);
        let plain = FlutterOptions::default();
        let t = Instant::now();
        let a = flutter_search(&c, &plain, &|_| {}).unwrap();
        let ta = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let p = eigen_flutter(&c, lin).unwrap();
        let predicted = FlutterOptions {
            prediction: Some((p.flutter_speed, p.flutter_frequency)),
            ..plain
        };
        let b = flutter_search(&c, &predicted, &|_| {}).unwrap();
        let tb = t.elapsed().as_secs_f64();
        println!(
            "  {deg:>4.1} deg: Theodorsen bracket {} runs, {ta:.2} s, V_F {:.6}; eigen prediction {} runs, {tb:.2} s, V_F {:.6} (eigen {:.6})",
            a.points.len(),
            a.flutter_speed,
            b.points.len(),
            b.flutter_speed,
            p.flutter_speed
        );
    }
}

/// One preset angle on both cores: Brent one run after the other against pairs of runs at once, both from the eigen prediction, on the section of issue 16 (mass ratio 100, frequency ratio 0.2, 20 elements).
fn brent_against_pairs(lin: &LinearOptions) {
    let mut c = Case::table1();
    c.section.mass_ratio = 100.0;
    c.section.frequency_ratio = 0.2;
    let p = eigen_flutter(&c, lin).unwrap();
    let run = |parallel: bool| {
        let options = FlutterOptions {
            prediction: Some((p.flutter_speed, p.flutter_frequency)),
            parallel,
            ..FlutterOptions::default()
        };
        let t = Instant::now();
        let r = flutter_search(&c, &options, &|_| {}).unwrap();
        (t.elapsed().as_secs_f64(), r)
    };
    let (tb, brent) = run(false);
    let (tp, pairs) = run(true);
    println!(
        "one angle, mass ratio 100, frequency ratio 0.2: Brent {} runs {tb:.2} s, V_F {:.8}; \
         pairs {} runs {tp:.2} s, V_F {:.8}; {:.2}x faster, |dV_F| = {:.1e}",
        brent.points.len(),
        brent.flutter_speed,
        pairs.points.len(),
        pairs.flutter_speed,
        tb / tp,
        (pairs.flutter_speed - brent.flutter_speed).abs()
    );
}

/// The whole time-domain curve of the flutter speed against the preset angle, 0 to 12 degrees.
fn whole_curve() {
    let options = FlutterOptions {
        tolerance: 1e-3,
        ..FlutterOptions::default()
    };
    let t = Instant::now();
    let curve: Vec<_> = (0..=6)
        .into_par_iter()
        .map(|i| {
            let mut c = Case::table1();
            c.preset_angle = (2.0 * i as f64).to_radians();
            flutter_search(&c, &options, &|_| {}).unwrap()
        })
        .collect();
    let runs: usize = curve.iter().map(|r| r.points.len()).sum();
    println!(
        "whole time-domain curve, preset 0 to 12 deg in steps of 2 (7 searches, {runs} damping runs, tolerance 1e-3): {:.2} s",
        t.elapsed().as_secs_f64()
    );
    for r in &curve {
        println!(
            "  {:>4.1} deg: V_F = {:.5}",
            r.preset_angle.to_degrees(),
            r.flutter_speed
        );
    }
}
