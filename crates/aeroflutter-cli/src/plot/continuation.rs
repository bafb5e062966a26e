//! The continuation figures: branches of periodic orbits against the
//! speed (stable solid, unstable dashed, bifurcations marked, marched
//! points overlaid), and the Floquet multipliers against the unit circle.

use super::base::{PALETTE, enabled, framed_chart, legend, range, render, sampled, title_size};
use super::locus::{speed_bar, speed_colour};
use anyhow::{Result, anyhow};
use plotters::prelude::*;
use std::path::Path;

/// How certain an orbit's stability is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stability {
    /// Every nontrivial multiplier inside the unit circle.
    Stable,
    /// One outside.
    Unstable,
    /// The largest multiplier within its uncertainty of the circle.
    Unsettled,
}

/// One branch: `(V, y, stability)` in order of arclength.
pub struct BranchCurve {
    /// Legend label.
    pub label: String,
    /// The points.
    pub points: Vec<(f64, f64, Stability)>,
}

/// What a marker shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mark {
    /// The Hopf point.
    Hopf,
    /// A fold of cycles.
    Fold,
    /// A period doubling.
    PeriodDoubling,
    /// A Neimark-Sacker point.
    Torus,
    /// A time-marched point (`bifurcation`).
    Marched,
}

impl Mark {
    fn label(self) -> &'static str {
        match self {
            Mark::Hopf => "Hopf point",
            Mark::Fold => "fold of cycles",
            Mark::PeriodDoubling => "period doubling",
            Mark::Torus => "Neimark-Sacker (torus)",
            Mark::Marched => "time-marched (bifurcation)",
        }
    }
}

/// One panel of [`branches`].
pub struct BranchPanel {
    /// Ordinate label.
    pub y_label: String,
    /// The branches.
    pub curves: Vec<BranchCurve>,
    /// Marked points `(V, y, kind)`.
    pub marks: Vec<(f64, f64, Mark)>,
    /// The preferred corner of the legend (it goes to the corner that
    /// covers the fewest points; this one among equals).
    pub legend: SeriesLabelPosition,
}

