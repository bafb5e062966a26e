//! `aeroflutter simulate`: one time-domain run of a case.

use super::{CommandError, CommonArgs, progress};
use crate::config;
use crate::output::{self, Column, NpyData};
use crate::plot;
use aeroflutter::history::mean_amplitude;
use aeroflutter::jobs::simulate::{
    CheckpointFile, Column as HistoryColumn, Outcome, Run, Snapshot, Timing, Verdict,
    history_columns, summary,
};
use aeroflutter::{History, Simulation};
use anyhow::Context;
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
    /// Run the case again at twice and four times the elements (the same
    /// time in element lengths, so half and a quarter of the step) and
    /// report how its measures move, with their estimated error
    /// (`summary.json`'s `resolution_check`): for separated flow. Costs
    /// about twenty times the run.
    #[arg(long = "check-resolution")]
    pub check_resolution: bool,
}

const CHECKPOINT: &str = "checkpoint.json";

/// SIGINT, SIGTERM (and SIGHUP) ask the run to stop at its next step
/// ([`aeroflutter::cancel`]).
fn install_interrupt_handler() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // If a handler cannot be installed, Ctrl-C simply kills the run;
        // the outputs written so far are still whole (atomic writes).
        let _ = ctrlc::set_handler(aeroflutter::cancel::request);
    });
}

/// Runs the case and writes its outputs.
pub fn run(args: &Args) -> Result<(), CommandError> {
    let common = &args.common;
    let (resolved, out) = match &args.resume {
        Some(dir) => (
            super::load_case(Some(&dir.join("case.resolved.toml")), &[])?,
            dir.clone(),
        ),
        None => (
            super::load_case(common.case.as_deref(), &common.set)?,
            common.out.clone(),
        ),
    };
    let case = resolved.case.clone();
    if args.checkpoint_every == Some(0) {
        return Err(config::InputError::from(
            "--checkpoint-every 0: must be a positive number of steps".to_string(),
        )
        .into());
    }
    let mut run = start(args, &resolved)?;
    for w in run.simulation.warnings() {
        super::warn(&format!("warning: {w}"));
    }
    super::create_out(&out)?;
    let out = &out;
    let resolved_text = toml::to_string(&resolved.file).context("case.resolved.toml")?
        + &aeroflutter::config::rig_comment(&resolved.file).unwrap_or_default();
    output::write_atomic(&out.join("case.resolved.toml"), resolved_text.as_bytes())?;
    install_interrupt_handler();

    let first = run.step_number();
    let bar = progress(case.steps as u64, common.quiet, "simulate");
    bar.set_position(first as u64);
    let started = Instant::now();
    let save = |run: &Run| -> anyhow::Result<()> {
        output::write_atomic(
            &out.join(CHECKPOINT),
            serde_json::to_string(&run.checkpoint())?.as_bytes(),
        )
    };
    let mut save_error = None;
    let target = args.stop_after.map_or(case.steps, |s| s.min(case.steps));
    let outcome = {
        let mut checkpoint = |run: &Run| {
            if let Err(e) = save(run) {
                save_error.get_or_insert(e);
            }
        };
        let every = args
            .checkpoint_every
            .map(|k| (k, &mut checkpoint as &mut dyn FnMut(&Run)));
        run.run_to(target, &super::BarProgress(bar.clone()), every)
    };
    if let Some(e) = save_error {
        return Err(e.into());
    }
    let stopped = matches!(outcome, Outcome::Reached) && target < case.steps;
    if outcome == Outcome::Interrupted || stopped {
        save(&run)?;
    }
    bar.finish_and_clear();
    let wall = started.elapsed().as_secs_f64();
    let (sim, history) = (&run.simulation, &run.history);
    let steps_done = history.len() - 1;

    write_history(out, history, case.semichord())?;
    write_gust_field(out, &case)?;
    // A model without a wake (the Wagner model) has none to write.
    if case.aero_info().has_wake {
        write_wake(out, sim, &run.snapshots)?;
    }
    let mut summary = summary(
        &resolved,
        &run,
        &outcome,
        Timing {
            wall_time_s: wall,
            first_step: first,
        },
    );
    if args.check_resolution && matches!(outcome, Outcome::Reached) {
        if !args.common.quiet {
            eprintln!(
                "simulate: the resolution check: the case at {} and {} elements",
                2 * case.aero.elements,
                4 * case.aero.elements
            );
        }
        match aeroflutter::jobs::resolution_check::check(&resolved.file, &case, history) {
            Ok(c) => {
                if !args.common.quiet {
                    print_resolution(&c);
                }
                summary.resolution_check = Some(c);
            }
            Err(e) => super::warn(&format!("warning: simulate: no resolution check: {e}")),
        }
    }
    output::write_json(&out.join("summary.json"), &summary)?;
    draw(out, &case, history, sim)?;
    warn_envelope(&resolved, history);
    let spikes = aeroflutter::analysis::load_guard::LoadSpikes {
        count: summary.load_spikes,
        first_step: summary.load_spike_first_step,
        worst_ratio: summary.load_spike_worst_ratio,
    };
    if let Some(w) = aeroflutter::jobs::guard::load_spike_warning("simulate", &spikes) {
        super::warn(&w);
    }
    if let Some(w) = aeroflutter::jobs::guard::turn_warning("simulate", &case, &history.alpha) {
        super::warn(&w);
    }

    if let Outcome::Failed(e) = &outcome {
        return Err(CommandError::Runtime(anyhow::anyhow!(
            "{e}; the history up to step {steps_done} is in {}",
            out.display()
        )));
    }
    if outcome == Outcome::Interrupted {
        return Err(CommandError::Interrupted(format!(
            "interrupted at step {steps_done} of {}: the outputs in {} are marked incomplete; \
             continue with `aeroflutter simulate --resume {}`",
            case.steps,
            out.display(),
            out.display()
        )));
    }
    if stopped && !common.quiet {
        println!(
            "simulate: stopped after step {steps_done} of {} as asked; continue with `aeroflutter simulate --resume {}`",
            case.steps,
            out.display()
        );
    }
    if !common.quiet {
        print_summary(
            &run,
            &case,
            first,
            wall,
            out,
            summary.harvester.as_ref(),
            summary.leading_edge_shedding_steps,
        );
        if let Some(g) = &summary.gust {
            println!(
                "  gust (from step {}, peak w_g/U {:.4}): peak c_l {:+.4}, c_m {:+.4}, h/b {:+.4e}, alpha {:+.4e} rad (signed; increments from the gust's arrival in summary.json)",
                g.from_step, g.gust_peak, g.peak.cl, g.peak.cm, g.peak.h_over_b, g.peak.alpha
            );
        }
    }
    Ok(())
}

