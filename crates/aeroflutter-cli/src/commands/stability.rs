//! `aeroflutter stability`: eigenvalues of the linearised UVLM along the
//! speed, for each preset angle: the structural branches (damping and
//! frequency, a V-g diagram of the UVLM itself), the flutter speed where
//! one crosses `|lambda| = 1`, its mode shape and its error bar.

use super::accuracy;
use super::{CommandError, CommonArgs};
use crate::config::{self, InputError};
use crate::output::{self, Column};
use crate::plot::{self, LocusBranch, Series};
use aeroflutter::Case;
use aeroflutter::linear::stability::flutter_in;
use aeroflutter::linear::{
    EigenFlutter, EigenPoint, ErrorBar, LinearError, LinearOptions, StabilityError, eigen_flutter,
    track_branches,
};
use aeroflutter::theory::flutter::{pk_track, vg_flutter};
use anyhow::Context;
use rayon::prelude::*;
use serde_json::json;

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

/// The term study of `--terms` as JSON.
fn term_study_json(
    case: &Case,
    options: &LinearOptions,
    angles: &[f64],
) -> Result<serde_json::Value, StabilityError> {
    use aeroflutter::linear::ablation::{against_equilibrium_angle, interpolate, term_study};
    let study = term_study(case, options, &[0.0, 6.0, 12.0])?;
    let rise = |v: &[(f64, f64)], a: usize, b: usize| v[b].1 - v[a].1;
    let full = &study[0].flutter_speeds;
    let (full_012, full_612) = (rise(full, 0, 2), rise(full, 1, 2));
    let describe = |name: &str| match name {
        "none" => "the full linear model",
        "structural_trig" => "cos/sin(theta) of equations (4)-(5) taken at theta = 0",
        "steady_circulation_loads" => {
            "no load terms proportional to the steady circulation (G0_j dq_j)"
        }
        "wake_inclination" => "the wake leaves along the extended chord line",
        "aero_trig" => "cos/sin(theta) of the plate's kinematics in the flow taken at theta = 0",
        "static_offsets" => "linearised about alpha0 instead of the equilibrium alpha0 + alpha_s",
        _ => "every term above off",
    };
    let variants: Vec<serde_json::Value> = study
        .iter()
        .map(|v| {
            let f = &v.flutter_speeds;
            json!({
                "name": v.name,
                "description": describe(v.name),
                "flutter_speeds": f.iter().map(|(a, s)| json!({"preset_angle_deg": a, "flutter_speed": s})).collect::<Vec<_>>(),
                "rise_0_12": rise(f, 0, 2),
                "share_0_12": (full_012 - rise(f, 0, 2)) / full_012,
                "rise_6_12": rise(f, 1, 2),
                "share_6_12": (full_612 - rise(f, 1, 2)) / full_612,
                "rise_6_12_percent": 100.0 * (f[2].1 / f[1].1 - 1.0),
                "rise_0_6_percent": 100.0 * (f[1].1 / f[0].1 - 1.0),
            })
        })
        .collect();
    let curve = against_equilibrium_angle(case, options, angles)?;
    let by_theta: Vec<(f64, f64)> = curve.iter().map(|p| (p.1, p.2)).collect();
    let at = |t: f64| interpolate(&by_theta, t);
    let pct = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (Some(a), Some(b)) => Some(100.0 * (b / a - 1.0)),
        _ => None,
    };
    Ok(json!({
        "variants": variants,
        "equilibrium_angle": curve.iter().map(|(a, t, v)| json!({"preset_angle_deg": a, "equilibrium_angle_deg": t, "flutter_speed": v})).collect::<Vec<_>>(),
        "by_equilibrium_angle": {
            "flutter_speed_at_0_6_12_deg": [at(0.0), at(6.0), at(12.0)],
            "rise_0_6_percent": pct(at(0.0), at(6.0)),
            "rise_6_12_percent": pct(at(6.0), at(12.0)),
        },
        "definitions": {
            "share_0_12": "fraction of the full model's V_F(12) - V_F(0) that disappears with the term off (shares need not add up: the terms interact)",
            "equilibrium_angle_deg": "alpha0 + static pitch at the flutter speed",
        },
    }))
}

/// What one preset angle gave.
struct AngleResult {
    angle: f64,
    points: Vec<[EigenPoint; 2]>,
    flutter: Option<EigenFlutter>,
    bar: Option<ErrorBar>,
    notes: Vec<String>,
}

