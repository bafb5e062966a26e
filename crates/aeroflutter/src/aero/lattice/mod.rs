//! The aerodynamics: a 2D nonlinear unsteady vortex-lattice method with a
//! free wake (docs/method.md section 4).
//!
//! One time level has two phases, following the predictor-corrector:
//! [`Aerodynamics::evaluate`] solves the circulations and loads for a trial
//! pose with the wake as it stands (it may be called many times per step),
//! and [`Aerodynamics::commit`] accepts the last evaluated pose: the new
//! vortex joins the wake, and every wake vortex is convected by the local
//! velocity (freestream + bound + wake) over one step, explicitly (Euler).
//!
//! The vortex core applies to every interaction that involves a wake vortex
//! (wake on wake, wake on the plate's control points and bound vortices,
//! bound vortices on the wake); the bound-on-control-point influences of the
//! lumped-vortex plate are singular, as the method intends.

pub mod amalgamate;
pub mod deflected;
mod dispatch;
pub mod fmm;
pub mod inverse;
pub mod kernel;
pub mod leading_edge;
pub mod lesp;
pub mod loads;
pub mod plate;
mod seam;
pub mod solve;
pub mod steady;
pub mod substeps;
pub mod team;
pub mod wake;

pub use amalgamate::{Amalgamation, CellSigns, FarWake};
pub use kernel::{CoreModel, Sources, VortexKernel};
pub use leading_edge::LeadingEdge;

use super::{Inflow, Linearisation, ModelInfo};

/// What the vortex lattice is.
pub const INFO: ModelInfo = ModelInfo {
    label: "UVLM",
    has_wake: true,
    discretised: true,
    linearisation: Linearisation::DiscreteLattice,
};
pub use loads::Loads;
pub use plate::{Plate, Pose};
pub use solve::CirculationSolver;
pub use substeps::{NearWake, NearWakeScheme};
pub use wake::{Origin, Wake};

/// How the wake's self-induction is summed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum WakeMethod {
    /// Direct summation below [`FMM_CROSSOVER`] vortices, the FMM above
    /// (direct always with the algebraic core, whose far field is not 1/r).
    Auto,
    /// Direct summation (vectorised, parallel).
    Direct,
    /// The fast multipole method ([`fmm`]).
    Fmm,
}

/// Wake size from which `Auto` uses the FMM (measured crossover with the
/// direct kernel, whole free-response steps on 2 threads: direct / FMM
/// 0.95 at 500 wake vortices, 1.9 at 1000; the 2000-step run of the
/// benchmarks' case is equally fast with 400, 600 or 800, 5 % slower with
/// 1000; `cargo bench -p aeroflutter --bench step`).
pub const FMM_CROSSOVER: usize = 600;

/// The disc about the plate in which the wake's field is prepared once per
/// step extends this fraction of the half-chord beyond the plate.
const REGION_MARGIN: f64 = 0.3;

/// How the unsteady term of the pressure jump, `d/dtau` of the potential
/// jump `sum_{k <= j} G_k`, is discretised ([`loads`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum LoadScheme {
    /// The paper's: the potential at the element's end,
    /// `sum_{k <= j} G_k`, differenced backwards over one step (first order
    /// in the element count).
    #[default]
    Paper,
    /// The potential averaged over the element, `sum_{k < j} G_k + G_j / 2`,
    /// and the second-order backward difference
    /// `(3 P[n+1] - 4 P[n] + P[n-1]) / (2 dtau)`: second order in the
    /// element count at `dtau = 1` (measured; see docs/performance.md).
    SecondOrder,
}

