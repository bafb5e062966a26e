//! Biot-Savart kernels for 2D point vortices.
//!
//! A vortex of circulation `G` (clockwise positive) at `(x0, y0)` induces at
//! `(x, y)` the velocity `G w(r^2) / (2 pi) * ((y - y0), -(x - x0))`, where
//! `w = 1 / r^2` for a singular vortex and a regularised weight inside a core
//! of radius `delta`:
//!
//! - [`CoreModel::Algebraic`]: `w = 1 / (r^2 + delta^2)` (everywhere slightly
//!   weaker than 1/r, by about `(delta/r)^2`);
//! - [`CoreModel::LambOseen`]: `w = (1 - exp(-r^2/delta^2)) / r^2`, a Gaussian
//!   core, equal to 1/r to machine precision beyond `6 delta`;
//! - [`CoreModel::Singular`]: `w = 1 / r^2` (coincident points contribute 0).
//!
//! The sums are evaluated with a vectorisation-friendly loop (eight
//! independent lanes, fixed summation order), compiled twice: once for the
//! baseline target and once with AVX2/AVX-512 enabled, chosen at run time.
//! Both paths perform the same IEEE operations in the same order, so results
//! are bit-identical whichever runs. For the Lamb-Oseen core the vectorised
//! pass skips pairs closer than the cut-off and a scalar pass adds them.

use rayon::prelude::*;
use std::f64::consts::PI;

/// Regularisation of the vortex core.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CoreModel {
    /// No regularisation: `w = 1/r^2`.
    Singular,
    /// `w = 1/(r^2 + delta^2)` (Rankine-like algebraic smoothing).
    Algebraic,
    /// Gaussian (Lamb-Oseen) core: `w = (1 - exp(-r^2/delta^2))/r^2`.
    LambOseen,
}

/// Beyond `GAUSSIAN_CUTOFF * delta` a Lamb-Oseen core equals 1/r to within
/// `exp(-36) = 2.3e-16` relative.
pub const GAUSSIAN_CUTOFF: f64 = 6.0;

/// Number of targets from which a multi-target evaluation goes parallel.
const PARALLEL_MIN_PAIRS: usize = 200_000;

/// A vortex kernel: core model and core radius `delta` (element lengths).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VortexKernel {
    /// Core model.
    pub model: CoreModel,
    /// Core radius `delta`, in element lengths.
    pub radius: f64,
}

/// Structure-of-arrays view of point vortices.
#[derive(Debug, Clone, Copy)]
pub struct Sources<'a> {
    /// Abscissae.
    pub x: &'a [f64],
    /// Ordinates.
    pub y: &'a [f64],
    /// Circulations, clockwise positive.
    pub gamma: &'a [f64],
}

impl VortexKernel {
    /// A kernel without regularisation.
    pub const SINGULAR: VortexKernel = VortexKernel {
        model: CoreModel::Singular,
        radius: 0.0,
    };

    /// The weight `w(r^2)` of the velocity law (see the module docs).
    pub fn weight(&self, r2: f64) -> f64 {
        let d2 = self.radius * self.radius;
        match self.model {
            CoreModel::Singular if r2 > 0.0 => 1.0 / r2,
            CoreModel::Algebraic if r2 + d2 > 0.0 => 1.0 / (r2 + d2),
            CoreModel::LambOseen if r2 > 0.0 => {
                if d2 > 0.0 {
                    -(-r2 / d2).exp_m1() / r2
                } else {
                    1.0 / r2
                }
            }
            _ => 0.0,
        }
    }

    /// Velocity induced at `(x, y)` by one vortex of unit circulation at `(x0, y0)`.
    pub fn unit_velocity(&self, x: f64, y: f64, x0: f64, y0: f64) -> (f64, f64) {
        let (dx, dy) = (x - x0, y - y0);
        let w = self.weight(dx * dx + dy * dy) / (2.0 * PI);
        (dy * w, -dx * w)
    }

