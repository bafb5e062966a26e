//! Maps over two parameters and point clouds: scatter plots, heat maps
//! and their contours.

use anyhow::{Result, anyhow};
use plotters::prelude::*;
use std::path::Path;

use super::base::*;

/// The edges of a heat map's cells centred on the grid values `v`:
/// halfway between them, the outer cells as wide as their neighbours (on
/// an axis of two values, 0 and 6, the cells sit on 0 and 6, not on 1.5
/// and 4.5).
pub(crate) fn cell_edges(v: &[f64]) -> Vec<f64> {
    let n = v.len();
    if n == 1 {
        return vec![v[0] - 0.5, v[0] + 0.5];
    }
    let mut e = vec![v[0] - 0.5 * (v[1] - v[0])];
    e.extend((0..n - 1).map(|i| 0.5 * (v[i] + v[i + 1])));
    e.push(v[n - 1] + 0.5 * (v[n - 1] - v[n - 2]));
    e
}

/// A scatter plot of points (a Poincaré section), with `trace` drawn
/// faintly behind as a line (the orbit the points lie on).
pub fn scatter(
    path: &Path,
    title: &str,
    labels: (&str, &str),
    points: &[(f64, f64)],
    trace: &[(f64, f64)],
) -> Result<()> {
    if !enabled() {
        return Ok(());
    }
    render(path, (900, 760), |root| {
        let (top, body) = root.split_vertically(50);
        top.titled(
            title,
            ("sans-serif", title_size(title, 20.0, top.dim_in_pixel().0)),
        )
        .map_err(|e| anyhow!("{e}"))?;
        let all = || {
            points
                .iter()
                .chain(trace.iter())
                .filter(|p| p.0.is_finite() && p.1.is_finite())
        };
        let xs = range(all().map(|p| p.0));
        let ys = range(all().map(|p| p.1));
        let mut chart = framed_chart(&body, xs, ys, labels)?;
        let grey = RGBColor(190, 190, 190);
        chart
            .draw_series(LineSeries::new(trace.iter().copied(), grey.stroke_width(1)))
            .map_err(|e| anyhow!("{e}"))?
            .label("orbit over the measure window")
            .legend(move |(x, y)| {
                PathElement::new([(x - 10, y), (x + 10, y)], grey.stroke_width(2))
            });
        chart
            .draw_series(
                points
                    .iter()
                    .map(|&p| Circle::new(p, 5, PALETTE[3].filled())),
            )
            .map_err(|e| anyhow!("{e}"))?
            .label(format!("Poincaré section ({} points)", points.len()))
            .legend(|(x, y)| Circle::new((x, y), 5, PALETTE[3].filled()));
        let label = format!("Poincaré section ({} points)", points.len());
        let drawn: Vec<(f64, f64)> = sampled(trace, xs, ys)
            .into_iter()
            .chain(points.iter().copied())
            .collect();
        legend(
            &mut chart,
            (xs, ys),
            &drawn,
            &["orbit over the measure window", &label],
            SeriesLabelPosition::UpperRight,
        )?;
        Ok(())
    })
}

