//! The near pass of a wide Gaussian core, in lanes.
//!
//! With a Lamb-Oseen core of [`WIDE_CORE`] element lengths or more (the
//! shedding runs' core, 1.3 at their defaults) most pairs of a shed cloud
//! lie within the cut-off of six core radii, and the scalar near pass
//! (one library `expm1` a pair) was the larger part of a step. Here the
//! weight `(1 - exp(-s)) / r^2`, `s = r^2 / delta^2 <= 36`, is computed
//! with multiply-adds only, so that eight pairs go at once:
//! `expm1(-s / 256)` by its Taylor polynomial to `x^11 / 11!` (truncation
//! below 1e-18 relative at `s = 36`), then eight doublings
//! `expm1(2x) = expm1(x) (expm1(x) + 2)`, each of which keeps the relative
//! error of a negative argument from growing. The weight agrees with the
//! library's to about 1e-15 relative (tested). Every processor path runs
//! this same code (fused multiply-adds are correctly rounded), so the bits
//! do not depend on the vector level.
//!
//! Narrower cores keep the scalar pass: their near pairs are rare (the
//! attached default, 0.05, has a cut-off of 0.3 element lengths), and their
//! histories keep their bits.

use super::{LANES, Lanes, Sources, lane_total};

/// Lamb-Oseen cores from this radius (element lengths) take the pass in
/// lanes; narrower ones the scalar pass with the library's `expm1`.
pub const WIDE_CORE: f64 = 0.25;

/// `1 / k!` for `k = 11, 10, ..., 2`, the Horner order of the polynomial.
const INVERSE_FACTORIALS: [f64; 10] = [
    1.0 / 39_916_800.0,
    1.0 / 3_628_800.0,
    1.0 / 362_880.0,
    1.0 / 40_320.0,
    1.0 / 5_040.0,
    1.0 / 720.0,
    1.0 / 120.0,
    1.0 / 24.0,
    1.0 / 6.0,
    1.0 / 2.0,
];

/// Doublings after the polynomial (the argument is scaled by `2^-8`).
const DOUBLINGS: usize = 8;

/// `expm1(-s)` for `0 <= s <= 36` (see the module docs).
#[inline(always)]
pub(crate) fn expm1_neg(s: f64) -> f64 {
    let x = -s * (1.0 / (1u32 << DOUBLINGS) as f64);
    let mut p = INVERSE_FACTORIALS[0];
    for c in &INVERSE_FACTORIALS[1..] {
        p = p.mul_add(x, *c);
    }
    p = p.mul_add(x, 1.0);
    let mut e = p * x;
    for _ in 0..DOUBLINGS {
        e = e.mul_add(e, 2.0 * e);
    }
    e
}

/// The Gaussian weight `(1 - exp(-r^2 / delta^2)) / r^2` of a pair with
/// `0 < r^2 <= cut2` (zero for any other), `inv_d2 = 1 / delta^2`.
#[inline(always)]
pub(crate) fn weight(r2: f64, inv_d2: f64, cut2: f64) -> f64 {
    let e = expm1_neg(r2 * inv_d2);
    if r2 > 0.0 && r2 <= cut2 { -e / r2 } else { 0.0 }
}

/// The lanes `j..j + take` of `a` (`take <= LANES`; zeros past `take`).
#[inline(always)]
fn load(a: &[f64], j: usize, take: usize) -> Lanes {
    let mut out = [0.0; LANES];
    if take == LANES {
        out.copy_from_slice(&a[j..j + LANES]);
    } else {
        out[..take].copy_from_slice(&a[j..j + take]);
    }
    out
}

/// Offsets of `(x, y)` from eight sources `(sx, sy)` and the pairs'
/// weights (zero for a pair that is not near); `None` when no pair of the
/// group is near. Padding lanes (sources at the origin) may get a weight:
/// their callers give them no circulation and keep nothing of them.
#[inline(always)]
fn group(
    (x, y): (f64, f64),
    sx: &Lanes,
    sy: &Lanes,
    inv_d2: f64,
    cut2: f64,
) -> Option<(Lanes, Lanes, Lanes)> {
    let (mut dx, mut dy, mut r2) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
    for l in 0..LANES {
        dx[l] = x - sx[l];
        dy[l] = y - sy[l];
        r2[l] = dx[l].mul_add(dx[l], dy[l] * dy[l]);
    }
    if !r2.iter().any(|&r| r > 0.0 && r <= cut2) {
        return None;
    }
    let mut w = [0.0; LANES];
    for l in 0..LANES {
        w[l] = weight(r2[l], inv_d2, cut2);
    }
    Some((dx, dy, w))
}

