//! A 2D fast multipole method for the velocity a set of point vortices
//! induces on itself (the wake's self-induction), by dual-tree traversal of
//! an adaptive quadtree with scaled multipole and local expansions
//! (Greengard-Rokhlin in complex form).
//!
//! With `z = x + i y`, vortices of circulation `G_j` (clockwise positive)
//! induce `u - i v = (i / 2 pi) sum_j G_j / (z - z_j)`. Far from a box of
//! centre `c` and half-width `r` its sources are `sum_k a_k r^k / (z - c)^(k+1)`
//! with `a_k = sum_j G_j ((z_j - c)/r)^k`; near a target box the far field
//! is `sum_l b_l ((z - c_t)/r_t)^l`. Every translation works on these scaled
//! coefficients, so only ratios below one are raised to powers.
//!
//! Two boxes interact through their expansions when the distance of their
//! centres exceeds `(R_t + R_s) / theta` (`R` the boxes' circumradii) **and**
//! every pair of their points is farther apart than the kernel's cut-off
//! (6 core radii for the Lamb-Oseen core): there the Gaussian core equals
//! 1/r to machine precision, so the far field is exact and the error is
//! only the truncation at `order` terms, which falls like `(1/3)^order` for
//! `theta = 1/2`. Closer boxes interact directly with the cored kernel.
//! With the algebraic core the far field is that of singular vortices,
//! which differs from the cored one by about `(delta / r)^2`.

// Index loops over expansion coefficients and tree-ordered points read
// more clearly than iterator chains here.
#![allow(clippy::needless_range_loop)]

use super::kernel::{CoreModel, GAUSSIAN_CUTOFF, Sources, VortexKernel};
use num_complex::Complex64;
use rayon::prelude::*;

/// Settings of the multipole evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FmmOptions {
    /// Terms of the expansions (precision: about `3^-order` relative).
    pub order: usize,
    /// Most points in a leaf box (128 measured best for 1e4 to 1e5 points).
    pub leaf_size: usize,
    /// Separation parameter of the acceptance criterion.
    pub theta: f64,
}

impl Default for FmmOptions {
    fn default() -> Self {
        Self {
            order: 24,
            leaf_size: 128,
            theta: 0.5,
        }
    }
}

#[derive(Debug, Clone)]
struct Node {
    c: Complex64,
    half: f64,
    start: usize,
    end: usize,
    children: Option<[usize; 4]>,
}

/// Binomial coefficients `C(n, k)` for `n < 2 order`.
fn binomials(n: usize) -> Vec<Vec<f64>> {
    let mut t = vec![vec![0.0; n]; n];
    for i in 0..n {
        t[i][0] = 1.0;
        for k in 1..=i {
            t[i][k] = t[i - 1][k - 1] + if k < i { t[i - 1][k] } else { 0.0 };
        }
    }
    t
}

struct Tree {
    nodes: Vec<Node>,
    order_idx: Vec<usize>,
    z: Vec<Complex64>,
    q: Vec<f64>,
}

fn build(x: &[f64], y: &[f64], g: &[f64], leaf: usize) -> Tree {
    let n = x.len();
    let (mut lo_x, mut hi_x, mut lo_y, mut hi_y) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for i in 0..n {
        lo_x = lo_x.min(x[i]);
        hi_x = hi_x.max(x[i]);
        lo_y = lo_y.min(y[i]);
        hi_y = hi_y.max(y[i]);
    }
    let half = 0.5 * (hi_x - lo_x).max(hi_y - lo_y).max(1e-12) * (1.0 + 1e-12);
    let c = Complex64::new(0.5 * (lo_x + hi_x), 0.5 * (lo_y + hi_y));
    let mut idx: Vec<usize> = (0..n).collect();
    let mut nodes = vec![Node {
        c,
        half,
        start: 0,
        end: n,
        children: None,
    }];
    let mut stack = vec![0usize];
    while let Some(k) = stack.pop() {
        let Node {
            c,
            half,
            start,
            end,
            ..
        } = nodes[k].clone();
        if end - start <= leaf || half < 1e-9 {
            continue;
        }
        // Partition the node's points into quadrants 0..4 (x >= c.re: +1, y >= c.im: +2).
        let quad = |i: usize| usize::from(x[i] >= c.re) + 2 * usize::from(y[i] >= c.im);
        let slice = &mut idx[start..end];
        slice.sort_by_key(|&i| quad(i));
        let mut bounds = [start; 5];
        bounds[4] = end;
        let mut pos = start;
        for qd in 0..4 {
            bounds[qd] = pos;
            while pos < end && quad(idx[pos]) == qd {
                pos += 1;
            }
        }
        let mut kids = [0usize; 4];
        for qd in 0..4 {
            let off = Complex64::new(
                if qd & 1 == 1 { 0.5 } else { -0.5 },
                if qd & 2 == 2 { 0.5 } else { -0.5 },
            ) * half;
            kids[qd] = nodes.len();
            nodes.push(Node {
                c: c + off,
                half: 0.5 * half,
                start: bounds[qd],
                end: bounds[qd + 1],
                children: None,
            });
            stack.push(kids[qd]);
        }
        nodes[k].children = Some(kids);
    }
    let z = idx.iter().map(|&i| Complex64::new(x[i], y[i])).collect();
    let q = idx.iter().map(|&i| g[i]).collect();
    Tree {
        nodes,
        order_idx: idx,
        z,
        q,
    }
}

