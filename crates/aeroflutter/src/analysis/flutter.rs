//! The coupled damping and frequency of the free response, and the flutter
//! speed as the zero of the damping, found by Brent's method.
//!
//! A damping evaluation at speed `V`:
//! 1. the run starts from the static equilibrium of its preset angle, in
//!    one of two ways ([`Start`]): by default in the discrete steady state
//!    itself (steady bound circulation, the starting vortex taken to
//!    infinity), or, as before, with the plate held at the equilibrium for
//!    `hold_semichords` semichords of travel while the starting vortex
//!    washes downstream (none at zero preset angle, where the equilibrium
//!    carries no load); then it is released with the case's initial
//!    perturbation (`initial.pitch_deg`, ...) about that equilibrium, its
//!    sign mirrored for negative preset angles (so that `+alpha0` and
//!    `-alpha0` are exact mirror images);
//! 2. the run lasts `skip_cycles + cycles` periods of the expected mode
//!    (the previous identification's frequency, else 0.8 w_alpha);
//! 3. the first `skip_cycles` periods after release are skipped (the
//!    transient of the release), and the pitch `alpha` over the rest is
//!    identified by the matrix pencil ([`super::identify`]); if the
//!    identified frequency is off the guess by more than 20 %, the run is
//!    repeated once with the identified frequency.

use super::identify::{IdentifyError, IdentifyOptions, identify};
use crate::case::Case;
use crate::error::{InvalidParameters, SimulationError};
use crate::motion::Motion;
use crate::simulation::Simulation;
use std::f64::consts::PI;

/// How a damping run reaches the static equilibrium before its release.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// In the discrete steady state (no starting vortex in the flow): the
    /// reference the linear model is linearised about.
    Steady,
    /// Held at the equilibrium for `hold_semichords` while the starting
    /// vortex washes downstream (its induced flow then lingers: at 12 deg
    /// the flutter speed moves by up to 0.07 % with the hold length).
    Hold,
}

/// Settings of damping evaluations and of the flutter search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlutterOptions {
    /// How a run reaches the equilibrium (`flutter.start`).
    pub start: Start,
    /// Search tolerance: the final bracket on `V_F` is at most this wide.
    pub tolerance: f64,
    /// Periods of the mode used by the identification.
    pub cycles: f64,
    /// Periods skipped after release.
    pub skip_cycles: f64,
    /// Travel, in semichords, during which the plate is held at its static
    /// equilibrium before release (preset angles other than 0 only).
    pub hold_semichords: f64,
    /// Initial bracket `(V_lo, V_hi)`; widened outwards until `zeta` changes
    /// sign. `None`: 0.995 and 1.005 times `prediction` when there is one,
    /// else 0.97 and 1.03 times the Theodorsen flutter speed.
    pub bracket: Option<(f64, f64)>,
    /// A predicted flutter point `(V_F, w_F / w_alpha)`, e.g. from the
    /// linear model ([`crate::linear::eigen_flutter`]).
    pub prediction: Option<(f64, f64)>,
    /// Most damping evaluations in one search.
    pub max_evaluations: usize,
    /// Identification settings.
    pub identify: IdentifyOptions,
    /// Evaluate two speeds at once (both bracket ends, then a pair of
    /// speeds around each interpolated zero), on two cores; `false`:
    /// Brent's method, one evaluation after the other.
    pub parallel: bool,
}

impl Default for FlutterOptions {
    fn default() -> Self {
        Self {
            start: Start::Steady,
            tolerance: 1e-4,
            cycles: 10.0,
            skip_cycles: 2.0,
            hold_semichords: 40.0,
            bracket: None,
            prediction: None,
            max_evaluations: 40,
            identify: IdentifyOptions::default(),
            parallel: true,
        }
    }
}

/// The identified damping at one speed.
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampingPoint {
    /// Reduced velocity `V`.
    pub reduced_velocity: f64,
    /// Damping ratio `zeta` of the dominant mode (< 0: growing).
    pub damping: f64,
    /// Its undamped natural frequency over `w_alpha`.
    pub frequency: f64,
    /// Log-decrement cross-check of `zeta`, when available.
    pub log_decrement_damping: Option<f64>,
    /// Relative RMS residual of the fit.
    pub residual: f64,
    /// Periods of the mode in the identification window.
    pub cycles: f64,
    /// Time steps simulated (hold included).
    pub steps: usize,
    /// Steps the plate was held before release.
    pub hold_steps: usize,
}

