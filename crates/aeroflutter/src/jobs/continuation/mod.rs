//! Limit cycles by continuation (`aeroflutter continuation`,
//! `af.continuation`): from the Hopf point of each preset angle, the branch
//! of periodic orbits with its Floquet multipliers, stability and located
//! bifurcations ([`crate::continuation`]), and the Hopf point's character
//! from its first Lyapunov coefficient.

use super::{Hooks, check_angles};
use crate::config::{self, InputError, Resolved};
use crate::continuation::floquet::Multipliers;
use crate::continuation::lattice::LatticeShootingOptions;
use crate::continuation::shooting::OrbitMeasures;

mod lattice;
use crate::continuation::{
    self as cont, Branch, BranchEvent, BranchPoint, ContinuationError, ContinuationOptions,
};
use crate::linear::eigen_flutter;
use rayon::prelude::*;
use serde::Serialize;

/// Events located to less than this in `V` (the bisection's bracket and
/// the shooting's discretisation error together) count as located; a
/// larger uncertainty is a warning.
pub const EVENT_TOLERANCE: f64 = 1e-4;

/// Pitch amplitude beyond which the Wagner model's small-angle
/// aerodynamics are stretched (a warning), radians (15 degrees).
pub const SMALL_ANGLE_LIMIT: f64 = 0.2618;

/// What to compute.
#[derive(Debug, Clone, PartialEq)]
pub struct ContinuationRequest {
    /// The reduced velocities the branches stay within (`None`: from half
    /// to twice the Hopf point's).
    pub speeds: Option<(f64, f64)>,
    /// Preset angles, degrees (`None`: the case's).
    pub preset_angles: Option<Vec<f64>>,
    /// Largest arclength step (scaled: radians of pitch and `V / V_F`).
    pub step: f64,
    /// Largest points per branch.
    pub max_points: usize,
    /// Runge-Kutta steps per period (the Wagner model).
    pub steps_per_period: usize,
    /// The wake kept behind the plate, chords (the vortex lattice's `L`).
    pub wake_length: f64,
    /// The newest part of that wake that moves freely, chords (the vortex
    /// lattice's `F`; the rest moves with the freestream).
    pub free_wake: f64,
}

impl ContinuationRequest {
    /// The vortex lattice's shooting options of this request (its kept
    /// and free wake; the rest at their defaults).
    pub fn lattice_options(&self) -> LatticeShootingOptions {
        LatticeShootingOptions {
            wake_length_chords: self.wake_length,
            free_wake_chords: self.free_wake,
            ..Default::default()
        }
    }
}

impl Default for ContinuationRequest {
    fn default() -> Self {
        let o = ContinuationOptions::default();
        Self {
            speeds: None,
            preset_angles: None,
            step: o.branch.step,
            max_points: o.branch.max_points,
            steps_per_period: o.steps_per_period,
            wake_length: LatticeShootingOptions::default().wake_length_chords,
            free_wake: LatticeShootingOptions::default().free_wake_chords,
        }
    }
}

/// A checked continuation job.
#[derive(Debug, Clone)]
pub struct ContinuationJob {
    resolved: Resolved,
    request: ContinuationRequest,
    angles: Vec<f64>,
    linear: crate::linear::LinearOptions,
    lattice: bool,
}

