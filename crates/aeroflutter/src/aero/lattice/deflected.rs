//! The plate's influence on itself with its flap deflected, rebuilt at
//! every flap angle by blocks.
//!
//! With the elements ahead of the hinge first (`m` of them) and the flap's
//! after (`f`), the influence matrix is `[[A11, A12], [A21, A22]]`. Each
//! segment is rigid, so its own block (`A11`, `A22`) is the straight
//! plate's whatever the angle; only the cross blocks change. With `A11^-1`
//! formed once, the inverse follows from the Schur complement `S = A22 -
//! A21 C`, `C = A11^-1 A12`, `D = A21 A11^-1`:
//!
//! ```text
//! A^-1 = [[A11^-1 + C S^-1 D, -C S^-1], [-S^-1 D, S^-1]]
//! ```
//!
//! The solver keeps `A11^-1`, `A21`, `C` and `S^-1` and applies `A^-1`
//! from them ([`super::inverse`]) instead of assembling it: the rebuild is
//! the two cross blocks, `C`, `S` and the inversion of `S`, about a tenth
//! of the work of inverting `A` whole at a hinge at 75 % chord.

use super::inverse::{BlockInverse, invert};
use super::solve::CirculationSolver;
use super::{Plate, Pose};
use std::f64::consts::PI;
use std::sync::Arc;

/// The constant part of a flapped plate's system: `A11^-1` and the sizes.
#[derive(Debug, Clone, PartialEq)]
pub struct DeflectedSystem {
    /// Elements in all.
    n: usize,
    /// Elements ahead of the hinge.
    m: usize,
    /// `A11^-1`, row-major `m x m`.
    main_inverse: Arc<Vec<f64>>,
}

impl DeflectedSystem {
    /// The system of `plate` (which has a flap).
    pub fn new(plate: &Plate) -> Self {
        let (n, m) = (plate.elements, plate.flap_start);
        let mut a = vec![0.0; m * m];
        for i in 0..m {
            for j in 0..m {
                a[i * m + j] = CirculationSolver::influence(i, j);
            }
        }
        Self {
            n,
            m,
            main_inverse: Arc::new(invert(m, a)),
        }
    }

    /// The circulation solver of the plate at `pose` (its flap at
    /// `pose.beta`).
    pub fn solver(&self, plate: &Plate, pose: &Pose) -> CirculationSolver {
        let (n, m) = (self.n, self.m);
        let f = n - m;
        let control: Vec<(f64, f64)> = plate
            .control_x
            .iter()
            .map(|&x| plate.position(pose, x))
            .collect();
        let vortex: Vec<(f64, f64)> = plate
            .vortex_x
            .iter()
            .map(|&x| plate.position(pose, x))
            .collect();
        let normals = [pose.theta.sin_cos(), (pose.theta + pose.beta).sin_cos()];
        let influence = |i: usize, j: usize| {
            let (nx, ny) = normals[usize::from(i >= m)];
            let (dx, dy) = (control[i].0 - vortex[j].0, control[i].1 - vortex[j].1);
            let k = 1.0 / (2.0 * PI * (dx * dx + dy * dy));
            dy * k * nx - dx * k * ny
        };
        let inv11 = &self.main_inverse;
        // C = A11^-1 A12 (m x f).
        let a12: Vec<f64> = (0..m)
            .flat_map(|i| (0..f).map(move |j| (i, m + j)))
            .map(|(i, j)| influence(i, j))
            .collect();
        let a21: Vec<f64> = (0..f)
            .flat_map(|i| (0..m).map(move |j| (m + i, j)))
            .map(|(i, j)| influence(i, j))
            .collect();
        let mut c = vec![0.0; m * f];
        for i in 0..m {
            let row = &mut c[i * f..(i + 1) * f];
            for k in 0..m {
                let v = inv11[i * m + k];
                for (cj, a) in row.iter_mut().zip(&a12[k * f..(k + 1) * f]) {
                    *cj += v * a;
                }
            }
        }
        // S = A22 - A21 C, inverted.
        let mut s = vec![0.0; f * f];
        for i in 0..f {
            let row = &mut s[i * f..(i + 1) * f];
            for (j, sj) in row.iter_mut().enumerate() {
                *sj = CirculationSolver::influence(m + i, m + j);
            }
            for k in 0..m {
                let v = a21[i * m + k];
                for (sj, ckj) in row.iter_mut().zip(&c[k * f..(k + 1) * f]) {
                    *sj -= v * ckj;
                }
            }
        }
        CirculationSolver::from_blocks(BlockInverse {
            m,
            f,
            main_inverse: Arc::clone(inv11),
            a21,
            c,
            schur_inverse: invert(f, s),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The block inverse is the whole matrix's inverse: its solves agree
    /// with the directly built solver's to round-off, at several angles.
    #[test]
    fn block_inverse_matches_the_direct_one() {
        for (n, hinge) in [(20, 15), (40, 24), (41, 30)] {
            let plate = Plate::with_flap(n, -0.4, hinge);
            let system = DeflectedSystem::new(&plate);
            for beta in [0.0, 0.05, -0.3, 0.7] {
                let pose = Pose {
                    beta,
                    theta: 0.1,
                    h: 2.0,
                    ..Pose::default()
                };
                let direct = CirculationSolver::deflected(&plate, &pose);
                let blocks = system.solver(&plate, &pose);
                let rhs: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
                let a = direct.apply_inverse(&rhs);
                let b = blocks.apply_inverse(&rhs);
                let scale = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                for (x, y) in a.iter().zip(&b) {
                    assert!((x - y).abs() < 1e-11 * scale, "n {n} beta {beta}: {x} {y}");
                }
                for u in [vec![1.0; n], rhs.clone()] {
                    let (wa, wb) = (direct.functional(&u), blocks.functional(&u));
                    for (x, y) in wa.iter().zip(&wb) {
                        assert!((x - y).abs() < 1e-11 * scale.max(1.0), "{x} {y}");
                    }
                }
                // The shed vortex's solve (the column sums) agrees too.
                let column: Vec<f64> = (0..n).map(|i| 0.02 / (1.0 + (n - i) as f64)).collect();
                let (mut ga, mut gb) = (vec![0.0; n], vec![0.0; n]);
                let sa = direct.solve(&rhs, &column, 0.3, &mut ga);
                let sb = blocks.solve(&rhs, &column, 0.3, &mut gb);
                assert!((sa - sb).abs() < 1e-11 * sa.abs().max(1.0), "{sa} {sb}");
            }
        }
    }
}
