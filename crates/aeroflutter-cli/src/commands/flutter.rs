//! `aeroflutter flutter`: the flutter speed against the preset angle (the
//! paper's Fig. 5), with an optional convergence study in the elements.

use super::{CommandError, CommonArgs, progress_counter};
use crate::config;
use crate::output::{self, Column};
use crate::plot::{self, Panel, Series};
use aeroflutter::Case;
use aeroflutter::jobs::Hooks;
use aeroflutter::jobs::accuracy::ErrorBarFields;
use aeroflutter::jobs::flutter::{FlutterJob, FlutterReport, FlutterRequest, FlutterRow, Method};
use aeroflutter::theory::flutter::FlutterPoint;
use std::path::Path;

/// Arguments of `flutter`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub common: CommonArgs,
    /// Preset angles in degrees, e.g. `0,2,4` (default: the case's).
    #[arg(long = "preset-angles")]
    pub preset_angles: Option<String>,
    /// Repeat each search at 2x the elements (and 4x with `--levels 3`)
    /// and report a Richardson-extrapolated flutter speed.
    #[arg(long)]
    pub convergence: bool,
    /// Refinement levels of `--convergence`: 2 (N, 2N) or 3 (N, 2N, 4N).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
    pub levels: u8,
    /// `time`: the zero of the damping identified from time-domain runs
    /// (the paper's method), by a paired search (two runs at a time around
    /// the eigen prediction, then either side of the interpolated zero);
    /// `eigen`: the linearised UVLM's eigenvalues; `both`: both, with their
    /// difference.
    #[arg(long, default_value = "time", value_parser = ["time", "eigen", "both"])]
    pub method: String,
}

/// Runs the searches (parallel across preset angles and levels) and writes
/// `flutter.json`, `flutter.csv` and `flutter.png`.
pub fn run(args: &Args) -> Result<(), CommandError> {
    let reused_at_start = crate::cache::reused();
    let resolved = super::load_case(args.common.case.as_deref(), &args.common.set)?;
    let angles = match &args.preset_angles {
        Some(t) => {
            Some(super::lists::parse_list("--preset-angles", t).map_err(config::InputError::from)?)
        }
        None => None,
    };
    let request = FlutterRequest {
        preset_angles: angles,
        method: Method::parse(&args.method, "--method")?,
        convergence_levels: args.convergence.then_some(args.levels as usize),
    };
    let job = FlutterJob::new(&resolved, &request, "--preset-angles")?;
    let out = &args.common.out;
    super::create_out(out)?;
    let bar = progress_counter(
        job.expected_runs(),
        args.common.quiet,
        "flutter",
        job.progress_unit(),
    );
    let started = std::time::Instant::now();
    super::stop_on_interrupt();
    let report = job.run(Hooks {
        progress: &super::BarProgress(bar.clone()),
        store: Some(&crate::cache::FileStore(out)),
    });
    bar.finish_and_clear();
    if let Some(e) = super::interrupted(
        "flutter",
        &format!(
            "the finished searches are kept in {}; rerun the same command to reuse them",
            out.join("cases").display()
        ),
    ) {
        return Err(e);
    }
    let wall = started.elapsed().as_secs_f64();
    let base = &resolved.case;
    let (rows, classical, failures, warnings) = (
        &report.rows,
        report.classical,
        &report.failures,
        &report.warnings,
    );
    output::write_json(&out.join("flutter.json"), &report.document)?;
    write_csv(out, rows)?;
    draw(out, base, rows, classical)?;
    for w in warnings {
        super::warn(w);
    }
    if !args.common.quiet {
        print_summary(&args.method, &request, &report, wall, out, reused_at_start);
    }
    if !failures.is_empty() {
        return Err(CommandError::Runtime(anyhow::anyhow!(
            "{} of the flutter analyses failed: {}",
            failures.len(),
            aeroflutter::jobs::Failure::join(failures)
        )));
    }
    Ok(())
}

/// An error-bar field of a row (NaN without an error bar or an estimate).
fn error_field(r: &FlutterRow, f: &dyn Fn(&ErrorBarFields) -> Option<f64>) -> f64 {
    r.result.error_bar.as_ref().and_then(f).unwrap_or(f64::NAN)
}