/// One periodic orbit in `continuation.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OrbitRow {
    /// Index of its branch in the run's `branches`.
    pub branch: usize,
    /// Reduced velocity.
    pub reduced_velocity: f64,
    /// Period, units of `1 / w_alpha`.
    pub period: f64,
    /// Frequency over `w_alpha`.
    pub frequency: f64,
    /// Pitch amplitude (half peak to peak), radians.
    pub pitch_amplitude: f64,
    /// Mean pitch, radians.
    pub pitch_mean: f64,
    /// Plunge amplitude, semichords.
    pub plunge_amplitude_over_b: f64,
    /// Mean plunge, semichords.
    pub plunge_mean_over_b: f64,
    /// Lift coefficient amplitude.
    pub cl_amplitude: f64,
    /// Moment coefficient amplitude.
    pub cm_amplitude: f64,
    /// A free flap's amplitude (half peak to peak), radians (absent
    /// without one).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flap_amplitude: Option<f64>,
    /// Its mean, radians.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flap_mean: Option<f64>,
    /// Whether every nontrivial Floquet multiplier is inside the circle.
    pub stable: bool,
    /// The nontrivial multipliers `[re, im]`, largest modulus first.
    pub multipliers: Vec<[f64; 2]>,
    /// Their largest modulus.
    pub max_multiplier_modulus: f64,
    /// `|mu_trivial - 1|`: the shooting's accuracy (0 exactly).
    pub trivial_multiplier_error: f64,
    /// The multipliers' uncertainty (modulus): for the vortex lattice's
    /// section estimate, its extrapolation's correction plus
    /// `trivial_multiplier_error`; for the Wagner model
    /// `trivial_multiplier_error`.
    pub multiplier_uncertainty: f64,
    /// Whether the largest modulus is further from 1 than the uncertainty
    /// (the stability is settled); for the vortex lattice also that the
    /// trivial multiplier is within 0.1 of 1.
    pub stability_certain: bool,
    /// The relative closure of the orbit's state over one period.
    pub closure: f64,
    /// Largest `|LESP|` over the orbit.
    pub lesp_max: f64,
    /// Whether `lesp_max <= aero.lesp_critical`.
    pub attached_flow_valid: bool,
    /// Arclength from the branch's first orbit (scaled units).
    pub arclength: f64,
    /// The vortex lattice's orbit's discretisation error bar, from the
    /// same branch at coarser element counts interpolated to its speed
    /// (`lco.error_bar`; absent for the Wagner model, whose shooting
    /// check is `amplitude_discretisation_error`).
    #[serde(flatten)]
    pub errors: Option<crate::jobs::cycle_error::CycleErrorFields>,
}

/// A located bifurcation in `continuation.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EventRow {
    /// `fold`, `period_doubling` or `neimark_sacker`.
    pub kind: &'static str,
    /// Index of its branch.
    pub branch: usize,
    /// Reduced velocity.
    pub reduced_velocity: f64,
    /// Its uncertainty: the bisection's half bracket plus the change with
    /// twice the steps per period.
    pub speed_uncertainty: f64,
    /// Whether `speed_uncertainty` is below [`EVENT_TOLERANCE`].
    pub located: bool,
    /// Pitch amplitude there, radians.
    pub pitch_amplitude: f64,
    /// The orbit's frequency over `w_alpha`.
    pub frequency: f64,
    /// The critical multiplier `[re, im]`.
    pub multiplier: [f64; 2],
    /// The torus's second frequency over `w_alpha` (Neimark-Sacker only).
    pub torus_frequency: Option<f64>,
}

/// The Hopf point in `continuation.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HopfRow {
    /// `V_F`.
    pub reduced_velocity: f64,
    /// Frequency over `w_alpha`.
    pub frequency: f64,
    /// The first Lyapunov coefficient (per radian of pitch squared;
    /// `null` for the vortex lattice, whose character is read from the
    /// branch's side).
    pub lyapunov_coefficient: Option<f64>,
    /// `supercritical` (`l1 < 0`, or the small cycles above `V_F`) or
    /// `subcritical`.
    pub character: &'static str,
    /// `d Re(s) / dV` of the crossing pair, over `w_alpha`.
    pub crossing_rate: f64,
    /// Whether the first orbits lie on the side of `V_F` the coefficient
    /// predicts.
    pub branch_agrees: bool,
}

/// A branch in `continuation.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BranchRow {
    /// 1: born at the Hopf point; 2: born at a period doubling.
    pub period_multiple: usize,
    /// Its orbits.
    pub points: usize,
    /// Why it stopped.
    pub stop: String,
}

/// The continuation at one preset angle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ContinuationRun {
    /// Preset angle, degrees.
    pub preset_angle_deg: f64,
    /// The Hopf point (`null`: none found).
    pub hopf: Option<HopfRow>,
    /// `supercritical`, `subcritical` or `undetermined` (as in
    /// `bifurcation`).
    pub character: &'static str,
    /// The branches.
    pub branches: Vec<BranchRow>,
    /// Every orbit, branch by branch.
    pub orbits: Vec<OrbitRow>,
    /// The located bifurcations.
    pub events: Vec<EventRow>,
    /// Largest relative change of a pitch amplitude with twice the steps
    /// per period.
    pub amplitude_discretisation_error: f64,
    /// Why the run failed, if it did.
    pub error: Option<String>,
    /// What was chosen for the user (the vortex lattice's starting speed).
    pub notes: Vec<String>,
}

