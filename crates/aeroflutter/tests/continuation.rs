//! Continuation of limit cycles (`aeroflutter::continuation`) in the
//! Wagner model, against independent results: the normal form of the Hopf
//! point (multilinear forms at the equilibrium, no orbit), time marching
//! by Hamming's scheme (the stable branches, their stability and the
//! threshold the unstable branch sets), the shooting's own convergence in
//! its steps per period, and the mirror symmetry of the preset angle.

mod common;

use aeroflutter::analysis::lco::refined_extremes;
use aeroflutter::continuation::{
    BranchPoint, Continuation, ContinuationOptions, EventKind, continue_from_hopf,
};
use aeroflutter::coupling::section_state;
use aeroflutter::linear::{LinearOptions, eigen_flutter};
use aeroflutter::{AeroModel, Case, Section, State};

/// Lee's section (mu 100, a -0.5, x_a 0.25, r_a 0.5, w_h / w_a 0.2) in the
/// Wagner model with a nonlinear pitch spring.
fn lee(cubic: f64, quintic: f64) -> Case {
    let mut case = Case::table1();
    case.section = Section::LEE;
    case.aero_model = AeroModel::Wagner;
    case.springs.pitch_cubic = cubic;
    case.springs.pitch_quintic = quintic;
    case
}

fn continued(case: &Case, options: &ContinuationOptions) -> Continuation {
    let f = eigen_flutter(case, &LinearOptions::default()).expect("a flutter speed");
    continue_from_hopf(
        case,
        f.flutter_speed,
        f.flutter_frequency,
        options,
        &mut |_| {},
    )
    .expect("a branch")
}

fn options(lo: f64, hi: f64) -> ContinuationOptions {
    let mut o = ContinuationOptions::default();
    o.branch.speeds = (lo, hi);
    o
}

