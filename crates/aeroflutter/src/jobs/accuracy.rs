//! Error bars on flutter speeds from the linear model, their JSON fields,
//! and the warning printed when a result is not converged in the elements.

use crate::Case;
use crate::linear::stability::error_bar_from;
use crate::linear::{EigenFlutter, ErrorBar, LinearOptions, StabilityError, eigen_flutter};
use serde::Serialize;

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

/// One refinement level: an element count and its flutter speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Level {
    /// Element count `Nel`.
    pub elements: usize,
    /// Flutter speed at that count.
    pub flutter_speed: f64,
}

/// The error-bar fields of a result (flattened into it).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ErrorBarFields {
    /// The flutter speed extrapolated in the elements (`None` without a
    /// reliable estimate).
    pub extrapolated_flutter_speed: Option<f64>,
    /// Estimated relative error of the reported flutter speed (`None`
    /// without a reliable estimate).
    pub estimated_error: Option<f64>,
    /// Whether the refinement levels agree well enough for an estimate.
    pub error_estimate_reliable: bool,
    /// How the estimate was made: `"extrapolation"` (Richardson's, of
    /// the second-order levels at their expected order), `"levels_agree"`
    /// (a bound: every level within `estimated_error` of the reported
    /// speed, where their order says nothing) or `"none"`.
    pub error_estimate_kind: EstimateKind,
    /// Observed order of convergence of the case's levels in the
    /// elements, as measured (`null` where their increments change sign).
    pub observed_order: Option<f64>,
    /// Whether the estimate is reliable and within the tolerance.
    pub converged: bool,
    /// The tolerance (`flutter.error_tolerance`), relative.
    pub error_tolerance: f64,
    /// The refinement levels of the case's scheme.
    pub error_levels: Vec<Level>,
    /// The levels of the reference (second-order) scheme.
    pub reference_levels: Vec<Level>,
    /// The reference scheme's observed order, as measured (`null` where
    /// its increments change sign).
    pub reference_order: Option<f64>,
    /// Whether the levels converge monotonically.
    pub monotone: bool,
    /// Elements needed for the tolerance (`null` without an estimate).
    pub elements_needed: Option<usize>,
    /// Time steps per period of the flutter mode ([`steps_per_period`]).
    pub steps_per_period: f64,
}

/// The error-bar fields of a result whose reported flutter speed is
/// `reported` (the eigen one, or the time-domain one at the same
/// discretisation): `extrapolated_flutter_speed`, `estimated_error`
/// (relative error of `reported`), `observed_order`, `converged`, and the
/// refinement levels.
pub fn error_bar_fields(bar: &ErrorBar, reported: f64, tolerance: f64) -> ErrorBarFields {
    // Without an estimate, the extrapolation and the error are null and
    // the result is not converged.
    let e = estimate(bar, reported, tolerance);
    let levels = |l: &[(usize, f64)]| {
        l.iter()
            .map(|&(elements, flutter_speed)| Level {
                elements,
                flutter_speed,
            })
            .collect()
    };
    ErrorBarFields {
        extrapolated_flutter_speed: e.best,
        estimated_error: e.error,
        error_estimate_reliable: e.kind != EstimateKind::None,
        error_estimate_kind: e.kind,
        observed_order: bar.measured_order,
        converged: e.error.is_some_and(|x| x <= tolerance),
        error_tolerance: tolerance,
        error_levels: levels(&bar.levels),
        reference_levels: levels(&bar.reference_levels),
        reference_order: bar.measured_reference_order,
        monotone: bar.monotone,
        elements_needed: e.error.map(|x| bar.elements_for(x, tolerance)),
        steps_per_period: steps_per_period(bar),
    }
}

/// The error bar in words for a summary line, after the flutter speed:
/// `", extrapolated 2.09072 (estimated error 0.24 %)"`, `", converged
/// within 0.03 % (the refinement levels agree)"` or `", no reliable error
/// estimate (see the warning)"`.
pub fn summary(fields: &ErrorBarFields) -> String {
    match (
        fields.error_estimate_kind,
        fields.extrapolated_flutter_speed,
        fields.estimated_error,
    ) {
        (EstimateKind::Extrapolation, Some(v), Some(e)) => {
            format!(", extrapolated {v:.5} (estimated error {:.2} %)", 100.0 * e)
        }
        (EstimateKind::LevelsAgree, _, Some(e)) => {
            format!(
                ", converged within {:.2} % (the refinement levels agree)",
                100.0 * e
            )
        }
        _ => ", no reliable error estimate (see the warning)".to_string(),
    }
}

/// How a flutter speed's discretisation error was estimated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EstimateKind {
    /// Richardson's extrapolation of the second-order levels, which
    /// converge at their expected order.
    Extrapolation,
    /// The levels' order says nothing (increments not yet asymptotic, or
    /// at round-off), but all of them agree with the reported speed to
    /// within half the tolerance: that agreement, with room for a drift,
    /// bounds the error ("converged within X").
    LevelsAgree,
    /// No estimate: the levels disagree.
    None,
}

