//! The driver: the caller calls [`Simulation::step`] and records what it
//! needs; the simulation owns no loop and writes nothing.
//!
//! A step of the free response (docs/method.md section 5): Hamming's
//! predictor-corrector advances `(h, alpha, h_dot, alpha_dot)`, each
//! evaluation solving the circulations and loads of its trial state with
//! the wake as it stands; the accepted state's vortex is then shed and the
//! wake convected. The flow starts from rest at `tau = 0`, so the initial
//! loads are zero and the first step carries the impulsive start.

use crate::analysis::equilibrium::static_equilibrium;
use crate::case::Case;
use crate::error::{InvalidParameter, InvalidParameters, SimulationError};
use crate::hamming::{Hamming, HammingState, OdeSystem};
use crate::history::StepRecord;
use crate::structure::{State, Structure};
use crate::uvlm::{AeroState, Aerodynamics, Pose, Wake};

/// A running simulation of one case.
#[derive(Debug, Clone)]
pub struct Simulation {
    case: Case,
    aero: Aerodynamics,
    structure: Structure,
    driver: Driver,
    current: StepRecord,
    unconverged_steps: usize,
    release_step: usize,
    warnings: Vec<String>,
}

/// Everything a [`Simulation`] needs to continue exactly where it was
/// (with the same case): a checkpoint.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Checkpoint {
    /// The latest record.
    pub current: StepRecord,
    /// Unconverged steps so far.
    pub unconverged_steps: usize,
    /// Release step.
    pub release_step: usize,
    /// Reduced velocity in force (it may change during a continuation).
    pub reduced_velocity: f64,
    /// The flow.
    pub aero: AeroState,
    /// The driver: `None` for prescribed motion; `Some((until, pose,
    /// release))` while held; the integrator state once free.
    pub holding: Option<(usize, Pose, State)>,
    /// The integrator, for the free response.
    pub integrator: Option<HammingState>,
}

/// What moves the plate.
#[derive(Debug, Clone)]
enum Driver {
    /// A prescribed motion.
    Prescribed,
    /// Held at `pose` until step `until`, then released with `release`.
    Holding {
        until: usize,
        pose: Pose,
        release: State,
    },
    /// The free response.
    Free(Box<Hamming<4>>),
}

/// The aeroelastic right-hand side seen by the integrator.
struct Aeroelastic<'a> {
    aero: &'a mut Aerodynamics,
    structure: &'a Structure,
    step: usize,
}

fn pose_of(state: &State, preset_angle: f64) -> Pose {
    Pose {
        h: state.h,
        theta: preset_angle + state.alpha,
        h_dot: state.h_dot,
        alpha_dot: state.alpha_dot,
    }
}

const STATE_NAMES: [&str; 4] = ["h", "alpha", "h_dot", "alpha_dot"];

impl OdeSystem<4> for Aeroelastic<'_> {
    type Error = SimulationError;

    fn derivative(&mut self, t: f64, y: &[f64; 4]) -> Result<[f64; 4], SimulationError> {
        if let Some(k) = y.iter().position(|v| !v.is_finite()) {
            return Err(SimulationError::Diverged {
                step: self.step,
                time: t,
                quantity: STATE_NAMES[k],
                value: y[k],
                reason: "non-finite trial state in the corrector".into(),
            });
        }
        let state = State::from_array(*y);
        let loads = self
            .aero
            .evaluate(&pose_of(&state, self.structure.preset_angle));
        let (hdd, add) = self.structure.accelerations(&state, loads.cn, loads.cm);
        Ok([y[2], y[3], hdd, add])
    }
}

impl Simulation {
    /// Sets up a case, validating it first.
    pub fn new(case: Case) -> Result<Self, InvalidParameters> {
        case.validate()?;
        let resolution = crate::resolution::check(&case);
        if !resolution.errors.is_empty() {
            return Err(InvalidParameters(resolution.errors));
        }
        let structure = Structure {
            section: case.section,
            springs: case.springs,
            reduced_velocity: case.reduced_velocity,
            preset_angle: case.preset_angle,
            elements: case.aero.elements,
        };
        let prescribed = case.motion.pose(0.0, case.aero.elements, case.preset_angle);
        let (pose, state, driver) = match prescribed {
            Some(pose) => (pose, state_of(&pose, case.preset_angle), Driver::Prescribed),
            None => {
                let (h0, a0) = if case.about_equilibrium {
                    static_equilibrium(
                        &case.section,
                        &case.springs,
                        case.reduced_velocity,
                        case.preset_angle,
                        case.aero.elements,
                    )
                    .ok_or_else(|| {
                        InvalidParameters(vec![InvalidParameter {
                            key: "initial.about_equilibrium",
                            value: "true".into(),
                            requirement: "the section has no static equilibrium at this speed \
                                          and preset angle (static divergence)"
                                .into(),
                        }])
                    })?
                } else {
                    (0.0, 0.0)
                };
                let release = State {
                    h: h0 + case.initial.h,
                    alpha: a0 + case.initial.alpha,
                    ..case.initial
                };
                if case.hold_steps > 0 {
                    let held = State {
                        h: h0,
                        alpha: a0,
                        h_dot: 0.0,
                        alpha_dot: 0.0,
                    };
                    let pose = pose_of(&held, case.preset_angle);
                    let driver = Driver::Holding {
                        until: case.hold_steps,
                        pose,
                        release,
                    };
                    (pose, held, driver)
                } else {
                    // The fluid is at rest at tau = 0: no circulation, no loads.
                    let integrator = start_integrator(&structure, &case, 0.0, release, 0.0, 0.0);
                    (
                        pose_of(&release, case.preset_angle),
                        release,
                        Driver::Free(Box::new(integrator)),
                    )
                }
            }
        };
        let aero = Aerodynamics::new(case.aero, case.section.elastic_axis, pose);
        let current = StepRecord {
            step: 0,
            time: 0.0,
            h: state.h,
            alpha: state.alpha,
            h_dot: state.h_dot,
            alpha_dot: state.alpha_dot,
            converged: true,
            ..StepRecord::default()
        };
        Ok(Self {
            case,
            aero,
            structure,
            release_step: match driver {
                Driver::Holding { until, .. } => until,
                _ => 0,
            },
            driver,
            current,
            unconverged_steps: 0,
            warnings: resolution.warnings,
        })
    }

