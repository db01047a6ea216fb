//! Max-flow on a network's edges and what it gives: the edge connectivity
//! of a subgraph, the fewest edges whose removal disconnects it (lambda of
//! Sec. 5 for G itself), by unit-capacity max-flow between agent 0 and every
//! other agent; and a flow-equivalent tree (Gusfield's), the fewest edges
//! separating every pair of agents, which bounds how many edges must be
//! removed to split a group off (the cut bound on the index c).

/// The edge connectivity of the simple graph (0..n, `edges`): the fewest
/// edges whose removal disconnects it; 0 when it is disconnected or n < 2.
/// Unit-capacity max-flow from agent 0 to every other agent (any minimum
/// cut separates agent 0 from some agent).
#[must_use]
pub fn edge_connectivity_of(n: usize, edges: &[(usize, usize)]) -> usize {
    if n < 2 {
        return 0;
    }
    let adj = incidence(n, edges);
    (1..n).map(|t| max_flow(n, edges, &adj, 0, t)).min().unwrap_or(0)
}

/// A flow-equivalent tree of the simple graph (0..n, `edges`) (Gusfield's
/// algorithm, n - 1 max-flows): entry v > 0 is (its parent, an agent
/// before v; the number of edges of a minimum cut between the two), entry
/// 0 is (0, 0). For every pair of agents, the fewest edges whose removal
/// separates them is the least weight on their path in the tree; in
/// particular a set of agents is joined to the rest by at least as many
/// edges of the graph as the weight of any tree edge leaving it.
#[must_use]
pub fn flow_tree(n: usize, edges: &[(usize, usize)]) -> Vec<(usize, usize)> {
    let adj = incidence(n, edges);
    let mut tree = vec![(0, 0); n];
    for v in 1..n {
        let parent = tree[v].0;
        let (value, side) = max_flow_cut(n, edges, &adj, v, parent);
        tree[v].1 = value;
        for u in v + 1..n {
            if side[u] && tree[u].0 == parent {
                tree[u].0 = v;
            }
        }
    }
    tree
}

/// Unit-capacity undirected max-flow by BFS augmenting paths.
fn max_flow(n: usize, edges: &[(usize, usize)], adj: &[Vec<(usize, usize)>], s: usize, t: usize) -> usize {
    max_flow_cut(n, edges, adj, s, t).0
}

/// [`max_flow`] and the side of `s` of a minimum cut: the agents still
/// reachable from `s` once the flow is maximal.
fn max_flow_cut(
    n: usize,
    edges: &[(usize, usize)],
    adj: &[Vec<(usize, usize)>],
    s: usize,
    t: usize,
) -> (usize, Vec<bool>) {
    // flow[e] = +1 when one unit goes from edges[e].0 to edges[e].1.
    let mut flow = vec![0i8; edges.len()];
    let mut value = 0;
    loop {
        let mut via: Vec<Option<(usize, usize)>> = vec![None; n];
        let mut seen = vec![false; n];
        seen[s] = true;
        let mut queue = std::collections::VecDeque::from([s]);
        while let Some(u) = queue.pop_front() {
            if u == t {
                break;
            }
            for &(v, e) in &adj[u] {
                let forward = edges[e].0 == u;
                let residual = if forward { 1 - flow[e] } else { 1 + flow[e] };
                if !seen[v] && residual > 0 {
                    seen[v] = true;
                    via[v] = Some((u, e));
                    queue.push_back(v);
                }
            }
        }
        if !seen[t] {
            return (value, seen);
        }
        let mut v = t;
        while let Some((u, e)) = via[v] {
            flow[e] += if edges[e].0 == u { 1 } else { -1 };
            v = u;
        }
        value += 1;
    }
}

/// The edges at each agent of the simple graph (0..n, `edges`), as
/// (neighbour, edge index) pairs.
pub(super) fn incidence(n: usize, edges: &[(usize, usize)]) -> Vec<Vec<(usize, usize)>> {
    let mut at = vec![Vec::new(); n];
    for (e, &(a, b)) in edges.iter().enumerate() {
        at[a].push((b, e));
        at[b].push((a, e));
    }
    at
}
