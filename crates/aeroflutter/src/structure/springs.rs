//! The section's springs per coordinate: the restoring laws (cubic,
//! quadratic, quintic, freeplay) and the viscous damping ratios.

/// Nonlinear springs and viscous damping of the section (all zero: the
/// paper's linear, undamped structure).
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Springs {
    /// Cubic pitch stiffness `c`: the restoring moment is `k_a (g + q g^2 +
    /// c g^3)` with `g` the spring's deflection (`alpha`, or `alpha` less
    /// the freeplay). Positive hardens, negative softens.
    pub pitch_cubic: f64,
    /// Quadratic pitch stiffness `q` (per radian): the restoring moment
    /// gains `k_a q g^2`, stiffer on one side than the other (a rig's
    /// asymmetric spring): the equilibrium shifts and the cycles are
    /// asymmetric.
    #[cfg_attr(feature = "serde", serde(default))]
    pub pitch_quadratic: f64,
    /// Quintic pitch stiffness `c5`: the restoring moment gains
    /// `k_a c5 g^5` (with a softening cubic, a hardening quintic bounds the
    /// cycles of a subcritical Hopf bifurcation).
    #[cfg_attr(feature = "serde", serde(default))]
    pub pitch_quintic: f64,
    /// Cubic plunge stiffness: the restoring force is `k_h (h + c h^3 / b^2)`.
    pub plunge_cubic: f64,
    /// Pitch freeplay half-width `delta`, radians: no pitch stiffness for
    /// `|alpha| < delta`; outside, the spring deflects by `|alpha| - delta`
    /// (the moment is continuous, its slope jumps).
    pub pitch_freeplay: f64,
    /// Viscous pitch damping ratio `zeta_a` (moment `2 zeta_a w_a I_a alpha'`).
    pub pitch_damping: f64,
    /// Viscous plunge damping ratio `zeta_h` (force `2 zeta_h w_h m h'`).
    pub plunge_damping: f64,
    /// Cubic flap stiffness: the hinge's restoring moment is `k_b (g + c
    /// g^3)` with `g` the spring's deflection (`beta`, or `beta` less the
    /// freeplay).
    #[cfg_attr(feature = "serde", serde(default))]
    pub flap_cubic: f64,
    /// Flap freeplay half-width, radians: no hinge stiffness for `|beta| <
    /// delta_beta`.
    #[cfg_attr(feature = "serde", serde(default))]
    pub flap_freeplay: f64,
    /// Viscous flap damping ratio `zeta_b` (hinge moment `2 zeta_b w_b I_b
    /// beta'`).
    #[cfg_attr(feature = "serde", serde(default))]
    pub flap_damping: f64,
}

impl Springs {
    /// Whether every term is zero (the linear, undamped structure).
    pub fn is_linear(&self) -> bool {
        *self == Springs::default()
    }

    /// The pitch spring's restoring function `f(alpha)` (the moment over
    /// `k_a`) and its slope.
    pub fn pitch(&self, alpha: f64) -> (f64, f64) {
        let (g, dg) = if self.pitch_freeplay != 0.0 {
            if alpha.abs() <= self.pitch_freeplay {
                (0.0, 0.0)
            } else {
                (alpha - self.pitch_freeplay.copysign(alpha), 1.0)
            }
        } else {
            (alpha, 1.0)
        };
        let (g1, dg1) = if self.pitch_quadratic != 0.0 {
            let q = self.pitch_quadratic;
            (g + q * g * g, dg * (1.0 + 2.0 * q * g))
        } else {
            (g, dg)
        };
        let (f, df) = if self.pitch_cubic != 0.0 {
            let c = self.pitch_cubic;
            (g1 + c * g * g * g, dg1 + dg * 3.0 * c * g * g)
        } else {
            (g1, dg1)
        };
        if self.pitch_quintic != 0.0 {
            let c5 = self.pitch_quintic;
            let g4 = g * g * g * g;
            (f + c5 * g4 * g, df + dg * 5.0 * c5 * g4)
        } else {
            (f, df)
        }
    }

    /// The flap spring's restoring function `f(beta)` (the hinge moment
    /// over `k_b`) and its slope: the pitch spring's law with the flap's
    /// cubic and freeplay.
    pub fn flap(&self, beta: f64) -> (f64, f64) {
        Springs {
            pitch_cubic: self.flap_cubic,
            pitch_freeplay: self.flap_freeplay,
            ..Springs::default()
        }
        .pitch(beta)
    }

    /// The first key with a freeplay (`structure.pitch_freeplay_deg`,
    /// `flap.freeplay_deg`), for the analyses that refuse one by name.
    pub fn freeplay_key(&self) -> Option<&'static str> {
        if self.pitch_freeplay != 0.0 {
            Some("structure.pitch_freeplay_deg")
        } else if self.flap_freeplay != 0.0 {
            Some("flap.freeplay_deg")
        } else {
            None
        }
    }

    /// The plunge spring's restoring function `f(h)` (the force over
    /// `k_h`, element lengths) and its slope; `b` the semichord.
    pub fn plunge(&self, h: f64, b: f64) -> (f64, f64) {
        if self.plunge_cubic != 0.0 {
            let c = self.plunge_cubic / (b * b);
            (h + c * h * h * h, 1.0 + 3.0 * c * h * h)
        } else {
            (h, 1.0)
        }
    }
}

#[cfg(test)]
mod spring_tests {
    use super::Springs;

    /// The restoring functions: linear by default, cubic, freeplay
    /// (zero inside, continuous at its ends), and their slopes.
    #[test]
    fn restoring_functions() {
        let linear = Springs::default();
        assert_eq!(linear.pitch(0.3), (0.3, 1.0));
        assert_eq!(linear.plunge(2.0, 10.0), (2.0, 1.0));
        let cubic = Springs {
            pitch_cubic: 2.0,
            plunge_cubic: 1.0,
            ..Springs::default()
        };
        let (f, k) = cubic.pitch(0.1);
        assert!((f - (0.1 + 2.0 * 1e-3)).abs() < 1e-15 && (k - 1.06).abs() < 1e-15);
        let (f, k) = cubic.plunge(2.0, 10.0);
        assert!((f - (2.0 + 8.0 / 100.0)).abs() < 1e-15 && (k - 1.12).abs() < 1e-15);
        let free = Springs {
            pitch_freeplay: 0.01,
            ..Springs::default()
        };
        assert_eq!(free.pitch(0.005), (0.0, 0.0));
        assert_eq!(free.pitch(-0.01), (0.0, 0.0));
        let (f, k) = free.pitch(-0.03);
        assert!((f + 0.02).abs() < 1e-15 && k == 1.0);
        // Continuous at the freeplay's end.
        assert!(free.pitch(0.01 + 1e-12).0.abs() < 2e-12);
    }
}
