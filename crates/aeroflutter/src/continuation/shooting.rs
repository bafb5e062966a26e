//! The period map of a vector field by the classical fourth-order
//! Runge-Kutta scheme with a fixed number of steps per orbit (the step is
//! the period over that number, so the map is smooth in the period), and
//! the measures of one orbit from its samples.

use super::field::VectorField;

/// One sample of an orbit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time from the orbit's start, over the period.
    pub phase: f64,
    /// Plunge, semichords.
    pub h_over_b: f64,
    /// Pitch, radians.
    pub alpha: f64,
    /// Lift coefficient.
    pub cl: f64,
    /// Moment coefficient about the elastic axis.
    pub cm: f64,
    /// Leading-edge suction parameter `A0`.
    pub lesp: f64,
    /// A free flap's deflection, radians (`None` without one).
    pub beta: Option<f64>,
}

/// The state after `time` (units of `l / U`) from `y0`, in `steps` steps;
/// the samples at each step (the start included) go to `samples` when
/// given. `None` when the state stops being finite.
pub fn flow(
    field: &mut VectorField,
    y0: &[f64],
    time: f64,
    steps: usize,
    mut samples: Option<&mut Vec<Sample>>,
) -> Option<Vec<f64>> {
    let n = y0.len();
    let dt = time / steps as f64;
    let unit = 2.0 / field.case().aero.elements as f64;
    // With a free flap the coordinates are (h, alpha, beta), then rates.
    let flap = field.flap_index();
    let mut y = y0.to_vec();
    let (mut k1, mut k2, mut k3, mut k4) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut x = vec![0.0; n];
    for step in 0..steps {
        let loads = field.rates(&y, &mut k1);
        if let Some(s) = samples.as_deref_mut() {
            s.push(Sample {
                phase: step as f64 / steps as f64,
                h_over_b: y[0] * unit,
                alpha: y[1],
                cl: loads.cl,
                cm: loads.cm,
                lesp: field.leading_edge_suction(),
                beta: flap.map(|k| y[k]),
            });
        }
        for i in 0..n {
            x[i] = y[i] + 0.5 * dt * k1[i];
        }
        field.rates(&x, &mut k2);
        for i in 0..n {
            x[i] = y[i] + 0.5 * dt * k2[i];
        }
        field.rates(&x, &mut k3);
        for i in 0..n {
            x[i] = y[i] + dt * k3[i];
        }
        field.rates(&x, &mut k4);
        for i in 0..n {
            y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        if !y.iter().all(|v| v.is_finite()) {
            return None;
        }
    }
    Some(y)
}

/// Mean and dynamic amplitude (half of max - min) of a periodic sequence,
/// its extremes refined by a parabola through the neighbouring samples
/// (wrapping round the period).
pub fn mean_and_amplitude(values: &[f64]) -> (f64, f64) {
    let n = values.len();
    if n < 3 {
        return (values.first().copied().unwrap_or(0.0), 0.0);
    }
    let mean = values.iter().sum::<f64>() / n as f64;
    let mut wrapped = Vec::with_capacity(n + 2);
    wrapped.push(values[n - 1]);
    wrapped.extend_from_slice(values);
    wrapped.push(values[0]);
    let (lo, hi) = crate::analysis::lco::refined_extremes(&wrapped);
    (mean, 0.5 * (hi - lo))
}

/// The measures of one orbit.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct OrbitMeasures {
    /// Pitch amplitude (half of max - min), radians.
    pub pitch_amplitude: f64,
    /// Mean pitch, radians.
    pub pitch_mean: f64,
    /// Plunge amplitude, semichords.
    pub plunge_amplitude_over_b: f64,
    /// Mean plunge, semichords.
    pub plunge_mean_over_b: f64,
    /// Lift coefficient amplitude.
    pub cl_amplitude: f64,
    /// Moment coefficient amplitude.
    pub cm_amplitude: f64,
    /// Largest `|A0|` (leading-edge suction parameter) over the orbit.
    pub lesp_max: f64,
    /// A free flap's amplitude, radians (`None` without one).
    pub flap_amplitude: Option<f64>,
    /// Its mean, radians.
    pub flap_mean: Option<f64>,
}

impl OrbitMeasures {
    /// The measures of the samples of one whole orbit.
    pub fn of(samples: &[Sample]) -> Self {
        let col = |f: fn(&Sample) -> f64| -> Vec<f64> { samples.iter().map(f).collect() };
        let (pitch_mean, pitch_amplitude) = mean_and_amplitude(&col(|s| s.alpha));
        let (plunge_mean_over_b, plunge_amplitude_over_b) =
            mean_and_amplitude(&col(|s| s.h_over_b));
        let beta: Option<Vec<f64>> = samples.iter().map(|s| s.beta).collect();
        let flap = beta
            .filter(|b| !b.is_empty())
            .map(|b| mean_and_amplitude(&b));
        OrbitMeasures {
            pitch_amplitude,
            pitch_mean,
            plunge_amplitude_over_b,
            plunge_mean_over_b,
            cl_amplitude: mean_and_amplitude(&col(|s| s.cl)).1,
            cm_amplitude: mean_and_amplitude(&col(|s| s.cm)).1,
            lesp_max: samples.iter().fold(0.0, |m, s| m.max(s.lesp.abs())),
            flap_amplitude: flap.map(|f| f.1),
            flap_mean: flap.map(|f| f.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The refined extremes of a sampled sine are its amplitude to the
    /// parabola's error (fourth order in the spacing at an extreme).
    #[test]
    fn amplitude_of_a_coarsely_sampled_sine() {
        let n = 40;
        let v: Vec<f64> = (0..n)
            .map(|k| 0.3 + 2.0 * (2.0 * std::f64::consts::PI * (k as f64 + 0.37) / n as f64).sin())
            .collect();
        let (mean, amp) = mean_and_amplitude(&v);
        assert!((mean - 0.3).abs() < 1e-12);
        assert!((amp - 2.0).abs() < 2e-4, "{amp}");
    }
}
