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
//! The sums are evaluated in eight independent lanes with a fixed
//! summation order: with AVX-512 or AVX2 intrinsics where the processor has
//! them (detected at run time, so the default build is fast), or with a
//! portable scalar version of the same lanes elsewhere. Every path performs
//! the same IEEE operations in the same order, so results are bit-identical
//! whichever runs. The products that are added (`dx^2 + dy^2` and the
//! accumulations) are fused multiply-adds: a fused multiply-add is
//! correctly rounded, so the vector instructions and `f64::mul_add` give
//! the same bits (the portable lanes are compiled with FMA enabled where
//! the processor has it, and call the correctly rounded library routine
//! elsewhere). For the Lamb-Oseen core the vectorised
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

/// Pairs from which a multi-target evaluation goes parallel on rayon's
/// pool (below, from [`TEAM_MIN_PAIRS`], on the step's team: measured,
/// rayon's wake-up costs more than sections of this size save).
const PARALLEL_MIN_PAIRS: usize = 2_000_000;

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
        let pairs = tx.len() * sources.x.len();
        let f = |x, y| self.velocity_at(x, y, sources);
        if pairs >= PARALLEL_MIN_PAIRS {
            add_per_target(tx, ty, u, v, true, 16, f);
        } else if pairs >= TEAM_MIN_PAIRS && tx.len() >= 2 {
            halves(tx, ty, u, v, |tx, ty, u, v| {
                add_per_target(tx, ty, u, v, false, 16, f);
            });
        } else {
            add_per_target(tx, ty, u, v, false, 16, f);
        }
    }

    /// Adds to `(u, v)` the velocity the vortices `(x, y, g)` induce at
    /// their own positions (each excluding itself), by direct summation
    /// with each pair computed once: the pair's weight serves both
    /// vortices. Vectorised along each row `j > i`; parallel over a fixed
    /// partition of the rows, so the result does not depend on the number
    /// of threads.
    pub fn add_self_velocities(
        &self,
        x: &[f64],
        y: &[f64],
        g: &[f64],
        u: &mut [f64],
        v: &mut [f64],
    ) {
        let n = x.len();
        assert!(y.len() == n && g.len() == n && u.len() == n && v.len() == n);
        if n == 0 {
            return;
        }
        let blocks = if n >= SELF_PARALLEL_MIN {
            SELF_BLOCKS
        } else if n >= SELF_TEAM_MIN {
            2
        } else {
            1
        };
        // Row ranges of equal work (row i has n - 1 - i pairs).
        let total = (n * (n - 1) / 2) as f64;
        let mut bounds = vec![0usize];
        for b in 1..blocks {
            let left = total * (1.0 - b as f64 / blocks as f64);
            // rows from r on hold (n - r)(n - r - 1)/2 pairs
            let r = n as f64 - 0.5 - (2.0 * left + 0.25).sqrt();
            bounds.push((r.max(0.0) as usize).clamp(*bounds.last().unwrap(), n));
        }
        bounds.push(n);
        let run = |b: usize| -> (Vec<f64>, Vec<f64>) {
            let (from, to) = (bounds[b], bounds[b + 1]);
            let (mut bu, mut bv) = (vec![0.0; n - from], vec![0.0; n - from]);
            let rows = Sources {
                x: &x[from..],
                y: &y[from..],
                gamma: &g[from..],
            };
            self.add_pairs_of_rows(rows, to - from, &mut bu, &mut bv);
            (bu, bv)
        };
        let parts: Vec<(Vec<f64>, Vec<f64>)> = if blocks == 2 {
            let (mut first, mut second) = (None, None);
            super::team::join(|| first = Some(run(0)), || second = Some(run(1)));
            vec![first.expect("block 0 ran"), second.expect("block 1 ran")]
        } else if blocks > 1 && rayon::current_num_threads() > 1 {
            (0..blocks).into_par_iter().map(run).collect()
        } else {
            (0..blocks).map(run).collect()
        };
        let (mut su, mut sv) = (vec![0.0; n], vec![0.0; n]);
        for (b, (bu, bv)) in parts.iter().enumerate() {
            let from = bounds[b];
            for k in 0..bu.len() {
                su[from + k] += bu[k];
                sv[from + k] += bv[k];
            }
        }
        for i in 0..n {
            u[i] += su[i] / (2.0 * PI);
            v[i] += sv[i] / (2.0 * PI);
        }
    }

    /// The pairs of the point `me` with the points `s` closer than the
    /// cut-off, both ways, unscaled (`me`'s share into `out`).
    fn near_row(
        &self,
        (xi, yi, gi): (f64, f64, f64),
        s: Sources<'_>,
        cut2: f64,
        out: (&mut f64, &mut f64),
        u: &mut [f64],
        v: &mut [f64],
    ) {
        let (x, y, g) = (s.x, s.y, s.gamma);
        for j in 0..x.len() {
            let (dx, dy) = (xi - x[j], yi - y[j]);
            let r2 = dx * dx + dy * dy;
            if r2 > 0.0 && r2 <= cut2 {
                let w = self.weight(r2);
                *out.0 += g[j] * w * dy;
                *out.1 -= g[j] * w * dx;
                u[j] -= gi * w * dy;
                v[j] += gi * w * dx;
            }
        }
    }

    /// Adds to `(u, v)` the velocities the points `s` induce on one
    /// another (each pair computed once, for both; unscaled: times `2 pi`),
    /// on one thread.
    pub(crate) fn add_pairs_within(&self, s: Sources<'_>, u: &mut [f64], v: &mut [f64]) {
        self.add_pairs_of_rows(s, s.x.len(), u, v);
    }

    /// The pairs `(i, j)` with `i < rows` and `j > i` of the points `s`,
    /// both ways, unscaled, on one thread, row by row.
    fn add_pairs_of_rows(&self, s: Sources<'_>, rows: usize, u: &mut [f64], v: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx512f") {
                // SAFETY: the CPU supports AVX-512F, checked just above.
                return unsafe { simd::pairs_of_rows_avx512(self, s, rows, u, v) };
            }
            if std::arch::is_x86_feature_detected!("fma") {
                // SAFETY: the CPU supports FMA, checked just above.
                return unsafe { simd::pairs_of_rows_fma(self, s, rows, u, v) };
            }
        }
        self.pairs_of_rows_with(s, rows, u, v, sym_row_portable);
    }

    /// [`VortexKernel::add_pairs_of_rows`] with the row kernel `row`.
    #[inline(always)]
    fn pairs_of_rows_with(
        &self,
        s: Sources<'_>,
        rows: usize,
        u: &mut [f64],
        v: &mut [f64],
        row: impl Fn((f64, f64, f64), Sources<'_>, f64, f64, &mut [f64], &mut [f64]) -> (f64, f64, f64)
        + Copy,
    ) {
        for i in 0..rows {
            let (head, rest) = split_after(s, i);
            let (head_u, rest_u) = u.split_at_mut(i + 1);
            let (head_v, rest_v) = v.split_at_mut(i + 1);
            self.pairs_between_with(
                head,
                rest,
                (&mut head_u[i..], &mut head_v[i..]),
                (rest_u, rest_v),
                row,
            );
        }
    }

    /// Adds to `(ua, va)` the velocities the points `b` induce at the points
    /// `a`, and to `(ub, vb)` those `a` induce at `b` (each pair computed
    /// once, for both; unscaled: times `2 pi`), on one thread. The two sets
    /// are disjoint.
    pub(crate) fn add_pairs_between(
        &self,
        a: Sources<'_>,
        b: Sources<'_>,
        ua: (&mut [f64], &mut [f64]),
        ub: (&mut [f64], &mut [f64]),
    ) {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx512f") {
                // SAFETY: the CPU supports AVX-512F, checked just above.
                return unsafe { simd::pairs_between_avx512(self, a, b, ua, ub) };
            }
            if std::arch::is_x86_feature_detected!("fma") {
                // SAFETY: the CPU supports FMA, checked just above.
                return unsafe { simd::pairs_between_fma(self, a, b, ua, ub) };
            }
        }
        self.pairs_between_with(a, b, ua, ub, sym_row_portable);
    }

    /// [`VortexKernel::add_pairs_between`] with the row kernel `row`
    /// (inlined into each path's copy).
    #[inline(always)]
    fn pairs_between_with(
        &self,
        a: Sources<'_>,
        b: Sources<'_>,
        (ua, va): (&mut [f64], &mut [f64]),
        (ub, vb): (&mut [f64], &mut [f64]),
        row: impl Fn((f64, f64, f64), Sources<'_>, f64, f64, &mut [f64], &mut [f64]) -> (f64, f64, f64),
    ) {
        let (d2, cut2) = self.far_parameters();
        for i in 0..a.x.len() {
            let me = (a.x[i], a.y[i], a.gamma[i]);
            let (du, dv, near) = row(me, b, d2, cut2, ub, vb);
            ua[i] += du;
            va[i] += dv;
            if near > 0.0 {
                self.near_row(me, b, cut2, (&mut ua[i], &mut va[i]), ub, vb);
            }
        }
    }

    /// Adds to `(u, v)` the velocity induced at many targets `(tx, ty)` by
    /// a few `sources` (the bound vortices or a new vortex on the wake):
    /// vectorised over targets, each target summing the sources in order.
    /// Parallel over targets when the work is large; deterministic.
    pub fn add_velocities_over_targets(
        &self,
        tx: &[f64],
        ty: &[f64],
        sources: Sources<'_>,
        u: &mut [f64],
        v: &mut [f64],
    ) {
        assert!(tx.len() == ty.len() && tx.len() == u.len() && u.len() == v.len());
        source_len(&sources);
        let block = |(b, (ub, vb)): (usize, (&mut [f64], &mut [f64]))| {
            let from = b * TARGET_BLOCK;
            let to = from + ub.len();
            self.add_over_targets_serial(&tx[from..to], &ty[from..to], sources, ub, vb);
        };
        let pairs = tx.len() * sources.x.len();
        if (TEAM_MIN_PAIRS..PARALLEL_MIN_PAIRS).contains(&pairs) && tx.len() >= 2 * LANES {
            // Split at a multiple of the lanes, so that every target is in
            // the same group of eight as in one pass.
            let mid = (tx.len() / 2).div_ceil(LANES) * LANES;
            let (u0, u1) = u.split_at_mut(mid);
            let (v0, v1) = v.split_at_mut(mid);
            super::team::join(
                || self.add_over_targets_serial(&tx[..mid], &ty[..mid], sources, u0, v0),
                || self.add_over_targets_serial(&tx[mid..], &ty[mid..], sources, u1, v1),
            );
            return;
        }
        if pairs >= PARALLEL_MIN_PAIRS / 4
            && tx.len() > TARGET_BLOCK
            && rayon::current_num_threads() > 1
        {
            u.par_chunks_mut(TARGET_BLOCK)
                .zip(v.par_chunks_mut(TARGET_BLOCK))
                .enumerate()
                .for_each(block);
        } else {
            u.chunks_mut(TARGET_BLOCK)
                .zip(v.chunks_mut(TARGET_BLOCK))
                .enumerate()
                .for_each(block);
        }
    }

    /// [`VortexKernel::add_velocities_over_targets`] on one thread: eight
    /// targets at a time (the last group padded with copies of its last
    /// target), so every target gets the same operations.
    pub(crate) fn add_over_targets_serial(
        &self,
        tx: &[f64],
        ty: &[f64],
        sources: Sources<'_>,
        u: &mut [f64],
        v: &mut [f64],
    ) {
        let (d2, cut2) = self.far_parameters();
        let n = tx.len();
        let mut i = 0;
        while i < n {
            let take = LANES.min(n - i);
            let (mut bx, mut by) = ([tx[i + take - 1]; LANES], [ty[i + take - 1]; LANES]);
            bx[..take].copy_from_slice(&tx[i..i + take]);
            by[..take].copy_from_slice(&ty[i..i + take]);
            let acc = far_sum_over_targets(&bx, &by, sources, d2, cut2);
            for l in 0..take {
                self.finish_target(
                    bx[l],
                    by[l],
                    sources,
                    cut2,
                    (acc.0[l], acc.1[l], acc.2[l]),
                    (&mut u[i + l], &mut v[i + l]),
                );
            }
            i += take;
        }
    }

    /// Adds one target's far sum `acc` (with its near pairs, if it counted
    /// any) to `(u, v)`, scaled by `1 / 2 pi`.
    fn finish_target(
        &self,
        x: f64,
        y: f64,
        sources: Sources<'_>,
        cut2: f64,
        acc: (f64, f64, f64),
        out: (&mut f64, &mut f64),
    ) {
        let (mut su, mut sv) = (acc.0, acc.1);
        if acc.2 > 0.0 {
            let (du, dv) = self.near_sum(x, y, sources, cut2);
            su += du;
            sv += dv;
        }
        *out.0 += su / (2.0 * PI);
        *out.1 += sv / (2.0 * PI);
    }
}

