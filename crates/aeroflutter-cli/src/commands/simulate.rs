//! `aeroflutter simulate`: one time-domain run of a case.

use super::{CommandError, CommonArgs, progress};
use crate::config;
use crate::output::{self, Column, NpyData};
use crate::plot;
use aeroflutter::history::mean_amplitude;
use aeroflutter::simulation::Checkpoint;
use aeroflutter::{History, Simulation, SimulationError};
use anyhow::Context;
use serde_json::json;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// Arguments of `simulate`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub common: CommonArgs,
    /// Write the full state to `DIR/checkpoint.json` every K steps (and on
    /// an interruption), atomically.
    #[arg(long = "checkpoint-every", value_name = "K")]
    pub checkpoint_every: Option<usize>,
    /// Continue the run checkpointed in DIR (its `case.resolved.toml` and
    /// `checkpoint.json`); the outputs go to DIR. The result is bit for bit
    /// that of an uninterrupted run.
    #[arg(long, value_name = "DIR", conflicts_with_all = ["case", "set"])]
    pub resume: Option<std::path::PathBuf>,
    /// Stop after this step, as if interrupted, leaving a checkpoint to
    /// resume from (to split a long run into chunks); exit code 0.
    #[arg(long = "stop-after", value_name = "STEP")]
    pub stop_after: Option<usize>,
}

/// A snapshot of the wake.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
struct Snapshot {
    step: usize,
    time: f64,
    x: Vec<f64>,
    y: Vec<f64>,
    gamma: Vec<f64>,
}

/// The checkpoint file: the simulation's state, the history and the wake
/// snapshots so far.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
struct CheckpointFile {
    version: u32,
    checkpoint: Checkpoint,
    history: History,
    snapshots: Vec<Snapshot>,
}

const CHECKPOINT: &str = "checkpoint.json";

static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// SIGINT, SIGTERM (and SIGHUP) set a flag that the time loop reads.
fn install_interrupt_handler() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // If a handler cannot be installed, Ctrl-C simply kills the run;
        // the outputs written so far are still whole (atomic writes).
        let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::SeqCst));
    });
}

/// Estimated peak memory of a run, in MB: the wake (positions,
/// circulations and velocity buffers, 40 B a vortex, and the multipole
/// tree with its expansions and work arrays, about 120 B a vortex at the
/// default order), the history (12 columns) and the wake snapshots.
fn memory_estimate_mb(case: &aeroflutter::Case, wake_every: usize) -> f64 {
    let steps = case.steps as f64;
    let per_step = if case.aero.wake_length > 0.0 {
        (case.aero.wake_length * case.aero.elements as f64 / case.aero.time_step).min(steps)
    } else {
        steps
    };
    let wake = per_step * (40.0 + 120.0);
    let history = steps * 12.0 * 8.0 * 2.0;
    let snapshots = if wake_every > 0 {
        (steps / wake_every as f64) * 0.5 * per_step * 24.0 * 2.0
    } else {
        0.0
    };
    (wake + history + snapshots) / 1e6
}

