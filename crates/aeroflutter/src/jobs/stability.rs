//! Eigenvalues of the linearised UVLM along the speed, for each preset
//! angle: the structural branches, the flutter speed where one crosses
//! `|lambda| = 1`, its mode shape and its error bar (`aeroflutter
//! stability`, `af.stability`).

use crate::Case;
use crate::config::{self, InputError, Resolved};
use crate::linear::stability::flutter_in;
use crate::linear::{
    Branches, EigenFlutter, ErrorBar, LinearError, LinearOptions, StabilityError, eigen_flutter,
    track_branches,
};
use crate::theory::flutter::{FlutterPoint, vg_flutter};
use rayon::prelude::*;
use serde::Serialize;

pub mod intervals;
pub use intervals::{CrossingResult, UnstableInterval};

/// What to compute.
#[derive(Debug, Clone, PartialEq)]
pub struct StabilityRequest {
    /// Reduced velocities (`None`: 41 from 0.5 to 1.5 times the flutter
    /// speed at each preset angle).
    pub speeds: Option<Vec<f64>>,
    /// Preset angles in degrees (`None`: the case's).
    pub preset_angles: Option<Vec<f64>>,
    /// Refinement levels of the error bar: 2 (N, 2N) or 3 (N, 2N, 4N).
    pub levels: usize,
    /// Also the preset-angle term study (`preset_angle_terms.json`).
    pub terms: bool,
}

impl Default for StabilityRequest {
    fn default() -> Self {
        StabilityRequest {
            speeds: None,
            preset_angles: None,
            levels: 3,
            terms: false,
        }
    }
}

/// How a stability job failed as a whole.
#[derive(Debug, Clone)]
pub enum StabilityFailure {
    /// A speed beyond the static divergence: bad input.
    Input(InputError),
    /// The term study failed.
    Terms(String),
}

/// What a stability job found.
#[derive(Debug, Clone)]
pub struct StabilityReport {
    /// One result per preset angle that succeeded.
    pub results: Vec<AngleResult>,
    /// Angles that failed.
    pub failures: Vec<super::Failure>,
    /// Theodorsen's V-g flutter point at preset angle 0.
    pub classical: Option<FlutterPoint>,
    /// `preset_angle_terms.json`, when asked for.
    pub terms: Option<TermStudyDocument>,
    /// Notes and unconverged error bars, one sentence each.
    pub warnings: Vec<String>,
    /// The linear model's options.
    pub options: LinearOptions,
    /// `stability.json`.
    pub document: StabilityDocument,
}

/// The mode shape at flutter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModeRow {
    /// `|h / b| / |alpha|`, semichords per radian.
    pub plunge_over_pitch: f64,
    /// Phase of the plunge relative to the pitch, radians.
    pub phase: f64,
    /// The same, degrees.
    pub phase_deg: f64,
    /// What the two mean.
    pub definition: &'static str,
}

/// One eigenvalue of a branch at one speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BranchRow {
    /// Reduced velocity `V`.
    pub reduced_velocity: f64,
    /// Branch index (0 starts as the plunge mode).
    pub branch: usize,
    /// Damping ratio `zeta = -Re s / |s|`.
    pub damping: f64,
    /// Frequency `Im s / w_alpha`.
    pub frequency: f64,
    /// `s / w_alpha` as `[re, im]`.
    pub eigenvalue: [f64; 2],
    /// `lambda` (growth per step) as `[re, im]`.
    pub discrete_eigenvalue: [f64; 2],
}

