//! `aeroflutter response`: the linear model's frequency response of lift,
//! moment, plunge and pitch to a harmonic gust, pitch or plunge.

use super::{CommandError, CommonArgs};
use crate::config;
use crate::output::{self, Column};
use crate::plot::{self, Panel, Series, Style};
use aeroflutter::jobs::response::{
    Amplitude, ResponseDocument, ResponseJob, ResponsePoint, input_of,
};

/// Arguments of `response`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub common: CommonArgs,
    /// What drives it: `gust` (the section free, or held with `motion.kind
    /// = "fixed"`), `pitch` or `plunge` (prescribed, the structure held).
    #[arg(long, default_value = "gust")]
    pub input: String,
    /// Reduced frequencies k = w b / U, `start:stop:step` or a list.
    #[arg(long, default_value = "0.02:2:0.02")]
    pub frequencies: String,
}

/// Writes `response.json`, `response.csv` and `response.png`.
pub fn run(args: &Args) -> Result<(), CommandError> {
    let resolved = super::load_case(args.common.case.as_deref(), &args.common.set)?;
    let input = input_of(&args.input)?;
    let frequencies = super::lists::parse_range("--frequencies", &args.frequencies)
        .map_err(config::InputError::from)?;
    let job = ResponseJob::new(&resolved, input, &frequencies)?;
    let out = &args.common.out;
    super::create_out(out)?;
    let doc = job
        .run()
        .map_err(|e| CommandError::Runtime(anyhow::anyhow!("response: {e}")))?;
    output::write_json(&out.join("response.json"), &doc)?;
    write_csv(out, &doc)?;
    figure(out, &doc)?;
    for w in &doc.warnings {
        super::warn(&format!("warning: response: {w}"));
    }
    if !args.common.quiet {
        println!(
            "response: {} frequencies, input {}{}, V = {}, preset {} deg, {} elements",
            doc.points.len(),
            doc.input,
            if doc.held { " (structure held)" } else { "" },
            doc.reduced_velocity,
            doc.preset_angle_deg,
            doc.elements
        );
        if let Some(r) = &doc.turbulence_rms {
            println!(
                "  von Karman turbulence: RMS cl {:.4e}, cm {:.4e}, h/b {:.4e}, alpha {:.4e} rad (gust RMS {:.4e} over these frequencies)",
                r.cl, r.cm, r.h_over_b, r.alpha, r.gust
            );
        }
        println!("  outputs in {}", out.display());
    }
    Ok(())
}

fn write_csv(out: &std::path::Path, doc: &ResponseDocument) -> Result<(), CommandError> {
    let p = &doc.points;
    let col = |f: &dyn Fn(&ResponsePoint) -> f64| -> Vec<f64> { p.iter().map(f).collect() };
    let amp = |f: Pick| -> [Vec<f64>; 2] { [col(&|x| f(x).magnitude), col(&|x| f(x).phase_deg)] };
    let (k, w) = (col(&|x| x.reduced_frequency), col(&|x| x.frequency));
    let cl = amp(|x| &x.cl);
    let cm = amp(|x| &x.cm);
    let h = amp(|x| &x.h_over_b);
    let a = amp(|x| &x.alpha);
    let exact = [
        col(&|x| x.cl_exact.map_or(f64::NAN, |e| e.magnitude)),
        col(&|x| x.cl_exact.map_or(f64::NAN, |e| e.phase_deg)),
    ];
    let csv = output::csv(&[
        ("reduced_frequency", Column::Float(&k)),
        ("frequency", Column::Float(&w)),
        ("cl_magnitude", Column::Float(&cl[0])),
        ("cl_phase_deg", Column::Float(&cl[1])),
        ("cm_magnitude", Column::Float(&cm[0])),
        ("cm_phase_deg", Column::Float(&cm[1])),
        ("h_over_b_magnitude", Column::Float(&h[0])),
        ("h_over_b_phase_deg", Column::Float(&h[1])),
        ("alpha_magnitude", Column::Float(&a[0])),
        ("alpha_phase_deg", Column::Float(&a[1])),
        ("cl_exact_magnitude", Column::Float(&exact[0])),
        ("cl_exact_phase_deg", Column::Float(&exact[1])),
    ]);
    output::write_atomic(&out.join("response.csv"), &csv)?;
    Ok(())
}

/// One output of a response point.
type Pick = fn(&ResponsePoint) -> &Amplitude;

fn figure(out: &std::path::Path, doc: &ResponseDocument) -> Result<(), CommandError> {
    let p = &doc.points;
    let line = |label: &str, f: &dyn Fn(&ResponsePoint) -> f64| Series {
        label: label.into(),
        points: p.iter().map(|x| (x.reduced_frequency, f(x))).collect(),
        style: Style::Line,
    };
    let mut quantities: Vec<(&str, Pick)> = vec![("c_l", |x| &x.cl), ("c_m", |x| &x.cm)];
    if !doc.held {
        quantities.push(("h / b", |x| &x.h_over_b));
        quantities.push(("alpha [rad]", |x| &x.alpha));
    }
    let mut magnitude: Vec<Series> = quantities
        .iter()
        .map(|(name, f)| line(name, &|x| f(x).magnitude))
        .collect();
    let mut phase: Vec<Series> = quantities
        .iter()
        .map(|(name, f)| line(name, &|x| f(x).phase_deg))
        .collect();
    if p.iter().any(|x| x.cl_exact.is_some()) {
        let exact = |f: fn(&Amplitude) -> f64| Series {
            label: match doc.input {
                "gust" => "c_l exact (Sears)".into(),
                _ => "c_l exact (Theodorsen)".into(),
            },
            points: p
                .iter()
                .filter_map(|x| x.cl_exact.map(|e| (x.reduced_frequency, f(&e))))
                .collect(),
            style: Style::Dashed,
        };
        magnitude.push(exact(|e| e.magnitude));
        phase.push(exact(|e| e.phase_deg));
    }
    let per = match doc.input {
        "gust" => "per unit W / U",
        "pitch" => "per radian of pitch",
        _ => "per semichord of plunge",
    };
    plot::curves(
        &out.join("response.png"),
        &format!(
            "Frequency response to a {}{}, V = {}, preset {} deg, {} elements",
            doc.input,
            if doc.held { " (held)" } else { "" },
            doc.reduced_velocity,
            doc.preset_angle_deg,
            doc.elements
        ),
        &[
            Panel {
                x_label: "reduced frequency k = w b / U".into(),
                y_label: format!("magnitude {per}"),
                series: magnitude,
                legend_right: true,
            },
            Panel {
                x_label: "reduced frequency k = w b / U".into(),
                y_label: "phase, degrees".into(),
                series: phase,
                legend_right: true,
            },
        ],
    )?;
    Ok(())
}