/// A colour of a perceptually ordered map (dark blue to yellow), `t` in
/// `[0, 1]`.
pub(crate) fn colour_map(t: f64) -> RGBColor {
    const STOPS: [(f64, (f64, f64, f64)); 5] = [
        (0.0, (68.0, 1.0, 84.0)),
        (0.25, (59.0, 82.0, 139.0)),
        (0.5, (33.0, 145.0, 140.0)),
        (0.75, (94.0, 201.0, 98.0)),
        (1.0, (253.0, 231.0, 37.0)),
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let k = STOPS
        .iter()
        .position(|s| s.0 >= t)
        .unwrap_or(STOPS.len() - 1)
        .max(1);
    let (a, b) = (STOPS[k - 1], STOPS[k]);
    let f = (t - a.0) / (b.0 - a.0);
    let mix = |x: f64, y: f64| (x + f * (y - x)).round() as u8;
    RGBColor(mix(a.1.0, b.1.0), mix(a.1.1, b.1.1), mix(a.1.2, b.1.2))
}

/// Segments of the level set `z = level` of a grid (`z[j][i]` at `(x[i],
/// y[j])`), by marching squares with linear interpolation on the edges.
pub fn contour_segments(x: &[f64], y: &[f64], z: &[Vec<f64>], level: f64) -> Vec<[(f64, f64); 2]> {
    let mut out = Vec::new();
    for j in 0..y.len().saturating_sub(1) {
        for i in 0..x.len().saturating_sub(1) {
            // Corners counter-clockwise from (i, j).
            let c = [
                (x[i], y[j], z[j][i]),
                (x[i + 1], y[j], z[j][i + 1]),
                (x[i + 1], y[j + 1], z[j + 1][i + 1]),
                (x[i], y[j + 1], z[j + 1][i]),
            ];
            if c.iter().any(|p| !p.2.is_finite()) {
                continue;
            }
            let mut crossings = Vec::new();
            for e in 0..4 {
                let (p, q) = (c[e], c[(e + 1) % 4]);
                if (p.2 < level) != (q.2 < level) {
                    let f = (level - p.2) / (q.2 - p.2);
                    crossings.push((p.0 + f * (q.0 - p.0), p.1 + f * (q.1 - p.1)));
                }
            }
            match crossings.len() {
                2 => out.push([crossings[0], crossings[1]]),
                4 => {
                    out.push([crossings[0], crossings[1]]);
                    out.push([crossings[2], crossings[3]]);
                }
                _ => {}
            }
        }
    }
    out
}

/// A heat map of `z[j][i]` over `(x[i], y[j])` with `levels` labelled
/// contour lines and a colour bar; the cells `marked[j][i]` carry a cross,
/// explained by `mark_label` under the map.
#[allow(clippy::too_many_arguments)]
pub fn heatmap(
    path: &Path,
    title: &str,
    labels: (&str, &str, &str),
    x: &[f64],
    y: &[f64],
    z: &[Vec<f64>],
    levels: usize,
    (marked, mark_label): (&[Vec<bool>], &str),
) -> Result<()> {
    if !enabled() {
        return Ok(());
    }
    let finite: Vec<f64> = z
        .iter()
        .flatten()
        .copied()
        .filter(|v| v.is_finite())
        .collect();
    let (lo, hi) = finite
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let span = if hi > lo { hi - lo } else { 1.0 };
    let (ex, ey) = (cell_edges(x), cell_edges(y));
    render(path, (1000, 760), |root| {
        let (top, body) = root.split_vertically(50);
        top.titled(
            title,
            ("sans-serif", title_size(title, 20.0, top.dim_in_pixel().0)),
        )
        .map_err(|e| anyhow!("{e}"))?;
        let (plot_area, bar_area) = body.split_horizontally(860);
        let xs = (ex[0].min(ex[ex.len() - 1]), ex[0].max(ex[ex.len() - 1]));
        let ys = (ey[0].min(ey[ey.len() - 1]), ey[0].max(ey[ey.len() - 1]));
        let mut chart = framed_chart(&plot_area, xs, ys, (labels.0, labels.1))?;
        for (j, row) in z.iter().enumerate() {
            for (i, &v) in row.iter().enumerate() {
                let style = if v.is_finite() {
                    colour_map((v - lo) / span).filled()
                } else {
                    RGBColor(200, 200, 200).filled()
                };
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(ex[i], ey[j]), (ex[i + 1], ey[j + 1])],
                        style,
                    )))
                    .map_err(|e| anyhow!("{e}"))?;
            }
        }
        let crosses: Vec<(f64, f64)> = marked
            .iter()
            .enumerate()
            .flat_map(|(j, row)| {
                row.iter()
                    .enumerate()
                    .filter(|(_, m)| **m)
                    .map(move |(i, _)| (i, j))
            })
            .filter(|&(i, j)| i < x.len() && j < y.len())
            .map(|(i, j)| (x[i], y[j]))
            .collect();
        if !crosses.is_empty() {
            chart
                .draw_series(
                    crosses
                        .iter()
                        .map(|&p| Cross::new(p, 7, BLACK.stroke_width(2))),
                )
                .map_err(|e| anyhow!("{e}"))?;
            plot_area
                .draw(&Text::new(
                    format!("x: {mark_label}"),
                    (100, 0),
                    ("sans-serif", 12).into_font(),
                ))
                .map_err(|e| anyhow!("{e}"))?;
        }
        if hi > lo && x.len() > 1 && y.len() > 1 {
            for k in 1..=levels {
                let level = lo + span * k as f64 / (levels + 1) as f64;
                let segments = contour_segments(x, y, z, level);
                chart
                    .draw_series(
                        segments
                            .iter()
                            .map(|s| PathElement::new(s.to_vec(), WHITE.stroke_width(2))),
                    )
                    .map_err(|e| anyhow!("{e}"))?;
                if let Some(s) = segments.get(segments.len() / 2) {
                    // At the segment's middle, kept inside the frame (a
                    // label at the edge was cut).
                    let (sx, sy) = (xs.1 - xs.0, ys.1 - ys.0);
                    let at = (
                        (0.5 * (s[0].0 + s[1].0)).clamp(xs.0 + 0.02 * sx, xs.1 - 0.12 * sx),
                        (0.5 * (s[0].1 + s[1].1)).clamp(ys.0 + 0.06 * sy, ys.1 - 0.02 * sy),
                    );
                    chart
                        .draw_series(std::iter::once(Text::new(
                            format!("{level:.4}"),
                            at,
                            ("sans-serif", 13).into_font().color(&WHITE),
                        )))
                        .map_err(|e| anyhow!("{e}"))?;
                }
            }
        }
        // Colour bar.
        let mut bar = ChartBuilder::on(&bar_area)
            .margin(12)
            .y_label_area_size(60)
            .x_label_area_size(45)
            .build_cartesian_2d(0.0..1.0, lo..(lo + span))
            .map_err(|e| anyhow!("{e}"))?;
        bar.configure_mesh()
            .disable_x_mesh()
            .disable_x_axis()
            .y_label_formatter(&|v| tick_label(*v, span))
            .y_desc(labels.2)
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 14))
            .draw()
            .map_err(|e| anyhow!("{e}"))?;
        let steps = 100;
        bar.draw_series((0..steps).map(|k| {
            let a = lo + span * k as f64 / steps as f64;
            let b = lo + span * (k + 1) as f64 / steps as f64;
            Rectangle::new(
                [(0.0, a), (1.0, b)],
                colour_map(k as f64 / steps as f64).filled(),
            )
        }))
        .map_err(|e| anyhow!("{e}"))?;
        Ok(())
    })
}
