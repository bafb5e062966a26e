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
    assert_eq!(
        c.aero.core.model,
        aeroflutter::aero::lattice::CoreModel::Algebraic
    );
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
    let c = case_3a(4, &[]);
    let h = common::run(c);
    let largest = h.cl[20..].iter().fold(0f64, |m, x| m.max(x.abs()));
    eprintln!("Case 3A, largest |cl| {largest:.3}");
    assert!(largest < 6.0, "{largest}");
}

/// Case 3A over `cycles` cycles at the default 20 elements and step, the
/// sets added.
fn case_3a(cycles: usize, sets: &[&str]) -> aeroflutter::Case {
    let steps = format!("run.steps={}", 667 * cycles / 4);
    let mut all = vec![
        "motion.kind=harmonic_pitch_plunge",
        "motion.pitch_amplitude_deg=76.33",
        "motion.plunge_amplitude_chords=1",
        "motion.phase_deg=90",
        "motion.reduced_frequency=0.377",
        "section.elastic_axis=-0.3333333333",
        "run.max_pitch_deg=90",
        &steps,
    ];
    all.extend_from_slice(sets);
    case(&all)
}

/// The phase (deg) of the lift's first harmonic against the motion's
/// `sin(k s)` (`s` in semichords: `2 tau / elements`), averaged over
/// cycles 3 to 8 (the start's transient left out).
fn lift_phase(h: &aeroflutter::History, k: f64, elements: usize) -> f64 {
    let period = 2.0 * std::f64::consts::PI / k;
    let semichords = 2.0 / elements as f64;
    let mut phases = Vec::new();
    for cycle in 2..8 {
        let (lo, hi) = (cycle as f64 * period, (cycle + 1) as f64 * period);
        let (mut a, mut b) = (0.0, 0.0);
        for i in 1..h.time.len() {
            let s = h.time[i] * semichords;
            if s > lo && s <= hi {
                let ds = (h.time[i] - h.time[i - 1]) * semichords;
                a += h.cl[i] * (k * s).sin() * ds;
                b += h.cl[i] * (k * s).cos() * ds;
            }
        }
        phases.push(b.atan2(a).to_degrees());
    }
    phases.iter().sum::<f64>() / phases.len() as f64
}

/// The shed layer rolls up over the plate faster than one Euler step of
/// the wake resolves. On Case 3A at 20 elements and `dtau = 1` the lift's
/// phase with shedding's default near wake (two Heun sub-steps) lies
/// within 8 deg of the same with eight (70.1 against 68.9 deg measured;
/// the cycles scatter by about 1 deg), while the paper's single Euler step
/// puts it at 105 deg, far outside.
#[test]
fn case_3a_phase_converges_in_the_near_wake_sub_steps() {
    let default = case_3a(8, &[]);
    assert_eq!(
        default.aero.near_wake,
        aeroflutter::aero::lattice::NearWake::SHEDDING
    );
    let k = 0.377;
    let phase = |c: aeroflutter::Case| {
        let n = c.aero.elements;
        lift_phase(&common::run(c), k, n)
    };
    let two = phase(default);
    let eight = phase(case_3a(8, &["aero.convection_substeps=8"]));
    let paper = phase(case_3a(
        8,
        &["aero.near_wake_scheme=euler", "aero.convection_substeps=1"],
    ));
    eprintln!("Case 3A lift phase: Heun x2 {two:.2}, x8 {eight:.2}, one Euler step {paper:.2} deg");
    assert!((two - eight).abs() < 8.0, "{two} against {eight}");
    assert!((paper - eight).abs() > 30.0, "{paper} against {eight}");
}

