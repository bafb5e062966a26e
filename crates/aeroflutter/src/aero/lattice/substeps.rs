//! Sub-stepped convection of the wake near the plate.
//!
//! The paper's lattice moves every wake vortex by one explicit Euler step
//! of the velocity at the step's end. In attached flow that is enough (the
//! trailing-edge sheet leaves the plate at the freestream's pace; Case 3A's
//! motion without shedding has its lift's phase converged to 0.04 deg). A
//! shed leading-edge layer rolls up over the plate: its young vortices turn
//! about each other at a rate `G / (pi d^2)` of a fraction of a turn per
//! step, and Euler's step turns such a pair outwards by
//! `sqrt(1 + (w dt)^2)` every step. On Ramesh et al.'s Case 3A this was the
//! largest error of the separated flow: with one Euler step its lift's
//! phase read 115 deg at 20 elements and `dtau = 1` and fell by 40 deg over
//! a sixteenfold refinement; with the near wake in Heun sub-steps it reads
//! 56 deg there, and Euler needs more than 16 sub-steps to come as near
//! (docs/models.md).
//!
//! Here the vortices within [`NEAR_CHORDS`] of the plate move in
//! `substeps` sub-steps of Euler's or Heun's scheme. Over the step the
//! bound vortices stay where the step put them, and what the rest of the
//! wake (and the freestream or gust) induces on the near vortices is held
//! at its value at the step's start; the near vortices' effect on one
//! another and the bound vortices' are evaluated again at every stage. The
//! first stage uses the step's own velocities, so one Euler sub-step is
//! the paper's step bit for bit.

use super::kernel::{Sources, VortexKernel};
use super::leading_edge::{PlateFrame, crossing};

/// Wake vortices nearer the plate than this many chords (beside it, or
/// beyond either edge) move in sub-steps.
pub const NEAR_CHORDS: f64 = 1.0;

/// How the wake near the plate moves within a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum NearWakeScheme {
    /// Explicit Euler sub-steps (one of them is the paper's step).
    #[default]
    Euler,
    /// Heun's second-order scheme (an Euler predictor, then the average of
    /// the velocities at both ends) in each sub-step.
    Heun,
}

/// The near wake's convection: its scheme and sub-steps per time step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct NearWake {
    /// The scheme of each sub-step.
    pub scheme: NearWakeScheme,
    /// Sub-steps per time step (at least 1).
    pub substeps: usize,
}

impl NearWake {
    /// The paper's convection: one Euler step.
    pub const PAPER: NearWake = NearWake {
        scheme: NearWakeScheme::Euler,
        substeps: 1,
    };

    /// Shedding's (`aero.leading_edge = "lesp"`), each of
    /// `aero.near_wake_scheme` and `aero.convection_substeps` unless set: two
    /// Heun sub-steps (on Case 3A at 20 elements and `dtau = 1` the lift's
    /// phase reads 64.8, 55.9, 57.2, 54.8 deg with 1, 2, 4, 8 of them,
    /// within its cycle-to-cycle scatter of 1 to 3 deg from 2 on).
    pub const SHEDDING: NearWake = NearWake {
        scheme: NearWakeScheme::Heun,
        substeps: 2,
    };

    /// Whether the near wake moves apart from the rest (anything but the
    /// paper's single Euler step).
    pub fn is_substepped(&self) -> bool {
        *self != Self::PAPER
    }
}

/// The wake's positions, circulations and velocities at a step's start.
pub struct WakeAtStart<'a> {
    /// Abscissae, element lengths (moved in place).
    pub x: &'a mut [f64],
    /// Ordinates, element lengths (moved in place).
    pub y: &'a mut [f64],
    /// Circulations.
    pub gamma: &'a [f64],
    /// Velocities at the step's start (all sources), element lengths per
    /// unit `dtau`.
    pub u: &'a [f64],
    /// See `u`.
    pub v: &'a [f64],
}

/// Moves the wake vortices `near` (indices into `wake`) over one step of
/// `dt` as `how` says; vortices from `old` on joined the wake in this
/// step. `frames` are the plate's line before and after the step (no
/// vortex is carried through the plate, as in the single step).
#[allow(clippy::too_many_arguments)]
pub fn convect_near(
    kernel: &VortexKernel,
    bound: Sources<'_>,
    frames: Option<(&PlateFrame, &PlateFrame)>,
    wake: WakeAtStart<'_>,
    near: &[usize],
    old: usize,
    dt: f64,
    how: NearWake,
) {
    let m = near.len();
    if m == 0 {
        return;
    }
    let substeps = how.substeps.max(1);
    let heun = how.scheme == NearWakeScheme::Heun;
    let h = dt / substeps as f64;
    let mut px: Vec<f64> = near.iter().map(|&k| wake.x[k]).collect();
    let mut py: Vec<f64> = near.iter().map(|&k| wake.y[k]).collect();
    let pg: Vec<f64> = near.iter().map(|&k| wake.gamma[k]).collect();
    let mut u: Vec<f64> = near.iter().map(|&k| wake.u[k]).collect();
    let mut v: Vec<f64> = near.iter().map(|&k| wake.v[k]).collect();
    // What the far wake and the flow induce, held over the step.
    let (mut fu, mut fv) = (u.clone(), v.clone());
    if how.is_substepped() {
        let (mut nu, mut nv) = (vec![0.0; m], vec![0.0; m]);
        local_velocities(kernel, bound, &px, &py, &pg, &mut nu, &mut nv);
        for i in 0..m {
            fu[i] -= nu[i];
            fv[i] -= nv[i];
        }
    }
    // Heun's predictor: its positions and velocities.
    let (mut qx, mut qy, mut u2, mut v2) = if heun {
        (vec![0.0; m], vec![0.0; m], vec![0.0; m], vec![0.0; m])
    } else {
        Default::default()
    };
    for s in 0..substeps {
        if s > 0 {
            u.copy_from_slice(&fu);
            v.copy_from_slice(&fv);
            local_velocities(kernel, bound, &px, &py, &pg, &mut u, &mut v);
        }
        if heun {
            for i in 0..m {
                qx[i] = px[i] + u[i] * h;
                qy[i] = py[i] + v[i] * h;
            }
            u2.copy_from_slice(&fu);
            v2.copy_from_slice(&fv);
            local_velocities(kernel, bound, &qx, &qy, &pg, &mut u2, &mut v2);
            for i in 0..m {
                u[i] = 0.5 * (u[i] + u2[i]);
                v[i] = 0.5 * (v[i] + v2[i]);
            }
        }
        for i in 0..m {
            let from = (px[i], py[i]);
            px[i] += u[i] * h;
            py[i] += v[i] * h;
            if let Some((before, after)) = frames {
                let start = if s == 0 && near[i] < old {
                    before
                } else {
                    after
                };
                if let Some((x, y)) = crossing(start, after, from, (px[i], py[i])) {
                    px[i] = x;
                    py[i] = y;
                }
            }
        }
    }
    for (i, &k) in near.iter().enumerate() {
        wake.x[k] = px[i];
        wake.y[k] = py[i];
    }
}

