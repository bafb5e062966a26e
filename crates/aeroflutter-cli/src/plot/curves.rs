//! Curves on shared axes: time series, V-g diagrams and general panels.

use anyhow::{Result, anyhow};
use plotters::prelude::*;
use std::path::Path;

use super::base::*;

/// A stack of time series sharing the abscissa: `(label, values)` panels.
pub fn time_series(
    path: &Path,
    title: &str,
    time: &[f64],
    x_label: &str,
    panels: &[(&str, &[f64])],
) -> Result<()> {
    if !enabled() {
        return Ok(());
    }
    let height = 220 * panels.len() as u32 + 60;
    render(path, (1100, height), |root| {
        let (top, body) = root.split_vertically(50);
        top.titled(
            title,
            ("sans-serif", title_size(title, 24.0, top.dim_in_pixel().0)),
        )
        .map_err(|e| anyhow!("{e}"))?;
        let (t0, t1) = (
            time.first().copied().unwrap_or(0.0),
            time.last().copied().unwrap_or(1.0),
        );
        let t1 = if t1 > t0 { t1 } else { t0 + 1.0 };
        for (area, (label, values)) in body.split_evenly((panels.len(), 1)).iter().zip(panels) {
            // The impulsive start puts a one-step spike into the loads; where
            // the first 1 % of the run reaches three times beyond the rest,
            // the axis range ignores it so that the response stays readable
            // (the spike is clipped, not hidden in the data files). A
            // release from an initial pitch is no spike: it stays in range.
            let skip = (values.len() / 100).min(values.len().saturating_sub(1));
            let peak = |x: &[f64]| {
                x.iter()
                    .filter(|v| v.is_finite())
                    .fold(0.0f64, |m, v| m.max(v.abs()))
            };
            let spike = peak(&values[..skip]) > 3.0 * peak(&values[skip..]);
            let from = if spike { skip } else { 0 };
            let (lo, hi) = range(values[from..].iter().copied());
            let mut chart = ChartBuilder::on(area)
                .margin(8)
                .margin_right(30)
                .x_label_area_size(40)
                .y_label_area_size(90)
                .build_cartesian_2d(t0..t1, lo..hi)
                .map_err(|e| anyhow!("{e}"))?;
            let (sx, sy) = (t1 - t0, hi - lo);
            chart
                .configure_mesh()
                .x_label_formatter(&|v| tick_label(*v, sx))
                .y_label_formatter(&|v| tick_label(*v, sy))
                .x_desc(x_label)
                .y_desc(*label)
                .light_line_style(RGBColor(238, 238, 238))
                .label_style(("sans-serif", 14))
                .axis_desc_style(("sans-serif", 16))
                .draw()
                .map_err(|e| anyhow!("{e}"))?;
            chart
                .draw_series(LineSeries::new(
                    time.iter().copied().zip(values.iter().copied()),
                    BLUE.stroke_width(1),
                ))
                .map_err(|e| anyhow!("{e}"))?;
        }
        Ok(())
    })
}

/// One curve of a [`Panel`].
pub struct Series {
    /// Legend label.
    pub label: String,
    /// Points `(x, y)`; non-finite ones are skipped.
    pub points: Vec<(f64, f64)>,
    /// How it is drawn.
    pub style: Style,
}

/// How a [`Series`] is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// A line with filled markers (markers left out above 80 points).
    Line,
    /// A black dashed line without markers: a reference (theory), which
    /// does not set the panel's ordinate range when other curves are in it.
    Dashed,
    /// Hollow markers without a line: points that are not settled or
    /// otherwise less certain than their neighbours.
    Hollow,
    /// Crosses without a line: marked points (crossings of zero damping).
    Cross,
    /// A black dotted line without markers: a second reference, told
    /// apart from a [`Style::Dashed`] one.
    Dotted,
    /// A grey dashed vertical line across the panel at the first point's
    /// abscissa (a flutter speed); it sets neither range.
    Vertical,
    /// Error bars: each pair of consecutive points `(x, low), (x, high)`
    /// a vertical bar with caps, black (build them with [`error_bars`]).
    ErrorBars,
}

/// The points of a [`Style::ErrorBars`] series: a bar from `y - e` to
/// `y + e` at each `(x, y, e)` (non-finite errors left out).
pub fn error_bars(points: impl IntoIterator<Item = (f64, f64, f64)>) -> Vec<(f64, f64)> {
    points
        .into_iter()
        .filter(|p| p.2.is_finite())
        .flat_map(|(x, y, e)| [(x, y - e), (x, y + e)])
        .collect()
}

/// A chart: axis labels and curves.
pub struct Panel {
    /// Abscissa label, with unit.
    pub x_label: String,
    /// Ordinate label, with unit.
    pub y_label: String,
    /// The curves.
    pub series: Vec<Series>,
    /// Legend in the upper right corner instead of the upper left.
    pub legend_right: bool,
}

