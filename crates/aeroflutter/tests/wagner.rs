//! The Wagner-function model (`aero.model = "wagner"`) against independent
//! results: Jones's indicial lift after a sudden start, the V-g flutter
//! determinant with Jones's lift-deficiency function, Theodorsen's flutter
//! speed (within the approximation's error, measured here), and the
//! published linear flutter speed of the cubic-spring section of Lee,
//! Price & Wong; the nonlinear springs against the first-order harmonic
//! balance (describing function) of the same linear model.

use aeroflutter::aero::indicial::jones_phi;
use aeroflutter::analysis::lco::SettleOptions;
use aeroflutter::linear::{LinearOptions, eigen_flutter};
use aeroflutter::theory::flutter::{jones_lift_deficiency, vg_flutter, vg_flutter_with};
use aeroflutter::{AeroModel, Case, Motion, Section, Simulation};
use std::f64::consts::PI;

fn wagner(section: Section) -> Case {
    let mut c = Case::table1();
    c.section = section;
    c.aero_model = AeroModel::Wagner;
    c
}

/// The section of Lee, Price & Wong, "Nonlinear aeroelastic analysis of
/// airfoils: bifurcation and chaos", Progress in Aerospace Sciences 35
/// (1999) 205-334 (and Lee, Jiang & Wong, J. Fluids Struct. 13 (1999)
/// 75-101): mu = 100, a_h = -1/2, x_a = 1/4, r_a = 1/2, wbar = 0.2, no
/// structural damping, Jones's approximation of Wagner's function. Their
/// linear flutter speed: U* = U / (b w_a) = 6.2851.
const LEE: Section = Section {
    mass_ratio: 100.0,
    frequency_ratio: 0.2,
    radius_of_gyration: 0.5,
    elastic_axis: -0.5,
    cg_offset: 0.25,
    heave_mass_ratio: 1.0,
    flap: None,
};
const LEE_FLUTTER_SPEED: f64 = 6.2851;

/// A plate started suddenly at a fixed angle carries Jones's
/// `phi(s) 2 pi theta` (s in semichords).
#[test]
fn sudden_start_lift_is_jones_indicial_function() {
    let mut case = wagner(Section::TABLE1);
    case.motion = Motion::Fixed;
    case.preset_angle = 2f64.to_radians();
    case.steps = 600;
    let mut sim = Simulation::new(case.clone()).unwrap();
    let b = case.semichord();
    let mut worst = 0.0f64;
    for _ in 0..case.steps {
        let r = sim.step().unwrap();
        let phi = r.cn / (2.0 * PI * case.preset_angle);
        worst = worst.max((phi - jones_phi(r.time / b)).abs());
    }
    eprintln!("sudden start: largest |Cn / (2 pi theta) - phi_Jones(s)| = {worst:.2e}");
    assert!(worst < 1e-5, "{worst}");
}