/// One preset angle of `stability.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StabilityRow {
    /// Preset angle, degrees.
    pub preset_angle_deg: f64,
    /// `eigen`.
    pub method: &'static str,
    /// Flutter speed (`None`: no crossing in the range).
    pub flutter_speed: Option<f64>,
    /// Flutter frequency `w / w_alpha`.
    pub flutter_frequency: Option<f64>,
    /// The branch that crosses.
    pub flutter_branch: Option<usize>,
    /// Static pitch at flutter, radians.
    pub static_pitch: Option<f64>,
    /// `alpha0 + static pitch` at flutter, degrees.
    pub equilibrium_angle_deg: Option<f64>,
    /// The mode at flutter.
    pub mode: Option<ModeRow>,
    /// Both branches at every speed.
    pub branches: Vec<BranchRow>,
    /// What the analysis noticed.
    pub notes: Vec<String>,
    /// Every speed range in which a branch grows, with the error bars of
    /// its ends.
    pub unstable_intervals: Vec<UnstableInterval>,
    /// Static divergence speed (`None`: none; the elastic axis at or ahead
    /// of the aerodynamic centre).
    pub divergence_speed: Option<f64>,
    /// The leading-edge suction parameter of the static equilibrium at
    /// flutter (the linear analysis is of attached flow).
    pub equilibrium_lesp: Option<f64>,
    /// Whether `|equilibrium_lesp| <= aero.lesp_critical`.
    pub attached_flow_valid: bool,
    /// The error bar of the flutter speed.
    #[serde(flatten)]
    pub error_bar: Option<super::accuracy::ErrorBarFields>,
    /// A rig's flutter point in m/s and Hz (absent without a rig or a
    /// flutter point).
    #[serde(flatten)]
    pub si: Option<super::si::FlutterSi>,
}

/// The linear model's options as `stability.json` gives them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LinearRow {
    /// Explicit wake, chords.
    pub wake_length: f64,
    /// Whether the far wake beyond it is summed in closed form.
    pub far_wake: bool,
    /// The explicit wake's least length in wavelengths of the mode sought.
    pub wake_wavelengths: f64,
}

/// What the columns of `stability.json` mean.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StabilityUnits {
    /// Of `reduced_velocity`.
    pub reduced_velocity: &'static str,
    /// Of `frequency`.
    pub frequency: &'static str,
    /// Of `damping`.
    pub damping: &'static str,
    /// Of `eigenvalue`.
    pub eigenvalue: &'static str,
    /// Of `discrete_eigenvalue`.
    pub discrete_eigenvalue: &'static str,
}

impl StabilityRow {
    /// The row of one preset angle's result, its error bar judged against
    /// `tolerance` (the warning is printed after the outputs are written).
    pub fn of(r: &AngleResult, tolerance: f64, critical: f64) -> Self {
        StabilityRow {
        preset_angle_deg: r.angle,
        method: "eigen",
        flutter_speed: r.flutter.map(|f| f.flutter_speed),
        flutter_frequency: r.flutter.map(|f| f.flutter_frequency),
        flutter_branch: r.flutter.map(|f| f.branch),
        static_pitch: r.flutter.map(|f| f.static_pitch),
        equilibrium_angle_deg: r.flutter.map(|f| r.angle + f.static_pitch.to_degrees()),
        mode: r.flutter.map(|f| ModeRow {
            plunge_over_pitch: f.mode.plunge_over_pitch,
            phase: f.mode.phase,
            phase_deg: f.mode.phase_deg,
            definition: "h / b over alpha: amplitude ratio (semichords per radian) and phase of the plunge (positive up) relative to the pitch (nose up)",
        }),
        branches: r
            .points
            .iter()
            .flat_map(|p| p.iter())
            .map(|p| BranchRow {
                reduced_velocity: p.reduced_velocity,
                branch: p.branch,
                damping: p.damping,
                frequency: p.frequency,
                eigenvalue: [p.eigenvalue.0, p.eigenvalue.1],
                discrete_eigenvalue: [p.discrete_eigenvalue.0, p.discrete_eigenvalue.1],
            })
            .collect(),
        notes: r.notes.clone(),
        unstable_intervals: intervals::unstable_intervals(
            r.points.first(),
            &r.crossings,
            tolerance,
        ),
        divergence_speed: r.divergence_speed,
        equilibrium_lesp: r.equilibrium_lesp,
        attached_flow_valid: r.equilibrium_lesp.is_none_or(|l| l.abs() <= critical),
        error_bar: match (&r.bar, &r.flutter) {
            (Some(bar), Some(f)) => Some(super::accuracy::error_bar_fields(
                bar,
                f.flutter_speed,
                tolerance,
            )),
            _ => None,
        },
        si: None,
    }
    }
}

