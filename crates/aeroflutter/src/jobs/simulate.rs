//! One time-domain run of a case, with its history, wake snapshots,
//! checkpoints and summary: `aeroflutter simulate`, `af.simulate` and
//! `af.Simulation`.

use super::Progress;
use crate::config::{InputError, Resolved};
use crate::history::mean_amplitude;
use crate::simulation::Checkpoint;
use crate::{Case, History, Simulation, SimulationError, StepRecord};
use serde::Serialize;

/// A snapshot of the wake (element lengths).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Snapshot {
    /// Step of the snapshot.
    pub step: usize,
    /// Time `tau`.
    pub time: f64,
    /// Wake abscissae.
    pub x: Vec<f64>,
    /// Wake ordinates.
    pub y: Vec<f64>,
    /// Wake circulations.
    pub gamma: Vec<f64>,
    /// Whether each vortex was shed at the leading edge (empty: none was).
    pub leading_edge: Vec<bool>,
}

/// Everything needed to continue a run bit for bit: the simulation's
/// state, the history and the wake snapshots so far (`checkpoint.json`,
/// and what a pickled `af.Simulation` holds).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct CheckpointFile {
    /// Format version (1).
    pub version: u32,
    /// The simulation's state.
    pub checkpoint: Checkpoint,
    /// The history so far.
    pub history: History,
    /// The wake snapshots so far.
    pub snapshots: Vec<Snapshot>,
}

/// How a call to [`Run::run_to`] ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// The target step was reached.
    Reached,
    /// A stop was requested ([`crate::cancel`]); the run can go on.
    Interrupted,
    /// The run diverged (or its corrector failed by policy).
    Failed(SimulationError),
}

/// A run in progress: the simulation, its history (step 0 the initial
/// state) and its wake snapshots (`output.wake_every`).
pub struct Run {
    /// The simulation.
    pub simulation: Simulation,
    /// One row per step.
    pub history: History,
    /// Wake snapshots.
    pub snapshots: Vec<Snapshot>,
    /// Snapshot interval in steps (0: none).
    pub wake_every: usize,
    /// Set once the run has diverged: it cannot go on.
    pub failure: Option<SimulationError>,
}

/// Estimated peak memory of a run, in MB: the wake (positions,
/// circulations and velocity buffers, 40 B a vortex, and the multipole
/// tree with its expansions and work arrays, about 120 B a vortex at the
/// default order), the history (12 columns) and the wake snapshots.
pub fn memory_estimate_mb(case: &Case, wake_every: usize) -> f64 {
    let steps = case.steps as f64;
    let per_step = if case.aero.wake_length > 0.0 {
        (case.aero.wake_length * case.aero.elements as f64 / case.aero.time_step).min(steps)
    } else {
        steps
    };
    let wake = per_step * (40.0 + 120.0);
    let history = steps * 12.0 * 8.0 * 2.0;
    let snapshots = if wake_every > 0 {
        (steps / wake_every as f64) * 0.5 * per_step * 24.0 * 2.0
    } else {
        0.0
    };
    (wake + history + snapshots) / 1e6
}

fn check_memory(resolved: &Resolved) -> Result<(), InputError> {
    let wake_every = resolved.file.output.wake_every as usize;
    let estimate = memory_estimate_mb(&resolved.case, wake_every);
    if estimate > resolved.file.run.memory_budget_mb {
        return Err(InputError::from(format!(
            "run.memory_budget_mb = {}: this run needs about {estimate:.0} MB (run.steps = {}, output.wake_every = {wake_every}); \
             raise the budget, shorten the run, set aero.wake_length or snapshot less often",
            resolved.file.run.memory_budget_mb, resolved.case.steps
        )));
    }
    Ok(())
}

fn invalid(e: crate::InvalidParameters) -> InputError {
    InputError(e.0.iter().map(std::string::ToString::to_string).collect())
}

/// A step interval and what to do after each multiple of it (for
/// checkpoints).
pub type Every<'a> = (usize, &'a mut dyn FnMut(&Run));

