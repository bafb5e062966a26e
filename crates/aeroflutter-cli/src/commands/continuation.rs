//! `aeroflutter continuation`: branches of limit cycles from the Hopf
//! point, with their Floquet multipliers, stability and bifurcations.

use super::{CommandError, CommonArgs, progress_counter};
use crate::config;
use crate::output::{self, Column};
use crate::plot::continuation::{BranchCurve, BranchPanel, Mark, Stability, branches, floquet};
use aeroflutter::jobs::Hooks;
use aeroflutter::jobs::continuation::{
    ContinuationDocument, ContinuationFailure, ContinuationJob, ContinuationRequest,
    ContinuationRun,
};
use plotters::prelude::SeriesLabelPosition;
use std::path::{Path, PathBuf};

/// Arguments of `continuation`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub common: CommonArgs,
    /// Reduced velocities the branches stay within, `A:B` (default: half to
    /// twice the Hopf point's); the Hopf point must lie inside.
    #[arg(long)]
    pub speeds: Option<String>,
    /// Preset angles, degrees, a list (default: the case's flow.preset_angle_deg).
    #[arg(long = "preset-angles")]
    pub preset_angles: Option<String>,
    /// Largest arclength step (scaled: radians of pitch and V / V_F); for the
    /// vortex lattice the step of the pitch at the orbits' start, radians.
    #[arg(long, value_name = "DS", default_value_t = 0.05)]
    pub step: f64,
    /// Largest number of orbits per branch.
    #[arg(long = "max-points", default_value_t = 300)]
    pub max_points: usize,
    /// Runge-Kutta steps per period of the shooting (Wagner model).
    #[arg(long = "steps-per-period", default_value_t = 256)]
    pub steps_per_period: usize,
    /// Vortex lattice: the wake kept behind the plate each period, chords
    /// (its effect on the cycle is the truncation's).
    #[arg(long = "wake-length", value_name = "CHORDS", default_value_t = 30.0)]
    pub wake_length: f64,
    /// Vortex lattice: the newest part of the kept wake that moves freely,
    /// chords; the rest is carried by the freestream (a rolled-up free
    /// wake has no periodic orbit; docs/nonlinear.md).
    #[arg(long = "free-wake", value_name = "CHORDS", default_value_t = 1.5)]
    pub free_wake: f64,
    /// A `bifurcation` output directory whose time-marched points are drawn
    /// over the branches (its `bifurcation.csv`).
    #[arg(long, value_name = "DIR")]
    pub bifurcation: Option<PathBuf>,
}

/// `A:B` as a pair of reduced velocities (`A:B m/s` on a rig's case:
/// flow speeds, converted).
fn parse_pair(text: &str, file: &config::CaseFile) -> Result<(f64, f64), config::InputError> {
    let (numbers, rig) = super::lists::in_m_s(text, file)?;
    let to_v = |u: f64| rig.as_ref().map_or(u, |r| r.reduced_velocity(u));
    let parts: Vec<&str> = numbers.split(':').collect();
    let bad = || {
        config::InputError::from(format!(
            "--speeds {text}: expected A:B with 0 < A < B, e.g. 5:12"
        ))
    };
    if parts.len() != 2 {
        return Err(bad());
    }
    let a: f64 = parts[0].trim().parse().map_err(|_| bad())?;
    let b: f64 = parts[1].trim().parse().map_err(|_| bad())?;
    Ok((to_v(a), to_v(b)))
}