/// Panels stacked vertically against the reduced velocity (or what
/// `x_label` names: a rig's flow speed in m/s).
pub fn branches(path: &Path, title: &str, x_label: &str, panels: &[BranchPanel]) -> Result<()> {
    if !enabled() {
        return Ok(());
    }
    let height = 420 * panels.len() as u32 + 60;
    render(path, (1000, height), |root| {
        let (top, body) = root.split_vertically(50);
        top.titled(
            title,
            ("sans-serif", title_size(title, 22.0, top.dim_in_pixel().0)),
        )
        .map_err(|e| anyhow!("{e}"))?;
        for (area, panel) in body.split_evenly((panels.len(), 1)).iter().zip(panels) {
            let all = || {
                panel
                    .curves
                    .iter()
                    .flat_map(|c| c.points.iter().map(|p| (p.0, p.1)))
                    .chain(panel.marks.iter().map(|m| (m.0, m.1)))
            };
            let xs = range(all().map(|p| p.0));
            let ys = range(all().map(|p| p.1));
            let mut chart = framed_chart(area, xs, ys, (x_label, panel.y_label.as_str()))?;
            for (i, c) in panel.curves.iter().enumerate() {
                let colour = PALETTE[i % PALETTE.len()];
                let mut labelled = false;
                let mut k = 0;
                while k + 1 < c.points.len() {
                    let stable = c.points[k + 1].2;
                    let mut end = k + 1;
                    while end + 1 < c.points.len() && c.points[end + 1].2 == stable {
                        end += 1;
                    }
                    let piece: Vec<(f64, f64)> =
                        c.points[k..=end].iter().map(|p| (p.0, p.1)).collect();
                    let drawn = match stable {
                        Stability::Stable => chart
                            .draw_series(LineSeries::new(piece, colour.stroke_width(2)))
                            .map_err(|e| anyhow!("{e}"))?,
                        Stability::Unstable => chart
                            .draw_series(DashedLineSeries::new(piece, 7, 5, colour.stroke_width(2)))
                            .map_err(|e| anyhow!("{e}"))?,
                        Stability::Unsettled => chart
                            .draw_series(DashedLineSeries::new(
                                piece,
                                2,
                                4,
                                colour.mix(0.6).stroke_width(2),
                            ))
                            .map_err(|e| anyhow!("{e}"))?,
                    };
                    if !labelled {
                        labelled = true;
                        drawn
                            .label(format!(
                                "{}: solid stable, dashed unstable, dotted unsettled",
                                c.label
                            ))
                            .legend(move |(x, y)| {
                                PathElement::new([(x - 10, y), (x + 10, y)], colour.stroke_width(2))
                            });
                    }
                    k = end;
                }
            }
            for kind in [
                Mark::Marched,
                Mark::Hopf,
                Mark::Fold,
                Mark::PeriodDoubling,
                Mark::Torus,
            ] {
                let pts: Vec<(f64, f64)> = panel
                    .marks
                    .iter()
                    .filter(|m| m.2 == kind)
                    .map(|m| (m.0, m.1))
                    .collect();
                if pts.is_empty() {
                    continue;
                }
                let grey = RGBColor(90, 90, 90);
                let red = RGBColor(200, 30, 30);
                let drawn = match kind {
                    Mark::Marched => chart
                        .draw_series(pts.iter().map(|&p| Circle::new(p, 4, grey.stroke_width(1)))),
                    Mark::Hopf => {
                        chart.draw_series(pts.iter().map(|&p| Circle::new(p, 6, BLACK.filled())))
                    }
                    Mark::Fold => chart
                        .draw_series(pts.iter().map(|&p| TriangleMarker::new(p, 8, red.filled()))),
                    Mark::PeriodDoubling => chart
                        .draw_series(pts.iter().map(|&p| Cross::new(p, 8, red.stroke_width(3)))),
                    Mark::Torus => chart
                        .draw_series(pts.iter().map(|&p| Circle::new(p, 7, red.stroke_width(3)))),
                }
                .map_err(|e| anyhow!("{e}"))?;
                drawn.label(kind.label()).legend(move |(x, y)| match kind {
                    Mark::Marched => Circle::new((x, y), 4, grey.stroke_width(1)).into_dyn(),
                    Mark::Hopf => Circle::new((x, y), 5, BLACK.filled()).into_dyn(),
                    Mark::Fold => TriangleMarker::new((x, y), 7, red.filled()).into_dyn(),
                    Mark::PeriodDoubling => Cross::new((x, y), 6, red.stroke_width(3)).into_dyn(),
                    Mark::Torus => Circle::new((x, y), 6, red.stroke_width(3)).into_dyn(),
                });
            }
            let drawn: Vec<(f64, f64)> = panel
                .curves
                .iter()
                .flat_map(|c| {
                    let pts: Vec<(f64, f64)> = c.points.iter().map(|p| (p.0, p.1)).collect();
                    sampled(&pts, xs, ys)
                })
                .chain(panel.marks.iter().map(|m| (m.0, m.1)))
                .collect();
            let mut labels: Vec<String> = panel.curves.iter().map(|c| c.label.clone()).collect();
            for (_, _, kind) in &panel.marks {
                let l = kind.label().to_string();
                if !labels.contains(&l) {
                    labels.push(l);
                }
            }
            let labels: Vec<&str> = labels.iter().map(String::as_str).collect();
            legend(&mut chart, (xs, ys), &drawn, &labels, panel.legend.clone())?;
        }
        Ok(())
    })
}

