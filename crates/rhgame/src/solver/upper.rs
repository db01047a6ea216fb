//! The bounded solver's deep upper bound on a game's value (the game of
//! paper Sec. 4; docs/MODEL.md, "The bounded solver"): the first step
//! relaxed as in [`Model::game_upper_bound`], the rest of the game solved
//! exactly by [`Exact::value`].
//!
//! The relaxation: at the first step the defender recovers as many of the
//! normally jammed edges as it can afford, and the attacker chooses which
//! edges stay removed. Against any one defender reply the attacker gets at
//! least what it gets against the best one, so
//!
//! V = max_A min_D [r(R(A, D)) + V'(x(R), e(A, D))]
//!   <= max over first-step outcomes (R, e) of r(R) + V'(x(R), e),
//!
//! with V' the exact value of the game of h - 1 steps that follows, R any
//! set of as many edges as an attack and that reply remove, and e the
//! energies they leave. V' never falls as the attacker's energy grows or
//! the defender's shrinks (more energy is a superset of moves at every
//! later position), so of the outcomes that remove the same number of
//! edges only those with energies not dominated by another's are kept.
//!
//! Each outcome o keeps an interval [lo_o, hi_o] around r(R) + V'(o),
//! starting from hi_o = r(R) plus [`Model::game_upper_bound`]'s cheap bound
//! on V'; the bound is max over o of hi_o, sound at every moment. The
//! outcomes with the largest hi_o are tested in turn with a null-window
//! search of the rest ([`Exact::window`]): "is V'(o) at most t - r(R)?" for
//! a level t just below hi_o (the goal, or the next largest hi, or the
//! middle of the interval). A search that fails low proves hi_o <= t; one
//! that fails high proves lo_o >= t, and the next test of o bisects. The
//! search stops once the bound reaches the goal (the caller's lower bound
//! on the value, or what meets its gap target), once the outcome with the
//! largest hi_o is settled (its interval closed: the bound is then the
//! relaxation's exact value), or at a node budget or deadline. Once a test
//! of o has failed high, the next one searches the whole rest of its
//! interval above the goal, which settles it. A test that needs more than
//! its node allowance ([`TEST_NODES`] at first) leaves its outcome's bound
//! as it is (still sound); the outcome is tested again with [`GROWTH`]
//! times the allowance, up to [`MOST_TEST_NODES`].
//!
//! **Forced outcomes.** An outcome whose removed set the attacker can jam
//! strongly with the energies it leaves (or the empty set, nothing
//! jammed) is forced: against that attack the defender has no reply but
//! to recover nothing, so the game's value is at least r(R) + V'(o), and a
//! proven lo_o is a lower bound on V. The best such lo_o raises the goal
//! as the search goes, and is returned ([`Forced`]) for the caller to play.
//!
//! The outcomes of the largest hi_o are tested in batches of up to
//! [`BATCH`] in parallel (as many as what is left of the node budget pays
//! [`TEST_NODES`] each, one at least); batches and levels depend only on the game, so the bound and
//! its node count are the same with any number of threads (a deadline
//! aside).

use std::collections::BinaryHeap;
use std::sync::atomic::{AtomicBool, Ordering};

use rayon::prelude::*;

use crate::bits::{Bits, EdgeSet, Subsets, binomial, with_width};
use crate::energy::Energy;
use crate::game::bound::room;
use crate::game::{Model, State};
use crate::solver::budget::SolveError;
use crate::solver::exact::Exact;
use crate::solver::solve::{SolveOptions, Stop};
use crate::solver::tasks::in_order;

/// The most work the bound spends on the cheap bounds of the first-step
/// outcomes, in outcomes times edges, in the anytime search (about a
/// million outcomes on a network of 500 edges, listed in seconds); beyond
/// it the cheap bound of the whole game alone is used.
const MAX_WORK: f64 = 1.0e9;

