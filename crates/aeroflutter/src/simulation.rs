//! The driver: the caller calls [`Simulation::step`] and records what it
//! needs; the simulation owns no loop and writes nothing.
//!
//! A step of the free response (docs/method.md section 5): Hamming's
//! predictor-corrector advances `(h, alpha, h_dot, alpha_dot)`, each
//! evaluation solving the circulations and loads of its trial state with
//! the wake as it stands; the accepted state's vortex is then shed and the
//! wake convected. The flow starts from rest at `tau = 0`, so the initial
//! loads are zero and the first step carries the impulsive start.

use crate::analysis::equilibrium::case_equilibrium;
use crate::case::Case;
use crate::error::{InvalidParameter, InvalidParameters, SimulationError};
use crate::hamming::{Hamming, HammingState, OdeSystem};
use crate::history::StepRecord;
use crate::structure::{State, Structure};
use crate::uvlm::{AeroState, Aerodynamics, Pose, Wake};
use crate::wagner::Indicial;

/// A running simulation of one case.
#[derive(Debug, Clone)]
pub struct Simulation {
    case: Case,
    aero: Aerodynamics,
    structure: Structure,
    driver: Driver,
    /// The Wagner model's flow (`aero.model = "wagner"`); `None` with the
    /// vortex lattice, which then computes every load.
    indicial: Option<IndicialFlow>,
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
    /// The integrator, for the free response (six states with the Wagner
    /// model: the section's four and the two aerodynamic states).
    pub integrator: Option<HammingState>,
    /// The Wagner model's aerodynamic states and their integrator while
    /// the motion is prescribed or held (`None` otherwise).
    #[cfg_attr(feature = "serde", serde(default))]
    pub aero_states: Option<HammingState>,
}

/// The flow of the Wagner model: its two aerodynamic states are integrated
/// on their own while the motion is prescribed or held, and with the
/// section (in a six-state integrator) once it is free.
#[derive(Debug, Clone)]
struct IndicialFlow {
    model: Indicial,
    /// The states' own integrator (prescribed or held motion).
    states: Hamming<2>,
}

/// The Wagner model's states under a known motion.
struct IndicialStates<'a> {
    model: &'a Indicial,
    motion: crate::Motion,
    elements: usize,
    preset_angle: f64,
    /// A held pose (else the motion's).
    held: Option<Pose>,
}

impl IndicialStates<'_> {
    fn pose(&self, t: f64) -> Pose {
        self.held.unwrap_or_else(|| {
            self.motion
                .pose(t, self.elements, self.preset_angle)
                .expect("prescribed motion has a pose")
        })
    }
}

impl OdeSystem<2> for IndicialStates<'_> {
    type Error = SimulationError;

    fn derivative(&mut self, t: f64, z: &[f64; 2]) -> Result<[f64; 2], SimulationError> {
        let p = self.pose(t);
        let w = self.model.downwash(p.theta, p.h_dot, p.alpha_dot);
        Ok(self.model.state_rates(w, *z))
    }
}

/// The free response with the Wagner model: six states.
struct IndicialAeroelastic<'a> {
    model: &'a Indicial,
    structure: &'a Structure,
    step: usize,
}

/// Names of the integrated states: the section's four, then the Wagner
/// model's two aerodynamic states.
const STATE_NAMES: [&str; 6] = ["h", "alpha", "h_dot", "alpha_dot", "z1", "z2"];

/// A corrector's trial state `y` (named by [`STATE_NAMES`]) at step `step`
/// and time `t`, refused if any component is not finite.
fn finite_trial(y: &[f64], step: usize, t: f64) -> Result<(), SimulationError> {
    match y.iter().position(|v| !v.is_finite()) {
        Some(k) => Err(SimulationError::Diverged {
            step,
            time: t,
            quantity: STATE_NAMES[k],
            value: y[k],
            reason: "non-finite trial state in the corrector".into(),
        }),
        None => Ok(()),
    }
}

impl OdeSystem<6> for IndicialAeroelastic<'_> {
    type Error = SimulationError;

    fn derivative(&mut self, t: f64, y: &[f64; 6]) -> Result<[f64; 6], SimulationError> {
        finite_trial(y, self.step, t)?;
        Ok(self.model.rates(self.structure, y))
    }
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
    /// The free response with the Wagner model (the section's state and
    /// the two aerodynamic states).
    FreeIndicial(Box<Hamming<6>>),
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

