//! The rules of one attack/recovery game (paper Secs. 2-4), apart from any
//! search strategy.
//!
//! A game covers h steps. At each step the attacker, with available energy
//! e_A, picks disjoint strong and normal edge sets (S, N) of cost
//! beta_strong |S| + beta |N| <= e_A; the defender, seeing them, picks
//! D subset of N of cost beta_D |D| <= e_D. The step removes
//! R = S + (N \ D) from G, moves the agents one consensus step over G minus R,
//! pays the attacker r = a z - b c, and recharges both players by rho.
//! This module owns these rules and MODEL.md's tie-break; the solvers in
//! [`crate::solver`] only search.

use std::cmp::Ordering;

use crate::dynamics::consensus_step;
use crate::energy::Energy;
use crate::graph::{EdgeSet, Graph, Subsets};
use crate::payoff::{ZLaplacian, stage_payoff, state_difference, utilities_equal};

/// The attacker's energy parameters (Sec. 2.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AttackerParams {
    /// Initial energy kappa_A.
    pub kappa: Energy,
    /// Recharge per step rho_A.
    pub rho: Energy,
    /// Cost of a normal attack on one edge for one step.
    pub beta: Energy,
    /// Cost of a strong attack on one edge for one step.
    pub beta_strong: Energy,
}

/// The defender's energy parameters (Sec. 2.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DefenderParams {
    /// Initial energy kappa_D.
    pub kappa: Energy,
    /// Recharge per step rho_D.
    pub rho: Energy,
    /// Cost of recovering one edge for one step.
    pub beta: Energy,
}

/// Everything a solver needs to know about the game: network, payoff
/// weights, horizon and both players' parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// The network G.
    pub graph: Graph,
    /// Weight of the state difference z in the utility.
    pub a: f64,
    /// Weight of the agent-group index c in the utility.
    pub b: f64,
    /// Horizon h of every game (steps looked ahead).
    pub horizon: usize,
    /// Laplacian used in z.
    pub z_laplacian: ZLaplacian,
    /// Attacker parameters.
    pub attacker: AttackerParams,
    /// Defender parameters.
    pub defender: DefenderParams,
}

/// The position at the start of a step, before the attacker moves.
#[derive(Clone, Debug, PartialEq)]
pub struct State {
    /// Agent states x\[k\].
    pub x: Vec<f64>,
    /// Attacker's available energy e_A\[k\].
    pub e_a: Energy,
    /// Defender's available energy e_D\[k\].
    pub e_d: Energy,
}

/// The attacker's move at one step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct Attack {
    /// Strongly jammed edges S (cannot be recovered).
    pub strong: EdgeSet,
    /// Normally jammed edges N (disjoint from S).
    pub normal: EdgeSet,
}

/// Both players' moves at one step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct StepActions {
    /// Strongly jammed edges S.
    pub strong: EdgeSet,
    /// Normally jammed edges N.
    pub normal: EdgeSet,
    /// Recovered edges D, a subset of N.
    pub recovered: EdgeSet,
}

impl StepActions {
    /// The edges missing from G^D: S plus the unrecovered part of N.
    #[must_use]
    pub fn removed(&self) -> EdgeSet {
        self.strong | (self.normal & !self.recovered)
    }

    /// The attacker's part.
    #[must_use]
    pub fn attack(&self) -> Attack {
        Attack { strong: self.strong, normal: self.normal }
    }
}

/// What one step produces besides the next state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StageOutcome {
    /// z_k, the state difference of x\[k+1\].
    pub z: f64,
    /// c(G^D_k), the agent-group index.
    pub group_index: i64,
    /// Number of groups of G^D_k.
    pub groups: usize,
    /// r_k = a z_k - b c(G^D_k), the attacker's stage payoff.
    pub payoff: f64,
}

/// A total order on the attacker's moves encoding MODEL.md's tie-break:
/// among tied moves the smallest key is played.
pub type AttackKey = (i128, i128, EdgeSet, EdgeSet);

/// A total order on the defender's moves encoding MODEL.md's tie-break.
pub type DefenseKey = (i64, EdgeSet);

fn popcount(set: EdgeSet) -> u64 {
    u64::from(set.count_ones())
}

/// A count of edges (at most 64) as `u32`.
fn count_u32(count: u64) -> u32 {
    u32::try_from(count).unwrap_or(u32::MAX)
}

impl Model {
    /// Number of edges m.
    #[must_use]
    pub fn m(&self) -> usize {
        self.graph.m()
    }

    /// The attacker's cost beta_strong |S| + beta |N|.
    #[must_use]
    pub fn attack_cost(&self, attack: Attack) -> Energy {
        self.attacker.beta_strong.saturating_mul(popcount(attack.strong))
            + self.attacker.beta.saturating_mul(popcount(attack.normal))
    }

    /// The defender's cost beta_D |D|.
    #[must_use]
    pub fn defense_cost(&self, recovered: EdgeSet) -> Energy {
        self.defender.beta.saturating_mul(popcount(recovered))
    }

    fn m_u64(&self) -> u64 {
        self.m() as u64
    }

    /// MODEL.md: the attacker is rich, with `steps_left` steps left in the
    /// game (this one included), iff rho_A >= beta_strong m or
    /// e_A >= steps_left beta_strong m.
    #[must_use]
    pub fn attacker_rich(&self, e_a: Energy, steps_left: usize) -> bool {
        let all = self.attacker.beta_strong.saturating_mul(self.m_u64());
        self.attacker.rho >= all || e_a >= all.saturating_mul(steps_left as u64)
    }

