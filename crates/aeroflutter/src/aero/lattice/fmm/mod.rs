//! A 2D fast multipole method for point vortices: the velocity the wake
//! induces on itself and at other points (the plate), by dual-tree
//! traversal of an adaptive tree (`tree.rs`) with scaled multipole and
//! local expansions (`expansions.rs`, Greengard-Rokhlin in complex form).
//!
//! With `z = x + i y`, vortices of circulation `G_j` (clockwise positive)
//! induce `u - i v = (i / 2 pi) sum_j G_j / (z - z_j)`.
//!
//! Two nodes interact through their expansions when the distance of their
//! centres exceeds `(r_t + r_s) / theta` (`r` the largest distance of a
//! node's points from its centre) **and** every pair of their points is
//! farther apart than the kernel's cut-off (6 core radii for the
//! Lamb-Oseen core): there the Gaussian core equals 1/r to machine
//! precision, so the far field is exact and the error is only the
//! truncation at `order` terms, at most about `theta^order` (measured
//! errors are far smaller). Closer nodes interact directly with the cored
//! kernel.
//!
//! The self-induction is split into tasks (subtrees); each computes the
//! velocities at its own points only, so the bits do not depend on which
//! thread runs it. Within a task the pairs of its own nodes are visited
//! once for both sides (a symmetric traversal: one weight per pair of
//! points, two translations per pair of separated nodes); the sources
//! outside it by a one-sided traversal.
//!
//! With the algebraic core the far field is that of singular
//! vortices, which differs from the cored one by about `(delta / r)^2`.

mod expansions;
mod task;
mod tree;

use super::kernel::{CoreModel, GAUSSIAN_CUTOFF, Sources, VortexKernel, add_per_target};
use expansions::{MAX_ORDER, Scratch, Tables, l2p, m2l, m2m, m2p, m2p4, p2m};
use num_complex::Complex64;
use rayon::prelude::*;
use std::f64::consts::PI;
use tree::{Node, Tree};

/// Settings of the multipole evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FmmOptions {
    /// Terms of the expansions, 2 to 64 (relative precision about
    /// `3^-order` or better; 24 gives about 1e-11 on wakes).
    pub order: usize,
    /// Most points in a leaf.
    pub leaf_size: usize,
    /// Separation parameter of the acceptance criterion (below 1).
    pub theta: f64,
    /// How the tree groups the points.
    pub grouping: Grouping,
}

/// How the multipole tree groups the points into nodes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Grouping {
    /// By position: each box splits at its centre (any point set).
    #[default]
    Space,
    /// Runs of consecutive points, halved: for points along a curve in
    /// their order, like a wake (oldest vortex first). No sorting, and the
    /// tree depends only on the number of points; any order is correct,
    /// a scattered one only slow.
    Sequence,
    /// By sequence while that stays cheap, by position when the sequence
    /// is tangled (a rolled-up wake, whose runs of consecutive vortices
    /// overlap in space): the tree by sequence is kept while its direct
    /// pairs per vortex stay below [`TANGLED_PAIRS_PER_LEAF_POINT`] times
    /// the leaf size.
    Adaptive,
}

/// The [`Grouping::Adaptive`] tree groups by position when its tree by
/// sequence has more direct pairs per vortex than this many times the
/// leaf size (measured: a calm wake has 2 to 3.3, the rolled-up wake of
/// the limit cycle of `paper/fig14_lco.toml` 4 to 18 over 8000 steps, and
/// 5 to 7 grouped by position).
pub const TANGLED_PAIRS_PER_LEAF_POINT: f64 = 8.0;

impl Default for FmmOptions {
    fn default() -> Self {
        Self {
            order: 24,
            leaf_size: 64,
            theta: 0.5,
            grouping: Grouping::Space,
        }
    }
}

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

/// At a single point (the plate's) a node's expansion is used only from
/// `1 / POINT_STRICTNESS` times the distance the pair test asks for: its
/// error, `(r_s / d)^order`, then matches what node pairs reach in
/// practice (measured: 5e-14 instead of 4e-10 at order 24), and the few
/// points evaluated this way make the stricter test cheap.
const POINT_STRICTNESS: f64 = 0.7;

