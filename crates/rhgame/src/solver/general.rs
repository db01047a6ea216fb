//! Equilibria of general-sum games (docs/MODEL.md, "General-sum
//! utilities"): each player maximises its own utility over the rest of the
//! game, by backward induction, with docs/MODEL.md's tie-breaks.
//!
//! The defender no longer minimises the attacker's utility, so alpha-beta's
//! windows do not apply: the value of a position is the pair (U^A, U^D)
//! that the tie-broken choices produce. Two searches share the rules:
//! - [`plain`] enumerates every move pair, the reference that brute force
//!   runs;
//! - [`fast`] finds the same choices with less work: exact pairs of
//!   positions in a transposition table, stage payoffs cached per removed
//!   set (and, at the last step, per state across positions that differ
//!   only in energy), and shallow pruning on a bound of the sum U^A + U^D:
//!   once a player's best so far leaves the other less than its parent's
//!   best, the rest of the node cannot be chosen (Korf's shallow pruning
//!   for bounded-sum games; the margins cover the tie tolerance).

use rustc_hash::FxHashMap;

use crate::bits::{Bits, EdgeSet};
use crate::game::{Attack, Model, State, StepActions};
use crate::solver::budget::{Meter, SolveError};
use crate::solver::solve::{Pair, Session};
use crate::solver::table::{Table, hash};

// ---------------------------------------------------------------------------
// The reference: every move pair.

/// Plain backward induction over every move pair.
pub(crate) mod plain {
    use super::{Attack, Bits, EdgeSet, Meter, Model, Pair, Session, SolveError, State, StepActions};

    /// The search.
    pub(crate) struct Plain<'a, B> {
        pub(crate) model: &'a Model,
        pub(crate) meter: Meter<'a>,
        pub(crate) width: std::marker::PhantomData<B>,
    }

    impl<B: Bits> Plain<'_, B> {
        /// The attacker's tie-broken choice at `state` and its pair.
        fn position(&mut self, state: &State, steps: usize) -> Result<(Attack<B>, Pair), SolveError> {
            let model = self.model;
            let rich = model.attacker_rich(state.e_a, steps);
            let attacks: Vec<Attack<B>> = model.attacks(state.e_a);
            let mut scored = Vec::with_capacity(attacks.len());
            let mut pairs = Vec::with_capacity(attacks.len());
            for &attack in &attacks {
                let (_, pair) = self.defender(state, attack, steps)?;
                scored.push((model.attack_key(attack, rich), pair.attacker));
                pairs.push(pair);
            }
            let (i, _) = model.choose_max(&scored).expect("the empty attack is always affordable");
            Ok((attacks[i], pairs[i]))
        }

        /// The defender's tie-broken reply to `attack` and its pair.
        fn defender(&mut self, state: &State, attack: Attack<B>, steps: usize) -> Result<(B, Pair), SolveError> {
            let model = self.model;
            let rich = model.defender_rich(state.e_d, steps);
            let mut next = state.clone();
            let mut scored = Vec::new();
            let mut pairs = Vec::new();
            let replies: Vec<B> = model.defenses(attack.normal, state.e_d).collect();
            for &recovered in &replies {
                self.meter.count()?;
                let actions = StepActions { strong: attack.strong, normal: attack.normal, recovered };
                let outcome = model.apply(state, actions, &mut next);
                let earned = (outcome.payoff, outcome.defender_payoff);
                let pair = if steps > 1 {
                    self.position(&next, steps - 1)?.1.plus(earned)
                } else {
                    Pair::default().plus(earned)
                };
                scored.push((Model::defense_key(recovered, rich), pair.defender));
                pairs.push(pair);
            }
            let (i, _) = model.choose_max(&scored).expect("the empty recovery is always affordable");
            Ok((replies[i], pairs[i]))
        }
    }

    impl<B: Bits> Session for Plain<'_, B> {
        fn attack(&mut self, state: &State, steps: usize) -> Result<(Attack, Pair), SolveError> {
            let (attack, pair) = self.position(state, steps)?;
            self.meter.publish()?;
            Ok((attack.to(), pair))
        }

        fn reply(&mut self, state: &State, attack: Attack, steps: usize) -> Result<EdgeSet, SolveError> {
            let found = self.defender(state, attack.to(), steps)?.0;
            self.meter.publish()?;
            Ok(found.to())
        }

        fn nodes(&self) -> u64 {
            self.meter.nodes()
        }

        fn next_game(&mut self) {
            self.meter.next_game();
        }
    }
}

// ---------------------------------------------------------------------------
// The fast search.

/// The fast general-sum search.
pub(crate) mod fast {
    use super::{
        Attack, Bits, EdgeSet, FxHashMap, Meter, Model, Pair, Session, SolveError, State, StepActions, Table, hash,
    };
    use crate::game::bound::SumCap;

    /// A solved position: its pair and the attacker's choice.
    #[derive(Clone, Copy, Debug, Default)]
    struct Entry<B> {
        pair: Pair,
        attack: Attack<B>,
    }

