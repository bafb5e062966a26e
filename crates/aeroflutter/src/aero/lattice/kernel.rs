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
//! pass skips pairs closer than the cut-off and a near pass adds them:
//! scalar, with the library's `expm1`, for narrow cores; in lanes, with a
//! polynomial, from [`near::WIDE_CORE`] (the shedding runs' cores).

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

    /// `1 / delta^2` of a Lamb-Oseen core of at least
    /// [`near::WIDE_CORE`] element lengths, whose near pass runs in lanes
    /// (`None` for any other core: the scalar pass).
    fn wide_gaussian(&self) -> Option<f64> {
        (self.model == CoreModel::LambOseen && self.radius >= near::WIDE_CORE)
            .then(|| 1.0 / (self.radius * self.radius))
    }

    /// The pairs with `0 < r^2 <= cut2` (Lamb-Oseen core only), unscaled.
    fn near_sum(&self, x: f64, y: f64, s: Sources<'_>, cut2: f64) -> (f64, f64) {
        if let Some(inv_d2) = self.wide_gaussian() {
            return near::near_sum(x, y, s, inv_d2, cut2);
        }
        let (mut u, mut v) = (0.0, 0.0);
        for k in 0..s.x.len() {
            let (dx, dy) = (x - s.x[k], y - s.y[k]);
            let r2 = dx * dx + dy * dy;
            if is_near(dx, dy, cut2) {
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
        let blocks = if n >= SELF_PARALLEL_MIN {
            SELF_BLOCKS
        } else if n >= SELF_TEAM_MIN {
            2
        } else {
            1
        };
        self.add_self_velocities_in(blocks, x, y, g, u, v);
    }

    /// As [`Self::add_self_velocities`], for the few vortices of a cloud
    /// whose velocities are wanted many times a step (the near wake's
    /// sub-steps): in two blocks from [`SMALL_TEAM_MIN`] vortices on.
    pub fn add_self_velocities_of_few(
        &self,
        x: &[f64],
        y: &[f64],
        g: &[f64],
        u: &mut [f64],
        v: &mut [f64],
    ) {
        let blocks = if x.len() >= SMALL_TEAM_MIN { 2 } else { 1 };
        self.add_self_velocities_in(blocks, x, y, g, u, v);
    }

    /// [`Self::add_self_velocities`] over `blocks` row ranges of equal work.
    fn add_self_velocities_in(
        &self,
        blocks: usize,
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
        if let Some(inv_d2) = self.wide_gaussian() {
            return near::near_row((xi, yi, gi), s, inv_d2, cut2, out, u, v);
        }
        let (x, y, g) = (s.x, s.y, s.gamma);
        for j in 0..x.len() {
            let (dx, dy) = (xi - x[j], yi - y[j]);
            let r2 = dx * dx + dy * dy;
            if is_near(dx, dy, cut2) {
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
            match super::dispatch::level() {
                // SAFETY: the CPU supports AVX-512F (detected).
                super::dispatch::Level::Avx512 => {
                    return unsafe { simd::pairs_of_rows_avx512(self, s, rows, u, v) };
                }
                // SAFETY: the CPU supports AVX and FMA (detected).
                super::dispatch::Level::AvxFma => {
                    return unsafe { simd::pairs_of_rows_fma(self, s, rows, u, v) };
                }
                super::dispatch::Level::Portable => {}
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
            match super::dispatch::level() {
                // SAFETY: the CPU supports AVX-512F (detected).
                super::dispatch::Level::Avx512 => {
                    return unsafe { simd::pairs_between_avx512(self, a, b, ua, ub) };
                }
                // SAFETY: the CPU supports AVX and FMA (detected).
                super::dispatch::Level::AvxFma => {
                    return unsafe { simd::pairs_between_fma(self, a, b, ua, ub) };
                }
                super::dispatch::Level::Portable => {}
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

/// Clouds from which [`VortexKernel::add_self_velocities_of_few`] runs in
/// two blocks (a wide core's pairs cost a Gaussian each).
const SMALL_TEAM_MIN: usize = 32;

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

/// Whether the pair at offset `(dx, dy)` belongs to the near pass: not
/// coincident and within the cut-off, tested on `r^2` rounded exactly as
/// the far pass rounds it (fused), so that a pair at the cut-off is counted
/// by one pass only (with `dx * dx + dy * dy` instead, a pair whose two
/// roundings straddle `cut2` was counted by both, a velocity doubled).
#[inline(always)]
fn is_near(dx: f64, dy: f64, cut2: f64) -> bool {
    let r2 = dx.mul_add(dx, dy * dy);
    r2 > 0.0 && r2 <= cut2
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
        match super::dispatch::level() {
            // SAFETY: the CPU supports AVX-512F (detected).
            super::dispatch::Level::Avx512 => {
                return unsafe { simd::far_sum_over_targets_avx512(tx, ty, s, d2, cut2) };
            }
            // SAFETY: the CPU supports AVX and FMA (detected).
            super::dispatch::Level::AvxFma => {
                return unsafe { simd::far_sum_over_targets_fma(tx, ty, s, d2, cut2) };
            }
            super::dispatch::Level::Portable => {}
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
        match super::dispatch::level() {
            // SAFETY: the CPU supports AVX-512F (detected).
            super::dispatch::Level::Avx512 => {
                return unsafe { simd::far_sum_avx512(x, y, s, d2, cut2) };
            }
            // SAFETY: the CPU supports AVX and FMA (detected).
            super::dispatch::Level::AvxFma => {
                return unsafe { simd::far_sum_avx(x, y, s, d2, cut2) };
            }
            super::dispatch::Level::Portable => {}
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
mod simd;

pub mod near;

mod reference;
pub use reference::velocity_at_scalar;
#[cfg(test)]
pub(crate) use reference::{far_sum_reference, same_bits};

#[cfg(test)]
mod tests;