/// A flutter search at one preset angle.
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct FlutterResult {
    /// Preset angle, radians.
    pub preset_angle: f64,
    /// Flutter speed `V_F` (zero of the damping, interpolated in the bracket).
    pub flutter_speed: f64,
    /// Frequency at flutter over `w_alpha`.
    pub flutter_frequency: f64,
    /// Final bracket: `zeta(lo) > 0 >= zeta(hi)` (or the reverse ordering
    /// of signs if the section stabilises with speed).
    pub bracket: (f64, f64),
    /// Every evaluation, in the order made.
    pub points: Vec<DampingPoint>,
}

/// Why a damping evaluation or a search failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FlutterError {
    /// The case is invalid.
    #[error(transparent)]
    Input(#[from] InvalidParameters),
    /// A run diverged before enough cycles were simulated.
    #[error("at V = {speed}: {source}")]
    Simulation {
        /// Reduced velocity of the run.
        speed: f64,
        /// What happened.
        source: SimulationError,
    },
    /// The response could not be identified.
    #[error("at V = {speed}: {source}")]
    Identification {
        /// Reduced velocity of the run.
        speed: f64,
        /// What happened.
        source: IdentifyError,
    },
    /// No sign change of the damping was found.
    #[error("no flutter found: the damping does not change sign between V = {lo} and V = {hi}")]
    NoBracket {
        /// Lowest speed tried.
        lo: f64,
        /// Highest speed tried.
        hi: f64,
    },
}

/// The relative RMS residual of a damping fit above which the fit is
/// poor: a free response that the identified modes do not describe (good
/// fits of the paper's and other sections stay below 2e-5; a response
/// grown into its limit cycle within the window reads 1e-2).
pub const FIT_RESIDUAL_LIMIT: f64 = 1e-3;

/// The damping of the free response of `case` (its section, preset angle,
/// discretisation and initial perturbation) at reduced velocity `speed`.
/// `frequency_guess` is the expected frequency over `w_alpha`.
pub fn damping_at(
    case: &Case,
    speed: f64,
    frequency_guess: f64,
    options: &FlutterOptions,
) -> Result<DampingPoint, FlutterError> {
    let first = damping_run(case, speed, frequency_guess, options)?;
    if (first.frequency / frequency_guess - 1.0).abs() > 0.2 {
        return damping_run(case, speed, first.frequency, options);
    }
    Ok(first)
}