    /// z, c and the groups of one removed set at one state.
    #[derive(Clone, Copy, Debug, Default)]
    struct Stage {
        z: f64,
        c: i64,
    }

    /// What a node returns: its choice and pair, or `None` when shallow
    /// pruning showed the parent cannot choose it.
    type Found<T> = Result<Option<(T, Pair)>, SolveError>;

    /// Memory the fast search may use: its position table and its stage
    /// caches.
    #[derive(Clone, Copy, Debug)]
    pub(crate) struct Memory {
        pub(crate) positions: u64,
        pub(crate) stages: u64,
        pub(crate) leaf_entries: usize,
    }

    /// The search.
    pub(crate) struct Fast<'a, B> {
        model: &'a Model,
        meter: Meter<'a>,
        positions: Table<Entry<B>>,
        /// Stage payoffs of the last step by state and removed set, shared
        /// by positions that differ only in energy.
        stages: Table<Stage>,
        /// Stage payoffs of the last-step position being searched, by
        /// removed set.
        leaf: FxHashMap<B, Stage>,
        leaf_entries: usize,
        /// The state whose stage payoffs `leaf` holds.
        leaf_state: Vec<u64>,
        words: usize,
        /// Position keys, one slot per depth.
        keys: Vec<u64>,
        stage_key: Vec<u64>,
        /// The most U^A + U^D can gain per step, at most.
        sum_cap: SumCap,
        scratch: Vec<f64>,
    }

    /// True when `bound` cannot reach `target` even with the tie
    /// tolerance: a move valued at most `bound` is not tied with a best of
    /// at least `target`.
    fn below(model: &Model, bound: f64, target: f64) -> bool {
        let pad = 4.0 * (model.reading.tie_tolerance + 1e-12) * 1f64.max(bound.abs()).max(target.abs());
        bound + pad < target
    }

    fn key_words(n: usize) -> usize {
        n + 5
    }

    fn write_key(state: &State, steps: usize, out: &mut [u64]) {
        let n = state.x.len();
        for (slot, v) in out.iter_mut().zip(&state.x) {
            *slot = v.to_bits();
        }
        #[expect(clippy::cast_sign_loss, clippy::cast_possible_truncation, reason = "the bits of the energies")]
        {
            let (a, d) = (state.e_a.raw() as u128, state.e_d.raw() as u128);
            out[n] = a as u64;
            out[n + 1] = (a >> 64) as u64;
            out[n + 2] = d as u64;
            out[n + 3] = (d >> 64) as u64;
        }
        out[n + 4] = steps as u64;
    }

    impl<'a, B: Bits> Fast<'a, B> {
        /// A search of games up to `max_steps` steps long.
        pub(crate) fn new(model: &'a Model, meter: Meter<'a>, max_steps: usize, memory: Memory) -> Self {
            let n = model.graph.n();
            let words = key_words(n);
            Fast {
                model,
                meter,
                positions: Table::with_empty(words, memory.positions, Entry::default()),
                stages: Table::with_empty(n + B::WORDS, memory.stages, Stage::default()),
                leaf: FxHashMap::default(),
                leaf_entries: memory.leaf_entries,
                leaf_state: Vec::new(),
                words,
                keys: vec![0; (max_steps + 1) * words],
                stage_key: vec![0; n + B::WORDS],
                sum_cap: SumCap::new(model),
                scratch: vec![0.0; n],
            }
        }

        /// The meter, to publish its count.
        pub(crate) fn meter(&mut self) -> &mut Meter<'a> {
            &mut self.meter
        }

        /// The attacker's tie-broken choice at `state` with `steps` steps
        /// left, or `None` once its best U^A leaves the defender less than
        /// `defender_floor` (the parent defender's best so far, net of the
        /// stage that leads here).
        fn position(&mut self, state: &State, steps: usize, defender_floor: f64) -> Found<Attack<B>> {
            let slot = &mut self.keys[steps * self.words..(steps + 1) * self.words];
            write_key(state, steps, slot);
            let tag = hash(slot);
            if let Some(e) = self.positions.get(&self.keys[steps * self.words..(steps + 1) * self.words], tag) {
                return Ok(Some((e.attack, e.pair)));
            }
            let model = self.model;
            let cap = self.sum_cap.over(&state.x, steps);
            let rich = model.attacker_rich(state.e_a, steps);
            // The moves most likely to be best first (the most edges jammed,
            // the rich attacker's tie-break order): then shallow pruning cuts
            // the rest early.
            let attacks: Vec<Attack<B>> = model.attacks_by_key(state.e_a, true).collect();
            let mut scored = Vec::with_capacity(attacks.len());
            let mut pairs = Vec::with_capacity(attacks.len());
            let mut best = f64::NEG_INFINITY;
            for &attack in &attacks {
                if let Some((_, pair)) = self.defender(state, attack, steps, best)? {
                    best = best.max(pair.attacker);
                    scored.push((model.attack_key(attack, rich), pair.attacker));
                    pairs.push((attack, pair));
                    // The defender gets at most cap - U^A of whatever is chosen.
                    if below(model, cap - (best - model.tie_margin(best)), defender_floor) {
                        return Ok(None);
                    }
                }
            }
            let (i, _) = model.choose_max(&scored).expect("the first attack is never pruned");
            let (attack, pair) = pairs[i];
            let key = &self.keys[steps * self.words..(steps + 1) * self.words];
            if let Some(e) = self.positions.entry(key, tag, Entry::default) {
                *e = Entry { pair, attack };
            }
            Ok(Some((attack, pair)))
        }

        /// The defender's tie-broken reply to `attack`, or `None` once its
        /// best U^D leaves the attacker less than `attacker_floor`.
        fn defender(&mut self, state: &State, attack: Attack<B>, steps: usize, attacker_floor: f64) -> Found<B> {
            let model = self.model;
            let rich = model.defender_rich(state.e_d, steps);
            let attack_cost = model.attack_cost(attack);
            let cap = self.sum_cap.over(&state.x, steps);
            let mut next = state.clone();
            let mut scored = Vec::new();
            let mut pairs = Vec::new();
            let mut best = f64::NEG_INFINITY;
            let mut replies: Vec<B> = model.defenses(attack.normal, state.e_d).collect();
            replies.sort_by_key(|&d| Model::defense_key(d, true));
            for &recovered in &replies {
                let actions = StepActions { strong: attack.strong, normal: attack.normal, recovered };
                let defense_cost = model.defense_cost(recovered);
                let pair = if steps > 1 {
                    self.meter.count()?;
                    let outcome = model.apply(state, actions, &mut next);
                    let earned = (outcome.payoff, outcome.defender_payoff);
                    let floor = best - model.tie_margin(best) - earned.1;
                    match self.position(&next, steps - 1, floor)? {
                        Some((_, rest)) => rest.plus(earned),
                        None => continue,
                    }
                } else {
                    let s = self.leaf_stage(state, actions.removed())?;
                    Pair::default().plus(model.utilities(s.z, s.c, attack_cost, defense_cost))
                };
                best = best.max(pair.defender);
                scored.push((Model::defense_key(recovered, rich), pair.defender));
                pairs.push((recovered, pair));
                // The attacker gets at most cap - U^D of whatever is chosen.
                if below(model, cap - (best - model.tie_margin(best)), attacker_floor) {
                    return Ok(None);
                }
            }
            let Some((i, _)) = model.choose_max(&scored) else {
                // Every reply was pruned: none can be chosen by the parent.
                return Ok(None);
            };
            Ok(Some(pairs[i]))
        }

        /// z and c of removing `removed` at the last-step position `state`.
        fn leaf_stage(&mut self, state: &State, removed: B) -> Result<Stage, SolveError> {
            let n = state.x.len();
            let same_state =
                self.leaf_state.len() == n && self.leaf_state.iter().zip(&state.x).all(|(b, v)| *b == v.to_bits());
            if !same_state {
                self.leaf.clear();
                self.leaf_state = state.x.iter().map(|v| v.to_bits()).collect();
            } else if let Some(&s) = self.leaf.get(&removed) {
                return Ok(s);
            }
            self.stage_key[..n].copy_from_slice(&self.leaf_state);
            for k in 0..B::WORDS {
                self.stage_key[n + k] = removed.word(k);
            }
            let tag = hash(&self.stage_key);
            let found = if let Some(&known) = self.stages.get(&self.stage_key, tag) {
                known
            } else {
                self.meter.count()?;
                let active = self.model.graph.all_edges::<B>() & !removed;
                crate::dynamics::consensus_step(&self.model.graph, &state.x, active, &mut self.scratch);
                let (z, c, _) = self.model.stage(&state.x, &self.scratch, active);
                let computed = Stage { z, c };
                if let Some(e) = self.stages.entry(&self.stage_key, tag, Stage::default) {
                    *e = computed;
                }
                computed
            };
            if self.leaf.len() >= self.leaf_entries {
                self.leaf.clear();
            }
            self.leaf.insert(removed, found);
            Ok(found)
        }
    }

    impl<B: Bits> Session for Fast<'_, B> {
        fn attack(&mut self, state: &State, steps: usize) -> Result<(Attack, Pair), SolveError> {
            let (attack, pair) = self.position(state, steps, f64::NEG_INFINITY)?.expect("a root is never pruned");
            self.meter.publish()?;
            Ok((attack.to(), pair))
        }

        fn reply(&mut self, state: &State, attack: Attack, steps: usize) -> Result<EdgeSet, SolveError> {
            let found = self.defender(state, attack.to(), steps, f64::NEG_INFINITY)?.expect("a root is never pruned").0;
            self.meter.publish()?;
            Ok(found.to())
        }

        fn nodes(&self) -> u64 {
            self.meter.nodes()
        }

        fn next_game(&mut self) {
            self.meter.next_game();
        }
    }
}
