//! Analyses that turn histories into numbers: damping and frequency
//! identification, the flutter search, limit
//! cycles, spectra and the character of the Hopf bifurcation.

pub mod character;
pub mod cycle_error;
pub mod flutter;
pub mod hopf;
pub mod identify;
pub mod lco;
pub mod load_guard;
pub mod spectrum;