/// The two panels of a V-g diagram: damping and frequency against the
/// reduced velocity.
pub fn vg_panels(damping: Vec<Series>, frequency: Vec<Series>) -> [Panel; 2] {
    let panel = |y_label: &str, series| Panel {
        x_label: "reduced velocity V = U / (b w_alpha)".into(),
        y_label: y_label.into(),
        series,
        legend_right: false,
    };
    [
        panel("damping ratio zeta", damping),
        panel("frequency w / w_alpha", frequency),
    ]
}

/// Panels stacked vertically, each with its curves and a legend.
pub fn curves(path: &Path, title: &str, panels: &[Panel]) -> Result<()> {
    if !enabled() {
        return Ok(());
    }
    let height = 380 * panels.len() as u32 + 60;
    render(path, (1000, height), |root| {
        let (top, body) = root.split_vertically(50);
        top.titled(
            title,
            ("sans-serif", title_size(title, 22.0, top.dim_in_pixel().0)),
        )
        .map_err(|e| anyhow!("{e}"))?;
        for (area, panel) in body.split_evenly((panels.len(), 1)).iter().zip(panels) {
            let finite = |p: &&(f64, f64)| p.0.is_finite() && p.1.is_finite();
            let reference = |s: &&Series| matches!(s.style, Style::Dashed | Style::Dotted);
            let xs = range(
                panel
                    .series
                    .iter()
                    .filter(|s| s.style != Style::Vertical)
                    .flat_map(|s| s.points.iter().filter(finite).map(|p| p.0)),
            );
            // The ordinate range from the computed curves; references only
            // where there is nothing else (they are clipped to it).
            let computed = panel
                .series
                .iter()
                .any(|s| !reference(&s) && s.style != Style::Vertical);
            let ys = range(
                panel
                    .series
                    .iter()
                    .filter(|s| s.style != Style::Vertical && (!computed || !reference(s)))
                    .flat_map(|s| s.points.iter().filter(finite).map(|p| p.1)),
            );
            let labels: Vec<&str> = panel.series.iter().map(|s| s.label.as_str()).collect();
            let ys = with_legend_room(
                &panel.series,
                xs,
                ys,
                &labels,
                (area.dim_in_pixel().0, area.dim_in_pixel().1),
            );
            let inside = |p: &&(f64, f64)| p.1 >= ys.0 && p.1 <= ys.1;
            let mut chart = framed_chart(
                area,
                xs,
                ys,
                (panel.x_label.as_str(), panel.y_label.as_str()),
            )?;
            // Each vertical line its own dash, so that two flutter speeds
            // are told apart.
            let mut verticals = 0usize;
            for (i, s) in panel.series.iter().enumerate() {
                let colour = match s.style {
                    Style::Dashed | Style::Dotted | Style::Hollow | Style::ErrorBars => BLACK,
                    Style::Cross => RGBColor(200, 30, 30),
                    Style::Vertical => RGBColor(120, 120, 120),
                    _ => PALETTE[i % PALETTE.len()],
                };
                let pts: Vec<(f64, f64)> = s.points.iter().filter(finite).copied().collect();
                if s.style == Style::Vertical {
                    let (dash, gap) = [(10, 6), (3, 4), (16, 4), (6, 3)][verticals % 4];
                    verticals += 1;
                    if let Some(&(x, _)) = pts.first().filter(|p| p.0 >= xs.0 && p.0 <= xs.1) {
                        chart
                            .draw_series(DashedLineSeries::new(
                                [(x, ys.0), (x, ys.1)],
                                dash,
                                gap,
                                colour.stroke_width(2),
                            ))
                            .map_err(|e| anyhow!("{e}"))?
                            .label(s.label.as_str())
                            .legend(move |(x, y)| {
                                let k = key_segments(dash < 5);
                                let st = colour.stroke_width(2);
                                EmptyElement::at((x, y))
                                    + PathElement::new([(k[0].0, 0), (k[0].1, 0)], st)
                                    + PathElement::new([(k[1].0, 0), (k[1].1, 0)], st)
                                    + PathElement::new([(k[2].0, 0), (k[2].1, 0)], st)
                            });
                    }
                } else if matches!(s.style, Style::Dashed | Style::Dotted) {
                    let (dash, gap) = if s.style == Style::Dashed {
                        (8, 5)
                    } else {
                        (2, 4)
                    };
                    // Clipped to the range: pieces inside it.
                    let mut first = true;
                    for piece in pts.split(|p| !inside(&p)).filter(|p| p.len() >= 2) {
                        let drawn = chart
                            .draw_series(DashedLineSeries::new(
                                piece.to_vec(),
                                dash,
                                gap,
                                colour.stroke_width(2),
                            ))
                            .map_err(|e| anyhow!("{e}"))?;
                        if std::mem::take(&mut first) {
                            let dotted = s.style == Style::Dotted;
                            drawn.label(s.label.as_str()).legend(move |(x, y)| {
                                let k = key_segments(dotted);
                                let st = colour.stroke_width(2);
                                EmptyElement::at((x, y))
                                    + PathElement::new([(k[0].0, 0), (k[0].1, 0)], st)
                                    + PathElement::new([(k[1].0, 0), (k[1].1, 0)], st)
                                    + PathElement::new([(k[2].0, 0), (k[2].1, 0)], st)
                                    + PathElement::new([(k[3].0, 0), (k[3].1, 0)], st)
                            });
                        }
                    }
                } else if s.style == Style::Hollow {
                    // White inside, over any filled marker at the point.
                    chart
                        .draw_series(pts.iter().map(|&p| Circle::new(p, 5, WHITE.filled())))
                        .map_err(|e| anyhow!("{e}"))?;
                    chart
                        .draw_series(
                            pts.into_iter()
                                .map(|p| Circle::new(p, 5, colour.stroke_width(2))),
                        )
                        .map_err(|e| anyhow!("{e}"))?
                        .label(s.label.as_str())
                        .legend(move |(x, y)| Circle::new((x, y), 4, colour.stroke_width(2)));
                } else if s.style == Style::ErrorBars {
                    // Caps a fixed fraction of the abscissa's span wide.
                    let cap = 0.006 * (xs.1 - xs.0).max(1e-9 * xs.0.abs().max(1.0));
                    let bars: Vec<[(f64, f64); 2]> =
                        pts.chunks_exact(2).map(|p| [p[0], p[1]]).collect();
                    let st = colour.stroke_width(2);
                    chart
                        .draw_series(bars.iter().flat_map(|&[lo, hi]| {
                            [
                                PathElement::new(vec![lo, hi], st),
                                PathElement::new(vec![(lo.0 - cap, lo.1), (lo.0 + cap, lo.1)], st),
                                PathElement::new(vec![(hi.0 - cap, hi.1), (hi.0 + cap, hi.1)], st),
                            ]
                        }))
                        .map_err(|e| anyhow!("{e}"))?
                        .label(s.label.as_str())
                        .legend(move |(x, y)| {
                            EmptyElement::at((x, y))
                                + PathElement::new([(0, -6), (0, 6)], st)
                                + PathElement::new([(-4, -6), (4, -6)], st)
                                + PathElement::new([(-4, 6), (4, 6)], st)
                        });
                } else if s.style == Style::Cross {
                    chart
                        .draw_series(
                            pts.into_iter()
                                .map(|p| Cross::new(p, 7, colour.stroke_width(3))),
                        )
                        .map_err(|e| anyhow!("{e}"))?
                        .label(s.label.as_str())
                        .legend(move |(x, y)| Cross::new((x, y), 5, colour.stroke_width(3)));
                } else {
                    chart
                        .draw_series(LineSeries::new(pts.clone(), colour.stroke_width(2)))
                        .map_err(|e| anyhow!("{e}"))?
                        .label(s.label.as_str())
                        .legend(move |(x, y)| Circle::new((x, y), 4, colour.filled()));
                    // Markers only where points are few enough to be told apart.
                    if pts.len() <= 80 {
                        chart
                            .draw_series(
                                pts.into_iter().map(|p| Circle::new(p, 4, colour.filled())),
                            )
                            .map_err(|e| anyhow!("{e}"))?;
                    }
                }
            }
            let drawn = drawn_points(&panel.series, xs, ys);
            legend(
                &mut chart,
                (xs, ys),
                &drawn,
                &labels,
                if panel.legend_right {
                    SeriesLabelPosition::UpperRight
                } else {
                    SeriesLabelPosition::UpperLeft
                },
            )?;
        }
        Ok(())
    })
}