/// Adds to `(u, v)` the velocity that the vortices `(x, y, gamma)` induce
/// at their own positions (each excluding itself), by the FMM.
pub fn self_velocities(
    kernel: &VortexKernel,
    x: &[f64],
    y: &[f64],
    gamma: &[f64],
    u: &mut [f64],
    v: &mut [f64],
    options: &FmmOptions,
) {
    let n = x.len();
    if n == 0 {
        return;
    }
    let p = options.order.max(2);
    let tree = build(x, y, gamma, options.leaf_size.max(1));
    let binom = binomials(2 * p + 1);
    let nn = tree.nodes.len();
    // Upward pass: scaled multipoles, children before parents (nodes are
    // created parents first, so reverse order works).
    let mut multi = vec![vec![Complex64::new(0.0, 0.0); p]; nn];
    for k in (0..nn).rev() {
        let node = &tree.nodes[k];
        match node.children {
            None => {
                for j in node.start..node.end {
                    let w = (tree.z[j] - node.c) / node.half;
                    let mut pw = Complex64::new(tree.q[j], 0.0);
                    for a in multi[k].iter_mut() {
                        *a += pw;
                        pw *= w;
                    }
                }
            }
            Some(kids) => {
                let mut acc = vec![Complex64::new(0.0, 0.0); p];
                for &c in &kids {
                    let child = &tree.nodes[c];
                    if child.end == child.start {
                        continue;
                    }
                    let ratio = child.half / node.half;
                    let d = (child.c - node.c) / node.half;
                    // a0_k = sum_m C(k, m) a1_m ratio^m d^(k-m)
                    let mut scaled = multi[c].clone();
                    let mut rp = 1.0;
                    for s in scaled.iter_mut() {
                        *s *= rp;
                        rp *= ratio;
                    }
                    let mut dp = vec![Complex64::new(1.0, 0.0); p];
                    for i in 1..p {
                        dp[i] = dp[i - 1] * d;
                    }
                    for kk in 0..p {
                        let mut sum = Complex64::new(0.0, 0.0);
                        for m in 0..=kk {
                            sum += scaled[m] * dp[kk - m] * binom[kk][m];
                        }
                        acc[kk] += sum;
                    }
                }
                multi[k] = acc;
            }
        }
    }
    let cut = match kernel.model {
        CoreModel::LambOseen => GAUSSIAN_CUTOFF * kernel.radius,
        _ => 0.0,
    };
    let xs: Vec<f64> = tree.z.iter().map(|z| z.re).collect();
    let ys: Vec<f64> = tree.z.iter().map(|z| z.im).collect();
    // Independent tasks: subtrees that partition the points. Each runs the
    // dual traversal of its own subtree against the whole tree and its own
    // downward pass, writing only its points: the result does not depend on
    // the number of threads.
    let chunk = (n / 64).max(options.leaf_size.max(1));
    let mut tasks = Vec::new();
    let mut stack = vec![0usize];
    while let Some(k) = stack.pop() {
        let node = &tree.nodes[k];
        match node.children {
            Some(kids) if node.end - node.start > chunk => stack.extend(kids),
            _ => tasks.push(k),
        }
    }
    tasks.sort_unstable();
    let ctx = Context {
        tree: &tree,
        multi: &multi,
        binom: &binom,
        kernel,
        xs: &xs,
        ys: &ys,
        p,
        cut,
        theta: options.theta,
    };
    let parts: Vec<(usize, Vec<(f64, f64)>)> =
        if n * p > 200_000 && rayon::current_num_threads() > 1 {
            tasks.par_iter().map(|&t| ctx.subtree(t)).collect()
        } else {
            tasks.iter().map(|&t| ctx.subtree(t)).collect()
        };
    for (start, vel) in parts {
        for (k, (du, dv)) in vel.into_iter().enumerate() {
            let orig = tree.order_idx[start + k];
            u[orig] += du;
            v[orig] += dv;
        }
    }
}

/// What the per-subtree evaluation reads.
struct Context<'a> {
    tree: &'a Tree,
    multi: &'a [Vec<Complex64>],
    binom: &'a [Vec<f64>],
    kernel: &'a VortexKernel,
    xs: &'a [f64],
    ys: &'a [f64],
    p: usize,
    cut: f64,
    theta: f64,
}