/// `flutter.csv`: one row per preset angle and method.
fn write_csv(out: &Path, rows: &[FlutterRow]) -> anyhow::Result<()> {
    let col = |f: &dyn Fn(&FlutterRow) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
    let (ca, cv, cw, clo, chi) = (
        col(&|r| r.angle),
        col(&|r| r.speed),
        col(&|r| r.frequency),
        col(&|r| r.bracket.0),
        col(&|r| r.bracket.1),
    );
    let (cx, ce, co) = (
        col(&|r| error_field(r, &|b| b.extrapolated_flutter_speed)),
        col(&|r| error_field(r, &|b| b.estimated_error)),
        col(&|r| error_field(r, &|b| b.observed_order)),
    );
    let csv = output::csv(&[
        ("preset_angle_deg", Column::Float(&ca)),
        ("flutter_speed", Column::Float(&cv)),
        ("flutter_frequency", Column::Float(&cw)),
        ("bracket_low", Column::Float(&clo)),
        ("bracket_high", Column::Float(&chi)),
        (
            "evaluations",
            Column::Int(rows.iter().map(|r| r.evaluations as i64).collect()),
        ),
        (
            "method_eigen",
            Column::Int(
                rows.iter()
                    .map(|r| (r.method == Method::Eigen) as i64)
                    .collect(),
            ),
        ),
        ("extrapolated_flutter_speed", Column::Float(&cx)),
        ("estimated_error", Column::Float(&ce)),
        ("observed_order", Column::Float(&co)),
        (
            "converged",
            Column::Int(
                rows.iter()
                    .map(|r| r.result.error_bar.as_ref().is_some_and(|b| b.converged) as i64)
                    .collect(),
            ),
        ),
    ]);
    output::write_atomic(&out.join("flutter.csv"), &csv)?;
    Ok(())
}

