//! The linearised UVLM: the same discrete aerodynamics that
//! [`crate::Simulation`] marches (elements, time step, shedding rule, loads,
//! vortex core) coupled to the same structural equations (4)-(5) through
//! the same Hamming scheme, linearised about the steady state at each speed
//! (the plate at its static equilibrium, the bound circulation steady, the
//! wake vortices of zero strength on the trailing edge's streamline).
//!
//! * [`reference`]: the discrete steady state and its tracer wake;
//! * [`model`]: one linear time step as a small state-space map;
//! * [`eigen`]: its eigenvalues, with the wake eliminated in the z-domain;
//! * [`stability`]: branches across the speed, the flutter speed and its
//!   error bar from a refinement in the element count;
//! * [`continuous`]: a model whose states are all integrated (the Wagner
//!   model's six-state system), linearised;
//! * [`response`]: linear time responses, and a nonlinear run started in
//!   the same steady state (to check one against the other).

// Small dense linear algebra reads best with explicit indices.
#![allow(clippy::needless_range_loop)]

pub mod ablation;
pub mod continuous;
pub mod divergence;
pub mod eigen;
pub mod error_bar;
pub mod freeplay;
pub mod frequency;
pub mod model;
pub mod reference;
pub mod response;
pub mod stability;

pub use divergence::static_divergence_speed;
pub use model::{LinearError, LinearModel, LinearOptions, Terms, flap_coordinate_allowed};
pub use stability::{
    Branches, Crossing, EigenFlutter, EigenPoint, ErrorBar, ModeShape, StabilityError,
    crossings_in, eigen_flutter, error_bar, restabilisation_above, track_branches,
};