fn bad_speed(e: &StabilityError, angle: f64) -> Option<InputError> {
    match e {
        StabilityError::Model(LinearError::NoEquilibrium { speed, .. }) => {
            Some(InputError(vec![format!(
                "--speeds: the section has no static equilibrium at V = {speed:.4} and preset \
                 angle {angle} deg (static divergence); choose lower speeds or a smaller \
                 flow.preset_angle_deg"
            )]))
        }
        _ => None,
    }
}

fn analyse(
    case: &Case,
    angle: f64,
    speeds: Option<&[f64]>,
    options: &LinearOptions,
    tolerance: f64,
    levels: usize,
) -> Result<AngleResult, StabilityError> {
    let mut c = case.clone();
    c.preset_angle = angle.to_radians();
    let mut notes = Vec::new();
    let grid: Vec<f64> = match speeds {
        Some(s) => s.to_vec(),
        None => match eigen_flutter(&c, options) {
            Ok(f) => (0..41)
                .map(|i| f.flutter_speed * (0.5 + i as f64 / 40.0))
                .collect(),
            // No flutter before the static divergence: the branches up to
            // just below it.
            Err(StabilityError::Divergence { speed }) => {
                notes.push(format!(
                    "no flutter below the static divergence speed V_D = {speed:.4}"
                ));
                (0..41)
                    .map(|i| speed * (0.3 + 0.69 * i as f64 / 40.0))
                    .collect()
            }
            Err(e) => return Err(e),
        },
    };
    let points = track_branches(&c, &grid, options)?;
    let flutter = match flutter_in(&c, options, &points)? {
        Some(f) => Some(f),
        None => {
            notes.push(format!(
                "no branch crosses |lambda| = 1 between V = {:.4} and {:.4}",
                grid[0],
                grid[grid.len() - 1]
            ));
            None
        }
    };
    let bar = match flutter {
        Some(f) => Some(accuracy::error_bar(
            &c,
            options,
            tolerance,
            levels,
            Some(f),
        )?),
        None => None,
    };
    // The explicit wake must be long enough: doubling it must not move V_F
    // by more than the tolerance.
    if let Some(f) = flutter {
        let longer = LinearOptions {
            wake_length: 2.0 * options.wake_length,
            ..*options
        };
        if let Ok(g) = aeroflutter::linear::stability::flutter_from(&c, &longer, &f) {
            let moved = ((g.flutter_speed - f.flutter_speed) / f.flutter_speed).abs();
            if moved > tolerance {
                notes.push(format!(
                    "linear.wake_length = {} chords is too short: doubling it moves V_F by {:.2} % \
                     (more than flutter.error_tolerance); increase linear.wake_length",
                    options.wake_length,
                    100.0 * moved
                ));
            }
        }
    }
    Ok(AngleResult {
        angle,
        points,
        flutter,
        bar,
        notes,
    })
}

