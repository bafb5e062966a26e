//! Time histories of a run, column by column.

/// One row of the history: the state and loads after a step.
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepRecord {
    /// Step number (0 is the initial state).
    pub step: usize,
    /// Nondimensional time `tau`, in units of `l / U`.
    pub time: f64,
    /// Plunge, element lengths, positive up.
    pub h: f64,
    /// Pitch from the preset angle, radians, nose-up.
    pub alpha: f64,
    /// Plunge rate.
    pub h_dot: f64,
    /// Pitch rate, radians per unit time.
    pub alpha_dot: f64,
    /// Normal-force coefficient.
    pub cn: f64,
    /// Moment coefficient about the elastic axis, nose-up positive.
    pub cm: f64,
    /// Lift coefficient `cn cos(theta)`.
    pub cl: f64,
    /// Corrector iterations of this step (0 for prescribed motion).
    pub iterations: usize,
    /// Whether the corrector converged (always true for prescribed motion).
    pub converged: bool,
    /// Bound circulation plus wake circulation after the step (Kelvin: 0).
    pub total_circulation: f64,
    /// Leading-edge suction parameter `A0` of the step (thin-aerofoil
    /// theory's leading-edge singularity; a flat plate's leading edge
    /// separates beyond about 0.19).
    pub lesp: f64,
    /// Drag coefficient along the freestream, with the leading-edge
    /// suction `2 pi A0^2` of attached flow: `cn sin(theta) - 2 pi A0^2
    /// cos(theta)` (negative: thrust).
    pub cd: f64,
    /// The harvester's voltage `v` (0 without one; scaled as in
    /// [`crate::harvester`]).
    #[cfg_attr(feature = "serde", serde(default))]
    pub voltage: f64,
    /// The harvester's instantaneous electrical power `beta v^2`, in units
    /// of `K b^2 w_alpha` (`K` the coupled spring's stiffness; `K w_alpha`
    /// for the pitch).
    #[cfg_attr(feature = "serde", serde(default))]
    pub power: f64,
    /// The gust's vertical velocity over `U` at the leading edge's
    /// position at rest (0 without a gust).
    #[cfg_attr(feature = "serde", serde(default))]
    pub gust_w: f64,
    /// Flap deflection from its preset, radians, trailing edge down (0
    /// without a flap).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "crate::numerics::is_zero")
    )]
    pub beta: f64,
    /// Flap rate, radians per unit time.
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "crate::numerics::is_zero")
    )]
    pub beta_dot: f64,
    /// Hinge-moment coefficient `Ch = H / (2 rho U^2 b^2)` (0 without a
    /// flap).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "crate::numerics::is_zero")
    )]
    pub ch: f64,
}

impl StepRecord {
    /// The section's state at this step.
    pub fn state(&self) -> crate::structure::State {
        crate::structure::State {
            h: self.h,
            alpha: self.alpha,
            h_dot: self.h_dot,
            alpha_dot: self.alpha_dot,
            beta: self.beta,
            beta_dot: self.beta_dot,
        }
    }
}

/// The history of a run in structure-of-arrays form.
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[derive(Debug, Clone, Default, PartialEq)]
pub struct History {
    /// Step numbers.
    pub step: Vec<usize>,
    /// Times.
    pub time: Vec<f64>,
    /// Plunge.
    pub h: Vec<f64>,
    /// Pitch.
    pub alpha: Vec<f64>,
    /// Plunge rate.
    pub h_dot: Vec<f64>,
    /// Pitch rate.
    pub alpha_dot: Vec<f64>,
    /// Normal force.
    pub cn: Vec<f64>,
    /// Moment.
    pub cm: Vec<f64>,
    /// Lift.
    pub cl: Vec<f64>,
    /// Corrector iterations.
    pub iterations: Vec<usize>,
    /// Corrector convergence flags.
    pub converged: Vec<bool>,
    /// Kelvin residual (bound + wake circulation).
    pub total_circulation: Vec<f64>,
    /// Leading-edge suction parameter `A0`.
    #[cfg_attr(feature = "serde", serde(default))]
    pub lesp: Vec<f64>,
    /// Drag coefficient with the leading-edge suction.
    #[cfg_attr(feature = "serde", serde(default))]
    pub cd: Vec<f64>,
    /// Harvester voltage.
    #[cfg_attr(feature = "serde", serde(default))]
    pub voltage: Vec<f64>,
    /// Harvested power `beta v^2`.
    #[cfg_attr(feature = "serde", serde(default))]
    pub power: Vec<f64>,
    /// The gust at the leading edge.
    #[cfg_attr(feature = "serde", serde(default))]
    pub gust_w: Vec<f64>,
    /// Whether the section has a flap (its columns are then kept and
    /// written; without one they stay empty).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "std::ops::Not::not")
    )]
    pub has_flap: bool,
    /// Flap deflection.
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Vec::is_empty")
    )]
    pub beta: Vec<f64>,
    /// Flap rate.
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Vec::is_empty")
    )]
    pub beta_dot: Vec<f64>,
    /// Hinge-moment coefficient.
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Vec::is_empty")
    )]
    pub ch: Vec<f64>,
}