impl StabilityUnits {
    /// What the columns of `stability.json` mean.
    pub const DOCUMENTED: StabilityUnits = StabilityUnits {
        reduced_velocity: "U / (b w_alpha)",
        frequency: "Im s / w_alpha",
        damping: "zeta = -Re s / |s|",
        eigenvalue: "s / w_alpha, s = ln(lambda) / dtau",
        discrete_eigenvalue: "lambda, growth factor per time step",
    };
}

/// `stability.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StabilityDocument {
    /// One row per preset angle that succeeded.
    pub results: Vec<StabilityRow>,
    /// Theodorsen's V-g flutter point (preset angle 0).
    pub theodorsen: Option<super::ClassicalPoint>,
    /// Element count `Nel`.
    pub elements: usize,
    /// Time step `dtau`.
    pub time_step: f64,
    /// The linear model's options.
    pub linear: LinearRow,
    /// Angles that failed.
    pub failures: Vec<super::Failure>,
    /// Wall time, seconds.
    pub wall_time_s: f64,
    /// The case file as resolved.
    pub inputs: config::CaseFile,
    /// What can be said of a section with pitch freeplay (`null` without).
    pub freeplay: Option<super::freeplay::FreeplayDocument>,
    /// What the columns mean.
    pub units: StabilityUnits,
}

/// A flutter speed at one preset angle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AngleSpeed {
    /// Preset angle, degrees.
    pub preset_angle_deg: f64,
    /// Flutter speed.
    pub flutter_speed: f64,
}

/// One variant of the term study (one term off).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TermVariant {
    /// Which term is off (`none`: the full model; `all`: every one).
    pub name: &'static str,
    /// What that means.
    pub description: &'static str,
    /// Its flutter speeds at 0, 6 and 12 degrees.
    pub flutter_speeds: Vec<AngleSpeed>,
    /// `V_F(12) - V_F(0)`.
    pub rise_0_12: f64,
    /// Fraction of the full model's rise from 0 to 12 degrees that goes.
    pub share_0_12: f64,
    /// `V_F(12) - V_F(6)`.
    pub rise_6_12: f64,
    /// Fraction of the full model's rise from 6 to 12 degrees that goes.
    pub share_6_12: f64,
    /// Rise from 6 to 12 degrees, percent.
    pub rise_6_12_percent: f64,
    /// Rise from 0 to 6 degrees, percent.
    pub rise_0_6_percent: f64,
}

/// The flutter speed against the equilibrium angle at flutter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EquilibriumPoint {
    /// Preset angle, degrees.
    pub preset_angle_deg: f64,
    /// `alpha0 + static pitch` at flutter, degrees.
    pub equilibrium_angle_deg: f64,
    /// Flutter speed.
    pub flutter_speed: f64,
}

/// The rise read against the equilibrium angle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ByEquilibriumAngle {
    /// Interpolated flutter speeds at equilibrium angles 0, 6, 12 degrees.
    pub flutter_speed_at_0_6_12_deg: [Option<f64>; 3],
    /// Rise from 0 to 6 degrees, percent.
    pub rise_0_6_percent: Option<f64>,
    /// Rise from 6 to 12 degrees, percent.
    pub rise_6_12_percent: Option<f64>,
}

/// What the term study's fields mean.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TermDefinitions {
    /// Of `share_0_12`.
    pub share_0_12: &'static str,
    /// Of `equilibrium_angle_deg`.
    pub equilibrium_angle_deg: &'static str,
}

/// `preset_angle_terms.json`: where the rise of `V_F` with the preset
/// angle comes from, term by term.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TermStudyDocument {
    /// One variant per term off.
    pub variants: Vec<TermVariant>,
    /// The full model's flutter speed against the equilibrium angle.
    pub equilibrium_angle: Vec<EquilibriumPoint>,
    /// The rise read against the equilibrium angle.
    pub by_equilibrium_angle: ByEquilibriumAngle,
    /// What the fields mean.
    pub definitions: TermDefinitions,
}

