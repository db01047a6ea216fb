//! The exact solver users run: the same equilibrium as brute force, found
//! with far less work (paper Sec. 4; MODEL.md's tie-break).
//!
//! Each game is a zero-sum perfect-information game, so the game-tree search
//! toolbox applies, and every technique below is sound:
//! - **alpha-beta** (fail-soft) on the attacker's utility, the attacker
//!   maximising and the defender minimising, with move ordering by a cheap
//!   static score;
//! - a **transposition table** keyed by the exact position (the bits of x,
//!   both energies, steps left): every move pair that leads to the same
//!   outcome (same removed edge set and costs) is searched once;
//! - at the **last step** the value of a position is max over attacks of
//!   min over recoveries of r(R), R = S + (N \ D): stage payoffs are cached
//!   per removed set R, so each distinct R is evaluated once per position;
//! - the **tie set only where the tie-break needs it**: the value M of each
//!   position on the equilibrium path is found with a full window, then the
//!   moves are tried in tie-break order with a narrow window that only
//!   decides "tied with M or not" (exact when tied, a cheap bound when not);
//! - **both cores on one game**: the root of each game is split among a
//!   fixed number of parallel tasks (see `root`), and past its first moves
//!   the tie-break scan tries chunks of moves in parallel slices. The
//!   splits depend only on the position, so results and node counts are
//!   the same with any number of threads.
//!
//! Floats: values are the same sums brute force forms (stage payoff plus the
//! value of the rest), and max/min are exact, so an exact value found here
//! has the same bits as brute force's. Windows passed to children are
//! widened by a tiny margin so that rounding in `alpha - r` can never turn a
//! bound into a value that looks exact.

use std::sync::Arc;

use crate::bits::{Bits, EdgeSet, Subsets, with_width};
use crate::game::bound::{LastStepBound, room};
use crate::game::{Attack, Model, State, StepActions};
use crate::solver::budget::{BASELINE_BYTES, Meter, SolveError, count_text, nodes_text};
use crate::solver::estimate;
use crate::solver::general::fast::{Fast, Memory};
use crate::solver::solve::{Limits, Preflight, SolverInfo};
use crate::solver::solve::{Pair, Session, Solution, SolveOptions, Solver, check_move_lists, solve_path};
use crate::solver::table::{Bounds, EdgeMap, Table, hash};
use crate::solver::tasks::in_order;
use order::{attack_score, greedy_recovery};
use root::{RootSplit, TASKS};

mod order;
mod root;

/// What one parallel task of a search returns ([`Search::in_forks`]): what
/// it found, its node count and what it learnt.
type Forked<'a, B, T> = Result<(T, Meter<'a>, Table<Bounds<B>>), SolveError>;

/// Moves the tie-break scan of a position on the equilibrium path tries
/// one by one before it goes parallel, and the most it then tries at once
/// (fixed, whatever the thread count).
const SCAN_ALONE: usize = 256;
const SCAN_CHUNK: usize = 1 << 15;

/// The fast exact solver.
#[derive(Clone, Copy, Debug, Default)]
pub struct Exact;

/// What to change once the exact search used up its node budget: the
/// bounded solver first, since it gives a certified bracket in bounded time.
const ADVICE: &str = "use solver = \"bounded\" (a certified bracket [L, U] on each game's value, within game.gap, \
                      game.time_limit or game.node_limit), lower game.horizon or the players' energies, or raise \
                      game.max_nodes if you can wait";

/// The exact solver's declaration: every game form; its preflight probes
/// shorter games, so it runs once, before a run's first game.
pub const INFO: SolverInfo = SolverInfo {
    name: "exact",
    description: "the fast exact search: brute force's equilibrium, found with far less work",
    note: "",
    limits: Limits::NONE,
    reads: &[],
    preflight: Preflight::FirstGame,
    node_advice: ADVICE,
    make: || Box::new(Exact),
};

/// Bytes the attack lists of a search hold per listed move at `depth` of a
/// game of `horizon` steps: interior positions list and order their moves
/// (one list per parallel task running, at most [`TASKS`] besides the
/// main search); the root of a game with more than one step splits its
/// moves among the tasks ([`root::bytes_per_move`]); the last step lists
/// none (its branch and bound walks jammed sets); positions of the
/// equilibrium path walk theirs in tie-break order, one group of moves of
/// the same sizes at a time (at most all of them).
fn bytes_per_move<B: Bits>(depth: usize, horizon: usize, path_steps: usize) -> usize {
    let listed = std::mem::size_of::<Attack<B>>();
    let ordered = listed + std::mem::size_of::<(f64, Attack<B>)>();
    let interior = match depth {
        _ if depth + 1 >= horizon => 0,
        0 => root::bytes_per_move::<B>(),
        _ => ordered * (1 + TASKS),
    };
    // A group of the tie-break walk and a chunk of the parallel scan.
    let path = if depth < path_steps { 2 * listed } else { 0 };
    interior + path
}
/// Bytes one cached last-step payoff takes in its map.
const BYTES_PER_LEAF: usize = 48;

/// Words of a position key: the bits of x, both energies (two words
/// each), the steps left (last, as the table expects).
fn key_words(n: usize) -> usize {
    n + 5
}

/// Writes the key of (`state`, `steps_left`) into `out`.
fn write_key(state: &State, steps_left: usize, out: &mut [u64]) {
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
    out[n + 4] = steps_left as u64;
}

/// The memory one search may use for its table and its leaf cache.
#[derive(Clone, Copy)]
struct Share {
    table_bytes: u64,
    leaf_entries: usize,
}

impl Share {
    /// `bytes` split between a table (which may briefly hold one and a half
    /// times its size while it doubles) and a leaf cache.
    fn of(bytes: u64) -> Self {
        let leaf = bytes / 16;
        let entries = usize::try_from(leaf * 2 / 3).unwrap_or(usize::MAX) / BYTES_PER_LEAF;
        Share { table_bytes: (bytes - leaf) * 2 / 3, leaf_entries: entries.max(64) }
    }
}

/// The state of one last-step branch and bound.
struct LastStepWalk<'q, B: Bits> {
    bound: &'q LastStepBound,
    max_jammed: usize,
    recoveries: u64,
    alpha: f64,
    beta: f64,
    best: f64,
    /// Its buffers: `order` (the edges, best gain first), `suffix[i]` (the
    /// edges `order[i..]`), `pull` (each edge's pull, for the defender's
    /// first guess), `vectors[k]` (the bound's vector for the set at depth k
    /// of the walk), `start` (the vector of the empty set), `kept[k]` (the
    /// most edges that stay removed when k are jammed, the most strongly,
    /// and the defender recovers all it can of the rest), and per depth the
    /// gains of [`LastStepWalk::rank`] (`node_gains`, `ranked`, `norms`).
    buffers: WalkBuffers<B>,
}

