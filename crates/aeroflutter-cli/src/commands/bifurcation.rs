//! `aeroflutter bifurcation`: limit-cycle measures along the speed, by
//! continuation up and down, for several preset angles (the paper's Figs.
//! 9-12), and the character of the Hopf bifurcation.

use super::{CommandError, CommonArgs, progress_counter};
use crate::config;
use crate::output::{self, Column};
use crate::plot::{self, Panel, Series};
use aeroflutter::Case;
use aeroflutter::analysis::lco::BranchPoint;
use aeroflutter::jobs::Hooks;
use aeroflutter::jobs::bifurcation::{BifurcationJob, BifurcationRequest, MAIN};
use aeroflutter::jobs::cycle_error::CycleErrorFields;
use aeroflutter::sweep::Direction;
use std::path::Path;

/// Sweep directions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Directions {
    /// Increasing speed.
    Up,
    /// Decreasing speed.
    Down,
    /// Both (reveals hysteresis).
    Both,
}

/// Arguments of `bifurcation`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub common: CommonArgs,
    /// Reduced velocities, `start:stop:step` or a list.
    #[arg(long, default_value = "2.0:2.25:0.01")]
    pub speeds: String,
    /// Preset angles in degrees.
    #[arg(long = "preset-angles", default_value = "0,2,4,6")]
    pub preset_angles: String,
    /// Continuation direction.
    #[arg(long, value_enum, default_value_t = Directions::Both)]
    pub direction: Directions,
    /// Far-wake truncation in chords (0 keeps every vortex); default: the
    /// case's `aero.wake_length`, or 60 chords if that is 0.
    #[arg(long = "wake-length", value_name = "CHORDS")]
    pub wake_length: Option<f64>,
    /// Travel (semichords) at the static equilibrium before each branch starts.
    #[arg(long = "hold-semichords", default_value_t = 40.0)]
    pub hold_semichords: f64,
    /// Skip the flutter search (to 1e-3) set beside the Hopf estimate.
    #[arg(long = "no-flutter")]
    pub no_flutter: bool,
}

