//! lambda, the edge connectivity of G (Sec. 5): the fewest edges whose
//! removal disconnects G, by unit-capacity max-flow between agent 1 and
//! every other agent, O(n m lambda) ([`crate::graph`] holds the max-flow).

use crate::graph::Graph;

/// lambda: the edge connectivity of `graph` (0 for one agent).
#[must_use]
pub fn edge_connectivity(graph: &Graph) -> usize {
    graph.edge_connectivity(graph.all_edges::<crate::bits::EdgeSet>())
}

pub use crate::graph::edge_connectivity_of;
