//! Coupled damping and frequency of the free response against the
//! reduced velocity (the paper's Fig. 7): `aeroflutter damping`,
//! `af.damping`.

use super::Hooks;
use crate::analysis::flutter::{DampingPoint, FIT_RESIDUAL_LIMIT, FlutterOptions, damping_at};
use crate::config::{self, InputError, Resolved};
use crate::linear::stability::{Branches, EigenPoint, track_branches};
use crate::theory::flutter::vg_flutter;
use rayon::prelude::*;
use serde::Serialize;

/// A checked damping sweep, ready to run.
#[derive(Debug, Clone)]
pub struct DampingJob {
    resolved: Resolved,
    options: FlutterOptions,
    speeds: Vec<f64>,
    angles: Vec<f64>,
    /// Warnings for the case (an unconverged flutter speed, freeplay),
    /// found when the job was checked.
    pub warnings: Vec<String>,
    freeplay: Option<super::freeplay::FreeplayDocument>,
    /// `(preset angle in degrees, speed, equilibrium LESP)` of every run.
    equilibria: Vec<(f64, f64, Option<f64>)>,
}

/// One run of `damping.json`'s `results`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DampingRow {
    /// Preset angle `alpha0`, degrees.
    pub preset_angle_deg: f64,
    /// Reduced velocity `V = U / (b w_alpha)`.
    pub reduced_velocity: f64,
    /// Damping ratio `zeta` of the dominant mode (< 0: growing).
    pub damping: f64,
    /// Frequency `w / w_alpha` (undamped natural frequency of the mode).
    pub frequency: f64,
    /// The damping ratio from the logarithmic decrement of the peaks (a
    /// cross-check; `None` when too few peaks).
    pub log_decrement_damping: Option<f64>,
    /// Relative RMS residual of the fit.
    pub residual: f64,
    /// Periods of the mode in the identification window.
    pub cycles: f64,
    /// Time steps run.
    pub steps: usize,
    /// Steps held at the equilibrium before the release.
    pub hold_steps: usize,
    /// The leading-edge suction parameter of the static equilibrium at
    /// this speed and preset angle (`null` without one).
    pub equilibrium_lesp: Option<f64>,
    /// Whether the fit describes the response: its residual at most
    /// [`FIT_RESIDUAL_LIMIT`] (after refits on earlier windows). A
    /// `false` row's damping is not to be trusted: `linear_damping` is
    /// set beside it.
    pub fit_reliable: bool,
    /// The linearised model's damping ratio of the mode nearest in
    /// frequency at this speed (`null` where the model has none, past
    /// divergence).
    pub linear_damping: Option<f64>,
    /// That mode's undamped natural frequency `|s| / w_alpha`.
    pub linear_frequency: Option<f64>,
}

impl DampingRow {
    /// The row of point `p` at preset angle `preset_angle_deg` (degrees).
    pub fn of(preset_angle_deg: f64, p: &DampingPoint) -> Self {
        Self {
            preset_angle_deg,
            reduced_velocity: p.reduced_velocity,
            damping: p.damping,
            frequency: p.frequency,
            log_decrement_damping: p.log_decrement_damping,
            residual: p.residual,
            cycles: p.cycles,
            steps: p.steps,
            hold_steps: p.hold_steps,
            equilibrium_lesp: None,
            fit_reliable: p.residual <= FIT_RESIDUAL_LIMIT,
            linear_damping: None,
            linear_frequency: None,
        }
    }
}

/// What the columns of a damping sweep mean.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DampingUnits {
    /// Of `damping`.
    pub damping: &'static str,
    /// Of `frequency`.
    pub frequency: &'static str,
}

