//! The two passes of one self-induction task that stay inside its subtree:
//! the pairs and M2L within it, and the downward pass.

use super::expansions::{Scratch, l2l, l2p};
use super::{WakeTree, ZERO, centre, distance, refine};
use num_complex::Complex64;

impl WakeTree {
    /// The direct pairs within the subtree `root` (both ways, unscaled:
    /// times `2 pi`), its separated node pairs' M2L into `local`.
    pub(super) fn within_subtree(
        &self,
        root: usize,
        scratch: &mut Scratch,
        local: &mut [Complex64],
    ) -> (Vec<f64>, Vec<f64>) {
        let nodes = &self.tree.nodes;
        let top = &nodes[root];
        let (start, count) = (top.start, top.len());
        let (mut pu, mut pv) = (vec![0.0; count], vec![0.0; count]);
        let mut stack = vec![(root, root)];
        while let Some((a, b)) = stack.pop() {
            let (na, nb) = (&nodes[a], &nodes[b]);
            if a == b {
                if na.is_leaf() {
                    let o = na.start - start..na.end - start;
                    self.kernel.add_pairs_within(
                        self.leaf_sources(na),
                        &mut pu[o.clone()],
                        &mut pv[o],
                    );
                } else {
                    let children = na.children();
                    for (i, &c) in children.iter().enumerate() {
                        stack.extend(children[i..].iter().map(|&d| (c, d)));
                    }
                }
                continue;
            }
            let d = centre(na) - centre(nb);
            if self.separated(distance(d), na.radius, nb.radius) {
                let inv = 1.0 / d;
                self.m2l_into(scratch, (a, b, inv), root, local);
                self.m2l_into(scratch, (b, a, -inv), root, local);
                continue;
            }
            match (na.is_leaf(), nb.is_leaf()) {
                (true, true) => {
                    // Disjoint leaves in preorder: a's points come first or last.
                    let (first, second) = if na.start < nb.start {
                        (na, nb)
                    } else {
                        (nb, na)
                    };
                    let (u0, u1) = pu.split_at_mut(second.start - start);
                    let (v0, v1) = pv.split_at_mut(second.start - start);
                    let o = first.start - start..first.end - start;
                    let m = second.len();
                    self.kernel.add_pairs_between(
                        self.leaf_sources(first),
                        self.leaf_sources(second),
                        (&mut u0[o.clone()], &mut v0[o]),
                        (&mut u1[..m], &mut v1[..m]),
                    );
                }
                _ => refine(nodes, a, b, &mut stack),
            }
        }
        (pu, pv)
    }

    /// The downward pass of the subtree `root`, parents before children
    /// (preorder): L2L into the children, L2P at the leaves into `su`, `sv`.
    pub(super) fn downward(
        &self,
        root: usize,
        scratch: &mut Scratch,
        local: &mut [Complex64],
        su: &mut [f64],
        sv: &mut [f64],
    ) {
        let p = self.tables.p;
        let nodes = &self.tree.nodes;
        let top = &nodes[root];
        let start = top.start;
        let mut parent = vec![ZERO; p];
        for k in root..top.last {
            let node = &nodes[k];
            let off = (k - root) * p;
            if node.is_leaf() {
                let r = node.start..node.end;
                let o = node.start - start..node.end - start;
                l2p(
                    &local[off..off + p],
                    &self.tree.x[r.clone()],
                    &self.tree.y[r],
                    centre(node),
                    node.radius,
                    &mut su[o.clone()],
                    &mut sv[o],
                );
            } else {
                parent.copy_from_slice(&local[off..off + p]);
                for &c in node.children() {
                    let child = &nodes[c];
                    let co = (c - root) * p;
                    l2l(
                        &self.tables,
                        scratch,
                        &parent,
                        child.radius / node.radius,
                        (centre(child) - centre(node)) / node.radius,
                        &mut local[co..co + p],
                    );
                }
            }
        }
    }
}
