//! The blocks of a graph (its maximal 2-vertex-connected subgraphs and
//! bridges), which Theta is computed block by block from (`theta.rs`), and
//! what the exact block solvers share: the search-node meter, adjacency
//! lists and the Bell numbers their cost estimates use.

use std::collections::HashMap;

use super::error::TheoryError;

/// Counts search nodes against the budget.
pub(super) struct Meter {
    pub(super) used: u64,
    pub(super) budget: u64,
}

impl Meter {
    pub(super) fn tick(&mut self, block: &Block, estimate: f64) -> Result<(), TheoryError> {
        self.used += 1;
        if self.used > self.budget {
            return Err(self.exceeded(block, estimate));
        }
        Ok(())
    }

    fn exceeded(&self, block: &Block, estimate: f64) -> TheoryError {
        TheoryError::BudgetExceeded { budget: self.budget, agents: block.n, edges: block.edges.len(), estimate }
    }
}

/// A block of G with its agents renumbered 0..n.
#[derive(Clone, Debug)]
pub(super) struct Block {
    pub(super) n: usize,
    pub(super) edges: Vec<(usize, usize)>,
}

/// The blocks (biconnected components, bridges included) of a graph, by
/// Tarjan's algorithm; isolated agents belong to none.
pub(super) fn blocks(n: usize, edges: &[(usize, usize)]) -> Vec<Block> {
    struct Dfs<'a> {
        adj: Vec<Vec<(usize, usize)>>,
        edges: &'a [(usize, usize)],
        disc: Vec<usize>,
        low: Vec<usize>,
        time: usize,
        stack: Vec<usize>,
        out: Vec<Vec<usize>>,
    }
    impl Dfs<'_> {
        fn visit(&mut self, u: usize, parent_edge: Option<usize>) {
            self.time += 1;
            self.disc[u] = self.time;
            self.low[u] = self.time;
            for idx in 0..self.adj[u].len() {
                let (v, e) = self.adj[u][idx];
                if Some(e) == parent_edge {
                    continue;
                }
                if self.disc[v] == 0 {
                    self.stack.push(e);
                    self.visit(v, Some(e));
                    self.low[u] = self.low[u].min(self.low[v]);
                    if self.low[v] >= self.disc[u] {
                        let mut block = Vec::new();
                        while let Some(f) = self.stack.pop() {
                            block.push(f);
                            if f == e {
                                break;
                            }
                        }
                        self.out.push(block);
                    }
                } else if self.disc[v] < self.disc[u] {
                    self.stack.push(e);
                    self.low[u] = self.low[u].min(self.disc[v]);
                }
            }
        }
    }
    let mut adj = vec![Vec::new(); n];
    for (e, &(a, b)) in edges.iter().enumerate() {
        adj[a].push((b, e));
        adj[b].push((a, e));
    }
    let mut dfs = Dfs { adj, edges, disc: vec![0; n], low: vec![0; n], time: 0, stack: Vec::new(), out: Vec::new() };
    for v in 0..n {
        if dfs.disc[v] == 0 {
            dfs.visit(v, None);
        }
    }
    dfs.out
        .into_iter()
        .map(|mut ids| {
            ids.sort_unstable();
            let mut local: HashMap<usize, usize> = HashMap::new();
            let mut block_edges = Vec::with_capacity(ids.len());
            for e in ids {
                let (a, b) = dfs.edges[e];
                let next = local.len();
                let la = *local.entry(a).or_insert(next);
                let next = local.len();
                let lb = *local.entry(b).or_insert(next);
                block_edges.push((la, lb));
            }
            Block { n: local.len(), edges: block_edges }
        })
        .collect()
}

/// The Bell number B(k) (partitions of a k-set) as a float, from a table
/// built once by the Bell triangle.
pub(super) fn bell(k: usize) -> f64 {
    static TABLE: std::sync::OnceLock<Vec<f64>> = std::sync::OnceLock::new();
    let table = TABLE.get_or_init(|| {
        let mut out = vec![1.0_f64];
        let mut row = vec![1.0_f64];
        for _ in 0..=crate::graph::MAX_EDGES + 1 {
            let mut next = Vec::with_capacity(row.len() + 1);
            next.push(row[row.len() - 1]);
            for &x in &row {
                let left = next[next.len() - 1];
                next.push(left + x);
            }
            out.push(next[0]);
            row = next;
        }
        out
    });
    table.get(k).copied().unwrap_or(f64::INFINITY)
}

/// The neighbours of each agent of the block.
pub(super) fn adjacency(block: &Block) -> Vec<Vec<usize>> {
    let mut adj = vec![Vec::new(); block.n];
    for &(a, b) in &block.edges {
        adj[a].push(b);
        adj[b].push(a);
    }
    adj
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[expect(clippy::float_cmp, reason = "small Bell numbers are exact in a double")]
    fn bell_numbers() {
        assert_eq!(bell(0), 1.0);
        assert_eq!(bell(5), 52.0);
        assert_eq!(bell(11), 678_570.0);
    }
}
