//! The driver: the caller calls [`Simulation::step`] and records what it
//! needs; the simulation owns no loop and writes nothing.
//!
//! A step of the free response (docs/method.md section 5): Hamming's
//! predictor-corrector advances `(h, alpha, h_dot, alpha_dot)`, each
//! evaluation solving the circulations and loads of its trial state with
//! the wake as it stands; the accepted state's vortex is then shed and the
//! wake convected. The flow starts from rest at `tau = 0`, so the initial
//! loads are zero and the first step carries the impulsive start.

use crate::aero::{self, AeroState, AerodynamicModel, Loads, Pose, Wake};
use crate::case::Case;
use crate::coupling::{self, FreeResponse, ModelStates, StateLayout};
use crate::equilibrium::{chain_equilibrium, model_equilibrium};
use crate::error::{InvalidParameter, InvalidParameters, SimulationError};
use crate::hamming::{Hamming, HammingState};
use crate::history::StepRecord;
use crate::structure::{State, Structure};

/// A running simulation of one case.
#[derive(Debug, Clone)]
pub struct Simulation {
    case: Case,
    /// The aerodynamic model ([`Case::build_model`]).
    model: Box<dyn AerodynamicModel>,
    structure: Structure,
    driver: Driver,
    /// The model's own states and their integrator while the motion is
    /// prescribed or held (`None` for a model without states, or once the
    /// section is free and they join its integrator).
    states: Option<Hamming>,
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
    /// The flow that persists between steps (the vortex lattice's wake and
    /// bound circulations; `None` for a model whose states are all
    /// integrated).
    #[cfg_attr(feature = "serde", serde(default))]
    pub aero: Option<AeroState>,
    /// The driver: `None` for prescribed motion; `Some((until, pose,
    /// release))` while held; the integrator state once free.
    pub holding: Option<(usize, Pose, State)>,
    /// The integrator, for the free response (the section's four states,
    /// then the model's).
    pub integrator: Option<HammingState>,
    /// The model's integrated states and their integrator while the motion
    /// is prescribed or held (`None` otherwise).
    #[cfg_attr(feature = "serde", serde(default))]
    pub aero_states: Option<HammingState>,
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
    /// The free response: the section's states, then the model's.
    Free(Box<Hamming>),
}

impl Simulation {
    /// Sets up a case, validating it first.
    pub fn new(case: Case) -> Result<Self, InvalidParameters> {
        Self::with_model(case, Case::build_model)
    }