impl<B: Bits> LastStepWalk<'_, B> {
    /// Ranks the edges `order[start..]` for the children of the set at
    /// depth `size` (vector `vectors[size]`): `node_gains[size]` holds the
    /// gain of each with `slots` partners among them, `ranked[size]` their
    /// positions, largest gain first, `norms[size]` the vector's squared
    /// norm. The sets below that node add at most `slots + 1` of these
    /// edges, each meeting at most `slots` others, so for any of them z is
    /// at most n (||v||^2 + the sum of these gains over the edges added).
    fn rank(&mut self, size: usize, start: usize, slots: usize) {
        let depth = self.max_jammed + 1;
        let b = &mut self.buffers;
        b.node_gains.resize_with(depth, Vec::new);
        b.ranked.resize_with(depth, Vec::new);
        b.norms.resize(depth, 0.0);
        let rest = b.suffix[start];
        let v = &b.vectors[size];
        b.norms[size] = v.iter().map(|t| t * t).sum();
        let gains = &mut b.node_gains[size];
        gains.clear();
        gains.extend(b.order[start..].iter().map(|&e| self.bound.partner_gain(v, e, rest, slots)));
        let ranked = &mut b.ranked[size];
        ranked.clear();
        ranked.extend(0..gains.len());
        ranked.sort_unstable_by(|&p, &q| gains[q].total_cmp(&gains[p]).then(p.cmp(&q)));
    }

    /// The sum of the `count` largest positive gains of [`Self::rank`] at
    /// depth `size` (ranked from `start`) among the edges `order[from..]`.
    fn top(&self, size: usize, start: usize, from: usize, count: usize) -> f64 {
        top_gains(&self.buffers.ranked[size], &self.buffers.node_gains[size], count, |p| start + p >= from)
    }

    /// Writes the vector of the set at depth `size` with edge `e` added
    /// into `vectors[size + 1]`.
    fn grow(&mut self, size: usize, e: usize) {
        let (parent, child) = self.buffers.vectors.split_at_mut(size + 1);
        child[0].clone_from(&parent[size]);
        self.bound.add(&mut child[0], e);
    }

    /// Whether no jammed set that adds at most `slots` edges of
    /// `order[from..]` to `jammed` (of `size` edges, vector
    /// `vectors[size]`, ranked from `start`) can beat `floor`; if so, that
    /// bound joins `best`.
    fn group_pruned(&mut self, jammed: B, size: usize, slots: usize, start: usize, from: usize, floor: f64) -> bool {
        let rest = self.buffers.suffix[from];
        let grown = size + slots.min(rest.count() as usize);
        let quick = self.bound.upper_from(self.buffers.norms[size], self.top(size, start, from, slots), grown);
        let mut upper = quick + room(quick);
        if upper > floor {
            let WalkBuffers { vectors, gains, .. } = &mut self.buffers;
            let precise = self.bound.upper(&vectors[size], rest, slots, grown, gains);
            upper = upper.min(precise + room(precise));
        }
        if upper > floor && self.recoveries > 0 {
            upper = upper.min(self.recovered_upper(jammed | rest, size + 1, grown, floor));
        }
        if upper <= floor {
            self.best = self.best.max(upper);
            return true;
        }
        false
    }

    /// An upper bound on the value of every jammed set of `lo..=hi` edges
    /// drawn from `candidates`, from the defender's power to recover: the
    /// removed set it leaves when it recovers all it can is one of at most
    /// `kept[k]` edges of the candidates, and the defender's best reply is
    /// no worse for it than that one.
    /// First from the gains of the empty set's edges ranked once per walk
    /// (`root_gains`, with as many partners as the most edges kept), and
    /// only when that bound is above `floor` from the candidates' own.
    fn recovered_upper(&mut self, candidates: B, lo: usize, hi: usize, floor: f64) -> f64 {
        let kept = self.buffers.kept[lo..=hi].iter().copied().max().unwrap_or(0);
        let b = &self.buffers;
        let sum = top_gains(&b.root_ranked, &b.root_gains, kept, |e| candidates.contains(e));
        let quick = self.bound.upper_from(b.root_norm, sum, kept);
        let quick = quick + room(quick);
        if quick <= floor {
            return quick;
        }
        let upper = self.bound.upper(&self.buffers.start, candidates, kept, kept, &mut self.buffers.gains);
        (upper + room(upper)).min(quick)
    }

    /// Ranks every attackable edge by its gain from the empty set with as
    /// many partners as the most edges kept ([`Self::recovered_upper`]).
    fn rank_root(&mut self, all: B) {
        let most = self.buffers.kept.iter().copied().max().unwrap_or(0);
        let b = &mut self.buffers;
        b.root_norm = b.start.iter().map(|t| t * t).sum();
        b.root_gains.clear();
        b.root_ranked.clear();
        for e in all.edges() {
            b.root_gains.resize(b.root_gains.len().max(e + 1), 0.0);
            b.root_gains[e] = self.bound.partner_gain(&b.start, e, all, most.saturating_sub(1));
            b.root_ranked.push(e);
        }
        let gains = &b.root_gains;
        b.root_ranked.sort_unstable_by(|&p, &q| gains[q].total_cmp(&gains[p]).then(p.cmp(&q)));
    }
}

/// The sum of the first `count` positive `gains[p]` of `ranked` (positions,
/// largest gain first) whose position `keep` accepts.
fn top_gains(ranked: &[usize], gains: &[f64], count: usize, keep: impl Fn(usize) -> bool) -> f64 {
    let mut sum = 0.0;
    let mut taken = 0;
    for &p in ranked {
        if taken == count || gains[p] <= 0.0 {
            break;
        }
        if keep(p) {
            sum += gains[p];
            taken += 1;
        }
    }
    sum
}

/// Buffers the search reuses rather than allocating at every node: free
/// lists that a node takes from and gives back to.
#[derive(Default)]
struct Pools<B: Bits> {
    moves: Vec<Vec<Attack<B>>>,
    floats: Vec<Vec<f64>>,
    scored: Vec<Vec<(f64, Attack<B>)>>,
    states: Vec<State>,
    /// The buffers of a last-step walk (one at a time).
    walk: WalkBuffers<B>,
}

/// The buffers of a [`LastStepWalk`].
#[derive(Default)]
struct WalkBuffers<B: Bits> {
    order: Vec<usize>,
    gains: Vec<f64>,
    suffix: Vec<B>,
    kept: Vec<usize>,
    pull: Vec<f64>,
    start: Vec<f64>,
    vectors: Vec<Vec<f64>>,
    node_gains: Vec<Vec<f64>>,
    ranked: Vec<Vec<usize>>,
    norms: Vec<f64>,
    root_gains: Vec<f64>,
    root_ranked: Vec<usize>,
    root_norm: f64,
}

impl<B: Bits> Pools<B> {
    fn moves(&mut self) -> Vec<Attack<B>> {
        self.moves.pop().unwrap_or_default()
    }

    fn floats(&mut self) -> Vec<f64> {
        self.floats.pop().unwrap_or_default()
    }

    fn scored(&mut self) -> Vec<(f64, Attack<B>)> {
        self.scored.pop().unwrap_or_default()
    }

    /// A state equal to `like`.
    fn state(&mut self, like: &State) -> State {
        match self.states.pop() {
            Some(mut s) => {
                s.clone_from(like);
                s
            }
            None => like.clone(),
        }
    }
}

struct Search<'a, 's, B: Bits> {
    model: &'a Model,
    meter: Meter<'a>,
    table: Table<Bounds<B>>,
    /// A read-only table of the search this one was forked from.
    shared: Option<&'s Table<Bounds<B>>>,
    /// Memory for each parallel task forked from this search.
    fork_share: Share,
    /// Stage payoffs of the current last-step position, by removed set.
    leaf: EdgeMap<B, f64>,
    leaf_x: State,
    /// The largest -c over removed sets of each size.
    negative_c: Arc<[i64]>,
    /// The last-step bound, reset at each last-step position.
    bound: LastStepBound,
    pools: Pools<B>,
    /// Words of a position key.
    words: usize,
    /// The key of the position being searched with s steps left, at
    /// `keys[s * words..]`: one per depth, since a search never holds two
    /// positions of the same depth at once.
    keys: Vec<u64>,
}

/// A margin that covers the rounding of `bound - r` and `r + w`.
fn margin(bound: f64, r: f64) -> f64 {
    let scale = 1f64.max(r.abs()).max(if bound.is_finite() { bound.abs() } else { 0.0 });
    1e-12 * scale
}

