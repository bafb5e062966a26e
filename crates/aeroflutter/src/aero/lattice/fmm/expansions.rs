//! Scaled multipole and local expansions of `f(z) = sum_j G_j / (z - z_j)`
//! and their translations (Greengard-Rokhlin, complex form).
//!
//! A node of centre `c` and radius `r` (every source within `r` of `c`)
//! stores `a_k = sum_j G_j ((z_j - c) / r)^k`, so that far from it
//! `f(z) = sum_k a_k r^k / (z - c)^(k+1)`; a local expansion about a target
//! node of centre `c_t` and radius `r_t` stores `b_l` with
//! `f(z) = sum_l b_l ((z - c_t) / r_t)^l`. Scaling by the radii keeps every
//! power that is formed below one in modulus.
//!
//! The multipole-to-local translation, the inner loop of the method, is a
//! fixed real Hankel matrix `C(k + l, k)` applied to a scaled complex
//! vector. Every operation runs through a copy compiled for AVX-512 or for
//! AVX with FMA where the processor has them (detected at run time), or as
//! portable code: the same IEEE operations in the same order in each, with
//! the products that are added fused (`f64::mul_add`, correctly rounded,
//! so the FMA instructions and the portable code agree), so every path
//! gives the same bits.

// Index loops over expansion coefficients read more clearly here.
#![allow(clippy::needless_range_loop)]

use super::super::kernel::{LANES, lane_total};
use num_complex::Complex64;

