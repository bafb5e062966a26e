//! The section's equations of motion in Lagrange's form, for any of its
//! coordinates (plunge, pitch and, with a flap, the flap's deflection):
//!
//! ```text
//!   M(q) q'' + b(q, q') + K f(q) = (a^2 / (pi mu)) Q
//! ```
//!
//! in the coordinates `q = (h/b, alpha, beta)` and the time `tau` of
//! docs/method.md (units of `l / U`, `a = 2 / Nel`), per unit `m b^2` (`m`
//! the wing's mass, flap included). The kinetic energy of the wing, its
//! flap hinged `c - a` semichords aft of the elastic axis and the support's
//! extra heave mass gives, with the twist `theta = alpha0 + alpha` and the
//! flap's total angle `d = beta0 + beta`,
//!
//! ```text
//!   M_hh = R                      M_ha = -((x_a - x_b) cos theta + x_b cos(theta + d))
//!   M_hb = -x_b cos(theta + d)    M_aa = r_a^2 - 2 (c - a) x_b (1 - cos d)
//!   M_ab = r_b^2 + (c - a) x_b cos d                         M_bb = r_b^2
//! ```
//!
//! (`R` the heave-mass ratio; `x_a`, `r_a` about the elastic axis with the
//! flap undeflected; `x_b`, `r_b` the flap's about its hinge). `b` holds the
//! centripetal and Coriolis terms, `b_i = sum_jk (dM_ij/dq_k - dM_jk/dq_i /
//! 2) q'_j q'_k`; `K = w_alpha^2 diag(R wbar^2, r_a^2, r_b^2 (w_b/w_a)^2)`
//! with `w_alpha = a / V`; `f` the springs' deflections with their viscous
//! damping as deflections. `Q` are the generalised aerodynamic forces: the
//! vertical force coefficient `Cl`, twice the moment about the elastic axis
//! `2 Cm` and twice the hinge moment `2 Ch`. Without a flap the 2 x 2 block
//! is the paper's equations (4)-(5), which [`super::Structure`] evaluates
//! as written there (the two agree to round-off: a test).

use super::{State, Structure};
use crate::section::{Flap, Section, mass_matrix_at};

/// `dM/dtheta` and `dM/dd` of [`mass_matrix_at`].
fn mass_derivatives(section: &Section, flap: &Flap, theta: f64, d: f64) -> [[[f64; 3]; 3]; 2] {
    let xa = section.cg_offset;
    let xb = flap.static_unbalance;
    let arm = flap.hinge - section.elastic_axis;
    let st = theta.sin();
    let std = (theta + d).sin();
    let sd = d.sin();
    let ha_t = (xa - xb) * st + xb * std;
    let hb_t = xb * std;
    let by_theta = [[0.0, ha_t, hb_t], [ha_t, 0.0, 0.0], [hb_t, 0.0, 0.0]];
    let (ha_d, hb_d) = (xb * std, xb * std);
    let aa_d = -2.0 * arm * xb * sd;
    let ab_d = -arm * xb * sd;
    let by_d = [[0.0, ha_d, hb_d], [ha_d, aa_d, ab_d], [hb_d, ab_d, 0.0]];
    [by_theta, by_d]
}

/// A flap of no mass hinged at the trailing edge: the rows the
/// pitch-plunge section's 2 x 2 block needs.
const NO_FLAP: Flap = Flap {
    hinge: 1.0,
    frequency_ratio: 0.0,
    static_unbalance: 0.0,
    radius_of_gyration: 0.0,
    preset_angle: 0.0,
    motion: crate::section::FlapMotion::Free,
};

