//! Closed-form oracles of classical unsteady thin-airfoil theory, used to
//! validate the vortex-lattice solver: Bessel functions, Theodorsen's
//! function `C(k)`, the loads of harmonic motion, Wagner's function, and
//! the gust functions of Sears and Kussner.

pub mod bessel;
pub mod flap;
pub mod flutter;
pub mod gust;
pub mod points;
pub mod quadrature;
pub mod tfunctions;
pub mod theodorsen;
pub mod wagner;

pub use theodorsen::{harmonic_lift, theodorsen};
pub use wagner::wagner;
