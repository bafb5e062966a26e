//! Hamming's fourth-order predictor-corrector (docs/method.md section 5), with
//! its start-up steps: step 1 Euler / modified Euler (trapezoid), step 2
//! Adams-Bashforth 2 / Adams-Moulton 2, step 3 Adams-Bashforth 3 /
//! Adams-Moulton 3, then Hamming with the modifier and final correction:
//!
//! ```text
//! predictor   p = y[n-3] + (4 dt/3) (2 f[n] - f[n-1] + 2 f[n-2])
//! modifier    m = p - (112/121) (p[n] - c[n])
//! corrector   c = (9 y[n] - y[n-2] + 3 dt (f(m or c) + 2 f[n] - f[n-1])) / 8   (iterated)
//! final       y[n+1] = c + (9/121) (p - c)
//! ```
//!
//! The corrector is iterated until no component changes by more than
//! `tolerance * (1 + |c|)`, or `max_iterations` times. After each step the
//! derivative is evaluated once more at the accepted state, so the system's
//! last evaluation is always the accepted one (the UVLM relies on this to
//! shed and convect the wake of the accepted motion).
//!
//! The start-up steps are of lower order (the trapezoid's local error is
//! `O(dt^3)`), so a whole run from a single initial value converges at
//! third order; [`Hamming::from_history`] starts from four exact back values
//! and shows the scheme's own fourth order.

/// Most states an integrator carries (the section's four, an aerodynamic
/// model's and, later, a circuit's); a larger system is refused by
/// [`Hamming::new`].
pub const MAX_STATES: usize = 16;

/// A first-order system `y' = f(t, y)` of dimension `y.len()`.
pub trait OdeSystem {
    /// Error the evaluation may report.
    type Error;
    /// Writes the derivative at time `t` and trial state `y` into `f`
    /// (both of the integrator's dimension).
    fn derivative(&mut self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), Self::Error>;
}

/// Corrector iteration settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CorrectorOptions {
    /// Convergence tolerance on each component, mixed absolute/relative:
    /// `|c_k - c_{k-1}| <= tolerance * (1 + |c_k|)`.
    pub tolerance: f64,
    /// Most corrector iterations per step.
    pub max_iterations: usize,
}

impl Default for CorrectorOptions {
    fn default() -> Self {
        Self {
            tolerance: 1e-10,
            max_iterations: 20,
        }
    }
}

/// What one step did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StepReport {
    /// Corrector iterations performed.
    pub iterations: usize,
    /// Whether the corrector met its tolerance within the cap.
    pub converged: bool,
    /// Derivative evaluations (iterations plus the one at the accepted state).
    pub evaluations: usize,
}

/// One state vector of the integrator (the first `dim` components used).
type Vector = [f64; MAX_STATES];

/// The integrator state: time, step, and the back values it needs.
#[derive(Debug, Clone, PartialEq)]
pub struct Hamming {
    dim: usize,
    dt: f64,
    options: CorrectorOptions,
    t: f64,
    steps: usize,
    /// `y[n], y[n-1], y[n-2], y[n-3]` (only the first `steps + 1` are valid).
    y: [Vector; 4],
    /// `f[n], f[n-1], f[n-2]`.
    f: [Vector; 3],
    /// Predictor and final corrector of the last Hamming step (for the modifier).
    last_pc: Option<(Vector, Vector)>,
}

/// Everything a [`Hamming`] integrator needs to continue, in plain vectors
/// (for checkpoints).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct HammingState {
    /// Step size.
    pub dt: f64,
    /// Corrector tolerance.
    pub tolerance: f64,
    /// Corrector cap.
    pub max_iterations: usize,
    /// Current time.
    pub t: f64,
    /// Steps taken.
    pub steps: usize,
    /// `y[n], y[n-1], y[n-2], y[n-3]`.
    pub y: Vec<Vec<f64>>,
    /// `f[n], f[n-1], f[n-2]`.
    pub f: Vec<Vec<f64>>,
    /// Predictor and corrector of the last Hamming step.
    pub last_pc: Option<(Vec<f64>, Vec<f64>)>,
}