    /// (`d2`, `cut2`) of the vectorised pass: it adds `g/(r^2 + d2)` for
    /// `r^2 > cut2` and leaves the rest to the near pass.
    fn far_parameters(&self) -> (f64, f64) {
        let d2 = self.radius * self.radius;
        match self.model {
            CoreModel::Singular => (0.0, 0.0),
            CoreModel::Algebraic => (d2, 0.0),
            CoreModel::LambOseen => (0.0, GAUSSIAN_CUTOFF * GAUSSIAN_CUTOFF * d2),
        }
    }

    /// Velocity induced at `(x, y)` by all `sources`.
    pub fn velocity_at(&self, x: f64, y: f64, sources: Sources<'_>) -> (f64, f64) {
        let (d2, cut2) = self.far_parameters();
        let (mut u, mut v, near) = far_sum(x, y, sources, d2, cut2);
        if near > 0.0 {
            let (du, dv) = self.near_sum(x, y, sources, cut2);
            u += du;
            v += dv;
        }
        (u / (2.0 * PI), v / (2.0 * PI))
    }

    /// The pairs with `0 < r^2 <= cut2` (Lamb-Oseen core only), unscaled.
    fn near_sum(&self, x: f64, y: f64, s: Sources<'_>, cut2: f64) -> (f64, f64) {
        let (mut u, mut v) = (0.0, 0.0);
        for k in 0..s.x.len() {
            let (dx, dy) = (x - s.x[k], y - s.y[k]);
            let r2 = dx * dx + dy * dy;
            if r2 > 0.0 && r2 <= cut2 {
                let w = s.gamma[k] * self.weight(r2);
                u += dy * w;
                v -= dx * w;
            }
        }
        (u, v)
    }

    /// Adds to `(u, v)` the velocity induced by `sources` at every target
    /// `(tx, ty)`; parallel over targets (rayon) when the work is large.
    /// Deterministic: each target's sum is computed in a fixed order.
    pub fn add_velocities(
        &self,
        tx: &[f64],
        ty: &[f64],
        sources: Sources<'_>,
        u: &mut [f64],
        v: &mut [f64],
    ) {
        assert!(tx.len() == ty.len() && tx.len() == u.len() && u.len() == v.len());
        let work = tx.len() * sources.x.len();
        let one = |(i, (ui, vi)): (usize, (&mut f64, &mut f64))| {
            let (du, dv) = self.velocity_at(tx[i], ty[i], sources);
            *ui += du;
            *vi += dv;
        };
        if work >= PARALLEL_MIN_PAIRS && rayon::current_num_threads() > 1 {
            u.par_iter_mut()
                .zip(v.par_iter_mut())
                .enumerate()
                .with_min_len(16)
                .for_each(one);
        } else {
            u.iter_mut().zip(v.iter_mut()).enumerate().for_each(one);
        }
    }
}

const LANES: usize = 8;

