//! The connected parts that a few removed edges leave, and those that one
//! more removed edge would split off: the sides of the bridges of G minus
//! the removed edges (one depth-first search). Each is found with its
//! boundary in G, the edges joining it to the rest. This serves the cut
//! bound on the index c (paper Sec. 3's c; docs/MODEL.md, "Upper
//! bound"): every connected set joined to the rest by t edges is a side
//! of a bridge of G minus t - 1 of those edges, so the removed sets of up
//! to t - 1 edges find every connected set with a boundary of at most t.

use super::flow::incidence;

/// Marks an agent the search has not reached.
const UNSEEN: usize = usize::MAX;

/// The adjacency of a simple graph (0..n, edges) and the scratch space of
/// its searches; one per thread.
#[derive(Clone, Debug)]
pub struct BridgeSides {
    edges: Vec<(usize, usize)>,
    /// (neighbour, edge) pairs of each agent.
    adjacency: Vec<Vec<(usize, usize)>>,
    removed: Vec<bool>,
    /// Depth-first order of each agent, [`UNSEEN`] before the search.
    order: Vec<usize>,
    /// The least order reachable from an agent's subtree by one edge
    /// outside the search tree.
    low: Vec<usize>,
    /// Agents in each agent's subtree.
    subtree: Vec<usize>,
    /// The root of each agent's component, [`UNSEEN`] before the search.
    root: Vec<usize>,
    /// The tree edge into each agent, [`UNSEEN`] at a root.
    parent_edge: Vec<usize>,
    /// Removed edges leaving each component (indexed by its root).
    crossing: Vec<usize>,
    stack: Vec<(usize, usize)>,
    bridges: Vec<usize>,
}

impl BridgeSides {
    /// The searches of the simple graph (0..n, `edges`).
    #[must_use]
    pub fn new(n: usize, edges: &[(usize, usize)]) -> Self {
        BridgeSides {
            edges: edges.to_vec(),
            adjacency: incidence(n, edges),
            removed: vec![false; edges.len()],
            order: vec![UNSEEN; n],
            low: vec![0; n],
            subtree: vec![0; n],
            root: vec![0; n],
            parent_edge: vec![UNSEEN; n],
            crossing: vec![0; n],
            stack: Vec::new(),
            bridges: Vec::new(),
        }
    }

    /// Calls `found(size, boundary)` for every component of G minus the
    /// edges `removed` (distinct edge indices) that some removed edge
    /// leaves, and for both sides of every bridge of G minus `removed`:
    /// `size` agents joined to the rest of G by `boundary` edges (the
    /// bridge and the removed edges with one end inside).
    pub fn visit(&mut self, removed: &[usize], mut found: impl FnMut(usize, usize)) {
        let n = self.order.len();
        for &e in removed {
            self.removed[e] = true;
        }
        self.order.fill(UNSEEN);
        self.root.fill(UNSEEN);
        self.crossing.fill(0);
        let mut time = 0;
        for start in 0..n {
            if self.order[start] != UNSEEN {
                continue;
            }
            self.bridges.clear();
            self.enter(start, start, UNSEEN, &mut time);
            while let Some(&mut (v, ref mut next)) = self.stack.last_mut() {
                if let Some(&(w, e)) = self.adjacency[v].get(*next) {
                    *next += 1;
                    if self.removed[e] || e == self.parent_edge[v] {
                        continue;
                    }
                    if self.order[w] == UNSEEN {
                        self.enter(w, start, e, &mut time);
                    } else {
                        self.low[v] = self.low[v].min(self.order[w]);
                    }
                } else {
                    self.stack.pop();
                    if let Some(&(parent, _)) = self.stack.last() {
                        self.low[parent] = self.low[parent].min(self.low[v]);
                        self.subtree[parent] += self.subtree[v];
                        if self.low[v] > self.order[parent] {
                            self.bridges.push(v);
                        }
                    }
                }
            }
            let whole = self.subtree[start];
            for &child in &self.bridges {
                // The child's subtree is a run of depth-first orders.
                let (first, size) = (self.order[child], self.subtree[child]);
                let inside = |x: usize| (first..first + size).contains(&self.order[x]);
                let outside = |x: usize| self.root[x] == start && !inside(x);
                let (mut below, mut above) = (1, 1);
                for &e in removed {
                    let (a, b) = self.edges[e];
                    below += usize::from(inside(a) != inside(b));
                    above += usize::from(outside(a) != outside(b));
                }
                found(size, below);
                found(whole - size, above);
            }
        }
        for &e in removed {
            let (a, b) = self.edges[e];
            let (ra, rb) = (self.root[a], self.root[b]);
            if ra != rb {
                self.crossing[ra] += 1;
                self.crossing[rb] += 1;
            }
            self.removed[e] = false;
        }
        for start in 0..n {
            if self.root[start] == start && self.crossing[start] > 0 {
                found(self.subtree[start], self.crossing[start]);
            }
        }
    }

