//! Pseudo-arclength continuation of periodic orbits by single shooting:
//! the unknowns are one state on the orbit `y0`, the period `P` (in units
//! of `1 / w_alpha`) and the reduced velocity `V`, scaled to `z` (state
//! components by the Hopf eigenvector's, `P` and `V` by their values at
//! the Hopf point). The equations are the orbit's closure `Phi(y0) - y0 =
//! 0`, an orthogonal phase condition `f(y_prev) . (y0 - y_prev) = 0`, and
//! one linear constraint: at the start a fixed pitch at the orbit's start,
//! then the arclength along the last tangent. Newton's method with the
//! Jacobian by central differences of the period map; its state block is
//! the monodromy matrix, whose eigenvalues are the Floquet multipliers.
//! Events between two points (a fold: the tangent's `V` component changes
//! sign; a period doubling or Neimark-Sacker point: a real multiplier
//! crosses -1 or a complex pair crosses the circle) are located by
//! bisection along the arclength.

use super::field::VectorField;
use super::floquet::{Multipliers, Unstable};
use super::hopf::HopfPoint;
use super::shooting::{OrbitMeasures, flow};
use super::{ContinuationError, EventKind};
use crate::linear::eigen::lu_solve;
use num_complex::Complex64;

/// Largest Newton iterations of one correction.
const MAX_NEWTON: usize = 12;
/// Newton's update (scaled) below which a correction has converged.
const NEWTON_TOLERANCE: f64 = 1e-10;

/// The shooting problem of one branch (the period map over `steps` steps).
pub(crate) struct Shooter<'a> {
    pub field: &'a mut VectorField,
    pub steps: usize,
    /// Scales of `(y0, P, V)`.
    pub scale: Vec<f64>,
}

/// A corrected orbit.
#[derive(Debug, Clone)]
pub(crate) struct Corrected {
    pub z: Vec<f64>,
    /// The Jacobian of the closure and the phase rows (`(n + 1) x (n + 2)`).
    pub jacobian: Vec<f64>,
    pub iterations: usize,
}

