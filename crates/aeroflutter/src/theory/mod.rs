//! Closed-form oracles of classical unsteady thin-airfoil theory, used to
//! validate the vortex-lattice solver: Bessel functions, Theodorsen's
//! function `C(k)`, the loads of harmonic motion, and Wagner's function.

pub mod bessel;
pub mod flutter;
pub mod gust;
pub mod theodorsen;
pub mod wagner;

pub use theodorsen::{harmonic_lift, theodorsen};
pub use wagner::wagner;
