//! Sweeps as plans: a plan is a list of independent cases (a continuation
//! branch is one case that runs its speeds in order), and running case `i`
//! is a pure function of `(plan, i)`, so any scheduler (rayon here, a
//! cluster later) can run them.

use crate::analysis::lco::{
    BranchPoint, LimitCycle, LimitCycleSystem, Observation, SettleOptions, continuation_from,
};
use crate::case::Case;
use crate::error::{InvalidParameters, SimulationError};
use crate::motion::Motion;
use crate::simulation::{Checkpoint, Simulation};

/// Direction of a continuation in speed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// Increasing speed.
    Up,
    /// Decreasing speed.
    Down,
}

/// One continuation branch: a preset angle and its speeds, in run order.
#[derive(Debug, Clone, PartialEq)]
pub struct Branch {
    /// Preset angle, radians.
    pub preset_angle: f64,
    /// Direction of the sweep.
    pub direction: Direction,
    /// Speeds in the order they are run.
    pub speeds: Vec<f64>,
}

/// A bifurcation sweep: the base case (section, discretisation, initial
/// perturbation), the branches, and the settling rules.
#[derive(Debug, Clone, PartialEq)]
pub struct BifurcationPlan {
    /// The base case; its speed and preset angle are overridden per branch.
    pub base: Case,
    /// The branches.
    pub branches: Vec<Branch>,
    /// Steady-state detection.
    pub settle: SettleOptions,
    /// Travel (semichords) at the static equilibrium before the first
    /// release of a branch (non-zero preset angles).
    pub hold_semichords: f64,
}

impl BifurcationPlan {
    /// Branches for every preset angle (degrees) and direction over `speeds`
    /// (sorted ascending).
    pub fn new(
        base: Case,
        preset_angles_deg: &[f64],
        speeds: &[f64],
        directions: &[Direction],
        settle: SettleOptions,
        hold_semichords: f64,
    ) -> Self {
        let mut up = speeds.to_vec();
        up.sort_by(f64::total_cmp);
        let mut branches = Vec::new();
        for &a in preset_angles_deg {
            for &d in directions {
                let mut s = up.clone();
                if d == Direction::Down {
                    s.reverse();
                }
                branches.push(Branch {
                    preset_angle: a.to_radians(),
                    direction: d,
                    speeds: s,
                });
            }
        }
        Self {
            base,
            branches,
            settle,
            hold_semichords,
        }
    }
}

/// The free response of a [`Simulation`] as a [`LimitCycleSystem`]: the
/// parameter is the reduced velocity; the kick is the case's initial
/// perturbation (0.5 degrees of pitch by default).
#[derive(Debug, Clone)]
pub struct Aeroelastic {
    /// The running simulation.
    pub simulation: Simulation,
    kick: (f64, f64),
}

impl Aeroelastic {
    /// A free response of `case` about its static equilibrium at its speed
    /// and preset angle, held for `hold_semichords` of travel first (none at
    /// zero preset angle); the hold is run here.
    pub fn start(case: &Case, hold_semichords: f64) -> Result<Self, SimulationError> {
        let (c, kick) = Self::prepared(case, hold_semichords);
        let mut simulation = Simulation::new(c).map_err(invalid)?;
        for _ in 0..simulation.release_step() {
            simulation.step()?;
        }
        Ok(Self { simulation, kick })
    }

    /// [`Aeroelastic::start`] continued from `checkpoint`, taken of such a
    /// system (bit for bit the system it was taken of).
    pub fn resume(
        case: &Case,
        hold_semichords: f64,
        checkpoint: &Checkpoint,
    ) -> Result<Self, SimulationError> {
        let (c, kick) = Self::prepared(case, hold_semichords);
        let simulation = Simulation::resume(c, checkpoint).map_err(invalid)?;
        Ok(Self { simulation, kick })
    }

    /// The case the system runs (free, about its equilibrium, held first,
    /// without end) and its kick.
    fn prepared(case: &Case, hold_semichords: f64) -> (Case, (f64, f64)) {
        let mut c = case.clone();
        c.motion = Motion::Free;
        c.about_equilibrium = true;
        c.hold_steps = if c.preset_angle == 0.0 {
            0
        } else {
            (hold_semichords * c.semichord() / c.aero.time_step).round() as usize
        };
        c.steps = usize::MAX;
        let kick = if c.initial.alpha == 0.0 && c.initial.h == 0.0 {
            (0.0, 0.5f64.to_radians())
        } else {
            (c.initial.h, c.initial.alpha)
        };
        (c, kick)
    }
}

