//! Stability of the linearised model along the speed: the structural
//! branches tracked across `V`, the flutter speed where the least-damped
//! branch crosses `|lambda| = 1`, and its error bar from a refinement in
//! the element count.

use super::continuous::ContinuousLinear;
use super::divergence::{divergence_speed, static_divergence_speed};
use super::eigen::Characteristic;
use super::model::{LinearError, LinearModel, LinearOptions};
use crate::aero::Linearisation;
use crate::case::Case;
use num_complex::Complex64;

mod flap;
use flap::{flap_flutter, lattice_flap_flutter};

/// The linear model of a case at one speed, by its model's linearisation
/// ([`crate::aero::ModelInfo::linearisation`]): the vortex lattice's
/// discrete map, or a continuous model's Jacobian (the Wagner model's).
enum Model {
    Lattice(Box<LinearModel>),
    Continuous(ContinuousLinear),
}

/// Root finding on a [`Model`] (short-lived: built where it is used, so
/// the size difference of the variants does not matter).
#[allow(clippy::large_enum_variant)]
enum Roots<'a> {
    Lattice(Characteristic<'a>),
    Continuous(&'a ContinuousLinear),
}

impl Model {
    /// The model at `v`, for roots of frequency about `frequency` (over
    /// `w_alpha`; the lowest of those sought), which sets the lattice's
    /// explicit wake length ([`LinearOptions::for_mode`]).
    fn new(
        case: &Case,
        v: f64,
        options: &LinearOptions,
        frequency: f64,
    ) -> Result<Self, LinearError> {
        match case.aero_info().linearisation {
            Linearisation::ContinuousStates => {
                ContinuousLinear::new(case, v).map(Model::Continuous)
            }
            Linearisation::DiscreteLattice => {
                LinearModel::with_flap_coordinate(case, v, &options.for_mode(v, frequency))
                    .map(|m| Model::Lattice(Box::new(m)))
            }
        }
    }

    fn roots(&self) -> Roots<'_> {
        match self {
            Model::Lattice(m) => Roots::Lattice(Characteristic::new(m)),
            Model::Continuous(m) => Roots::Continuous(m),
        }
    }

    fn reduced_velocity(&self) -> f64 {
        match self {
            Model::Lattice(m) => m.reduced_velocity,
            Model::Continuous(m) => m.reduced_velocity,
        }
    }

    fn static_pitch(&self) -> f64 {
        match self {
            Model::Lattice(m) => m.steady.alpha,
            Model::Continuous(m) => m.steady_alpha,
        }
    }
}

impl Roots<'_> {
    fn root(&self, guess: Complex64) -> Option<Complex64> {
        self.root_excluding(guess, &[])
    }

    fn root_excluding(&self, guess: Complex64, known: &[Complex64]) -> Option<Complex64> {
        match self {
            Roots::Lattice(c) => c.root_excluding(guess, known),
            Roots::Continuous(m) => {
                // The eigenvalues are all known: the nearest one that is
                // not already taken.
                let taken = |s: &Complex64| known.iter().any(|k| (k - s).norm() < 1e-9);
                m.eigen
                    .iter()
                    .map(|e| e.0)
                    .filter(|s| s.im > 0.0 && !taken(s))
                    .min_by(|a, b| (a - guess).norm().total_cmp(&(b - guess).norm()))
            }
        }
    }

    fn lambda(&self, sigma: Complex64) -> Complex64 {
        match self {
            Roots::Lattice(c) => c.lambda(sigma),
            Roots::Continuous(m) => m.lambda(sigma),
        }
    }

    fn mode(&self, sigma: Complex64) -> (Complex64, Complex64) {
        match self {
            Roots::Lattice(c) => c.mode(sigma),
            Roots::Continuous(m) => m.mode(sigma),
        }
    }
}

/// One eigenvalue of a structural branch at one speed.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct EigenPoint {
    /// Reduced velocity `V`.
    pub reduced_velocity: f64,
    /// Branch index: 0 starts as the lower-frequency (plunge) mode.
    pub branch: usize,
    /// Damping ratio `zeta = -Re s / |s|` (< 0: growing).
    pub damping: f64,
    /// Frequency `Im s / w_alpha`.
    pub frequency: f64,
    /// Continuous-time eigenvalue `s / w_alpha = ln(lambda) / (w_alpha dtau)`.
    pub eigenvalue: (f64, f64),
    /// Eigenvalue `lambda` of the discrete map (growth per time step).
    pub discrete_eigenvalue: (f64, f64),
}

