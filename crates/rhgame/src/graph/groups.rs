//! The groups (connected components) of a subgraph, from which the
//! agent-group index c of Sec. 3 (eq. (5)) and the link clusters are
//! computed: [`Groups`] by union-find, and the index and number of groups
//! by whole bit sets for networks of at most 64 agents.

use crate::bits::{Bits, EdgeSet};

/// The set of the first `m` edges.
#[must_use]
pub fn full_set(m: usize) -> EdgeSet {
    EdgeSet::full(m)
}

/// The partition of the agents into groups (connected components) of a
/// subgraph, with labels numbered by their smallest agent.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Groups {
    labels: Vec<usize>,
    count: usize,
}

/// The agent-group index c = sum of squared group sizes - n^2 and the number
/// of groups of a graph on n <= 64 agents given each agent's neighbours as
/// a bit set: each group grown from its smallest agent by whole bit sets.
#[inline]
pub(super) fn flood_groups(n: usize, neighbours: impl Fn(usize) -> u64) -> (i64, usize) {
    let mut left: u64 = if n == 64 { u64::MAX } else { (1u64 << n) - 1 };
    let (mut squares, mut groups) = (0i64, 0usize);
    while left != 0 {
        let seed = left & left.wrapping_neg();
        let (mut group, mut frontier) = (seed, seed);
        while frontier != 0 {
            let mut reached = 0;
            let mut f = frontier;
            while f != 0 {
                reached |= neighbours(f.trailing_zeros() as usize);
                f &= f - 1;
            }
            frontier = reached & !group;
            group |= frontier;
        }
        left &= !group;
        let size = i64::from(group.count_ones());
        squares += size * size;
        groups += 1;
    }
    let n = i64::try_from(n).unwrap_or(i64::MAX);
    (squares - n * n, groups)
}

impl Groups {
    /// Components of (0..n, the `active` edges among `edges`).
    #[must_use]
    pub fn of<B: Bits>(n: usize, edges: &[(usize, usize)], active: B) -> Self {
        fn find(parent: &mut [usize], mut v: usize) -> usize {
            while parent[v] != v {
                parent[v] = parent[parent[v]];
                v = parent[v];
            }
            v
        }
        let mut parent: Vec<usize> = (0..n).collect();
        for (idx, &(i, j)) in edges.iter().enumerate() {
            if active.contains(idx) {
                let (ri, rj) = (find(&mut parent, i), find(&mut parent, j));
                if ri != rj {
                    parent[ri.max(rj)] = ri.min(rj);
                }
            }
        }
        let mut labels = vec![usize::MAX; n];
        let mut root_label = vec![usize::MAX; n];
        let mut count = 0;
        for (v, label) in labels.iter_mut().enumerate() {
            let r = find(&mut parent, v);
            if root_label[r] == usize::MAX {
                root_label[r] = count;
                count += 1;
            }
            *label = root_label[r];
        }
        Groups { labels, count }
    }

    /// Number of groups.
    #[must_use]
    pub fn count(&self) -> usize {
        self.count
    }

    /// The group of agent `v` (0-based labels in order of smallest member).
    #[must_use]
    pub fn label(&self, v: usize) -> usize {
        self.labels[v]
    }

    /// The size of every group, in label order.
    #[must_use]
    pub fn sizes(&self) -> Vec<usize> {
        let mut sizes = vec![0; self.count];
        for &l in &self.labels {
            sizes[l] += 1;
        }
        sizes
    }

    /// The members of every group (0-based agents, ascending), in label order.
    #[must_use]
    pub fn members(&self) -> Vec<Vec<usize>> {
        let mut out = vec![Vec::new(); self.count];
        for (v, &l) in self.labels.iter().enumerate() {
            out[l].push(v);
        }
        out
    }

    /// The agent-group index c = sum_p |V_p|^2 - n^2 (Sec. 3, eq. (5)); <= 0.
    #[must_use]
    pub fn group_index(&self) -> i64 {
        let n = self.labels.len();
        let sq: usize = self.sizes().iter().map(|s| s * s).sum();
        to_i64(sq) - to_i64(n * n)
    }
}

fn to_i64(v: usize) -> i64 {
    i64::try_from(v).unwrap_or(i64::MAX)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn groups_of_sizes(sizes: &[usize]) -> Groups {
        // Paths inside each group, nothing between groups.
        let n: usize = sizes.iter().sum();
        let mut edges = Vec::new();
        let mut start = 0;
        for &s in sizes {
            for v in start + 1..start + s {
                edges.push((v - 1, v));
            }
            start += s;
        }
        Groups::of(n, &edges, full_set(edges.len()))
    }

    #[test]
    fn group_index_matches_paper_fig_clus() {
        // Fig. `fig:clus`: 7 agents, groups {7}, {6,1}, {5,1,1}, {4,3}.
        assert_eq!(groups_of_sizes(&[7]).group_index(), 0);
        assert_eq!(groups_of_sizes(&[6, 1]).group_index(), -12);
        assert_eq!(groups_of_sizes(&[5, 1, 1]).group_index(), -22);
        assert_eq!(groups_of_sizes(&[4, 3]).group_index(), -24);
    }
}
