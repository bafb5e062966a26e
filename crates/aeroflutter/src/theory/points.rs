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

/// The flutter point where a V-g branch's damping crosses zero: bisection
/// in the reduced frequency between `k_hi` (damping below zero: the lower
/// speed) and `k_lo`, following the branch nearest in frequency to the
/// last root found (`branch(k, frequency)`, starting from `frequency`),
/// until the bracket is within `tolerance` or after `max_halvings`;
/// `None` when no root stands at the crossing.
pub fn vg_crossing(
    (k_hi, k_lo): (f64, f64),
    frequency: f64,
    (tolerance, max_halvings): (f64, usize),
    branch: impl Fn(f64, f64) -> Option<VgRoot>,
) -> Option<FlutterPoint> {
    let (mut hi, mut lo) = (k_hi, k_lo);
    let mut f = frequency;
    for _ in 0..max_halvings {
        if (hi - lo).abs() <= tolerance {
            break;
        }
        let mid = 0.5 * (hi + lo);
        match branch(mid, f) {
            Some(r) => {
                f = r.frequency;
                if r.damping < 0.0 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            None => lo = mid,
        }
    }
    let k = 0.5 * (hi + lo);
    let r = branch(k, f)?;
    Some(FlutterPoint {
        reduced_velocity: r.reduced_velocity,
        reduced_frequency: k,
        frequency: r.frequency,
    })
}
