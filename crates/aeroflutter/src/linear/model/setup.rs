//! The pieces of the linear model's set-up: the reference state, the
//! explicit wake, the new vortex's columns, the wake functionals and the
//! far wake's targets.

use super::{FUNCTIONALS, FarTarget, GustTarget, LinearError, LinearOptions, Terms};
use crate::aero::lattice::{CirculationSolver, Plate, VortexKernel};
use crate::case::Case;
use crate::linear::reference::{self, SteadyState};

/// The reference state of `case` at `speed`: its static equilibrium under
/// the discrete plate's steady loads, or (without the static offsets) the
/// preset angle itself (not an equilibrium; a what-if, and the corrector
/// check of `resolution`, which needs no equilibrium).
pub(super) fn steady_state(
    case: &Case,
    speed: f64,
    terms: Terms,
    solver: &CirculationSolver,
    plate: &Plate,
) -> Result<SteadyState, LinearError> {
    let n = case.aero.elements;
    let section = case.section;
    let factors = reference::steady_load_factors(solver, plate);
    Ok(if terms.static_offsets {
        let (h, alpha) = reference::equilibrium(
            &section,
            &case.springs,
            speed,
            case.preset_angle,
            n,
            factors,
        )
        .ok_or(LinearError::NoEquilibrium {
            speed,
            preset_angle_deg: case.preset_angle.to_degrees(),
        })?;
        SteadyState::at(solver, plate, h, alpha, case.preset_angle)
    } else {
        SteadyState::at(solver, plate, 0.0, 0.0, case.preset_angle)
    })
}

/// The explicit wake's vortex positions, newest first: the steady state's
/// tracers (with the wake's inclination) or the extended chord line, one
/// step apart, out to `options.wake_length` chords.
pub(super) fn explicit_wake(
    case: &Case,
    options: &LinearOptions,
    steady: &SteadyState,
    plate: &Plate,
    kernel: &VortexKernel,
) -> (Vec<f64>, Vec<f64>) {
    let dt = case.aero.time_step;
    let nf = case.aero.elements as f64;
    let limit = options.wake_length.max(0.0) * nf;
    let max = ((limit / dt).ceil() as usize + 8).max(1);
    if options.terms.wake_inclination {
        reference::tracer_wake(
            steady,
            plate,
            kernel,
            case.aero.shed_fraction,
            dt,
            limit,
            max,
        )
    } else {
        // Along the extended chord line, one step apart.
        let (xe, ye) = plate.trailing_edge(&steady.pose);
        let (tx, ty) = Plate::tangent(&steady.pose);
        let mut xs = Vec::new();
        let mut ys = Vec::new();
        for k in 1..=max {
            let s = (case.aero.shed_fraction + k as f64) * dt;
            if s > limit {
                break;
            }
            xs.push(xe + s * tx);
            ys.push(ye + s * ty);
        }
        (xs, ys)
    }
}

/// Ground positions of points of the plate (control points, bound vortices).
type PlatePoints<'a> = &'a [(f64, f64)];