impl Run {
    /// A new run of the resolved case, at step 0.
    pub fn new(resolved: &Resolved) -> Result<Run, InputError> {
        check_memory(resolved)?;
        let simulation = Simulation::new(resolved.case.clone()).map_err(invalid)?;
        let mut history = History {
            has_flap: resolved.case.section.flap.is_some(),
            ..History::default()
        };
        history.push(simulation.current());
        Ok(Run {
            simulation,
            history,
            snapshots: Vec::new(),
            wake_every: resolved.file.output.wake_every as usize,
            failure: None,
        })
    }

    /// The run saved in `file`, for the same resolved case.
    pub fn resume(resolved: &Resolved, file: &CheckpointFile) -> Result<Run, InputError> {
        check_memory(resolved)?;
        if file.history.step.last() != Some(&file.checkpoint.current.step) {
            return Err(InputError::from(
                "checkpoint: its history does not end at its state's step".to_string(),
            ));
        }
        let simulation =
            Simulation::resume(resolved.case.clone(), &file.checkpoint).map_err(invalid)?;
        // A checkpoint from before the harvester's columns: they were 0.
        let mut history = file.history.clone();
        let rows = history.len();
        history.voltage.resize(rows, 0.0);
        history.power.resize(rows, 0.0);
        history.gust_w.resize(rows, 0.0);
        Ok(Run {
            simulation,
            history,
            snapshots: file.snapshots.clone(),
            wake_every: resolved.file.output.wake_every as usize,
            failure: None,
        })
    }

    /// The state to continue from, bit for bit.
    pub fn checkpoint(&self) -> CheckpointFile {
        CheckpointFile {
            version: 1,
            checkpoint: self.simulation.checkpoint(),
            history: self.history.clone(),
            snapshots: self.snapshots.clone(),
        }
    }

    /// The last step taken.
    pub fn step_number(&self) -> usize {
        self.simulation.current().step
    }

    /// One step: the history and the snapshots grow with it. After a
    /// divergence the run stays where it was and every call repeats the
    /// error.
    pub fn step(&mut self) -> Result<StepRecord, SimulationError> {
        if let Some(e) = &self.failure {
            return Err(e.clone());
        }
        match self.simulation.step() {
            Ok(r) => {
                self.history.push(&r);
                if self.wake_every > 0 && r.step % self.wake_every == 0 {
                    let w = self.simulation.wake();
                    self.snapshots.push(Snapshot {
                        step: r.step,
                        time: r.time,
                        x: w.x.clone(),
                        y: w.y.clone(),
                        gamma: w.gamma.clone(),
                        leading_edge: w.leading_edge_flags(),
                    });
                }
                Ok(r)
            }
            Err(e @ SimulationError::Interrupted { .. }) => Err(e),
            Err(e) => {
                self.failure = Some(e.clone());
                Err(e)
            }
        }
    }

    /// Steps until step `target` (or an interruption, or a failure),
    /// calling `every` after each step whose number is a multiple of
    /// `every.0` (checkpoints).
    pub fn run_to(
        &mut self,
        target: usize,
        progress: &dyn Progress,
        mut every: Option<Every<'_>>,
    ) -> Outcome {
        while self.step_number() < target {
            match self.step() {
                Ok(r) => {
                    progress.advance(1);
                    if let Some((k, f)) = every.as_mut()
                        && *k > 0
                        && r.step % *k == 0
                    {
                        f(self);
                    }
                }
                Err(SimulationError::Interrupted { .. }) => return Outcome::Interrupted,
                Err(e) => return Outcome::Failed(e),
            }
        }
        Outcome::Reached
    }
}

/// A column of [`history_columns`].
#[derive(Debug, Clone, PartialEq)]
pub enum Column {
    /// Floating-point values.
    Float(Vec<f64>),
    /// Integer values (step, iterations, converged as 1/0).
    Int(Vec<i64>),
}