/// Runs the analysis (parallel across preset angles) and writes
/// `stability.json`, `stability.csv`, `root_locus.png` and
/// `stability_damping.png`.
pub fn run(args: &Args) -> Result<(), CommandError> {
    let resolved = config::load(args.common.case.as_deref(), &args.common.set)?;
    let (options, tolerance) = config::linear_options(&resolved.file)?;
    let angles = match &args.preset_angles {
        Some(t) => super::lists::parse_list("--preset-angles", t).map_err(InputError::from)?,
        None => vec![resolved.file.flow.preset_angle_deg],
    };
    super::lists::check_angles(&resolved.case, &angles, "--preset-angles")?;
    let speeds = match &args.speeds {
        Some(t) => {
            let s = super::lists::parse_speeds(t)?;
            if s.len() < 2 {
                return Err(InputError(vec![format!(
                    "--speeds {t}: need at least two speeds to follow the branches"
                )])
                .into());
            }
            Some(s)
        }
        None => None,
    };
    let started = std::time::Instant::now();
    let case = &resolved.case;
    let results: Vec<Result<AngleResult, StabilityError>> = angles
        .par_iter()
        .map(|&a| {
            analyse(
                case,
                a,
                speeds.as_deref(),
                &options,
                tolerance,
                args.levels as usize,
            )
        })
        .collect();
    let mut done = Vec::new();
    let mut failures = Vec::new();
    for (r, &a) in results.into_iter().zip(&angles) {
        match r {
            Ok(r) => done.push(r),
            Err(e) => {
                if let Some(input) = bad_speed(&e, a) {
                    return Err(input.into());
                }
                failures.push(format!("preset {a} deg: {e}"));
            }
        }
    }
    let terms = if args.terms {
        Some(
            term_study_json(case, &options, &angles)
                .map_err(|e| CommandError::Runtime(anyhow::anyhow!("--terms: {e}")))?,
        )
    } else {
        None
    };
    let wall = started.elapsed().as_secs_f64();
    let out = &args.common.out;
    super::create_out(out)?;
    if let Some(t) = &terms {
        output::write_atomic(
            &out.join("preset_angle_terms.json"),
            serde_json::to_string_pretty(t).context("json")?.as_bytes(),
        )?;
    }
    let classical = vg_flutter(&case.section);
    let result_json = |r: &AngleResult| {
        let mut v = json!({
            "preset_angle_deg": r.angle,
            "method": "eigen",
            "flutter_speed": r.flutter.map(|f| f.flutter_speed),
            "flutter_frequency": r.flutter.map(|f| f.flutter_frequency),
            "flutter_branch": r.flutter.map(|f| f.branch),
            "static_pitch": r.flutter.map(|f| f.static_pitch),
            "equilibrium_angle_deg": r.flutter.map(|f| r.angle + f.static_pitch.to_degrees()),
            "mode": r.flutter.map(|f| json!({
                "plunge_over_pitch": f.mode.plunge_over_pitch,
                "phase": f.mode.phase,
                "phase_deg": f.mode.phase_deg,
                "definition": "h / b over alpha: amplitude ratio (semichords per radian) and phase of the plunge (positive up) relative to the pitch (nose up)",
            })),
            "branches": r.points.iter().flat_map(|p| p.iter()).map(|p| json!({
                "reduced_velocity": p.reduced_velocity,
                "branch": p.branch,
                "damping": p.damping,
                "frequency": p.frequency,
                "eigenvalue": [p.eigenvalue.0, p.eigenvalue.1],
                "discrete_eigenvalue": [p.discrete_eigenvalue.0, p.discrete_eigenvalue.1],
            })).collect::<Vec<_>>(),
            "notes": r.notes,
        });
        if let (Some(bar), Some(f)) = (&r.bar, &r.flutter) {
            // The warning is printed after the outputs are written.
            let _ = accuracy::attach(&mut v, bar, f.flutter_speed, tolerance, "");
        }
        v
    };
    let doc = json!({
        "results": done.iter().map(result_json).collect::<Vec<_>>(),
        "theodorsen": classical.map(|c| json!({"flutter_speed": c.reduced_velocity, "reduced_frequency": c.reduced_frequency, "flutter_frequency": c.frequency})),
        "elements": case.aero.elements,
        "time_step": case.aero.time_step,
        "linear": {"wake_length": options.wake_length, "far_wake": options.far_wake},
        "failures": failures,
        "wall_time_s": wall,
        "inputs": resolved.file,
        "units": {
            "reduced_velocity": "U / (b w_alpha)",
            "frequency": "Im s / w_alpha",
            "damping": "zeta = -Re s / |s|",
            "eigenvalue": "s / w_alpha, s = ln(lambda) / dtau",
            "discrete_eigenvalue": "lambda, growth factor per time step",
        },
    });
    output::write_atomic(
        &out.join("stability.json"),
        serde_json::to_string_pretty(&doc)
            .context("json")?
            .as_bytes(),
    )?;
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
    // Root locus.
    let mut locus = Vec::new();
    let mut crossings = Vec::new();
    for r in &done {
        for b in 0..2 {
            locus.push(LocusBranch {
                label: format!("preset {} deg, branch {b}", r.angle),
                points: r
                    .points
                    .iter()
                    .map(|p| (p[b].eigenvalue.0, p[b].eigenvalue.1, p[b].reduced_velocity))
                    .collect(),
            });
        }
        if let Some(f) = r.flutter {
            crossings.push((0.0, f.flutter_frequency));
        }
    }
    plot::root_locus(
        &out.join("root_locus.png"),
        &format!(
            "Root locus of the linearised UVLM ({} elements), coloured by V",
            case.aero.elements
        ),
        &locus,
        &crossings,
        ("Re s / w_alpha", "Im s / w_alpha"),
    )?;
    // V-g diagram of the UVLM, with Theodorsen's p-k.
    let mut damping_series = Vec::new();
    let mut frequency_series = Vec::new();
    for r in &done {
        for b in 0..2 {
            let label = format!("UVLM, preset {} deg, branch {b}", r.angle);
            damping_series.push(Series {
                label: label.clone(),
                points: r
                    .points
                    .iter()
                    .map(|p| (p[b].reduced_velocity, p[b].damping))
                    .collect(),
                dashed: false,
            });
            frequency_series.push(Series {
                label,
                points: r
                    .points
                    .iter()
                    .map(|p| (p[b].reduced_velocity, p[b].frequency))
                    .collect(),
                dashed: false,
            });
        }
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
    if all_speeds.len() >= 2 {
        let modes = pk_track(&case.section, &all_speeds);
        for m in 0..2 {
            damping_series.push(Series {
                label: format!("Theodorsen p-k, preset 0, mode {m}"),
                points: all_speeds
                    .iter()
                    .zip(&modes)
                    .map(|(&v, ms)| (v, ms[m].damping))
                    .collect(),
                dashed: true,
            });
            frequency_series.push(Series {
                label: format!("Theodorsen p-k, preset 0, mode {m}"),
                points: all_speeds
                    .iter()
                    .zip(&modes)
                    .map(|(&v, ms)| (v, ms[m].frequency))
                    .collect(),
                dashed: true,
            });
        }
    }
    plot::curves(
        &out.join("stability_damping.png"),
        &format!(
            "Damping and frequency of the structural branches ({} elements)",
            case.aero.elements
        ),
        &plot::vg_panels(damping_series, frequency_series),
    )?;
    for r in &done {
        for n in &r.notes {
            eprintln!("warning: preset {} deg: {n}", r.angle);
        }
        if let (Some(bar), Some(f)) = (&r.bar, &r.flutter)
            && let Some(w) = accuracy::warning(
                bar,
                f.flutter_speed,
                tolerance,
                &format!("stability, preset angle {} deg", r.angle),
            )
        {
            eprintln!("{w}");
        }
    }
    if !args.common.quiet {
        println!(
            "stability: {} preset angle{} in {wall:.2} s ({} elements, wake {} chords{})",
            done.len(),
            if done.len() == 1 { "" } else { "s" },
            case.aero.elements,
            options.wake_length,
            if options.far_wake { " + far wake" } else { "" }
        );
        for r in &done {
            match (&r.flutter, &r.bar) {
                (Some(f), Some(b)) => println!(
                    "  preset {:>6.2} deg: V_F = {:.5}, w/w_alpha = {:.4}, extrapolated {:.5} \
                     (estimated error {:.2} %, order {:.2}), mode |h/b|/|alpha| = {:.3} at {:.1} deg",
                    r.angle,
                    f.flutter_speed,
                    f.flutter_frequency,
                    b.extrapolated_flutter_speed,
                    100.0 * b.estimated_error,
                    b.observed_order,
                    f.mode.plunge_over_pitch,
                    f.mode.phase_deg
                ),
                _ => println!(
                    "  preset {:>6.2} deg: no flutter in the speed range",
                    r.angle
                ),
            }
        }
        if let Some(c) = classical {
            println!(
                "  Theodorsen V-g (preset 0): V_F = {:.5}, w/w_alpha = {:.4}",
                c.reduced_velocity, c.frequency
            );
        }
        if let Some(t) = &terms {
            println!(
                "  preset-angle terms (V_F at 0, 6, 12 deg; share of the 0-12 rise; 6-12 rise):"
            );
            for v in t["variants"].as_array().into_iter().flatten() {
                let f = |i: usize| {
                    v["flutter_speeds"][i]["flutter_speed"]
                        .as_f64()
                        .unwrap_or(f64::NAN)
                };
                println!(
                    "    {:<26} {:.5} {:.5} {:.5}  {:>6.1} %  {:+.2} %",
                    v["name"].as_str().unwrap_or(""),
                    f(0),
                    f(1),
                    f(2),
                    100.0 * v["share_0_12"].as_f64().unwrap_or(f64::NAN),
                    v["rise_6_12_percent"].as_f64().unwrap_or(f64::NAN)
                );
            }
            let b = &t["by_equilibrium_angle"];
            println!(
                "  against the equilibrium angle at flutter: {:+.2} % from 0 to 6 deg, {:+.2} % from 6 to 12 deg",
                b["rise_0_6_percent"].as_f64().unwrap_or(f64::NAN),
                b["rise_6_12_percent"].as_f64().unwrap_or(f64::NAN)
            );
        }
        println!("  outputs in {}", out.display());
    }
    if !failures.is_empty() {
        return Err(CommandError::Runtime(anyhow::anyhow!(
            "{} of {} preset angles failed: {}",
            failures.len(),
            angles.len(),
            failures.join("; ")
        )));
    }
    Ok(())
}