/// `sum_i c_i v_i` over the first `dim` components, each term added in
/// order to an accumulator that starts at zero.
fn axpy(dim: usize, terms: &[(f64, &Vector)]) -> Vector {
    let mut out = [0.0; MAX_STATES];
    for (c, v) in terms {
        for k in 0..dim {
            out[k] += c * v[k];
        }
    }
    out
}

/// A vector from the first `dim` components of `v` (`None` past
/// [`MAX_STATES`]).
fn vector(v: &[f64]) -> Option<Vector> {
    let mut out = [0.0; MAX_STATES];
    out.get_mut(..v.len())?.copy_from_slice(v);
    Some(out)
}

impl Hamming {
    /// Starts at `(t0, y0)` with `f0 = f(t0, y0)` and step `dt`.
    ///
    /// # Panics
    /// If `y0` and `f0` differ in length or exceed [`MAX_STATES`].
    pub fn new(t0: f64, y0: &[f64], f0: &[f64], dt: f64, options: CorrectorOptions) -> Self {
        assert_eq!(y0.len(), f0.len(), "state and derivative dimensions");
        let y = vector(y0).expect("at most MAX_STATES states");
        let f = vector(f0).expect("at most MAX_STATES states");
        Self {
            dim: y0.len(),
            dt,
            options,
            t: t0,
            steps: 0,
            y: [y; 4],
            f: [f; 3],
            last_pc: None,
        }
    }

    /// Starts directly with Hamming's formula from four back values
    /// `y[0..4]` at `t0, t0 + dt, t0 + 2 dt, t0 + 3 dt` and their derivatives.
    ///
    /// # Panics
    /// If the vectors differ in length or exceed [`MAX_STATES`].
    pub fn from_history(
        t0: f64,
        y: [&[f64]; 4],
        f: [&[f64]; 4],
        dt: f64,
        options: CorrectorOptions,
    ) -> Self {
        let dim = y[0].len();
        assert!(y.iter().chain(&f).all(|v| v.len() == dim));
        let v = |s: &[f64]| vector(s).expect("at most MAX_STATES states");
        Self {
            dim,
            dt,
            options,
            t: t0 + 3.0 * dt,
            steps: 3,
            y: [v(y[3]), v(y[2]), v(y[1]), v(y[0])],
            f: [v(f[3]), v(f[2]), v(f[1])],
            last_pc: None,
        }
    }

    /// Number of states.
    pub fn dimension(&self) -> usize {
        self.dim
    }

    /// Current time.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Current state `y[n]`.
    pub fn state(&self) -> &[f64] {
        &self.y[0][..self.dim]
    }

    /// Current derivative `f[n]`.
    pub fn derivative(&self) -> &[f64] {
        &self.f[0][..self.dim]
    }

    /// Steps taken.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Step size.
    pub fn step_size(&self) -> f64 {
        self.dt
    }

    /// The integrator's full state.
    pub fn save(&self) -> HammingState {
        let d = self.dim;
        HammingState {
            dt: self.dt,
            tolerance: self.options.tolerance,
            max_iterations: self.options.max_iterations,
            t: self.t,
            steps: self.steps,
            y: self.y.iter().map(|v| v[..d].to_vec()).collect(),
            f: self.f.iter().map(|v| v[..d].to_vec()).collect(),
            last_pc: self
                .last_pc
                .map(|(p, c)| (p[..d].to_vec(), c[..d].to_vec())),
        }
    }

    /// An integrator of `dim` states from a saved state (`None` if its
    /// dimensions differ).
    pub fn load(s: &HammingState, dim: usize) -> Option<Self> {
        let arr = |v: &Vec<f64>| -> Option<Vector> { (v.len() == dim).then(|| vector(v))? };
        let y: Vec<Vector> = s.y.iter().map(arr).collect::<Option<_>>()?;
        let f: Vec<Vector> = s.f.iter().map(arr).collect::<Option<_>>()?;
        let last_pc = match &s.last_pc {
            Some((p, c)) => Some((arr(p)?, arr(c)?)),
            None => None,
        };
        Some(Self {
            dim,
            dt: s.dt,
            options: CorrectorOptions {
                tolerance: s.tolerance,
                max_iterations: s.max_iterations,
            },
            t: s.t,
            steps: s.steps,
            y: y.try_into().ok()?,
            f: f.try_into().ok()?,
            last_pc,
        })
    }