/// Runs every branch in parallel and writes `bifurcation.json`,
/// `bifurcation.csv` and the figures.
pub fn run(args: &Args) -> Result<(), CommandError> {
    let resolved = super::load_case(args.common.case.as_deref(), &args.common.set)?;
    let speeds = super::lists::parse_speeds(&args.speeds, &resolved.file)?;
    let angles = super::lists::parse_list("--preset-angles", &args.preset_angles)
        .map_err(config::InputError::from)?;
    let request = BifurcationRequest {
        speeds: speeds.clone(),
        preset_angles: angles.clone(),
        directions: match args.direction {
            Directions::Up => vec![Direction::Up],
            Directions::Down => vec![Direction::Down],
            Directions::Both => vec![Direction::Up, Direction::Down],
        },
        wake_length: args.wake_length,
        hold_semichords: args.hold_semichords,
        flutter_search: !args.no_flutter,
    };
    let job = BifurcationJob::new(
        &resolved,
        &request,
        [
            "--speeds",
            "--preset-angles",
            "--wake-length",
            "--hold-semichords",
        ],
    )?;
    for w in &job.warnings {
        super::warn(w);
    }
    let out = &args.common.out;
    super::create_out(out)?;
    let bar = progress_counter(
        job.points() as u64,
        args.common.quiet,
        "bifurcation",
        "points",
    );
    let started = std::time::Instant::now();
    super::stop_on_interrupt();
    let report = job.run(Hooks {
        progress: &super::BarProgress(bar.clone()),
        store: Some(&crate::cache::FileStore(out)),
    });
    bar.finish_and_clear();
    if let Some(e) = super::interrupted(
        "bifurcation",
        &format!(
            "{} finished points kept in {} ({} of them on branches not yet finished); \
             rerun the same command to continue from them",
            report.rows.len() + report.kept_points,
            out.join("cases").display(),
            report.kept_points
        ),
    ) {
        return Err(e);
    }
    let wall = started.elapsed().as_secs_f64();
    let base = job.case();
    let (rows, hopf, failures) = (&report.rows, &report.hopf, &report.failures);
    output::write_json(&out.join("bifurcation.json"), &report.document)?;
    for w in [&report.warning, &report.error_warning]
        .into_iter()
        .flatten()
    {
        super::warn(w);
    }
    let errors: Vec<&CycleErrorFields> =
        report.document.results.iter().map(|r| &r.errors).collect();
    write_csv(out, rows, base, &report.document.inputs, &errors)?;
    draw(
        out,
        base,
        (rows, &errors),
        hopf,
        (&angles, &speeds, &request.directions),
        aeroflutter::config::rig_of(&report.document.inputs).as_ref(),
    )?;
    if !args.common.quiet {
        println!(
            "bifurcation: {} in {wall:.1} s",
            super::count(rows.len(), "point on", "points on")
                + " "
                + &super::count(job.branches(), "branch", "branches")
        );
        for h in hopf {
            let num = |v: Option<f64>| v.map_or("n/a".into(), |x| format!("{x:.4}"));
            let unsettled = if h.unsettled_points > 0 {
                format!(
                    "; {} point{} not settled (hollow in the figures, left out of the character)",
                    h.unsettled_points,
                    if h.unsettled_points == 1 { "" } else { "s" }
                )
            } else {
                String::new()
            };
            println!(
                "  preset {:?} deg: {}, eq. (20) onset {}, flutter search {}{unsettled}",
                h.preset_angle_deg,
                h.character,
                num(h.onset_equation_20),
                num(h.flutter_speed_search)
            );
        }
        if report.reused > 0 {
            println!(
                "  {} of {} reused from {} (branches of an earlier run; delete it to recompute)",
                report.reused,
                super::count(rows.len(), "point", "points"),
                out.join("cases").display()
            );
        }
        println!("  outputs in {}", out.display());
    }
    if !failures.is_empty() {
        return Err(CommandError::Runtime(anyhow::anyhow!(
            "{} branches failed: {}",
            failures.len(),
            aeroflutter::jobs::Failure::join(failures)
        )));
    }
    Ok(())
}

/// The branches' points, with the preset angle in degrees and the direction.
type Points = [(f64, Direction, BranchPoint)];

