//! Periodic orbits of the vortex lattice's discrete map by shooting.
//!
//! The lattice is a map from one step to the next, whose state is the
//! section's, Hamming's back values, the bound circulations and the free
//! wake. Two things stand in the way of a fixed point of `n` steps:
//!
//! - **The wake grows** by one vortex a step. Here it is cut to its newest
//!   `N` vortices at the end of each period, rounded up to whole periods
//!   (the dropped circulation kept in the Kelvin bookkeeping, as the
//!   far-wake truncation does), `N` the vortices of `L` chords of wake: a
//!   state of fixed size.
//! - **A rolled-up free wake has no periodic orbit.** At 20 elements the
//!   closure of the section's state over a period stalls between 5e-5 and
//!   2e-4 when every vortex moves freely (by the FMM or by direct
//!   summation alike): the wake's roll-up is not periodic. So only the
//!   newest `F` chords of the wake (`free_wake_chords`, 1.5) move freely;
//!   the older vortices move with the freestream alone
//!   ([`crate::aero::lattice::FarWake::Frozen`]), as the linearised wake
//!   does, and still induce on the plate and on the free ones. (With `F`
//!   = 3 the orbits past 0.6 rad at 20 elements stall again, with 4 and 5
//!   already at V = 2.21.) On the orbit the frozen wake is periodic in
//!   space: at the end of each period every vortex older than a period
//!   and `F` is set to the copy of the one a period younger, a wavelength
//!   downstream (Picard's substitution, the fixed point unchanged), and
//!   beyond the kept wake its continuation is added (rebuilt at the end of
//!   every period), `P` (`tail_periods`, 100) more copies of the oldest
//!   period each merged into one vortex per sign. Without the continuation
//!   the cut's error falls only as one over the kept length (pitch
//!   amplitude 0.3868, 0.3880, 0.3897, 0.3909 rad with 3, 4, 7, 14 periods
//!   kept at 20 elements, `F` = 3); with it 0.391982 and 0.391900 with 3
//!   and 7 (0.390210 and 0.390153 with `F` = 1.5). The frozen far wake's
//!   own effect: 0.3902 against 0.3977 rad for the `lco` command's march
//!   of the whole free wake (-1.9 %; -1.7 % at V = 2.90), which every
//!   orbit's error bar carries ([`crate::jobs::far_wake`]).
//! - **The time step is tied to the wake's spacing** (one vortex a step),
//!   so a periodic orbit of the map must last a whole number of steps: the
//!   period is fixed at `n` steps and the step `dtau` is an unknown that
//!   makes it close (the orbit's period is `n dtau`); `n` is chosen from
//!   the frequency of the orbit's guess.
//!
//! The fixed point is found by Newton-Picard iteration (Lust, Roose,
//! Spence & Champneys, SIAM J. Sci. Comput. 19, 1998): Newton's method on
//! four unknowns, the section's `(h, alpha, h')` at a pitch maximum
//! (`alpha' = 0`, the phase condition) and `dtau`, or with the pitch there
//! pinned, `(h, h', dtau, V)`; their Jacobian by differences of the period
//! map (four more periods an iteration); the rest of the state (Hamming's
//! back values, the circulations, the wake) by substitution from the
//! period just run, moved by its first-order response to the step of the
//! unknowns (the differences of the Jacobian's runs, whole states): without
//! that move the rest lags the section by a step, and the closure fell by
//! only 0.8 an iteration (40 iterations did not reach 1e-6 at V = 2.21, 20
//! elements; 12 with it). The iterates are then combined by Anderson's
//! method ([`LatticeShootingOptions::anderson`], `anderson.rs`), which
//! cancels the slowest modes the substitution leaves: 10 iterations there,
//! 10 instead of 14 at 10 elements. The corrector runs a fixed number of
//! iterations (one, Hamming's own scheme), so that the map is smooth. The
//! runs that do not depend on each other (the Jacobian's, the
//! multipliers') run side by side on the threads there are.
//!
//! **Why not Newton-Krylov on the whole state, and what the multipliers
//! are.** The free wake's vortex positions amplify perturbations strongly
//! (measured before the far wake was frozen):
//! at V = 2.21, 4 deg, 10 elements, a random perturbation of the wake's
//! positions grows 2.9e5 times over one period (the rolled-up clusters'
//! own motion), so differences of the whole state's period map are round-
//! off amplified past use (Arnoldi's Ritz values from them moved from 4.6
//! to 33 between steps of 1e-6 and 1e-8). The section's response to the
//! wake is mild (0.09 of it reaches the section), so the Floquet
//! multipliers are estimated from the section's return maps over 1 to `K`
//! periods (`multiplier_periods`, 3), the wake following the section's
//! perturbation as it would: the eigenvalues of `G_K G_{K-1}^{-1}`, `G_k =
//! d s(k T) / d s(0)`, the map from the perturbation after `K - 1` periods
//! to the one after `K`. The wake's response is missing from a perturbation
//! of the section alone and decays from period to period by the wake's own
//! multipliers, so the estimate converges geometrically in `K` (trivial
//! 1.044, 1.0093, 1.0024, 1.0009 for K = 1 to 4 at 20 elements, V = 2.21);
//! its change from `K - 1` is its uncertainty (`multipliers.rs`).