/// The attached-flow envelope's warning, once (none when the case sheds
/// at the leading edge).
fn warn_envelope(resolved: &config::Resolved, history: &History) {
    let lesp = aeroflutter::jobs::simulate::LespRecord::of(
        history,
        resolved.file.aero.lesp_critical,
        aeroflutter::jobs::envelope::sheds(&resolved.case),
    );
    if let Some(w) = lesp.warning("simulate", |step| {
        history
            .step
            .iter()
            .position(|&s| s == step)
            .map_or(f64::NAN, |i| history.time[i])
    }) {
        super::warn(&w);
    }
}

/// `gust.csv`: the turbulence field of a von Karman gust over the
/// distance the run covers: `xi_over_c` (chords behind the front), `s`
/// (semichords) and `w` (the vertical velocity over `U`); and
/// `gust_spectrum.png`, its spectrum against von Karman's.
fn write_gust_field(out: &std::path::Path, case: &aeroflutter::Case) -> anyhow::Result<()> {
    use aeroflutter::aero::gust::GustShape;
    let GustShape::VonKarman(field) = &case.gust.shape else {
        return Ok(());
    };
    let chord = case.aero.elements as f64;
    let cover = case.steps as f64 * case.aero.time_step + 2.0 * chord;
    let n = ((cover / field.spacing).ceil() as usize).min(field.samples.len());
    let xi: Vec<f64> = (0..n).map(|i| i as f64 * field.spacing).collect();
    let csv = output::csv(&[
        (
            "xi_over_c",
            Column::Float(&xi.iter().map(|x| x / chord).collect::<Vec<_>>()),
        ),
        (
            "s",
            Column::Float(&xi.iter().map(|x| 2.0 * x / chord).collect::<Vec<_>>()),
        ),
        (
            "w",
            Column::Float(
                &field.samples[..n]
                    .iter()
                    .map(|w| w * case.gust.amplitude)
                    .collect::<Vec<_>>(),
            ),
        ),
    ]);
    output::write_atomic(&out.join("gust.csv"), &csv)?;
    // Its spectrum against von Karman's (Welch, segments of 16 scale
    // lengths), on logarithmic axes.
    use aeroflutter::aero::turbulence::{spectrum, welch};
    let segment = ((16.0 * field.scale / field.spacing) as usize)
        .next_power_of_two()
        .min(field.samples.len() / 8)
        .max(64);
    let estimate = welch(&field.samples, field.spacing, segment);
    let b = 0.5 * chord;
    let log = |(w, p): (f64, f64)| ((w * b).log10(), (p / b).log10());
    crate::plot::curves(
        &out.join("gust_spectrum.png"),
        &format!(
            "Turbulence spectrum: the field (Welch, {} segments) and von Karman's, scale {} chords",
            field.samples.len() / segment,
            field.scale / chord
        ),
        &[crate::plot::Panel {
            x_label: "log10 reduced frequency k = W b".into(),
            y_label: "log10 spectrum per unit k (variance 1)".into(),
            series: vec![
                crate::plot::Series {
                    label: "the field".into(),
                    points: estimate
                        .iter()
                        .copied()
                        .filter(|(w, _)| *w * b <= 4.0)
                        .map(log)
                        .collect(),
                    style: crate::plot::Style::Line,
                },
                crate::plot::Series {
                    label: "von Karman".into(),
                    points: estimate
                        .iter()
                        .filter(|(w, _)| *w * b <= 4.0)
                        .map(|&(w, _)| log((w, spectrum(field.scale, w))))
                        .collect(),
                    style: crate::plot::Style::Dashed,
                },
            ],
            legend_right: true,
        }],
    )
}

