//! The communication network G = (V, E) and its subgraphs (paper Sec. 2).
//!
//! Agents are `0..n` inside the library (1-based only in files and output).
//! Edges keep the order the scenario gives them; edge `e_i` is bit `i` of an
//! edge set ([`crate::bits`]: a `u64` for networks of at most 64 edges, wider
//! sets up to [`MAX_EDGES`] edges), so a subgraph such as G^D_k is one set.
//! This file owns the [`Graph`] type and its basics; beside it, `groups.rs`
//! owns the groups of a subgraph ([`Groups`]: its connected components),
//! from which the agent-group index c of Sec. 3 and the link clusters are
//! computed, `flow.rs` the max-flow behind the edge connectivity
//! ([`edge_connectivity_of`]) and a flow-equivalent tree, `cuts.rs` the
//! parts a few removed edges leave or one more would split off
//! ([`BridgeSides`]), and [`families`] the standard graph families
//! (path, cycle, star, complete; the most connected graph of Fig. `fig13`,
//! grids, seeded G(n, p) random graphs and seeded random geometric graphs).

use std::fmt::Write as _;

use thiserror::Error;

mod cuts;
pub mod families;
mod flow;
mod groups;

pub use crate::bits::{Bits, EdgeSet, MAX_EDGES, Subsets};
pub use cuts::BridgeSides;
pub use flow::{edge_connectivity_of, flow_tree};
use groups::flood_groups;
pub use groups::{Groups, full_set};

/// The most agents a network may have.
pub const MAX_AGENTS: usize = MAX_EDGES + 1;

/// An undirected, connected, weighted graph with at most [`MAX_EDGES`]
/// edges.
#[derive(Clone, Debug, PartialEq)]
pub struct Graph {
    n: usize,
    /// Endpoints of each edge, 0-based, smaller endpoint first.
    edges: Vec<(usize, usize)>,
    /// a_ij of each edge (i the smaller endpoint) in the update of i.
    weights: Vec<f64>,
    /// a_ji of each edge in the update of the larger endpoint j, when the
    /// weights are not symmetric.
    reverse: Option<Vec<f64>>,
    /// Per agent, its neighbours in G as a bit set (agent v is bit v), for
    /// graphs of at most 64 agents (empty otherwise).
    neighbours: Vec<u64>,
    /// Where each agent sits in the plane, when the network comes with
    /// coordinates (a random geometric graph, a graph file with x and y).
    positions: Option<Vec<(f64, f64)>>,
}

/// Why a list of edges and weights is not a valid network.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum GraphError {
    /// Fewer than one agent.
    #[error("the graph needs at least 1 agent")]
    NoAgents,
    /// An edge names an agent outside 1..=n (1-based in the message).
    #[error("edge {index} ({i}-{j}) names agent {bad}, but agents are numbered 1 to {n}")]
    EndpointOutOfRange {
        /// 0-based position of the edge in the list.
        index: usize,
        /// First endpoint, 1-based.
        i: usize,
        /// Second endpoint, 1-based.
        j: usize,
        /// The endpoint out of range, 1-based.
        bad: usize,
        /// Number of agents.
        n: usize,
    },
    /// An edge joins an agent to itself.
    #[error("edge {index} ({i}-{i}) is a self-loop")]
    SelfLoop {
        /// 0-based position of the edge in the list.
        index: usize,
        /// The agent, 1-based.
        i: usize,
    },
    /// The same pair of agents appears twice.
    #[error("edge {index} ({i}-{j}) repeats edge {first}")]
    DuplicateEdge {
        /// 0-based position of the repeated edge.
        index: usize,
        /// 0-based position of its first occurrence.
        first: usize,
        /// Smaller endpoint, 1-based.
        i: usize,
        /// Larger endpoint, 1-based.
        j: usize,
    },
    /// More than [`MAX_EDGES`] edges.
    #[error("the graph has {0} edges; at most 1024 are supported")]
    TooManyEdges(usize),
    /// Weights and edges differ in number.
    #[error("{weights} weights were given for {edges} edges")]
    WeightCount {
        /// Number of weights.
        weights: usize,
        /// Number of edges.
        edges: usize,
    },
    /// A weight is not a finite positive number.
    #[error("the weight of edge {index} ({i}-{j}) is {w}; weights must be finite and > 0")]
    BadWeight {
        /// 0-based edge position.
        index: usize,
        /// Smaller endpoint, 1-based.
        i: usize,
        /// Larger endpoint, 1-based.
        j: usize,
        /// The weight given.
        w: f64,
    },
    /// An agent's weights sum to 1 or more, so consensus is not guaranteed.
    #[error("the weights of agent {agent} sum to {sum}; each agent's weights must sum to less than 1")]
    WeightSum {
        /// The agent, 1-based.
        agent: usize,
        /// The sum of its weights.
        sum: f64,
    },
    /// G is not connected.
    #[error("the graph is not connected: agents {component:?} are cut off from agent 1")]
    Disconnected {
        /// The 1-based agents of a component not containing agent 1.
        component: Vec<usize>,
    },
}