/// Wakes from which the symmetric self-induction runs in blocks.
const SELF_PARALLEL_MIN: usize = 2048;

/// Wakes from which (below [`SELF_PARALLEL_MIN`]) it runs in two blocks,
/// one on each thread of the step's team ([`super::team`]).
const SELF_TEAM_MIN: usize = 256;

/// Row blocks of the symmetric self-induction (fixed, so that the bits do
/// not depend on the thread count).
const SELF_BLOCKS: usize = 8;

/// The point `i` of `s` (as a set of one) and the points after it.
fn split_after(s: Sources<'_>, i: usize) -> (Sources<'_>, Sources<'_>) {
    let part = |a: std::ops::Range<usize>| Sources {
        x: &s.x[a.clone()],
        y: &s.y[a.clone()],
        gamma: &s.gamma[a],
    };
    (part(i..i + 1), part(i + 1..s.x.len()))
}

/// One symmetric pair: the weight `1 / (r^2 + d2)` (zero within the
/// cut-off), the source's share into the target's lane accumulators and
/// the target's share into the source's velocity. Every path performs
/// exactly these operations in this order.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn self_pair(
    (xi, yi, gi): (f64, f64, f64),
    (xj, yj, gj): (f64, f64, f64),
    d2: f64,
    cut2: f64,
    acc: (&mut f64, &mut f64, &mut f64),
    out: (&mut f64, &mut f64),
) {
    let dx = xi - xj;
    let dy = yi - yj;
    let r2 = dx.mul_add(dx, dy * dy);
    let far = r2 > cut2;
    let w = if far { 1.0 / (r2 + d2) } else { 0.0 };
    *acc.2 += if !far & (r2 > 0.0) { 1.0 } else { 0.0 };
    let wi = gj * w;
    *acc.0 = dy.mul_add(wi, *acc.0);
    *acc.1 = (-dx).mul_add(wi, *acc.1);
    let wj = gi * w;
    *out.0 = (-dy).mul_add(wj, *out.0);
    *out.1 = dx.mul_add(wj, *out.1);
}

