//! `aeroflutter simulate`: one time-domain run of a case.

use super::{CommandError, CommonArgs, progress};
use crate::config;
use crate::output::{self, Column, NpyData};
use crate::plot;
use aeroflutter::history::mean_amplitude;
use aeroflutter::{History, Simulation, SimulationError};
use anyhow::Context;
use serde_json::json;
use std::time::Instant;

/// Arguments of `simulate`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub common: CommonArgs,
}

/// A snapshot of the wake.
struct Snapshot {
    step: usize,
    time: f64,
    x: Vec<f64>,
    y: Vec<f64>,
    gamma: Vec<f64>,
}

/// Runs the case and writes its outputs.
pub fn run(args: &Args) -> Result<(), CommandError> {
    let common = &args.common;
    let resolved = config::load(common.case.as_deref(), &common.set)?;
    let case = resolved.case.clone();
    let wake_every = resolved.file.output.wake_every as usize;
    let mut sim = Simulation::new(case.clone())
        .map_err(|e| config::InputError(e.0.iter().map(|p| p.to_string()).collect()))?;
    let out = &common.out;
    std::fs::create_dir_all(out)
        .with_context(|| format!("cannot create the output directory {}", out.display()))?;

    let mut history = History::default();
    history.push(sim.current());
    let mut snapshots = Vec::new();
    let bar = progress(case.steps as u64, common.quiet, "simulate");
    let started = Instant::now();
    let mut failure: Option<SimulationError> = None;
    for _ in 0..case.steps {
        match sim.step() {
            Ok(r) => {
                history.push(&r);
                if wake_every > 0 && r.step % wake_every == 0 {
                    let w = sim.wake();
                    snapshots.push(Snapshot {
                        step: r.step,
                        time: r.time,
                        x: w.x.clone(),
                        y: w.y.clone(),
                        gamma: w.gamma.clone(),
                    });
                }
                bar.inc(1);
            }
            Err(e) => {
                failure = Some(e);
                break;
            }
        }
    }
    bar.finish_and_clear();
    let wall = started.elapsed().as_secs_f64();
    let steps_done = history.len() - 1;

    write_history(out, &history)?;
    write_wake(out, &sim, &snapshots)?;
    let status = if failure.is_some() {
        "diverged"
    } else {
        "completed"
    };
    let q = history.last_quarter_start();
    let stats = |x: &[f64]| mean_amplitude(&x[q..]);
    let (sh, sa, sl, sm) = (
        stats(&history.h),
        stats(&history.alpha),
        stats(&history.cl),
        stats(&history.cm),
    );
    let last = *sim.current();
    let summary = json!({
        "status": status,
        "message": failure.as_ref().map(|e| e.to_string()),
        "inputs": resolved.file,
        "steps_completed": steps_done,
        "final": {
            "step": last.step, "time": last.time, "h": last.h, "alpha": last.alpha,
            "h_dot": last.h_dot, "alpha_dot": last.alpha_dot,
            "cn": last.cn, "cm": last.cm, "cl": last.cl,
        },
        "statistics_window": {"from_step": history.step[q], "to_step": last.step},
        "mean": {"h": sh.mean, "alpha": sa.mean, "cl": sl.mean, "cm": sm.mean},
        "amplitude": {"h": sh.amplitude, "alpha": sa.amplitude, "cl": sl.amplitude, "cm": sm.amplitude},
        "wall_time_s": wall,
        "steps_per_second": if wall > 0.0 { steps_done as f64 / wall } else { 0.0 },
        "max_corrector_iterations": history.iterations.iter().copied().max().unwrap_or(0),
        "unconverged_steps": sim.unconverged_steps(),
        "wake_vortices": sim.wake().len(),
        "units": {
            "length": "element length l = chord / elements (h, wake x and y)",
            "time": "l / U",
            "angles": "radians",
            "cl": "lift / (rho U^2 b) = cn cos(theta); no leading-edge suction",
            "cm": "moment about the elastic axis / (2 rho U^2 b^2), nose-up positive",
        },
    });
    let text = serde_json::to_string_pretty(&summary).context("summary.json")?;
    output::write_atomic(&out.join("summary.json"), text.as_bytes())?;
    let resolved_text = toml::to_string(&resolved.file).context("case.resolved.toml")?;
    output::write_atomic(&out.join("case.resolved.toml"), resolved_text.as_bytes())?;
    draw(out, &case, &history, &sim)?;

    if let Some(e) = failure {
        return Err(CommandError::Runtime(anyhow::anyhow!(
            "{e}; the history up to step {steps_done} is in {}",
            out.display()
        )));
    }
    if !common.quiet {
        println!(
            "simulate: {steps_done} steps in {wall:.1} s ({:.0} steps/s), {} wake vortices",
            steps_done as f64 / wall.max(1e-9),
            sim.wake().len()
        );
        println!(
            "  last quarter: alpha mean {:.4e} rad, amplitude {:.4e} rad; h mean {:.4e}, amplitude {:.4e}",
            sa.mean, sa.amplitude, sh.mean, sh.amplitude
        );
        if sim.unconverged_steps() > 0 {
            println!(
                "  warning: the corrector did not converge in {} steps (see history.csv, column iterations)",
                sim.unconverged_steps()
            );
        }
        println!("  outputs in {}", out.display());
    }
    Ok(())
}

