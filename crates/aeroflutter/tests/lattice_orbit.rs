//! Periodic orbits of the vortex lattice's map by Newton-Picard shooting
//! (`continuation::lattice`), against the limit cycle that time marching
//! settles to (`sweep::limit_cycle`, the `lco` command's), and against the
//! linear model's Hopf point where the branch's cycles shrink to zero.

use aeroflutter::Case;
use aeroflutter::analysis::lco::refined_extremes;
use aeroflutter::continuation::lattice::{
    LatticeBranchOptions, LatticeOrbit, LatticeShooting, LatticeShootingOptions, OrbitGuess, Pin,
};
use aeroflutter::linear::{LinearOptions, eigen_flutter};

/// The paper's V = 2.21, 4 deg cycle on 10 elements.
fn paper_cycle() -> Case {
    let mut case = Case::table1();
    case.aero.elements = 10;
    case.reduced_velocity = 2.21;
    case.preset_angle = 4f64.to_radians();
    case
}

/// The shooting problem of [`paper_cycle`] (30 chords of wake kept, free
/// for 1.5, and its periodic continuation), the
/// guess marched from rest and the orbit at V = 2.21.
fn first_orbit() -> (LatticeShooting, OrbitGuess, LatticeOrbit) {
    orbit_with(LatticeShootingOptions::default())
}

/// [`first_orbit`] with the shooting's `options`.
fn orbit_with(options: LatticeShootingOptions) -> (LatticeShooting, OrbitGuess, LatticeOrbit) {
    let case = paper_cycle();
    let mut s = LatticeShooting::new(&case, options, case.aero.time_step).unwrap();
    let guess = s
        .march_to_cycle(s.wake_vortices() + 1, 0.02, 0.82, 40_000)
        .unwrap();
    let orbit = s.shoot(&guess, Pin::Speed(case.reduced_velocity)).unwrap();
    (s, guess, orbit)
}

/// Newton-Picard's fixed point is the cycle that marching the same map
/// (the same wake, made periodic each period) settles to from the march's
/// guess: pitch amplitude within 5e-4 after 60 periods (the cut's phase
/// differs); its largest
/// nontrivial multiplier is inside the circle and the trivial one at 1
/// within the estimate's uncertainty (under 0.05). (Against the `lco`
/// command's march, whose wake is truncated by distance every step, the
/// cycle differs by the truncations' difference: see docs/nonlinear.md.)
#[test]
fn orbit_is_the_cycle_the_map_settles_to() {
    let (mut s, guess, orbit) = first_orbit();
    assert!(orbit.converged, "closure {}", orbit.closure);
    let mut marched_guess = guess.clone();
    marched_guess.time_step = orbit.time_step;
    let pitch = s.march_periods(&marched_guess, 60).unwrap();
    let (lo, hi) = refined_extremes(&pitch);
    let marched = 0.5 * (hi - lo);
    let m = &orbit.measures;
    println!(
        "shooting: alpha {:.6} h/b {:.6} freq {:.6} ({} steps of {:.6}, {} iterations, {:.0} periods); \
         60 periods marched: alpha {marched:.6}",
        m.pitch_amplitude,
        m.plunge_amplitude_over_b,
        orbit.frequency,
        orbit.steps,
        orbit.time_step,
        orbit.iterations,
        orbit.periods_run,
    );
    // The march's cut falls at another phase of the cycle than the orbit's
    // (at its pitch maximum), which moves the cycle by a little.
    assert!((m.pitch_amplitude / marched - 1.0).abs() < 5e-4);
    let mu = orbit.multipliers.as_ref().unwrap();
    let uncertainty = orbit.multiplier_uncertainty.max((mu.trivial - 1.0).norm());
    println!(
        "multipliers: trivial {} others {:?} uncertainty {uncertainty:.3}",
        mu.trivial, mu.others
    );
    assert!(uncertainty < 0.05);
    assert!(mu.others[0].norm() + uncertainty < 1.0);
}

/// Followed down in amplitude, the branch ends at the linear model's Hopf
/// point (the eigen flutter speed of the same lattice): the two smallest
/// cycles (the smaller under 0.02 rad) lie above V_F (supercritical), and
/// their speeds extrapolated to zero amplitude as `V_F + c A^2` (the normal
/// form of a Hopf bifurcation) land within 1e-4 of V_F.
#[test]
fn branch_ends_at_the_hopf_point() {
    let v_f = eigen_flutter(&paper_cycle(), &LinearOptions::default())
        .unwrap()
        .flutter_speed;
    let (mut s, _, first) = first_orbit();
    let b = s
        .branch(
            first,
            &LatticeBranchOptions {
                speeds: (2.0, 2.21),
                pitch_step: 0.1,
                max_points: 20,
                max_pitch: 1.0,
                min_amplitude: 0.02,
            },
            &mut |_| {},
        )
        .unwrap();
    let smallest = &b.orbits[0];
    println!(
        "V_F {v_f:.6}; smallest cycle {:.4} rad at V = {:.6}; stops {:?}",
        smallest.measures.pitch_amplitude, smallest.reduced_velocity, b.stops
    );
    let next = &b.orbits[1];
    let (a0, a1) = (
        smallest.measures.pitch_amplitude,
        next.measures.pitch_amplitude,
    );
    let c = (next.reduced_velocity - smallest.reduced_velocity) / (a1 * a1 - a0 * a0);
    let hopf = smallest.reduced_velocity - c * a0 * a0;
    println!(
        "next cycle {a1:.4} rad at V = {:.6}; extrapolated Hopf point {hopf:.6} (c = {c:.4})",
        next.reduced_velocity
    );
    assert!(a0 < 0.02);
    assert!(smallest.reduced_velocity >= v_f && c > 0.0);
    assert!((hopf - v_f).abs() < 1e-4);
    // Amplitudes grow with the speed along the branch.
    for w in b.orbits.windows(2) {
        assert!(w[1].reduced_velocity > w[0].reduced_velocity);
    }
}

