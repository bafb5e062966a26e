//! The flutter speed against the preset angle (the paper's Fig. 5), by the
//! time-domain search, the linear model's eigenvalues or both, each with
//! its error bar: `aeroflutter flutter`, `af.flutter`.

use super::{ClassicalPoint, Hooks, accuracy, degrees};
use crate::Case;
use crate::analysis::flutter::{FlutterOptions, FlutterResult, flutter_search, richardson};
use crate::config::{self, InputError, Resolved};
use crate::linear::{ErrorBar, LinearOptions};
use crate::theory::flutter::{FlutterPoint, vg_flutter};
use rayon::prelude::*;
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

/// What to compute.
#[derive(Debug, Clone, PartialEq)]
pub struct FlutterRequest {
    /// Preset angles in degrees (`None`: the case's).
    pub preset_angles: Option<Vec<f64>>,
    /// The method.
    pub method: Method,
    /// Repeat each time-domain search at 2x (and 4x) the elements: 2 or 3
    /// levels, or `None`.
    pub convergence_levels: Option<usize>,
}

impl Default for FlutterRequest {
    fn default() -> Self {
        FlutterRequest {
            preset_angles: None,
            method: Method::Time,
            convergence_levels: None,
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
    pub si: Option<super::si::FlutterSi>,
}

impl FlutterResultRow {
    /// The row with its SI fields on `rig` (unchanged without one).
    pub fn on_rig(mut self, rig: Option<&crate::rig::Rig>) -> Self {
        self.si = rig.map(|r| {
            super::si::FlutterSi::of(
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
    fn of(a: f64, time: f64, eigen: f64) -> Self {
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
    pub theodorsen: Option<super::ClassicalPoint>,
    /// `time`, `eigen` or `both`.
    pub method: Method,
    /// Element count `Nel`.
    pub elements: usize,
    /// Time step `dtau`.
    pub time_step: f64,
    /// Tolerance of the search on `V_F`.
    pub tolerance: f64,
    /// Analyses that failed.
    pub failures: Vec<super::Failure>,
    /// Wall time, seconds.
    pub wall_time_s: f64,
    /// The case file as resolved.
    pub inputs: config::CaseFile,
    /// What can be said of a section with pitch freeplay (`null` without).
    pub freeplay: Option<super::freeplay::FreeplayDocument>,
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

/// A checked flutter job, ready to run.
#[derive(Debug, Clone)]
pub struct FlutterJob {
    resolved: Resolved,
    request: FlutterRequest,
    angles: Vec<f64>,
    levels: Vec<usize>,
    options: FlutterOptions,
    linear: LinearOptions,
    error_tolerance: f64,
    jobs: Vec<(f64, usize, Case)>,
}

/// What a flutter job found.
#[derive(Debug, Clone)]
pub struct FlutterReport {
    /// One row per preset angle and method.
    pub rows: Vec<FlutterRow>,
    /// Time against eigen, per angle (`both`).
    pub comparison: Vec<ComparisonRow>,
    /// The Richardson extrapolations of `convergence_levels`.
    pub convergence: Vec<ConvergenceRow>,
    /// Theodorsen's V-g flutter point at preset angle 0.
    pub classical: Option<FlutterPoint>,
    /// Analyses that failed (the others are reported).
    pub failures: Vec<super::Failure>,
    /// Warnings for unconverged results.
    pub warnings: Vec<String>,
    /// Time-domain searches run or reused.
    pub searches: usize,
    /// Searches read back from the store.
    pub reused: usize,
    /// `flutter.json`.
    pub document: FlutterDocument,
}

/// The row of a time-domain search (no method, elements or error bar yet).
fn time_row(r: &FlutterResult) -> FlutterResultRow {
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

impl FlutterJob {
    /// Checks the request against the case (every angle and refinement
    /// level); `what` names where the angles came from in errors.
    pub fn new(
        resolved: &Resolved,
        request: &FlutterRequest,
        what: &str,
    ) -> Result<Self, InputError> {
        let options = config::flutter_options(&resolved.file)?;
        let (linear, error_tolerance) = config::linear_options(&resolved.file)?;
        let angles = super::angles_or_case(request.preset_angles.as_deref(), &resolved.file);
        super::check_angles(&resolved.case, &angles, what)?;
        let levels: Vec<usize> = match request.convergence_levels {
            None => vec![0],
            Some(n @ 2..=3) => (0..n).collect(),
            Some(n) => {
                return Err(format!("convergence levels {n}: must be 2 or 3").into());
            }
        };
        let base = &resolved.case;
        let mut jobs = Vec::new();
        if request.method != Method::Eigen {
            for &a in &angles {
                for &l in &levels {
                    // With freeplay, the section without the dead zone (said
                    // in the warning).
                    let mut c = crate::linear::freeplay::without_freeplay(base);
                    c.preset_angle = a.to_radians();
                    c.aero.elements = base.aero.elements << l;
                    c.validate().map_err(|e| {
                        InputError(
                            e.0.iter()
                                .map(|p| format!("{what}/convergence: {p}"))
                                .collect(),
                        )
                    })?;
                    jobs.push((a, l, c));
                }
            }
        }
        Ok(FlutterJob {
            resolved: resolved.clone(),
            request: request.clone(),
            angles,
            levels,
            options,
            linear,
            error_tolerance,
            jobs,
        })
    }

    /// The damping runs expected (about seven per search).
    /// With `method = "eigen"`, the eigen analyses (one per preset angle,
    /// each with its error bar's levels).
    pub fn expected_runs(&self) -> u64 {
        if self.request.method == Method::Eigen {
            self.angles.len() as u64
        } else {
            (self.jobs.len() * 7) as u64
        }
    }

    /// What [`FlutterJob::expected_runs`] counts, for a progress bar:
    /// `"damping runs"`, or `"eigen analyses"` with `method = "eigen"`.
    pub fn progress_unit(&self) -> &'static str {
        if self.request.method == Method::Eigen {
            "eigen analyses"
        } else {
            "damping runs"
        }
    }

    /// `flutter.json` of the rows, comparisons, extrapolations and every
    /// search's result (`results`: by angle and refinement level).
    #[allow(clippy::too_many_arguments)]
    fn document(
        &self,
        rows: &[FlutterRow],
        comparison: &[ComparisonRow],
        convergence: &[ConvergenceRow],
        results: &[(f64, usize, Result<FlutterResult, super::Failure>)],
        classical: Option<FlutterPoint>,
        failures: &[super::Failure],
        wall_time_s: f64,
    ) -> FlutterDocument {
        let base = &self.resolved.case;
        let rig = config::rig_of(&self.resolved.file);
        FlutterDocument {
            results: rows
                .iter()
                .map(|r| r.result.clone().on_rig(rig.as_ref()))
                .collect(),
            comparison: comparison.to_vec(),
            refined: results
                .iter()
                .filter(|(_, l, _)| *l > 0)
                .filter_map(|(_, l, r)| {
                    r.as_ref().ok().map(|r| FlutterResultRow {
                        elements: Some(base.aero.elements << l),
                        ..time_row(r)
                    })
                })
                .collect(),
            convergence: convergence.to_vec(),
            theodorsen: ClassicalPoint::of(classical),
            method: self.request.method,
            elements: base.aero.elements,
            time_step: base.aero.time_step,
            tolerance: self.options.tolerance,
            failures: failures.to_vec(),
            wall_time_s,
            inputs: self.resolved.file.clone(),
            freeplay: None,
            units: FlutterUnits {
                flutter_speed: "U / (b w_alpha)",
                flutter_frequency: "w / w_alpha",
                damping: "damping ratio zeta",
                estimated_error: "relative",
            },
        }
    }

    /// The eigen flutter point and its error bar at each angle: reported
    /// with `eigen`, and the error bar and the search's starting bracket of
    /// `time`.
    fn eigen_bars(&self) -> Vec<(f64, Result<ErrorBar, super::Failure>)> {
        let base = &self.resolved.case;
        let tolerance = self.error_tolerance;
        self.angles
            .par_iter()
            .map(|&a| {
                let mut c = crate::linear::freeplay::without_freeplay(base);
                c.preset_angle = a.to_radians();
                (
                    a,
                    accuracy::error_bar(&c, &self.linear, tolerance, 3, None)
                        .map_err(|e| super::Failure::of(&e)),
                )
            })
            .collect()
    }

    /// The leading-edge suction parameter of the static equilibrium at
    /// each row's flutter speed, and the envelope's warning (once per
    /// angle).
    fn mark_envelope(&self, a: f64, rows: &mut [FlutterRow], warnings: &mut Vec<String>) {
        let critical = self.resolved.file.aero.lesp_critical;
        let mut c = crate::linear::freeplay::without_freeplay(&self.resolved.case);
        c.preset_angle = a.to_radians();
        let mut worst: Option<(f64, f64)> = None;
        for row in rows {
            let lesp = super::envelope::equilibrium_lesp(&c, row.speed);
            row.result.equilibrium_lesp = lesp;
            row.result.attached_flow_valid = lesp.is_none_or(|l| l.abs() <= critical);
            if let Some(l) = lesp
                && worst.is_none_or(|(w, _)| l.abs() > w.abs())
            {
                worst = Some((l, row.speed));
            }
        }
        if let Some((l, v)) = worst {
            warnings.extend(super::envelope::warning(
                &format!("flutter, preset angle {a} deg"),
                l,
                critical,
                &format!("at the static equilibrium at V_F = {v:.4}"),
            ));
        }
    }

    /// At each angle with an eigen flutter point, where its branch is
    /// damped again within the search range (`None`: it is not, or the
    /// branches could not be followed that far).
    fn restabilisations(
        &self,
        eigen: &[(f64, Result<ErrorBar, super::Failure>)],
    ) -> Vec<(f64, Option<crate::linear::EigenFlutter>)> {
        let base = &self.resolved.case;
        eigen
            .par_iter()
            .map(|(a, r)| {
                let found = r.as_ref().ok().and_then(|bar| {
                    let f = &bar.flutter;
                    let upto = self
                        .options
                        .bracket
                        .map_or(1.5 * f.flutter_speed, |(_, hi)| hi);
                    let mut c = crate::linear::freeplay::without_freeplay(base);
                    c.preset_angle = a.to_radians();
                    crate::linear::restabilisation_above(&c, &self.linear, f, upto)
                        .ok()
                        .flatten()
                });
                (*a, found)
            })
            .collect()
    }

    /// Every time-domain search (by angle and refinement level), each
    /// started from the eigen prediction `eigen_at` gives, from the store
    /// when it has it (counted in `reused`).
    fn searches<'a>(
        &self,
        hooks: &Hooks<'_>,
        eigen_at: &(dyn Fn(f64) -> Option<&'a ErrorBar> + Sync),
        reused: &std::sync::atomic::AtomicUsize,
    ) -> Vec<(f64, usize, Result<FlutterResult, super::Failure>)> {
        self.jobs
            .par_iter()
            .map(|(a, l, c)| {
                let (r, was_reused) =
                    hooks.cached("flutter", &(&self.resolved.file, a, l, "flutter"), || {
                        let mut options = self.options;
                        if let Some(e) = eigen_at(*a) {
                            options.prediction =
                                Some((e.flutter.flutter_speed, e.flutter.flutter_frequency));
                        }
                        flutter_search(c, &options, &|p| {
                            hooks.progress.advance(1);
                            hooks.progress.message(&format!(
                                "preset {a} deg, V = {:.4}: zeta = {:+.5}",
                                p.reduced_velocity, p.damping
                            ));
                        })
                        .map_err(|e| super::Failure::of(&e))
                    });
                if was_reused {
                    reused.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    if let Ok(r) = &r {
                        hooks.progress.advance(r.points.len() as u64);
                    }
                }
                (*a, *l, r)
            })
            .collect()
    }

    /// Runs the searches (parallel across preset angles and levels).
    pub fn run(&self, hooks: Hooks<'_>) -> FlutterReport {
        let started = std::time::Instant::now();
        let base = &self.resolved.case;
        let (use_time, use_eigen) = (
            self.request.method != Method::Eigen,
            self.request.method != Method::Time,
        );
        let tolerance = self.error_tolerance;
        hooks.progress.set_total(self.expected_runs());
        let eigen = self.eigen_bars();
        if !use_time {
            hooks.progress.advance(eigen.len() as u64);
        }
        let eigen_at = |a: f64| -> Option<&ErrorBar> {
            eigen
                .iter()
                .find(|(x, _)| *x == a)
                .and_then(|(_, r)| r.as_ref().ok())
        };
        let reused = std::sync::atomic::AtomicUsize::new(0);
        let results = self.searches(&hooks, &eigen_at, &reused);
        let classical = vg_flutter(&base.section);
        let mut failures = Vec::new();
        let mut base_results: Vec<&FlutterResult> = Vec::new();
        let mut convergence = Vec::new();
        for &a in &self.angles {
            let found: Vec<(usize, &FlutterResult)> = results
                .iter()
                .filter(|(ra, _, _)| *ra == a)
                .filter_map(|(_, l, r)| r.as_ref().ok().map(|r| (*l, r)))
                .collect();
            for (ra, l, r) in &results {
                if *ra == a
                    && let Err(e) = r
                {
                    failures.push(e.within(format_args!(
                        "preset {a} deg, {} elements",
                        base.aero.elements << l
                    )));
                }
            }
            if let Some((_, r)) = found.iter().find(|(l, _)| *l == 0) {
                base_results.push(r);
            }
            if self.request.convergence_levels.is_some() && found.len() == self.levels.len() {
                let speeds: Vec<f64> = found.iter().map(|(_, r)| r.flutter_speed).collect();
                let observed = crate::numerics::observed_order(&speeds);
                if let Some((extrapolated, error, order)) = richardson(&speeds) {
                    convergence.push(ConvergenceRow {
                        preset_angle_deg: a,
                        elements: self
                            .levels
                            .iter()
                            .map(|l| base.aero.elements << l)
                            .collect(),
                        flutter_speed: speeds,
                        extrapolated_flutter_speed: extrapolated,
                        error_estimate: error,
                        order,
                        observed_order: observed,
                        estimate_reliable: observed.is_some_and(|p| (0.5..=4.0).contains(&p)),
                    });
                }
            }
        }
        let mut rows: Vec<FlutterRow> = Vec::new();
        let mut comparison = Vec::new();
        let mut warnings: Vec<String> = convergence
            .iter()
            .filter(|c| !c.estimate_reliable && c.flutter_speed.len() >= 3)
            .map(|c| {
                let seen = c.observed_order.map_or("increments that change sign".into(), |p| {
                    format!("an observed order of {p:.2}")
                });
                format!(
                    "warning: flutter --convergence, preset angle {} deg: the levels ({}) show {seen}, \
                     outside 0.5 to 4, so the extrapolation {:.5} (at an assumed order {:.2}) is no \
                     reliable estimate; refine further (--set aero.elements={}) or read the eigen \
                     error bar (flutter --method eigen)",
                    c.preset_angle_deg,
                    c.flutter_speed
                        .iter()
                        .map(|v| format!("{v:.5}"))
                        .collect::<Vec<_>>()
                        .join(", "),
                    c.extrapolated_flutter_speed,
                    c.order,
                    c.elements.last().copied().unwrap_or(0) * 2,
                )
            })
            .collect();
        let restabilised = self.restabilisations(&eigen);
        let freeplay = super::freeplay::freeplay_document(base, &self.linear, "flutter");
        if let Some((_, w)) = &freeplay {
            warnings.push(w.clone());
        }
        for &a in &self.angles {
            let e = eigen_at(a).cloned();
            let first = rows.len();
            let time = base_results
                .iter()
                .find(|r| degrees(r.preset_angle) == a)
                .copied();
            if use_time && let Some(r) = time {
                rows.push(time_flutter_row(a, r, e.as_ref(), tolerance, &mut warnings));
            }
            if use_eigen && let Some(b) = &e {
                rows.push(eigen_flutter_row(a, b, tolerance, &mut warnings));
            }
            if use_time
                && use_eigen
                && let (Some(r), Some(b)) = (time, &e)
            {
                comparison.push(ComparisonRow::of(
                    a,
                    r.flutter_speed,
                    b.flutter.flutter_speed,
                ));
            }
            self.mark_envelope(a, &mut rows[first..], &mut warnings);
            if let Some((_, Some(r))) = restabilised.iter().find(|(x, _)| *x == a) {
                mark_restabilisation(a, r, &mut rows[first..], &mut warnings);
            }
            if use_eigen && let Some((_, Err(msg))) = eigen.iter().find(|(x, _)| *x == a) {
                failures.push(msg.within(format_args!("preset {a} deg, eigen")));
            }
        }
        let mut document = self.document(
            &rows,
            &comparison,
            &convergence,
            &results,
            classical,
            &failures,
            started.elapsed().as_secs_f64(),
        );
        document.freeplay = freeplay.map(|f| f.0);
        FlutterReport {
            rows,
            comparison,
            convergence,
            classical,
            failures,
            warnings,
            searches: results.len(),
            reused: reused.into_inner(),
            document,
        }
    }
}

/// Marks `rows` (of preset angle `a`, degrees) with the restabilisation
/// `r` of their flutter branch, and warns.
fn mark_restabilisation(
    a: f64,
    r: &crate::linear::EigenFlutter,
    rows: &mut [FlutterRow],
    warnings: &mut Vec<String>,
) {
    for row in rows {
        row.result.restabilisation_speed = Some(r.flutter_speed);
    }
    warnings.push(format!(
        "warning: flutter, preset angle {a} deg: the section restabilises within the search \
         range: the linear model's branch {} is damped again above V = {:.4}, so it is unstable \
         only between V_F and that speed (then stable until the next onset, if any); \
         `aeroflutter stability --preset-angles {a}` lists every crossing in unstable_intervals",
        r.branch, r.flutter_speed
    ));
}

/// The row of the time-domain search `r` at preset angle `a` (degrees),
/// with the error bar `bar` of the eigen analysis when there is one (its
/// warning, if the result is not converged, added to `warnings`).
fn time_flutter_row(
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
fn eigen_flutter_row(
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