impl Shooter<'_> {
    pub fn n(&self) -> usize {
        self.field.dim()
    }

    /// `(y0, P, V)` of `z`.
    pub fn unscale(&self, z: &[f64]) -> (Vec<f64>, f64, f64) {
        let n = self.n();
        let y = (0..n).map(|i| z[i] * self.scale[i]).collect();
        (y, z[n] * self.scale[n], z[n + 1] * self.scale[n + 1])
    }

    /// The period map of `z`, scaled.
    fn map(&mut self, z: &[f64]) -> Option<Vec<f64>> {
        let (y0, p, v) = self.unscale(z);
        self.field.set_speed(v);
        let time = p / self.field.pitch_frequency();
        let y = flow(self.field, &y0, time, self.steps, None)?;
        Some(y.iter().zip(&self.scale).map(|(y, s)| y / s).collect())
    }

    /// The field at `z`'s state, in scaled coordinates.
    pub fn field_at(&mut self, z: &[f64]) -> Vec<f64> {
        let (y0, _, v) = self.unscale(z);
        self.field.set_speed(v);
        let mut f = vec![0.0; y0.len()];
        self.field.rates(&y0, &mut f);
        f.iter().zip(&self.scale).map(|(f, s)| f / s).collect()
    }

    /// The closure residual and its Jacobian (`n x (n + 2)`, row-major).
    fn linearise(&mut self, z: &[f64]) -> Option<(Vec<f64>, Vec<f64>)> {
        let n = self.n();
        let m = n + 2;
        let phi = self.map(z)?;
        let r: Vec<f64> = (0..n).map(|i| phi[i] - z[i]).collect();
        let mut j = vec![0.0; n * m];
        let mut x = z.to_vec();
        for k in 0..m {
            let h = 1e-6 * z[k].abs().max(1e-2);
            x[k] = z[k] + h;
            let plus = self.map(&x)?;
            x[k] = z[k] - h;
            let minus = self.map(&x)?;
            x[k] = z[k];
            for i in 0..n {
                j[i * m + k] = (plus[i] - minus[i]) / (2.0 * h) - if i == k { 1.0 } else { 0.0 };
            }
        }
        Some((r, j))
    }

    /// Newton's method from `guess` with the phase condition about `reference`
    /// (`g` the field there) and the constraint `c . z = target`.
    pub fn correct(
        &mut self,
        guess: &[f64],
        reference: &[f64],
        g: &[f64],
        c: &[f64],
        target: f64,
    ) -> Option<Corrected> {
        let n = self.n();
        let m = n + 2;
        let mut z = guess.to_vec();
        for it in 1..=MAX_NEWTON {
            let (r, j) = self.linearise(&z)?;
            let mut a = vec![Complex64::new(0.0, 0.0); m * m];
            let mut rhs = vec![Complex64::new(0.0, 0.0); m];
            for i in 0..n {
                for k in 0..m {
                    a[i * m + k] = j[i * m + k].into();
                }
                rhs[i] = (-r[i]).into();
            }
            let phase: f64 = (0..n).map(|i| g[i] * (z[i] - reference[i])).sum();
            for k in 0..n {
                a[n * m + k] = g[k].into();
            }
            rhs[n] = (-phase).into();
            let cz: f64 = c.iter().zip(&z).map(|(c, z)| c * z).sum();
            for k in 0..m {
                a[(n + 1) * m + k] = c[k].into();
            }
            rhs[n + 1] = (target - cz).into();
            let dz = lu_solve(&mut a, m, &rhs);
            let norm = dz.iter().map(|d| d.re * d.re).sum::<f64>().sqrt();
            if !norm.is_finite() || norm > 2.0 {
                return None;
            }
            for k in 0..m {
                z[k] += dz[k].re;
            }
            if z[n] <= 0.0 || z[n + 1] <= 0.0 {
                return None;
            }
            if norm < NEWTON_TOLERANCE * (1.0 + z.iter().map(|v| v * v).sum::<f64>().sqrt()) {
                let mut jac = j;
                jac.extend((0..m).map(|k| if k < n { g[k] } else { 0.0 }));
                return Some(Corrected {
                    z,
                    jacobian: jac,
                    iterations: it,
                });
            }
        }
        None
    }

    /// The unit tangent at a corrected point, oriented along `previous`.
    pub fn tangent(&self, jacobian: &[f64], previous: &[f64]) -> Vec<f64> {
        let m = self.n() + 2;
        let mut a: Vec<Complex64> = jacobian.iter().map(|&v| v.into()).collect();
        a.extend(previous.iter().map(|&v| Complex64::from(v)));
        let mut rhs = vec![Complex64::new(0.0, 0.0); m];
        rhs[m - 1] = 1.0.into();
        let t: Vec<f64> = lu_solve(&mut a, m, &rhs).iter().map(|z| z.re).collect();
        let norm = t.iter().map(|v| v * v).sum::<f64>().sqrt();
        let sign = if t.iter().zip(previous).map(|(a, b)| a * b).sum::<f64>() < 0.0 {
            -1.0
        } else {
            1.0
        };
        t.iter().map(|v| sign * v / norm).collect()
    }

    /// The monodromy matrix of a corrected point (its Jacobian's state
    /// block plus the identity), `n x n`.
    pub fn monodromy(&self, jacobian: &[f64]) -> Vec<f64> {
        let n = self.n();
        let m = n + 2;
        (0..n * n)
            .map(|k| {
                let (i, j) = (k / n, k % n);
                jacobian[i * m + j] + if i == j { 1.0 } else { 0.0 }
            })
            .collect()
    }

    /// The orbit of `z` sampled at each step, and its measures.
    pub fn measure(&mut self, z: &[f64]) -> Option<OrbitMeasures> {
        let (y0, p, v) = self.unscale(z);
        self.field.set_speed(v);
        let time = p / self.field.pitch_frequency();
        let mut samples = Vec::with_capacity(self.steps);
        flow(self.field, &y0, time, self.steps, Some(&mut samples))?;
        Some(OrbitMeasures::of(&samples))
    }
}

