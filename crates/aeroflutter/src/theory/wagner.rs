//! Wagner's indicial lift function `phi(s)`: the lift after a sudden start
//! over the steady lift, `s` the distance travelled in semichords.
//!
//! Computed exactly from Theodorsen's function,
//! `phi(s) = 1/2 + (2/pi) int_0^inf (F(k) - 1/2) sin(k s) / k dk`
//! (`F = Re C`), by Gauss-Legendre quadrature on panels graded near `k = 0`
//! and no wider than a quarter period of `sin(k s)`, up to `k = 200`. The
//! integrand decays like `1/k^3`; the truncation error is below 1e-6.

use super::theodorsen::theodorsen;
use std::f64::consts::PI;

/// Wagner's function at `s >= 0` semichords.
pub fn wagner(s: f64) -> f64 {
    if s <= 0.0 {
        return 0.5;
    }
    let f = |k: f64| (theodorsen(k).re - 0.5) * (k * s).sin() / k;
    let mut total = 0.0;
    // Graded panels near the logarithmic singularity of F'(k) at 0.
    let mut lo = 0.0;
    for hi in [1e-6, 1e-5, 1e-4, 1e-3, 1e-2] {
        total += gauss_legendre(&f, lo, hi);
        lo = hi;
    }
    let width = (0.5 * PI / s).min(0.05);
    let k_max = 200.0;
    while lo < k_max {
        let hi = (lo + width).min(k_max);
        total += gauss_legendre(&f, lo, hi);
        lo = hi;
    }
    0.5 + 2.0 / PI * total
}

/// R. T. Jones' two-exponential approximation of Wagner's function.
pub fn wagner_jones(s: f64) -> f64 {
    1.0 - 0.165 * (-0.0455 * s).exp() - 0.335 * (-0.3 * s).exp()
}

/// Ten-point Gauss-Legendre rule on `[a, b]`.
fn gauss_legendre(f: &impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    const X: [f64; 5] = [
        0.148_874_338_981_631_2,
        0.433_395_394_129_247_2,
        0.679_409_568_299_024_4,
        0.865_063_366_688_984_5,
        0.973_906_528_517_171_7,
    ];
    const W: [f64; 5] = [
        0.295_524_224_714_752_9,
        0.269_266_719_309_996_4,
        0.219_086_362_515_982,
        0.149_451_349_150_580_6,
        0.066_671_344_308_688_1,
    ];
    let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
    let mut sum = 0.0;
    for i in 0..5 {
        sum += W[i] * (f(m - h * X[i]) + f(m + h * X[i]));
    }
    sum * h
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
