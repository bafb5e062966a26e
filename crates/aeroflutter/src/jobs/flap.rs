//! The flap's part of `summary.json`: its deflection and hinge moment over
//! the statistics window and, for a driven flap (`flap.motion =
//! "harmonic"`), the first harmonics of the loads per unit deflection, in
//! amplitude and phase (a flap's transfer functions, for validation and
//! for an actuator's loads).

use crate::Case;
use crate::history::{History, mean_amplitude};
use crate::section::FlapMotion;
use serde::Serialize;

/// The first harmonic of one load per unit flap deflection.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Harmonic {
    /// Amplitude per radian of flap.
    pub amplitude: f64,
    /// Phase relative to the flap's deflection, radians (positive: the load
    /// leads).
    pub phase: f64,
    /// The same in degrees.
    pub phase_deg: f64,
}

/// The loads' first harmonics of a driven flap.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FlapHarmonics {
    /// Reduced frequency `k = w b / U`.
    pub reduced_frequency: f64,
    /// Whole periods measured.
    pub periods: usize,
    /// Lift, `cl` per radian of flap.
    pub cl: Harmonic,
    /// Moment about the elastic axis, `cm` per radian.
    pub cm: Harmonic,
    /// Hinge moment, `ch` per radian.
    pub ch: Harmonic,
}

/// The flap's statistics of `summary.json`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FlapSummary {
    /// `free`, `fixed` or `harmonic`.
    pub motion: &'static str,
    /// Mean deflection from the preset, radians.
    pub beta_mean: f64,
    /// Half the peak-to-peak deflection, radians.
    pub beta_amplitude: f64,
    /// Mean hinge-moment coefficient.
    pub ch_mean: f64,
    /// Half its peak-to-peak.
    pub ch_amplitude: f64,
    /// A driven flap's loads per unit deflection (`null` otherwise).
    pub harmonics: Option<FlapHarmonics>,
}

/// The flap's summary of a run of `case` (`None` without a flap), over the
/// rows from `from`, or, for a driven flap, over the most whole periods of
/// its last quarter.
pub fn flap_summary(case: &Case, history: &History, from: usize) -> Option<FlapSummary> {
    let flap = case.section.flap?;
    if history.beta.len() != history.len() || history.is_empty() {
        return None;
    }
    let (motion, harmonic) = match flap.motion {
        FlapMotion::Free => ("free", None),
        FlapMotion::Fixed => ("fixed", None),
        FlapMotion::Harmonic {
            reduced_frequency, ..
        } => ("harmonic", Some(reduced_frequency)),
    };
    let period = harmonic.map(|k| std::f64::consts::PI * case.aero.elements as f64 / k);
    let from = match period {
        Some(p) => history.statistics_start(Some(p)),
        None => from,
    };
    let beta = mean_amplitude(&history.beta[from..]);
    let ch = mean_amplitude(&history.ch[from..]);
    let harmonics = harmonic.zip(period).and_then(|(k, p)| {
        let dt = history.time.get(1).copied().unwrap_or(1.0) - history.time[0];
        let rows = history.len() - from;
        let periods = (rows as f64 * dt / p).round() as usize;
        (periods >= 1).then(|| {
            let w = 2.0 * std::f64::consts::PI / p;
            let times = &history.time[from..];
            // Fourier coefficients over whole periods; beta's sets the
            // reference phase.
            let coefficients = |x: &[f64]| {
                let (s, c) = crate::history::fourier_sums(times, x, w);
                num_complex::Complex64::new(s, c)
            };
            let reference = coefficients(&history.beta[from..]);
            let of = |x: &[f64]| {
                let r = coefficients(x) / reference;
                Harmonic {
                    amplitude: r.norm(),
                    phase: r.arg(),
                    phase_deg: r.arg().to_degrees(),
                }
            };
            FlapHarmonics {
                reduced_frequency: k,
                periods,
                cl: of(&history.cl[from..]),
                cm: of(&history.cm[from..]),
                ch: of(&history.ch[from..]),
            }
        })
    });
    Some(FlapSummary {
        motion,
        beta_mean: beta.mean,
        beta_amplitude: beta.amplitude,
        ch_mean: ch.mean,
        ch_amplitude: ch.amplitude,
        harmonics,
    })
}