/// The multipole tree of a set of vortices, built once and evaluated at
/// the vortices themselves ([`WakeTree::add_self_velocities`]) and at any
/// other points ([`WakeTree::add_velocities`]).
#[derive(Debug, Clone)]
pub struct WakeTree {
    tree: Tree,
    /// Subtrees that partition the points: the units of parallel work.
    tasks: Vec<usize>,
    /// Multipole expansions, `p` per node.
    multi: Vec<Complex64>,
    tables: std::sync::Arc<Tables>,
    kernel: VortexKernel,
    theta: f64,
    /// Pairs closer than this interact directly.
    cut: f64,
    /// The field prepared for a region ([`WakeTree::prepare_region`]).
    region: Option<Region>,
}

/// The field of the tree in a disc (about a plate that is evaluated many
/// times per step): a local expansion of the nodes separated from the disc,
/// and the runs of vortices near it, summed directly.
#[derive(Debug, Clone)]
struct Region {
    centre: Complex64,
    radius: f64,
    local: Vec<Complex64>,
    /// Runs `start..end` of tree positions summed directly.
    near: Vec<std::ops::Range<usize>>,
}

impl WakeTree {
    /// The tree of `sources` (at least one vortex), with its multipole
    /// expansions (upward pass).
    pub fn new(kernel: &VortexKernel, sources: Sources<'_>, options: &FmmOptions) -> Self {
        let p = options.order.clamp(2, MAX_ORDER);
        let (x, y, g, leaf) = (sources.x, sources.y, sources.gamma, options.leaf_size);
        let cut = match kernel.model {
            CoreModel::LambOseen => GAUSSIAN_CUTOFF * kernel.radius,
            _ => 0.0,
        };
        let tree = match options.grouping {
            Grouping::Space => tree::build(x, y, g, leaf),
            Grouping::Sequence => tree::build_in_sequence(x, y, g, leaf),
            Grouping::Adaptive => {
                let by_sequence = tree::build_in_sequence(x, y, g, leaf);
                let pairs = direct_pairs(&by_sequence, options.theta, cut) as f64;
                if pairs > TANGLED_PAIRS_PER_LEAF_POINT * (leaf * x.len()) as f64 {
                    tree::build(x, y, g, leaf)
                } else {
                    by_sequence
                }
            }
        };
        let tables = Tables::shared(p);
        let nn = tree.nodes.len();
        let tasks = partition_tasks(&tree);
        let mut multi = vec![ZERO; nn * p];
        // Upward pass: each task's subtree (a contiguous run of nodes) on
        // its own, the tasks shared between the team's threads (or on
        // rayon's pool for large trees), then the nodes above them.
        let run = |t: usize| {
            let mut scratch = Scratch::new(p);
            let mut mine = vec![ZERO; (tree.nodes[t].last - t) * p];
            for k in (t..tree.nodes[t].last).rev() {
                upward_node(&tree, &tables, &mut scratch, k, t, &mut mine);
            }
            mine
        };
        let parts: Vec<Vec<Complex64>> =
            if tree.x.len() >= RAYON_MIN && rayon::current_num_threads() > 2 {
                tasks.par_iter().map(|&t| run(t)).collect()
            } else {
                crate::aero::lattice::team::share(tasks.len(), |k| run(tasks[k]))
            };
        for (&t, part) in tasks.iter().zip(&parts) {
            multi[t * p..t * p + part.len()].copy_from_slice(part);
        }
        let mut in_task = vec![false; nn];
        for &t in &tasks {
            in_task[t..tree.nodes[t].last].fill(true);
        }
        let mut scratch = Scratch::new(p);
        for k in (0..nn).rev().filter(|&k| !in_task[k]) {
            upward_node(&tree, &tables, &mut scratch, k, 0, &mut multi);
        }
        Self {
            tree,
            tasks,
            multi,
            tables,
            kernel: *kernel,
            theta: options.theta,
            cut,
            region: None,
        }
    }