/// One periodic orbit of a branch.
#[derive(Debug, Clone, PartialEq)]
pub struct BranchPoint {
    /// Reduced velocity.
    pub reduced_velocity: f64,
    /// Period in units of `1 / w_alpha`.
    pub period: f64,
    /// Angular frequency over `w_alpha`, `2 pi / period`.
    pub frequency: f64,
    /// Amplitudes and means.
    pub measures: OrbitMeasures,
    /// The Floquet multipliers.
    pub multipliers: Multipliers,
    /// Whether every nontrivial multiplier is inside the unit circle.
    pub stable: bool,
    /// The multipliers outside, by kind.
    pub unstable: Unstable,
    /// The state at the orbit's start (integrator units).
    pub state: Vec<f64>,
    /// Newton iterations of its correction.
    pub iterations: usize,
    /// Arclength from the branch's first point (scaled units).
    pub arclength: f64,
}

/// A located bifurcation of periodic orbits.
#[derive(Debug, Clone, PartialEq)]
pub struct BranchEvent {
    /// What it is.
    pub kind: EventKind,
    /// Reduced velocity.
    pub reduced_velocity: f64,
    /// Half the width of the final bisection bracket in `V`.
    pub bracket: f64,
    /// Change of the located `V` with twice the steps per period (the
    /// shooting's discretisation error), when measured.
    pub discretisation_error: Option<f64>,
    /// Pitch amplitude there, radians.
    pub pitch_amplitude: f64,
    /// The orbit's frequency over `w_alpha`.
    pub frequency: f64,
    /// The critical multiplier (for a fold, the real one nearest +1).
    pub multiplier: Complex64,
    /// The torus's second frequency over `w_alpha` (Neimark-Sacker):
    /// `arg(multiplier) / period`.
    pub torus_frequency: Option<f64>,
    /// Index of the branch point before it.
    pub after_point: usize,
    /// The scaled state where it was located, and its critical eigenvector
    /// (to switch branches).
    pub(crate) z: Vec<f64>,
    pub(crate) tangent: Vec<f64>,
    pub(crate) vector: Vec<f64>,
}

/// Options of one branch.
#[derive(Debug, Clone, PartialEq)]
pub struct BranchOptions {
    /// Reduced velocities the branch stays within.
    pub speeds: (f64, f64),
    /// Largest arclength step (scaled units: radians of pitch, `V / V_F`).
    pub step: f64,
    /// Largest number of points.
    pub max_points: usize,
    /// Pitch amplitude beyond which the branch stops, radians.
    pub max_pitch: f64,
    /// Period beyond which it stops (a homoclinic approach), over the
    /// Hopf point's.
    pub max_period_ratio: f64,
}

/// One followed branch.
#[derive(Debug, Clone, PartialEq)]
pub struct Branch {
    /// 1 for cycles born at the Hopf point, 2 for those born at a period
    /// doubling of them.
    pub period_multiple: usize,
    /// The orbits in order of arclength.
    pub points: Vec<BranchPoint>,
    /// The events located between them.
    pub events: Vec<BranchEvent>,
    /// Why the branch stopped.
    pub stop: String,
}

/// A point's state while continuing.
struct Current {
    z: Vec<f64>,
    tangent: Vec<f64>,
    point: BranchPoint,
}