    /// Warnings about the case's resolution ([`crate::resolution`]), for
    /// the caller to show.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// The case being run.
    pub fn case(&self) -> &Case {
        &self.case
    }

    /// The latest record (step 0 before the first step).
    pub fn current(&self) -> &StepRecord {
        &self.current
    }

    /// The wake as of the latest step.
    pub fn wake(&self) -> &Wake {
        self.aero.wake()
    }

    /// The aerodynamic model (plate, wake, bound circulation).
    pub fn aerodynamics(&self) -> &Aerodynamics {
        &self.aero
    }

    /// Replaces the wake (a restart from a saved wake, or a benchmark with
    /// a wake of chosen size). Kelvin's theorem then holds only if the new
    /// wake's circulation is minus the bound circulation.
    pub fn replace_wake(&mut self, wake: Wake) {
        self.aero.replace_wake(wake);
    }

    /// Steps whose corrector did not meet its tolerance so far.
    pub fn unconverged_steps(&self) -> usize {
        self.unconverged_steps
    }

    /// Advances one time step and returns its record.
    pub fn step(&mut self) -> Result<StepRecord, SimulationError> {
        let n = self.current.step + 1;
        if crate::cancel::requested() {
            return Err(SimulationError::Interrupted { step: n });
        }
        let dt = self.case.aero.time_step;
        let t = n as f64 * dt;
        let preset = self.case.preset_angle;
        let (state, iterations, converged) = match &mut self.driver {
            Driver::Prescribed => {
                let pose = self
                    .case
                    .motion
                    .pose(t, self.case.aero.elements, preset)
                    .expect("prescribed motion has a pose");
                self.aero.evaluate(&pose);
                (state_of(&pose, preset), 0, true)
            }
            Driver::Holding { pose, .. } => {
                let pose = *pose;
                self.aero.evaluate(&pose);
                (state_of(&pose, preset), 0, true)
            }
            Driver::Free(integrator) => {
                let mut sys = Aeroelastic {
                    aero: &mut self.aero,
                    structure: &self.structure,
                    step: n,
                };
                let report = integrator.step(&mut sys)?;
                (
                    State::from_array(*integrator.state()),
                    report.iterations,
                    report.converged,
                )
            }
        };
        let loads = self.aero.last_loads();
        self.aero.commit();
        if !converged {
            self.unconverged_steps += 1;
            if self.case.fail_on_unconverged {
                return Err(SimulationError::CorrectorFailed {
                    step: n,
                    time: t,
                    iterations,
                });
            }
        }
        let record = StepRecord {
            step: n,
            time: t,
            h: state.h,
            alpha: state.alpha,
            h_dot: state.h_dot,
            alpha_dot: state.alpha_dot,
            cn: loads.cn,
            cm: loads.cm,
            cl: loads.cl,
            iterations,
            converged,
            total_circulation: self.aero.total_circulation(),
        };
        self.check(&record)?;
        self.current = record;
        // Release after the last held step: the integrator starts from the
        // release state with the loads of that step.
        if let Driver::Holding { until, release, .. } = self.driver
            && n >= until
        {
            let integrator =
                start_integrator(&self.structure, &self.case, t, release, loads.cn, loads.cm);
            self.driver = Driver::Free(Box::new(integrator));
        }
        Ok(record)
    }

    /// Changes the reduced velocity in the middle of a run (continuation
    /// along V): the integrator restarts from the current state, with the
    /// loads of the last step, through its start-up steps. Free motion only
    /// (a held plate takes the new speed at release).
    pub fn set_reduced_velocity(&mut self, reduced_velocity: f64) -> Result<(), InvalidParameters> {
        let mut c = self.case.clone();
        c.reduced_velocity = reduced_velocity;
        c.validate()?;
        self.case = c;
        self.structure.reduced_velocity = reduced_velocity;
        self.restart(State {
            h: self.current.h,
            alpha: self.current.alpha,
            h_dot: self.current.h_dot,
            alpha_dot: self.current.alpha_dot,
        });
        Ok(())
    }

