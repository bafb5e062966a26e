//! The wake's figures: snapshots, near-field views and animations.

use anyhow::{Result, anyhow};
use plotters::prelude::*;
use std::path::Path;

use super::base::*;

/// Point vortices coloured by the sign of their circulation (red positive,
/// blue negative), with the plate drawn in black; coordinates in chords.
pub struct WakeFigure<'a> {
    /// Vortex abscissae, chords.
    pub x: &'a [f64],
    /// Vortex ordinates, chords.
    pub y: &'a [f64],
    /// Circulations.
    pub gamma: &'a [f64],
    /// Whether each vortex was shed at the leading edge (empty: none was).
    pub leading_edge: &'a [bool],
    /// Plate leading and trailing edge, chords.
    pub plate: [(f64, f64); 2],
    /// A flap's hinge, chords (`None`: a straight plate).
    pub hinge: Option<(f64, f64)>,
    /// Title.
    pub title: String,
}

/// Draws one wake panel: vortices inside `xr` coloured by sign, the plate,
/// a legend.
pub(crate) fn wake_panel(
    area: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>,
    fig: &WakeFigure<'_>,
    xr: (f64, f64),
    yr: (f64, f64),
    caption: &str,
) -> Result<()> {
    // The near wake to scale (one chord as long across as along): the
    // shorter range widened about its centre to the frame's aspect.
    let any_leading = fig.leading_edge.iter().any(|&l| l);
    let kinds = [
        (false, true, RED, "clockwise (+) circulation"),
        (false, false, BLUE, "counter-clockwise (-)"),
        (
            true,
            true,
            RGBColor(230, 140, 0),
            "leading edge, clockwise (+)",
        ),
        (
            true,
            false,
            RGBColor(0, 150, 80),
            "leading edge, counter-clockwise (-)",
        ),
    ];
    let mut labels: Vec<&str> = kinds
        .iter()
        .filter(|k| any_leading || !k.0)
        .map(|k| k.3)
        .collect();
    labels.push("plate");
    let (w, h) = area.dim_in_pixel();
    let (pw, ph) = (f64::from(w) - 120.0, f64::from(h) - 86.0);
    let (xr, yr) = if caption.contains("near wake") || !caption.contains("whole wake") {
        to_scale(xr, yr, (pw.max(1.0), ph.max(1.0)))
    } else {
        // The whole wake, not to scale: room above it for the legend
        // where the wake fills every corner.
        let points: Vec<(f64, f64)> = fig.x.iter().copied().zip(fig.y.iter().copied()).collect();
        let yr = room_for_legend(
            &points,
            xr,
            yr,
            &labels,
            (pw.max(1.0) as u32, ph.max(1.0) as u32),
        );
        (xr, yr)
    };
    let mut chart = ChartBuilder::on(area)
        .margin(10)
        .margin_right(30)
        .caption(caption, ("sans-serif", 16))
        .x_label_area_size(40)
        .y_label_area_size(80)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
        .map_err(|e| anyhow!("{e}"))?;
    let (sx, sy) = (xr.1 - xr.0, yr.1 - yr.0);
    chart
        .configure_mesh()
        .x_label_formatter(&|v| tick_label(*v, sx))
        .y_label_formatter(&|v| tick_label(*v, sy))
        .x_desc("x / c (downstream)")
        .y_desc("y / c")
        .light_line_style(RGBColor(238, 238, 238))
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .draw()
        .map_err(|e| anyhow!("{e}"))?;
    let inside = |i: &usize| fig.x[*i] >= xr.0 && fig.x[*i] <= xr.1;
    let leading = |i: usize| fig.leading_edge.get(i).copied().unwrap_or(false);
    for (from_le, positive, colour, name) in kinds {
        if from_le && !any_leading {
            continue;
        }
        chart
            .draw_series(
                (0..fig.x.len())
                    .filter(inside)
                    .filter(|&i| leading(i) == from_le && (fig.gamma[i] > 0.0) == positive)
                    .map(|i| Circle::new((fig.x[i], fig.y[i]), 2, colour.filled())),
            )
            .map_err(|e| anyhow!("{e}"))?
            .label(name)
            .legend(move |(x, y)| Circle::new((x, y), 4, colour.filled()));
    }
    let outline = plate_outline(fig);
    chart
        .draw_series(LineSeries::new(outline.clone(), BLACK.stroke_width(3)))
        .map_err(|e| anyhow!("{e}"))?
        .label("plate")
        .legend(|(x, y)| PathElement::new([(x - 8, y), (x + 8, y)], BLACK.stroke_width(3)));
    let drawn: Vec<(f64, f64)> = (0..fig.x.len())
        .filter(inside)
        .map(|i| (fig.x[i], fig.y[i]))
        .chain(sampled(&outline, xr, yr))
        .collect();
    legend(
        &mut chart,
        (xr, yr),
        &drawn,
        &labels,
        SeriesLabelPosition::UpperRight,
    )?;
    Ok(())
}