/// Squared weighted differences q_e = a_e (x_i - x_j)^2: how much edge e
/// pulls the states together, a cheap guide for move ordering.
fn pull(model: &Model, x: &[f64]) -> Vec<f64> {
    let mut out = Vec::new();
    pull_into(model, x, &mut out);
    out
}

/// As [`pull`], into `out`.
fn pull_into(model: &Model, x: &[f64], out: &mut Vec<f64>) {
    out.clear();
    out.extend(
        model.graph.edges().iter().zip(model.graph.weights()).map(|(&(i, j), &w)| w * (x[i] - x[j]) * (x[i] - x[j])),
    );
}

impl<'a, B: Bits> Search<'a, '_, B> {
    fn new(model: &'a Model, root: &State, meter: Meter<'a>, share: Share, fork_share: Share) -> Self {
        let words = key_words(root.x.len());
        Search {
            model,
            meter,
            table: Table::new(words, share.table_bytes),
            shared: None,
            fork_share,
            leaf: EdgeMap::new(share.leaf_entries, 0.0),
            leaf_x: root.clone(),
            negative_c: model.shared_negative_index_table(root),
            bound: LastStepBound::default(),
            pools: Pools::default(),
            words,
            keys: vec![0; (model.horizon + 1) * words],
        }
    }

    /// A search for one parallel task: it reads `shared`, writes its own
    /// table, and may use what is left of the budget.
    fn fork<'t>(&self, shared: &'t Table<Bounds<B>>) -> Search<'a, 't, B> {
        Search {
            model: self.model,
            meter: self.meter.fork(),
            table: Table::new(self.words, self.fork_share.table_bytes),
            shared: Some(shared),
            fork_share: self.fork_share,
            leaf: EdgeMap::new(self.fork_share.leaf_entries, 0.0),
            leaf_x: self.leaf_x.clone(),
            negative_c: Arc::clone(&self.negative_c),
            bound: LastStepBound::default(),
            pools: Pools::default(),
            words: self.words,
            keys: vec![0; self.keys.len()],
        }
    }

    /// Loads the key of (`state`, `steps_left`) into its depth's slot and
    /// returns its hash.
    fn load_key(&mut self, state: &State, steps_left: usize) -> u64 {
        if (steps_left + 1) * self.words > self.keys.len() {
            self.keys.resize((steps_left + 1) * self.words, 0);
        }
        let slot = &mut self.keys[steps_left * self.words..(steps_left + 1) * self.words];
        write_key(state, steps_left, slot);
        hash(slot)
    }

    fn key(&self, steps_left: usize) -> &[u64] {
        &self.keys[steps_left * self.words..(steps_left + 1) * self.words]
    }

    /// What is known of the position loaded for `steps_left`.
    fn bounds(&self, steps_left: usize, tag: u64) -> Option<Bounds<B>> {
        let key = self.key(steps_left);
        self.table.get(key, tag).or_else(|| self.shared.and_then(|t| t.get(key, tag))).copied()
    }

    /// Records that `value`, found with window (alpha, beta), bounds the
    /// position loaded for `steps_left`.
    fn record(&mut self, steps_left: usize, tag: u64, value: f64, alpha: f64, beta: f64, best: Option<Attack<B>>) {
        let key = &self.keys[steps_left * self.words..(steps_left + 1) * self.words];
        let known = self.shared.and_then(|t| t.get(key, tag)).copied();
        let Some(entry) = self.table.entry(key, tag, || known.unwrap_or(Bounds::UNKNOWN)) else {
            return;
        };
        if value <= alpha {
            entry.upper = entry.upper.min(value);
        } else if value >= beta {
            entry.lower = entry.lower.max(value);
        } else {
            entry.lower = value;
            entry.upper = value;
        }
        if best.is_some() {
            entry.best = best;
        }
    }

    /// Runs `work` for tasks `0..tasks` in parallel, each on a fork of this
    /// search that reads its table and writes its own; returns, in task
    /// order, what each found with its node count and table.
    fn in_forks<T: Send>(
        &mut self,
        tasks: usize,
        work: impl Fn(&mut Search<'a, '_, B>, usize) -> Result<T, SolveError> + Sync,
    ) -> Vec<Forked<'a, B, T>> {
        let table = std::mem::replace(&mut self.table, Table::new(self.words, 0));
        let this = &*self;
        let outcomes = in_order(tasks, |t| {
            let mut task = this.fork(&table);
            let found = work(&mut task, t)?;
            task.meter.publish()?;
            Ok((found, task.meter, task.table))
        });
        self.table = table;
        outcomes
    }

    /// Takes in what a finished parallel task learnt.
    fn absorb(&mut self, meter: &Meter<'_>, table: &Table<Bounds<B>>) -> Result<(), SolveError> {
        self.meter.absorb(meter)?;
        self.learn(table);
        Ok(())
    }

    /// Takes in the bounds a parallel task's table holds.
    fn learn(&mut self, table: &Table<Bounds<B>>) {
        for (key, tag, learnt) in table.iter() {
            if let Some(entry) = self.table.entry(key, tag, || *learnt) {
                entry.merge(learnt);
            }
        }
    }

    fn count_node(&mut self) -> Result<(), SolveError> {
        self.meter.count()
    }

    fn attacks(&self, state: &State) -> Result<Vec<Attack<B>>, SolveError> {
        let mut out = Vec::new();
        self.attacks_into(state, &mut out)?;
        Ok(out)
    }

    /// As [`Search::attacks`], into `out`.
    fn attacks_into(&self, state: &State, out: &mut Vec<Attack<B>>) -> Result<(), SolveError> {
        self.check_branching(state)?;
        self.model.attacks_into(state.e_a, out);
        Ok(())
    }

    /// Refuses a position whose attacker has more moves than the node budget.
    fn check_branching(&self, state: &State) -> Result<(), SolveError> {
        let branching = estimate::attack_count(self.model, state.e_a);
        let max_nodes = self.meter.max_nodes();
        #[expect(clippy::cast_precision_loss, reason = "a budget comparison")]
        if branching > max_nodes as f64 {
            return Err(SolveError::TooManyNodes {
                solver: "exact",
                estimate: branching,
                max_nodes,
                basis: "the attacker's affordable moves at one position".to_string(),
                advice: "use solver = \"bounded\", lower the attacker's energy (attacker.kappa, attacker.rho) or the \
                         number of edges, or raise game.max_nodes"
                    .to_string(),
            });
        }
        Ok(())
    }

    fn recoveries(&self, state: &State) -> u64 {
        self.model.max_recoveries(state.e_d)
    }

    /// Orders attacks by their static score ([`attack_score`], strongest
    /// first), scoring into `scored`; `first` (a table hint) goes to the
    /// front.
    fn order_attacks_with(
        moves: &mut [Attack<B>],
        q: &[f64],
        d: u64,
        first: Option<Attack<B>>,
        scored: &mut Vec<(f64, Attack<B>)>,
    ) {
        scored.clear();
        scored.extend(moves.iter().map(|a| (attack_score(q, d, a), *a)));
        scored.sort_by(|x, y| y.0.total_cmp(&x.0));
        for (slot, &(_, a)) in moves.iter_mut().zip(scored.iter()) {
            *slot = a;
        }
        if let Some(hint) = first {
            if let Some(pos) = moves.iter().position(|a| *a == hint) {
                moves[..=pos].rotate_right(1);
            }
        }
    }

    /// The attacker's value of `state` with `steps_left` steps to go,
    /// fail-soft within (alpha, beta).
    fn attacker(&mut self, state: &State, steps_left: usize, alpha: f64, beta: f64) -> Result<f64, SolveError> {
        let tag = self.load_key(state, steps_left);
        let mut hint = None;
        if let Some(b) = self.bounds(steps_left, tag) {
            #[expect(clippy::float_cmp, reason = "the bounds meet exactly when the value is known")]
            let known = b.lower == b.upper;
            if known || b.lower >= beta {
                return Ok(b.lower);
            }
            if b.upper <= alpha {
                return Ok(b.upper);
            }
            hint = b.best;
        }
        let (value, best) = if steps_left == 1 {
            (self.last_step(state, alpha, beta)?, None)
        } else {
            self.interior(state, steps_left, alpha, beta, hint)?
        };
        self.record(steps_left, tag, value, alpha, beta, best);
        Ok(value)
    }

    fn interior(
        &mut self,
        state: &State,
        steps_left: usize,
        alpha: f64,
        beta: f64,
        hint: Option<Attack<B>>,
    ) -> Result<(f64, Option<Attack<B>>), SolveError> {
        let mut q = self.pools.floats();
        pull_into(self.model, &state.x, &mut q);
        let d = self.recoveries(state);
        let mut moves = self.pools.moves();
        self.attacks_into(state, &mut moves)?;
        let mut scored = self.pools.scored();
        Self::order_attacks_with(&mut moves, &q, d, hint, &mut scored);
        self.pools.scored.push(scored);
        let mut best = f64::NEG_INFINITY;
        let mut best_move = None;
        for &attack in &moves {
            let v = self.defender(state, attack, steps_left, alpha.max(best), beta, &q)?;
            if v > best {
                best = v;
                best_move = Some(attack);
            }
            if best >= beta {
                break;
            }
        }
        self.pools.moves.push(moves);
        self.pools.floats.push(q);
        Ok((best, best_move))
    }

    /// The defender's value after `attack` (the attacker's utility it
    /// concedes), fail-soft within (alpha, beta).
    fn defender(
        &mut self,
        state: &State,
        attack: Attack<B>,
        steps_left: usize,
        alpha: f64,
        beta: f64,
        q: &[f64],
    ) -> Result<f64, SolveError> {
        let greedy = greedy_recovery(q, attack.normal, self.recoveries(state));
        let replies =
            std::iter::once(greedy).chain(self.model.defenses(attack.normal, state.e_d).filter(|&d| d != greedy));
        let mut next = self.pools.state(state);
        let mut best = f64::INFINITY;
        for recovered in replies {
            let actions = StepActions { strong: attack.strong, normal: attack.normal, recovered };
            self.count_node()?;
            let r = self.model.apply(state, actions, &mut next).payoff;
            let v = if steps_left > 1 {
                let hi = beta.min(best);
                let w = self.attacker(&next, steps_left - 1, alpha - r - margin(alpha, r), hi - r + margin(hi, r))?;
                r + w
            } else {
                r
            };
            best = best.min(v);
            if best <= alpha {
                break;
            }
        }
        self.pools.states.push(next);
        Ok(best)
    }

    /// The stage payoff of removing `removed` at a last-step position (cached).
    fn leaf_payoff(&mut self, state: &State, removed: B) -> Result<f64, SolveError> {
        if let Some(v) = self.leaf.get(removed) {
            return Ok(v);
        }
        self.count_node()?;
        let model = self.model;
        let v = model.removal_payoff(&state.x, removed, &mut self.leaf_x.x);
        self.leaf.insert(removed, v);
        Ok(v)
    }

    /// max over attacks of min over recoveries of r(S + N \ D), fail-soft.
    ///
    /// Branch and bound over the jammed set U = S + N, where the rules give
    /// a last-step bound: for a fixed U the attacker does best with as many
    /// strong jams as it can afford (the payoff depends on the removed set
    /// alone, so a larger S only takes options from the defender), and the
    /// value of U is at most r(U) (the defender may recover nothing), which
    /// the bound covers over all supersets at once. Without a bound, every
    /// attack is evaluated.
    fn last_step(&mut self, state: &State, alpha: f64, beta: f64) -> Result<f64, SolveError> {
        self.leaf.clear();
        let model = self.model;
        let mut bound = std::mem::take(&mut self.bound);
        let result = if model.last_step_bound(&state.x, &self.negative_c, &mut bound) {
            self.last_step_bounded(state, &bound, alpha, beta)
        } else {
            self.last_step_plain(state, alpha, beta)
        };
        self.bound = bound;
        result
    }

    fn last_step_plain(&mut self, state: &State, alpha: f64, beta: f64) -> Result<f64, SolveError> {
        let mut best = f64::NEG_INFINITY;
        for attack in self.attacks(state)? {
            best = best.max(self.last_step_reply(state, attack, alpha.max(best))?);
            if best >= beta {
                break;
            }
        }
        Ok(best)
    }

    fn last_step_bounded(
        &mut self,
        state: &State,
        bound: &LastStepBound,
        alpha: f64,
        beta: f64,
    ) -> Result<f64, SolveError> {
        let model = self.model;
        let max_jammed = model.max_jammed(state.e_a);
        let all: B = model.attackable();
        let mut b = std::mem::take(&mut self.pools.walk);
        bound.start(&mut b.start);
        b.order.clear();
        b.order.extend(all.edges());
        // Gains by edge number (the order lists the attackable edges).
        b.gains.clear();
        b.gains.resize(model.m(), 0.0);
        for &e in &b.order {
            b.gains[e] = bound.gain(&b.start, e, all);
        }
        let gains = &b.gains;
        b.order.sort_by(|&x, &y| gains[y].total_cmp(&gains[x]).then(x.cmp(&y)));
        b.suffix.clear();
        b.suffix.resize(b.order.len() + 1, B::EMPTY);
        for i in (0..b.order.len()).rev() {
            b.suffix[i] = b.suffix[i + 1] | B::bit(b.order[i]);
        }
        let recoveries = self.recoveries(state);
        b.kept.clear();
        b.kept.extend((0..=max_jammed).map(|k| {
            let strong = model.most_strong(k as u64, state.e_a).unwrap_or(0);
            let unrecovered = (k as u64 - strong).saturating_sub(recoveries);
            usize::try_from(strong + unrecovered).unwrap_or(usize::MAX)
        }));
        pull_into(model, &state.x, &mut b.pull);
        b.vectors.resize_with(max_jammed + 1, Vec::new);
        let mut walk = LastStepWalk { bound, max_jammed, recoveries, alpha, beta, best: f64::NEG_INFINITY, buffers: b };
        // Nothing at this position can beat alpha: a fail-low with no node.
        let WalkBuffers { start, gains, .. } = &mut walk.buffers;
        let top = bound.upper(start, all, max_jammed, max_jammed, gains);
        walk.rank_root(all);
        let top = (top + room(top)).min(walk.recovered_upper(all, 0, max_jammed, alpha));
        let result = if top <= alpha {
            Ok(top)
        } else {
            let WalkBuffers { vectors, start, .. } = &mut walk.buffers;
            vectors[0].clone_from(start);
            self.jammed_sets(state, &mut walk, 0, B::EMPTY).map(|_| walk.best)
        };
        self.pools.walk = walk.buffers;
        result
    }

    /// Visits the jammed set `jammed` and its supersets that add edges from
    /// `order[start..]`; returns true on a beta cut-off.
    fn jammed_sets(
        &mut self,
        state: &State,
        walk: &mut LastStepWalk<'_, B>,
        start: usize,
        jammed: B,
    ) -> Result<bool, SolveError> {
        let value = self.jammed_value(state, walk, jammed)?;
        walk.best = walk.best.max(value);
        if walk.best >= walk.beta {
            return Ok(true);
        }
        let size = jammed.count() as usize;
        if size >= walk.max_jammed {
            return Ok(false);
        }
        let slots = walk.max_jammed - size - 1;
        walk.rank(size, start, slots);
        for idx in start..walk.buffers.order.len() {
            let e = walk.buffers.order[idx];
            let rest = walk.buffers.suffix[idx + 1];
            let grown = size + 1 + slots.min(rest.count() as usize);
            let floor = walk.alpha.max(walk.best);
            // First the node's own gains: the child's edge and the `slots`
            // best of the rest, then, if that does not cut, the child's.
            let own = walk.buffers.node_gains[size][idx - start];
            let quick =
                walk.bound.upper_from(walk.buffers.norms[size], own + walk.top(size, start, idx + 1, slots), grown);
            let mut upper = quick + room(quick);
            let grown_vector = upper > floor;
            if grown_vector {
                walk.grow(size, e);
                let WalkBuffers { vectors, gains, .. } = &mut walk.buffers;
                let precise = walk.bound.upper(&vectors[size + 1], rest, slots, grown, gains);
                upper = upper.min(precise + room(precise));
            }
            if upper > floor && walk.recoveries > 0 {
                // Its candidates hold every later child's sets, of at most
                // as many edges: a cut here cuts them all.
                let recovered = walk.recovered_upper(jammed | B::bit(e) | rest, size + 1, grown, floor);
                if recovered <= floor {
                    walk.best = walk.best.max(recovered);
                    return Ok(false);
                }
            }
            let cut = if upper <= floor {
                walk.best = walk.best.max(upper);
                // Every later child adds at most `slots + 1` edges of the
                // rest to `jammed`: one bound for all of them may end the
                // walk here.
                if idx + 1 < walk.buffers.order.len()
                    && walk.group_pruned(jammed, size, slots + 1, start, idx + 1, floor)
                {
                    return Ok(false);
                }
                false
            } else {
                if !grown_vector && size + 1 < walk.max_jammed {
                    walk.grow(size, e);
                }
                self.jammed_sets(state, walk, idx + 1, jammed | B::bit(e))?
            };
            if cut {
                return Ok(true);
            }
        }
        Ok(false)
    }

    /// The value of jamming exactly `jammed` (best affordable split into
    /// strong and normal), or an upper bound when it cannot beat the floor.
    fn jammed_value(&mut self, state: &State, walk: &LastStepWalk<'_, B>, jammed: B) -> Result<f64, SolveError> {
        let model = self.model;
        let size = u64::from(jammed.count());
        let Some(strong_count) = model.most_strong(size, state.e_a) else {
            return Ok(f64::NEG_INFINITY);
        };
        let floor = walk.alpha.max(walk.best);
        let no_recovery = self.leaf_payoff(state, jammed)?;
        if no_recovery <= floor || strong_count == size {
            return Ok(no_recovery);
        }
        let mut best = f64::NEG_INFINITY;
        for strong in Subsets::new(jammed, u32::try_from(strong_count).unwrap_or(u32::MAX)) {
            let normal = jammed & !strong;
            let floor = floor.max(best);
            let greedy = greedy_recovery(&walk.buffers.pull, normal, walk.recoveries);
            let mut reply = self.leaf_payoff(state, jammed & !greedy)?;
            if reply > floor {
                for recovered in model.defenses(normal, state.e_d) {
                    if recovered == greedy {
                        continue;
                    }
                    reply = reply.min(self.leaf_payoff(state, jammed & !recovered)?);
                    if reply <= floor {
                        break;
                    }
                }
            }
            best = best.max(reply);
            if best >= walk.beta {
                break;
            }
        }
        Ok(best)
    }

    /// At a last-step position whose payoffs are in the leaf cache: the
    /// defender's best reply value to `attack`, or a bound <= `floor` once
    /// a reply that low is found.
    fn last_step_reply(&mut self, state: &State, attack: Attack<B>, floor: f64) -> Result<f64, SolveError> {
        let mut reply = f64::INFINITY;
        for recovered in self.model.defenses(attack.normal, state.e_d) {
            reply = reply.min(self.leaf_payoff(state, attack.strong | (attack.normal & !recovered))?);
            if reply <= floor {
                break;
            }
        }
        Ok(reply)
    }

    /// The attacker's value of a position, exactly.
    fn value(&mut self, state: &State, steps_left: usize) -> Result<f64, SolveError> {
        let tag = self.load_key(state, steps_left);
        if steps_left == 1 || self.bounds(steps_left, tag).is_some() {
            return self.attacker(state, steps_left, f64::NEG_INFINITY, f64::INFINITY);
        }
        let q = pull(self.model, &state.x);
        let d = self.recoveries(state);
        self.check_branching(state)?;
        let split = RootSplit::<B>::new(self.model, state.e_a, &q, d);
        if split.moves < 2 * TASKS {
            return self.attacker(state, steps_left, f64::NEG_INFINITY, f64::INFINITY);
        }
        // Young brothers wait: the first (best-ranked) move alone, then the
        // others dealt to at most TASKS parallel tasks (see `RootSplit`),
        // each searching its moves with the best value it knows (the first
        // move's, then its own) as alpha. The split depends only on the
        // position, never on the thread count, so node counts and results
        // are the same with any number of threads.
        let mut best = self.defender(state, split.first, steps_left, f64::NEG_INFINITY, f64::INFINITY, &q)?;
        let mut best_move = split.first;
        let first = best;
        let outcomes = self.in_forks(split.tasks(), |task, t| {
            let mut local = f64::NEG_INFINITY;
            let mut local_move = None;
            for attack in split.task_moves(t, &q, d) {
                let v = task.defender(state, attack, steps_left, first.max(local), f64::INFINITY, &q)?;
                if v > local {
                    local = v;
                    local_move = Some(attack);
                }
            }
            Ok((local, local_move))
        });
        for outcome in outcomes {
            let ((local, local_move), meter, learnt) = outcome?;
            self.absorb(&meter, &learnt)?;
            if local > best {
                best = local;
                best_move = local_move.unwrap_or(best_move);
            }
        }
        self.record(steps_left, tag, best, f64::NEG_INFINITY, f64::INFINITY, Some(best_move));
        Ok(best)
    }

    /// The tie-broken equilibrium move pair at `state`, and the attacker's
    /// value M of the position.
    fn equilibrium_step(&mut self, state: &State, steps_left: usize) -> Result<(StepActions<B>, f64), SolveError> {
        let (attack, attack_value, value) = self.attack_step(state, steps_left)?;
        let recovered = self.reply_to(state, attack, attack_value, steps_left)?;
        Ok((StepActions { strong: attack.strong, normal: attack.normal, recovered }, value))
    }

    /// The attacker's tie-broken equilibrium move at `state`, its value and
    /// the value M of the position (the two are tied).
    fn attack_step(&mut self, state: &State, steps_left: usize) -> Result<(Attack<B>, f64, f64), SolveError> {
        let model = self.model;
        let value = self.value(state, steps_left)?;
        let q = pull(model, &state.x);
        // The first move in tie-break order whose value equals M.
        let rich_a = model.attacker_rich(state.e_a, steps_left);
        self.check_branching(state)?;
        let below = value - model.tie_margin(value);
        if steps_left == 1 {
            // The stage payoffs of this position, shared by every move.
            self.leaf.clear();
        }
        let tied = |v: f64| v > below && model.utilities_equal(v, value);
        let mut walk = model.attacks_by_key::<B>(state.e_a, rich_a);
        let first = if steps_left == 1 { usize::MAX } else { SCAN_ALONE };
        for attack in walk.by_ref().take(first) {
            let v = if steps_left == 1 {
                self.last_step_reply(state, attack, below)?
            } else {
                self.defender(state, attack, steps_left, below, f64::INFINITY, &q)?
            };
            if tied(v) {
                return Ok((attack, v, value));
            }
        }
        // Past the first moves, chunks of growing size, each cut into at
        // most TASKS slices searched in parallel, each slice up to its first
        // tied move: the first slice with one holds the move. Chunks and
        // slices depend only on the position, never on the thread count.
        let mut size = SCAN_ALONE;
        loop {
            size = (2 * size).min(SCAN_CHUNK);
            let chunk: Vec<Attack<B>> = walk.by_ref().take(size).collect();
            if chunk.is_empty() {
                break;
            }
            let slices: Vec<&[Attack<B>]> = chunk.chunks(chunk.len().div_ceil(TASKS)).collect();
            let found = self.in_forks(slices.len(), |task, t| {
                for &attack in slices[t] {
                    let v = task.defender(state, attack, steps_left, below, f64::INFINITY, &q)?;
                    if tied(v) {
                        return Ok(Some((attack, v)));
                    }
                }
                Ok(None)
            });
            let mut winner = None;
            for outcome in found {
                let (hit, meter, learnt) = outcome?;
                self.meter.absorb(&meter)?;
                if winner.is_none() && hit.is_some() {
                    // What the search of the move learnt serves its reply.
                    self.learn(&learnt);
                    winner = hit;
                }
            }
            if let Some((attack, v)) = winner {
                return Ok((attack, v, value));
            }
        }
        unreachable!("the move attaining M is tied with M")
    }

    /// The defender's tie-broken equilibrium reply to `attack`, whatever the
    /// attacker's own choice would be.
    fn reply_step(&mut self, state: &State, attack: Attack<B>, steps_left: usize) -> Result<B, SolveError> {
        let attack_value = if steps_left == 1 {
            self.leaf.clear();
            self.last_step_reply(state, attack, f64::NEG_INFINITY)?
        } else {
            let q = pull(self.model, &state.x);
            self.defender(state, attack, steps_left, f64::NEG_INFINITY, f64::INFINITY, &q)?
        };
        self.reply_to(state, attack, attack_value, steps_left)
    }

    /// The first recovery in tie-break order whose value equals
    /// `attack_value`, the minimum over the replies to `attack`.
    fn reply_to(
        &mut self,
        state: &State,
        attack: Attack<B>,
        attack_value: f64,
        steps_left: usize,
    ) -> Result<B, SolveError> {
        let model = self.model;
        let rich_d = model.defender_rich(state.e_d, steps_left);
        let mut replies: Vec<B> = model.defenses(attack.normal, state.e_d).collect();
        replies.sort_by_key(|&d| Model::defense_key(d, rich_d));
        let above = attack_value + model.tie_margin(attack_value);
        let mut next = state.clone();
        for recovered in replies {
            let actions = StepActions { strong: attack.strong, normal: attack.normal, recovered };
            let v = if steps_left > 1 {
                self.count_node()?;
                let r = model.apply(state, actions, &mut next).payoff;
                r + self.attacker(&next, steps_left - 1, f64::NEG_INFINITY, above - r + margin(above, r))?
            } else {
                self.leaf_payoff(state, actions.removed())?
            };
            if v < above && model.utilities_equal(v, attack_value) {
                return Ok(recovered);
            }
        }
        unreachable!("the recovery attaining the minimum is tied with it")
    }
}