/// The eigenvalues of the time-domain model's linearisation cross at the
/// V-g flutter point computed with Jones's C(k) in Theodorsen's harmonic
/// coefficients (an independent derivation of the same aerodynamics), on
/// sections away from the paper's; they differ from Theodorsen's exact
/// C(k) by the approximation's error, measured here; and Lee et al.'s
/// section flutters at their published 6.2851.
#[test]
fn eigen_flutter_speed_is_jones_vg_and_near_theodorsen() {
    let sections = [
        Section::TABLE1,
        LEE,
        Section {
            elastic_axis: 0.0,
            ..Section::TABLE1
        },
        Section {
            mass_ratio: 50.0,
            frequency_ratio: 1.0,
            elastic_axis: -0.2,
            ..Section::TABLE1
        },
        Section {
            mass_ratio: 10.0,
            frequency_ratio: 0.3,
            elastic_axis: -0.5,
            ..Section::TABLE1
        },
    ];
    let mut worst_model = 0.0f64;
    for s in sections {
        let e = eigen_flutter(&wagner(s), &LinearOptions::default()).unwrap();
        let j = vg_flutter_with(&s, jones_lift_deficiency).unwrap();
        let t = vg_flutter(&s).unwrap();
        let model_error = e.flutter_speed / t.reduced_velocity - 1.0;
        eprintln!(
            "mu {} wbar {} a {}: eigen {:.8}, V-g with Jones {:.8}, Theodorsen {:.6} ({:+.2} %)",
            s.mass_ratio,
            s.frequency_ratio,
            s.elastic_axis,
            e.flutter_speed,
            j.reduced_velocity,
            t.reduced_velocity,
            100.0 * model_error
        );
        assert!((e.flutter_speed / j.reduced_velocity - 1.0).abs() < 1e-8);
        assert!((e.flutter_frequency / j.frequency - 1.0).abs() < 1e-7);
        worst_model = worst_model.max(model_error.abs());
    }
    // Jones's fit is within about 1 % of Theodorsen's C(k) (2 % in phase
    // near k = 0.1-0.4); on these sections that moves V_F by 0.3 to 2.5 %.
    assert!(worst_model < 0.03, "{worst_model}");
    let lee = eigen_flutter(&wagner(LEE), &LinearOptions::default()).unwrap();
    assert!((lee.flutter_speed - LEE_FLUTTER_SPEED).abs() < 5e-5);
}

/// The time-domain search (damping of free responses started in the
/// steady state) finds the eigen flutter speed to its bracket tolerance.
#[test]
fn time_domain_flutter_speed_is_the_eigen_one() {
    let case = wagner(Section::TABLE1);
    let eigen = eigen_flutter(&case, &LinearOptions::default()).unwrap();
    let options = aeroflutter::analysis::flutter::FlutterOptions {
        prediction: Some((eigen.flutter_speed, eigen.flutter_frequency)),
        ..Default::default()
    };
    let r = aeroflutter::analysis::flutter::flutter_search(&case, &options, &|_| {}).unwrap();
    eprintln!(
        "time domain {:.7} against eigen {:.7}",
        r.flutter_speed, eigen.flutter_speed
    );
    assert!((r.flutter_speed / eigen.flutter_speed - 1.0).abs() < 2e-5);
}

/// The describing function of a spring: its equivalent linear stiffness
/// over `k_a` for a harmonic pitch of amplitude `a`.
fn cubic_quintic_gain(c3: f64, c5: f64, a: f64) -> f64 {
    1.0 + 0.75 * c3 * a * a + 0.625 * c5 * a.powi(4)
}

fn freeplay_gain(delta: f64, a: f64) -> f64 {
    if a <= delta {
        return 0.0;
    }
    let r = delta / a;
    1.0 - 2.0 / PI * (r.asin() + r * (1.0 - r * r).sqrt())
}

