//! Helpers shared by the validation tests.
#![allow(dead_code, clippy::needless_range_loop)]

use aeroflutter::{Case, History, Motion, Simulation};

/// Runs a case to its end and returns the history (initial row included).
pub fn run(case: Case) -> History {
    let steps = case.steps;
    let mut sim = Simulation::new(case).expect("valid case");
    let mut h = History {
        has_flap: sim.case().section.flap.is_some(),
        ..History::default()
    };
    h.push(sim.current());
    for _ in 0..steps {
        let r = sim.step().expect("run completes");
        h.push(&r);
    }
    h
}

/// A prescribed-motion case of `elements` elements at preset angle `deg`.
pub fn prescribed(motion: Motion, elements: usize, deg: f64, steps: usize) -> Case {
    let mut c = Case::table1();
    c.motion = motion;
    c.aero.elements = elements;
    c.preset_angle = deg.to_radians();
    c.steps = steps;
    c
}

/// Harmonic pitch `amplitude sin(w t)` at reduced frequency `k` on `n`
/// elements for six periods; returns the history, `w` and the first row
/// of the last two periods (the fit window).
pub fn harmonic_pitch(n: usize, k: f64, amplitude: f64) -> (History, f64, usize) {
    let motion = Motion::HarmonicPitch {
        amplitude,
        reduced_frequency: k,
    };
    harmonic(motion, n, k, (6.0, 2.0))
}

/// A harmonic `motion` at reduced frequency `k` on `n` elements for
/// `periods.0` periods; returns the history, `w` and the first row of the
/// last `periods.1` periods.
pub fn harmonic(motion: Motion, n: usize, k: f64, periods: (f64, f64)) -> (History, f64, usize) {
    let w = 2.0 * k / n as f64;
    let period = 2.0 * std::f64::consts::PI / w;
    let steps = (periods.0 * period).ceil() as usize;
    let h = run(prescribed(motion, n, 0.0, steps));
    let from = h.len() - (periods.1 * period) as usize;
    (h, w, from)
}

/// Least-squares fit of `c0 + c1 t + a sin(w t) + b cos(w t)`; returns `(a, b)`.
pub fn fit_harmonic(t: &[f64], y: &[f64], w: f64) -> (f64, f64) {
    let basis = |ti: f64| [1.0, ti, (w * ti).sin(), (w * ti).cos()];
    let mut m = [[0.0f64; 4]; 4];
    let mut r = [0.0f64; 4];
    for (&ti, &yi) in t.iter().zip(y) {
        let b = basis(ti);
        for i in 0..4 {
            r[i] += b[i] * yi;
            for j in 0..4 {
                m[i][j] += b[i] * b[j];
            }
        }
    }
    // Gaussian elimination (the 4x4 normal equations are well posed here).
    for c in 0..4 {
        let p = (c..4)
            .max_by(|&a, &b| m[a][c].abs().total_cmp(&m[b][c].abs()))
            .unwrap();
        m.swap(c, p);
        r.swap(c, p);
        for row in 0..4 {
            if row != c {
                let f = m[row][c] / m[c][c];
                for k in 0..4 {
                    m[row][k] -= f * m[c][k];
                }
                r[row] -= f * r[c];
            }
        }
    }
    (r[2] / m[2][2], r[3] / m[3][3])
}

/// Half peak-to-peak of `x[range]` about its mean.
pub fn amplitude(x: &[f64]) -> f64 {
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    0.5 * (hi - lo)
}

/// The vortex impulse `sum G x` of the bound and free vortices of a
/// lattice simulation, with the moment the far-wake merge took out (its
/// time derivative, negated, is the lift of the vortex impulse theorem,
/// the fluid at rest far away in the frame of the freestream).
pub fn vortex_impulse(sim: &aeroflutter::Simulation) -> f64 {
    let a = sim.lattice().unwrap();
    let (plate, pose) = (a.plate(), a.pose());
    let bound: f64 = a
        .bound_circulation()
        .iter()
        .enumerate()
        .map(|(j, g)| g * plate.position(pose, plate.vortex_x[j]).0)
        .sum();
    let w = a.wake();
    bound + (0..w.len()).map(|k| w.gamma[k] * w.x[k]).sum::<f64>() + w.merged_moment.0
}

/// Runs `sim` (a plate held at `theta`, `n` elements) for `steps` steps
/// and returns the mean lift from `from` on by the pressures plus the
/// leading-edge suction's `2 pi A0^2 sin(theta)`, and by the vortex
/// impulse theorem; `each` sees every step's record.
pub fn mean_lifts(
    sim: &mut aeroflutter::Simulation,
    (steps, from): (usize, usize),
    (theta, n): (f64, usize),
    each: &mut dyn FnMut(usize, &aeroflutter::StepRecord),
) -> (f64, f64) {
    let (mut last, mut pressure, mut momentum, mut count) = (0.0, 0.0, 0.0, 0.0);
    for step in 0..steps {
        let r = sim.step().unwrap();
        each(step, &r);
        let now = vortex_impulse(sim);
        if step >= from {
            let suction = 2.0 * std::f64::consts::PI * r.lesp * r.lesp * theta.sin();
            pressure += r.cl + suction;
            momentum += -(now - last) / (0.5 * n as f64);
            count += 1.0;
        }
        last = now;
    }
    (pressure / count, momentum / count)
}
