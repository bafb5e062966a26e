//! `aeroflutter theodorsen`: the classical flutter of the typical section
//! (Theodorsen aerodynamics, V-g and p-k methods).

use super::{CommandError, CommonArgs};
use crate::output;
use crate::plot::{self, Series};
use aeroflutter::jobs::theodorsen::{point_json, theodorsen};
use anyhow::Context;

/// Arguments of `theodorsen`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub common: CommonArgs,
    /// Print `{"flutter_speed", "reduced_frequency", "flutter_frequency"}` (V-g) on stdout.
    #[arg(long)]
    pub json: bool,
}

/// Computes and reports the classical flutter point; writes
/// `theodorsen.json` and `theodorsen.png` (p-k damping and frequency
/// against V).
pub fn run(args: &Args) -> Result<(), CommandError> {
    let resolved = super::load_case(args.common.case.as_deref(), &args.common.set)?;
    let out = &args.common.out;
    super::create_out(out)?;
    let report = theodorsen(&resolved);
    let (vg, pk) = (report.vg, report.pk);
    let v_max = report.speeds.last().copied().unwrap_or(5.0);
    output::write_json(&out.join("theodorsen.json"), &report.document)?;
    let curve = |m: usize, damping: bool| -> Vec<(f64, f64)> {
        let y = if damping {
            &report.damping[m]
        } else {
            &report.frequency[m]
        };
        report
            .speeds
            .iter()
            .copied()
            .zip(y.iter().copied())
            .collect()
    };
    let mode_series = |damping: bool| -> Vec<Series> {
        (0..2)
            .map(|m| Series {
                label: format!(
                    "mode {} ({})",
                    m + 1,
                    if m == 0 {
                        "plunge at low speed"
                    } else {
                        "pitch at low speed"
                    }
                ),
                points: curve(m, damping),
                style: crate::plot::Style::Line,
            })
            .collect()
    };
    let mut damping_series = mode_series(true);
    damping_series.push(Series {
        label: "zero damping".into(),
        points: vec![(0.0, 0.0), (v_max, 0.0)],
        style: crate::plot::Style::Dashed,
    });
    let mut frequency_series = mode_series(false);
    if let Some(p) = pk {
        for series in [&mut damping_series, &mut frequency_series] {
            series.push(Series {
                label: format!("V_F = {:.4} (p-k)", p.reduced_velocity),
                points: vec![(p.reduced_velocity, 0.0)],
                style: crate::plot::Style::Vertical,
            });
        }
    }
    plot::curves(
        &out.join("theodorsen.png"),
        &match vg {
            Some(p) => format!(
                "Theodorsen p-k: V_F = {:.4}, k = {:.4}, w/w_alpha = {:.4}",
                p.reduced_velocity, p.reduced_frequency, p.frequency
            ),
            None => "Theodorsen p-k: no flutter found".into(),
        },
        &plot::vg_panels(damping_series, frequency_series),
    )?;
    if args.json {
        // Keys in alphabetical order, as every document has them.
        let v = serde_json::to_value(point_json(&report)).context("json")?;
        println!("{}", serde_json::to_string(&v).context("json")?);
    } else if !args.common.quiet {
        match (vg, pk) {
            (Some(v), Some(p)) => {
                println!(
                    "V-g: flutter speed V_F = {:.6}, reduced frequency k = {:.6}, flutter frequency {:.6} w_alpha",
                    v.reduced_velocity, v.reduced_frequency, v.frequency
                );
                println!(
                    "p-k: flutter speed V_F = {:.6}, reduced frequency k = {:.6}, flutter frequency {:.6} w_alpha",
                    p.reduced_velocity, p.reduced_frequency, p.frequency
                );
            }
            _ => println!("no flutter found for this section"),
        }
        println!("  outputs in {}", out.display());
    }
    Ok(())
}
