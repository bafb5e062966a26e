//! `aeroflutter lco`: one limit cycle in detail: measures, time series,
//! phase portraits, spectra, the wake over one cycle and an animation.

use super::{CommandError, CommonArgs};
use crate::output::{self, Column};
use crate::plot::{self, Panel, Series};
use aeroflutter::Case;
use aeroflutter::analysis::character::Character;
use aeroflutter::analysis::lco::{FLAP_QUANTITIES, LimitCycle, QUANTITIES};
use aeroflutter::jobs::Hooks;
use aeroflutter::jobs::lco::{LcoJob, LcoReport, MAIN};
use std::path::Path;

/// Arguments of `lco`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub common: CommonArgs,
    /// Far-wake truncation in chords (0 keeps every vortex); default: the
    /// case's `aero.wake_length`, or 60 chords if that is 0.
    #[arg(long = "wake-length", value_name = "CHORDS")]
    pub wake_length: Option<f64>,
    /// Travel (semichords) at the static equilibrium before release.
    #[arg(long = "hold-semichords", default_value_t = 40.0)]
    pub hold_semichords: f64,
}

/// Runs the case to its limit cycle and writes `lco.json`, `lco.csv`,
/// `lco_time.png`, `lco_phase.png`, `lco_spectrum.png`, `wake_cycle.png`
/// and `wake.gif`.
pub fn run(args: &Args) -> Result<(), CommandError> {
    let resolved = super::load_case(args.common.case.as_deref(), &args.common.set)?;
    let job = LcoJob::new(
        &resolved,
        args.wake_length,
        args.hold_semichords,
        ("--wake-length", "--hold-semichords"),
    )?;
    for w in &job.warnings {
        super::warn(w);
    }
    let case = &job.case;
    let out = &args.common.out;
    super::create_out(out)?;
    let started = std::time::Instant::now();
    let spinner = super::progress_counter(1, args.common.quiet, "lco", "runs");
    spinner.enable_steady_tick(std::time::Duration::from_millis(500));
    super::stop_on_interrupt();
    let mut record = Vec::new();
    let report = job.run_into(
        Hooks {
            progress: &super::BarProgress(spinner.clone()),
            store: None,
        },
        &mut record,
    );
    spinner.finish_and_clear();
    if let Some(e) = super::interrupted(
        "lco",
        "nothing kept (one limit cycle is one run; a rerun starts it again)",
    ) {
        return Err(e);
    }
    let report = match report {
        Ok(r) => r,
        Err(e) => return Err(keep_failed_run(out, &job, &record, &e)),
    };
    let LcoReport {
        cycle,
        frequency,
        section,
        character,
        snapshots,
        frames,
        document,
        warning,
        error_warning,
    } = &report;
    for w in [warning, error_warning].into_iter().flatten() {
        super::warn(w);
    }
    let frequency = *frequency;
    output::write_json(&out.join("lco.json"), document)?;
    let win = &cycle.window;
    let t: Vec<f64> = win.iter().map(|o| o.time).collect();
    let col = |i: usize| win.iter().map(|o| o.values[i]).collect::<Vec<f64>>();
    let cols: Vec<Vec<f64>> = (0..6).map(col).collect();
    // A free flap's columns after the section's.
    let flap: Vec<Vec<f64>> = match cycle.flap_measures {
        Some(_) => (0..3)
            .map(|q| win.iter().map(|o| o.flap[q]).collect())
            .collect(),
        None => Vec::new(),
    };
    let extra: Vec<(&str, &[f64])> = FLAP_QUANTITIES
        .iter()
        .zip(&flap)
        .map(|(name, c)| (*name, c.as_slice()))
        .collect();
    write_tables(out, &t, &cols, section, case.semichord(), &extra)?;
    let title = title_of(case, cycle, frequency);
    draw_time(out, case, &title, &t, &cols)?;
    draw_phase(out, &title, &cols, case.semichord())?;
    draw_spectrum(out, case, cycle, &title, &cols)?;
    draw_poincare(out, case, cycle, character, section, &cols)?;
    // A model without a wake (the Wagner model) has none to show.
    if case.aero_info().has_wake {
        let figs: Vec<_> = snapshots.iter().map(super::wake_figure).collect();
        plot::wake_snapshots(
            &out.join("wake_cycle.png"),
            &format!("Wake over one cycle; {title}"),
            &figs,
            10.0,
        )?;
        let gif: Vec<_> = frames.iter().map(super::wake_figure).collect();
        plot::wake_gif(&out.join("wake.gif"), &gif, 10.0, 120)?;
    }
    if !args.common.quiet {
        print_summary(
            cycle,
            case.semichord(),
            character,
            frequency,
            started.elapsed().as_secs_f64(),
            (out, report.document.harvester.as_ref()),
            &report.document.errors,
        );
        if let Some(f) = &report.document.flap {
            println!(
                "  flap: amplitude {:.4} deg about {:+.4} deg, hinge moment amplitude {:.3e}",
                f.amplitude_deg, f.mean_deg, f.hinge_moment_amplitude
            );
        }
        if let Some(si) = &report.document.si {
            println!(
                "  on the rig at {:.3} m/s: frequency {:.4} Hz; plunge amplitude {:.3} mm; pitch \
                 amplitude {:.3} deg, from {:+.3} to {:+.3} deg",
                si.speed_m_s,
                si.frequency_hz,
                si.plunge_amplitude_mm,
                si.pitch_amplitude_deg,
                si.alpha_min_deg,
                si.alpha_max_deg
            );
        }
    }
    Ok(())
}

