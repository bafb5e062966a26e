//! The section's structure: its generalised coordinates (plunge, pitch
//! and, with a flap, the flap's deflection), springs and equations of
//! motion, in the units of docs/method.md section 1 (lengths in bound
//! elements `l = c / Nel`, time in `l / U`).
//!
//! The pitch-plunge section runs the paper's equations (4)-(5) as written
//! ([`Structure::accelerations`]); a section with a flap runs Lagrange's
//! form of the same mechanics for all three coordinates ([`lagrange`]).
//! The two agree to round-off on the pitch-plunge section (a test), and
//! keeping the first verbatim keeps every two-degree result unchanged to
//! the last bit.

use crate::harvester::Harvester;
use crate::section::Section;

pub mod lagrange;
mod springs;

pub use crate::section::mass_matrix_at;
pub use springs::Springs;

/// One generalised coordinate of the section.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Coordinate {
    /// Plunge `h`, positive up.
    Plunge,
    /// Pitch `alpha` about the elastic axis, nose-up positive.
    Pitch,
    /// Flap deflection `beta` about the hinge, trailing edge down positive.
    Flap,
}

impl Coordinate {
    /// The coordinate's name in the history columns (`h`, `alpha`, `beta`).
    pub fn name(self) -> &'static str {
        match self {
            Coordinate::Plunge => "h",
            Coordinate::Pitch => "alpha",
            Coordinate::Flap => "beta",
        }
    }

    /// Its rate's name (`h_dot`, `alpha_dot`, `beta_dot`).
    pub fn rate_name(self) -> &'static str {
        match self {
            Coordinate::Plunge => "h_dot",
            Coordinate::Pitch => "alpha_dot",
            Coordinate::Flap => "beta_dot",
        }
    }

    /// The coordinates of a section with or without a flap, in the order
    /// of the integrated state.
    pub fn of(flap: bool) -> &'static [Coordinate] {
        if flap {
            &[Coordinate::Plunge, Coordinate::Pitch, Coordinate::Flap]
        } else {
            &[Coordinate::Plunge, Coordinate::Pitch]
        }
    }
}

/// State of the section: plunge `h` (element lengths, positive up), pitch
/// `alpha` (radians, nose-up, measured from the preset angle), the flap's
/// deflection `beta` (radians, trailing edge down, from its preset; zero
/// without a flap) and their rates per unit nondimensional time.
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
    /// Flap deflection `beta` about the hinge, radians, trailing edge down
    /// positive, from the flap's preset angle (0 without a flap).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "crate::numerics::is_zero")
    )]
    pub beta: f64,
    /// Flap rate `dbeta/dtau`, radians per unit time.
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "crate::numerics::is_zero")
    )]
    pub beta_dot: f64,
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
            ..Self::default()
        }
    }

    /// Coordinate `c`'s value.
    pub fn q(&self, c: Coordinate) -> f64 {
        match c {
            Coordinate::Plunge => self.h,
            Coordinate::Pitch => self.alpha,
            Coordinate::Flap => self.beta,
        }
    }

    /// Coordinate `c`'s rate.
    pub fn q_dot(&self, c: Coordinate) -> f64 {
        match c {
            Coordinate::Plunge => self.h_dot,
            Coordinate::Pitch => self.alpha_dot,
            Coordinate::Flap => self.beta_dot,
        }
    }

    /// Sets coordinate `c` and its rate.
    pub fn set(&mut self, c: Coordinate, q: f64, q_dot: f64) {
        match c {
            Coordinate::Plunge => (self.h, self.h_dot) = (q, q_dot),
            Coordinate::Pitch => (self.alpha, self.alpha_dot) = (q, q_dot),
            Coordinate::Flap => (self.beta, self.beta_dot) = (q, q_dot),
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
    /// The section's coordinates, in the order of the integrated state.
    pub fn coordinates(&self) -> &'static [Coordinate] {
        let free = self
            .section
            .flap
            .is_some_and(|f| f.motion == crate::section::FlapMotion::Free);
        Coordinate::of(free)
    }

    /// The number of the section's coordinates (2, or 3 with a flap).
    pub fn dof(&self) -> usize {
        self.coordinates().len()
    }

    /// The plate's pose (its geometry and velocities, what the aerodynamic
    /// models see) for the section's state `s`: the one map from the
    /// coordinates to the geometry.
    pub fn pose(&self, s: &State) -> crate::aero::Pose {
        let flap = self.section.flap.map_or(0.0, |f| f.preset_angle);
        crate::aero::Pose {
            h: s.h,
            theta: self.preset_angle + s.alpha,
            h_dot: s.h_dot,
            alpha_dot: s.alpha_dot,
            beta: if self.section.flap.is_some() {
                flap + s.beta
            } else {
                0.0
            },
            beta_dot: s.beta_dot,
        }
    }

    /// The section's state of a pose ([`Structure::pose`]'s inverse).
    pub fn state_of(&self, pose: &crate::aero::Pose) -> State {
        let flap = self.section.flap.map_or(0.0, |f| f.preset_angle);
        State {
            h: pose.h,
            alpha: pose.theta - self.preset_angle,
            h_dot: pose.h_dot,
            alpha_dot: pose.alpha_dot,
            beta: if self.section.flap.is_some() {
                pose.beta - flap
            } else {
                0.0
            },
            beta_dot: pose.beta_dot,
        }
    }

    /// The accelerations of every coordinate (`h''`, `alpha''`, `beta''`;
    /// `beta'' = 0` without a flap) under the loads `loads` (the vertical
    /// force `Cl`, the moment about the elastic axis `Cm` and the hinge
    /// moment `Ch`) and the harvester's voltage: the paper's equations
    /// (4)-(5) for the pitch-plunge section (where `Cl` enters as its normal
    /// force's projection `Cn cos(theta)`), Lagrange's form with a flap.
    pub fn generalised_accelerations(
        &self,
        s: &State,
        voltage: f64,
        loads: &crate::aero::Loads,
    ) -> [f64; 3] {
        if self.section.flap.is_none() {
            let (hdd, add) = self.accelerations_charged(s, voltage, loads.cn, loads.cm);
            [hdd, add, 0.0]
        } else {
            lagrange::accelerations(self, s, voltage, [loads.cl, loads.cm, loads.ch])
        }
    }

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
            ..State::default()
        };
        let (hdd, add) = st.accelerations(&s, cn, cm);
        let hl = c[0] * h / v2 + c[1] * al / v2 + c[2] * cn + c[3] * cm;
        let al_ = dd[0] * h / v2 + dd[1] * al / v2 + dd[2] * cn + dd[3] * cm;
        assert!((hdd - hl).abs() < 1e-12 * hl.abs().max(1e-3));
        assert!((add - al_).abs() < 1e-12 * al_.abs().max(1e-3));
    }
}
