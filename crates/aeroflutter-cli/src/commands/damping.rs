//! `aeroflutter damping`: coupled damping and frequency of the free
//! response against the reduced velocity (the paper's Fig. 7).

use super::{CommandError, CommonArgs, progress_counter};
use crate::config;
use crate::output::{self, Column};
use crate::plot::{self, Panel, Series};
use aeroflutter::analysis::flutter::{DampingPoint, damping_at};
use aeroflutter::theory::flutter::vg_flutter;
use anyhow::Context;
use rayon::prelude::*;
use serde_json::json;

/// Arguments of `damping`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub common: CommonArgs,
    /// Reduced velocities, `start:stop:step` or a list, e.g. `1.9:2.3:0.02`.
    #[arg(long, default_value = "1.9:2.3:0.02")]
    pub speeds: String,
    /// Preset angles in degrees, e.g. `0,2,4` (default: the case's).
    #[arg(long = "preset-angles")]
    pub preset_angles: Option<String>,
}

/// Runs every (preset angle, speed) case in parallel and writes
/// `damping.json`, `damping.csv`, `damping.png`.
pub fn run(args: &Args) -> Result<(), CommandError> {
    let reused_at_start = crate::cache::reused();
    let resolved = config::load(args.common.case.as_deref(), &args.common.set)?;
    let options = config::flutter_options(&resolved.file)?;
    let speeds = super::lists::parse_speeds(&args.speeds)?;
    let angles = match &args.preset_angles {
        Some(t) => {
            super::lists::parse_list("--preset-angles", t).map_err(config::InputError::from)?
        }
        None => vec![resolved.file.flow.preset_angle_deg],
    };
    super::lists::check_angles(&resolved.case, &angles, "--preset-angles")?;
    super::accuracy::warn_for_case(&resolved.file, &resolved.case, &angles, "damping");
    let out = &args.common.out;
    super::create_out(out)?;
    let guess = vg_flutter(&resolved.case.section)
        .map(|f| f.frequency)
        .unwrap_or(0.8);
    let jobs: Vec<(f64, f64)> = angles
        .iter()
        .flat_map(|&a| speeds.iter().map(move |&v| (a, v)))
        .collect();
    let bar = progress_counter(jobs.len() as u64, args.common.quiet, "damping", "runs");
    let started = std::time::Instant::now();
    let results: Vec<(f64, Result<DampingPoint, String>)> = jobs
        .par_iter()
        .map(|&(a, v)| {
            let key = crate::cache::key(&(&resolved.file, a, v, "damping"));
            let r = match crate::cache::load::<DampingPoint>(out, "damping", &key) {
                Some(p) => Ok(p),
                None => {
                    let mut c = resolved.case.clone();
                    c.preset_angle = a.to_radians();
                    let r = damping_at(&c, v, guess, &options).map_err(|e| e.to_string());
                    if let Ok(p) = &r {
                        crate::cache::store(out, "damping", &key, p);
                    }
                    r
                }
            };
            bar.inc(1);
            (a, r)
        })
        .collect();
    bar.finish_and_clear();
    let wall = started.elapsed().as_secs_f64();
    let mut rows = Vec::new();
    let mut failures = Vec::new();
    for (a, r) in &results {
        match r {
            Ok(p) => rows.push((*a, *p)),
            Err(e) => failures.push(format!("preset {a} deg: {e}")),
        }
    }
    let json_rows: Vec<_> = rows
        .iter()
        .map(|(a, p)| {
            json!({
                "preset_angle_deg": a, "reduced_velocity": p.reduced_velocity, "damping": p.damping,
                "frequency": p.frequency, "log_decrement_damping": p.log_decrement_damping,
                "residual": p.residual, "cycles": p.cycles, "steps": p.steps, "hold_steps": p.hold_steps,
            })
        })
        .collect();
    let doc = json!({
        "results": json_rows,
        "failures": failures,
        "elements": resolved.case.aero.elements,
        "wall_time_s": wall,
        "inputs": resolved.file,
        "units": {"damping": "damping ratio zeta of the dominant mode (< 0: growing)", "frequency": "w / w_alpha (undamped natural frequency of the mode)"},
    });
    output::write_atomic(
        &out.join("damping.json"),
        serde_json::to_string_pretty(&doc)
            .context("json")?
            .as_bytes(),
    )?;
    let col = |f: &dyn Fn(&(f64, DampingPoint)) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
    let (ca, cv, cz, cw, cl, cr, cc) = (
        col(&|r| r.0),
        col(&|r| r.1.reduced_velocity),
        col(&|r| r.1.damping),
        col(&|r| r.1.frequency),
        col(&|r| r.1.log_decrement_damping.unwrap_or(f64::NAN)),
        col(&|r| r.1.residual),
        col(&|r| r.1.cycles),
    );
    let csv = output::csv(&[
        ("preset_angle_deg", Column::Float(&ca)),
        ("reduced_velocity", Column::Float(&cv)),
        ("damping", Column::Float(&cz)),
        ("frequency", Column::Float(&cw)),
        ("log_decrement_damping", Column::Float(&cl)),
        ("residual", Column::Float(&cr)),
        ("cycles", Column::Float(&cc)),
        (
            "steps",
            Column::Int(rows.iter().map(|r| r.1.steps as i64).collect()),
        ),
    ]);
    output::write_atomic(&out.join("damping.csv"), &csv)?;
    let series = |f: &dyn Fn(&DampingPoint) -> f64| -> Vec<Series> {
        angles
            .iter()
            .map(|&a| Series {
                label: format!("preset angle {a} deg"),
                points: rows
                    .iter()
                    .filter(|r| r.0 == a)
                    .map(|r| (r.1.reduced_velocity, f(&r.1)))
                    .collect(),
                dashed: false,
            })
            .collect()
    };
    let mut zeta = series(&|p| p.damping);
    let (v0, v1) = (speeds[0], speeds[speeds.len() - 1]);
    zeta.push(Series {
        label: "zero damping".into(),
        points: vec![(v0, 0.0), (v1, 0.0)],
        dashed: true,
    });
    plot::curves(
        &out.join("damping.png"),
        &format!(
            "Coupled damping and frequency, UVLM, {} elements",
            resolved.case.aero.elements
        ),
        &[
            Panel {
                x_label: "reduced velocity V = U / (b w_alpha)".into(),
                y_label: "damping ratio zeta".into(),
                series: zeta,
                legend_right: true,
            },
            Panel {
                x_label: "reduced velocity V = U / (b w_alpha)".into(),
                y_label: "frequency w / w_alpha".into(),
                series: series(&|p| p.frequency),
                legend_right: true,
            },
        ],
    )?;
    if !args.common.quiet {
        println!("damping: {} runs in {wall:.1} s", rows.len());
        for (a, p) in &rows {
            println!(
                "  preset {a:>5} deg  V = {:.4}  zeta = {:+.5}  w/w_alpha = {:.4}",
                p.reduced_velocity, p.damping, p.frequency
            );
        }
        if let Some(note) = super::reused_note(reused_at_start, out) {
            println!("{note}");
        }
        println!("  outputs in {}", out.display());
    }
    if !failures.is_empty() {
        return Err(CommandError::Runtime(anyhow::anyhow!(
            "{} damping run{} failed: {}",
            failures.len(),
            if failures.len() == 1 { "" } else { "s" },
            failures.join("; ")
        )));
    }
    Ok(())
}