/// The pitch amplitude and frequency (over `w_alpha`) of the last
/// `periods` periods of a run of `case` from `initial` at `speed`, marched
/// by Hamming's scheme for `steps` steps.
fn marched(case: &Case, speed: f64, initial: State, steps: usize, periods: f64) -> (f64, f64) {
    let mut c = case.clone();
    c.reduced_velocity = speed;
    c.initial = initial;
    c.steps = steps;
    let h = common::run(c.clone());
    let w_alpha = 2.0 / (c.aero.elements as f64 * speed);
    let period_steps = 2.0 * std::f64::consts::PI / (0.5 * w_alpha) / c.aero.time_step;
    let tail = &h.alpha[h.alpha.len() - (periods * period_steps) as usize..];
    let (lo, hi) = refined_extremes(tail);
    let mean = 0.5 * (lo + hi);
    // Upward crossings of the mean give the frequency.
    let ups: Vec<f64> = (1..tail.len())
        .filter(|&i| tail[i - 1] < mean && tail[i] >= mean)
        .map(|i| i as f64 - (tail[i] - mean) / (tail[i] - tail[i - 1]))
        .collect();
    let period = (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64 * c.aero.time_step;
    (
        0.5 * (hi - lo),
        2.0 * std::f64::consts::PI / period / w_alpha,
    )
}

fn stable_orbit(c: &Continuation, case: &Case, speed: f64) -> BranchPoint {
    let orbits = c.orbits_at(case, 0, speed).expect("orbits");
    orbits
        .into_iter()
        .find(|o| o.stable)
        .expect("a stable orbit at the speed")
}

/// Near the Hopf point the branch's amplitude is the normal form's,
/// `2 sqrt(-sigma' (V - V_F) / Re c1)`, from the first Lyapunov
/// coefficient computed at the equilibrium alone; a hardening spring is
/// supercritical, a softening one subcritical (Lee, Price & Wong 1999),
/// and on two sections away from the paper's.
#[test]
fn normal_form_predicts_the_branch_near_the_hopf_point() {
    let mut other = Case::table1();
    other.aero_model = AeroModel::Wagner;
    other.springs.pitch_cubic = 10.0;
    other.section.frequency_ratio = 0.5;
    for (case, supercritical) in [
        (lee(3.0, 0.0), true),
        (lee(-400.0, 240000.0), false),
        (other, true),
    ] {
        let c = continued(&case, &options(0.0, f64::INFINITY));
        let hopf = &c.hopf;
        assert_eq!(hopf.is_supercritical(), supercritical, "{}", hopf.lyapunov);
        // The first orbits lie on the side the coefficient says.
        let p = c.branches[0]
            .points
            .iter()
            .find(|p| p.measures.pitch_amplitude > 0.01)
            .expect("an orbit of 0.01 rad");
        let side = (p.reduced_velocity - hopf.speed) * hopf.crossing_rate;
        assert_eq!(side > 0.0, supercritical);
        let predicted = hopf
            .predicted_pitch_amplitude(p.reduced_velocity)
            .expect("a predicted amplitude");
        let a = p.measures.pitch_amplitude;
        println!(
            "V_F {:.6} l1 {:.4e}: at V = {:.6} amplitude {a:.6}, normal form {predicted:.6}",
            hopf.speed, hopf.lyapunov, p.reduced_velocity
        );
        assert!(
            (predicted / a - 1.0).abs() < 0.03,
            "{predicted} against {a}"
        );
        // The Hopf point is the linear model's flutter speed.
        let f = eigen_flutter(&case, &LinearOptions::default()).unwrap();
        assert!((hopf.speed / f.flutter_speed - 1.0).abs() < 1e-6);
    }
}

/// Lee's section with a hardening cubic (3): the stable branch against
/// long time marching (Hamming's scheme, from a small pitch) at 1.05, 1.2
/// and 1.5 V_F, amplitude within 0.2 % and frequency within 0.1 %.
#[test]
fn stable_branch_matches_time_marching() {
    let case = lee(3.0, 0.0);
    let c = continued(&case, &options(0.0, 14.0));
    let v_f = c.hopf.speed;
    for factor in [1.05, 1.2, 1.5] {
        let v = factor * v_f;
        let o = stable_orbit(&c, &case, v);
        let start = State {
            alpha: 0.05,
            ..State::default()
        };
        let (a, f) = marched(&case, v, start, 120_000, 5.0);
        println!(
            "{factor} V_F: continuation {:.6} rad at {:.6} w_alpha, marching {a:.6} at {f:.6}",
            o.measures.pitch_amplitude, o.frequency
        );
        assert!((a / o.measures.pitch_amplitude - 1.0).abs() < 2e-3);
        assert!((f / o.frequency - 1.0).abs() < 1e-3);
        assert!((o.multipliers.trivial - 1.0).norm() < 1e-6);
    }
}

/// Lee's section, hardening cubic: the branch folds twice, between 1.58
/// and 1.77 V_F; the middle part is unstable. Marching confirms each
/// stability: at 1.7 V_F a run from a small pitch settles on the lower
/// cycle (about 0.6 w_alpha), one from the upper orbit's pitch on the upper
/// (about 0.47 w_alpha); at 1.8 V_F only the upper is left. The folds move
/// by less than 1e-4 in V with twice the steps per period.
#[test]
fn hardening_branch_folds_into_a_second_cycle() {
    let case = lee(3.0, 0.0);
    let c = continued(&case, &options(0.0, 14.0));
    let v_f = c.hopf.speed;
    let folds: Vec<f64> = c.branches[0]
        .events
        .iter()
        .filter(|e| e.kind == EventKind::Fold)
        .map(|e| e.reduced_velocity)
        .collect();
    assert_eq!(folds.len(), 2, "{folds:?}");
    assert!(
        (1.7..1.85).contains(&(folds[0] / v_f)),
        "{}",
        folds[0] / v_f
    );
    assert!(
        (1.5..1.65).contains(&(folds[1] / v_f)),
        "{}",
        folds[1] / v_f
    );
    for e in &c.branches[0].events {
        let err = e.discretisation_error.expect("relocated");
        assert!(err + e.bracket < 1e-4, "{err}");
    }
    let mut fine = options(0.0, 14.0);
    fine.steps_per_period = 512;
    let c2 = continued(&case, &fine);
    let folds2: Vec<f64> = c2.branches[0]
        .events
        .iter()
        .map(|e| e.reduced_velocity)
        .collect();
    for (a, b) in folds.iter().zip(&folds2) {
        assert!((a - b).abs() < 1e-4, "{a} {b}");
    }
    // Three orbits at 1.7 V_F: stable, unstable, stable.
    let v = 1.7 * v_f;
    let orbits = c.orbits_at(&case, 0, v).unwrap();
    assert_eq!(orbits.len(), 3);
    let stable: Vec<bool> = orbits.iter().map(|o| o.stable).collect();
    assert_eq!(stable, [true, false, true]);
    let (lower, upper) = (&orbits[0], &orbits[2]);
    assert!(
        (0.55..0.65).contains(&lower.frequency),
        "{}",
        lower.frequency
    );
    assert!(
        (0.42..0.52).contains(&upper.frequency),
        "{}",
        upper.frequency
    );
    let from_rest = marched(
        &case,
        v,
        State {
            alpha: 0.05,
            ..State::default()
        },
        150_000,
        5.0,
    );
    assert!((from_rest.0 / lower.measures.pitch_amplitude - 1.0).abs() < 2e-3);
    let s = &upper.state;
    let from_upper = marched(&case, v, section_state(s), 150_000, 5.0);
    println!(
        "1.7 V_F: lower {:.5} (marched {:.5}), upper {:.5} at {:.4} (marched {:.5} at {:.4})",
        lower.measures.pitch_amplitude,
        from_rest.0,
        upper.measures.pitch_amplitude,
        upper.frequency,
        from_upper.0,
        from_upper.1
    );
    assert!((from_upper.0 / upper.measures.pitch_amplitude - 1.0).abs() < 2e-3);
    assert!((from_upper.1 / upper.frequency - 1.0).abs() < 1e-3);
    let up = c.orbits_at(&case, 0, 1.8 * v_f).unwrap();
    assert_eq!(up.len(), 1);
    assert!(
        (0.45..0.52).contains(&up[0].frequency),
        "{}",
        up[0].frequency
    );
}

/// The softening spring (cubic -400, quintic 240000): subcritical; the
/// unstable branch runs from the Hopf point down to a fold near 0.91 V_F,
/// where it meets the stable outer branch. Marching at 0.96 V_F: from the
/// outer orbit's pitch the run stays on it (amplitude within 0.5 %); from
/// the equilibrium pushed along the unstable orbit's section state (its
/// aerodynamic states left steady), half of the way decays to rest and
/// twice the way grows to the outer cycle.
#[test]
fn softening_spring_is_subcritical_with_a_fold() {
    let case = lee(-400.0, 240000.0);
    let c = continued(&case, &options(0.0, 7.0));
    let v_f = c.hopf.speed;
    assert!(!c.hopf.is_supercritical());
    let fold = c.branches[0]
        .events
        .iter()
        .find(|e| e.kind == EventKind::Fold)
        .expect("a fold");
    println!(
        "fold at V = {:.6} ({:.5} V_F)",
        fold.reduced_velocity,
        fold.reduced_velocity / v_f
    );
    assert!((0.85..0.95).contains(&(fold.reduced_velocity / v_f)));
    assert!(fold.bracket + fold.discretisation_error.unwrap() < 1e-4);
    // Between the Hopf point and the fold the branch is unstable.
    for p in &c.branches[0].points {
        if p.arclength > 0.0 && p.measures.pitch_amplitude < 0.8 * fold.pitch_amplitude {
            assert!(!p.stable, "V = {}", p.reduced_velocity);
        }
    }
    let v = 0.96 * v_f;
    let orbits = c.orbits_at(&case, 0, v).unwrap();
    let inner = orbits
        .iter()
        .find(|o| !o.stable)
        .expect("the unstable orbit");
    let outer = orbits.iter().find(|o| o.stable).expect("the stable orbit");
    let s = &outer.state;
    let (a, _) = marched(&case, v, section_state(s), 120_000, 5.0);
    println!(
        "0.96 V_F: outer {:.6} marched {a:.6}, inner {:.6}",
        outer.measures.pitch_amplitude, inner.measures.pitch_amplitude
    );
    assert!((a / outer.measures.pitch_amplitude - 1.0).abs() < 5e-3);
    let along = |k: f64| State {
        h: k * inner.state[0],
        alpha: k * inner.state[1],
        h_dot: k * inner.state[2],
        alpha_dot: k * inner.state[3],
        ..State::default()
    };
    let (below, _) = marched(&case, v, along(0.5), 120_000, 5.0);
    let (above, _) = marched(&case, v, along(2.0), 120_000, 5.0);
    println!("threshold: 0.5 -> {below:.3e}, 2 -> {above:.6}");
    assert!(below < 1e-3 * inner.measures.pitch_amplitude);
    assert!((above / outer.measures.pitch_amplitude - 1.0).abs() < 5e-3);
}

/// Preset angles of +2 and -2 degrees give mirrored branches: the same
/// amplitudes and periods, opposite mean pitch.
#[test]
fn preset_angles_mirror() {
    let mut plus = lee(3.0, 0.0);
    plus.preset_angle = 2f64.to_radians();
    let mut minus = plus.clone();
    minus.preset_angle = -plus.preset_angle;
    let a = continued(&plus, &options(0.0, 9.0));
    let b = continued(&minus, &options(0.0, 9.0));
    assert!((a.hopf.speed - b.hopf.speed).abs() < 1e-9 * a.hopf.speed);
    let v = 1.2 * a.hopf.speed;
    let (p, q) = (stable_orbit(&a, &plus, v), stable_orbit(&b, &minus, v));
    assert!(
        p.measures.pitch_mean.abs() > 1e-3,
        "{}",
        p.measures.pitch_mean
    );
    assert!(
        (p.measures.pitch_mean + q.measures.pitch_mean).abs()
            < 1e-8 * p.measures.pitch_amplitude.max(1.0)
    );
    // The mirrored orbit starts at a pitch minimum instead of a maximum,
    // so its samples fall elsewhere: the refined extremes agree to the
    // sampling's error (256 samples a period).
    let r = p.measures.pitch_amplitude / q.measures.pitch_amplitude - 1.0;
    println!("mirror: amplitudes differ by {r:.2e}");
    assert!(r.abs() < 1e-6);
    assert!((p.period / q.period - 1.0).abs() < 1e-9);
}

/// A section with a free flap whose mode flutters (Table 1 with a flap at
/// 75 % chord, `w_b / w_a = 1.5`, `x_b = 0.0125`, `r_b = 0.25`) and a
/// softening cubic flap spring (-20) in the Wagner model: supercritical,
/// its branch from the Hopf point (V_F 1.7156) stable up to a
/// Neimark-Sacker point at 1.033 V_F. The stable orbits, with their
/// Floquet multipliers, against long time marching (Hamming's scheme, from
/// the orbit's flap amplitude) at 1.01 and 1.025 V_F: pitch and flap
/// amplitudes within 0.2 %.
#[test]
fn flap_branch_matches_time_marching() {
    let mut case = Case::table1();
    case.aero_model = AeroModel::Wagner;
    case.section.flap = Some(aeroflutter::section::Flap {
        hinge: 0.5,
        frequency_ratio: 1.5,
        static_unbalance: 0.0125,
        radius_of_gyration: 0.25,
        preset_angle: 0.0,
        motion: aeroflutter::section::FlapMotion::Free,
    });
    case.springs.flap_cubic = -20.0;
    let c = continued(&case, &options(0.0, 1.8));
    let v_f = c.hopf.speed;
    assert!(c.hopf.is_supercritical(), "{}", c.hopf.lyapunov);
    for factor in [1.015, 1.025] {
        let v = factor * v_f;
        let o = stable_orbit(&c, &case, v);
        let flap = o.measures.flap_amplitude.expect("the flap's amplitude");
        let mut m = case.clone();
        m.reduced_velocity = v;
        m.initial = State {
            beta: flap,
            ..State::default()
        };
        // A quarter of the case's step (about 220 steps per period): near
        // the Hopf point the amplitude feels the integrator's own damping.
        m.aero.time_step = 0.25;
        m.steps = 400_000;
        let h = common::run(m);
        let tail = |x: &[f64]| {
            let (lo, hi) = refined_extremes(&x[x.len() - 20_000..]);
            0.5 * (hi - lo)
        };
        let (a, b) = (tail(&h.alpha), tail(&h.beta));
        println!(
            "{factor} V_F = {v:.5}: continuation pitch {:.6} flap {flap:.6} rad (largest \
             multiplier {:.4}), marching pitch {a:.6} flap {b:.6}",
            o.measures.pitch_amplitude,
            o.multipliers.others[0].norm()
        );
        assert!(o.stable && o.multipliers.others[0].norm() < 1.0);
        assert!((a / o.measures.pitch_amplitude - 1.0).abs() < 2e-3);
        assert!((b / flap - 1.0).abs() < 2e-3);
        // The trivial multiplier, the shooting's own accuracy.
        let trivial = (o.multipliers.trivial - 1.0).norm();
        println!("trivial multiplier's distance from 1: {trivial:.1e}");
        assert!(trivial < 1e-5, "{trivial}");
    }
}