/// Follows a branch from the corrected orbit `start` with the tangent
/// oriented along `direction`.
pub(crate) fn follow(
    shooter: &mut Shooter,
    start: Corrected,
    direction: &[f64],
    period_multiple: usize,
    options: &BranchOptions,
    reference_period: f64,
    progress: &mut dyn FnMut(&BranchPoint),
) -> Result<Branch, ContinuationError> {
    let mut branch = Branch {
        period_multiple,
        points: Vec::new(),
        events: Vec::new(),
        stop: String::new(),
    };
    let tangent = shooter.tangent(&start.jacobian, direction);
    let point = describe(shooter, &start, 0.0)?;
    progress(&point);
    let mut current = Current {
        z: start.z,
        tangent,
        point,
    };
    branch.points.push(current.point.clone());
    let first_amplitude = current.point.measures.pitch_amplitude;
    let mut ds = 0.25 * options.step;
    let min_step = 1e-7 * options.step.max(1e-3);
    loop {
        if crate::cancel::requested() {
            return Err(ContinuationError::Interrupted);
        }
        let Some(next) = advance(shooter, &current, ds) else {
            ds *= 0.5;
            if ds < min_step {
                branch.stop = format!(
                    "Newton's method failed to converge with arclength steps down to {min_step:.1e} \
                     after V = {:.6}",
                    current.point.reduced_velocity
                );
                break;
            }
            continue;
        };
        let arclength = current.point.arclength + ds;
        let point = describe(shooter, &next, arclength)?;
        let tangent = shooter.tangent(&next.jacobian, &current.tangent);
        let following = Current {
            z: next.z.clone(),
            tangent,
            point,
        };
        for kind in crossed(&current, &following) {
            if let Some(event) = locate(shooter, &current, ds, kind, branch.points.len() - 1) {
                branch.events.push(event);
            }
        }
        ds = if next.iterations <= 3 {
            (1.5 * ds).min(options.step)
        } else if next.iterations >= 6 {
            0.6 * ds
        } else {
            ds
        };
        current = following;
        progress(&current.point);
        let p = &current.point;
        let v = p.reduced_velocity;
        if v < options.speeds.0 || v > options.speeds.1 {
            branch.stop = format!("left the speed range at V = {v:.6}");
            break;
        }
        branch.points.push(p.clone());
        if p.measures.pitch_amplitude > options.max_pitch {
            branch.stop = format!(
                "pitch amplitude {:.4} rad beyond run.max_pitch_deg at V = {v:.6}",
                p.measures.pitch_amplitude
            );
            break;
        }
        if p.period > options.max_period_ratio * reference_period {
            branch.stop = format!(
                "period {:.3} beyond {} times the Hopf point's at V = {v:.6} (a homoclinic orbit?)",
                p.period, options.max_period_ratio
            );
            break;
        }
        if branch.points.len() > 3 && p.measures.pitch_amplitude < 0.5 * first_amplitude {
            branch.stop =
                format!("returned to the equilibrium near V = {v:.6} (another Hopf point)");
            break;
        }
        if branch.points.len() >= options.max_points {
            branch.stop = format!("reached {} points at V = {v:.6}", options.max_points);
            break;
        }
    }
    Ok(branch)
}

/// The corrected point at arclength `ds` along the current tangent.
fn advance(shooter: &mut Shooter, current: &Current, ds: f64) -> Option<Corrected> {
    let guess: Vec<f64> = current
        .z
        .iter()
        .zip(&current.tangent)
        .map(|(z, t)| z + ds * t)
        .collect();
    let g = shooter.field_at(&current.z);
    let target = current
        .tangent
        .iter()
        .zip(&current.z)
        .map(|(t, z)| t * z)
        .sum::<f64>()
        + ds;
    shooter.correct(&guess, &current.z, &g, &current.tangent, target)
}

