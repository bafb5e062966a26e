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
//! by one inverse FFT, up to a cutoff ([`MAX_REDUCED_FREQUENCY`]). Its variance is the spectrum's
//! integral over that band, just under 1.

use super::gust::Turbulence;
use num_complex::Complex64;
use rustfft::FftPlanner;
use std::f64::consts::PI;

/// Sample spacing of the field, element lengths.
pub const SPACING: f64 = 0.5;

/// The largest reduced frequency synthesised, `k = W b` (the wavenumber
/// `W` per element length): 4, a wavelength of 0.8 chords, which the
/// lattice's time step (one element of travel) resolves in 8 `Nel / 20`
/// steps. Shorter waves are resolved neither by the time step nor by the
/// plate (Sears's function falls like `1 / sqrt(k)`); left in, they only
/// cost corrector iterations (4.4 a step instead of 1.1 at 20 elements,
/// measured). They carry a few per cent of the variance (4 % at a scale of
/// 10 chords), which the field then lacks.
pub const MAX_REDUCED_FREQUENCY: f64 = 4.0;

/// The von Karman spectrum `Phi(W)` of unit variance, scale `scale`.
pub fn spectrum(scale: f64, wavenumber: f64) -> f64 {
    let x = 1.339 * scale * wavenumber;
    scale / PI * (1.0 + 8.0 / 3.0 * x * x) / (1.0 + x * x).powf(11.0 / 6.0)
}

/// A field of scale `scale` covering at least `length` (element lengths),
/// from `seed`, its wavenumbers up to `cutoff` (radians per element
/// length; `2 MAX_REDUCED_FREQUENCY / Nel` for a plate of `Nel` elements).
pub fn von_karman(scale: f64, length: f64, seed: u64, cutoff: f64) -> Turbulence {
    let m = ((2.0 * length.max(1.0) / SPACING).ceil() as usize)
        .max(64)
        .next_power_of_two();
    let period = m as f64 * SPACING;
    let dw = 2.0 * PI / period;
    let mut rng = SplitMix64(seed);
    let mut spec = vec![Complex64::new(0.0, 0.0); m];
    for j in 1..m / 2 {
        if j as f64 * dw > cutoff {
            break;
        }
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

/// Welch's estimate of the one-sided spectrum of `samples` (spaced
/// `spacing`), per unit wavenumber: the periodograms of consecutive
/// segments of `segment` samples under a Hann window, averaged.
/// Returns `(W, Phi)` for the segment's wavenumbers `W > 0`.
pub fn welch(samples: &[f64], spacing: f64, segment: usize) -> Vec<(f64, f64)> {
    let segments = samples.len() / segment;
    if segments == 0 || segment < 4 {
        return Vec::new();
    }
    let fft = FftPlanner::<f64>::new().plan_fft_forward(segment);
    let window: Vec<f64> = (0..segment)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / segment as f64).cos())
        .collect();
    let norm: f64 = window.iter().map(|w| w * w).sum();
    let mut psd = vec![0.0; segment / 2];
    for s in 0..segments {
        let mut buf: Vec<Complex64> = (0..segment)
            .map(|i| Complex64::new(samples[s * segment + i] * window[i], 0.0))
            .collect();
        fft.process(&mut buf);
        for j in 1..segment / 2 {
            psd[j] += 2.0 * buf[j].norm_sqr() * spacing / (2.0 * PI * norm) / segments as f64;
        }
    }
    let dw = 2.0 * PI / (segment as f64 * spacing);
    (1..segment / 2).map(|j| (j as f64 * dw, psd[j])).collect()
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
        let cutoff = 0.5 * PI;
        let f = von_karman(scale, 200_000.0, 7, cutoff);
        let var = f.samples.iter().map(|x| x * x).sum::<f64>() / f.samples.len() as f64;
        // The spectrum's integral up to the cutoff, by the same
        // substitution (u up to atan(scale cutoff)).
        let top = (scale * cutoff).atan();
        let band: f64 = (0..n)
            .map(|i| {
                let u = (i as f64 + 0.5) / n as f64 * top;
                let w = u.tan() / scale;
                spectrum(scale, w) / (scale * u.cos() * u.cos()) * (top / n as f64)
            })
            .sum();
        assert!((var / band - 1.0).abs() < 0.01, "{var} {band}");
        assert!(band > 0.8 && band < 1.0, "{band}");
        assert_eq!(f.samples, von_karman(scale, 200_000.0, 7, cutoff).samples);
        assert_ne!(
            f.samples[..100],
            von_karman(scale, 200_000.0, 8, cutoff).samples[..100]
        );
        // Welch's estimate on 128 segments of 8192 samples.
        let seg = 8192;
        let psd: Vec<f64> = std::iter::once(0.0)
            .chain(welch(&f.samples, SPACING, seg).into_iter().map(|(_, p)| p))
            .collect();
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
