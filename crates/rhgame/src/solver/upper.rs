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
//! relaxation's exact value), or at a node budget or deadline. A test that
//! needs more than [`TEST_NODES`] nodes leaves its outcome's bound as it
//! is (still sound), and that outcome is not tested again.
//!
//! The outcomes of the largest hi_o are tested in batches of up to
//! [`BATCH`] in parallel (as many as what is left of the node budget pays
//! [`TEST_NODES`] each, one at least); batches and levels depend only on the game, so the bound and
//! its node count are the same with any number of threads (a deadline
//! aside).

use std::sync::atomic::{AtomicBool, Ordering};

use rayon::prelude::*;

use crate::bits::{Bits, Subsets, binomial, with_width};
use crate::energy::Energy;
use crate::game::bound::room;
use crate::game::{Model, State};
use crate::solver::budget::SolveError;
use crate::solver::exact::Exact;
use crate::solver::solve::{SolveOptions, Stop};

/// The most work the bound spends on the cheap bounds of the first-step
/// outcomes, in outcomes times edges, in the anytime search; beyond it the
/// cheap bound of the whole game alone is used.
const MAX_WORK: f64 = 1.0e7;

/// [`MAX_WORK`] without the anytime search, where a game's bound must stay
/// quick: networks of up to about 100 edges.
const QUICK_WORK: f64 = 8.0e5;

/// First-step outcomes tested at once.
const BATCH: usize = 8;

/// The most nodes one test may take; an outcome whose test needs more
/// keeps its bound and is not tested again (the same on every machine).
const TEST_NODES: u64 = 2_000_000;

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
}

/// One first-step outcome: its removed set, the energies it leaves, its
/// stage payoff, and the interval known around r(R) + V'.
struct Outcome<B: Bits> {
    removed: B,
    energies: (Energy, Energy),
    payoff: f64,
    lo: f64,
    hi: f64,
    /// A test of it ran out of [`TEST_NODES`].
    hard: bool,
}

impl<B: Bits> Outcome<B> {
    /// Whether the interval is closed, up to rounding.
    fn settled(&self) -> bool {
        self.hard || self.hi - self.lo <= room(self.hi)
    }
}

/// The deep upper bound on the value of the game of `model` at `root`
/// (see the module's documentation), lowered until it reaches `goal`,
/// within `options.max_nodes` and `options.deadline`; `None` when the game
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
    goal: f64,
    options: SolveOptions<'_>,
) -> Result<Option<Deep>, SolveError> {
    if model.horizon < 2 || !model.is_zero_sum() || model.a < 0.0 || model.b < 0.0 {
        return Ok(None);
    }
    with_width!(model.m(), B => deep_as::<B>(model, root, goal, options))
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
    let removed_sets: Vec<B> =
        sizes.iter().flat_map(|&r| Subsets::new(all, u32::try_from(r).unwrap_or(u32::MAX))).collect();
    let negative_c = model.shared_negative_index_table();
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
                    Outcome { removed, energies, payoff, lo: f64::NEG_INFINITY, hi, hard: false }
                })
                .collect::<Vec<_>>()
        })
        .collect();
    (!late.load(Ordering::Relaxed)).then_some(all)
}

/// The level outcome `o` is tested at, given the goal and the largest hi
/// of the outcomes not in its batch.
fn level<B: Bits>(o: &Outcome<B>, goal: f64, next_hi: f64) -> f64 {
    let floor = if o.lo.is_finite() { o.lo.max(goal) } else { goal };
    let target = goal.max(next_hi);
    if target > floor && target < o.hi - room(o.hi) { target } else { f64::midpoint(floor.min(o.hi), o.hi) }
}

fn deep_as<B: Bits>(
    model: &Model,
    root: &State,
    goal: f64,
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
    if work > if options.anytime.is_on() { MAX_WORK } else { QUICK_WORK } {
        return Ok(None);
    }
    let rest = Model { horizon: model.horizon - 1, ..model.clone() };
    let Some(mut all) = outcomes::<B>(model, &rest, root, &kept, &sizes, options.deadline) else {
        return Ok(None);
    };
    let mut nodes = 0u64;
    let mut stalled = 0;
    loop {
        // The outcomes by hi, largest first (ties in enumeration order).
        let mut order: Vec<usize> = (0..all.len()).collect();
        order.sort_by(|&p, &q| all[q].hi.total_cmp(&all[p].hi).then(p.cmp(&q)));
        let upper = all[order[0]].hi;
        if upper <= goal || all[order[0]].settled() {
            break;
        }
        // As many tests as what is left of the budget pays in full (one at
        // least, with what is left): the largest tops first.
        let left = options.max_nodes.saturating_sub(nodes);
        let affordable = usize::try_from(left / TEST_NODES).unwrap_or(BATCH).clamp(1, BATCH);
        let batch: Vec<usize> = order.iter().copied().take(affordable).take_while(|&i| !all[i].settled()).collect();
        let next_hi = order.get(batch.len()).map_or(f64::NEG_INFINITY, |&i| all[i].hi);
        let budget = left.clamp(1, TEST_NODES);
        let test_options = SolveOptions { max_nodes: budget, ..options };
        let tests: Vec<(usize, f64)> = batch.iter().map(|&i| (i, level(&all[i], goal, next_hi))).collect();
        let searched: Vec<Result<(f64, u64), SolveError>> = tests
            .par_iter()
            .map(|&(i, t)| {
                let o = &all[i];
                let mut x = vec![0.0; root.x.len()];
                model.removal_payoff(&root.x, o.removed, &mut x);
                let state = State { x, e_a: o.energies.0, e_d: o.energies.1 };
                let alpha = t - o.payoff;
                let beta = alpha + 1e-12 * alpha.abs().max(1.0);
                Exact::window(&rest, &state, alpha, beta, test_options)
            })
            .collect();
        let mut stopped = false;
        let mut progress = false;
        for (&(i, t), result) in tests.iter().zip(searched) {
            match result {
                Ok((value, used)) => {
                    nodes = nodes.saturating_add(used);
                    let o = &mut all[i];
                    let sum = o.payoff + value;
                    if value <= t - o.payoff {
                        let high = sum + room(sum);
                        progress |= high < o.hi;
                        o.hi = o.hi.min(high);
                    } else {
                        let low = sum - room(sum);
                        progress |= low > o.lo;
                        o.lo = o.lo.max(low);
                    }
                }
                Err(error) => match Stop::of(&error, &test_options) {
                    Some(Stop::Nodes) if budget == TEST_NODES && left > TEST_NODES => {
                        nodes = nodes.saturating_add(budget);
                        all[i].hard = true;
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
        if let Some(monitor) = options.monitor {
            monitor.report_upper(all.iter().map(|o| o.hi).fold(f64::NEG_INFINITY, f64::max));
        }
        stalled = if progress { 0 } else { stalled + 1 };
        if stopped || nodes >= options.max_nodes || stalled >= STALLED_ROUNDS {
            break;
        }
    }
    let upper = all.iter().map(|o| o.hi).fold(f64::NEG_INFINITY, f64::max);
    Ok(Some(Deep { upper, nodes }))
}