/// Parameters of the vortex-lattice discretisation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AeroParameters {
    /// Number of bound elements `Nel` along the chord.
    pub elements: usize,
    /// Time step `dtau`, in units of `l / U`.
    pub time_step: f64,
    /// Vortex core applied to interactions with wake vortices.
    pub core: VortexKernel,
    /// Where the new vortex is shed: this fraction of the trailing edge's
    /// last displacement relative to the fluid, behind the edge.
    pub shed_fraction: f64,
    /// Far-wake truncation: vortices farther than this many **chords**
    /// downstream of the trailing edge are dropped after each step (their
    /// circulation still counts in Kelvin's theorem). 0 keeps every vortex.
    pub wake_length: f64,
    /// Summation of the wake's self-induction.
    pub wake_method: WakeMethod,
    /// The far wake free, or merged beyond a distance ([`amalgamate`]).
    pub far_wake: FarWake,
    /// Expansion order of the FMM (relative precision about `3^-order`).
    pub fmm_order: usize,
    /// Discretisation of the unsteady term of the loads.
    pub load_scheme: LoadScheme,
    /// Attached flow at the leading edge, or shedding by the LESP
    /// criterion ([`leading_edge`]).
    pub leading_edge: LeadingEdge,
    /// How the wake vortices near the plate move within a step
    /// ([`substeps`]; [`NearWake::PAPER`] is the paper's single Euler step).
    pub near_wake: NearWake,
}

/// The flow state that persists between steps (for checkpoints).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AeroState {
    /// The wake.
    pub wake: Wake,
    /// Bound circulations of the last accepted step.
    pub bound_circulation: Vec<f64>,
    /// Bound circulations of the step before (empty in checkpoints written
    /// before it was kept: taken equal to `bound_circulation`).
    #[cfg_attr(feature = "serde", serde(default))]
    pub previous_bound_circulation: Vec<f64>,
    /// Trailing edge at the last accepted step.
    pub trailing_edge: (f64, f64),
    /// Last accepted pose.
    pub pose: Pose,
    /// Circulation dropped by the far-wake truncation.
    pub removed_circulation: f64,
    /// Total circulation shed at the leading edge, at the last accepted
    /// step and the one before (zero in attached flow).
    #[cfg_attr(feature = "serde", serde(default))]
    pub leading_edge_shed: [f64; 2],
}

/// The solution for one trial pose.
#[derive(Debug, Clone, Default)]
struct Trial {
    /// Time of the evaluation.
    time: f64,
    pose: Pose,
    gamma: Vec<f64>,
    shed_x: f64,
    shed_y: f64,
    shed_gamma: f64,
    loads: Loads,
    /// The leading-edge suction parameter `A0` of this evaluation.
    lesp: f64,
    /// The leading-edge vortex of this evaluation, `(x, y, G)`, if one is
    /// shed.
    leading: Option<(f64, f64, f64)>,
}

/// The flow about the plate: bound vortices, free wake, and the solver.
#[derive(Debug, Clone)]
pub struct Aerodynamics {
    params: AeroParameters,
    /// The flow reaching the plate and the wake.
    inflow: Inflow,
    /// Elastic axis `a`, semichords aft of mid-chord.
    elastic_axis: f64,
    plate: Plate,
    solver: CirculationSolver,
    /// The flap angle `solver` was built for (the plate's influence on
    /// itself changes with it; 0: the straight plate).
    solver_beta: f64,
    /// The constant part of a flapped plate's system (`None` without a
    /// flap).
    deflected: Option<deflected::DeflectedSystem>,
    wake: Wake,
    /// Bound circulations at the last accepted step.
    gamma: Vec<f64>,
    /// Bound circulations of the step before.
    gamma_before: Vec<f64>,
    /// Trailing edge at the last accepted step.
    trailing_edge: (f64, f64),
    /// Pose at the last accepted step.
    pose: Pose,
    /// Circulation of the vortices dropped by the far-wake truncation.
    removed_circulation: f64,
    /// Total circulation shed at the leading edge up to the last accepted
    /// step (the potential jump at the edge, [`loads::pressure_jumps`]).
    leading_edge_shed: f64,
    /// The same one step before.
    leading_edge_shed_before: f64,
    trial: Trial,
    evaluated: bool,
    /// Multipole tree of the wake as it stands (built when the wake method
    /// calls for it; derived data, rebuilt from the wake after a restore).
    tree: Option<fmm::WakeTree>,
    // Scratch buffers, reused every evaluation.
    tx: Vec<f64>,
    ty: Vec<f64>,
    tu: Vec<f64>,
    tv: Vec<f64>,
    rhs: Vec<f64>,
    column: Vec<f64>,
    /// The leading-edge vortex's unit normal influence at the control
    /// points.
    column_le: Vec<f64>,
    qt: Vec<f64>,
    dp: Vec<f64>,
    wu: Vec<f64>,
    wv: Vec<f64>,
    /// Bound vortices at the committed pose, then the vortices just shed
    /// (trailing edge, then leading edge).
    bx: Vec<f64>,
    by: Vec<f64>,
    bg: Vec<f64>,
    /// Quadrature weights of the leading-edge suction integral.
    lesp_weights: Vec<f64>,
}