/// A session of the zero-sum exact search: one table for every question.
struct ExactSession<'a, B: Bits> {
    search: Search<'a, 'static, B>,
}

impl<B: Bits> Session for ExactSession<'_, B> {
    fn attack(&mut self, state: &State, steps: usize) -> Result<(Attack, Pair), SolveError> {
        let (attack, _, value) = self.search.attack_step(state, steps)?;
        self.search.meter.publish()?;
        Ok((attack.to(), Pair { attacker: value, defender: -value + 0.0 }))
    }

    fn reply(&mut self, state: &State, attack: Attack, steps: usize) -> Result<EdgeSet, SolveError> {
        let recovered = self.search.reply_step(state, attack.to(), steps)?;
        self.search.meter.publish()?;
        Ok(recovered.to())
    }

    fn nodes(&self) -> u64 {
        self.search.meter.nodes()
    }

    fn next_game(&mut self) {
        self.search.meter.next_game();
    }
}

/// The meter of a search within `options`' node budget, monitor and
/// deadline.
fn meter(options: SolveOptions<'_>) -> Meter<'_> {
    Meter::new(INFO.name, INFO.node_advice, options.max_nodes, options.monitor).until(options.deadline)
}

/// The zero-sum search of a game from `root` with `free` bytes for its
/// tables: half for its own, half shared among its parallel tasks.
fn zero_sum_search<'a, 's, B: Bits>(model: &'a Model, root: &State, meter: Meter<'a>, free: u64) -> Search<'a, 's, B> {
    Search::new(model, root, meter, Share::of(free / 2), Share::of(free / 2 / TASKS as u64))
}

impl Exact {
    fn check_lists<B: Bits>(model: &Model, root: &State, options: SolveOptions<'_>) -> Result<u64, SolveError> {
        let (horizon, path_steps) = (model.horizon, options.path_steps);
        check_move_lists("exact", model, root, options, |depth| bytes_per_move::<B>(depth, horizon, path_steps))
    }

    /// Refuses a game whose move lists cannot fit the memory budget.
    pub(crate) fn check_memory(model: &Model, root: &State, options: SolveOptions<'_>) -> Result<(), SolveError> {
        with_width!(model.m(), B => Self::check_lists::<B>(model, root, options)).map(|_| ())
    }

    /// [`Solver::solve`] with edge sets of width `B`; the nodes of a search
    /// that is not `counted` (a preflight probe) stay out of the monitor's
    /// count.
    fn solve_as<B: Bits>(
        model: &Model,
        root: &State,
        options: SolveOptions<'_>,
        counted: bool,
    ) -> Result<Solution, SolveError> {
        let lists = Self::check_lists::<B>(model, root, options)?;
        let free = options.max_memory.saturating_sub(BASELINE_BYTES + lists);
        let meter = |options| if counted { meter(options) } else { meter(options).uncounted() };
        if !model.is_zero_sum() {
            let mut search = Fast::<B>::new(model, meter(options), model.horizon, general_memory(free));
            let solution = solve_path(&mut search, model, root, options.path_steps)?;
            search.meter().publish()?;
            return Ok(solution);
        }
        let mut search = zero_sum_search::<B>(model, root, meter(options), free);
        let mut state = root.clone();
        let mut next = root.clone();
        let mut path = Vec::with_capacity(model.horizon);
        let mut root_value = 0.0;
        for played in 0..options.path_steps.clamp(1, model.horizon) {
            let (actions, value) = search.equilibrium_step(&state, model.horizon - played)?;
            if played == 0 {
                root_value = value;
            }
            model.apply(&state, actions, &mut next);
            std::mem::swap(&mut state, &mut next);
            path.push(actions.to());
        }
        search.meter.publish()?;
        Ok(Solution {
            path,
            value: root_value,
            defender_value: -root_value + 0.0,
            nodes: search.meter.nodes(),
            bracket: None,
        })
    }

    /// A fail-soft search of the zero-sum game at `root` within the window
    /// (`alpha`, `beta`), without the equilibrium path: a value v <= alpha
    /// is an upper bound on the game's value, v >= beta a lower bound, and
    /// a v between them the value itself. Returns v and the nodes taken:
    /// what a bound on a larger game asks of a smaller one.
    ///
    /// # Errors
    /// As [`Solver::solve`]: a budget, the deadline, or an interruption.
    pub fn window(
        model: &Model,
        root: &State,
        alpha: f64,
        beta: f64,
        options: SolveOptions<'_>,
    ) -> Result<(f64, u64), SolveError> {
        with_width!(model.m(), B => Self::window_as::<B>(model, root, alpha, beta, options))
    }

    /// [`Exact::window`] with edge sets of width `B`.
    fn window_as<B: Bits>(
        model: &Model,
        root: &State,
        alpha: f64,
        beta: f64,
        options: SolveOptions<'_>,
    ) -> Result<(f64, u64), SolveError> {
        if !model.is_zero_sum() {
            return Err(SolveError::Unsupported { solver: INFO.name, what: "a windowed search of a general-sum game" });
        }
        // No path: no position of the equilibrium path lists its moves.
        let options = SolveOptions { path_steps: 0, ..options };
        let lists = Self::check_lists::<B>(model, root, options)?;
        let free = options.max_memory.saturating_sub(BASELINE_BYTES + lists);
        let mut search = zero_sum_search::<B>(model, root, meter(options), free);
        let value = search.attacker(root, model.horizon.max(1), alpha, beta)?;
        search.meter.publish()?;
        Ok((value, search.meter.nodes()))
    }

    /// [`Solver::session`] with edge sets of width `B`.
    fn session_as<'a, B: Bits>(
        model: &'a Model,
        root: &State,
        options: SolveOptions<'a>,
    ) -> Result<Box<dyn Session + 'a>, SolveError> {
        let lists = Self::check_lists::<B>(model, root, options)?;
        let free = options.max_memory.saturating_sub(BASELINE_BYTES + lists);
        if !model.is_zero_sum() {
            return Ok(Box::new(Fast::<B>::new(model, meter(options), model.horizon, general_memory(free))));
        }
        let search = zero_sum_search::<B>(model, root, meter(options), free);
        Ok(Box::new(ExactSession { search }))
    }
    /// The preflight estimate: the same game solved with horizons 1, 2, ...
    /// while that stays cheap (each probe within `probe_budget` nodes),
    /// extrapolated to the full
    /// horizon of two steps or more, and never below the attacker's
    /// affordable moves at the root (each is searched, at one node at
    /// least, in a game of two steps or more). With two probes or more the
    /// growth per step is the smaller of the last two measured; with the
    /// one-step probe alone, [`first_step_growth`]; with none, the root's
    /// moves alone. The probes' nodes are no game's: they stay out of the
    /// monitor's count (the progress bar), which counts the games' nodes
    /// alone.
    fn survey(model: &Model, root: &State, options: SolveOptions<'_>, probe_budget: u64) -> Estimate {
        let attacks = estimate::attack_count(model, root.e_a);
        let mut counts: Vec<(usize, u64)> = Vec::new();
        for h in 1..model.horizon {
            let shorter = Model { horizon: h, ..model.clone() };
            let probe = SolveOptions { max_nodes: probe_budget, path_steps: 1, ..options };
            match with_width!(model.m(), B => Self::solve_as::<B>(&shorter, root, probe, false)) {
                Ok(solution) => counts.push((h, solution.nodes)),
                // A probe that does not finish (its budget, an interruption,
                // memory) ends the probing; the run itself meets the same
                // limit, if any, with its own message.
                Err(_) => break,
            }
            if let [.., (_, before), (_, last)] = counts[..] {
                #[expect(clippy::cast_precision_loss, reason = "an estimate")]
                if last as f64 * (last as f64 / before.max(1) as f64) > probe_budget as f64 {
                    break;
                }
            }
        }
        let Some(&(last_h, last_nodes)) = counts.last() else {
            return Estimate {
                nodes: attacks,
                basis: format!("the attacker's {} affordable moves at the root, each searched", count_text(attacks)),
                nodes_at: None,
            };
        };
        #[expect(clippy::cast_precision_loss, reason = "an estimate")]
        let ratios: Vec<f64> = counts.windows(2).map(|w| w[1].1 as f64 / w[0].1.max(1) as f64).collect();
        #[expect(clippy::cast_precision_loss, reason = "an estimate")]
        // With two probes or more, the smaller of the last two growth
        // rates: the estimate errs low.
        let (ratio, basis) = if let Some(&last_ratio) = ratios.last() {
            let ratio = ratios.iter().rev().take(2).copied().fold(last_ratio, f64::min).max(1.0);
            let basis = format!(
                "extrapolated from this game with horizons 1 to {last_h}: {} nodes at h = {last_h}, about \
                 {ratio:.1} times more per step",
                nodes_text(last_nodes)
            );
            (ratio, basis)
        } else {
            let two_steps = (last_nodes as f64 * first_step_growth(attacks)).max(attacks);
            let ratio = (two_steps / last_nodes.max(1) as f64).max(1.0);
            let basis = format!(
                "extrapolated from this game with horizon 1: {} nodes, about {} times more per step for the \
                 attacker's {} affordable moves",
                nodes_text(last_nodes),
                count_text(ratio),
                count_text(attacks)
            );
            (ratio, basis)
        };
        #[expect(
            clippy::cast_precision_loss,
            clippy::cast_possible_wrap,
            clippy::cast_possible_truncation,
            reason = "an estimate"
        )]
        let nodes_at = |h: usize| match counts.get(h - 1) {
            Some(&(_, nodes)) => nodes as f64,
            None => (last_nodes as f64 * ratio.powi((h - last_h) as i32)).max(attacks),
        };
        Estimate { nodes: nodes_at(model.horizon), basis, nodes_at: Some((1..=model.horizon).map(nodes_at).collect()) }
    }

    /// The preflight of the exact search of the game at `root`: refuses it
    /// when its estimate ([`Exact::survey`]) exceeds the budget
    /// [`PROBE_MARGIN`] times over (only when the brute-force tree does not
    /// fit the budget: a game that fits it is never refused), and returns
    /// the estimate when the search fits but needs [`WARN_NODES`] nodes or
    /// more. Games of one step, and games whose brute-force tree fits both
    /// the budget and [`WARN_NODES`], are not probed.
    ///
    /// # Errors
    /// [`SolveError::TooManyNodes`].
    pub(crate) fn estimate(
        model: &Model,
        root: &State,
        options: SolveOptions<'_>,
    ) -> Result<Option<Estimate>, SolveError> {
        if model.horizon < 2 {
            return Ok(None);
        }
        let max_nodes = options.max_nodes;
        let tree = estimate::brute_tree_size(model, root);
        #[expect(clippy::cast_precision_loss, reason = "a budget comparison")]
        let fits = tree <= max_nodes as f64;
        if fits && tree < WARN_NODES {
            return Ok(None);
        }
        // Each probe within 1/PROBE_SHARE of the budget (PROBE_MIN nodes at
        // least); for a game that fits the budget, probed for the warning
        // alone, within 1/20 of the warning's threshold.
        let mut probe_budget = (max_nodes / PROBE_SHARE).max(PROBE_MIN).min(max_nodes);
        if fits {
            probe_budget = probe_budget.min(WARN_PROBE);
        }
        let estimate = Self::survey(model, root, options, probe_budget);
        #[expect(clippy::cast_precision_loss, reason = "a budget comparison")]
        if !fits && estimate.nodes > PROBE_MARGIN * max_nodes as f64 {
            #[expect(clippy::cast_precision_loss, reason = "a budget comparison")]
            let fits = estimate
                .nodes_at
                .as_ref()
                .map(|at| at.iter().rposition(|&n| n <= max_nodes as f64).map(|i| (i + 1, at[i])));
            let advice = match fits {
                Some(Some((h, nodes))) => format!(
                    "lower game.horizon to at most {h} (about {} nodes), use solver = \"bounded\" (a certified \
                     bracket [L, U] on each game's value, in bounded time), or raise game.max_nodes if you can wait",
                    count_text(nodes)
                ),
                Some(None) => "use solver = \"bounded\" (a certified bracket [L, U] on each game's value, in bounded \
                               time), or raise game.max_nodes: even a one-step game needs more"
                    .to_string(),
                None => "use solver = \"bounded\" (a certified bracket [L, U] on each game's value, in bounded time), \
                         lower the attacker's energy (attacker.kappa, attacker.rho), or raise game.max_nodes if you can \
                         wait"
                    .to_string(),
            };
            return Err(SolveError::TooManyNodes {
                solver: "exact",
                estimate: estimate.nodes,
                max_nodes,
                basis: estimate.basis,
                advice,
            });
        }
        Ok((estimate.nodes >= WARN_NODES).then_some(estimate))
    }
}

