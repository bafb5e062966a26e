//! The adaptive tree of the multipole method: every node holds a
//! contiguous run of the (reordered) points and is shrunk to their
//! bounding box; it splits at the box's centre into quadrants, or into
//! halves along the long side when the box is more than twice as long as
//! it is wide (a thin wake sheet then gives a binary tree along its
//! length rather than half-empty quadrants). Nodes are stored in preorder,
//! so a subtree is the contiguous range `k..last`. Within a node the points
//! keep their original order, and the tree of a mirror image (`y -> -y`,
//! circulations negated) is the mirror image of the tree.

/// One node of the tree.
#[derive(Debug, Clone)]
pub(super) struct Node {
    /// Centre of the expansions: the middle of the points' bounding box.
    pub cx: f64,
    /// Centre, ordinate.
    pub cy: f64,
    /// Largest distance of a point from the centre (positive).
    pub radius: f64,
    /// First point (tree order).
    pub start: usize,
    /// One past the last point.
    pub end: usize,
    children: [usize; 4],
    n_children: usize,
    /// One past the last node of the subtree (preorder).
    pub last: usize,
}

impl Node {
    /// Child nodes (none for a leaf).
    pub fn children(&self) -> &[usize] {
        &self.children[..self.n_children]
    }

    /// Whether the node has no children.
    pub fn is_leaf(&self) -> bool {
        self.n_children == 0
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.end - self.start
    }
}

/// The tree and the points in tree order.
#[derive(Debug, Clone)]
pub(super) struct Tree {
    /// Nodes in preorder; node 0 is the root.
    pub nodes: Vec<Node>,
    /// Original index of the point at each tree position.
    pub order: Vec<usize>,
    /// Abscissae in tree order.
    pub x: Vec<f64>,
    /// Ordinates in tree order.
    pub y: Vec<f64>,
    /// Circulations in tree order.
    pub g: Vec<f64>,
}

/// Bounding box `(lo_x, hi_x, lo_y, hi_y)`.
type Bbox = (f64, f64, f64, f64);

const EMPTY: Bbox = (
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::INFINITY,
    f64::NEG_INFINITY,
);

fn grow(b: &mut Bbox, x: f64, y: f64) {
    b.0 = b.0.min(x);
    b.1 = b.1.max(x);
    b.2 = b.2.min(y);
    b.3 = b.3.max(y);
}

/// A point, its circulation and its original index, moved as one while
/// partitioning.
#[derive(Clone, Copy)]
struct Point {
    x: f64,
    y: f64,
    g: f64,
    index: usize,
}

/// Builds the tree on a copy of the points, reordered in place.
struct Builder {
    pts: Vec<Point>,
    scratch: Vec<Point>,
    nodes: Vec<Node>,
    leaf: usize,
    tiny: f64,
}

impl Builder {
    /// Moves the points of `start..end` below `at` (in x, or in y) to the
    /// front, keeping the order within each part (stable); returns the
    /// split and the two parts' bounding boxes.
    fn split(&mut self, start: usize, end: usize, in_x: bool, at: f64) -> (usize, Bbox, Bbox) {
        let (mut lo, mut hi) = (EMPTY, EMPTY);
        self.scratch.clear();
        let mut first = start;
        for i in start..end {
            let q = self.pts[i];
            if (if in_x { q.x } else { q.y }) < at {
                grow(&mut lo, q.x, q.y);
                self.pts[first] = q;
                first += 1;
            } else {
                grow(&mut hi, q.x, q.y);
                self.scratch.push(q);
            }
        }
        self.pts[first..end].copy_from_slice(&self.scratch);
        (first, lo, hi)
    }

    /// `sum g (y - cy)` over `a..b`, in order: unchanged by the mirror
    /// image `y -> -y, g -> -g`, to the last bit.
    fn vertical_moment(&self, a: usize, b: usize, cy: f64) -> f64 {
        self.pts[a..b].iter().map(|q| q.g * (q.y - cy)).sum()
    }