impl Aerodynamics {
    /// A plate at rest in a fluid at rest, about to start at `pose`, with
    /// its elastic axis at `elastic_axis` semichords aft of mid-chord.
    pub fn new(params: AeroParameters, elastic_axis: f64, pose: Pose) -> Self {
        Self::with_inflow(params, elastic_axis, pose, Inflow::UNIFORM)
    }

    /// [`Aerodynamics::new`] in the flow `inflow`.
    pub fn with_inflow(
        params: AeroParameters,
        elastic_axis: f64,
        pose: Pose,
        inflow: Inflow,
    ) -> Self {
        let plate = Plate::new(params.elements, elastic_axis);
        Self::with_plate(params, elastic_axis, plate, pose, inflow)
    }

    /// [`Aerodynamics::with_inflow`] for `plate` (a plate with a flap,
    /// its elastic axis at `elastic_axis` semichords aft of mid-chord).
    pub fn with_plate(
        params: AeroParameters,
        elastic_axis: f64,
        plate: Plate,
        pose: Pose,
        inflow: Inflow,
    ) -> Self {
        let n = params.elements;
        let trailing_edge = plate.trailing_edge(&pose);
        Self {
            params,
            inflow,
            elastic_axis,
            solver: CirculationSolver::new(n),
            solver_beta: 0.0,
            deflected: plate
                .has_flap()
                .then(|| deflected::DeflectedSystem::new(&plate)),
            plate,
            wake: Wake::default(),
            gamma: vec![0.0; n],
            gamma_before: vec![0.0; n],
            trailing_edge,
            pose,
            removed_circulation: 0.0,
            leading_edge_shed: 0.0,
            leading_edge_shed_before: 0.0,
            trial: Trial::default(),
            evaluated: false,
            tree: None,
            tx: vec![0.0; 2 * n],
            ty: vec![0.0; 2 * n],
            tu: vec![0.0; 2 * n],
            tv: vec![0.0; 2 * n],
            rhs: vec![0.0; n],
            column: vec![0.0; n],
            column_le: vec![0.0; n],
            qt: vec![0.0; n],
            dp: vec![0.0; n],
            wu: Vec::new(),
            wv: Vec::new(),
            bx: vec![0.0; n + 2],
            by: vec![0.0; n + 2],
            bg: vec![0.0; n + 2],
            lesp_weights: lesp::weights(n),
        }
    }

    /// The leading-edge suction parameter `A0` of the last evaluation
    /// ([`lesp`]).
    pub fn leading_edge_suction(&self) -> f64 {
        self.trial.lesp
    }

    /// The discretisation parameters.
    pub fn parameters(&self) -> &AeroParameters {
        &self.params
    }

    /// The plate.
    pub fn plate(&self) -> &Plate {
        &self.plate
    }

    /// The wake as of the last accepted step.
    pub fn wake(&self) -> &Wake {
        &self.wake
    }

    /// The state that persists between steps.
    pub fn save(&self) -> AeroState {
        AeroState {
            wake: self.wake.clone(),
            bound_circulation: self.gamma.clone(),
            previous_bound_circulation: self.gamma_before.clone(),
            trailing_edge: self.trailing_edge,
            pose: self.pose,
            removed_circulation: self.removed_circulation,
            leading_edge_shed: [self.leading_edge_shed, self.leading_edge_shed_before],
        }
    }