/// Runs the case and writes its outputs.
pub fn run(args: &Args) -> Result<(), CommandError> {
    let common = &args.common;
    let (resolved, out) = match &args.resume {
        Some(dir) => (
            config::load(Some(&dir.join("case.resolved.toml")), &[])?,
            dir.clone(),
        ),
        None => (
            config::load(common.case.as_deref(), &common.set)?,
            common.out.clone(),
        ),
    };
    let case = resolved.case.clone();
    let wake_every = resolved.file.output.wake_every as usize;
    let estimate = memory_estimate_mb(&case, wake_every);
    if estimate > resolved.file.run.memory_budget_mb {
        return Err(config::InputError::from(format!(
            "run.memory_budget_mb = {}: this run needs about {estimate:.0} MB (run.steps = {}, output.wake_every = {wake_every}); \
             raise the budget, shorten the run, set aero.wake_length or snapshot less often",
            resolved.file.run.memory_budget_mb, case.steps
        ))
        .into());
    }
    if args.checkpoint_every == Some(0) {
        return Err(config::InputError::from(
            "--checkpoint-every 0: must be a positive number of steps".to_string(),
        )
        .into());
    }
    let invalid = |e: aeroflutter::InvalidParameters| {
        config::InputError(e.0.iter().map(|p| p.to_string()).collect())
    };
    let (mut sim, mut history, mut snapshots) = match &args.resume {
        Some(dir) => {
            let path = dir.join(CHECKPOINT);
            let text = std::fs::read_to_string(&path).map_err(|e| {
                config::InputError::from(format!("--resume: cannot read {}: {e}", path.display()))
            })?;
            let file: CheckpointFile = serde_json::from_str(&text).map_err(|e| {
                config::InputError::from(format!(
                    "--resume: {} is not a checkpoint: {e}",
                    path.display()
                ))
            })?;
            let sim = Simulation::resume(case.clone(), &file.checkpoint).map_err(invalid)?;
            (sim, file.history, file.snapshots)
        }
        None => {
            let sim = Simulation::new(case.clone()).map_err(invalid)?;
            let mut h = History::default();
            h.push(sim.current());
            (sim, h, Vec::new())
        }
    };
    for w in sim.warnings() {
        eprintln!("warning: {w}");
    }
    super::create_out(&out)?;
    let out = &out;
    let resolved_text = toml::to_string(&resolved.file).context("case.resolved.toml")?;
    output::write_atomic(&out.join("case.resolved.toml"), resolved_text.as_bytes())?;
    install_interrupt_handler();

    let first = sim.current().step;
    let bar = progress(case.steps as u64, common.quiet, "simulate");
    bar.set_position(first as u64);
    let started = Instant::now();
    let mut failure: Option<SimulationError> = None;
    let mut stop: Option<&str> = None;
    let save =
        |sim: &Simulation, history: &History, snapshots: &Vec<Snapshot>| -> anyhow::Result<()> {
            let file = CheckpointFile {
                version: 1,
                checkpoint: sim.checkpoint(),
                history: history.clone(),
                snapshots: snapshots.clone(),
            };
            output::write_atomic(
                &out.join(CHECKPOINT),
                serde_json::to_string(&file)?.as_bytes(),
            )
        };
    while sim.current().step < case.steps {
        if INTERRUPTED.load(Ordering::SeqCst) {
            stop = Some("interrupted");
            break;
        }
        if args.stop_after.is_some_and(|s| sim.current().step >= s) {
            stop = Some("stopped");
            break;
        }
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
                if args.checkpoint_every.is_some_and(|k| r.step % k == 0) {
                    save(&sim, &history, &snapshots)?;
                }
                bar.inc(1);
            }
            Err(e) => {
                failure = Some(e);
                break;
            }
        }
    }
    if stop.is_some() {
        save(&sim, &history, &snapshots)?;
    }
    bar.finish_and_clear();
    let wall = started.elapsed().as_secs_f64();
    let steps_done = history.len() - 1;

    write_history(out, &history, case.semichord())?;
    write_wake(out, &sim, &snapshots)?;
    let status = match (&failure, stop) {
        (Some(_), _) => "diverged",
        (None, Some(s)) => s,
        (None, None) => "completed",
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
    let verdict = response_verdict(&history, q);
    let summary = json!({
        "status": status,
        "complete": status == "completed",
        "message": failure.as_ref().map(|e| e.to_string()),
        "inputs": resolved.file,
        "steps_completed": steps_done,
        "final": {
            "step": last.step, "time": last.time, "h": last.h, "alpha": last.alpha,
            "h_dot": last.h_dot, "alpha_dot": last.alpha_dot,
            "cn": last.cn, "cm": last.cm, "cl": last.cl,
        },
        "statistics_window": {"from_step": history.step[q], "to_step": last.step},
        "mean": {"h": sh.mean, "h_over_b": sh.mean / case.semichord(), "alpha": sa.mean, "cl": sl.mean, "cm": sm.mean},
        "amplitude": {"h": sh.amplitude, "h_over_b": sh.amplitude / case.semichord(), "alpha": sa.amplitude, "cl": sl.amplitude, "cm": sm.amplitude},
        "response": verdict.as_ref().map(|v| json!({"trend": v.trend, "ratio": v.ratio, "initial_pitch_amplitude": v.initial})),
        "wall_time_s": wall,
        "steps_per_second": if wall > 0.0 { (steps_done - first) as f64 / wall } else { 0.0 },
        "max_corrector_iterations": history.iterations.iter().copied().max().unwrap_or(0),
        "unconverged_steps": sim.unconverged_steps(),
        "wake_vortices": sim.wake().len(),
        "units": {
            "length": "element length l = chord / elements (h, wake x and y); h_over_b in semichords",
            "time": "l / U (s = U t / b in semichords in history.csv)",
            "angles": "radians",
            "cl": "lift / (rho U^2 b) = cn cos(theta); no leading-edge suction",
            "cm": "moment about the elastic axis / (2 rho U^2 b^2), nose-up positive",
        },
    });
    let text = serde_json::to_string_pretty(&summary).context("summary.json")?;
    output::write_atomic(&out.join("summary.json"), text.as_bytes())?;
    draw(out, &case, &history, &sim)?;

    if let Some(e) = failure {
        return Err(CommandError::Runtime(anyhow::anyhow!(
            "{e}; the history up to step {steps_done} is in {}",
            out.display()
        )));
    }
    if stop == Some("interrupted") {
        return Err(CommandError::Interrupted(format!(
            "interrupted at step {steps_done} of {}: the outputs in {} are marked incomplete; \
             continue with `aeroflutter simulate --resume {}`",
            case.steps,
            out.display(),
            out.display()
        )));
    }
    if stop == Some("stopped") && !common.quiet {
        println!(
            "simulate: stopped after step {steps_done} of {} as asked; continue with `aeroflutter simulate --resume {}`",
            case.steps,
            out.display()
        );
    }
    if !common.quiet {
        let ran = steps_done - first;
        let resumed = if first > 0 {
            format!(
                " (resumed at step {first}: steps {} to {steps_done} ran now)",
                first + 1
            )
        } else {
            String::new()
        };
        println!(
            "simulate: {ran} steps in {wall:.1} s ({:.0} steps/s){resumed}, {} wake vortices",
            ran as f64 / wall.max(1e-9),
            sim.wake().len()
        );
        println!(
            "  last quarter: pitch mean {:.3e} rad, amplitude {:.3e} rad ({:.3} deg); plunge mean {:.3e} b, amplitude {:.3e} b",
            sa.mean,
            sa.amplitude,
            sa.amplitude.to_degrees(),
            sh.mean / case.semichord(),
            sh.amplitude / case.semichord()
        );
        if let Some(v) = &verdict {
            println!("  {}", v.sentence());
        }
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

/// Semichords travelled `s = U t / b` at each row (`b` in element lengths).
fn semichords(h: &History, b: f64) -> Vec<f64> {
    h.time.iter().map(|t| t / b).collect()
}

fn write_history(out: &std::path::Path, h: &History, b: f64) -> anyhow::Result<()> {
    let s = semichords(h, b);
    let h_over_b: Vec<f64> = h.h.iter().map(|x| x / b).collect();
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
        ("s", Column::Float(&s)),
        ("h_over_b", Column::Float(&h_over_b)),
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
        (
            "total_circulation",
            n.clone(),
            NpyData::F64(&h.total_circulation),
        ),
        ("s", n.clone(), NpyData::F64(&s)),
        ("h_over_b", n, NpyData::F64(&h_over_b)),
    ])?;
    output::write_atomic(&out.join("history.npz"), &npz)
}