/// `bifurcation.csv`: one row per point of the sweep of `base` (case
/// file `file`; frequencies over the point's own `w_alpha`, a rig's in Hz).
fn write_csv(
    out: &Path,
    rows: &Points,
    base: &Case,
    file: &aeroflutter::config::CaseFile,
    errors: &[&CycleErrorFields],
) -> anyhow::Result<()> {
    let semichord = base.semichord();
    // CSV: one row per point.
    let f = |g: &dyn Fn(&(f64, Direction, BranchPoint)) -> f64| {
        rows.iter().map(g).collect::<Vec<f64>>()
    };
    let mut cols: Vec<(String, Vec<f64>)> = vec![
        ("preset_angle_deg".into(), f(&|r| r.0)),
        ("reduced_velocity".into(), f(&|r| r.2.parameter)),
        (
            "frequency".into(),
            f(&|r| r.2.cycle.frequency / base.pitch_frequency_at(r.2.parameter)),
        ),
    ];
    for (i, name, _) in MAIN {
        cols.push((
            format!("{name}_amplitude"),
            f(&|r| r.2.cycle.measures[i].amplitude),
        ));
        cols.push((format!("{name}_mean"), f(&|r| r.2.cycle.measures[i].mean)));
        cols.push((format!("{name}_rms"), f(&|r| r.2.cycle.measures[i].rms)));
    }
    // The plunge in semichords too (h above is in element lengths).
    cols.push((
        "h_over_b_amplitude".into(),
        f(&|r| r.2.cycle.measures[0].amplitude / semichord),
    ));
    cols.push((
        "h_over_b_mean".into(),
        f(&|r| r.2.cycle.measures[0].mean / semichord),
    ));
    cols.push((
        "h_over_b_rms".into(),
        f(&|r| r.2.cycle.measures[0].rms / semichord),
    ));
    // A free flap's deflection and hinge moment.
    if base.section.flap.is_some() {
        let flap = |g: &dyn Fn(&[aeroflutter::analysis::lco::Measures; 3]) -> f64| {
            f(&|r| r.2.cycle.flap_measures.as_ref().map_or(f64::NAN, g))
        };
        cols.push(("beta_amplitude".into(), flap(&|m| m[0].amplitude)));
        cols.push((
            "beta_amplitude_deg".into(),
            flap(&|m| m[0].amplitude.to_degrees()),
        ));
        cols.push(("beta_mean".into(), flap(&|m| m[0].mean)));
        cols.push(("beta_rms".into(), flap(&|m| m[0].rms)));
        cols.push(("ch_amplitude".into(), flap(&|m| m[2].amplitude)));
        cols.push(("ch_mean".into(), flap(&|m| m[2].mean)));
    }
    // The error bars (NaN: no estimate).
    let e = |g: &dyn Fn(&CycleErrorFields) -> Option<f64>| {
        errors
            .iter()
            .map(|x| g(x).unwrap_or(f64::NAN))
            .collect::<Vec<f64>>()
    };
    cols.push((
        "amplitude_error_discretisation".into(),
        e(&|x| x.amplitude_error_discretisation),
    ));
    cols.push((
        "frequency_error_discretisation".into(),
        e(&|x| x.frequency_error_discretisation),
    ));
    cols.push((
        "amplitude_uncertainty".into(),
        e(&|x| x.amplitude_uncertainty),
    ));
    cols.push((
        "amplitude_settling_error".into(),
        f(&|r| r.2.cycle.amplitude_error * r.2.cycle.measures[1].amplitude),
    ));
    let reliable: Vec<i64> = errors
        .iter()
        .map(|x| i64::from(x.error_estimate_reliable))
        .collect();
    let dir: Vec<i64> = rows
        .iter()
        .map(|r| i64::from(r.1 == Direction::Up))
        .collect();
    let settled: Vec<i64> = rows.iter().map(|r| i64::from(r.2.cycle.settled)).collect();
    let direction: Vec<&'static str> = rows
        .iter()
        .map(|r| if r.1 == Direction::Up { "up" } else { "down" })
        .collect();
    let mut table: Vec<(&str, Column<'_>)> = vec![
        ("direction", Column::Text(direction)),
        ("direction_up", Column::Int(dir)),
        ("settled", Column::Int(settled)),
        ("error_estimate_reliable", Column::Int(reliable)),
    ];
    for (n, c) in &cols {
        table.push((n.as_str(), Column::Float(c)));
    }
    // A rig's points in m/s, mm, degrees and Hz too.
    let si = aeroflutter::config::rig_of(file).map(|rig| {
        [
            ("speed_m_s", f(&|r| rig.speed_m_s(r.2.parameter))),
            (
                "plunge_amplitude_mm",
                f(&|r| rig.length_mm(r.2.cycle.measures[0].amplitude / semichord)),
            ),
            (
                "pitch_amplitude_deg",
                f(&|r| r.2.cycle.measures[1].amplitude.to_degrees()),
            ),
            (
                "frequency_hz",
                f(&|r| {
                    rig.frequency_hz(r.2.cycle.frequency / base.pitch_frequency_at(r.2.parameter))
                }),
            ),
        ]
    });
    for (n, c) in si.iter().flatten() {
        table.push((n, Column::Float(c)));
    }
    output::write_atomic(&out.join("bifurcation.csv"), &output::csv(&table))?;
    Ok(())
}

/// The index that stands for a free flap's deflection among the measures
/// the figures draw (past the observations' six).
const FLAP: usize = 6;

