//! Loads by the unsteady Bernoulli equation for lumped vortices
//! (docs/method.md section 4):
//!
//! ```text
//! dp_j = (q_j . t) G_j / dl + d/dtau sum_{k<=j} G_k,      dl = 1
//! Cn = sum dp_j / (Nel/2),   Cm = sum dp_j (x_ea - x_j) / (Nel^2/2),   Cl = Cn cos(theta)
//! ```
//!
//! `q_j` is the flow relative to the plate at bound vortex `j` (freestream
//! plus wake-induced minus body velocity); the bound vortices induce no
//! tangential velocity on a flat plate. The time derivative is the backward
//! difference over one step ([`super::LoadScheme::Paper`]; the
//! [`super::LoadScheme::SecondOrder`] variant averages the potential over
//! the element and differences it to second order). A lumped-vortex plate has no leading-edge
//! suction, so the force is normal to the plate: `Cl = Cn cos(theta)` and the
//! drag is `Cn sin(theta)`.

/// Aerodynamic load coefficients.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Loads {
    /// Normal force `Cn = N / (rho U^2 b)`, positive along the plate normal.
    pub cn: f64,
    /// Moment about the elastic axis `Cm = M / (2 rho U^2 b^2)`, nose-up positive.
    pub cm: f64,
    /// Lift `Cl = Cn cos(theta)` (no leading-edge suction): the vertical
    /// force over `rho U^2 b` (with a flap, of every element's normal
    /// force).
    pub cl: f64,
    /// Hinge moment of a flap `Ch = H / (2 rho U^2 b^2)` about its hinge,
    /// positive in the sense of the flap's deflection (trailing edge down);
    /// 0 without a flap.
    pub ch: f64,
}

/// Load coefficients from the pressure jumps `dp_j` of a plate of `Nel`
/// elements with its elastic axis at body abscissa `x_ea`.
pub fn coefficients(dp: &[f64], vortex_x: &[f64], elastic_axis_x: f64, theta: f64) -> Loads {
    let n = dp.len() as f64;
    let force: f64 = dp.iter().sum();
    let moment: f64 = dp
        .iter()
        .zip(vortex_x)
        .map(|(p, x)| p * (elastic_axis_x - x))
        .sum();
    let cn = force / (0.5 * n);
    Loads {
        cn,
        cm: moment / (0.5 * n * n),
        cl: cn * theta.cos(),
        ch: 0.0,
    }
}

/// Load coefficients from the pressure jumps `dp_j` of `plate` at `pose`
/// with its flap deflected: each element's normal force `dp_j` along its
/// own normal at its bound vortex; `Cn` along the normal of the plate
/// ahead of the hinge, `Cl` the vertical force, `Cm` the nose-up moment
/// about the elastic axis and `Ch` the flap's moment about the hinge in the
/// sense of its deflection.
pub fn chain_coefficients(dp: &[f64], plate: &super::Plate, pose: &super::Pose) -> Loads {
    let n = dp.len() as f64;
    let (ns, nc) = pose.theta.sin_cos();
    let axis = plate.position(pose, plate.elastic_axis_x);
    let hinge = plate.position(pose, plate.hinge_x());
    let (mut normal, mut vertical, mut moment, mut hinge_moment) = (0.0, 0.0, 0.0, 0.0);
    for (j, (&p, &x)) in dp.iter().zip(&plate.vortex_x).enumerate() {
        let (s, c) = plate.element_theta(pose, j).sin_cos();
        let (fx, fy) = (p * s, p * c);
        let (px, py) = plate.position(pose, x);
        normal += fx * ns + fy * nc;
        vertical += fy;
        // Nose-up is clockwise: minus the counter-clockwise cross product.
        moment -= (px - axis.0) * fy - (py - axis.1) * fx;
        if j >= plate.flap_start {
            hinge_moment -= (px - hinge.0) * fy - (py - hinge.1) * fx;
        }
    }
    Loads {
        cn: normal / (0.5 * n),
        cm: moment / (0.5 * n * n),
        cl: vertical / (0.5 * n),
        ch: hinge_moment / (0.5 * n * n),
    }
}

/// Pressure jumps `dp_j` from the tangential relative flow `qt_j`, the
/// bound circulations now, one step ago and two steps ago
/// (`[G[n+1], G[n], G[n-1]]`), the potential jump at the leading edge at
/// the same three times, and the step `dt`, by `scheme`.
///
/// The potential jump at the leading edge is zero in attached flow. With
/// vortices shed at the leading edge it is their total circulation: each
/// stays joined to the edge by the shear layer that fed it (its branch
/// cut), which a path round the leading edge crosses; without it the
/// circulation a new leading-edge vortex takes from the plate would read
/// as a sudden drop of the potential over the whole chord.
pub fn pressure_jumps(
    scheme: super::LoadScheme,
    qt: &[f64],
    gamma: [&[f64]; 3],
    leading_edge_jump: [f64; 3],
    dt: f64,
    dp: &mut [f64],
) {
    let [now, previous, before] = gamma;
    let mut running = leading_edge_jump;
    for j in 0..dp.len() {
        running[0] += now[j];
        running[1] += previous[j];
        running[2] += before[j];
        let rate = match scheme {
            super::LoadScheme::Paper => (running[0] - running[1]) / dt,
            super::LoadScheme::SecondOrder => {
                let p = |k: usize, g: &[f64]| running[k] - 0.5 * g[j];
                (3.0 * p(0, now) - 4.0 * p(1, previous) + p(2, before)) / (2.0 * dt)
            }
        };
        dp[j] = qt[j] * now[j] + rate;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_single_loaded_element_at_the_quarter_chord_gives_the_expected_moment() {
        // Unit pressure jump on element 0 of 4, elastic axis at mid-chord:
        // force 1, arm 2 - 0.25.
        let x = [0.25, 1.25, 2.25, 3.25];
        let l = coefficients(&[1.0, 0.0, 0.0, 0.0], &x, 2.0, 0.0);
        assert!((l.cn - 0.5).abs() < 1e-15);
        assert!((l.cm - 1.75 / 8.0).abs() < 1e-15);
    }
}