    /// Prepares the field in the disc of centre `at` and `radius`: from then
    /// on [`WakeTree::add_velocities`] at targets that all lie in the disc
    /// adds the local expansion of the nodes separated from it and the
    /// direct sums of the vortices near it, instead of a traversal per
    /// target. A node serves the expansion from `1 / POINT_STRICTNESS`
    /// times the distance of the pair test, as a node serves a point (the
    /// same truncation bound, `(r_s + r_t) / d` in place of `r_s / d`).
    pub fn prepare_region(&mut self, at: (f64, f64), radius: f64) {
        let p = self.tables.p;
        let c = Complex64::new(at.0, at.1);
        let mut local = vec![ZERO; p];
        let mut near: Vec<std::ops::Range<usize>> = Vec::new();
        let mut scratch = Scratch::new(p);
        // The leaves come in tree order, so the near ones join into runs.
        self.against_disc(
            0,
            (c, radius),
            POINT_STRICTNESS,
            |s, d| {
                let ns = &self.tree.nodes[s];
                let m = self.multipole(s);
                m2l(
                    &self.tables,
                    &mut scratch,
                    m,
                    1.0 / d,
                    ns.radius,
                    radius,
                    &mut local,
                );
            },
            |s| {
                let ns = &self.tree.nodes[s];
                match near.last_mut() {
                    Some(run) if run.end == ns.start => run.end = ns.end,
                    _ => near.push(ns.start..ns.end),
                }
            },
        );
        self.region = Some(Region {
            centre: c,
            radius,
            local,
            near,
        });
    }

    /// Number of vortices.
    pub fn len(&self) -> usize {
        self.tree.x.len()
    }

    /// Always false: a tree holds at least one vortex.
    pub fn is_empty(&self) -> bool {
        false
    }

    fn multipole(&self, k: usize) -> &[Complex64] {
        let p = self.tables.p;
        &self.multi[k * p..(k + 1) * p]
    }

