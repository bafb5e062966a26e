//! The vortex lattice behind the aerodynamic seam
//! ([`crate::aero::AerodynamicModel`]).

use super::{AeroState, Aerodynamics, INFO, Loads, Pose, steady};
use crate::aero::{AeroLoads, AerodynamicModel, ModelInfo, SteadyLoads};

impl AerodynamicModel for Aerodynamics {
    fn info(&self) -> ModelInfo {
        INFO
    }

    fn evaluate(&mut self, t: f64, pose: &Pose, _states: &[f64], _rates: &mut [f64]) -> AeroLoads {
        AeroLoads {
            loads: self.evaluate_at(t, pose),
            apparent_mass: None,
            flap_apparent_mass: None,
        }
    }

    fn commit(&mut self) {
        Aerodynamics::commit(self);
    }

    fn settle(&mut self, pose: &Pose, _states: &mut [f64]) -> Loads {
        self.settle_at(pose)
    }

    /// The lumped-vortex plate's steady loads in closed form: lift
    /// `2 pi sin(theta) cos(theta)` at the quarter chord (exact for any
    /// number of elements; `linear::reference` checks them against the
    /// discrete solve).
    fn steady_loads(&self) -> SteadyLoads {
        SteadyLoads::Plate(steady::closed_form_factors(self.elastic_axis))
    }

    /// The discrete plate's constants from one solve
    /// ([`steady::discrete_factors`]), as the linear model uses them.
    fn linear_steady_loads(&self) -> SteadyLoads {
        SteadyLoads::Plate(steady::discrete_factors(&self.solver, &self.plate))
    }

    fn save(&self) -> Option<AeroState> {
        Some(Aerodynamics::save(self))
    }

    fn restore(&mut self, state: Option<&AeroState>) -> Result<(), &'static str> {
        match state {
            Some(s) if self.load(s) => Ok(()),
            Some(_) => Err("a different number of elements"),
            None => Err("no flow state for the vortex lattice"),
        }
    }

    fn max_hinges(&self) -> usize {
        1
    }

    fn leading_edge_suction(&self) -> Option<f64> {
        Some(self.trial.lesp)
    }

    fn total_circulation(&self) -> f64 {
        Aerodynamics::total_circulation(self)
    }

    fn lattice(&self) -> Option<&Aerodynamics> {
        Some(self)
    }

    fn lattice_mut(&mut self) -> Option<&mut Aerodynamics> {
        Some(self)
    }

    fn clone_box(&self) -> Box<dyn AerodynamicModel> {
        Box::new(self.clone())
    }
}