/// Checks the request (`what`: the names of the speeds and the angles in
/// errors) and runs it (parallel across preset angles).
pub fn stability(
    resolved: &Resolved,
    request: &StabilityRequest,
    what: (&str, &str),
) -> Result<StabilityReport, StabilityFailure> {
    let input = StabilityFailure::Input;
    let (options, tolerance) = config::linear_options(&resolved.file).map_err(input)?;
    let angles = super::angles_or_case(request.preset_angles.as_deref(), &resolved.file);
    super::check_angles(&resolved.case, &angles, what.1).map_err(input)?;
    super::check_flap_linearisation(&resolved.case, &angles).map_err(input)?;
    if let Some(s) = &request.speeds {
        super::check_speeds(s, 2, what.0).map_err(input)?;
    }
    if request.terms
        && resolved.case.aero_info().linearisation != crate::aero::Linearisation::DiscreteLattice
    {
        return Err(input(
            "--terms: the preset-angle term study takes apart the vortex lattice's linear terms; \
             it does not apply to aero.model = \"wagner\""
                .to_string()
                .into(),
        ));
    }
    if !(2..=3).contains(&request.levels) {
        return Err(input(
            format!("levels {}: must be 2 or 3", request.levels).into(),
        ));
    }
    let started = std::time::Instant::now();
    // With freeplay: the section without the dead zone (the warning says so).
    let stiff = crate::linear::freeplay::without_freeplay(&resolved.case);
    let case = &stiff;
    let freeplay = super::freeplay::freeplay_document(&resolved.case, &options, "stability");
    let results: Vec<Result<AngleResult, StabilityError>> = angles
        .par_iter()
        .map(|&a| {
            analyse(
                case,
                a,
                request.speeds.as_deref(),
                &options,
                tolerance,
                request.levels,
            )
        })
        .collect();
    let mut done = Vec::new();
    let mut failures = Vec::new();
    for (r, &a) in results.into_iter().zip(&angles) {
        match r {
            Ok(r) => done.push(r),
            Err(e) => {
                if let Some(bad) = bad_speed(&e, a, what.0) {
                    return Err(StabilityFailure::Input(bad));
                }
                failures.push(super::Failure::of(&e).within(format_args!("preset {a} deg")));
            }
        }
    }
    let terms = if request.terms {
        Some(
            term_study_json(case, &options, &angles)
                .map_err(|e| StabilityFailure::Terms(e.to_string()))?,
        )
    } else {
        None
    };
    let classical = if case.section.flap.is_some() {
        crate::theory::flap::vg_flutter3(&case.section)
    } else {
        vg_flutter(&case.section)
    };
    let document = StabilityDocument {
        results: done
            .iter()
            .map(|r| {
                let mut row = StabilityRow::of(r, tolerance, resolved.file.aero.lesp_critical);
                row.si = match (
                    config::rig_of(&resolved.file),
                    row.flutter_speed,
                    row.flutter_frequency,
                ) {
                    (Some(rig), Some(v), Some(w)) => Some(super::si::FlutterSi::of(
                        &rig,
                        v,
                        w,
                        row.error_bar
                            .as_ref()
                            .and_then(|e| e.extrapolated_flutter_speed),
                    )),
                    _ => None,
                };
                row
            })
            .collect(),
        theodorsen: super::ClassicalPoint::of(classical),
        elements: case.aero.elements,
        time_step: case.aero.time_step,
        linear: LinearRow {
            wake_length: options.wake_length,
            far_wake: options.far_wake,
            wake_wavelengths: options.wake_wavelengths,
        },
        failures: failures.clone(),
        wall_time_s: started.elapsed().as_secs_f64(),
        inputs: resolved.file.clone(),
        freeplay: freeplay.as_ref().map(|f| f.0.clone()),
        units: StabilityUnits::DOCUMENTED,
    };
    let mut warnings = angle_warnings(
        &done,
        freeplay.map(|f| f.1),
        tolerance,
        resolved.file.aero.lesp_critical,
    );
    if super::envelope::sheds(&resolved.case) {
        warnings.push(
            "warning: stability: aero.leading_edge = \"lesp\" does not enter the linear \
             analysis, which is of attached flow about the static equilibrium; the time-domain \
             commands (simulate, lco, bifurcation, flutter's searches) shed at the leading edge"
                .into(),
        );
    }
    Ok(StabilityReport {
        results: done,
        failures,
        classical,
        terms,
        warnings,
        options,
        document,
    })
}

