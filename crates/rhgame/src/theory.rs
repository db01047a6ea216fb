//! The paper's theory (Secs. 5-7, "Consensus Analysis" and "Clustering
//! Analysis"): the graph quantities its results are stated in, the results
//! themselves with the numbers of a scenario filled in, and their check
//! against simulated runs.
//!
//! This module owns
//! - lambda, the edge connectivity of G ([`edge_connectivity`]): the fewest
//!   edges whose removal disconnects G, by unit-capacity max-flow between
//!   agent 1 and every other agent, O(n m lambda);
//! - Theta_j (j = 1..m), the most components G minus any j edges can have
//!   ([`theta`]), the vector of Sec. 6 (before lem5.5). Computing it is a
//!   minimum k-cut problem for every k, NP-hard in general; here it is exact
//!   for every graph the game supports (m <= 64). The cost is described below.
//!
//! Its submodules hold the conditions ([`analysis`]: lem1, lem1b, lem2,
//! lem3.4, lem3, lem3.5, lem3.2, lem5.5, lem6), which of them a scenario's
//! game form and reading keep (`scope`), their comparison with a run
//! ([`check`]) and a seeded search for runs that contradict them ([`hunt`]).
//!
//! # How Theta is computed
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

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use thiserror::Error;

use crate::graph::Graph;

pub mod analysis;
pub mod check;
pub mod hunt;
mod scope;

/// Default search budget for [`theta`], in nodes (about 15 s at most).
pub const DEFAULT_THETA_BUDGET: u64 = 50_000_000;

/// The most frontier agents the dynamic programming can hold (4 bits each).
const MAX_FRONTIER: usize = 16;

/// The most bytes of DP state kept at once.
const MAX_LIVE_BYTES: usize = 192 << 20;

/// Why a theoretical quantity could not be computed.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum TheoryError {
    /// Theta needs more search nodes than the budget allows. The message
    /// names the command line's `--theta-budget`; [`TheoryError::message_raising_budget_by`]
    /// words it for another way of setting the budget.
    #[error("{}", budget_message(*budget, *agents, *edges, *estimate, "--theta-budget"))]
    BudgetExceeded {
        /// The budget, in nodes.
        budget: u64,
        /// Agents of the block being solved.
        agents: usize,
        /// Edges of that block.
        edges: usize,
        /// The estimated nodes of that block.
        estimate: f64,
    },
    /// A number of the scenario is too large for exact arithmetic.
    #[error("{0} is too large to compute exactly; use smaller energies, horizon or period")]
    Overflow(String),
    /// Two computations that must agree do not: a bug, not bad input.
    #[error("internal error: {0}; please report it")]
    Internal(String),
}

impl TheoryError {
    /// True for problems of the input (exit status 2), false for bugs.
    #[must_use]
    pub fn is_user_error(&self) -> bool {
        !matches!(self, TheoryError::Internal(_))
    }

    /// The message, with Theta's budget raised by `how` instead of the
    /// command line's `--theta-budget` (the Python `theta_budget` argument).
    #[must_use]
    pub fn message_raising_budget_by(&self, how: &str) -> String {
        match *self {
            TheoryError::BudgetExceeded { budget, agents, edges, estimate } => {
                budget_message(budget, agents, edges, estimate, how)
            }
            _ => self.to_string(),
        }
    }
}

/// The message of [`TheoryError::BudgetExceeded`], `how` naming the way to
/// raise the budget.
fn budget_message(budget: u64, agents: usize, edges: usize, estimate: f64, how: &str) -> String {
    format!(
        "computing Theta exactly needs more than the budget of {budget} search nodes: the hardest part of the graph \
         is a block of {agents} agents and {edges} edges (estimated {estimate:.2e} nodes); use a smaller or sparser \
         graph, or raise the budget ({how}) if you can wait"
    )
}

// ---------------------------------------------------------------------------
// Edge connectivity.

/// lambda: the edge connectivity of `graph` (0 for one agent).
#[must_use]
pub fn edge_connectivity(graph: &Graph) -> usize {
    graph.edge_connectivity(graph.all_edges::<crate::bits::EdgeSet>())
}

