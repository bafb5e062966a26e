//! Theodorsen's function and the loads of harmonic motion of a flat plate
//! in incompressible potential flow with a flat wake.

use super::bessel::j0_j1_y0_y1;
use num_complex::Complex64;
use std::f64::consts::PI;

/// Theodorsen's function `C(k) = H1(k) / (H1(k) + i H0(k))`, with
/// `H_n = J_n - i Y_n` the Hankel functions of the second kind and
/// `k = omega b / U > 0` the reduced frequency.
pub fn theodorsen(k: f64) -> Complex64 {
    let (j0, j1, y0, y1) = j0_j1_y0_y1(k);
    let h0 = Complex64::new(j0, -y0);
    let h1 = Complex64::new(j1, -y1);
    h1 / (h1 + Complex64::i() * h0)
}

/// Complex amplitude of the lift coefficient `Cl = L / (rho U^2 b)` of a
/// plate in harmonic motion `alpha = Re(pitch e^{i w t})`,
/// `h = Re(plunge e^{i w t})` (plunge positive up, in semichords), pitching
/// about the axis `a` semichords aft of mid-chord, at reduced frequency `k`:
///
/// ```text
/// Cl = pi (k^2 h + i k alpha + a k^2 alpha) + 2 pi C(k) (alpha - i k h + i k (1/2 - a) alpha)
/// ```
pub fn harmonic_lift(k: f64, a: f64, pitch: Complex64, plunge: Complex64) -> Complex64 {
    let i = Complex64::i();
    let noncirculatory = PI * (k * k * plunge + i * k * pitch + a * k * k * pitch);
    let downwash = pitch - i * k * plunge + i * k * (0.5 - a) * pitch;
    noncirculatory + 2.0 * PI * theodorsen(k) * downwash
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference values of `F + iG` computed with SciPy's Hankel functions
    /// (`scipy.special.hankel2`, AMOS), rounded to 10 digits; they agree
    /// with the four-digit table of Bisplinghoff, Ashley & Halfman.
    #[test]
    fn matches_reference_theodorsen_function() {
        let table = [
            (0.05, 0.9090089975, -0.1306443897),
            (0.1, 0.8319241050, -0.1723022287),
            (0.2, 0.7275799213, -0.1886242121),
            (0.388, 0.6289573385, -0.1667478599),
            (0.5, 0.5979360643, -0.1507095032),
            (1.0, 0.5394348711, -0.1002729029),
            (2.0, 0.5129548124, -0.0576912834),
            (5.0, 0.5023973114, -0.0245985259),
        ];
        for (k, f, g) in table {
            let c = theodorsen(k);
            assert!((c.re - f).abs() < 1e-9, "F({k}) = {}", c.re);
            assert!((c.im - g).abs() < 1e-9, "G({k}) = {}", c.im);
        }
    }

    #[test]
    fn limits() {
        let c = theodorsen(1e-6);
        assert!((c.re - 1.0).abs() < 1e-4 && c.im.abs() < 1e-4);
        let c = theodorsen(200.0);
        assert!((c.re - 0.5).abs() < 1e-4 && c.im.abs() < 1e-3);
        // Quasi-steady pitch: Cl -> 2 pi alpha.
        let l = harmonic_lift(
            1e-7,
            -0.4,
            Complex64::new(1.0, 0.0),
            Complex64::new(0.0, 0.0),
        );
        assert!((l.re - 2.0 * PI).abs() < 1e-4 && l.im.abs() < 1e-4);
    }
}
