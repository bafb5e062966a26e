//! Amplitude spectra of sampled signals (4-term Blackman-Harris window,
//! side lobes below -92 dB, zero-padded FFT) and their peaks, with the side
//! lobes and the main lobe of a stronger peak rejected.

use rustfft::FftPlanner;
use rustfft::num_complex::Complex64;

/// A spectral peak.
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// Frequency, radians per unit of the sample time.
    pub frequency: f64,
    /// Amplitude of the sinusoid it stands for (window-corrected).
    pub amplitude: f64,
}

/// One-sided amplitude spectrum of `x` (mean removed) sampled every `dt`:
/// `(frequencies in rad per unit time, amplitudes)`, scaled so that a
/// sinusoid of amplitude `A` shows a peak of about `A`.
pub fn amplitude_spectrum(x: &[f64], dt: f64) -> (Vec<f64>, Vec<f64>) {
    let n = x.len();
    if n < 4 {
        return (Vec::new(), Vec::new());
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let w: Vec<f64> = (0..n)
        .map(|i| {
            let t = 2.0 * std::f64::consts::PI * i as f64 / (n - 1) as f64;
            0.35875 - 0.48829 * t.cos() + 0.14128 * (2.0 * t).cos() - 0.01168 * (3.0 * t).cos()
        })
        .collect();
    let wsum: f64 = w.iter().sum();
    let m = (4 * n).next_power_of_two();
    let mut buf: Vec<Complex64> = (0..m)
        .map(|i| {
            if i < n {
                Complex64::new((x[i] - mean) * w[i], 0.0)
            } else {
                Complex64::new(0.0, 0.0)
            }
        })
        .collect();
    FftPlanner::new().plan_fft_forward(m).process(&mut buf);
    let half = m / 2 + 1;
    let df = 2.0 * std::f64::consts::PI / (m as f64 * dt);
    let freqs = (0..half).map(|k| k as f64 * df).collect();
    let amps = buf[..half].iter().map(|c| 2.0 * c.norm() / wsum).collect();
    (freqs, amps)
}

/// Half-width of the window's main lobe for `n` samples every `dt`, in rad
/// per unit time (four bins of the unpadded transform for Blackman-Harris).
pub fn main_lobe(n: usize, dt: f64) -> f64 {
    4.0 * 2.0 * std::f64::consts::PI / (n.max(1) as f64 * dt)
}

/// Local maxima of the spectrum above `relative` times its largest value,
/// refined by parabolic interpolation, largest first, at most `most`; a
/// maximum within `lobe` (see [`main_lobe`]) of a larger one is the same
/// peak's lobe and is dropped.
pub fn peaks(freqs: &[f64], amps: &[f64], relative: f64, most: usize, lobe: f64) -> Vec<Peak> {
    let top = amps.iter().skip(1).fold(0.0f64, |m, &a| m.max(a));
    let mut candidates = Vec::new();
    for k in 2..amps.len().saturating_sub(1) {
        let (a, b, c) = (amps[k - 1], amps[k], amps[k + 1]);
        if b > a && b >= c && b >= relative * top {
            let den = a - 2.0 * b + c;
            let off = if den != 0.0 { 0.5 * (a - c) / den } else { 0.0 };
            let df = freqs[1] - freqs[0];
            candidates.push(Peak {
                frequency: freqs[k] + off * df,
                amplitude: b - 0.25 * (a - c) * off,
            });
        }
    }
    candidates.sort_by(|p, q| q.amplitude.total_cmp(&p.amplitude));
    let mut out: Vec<Peak> = Vec::new();
    for p in candidates {
        if out.len() >= most {
            break;
        }
        if out.iter().all(|q| (q.frequency - p.frequency).abs() > lobe) {
            out.push(p);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_sinusoids_give_two_peaks_at_their_frequencies_and_amplitudes() {
        let (w1, w2) = (0.05, 0.13);
        let x: Vec<f64> = (0..4000)
            .map(|i| 1.0 + 0.8 * (w1 * i as f64).sin() + 0.2 * (w2 * i as f64 + 1.0).cos())
            .collect();
        let (f, a) = amplitude_spectrum(&x, 1.0);
        let p = peaks(&f, &a, 0.05, 5, main_lobe(x.len(), 1.0));
        assert!(p.len() >= 2, "{p:?}");
        assert!(
            (p[0].frequency / w1 - 1.0).abs() < 2e-3 && (p[0].amplitude - 0.8).abs() < 0.02,
            "{p:?}"
        );
        assert!(
            (p[1].frequency / w2 - 1.0).abs() < 2e-3 && (p[1].amplitude - 0.2).abs() < 0.01,
            "{p:?}"
        );
    }

    /// A pure tone over a non-integer number of periods has one peak down
    /// to -80 dB (no side lobes taken for peaks), and a tone 60 dB weaker
    /// beside it is still found.
    #[test]
    fn side_lobes_are_not_peaks_and_weak_tones_are() {
        let n = 3000;
        let w1 = 0.0761;
        let one: Vec<f64> = (0..n).map(|i| (w1 * i as f64).sin()).collect();
        let (f, a) = amplitude_spectrum(&one, 1.0);
        let p = peaks(&f, &a, 1e-4, 8, main_lobe(n, 1.0));
        assert_eq!(p.len(), 1, "{p:?}");
        let w2 = 0.0761 * 2.7;
        let two: Vec<f64> = (0..n)
            .map(|i| (w1 * i as f64).sin() + 1e-3 * (w2 * i as f64).cos())
            .collect();
        let (f, a) = amplitude_spectrum(&two, 1.0);
        let p = peaks(&f, &a, 1e-4, 8, main_lobe(n, 1.0));
        assert_eq!(p.len(), 2, "{p:?}");
        assert!(
            (p[1].frequency / w2 - 1.0).abs() < 1e-3 && (p[1].amplitude / 1e-3 - 1.0).abs() < 0.02,
            "{p:?}"
        );
    }
}
