//! The Hopf bifurcation of each preset angle's branches in a sweep.

use super::HopfRow;
use crate::analysis::hopf::{HopfCharacter, classify, onset_from_branch};
use crate::analysis::lco::BranchPoint;
use crate::sweep::Direction;

/// The Hopf bifurcation at each preset angle of `angles` from the settled
/// points of its branches `rows` (an amplitude at most `rest` is no cycle)
/// and the flutter searches' speeds `flutter`.
pub(super) fn hopf_rows(
    angles: &[f64],
    rows: &[(f64, Direction, BranchPoint)],
    flutter: &[(f64, Option<f64>)],
    rest: f64,
) -> Vec<HopfRow> {
    let amp = |p: &BranchPoint| {
        if p.cycle.at_rest {
            0.0
        } else {
            p.cycle.measures[1].amplitude
        }
    };
    let mut hopf = Vec::new();
    for &a in angles {
        let branch = |d: Direction| -> Vec<(f64, f64)> {
            rows.iter()
                .filter(|r| r.0 == a && r.1 == d && r.2.cycle.settled)
                .map(|r| (r.2.parameter, amp(&r.2)))
                .collect()
        };
        let (up, down) = (branch(Direction::Up), branch(Direction::Down));
        let character = classify(&up, &down, rest);
        let onset = onset_from_branch(if up.is_empty() { &down } else { &up }, rest);
        let vf = flutter
            .iter()
            .find(|(fa, _)| *fa == a)
            .and_then(|(_, v)| *v);
        hopf.push(HopfRow {
            preset_angle_deg: a,
            character: match character {
                HopfCharacter::Supercritical => "supercritical",
                HopfCharacter::Subcritical => "subcritical",
                HopfCharacter::Undetermined => "undetermined",
            },
            onset_equation_20: onset,
            flutter_speed_search: vf,
            unsettled_points: rows
                .iter()
                .filter(|r| r.0 == a && !r.2.cycle.settled)
                .count(),
        });
    }
    hopf
}
