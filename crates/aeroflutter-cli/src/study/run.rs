//! `study run`: computes points, each into a temporary directory renamed
//! into place (`points/<index>/`) when it is whole.

use crate::commands::{self, CommandError, CommonArgs};
use aeroflutter::study::{self, Analysis, Plan, PointState};
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// Arguments of `study run`.
#[derive(Debug, Clone, clap::Args)]
pub struct RunArgs {
    /// The study directory.
    pub dir: PathBuf,
    /// Run every point (in parallel on this machine's cores).
    #[arg(long, conflicts_with = "index")]
    pub all: bool,
    /// Run chunk I: points I*K to I*K+K-1 (what a Slurm array task calls).
    #[arg(long, value_name = "I")]
    pub index: Option<usize>,
    /// Points per chunk (with --index).
    #[arg(long, value_name = "K", default_value_t = 1)]
    pub chunk: usize,
    /// Points run at once (default: the machine's cores).
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    /// No progress bar and no summary.
    #[arg(long)]
    pub quiet: bool,
}

/// What the analysis of a point needs beyond its case: the study's options
/// as the subcommand's arguments.
fn options(plan: &Plan) -> &toml::Table {
    &plan.spec.options
}

fn number(v: &toml::Value) -> Option<f64> {
    v.as_float().or(v.as_integer().map(|i| i as f64))
}

fn list(v: Option<&toml::Value>) -> Option<String> {
    v.and_then(|v| v.as_array()).map(|a| {
        a.iter()
            .filter_map(number)
            .map(|x| x.to_string())
            .collect::<Vec<_>>()
            .join(",")
    })
}

/// Runs the point's analysis with the command line's own code, writing its
/// usual files into `out`; returns its document.
fn analyse(plan: &Plan, case_file: &Path, out: &Path) -> Result<serde_json::Value, CommandError> {
    let common = CommonArgs {
        case: Some(case_file.to_path_buf()),
        set: Vec::new(),
        out: out.to_path_buf(),
        quiet: true,
    };
    let o = options(plan);
    match plan.analysis() {
        Analysis::Theodorsen => commands::theodorsen::run(&commands::theodorsen::Args {
            common,
            json: false,
        }),
        Analysis::Stability => commands::stability::run(&commands::stability::Args {
            common,
            speeds: list(o.get("speeds")),
            preset_angles: None,
            levels: o
                .get("levels")
                .and_then(toml::Value::as_integer)
                .unwrap_or(3) as u8,
            terms: false,
        }),
        Analysis::Flutter => commands::flutter::run(&commands::flutter::Args {
            common,
            preset_angles: None,
            convergence: o.contains_key("convergence_levels"),
            levels: o
                .get("convergence_levels")
                .and_then(toml::Value::as_integer)
                .unwrap_or(2) as u8,
            method: o
                .get("method")
                .and_then(|v| v.as_str())
                .unwrap_or("time")
                .to_string(),
        }),
        Analysis::Damping => {
            let speeds = match list(o.get("speeds")) {
                Some(s) => s,
                None => {
                    let r = crate::config::load(Some(case_file), &[])?;
                    r.file.flow.reduced_velocity.to_string()
                }
            };
            commands::damping::run(&commands::damping::Args {
                common,
                speeds,
                preset_angles: None,
            })
        }
        Analysis::Lco => commands::lco::run(&commands::lco::Args {
            common,
            wake_length: o.get("wake_length").and_then(number),
            hold_semichords: o.get("hold_semichords").and_then(number).unwrap_or(40.0),
        }),
        Analysis::Simulate => commands::simulate::run(&commands::simulate::Args {
            common,
            checkpoint_every: None,
            resume: None,
            stop_after: None,
            check_resolution: false,
        }),
    }?;
    let path = out.join(plan.analysis().document());
    let text = std::fs::read_to_string(&path)
        .map_err(|e| CommandError::Runtime(anyhow::anyhow!("{}: {e}", path.display())))?;
    serde_json::from_str(&text)
        .map_err(|e| CommandError::Runtime(anyhow::anyhow!("{}: {e}", path.display())))
}

/// How a point went.
pub enum Ran {
    /// A finished point with the plan's hash was there already.
    Skipped,
    /// Computed now.
    Done,
    /// Failed (error.json written).
    Failed(String),
    /// Interrupted (SIGINT, SIGTERM, a cancelled Slurm task): nothing
    /// written, the point stays missing.
    Interrupted,
}

