//! A wind-tunnel rig in SI units and its exact conversion to the
//! nondimensional section of the paper (docs/case-files.md gives the
//! formulas).
//!
//! The rig's masses, inertia, stiffnesses and damping are per unit span
//! (as a 2D model reads them), or totals over `span_m` when that is given.
//! The wing (mass `m_w`, static unbalance `S_a = m_w x_a b`, inertia
//! `I_a` about the elastic axis) pitches and plunges; its support moves in
//! plunge only, so the heave mass `m_T` exceeds `m_w`.

/// A rig's parameters in SI units (`[rig]` of a case file; every key 0:
/// no rig).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
pub struct RigParameters {
    /// Semichord `b`, m.
    pub semichord_m: f64,
    /// Elastic axis `a`, semichords aft of mid-chord.
    pub elastic_axis: f64,
    /// Wing mass `m_w` (what pitches), kg.
    pub wing_mass_kg: f64,
    /// Heave mass `m_T` (everything that moves in plunge), kg.
    pub heave_mass_kg: f64,
    /// Pitch inertia `I_a` about the elastic axis, kg m^2.
    pub pitch_inertia_kg_m2: f64,
    /// Static unbalance `S_a = m_w x_a b`, kg m (positive: centre of mass
    /// aft of the elastic axis).
    pub static_unbalance_kg_m: f64,
    /// Heave stiffness `k_h`, N/m.
    pub heave_stiffness_n_m: f64,
    /// Pitch stiffness `k_a`, N m/rad.
    pub pitch_stiffness_nm_rad: f64,
    /// Quadratic pitch stiffness `k_a2` (moment `k_a2 alpha^2`), N m/rad^2.
    pub pitch_stiffness_quadratic_nm_rad2: f64,
    /// Cubic pitch stiffness `k_a3` (moment `k_a3 alpha^3`), N m/rad^3.
    pub pitch_stiffness_cubic_nm_rad3: f64,
    /// Viscous heave damping `c_h`, N s/m.
    pub heave_damping_ns_m: f64,
    /// Viscous pitch damping `c_a`, N m s/rad.
    pub pitch_damping_nms_rad: f64,
    /// Air density `rho`, kg/m^3.
    pub air_density_kg_m3: f64,
    /// Span, m: the masses, inertia, stiffnesses and damping are totals
    /// over it (0: they are per unit span).
    pub span_m: f64,
    /// The flap's inertia `I_b` about its hinge, kg m^2 (0: no flap given
    /// here; the hinge is `flap.hinge`).
    pub flap_inertia_kg_m2: f64,
    /// The flap's static unbalance `S_b` about its hinge, kg m (positive:
    /// its centre of mass aft of the hinge).
    pub flap_static_unbalance_kg_m: f64,
    /// The hinge's stiffness `k_b`, N m/rad.
    pub flap_stiffness_nm_rad: f64,
    /// The flap's viscous damping ratio `zeta_b` (as measured).
    pub flap_damping_ratio: f64,
}

/// A rig converted to the nondimensional section: its groups, spring
/// coefficients and damping ratios, and the scales that bring results
/// back to SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rig {
    /// The rig as given.
    pub parameters: RigParameters,
    /// Mass ratio `mu = m_w / (pi rho b^2)` (per unit span).
    pub mass_ratio: f64,
    /// Heave-mass ratio `m_T / m_w`.
    pub heave_mass_ratio: f64,
    /// Radius of gyration `r_a = sqrt(I_a / (m_w b^2))`, semichords.
    pub radius_of_gyration: f64,
    /// Centre-of-gravity offset `x_a = S_a / (m_w b)`, semichords.
    pub cg_offset: f64,
    /// Frequency ratio `w_h / w_alpha`.
    pub frequency_ratio: f64,
    /// Pitch natural frequency `w_alpha = sqrt(k_a / I_a)`, rad/s.
    pub pitch_frequency_rad_s: f64,
    /// Heave natural frequency `w_h = sqrt(k_h / m_T)`, rad/s.
    pub heave_frequency_rad_s: f64,
    /// Pitch damping ratio `zeta_a = c_a / (2 I_a w_alpha)`.
    pub pitch_damping: f64,
    /// Heave damping ratio `zeta_h = c_h / (2 m_T w_h)`.
    pub plunge_damping: f64,
    /// Quadratic spring coefficient `q = k_a2 / k_a`, per radian.
    pub pitch_quadratic: f64,
    /// Cubic spring coefficient `c = k_a3 / k_a`, per radian squared.
    pub pitch_cubic: f64,
    /// The flap's groups when the rig gives one: `r_b = sqrt(I_b / (m_w
    /// b^2))`, `x_b = S_b / (m_w b)`, `w_b / w_alpha` with `w_b = sqrt(k_b /
    /// I_b)`, and `zeta_b`.
    pub flap: Option<RigFlap>,
}