/// What the preflight estimates of a game's exact search.
pub(crate) struct Estimate {
    /// Nodes of the whole game.
    pub(crate) nodes: f64,
    /// How the estimate was made, for messages.
    pub(crate) basis: String,
    /// Nodes of the same game with horizons 1, 2, ..., h (measured where
    /// probed; `None`: no probe finished).
    nodes_at: Option<Vec<f64>>,
}

impl Estimate {
    /// What a warning says of it: the nodes, the time they take at
    /// [`NODES_PER_SECOND`] (a fixed rate, so that the words never depend
    /// on the machine or its load) and how it was made.
    pub(crate) fn text(&self) -> String {
        format!(
            "the exact search needs about {} nodes (about {} at {} nodes/s; {})",
            count_text(self.nodes),
            duration_text(self.nodes / NODES_PER_SECOND),
            count_text(NODES_PER_SECOND),
            self.basis
        )
    }
}

/// A duration in seconds for messages: `45 s`, `3.5 min`, `2 h`,
/// `1,234 days`.
fn duration_text(seconds: f64) -> String {
    let (value, unit) = if seconds < 60.0 {
        (seconds, "s")
    } else if seconds < 3600.0 {
        (seconds / 60.0, "min")
    } else if seconds < 86_400.0 {
        (seconds / 3600.0, "h")
    } else {
        (seconds / 86_400.0, "days")
    };
    let text = if value >= 10.0 { count_text(value) } else { format!("{value:.1}").replace(".0", "") };
    format!("{text} {unit}")
}