    /// Restores a saved state (`false` if it does not fit this plate).
    pub fn load(&mut self, s: &AeroState) -> bool {
        if s.bound_circulation.len() != self.params.elements {
            return false;
        }
        self.wake = s.wake.clone();
        self.gamma = s.bound_circulation.clone();
        self.gamma_before = if s.previous_bound_circulation.len() == self.params.elements {
            s.previous_bound_circulation.clone()
        } else {
            s.bound_circulation.clone()
        };
        self.trailing_edge = s.trailing_edge;
        self.pose = s.pose;
        self.removed_circulation = s.removed_circulation;
        [self.leading_edge_shed, self.leading_edge_shed_before] = s.leading_edge_shed;
        self.evaluated = false;
        self.tree = None;
        true
    }

    /// Replaces the wake (see [`crate::Simulation::replace_wake`]).
    pub fn replace_wake(&mut self, wake: Wake) {
        self.wake = wake;
        self.tree = None;
    }

    /// Whether a wake of `m` vortices is summed by the multipole method.
    fn use_fmm(&self, m: usize) -> bool {
        m > 0
            && !matches!(self.params.far_wake, FarWake::Frozen { .. })
            && match self.params.wake_method {
                WakeMethod::Direct => false,
                WakeMethod::Fmm => true,
                WakeMethod::Auto => {
                    m >= FMM_CROSSOVER && self.params.core.model != CoreModel::Algebraic
                }
            }
    }

    /// Builds the multipole tree of the current wake if the wake method
    /// calls for one and it is not built yet.
    fn ensure_tree(&mut self) {
        if self.tree.is_none() && self.use_fmm(self.wake.len()) {
            // The wake is stored oldest first, along the sheet: grouped by
            // sequence while that is cheap, by position once the sheet has
            // rolled up (a limit cycle's clusters; see Grouping::Adaptive).
            // Leading-edge vortices interleave with the trailing edge's, so
            // a wake with any is grouped by position.
            let grouping = if self.wake.leading_edge_count() > 0 {
                fmm::Grouping::Space
            } else {
                fmm::Grouping::Adaptive
            };
            let options = fmm::FmmOptions {
                order: self.params.fmm_order,
                grouping,
                ..fmm::FmmOptions::default()
            };
            let mut tree = fmm::WakeTree::new(&self.params.core, self.wake.sources(), &options);
            // The plate's evaluations of this step: a disc about the
            // mid-chord of the last accepted pose, wider than the chord by
            // enough for one step's motion (a trial pose outside it is
            // evaluated by the tree's traversal instead).
            let half = 0.5 * self.plate.chord();
            let centre = self.plate.position(&self.pose, half);
            tree.prepare_region(centre, half + REGION_MARGIN * half.max(1.0));
            self.tree = Some(tree);
        }
    }

    /// Bound circulations of the last accepted step.
    pub fn bound_circulation(&self) -> &[f64] {
        &self.gamma
    }

    /// The last accepted pose.
    pub fn pose(&self) -> &Pose {
        &self.pose
    }

    /// Bound plus wake circulation, including the vortices dropped by the
    /// far-wake truncation (zero by Kelvin's theorem).
    pub fn total_circulation(&self) -> f64 {
        self.gamma.iter().sum::<f64>() + self.wake.total_circulation() + self.removed_circulation
    }

    /// Circulation of the vortices dropped by the far-wake truncation.
    pub fn removed_circulation(&self) -> f64 {
        self.removed_circulation
    }

    /// Solves the circulations for a trial `pose` one step after the last
    /// accepted one, with the current wake, and returns the loads (in a
    /// steady inflow, whatever the time; see [`Aerodynamics::evaluate_at`]).
    pub fn evaluate(&mut self, pose: &Pose) -> Loads {
        self.evaluate_at(0.0, pose)
    }