/// A flutter speed's error estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// How it was made.
    pub kind: EstimateKind,
    /// The best value of the flutter speed: the extrapolation, or the
    /// finest reference level (`None` without an estimate).
    pub best: Option<f64>,
    /// The estimated relative error of the reported speed, or its bound.
    pub error: Option<f64>,
}

/// The error estimate of the flutter speed `reported` from its refinement
/// levels `bar`, against `tolerance` (relative).
pub fn estimate(bar: &ErrorBar, reported: f64, tolerance: f64) -> Estimate {
    if reliable(bar, reported) {
        return Estimate {
            kind: EstimateKind::Extrapolation,
            best: Some(bar.extrapolated_flutter_speed),
            error: Some(bar.relative_error(reported)),
        };
    }
    let bound = agreement(bar, reported);
    if bound <= 0.5 * tolerance {
        Estimate {
            kind: EstimateKind::LevelsAgree,
            best: bar.reference_levels.last().map(|l| l.1),
            error: Some(bound),
        }
    } else {
        Estimate {
            kind: EstimateKind::None,
            best: None,
            error: None,
        }
    }
}

/// The bound the levels themselves put on the error of `reported`
/// (relative): the spread of every level of both schemes and of
/// `reported`, plus twice the reference's last increment (room for a
/// drift that has not yet begun to shrink).
pub fn agreement(bar: &ErrorBar, reported: f64) -> f64 {
    let all = || {
        bar.levels
            .iter()
            .chain(&bar.reference_levels)
            .map(|l| l.1)
            .chain([reported])
    };
    let hi = all().fold(f64::NEG_INFINITY, f64::max);
    let lo = all().fold(f64::INFINITY, f64::min);
    let r = &bar.reference_levels;
    let drift = match r.len() {
        0 | 1 => 0.0,
        k => 2.0 * (r[k - 1].1 - r[k - 2].1).abs(),
    };
    let bound = (hi - lo + drift) / reported.abs();
    if bound.is_finite() {
        bound
    } else {
        f64::INFINITY
    }
}

/// Whether the refinement levels agree well enough for an error estimate:
/// the extrapolated flutter speed is positive and within half of the
/// reported one, and the second-order scheme it comes from converges at an
/// order within 0.5 of 2 (1.95 to 2.05 on 30 random sections at preset 0;
/// 0.5 at 15 deg on the paper's, where the levels are not yet in their
/// asymptotic range and the extrapolation is not an estimate).
pub fn reliable(bar: &ErrorBar, reported: f64) -> bool {
    let ext = bar.extrapolated_flutter_speed;
    ext.is_finite()
        && ext > 0.0
        && (ext - reported).abs() <= 0.5 * reported
        && order_as_expected(bar)
}

/// Whether the reference levels converge at about their scheme's order
/// (always, with fewer than three levels or a model without
/// discretisation, and where the last refinement moves the flutter speed
/// by less than [`SETTLED_INCREMENT`]: the order of increments that small
/// says nothing, e.g. 3.5 at 6 deg on the paper's section with the last
/// one 6.5e-6).
pub fn order_as_expected(bar: &ErrorBar) -> bool {
    let l = &bar.reference_levels;
    l.len() < 3
        || (bar.reference_order - bar.expected_reference_order).abs()
            <= ORDER_SLACK * bar.expected_reference_order / 2.0
        || ((l[l.len() - 1].1 - l[l.len() - 2].1) / l[l.len() - 1].1).abs() < SETTLED_INCREMENT
}

/// A last refinement increment below this (relative) needs no order.
pub const SETTLED_INCREMENT: f64 = 2e-5;

/// How far the reference scheme's observed order may be from 2 (from 1
/// on a plate with a flap, half as far).
pub const ORDER_SLACK: f64 = 0.5;

/// Time steps per period of the flutter mode at the flutter speed:
/// `pi Nel V_F / (w_F dtau)` (the period `2 pi / (w_F w_alpha)`, `w_alpha =
/// 2 / (Nel V)` in units of `U / l`).
pub fn steps_per_period(bar: &ErrorBar) -> f64 {
    let f = &bar.flutter;
    let (n, dt) = (bar.levels[0].0 as f64, bar.time_step);
    std::f64::consts::PI * n * f.flutter_speed / (f.flutter_frequency.abs() * dt)
}

/// Below this many time steps per period, a flutter crossing may come
/// from the integrator's own damping of a nearly neutral mode.
pub const MIN_STEPS_PER_PERIOD: f64 = 30.0;

/// The remark on a time step other than one element: measured on the
/// paper's section at preset 0 (20 to 80 elements, `aero.time_step` 0.5
/// and 2, both load schemes), the flutter speed then converges to a limit
/// 0.04 to 0.07 % away from Theodorsen's instead of to it, and more
/// slowly; the error estimate (from one element per step) does not see
/// that floor.
fn time_step_remark(time_step: f64) -> Option<String> {
    (time_step != 1.0).then(|| {
        format!(
            " aero.time_step = {time_step}: with a wake spacing other than one element the flutter \
             speed converges more slowly and to a limit about 0.04 to 0.07 % off (measured on the \
             paper's section with both load schemes at 0.5 and 2), which the error estimate (made \
             at one element per step) does not include; keep aero.time_step = 1 unless the time \
             step is what you study."
        )
    })
}