    /// Adds `(dh, dalpha)` to the current displacements (a kick, e.g. to
    /// leave an equilibrium during a continuation) and restarts the
    /// integrator there. Free motion only.
    pub fn perturb(&mut self, dh: f64, dalpha: f64) {
        let s = State {
            h: self.current.h + dh,
            alpha: self.current.alpha + dalpha,
            h_dot: self.current.h_dot,
            alpha_dot: self.current.alpha_dot,
        };
        self.current.h = s.h;
        self.current.alpha = s.alpha;
        self.restart(s);
    }

    fn restart(&mut self, s: State) {
        if let Driver::Free(_) = self.driver {
            let integrator = start_integrator(
                &self.structure,
                &self.case,
                self.current.time,
                s,
                self.current.cn,
                self.current.cm,
            );
            self.driver = Driver::Free(Box::new(integrator));
        }
    }

    /// A checkpoint of the run.
    pub fn checkpoint(&self) -> Checkpoint {
        Checkpoint {
            current: self.current,
            unconverged_steps: self.unconverged_steps,
            release_step: self.release_step,
            reduced_velocity: self.case.reduced_velocity,
            aero: self.aero.save(),
            holding: match self.driver {
                Driver::Holding {
                    until,
                    pose,
                    release,
                } => Some((until, pose, release)),
                _ => None,
            },
            integrator: match &self.driver {
                Driver::Free(h) => Some(h.save()),
                _ => None,
            },
        }
    }

    /// Continues `case` from a checkpoint taken of a run of the same case.
    pub fn resume(case: Case, checkpoint: &Checkpoint) -> Result<Self, InvalidParameters> {
        let mut sim = Simulation::new(case)?;
        let bad = |why: &str| {
            InvalidParameters(vec![InvalidParameter {
                key: "checkpoint",
                value: "checkpoint.json".into(),
                requirement: format!("does not fit the case: {why}"),
            }])
        };
        if !sim.aero.load(&checkpoint.aero) {
            return Err(bad("a different number of elements"));
        }
        sim.driver = match (&sim.driver, checkpoint.holding, &checkpoint.integrator) {
            (Driver::Prescribed, None, None) => Driver::Prescribed,
            (Driver::Prescribed, _, _) => return Err(bad("prescribed motion expected")),
            (_, Some((until, pose, release)), None) => Driver::Holding {
                until,
                pose,
                release,
            },
            (_, None, Some(h)) => Driver::Free(Box::new(
                Hamming::load(h).ok_or_else(|| bad("integrator state"))?,
            )),
            _ => return Err(bad("inconsistent driver state")),
        };
        sim.current = checkpoint.current;
        sim.unconverged_steps = checkpoint.unconverged_steps;
        sim.release_step = checkpoint.release_step;
        sim.case.reduced_velocity = checkpoint.reduced_velocity;
        sim.structure.reduced_velocity = checkpoint.reduced_velocity;
        Ok(sim)
    }

    /// The step after which the plate is released (0 without a hold).
    pub fn release_step(&self) -> usize {
        self.release_step
    }

    fn check(&self, r: &StepRecord) -> Result<(), SimulationError> {
        let values = [
            ("h", r.h),
            ("alpha", r.alpha),
            ("h_dot", r.h_dot),
            ("alpha_dot", r.alpha_dot),
            ("cn", r.cn),
            ("cm", r.cm),
        ];
        for (quantity, value) in values {
            if !value.is_finite() {
                return Err(SimulationError::Diverged {
                    step: r.step,
                    time: r.time,
                    quantity,
                    value,
                    reason: "not finite".into(),
                });
            }
        }
        if r.alpha.abs() > self.case.max_pitch {
            return Err(SimulationError::Diverged {
                step: r.step,
                time: r.time,
                quantity: "alpha",
                value: r.alpha,
                reason: format!(
                    "|alpha| exceeds run.max_pitch_deg = {} degrees",
                    (self.case.max_pitch.to_degrees() * 1e9).round() / 1e9
                ),
            });
        }
        Ok(())
    }
}

/// A Hamming integrator starting at `(t0, state)` with the loads `(cn, cm)`.
fn start_integrator(
    structure: &Structure,
    case: &Case,
    t0: f64,
    s: State,
    cn: f64,
    cm: f64,
) -> Hamming<4> {
    let (hdd, add) = structure.accelerations(&s, cn, cm);
    let f0 = [s.h_dot, s.alpha_dot, hdd, add];
    Hamming::new(t0, s.to_array(), f0, case.aero.time_step, case.corrector)
}

fn state_of(pose: &Pose, preset_angle: f64) -> State {
    State {
        h: pose.h,
        alpha: pose.theta - preset_angle,
        h_dot: pose.h_dot,
        alpha_dot: pose.alpha_dot,
    }
}