    /// Rebuilds the plate's own influence for the flap angle of `pose`
    /// when it differs from the one the solver has (a plate without a flap
    /// keeps the one built at the start).
    fn ensure_solver(&mut self, pose: &Pose) {
        if let Some(system) = &self.deflected
            && pose.beta != self.solver_beta
        {
            self.solver = system.solver(&self.plate, pose);
            self.solver_beta = pose.beta;
        }
    }

    /// Solves the circulations for a trial `pose` at time `t`, one step
    /// after the last accepted one, with the current wake, and returns the
    /// loads.
    pub fn evaluate_at(&mut self, t: f64, pose: &Pose) -> Loads {
        let n = self.params.elements;
        let dt = self.params.time_step;
        let kernel = self.params.core;
        self.ensure_solver(pose);
        // Targets: control points (0..n) then bound vortices (n..2n).
        self.ensure_tree();
        let plate = &self.plate;
        for j in 0..n {
            let (x, y) = plate.position(pose, plate.control_x[j]);
            self.tx[j] = x;
            self.ty[j] = y;
            let (x, y) = plate.position(pose, plate.vortex_x[j]);
            self.tx[n + j] = x;
            self.ty[n + j] = y;
        }
        self.tu.fill(0.0);
        self.tv.fill(0.0);
        match &self.tree {
            Some(tree) => tree.add_velocities(&self.tx, &self.ty, &mut self.tu, &mut self.tv),
            None => kernel.add_velocities(
                &self.tx,
                &self.ty,
                self.wake.sources(),
                &mut self.tu,
                &mut self.tv,
            ),
        }
        // The new vortex, on the trailing edge's path relative to the fluid.
        let (xe, ye) = plate.trailing_edge(pose);
        let f = self.params.shed_fraction;
        // (The fluid moves with the gust too when the wake does.)
        let (fu, fv) = self.inflow.wake_velocity(t, xe, ye);
        let shed_x = xe + f * (fu * dt - (xe - self.trailing_edge.0));
        let shed_y = ye + f * (fv * dt - (ye - self.trailing_edge.1));
        let main_normal = Plate::normal(pose);
        let (tx, ty) = Plate::tangent(pose);
        // The flap's elements (from `flap_start`) have their own frame.
        let flap_start = plate.flap_start;
        let (fs, fc) = (pose.theta + pose.beta).sin_cos();
        for i in 0..n {
            let (nx, ny) = if i < flap_start {
                main_normal
            } else {
                (fs, fc)
            };
            let body = plate.velocity(pose, plate.control_x[i]);
            let at = (self.tx[i], self.ty[i]);
            let induced = (self.tu[i], self.tv[i]);
            self.rhs[i] = -self.inflow.normal_wash(t, at, induced, body, (nx, ny));
            let (cu, cv) = kernel.unit_velocity(self.tx[i], self.ty[i], shed_x, shed_y);
            self.column[i] = cu * nx + cv * ny;
        }
        let kelvin = -(self.wake.total_circulation() + self.removed_circulation);
        let mut gamma = std::mem::take(&mut self.trial.gamma);
        gamma.resize(n, 0.0);
        let mut shed_gamma = self
            .solver
            .solve(&self.rhs, &self.column, kelvin, &mut gamma);
        // The normal flow the bound vortices cancel: the external one and
        // the new vortex's.
        let mut lesp = lesp::leading_edge_suction(
            (0..n).map(|i| -self.rhs[i] + self.column[i] * shed_gamma),
            &self.lesp_weights,
        );
        let mut leading = None;
        if let Some(target) = self.params.leading_edge.target(lesp)
            && let Some((gt, lev)) = self.shed_leading_edge(pose, target, kelvin, &mut gamma)
        {
            shed_gamma = gt;
            leading = Some(lev);
            lesp = target;
        }
        let plate = &self.plate;
        for j in 0..n {
            let (bx, by) = plate.velocity(pose, plate.vortex_x[j]);
            let (x, y) = (self.tx[n + j], self.ty[n + j]);
            let (cu, cv) = kernel.unit_velocity(x, y, shed_x, shed_y);
            let (fu, fv) = self.inflow.velocity(t, x, y);
            let mut u = fu + self.tu[n + j] + shed_gamma * cu - bx;
            let mut v = fv + self.tv[n + j] + shed_gamma * cv - by;
            if let Some((lx, ly, lg)) = leading {
                let (cu, cv) = kernel.unit_velocity(x, y, lx, ly);
                u += lg * cu;
                v += lg * cv;
            }
            self.qt[j] = if j < flap_start {
                u * tx + v * ty
            } else {
                u * fc - v * fs
            };
        }
        let shed_here = leading.map_or(0.0, |(_, _, g)| g);
        loads::pressure_jumps(
            self.params.load_scheme,
            &self.qt,
            [&gamma, &self.gamma, &self.gamma_before],
            [
                self.leading_edge_shed + shed_here,
                self.leading_edge_shed,
                self.leading_edge_shed_before,
            ],
            dt,
            &mut self.dp,
        );
        let loads = if plate.has_flap() {
            loads::chain_coefficients(&self.dp, plate, pose)
        } else {
            loads::coefficients(&self.dp, &plate.vortex_x, plate.elastic_axis_x, pose.theta)
        };
        self.trial = Trial {
            time: t,
            pose: *pose,
            gamma,
            shed_x,
            shed_y,
            shed_gamma,
            loads,
            lesp,
            leading,
        };
        self.evaluated = true;
        loads
    }

