//! The static divergence of the linearised section: the speed at which
//! its real root passes through `lambda = 1` (no stable static equilibrium
//! beyond it).

use crate::Case;

/// Whether `case` has a stable static equilibrium at speed `v` (under its
/// model's linearised steady loads): the torsional stiffness left after the
/// aerodynamic one is positive, i.e. no real root of the linearised
/// section has passed through `lambda = 1`.
fn statically_stable(case: &Case, loads: crate::aero::SteadyLoads, v: f64) -> bool {
    crate::equilibrium::equilibrium_under(
        loads,
        &case.section,
        &case.springs,
        v,
        case.preset_angle,
        case.aero.elements,
    )
    .is_some()
}

/// The static divergence speed `V_D` of `case` at its preset angle: where
/// the real root of the linearised section passes through `lambda = 1`
/// (the aerodynamic pitch stiffness equals the spring's; for linear
/// springs at preset 0, `V_D^2 = pi mu r_a^2 / (2 k_m)` with `k_m` the
/// steady moment slope about the elastic axis), by bisection to `1e-9`
/// relative. `None` when the elastic axis is at or ahead of the
/// aerodynamic centre (`k_m <= 0`), or when the section is still stable at
/// twice the linear estimate (stiffening springs).
pub fn static_divergence_speed(case: &Case) -> Option<f64> {
    let loads = case.build_model(Default::default()).linear_steady_loads();
    let km = match loads {
        crate::aero::SteadyLoads::Plate((_, km)) | crate::aero::SteadyLoads::Linear((_, km)) => km,
    };
    if km <= 0.0 {
        return None;
    }
    let r2 = case.section.radius_of_gyration.powi(2);
    let linear = (std::f64::consts::PI * case.section.mass_ratio * r2 / (2.0 * km)).sqrt();
    let (mut lo, mut hi) = (0.0, 2.0 * linear);
    if statically_stable(case, loads, hi) {
        return None;
    }
    while hi - lo > 1e-9 * hi {
        let mid = 0.5 * (lo + hi);
        if statically_stable(case, loads, mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(hi)
}

/// The static divergence speed below `hi` (no equilibrium there), by
/// bisection to 1e-4 from `lo` (or from 0 if `lo` has none either).
pub(super) fn divergence_speed(case: &Case, mut lo: f64, mut hi: f64) -> f64 {
    let loads = case.build_model(Default::default()).linear_steady_loads();
    let exists = |v: f64| statically_stable(case, loads, v);
    if !exists(lo) {
        lo = 0.0;
    }
    while hi - lo > 1e-4 {
        let mid = 0.5 * (lo + hi);
        if exists(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}