/// The warnings of a stability job: the freeplay's, then per angle its
/// notes, the attached-flow envelope at flutter and an unconverged error
/// bar.
fn angle_warnings(
    done: &[AngleResult],
    freeplay: Option<String>,
    tolerance: f64,
    critical: f64,
) -> Vec<String> {
    let mut warnings: Vec<String> = freeplay.into_iter().collect();
    for r in done {
        for n in &r.notes {
            warnings.push(format!("warning: preset {} deg: {n}", r.angle));
        }
        if let (Some(l), Some(f)) = (r.equilibrium_lesp, &r.flutter) {
            warnings.extend(super::envelope::warning(
                &format!("stability, preset angle {} deg", r.angle),
                l,
                critical,
                &format!(
                    "at the static equilibrium at flutter (incidence {:.2} deg)",
                    r.angle + f.static_pitch.to_degrees()
                ),
            ));
        }
        if let (Some(bar), Some(f)) = (&r.bar, &r.flutter)
            && let Some(w) = super::accuracy::warning(
                bar,
                f.flutter_speed,
                tolerance,
                &format!("stability, preset angle {} deg", r.angle),
            )
        {
            warnings.push(w);
        }
    }
    warnings
}

/// The term study of `--terms` as JSON.
fn term_study_json(
    case: &Case,
    options: &LinearOptions,
    angles: &[f64],
) -> Result<TermStudyDocument, StabilityError> {
    use crate::linear::ablation::{against_equilibrium_angle, interpolate, term_study};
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
    let variants: Vec<TermVariant> = study
        .iter()
        .map(|v| {
            let f = &v.flutter_speeds;
            TermVariant {
                name: v.name,
                description: describe(v.name),
                flutter_speeds: f
                    .iter()
                    .map(|&(preset_angle_deg, flutter_speed)| AngleSpeed {
                        preset_angle_deg,
                        flutter_speed,
                    })
                    .collect(),
                rise_0_12: rise(f, 0, 2),
                share_0_12: (full_012 - rise(f, 0, 2)) / full_012,
                rise_6_12: rise(f, 1, 2),
                share_6_12: (full_612 - rise(f, 1, 2)) / full_612,
                rise_6_12_percent: 100.0 * (f[2].1 / f[1].1 - 1.0),
                rise_0_6_percent: 100.0 * (f[1].1 / f[0].1 - 1.0),
            }
        })
        .collect();
    let curve = against_equilibrium_angle(case, options, angles)?;
    let by_theta: Vec<(f64, f64)> = curve.iter().map(|p| (p.1, p.2)).collect();
    let at = |t: f64| interpolate(&by_theta, t);
    let pct = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (Some(a), Some(b)) => Some(100.0 * (b / a - 1.0)),
        _ => None,
    };
    Ok(TermStudyDocument {
        variants,
        equilibrium_angle: curve
            .iter()
            .map(
                |&(preset_angle_deg, equilibrium_angle_deg, flutter_speed)| EquilibriumPoint {
                    preset_angle_deg,
                    equilibrium_angle_deg,
                    flutter_speed,
                },
            )
            .collect(),
        by_equilibrium_angle: ByEquilibriumAngle {
            flutter_speed_at_0_6_12_deg: [at(0.0), at(6.0), at(12.0)],
            rise_0_6_percent: pct(at(0.0), at(6.0)),
            rise_6_12_percent: pct(at(6.0), at(12.0)),
        },
        definitions: TermDefinitions {
            share_0_12: "fraction of the full model's V_F(12) - V_F(0) that disappears with the term off (shares need not add up: the terms interact)",
            equilibrium_angle_deg: "alpha0 + static pitch at the flutter speed",
        },
    })
}

