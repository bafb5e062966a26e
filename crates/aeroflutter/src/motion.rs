//! What drives the plate: the aeroelastic response, or a prescribed motion
//! (aerodynamics only, for validation and for loads of a given motion).

use crate::aero::lattice::Pose;

/// How the plate moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Motion {
    /// Free aeroelastic response of the spring-mounted section.
    Free,
    /// Held at the preset angle from rest (the sudden start: Wagner's problem).
    Fixed,
    /// `alpha = amplitude sin(omega tau)` about the elastic axis.
    HarmonicPitch {
        /// Pitch amplitude, radians.
        amplitude: f64,
        /// Reduced frequency `k = omega b / U`.
        reduced_frequency: f64,
    },
    /// `h = amplitude sin(omega tau)` (positive up).
    HarmonicPlunge {
        /// Plunge amplitude, element lengths.
        amplitude: f64,
        /// Reduced frequency `k = omega b / U`.
        reduced_frequency: f64,
    },
    /// Pitch and plunge together at one frequency:
    /// `h = plunge_amplitude sin(omega tau)`,
    /// `alpha = pitch_amplitude sin(omega tau + phase)` (pitch leading plunge
    /// by `phase`), pitching about the elastic axis.
    HarmonicPitchPlunge {
        /// Pitch amplitude, radians.
        pitch_amplitude: f64,
        /// Plunge amplitude, **chords** (positive up), so that the motion
        /// does not change with the element count.
        plunge_amplitude: f64,
        /// Phase by which the pitch leads the plunge, radians.
        phase: f64,
        /// Reduced frequency `k = omega b / U`.
        reduced_frequency: f64,
    },
}

impl Motion {
    /// Whether the motion is computed from the structural equations.
    pub fn is_free(&self) -> bool {
        matches!(self, Motion::Free)
    }

    /// The period of a harmonic motion in time units `l / U` for a plate
    /// of `elements` elements (`None` for the free response and the fixed
    /// plate).
    pub fn period(&self, elements: usize) -> Option<f64> {
        let k = match *self {
            Motion::Free | Motion::Fixed => return None,
            Motion::HarmonicPitch {
                reduced_frequency, ..
            }
            | Motion::HarmonicPlunge {
                reduced_frequency, ..
            }
            | Motion::HarmonicPitchPlunge {
                reduced_frequency, ..
            } => reduced_frequency,
        };
        (k > 0.0).then(|| 2.0 * std::f64::consts::PI * elements as f64 / (2.0 * k))
    }

    /// The prescribed pose at nondimensional time `tau` for a plate of
    /// `elements` elements at preset angle `preset_angle` (radians), or
    /// `None` for the free response.
    pub fn pose(&self, tau: f64, elements: usize, preset_angle: f64) -> Option<Pose> {
        // omega in units of U / l: omega b / U = k, and b = Nel / 2 elements.
        let omega = |k: f64| 2.0 * k / elements as f64;
        match *self {
            Motion::Free => None,
            Motion::Fixed => Some(Pose {
                theta: preset_angle,
                ..Pose::default()
            }),
            Motion::HarmonicPitch {
                amplitude,
                reduced_frequency,
            } => {
                let w = omega(reduced_frequency);
                Some(Pose {
                    h: 0.0,
                    theta: preset_angle + amplitude * (w * tau).sin(),
                    h_dot: 0.0,
                    alpha_dot: amplitude * w * (w * tau).cos(),
                    ..Pose::default()
                })
            }
            Motion::HarmonicPlunge {
                amplitude,
                reduced_frequency,
            } => {
                let w = omega(reduced_frequency);
                Some(Pose {
                    h: amplitude * (w * tau).sin(),
                    theta: preset_angle,
                    h_dot: amplitude * w * (w * tau).cos(),
                    alpha_dot: 0.0,
                    ..Pose::default()
                })
            }
            Motion::HarmonicPitchPlunge {
                pitch_amplitude,
                plunge_amplitude,
                phase,
                reduced_frequency,
            } => {
                let w = omega(reduced_frequency);
                let h = plunge_amplitude * elements as f64;
                Some(Pose {
                    h: h * (w * tau).sin(),
                    theta: preset_angle + pitch_amplitude * (w * tau + phase).sin(),
                    h_dot: h * w * (w * tau).cos(),
                    alpha_dot: pitch_amplitude * w * (w * tau + phase).cos(),
                    ..Pose::default()
                })
            }
        }
    }

    /// The prescribed accelerations `(h'', alpha'')` at `tau` (zero for the
    /// free response and the fixed plate).
    pub fn accelerations(&self, tau: f64, elements: usize) -> (f64, f64) {
        let omega = |k: f64| 2.0 * k / elements as f64;
        match *self {
            Motion::Free | Motion::Fixed => (0.0, 0.0),
            Motion::HarmonicPitch {
                amplitude,
                reduced_frequency,
            } => {
                let w = omega(reduced_frequency);
                (0.0, -amplitude * w * w * (w * tau).sin())
            }
            Motion::HarmonicPlunge {
                amplitude,
                reduced_frequency,
            } => {
                let w = omega(reduced_frequency);
                (-amplitude * w * w * (w * tau).sin(), 0.0)
            }
            Motion::HarmonicPitchPlunge {
                pitch_amplitude,
                plunge_amplitude,
                phase,
                reduced_frequency,
            } => {
                let w = omega(reduced_frequency);
                let h = plunge_amplitude * elements as f64;
                (
                    -h * w * w * (w * tau).sin(),
                    -pitch_amplitude * w * w * (w * tau + phase).sin(),
                )
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Combined pitch and plunge: the plunge amplitude is in chords, the
    /// pitch leads by the phase, and the rates and accelerations are the
    /// time derivatives of the pose (central differences).
    #[test]
    fn pitch_plunge_kinematics() {
        let m = Motion::HarmonicPitchPlunge {
            pitch_amplitude: 0.5,
            plunge_amplitude: 1.0,
            phase: std::f64::consts::FRAC_PI_2,
            reduced_frequency: 0.377,
        };
        let (n, a0) = (40, 0.1);
        let start = m.pose(0.0, n, a0).unwrap();
        // sin(0) = 0 for the plunge, sin(pi/2) = 1 for the pitch.
        assert!(start.h.abs() < 1e-15 && (start.theta - a0 - 0.5).abs() < 1e-15);
        let w = 2.0 * 0.377 / n as f64;
        let quarter = std::f64::consts::FRAC_PI_2 / w;
        let later = m.pose(quarter, n, a0).unwrap();
        assert!((later.h - n as f64).abs() < 1e-9, "one chord: {}", later.h);
        let (t, d) = (37.0, 1e-4);
        let (p, q, r) = (
            m.pose(t - d, n, a0).unwrap(),
            m.pose(t, n, a0).unwrap(),
            m.pose(t + d, n, a0).unwrap(),
        );
        assert!(((r.h - p.h) / (2.0 * d) - q.h_dot).abs() < 1e-7);
        assert!(((r.theta - p.theta) / (2.0 * d) - q.alpha_dot).abs() < 1e-9);
        let (hdd, add) = m.accelerations(t, n);
        assert!(((r.h_dot - p.h_dot) / (2.0 * d) - hdd).abs() < 1e-9);
        assert!(((r.alpha_dot - p.alpha_dot) / (2.0 * d) - add).abs() < 1e-11);
    }
}