    /// Starts the search at `v`, reached by tree edge `edge` in the
    /// component rooted at `root`.
    fn enter(&mut self, v: usize, root: usize, edge: usize, time: &mut usize) {
        self.order[v] = *time;
        self.low[v] = *time;
        *time += 1;
        self.subtree[v] = 1;
        self.root[v] = root;
        self.parent_edge[v] = edge;
        self.stack.push((v, 0));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bits::{Bits, Subsets};
    use crate::graph::Groups;
    use crate::rng::SplitMix64;

    /// Every connected set of agents of a small graph other than all of
    /// them, with its boundary, by walking all agent subsets.
    fn connected_sets(n: usize, edges: &[(usize, usize)]) -> Vec<(u32, usize)> {
        let mut out = Vec::new();
        for set in 1u32..(1 << n) - 1 {
            let inside = |v: usize| set >> v & 1 == 1;
            let induced =
                (0..edges.len()).filter(|&e| inside(edges[e].0) && inside(edges[e].1)).fold(0u64, |m, e| m | 1 << e);
            let groups = Groups::of(n, edges, induced);
            let first = groups.label(set.trailing_zeros() as usize);
            if (0..n).filter(|&v| inside(v)).all(|v| groups.label(v) == first) {
                out.push((set, edges.iter().filter(|&&(a, b)| inside(a) != inside(b)).count()));
            }
        }
        out
    }

    /// On seeded random graphs of up to 9 agents: every (size, boundary)
    /// reported is that of a real connected set, and walking the removed
    /// sets of up to t - 1 edges reports, for every size, a boundary at
    /// most the least over connected sets whose boundary is at most t.
    #[test]
    fn removed_sets_of_t_minus_one_edges_find_every_boundary_of_t() {
        let mut rng = SplitMix64::new(0x0b71_d9e5);
        for case in 0..60 {
            let n = 3 + rng.index(7);
            let mut edges = Vec::new();
            for a in 0..n {
                for b in a + 1..n {
                    if rng.chance(0.4) {
                        edges.push((a, b));
                    }
                }
            }
            let sets = connected_sets(n, &edges);
            let mut search = BridgeSides::new(n, &edges);
            let depth = 2.min(edges.len());
            let mut least = vec![usize::MAX; n + 1];
            let all: u64 = u64::full(edges.len());
            for t in 0..=depth {
                for removed in Subsets::new(all, u32::try_from(t).unwrap()) {
                    let removed: Vec<usize> = removed.edges().collect();
                    search.visit(&removed, |size, boundary| {
                        assert!(
                            sets.iter().any(|&(set, b)| set.count_ones() as usize == size && b == boundary),
                            "case {case}: no connected set of {size} agents with boundary {boundary}"
                        );
                        least[size] = least[size].min(boundary);
                    });
                }
            }
            for &(set, boundary) in &sets {
                // (A disconnected graph's components have no boundary:
                // rhgame's networks are connected.)
                if (1..=depth + 1).contains(&boundary) {
                    let size = set.count_ones() as usize;
                    assert!(least[size] <= boundary, "case {case}: size {size}, boundary {boundary} missed");
                }
            }
        }
    }
}
