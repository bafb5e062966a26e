//! Error bars on flutter speeds from the linear model, their JSON fields,
//! and the warning printed when a result is not converged in the elements.

use crate::Case;
use crate::config::{self, CaseFile};
use crate::linear::stability::error_bar_from;
use crate::linear::{EigenFlutter, ErrorBar, LinearOptions, StabilityError, eigen_flutter};
use serde_json::json;

/// The error bar of the eigen flutter speed of `case` (its preset angle):
/// `Nel`, `2 Nel`, `4 Nel` (`levels`), from `base` if already found.
pub fn error_bar(
    case: &Case,
    options: &LinearOptions,
    tolerance: f64,
    levels: usize,
    base: Option<EigenFlutter>,
) -> Result<ErrorBar, StabilityError> {
    let base = match base {
        Some(b) => b,
        None => eigen_flutter(case, options)?,
    };
    error_bar_from(case, options, levels, tolerance, base)
}

/// The error-bar fields of a result whose reported flutter speed is
/// `reported` (the eigen one, or the time-domain one at the same
/// discretisation): `extrapolated_flutter_speed`, `estimated_error`
/// (relative error of `reported`), `observed_order`, `converged`, and the
/// refinement levels.
pub fn fields(bar: &ErrorBar, reported: f64, tolerance: f64) -> serde_json::Value {
    let error = bar.relative_error(reported);
    json!({
        "extrapolated_flutter_speed": bar.extrapolated_flutter_speed,
        "estimated_error": error,
        "observed_order": bar.observed_order,
        "converged": error <= tolerance,
        "error_tolerance": tolerance,
        "error_levels": bar.levels.iter().map(|(n, v)| json!({"elements": n, "flutter_speed": v})).collect::<Vec<_>>(),
        "reference_levels": bar.reference_levels.iter().map(|(n, v)| json!({"elements": n, "flutter_speed": v})).collect::<Vec<_>>(),
        "reference_order": bar.reference_order,
        "monotone": bar.monotone,
        "elements_needed": bar.elements_for(error, tolerance),
    })
}

/// Adds the error-bar [`fields`] to the result object `v` and returns the
/// [`warning`], if any.
pub fn attach(
    v: &mut serde_json::Value,
    bar: &ErrorBar,
    reported: f64,
    tolerance: f64,
    what: &str,
) -> Option<String> {
    for (k, x) in fields(bar, reported, tolerance)
        .as_object()
        .into_iter()
        .flatten()
    {
        v[k] = x.clone();
    }
    warning(bar, reported, tolerance, what)
}

/// The warning for an unconverged flutter speed, or `None`.
pub fn warning(bar: &ErrorBar, reported: f64, tolerance: f64, what: &str) -> Option<String> {
    let ext = bar.extrapolated_flutter_speed;
    let error = bar.relative_error(reported);
    if error <= tolerance {
        return None;
    }
    let n = bar.levels[0].0;
    let needed = bar.elements_for(error, tolerance);
    let range = if bar.monotone {
        String::new()
    } else {
        " The flutter speed does not yet converge monotonically over these element counts, \
         so the element count suggested is rough; aero.load_scheme = \"second_order\" converges \
         faster."
            .to_string()
    };
    Some(format!(
        "warning: {what}: the flutter speed at {n} elements ({reported:.4}) is estimated {:.1} % off \
         (extrapolated {ext:.4} from {} to {} elements), above flutter.error_tolerance = {} %; \
         about {needed} elements would bring it within (--set aero.elements={needed}), \
         or use the extrapolated value.{range}",
        100.0 * error,
        n,
        bar.levels.last().map(|l| l.0).unwrap_or(n),
        100.0 * tolerance,
    ))
}

/// For `damping`, `lco` and `bifurcation`: the eigen error bar of the
/// case at each preset angle, and the warning for each one that is
/// unconverged (none when the section has no flutter point).
pub fn warnings_for_case(
    file: &CaseFile,
    case: &Case,
    angles_deg: &[f64],
    command: &str,
) -> Vec<String> {
    let mut warnings = Vec::new();
    let Ok((options, tolerance)) = config::linear_options(file) else {
        return warnings;
    };
    for &a in angles_deg {
        let mut c = case.clone();
        c.preset_angle = a.to_radians();
        if let Ok(bar) = error_bar(&c, &options, tolerance, 3, None)
            && let Some(w) = warning(
                &bar,
                bar.flutter.flutter_speed,
                tolerance,
                &format!("{command}, preset angle {a} deg"),
            )
        {
            warnings.push(w);
        }
    }
    warnings
}