use super::ContinuationError;
use super::floquet::Multipliers;
use super::shooting::{OrbitMeasures, Sample};
use crate::Case;
use crate::StepRecord;
use crate::coupling::{ALPHA, ALPHA_DOT, H, H_DOT};
use crate::hamming::CorrectorOptions;
use crate::linear::eigen::lu_solve;
use crate::simulation::{Checkpoint, Simulation};
use num_complex::Complex64;
use state::{
    add_difference, continue_far_wake, cut_wake, repeat_far_wake, residual, section, section_scale,
    set_section, with_section,
};

mod anderson;
mod branch;
mod multipliers;
mod state;

pub use branch::{COARSE_START_MIN_ELEMENTS, LatticeBranch, LatticeBranchOptions};

/// Options of the lattice's shooting.
#[derive(Debug, Clone, PartialEq)]
pub struct LatticeShootingOptions {
    /// The wake kept at the end of each period, chords (`L`).
    pub wake_length_chords: f64,
    /// The newest part of the wake that moves freely, chords of travel
    /// (`F`); the rest is carried by the freestream (see the module).
    pub free_wake_chords: f64,
    /// Periods of the frozen wake's periodic continuation beyond the kept
    /// wake, each merged into a vortex per sign (`P`; 0: the wake cut).
    pub tail_periods: usize,
    /// Corrector iterations of every step (fixed: a smooth map). One, as
    /// in Hamming's own scheme: the orbit moves by 1.3e-8 (20
    /// elements) and 2e-7 (10 elements) of its amplitude from 20 iterations
    /// at V = 2.21, 4 deg, 1.3e-9 at V = 2.90, and a step costs about 0.8
    /// of one iterated to 1e-10.
    pub corrector_iterations: usize,
    /// Newton-Picard iterations at most.
    pub max_iterations: usize,
    /// Relative closure of the section's state over a period below which
    /// the orbit has converged.
    pub tolerance: f64,
    /// Periods of the section's return map for the multipliers (0: none).
    pub multiplier_periods: usize,
    /// Whether the march to the first cycle starts from the cycle at half
    /// the elements ([`LatticeShooting::march_to_cycle`]; from
    /// [`COARSE_START_MIN_ELEMENTS`] elements on).
    pub coarse_start: bool,
    /// Whether the iterates are combined by Anderson's method (the last
    /// [`ANDERSON_DEPTH`] + 1; see the module's notes): off, the error
    /// falls by about the largest non-trivial multiplier per iteration.
    pub anderson: bool,
}

/// Iterates the Anderson acceleration combines, beyond the newest.
pub const ANDERSON_DEPTH: usize = anderson::DEPTH;

impl LatticeShootingOptions {
    /// The wake vortices kept free, `free_wake_chords` at `elements`
    /// elements and steps of about `time_step`.
    pub fn free_vortices(&self, elements: usize, time_step: f64) -> usize {
        (self.free_wake_chords * elements as f64 / time_step).round() as usize
    }

    /// The far wake of the shooting: free for the newest
    /// `free_wake_chords`, frozen beyond.
    pub fn far_wake(&self, elements: usize, time_step: f64) -> crate::aero::lattice::FarWake {
        crate::aero::lattice::FarWake::Frozen {
            free_vortices: self.free_vortices(elements, time_step),
        }
    }
}

impl Default for LatticeShootingOptions {
    fn default() -> Self {
        Self {
            wake_length_chords: 30.0,
            free_wake_chords: 1.5,
            tail_periods: 100,
            corrector_iterations: 1,
            max_iterations: 40,
            tolerance: 1e-6,
            multiplier_periods: 3,
            coarse_start: true,
            anderson: true,
        }
    }
}

