//! What a free flap adds to the linear model (see the parent module's
//! docs): its terms in one evaluation, the hinge moment's functionals and
//! Lagrange's rows about the unloaded equilibrium.

use super::{Evaluation, FUNCTIONALS, LinearModel, SUMS, X};
use crate::aero::lattice::{CirculationSolver, Plate};
use crate::structure::Structure;

/// What a free flap adds to one linear evaluation.
#[derive(Debug, Clone, Copy)]
pub(super) struct FlapTerms {
    /// For each normal-wash functional `v` (`w`, `v2`, `v3`, `vm`, `vh1`,
    /// `vh2`): `[sum of v over the flap's control points, sum of v_i (x_i
    /// - x_hinge) there]`, the weights of `beta` and `beta_dot`.
    pub(super) wash: [[f64; 2]; 6],
    /// `[sum, . d, . b]` of the hinge's functionals: `vh1 = harm^T A^-1`
    /// (`harm_j = x_hinge - x_j` on the flap, 0 ahead of it) and `vh2 =
    /// cumh^T A^-1` (`cumh_k = sum_{j >= k} harm_j`, the potential's).
    pub(super) vh1: [f64; 3],
    pub(super) vh2: [f64; 3],
    /// Lagrange's rows of `(h'', alpha'', beta'')` differentiated with
    /// respect to `(h, alpha, h_dot, alpha_dot, beta, beta_dot, Cl, Cm,
    /// Ch)` at the equilibrium.
    pub(super) jac: [[f64; 9]; 3],
}

impl FlapTerms {
    /// The terms of `plate`'s flap with the normal-wash functionals
    /// `functionals` (`w`, `v2`, `v3`, `vm`, `vh1`, `vh2`), the hinge's two
    /// as `[sum, . d, . b]` (`hinge`), and the section's `structure`.
    pub(super) fn new(
        plate: &Plate,
        functionals: [&Vec<f64>; 6],
        hinge: [[f64; 3]; 2],
        structure: &Structure,
    ) -> Self {
        let n = plate.elements;
        let on_flap = |x: &[f64]| -> Vec<f64> {
            (0..n)
                .map(|i| if i >= plate.flap_start { x[i] } else { 0.0 })
                .collect()
        };
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        let flap_ones = on_flap(&vec![1.0; n]);
        let hinge_arm: Vec<f64> = on_flap(
            &plate
                .control_x
                .iter()
                .map(|x| x - plate.hinge_x())
                .collect::<Vec<_>>(),
        );
        let wash_of = |v: &[f64]| [dot(v, &flap_ones), dot(v, &hinge_arm)];
        FlapTerms {
            wash: functionals.map(|v| wash_of(v)),
            vh1: hinge[0],
            vh2: hinge[1],
            jac: flap_jacobian(structure),
        }
    }
}

