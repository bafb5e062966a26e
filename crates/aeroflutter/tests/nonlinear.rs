//! Limit cycles of the Table 1 section and the mirror symmetry of wakes.

mod common;

use aeroflutter::aero::lattice::WakeMethod;
use aeroflutter::analysis::lco::SettleOptions;
use aeroflutter::sweep::limit_cycle;
use aeroflutter::{Case, Simulation};

fn lco(elements: usize) -> aeroflutter::analysis::lco::LimitCycle {
    let mut case = Case::table1();
    case.aero.elements = elements;
    case.aero.wake_length = 60.0;
    case.reduced_velocity = 2.21;
    case.preset_angle = 4f64.to_radians();
    let (cycle, _) = limit_cycle(&case, &SettleOptions::default(), 40.0).expect("runs");
    let w = cycle.frequency / case.pitch_frequency();
    eprintln!(
        "{elements} elements: settled {} after {} steps; w = {w:.4} w_alpha; amplitudes h {:.4} chords, alpha {:.4} rad, cl {:.4}, cm {:.4}",
        cycle.settled,
        cycle.steps,
        cycle.measures[0].amplitude / elements as f64,
        cycle.measures[1].amplitude,
        cycle.measures[4].amplitude,
        cycle.measures[5].amplitude
    );
    cycle
}

/// Preset angle 4 degrees, V = 2.21 (above flutter, 2.118 at 20 elements):
/// the response settles on a one-frequency limit cycle near the flutter
/// frequency, and its amplitudes agree between 10 and 20 elements.
#[test]
fn table1_at_4_degrees_and_v_2_21_settles_on_a_limit_cycle() {
    let (c10, c20) = (lco(10), lco(20));
    for c in [&c10, &c20] {
        assert!(c.settled && !c.at_rest, "settled limit cycle");
        assert!(c.last_change < 1e-3);
        assert!(c.measures[1].amplitude > 0.1, "a finite pitch amplitude");
        assert!(
            (c.measures[1].peaks_per_period - 1.0).abs() < 0.2,
            "one frequency: {}",
            c.measures[1].peaks_per_period
        );
    }
    let w20 = c20.frequency * (20.0 * 2.21 / 2.0);
    assert!((w20 / 0.81 - 1.0).abs() < 0.05, "frequency {w20} w_alpha");
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    assert!(
        rel(c10.measures[1].amplitude, c20.measures[1].amplitude) < 0.03,
        "pitch amplitude, 10 vs 20 elements"
    );
    // Plunge in chords (element lengths over elements).
    assert!(
        rel(
            c10.measures[0].amplitude / 10.0,
            c20.measures[0].amplitude / 20.0
        ) < 0.05,
        "plunge amplitude"
    );
    assert!(
        rel(c10.measures[4].amplitude, c20.measures[4].amplitude) < 0.05,
        "lift amplitude"
    );
}

/// Preset angles +5 and -5 degrees (perturbations mirrored) give mirror
/// images of the wake: same x, opposite y and circulation, to the last bit,
/// with direct summation and with the multipole method (whose tree of a
/// mirrored wake is the mirrored tree).
#[test]
fn wakes_of_plus_and_minus_5_degrees_are_mirror_images() {
    for method in [WakeMethod::Direct, WakeMethod::Fmm] {
        let mut plus = Case::table1();
        plus.aero.elements = 10;
        plus.aero.wake_method = method;
        plus.reduced_velocity = 2.22;
        plus.preset_angle = 5f64.to_radians();
        plus.about_equilibrium = true;
        plus.hold_steps = 100;
        plus.steps = 700;
        let mut minus = plus.clone();
        minus.preset_angle = -plus.preset_angle;
        minus.initial.alpha = -plus.initial.alpha;
        let run = |c: Case| {
            let mut s = Simulation::new(c).unwrap();
            for _ in 0..700 {
                s.step().unwrap();
            }
            s.wake().clone()
        };
        let (p, m) = (run(plus), run(minus));
        assert_eq!(p.len(), m.len());
        let mut worst: f64 = 0.0;
        for i in 0..p.len() {
            worst = worst
                .max((p.x[i] - m.x[i]).abs())
                .max((p.y[i] + m.y[i]).abs())
                .max((p.gamma[i] + m.gamma[i]).abs());
        }
        eprintln!(
            "{method:?}: wake mirror defect {worst:e} over {} vortices",
            p.len()
        );
        assert_eq!(worst, 0.0, "{method:?}");
        assert!(p.y.iter().any(|y| y.abs() > 0.5), "the wake is not trivial");
    }
}