    fn node(&mut self, start: usize, end: usize, b: Bbox, depth: usize) -> usize {
        let (cx, cy) = (0.5 * (b.0 + b.1), 0.5 * (b.2 + b.3));
        let (wx, wy) = (b.1 - b.0, b.3 - b.2);
        let k = self.nodes.len();
        self.nodes.push(Node {
            cx,
            cy,
            // Half the diagonal of the bounding box bounds every point's distance.
            radius: half_diagonal(wx, wy).max(self.tiny),
            start,
            end,
            children: [0; 4],
            n_children: 0,
            last: 0,
        });
        if end - start > self.leaf && wx.max(wy) > self.tiny && depth < 200 {
            let (split_x, split_y) = (wx > 0.5 * wy, wy > 0.5 * wx);
            let mut halves = [(start, end, b), (end, end, EMPTY)];
            if split_x {
                let (mid, lo, hi) = self.split(start, end, true, cx);
                halves = [(start, mid, lo), (mid, end, hi)];
            }
            let mut parts = Vec::with_capacity(4);
            for (a, e, hb) in halves {
                if split_y && e > a {
                    let (mid, lo, hi) = self.split(a, e, false, cy);
                    // Order the two by a key the mirror image keeps, so that
                    // mirrored wakes give mirrored trees and the same
                    // sums in the same order (exact mirror symmetry).
                    if self.vertical_moment(mid, e, cy) < self.vertical_moment(a, mid, cy) {
                        self.pts[a..e].rotate_left(mid - a);
                        let top = a + (e - mid);
                        parts.extend([(a, top, hi), (top, e, lo)]);
                    } else {
                        parts.extend([(a, mid, lo), (mid, e, hi)]);
                    }
                } else {
                    parts.push((a, e, hb));
                }
            }
            for (a, e, pb) in parts {
                if e > a {
                    let child = self.node(a, e, pb, depth + 1);
                    let n = &mut self.nodes[k];
                    n.children[n.n_children] = child;
                    n.n_children += 1;
                }
            }
        }
        self.nodes[k].last = self.nodes.len();
        k
    }
}

/// The bounding box of all the points (at least one; `x`, `y`, `g` of one
/// length) and the smallest radius a node is given: a 1e-12 fraction of
/// the box's size.
fn root_box(x: &[f64], y: &[f64], g: &[f64]) -> (Bbox, f64) {
    let n = x.len();
    assert!(n > 0 && y.len() == n && g.len() == n);
    let mut root = EMPTY;
    for i in 0..n {
        grow(&mut root, x[i], y[i]);
    }
    let tiny = 1e-12 * (root.1 - root.0).max(root.3 - root.2) + f64::MIN_POSITIVE;
    (root, tiny)
}

/// Builds the tree of the points `(x, y)` with circulations `g`, leaves of
/// at most `leaf` points (more only where points coincide).
pub(super) fn build(x: &[f64], y: &[f64], g: &[f64], leaf: usize) -> Tree {
    let n = x.len();
    let (root, tiny) = root_box(x, y, g);
    let mut b = Builder {
        pts: (0..n)
            .map(|i| Point {
                x: x[i],
                y: y[i],
                g: g[i],
                index: i,
            })
            .collect(),
        scratch: Vec::with_capacity(n),
        nodes: Vec::new(),
        leaf: leaf.max(1),
        tiny,
    };
    b.node(0, n, root, 0);
    Tree {
        nodes: b.nodes,
        order: b.pts.iter().map(|q| q.index).collect(),
        x: b.pts.iter().map(|q| q.x).collect(),
        y: b.pts.iter().map(|q| q.y).collect(),
        g: b.pts.iter().map(|q| q.g).collect(),
    }
}

/// Builds the tree of the points `(x, y)` with circulations `g` in their
/// given order: every node holds a run of consecutive points and splits it
/// in two halves, down to leaves of at most `leaf` points. For points
/// along a curve in order (a wake, oldest vortex first) the runs are
/// compact pieces of it; the boxes are found bottom-up (the leaves' from
/// their points, a parent's from its children's), with no sorting, and
/// the tree's shape depends only on the number of points.
pub(super) fn build_in_sequence(x: &[f64], y: &[f64], g: &[f64], leaf: usize) -> Tree {
    let n = x.len();
    let (_, tiny) = root_box(x, y, g);
    let mut nodes = Vec::with_capacity(2 * n.div_ceil(leaf.max(1)));
    sequence_node(x, y, 0, n, leaf.max(1), tiny, &mut nodes);
    Tree {
        nodes,
        order: (0..n).collect(),
        x: x.to_vec(),
        y: y.to_vec(),
        g: g.to_vec(),
    }
}