pub use crate::graph::edge_connectivity_of;

// ---------------------------------------------------------------------------
// Theta.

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

/// Counts search nodes against the budget.
struct Meter {
    used: u64,
    budget: u64,
}

impl Meter {
    fn tick(&mut self, block: &Block, estimate: f64) -> Result<(), TheoryError> {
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
struct Block {
    n: usize,
    edges: Vec<(usize, usize)>,
}

/// The blocks (biconnected components, bridges included) of a graph, by
/// Tarjan's algorithm; isolated agents belong to none.
fn blocks(n: usize, edges: &[(usize, usize)]) -> Vec<Block> {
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
fn bell(k: usize) -> f64 {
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

/// Agents in maximum-adjacency order (each next agent has the most edges to
/// those before it), so that the partition search sees cut edges early.
fn max_adjacency_order(block: &Block) -> Vec<usize> {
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

fn adjacency(block: &Block) -> Vec<Vec<usize>> {
    let mut adj = vec![Vec::new(); block.n];
    for &(a, b) in &block.edges {
        adj[a].push(b);
        adj[b].push(a);
    }
    adj
}

/// Branch and bound over all partitions of the block's agents.
fn partition_search(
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

/// Blocks up to this many agents get the vertex order of least estimated
/// DP cost, found exactly by a dynamic programme over subsets (2^n n steps).
const EXACT_ORDER_MAX: usize = 20;

/// A vertex order for the frontier DP with its estimated cost; `None` when
/// the frontier would exceed 16 agents.
fn frontier_order(block: &Block) -> (Option<Vec<usize>>, f64) {
    if block.n <= EXACT_ORDER_MAX { best_order(block) } else { greedy_order(block) }
}

/// The estimated DP cost of introducing an agent with `edges_in` edges to
/// those before it when `open` agents are open: one pass over at most
/// Bell(open + 1) states per edge, plus one to introduce and one to forget.
fn step_cost(edges_in: usize, open: usize) -> f64 {
    #[expect(clippy::cast_precision_loss, reason = "a small count in an estimate")]
    let passes = (edges_in + 2) as f64;
    passes * bell(open + 1)
}

/// The order of least estimated cost: f(S) = min over v in S of
/// f(S - v) + step_cost(edges from v into S - v, open agents of S - v),
/// where the open agents of a set are those with a neighbour outside it.
fn best_order(block: &Block) -> (Option<Vec<usize>>, f64) {
    let n = block.n;
    let mut nbr = vec![0u32; n];
    for &(a, b) in &block.edges {
        nbr[a] |= 1 << b;
        nbr[b] |= 1 << a;
    }
    let full: u32 = if n == 32 { u32::MAX } else { (1u32 << n) - 1 };
    let size = 1usize << n;
    let mut cost = vec![f64::INFINITY; size];
    let mut open = vec![0u8; size];
    let mut last = vec![0u8; size];
    cost[0] = 0.0;
    for set in 1..=full {
        let s = set as usize;
        let outside = !set & full;
        open[s] =
            u8::try_from((0..n).filter(|&v| set >> v & 1 == 1 && nbr[v] & outside != 0).count()).unwrap_or(u8::MAX);
        let mut rest = set;
        while rest != 0 {
            let v = rest.trailing_zeros() as usize;
            rest &= rest - 1;
            let before = (set & !(1 << v)) as usize;
            let c = cost[before] + step_cost((nbr[v] & set).count_ones() as usize, usize::from(open[before]));
            if c < cost[s] {
                cost[s] = c;
                last[s] = u8::try_from(v).unwrap_or(0);
            }
        }
    }
    let mut order = Vec::with_capacity(n);
    let mut set = full;
    let mut widest = 0;
    while set != 0 {
        let v = usize::from(last[set as usize]);
        set &= !(1 << v);
        widest = widest.max(usize::from(open[set as usize]) + 1);
        order.push(v);
    }
    order.reverse();
    let total = cost[full as usize];
    if widest > MAX_FRONTIER { (None, f64::INFINITY) } else { (Some(order), total) }
}

/// A greedy order from the best start (each next agent the one that leaves
/// the fewest open agents), for blocks too large for [`best_order`].
fn greedy_order(block: &Block) -> (Option<Vec<usize>>, f64) {
    let n = block.n;
    let adj = adjacency(block);
    let mut best: (Option<Vec<usize>>, f64) = (None, f64::INFINITY);
    for start in 0..n {
        let mut introduced = vec![false; n];
        // Neighbours of each agent not yet introduced.
        let mut pending: Vec<usize> = adj.iter().map(Vec::len).collect();
        let mut frontier: Vec<usize> = Vec::new();
        let mut order = Vec::with_capacity(n);
        let mut cost = 0.0;
        let mut widest = 0;
        let mut next = Some(start);
        while let Some(v) = next {
            introduced[v] = true;
            order.push(v);
            frontier.push(v);
            let mut edges_in = 0;
            for &u in &adj[v] {
                pending[u] -= 1;
                if introduced[u] && u != v {
                    edges_in += 1;
                }
            }
            widest = widest.max(frontier.len());
            cost += step_cost(edges_in, frontier.len() - 1);
            frontier.retain(|&u| pending[u] > 0);
            // Next: the agent that leaves the smallest frontier, then the
            // one with most edges into it.
            next = (0..n).filter(|&u| !introduced[u]).min_by_key(|&u| {
                let into = adj[u].iter().filter(|&&w| introduced[w]).count();
                let closes = frontier.iter().filter(|&&w| pending[w] == 1 && adj[u].contains(&w)).count();
                let grows = usize::from(pending[u] > into);
                (frontier.len() + grows - closes, std::cmp::Reverse(into), u)
            });
        }
        if widest <= MAX_FRONTIER && cost < best.1 {
            best = (Some(order), cost);
        }
    }
    best
}

/// A fast hasher for the DP's `u64` keys.
#[derive(Default)]
struct KeyHasher(u64);

impl Hasher for KeyHasher {
    fn finish(&self) -> u64 {
        // SplitMix64's finaliser: every output bit depends on every key bit
        // (the table indexes buckets by the low bits).
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }
    fn write_u64(&mut self, x: u64) {
        self.0 = self.0.rotate_left(29) ^ x;
    }
}

type KeyMap = HashMap<u64, usize, BuildHasherDefault<KeyHasher>>;

/// DP states of one step: each frontier partition (canonical labels, 4 bits
/// per frontier position) with, for c = 0..stride, the fewest edges removed
/// so far for c finished components (`u8::MAX`: unreachable).
struct Layer {
    index: KeyMap,
    keys: Vec<u64>,
    values: Vec<u8>,
    stride: usize,
}

impl Layer {
    fn new(stride: usize) -> Self {
        Layer { index: KeyMap::default(), keys: Vec::new(), values: Vec::new(), stride }
    }

    fn len(&self) -> usize {
        self.keys.len()
    }

    fn row(&self, i: usize) -> &[u8] {
        &self.values[i * self.stride..(i + 1) * self.stride]
    }

    /// Merges `row`, shifted by `shift` finished components and `extra`
    /// removed edges, into the state `key` (keeping the minimum).
    fn merge(&mut self, key: u64, row: &[u8], shift: usize, extra: u8) {
        let stride = self.stride;
        let i = if let Some(&i) = self.index.get(&key) {
            i
        } else {
            let i = self.keys.len();
            self.index.insert(key, i);
            self.keys.push(key);
            self.values.resize(self.values.len() + stride, u8::MAX);
            i
        };
        let target = &mut self.values[i * stride..(i + 1) * stride];
        for (c, &r) in row.iter().enumerate() {
            if r != u8::MAX && c + shift < stride {
                let v = r.saturating_add(extra);
                if v < target[c + shift] {
                    target[c + shift] = v;
                }
            }
        }
    }
}

fn label(key: u64, pos: usize) -> usize {
    usize::try_from(key >> (4 * pos) & 0xF).unwrap_or(0)
}

/// Canonical form (labels renumbered by first appearance) of `labels`.
fn canonical(labels: impl Iterator<Item = usize>) -> u64 {
    let mut map = [u64::MAX; MAX_FRONTIER];
    let mut next = 0;
    let mut key = 0u64;
    for (pos, l) in labels.enumerate() {
        if map[l] == u64::MAX {
            map[l] = next;
            next += 1;
        }
        key |= map[l] << (4 * pos);
    }
    key
}

/// The labels of a key's first `len` positions.
fn decode(key: u64, len: usize) -> impl Iterator<Item = usize> {
    (0..len).map(move |p| label(key, p))
}

/// The frontier dynamic programming over a vertex order.
fn frontier_dp(block: &Block, order: &[usize], estimate: f64, meter: &mut Meter) -> Result<Vec<usize>, TheoryError> {
    let n = block.n;
    let adj = adjacency(block);
    let mut introduced = vec![false; n];
    let mut pending: Vec<usize> = adj.iter().map(Vec::len).collect();
    let mut frontier: Vec<usize> = Vec::new();
    let mut forgotten = 0;
    let mut layer = Layer::new(1);
    layer.merge(0, &[0], 0, 0);
    let budget = meter.budget;
    let check_size = |layer: &Layer| {
        if layer.values.len() + layer.keys.len() * 24 > MAX_LIVE_BYTES {
            Err(TheoryError::BudgetExceeded { budget, agents: block.n, edges: block.edges.len(), estimate })
        } else {
            Ok(())
        }
    };
    for &v in order {
        // Introduce v as a new singleton component at the end of the frontier.
        let pos_v = frontier.len();
        frontier.push(v);
        let mut next = Layer::new(layer.stride);
        for i in 0..layer.len() {
            meter.tick(block, estimate)?;
            let key = layer.keys[i];
            let fresh = decode(key, pos_v).max().map_or(0, |l| l + 1);
            next.merge(key | (fresh as u64) << (4 * pos_v), layer.row(i), 0, 0);
        }
        layer = next;
        introduced[v] = true;
        for &u in &adj[v] {
            pending[u] -= 1;
        }
        // Its edges to agents already introduced: keep or remove each.
        for &u in &adj[v] {
            if !introduced[u] || u == v {
                continue;
            }
            let pu = frontier.iter().position(|&w| w == u).unwrap_or(0);
            let mut next = Layer::new(layer.stride);
            for i in 0..layer.len() {
                meter.tick(block, estimate)?;
                let key = layer.keys[i];
                let row = layer.row(i);
                next.merge(key, row, 0, 1);
                let (lu, lv) = (label(key, pu), label(key, pos_v));
                if lu == lv {
                    next.merge(key, row, 0, 0);
                } else {
                    let (keep, drop) = (lu.min(lv), lu.max(lv));
                    let labels = decode(key, frontier.len()).map(|l| if l == drop { keep } else { l });
                    next.merge(canonical(labels), row, 0, 0);
                }
            }
            layer = next;
            check_size(&layer)?;
        }
        // Forget every frontier agent with no neighbour left to introduce.
        while let Some(pos) = frontier.iter().position(|&w| pending[w] == 0 && introduced[w]) {
            forgotten += 1;
            let mut next = Layer::new(forgotten + 1);
            for i in 0..layer.len() {
                meter.tick(block, estimate)?;
                let key = layer.keys[i];
                let mine = label(key, pos);
                let alone = decode(key, frontier.len()).filter(|&l| l == mine).count() == 1;
                let rest = decode(key, frontier.len()).enumerate().filter(|&(p, _)| p != pos).map(|(_, l)| l);
                next.merge(canonical(rest), layer.row(i), usize::from(alone), 0);
            }
            layer = next;
            frontier.remove(pos);
            check_size(&layer)?;
        }
    }
    let mut profile = vec![usize::MAX; n + 1];
    if layer.len() == 1 {
        for (c, &r) in layer.row(0).iter().enumerate() {
            if r != u8::MAX && c <= n {
                profile[c] = usize::from(r);
            }
        }
    }
    profile[0] = usize::MAX;
    Ok(profile)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::families;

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

    #[test]
    #[expect(clippy::float_cmp, reason = "small Bell numbers are exact in a double")]
    fn bell_numbers() {
        assert_eq!(bell(0), 1.0);
        assert_eq!(bell(5), 52.0);
        assert_eq!(bell(11), 678_570.0);
    }
}
