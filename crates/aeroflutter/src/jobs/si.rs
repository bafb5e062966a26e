//! A rig's results in its own units (m/s, Hz, mm, degrees), beside the
//! nondimensional ones, with the unit in every name.

use crate::rig::Rig;
use serde::Serialize;

/// A flutter point in SI (flattened into `flutter.json` and
/// `stability.json` results of a rig).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FlutterSi {
    /// The flutter speed, m/s.
    pub flutter_speed_m_s: f64,
    /// The flutter frequency, Hz.
    pub flutter_frequency_hz: f64,
    /// The flutter speed extrapolated in the elements, m/s (`null`
    /// without an estimate).
    pub extrapolated_flutter_speed_m_s: Option<f64>,
}

impl FlutterSi {
    /// The flutter point `(V_F, w_F / w_alpha)` and its extrapolation
    /// `extrapolated` (a reduced velocity) on `rig`.
    pub fn of(rig: &Rig, speed: f64, frequency: f64, extrapolated: Option<f64>) -> Self {
        FlutterSi {
            flutter_speed_m_s: rig.speed_m_s(speed),
            flutter_frequency_hz: rig.frequency_hz(frequency),
            extrapolated_flutter_speed_m_s: extrapolated.map(|v| rig.speed_m_s(v)),
        }
    }
}

/// A limit cycle in SI (`lco.json` of a rig).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CycleSi {
    /// The flow speed, m/s.
    pub speed_m_s: f64,
    /// The cycle's frequency, Hz.
    pub frequency_hz: f64,
    /// Plunge amplitude (half the peak-to-peak), mm.
    pub plunge_amplitude_mm: f64,
    /// Pitch amplitude (half the peak-to-peak), degrees.
    pub pitch_amplitude_deg: f64,
    /// The largest pitch over the cycle, degrees (an asymmetric spring
    /// makes it differ from minus the smallest).
    pub alpha_max_deg: f64,
    /// The smallest pitch over the cycle, degrees.
    pub alpha_min_deg: f64,
}

impl CycleSi {
    /// The cycle at reduced velocity `speed`, frequency `frequency` (over
    /// `w_alpha`), plunge amplitude `plunge_over_b` (semichords) and pitch
    /// extremes `(min, max)` (radians, from the preset angle) on `rig`.
    pub fn of(
        rig: &Rig,
        speed: f64,
        frequency: f64,
        plunge_over_b: f64,
        (min, max): (f64, f64),
    ) -> Self {
        CycleSi {
            speed_m_s: rig.speed_m_s(speed),
            frequency_hz: rig.frequency_hz(frequency),
            plunge_amplitude_mm: rig.length_mm(plunge_over_b),
            pitch_amplitude_deg: (0.5 * (max - min)).to_degrees(),
            alpha_max_deg: max.to_degrees(),
            alpha_min_deg: min.to_degrees(),
        }
    }
}
