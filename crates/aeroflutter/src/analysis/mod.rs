//! Analyses that turn histories into numbers: damping and frequency
//! identification, the static equilibrium, and the flutter search.

pub mod equilibrium;
pub mod flutter;
pub mod identify;
