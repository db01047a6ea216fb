//! Frontier dynamic programming, the other exact solver of a block's
//! profile r_B(c) (`theta.rs`): along a vertex order (a path decomposition
//! chosen to keep the frontier small), the state is the partition of the
//! frontier agents into components of the kept edges seen so far, and for
//! each state and each number c of finished components the fewest edges
//! removed. At most sum_i Bell(f_i) states, f_i the frontier sizes.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use super::blocks::{Block, Meter, adjacency, bell};
use super::error::TheoryError;

/// The most frontier agents the dynamic programming can hold (4 bits each).
const MAX_FRONTIER: usize = 16;

/// The most bytes of DP state kept at once.
const MAX_LIVE_BYTES: usize = 192 << 20;

/// Blocks up to this many agents get the vertex order of least estimated
/// DP cost, found exactly by a dynamic programme over subsets (2^n n steps).
const EXACT_ORDER_MAX: usize = 20;

/// A vertex order for the frontier DP with its estimated cost; `None` when
/// the frontier would exceed 16 agents.
pub(super) fn frontier_order(block: &Block) -> (Option<Vec<usize>>, f64) {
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
pub(super) fn frontier_dp(
    block: &Block,
    order: &[usize],
    estimate: f64,
    meter: &mut Meter,
) -> Result<Vec<usize>, TheoryError> {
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