/// At 20 elements, where the free rolled-up wake has no periodic orbit
/// (the closure stalls between 5e-5 and 2e-4 with every vortex free, by
/// the FMM or direct summation alike), the frozen far wake's orbit
/// converges, its trivial multiplier is 1 within 1e-2 (its uncertainty
/// under 0.05), the others are inside the circle, the kept length no longer
/// matters (3 and 7 periods kept, with the continuation: within 5e-4), the
/// map marched 20 periods from the orbit stays on it (1e-4), and
/// the amplitude is within 2.5 % of the cycle that marching the whole free
/// wake settles to (the frozen far wake's own effect: docs/nonlinear.md).
#[test]
fn frozen_far_wake_closes_the_orbit_at_20_elements() {
    let mut case = paper_cycle();
    case.aero.elements = 20;
    let (lco, _) = aeroflutter::sweep::limit_cycle(
        &case,
        &aeroflutter::analysis::lco::SettleOptions::default(),
        40.0,
    )
    .unwrap();
    let mut amplitudes = Vec::new();
    for periods in [3.0, 7.0] {
        // Whole periods of the orbit (169 steps, 8.45 chords at 20 elements).
        let options = LatticeShootingOptions {
            wake_length_chords: periods * 8.4,
            ..LatticeShootingOptions::default()
        };
        let mut s = LatticeShooting::new(&case, options, case.aero.time_step).unwrap();
        let guess = s
            .march_to_cycle(s.wake_vortices() + 1, 0.02, 0.82, 40_000)
            .unwrap();
        let orbit = s.shoot(&guess, Pin::Speed(case.reduced_velocity)).unwrap();
        let mu = orbit.multipliers.as_ref().unwrap();
        let uncertainty = orbit.multiplier_uncertainty;
        println!(
            "{periods} periods kept: alpha {:.6} freq {:.6} ({} iterations, {:.0} periods, closure \
             {:.1e}); multipliers: trivial {:.4} others {:?} uncertainty {uncertainty:.3}; lco {:.6}",
            orbit.measures.pitch_amplitude,
            orbit.frequency,
            orbit.iterations,
            orbit.periods_run,
            orbit.closure,
            mu.trivial.norm(),
            mu.others.iter().map(|m| m.norm()).collect::<Vec<_>>(),
            lco.measures[1].amplitude,
        );
        assert!(orbit.converged, "closure {}", orbit.closure);
        assert!(uncertainty < 0.05);
        // Settled: the trivial multiplier within 1e-2 of 1 (1.0024 measured).
        assert!((mu.trivial.norm() - 1.0).abs() < 1e-2);
        assert!(mu.others[0].norm() + uncertainty < 1.0);
        assert!((orbit.measures.pitch_amplitude / lco.measures[1].amplitude - 1.0).abs() < 0.025);
        amplitudes.push(orbit.measures.pitch_amplitude);
        // The same map marched 20 periods from the orbit stays on it (the
        // multipliers' verdict, by marching).
        let pitch = s.march_periods(&orbit.guess, 20).unwrap();
        let (lo, hi) = refined_extremes(&pitch);
        assert!((0.5 * (hi - lo) / orbit.measures.pitch_amplitude - 1.0).abs() < 1e-4);
    }
    assert!((amplitudes[1] / amplitudes[0] - 1.0).abs() < 5e-4);
}

/// Anderson's combination of the iterates closes the orbit in fewer
/// iterations than the plain Newton-Picard iteration (10 against 14
/// measured at 10 elements), to the same orbit: pitch amplitude and
/// frequency within 1e-5 of each other (both closed to 1e-6).
#[test]
fn anderson_combination_closes_the_orbit_in_fewer_iterations() {
    let shoot = |anderson: bool| {
        orbit_with(LatticeShootingOptions {
            anderson,
            multiplier_periods: 0,
            ..LatticeShootingOptions::default()
        })
        .2
    };
    let (combined, plain) = (shoot(true), shoot(false));
    println!(
        "iterations: {} combined, {} plain; amplitudes {:.7} and {:.7}",
        combined.iterations,
        plain.iterations,
        combined.measures.pitch_amplitude,
        plain.measures.pitch_amplitude
    );
    assert!(combined.converged && plain.converged);
    assert!(
        combined.iterations + 2 <= plain.iterations,
        "{} against {}",
        combined.iterations,
        plain.iterations
    );
    let a = (
        combined.measures.pitch_amplitude,
        plain.measures.pitch_amplitude,
    );
    assert!((a.0 - a.1).abs() < 1e-5 * a.1, "{a:?}");
    assert!((combined.frequency - plain.frequency).abs() < 1e-5 * plain.frequency);
}