/// Load functionals' weights over the plate's points, each with its index
/// among the wake functionals.
pub(super) type Weights<'a> = &'a [(usize, &'a Vec<f64>)];

/// The wake functionals of a unit vortex at each explicit wake position:
/// its normal wash at the control points and tangential flow at the bound
/// vortices, weighted by the load functionals (`weights.0` normal, `.1`
/// tangential).
pub(super) fn wake_functionals(
    (wake_x, wake_y): (&[f64], &[f64]),
    (cps, bvs): (PlatePoints<'_>, PlatePoints<'_>),
    kernel: &VortexKernel,
    ((nx, ny), (tx, ty)): ((f64, f64), (f64, f64)),
    (wn_weights, wt_weights): (Weights<'_>, Weights<'_>),
) -> Vec<[f64; FUNCTIONALS]> {
    let functionals_of = |zx: f64, zy: f64| -> [f64; FUNCTIONALS] {
        let mut out = [0.0; FUNCTIONALS];
        for (i, &(x, y)) in cps.iter().enumerate() {
            let (u, v) = kernel.unit_velocity(x, y, zx, zy);
            let wn = u * nx + v * ny;
            for &(m, wv) in wn_weights {
                out[m] += wv[i] * wn;
            }
        }
        for (j, &(x, y)) in bvs.iter().enumerate() {
            let (u, v) = kernel.unit_velocity(x, y, zx, zy);
            let wt = u * tx + v * ty;
            for &(m, wv) in wt_weights {
                out[m] += wv[j] * wt;
            }
        }
        out
    };
    wake_x
        .iter()
        .zip(wake_y)
        .map(|(&x, &y)| functionals_of(x, y))
        .collect()
}

/// Where the new vortex is shed from the steady pose, its unit normal wash
/// at the control points and its unit tangential flow at the bound vortices.
pub(super) fn shed_columns(
    case: &Case,
    terms: Terms,
    plate: &Plate,
    pose: &crate::aero::Pose,
    (cps, bvs): (PlatePoints<'_>, PlatePoints<'_>),
    kernel: &VortexKernel,
) -> ((f64, f64), Vec<f64>, Vec<f64>) {
    let dt = case.aero.time_step;
    let (nx, ny) = Plate::normal(pose);
    let (tx, ty) = Plate::tangent(pose);
    let (xe, ye) = plate.trailing_edge(pose);
    let (sx, sy) = if terms.wake_inclination {
        (xe + case.aero.shed_fraction * dt, ye)
    } else {
        (
            xe + case.aero.shed_fraction * dt * tx,
            ye + case.aero.shed_fraction * dt * ty,
        )
    };
    // The new vortex's unit normal wash at the control points and its
    // unit tangential flow at the bound vortices.
    let b: Vec<f64> = cps
        .iter()
        .map(|&(x, y)| {
            let (u, v) = kernel.unit_velocity(x, y, sx, sy);
            u * nx + v * ny
        })
        .collect();
    let s_col: Vec<f64> = bvs
        .iter()
        .map(|&(x, y)| {
            let (u, v) = kernel.unit_velocity(x, y, sx, sy);
            u * tx + v * ty
        })
        .collect();
    ((sx, sy), b, s_col)
}

/// The plate's points with their weights in the functionals: the control
/// points (weighted by the normal-wash functionals, `true`) and the bound
/// vortices (by the tangential ones, `false`).
fn weighted_points(
    cps: &[(f64, f64)],
    bvs: &[(f64, f64)],
    wn_weights: Weights<'_>,
    wt_weights: Weights<'_>,
) -> Vec<((f64, f64), [f64; FUNCTIONALS], bool)> {
    let mut t = Vec::with_capacity(cps.len() + bvs.len());
    for (i, &p) in cps.iter().enumerate() {
        let mut weights = [0.0; FUNCTIONALS];
        for &(m, wv) in wn_weights {
            weights[m] = wv[i];
        }
        t.push((p, weights, true));
    }
    for (j, &p) in bvs.iter().enumerate() {
        let mut weights = [0.0; FUNCTIONALS];
        for &(m, wv) in wt_weights {
            weights[m] = wv[j];
        }
        t.push((p, weights, false));
    }
    t
}

/// The targets of the closed-form far wake: the control points (normal
/// wash, weighted by the normal-wash functionals) and the bound vortices
/// (tangential flow, weighted by the tangential ones).
pub(super) fn far_targets(
    cps: &[(f64, f64)],
    bvs: &[(f64, f64)],
    normal: (f64, f64),
    tangent: (f64, f64),
    wn_weights: Weights<'_>,
    wt_weights: Weights<'_>,
) -> Vec<FarTarget> {
    let c = |(ex, ey): (f64, f64)| {
        num_complex::Complex64::new(0.0, 1.0) * num_complex::Complex64::new(ex, ey)
            / (2.0 * std::f64::consts::PI)
    };
    weighted_points(cps, bvs, wn_weights, wt_weights)
        .into_iter()
        .map(|((x, y), weights, control)| FarTarget {
            z: num_complex::Complex64::new(x, y),
            direction: c(if control { normal } else { tangent }),
            weights,
        })
        .collect()
}

/// The points where a vertical gust enters the linear evaluation, with
/// their weights in the functionals: the control points (the gust's normal
/// component `cos(theta)`, averaged over an element as the time domain
/// does, weighted by the normal-wash functionals) and the bound vortices
/// (its tangential component `-sin(theta)`, by the tangential ones).
pub(super) fn gust_targets(
    cps: &[(f64, f64)],
    bvs: &[(f64, f64)],
    normal: (f64, f64),
    tangent: (f64, f64),
    wn_weights: Weights<'_>,
    wt_weights: Weights<'_>,
) -> Vec<GustTarget> {
    weighted_points(cps, bvs, wn_weights, wt_weights)
        .into_iter()
        .map(|((x, _), weights, control)| {
            let component = if control { normal.1 } else { tangent.1 };
            GustTarget {
                x,
                weights: weights.map(|w| w * component),
                averaged: control,
            }
        })
        .collect()
}