/// Runs the continuation and writes `continuation.json`, `continuation.csv`,
/// `continuation.png` and `floquet.png`.
pub fn run(args: &Args) -> Result<(), CommandError> {
    let resolved = super::load_case(args.common.case.as_deref(), &args.common.set)?;
    let request = ContinuationRequest {
        speeds: args
            .speeds
            .as_deref()
            .map(|t| parse_pair(t, &resolved.file))
            .transpose()?,
        preset_angles: match &args.preset_angles {
            Some(t) => Some(
                super::lists::parse_list("--preset-angles", t).map_err(config::InputError::from)?,
            ),
            None => None,
        },
        step: args.step,
        max_points: args.max_points,
        steps_per_period: args.steps_per_period,
        wake_length: args.wake_length,
        free_wake: args.free_wake,
    };
    let job = ContinuationJob::new(&resolved, &request)?;
    let marched = match &args.bifurcation {
        Some(dir) => Some(read_marched(dir)?),
        None => None,
    };
    let out = &args.common.out;
    super::create_out(out)?;
    // Ctrl-C stops the work (the vortex lattice's branches take minutes).
    let _ = ctrlc::set_handler(aeroflutter::cancel::request);
    let bar = progress_counter(0, args.common.quiet, "continuation", "preset angles");
    let result = job.run(Hooks {
        progress: &super::BarProgress(bar.clone()),
        store: None,
    });
    bar.finish_and_clear();
    let doc = match result {
        Ok(d) => d,
        Err(ContinuationFailure::Input(e)) => return Err(CommandError::Input(e)),
        Err(ContinuationFailure::Interrupted) => {
            return Err(CommandError::Interrupted(
                "continuation: interrupted; nothing written (a rerun starts again)".into(),
            ));
        }
    };
    output::write_json(&out.join("continuation.json"), &doc)?;
    write_csv(out, &doc)?;
    figures(out, &doc, &resolved.case, marched.as_deref())?;
    for w in &doc.warnings {
        super::warn(&format!("warning: continuation: {w}"));
    }
    if !args.common.quiet {
        print_summary(&doc);
        println!("  outputs in {}", out.display());
    }
    if doc.runs.iter().all(|r| r.error.is_some()) {
        return Err(CommandError::Runtime(anyhow::anyhow!(
            "every preset angle failed (see continuation.json's runs)"
        )));
    }
    Ok(())
}

/// The settled points `(preset angle deg, V, pitch amplitude)` of a
/// `bifurcation` run's `bifurcation.csv`.
fn read_marched(dir: &Path) -> Result<Vec<(f64, f64, f64)>, CommandError> {
    let path = dir.join("bifurcation.csv");
    let text = std::fs::read_to_string(&path).map_err(|e| {
        CommandError::Input(config::InputError::from(format!(
            "--bifurcation {}: cannot read {}: {e}",
            dir.display(),
            path.display()
        )))
    })?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name);
    let (Some(a), Some(v), Some(amp), settled) = (
        col("preset_angle_deg"),
        col("reduced_velocity"),
        col("alpha_amplitude"),
        col("settled"),
    ) else {
        return Err(CommandError::Input(config::InputError::from(format!(
            "--bifurcation {}: {} lacks the columns preset_angle_deg, reduced_velocity, \
             alpha_amplitude",
            dir.display(),
            path.display()
        ))));
    };
    Ok(lines
        .filter_map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let num = |k: usize| f.get(k).and_then(|t| t.parse::<f64>().ok());
            if settled.is_some_and(|s| num(s) == Some(0.0)) {
                return None;
            }
            Some((num(a)?, num(v)?, num(amp)?))
        })
        .collect())
}