/// One point `me = (x, y, g)` against the points `s` (not containing it),
/// both ways, in eight scalar lanes (point `j` in lane `j % 8`): returns
/// `me`'s sum (unscaled, the lanes added in the fixed order) and the
/// number of pairs left to the near pass, and adds each point's share of
/// the pair to `(u[j], v[j])`. The AVX-512 path (`simd::sym_row_avx512`)
/// does the same operations on the velocities (and returns 1 for any
/// number of near pairs: only whether there are some matters).
#[inline(always)]
fn sym_row_portable(
    me: (f64, f64, f64),
    s: Sources<'_>,
    d2: f64,
    cut2: f64,
    u: &mut [f64],
    v: &mut [f64],
) -> (f64, f64, f64) {
    let (x, y, g) = (s.x, s.y, s.gamma);
    let mut acc = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
    for j in 0..x.len() {
        let lane = j % LANES;
        self_pair(
            me,
            (x[j], y[j], g[j]),
            d2,
            cut2,
            (&mut acc.0[lane], &mut acc.1[lane], &mut acc.2[lane]),
            (&mut u[j], &mut v[j]),
        );
    }
    (lane_total(&acc.0), lane_total(&acc.1), lane_total(&acc.2))
}

/// Pairs from which (below the rayon thresholds) a per-target sum is split
/// between the two threads of the step's team ([`super::team`]).
pub(crate) const TEAM_MIN_PAIRS: usize = 8_000;

/// Runs `f` on the two halves of the targets, one on each thread of the
/// team; each target's sum is unchanged.
pub(crate) fn halves(
    tx: &[f64],
    ty: &[f64],
    u: &mut [f64],
    v: &mut [f64],
    f: impl Fn(&[f64], &[f64], &mut [f64], &mut [f64]) + Sync,
) {
    let mid = tx.len() / 2;
    let (u0, u1) = u.split_at_mut(mid);
    let (v0, v1) = v.split_at_mut(mid);
    super::team::join(
        || f(&tx[..mid], &ty[..mid], u0, v0),
        || f(&tx[mid..], &ty[mid..], u1, v1),
    );
}

/// Targets per parallel task of [`VortexKernel::add_velocities_over_targets`].
const TARGET_BLOCK: usize = 1024;

/// Eight targets against all sources, one lane per target: the far sums
/// and near-pair counts, the sources taken in order.
fn far_sum_over_targets(
    tx: &[f64],
    ty: &[f64],
    s: Sources<'_>,
    d2: f64,
    cut2: f64,
) -> (Lanes, Lanes, Lanes) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") {
            // SAFETY: the CPU supports AVX-512F, checked just above.
            return unsafe { simd::far_sum_over_targets_avx512(tx, ty, s, d2, cut2) };
        }
        if std::arch::is_x86_feature_detected!("fma") {
            // SAFETY: the CPU supports FMA, checked just above.
            return unsafe { simd::far_sum_over_targets_fma(tx, ty, s, d2, cut2) };
        }
    }
    far_sum_over_targets_portable(tx, ty, s, d2, cut2)
}

