//! `aeroflutter flutter`: the flutter speed against the preset angle (the
//! paper's Fig. 5), with an optional convergence study in the elements.

use super::{CommandError, CommonArgs, progress_counter};
use crate::config;
use crate::output::{self, Column};
use crate::plot::{self, Panel, Series};
use aeroflutter::analysis::flutter::{FlutterResult, flutter_search, richardson};
use aeroflutter::linear::ErrorBar;
use aeroflutter::theory::flutter::vg_flutter;
use anyhow::Context;
use rayon::prelude::*;
use serde_json::json;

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
    /// `time`: Brent's method on the damping identified from time-domain
    /// runs (the paper's method); `eigen`: the linearised UVLM's
    /// eigenvalues; `both`: both, with their difference.
    #[arg(long, default_value = "time", value_parser = ["time", "eigen", "both"])]
    pub method: String,
}

fn point_json(r: &FlutterResult) -> serde_json::Value {
    json!({
        "preset_angle_deg": super::degrees(r.preset_angle),
        "flutter_speed": r.flutter_speed,
        "flutter_frequency": r.flutter_frequency,
        "bracket": [r.bracket.0, r.bracket.1],
        "evaluations": r.points.len(),
        "points": r.points.iter().map(|p| json!({
            "reduced_velocity": p.reduced_velocity, "damping": p.damping, "frequency": p.frequency,
            "log_decrement_damping": p.log_decrement_damping, "residual": p.residual,
            "cycles": p.cycles, "steps": p.steps, "hold_steps": p.hold_steps,
        })).collect::<Vec<_>>(),
    })
}

