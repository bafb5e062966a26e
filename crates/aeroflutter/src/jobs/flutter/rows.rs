//! The rows of `flutter.json` and of the flutter report: a result per
//! preset angle and method, its comparison and convergence, and how a
//! time-domain search or an eigen point becomes one.

use crate::analysis::flutter::FlutterResult;
use crate::config::{self, InputError};
use crate::jobs::{accuracy, degrees};
use crate::linear::ErrorBar;
use serde::Serialize;

/// How the flutter speed is found (`time`, `eigen` or `both` in the
/// documents).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// Brent's method on the damping identified from time-domain runs (the
    /// paper's method), started from the eigen prediction.
    Time,
    /// The linearised UVLM's flutter point.
    Eigen,
    /// Both, with their difference.
    Both,
}

impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl Method {
    /// `time`, `eigen` or `both`.
    pub fn name(self) -> &'static str {
        match self {
            Method::Time => "time",
            Method::Eigen => "eigen",
            Method::Both => "both",
        }
    }

    /// The method named `time`, `eigen` or `both`.
    pub fn parse(name: &str, what: &str) -> Result<Method, InputError> {
        match name {
            "time" => Ok(Method::Time),
            "eigen" => Ok(Method::Eigen),
            "both" => Ok(Method::Both),
            _ => {
                Err(format!("{what} = \"{name}\": must be \"time\", \"eigen\" or \"both\"").into())
            }
        }
    }
}

/// One damping evaluation of a time-domain search, as `flutter.json`
/// gives it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointRow {
    /// Reduced velocity `V`.
    pub reduced_velocity: f64,
    /// Damping ratio `zeta` of the dominant mode.
    pub damping: f64,
    /// Frequency `w / w_alpha`.
    pub frequency: f64,
    /// The damping ratio from the logarithmic decrement of the peaks.
    pub log_decrement_damping: Option<f64>,
    /// Relative RMS residual of the fit.
    pub residual: f64,
    /// Periods of the mode in the identification window.
    pub cycles: f64,
    /// Time steps run.
    pub steps: usize,
    /// Steps held at the equilibrium before the release.
    pub hold_steps: usize,
}

/// The mode shape at the eigen flutter point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FlutterMode {
    /// `|h / b| / |alpha|`, semichords per radian.
    pub plunge_over_pitch: f64,
    /// Phase of the plunge relative to the pitch, radians.
    pub phase: f64,
    /// The same, degrees.
    pub phase_deg: f64,
}

/// One entry of `flutter.json`'s `results` (and of `refined`, with
/// `elements`): a preset angle and a method.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlutterResultRow {
    /// Preset angle, degrees.
    pub preset_angle_deg: f64,
    /// `time` or `eigen` (absent from `refined`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub method: Option<Method>,
    /// Flutter speed `V_F`.
    pub flutter_speed: f64,
    /// Flutter frequency `w / w_alpha`.
    pub flutter_frequency: f64,
    /// Final bracket on `V_F` (`[V_F, V_F]` for `eigen`).
    pub bracket: [f64; 2],
    /// Damping runs used (0 for `eigen`).
    pub evaluations: usize,
    /// The damping evaluations of the search.
    pub points: Vec<PointRow>,
    /// Element count, in `refined` only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub elements: Option<usize>,
    /// The mode at flutter (`eigen` only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mode: Option<FlutterMode>,
    /// Static pitch at flutter, radians (`eigen` only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub static_pitch: Option<f64>,
    /// `alpha0 + static pitch` at flutter, degrees (`eigen` only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub equilibrium_angle_deg: Option<f64>,
    /// Where the flutter branch of the linear model is damped again above
    /// `flutter_speed`, within the search range (up to
    /// `flutter.speed_max`, or 1.5 `V_F`); `null` if it is not.
    pub restabilisation_speed: Option<f64>,
    /// The leading-edge suction parameter of the static equilibrium at
    /// the flutter speed (`null` without one).
    pub equilibrium_lesp: Option<f64>,
    /// Whether `|equilibrium_lesp| <= aero.lesp_critical`: the attached
    /// flow of the model holds at the equilibrium.
    pub attached_flow_valid: bool,
    /// The error bar from the linear model, when it has one.
    #[serde(flatten)]
    pub error_bar: Option<accuracy::ErrorBarFields>,
    /// A rig's flutter point in m/s and Hz (absent without a rig).
    #[serde(flatten)]
    pub si: Option<crate::jobs::si::FlutterSi>,
}