impl Graph {
    /// Checks and builds a graph from 0-based endpoints and one weight per
    /// edge.
    ///
    /// # Errors
    /// A [`GraphError`] for out-of-range endpoints, self-loops, duplicates,
    /// more than [`MAX_EDGES`] edges, bad weights, weight sums of 1 or more, or a
    /// disconnected graph.
    pub fn new(n: usize, edges: &[(usize, usize)], weights: &[f64]) -> Result<Self, GraphError> {
        if weights.len() != edges.len() {
            return Err(GraphError::WeightCount { weights: weights.len(), edges: edges.len() });
        }
        let pairs: Vec<(f64, f64)> = weights.iter().map(|&w| (w, w)).collect();
        Self::with_agent_weights(n, edges, &pairs)
    }

    /// As [`Graph::new`], with two weights per edge `(i, j)`: a_ij in the
    /// update of agent i (the first endpoint as listed) and a_ji in the
    /// update of agent j. Equal pairs give a symmetric graph.
    ///
    /// # Errors
    /// As [`Graph::new`]; the sum condition applies to each agent's own
    /// weights.
    pub fn with_agent_weights(n: usize, edges: &[(usize, usize)], weights: &[(f64, f64)]) -> Result<Self, GraphError> {
        if n == 0 {
            return Err(GraphError::NoAgents);
        }
        if edges.len() > MAX_EDGES {
            return Err(GraphError::TooManyEdges(edges.len()));
        }
        if weights.len() != edges.len() {
            return Err(GraphError::WeightCount { weights: weights.len(), edges: edges.len() });
        }
        let mut normalized: Vec<(usize, usize)> = Vec::with_capacity(edges.len());
        for (index, &(i, j)) in edges.iter().enumerate() {
            for bad in [i, j] {
                if bad >= n {
                    return Err(GraphError::EndpointOutOfRange { index, i: i + 1, j: j + 1, bad: bad + 1, n });
                }
            }
            if i == j {
                return Err(GraphError::SelfLoop { index, i: i + 1 });
            }
            let e = (i.min(j), i.max(j));
            if let Some(first) = normalized.iter().position(|&f| f == e) {
                return Err(GraphError::DuplicateEdge { index, first, i: e.0 + 1, j: e.1 + 1 });
            }
            normalized.push(e);
        }
        // Each pair ordered as the normalized edge: (weight for the smaller
        // endpoint, weight for the larger).
        let ordered: Vec<(f64, f64)> =
            edges.iter().zip(weights).map(|(&(i, j), &(wi, wj))| if i < j { (wi, wj) } else { (wj, wi) }).collect();
        let mut sums = vec![0.0_f64; n];
        for (index, (&(i, j), &(wi, wj))) in normalized.iter().zip(&ordered).enumerate() {
            for w in [wi, wj] {
                if !(w.is_finite() && w > 0.0) {
                    return Err(GraphError::BadWeight { index, i: i + 1, j: j + 1, w });
                }
            }
            sums[i] += wi;
            sums[j] += wj;
        }
        if let Some((agent, &sum)) = sums.iter().enumerate().find(|&(_, &s)| s >= 1.0) {
            return Err(GraphError::WeightSum { agent: agent + 1, sum });
        }
        #[expect(clippy::float_cmp, reason = "symmetric means the very same weight both ways")]
        let symmetric = ordered.iter().all(|&(wi, wj)| wi == wj);
        let graph = Graph {
            n,
            edges: normalized,
            weights: ordered.iter().map(|p| p.0).collect(),
            reverse: (!symmetric).then(|| ordered.iter().map(|p| p.1).collect()),
            neighbours: Vec::new(),
            positions: None,
        };
        let mut graph = graph;
        if n <= 64 {
            graph.neighbours = vec![0; n];
            for &(i, j) in &graph.edges {
                graph.neighbours[i] |= 1 << j;
                graph.neighbours[j] |= 1 << i;
            }
        }
        let groups = graph.groups(graph.all_edges::<EdgeSet>());
        if groups.count() > 1 {
            let label0 = groups.label(0);
            let component = (0..n).filter(|&v| groups.label(v) != label0).map(|v| v + 1).collect();
            return Err(GraphError::Disconnected { component });
        }
        Ok(graph)
    }

