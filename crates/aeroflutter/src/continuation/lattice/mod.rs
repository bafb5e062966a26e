//! Periodic orbits of the vortex lattice's discrete map by shooting.
//!
//! The lattice is a map from one step to the next, whose state is the
//! section's, Hamming's back values, the bound circulations and the free
//! wake. Two things stand in the way of a fixed point of `n` steps:
//!
//! - **The wake grows** by one vortex a step. Here it is cut to its newest
//!   `N` vortices at the end of each period (the dropped circulation kept
//!   in the Kelvin bookkeeping, as the far-wake truncation does), `N` the
//!   vortices of `L` chords of wake: a state of fixed size, whose orbit is
//!   that of the section with a wake `L` to `L` plus one period long.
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
//! period just run. The corrector runs a fixed number of iterations, so
//! that the map is smooth.
//!
//! **Why not Newton-Krylov on the whole state, and what the multipliers
//! are.** The free wake's vortex positions amplify perturbations strongly:
//! at V = 2.21, 4 deg, 10 elements, a random perturbation of the wake's
//! positions grows 2.9e5 times over one period (the rolled-up clusters'
//! own motion), so differences of the whole state's period map are round-
//! off amplified past use (Arnoldi's Ritz values from them moved from 4.6
//! to 33 between steps of 1e-6 and 1e-8). The section's response to the
//! wake is mild (0.09 of it reaches the section), so the Floquet
//! multipliers are estimated from the section's return map over `K`
//! periods, the wake following the section's perturbation as it would:
//! the eigenvalues of `d s(K T) / d s(0)` to the power `1 / K`, which tend
//! to the dominant multipliers as `1 / K` (the wake's memory of the
//! perturbation is missing from the first periods), extrapolated from
//! `K - 1` and `K` by Richardson's rule; the extrapolation's correction is
//! their uncertainty.

use super::ContinuationError;
use super::floquet::Multipliers;
use super::hopf::eigen;
use super::shooting::{OrbitMeasures, Sample};
use crate::Case;
use crate::StepRecord;
use crate::coupling::{ALPHA, ALPHA_DOT, H, H_DOT};
use crate::hamming::CorrectorOptions;
use crate::linear::eigen::lu_solve;
use crate::simulation::{Checkpoint, Simulation};
use num_complex::Complex64;
use state::{cut_wake, residual, section, section_scale, set_section, with_section};

mod branch;
mod state;

pub use branch::{LatticeBranch, LatticeBranchOptions};

/// Options of the lattice's shooting.
#[derive(Debug, Clone, PartialEq)]
pub struct LatticeShootingOptions {
    /// The wake kept at the end of each period, chords (`L`).
    pub wake_length_chords: f64,
    /// Corrector iterations of every step (fixed: a smooth map).
    pub corrector_iterations: usize,
    /// Newton-Picard iterations at most.
    pub max_iterations: usize,
    /// Relative closure of the section's state over a period below which
    /// the orbit has converged.
    pub tolerance: f64,
    /// Periods of the section's return map for the multipliers (0: none).
    pub multiplier_periods: usize,
}

