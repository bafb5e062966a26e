//! The plate at rest in a steady flow: with every wake vortex of zero
//! strength (the starting vortex far downstream), the bound circulations
//! `G0 = A^{-1} (-sin theta)`, the tangential flow `cos theta` at every bound
//! vortex and the loads `Cn = k_n sin(theta) cos(theta)`,
//! `Cm = k_m sin(theta) cos(theta)`; `k_n = 2 pi` and `k_m = pi (1 + 2a) / 2`
//! to round-off for the lumped-vortex plate (the plate has no leading-edge
//! suction, so its normal force is the lift's projection).

use super::{CirculationSolver, Plate};
use std::f64::consts::PI;

/// The steady flow about a plate at rest at one twist.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyFlow {
    /// Steady bound circulations `G0`, leading edge first.
    pub bound_circulation: Vec<f64>,
    /// Steady normal-force coefficient `Cn`.
    pub cn: f64,
    /// Steady moment coefficient about the elastic axis `Cm`.
    pub cm: f64,
    /// All the loads of a plate with a deflected flap (its lift and hinge
    /// moment with `Cn` and `Cm`; `None` for the straight plate, whose
    /// lift is `Cn cos(theta)`).
    pub loads: Option<super::Loads>,
}

impl SteadyFlow {
    /// The steady flow of `plate` at rest at twist `theta` (radians).
    pub fn at(solver: &CirculationSolver, plate: &Plate, theta: f64) -> Self {
        let n = plate.elements;
        let g = solver.apply_inverse(&vec![-theta.sin(); n]);
        let nf = n as f64;
        let c = theta.cos();
        let force: f64 = g.iter().map(|g| c * g).sum();
        let moment: f64 = g
            .iter()
            .zip(&plate.vortex_x)
            .map(|(g, x)| c * g * (plate.elastic_axis_x - x))
            .sum();
        Self {
            bound_circulation: g,
            cn: force / (0.5 * nf),
            cm: moment / (0.5 * nf * nf),
            loads: None,
        }
    }

    /// The steady flow of `plate` at rest at `pose`, its flap deflected by
    /// `pose.beta`, with `solver` built for that deflection
    /// ([`CirculationSolver::deflected`]): each element cancels the
    /// freestream's normal component `sin(theta_j)` and carries the
    /// pressure jump `cos(theta_j) G_j`.
    pub fn deflected(solver: &CirculationSolver, plate: &Plate, pose: &super::Pose) -> Self {
        let n = plate.elements;
        let thetas: Vec<f64> = (0..n).map(|j| plate.element_theta(pose, j)).collect();
        let rhs: Vec<f64> = thetas.iter().map(|t| -t.sin()).collect();
        let g = solver.apply_inverse(&rhs);
        let dp: Vec<f64> = g.iter().zip(&thetas).map(|(g, t)| t.cos() * g).collect();
        let loads = super::loads::chain_coefficients(&dp, plate, pose);
        Self {
            bound_circulation: g,
            cn: loads.cn,
            cm: loads.cm,
            loads: Some(loads),
        }
    }
}

/// The closed-form steady-load constants `(k_n, k_m) = (2 pi, pi (1 + 2a) / 2)`
/// of the lumped-vortex plate with its elastic axis at `a` semichords.
pub fn closed_form_factors(elastic_axis: f64) -> (f64, f64) {
    (2.0 * PI, 0.5 * PI * (1.0 + 2.0 * elastic_axis))
}

/// The discrete steady-load constants `(k_n, k_m)` of `plate`, from one
/// solve: `Cn = k_n sin(theta) cos(theta)`, `Cm = k_m sin cos`.
pub fn discrete_factors(solver: &CirculationSolver, plate: &Plate) -> (f64, f64) {
    let n = plate.elements;
    let g = solver.apply_inverse(&vec![-1.0; n]);
    let nf = n as f64;
    let total: f64 = g.iter().sum();
    let moment: f64 = g
        .iter()
        .zip(&plate.vortex_x)
        .map(|(g, x)| g * (plate.elastic_axis_x - x))
        .sum();
    (total / (0.5 * nf), moment / (0.5 * nf * nf))
}