    fn leaf_sources(&self, node: &Node) -> Sources<'_> {
        let r = node.start..node.end;
        Sources {
            x: &self.tree.x[r.clone()],
            y: &self.tree.y[r.clone()],
            gamma: &self.tree.g[r],
        }
    }

    /// Whether nodes (or a point, radius 0) at distance `dist` with radii
    /// `rt`, `rs` are far enough apart for the expansions.
    fn separated(&self, dist: f64, rt: f64, rs: f64) -> bool {
        separated(self.theta, self.cut, dist, rt, rs)
    }

    /// Adds to `(u, v)` the velocity the vortices induce at their own
    /// positions (each excluding itself); `u`, `v` in the order of the
    /// sources the tree was built from. Independent of the thread count
    /// to the last bit.
    pub fn add_self_velocities(&self, u: &mut [f64], v: &mut [f64]) {
        let none = Sources {
            x: &[],
            y: &[],
            gamma: &[],
        };
        self.add_self_velocities_with(none, u, v);
    }

    /// [`WakeTree::add_self_velocities`], plus the velocity that `others`
    /// induce at the tree's vortices: a few vortices outside the tree
    /// (the plate's bound vortices and the vortex just shed), taken as one
    /// more node. Its multipole serves the tree's nodes separated from it,
    /// its vortices (with the cored kernel) the leaves near it, in each
    /// task's traversal. Independent of the thread count to the last bit.
    pub fn add_self_velocities_with(&self, others: Sources<'_>, u: &mut [f64], v: &mut [f64]) {
        let n = self.len();
        assert!(u.len() == n && v.len() == n);
        let cluster = Cluster::new(others, &self.tables);
        let cluster = cluster.as_ref();
        // Each task runs the dual traversal of its own subtree against the
        // whole tree and its own downward pass, writing only its points.
        let tasks = &self.tasks;
        let parts: Vec<(usize, Vec<f64>, Vec<f64>)> =
            if n >= RAYON_MIN && rayon::current_num_threads() > 2 {
                tasks
                    .par_iter()
                    .map(|&t| self.subtree(t, cluster))
                    .collect()
            } else {
                // Shared between the two threads of the step's team, each
                // taking the next task when free (their costs differ).
                crate::aero::lattice::team::share(tasks.len(), |k| self.subtree(tasks[k], cluster))
            };
        for (start, du, dv) in parts {
            for (k, (a, b)) in du.into_iter().zip(dv).enumerate() {
                let orig = self.tree.order[start + k];
                u[orig] += a;
                v[orig] += b;
            }
        }
    }

    /// Velocities at the points of the subtree `root` (tree order, from its
    /// first point), from every source of the tree: the pairs within the
    /// subtree by a symmetric traversal (each pair of nodes once, for
    /// both), then the sources outside it by a traversal of the rest, and
    /// the `cluster` of other vortices, if any.
    fn subtree(&self, root: usize, cluster: Option<&Cluster<'_>>) -> (usize, Vec<f64>, Vec<f64>) {
        let p = self.tables.p;
        let nodes = &self.tree.nodes;
        let top = &nodes[root];
        let (start, count) = (top.start, top.len());
        let mut local = vec![ZERO; (top.last - root) * p];
        let (mut su, mut sv) = (vec![0.0; count], vec![0.0; count]);
        let mut scratch = Scratch::new(p);
        // Direct pairs within the subtree, unscaled (times 2 pi).
        let (pu, pv) = self.within_subtree(root, &mut scratch, &mut local);
        for k in 0..count {
            su[k] += pu[k] / (2.0 * PI);
            sv[k] += pv[k] / (2.0 * PI);
        }
        // The sources outside the subtree: its own nodes are skipped, and
        // its ancestors, which hold some of its points, are never
        // separated from it (they are split).
        let inside = root..top.last;
        let mut stack = vec![(root, 0usize)];
        while let Some((t, s)) = stack.pop() {
            if inside.contains(&s) {
                continue;
            }
            let (nt, ns) = (&nodes[t], &nodes[s]);
            let d = centre(nt) - centre(ns);
            if self.separated(distance(d), nt.radius, ns.radius) {
                self.m2l_into(&mut scratch, (t, s, 1.0 / d), root, &mut local);
                continue;
            }
            match (nt.is_leaf(), ns.is_leaf()) {
                (true, true) => {
                    let r = nt.start..nt.end;
                    let o = nt.start - start..nt.end - start;
                    self.kernel.add_over_targets_serial(
                        &self.tree.x[r.clone()],
                        &self.tree.y[r],
                        self.leaf_sources(ns),
                        &mut su[o.clone()],
                        &mut sv[o],
                    );
                }
                _ => refine(nodes, t, s, &mut stack),
            }
        }
        if let Some(c) = cluster {
            // Each node and each leaf's points are reached once, so the
            // order of the visits does not matter.
            self.against_disc(
                root,
                (c.centre, c.radius),
                1.0,
                |t, d| {
                    let (nt, off) = (&nodes[t], (t - root) * p);
                    let b = &mut local[off..off + p];
                    m2l(
                        &self.tables,
                        &mut scratch,
                        &c.multi,
                        -1.0 / d,
                        c.radius,
                        nt.radius,
                        b,
                    );
                },
                |t| {
                    let nt = &nodes[t];
                    let (r, o) = (nt.start..nt.end, nt.start - start..nt.end - start);
                    let (x, y) = (&self.tree.x[r.clone()], &self.tree.y[r]);
                    let (u, v) = (&mut su[o.clone()], &mut sv[o]);
                    self.kernel.add_over_targets_serial(x, y, c.sources, u, v);
                },
            );
        }
        // Downward pass, parents before children (preorder).
        self.downward(root, &mut scratch, &mut local, &mut su, &mut sv);
        (start, su, sv)
    }

    /// The nodes of the subtree `root` against the disc of centre `c` and
    /// radius `r`, in tree order: `far(k, d)`, with `d = c - c_k`, for each
    /// node separated from the disc (the distance of the pair test scaled by
    /// `strictness`, at most 1), and `near(k)` for each leaf that is not.
    fn against_disc(
        &self,
        root: usize,
        (c, r): (Complex64, f64),
        strictness: f64,
        mut far: impl FnMut(usize, Complex64),
        mut near: impl FnMut(usize),
    ) {
        let nodes = &self.tree.nodes;
        let mut stack = vec![root];
        while let Some(k) = stack.pop() {
            let node = &nodes[k];
            let d = c - centre(node);
            if self.separated(strictness * distance(d), r, node.radius) {
                far(k, d);
            } else if node.is_leaf() {
                near(k);
            } else {
                // Last child first, so that they come out in order.
                stack.extend(node.children().iter().rev());
            }
        }
    }

    /// The multipole of node `s` into the local expansion of node `t`
    /// (`inv = 1 / (c_t - c_s)`), in `local`, which holds the expansions of
    /// the nodes from `root` on.
    fn m2l_into(
        &self,
        scratch: &mut Scratch,
        (t, s, inv): (usize, usize, Complex64),
        root: usize,
        local: &mut [Complex64],
    ) {
        let p = self.tables.p;
        let (nt, ns) = (&self.tree.nodes[t], &self.tree.nodes[s]);
        let off = (t - root) * p;
        m2l(
            &self.tables,
            scratch,
            self.multipole(s),
            inv,
            ns.radius,
            nt.radius,
            &mut local[off..off + p],
        );
    }

    /// Adds to `(u, v)` the velocity the vortices induce at the points
    /// `(tx, ty)` (a vortex coincident with a point contributes nothing).
    pub fn add_velocities(&self, tx: &[f64], ty: &[f64], u: &mut [f64], v: &mut [f64]) {
        if let Some(region) = self.region.as_ref().filter(|r| r.holds(tx, ty)) {
            let f = |tx: &[f64], ty: &[f64], u: &mut [f64], v: &mut [f64]| {
                self.add_region_velocities(region, tx, ty, u, v);
            };
            if tx.len() >= 2 {
                crate::aero::lattice::kernel::halves(tx, ty, u, v, f);
            } else {
                f(tx, ty, u, v);
            }
            return;
        }
        let f = |x, y| self.velocity_at(x, y);
        if tx.len() >= 4096 {
            add_per_target(tx, ty, u, v, true, 64, f);
        } else if tx.len() >= 2 {
            crate::aero::lattice::kernel::halves(tx, ty, u, v, |tx, ty, u, v| {
                add_per_target(tx, ty, u, v, false, 64, f);
            });
        } else {
            add_per_target(tx, ty, u, v, false, 64, f);
        }
    }

    /// [`WakeTree::add_velocities`] at targets in the prepared `region`:
    /// the direct sums of its near runs, then its local expansion.
    fn add_region_velocities(
        &self,
        region: &Region,
        tx: &[f64],
        ty: &[f64],
        u: &mut [f64],
        v: &mut [f64],
    ) {
        let (x, y, g) = (&self.tree.x, &self.tree.y, &self.tree.g);
        for i in 0..tx.len() {
            for run in &region.near {
                let sources = Sources {
                    x: &x[run.clone()],
                    y: &y[run.clone()],
                    gamma: &g[run.clone()],
                };
                let (du, dv) = self.kernel.velocity_at(tx[i], ty[i], sources);
                u[i] += du;
                v[i] += dv;
            }
        }
        l2p(&region.local, tx, ty, region.centre, region.radius, u, v);
    }

    /// Velocity at one point: expansions of the separated nodes, direct
    /// sums over the leaves nearby.
    fn velocity_at(&self, x: f64, y: f64) -> (f64, f64) {
        let z = Complex64::new(x, y);
        let (mut u, mut v) = (0.0, 0.0);
        let mut far = ZERO;
        // Separated nodes wait in groups of four, whose expansions are
        // summed together (independent Horner chains) and then added to
        // `far` in the order the traversal met them.
        let mut pending = Pending::default();
        let mut stack = vec![0usize];
        while let Some(s) = stack.pop() {
            let ns = &self.tree.nodes[s];
            let d = z - centre(ns);
            if self.separated(POINT_STRICTNESS * distance(d), 0.0, ns.radius) {
                pending.push(self.multipole(s), ns.radius, 1.0 / d, &mut far);
            } else if ns.is_leaf() {
                let (du, dv) = self.kernel.velocity_at(x, y, self.leaf_sources(ns));
                u += du;
                v += dv;
            } else {
                stack.extend(ns.children());
            }
        }
        pending.flush(&mut far);
        let (du, dv) = velocity(far);
        (u + du, v + dv)
    }
}