impl EigenPoint {
    fn new(speed: f64, branch: usize, sigma: Complex64, lambda: Complex64) -> Self {
        Self {
            reduced_velocity: speed,
            branch,
            damping: -sigma.re / sigma.norm(),
            frequency: sigma.im,
            eigenvalue: (sigma.re, sigma.im),
            discrete_eigenvalue: (lambda.re, lambda.im),
        }
    }

    fn sigma(&self) -> Complex64 {
        Complex64::new(self.eigenvalue.0, self.eigenvalue.1)
    }

    /// A branch no longer followed (its root was lost, or it stopped
    /// oscillating): every value NaN (`null` in JSON).
    fn lost(speed: f64, branch: usize) -> Self {
        Self {
            reduced_velocity: speed,
            branch,
            damping: f64::NAN,
            frequency: f64::NAN,
            eigenvalue: (f64::NAN, f64::NAN),
            discrete_eigenvalue: (f64::NAN, f64::NAN),
        }
    }

    /// Whether the branch is followed and oscillates.
    fn alive(&self) -> bool {
        self.frequency.is_finite() && self.frequency.abs() > MIN_FREQUENCY
    }
}

/// A branch whose frequency falls below this (over `w_alpha`) has become
/// non-oscillatory (a pair of real roots) and is no longer followed.
const MIN_FREQUENCY: f64 = 1e-2;

/// The mode shape at flutter.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ModeShape {
    /// `|h / b| / |alpha|`: plunge amplitude in semichords per radian of pitch.
    pub plunge_over_pitch: f64,
    /// Phase of the plunge (positive up) relative to the pitch, radians.
    pub phase: f64,
    /// The same phase in degrees.
    pub phase_deg: f64,
}

/// Which way a branch crosses `|lambda| = 1` as the speed rises.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Crossing {
    /// Damped below, growing above: the onset of flutter.
    #[default]
    Onset,
    /// Growing below, damped above: the section restabilises.
    Restabilisation,
}

/// The flutter point of the linear model (or, with
/// [`Crossing::Restabilisation`], the speed where the branch becomes
/// damped again).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct EigenFlutter {
    /// Flutter speed `V_F` (`|lambda| = 1`, to 1e-10 in `V`).
    pub flutter_speed: f64,
    /// Frequency at flutter over `w_alpha`.
    pub flutter_frequency: f64,
    /// The branch that crosses.
    pub branch: usize,
    /// Mode shape at flutter.
    pub mode: ModeShape,
    /// Static pitch `alpha_s` at the flutter speed, radians.
    pub static_pitch: f64,
    /// Which way the branch crosses.
    #[cfg_attr(feature = "serde", serde(default))]
    pub crossing: Crossing,
}

/// Why a stability analysis failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum StabilityError {
    /// The linear model could not be built.
    #[error(transparent)]
    Model(#[from] LinearError),
    /// A branch was lost.
    #[error("the eigenvalue of branch {branch} was lost at V = {speed} (no root near the guess)")]
    Lost {
        /// Branch index.
        branch: usize,
        /// Reduced velocity.
        speed: f64,
    },
    /// The section diverges statically before any branch flutters.
    #[error(
        "no flutter below the static divergence speed V_D = {speed:.4}: there a real root of the \
         linearised section passes through lambda = 1 (the aerodynamic pitch stiffness reaches \
         the spring's) and above it there is no stable static equilibrium"
    )]
    Divergence {
        /// The first speed without an equilibrium.
        speed: f64,
    },
    /// No crossing of the unit circle in the range searched.
    #[error("no flutter between V = {lo} and V = {hi}: every structural branch stays damped")]
    NoFlutter {
        /// Lowest speed.
        lo: f64,
        /// Highest speed.
        hi: f64,
    },
}

/// First guesses of the structural branches: the coupled natural
/// frequencies of the section in vacuo (`det(K - w^2 M) = 0` with
/// `M = [[1, x_a], [x_a, r_a^2]]`, `K = diag(wbar^2, r_a^2)`, in `w_alpha`;
/// with a flap Lagrange's three), lightly damped.
fn vacuum_guesses(case: &Case) -> Vec<Complex64> {
    let frequencies = if case.section.flap.is_some() {
        crate::structure::lagrange::vacuum_frequencies(&case.section)
    } else {
        let (lo, hi) = case.section.vacuum_frequencies();
        vec![lo, hi]
    };
    // A zero in-vacuo frequency (no plunge stiffness) is not an
    // oscillatory branch: marked lost from the start.
    frequencies
        .into_iter()
        .map(|w| {
            if w > MIN_FREQUENCY {
                Complex64::new(-0.02 * w, w)
            } else {
                Complex64::new(f64::NAN, f64::NAN)
            }
        })
        .collect()
}

