//! Energy harvesting from flutter (`aeroflutter harvest`, `af.harvest`):
//! the cut-in (flutter) speed of the section with its harvester against
//! the load, from the linear model, and the mean power of the settled
//! limit cycles over a grid of speeds and loads, run in parallel.

mod measures;

pub use measures::{HARVEST_UNITS, HarvestMeasures};

use super::Hooks;
use crate::Case;
use crate::analysis::lco::{LimitCycle, SettleOptions};
use crate::config::{self, CaseFile, InputError, Resolved};
use crate::harvester::HarvesterDof;
use crate::linear::{LinearOptions, eigen_flutter};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// The harvest over the measured cycles of `cycle`, a limit cycle of
/// `case` (`None` without a harvester).
pub fn window_measures(
    file: &CaseFile,
    case: &Case,
    cycle: &LimitCycle,
) -> Option<HarvestMeasures> {
    let voltage: Vec<f64> = cycle.window.iter().map(|o| o.voltage).collect();
    let power: Vec<f64> = cycle.window.iter().map(|o| o.power).collect();
    HarvestMeasures::of(file, &case.harvester, &voltage, &power)
}

/// The default loads `beta` of the power map: from 0.03 to 10, about
/// three a decade.
pub const DEFAULT_LOADS: [f64; 7] = [0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0];

/// The default speeds of the power map, as multiples of the cut-in speed
/// at the case's own load.
pub const DEFAULT_SPEED_FACTORS: [f64; 5] = [1.05, 1.1, 1.2, 1.35, 1.5];

/// The cut-in speed at one load.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CutInPoint {
    /// `beta`.
    pub load: f64,
    /// The flutter speed of the section with its harvester (`null`: none
    /// found).
    pub cut_in_speed: Option<f64>,
    /// Its frequency over `w_alpha`.
    pub flutter_frequency: Option<f64>,
    /// Why there is none.
    pub error: Option<String>,
}

/// One settled limit cycle of the power map.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PowerPoint {
    /// Reduced velocity.
    pub reduced_velocity: f64,
    /// `beta`.
    pub load: f64,
    /// Mean power over the measured cycles (0 when the response decays to
    /// rest: below cut-in nothing is harvested once settled).
    pub mean_power: f64,
    /// Mean power in watts (with the physical keys).
    pub mean_power_w: Option<f64>,
    /// Voltage amplitude.
    pub voltage_amplitude: f64,
    /// Pitch amplitude, radians.
    pub pitch_amplitude: f64,
    /// Plunge amplitude, semichords.
    pub plunge_amplitude_over_b: f64,
    /// Frequency over `w_alpha` (0 at rest).
    pub frequency: f64,
    /// Whether the cycle settled to `lco.tolerance`.
    pub settled: bool,
    /// Whether the response decayed to rest (below cut-in).
    pub at_rest: bool,
    /// The cycle's estimated relative amplitude error (settling).
    pub amplitude_error: f64,
    /// Estimated discretisation error of the pitch amplitude, radians
    /// (`null`: none; `lco.error_bar`).
    #[serde(default)]
    pub amplitude_error_discretisation: Option<f64>,
    /// Estimated discretisation error of the frequency, `w / w_alpha`.
    #[serde(default)]
    pub frequency_error_discretisation: Option<f64>,
    /// Whether both estimates are reliable.
    #[serde(default)]
    pub error_estimate_reliable: bool,
    /// The pitch amplitude's settling and discretisation errors added,
    /// radians.
    #[serde(default)]
    pub amplitude_uncertainty: Option<f64>,
    /// Whether `|LESP|` stayed below `aero.lesp_critical`.
    pub attached_flow_valid: bool,
    /// Why the point failed (it diverged, say), if it did.
    pub error: Option<String>,
}

/// The best load of one speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Optimum {
    /// Reduced velocity.
    pub reduced_velocity: f64,
    /// The load of the largest mean power among those run.
    pub load: f64,
    /// That power.
    pub mean_power: f64,
}