fn damping_run(
    case: &Case,
    speed: f64,
    frequency_guess: f64,
    options: &FlutterOptions,
) -> Result<DampingPoint, FlutterError> {
    let mut c = case.clone();
    c.reduced_velocity = speed;
    c.motion = Motion::Free;
    c.about_equilibrium = true;
    // The perturbation is mirrored with the preset angle, so that +alpha0
    // and -alpha0 are exact mirror images of each other.
    if c.preset_angle < 0.0 {
        c.initial.h = -c.initial.h;
        c.initial.alpha = -c.initial.alpha;
        c.initial.h_dot = -c.initial.h_dot;
        c.initial.alpha_dot = -c.initial.alpha_dot;
    }
    let dt = c.aero.time_step;
    let b = c.semichord();
    c.hold_steps = if c.preset_angle == 0.0 || options.start == Start::Steady {
        0
    } else {
        (options.hold_semichords * b / dt).round() as usize
    };
    let w_alpha = c.pitch_frequency();
    let period_steps = 2.0 * PI / (frequency_guess * w_alpha) / dt;
    let skip = (options.skip_cycles * period_steps).ceil() as usize;
    let free_steps = ((options.skip_cycles + options.cycles) * period_steps).ceil() as usize;
    c.steps = c.hold_steps + free_steps;
    let hold = c.hold_steps;
    let mut sim = match options.start {
        Start::Hold => Simulation::new(c.clone())?,
        Start::Steady => {
            c.validate()?;
            let i = &c.initial;
            crate::steady_start::steady_start(&c, [i.h, i.alpha, i.h_dot, i.alpha_dot])?
        }
    };
    let mut alpha = Vec::with_capacity(free_steps);
    let mut failure = None;
    for _ in 0..c.steps {
        match sim.step() {
            Ok(r) => {
                if r.step > hold + skip {
                    alpha.push(r.alpha);
                }
            }
            Err(e) => {
                failure = Some(e);
                break;
            }
        }
    }
    if let Some(e) = failure {
        // A run that outgrew its bound is still usable if three periods
        // were recorded.
        if (alpha.len() as f64) < 3.0 * period_steps {
            return Err(FlutterError::Simulation { speed, source: e });
        }
    }
    let mut id = identify(&alpha, dt, &options.identify)
        .map_err(|e| FlutterError::Identification { speed, source: e })?;
    // A fit that failed (a fast-growing response carried past the linear
    // range, where the wave form is no longer a sum of damped modes):
    // refit on the window's earlier part, halved while that helps and it
    // keeps four periods.
    let mut window = alpha.len();
    while id.residual > FIT_RESIDUAL_LIMIT && window as f64 >= 8.0 * period_steps {
        window /= 2;
        match identify(&alpha[..window], dt, &options.identify) {
            Ok(j) if j.residual < id.residual => id = j,
            _ => break,
        }
    }
    Ok(DampingPoint {
        reduced_velocity: speed,
        damping: id.dominant.damping,
        frequency: id.dominant.frequency / w_alpha,
        log_decrement_damping: id.log_decrement_damping,
        residual: id.residual,
        cycles: id.cycles,
        steps: c.steps,
        hold_steps: hold,
    })
}

/// The flutter speed of `case` at its preset angle: the damping is
/// bracketed (the bracket widened outwards by its width until the damping
/// changes sign) and its zero found by Brent's method to
/// `options.tolerance`. `report` is called after every evaluation.
pub fn flutter_search(
    case: &Case,
    options: &FlutterOptions,
    report: &(dyn Fn(&DampingPoint) + Sync),
) -> Result<FlutterResult, FlutterError> {
    case.validate()?;
    let classical = crate::theory::flutter::vg_flutter(&case.section);
    let default_bracket = match (options.prediction, classical) {
        (Some((v, _)), _) => (0.995 * v, 1.005 * v),
        (None, Some(f)) => (0.97 * f.reduced_velocity, 1.03 * f.reduced_velocity),
        (None, None) => (0.5, 5.0),
    };
    let (mut lo, mut hi) = options.bracket.unwrap_or(default_bracket);
    let mut guess = match (options.prediction, classical) {
        (Some((_, w)), _) => w,
        (None, Some(f)) => f.frequency,
        (None, None) => 0.8,
    };
    let mut points: Vec<DampingPoint> = Vec::new();
    let eval =
        |v: f64, guess: &mut f64, points: &mut Vec<DampingPoint>| -> Result<f64, FlutterError> {
            let p = damping_at(case, v, *guess, options)?;
            *guess = p.frequency;
            report(&p);
            points.push(p);
            Ok(p.damping)
        };
    // Two speeds at once, from the same frequency guess; recorded in order.
    let eval2 = |v: (f64, f64),
                 guess: &mut f64,
                 points: &mut Vec<DampingPoint>|
     -> Result<(f64, f64), FlutterError> {
        let g = *guess;
        let (p, q) = rayon::join(
            || damping_at(case, v.0, g, options),
            || damping_at(case, v.1, g, options),
        );
        let (p, q) = (p?, q?);
        for r in [&p, &q] {
            report(r);
            points.push(*r);
        }
        *guess = 0.5 * (p.frequency + q.frequency);
        Ok((p.damping, q.damping))
    };
    if options.parallel {
        // From a prediction, the first pair is +-0.006 % around it (the
        // linear model's V_F at the same discretisation is 0.0004 % to
        // 0.0031 % below the time domain's on the sections measured: the
        // paper's at 0, 6 and 12 deg, and one at k = 0.08), but at least
        // the tolerance: a narrow first pair keeps the identified damping
        // small, where its bias (larger for growing responses than for
        // decaying ones) does not move the interpolated zero. The bracket
        // is widened two speeds at a time if it misses.
        let (lo, hi) = match (options.bracket, options.prediction) {
            (None, Some((v, _))) => {
                let d = (6e-5 * v).max(options.tolerance);
                (v - d, v + d)
            }
            _ => (lo, hi),
        };
        let ((lo, zlo), (hi, zhi)) =
            bracket_in_pairs(lo, hi, options, &mut points, &mut |v, pts| {
                eval2(v, &mut guess, pts)
            })?;
        return pairs(
            case.preset_angle,
            (lo, zlo),
            (hi, zhi),
            options,
            points,
            |v, pts| eval2(v, &mut guess, pts),
        );
    }
    let (mut zlo, mut zhi) = {
        let zlo = eval(lo, &mut guess, &mut points)?;
        (zlo, eval(hi, &mut guess, &mut points)?)
    };
    let mut widen = 0;
    while zlo.signum() == zhi.signum() {
        widen += 1;
        if widen > 8 || points.len() >= options.max_evaluations {
            return Err(FlutterError::NoBracket { lo, hi });
        }
        let w = hi - lo;
        if zlo < 0.0 {
            // Both unstable: look lower.
            hi = lo;
            zhi = zlo;
            lo = (lo - w).max(1e-3);
            zlo = eval(lo, &mut guess, &mut points)?;
        } else {
            lo = hi;
            zlo = zhi;
            hi += w;
            zhi = eval(hi, &mut guess, &mut points)?;
        }
    }
    // Brent's method on zeta(V) in [lo, hi].
    let ((b, fb), (c, fc)) = brent((lo, zlo), (hi, zhi), options, &mut points, &mut |v, pts| {
        eval(v, &mut guess, pts)
    })?;
    // The zero by linear interpolation in the final bracket [b, c].
    let (pb, pc) = (find(&points, b), find(&points, c));
    let t = if fb != fc { fb / (fb - fc) } else { 0.5 };
    let speed = b + t * (c - b);
    let frequency = pb.frequency + t * (pc.frequency - pb.frequency);
    Ok(FlutterResult {
        preset_angle: case.preset_angle,
        flutter_speed: speed,
        flutter_frequency: frequency,
        bracket: (b.min(c), b.max(c)),
        points,
    })
}

