//! The flat plate in a vertical gust: Sears' function for a harmonic gust
//! and Kussner's function for a sharp-edged one, exactly.
//!
//! A frozen gust `w(x, t) = W exp(i w (t - x / U))` (`x` from the
//! mid-chord) gives the lift coefficient `Cl = L / (rho U^2 b) = 2 pi (W /
//! U) S(k) exp(i w t)` with Sears' function
//! `S(k) = 2 / (pi k (H0(k) - i H1(k)))` (Hankel functions of the second
//! kind, `k = w b / U`), the phase referred to the gust at the mid-chord.
//! Referred to the gust at the leading edge (what reaches the plate first),
//! `S_le(k) = S(k) exp(-i k)`, which is smooth in `k`: for large `k` it
//! tends to `exp(-i pi / 4) / sqrt(2 pi k)`.
//!
//! Kussner's function `psi(s)`, the lift after a sharp-edged gust over its
//! final value (`s` the semichords travelled since the front reached the
//! leading edge), is the step response of `S_le`: for a causal response,
//! `psi(s) = (2 / pi) int_0^inf Re S_le(k) sin(k s) / k dk`, computed by
//! [`step_response`] (Gauss-Legendre on panels graded near `k = 0`, no
//! wider than a quarter period of `sin(k s)`, to `k = 400`, with the
//! `k^(-3/2)` tail added in closed form). The same transform of
//! Theodorsen's `C(k)` gives Wagner's function ([`super::wagner`]), which
//! checks it.

use super::bessel::j0_j1_y0_y1;
use super::quadrature::sine_transform_integral;
use num_complex::Complex64;
use std::f64::consts::PI;

/// Sears' function `S(k)`, the phase referred to the gust at the
/// mid-chord; `k > 0`.
pub fn sears(k: f64) -> Complex64 {
    let (j0, j1, y0, y1) = j0_j1_y0_y1(k);
    let h0 = Complex64::new(j0, -y0);
    let h1 = Complex64::new(j1, -y1);
    2.0 / (PI * k * (h0 - Complex64::i() * h1))
}

/// Sears' function referred to the gust at the leading edge, `S(k) exp(-i
/// k)`.
pub fn sears_leading_edge(k: f64) -> Complex64 {
    sears(k) * Complex64::from_polar(1.0, -k)
}

/// The step response `(2 / pi) int_0^inf Re G(k) sin(k s) / k dk` of a
/// causal transfer function `G` at `s > 0`, with the tail beyond the last
/// panel taken as `Re G(k) ~ tail / sqrt(k)` (`tail = 0` for a `G` whose
/// real part falls faster).
pub fn step_response(g: impl Fn(f64) -> Complex64, s: f64, tail: f64) -> f64 {
    if s <= 0.0 {
        return 0.0;
    }
    let f = |k: f64| g(k).re * (k * s).sin() / k;
    let k_max = 400.0;
    let total = sine_transform_integral(&f, s, k_max);
    // int_K^inf k^(-3/2) sin(k s) dk, integrated by parts twice:
    // cos(K s) / (s K^1.5) - 1.5 sin(K s) / (s^2 K^2.5) + O(K^-3.5).
    let k = k_max;
    let rest = (k * s).cos() / (s * k.powf(1.5)) - 1.5 * (k * s).sin() / (s * s * k.powf(2.5));
    2.0 / PI * (total + tail * rest)
}

/// Kussner's function `psi(s)` at `s` semichords after the gust front
/// reached the leading edge (0 before).
pub fn kussner(s: f64) -> f64 {
    // Re S_le ~ cos(pi / 4) / sqrt(2 pi k) = 1 / (2 sqrt(pi k)).
    step_response(sears_leading_edge, s, 0.5 / PI.sqrt())
}

/// R. T. Jones' three-exponential fit of Kussner's function.
pub fn kussner_jones(s: f64) -> f64 {
    1.0 - 0.236 * (-0.058 * s).exp() - 0.513 * (-0.364 * s).exp() - 0.171 * (-2.42 * s).exp()
}

/// Sears and Sparks' two-exponential fit of Kussner's function.
pub fn kussner_sears_sparks(s: f64) -> f64 {
    1.0 - 0.5 * (-0.13 * s).exp() - 0.5 * (-s).exp()
}

/// Kussner's function tabulated on `0..s_max` every `ds` semichords and
/// interpolated linearly (each value an inverse transform: tabulate once
/// for a convolution).
#[derive(Debug, Clone)]
pub struct KussnerTable {
    ds: f64,
    values: Vec<f64>,
}