impl ContinuationRun {
    /// The run at `angle` (degrees) that failed for `error`.
    fn failed(angle: f64, error: String) -> Self {
        ContinuationRun {
            preset_angle_deg: angle,
            hopf: None,
            character: "undetermined",
            branches: Vec::new(),
            orbits: Vec::new(),
            events: Vec::new(),
            amplitude_discretisation_error: f64::NAN,
            error: Some(error),
            notes: Vec::new(),
        }
    }
}

/// What the fields mean.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContinuationUnits {
    /// Of `period`.
    pub period: &'static str,
    /// Of `frequency`, `torus_frequency`.
    pub frequency: &'static str,
    /// Of the pitch.
    pub pitch: &'static str,
    /// Of the plunge.
    pub plunge: &'static str,
    /// Of the arclength.
    pub arclength: &'static str,
}

/// `continuation.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ContinuationDocument {
    /// The aerodynamic model.
    pub model: &'static str,
    /// How the orbits were found.
    pub method: String,
    /// The far-wake rule the orbits ran with and its estimated effect
    /// (the vortex lattice's shooting; `null` for the Wagner model).
    pub far_wake: Option<crate::jobs::far_wake::FarWakeRule>,
    /// The character at the first preset angle.
    pub character: &'static str,
    /// One run per preset angle.
    pub runs: Vec<ContinuationRun>,
    /// Warnings (unlocated events, orbits outside the envelope).
    pub warnings: Vec<String>,
    /// Wall time, seconds.
    pub wall_time_s: f64,
    /// The case file as resolved.
    pub inputs: config::CaseFile,
    /// What the fields mean.
    pub units: ContinuationUnits,
}

/// Why a job failed at run time (its input errors are [`InputError`]s).
#[derive(Debug, Clone, PartialEq)]
pub enum ContinuationFailure {
    /// Bad input found once the Hopf point was known (the speed range).
    Input(InputError),
    /// Interrupted.
    Interrupted,
}

impl ContinuationJob {
    /// `lco.tolerance`, against which the orbits' error bars are warned of.
    fn settle_tolerance(&self) -> f64 {
        self.resolved.file.lco.tolerance
    }

    /// Checks the request: speeds `0 < A < B`, a step in `(0, 1]`, at
    /// least 10 points and 32 steps per period, angles the case accepts,
    /// and a model continuation can shoot on.
    pub fn new(resolved: &Resolved, request: &ContinuationRequest) -> Result<Self, InputError> {
        if let Some((a, b)) = request.speeds
            && !(a.is_finite() && b.is_finite() && 0.0 < a && a < b)
        {
            return Err(format!("--speeds {a}:{b}: must satisfy 0 < A < B").into());
        }
        if !(request.step.is_finite() && request.step > 0.0 && request.step <= 1.0) {
            return Err(format!(
                "--step {}: the largest arclength step must satisfy 0 < DS <= 1",
                request.step
            )
            .into());
        }
        if request.max_points < 10 {
            return Err(format!("--max-points {}: must be >= 10", request.max_points).into());
        }
        if !(32..=100_000).contains(&request.steps_per_period) {
            return Err(format!(
                "--steps-per-period {}: must be from 32 to 100000",
                request.steps_per_period
            )
            .into());
        }
        let angles = match &request.preset_angles {
            Some(a) => {
                check_angles(&resolved.case, a, "--preset-angles")?;
                a.clone()
            }
            None => vec![super::degrees(resolved.case.preset_angle)],
        };
        let lattice =
            resolved.case.aero_info().linearisation != crate::aero::Linearisation::ContinuousStates;
        if lattice {
            if resolved.case.gust.is_active() {
                return Err(
                    "gust.shape: periodic orbits need an autonomous flow; set gust.shape \
                            = \"none\""
                        .to_string()
                        .into(),
                );
            }
            if !(request.wake_length.is_finite() && (1.0..=1000.0).contains(&request.wake_length)) {
                return Err(format!(
                    "--wake-length {}: the wake kept must be from 1 to 1000 chords",
                    request.wake_length
                )
                .into());
            }
            if !(request.free_wake.is_finite()
                && request.free_wake >= 0.25
                && request.free_wake < request.wake_length)
            {
                return Err(format!(
                    "--free-wake {}: the free part of the wake must be from 0.25 chords to less \
                     than --wake-length ({} chords)",
                    request.free_wake, request.wake_length
                )
                .into());
            }
        } else {
            cont::VectorField::new(&resolved.case).map_err(|e| InputError::from(e.to_string()))?;
        }
        let (linear, _) = config::linear_options(&resolved.file)?;
        Ok(Self {
            resolved: resolved.clone(),
            request: request.clone(),
            angles,
            linear,
            lattice,
        })
    }

