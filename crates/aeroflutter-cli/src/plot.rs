//! Figures (PNG) drawn with plotters and the bundled DejaVu Sans font, so
//! no system font library is needed. Each figure is drawn to a temporary
//! file and renamed into place.

use anyhow::{Result, anyhow};
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

pub mod continuation;
mod locus;
pub use locus::{LocusBranch, root_locus};

static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
static REGISTER: Once = Once::new();

fn register_font() {
    REGISTER.call_once(|| {
        // The font is bundled and valid; a failure would only lose labels.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// Draws with `draw` into a PNG at `path`, atomically.
fn render(
    path: &Path,
    size: (u32, u32),
    draw: impl FnOnce(DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>) -> Result<()>,
) -> Result<()> {
    register_font();
    figure_log::start();
    crate::output::write_via_temp(path, |tmp| {
        let root = BitMapBackend::new(tmp, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| anyhow!("{e}"))?;
        draw(root.clone())?;
        root.present().map_err(|e| anyhow!("{e}"))?;
        Ok(())
    })?;
    figure_log::finish(path);
    Ok(())
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        lo.abs().max(1e-12) * 0.1
    };
    (lo - pad, hi + pad)
}

static ENABLED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(true);

/// Turns every figure of this process on or off (a study's points skip
/// their figures unless `study.figures = true`).
pub fn set_enabled(on: bool) {
    ENABLED.store(on, std::sync::atomic::Ordering::Relaxed);
}

fn enabled() -> bool {
    ENABLED.load(std::sync::atomic::Ordering::Relaxed)
}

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
    /// Title.
    pub title: String,
}

/// Draws one wake panel: vortices inside `xr` coloured by sign, the plate,
/// a legend.
fn wake_panel(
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
    chart
        .draw_series(LineSeries::new(fig.plate, BLACK.stroke_width(3)))
        .map_err(|e| anyhow!("{e}"))?
        .label("plate")
        .legend(|(x, y)| PathElement::new([(x - 8, y), (x + 8, y)], BLACK.stroke_width(3)));
    let drawn: Vec<(f64, f64)> = (0..fig.x.len())
        .filter(inside)
        .map(|i| (fig.x[i], fig.y[i]))
        .chain(sampled(&fig.plate, xr, yr))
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
fn to_scale(xr: (f64, f64), yr: (f64, f64), pixels: (f64, f64)) -> ((f64, f64), (f64, f64)) {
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

/// The axis ranges of the near wake (up to `near` chords downstream).
fn near_ranges(fig: &WakeFigure<'_>, near: f64) -> ((f64, f64), (f64, f64)) {
    let yr = range(
        (0..fig.x.len())
            .filter(|&i| fig.x[i] <= near)
            .map(|i| fig.y[i])
            .chain([fig.plate[0].1, fig.plate[1].1]),
    );
    ((fig.plate[0].0.min(fig.plate[1].0) - 0.2, near), yr)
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

fn common_y(frames: &[WakeFigure<'_>], near: f64) -> (f64, f64) {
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

const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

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

/// A chart with the common frame: axes over `xs` x `ys`, grid, labels.
type Chart<'a, 'b> = ChartContext<
    'a,
    BitMapBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

fn framed_chart<'a, 'b>(
    area: &'a DrawingArea<BitMapBackend<'b>, plotters::coord::Shift>,
    xs: (f64, f64),
    ys: (f64, f64),
    labels: (&str, &str),
) -> Result<Chart<'a, 'b>> {
    let mut chart = ChartBuilder::on(area)
        .margin(12)
        .margin_right(30)
        .x_label_area_size(45)
        .y_label_area_size(90)
        .build_cartesian_2d(xs.0..xs.1, ys.0..ys.1)
        .map_err(|e| anyhow!("{e}"))?;
    let (sx, sy) = (xs.1 - xs.0, ys.1 - ys.0);
    chart
        .configure_mesh()
        .x_label_formatter(&|v| tick_label(*v, sx))
        .y_label_formatter(&|v| tick_label(*v, sy))
        .x_desc(labels.0)
        .y_desc(labels.1)
        .light_line_style(RGBColor(238, 238, 238))
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .draw()
        .map_err(|e| anyhow!("{e}"))?;
    Ok(chart)
}

/// Draws the legend of `chart` (axes `xs` by `ys`) in the corner whose box
/// covers the fewest of the data's `points` (lines sampled along their
/// segments), `prefer` first among equals; `labels` are the legend's
/// entries (their number and length give the box's size).
fn legend<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    (xs, ys): ((f64, f64), (f64, f64)),
    points: &[(f64, f64)],
    labels: &[&str],
    prefer: SeriesLabelPosition,
) -> Result<()> {
    let size = legend_size(labels, chart.plotting_area().dim_in_pixel());
    let fractions: Vec<(f64, f64)> = points
        .iter()
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .map(|p| ((p.0 - xs.0) / (xs.1 - xs.0), (p.1 - ys.0) / (ys.1 - ys.0)))
        .collect();
    let (position, under, best) = best_corner(&fractions, size, prefer);
    figure_log::legend(under, best, fractions.len());
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .position(position)
        .draw()
        .map_err(|e| anyhow!("{e}"))
}

/// The corner for a legend box of `size` (fractions of the frame) that
/// covers the fewest of `points` (fractions of the frame), `prefer` first
/// among equals: the corner, the points it covers, and the fewest any
/// corner would (the same, by construction; logged for the figure rules).
pub fn best_corner(
    points: &[(f64, f64)],
    size: (f64, f64),
    prefer: SeriesLabelPosition,
) -> (SeriesLabelPosition, usize, usize) {
    use SeriesLabelPosition::{LowerLeft, LowerRight, UpperLeft, UpperRight};
    let margin = 0.02;
    let covered = |corner: &SeriesLabelPosition| {
        let (left, upper) = match corner {
            UpperLeft => (true, true),
            UpperRight => (false, true),
            LowerLeft => (true, false),
            _ => (false, false),
        };
        points
            .iter()
            .filter(|&&(fx, fy)| {
                let in_x = if left {
                    fx <= size.0 + margin
                } else {
                    fx >= 1.0 - size.0 - margin
                };
                let in_y = if upper {
                    fy >= 1.0 - size.1 - margin
                } else {
                    fy <= size.1 + margin
                };
                in_x && in_y
            })
            .count()
    };
    let mut order = vec![prefer.clone()];
    for c in [UpperLeft, UpperRight, LowerRight, LowerLeft] {
        if std::mem::discriminant(&c) != std::mem::discriminant(&prefer) {
            order.push(c);
        }
    }
    let counts: Vec<usize> = order.iter().map(covered).collect();
    let best = counts.iter().copied().min().unwrap_or(0);
    let k = counts.iter().position(|&c| c == best).unwrap_or(0);
    (order.swap_remove(k), best, best)
}

/// The four segments (pixel offsets along x) of a legend key across 20
/// pixels: dashes for a dashed line (`dotted` false), dots for a dotted one.
fn key_segments(dotted: bool) -> [(i32, i32); 4] {
    if dotted {
        [(-10, -8), (-4, -2), (2, 4), (8, 10)]
    } else {
        [(-10, -5), (-2, 3), (6, 10), (10, 10)]
    }
}
/// Points along the polyline `pts`: its vertices and, on long segments,
/// points between (so that a legend box is not placed across a line).
fn sampled(pts: &[(f64, f64)], xs: (f64, f64), ys: (f64, f64)) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(pts.len() * 2);
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let d = ((b.0 - a.0) / (xs.1 - xs.0)).hypot((b.1 - a.1) / (ys.1 - ys.0));
        let n = (d / 0.01).ceil().clamp(1.0, 200.0) as usize;
        out.extend((0..n).map(|k| {
            let t = k as f64 / n as f64;
            (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1))
        }));
    }
    out.extend(pts.last().copied());
    out
}

/// A tick label of an axis spanning `span`: the decimals the ticks'
/// spacing needs, trailing zeros and a lone point dropped (`300`, not
/// `300.`; `2.1`, not `2.10`), never `-0`; scientific notation for very
/// small or large spans.
pub fn tick_label(v: f64, span: f64) -> String {
    let span = if span.is_finite() && span > 0.0 {
        span
    } else {
        1.0
    };
    let text = if v == 0.0 {
        "0".to_string()
    } else if !(1e-3..1e6).contains(&span) || v.abs() >= 1e7 {
        format!("{v:.2e}")
    } else {
        let decimals = (-(span / 20.0).log10()).ceil().clamp(0.0, 12.0) as usize;
        let t = format!("{v:.decimals$}");
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t
        }
    };
    let text = match text.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => text,
    };
    figure_log::tick(&text);
    text
}