/// `flutter.png`: the flutter speed against the preset angle, extrapolated
/// in the elements, beside Theodorsen's.
fn draw(
    out: &Path,
    base: &Case,
    rows: &[FlutterRow],
    classical: Option<FlutterPoint>,
) -> anyhow::Result<()> {
    let ca: Vec<f64> = rows.iter().map(|r| r.angle).collect();
    let mut series = Vec::new();
    for method in [Method::Time, Method::Eigen] {
        let pts: Vec<(f64, f64)> = rows
            .iter()
            .filter(|r| r.method == method)
            .map(|r| (r.angle, r.speed))
            .collect();
        if !pts.is_empty() {
            series.push(Series {
                label: format!(
                    "{} ({method}), {} elements",
                    base.aero_model_label(),
                    base.aero.elements
                ),
                points: pts,
                style: crate::plot::Style::Line,
            });
        }
    }
    // The extrapolation only where the tool has an estimate (the best
    // value: Richardson's, or the finest level where the levels agree),
    // and each flutter speed's estimated error as a bar.
    let mut seen = Vec::new();
    let extrapolated: Vec<(f64, f64)> = rows
        .iter()
        .filter_map(|r| {
            let best = r.result.error_bar.as_ref()?.extrapolated_flutter_speed?;
            if seen.contains(&r.angle.to_bits()) {
                return None;
            }
            seen.push(r.angle.to_bits());
            Some((r.angle, best))
        })
        .collect();
    if !extrapolated.is_empty() {
        series.push(Series {
            label: "extrapolated in the elements (eigen, second-order scheme, N to 4N)".into(),
            points: extrapolated,
            style: crate::plot::Style::Line,
        });
    }
    let bars = crate::plot::error_bars(rows.iter().map(|r| {
        let e = error_field(r, &|b| b.estimated_error);
        (r.angle, r.speed, e * r.speed)
    }));
    if !bars.is_empty() {
        series.push(Series {
            label: "estimated discretisation error".into(),
            points: bars,
            style: crate::plot::Style::ErrorBars,
        });
    }
    if let Some(c) = classical {
        let (lo, hi) = ca
            .iter()
            .fold((0.0f64, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
        let (lo, hi) = if hi > lo {
            (lo, hi)
        } else {
            (lo - 1.0, hi + 1.0)
        };
        series.push(Series {
            label: format!("Theodorsen (V-g), preset 0: {:.4}", c.reduced_velocity),
            points: vec![(lo, c.reduced_velocity), (hi, c.reduced_velocity)],
            style: crate::plot::Style::Dashed,
        });
    }
    plot::curves(
        &out.join("flutter.png"),
        &format!(
            "Flutter speed against preset angle of attack{}",
            super::structure_label(base)
        ),
        &[Panel {
            x_label: "preset angle alpha0 [deg]".into(),
            y_label: "flutter speed V_F = U / (b w_alpha)".into(),
            series,
            legend_right: false,
        }],
    )?;
    Ok(())
}

/// The summary on standard output.
fn print_summary(
    method_name: &str,
    request: &FlutterRequest,
    report: &FlutterReport,
    wall: f64,
    out: &Path,
    reused_at_start: usize,
) {
    let (rows, comparison, convergence, classical) = (
        &report.rows,
        &report.comparison,
        &report.convergence,
        report.classical,
    );
    let searches = report.searches;
    let use_time = request.method != Method::Eigen;
    let n_angles = rows
        .iter()
        .map(|r| r.angle.to_bits())
        .collect::<std::collections::BTreeSet<_>>()
        .len();
    println!(
        "flutter ({}): {} in {wall:.1} s",
        method_name,
        if use_time {
            format!("{searches} search{}", if searches == 1 { "" } else { "es" })
        } else {
            format!(
                "{} eigen solution{}",
                n_angles,
                if n_angles == 1 { "" } else { "s" }
            )
        }
    );
    // With freeplay: the section without the dead zone, and where its
    // cycles begin, on the result line itself.
    let freeplay = report.document.freeplay.as_ref();
    let time_label = if freeplay.is_some() {
        "V_F without the dead zone"
    } else {
        "V_F"
    };
    let caveat = freeplay.map_or(String::new(), |f| match f.describing_function_onset_speed {
        Some(v) => format!(
            "; WITH FREEPLAY +-{} deg this is the stiff section's: limit cycles exist from V = {v:.4} (describing function)",
            f.freeplay_deg
        ),
        None => format!(
            "; with freeplay +-{} deg this is the stiff section's (see the warning)",
            f.freeplay_deg
        ),
    });
    let rig = aeroflutter::config::rig_of(&report.document.inputs);
    for r in rows {
        let si = super::rig_flutter(r.result.clone().on_rig(rig.as_ref()).si.as_ref());
        let bar = match (&r.bar, &r.result.error_bar) {
            (Some(_), Some(e)) => aeroflutter::jobs::accuracy::summary(e),
            _ => String::new(),
        };
        if r.method == Method::Time {
            println!(
                "  preset {:>6.2} deg, time:  {time_label} = {:.5} (bracket {:.5}-{:.5}), w/w_alpha = {:.4}, {} runs{bar}{si}{caveat}",
                r.angle, r.speed, r.bracket.0, r.bracket.1, r.frequency, r.evaluations
            );
        } else {
            println!(
                "  preset {:>6.2} deg, eigen: {time_label} = {:.5}, w/w_alpha = {:.4}{bar}{si}{caveat}",
                r.angle, r.speed, r.frequency
            );
        }
    }
    for c in comparison {
        println!(
            "  preset {:?} deg: time - eigen = {:+.2e} ({:+.4} %)",
            c.preset_angle_deg,
            c.difference,
            100.0 * c.relative_difference
        );
    }
    for c in convergence {
        let join = |v: Vec<String>| v.join(", ");
        let order = match (c.estimate_reliable, c.observed_order) {
            (true, _) => format!("order {:.2}", c.order),
            (false, Some(p)) => format!(
                "observed order {p:.2}, outside 0.5 to 4: order {:.2} assumed, NOT A RELIABLE ESTIMATE",
                c.order
            ),
            (false, None) if c.flutter_speed.len() >= 3 => format!(
                "the increments change sign: order {:.2} assumed, NOT A RELIABLE ESTIMATE",
                c.order
            ),
            (false, None) => format!("two levels: order {:.2} assumed", c.order),
        };
        println!(
            "  convergence at {:?} deg: elements {} -> V_F {} -> extrapolated {:.5} +- {:.1e} ({order})",
            c.preset_angle_deg,
            join(c.elements.iter().map(ToString::to_string).collect()),
            join(c.flutter_speed.iter().map(|v| format!("{v:.5}")).collect()),
            c.extrapolated_flutter_speed,
            c.error_estimate,
        );
    }
    if let Some(c) = classical {
        println!(
            "  Theodorsen V-g (preset 0): V_F = {:.5}, w/w_alpha = {:.4}",
            c.reduced_velocity, c.frequency
        );
    }
    if let Some(note) = super::reused_note(reused_at_start, out) {
        println!("{note}");
    }
    println!("  outputs in {}", out.display());
}
