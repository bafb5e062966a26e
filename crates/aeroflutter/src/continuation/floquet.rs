//! Floquet multipliers of a periodic orbit from its monodromy matrix, and
//! the counts that change at its bifurcations.

use super::hopf::eigen;
use num_complex::Complex64;

/// Relative imaginary part below which a multiplier counts as real.
const REAL: f64 = 1e-7;

/// The multipliers of one orbit.
#[derive(Debug, Clone, PartialEq)]
pub struct Multipliers {
    /// The one that belongs to the orbit's own direction (1 in exact
    /// arithmetic; its distance from 1 measures the shooting's accuracy).
    pub trivial: Complex64,
    /// The others, largest modulus first.
    pub others: Vec<Complex64>,
    /// Right eigenvectors of `others`, in order.
    pub vectors: Vec<Vec<Complex64>>,
}

/// How many multipliers are outside the unit circle, by kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Unstable {
    /// Real, beyond +1 (changes at a fold).
    pub real_positive: usize,
    /// Real, beyond -1 (changes at a period doubling).
    pub real_negative: usize,
    /// Complex pairs' members (changes at a Neimark-Sacker point).
    pub complex: usize,
}

impl Unstable {
    /// All of them.
    pub fn total(&self) -> usize {
        self.real_positive + self.real_negative + self.complex
    }
}

/// The multiplier nearest 1 (the trivial one) and the others with their
/// companions, largest modulus first; `None` when there are none.
fn split_trivial<T>(mut all: Vec<(Complex64, T)>) -> Option<(Complex64, Vec<(Complex64, T)>)> {
    let k = (0..all.len())
        .min_by(|&a, &b| (all[a].0 - 1.0).norm().total_cmp(&(all[b].0 - 1.0).norm()))?;
    let trivial = all.remove(k).0;
    all.sort_by(|a, b| b.0.norm().total_cmp(&a.0.norm()));
    Some((trivial, all))
}

impl Multipliers {
    /// The multipliers of the monodromy matrix `m` (`n x n`, row-major).
    pub fn of(m: &[f64], n: usize) -> Option<Self> {
        let (trivial, rest) = split_trivial(eigen(m, n)?)?;
        Some(Self {
            trivial,
            others: rest.iter().map(|p| p.0).collect(),
            vectors: rest.into_iter().map(|p| p.1).collect(),
        })
    }

    /// The multipliers `values` without their eigenvectors (an estimate's):
    /// the one nearest 1 is the trivial one, the others largest first.
    /// `None` when there are none.
    pub fn from_values(values: Vec<Complex64>) -> Option<Self> {
        let (trivial, rest) = split_trivial(values.into_iter().map(|v| (v, ())).collect())?;
        Some(Self {
            trivial,
            vectors: vec![Vec::new(); rest.len()],
            others: rest.into_iter().map(|p| p.0).collect(),
        })
    }

    /// Whether every multiplier but the trivial one is inside the circle.
    pub fn stable(&self) -> bool {
        self.others.iter().all(|m| m.norm() < 1.0)
    }

    /// The counts outside the circle.
    pub fn unstable(&self) -> Unstable {
        let mut u = Unstable::default();
        for m in &self.others {
            if m.norm() <= 1.0 {
                continue;
            }
            if m.im.abs() > REAL * m.norm() {
                u.complex += 1;
            } else if m.re > 0.0 {
                u.real_positive += 1;
            } else {
                u.real_negative += 1;
            }
        }
        u
    }

    /// The multiplier nearest the unit circle of the kind `pick` selects.
    pub fn critical(&self, pick: impl Fn(&Complex64) -> bool) -> Option<(Complex64, &[Complex64])> {
        self.others
            .iter()
            .zip(&self.vectors)
            .filter(|(m, _)| pick(m))
            .min_by(|a, b| {
                (a.0.norm() - 1.0)
                    .abs()
                    .total_cmp(&(b.0.norm() - 1.0).abs())
            })
            .map(|(m, v)| (*m, v.as_slice()))
    }

    /// Whether `m` counts as real.
    pub fn is_real(m: &Complex64) -> bool {
        m.im.abs() <= REAL * m.norm()
    }
}
