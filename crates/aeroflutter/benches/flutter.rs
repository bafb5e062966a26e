//! Benchmark of the flutter search: one flutter speed at 20 elements to
//! 1e-3 in V, and the whole V_F(alpha0) curve for alpha0 = 0, 2, ..., 12
//! degrees (searches in parallel across angles with rayon).
//!
//! Run with `cargo bench -p aeroflutter --bench flutter`.

use aeroflutter::Case;
use aeroflutter::analysis::flutter::{FlutterOptions, flutter_search};
use rayon::prelude::*;
use std::time::Instant;

fn main() {
    let options = FlutterOptions {
        tolerance: 1e-3,
        ..FlutterOptions::default()
    };
    println!(
        "# aeroflutter flutter-search benchmark ({} threads)",
        rayon::current_num_threads()
    );
    let t = Instant::now();
    let r = flutter_search(&Case::table1(), &options, &|_| {}).unwrap();
    println!(
        "one flutter speed (preset 0, 20 elements, tolerance 1e-3): V_F = {:.5}, {} damping runs, {:.2} s",
        r.flutter_speed,
        r.points.len(),
        t.elapsed().as_secs_f64()
    );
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
        "whole curve, preset 0 to 12 deg in steps of 2 (7 searches, {runs} damping runs): {:.2} s",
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
