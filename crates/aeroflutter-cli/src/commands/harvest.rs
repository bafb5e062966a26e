//! `aeroflutter harvest`: a piezoelectric harvester's cut-in (flutter)
//! speed against its load, and the mean power of the settled limit cycles
//! over a grid of speeds and loads.

use super::{CommandError, CommonArgs, progress_counter};
use crate::config;
use crate::output::{self, Column};
use crate::plot::{self, Panel, Series, Style};
use aeroflutter::jobs::Hooks;
use aeroflutter::jobs::harvest::{HarvestDocument, HarvestJob};

/// Arguments of `harvest`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub common: CommonArgs,
    /// Reduced velocities of the power map, `start:stop:step` or a list
    /// (default: 1.05, 1.1, 1.2, 1.35 and 1.5 times the cut-in speed at the
    /// case's harvester.load).
    #[arg(long)]
    pub speeds: Option<String>,
    /// Loads beta = 1 / (R C_p w_alpha), a list (default
    /// 0.03,0.1,0.3,1,3,10,30).
    #[arg(long)]
    pub loads: Option<String>,
    /// Travel at the static equilibrium before each release, semichords.
    #[arg(long = "hold-semichords", default_value_t = 40.0)]
    pub hold_semichords: f64,
}

/// Runs the cut-in speeds and the power map and writes `harvest.json`,
/// `harvest.csv`, `cut_in.csv`, `power_map.png` and `cut_in.png`.
pub fn run(args: &Args) -> Result<(), CommandError> {
    let reused_at_start = crate::cache::reused();
    let resolved = super::load_case(args.common.case.as_deref(), &args.common.set)?;
    let speeds = match &args.speeds {
        Some(t) => Some(super::lists::parse_speeds(t, &resolved.file)?),
        None => None,
    };
    let loads = match &args.loads {
        Some(t) => Some(super::lists::parse_list("--loads", t).map_err(config::InputError::from)?),
        None => None,
    };
    let job = HarvestJob::new(&resolved, speeds, loads, args.hold_semichords)?;
    let out = &args.common.out;
    super::create_out(out)?;
    let bar = progress_counter(0, args.common.quiet, "harvest", "cycles");
    super::stop_on_interrupt();
    let doc = job.run(Hooks {
        progress: &super::BarProgress(bar.clone()),
        store: Some(&crate::cache::FileStore(out)),
    });
    bar.finish_and_clear();
    if let Some(e) = super::interrupted(
        "harvest",
        &format!(
            "the finished limit cycles are kept in {}; rerun the same command to reuse them",
            out.join("cases").display()
        ),
    ) {
        return Err(e);
    }
    output::write_json(&out.join("harvest.json"), &doc)?;
    write_tables(out, &doc)?;
    figures(out, &doc, &resolved.case)?;
    for w in &doc.warnings {
        super::warn(&format!("warning: harvest: {w}"));
    }
    if !args.common.quiet {
        print_summary(&doc);
        if let Some(note) = super::reused_note(reused_at_start, out) {
            println!("{note}");
        }
        println!("  outputs in {}", out.display());
    }
    let failed = doc.power.iter().filter(|p| p.error.is_some()).count();
    if failed == doc.power.len() && !doc.power.is_empty() {
        return Err(CommandError::Runtime(anyhow::anyhow!(
            "every limit cycle of the power map failed (see harvest.json's warnings)"
        )));
    }
    Ok(())
}