/// Portable version: the same operations, lane by lane.
#[inline(always)]
fn far_sum_over_targets_portable(
    tx: &[f64],
    ty: &[f64],
    s: Sources<'_>,
    d2: f64,
    cut2: f64,
) -> (Lanes, Lanes, Lanes) {
    let mut acc = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
    for j in 0..s.x.len() {
        for l in 0..LANES {
            pair(
                tx[l],
                ty[l],
                s.x[j],
                s.y[j],
                s.gamma[j],
                d2,
                cut2,
                (&mut acc.0[l], &mut acc.1[l], &mut acc.2[l]),
            );
        }
    }
    acc
}

/// Lanes of the vectorised loops (one AVX-512 register of f64).
pub(crate) const LANES: usize = 8;

/// The vectorised pass: `sum g (dy, -dx) / (r^2 + d2)` over pairs with
/// `r^2 > cut2`, and the count of pairs with `0 < r^2 <= cut2`.
fn far_sum(x: f64, y: f64, s: Sources<'_>, d2: f64, cut2: f64) -> (f64, f64, f64) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") {
            // SAFETY: the CPU supports AVX-512F, checked just above.
            return unsafe { simd::far_sum_avx512(x, y, s, d2, cut2) };
        }
        if std::arch::is_x86_feature_detected!("avx") && std::arch::is_x86_feature_detected!("fma")
        {
            // SAFETY: the CPU supports AVX and FMA, checked just above.
            return unsafe { simd::far_sum_avx(x, y, s, d2, cut2) };
        }
    }
    far_sum_portable(x, y, s, d2, cut2)
}

/// Lane accumulators of the vectorised pass.
pub(crate) type Lanes = [f64; LANES];

/// The sum of eight lanes, in the fixed order every path uses.
pub(crate) fn lane_total(a: &Lanes) -> f64 {
    ((a[0] + a[4]) + (a[1] + a[5])) + ((a[2] + a[6]) + (a[3] + a[7]))
}

/// Adds `f(tx[i], ty[i])` to `(u[i], v[i])` for every target, in parallel
/// (chunks of at least `min_len` targets) when `parallel` and there is more
/// than one thread. Each target is independent, so the bits do not depend
/// on the thread count.
pub(crate) fn add_per_target(
    tx: &[f64],
    ty: &[f64],
    u: &mut [f64],
    v: &mut [f64],
    parallel: bool,
    min_len: usize,
    f: impl Fn(f64, f64) -> (f64, f64) + Sync,
) {
    assert!(tx.len() == ty.len() && tx.len() == u.len() && u.len() == v.len());
    let one = |(i, (ui, vi)): (usize, (&mut f64, &mut f64))| {
        let (du, dv) = f(tx[i], ty[i]);
        *ui += du;
        *vi += dv;
    };
    if parallel && rayon::current_num_threads() > 1 {
        u.par_iter_mut()
            .zip(v.par_iter_mut())
            .enumerate()
            .with_min_len(min_len)
            .for_each(one);
    } else {
        u.iter_mut().zip(v.iter_mut()).enumerate().for_each(one);
    }
}

/// One pair of the vectorised pass, added into lane accumulators. Every
/// path (portable, AVX, AVX-512) performs exactly these IEEE operations in
/// this order, so all give the same bits.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn pair(
    x: f64,
    y: f64,
    sx: f64,
    sy: f64,
    g: f64,
    d2: f64,
    cut2: f64,
    acc: (&mut f64, &mut f64, &mut f64),
) {
    let dx = x - sx;
    let dy = y - sy;
    let r2 = dx.mul_add(dx, dy * dy);
    let far = r2 > cut2;
    let w = if far { g / (r2 + d2) } else { 0.0 };
    *acc.2 += if !far & (r2 > 0.0) { 1.0 } else { 0.0 };
    *acc.0 = dy.mul_add(w, *acc.0);
    *acc.1 = (-dx).mul_add(w, *acc.1);
}

/// Adds the sources from `from` on (the remainder after full vectors) to
/// the lanes and sums the lanes in a fixed order.
#[inline(always)]
fn finish(
    x: f64,
    y: f64,
    s: Sources<'_>,
    from: usize,
    d2: f64,
    cut2: f64,
    mut acc: (Lanes, Lanes, Lanes),
) -> (f64, f64, f64) {
    let n = s.x.len();
    for k in from..n {
        let lane = (k - from) % LANES;
        pair(
            x,
            y,
            s.x[k],
            s.y[k],
            s.gamma[k],
            d2,
            cut2,
            (&mut acc.0[lane], &mut acc.1[lane], &mut acc.2[lane]),
        );
    }
    (lane_total(&acc.0), lane_total(&acc.1), lane_total(&acc.2))
}

/// Length of the sources, checked consistent.
fn source_len(s: &Sources<'_>) -> usize {
    assert!(
        s.x.len() == s.y.len() && s.x.len() == s.gamma.len(),
        "sources of unequal lengths"
    );
    s.x.len()
}

/// Portable version of the vectorised pass (eight scalar lanes).
#[inline(always)]
fn far_sum_portable(x: f64, y: f64, s: Sources<'_>, d2: f64, cut2: f64) -> (f64, f64, f64) {
    let n = source_len(&s);
    let body = n - n % LANES;
    let mut acc = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
    for base in (0..body).step_by(LANES) {
        for k in 0..LANES {
            let i = base + k;
            pair(
                x,
                y,
                s.x[i],
                s.y[i],
                s.gamma[i],
                d2,
                cut2,
                (&mut acc.0[k], &mut acc.1[k], &mut acc.2[k]),
            );
        }
    }
    finish(x, y, s, body, d2, cut2, acc)
}

#[cfg(target_arch = "x86_64")]
mod simd {
    //! Explicit AVX and AVX-512 versions of the vectorised pass, and the
    //! portable lanes compiled with FMA (for processors without AVX-512).
    use super::{
        LANES, Lanes, Sources, VortexKernel, far_sum_over_targets_portable, finish, lane_total,
        source_len, sym_row_portable,
    };
    use std::arch::x86_64::*;

