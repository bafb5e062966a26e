//! A section with pitch freeplay has no single flutter speed: inside the
//! dead zone its linearisation has no pitch stiffness, and its limit cycles
//! start below the flutter speed of the section without the dead zone.
//! This module gives what can be said instead: the flutter speed of the
//! stiff section, and the onset of limit cycles from the describing
//! function of the freeplay spring.
//!
//! **Describing function.** A pitch oscillation of amplitude `A` about the
//! centre of a freeplay of half-width `delta` sees, in its first harmonic,
//! the stiffness `kappa(A) k_alpha` with
//! `kappa = 1 - (2 / pi) (asin(r) + r sqrt(1 - r^2))`, `r = delta / A`
//! (0 at `A = delta`, rising to 1 as `A` grows). The equivalent linear
//! section has the pitch frequency `sqrt(kappa) w_alpha`, so its frequency
//! ratio is `wbar / sqrt(kappa)` and its flutter speed, in the section's own
//! `V = U / (b w_alpha)`, is `sqrt(kappa)` times its flutter speed in its
//! own units. A limit cycle of amplitude `A` sits where the speed equals
//! that flutter speed; the lowest such speed is the describing function's
//! onset of limit cycles. The describing function is of an oscillation
//! about the freeplay's centre (no static offset, preset angle 0).
//!
//! **A flap's freeplay** (`flap.freeplay_deg`) is described the same way
//! with the flap's amplitude: its equivalent section has the flap frequency
//! `sqrt(kappa) w_beta` (and the same viscous coefficient, so the damping
//! ratio over `sqrt(kappa)`); `w_alpha`, and so `V`, are unchanged. A
//! section with both freeplays is described by its pitch freeplay only.

use super::{LinearOptions, StabilityError, eigen_flutter};
use crate::Case;

/// One point of the describing-function curve.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct DescribingPoint {
    /// Equivalent stiffness of the spring with the freeplay over its own
    /// (`k_alpha`, or `k_beta` for a flap's freeplay).
    pub stiffness_ratio: f64,
    /// Pitch amplitude of the oscillation, radians (`None` for a flap's
    /// freeplay, whose amplitude is `flap_amplitude`).
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub pitch_amplitude: Option<f64>,
    /// The same in degrees.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub pitch_amplitude_deg: Option<f64>,
    /// Flap amplitude of the oscillation, radians (a flap's freeplay only).
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub flap_amplitude: Option<f64>,
    /// The same in degrees.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub flap_amplitude_deg: Option<f64>,
    /// Reduced velocity at which the equivalent section flutters.
    pub reduced_velocity: f64,
    /// Its flutter frequency over the section's `w_alpha`.
    pub frequency: f64,
}

/// What the linear analyses can say about a section with freeplay.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct FreeplayAnalysis {
    /// Freeplay half-width, radians.
    pub freeplay: f64,
    /// The flutter speed of the section without the dead zone (`None`:
    /// none found).
    pub stiff_flutter_speed: Option<f64>,
    /// The lowest speed of a limit cycle by the describing function.
    pub onset_speed: Option<f64>,
    /// Its amplitude, radians, of the coordinate with the freeplay (the
    /// pitch, or the flap).
    pub onset_pitch_amplitude: Option<f64>,
    /// Which coordinate has the freeplay: `alpha` or `beta`.
    pub coordinate: &'static str,
    /// The describing-function curve, by increasing amplitude.
    pub curve: Vec<DescribingPoint>,
}

/// `kappa(A)` of a freeplay of half-width `delta` (see the module docs).
pub fn equivalent_stiffness(delta: f64, amplitude: f64) -> f64 {
    if amplitude <= delta {
        return 0.0;
    }
    let r = delta / amplitude;
    1.0 - (2.0 / std::f64::consts::PI) * (r.asin() + r * (1.0 - r * r).sqrt())
}

/// The amplitude at which [`equivalent_stiffness`] is `kappa` (bisection).
pub fn amplitude_for(delta: f64, kappa: f64) -> f64 {
    // kappa rises monotonically with A; bracket in r = delta / A.
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for _ in 0..80 {
        let r = 0.5 * (lo + hi);
        if equivalent_stiffness(delta, delta / r) > kappa {
            lo = r;
        } else {
            hi = r;
        }
    }
    delta / (0.5 * (lo + hi))
}

/// The section of `case` without its freeplay (the pitch spring linear
/// from zero deflection).
pub fn without_freeplay(case: &Case) -> Case {
    let mut c = case.clone();
    c.springs.pitch_freeplay = 0.0;
    c.springs.flap_freeplay = 0.0;
    c
}