fn write_tables(out: &std::path::Path, doc: &HarvestDocument) -> Result<(), CommandError> {
    let p = &doc.power;
    let col = |f: &dyn Fn(&aeroflutter::jobs::harvest::PowerPoint) -> f64| -> Vec<f64> {
        p.iter().map(f).collect()
    };
    let flag = |f: &dyn Fn(&aeroflutter::jobs::harvest::PowerPoint) -> bool| -> Vec<i64> {
        p.iter().map(|x| i64::from(f(x))).collect()
    };
    let (v, b, pw, pw_si, va, pa, ha, fr, err) = (
        col(&|x| x.reduced_velocity),
        col(&|x| x.load),
        col(&|x| x.mean_power),
        col(&|x| x.mean_power_w.unwrap_or(f64::NAN)),
        col(&|x| x.voltage_amplitude),
        col(&|x| x.pitch_amplitude),
        col(&|x| x.plunge_amplitude_over_b),
        col(&|x| x.frequency),
        col(&|x| x.amplitude_error),
    );
    let nan = |x: Option<f64>| x.unwrap_or(f64::NAN);
    let (ad, fd) = (
        col(&|x| nan(x.amplitude_error_discretisation)),
        col(&|x| nan(x.frequency_error_discretisation)),
    );
    let csv = output::csv(&[
        ("reduced_velocity", Column::Float(&v)),
        ("load", Column::Float(&b)),
        ("mean_power", Column::Float(&pw)),
        ("mean_power_w", Column::Float(&pw_si)),
        ("voltage_amplitude", Column::Float(&va)),
        ("pitch_amplitude", Column::Float(&pa)),
        ("plunge_amplitude_over_b", Column::Float(&ha)),
        ("frequency", Column::Float(&fr)),
        ("amplitude_error", Column::Float(&err)),
        ("amplitude_error_discretisation", Column::Float(&ad)),
        ("frequency_error_discretisation", Column::Float(&fd)),
        (
            "error_estimate_reliable",
            Column::Int(flag(&|x| x.error_estimate_reliable)),
        ),
        ("settled", Column::Int(flag(&|x| x.settled))),
        ("at_rest", Column::Int(flag(&|x| x.at_rest))),
        (
            "attached_flow_valid",
            Column::Int(flag(&|x| x.attached_flow_valid)),
        ),
        ("failed", Column::Int(flag(&|x| x.error.is_some()))),
    ]);
    output::write_atomic(&out.join("harvest.csv"), &csv)?;
    let c = &doc.cut_in;
    let loads: Vec<f64> = c.iter().map(|x| x.load).collect();
    let speeds: Vec<f64> = c
        .iter()
        .map(|x| x.cut_in_speed.unwrap_or(f64::NAN))
        .collect();
    let freq: Vec<f64> = c
        .iter()
        .map(|x| x.flutter_frequency.unwrap_or(f64::NAN))
        .collect();
    let csv = output::csv(&[
        ("load", Column::Float(&loads)),
        ("cut_in_speed", Column::Float(&speeds)),
        ("flutter_frequency", Column::Float(&freq)),
    ]);
    output::write_atomic(&out.join("cut_in.csv"), &csv)?;
    Ok(())
}