/// What a run that failed computed: `lco_history.csv` (every step of the
/// free run until the failure, the columns of `lco.csv`) and `lco.json`
/// with `"status": "failed"`, the message and the inputs; the error to
/// return names them.
fn keep_failed_run(
    out: &Path,
    job: &LcoJob,
    record: &[aeroflutter::analysis::lco::Observation],
    error: &aeroflutter::SimulationError,
) -> CommandError {
    let b = job.case.semichord();
    let t: Vec<f64> = record.iter().map(|o| o.time).collect();
    let cols: Vec<Vec<f64>> = (0..QUANTITIES.len())
        .map(|q| record.iter().map(|o| o.values[q]).collect())
        .collect();
    let lesp: Vec<f64> = record.iter().map(|o| o.lesp).collect();
    let table = observations_csv(&t, &cols, b, &[("lesp", &lesp)]);
    let written = output::write_atomic(&out.join("lco_history.csv"), &table).and_then(|()| {
        output::write_json(
            &out.join("lco.json"),
            &serde_json::json!({
                "status": "failed",
                "settled": false,
                "message": error.to_string(),
                "steps_recorded": record.len(),
                "inputs": job.resolved_file(),
            }),
        )
    });
    let kept = match written {
        Ok(()) => format!(
            "; the {} steps run before it are kept in {} (and the failure in lco.json)",
            record.len(),
            out.join("lco_history.csv").display()
        ),
        Err(w) => format!("; what it computed could not be written: {w}"),
    };
    CommandError::Runtime(anyhow::anyhow!("lco: {error}{kept}"))
}

/// A CSV of observations at times `t`: `time`, the quantities `cols` (in
/// the order of [`QUANTITIES`]), `s` and `h_over_b` (semichord `b`, in
/// element lengths), then the `extra` columns.
fn observations_csv(t: &[f64], cols: &[Vec<f64>], b: f64, extra: &[(&str, &[f64])]) -> Vec<u8> {
    let s: Vec<f64> = t.iter().map(|t| t / b).collect();
    let h_over_b: Vec<f64> = cols[0].iter().map(|h| h / b).collect();
    let mut table = vec![("time", Column::Float(t))];
    for (i, name) in QUANTITIES.iter().enumerate() {
        table.push((name, Column::Float(&cols[i])));
    }
    table.push(("s", Column::Float(&s)));
    table.push(("h_over_b", Column::Float(&h_over_b)));
    for &(name, c) in extra {
        table.push((name, Column::Float(c)));
    }
    output::csv(&table)
}

/// `lco.csv` (the measured cycles: the lattice's `time` and `h`, and the
/// same in semichords, `s` and `h_over_b`, then the `extra` columns: a
/// free flap's `beta`, `beta_dot` and `ch`) and `poincare.csv`.
fn write_tables(
    out: &Path,
    t: &[f64],
    cols: &[Vec<f64>],
    section: &[(f64, f64)],
    b: f64,
    extra: &[(&str, &[f64])],
) -> anyhow::Result<()> {
    output::write_atomic(&out.join("lco.csv"), &observations_csv(t, cols, b, extra))?;
    let (pa, pd): (Vec<f64>, Vec<f64>) = section.iter().copied().unzip();
    output::write_atomic(
        &out.join("poincare.csv"),
        &output::csv(&[
            ("alpha", Column::Float(&pa)),
            ("alpha_dot", Column::Float(&pd)),
        ]),
    )?;
    Ok(())
}

/// The figures' title: speed, angle, elements and what the cycle is.
fn title_of(case: &Case, cycle: &LimitCycle, frequency: f64) -> String {
    format!(
        "V = {}, preset angle {} deg, {} elements{}: {}",
        case.reduced_velocity,
        super::degrees(case.preset_angle),
        case.aero.elements,
        super::structure_label(case),
        if cycle.at_rest {
            "at rest".to_string()
        } else if cycle.settled {
            format!("limit cycle, w = {frequency:.4} w_alpha")
        } else {
            "not settled".to_string()
        }
    )
}

