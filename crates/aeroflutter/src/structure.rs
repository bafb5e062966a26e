//! Equations (4)-(5) of the paper: the section's accelerations from its
//! state and the aerodynamic loads, in the units of docs/method.md section 1
//! (lengths in bound elements `l = c / Nel`, time in `l / U`).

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

/// The structural model: section, reduced velocity, preset angle and the
/// discretisation's length unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Structure {
    /// Structural groups.
    pub section: Section,
    /// Reduced velocity `V = U / (b w_alpha)`.
    pub reduced_velocity: f64,
    /// Preset angle of attack `alpha0`, radians.
    pub preset_angle: f64,
    /// Number of bound elements `Nel` (sets the length unit, `A = 2 / Nel`).
    pub elements: usize,
}

impl Structure {
    /// Plunge and pitch accelerations `(h'', alpha'')` from equations (4)-(5),
    /// given the normal-force coefficient `cn = N / (rho U^2 b)` and the
    /// moment coefficient about the elastic axis `cm = M / (2 rho U^2 b^2)`.
    pub fn accelerations(&self, s: &State, cn: f64, cm: f64) -> (f64, f64) {
        let Section {
            mass_ratio: mu,
            frequency_ratio: wbar,
            radius_of_gyration: ra,
            cg_offset: xa,
            ..
        } = self.section;
        let a = 2.0 / self.elements as f64;
        let v2 = self.reduced_velocity * self.reduced_velocity;
        let theta = self.preset_angle + s.alpha;
        let (sin, cos) = theta.sin_cos();
        let ra2 = ra * ra;
        let pimu = std::f64::consts::PI * mu;
        let ad2 = s.alpha_dot * s.alpha_dot;
        let d = ra2 - (xa * cos) * (xa * cos);
        let hdd = (-ra2 * xa / a * sin * ad2
            - a * a * ra2 * wbar * wbar * s.h / v2
            - a * xa * ra2 * cos * s.alpha / v2
            + a * ra2 * cn * cos / pimu
            + 2.0 * a * xa * cm * cos / pimu)
            / d;
        let add = (-xa * xa * sin * cos * ad2
            - a * a * a * xa * wbar * wbar * cos * s.h / v2
            - a * a * ra2 * s.alpha / v2
            + a * a * xa * cn * cos * cos / pimu
            + 2.0 * a * a * cm / pimu)
            / d;
        (hdd, add)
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
            section: sec,
            reduced_velocity: 2.3,
            preset_angle: 0.0,
            elements: 16,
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