/// The shooting problem of [`paper_cycle`] at 20 elements, with or without
/// the march's half-element start, and its guess marched within
/// `max_steps` (no multipliers).
fn march_at_20_elements(coarse_start: bool, max_steps: usize) -> (LatticeShooting, OrbitGuess) {
    let mut case = paper_cycle();
    case.aero.elements = 20;
    let options = LatticeShootingOptions {
        coarse_start,
        multiplier_periods: 0,
        ..LatticeShootingOptions::default()
    };
    let mut s = LatticeShooting::new(&case, options, case.aero.time_step).unwrap();
    let guess = s
        .march_to_cycle(s.wake_vortices() + 1, 0.02, 0.82, max_steps)
        .unwrap();
    (s, guess)
}

/// At 20 elements the march to the first cycle starts from the cycle at 10
/// elements: the fine march is shorter by more than half (674 against 2453
/// steps measured), the 10-element march costs fewer steps than the fine
/// march it saves, and the orbit is the same (pitch amplitude and frequency
/// within 1e-6, both closed to 1e-6).
#[test]
fn half_element_start_shortens_the_march_to_the_same_orbit() {
    let run = |coarse_start: bool| {
        let (mut s, guess) = march_at_20_elements(coarse_start, 400_000);
        let marched = s.steps_run();
        let orbit = s
            .shoot(&guess, Pin::Speed(paper_cycle().reduced_velocity))
            .unwrap();
        (marched, s.coarse_steps_run(), orbit)
    };
    let (fine, coarse, started) = run(true);
    let (from_rest, none, plain) = run(false);
    println!(
        "march: {fine} steps after {coarse} at 10 elements, against {from_rest}; amplitudes \
         {:.8} and {:.8}, iterations {} and {}",
        started.measures.pitch_amplitude,
        plain.measures.pitch_amplitude,
        started.iterations,
        plain.iterations
    );
    assert_eq!(none, 0);
    assert!(started.converged && plain.converged);
    assert!(2 * fine < from_rest, "{fine} against {from_rest}");
    assert!(coarse < from_rest - fine, "{coarse} at 10 elements");
    let a = (
        started.measures.pitch_amplitude,
        plain.measures.pitch_amplitude,
    );
    assert!((a.0 / a.1 - 1.0).abs() < 1e-6, "{a:?}");
    assert!((started.frequency / plain.frequency - 1.0).abs() < 1e-6);
}

/// The shooting's corrector runs the iterations it is given (the march's
/// checkpoint carries its own), and one iteration, Hamming's own scheme,
/// gives the orbit of the converged corrector: at 10 elements the pitch
/// amplitude with 1 and with 3 iterations differs, by less than 1e-6.
#[test]
fn shooting_corrector_runs_its_own_iterations() {
    let shoot = |corrector_iterations: usize| {
        orbit_with(LatticeShootingOptions {
            corrector_iterations,
            multiplier_periods: 0,
            ..LatticeShootingOptions::default()
        })
        .2
    };
    let (one, three) = (shoot(1), shoot(3));
    let (a1, a3) = (one.measures.pitch_amplitude, three.measures.pitch_amplitude);
    println!("pitch amplitude: {a1:.10} with 1 iteration, {a3:.10} with 3");
    assert!(one.converged && three.converged);
    assert!(a1 != a3, "the corrector's iterations changed nothing");
    assert!((a1 / a3 - 1.0).abs() < 1e-6, "{a1} against {a3}");
}

/// Without a cycle at half the elements within its budget (a twentieth of
/// the march's: here 200 steps, short of the 1045 the 10-element march
/// needs) the march starts from the case's own state, as without the
/// half-element start, and finds the same guess.
#[test]
fn march_starts_from_rest_when_half_the_elements_find_no_cycle() {
    let guess_of = |coarse_start: bool| {
        let (s, guess) = march_at_20_elements(coarse_start, 4000);
        (guess, s.steps_run(), s.coarse_steps_run())
    };
    let (fallen_back, steps, coarse) = guess_of(true);
    let (from_rest, rest_steps, _) = guess_of(false);
    println!("fell back after {coarse} steps at 10 elements; {steps} steps against {rest_steps}");
    assert!(coarse > 0 && coarse <= 200, "{coarse}");
    assert_eq!(steps, rest_steps);
    assert_eq!(fallen_back, from_rest);
}
