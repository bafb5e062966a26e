//! The cost of leading-edge shedding (`aero.leading_edge = "lesp"`, at its
//! defaults: the algebraic core of 1.3 element lengths, two Heun sub-steps
//! of the near wake and the merge beyond 5 chords) against the attached
//! run of the same steps, measured in one run, with the Gaussian core and
//! the single Euler step it had before; and the near pass of a wide
//! Gaussian core in lanes against the scalar loop with the library's
//! `expm1`:
//!
//! ```text
//! cargo bench -p aeroflutter --features toml --bench leading_edge
//! ```
//!
//! A shedding step adds one vortex at each edge, so the wake grows about
//! twice as fast; the bound solve gains a 2 x 2 system.

use aeroflutter::Simulation;
use aeroflutter::aero::lattice::kernel::velocity_at_scalar;
use aeroflutter::aero::lattice::{CoreModel, Sources, VortexKernel};
use std::time::Instant;

/// The case of the `--set` overrides `sets` (the command line's defaults).
fn case(sets: &[&str]) -> aeroflutter::Case {
    let sets: Vec<String> = sets.iter().map(ToString::to_string).collect();
    aeroflutter::config::load_text(None, &sets)
        .expect("a valid case")
        .case
}

/// Seconds for the steps of `case`, and the wake at the end.
fn time_run(case: aeroflutter::Case) -> (f64, usize) {
    let steps = case.steps;
    let mut sim = Simulation::new(case).unwrap();
    let t = Instant::now();
    for _ in 0..steps {
        sim.step().unwrap();
    }
    (t.elapsed().as_secs_f64(), sim.wake().len())
}

/// The near pass on its own: a shed cloud's worth of targets against
/// sources all within the wide core's cut-off, in lanes and in the scalar
/// loop (seconds each, and their largest difference over the largest speed).
fn near_pass() -> (f64, f64, f64) {
    let n = 400;
    let (mut x, mut y, mut g) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..n {
        let t = k as f64 * 0.37;
        x.push(3.0 * t.cos() + 0.01 * k as f64);
        y.push(3.0 * t.sin());
        g.push(if k % 3 == 0 { -0.2 } else { 0.3 });
    }
    let s = Sources {
        x: &x,
        y: &y,
        gamma: &g,
    };
    let k = VortexKernel {
        model: CoreModel::LambOseen,
        radius: 1.3,
    };
    let rounds = 20;
    let t = Instant::now();
    let mut lanes = vec![(0.0, 0.0); n];
    for _ in 0..rounds {
        for i in 0..n {
            lanes[i] = k.velocity_at(x[i] + 0.1, y[i], s);
        }
    }
    let tl = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let mut scalar = vec![(0.0, 0.0); n];
    for _ in 0..rounds {
        for i in 0..n {
            let (u, v) = velocity_at_scalar(&k, x[i] + 0.1, y[i], s);
            scalar[i] = (u, v);
        }
    }
    let ts = t.elapsed().as_secs_f64();
    let fastest = scalar.iter().map(|b| b.0.hypot(b.1)).fold(0.0, f64::max);
    let worst = lanes
        .iter()
        .zip(&scalar)
        .map(|(a, b)| (a.0 - b.0).abs().max((a.1 - b.1).abs()) / fastest)
        .fold(0.0, f64::max);
    (tl, ts, worst)
}

fn main() {
    println!("# aeroflutter leading-edge shedding benchmark (one run)");
    println!("| case | steps | attached (s) | wake | lesp (s) | wake | shedding / attached |");
    println!("|---|---|---|---|---|---|---|");
    let held = |a: &'static str| vec!["motion.kind=fixed", a, "run.steps=3000"];
    let free = vec![
        "flow.preset_angle_deg=4",
        "flow.reduced_velocity=2.21",
        "run.max_pitch_deg=179",
        "run.steps=3000",
    ];
    for (name, sets) in [
        ("plate held at 16 deg", held("flow.preset_angle_deg=16")),
        ("plate held at 20 deg", held("flow.preset_angle_deg=20")),
        ("Table 1 section, 4 deg, V = 2.21", free),
    ] {
        let (ta, wa) = time_run(case(&sets));
        let mut shed = sets.clone();
        shed.push("aero.leading_edge=lesp");
        // One row: shedding with `extra` added, against the attached run.
        let row = |label: &str, extra: &[&'static str]| {
            let mut all = shed.clone();
            all.extend_from_slice(extra);
            let (tl, wl) = time_run(case(&all));
            println!(
                "| {name}{label} | 3000 | {ta:.2} | {wa} | {tl:.2} | {wl} | {:.2} |",
                tl / ta
            );
        };
        row("", &[]);
        if name.contains("16") {
            // The Gaussian core (shedding's default before), the paper's
            // single Euler step of the near wake, the plain far-wake merge.
            row(", Gaussian core", &["aero.core_model=lamb_oseen"]);
            row(
                ", one Euler step of the near wake",
                &["aero.near_wake_scheme=euler", "aero.convection_substeps=1"],
            );
            row(
                ", merged beyond 20 chords",
                &[
                    "aero.amalgamate_beyond_chords=20",
                    "aero.amalgamate_tolerance=0.1",
                ],
            );
        }
    }
    let (tl, ts, worst) = near_pass();
    println!(
        "\nnear pass of the 1.3-element core, 400 x 400 pairs x 20: lanes {tl:.4} s, scalar \
         loop {ts:.4} s, ratio {:.2}; largest difference {worst:.1e} of the largest speed",
        ts / tl
    );
}