/// What each figure drawn on this thread showed, for the figure rules'
/// test: with `AEROFLUTTER_FIGURE_LOG=PATH` every figure appends one JSON
/// line to PATH (`file`, its tick labels, and per legend the data points
/// under it and the fewest any corner would cover).
mod figure_log {
    use std::cell::RefCell;

    #[derive(Default)]
    struct Log {
        ticks: Vec<String>,
        legends: Vec<(usize, usize, usize)>,
    }

    thread_local! {
        static LOG: RefCell<Log> = RefCell::new(Log::default());
    }

    fn on() -> bool {
        std::env::var_os("AEROFLUTTER_FIGURE_LOG").is_some()
    }

    pub fn tick(label: &str) {
        if on() {
            LOG.with(|l| l.borrow_mut().ticks.push(label.to_string()));
        }
    }

    pub fn legend(under: usize, best: usize, points: usize) {
        if on() {
            LOG.with(|l| l.borrow_mut().legends.push((under, best, points)));
        }
    }

    /// Clears the log at the start of a figure.
    pub fn start() {
        LOG.with(|l| *l.borrow_mut() = Log::default());
    }

    /// Appends the figure's line to the log file.
    pub fn finish(file: &std::path::Path) {
        let Some(path) = std::env::var_os("AEROFLUTTER_FIGURE_LOG") else {
            return;
        };
        let line = LOG.with(|l| {
            let l = l.borrow();
            serde_json::json!({
                "file": file.display().to_string(),
                "ticks": l.ticks,
                "legends": l.legends.iter().map(|&(u, b, n)| serde_json::json!({
                    "points_under": u, "fewest_possible": b, "points": n
                })).collect::<Vec<_>>(),
            })
            .to_string()
        });
        use std::io::Write;
        if let Ok(mut f) = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
        {
            let _ = writeln!(f, "{line}");
        }
    }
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
fn drawn_points(series: &[Series], xs: (f64, f64), ys: (f64, f64)) -> Vec<(f64, f64)> {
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

/// The legend box's size as fractions of a plotting area of `w` by `h`
/// pixels, for entries `labels`.
fn legend_size(labels: &[&str], (w, h): (u32, u32)) -> (f64, f64) {
    let longest = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0);
    (
        (50.0 + 7.8 * longest as f64) / f64::from(w.max(1)),
        (10.0 + 20.0 * labels.len() as f64) / f64::from(h.max(1)),
    )
}

/// The ordinate range `ys`, raised at the top where every corner's legend
/// box would cover data (a single-angle flutter speed between a reference
/// line and its error bar, a wake across the frame) so that the box sits
/// above the data. `area` is the panel's size in pixels (the plotting
/// area is the chart's, less its margins and label areas).
fn with_legend_room(
    series: &[Series],
    xs: (f64, f64),
    ys: (f64, f64),
    labels: &[&str],
    area: (u32, u32),
) -> (f64, f64) {
    let plotting = (area.0.saturating_sub(132), area.1.saturating_sub(69));
    room_for_legend(&drawn_points(series, xs, ys), xs, ys, labels, plotting)
}

/// The ordinate range `ys` raised at the top by a legend box's height
/// (entries `labels`, on a plotting area of `plotting` pixels) where every
/// corner's box would cover some of `points`.
fn room_for_legend(
    points: &[(f64, f64)],
    xs: (f64, f64),
    ys: (f64, f64),
    labels: &[&str],
    plotting: (u32, u32),
) -> (f64, f64) {
    let size = legend_size(labels, plotting);
    let fractions: Vec<(f64, f64)> = points
        .iter()
        .map(|p| ((p.0 - xs.0) / (xs.1 - xs.0), (p.1 - ys.0) / (ys.1 - ys.0)))
        .collect();
    let (_, under, _) = best_corner(&fractions, size, SeriesLabelPosition::UpperLeft);
    if under == 0 || size.1 >= 0.6 {
        return ys;
    }
    let grow = (size.1 + 0.03) / (1.0 - size.1 - 0.03);
    (ys.0, ys.1 + grow * (ys.1 - ys.0))
}

/// The edges of a heat map's cells centred on the grid values `v`:
/// halfway between them, the outer cells as wide as their neighbours (on
/// an axis of two values, 0 and 6, the cells sit on 0 and 6, not on 1.5
/// and 4.5).
fn cell_edges(v: &[f64]) -> Vec<f64> {
    let n = v.len();
    if n == 1 {
        return vec![v[0] - 0.5, v[0] + 0.5];
    }
    let mut e = vec![v[0] - 0.5 * (v[1] - v[0])];
    e.extend((0..n - 1).map(|i| 0.5 * (v[i] + v[i + 1])));
    e.push(v[n - 1] + 0.5 * (v[n - 1] - v[n - 2]));
    e
}

/// A title's font size: `base`, or smaller so that `title` fits a figure
/// `width` pixels wide (a rig's structure makes long titles; they were
/// cut at both sides).
pub(crate) fn title_size(title: &str, base: f64, width: u32) -> f64 {
    let fits = 0.94 * f64::from(width) / (0.52 * title.chars().count().max(1) as f64);
    base.min(fits).max(10.0)
}

/// How a quantity is written in figures: `c_l`, `c_m`, `c_n` for the load
/// coefficients (the font sets `cl` so tightly that it reads as `d`).
pub fn symbol(name: &str) -> String {
    match name {
        "cl" => "c_l".into(),
        "cm" => "c_m".into(),
        "cn" => "c_n".into(),
        other => other.into(),
    }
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
fn colour_map(t: f64) -> RGBColor {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_labels_have_no_negative_zero_nor_a_trailing_point() {
        assert_eq!(tick_label(-1e-17, 1.0), "0");
        assert_eq!(tick_label(-0.0, 1.0), "0");
        assert_eq!(tick_label(-0.0004, 0.5), "0");
        assert_eq!(tick_label(300.0, 300.0), "300");
        assert_eq!(tick_label(10.0, 10.0), "10");
        assert_eq!(tick_label(2.1, 0.4), "2.1");
        assert_eq!(tick_label(2.15, 0.4), "2.15");
        assert_eq!(tick_label(-0.5, 2.6), "-0.5");
        assert_eq!(tick_label(1.5e-5, 4e-5), "1.50e-5");
    }

    #[test]
    fn the_legend_goes_to_the_emptiest_corner() {
        use SeriesLabelPosition::{LowerRight, UpperLeft};
        // Points fill the upper left and the upper right; the lower right is
        // empty.
        let mut pts: Vec<(f64, f64)> = (0..50).map(|k| (k as f64 / 100.0, 0.95)).collect();
        pts.extend((0..50).map(|k| (0.5 + k as f64 / 100.0, 0.9)));
        pts.push((0.1, 0.1));
        let (corner, under, best) = best_corner(&pts, (0.3, 0.2), UpperLeft);
        assert!(matches!(corner, LowerRight), "{corner:?}");
        assert_eq!((under, best), (0, 0));
        // Among equals the preferred corner.
        let (corner, ..) = best_corner(&[], (0.3, 0.2), UpperLeft);
        assert!(matches!(corner, UpperLeft));
    }

    #[test]
    fn to_scale_widens_the_shorter_range() {
        let (x, y) = to_scale((0.0, 8.0), (-1.0, 1.0), (800.0, 400.0));
        assert_eq!(x, (0.0, 8.0));
        assert!(((y.1 - y.0) - 4.0).abs() < 1e-12 && (y.0 + y.1).abs() < 1e-12);
        // The abscissa widened downstream only: it still starts at the
        // plate (it was widened about its centre, leaving -3.5..0 empty).
        let (x, _) = to_scale((0.0, 1.0), (0.0, 4.0), (800.0, 400.0));
        assert_eq!(x.0, 0.0);
        assert!(((x.1 - x.0) - 8.0).abs() < 1e-12);
    }

    /// Heat-map cells are centred on the grid values, two values too.
    #[test]
    fn heat_map_cells_are_centred_on_the_values() {
        assert_eq!(cell_edges(&[0.0, 6.0]), vec![-3.0, 3.0, 9.0]);
        let e = cell_edges(&[0.1, 0.2, 0.4]);
        assert!((e[0] - 0.05).abs() < 1e-12 && (e[3] - 0.5).abs() < 1e-12);
        for (k, v) in [0.1, 0.2, 0.4].iter().enumerate() {
            assert!(e[k] < *v && *v < e[k + 1]);
        }
        assert_eq!(cell_edges(&[2.0]), vec![1.5, 2.5]);
    }

    /// Where every corner of the frame holds data, the ordinate is raised
    /// so that the legend box sits above it; where a corner is empty, the
    /// range is kept.
    #[test]
    fn a_legend_gets_room_where_every_corner_holds_data() {
        let grid: Vec<(f64, f64)> = (0..=20)
            .flat_map(|i| (0..=20).map(move |j| (f64::from(i) / 20.0, f64::from(j) / 20.0)))
            .collect();
        let labels = ["one", "two", "three"];
        let ys = room_for_legend(&grid, (0.0, 1.0), (0.0, 1.0), &labels, (800, 300));
        assert!(ys.1 > 1.2, "{ys:?}");
        // Points (fractions of the raised frame) now leave the top corner free.
        let size = legend_size(&labels, (800, 300));
        let fr: Vec<(f64, f64)> = grid
            .iter()
            .map(|p| (p.0, (p.1 - ys.0) / (ys.1 - ys.0)))
            .collect();
        assert_eq!(best_corner(&fr, size, SeriesLabelPosition::UpperLeft).1, 0);
        let corner_free: Vec<(f64, f64)> = grid
            .iter()
            .copied()
            .filter(|p| p.0 > 0.5 || p.1 < 0.5)
            .collect();
        assert_eq!(
            room_for_legend(&corner_free, (0.0, 1.0), (0.0, 1.0), &labels, (800, 300)),
            (0.0, 1.0)
        );
    }
}