impl Default for LatticeShootingOptions {
    fn default() -> Self {
        Self {
            wake_length_chords: 30.0,
            corrector_iterations: 4,
            max_iterations: 40,
            tolerance: 1e-6,
            multiplier_periods: 3,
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
    /// The orbit as a guess for the next one.
    pub guess: OrbitGuess,
}

/// The shooting problem of one case.
pub struct LatticeShooting {
    case: Case,
    options: LatticeShootingOptions,
    /// Wake vortices kept.
    wake_vortices: usize,
    /// Steps run so far (cost).
    steps_run: usize,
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
        // The orbit's state is the wake the shooting keeps (cut to its own
        // length each period): every vortex of it moves freely, since a
        // merge (a vortex joining a cell) is not differentiable.
        case.aero.far_wake = crate::aero::lattice::FarWake::Free;
        case.corrector = CorrectorOptions {
            // Never met: every step runs the fixed number of iterations.
            tolerance: f64::MIN_POSITIVE,
            max_iterations: options.corrector_iterations,
        };
        case.fail_on_unconverged = false;
        case.steps = usize::MAX / 2;
        let wake_vortices =
            (options.wake_length_chords * case.aero.elements as f64 / time_step).round() as usize;
        Ok(Self {
            case,
            options,
            wake_vortices,
            steps_run: 0,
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

    /// Runs `steps` steps of size `dt` at speed `speed` from `start`,
    /// cutting the wake to its newest `N` vortices at the end; the records
    /// of each step go to `records`.
    fn run(
        &mut self,
        start: &Checkpoint,
        dt: f64,
        speed: f64,
        steps: usize,
        mut records: Option<&mut Vec<StepRecord>>,
    ) -> Result<Checkpoint, ContinuationError> {
        let mut case = self.case.clone();
        case.aero.time_step = dt;
        case.reduced_velocity = speed;
        let mut cp = start.clone();
        cp.reduced_velocity = speed;
        if let Some(h) = cp.integrator.as_mut() {
            h.dt = dt;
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
        self.steps_run += steps;
        cp = sim.checkpoint();
        if let Some(a) = cp.aero.as_mut() {
            cut_wake(a, self.wake_vortices);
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
        for _ in 1..periods {
            x = self.run(&x, guess.time_step, guess.speed, guess.steps, None)?;
        }
        let mut records = Vec::with_capacity(guess.steps);
        self.run(
            &x,
            guess.time_step,
            guess.speed,
            guess.steps,
            Some(&mut records),
        )?;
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
        while iterations < self.options.max_iterations {
            iterations += 1;
            let end = self.run(&x, dt, speed, steps, None)?;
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
            if jacobian.is_none() || (stalled && refreshed + 3 < iterations) {
                refreshed = iterations;
                let mut a = vec![Complex64::new(0.0, 0.0); 16];
                for (c, &k) in free.iter().enumerate() {
                    let step = 1e-6 * units[c];
                    let mut u = u0;
                    u[k] += step;
                    let xp = with_section(&x, &u);
                    let ep = self.run(&xp, u[3], u[4], steps, None)?;
                    let rp = residual(&xp, &ep);
                    for i in 0..4 {
                        a[i * 4 + c] = ((rp[i] - r[i]) / step).into();
                    }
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
            (dt, speed) = (u[3], u[4]);
            if !(dt.is_finite() && dt > 0.0 && speed.is_finite() && speed > 0.0) {
                return Err(ContinuationError::Numerical(
                    "the orbit's time step or speed left the positive numbers".into(),
                ));
            }
            // Picard on the rest: the end state, its section set to the new
            // unknowns.
            x = with_section(&end, &u);
        }
        let mut records = Vec::with_capacity(steps);
        self.run(&x, dt, speed, steps, Some(&mut records))?;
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
            guess: OrbitGuess {
                state: x,
                speed,
                steps,
                time_step: dt,
            },
        })
    }

    /// The multipliers from the section's return map over `K` periods
    /// (`multiplier_periods`), and their change from `K - 1`.
    fn section_multipliers(
        &mut self,
        x: &Checkpoint,
        dt: f64,
        speed: f64,
        steps: usize,
    ) -> Result<(Multipliers, f64), ContinuationError> {
        let k_max = self.options.multiplier_periods;
        let scale = section_scale(x);
        // Central differences of the section after 1..K periods.
        let mut images = vec![[[[0.0; 4]; 4]; 2]; k_max];
        for j in 0..4 {
            let step = 1e-5 * scale[j];
            for (side, sign) in [1.0, -1.0].iter().enumerate() {
                let mut xp = x.clone();
                set_section(&mut xp, |s| s[j] += sign * step);
                for image in &mut images {
                    xp = self.run(&xp, dt, speed, steps, None)?;
                    image[side][j] = section(&xp);
                }
            }
        }
        let mut results = Vec::new();
        for (k, img) in images.iter().enumerate() {
            let mut m = vec![0.0; 16];
            for j in 0..4 {
                let step = 1e-5 * scale[j];
                for i in 0..4 {
                    // Scaled: d s_i / d s_j in units of the scales.
                    m[i * 4 + j] =
                        (img[0][j][i] - img[1][j][i]) / (2.0 * step) * scale[j] / scale[i];
                }
            }
            let values = eigen(&m, 4).ok_or(ContinuationError::Numerical(
                "the section's multipliers did not converge".into(),
            ))?;
            let power = 1.0 / (k + 1) as f64;
            let roots: Vec<Complex64> = values
                .into_iter()
                .map(|(v, _)| {
                    if v.norm() == 0.0 {
                        v
                    } else {
                        Complex64::from_polar(v.norm().powf(power), v.arg() * power)
                    }
                })
                .collect();
            results.push(roots);
        }
        let to_multipliers = |roots: Vec<Complex64>| {
            Multipliers::from_values(roots).ok_or(ContinuationError::Numerical(
                "the section's return map has no multipliers".into(),
            ))
        };
        // The K-th roots approach the multipliers as 1 / K (the wake's
        // memory of the perturbation is left out of the first periods; the
        // trivial root went 1.051, 1.028, 1.019 for K = 1, 2, 3 at V = 2.21):
        // Richardson's extrapolation from K - 1 and K, `|mu_K| + (K - 1)
        // (|mu_K| - |mu_{K-1}|)`, its correction taken as the uncertainty.
        // Extrapolated in modulus, rank by rank (the trivial one apart), the
        // arguments kept from K periods.
        let last = to_multipliers(results.pop().expect("one period at least"))?;
        let (last, uncertainty) = match results.pop() {
            Some(prev) => {
                let prev = to_multipliers(prev)?;
                let k = k_max as f64;
                let extrapolate = |now: Complex64, before: Complex64| {
                    let r = now.norm() + (k - 1.0) * (now.norm() - before.norm());
                    (
                        Complex64::from_polar(r.max(0.0), now.arg()),
                        (r - now.norm()).abs(),
                    )
                };
                let (trivial, mut correction) = extrapolate(last.trivial, prev.trivial);
                let mut others = Vec::with_capacity(last.others.len());
                for (now, before) in last.others.iter().zip(&prev.others) {
                    let (mu, c) = extrapolate(*now, *before);
                    correction = correction.max(c);
                    others.push(mu);
                }
                others.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
                (
                    Multipliers {
                        trivial,
                        vectors: vec![Vec::new(); others.len()],
                        others,
                    },
                    correction,
                )
            }
            None => (last, f64::NAN),
        };
        Ok((last, uncertainty))
    }
}