/// `harvest.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HarvestDocument {
    /// `harvester.dof`.
    pub dof: String,
    /// `harvester.coupling`.
    pub coupling: f64,
    /// The flutter speed without the harvester (coupling 0).
    pub uncoupled_flutter_speed: Option<f64>,
    /// The cut-in speed at each load.
    pub cut_in: Vec<CutInPoint>,
    /// The power map, speed by speed then load by load.
    pub power: Vec<PowerPoint>,
    /// The load of the largest power at each speed.
    pub optimum: Vec<Optimum>,
    /// Warnings (unsettled cycles, separated flow, failed points).
    pub warnings: Vec<String>,
    /// The units of the powers and voltages.
    pub units: String,
    /// The far-wake rule of the map's cycles and its estimated effect.
    pub far_wake: super::far_wake::FarWakeRule,
    /// Wall time, seconds.
    pub wall_time_s: f64,
}

/// A checked harvest job.
#[derive(Debug, Clone)]
pub struct HarvestJob {
    resolved: Resolved,
    settle: SettleOptions,
    error_bar: super::cycle_error::ErrorBarMode,
    linear: LinearOptions,
    /// Speeds of the power map (`None`: [`DEFAULT_SPEED_FACTORS`] times
    /// the cut-in speed at the case's load).
    pub speeds: Option<Vec<f64>>,
    /// Loads `beta`.
    pub loads: Vec<f64>,
    /// Travel at the static equilibrium before each release, semichords.
    pub hold_semichords: f64,
}

impl HarvestJob {
    /// Checks the inputs: the case must have a harvester; `loads` (`None`:
    /// [`DEFAULT_LOADS`]) must be finite and >= 0; `speeds` positive;
    /// `hold_semichords` (the travel at the static equilibrium before each
    /// release) >= 0.
    pub fn new(
        resolved: &Resolved,
        speeds: Option<Vec<f64>>,
        loads: Option<Vec<f64>>,
        hold_semichords: f64,
    ) -> Result<Self, InputError> {
        if resolved.case.harvester.dof == HarvesterDof::None {
            return Err(InputError::from(
                "harvester.dof = \"none\": harvest needs a harvester; set harvester.dof = \
                 \"plunge\" or \"pitch\" and harvester.coupling > 0"
                    .to_string(),
            ));
        }
        let loads = loads.unwrap_or_else(|| DEFAULT_LOADS.to_vec());
        if loads.is_empty() || loads.iter().any(|b| !(b.is_finite() && *b >= 0.0)) {
            return Err(InputError::from(format!(
                "--loads {loads:?}: must be one or more finite loads beta >= 0"
            )));
        }
        if let Some(s) = &speeds {
            super::check_speeds(s, 1, "--speeds")?;
        }
        if !(hold_semichords.is_finite() && hold_semichords >= 0.0) {
            return Err(InputError::from(format!(
                "--hold-semichords {hold_semichords}: must be >= 0"
            )));
        }
        let (linear, _) = config::linear_options(&resolved.file)?;
        let settle = config::settle_options(&resolved.file)?;
        let error_bar = super::cycle_error::ErrorBarMode::of(&resolved.file)?;
        let mut case = resolved.case.clone();
        case.aero.wake_length = super::long_run_wake_length(None, &case, 60.0, "aero.wake_length")?;
        let mut resolved = resolved.clone();
        resolved.case = case;
        Ok(HarvestJob {
            resolved,
            settle,
            error_bar,
            linear,
            speeds,
            loads,
            hold_semichords,
        })
    }

    /// The case at `load`.
    fn at_load(&self, load: f64) -> Case {
        let mut c = self.resolved.case.clone();
        c.harvester.load = load;
        c
    }

    /// The cut-in speed at `load`.
    fn cut_in(&self, load: f64) -> CutInPoint {
        match eigen_flutter(&self.at_load(load), &self.linear) {
            Ok(f) => CutInPoint {
                load,
                cut_in_speed: Some(f.flutter_speed),
                flutter_frequency: Some(f.flutter_frequency),
                error: None,
            },
            Err(e) => CutInPoint {
                load,
                cut_in_speed: None,
                flutter_frequency: None,
                error: Some(e.to_string()),
            },
        }
    }