/// The branch point of a corrected orbit.
pub(crate) fn describe(
    shooter: &mut Shooter,
    c: &Corrected,
    arclength: f64,
) -> Result<BranchPoint, ContinuationError> {
    let n = shooter.n();
    let (state, period, speed) = shooter.unscale(&c.z);
    let multipliers =
        Multipliers::of(&shooter.monodromy(&c.jacobian), n).ok_or(ContinuationError::Numerical(
            format!("the Floquet multipliers at V = {speed} did not converge"),
        ))?;
    let measures = shooter
        .measure(&c.z)
        .ok_or(ContinuationError::Numerical(format!(
            "the orbit at V = {speed} is not finite"
        )))?;
    Ok(BranchPoint {
        reduced_velocity: speed,
        period,
        frequency: 2.0 * std::f64::consts::PI / period,
        measures,
        stable: multipliers.stable(),
        unstable: multipliers.unstable(),
        multipliers,
        state,
        iterations: c.iterations,
        arclength,
    })
}

/// The events whose indicators differ between two points.
fn crossed(a: &Current, b: &Current) -> Vec<EventKind> {
    let mut kinds = Vec::new();
    let v = a.z.len() - 1;
    if a.tangent[v] * b.tangent[v] < 0.0 {
        kinds.push(EventKind::Fold);
    }
    let (ua, ub) = (a.point.unstable, b.point.unstable);
    if ua.real_negative != ub.real_negative {
        kinds.push(EventKind::PeriodDoubling);
    }
    if ua.complex != ub.complex {
        kinds.push(EventKind::NeimarkSacker);
    }
    kinds
}

/// The indicator of `kind` at a point.
fn indicator(kind: EventKind, tangent: &[f64], unstable: &Unstable) -> i64 {
    match kind {
        EventKind::Fold => (tangent[tangent.len() - 1] > 0.0) as i64,
        EventKind::PeriodDoubling => unstable.real_negative as i64,
        EventKind::NeimarkSacker => unstable.complex as i64,
    }
}

/// Locates an event of `kind` between `from` and the point `ds` further by
/// bisection on the arclength.
fn locate(
    shooter: &mut Shooter,
    from: &Current,
    ds: f64,
    kind: EventKind,
    after_point: usize,
) -> Option<BranchEvent> {
    let start = indicator(kind, &from.tangent, &from.point.unstable);
    let (mut lo, mut hi) = (0.0, ds);
    let (mut v_lo, mut v_hi) = (from.point.reduced_velocity, f64::NAN);
    let mut last = None;
    for it in 0..60 {
        let mid = 0.5 * (lo + hi);
        let c = advance(shooter, from, mid)?;
        let tangent = shooter.tangent(&c.jacobian, &from.tangent);
        let n = shooter.n();
        let mult = Multipliers::of(&shooter.monodromy(&c.jacobian), n)?;
        let v = c.z[n + 1] * shooter.scale[n + 1];
        if indicator(kind, &tangent, &mult.unstable()) == start {
            (lo, v_lo) = (mid, v);
        } else {
            (hi, v_hi) = (mid, v);
        }
        last = Some((c, tangent, mult));
        if it > 4 && (v_hi - v_lo).abs() < 1e-8 * v.abs() {
            break;
        }
    }
    let (c, tangent, mult) = last?;
    let n = shooter.n();
    let (_, period, speed) = shooter.unscale(&c.z);
    let measures = shooter.measure(&c.z)?;
    let (multiplier, vector) = match kind {
        EventKind::Fold => mult.critical(|m| Multipliers::is_real(m) && m.re > 0.0),
        EventKind::PeriodDoubling => mult.critical(|m| Multipliers::is_real(m) && m.re < 0.0),
        EventKind::NeimarkSacker => mult.critical(|m| !Multipliers::is_real(m) && m.im > 0.0),
    }
    .map(|(m, v)| (m, v.iter().map(|z| z.re).collect::<Vec<f64>>()))
    .unwrap_or((Complex64::new(f64::NAN, 0.0), vec![0.0; n]));
    let torus_frequency = (kind == EventKind::NeimarkSacker).then(|| multiplier.arg() / period);
    Some(BranchEvent {
        kind,
        reduced_velocity: speed,
        bracket: 0.5 * (v_hi - v_lo).abs(),
        discretisation_error: None,
        pitch_amplitude: measures.pitch_amplitude,
        frequency: 2.0 * std::f64::consts::PI / period,
        multiplier,
        torus_frequency,
        after_point,
        z: c.z,
        tangent,
        vector,
    })
}

