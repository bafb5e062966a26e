use super::*;
use crate::State;
use crate::structure::Structure;

/// The analytic Jacobian of equations (4)-(5) against central
/// differences of the nonlinear accelerations, with the paper's linear
/// springs and with cubic springs and structural damping.
#[test]
fn structural_jacobian_matches_finite_differences() {
    let springs = crate::structure::Springs {
        pitch_cubic: 3.0,
        pitch_quadratic: 0.0,
        pitch_quintic: 40.0,
        plunge_cubic: -0.5,
        pitch_freeplay: 0.0,
        pitch_damping: 0.02,
        plunge_damping: 0.05,
        ..crate::structure::Springs::default()
    };
    // A rig's: an asymmetric pitch spring and a heave mass 2.5 times the
    // wing's.
    let rig = crate::structure::Springs {
        pitch_quadratic: 4.0,
        ..springs
    };
    for (springs, heave) in [
        (crate::structure::Springs::default(), 1.0),
        (springs, 1.0),
        (rig, 2.5),
    ] {
        jacobian_case(springs, heave);
    }
}

fn jacobian_case(springs: crate::structure::Springs, heave_mass_ratio: f64) {
    let mut case = Case::table1();
    case.preset_angle = 10f64.to_radians();
    case.springs = springs;
    case.section.heave_mass_ratio = heave_mass_ratio;
    let m = LinearModel::new(&case, 2.3, &LinearOptions::default()).unwrap();
    let st = Structure {
        section: case.section,
        springs: case.springs,
        reduced_velocity: 2.3,
        preset_angle: case.preset_angle,
        elements: case.aero.elements,
        harvester: crate::harvester::Harvester::NONE,
    };
    let base = [
        m.steady.pose.h,
        m.steady.alpha,
        0.0,
        0.0,
        m.steady.cn,
        m.steady.cm,
    ];
    let acc = |v: &[f64; 6]| {
        st.accelerations(
            &State {
                h: v[0],
                alpha: v[1],
                h_dot: v[2],
                alpha_dot: v[3],
                ..State::default()
            },
            v[4],
            v[5],
        )
    };
    let (h0, a0) = acc(&base);
    assert!(h0.abs() < 1e-14 && a0.abs() < 1e-14);
    for k in 0..6 {
        let e = 1e-6;
        let (mut p, mut q) = (base, base);
        p[k] += e;
        q[k] -= e;
        let (hp, ap) = acc(&p);
        let (hq, aq) = acc(&q);
        let (dh, da) = ((hp - hq) / (2.0 * e), (ap - aq) / (2.0 * e));
        assert!(
            (dh - m.jac[0][k]).abs() < 1e-8 * (1.0 + dh.abs()),
            "{k}: {dh} {}",
            m.jac[0][k]
        );
        assert!(
            (da - m.jac[1][k]).abs() < 1e-8 * (1.0 + da.abs()),
            "{k}: {da} {}",
            m.jac[1][k]
        );
    }
}