impl Region {
    /// Whether every target lies in the disc.
    fn holds(&self, tx: &[f64], ty: &[f64]) -> bool {
        tx.iter()
            .zip(ty)
            .all(|(&x, &y)| distance(Complex64::new(x, y) - self.centre) <= self.radius)
    }
}

/// A few vortices outside the tree as one node: their multipole about
/// the centre of their bounding box, and the vortices themselves.
struct Cluster<'a> {
    sources: Sources<'a>,
    centre: Complex64,
    radius: f64,
    multi: Vec<Complex64>,
}

impl<'a> Cluster<'a> {
    /// The node of `sources` (`None` if there are none).
    fn new(sources: Sources<'a>, tables: &Tables) -> Option<Self> {
        let (x, y, g) = (sources.x, sources.y, sources.gamma);
        assert!(y.len() == x.len() && g.len() == x.len());
        if x.is_empty() {
            return None;
        }
        let (cx, cy, radius) = tree::enclosing(x, y);
        let centre = Complex64::new(cx, cy);
        let mut multi = vec![ZERO; tables.p];
        p2m(x, y, g, centre, radius, &mut multi);
        Some(Self {
            sources,
            centre,
            radius,
            multi,
        })
    }
}

/// A node waiting for its multipole-to-point sum: its multipole, its
/// radius and `1 / (z - c)`.
type PointTerm<'a> = (&'a [Complex64], f64, Complex64);