fn write_history(out: &std::path::Path, h: &History, b: f64) -> anyhow::Result<()> {
    let columns = history_columns(h, b);
    let n = vec![h.len()];
    let csv = output::csv(
        &columns
            .iter()
            .map(|(name, c)| {
                (
                    *name,
                    match c {
                        HistoryColumn::Float(v) => Column::Float(v),
                        HistoryColumn::Int(v) => Column::Int(v.clone()),
                    },
                )
            })
            .collect::<Vec<_>>(),
    );
    output::write_atomic(&out.join("history.csv"), &csv)?;
    let npz = output::npz(
        &columns
            .iter()
            .map(|(name, c)| {
                (
                    *name,
                    n.clone(),
                    match c {
                        HistoryColumn::Float(v) => NpyData::F64(v),
                        HistoryColumn::Int(v) => NpyData::I64(v),
                    },
                )
            })
            .collect::<Vec<_>>(),
    )?;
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
        (
            "origin",
            Column::Text((0..w.len()).map(|k| w.origin(k).label()).collect()),
        ),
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
    // 1 for a vortex shed at the leading edge, 0 at the trailing edge.
    let mut le = vec![f64::NAN; rows * cols];
    for (k, s) in snapshots.iter().enumerate() {
        for i in 0..s.x.len() {
            le[k * cols + i] = f64::from(u8::from(s.leading_edge.get(i).copied().unwrap_or(false)));
        }
    }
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
        ("leading_edge", vec![rows, cols], NpyData::F64(&le)),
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
    let mut title = format!(
        "V = {}, preset angle {} deg, {} elements, dtau = {}",
        case.reduced_velocity, deg, case.aero.elements, case.aero.time_step
    );
    title += &super::structure_label(case);
    if !case.motion.is_free() {
        title += &format!("; {}", super::motion_label(case));
    }
    if aeroflutter::jobs::envelope::sheds(case) {
        title += "; leading-edge shedding";
    }
    let hv = case.harvester;
    if hv.is_active() {
        title += &format!(
            "; {} harvester kappa^2 = {}, beta = {}",
            hv.dof.name(),
            hv.coupling,
            hv.load
        );
    }
    if case.gust.is_active() {
        title += &format!("; {}", gust_label(&case.gust));
    }
    let b = case.semichord();
    let h_over_b: Vec<f64> = h.h.iter().map(|x| x / b).collect();
    let s_axis: Vec<f64> = h.time.iter().map(|t| t / b).collect();
    // The two figures are independent: drawn on two threads.
    std::thread::scope(|scope| {
        let history = scope.spawn(|| {
            let mut panels: Vec<(&str, &[f64])> = vec![
                ("plunge h / b", &h_over_b),
                ("pitch alpha [rad]", &h.alpha),
                ("lift coefficient c_l", &h.cl),
                ("moment coefficient c_m", &h.cm),
            ];
            // With a flap, its deflection and hinge moment.
            if h.has_flap {
                panels.insert(2, ("flap beta [rad]", &h.beta));
                panels.push(("hinge moment coefficient c_h", &h.ch));
            }
            // With a harvester, its voltage and power too.
            if case.harvester.is_active() {
                panels.push(("harvester voltage v", &h.voltage));
                panels.push(("electrical power beta v^2", &h.power));
            }
            if case.gust.is_active() {
                panels.insert(0, ("gust at the leading edge w_g / U", &h.gust_w));
            }
            // A prescribed motion holds some coordinates fixed: no empty
            // panels for them.
            if !case.motion.is_free() {
                let moves = |x: &[f64]| x.iter().any(|v| *v != x[0]);
                panels.retain(|(_, x)| x.is_empty() || moves(x));
            }
            plot::time_series(
                &out.join("history.png"),
                &title,
                &s_axis,
                "semichords travelled s = U t / b",
                &panels,
            )
        });
        let wake = if !case.aero_info().has_wake {
            Ok(())
        } else {
            draw_wake(out, h, sim, &title)
        };
        match history.join() {
            Ok(drawn) => drawn.and(wake),
            Err(panic) => std::panic::resume_unwind(panic),
        }
    })
}