/// Defines the function `$name`, whose `$body` runs in a copy compiled for
/// AVX-512F, or for AVX with FMA, where the processor has them, else as
/// portable code (which calls the library's correctly rounded `fma` on a
/// processor without FMA: slow, but the same bits).
macro_rules! fast_fn {
    ($(#[$attr:meta])* $vis:vis fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? $body:block) => {
        $(#[$attr])*
        #[allow(clippy::too_many_arguments)]
        $vis fn $name($($arg: $ty),*) $(-> $ret)? {
            #[inline(always)]
            #[allow(clippy::too_many_arguments)]
            fn body($($arg: $ty),*) $(-> $ret)? $body
            #[cfg(target_arch = "x86_64")]
            if forced() != Path::Portable {
                #[target_feature(enable = "avx512f")]
                #[allow(clippy::too_many_arguments)]
                unsafe fn avx512($($arg: $ty),*) $(-> $ret)? {
                    body($($arg),*)
                }
                #[target_feature(enable = "avx,fma")]
                #[allow(clippy::too_many_arguments)]
                unsafe fn avx_fma($($arg: $ty),*) $(-> $ret)? {
                    body($($arg),*)
                }
                let level = crate::aero::lattice::dispatch::level();
                let forced_down = forced() == Path::AvxFma;
                use crate::aero::lattice::dispatch::Level;
                if level == Level::Avx512 && !forced_down {
                    // SAFETY: the CPU supports AVX-512F (detected).
                    return unsafe { avx512($($arg),*) };
                }
                if crate::aero::lattice::dispatch::has_avx_fma() {
                    // SAFETY: the CPU supports AVX and FMA (detected).
                    return unsafe { avx_fma($($arg),*) };
                }
            }
            body($($arg),*)
        }
    };
}

/// The path a test asks the dispatch to take on its thread.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(not(test), allow(dead_code))]
enum Path {
    /// The fastest the processor has.
    Fastest,
    /// AVX with FMA (when the processor has it), not AVX-512.
    AvxFma,
    /// The portable code.
    Portable,
}

#[cfg(test)]
thread_local! {
    static FORCED: std::cell::Cell<Path> = const { std::cell::Cell::new(Path::Fastest) };
}

/// The path the dispatch must take ([`Path::Fastest`] outside tests).
#[inline(always)]
fn forced() -> Path {
    #[cfg(test)]
    {
        FORCED.with(std::cell::Cell::get)
    }
    #[cfg(not(test))]
    {
        Path::Fastest
    }
}

/// `a b` with fused multiply-adds: `(a.re b.re - a.im b.im, a.re b.im +
/// a.im b.re)`, each part one product rounded and one fused (the mirror
/// image of the operands gives the mirror image of the result, exactly).
#[inline(always)]
fn cmul(a: Complex64, b: Complex64) -> Complex64 {
    Complex64::new(
        a.re.mul_add(b.re, -(a.im * b.im)),
        a.re.mul_add(b.im, a.im * b.re),
    )
}

/// `f w + a` by fused multiply-adds (one step of Horner's rule).
#[inline(always)]
fn horner(f: (f64, f64), w: (f64, f64), a: (f64, f64)) -> (f64, f64) {
    (
        f.0.mul_add(w.0, (-f.1).mul_add(w.1, a.0)),
        f.0.mul_add(w.1, f.1.mul_add(w.0, a.1)),
    )
}

/// Binomial tables for expansions of `p` terms.
#[derive(Debug, Clone)]
pub(super) struct Tables {
    /// Number of terms.
    pub p: usize,
    /// `C(n, k)` at `n * stride + k`, for `n, k < p` (zero for `k > n`
    /// and in the padding).
    binom: Vec<f64>,
    /// `C(n, k)` at `k * stride + n` (transposed).
    binom_t: Vec<f64>,
    /// `C(k + l, k)` at `k * stride + l`, for `k, l < p` (zeros for `l >= p`).
    hankel: Vec<f64>,
    /// Row length of the tables: `p` rounded up to a multiple of the lanes.
    stride: usize,
}

impl Tables {
    /// Tables for `p` terms (at most [`MAX_ORDER`]), made once per process
    /// and shared (a tree is built every step).
    pub fn shared(p: usize) -> std::sync::Arc<Self> {
        use std::sync::{Arc, Mutex, OnceLock};
        static MADE: OnceLock<Mutex<Vec<Option<Arc<Tables>>>>> = OnceLock::new();
        let made = MADE.get_or_init(|| Mutex::new(vec![None; MAX_ORDER + 1]));
        let mut made = made
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        made[p]
            .get_or_insert_with(|| Arc::new(Tables::new(p)))
            .clone()
    }

    /// Tables for `p` terms.
    pub fn new(p: usize) -> Self {
        let n = 2 * p;
        let mut pascal = vec![vec![0.0f64; n]; n];
        for i in 0..n {
            pascal[i][0] = 1.0;
            for k in 1..=i {
                pascal[i][k] = pascal[i - 1][k - 1] + if k < i { pascal[i - 1][k] } else { 0.0 };
            }
        }
        let stride = p.div_ceil(LANES) * LANES;
        let mut binom = vec![0.0; p * stride];
        let mut binom_t = vec![0.0; p * stride];
        let mut hankel = vec![0.0; p * stride];
        for a in 0..p {
            for b in 0..p {
                binom[a * stride + b] = pascal[a][b];
                binom_t[b * stride + a] = pascal[a][b];
                hankel[a * stride + b] = pascal[a + b][a];
            }
        }
        Self {
            p,
            binom,
            binom_t,
            hankel,
            stride,
        }
    }
}

/// Work arrays of the multipole-to-local translation.
#[derive(Debug, Clone)]
pub(super) struct Scratch {
    ar: Vec<f64>,
    ai: Vec<f64>,
    br: Vec<f64>,
    bi: Vec<f64>,
    pr: Vec<f64>,
    pi: Vec<f64>,
    /// Powers of a shift with zeros on both sides (`p` before, the
    /// padding after), for the translations between nodes of one kind.
    wr: Vec<f64>,
    wi: Vec<f64>,
}

impl Scratch {
    /// Work arrays for `p` terms (the outputs of the Hankel product padded
    /// to a multiple of the lanes).
    pub fn new(p: usize) -> Self {
        let padded = p.div_ceil(LANES) * LANES;
        Self {
            ar: vec![0.0; p],
            ai: vec![0.0; p],
            br: vec![0.0; padded],
            bi: vec![0.0; padded],
            pr: vec![0.0; p],
            pi: vec![0.0; p],
            wr: vec![0.0; p + padded],
            wi: vec![0.0; p + padded],
        }
    }
}

/// Largest number of terms.
pub(super) const MAX_ORDER: usize = 64;

fast_fn! {
    /// Particle to multipole: adds the sources `(x, y, g)` to the expansion
    /// `a` (at most [`MAX_ORDER`] terms) of centre `c` and radius `r`:
    /// eight points at a time, one lane each (the last group padded with
    /// zero circulations), lane sums added in a fixed order.
    pub(super) fn p2m(x: &[f64], y: &[f64], g: &[f64], c: Complex64, r: f64, a: &mut [Complex64]) {
        let p = a.len();
        assert!(p <= MAX_ORDER && y.len() == x.len() && g.len() == x.len());
        let mut acc = ([[0.0f64; LANES]; MAX_ORDER], [[0.0f64; LANES]; MAX_ORDER]);
        // Several groups in flight hide the latency of each group's chain of
        // powers; every lane still adds its groups in order, so the sums are
        // those of one group at a time, to the bit.
        for (base, take) in group_runs(x.len()) {
            match take {
                4 => p2m_groups::<4>(x, y, g, c, r, base, p, &mut acc),
                2 => p2m_groups::<2>(x, y, g, c, r, base, p, &mut acc),
                _ => p2m_groups::<1>(x, y, g, c, r, base, p, &mut acc),
            }
        }
        for k in 0..p {
            a[k] += Complex64::new(lane_total(&acc.0[k]), lane_total(&acc.1[k]));
        }
    }
}

/// The runs of groups of eight among `n` points, in order, as (first
/// point, number of groups): four at a time while four remain, then two,
/// then one.
fn group_runs(n: usize) -> impl Iterator<Item = (usize, usize)> {
    let groups = n.div_ceil(LANES);
    let mut group = 0;
    std::iter::from_fn(move || {
        let left = groups - group;
        let take = match left {
            0 => return None,
            4.. => 4,
            2 | 3 => 2,
            _ => 1,
        };
        let base = group * LANES;
        group += take;
        Some((base, take))
    })
}

/// Lane accumulators of the multipole terms, real and imaginary parts.
type TermLanes = ([[f64; LANES]; MAX_ORDER], [[f64; LANES]; MAX_ORDER]);

/// `G` groups of eight points from `base` into the lane accumulators, the
/// groups added in order within each term.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn p2m_groups<const G: usize>(
    x: &[f64],
    y: &[f64],
    g: &[f64],
    c: Complex64,
    r: f64,
    base: usize,
    p: usize,
    acc: &mut TermLanes,
) {
    let (mut wr, mut wi) = ([[0.0; LANES]; G], [[0.0; LANES]; G]);
    let (mut pr, mut pi) = ([[0.0; LANES]; G], [[0.0; LANES]; G]);
    for q in 0..G {
        let from = base + q * LANES;
        for l in 0..LANES.min(x.len().saturating_sub(from)) {
            let j = from + l;
            wr[q][l] = (x[j] - c.re) / r;
            wi[q][l] = (y[j] - c.im) / r;
            pr[q][l] = g[j];
        }
    }
    for k in 0..p {
        for q in 0..G {
            for l in 0..LANES {
                acc.0[k][l] += pr[q][l];
                acc.1[k][l] += pi[q][l];
            }
            for l in 0..LANES {
                let w = cmul(
                    Complex64::new(pr[q][l], pi[q][l]),
                    Complex64::new(wr[q][l], wi[q][l]),
                );
                pr[q][l] = w.re;
                pi[q][l] = w.im;
            }
        }
    }
}

fast_fn! {
    /// Multipole to multipole: adds the child expansion `child` (radius
    /// `ratio` times the parent's, centre `d` parent radii from the parent's)
    /// to the parent's `parent`:
    /// `a0_k += sum_{m <= k} C(k, m) a1_m ratio^m d^(k - m)`.
    pub(super) fn m2m(
        t: &Tables,
        s: &mut Scratch,
        child: &[Complex64],
        ratio: f64,
        d: Complex64,
        parent: &mut [Complex64],
    ) {
        let p = t.p;
        // wr[p + j] = d^j (zero for j < 0), so that row m reads d^(k - m)
        // from p - m on.
        s.wr.fill(0.0);
        s.wi.fill(0.0);
        powers(d, &mut s.wr[p..2 * p], &mut s.wi[p..2 * p]);
        let mut rp = 1.0;
        for m in 0..p {
            s.ar[m] = child[m].re * rp;
            s.ai[m] = child[m].im * rp;
            rp *= ratio;
        }
        // b_k = sum_m C(k, m) a_m d^(k - m): the terms with m > k are zero.
        let w = (s.wr.as_slice(), s.wi.as_slice());
        shifted_rows(&t.binom_t, t.stride, p, p, (&s.ar, &s.ai), w, (&mut s.br, &mut s.bi));
        for k in 0..p {
            parent[k] += Complex64::new(s.br[k], s.bi[k]);
        }
    }
}

/// `w^0 .. w^(p-1)` into `(re, im)`.
#[inline(always)]
fn powers(w: Complex64, re: &mut [f64], im: &mut [f64]) {
    scaled_powers(Complex64::new(1.0, 0.0), w, re, im);
}

/// `first w^k` for `k = 0 .. len - 1` into `(re, im)`: the first eight by
/// a chain of products, each later one as the one eight before times
/// `w^8` (independent products rather than one chain as long as the
/// expansion, whose latency dominated the translations).
#[inline(always)]
fn scaled_powers(first: Complex64, w: Complex64, re: &mut [f64], im: &mut [f64]) {
    const BLOCK: usize = 8;
    let n = re.len();
    let mut pw = first;
    for k in 0..n.min(BLOCK) {
        re[k] = pw.re;
        im[k] = pw.im;
        pw = cmul(pw, w);
    }
    if n > BLOCK {
        let mut w8 = Complex64::new(1.0, 0.0);
        for _ in 0..BLOCK {
            w8 = cmul(w8, w);
        }
        for k in BLOCK..n {
            let q = cmul(Complex64::new(re[k - BLOCK], im[k - BLOCK]), w8);
            re[k] = q.re;
            im[k] = q.im;
        }
    }
}

fast_fn! {
    /// Multipole to local: adds to the local expansion `b` (radius `rt`) the
    /// field of the multipole `a` (radius `rs`), where `inv = 1 / (c_t - c_s)`:
    /// `b_l += inv (-rt inv)^l sum_k C(k + l, k) a_k (rs inv)^k`.
    pub(super) fn m2l(
        t: &Tables,
        s: &mut Scratch,
        a: &[Complex64],
        inv: Complex64,
        rs: f64,
        rt: f64,
        b: &mut [Complex64],
    ) {
        let p = t.p;
        scaled_powers(
            Complex64::new(1.0, 0.0),
            inv * rs,
            &mut s.pr[..p],
            &mut s.pi[..p],
        );
        for k in 0..p {
            let v = cmul(a[k], Complex64::new(s.pr[k], s.pi[k]));
            s.ar[k] = v.re;
            s.ai[k] = v.im;
        }
        hankel(&t.hankel, t.stride, p, &s.ar, &s.ai, &mut s.br, &mut s.bi);
        scaled_powers(inv, -(inv * rt), &mut s.pr[..p], &mut s.pi[..p]);
        for l in 0..p {
            b[l] += cmul(Complex64::new(s.br[l], s.bi[l]), Complex64::new(s.pr[l], s.pi[l]));
        }
    }
}

fast_fn! {
    /// Local to local: adds the parent expansion `parent` shifted to a child
    /// of radius `ratio` times the parent's, centred `e` parent radii from it:
    /// `b1_m += ratio^m sum_{l >= m} b_l C(l, m) e^(l - m)`.
    pub(super) fn l2l(
        t: &Tables,
        s: &mut Scratch,
        parent: &[Complex64],
        ratio: f64,
        e: Complex64,
        child: &mut [Complex64],
    ) {
        let p = t.p;
        // Reversed powers: wr[p - 1 - j] = e^j (zero for j < 0), so that
        // row l reads e^(l - m) from p - 1 - l on.
        s.wr.fill(0.0);
        s.wi.fill(0.0);
        powers(e, &mut s.wr[..p], &mut s.wi[..p]);
        s.wr[..p].reverse();
        s.wi[..p].reverse();
        for l in 0..p {
            s.ar[l] = parent[l].re;
            s.ai[l] = parent[l].im;
        }
        // b_m = sum_l C(l, m) a_l e^(l - m): the terms with l < m are zero.
        let w = (s.wr.as_slice(), s.wi.as_slice());
        shifted_rows(&t.binom, t.stride, p, p - 1, (&s.ar, &s.ai), w, (&mut s.br, &mut s.bi));
        let mut rp = 1.0;
        for m in 0..p {
            child[m] += Complex64::new(s.br[m], s.bi[m]) * rp;
            rp *= ratio;
        }
    }
}

/// `o_k = sum_r c[r * stride + k] (x_r w_(base - r + k))` for `k <
/// stride`, over the rows `r < rows` in increasing order, fused: a complex
/// vector `x` against shifted windows of the powers `w` (of length at
/// least `base + stride`), weighted by a table of `stride` columns; up to
/// four vectors of eight outputs at a time, held in registers while `r`
/// runs. The zeros of the table and of `w` stand for the terms a
/// triangular sum leaves out.
#[inline(always)]
fn shifted_rows(
    c: &[f64],
    stride: usize,
    rows: usize,
    base: usize,
    x: (&[f64], &[f64]),
    w: (&[f64], &[f64]),
    o: (&mut [f64], &mut [f64]),
) {
    let blocks = stride / LANES;
    let mut first = 0;
    while first < blocks {
        let take = (blocks - first).min(4);
        let at = (first, base);
        match take {
            4 => shifted_blocks::<4>(c, stride, rows, at, x, w, (&mut *o.0, &mut *o.1)),
            3 => shifted_blocks::<3>(c, stride, rows, at, x, w, (&mut *o.0, &mut *o.1)),
            2 => shifted_blocks::<2>(c, stride, rows, at, x, w, (&mut *o.0, &mut *o.1)),
            _ => shifted_blocks::<1>(c, stride, rows, at, x, w, (&mut *o.0, &mut *o.1)),
        }
        first += take;
    }
}

/// `B` vectors of eight outputs of [`shifted_rows`], from vector `first`.
#[inline(always)]
fn shifted_blocks<const B: usize>(
    c: &[f64],
    stride: usize,
    rows: usize,
    (first, base): (usize, usize),
    x: (&[f64], &[f64]),
    w: (&[f64], &[f64]),
    o: (&mut [f64], &mut [f64]),
) {
    let (mut sr, mut si) = ([[0.0f64; LANES]; B], [[0.0f64; LANES]; B]);
    let from = first * LANES;
    for r in 0..rows {
        let row = &c[r * stride + from..r * stride + from + B * LANES];
        let at = base - r + from;
        let (wr, wi) = (&w.0[at..at + B * LANES], &w.1[at..at + B * LANES]);
        let xr = Complex64::new(x.0[r], x.1[r]);
        for q in 0..B {
            for l in 0..LANES {
                let j = q * LANES + l;
                let t = cmul(xr, Complex64::new(wr[j], wi[j]));
                sr[q][l] = row[j].mul_add(t.re, sr[q][l]);
                si[q][l] = row[j].mul_add(t.im, si[q][l]);
            }
        }
    }
    for q in 0..B {
        let k = from + q * LANES;
        o.0[k..k + LANES].copy_from_slice(&sr[q]);
        o.1[k..k + LANES].copy_from_slice(&si[q]);
    }
}

fast_fn! {
    /// Local to particle: adds to `(u, v)` the velocity of the local
    /// expansion `b` (centre `c`, radius `r`) at the points `(x, y)`:
    /// `sum_l b_l w^l` by Horner's rule at eight points at a time (several
    /// groups of eight in flight, each lane's operations unchanged).
    pub(super) fn l2p(
        b: &[Complex64],
        x: &[f64],
        y: &[f64],
        c: Complex64,
        r: f64,
        u: &mut [f64],
        v: &mut [f64],
    ) {
        let n = x.len();
        assert!(y.len() == n && u.len() == n && v.len() == n);
        for (base, take) in group_runs(n) {
            match take {
                4 => l2p_groups::<4>(b, x, y, c, r, base, u, v),
                2 => l2p_groups::<2>(b, x, y, c, r, base, u, v),
                _ => l2p_groups::<1>(b, x, y, c, r, base, u, v),
            }
        }
    }
}

/// Horner's rule at `G` groups of eight points from `base`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn l2p_groups<const G: usize>(
    b: &[Complex64],
    x: &[f64],
    y: &[f64],
    c: Complex64,
    r: f64,
    base: usize,
    u: &mut [f64],
    v: &mut [f64],
) {
    let n = x.len();
    let (mut wr, mut wi) = ([[0.0; LANES]; G], [[0.0; LANES]; G]);
    for q in 0..G {
        let from = base + q * LANES;
        for l in 0..LANES.min(n.saturating_sub(from)) {
            wr[q][l] = (x[from + l] - c.re) / r;
            wi[q][l] = (y[from + l] - c.im) / r;
        }
    }
    let (mut fr, mut fi) = ([[0.0; LANES]; G], [[0.0; LANES]; G]);
    for k in (0..b.len()).rev() {
        for q in 0..G {
            for l in 0..LANES {
                let f = horner(
                    (fr[q][l], fi[q][l]),
                    (wr[q][l], wi[q][l]),
                    (b[k].re, b[k].im),
                );
                fr[q][l] = f.0;
                fi[q][l] = f.1;
            }
        }
    }
    for q in 0..G {
        let from = base + q * LANES;
        for l in 0..LANES.min(n.saturating_sub(from)) {
            let (du, dv) = super::velocity(Complex64::new(fr[q][l], fi[q][l]));
            u[from + l] += du;
            v[from + l] += dv;
        }
    }
}

