//! The rules of one attack/recovery game (paper Secs. 2-4), apart from any
//! search strategy: the one object every solver consults.
//!
//! A game covers h steps. At each step the attacker, with available energy
//! e_A, picks disjoint strong and normal edge sets (S, N) of cost
//! beta_strong |S| + beta |N| <= e_A; the defender, seeing them, picks
//! D subset of N of cost beta_D |D| <= e_D. The step removes
//! R = S + (N \ D) from G, moves the agents one consensus step over G minus R,
//! pays the attacker r = a z - b c, and recharges both players by rho.
//! [`Model`] answers every question the rules decide: the feasible moves and
//! their costs, the energy update, the stage payoff, docs/MODEL.md's
//! tie-break (keys, the "rich" test, the tolerance) and the bounds a search
//! may use (its `bound` module), under the reading of the paper's open choices in
//! [`Reading`]. The solvers in [`crate::solver`] only search.

use std::cmp::Ordering;

use crate::bits::{Bits, EdgeSet, Subsets};
use crate::dynamics::consensus_step;
use crate::energy::Energy;
use crate::graph::Graph;
use crate::payoff::{ZLaplacian, stage_payoff, state_difference};

pub(crate) mod bound;
pub mod reading;
mod timing;

pub use reading::{GroupIndex, LastGame, Reading, Supply, Ties, WeightsScheme, ZState};
pub use timing::{Clock, Player, Timing};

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
    /// The reading of the paper's open choices.
    pub reading: Reading,
    /// The players' own utilities when the game is not zero-sum (`None`:
    /// the defender's utility is -r, docs/MODEL.md "Payoffs").
    pub general: Option<GeneralSum>,
    /// The edges the attacker may jam (`None`: every edge). The bounded
    /// solver plays the restricted game of a candidate set
    /// (docs/MODEL.md, "The bounded solver"); the rest of the rules, the
    /// "rich" test included, are those of the whole network.
    pub attackable: Option<EdgeSet>,
}

/// A player's stage utility weights in a general-sum game (docs/MODEL.md,
/// "General-sum utilities").
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Utility {
    /// Weight of the state difference z.
    pub a: f64,
    /// Weight of the agent-group index c.
    pub b: f64,
    /// Weight of the player's own energy cost at the step.
    pub cost_weight: f64,
}

/// The utilities of a general-sum game: the attacker's
/// r^A = a z - b c - w_A cost_A (a and b of [`Model`]) and the defender's
/// r^D = -a_D z + b_D c - w_D cost_D.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GeneralSum {
    /// w_A, the weight of the attacker's cost in its utility.
    pub attacker_cost_weight: f64,
    /// a_D, b_D and w_D.
    pub defender: Utility,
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

/// The attacks of [`Model::attacks_by_key`], in increasing key order.
#[derive(Debug)]
pub struct AttacksByKey<'m, B: Bits> {
    model: &'m Model,
    /// The groups of (|S|, |N|) classes still to come, the next one last.
    groups: Vec<Vec<(u64, u64)>>,
    /// The current group's attacks, in key order, and the next to give.
    buffer: Vec<Attack<B>>,
    next: usize,
}

impl<B: Bits> Iterator for AttacksByKey<'_, B> {
    type Item = Attack<B>;

    fn next(&mut self) -> Option<Attack<B>> {
        while self.next == self.buffer.len() {
            let group = self.groups.pop()?;
            self.buffer.clear();
            self.next = 0;
            let all: B = self.model.attackable();
            for &(s_count, n_count) in &group {
                for strong in Subsets::new(all, count_u32(s_count)) {
                    self.buffer.extend(
                        Subsets::new(all & !strong, count_u32(n_count)).map(|normal| Attack { strong, normal }),
                    );
                }
            }
            if group.len() > 1 {
                self.buffer.sort_unstable_by_key(|a| (a.strong, a.normal));
            }
        }
        let attack = self.buffer[self.next];
        self.next += 1;
        Some(attack)
    }
}