/// The growth of the exact search's nodes from the one-step game to the
/// two-step game, for a game with `attacks` affordable attacker moves at
/// its root: the model the preflight extrapolates with when only the
/// one-step probe finished (every game of two steps, and longer games
/// whose two-step probe did not fit), max(2, attacks^0.15).
///
/// A lower envelope, so that the estimate errs low: fitted under the
/// ratio nodes(h = 2) / nodes(h = 1) of the exact search (one path step,
/// from the scenario's initial state) on 49 scenarios, none below it:
/// the 30 reference vectors (attacks 1 to 651, ratios 2.0 to
/// 19.8; the ratio is 2.0 at 3 and 5 attacks), examples/gap, path4,
/// path4-a01, ten-graphml and sensor-50 (7381 attacks, 147), bench/k5
/// (891, 5.9), ten-h2, scale-m12 to scale-m20 (5096 to 48510 attacks,
/// 10.1 to 20.8), harary12-m24 and -m30 (110955 and 309752, 23.8 and
/// 34.4), and the real networks florentine (10206, 7.6), karate
/// (34 agents, 78 edges: 1.74e6 attacks, 136478 then 1849583 nodes,
/// 13.6) and davis (2.91e6, 11.6; the closest to the envelope, 9.3). The
/// growth from two steps to three was 1.7 to 1300 on the same instances,
/// far above this model's rate on every instance of more than 20 attacks,
/// so using the rate for later steps errs low too.
fn first_step_growth(attacks: f64) -> f64 {
    attacks.max(1.0).powf(0.15).max(2.0)
}