/// The near pairs of the point `(x, y)` with the sources `s` (wide core:
/// `inv_d2 = 1 / delta^2`), unscaled: `sum g w (dy, -dx)`, source `j` in
/// lane `j % 8`.
#[inline(always)]
pub(super) fn near_sum_lanes(x: f64, y: f64, s: Sources<'_>, inv_d2: f64, cut2: f64) -> (f64, f64) {
    let n = s.x.len();
    let (mut au, mut av) = ([0.0; LANES], [0.0; LANES]);
    for j in (0..n).step_by(LANES) {
        let take = LANES.min(n - j);
        let (sx, sy) = (load(s.x, j, take), load(s.y, j, take));
        if let Some((dx, dy, w)) = group((x, y), &sx, &sy, inv_d2, cut2) {
            // Padding lanes have zero circulation.
            let g = load(s.gamma, j, take);
            for l in 0..LANES {
                let gw = g[l] * w[l];
                au[l] = dy[l].mul_add(gw, au[l]);
                av[l] = (-dx[l]).mul_add(gw, av[l]);
            }
        }
    }
    (lane_total(&au), lane_total(&av))
}

/// The near pairs of the point `me = (x, y, g)` with the points `s`, both
/// ways, unscaled: `me`'s share into `out`, each point's into `(u, v)`.
#[inline(always)]
pub(super) fn near_row_lanes(
    (xi, yi, gi): (f64, f64, f64),
    s: Sources<'_>,
    inv_d2: f64,
    cut2: f64,
    out: (&mut f64, &mut f64),
    u: &mut [f64],
    v: &mut [f64],
) {
    let n = s.x.len();
    let (mut au, mut av) = ([0.0; LANES], [0.0; LANES]);
    for j in (0..n).step_by(LANES) {
        let take = LANES.min(n - j);
        let (sx, sy) = (load(s.x, j, take), load(s.y, j, take));
        if let Some((dx, dy, w)) = group((xi, yi), &sx, &sy, inv_d2, cut2) {
            let g = load(s.gamma, j, take);
            let (mut du, mut dv) = (load(u, j, take), load(v, j, take));
            for l in 0..LANES {
                let wi = g[l] * w[l];
                au[l] = dy[l].mul_add(wi, au[l]);
                av[l] = (-dx[l]).mul_add(wi, av[l]);
                let wj = gi * w[l];
                du[l] = (-dy[l]).mul_add(wj, du[l]);
                dv[l] = dx[l].mul_add(wj, dv[l]);
            }
            u[j..j + take].copy_from_slice(&du[..take]);
            v[j..j + take].copy_from_slice(&dv[..take]);
        }
    }
    *out.0 += lane_total(&au);
    *out.1 += lane_total(&av);
}

/// [`near_sum_lanes`] on the processor's best vector level.
pub(super) fn near_sum(x: f64, y: f64, s: Sources<'_>, inv_d2: f64, cut2: f64) -> (f64, f64) {
    #[cfg(target_arch = "x86_64")]
    {
        match super::super::dispatch::level() {
            // SAFETY: the CPU supports AVX-512F (detected).
            super::super::dispatch::Level::Avx512 => {
                return unsafe { x86::near_sum_avx512(x, y, s, inv_d2, cut2) };
            }
            // SAFETY: the CPU supports AVX and FMA (detected).
            super::super::dispatch::Level::AvxFma => {
                return unsafe { x86::near_sum_fma(x, y, s, inv_d2, cut2) };
            }
            super::super::dispatch::Level::Portable => {}
        }
    }
    near_sum_lanes(x, y, s, inv_d2, cut2)
}