fast_fn! {
    /// Multipole to particle: `inv sum_k a_k (r inv)^k` with `inv = 1 / (z - c)`.
    pub(super) fn m2p(a: &[Complex64], r: f64, inv: Complex64) -> Complex64 {
        let t = inv * r;
        let mut f = (0.0, 0.0);
        for k in (0..a.len()).rev() {
            f = horner(f, (t.re, t.im), (a[k].re, a[k].im));
        }
        cmul(Complex64::new(f.0, f.1), inv)
    }
}

/// [`m2p`] of four nodes `(a, r, inv)` at once: the same operations for
/// each, in four lanes, so that the four chains run side by side (one
/// alone is latency-bound).
pub(super) fn m2p4(nodes: [(&[Complex64], f64, Complex64); 4]) -> [Complex64; 4] {
    let p = nodes[0].0.len();
    if nodes.iter().any(|n| n.0.len() != p) {
        return nodes.map(|(a, r, inv)| m2p(a, r, inv));
    }
    m2p4_lanes(nodes)
}

fast_fn! {
    /// The lanes of [`m2p4`] (every expansion of the same length).
    fn m2p4_lanes(nodes: [(&[Complex64], f64, Complex64); 4]) -> [Complex64; 4] {
        let t = nodes.map(|(_, r, inv)| inv * r);
        let (tr, ti) = (t.map(|z| z.re), t.map(|z| z.im));
        let (mut fr, mut fi) = ([0.0f64; 4], [0.0f64; 4]);
        let p = nodes[0].0.len();
        for k in (0..p).rev() {
            let ar: [f64; 4] = std::array::from_fn(|q| nodes[q].0[k].re);
            let ai: [f64; 4] = std::array::from_fn(|q| nodes[q].0[k].im);
            for q in 0..4 {
                let f = horner((fr[q], fi[q]), (tr[q], ti[q]), (ar[q], ai[q]));
                fr[q] = f.0;
                fi[q] = f.1;
            }
        }
        std::array::from_fn(|q| cmul(Complex64::new(fr[q], fi[q]), nodes[q].2))
    }
}

