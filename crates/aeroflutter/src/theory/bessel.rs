//! Bessel functions of the first and second kind of orders 0 and 1 for
//! real positive arguments: power series below `x = 14`, Hankel's
//! asymptotic expansion above. Accurate to about 1e-11 absolute (worst near the switch).

use std::f64::consts::{FRAC_PI_4, PI};

const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;
const SWITCH: f64 = 14.0;

/// `J0(x)`, `J1(x)`, `Y0(x)`, `Y1(x)` for `x > 0`.
pub fn j0_j1_y0_y1(x: f64) -> (f64, f64, f64, f64) {
    assert!(x > 0.0, "Bessel functions here need x > 0, got {x}");
    if x < SWITCH { series(x) } else { asymptotic(x) }
}

fn series(x: f64) -> (f64, f64, f64, f64) {
    let q = 0.25 * x * x; // (x/2)^2
    let half = 0.5 * x;
    let ln = half.ln() + EULER_GAMMA;
    // term0_m = (-q)^m / (m!)^2, term1_m = (x/2) (-q)^m / (m! (m+1)!)
    let (mut j0, mut j1) = (0.0, 0.0);
    let (mut y0s, mut y1s) = (0.0, 0.0);
    let mut t0 = 1.0;
    let mut t1 = half;
    let mut harmonic = 0.0; // H_m
    for m in 0..200 {
        let mf = m as f64;
        if m > 0 {
            t0 *= -q / (mf * mf);
            t1 *= -q / (mf * (mf + 1.0));
            harmonic += 1.0 / mf;
        }
        j0 += t0;
        j1 += t1;
        // Y0 = (2/pi) [ (ln(x/2)+g) J0 - sum_{m>=1} (-q)^m/(m!)^2 H_m ]
        y0s -= t0 * harmonic;
        // Y1 = (2/pi)(ln(x/2)+g) J1 - 2/(pi x) - (1/pi) sum (x/2)(-q)^m/(m!(m+1)!) (H_m + H_{m+1})
        y1s += t1 * (2.0 * harmonic + 1.0 / (mf + 1.0));
        if m > 5 && t0.abs() < 1e-18 && t1.abs() < 1e-18 {
            break;
        }
    }
    let y0 = 2.0 / PI * (ln * j0 + y0s);
    let y1 = 2.0 / PI * ln * j1 - 2.0 / (PI * x) - y1s / PI;
    (j0, j1, y0, y1)
}

/// Hankel's expansion: `J = sqrt(2/(pi x)) (P cos chi - Q sin chi)`,
/// `Y = sqrt(2/(pi x)) (P sin chi + Q cos chi)`, `chi = x - (nu/2 + 1/4) pi`.
fn asymptotic(x: f64) -> (f64, f64, f64, f64) {
    let pq = |nu: f64| {
        let mu = 4.0 * nu * nu;
        let (mut p, mut q) = (0.0, 0.0);
        let mut term = 1.0;
        let mut last = f64::INFINITY;
        for k in 0..60 {
            if k > 0 {
                let odd = (2 * k - 1) as f64;
                term *= (mu - odd * odd) / (k as f64 * 8.0 * x);
            }
            if term.abs() > last {
                break;
            }
            last = term.abs();
            match k % 4 {
                0 => p += term,
                1 => q += term,
                2 => p -= term,
                _ => q -= term,
            }
            if term.abs() < 1e-17 {
                break;
            }
        }
        (p, q)
    };
    let amp = (2.0 / (PI * x)).sqrt();
    let (p0, q0) = pq(0.0);
    let (p1, q1) = pq(1.0);
    let (s0, c0) = (x - FRAC_PI_4).sin_cos();
    let (s1, c1) = (x - 3.0 * FRAC_PI_4).sin_cos();
    (
        amp * (p0 * c0 - q0 * s0),
        amp * (p1 * c1 - q1 * s1),
        amp * (p0 * s0 + q0 * c0),
        amp * (p1 * s1 + q1 * c1),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference values computed with SciPy's `scipy.special` (Cephes,
    /// accurate to about 1e-15), rounded to 12 digits.
    #[test]
    fn matches_reference_values() {
        let table = [
            (
                0.2,
                0.990024972240,
                0.099500832639,
                -1.081105322372,
                -3.323824988112,
            ),
            (
                1.0,
                0.765197686558,
                0.440050585745,
                0.088256964216,
                -0.781212821300,
            ),
            (
                5.0,
                -0.177596771314,
                -0.327579137591,
                -0.308517625249,
                0.147863143391,
            ),
            (
                10.0,
                -0.245935764451,
                0.043472746169,
                0.055671167284,
                0.249015424207,
            ),
            (
                17.0,
                -0.169854252151,
                -0.097668492758,
                -0.092637198442,
                0.167205036077,
            ),
            (
                20.0,
                0.167024664341,
                0.066833124176,
                0.062640596809,
                -0.165511614363,
            ),
            (
                30.0,
                -0.086367983581,
                -0.118751062617,
                -0.117295731687,
                0.084425570662,
            ),
        ];
        for (x, j0, j1, y0, y1) in table {
            let (a, b, c, d) = j0_j1_y0_y1(x);
            let tol = 1e-11;
            assert!((a - j0).abs() < tol, "J0({x}) = {a} vs {j0}");
            assert!((b - j1).abs() < tol, "J1({x}) = {b} vs {j1}");
            assert!((c - y0).abs() < tol, "Y0({x}) = {c} vs {y0}");
            assert!((d - y1).abs() < tol, "Y1({x}) = {d} vs {y1}");
            let s = series(x);
            if x <= 10.0 {
                assert!(
                    (s.0 - j0).abs() < tol && (s.2 - y0).abs() < tol,
                    "series at {x}"
                );
            }
        }
    }

    #[test]
    fn series_and_asymptotic_agree_at_the_switch() {
        let a = series(SWITCH);
        let b = asymptotic(SWITCH);
        assert!((a.0 - b.0).abs() < 3e-11 && (a.1 - b.1).abs() < 3e-11);
        assert!((a.2 - b.2).abs() < 3e-11 && (a.3 - b.3).abs() < 3e-11);
    }

    #[test]
    fn wronskian_holds() {
        // J1 Y0 - J0 Y1 = 2 / (pi x)
        for x in [0.01, 0.3, 2.0, 7.5, 15.0, 25.0, 80.0] {
            let (j0, j1, y0, y1) = j0_j1_y0_y1(x);
            let w = j1 * y0 - j0 * y1;
            assert!(
                (w - 2.0 / (PI * x)).abs() < 1e-11 * (1.0 + 2.0 / (PI * x)),
                "x = {x}"
            );
        }
    }
}