/// The stiff section's flutter speed and the describing function's curve
/// on 24 stiffness ratios from 0.02 to 0.97 (denser at the low end, where
/// the onset lies), at the case's
/// discretisation and preset angle 0.
pub fn freeplay_analysis(case: &Case, options: &LinearOptions) -> FreeplayAnalysis {
    let flap = case.springs.pitch_freeplay == 0.0 && case.springs.flap_freeplay != 0.0;
    let delta = if flap {
        case.springs.flap_freeplay
    } else {
        case.springs.pitch_freeplay
    };
    let mut stiff = without_freeplay(case);
    stiff.preset_angle = 0.0;
    let stiff_flutter_speed = eigen_flutter(&stiff, options).ok().map(|f| f.flutter_speed);
    let mut curve = Vec::new();
    // A flap's onset lies at a smaller stiffness ratio: a denser grid from
    // lower down, and the minimum refined.
    let (count, first) = if flap { (48, 0.005) } else { (24, 0.02) };
    let mut kappas: Vec<f64> = (0..count)
        .map(|i| first + (0.97 - first) * (f64::from(i) / f64::from(count - 1)).powi(2))
        .collect();
    if flap {
        kappas.extend(refined_minimum(&stiff, options, &kappas));
    }
    for kappa in kappas {
        if let Ok(p) = equivalent_point(&stiff, options, kappa, flap) {
            let amplitude = amplitude_for(delta, kappa);
            let (pitch, flap) = if flap {
                (None, Some(amplitude))
            } else {
                (Some(amplitude), None)
            };
            curve.push(DescribingPoint {
                stiffness_ratio: kappa,
                pitch_amplitude: pitch,
                pitch_amplitude_deg: pitch.map(f64::to_degrees),
                flap_amplitude: flap,
                flap_amplitude_deg: flap.map(f64::to_degrees),
                reduced_velocity: p.0,
                frequency: p.1,
            });
        }
    }
    let amplitude = |p: &DescribingPoint| p.pitch_amplitude.or(p.flap_amplitude).unwrap_or(0.0);
    curve.sort_by(|a, b| amplitude(a).total_cmp(&amplitude(b)));
    let onset = curve
        .iter()
        .min_by(|a, b| a.reduced_velocity.total_cmp(&b.reduced_velocity));
    FreeplayAnalysis {
        freeplay: delta,
        stiff_flutter_speed,
        onset_speed: onset.map(|p| p.reduced_velocity),
        onset_pitch_amplitude: onset.map(amplitude),
        coordinate: if flap { "beta" } else { "alpha" },
        curve,
    }
}

/// The flutter speed and frequency (in the section's `w_alpha`) of the
/// stiff section with the stiffness of its freeplay's spring scaled by
/// `kappa`: the pitch's (the frequency ratio over `sqrt(kappa)`, and the
/// speed and frequency back in the stiff section's `w_alpha`), or with
/// `flap` the hinge's (the flap's frequency times `sqrt(kappa)`, `V`
/// unchanged); the viscous coefficient kept.
fn equivalent_point(
    stiff: &Case,
    options: &LinearOptions,
    kappa: f64,
    flap: bool,
) -> Result<(f64, f64), StabilityError> {
    let root = kappa.sqrt();
    let mut c = stiff.clone();
    let scale = if flap {
        if let Some(f) = c.section.flap.as_mut() {
            f.frequency_ratio *= root;
        }
        c.springs.flap_damping = stiff.springs.flap_damping / root;
        1.0
    } else {
        c.section.frequency_ratio = stiff.section.frequency_ratio / root;
        c.springs.pitch_damping = stiff.springs.pitch_damping / root;
        root
    };
    let f = eigen_flutter(&c, options)?;
    Ok((scale * f.flutter_speed, scale * f.flutter_frequency))
}

/// The stiffness ratio of the lowest flutter speed of the flap's
/// equivalent sections: a golden-section search of the bracket round the
/// minimum on the grid `kappas` (to 1e-4 in `kappa`).
fn refined_minimum(stiff: &Case, options: &LinearOptions, kappas: &[f64]) -> Option<f64> {
    let speed = |k: f64| equivalent_point(stiff, options, k, true).map_or(f64::INFINITY, |p| p.0);
    let speeds: Vec<f64> = kappas.iter().map(|&k| speed(k)).collect();
    let i = (0..speeds.len()).min_by(|&a, &b| speeds[a].total_cmp(&speeds[b]))?;
    if !speeds[i].is_finite() {
        return None;
    }
    let (mut a, mut b) = (
        kappas[i.saturating_sub(1)],
        kappas[(i + 1).min(kappas.len() - 1)],
    );
    let g = 0.5 * (5f64.sqrt() - 1.0);
    while b - a > 1e-4 {
        let (c, d) = (b - g * (b - a), a + g * (b - a));
        if speed(c) < speed(d) {
            b = d;
        } else {
            a = c;
        }
    }
    Some(0.5 * (a + b))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The describing function against its limits and a direct first-
    /// harmonic projection of the freeplay moment.
    #[test]
    fn describing_function_of_the_freeplay() {
        let delta = 0.02;
        assert_eq!(equivalent_stiffness(delta, delta), 0.0);
        // Far outside: 1 - 4 r / pi to second order in r = delta / A.
        let r: f64 = 1e-4;
        let far = equivalent_stiffness(delta, delta / r);
        assert!(
            (far - (1.0 - 4.0 * r / std::f64::consts::PI)).abs() < 1e-10,
            "{far}"
        );
        for a in [0.025, 0.04, 0.1] {
            // kappa = (1 / (pi A)) int_0^{2 pi} f(A sin t) sin t dt.
            let n = 200_000;
            let mut sum = 0.0;
            for k in 0..n {
                let t = 2.0 * std::f64::consts::PI * (k as f64 + 0.5) / n as f64;
                let x = a * t.sin();
                let f = if x.abs() <= delta {
                    0.0
                } else {
                    x - delta.copysign(x)
                };
                sum += f * t.sin();
            }
            let direct = sum * 2.0 / (n as f64 * a);
            let k = equivalent_stiffness(delta, a);
            assert!((k - direct).abs() < 1e-6, "{a}: {k} vs {direct}");
            assert!((amplitude_for(delta, k) - a).abs() < 1e-9 * a);
        }
    }
}