fn write_wake(
    out: &std::path::Path,
    sim: &Simulation,
    snapshots: &[Snapshot],
) -> anyhow::Result<()> {
    let w = sim.wake();
    let chord = sim.case().aero.elements as f64;
    let per_chord = |v: &[f64]| v.iter().map(|x| x / chord).collect::<Vec<f64>>();
    let (xc, yc) = (per_chord(&w.x), per_chord(&w.y));
    let csv = output::csv(&[
        ("x", Column::Float(&w.x)),
        ("y", Column::Float(&w.y)),
        ("gamma", Column::Float(&w.gamma)),
        ("x_over_c", Column::Float(&xc)),
        ("y_over_c", Column::Float(&yc)),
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
        ("x_over_c", vec![rows, cols], NpyData::F64(&per_chord(&x))),
        ("y_over_c", vec![rows, cols], NpyData::F64(&per_chord(&y))),
    ])?;
    output::write_atomic(&out.join("wake.npz"), &npz)
}

fn draw(
    out: &std::path::Path,
    case: &aeroflutter::Case,
    h: &History,
    sim: &Simulation,
) -> anyhow::Result<()> {
    let deg = super::degrees(case.preset_angle);
    let title = format!(
        "V = {}, preset angle {} deg, {} elements, dtau = {}",
        case.reduced_velocity, deg, case.aero.elements, case.aero.time_step
    );
    let b = case.semichord();
    let h_over_b: Vec<f64> = h.h.iter().map(|x| x / b).collect();
    plot::time_series(
        &out.join("history.png"),
        &title,
        &semichords(h, b),
        "semichords travelled s = U t / b",
        &[
            ("plunge h / b", &h_over_b),
            ("pitch alpha [rad]", &h.alpha),
            ("lift coefficient c_l", &h.cl),
            ("moment coefficient c_m", &h.cm),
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

/// What the response did: the pitch amplitude of the last quarter of the
/// run against the third quarter.
struct Verdict {
    trend: &'static str,
    ratio: f64,
    initial: f64,
    last: f64,
}

impl Verdict {
    fn sentence(&self) -> String {
        let against = if self.initial > 0.0 {
            format!(
                "; {:.3} times the initial {:.3} deg",
                self.last / self.initial,
                self.initial.to_degrees()
            )
        } else {
            String::new()
        };
        match self.trend {
            "decaying" => format!(
                "the response decays: pitch amplitude x{:.3} from the third to the last quarter{against}",
                self.ratio
            ),
            "growing" => format!(
                "the response grows: pitch amplitude x{:.3} from the third to the last quarter{against}",
                self.ratio
            ),
            "at rest" => "the section is at rest (no pitch oscillation)".to_string(),
            _ => format!(
                "the response is steady: pitch amplitude x{:.3} from the third to the last quarter (a limit cycle or a held state){against}",
                self.ratio
            ),
        }
    }
}

/// The verdict from the pitch history, `q` the start of the last quarter.
fn response_verdict(h: &History, q: usize) -> Option<Verdict> {
    let n = h.len();
    if n < 16 || q < n / 2 {
        return None;
    }
    let third = n / 2..q;
    let amp = |r: std::ops::Range<usize>| mean_amplitude(&h.alpha[r]).amplitude;
    let (a3, a4) = (amp(third), amp(q..n));
    let initial = h.alpha[0].abs();
    let ratio = if a3 > 0.0 { a4 / a3 } else { f64::NAN };
    let trend = if a3 == 0.0 && a4 == 0.0 {
        "at rest"
    } else if ratio < 0.95 {
        "decaying"
    } else if ratio > 1.05 {
        "growing"
    } else {
        "steady"
    };
    Some(Verdict {
        trend,
        ratio,
        initial,
        last: a4,
    })
}
