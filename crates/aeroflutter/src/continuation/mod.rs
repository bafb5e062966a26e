//! Continuation of limit cycles: the branch of periodic orbits born at the
//! Hopf point of the static equilibrium, followed in the reduced velocity
//! with pseudo-arclength continuation (folds are passed, not stopped at),
//! with each orbit's Floquet multipliers, its stability, and the located
//! folds, period doublings (whose doubled branch is followed too) and
//! Neimark-Sacker points; the Hopf point's character from its first
//! Lyapunov coefficient.
//!
//! For a model whose states are all integrated (the Wagner model) the
//! orbits are found by single shooting on the vector field ([`field`]),
//! integrated by the classical Runge-Kutta scheme with a fixed number of
//! steps per period ([`shooting`]), the step being the period over that
//! number, so that the period map is smooth in the period. The number is
//! checked by repeating points with twice as many steps.
//!
//! Modules: [`field`] (the vector field), [`shooting`] (the period map and
//! an orbit's measures), [`hopf`] (the Hopf point and its normal form),
//! [`floquet`] (multipliers), [`branch`] (the pseudo-arclength driver).

pub mod branch;
pub mod field;
pub mod floquet;
pub mod hopf;
pub mod lattice;
pub mod shooting;

pub use branch::{Branch, BranchEvent, BranchOptions, BranchPoint};
pub use field::VectorField;
pub use hopf::HopfPoint;

use crate::Case;
use branch::{Shooter, doubled_orbit, first_orbit, follow};

/// A bifurcation of periodic orbits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventKind {
    /// A fold (saddle-node) of cycles: the branch turns back in `V`, a
    /// real multiplier through +1.
    Fold,
    /// A real multiplier through -1: cycles of twice the period are born.
    PeriodDoubling,
    /// A complex pair through the unit circle: a torus (a second
    /// frequency) is born.
    NeimarkSacker,
}

impl EventKind {
    /// `"fold"`, `"period_doubling"` or `"neimark_sacker"`.
    pub fn name(&self) -> &'static str {
        match self {
            EventKind::Fold => "fold",
            EventKind::PeriodDoubling => "period_doubling",
            EventKind::NeimarkSacker => "neimark_sacker",
        }
    }
}

/// Why a continuation could not run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ContinuationError {
    /// The case or options do not fit (a message naming the key).
    #[error("{0}")]
    Input(String),
    /// No static equilibrium at a speed (past divergence).
    #[error("no static equilibrium at V = {speed}")]
    NoEquilibrium {
        /// The speed.
        speed: f64,
    },
    /// A numerical step failed.
    #[error("{0}")]
    Numerical(String),
    /// Stopped by a request ([`crate::cancel`]).
    #[error("interrupted")]
    Interrupted,
}

/// Options of a continuation.
#[derive(Debug, Clone, PartialEq)]
pub struct ContinuationOptions {
    /// The branches' limits and steps.
    pub branch: BranchOptions,
    /// Runge-Kutta steps per period (per base period on a doubled branch).
    pub steps_per_period: usize,
    /// Pitch amplitude of the first orbit, radians.
    pub start_amplitude: f64,
    /// Whether to follow the doubled branch from each period doubling.
    pub switch_at_period_doubling: bool,
}

impl Default for ContinuationOptions {
    fn default() -> Self {
        Self {
            branch: BranchOptions {
                speeds: (0.0, f64::INFINITY),
                step: 0.05,
                max_points: 300,
                max_pitch: 60f64.to_radians(),
                max_period_ratio: 20.0,
            },
            steps_per_period: 256,
            start_amplitude: 2e-3,
            switch_at_period_doubling: true,
        }
    }
}

/// The continuation's result.
#[derive(Debug, Clone, PartialEq)]
pub struct Continuation {
    /// The Hopf point the primary branch starts from.
    pub hopf: HopfPoint,
    /// The primary branch, then any period-doubled ones.
    pub branches: Vec<Branch>,
    /// The largest relative change of a pitch amplitude, and of a period,
    /// when points were repeated with twice the steps per period.
    pub discretisation_error: (f64, f64),
    /// Runge-Kutta steps per (base) period.
    pub steps_per_period: usize,
    /// Scales of the unknowns `(y0, P, V)`.
    scale: Vec<f64>,
}

impl Continuation {
    /// The orbits of `branch` at reduced velocity `speed` (one per
    /// crossing of that speed: several where the branch folds), each
    /// corrected at exactly that speed from the branch's neighbouring
    /// points. `case` must be the one continued.
    pub fn orbits_at(
        &self,
        case: &Case,
        branch: usize,
        speed: f64,
    ) -> Result<Vec<BranchPoint>, ContinuationError> {
        let Some(b) = self.branches.get(branch) else {
            return Ok(Vec::new());
        };
        let mut field = VectorField::new(case)?;
        let n = field.dim();
        let mut scale = self.scale.clone();
        scale[n] *= b.period_multiple as f64;
        let mut shooter = Shooter {
            field: &mut field,
            steps: self.steps_per_period * b.period_multiple,
            scale,
        };
        let mut found = Vec::new();
        for w in b.points.windows(2) {
            let (p, q) = (&w[0], &w[1]);
            let (v0, v1) = (p.reduced_velocity, q.reduced_velocity);
            if (speed - v0) * (speed - v1) > 0.0 || v0 == v1 {
                continue;
            }
            let t = (speed - v0) / (v1 - v0);
            let mut z: Vec<f64> = (0..n)
                .map(|i| (p.state[i] + t * (q.state[i] - p.state[i])) / shooter.scale[i])
                .collect();
            z.push((p.period + t * (q.period - p.period)) / shooter.scale[n]);
            z.push(speed / shooter.scale[n + 1]);
            let g = shooter.field_at(&z);
            let mut c = vec![0.0; n + 2];
            c[n + 1] = 1.0;
            let target = z[n + 1];
            let corrected =
                shooter
                    .correct(&z, &z, &g, &c, target)
                    .ok_or(ContinuationError::Numerical(format!(
                        "no orbit corrected at V = {speed}"
                    )))?;
            found.push(branch::describe(&mut shooter, &corrected, p.arclength)?);
        }
        Ok(found)
    }
}