/// The points of `series` as drawn on axes `xs` by `ys`, for placing a
/// legend: lines sampled along their segments, references only inside
/// the ordinate range, error bars and vertical lines along their length.
pub(crate) fn drawn_points(series: &[Series], xs: (f64, f64), ys: (f64, f64)) -> Vec<(f64, f64)> {
    let finite = |p: &&(f64, f64)| p.0.is_finite() && p.1.is_finite();
    let inside = |p: &&(f64, f64)| p.1 >= ys.0 && p.1 <= ys.1;
    series
        .iter()
        .flat_map(|s| {
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .filter(finite)
                .filter(|p| !matches!(s.style, Style::Dashed | Style::Dotted) || inside(p))
                .copied()
                .collect();
            match s.style {
                Style::Line | Style::Dashed | Style::Dotted => sampled(&pts, xs, ys),
                Style::Vertical => pts
                    .first()
                    .map(|p| sampled(&[(p.0, ys.0), (p.0, ys.1)], xs, ys))
                    .unwrap_or_default(),
                Style::ErrorBars => pts
                    .chunks_exact(2)
                    .flat_map(|b| sampled(b, xs, ys))
                    .collect(),
                _ => pts,
            }
        })
        .collect()
}

/// The ordinate range `ys`, raised at the top where every corner's legend
/// box would cover data (a single-angle flutter speed between a reference
/// line and its error bar, a wake across the frame) so that the box sits
/// above the data. `area` is the panel's size in pixels (the plotting
/// area is the chart's, less its margins and label areas).
pub(crate) fn with_legend_room(
    series: &[Series],
    xs: (f64, f64),
    ys: (f64, f64),
    labels: &[&str],
    area: (u32, u32),
) -> (f64, f64) {
    let plotting = (area.0.saturating_sub(132), area.1.saturating_sub(69));
    room_for_legend(&drawn_points(series, xs, ys), xs, ys, labels, plotting)
}