/// The node of the points `start..end` and, below it, its subtree
/// (preorder); returns the node and its points' bounding box (a leaf's
/// from its points, a parent's from its children's).
fn sequence_node(
    x: &[f64],
    y: &[f64],
    start: usize,
    end: usize,
    leaf: usize,
    tiny: f64,
    nodes: &mut Vec<Node>,
) -> (usize, Bbox) {
    let k = nodes.len();
    nodes.push(Node {
        cx: 0.0,
        cy: 0.0,
        radius: 0.0,
        start,
        end,
        children: [0; 4],
        n_children: 0,
        last: 0,
    });
    let mut b = EMPTY;
    if end - start > leaf {
        let mid = start + (end - start) / 2;
        for (a, e) in [(start, mid), (mid, end)] {
            let (child, cb) = sequence_node(x, y, a, e, leaf, tiny, nodes);
            b = (b.0.min(cb.0), b.1.max(cb.1), b.2.min(cb.2), b.3.max(cb.3));
            let node = &mut nodes[k];
            node.children[node.n_children] = child;
            node.n_children += 1;
        }
    } else {
        for i in start..end {
            grow(&mut b, x[i], y[i]);
        }
    }
    let (wx, wy) = (b.1 - b.0, b.3 - b.2);
    let last = nodes.len();
    let node = &mut nodes[k];
    node.cx = 0.5 * (b.0 + b.1);
    node.cy = 0.5 * (b.2 + b.3);
    node.radius = half_diagonal(wx, wy).max(tiny);
    node.last = last;
    (k, b)
}

/// The centre of the bounding box of the points `(x, y)` (at least one)
/// and its half-diagonal (at least the smallest radius a node is given):
/// the centre and radius of a node that holds them.
pub(super) fn enclosing(x: &[f64], y: &[f64]) -> (f64, f64, f64) {
    let (b, tiny) = root_box(x, y, x);
    let (wx, wy) = (b.1 - b.0, b.3 - b.2);
    (
        0.5 * (b.0 + b.1),
        0.5 * (b.2 + b.3),
        half_diagonal(wx, wy).max(tiny),
    )
}

/// Half the diagonal of a `wx` by `wy` box: it bounds every point's
/// distance from the box's centre.
fn half_diagonal(wx: f64, wy: f64) -> f64 {
    0.5 * (wx * wx + wy * wy).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nodes_partition_their_points_and_bound_them() {
        let n = 2000;
        let x: Vec<f64> = (0..n)
            .map(|i| (i as f64 * 0.37).sin() * 50.0 + i as f64)
            .collect();
        let y: Vec<f64> = (0..n).map(|i| (i as f64 * 0.05).cos()).collect();
        let g = vec![1.0; n];
        for t in [build(&x, &y, &g, 16), build_in_sequence(&x, &y, &g, 16)] {
            check_partition(&t, 16);
        }
    }

    /// Every node holds a contiguous run of the points, bounds them, and
    /// its children partition it, in preorder.
    fn check_partition(t: &Tree, leaf: usize) {
        let mut seen = t.order.clone();
        seen.sort_unstable();
        assert!(seen.iter().enumerate().all(|(i, &j)| i == j));
        for (k, node) in t.nodes.iter().enumerate() {
            assert!(node.last > k && node.last <= t.nodes.len());
            for j in node.start..node.end {
                let d = (t.x[j] - node.cx).hypot(t.y[j] - node.cy);
                assert!(d <= node.radius * (1.0 + 1e-12));
            }
            if node.is_leaf() {
                assert!(node.len() <= leaf);
                assert_eq!(node.last, k + 1);
            } else {
                let mut at = node.start;
                let mut next = k + 1;
                for &c in node.children() {
                    assert_eq!(c, next);
                    assert_eq!(t.nodes[c].start, at);
                    at = t.nodes[c].end;
                    next = t.nodes[c].last;
                }
                assert_eq!(at, node.end);
                assert_eq!(next, node.last);
            }
        }
    }

    #[test]
    fn coincident_points_make_one_leaf() {
        let t = build(&[1.0; 50], &[2.0; 50], &[1.0; 50], 8);
        assert_eq!(t.nodes.len(), 1);
        assert!(t.nodes[0].radius > 0.0);
    }
}