/// `damping.json`: every run, the failures, the case.
#[derive(Debug, Clone, Serialize)]
pub struct DampingDocument {
    /// The runs that succeeded, by preset angle, then speed.
    pub results: Vec<DampingRow>,
    /// The runs that failed.
    pub failures: Vec<super::Failure>,
    /// Element count `Nel`.
    pub elements: usize,
    /// Wall time of the sweep, seconds.
    pub wall_time_s: f64,
    /// The case file as resolved.
    pub inputs: config::CaseFile,
    /// The far-wake rule of the runs and its estimated effect.
    pub far_wake: super::far_wake::FarWakeRule,
    /// What can be said of a section with pitch freeplay (`null`
    /// without).
    pub freeplay: Option<super::freeplay::FreeplayDocument>,
    /// What the columns mean.
    pub units: DampingUnits,
}

/// What a damping sweep found.
#[derive(Debug, Clone)]
pub struct DampingReport {
    /// `(preset angle in degrees, point)` for every run that succeeded, in
    /// the order of the angles, then the speeds.
    pub rows: Vec<(f64, DampingPoint)>,
    /// Runs that failed.
    pub failures: Vec<super::Failure>,
    /// The speeds asked for.
    pub speeds: Vec<f64>,
    /// The preset angles (degrees).
    pub angles: Vec<f64>,
    /// Runs read back from the store.
    pub reused: usize,
    /// `damping.json`.
    pub document: DampingDocument,
}

/// The undamped natural frequency `|s| / w_alpha` of an eigenvalue.
fn natural_frequency(m: &EigenPoint) -> f64 {
    m.eigenvalue.0.hypot(m.eigenvalue.1)
}

/// Of the linearised branches `linear` (`(preset angle, speeds' points)`),
/// the eigenvalue at `p`'s speed and preset angle `angle` whose natural
/// frequency is nearest `p`'s.
fn nearest_mode<'a>(
    linear: &'a [(f64, Vec<Branches>)],
    angle: f64,
    p: &DampingPoint,
) -> Option<&'a EigenPoint> {
    let (_, points) = linear.iter().find(|(a, _)| *a == angle)?;
    points
        .iter()
        .flatten()
        .filter(|m| m.reduced_velocity == p.reduced_velocity && m.damping.is_finite())
        .min_by(|x, y| {
            let d = |m: &EigenPoint| (natural_frequency(m) - p.frequency).abs();
            d(x).total_cmp(&d(y))
        })
}

impl DampingJob {
    /// The linearised model's two branches at every speed, by preset angle
    /// (an angle whose tracking fails, past divergence, has none).
    fn linear_branches(&self) -> Vec<(f64, Vec<Branches>)> {
        let Ok((options, _)) = config::linear_options(&self.resolved.file) else {
            return Vec::new();
        };
        let mut speeds = self.speeds.clone();
        speeds.sort_by(f64::total_cmp);
        speeds.dedup();
        self.angles
            .par_iter()
            .filter_map(|&a| {
                let mut c = self.resolved.case.clone();
                c.preset_angle = a.to_radians();
                track_branches(&c, &speeds, &options).ok().map(|b| (a, b))
            })
            .collect()
    }

