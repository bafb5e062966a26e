//! Coupled damping and frequency of the free response against the
//! reduced velocity (the paper's Fig. 7): `aeroflutter damping`,
//! `af.damping`.

use super::Hooks;
use crate::analysis::flutter::{DampingPoint, FlutterOptions, damping_at};
use crate::config::{self, InputError, Resolved};
use crate::theory::flutter::vg_flutter;
use rayon::prelude::*;
use serde_json::json;

/// A checked damping sweep, ready to run.
#[derive(Debug, Clone)]
pub struct DampingJob {
    resolved: Resolved,
    options: FlutterOptions,
    speeds: Vec<f64>,
    angles: Vec<f64>,
    /// Warnings for the case (an unconverged flutter speed), found when
    /// the job was checked.
    pub warnings: Vec<String>,
}

/// What a damping sweep found.
#[derive(Debug, Clone)]
pub struct DampingReport {
    /// `(preset angle in degrees, point)` for every run that succeeded, in
    /// the order of the angles, then the speeds.
    pub rows: Vec<(f64, DampingPoint)>,
    /// Runs that failed.
    pub failures: Vec<String>,
    /// The speeds asked for.
    pub speeds: Vec<f64>,
    /// The preset angles (degrees).
    pub angles: Vec<f64>,
    /// Runs read back from the store.
    pub reused: usize,
    /// `damping.json`.
    pub doc: serde_json::Value,
}

impl DampingJob {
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
        let warnings =
            super::accuracy::warnings_for_case(&resolved.file, &resolved.case, &angles, "damping");
        Ok(DampingJob {
            resolved: resolved.clone(),
            options,
            speeds: speeds.to_vec(),
            angles,
            warnings,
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
        let results: Vec<(f64, Result<DampingPoint, String>)> = jobs
            .par_iter()
            .map(|&(a, v)| {
                let (r, was_reused) =
                    hooks.cached("damping", &(&self.resolved.file, a, v, "damping"), || {
                        let mut c = self.resolved.case.clone();
                        c.preset_angle = a.to_radians();
                        damping_at(&c, v, guess, &self.options).map_err(|e| e.to_string())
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
                Err(e) => failures.push(format!("preset {a} deg: {e}")),
            }
        }
        let json_rows: Vec<_> = rows
            .iter()
            .map(|(a, p)| {
                json!({
                    "preset_angle_deg": a, "reduced_velocity": p.reduced_velocity, "damping": p.damping,
                    "frequency": p.frequency, "log_decrement_damping": p.log_decrement_damping,
                    "residual": p.residual, "cycles": p.cycles, "steps": p.steps, "hold_steps": p.hold_steps,
                })
            })
            .collect();
        let doc = json!({
            "results": json_rows,
            "failures": failures,
            "elements": self.resolved.case.aero.elements,
            "wall_time_s": started.elapsed().as_secs_f64(),
            "inputs": self.resolved.file,
            "units": {"damping": "damping ratio zeta of the dominant mode (< 0: growing)", "frequency": "w / w_alpha (undamped natural frequency of the mode)"},
        });
        DampingReport {
            rows,
            failures,
            speeds: self.speeds.clone(),
            angles: self.angles.clone(),
            reused: reused.into_inner(),
            doc,
        }
    }
}