impl OdeSystem<4> for Aeroelastic<'_> {
    type Error = SimulationError;

    fn derivative(&mut self, t: f64, y: &[f64; 4]) -> Result<[f64; 4], SimulationError> {
        finite_trial(y, self.step, t)?;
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
        let structure = Structure::of(&case, case.reduced_velocity);
        let prescribed = case.motion.pose(0.0, case.aero.elements, case.preset_angle);
        let (pose, state, driver) = match prescribed {
            Some(pose) => (pose, state_of(&pose, case.preset_angle), Driver::Prescribed),
            None => {
                let (h0, a0) = if case.about_equilibrium {
                    case_equilibrium(&case, case.reduced_velocity).ok_or_else(|| {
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
                } else if case.is_wagner() {
                    // The flow starts at tau = 0 with no circulation: the
                    // aerodynamic states are zero (the sudden start).
                    let model = Indicial::new(case.aero.elements, case.section.elastic_axis);
                    let integrator =
                        start_indicial(&model, &structure, &case, 0.0, release, [0.0; 2]);
                    (
                        pose_of(&release, case.preset_angle),
                        release,
                        Driver::FreeIndicial(Box::new(integrator)),
                    )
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
        let indicial = case.is_wagner().then(|| {
            let model = Indicial::new(case.aero.elements, case.section.elastic_axis);
            let w = model.downwash(pose.theta, pose.h_dot, pose.alpha_dot);
            let f0 = model.state_rates(w, [0.0; 2]);
            IndicialFlow {
                model,
                states: Hamming::new(0.0, [0.0; 2], f0, case.aero.time_step, case.corrector),
            }
        });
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
            indicial,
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
        let (state, iterations, converged, loads) = if let Some(flow) = &mut self.indicial {
            let motion = self.case.motion;
            let elements = self.case.aero.elements;
            match &mut self.driver {
                Driver::Prescribed | Driver::Holding { .. } => {
                    let held = match &self.driver {
                        Driver::Holding { pose, .. } => Some(*pose),
                        _ => None,
                    };
                    let mut sys = IndicialStates {
                        model: &flow.model,
                        motion,
                        elements,
                        preset_angle: preset,
                        held,
                    };
                    let report = flow.states.step(&mut sys)?;
                    let pose = sys.pose(t);
                    let state = state_of(&pose, preset);
                    let acc = match held {
                        Some(_) => (0.0, 0.0),
                        None => motion.accelerations(t, elements),
                    };
                    let e = flow
                        .model
                        .prescribed(pose.theta, &state, *flow.states.state(), acc);
                    (state, report.iterations, report.converged, e.loads())
                }
                Driver::FreeIndicial(integrator) => {
                    let mut sys = IndicialAeroelastic {
                        model: &flow.model,
                        structure: &self.structure,
                        step: n,
                    };
                    let report = integrator.step(&mut sys)?;
                    let y = *integrator.state();
                    let state = State::from_array([y[0], y[1], y[2], y[3]]);
                    let e = flow.model.derivative(&self.structure, &state, [y[4], y[5]]);
                    (state, report.iterations, report.converged, e.loads())
                }
                Driver::Free(_) => {
                    unreachable!("the vortex-lattice integrator with the Wagner model")
                }
            }
        } else {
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
                Driver::FreeIndicial(_) => unreachable!("the Wagner integrator without its model"),
            };
            let loads = self.aero.last_loads();
            self.aero.commit();
            (state, iterations, converged, loads)
        };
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
            total_circulation: if self.indicial.is_some() {
                0.0
            } else {
                self.aero.total_circulation()
            },
        };
        self.check(&record)?;
        self.current = record;
        // Release after the last held step: the integrator starts from the
        // release state with the loads of that step.
        if let Driver::Holding { until, release, .. } = self.driver
            && n >= until
        {
            self.driver = match &self.indicial {
                Some(flow) => Driver::FreeIndicial(Box::new(start_indicial(
                    &flow.model,
                    &self.structure,
                    &self.case,
                    t,
                    release,
                    *flow.states.state(),
                ))),
                None => Driver::Free(Box::new(start_integrator(
                    &self.structure,
                    &self.case,
                    t,
                    release,
                    loads.cn,
                    loads.cm,
                ))),
            };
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
        if let (Driver::FreeIndicial(h), Some(flow)) = (&self.driver, &self.indicial) {
            let y = h.state();
            let integrator = start_indicial(
                &flow.model,
                &self.structure,
                &self.case,
                self.current.time,
                s,
                [y[4], y[5]],
            );
            self.driver = Driver::FreeIndicial(Box::new(integrator));
            return;
        }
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
                Driver::FreeIndicial(h) => Some(h.save()),
                _ => None,
            },
            aero_states: match (&self.driver, &self.indicial) {
                (Driver::Prescribed | Driver::Holding { .. }, Some(flow)) => {
                    Some(flow.states.save())
                }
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
            (_, None, Some(h)) if sim.indicial.is_some() => Driver::FreeIndicial(Box::new(
                Hamming::load(h).ok_or_else(|| bad("integrator state"))?,
            )),
            (_, None, Some(h)) => Driver::Free(Box::new(
                Hamming::load(h).ok_or_else(|| bad("integrator state"))?,
            )),
            _ => return Err(bad("inconsistent driver state")),
        };
        if let (Some(flow), Some(states)) = (&mut sim.indicial, &checkpoint.aero_states) {
            flow.states = Hamming::load(states).ok_or_else(|| bad("aerodynamic states"))?;
        }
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

/// A six-state integrator of the Wagner model starting at `(t0, state)`
/// with aerodynamic states `z`.
fn start_indicial(
    model: &Indicial,
    structure: &Structure,
    case: &Case,
    t0: f64,
    s: State,
    z: [f64; 2],
) -> Hamming<6> {
    let y0 = [s.h, s.alpha, s.h_dot, s.alpha_dot, z[0], z[1]];
    let f0 = model.rates(structure, &y0);
    Hamming::new(t0, y0, f0, case.aero.time_step, case.corrector)
}

fn state_of(pose: &Pose, preset_angle: f64) -> State {
    State {
        h: pose.h,
        alpha: pose.theta - preset_angle,
        h_dot: pose.h_dot,
        alpha_dot: pose.alpha_dot,
    }
}
