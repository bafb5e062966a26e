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

/// The shooting problem of [`paper_cycle`] (30 chords of wake kept), the
/// guess marched from rest and the orbit at V = 2.21.
fn first_orbit() -> (LatticeShooting, OrbitGuess, LatticeOrbit) {
    let case = paper_cycle();
    let options = LatticeShootingOptions::default();
    let mut s = LatticeShooting::new(&case, options, case.aero.time_step).unwrap();
    let guess = s
        .march_to_cycle(s.wake_vortices() + 1, 0.02, 0.82, 40_000)
        .unwrap();
    let orbit = s.shoot(&guess, Pin::Speed(case.reduced_velocity)).unwrap();
    (s, guess, orbit)
}

/// Newton-Picard's fixed point is the cycle that marching the same map
/// (the wake cut to 30 chords each period) settles to from the march's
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
/// point (the eigen flutter speed of the same lattice): the smallest cycle
/// (under 0.02 rad) lies within 2e-4 of V_F, above it (supercritical).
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
    assert!(smallest.measures.pitch_amplitude < 0.02);
    assert!(smallest.reduced_velocity >= v_f);
    assert!(smallest.reduced_velocity - v_f < 2e-4);
    // Amplitudes grow with the speed along the branch.
    for w in b.orbits.windows(2) {
        assert!(w[1].reduced_velocity > w[0].reduced_velocity);
    }
}
