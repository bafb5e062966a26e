//! The aerodynamic models behind one seam ([`AerodynamicModel`]).
//!
//! A model is told the plate's kinematics **and the time** and returns the
//! loads; it may carry states that the integrator advances with the
//! section's (the Wagner model's lag states), and state of its own that
//! persists between steps (the vortex lattice's wake), which it accepts in
//! [`AerodynamicModel::commit`] and exposes for checkpoints. Everything it
//! sees of the flow that is not its own comes from [`inflow`]. The one
//! place that reads a case's `aero.model` and builds its model is
//! [`crate::Case::build_model`] (above this module: the models know
//! nothing of cases).
//!
//! Floors: [`inflow`] and the models ([`lattice`], [`indicial`]) import
//! nothing above them; the coupling with the structure
//! ([`crate::coupling`]), the equilibrium and the driver sit on top.

pub mod gust;
pub mod indicial;
pub mod inflow;
pub mod lattice;
pub mod turbulence;

pub use inflow::Inflow;
pub use lattice::{AeroState, Loads, Plate, Pose, Wake};

/// The loads of one evaluation, and how they change with the section's
/// accelerations (the apparent mass of a model that has it explicitly).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AeroLoads {
    /// The loads at zero accelerations (with an implicit apparent mass,
    /// as the vortex lattice's: the loads themselves).
    pub loads: Loads,
    /// `d(Cn, Cm, Cl) / d(h'', alpha'')` (accelerations in element lengths
    /// and radians per unit time squared), for a model whose loads depend
    /// on the accelerations explicitly; `None` otherwise.
    pub apparent_mass: Option<[[f64; 2]; 3]>,
    /// The same for a section with a flap: `d(Cn, Cm, Cl, Ch) / d(h'',
    /// alpha'', beta'')`, for a model whose loads depend on the
    /// accelerations explicitly; `None` otherwise.
    pub flap_apparent_mass: Option<[[f64; 3]; 4]>,
}

impl AeroLoads {
    /// The loads at accelerations `(h'', alpha'')`.
    pub fn with_accelerations(&self, acc: (f64, f64)) -> Loads {
        match self.apparent_mass {
            None => self.loads,
            Some(m) => {
                let row = |base: f64, r: [f64; 2]| base + r[0] * acc.0 + r[1] * acc.1;
                Loads {
                    cn: row(self.loads.cn, m[0]),
                    cm: row(self.loads.cm, m[1]),
                    cl: row(self.loads.cl, m[2]),
                    ch: self.loads.ch,
                }
            }
        }
    }
}

impl AeroLoads {
    /// The loads at the accelerations `acc` of `(h, alpha, beta)`: a flap's
    /// apparent mass when the model has one, else [`AeroLoads::with_accelerations`]
    /// of the first two.
    pub fn with_flap_accelerations(&self, acc: [f64; 3]) -> Loads {
        let Some(m) = self.flap_apparent_mass else {
            return self.with_accelerations((acc[0], acc[1]));
        };
        let row = |base: f64, r: [f64; 3]| base + r[0] * acc[0] + r[1] * acc[1] + r[2] * acc[2];
        Loads {
            cn: row(self.loads.cn, m[0]),
            cm: row(self.loads.cm, m[1]),
            cl: row(self.loads.cl, m[2]),
            ch: row(self.loads.ch, m[3]),
        }
    }
}

/// The steady loads of a model as functions of the twist `theta`, the
/// shape its static equilibrium is found under ([`crate::equilibrium`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SteadyLoads {
    /// A flat plate's: `Cn = k_n sin(theta) cos(theta)`, `Cm = k_m sin cos`.
    Plate((f64, f64)),
    /// A linear model's (thin-airfoil loads): `Cn = k_n theta`,
    /// `Cm = k_m theta`.
    Linear((f64, f64)),
}

/// How a model is linearised about its steady state (`crate::linear`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Linearisation {
    /// The vortex lattice's discrete map with the wake eliminated in the
    /// z-domain (`linear::model`, `linear::eigen`).
    DiscreteLattice,
    /// A model whose every state is integrated with the section and whose
    /// evaluation is pure: the Jacobian of the coupled right-hand side,
    /// continuous in time (`linear::continuous`).
    ContinuousStates,
}

