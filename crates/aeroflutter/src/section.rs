//! Structural parameters of the pitch-plunge typical section.

use crate::error::{Checker, InvalidParameters};

/// The five nondimensional structural groups of the paper (its Table 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Mass ratio `mu = m / (pi rho b^2)`.
    pub mass_ratio: f64,
    /// Plunge-to-pitch natural frequency ratio `wbar = w_h / w_alpha`.
    pub frequency_ratio: f64,
    /// Radius of gyration about the elastic axis `r_a`, in semichords.
    pub radius_of_gyration: f64,
    /// Elastic axis position `a`, in semichords aft of mid-chord (negative ahead).
    pub elastic_axis: f64,
    /// Centre-of-gravity offset `x_a`, in semichords aft of the elastic axis.
    pub cg_offset: f64,
    /// Heave-mass ratio `m_T / m_w`: everything that moves in plunge (the
    /// wing and its support) over the wing's mass `m` (1: the paper's
    /// section, whose whole mass pitches). `mu`, `r_a` and `x_a` are the
    /// wing's; `w_h = sqrt(k_h / m_T)`.
    pub heave_mass_ratio: f64,
    /// The trailing-edge flap, a third degree of freedom (`None`: the
    /// pitch-plunge section).
    pub flap: Option<Flap>,
}

/// A trailing-edge flap hinged on the section (Theodorsen's notation,
/// NACA Report 496): its deflection `beta` is positive trailing edge down,
/// in the sense of the pitch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flap {
    /// Hinge position `c`, semichords aft of mid-chord (`-1 < c < 1`), as
    /// the case gives it.
    pub hinge: f64,
    /// Uncoupled flap frequency over the pitch frequency,
    /// `w_beta / w_alpha`, with `w_beta = sqrt(k_beta / I_beta)` about the
    /// hinge.
    pub frequency_ratio: f64,
    /// Static unbalance `x_beta = S_beta / (m b)`, semichords: the flap's
    /// first moment of mass about the hinge over the wing's mass (positive:
    /// the flap's centre of gravity aft of the hinge).
    pub static_unbalance: f64,
    /// Radius of gyration `r_beta = sqrt(I_beta / (m b^2))` about the
    /// hinge, semichords.
    pub radius_of_gyration: f64,
    /// Static deflection `beta0`, radians: the flap's angle at which its
    /// spring is relaxed (the section's twist about the hinge).
    pub preset_angle: f64,
    /// Whether the flap moves freely, is held at its preset, or is driven.
    pub motion: FlapMotion,
}

/// How the flap moves (`flap.motion`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum FlapMotion {
    /// A third degree of freedom on its spring.
    #[default]
    Free,
    /// Held at its preset deflection (the section keeps two coordinates;
    /// the hinge takes the hinge moment).
    Fixed,
    /// Driven, `beta = amplitude sin(w t)` about its preset, the section
    /// held at its preset angle (for the flap's own loads: validation and
    /// actuator loads).
    Harmonic {
        /// Amplitude, radians.
        amplitude: f64,
        /// Reduced frequency `k = w b / U`.
        reduced_frequency: f64,
    },
}

impl Section {
    /// The section of the paper's Table 1: `mu = 20`, `wbar = 0.6`,
    /// `r_a = 0.5`, `a = -0.4`, `x_a = 0.2`.
    pub const TABLE1: Section = Section {
        mass_ratio: 20.0,
        frequency_ratio: 0.6,
        radius_of_gyration: 0.5,
        elastic_axis: -0.4,
        cg_offset: 0.2,
        heave_mass_ratio: 1.0,
        flap: None,
    };

    /// Lee's section (Lee, Price & Wong, Prog. Aerosp. Sci. 35, 1999), the
    /// classical test of nonlinear aeroelastic solvers: `mu = 100`,
    /// `wbar = 0.2`, `r_a = 0.5`, `a = -0.5`, `x_a = 0.25`.
    pub const LEE: Section = Section {
        mass_ratio: 100.0,
        frequency_ratio: 0.2,
        radius_of_gyration: 0.5,
        elastic_axis: -0.5,
        cg_offset: 0.25,
        heave_mass_ratio: 1.0,
        flap: None,
    };

    /// Checks every field, reporting all problems at once.
    pub fn validate(&self) -> Result<(), InvalidParameters> {
        let mut c = Checker::default();
        c.greater("section.mass_ratio", self.mass_ratio, 0.0);
        c.at_least("section.frequency_ratio", self.frequency_ratio, 0.0);
        c.greater("section.radius_of_gyration", self.radius_of_gyration, 0.0);
        c.require(
            self.elastic_axis.is_finite() && self.elastic_axis.abs() <= 1.0,
            "section.elastic_axis",
            self.elastic_axis,
            "must lie on the chord: -1 <= elastic_axis <= 1 (semichords from mid-chord)",
        );
        c.finite("section.cg_offset", self.cg_offset);
        c.require(
            self.heave_mass_ratio.is_finite() && self.heave_mass_ratio >= 1.0,
            "section.heave_mass_ratio",
            self.heave_mass_ratio,
            "must be >= 1: the mass that moves in plunge includes the wing's (m_T >= m_w)",
        );
        if self.radius_of_gyration.is_finite() && self.cg_offset.is_finite() {
            let r = if self.heave_mass_ratio.is_finite() && self.heave_mass_ratio >= 1.0 {
                self.heave_mass_ratio
            } else {
                1.0
            };
            c.require(
                r * self.radius_of_gyration * self.radius_of_gyration > self.cg_offset.powi(2),
                "section.radius_of_gyration",
                self.radius_of_gyration,
                if r == 1.0 {
                    format!(
                        "must exceed |cg_offset| = {} or the inertia matrix is singular \
                         (r_a^2 - x_a^2 <= 0)",
                        self.cg_offset.abs()
                    )
                } else {
                    format!(
                        "must exceed |cg_offset| / sqrt(heave_mass_ratio) = {} or the mass matrix \
                         is singular (m_T/m_w r_a^2 - x_a^2 <= 0)",
                        self.cg_offset.abs() / r.sqrt()
                    )
                },
            );
        }
        if let Some(f) = &self.flap {
            c.extend(f.validate(self));
        }
        c.finish()
    }