/// The attacker's move at one step (edge sets of width `B`; what a run
/// reports uses the widest, [`EdgeSet`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct Attack<B = EdgeSet> {
    /// Strongly jammed edges S (cannot be recovered).
    pub strong: B,
    /// Normally jammed edges N (disjoint from S).
    pub normal: B,
}

impl<B: Bits> Attack<B> {
    /// The same move with edge sets of another width.
    #[must_use]
    pub fn to<C: Bits>(self) -> Attack<C> {
        Attack { strong: self.strong.to(), normal: self.normal.to() }
    }
}

/// Both players' moves at one step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct StepActions<B = EdgeSet> {
    /// Strongly jammed edges S.
    pub strong: B,
    /// Normally jammed edges N.
    pub normal: B,
    /// Recovered edges D, a subset of N.
    pub recovered: B,
}

impl<B: Bits> StepActions<B> {
    /// The attack `attack` and the reply `recovered`.
    #[must_use]
    pub fn of(attack: Attack<B>, recovered: B) -> Self {
        StepActions { strong: attack.strong, normal: attack.normal, recovered }
    }

    /// The edges missing from G^D: S plus the unrecovered part of N.
    #[must_use]
    pub fn removed(&self) -> B {
        self.strong | (self.normal & !self.recovered)
    }

    /// The attacker's part.
    #[must_use]
    pub fn attack(&self) -> Attack<B> {
        Attack { strong: self.strong, normal: self.normal }
    }

    /// The same moves with edge sets of another width.
    #[must_use]
    pub fn to<C: Bits>(self) -> StepActions<C> {
        StepActions { strong: self.strong.to(), normal: self.normal.to(), recovered: self.recovered.to() }
    }
}

/// What one step produces besides the next state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StageOutcome {
    /// z_k, the state difference of x\[k+1\] (of x\[k\] under
    /// `model.z_state = "current"`).
    pub z: f64,
    /// c(G^D_k), the agent-group index.
    pub group_index: i64,
    /// Number of groups of G^D_k.
    pub groups: usize,
    /// r_k = a z_k - b c(G^D_k), the attacker's stage payoff (minus its
    /// weighted cost in a general-sum game).
    pub payoff: f64,
    /// The defender's stage payoff: -r_k, or r^D_k in a general-sum game.
    pub defender_payoff: f64,
}

/// A total order on the attacker's moves encoding MODEL.md's tie-break:
/// among tied moves the smallest key is played.
pub type AttackKey<B = EdgeSet> = (i128, i128, B, B);

/// A total order on the defender's moves encoding MODEL.md's tie-break.
pub type DefenseKey<B = EdgeSet> = (i64, B);

