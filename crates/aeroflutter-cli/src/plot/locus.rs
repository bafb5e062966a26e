//! The root-locus figure: the branches' eigenvalues in the complex plane,
//! coloured by the speed.

use super::base::{
    PALETTE, enabled, framed_chart, legend, range, render, sampled, tick_label, title_size,
};
use anyhow::{Result, anyhow};
use plotters::prelude::*;
use std::path::Path;

/// One branch of a root locus: points `(Re, Im, V)`.
pub struct LocusBranch {
    /// Legend label.
    pub label: String,
    /// `(Re s, Im s, V)` along the branch.
    pub points: Vec<(f64, f64, f64)>,
}

/// A colour from blue (0) through green to yellow (1).
pub(super) fn speed_colour(t: f64) -> RGBColor {
    let t = t.clamp(0.0, 1.0);
    let stops = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let x = t * (stops.len() - 1) as f64;
    let i = (x.floor() as usize).min(stops.len() - 2);
    let f = x - i as f64;
    let mix = |a: f64, b: f64| (a + (b - a) * f).round() as u8;
    let (a, b) = (stops[i], stops[i + 1]);
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// A root locus: continuous-time eigenvalues of each branch in the
/// complex plane, markers coloured by the speed (blue: lowest, yellow:
/// highest), the imaginary axis drawn, and the flutter crossings marked.
pub fn root_locus(
    path: &Path,
    title: &str,
    branches: &[LocusBranch],
    crossings: &[(f64, f64)],
    axis_labels: (&str, &str),
) -> Result<()> {
    if !enabled() {
        return Ok(());
    }
    render(path, (1000, 760), |root| {
        let (top, body) = root.split_vertically(50);
        top.titled(
            title,
            ("sans-serif", title_size(title, 22.0, top.dim_in_pixel().0)),
        )
        .map_err(|e| anyhow!("{e}"))?;
        let all = || branches.iter().flat_map(|b| b.points.iter());
        let xs = range(all().map(|p| p.0).chain([0.0]));
        let ys = range(all().map(|p| p.1));
        let vs = range(all().map(|p| p.2));
        let mut chart = framed_chart(&body, xs, ys, axis_labels)?;
        chart
            .draw_series(DashedLineSeries::new(
                [(0.0, ys.0), (0.0, ys.1)],
                8,
                5,
                BLACK.stroke_width(1),
            ))
            .map_err(|e| anyhow!("{e}"))?
            .label("stability boundary (Re s = 0)")
            .legend(|(x, y)| PathElement::new([(x - 10, y), (x + 10, y)], BLACK.stroke_width(1)));
        let span = (vs.1 - vs.0).max(1e-12);
        for (i, b) in branches.iter().enumerate() {
            let line = PALETTE[i % PALETTE.len()].mix(0.5);
            let pts: Vec<(f64, f64)> = b.points.iter().map(|p| (p.0, p.1)).collect();
            chart
                .draw_series(LineSeries::new(pts, line.stroke_width(1)))
                .map_err(|e| anyhow!("{e}"))?
                .label(b.label.as_str())
                .legend(move |(x, y)| {
                    PathElement::new([(x - 10, y), (x + 10, y)], line.stroke_width(2))
                });
            chart
                .draw_series(b.points.iter().map(|p| {
                    Circle::new((p.0, p.1), 4, speed_colour((p.2 - vs.0) / span).filled())
                }))
                .map_err(|e| anyhow!("{e}"))?;
        }
        if !crossings.is_empty() {
            chart
                .draw_series(
                    crossings
                        .iter()
                        .map(|&p| Cross::new(p, 9, RED.stroke_width(3))),
                )
                .map_err(|e| anyhow!("{e}"))?
                .label("flutter (|lambda| = 1)")
                .legend(|(x, y)| Cross::new((x, y), 6, RED.stroke_width(3)));
        }
        let drawn: Vec<(f64, f64)> = branches
            .iter()
            .flat_map(|b| {
                let pts: Vec<(f64, f64)> = b.points.iter().map(|p| (p.0, p.1)).collect();
                sampled(&pts, xs, ys)
            })
            .chain(sampled(&[(0.0, ys.0), (0.0, ys.1)], xs, ys))
            .chain(crossings.iter().copied())
            .collect();
        let mut labels: Vec<&str> = vec!["stability boundary (Re s = 0)"];
        labels.extend(branches.iter().map(|b| b.label.as_str()));
        if !crossings.is_empty() {
            labels.push("flutter (|lambda| = 1)");
        }
        legend(
            &mut chart,
            (xs, ys),
            &drawn,
            &labels,
            SeriesLabelPosition::UpperLeft,
        )?;
        speed_bar(&body, vs)?;
        Ok(())
    })
}

/// The colour scale of the speed range `vs`, in the top right corner of
/// `body`.
pub(super) fn speed_bar(
    body: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>,
    vs: (f64, f64),
) -> Result<()> {
    let (w, _) = body.dim_in_pixel();
    let (x0, y0) = (w as i32 - 260, 20);
    for k in 0..100 {
        let c = speed_colour(k as f64 / 99.0);
        body.draw(&Rectangle::new(
            [(x0 + 2 * k, y0), (x0 + 2 * k + 2, y0 + 14)],
            c.filled(),
        ))
        .map_err(|e| anyhow!("{e}"))?;
    }
    let style = ("sans-serif", 13).into_font();
    // The data's speeds (the range less its 5 % pads), with ticks at the
    // ends, the quarters and the middle under the bar.
    let (lo, hi) = (
        vs.0 + 0.05 / 1.1 * (vs.1 - vs.0),
        vs.1 - 0.05 / 1.1 * (vs.1 - vs.0),
    );
    body.draw(&Text::new("V", (x0 - 18, y0), style.clone()))
        .map_err(|e| anyhow!("{e}"))?;
    for q in 0..5 {
        let f = q as f64 / 4.0;
        let x = x0 + (200.0 * f).round() as i32;
        body.draw(&PathElement::new(
            [(x, y0 + 14), (x, y0 + 19)],
            BLACK.stroke_width(1),
        ))
        .map_err(|e| anyhow!("{e}"))?;
        let label = tick_label(lo + f * (hi - lo), hi - lo);
        let width = 7 * label.chars().count() as i32;
        body.draw(&Text::new(label, (x - width / 2, y0 + 21), style.clone()))
            .map_err(|e| anyhow!("{e}"))?;
    }
    Ok(())
}