    /// Checks the speeds and preset angles (`None`: the case's) against
    /// the case; `what` names the two inputs in errors.
    pub fn new(
        resolved: &Resolved,
        speeds: &[f64],
        preset_angles: Option<&[f64]>,
        what: (&str, &str),
    ) -> Result<Self, InputError> {
        let options = config::flutter_options(&resolved.file)?;
        super::check_speeds(speeds, 1, what.0)?;
        let angles = super::angles_or_case(preset_angles, &resolved.file);
        super::check_angles(&resolved.case, &angles, what.1)?;
        // No warning about the eigen flutter speed's error bar: not this
        // command's answer (`flutter --method eigen` gives it).
        let mut warnings = Vec::new();
        let freeplay = config::linear_options(&resolved.file)
            .ok()
            .and_then(|(o, _)| super::freeplay::freeplay_document(&resolved.case, &o, "damping"))
            .map(|(d, w)| {
                warnings.push(w);
                d
            });
        // The attached-flow envelope at the equilibria, warned once.
        let critical = resolved.file.aero.lesp_critical;
        let equilibria: Vec<(f64, f64, Option<f64>)> = angles
            .iter()
            .flat_map(|&a| speeds.iter().map(move |&v| (a, v)))
            .map(|(a, v)| {
                let mut c = resolved.case.clone();
                c.preset_angle = a.to_radians();
                (a, v, super::envelope::equilibrium_lesp(&c, v))
            })
            .collect();
        if let Some((a, v, l)) = equilibria
            .iter()
            .filter_map(|&(a, v, l)| l.map(|l| (a, v, l)))
            .max_by(|x, y| x.2.abs().total_cmp(&y.2.abs()))
        {
            warnings.extend(super::envelope::warning(
                "damping",
                l,
                critical,
                &format!("at the static equilibrium at V = {v} and preset angle {a} deg"),
            ));
        }
        Ok(DampingJob {
            resolved: resolved.clone(),
            options,
            speeds: speeds.to_vec(),
            angles,
            warnings,
            freeplay,
            equilibria,
        })
    }

    /// The number of runs.
    pub fn runs(&self) -> usize {
        self.speeds.len() * self.angles.len()
    }

    /// Runs every (preset angle, speed) case in parallel.
    pub fn run(&self, hooks: Hooks<'_>) -> DampingReport {
        let started = std::time::Instant::now();
        hooks.progress.set_total(self.runs() as u64);
        let guess = vg_flutter(&self.resolved.case.section)
            .map(|f| f.frequency)
            .unwrap_or(0.8);
        let jobs: Vec<(f64, f64)> = self
            .angles
            .iter()
            .flat_map(|&a| self.speeds.iter().map(move |&v| (a, v)))
            .collect();
        let reused = std::sync::atomic::AtomicUsize::new(0);
        let results: Vec<(f64, Result<DampingPoint, super::Failure>)> = jobs
            .par_iter()
            .map(|&(a, v)| {
                let (r, was_reused) =
                    hooks.cached("damping", &(&self.resolved.file, a, v, "damping"), || {
                        let mut c = self.resolved.case.clone();
                        c.preset_angle = a.to_radians();
                        damping_at(&c, v, guess, &self.options).map_err(|e| super::Failure::of(&e))
                    });
                if was_reused {
                    reused.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                }
                hooks.progress.advance(1);
                (a, r)
            })
            .collect();
        let mut rows = Vec::new();
        let mut failures = Vec::new();
        for (a, r) in results {
            match r {
                Ok(p) => rows.push((a, p)),
                Err(e) => failures.push(e.within(format_args!("preset {a} deg"))),
            }
        }
        let linear = self.linear_branches();
        let results: Vec<DampingRow> = rows
            .iter()
            .map(|(a, p)| {
                let mode = nearest_mode(&linear, *a, p);
                DampingRow {
                    equilibrium_lesp: self
                        .equilibria
                        .iter()
                        .find(|e| e.0 == *a && e.1 == p.reduced_velocity)
                        .and_then(|e| e.2),
                    linear_damping: mode.map(|m| m.damping),
                    linear_frequency: mode.map(natural_frequency),
                    ..DampingRow::of(*a, p)
                }
            })
            .collect();
        let document = DampingDocument {
            results,
            failures: failures.clone(),
            elements: self.resolved.case.aero.elements,
            wall_time_s: started.elapsed().as_secs_f64(),
            inputs: self.resolved.file.clone(),
            far_wake: super::far_wake::FarWakeRule::of(&self.resolved.case),
            freeplay: self.freeplay.clone(),
            units: DampingUnits {
                damping: "damping ratio zeta of the dominant mode (< 0: growing)",
                frequency: "w / w_alpha (undamped natural frequency of the mode)",
            },
        };
        DampingReport {
            rows,
            failures,
            speeds: self.speeds.clone(),
            angles: self.angles.clone(),
            reused: reused.into_inner(),
            document,
        }
    }
}