/// The columns of `history.csv` / `history.npz`, in order: `step, time, h,
/// alpha, h_dot, alpha_dot, cn, cm, cl, iterations, converged,
/// total_circulation, s, h_over_b, lesp, cd, voltage, power, gust_w`, then
/// with a flap `beta, beta_dot, ch` (`b` the semichord in element lengths).
pub fn history_columns(h: &History, b: f64) -> Vec<(&'static str, Column)> {
    use Column::{Float, Int};
    let mut columns = vec![
        ("step", Int(h.step.iter().map(|&s| s as i64).collect())),
        ("time", Float(h.time.clone())),
        ("h", Float(h.h.clone())),
        ("alpha", Float(h.alpha.clone())),
        ("h_dot", Float(h.h_dot.clone())),
        ("alpha_dot", Float(h.alpha_dot.clone())),
        ("cn", Float(h.cn.clone())),
        ("cm", Float(h.cm.clone())),
        ("cl", Float(h.cl.clone())),
        (
            "iterations",
            Int(h.iterations.iter().map(|&s| s as i64).collect()),
        ),
        (
            "converged",
            Int(h.converged.iter().map(|&c| i64::from(c)).collect()),
        ),
        ("total_circulation", Float(h.total_circulation.clone())),
        ("s", Float(h.time.iter().map(|t| t / b).collect())),
        ("h_over_b", Float(h.h.iter().map(|x| x / b).collect())),
        ("lesp", Float(h.lesp.clone())),
        ("cd", Float(h.cd.clone())),
        ("voltage", Float(h.voltage.clone())),
        ("power", Float(h.power.clone())),
        ("gust_w", Float(h.gust_w.clone())),
    ];
    if h.has_flap {
        columns.extend([
            ("beta", Float(h.beta.clone())),
            ("beta_dot", Float(h.beta_dot.clone())),
            ("ch", Float(h.ch.clone())),
        ]);
    }
    columns
}

/// Which way the pitch amplitude went from the third to the last quarter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Trend {
    /// Shrank by more than 5 %.
    #[serde(rename = "decaying")]
    Decaying,
    /// Grew by more than 5 %.
    #[serde(rename = "growing")]
    Growing,
    /// Within 5 %: a limit cycle or a held state.
    #[serde(rename = "steady")]
    Steady,
    /// No pitch oscillation at all.
    #[serde(rename = "at rest")]
    AtRest,
}

/// What the response did: the pitch amplitude of the last quarter of the
/// run against the third quarter.
#[derive(Debug, Clone, PartialEq)]
pub struct Verdict {
    /// Decaying, growing, steady or at rest.
    pub trend: Trend,
    /// Pitch amplitude of the last quarter over the third.
    pub ratio: f64,
    /// `|alpha(0)|`, radians.
    pub initial: f64,
    /// Pitch amplitude of the last quarter, radians.
    pub last: f64,
}

impl Verdict {
    /// The verdict from the pitch history, `None` for a history shorter
    /// than 16 rows.
    pub fn of(h: &History) -> Option<Verdict> {
        let n = h.len();
        let q = h.last_quarter_start();
        if n < 16 || q < n / 2 {
            return None;
        }
        let amp = |r: std::ops::Range<usize>| mean_amplitude(&h.alpha[r]).amplitude;
        let (a3, a4) = (amp(n / 2..q), amp(q..n));
        let ratio = if a3 > 0.0 { a4 / a3 } else { f64::NAN };
        let trend = if a3 == 0.0 && a4 == 0.0 {
            Trend::AtRest
        } else if ratio < 0.95 {
            Trend::Decaying
        } else if ratio > 1.05 {
            Trend::Growing
        } else {
            Trend::Steady
        };
        Some(Verdict {
            trend,
            ratio,
            initial: h.alpha[0].abs(),
            last: a4,
        })
    }

    /// The verdict in words.
    pub fn sentence(&self) -> String {
        let against = if self.initial > 0.0 {
            format!(
                "; {:.3} times the initial {:.3} deg",
                self.last / self.initial,
                self.initial.to_degrees()
            )
        } else {
            String::new()
        };
        match self.trend {
            Trend::Decaying => format!(
                "the response decays: pitch amplitude x{:.3} from the third to the last quarter{against}",
                self.ratio
            ),
            Trend::Growing => format!(
                "the response grows: pitch amplitude x{:.3} from the third to the last quarter{against}",
                self.ratio
            ),
            Trend::AtRest => "the section is at rest (no pitch oscillation)".to_string(),
            Trend::Steady => format!(
                "the response is steady: pitch amplitude x{:.3} from the third to the last quarter (a limit cycle or a held state){against}",
                self.ratio
            ),
        }
    }
}