    /// One point of the power map.
    fn power_point(&self, speed: f64, load: f64) -> PowerPoint {
        let mut case = self.at_load(load);
        case.reduced_velocity = speed;
        // The error bar's companions (at this speed and load) beside it.
        let (file, _, _) = self.describe(speed, load);
        let (run, companions) = rayon::join(
            || crate::sweep::limit_cycle(&case, &self.settle, self.hold_semichords),
            || {
                super::cycle_error::companions(
                    &file,
                    &case,
                    (&self.settle, self.hold_semichords),
                    self.error_bar,
                    false,
                )
            },
        );
        let cycle = match run {
            Ok((cycle, _)) => cycle,
            Err(e) => return PowerPoint::failed(speed, load, e.to_string()),
        };
        let errors = super::cycle_error::CycleErrorFields::of(
            super::cycle_error::error_bar(&case, &cycle, companions),
            cycle.measures[1].amplitude,
            cycle.amplitude_error,
            case.aero.elements,
            self.settle.tolerance,
        );
        // A response that decays to rest harvests nothing once settled.
        let m = window_measures(&self.resolved.file, &case, &cycle).filter(|_| !cycle.at_rest);
        let b = case.semichord();
        let amplitude = |k: usize| cycle.measures[k].amplitude;
        PowerPoint {
            reduced_velocity: speed,
            load,
            mean_power: m.as_ref().map_or(0.0, |m| m.mean_power),
            mean_power_w: m.as_ref().and_then(|m| m.mean_power_w),
            voltage_amplitude: m.as_ref().map_or(0.0, |m| m.voltage_amplitude),
            pitch_amplitude: amplitude(1),
            plunge_amplitude_over_b: amplitude(0) / b,
            frequency: cycle.frequency / case.pitch_frequency(),
            settled: cycle.settled,
            at_rest: cycle.at_rest,
            amplitude_error: cycle.amplitude_error,
            amplitude_error_discretisation: errors.amplitude_error_discretisation,
            frequency_error_discretisation: errors.frequency_error_discretisation,
            error_estimate_reliable: errors.error_estimate_reliable,
            amplitude_uncertainty: errors.amplitude_uncertainty,
            attached_flow_valid: !super::envelope::separated(
                cycle.lesp_max(),
                self.resolved.file.aero.lesp_critical,
            ),
            error: None,
        }
    }

    /// Runs the cut-in speeds, then the power map, in parallel.
    pub fn run(&self, hooks: Hooks<'_>) -> HarvestDocument {
        let started = std::time::Instant::now();
        let mut uncoupled = self.resolved.case.clone();
        uncoupled.harvester.coupling = 0.0;
        let uncoupled_flutter_speed = eigen_flutter(&uncoupled, &self.linear)
            .ok()
            .map(|f| f.flutter_speed);
        hooks
            .progress
            .message("cut-in speeds from the linear model");
        let cut_in: Vec<CutInPoint> = self.loads.par_iter().map(|&b| self.cut_in(b)).collect();
        let speeds = self.speeds.clone().unwrap_or_else(|| {
            // The case's own load's cut-in speed, from those just computed
            // when it is among the loads.
            let load = self.resolved.case.harvester.load;
            let own = cut_in
                .iter()
                .find(|c| c.load == load)
                .map_or_else(|| self.cut_in(load).cut_in_speed, |c| c.cut_in_speed);
            let base = own.or(uncoupled_flutter_speed).unwrap_or(2.0);
            DEFAULT_SPEED_FACTORS.iter().map(|f| f * base).collect()
        });
        let grid: Vec<(f64, f64)> = speeds
            .iter()
            .flat_map(|&v| self.loads.iter().map(move |&b| (v, b)))
            .collect();
        hooks.progress.set_total(grid.len() as u64);
        hooks.progress.message(&format!(
            "{} limit cycles ({} speeds x {} loads)",
            grid.len(),
            speeds.len(),
            self.loads.len()
        ));
        let power: Vec<PowerPoint> = grid
            .par_iter()
            .map(|&(v, b)| {
                let (p, _) = hooks.cached("harvest", &self.describe(v, b), || {
                    Ok::<_, String>(self.power_point(v, b))
                });
                hooks.progress.advance(1);
                p.unwrap_or_else(|e| PowerPoint::failed(v, b, e))
            })
            .collect();
        let optimum = optima(&speeds, &power);
        HarvestDocument {
            dof: self.resolved.case.harvester.dof.name().to_string(),
            coupling: self.resolved.case.harvester.coupling,
            uncoupled_flutter_speed,
            warnings: warnings(&cut_in, &power),
            cut_in,
            power,
            optimum,
            units: HARVEST_UNITS.to_string(),
            far_wake: super::far_wake::FarWakeRule::of(&self.resolved.case),
            wall_time_s: started.elapsed().as_secs_f64(),
        }
    }

