//! The static equilibrium of the section at a preset angle, with the
//! steady loads of the lumped-vortex plate: circulation `pi c sin(theta)`
//! and the centre of pressure at the quarter chord (exact for any number of
//! elements), and a normal force `Cn = 2 pi sin(theta) cos(theta)`: the
//! plate has no leading-edge suction, so the normal force is the lift's
//! projection on the normal (`linear::reference` checks these against the
//! discrete solve); or under any model's steady loads
//! ([`AerodynamicModel::steady_loads`]). It sits below the driver, which
//! starts runs about it.
//!
//! From equations (1)-(2) at rest, in the nondimensional units of the
//! method: `alpha = V^2 (1 + 2a) sin(theta) cos(theta) / (r_a^2 mu)` and
//! `h = Nel V^2 sin(theta) cos^2(theta) / (wbar^2 mu)`, `theta = alpha0 + alpha`.

use crate::aero::{AerodynamicModel, SteadyLoads};
use crate::section::Section;
use crate::structure::Springs;

/// The static position `(h, alpha)` (element lengths, radians) of the
/// lumped-vortex plate in closed form ([`crate::aero::lattice::steady`]),
/// or `None` when no equilibrium is found (static divergence, or `wbar = 0`
/// with a load).
pub fn static_equilibrium(
    section: &Section,
    springs: &Springs,
    reduced_velocity: f64,
    preset_angle: f64,
    elements: usize,
) -> Option<(f64, f64)> {
    equilibrium(
        section,
        springs,
        reduced_velocity,
        preset_angle,
        elements,
        crate::aero::lattice::steady::closed_form_factors(section.elastic_axis),
    )
}

/// The static position of `case` at reduced velocity `speed` and its
/// preset angle under the steady loads of its aerodynamic model
/// ([`AerodynamicModel::steady_loads`]).
pub fn case_equilibrium(case: &crate::Case, speed: f64) -> Option<(f64, f64)> {
    model_equilibrium(&*case.build_model(Default::default()), case, speed)
}

/// [`case_equilibrium`] with the model already built.
pub fn model_equilibrium(
    model: &dyn AerodynamicModel,
    case: &crate::Case,
    speed: f64,
) -> Option<(f64, f64)> {
    equilibrium_under(
        model.steady_loads(),
        &case.section,
        &case.springs,
        speed,
        case.preset_angle,
        case.aero.elements,
    )
}

/// The static equilibrium `(h, alpha)` of the section at reduced velocity
/// `speed` and preset angle `preset_angle` (radians) under the discrete
/// model's steady loads `Cn = k_n sin cos`, `Cm = k_m sin cos`, or `None`
/// when there is none (static divergence, a twist beyond 1.5 rad, or no
/// plunge stiffness under a load).
///
/// From equations (1)-(2) at rest: `alpha = 2 V^2 Cm / (pi mu r_a^2)` and
/// `h = Nel V^2 Cn cos(theta) / (2 pi mu wbar^2)`.
pub fn equilibrium(
    section: &Section,
    springs: &Springs,
    speed: f64,
    preset_angle: f64,
    elements: usize,
    factors: (f64, f64),
) -> Option<(f64, f64)> {
    equilibrium_under(
        SteadyLoads::Plate(factors),
        section,
        springs,
        speed,
        preset_angle,
        elements,
    )
}

/// The steady load's shape: `sin(theta) cos(theta)` (the plate), or
/// `theta` (`linear`), and its slope.
fn load_shape(theta: f64, linear: bool) -> (f64, f64) {
    if linear {
        (theta, 1.0)
    } else {
        (0.5 * (2.0 * theta).sin(), (2.0 * theta).cos())
    }
}