/// Two speeds at once until `zeta` changes sign: first `lo` and `hi`; while
/// both are damped (or both growing) the next two speeds beyond the
/// bracket, one and three widths out, in the direction of the zero.
#[allow(clippy::type_complexity)]
fn bracket_in_pairs(
    mut lo: f64,
    mut hi: f64,
    options: &FlutterOptions,
    points: &mut Vec<DampingPoint>,
    eval2: &mut dyn FnMut((f64, f64), &mut Vec<DampingPoint>) -> Result<(f64, f64), FlutterError>,
) -> Result<((f64, f64), (f64, f64)), FlutterError> {
    let (mut zlo, mut zhi) = eval2((lo, hi), points)?;
    for _ in 0..6 {
        if zlo.signum() != zhi.signum() {
            return Ok(((lo, zlo), (hi, zhi)));
        }
        if points.len() + 2 > options.max_evaluations {
            break;
        }
        let w = hi - lo;
        if zlo < 0.0 {
            // Both growing: the zero is lower.
            let (u, v) = ((lo - 3.0 * w).max(1e-3), (lo - w).max(2e-3));
            let (zu, zv) = eval2((u, v), points)?;
            if zv.signum() != zlo.signum() {
                (hi, zhi) = (lo, zlo);
                (lo, zlo) = (v, zv);
            } else {
                (hi, zhi) = (v, zv);
                (lo, zlo) = (u, zu);
            }
        } else {
            let (u, v) = (hi + w, hi + 3.0 * w);
            let (zu, zv) = eval2((u, v), points)?;
            if zu.signum() != zhi.signum() {
                (lo, zlo) = (hi, zhi);
                (hi, zhi) = (u, zu);
            } else {
                (lo, zlo) = (u, zu);
                (hi, zhi) = (v, zv);
            }
        }
    }
    if zlo.signum() != zhi.signum() {
        return Ok(((lo, zlo), (hi, zhi)));
    }
    Err(FlutterError::NoBracket { lo, hi })
}

