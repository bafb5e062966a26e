//! `aeroflutter damping`: coupled damping and frequency of the free
//! response against the reduced velocity (the paper's Fig. 7).

use super::{CommandError, CommonArgs, progress_counter};
use crate::config;
use crate::output::{self, Column};
use crate::plot::{self, Panel, Series};
use aeroflutter::analysis::flutter::DampingPoint;
use aeroflutter::jobs::Hooks;
use aeroflutter::jobs::damping::{DampingJob, DampingRow};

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
    let resolved = super::load_case(args.common.case.as_deref(), &args.common.set)?;
    let speeds = super::lists::parse_speeds(&args.speeds, &resolved.file)?;
    let angles = match &args.preset_angles {
        Some(t) => {
            Some(super::lists::parse_list("--preset-angles", t).map_err(config::InputError::from)?)
        }
        None => None,
    };
    let job = DampingJob::new(
        &resolved,
        &speeds,
        angles.as_deref(),
        ("--speeds", "--preset-angles"),
    )?;
    for w in &job.warnings {
        super::warn(w);
    }
    let out = &args.common.out;
    super::create_out(out)?;
    let bar = progress_counter(job.runs() as u64, args.common.quiet, "damping", "runs");
    let started = std::time::Instant::now();
    super::stop_on_interrupt();
    let report = job.run(Hooks {
        progress: &super::BarProgress(bar.clone()),
        store: Some(&crate::cache::FileStore(out)),
    });
    bar.finish_and_clear();
    if let Some(e) = super::interrupted(
        "damping",
        &format!(
            "the finished runs are kept in {}; rerun the same command to reuse them",
            out.join("cases").display()
        ),
    ) {
        return Err(e);
    }
    let wall = started.elapsed().as_secs_f64();
    let (rows, failures, angles) = (&report.rows, &report.failures, &report.angles);
    output::write_json(&out.join("damping.json"), &report.document)?;
    let doc_rows = &report.document.results;
    let poor: Vec<&DampingRow> = doc_rows.iter().filter(|r| !r.fit_reliable).collect();
    if let Some(w) = poor_fit_warning(&poor) {
        super::warn(&w);
    }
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
    let linear = |f: &dyn Fn(&DampingRow) -> Option<f64>| -> Vec<f64> {
        doc_rows.iter().map(|r| f(r).unwrap_or(f64::NAN)).collect()
    };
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
        (
            "fit_reliable",
            Column::Int(doc_rows.iter().map(|r| i64::from(r.fit_reliable)).collect()),
        ),
        (
            "linear_damping",
            Column::Float(&linear(&|r| r.linear_damping)),
        ),
        (
            "linear_frequency",
            Column::Float(&linear(&|r| r.linear_frequency)),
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
                style: crate::plot::Style::Line,
            })
            .collect()
    };
    let mut zeta = series(&|p| p.damping);
    let reference: Vec<(f64, f64)> = doc_rows
        .iter()
        .filter_map(|r| Some((r.reduced_velocity, r.linear_damping?)))
        .collect();
    if angles.len() == 1 && reference.len() >= 2 {
        zeta.push(Series {
            label: "linearised model".into(),
            points: reference,
            style: crate::plot::Style::Dotted,
        });
    }
    if !poor.is_empty() {
        zeta.push(Series {
            label: "poor fit (not to be trusted)".into(),
            points: poor
                .iter()
                .map(|r| (r.reduced_velocity, r.damping))
                .collect(),
            style: crate::plot::Style::Cross,
        });
    }
    let (v0, v1) = (speeds[0], speeds[speeds.len() - 1]);
    zeta.push(Series {
        label: "zero damping".into(),
        points: vec![(v0, 0.0), (v1, 0.0)],
        style: crate::plot::Style::Dashed,
    });
    plot::curves(
        &out.join("damping.png"),
        &format!(
            "Coupled damping and frequency, UVLM, {} elements{}",
            resolved.case.aero.elements,
            super::structure_label(&resolved.case)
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
        ]
        .map(|p| super::against_m_s(p, aeroflutter::config::rig_of(&resolved.file).as_ref())),
    )?;
    if !args.common.quiet {
        println!("damping: {} runs in {wall:.1} s", rows.len());
        for r in doc_rows {
            let flag = if r.fit_reliable {
                String::new()
            } else {
                format!(
                    "  POOR FIT (residual {:.2e}; linearised model {})",
                    r.residual,
                    r.linear_damping
                        .map_or("n/a".into(), |z| format!("{z:+.5}"))
                )
            };
            println!(
                "  preset {:>5} deg  V = {:.4}  zeta = {:+.5}  w/w_alpha = {:.4}{flag}",
                r.preset_angle_deg, r.reduced_velocity, r.damping, r.frequency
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
            aeroflutter::jobs::Failure::join(failures)
        )));
    }
    Ok(())
}

/// One line for the runs whose fit failed (`None` without any): where,
/// the residual and the linearised model's damping beside the fit's.
fn poor_fit_warning(poor: &[&DampingRow]) -> Option<String> {
    let worst = poor
        .iter()
        .max_by(|a, b| a.residual.total_cmp(&b.residual))?;
    Some(format!(
        "warning: damping: {} run{} fit poorly (residual above {:.0e}; \"fit_reliable\": false, crossed in damping.png), \
         the worst at V = {} and preset angle {} deg: zeta {:+.4} with residual {:.2e}, \
         where the linearised model gives {}",
        poor.len(),
        if poor.len() == 1 { "" } else { "s" },
        aeroflutter::analysis::flutter::FIT_RESIDUAL_LIMIT,
        worst.reduced_velocity,
        worst.preset_angle_deg,
        worst.damping,
        worst.residual,
        worst
            .linear_damping
            .map_or("no value (past divergence)".into(), |z| format!("{z:+.4}"))
    ))
}
