//! The classical flutter analyses' results: a flutter point, a V-g root,
//! and the lift-deficiency function they are computed with.

use num_complex::Complex64;

/// A flutter point: speed, reduced frequency and frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlutterPoint {
    /// Flutter speed `V_F = U / (b w_alpha)`.
    pub reduced_velocity: f64,
    /// Reduced frequency `k = w b / U` at flutter.
    pub reduced_frequency: f64,
    /// Flutter frequency over the pitch natural frequency, `w / w_alpha`.
    pub frequency: f64,
}

/// A lift-deficiency function `C(k)`: Theodorsen's, or an approximation.
pub type Deficiency = fn(f64) -> Complex64;

/// One root of the V-g problem at a reduced frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VgRoot {
    /// `V = U / (b w_alpha)` at which this harmonic motion occurs.
    pub reduced_velocity: f64,
    /// Structural damping `g` needed for neutral oscillation (> 0: unstable).
    pub damping: f64,
    /// `w / w_alpha`.
    pub frequency: f64,
}