/// `lco_time.png`: the measured cycles against the distance travelled.
fn draw_time(
    out: &Path,
    case: &Case,
    title: &str,
    t: &[f64],
    cols: &[Vec<f64>],
) -> anyhow::Result<()> {
    let b = case.semichord();
    let s_axis: Vec<f64> = t.iter().map(|t| t / b).collect();
    let h_over_b: Vec<f64> = cols[0].iter().map(|h| h / b).collect();
    plot::time_series(
        &out.join("lco_time.png"),
        title,
        &s_axis,
        "semichords travelled s = U t / b",
        &[
            ("plunge h / b", &h_over_b),
            ("pitch alpha [rad]", &cols[1]),
            ("lift coefficient c_l", &cols[4]),
            ("moment coefficient c_m", &cols[5]),
        ],
    )?;
    Ok(())
}

/// `lco_phase.png`: four phase portraits (the plunge as `h / b`, its rate
/// in `U`, with `b` the semichord in element lengths).
fn draw_phase(out: &Path, title: &str, cols: &[Vec<f64>], b: f64) -> anyhow::Result<()> {
    let mut cols = cols.to_vec();
    for h in &mut cols[0] {
        *h /= b;
    }
    let cols = &cols;
    let portrait = |x: usize, y: usize, xl: &str, yl: &str| Panel {
        x_label: xl.into(),
        y_label: yl.into(),
        series: vec![Series {
            label: format!(
                "{} against {}",
                plot::symbol(QUANTITIES[y]),
                plot::symbol(QUANTITIES[x])
            ),
            points: cols[x]
                .iter()
                .copied()
                .zip(cols[y].iter().copied())
                .collect(),
            style: crate::plot::Style::Line,
        }],
        legend_right: true,
    };
    plot::curves(
        &out.join("lco_phase.png"),
        &format!("Phase portraits; {title}"),
        &[
            portrait(1, 3, "alpha [rad]", "alpha_dot [rad per l/U]"),
            portrait(0, 2, "plunge h / b [semichords]", "plunge rate h_dot / U"),
            portrait(1, 4, "alpha [rad]", "lift coefficient c_l"),
            portrait(1, 5, "alpha [rad]", "moment coefficient c_m"),
        ],
    )?;
    Ok(())
}

