//! Equations (4)-(5) of the paper: the section's accelerations from its
//! state and the aerodynamic loads, in the units of docs/method.md section 1
//! (lengths in bound elements `l = c / Nel`, time in `l / U`).

use crate::harvester::Harvester;
use crate::section::Section;

/// State of the section: plunge `h` (element lengths, positive up), pitch
/// `alpha` (radians, nose-up, measured from the preset angle) and their
/// rates per unit nondimensional time.
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct State {
    /// Plunge `h`, in element lengths, positive up.
    pub h: f64,
    /// Pitch `alpha` about the elastic axis, radians, nose-up positive.
    pub alpha: f64,
    /// Plunge rate `dh/dtau`.
    pub h_dot: f64,
    /// Pitch rate `dalpha/dtau`, radians per unit time.
    pub alpha_dot: f64,
}

impl State {
    /// The state as the integrator's vector `(h, alpha, h_dot, alpha_dot)`.
    pub fn to_array(self) -> [f64; 4] {
        [self.h, self.alpha, self.h_dot, self.alpha_dot]
    }

    /// The state from the integrator's vector `(h, alpha, h_dot, alpha_dot)`.
    pub fn from_array(y: [f64; 4]) -> Self {
        Self {
            h: y[0],
            alpha: y[1],
            h_dot: y[2],
            alpha_dot: y[3],
        }
    }
}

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

/// The structural model: section, reduced velocity, preset angle and the
/// discretisation's length unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Structure {
    /// Structural groups.
    pub section: Section,
    /// Nonlinear springs and structural damping.
    pub springs: Springs,
    /// Reduced velocity `V = U / (b w_alpha)`.
    pub reduced_velocity: f64,
    /// Preset angle of attack `alpha0`, radians.
    pub preset_angle: f64,
    /// Number of bound elements `Nel` (sets the length unit, `A = 2 / Nel`).
    pub elements: usize,
    /// The piezoelectric harvester on one spring ([`Harvester::NONE`]: none).
    pub harvester: Harvester,
}

impl Structure {
    /// Plunge and pitch accelerations `(h'', alpha'')` from equations (4)-(5),
    /// given the normal-force coefficient `cn = N / (rho U^2 b)` and the
    /// moment coefficient about the elastic axis `cm = M / (2 rho U^2 b^2)`.
    pub fn accelerations(&self, s: &State, cn: f64, cm: f64) -> (f64, f64) {
        self.accelerations_charged(s, 0.0, cn, cm)
    }

    /// [`Structure::accelerations`] with the harvester's voltage `voltage`
    /// (its force on the coupled spring, [`Harvester::deflection`]).
    pub fn accelerations_charged(&self, s: &State, voltage: f64, cn: f64, cm: f64) -> (f64, f64) {
        let Section {
            mass_ratio: mu,
            frequency_ratio: wbar,
            radius_of_gyration: ra,
            cg_offset: xa,
            heave_mass_ratio: r,
            ..
        } = self.section;
        let a = 2.0 / self.elements as f64;
        let v2 = self.reduced_velocity * self.reduced_velocity;
        let theta = self.preset_angle + s.alpha;
        let (sin, cos) = theta.sin_cos();
        let ra2 = ra * ra;
        let pimu = std::f64::consts::PI * mu;
        let ad2 = s.alpha_dot * s.alpha_dot;
        // The mass matrix [[R, -x_a cos], [-x_a cos, r_a^2]] (R the
        // heave-mass ratio; the plunge stiffness R wbar^2: w_h is the
        // heave mode's, over the whole heave mass).
        let d = r * ra2 - (xa * cos) * (xa * cos);
        // The spring deflections as the restoring terms see them (exactly
        // h and alpha for the paper's linear springs) and the damping, as
        // deflections (2 zeta w dq/dtau / w^2, in units where w_a = a / V).
        let (mut h, mut alpha) = (s.h, s.alpha);
        let sp = &self.springs;
        if !sp.is_linear() {
            h = sp.plunge(s.h, 1.0 / a).0;
            alpha = sp.pitch(s.alpha).0;
            let v_over_a = self.reduced_velocity / a;
            if sp.plunge_damping != 0.0 && wbar != 0.0 {
                h += 2.0 * sp.plunge_damping / wbar * v_over_a * s.h_dot;
            }
            if sp.pitch_damping != 0.0 {
                alpha += 2.0 * sp.pitch_damping * v_over_a * s.alpha_dot;
            }
        }
        if voltage != 0.0 {
            let (dh, dalpha) = self.harvester.deflection(voltage, a);
            h += dh;
            alpha += dalpha;
        }
        let hdd = (-ra2 * xa / a * sin * ad2
            - a * a * ra2 * r * wbar * wbar * h / v2
            - a * xa * ra2 * cos * alpha / v2
            + a * ra2 * cn * cos / pimu
            + 2.0 * a * xa * cm * cos / pimu)
            / d;
        let add = (-xa * xa * sin * cos * ad2
            - a * a * a * xa * r * wbar * wbar * cos * h / v2
            - r * a * a * ra2 * alpha / v2
            + a * a * xa * cn * cos * cos / pimu
            + r * 2.0 * a * a * cm / pimu)
            / d;
        (hdd, add)
    }