/// Adds the bound vortices' and the near vortices' own velocities at the
/// near vortices.
fn local_velocities(
    kernel: &VortexKernel,
    bound: Sources<'_>,
    x: &[f64],
    y: &[f64],
    g: &[f64],
    u: &mut [f64],
    v: &mut [f64],
) {
    kernel.add_velocities_over_targets(x, y, bound, u, v);
    kernel.add_self_velocities_of_few(x, y, g, u, v);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::lattice::CoreModel;

    const CORE: VortexKernel = VortexKernel {
        model: CoreModel::LambOseen,
        radius: 0.5,
    };

    /// One step of the vortices `near` among `(x, y, gamma)` with the
    /// velocities `(u, v)`, without bound vortices or a plate.
    #[allow(clippy::too_many_arguments)]
    fn step(
        x: &mut [f64],
        y: &mut [f64],
        gamma: &[f64],
        (u, v): (&[f64], &[f64]),
        near: &[usize],
        dt: f64,
        how: NearWake,
    ) {
        let bound = Sources {
            x: &[],
            y: &[],
            gamma: &[],
        };
        let wake = WakeAtStart { x, y, gamma, u, v };
        convect_near(&CORE, bound, None, wake, near, gamma.len(), dt, how);
    }

    /// Two equal vortices a distance `d` apart turn about their midpoint
    /// at `G / (pi d^2)` (outside their cores) and keep their distance;
    /// Euler's steps move them apart, its sub-steps converge to the circle
    /// at first order, Heun's at third.
    #[test]
    fn sub_steps_keep_a_co_rotating_pair_on_its_circle() {
        let (g, d) = (3.0, 2.0);
        let gamma = [g, g];
        let run = |how: NearWake, steps: usize, dt: f64| {
            let (mut x, mut y) = (vec![-d / 2.0, d / 2.0], vec![0.0, 0.0]);
            for _ in 0..steps {
                let (mut u, mut v) = (vec![0.0; 2], vec![0.0; 2]);
                CORE.add_self_velocities(&x, &y, &gamma, &mut u, &mut v);
                step(&mut x, &mut y, &gamma, (&u, &v), &[0, 1], dt, how);
            }
            (x[1] - x[0]).hypot(y[1] - y[0])
        };
        // A quarter turn in 10 steps.
        let omega = g / (std::f64::consts::PI * d * d);
        let dt = std::f64::consts::FRAC_PI_2 / omega / 10.0;
        let errors = |scheme: NearWakeScheme| -> Vec<f64> {
            [1, 2, 4, 8]
                .iter()
                .map(|&substeps| (run(NearWake { scheme, substeps }, 10, dt) - d).abs())
                .collect()
        };
        let euler = errors(NearWakeScheme::Euler);
        assert!(euler[0] > 0.1, "Euler's pair spreads: {euler:?}");
        for w in euler.windows(2) {
            let ratio = w[1] / w[0];
            assert!((0.4..0.6).contains(&ratio), "first order: {euler:?}");
        }
        // Heun's turns a rotation by `|1 + i z - z^2 / 2| = sqrt(1 + z^4 / 4)`
        // per step of `z = w h`: its radius errs at third order. Two of its
        // sub-steps beat eight of Euler's.
        let heun = errors(NearWakeScheme::Heun);
        for w in heun.windows(2) {
            let ratio = w[1] / w[0];
            assert!((0.09..0.16).contains(&ratio), "third order: {heun:?}");
        }
        assert!(heun[1] < euler[3], "{heun:?} against {euler:?}");
    }

    /// One sub-step is the plain Euler step, and vortices outside `near`
    /// are left alone.
    #[test]
    fn one_sub_step_is_the_euler_step() {
        let gamma = [1.0, -2.0, 0.5];
        let (mut x, mut y) = (vec![0.0, 1.0, 3.0], vec![0.0, 0.5, -1.0]);
        let (u, v) = (vec![0.3, -0.1, 7.0], vec![0.2, 0.4, 7.0]);
        step(
            &mut x,
            &mut y,
            &gamma,
            (&u, &v),
            &[0, 1],
            0.5,
            NearWake::PAPER,
        );
        assert_eq!(x, [0.15, 0.95, 3.0]);
        assert_eq!(y, [0.1, 0.7, -1.0]);
    }
}