    /// Advances one step of size `dt`.
    pub fn step<S: OdeSystem>(&mut self, sys: &mut S) -> Result<StepReport, S::Error> {
        let dt = self.dt;
        let d = self.dim;
        let t1 = self.t + dt;
        let [y0, y1, y2, y3] = self.y;
        let [f0, f1, f2] = self.f;
        // Predictor, and the part of the corrector that does not change.
        let (predictor, start, fixed, weight) = match self.steps {
            0 => {
                let p = axpy(d, &[(1.0, &y0), (dt, &f0)]);
                (p, p, axpy(d, &[(1.0, &y0), (0.5 * dt, &f0)]), 0.5 * dt)
            }
            1 => {
                let p = axpy(d, &[(1.0, &y0), (1.5 * dt, &f0), (-0.5 * dt, &f1)]);
                (p, p, axpy(d, &[(1.0, &y0), (0.5 * dt, &f0)]), 0.5 * dt)
            }
            2 => {
                let h = dt / 12.0;
                let p = axpy(
                    d,
                    &[
                        (1.0, &y0),
                        (23.0 * h, &f0),
                        (-16.0 * h, &f1),
                        (5.0 * h, &f2),
                    ],
                );
                (
                    p,
                    p,
                    axpy(d, &[(1.0, &y0), (8.0 * h, &f0), (-h, &f1)]),
                    5.0 * h,
                )
            }
            _ => {
                let q = 4.0 * dt / 3.0;
                let p = axpy(d, &[(1.0, &y3), (2.0 * q, &f0), (-q, &f1), (2.0 * q, &f2)]);
                let m = match &self.last_pc {
                    Some((pn, cn)) => {
                        axpy(d, &[(1.0, &p), (-112.0 / 121.0, pn), (112.0 / 121.0, cn)])
                    }
                    None => p,
                };
                let fixed = axpy(
                    d,
                    &[
                        (9.0 / 8.0, &y0),
                        (-1.0 / 8.0, &y2),
                        (6.0 * dt / 8.0, &f0),
                        (-3.0 * dt / 8.0, &f1),
                    ],
                );
                (p, m, fixed, 3.0 * dt / 8.0)
            }
        };
        let mut c = start;
        let mut fc = [0.0; MAX_STATES];
        let mut iterations = 0;
        let mut converged = false;
        while iterations < self.options.max_iterations {
            sys.derivative(t1, &c[..d], &mut fc[..d])?;
            let next = axpy(d, &[(1.0, &fixed), (weight, &fc)]);
            iterations += 1;
            let settled = (0..d)
                .all(|k| (next[k] - c[k]).abs() <= self.options.tolerance * (1.0 + next[k].abs()));
            c = next;
            if settled {
                converged = true;
                break;
            }
        }
        let accepted = if self.steps >= 3 {
            self.last_pc = Some((predictor, c));
            axpy(
                d,
                &[(1.0, &c), (9.0 / 121.0, &predictor), (-9.0 / 121.0, &c)],
            )
        } else {
            c
        };
        let mut f_new = [0.0; MAX_STATES];
        sys.derivative(t1, &accepted[..d], &mut f_new[..d])?;
        self.y = [accepted, y0, y1, y2];
        self.f = [f_new, f0, f1];
        self.t = t1;
        self.steps += 1;
        Ok(StepReport {
            iterations,
            converged,
            evaluations: iterations + 1,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::convert::Infallible;

    /// `x'' = -w^2 x`, exact solution `x = cos(w t)`.
    struct Oscillator {
        w: f64,
        evaluations: usize,
    }

    impl OdeSystem for Oscillator {
        type Error = Infallible;
        fn derivative(&mut self, _t: f64, y: &[f64], f: &mut [f64]) -> Result<(), Infallible> {
            self.evaluations += 1;
            f[0] = y[1];
            f[1] = -self.w * self.w * y[0];
            Ok(())
        }
    }

    fn exact(w: f64, t: f64) -> [f64; 2] {
        [(w * t).cos(), -w * (w * t).sin()]
    }

    fn error_from_history(dt: f64) -> f64 {
        let w = 1.3;
        let mut sys = Oscillator { w, evaluations: 0 };
        let ys = [0, 1, 2, 3].map(|i| exact(w, i as f64 * dt));
        let fs = ys.map(|y| [y[1], -w * w * y[0]]);
        let tight = CorrectorOptions {
            tolerance: 1e-15,
            max_iterations: 50,
        };
        let mut h = Hamming::from_history(
            0.0,
            ys.each_ref().map(<[f64; 2]>::as_slice),
            fs.each_ref().map(<[f64; 2]>::as_slice),
            dt,
            tight,
        );
        let t_end = 12.0;
        while h.time() < t_end - 1e-9 {
            h.step(&mut sys).unwrap();
        }
        let e = exact(w, h.time());
        (h.state()[0] - e[0]).abs().max((h.state()[1] - e[1]).abs())
    }

    fn error_from_start(dt: f64) -> f64 {
        let w = 1.3;
        let mut sys = Oscillator { w, evaluations: 0 };
        let y0 = exact(w, 0.0);
        let mut h = Hamming::new(
            0.0,
            &y0,
            &[y0[1], -w * w * y0[0]],
            dt,
            CorrectorOptions::default(),
        );
        while h.time() < 12.0 - 1e-9 {
            h.step(&mut sys).unwrap();
        }
        let e = exact(w, h.time());
        (h.state()[0] - e[0]).abs().max((h.state()[1] - e[1]).abs())
    }

    /// Hamming's corrector has local error `-(1/40) dt^5 y^(5)` (fourth
    /// order); the final correction `c + (9/121)(p - c)` removes that
    /// principal term (local extrapolation), so the accepted values converge
    /// at least at fourth order and in practice at fifth: the error ratio on
    /// halving the step is between 16 and 32.
    #[test]
    fn hamming_is_at_least_fourth_order() {
        let e = [0.04, 0.02, 0.01, 0.005].map(error_from_history);
        for w in e.windows(2) {
            let r = w[0] / w[1];
            assert!(
                (15.0..34.0).contains(&r),
                "ratio {r} ({:e} / {:e})",
                w[0],
                w[1]
            );
        }
    }

    /// From a single initial value the second-order start-up steps (local
    /// error `O(dt^3)`) dominate: third-order convergence, ratio about 8.
    #[test]
    fn start_up_steps_limit_a_cold_start_to_third_order() {
        let e = [0.02, 0.01, 0.005].map(error_from_start);
        for w in e.windows(2) {
            let r = w[0] / w[1];
            assert!(
                (7.0..9.5).contains(&r),
                "ratio {r} ({:e} / {:e})",
                w[0],
                w[1]
            );
        }
    }

    #[test]
    fn corrector_iterations_are_counted_and_capped() {
        let mut sys = Oscillator {
            w: 1.0,
            evaluations: 0,
        };
        let opts = CorrectorOptions {
            tolerance: 1e-14,
            max_iterations: 2,
        };
        let mut h = Hamming::new(0.0, &[1.0, 0.0], &[0.0, -1.0], 0.1, opts);
        let r = h.step(&mut sys).unwrap();
        assert_eq!(r.iterations, 2);
        assert!(!r.converged);
        assert_eq!(sys.evaluations, 3);
        let mut h = Hamming::new(
            0.0,
            &[1.0, 0.0],
            &[0.0, -1.0],
            0.1,
            CorrectorOptions::default(),
        );
        let r = h.step(&mut sys).unwrap();
        assert!(r.converged && r.iterations > 2 && r.iterations < 20);
    }
}