/// [`MAX_WORK`] without the anytime search, where a game's bound must stay
/// quick: networks of up to about 100 edges.
const QUICK_WORK: f64 = 8.0e5;

/// First-step outcomes tested at once.
const BATCH: usize = 8;

/// The nodes a first test of an outcome may take; an outcome whose test
/// needs more is tested again with [`GROWTH`] times the nodes while the
/// budget allows, up to [`MOST_TEST_NODES`] (the same on every machine).
const TEST_NODES: u64 = 2_000_000;

/// How much more an outcome's next test may take when its last one ran
/// out of nodes.
const GROWTH: u64 = 4;

/// The most nodes one test may take; an outcome whose test needs more
/// keeps its bound and is not tested again.
const MOST_TEST_NODES: u64 = TEST_NODES * GROWTH * GROWTH * GROWTH;

/// Rounds of tests without progress after which the search gives up
/// (a guard: every round closes an interval or lowers a bound).
const STALLED_ROUNDS: usize = 3;

/// How far the rest bound of each outcome is taken deeper (removed sets).
const REST_SETS: f64 = 0.0;

/// What [`deep_upper`] found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Deep {
    /// An upper bound on the game's value.
    pub upper: f64,
    /// Nodes the exact searches of the rest took.
    pub nodes: u64,
    /// The forced outcome of the largest proven lower end, if any beats the
    /// caller's lower bound.
    pub forced: Option<Forced>,
}

/// A first-step outcome the attacker can force: the removed set jammed
/// strongly (or nothing jammed), so that the defender has no reply but to
/// recover nothing. Its r(R) + V' is then a lower bound on the game's
/// value, at least `lower`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Forced {
    /// The edges jammed strongly at the first step.
    pub removed: EdgeSet,
    /// A proven lower bound on r(R) + V' (the game's value is at least it).
    pub lower: f64,
}

/// One first-step outcome: its removed set, the energies it leaves, its
/// stage payoff, and the interval known around r(R) + V'.
struct Outcome<B: Bits> {
    removed: B,
    energies: (Energy, Energy),
    payoff: f64,
    lo: f64,
    hi: f64,
    /// Its tests ran out of [`MOST_TEST_NODES`].
    hard: bool,
    /// The nodes its next test may take.
    budget: u64,
    /// The attacker reaches it by jamming the removed set strongly, with no
    /// reply left to the defender ([`Forced`]).
    forced: bool,
}

impl<B: Bits> Outcome<B> {
    /// Whether the interval is closed, up to rounding.
    fn settled(&self) -> bool {
        self.hard || self.hi - self.lo <= room(self.hi)
    }

    /// Narrows the interval by the fail-soft value `value` of V' searched
    /// in the window (`alpha`, `beta`) of r(R) + V': at most alpha proves
    /// an upper end, at least beta a lower end, and between them it is the
    /// value itself. True when the interval narrowed.
    fn record(&mut self, value: f64, alpha: f64, beta: f64) -> bool {
        let sum = self.payoff + value;
        let mut narrowed = false;
        if value < beta - self.payoff {
            let high = sum + room(sum);
            narrowed |= high < self.hi;
            self.hi = self.hi.min(high);
        }
        if value > alpha - self.payoff {
            let low = sum - room(sum);
            narrowed |= low > self.lo;
            self.lo = self.lo.max(low);
        }
        narrowed
    }
}

/// The deep upper bound on the value of the game of `model` at `root`
/// (see the module's documentation), lowered until it reaches the goal
/// (`lower` plus `gap` times max(1, |lower|), where `lower` rises to the
/// best forced outcome's proven lower end), within `options.max_nodes` and
/// `options.deadline`; `None` when the game
/// has one step, the payoff admits no bound, the first step has more
/// outcomes than [`MAX_WORK`] (or [`QUICK_WORK`]) allows, or the deadline passes before they
/// are all listed.
///
/// # Errors
/// An interruption by the monitor (a deadline or a budget only stops the
/// search early).
pub(crate) fn deep_upper(
    model: &Model,
    root: &State,
    lower: f64,
    gap: f64,
    options: SolveOptions<'_>,
) -> Result<Option<Deep>, SolveError> {
    if model.horizon < 2 || !model.is_zero_sum() || model.a < 0.0 || model.b < 0.0 {
        return Ok(None);
    }
    with_width!(model.m(), B => deep_as::<B>(model, root, Goal { lower, gap }, options))
}

