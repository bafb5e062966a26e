//! `aeroflutter stability`: eigenvalues of the linearised UVLM along the
//! speed, for each preset angle: the structural branches (damping and
//! frequency, a V-g diagram of the UVLM itself), the flutter speed where
//! one crosses `|lambda| = 1`, its mode shape and its error bar.

use super::{CommandError, CommonArgs};
use crate::config::InputError;
use crate::output::{self, Column};
use crate::plot::{self, LocusBranch, Panel, Series};
use aeroflutter::Case;
use aeroflutter::jobs::stability::{
    AngleResult, StabilityFailure, StabilityReport, StabilityRequest, stability,
};
use aeroflutter::linear::EigenPoint;
use aeroflutter::theory::flutter::pk_track;
use std::path::Path;

/// Arguments of `stability`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub common: CommonArgs,
    /// Reduced velocities, `start:stop:step` or a list (default: 41 speeds
    /// from 0.5 to 1.5 times the flutter speed at each preset angle).
    #[arg(long)]
    pub speeds: Option<String>,
    /// Preset angles in degrees, e.g. `0,2,4` (default: the case's).
    #[arg(long = "preset-angles")]
    pub preset_angles: Option<String>,
    /// Refinement levels of the error bar: 2 (N, 2N) or 3 (N, 2N, 4N).
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u8).range(2..=3))]
    pub levels: u8,
    /// Also write `preset_angle_terms.json`: the flutter speed at 0, 6 and
    /// 12 degrees with each preset-angle-dependent term of the linear model
    /// switched off in turn, and V_F against the equilibrium angle at
    /// flutter.
    #[arg(long)]
    pub terms: bool,
}

/// Runs the analysis (parallel across preset angles) and writes
/// `stability.json`, `stability.csv`, `root_locus.png` and
/// `stability_damping.png`.
pub fn run(args: &Args) -> Result<(), CommandError> {
    let resolved = super::load_case(args.common.case.as_deref(), &args.common.set)?;
    let angles = match &args.preset_angles {
        Some(t) => Some(super::lists::parse_list("--preset-angles", t).map_err(InputError::from)?),
        None => None,
    };
    let speeds = match &args.speeds {
        Some(t) => Some(super::lists::parse_speeds(t, &resolved.file)?),
        None => None,
    };
    let request = StabilityRequest {
        speeds,
        preset_angles: angles,
        levels: args.levels as usize,
        terms: args.terms,
    };
    let started = std::time::Instant::now();
    let report = match stability(&resolved, &request, ("--speeds", "--preset-angles")) {
        Ok(r) => r,
        Err(StabilityFailure::Input(e)) => return Err(e.into()),
        Err(StabilityFailure::Terms(e)) => {
            return Err(CommandError::Runtime(anyhow::anyhow!("--terms: {e}")));
        }
    };
    let wall = started.elapsed().as_secs_f64();
    let case = &resolved.case;
    let (done, failures, terms) = (&report.results, &report.failures, &report.terms);
    let out = &args.common.out;
    super::create_out(out)?;
    if let Some(t) = terms {
        output::write_json(&out.join("preset_angle_terms.json"), t)?;
    }
    output::write_json(&out.join("stability.json"), &report.document)?;
    write_csv(out, done)?;
    draw_root_locus(out, case, done)?;
    draw_damping(
        out,
        case,
        done,
        aeroflutter::config::rig_of(&resolved.file).as_ref(),
    )?;
    for w in &report.warnings {
        super::warn(w);
    }
    if !args.common.quiet {
        print_summary(&report, case, wall, out);
    }
    if !failures.is_empty() {
        return Err(CommandError::Runtime(anyhow::anyhow!(
            "{} of {} preset angles failed: {}",
            failures.len(),
            failures.len() + done.len(),
            aeroflutter::jobs::Failure::join(failures)
        )));
    }
    Ok(())
}