fn write_csv(out: &Path, doc: &ContinuationDocument) -> Result<(), CommandError> {
    let rows: Vec<(&ContinuationRun, &aeroflutter::jobs::continuation::OrbitRow)> = doc
        .runs
        .iter()
        .flat_map(|r| r.orbits.iter().map(move |o| (r, o)))
        .collect();
    let f = |g: &dyn Fn(&(&ContinuationRun, &aeroflutter::jobs::continuation::OrbitRow)) -> f64| {
        rows.iter().map(g).collect::<Vec<f64>>()
    };
    let i = |g: &dyn Fn(&(&ContinuationRun, &aeroflutter::jobs::continuation::OrbitRow)) -> i64| {
        rows.iter().map(g).collect::<Vec<i64>>()
    };
    let cols = [
        ("preset_angle_deg", f(&|r| r.0.preset_angle_deg)),
        ("multiplier_uncertainty", f(&|r| r.1.multiplier_uncertainty)),
        ("closure", f(&|r| r.1.closure)),
        ("reduced_velocity", f(&|r| r.1.reduced_velocity)),
        ("period", f(&|r| r.1.period)),
        ("frequency", f(&|r| r.1.frequency)),
        ("pitch_amplitude", f(&|r| r.1.pitch_amplitude)),
        ("pitch_mean", f(&|r| r.1.pitch_mean)),
        (
            "plunge_amplitude_over_b",
            f(&|r| r.1.plunge_amplitude_over_b),
        ),
        ("plunge_mean_over_b", f(&|r| r.1.plunge_mean_over_b)),
        ("cl_amplitude", f(&|r| r.1.cl_amplitude)),
        ("cm_amplitude", f(&|r| r.1.cm_amplitude)),
        ("max_multiplier_modulus", f(&|r| r.1.max_multiplier_modulus)),
        (
            "trivial_multiplier_error",
            f(&|r| r.1.trivial_multiplier_error),
        ),
        ("lesp_max", f(&|r| r.1.lesp_max)),
        ("arclength", f(&|r| r.1.arclength)),
    ];
    let mut table: Vec<(&str, Column<'_>)> = vec![
        ("branch", Column::Int(i(&|r| r.1.branch as i64))),
        (
            "period_multiple",
            Column::Int(i(&|r| r.0.branches[r.1.branch].period_multiple as i64)),
        ),
        ("stable", Column::Int(i(&|r| i64::from(r.1.stable)))),
        (
            "stability_certain",
            Column::Int(i(&|r| i64::from(r.1.stability_certain))),
        ),
        (
            "attached_flow_valid",
            Column::Int(i(&|r| i64::from(r.1.attached_flow_valid))),
        ),
    ];
    for (name, c) in &cols {
        table.push((name, Column::Float(c)));
    }
    // The vortex lattice's orbits' error bars (NaN: no estimate); the
    // Wagner model's table is as it was.
    let bar = |g: &dyn Fn(&aeroflutter::jobs::cycle_error::CycleErrorFields) -> Option<f64>| {
        f(&|r| r.1.errors.as_ref().and_then(g).unwrap_or(f64::NAN))
    };
    let errors = rows.iter().any(|r| r.1.errors.is_some()).then(|| {
        [
            (
                "amplitude_error_discretisation",
                bar(&|e| e.amplitude_error_discretisation),
            ),
            (
                "frequency_error_discretisation",
                bar(&|e| e.frequency_error_discretisation),
            ),
            ("amplitude_uncertainty", bar(&|e| e.amplitude_uncertainty)),
            (
                "error_estimate_reliable",
                bar(&|e| Some(f64::from(u8::from(e.error_estimate_reliable)))),
            ),
        ]
    });
    for (name, c) in errors.iter().flatten() {
        table.push((name, Column::Float(c)));
    }
    // A free flap's amplitude and mean (radians).
    let flap = rows.iter().any(|r| r.1.flap_amplitude.is_some()).then(|| {
        [
            (
                "flap_amplitude",
                f(&|r| r.1.flap_amplitude.unwrap_or(f64::NAN)),
            ),
            ("flap_mean", f(&|r| r.1.flap_mean.unwrap_or(f64::NAN))),
        ]
    });
    for (name, c) in flap.iter().flatten() {
        table.push((name, Column::Float(c)));
    }
    // A rig's orbits in m/s, mm, degrees and Hz too.
    let si = aeroflutter::config::rig_of(&doc.inputs).map(|rig| {
        [
            ("speed_m_s", f(&|r| rig.speed_m_s(r.1.reduced_velocity))),
            (
                "plunge_amplitude_mm",
                f(&|r| rig.length_mm(r.1.plunge_amplitude_over_b)),
            ),
            (
                "pitch_amplitude_deg",
                f(&|r| r.1.pitch_amplitude.to_degrees()),
            ),
            ("frequency_hz", f(&|r| rig.frequency_hz(r.1.frequency))),
        ]
    });
    for (name, c) in si.iter().flatten() {
        table.push((name, Column::Float(c)));
    }
    output::write_atomic(&out.join("continuation.csv"), &output::csv(&table))?;
    Ok(())
}