/// Where [`deep_upper`] may stop: a lower bound on the game's value (it
/// rises with the forced outcomes' proven lower ends) and the relative gap
/// sought above it.
#[derive(Clone, Copy)]
struct Goal {
    lower: f64,
    gap: f64,
}

impl Goal {
    fn level(self) -> f64 {
        self.lower + self.gap * self.lower.abs().max(1.0)
    }
}

/// The first-step outcomes whose energies no other outcome removing as
/// many edges beats: (edges removed, energies after).
fn kept_outcomes(model: &Model, root: &State) -> Vec<(usize, (Energy, Energy))> {
    let mut out: Vec<(usize, (Energy, Energy))> = model
        .relaxed_moves(root.e_a, root.e_d)
        .into_iter()
        .map(|(strong, normal, recovered, removed)| {
            let after = model.next_energies(
                root.e_a,
                root.e_d,
                model.attack_cost_of(strong, normal),
                model.defense_cost_of(recovered),
            );
            (removed, after)
        })
        .collect();
    out.sort_unstable();
    out.dedup();
    let all = out.clone();
    out.retain(|&(r, (a, d))| !all.iter().any(|&(r2, (a2, d2))| r2 == r && a2 >= a && d2 <= d && (a2, d2) != (a, d)));
    out
}

/// Every first-step outcome with its cheap bound, in enumeration order;
/// `None` once `deadline` passes.
fn outcomes<B: Bits>(
    model: &Model,
    rest: &Model,
    root: &State,
    kept: &[(usize, (Energy, Energy))],
    sizes: &[usize],
    deadline: Option<std::time::Instant>,
) -> Option<Vec<Outcome<B>>> {
    let all: B = model.attackable();
    // The energies an attack that jams `size` edges strongly leaves, the
    // defender recovering nothing.
    let strong_only = |size: usize| {
        let strong = size as u64;
        (strong <= model.max_strong(root.e_a))
            .then(|| model.next_energies(root.e_a, root.e_d, model.attack_cost_of(strong, 0), model.defense_cost_of(0)))
    };
    let removed_sets: Vec<B> =
        sizes.iter().flat_map(|&r| Subsets::new(all, u32::try_from(r).unwrap_or(u32::MAX))).collect();
    let negative_c = model.shared_negative_index_table(root);
    let late = AtomicBool::new(false);
    let all = removed_sets
        .par_iter()
        .flat_map_iter(|&removed| {
            if late.load(Ordering::Relaxed) || deadline.is_some_and(|d| std::time::Instant::now() >= d) {
                late.store(true, Ordering::Relaxed);
                return Vec::new();
            }
            let mut x = vec![0.0; root.x.len()];
            let payoff = model.removal_payoff(&root.x, removed, &mut x);
            let size = removed.count() as usize;
            kept.iter()
                .filter(|k| k.0 == size)
                .map(|&(_, energies)| {
                    let next = State { x: x.clone(), e_a: energies.0, e_d: energies.1 };
                    let hi = payoff + rest.upper_bound_within(&next, &negative_c, REST_SETS);
                    let hi = hi + room(hi);
                    let forced = strong_only(size) == Some(energies);
                    Outcome {
                        removed,
                        energies,
                        payoff,
                        lo: f64::NEG_INFINITY,
                        hi,
                        hard: false,
                        budget: TEST_NODES,
                        forced,
                    }
                })
                .collect::<Vec<_>>()
        })
        .collect();
    (!late.load(Ordering::Relaxed)).then_some(all)
}