/// [`near_row_lanes`] on the processor's best vector level.
pub(super) fn near_row(
    me: (f64, f64, f64),
    s: Sources<'_>,
    inv_d2: f64,
    cut2: f64,
    out: (&mut f64, &mut f64),
    u: &mut [f64],
    v: &mut [f64],
) {
    #[cfg(target_arch = "x86_64")]
    {
        match super::super::dispatch::level() {
            // SAFETY: the CPU supports AVX-512F (detected).
            super::super::dispatch::Level::Avx512 => {
                return unsafe { x86::near_row_avx512(me, s, inv_d2, cut2, out, u, v) };
            }
            // SAFETY: the CPU supports AVX and FMA (detected).
            super::super::dispatch::Level::AvxFma => {
                return unsafe { x86::near_row_fma(me, s, inv_d2, cut2, out, u, v) };
            }
            super::super::dispatch::Level::Portable => {}
        }
    }
    near_row_lanes(me, s, inv_d2, cut2, out, u, v);
}

/// The lane passes on x86: compiled with AVX and FMA (the portable lanes),
/// and written out in AVX-512F intrinsics (the same IEEE operations in the
/// same order, lane by lane, so the same bits).
#[cfg(target_arch = "x86_64")]
pub(super) mod x86 {
    use super::{DOUBLINGS, INVERSE_FACTORIALS, LANES, Sources, near_row_lanes, near_sum_lanes};
    use crate::aero::lattice::kernel::lane_total;
    use std::arch::x86_64::*;

    /// `near_sum_lanes` compiled with AVX and FMA.
    #[target_feature(enable = "avx,fma")]
    pub(crate) unsafe fn near_sum_fma(
        x: f64,
        y: f64,
        s: Sources<'_>,
        inv_d2: f64,
        cut2: f64,
    ) -> (f64, f64) {
        near_sum_lanes(x, y, s, inv_d2, cut2)
    }

    /// `near_row_lanes` compiled with AVX and FMA.
    #[target_feature(enable = "avx,fma")]
    pub(crate) unsafe fn near_row_fma(
        me: (f64, f64, f64),
        s: Sources<'_>,
        inv_d2: f64,
        cut2: f64,
        out: (&mut f64, &mut f64),
        u: &mut [f64],
        v: &mut [f64],
    ) {
        near_row_lanes(me, s, inv_d2, cut2, out, u, v);
    }

    /// The mask of the first `take` lanes.
    #[inline(always)]
    fn first(take: usize) -> __mmask8 {
        if take >= LANES {
            0xff
        } else {
            ((1u16 << take) - 1) as __mmask8
        }
    }