/// What a model is and can do, for the analyses and the shells.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ModelInfo {
    /// A short name for figures and messages.
    pub label: &'static str,
    /// Whether it has a wake of vortices (wake figures, `wake.csv`, the
    /// far-wake truncation).
    pub has_wake: bool,
    /// Whether its answers depend on the element count beyond the length
    /// unit (a spatial discretisation with an error to estimate).
    pub discretised: bool,
    /// How it is linearised.
    pub linearisation: Linearisation,
}

/// An aerodynamic model: the loads on the plate for given kinematics at a
/// time, its own states, and what it is.
///
/// The driver calls [`evaluate`](Self::evaluate) once or more per step
/// (each corrector iteration, then the accepted state) and
/// [`commit`](Self::commit) once the step is accepted; the last evaluation
/// before a commit is always the accepted one.
pub trait AerodynamicModel: std::fmt::Debug + Send + Sync {
    /// What the model is.
    fn info(&self) -> ModelInfo;

    /// Names of the states the integrator carries for the model (after the
    /// section's four), in order; none by default.
    fn state_names(&self) -> &'static [&'static str] {
        &[]
    }

    /// Whether [`evaluate`](Self::evaluate) depends on its arguments only
    /// (no state of its own moves until a commit matters): then the
    /// integrator's first derivative after a release is evaluated, else the
    /// loads of the last accepted step are used.
    fn is_pure(&self) -> bool {
        false
    }

    /// The loads at time `t` (units of `l / U`) for the plate at `pose`,
    /// with the integrated states `states`; their rates go to `rates`.
    fn evaluate(&mut self, t: f64, pose: &Pose, states: &[f64], rates: &mut [f64]) -> AeroLoads;

    /// Accepts the last evaluation as the step's (sheds, convects).
    fn commit(&mut self);

    /// Puts the model in the steady flow about `pose` (at rest), writes
    /// the steady values of its integrated states to `states`, and returns
    /// the steady loads.
    fn settle(&mut self, pose: &Pose, states: &mut [f64]) -> Loads;

    /// The steady loads' shape, for the static equilibrium.
    fn steady_loads(&self) -> SteadyLoads;

    /// The steady loads' shape that the model's linearisation is taken
    /// about: [`steady_loads`](Self::steady_loads) unless its discrete
    /// steady state differs from the closed form by round-off (the vortex
    /// lattice's, from one solve).
    fn linear_steady_loads(&self) -> SteadyLoads {
        self.steady_loads()
    }

    /// The state that persists between steps, for a checkpoint (`None`
    /// for a model whose states are all integrated).
    fn save(&self) -> Option<AeroState> {
        None
    }

    /// Restores a saved state; `Err` says why it does not fit. A model
    /// that keeps no flow state ignores one saved beside it (checkpoints
    /// of the Wagner model written before the seam carried an unused
    /// lattice's).
    fn restore(&mut self, state: Option<&AeroState>) -> Result<(), &'static str> {
        let _ = state;
        Ok(())
    }

    /// The leading-edge suction parameter `A0` of the last evaluation
    /// (thin-aerofoil theory's coefficient of the leading-edge singularity,
    /// [`lattice::lesp`]); `None` for a model that does not know it.
    fn leading_edge_suction(&self) -> Option<f64> {
        None
    }

    /// Bound plus free circulation (Kelvin's theorem: zero); zero for a
    /// model without vortices.
    fn total_circulation(&self) -> f64 {
        0.0
    }

    /// The vortex lattice, for a model that is one (wake and plate views).
    fn lattice(&self) -> Option<&lattice::Aerodynamics> {
        None
    }

    /// The vortex lattice, mutably (replacing its wake).
    fn lattice_mut(&mut self) -> Option<&mut lattice::Aerodynamics> {
        None
    }

    /// How many hinges (flaps) the model can take: 0 (the straight plate
    /// only) unless it says more.
    fn max_hinges(&self) -> usize {
        0
    }

    /// A boxed copy.
    fn clone_box(&self) -> Box<dyn AerodynamicModel>;
}

impl Clone for Box<dyn AerodynamicModel> {
    fn clone(&self) -> Self {
        self.clone_box()
    }
}