/// The accelerations `(h'', alpha'', beta'')` (element lengths and radians
/// per unit time squared) of `structure` at state `s`, with the harvester's
/// voltage `voltage`, under the vertical force coefficient `cl`, the moment
/// `cm` about the elastic axis and the hinge moment `ch` (ignored, and
/// `beta'' = 0`, without a flap).
pub fn accelerations(structure: &Structure, s: &State, voltage: f64, loads: [f64; 3]) -> [f64; 3] {
    let sec = &structure.section;
    let flap = sec.flap.unwrap_or(NO_FLAP);
    // A flap held or driven is no coordinate: its mass moves with the wing.
    let n = structure.dof();
    let a = 2.0 / structure.elements as f64;
    let speed = structure.reduced_velocity;
    let wa = a / speed;
    let theta = structure.preset_angle + s.alpha;
    let d = flap.preset_angle + s.beta;
    let m = mass_matrix_at(sec, &flap, theta, d);
    let dm = mass_derivatives(sec, &flap, theta, d);
    let qd = [a * s.h_dot, s.alpha_dot, s.beta_dot];
    // b_i = sum_jk (dM_ij/dq_k - dM_jk/dq_i / 2) q'_j q'_k; M depends on
    // theta (k = 1) and d (k = 2) only.
    let mut bias = [0.0; 3];
    for (i, bi) in bias.iter_mut().enumerate().take(n) {
        for j in 0..n {
            for k in 1..n {
                *bi += dm[k - 1][i][j] * qd[j] * qd[k];
            }
            if i > 0 {
                for k in 0..n {
                    *bi -= 0.5 * dm[i - 1][j][k] * qd[j] * qd[k];
                }
            }
        }
    }
    // The springs' deflections with the damping as deflections.
    let sp = &structure.springs;
    let wbar = sec.frequency_ratio;
    let wb = flap.frequency_ratio;
    let mut def = [
        a * sp.plunge(s.h, 1.0 / a).0,
        sp.pitch(s.alpha).0,
        sp.flap(s.beta).0,
    ];
    if sp.plunge_damping != 0.0 && wbar != 0.0 {
        def[0] += 2.0 * sp.plunge_damping / (wbar * wa) * qd[0];
    }
    def[1] += 2.0 * sp.pitch_damping / wa * qd[1];
    if sp.flap_damping != 0.0 && wb != 0.0 {
        def[2] += 2.0 * sp.flap_damping / (wb * wa) * qd[2];
    }
    if voltage != 0.0 {
        let (dh, dalpha) = structure.harvester.deflection(voltage, a);
        def[0] += a * dh;
        def[1] += dalpha;
    }
    let w2 = wa * wa;
    let stiffness = [
        sec.heave_mass_ratio * wbar * wbar * w2,
        sec.radius_of_gyration.powi(2) * w2,
        flap.radius_of_gyration.powi(2) * wb * wb * w2,
    ];
    let force = a * a / (std::f64::consts::PI * sec.mass_ratio);
    let generalised = [loads[0], 2.0 * loads[1], 2.0 * loads[2]];
    let mut rhs = [0.0; 3];
    for i in 0..n {
        rhs[i] = force * generalised[i] - stiffness[i] * def[i] - bias[i];
    }
    let x = crate::numerics::solve_small(n, m, rhs);
    [x[0] / a, x[1], if n == 3 { x[2] } else { 0.0 }]
}

