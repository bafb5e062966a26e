//! Von Karman turbulence: a reproducible random field of vertical gust
//! velocity with the von Karman spectrum, frozen and travelling with the
//! freestream ([`super::gust::GustShape::VonKarman`]).
//!
//! One-sided spectrum of the vertical component over the spatial
//! wavenumber `W` (radians per length), scale length `L`, unit variance:
//!
//! ```text
//!   Phi(W) = (L / pi) (1 + 8/3 (1.339 L W)^2) / (1 + (1.339 L W)^2)^(11/6)
//! ```
//!
//! The field is a sum of cosines on the wavenumbers of a periodic grid of
//! `M` samples spaced `h` (at least twice the length the run needs, so the
//! plate never sees it repeat), `w(x) = sum_j sqrt(2 Phi(W_j) dW)
//! cos(W_j x + phi_j)`, with phases `phi_j` from a SplitMix64 generator seeded by
//! `gust.seed` (integer arithmetic: the same field on every machine), summed
//! by one inverse FFT. Its variance is the spectrum's integral over the
//! grid's band, just under 1.

use super::gust::Turbulence;
use num_complex::Complex64;
use rustfft::FftPlanner;
use std::f64::consts::PI;

/// Sample spacing of the field, element lengths.
pub const SPACING: f64 = 0.5;

/// The von Karman spectrum `Phi(W)` of unit variance, scale `scale`.
pub fn spectrum(scale: f64, wavenumber: f64) -> f64 {
    let x = 1.339 * scale * wavenumber;
    scale / PI * (1.0 + 8.0 / 3.0 * x * x) / (1.0 + x * x).powf(11.0 / 6.0)
}

/// A field of scale `scale` covering at least `length` (element lengths),
/// from `seed`.
pub fn von_karman(scale: f64, length: f64, seed: u64) -> Turbulence {
    let m = ((2.0 * length.max(1.0) / SPACING).ceil() as usize)
        .max(64)
        .next_power_of_two();
    let period = m as f64 * SPACING;
    let dw = 2.0 * PI / period;
    let mut rng = SplitMix64(seed);
    let mut spec = vec![Complex64::new(0.0, 0.0); m];
    for j in 1..m / 2 {
        let amplitude = (2.0 * spectrum(scale, j as f64 * dw) * dw).sqrt();
        let phase = 2.0 * PI * rng.uniform();
        // A cosine of amplitude a is a/2 at +j and its conjugate at -j.
        let c = Complex64::from_polar(0.5 * amplitude, phase);
        spec[j] = c;
        spec[m - j] = c.conj();
    }
    FftPlanner::<f64>::new()
        .plan_fft_inverse(m)
        .process(&mut spec);
    Turbulence::new(SPACING, spec.iter().map(|c| c.re).collect(), scale)
}

/// Steele's SplitMix64: a small, fast, fully specified generator.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform on `[0, 1)` from the top 53 bits.
    fn uniform(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The spectrum integrates to 1; the field's variance is the
    /// integral over its band (just under 1); the same seed gives the
    /// same field, another seed another; and its spectrum, averaged over
    /// segments, follows the von Karman spectrum to 10 % over a decade.
    #[test]
    fn field_has_the_von_karman_spectrum() {
        let scale = 10.0;
        // int_0^inf Phi dW by substitution W = tan(u) / scale.
        let n = 200_000;
        let integral: f64 = (0..n)
            .map(|i| {
                let u = (i as f64 + 0.5) / n as f64 * 0.5 * PI;
                let w = u.tan() / scale;
                spectrum(scale, w) / (scale * u.cos() * u.cos()) * (0.5 * PI / n as f64)
            })
            .sum();
        assert!((integral - 1.0).abs() < 1e-3, "{integral}");
        let f = von_karman(scale, 200_000.0, 7);
        let var = f.samples.iter().map(|x| x * x).sum::<f64>() / f.samples.len() as f64;
        assert!(var > 0.9 && var < 1.0, "{var}");
        assert_eq!(f.samples, von_karman(scale, 200_000.0, 7).samples);
        assert_ne!(
            f.samples[..100],
            von_karman(scale, 200_000.0, 8).samples[..100]
        );
        // Averaged periodogram (Welch) on 128 segments of 8192 samples,
        // Hann window.
        let seg = 8192;
        let mut planner = FftPlanner::<f64>::new();
        let fft = planner.plan_fft_forward(seg);
        let window: Vec<f64> = (0..seg)
            .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / seg as f64).cos())
            .collect();
        let norm: f64 = window.iter().map(|w| w * w).sum();
        let mut psd = vec![0.0; seg / 2];
        let segments = f.samples.len() / seg;
        for s in 0..segments {
            let mut buf: Vec<Complex64> = (0..seg)
                .map(|i| Complex64::new(f.samples[s * seg + i] * window[i], 0.0))
                .collect();
            fft.process(&mut buf);
            for j in 1..seg / 2 {
                // One-sided density per unit wavenumber.
                psd[j] += 2.0 * buf[j].norm_sqr() * SPACING / (2.0 * PI * norm) / segments as f64;
            }
        }
        let dw = 2.0 * PI / (seg as f64 * SPACING);
        // A decade from W = 0.1 / L, in bands of 8 bins.
        let (lo, hi) = ((0.1 / scale / dw) as usize, (1.0 / scale / dw) as usize);
        for j in (lo.max(4)..hi).step_by(8) {
            let band = (j..j + 8).map(|i| psd[i]).sum::<f64>() / 8.0;
            let model = (j..j + 8)
                .map(|i| spectrum(scale, i as f64 * dw))
                .sum::<f64>()
                / 8.0;
            assert!(
                (band / model - 1.0).abs() < 0.1,
                "W = {}: {band} {model}",
                j as f64 * dw
            );
        }
    }
}