    /// How the accelerations of [`Structure::accelerations`] depend on the
    /// loads: `[[dh''/dCn, dh''/dCm], [dalpha''/dCn, dalpha''/dCm]]` at
    /// state `s` (they are affine in `Cn` and `Cm`).
    pub fn load_gains(&self, s: &State) -> [[f64; 2]; 2] {
        let Section {
            mass_ratio: mu,
            radius_of_gyration: ra,
            cg_offset: xa,
            heave_mass_ratio: r,
            ..
        } = self.section;
        let a = 2.0 / self.elements as f64;
        let cos = (self.preset_angle + s.alpha).cos();
        let ra2 = ra * ra;
        let pimu_d = std::f64::consts::PI * mu * (r * ra2 - (xa * cos) * (xa * cos));
        [
            [a * ra2 * cos / pimu_d, 2.0 * a * xa * cos / pimu_d],
            [a * a * xa * cos * cos / pimu_d, r * 2.0 * a * a / pimu_d],
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// About `theta = 0` the equations reduce to the paper's linear
    /// coefficients (8)-(10), written out independently here.
    #[test]
    fn linearised_coefficients_match_equations_8_to_10() {
        let sec = Section::TABLE1;
        let st = Structure {
            springs: Springs::default(),
            section: sec,
            reduced_velocity: 2.3,
            preset_angle: 0.0,
            elements: 16,
            harvester: Harvester::NONE,
        };
        let a: f64 = 2.0 / 16.0;
        let (ra2, xa, wb, mu) = (0.25, 0.2, 0.6, 20.0);
        let d0 = ra2 - xa * xa;
        let pimu = std::f64::consts::PI * mu;
        let v2 = 2.3f64 * 2.3;
        let c = [
            -a * a * ra2 * wb * wb / d0,
            -a * xa * ra2 / d0,
            a * ra2 / (pimu * d0),
            2.0 * a * xa / (pimu * d0),
        ];
        let dd = [
            -a.powi(3) * xa * wb * wb / d0,
            -a * a * ra2 / d0,
            a * a * xa / (pimu * d0),
            2.0 * a * a / (pimu * d0),
        ];
        let (h, al, cn, cm) = (0.3, 1e-9, 0.7, -0.2);
        let s = State {
            h,
            alpha: al,
            h_dot: 0.0,
            alpha_dot: 0.0,
        };
        let (hdd, add) = st.accelerations(&s, cn, cm);
        let hl = c[0] * h / v2 + c[1] * al / v2 + c[2] * cn + c[3] * cm;
        let al_ = dd[0] * h / v2 + dd[1] * al / v2 + dd[2] * cn + dd[3] * cm;
        assert!((hdd - hl).abs() < 1e-12 * hl.abs().max(1e-3));
        assert!((add - al_).abs() < 1e-12 * al_.abs().max(1e-3));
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