/// A rig's flap in the nondimensional groups of `[flap]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigFlap {
    /// `r_b = sqrt(I_b / (m_w b^2))`, semichords.
    pub radius_of_gyration: f64,
    /// `x_b = S_b / (m_w b)`, semichords.
    pub static_unbalance: f64,
    /// `w_b / w_alpha`.
    pub frequency_ratio: f64,
    /// Damping ratio `zeta_b`.
    pub damping: f64,
    /// The flap's natural frequency about a fixed hinge, `w_b`, rad/s.
    pub frequency_rad_s: f64,
}

impl RigParameters {
    /// Whether any key is given (a case is a rig).
    pub fn is_given(&self) -> bool {
        *self != RigParameters::default()
    }

    /// The rig converted, or every problem (`rig.key: ...`) at once.
    pub fn convert(&self) -> Result<Rig, Vec<String>> {
        let p = self;
        let mut problems = Vec::new();
        let flap_given = p.flap_inertia_kg_m2 != 0.0
            || p.flap_static_unbalance_kg_m != 0.0
            || p.flap_stiffness_nm_rad != 0.0
            || p.flap_damping_ratio != 0.0;
        let mut positive = |key: &str, v: f64| {
            if !(v.is_finite() && v > 0.0) {
                problems.push(format!(
                    "rig.{key} = {v}: must be > 0 (a finite, positive number)"
                ));
            }
        };
        positive("semichord_m", p.semichord_m);
        positive("wing_mass_kg", p.wing_mass_kg);
        positive("heave_mass_kg", p.heave_mass_kg);
        positive("pitch_inertia_kg_m2", p.pitch_inertia_kg_m2);
        positive("heave_stiffness_n_m", p.heave_stiffness_n_m);
        positive("pitch_stiffness_nm_rad", p.pitch_stiffness_nm_rad);
        positive("air_density_kg_m3", p.air_density_kg_m3);
        if flap_given {
            positive("flap_inertia_kg_m2", p.flap_inertia_kg_m2);
        }
        for (key, v) in [
            ("static_unbalance_kg_m", p.static_unbalance_kg_m),
            (
                "pitch_stiffness_quadratic_nm_rad2",
                p.pitch_stiffness_quadratic_nm_rad2,
            ),
            (
                "pitch_stiffness_cubic_nm_rad3",
                p.pitch_stiffness_cubic_nm_rad3,
            ),
        ] {
            if !v.is_finite() {
                problems.push(format!("rig.{key} = {v}: must be finite"));
            }
        }
        if flap_given && !p.flap_static_unbalance_kg_m.is_finite() {
            problems.push(format!(
                "rig.flap_static_unbalance_kg_m = {}: must be finite",
                p.flap_static_unbalance_kg_m
            ));
        }
        for (key, v) in [
            ("heave_damping_ns_m", p.heave_damping_ns_m),
            ("pitch_damping_nms_rad", p.pitch_damping_nms_rad),
            ("span_m", p.span_m),
            ("flap_stiffness_nm_rad", p.flap_stiffness_nm_rad),
            ("flap_damping_ratio", p.flap_damping_ratio),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                problems.push(format!("rig.{key} = {v}: must be >= 0"));
            }
        }
        if !(p.elastic_axis.is_finite() && p.elastic_axis.abs() <= 1.0) {
            problems.push(format!(
                "rig.elastic_axis = {}: must lie on the chord, -1 to 1 (semichords from mid-chord)",
                p.elastic_axis
            ));
        }
        if problems.is_empty() && p.heave_mass_kg < p.wing_mass_kg {
            problems.push(format!(
                "rig.heave_mass_kg = {}: must be >= rig.wing_mass_kg = {} (the heave mass is \
                 everything that moves in plunge, the wing included)",
                p.heave_mass_kg, p.wing_mass_kg
            ));
        }
        // Per unit span.
        let per = if p.span_m > 0.0 { 1.0 / p.span_m } else { 1.0 };
        let (mw, mt, ia, sa) = (
            p.wing_mass_kg * per,
            p.heave_mass_kg * per,
            p.pitch_inertia_kg_m2 * per,
            p.static_unbalance_kg_m * per,
        );
        let (kh, ka, ka2, ka3) = (
            p.heave_stiffness_n_m * per,
            p.pitch_stiffness_nm_rad * per,
            p.pitch_stiffness_quadratic_nm_rad2 * per,
            p.pitch_stiffness_cubic_nm_rad3 * per,
        );
        let (ch, ca) = (p.heave_damping_ns_m * per, p.pitch_damping_nms_rad * per);
        let b = p.semichord_m;
        if problems.is_empty() && mt * ia <= sa * sa {
            problems.push(format!(
                "rig.static_unbalance_kg_m = {}: the mass matrix [[m_T, S_a], [S_a, I_a]] is \
                 singular or indefinite (S_a^2 = {:.4e} >= m_T I_a = {:.4e}); |S_a| must be below \
                 sqrt(m_T I_a) = {:.4}",
                p.static_unbalance_kg_m,
                sa * sa,
                mt * ia,
                (mt * ia).sqrt() / per
            ));
        }
        if !problems.is_empty() {
            return Err(problems);
        }
        let wa = (ka / ia).sqrt();
        let wh = (kh / mt).sqrt();
        let flap = flap_given.then(|| {
            let (ib, sb, kb) = (
                p.flap_inertia_kg_m2 * per,
                p.flap_static_unbalance_kg_m * per,
                p.flap_stiffness_nm_rad * per,
            );
            let wb = (kb / ib).sqrt();
            RigFlap {
                radius_of_gyration: (ib / (mw * b * b)).sqrt(),
                static_unbalance: sb / (mw * b),
                frequency_ratio: wb / wa,
                damping: p.flap_damping_ratio,
                frequency_rad_s: wb,
            }
        });
        Ok(Rig {
            parameters: *p,
            mass_ratio: mw / (std::f64::consts::PI * p.air_density_kg_m3 * b * b),
            heave_mass_ratio: mt / mw,
            radius_of_gyration: (ia / (mw * b * b)).sqrt(),
            cg_offset: sa / (mw * b),
            frequency_ratio: wh / wa,
            pitch_frequency_rad_s: wa,
            heave_frequency_rad_s: wh,
            pitch_damping: ca / (2.0 * ia * wa),
            plunge_damping: ch / (2.0 * mt * wh),
            pitch_quadratic: ka2 / ka,
            pitch_cubic: ka3 / ka,
            flap,
        })
    }
}

