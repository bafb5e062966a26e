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