/// The window (alpha, beta) of r(R) + V' outcome `o` is tested in, given
/// the goal and the largest hi of the outcomes not in its batch. A first
/// test is a null window at a level just below hi (the goal, the next
/// largest hi, or the middle of the interval); once a test has failed
/// high, the window is the rest of the interval above the goal, so that a
/// search inside it settles the outcome at once.
fn window<B: Bits>(o: &Outcome<B>, goal: f64, next_hi: f64) -> (f64, f64) {
    let floor = if o.lo.is_finite() { o.lo.max(goal) } else { goal };
    if o.lo.is_finite() && floor < o.hi {
        return (floor, o.hi);
    }
    let target = goal.max(next_hi);
    let t = if target > floor && target < o.hi - room(o.hi) { target } else { f64::midpoint(floor.min(o.hi), o.hi) };
    (t, t + 1e-12 * t.abs().max(1.0))
}

/// An outcome's place in the queue of tests: the largest hi first, ties to
/// the outcome listed first. `hi` is the outcome's while it waits: only
/// an outcome taken out for a test has its hi changed, and it goes back in
/// with the new one.
#[derive(Clone, Copy, PartialEq)]
struct Queued {
    hi: f64,
    index: usize,
}

impl Eq for Queued {}

impl Ord for Queued {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.hi.total_cmp(&other.hi).then(other.index.cmp(&self.index))
    }
}