    /// Re-solves the circulations (into `gamma`) with a vortex shed at the
    /// leading edge that holds the suction parameter at `target`
    /// ([`leading_edge`]); returns the trailing-edge vortex's circulation
    /// and the leading-edge vortex `(x, y, G)`, or `None` if the system
    /// is singular (the attached solution then stands).
    fn shed_leading_edge(
        &mut self,
        pose: &Pose,
        target: f64,
        kelvin: f64,
        gamma: &mut [f64],
    ) -> Option<(f64, (f64, f64, f64))> {
        let n = self.params.elements;
        let (lx, ly) = leading_edge::placement(
            &self.plate,
            pose,
            &self.pose,
            &self.wake,
            target,
            self.params.shed_fraction,
            self.params.time_step,
        );
        let (nx, ny) = Plate::normal(pose);
        for i in 0..n {
            let (cu, cv) = self
                .params
                .core
                .unit_velocity(self.tx[i], self.ty[i], lx, ly);
            self.column_le[i] = cu * nx + cv * ny;
        }
        let (gt, gl) = self.solver.solve_with_leading_edge(
            &self.rhs,
            &self.column,
            &self.column_le,
            kelvin,
            &self.lesp_weights,
            target,
            gamma,
        )?;
        Some((gt, (lx, ly, gl)))
    }

    /// The leading-edge vortex shed by the last evaluation, `(x, y, G)`.
    pub fn leading_edge_vortex(&self) -> Option<(f64, f64, f64)> {
        self.trial.leading
    }

