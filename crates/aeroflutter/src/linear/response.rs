//! Time responses of the linear model and its discrete steady state (a
//! nonlinear run started in that state is [`crate::steady_start`]).

use super::model::{FUNCTIONALS, LinearModel, X};
use super::reference::{self, SteadyState};
use crate::aero::lattice::{CirculationSolver, Plate};
use crate::case::Case;

/// One step of a linear response: perturbations from the steady state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearRecord {
    /// Plunge perturbation, element lengths.
    pub h: f64,
    /// Pitch perturbation, radians.
    pub alpha: f64,
    /// Normal-force perturbation.
    pub cn: f64,
    /// Moment perturbation.
    pub cm: f64,
    /// Circulation shed at this step.
    pub shed: f64,
    /// Flap deflection perturbation, radians (0 without a flap).
    pub beta: f64,
    /// Hinge-moment perturbation (0 without a flap).
    pub ch: f64,
}

/// The response of the linear model released from the steady state with
/// the perturbation `x0 = (h, alpha, h_dot, alpha_dot)`, over `steps`
/// steps, marched with the same start-up steps as the nonlinear integrator.
/// Vortices older than the model's explicit wake are dropped.
/// The harvester's voltage starts discharged.
pub fn linear_response(model: &LinearModel, x0: [f64; 4], steps: usize) -> Vec<LinearRecord> {
    let mut x = [0.0; X];
    x[..4].copy_from_slice(&x0);
    linear_response_from(model, x, steps)
}

/// [`linear_response`] from any structural perturbation `x` of the model's
/// states (with a flap, `(h, alpha, h_dot, alpha_dot, beta, beta_dot)`).
pub fn linear_response_from(model: &LinearModel, x: [f64; X], steps: usize) -> Vec<LinearRecord> {
    let f0 = model.free_derivative(&x);
    let ns = model.structural_states();
    let mut q = vec![0.0; model.state_len()];
    for k in 0..4 {
        q[ns * k..ns * k + ns].copy_from_slice(&x[..ns]);
    }
    for k in 4..7 {
        q[ns * k..ns * k + ns].copy_from_slice(&f0[..ns]);
    }
    let m = model.wake_len();
    let mut shed: Vec<f64> = Vec::with_capacity(steps);
    let mut out = Vec::with_capacity(steps);
    for n in 0..steps {
        // Wake functionals: vortex shed i steps before this one is i + 1 old.
        let mut phi = [0.0; FUNCTIONALS];
        for (age, g) in shed.iter().rev().enumerate().take(m) {
            let p = model.functionals(age);
            for k in 0..FUNCTIONALS {
                phi[k] += g * p[k];
            }
        }
        let (next, e) = model.step(n, &q, &phi);
        q = next;
        shed.push(e.shed);
        out.push(LinearRecord {
            h: q[0],
            alpha: q[1],
            cn: e.loads[0],
            cm: e.loads[1],
            shed: e.shed,
            beta: if model.has_flap() { q[4] } else { 0.0 },
            ch: e.hinge_moment,
        });
    }
    out
}

/// The discrete steady state of `case` at its reduced velocity and preset
/// angle ([`super::reference`]), or `None` without a static equilibrium.
pub fn steady_state(case: &Case) -> Option<SteadyState> {
    let n = case.aero.elements;
    let plate = Plate::new(n, case.section.elastic_axis);
    let solver = CirculationSolver::new(n);
    let factors = reference::steady_load_factors(&solver, &plate);
    let (h, alpha) = reference::equilibrium(
        &case.section,
        &case.springs,
        case.reduced_velocity,
        case.preset_angle,
        n,
        factors,
    )?;
    Some(SteadyState::at(
        &solver,
        &plate,
        h,
        alpha,
        case.preset_angle,
    ))
}