    /// MODEL.md: the defender is rich iff rho_D >= beta_D m or
    /// e_D >= steps_left beta_D m.
    #[must_use]
    pub fn defender_rich(&self, e_d: Energy, steps_left: usize) -> bool {
        let all = self.defender.beta.saturating_mul(self.m_u64());
        self.defender.rho >= all || e_d >= all.saturating_mul(steps_left as u64)
    }

    /// The tie-break key of an attack: not rich (save energy), the smallest
    /// (cost, |S|+|N|, S, N); rich, the smallest (-(|S|+|N|), cost, S, N).
    #[must_use]
    pub fn attack_key(&self, attack: Attack, rich: bool) -> AttackKey {
        let count = i128::from(attack.strong.count_ones() + attack.normal.count_ones());
        let cost = self.attack_cost(attack).raw();
        if rich { (-count, cost, attack.strong, attack.normal) } else { (cost, count, attack.strong, attack.normal) }
    }

    /// The tie-break key of a recovery: not rich, the smallest (|D|, D);
    /// rich, the smallest (-|D|, D).
    #[must_use]
    pub fn defense_key(recovered: EdgeSet, rich: bool) -> DefenseKey {
        let count = i64::from(recovered.count_ones());
        (if rich { -count } else { count }, recovered)
    }

    /// Every affordable attack with energy `e_a`, in no particular order.
    #[must_use]
    pub fn attacks(&self, e_a: Energy) -> Vec<Attack> {
        let all = self.graph.all_edges();
        let m = u64::from(all.count_ones());
        let mut out = Vec::new();
        let max_strong = e_a.units_of(self.attacker.beta_strong).min(m);
        for s_count in 0..=max_strong {
            let left = e_a - self.attacker.beta_strong.saturating_mul(s_count);
            let max_normal = left.units_of(self.attacker.beta).min(m - s_count);
            for strong in Subsets::new(all, count_u32(s_count)) {
                for n_count in 0..=max_normal {
                    out.extend(Subsets::new(all & !strong, count_u32(n_count)).map(|normal| Attack { strong, normal }));
                }
            }
        }
        out
    }

    /// Every affordable recovery of (a subset of) `normal` with energy `e_d`,
    /// by increasing size.
    pub fn defenses(&self, normal: EdgeSet, e_d: Energy) -> impl Iterator<Item = EdgeSet> + use<> {
        let max = count_u32(e_d.units_of(self.defender.beta).min(popcount(normal)));
        (0..=max).flat_map(move |count| Subsets::new(normal, count))
    }

    /// Plays one step from `state`: returns the outcome and writes the next
    /// state into `next` (energies recharged by rho, costs paid).
    pub fn apply(&self, state: &State, actions: StepActions, next: &mut State) -> StageOutcome {
        let removed = actions.removed();
        let active = self.graph.all_edges() & !removed;
        next.x.resize(state.x.len(), 0.0);
        consensus_step(&self.graph, &state.x, active, &mut next.x);
        next.e_a = state.e_a - self.attack_cost(actions.attack()) + self.attacker.rho;
        next.e_d = state.e_d - self.defense_cost(actions.recovered) + self.defender.rho;
        self.outcome(&next.x, active)
    }

    /// The stage outcome of reaching states `x_next` over the subgraph `active`.
    #[must_use]
    pub fn outcome(&self, x_next: &[f64], active: EdgeSet) -> StageOutcome {
        let z = state_difference(&self.graph, self.z_laplacian, x_next);
        let (group_index, groups) = self.graph.group_stats(active);
        StageOutcome { z, group_index, groups, payoff: stage_payoff(self.a, self.b, z, group_index) }
    }
}

/// Picks the move a maximising player plays, by MODEL.md's rule: the best
/// value M, then among the moves whose value equals M within tolerance the
/// smallest key. Returns the position of that move in `options` and M.
///
/// The minimising player (the defender, maximising -U^A) uses
/// [`choose_min`]. Both return `None` only for an empty list.
pub fn choose_max<K: Ord>(options: &[(K, f64)]) -> Option<(usize, f64)> {
    let best = options.iter().map(|o| o.1).fold(f64::NEG_INFINITY, f64::max);
    pick_tied(options, best)
}

/// As [`choose_max`], for the player minimising the attacker's utility.
pub fn choose_min<K: Ord>(options: &[(K, f64)]) -> Option<(usize, f64)> {
    let best = options.iter().map(|o| o.1).fold(f64::INFINITY, f64::min);
    pick_tied(options, best)
}

fn pick_tied<K: Ord>(options: &[(K, f64)], best: f64) -> Option<(usize, f64)> {
    options
        .iter()
        .enumerate()
        .filter(|(_, o)| utilities_equal(o.1, best))
        .min_by(|a, b| a.1.0.cmp(&b.1.0).then(Ordering::Equal))
        .map(|(i, _)| (i, best))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tie_break_picks_smallest_key_among_near_equal() {
        let opts = [((3, 0u64), 1.0), ((1, 0), 1.0 - 1e-12), ((0, 0), 0.5)];
        assert_eq!(choose_max(&opts), Some((1, 1.0)));
        assert_eq!(choose_min(&opts), Some((2, 0.5)));
        assert_eq!(choose_max::<u8>(&[]), None);
    }
}