    /// What one power point depends on (its cache key): the case file
    /// (its settle keys among them) at that speed and load.
    fn describe(&self, speed: f64, load: f64) -> (CaseFile, f64, f64) {
        let mut file = self.resolved.file.clone();
        file.flow.reduced_velocity = speed;
        file.harvester.load = load;
        (
            file,
            self.resolved.case.aero.wake_length,
            self.hold_semichords,
        )
    }
}

impl PowerPoint {
    /// A point that failed with `error`.
    fn failed(speed: f64, load: f64, error: String) -> PowerPoint {
        PowerPoint {
            reduced_velocity: speed,
            load,
            mean_power: f64::NAN,
            mean_power_w: None,
            voltage_amplitude: f64::NAN,
            pitch_amplitude: f64::NAN,
            plunge_amplitude_over_b: f64::NAN,
            frequency: f64::NAN,
            settled: false,
            at_rest: false,
            amplitude_error: f64::NAN,
            amplitude_error_discretisation: None,
            frequency_error_discretisation: None,
            error_estimate_reliable: false,
            amplitude_uncertainty: None,
            attached_flow_valid: false,
            error: Some(error),
        }
    }
}

/// The load of the largest power at each speed (among the points that ran).
fn optima(speeds: &[f64], power: &[PowerPoint]) -> Vec<Optimum> {
    speeds
        .iter()
        .filter_map(|&v| {
            power
                .iter()
                .filter(|p| {
                    p.reduced_velocity == v && p.error.is_none() && p.mean_power.is_finite()
                })
                .max_by(|a, b| a.mean_power.total_cmp(&b.mean_power))
                .map(|p| Optimum {
                    reduced_velocity: v,
                    load: p.load,
                    mean_power: p.mean_power,
                })
        })
        .collect()
}

/// The warnings of a harvest: cut-in speeds not found, points that failed,
/// cycles that did not settle or left the attached flow.
fn warnings(cut_in: &[CutInPoint], power: &[PowerPoint]) -> Vec<String> {
    let mut out = Vec::new();
    for c in cut_in.iter().filter(|c| c.error.is_some()) {
        out.push(format!(
            "load {}: no cut-in speed ({})",
            c.load,
            c.error.as_deref().unwrap_or_default()
        ));
    }
    let mut separated = Vec::new();
    for p in power {
        let at = format!("V = {}, load {}", p.reduced_velocity, p.load);
        if let Some(e) = &p.error {
            out.push(format!("{at}: {e}"));
        } else if !p.settled && !p.at_rest {
            out.push(format!(
                "{at}: the cycle did not settle (amplitude error {:.2e}); its power is provisional",
                p.amplitude_error
            ));
        } else if !p.attached_flow_valid && !p.at_rest {
            separated.push(p.reduced_velocity);
        }
    }
    if let Some(lowest) = separated.iter().copied().reduce(f64::min) {
        out.push(format!(
            "{} of {} limit cycles (from V = {lowest:.4} up) exceed aero.lesp_critical: \
             the leading edge would separate there, outside the attached-flow model \
             (attached_flow_valid = 0 in harvest.csv)",
            separated.len(),
            power.len()
        ));
    }
    out
}
