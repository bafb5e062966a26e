//! The `[harvester]` keys: the harvester of the case, and the dimensional
//! scales of its outputs when the optional physical keys are all given.

use super::{HarvesterKeys, one_of};
use crate::harvester::{Dimensional, Harvester, HarvesterDof};

/// The optional physical keys, in the order of [`Harvester::dimensional`].
const PHYSICAL: [&str; 4] = [
    "harvester.capacitance_f",
    "harvester.stiffness_si",
    "harvester.semichord_m",
    "harvester.pitch_frequency_rad_s",
];

fn physical(k: &HarvesterKeys) -> [f64; 4] {
    [
        k.capacitance_f,
        k.stiffness_si,
        k.semichord_m,
        k.pitch_frequency_rad_s,
    ]
}

/// The harvester of `[harvester]` (its coupling and load are checked with
/// the case, [`crate::Case::validate`]); the physical keys must be all
/// positive or all 0 (not given).
pub(super) fn harvester_of(k: &HarvesterKeys, problems: &mut Vec<String>) -> Harvester {
    let dof = one_of(
        "harvester.dof",
        &k.dof,
        &[
            ("none", HarvesterDof::None),
            ("plunge", HarvesterDof::Plunge),
            ("pitch", HarvesterDof::Pitch),
        ],
        "must be \"none\", \"plunge\" (a transducer on the plunge spring) or \"pitch\" \
         (on the pitch spring)",
        problems,
    );
    let values = physical(k);
    for (key, v) in PHYSICAL.iter().zip(values) {
        if !(v.is_finite() && v >= 0.0) {
            problems.push(format!(
                "{key} = {v}: must be a positive physical value (SI units) or 0 (not given)"
            ));
        }
    }
    let given = values.iter().filter(|&&v| v > 0.0).count();
    if given > 0 && given < PHYSICAL.len() {
        let missing: Vec<&str> = PHYSICAL
            .iter()
            .zip(values)
            .filter(|(_, v)| *v <= 0.0)
            .map(|(key, _)| *key)
            .collect();
        problems.push(format!(
            "{} = 0: the dimensional outputs need all of {} (or none of them)",
            missing.join(", "),
            PHYSICAL.join(", ")
        ));
    }
    Harvester {
        dof,
        coupling: k.coupling,
        load: k.load,
    }
}

/// The dimensional scales of the harvester when every physical key is
/// given (`None` otherwise, or without a harvester).
pub fn dimensional(k: &HarvesterKeys, harvester: &Harvester) -> Option<Dimensional> {
    let [c, stiffness, b, w] = physical(k);
    if [c, stiffness, b, w].iter().all(|&v| v > 0.0) {
        harvester.dimensional(c, stiffness, b, w)
    } else {
        None
    }
}
