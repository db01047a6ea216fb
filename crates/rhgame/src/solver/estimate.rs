//! The size of the brute-force game tree (Sec. 4: "at most 3^|E| 2^|E| h
//! combinations"), computed from the budgets alone, so that a search too
//! large to finish is refused before it starts.
//!
//! At one step, the number of affordable move pairs depends only on the
//! players' energies: sum over strong, normal and recovered counts
//! (s, n, d) with beta_s s + beta n <= e_A and beta_D d <= e_D of
//! C(m, s) C(m - s, n) C(n, d). The tree size T satisfies
//! T(e_A, e_D, steps) = sum over those (s, n, d) of multiplicity x
//! (1 + T(next energies, steps - 1)). It is computed exactly by memoised
//! recursion over energies while that stays small, and bounded from above
//! (players that never spend) otherwise.

use std::collections::HashMap;

use crate::bits::binomial;
use crate::energy::Energy;
use crate::game::{Model, State};

/// The affordable (s, n, d) count triples at one step with their multiplicity.
fn move_classes(model: &Model, e_a: Energy, e_d: Energy) -> Vec<(u64, u64, u64, f64)> {
    let m = model.attackable_count() as u64;
    let mut out = Vec::new();
    for s in 0..=model.max_strong(e_a) {
        for n in 0..=model.max_normal(e_a, s) {
            let max_d = model.max_recoveries(e_d).min(n);
            for d in 0..=max_d {
                out.push((s, n, d, binomial(m, s) * binomial(m - s, n) * binomial(n, d)));
            }
        }
    }
    out
}

/// Number of attacker moves affordable with `e_a` (|S|, |N| counted with
/// multiplicity), an upper bound on any search's branching at one node.
#[must_use]
pub fn attack_count(model: &Model, e_a: Energy) -> f64 {
    let mut seen = 0.0;
    for (_, _, d, count) in move_classes(model, e_a, Energy::ZERO) {
        debug_assert_eq!(d, 0);
        seen += count;
    }
    seen
}

const MEMO_LIMIT: usize = 50_000;

/// Nodes (steps evaluated) of the full brute-force tree of the game that
/// starts at `root`: exact while cheap to count, otherwise an upper bound.
#[must_use]
pub fn brute_tree_size(model: &Model, root: &State) -> f64 {
    brute_tree(model, root).0
}

/// As [`brute_tree_size`], with `true` when the count is exact (`false`:
/// an upper bound).
#[must_use]
pub fn brute_tree(model: &Model, root: &State) -> (f64, bool) {
    let mut memo = HashMap::new();
    match exact_size(model, root.e_a, root.e_d, model.horizon, &mut memo) {
        Some(size) => (size, true),
        None => (upper_bound(model, root), false),
    }
}

/// The most attacker moves a search can list at each depth of the game at
/// `root`: entry l is the number of moves affordable with the energy the
/// attacker has at step l of the game if it never spends.
#[must_use]
pub fn attack_counts_by_depth(model: &Model, root: &State) -> Vec<f64> {
    (0..model.horizon as u64).map(|level| attack_count(model, model.attacker_energy_saving(root.e_a, level))).collect()
}

fn exact_size(
    model: &Model,
    e_a: Energy,
    e_d: Energy,
    steps: usize,
    memo: &mut HashMap<(Energy, Energy, usize), f64>,
) -> Option<f64> {
    if steps == 0 {
        return Some(0.0);
    }
    if let Some(&v) = memo.get(&(e_a, e_d, steps)) {
        return Some(v);
    }
    if memo.len() > MEMO_LIMIT {
        return None;
    }
    let mut total = 0.0;
    for (s, n, d, count) in move_classes(model, e_a, e_d) {
        let (next_a, next_d) = model.next_energies(e_a, e_d, model.attack_cost_of(s, n), model.defense_cost_of(d));
        total += count * (1.0 + exact_size(model, next_a, next_d, steps - 1, memo)?);
    }
    memo.insert((e_a, e_d, steps), total);
    Some(total)
}

/// Players that never spend have the most moves: bound each level by the
/// moves affordable with all energy saved so far.
fn upper_bound(model: &Model, root: &State) -> f64 {
    let mut total = 0.0;
    let mut paths = 1.0;
    for level in 0..model.horizon as u64 {
        let e_a = model.attacker_energy_saving(root.e_a, level);
        let e_d = model.defender_energy_saving(root.e_d, level);
        let width: f64 = move_classes(model, e_a, e_d).iter().map(|c| c.3).sum();
        paths *= width;
        total += paths;
    }
    total
}