/// The structural branches at one speed, lowest in vacuo first: two, or
/// three with a free flap.
pub type Branches = Vec<EigenPoint>;

/// Whether the branches that are followed have distinct roots (two
/// guesses can converge on one root).
fn distinct(p: &[EigenPoint]) -> bool {
    p.iter().enumerate().all(|(i, a)| {
        p[i + 1..]
            .iter()
            .all(|b| !(a.alive() && b.alive()) || (a.sigma() - b.sigma()).norm() > 1e-6)
    })
}

/// The roots of both structural branches at `v`, from guesses.
fn roots_at(
    case: &Case,
    v: f64,
    options: &LinearOptions,
    guesses: Vec<Complex64>,
) -> Result<Branches, StabilityError> {
    // The wake for the lower-frequency branch sought.
    let frequency = guesses
        .iter()
        .filter(|g| g.is_finite() && g.im.abs() > MIN_FREQUENCY)
        .map(|g| g.norm())
        .fold(f64::INFINITY, f64::min);
    let model = Model::new(case, v, options, frequency)?;
    let ch = model.roots();
    let mut out: Branches = (0..guesses.len()).map(|b| EigenPoint::lost(v, b)).collect();
    let mut found: Vec<Complex64> = Vec::new();
    for (b, g) in guesses.iter().enumerate() {
        if !g.is_finite() || g.im.abs() <= MIN_FREQUENCY {
            continue;
        }
        // Each later branch's root is sought with the earlier ones deflated.
        let s = ch
            .root_excluding(*g, &found)
            .filter(|s| (s - g).norm() < 0.5 * g.norm().max(0.05))
            .ok_or(StabilityError::Lost {
                branch: b,
                speed: v,
            })?;
        found.push(s);
        out[b] = EigenPoint::new(v, b, s, ch.lambda(s));
    }
    Ok(out)
}

/// Both structural branches at `v`, continued from the modes in vacuo
/// by raising the air density: the mass ratio from a thousand times the
/// section's down to its own (in twelve steps of `1 / mu`, geometric,
/// each halved where the roots jump). A secant started at the in-vacuo
/// frequencies at the section's own density can settle on another root
/// of the same frequency (a light section, `mu` of order 5, whose
/// aerodynamic damping is of the order of the frequency).
fn from_vacuum(case: &Case, v: f64, options: &LinearOptions) -> Result<Branches, StabilityError> {
    let mu = case.section.mass_ratio;
    let density = |t: f64| {
        let mut c = case.clone();
        c.section.mass_ratio = mu / t;
        c
    };
    let mut points = roots_at(&density(1e-3), v, options, vacuum_guesses(case))?;
    let mut t = 1e-3f64;
    let step = 10f64.powf(0.25);
    while t < 1.0 {
        let mut next = (t * step).min(1.0);
        loop {
            let guesses = points.iter().map(EigenPoint::sigma).collect();
            match roots_at(&density(next), v, options, guesses) {
                Ok(p) if distinct(&p) => {
                    points = p;
                    t = next;
                    break;
                }
                other if next / t < 1.01 => return other,
                _ => next = (t * next).sqrt(),
            }
        }
    }
    Ok(points)
}

/// Both structural branches at every speed of `speeds` (increasing), each
/// continued from its roots at the previous speeds (linear extrapolation),
/// the first from the coupled natural frequencies in vacuo. A step whose roots jump is
/// retried in halves.
pub fn track_branches(
    case: &Case,
    speeds: &[f64],
    options: &LinearOptions,
) -> Result<Vec<Branches>, StabilityError> {
    let mut out: Vec<Branches> = Vec::with_capacity(speeds.len());
    for &v in speeds {
        let point = continue_to(case, &out, v, options, 0)?;
        out.push(point);
    }
    Ok(out)
}

fn extrapolate(history: &[Branches], v: f64) -> Option<Vec<Complex64>> {
    match history {
        [] => None,
        [p] => Some(p.iter().map(EigenPoint::sigma).collect()),
        [.., p, q] => {
            let t = (v - q[0].reduced_velocity) / (q[0].reduced_velocity - p[0].reduced_velocity);
            Some(
                (0..q.len())
                    .map(|b| q[b].sigma() + (q[b].sigma() - p[b].sigma()) * t)
                    .collect(),
            )
        }
    }
}

