//! The circulation system: no penetration at the control points plus
//! Kelvin's theorem.
//!
//! Unknowns: the `Nel` bound circulations `G` and the newly shed vortex
//! `Gw`. Equations, with `A` the bound-on-control-point influence matrix
//! (constant in the body frame: `A_ij = -1 / (2 pi (x_i - x_j))` for control
//! point `x_i` and bound vortex `x_j` on the plate line) and `b` the new
//! vortex's influence column (changes with every trial pose):
//!
//! ```text
//!   A G + b Gw = r          (no penetration)
//!   1.G +   Gw = K          (Kelvin: K = -sum of the older wake)
//! ```
//!
//! `A` is inverted once; each solve is then two dot products and one
//! matrix-vector product, `O(Nel^2)`, by block elimination:
//! `Gw = (K - w.r) / (1 - w.b)` with `w = 1^T A^{-1}`, then `G = A^{-1}(r - b Gw)`.

use super::inverse::{BlockInverse, Inverse, invert};
use super::{Plate, Pose};
use std::f64::consts::PI;

/// Pre-factorised bound-vortex system of a plate of `Nel` elements.
#[derive(Debug, Clone, PartialEq)]
pub struct CirculationSolver {
    n: usize,
    /// `A^{-1}`, dense or by blocks.
    inverse: Inverse,
    /// `w = 1^T A^{-1}`.
    column_sums: Vec<f64>,
}

