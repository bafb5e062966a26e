//! The load guard: steps whose lift or moment coefficient is far beyond
//! what the flow at that step can carry, the mark of a free vortex passing
//! through the plate's control points (a core too small for the vortices
//! shed at the leading edge) or of a motion the step does not resolve.
//!
//! The bound is tied to the flow: [`LOAD_BOUND_FACTOR`] times the steady
//! flat plate's lift `2 pi sin(a)` at the step's largest incidence `a`
//! (the preset and elastic pitch, the plunge rate's and the pitch rate's
//! angles and the gust's, added in magnitude, at most 90 deg), and at
//! least that of [`MIN_INCIDENCE`]. The paper's attached cycles reach a
//! quarter of it (0.23 at V = 2.21 and 2.90, 4 deg); the spikes of a leading-edge vortex crossing a control
//! point exceed it a hundredfold.

/// How many times the steady plate's lift a load may reach before it
/// counts as a spike.
pub const LOAD_BOUND_FACTOR: f64 = 10.0;

/// The smallest incidence the bound is taken at, radians (10 deg): a
/// plate near zero incidence still carries the loads of its disturbances,
/// and a cycle's lift lags its incidence (with a floor of 3 deg the
/// paper's attached cycles at V = 2.21 and 2.90 reached half the bound,
/// where the lift peaks as the incidence passes through zero).
pub const MIN_INCIDENCE: f64 = 0.17453292519943295;

/// The largest incidence of a step, radians: `|preset + alpha| + |h_dot| +
/// |(1/2 - a) b alpha_dot| + |w_gust|`, rates in units of the flow speed
/// (`b` the semichord and `a` the elastic axis, in the rates' length
/// unit), at most `pi / 2`.
pub fn incidence(pitch: f64, plunge_rate: f64, pitch_rate_term: f64, gust: f64) -> f64 {
    (pitch.abs() + plunge_rate.abs() + pitch_rate_term.abs() + gust.abs())
        .min(std::f64::consts::FRAC_PI_2)
}

/// The incidence of a step of a section with preset angle `preset`,
/// pitch `alpha`, plunge rate `h_dot` and pitch rate `alpha_dot` (in the
/// lattice's units: lengths in element lengths, time in element lengths
/// over the flow speed) and gust `w` (over the flow speed): the pitch
/// rate's angle is taken at the three-quarter chord, `(1/2 - a) b
/// alpha_dot` for the elastic axis `a` and semichord `b`.
pub fn step_incidence(
    preset: f64,
    (alpha, h_dot, alpha_dot): (f64, f64, f64),
    (a, b): (f64, f64),
    w: f64,
) -> f64 {
    incidence(preset + alpha, h_dot, (0.5 - a) * b * alpha_dot, w)
}

/// The bound on `|cl|` and `|cm|` at incidence `a` (radians).
pub fn load_bound(a: f64) -> f64 {
    LOAD_BOUND_FACTOR * 2.0 * std::f64::consts::PI * a.max(MIN_INCIDENCE).sin()
}

/// The spikes of a run.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct LoadSpikes {
    /// Steps whose `|cl|` or `|cm|` exceeded the bound.
    pub count: usize,
    /// The first of them.
    pub first_step: Option<usize>,
    /// The largest `|cl|` or `|cm|` over its bound (below 1: no spike).
    pub worst_ratio: f64,
}

impl LoadSpikes {
    /// Counts one step: `cl`, `cm` at incidence `a`.
    pub fn add(&mut self, step: usize, cl: f64, cm: f64, a: f64) {
        let ratio = cl.abs().max(cm.abs()) / load_bound(a);
        self.worst_ratio = self.worst_ratio.max(ratio);
        if ratio > 1.0 {
            self.count += 1;
            self.first_step.get_or_insert(step);
        }
    }
}

/// The pitch turn per step above which shedding is not resolved, radians
/// (1 deg).
pub const MAX_TURN_PER_STEP: f64 = 0.017453292519943295;

/// The turn per step the LDVM sizes its step for, radians (a third of a
/// degree; Ramesh et al. 2014).
pub const LDVM_TURN_PER_STEP: f64 = 0.005817764173314432;

/// Whether the step resolves the pitch motion for leading-edge shedding:
/// `None` when the largest turn per step of `pitch` (radians, one value
/// per step) is at most [`MAX_TURN_PER_STEP`], else the largest turn and
/// the time step (in the units of `time_step`) that would turn by
/// [`LDVM_TURN_PER_STEP`].
pub fn unresolved_turn(pitch: &[f64], time_step: f64) -> Option<(f64, f64)> {
    let turn = pitch
        .windows(2)
        .map(|w| (w[1] - w[0]).abs())
        .fold(0.0, f64::max);
    (turn > MAX_TURN_PER_STEP).then(|| (turn, time_step * LDVM_TURN_PER_STEP / turn))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bound_follows_the_incidence_and_counts_spikes() {
        // A plate at 16 deg: ten times 2 pi sin(16 deg) = 17.3.
        let a = 16f64.to_radians();
        assert!((load_bound(a) - 17.319).abs() < 1e-3);
        // At rest the floor of 10 deg holds: 10.91.
        assert!((load_bound(0.0) - 10.911).abs() < 1e-3);
        assert_eq!(incidence(1.0, 1.0, 0.0, 0.0), std::f64::consts::FRAC_PI_2);
        let mut s = LoadSpikes::default();
        s.add(1, 1.4, 0.1, a);
        s.add(2, 1879.0, 0.3, a);
        s.add(3, -814.0, 0.2, a);
        assert_eq!((s.count, s.first_step), (2, Some(2)));
        assert!(s.worst_ratio > 100.0);
    }

    #[test]
    fn an_unresolved_turn_names_the_step_that_resolves_it() {
        // Case 3A at 20 elements and dtau = 1: 76.33 deg at k = 0.377 (a
        // semichord of 10 steps) turns by up to 2.88 deg a step.
        let w = 0.377 / 10.0;
        let a = 76.33f64.to_radians();
        let pitch: Vec<f64> = (0..400).map(|k| a * (w * k as f64).sin()).collect();
        let (turn, step) = unresolved_turn(&pitch, 1.0).unwrap();
        assert!(
            (turn.to_degrees() - 2.877).abs() < 0.01,
            "{}",
            turn.to_degrees()
        );
        assert!((step - 0.1159).abs() < 1e-3, "{step}");
        let slow: Vec<f64> = pitch.iter().map(|p| 0.1 * p).collect();
        assert_eq!(unresolved_turn(&slow, 1.0), None);
    }
}
