//! The slow references of the kernel: the plain scalar loop, and the
//! helpers the tests of the vectorised paths compare against.

#[cfg(test)]
use super::far_sum_portable;
use super::{Sources, VortexKernel};

#[cfg(test)]
pub(crate) fn far_sum_reference(
    x: f64,
    y: f64,
    s: Sources<'_>,
    d2: f64,
    cut2: f64,
) -> (f64, f64, f64) {
    far_sum_portable(x, y, s, d2, cut2)
}

/// The plain scalar loop, one pair at a time: the reference for tests and
/// benchmarks of the vectorised kernel.
pub fn velocity_at_scalar(kernel: &VortexKernel, x: f64, y: f64, s: Sources<'_>) -> (f64, f64) {
    let (mut u, mut v) = (0.0, 0.0);
    for k in 0..s.x.len() {
        let (du, dv) = kernel.unit_velocity(x, y, s.x[k], s.y[k]);
        u += s.gamma[k] * du;
        v += s.gamma[k] * dv;
    }
    (u, v)
}

/// Whether two slices hold the same bits (for tests of determinism).
#[cfg(test)]
pub(crate) fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(p, q)| p.to_bits() == q.to_bits())
}