impl CirculationSolver {
    /// Builds and inverts the influence matrix of `elements` lumped-vortex
    /// elements of unit length (bound vortex at `j + 1/4`, control point at
    /// `j + 3/4`).
    pub fn new(elements: usize) -> Self {
        let n = elements;
        let mut a = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                let d = (i as f64 + 0.75) - (j as f64 + 0.25);
                a[i * n + j] = -1.0 / (2.0 * PI * d);
            }
        }
        Self::from_matrix(n, a)
    }

    /// The system of the plate `plate` at `pose` with its flap deflected:
    /// `A_ij` the normal velocity at control point `i` (along its element's
    /// normal) that a unit bound vortex `j` induces, from their ground
    /// positions (for a straight plate, [`CirculationSolver::new`]'s
    /// matrix to round-off).
    pub fn deflected(plate: &Plate, pose: &Pose) -> Self {
        let n = plate.elements;
        let vortices: Vec<(f64, f64)> = plate
            .vortex_x
            .iter()
            .map(|&x| plate.position(pose, x))
            .collect();
        let mut a = vec![0.0; n * n];
        for i in 0..n {
            let (cx, cy) = plate.position(pose, plate.control_x[i]);
            let (nx, ny) = plate.element_theta(pose, i).sin_cos();
            for (j, &(vx, vy)) in vortices.iter().enumerate() {
                let (dx, dy) = (cx - vx, cy - vy);
                let k = 1.0 / (2.0 * PI * (dx * dx + dy * dy));
                a[i * n + j] = dy * k * nx - dx * k * ny;
            }
        }
        Self::from_matrix(n, a)
    }

    /// The solver of influence matrix `a` (`n x n`, row-major).
    fn from_matrix(n: usize, a: Vec<f64>) -> Self {
        Self::from_inverse(n, invert(n, a))
    }

    /// The solver of the influence matrix whose inverse is `inverse`.
    pub(super) fn from_inverse(n: usize, inverse: Vec<f64>) -> Self {
        let column_sums = (0..n)
            .map(|j| (0..n).map(|i| inverse[i * n + j]).sum())
            .collect();
        Self {
            n,
            inverse: Inverse::Dense(inverse),
            column_sums,
        }
    }

    /// The solver of a deflected flap's influence matrix, from the factors
    /// of its Schur complement.
    pub(super) fn from_blocks(blocks: BlockInverse) -> Self {
        let n = blocks.m + blocks.f;
        let inverse = Inverse::Blocks(blocks);
        let column_sums = inverse.apply_transpose(&vec![1.0; n]);
        Self {
            n,
            inverse,
            column_sums,
        }
    }

    /// The influence matrix entry `A_ij` (for tests and diagnostics).
    pub fn influence(i: usize, j: usize) -> f64 {
        -1.0 / (2.0 * PI * ((i as f64 + 0.75) - (j as f64 + 0.25)))
    }

    /// `A^{-1} v`: the bound circulations that cancel the normal velocity
    /// `v` at the control points with no shed vortex (a steady solution).
    pub fn apply_inverse(&self, v: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; self.n];
        self.inverse.apply(&v[..self.n], &mut out);
        out
    }

    /// `u^T A^{-1}`: the row vector that maps a right-hand side to the
    /// functional `u . G` of the circulations it produces.
    pub fn functional(&self, u: &[f64]) -> Vec<f64> {
        self.inverse.apply_transpose(&u[..self.n])
    }

    /// Solves for the bound circulations (written into `gamma`) and returns
    /// the new wake vortex's circulation. `rhs` is the normal velocity to
    /// cancel at each control point, `column` the new vortex's unit normal
    /// influence there, `kelvin` the total the two must sum to.
    pub fn solve(&self, rhs: &[f64], column: &[f64], kelvin: f64, gamma: &mut [f64]) -> f64 {
        let n = self.n;
        let wr: f64 = self.column_sums.iter().zip(rhs).map(|(w, r)| w * r).sum();
        let wb: f64 = self
            .column_sums
            .iter()
            .zip(column)
            .map(|(w, b)| w * b)
            .sum();
        let shed = (kelvin - wr) / (1.0 - wb);
        self.inverse
            .apply_with(|j| rhs[j] - column[j] * shed, &mut gamma[..n]);
        shed
    }

    /// Solves with a leading-edge vortex as well: the unknowns are the bound
    /// circulations (written into `gamma`), the trailing-edge vortex `Gt`
    /// and the leading-edge vortex `Gl` (returned as `(Gt, Gl)`), with the
    /// leading-edge suction parameter held at `target`:
    ///
    /// ```text
    ///   A G + bt Gt + bl Gl = r                    (no penetration)
    ///   1.G + Gt + Gl       = K                    (Kelvin)
    ///   q.(-r + bt Gt + bl Gl) = target            (A0, weights q)
    /// ```
    ///
    /// The third row is the thin-aerofoil `A0` of the normal flow the bound
    /// vortices cancel ([`super::lesp`]); it does not involve `G`, so the
    /// two shed circulations come from a 2 x 2 system and `G` from one
    /// application of `A^{-1}`. `None` if that system is singular (the two
    /// vortices act alike on the plate).
    #[allow(clippy::too_many_arguments)]
    pub fn solve_with_leading_edge(
        &self,
        rhs: &[f64],
        trailing: &[f64],
        leading: &[f64],
        kelvin: f64,
        weights: &[f64],
        target: f64,
        gamma: &mut [f64],
    ) -> Option<(f64, f64)> {
        let dot = |a: &[f64], b: &[f64]| -> f64 { a.iter().zip(b).map(|(x, y)| x * y).sum() };
        let w = &self.column_sums;
        let (a11, a12, b1) = (
            1.0 - dot(w, trailing),
            1.0 - dot(w, leading),
            kelvin - dot(w, rhs),
        );
        let (a21, a22, b2) = (
            dot(weights, trailing),
            dot(weights, leading),
            target + dot(weights, rhs),
        );
        let det = a11 * a22 - a12 * a21;
        let scale = (a11.abs() + a12.abs()) * (a21.abs() + a22.abs());
        if det.is_nan() || det.abs() <= 1e-12 * scale {
            return None;
        }
        let gt = (b1 * a22 - a12 * b2) / det;
        let gl = (a11 * b2 - a21 * b1) / det;
        self.inverse.apply_with(
            |j| rhs[j] - trailing[j] * gt - leading[j] * gl,
            &mut gamma[..self.n],
        );
        Some((gt, gl))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solution_satisfies_both_equations() {
        let n = 13;
        let s = CirculationSolver::new(n);
        let rhs: Vec<f64> = (0..n).map(|i| 0.1 + 0.01 * i as f64).collect();
        let col: Vec<f64> = (0..n).map(|i| 0.02 / (1.0 + (n - i) as f64)).collect();
        let mut g = vec![0.0; n];
        let shed = s.solve(&rhs, &col, 0.3, &mut g);
        for i in 0..n {
            let lhs: f64 = (0..n)
                .map(|j| CirculationSolver::influence(i, j) * g[j])
                .sum::<f64>()
                + col[i] * shed;
            assert!((lhs - rhs[i]).abs() < 1e-13, "row {i}: {lhs} vs {}", rhs[i]);
        }
        assert!((g.iter().sum::<f64>() + shed - 0.3).abs() < 1e-13);
    }

    /// All three conditions hold with a leading-edge vortex.
    #[test]
    fn leading_edge_solution_satisfies_the_three_conditions() {
        let n = 11;
        let s = CirculationSolver::new(n);
        let rhs: Vec<f64> = (0..n).map(|i| -0.3 + 0.02 * i as f64).collect();
        let te: Vec<f64> = (0..n).map(|i| 0.02 / (1.0 + (n - i) as f64)).collect();
        let le: Vec<f64> = (0..n).map(|i| -0.1 / (0.5 + i as f64)).collect();
        let q = super::super::lesp::weights(n);
        let mut g = vec![0.0; n];
        let (gt, gl) = s
            .solve_with_leading_edge(&rhs, &te, &le, 0.1, &q, 0.19, &mut g)
            .unwrap();
        for i in 0..n {
            let lhs: f64 = (0..n)
                .map(|j| CirculationSolver::influence(i, j) * g[j])
                .sum::<f64>()
                + te[i] * gt
                + le[i] * gl;
            assert!((lhs - rhs[i]).abs() < 1e-13, "row {i}: {lhs} vs {}", rhs[i]);
        }
        assert!((g.iter().sum::<f64>() + gt + gl - 0.1).abs() < 1e-13);
        let a0: f64 = (0..n)
            .map(|i| q[i] * (-rhs[i] + te[i] * gt + le[i] * gl))
            .sum();
        assert!((a0 - 0.19).abs() < 1e-13, "{a0}");
    }
}