impl Context<'_> {
    /// Velocities at the points of the subtree `root` (in tree order, from
    /// its first point), from every source of the tree.
    fn subtree(&self, root: usize) -> (usize, Vec<(f64, f64)>) {
        let (tree, p) = (self.tree, self.p);
        let top = &tree.nodes[root];
        let (start, end) = (top.start, top.end);
        // The subtree's nodes, parents before children (creation order).
        let mut members = Vec::new();
        let mut st = vec![root];
        while let Some(k) = st.pop() {
            members.push(k);
            if let Some(kids) = tree.nodes[k].children {
                st.extend(kids);
            }
        }
        members.sort_unstable();
        let slot: std::collections::HashMap<usize, usize> =
            members.iter().enumerate().map(|(i, &k)| (k, i)).collect();
        let mut local = vec![vec![Complex64::new(0.0, 0.0); p]; members.len()];
        let mut vel = vec![(0.0f64, 0.0f64); end - start];
        let radius = |k: usize| tree.nodes[k].half * std::f64::consts::SQRT_2;
        let mut stack = vec![(root, 0usize)];
        while let Some((t, s)) = stack.pop() {
            let (nt, ns) = (&tree.nodes[t], &tree.nodes[s]);
            if nt.end == nt.start || ns.end == ns.start {
                continue;
            }
            let dist = (nt.c - ns.c).norm();
            let (rt, rs) = (radius(t), radius(s));
            if t != s && dist * self.theta > rt + rs && dist - rt - rs > self.cut {
                // M2L: b_l = (1/D) sum_k a_k C(k+l, k) (-1)^l (r_s/D)^k (r_t/D)^l, scaled by r_t^l.
                let inv = Complex64::new(1.0, 0.0) / (nt.c - ns.c);
                let (as_, at) = (inv * ns.half, inv * nt.half);
                let mut a = vec![Complex64::new(0.0, 0.0); p];
                let mut sp = Complex64::new(1.0, 0.0);
                for k in 0..p {
                    a[k] = self.multi[s][k] * sp;
                    sp *= as_;
                }
                let b = &mut local[slot[&t]];
                let mut tp = inv;
                for l in 0..p {
                    let mut sum = Complex64::new(0.0, 0.0);
                    for (k, ak) in a.iter().enumerate() {
                        sum += ak * self.binom[k + l][k];
                    }
                    b[l] += sum * tp;
                    tp *= -at;
                }
                continue;
            }
            match (nt.children, ns.children) {
                (None, None) => {
                    // The source leaf is a contiguous run of the tree-ordered
                    // arrays: the vectorised kernel sums it (a coincident
                    // point, the target itself, contributes nothing).
                    let src = Sources {
                        x: &self.xs[ns.start..ns.end],
                        y: &self.ys[ns.start..ns.end],
                        gamma: &tree.q[ns.start..ns.end],
                    };
                    for i in nt.start..nt.end {
                        let (du, dv) = self.kernel.velocity_at(self.xs[i], self.ys[i], src);
                        vel[i - start].0 += du;
                        vel[i - start].1 += dv;
                    }
                }
                (Some(kt), Some(ks)) => {
                    if nt.half >= ns.half {
                        stack.extend(kt.map(|c| (c, s)));
                    } else {
                        stack.extend(ks.map(|c| (t, c)));
                    }
                }
                (Some(kt), None) => stack.extend(kt.map(|c| (c, s))),
                (None, Some(ks)) => stack.extend(ks.map(|c| (t, c))),
            }
        }
        // Downward pass within the subtree: L2L to children, L2P at leaves.
        for (mi, &k) in members.iter().enumerate() {
            let node = &tree.nodes[k];
            if let Some(kids) = node.children {
                let parent = local[mi].clone();
                for c in kids {
                    let child = &tree.nodes[c];
                    let e = (child.c - node.c) / node.half;
                    let ratio = child.half / node.half;
                    // b1_m = sum_{l>=m} b_l C(l, m) e^(l-m) ratio^m
                    let mut ep = vec![Complex64::new(1.0, 0.0); p];
                    for i in 1..p {
                        ep[i] = ep[i - 1] * e;
                    }
                    let b = &mut local[slot[&c]];
                    let mut rp = 1.0;
                    for m in 0..p {
                        let mut sum = Complex64::new(0.0, 0.0);
                        for l in m..p {
                            sum += parent[l] * ep[l - m] * self.binom[l][m];
                        }
                        b[m] += sum * rp;
                        rp *= ratio;
                    }
                }
            } else {
                for j in node.start..node.end {
                    let w = (tree.z[j] - node.c) / node.half;
                    let mut f = Complex64::new(0.0, 0.0);
                    for l in (0..p).rev() {
                        f = f * w + local[mi][l];
                    }
                    // u - i v = (i / 2 pi) f
                    let uv = Complex64::i() * f / (2.0 * std::f64::consts::PI);
                    vel[j - start].0 += uv.re;
                    vel[j - start].1 -= uv.im;
                }
            }
        }
        (start, vel)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rng(seed: u64) -> impl FnMut() -> f64 {
        let mut s = seed;
        move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// Largest error over the largest direct velocity.
    fn error(x: &[f64], y: &[f64], g: &[f64], kernel: &VortexKernel, order: usize) -> f64 {
        let n = x.len();
        let (mut u, mut v) = (vec![0.0; n], vec![0.0; n]);
        self_velocities(
            kernel,
            x,
            y,
            g,
            &mut u,
            &mut v,
            &FmmOptions {
                order,
                ..FmmOptions::default()
            },
        );
        let (mut ud, mut vd) = (vec![0.0; n], vec![0.0; n]);
        kernel.add_velocities(x, y, Sources { x, y, gamma: g }, &mut ud, &mut vd);
        let scale = ud
            .iter()
            .zip(&vd)
            .fold(0.0f64, |m, (a, b)| m.max(a.hypot(*b)));
        (0..n).fold(0.0f64, |m, i| m.max((u[i] - ud[i]).hypot(v[i] - vd[i]))) / scale
    }

    /// A named point set: `(name, x, y, gamma)`.
    type Cloud = (&'static str, Vec<f64>, Vec<f64>, Vec<f64>);

    fn distributions() -> Vec<Cloud> {
        let mut r = rng(3);
        let n = 3000;
        let mut out = Vec::new();
        let (mut x, mut y, mut g) = (vec![], vec![], vec![]);
        for _ in 0..n {
            x.push(100.0 * r());
            y.push(100.0 * r());
            g.push(r() - 0.5);
        }
        out.push(("uniform", x, y, g));
        let (mut x, mut y, mut g) = (vec![], vec![], vec![]);
        for i in 0..n {
            let c = (i % 5) as f64 * 40.0;
            let rad = 2.0 * r().powi(3);
            let th = std::f64::consts::TAU * r();
            x.push(c + rad * th.cos());
            y.push(0.3 * c + rad * th.sin());
            g.push(r() - 0.5);
        }
        out.push(("clustered", x, y, g));
        let (mut x, mut y, mut g) = (vec![], vec![], vec![]);
        for i in 0..n {
            let t = i as f64 / n as f64 * 40.0;
            x.push(50.0 + t * (t).cos());
            y.push(t * (t).sin());
            g.push(0.01);
        }
        out.push(("rolled-up spiral", x, y, g));
        let (mut x, mut y, mut g) = (vec![], vec![], vec![]);
        for i in 0..n {
            x.push(i as f64);
            y.push(3.0 * (0.02 * i as f64).sin());
            g.push(1e-3 * (0.02 * i as f64).cos());
        }
        out.push(("thin sheet", x, y, g));
        out
    }

    #[test]
    fn fmm_gives_the_same_bits_on_one_and_two_threads() {
        let kernel = VortexKernel {
            model: CoreModel::LambOseen,
            radius: 0.05,
        };
        let (_, x, y, g) = distributions().swap_remove(1);
        let run = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| {
                let (mut u, mut v) = (vec![0.0; x.len()], vec![0.0; x.len()]);
                self_velocities(&kernel, &x, &y, &g, &mut u, &mut v, &FmmOptions::default());
                (u, v)
            })
        };
        let (a, b) = (run(1), run(2));
        assert!(
            a.0.iter()
                .zip(&b.0)
                .all(|(p, q)| p.to_bits() == q.to_bits())
        );
        assert!(
            a.1.iter()
                .zip(&b.1)
                .all(|(p, q)| p.to_bits() == q.to_bits())
        );
    }

    #[test]
    fn fmm_matches_direct_summation_to_the_requested_precision() {
        let kernel = VortexKernel {
            model: CoreModel::LambOseen,
            radius: 0.05,
        };
        for (name, x, y, g) in distributions() {
            let e10 = error(&x, &y, &g, &kernel, 10);
            let e20 = error(&x, &y, &g, &kernel, 20);
            let e32 = error(&x, &y, &g, &kernel, 32);
            eprintln!(
                "{name}: max error / max velocity at order 10: {e10:.1e}, 20: {e20:.1e}, 32: {e32:.1e}"
            );
            assert!(e10 < 1e-4, "{name} order 10: {e10:e}");
            assert!(e20 < 1e-8, "{name} order 20: {e20:e}");
            assert!(e32 < 1e-10, "{name} order 32: {e32:e}");
        }
    }
}
