//! Gust responses: what `summary.json` says of a run with a gust (its peak
//! loads and motion and their RMS).

use crate::History;
use serde::Serialize;

/// Four quantities of a gust response.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct GustQuantities {
    /// Lift coefficient.
    pub cl: f64,
    /// Moment coefficient about the elastic axis.
    pub cm: f64,
    /// Plunge, semichords.
    pub h_over_b: f64,
    /// Pitch, radians.
    pub alpha: f64,
}

/// A run's response to its gust, from the step the front reached the
/// leading edge to the end.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GustResponse {
    /// The first step with the gust on the plate.
    pub from_step: usize,
    /// The value of each quantity of largest magnitude, with its sign.
    pub peak: GustQuantities,
    /// The largest change of each from its value when the gust arrived,
    /// with its sign.
    pub peak_increment: GustQuantities,
    /// The RMS of each about its value when the gust arrived.
    pub rms: GustQuantities,
    /// The largest `|gust_w|`.
    pub gust_peak: f64,
}

impl GustResponse {
    /// The response in `history` (semichord `b` in element lengths), the
    /// front arriving at time `arrival`; `None` if it never arrived.
    pub fn of(history: &History, b: f64, arrival: f64) -> Option<Self> {
        let from = history.time.iter().position(|&t| t >= arrival)?;
        let at = from.saturating_sub(1);
        let h: Vec<f64> = history.h.iter().map(|x| x / b).collect();
        let columns: [&[f64]; 4] = [&history.cl, &history.cm, &h, &history.alpha];
        let measure = |f: &dyn Fn(&[f64], f64) -> f64| -> GustQuantities {
            let v: Vec<f64> = columns.iter().map(|c| f(&c[from..], c[at])).collect();
            GustQuantities {
                cl: v[0],
                cm: v[1],
                h_over_b: v[2],
                alpha: v[3],
            }
        };
        // The change of largest magnitude, with its sign.
        let max = |x: &[f64], base: f64| {
            x.iter()
                .map(|v| v - base)
                .fold(0.0f64, |m, d| if d.abs() > m.abs() { d } else { m })
        };
        Some(GustResponse {
            from_step: history.step[from],
            peak: measure(&|x, _| max(x, 0.0)),
            peak_increment: measure(&|x, base| max(x, base)),
            rms: measure(&|x, base| {
                (x.iter().map(|v| (v - base).powi(2)).sum::<f64>() / x.len() as f64).sqrt()
            }),
            gust_peak: history.gust_w[from..]
                .iter()
                .fold(0.0f64, |m, v| m.max(v.abs())),
        })
    }
}