/// `stability.csv`: every eigenvalue of both branches at every speed.
fn write_csv(out: &Path, done: &[AngleResult]) -> anyhow::Result<()> {
    let rows: Vec<(f64, &EigenPoint)> = done
        .iter()
        .flat_map(|r| {
            r.points
                .iter()
                .flat_map(move |p| p.iter().map(move |q| (r.angle, q)))
        })
        .collect();
    let col = |f: &dyn Fn(&(f64, &EigenPoint)) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
    let (ca, cv, cz, cw, cr, ci, dr, di) = (
        col(&|r| r.0),
        col(&|r| r.1.reduced_velocity),
        col(&|r| r.1.damping),
        col(&|r| r.1.frequency),
        col(&|r| r.1.eigenvalue.0),
        col(&|r| r.1.eigenvalue.1),
        col(&|r| r.1.discrete_eigenvalue.0),
        col(&|r| r.1.discrete_eigenvalue.1),
    );
    let csv = output::csv(&[
        ("preset_angle_deg", Column::Float(&ca)),
        (
            "branch",
            Column::Int(rows.iter().map(|r| r.1.branch as i64).collect()),
        ),
        ("reduced_velocity", Column::Float(&cv)),
        ("damping", Column::Float(&cz)),
        ("frequency", Column::Float(&cw)),
        ("eigenvalue_re", Column::Float(&cr)),
        ("eigenvalue_im", Column::Float(&ci)),
        ("discrete_eigenvalue_re", Column::Float(&dr)),
        ("discrete_eigenvalue_im", Column::Float(&di)),
    ]);
    output::write_atomic(&out.join("stability.csv"), &csv)?;
    Ok(())
}

/// The names of the structural branches of `r`: of two, from their
/// frequency at the lowest speed (the one nearer the uncoupled plunge
/// frequency `wbar` is the plunge branch); of a flap's three, by their
/// order in vacuo.
fn branch_names(case: &Case, r: &AngleResult) -> Vec<&'static str> {
    if r.points.first().is_some_and(|p| p.len() == 3) {
        // A flap's three, in the order of their frequencies in vacuo.
        return vec!["lowest branch", "middle branch", "highest branch"];
    }
    let first = r.points.first().map(|p| (p[0].frequency, p[1].frequency));
    if plunge_first(case, first) {
        vec!["plunge branch", "pitch branch"]
    } else {
        vec!["pitch branch", "plunge branch"]
    }
}

/// Whether the first of two modes with `frequencies` (over `w_alpha`, at
/// the lowest speed) is the plunge mode: the one nearer the uncoupled
/// plunge frequency `wbar` (the first, without frequencies).
fn plunge_first(case: &Case, frequencies: Option<(f64, f64)>) -> bool {
    let wbar = case.section.frequency_ratio;
    frequencies.is_none_or(|(f0, f1)| (f0 - wbar).abs() <= (f1 - wbar).abs())
}

/// `root_locus.png`: the branches in the complex plane, coloured by V.
fn draw_root_locus(out: &Path, case: &Case, done: &[AngleResult]) -> anyhow::Result<()> {
    // Root locus.
    let mut locus = Vec::new();
    let mut crossings = Vec::new();
    for r in done {
        let names = branch_names(case, r);
        for b in 0..names.len() {
            locus.push(LocusBranch {
                label: format!("preset {} deg, {}", r.angle, names[b]),
                points: r
                    .points
                    .iter()
                    .map(|p| (p[b].eigenvalue.0, p[b].eigenvalue.1, p[b].reduced_velocity))
                    .collect(),
            });
        }
        for c in &r.crossings {
            crossings.push((0.0, c.point.flutter_frequency));
        }
    }
    plot::root_locus(
        &out.join("root_locus.png"),
        &format!(
            "Root locus of the linearised {} ({} elements), coloured by V",
            case.aero_model_label(),
            case.aero.elements
        ),
        &locus,
        &crossings,
        ("Re s / w_alpha", "Im s / w_alpha"),
    )?;
    Ok(())
}

