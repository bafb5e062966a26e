//! # aeroflutter
//!
//! Aeroelasticity of a rigid airfoil that pitches and plunges on springs, in
//! an inviscid flow computed by a 2D nonlinear free-wake unsteady
//! vortex-lattice method, marched in time by Hamming's fourth-order
//! predictor-corrector (Bichiou, Nuhait, Abdelkefi & Hajj, 2014).
//!
//! Units are those of the method: lengths in bound elements `l = c / Nel`,
//! time in `l / U`, velocities in `U`; angles in radians.
//!
//! ```
//! use aeroflutter::{Case, Simulation};
//! let mut case = Case::table1();
//! case.steps = 50;
//! let mut sim = Simulation::new(case).unwrap();
//! for _ in 0..50 {
//!     sim.step().unwrap();
//! }
//! assert!(sim.current().total_circulation.abs() < 1e-12);
//! ```
//!
//! Modules: [`section`] and [`structure`] (equations (4)-(5)), [`aero`] (the
//! aerodynamic models behind one seam: the vortex lattice
//! [`aero::lattice`], Wagner's function in Jones's approximation
//! [`aero::indicial`], and the one [`aero::inflow`]), [`hamming`] (the
//! integrator), [`coupling`] (structure and model as one system),
//! [`equilibrium`], [`motion`], [`simulation`] (the driver), [`history`],
//! [`theory`] (closed-form oracles: Theodorsen, Wagner).

pub mod aero;
pub mod analysis;
pub mod cancel;
pub mod case;
#[cfg(feature = "toml")]
pub mod config;
pub mod continuation;
pub mod coupling;
pub mod equilibrium;
pub mod error;
pub mod hamming;
pub mod harvester;
pub mod history;
#[cfg(feature = "jobs")]
pub mod jobs;
pub mod linear;
pub mod motion;
pub mod numerics;
pub mod resolution;
pub mod rig;
pub mod section;
pub mod simulation;
pub mod steady_start;
pub mod structure;
#[cfg(feature = "study")]
pub mod study;
pub mod sweep;
pub mod theory;

pub use case::{AeroModel, Case};
pub use error::{InvalidParameter, InvalidParameters, SimulationError};
pub use history::{History, StepRecord};
pub use motion::Motion;
pub use section::Section;
pub use simulation::Simulation;
pub use structure::State;
