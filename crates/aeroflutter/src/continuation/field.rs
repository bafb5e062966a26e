//! The coupled right-hand side of a section in a model whose states are
//! all integrated (the Wagner model) as an autonomous vector field
//! `y' = F(y; V)` of the reduced velocity: what the continuation of its
//! periodic orbits shoots on.

use super::ContinuationError;
use crate::Case;
use crate::aero::{AerodynamicModel, Linearisation, Loads, Pose};
use crate::coupling::{self, SECTION_STATES};
use crate::structure::Structure;

/// The vector field of `case`'s section and model at one reduced velocity
/// (time in `l / U`, lengths in element lengths, as the integrator's).
#[derive(Debug, Clone)]
pub struct VectorField {
    case: Case,
    model: Box<dyn AerodynamicModel>,
    structure: Structure,
    dim: usize,
}

impl VectorField {
    /// The field of `case` at its reduced velocity. The model must be one
    /// whose states are all integrated with the section (the Wagner
    /// model), and the flow autonomous (no gust).
    pub fn new(case: &Case) -> Result<Self, ContinuationError> {
        if case.aero_info().linearisation != Linearisation::ContinuousStates {
            return Err(ContinuationError::Input(
                "aero.model: collocation of periodic orbits needs a model whose states are \
                 all integrated (aero.model = \"wagner\")"
                    .into(),
            ));
        }
        if case.gust.is_active() {
            return Err(ContinuationError::Input(
                "gust.shape: periodic orbits need an autonomous flow; set gust.shape = \"none\""
                    .into(),
            ));
        }
        if case.springs.pitch_freeplay > 0.0 {
            return Err(ContinuationError::Input(
                "structure.pitch_freeplay_deg: Newton's method needs a smooth vector field; \
                 continuation does not take freeplay (use bifurcation)"
                    .into(),
            ));
        }
        if case.springs.flap_freeplay > 0.0 {
            return Err(ContinuationError::Input(
                "flap.freeplay_deg: Newton's method needs a smooth vector field; continuation \
                 does not take freeplay (use bifurcation)"
                    .into(),
            ));
        }
        let model = case.build_model(Pose::default());
        let structure = case.structure(case.reduced_velocity);
        let dim = coupling::StateLayout::of(&structure, &*model).len();
        Ok(Self {
            structure,
            case: case.clone(),
            model,
            dim,
        })
    }

    /// Number of states: the section's (four, or six with a free flap:
    /// the coordinates, then their rates), the model's, the harvester's.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The index of a free flap's deflection in the state (`None` without
    /// one).
    pub fn flap_index(&self) -> Option<usize> {
        (self.structure.dof() == 3).then_some(2)
    }

    /// The case.
    pub fn case(&self) -> &Case {
        &self.case
    }

    /// The reduced velocity the field is at.
    pub fn speed(&self) -> f64 {
        self.structure.reduced_velocity
    }

    /// Moves the field to reduced velocity `speed`.
    pub fn set_speed(&mut self, speed: f64) {
        self.structure.reduced_velocity = speed;
    }

    /// The pitch natural frequency `w_alpha` in units of `U / l` at the
    /// field's speed: `2 / (Nel V)`.
    pub fn pitch_frequency(&self) -> f64 {
        2.0 / (self.case.aero.elements as f64 * self.speed())
    }

    /// `F(y)` into `f`; returns the loads.
    pub fn rates(&mut self, y: &[f64], f: &mut [f64]) -> Loads {
        coupling::rates(&mut *self.model, &self.structure, 0.0, y, f)
    }

    /// The leading-edge suction parameter `A0` of the last evaluation.
    pub fn leading_edge_suction(&self) -> f64 {
        self.model.leading_edge_suction().unwrap_or(0.0)
    }

    /// The static equilibrium at the field's speed as a state (the model's
    /// states steady, the harvester discharged); `None` past divergence.
    pub fn equilibrium(&mut self) -> Option<Vec<f64>> {
        let speed = self.speed();
        if self.case.section.flap.is_some() {
            let rest = crate::equilibrium::chain_equilibrium(&*self.model, &self.case, speed)?;
            let layout = coupling::StateLayout::of(&self.structure, &*self.model);
            let mut y = coupling::StateLayout::of_section(&self.structure).section_vector(&rest);
            let section = layout.section();
            y.resize(self.dim, 0.0);
            let pose = self.structure.pose(&rest);
            self.model
                .settle(&pose, &mut y[section..section + layout.model]);
            return Some(y);
        }
        let (h, alpha) = crate::equilibrium::model_equilibrium(&*self.model, &self.case, speed)?;
        let mut y = vec![0.0; self.dim];
        y[0] = h;
        y[1] = alpha;
        let aero = self.model.state_names().len();
        let pose = Pose {
            h,
            theta: self.case.preset_angle + alpha,
            h_dot: 0.0,
            alpha_dot: 0.0,
            ..Pose::default()
        };
        self.model
            .settle(&pose, &mut y[SECTION_STATES..SECTION_STATES + aero]);
        Some(y)
    }

    /// The Jacobian `dF/dy` at `y`, row-major, by central differences.
    pub fn jacobian(&mut self, y: &[f64]) -> Vec<f64> {
        let n = self.dim;
        let mut j = vec![0.0; n * n];
        let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
        let mut x = y.to_vec();
        for k in 0..n {
            let step = 1e-6 * y[k].abs().max(1e-2);
            x[k] = y[k] + step;
            self.rates(&x, &mut fp);
            x[k] = y[k] - step;
            self.rates(&x, &mut fm);
            x[k] = y[k];
            for i in 0..n {
                j[i * n + k] = (fp[i] - fm[i]) / (2.0 * step);
            }
        }
        j
    }
}
