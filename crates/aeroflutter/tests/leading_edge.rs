//! Leading-edge shedding by the LESP criterion (`aero.leading_edge =
//! "lesp"`): nothing changes below the critical value, the suction is
//! held at it when shedding, Kelvin's theorem and mirror symmetry hold,
//! and the loads of the pressure integral agree with the force of the
//! vortex impulse theorem (an independent route: it needs only the
//! positions and strengths of all vortices, bound and free).

mod common;

use aeroflutter::aero::lattice::{LeadingEdge, Origin};
use aeroflutter::{Case, Motion, Simulation};
use common::{prescribed, run};

const CRITICAL: f64 = 0.19;

fn shedding(mut case: Case) -> Case {
    case.aero.leading_edge = LeadingEdge::Lesp { critical: CRITICAL };
    case.aero.core.radius = 0.5;
    case.aero.wake_length = 0.0;
    case
}

/// Below the critical value nothing is shed, and every number is the
/// attached run's, bit for bit (the Table 1 case just above flutter, whose
/// |LESP| stays below 0.05).
#[test]
fn below_the_critical_value_nothing_changes() {
    let mut case = Case::table1();
    case.aero.elements = 10;
    case.reduced_velocity = 2.1;
    case.steps = 600;
    let mut lesp = case.clone();
    lesp.aero.leading_edge = LeadingEdge::Lesp { critical: CRITICAL };
    let (a, b) = (run(case), run(lesp));
    assert!(a.lesp.iter().all(|x| x.abs() < CRITICAL));
    for i in 0..a.len() {
        for (x, y) in [
            (a.h[i], b.h[i]),
            (a.alpha[i], b.alpha[i]),
            (a.cn[i], b.cn[i]),
        ] {
            assert_eq!(x.to_bits(), y.to_bits(), "row {i}");
        }
    }
}

/// A plate held at 20 degrees sheds from its leading edge: the suction is
/// held at the critical value in every shedding step, the wake carries
/// leading-edge vortices above the plate, and bound plus free circulation
/// stays zero (Kelvin) to 1e-12 of the bound circulation.
#[test]
fn held_plate_sheds_and_keeps_kelvin() {
    let case = shedding(prescribed(Motion::Fixed, 20, 20.0, 300));
    let mut sim = Simulation::new(case).unwrap();
    let mut shed_steps = 0;
    let mut worst: f64 = 0.0;
    for _ in 0..300 {
        let r = sim.step().unwrap();
        let a = sim.lattice().unwrap();
        if a.leading_edge_vortex().is_some() {
            shed_steps += 1;
            assert!((r.lesp - CRITICAL).abs() < 1e-12, "lesp {}", r.lesp);
        } else {
            assert!(r.lesp.abs() <= CRITICAL + 1e-12);
        }
        let bound: f64 = a.bound_circulation().iter().map(|g| g.abs()).sum();
        worst = worst.max(r.total_circulation.abs() / bound);
    }
    let w = sim.wake();
    let le = (0..w.len())
        .filter(|&k| w.origin(k) == Origin::LeadingEdge)
        .count();
    eprintln!("shedding steps {shed_steps}/300, {le} leading-edge vortices, Kelvin {worst:.1e}");
    assert!(shed_steps > 200, "{shed_steps}");
    assert_eq!(le, shed_steps);
    assert!(worst < 1e-12, "{worst}");
    // The leading-edge vortices are clockwise (the sign of the plate's
    // circulation at positive incidence).
    let clockwise = (0..w.len())
        .filter(|&k| w.origin(k) == Origin::LeadingEdge && w.gamma[k] > 0.0)
        .count();
    assert!(clockwise * 10 > le * 9, "{clockwise} of {le}");
}