/// Multipole-to-point evaluations waiting to be summed four at a time.
struct Pending<'a> {
    nodes: [PointTerm<'a>; 4],
    count: usize,
}

impl Default for Pending<'_> {
    fn default() -> Self {
        Self {
            nodes: [(&[], 0.0, ZERO); 4],
            count: 0,
        }
    }
}

impl<'a> Pending<'a> {
    /// Adds a node; with four waiting, sums them into `far`.
    fn push(&mut self, a: &'a [Complex64], r: f64, inv: Complex64, far: &mut Complex64) {
        self.nodes[self.count] = (a, r, inv);
        self.count += 1;
        if self.count == 4 {
            self.flush(far);
        }
    }

    /// Sums the waiting nodes into `far`, in the order they came.
    fn flush(&mut self, far: &mut Complex64) {
        if self.count == 4 {
            for f in m2p4(self.nodes) {
                *far += f;
            }
        } else {
            for &(a, r, inv) in &self.nodes[..self.count] {
                *far += m2p(a, r, inv);
            }
        }
        self.count = 0;
    }
}

/// Whether nodes (or a point, radius 0) at distance `dist` with radii
/// `rt`, `rs` are far enough apart for the expansions, with the separation
/// parameter `theta` and the kernel's cut-off `cut`.
fn separated(theta: f64, cut: f64, dist: f64, rt: f64, rs: f64) -> bool {
    dist * theta > rt + rs && dist - rt - rs > cut
}

/// The direct pairs of the self-induction on `tree` (ordered pairs, each
/// vortex with every vortex of the leaves it meets, itself included):
/// counted by the evaluation's dual traversal, without its arithmetic.
fn direct_pairs(tree: &Tree, theta: f64, cut: f64) -> usize {
    let nodes = &tree.nodes;
    let mut count = 0;
    let mut stack = vec![(0usize, 0usize)];
    while let Some((a, b)) = stack.pop() {
        let (na, nb) = (&nodes[a], &nodes[b]);
        if a == b {
            if na.is_leaf() {
                count += na.len() * na.len();
            } else {
                let children = na.children();
                for (i, &c) in children.iter().enumerate() {
                    stack.extend(children[i..].iter().map(|&d| (c, d)));
                }
            }
            continue;
        }
        let d = distance(centre(na) - centre(nb));
        if separated(theta, cut, d, na.radius, nb.radius) {
            continue;
        }
        if na.is_leaf() && nb.is_leaf() {
            count += 2 * na.len() * nb.len();
        } else {
            refine(nodes, a, b, &mut stack);
        }
    }
    count
}