fn continue_to(
    case: &Case,
    history: &[Branches],
    v: f64,
    options: &LinearOptions,
    depth: usize,
) -> Result<Branches, StabilityError> {
    if history.is_empty() {
        return from_vacuum(case, v, options);
    }
    let mut guesses = extrapolate(history, v).unwrap_or_else(|| vacuum_guesses(case));
    // A branch lost at the last speed stays lost.
    if let Some(last) = history.last() {
        for b in 0..last.len() {
            if !last[b].alive() {
                guesses[b] = Complex64::new(f64::NAN, f64::NAN);
            }
        }
    }
    let attempt = roots_at(case, v, options, guesses.clone());
    let ok = match &attempt {
        Ok(p) => distinct(p),
        Err(_) => false,
    };
    if ok {
        return attempt;
    }
    if depth >= 6 || history.is_empty() {
        // Give up on the branch that cannot be continued and follow the
        // other one alone.
        if let Err(StabilityError::Lost { branch, .. }) = attempt
            && !history.is_empty()
        {
            guesses[branch] = Complex64::new(f64::NAN, f64::NAN);
            let rest = roots_at(case, v, options, guesses)?;
            if rest.iter().any(EigenPoint::alive) {
                return Ok(rest);
            }
        }
        return attempt;
    }
    // Halve the step: continue to the midpoint first.
    let last = history[history.len() - 1][0].reduced_velocity;
    let mid = 0.5 * (last + v);
    let p = continue_to(case, history, mid, options, depth + 1)?;
    let mut h = history.to_vec();
    h.push(p);
    continue_to(case, &h, v, options, depth + 1)
}