/// `stability_damping.png`: damping and frequency of the branches against
/// V, with Theodorsen's p-k at preset angle 0.
fn draw_damping(
    out: &Path,
    case: &Case,
    done: &[AngleResult],
    rig: Option<&aeroflutter::rig::Rig>,
) -> anyhow::Result<()> {
    // V-g diagram of the UVLM, with Theodorsen's p-k.
    let mut damping_series = Vec::new();
    let mut frequency_series = Vec::new();
    for r in done {
        let names = branch_names(case, r);
        for b in 0..names.len() {
            let label = format!(
                "{}, preset {} deg, {}",
                case.aero_model_label(),
                r.angle,
                names[b]
            );
            damping_series.push(Series {
                label: label.clone(),
                points: r
                    .points
                    .iter()
                    .map(|p| (p[b].reduced_velocity, p[b].damping))
                    .collect(),
                style: crate::plot::Style::Line,
            });
            frequency_series.push(Series {
                label,
                points: r
                    .points
                    .iter()
                    .map(|p| (p[b].reduced_velocity, p[b].frequency))
                    .collect(),
                style: crate::plot::Style::Line,
            });
        }
    }
    // Every crossing of zero damping, onsets and restabilisations.
    let marks: Vec<(f64, f64, f64)> = done
        .iter()
        .flat_map(|r| r.crossings.iter())
        .map(|c| (c.point.flutter_speed, 0.0, c.point.flutter_frequency))
        .collect();
    if !marks.is_empty() {
        let label = "zero damping crossed (onset or restabilisation)".to_string();
        damping_series.push(Series {
            label: label.clone(),
            points: marks.iter().map(|m| (m.0, m.1)).collect(),
            style: crate::plot::Style::Cross,
        });
        frequency_series.push(Series {
            label,
            points: marks.iter().map(|m| (m.0, m.2)).collect(),
            style: crate::plot::Style::Cross,
        });
    }
    let all_speeds: Vec<f64> = {
        let mut v: Vec<f64> = done
            .iter()
            .flat_map(|r| r.points.iter().map(|p| p[0].reduced_velocity))
            .collect();
        v.sort_by(f64::total_cmp);
        v.dedup();
        v
    };
    // Theodorsen's p-k of the two-degree section (none drawn with a flap).
    if all_speeds.len() >= 2 && case.section.flap.is_none() {
        let modes = pk_track(&case.section, &all_speeds);
        // Named as the branches are: the mode nearer wbar at the lowest
        // speed is the plunge mode; drawn dashed and dotted apart.
        let plunge_first = plunge_first(
            case,
            modes.first().map(|m| (m[0].frequency, m[1].frequency)),
        );
        for m in 0..2 {
            let name = if (m == 0) == plunge_first {
                "plunge mode"
            } else {
                "pitch mode"
            };
            let style = if m == 0 {
                crate::plot::Style::Dashed
            } else {
                crate::plot::Style::Dotted
            };
            damping_series.push(Series {
                label: format!("Theodorsen p-k, preset 0, {name}"),
                points: all_speeds
                    .iter()
                    .zip(&modes)
                    .map(|(&v, ms)| (v, ms[m].damping))
                    .collect(),
                style,
            });
            frequency_series.push(Series {
                label: format!("Theodorsen p-k, preset 0, {name}"),
                points: all_speeds
                    .iter()
                    .zip(&modes)
                    .map(|(&v, ms)| (v, ms[m].frequency))
                    .collect(),
                style,
            });
        }
    }
    // The flutter speed of each angle, marked across both panels.
    for r in done {
        if let Some(f) = &r.flutter {
            for series in [&mut damping_series, &mut frequency_series] {
                series.push(Series {
                    label: format!("V_F = {:.4} (preset {} deg)", f.flutter_speed, r.angle),
                    points: vec![(f.flutter_speed, 0.0)],
                    style: crate::plot::Style::Vertical,
                });
            }
        }
    }
    let mut panels: Vec<Panel> = plot::vg_panels(damping_series, frequency_series)
        .into_iter()
        .collect();
    if !marks.is_empty() {
        panels.push(near_zero_panel(case, done, &marks));
    }
    // A rig's branches against its flow speed in m/s.
    let panels: Vec<Panel> = panels
        .into_iter()
        .map(|p| super::against_m_s(p, rig))
        .collect();
    plot::curves(
        &out.join("stability_damping.png"),
        &format!(
            "Damping and frequency of the structural branches ({} elements{})",
            case.aero.elements,
            super::structure_label(case)
        ),
        &panels,
    )?;
    Ok(())
}

/// The damping of each branch that crosses zero, around its crossings
/// (three speeds either side), where a small bubble of instability is
/// seen at its own scale.
fn near_zero_panel(case: &Case, done: &[AngleResult], marks: &[(f64, f64, f64)]) -> Panel {
    let mut series = Vec::new();
    for r in done {
        for b in 0..branch_names(case, r).len() {
            let at: Vec<f64> = r
                .crossings
                .iter()
                .filter(|c| c.point.branch == b)
                .map(|c| c.point.flutter_speed)
                .collect();
            let (Some(lo), Some(hi)) = (
                at.iter().copied().reduce(f64::min),
                at.iter().copied().reduce(f64::max),
            ) else {
                continue;
            };
            let speeds: Vec<f64> = r.points.iter().map(|p| p[b].reduced_velocity).collect();
            let first = speeds.iter().rposition(|&v| v <= lo).unwrap_or(0);
            let last = speeds
                .iter()
                .position(|&v| v >= hi)
                .unwrap_or(speeds.len() - 1);
            let (i, j) = (first.saturating_sub(3), (last + 3).min(speeds.len() - 1));
            series.push(Series {
                label: format!(
                    "{}, preset {} deg, {}",
                    case.aero_model_label(),
                    r.angle,
                    branch_names(case, r)[b]
                ),
                points: r.points[i..=j]
                    .iter()
                    .map(|p| (p[b].reduced_velocity, p[b].damping))
                    .collect(),
                style: crate::plot::Style::Line,
            });
        }
    }
    series.push(Series {
        label: "zero damping crossed".into(),
        points: marks.iter().map(|m| (m.0, m.1)).collect(),
        style: crate::plot::Style::Cross,
    });
    Panel {
        x_label: "reduced velocity V = U / (b w_alpha)".into(),
        y_label: "damping ratio zeta near its crossings".into(),
        series,
        legend_right: false,
    }
}