impl FlutterResultRow {
    /// The row with its SI fields on `rig` (unchanged without one).
    pub fn on_rig(mut self, rig: Option<&crate::rig::Rig>) -> Self {
        self.si = rig.map(|r| {
            crate::jobs::si::FlutterSi::of(
                r,
                self.flutter_speed,
                self.flutter_frequency,
                self.error_bar
                    .as_ref()
                    .and_then(|e| e.extrapolated_flutter_speed),
            )
        });
        self
    }

    /// The row of the eigen flutter point of error bar `b` at preset angle
    /// `a` (degrees), its error judged against `tolerance`.
    pub fn eigen(a: f64, b: &ErrorBar, tolerance: f64) -> Self {
        let f = b.flutter;
        FlutterResultRow {
            preset_angle_deg: a,
            method: Some(Method::Eigen),
            flutter_speed: f.flutter_speed,
            flutter_frequency: f.flutter_frequency,
            bracket: [f.flutter_speed, f.flutter_speed],
            evaluations: 0,
            points: Vec::new(),
            elements: None,
            mode: Some(FlutterMode {
                plunge_over_pitch: f.mode.plunge_over_pitch,
                phase: f.mode.phase,
                phase_deg: f.mode.phase_deg,
            }),
            static_pitch: Some(f.static_pitch),
            equilibrium_angle_deg: Some(a + f.static_pitch.to_degrees()),
            restabilisation_speed: None,
            equilibrium_lesp: None,
            attached_flow_valid: true,
            error_bar: Some(accuracy::error_bar_fields(b, f.flutter_speed, tolerance)),
            si: None,
        }
    }
}

/// Time against eigen at one preset angle (`--method both`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ComparisonRow {
    /// Preset angle, degrees.
    pub preset_angle_deg: f64,
    /// The time-domain flutter speed.
    pub time: f64,
    /// The eigen flutter speed.
    pub eigen: f64,
    /// `time - eigen`.
    pub difference: f64,
    /// `(time - eigen) / eigen`.
    pub relative_difference: f64,
}

impl ComparisonRow {
    /// The row at preset angle `a` (degrees) of the flutter speeds `time`
    /// and `eigen`.
    pub(super) fn of(a: f64, time: f64, eigen: f64) -> Self {
        ComparisonRow {
            preset_angle_deg: a,
            time,
            eigen,
            difference: time - eigen,
            relative_difference: (time - eigen) / eigen,
        }
    }
}

/// The Richardson extrapolation of the time-domain searches at `Nel`,
/// `2 Nel` (, `4 Nel`) elements (`convergence_levels`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConvergenceRow {
    /// Preset angle, degrees.
    pub preset_angle_deg: f64,
    /// The element counts.
    pub elements: Vec<usize>,
    /// The flutter speed at each.
    pub flutter_speed: Vec<f64>,
    /// Extrapolated in the elements.
    pub extrapolated_flutter_speed: f64,
    /// The size of the correction.
    pub error_estimate: f64,
    /// The order used (the observed one clamped to 0.5..4, or 1 where
    /// the increments change sign).
    pub order: f64,
    /// The order the levels show, unclamped (`null` with two levels or
    /// where their increments change sign).
    pub observed_order: Option<f64>,
    /// Whether the extrapolation is an estimate: three levels whose
    /// observed order lies within 0.5..4 (else `order` is a floor or a
    /// guess, and the extrapolation and its `error_estimate` are not to be
    /// trusted).
    pub estimate_reliable: bool,
}

/// What the fields of `flutter.json` mean.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FlutterUnits {
    /// Of `flutter_speed`.
    pub flutter_speed: &'static str,
    /// Of `flutter_frequency`.
    pub flutter_frequency: &'static str,
    /// Of `damping`.
    pub damping: &'static str,
    /// Of `estimated_error`.
    pub estimated_error: &'static str,
}

