//! Leading-edge shedding at its defaults (only `aero.leading_edge =
//! "lesp"` set): the vortex core follows the discretisation, and the loads
//! stay bounded and agree with the vortex impulse theorem.

mod common;

use aeroflutter::Simulation;
use aeroflutter::analysis::load_guard::LoadSpikes;

/// The case of `sets` with shedding on and nothing else changed.
fn case(sets: &[&str]) -> aeroflutter::Case {
    let mut all = vec!["aero.leading_edge=lesp".to_string()];
    all.extend(sets.iter().map(ToString::to_string));
    aeroflutter::config::load_text(None, &all).unwrap().case
}

/// A plate held at 16 deg sheds in every step; with the default core
/// (1.3 element lengths at `dtau = 1`) its lift stays below 3 after the
/// first 2 semichords (with the attached flow's 0.05 it ran from -814 to
/// 1879), no step is a load spike, and the mean of the pressures' lift
/// plus the suction's is within 2 % of the vortex impulse theorem's over
/// the last half of 75 semichords.
#[test]
fn a_held_plate_sheds_with_bounded_loads_at_the_defaults() {
    let c = case(&[
        "motion.kind=fixed",
        "flow.preset_angle_deg=16",
        "run.steps=1500",
    ]);
    assert_eq!(c.aero.core.radius, 1.3);
    assert!(matches!(
        c.aero.far_wake,
        aeroflutter::aero::lattice::FarWake::Amalgamate(_)
    ));
    let (n, theta, steps) = (c.aero.elements, c.preset_angle, c.steps);
    let mut sim = Simulation::new(c).unwrap();
    let mut spikes = LoadSpikes::default();
    let mut largest: f64 = 0.0;
    let (pressure, momentum) =
        common::mean_lifts(&mut sim, (steps, steps / 2), (theta, n), &mut |step, r| {
            if step >= 20 {
                largest = largest.max(r.cl.abs());
            }
            spikes.add(step, r.cl, r.cm, theta);
        });
    eprintln!("largest |cl| {largest:.3}; mean lift {pressure:.4}, impulse {momentum:.4}");
    assert!(largest < 3.0, "{largest}");
    assert_eq!(spikes.count, 0, "{spikes:?}");
    assert!(
        (pressure / momentum - 1.0).abs() < 0.02,
        "{pressure} against {momentum}"
    );
}

/// Ramesh et al.'s Case 3A (pitch 76.33 deg about the third chord, plunge
/// one chord, k = 0.377) at 20 elements and the default step and core:
/// its lift stays below 6 (with the attached flow's core it ran from -633
/// to 274).
#[test]
fn case_3a_keeps_its_lift_bounded_at_the_defaults() {
    let c = case(&[
        "motion.kind=harmonic_pitch_plunge",
        "motion.pitch_amplitude_deg=76.33",
        "motion.plunge_amplitude_chords=1",
        "motion.phase_deg=90",
        "motion.reduced_frequency=0.377",
        "section.elastic_axis=-0.3333333333",
        "run.max_pitch_deg=90",
        "run.steps=667",
    ]);
    let h = common::run(c);
    let largest = h.cl[20..].iter().fold(0f64, |m, x| m.max(x.abs()));
    eprintln!("Case 3A, largest |cl| {largest:.3}");
    assert!(largest < 6.0, "{largest}");
}