/// The memory of a general-sum search within `free` bytes: most for its
/// positions, some for its stage caches (tables may briefly hold one and a
/// half times their size while they double).
fn general_memory(free: u64) -> Memory {
    Memory {
        positions: free / 2,
        stages: free / 8,
        leaf_entries: usize::try_from(free / 16).unwrap_or(usize::MAX) / BYTES_PER_LEAF,
    }
}

/// The preflight probes spend at most 1/PROBE_SHARE of the node budget...
const PROBE_SHARE: u64 = 1000;
/// ... and at least this many nodes.
const PROBE_MIN: u64 = 100_000;
/// A game is refused only when its estimate exceeds the budget this many
/// times over.
const PROBE_MARGIN: f64 = 4.0;
/// A game whose exact search needs about this many nodes or more (some
/// 20 s at [`NODES_PER_SECOND`]) is named in a warning before the run.
pub(crate) const WARN_NODES: f64 = 2e7;
/// The most nodes a probe takes for a game probed for the warning alone
/// (one whose brute-force tree fits the budget, so never refused).
const WARN_PROBE: u64 = 1_000_000;
/// The rate a warning quotes times at: about what the exact search visits
/// on two cores (BENCHMARKS.md: karate over 3 steps, 5.5e6 nodes in
/// 4.5 s), fixed so that a warning's words do not depend on the machine.
pub(crate) const NODES_PER_SECOND: f64 = 1e6;