fn figures(
    out: &std::path::Path,
    doc: &HarvestDocument,
    case: &aeroflutter::Case,
) -> Result<(), CommandError> {
    let model = case.aero_model_label();
    let mut loads: Vec<f64> = doc.power.iter().map(|p| p.load).collect();
    loads.sort_by(f64::total_cmp);
    loads.dedup();
    let ok =
        |p: &&aeroflutter::jobs::harvest::PowerPoint| p.error.is_none() && p.mean_power.is_finite();
    let mut by_load: Vec<Series> = loads
        .iter()
        .map(|&b| Series {
            label: format!("load beta = {b}"),
            points: doc
                .power
                .iter()
                .filter(|p| p.load == b)
                .filter(ok)
                .map(|p| (p.reduced_velocity, p.mean_power))
                .collect(),
            style: Style::Line,
        })
        .collect();
    by_load.push(Series {
        label: "optimum load".into(),
        points: doc
            .optimum
            .iter()
            .map(|o| (o.reduced_velocity, o.mean_power))
            .collect(),
        style: Style::Cross,
    });
    let mut speeds: Vec<f64> = doc.power.iter().map(|p| p.reduced_velocity).collect();
    speeds.sort_by(f64::total_cmp);
    speeds.dedup();
    let by_speed: Vec<Series> = speeds
        .iter()
        .map(|&v| Series {
            label: format!("V = {v:.4}"),
            points: doc
                .power
                .iter()
                .filter(|p| p.reduced_velocity == v && p.load > 0.0)
                .filter(ok)
                .map(|p| (p.load.log10(), p.mean_power))
                .collect(),
            style: Style::Line,
        })
        .collect();
    let title = format!(
        "Harvested power, {} coupling {}, {model}",
        doc.dof, doc.coupling
    );
    let power_label = "mean power beta <v^2> (K b^2 w_alpha)".to_string();
    plot::curves(
        &out.join("power_map.png"),
        &title,
        &[
            Panel {
                x_label: "reduced velocity V = U / (b w_alpha)".into(),
                y_label: power_label.clone(),
                series: by_load,
                legend_right: false,
            },
            Panel {
                x_label: "log10 load beta = 1 / (R C_p w_alpha)".into(),
                y_label: power_label,
                series: by_speed,
                legend_right: false,
            },
        ],
    )?;
    let mut cut = vec![Series {
        label: "cut-in (flutter) speed".into(),
        points: doc
            .cut_in
            .iter()
            .filter(|c| c.load > 0.0)
            .filter_map(|c| c.cut_in_speed.map(|v| (c.load.log10(), v)))
            .collect(),
        style: Style::Line,
    }];
    if let (Some(v0), Some(lo), Some(hi)) = (
        doc.uncoupled_flutter_speed,
        doc.cut_in
            .iter()
            .filter(|c| c.load > 0.0)
            .map(|c| c.load.log10())
            .reduce(f64::min),
        doc.cut_in
            .iter()
            .filter(|c| c.load > 0.0)
            .map(|c| c.load.log10())
            .reduce(f64::max),
    ) {
        cut.push(Series {
            label: format!("without the harvester, V_F = {v0:.5}"),
            points: vec![(lo, v0), (hi, v0)],
            style: Style::Line,
        });
    }
    plot::curves(
        &out.join("cut_in.png"),
        &format!(
            "Cut-in speed against load, {} coupling {}, {model}",
            doc.dof, doc.coupling
        ),
        &[Panel {
            x_label: "log10 load beta = 1 / (R C_p w_alpha)".into(),
            y_label: "cut-in speed V_F".into(),
            series: cut,
            legend_right: false,
        }],
    )?;
    Ok(())
}

fn print_summary(doc: &HarvestDocument) {
    println!(
        "harvest: {} coupling {}, {} limit cycles in {:.1} s",
        doc.dof,
        doc.coupling,
        doc.power.len(),
        doc.wall_time_s
    );
    if let Some(v) = doc.uncoupled_flutter_speed {
        println!("  flutter speed without the harvester: {v:.6}");
    }
    for c in &doc.cut_in {
        match c.cut_in_speed {
            Some(v) => println!("  load {:>8}: cut-in speed {v:.6}", c.load),
            None => println!(
                "  load {:>8}: no cut-in speed ({})",
                c.load,
                c.error.as_deref().unwrap_or_default()
            ),
        }
    }
    for o in &doc.optimum {
        println!(
            "  V = {:.4}: best load {} gives mean power {:.4e}",
            o.reduced_velocity, o.load, o.mean_power
        );
    }
}

/// One line on what a run's harvester harvested over `window`.
pub fn measures_line(m: &aeroflutter::jobs::harvest::HarvestMeasures, window: &str) -> String {
    let si = match (m.mean_power_w, m.voltage_amplitude_v, m.resistance_ohm) {
        (Some(p), Some(v), Some(r)) => format!(" ({p:.4e} W, {v:.4e} V, R = {r:.4e} ohm)"),
        _ => String::new(),
    };
    format!(
        "  harvester ({} coupling {}, load {}): mean power {:.5e}, voltage amplitude {:.5e} over {window}{si}",
        m.dof, m.coupling, m.load, m.mean_power, m.voltage_amplitude
    )
}