    /// Runs every preset angle (in parallel).
    pub fn run(&self, hooks: Hooks) -> Result<ContinuationDocument, ContinuationFailure> {
        let start = std::time::Instant::now();
        hooks.progress.set_total(self.angles.len() as u64);
        let runs: Vec<Result<ContinuationRun, ContinuationFailure>> = self
            .angles
            .par_iter()
            .map(|&angle| {
                let r = self.run_angle(angle, hooks.progress);
                hooks.progress.advance(1);
                r
            })
            .collect();
        let runs: Vec<ContinuationRun> = runs.into_iter().collect::<Result<_, _>>()?;
        let mut warnings = Vec::new();
        let critical = self.resolved.file.aero.lesp_critical;
        for r in &runs {
            let at = format!("preset {} deg", r.preset_angle_deg);
            if let Some(e) = &r.error {
                warnings.push(format!("{at}: {e}"));
            }
            for n in &r.notes {
                warnings.push(format!("{at}: {n}"));
            }
            for e in r.events.iter().filter(|e| !e.located) {
                warnings.push(format!(
                    "{at}: the {} near V = {:.6} is located only to {:.1e} in V (more than \
                     {EVENT_TOLERANCE:.0e}); raise --steps-per-period",
                    e.kind, e.reduced_velocity, e.speed_uncertainty
                ));
            }
            if let Some(o) = r.orbits.iter().find(|o| !o.stability_certain) {
                warnings.push(format!(
                    "{at}: the stability of the orbit at V = {:.5} (branch {}) is not settled: \
                     its largest multiplier {:.3} is within its uncertainty {:.3} of the unit \
                     circle",
                    o.reduced_velocity,
                    o.branch,
                    o.max_multiplier_modulus,
                    o.multiplier_uncertainty
                ));
            }
            if let Some(o) = r.orbits.iter().find(|o| o.closure > 1e-5) {
                warnings.push(format!(
                    "{at}: the orbit at V = {:.5} closes only to {:.1e} (relative)",
                    o.reduced_velocity, o.closure
                ));
            }
            if let Some(o) = r.orbits.iter().find(|o| !o.attached_flow_valid) {
                warnings.push(format!(
                    "{at}: orbits from V = {:.4} (branch {}) have |LESP| up to {:.3}, beyond \
                     aero.lesp_critical = {critical}: the leading edge would separate, outside \
                     the attached-flow model's envelope",
                    o.reduced_velocity, o.branch, o.lesp_max
                ));
            }
            if let Some(o) = r
                .orbits
                .iter()
                .find(|o| o.pitch_amplitude > SMALL_ANGLE_LIMIT && !self.lattice)
            {
                warnings.push(format!(
                    "{at}: orbits from V = {:.4} (branch {}) have pitch amplitudes beyond 15 deg, \
                     where the Wagner model's linear aerodynamics no longer hold (its answers \
                     there are the model's, not the flow's)",
                    o.reduced_velocity, o.branch
                ));
            }
            if let Some(h) = &r.hopf
                && !h.branch_agrees
            {
                warnings.push(format!(
                    "{at}: the first orbits lie on the other side of V_F from what the first \
                     Lyapunov coefficient ({:.3e}) says: the character is uncertain",
                    h.lyapunov_coefficient.unwrap_or(f64::NAN)
                ));
            }
        }
        let character = runs.first().map(|r| r.character).unwrap_or("undetermined");
        let far_wake = self.lattice.then(|| {
            let mut ran = self.resolved.case.clone();
            let options = self.request.lattice_options();
            ran.aero.far_wake = options.far_wake(ran.aero.elements, ran.aero.time_step);
            crate::jobs::far_wake::FarWakeRule::of(&ran)
        });
        Ok(ContinuationDocument {
            model: self.resolved.case.aero_model_label(),
            far_wake,
            method: if self.lattice {
                format!(
                    "Newton-Picard shooting on the vortex lattice's map (a whole number of steps \
                     per period, the time step an unknown); the wake free for its newest {} \
                     chords and carried by the freestream beyond, kept to {} chords (whole \
                     periods) and continued periodically beyond; continued in the pitch at the \
                     orbits' start; multipliers from the section's return map over 3 periods",
                    self.request.free_wake, self.request.wake_length
                )
            } else {
                format!(
                    "single shooting (classical Runge-Kutta, {} steps per period), \
                     pseudo-arclength continuation, Floquet multipliers from the monodromy matrix",
                    self.request.steps_per_period
                )
            },
            character,
            runs,
            warnings,
            wall_time_s: start.elapsed().as_secs_f64(),
            inputs: self.resolved.file.clone(),
            units: ContinuationUnits {
                period: "1 / w_alpha",
                frequency: "w_alpha",
                pitch: "rad",
                plunge: "semichords (b)",
                arclength: "scaled: pitch radians, V / V_F, P / P_F",
            },
        })
    }