impl PartialOrd for Queued {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

/// The next tests, taken from the front of `queue` (largest hi first): up
/// to [`BATCH`] outcomes while unsettled, each with its node allowance, as
/// many as `left` nodes pay in full, and one at least, with what is left.
fn batch<B: Bits>(all: &[Outcome<B>], queue: &mut BinaryHeap<Queued>, left: u64) -> Vec<(usize, u64)> {
    let mut batch: Vec<(usize, u64)> = Vec::new();
    let mut promised = 0u64;
    while let Some(&Queued { index: i, .. }) = queue.peek() {
        if batch.len() == BATCH || all[i].settled() {
            break;
        }
        let budget = all[i].budget.min(left.saturating_sub(promised));
        if budget == 0 || (!batch.is_empty() && budget < all[i].budget) {
            break;
        }
        queue.pop();
        promised = promised.saturating_add(budget);
        batch.push((i, budget));
    }
    batch
}

fn deep_as<B: Bits>(
    model: &Model,
    root: &State,
    mut goal: Goal,
    options: SolveOptions<'_>,
) -> Result<Option<Deep>, SolveError> {
    let kept = kept_outcomes(model, root);
    let mut sizes: Vec<usize> = kept.iter().map(|k| k.0).collect();
    sizes.dedup();
    let m = model.attackable_count();
    #[expect(clippy::cast_precision_loss, reason = "a budget")]
    let work: f64 = sizes
        .iter()
        .map(|&r| binomial(m as u64, r as u64) * kept.iter().filter(|k| k.0 == r).count() as f64)
        .sum::<f64>()
        * model.m() as f64;
    // Listing the outcomes counts one node each: a node limit bounds it.
    #[expect(clippy::cast_precision_loss, reason = "a budget")]
    let listed = work / model.m().max(1) as f64;
    // The list takes at most a quarter of the memory budget; the tests'
    // searches have the rest.
    #[expect(clippy::cast_precision_loss, reason = "a budget")]
    let over = listed > options.max_nodes as f64
        || listed * (std::mem::size_of::<Outcome<B>>() + std::mem::size_of::<B>()) as f64
            > options.max_memory as f64 / 4.0;
    if over || work > if options.anytime.is_on() { MAX_WORK } else { QUICK_WORK } {
        return Ok(None);
    }
    let rest = Model { horizon: model.horizon - 1, ..model.clone() };
    let Some(mut all) = outcomes::<B>(model, &rest, root, &kept, &sizes, options.deadline) else {
        return Ok(None);
    };
    #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "at most the node budget")]
    let mut nodes = listed as u64;
    let mut stalled = 0;
    // The outcomes by hi, largest first (ties in enumeration order); a
    // tested outcome goes back in with its new hi.
    let mut queue: BinaryHeap<Queued> = all.iter().enumerate().map(|(index, o)| Queued { hi: o.hi, index }).collect();
    while let Some(&Queued { hi, index: first }) = queue.peek() {
        if hi <= goal.level() || all[first].settled() {
            break;
        }
        let batch = batch(&all, &mut queue, options.max_nodes.saturating_sub(nodes));
        if batch.is_empty() {
            break;
        }
        let next_hi = queue.peek().map_or(f64::NEG_INFINITY, |q| q.hi);
        let tests: Vec<(usize, (f64, f64), u64)> =
            batch.iter().map(|&(i, budget)| (i, window(&all[i], goal.level(), next_hi), budget)).collect();
        let searched: Vec<Result<(f64, u64), SolveError>> = in_order(tests.len(), |t| {
            let (i, (alpha, beta), budget) = tests[t];
            let o = &all[i];
            let mut x = vec![0.0; root.x.len()];
            model.removal_payoff(&root.x, o.removed, &mut x);
            let state = State { x, e_a: o.energies.0, e_d: o.energies.1 };
            let test_options = SolveOptions { max_nodes: budget, ..options };
            Exact::window(&rest, &state, alpha - o.payoff, beta - o.payoff, test_options)
        });
        let mut stopped = false;
        let mut progress = false;
        for (&(i, (alpha, beta), budget), result) in tests.iter().zip(searched) {
            match result {
                Ok((value, used)) => {
                    nodes = nodes.saturating_add(used);
                    let o = &mut all[i];
                    progress |= o.record(value, alpha, beta);
                    if o.forced && o.lo > goal.lower {
                        goal.lower = o.lo;
                        // The caller plays the forced step when only it is
                        // asked for (see `Bounded`): L rises already.
                        if let Some(monitor) = options.monitor.filter(|_| options.path_steps <= 1) {
                            monitor.report_lower(goal.lower);
                        }
                    }
                }
                Err(error) => match Stop::of(&error, &SolveOptions { max_nodes: budget, ..options }) {
                    Some(Stop::Nodes) if budget == all[i].budget => {
                        nodes = nodes.saturating_add(budget);
                        let o = &mut all[i];
                        o.budget = o.budget.saturating_mul(GROWTH);
                        o.hard = o.budget > MOST_TEST_NODES;
                        progress = true;
                    }
                    Some(Stop::Nodes) => {
                        nodes = nodes.saturating_add(budget);
                        stopped = true;
                    }
                    Some(_) => stopped = true,
                    None => return Err(error),
                },
            }
        }
        queue.extend(batch.iter().map(|&(index, _)| Queued { hi: all[index].hi, index }));
        if let Some(monitor) = options.monitor {
            monitor.report_upper(queue.peek().map_or(f64::NEG_INFINITY, |q| q.hi));
        }
        stalled = if progress { 0 } else { stalled + 1 };
        if stopped || nodes >= options.max_nodes || stalled >= STALLED_ROUNDS {
            break;
        }
    }
    let upper = all.iter().map(|o| o.hi).fold(f64::NEG_INFINITY, f64::max);
    // The forced outcome of the largest proven lower end (the first in
    // enumeration order among equals).
    let forced = all
        .iter()
        .filter(|o| o.forced && o.lo.is_finite())
        .fold(None::<&Outcome<B>>, |best, o| if best.is_none_or(|b| o.lo > b.lo) { Some(o) } else { best })
        .map(|o| Forced { removed: o.removed.to::<EdgeSet>(), lower: o.lo });
    Ok(Some(Deep { upper, nodes, forced }))
}
