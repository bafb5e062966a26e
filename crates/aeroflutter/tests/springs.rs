//! Nonlinear springs and structural damping (`[structure]`): the damping
//! against the exact decay of a damped oscillator, in the time domain and
//! in the linear model; a hardening cubic pitch spring limiting the limit
//! cycle; bad input naming its key.

use aeroflutter::analysis::lco::SettleOptions;
use aeroflutter::linear::{LinearOptions, track_branches};
use aeroflutter::structure::Springs;
use aeroflutter::{Case, Simulation};

/// In vacuo (mass ratio 1e9) with the pitch and plunge decoupled
/// (cg_offset 0), the pitch response decays with the logarithmic decrement
/// of a damped oscillator, `2 pi zeta / sqrt(1 - zeta^2)`, and the linear
/// model's pitch branch has damping ratio zeta.
#[test]
fn structural_damping_gives_the_damped_oscillator_decay() {
    let zeta = 0.02;
    let mut case = Case::table1();
    case.aero.elements = 10;
    case.section.mass_ratio = 1e9;
    case.section.cg_offset = 0.0;
    case.springs = Springs {
        pitch_damping: zeta,
        ..Springs::default()
    };
    case.steps = 4000;
    let mut sim = Simulation::new(case.clone()).unwrap();
    let mut alpha = vec![sim.current().alpha];
    for _ in 0..case.steps {
        alpha.push(sim.step().unwrap().alpha);
    }
    // Successive maxima (parabolic peak values).
    let mut peaks = Vec::new();
    for i in 1..alpha.len() - 1 {
        if alpha[i] > alpha[i - 1] && alpha[i] >= alpha[i + 1] && alpha[i] > 0.0 {
            let (a, b, c) = (alpha[i - 1], alpha[i], alpha[i + 1]);
            peaks.push(b + 0.125 * (a - c) * (a - c) / (2.0 * b - a - c));
        }
    }
    assert!(peaks.len() > 10, "{}", peaks.len());
    let cycles = (peaks.len() - 3) as f64;
    let decrement = (peaks[1] / peaks[peaks.len() - 2]).ln() / cycles;
    let exact = 2.0 * std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt();
    eprintln!("log decrement {decrement:.6} against {exact:.6}");
    assert!(
        (decrement / exact - 1.0).abs() < 2e-3,
        "{decrement} {exact}"
    );
    // The linear model's pitch branch (the upper one in vacuo).
    let points = track_branches(&case, &[2.0], &LinearOptions::default()).unwrap();
    let pitch = points[0]
        .iter()
        .max_by(|p, q| p.frequency.total_cmp(&q.frequency))
        .unwrap();
    eprintln!("linear model: pitch branch damping {:.6}", pitch.damping);
    assert!((pitch.damping - zeta).abs() < 1e-4, "{}", pitch.damping);
}

fn amplitude(case: &Case) -> f64 {
    let settle = SettleOptions::default();
    let (cycle, _) = aeroflutter::sweep::limit_cycle(case, &settle, 0.0).unwrap();
    assert!(cycle.settled, "not settled: {cycle:?}");
    cycle.measures[1].amplitude
}

/// Above the flutter speed a hardening cubic pitch spring limits the limit
/// cycle: its pitch amplitude is smaller than with the linear spring at the
/// same speed, and grows with the speed.
#[test]
fn a_hardening_pitch_spring_limits_the_limit_cycle() {
    let mut case = Case::table1();
    case.aero.elements = 10;
    case.aero.wake_length = 40.0;
    case.initial.alpha = 2f64.to_radians();
    let linear = {
        let mut c = case.clone();
        c.reduced_velocity = 2.15;
        amplitude(&c)
    };
    case.springs.pitch_cubic = 20.0;
    let at = |v: f64| {
        let mut c = case.clone();
        c.reduced_velocity = v;
        amplitude(&c)
    };
    let (a1, a2) = (at(2.10), at(2.15));
    eprintln!(
        "pitch amplitude: linear spring {linear:.5} rad at 2.15; cubic 20: {a1:.5} at 2.10, {a2:.5} at 2.15"
    );
    assert!(a2 < 0.8 * linear, "{a2} {linear}");
    assert!(a1 < a2);
}

/// Bad input names the key: a negative freeplay, a softening spring so
/// strong that the static equilibrium at the case's speed and preset
/// angle vanishes.
#[test]
fn bad_springs_are_refused_naming_the_key() {
    let load = |sets: &[&str]| {
        aeroflutter::config::load_text(
            None,
            &sets
                .iter()
                .map(std::string::ToString::to_string)
                .collect::<Vec<_>>(),
        )
    };
    let e = load(&["structure.pitch_freeplay_deg=-1"]).unwrap_err();
    assert!(
        e.to_string().contains("structure.pitch_freeplay_deg"),
        "{e}"
    );
    let e = load(&["structure.pitch_damping=-0.1"]).unwrap_err();
    assert!(e.to_string().contains("structure.pitch_damping"), "{e}");
    let e = load(&["structure.pitch_cubic=-5000", "flow.preset_angle_deg=4"]).unwrap_err();
    assert!(
        e.to_string().contains("structure.pitch_cubic")
            && e.to_string().contains("no static equilibrium"),
        "{e}"
    );
    // A mild softening keeps an equilibrium.
    assert!(load(&["structure.pitch_cubic=-5", "flow.preset_angle_deg=4"]).is_ok());
}

/// Pitch freeplay: the describing function's limit cycle (harmonic
/// balance of the freeplay spring with the linear model) against the
/// time domain's on its stable branch, and its onset well below the stiff
/// section's flutter speed.
#[test]
fn freeplay_limit_cycles_follow_the_describing_function() {
    use aeroflutter::linear::freeplay::freeplay_analysis;
    let mut case = Case::table1();
    case.springs.pitch_freeplay = 1f64.to_radians();
    let df = freeplay_analysis(&case, &LinearOptions::default());
    let stiff = df.stiff_flutter_speed.unwrap();
    let onset = df.onset_speed.unwrap();
    eprintln!("stiff V_F {stiff:.4}, describing-function onset {onset:.4}");
    assert!((stiff - 2.0857).abs() < 1e-3, "{stiff}");
    assert!(onset > 0.1 * stiff && onset < 0.5 * stiff, "{onset}");
    // The stable branch (amplitude rising with speed), interpolated at V.
    let v = 1.2;
    let stable: Vec<_> = df
        .curve
        .iter()
        .filter(|p| p.pitch_amplitude.unwrap() > df.onset_pitch_amplitude.unwrap())
        .collect();
    let w = stable
        .windows(2)
        .find(|w| w[0].reduced_velocity <= v && w[1].reduced_velocity >= v)
        .unwrap();
    let t = (v - w[0].reduced_velocity) / (w[1].reduced_velocity - w[0].reduced_velocity);
    let (a0, a1) = (w[0].pitch_amplitude.unwrap(), w[1].pitch_amplitude.unwrap());
    let predicted = a0 + t * (a1 - a0);
    case.reduced_velocity = v;
    case.initial.alpha = 3f64.to_radians();
    let measured = amplitude(&case);
    eprintln!(
        "V = {v}: pitch amplitude {:.3} deg (time domain) vs {:.3} deg (describing function)",
        measured.to_degrees(),
        predicted.to_degrees()
    );
    assert!(((measured - predicted) / measured).abs() < 0.05);
}