    fn run_angle(
        &self,
        angle: f64,
        progress: &dyn super::Progress,
    ) -> Result<ContinuationRun, ContinuationFailure> {
        let mut case = self.resolved.case.clone();
        case.preset_angle = angle.to_radians();
        let failed = |e: String| ContinuationRun::failed(angle, e);
        let flutter = match eigen_flutter(&case, &self.linear) {
            Ok(f) => f,
            Err(e) => return Ok(failed(format!("no Hopf point: {e}"))),
        };
        if self.lattice {
            return self.run_lattice(
                case,
                angle,
                (flutter.flutter_speed, flutter.flutter_frequency),
                progress,
            );
        }
        let v_f = flutter.flutter_speed;
        let mut options = ContinuationOptions::default();
        options.branch.speeds = self.request.speeds.unwrap_or((0.5 * v_f, 2.0 * v_f));
        options.branch.step = self.request.step;
        options.branch.max_points = self.request.max_points;
        options.branch.max_pitch = case.max_pitch;
        options.steps_per_period = self.request.steps_per_period;
        let result =
            cont::continue_from_hopf(&case, v_f, flutter.flutter_frequency, &options, &mut |_| {});
        let c = match result {
            Ok(c) => c,
            Err(ContinuationError::Input(m)) => {
                return Err(ContinuationFailure::Input(InputError::from(m)));
            }
            Err(ContinuationError::Interrupted) => return Err(ContinuationFailure::Interrupted),
            Err(e) => return Ok(failed(e.to_string())),
        };
        let critical = self.resolved.file.aero.lesp_critical;
        let w_alpha = 2.0 / (case.aero.elements as f64 * c.hopf.speed);
        let first_side = c.branches[0]
            .points
            .get(1)
            .map(|p| (p.reduced_velocity - c.hopf.speed) * c.hopf.crossing_rate)
            .unwrap_or(0.0);
        let supercritical = c.hopf.is_supercritical();
        let hopf = HopfRow {
            reduced_velocity: c.hopf.speed,
            frequency: c.hopf.frequency,
            lyapunov_coefficient: Some(c.hopf.lyapunov),
            character: if supercritical {
                "supercritical"
            } else {
                "subcritical"
            },
            crossing_rate: c.hopf.crossing_rate / w_alpha,
            branch_agrees: (first_side > 0.0) == supercritical,
        };
        let mut orbits = Vec::new();
        let mut events = Vec::new();
        for (k, b) in c.branches.iter().enumerate() {
            orbits.extend(b.points.iter().map(|p| wagner_row(k, p, critical)));
            events.extend(b.events.iter().map(|e| event_row(k, e)));
        }
        Ok(ContinuationRun {
            preset_angle_deg: angle,
            character: hopf.character,
            hopf: Some(hopf),
            branches: c.branches.iter().map(branch_row).collect(),
            orbits,
            events,
            amplitude_discretisation_error: c.discretisation_error.0,
            error: None,
            notes: Vec::new(),
        })
    }
}

