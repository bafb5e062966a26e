//! Which far-wake rule a result ran with, and its estimated effect
//! (`far_wake` in `summary.json`, `lco.json`, `bifurcation.json`,
//! `flutter.json` and, for the lattice shooting, `continuation.json`).
//!
//! The effect of amalgamation was measured against the free wake
//! (docs/performance.md, "A far wake amalgamated"): over 3000 steps of a
//! growing oscillation at 10 elements the pitch and `cn` move by 5.3e-4 of
//! their motion at the defaults (20 chords, tolerance 0.1), by 2.3e-4 and
//! 2.9e-4 at 40 chords or at tolerance 0.05, by 3e-3 at 10 chords or at
//! tolerance 0.2; the paper's cycles' amplitudes by 4e-5 to 5.3e-4 of
//! themselves, the cycles of the paper's branch at 4 deg by up to 3.1e-4
//! rad (9.8e-4 of them; 1.8e-4 rad on a small cycle near the Hopf point),
//! flutter speeds by 2e-6 (the paper's section and a low-k and a high-k
//! one). The error falls as the settings
//! tighten but follows no clean power of them, so the estimate is the
//! measured bound, given only where the settings are at least as tight as
//! the defaults.

use crate::Case;
use crate::aero::lattice::{Amalgamation, FarWake, LeadingEdge};
use serde::{Deserialize, Serialize};

/// The measured bound of the default amalgamation's relative effect on
/// loads, motions, cycle amplitudes and flutter speeds (see the module's
/// note).
pub const DEFAULT_RELATIVE_EFFECT: f64 = 1e-3;

/// The measured bound of its relative effect on a cycle's frequency (the
/// paper's cycles: 7e-6 to 2.6e-5).
pub const DEFAULT_RELATIVE_FREQUENCY_EFFECT: f64 = 1e-4;

/// The measured bound of its effect on a small cycle's pitch amplitude,
/// radians: near a Hopf point the effect does not shrink with the cycle
/// (the paper's branch at 4 deg: 1.8e-4 rad on a cycle of 0.028 rad, at
/// most 3.1e-4 rad along it).
pub const DEFAULT_AMPLITUDE_EFFECT_FLOOR: f64 = 5e-4;

/// The bound of shedding's own merge ([`Amalgamation::SHEDDING`]) on
/// loads, cycle amplitudes and frequencies, relative: the separated flow's
/// answers scatter from one realisation to the next by about as much, so
/// this is the scale of what was measured, not a converged bound (see
/// [`SHEDDING_NOTE`]).
pub const SHEDDING_RELATIVE_EFFECT: f64 = 1e-2;

/// What was measured of shedding's own merge against the free wake.
pub const SHEDDING_NOTE: &str = "shedding's own merge (beyond 5 chords, cells a twentieth of \
     their distance, each cell's signs netted): measured against the free wake on plates held \
     at 16 and 20 deg over 3000 steps, mean lift +0.44 % and +0.82 %; separated answers \
     scatter by about 1 % from one realisation to the next, which is the estimate given \
     (docs/models.md); set aero.far_wake = \"free\" for the paper's model";

/// The far-wake rule of a result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FarWakeRule {
    /// `"amalgamate"`, `"free"`, `"frozen"` (the lattice shooting's) or
    /// `"none"` (a model without a wake).
    pub rule: String,
    /// With `"amalgamate"`: chords behind the trailing edge where merging
    /// starts (`null` otherwise).
    pub beyond_chords: Option<f64>,
    /// With `"amalgamate"`: a cell's size over its distance (`null`
    /// otherwise).
    pub tolerance: Option<f64>,
    /// The far-wake truncation, chords (0: every vortex kept).
    pub wake_length_chords: f64,
    /// Estimated relative effect of the rule on the result's loads,
    /// amplitudes and speeds against the whole free wake (0 for the whole
    /// free wake; `null` where it was not measured: an amalgamation looser
    /// than the defaults, or a truncated wake, whose effect a cycle's
    /// error bar measures as `far_wake`).
    pub estimated_relative_effect: Option<f64>,
    /// The same for a cycle's frequency.
    pub estimated_relative_frequency_effect: Option<f64>,
    /// The least estimated effect on a cycle's pitch amplitude, radians
    /// (a cycle's estimate is the larger of this and the relative one).
    pub estimated_amplitude_effect_floor_rad: Option<f64>,
    /// What the estimate is.
    pub note: String,
}

/// The frozen far wake's estimated relative effect on a cycle's pitch
/// amplitude: the largest measured (-1.9 % at V = 2.21 and -1.7 % at
/// V = 2.90, 4 deg, 20 elements, against `lco`'s whole free wake), rounded
/// up.
pub const FROZEN_RELATIVE_EFFECT: f64 = 0.02;

/// The frozen far wake's estimated relative effect on a cycle's frequency
/// (+6e-4 and +1.5e-3 measured there), rounded up.
pub const FROZEN_RELATIVE_FREQUENCY_EFFECT: f64 = 2e-3;

