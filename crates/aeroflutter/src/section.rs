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
        if self.radius_of_gyration.is_finite() && self.cg_offset.is_finite() {
            c.require(
                self.radius_of_gyration > self.cg_offset.abs(),
                "section.radius_of_gyration",
                self.radius_of_gyration,
                format!(
                    "must exceed |cg_offset| = {} or the inertia matrix is singular \
                     (r_a^2 - x_a^2 <= 0)",
                    self.cg_offset.abs()
                ),
            );
        }
        c.finish()
    }
}

impl Default for Section {
    fn default() -> Self {
        Self::TABLE1
    }
}

impl Section {
    /// The coupled natural frequencies of the section in vacuo, over
    /// `w_alpha`: the roots of `det(K - w^2 M) = 0` with
    /// `M = [[1, x_a], [x_a, r_a^2]]`, `K = diag(wbar^2, r_a^2)`, lowest first.
    pub fn vacuum_frequencies(&self) -> (f64, f64) {
        let (x, r2, w2) = (
            self.cg_offset,
            self.radius_of_gyration.powi(2),
            self.frequency_ratio.powi(2),
        );
        let (qa, qb, qc) = (r2 - x * x, -(w2 * r2 + r2), w2 * r2);
        let d = (qb * qb - 4.0 * qa * qc).max(0.0).sqrt();
        (
            ((-qb - d) / (2.0 * qa)).max(0.0).sqrt(),
            ((-qb + d) / (2.0 * qa)).max(0.0).sqrt(),
        )
    }
}