impl Solver for Exact {
    fn info(&self) -> &'static SolverInfo {
        &INFO
    }

    fn solve(&self, model: &Model, root: &State, options: SolveOptions<'_>) -> Result<Solution, SolveError> {
        with_width!(model.m(), B => Self::solve_as::<B>(model, root, options, true))
    }

    fn session<'a>(
        &self,
        model: &'a Model,
        root: &State,
        options: SolveOptions<'a>,
    ) -> Result<Box<dyn Session + 'a>, SolveError> {
        with_width!(model.m(), B => Self::session_as::<B>(model, root, options))
    }

    fn preflight(&self, model: &Model, root: &State, options: SolveOptions<'_>) -> Result<Vec<String>, SolveError> {
        Self::check_memory(model, root, options)?;
        Ok(Self::estimate(model, root, options)?
            .map(|estimate| {
                format!(
                    "{}; consider solver = \"bounded\" (a certified bracket [L, U] on each game's value, in bounded \
                     time)",
                    estimate.text()
                )
            })
            .into_iter()
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;

    #[test]
    fn tables_stay_within_their_share() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/path4.toml");
        let mut scenario = Scenario::load(&path).unwrap();
        scenario.model.horizon = 6;
        let root = scenario.model.initial_state(&scenario.x0);
        let share = Share::of(256 * 1024);
        let mut search = Search::<u64>::new(
            &scenario.model,
            &root,
            Meter::new(INFO.name, INFO.node_advice, u64::MAX, None),
            share,
            Share::of(64 * 1024),
        );
        let value = search.value(&root, 6).unwrap();
        assert!(search.table.bytes() as u64 <= share.table_bytes, "{} > {}", search.table.bytes(), share.table_bytes);
        assert!(search.leaf.len() <= 2 * share.leaf_entries);
        // Against a search with room for every position.
        let mut roomy = Search::<u64>::new(
            &scenario.model,
            &root,
            Meter::new(INFO.name, INFO.node_advice, u64::MAX, None),
            Share::of(1 << 30),
            Share::of(1 << 28),
        );
        assert_eq!(roomy.value(&root, 6).unwrap().to_bits(), value.to_bits());
        assert!(roomy.meter.nodes() < search.meter.nodes());
    }
}