/// What is held fixed while the orbit is found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Pin {
    /// The reduced velocity (the case's or the guess's).
    Speed(f64),
    /// The pitch at the orbit's start (a maximum), radians: the speed is
    /// found (a branch parametrised by its amplitude).
    Pitch(f64),
}

/// A guess of an orbit: a free state near a pitch maximum, with its speed,
/// steps per period and time step.
#[derive(Debug, Clone, PartialEq)]
pub struct OrbitGuess {
    /// The state.
    pub state: Checkpoint,
    /// Reduced velocity.
    pub speed: f64,
    /// Steps per period.
    pub steps: usize,
    /// Time step.
    pub time_step: f64,
}

/// A periodic orbit of the lattice's map.
#[derive(Debug, Clone, PartialEq)]
pub struct LatticeOrbit {
    /// Reduced velocity.
    pub reduced_velocity: f64,
    /// Steps per period `n`.
    pub steps: usize,
    /// The time step `dtau` that closes the orbit (units of `l / U`).
    pub time_step: f64,
    /// Period over `1 / w_alpha`: `n dtau w_alpha`.
    pub period: f64,
    /// Frequency over `w_alpha`.
    pub frequency: f64,
    /// Amplitudes and means over the orbit.
    pub measures: OrbitMeasures,
    /// The multipliers from the section's return map (see the module),
    /// when computed.
    pub multipliers: Option<Multipliers>,
    /// Their uncertainty: the largest correction of the extrapolation from
    /// `K - 1` and `K` periods.
    pub multiplier_uncertainty: f64,
    /// Newton-Picard iterations taken.
    pub iterations: usize,
    /// Periods of the map run for this orbit.
    pub periods_run: f64,
    /// The relative closure of the section's state.
    pub closure: f64,
    /// Whether `closure` met the tolerance.
    pub converged: bool,
    /// The wake vortices kept, `N`.
    pub wake_vortices: usize,
    /// The far wake the orbit ran with (frozen beyond its newest vortices).
    pub far_wake: crate::aero::lattice::FarWake,
    /// The orbit as a guess for the next one.
    pub guess: OrbitGuess,
}

/// A chain of periods run by `LatticeShooting::chains`: the section after
/// each period, and the last state.
type Chain = (Vec<[f64; 4]>, Checkpoint);

/// The shooting problem of one case.
pub struct LatticeShooting {
    case: Case,
    options: LatticeShootingOptions,
    /// Wake vortices kept.
    wake_vortices: usize,
    /// Wake vortices kept free, the newest.
    free_vortices: usize,
    /// Steps run so far (cost).
    steps_run: usize,
    /// Steps run at half the elements for the march's start (cost).
    coarse_steps_run: usize,
}

impl LatticeShooting {
    /// The problem of `case` (the vortex lattice, a free response) with
    /// `options`, for orbits of about `time_step` (sets `N`).
    pub fn new(
        case: &Case,
        options: LatticeShootingOptions,
        time_step: f64,
    ) -> Result<Self, ContinuationError> {
        if case.aero_info().linearisation == crate::aero::Linearisation::ContinuousStates {
            return Err(ContinuationError::Input(
                "aero.model: lattice shooting is for aero.model = \"uvlm\"".into(),
            ));
        }
        let mut case = case.clone();
        case.aero.wake_length = 0.0;
        if case.aero.leading_edge != crate::aero::lattice::LeadingEdge::Attached {
            return Err(ContinuationError::Input(
                "aero.leading_edge: lattice shooting is for attached flow (\"attached\")".into(),
            ));
        }
        let per_chord = case.aero.elements as f64 / time_step;
        let wake_vortices = (options.wake_length_chords * per_chord).round() as usize;
        // The orbit's state is the wake the shooting keeps (cut to its own
        // length each period), free near the plate and frozen beyond: a
        // merge (a vortex joining a cell) is not differentiable, and a
        // rolled-up free wake has no periodic orbit (see the module).
        let free_vortices = options.free_vortices(case.aero.elements, time_step);
        case.aero.far_wake = crate::aero::lattice::FarWake::Frozen { free_vortices };
        case.corrector = CorrectorOptions {
            // Never met: every step runs the fixed number of iterations.
            tolerance: f64::MIN_POSITIVE,
            max_iterations: options.corrector_iterations,
        };
        case.fail_on_unconverged = false;
        case.steps = usize::MAX / 2;
        Ok(Self {
            case,
            options,
            wake_vortices,
            free_vortices,
            steps_run: 0,
            coarse_steps_run: 0,
        })
    }