/// The first orbit of the branch born at `hopf`: pitch `amplitude` above
/// the equilibrium at the orbit's start, with the speed and period free.
pub(crate) fn first_orbit(
    shooter: &mut Shooter,
    hopf: &HopfPoint,
    amplitude: f64,
) -> Option<Corrected> {
    let n = shooter.n();
    let eps = 0.5 * amplitude;
    let dv = -hopf.c1.re * eps * eps / hopf.crossing_rate;
    let speed = hopf.speed + dv.clamp(-0.05 * hopf.speed, 0.05 * hopf.speed);
    let mut z: Vec<f64> = (0..n)
        .map(|i| (hopf.equilibrium[i] + 2.0 * eps * hopf.eigenvector[i].re) / shooter.scale[i])
        .collect();
    z.push(
        2.0 * std::f64::consts::PI * hopf.speed / (hopf.frequency * hopf.speed) / shooter.scale[n],
    );
    z.push(speed / shooter.scale[n + 1]);
    let g = shooter.field_at(&z);
    let mut c = vec![0.0; n + 2];
    c[1] = 1.0;
    let target = (hopf.equilibrium[1] + amplitude) / shooter.scale[1];
    shooter.correct(&z.clone(), &z, &g, &c, target)
}

/// The first orbit of the period-doubled branch at `event` (a located
/// period doubling of a branch shot with `shooter`'s steps): a step
/// `offset` along the critical eigenvector, orthogonal to the branch.
pub(crate) fn doubled_orbit(
    shooter: &mut Shooter,
    event: &BranchEvent,
    offset: f64,
) -> Option<(Corrected, Vec<f64>)> {
    let n = shooter.n();
    let m = n + 2;
    let mut v: Vec<f64> = event.vector.clone();
    v.resize(m, 0.0);
    let along: f64 = v.iter().zip(&event.tangent).map(|(a, b)| a * b).sum();
    for (x, t) in v.iter_mut().zip(&event.tangent) {
        *x -= along * t;
    }
    let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
    if norm == 0.0 || !norm.is_finite() {
        return None;
    }
    v.iter_mut().for_each(|x| *x /= norm);
    let guess: Vec<f64> = event
        .z
        .iter()
        .zip(&v)
        .map(|(z, v)| z + offset * v)
        .collect();
    let g = shooter.field_at(&event.z);
    let target = v.iter().zip(&event.z).map(|(v, z)| v * z).sum::<f64>() + offset;
    shooter
        .correct(&guess, &event.z, &g, &v, target)
        .map(|c| (c, v))
}

/// The event's speed located again with `shooter` (twice the steps, say),
/// bracketed within `delta` of arclength either side of where it was
/// found; `None` when it is not found there.
pub(crate) fn relocate(shooter: &mut Shooter, event: &BranchEvent, delta: f64) -> Option<f64> {
    let z0: Vec<f64> = event
        .z
        .iter()
        .zip(&event.tangent)
        .map(|(z, t)| z - delta * t)
        .collect();
    let g = shooter.field_at(&event.z);
    let target = event
        .tangent
        .iter()
        .zip(&z0)
        .map(|(t, z)| t * z)
        .sum::<f64>();
    let c = shooter.correct(&z0, &event.z, &g, &event.tangent, target)?;
    let tangent = shooter.tangent(&c.jacobian, &event.tangent);
    let point = describe(shooter, &c, 0.0).ok()?;
    let from = Current {
        z: c.z,
        tangent,
        point,
    };
    let e = locate(shooter, &from, 2.0 * delta, event.kind, 0)?;
    (e.bracket < delta).then_some(e.reduced_velocity)
}