impl FarWakeRule {
    /// The rule of `case` (with its `aero.wake_length` as the result ran).
    pub fn of(case: &Case) -> Self {
        let truncated = case.aero.wake_length > 0.0;
        let base = |rule: &str, note: &str| FarWakeRule {
            rule: rule.into(),
            beyond_chords: None,
            tolerance: None,
            wake_length_chords: case.aero.wake_length,
            estimated_relative_effect: None,
            estimated_relative_frequency_effect: None,
            estimated_amplitude_effect_floor_rad: None,
            note: note.into(),
        };
        // A rule with its estimate: relative on loads and amplitudes,
        // relative on the frequency, the amplitude's floor in radians.
        let estimated = |rule, (relative, frequency, floor): (f64, f64, f64)| FarWakeRule {
            estimated_relative_effect: Some(relative),
            estimated_relative_frequency_effect: Some(frequency),
            estimated_amplitude_effect_floor_rad: Some(floor),
            ..rule
        };
        if !case.aero_info().has_wake {
            return estimated(base("none", "the model has no wake"), (0.0, 0.0, 0.0));
        }
        match case.aero.far_wake {
            FarWake::Free if truncated => base(
                "free",
                "the wake is truncated: its effect is not estimated here (a cycle's error \
                 bar measures it against the whole wake)",
            ),
            FarWake::Free => estimated(
                base("free", "every vortex moves freely: the paper's model"),
                (0.0, 0.0, 0.0),
            ),
            FarWake::Frozen { free_vortices } => estimated(
                base(
                    "frozen",
                    &format!(
                        "the lattice shooting's wake: the newest {free_vortices} vortices free, \
                         the rest carried by the freestream and continued periodically; \
                         measured at 20 elements against the whole free wake: pitch amplitudes \
                         1.7 to 1.9 % lower, frequencies 0.06 to 0.15 % higher \
                         (docs/nonlinear.md)"
                    ),
                ),
                (
                    FROZEN_RELATIVE_EFFECT,
                    FROZEN_RELATIVE_FREQUENCY_EFFECT,
                    0.0,
                ),
            ),
            FarWake::Amalgamate(a) => {
                let shedding =
                    a == Amalgamation::SHEDDING && case.aero.leading_edge != LeadingEdge::Attached;
                // The note, and the measured bounds where there are some.
                let (note, bounds) = if truncated {
                    (
                        "the wake is truncated as well: the effect is not estimated",
                        None,
                    )
                } else if shedding {
                    (
                        SHEDDING_NOTE,
                        Some((
                            SHEDDING_RELATIVE_EFFECT,
                            SHEDDING_RELATIVE_EFFECT,
                            DEFAULT_AMPLITUDE_EFFECT_FLOOR,
                        )),
                    )
                } else if at_least_as_tight(&a) {
                    (
                        "the bound measured against the free wake at the defaults (loads, \
                         motions, cycles, flutter speeds; docs/performance.md); set \
                         aero.far_wake = \"free\" for the paper's model",
                        Some((
                            DEFAULT_RELATIVE_EFFECT,
                            DEFAULT_RELATIVE_FREQUENCY_EFFECT,
                            DEFAULT_AMPLITUDE_EFFECT_FLOOR,
                        )),
                    )
                } else {
                    (
                        "looser than the defaults: not measured; compare with \
                         aero.far_wake = \"free\"",
                        None,
                    )
                };
                let rule = FarWakeRule {
                    beyond_chords: Some(a.beyond_chords),
                    tolerance: Some(a.tolerance),
                    ..base("amalgamate", note)
                };
                match bounds {
                    Some(b) => estimated(rule, b),
                    None => rule,
                }
            }
        }
    }

    /// The estimated effect on a cycle of pitch amplitude `amplitude`
    /// (radians): the relative effect's share of it, at least the floor
    /// (0 where there is no estimate).
    pub fn amplitude_effect(&self, amplitude: f64) -> f64 {
        (self.estimated_relative_effect.unwrap_or(0.0) * amplitude.abs())
            .max(self.estimated_amplitude_effect_floor_rad.unwrap_or(0.0))
    }

    /// The estimated effect on a cycle of frequency `frequency` (its
    /// units; 0 where there is no estimate).
    pub fn frequency_effect(&self, frequency: f64) -> f64 {
        self.estimated_relative_frequency_effect.unwrap_or(0.0) * frequency
    }
}

/// Whether `a` merges no nearer and in no larger cells than the defaults.
fn at_least_as_tight(a: &Amalgamation) -> bool {
    a.beyond_chords >= Amalgamation::DEFAULT.beyond_chords
        && a.tolerance <= Amalgamation::DEFAULT.tolerance
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rule_says_what_ran() {
        let mut case = Case::table1();
        let r = FarWakeRule::of(&case);
        assert_eq!(r.rule, "amalgamate");
        assert_eq!(r.estimated_relative_effect, Some(DEFAULT_RELATIVE_EFFECT));
        case.aero.far_wake = FarWake::Amalgamate(Amalgamation {
            beyond_chords: 10.0,
            ..Amalgamation::DEFAULT
        });
        assert_eq!(FarWakeRule::of(&case).estimated_relative_effect, None);
        case.aero.far_wake = FarWake::Free;
        assert_eq!(FarWakeRule::of(&case).estimated_relative_effect, Some(0.0));
        case.aero.wake_length = 60.0;
        assert_eq!(FarWakeRule::of(&case).estimated_relative_effect, None);
        // Shedding's own merge has its own measured scale.
        case.aero.wake_length = 0.0;
        case.aero.far_wake = FarWake::Amalgamate(Amalgamation::SHEDDING);
        assert_eq!(FarWakeRule::of(&case).estimated_relative_effect, None);
        case.aero.leading_edge = LeadingEdge::Lesp { critical: 0.19 };
        let r = FarWakeRule::of(&case);
        assert_eq!(r.estimated_relative_effect, Some(SHEDDING_RELATIVE_EFFECT));
        assert!(r.note.contains("shedding"));
        case.aero_model = crate::AeroModel::Wagner;
        assert_eq!(FarWakeRule::of(&case).rule, "none");
    }
}