    /// The wake vortices kept, `N`.
    pub fn wake_vortices(&self) -> usize {
        self.wake_vortices
    }

    /// Steps of the map run so far.
    pub fn steps_run(&self) -> usize {
        self.steps_run
    }

    /// Runs `steps` steps (a period) of size `dt` at speed `speed` from
    /// `start`, cutting the wake to its newest `N` vortices at the end and,
    /// if `periodic`, making its frozen part periodic (Newton-Picard's
    /// substitution: the fixed point is the same); the records of each step
    /// go to `records`.
    fn run(
        &mut self,
        start: &Checkpoint,
        period: (f64, f64, usize),
        periodic: bool,
        records: Option<&mut Vec<StepRecord>>,
    ) -> Result<Checkpoint, ContinuationError> {
        let end = self.period(start, period, periodic, records)?;
        self.steps_run += period.2;
        Ok(end)
    }

    /// Runs each of `starts` (states with their period) for `periods`
    /// periods, the chains side by side on the threads there are (they are
    /// independent: the same bits as one after the other): per chain the
    /// section after each period and the last state.
    fn chains(
        &mut self,
        starts: Vec<(Checkpoint, (f64, f64, usize))>,
        periods: usize,
        periodic: bool,
    ) -> Result<Vec<Chain>, ContinuationError> {
        use rayon::prelude::*;
        let this = &*self;
        let ends = starts
            .into_par_iter()
            .map(|(mut x, period)| {
                let mut images = Vec::with_capacity(periods);
                for _ in 0..periods {
                    x = this.period(&x, period, periodic, None)?;
                    images.push(section(&x));
                }
                Ok::<_, ContinuationError>((images, x, period.2 * periods))
            })
            .collect::<Result<Vec<_>, _>>()?;
        self.steps_run += ends.iter().map(|e| e.2).sum::<usize>();
        Ok(ends.into_iter().map(|(i, x, _)| (i, x)).collect())
    }

    /// One period of [`Self::run`], without counting its steps.
    fn period(
        &self,
        start: &Checkpoint,
        (dt, speed, steps): (f64, f64, usize),
        periodic: bool,
        mut records: Option<&mut Vec<StepRecord>>,
    ) -> Result<Checkpoint, ContinuationError> {
        let mut case = self.case.clone();
        case.aero.time_step = dt;
        case.reduced_velocity = speed;
        let mut cp = start.clone();
        cp.reduced_velocity = speed;
        if let Some(h) = cp.integrator.as_mut() {
            h.dt = dt;
            // The shooting's own corrector (a march's checkpoint carries
            // the march's).
            h.tolerance = case.corrector.tolerance;
            h.max_iterations = case.corrector.max_iterations;
        }
        let mut sim = Simulation::resume(case, &cp)
            .map_err(|e| ContinuationError::Numerical(e.to_string()))?;
        for _ in 0..steps {
            let r = sim.step().map_err(|e| match e {
                crate::SimulationError::Interrupted { .. } => ContinuationError::Interrupted,
                e => ContinuationError::Numerical(e.to_string()),
            })?;
            if let Some(out) = records.as_deref_mut() {
                out.push(r);
            }
        }
        cp = sim.checkpoint();
        if let Some(a) = cp.aero.as_mut() {
            // Whole periods kept, so that the cut leaves no net circulation
            // of the orbit's period behind.
            let kept = self.wake_vortices.div_ceil(steps) * steps;
            cut_wake(a, kept);
            let (u, _) = crate::aero::Inflow::UNIFORM.freestream;
            let shift = u * dt * steps as f64;
            if periodic {
                repeat_far_wake(a, steps, self.free_vortices, shift);
            }
            continue_far_wake(a, steps, self.options.tail_periods, shift);
        }
        Ok(cp)
    }

    /// The pitch over the last of `periods` whole periods of the map (the
    /// cut wake's time marching) from `guess` at its speed and step.
    pub fn march_periods(
        &mut self,
        guess: &OrbitGuess,
        periods: usize,
    ) -> Result<Vec<f64>, ContinuationError> {
        let mut x = guess.state.clone();
        let period = (guess.time_step, guess.speed, guess.steps);
        for _ in 1..periods {
            x = self.run(&x, period, false, None)?;
        }
        let mut records = Vec::with_capacity(guess.steps);
        self.run(&x, period, false, Some(&mut records))?;
        Ok(records.iter().map(|r| r.alpha).collect())
    }