/// The flutter point between two tracked speeds `lo` and `hi` where
/// branch `b` changes from damped to growing: regula falsi (Illinois) on
/// `Re s(V)`, each root continued from the nearer end, to `1e-10` in `V`.
fn refine(
    case: &Case,
    options: &LinearOptions,
    b: usize,
    lo: EigenPoint,
    hi: EigenPoint,
) -> Result<EigenFlutter, StabilityError> {
    let (mut a, mut fa, mut sa) = (lo.reduced_velocity, lo.eigenvalue.0, lo.sigma());
    let (mut c, mut fc, mut sc) = (hi.reduced_velocity, hi.eigenvalue.0, hi.sigma());
    let mut side = 0;
    let mut best = None;
    for _ in 0..100 {
        let v = (a * fc - c * fa) / (fc - fa);
        let t = (v - a) / (c - a);
        let guess = sa + (sc - sa) * t;
        let model = Model::new(case, v, options, guess.norm())?;
        let s = model.roots().root(guess).ok_or(StabilityError::Lost {
            branch: b,
            speed: v,
        })?;
        let done = (c - a).abs() < 1e-10 || s.re == 0.0;
        best = Some((model, s));
        if done {
            break;
        }
        if s.re.signum() == fa.signum() {
            a = v;
            fa = s.re;
            sa = s;
            if side == -1 {
                fc *= 0.5;
            }
            side = -1;
        } else {
            c = v;
            fc = s.re;
            sc = s;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
        if (c - a).abs() < 1e-10 {
            break;
        }
    }
    let (model, s) = best.expect("at least one iteration");
    let crossing = if lo.damping >= 0.0 {
        Crossing::Onset
    } else {
        Crossing::Restabilisation
    };
    Ok(flutter_point(case, &model, b, s, crossing))
}

/// The flutter point of branch `b` at root `s` of `model`, with its mode.
fn flutter_point(
    case: &Case,
    model: &Model,
    b: usize,
    s: Complex64,
    crossing: Crossing,
) -> EigenFlutter {
    let (h, alpha) = model.roots().mode(s);
    let r = h / alpha / (0.5 * case.aero.elements as f64);
    EigenFlutter {
        flutter_speed: model.reduced_velocity(),
        flutter_frequency: s.im,
        branch: b,
        mode: ModeShape {
            plunge_over_pitch: r.norm(),
            phase: r.arg(),
            phase_deg: r.arg().to_degrees(),
        },
        static_pitch: model.static_pitch(),
        crossing,
    }
}

/// The first flutter crossing along tracked branches `points` (one entry
/// per speed), refined; `None` if no branch crosses.
pub fn flutter_in(
    case: &Case,
    options: &LinearOptions,
    points: &[Branches],
) -> Result<Option<EigenFlutter>, StabilityError> {
    for w in points.windows(2) {
        for b in 0..w[0].len() {
            if w[0][b].alive() && w[1][b].alive() && w[0][b].damping >= 0.0 && w[1][b].damping < 0.0
            {
                return refine(case, options, b, w[0][b], w[1][b]).map(Some);
            }
        }
    }
    Ok(None)
}

/// Every crossing of `|lambda| = 1` along tracked branches `points`, in
/// both directions, refined, in order of speed.
pub fn crossings_in(
    case: &Case,
    options: &LinearOptions,
    points: &[Branches],
) -> Result<Vec<EigenFlutter>, StabilityError> {
    let mut out = Vec::new();
    for w in points.windows(2) {
        for b in 0..w[0].len() {
            let (p, q) = (w[0][b], w[1][b]);
            if p.alive() && q.alive() && (p.damping >= 0.0) != (q.damping >= 0.0) {
                out.push(refine(case, options, b, p, q)?);
            }
        }
    }
    out.sort_by(|a, b| a.flutter_speed.total_cmp(&b.flutter_speed));
    Ok(out)
}

/// Where the branch of the flutter point `f` is damped again above it, up
/// to `upto` (or the static divergence speed, if lower): the branches
/// tracked on 25 speeds from just below `V_F`; `None` if it stays growing.
pub fn restabilisation_above(
    case: &Case,
    options: &LinearOptions,
    f: &EigenFlutter,
    upto: f64,
) -> Result<Option<EigenFlutter>, StabilityError> {
    if case.section.flap.is_some() {
        // Three branches are not followed yet.
        return Ok(None);
    }
    let v0 = f.flutter_speed;
    let end = static_divergence_speed(case).map_or(upto, |d| upto.min(0.999 * d));
    if end <= v0 {
        return Ok(None);
    }
    let speeds: Vec<f64> = std::iter::once(0.99 * v0)
        .chain((1..=24).map(|i| v0 + (end - v0) * f64::from(i) / 24.0))
        .collect();
    let points = track_branches(case, &speeds, options)?;
    Ok(crossings_in(case, options, &points)?.into_iter().find(|c| {
        c.branch == f.branch && c.crossing == Crossing::Restabilisation && c.flutter_speed > v0
    }))
}

/// The eigen flutter speed of `case` at its preset angle: both branches
/// are tracked upward from `start` (default half the Theodorsen flutter
/// speed) in steps of a twentieth of it, until one crosses, up to `max`
/// times the start.
pub fn eigen_flutter(case: &Case, options: &LinearOptions) -> Result<EigenFlutter, StabilityError> {
    let reference = crate::theory::flutter::vg_flutter(&case.section)
        .map(|f| f.reduced_velocity)
        .unwrap_or(2.0);
    if case.section.flap.is_some() {
        return match case.aero_info().linearisation {
            Linearisation::ContinuousStates => flap_flutter(case, reference),
            Linearisation::DiscreteLattice => lattice_flap_flutter(case, options, reference),
        };
    }
    let start = 0.5 * reference;
    let step = 0.05 * reference;
    let mut points: Vec<Branches> = Vec::new();
    // Where the in-vacuo frequencies are too far from the roots at the
    // start (a heavily damped low plunge branch), follow the branches up
    // from a quarter of the start, where the flow changes them less.
    if let Err(StabilityError::Lost { .. }) = continue_to(case, &points, start, options, 0) {
        for k in 1..=3 {
            let v = start * 0.25 * k as f64;
            points.push(continue_to(case, &points, v, options, 0)?);
        }
    }
    let mut v = start;
    while v <= 8.0 * reference {
        let p = match continue_to(case, &points, v, options, 0) {
            Err(StabilityError::Model(LinearError::NoEquilibrium { .. })) => {
                return Err(StabilityError::Divergence {
                    speed: divergence_speed(case, v - step, v),
                });
            }
            other => other?,
        };
        let alive = p.iter().any(EigenPoint::alive);
        points.push(p);
        if !alive {
            break;
        }
        if let Some(f) = flutter_in(case, options, &points[points.len().saturating_sub(2)..])? {
            return Ok(f);
        }
        v += step;
    }
    Err(StabilityError::NoFlutter {
        lo: start,
        hi: v - step,
    })
}

/// The flutter point of `case` with a different element count, from a
/// nearby flutter point `near`: a secant on `Re s(V)` with its steps held
/// to 5 % of V (roots continued); if the secant does not converge or loses
/// the root, a bracket is walked out from `near` in 2 % steps and refined
/// by regula falsi, and failing that the branches are tracked afresh
/// ([`eigen_flutter`]).
pub fn flutter_from(
    case: &Case,
    options: &LinearOptions,
    near: &EigenFlutter,
) -> Result<EigenFlutter, StabilityError> {
    match secant_from(case, options, near) {
        Ok(f) => Ok(f),
        Err(StabilityError::Model(e)) => Err(StabilityError::Model(e)),
        Err(_) => match bracket_from(case, options, near) {
            Ok(f) => Ok(f),
            Err(StabilityError::Model(e)) => Err(StabilityError::Model(e)),
            Err(_) if near.crossing == Crossing::Onset => eigen_flutter(case, options),
            Err(e) => Err(e),
        },
    }
}

/// The model at `v` and its root of branch `b` near `guess` (within a
/// quarter of its size: a root further off is another branch).
fn near_root(
    case: &Case,
    options: &LinearOptions,
    b: usize,
    v: f64,
    guess: Complex64,
) -> Result<(Model, Complex64), StabilityError> {
    let model = Model::new(case, v, options, guess.norm())?;
    let s = model
        .roots()
        .root(guess)
        .filter(|s| (s - guess).norm() < 0.25 * guess.norm().max(0.05))
        .ok_or(StabilityError::Lost {
            branch: b,
            speed: v,
        })?;
    Ok((model, s))
}

fn secant_from(
    case: &Case,
    options: &LinearOptions,
    near: &EigenFlutter,
) -> Result<EigenFlutter, StabilityError> {
    let b = near.branch;
    let eval = |v: f64, guess: Complex64| near_root(case, options, b, v, guess);
    let g = Complex64::new(0.0, near.flutter_frequency);
    let mut v0 = near.flutter_speed;
    let (_, mut s0) = eval(v0, g)?;
    let mut v1 = v0 * (1.0 + 0.01 * if s0.re < 0.0 { -1.0 } else { 1.0 });
    let (_, mut s1) = eval(v1, s0)?;
    for _ in 0..60 {
        if s1.re == s0.re {
            break;
        }
        let step = (-s1.re * (v1 - v0) / (s1.re - s0.re)).clamp(-0.05 * v1, 0.05 * v1);
        let v2 = v1 + step;
        let guess = s1 + (s1 - s0) * ((v2 - v1) / (v1 - v0));
        let (model, s2) = eval(v2, guess)?;
        if (v2 - v1).abs() < 1e-10 {
            // The zero of the same direction (Re s rising through it at an
            // onset, falling at a restabilisation), not a neighbouring one.
            let rising = (s2.re - s1.re) * (v2 - v1) > 0.0;
            if rising != (near.crossing == Crossing::Onset) {
                break;
            }
            return Ok(flutter_point(case, &model, b, s2, near.crossing));
        }
        v0 = v1;
        s0 = s1;
        v1 = v2;
        s1 = s2;
    }
    Err(StabilityError::Lost {
        branch: b,
        speed: v1,
    })
}

fn bracket_from(
    case: &Case,
    options: &LinearOptions,
    near: &EigenFlutter,
) -> Result<EigenFlutter, StabilityError> {
    let b = near.branch;
    let at = |v: f64, guess: Complex64| -> Result<EigenPoint, StabilityError> {
        let (model, s) = near_root(case, options, b, v, guess)?;
        Ok(EigenPoint::new(v, b, s, model.roots().lambda(s)))
    };
    let start = at(
        near.flutter_speed,
        Complex64::new(0.0, near.flutter_frequency),
    )?;
    // Damped at the start: an onset lies above, a restabilisation below.
    let up = (start.damping >= 0.0) == (near.crossing == Crossing::Onset);
    let mut prev = start;
    for _ in 0..60 {
        let v = prev.reduced_velocity * if up { 1.02 } else { 1.0 / 1.02 };
        let p = at(v, prev.sigma())?;
        if (p.damping >= 0.0) != (prev.damping >= 0.0) {
            let (lo, hi) = if up { (prev, p) } else { (p, prev) };
            return refine(case, options, b, lo, hi);
        }
        prev = p;
    }
    Err(StabilityError::Lost {
        branch: b,
        speed: prev.reduced_velocity,
    })
}

pub use super::error_bar::{ErrorBar, error_bar, error_bar_from};