fn branch_row(b: &Branch) -> BranchRow {
    BranchRow {
        period_multiple: b.period_multiple,
        points: b.points.len(),
        stop: b.stop.clone(),
    }
}

/// What an orbit's row is made of, in either model.
struct OrbitSource<'a> {
    branch: usize,
    reduced_velocity: f64,
    period: f64,
    frequency: f64,
    measures: &'a OrbitMeasures,
    multipliers: Option<&'a Multipliers>,
    /// The multipliers' own uncertainty beyond the trivial one's error (0
    /// for an exact monodromy matrix).
    estimate_uncertainty: f64,
    /// A trivial multiplier's error from which the stability is never
    /// settled (the estimate has not found the orbit's own direction).
    trivial_limit: f64,
    closure: f64,
    arclength: f64,
}

/// The row of an orbit: its measures, its multipliers (uncertainty: the
/// trivial one's error plus the estimate's), and its envelope against
/// `aero.lesp_critical` = `critical`.
fn orbit_row(s: OrbitSource, critical: f64) -> OrbitRow {
    let m = s.measures;
    let (multipliers, largest, trivial, uncertainty, certain) = match s.multipliers {
        Some(mu) => {
            let t = (mu.trivial - 1.0).norm();
            let u = t + s.estimate_uncertainty;
            (
                mu.others.iter().map(|z| [z.re, z.im]).collect(),
                mu.others.first().map(|z| z.norm()).unwrap_or(0.0),
                t,
                u,
                t < s.trivial_limit && mu.others.first().is_none_or(|z| (z.norm() - 1.0).abs() > u),
            )
        }
        None => (Vec::new(), f64::NAN, f64::NAN, f64::NAN, false),
    };
    OrbitRow {
        branch: s.branch,
        reduced_velocity: s.reduced_velocity,
        period: s.period,
        frequency: s.frequency,
        pitch_amplitude: m.pitch_amplitude,
        pitch_mean: m.pitch_mean,
        plunge_amplitude_over_b: m.plunge_amplitude_over_b,
        plunge_mean_over_b: m.plunge_mean_over_b,
        cl_amplitude: m.cl_amplitude,
        cm_amplitude: m.cm_amplitude,
        flap_amplitude: m.flap_amplitude,
        flap_mean: m.flap_mean,
        stable: largest < 1.0,
        multipliers,
        max_multiplier_modulus: largest,
        trivial_multiplier_error: trivial,
        multiplier_uncertainty: uncertainty,
        stability_certain: certain,
        closure: s.closure,
        lesp_max: m.lesp_max,
        attached_flow_valid: m.lesp_max <= critical,
        arclength: s.arclength,
        errors: None,
    }
}

/// The row of an orbit of the Wagner model's branch `branch`.
fn wagner_row(branch: usize, p: &BranchPoint, critical: f64) -> OrbitRow {
    orbit_row(
        OrbitSource {
            branch,
            reduced_velocity: p.reduced_velocity,
            period: p.period,
            frequency: p.frequency,
            measures: &p.measures,
            multipliers: Some(&p.multipliers),
            estimate_uncertainty: 0.0,
            trivial_limit: f64::INFINITY,
            closure: 0.0,
            arclength: p.arclength,
        },
        critical,
    )
}

fn event_row(branch: usize, e: &BranchEvent) -> EventRow {
    let uncertainty = e.bracket + e.discretisation_error.unwrap_or(f64::INFINITY);
    EventRow {
        kind: e.kind.name(),
        branch,
        reduced_velocity: e.reduced_velocity,
        speed_uncertainty: uncertainty,
        located: uncertainty < EVENT_TOLERANCE,
        pitch_amplitude: e.pitch_amplitude,
        frequency: e.frequency,
        multiplier: [e.multiplier.re, e.multiplier.im],
        torus_frequency: e.torus_frequency,
    }
}
