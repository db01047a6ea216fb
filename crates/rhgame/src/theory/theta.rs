//! Theta_j (j = 1..m), the most components G minus any j edges can have
//! ([`theta`]), the vector of Sec. 6 (before lem5.5). Computing it is a
//! minimum k-cut problem for every k, NP-hard in general; here it is exact
//! for every graph the game supports (m <= 64).
//!
//! With R the removed edges, components(G - R) = comp(G) + sum over the
//! blocks B of G (maximal 2-vertex-connected subgraphs and bridges) of
//! (components(B - R) - 1): blocks meet in cut vertices along a tree, so the
//! gains of the blocks add up. Each block's profile r_B(c) (the fewest edges
//! whose removal leaves exactly c components of B) is computed on its own,
//! then the profiles are combined by a max-plus knapsack over the removal
//! budget, O(m^2) per block. A bridge has r(2) = 1; a cycle of length L has
//! r(c) = c for 2 <= c <= L. Any other block is solved exactly by the
//! cheaper, by estimate, of
//! - **partition search**: every assignment of the block's agents to parts,
//!   agent by agent in maximum-adjacency order, counting cut edges as it goes
//!   and pruning a branch when its cut already reaches the best known cut
//!   for every number of parts it can still end with. At most Bell(n_B)
//!   leaves (Bell(11) = 678,570): the choice for small dense blocks.
//! - **frontier dynamic programming** along a vertex order (a path
//!   decomposition chosen greedily to keep the frontier small): the state is
//!   the partition of the frontier agents into components of the kept edges
//!   seen so far, and for each state and each number c of finished components
//!   the fewest edges removed. At most sum_i Bell(f_i) states, f_i the
//!   frontier sizes: the choice for large sparse blocks (a 6 x 6 grid has a
//!   frontier of 7, Bell(7) = 877).
//!
//! Sparse graphs with many agents have few independent cycles
//! (m - n + 1 small); their blocks are bridges, cycles or small, so both
//! bounds stay small. Work is counted in nodes (a partition-search call, or
//! a DP state processed at one step); past the budget the computation stops
//! with [`TheoryError::BudgetExceeded`] instead of running for hours.

use super::blocks::{Block, Meter, bell, blocks};
use super::error::TheoryError;
use super::frontier::{frontier_dp, frontier_order};
use super::partition::{max_adjacency_order, partition_search};
use crate::graph::Graph;

/// Default search budget for [`theta`], in nodes (about 15 s at most).
pub const DEFAULT_THETA_BUDGET: u64 = 50_000_000;

/// Theta of a graph, and what computing it cost.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Theta {
    /// Theta_j for j = 1..=m: entry `j - 1` is the most components that G
    /// minus any j edges has.
    pub values: Vec<usize>,
    /// Components of G itself (Theta_0; 1 for a connected G).
    pub components: usize,
    /// Agents n (Theta_j for j > m: every edge is gone).
    pub agents: usize,
    /// Search nodes used.
    pub nodes: u64,
}

impl Theta {
    /// Theta_j, extended as the theory uses it: the components of G for
    /// j = 0 and n for j > m.
    #[must_use]
    pub fn at(&self, j: usize) -> usize {
        match j {
            0 => self.components,
            j if j > self.values.len() => self.agents,
            j => self.values[j - 1],
        }
    }
}

/// Theta_j of `graph` for j = 1..=m, exactly.
///
/// # Errors
/// [`TheoryError::BudgetExceeded`] when the search needs more than `budget`
/// nodes.
pub fn theta(graph: &Graph, budget: u64) -> Result<Theta, TheoryError> {
    theta_of(graph.n(), graph.edges(), budget)
}

/// Theta_j for j = 1..=m of the simple graph (0..n, `edges`), which may be
/// disconnected (its components count too).
///
/// # Errors
/// [`TheoryError::BudgetExceeded`] when the search needs more than `budget`
/// nodes.
pub fn theta_of(n: usize, edges: &[(usize, usize)], budget: u64) -> Result<Theta, TheoryError> {
    let m = edges.len();
    let base = crate::graph::Groups::of(n, edges, crate::graph::full_set(m)).count();
    let mut meter = Meter { used: 0, budget };
    // gain[t]: the most extra components with at most t edges removed.
    let mut gain = vec![0usize; m + 1];
    for block in blocks(n, edges) {
        let profile = block_profile(&block, &mut meter)?;
        let mut next = gain.clone();
        for (t, slot) in next.iter_mut().enumerate() {
            for (c, &r) in profile.iter().enumerate().skip(1) {
                if r <= t {
                    *slot = (*slot).max(gain[t - r] + c - 1);
                }
            }
        }
        gain = next;
    }
    let values = (1..=m).map(|j| base + gain[j]).collect();
    Ok(Theta { values, components: base, agents: n, nodes: meter.used })
}

