//! Every crossing of the stability boundary along the speed, in both
//! directions, each with its error bar, and the unstable intervals of each
//! branch they bound (`unstable_intervals` in `stability.json`).

use crate::Case;
use crate::jobs::accuracy::{error_bar, error_bar_fields};
use crate::linear::{Branches, Crossing, EigenFlutter, ErrorBar, LinearOptions, StabilityError};
use serde::Serialize;

/// One crossing of `|lambda| = 1` and its error bar.
#[derive(Debug, Clone)]
pub struct CrossingResult {
    /// The crossing at the case's element count.
    pub point: EigenFlutter,
    /// Its error bar (`None`: the crossing was not found at every
    /// refinement level; see the notes).
    pub bar: Option<ErrorBar>,
}

/// A speed range in which a branch grows, bounded by its onset and its
/// restabilisation, each with its error bar.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct UnstableInterval {
    /// The branch.
    pub branch: usize,
    /// Where the branch starts to grow (`None`: already growing at the
    /// first speed of the range).
    pub onset_speed: Option<f64>,
    /// Its frequency there, over `w_alpha`.
    pub onset_frequency: Option<f64>,
    /// The onset extrapolated in the elements.
    pub onset_extrapolated_speed: Option<f64>,
    /// Estimated relative error of `onset_speed`.
    pub onset_estimated_error: Option<f64>,
    /// Where the branch is damped again (`None`: still growing at the last
    /// speed of the range).
    pub restabilisation_speed: Option<f64>,
    /// Its frequency there, over `w_alpha`.
    pub restabilisation_frequency: Option<f64>,
    /// The restabilisation extrapolated in the elements.
    pub restabilisation_extrapolated_speed: Option<f64>,
    /// Estimated relative error of `restabilisation_speed`.
    pub restabilisation_estimated_error: Option<f64>,
}

/// Every crossing along `points` with its error bar; the flutter point
/// `known` (with its bar) is reused. Notes say which crossings could not be
/// followed through the refinement levels.
pub fn crossings(
    case: &Case,
    options: &LinearOptions,
    (tolerance, levels): (f64, usize),
    points: &[Branches],
    known: Option<(&EigenFlutter, Option<&ErrorBar>)>,
    notes: &mut Vec<String>,
) -> Result<Vec<CrossingResult>, StabilityError> {
    let found = crate::linear::crossings_in(case, options, points)?;
    let mut out = Vec::with_capacity(found.len());
    for point in found {
        let bar = match known {
            Some((f, bar))
                if f.branch == point.branch && f.flutter_speed == point.flutter_speed =>
            {
                bar.cloned()
            }
            _ => match error_bar(case, options, tolerance, levels, Some(point)) {
                Ok(bar) => Some(bar),
                Err(e) => {
                    notes.push(format!(
                        "the {} of branch {} at V = {:.4} was not followed to finer \
                         element counts ({e}): it may come from the discretisation",
                        name(point.crossing),
                        point.branch,
                        point.flutter_speed
                    ));
                    None
                }
            },
        };
        out.push(CrossingResult { point, bar });
    }
    Ok(out)
}

/// What a crossing is called in notes.
pub fn name(crossing: Crossing) -> &'static str {
    match crossing {
        Crossing::Onset => "onset",
        Crossing::Restabilisation => "restabilisation",
    }
}

/// The unstable intervals of every branch: from each onset (or the first
/// speed, if the branch grows there) to the next restabilisation (or the
/// last speed).
pub fn unstable_intervals(
    first: Option<&Branches>,
    crossings: &[CrossingResult],
    tolerance: f64,
) -> Vec<UnstableInterval> {
    let estimate = |c: &CrossingResult| {
        c.bar.as_ref().map_or((None, None), |bar| {
            let f = error_bar_fields(bar, c.point.flutter_speed, tolerance);
            (f.extrapolated_flutter_speed, f.estimated_error)
        })
    };
    let mut out = Vec::new();
    for b in 0..first.map_or(2, Vec::len) {
        let mut open: Option<UnstableInterval> =
            first.filter(|p| p[b].damping < 0.0).map(|_| empty(b));
        for c in crossings.iter().filter(|c| c.point.branch == b) {
            let (ext, err) = estimate(c);
            match c.point.crossing {
                Crossing::Onset => {
                    out.extend(open.take());
                    open = Some(UnstableInterval {
                        onset_speed: Some(c.point.flutter_speed),
                        onset_frequency: Some(c.point.flutter_frequency),
                        onset_extrapolated_speed: ext,
                        onset_estimated_error: err,
                        ..empty(b)
                    });
                }
                Crossing::Restabilisation => {
                    let mut i = open.take().unwrap_or_else(|| empty(b));
                    i.restabilisation_speed = Some(c.point.flutter_speed);
                    i.restabilisation_frequency = Some(c.point.flutter_frequency);
                    i.restabilisation_extrapolated_speed = ext;
                    i.restabilisation_estimated_error = err;
                    out.push(i);
                }
            }
        }
        out.extend(open);
    }
    out.sort_by(|a, b| {
        a.onset_speed
            .unwrap_or(f64::NEG_INFINITY)
            .total_cmp(&b.onset_speed.unwrap_or(f64::NEG_INFINITY))
    });
    out
}

fn empty(branch: usize) -> UnstableInterval {
    UnstableInterval {
        branch,
        onset_speed: None,
        onset_frequency: None,
        onset_extrapolated_speed: None,
        onset_estimated_error: None,
        restabilisation_speed: None,
        restabilisation_frequency: None,
        restabilisation_extrapolated_speed: None,
        restabilisation_estimated_error: None,
    }
}

/// The note on a restabilisation inside the range, or `None`.
pub fn restabilisation_note(intervals: &[UnstableInterval]) -> Option<String> {
    let closed: Vec<String> = intervals
        .iter()
        .filter_map(|i| {
            let r = i.restabilisation_speed?;
            Some(format!(
                "branch {} grows from V = {} and is damped again above V = {r:.4}",
                i.branch,
                i.onset_speed
                    .map_or("the first speed".to_string(), |v| format!("{v:.4}"))
            ))
        })
        .collect();
    (!closed.is_empty()).then(|| {
        format!(
            "the section restabilises within the range: {} (unstable_intervals lists every \
             crossing with its error bar)",
            closed.join("; ")
        )
    })
}