    /// `add_pairs_of_rows` and `add_pairs_between` compiled with the
    /// target feature `$feature`, each row computed by `$row`.
    macro_rules! pair_copies {
        ($feature:literal, $rows:ident, $between:ident, $row:expr) => {
            #[doc = concat!("`add_pairs_of_rows` compiled with ", $feature, ".")]
            #[target_feature(enable = $feature)]
            pub(super) unsafe fn $rows(
                k: &VortexKernel,
                s: Sources<'_>,
                rows: usize,
                u: &mut [f64],
                v: &mut [f64],
            ) {
                k.pairs_of_rows_with(s, rows, u, v, $row);
            }

            #[doc = concat!("`add_pairs_between` compiled with ", $feature, ".")]
            #[target_feature(enable = $feature)]
            pub(super) unsafe fn $between(
                k: &VortexKernel,
                a: Sources<'_>,
                b: Sources<'_>,
                ua: (&mut [f64], &mut [f64]),
                ub: (&mut [f64], &mut [f64]),
            ) {
                k.pairs_between_with(a, b, ua, ub, $row);
            }
        };
    }

    // The portable row, with FMA instructions (processors without AVX-512).
    pair_copies!(
        "fma",
        pairs_of_rows_fma,
        pairs_between_fma,
        |me, s, d2, cut2, u, v| { sym_row_portable(me, s, d2, cut2, u, v) }
    );

    // The AVX-512F row.
    pair_copies!(
        "avx512f",
        pairs_of_rows_avx512,
        pairs_between_avx512,
        |me, s, d2, cut2, u, v| {
            // SAFETY: these copies run only where AVX-512F was detected.
            unsafe { sym_row_avx512(me, s, d2, cut2, u, v) }
        }
    );

    /// The portable lanes of `far_sum_over_targets`, with FMA instructions.
    #[target_feature(enable = "fma")]
    pub(super) unsafe fn far_sum_over_targets_fma(
        tx: &[f64],
        ty: &[f64],
        s: Sources<'_>,
        d2: f64,
        cut2: f64,
    ) -> (Lanes, Lanes, Lanes) {
        far_sum_over_targets_portable(tx, ty, s, d2, cut2)
    }

