//! Time responses of the linear model, and a nonlinear simulation started
//! in the same steady state (to compare the two).

use super::model::{FUNCTIONALS, LinearModel, STATE};
use super::reference::{self, SteadyState};
use crate::State;
use crate::aero::lattice::{AeroState, CirculationSolver, Plate};
use crate::aero::{Linearisation, Pose};
use crate::case::Case;
use crate::error::InvalidParameters;
use crate::hamming::HammingState;
use crate::history::StepRecord;
use crate::simulation::{Checkpoint, Simulation};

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
}

/// The response of the linear model released from the steady state with
/// the perturbation `x0 = (h, alpha, h_dot, alpha_dot)`, over `steps`
/// steps, marched with the same start-up steps as the nonlinear integrator.
/// Vortices older than the model's explicit wake are dropped.
pub fn linear_response(model: &LinearModel, x0: [f64; 4], steps: usize) -> Vec<LinearRecord> {
    let f0 = model.free_derivative(&x0);
    let mut q = [0.0; STATE];
    for k in 0..4 {
        q[4 * k..4 * k + 4].copy_from_slice(&x0);
    }
    for k in 4..7 {
        q[4 * k..4 * k + 4].copy_from_slice(&f0);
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

/// A nonlinear [`Simulation`] of `case` that starts in the discrete steady
/// state at its reduced velocity and preset angle (the plate at rest at its
/// equilibrium, the steady bound circulation, the starting vortex taken to
/// infinity: its circulation counts in Kelvin's theorem as if truncated),
/// released with the perturbation `x0 = (h, alpha, h_dot, alpha_dot)` from
/// it; the first derivative uses the steady loads, as a release after a
/// hold does. Its unperturbed run (`x0 = 0`) stays at rest, so its response
/// to a small `x0` is what the linear model predicts, up to second order.
pub fn steady_start(case: &Case, x0: [f64; 4]) -> Result<Simulation, InvalidParameters> {
    let mut c = case.clone();
    c.about_equilibrium = false;
    c.hold_steps = 0;
    c.motion = crate::Motion::Free;
    let mut model = c.build_model(Pose::default());
    // The equilibrium the linear model is taken about: the discrete
    // plate's for the lattice's linearisation, the model's steady loads
    // otherwise.
    let (h, alpha) = match model.info().linearisation {
        Linearisation::DiscreteLattice => {
            let st = steady_state(&c).ok_or_else(|| no_equilibrium(&c))?;
            (st.pose.h, st.alpha)
        }
        Linearisation::ContinuousStates => {
            crate::equilibrium::model_equilibrium(&*model, &c, c.reduced_velocity)
                .ok_or_else(|| no_equilibrium(&c))?
        }
    };
    let pose = Pose {
        h,
        theta: c.preset_angle + alpha,
        h_dot: 0.0,
        alpha_dot: 0.0,
    };
    let mut z = vec![0.0; model.state_names().len()];
    let loads = model.settle(&pose, &mut z);
    let s = State::from_array([h + x0[0], alpha + x0[1], x0[2], x0[3]]);
    let structure = c.structure(c.reduced_velocity);
    let (y0, f0) = crate::coupling::start_derivative(
        &mut *model,
        &structure,
        0.0,
        &s,
        &z,
        (loads.cn, loads.cm),
    );
    let checkpoint = at_rest(&c, y0, f0, (loads.cn, loads.cm, loads.cl), model.save());
    Simulation::resume(c, &checkpoint)
}

/// The checkpoint of a free response about to start from `y0` (with
/// derivative `f0`) under the loads `(cn, cm, cl)`, the flow in `aero`.
fn at_rest(
    c: &Case,
    y0: Vec<f64>,
    f0: Vec<f64>,
    loads: (f64, f64, f64),
    aero: Option<AeroState>,
) -> Checkpoint {
    Checkpoint {
        current: StepRecord {
            step: 0,
            time: 0.0,
            h: y0[0],
            alpha: y0[1],
            h_dot: y0[2],
            alpha_dot: y0[3],
            cn: loads.0,
            cm: loads.1,
            cl: loads.2,
            converged: true,
            ..StepRecord::default()
        },
        unconverged_steps: 0,
        release_step: 0,
        reduced_velocity: c.reduced_velocity,
        aero,
        holding: None,
        integrator: Some(HammingState {
            dt: c.aero.time_step,
            tolerance: c.corrector.tolerance,
            max_iterations: c.corrector.max_iterations,
            t: 0.0,
            steps: 0,
            y: vec![y0; 4],
            f: vec![f0; 3],
            last_pc: None,
        }),
        aero_states: None,
    }
}

fn no_equilibrium(c: &Case) -> InvalidParameters {
    InvalidParameters(vec![crate::error::InvalidParameter {
        key: "flow.reduced_velocity",
        value: format!("{}", c.reduced_velocity),
        requirement: "the section has no static equilibrium at this speed and preset \
                      angle (static divergence)"
            .into(),
    }])
}