    /// Accepts the last evaluated pose: sheds its trailing-edge vortex into
    /// the wake and convects the wake over one step.
    ///
    /// # Panics
    /// If no pose was evaluated since the last commit.
    pub fn commit(&mut self) {
        assert!(self.evaluated, "commit() without evaluate()");
        self.evaluated = false;
        let n = self.params.elements;
        let dt = self.params.time_step;
        let kernel = self.params.core;
        // The tree (if any) holds the wake before the new vortex joins it.
        self.ensure_tree();
        let tree = self.tree.take();
        let trial = &self.trial;
        let old = self.wake.len();
        self.wake.push(trial.shed_x, trial.shed_y, trial.shed_gamma);
        if let Some((x, y, g)) = trial.leading {
            self.wake.push_leading_edge(x, y, g);
        }
        let m = self.wake.len();
        // The wake moves with the freestream and what the vortices induce.
        let (fu, fv) = self.inflow.freestream;
        self.wu.clear();
        self.wu.resize(m, fu);
        self.wv.clear();
        self.wv.resize(m, fv);
        if self.inflow.gust.is_active() && self.inflow.gust.convect_wake {
            self.inflow
                .gust
                .add_vertical(trial.time, &self.wake.x, &mut self.wv[..m]);
        }
        for j in 0..n {
            let (x, y) = self.plate.position(&trial.pose, self.plate.vortex_x[j]);
            self.bx[j] = x;
            self.by[j] = y;
        }
        self.bx[n] = trial.shed_x;
        self.by[n] = trial.shed_y;
        self.bg[..n].copy_from_slice(&trial.gamma);
        self.bg[n] = trial.shed_gamma;
        let shed = m - old;
        if let Some((x, y, g)) = trial.leading {
            self.bx[n + 1] = x;
            self.by[n + 1] = y;
            self.bg[n + 1] = g;
        }
        let bound = Sources {
            x: &self.bx[..n],
            y: &self.by[..n],
            gamma: &self.bg[..n],
        };
        let (wx, wy) = (&self.wake.x, &self.wake.y);
        let frozen = match self.params.far_wake {
            FarWake::Frozen { free_vortices } => m.saturating_sub(free_vortices),
            _ => 0,
        };
        match tree {
            // The old vortices move with the freestream alone; the free
            // ones with what every vortex induces (no tree: see use_fmm).
            _ if frozen > 0 => {
                let (old_x, free_x) = wx.split_at(frozen);
                let (old_y, free_y) = wy.split_at(frozen);
                let (old_g, free_g) = self.wake.gamma.split_at(frozen);
                let (fu, fv) = (&mut self.wu[frozen..], &mut self.wv[frozen..]);
                let still = Sources {
                    x: old_x,
                    y: old_y,
                    gamma: old_g,
                };
                kernel.add_velocities_over_targets(free_x, free_y, bound, fu, fv);
                kernel.add_velocities_over_targets(free_x, free_y, still, fu, fv);
                kernel.add_self_velocities(free_x, free_y, free_g, fu, fv);
            }
            Some(tree) => {
                // The old vortices: on one another by the multipole
                // method, with the bound vortices and the new one as one
                // more node of it.
                let others = Sources {
                    x: &self.bx[..n + shed],
                    y: &self.by[..n + shed],
                    gamma: &self.bg[..n + shed],
                };
                tree.add_self_velocities_with(others, &mut self.wu[..old], &mut self.wv[..old]);
                // The new vortex: the old ones on it by the tree, the bound
                // ones directly.
                let (nx, ny) = (&wx[old..], &wy[old..]);
                tree.add_velocities(nx, ny, &mut self.wu[old..], &mut self.wv[old..]);
                kernel.add_velocities_over_targets(
                    nx,
                    ny,
                    bound,
                    &mut self.wu[old..],
                    &mut self.wv[old..],
                );
                if shed > 1 {
                    // The two new vortices on each other.
                    kernel.add_self_velocities(
                        nx,
                        ny,
                        &self.wake.gamma[old..],
                        &mut self.wu[old..],
                        &mut self.wv[old..],
                    );
                }
            }
            None => {
                kernel.add_velocities_over_targets(wx, wy, bound, &mut self.wu, &mut self.wv);
                kernel.add_self_velocities(wx, wy, &self.wake.gamma, &mut self.wu, &mut self.wv);
            }
        }
        // With shedding, no vortex passes through the plate.
        let frames = (self.params.leading_edge != LeadingEdge::Attached).then(|| {
            (
                leading_edge::PlateFrame::of(&self.plate, &self.pose),
                leading_edge::PlateFrame::of(&self.plate, &trial.pose),
            )
        });
        // Near the plate in sub-steps when asked (shedding's default; [`substeps`]).
        let near_wake = self.params.near_wake;
        let mut in_substeps = Vec::new();
        if near_wake.is_substepped() {
            let frame = match &frames {
                Some((_, after)) => *after,
                None => leading_edge::PlateFrame::of(&self.plate, &trial.pose),
            };
            let margin = substeps::NEAR_CHORDS * self.plate.chord();
            let near: Vec<usize> = (frozen..m)
                .filter(|&k| frame.is_near((wx[k], wy[k]), margin))
                .collect();
            in_substeps = vec![false; m];
            for &k in &near {
                in_substeps[k] = true;
            }
            substeps::convect_near(
                &kernel,
                bound,
                frames.as_ref().map(|(a, b)| (a, b)),
                substeps::WakeAtStart {
                    x: &mut self.wake.x,
                    y: &mut self.wake.y,
                    gamma: &self.wake.gamma,
                    u: &self.wu,
                    v: &self.wv,
                },
                &near,
                old,
                dt,
                near_wake,
            );
        }
        for k in 0..m {
            if in_substeps.get(k).copied().unwrap_or(false) {
                continue;
            }
            let from = (self.wake.x[k], self.wake.y[k]);
            self.wake.x[k] += self.wu[k] * dt;
            self.wake.y[k] += self.wv[k] * dt;
            if let Some((old_frame, new_frame)) = &frames {
                let before = if k < old { old_frame } else { new_frame };
                let to = (self.wake.x[k], self.wake.y[k]);
                if let Some((x, y)) = leading_edge::crossing(before, new_frame, from, to) {
                    self.wake.x[k] = x;
                    self.wake.y[k] = y;
                }
            }
        }
        std::mem::swap(&mut self.gamma_before, &mut self.gamma);
        self.gamma.copy_from_slice(&trial.gamma);
        self.leading_edge_shed_before = self.leading_edge_shed;
        if let Some((_, _, g)) = trial.leading {
            self.leading_edge_shed += g;
        }
        self.trailing_edge = self.plate.trailing_edge(&trial.pose);
        self.pose = trial.pose;
        if self.params.wake_length > 0.0 {
            let limit = self.trailing_edge.0 + self.params.wake_length * n as f64;
            self.removed_circulation += self.wake.drop_beyond(limit);
        }
        if let FarWake::Amalgamate(a) = self.params.far_wake {
            a.apply(&mut self.wake, self.trailing_edge.0, n as f64);
        }
    }