/// Runs the searches (parallel across preset angles and levels) and writes
/// `flutter.json`, `flutter.csv` and `flutter.png`.
pub fn run(args: &Args) -> Result<(), CommandError> {
    let reused_at_start = crate::cache::reused();
    let resolved = config::load(args.common.case.as_deref(), &args.common.set)?;
    let options = config::flutter_options(&resolved.file)?;
    let angles = match &args.preset_angles {
        Some(t) => {
            super::lists::parse_list("--preset-angles", t).map_err(config::InputError::from)?
        }
        None => vec![resolved.file.flow.preset_angle_deg],
    };
    let levels: Vec<usize> = if args.convergence {
        (0..args.levels as usize).collect()
    } else {
        vec![0]
    };
    let base = resolved.case.clone();
    let mut jobs = Vec::new();
    for &a in &angles {
        for &l in &levels {
            let mut c = base.clone();
            c.preset_angle = a.to_radians();
            c.aero.elements = base.aero.elements << l;
            c.validate().map_err(|e| {
                config::InputError(
                    e.0.iter()
                        .map(|p| format!("--preset-angles/--convergence: {p}"))
                        .collect(),
                )
            })?;
            jobs.push((a, l, c));
        }
    }
    let (linear, error_tolerance) = config::linear_options(&resolved.file)?;
    let use_time = args.method != "eigen";
    let use_eigen = args.method != "time";
    let out = &args.common.out;
    super::create_out(out)?;
    // The eigen flutter point and its error bar at each angle: reported
    // with `eigen`, and the error bar and the search's starting bracket of
    // `time`.
    let eigen: Vec<(f64, Result<ErrorBar, String>)> = angles
        .par_iter()
        .map(|&a| {
            let mut c = base.clone();
            c.preset_angle = a.to_radians();
            (
                a,
                super::accuracy::error_bar(&c, &linear, error_tolerance, 3, None)
                    .map_err(|e| e.to_string()),
            )
        })
        .collect();
    let eigen_at = |a: f64| -> Option<&ErrorBar> {
        eigen
            .iter()
            .find(|(x, _)| *x == a)
            .and_then(|(_, r)| r.as_ref().ok())
    };
    if !use_time {
        jobs.clear();
    }
    let bar = progress_counter(
        (jobs.len() * 7) as u64,
        args.common.quiet,
        "flutter",
        "damping runs",
    );
    let started = std::time::Instant::now();
    let results: Vec<(f64, usize, Result<FlutterResult, String>)> = jobs
        .par_iter()
        .map(|(a, l, c)| {
            let key = crate::cache::key(&(&resolved.file, a, l, "flutter"));
            if let Some(r) = crate::cache::load::<FlutterResult>(out, "flutter", &key) {
                bar.inc(r.points.len() as u64);
                return (*a, *l, Ok(r));
            }
            let mut options = options;
            if let Some(e) = eigen_at(*a) {
                options.prediction = Some((e.flutter.flutter_speed, e.flutter.flutter_frequency));
            }
            let r = flutter_search(c, &options, &|p| {
                bar.inc(1);
                bar.set_message(format!(
                    "preset {a} deg, V = {:.4}: zeta = {:+.5}",
                    p.reduced_velocity, p.damping
                ));
            })
            .map_err(|e| e.to_string());
            if let Ok(r) = &r {
                crate::cache::store(out, "flutter", &key, r);
            }
            (*a, *l, r)
        })
        .collect();
    bar.finish_and_clear();
    let wall = started.elapsed().as_secs_f64();
    let classical = vg_flutter(&base.section);
    let mut failures = Vec::new();
    let mut base_results: Vec<&FlutterResult> = Vec::new();
    let mut convergence = Vec::new();
    for &a in &angles {
        let found: Vec<(usize, &FlutterResult)> = results
            .iter()
            .filter(|(ra, _, _)| *ra == a)
            .filter_map(|(_, l, r)| match r {
                Ok(r) => Some((*l, r)),
                Err(_) => None,
            })
            .collect();
        for (ra, l, r) in &results {
            if *ra == a
                && let Err(e) = r
            {
                failures.push(format!(
                    "preset {a} deg, {} elements: {e}",
                    base.aero.elements << l
                ));
            }
        }
        if let Some((_, r)) = found.iter().find(|(l, _)| *l == 0) {
            base_results.push(r);
        }
        if args.convergence && found.len() == levels.len() {
            let speeds: Vec<f64> = found.iter().map(|(_, r)| r.flutter_speed).collect();
            let (extrapolated, error, order) = richardson(&speeds).expect("two or three levels");
            convergence.push(json!({
                "preset_angle_deg": a,
                "elements": levels.iter().map(|l| base.aero.elements << l).collect::<Vec<_>>(),
                "flutter_speed": speeds,
                "extrapolated_flutter_speed": extrapolated,
                "error_estimate": error,
                "order": order,
            }));
        }
    }
    // One entry per angle and method.
    struct Row {
        angle: f64,
        method: &'static str,
        speed: f64,
        frequency: f64,
        bracket: (f64, f64),
        evaluations: usize,
        json: serde_json::Value,
        bar: Option<ErrorBar>,
    }
    let mut rows: Vec<Row> = Vec::new();
    let mut comparison = Vec::new();
    let mut warnings = Vec::new();
    for &a in &angles {
        let e = eigen_at(a).cloned();
        let time = base_results
            .iter()
            .find(|r| super::degrees(r.preset_angle) == a)
            .copied();
        if use_time && let Some(r) = time {
            let mut v = point_json(r);
            v["method"] = json!("time");
            if let Some(b) = &e {
                warnings.extend(super::accuracy::attach(
                    &mut v,
                    b,
                    r.flutter_speed,
                    error_tolerance,
                    &format!("flutter (time), preset angle {a} deg"),
                ));
            }
            rows.push(Row {
                angle: a,
                method: "time",
                speed: r.flutter_speed,
                frequency: r.flutter_frequency,
                bracket: r.bracket,
                evaluations: r.points.len(),
                json: v,
                bar: e.clone(),
            });
        }
        if use_eigen && let Some(b) = &e {
            let f = b.flutter;
            let mut v = json!({
                "preset_angle_deg": a,
                "method": "eigen",
                "flutter_speed": f.flutter_speed,
                "flutter_frequency": f.flutter_frequency,
                "bracket": [f.flutter_speed, f.flutter_speed],
                "evaluations": 0,
                "points": [],
                "mode": {"plunge_over_pitch": f.mode.plunge_over_pitch, "phase": f.mode.phase, "phase_deg": f.mode.phase_deg},
                "static_pitch": f.static_pitch,
                "equilibrium_angle_deg": a + f.static_pitch.to_degrees(),
            });
            warnings.extend(super::accuracy::attach(
                &mut v,
                b,
                f.flutter_speed,
                error_tolerance,
                &format!("flutter (eigen), preset angle {a} deg"),
            ));
            rows.push(Row {
                angle: a,
                method: "eigen",
                speed: f.flutter_speed,
                frequency: f.flutter_frequency,
                bracket: (f.flutter_speed, f.flutter_speed),
                evaluations: 0,
                json: v,
                bar: e.clone(),
            });
        }
        if use_time
            && use_eigen
            && let (Some(r), Some(b)) = (time, &e)
        {
            let ve = b.flutter.flutter_speed;
            comparison.push(json!({
                "preset_angle_deg": a,
                "time": r.flutter_speed,
                "eigen": ve,
                "difference": r.flutter_speed - ve,
                "relative_difference": (r.flutter_speed - ve) / ve,
            }));
        }
        if use_eigen && let Some((_, Err(msg))) = eigen.iter().find(|(x, _)| *x == a) {
            failures.push(format!("preset {a} deg, eigen: {msg}"));
        }
    }
    let doc = json!({
        "results": rows.iter().map(|r| r.json.clone()).collect::<Vec<_>>(),
        "comparison": comparison,
        "refined": results.iter().filter(|(_, l, _)| *l > 0).filter_map(|(_, l, r)| r.as_ref().ok().map(|r| {
            let mut v = point_json(r);
            v["elements"] = json!(base.aero.elements << l);
            v
        })).collect::<Vec<_>>(),
        "convergence": convergence,
        "theodorsen": classical.map(|c| json!({"flutter_speed": c.reduced_velocity, "reduced_frequency": c.reduced_frequency, "flutter_frequency": c.frequency})),
        "method": args.method,
        "elements": base.aero.elements,
        "time_step": base.aero.time_step,
        "tolerance": options.tolerance,
        "failures": failures,
        "wall_time_s": wall,
        "inputs": resolved.file,
        "units": {"flutter_speed": "U / (b w_alpha)", "flutter_frequency": "w / w_alpha", "damping": "damping ratio zeta", "estimated_error": "relative"},
    });
    output::write_atomic(
        &out.join("flutter.json"),
        serde_json::to_string_pretty(&doc)
            .context("json")?
            .as_bytes(),
    )?;
    let col = |f: &dyn Fn(&Row) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
    let field = |r: &Row, k: &str| -> f64 { r.json[k].as_f64().unwrap_or(f64::NAN) };
    let (ca, cv, cw, clo, chi) = (
        col(&|r| r.angle),
        col(&|r| r.speed),
        col(&|r| r.frequency),
        col(&|r| r.bracket.0),
        col(&|r| r.bracket.1),
    );
    let (cx, ce, co) = (
        col(&|r| field(r, "extrapolated_flutter_speed")),
        col(&|r| field(r, "estimated_error")),
        col(&|r| field(r, "observed_order")),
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
            Column::Int(rows.iter().map(|r| (r.method == "eigen") as i64).collect()),
        ),
        ("extrapolated_flutter_speed", Column::Float(&cx)),
        ("estimated_error", Column::Float(&ce)),
        ("observed_order", Column::Float(&co)),
        (
            "converged",
            Column::Int(
                rows.iter()
                    .map(|r| r.json["converged"].as_bool().unwrap_or(false) as i64)
                    .collect(),
            ),
        ),
    ]);
    output::write_atomic(&out.join("flutter.csv"), &csv)?;
    let mut series = Vec::new();
    for method in ["time", "eigen"] {
        let pts: Vec<(f64, f64)> = rows
            .iter()
            .filter(|r| r.method == method)
            .map(|r| (r.angle, r.speed))
            .collect();
        if !pts.is_empty() {
            series.push(Series {
                label: format!("UVLM ({method}), {} elements", base.aero.elements),
                points: pts,
                dashed: false,
            });
        }
    }
    let mut seen = Vec::new();
    let extrapolated: Vec<(f64, f64)> = rows
        .iter()
        .filter_map(|r| {
            let b = r.bar.as_ref()?;
            if seen.contains(&r.angle.to_bits()) {
                return None;
            }
            seen.push(r.angle.to_bits());
            Some((r.angle, b.extrapolated_flutter_speed))
        })
        .collect();
    if !extrapolated.is_empty() {
        series.push(Series {
            label: "extrapolated in the elements (eigen, second-order scheme, N to 4N)".into(),
            points: extrapolated,
            dashed: false,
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
            dashed: true,
        });
    }
    plot::curves(
        &out.join("flutter.png"),
        "Flutter speed against preset angle of attack",
        &[Panel {
            x_label: "preset angle alpha0 [deg]".into(),
            y_label: "flutter speed V_F = U / (b w_alpha)".into(),
            series,
            legend_right: false,
        }],
    )?;
    for w in &warnings {
        eprintln!("{w}");
    }
    if !args.common.quiet {
        let searches = results.len();
        println!(
            "flutter ({}): {} in {wall:.1} s",
            args.method,
            if use_time {
                format!("{searches} search{}", if searches == 1 { "" } else { "es" })
            } else {
                format!(
                    "{} eigen solution{}",
                    angles.len(),
                    if angles.len() == 1 { "" } else { "s" }
                )
            }
        );
        for r in &rows {
            let bar = match &r.bar {
                Some(b) => format!(
                    ", extrapolated {:.5} (estimated error {:.2} %)",
                    b.extrapolated_flutter_speed,
                    100.0 * field(r, "estimated_error")
                ),
                None => String::new(),
            };
            if r.method == "time" {
                println!(
                    "  preset {:>6.2} deg, time:  V_F = {:.5} (bracket {:.5}-{:.5}), w/w_alpha = {:.4}, {} runs{bar}",
                    r.angle, r.speed, r.bracket.0, r.bracket.1, r.frequency, r.evaluations
                );
            } else {
                println!(
                    "  preset {:>6.2} deg, eigen: V_F = {:.5}, w/w_alpha = {:.4}{bar}",
                    r.angle, r.speed, r.frequency
                );
            }
        }
        for c in &comparison {
            println!(
                "  preset {} deg: time - eigen = {:+.2e} ({:+.4} %)",
                c["preset_angle_deg"],
                c["difference"].as_f64().unwrap_or(f64::NAN),
                100.0 * c["relative_difference"].as_f64().unwrap_or(f64::NAN)
            );
        }
        for c in &convergence {
            let list = |v: &serde_json::Value, digits: usize| {
                v.as_array()
                    .map(|a| {
                        a.iter()
                            .map(|x| match x.as_f64() {
                                Some(f) if digits > 0 => format!("{f:.digits$}"),
                                _ => x.to_string(),
                            })
                            .collect::<Vec<_>>()
                            .join(", ")
                    })
                    .unwrap_or_default()
            };
            println!(
                "  convergence at {} deg: elements {} -> V_F {} -> extrapolated {:.5} +- {:.1e} (order {:.2})",
                c["preset_angle_deg"],
                list(&c["elements"], 0),
                list(&c["flutter_speed"], 5),
                c["extrapolated_flutter_speed"].as_f64().unwrap_or(f64::NAN),
                c["error_estimate"].as_f64().unwrap_or(f64::NAN),
                c["order"].as_f64().unwrap_or(f64::NAN)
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
    if !failures.is_empty() {
        return Err(CommandError::Runtime(anyhow::anyhow!(
            "{} of the flutter analyses failed: {}",
            failures.len(),
            failures.join("; ")
        )));
    }
    Ok(())
}
