//! The reference state of the linear model: the plate at rest at its
//! static equilibrium, in the steady flow of the discrete model itself.
//!
//! With the plate at rest at twist `theta` and every wake vortex of zero
//! strength, the vortex-lattice system gives the bound circulations
//! `G0 = A^{-1} (-sin theta)` (no shed vortex: Kelvin is met with the
//! starting vortex far downstream), the tangential flow `cos theta` at every
//! bound vortex, and so the loads `Cn = k_n sin(theta) cos(theta)`,
//! `Cm = k_m sin(theta) cos(theta)` with constants `k_n`, `k_m` of the
//! discretisation (`k_n = 2 pi` and `k_m = pi (1 + 2a) / 2` to round-off for
//! the lumped-vortex plate). Note the factor `cos theta`: the plate carries
//! no leading-edge suction, so its normal force is the lift's projection.
//!
//! The zero-strength wake vortices are tracers: they leave the trailing
//! edge where the shedding rule puts them and drift with the freestream plus
//! the velocity the bound vortices induce, exactly as the nonlinear model
//! convects them.

use crate::aero::lattice::{CirculationSolver, Plate, Pose, VortexKernel};

/// The steady state of the discrete model at one speed and preset angle.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyState {
    /// The pose at rest: plunge `h` (element lengths), twist
    /// `theta = preset_angle + alpha` (radians), zero rates.
    pub pose: Pose,
    /// Static pitch `alpha` from the preset angle, radians.
    pub alpha: f64,
    /// Steady bound circulations `G0`, leading edge first.
    pub bound_circulation: Vec<f64>,
    /// Steady normal-force coefficient `Cn`.
    pub cn: f64,
    /// Steady moment coefficient about the elastic axis `Cm`.
    pub cm: f64,
}

/// The steady-load constants `(k_n, k_m)` of a plate of `elements`
/// elements: `Cn = k_n sin(theta) cos(theta)`, `Cm = k_m sin(theta) cos(theta)`.
pub fn steady_load_factors(solver: &CirculationSolver, plate: &Plate) -> (f64, f64) {
    crate::aero::lattice::steady::discrete_factors(solver, plate)
}

/// The static equilibrium under the discrete plate's steady loads
/// (see [`crate::equilibrium::equilibrium`]).
pub use crate::equilibrium::equilibrium;

impl SteadyState {
    /// The steady state of `plate` at the equilibrium `(h, alpha)` for the
    /// preset angle `preset_angle` (radians).
    pub fn at(
        solver: &CirculationSolver,
        plate: &Plate,
        h: f64,
        alpha: f64,
        preset_angle: f64,
    ) -> Self {
        let theta = preset_angle + alpha;
        let flow = crate::aero::lattice::steady::SteadyFlow::at(solver, plate, theta);
        Self {
            pose: Pose {
                h,
                theta,
                h_dot: 0.0,
                alpha_dot: 0.0,
                ..Pose::default()
            },
            alpha,
            bound_circulation: flow.bound_circulation,
            cn: flow.cn,
            cm: flow.cm,
        }
    }
}