/// A gust in a few words, for titles.
fn gust_label(g: &aeroflutter::aero::gust::Gust) -> String {
    use aeroflutter::aero::gust::GustShape;
    let kind = match &g.shape {
        GustShape::None => "no",
        GustShape::SharpEdged => "sharp-edged",
        GustShape::OneMinusCosine { .. } => "1-cosine",
        GustShape::Sinusoidal { .. } => "sinusoidal",
        GustShape::VonKarman(_) => "von Karman",
    };
    format!("{kind} gust {} U", g.amplitude)
}

/// The wake figure of the last step.
fn draw_wake(
    out: &std::path::Path,
    h: &History,
    sim: &Simulation,
    title: &str,
) -> anyhow::Result<()> {
    if sim.lattice().is_none() {
        return Ok(());
    }
    // A free wake's figure is the paper's: no word on it.
    let merged = match sim.case().aero.far_wake {
        aeroflutter::aero::lattice::FarWake::Free => String::new(),
        rule => rule.caption(),
    };
    let caption = format!(
        "wake at tau = {} ({} vortices{merged}); {title}",
        h.time.last().copied().unwrap_or(0.0),
        sim.wake().len()
    );
    let snapshot = aeroflutter::jobs::WakeSnapshot::of(sim, caption);
    plot::wake(&out.join("wake.png"), &super::wake_figure(&snapshot), 8.0)
}

/// The run: resumed from the checkpoint of `--resume`, or new.
fn start(args: &Args, resolved: &config::Resolved) -> Result<Run, CommandError> {
    Ok(match &args.resume {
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
            Run::resume(resolved, &file)?
        }
        None => Run::new(resolved)?,
    })
}