    /// The same network with the weights `weights(i, j)` for each edge
    /// (i the smaller endpoint): a_ij in the update of i and a_ji in that
    /// of j.
    ///
    /// # Errors
    /// As [`Graph::with_agent_weights`].
    pub fn reweighted(&self, weights: impl Fn(usize, usize) -> (f64, f64)) -> Result<Self, GraphError> {
        let pairs: Vec<(f64, f64)> = self.edges.iter().map(|&(i, j)| weights(i, j)).collect();
        let graph = Self::with_agent_weights(self.n, &self.edges, &pairs)?;
        Ok(Graph { positions: self.positions.clone(), ..graph })
    }

    /// The same network with agent i drawn at `positions[i]` (any units;
    /// only a drawing of the network uses them). Positions that are not one
    /// finite point per agent are dropped: the graph then has none.
    #[must_use]
    pub fn with_positions(mut self, positions: Vec<(f64, f64)>) -> Self {
        let usable = positions.len() == self.n && positions.iter().all(|p| p.0.is_finite() && p.1.is_finite());
        self.positions = usable.then_some(positions);
        self
    }

    /// Where each agent sits in the plane, when the network comes with
    /// coordinates: the points of a random geometric graph, the x and y of
    /// a GraphML file's nodes. `None` for other networks.
    #[must_use]
    pub fn positions(&self) -> Option<&[(f64, f64)]> {
        self.positions.as_deref()
    }

    /// The degree of every agent in G.
    #[must_use]
    pub fn degrees(&self) -> Vec<usize> {
        let mut degree = vec![0; self.n];
        for &(i, j) in &self.edges {
            degree[i] += 1;
            degree[j] += 1;
        }
        degree
    }

    /// Number of agents n.
    #[must_use]
    pub fn n(&self) -> usize {
        self.n
    }

    /// Number of edges m.
    #[must_use]
    pub fn m(&self) -> usize {
        self.edges.len()
    }

    /// Endpoints (0-based, smaller first) of every edge, in edge order.
    #[must_use]
    pub fn edges(&self) -> &[(usize, usize)] {
        &self.edges
    }

    /// The weight a_ij of every edge (i its smaller endpoint) in the update
    /// of i, in edge order; for a symmetric graph, the edge's weight.
    #[must_use]
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// The weights a_ji of every edge in the update of its larger endpoint
    /// j, when they differ from [`Graph::weights`] (`None`: symmetric).
    #[must_use]
    pub fn reverse_weights(&self) -> Option<&[f64]> {
        self.reverse.as_deref()
    }

    /// Both weights of edge `e`: (a_ij, a_ji), i the smaller endpoint.
    #[must_use]
    pub fn weight_pair(&self, e: usize) -> (f64, f64) {
        (self.weights[e], self.reverse.as_ref().map_or(self.weights[e], |r| r[e]))
    }

    /// The edge connectivity of the subgraph (V, `active`): the fewest of
    /// its edges whose removal disconnects it; 0 when it is disconnected.
    /// Unit-capacity max-flow from agent 0 to every other agent (any
    /// minimum cut separates agent 0 from some agent).
    #[must_use]
    pub fn edge_connectivity<B: Bits>(&self, active: B) -> usize {
        if self.n < 2 {
            return 0;
        }
        let edges: Vec<(usize, usize)> =
            self.edges.iter().enumerate().filter(|&(e, _)| active.contains(e)).map(|(_, &p)| p).collect();
        edge_connectivity_of(self.n, &edges)
    }