/// How long the run took, for the summary.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Timing {
    /// Wall time of this process's part of the run, seconds.
    pub wall_time_s: f64,
    /// The step this process started from (0, or the step resumed at).
    pub first_step: usize,
}

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// Every step of the case ran.
    Completed,
    /// It stopped at a target step before the case's last.
    Stopped,
    /// A stop was requested (Ctrl-C, SIGTERM).
    Interrupted,
    /// It diverged (the message says where and what).
    Diverged,
}

/// The state at the last step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FinalState {
    /// Step.
    pub step: usize,
    /// Time `tau`, `l / U`.
    pub time: f64,
    /// Plunge, element lengths.
    pub h: f64,
    /// Pitch, radians.
    pub alpha: f64,
    /// Plunge rate.
    pub h_dot: f64,
    /// Pitch rate.
    pub alpha_dot: f64,
    /// Normal-force coefficient.
    pub cn: f64,
    /// Moment coefficient.
    pub cm: f64,
    /// Lift coefficient.
    pub cl: f64,
}

/// The steps the statistics are taken over (the last quarter).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StatisticsWindow {
    /// First step.
    pub from_step: usize,
    /// Last step.
    pub to_step: usize,
}

/// One statistic of the last quarter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct QuarterStatistic {
    /// Plunge, element lengths.
    pub h: f64,
    /// Plunge, semichords.
    pub h_over_b: f64,
    /// Pitch, radians.
    pub alpha: f64,
    /// Lift coefficient.
    pub cl: f64,
    /// Moment coefficient.
    pub cm: f64,
}

/// The response's trend in `summary.json`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ResponseRow {
    /// Decaying, growing, steady or at rest.
    pub trend: Trend,
    /// Pitch amplitude of the last quarter over the third.
    pub ratio: f64,
    /// `|alpha(0)|`, radians.
    pub initial_pitch_amplitude: f64,
}

/// What the fields of `summary.json` mean.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SummaryUnits {
    /// Of lengths.
    pub length: &'static str,
    /// Of time.
    pub time: &'static str,
    /// Of angles.
    pub angles: &'static str,
    /// Of `cl`.
    pub cl: &'static str,
    /// Of `cm`.
    pub cm: &'static str,
}

/// `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// How the run ended.
    pub status: Status,
    /// Whether it completed.
    pub complete: bool,
    /// The divergence's message, if it diverged.
    pub message: Option<String>,
    /// The case file as resolved.
    pub inputs: crate::config::CaseFile,
    /// Steps run.
    pub steps_completed: usize,
    /// The last step.
    #[serde(rename = "final")]
    pub final_state: FinalState,
    /// The steps of the statistics.
    pub statistics_window: StatisticsWindow,
    /// Means over the last quarter.
    pub mean: QuarterStatistic,
    /// Amplitudes over the last quarter.
    pub amplitude: QuarterStatistic,
    /// What the harvester harvested over the last quarter (`null` without
    /// one).
    pub harvester: Option<super::harvest::HarvestMeasures>,
    /// The response to the gust (`null` without one): peaks and RMS from
    /// its arrival.
    pub gust: Option<super::gust::GustResponse>,
    /// The trend (`None` for fewer than 16 steps).
    pub response: Option<ResponseRow>,
    /// The flap's deflection and hinge moment, and a driven flap's load
    /// harmonics (`null` without a flap).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flap: Option<super::flap::FlapSummary>,
    /// Wall time, seconds.
    pub wall_time_s: f64,
    /// Steps per second of this process.
    pub steps_per_second: f64,
    /// The most corrector iterations of a step.
    pub max_corrector_iterations: usize,
    /// Steps whose corrector did not converge.
    pub unconverged_steps: usize,
    /// Wake vortices at the end.
    pub wake_vortices: usize,
    /// The far-wake rule the run used and its estimated effect.
    pub far_wake: super::far_wake::FarWakeRule,
    /// Smallest leading-edge suction parameter of the run.
    pub lesp_min: f64,
    /// Largest leading-edge suction parameter of the run.
    pub lesp_max: f64,
    /// The critical value (`aero.lesp_critical`).
    pub lesp_critical: f64,
    /// Whether `|LESP|` stayed within it: the attached-flow model holds.
    pub attached_flow_valid: bool,
    /// The first step at which `|LESP|` exceeded it, if one did.
    pub lesp_exceeded_at_step: Option<usize>,
    /// `aero.leading_edge`: `attached` or `lesp`.
    pub leading_edge: String,
    /// With `lesp`: the steps in which a vortex was shed at the leading
    /// edge (0 in attached flow).
    pub leading_edge_shedding_steps: usize,
    /// Steps whose `|cl|` or `|cm|` exceeded ten times the steady flat
    /// plate's lift at their incidence (the load guard,
    /// [`crate::analysis::load_guard`]): a free vortex through the
    /// plate's control points, or a motion the step does not resolve.
    pub load_spikes: usize,
    /// The first of them (`null`: none).
    pub load_spike_first_step: Option<usize>,
    /// The largest `|cl|` or `|cm|` over its bound (below 1: no spike).
    pub load_spike_worst_ratio: f64,
    /// The resolution check (`simulate --check-resolution`; absent
    /// without).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub resolution_check: Option<super::resolution_check::ResolutionCheck>,
    /// What the fields mean.
    pub units: SummaryUnits,
}

