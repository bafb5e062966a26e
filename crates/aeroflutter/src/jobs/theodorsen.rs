//! The classical flutter of the typical section (Theodorsen's
//! aerodynamics, V-g and p-k): `aeroflutter theodorsen`, `af.theodorsen`.

use super::ClassicalPoint;
use crate::config::{Resolved, SectionKeys};
use crate::theory::flutter::{FlutterPoint, pk_flutter, pk_track, vg_flutter};
use serde::Serialize;

/// The p-k curves of `theodorsen.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PkCurves {
    /// Speeds `V = U / (b w_alpha)` (up to 1.5 times the flutter speed).
    pub reduced_velocity: Vec<f64>,
    /// Damping of the two modes at each speed, `[mode][speed]`.
    pub damping: [Vec<f64>; 2],
    /// Frequency `w / w_alpha` of the two modes at each speed.
    pub frequency: [Vec<f64>; 2],
}

/// What the fields of `theodorsen.json` mean.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ClassicalUnits {
    /// Of `flutter_speed`.
    pub flutter_speed: &'static str,
    /// Of `reduced_frequency`.
    pub reduced_frequency: &'static str,
    /// Of `flutter_frequency`.
    pub flutter_frequency: &'static str,
}

/// `theodorsen.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TheodorsenDocument {
    /// The V-g flutter point (`null`: no flutter).
    pub vg: Option<ClassicalPoint>,
    /// The p-k flutter point.
    pub pk: Option<ClassicalPoint>,
    /// The section's keys.
    pub section: SectionKeys,
    /// The p-k curves.
    pub pk_curves: PkCurves,
    /// What the fields mean.
    pub units: ClassicalUnits,
}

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
    pub document: TheodorsenDocument,
}

/// The V-g point as the short document `theodorsen --json` prints:
/// `flutter_speed`, `reduced_frequency`, `flutter_frequency` (null when the
/// section does not flutter).
pub fn point_json(report: &TheodorsenReport) -> Option<ClassicalPoint> {
    ClassicalPoint::of(report.vg)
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
    let document = TheodorsenDocument {
        vg: ClassicalPoint::of(vg),
        pk: ClassicalPoint::of(pk),
        section: resolved.file.section.clone(),
        pk_curves: PkCurves {
            reduced_velocity: speeds.clone(),
            damping: damping.clone(),
            frequency: frequency.clone(),
        },
        units: ClassicalUnits {
            flutter_speed: "U / (b w_alpha)",
            reduced_frequency: "w b / U",
            flutter_frequency: "w / w_alpha",
        },
    };
    TheodorsenReport {
        vg,
        pk,
        speeds,
        damping,
        frequency,
        document,
    }
}