    /// Sets up a case with the aerodynamic model that `build` makes for it
    /// (given the case and the pose it starts at) in place of the case's
    /// `aero.model`: how a new model is run before the case schema knows
    /// it.
    pub fn with_model(
        case: Case,
        build: impl Fn(&Case, Pose) -> Box<dyn AerodynamicModel>,
    ) -> Result<Self, InvalidParameters> {
        case.validate()?;
        let resolution = crate::resolution::check(&case);
        if !resolution.errors.is_empty() {
            return Err(InvalidParameters(resolution.errors));
        }
        let structure = case.structure(case.reduced_velocity);
        let prescribed = case.prescribed_pose(0.0);
        // The flow starts at tau = 0 with no circulation: a model's own
        // states are zero (the sudden start), and so are the loads.
        let (pose, state, release) = match prescribed {
            Some(pose) => (pose, structure.state_of(&pose), None),
            None => {
                let rest = if case.about_equilibrium {
                    let model = build(&case, Pose::default());
                    let found = if case.section.flap.is_some() {
                        chain_equilibrium(&*model, &case, case.reduced_velocity)
                    } else {
                        model_equilibrium(&*model, &case, case.reduced_velocity).map(|(h, a)| {
                            State {
                                h,
                                alpha: a,
                                ..State::default()
                            }
                        })
                    };
                    found.ok_or_else(|| {
                        InvalidParameters(vec![InvalidParameter {
                            key: "initial.about_equilibrium",
                            value: "true".into(),
                            requirement: "the section has no static equilibrium at this speed \
                                          and preset angle (static divergence)"
                                .into(),
                        }])
                    })?
                } else {
                    State::default()
                };
                let release = State {
                    h: rest.h + case.initial.h,
                    alpha: rest.alpha + case.initial.alpha,
                    beta: rest.beta + case.initial.beta,
                    ..case.initial
                };
                if case.hold_steps > 0 {
                    let held = rest;
                    (structure.pose(&held), held, Some(release))
                } else {
                    (structure.pose(&release), release, Some(release))
                }
            }
        };
        let mut model = build(&case, pose);
        // The model's states, then the harvester's voltage (uncharged).
        let zeros = vec![0.0; model.state_names().len() + case.harvester.states()];
        let free = release.is_some() && case.hold_steps == 0;
        let driver = match release {
            None => Driver::Prescribed,
            Some(release) if case.hold_steps > 0 => Driver::Holding {
                until: case.hold_steps,
                pose,
                release,
            },
            Some(release) => Driver::Free(Box::new(start_free(
                &mut *model,
                &structure,
                &case,
                0.0,
                release,
                &zeros,
                (0.0, 0.0, 0.0, 0.0),
            ))),
        };
        let states = (!zeros.is_empty() && !free).then(|| {
            let mut f0 = zeros.clone();
            coupling::model_state_rates(&mut *model, &structure, 0.0, &pose, &zeros, &mut f0);
            Hamming::new(0.0, &zeros, &f0, case.aero.time_step, case.corrector)
        });
        let current = StepRecord {
            step: 0,
            time: 0.0,
            h: state.h,
            alpha: state.alpha,
            h_dot: state.h_dot,
            alpha_dot: state.alpha_dot,
            beta: state.beta,
            beta_dot: state.beta_dot,
            converged: true,
            lesp: model.leading_edge_suction().unwrap_or(f64::NAN),
            ..StepRecord::default()
        };
        Ok(Self {
            case,
            model,
            structure,
            release_step: match driver {
                Driver::Holding { until, .. } => until,
                _ => 0,
            },
            driver,
            states,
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

    /// The wake as of the latest step (empty for a model without one).
    pub fn wake(&self) -> &Wake {
        static EMPTY: Wake = Wake {
            x: Vec::new(),
            y: Vec::new(),
            gamma: Vec::new(),
            origin: Vec::new(),
            merged_moment: (0.0, 0.0),
        };
        self.model.lattice().map_or(&EMPTY, |a| a.wake())
    }

    /// The aerodynamic model.
    pub fn model(&self) -> &dyn AerodynamicModel {
        &*self.model
    }

    /// The vortex lattice (plate, wake, bound circulation), when the model
    /// is one.
    pub fn lattice(&self) -> Option<&aero::lattice::Aerodynamics> {
        self.model.lattice()
    }

    /// Replaces the wake (a restart from a saved wake, or a benchmark with
    /// a wake of chosen size). Kelvin's theorem then holds only if the new
    /// wake's circulation is minus the bound circulation. No effect on a
    /// model without a wake.
    pub fn replace_wake(&mut self, wake: Wake) {
        if let Some(lattice) = self.model.lattice_mut() {
            lattice.replace_wake(wake);
        }
    }

    /// The harvester's voltage now (0 without a harvester): the last
    /// component of whichever integrator carries it.
    fn voltage(&self) -> f64 {
        if !self.case.harvester.is_active() {
            return 0.0;
        }
        let state = match (&self.driver, &self.states) {
            (Driver::Free(h), _) => h.state(),
            (_, Some(h)) => h.state(),
            _ => &[],
        };
        state.last().copied().unwrap_or(0.0)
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
        let (state, iterations, converged, loads) = match &mut self.driver {
            Driver::Free(integrator) => {
                let mut sys = FreeResponse {
                    model: &mut *self.model,
                    structure: &self.structure,
                    step: n,
                    loads: Loads::default(),
                };
                let report = integrator.step(&mut sys)?;
                let loads = sys.loads;
                self.model.commit();
                (
                    StateLayout::of(&self.structure, &*self.model).state(integrator.state()),
                    report.iterations,
                    report.converged,
                    loads,
                )
            }
            Driver::Prescribed | Driver::Holding { .. } => {
                let motion = self.case.motion;
                let elements = self.case.aero.elements;
                let held = match &self.driver {
                    Driver::Holding { pose, .. } => Some(*pose),
                    _ => None,
                };
                let case = &self.case;
                let pose_at = |t: f64| {
                    held.unwrap_or_else(|| {
                        case.prescribed_pose(t)
                            .expect("prescribed motion has a pose")
                    })
                };
                let (iterations, converged) = match &mut self.states {
                    Some(states) => {
                        let mut sys = ModelStates {
                            model: &mut *self.model,
                            structure: &self.structure,
                            pose: pose_at,
                        };
                        let report = states.step(&mut sys)?;
                        (report.iterations, report.converged)
                    }
                    None => (0, true),
                };
                let pose = pose_at(t);
                let acc = match held {
                    Some(_) => (0.0, 0.0),
                    None => motion.accelerations(t, elements),
                };
                let z = self.states.as_ref().map_or(&[][..], |h| h.state());
                let mut rates = [0.0; crate::hamming::MAX_STATES];
                let r = coupling::model_state_rates(
                    &mut *self.model,
                    &self.structure,
                    t,
                    &pose,
                    z,
                    &mut rates[..z.len()],
                );
                self.model.commit();
                let loads = if self.case.section.flap.is_some() {
                    let flap = match held {
                        Some(_) => 0.0,
                        None => self.case.prescribed_flap_acceleration(t),
                    };
                    r.with_flap_accelerations([acc.0, acc.1, flap])
                } else {
                    r.with_accelerations(acc)
                };
                (self.structure.state_of(&pose), iterations, converged, loads)
            }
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
        let lesp = self.model.leading_edge_suction().unwrap_or(f64::NAN);
        let voltage = self.voltage();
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
            total_circulation: self.model.total_circulation(),
            lesp,
            cd: drag(loads.cn, lesp, self.case.preset_angle + state.alpha),
            voltage,
            power: self.case.harvester.power(voltage),
            gust_w: self.case.gust.at_leading_edge(t),
            beta: state.beta,
            beta_dot: state.beta_dot,
            ch: loads.ch,
        };
        self.check(&record)?;
        self.current = record;
        // Release after the last held step: the integrator starts from the
        // release state with the loads of that step.
        if let Driver::Holding { until, release, .. } = self.driver
            && n >= until
        {
            let z = self
                .states
                .take()
                .map(|h| h.state().to_vec())
                .unwrap_or_default();
            self.driver = Driver::Free(Box::new(start_free(
                &mut *self.model,
                &self.structure,
                &self.case,
                t,
                release,
                &z,
                (loads.cn, loads.cm, loads.cl, loads.ch),
            )));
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
        self.restart(self.current.state());
        Ok(())
    }

    /// Adds `(dh, dalpha)` to the current displacements (a kick, e.g. to
    /// leave an equilibrium during a continuation) and restarts the
    /// integrator there. Free motion only.
    pub fn perturb(&mut self, dh: f64, dalpha: f64) {
        let s = State {
            h: self.current.h + dh,
            alpha: self.current.alpha + dalpha,
            ..self.current.state()
        };
        self.current.h = s.h;
        self.current.alpha = s.alpha;
        self.restart(s);
    }

    fn restart(&mut self, s: State) {
        if let Driver::Free(h) = &self.driver {
            let section = StateLayout::of(&self.structure, &*self.model).section();
            let z = h.state()[section..].to_vec();
            let integrator = start_free(
                &mut *self.model,
                &self.structure,
                &self.case,
                self.current.time,
                s,
                &z,
                (
                    self.current.cn,
                    self.current.cm,
                    self.current.cl,
                    self.current.ch,
                ),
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
            aero: self.model.save(),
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
            aero_states: self.states.as_ref().map(Hamming::save),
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
        sim.model.restore(checkpoint.aero.as_ref()).map_err(bad)?;
        let layout = StateLayout::of(&sim.structure, &*sim.model);
        let dim = layout.len();
        sim.driver = match (&sim.driver, checkpoint.holding, &checkpoint.integrator) {
            (Driver::Prescribed, None, None) => Driver::Prescribed,
            (Driver::Prescribed, _, _) => return Err(bad("prescribed motion expected")),
            (_, Some((until, pose, release)), None) => Driver::Holding {
                until,
                pose,
                release,
            },
            (_, None, Some(h)) => Driver::Free(Box::new(
                Hamming::load(h, dim).ok_or_else(|| bad("integrator state"))?,
            )),
            _ => return Err(bad("inconsistent driver state")),
        };
        sim.states = match &checkpoint.aero_states {
            Some(states) => Some(
                Hamming::load(states, dim - layout.section())
                    .ok_or_else(|| bad("aerodynamic states"))?,
            ),
            None if matches!(sim.driver, Driver::Free(_)) => None,
            None => sim.states,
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
            ("beta", r.beta),
            ("beta_dot", r.beta_dot),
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
                    "|alpha| exceeds run.max_pitch_deg = {} degrees (raise it, up to 180, with --set run.max_pitch_deg=...)",
                    crate::numerics::degrees_shown(self.case.max_pitch)
                ),
            });
        }
        Ok(())
    }
}

/// The integrator of the free response starting at `(t0, s)` with model
/// states `z`, after the loads `(cn, cm, cl, ch)` of the last step
/// ([`coupling::start_derivative`]).
fn start_free(
    model: &mut dyn AerodynamicModel,
    structure: &Structure,
    case: &Case,
    t0: f64,
    s: State,
    z: &[f64],
    loads: (f64, f64, f64, f64),
) -> Hamming {
    let (y0, f0) = coupling::start_derivative(model, structure, t0, &s, z, loads);
    Hamming::new(t0, &y0, &f0, case.aero.time_step, case.corrector)
}

/// The drag coefficient (see [`StepRecord::cd`]): the normal force `cn`
/// resolved along the freestream less the leading-edge suction `2 pi
/// lesp^2` along the chord, at the incidence `theta`.
fn drag(cn: f64, lesp: f64, theta: f64) -> f64 {
    let (s, c) = theta.sin_cos();
    cn * s - 2.0 * std::f64::consts::PI * lesp * lesp * c
}