/// The leading-edge suction parameter over a run, against its critical
/// value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LespRecord {
    /// Smallest `A0`.
    pub min: f64,
    /// Largest `A0`.
    pub max: f64,
    /// `aero.lesp_critical`.
    pub critical: f64,
    /// The first step (and its `A0`) where `|A0| > critical`.
    pub exceeded: Option<(usize, f64)>,
    /// Whether the run shed at the leading edge (`aero.leading_edge =
    /// "lesp"`), which holds `|A0|` at the critical value.
    pub sheds: bool,
    /// With shedding, the steps in which a vortex was shed (where `|A0|`
    /// stands at the critical value).
    pub shedding_steps: usize,
}

impl LespRecord {
    /// The record of `history` against `critical`, of a run that sheds at
    /// the leading edge (`sheds`) or keeps the flow attached.
    pub fn of(history: &History, critical: f64, sheds: bool) -> Self {
        let finite = || history.lesp.iter().copied().filter(|v| v.is_finite());
        Self {
            sheds,
            shedding_steps: if sheds {
                finite()
                    .filter(|&v| super::envelope::separated(v, critical))
                    .count()
            } else {
                0
            },
            min: finite().fold(f64::INFINITY, f64::min),
            max: finite().fold(f64::NEG_INFINITY, f64::max),
            critical,
            exceeded: history
                .lesp
                .iter()
                .position(|v| v.abs() > critical)
                .map(|i| (history.step[i], history.lesp[i])),
        }
    }

    /// The envelope warning for `what`, once, if `|A0|` exceeded the
    /// critical value.
    pub fn warning(&self, what: &str, time_of_step: impl Fn(usize) -> f64) -> Option<String> {
        if self.sheds {
            return None;
        }
        self.exceeded.map(|(step, v)| {
            format!(
                "warning: {what}: the leading edge would separate here: LESP {} exceeds \
                 aero.lesp_critical = {} at step {step} (t = {:.1}), and the largest |LESP| of the \
                 run is {:.3}; the model keeps the flow attached (inviscid, no leading-edge \
                 shedding), so what follows is outside its envelope (\"attached_flow_valid\": \
                 false)",
                super::envelope::lesp_shown(v, self.critical),
                self.critical,
                time_of_step(step),
                self.max.abs().max(self.min.abs())
            )
        })
    }
}