/// Computes point `index` unless it is done: into `points/.<index>.<pid>.tmp`,
/// renamed to `points/<index>` once `result.json` (or `error.json`) is in.
pub fn run_point(dir: &Path, plan: &Plan, index: usize) -> anyhow::Result<Ran> {
    match study::point_state(dir, plan, index) {
        PointState::Done(_) => return Ok(Ran::Skipped),
        PointState::Stale(h) => {
            anyhow::bail!(
                "point {index}: its stored result has hash {h}, the plan says {}: \
                 the directory holds results of a different plan; plan into a new directory",
                plan.points[index].hash
            )
        }
        PointState::Failed(..) | PointState::Missing => {}
    }
    let points = dir.join("points");
    std::fs::create_dir_all(&points)?;
    let tmp = points.join(format!(".{index}.{}.tmp", std::process::id()));
    if tmp.exists() {
        std::fs::remove_dir_all(&tmp)?;
    }
    std::fs::create_dir_all(&tmp)?;
    let resolved = plan.resolved(index).map_err(|e| anyhow::anyhow!("{e}"))?;
    let case_file = tmp.join("case.toml");
    std::fs::write(&case_file, toml::to_string(&resolved.file)?)?;
    let started = std::time::Instant::now();
    let overrides = plan.points[index]
        .overrides
        .iter()
        .map(|(k, v)| format!("{k} = {v}"))
        .collect::<Vec<_>>()
        .join(", ");
    let outcome =
        commands::with_warning_context(format!("study point {index} ({overrides})"), || {
            analyse(plan, &case_file, &tmp)
        });
    let wall = started.elapsed().as_secs_f64();
    let ran = match outcome {
        Ok(doc) => {
            study::write_result(&tmp, plan, index, &doc, wall)?;
            Ran::Done
        }
        Err(_) if aeroflutter::cancel::requested() => {
            std::fs::remove_dir_all(&tmp)?;
            return Ok(Ran::Interrupted);
        }
        Err(e) => {
            let (message, code) = match e {
                CommandError::Input(e) => (e.to_string().trim_end().to_string(), 2),
                CommandError::Runtime(e) => (format!("{e:#}"), 1),
                CommandError::Interrupted(m) => (m, 130),
            };
            study::write_error(&tmp, plan, index, &message, code)?;
            Ran::Failed(message)
        }
    };
    let final_dir = study::point_dir(dir, index);
    if final_dir.exists() {
        std::fs::remove_dir_all(&final_dir)?;
    }
    std::fs::rename(&tmp, &final_dir)?;
    Ok(ran)
}

/// Runs the points asked for; a failed point writes `error.json` and the
/// run goes on. Exit code 1 if any point failed.
pub fn run(a: &RunArgs) -> Result<(), CommandError> {
    let plan = study::read_plan(&a.dir)?;
    let n = plan.points.len();
    let indices: Vec<usize> = match (a.all, a.index) {
        (true, _) => (0..n).collect(),
        (false, Some(i)) => {
            if a.chunk == 0 {
                return Err(crate::config::InputError::from(
                    "--chunk 0: must be at least 1".to_string(),
                )
                .into());
            }
            let first = i.saturating_mul(a.chunk);
            if first >= n {
                return Err(crate::config::InputError::from(format!(
                    "--index {i} --chunk {}: the study has {n} points, chunks 0 to {}",
                    a.chunk,
                    n.div_ceil(a.chunk) - 1
                ))
                .into());
            }
            (first..(first + a.chunk).min(n)).collect()
        }
        (false, None) => {
            return Err(crate::config::InputError::from(
                "study run: give --all, or --index I [--chunk K]".to_string(),
            )
            .into());
        }
    };
    if a.jobs == Some(0) {
        return Err(
            crate::config::InputError::from("--jobs 0: must be at least 1".to_string()).into(),
        );
    }
    let figures = plan
        .spec
        .options
        .get("figures")
        .and_then(toml::Value::as_bool)
        .unwrap_or(false);
    crate::plot::set_enabled(figures);
    let bar = commands::progress_counter(indices.len() as u64, a.quiet, "study", "points");
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(a.jobs.unwrap_or(0))
        .build()
        .map_err(|e| CommandError::Runtime(e.into()))?;
    // SIGINT and SIGTERM (a cancelled array task) stop the point being
    // computed at its next time step and start no other.
    let _ = ctrlc::set_handler(aeroflutter::cancel::request);
    let started = std::time::Instant::now();
    let results: Vec<(usize, anyhow::Result<Ran>)> = pool.install(|| {
        indices
            .par_iter()
            .map(|&i| {
                if aeroflutter::cancel::requested() {
                    return (i, Ok(Ran::Interrupted));
                }
                let r = run_point(&a.dir, &plan, i);
                bar.inc(1);
                (i, r)
            })
            .collect()
    });
    bar.finish_and_clear();
    let (mut done, mut skipped, mut failed, mut stopped) = (0, 0, Vec::new(), 0);
    for (i, r) in results {
        match r {
            Ok(Ran::Done) => done += 1,
            Ok(Ran::Skipped) => skipped += 1,
            Ok(Ran::Interrupted) => stopped += 1,
            Ok(Ran::Failed(m)) => failed.push(format!("point {i}: {m}")),
            Err(e) => failed.push(format!("point {i}: {e:#}")),
        }
    }
    if !a.quiet {
        let warned = commands::warnings_printed();
        println!(
            "study run: {done} computed, {skipped} already done, {} failed, in {:.1} s{}",
            failed.len(),
            started.elapsed().as_secs_f64(),
            if warned > 0 {
                format!(
                    "; {}",
                    commands::count(warned, "warning above", "warnings above")
                )
            } else {
                String::new()
            }
        );
    }
    if stopped > 0 {
        return Err(CommandError::Interrupted(format!(
            "study run: interrupted; {stopped} point{} not run (missing: run again to finish)",
            if stopped == 1 { "" } else { "s" }
        )));
    }
    if failed.is_empty() {
        Ok(())
    } else {
        Err(CommandError::Runtime(anyhow::anyhow!(
            "{} point{} failed (see points/<index>/error.json): {}",
            failed.len(),
            if failed.len() == 1 { "" } else { "s" },
            failed.join("; ")
        )))
    }
}
