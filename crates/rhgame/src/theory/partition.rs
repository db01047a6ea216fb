//! Partition search, one of the two exact solvers of a block's profile
//! r_B(c) (`theta.rs`): every assignment of the block's agents to parts,
//! agent by agent in maximum-adjacency order, counting cut edges as it goes
//! and pruning a branch when its cut already reaches the best known cut for
//! every number of parts it can still end with; at most Bell(n_B) leaves.

use super::blocks::{Block, Meter, adjacency};
use super::error::TheoryError;

/// Agents in maximum-adjacency order (each next agent has the most edges to
/// those before it), so that the partition search sees cut edges early.
pub(super) fn max_adjacency_order(block: &Block) -> Vec<usize> {
    let n = block.n;
    let adj = adjacency(block);
    let start = (0..n).max_by_key(|&v| (adj[v].len(), std::cmp::Reverse(v))).unwrap_or(0);
    let mut order = vec![start];
    let mut placed = vec![false; n];
    placed[start] = true;
    let mut weight = vec![0usize; n];
    for &u in &adj[start] {
        weight[u] += 1;
    }
    while order.len() < n {
        let next = (0..n)
            .filter(|&v| !placed[v])
            .max_by_key(|&v| (weight[v], adj[v].len(), std::cmp::Reverse(v)))
            .unwrap_or(0);
        placed[next] = true;
        order.push(next);
        for &u in &adj[next] {
            weight[u] += 1;
        }
    }
    order
}

/// Branch and bound over all partitions of the block's agents.
pub(super) fn partition_search(
    block: &Block,
    order: &[usize],
    estimate: f64,
    meter: &mut Meter,
) -> Result<Vec<usize>, TheoryError> {
    struct Search<'a> {
        block: &'a Block,
        /// earlier[i]: positions (in the order) of the neighbours of the
        /// i-th agent that come before it.
        earlier: Vec<Vec<usize>>,
        part: Vec<usize>,
        best: Vec<usize>,
        meter: &'a mut Meter,
        estimate: f64,
    }
    impl Search<'_> {
        fn go(&mut self, i: usize, parts: usize, cut: usize) -> Result<(), TheoryError> {
            self.meter.tick(self.block, self.estimate)?;
            let n = self.part.len();
            if i == n {
                self.best[parts] = self.best[parts].min(cut);
                return Ok(());
            }
            // The parts the finished partition can have: parts..=parts+(n-i).
            if (parts.max(1)..=parts + (n - i)).all(|k| self.best[k] <= cut) {
                return Ok(());
            }
            for p in 0..=parts {
                let added = self.earlier[i].iter().filter(|&&j| self.part[j] != p).count();
                self.part[i] = p;
                self.go(i + 1, parts.max(p + 1), cut + added)?;
            }
            Ok(())
        }
    }
    let n = block.n;
    let mut position = vec![0; n];
    for (i, &v) in order.iter().enumerate() {
        position[v] = i;
    }
    let mut earlier = vec![Vec::new(); n];
    for &(a, b) in &block.edges {
        let (pa, pb) = (position[a], position[b]);
        earlier[pa.max(pb)].push(pa.min(pb));
    }
    let mut search = Search { block, earlier, part: vec![0; n], best: vec![usize::MAX; n + 1], meter, estimate };
    search.go(0, 0, 0)?;
    let mut best = search.best;
    best[0] = usize::MAX;
    Ok(best)
}