impl Rig {
    /// The flow speed in m/s at reduced velocity `reduced_velocity`
    /// (`U = V b w_alpha`).
    pub fn speed_m_s(&self, reduced_velocity: f64) -> f64 {
        reduced_velocity * self.parameters.semichord_m * self.pitch_frequency_rad_s
    }

    /// The reduced velocity `V = U / (b w_alpha)` of a flow speed in m/s.
    pub fn reduced_velocity(&self, speed_m_s: f64) -> f64 {
        speed_m_s / (self.parameters.semichord_m * self.pitch_frequency_rad_s)
    }

    /// A frequency over `w_alpha` in Hz.
    pub fn frequency_hz(&self, over_pitch_frequency: f64) -> f64 {
        over_pitch_frequency * self.pitch_frequency_rad_s / (2.0 * std::f64::consts::PI)
    }

    /// A length in semichords in millimetres.
    pub fn length_mm(&self, over_semichord: f64) -> f64 {
        over_semichord * self.parameters.semichord_m * 1e3
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The derived numbers against the formulas worked by hand for the
    /// Bristol rig's case 1 (per unit span), and totals over a span.
    #[test]
    fn derived_numbers_by_hand() {
        let p = RigParameters {
            semichord_m: 0.15,
            elastic_axis: -0.5,
            wing_mass_kg: 5.3,
            heave_mass_kg: 16.9,
            pitch_inertia_kg_m2: 0.1724,
            static_unbalance_kg_m: 5.3 * 0.24 * 0.15,
            heave_stiffness_n_m: 3529.4,
            pitch_stiffness_nm_rad: 54.1162,
            pitch_stiffness_quadratic_nm_rad2: 751.6,
            pitch_stiffness_cubic_nm_rad3: 5006.7,
            heave_damping_ns_m: 14.5756,
            pitch_damping_nms_rad: 0.5628,
            air_density_kg_m3: 1.204,
            span_m: 0.0,
            ..RigParameters::default()
        };
        let r = p.convert().unwrap();
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
        // mu = 5.3 / (pi 1.204 0.0225) = 5.3 / 0.0851058 = 62.2755
        assert!(close(
            r.mass_ratio,
            5.3 / (std::f64::consts::PI * 1.204 * 0.0225)
        ));
        assert!((r.mass_ratio - 62.2755).abs() < 1e-3, "{}", r.mass_ratio);
        assert!(close(r.heave_mass_ratio, 16.9 / 5.3));
        assert!(close(r.cg_offset, 0.24));
        // r_a = sqrt(0.1724 / (5.3 0.0225)) = 1.2024
        assert!(
            (r.radius_of_gyration - 1.20237).abs() < 1e-4,
            "{}",
            r.radius_of_gyration
        );
        // w_a = sqrt(54.1162 / 0.1724) = 17.717 rad/s, w_h = sqrt(3529.4 / 16.9) = 14.451
        assert!((r.pitch_frequency_rad_s - 17.7171).abs() < 1e-3);
        assert!((r.heave_frequency_rad_s - 14.4512).abs() < 1e-3);
        assert!(close(
            r.frequency_ratio,
            r.heave_frequency_rad_s / r.pitch_frequency_rad_s
        ));
        // zeta_a = 0.5628 / (2 0.1724 17.717) = 0.0921, zeta_h = 14.5756 / (2 16.9 14.451) = 0.0298
        assert!(
            (r.pitch_damping - 0.092130).abs() < 1e-5,
            "{}",
            r.pitch_damping
        );
        assert!(
            (r.plunge_damping - 0.029841).abs() < 1e-5,
            "{}",
            r.plunge_damping
        );
        assert!(close(r.pitch_quadratic, 751.6 / 54.1162));
        assert!(close(r.pitch_cubic, 5006.7 / 54.1162));
        // Speed and frequency scales: V = U / (b w_a).
        assert!(close(r.speed_m_s(r.reduced_velocity(16.0)), 16.0));
        assert!(close(
            r.frequency_hz(1.0),
            r.pitch_frequency_rad_s / (2.0 * std::f64::consts::PI)
        ));
        assert!(close(r.length_mm(0.1), 15.0));
        // Totals over a 0.5 m span: the same section.
        let totals = RigParameters {
            span_m: 0.5,
            wing_mass_kg: 2.65,
            heave_mass_kg: 8.45,
            pitch_inertia_kg_m2: 0.0862,
            static_unbalance_kg_m: 0.5 * p.static_unbalance_kg_m,
            heave_stiffness_n_m: 0.5 * 3529.4,
            pitch_stiffness_nm_rad: 0.5 * 54.1162,
            pitch_stiffness_quadratic_nm_rad2: 0.5 * 751.6,
            pitch_stiffness_cubic_nm_rad3: 0.5 * 5006.7,
            heave_damping_ns_m: 0.5 * 14.5756,
            pitch_damping_nms_rad: 0.5 * 0.5628,
            ..p
        };
        let t = totals.convert().unwrap();
        assert!((t.mass_ratio / r.mass_ratio - 1.0).abs() < 1e-12);
        assert!((t.pitch_frequency_rad_s / r.pitch_frequency_rad_s - 1.0).abs() < 1e-12);
    }

    /// Bad rigs name their keys.
    #[test]
    fn bad_rigs_are_refused_naming_the_key() {
        let good = RigParameters {
            semichord_m: 0.1,
            wing_mass_kg: 1.0,
            heave_mass_kg: 2.0,
            pitch_inertia_kg_m2: 0.01,
            heave_stiffness_n_m: 1000.0,
            pitch_stiffness_nm_rad: 10.0,
            air_density_kg_m3: 1.2,
            ..RigParameters::default()
        };
        assert!(good.convert().is_ok());
        let light = RigParameters {
            heave_mass_kg: 0.5,
            ..good
        };
        assert!(light.convert().unwrap_err()[0].contains("rig.heave_mass_kg"));
        let no_air = RigParameters {
            air_density_kg_m3: 0.0,
            ..good
        };
        assert!(no_air.convert().unwrap_err()[0].contains("rig.air_density_kg_m3"));
        let singular = RigParameters {
            static_unbalance_kg_m: 0.2,
            ..good
        };
        assert!(singular.convert().unwrap_err()[0].contains("rig.static_unbalance_kg_m"));
    }
}
