//! The classical flutter of the typical section (Theodorsen's
//! aerodynamics, V-g and p-k): `aeroflutter theodorsen`, `af.theodorsen`.

use super::classical_json;
use crate::config::Resolved;
use crate::theory::flutter::{FlutterPoint, pk_flutter, pk_track, vg_flutter};
use serde_json::json;

/// The classical flutter point and the p-k curves of a section.
#[derive(Debug, Clone)]
pub struct TheodorsenReport {
    /// V-g flutter point.
    pub vg: Option<FlutterPoint>,
    /// p-k flutter point.
    pub pk: Option<FlutterPoint>,
    /// Speeds of the p-k curves (up to 1.5 times the flutter speed).
    pub speeds: Vec<f64>,
    /// Damping of the two modes at each speed, `[mode][speed]`.
    pub damping: [Vec<f64>; 2],
    /// Frequency `w / w_alpha` of the two modes at each speed.
    pub frequency: [Vec<f64>; 2],
    /// `theodorsen.json`.
    pub doc: serde_json::Value,
}

/// The V-g point as the short document `theodorsen --json` prints:
/// `flutter_speed`, `reduced_frequency`, `flutter_frequency` (null when the
/// section does not flutter).
pub fn point_json(report: &TheodorsenReport) -> serde_json::Value {
    classical_json(report.vg)
}

/// Computes the classical flutter point and the p-k curves.
pub fn theodorsen(resolved: &Resolved) -> TheodorsenReport {
    let section = resolved.case.section;
    let vg = vg_flutter(&section);
    let pk = pk_flutter(&section);
    let v_max = vg.map(|p| 1.5 * p.reduced_velocity).unwrap_or(5.0);
    let speeds: Vec<f64> = (1..=300).map(|i| v_max * i as f64 / 300.0).collect();
    let modes = pk_track(&section, &speeds);
    let column = |m: usize, damping: bool| -> Vec<f64> {
        modes
            .iter()
            .map(|ms| {
                if damping {
                    ms[m].damping
                } else {
                    ms[m].frequency
                }
            })
            .collect()
    };
    let damping = [column(0, true), column(1, true)];
    let frequency = [column(0, false), column(1, false)];
    let doc = json!({
        "vg": classical_json(vg),
        "pk": classical_json(pk),
        "section": resolved.file.section,
        "pk_curves": {
            "reduced_velocity": speeds,
            "damping": damping,
            "frequency": frequency,
        },
        "units": {"flutter_speed": "U / (b w_alpha)", "reduced_frequency": "w b / U", "flutter_frequency": "w / w_alpha"},
    });
    TheodorsenReport {
        vg,
        pk,
        speeds,
        damping,
        frequency,
        doc,
    }
}