/// `lco_spectrum.png`: the amplitude spectra of the main quantities.
fn draw_spectrum(
    out: &Path,
    case: &Case,
    cycle: &LimitCycle,
    title: &str,
    cols: &[Vec<f64>],
) -> anyhow::Result<()> {
    let w_alpha = case.pitch_frequency();
    let spectrum_panel = |i: usize, name: &str| {
        let (f, a) =
            aeroflutter::analysis::spectrum::amplitude_spectrum(&cols[i], case.aero.time_step);
        // The plunge in semichords, as everywhere a user reads it.
        let per = if i == 0 { 1.0 / case.semichord() } else { 1.0 };
        let a: Vec<f64> = a.iter().map(|a| a * per).collect();
        Panel {
            x_label: "frequency w / w_alpha".into(),
            y_label: format!("log10 of the amplitude of {name}"),
            series: vec![Series {
                label: format!(
                    "{name}, peaks at {}",
                    cycle.spectral_peaks[i]
                        .iter()
                        .take(3)
                        .map(|p| format!("{:.3}", p.frequency / w_alpha))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
                points: f
                    .iter()
                    .zip(&a)
                    .map(|(f, a)| (f / w_alpha, a.max(1e-300).log10()))
                    .filter(|p| p.0 <= 5.0)
                    .collect(),
                style: crate::plot::Style::Line,
            }],
            legend_right: true,
        }
    };
    plot::curves(
        &out.join("lco_spectrum.png"),
        &format!("Spectra; {title}"),
        &[
            spectrum_panel(0, "h / b"),
            spectrum_panel(1, "alpha"),
            spectrum_panel(4, "c_l"),
            spectrum_panel(5, "c_m"),
        ],
    )?;
    Ok(())
}

/// `poincare.png`: the section over the pitch phase portrait.
fn draw_poincare(
    out: &Path,
    case: &Case,
    cycle: &LimitCycle,
    character: &Character,
    section: &[(f64, f64)],
    cols: &[Vec<f64>],
) -> anyhow::Result<()> {
    let trace: Vec<(f64, f64)> = cols[1]
        .iter()
        .copied()
        .zip(cols[3].iter().copied())
        .collect();
    plot::scatter(
        &out.join("poincare.png"),
        &format!(
            "Poincaré section (h_dot = 0, upward): {}; V = {}, {} deg",
            if cycle.at_rest {
                "at rest".to_string()
            } else {
                character.kind.name()
            },
            case.reduced_velocity,
            super::degrees(case.preset_angle)
        ),
        ("alpha [rad]", "alpha_dot [rad per l/U]"),
        section,
        &trace,
    )?;
    Ok(())
}

/// The summary on standard output.
fn print_summary(
    cycle: &LimitCycle,
    semichord: f64,
    character: &Character,
    frequency: f64,
    seconds: f64,
    (out, harvest): (&Path, Option<&aeroflutter::jobs::harvest::HarvestMeasures>),
    errors: &aeroflutter::jobs::cycle_error::CycleErrorFields,
) {
    println!(
        "lco: {} after {} steps ({:.1} s); frequency {frequency:.4} w_alpha; {}",
        if cycle.at_rest {
            "at rest"
        } else if cycle.settled {
            "settled"
        } else {
            "NOT settled (step cap reached)"
        },
        cycle.steps,
        seconds,
        if cycle.at_rest {
            "no cycle".to_string()
        } else {
            character.kind.name()
        }
    );
    for (i, name) in MAIN {
        let m = cycle.measures[i];
        // The plunge in semichords (h / b), as in lco.json's h_over_b.
        let (name, per) = if name == "h" {
            ("h/b", 1.0 / semichord)
        } else {
            (name, 1.0)
        };
        println!(
            "  {name:>5}: amplitude {:.5e}  mean {:.5e}  rms {:.5e}  peaks/period {:.2}",
            m.amplitude * per,
            m.mean * per,
            m.rms * per,
            m.peaks_per_period
        );
    }
    if !cycle.at_rest {
        let predicted = cycle
            .predicted_amplitude
            .map_or(String::new(), |p| format!(", approaching {p:.5e}"));
        println!(
            "  pitch amplitude estimated {:.2} % off{predicted}; drift {:+.2e} per cycle",
            100.0 * cycle.amplitude_error,
            cycle.amplitude_drift
        );
        println!("{}", error_lines(cycle, frequency, errors));
        println!(
            "  character: {} ({})",
            character.kind.name(),
            character.reason
        );
    }
    if let Some(m) = harvest {
        println!(
            "{}",
            super::harvest::measures_line(m, "the measured cycles")
        );
    }
    println!("  outputs in {}", out.display());
}

/// The cycle's headline with its error bars: `alpha amplitude 0.4082 +-
/// 0.0011 rad` and the frequency's, then what the bars are made of.
fn error_lines(
    cycle: &LimitCycle,
    frequency: f64,
    errors: &aeroflutter::jobs::cycle_error::CycleErrorFields,
) -> String {
    let bar = &errors.error_bar;
    if let Some(reason) = &bar.not_computed {
        return format!(
            "  alpha amplitude {:.4} rad, frequency {frequency:.4} w_alpha: no discretisation \
             error bar ({reason})",
            cycle.measures[1].amplitude
        );
    }
    let flag = |reliable: bool| if reliable { "" } else { " (not reliable)" };
    let frequency_text = match errors.frequency_uncertainty {
        Some(e) => format!(
            "{frequency:.4} +- {} w_alpha{}",
            short(e),
            flag(errors.frequency_error_reliable)
        ),
        None => format!("{frequency:.4} w_alpha (no discretisation error estimate)"),
    };
    let levels: Vec<String> = bar.levels.iter().map(|l| l.elements.to_string()).collect();
    let rule = &bar.far_wake_rule;
    let (relative, floor) = (
        rule.estimated_relative_effect.unwrap_or(0.0),
        rule.estimated_amplitude_effect_floor_rad.unwrap_or(0.0),
    );
    let far = bar.far_wake.map_or(String::new(), |w| {
        format!(
            "; the far wake cut at {:.0} chords moves it by {:+.1e} rad (at {} elements)",
            w.wake_length_chords, w.amplitude_change, w.elements
        )
    }) + &if relative > 0.0 {
        format!(
            "; the amalgamated far wake's effect ({relative:.0e} of it, at least {floor:.0e} rad) \
             is in the bar"
        )
    } else {
        String::new()
    };
    format!(
        "  alpha amplitude {:.4}{}; frequency {frequency_text}\n  (discretisation from {} \
         elements: {}; amplitude's {}{far})",
        cycle.measures[1].amplitude,
        match errors.amplitude_uncertainty {
            Some(u) => format!(
                " +- {} rad{}",
                short(u),
                flag(errors.amplitude_error_reliable)
            ),
            None => " rad (no discretisation error estimate)".into(),
        },
        levels.join(", "),
        bar.amplitude.kind.name().replace('_', " "),
        bar.amplitude
            .error
            .map_or("none".to_string(), |e| format!("{e:.1e} rad")),
    )
}

/// An error bar in four decimals, or two significant digits below 1e-3.
fn short(x: f64) -> String {
    if x >= 1e-3 || x == 0.0 {
        format!("{x:.4}")
    } else {
        format!("{x:.1e}")
    }
}