    /// The set of all edges E.
    #[must_use]
    pub fn all_edges<B: Bits>(&self) -> B {
        B::full(self.m())
    }

    /// The groups (connected components) of the subgraph (V, `active`).
    #[must_use]
    pub fn groups<B: Bits>(&self, active: B) -> Groups {
        Groups::of(self.n, &self.edges, active)
    }

    /// The agent-group index c and the number of groups of (V, `active`),
    /// without allocating (the game-tree search calls this at every node).
    #[must_use]
    pub fn group_stats<B: Bits>(&self, active: B) -> (i64, usize) {
        // The neighbours of each agent in (V, active): G's, less the
        // endpoints of the removed edges; then each group is grown from its
        // smallest agent by whole bit sets at a time.
        let n = self.n;
        if n > 64 {
            return self.group_stats_by_union(active);
        }
        // The agents that lost a neighbour, and the neighbours each lost (a
        // short list: few edges are removed at once).
        let mut touched = 0u64;
        let mut lost = [(0usize, 0u64); 16];
        let mut lost_len = 0;
        let removed = !active & B::full(self.m());
        if removed.count() > 8 {
            return self.group_stats_copied(removed);
        }
        for e in removed.edges() {
            let (i, j) = self.edges[e];
            for (v, w) in [(i, j), (j, i)] {
                if touched >> v & 1 == 1 {
                    if let Some(slot) = lost[..lost_len].iter_mut().find(|(u, _)| *u == v) {
                        slot.1 |= 1 << w;
                    }
                } else {
                    touched |= 1 << v;
                    lost[lost_len] = (v, 1 << w);
                    lost_len += 1;
                }
            }
        }
        let neighbours = |v: usize| {
            let all = self.neighbours[v];
            if touched >> v & 1 == 0 {
                return all;
            }
            all & !lost[..lost_len].iter().find(|(u, _)| *u == v).map_or(0, |l| l.1)
        };
        flood_groups(n, neighbours)
    }

    /// As [`Graph::group_stats`] for graphs of at most 64 agents, for many
    /// removed edges: each agent's neighbours copied, then cut.
    fn group_stats_copied<B: Bits>(&self, removed: B) -> (i64, usize) {
        let n = self.n;
        let mut neighbours = [0u64; 64];
        neighbours[..n].copy_from_slice(&self.neighbours);
        for e in removed.edges() {
            let (i, j) = self.edges[e];
            neighbours[i] &= !(1 << j);
            neighbours[j] &= !(1 << i);
        }
        flood_groups(n, |v| neighbours[v])
    }

    /// As [`Graph::group_stats`], by the union-find of [`Groups::of`] (for
    /// graphs of more than 64 agents).
    fn group_stats_by_union<B: Bits>(&self, active: B) -> (i64, usize) {
        let groups = self.groups(active & B::full(self.m()));
        let squares: i64 = groups.sizes().iter().map(|&s| i64::try_from(s * s).unwrap_or(i64::MAX)).sum();
        let n = i64::try_from(self.n).unwrap_or(i64::MAX);
        (squares - n * n, groups.count())
    }