/// `(br, bi) = H (ar, ai)` with `H[k][l] = h[k * stride + l]` (symmetric,
/// rows padded with zeros to `stride`, a multiple of the lanes), each
/// output summed over `k` in increasing order by fused multiply-adds:
/// up to four vectors of eight outputs at a time, held in registers
/// while `k` runs (`br`, `bi` hold at least `stride` values).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn hankel(
    h: &[f64],
    stride: usize,
    p: usize,
    ar: &[f64],
    ai: &[f64],
    br: &mut [f64],
    bi: &mut [f64],
) {
    let blocks = stride / LANES;
    let mut first = 0;
    while first < blocks {
        let take = (blocks - first).min(4);
        match take {
            4 => hankel_blocks::<4>(h, stride, p, ar, ai, first, br, bi),
            3 => hankel_blocks::<3>(h, stride, p, ar, ai, first, br, bi),
            2 => hankel_blocks::<2>(h, stride, p, ar, ai, first, br, bi),
            _ => hankel_blocks::<1>(h, stride, p, ar, ai, first, br, bi),
        }
        first += take;
    }
}

/// `B` vectors of eight outputs of [`hankel`], from vector `first`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn hankel_blocks<const B: usize>(
    h: &[f64],
    stride: usize,
    p: usize,
    ar: &[f64],
    ai: &[f64],
    first: usize,
    br: &mut [f64],
    bi: &mut [f64],
) {
    let (mut sr, mut si) = ([[0.0f64; LANES]; B], [[0.0f64; LANES]; B]);
    let from = first * LANES;
    for k in 0..p {
        let row = &h[k * stride + from..k * stride + from + B * LANES];
        let (xr, xi) = (ar[k], ai[k]);
        for q in 0..B {
            for l in 0..LANES {
                let c = row[q * LANES + l];
                sr[q][l] = c.mul_add(xr, sr[q][l]);
                si[q][l] = c.mul_add(xi, si[q][l]);
            }
        }
    }
    for q in 0..B {
        let o = from + q * LANES;
        br[o..o + LANES].copy_from_slice(&sr[q]);
        bi[o..o + LANES].copy_from_slice(&si[q]);
    }
}

#[cfg(test)]
mod tests;