    /// `super::group` in one register: the offsets and the weights of
    /// eight sources `(sx, sy)` from `(x, y)`, or `None` when none is near.
    #[target_feature(enable = "avx512f")]
    #[inline]
    fn group512(
        (x, y): (__m512d, __m512d),
        (sx, sy): (__m512d, __m512d),
        (inv_d2, cut2): (__m512d, __m512d),
    ) -> Option<(__m512d, __m512d, __m512d)> {
        let zero = _mm512_setzero_pd();
        let dx = _mm512_sub_pd(x, sx);
        let dy = _mm512_sub_pd(y, sy);
        let r2 = _mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dy, dy));
        let near =
            _mm512_cmp_pd_mask::<_CMP_GT_OQ>(r2, zero) & _mm512_cmp_pd_mask::<_CMP_LE_OQ>(r2, cut2);
        if near == 0 {
            return None;
        }
        // expm1(-r^2 / delta^2), as `super::expm1_neg`.
        let arg = _mm512_mul_pd(
            _mm512_sub_pd(zero, _mm512_mul_pd(r2, inv_d2)),
            _mm512_set1_pd(1.0 / (1u32 << DOUBLINGS) as f64),
        );
        let mut p = _mm512_set1_pd(INVERSE_FACTORIALS[0]);
        for c in &INVERSE_FACTORIALS[1..] {
            p = _mm512_fmadd_pd(p, arg, _mm512_set1_pd(*c));
        }
        p = _mm512_fmadd_pd(p, arg, _mm512_set1_pd(1.0));
        let mut e = _mm512_mul_pd(p, arg);
        let two = _mm512_set1_pd(2.0);
        for _ in 0..DOUBLINGS {
            e = _mm512_fmadd_pd(e, e, _mm512_mul_pd(two, e));
        }
        let minus_e = _mm512_castsi512_pd(_mm512_xor_si512(
            _mm512_castpd_si512(e),
            _mm512_set1_epi64(i64::MIN),
        ));
        let w = _mm512_maskz_div_pd(near, minus_e, r2);
        Some((dx, dy, w))
    }

    /// `near_sum_lanes` in AVX-512F intrinsics.
    #[target_feature(enable = "avx512f")]
    pub(crate) unsafe fn near_sum_avx512(
        x: f64,
        y: f64,
        s: Sources<'_>,
        inv_d2: f64,
        cut2: f64,
    ) -> (f64, f64) {
        let n = s.x.len();
        assert!(s.y.len() == n && s.gamma.len() == n);
        let me = (_mm512_set1_pd(x), _mm512_set1_pd(y));
        let core = (_mm512_set1_pd(inv_d2), _mm512_set1_pd(cut2));
        let (mut au, mut av) = (_mm512_setzero_pd(), _mm512_setzero_pd());
        for j in (0..n).step_by(LANES) {
            let k = first(n - j);
            // SAFETY: the mask covers only indices below n.
            let (sx, sy) = unsafe {
                (
                    _mm512_maskz_loadu_pd(k, s.x.as_ptr().add(j)),
                    _mm512_maskz_loadu_pd(k, s.y.as_ptr().add(j)),
                )
            };
            if let Some((dx, dy, w)) = group512(me, (sx, sy), core) {
                // SAFETY: as above.
                let g = unsafe { _mm512_maskz_loadu_pd(k, s.gamma.as_ptr().add(j)) };
                let gw = _mm512_mul_pd(g, w);
                au = _mm512_fmadd_pd(dy, gw, au);
                av = _mm512_fnmadd_pd(dx, gw, av);
            }
        }
        let (mut lu, mut lv) = ([0.0; LANES], [0.0; LANES]);
        // SAFETY: each destination holds eight f64.
        unsafe {
            _mm512_storeu_pd(lu.as_mut_ptr(), au);
            _mm512_storeu_pd(lv.as_mut_ptr(), av);
        }
        (lane_total(&lu), lane_total(&lv))
    }

    /// `near_row_lanes` in AVX-512F intrinsics.
    #[target_feature(enable = "avx512f")]
    pub(crate) unsafe fn near_row_avx512(
        (xi, yi, gi): (f64, f64, f64),
        s: Sources<'_>,
        inv_d2: f64,
        cut2: f64,
        out: (&mut f64, &mut f64),
        u: &mut [f64],
        v: &mut [f64],
    ) {
        let n = s.x.len();
        assert!(s.y.len() == n && s.gamma.len() == n && u.len() >= n && v.len() >= n);
        let me = (_mm512_set1_pd(xi), _mm512_set1_pd(yi));
        let core = (_mm512_set1_pd(inv_d2), _mm512_set1_pd(cut2));
        let vg = _mm512_set1_pd(gi);
        let (mut au, mut av) = (_mm512_setzero_pd(), _mm512_setzero_pd());
        for j in (0..n).step_by(LANES) {
            let k = first(n - j);
            // SAFETY: the mask covers only indices below n (<= u, v lengths).
            unsafe {
                let sx = _mm512_maskz_loadu_pd(k, s.x.as_ptr().add(j));
                let sy = _mm512_maskz_loadu_pd(k, s.y.as_ptr().add(j));
                if let Some((dx, dy, w)) = group512(me, (sx, sy), core) {
                    let g = _mm512_maskz_loadu_pd(k, s.gamma.as_ptr().add(j));
                    let wi = _mm512_mul_pd(g, w);
                    au = _mm512_fmadd_pd(dy, wi, au);
                    av = _mm512_fnmadd_pd(dx, wi, av);
                    let wj = _mm512_mul_pd(vg, w);
                    let du = _mm512_maskz_loadu_pd(k, u.as_ptr().add(j));
                    let dv = _mm512_maskz_loadu_pd(k, v.as_ptr().add(j));
                    _mm512_mask_storeu_pd(u.as_mut_ptr().add(j), k, _mm512_fnmadd_pd(dy, wj, du));
                    _mm512_mask_storeu_pd(v.as_mut_ptr().add(j), k, _mm512_fmadd_pd(dx, wj, dv));
                }
            }
        }
        let (mut lu, mut lv) = ([0.0; LANES], [0.0; LANES]);
        // SAFETY: each destination holds eight f64.
        unsafe {
            _mm512_storeu_pd(lu.as_mut_ptr(), au);
            _mm512_storeu_pd(lv.as_mut_ptr(), av);
        }
        *out.0 += lane_total(&lu);
        *out.1 += lane_total(&lv);
    }
}
