//! Wagner's indicial lift function `phi(s)`: the lift after a sudden start
//! over the steady lift, `s` the distance travelled in semichords.
//!
//! Computed exactly from Theodorsen's function,
//! `phi(s) = 1/2 + (2/pi) int_0^inf (F(k) - 1/2) sin(k s) / k dk`
//! (`F = Re C`), by Gauss-Legendre quadrature on panels graded near `k = 0`
//! and no wider than a quarter period of `sin(k s)`, up to `k = 200`. The
//! integrand decays like `1/k^3`; the truncation error is below 1e-6.

use super::quadrature::sine_transform_integral;
use super::theodorsen::theodorsen;
use std::f64::consts::PI;

/// Wagner's function at `s >= 0` semichords.
pub fn wagner(s: f64) -> f64 {
    if s <= 0.0 {
        return 0.5;
    }
    let f = |k: f64| (theodorsen(k).re - 0.5) * (k * s).sin() / k;
    0.5 + 2.0 / PI * sine_transform_integral(&f, s, 200.0)
}

/// R. T. Jones' two-exponential approximation of Wagner's function.
pub fn wagner_jones(s: f64) -> f64 {
    1.0 - 0.165 * (-0.0455 * s).exp() - 0.335 * (-0.3 * s).exp()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wagner_limits_and_approximations() {
        assert!((wagner(1e-3) - 0.5).abs() < 2e-3);
        // Jones' fit is good to about 0.01; Garrick's (s + 2)/(s + 4) to about 0.02.
        for s in [0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0] {
            let w = wagner(s);
            assert!((w - wagner_jones(s)).abs() < 0.012, "s = {s}: {w}");
            assert!((w - (s + 2.0) / (s + 4.0)).abs() < 0.025, "s = {s}: {w}");
        }
        // Monotone and tends to 1.
        assert!(wagner(100.0) > wagner(50.0) && wagner(400.0) > 0.99);
    }
}