    /// Formats an edge set as space-separated `i-j` pairs (1-based, i<j, in
    /// edge order); the empty string for the empty set.
    #[must_use]
    pub fn format_edges<B: Bits>(&self, set: B) -> String {
        let mut out = String::new();
        for (idx, &(i, j)) in self.edges.iter().enumerate() {
            if set.contains(idx) {
                if !out.is_empty() {
                    out.push(' ');
                }
                let _ = write!(out, "{}-{}", i + 1, j + 1);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn group_stats_by_bit_sets_agree_with_union_find() {
        let g = Graph::new(9, &families::max_connectivity(9, 20).unwrap(), &[0.01; 20]).unwrap();
        let mut active: u64 = 0x5eed;
        for _ in 0..5000 {
            active ^= active << 13;
            active ^= active >> 7;
            active ^= active << 17;
            let set = active & g.all_edges::<u64>();
            assert_eq!(g.group_stats(set), g.group_stats_by_union(set), "{set:b}");
            // Few edges removed: the other way of cutting the neighbours.
            let few = g.all_edges::<u64>() & !(active & (active >> 11) & (active >> 23));
            assert_eq!(g.group_stats(few), g.group_stats_by_union(few), "{few:b}");
        }
    }

    #[test]
    fn subsets_are_complete_and_ordered() {
        let seen: Vec<u64> = Subsets::new(0b10110u64, 2).collect();
        assert_eq!(seen, vec![0b00110, 0b10010, 0b10100]);
        assert_eq!(Subsets::new(u64::MAX >> 54, 3).count(), 120);
        assert_eq!(Subsets::new(0b11u64, 0).collect::<Vec<_>>(), vec![0]);
        assert_eq!(Subsets::new(0b11u64, 3).count(), 0);
        assert_eq!(Subsets::new(0b11, 2).collect::<Vec<_>>(), vec![0b11]);
        // All 64 edges: the widest mask.
        assert_eq!(Subsets::new(u64::MAX, 1).count(), 64);
        assert_eq!(Subsets::new(u64::MAX, 64).collect::<Vec<_>>(), vec![u64::MAX]);
        assert_eq!(Subsets::new(u64::MAX, 2).count(), 64 * 63 / 2);
        let mut previous = 0;
        for s in Subsets::new(0b1011_0110_1101, 4) {
            assert!(s > previous && s.count_ones() == 4 && s & !0b1011_0110_1101 == 0);
            previous = s;
        }
    }

    #[test]
    fn rejects_bad_graphs() {
        let w = |k: usize| vec![0.1; k];
        assert!(matches!(Graph::new(3, &[(0, 3)], &w(1)), Err(GraphError::EndpointOutOfRange { bad: 4, .. })));
        assert!(matches!(Graph::new(3, &[(1, 1)], &w(1)), Err(GraphError::SelfLoop { i: 2, .. })));
        assert!(matches!(
            Graph::new(3, &[(0, 1), (1, 0)], &w(2)),
            Err(GraphError::DuplicateEdge { index: 1, first: 0, .. })
        ));
        assert!(matches!(Graph::new(3, &[(0, 1)], &w(1)), Err(GraphError::Disconnected { .. })));
        assert!(matches!(Graph::new(3, &[(0, 1), (1, 2)], &[0.5, 0.5]), Err(GraphError::WeightSum { agent: 2, .. })));
        assert!(matches!(Graph::new(2, &[(0, 1)], &[0.0]), Err(GraphError::BadWeight { .. })));
        assert!(Graph::new(3, &families::path(3), &w(2)).is_ok());
    }

    #[test]
    fn format_edges_is_one_based_in_edge_order() {
        let g = Graph::new(4, &[(2, 1), (0, 1), (2, 3)], &[0.1; 3]).unwrap();
        assert_eq!(g.format_edges(0b101), "2-3 3-4");
        assert_eq!(g.format_edges(0), "");
    }

    #[test]
    fn generated_families_have_expected_shapes() {
        assert_eq!(families::grid(2, 3), vec![(0, 1), (1, 2), (0, 3), (1, 4), (2, 5), (3, 4), (4, 5)]);
        assert_eq!(families::grid_edge_count(2, 3), 7);
        assert_eq!(families::grid(1, 1), vec![]);
        assert_eq!(families::max_connectivity(4, 3), Some(families::path(4)));
        assert_eq!(families::max_connectivity(4, 6).map(|e| e.len()), Some(6));
        assert_eq!(families::max_connectivity(4, 7), None);
        assert_eq!(families::max_connectivity(4, 2), None);
        let a = families::erdos_renyi(8, 0.4, 7, 100).unwrap();
        assert_eq!(a, families::erdos_renyi(8, 0.4, 7, 100).unwrap());
        assert!(Graph::new(8, &a, &vec![0.01; a.len()]).is_ok());
        let fail = families::erdos_renyi(30, 0.01, 1, 5).unwrap_err();
        assert_eq!((fail.tries, fail.disconnected, fail.too_many_edges), (5, 5, 0));
        let fail = families::erdos_renyi(50, 1.0, 1, 3).unwrap_err();
        assert_eq!(fail.too_many_edges, 3);
    }

    /// The graph of `kind = "geometric"` computed from its definition alone:
    /// points drawn try after try, every pair sorted by distance, the first
    /// drawing whose m closest pairs connect the agents (by a search).
    fn geometric_by_definition(n: usize, m: usize, seed: u64, tries: usize) -> Option<Vec<(usize, usize)>> {
        let mut rng = crate::rng::SplitMix64::new(seed);
        for _ in 0..tries {
            let mut points = Vec::new();
            for _ in 0..n {
                let x = rng.next_f64();
                let y = rng.next_f64();
                points.push((x, y));
            }
            let mut pairs = Vec::new();
            for i in 0..n {
                for j in i + 1..n {
                    let d = (points[i].0 - points[j].0).hypot(points[i].1 - points[j].1);
                    pairs.push((d, i, j));
                }
            }
            pairs.sort_by(|a, b| a.partial_cmp(b).unwrap());
            let mut edges: Vec<(usize, usize)> = pairs[..m].iter().map(|&(_, i, j)| (i, j)).collect();
            edges.sort_unstable();
            let mut reached = vec![false; n];
            reached[0] = true;
            let mut stack = vec![0];
            while let Some(v) = stack.pop() {
                for &(i, j) in &edges {
                    let w = if i == v {
                        j
                    } else if j == v {
                        i
                    } else {
                        continue;
                    };
                    if !reached[w] {
                        reached[w] = true;
                        stack.push(w);
                    }
                }
            }
            if reached.iter().all(|&r| r) {
                return Some(edges);
            }
        }
        None
    }

    #[test]
    fn geometric_graphs_are_the_closest_pairs_of_their_points() {
        for (n, m, seed) in [(8, 10, 1), (8, 7, 2), (12, 20, 5), (12, 66, 3), (30, 60, 9), (2, 1, 0)] {
            let edges = families::geometric(n, m, seed, 1000).unwrap();
            assert_eq!(edges.len(), m, "n = {n}, m = {m}, seed = {seed}");
            assert!(edges.windows(2).all(|w| w[0] < w[1]) && edges.iter().all(|&(i, j)| i < j && j < n));
            assert_eq!(
                Some(edges.clone()),
                geometric_by_definition(n, m, seed, 1000),
                "n = {n}, m = {m}, seed = {seed}"
            );
            assert_eq!(edges, families::geometric(n, m, seed, 1000).unwrap(), "the same graph for a seed");
            let (points, drawn) = families::geometric_points(n, m, seed, 1000).unwrap();
            assert_eq!((points.len(), &drawn), (n, &edges), "the points kept are the drawing's");
            assert_eq!(families::closest_pairs(&points, m), edges);
            assert!(points.iter().all(|&(x, y)| (0.0..1.0).contains(&x) && (0.0..1.0).contains(&y)));
            assert!(Graph::new(n, &edges, &vec![0.001; m]).is_ok(), "connected");
        }
        assert_ne!(families::geometric(30, 60, 9, 1000), families::geometric(30, 60, 10, 1000));
        // These took redrawing: their first drawings were disconnected.
        for (n, m, seed) in [(8, 7, 2), (30, 60, 9)] {
            assert!(families::geometric(n, m, seed, 1).is_err() && geometric_by_definition(n, m, seed, 1).is_none());
        }
    }

    #[test]
    fn geometric_graphs_refuse_impossible_edge_counts() {
        use families::GeometricFailure;
        assert_eq!(families::geometric(5, 3, 1, 10), Err(GeometricFailure::EdgeCount));
        assert_eq!(families::geometric(5, 11, 1, 10), Err(GeometricFailure::EdgeCount));
        assert_eq!(families::geometric(1, 0, 1, 10), Err(GeometricFailure::EdgeCount));
        assert_eq!(families::geometric(100, MAX_EDGES + 1, 1, 10), Err(GeometricFailure::EdgeCount));
        assert_eq!(families::geometric(5, 10, 1, 1).map(|e| e.len()), Ok(10), "complete: always connected");
        // A tree of closest pairs on 40 random points is all but impossible.
        assert_eq!(families::geometric(40, 39, 1, 20), Err(GeometricFailure::Disconnected { tries: 20 }));
        assert_eq!(geometric_by_definition(40, 39, 1, 20), None);
    }
}