/// The pitch stiffness factor `kappa` at which the linear model is neutral
/// at speed `v`: a stiffness `kappa k_a` is the section with `w_a` scaled
/// by `sqrt(kappa)`, so `V / sqrt(kappa) = V_F(wbar / sqrt(kappa))`.
fn neutral_stiffness(section: Section, v: f64, lo: f64, hi: f64) -> f64 {
    let f = |kappa: f64| {
        let mut s = section;
        s.frequency_ratio /= kappa.sqrt();
        let vf = eigen_flutter(&wagner(s), &LinearOptions::default())
            .unwrap()
            .flutter_speed;
        v / kappa.sqrt() - vf
    };
    let (mut lo, mut hi) = (lo, hi);
    let flo = f(lo);
    assert!(flo * f(hi) < 0.0, "no neutral stiffness in [{lo}, {hi}]");
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if (f(mid) > 0.0) == (flo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Inverts an increasing gain `g(a) = kappa` on `[lo, hi]` by bisection.
fn amplitude_for(g: impl Fn(f64) -> f64, kappa: f64, mut lo: f64, mut hi: f64) -> f64 {
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if g(mid) < kappa {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

fn settled_amplitude(case: &Case) -> f64 {
    let settle = SettleOptions {
        max_cycles: 1500,
        tolerance: 2e-4,
        ..SettleOptions::default()
    };
    let (cycle, _) = aeroflutter::sweep::limit_cycle(case, &settle, 0.0).unwrap();
    assert!(
        cycle.settled && !cycle.at_rest,
        "settled {} at rest {} after {} cycles, last change {}",
        cycle.settled,
        cycle.at_rest,
        cycle.cycles,
        cycle.last_change
    );
    cycle.measures[1].amplitude
}

/// A hardening cubic pitch spring: above the linear flutter speed the
/// response settles on a limit cycle whose pitch amplitude is the harmonic
/// balance's to its first-order error (which vanishes at the onset and
/// grows with the speed). The cubic is strong (300) so that the cycles stay
/// within a few degrees, where the paper's large-angle structural terms do
/// not matter; with Lee et al.'s 3 the same cycles are ten times larger and
/// those terms lower them (printed: the model is otherwise homogeneous, so
/// without them `A sqrt(c)` would not depend on `c`).
#[test]
fn hardening_cubic_limit_cycles_follow_the_harmonic_balance() {
    let amplitude = |c3: f64, ratio: f64| {
        let v = ratio * LEE_FLUTTER_SPEED;
        let kappa = neutral_stiffness(LEE, v, 1.0, 4.0);
        let hb = amplitude_for(|a| cubic_quintic_gain(c3, 0.0, a), kappa, 0.0, 10.0);
        let mut c = wagner(LEE);
        c.springs.pitch_cubic = c3;
        c.reduced_velocity = v;
        // Released at 80 % of the predicted amplitude (the approach to a
        // cycle near the onset is slow).
        c.initial.alpha = 0.8 * hb;
        (settled_amplitude(&c), hb)
    };
    for (ratio, tolerance) in [(1.05, 0.01), (1.2, 0.04), (1.5, 0.07)] {
        let (a, hb) = amplitude(300.0, ratio);
        eprintln!(
            "cubic 300, V / V_F = {ratio}: pitch amplitude {a:.5} rad, harmonic balance {hb:.5} ({:+.2} %)",
            100.0 * (a / hb - 1.0)
        );
        assert!((a / hb - 1.0).abs() < tolerance, "{a} {hb}");
    }
    let (small, _) = amplitude(300.0, 1.2);
    let (large, hb) = amplitude(3.0, 1.2);
    eprintln!(
        "cubic 3, V / V_F = 1.2: pitch amplitude {large:.4} rad ({:.1} deg), harmonic balance {hb:.4}; \
         A sqrt(c): {:.4} against {:.4} at cubic 300",
        large.to_degrees(),
        large * 3f64.sqrt(),
        small * 300f64.sqrt()
    );
    assert!(large * 3f64.sqrt() < small * 300f64.sqrt());
}

/// A softening cubic bounded by a hardening quintic (`1 - 400 a^2 +
/// 240000 a^4`): a subcritical Hopf bifurcation at the linear flutter
/// speed. Sweeping up, the section rests until the flutter speed and
/// jumps onto a large cycle; sweeping down, it keeps the cycle down to the
/// fold of the harmonic balance (where the equivalent stiffness is least),
/// and the classification says subcritical.
#[test]
fn softening_spring_gives_a_subcritical_hopf_with_hysteresis() {
    use aeroflutter::analysis::hopf::{HopfCharacter, classify};
    use aeroflutter::analysis::lco::continuation;
    let (c3, c5) = (-400.0, 240000.0);
    let mut case = wagner(LEE);
    case.springs.pitch_cubic = c3;
    case.springs.pitch_quintic = c5;
    let step = 0.1;
    let speeds: Vec<f64> = (0..=12).map(|i| 5.4 + step * i as f64).collect();
    let settle = SettleOptions::default();
    let branch = |speeds: &[f64]| -> Vec<(f64, f64)> {
        let mut c = case.clone();
        c.reduced_velocity = speeds[0];
        let mut system = aeroflutter::sweep::Aeroelastic::start(&c, 0.0).unwrap();
        continuation(&mut system, speeds, &settle, false, &mut |_| {})
            .unwrap()
            .iter()
            .map(|p| {
                let a = if p.cycle.at_rest {
                    0.0
                } else {
                    p.cycle.measures[1].amplitude
                };
                (p.parameter, a)
            })
            .collect()
    };
    let up = branch(&speeds);
    let down_speeds: Vec<f64> = speeds.iter().rev().copied().collect();
    let down = branch(&down_speeds);
    eprintln!("up {up:.4?}\ndown {down:.4?}");
    assert_eq!(classify(&up, &down, 1e-5), HopfCharacter::Subcritical);
    // The harmonic balance: the least equivalent stiffness (the fold) and
    // the stable cycle's amplitude at 6.0.
    let a_min = (0.6 * -c3 / c5).sqrt();
    let kappa_min = cubic_quintic_gain(c3, c5, a_min);
    let fold = {
        // V at which the linear model is neutral with stiffness kappa_min.
        let (mut lo, mut hi) = (0.8 * LEE_FLUTTER_SPEED, LEE_FLUTTER_SPEED);
        for _ in 0..40 {
            let mid = 0.5 * (lo + hi);
            if neutral_stiffness(LEE, mid, 0.3, 1.0) < kappa_min {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    };
    let oscillating =
        |v: f64, b: &[(f64, f64)]| b.iter().any(|p| (p.0 - v).abs() < 1e-9 && p.1 > 0.01);
    let lowest_down = down
        .iter()
        .filter(|p| p.1 > 0.01)
        .map(|p| p.0)
        .fold(f64::INFINITY, f64::min);
    let first_up = up
        .iter()
        .filter(|p| p.1 > 0.01)
        .map(|p| p.0)
        .fold(f64::INFINITY, f64::min);
    eprintln!(
        "hysteresis: the down sweep oscillates from {lowest_down:.2} (harmonic-balance fold {fold:.3}); \
         the up sweep jumps at {first_up:.2} (linear flutter speed {LEE_FLUTTER_SPEED})"
    );
    assert!((lowest_down - fold).abs() <= step, "{lowest_down} {fold}");
    assert!(first_up >= LEE_FLUTTER_SPEED && first_up - LEE_FLUTTER_SPEED <= step + 1e-9);
    assert!(oscillating(6.0, &down) && !oscillating(6.0, &up));
    let kappa = neutral_stiffness(LEE, 6.0, 0.3, 1.0);
    let hb = amplitude_for(|a| cubic_quintic_gain(c3, c5, a), kappa, a_min, 1.0);
    let a = down.iter().find(|p| (p.0 - 6.0).abs() < 1e-9).unwrap().1;
    eprintln!("stable cycle at 6.0: {a:.5} rad, harmonic balance {hb:.5}");
    assert!((a / hb - 1.0).abs() < 0.03, "{a} {hb}");
}

/// Pitch freeplay: limit cycles below the linear flutter speed, with an
/// amplitude proportional to the freeplay (the system is otherwise
/// linear) and near the harmonic balance's.
#[test]
fn freeplay_limit_cycles_below_the_flutter_speed() {
    let ratio = 0.8;
    let v = ratio * LEE_FLUTTER_SPEED;
    let kappa = neutral_stiffness(LEE, v, 0.05, 1.0);
    let at = |delta_deg: f64| {
        let mut c = wagner(LEE);
        c.reduced_velocity = v;
        c.springs.pitch_freeplay = delta_deg.to_radians();
        c.initial.alpha = (4.0 * delta_deg).to_radians();
        settled_amplitude(&c) / delta_deg.to_radians()
    };
    let hb = amplitude_for(|a| freeplay_gain(1.0, a), kappa, 1.0, 1e3);
    let (a1, a2) = (at(0.5), at(1.0));
    eprintln!(
        "freeplay, V / V_F = {ratio}: amplitude / delta {a1:.4} (0.5 deg), {a2:.4} (1 deg); harmonic balance {hb:.4}"
    );
    assert!((a1 / a2 - 1.0).abs() < 5e-3, "{a1} {a2}");
    assert!((a1 / hb - 1.0).abs() < 0.1, "{a1} {hb}");
}