/// [`equilibrium`] under the steady loads `loads`.
pub fn equilibrium_under(
    loads: SteadyLoads,
    section: &Section,
    springs: &Springs,
    speed: f64,
    preset_angle: f64,
    elements: usize,
) -> Option<(f64, f64)> {
    let (factors, linear) = match loads {
        SteadyLoads::Plate(f) => (f, false),
        SteadyLoads::Linear(f) => (f, true),
    };
    let (kn, km) = factors;
    let pimu = std::f64::consts::PI * section.mass_ratio;
    let ra2 = section.radius_of_gyration.powi(2);
    let gain = 2.0 * speed * speed * km / (pimu * ra2);
    // Newton on f(alpha) - gain sin(theta) cos(theta) = 0, theta = alpha0 +
    // alpha, f the pitch spring's restoring function (alpha when linear);
    // from zero, or with a freeplay from the stiff spring's deflection
    // beyond the freeplay's end on the side the steady moment pushes to
    // (from zero, Newton would jump across the dead zone, where the spring
    // has no slope, and not settle).
    let mut alpha: f64 = {
        let push = gain * load_shape(preset_angle, linear).0;
        if springs.pitch_freeplay > 0.0 && push != 0.0 {
            let slope = load_shape(preset_angle, linear).1;
            springs.pitch_freeplay.copysign(push) + push / (1.0 - gain * slope).max(1e-6)
        } else {
            0.0
        }
    };
    for _ in 0..100 {
        let theta = preset_angle + alpha;
        let (f, df) = springs.pitch(alpha);
        let (load, slope) = load_shape(theta, linear);
        let f = f - gain * load;
        let df = df - gain * slope;
        // Balanced exactly (e.g. inside a freeplay with no aerodynamic
        // moment, the elastic axis at the quarter chord).
        if f == 0.0 {
            break;
        }
        if df.abs() < 1e-12 || !df.is_finite() {
            return None;
        }
        let step = f / df;
        alpha -= step;
        if step.abs() < 1e-16 {
            break;
        }
    }
    let theta = preset_angle + alpha;
    let (f, slope) = springs.pitch(alpha);
    let (load, load_slope) = load_shape(theta, linear);
    let residual = f - gain * load;
    // A stable static equilibrium: the torsional stiffness exceeds the
    // aerodynamic one (else the section diverges statically). Inside a
    // freeplay (no spring stiffness) the position is held by the freeplay's
    // ends and is accepted as it is.
    let stiff = slope - gain * load_slope;
    if !(alpha.is_finite()
        && residual.abs() < 1e-12
        && theta.abs() < 1.5
        && (stiff > 0.0 || slope == 0.0))
    {
        return None;
    }
    let cn = if linear {
        kn * theta
    } else {
        kn * theta.sin() * theta.cos()
    };
    let load = elements as f64 * speed * speed * cn * theta.cos() / (2.0 * pimu);
    // The plunge spring k_h = m_T w_h^2: R wbar^2 in the wing's units.
    let w2 = section.heave_mass_ratio * section.frequency_ratio * section.frequency_ratio;
    if load == 0.0 {
        return Some((0.0, alpha));
    }
    if w2 <= 0.0 {
        return None;
    }
    // w2 f_h(h) = load (Newton from the linear spring's deflection).
    let b = 0.5 * elements as f64;
    let mut h = load / w2;
    for _ in 0..100 {
        let (f, df) = springs.plunge(h, b);
        if df.is_nan() || df <= 0.0 {
            return None;
        }
        let step = (f - load / w2) / df;
        h -= step;
        if step.abs() <= 1e-15 * h.abs().max(1e-300) {
            break;
        }
    }
    let (f, df) = springs.plunge(h, b);
    if !(h.is_finite() && df > 0.0 && (w2 * f - load).abs() <= 1e-10 * load.abs()) {
        return None;
    }
    Some((h, alpha))
}

/// The static equilibrium of `case`'s section with a flap at reduced
/// velocity `speed` under `model`'s steady loads (its settled flow at each
/// trial pose): Newton's method on the accelerations at rest in `(h,
/// alpha, beta)`, with a finite-difference Jacobian, from the undeflected
/// section. `None` when it does not converge (static divergence, or no
/// plunge stiffness under a load).
pub fn chain_equilibrium(
    model: &dyn AerodynamicModel,
    case: &crate::Case,
    speed: f64,
) -> Option<crate::structure::State> {
    use crate::structure::State;
    let structure = case.structure(speed);
    let mut model = model.clone_box();
    let mut scratch = vec![0.0; model.state_names().len()];
    let b = 0.5 * case.aero.elements as f64;
    let mut residual = |q: [f64; 3]| {
        let s = State {
            h: q[0] * b,
            alpha: q[1],
            beta: q[2],
            ..State::default()
        };
        let loads = model.settle(&structure.pose(&s), &mut scratch);
        let acc = structure.generalised_accelerations(&s, 0.0, &loads);
        [acc[0] / b, acc[1], acc[2]]
    };
    // Unknowns: plunge in semichords, pitch and flap in radians (the flap
    // only when it is a coordinate).
    let n = structure.dof();
    let mut q = [0.0f64; 3];
    for _ in 0..60 {
        let r = residual(q);
        let mut jac = [[0.0; 3]; 3];
        for k in 0..n {
            let step = 1e-7 * q[k].abs().max(1e-3);
            let mut p = q;
            p[k] += step;
            let rp = residual(p);
            for i in 0..n {
                jac[i][k] = (rp[i] - r[i]) / step;
            }
        }
        let dq = crate::numerics::solve_small(n, jac, r.map(|v| -v));
        if dq.iter().any(|v| !v.is_finite()) {
            return None;
        }
        for k in 0..3 {
            q[k] += dq[k];
        }
        if q[1].abs() > 1.5 || q[2].abs() > 1.5 {
            return None;
        }
        if dq
            .iter()
            .zip(&q)
            .all(|(d, v)| d.abs() < 1e-12 * v.abs().max(1.0))
        {
            return Some(State {
                h: q[0] * b,
                alpha: q[1],
                beta: q[2],
                ..State::default()
            });
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::structure::{State, Structure};

    /// At the equilibrium, equations (4)-(5) with the steady loads give zero
    /// accelerations.
    #[test]
    fn equilibrium_balances_equations_4_and_5() {
        let s = Section::TABLE1;
        let (v, a0, n) = (2.05, 5f64.to_radians(), 20);
        let (h, alpha) = static_equilibrium(&s, &Default::default(), v, a0, n).unwrap();
        assert!(alpha > 0.0 && h > 0.0);
        let theta = a0 + alpha;
        let cn = 2.0 * std::f64::consts::PI * theta.sin() * theta.cos();
        let cm = cn * (1.0 + 2.0 * s.elastic_axis) / 4.0;
        let st = Structure {
            section: s,
            springs: Default::default(),
            reduced_velocity: v,
            preset_angle: a0,
            elements: n,
            harvester: crate::harvester::Harvester::NONE,
        };
        let (hdd, add) = st.accelerations(
            &State {
                h,
                alpha,
                h_dot: 0.0,
                alpha_dot: 0.0,
                ..State::default()
            },
            cn,
            cm,
        );
        assert!(hdd.abs() < 1e-15 && add.abs() < 1e-15, "{hdd} {add}");
        assert_eq!(
            static_equilibrium(&s, &Default::default(), v, 0.0, n),
            Some((0.0, 0.0))
        );
    }
}
