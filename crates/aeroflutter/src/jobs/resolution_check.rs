//! The resolution check of a time-domain run (`simulate
//! --check-resolution`): the same case at twice and four times the
//! elements (the time step in element lengths kept, so the step halves
//! with them), and the change of its measures with their error estimated
//! from the three levels at the order they show
//! ([`crate::analysis::cycle_error`]). Meant for separated flow, whose
//! answers converge slowly and where no other check applies: for a
//! prescribed motion the lift's first harmonic (amplitude and phase
//! against the motion's `sin(w t)`) and the mean drag over the last whole
//! periods; for a free section the pitch amplitude and frequency over the
//! last quarter.

use crate::analysis::cycle_error::{LevelValue, MeasureError, estimate};
use crate::analysis::lco::upward_crossings;
use crate::config::CaseFile;
use crate::history::{fourier_sums, mean_amplitude};
use crate::{Case, History, Simulation};
use serde::Serialize;

/// The measures of one run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RunMeasures {
    /// Element count.
    pub elements: usize,
    /// Lift coefficient's first harmonic, amplitude (prescribed motion).
    pub cl_amplitude: Option<f64>,
    /// Its phase against the motion's `sin(w t)`, degrees.
    pub cl_phase_deg: Option<f64>,
    /// Mean drag coefficient over the last whole periods (prescribed).
    pub cd_mean: Option<f64>,
    /// Pitch amplitude (half peak to peak) over the last quarter, radians
    /// (free section).
    pub pitch_amplitude: Option<f64>,
    /// Frequency over `w_alpha` from the pitch's mean crossings over the
    /// last quarter (free section).
    pub frequency: Option<f64>,
    /// The largest `|cl|` after the first 2 semichords.
    pub cl_max_abs: f64,
    /// The largest `|cl|` over the measured window (the last whole period
    /// of a prescribed motion, the last quarter of a free section's run):
    /// the start's transient left out.
    pub cl_max_abs_measured: f64,
    /// Load spikes ([`crate::analysis::load_guard`]).
    pub load_spikes: usize,
}

/// One measure's change with the resolution.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MeasureCheck {
    /// `cl_amplitude`, `cl_phase_deg`, `cd_mean`, `pitch_amplitude` or
    /// `frequency`.
    pub measure: &'static str,
    /// Its value at each level.
    pub values: Vec<f64>,
    /// The error of the case's own (coarsest) value.
    pub error: MeasureError,
}

/// `summary.json`'s `resolution_check`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResolutionCheck {
    /// The levels' element counts (the case's first).
    pub elements: Vec<usize>,
    /// `aero.time_step`, element lengths (the same at every level).
    pub time_step: f64,
    /// Each level's measures.
    pub levels: Vec<RunMeasures>,
    /// Each measure's change and error.
    pub measures: Vec<MeasureCheck>,
    /// Wall time of the finer runs, seconds.
    pub wall_time_s: f64,
}

/// The measures of `history`, a run of `case`.
pub fn run_measures(case: &Case, history: &History) -> RunMeasures {
    let n = case.aero.elements;
    let mut m = RunMeasures {
        elements: n,
        cl_amplitude: None,
        cl_phase_deg: None,
        cd_mean: None,
        pitch_amplitude: None,
        frequency: None,
        cl_max_abs: history
            .time
            .iter()
            .zip(&history.cl)
            .filter(|(t, _)| **t > 2.0 * case.semichord())
            .fold(0.0, |m, (_, c)| m.max(c.abs())),
        cl_max_abs_measured: 0.0,
        load_spikes: super::guard::load_spikes(case, history).count,
    };
    if history.len() < 16 {
        return m;
    }
    let largest = |from: usize| history.cl[from..].iter().fold(0f64, |m, c| m.max(c.abs()));
    if let Some(p) = case.motion.period(n) {
        let from = history.statistics_start(Some(p));
        m.cl_max_abs_measured = largest(from);
        let w = 2.0 * std::f64::consts::PI / p;
        let rows = (history.len() - from) as f64;
        let (s, c) = fourier_sums(&history.time[from..], &history.cl[from..], w);
        let (a, b) = (2.0 * s / rows, 2.0 * c / rows);
        m.cl_amplitude = Some(a.hypot(b));
        m.cl_phase_deg = Some(b.atan2(a).to_degrees());
        m.cd_mean = Some(mean_amplitude(&history.cd[from..]).mean);
    } else {
        m.cl_max_abs_measured = largest(history.last_quarter_start());
        let q = &history.alpha[history.last_quarter_start()..];
        let pitch = mean_amplitude(q);
        m.pitch_amplitude = Some(pitch.amplitude);
        // Upward crossings of the mean, in samples of one time step.
        let crossings = upward_crossings(q, pitch.mean);
        if crossings.len() >= 3 {
            let samples =
                (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
            let period = samples * case.aero.time_step;
            m.frequency = Some(2.0 * std::f64::consts::PI / period / case.pitch_frequency());
        }
    }
    m
}

/// `case` at `elements` elements for the same span of time (`file` its
/// case file).
fn at(file: &CaseFile, case: &Case, elements: usize) -> Result<Case, String> {
    let mut c = super::cycle_error::at_elements(file, case, elements)?;
    c.steps = case.steps * elements / case.aero.elements;
    Ok(c)
}

/// The resolution check of the run `history` of `case` (`file` its case
/// file): the same at twice and four times the elements, in parallel.
pub fn check(file: &CaseFile, case: &Case, history: &History) -> Result<ResolutionCheck, String> {
    let started = std::time::Instant::now();
    let n = case.aero.elements;
    if case.section.flap.is_some() {
        return Err("not with a flap (its hinge must stay on an element boundary)".into());
    }
    let finer = [2 * n, 4 * n];
    use rayon::prelude::*;
    let runs: Vec<Result<RunMeasures, String>> = finer
        .par_iter()
        .map(|&k| {
            let c = at(file, case, k)?;
            let mut sim = Simulation::new(c.clone()).map_err(|e| e.to_string())?;
            let mut h = History::default();
            h.push(sim.current());
            for _ in 0..c.steps {
                let r = sim
                    .step()
                    .map_err(|e| format!("the run at {k} elements failed: {e}"))?;
                h.push(&r);
            }
            Ok(run_measures(&c, &h))
        })
        .collect();
    let mut levels = vec![run_measures(case, history)];
    for r in runs {
        levels.push(r?);
    }
    let q = super::cycle_error::formal_order(case);
    let measure = |name: &'static str, f: &dyn Fn(&RunMeasures) -> Option<f64>| {
        let values: Option<Vec<f64>> = levels.iter().map(f).collect();
        values.map(|values| {
            let l: Vec<LevelValue> = levels
                .iter()
                .zip(&values)
                .map(|(m, &value)| LevelValue {
                    elements: m.elements,
                    value,
                    noise: 1e-6 * value.abs(),
                })
                .collect();
            MeasureCheck {
                measure: name,
                error: estimate(&l, 0, q),
                values,
            }
        })
    };
    let measures = [
        measure("cl_amplitude", &|m| m.cl_amplitude),
        measure("cl_phase_deg", &|m| m.cl_phase_deg),
        measure("cd_mean", &|m| m.cd_mean),
        measure("pitch_amplitude", &|m| m.pitch_amplitude),
        measure("frequency", &|m| m.frequency),
    ]
    .into_iter()
    .flatten()
    .collect();
    Ok(ResolutionCheck {
        elements: levels.iter().map(|m| m.elements).collect(),
        time_step: case.aero.time_step,
        levels,
        measures,
        wall_time_s: started.elapsed().as_secs_f64(),
    })
}