fn invalid(e: InvalidParameters) -> SimulationError {
    SimulationError::Diverged {
        step: 0,
        time: 0.0,
        quantity: "case",
        value: f64::NAN,
        reason: e.to_string(),
    }
}

impl LimitCycleSystem for Aeroelastic {
    type Error = SimulationError;

    fn time_step(&self) -> f64 {
        self.simulation.case().aero.time_step
    }

    fn set_parameter(&mut self, value: f64) -> Result<(), SimulationError> {
        self.simulation.set_reduced_velocity(value).map_err(invalid)
    }

    fn advance(&mut self) -> Result<Observation, SimulationError> {
        let r = self.simulation.step()?;
        Ok(Observation {
            time: r.time,
            values: [r.h, r.alpha, r.h_dot, r.alpha_dot, r.cl, r.cm],
            lesp: r.lesp,
            voltage: r.voltage,
            power: r.power,
            flap: [r.beta, r.beta_dot, r.ch],
        })
    }

    fn has_flap(&self) -> bool {
        self.simulation
            .case()
            .section
            .flap
            .is_some_and(|f| f.motion == crate::section::FlapMotion::Free)
    }

    fn kick(&mut self) {
        self.simulation.perturb(self.kick.0, self.kick.1);
    }

    fn period_guess(&self) -> f64 {
        2.0 * std::f64::consts::PI / (0.8 * self.simulation.case().pitch_frequency())
    }
}

/// Runs branch `i` of `plan` (a pure function of the plan and the index).
pub fn run_branch(
    plan: &BifurcationPlan,
    i: usize,
    report: &mut dyn FnMut(&BranchPoint),
) -> Result<Vec<BranchPoint>, SimulationError> {
    run_branch_from(plan, i, None, &mut |p, _| report(p))
}

/// Where a branch left off: its finished points and the simulation's
/// checkpoint after the last of them.
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[derive(Debug, Clone)]
pub struct BranchProgress {
    /// The finished points, in the branch's order.
    pub points: Vec<BranchPoint>,
    /// The simulation after the last of them.
    pub checkpoint: Checkpoint,
}

/// [`run_branch`] resumed from `start` (the same points as an
/// uninterrupted run, to the bit: the simulation resumes from its
/// checkpoint), with `report` given the points so far and the checkpoint
/// after each new point.
pub fn run_branch_from(
    plan: &BifurcationPlan,
    i: usize,
    start: Option<BranchProgress>,
    report: &mut dyn FnMut(&BranchPoint, &dyn Fn() -> Checkpoint),
) -> Result<Vec<BranchPoint>, SimulationError> {
    let b = &plan.branches[i];
    let mut case = plan.base.clone();
    case.preset_angle = b.preset_angle;
    case.reduced_velocity = b.speeds[0];
    let (mut system, done) = match start {
        Some(s) if !s.points.is_empty() && s.points.len() <= b.speeds.len() => (
            Aeroelastic::resume(&case, plan.hold_semichords, &s.checkpoint)?,
            s.points,
        ),
        _ => (Aeroelastic::start(&case, plan.hold_semichords)?, Vec::new()),
    };
    continuation_from(
        &mut system,
        &b.speeds,
        &plan.settle,
        false,
        done,
        &mut |p, s: &Aeroelastic| report(p, &|| s.simulation.checkpoint()),
    )
}

/// One limit cycle of `case` at its speed: released from its static
/// equilibrium (held first at non-zero preset angles) and run until
/// settled. Returns the cycle and the system, ready to run on (for wake
/// snapshots over a cycle).
pub fn limit_cycle(
    case: &Case,
    settle_options: &SettleOptions,
    hold_semichords: f64,
) -> Result<(LimitCycle, Aeroelastic), SimulationError> {
    limit_cycle_into(case, settle_options, hold_semichords, &mut Vec::new())
}

/// [`limit_cycle`], recording the free run's observations into `record`
/// (what a failed run computed before it failed).
pub fn limit_cycle_into(
    case: &Case,
    settle_options: &SettleOptions,
    hold_semichords: f64,
    record: &mut Vec<crate::analysis::lco::Observation>,
) -> Result<(LimitCycle, Aeroelastic), SimulationError> {
    let mut system = Aeroelastic::start(case, hold_semichords)?;
    let cycle = crate::analysis::lco::settle_into(&mut system, settle_options, record)?;
    Ok((cycle, system))
}
