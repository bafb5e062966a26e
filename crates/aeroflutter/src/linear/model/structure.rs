//! The pitch-plunge section's rows of the linear model: equations (4)-(5)
//! differentiated about the steady state.

use crate::linear::reference::SteadyState;
use crate::structure::Structure;

/// Rows of `h''` and `alpha''` of equations (4)-(5) differentiated with
/// respect to `(h, alpha, h_dot, alpha_dot, Cn, Cm, v)` (`v` the
/// harvester's voltage, discharged at the steady state)
/// (zero rates). With `trig = false` the factors `cos(theta)`, `sin(theta)`
/// are taken at `theta = 0`.
pub(super) fn structural_jacobian(
    s: &Structure,
    steady: &SteadyState,
    trig: bool,
) -> [[f64; 7]; 2] {
    let sec = s.section;
    let (mu, wbar, ra, xa, r) = (
        sec.mass_ratio,
        sec.frequency_ratio,
        sec.radius_of_gyration,
        sec.cg_offset,
        sec.heave_mass_ratio,
    );
    let a = 2.0 / s.elements as f64;
    let v2 = s.reduced_velocity * s.reduced_velocity;
    let pimu = std::f64::consts::PI * mu;
    let (h, alpha, cn, cm) = (steady.pose.h, steady.alpha, steady.cn, steady.cm);
    let (sin, cos) = if trig {
        steady.pose.theta.sin_cos()
    } else {
        (0.0, 1.0)
    };
    let ra2 = ra * ra;
    let w2 = wbar * wbar;
    // With the heave-mass ratio R as in `Structure::accelerations`.
    let d = r * ra2 - xa * xa * cos * cos;
    let d_theta = 2.0 * xa * xa * cos * sin;
    // The springs' restoring functions and slopes at the equilibrium (h,
    // alpha and 1 for the paper's linear springs), and the damping as
    // deflection per rate (2 zeta V / (a wbar) and 2 zeta V / a).
    let sp = &s.springs;
    let ((fh, kh), (fa, ka)) = if sp.is_linear() {
        ((h, 1.0), (alpha, 1.0))
    } else {
        (sp.plunge(h, 1.0 / a), sp.pitch(alpha))
    };
    let ch = if sp.plunge_damping != 0.0 && wbar != 0.0 {
        2.0 * sp.plunge_damping / wbar * s.reduced_velocity / a
    } else {
        0.0
    };
    let ca = 2.0 * sp.pitch_damping * s.reduced_velocity / a;
    let (h, alpha) = (fh, fa);
    let num_h = -a * a * ra2 * r * w2 * h / v2 - a * xa * ra2 * cos * alpha / v2
        + a * ra2 * cn * cos / pimu
        + 2.0 * a * xa * cm * cos / pimu;
    let num_a = -a * a * a * xa * r * w2 * cos * h / v2 - r * a * a * ra2 * alpha / v2
        + a * a * xa * cn * cos * cos / pimu
        + r * 2.0 * a * a * cm / pimu;
    // The voltage acts as a deflection of the coupled spring.
    let (vh, va) = s.harvester.deflection(1.0, a);
    let nh = [
        -a * a * ra2 * r * w2 * kh / v2,
        -a * xa * ra2 * (cos * ka - sin * alpha) / v2
            - a * ra2 * cn * sin / pimu
            - 2.0 * a * xa * cm * sin / pimu,
        -a * a * ra2 * r * w2 * ch / v2,
        -a * xa * ra2 * cos * ca / v2,
        a * ra2 * cos / pimu,
        2.0 * a * xa * cos / pimu,
        -a * a * ra2 * r * w2 * vh / v2 - a * xa * ra2 * cos * va / v2,
    ];
    let na = [
        -a * a * a * xa * r * w2 * cos * kh / v2,
        a * a * a * xa * r * w2 * sin * h / v2
            - r * a * a * ra2 * ka / v2
            - 2.0 * a * a * xa * cn * cos * sin / pimu,
        -a * a * a * xa * r * w2 * cos * ch / v2,
        -r * a * a * ra2 * ca / v2,
        a * a * xa * cos * cos / pimu,
        r * 2.0 * a * a / pimu,
        -a * a * a * xa * r * w2 * cos * vh / v2 - r * a * a * ra2 * va / v2,
    ];
    let mut rows = [[0.0; 7]; 2];
    for k in 0..7 {
        let dd = if k == 1 { d_theta } else { 0.0 };
        rows[0][k] = (nh[k] * d - num_h * dd) / (d * d);
        rows[1][k] = (na[k] * d - num_a * dd) / (d * d);
    }
    rows
}
