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

mod rows;
pub use rows::{
    ComparisonRow, ConvergenceRow, FlutterDocument, FlutterMode, FlutterResultRow, FlutterRow,
    FlutterUnits, Method, PointRow,
};
use rows::{eigen_flutter_row, time_flutter_row, time_row};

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
        super::check_flap_linearisation(&resolved.case, &angles)?;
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
            far_wake: (self.request.method != Method::Eigen)
                .then(|| super::far_wake::FarWakeRule::of(base)),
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
