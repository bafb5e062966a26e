//! The linear model's settings: the explicit wake and the terms kept.

/// Which preset-angle-dependent terms of the linearisation are kept (all
/// by default). Switching one off shows its share of how the flutter speed
/// depends on the preset angle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Terms {
    /// The `cos(theta)`, `sin(theta)` factors of equations (4)-(5) at the
    /// equilibrium angle (off: taken at `theta = 0`).
    pub structural_trig: bool,
    /// The load perturbations proportional to the steady circulation
    /// (`G0_j dq_j`, the steady vorticity in the perturbed tangential flow).
    pub steady_circulation_loads: bool,
    /// The plate's inclination relative to the wake path (off: the wake
    /// leaves along the extended chord line, as at zero incidence).
    pub wake_inclination: bool,
    /// The `cos(theta)`, `sin(theta)` factors of the plate's kinematics in
    /// the flow (normal wash of plunge and pitch, the tangential flow).
    pub aero_trig: bool,
    /// The static offsets: linearise about the equilibrium twist
    /// `alpha0 + alpha_s` and plunge `h_s` (off: about `alpha0`, `h = 0`).
    pub static_offsets: bool,
}

impl Terms {
    /// Every term kept: the linearisation of the model.
    pub const ALL: Terms = Terms {
        structural_trig: true,
        steady_circulation_loads: true,
        wake_inclination: true,
        aero_trig: true,
        static_offsets: true,
    };
}

impl Default for Terms {
    fn default() -> Self {
        Self::ALL
    }
}

/// Settings of the linear model.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct LinearOptions {
    /// Length of the explicit perturbation wake, chords behind the
    /// trailing edge (`linear.wake_length`).
    pub wake_length: f64,
    /// Add the far wake beyond `wake_length` in closed form (a straight
    /// wake convected with the freestream; `linear.far_wake`).
    pub far_wake: bool,
    /// The explicit wake is made at least this many wavelengths of the
    /// mode sought long (`linear.wake_wavelengths`; 0: `wake_length`
    /// only), where the stability analysis knows its frequency: the far
    /// wake's asymptotic sum is accurate only well downstream of the
    /// plate in wavelengths, so a fixed length in chords is too short at
    /// low reduced frequency ([`LinearOptions::for_mode`]).
    pub wake_wavelengths: f64,
    /// Terms kept in the linearisation.
    pub terms: Terms,
}

/// Longest explicit wake [`LinearOptions::for_mode`] asks for, chords (a
/// branch close to a real root, whose wavelength is unbounded).
pub const MAX_MODE_WAKE_LENGTH: f64 = 1000.0;

impl LinearOptions {
    /// The explicit wake length, chords, for a mode of frequency
    /// `frequency` (over `w_alpha`) at reduced velocity `speed`: at least
    /// `wake_length`, and `wake_wavelengths` wavelengths `pi V / w` chords
    /// (the reduced frequency `k = w / V` on the semichord), up to
    /// [`MAX_MODE_WAKE_LENGTH`].
    pub fn mode_wake_length(&self, speed: f64, frequency: f64) -> f64 {
        let w = frequency.abs();
        if self.wake_wavelengths <= 0.0 || !(w > 0.0 && speed > 0.0) {
            return self.wake_length;
        }
        let wavelength = std::f64::consts::PI * speed / w;
        (self.wake_wavelengths * wavelength)
            .min(MAX_MODE_WAKE_LENGTH)
            .max(self.wake_length)
    }

    /// These options with the explicit wake of [`Self::mode_wake_length`].
    #[must_use]
    pub fn for_mode(&self, speed: f64, frequency: f64) -> Self {
        Self {
            wake_length: self.mode_wake_length(speed, frequency),
            ..*self
        }
    }
}

impl Default for LinearOptions {
    fn default() -> Self {
        Self {
            wake_length: 20.0,
            far_wake: true,
            wake_wavelengths: 3.0,
            terms: Terms::ALL,
        }
    }
}