    /// The loads of the last evaluation.
    pub fn last_loads(&self) -> Loads {
        self.trial.loads
    }

    /// Puts the plate at rest at `pose` in its steady flow: the steady
    /// bound circulation (the starting vortex taken to infinity, its
    /// circulation counted as truncated), no wake; returns the steady loads.
    pub fn settle_at(&mut self, pose: &Pose) -> Loads {
        let at_rest = Pose {
            h_dot: 0.0,
            alpha_dot: 0.0,
            beta_dot: 0.0,
            ..*pose
        };
        self.ensure_solver(pose);
        let steady = if self.plate.has_flap() {
            steady::SteadyFlow::deflected(&self.solver, &self.plate, pose)
        } else {
            steady::SteadyFlow::at(&self.solver, &self.plate, pose.theta)
        };
        let total: f64 = steady.bound_circulation.iter().sum();
        self.wake = Wake::default();
        self.tree = None;
        self.gamma.copy_from_slice(&steady.bound_circulation);
        self.gamma_before.copy_from_slice(&steady.bound_circulation);
        self.trailing_edge = self.plate.trailing_edge(&at_rest);
        self.pose = at_rest;
        self.removed_circulation = -total;
        self.leading_edge_shed = 0.0;
        self.leading_edge_shed_before = 0.0;
        self.evaluated = false;
        // The steady plate's A0: its uniform normal flow sin(theta).
        self.trial.lesp = pose.theta.sin();
        steady.loads.unwrap_or(Loads {
            cn: steady.cn,
            cm: steady.cm,
            cl: steady.cn * pose.theta.cos(),
            ch: 0.0,
        })
    }
}