/// The warning for an unconverged flutter speed, or `None`.
pub fn warning(bar: &ErrorBar, reported: f64, tolerance: f64, what: &str) -> Option<String> {
    let ext = bar.extrapolated_flutter_speed;
    let error = bar.relative_error(reported);
    let steps = steps_per_period(bar);
    let coarse = (steps < MIN_STEPS_PER_PERIOD).then(|| {
        format!(
            " The flutter mode has only {steps:.0} time steps per period at this speed (fewer than {MIN_STEPS_PER_PERIOD:.0}): \
             the crossing may come from the time integration's own damping of a nearly neutral mode \
             rather than from the flow; check it with a smaller aero.time_step."
        )
    });
    let remarks = coarse.unwrap_or_default() + &time_step_remark(bar.time_step).unwrap_or_default();
    let list = |l: &[(usize, f64)]| {
        l.iter()
            .map(|(n, v)| format!("{v:.4} at {n}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let e = estimate(bar, reported, tolerance);
    if e.kind == EstimateKind::LevelsAgree {
        return (!remarks.is_empty()).then(|| format!("warning: {what}:{remarks}"));
    }
    if e.kind == EstimateKind::None {
        if !order_as_expected(bar) {
            let order = bar
                .measured_reference_order
                .map_or("no order (its increments change sign)".into(), |p| {
                    format!("order {p:.2} instead of {}", bar.expected_reference_order)
                });
            return Some(format!(
                "warning: {what}: no error estimate can be made: the second-order scheme converges \
                 at {order} (reference_order) over these element counts, flutter speeds {}, and \
                 the levels spread by {:.2} %, more than half of flutter.error_tolerance = {} %; \
                 they are not yet in their asymptotic range and their extrapolation ({ext:.4}) is \
                 no estimate. Refine: at --set aero.elements={} the levels run from there to {} \
                 and their spread shrinks as they converge.{remarks}",
                list(&bar.reference_levels),
                100.0 * agreement(bar, reported),
                100.0 * tolerance,
                4 * bar.levels[0].0,
                16 * bar.levels[0].0,
            ));
        }
        return Some(format!(
            "warning: {what}: no error estimate can be made: the refinement levels disagree \
             (flutter speeds {} elements; with the second-order scheme {}), so the crossing \
             found may not be the same mode at every level (a nearly neutral branch crossing \
             |lambda| = 1 at a speed that moves with the resolution); follow the branches with \
             `aeroflutter stability --speeds A:B:STEP` before trusting this flutter speed.{remarks}",
            list(&bar.levels),
            list(&bar.reference_levels),
        ));
    }
    if error <= tolerance {
        return (!remarks.is_empty()).then(|| format!("warning: {what}:{remarks}"));
    }
    let range = if bar.monotone {
        String::new()
    } else {
        " The flutter speed does not yet converge monotonically over these element counts, \
         so the element count suggested is rough."
            .to_string()
    };
    let n = bar.levels[0].0;
    let needed = bar.elements_for(error, tolerance);
    Some(format!(
        "warning: {what}: the flutter speed at {n} elements ({reported:.4}) is estimated {:.1} % off \
         (extrapolated {ext:.4} from {} to {} elements), above flutter.error_tolerance = {} %; \
         about {needed} elements would bring it within (--set aero.elements={needed}){}, \
         or use the extrapolated value.{range}{remarks}",
        100.0 * error,
        n,
        bar.levels.last().map(|l| l.0).unwrap_or(n),
        100.0 * tolerance,
        cheaper_scheme(bar, tolerance, needed),
    ))
}

/// The second-order load scheme as the cheaper fix, where it is one: its
/// own estimated error at the case's count, or the count it needs.
fn cheaper_scheme(bar: &ErrorBar, tolerance: f64, needed: usize) -> String {
    if bar.reference_levels == bar.levels {
        return String::new();
    }
    let n = bar.levels[0].0;
    let (reference_needed, reference_error) = bar.reference_elements_for(tolerance);
    let step = if bar.time_step == 1.0 {
        ""
    } else {
        " --set aero.time_step=1"
    };
    if reference_error <= tolerance {
        format!(
            "; cheaper: aero.load_scheme = \"second_order\" (--set aero.load_scheme=second_order{step}) \
             is estimated {:.2} % off at these {n} elements",
            100.0 * reference_error
        )
    } else if reference_needed < needed {
        format!(
            "; cheaper: aero.load_scheme = \"second_order\" (estimated {:.2} % off at {n}) \
             needs about {reference_needed} (--set aero.load_scheme=second_order{step} \
             --set aero.elements={reference_needed})",
            100.0 * reference_error
        )
    } else {
        String::new()
    }
}