/// `flutter.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlutterDocument {
    /// One entry per preset angle and method.
    pub results: Vec<FlutterResultRow>,
    /// Time against eigen (`both`).
    pub comparison: Vec<ComparisonRow>,
    /// The searches at the refined element counts.
    pub refined: Vec<FlutterResultRow>,
    /// Their Richardson extrapolations.
    pub convergence: Vec<ConvergenceRow>,
    /// Theodorsen's V-g flutter point (preset angle 0).
    pub theodorsen: Option<crate::jobs::ClassicalPoint>,
    /// `time`, `eigen` or `both`.
    pub method: Method,
    /// Element count `Nel`.
    pub elements: usize,
    /// Time step `dtau`.
    pub time_step: f64,
    /// Tolerance of the search on `V_F`.
    pub tolerance: f64,
    /// Analyses that failed.
    pub failures: Vec<crate::jobs::Failure>,
    /// Wall time, seconds.
    pub wall_time_s: f64,
    /// The case file as resolved.
    pub inputs: config::CaseFile,
    /// What can be said of a section with pitch freeplay (`null` without).
    pub freeplay: Option<crate::jobs::freeplay::FreeplayDocument>,
    /// The far-wake rule of the time-domain searches and its estimated
    /// effect (`null` with `eigen` alone, whose linear model has its own
    /// far wake, `linear.far_wake`).
    pub far_wake: Option<crate::jobs::far_wake::FarWakeRule>,
    /// What the fields mean.
    pub units: FlutterUnits,
}

/// One result: a preset angle and a method.
#[derive(Debug, Clone)]
pub struct FlutterRow {
    /// Preset angle, degrees.
    pub angle: f64,
    /// [`Method::Time`] or [`Method::Eigen`].
    pub method: Method,
    /// Flutter speed `V_F = U / (b w_alpha)`.
    pub speed: f64,
    /// Flutter frequency `w / w_alpha`.
    pub frequency: f64,
    /// Final bracket on `V_F`.
    pub bracket: (f64, f64),
    /// Damping runs used (0 for `eigen`).
    pub evaluations: usize,
    /// The result as in `flutter.json`'s `results`.
    pub result: FlutterResultRow,
    /// The error bar from the linear model, when it has one.
    pub bar: Option<ErrorBar>,
}

/// The row of a time-domain search (no method, elements or error bar yet).
pub(super) fn time_row(r: &FlutterResult) -> FlutterResultRow {
    FlutterResultRow {
        preset_angle_deg: degrees(r.preset_angle),
        method: None,
        flutter_speed: r.flutter_speed,
        flutter_frequency: r.flutter_frequency,
        bracket: [r.bracket.0, r.bracket.1],
        evaluations: r.points.len(),
        points: r
            .points
            .iter()
            .map(|p| PointRow {
                reduced_velocity: p.reduced_velocity,
                damping: p.damping,
                frequency: p.frequency,
                log_decrement_damping: p.log_decrement_damping,
                residual: p.residual,
                cycles: p.cycles,
                steps: p.steps,
                hold_steps: p.hold_steps,
            })
            .collect(),
        elements: None,
        mode: None,
        static_pitch: None,
        equilibrium_angle_deg: None,
        restabilisation_speed: None,
        equilibrium_lesp: None,
        attached_flow_valid: true,
        error_bar: None,
        si: None,
    }
}

/// The row of the time-domain search `r` at preset angle `a` (degrees),
/// with the error bar `bar` of the eigen analysis when there is one (its
/// warning, if the result is not converged, added to `warnings`).
pub(super) fn time_flutter_row(
    a: f64,
    r: &FlutterResult,
    bar: Option<&ErrorBar>,
    tolerance: f64,
    warnings: &mut Vec<String>,
) -> FlutterRow {
    let mut v = FlutterResultRow {
        method: Some(Method::Time),
        ..time_row(r)
    };
    if let Some(b) = bar {
        v.error_bar = Some(accuracy::error_bar_fields(b, r.flutter_speed, tolerance));
        warnings.extend(accuracy::warning(
            b,
            r.flutter_speed,
            tolerance,
            &format!("flutter (time), preset angle {a} deg"),
        ));
    }
    FlutterRow {
        angle: a,
        method: Method::Time,
        speed: r.flutter_speed,
        frequency: r.flutter_frequency,
        bracket: r.bracket,
        evaluations: r.points.len(),
        result: v,
        bar: bar.cloned(),
    }
}

/// The row of the eigen flutter point of error bar `b` at preset angle `a`
/// (degrees), its warning added to `warnings`.
pub(super) fn eigen_flutter_row(
    a: f64,
    b: &ErrorBar,
    tolerance: f64,
    warnings: &mut Vec<String>,
) -> FlutterRow {
    let f = b.flutter;
    warnings.extend(accuracy::warning(
        b,
        f.flutter_speed,
        tolerance,
        &format!("flutter (eigen), preset angle {a} deg"),
    ));
    FlutterRow {
        angle: a,
        method: Method::Eigen,
        speed: f.flutter_speed,
        frequency: f.flutter_frequency,
        bracket: (f.flutter_speed, f.flutter_speed),
        evaluations: 0,
        result: FlutterResultRow::eigen(a, b, tolerance),
        bar: Some(b.clone()),
    }
}