fn figures(
    out: &Path,
    doc: &ContinuationDocument,
    case: &aeroflutter::Case,
    marched: Option<&[(f64, f64, f64)]>,
) -> Result<(), CommandError> {
    let several = doc.runs.len() > 1;
    let mut amplitude = BranchPanel {
        y_label: "pitch amplitude (rad)".into(),
        curves: Vec::new(),
        marks: Vec::new(),
        legend: SeriesLabelPosition::UpperLeft,
    };
    let mut frequency = BranchPanel {
        y_label: "frequency w / w_alpha".into(),
        curves: Vec::new(),
        marks: Vec::new(),
        legend: SeriesLabelPosition::LowerLeft,
    };
    let mut multipliers = Vec::new();
    let mut largest = Vec::new();
    for r in &doc.runs {
        for (k, b) in r.branches.iter().enumerate() {
            let pts = r.orbits.iter().filter(|o| o.branch == k);
            let name = if b.period_multiple == 1 {
                "cycles".to_string()
            } else {
                format!("period-{} cycles", b.period_multiple)
            };
            let label = if several {
                format!("{name}, preset {} deg", r.preset_angle_deg)
            } else {
                name
            };
            amplitude.curves.push(BranchCurve {
                label: label.clone(),
                points: pts
                    .clone()
                    .map(|o| (o.reduced_velocity, o.pitch_amplitude, stability(o)))
                    .collect(),
            });
            frequency.curves.push(BranchCurve {
                label,
                points: pts
                    .map(|o| {
                        (
                            o.reduced_velocity,
                            o.frequency / b.period_multiple as f64,
                            stability(o),
                        )
                    })
                    .collect(),
            });
        }
        if let Some(h) = &r.hopf {
            amplitude.marks.push((h.reduced_velocity, 0.0, Mark::Hopf));
            frequency
                .marks
                .push((h.reduced_velocity, h.frequency, Mark::Hopf));
        }
        for e in &r.events {
            let kind = match e.kind {
                "fold" => Mark::Fold,
                "period_doubling" => Mark::PeriodDoubling,
                _ => Mark::Torus,
            };
            let m = r.branches[e.branch].period_multiple as f64;
            amplitude
                .marks
                .push((e.reduced_velocity, e.pitch_amplitude, kind));
            frequency
                .marks
                .push((e.reduced_velocity, e.frequency / m, kind));
        }
        for o in &r.orbits {
            largest.push((
                o.reduced_velocity,
                o.max_multiplier_modulus,
                o.stability_certain,
            ));
            multipliers.extend(
                o.multipliers
                    .iter()
                    .map(|m| (m[0], m[1], o.reduced_velocity)),
            );
        }
        if let Some(points) = marched {
            amplitude.marks.extend(
                points
                    .iter()
                    .filter(|p| (p.0 - r.preset_angle_deg).abs() < 1e-9)
                    .map(|p| (p.1, p.2, Mark::Marched)),
            );
        }
    }
    // A rig's branches against its flow speed in m/s, its frequencies in Hz.
    let rig = aeroflutter::config::rig_of(&doc.inputs);
    let x_label = match &rig {
        Some(r) => {
            for panel in [&mut amplitude, &mut frequency] {
                for c in &mut panel.curves {
                    for p in &mut c.points {
                        p.0 = r.speed_m_s(p.0);
                    }
                }
                for m in &mut panel.marks {
                    m.0 = r.speed_m_s(m.0);
                }
            }
            for c in &mut frequency.curves {
                for p in &mut c.points {
                    p.1 = r.frequency_hz(p.1);
                }
            }
            for m in &mut frequency.marks {
                m.1 = r.frequency_hz(m.1);
            }
            frequency.y_label = "frequency [Hz]".into();
            for c in &mut amplitude.curves {
                for p in &mut c.points {
                    p.1 = p.1.to_degrees();
                }
            }
            for m in &mut amplitude.marks {
                m.1 = m.1.to_degrees();
            }
            amplitude.y_label = "pitch amplitude (deg)".into();
            "flow speed U [m/s]"
        }
        None => "reduced velocity V = U / (b w_alpha)",
    };
    let structure = super::structure_label(case);
    let angles = if several {
        String::new()
    } else {
        format!(
            ", preset {} deg",
            doc.runs.first().map(|r| r.preset_angle_deg).unwrap_or(0.0)
        )
    };
    branches(
        &out.join("continuation.png"),
        &format!(
            "Cycles by continuation, {}{angles}{structure} ({})",
            doc.model, doc.character
        ),
        x_label,
        &[amplitude, frequency],
    )?;
    floquet(
        &out.join("floquet.png"),
        &format!(
            "Floquet multipliers along the branches, {}{angles}",
            doc.model
        ),
        &multipliers,
        &largest,
    )?;
    Ok(())
}

