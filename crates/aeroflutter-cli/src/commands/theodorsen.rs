//! `aeroflutter theodorsen`: the classical flutter of the typical section
//! (Theodorsen aerodynamics, V-g and p-k methods).

use super::{CommandError, CommonArgs};
use crate::config;
use crate::output;
use crate::plot::{self, Series};
use aeroflutter::theory::flutter::{pk_flutter, pk_track, vg_flutter};
use anyhow::Context;
use serde_json::json;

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
    let resolved = config::load(args.common.case.as_deref(), &args.common.set)?;
    let section = resolved.case.section;
    let vg = vg_flutter(&section);
    let pk = pk_flutter(&section);
    let out = &args.common.out;
    super::create_out(out)?;
    let point = |p: Option<aeroflutter::theory::flutter::FlutterPoint>| match p {
        Some(p) => json!({
            "flutter_speed": p.reduced_velocity,
            "reduced_frequency": p.reduced_frequency,
            "flutter_frequency": p.frequency,
        }),
        None => serde_json::Value::Null,
    };
    // p-k curves up to 1.5 times the flutter speed.
    let v_max = vg.map(|p| 1.5 * p.reduced_velocity).unwrap_or(5.0);
    let speeds: Vec<f64> = (1..=300).map(|i| v_max * i as f64 / 300.0).collect();
    let modes = pk_track(&section, &speeds);
    let curve = |m: usize, damping: bool| -> Vec<(f64, f64)> {
        speeds
            .iter()
            .zip(&modes)
            .map(|(&v, ms)| {
                (
                    v,
                    if damping {
                        ms[m].damping
                    } else {
                        ms[m].frequency
                    },
                )
            })
            .collect()
    };
    let summary = json!({
        "vg": point(vg),
        "pk": point(pk),
        "section": resolved.file.section,
        "pk_curves": {
            "reduced_velocity": speeds,
            "damping": [curve(0, true).iter().map(|p| p.1).collect::<Vec<_>>(), curve(1, true).iter().map(|p| p.1).collect::<Vec<_>>()],
            "frequency": [curve(0, false).iter().map(|p| p.1).collect::<Vec<_>>(), curve(1, false).iter().map(|p| p.1).collect::<Vec<_>>()],
        },
        "units": {"flutter_speed": "U / (b w_alpha)", "reduced_frequency": "w b / U", "flutter_frequency": "w / w_alpha"},
    });
    output::write_atomic(
        &out.join("theodorsen.json"),
        serde_json::to_string_pretty(&summary)
            .context("json")?
            .as_bytes(),
    )?;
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
                dashed: false,
            })
            .collect()
    };
    let mut damping_series = mode_series(true);
    damping_series.push(Series {
        label: "zero damping".into(),
        points: vec![(0.0, 0.0), (v_max, 0.0)],
        dashed: true,
    });
    plot::curves(
        &out.join("theodorsen.png"),
        &match vg {
            Some(p) => format!(
                "Theodorsen p-k: V_F = {:.4}, k = {:.4}, w/w_alpha = {:.4}",
                p.reduced_velocity, p.reduced_frequency, p.frequency
            ),
            None => "Theodorsen p-k: no flutter found".into(),
        },
        &plot::vg_panels(damping_series, mode_series(false)),
    )?;
    if args.json {
        let v = point(vg);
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