fn popcount<B: Bits>(set: B) -> u64 {
    u64::from(set.count())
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

    fn m_u64(&self) -> u64 {
        self.m() as u64
    }

    /// The edges the attacker may jam: every edge, or the candidate set of
    /// a restricted game.
    #[must_use]
    pub fn attackable<B: Bits>(&self) -> B {
        let all = self.graph.all_edges::<B>();
        self.attackable.map_or(all, |set| set.to::<B>() & all)
    }

    /// How many edges the attacker may jam.
    #[must_use]
    pub fn attackable_count(&self) -> usize {
        self.attackable.map_or(self.m(), |set| (set & self.graph.all_edges::<EdgeSet>()).count() as usize)
    }

    // -- energy (Sec. 2.2) ------------------------------------------------

    /// The energies available at step 0: kappa, or kappa + rho when each
    /// step's supply arrives before its actions.
    #[must_use]
    pub fn initial_energies(&self) -> (Energy, Energy) {
        match self.reading.supply {
            Supply::AfterStep => (self.attacker.kappa, self.defender.kappa),
            Supply::BeforeStep => (self.attacker.kappa + self.attacker.rho, self.defender.kappa + self.defender.rho),
        }
    }

    /// The state at step 0 from the initial agent states `x0`.
    #[must_use]
    pub fn initial_state(&self, x0: &[f64]) -> State {
        let (e_a, e_d) = self.initial_energies();
        State { x: x0.to_vec(), e_a, e_d }
    }

    /// The attacker's cost of `strong` strong and `normal` normal jams:
    /// beta_strong |S| + beta |N|.
    #[must_use]
    pub fn attack_cost_of(&self, strong: u64, normal: u64) -> Energy {
        self.attacker.beta_strong.saturating_mul(strong) + self.attacker.beta.saturating_mul(normal)
    }

    /// The defender's cost of `recovered` recoveries: beta_D |D|.
    #[must_use]
    pub fn defense_cost_of(&self, recovered: u64) -> Energy {
        self.defender.beta.saturating_mul(recovered)
    }

    /// The attacker's cost beta_strong |S| + beta |N|.
    #[must_use]
    pub fn attack_cost<B: Bits>(&self, attack: Attack<B>) -> Energy {
        self.attack_cost_of(popcount(attack.strong), popcount(attack.normal))
    }

    /// The defender's cost beta_D |D|.
    #[must_use]
    pub fn defense_cost<B: Bits>(&self, recovered: B) -> Energy {
        self.defense_cost_of(popcount(recovered))
    }

    /// The energies at the next step after spending `attack_cost` and
    /// `defense_cost` from (`e_a`, `e_d`): what is left plus each recharge.
    #[must_use]
    pub fn next_energies(
        &self,
        e_a: Energy,
        e_d: Energy,
        attack_cost: Energy,
        defense_cost: Energy,
    ) -> (Energy, Energy) {
        (e_a - attack_cost + self.attacker.rho, e_d - defense_cost + self.defender.rho)
    }

    /// The most energy the attacker can have `steps` steps after having
    /// `e_a`: all of it saved.
    #[must_use]
    pub fn attacker_energy_saving(&self, e_a: Energy, steps: u64) -> Energy {
        e_a + self.attacker.rho.saturating_mul(steps)
    }

    /// The most energy the defender can have `steps` steps after having
    /// `e_d`: all of it saved.
    #[must_use]
    pub fn defender_energy_saving(&self, e_d: Energy, steps: u64) -> Energy {
        e_d + self.defender.rho.saturating_mul(steps)
    }

    /// The most strong jams energy `e_a` affords (at most the attackable
    /// edges).
    #[must_use]
    pub fn max_strong(&self, e_a: Energy) -> u64 {
        e_a.units_of(self.attacker.beta_strong).min(self.attackable_count() as u64)
    }

    /// The most normal jams energy `e_a` affords besides `strong` strong
    /// ones (at most the m - `strong` edges left).
    #[must_use]
    pub fn max_normal(&self, e_a: Energy, strong: u64) -> u64 {
        let left = e_a - self.attacker.beta_strong.saturating_mul(strong);
        left.units_of(self.attacker.beta).min((self.attackable_count() as u64).saturating_sub(strong))
    }

    /// The most edges energy `e_a` can jam at once, strongly or normally.
    #[must_use]
    pub fn max_jammed(&self, e_a: Energy) -> usize {
        let cheapest = self.attacker.beta.min(self.attacker.beta_strong);
        usize::try_from(e_a.units_of(cheapest)).unwrap_or(usize::MAX).min(self.attackable_count())
    }

    /// The most of `jammed` edges energy `e_a` can jam strongly (the rest
    /// normally), or `None` when it cannot jam them all.
    #[must_use]
    pub fn most_strong(&self, jammed: u64, e_a: Energy) -> Option<u64> {
        (0..=jammed).rev().find(|&s| self.attack_cost_of(s, jammed - s) <= e_a)
    }

    /// The most recoveries energy `e_d` affords.
    #[must_use]
    pub fn max_recoveries(&self, e_d: Energy) -> u64 {
        e_d.units_of(self.defender.beta)
    }

    // -- the tie-break (Sec. 4) ---------------------------------------------

    /// docs/MODEL.md: the attacker is rich, with `steps_left` steps left in
    /// the game (this one included), iff rho_A >= beta_strong m or
    /// e_A >= steps_left beta_strong m; `model.attacker_ties` may make it
    /// never, always, or also at the last step rich.
    #[must_use]
    pub fn attacker_rich(&self, e_a: Energy, steps_left: usize) -> bool {
        let all = self.attacker.beta_strong.saturating_mul(self.m_u64());
        let paper = || self.attacker.rho >= all || e_a >= all.saturating_mul(steps_left as u64);
        rich(self.reading.attacker_ties, steps_left, paper)
    }

    /// docs/MODEL.md: the defender is rich iff rho_D >= beta_D m or
    /// e_D >= steps_left beta_D m, as `model.defender_ties` reads it.
    #[must_use]
    pub fn defender_rich(&self, e_d: Energy, steps_left: usize) -> bool {
        let all = self.defender.beta.saturating_mul(self.m_u64());
        let paper = || self.defender.rho >= all || e_d >= all.saturating_mul(steps_left as u64);
        rich(self.reading.defender_ties, steps_left, paper)
    }

    /// The tie-break key of an attack: not rich (save energy), the smallest
    /// (cost, |S|+|N|, S, N); rich, the smallest (-(|S|+|N|), cost, S, N).
    #[must_use]
    pub fn attack_key<B: Bits>(&self, attack: Attack<B>, rich: bool) -> AttackKey<B> {
        let count = i128::from(attack.strong.count() + attack.normal.count());
        let cost = self.attack_cost(attack).raw();
        if rich { (-count, cost, attack.strong, attack.normal) } else { (cost, count, attack.strong, attack.normal) }
    }

    /// The tie-break key of a recovery: not rich, the smallest (|D|, D);
    /// rich, the smallest (-|D|, D).
    #[must_use]
    pub fn defense_key<B: Bits>(recovered: B, rich: bool) -> DefenseKey<B> {
        let count = i64::from(recovered.count());
        (if rich { -count } else { count }, recovered)
    }

    /// docs/MODEL.md's equality of utilities: |u - v| <= tol max(1, |u|, |v|)
    /// with tol = `model.tie_tolerance` (0: exact equality).
    #[must_use]
    pub fn utilities_equal(&self, u: f64, v: f64) -> bool {
        within(self.reading.tie_tolerance, u, v)
    }

    /// A distance below `value` that clears every utility tied with it: a
    /// search window (value - margin, ...) decides "tied or not".
    #[must_use]
    pub fn tie_margin(&self, value: f64) -> f64 {
        (2.0 * self.reading.tie_tolerance).max(1e-12) * 1f64.max(value.abs())
    }

    /// Picks the move a maximising player plays, by docs/MODEL.md's rule:
    /// the best value M, then among the moves whose value equals M within
    /// tolerance the smallest key. Returns the position of that move in
    /// `options` and M; `None` only for an empty list.
    pub fn choose_max<K: Ord>(&self, options: &[(K, f64)]) -> Option<(usize, f64)> {
        let best = options.iter().map(|o| o.1).fold(f64::NEG_INFINITY, f64::max);
        self.pick_tied(options, best)
    }

    /// As [`Model::choose_max`], for the player minimising the attacker's
    /// utility.
    pub fn choose_min<K: Ord>(&self, options: &[(K, f64)]) -> Option<(usize, f64)> {
        let best = options.iter().map(|o| o.1).fold(f64::INFINITY, f64::min);
        self.pick_tied(options, best)
    }

    fn pick_tied<K: Ord>(&self, options: &[(K, f64)], best: f64) -> Option<(usize, f64)> {
        options
            .iter()
            .enumerate()
            .filter(|(_, o)| self.utilities_equal(o.1, best))
            .min_by(|a, b| a.1.0.cmp(&b.1.0).then(Ordering::Equal))
            .map(|(i, _)| (i, best))
    }

    // -- moves (Secs. 2, 4) -------------------------------------------------

    /// Every affordable attack with energy `e_a`, in no particular order.
    #[must_use]
    pub fn attacks<B: Bits>(&self, e_a: Energy) -> Vec<Attack<B>> {
        let mut out = Vec::new();
        self.attacks_into(e_a, &mut out);
        out
    }

    /// As [`Model::attacks`], into `out` (cleared first): class by class
    /// ([`Model::attack_classes`]), the normal sets of each as the integers
    /// they spell.
    pub fn attacks_into<B: Bits>(&self, e_a: Energy, out: &mut Vec<Attack<B>>) {
        out.clear();
        let all: B = self.attackable();
        for (strong, n_count) in self.attack_classes::<B>(e_a) {
            out.extend(Subsets::new(all & !strong, n_count).map(|normal| Attack { strong, normal }));
        }
    }

    /// The classes of the attacks energy `e_a` affords: every affordable
    /// strong set S (by size, then as the integers they spell), each with
    /// every number of normal jams it leaves affordable, in increasing
    /// order.
    pub fn attack_classes<B: Bits>(&self, e_a: Energy) -> impl Iterator<Item = (B, u32)> + use<'_, B> {
        let all: B = self.attackable();
        (0..=self.max_strong(e_a)).flat_map(move |s_count| {
            let most = count_u32(self.max_normal(e_a, s_count));
            Subsets::new(all, count_u32(s_count)).flat_map(move |strong| (0..=most).map(move |n| (strong, n)))
        })
    }

    /// Every affordable attack with energy `e_a`, in increasing order of
    /// [`Model::attack_key`] with `rich`, generated as it is consumed: the
    /// key's first two parts depend only on (|S|, |N|), so the moves come
    /// class by class, and within a class as the pairs (S, N) compare (the
    /// order [`Subsets`] walks them). A scan that stops at the first move
    /// it wants never builds or sorts the rest.
    #[must_use]
    pub fn attacks_by_key<B: Bits>(&self, e_a: Energy, rich: bool) -> AttacksByKey<'_, B> {
        let mut classes: Vec<((i128, i128), u64, u64)> = Vec::new();
        for s_count in 0..=self.max_strong(e_a) {
            for n_count in 0..=self.max_normal(e_a, s_count) {
                let count = i128::from(s_count + n_count);
                let cost = self.attack_cost_of(s_count, n_count).raw();
                classes.push((if rich { (-count, cost) } else { (cost, count) }, s_count, n_count));
            }
        }
        // Classes with the same first two key parts (possible when strong
        // and normal jams cost the same) are one group, merged by (S, N).
        classes.sort_unstable();
        let groups = classes
            .chunk_by(|x, y| x.0 == y.0)
            .rev()
            .map(|group| group.iter().map(|&(_, s_count, n_count)| (s_count, n_count)).collect())
            .collect();
        AttacksByKey { model: self, groups, buffer: Vec::new(), next: 0 }
    }

    /// Every affordable recovery of (a subset of) `normal` with energy `e_d`,
    /// by increasing size.
    pub fn defenses<B: Bits>(&self, normal: B, e_d: Energy) -> impl Iterator<Item = B> + use<B> {
        let max = count_u32(self.max_recoveries(e_d).min(popcount(normal)));
        (0..=max).flat_map(move |count| Subsets::new(normal, count))
    }

    // -- one step (Secs. 2, 3) ----------------------------------------------

    /// Plays one step from `state`: returns the outcome and writes the next
    /// state into `next` (energies recharged by rho, costs paid).
    pub fn apply<B: Bits>(&self, state: &State, actions: StepActions<B>, next: &mut State) -> StageOutcome {
        let removed = actions.removed();
        let active = self.graph.all_edges::<B>() & !removed;
        next.x.resize(state.x.len(), 0.0);
        consensus_step(&self.graph, &state.x, active, &mut next.x);
        let (attack_cost, defense_cost) = (self.attack_cost(actions.attack()), self.defense_cost(actions.recovered));
        (next.e_a, next.e_d) = self.next_energies(state.e_a, state.e_d, attack_cost, defense_cost);
        let (z, group_index, groups) = self.stage(&state.x, &next.x, active);
        let (payoff, defender_payoff) = self.utilities(z, group_index, attack_cost, defense_cost);
        StageOutcome { z, group_index, groups, payoff, defender_payoff }
    }

    /// z, c and the number of groups of the step from states `x` to
    /// `x_next` over the subgraph `active`.
    #[must_use]
    pub fn stage<B: Bits>(&self, x: &[f64], x_next: &[f64], active: B) -> (f64, i64, usize) {
        let z = self.state_difference(match self.reading.z_state {
            ZState::Next => x_next,
            ZState::Current => x,
        });
        let (group_index, groups) = self.group_index(active);
        (z, group_index, groups)
    }

    /// Both players' stage utilities of a step with state difference `z`,
    /// index `c` and the players' costs: (r, -r) in the zero-sum game,
    /// (r^A, r^D) in a general-sum one.
    #[must_use]
    pub fn utilities(&self, z: f64, index: i64, attack_cost: Energy, defense_cost: Energy) -> (f64, f64) {
        let payoff = stage_payoff(self.a, self.b, z, index);
        match &self.general {
            None => (payoff, -payoff + 0.0),
            Some(general) => {
                let own = general.defender;
                (
                    payoff - general.attacker_cost_weight * attack_cost.to_f64() + 0.0,
                    -stage_payoff(own.a, own.b, z, index) - own.cost_weight * defense_cost.to_f64() + 0.0,
                )
            }
        }
    }

    /// The zero-sum stage outcome of the step from states `x` to `x_next`
    /// over the subgraph `active` (costs do not enter it).
    #[must_use]
    pub fn outcome<B: Bits>(&self, x: &[f64], x_next: &[f64], active: B) -> StageOutcome {
        let (z, group_index, groups) = self.stage(x, x_next, active);
        let payoff = stage_payoff(self.a, self.b, z, group_index);
        StageOutcome { z, group_index, groups, payoff, defender_payoff: -payoff + 0.0 }
    }

    /// True when the defender's utility is the attacker's negated: the
    /// zero-sum game of the paper, where alpha-beta and the last-step bound
    /// apply.
    #[must_use]
    pub fn is_zero_sum(&self) -> bool {
        self.general.is_none()
    }

    /// The attacker's stage payoff of removing `removed` at states `x`
    /// (`scratch` receives x\[k+1\]).
    pub fn removal_payoff<B: Bits>(&self, x: &[f64], removed: B, scratch: &mut [f64]) -> f64 {
        let z = self.removal_z(x, removed, scratch);
        self.payoff(z, self.group_index(self.graph.all_edges::<B>() & !removed).0)
    }

    /// z of the step that removes `removed` at states `x` (`scratch`
    /// receives x\[k+1\]).
    pub fn removal_z<B: Bits>(&self, x: &[f64], removed: B, scratch: &mut [f64]) -> f64 {
        consensus_step(&self.graph, x, self.graph.all_edges::<B>() & !removed, scratch);
        self.state_difference(match self.reading.z_state {
            ZState::Next => scratch,
            ZState::Current => x,
        })
    }

    /// The attacker's zero-sum stage payoff r = a z - b c.
    #[must_use]
    pub fn payoff(&self, z: f64, index: i64) -> f64 {
        stage_payoff(self.a, self.b, z, index)
    }

    /// z = x^T L x for the scenario's Laplacian.
    #[must_use]
    pub fn state_difference(&self, x: &[f64]) -> f64 {
        state_difference(&self.graph, self.z_laplacian, x)
    }

    /// The agent-group index c of the subgraph (V, `active`) under
    /// `model.index`, and its number of groups.
    #[must_use]
    pub fn group_index<B: Bits>(&self, active: B) -> (i64, usize) {
        let (squares, groups) = self.graph.group_stats(active);
        let split = -i64::try_from(groups).unwrap_or(i64::MAX) + 1;
        let c = match self.reading.index {
            GroupIndex::GroupsSquared => squares,
            GroupIndex::Connectivity if groups == 1 => {
                i64::try_from(self.graph.edge_connectivity(active)).unwrap_or(i64::MAX)
            }
            GroupIndex::Components | GroupIndex::Connectivity => split,
        };
        (c, groups)
    }
}