    /// The orbit near `guess`, with `pin` held fixed.
    pub fn shoot(
        &mut self,
        guess: &OrbitGuess,
        pin: Pin,
    ) -> Result<LatticeOrbit, ContinuationError> {
        let steps = guess.steps;
        if self.wake_vortices < steps {
            return Err(ContinuationError::Input(format!(
                "--wake-length {}: the wake kept ({} vortices) is shorter than one period \
                 ({steps} steps); give at least {:.1} chords",
                self.options.wake_length_chords,
                self.wake_vortices,
                steps as f64 * guess.time_step / self.case.aero.elements as f64
            )));
        }
        let start_steps = self.steps_run;
        let mut x = guess.state.clone();
        if let Some(a) = x.aero.as_mut() {
            cut_wake(a, self.wake_vortices);
        }
        let (mut dt, mut speed) = (guess.time_step, guess.speed);
        set_section(&mut x, |s| {
            s[ALPHA_DOT] = 0.0;
            if let Pin::Pitch(a) = pin {
                s[ALPHA] = a;
            }
        });
        if let Pin::Speed(v) = pin {
            speed = v;
        }
        let scale = section_scale(&x);
        // Unknowns: indices into (h, alpha, h', dtau, V).
        let free: [usize; 4] = match pin {
            Pin::Speed(_) => [0, 1, 2, 3],
            Pin::Pitch(_) => [0, 2, 3, 4],
        };
        let unit = |k: usize| match k {
            3 => dt,
            4 => speed,
            k => scale[k],
        };
        let units: Vec<f64> = free.iter().map(|&k| unit(k)).collect();
        let mut iterations = 0;
        let mut closure = f64::INFINITY;
        let mut converged = false;
        let mut jacobian: Option<Vec<Complex64>> = None;
        let mut history = Vec::new();
        let mut refreshed = 0;
        // The Jacobian's runs as whole states: the base period's end, and
        // each unknown's perturbed end with its step.
        let mut response_base: Option<Checkpoint> = None;
        let mut responses: Vec<(Checkpoint, f64)> = Vec::new();
        let mut records = Vec::with_capacity(steps);
        let mut accelerate = anderson::Anderson::default();
        while iterations < self.options.max_iterations {
            iterations += 1;
            records.clear();
            let end = self.run(&x, (dt, speed, steps), true, Some(&mut records))?;
            let r = residual(&x, &end);
            closure = (0..4).map(|k| (r[k] / scale[k]).abs()).fold(0.0, f64::max);
            if closure < self.options.tolerance {
                converged = true;
                break;
            }
            let all = |x: &Checkpoint, dt: f64, speed: f64| {
                let s = section(x);
                [s[H], s[ALPHA], s[H_DOT], dt, speed]
            };
            let u0 = all(&x, dt, speed);
            // The Jacobian by differences at the start, then kept (a chord
            // method: each iteration one period), until the closure stalls.
            history.push(closure);
            let stalled = history.len() > 3 && closure > 0.5 * history[history.len() - 4];
            // A grown closure or a new Jacobian: the combination restarts.
            if history.len() > 1 && closure > history[history.len() - 2] {
                accelerate.reset();
            }
            if jacobian.is_none() || (stalled && refreshed + 3 < iterations) {
                refreshed = iterations;
                accelerate.reset();
                let mut a = vec![Complex64::new(0.0, 0.0); 16];
                responses.clear();
                response_base = Some(end.clone());
                let differences: Vec<f64> = units.iter().map(|u| 1e-6 * u).collect();
                let perturbed: Vec<_> = free
                    .iter()
                    .zip(&differences)
                    .map(|(&k, &step)| {
                        let mut u = u0;
                        u[k] += step;
                        (with_section(&x, &u), (u[3], u[4], steps))
                    })
                    .collect();
                let starts: Vec<Checkpoint> = perturbed.iter().map(|p| p.0.clone()).collect();
                let ends = self.chains(perturbed, 1, true)?;
                for (c, ((_, ep), xp)) in ends.into_iter().zip(&starts).enumerate() {
                    let step = differences[c];
                    let rp = residual(xp, &ep);
                    for i in 0..4 {
                        a[i * 4 + c] = ((rp[i] - r[i]) / step).into();
                    }
                    responses.push((ep, step));
                }
                jacobian = Some(a);
            }
            let mut a = jacobian.clone().expect("a Jacobian");
            let rhs: Vec<Complex64> = r.iter().map(|v| Complex64::from(-v)).collect();
            let du: Vec<f64> = lu_solve(&mut a, 4, &rhs).iter().map(|z| z.re).collect();
            let mut u = u0;
            for (c, &k) in free.iter().enumerate() {
                u[k] += du[c];
            }
            // Picard on the rest: the end state moved by the first-order
            // response of the period to the step of the unknowns (from the
            // Jacobian's runs), its section set to the new unknowns.
            let mut moved = end;
            if let Some(base) = &response_base {
                let before = moved.clone();
                for (c, (ep, step)) in responses.iter().enumerate() {
                    if !add_difference(&mut moved, base, ep, du[c] / step) {
                        moved = before;
                        break;
                    }
                }
            }
            if self.options.anderson {
                let f = std::array::from_fn(|c| du[c] / units[c]);
                (x, u) = accelerate.next(with_section(&moved, &u), u, f);
            } else {
                x = with_section(&moved, &u);
            }
            (dt, speed) = (u[3], u[4]);
            if !(dt.is_finite() && dt > 0.0 && speed.is_finite() && speed > 0.0) {
                return Err(ContinuationError::Numerical(
                    "the orbit's time step or speed left the positive numbers".into(),
                ));
            }
        }
        if !converged {
            // The records of the last unknowns, not of the iterate before.
            records.clear();
            self.run(&x, (dt, speed, steps), true, Some(&mut records))?;
        }
        let (multipliers, multiplier_uncertainty) = if self.options.multiplier_periods > 0 {
            let (m, u) = self.section_multipliers(&x, dt, speed, steps)?;
            (Some(m), u)
        } else {
            (None, f64::NAN)
        };
        let w_alpha = 2.0 / (self.case.aero.elements as f64 * speed);
        let period = steps as f64 * dt * w_alpha;
        let unit = 2.0 / self.case.aero.elements as f64;
        let samples: Vec<Sample> = records
            .iter()
            .enumerate()
            .map(|(k, r)| Sample {
                phase: k as f64 / steps as f64,
                h_over_b: r.h * unit,
                alpha: r.alpha,
                cl: r.cl,
                cm: r.cm,
                lesp: r.lesp,
                beta: self.case.section.flap.map(|_| r.beta),
            })
            .collect();
        Ok(LatticeOrbit {
            reduced_velocity: speed,
            steps,
            time_step: dt,
            period,
            frequency: 2.0 * std::f64::consts::PI / period,
            measures: OrbitMeasures::of(&samples),
            multipliers,
            multiplier_uncertainty,
            iterations,
            periods_run: (self.steps_run - start_steps) as f64 / steps as f64,
            closure,
            converged,
            wake_vortices: self.wake_vortices,
            far_wake: self.case.aero.far_wake,
            guess: OrbitGuess {
                state: x,
                speed,
                steps,
                time_step: dt,
            },
        })
    }