/// An orbit's stability as drawn.
fn stability(o: &aeroflutter::jobs::continuation::OrbitRow) -> Stability {
    match (o.stability_certain, o.stable) {
        (false, _) => Stability::Unsettled,
        (true, true) => Stability::Stable,
        (true, false) => Stability::Unstable,
    }
}

fn print_summary(doc: &ContinuationDocument) {
    println!(
        "continuation: {}, {} preset angle{} in {:.2} s",
        doc.model,
        doc.runs.len(),
        if doc.runs.len() == 1 { "" } else { "s" },
        doc.wall_time_s
    );
    for r in &doc.runs {
        let Some(h) = &r.hopf else {
            println!(
                "  preset {} deg: {}",
                r.preset_angle_deg,
                r.error.as_deref().unwrap_or("failed")
            );
            continue;
        };
        let l1 = h
            .lyapunov_coefficient
            .map(|l| format!("first Lyapunov coefficient {l:.4e}"))
            .unwrap_or_else(|| "small cycles' side of V_F".into());
        println!(
            "  preset {} deg: Hopf point V_F = {:.6}, frequency {:.5} w_alpha, {l1}: {}",
            r.preset_angle_deg, h.reduced_velocity, h.frequency, h.character
        );
        for (k, b) in r.branches.iter().enumerate() {
            println!(
                "    branch {k} (period x{}): {} orbits, {}",
                b.period_multiple, b.points, b.stop
            );
        }
        for e in &r.events {
            let torus = e
                .torus_frequency
                .map(|f| format!(", torus frequency {f:.5} w_alpha"))
                .unwrap_or_default();
            println!(
                "    {} at V = {:.6} +- {:.1e} (branch {}), pitch amplitude {:.5} rad, \
                 multiplier {:.5}{:+.5}i{torus}",
                e.kind,
                e.reduced_velocity,
                e.speed_uncertainty,
                e.branch,
                e.pitch_amplitude,
                e.multiplier[0],
                e.multiplier[1]
            );
        }
        // The vortex lattice's orbits' error bars: the largest relative one.
        let worst = r
            .orbits
            .iter()
            .filter_map(|o| {
                let e = o.errors.as_ref()?;
                Some((o, e.amplitude_uncertainty? / o.pitch_amplitude.abs(), e))
            })
            .max_by(|a, b| a.1.total_cmp(&b.1));
        if let Some((o, rel, e)) = worst {
            let reliable = r
                .orbits
                .iter()
                .filter(|o| o.errors.as_ref().is_some_and(|e| e.error_estimate_reliable))
                .count();
            println!(
                "    error bars (the branch at {} elements): the largest {:.1} % of the pitch \
                 amplitude at V = {:.4} ({:.4} +- {:.4} rad); {reliable} of {} orbits' \
                 estimates reliable",
                e.error_bar
                    .levels
                    .iter()
                    .map(|l| l.elements.to_string())
                    .collect::<Vec<_>>()
                    .join(", "),
                100.0 * rel,
                o.reduced_velocity,
                o.pitch_amplitude,
                rel * o.pitch_amplitude.abs(),
                r.orbits.len()
            );
        }
        if r.amplitude_discretisation_error.is_finite() {
            println!(
                "    shooting discretisation: pitch amplitudes change by {:.1e} (relative) with twice \
                 the steps per period",
                r.amplitude_discretisation_error
            );
        }
    }
}