fn write_history(out: &std::path::Path, h: &History) -> anyhow::Result<()> {
    let step: Vec<i64> = h.step.iter().map(|&s| s as i64).collect();
    let iterations: Vec<i64> = h.iterations.iter().map(|&s| s as i64).collect();
    let converged: Vec<i64> = h.converged.iter().map(|&c| i64::from(c)).collect();
    let csv = output::csv(&[
        ("step", Column::Int(step.clone())),
        ("time", Column::Float(&h.time)),
        ("h", Column::Float(&h.h)),
        ("alpha", Column::Float(&h.alpha)),
        ("h_dot", Column::Float(&h.h_dot)),
        ("alpha_dot", Column::Float(&h.alpha_dot)),
        ("cn", Column::Float(&h.cn)),
        ("cm", Column::Float(&h.cm)),
        ("cl", Column::Float(&h.cl)),
        ("iterations", Column::Int(iterations.clone())),
        ("converged", Column::Int(converged.clone())),
        ("total_circulation", Column::Float(&h.total_circulation)),
    ]);
    output::write_atomic(&out.join("history.csv"), &csv)?;
    let n = vec![h.len()];
    let npz = output::npz(&[
        ("step", n.clone(), NpyData::I64(&step)),
        ("time", n.clone(), NpyData::F64(&h.time)),
        ("h", n.clone(), NpyData::F64(&h.h)),
        ("alpha", n.clone(), NpyData::F64(&h.alpha)),
        ("h_dot", n.clone(), NpyData::F64(&h.h_dot)),
        ("alpha_dot", n.clone(), NpyData::F64(&h.alpha_dot)),
        ("cn", n.clone(), NpyData::F64(&h.cn)),
        ("cm", n.clone(), NpyData::F64(&h.cm)),
        ("cl", n.clone(), NpyData::F64(&h.cl)),
        ("iterations", n.clone(), NpyData::I64(&iterations)),
        ("converged", n.clone(), NpyData::I64(&converged)),
        ("total_circulation", n, NpyData::F64(&h.total_circulation)),
    ])?;
    output::write_atomic(&out.join("history.npz"), &npz)
}

fn write_wake(
    out: &std::path::Path,
    sim: &Simulation,
    snapshots: &[Snapshot],
) -> anyhow::Result<()> {
    let w = sim.wake();
    let csv = output::csv(&[
        ("x", Column::Float(&w.x)),
        ("y", Column::Float(&w.y)),
        ("gamma", Column::Float(&w.gamma)),
    ]);
    output::write_atomic(&out.join("wake.csv"), &csv)?;
    if snapshots.is_empty() {
        return Ok(());
    }
    // Ragged snapshots as NaN-padded 2D arrays: row k holds count[k] vortices.
    let rows = snapshots.len();
    let cols = snapshots.iter().map(|s| s.x.len()).max().unwrap_or(0);
    let pad = |f: &dyn Fn(&Snapshot) -> &[f64]| {
        let mut a = vec![f64::NAN; rows * cols];
        for (k, s) in snapshots.iter().enumerate() {
            a[k * cols..k * cols + f(s).len()].copy_from_slice(f(s));
        }
        a
    };
    let (x, y, g) = (pad(&|s| &s.x), pad(&|s| &s.y), pad(&|s| &s.gamma));
    let step: Vec<i64> = snapshots.iter().map(|s| s.step as i64).collect();
    let time: Vec<f64> = snapshots.iter().map(|s| s.time).collect();
    let count: Vec<i64> = snapshots.iter().map(|s| s.x.len() as i64).collect();
    let npz = output::npz(&[
        ("step", vec![rows], NpyData::I64(&step)),
        ("time", vec![rows], NpyData::F64(&time)),
        ("count", vec![rows], NpyData::I64(&count)),
        ("x", vec![rows, cols], NpyData::F64(&x)),
        ("y", vec![rows, cols], NpyData::F64(&y)),
        ("gamma", vec![rows, cols], NpyData::F64(&g)),
    ])?;
    output::write_atomic(&out.join("wake.npz"), &npz)
}

fn draw(
    out: &std::path::Path,
    case: &aeroflutter::Case,
    h: &History,
    sim: &Simulation,
) -> anyhow::Result<()> {
    let deg = case.preset_angle.to_degrees();
    let title = format!(
        "V = {}, preset angle {} deg, {} elements, dtau = {}",
        case.reduced_velocity, deg, case.aero.elements, case.aero.time_step
    );
    plot::time_series(
        &out.join("history.png"),
        &title,
        &h.time,
        "time tau [l/U]",
        &[
            ("h [element lengths]", &h.h),
            ("alpha [rad]", &h.alpha),
            ("cl", &h.cl),
            ("cm", &h.cm),
        ],
    )?;
    let chord = case.aero.elements as f64;
    let w = sim.wake();
    let scale = |v: &[f64]| v.iter().map(|x| x / chord).collect::<Vec<_>>();
    let (x, y) = (scale(&w.x), scale(&w.y));
    let aero = sim.aerodynamics();
    let plate = aero.plate();
    let pose = aero.pose();
    let le = plate.position(pose, 0.0);
    let te = plate.trailing_edge(pose);
    let fig = plot::WakeFigure {
        x: &x,
        y: &y,
        gamma: &w.gamma,
        plate: [(le.0 / chord, le.1 / chord), (te.0 / chord, te.1 / chord)],
        title: format!(
            "wake at tau = {} ({} vortices); {title}",
            h.time.last().copied().unwrap_or(0.0),
            w.len()
        ),
    };
    plot::wake(&out.join("wake.png"), &fig, 8.0)
}
