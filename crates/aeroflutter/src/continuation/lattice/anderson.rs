//! Anderson acceleration of the lattice shooting's iteration.
//!
//! The chord-Newton step on the section's unknowns leaves the rest of the
//! state (the wake, the integrator's history) to a Picard iteration, so
//! the error falls only by the period's largest non-trivial multiplier per
//! iteration (0.43 at the paper's V = 2.21, 4 deg). Anderson's method
//! (D. G. Anderson, J. ACM 12, 1965; Walker & Ni, SIAM J. Numer. Anal.
//! 49, 2011) combines the last few iterates so that the combination's
//! residual is least: with `m` of them the slowest `m` modes of a linear
//! contraction are cancelled. The residual measured is the Newton step on
//! the unknowns (in their units), which sees every mode that reaches the
//! section; the combination is taken of the whole states.

use super::state::{add_difference, with_section};
use crate::simulation::Checkpoint;

/// Iterates combined (the depth of the acceleration).
pub(super) const DEPTH: usize = 3;

/// One iterate: the map's image `g` (a whole state), its unknowns
/// `(h, alpha, h', dtau, V)`, and its residual `f` (the Newton step on the
/// free unknowns, in their units).
struct Iterate {
    g: Checkpoint,
    u: [f64; 5],
    f: [f64; 4],
}

/// The last iterates of the map, at most [`DEPTH`] + 1.
#[derive(Default)]
pub(super) struct Anderson {
    past: Vec<Iterate>,
}

impl Anderson {
    /// Forgets the iterates (after the map changed: a new Jacobian, or a
    /// residual that grew).
    pub(super) fn reset(&mut self) {
        self.past.clear();
    }

    /// The next iterate from the map's newest image `g` (unknowns `u`,
    /// residual `f`): `g` itself while fewer than two images are kept or
    /// the states cannot be combined, else `g - sum gamma_j (g_{j+1} -
    /// g_j)` with `gamma` the least-squares fit of `f` by the residuals'
    /// differences.
    pub(super) fn next(
        &mut self,
        g: Checkpoint,
        u: [f64; 5],
        f: [f64; 4],
    ) -> (Checkpoint, [f64; 5]) {
        if self.past.len() > DEPTH {
            self.past.remove(0);
        }
        self.past.push(Iterate { g, u, f });
        let newest = self.past.last().expect("just pushed");
        let m = self.past.len() - 1;
        let fallback = (newest.g.clone(), newest.u);
        if m == 0 {
            return fallback;
        }
        // Columns of the residuals' differences, and the normal equations.
        let df: Vec<[f64; 4]> = (0..m)
            .map(|j| std::array::from_fn(|i| self.past[j + 1].f[i] - self.past[j].f[i]))
            .collect();
        let dot = |a: &[f64; 4], b: &[f64; 4]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        let mut normal = vec![0.0; m * m];
        let mut rhs = vec![0.0; m];
        for j in 0..m {
            for l in 0..m {
                normal[j * m + l] = dot(&df[j], &df[l]);
            }
            rhs[j] = dot(&df[j], &newest.f);
        }
        let Some(gamma) = solve_symmetric(&mut normal, &mut rhs, m) else {
            return fallback;
        };
        let mut x = newest.g.clone();
        let mut u = newest.u;
        for (j, &c) in gamma.iter().enumerate() {
            let (a, b) = (&self.past[j], &self.past[j + 1]);
            if !add_difference(&mut x, &a.g, &b.g, -c) {
                return fallback;
            }
            for (k, value) in u.iter_mut().enumerate() {
                *value -= c * (b.u[k] - a.u[k]);
            }
        }
        (with_section(&x, &u), u)
    }
}

/// Solves the small symmetric system `a x = b` (`n x n`, row-major) by
/// Gaussian elimination with partial pivoting, with a relative ridge of
/// 1e-12 on the diagonal; `None` if it is singular or not finite.
fn solve_symmetric(a: &mut [f64], b: &mut [f64], n: usize) -> Option<Vec<f64>> {
    let scale = (0..n).map(|i| a[i * n + i]).fold(0.0, f64::max);
    if !(scale.is_finite() && scale > 0.0) {
        return None;
    }
    for i in 0..n {
        a[i * n + i] += 1e-12 * scale;
    }
    for col in 0..n {
        let pivot = (col..n)
            .max_by(|&p, &q| a[p * n + col].abs().total_cmp(&a[q * n + col].abs()))
            .expect("a row");
        if a[pivot * n + col].abs() <= 1e-300 {
            return None;
        }
        for k in 0..n {
            a.swap(col * n + k, pivot * n + k);
        }
        b.swap(col, pivot);
        for row in col + 1..n {
            let factor = a[row * n + col] / a[col * n + col];
            for k in col..n {
                a[row * n + k] -= factor * a[col * n + k];
            }
            b[row] -= factor * b[col];
        }
    }
    let mut x = vec![0.0; n];
    for row in (0..n).rev() {
        let tail: f64 = (row + 1..n).map(|k| a[row * n + k] * x[k]).sum();
        x[row] = (b[row] - tail) / a[row * n + row];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

#[cfg(test)]
mod tests {
    use super::solve_symmetric;

    #[test]
    fn the_small_solve_solves() {
        let mut a = vec![4.0, 1.0, 0.5, 1.0, 3.0, 0.2, 0.5, 0.2, 2.0];
        let x = [1.0, -2.0, 0.5];
        let mut b: Vec<f64> = (0..3)
            .map(|i| (0..3).map(|k| a[i * 3 + k] * x[k]).sum())
            .collect();
        let got = solve_symmetric(&mut a, &mut b, 3).unwrap();
        for k in 0..3 {
            assert!((got[k] - x[k]).abs() < 1e-10, "{got:?}");
        }
        assert!(solve_symmetric(&mut [0.0], &mut [1.0], 1).is_none());
    }
}