/// `summary.json` of a run that ended with `outcome` (`status`:
/// `completed`, `diverged`, `interrupted` or `stopped` when it reached a
/// target before the case's last step).
pub fn summary(resolved: &Resolved, run: &Run, outcome: &Outcome, timing: Timing) -> Summary {
    let case = &resolved.case;
    let sim = &run.simulation;
    let history = &run.history;
    let steps_done = history.len() - 1;
    let spikes = super::guard::load_spikes(case, history);
    let status = match outcome {
        Outcome::Failed(_) => Status::Diverged,
        Outcome::Interrupted => Status::Interrupted,
        Outcome::Reached if sim.current().step < case.steps => Status::Stopped,
        Outcome::Reached => Status::Completed,
    };
    let message = match outcome {
        Outcome::Failed(e) => Some(e.to_string()),
        _ => None,
    };
    let q = history.statistics_start(case.motion.period(case.aero.elements));
    let stats = |x: &[f64]| mean_amplitude(&x[q..]);
    let (sh, sa, sl, sm) = (
        stats(&history.h),
        stats(&history.alpha),
        stats(&history.cl),
        stats(&history.cm),
    );
    let last = *sim.current();
    let b = case.semichord();
    let wall = timing.wall_time_s;
    let lesp = LespRecord::of(
        history,
        resolved.file.aero.lesp_critical,
        super::envelope::sheds(case),
    );
    Summary {
        status,
        complete: status == Status::Completed,
        message,
        inputs: resolved.file.clone(),
        steps_completed: steps_done,
        final_state: FinalState {
            step: last.step,
            time: last.time,
            h: last.h,
            alpha: last.alpha,
            h_dot: last.h_dot,
            alpha_dot: last.alpha_dot,
            cn: last.cn,
            cm: last.cm,
            cl: last.cl,
        },
        statistics_window: StatisticsWindow {
            from_step: history.step[q],
            to_step: last.step,
        },
        mean: QuarterStatistic {
            h: sh.mean,
            h_over_b: sh.mean / b,
            alpha: sa.mean,
            cl: sl.mean,
            cm: sm.mean,
        },
        amplitude: QuarterStatistic {
            h: sh.amplitude,
            h_over_b: sh.amplitude / b,
            alpha: sa.amplitude,
            cl: sl.amplitude,
            cm: sm.amplitude,
        },
        gust: resolved
            .case
            .gust
            .is_active()
            .then(|| super::gust::GustResponse::of(history, b, resolved.case.gust.arrival))
            .flatten(),
        harvester: super::harvest::HarvestMeasures::of(
            &resolved.file,
            &resolved.case.harvester,
            history.voltage.get(q..).unwrap_or_default(),
            history.power.get(q..).unwrap_or_default(),
        ),
        flap: super::flap::flap_summary(case, history, q),
        response: Verdict::of(history).map(|v| ResponseRow {
            trend: v.trend,
            ratio: v.ratio,
            initial_pitch_amplitude: v.initial,
        }),
        wall_time_s: wall,
        steps_per_second: if wall > 0.0 {
            steps_done.saturating_sub(timing.first_step) as f64 / wall
        } else {
            0.0
        },
        max_corrector_iterations: history.iterations.iter().copied().max().unwrap_or(0),
        unconverged_steps: sim.unconverged_steps(),
        wake_vortices: sim.wake().len(),
        far_wake: super::far_wake::FarWakeRule::of(case),
        lesp_min: lesp.min,
        lesp_max: lesp.max,
        lesp_critical: lesp.critical,
        attached_flow_valid: lesp.exceeded.is_none() && lesp.shedding_steps == 0,
        lesp_exceeded_at_step: lesp.exceeded.map(|(step, _)| step),
        leading_edge: resolved.file.aero.leading_edge.clone(),
        leading_edge_shedding_steps: lesp.shedding_steps,
        load_spikes: spikes.count,
        load_spike_first_step: spikes.first_step,
        load_spike_worst_ratio: spikes.worst_ratio,
        resolution_check: None,
        units: SummaryUnits {
            length: "element length l = chord / elements (h, wake x and y); h_over_b in semichords",
            time: "l / U (s = U t / b in semichords in history.csv)",
            angles: "radians",
            cl: "lift / (rho U^2 b) = cn cos(theta); no leading-edge suction",
            cm: "moment about the elastic axis / (2 rho U^2 b^2), nose-up positive",
        },
    }
}
