//! `[flap]`: the trailing-edge flap's keys, their checks, and the hinge
//! moved onto the nearest element boundary (where the vortex lattice can
//! hinge it).

use super::schema::{CaseFile, FlapKeys};
use crate::aero::Plate;
use crate::section::{Flap, FlapMotion};

/// The hinge of `[flap]` moved onto the nearest element boundary of a
/// plate of `elements` elements: writes the moved hinge into `file` (so
/// that `case.resolved.toml` says where it is) and returns the warning
/// when it moved.
pub(super) fn snap_hinge(file: &mut CaseFile, elements: usize) -> Option<String> {
    let given = file.flap.hinge;
    if !has_flap(&file.flap) || !given.is_finite() || given.abs() >= 1.0 || elements == 0 {
        return None;
    }
    let k = Plate::flap_start_for(elements, given);
    if k < 2 || elements - k.min(elements) < 2 {
        // Left where it is: `flap_of` says why it cannot be.
        return None;
    }
    let snapped = 2.0 * k as f64 / elements as f64 - 1.0;
    file.flap.hinge = snapped;
    ((snapped - given).abs() > 1e-12).then(|| {
        format!(
            "warning: flap.hinge = {given} moved to {snapped} (the nearest boundary of the \
             {elements} elements, after element {k}): the lattice hinges the flap between \
             elements; choose aero.elements so that (1 + hinge) elements / 2 is whole to keep it"
        )
    })
}

/// Whether `[flap]` asks for a flap (its hinge inside the chord).
fn has_flap(k: &FlapKeys) -> bool {
    k.hinge != 1.0
}

/// The flap of `[flap]` (`None` without one), checking every key; the
/// problems go to `problems`, each naming its key.
pub(super) fn flap_of(f: &CaseFile, elements: usize, problems: &mut Vec<String>) -> Option<Flap> {
    let k = &f.flap;
    if !has_flap(k) {
        let defaults = FlapKeys::default();
        let table = toml::Table::try_from(k).unwrap_or_default();
        let base = toml::Table::try_from(&defaults).unwrap_or_default();
        for (key, v) in &table {
            if base.get(key) != Some(v) {
                problems.push(format!(
                    "flap.{key} = {v}: a flap key needs flap.hinge (the hinge's position, \
                     semichords from mid-chord, -1 < hinge < 1); without it the section has no flap"
                ));
            }
        }
        return None;
    }
    if k.hinge.is_finite() && k.hinge.abs() < 1.0 && elements > 0 {
        let start = Plate::flap_start_for(elements, k.hinge);
        if start < 2 || elements - start.min(elements) < 2 {
            problems.push(format!(
                "flap.hinge = {}: leaves {} of the {elements} elements ahead of the hinge and {} on \
                 the flap; each part needs at least 2 (move the hinge or raise aero.elements)",
                k.hinge,
                start,
                elements.saturating_sub(start)
            ));
        }
    }
    if !(k.radius_of_gyration.is_finite() && k.radius_of_gyration > 0.0) {
        problems.push(format!(
            "flap.radius_of_gyration = {}: must be a finite number > 0 (the flap's radius of \
             gyration about its hinge, semichords: its inertia must be positive)",
            k.radius_of_gyration
        ));
    }
    if !(k.frequency_ratio.is_finite() && k.frequency_ratio >= 0.0) {
        problems.push(format!(
            "flap.frequency_ratio = {}: must be a finite number >= 0 (w_beta / w_alpha: the \
             hinge stiffness cannot be negative)",
            k.frequency_ratio
        ));
    }
    for (key, z) in [("flap.damping", k.damping)] {
        if !(z.is_finite() && (0.0..=10.0).contains(&z)) {
            problems.push(format!("{key} = {z}: must be a damping ratio from 0 to 10"));
        }
    }
    if !(k.freeplay_deg.is_finite() && (0.0..45.0).contains(&k.freeplay_deg)) {
        problems.push(format!(
            "flap.freeplay_deg = {}: must satisfy 0 <= freeplay_deg < 45 (the half-width of \
             the flap's freeplay, degrees)",
            k.freeplay_deg
        ));
    }
    for (key, v) in [
        ("flap.cubic", k.cubic),
        ("flap.static_unbalance", k.static_unbalance),
        ("flap.initial_deg", k.initial_deg),
    ] {
        if !v.is_finite() {
            problems.push(format!("{key} = {v}: must be a finite number"));
        }
    }
    let motion = match k.motion.as_str() {
        "free" => FlapMotion::Free,
        "fixed" => FlapMotion::Fixed,
        "harmonic" => FlapMotion::Harmonic {
            amplitude: k.amplitude_deg.to_radians(),
            reduced_frequency: k.reduced_frequency,
        },
        other => {
            problems.push(format!(
                "flap.motion = \"{other}\": must be \"free\" (a third degree of freedom), \
                 \"fixed\" (held at flap.preset_deg) or \"harmonic\" (driven at \
                 flap.amplitude_deg and flap.reduced_frequency, the section held)"
            ));
            FlapMotion::Free
        }
    };
    Some(Flap {
        motion,
        hinge: k.hinge,
        frequency_ratio: k.frequency_ratio,
        static_unbalance: k.static_unbalance,
        radius_of_gyration: k.radius_of_gyration,
        preset_angle: k.preset_deg.to_radians(),
    })
}

/// The flap's springs, into `springs`.
pub(super) fn flap_springs(k: &FlapKeys, springs: &mut crate::structure::Springs) {
    springs.flap_cubic = k.cubic;
    springs.flap_freeplay = k.freeplay_deg.to_radians();
    springs.flap_damping = k.damping;
}