impl KussnerTable {
    /// The table up to `s_max`, spacing `ds` (about 6 ms a value, computed
    /// in parallel).
    pub fn new(s_max: f64, ds: f64) -> Self {
        use rayon::prelude::*;
        let n = (s_max / ds).ceil() as usize + 1;
        Self {
            ds,
            values: (0..=n)
                .into_par_iter()
                .map(|i| kussner(i as f64 * ds))
                .collect(),
        }
    }

    /// `psi(s)`, 0 for `s <= 0`, the last value beyond the table.
    pub fn at(&self, s: f64) -> f64 {
        if s <= 0.0 {
            return 0.0;
        }
        let u = s / self.ds;
        let i = u.floor() as usize;
        match (self.values.get(i), self.values.get(i + 1)) {
            (Some(a), Some(b)) => a + (u - i as f64) * (b - a),
            _ => *self.values.last().unwrap_or(&1.0),
        }
    }

    /// The lift coefficient of a gust profile `w(xi)` (over `U`, `xi` the
    /// semichords behind the front, continuous) on a fixed plate at `s`:
    /// Duhamel's integral `Cl(s) = 2 pi int_0^s w'(xi) psi(s - xi) dxi`,
    /// by the midpoint rule on `n` intervals.
    pub fn gust_lift(&self, w: impl Fn(f64) -> f64, s: f64, n: usize) -> f64 {
        if s <= 0.0 {
            return 0.0;
        }
        let h = s / n as f64;
        let jump = w(0.0) * self.at(s);
        let total: f64 = (0..n)
            .map(|i| {
                let (a, b) = (i as f64 * h, (i + 1) as f64 * h);
                (w(b) - w(a)) * self.at(s - 0.5 * (a + b))
            })
            .sum();
        2.0 * PI * (jump + total)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::theory::theodorsen::theodorsen;
    use crate::theory::wagner::wagner;

    /// Sears' function equals its other classical form `(J0 - i J1) C +
    /// i J1` (Theodorsen's `C`), tends to 1 at `k -> 0`, and its
    /// leading-edge form to `exp(-i pi / 4) / sqrt(2 pi k)` at large `k`.
    #[test]
    fn sears_forms_and_limits() {
        for k in [0.05, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0] {
            let (j0, j1, _, _) = j0_j1_y0_y1(k);
            let i = Complex64::i();
            let other = (j0 - i * j1) * theodorsen(k) + i * j1;
            assert!((sears(k) - other).norm() < 1e-9, "k = {k}");
        }
        assert!((sears(1e-4) - 1.0).norm() < 2e-3);
        let k = 300.0;
        let asymptote = Complex64::from_polar(1.0 / (2.0 * PI * k).sqrt(), -PI / 4.0);
        assert!((sears_leading_edge(k) - asymptote).norm() < 1e-3 * asymptote.norm());
    }

    /// The same transform of Theodorsen's `C(k)` gives Wagner's function
    /// (whose exact values the Wagner module checks): the transform itself
    /// is right.
    #[test]
    fn step_response_of_theodorsen_is_wagner() {
        for s in [0.5, 1.0, 2.0, 5.0, 10.0, 20.0] {
            let w = 0.5 + step_response(|k| theodorsen(k) - 0.5, s, 0.0);
            assert!((w - wagner(s)).abs() < 1e-6, "s = {s}: {w} {}", wagner(s));
        }
    }

    /// Kussner's function: 0 at the front, 1 far behind it, monotone, and
    /// the errors of the popular fits as measured independently (Jones's
    /// -4.5 % at s = 0.5 and -2.7 % at s = 1; Sears and Sparks' -25 % and
    /// -9.5 % there and +3.4 % at s = 20).
    #[test]
    fn kussner_values_and_the_fits_errors() {
        assert!(kussner(1e-3).abs() < 0.02);
        assert!((kussner(200.0) - 1.0).abs() < 0.01);
        let mut last = 0.0;
        for s in [0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0] {
            let p = kussner(s);
            assert!(p > last, "s = {s}");
            last = p;
        }
        let err = |fit: fn(f64) -> f64, s: f64| fit(s) / kussner(s) - 1.0;
        assert!((err(kussner_jones, 0.5) + 0.045).abs() < 0.005);
        assert!((err(kussner_jones, 1.0) + 0.027).abs() < 0.005);
        assert!((err(kussner_sears_sparks, 0.5) + 0.25).abs() < 0.01);
        assert!((err(kussner_sears_sparks, 1.0) + 0.095).abs() < 0.005);
        assert!((err(kussner_sears_sparks, 20.0) - 0.034).abs() < 0.005);
    }
}