impl LinearModel {
    /// [`Self::evaluate_all`] of a section with a free flap, about the
    /// unloaded equilibrium: `x = (h, alpha, h_dot, alpha_dot, beta,
    /// beta_dot)`, the flap's elements adding `-cos(theta) beta - (x_i -
    /// x_hinge) beta_dot` to their normal wash; no steady circulation, so
    /// no tangential-flow terms and the vertical force is `Cn`.
    pub(super) fn evaluate_flap(
        &self,
        flap: &FlapTerms,
        x: &[f64; X],
        g: &[f64; SUMS],
        phi: &[f64; FUNCTIONALS],
    ) -> Evaluation {
        let c = &self.coef;
        let [_, alpha, h_dot, alpha_dot, beta, beta_dot] = *x;
        let base = -c.ct * alpha + c.ct * h_dot;
        // v . r for the functional k with [sum v, v . d, v . b].
        let vr = |v: &[f64; 3], k: usize, wake: f64| {
            let [on_flap, arm] = flap.wash[k];
            base * v[0] - alpha_dot * v[1] - c.ct * beta * on_flap - beta_dot * arm - wake
        };
        let wr = vr(&c.w, 0, phi[0]);
        let shed = (g[0] - wr) / (1.0 - c.w[2]);
        let sum_g = g[0] - shed;
        let s2 = vr(&c.v2, 1, phi[1]) - shed * c.v2[2];
        let s3 = vr(&c.v3, 2, phi[2]) - shed * c.v3[2];
        let sm = vr(&c.vm, 3, phi[3]) - shed * c.vm[2];
        let sh1 = vr(&flap.vh1, 4, phi[6]) - shed * flap.vh1[2];
        let sh2 = vr(&flap.vh2, 5, phi[7]) - shed * flap.vh2[2];
        let force = c.ct * sum_g + self.rate(s2, g[1], g[3]);
        let moment = c.ct * sm + self.rate(s3, g[2], g[4]);
        let hinge = c.ct * sh1 + self.rate(sh2, g[5], g[6]);
        let cn = force / (0.5 * c.n);
        let cm = moment / (0.5 * c.n * c.n);
        let ch = hinge / (0.5 * c.n * c.n);
        let vars = [x[0], alpha, h_dot, alpha_dot, beta, beta_dot, cn, cm, ch];
        let acc = |row: &[f64; 9]| row.iter().zip(&vars).map(|(a, b)| a * b).sum::<f64>();
        Evaluation {
            derivative: [
                h_dot,
                alpha_dot,
                acc(&flap.jac[0]),
                acc(&flap.jac[1]),
                beta_dot,
                acc(&flap.jac[2]),
            ],
            sums: [sum_g, s2, s3],
            shed,
            loads: [cn, cm],
            hinge_moment: ch,
            hinge_sum: sh2,
        }
    }
}

/// The hinge moment's functionals of a plate with a flap: `vh1 = harm^T
/// A^-1` and `vh2 = cumh^T A^-1`, with `harm_j = x_hinge - x_j` at the
/// flap's bound vortices (0 ahead of the hinge) and `cumh_k = sum_{j >= k}
/// harm_j` (less `off harm_k`, the second-order scheme's average over the
/// element), as the moment's `arm` and `cum`.
pub(super) fn flap_functionals(
    plate: &Plate,
    off: f64,
    solver: &CirculationSolver,
) -> (Vec<f64>, Vec<f64>) {
    let n = plate.elements;
    let harm: Vec<f64> = (0..n)
        .map(|j| {
            if j >= plate.flap_start {
                plate.hinge_x() - plate.vortex_x[j]
            } else {
                0.0
            }
        })
        .collect();
    let mut cumh = vec![0.0; n];
    let mut acc = 0.0;
    for j in (0..n).rev() {
        acc += harm[j];
        cumh[j] = acc - off * harm[j];
    }
    (solver.functional(&harm), solver.functional(&cumh))
}

/// Lagrange's accelerations `(h'', alpha'', beta'')` of a section with a
/// free flap differentiated at the unloaded equilibrium with respect to
/// `(h, alpha, h_dot, alpha_dot, beta, beta_dot, Cl, Cm, Ch)`, by central
/// differences (steps of `1e-6`: the map is smooth there, and the
/// differences are exact to about `1e-10` of each entry).
fn flap_jacobian(structure: &Structure) -> [[f64; 9]; 3] {
    use crate::structure::{State, lagrange};
    let eps = 1e-6;
    let at = |k: usize, d: f64| {
        let mut v = [0.0; 9];
        v[k] = d;
        let state = State {
            h: v[0],
            alpha: v[1],
            h_dot: v[2],
            alpha_dot: v[3],
            beta: v[4],
            beta_dot: v[5],
        };
        lagrange::accelerations(structure, &state, 0.0, [v[6], v[7], v[8]])
    };
    let mut jac = [[0.0; 9]; 3];
    for k in 0..9 {
        let (plus, minus) = (at(k, eps), at(k, -eps));
        for i in 0..3 {
            jac[i][k] = (plus[i] - minus[i]) / (2.0 * eps);
        }
    }
    jac
}