/// The figures: amplitude, static position and RMS against V (the paper's
/// Figs. 9, 11, 12; with a free flap a panel of its deflection too) and the
/// amplitude against the preset angle (Fig. 10).
fn draw(
    out: &Path,
    base: &Case,
    (rows, errors): (&Points, &[&CycleErrorFields]),
    hopf: &[aeroflutter::jobs::bifurcation::HopfRow],
    (angles, speeds, directions): (&[f64], &[f64], &[Direction]),
    rig: Option<&aeroflutter::rig::Rig>,
) -> anyhow::Result<()> {
    // Figures: amplitude, static position and RMS against V (Figs. 9, 11, 12),
    // amplitude against preset angle (Fig. 10).
    let against_speed = |measure: &dyn Fn(&BranchPoint, usize) -> f64,
                         i: usize,
                         label: &str,
                         bars: bool|
     -> Panel {
        let mut series = Vec::new();
        for &a in angles {
            for &d in directions {
                let mut pts: Vec<(f64, f64)> = rows
                    .iter()
                    .filter(|r| r.0 == a && r.1 == d)
                    .map(|r| (r.2.parameter, measure(&r.2, i)))
                    .collect();
                pts.sort_by(|p, q| p.0.total_cmp(&q.0));
                series.push(Series {
                    label: format!(
                        "{a} deg, {}",
                        if d == Direction::Up { "up" } else { "down" }
                    ),
                    points: pts,
                    style: crate::plot::Style::Line,
                });
            }
        }
        series.extend(unsettled_series(rows, angles, &|p| measure(p, i)));
        // The pitch amplitude's error bars (its whole uncertainty).
        if bars && i == 1 {
            let points = crate::plot::error_bars(rows.iter().zip(errors).filter_map(|(r, e)| {
                let u = e.amplitude_uncertainty?;
                Some((r.2.parameter, measure(&r.2, i), u))
            }));
            if !points.is_empty() {
                series.push(Series {
                    label: "discretisation and settling error".into(),
                    points,
                    style: crate::plot::Style::ErrorBars,
                });
            }
        }
        // Each angle's flutter speed (the search's), where the cycles
        // are born.
        for h in hopf {
            if let Some(v) = h.flutter_speed_search {
                series.push(Series {
                    label: format!("V_F = {v:.4} ({} deg)", h.preset_angle_deg),
                    points: vec![(v, 0.0)],
                    style: crate::plot::Style::Vertical,
                });
            }
        }
        super::against_m_s(
            Panel {
                x_label: "reduced velocity V".into(),
                y_label: label.into(),
                series,
                legend_right: false,
            },
            rig,
        )
    };
    let title = |what: &str| format!("{what}, {}", super::aero_label(base));
    // The plunge in semichords (h / b), as every figure draws it.
    let b = base.semichord();
    let per = |i: usize| if i == 0 { 1.0 / b } else { 1.0 };
    // Index FLAP (past the observations) is a free flap's deflection.
    let of = |p: &BranchPoint, i: usize| match (i, p.cycle.flap_measures) {
        (FLAP, Some(f)) => f[0],
        (FLAP, None) => aeroflutter::analysis::lco::Measures {
            amplitude: f64::NAN,
            mean: f64::NAN,
            rms: f64::NAN,
            peaks_per_period: f64::NAN,
        },
        _ => p.cycle.measures[i],
    };
    let dynamic = |p: &BranchPoint, i: usize| {
        if p.cycle.at_rest {
            0.0
        } else {
            of(p, i).amplitude * per(i)
        }
    };
    let stat = |p: &BranchPoint, i: usize| of(p, i).mean * per(i);
    let rms = |p: &BranchPoint, i: usize| of(p, i).rms * per(i);
    // The quantities drawn: the section's, and a free flap's.
    let quantities: Vec<(usize, &str, &str)> = MAIN
        .iter()
        .copied()
        .chain(
            base.section
                .flap
                .is_some()
                .then_some((FLAP, "beta", " [rad]")),
        )
        .collect();
    for (file, what, short, m) in [
        (
            "bifurcation_amplitude.png",
            "Dynamic amplitudes (half peak-to-peak)",
            "amplitude",
            &dynamic as &dyn Fn(&BranchPoint, usize) -> f64,
        ),
        (
            "bifurcation_static.png",
            "Static positions (means)",
            "mean",
            &stat,
        ),
        ("bifurcation_rms.png", "RMS values", "RMS", &rms),
    ] {
        let panels: Vec<Panel> = quantities
            .iter()
            .map(|&(i, name, unit)| {
                against_speed(
                    m,
                    i,
                    &format!("{short} of {}", labelled(name, unit)),
                    short == "amplitude",
                )
            })
            .collect();
        plot::curves(&out.join(file), &title(what), &panels)?;
    }
    let vs_angle: Vec<Panel> = MAIN
        .iter()
        .map(|&(i, name, label)| {
            let mut series = Vec::new();
            let shown: Vec<f64> = speeds
                .iter()
                .copied()
                .step_by((speeds.len() / 6).max(1))
                .collect();
            // The speeds at rest at every angle draw one line at zero:
            // one entry for them all (each its own would hide the others).
            let mut resting: Vec<f64> = Vec::new();
            let mut rest_line = Vec::new();
            for &v in &shown {
                let mut pts: Vec<(f64, f64)> = rows
                    .iter()
                    .filter(|r| r.1 == directions[0] && (r.2.parameter - v).abs() < 1e-9)
                    .map(|r| (r.0, dynamic(&r.2, i)))
                    .collect();
                pts.sort_by(|p, q| p.0.total_cmp(&q.0));
                if !pts.is_empty() && pts.iter().all(|p| p.1 == 0.0) {
                    resting.push(v);
                    rest_line = pts;
                    continue;
                }
                series.push(Series {
                    label: format!("V = {v}"),
                    points: pts,
                    style: crate::plot::Style::Line,
                });
            }
            if !resting.is_empty() {
                let list: Vec<String> = resting.iter().map(ToString::to_string).collect();
                series.insert(
                    0,
                    Series {
                        label: format!("V = {}: at rest", list.join(", ")),
                        points: rest_line,
                        style: crate::plot::Style::Line,
                    },
                );
            }
            Panel {
                x_label: "preset angle [deg]".into(),
                y_label: format!("amplitude of {}", labelled(name, label)),
                series,
                legend_right: true,
            }
        })
        .collect();
    // Against the preset angle only with two angles or more (one would
    // be a column of dots).
    if angles.len() >= 2 {
        plot::curves(
            &out.join("amplitude_vs_preset_angle.png"),
            &title("Dynamic amplitudes against preset angle"),
            &vs_angle,
        )?;
    }
    Ok(())
}

/// A main quantity's symbol and unit as the figures label it: the plunge
/// as `h / b` in semichords.
fn labelled(name: &str, unit: &str) -> String {
    if name == "h" {
        format!("{} / b [semichords]", plot::symbol(name))
    } else {
        format!("{}{unit}", plot::symbol(name))
    }
}

/// The points of `rows` at `angles` that did not settle, as hollow markers
/// of `measure` against V (`None` when every point settled).
fn unsettled_series(
    rows: &Points,
    angles: &[f64],
    measure: &dyn Fn(&BranchPoint) -> f64,
) -> Option<Series> {
    let points: Vec<(f64, f64)> = rows
        .iter()
        .filter(|r| angles.contains(&r.0) && !r.2.cycle.settled)
        .map(|r| (r.2.parameter, measure(&r.2)))
        .collect();
    (!points.is_empty()).then(|| Series {
        label: "not settled to lco.tolerance (hollow)".into(),
        points,
        style: crate::plot::Style::Hollow,
    })
}