/// The summary on standard output.
fn print_summary(report: &StabilityReport, case: &Case, wall: f64, out: &Path) {
    let (done, classical, terms, options) = (
        &report.results,
        report.classical,
        &report.terms,
        &report.options,
    );
    let model = if !case.aero_info().discretised {
        super::aero_label(case)
    } else {
        let wavelengths = if options.wake_wavelengths > 0.0 {
            format!(" and {} wavelengths", options.wake_wavelengths)
        } else {
            String::new()
        };
        format!(
            "{} elements, wake at least {} chords{wavelengths}{}",
            case.aero.elements,
            options.wake_length,
            if options.far_wake { " + far wake" } else { "" }
        )
    };
    println!(
        "stability: {} preset angle{} in {wall:.2} s ({model})",
        done.len(),
        if done.len() == 1 { "" } else { "s" },
    );
    for (r, row) in done.iter().zip(&report.document.results) {
        match (&r.flutter, &row.error_bar) {
            (Some(f), Some(e)) => println!(
                "  preset {:>6.2} deg: V_F = {:.5}, w/w_alpha = {:.4}{}, mode |h/b|/|alpha| = {:.3} at {:.1} deg{}",
                r.angle,
                f.flutter_speed,
                f.flutter_frequency,
                aeroflutter::jobs::accuracy::summary(e),
                f.mode.plunge_over_pitch,
                f.mode.phase_deg,
                super::rig_flutter(row.si.as_ref())
            ),
            _ => println!(
                "  preset {:>6.2} deg: no flutter in the speed range",
                r.angle
            ),
        }
        let intervals = aeroflutter::jobs::stability::intervals::unstable_intervals(
            r.points.first(),
            &r.crossings,
            report.document.results.first().map_or(0.01, |d| {
                d.error_bar.as_ref().map_or(0.01, |e| e.error_tolerance)
            }),
        );
        if intervals.iter().any(|i| i.restabilisation_speed.is_some()) {
            let text: Vec<String> = intervals
                .iter()
                .map(|i| {
                    let end = |v: Option<f64>| v.map_or("..".to_string(), |v| format!("{v:.4}"));
                    format!(
                        "{} to {} (branch {})",
                        end(i.onset_speed),
                        end(i.restabilisation_speed),
                        i.branch
                    )
                })
                .collect();
            println!("    unstable from V = {}", text.join(", "));
        }
        if let Some(d) = r.divergence_speed {
            println!("    static divergence at V_D = {d:.5}");
        }
    }
    if let Some(c) = classical {
        println!(
            "  Theodorsen V-g (preset 0): V_F = {:.5}, w/w_alpha = {:.4}",
            c.reduced_velocity, c.frequency
        );
    }
    if let Some(t) = terms {
        println!("  preset-angle terms (V_F at 0, 6, 12 deg; share of the 0-12 rise; 6-12 rise):");
        for v in &t.variants {
            let f = |i: usize| {
                v.flutter_speeds
                    .get(i)
                    .map_or(f64::NAN, |p| p.flutter_speed)
            };
            println!(
                "    {:<26} {:.5} {:.5} {:.5}  {:>6.1} %  {:+.2} %",
                v.name,
                f(0),
                f(1),
                f(2),
                100.0 * v.share_0_12,
                v.rise_6_12_percent
            );
        }
        let b = &t.by_equilibrium_angle;
        println!(
            "  against the equilibrium angle at flutter: {:+.2} % from 0 to 6 deg, {:+.2} % from 6 to 12 deg",
            b.rise_0_6_percent.unwrap_or(f64::NAN),
            b.rise_6_12_percent.unwrap_or(f64::NAN)
        );
    }
    println!("  outputs in {}", out.display());
}
