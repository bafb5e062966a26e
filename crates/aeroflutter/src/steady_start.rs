//! A nonlinear run started in the steady state about which the linear
//! model is taken (to check one against the other, and to release a
//! flutter search from it). Above the driver, below the analyses.

use crate::aero::{AeroState, Pose};
use crate::case::Case;
use crate::equilibrium::equilibrium_under;
use crate::error::InvalidParameters;
use crate::hamming::HammingState;
use crate::history::StepRecord;
use crate::simulation::{Checkpoint, Simulation};
use crate::structure::State;

/// A nonlinear [`Simulation`] of `case` that starts in the steady state of
/// its model's linearisation (`linear`) at its reduced velocity and preset angle (the plate at rest at its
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
    // The equilibrium the linear model is taken about.
    let (h, alpha) = equilibrium_under(
        model.linear_steady_loads(),
        &c.section,
        &c.springs,
        c.reduced_velocity,
        c.preset_angle,
        c.aero.elements,
    )
    .ok_or_else(|| no_equilibrium(&c))?;
    let pose = Pose {
        h,
        theta: c.preset_angle + alpha,
        h_dot: 0.0,
        alpha_dot: 0.0,
        ..Pose::default()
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
        (loads.cn, loads.cm, loads.cl, loads.ch),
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