/// What one preset angle gave.
#[derive(Debug, Clone)]
pub struct AngleResult {
    /// Preset angle, degrees.
    pub angle: f64,
    /// The two structural branches at each speed.
    pub points: Vec<Branches>,
    /// The flutter point in the speed range, if a branch crosses.
    pub flutter: Option<EigenFlutter>,
    /// Its error bar.
    pub bar: Option<ErrorBar>,
    /// What the analysis noticed (no crossing, a wake too short).
    pub notes: Vec<String>,
    /// Every crossing of `|lambda| = 1` in the range, both directions.
    pub crossings: Vec<CrossingResult>,
    /// The static divergence speed (a real root through `lambda = 1`).
    pub divergence_speed: Option<f64>,
    /// The steady LESP at the equilibrium at flutter.
    pub equilibrium_lesp: Option<f64>,
}

fn bad_speed(e: &StabilityError, angle: f64, what: &str) -> Option<InputError> {
    match e {
        StabilityError::Model(LinearError::NoEquilibrium { speed, .. }) => {
            Some(InputError(vec![format!(
                "{what}: the section has no static equilibrium at V = {speed:.4} and preset \
                 angle {angle} deg (static divergence); choose lower speeds or a smaller \
                 flow.preset_angle_deg"
            )]))
        }
        _ => None,
    }
}

/// The fraction of the static divergence speed at which the default
/// speeds of `stability` stop.
const DIVERGENCE_MARGIN: f64 = 0.98;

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
            // 0.5 to 1.5 V_F, stopping short of the static divergence
            // (no equilibrium to linearise about beyond it).
            Ok(f) => {
                let (lo, mut hi) = (0.5 * f.flutter_speed, 1.5 * f.flutter_speed);
                if let Some(vd) = crate::linear::static_divergence_speed(&c)
                    && hi >= DIVERGENCE_MARGIN * vd
                {
                    hi = DIVERGENCE_MARGIN * vd;
                    notes.push(format!(
                        "the default speeds stop at {hi:.4}, {:.0} % of the static divergence \
                         speed V_D = {vd:.4} (1.5 V_F = {:.4} lies beyond it); give --speeds to choose",
                        100.0 * DIVERGENCE_MARGIN,
                        1.5 * f.flutter_speed
                    ));
                }
                (0..41).map(|i| lo + (hi - lo) * i as f64 / 40.0).collect()
            }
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
        Some(f) => Some(super::accuracy::error_bar(
            &c,
            options,
            tolerance,
            levels,
            Some(f),
        )?),
        None => None,
    };
    // The explicit wake must be long enough: doubling it (in chords and in
    // wavelengths) must not move V_F by more than the tolerance.
    if let Some(f) = flutter {
        let longer = LinearOptions {
            wake_length: 2.0 * options.wake_length,
            wake_wavelengths: 2.0 * options.wake_wavelengths,
            ..*options
        };
        if let Ok(g) = crate::linear::stability::flutter_from(&c, &longer, &f) {
            let moved = ((g.flutter_speed - f.flutter_speed) / f.flutter_speed).abs();
            if moved > tolerance {
                notes.push(format!(
                    "the linear model's explicit wake of {:.1} chords at flutter \
                     (linear.wake_length = {}, linear.wake_wavelengths = {}) is too short: \
                     doubling it moves V_F by {:.2} % (more than flutter.error_tolerance); \
                     increase linear.wake_wavelengths",
                    options.mode_wake_length(f.flutter_speed, f.flutter_frequency),
                    options.wake_length,
                    options.wake_wavelengths,
                    100.0 * moved
                ));
            }
        }
    }
    let crossings = intervals::crossings(
        &c,
        options,
        (tolerance, levels),
        &points,
        flutter.as_ref().map(|f| (f, bar.as_ref())),
        &mut notes,
    )?;
    let unstable = intervals::unstable_intervals(points.first(), &crossings, tolerance);
    notes.extend(intervals::restabilisation_note(&unstable));
    let divergence_speed = crate::linear::static_divergence_speed(&c);
    let equilibrium_lesp =
        flutter.map(|f| super::envelope::steady_lesp(&c, c.preset_angle + f.static_pitch));
    Ok(AngleResult {
        angle,
        points,
        flutter,
        bar,
        notes,
        crossings,
        divergence_speed,
        equilibrium_lesp,
    })
}
