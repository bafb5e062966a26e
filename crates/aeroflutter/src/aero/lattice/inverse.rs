//! The inverse of the plate's influence matrix `A`, applied to vectors:
//! dense for a straight plate (formed once), or by blocks for a plate whose
//! flap is deflected (rebuilt at every flap angle, [`super::deflected`]).
//!
//! The block form keeps the factors of the Schur complement instead of
//! assembling `A^-1`: with the elements ahead of the hinge first (`m` of
//! them) and the flap's after (`f`), `A = [[A11, A12], [A21, A22]]`,
//! `C = A11^-1 A12` and `S = A22 - A21 C`,
//!
//! ```text
//! A^-1 [v1; v2] = [y - C z; z],   y = A11^-1 v1,   z = S^-1 (v2 - A21 y)
//! ```
//!
//! which costs what the dense product costs (`n^2` multiplications) and
//! spares the rebuild the three products that assembling `A^-1` takes.

use std::sync::Arc;

/// `A^-1` of a plate, in the form that applies it.
#[derive(Debug, Clone, PartialEq)]
pub enum Inverse {
    /// `A^-1` itself, row-major `n x n`.
    Dense(Vec<f64>),
    /// The factors of a deflected flap's Schur complement.
    Blocks(BlockInverse),
}

/// The Schur-complement factors of `A^-1` for a plate split at element
/// `m` (see the module's note).
#[derive(Debug, Clone, PartialEq)]
pub struct BlockInverse {
    /// Elements ahead of the hinge.
    pub m: usize,
    /// Elements on the flap.
    pub f: usize,
    /// `A11^-1`, row-major `m x m` (the same at every flap angle).
    pub main_inverse: Arc<Vec<f64>>,
    /// `A21`, row-major `f x m`.
    pub a21: Vec<f64>,
    /// `C = A11^-1 A12`, row-major `m x f`.
    pub c: Vec<f64>,
    /// `S^-1`, row-major `f x f`.
    pub schur_inverse: Vec<f64>,
}

impl Inverse {
    /// `A^-1 v`, written into `out` (both of the plate's length).
    pub fn apply(&self, v: &[f64], out: &mut [f64]) {
        self.apply_with(|j| v[j], out);
    }

    /// `A^-1 v` into `out`, with `v`'s entries given by `v(j)` (evaluated
    /// where they are used, so that a right-hand side made of parts needs
    /// no vector of its own on a dense inverse).
    pub fn apply_with(&self, v: impl Fn(usize) -> f64, out: &mut [f64]) {
        let n = out.len();
        match self {
            Inverse::Dense(inverse) => {
                for (i, o) in out.iter_mut().enumerate() {
                    *o = inverse[i * n..(i + 1) * n]
                        .iter()
                        .enumerate()
                        .map(|(j, a)| a * v(j))
                        .sum();
                }
            }
            Inverse::Blocks(blocks) => {
                let v: Vec<f64> = (0..n).map(v).collect();
                blocks.apply(&v, out);
            }
        }
    }

    /// `u^T A^-1`: the row vector that maps a right-hand side to the
    /// functional `u . G` of the circulations it produces.
    pub fn apply_transpose(&self, u: &[f64]) -> Vec<f64> {
        match self {
            Inverse::Dense(inverse) => {
                let n = u.len();
                (0..n)
                    .map(|j| (0..n).map(|i| u[i] * inverse[i * n + j]).sum())
                    .collect()
            }
            Inverse::Blocks(blocks) => blocks.apply_transpose(u),
        }
    }
}

/// `sum_k row[k] x[k]`.
fn dot(row: &[f64], x: &[f64]) -> f64 {
    row.iter().zip(x).map(|(a, b)| a * b).sum()
}

impl BlockInverse {
    /// `A^-1 v` into `out`.
    fn apply(&self, v: &[f64], out: &mut [f64]) {
        let (m, f) = (self.m, self.f);
        let inv11 = &self.main_inverse;
        let (v1, v2) = v.split_at(m);
        let y: Vec<f64> = (0..m)
            .map(|i| dot(&inv11[i * m..(i + 1) * m], v1))
            .collect();
        let t: Vec<f64> = (0..f)
            .map(|i| v2[i] - dot(&self.a21[i * m..(i + 1) * m], &y))
            .collect();
        let (o1, o2) = out.split_at_mut(m);
        for (i, o) in o2.iter_mut().enumerate().take(f) {
            *o = dot(&self.schur_inverse[i * f..(i + 1) * f], &t);
        }
        for (i, o) in o1.iter_mut().enumerate() {
            *o = y[i] - dot(&self.c[i * f..(i + 1) * f], o2);
        }
    }

    /// `u^T A^-1`: `[(u1 - A21^T q)^T A11^-1, q]` with
    /// `q^T = (u2 - C^T u1)^T S^-1`.
    fn apply_transpose(&self, u: &[f64]) -> Vec<f64> {
        let (m, f) = (self.m, self.f);
        let (u1, u2) = u.split_at(m);
        let mut p = u2.to_vec();
        for (i, &ui) in u1.iter().enumerate() {
            for (pj, cij) in p.iter_mut().zip(&self.c[i * f..(i + 1) * f]) {
                *pj -= ui * cij;
            }
        }
        let mut q = vec![0.0; f];
        for (k, &pk) in p.iter().enumerate() {
            for (qj, s) in q.iter_mut().zip(&self.schur_inverse[k * f..(k + 1) * f]) {
                *qj += pk * s;
            }
        }
        let mut r = u1.to_vec();
        for (k, &qk) in q.iter().enumerate() {
            for (rj, a) in r.iter_mut().zip(&self.a21[k * m..(k + 1) * m]) {
                *rj -= qk * a;
            }
        }
        let mut out = vec![0.0; m + f];
        for (i, &ri) in r.iter().enumerate() {
            let row = &self.main_inverse[i * m..(i + 1) * m];
            for (o, a) in out[..m].iter_mut().zip(row) {
                *o += ri * a;
            }
        }
        out[m..].copy_from_slice(&q);
        out
    }
}

/// Gauss-Jordan inversion with partial pivoting of a dense `n x n` matrix.
/// The lumped-vortex matrix is well conditioned (diagonally dominant in
/// structure), so this is accurate to round-off for the sizes used here.
///
/// Not faer: the inverse is formed once per plate and then applied by
/// [`super::CirculationSolver::solve`] every corrector evaluation;
/// replacing it by faer's LU would change the bits of every history, for a
/// step that runs once per plate.
pub fn invert(n: usize, mut a: Vec<f64>) -> Vec<f64> {
    let mut inv = vec![0.0; n * n];
    for i in 0..n {
        inv[i * n + i] = 1.0;
    }
    for col in 0..n {
        let pivot = (col..n)
            .max_by(|&p, &q| a[p * n + col].abs().total_cmp(&a[q * n + col].abs()))
            .unwrap_or(col);
        if pivot != col {
            for k in 0..n {
                a.swap(col * n + k, pivot * n + k);
                inv.swap(col * n + k, pivot * n + k);
            }
        }
        let p = a[col * n + col];
        for k in 0..n {
            a[col * n + k] /= p;
            inv[col * n + k] /= p;
        }
        for row in 0..n {
            if row != col {
                let f = a[row * n + col];
                if f != 0.0 {
                    for k in 0..n {
                        a[row * n + k] -= f * a[col * n + k];
                        inv[row * n + k] -= f * inv[col * n + k];
                    }
                }
            }
        }
    }
    inv
}