    /// The multipliers from the section's return map over `K` periods
    /// (`multiplier_periods`) and their uncertainty (see `multipliers.rs`).
    fn section_multipliers(
        &mut self,
        x: &Checkpoint,
        dt: f64,
        speed: f64,
        steps: usize,
    ) -> Result<(Multipliers, f64), ContinuationError> {
        let k_max = self.options.multiplier_periods;
        let scale = section_scale(x);
        // Differences of the section after 1..K periods: forward against
        // the orbit's own images (the frozen far wake makes the map smooth
        // enough), the orbit and its four perturbations side by side.
        let perturbation: [f64; 4] = std::array::from_fn(|j| 1e-5 * scale[j]);
        let mut starts = vec![(x.clone(), (dt, speed, steps))];
        for (j, &step) in perturbation.iter().enumerate() {
            let mut xp = x.clone();
            set_section(&mut xp, |s| s[j] += step);
            starts.push((xp, (dt, speed, steps)));
        }
        let chains = self.chains(starts, k_max, false)?;
        // The section's return maps over 1..K periods, `G_k = d s(kT) /
        // d s(0)`, in units of the scales (row-major).
        let identity = std::array::from_fn(|n| f64::from(n % 5 == 0));
        let maps: Vec<[f64; 16]> = std::iter::once(identity)
            .chain((0..k_max).map(|k| {
                let base = chains[0].0[k];
                std::array::from_fn(|n| {
                    let (i, j) = (n / 4, n % 4);
                    let image = chains[1 + j].0[k];
                    (image[i] - base[i]) / perturbation[j] * scale[j] / scale[i]
                })
            }))
            .collect();
        multipliers::ratio_estimate(&maps)
    }
}