/// The Floquet multipliers `(re, im, V)` in the complex plane, coloured by
/// the speed, with the unit circle; beside it the largest modulus of each
/// orbit's (`(V, |mu|, settled)`, log scale) against the speed, grey where
/// the stability is not settled.
pub fn floquet(
    path: &Path,
    title: &str,
    multipliers: &[(f64, f64, f64)],
    largest: &[(f64, f64, bool)],
) -> Result<()> {
    if !enabled() {
        return Ok(());
    }
    render(path, (1500, 760), |root| {
        let (top, body) = root.split_vertically(50);
        top.titled(
            title,
            ("sans-serif", title_size(title, 20.0, top.dim_in_pixel().0)),
        )
        .map_err(|e| anyhow!("{e}"))?;
        let (left, right) = body.split_horizontally(760);
        let reach = 1.6;
        let xs = (-reach, reach);
        let mut chart = framed_chart(&left, xs, xs, ("Re mu", "Im mu"))?;
        let circle: Vec<(f64, f64)> = (0..=200)
            .map(|k| {
                let t = std::f64::consts::TAU * k as f64 / 200.0;
                (t.cos(), t.sin())
            })
            .collect();
        chart
            .draw_series(LineSeries::new(circle, BLACK.stroke_width(1)))
            .map_err(|e| anyhow!("{e}"))?
            .label("unit circle |mu| = 1 (inside: stable)")
            .legend(|(x, y)| PathElement::new([(x - 10, y), (x + 10, y)], BLACK.stroke_width(1)));
        let vs = range(multipliers.iter().map(|m| m.2));
        let span = (vs.1 - vs.0).max(1e-12);
        let clipped = |v: f64| v.clamp(-reach, reach);
        chart
            .draw_series(multipliers.iter().filter(|m| m.0.is_finite()).map(|m| {
                Circle::new(
                    (clipped(m.0), clipped(m.1)),
                    3,
                    speed_colour((m.2 - vs.0) / span).filled(),
                )
            }))
            .map_err(|e| anyhow!("{e}"))?
            .label("multipliers along the branches (beyond the frame: at its edge)")
            .legend(|(x, y)| Circle::new((x, y), 4, speed_colour(0.5).filled()));
        let drawn: Vec<(f64, f64)> = multipliers
            .iter()
            .filter(|m| m.0.is_finite())
            .map(|m| (clipped(m.0), clipped(m.1)))
            .chain((0..=200).map(|k| {
                let t = std::f64::consts::TAU * k as f64 / 200.0;
                (t.cos(), t.sin())
            }))
            .collect();
        legend(
            &mut chart,
            (xs, xs),
            &drawn,
            &[
                "unit circle |mu| = 1 (inside: stable)",
                "multipliers along the branches (beyond the frame: at its edge)",
            ],
            SeriesLabelPosition::LowerLeft,
        )?;
        speed_bar(&left, vs)?;
        let logs: Vec<(f64, f64, bool)> = largest
            .iter()
            .filter(|p| p.1 > 0.0 && p.1.is_finite())
            .map(|p| (p.0, p.1.log10(), p.2))
            .collect();
        let ys = range(logs.iter().map(|p| p.1).chain([0.0]));
        let xr = range(logs.iter().map(|p| p.0));
        let mut chart = framed_chart(
            &right,
            xr,
            ys,
            ("reduced velocity V", "log10 of the largest nontrivial |mu|"),
        )?;
        chart
            .draw_series(DashedLineSeries::new(
                [(xr.0, 0.0), (xr.1, 0.0)],
                8,
                5,
                BLACK.stroke_width(1),
            ))
            .map_err(|e| anyhow!("{e}"))?
            .label("|mu| = 1 (above: unstable)")
            .legend(|(x, y)| PathElement::new([(x - 10, y), (x + 10, y)], BLACK.stroke_width(1)));
        chart
            .draw_series(logs.iter().map(|&(v, l, settled)| {
                let c = match (settled, l < 0.0) {
                    (false, _) => RGBColor(160, 160, 160),
                    (true, true) => PALETTE[0],
                    (true, false) => PALETTE[3],
                };
                Circle::new((v, l), 3, c.filled())
            }))
            .map_err(|e| anyhow!("{e}"))?
            .label("orbits (blue stable, red unstable, grey unsettled)")
            .legend(|(x, y)| Circle::new((x, y), 4, PALETTE[0].filled()));
        let drawn: Vec<(f64, f64)> = logs
            .iter()
            .map(|p| (p.0, p.1))
            .chain(sampled(&[(xr.0, 0.0), (xr.1, 0.0)], xr, ys))
            .collect();
        legend(
            &mut chart,
            (xr, ys),
            &drawn,
            &[
                "|mu| = 1 (above: unstable)",
                "orbits (blue stable, red unstable, grey unsettled)",
            ],
            SeriesLabelPosition::UpperLeft,
        )?;
        Ok(())
    })
}