/// The zero of `zeta(V)` in a bracket by pairs of evaluations: each round
/// evaluates two speeds at once, `x - d` and `x + d` around the linearly
/// interpolated zero `x`, with `d` half the tolerance (when the zero is
/// caught between them the search ends) or, after two rounds that missed,
/// a quarter of the bracket (which then shrinks at least twofold). Ends when the bracket is at most
/// `options.tolerance` wide; the zero by linear interpolation in it.
fn pairs(
    preset_angle: f64,
    lo: (f64, f64),
    hi: (f64, f64),
    options: &FlutterOptions,
    mut points: Vec<DampingPoint>,
    mut eval2: impl FnMut((f64, f64), &mut Vec<DampingPoint>) -> Result<(f64, f64), FlutterError>,
) -> Result<FlutterResult, FlutterError> {
    let tol = options.tolerance;
    let ((mut a, mut fa), (mut b, mut fb)) = (lo, hi);
    let mut missed = 0;
    while (b - a).abs() > tol && fa != 0.0 && fb != 0.0 {
        if points.len() + 2 > options.max_evaluations {
            break;
        }
        let w = b - a;
        let x = (a - fa * w / (fb - fa)).clamp(a + 0.05 * w, b - 0.05 * w);
        // Half a tolerance either side: the widest pair that ends the
        // search when it catches the zero.
        let d = if missed >= 2 { 0.25 * w } else { 0.4999 * tol };
        let (u, v) = ((x - d).max(a + 0.01 * w), (x + d).min(b - 0.01 * w));
        let (fu, fv) = eval2((u, v), &mut points)?;
        let before = b - a;
        // The sub-interval of a < u < v < b where zeta changes sign.
        if fa.signum() != fu.signum() {
            (b, fb) = (u, fu);
        } else if fu.signum() != fv.signum() {
            (a, fa, b, fb) = (u, fu, v, fv);
        } else {
            (a, fa) = (v, fv);
        }
        if (b - a) > tol {
            missed = if (b - a) > 0.5 * before {
                missed + 1
            } else {
                0
            };
        }
    }
    let (pa, pb) = (find(&points, a), find(&points, b));
    let t = if fa != fb { fa / (fa - fb) } else { 0.5 };
    Ok(FlutterResult {
        preset_angle,
        flutter_speed: a + t * (b - a),
        flutter_frequency: pa.frequency + t * (pb.frequency - pa.frequency),
        bracket: (a.min(b), a.max(b)),
        points,
    })
}

fn find(points: &[DampingPoint], v: f64) -> DampingPoint {
    *points
        .iter()
        .rev()
        .find(|p| p.reduced_velocity == v)
        .expect("every bracket end was evaluated")
}

/// Brent's method on the damping `zeta(V)` from the bracket `lo`, `hi`
/// (speed and damping, of opposite signs) to `options.tolerance` in V or
/// `options.max_evaluations`, each evaluation by `eval` (which records its
/// point in `points`); returns the final bracket `(b, zeta(b))`,
/// `(c, zeta(c))`.
#[allow(clippy::type_complexity)]
fn brent(
    lo: (f64, f64),
    hi: (f64, f64),
    options: &FlutterOptions,
    points: &mut Vec<DampingPoint>,
    eval: &mut dyn FnMut(f64, &mut Vec<DampingPoint>) -> Result<f64, FlutterError>,
) -> Result<((f64, f64), (f64, f64)), FlutterError> {
    let tol = options.tolerance;
    let ((mut a, mut fa), (mut b, mut fb)) = (lo, hi);
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    while points.len() < options.max_evaluations {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol1 || fb == 0.0 {
            break;
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            if 2.0 * p < (3.0 * xm * q - (tol1 * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 {
            d
        } else {
            tol1 * xm.signum()
        };
        fb = eval(b, points)?;
    }
    Ok(((b, fb), (c, fc)))
}

/// Richardson extrapolation in the element count ([`crate::numerics`]).
pub use crate::numerics::richardson;