/// The ranges `xr`, `yr` widened (`yr` about its centre, `xr` downstream
/// from its start) so that a
/// frame of `pixels` (width, height) draws them to the same scale.
pub(crate) fn to_scale(
    xr: (f64, f64),
    yr: (f64, f64),
    pixels: (f64, f64),
) -> ((f64, f64), (f64, f64)) {
    let (sx, sy) = (xr.1 - xr.0, yr.1 - yr.0);
    let want = pixels.1 / pixels.0;
    if sy < want * sx {
        let c = 0.5 * (yr.0 + yr.1);
        let h = 0.5 * want * sx;
        (xr, (c - h, c + h))
    } else {
        // Widened downstream only: the frame starts at the plate (no empty
        // space ahead of the leading edge).
        let w = sy / want;
        ((xr.0, xr.0 + w), yr)
    }
}

/// The plate as drawn: leading edge, the hinge of a flap, trailing edge.
fn plate_outline(fig: &WakeFigure<'_>) -> Vec<(f64, f64)> {
    std::iter::once(fig.plate[0])
        .chain(fig.hinge)
        .chain(std::iter::once(fig.plate[1]))
        .collect()
}

/// The axis ranges of the near wake (up to `near` chords downstream).
pub(crate) fn near_ranges(fig: &WakeFigure<'_>, near: f64) -> ((f64, f64), (f64, f64)) {
    let outline = plate_outline(fig);
    let yr = range(
        (0..fig.x.len())
            .filter(|&i| fig.x[i] <= near)
            .map(|i| fig.y[i])
            .chain(outline.iter().map(|p| p.1)),
    );
    let ahead = outline.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
    ((ahead - 0.2, near), yr)
}

/// The whole wake (top) and the near wake, the first `near` chords behind
/// the leading edge (bottom).
pub fn wake(path: &Path, fig: &WakeFigure<'_>, near: f64) -> Result<()> {
    if !enabled() {
        return Ok(());
    }
    render(path, (1200, 900), |root| {
        let (top, body) = root.split_vertically(50);
        top.titled(
            &fig.title,
            (
                "sans-serif",
                title_size(&fig.title, 24.0, top.dim_in_pixel().0),
            ),
        )
        .map_err(|e| anyhow!("{e}"))?;
        let (full, zoom) = body.split_vertically(420);
        let xr = range(
            fig.x
                .iter()
                .copied()
                .chain([fig.plate[0].0, fig.plate[1].0]),
        );
        let yr = range(
            fig.y
                .iter()
                .copied()
                .chain([fig.plate[0].1, fig.plate[1].1]),
        );
        wake_panel(&full, fig, xr, yr, "whole wake (not to scale: y stretched)")?;
        let (xn, yn) = near_ranges(fig, near);
        wake_panel(&zoom, fig, xn, yn, "near wake (to scale)")
    })
}

/// Near-wake snapshots (each with its own title as caption), stacked, on
/// common axes.
pub fn wake_snapshots(
    path: &Path,
    title: &str,
    frames: &[WakeFigure<'_>],
    near: f64,
) -> Result<()> {
    if !enabled() {
        return Ok(());
    }
    let h = 300 * frames.len() as u32 + 50;
    let yr = common_y(frames, near);
    render(path, (1100, h), |root| {
        let (top, body) = root.split_vertically(50);
        top.titled(
            title,
            ("sans-serif", title_size(title, 22.0, top.dim_in_pixel().0)),
        )
        .map_err(|e| anyhow!("{e}"))?;
        for (area, f) in body.split_evenly((frames.len(), 1)).iter().zip(frames) {
            let (xn, _) = near_ranges(f, near);
            wake_panel(area, f, xn, yr, &f.title)?;
        }
        Ok(())
    })
}

pub(crate) fn common_y(frames: &[WakeFigure<'_>], near: f64) -> (f64, f64) {
    frames
        .iter()
        .map(|f| near_ranges(f, near).1)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (lo, hi)| {
            (a.min(lo), b.max(hi))
        })
}

/// An animated GIF of near-wake frames on common axes, `delay_ms` apart,
/// written atomically.
pub fn wake_gif(path: &Path, frames: &[WakeFigure<'_>], near: f64, delay_ms: u32) -> Result<()> {
    if !enabled() {
        return Ok(());
    }
    register_font();
    let yr = common_y(frames, near);
    crate::output::write_via_temp(path, |tmp| {
        let root = BitMapBackend::gif(tmp, (900, 420), delay_ms)
            .map_err(|e| anyhow!("{e}"))?
            .into_drawing_area();
        for f in frames {
            root.fill(&WHITE).map_err(|e| anyhow!("{e}"))?;
            let (xn, _) = near_ranges(f, near);
            wake_panel(&root, f, xn, yr, &f.title)?;
            root.present().map_err(|e| anyhow!("{e}"))?;
        }
        Ok(())
    })
}