/// Positions of the zero-strength wake vortices of the steady state, the
/// newest first (`k = 1` was shed one step ago), as the nonlinear model
/// places and convects them: shed at `shed_fraction * dt` behind the
/// trailing edge, then moved each step by the freestream plus the velocity
/// of the steady bound vortices. Vortices are generated until one lies
/// more than `length` element lengths downstream of the trailing edge (that
/// one excluded), or `max` of them.
pub fn tracer_wake(
    steady: &SteadyState,
    plate: &Plate,
    kernel: &VortexKernel,
    shed_fraction: f64,
    dt: f64,
    length: f64,
    max: usize,
) -> (Vec<f64>, Vec<f64>) {
    let pose = &steady.pose;
    let bound: Vec<(f64, f64)> = plate
        .vortex_x
        .iter()
        .map(|&x| plate.position(pose, x))
        .collect();
    let (xe, ye) = plate.trailing_edge(pose);
    let (mut x, mut y) = (xe + shed_fraction * dt, ye);
    let (mut xs, mut ys) = (Vec::new(), Vec::new());
    while xs.len() < max {
        let (mut u, mut v) = (1.0, 0.0);
        for (&(bx, by), &g) in bound.iter().zip(&steady.bound_circulation) {
            let (du, dv) = kernel.unit_velocity(x, y, bx, by);
            u += g * du;
            v += g * dv;
        }
        x += u * dt;
        y += v * dt;
        if x > xe + length {
            break;
        }
        xs.push(x);
        ys.push(y);
    }
    (xs, ys)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::section::Section;
    use crate::structure::Springs;

    /// The lumped-vortex plate gives the flat plate's steady lift exactly:
    /// total circulation `pi c sin(theta)` and the centre of pressure at the
    /// quarter chord, for any number of elements.
    #[test]
    fn steady_loads_of_the_lumped_vortex_plate_are_exact() {
        for n in [1, 4, 20, 80] {
            let plate = Plate::new(n, -0.4);
            let solver = CirculationSolver::new(n);
            let (kn, km) = steady_load_factors(&solver, &plate);
            let pi = std::f64::consts::PI;
            assert!((kn - 2.0 * pi).abs() < 1e-10, "{n}: {kn}");
            assert!((km - pi * (1.0 - 0.8) / 2.0).abs() < 1e-10, "{n}: {km}");
        }
    }

    /// At the equilibrium the structural equations (4)-(5) balance with the
    /// discrete steady loads.
    #[test]
    fn equilibrium_balances_the_structure() {
        let s = Section::TABLE1;
        let n = 20;
        let plate = Plate::new(n, s.elastic_axis);
        let solver = CirculationSolver::new(n);
        let f = steady_load_factors(&solver, &plate);
        let a0 = 8f64.to_radians();
        let (h, alpha) = equilibrium(&s, &Springs::default(), 2.2, a0, n, f).unwrap();
        let st = SteadyState::at(&solver, &plate, h, alpha, a0);
        let structure = crate::structure::Structure {
            section: s,
            springs: Springs::default(),
            reduced_velocity: 2.2,
            preset_angle: a0,
            elements: n,
            harvester: crate::harvester::Harvester::NONE,
        };
        let (hdd, add) = structure.accelerations(
            &crate::State {
                h,
                alpha,
                h_dot: 0.0,
                alpha_dot: 0.0,
                ..crate::State::default()
            },
            st.cn,
            st.cm,
        );
        assert!(hdd.abs() < 1e-14 && add.abs() < 1e-14, "{hdd} {add}");
        assert!(alpha > 0.0 && h > 0.0);
    }
}

#[cfg(test)]
mod agreement {
    use super::*;
    use crate::section::Section;
    use crate::structure::Springs;

    /// The closed-form equilibrium that the time-domain runs start from
    /// equals the one from the discrete steady solve.
    #[test]
    fn closed_form_equilibrium_equals_the_discrete_one() {
        let s = Section::TABLE1;
        for (v, deg, n) in [(2.46, 12.0, 20), (2.1, 5.0, 40), (1.5, -8.0, 10)] {
            let a0 = f64::to_radians(deg);
            let plate = Plate::new(n, s.elastic_axis);
            let solver = CirculationSolver::new(n);
            let f = steady_load_factors(&solver, &plate);
            let (h1, a1) = equilibrium(&s, &Springs::default(), v, a0, n, f).unwrap();
            let (h2, a2) =
                crate::equilibrium::static_equilibrium(&s, &Springs::default(), v, a0, n).unwrap();
            assert!(
                (a1 - a2).abs() < 1e-12 && (h1 - h2).abs() < 1e-10 * (1.0 + h1.abs()),
                "{a1} {a2} {h1} {h2}"
            );
        }
    }
}