/// The summary on standard output: speed, the last quarter's statistics,
/// the verdict and any unconverged steps.
fn print_summary(
    run: &Run,
    case: &aeroflutter::Case,
    first: usize,
    wall: f64,
    out: &std::path::Path,
    harvest: Option<&aeroflutter::jobs::harvest::HarvestMeasures>,
    shedding_steps: usize,
) {
    let (sim, history) = (&run.simulation, &run.history);
    let steps_done = history.len() - 1;
    let ran = steps_done - first;
    let resumed = if first > 0 {
        format!(
            " (resumed at step {first}: steps {} to {steps_done} ran now)",
            first + 1
        )
    } else {
        String::new()
    };
    let flow = if !case.aero_info().has_wake {
        "Wagner-function aerodynamics".to_string()
    } else {
        format!("{} wake vortices", sim.wake().len())
    };
    println!(
        "simulate: {ran} steps in {wall:.1} s ({:.0} steps/s){resumed}, {flow}",
        ran as f64 / wall.max(1e-9),
    );
    let period = case.motion.period(case.aero.elements);
    let q = history.statistics_start(period);
    let stat = |x: &[f64]| mean_amplitude(&x[q..]);
    let (sa, sh) = (stat(&history.alpha), stat(&history.h));
    let harmonics =
        aeroflutter::jobs::flap::flap_summary(case, history, q).and_then(|f| f.harmonics);
    if let Some(f) = harmonics {
        let part = |name: &str, h: &aeroflutter::jobs::flap::Harmonic| {
            format!("{name} {:.4} at {:+.2} deg", h.amplitude, h.phase_deg)
        };
        println!(
            "  flap driven at k = {} (section held), over the last {} whole period{}, per radian of flap: {}; {}; {}",
            f.reduced_frequency,
            f.periods,
            if f.periods == 1 { "" } else { "s" },
            part("c_l", &f.cl),
            part("c_m", &f.cm),
            part("c_h", &f.ch)
        );
    } else if case.motion.is_free() {
        println!(
            "  last quarter: pitch mean {:.3e} rad, amplitude {:.3e} rad ({:.3} deg); plunge mean {:.3e} b, amplitude {:.3e} b",
            sa.mean,
            sa.amplitude,
            sa.amplitude.to_degrees(),
            sh.mean / case.semichord(),
            sh.amplitude / case.semichord()
        );
        if let Some(v) = Verdict::of(history) {
            println!("  {}", v.sentence());
        }
    } else {
        // A prescribed motion: its loads, over whole periods.
        let window = match period {
            Some(p) => {
                let periods = (history.time[history.len() - 1] - history.time[q]) / p;
                format!(
                    "over the last {periods:.0} whole period{}",
                    if periods.round() == 1.0 { "" } else { "s" }
                )
            }
            None => "over the last quarter".to_string(),
        };
        let (cl, cm) = (stat(&history.cl), stat(&history.cm));
        println!(
            "  prescribed motion ({}), {window}: c_l mean {:.4}, amplitude {:.4}; c_m mean {:.4}, amplitude {:.4}",
            super::motion_label(case),
            cl.mean,
            cl.amplitude,
            cm.mean,
            cm.amplitude
        );
    }
    if shedding_steps > 0 || aeroflutter::jobs::envelope::sheds(case) {
        println!(
            "  leading-edge shedding (aero.leading_edge = \"lesp\") in {shedding_steps} of {} steps",
            history.len() - 1
        );
    }
    if let Some(m) = harvest {
        println!("{}", super::harvest::measures_line(m, "the last quarter"));
    }
    if sim.unconverged_steps() > 0 {
        println!(
            "  warning: the corrector did not converge in {} steps (see history.csv, column iterations)",
            sim.unconverged_steps()
        );
    }
    println!("  outputs in {}", out.display());
}

/// The resolution check's lines: each measure at the three levels and its
/// estimated error at the case's.
fn print_resolution(c: &aeroflutter::jobs::resolution_check::ResolutionCheck) {
    let n: Vec<String> = c.elements.iter().map(ToString::to_string).collect();
    let peaks: Vec<String> = c
        .levels
        .iter()
        .map(|l| format!("{:.3}", l.cl_max_abs))
        .collect();
    let measured: Vec<String> = c
        .levels
        .iter()
        .map(|l| format!("{:.3}", l.cl_max_abs_measured))
        .collect();
    let spikes: usize = c.levels.iter().map(|l| l.load_spikes).sum();
    println!(
        "  resolution check at {} elements: largest |c_l| {} after 2 semichords ({} where \
         measured), {spikes} load spikes",
        n.join(", "),
        peaks.join(", "),
        measured.join(", ")
    );
    for m in &c.measures {
        let v: Vec<String> = m.values.iter().map(|x| format!("{x:.4}")).collect();
        let e = &m.error;
        println!(
            "    {:>15}: {}; error at {} elements {}{}",
            m.measure,
            v.join(", "),
            c.elements[0],
            e.error.map_or("none".to_string(), |x| format!("{x:.2e}")),
            match (e.observed_order, e.reliable) {
                (Some(p), true) => format!(" (observed order {p:.2})"),
                (Some(p), false) => format!(" (observed order {p:.2}; not reliable)"),
                (None, _) => format!(" ({})", e.kind.name().replace('_', " ")),
            }
        );
    }
}