    /// One vector of pairs: the operations of `super::pair`, lane-wise.
    #[target_feature(enable = "avx512f")]
    #[inline]
    fn pair512(
        t: (__m512d, __m512d),
        s: (__m512d, __m512d, __m512d),
        (vd2, vcut): (__m512d, __m512d),
        (au, av, an): (&mut __m512d, &mut __m512d, &mut __m512d),
    ) {
        {
            let zero = _mm512_setzero_pd();
            let dx = _mm512_sub_pd(t.0, s.0);
            let dy = _mm512_sub_pd(t.1, s.1);
            let r2 = _mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dy, dy));
            let far = _mm512_cmp_pd_mask::<_CMP_GT_OQ>(r2, vcut);
            let positive = _mm512_cmp_pd_mask::<_CMP_GT_OQ>(r2, zero);
            let w = _mm512_maskz_div_pd(far, s.2, _mm512_add_pd(r2, vd2));
            *an = _mm512_mask_add_pd(*an, !far & positive, *an, _mm512_set1_pd(1.0));
            *au = _mm512_fmadd_pd(dy, w, *au);
            *av = _mm512_fnmadd_pd(dx, w, *av);
        }
    }

    /// AVX-512F: one register holds the eight lanes.
    #[target_feature(enable = "avx512f")]
    pub(super) unsafe fn far_sum_avx512(
        x: f64,
        y: f64,
        s: Sources<'_>,
        d2: f64,
        cut2: f64,
    ) -> (f64, f64, f64) {
        let n = source_len(&s);
        let body = n - n % LANES;
        let (vx, vy) = (_mm512_set1_pd(x), _mm512_set1_pd(y));
        let (vd2, vcut) = (_mm512_set1_pd(d2), _mm512_set1_pd(cut2));
        let zero = _mm512_setzero_pd();
        let (mut au, mut av, mut an) = (zero, zero, zero);
        let mut i = 0;
        while i < body {
            // SAFETY: i + 8 <= body <= n for all three source arrays.
            let (sx, sy, sg) = unsafe {
                (
                    _mm512_loadu_pd(s.x.as_ptr().add(i)),
                    _mm512_loadu_pd(s.y.as_ptr().add(i)),
                    _mm512_loadu_pd(s.gamma.as_ptr().add(i)),
                )
            };
            pair512(
                (vx, vy),
                (sx, sy, sg),
                (vd2, vcut),
                (&mut au, &mut av, &mut an),
            );
            i += LANES;
        }
        let mut acc: (Lanes, Lanes, Lanes) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
        // SAFETY: each destination holds eight f64.
        unsafe {
            _mm512_storeu_pd(acc.0.as_mut_ptr(), au);
            _mm512_storeu_pd(acc.1.as_mut_ptr(), av);
            _mm512_storeu_pd(acc.2.as_mut_ptr(), an);
        }
        finish(x, y, s, body, d2, cut2, acc)
    }

    /// AVX-512F version of `far_sum_over_targets`: one register of eight targets.
    #[target_feature(enable = "avx512f")]
    pub(super) unsafe fn far_sum_over_targets_avx512(
        tx: &[f64],
        ty: &[f64],
        s: Sources<'_>,
        d2: f64,
        cut2: f64,
    ) -> (Lanes, Lanes, Lanes) {
        assert!(tx.len() >= LANES && ty.len() >= LANES);
        let n = source_len(&s);
        // SAFETY: both target slices hold at least eight f64.
        let (vx, vy) = unsafe { (_mm512_loadu_pd(tx.as_ptr()), _mm512_loadu_pd(ty.as_ptr())) };
        let (vd2, vcut) = (_mm512_set1_pd(d2), _mm512_set1_pd(cut2));
        let zero = _mm512_setzero_pd();
        let (mut au, mut av, mut an) = (zero, zero, zero);
        for j in 0..n {
            let (sx, sy, sg) = (
                _mm512_set1_pd(s.x[j]),
                _mm512_set1_pd(s.y[j]),
                _mm512_set1_pd(s.gamma[j]),
            );
            pair512(
                (vx, vy),
                (sx, sy, sg),
                (vd2, vcut),
                (&mut au, &mut av, &mut an),
            );
        }
        let mut acc: (Lanes, Lanes, Lanes) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
        // SAFETY: each destination holds eight f64.
        unsafe {
            _mm512_storeu_pd(acc.0.as_mut_ptr(), au);
            _mm512_storeu_pd(acc.1.as_mut_ptr(), av);
            _mm512_storeu_pd(acc.2.as_mut_ptr(), an);
        }
        acc
    }

    /// AVX-512F version of `sym_row` (the third value is 1 if some pair
    /// was left to the near pass, else 0).
    #[target_feature(enable = "avx512f")]
    #[allow(clippy::too_many_arguments)]
    pub(super) unsafe fn sym_row_avx512(
        me: (f64, f64, f64),
        s: Sources<'_>,
        d2: f64,
        cut2: f64,
        u: &mut [f64],
        v: &mut [f64],
    ) -> (f64, f64, f64) {
        // `r^2 + 0` is `r^2`: without the core's `d2` the addition is left out.
        if d2 == 0.0 {
            sym_row_lanes::<false>(me, s, d2, cut2, u, v)
        } else {
            sym_row_lanes::<true>(me, s, d2, cut2, u, v)
        }
    }

    /// The lanes of `sym_row_avx512`, with (`ADD_D2`) or without the
    /// addition of `d2`.
    #[target_feature(enable = "avx512f")]
    #[inline]
    fn sym_row_lanes<const ADD_D2: bool>(
        me: (f64, f64, f64),
        s: Sources<'_>,
        d2: f64,
        cut2: f64,
        u: &mut [f64],
        v: &mut [f64],
    ) -> (f64, f64, f64) {
        let (x, y, g) = (s.x, s.y, s.gamma);
        let n = x.len();
        assert!(y.len() == n && g.len() == n && u.len() == n && v.len() == n);
        let (vx, vy, vg) = (
            _mm512_set1_pd(me.0),
            _mm512_set1_pd(me.1),
            _mm512_set1_pd(me.2),
        );
        let (vd2, vcut) = (_mm512_set1_pd(d2), _mm512_set1_pd(cut2));
        let zero = _mm512_setzero_pd();
        let one = _mm512_set1_pd(1.0);
        let (mut au, mut av) = (zero, zero);
        let mut near: __mmask8 = 0;
        let mut j = 0;
        // The full vectors, then the tail as one masked vector: the lanes
        // past the end load zeros and are left out of every sum and store,
        // so each pair gets the operations of `super::self_pair` in its lane.
        while j < n {
            let live: __mmask8 = if j + LANES <= n {
                0xff
            } else {
                (1u8 << (n - j)) - 1
            };
            // SAFETY: the masked loads and stores touch only j..n.
            unsafe {
                let (xj, yj, gj) = (
                    _mm512_maskz_loadu_pd(live, x.as_ptr().add(j)),
                    _mm512_maskz_loadu_pd(live, y.as_ptr().add(j)),
                    _mm512_maskz_loadu_pd(live, g.as_ptr().add(j)),
                );
                let dx = _mm512_sub_pd(vx, xj);
                let dy = _mm512_sub_pd(vy, yj);
                let r2 = _mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dy, dy));
                let far = _mm512_cmp_pd_mask::<_CMP_GT_OQ>(r2, vcut);
                // Live pairs within the cut-off and not coincident.
                near |= _mm512_mask_cmp_pd_mask::<_CMP_GT_OQ>(live & !far, r2, zero);
                let q = if ADD_D2 { _mm512_add_pd(r2, vd2) } else { r2 };
                let w = _mm512_maskz_div_pd(far, one, q);
                let wi = _mm512_mul_pd(gj, w);
                au = _mm512_mask3_fmadd_pd(dy, wi, au, live);
                av = _mm512_mask3_fnmadd_pd(dx, wi, av, live);
                let wj = _mm512_mul_pd(vg, w);
                let (pu, pv) = (u.as_mut_ptr().add(j), v.as_mut_ptr().add(j));
                _mm512_mask_storeu_pd(
                    pu,
                    live,
                    _mm512_fnmadd_pd(dy, wj, _mm512_maskz_loadu_pd(live, pu)),
                );
                _mm512_mask_storeu_pd(
                    pv,
                    live,
                    _mm512_fmadd_pd(dx, wj, _mm512_maskz_loadu_pd(live, pv)),
                );
            }
            j += LANES;
        }
        let mut acc: (Lanes, Lanes) = ([0.0; LANES], [0.0; LANES]);
        // SAFETY: each destination holds eight f64.
        unsafe {
            _mm512_storeu_pd(acc.0.as_mut_ptr(), au);
            _mm512_storeu_pd(acc.1.as_mut_ptr(), av);
        }
        let any = if near != 0 { 1.0 } else { 0.0 };
        (lane_total(&acc.0), lane_total(&acc.1), any)
    }

    /// AVX with FMA: two registers of four lanes each.
    #[target_feature(enable = "avx,fma")]
    pub(super) unsafe fn far_sum_avx(
        x: f64,
        y: f64,
        s: Sources<'_>,
        d2: f64,
        cut2: f64,
    ) -> (f64, f64, f64) {
        let n = source_len(&s);
        let body = n - n % LANES;
        let (vx, vy) = (_mm256_set1_pd(x), _mm256_set1_pd(y));
        let (vd2, vcut) = (_mm256_set1_pd(d2), _mm256_set1_pd(cut2));
        let zero = _mm256_setzero_pd();
        let one = _mm256_set1_pd(1.0);
        let mut au = [zero; 2];
        let mut av = [zero; 2];
        let mut an = [zero; 2];
        let mut i = 0;
        while i < body {
            for h in 0..2 {
                let j = i + 4 * h;
                // SAFETY: j + 4 <= body <= n for all three source arrays.
                let (sx, sy, sg) = unsafe {
                    (
                        _mm256_loadu_pd(s.x.as_ptr().add(j)),
                        _mm256_loadu_pd(s.y.as_ptr().add(j)),
                        _mm256_loadu_pd(s.gamma.as_ptr().add(j)),
                    )
                };
                let dx = _mm256_sub_pd(vx, sx);
                let dy = _mm256_sub_pd(vy, sy);
                let r2 = _mm256_fmadd_pd(dx, dx, _mm256_mul_pd(dy, dy));
                let q = _mm256_div_pd(sg, _mm256_add_pd(r2, vd2));
                let far = _mm256_cmp_pd::<_CMP_GT_OQ>(r2, vcut);
                let positive = _mm256_cmp_pd::<_CMP_GT_OQ>(r2, zero);
                let w = _mm256_and_pd(far, q);
                an[h] = _mm256_add_pd(an[h], _mm256_and_pd(_mm256_andnot_pd(far, positive), one));
                au[h] = _mm256_fmadd_pd(dy, w, au[h]);
                av[h] = _mm256_fnmadd_pd(dx, w, av[h]);
            }
            i += LANES;
        }
        let mut acc: (Lanes, Lanes, Lanes) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
        for h in 0..2 {
            // SAFETY: each destination half holds four f64.
            unsafe {
                _mm256_storeu_pd(acc.0.as_mut_ptr().add(4 * h), au[h]);
                _mm256_storeu_pd(acc.1.as_mut_ptr().add(4 * h), av[h]);
                _mm256_storeu_pd(acc.2.as_mut_ptr().add(4 * h), an[h]);
            }
        }
        finish(x, y, s, body, d2, cut2, acc)
    }
}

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
                assert!((u - us).abs() <= 1e-14 * scale, "{model:?} u {u} {us}");
                assert!((v - vs).abs() <= 1e-14 * scale, "{model:?} v {v} {vs}");
            }
        }
    }

    #[test]
    fn dispatched_simd_path_is_bit_identical_to_the_portable_lanes() {
        for n in [0, 1, 7, 8, 9, 63, 1000] {
            let (x, y, g) = cloud(n, 11);
            let s = Sources {
                x: &x,
                y: &y,
                gamma: &g,
            };
            for (d2, cut2) in [(0.0, 0.0), (0.0025, 0.0), (0.0, 0.09)] {
                for (tx, ty) in [
                    (0.3, 0.1),
                    (5.0, 0.2),
                    (x.first().copied().unwrap_or(0.0), 0.0),
                ] {
                    let a = far_sum(tx, ty, s, d2, cut2);
                    let b = far_sum_reference(tx, ty, s, d2, cut2);
                    assert_eq!(a.0.to_bits(), b.0.to_bits());
                    assert_eq!(a.1.to_bits(), b.1.to_bits());
                    assert_eq!(a.2.to_bits(), b.2.to_bits());
                }
            }
        }
    }

    /// Largest error of `(u, v)` against the plain scalar loop over all
    /// sources, relative to the largest speed, and relative to each
    /// target's sum of the moduli of its terms (the sum's condition).
    fn against_scalar(
        k: &VortexKernel,
        x: &[f64],
        y: &[f64],
        g: &[f64],
        u: &[f64],
        v: &[f64],
    ) -> (f64, f64) {
        let s = Sources { x, y, gamma: g };
        let (mut worst, mut worst_terms, mut scale) = (0.0f64, 0.0f64, 0.0f64);
        for i in 0..x.len() {
            let (us, vs) = velocity_at_scalar(k, x[i], y[i], s);
            let terms: f64 = (0..x.len())
                .map(|j| {
                    let (a, b) = k.unit_velocity(x[i], y[i], x[j], y[j]);
                    (g[j] * a).abs() + (g[j] * b).abs()
                })
                .sum();
            let e = (u[i] - us).abs().max((v[i] - vs).abs());
            worst = worst.max(e);
            worst_terms = worst_terms.max(e / terms);
            scale = scale.max(us.abs()).max(vs.abs());
        }
        (worst / scale, worst_terms)
    }

    #[test]
    fn symmetric_self_induction_matches_the_scalar_loop() {
        // Spread out (mostly far pairs) and packed (many pairs inside the
        // Lamb-Oseen cut-off) clouds, sizes around the lane width.
        for (n, spread) in [(1037usize, 1.0), (9, 1.0), (300, 0.02), (2500, 0.3)] {
            let (mut x, mut y, g) = cloud(n, 5);
            for k in 0..n {
                x[k] *= spread;
                y[k] *= spread;
            }
            for model in [
                CoreModel::Singular,
                CoreModel::Algebraic,
                CoreModel::LambOseen,
            ] {
                let k = VortexKernel {
                    model,
                    radius: 0.05,
                };
                let (mut u, mut v) = (vec![0.0; n], vec![0.0; n]);
                k.add_self_velocities(&x, &y, &g, &mut u, &mut v);
                let (rel, cond) = against_scalar(&k, &x, &y, &g, &u, &v);
                eprintln!(
                    "symmetric kernel, {n} vortices x{spread}, {model:?}: {rel:.1e} of the largest speed, {cond:.1e} of the terms' moduli"
                );
                assert!(
                    rel <= 1e-14 && cond <= 1e-14,
                    "{model:?} {n}: {rel:e} {cond:e}"
                );
            }
        }
    }

    #[test]
    fn symmetric_self_induction_has_the_same_bits_on_every_path_and_thread_count() {
        let (x, y, g) = cloud(3001, 9);
        let k = VortexKernel {
            model: CoreModel::LambOseen,
            radius: 0.05,
        };
        let run = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| {
                let (mut u, mut v) = (vec![0.0; x.len()], vec![0.0; x.len()]);
                k.add_self_velocities(&x, &y, &g, &mut u, &mut v);
                (u, v)
            })
        };
        let (a, b) = (run(1), run(2));
        assert!(same_bits(&a.0, &b.0) && same_bits(&a.1, &b.1));
        // The dispatched rows against the portable lanes.
        let s = Sources {
            x: &x,
            y: &y,
            gamma: &g,
        };
        for rows in [1usize, 7, 8, 100, 3000] {
            let (mut u1, mut v1) = (vec![0.0; x.len()], vec![0.0; x.len()]);
            let (mut u2, mut v2) = (vec![0.0; x.len()], vec![0.0; x.len()]);
            k.add_pairs_of_rows(s, rows, &mut u1, &mut v1);
            k.pairs_of_rows_with(s, rows, &mut u2, &mut v2, sym_row_portable);
            assert!(same_bits(&u1, &u2) && same_bits(&v1, &v2), "{rows} rows");
        }
        // Two disjoint sets of lengths that are not multiples of the lanes.
        let part = |r: std::ops::Range<usize>| Sources {
            x: &x[r.clone()],
            y: &y[r.clone()],
            gamma: &g[r],
        };
        let (a, b) = (part(0..13), part(13..x.len()));
        let (mut u1, mut v1) = (vec![0.0; x.len()], vec![0.0; x.len()]);
        let (mut u2, mut v2) = (vec![0.0; x.len()], vec![0.0; x.len()]);
        let (u1a, u1b) = u1.split_at_mut(13);
        let (v1a, v1b) = v1.split_at_mut(13);
        k.add_pairs_between(a, b, (u1a, v1a), (u1b, v1b));
        let (u2a, u2b) = u2.split_at_mut(13);
        let (v2a, v2b) = v2.split_at_mut(13);
        k.pairs_between_with(a, b, (u2a, v2a), (u2b, v2b), sym_row_portable);
        assert!(same_bits(&u1, &u2) && same_bits(&v1, &v2));
    }

    #[test]
    fn over_targets_kernel_matches_the_scalar_loop_and_its_portable_lanes() {
        let (x, y, g) = cloud(203, 13);
        let (tx, ty, _) = cloud(1030, 17);
        let s = Sources {
            x: &x[..20],
            y: &y[..20],
            gamma: &g[..20],
        };
        let k = VortexKernel {
            model: CoreModel::LambOseen,
            radius: 0.05,
        };
        let (mut u, mut v) = (vec![0.0; tx.len()], vec![0.0; tx.len()]);
        k.add_velocities_over_targets(&tx, &ty, s, &mut u, &mut v);
        for i in 0..tx.len() {
            let (us, vs) = velocity_at_scalar(&k, tx[i], ty[i], s);
            let scale = us.abs().max(vs.abs());
            assert!((u[i] - us).abs() <= 1e-14 * scale && (v[i] - vs).abs() <= 1e-14 * scale);
        }
        let (d2, cut2) = k.far_parameters();
        for i in (0..1000).step_by(8) {
            let a = far_sum_over_targets(&tx[i..i + 8], &ty[i..i + 8], s, d2, cut2);
            let b = far_sum_over_targets_portable(&tx[i..i + 8], &ty[i..i + 8], s, d2, cut2);
            for l in 0..8 {
                assert_eq!(a.0[l].to_bits(), b.0[l].to_bits());
                assert_eq!(a.1[l].to_bits(), b.1[l].to_bits());
                assert_eq!(a.2[l].to_bits(), b.2[l].to_bits());
            }
        }
    }

    /// The paths the dispatch picks on processors without AVX-512 (AVX
    /// with FMA, and the portable lanes compiled with FMA), run directly
    /// where this processor has the features: the portable bits.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn fma_paths_without_avx512_give_the_portable_bits() {
        if !std::arch::is_x86_feature_detected!("avx")
            || !std::arch::is_x86_feature_detected!("fma")
        {
            eprintln!("no AVX with FMA here: nothing to compare");
            return;
        }
        let (x, y, g) = cloud(1003, 5);
        let k = VortexKernel {
            model: CoreModel::LambOseen,
            radius: 0.05,
        };
        let (d2, cut2) = k.far_parameters();
        let s = Sources {
            x: &x,
            y: &y,
            gamma: &g,
        };
        for (dd, cc) in [(0.0, 0.0), (0.0025, 0.0), (d2, cut2)] {
            for i in (0..x.len()).step_by(97) {
                // SAFETY: AVX and FMA detected above.
                let a = unsafe { simd::far_sum_avx(x[i], y[i], s, dd, cc) };
                let b = far_sum_reference(x[i], y[i], s, dd, cc);
                assert_eq!(
                    (a.0.to_bits(), a.1.to_bits()),
                    (b.0.to_bits(), b.1.to_bits())
                );
                assert_eq!(a.2.to_bits(), b.2.to_bits());
            }
            for i in (0..992).step_by(8) {
                let (tx, ty) = (&x[i..i + 8], &y[i..i + 8]);
                // SAFETY: FMA detected above.
                let a = unsafe { simd::far_sum_over_targets_fma(tx, ty, s, dd, cc) };
                let b = far_sum_over_targets_portable(tx, ty, s, dd, cc);
                assert!(same_bits(&a.0, &b.0) && same_bits(&a.1, &b.1) && same_bits(&a.2, &b.2));
            }
        }
        let n = x.len();
        let (mut u1, mut v1) = (vec![0.0; n], vec![0.0; n]);
        let (mut u2, mut v2) = (vec![0.0; n], vec![0.0; n]);
        // SAFETY: FMA detected above.
        unsafe { simd::pairs_of_rows_fma(&k, s, 500, &mut u1, &mut v1) };
        k.pairs_of_rows_with(s, 500, &mut u2, &mut v2, sym_row_portable);
        assert!(same_bits(&u1, &u2) && same_bits(&v1, &v2));
        // And the AVX-512 rows, where there are some, against both.
        if std::arch::is_x86_feature_detected!("avx512f") {
            let (mut u3, mut v3) = (vec![0.0; n], vec![0.0; n]);
            k.add_pairs_of_rows(s, 500, &mut u3, &mut v3);
            assert!(same_bits(&u1, &u3) && same_bits(&v1, &v3));
        }
        let (a, b) = split_after(s, 0);
        let (mut ua, mut va, mut ub, mut vb) = (
            vec![0.0; 1],
            vec![0.0; 1],
            vec![0.0; n - 1],
            vec![0.0; n - 1],
        );
        // SAFETY: FMA detected above.
        unsafe { simd::pairs_between_fma(&k, a, b, (&mut ua, &mut va), (&mut ub, &mut vb)) };
        let (mut ua2, mut va2, mut ub2, mut vb2) = (
            vec![0.0; 1],
            vec![0.0; 1],
            vec![0.0; n - 1],
            vec![0.0; n - 1],
        );
        k.pairs_between_with(
            a,
            b,
            (&mut ua2, &mut va2),
            (&mut ub2, &mut vb2),
            sym_row_portable,
        );
        assert!(same_bits(&ua, &ua2) && same_bits(&va, &va2));
        assert!(same_bits(&ub, &ub2) && same_bits(&vb, &vb2));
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