/// The vectorised pass: `sum g (dy, -dx) / (r^2 + d2)` over pairs with
/// `r^2 > cut2`, and the count of pairs with `0 < r^2 <= cut2`.
fn far_sum(x: f64, y: f64, s: Sources<'_>, d2: f64, cut2: f64) -> (f64, f64, f64) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") {
            // SAFETY: the CPU supports AVX-512F, checked just above.
            return unsafe { far_sum_avx512(x, y, s, d2, cut2) };
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            return unsafe { far_sum_avx2(x, y, s, d2, cut2) };
        }
    }
    far_sum_lanes(x, y, s, d2, cut2)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn far_sum_avx512(x: f64, y: f64, s: Sources<'_>, d2: f64, cut2: f64) -> (f64, f64, f64) {
    far_sum_lanes(x, y, s, d2, cut2)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn far_sum_avx2(x: f64, y: f64, s: Sources<'_>, d2: f64, cut2: f64) -> (f64, f64, f64) {
    far_sum_lanes(x, y, s, d2, cut2)
}

/// Portable body of the vectorised pass, inlined into each dispatch target.
#[inline(always)]
fn far_sum_lanes(x: f64, y: f64, s: Sources<'_>, d2: f64, cut2: f64) -> (f64, f64, f64) {
    let n = s.x.len().min(s.y.len()).min(s.gamma.len());
    let (xs, ys, gs) = (&s.x[..n], &s.y[..n], &s.gamma[..n]);
    let mut au = [0.0f64; LANES];
    let mut av = [0.0f64; LANES];
    let mut an = [0.0f64; LANES];
    let body = n - n % LANES;
    for ((cx, cy), cg) in xs[..body]
        .chunks_exact(LANES)
        .zip(ys[..body].chunks_exact(LANES))
        .zip(gs[..body].chunks_exact(LANES))
    {
        for k in 0..LANES {
            let dx = x - cx[k];
            let dy = y - cy[k];
            let r2 = dx * dx + dy * dy;
            let far = r2 > cut2;
            let w = if far { cg[k] / (r2 + d2) } else { 0.0 };
            an[k] += if !far && r2 > 0.0 { 1.0 } else { 0.0 };
            au[k] += dy * w;
            av[k] -= dx * w;
        }
    }
    for k in body..n {
        let lane = k - body;
        let dx = x - xs[k];
        let dy = y - ys[k];
        let r2 = dx * dx + dy * dy;
        let far = r2 > cut2;
        let w = if far { gs[k] / (r2 + d2) } else { 0.0 };
        an[lane] += if !far && r2 > 0.0 { 1.0 } else { 0.0 };
        au[lane] += dy * w;
        av[lane] -= dx * w;
    }
    let total = |a: [f64; LANES]| ((a[0] + a[4]) + (a[1] + a[5])) + ((a[2] + a[6]) + (a[3] + a[7]));
    (total(au), total(av), total(an))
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

#[cfg(test)]
mod tests {
    use super::*;

    fn cloud(n: usize, seed: u64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let mut state = seed;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut x = Vec::new();
        let mut y = Vec::new();
        let mut g = Vec::new();
        for _ in 0..n {
            x.push(10.0 * next());
            y.push(0.3 * next());
            g.push(next() - 0.5);
        }
        (x, y, g)
    }

    #[test]
    fn vectorised_matches_scalar_for_every_core() {
        let (x, y, g) = cloud(1037, 7);
        let s = Sources {
            x: &x,
            y: &y,
            gamma: &g,
        };
        for model in [
            CoreModel::Singular,
            CoreModel::Algebraic,
            CoreModel::LambOseen,
        ] {
            let k = VortexKernel {
                model,
                radius: 0.05,
            };
            for i in (0..x.len()).step_by(97) {
                let (u, v) = k.velocity_at(x[i], y[i], s);
                let (us, vs) = velocity_at_scalar(&k, x[i], y[i], s);
                let scale = us.abs().max(vs.abs());
                assert!((u - us).abs() <= 1e-12 * scale, "{model:?} u {u} {us}");
                assert!((v - vs).abs() <= 1e-12 * scale, "{model:?} v {v} {vs}");
            }
        }
    }

    #[test]
    fn point_vortex_law_and_cores() {
        // A clockwise unit vortex at the origin: at (0, 1) the flow goes +x
        // with speed 1/(2 pi).
        let k = VortexKernel::SINGULAR;
        let (u, v) = k.unit_velocity(0.0, 1.0, 0.0, 0.0);
        assert!((u - 1.0 / (2.0 * PI)).abs() < 1e-15 && v.abs() < 1e-15);
        let lo = VortexKernel {
            model: CoreModel::LambOseen,
            radius: 0.1,
        };
        // Far outside the core the Gaussian core is exactly singular ...
        assert_eq!(lo.weight(0.7 * 0.7), 1.0 / (0.7 * 0.7));
        // ... and near the centre it is solid-body rotation: w -> 1/delta^2.
        assert!((lo.weight(1e-12) - 100.0).abs() < 1e-6);
        let al = VortexKernel {
            model: CoreModel::Algebraic,
            radius: 0.1,
        };
        assert!((al.weight(1.0) - 1.0 / 1.01).abs() < 1e-15);
        assert_eq!(k.weight(0.0), 0.0);
    }
}