/// Follows the branch of cycles of `case` born at the Hopf point near
/// `(speed, frequency)` (reduced velocity, frequency over `w_alpha`: the
/// linear model's flutter speed). `progress` sees each new point.
pub fn continue_from_hopf(
    case: &Case,
    speed: f64,
    frequency: f64,
    options: &ContinuationOptions,
    progress: &mut dyn FnMut(&BranchPoint),
) -> Result<Continuation, ContinuationError> {
    let mut field = VectorField::new(case)?;
    let hopf = hopf::locate(&mut field, speed, frequency)?;
    let (lo, hi) = options.branch.speeds;
    if !(lo <= hopf.speed && hopf.speed <= hi) {
        return Err(ContinuationError::Input(format!(
            "--speeds {lo}:{hi}: the range does not contain the Hopf point V_F = {:.6}, where \
             the branch starts",
            hopf.speed
        )));
    }
    let n = field.dim();
    let peak = hopf
        .eigenvector
        .iter()
        .map(|z| z.norm())
        .fold(0.0, f64::max);
    let mut scale: Vec<f64> = hopf
        .eigenvector
        .iter()
        .map(|z| z.norm().max(1e-6 * peak))
        .collect();
    let period = 2.0 * std::f64::consts::PI / hopf.frequency;
    scale.push(period);
    scale.push(hopf.speed);
    let steps = options.steps_per_period;
    let mut shooter = Shooter {
        field: &mut field,
        steps,
        scale: scale.clone(),
    };
    let start = first_orbit(&mut shooter, &hopf, options.start_amplitude).ok_or(
        ContinuationError::Numerical(format!(
            "no periodic orbit of pitch amplitude {} rad near the Hopf point V_F = {:.6}",
            options.start_amplitude, hopf.speed
        )),
    )?;
    let mut direction = vec![0.0; n + 2];
    direction[1] = 1.0;
    let primary = follow(
        &mut shooter,
        start,
        &direction,
        1,
        &options.branch,
        period,
        progress,
    )?;
    let mut branches = vec![primary];
    if options.switch_at_period_doubling {
        let doublings: Vec<BranchEvent> = branches[0]
            .events
            .iter()
            .filter(|e| e.kind == EventKind::PeriodDoubling)
            .cloned()
            .collect();
        for event in doublings {
            let mut doubled_scale = scale.clone();
            doubled_scale[n] *= 2.0;
            let mut doubled = Shooter {
                field: &mut field,
                steps: 2 * steps,
                scale: doubled_scale,
            };
            let offset = 0.02;
            if let Some((start, v)) = doubled_orbit(&mut doubled, &event, offset) {
                let b = follow(
                    &mut doubled,
                    start,
                    &v,
                    2,
                    &options.branch,
                    2.0 * period,
                    progress,
                )?;
                branches.push(b);
            }
        }
    }
    let discretisation_error = refine_check(&mut field, &scale, steps, &mut branches);
    Ok(Continuation {
        hopf,
        branches,
        discretisation_error,
        steps_per_period: steps,
        scale,
    })
}

/// Repeats a few points of each branch (the last, and the middle one) at
/// their speeds and locates each event again, with twice the steps per
/// period; returns the largest relative changes of the pitch amplitude and
/// of the period, and records each event's change of speed.
fn refine_check(
    field: &mut VectorField,
    scale: &[f64],
    steps: usize,
    branches: &mut [Branch],
) -> (f64, f64) {
    let n = field.dim();
    let (mut amp, mut per) = (0.0f64, 0.0f64);
    for b in branches.iter_mut() {
        let mut s = scale.to_vec();
        s[n] *= b.period_multiple as f64;
        let mut fine = Shooter {
            field,
            steps: 2 * steps * b.period_multiple,
            scale: s,
        };
        let picks = [b.points.len() / 2, b.points.len().saturating_sub(1)];
        for &k in &picks {
            let Some(p) = b.points.get(k) else { continue };
            let mut z: Vec<f64> = (0..n).map(|i| p.state[i] / fine.scale[i]).collect();
            z.push(p.period / fine.scale[n]);
            z.push(p.reduced_velocity / fine.scale[n + 1]);
            let g = fine.field_at(&z);
            let mut c = vec![0.0; n + 2];
            c[n + 1] = 1.0;
            let target = z[n + 1];
            if let Some(corrected) = fine.correct(&z, &z, &g, &c, target)
                && let Some(m) = fine.measure(&corrected.z)
            {
                let a = p.measures.pitch_amplitude;
                amp = amp.max((m.pitch_amplitude - a).abs() / a.max(1e-12));
                let q = corrected.z[n] * fine.scale[n];
                per = per.max((q - p.period).abs() / p.period);
            }
        }
        for e in &mut b.events {
            e.discretisation_error =
                branch::relocate(&mut fine, e, 1e-3).map(|v| (v - e.reduced_velocity).abs());
        }
    }
    (amp, per)
}
