//! The figures' common floor: the bundled font, atomic rendering, axis
//! ranges and tick labels, the chart frame, legends and their placement.

use anyhow::{Result, anyhow};
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

static FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");
static REGISTER: Once = Once::new();

pub(crate) fn register_font() {
    REGISTER.call_once(|| {
        // The font is bundled and valid; a failure would only lose labels.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// Draws with `draw` into a PNG at `path`, atomically.
pub(crate) fn render(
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

pub(crate) fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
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

pub(crate) static ENABLED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(true);

/// Turns every figure of this process on or off (a study's points skip
/// their figures unless `study.figures = true`).
pub fn set_enabled(on: bool) {
    ENABLED.store(on, std::sync::atomic::Ordering::Relaxed);
}

pub(crate) fn enabled() -> bool {
    ENABLED.load(std::sync::atomic::Ordering::Relaxed)
}

pub(crate) const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

/// A chart with the common frame: axes over `xs` x `ys`, grid, labels.
pub(crate) type Chart<'a, 'b> = ChartContext<
    'a,
    BitMapBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

pub(crate) fn framed_chart<'a, 'b>(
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
pub(crate) fn legend<'a, 'b: 'a>(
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
pub(crate) fn key_segments(dotted: bool) -> [(i32, i32); 4] {
    if dotted {
        [(-10, -8), (-4, -2), (2, 4), (8, 10)]
    } else {
        [(-10, -5), (-2, 3), (6, 10), (10, 10)]
    }
}
/// Points along the polyline `pts`: its vertices and, on long segments,
/// points between (so that a legend box is not placed across a line).
pub(crate) fn sampled(pts: &[(f64, f64)], xs: (f64, f64), ys: (f64, f64)) -> Vec<(f64, f64)> {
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
pub(crate) mod figure_log {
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

/// The legend box's size as fractions of a plotting area of `w` by `h`
/// pixels, for entries `labels`.
pub(crate) fn legend_size(labels: &[&str], (w, h): (u32, u32)) -> (f64, f64) {
    let longest = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0);
    (
        (50.0 + 7.8 * longest as f64) / f64::from(w.max(1)),
        (10.0 + 20.0 * labels.len() as f64) / f64::from(h.max(1)),
    )
}

/// The ordinate range `ys` raised at the top by a legend box's height
/// (entries `labels`, on a plotting area of `plotting` pixels) where every
/// corner's box would cover some of `points`.
pub(crate) fn room_for_legend(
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