/// Mean and half peak-to-peak amplitude of a signal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeanAmplitude {
    /// Mean.
    pub mean: f64,
    /// Half of (max - min).
    pub amplitude: f64,
}

/// The Fourier sums of `x` at angular frequency `w` over its `times`:
/// `(sum x sin(w t), sum x cos(w t))`.
pub fn fourier_sums(times: &[f64], x: &[f64], w: f64) -> (f64, f64) {
    let (mut s, mut c) = (0.0, 0.0);
    for (v, t) in x.iter().zip(times) {
        s += v * (w * t).sin();
        c += v * (w * t).cos();
    }
    (s, c)
}

/// Mean and half peak-to-peak amplitude of `x`.
pub fn mean_amplitude(x: &[f64]) -> MeanAmplitude {
    if x.is_empty() {
        return MeanAmplitude {
            mean: f64::NAN,
            amplitude: f64::NAN,
        };
    }
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    MeanAmplitude {
        mean,
        amplitude: 0.5 * (hi - lo),
    }
}

impl History {
    /// Appends a row.
    pub fn push(&mut self, r: &StepRecord) {
        self.step.push(r.step);
        self.time.push(r.time);
        self.h.push(r.h);
        self.alpha.push(r.alpha);
        self.h_dot.push(r.h_dot);
        self.alpha_dot.push(r.alpha_dot);
        self.cn.push(r.cn);
        self.cm.push(r.cm);
        self.cl.push(r.cl);
        self.iterations.push(r.iterations);
        self.converged.push(r.converged);
        self.total_circulation.push(r.total_circulation);
        self.lesp.push(r.lesp);
        self.cd.push(r.cd);
        self.voltage.push(r.voltage);
        self.power.push(r.power);
        self.gust_w.push(r.gust_w);
        if self.has_flap {
            self.beta.push(r.beta);
            self.beta_dot.push(r.beta_dot);
            self.ch.push(r.ch);
        }
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.step.len()
    }

    /// Whether there is no row.
    pub fn is_empty(&self) -> bool {
        self.step.is_empty()
    }

    /// Index of the first row of the last quarter of the run (the last row
    /// for a history of fewer than four rows; 0 when empty).
    pub fn last_quarter_start(&self) -> usize {
        (self.len() - self.len() / 4).min(self.len().saturating_sub(1))
    }

    /// The first row of the statistics of a run driven at `period` (time
    /// units; `None`: not periodic): the last quarter, or for a driven run
    /// the most whole periods that fit in it (at least one, where the run
    /// holds one), so that a mean is not biased by a part period.
    pub fn statistics_start(&self, period: Option<f64>) -> usize {
        let q = self.last_quarter_start();
        let n = self.len();
        let Some(p) = period.filter(|p| p.is_finite() && *p > 0.0) else {
            return q;
        };
        if n < 2 {
            return q;
        }
        let dt = (self.time[n - 1] - self.time[0]) / (n - 1) as f64;
        let rows = p / dt;
        let periods = ((n - 1 - q) as f64 / rows).floor().max(1.0);
        let span = (periods * rows).round() as usize;
        if span >= n { q } else { n - span }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn last_quarter_is_inside_the_history() {
        let mut h = History::default();
        assert_eq!(h.last_quarter_start(), 0);
        for n in 1..10 {
            h.push(&StepRecord {
                step: n,
                ..StepRecord::default()
            });
            assert!(h.last_quarter_start() < h.len());
        }
        assert_eq!(h.last_quarter_start(), 7);
    }
}
