//! The aerodynamic model's keys: `aero.model`, `aero.leading_edge`, and
//! the keys the Wagner model refuses.

use super::schema::DEFAULT_AMALGAMATION;
use super::{CaseFile, one_of};
use crate::AeroModel;
use crate::aero::lattice::{Amalgamation, FarWake};
use serde::Serialize;

/// The keys the Wagner model has no use for that `f` sets away from their
/// defaults, one message each (a setting that would be silently ignored is
/// an error).
fn wagner_ignored_keys(f: &CaseFile) -> Vec<String> {
    fn table<T: Serialize>(v: &T) -> toml::Table {
        toml::Value::try_from(v)
            .ok()
            .and_then(|v| v.as_table().cloned())
            .unwrap_or_default()
    }
    let d = CaseFile::default();
    // Every key of these sections but those the Wagner model uses.
    let sections: [(&str, toml::Table, toml::Table, &[&str]); 3] = [
        (
            "aero",
            table(&f.aero),
            table(&d.aero),
            // leading_edge: refused with its own message (aero_model_of).
            &[
                "model",
                "elements",
                "time_step",
                "lesp_critical",
                "leading_edge",
            ],
        ),
        ("linear", table(&f.linear), table(&d.linear), &[]),
        ("output", table(&f.output), table(&d.output), &[]),
    ];
    let mut out = Vec::new();
    for (section, mine, default, used) in sections {
        for (key, value) in &mine {
            if !used.contains(&key.as_str()) && default.get(key) != Some(value) {
                out.push(format!(
                    "{section}.{key} = {value}: aero.model = \"wagner\" ignores it (the \
                     Wagner-function model has no vortex lattice or wake; only aero.elements, \
                     the length unit, and aero.time_step apply); remove it or use aero.model = \
                     \"uvlm\""
                ));
            }
        }
    }
    out
}

/// The aerodynamic model of `aero.model` and what happens at the leading
/// edge (`aero.leading_edge`), with the keys the Wagner model cannot take
/// reported in `problems`.
pub(super) fn aero_model_of(
    f: &CaseFile,
    problems: &mut Vec<String>,
) -> (AeroModel, crate::aero::lattice::LeadingEdge) {
    let aero_model = one_of(
        "aero.model",
        &f.aero.model,
        &[("uvlm", AeroModel::Uvlm), ("wagner", AeroModel::Wagner)],
        "must be \"uvlm\" (the free-wake vortex lattice) or \"wagner\" (classical \
         aerodynamics with Wagner's function, Jones's approximation)",
        problems,
    );
    let shedding = one_of(
        "aero.leading_edge",
        &f.aero.leading_edge,
        &[("attached", false), ("lesp", true)],
        "must be \"attached\" (the paper's model) or \"lesp\" (vortices shed at the \
         leading edge whenever |LESP| would exceed aero.lesp_critical)",
        problems,
    );
    if aero_model == AeroModel::Wagner {
        if shedding {
            problems.push(
                "aero.leading_edge = \"lesp\": the Wagner model cannot shed at the leading \
                 edge (it has no wake of vortices); use aero.model = \"uvlm\""
                    .into(),
            );
        }
        problems.extend(wagner_ignored_keys(f));
    }
    let leading_edge = if shedding {
        crate::aero::lattice::LeadingEdge::Lesp {
            critical: f.aero.lesp_critical,
        }
    } else {
        crate::aero::lattice::LeadingEdge::Attached
    };
    (aero_model, leading_edge)
}

/// The far wake of `aero.far_wake` (`"free"` or `"amalgamate"`, with
/// `aero.amalgamate_beyond_chords` and `aero.amalgamate_tolerance`, which
/// are checked with the case); the amalgamation keys set with a free far
/// wake are reported in `problems` (they would be ignored).
pub(super) fn far_wake_of(f: &CaseFile, problems: &mut Vec<String>) -> FarWake {
    let amalgamate = one_of(
        "aero.far_wake",
        &f.aero.far_wake,
        &[("free", false), ("amalgamate", true)],
        "must be \"free\" (every wake vortex moves freely, the paper's model) or \
         \"amalgamate\" (vortices beyond aero.amalgamate_beyond_chords merged cell by cell)",
        problems,
    );
    let signs = one_of(
        "aero.amalgamate_signs",
        &f.aero.amalgamate_signs,
        &super::CELL_SIGNS,
        "must be \"by_sign\" (each sign of a cell merged apart, circulation and first moments \
         kept) or \"net\" (a cell's vortices into one of their net circulation)",
        problems,
    );
    let settings = Amalgamation {
        beyond_chords: f.aero.amalgamate_beyond_chords,
        tolerance: f.aero.amalgamate_tolerance,
        signs,
    };
    if amalgamate {
        return FarWake::Amalgamate(settings);
    }
    if signs != DEFAULT_AMALGAMATION.signs {
        problems.push(format!(
            "aero.amalgamate_signs = \"{}\": applies only with aero.far_wake = \"amalgamate\" \
             (the far wake is \"free\"); set aero.far_wake = \"amalgamate\" or remove it",
            f.aero.amalgamate_signs
        ));
    }
    for (key, value, default) in [
        (
            "aero.amalgamate_beyond_chords",
            settings.beyond_chords,
            DEFAULT_AMALGAMATION.beyond_chords,
        ),
        (
            "aero.amalgamate_tolerance",
            settings.tolerance,
            DEFAULT_AMALGAMATION.tolerance,
        ),
    ] {
        if value != default {
            problems.push(format!(
                "{key} = {value}: applies only with aero.far_wake = \"amalgamate\" (the far \
                 wake is \"free\"); set aero.far_wake = \"amalgamate\" or remove it"
            ));
        }
    }
    FarWake::Free
}
