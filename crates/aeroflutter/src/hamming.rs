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

/// A first-order system `y' = f(t, y)` of dimension `N`.
pub trait OdeSystem<const N: usize> {
    /// Error the evaluation may report.
    type Error;
    /// The derivative at time `t` and trial state `y`.
    fn derivative(&mut self, t: f64, y: &[f64; N]) -> Result<[f64; N], Self::Error>;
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

/// The integrator state: time, step, and the back values it needs.
#[derive(Debug, Clone, PartialEq)]
pub struct Hamming<const N: usize> {
    dt: f64,
    options: CorrectorOptions,
    t: f64,
    steps: usize,
    /// `y[n], y[n-1], y[n-2], y[n-3]` (only the first `steps + 1` are valid).
    y: [[f64; N]; 4],
    /// `f[n], f[n-1], f[n-2]`.
    f: [[f64; N]; 3],
    /// Predictor and final corrector of the last Hamming step (for the modifier).
    last_pc: Option<([f64; N], [f64; N])>,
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

fn axpy<const N: usize>(terms: &[(f64, &[f64; N])]) -> [f64; N] {
    let mut out = [0.0; N];
    for (c, v) in terms {
        for k in 0..N {
            out[k] += c * v[k];
        }
    }
    out
}

impl<const N: usize> Hamming<N> {
    /// Starts at `(t0, y0)` with `f0 = f(t0, y0)` and step `dt`.
    pub fn new(t0: f64, y0: [f64; N], f0: [f64; N], dt: f64, options: CorrectorOptions) -> Self {
        Self {
            dt,
            options,
            t: t0,
            steps: 0,
            y: [y0; 4],
            f: [f0; 3],
            last_pc: None,
        }
    }

    /// Starts directly with Hamming's formula from four back values
    /// `y[0..4]` at `t0, t0 + dt, t0 + 2 dt, t0 + 3 dt` and their derivatives.
    pub fn from_history(
        t0: f64,
        y: [[f64; N]; 4],
        f: [[f64; N]; 4],
        dt: f64,
        options: CorrectorOptions,
    ) -> Self {
        Self {
            dt,
            options,
            t: t0 + 3.0 * dt,
            steps: 3,
            y: [y[3], y[2], y[1], y[0]],
            f: [f[3], f[2], f[1]],
            last_pc: None,
        }
    }

    /// Current time.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Current state `y[n]`.
    pub fn state(&self) -> &[f64; N] {
        &self.y[0]
    }

    /// Current derivative `f[n]`.
    pub fn derivative(&self) -> &[f64; N] {
        &self.f[0]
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
        HammingState {
            dt: self.dt,
            tolerance: self.options.tolerance,
            max_iterations: self.options.max_iterations,
            t: self.t,
            steps: self.steps,
            y: self.y.iter().map(|v| v.to_vec()).collect(),
            f: self.f.iter().map(|v| v.to_vec()).collect(),
            last_pc: self.last_pc.map(|(p, c)| (p.to_vec(), c.to_vec())),
        }
    }

    /// An integrator from a saved state (`None` if the dimensions differ).
    pub fn load(s: &HammingState) -> Option<Self> {
        let arr = |v: &Vec<f64>| -> Option<[f64; N]> { v.as_slice().try_into().ok() };
        let y: Vec<[f64; N]> = s.y.iter().map(arr).collect::<Option<_>>()?;
        let f: Vec<[f64; N]> = s.f.iter().map(arr).collect::<Option<_>>()?;
        let last_pc = match &s.last_pc {
            Some((p, c)) => Some((arr(p)?, arr(c)?)),
            None => None,
        };
        Some(Self {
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
    pub fn step<S: OdeSystem<N>>(&mut self, sys: &mut S) -> Result<StepReport, S::Error> {
        let dt = self.dt;
        let t1 = self.t + dt;
        let [y0, y1, y2, y3] = self.y;
        let [f0, f1, f2] = self.f;
        // Predictor, and the part of the corrector that does not change.
        let (predictor, start, fixed, weight) = match self.steps {
            0 => {
                let p = axpy(&[(1.0, &y0), (dt, &f0)]);
                (p, p, axpy(&[(1.0, &y0), (0.5 * dt, &f0)]), 0.5 * dt)
            }
            1 => {
                let p = axpy(&[(1.0, &y0), (1.5 * dt, &f0), (-0.5 * dt, &f1)]);
                (p, p, axpy(&[(1.0, &y0), (0.5 * dt, &f0)]), 0.5 * dt)
            }
            2 => {
                let h = dt / 12.0;
                let p = axpy(&[
                    (1.0, &y0),
                    (23.0 * h, &f0),
                    (-16.0 * h, &f1),
                    (5.0 * h, &f2),
                ]);
                (
                    p,
                    p,
                    axpy(&[(1.0, &y0), (8.0 * h, &f0), (-h, &f1)]),
                    5.0 * h,
                )
            }
            _ => {
                let q = 4.0 * dt / 3.0;
                let p = axpy(&[(1.0, &y3), (2.0 * q, &f0), (-q, &f1), (2.0 * q, &f2)]);
                let m = match &self.last_pc {
                    Some((pn, cn)) => axpy(&[(1.0, &p), (-112.0 / 121.0, pn), (112.0 / 121.0, cn)]),
                    None => p,
                };
                let fixed = axpy(&[
                    (9.0 / 8.0, &y0),
                    (-1.0 / 8.0, &y2),
                    (6.0 * dt / 8.0, &f0),
                    (-3.0 * dt / 8.0, &f1),
                ]);
                (p, m, fixed, 3.0 * dt / 8.0)
            }
        };
        let mut c = start;
        let mut iterations = 0;
        let mut converged = false;
        while iterations < self.options.max_iterations {
            let fc = sys.derivative(t1, &c)?;
            let next = axpy(&[(1.0, &fixed), (weight, &fc)]);
            iterations += 1;
            let settled = (0..N)
                .all(|k| (next[k] - c[k]).abs() <= self.options.tolerance * (1.0 + next[k].abs()));
            c = next;
            if settled {
                converged = true;
                break;
            }
        }
        let accepted = if self.steps >= 3 {
            self.last_pc = Some((predictor, c));
            axpy(&[(1.0, &c), (9.0 / 121.0, &predictor), (-9.0 / 121.0, &c)])
        } else {
            c
        };
        let f_new = sys.derivative(t1, &accepted)?;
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

    impl OdeSystem<2> for Oscillator {
        type Error = Infallible;
        fn derivative(&mut self, _t: f64, y: &[f64; 2]) -> Result<[f64; 2], Infallible> {
            self.evaluations += 1;
            Ok([y[1], -self.w * self.w * y[0]])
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
        let mut h = Hamming::from_history(0.0, ys, fs, dt, tight);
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
            y0,
            [y0[1], -w * w * y0[0]],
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
        let mut h = Hamming::new(0.0, [1.0, 0.0], [0.0, -1.0], 0.1, opts);
        let r = h.step(&mut sys).unwrap();
        assert_eq!(r.iterations, 2);
        assert!(!r.converged);
        assert_eq!(sys.evaluations, 3);
        let mut h = Hamming::new(
            0.0,
            [1.0, 0.0],
            [0.0, -1.0],
            0.1,
            CorrectorOptions::default(),
        );
        let r = h.step(&mut sys).unwrap();
        assert!(r.converged && r.iterations > 2 && r.iterations < 20);
    }
}