/// The tie-break reading `ties` of a player with `steps_left` steps left,
/// `paper` its rich test of docs/MODEL.md.
fn rich(ties: Ties, steps_left: usize, paper: impl FnOnce() -> bool) -> bool {
    match ties {
        Ties::Paper => paper(),
        Ties::Save => false,
        Ties::Spend => true,
        Ties::SpendAtEnd => steps_left == 1 || paper(),
    }
}

/// |u - v| <= tol max(1, |u|, |v|).
fn within(tol: f64, u: f64, v: f64) -> bool {
    #[expect(clippy::float_cmp, reason = "a tolerance of 0 is exact equality")]
    if tol == 0.0 {
        return u == v;
    }
    (u - v).abs() <= tol * 1f64.max(u.abs()).max(v.abs())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::families;

    fn model(reading: Reading) -> Model {
        let e = |v: i64| Energy::from_int(v);
        Model {
            graph: Graph::new(3, &families::path(3), &[0.2, 0.2]).unwrap(),
            a: 1.0,
            b: 0.5,
            horizon: 2,
            z_laplacian: ZLaplacian::Complete,
            attacker: AttackerParams { kappa: e(1), rho: e(1), beta: e(1), beta_strong: e(2) },
            defender: DefenderParams { kappa: e(1), rho: e(1), beta: e(1) },
            reading,
            general: None,
            attackable: None,
        }
    }

    #[test]
    fn tie_break_picks_smallest_key_among_near_equal() {
        let m = model(Reading::default());
        let opts = [((3, 0u64), 1.0), ((1, 0), 1.0 - 1e-12), ((0, 0), 0.5)];
        assert_eq!(m.choose_max(&opts), Some((1, 1.0)));
        assert_eq!(m.choose_min(&opts), Some((2, 0.5)));
        assert_eq!(m.choose_max::<u8>(&[]), None);
        // With a tolerance of 0 only the exact maximum counts.
        let exact = model(Reading { tie_tolerance: 0.0, ..Reading::default() });
        assert_eq!(exact.choose_max(&opts), Some((0, 1.0)));
        assert!(exact.tie_margin(1.0) > 0.0);
    }

    #[test]
    fn tie_readings_decide_who_is_rich() {
        // m = 2, beta_strong = 2: acting on every edge costs 4 per step.
        let paper = model(Reading::default());
        assert!(!paper.attacker_rich(Energy::from_int(4), 2));
        assert!(paper.attacker_rich(Energy::from_int(8), 2));
        let at_end = model(Reading { attacker_ties: Ties::SpendAtEnd, ..Reading::default() });
        assert!(at_end.attacker_rich(Energy::ZERO, 1));
        assert!(!at_end.attacker_rich(Energy::ZERO, 2));
        assert!(model(Reading { defender_ties: Ties::Spend, ..Reading::default() }).defender_rich(Energy::ZERO, 3));
        assert!(
            !model(Reading { defender_ties: Ties::Save, ..Reading::default() }).defender_rich(Energy::from_int(99), 1)
        );
    }

    #[test]
    fn readings_change_energy_payoff_and_index() {
        let before = model(Reading { supply: Supply::BeforeStep, ..Reading::default() });
        assert_eq!(before.initial_energies(), (Energy::from_int(2), Energy::from_int(2)));
        let x = [1.0, 0.0, -1.0];
        let mut scratch = [0.0; 3];
        // Removing edge 1-2 splits {1} from {2, 3}: c = 1 + 4 - 9 = -4.
        let next = model(Reading::default());
        let current = model(Reading { z_state: ZState::Current, ..Reading::default() });
        let r_next = next.removal_payoff(&x, 0b01, &mut scratch);
        consensus_step(&next.graph, &x, 0b10, &mut scratch);
        assert!((r_next - (next.state_difference(&scratch) + 0.5 * 4.0)).abs() < 1e-12);
        let r_current = current.removal_payoff(&x, 0b01, &mut scratch);
        assert!((r_current - (6.0 + 2.0)).abs() < 1e-12, "z of x = 6: {r_current}");
        let components = model(Reading { index: GroupIndex::Components, ..Reading::default() });
        assert_eq!(components.group_index(0b10), (-1, 2));
        let connectivity = model(Reading { index: GroupIndex::Connectivity, ..Reading::default() });
        assert_eq!(connectivity.group_index(0b11), (1, 1));
        assert_eq!(connectivity.group_index(0b00), (-2, 3));
    }
}