/// The coupled natural frequencies in vacuo over `w_alpha` of the section
/// (plunge, pitch and flap when it has one), lowest first: the roots of
/// `det(K - w^2 M) = 0` at zero twist and deflection.
pub fn vacuum_frequencies(section: &Section) -> Vec<f64> {
    let flap = section.flap.unwrap_or(NO_FLAP);
    let n = if section.flap.is_some() { 3 } else { 2 };
    let m = mass_matrix_at(section, &flap, 0.0, flap.preset_angle);
    let k = [
        section.heave_mass_ratio * section.frequency_ratio.powi(2),
        section.radius_of_gyration.powi(2),
        flap.radius_of_gyration.powi(2) * flap.frequency_ratio.powi(2),
    ];
    // Eigenvalues of M^-1 K through the symmetric form K^-1/2 ... : the
    // characteristic polynomial det(K - l M) in l = w^2, solved by
    // bisection between its sign changes on a fine logarithmic grid.
    let det = |l: f64| {
        let mut a = [[0.0; 3]; 3];
        for i in 0..n {
            for j in 0..n {
                a[i][j] = if i == j { k[i] } else { 0.0 } - l * m[i][j];
            }
        }
        if n == 2 {
            a[0][0] * a[1][1] - a[0][1] * a[1][0]
        } else {
            a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
                - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
                + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
        }
    };
    let mut roots = Vec::new();
    let (lo, hi) = (1e-8f64, 1e6f64);
    let steps = 4000;
    let grid = |i: usize| lo * (hi / lo).powf(i as f64 / steps as f64);
    let mut prev = (grid(0), det(grid(0)));
    for i in 1..=steps {
        let l = grid(i);
        let v = det(l);
        if v == 0.0 {
            roots.push(l);
        } else if v.signum() != prev.1.signum() && prev.1 != 0.0 {
            let (mut a, mut b, fa) = (prev.0, l, prev.1);
            for _ in 0..200 {
                let mid = 0.5 * (a + b);
                let fm = det(mid);
                if fm.signum() == fa.signum() {
                    a = mid;
                } else {
                    b = mid;
                }
            }
            roots.push(0.5 * (a + b));
        }
        prev = (l, v);
    }
    roots.into_iter().map(f64::sqrt).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::harvester::Harvester;
    use crate::structure::Springs;

    fn structure(section: Section, springs: Springs) -> Structure {
        Structure {
            section,
            springs,
            reduced_velocity: 2.3,
            preset_angle: 0.3,
            elements: 16,
            harvester: Harvester::NONE,
        }
    }

    /// On the pitch-plunge section Lagrange's form is the paper's
    /// equations (4)-(5), nonlinear terms, springs and damping included.
    #[test]
    fn lagrange_form_is_equations_4_and_5_without_a_flap() {
        let section = Section {
            heave_mass_ratio: 1.7,
            ..Section::TABLE1
        };
        let springs = Springs {
            pitch_cubic: 3.0,
            plunge_cubic: 0.5,
            pitch_damping: 0.02,
            plunge_damping: 0.01,
            ..Springs::default()
        };
        let st = structure(section, springs);
        let s = State {
            h: 0.7,
            alpha: 0.2,
            h_dot: -0.05,
            alpha_dot: 0.03,
            ..State::default()
        };
        let (cn, cm) = (0.9, -0.15);
        let theta = st.preset_angle + s.alpha;
        let (hdd, add) = st.accelerations(&s, cn, cm);
        let x = accelerations(&st, &s, 0.0, [cn * theta.cos(), cm, 0.0]);
        assert!((x[0] - hdd).abs() < 1e-13 * hdd.abs(), "{} {hdd}", x[0]);
        assert!((x[1] - add).abs() < 1e-13 * add.abs(), "{} {add}", x[1]);
        assert_eq!(x[2], 0.0);
    }

    /// The equations conserve the mechanical energy in vacuo: the kinetic
    /// energy `q'^T M q' / 2` plus the springs' `q^T K q / 2`, integrated
    /// by RK4 over large motions of all three coordinates.
    #[test]
    fn a_flapped_section_in_vacuo_conserves_its_energy() {
        let section = Section {
            flap: Some(Flap {
                hinge: 0.5,
                frequency_ratio: 1.4,
                static_unbalance: 0.02,
                radius_of_gyration: 0.12,
                preset_angle: 0.1,
                motion: crate::section::FlapMotion::Free,
            }),
            ..Section::TABLE1
        };
        let st = structure(section, Springs::default());
        let a = 2.0 / st.elements as f64;
        let flap = section.flap.unwrap();
        let energy = |y: &[f64; 6]| {
            let m = mass_matrix_at(
                &section,
                &flap,
                st.preset_angle + y[1],
                flap.preset_angle + y[2],
            );
            let qd = [a * y[3], y[4], y[5]];
            let wa = a / st.reduced_velocity;
            let k = [
                0.36 * wa * wa,
                0.25 * wa * wa,
                flap.radius_of_gyration.powi(2) * 1.96 * wa * wa,
            ];
            let q = [a * y[0], y[1], y[2]];
            let mut e = 0.0;
            for i in 0..3 {
                for j in 0..3 {
                    e += 0.5 * qd[i] * m[i][j] * qd[j];
                }
                e += 0.5 * k[i] * q[i] * q[i];
            }
            e
        };
        let rate = |y: &[f64; 6]| {
            let s = State {
                h: y[0],
                alpha: y[1],
                beta: y[2],
                h_dot: y[3],
                alpha_dot: y[4],
                beta_dot: y[5],
            };
            let acc = accelerations(&st, &s, 0.0, [0.0; 3]);
            [y[3], y[4], y[5], acc[0], acc[1], acc[2]]
        };
        let mut y = [3.0, 0.4, -0.5, 0.0, 0.0, 0.0];
        let e0 = energy(&y);
        let dt = 0.5;
        for _ in 0..4000 {
            let add = |y: &[f64; 6], k: &[f64; 6], f: f64| std::array::from_fn(|i| y[i] + f * k[i]);
            let k1 = rate(&y);
            let k2 = rate(&add(&y, &k1, 0.5 * dt));
            let k3 = rate(&add(&y, &k2, 0.5 * dt));
            let k4 = rate(&add(&y, &k3, dt));
            y = std::array::from_fn(|i| {
                y[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            });
        }
        let e1 = energy(&y);
        assert!(((e1 - e0) / e0).abs() < 1e-6, "energy {e0} -> {e1}");
        // The motion is large: the flap swings through its whole range.
        assert!(y[2].abs() > 1e-3);
    }
}
