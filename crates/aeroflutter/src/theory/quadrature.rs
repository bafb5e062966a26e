//! The quadrature of the inverse transforms (Wagner's and Kussner's
//! functions): `int_0^k_max f(k) dk` for an `f` with a `sin(k s)` factor.

use std::f64::consts::PI;

/// `int_0^k_max f(k) dk` for an integrand oscillating like `sin(k s)`:
/// Gauss-Legendre on panels graded near `k = 0` (up to 1e-2, for the
/// logarithmic singularity of the transfer functions' derivatives there),
/// then no wider than a quarter period of `sin(k s)` (and 0.05).
pub fn sine_transform_integral(f: &impl Fn(f64) -> f64, s: f64, k_max: f64) -> f64 {
    let mut total = 0.0;
    let mut lo = 0.0;
    for hi in [1e-6, 1e-5, 1e-4, 1e-3, 1e-2] {
        total += gauss_legendre(f, lo, hi);
        lo = hi;
    }
    let width = (0.5 * PI / s).min(0.05);
    while lo < k_max {
        let hi = (lo + width).min(k_max);
        total += gauss_legendre(f, lo, hi);
        lo = hi;
    }
    total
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