    /// The hinge's semichord distance aft of the elastic axis, `c - a`
    /// (0 without a flap).
    pub fn hinge_arm(&self) -> f64 {
        self.flap.map_or(0.0, |f| f.hinge - self.elastic_axis)
    }
}

impl Flap {
    /// Checks the flap against its section.
    pub fn validate(&self, section: &Section) -> Result<(), InvalidParameters> {
        let mut c = Checker::default();
        c.require(
            self.hinge.is_finite() && self.hinge.abs() < 1.0,
            "flap.hinge",
            self.hinge,
            "must lie inside the chord: -1 < hinge < 1 (semichords from mid-chord)",
        );
        c.require(
            !(self.hinge.is_finite() && self.hinge <= section.elastic_axis),
            "flap.hinge",
            self.hinge,
            format!(
                "must lie aft of the elastic axis (section.elastic_axis = {}): the flap is                  the part of the chord behind the hinge",
                section.elastic_axis
            ),
        );
        c.at_least("flap.frequency_ratio", self.frequency_ratio, 0.0);
        if let FlapMotion::Harmonic {
            amplitude,
            reduced_frequency,
        } = self.motion
        {
            c.finite("flap.amplitude_deg", amplitude.to_degrees());
            c.greater("flap.reduced_frequency", reduced_frequency, 0.0);
        }
        c.greater("flap.radius_of_gyration", self.radius_of_gyration, 0.0);
        c.finite("flap.static_unbalance", self.static_unbalance);
        c.require(
            self.preset_angle.is_finite() && self.preset_angle.abs() < 0.5 * std::f64::consts::PI,
            "flap.preset_deg",
            self.preset_angle.to_degrees(),
            "must be a finite angle between -90 and 90 degrees",
        );
        if c_ok(self) {
            // The flap's inertia about the hinge bounds its unbalance
            // (I_beta >= S_beta^2 / m_flap > S_beta^2 / m), and the whole
            // mass matrix must be positive definite.
            let m = mass_matrix_at(section, self, 0.0, 0.0);
            c.require(
                positive_definite(&m),
                "flap.radius_of_gyration",
                self.radius_of_gyration,
                "makes the section's mass matrix singular or indefinite with its                  static_unbalance and the section's radius_of_gyration and cg_offset (raise                  r_beta, or check the unbalance's sign and size)",
            );
        }
        c.finish()
    }
}

/// The section's mass matrix per `m b^2` (`crate::structure::lagrange`
/// derives it) in `(h/b, alpha, beta)` at twist
/// `theta` and flap angle `d` (its total deflection, radians); the flap's
/// row and column are those of `flap` (zero without one).
pub fn mass_matrix_at(section: &Section, flap: &Flap, theta: f64, d: f64) -> [[f64; 3]; 3] {
    let (xa, ra2, r) = (
        section.cg_offset,
        section.radius_of_gyration.powi(2),
        section.heave_mass_ratio,
    );
    let (xb, rb2) = (flap.static_unbalance, flap.radius_of_gyration.powi(2));
    let arm = flap.hinge - section.elastic_axis;
    let ct = theta.cos();
    let ctd = (theta + d).cos();
    let cd = d.cos();
    let ha = -((xa - xb) * ct + xb * ctd);
    let hb = -xb * ctd;
    let aa = ra2 - 2.0 * arm * xb * (1.0 - cd);
    let ab = rb2 + arm * xb * cd;
    [[r, ha, hb], [ha, aa, ab], [hb, ab, rb2]]
}

/// Whether the flap's fields are finite enough to build its mass matrix.
fn c_ok(f: &Flap) -> bool {
    f.hinge.is_finite()
        && f.radius_of_gyration.is_finite()
        && f.radius_of_gyration > 0.0
        && f.static_unbalance.is_finite()
}

/// Whether the symmetric 3 x 3 matrix `m` is positive definite (its
/// leading minors are positive).
fn positive_definite(m: &[[f64; 3]; 3]) -> bool {
    let d1 = m[0][0];
    let d2 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let d3 = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    d1 > 0.0 && d2 > 0.0 && d3 > 0.0
}

impl Default for Section {
    fn default() -> Self {
        Self::TABLE1
    }
}

impl Section {
    /// The coupled natural frequencies of the section in vacuo, over
    /// `w_alpha`: the roots of `det(K - w^2 M) = 0` with
    /// `M = [[R, x_a], [x_a, r_a^2]]`, `K = diag(R wbar^2, r_a^2)` (`R` the
    /// heave-mass ratio), lowest first.
    pub fn vacuum_frequencies(&self) -> (f64, f64) {
        let (x, r2, w2, m) = (
            self.cg_offset,
            self.radius_of_gyration.powi(2),
            self.frequency_ratio.powi(2),
            self.heave_mass_ratio,
        );
        let (qa, qb, qc) = (m * r2 - x * x, -(m * w2 * r2 + m * r2), m * w2 * r2);
        let d = (qb * qb - 4.0 * qa * qc).max(0.0).sqrt();
        (
            ((-qb - d) / (2.0 * qa)).max(0.0).sqrt(),
            ((-qb + d) / (2.0 * qa)).max(0.0).sqrt(),
        )
    }
}