/// r_B(c) for c = 0..=n_B: the fewest edges whose removal leaves exactly c
/// components of the block (`usize::MAX` for c = 0).
fn block_profile(block: &Block, meter: &mut Meter) -> Result<Vec<usize>, TheoryError> {
    let (n, m) = (block.n, block.edges.len());
    let mut profile = vec![usize::MAX; n + 1];
    profile[1] = 0;
    if m == n - 1 {
        // A bridge (a block with a tree is a single edge).
        for (c, slot) in profile.iter_mut().enumerate().skip(2) {
            *slot = c - 1;
        }
        return Ok(profile);
    }
    if m == n {
        // A cycle: removing t >= 1 of its edges leaves t paths.
        for (c, slot) in profile.iter_mut().enumerate().skip(2) {
            *slot = c;
        }
        return Ok(profile);
    }
    let order = max_adjacency_order(block);
    let search_estimate = bell(n) * 2.0;
    let (dp_order, dp_estimate) = frontier_order(block);
    if dp_estimate < search_estimate {
        if let Some(order) = dp_order {
            return frontier_dp(block, &order, dp_estimate, meter);
        }
    }
    partition_search(block, &order, search_estimate, meter)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::families;
    use crate::theory::connectivity::edge_connectivity_of;

    fn th(n: usize, edges: &[(usize, usize)]) -> Vec<usize> {
        theta_of(n, edges, DEFAULT_THETA_BUDGET).unwrap().values
    }

    #[test]
    fn paper_gap_example() {
        // Bridge 1-2, triangle 2-3-4 (the example after lem3.5).
        let edges = [(0, 1), (1, 2), (1, 3), (2, 3)];
        assert_eq!(th(4, &edges), vec![2, 2, 3, 4]);
        assert_eq!(edge_connectivity_of(4, &edges), 1);
    }

    #[test]
    fn families() {
        assert_eq!(th(5, &families::path(5)), vec![2, 3, 4, 5]);
        assert_eq!(th(5, &families::cycle(5)), vec![1, 2, 3, 4, 5]);
        assert_eq!(th(4, &families::complete(4)), vec![1, 1, 2, 2, 3, 4]);
        assert_eq!(edge_connectivity_of(6, &families::complete(6)), 5);
        assert_eq!(edge_connectivity_of(6, &families::cycle(6)), 2);
        assert_eq!(edge_connectivity_of(3, &[(0, 1)]), 0);
    }

    #[test]
    fn both_block_solvers_agree() {
        let blocks = [
            Block { n: 5, edges: families::complete(5) },
            Block { n: 6, edges: families::grid(2, 3) },
            Block { n: 9, edges: families::grid(3, 3) },
        ];
        for block in blocks {
            let mut meter = Meter { used: 0, budget: u64::MAX };
            let order = max_adjacency_order(&block);
            let a = partition_search(&block, &order, 0.0, &mut meter).unwrap();
            let (dp_order, _) = frontier_order(&block);
            let b = frontier_dp(&block, &dp_order.unwrap(), 0.0, &mut meter).unwrap();
            assert_eq!(a, b, "{block:?}");
        }
    }

    #[test]
    fn budget_is_enforced() {
        let e = theta_of(10, &families::complete(10), 1000).unwrap_err();
        assert!(matches!(e, TheoryError::BudgetExceeded { budget: 1000, agents: 10, edges: 45, .. }), "{e}");
        assert!(e.is_user_error());
        assert!(e.to_string().contains("or raise the budget (--theta-budget) if you can wait"), "{e}");
        let other = e.message_raising_budget_by("theta_budget");
        assert_eq!(other, e.to_string().replace("--theta-budget", "theta_budget"));
        assert_eq!(
            TheoryError::Overflow("x".into()).message_raising_budget_by("y"),
            "x is too large to compute exactly; use smaller energies, horizon or period"
        );
    }
}