/// +20 and -20 degrees mirror each other bit for bit: loads, suction and
/// every vortex.
#[test]
fn mirror_symmetry_with_shedding() {
    let plus = shedding(prescribed(Motion::Fixed, 12, 20.0, 200));
    let mut minus = plus.clone();
    minus.preset_angle = -plus.preset_angle;
    let (mut p, mut m) = (
        Simulation::new(plus).unwrap(),
        Simulation::new(minus).unwrap(),
    );
    for step in 0..200 {
        let (a, b) = (p.step().unwrap(), m.step().unwrap());
        assert_eq!(a.cn.to_bits(), (-b.cn).to_bits(), "cn at {step}");
        assert_eq!(a.cm.to_bits(), (-b.cm).to_bits(), "cm at {step}");
        assert_eq!(a.lesp.to_bits(), (-b.lesp).to_bits(), "lesp at {step}");
    }
    let (wp, wm) = (p.wake(), m.wake());
    assert_eq!(wp.len(), wm.len());
    assert!(wp.leading_edge_count() > 100);
    for k in 0..wp.len() {
        assert_eq!(wp.x[k].to_bits(), wm.x[k].to_bits());
        assert_eq!(wp.y[k].to_bits(), (-wm.y[k]).to_bits());
        assert_eq!(wp.gamma[k].to_bits(), (-wm.gamma[k]).to_bits());
    }
}

/// The vertical force of the vortex impulse theorem, `F_y = -d/dt sum G x`
/// over bound and free vortices (the fluid at rest far away in the frame
/// of the freestream, where `sum G = 0`), against the pressure integral's
/// lift plus the vertical part of the leading-edge suction `2 pi A0^2`
/// (which the lumped-vortex pressures leave out): over 20 semichords of a
/// plate held at 20 degrees, shedding from its leading edge, the means
/// agree within 3 % (before the potential jump at the leading edge was
/// counted, the pressures gave a mean lift of 0.0 against the impulse's 1.5).
#[test]
fn pressure_loads_agree_with_the_vortex_impulse() {
    let n = 20;
    let case = shedding(prescribed(Motion::Fixed, n, 20.0, 400));
    let theta = case.preset_angle;
    let mut sim = Simulation::new(case).unwrap();
    let (pressure, momentum) = common::mean_lifts(&mut sim, (400, 200), (theta, n), &mut |_, _| {});
    eprintln!("mean lift: pressures + suction {pressure:.4}, vortex impulse {momentum:.4}");
    assert!(momentum > 0.5, "{momentum}");
    assert!(
        (pressure / momentum - 1.0).abs() < 0.03,
        "{pressure} vs {momentum}"
    );
}

/// A checkpoint carries the leading-edge vortices and the edge's potential
/// jump: a run resumed from one continues bit for bit.
#[test]
fn checkpoints_carry_the_leading_edge_vortices() {
    let case = shedding(prescribed(Motion::Fixed, 10, 20.0, 120));
    let mut a = Simulation::new(case.clone()).unwrap();
    for _ in 0..60 {
        a.step().unwrap();
    }
    assert!(a.wake().leading_edge_count() > 0);
    let saved = a.checkpoint();
    let mut b = Simulation::resume(case, &saved).unwrap();
    for _ in 0..60 {
        let (x, y) = (a.step().unwrap(), b.step().unwrap());
        assert_eq!(x.cn.to_bits(), y.cn.to_bits());
    }
    assert_eq!(a.wake(), b.wake());
}

/// Separation lowers the lift of a plate held at 20 degrees below the
/// attached flow's `2 pi sin(a) cos(a)`, but a wake of discrete vortices
/// keeps it above the free-streamline (Kirchhoff-Rayleigh) flow, whose dead
/// water carries no vorticity: `Cn = 2 pi sin(a) / (4 + pi sin(a))`. (The
/// DVM's mean lift, 1.4 here, is above the 0.8-1 measured on flat plates
/// past stall; see docs/models.md.)
#[test]
fn separated_lift_lies_between_free_streamline_and_attached_flow() {
    let a = 20f64.to_radians();
    let h = run(shedding(prescribed(Motion::Fixed, 20, 20.0, 600)));
    let late = &h.cl[300..];
    let mean = late.iter().sum::<f64>() / late.len() as f64;
    let attached = 2.0 * std::f64::consts::PI * a.sin() * a.cos();
    let kirchhoff =
        2.0 * std::f64::consts::PI * a.sin() / (4.0 + std::f64::consts::PI * a.sin()) * a.cos();
    eprintln!("mean lift {mean:.3}: free streamline {kirchhoff:.3}, attached {attached:.3}");
    assert!(mean > 1.5 * kirchhoff && mean < 0.85 * attached, "{mean}");
}