/// Case 3A converges in the step at the default 20 elements and core: the
/// lift's phase over cycles 3 to 8 falls monotonically as `dtau` halves
/// from 1 to 0.25 (69.5, 60.2, 56.9 deg measured), its changes shrinking
/// by more than half (by 2.8 here: the step's error falls faster than
/// first order).
#[test]
fn case_3a_converges_in_the_step() {
    let k = 0.377;
    let phases: Vec<f64> = [(1.0, 1), (0.5, 2), (0.25, 4)]
        .iter()
        .map(|&(dt, per)| {
            let step = format!("aero.time_step={dt}");
            let steps = format!("run.steps={}", 667 * 8 / 4 * per);
            let c = case_3a(8, &[&step, &steps]);
            assert_eq!(c.steps, 1334 * per);
            let n = c.aero.elements;
            lift_phase(&common::run(c), k, n)
        })
        .collect();
    eprintln!("Case 3A lift phase at dtau 1, 0.5, 0.25: {phases:.2?} deg");
    let (d1, d2) = (phases[1] - phases[0], phases[2] - phases[1]);
    assert!(d1 < 0.0 && d2 < 0.0, "{phases:?}");
    assert!(d2.abs() < 0.5 * d1.abs(), "{phases:?}");
}

/// Shedding's default core is a length in chords (0.065, 1.3 element
/// lengths at 20 elements, whatever the step): the finer companions of the
/// resolution check and of a cycle's error bar carry the same core, while
/// a core the case sets stays in element lengths.
#[test]
fn shedding_core_is_held_in_chords() {
    let resolved = |sets: &[&str]| {
        let mut all = vec!["aero.leading_edge=lesp".to_string()];
        all.extend(sets.iter().map(ToString::to_string));
        aeroflutter::config::load_text(None, &all).unwrap()
    };
    let core_at = |r: &aeroflutter::config::Resolved, elements| {
        aeroflutter::jobs::cycle_error::at_elements(&r.file, &r.case, elements)
            .unwrap()
            .aero
            .core
            .radius
    };
    for step in ["aero.time_step=1", "aero.time_step=0.25"] {
        let r = resolved(&[step]);
        assert_eq!(r.case.aero.core.radius, 1.3, "{step}");
        assert!((core_at(&r, 40) - 2.6).abs() < 1e-12, "{step}");
        assert!((core_at(&r, 80) - 5.2).abs() < 1e-12, "{step}");
    }
    // At few elements, at least half an element.
    assert_eq!(resolved(&["aero.elements=6"]).case.aero.core.radius, 0.5);
    let set = resolved(&["aero.core_radius=0.8"]);
    assert_eq!(core_at(&set, 40), 0.8);
}

/// A plate held at 20 deg over 2500 steps (250 semichords): shedding's
/// far-wake merge nets each cell's two signs, and no step's lift leaves
/// 0.5 to 3. Merged sign by sign, a cell's mixed cloud became a pair of
/// +164 and -163 0.37 chord apart, a dipole that came back through the
/// plate from 18 chords downstream and 22 to the side: load spikes from
/// step 2167, the lift down to -52.
#[test]
fn a_held_plate_at_20_deg_keeps_its_lift_over_a_long_run() {
    let range_and_spikes = |signs: &str| {
        let c = case(&[
            "motion.kind=fixed",
            "flow.preset_angle_deg=20",
            "run.steps=2500",
            signs,
        ]);
        let theta = c.preset_angle;
        let h = common::run(c);
        let mut spikes = LoadSpikes::default();
        for (k, (&cl, &cm)) in h.cl.iter().zip(&h.cm).enumerate() {
            spikes.add(k, cl, cm, theta);
        }
        let (lo, hi) = h.cl[20..]
            .iter()
            .fold((f64::MAX, f64::MIN), |(lo, hi), &x| (lo.min(x), hi.max(x)));
        eprintln!("{signs}: cl {lo:.3} to {hi:.3}, {} spikes", spikes.count);
        (lo, hi, spikes.count)
    };
    let (lo, hi, spikes) = range_and_spikes("aero.amalgamate_signs=net");
    assert!(lo > 0.5 && hi < 3.0, "{lo} {hi}");
    assert_eq!(spikes, 0);
    let (lo, _, spikes) = range_and_spikes("aero.amalgamate_signs=by_sign");
    assert!(lo < -10.0 && spikes > 0, "{lo} {spikes}");
}