/// Pushes the pairs that refine the pair of nodes `(a, b)`, which are
/// neither separated nor both leaves: the larger node's children (a
/// leaf's partner's, if one is a leaf) with the other node.
fn refine(nodes: &[Node], a: usize, b: usize, stack: &mut Vec<(usize, usize)>) {
    let (na, nb) = (&nodes[a], &nodes[b]);
    if !na.is_leaf() && (nb.is_leaf() || na.radius >= nb.radius) {
        stack.extend(na.children().iter().map(|&c| (c, b)));
    } else {
        stack.extend(nb.children().iter().map(|&c| (a, c)));
    }
}

/// Trees from this many vortices run their tasks on rayon's pool when it
/// has more than two threads; otherwise on the two threads of the step's team
/// ([`crate::aero::lattice::team`]). Measured on two cores: rayon's wake-up made a
/// step at 4000 vortices 1.3 times slower than one thread, and at 32000
/// it gained nothing, where the team gains 1.5.
const RAYON_MIN: usize = 16_384;

/// Subtrees that partition the points, of at most `max(n / 64, 512)`
/// points each (or leaves), in node order (512: fewer pairs across tasks,
/// which are computed from both sides; the 2000-step run's median 5 %
/// faster than with 256), and at most `n / 4`, so that there are at least
/// four to share (with two, one thread waited for the other's: 14-26 ms
/// of the 2000-step run, 4-9 ms with four).
fn partition_tasks(tree: &Tree) -> Vec<usize> {
    let chunk = (tree.x.len() / 64).max(512).min(tree.x.len() / 4);
    let mut tasks = Vec::new();
    let mut stack = vec![0usize];
    while let Some(k) = stack.pop() {
        let node = &tree.nodes[k];
        if node.len() > chunk && !node.is_leaf() {
            stack.extend(node.children());
        } else {
            tasks.push(k);
        }
    }
    tasks.sort_unstable();
    tasks
}

/// The multipole of node `k` into `slice`, which holds the expansions of
/// nodes `base..` (its children's among them, already computed).
fn upward_node(
    tree: &Tree,
    tables: &Tables,
    scratch: &mut Scratch,
    k: usize,
    base: usize,
    slice: &mut [Complex64],
) {
    let p = tables.p;
    let node = &tree.nodes[k];
    let (head, rest) = slice.split_at_mut((k + 1 - base) * p);
    let a = &mut head[(k - base) * p..];
    if node.is_leaf() {
        let r = node.start..node.end;
        p2m(
            &tree.x[r.clone()],
            &tree.y[r.clone()],
            &tree.g[r],
            centre(node),
            node.radius,
            a,
        );
    } else {
        for &c in node.children() {
            let child = &tree.nodes[c];
            let off = (c - k - 1) * p;
            m2m(
                tables,
                scratch,
                &rest[off..off + p],
                child.radius / node.radius,
                (centre(child) - centre(node)) / node.radius,
                a,
            );
        }
    }
}

/// `|d|` (a square root, not `hypot`: no overflow is possible at the
/// scale of a wake, and it is several times cheaper).
fn distance(d: Complex64) -> f64 {
    (d.re * d.re + d.im * d.im).sqrt()
}

fn centre(node: &Node) -> Complex64 {
    Complex64::new(node.cx, node.cy)
}

/// `(u, v)` from `f = sum G / (z - z_j)`: `u - i v = (i / 2 pi) f`.
pub(super) fn velocity(f: Complex64) -> (f64, f64) {
    let uv = Complex64::i() * f / (2.0 * PI);
    (uv.re, -uv.im)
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
    if x.is_empty() {
        return;
    }
    WakeTree::new(kernel, Sources { x, y, gamma }, options).add_self_velocities(u, v);
}

#[cfg(test)]
mod tests;
