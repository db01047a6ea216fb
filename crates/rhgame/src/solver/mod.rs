//! Equilibrium solvers for one game (paper Sec. 4): the subgame-perfect
//! equilibrium by backward induction, with MODEL.md's tie-break.
//!
//! One trait, [`Solver`], several strategies. [`brute::Brute`] is the
//! executable specification: it enumerates every move of both players at
//! every step, as the paper does. [`exact::Exact`] must return the same
//! equilibrium path, action for action; the test suite checks this on
//! thousands of seeded random games.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};
use thiserror::Error;

pub(crate) use budget::Meter;
pub use budget::{Monitor, bytes_text, count_text, nodes_text};
pub use general::Pair;

use crate::bits::Bits;
use crate::game::{Model, State, StepActions};
use crate::graph::EdgeSet;

pub mod bounded;
pub mod brute;
mod budget;
pub mod estimate;
pub mod exact;
mod general;
mod table;

/// Which solver a scenario asks for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SolverKind {
    /// Exhaustive enumeration, the reference.
    Brute,
    /// The fast exact search (same equilibrium as brute force).
    #[default]
    Exact,
    /// Restricted play with a certified bracket on each game's value, for
    /// networks the exact search cannot finish.
    Bounded,
}

impl SolverKind {
    /// The name used in scenario files and on the command line.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            SolverKind::Brute => "brute",
            SolverKind::Exact => "exact",
            SolverKind::Bounded => "bounded",
        }
    }

    /// A solver of this kind.
    #[must_use]
    pub fn build(self) -> Box<dyn Solver> {
        match self {
            SolverKind::Brute => Box::new(brute::Brute),
            SolverKind::Exact => Box::new(exact::Exact),
            SolverKind::Bounded => Box::new(bounded::Bounded),
        }
    }
}

impl fmt::Display for SolverKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for SolverKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "brute" => Ok(SolverKind::Brute),
            "exact" => Ok(SolverKind::Exact),
            "bounded" => Ok(SolverKind::Bounded),
            other => Err(format!("unknown solver \"{other}\"; expected \"exact\", \"brute\" or \"bounded\"")),
        }
    }
}

/// The equilibrium of one game, as the rolling simulation needs it.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    /// The equilibrium path: the actions played at steps 1, 2, ... of the
    /// game (as many as asked for).
    pub path: Vec<StepActions>,
    /// The attacker's equilibrium utility U^A of the game.
    pub value: f64,
    /// The defender's equilibrium utility U^D of the game (-U^A when the
    /// game is zero-sum).
    pub defender_value: f64,
    /// Game-tree nodes visited (one node = one step evaluated: a pair of
    /// moves applied to a state).
    pub nodes: u64,
    /// The bounded solver's bracket on the value of the whole game
    /// (`None`: `value` is the equilibrium value itself).
    pub bracket: Option<Bracket>,
}

/// Bounds on the attacker's equilibrium value V of a game:
/// `lower <= V <= upper`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bracket {
    /// A lower bound: the value of the game with the attacker restricted.
    pub lower: f64,
    /// An upper bound, from a relaxation of the game.
    pub upper: f64,
}

impl Bracket {
    /// The relative gap (upper - lower) / max(1, |upper|).
    #[must_use]
    pub fn gap(&self) -> f64 {
        (self.upper - self.lower) / self.upper.abs().max(1.0)
    }
}

/// Why a game could not be solved.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SolveError {
    /// Refused before searching: the search would need more nodes than the
    /// budget allows.
    #[error(
        "the {solver} search would visit about {} nodes ({basis}), more than game.max_nodes = {}; {advice}",
        count_text(*estimate),
        nodes_text(*max_nodes)
    )]
    TooManyNodes {
        /// The solver's name.
        solver: &'static str,
        /// Estimated nodes.
        estimate: f64,
        /// The budget.
        max_nodes: u64,
        /// How the estimate was made.
        basis: String,
        /// What to change.
        advice: String,
    },
    /// The search used up its node budget without finishing.
    #[error(
        "the {solver} search visited game.max_nodes = {} nodes without finishing; {}",
        nodes_text(*max_nodes),
        node_advice(solver)
    )]
    NodeBudget {
        /// The solver's name.
        solver: &'static str,
        /// The budget.
        max_nodes: u64,
    },
    /// Something the search needs does not fit in the memory budget.
    #[error(
        "the {solver} search needs about {} for {what}, more than game.max_memory = {}; {advice}",
        bytes_text(*needed),
        bytes_text(u64_f64(*max_memory))
    )]
    MemoryBudget {
        /// The solver's name.
        solver: &'static str,
        /// What needs the memory.
        what: String,
        /// Bytes needed.
        needed: f64,
        /// The budget in bytes.
        max_memory: u64,
        /// What to change.
        advice: String,
    },
    /// The caller stopped the search through its [`Monitor`].
    #[error("the search was interrupted")]
    Interrupted,
    /// The solver does not handle this kind of game.
    #[error("the {solver} solver does not handle {what}; use solver = \"exact\"")]
    Unsupported {
        /// The solver's name.
        solver: &'static str,
        /// What it does not handle.
        what: &'static str,
    },
}

#[expect(clippy::cast_precision_loss, reason = "a size to read")]
fn u64_f64(v: u64) -> f64 {
    v as f64
}

fn node_advice(solver: &str) -> &'static str {
    if solver == "brute" {
        "use solver = \"exact\" (the same equilibrium, far fewer nodes), a shorter game.horizon or fewer edges, \
         or raise game.max_nodes if you can wait"
    } else {
        "lower game.horizon or the players' energies, or raise game.max_nodes if you can wait"
    }
}

/// Default `game.max_memory`: 4 GiB per run.
pub const DEFAULT_MAX_MEMORY: u64 = 4 * 1024 * 1024 * 1024;

/// What a caller asks of a solve.
#[derive(Clone, Copy, Debug)]
pub struct SolveOptions<'m> {
    /// Search budget in nodes; the solve fails rather than exceed it.
    pub max_nodes: u64,
    /// Memory budget in bytes for the search's tables and move lists;
    /// tables stay within it (results do not depend on it, only speed).
    pub max_memory: u64,
    /// How many steps of the equilibrium path to return (1..=h): the
    /// rolling simulation plays only T of them.
    pub path_steps: usize,
    /// Watches the search and can interrupt it.
    pub monitor: Option<&'m Monitor>,
    /// How many edges the bounded solver lets the attacker jam
    /// (`game.candidates`); the other solvers ignore it.
    pub candidates: usize,
}

impl SolveOptions<'_> {
    /// Unlimited nodes, the default memory budget, no monitor.
    #[must_use]
    pub fn new(path_steps: usize) -> Self {
        SolveOptions {
            max_nodes: u64::MAX,
            max_memory: DEFAULT_MAX_MEMORY,
            path_steps,
            monitor: None,
            candidates: bounded::DEFAULT_CANDIDATES,
        }
    }
}

/// An equilibrium solver for one rolling-horizon game.
///
/// Implementations must agree with [`brute::Brute`] action for action: the
/// same equilibrium path under MODEL.md's tie-break.
pub trait Solver: Send + Sync {
    /// Short name (`"brute"`, `"exact"`).
    fn name(&self) -> &'static str;

    /// Solves the game of `model.horizon` steps that starts at `root` and
    /// returns the first `options.path_steps` steps of its equilibrium path.
    ///
    /// # Errors
    /// A [`SolveError`] when the search would exceed, or has used up, the
    /// node or memory budget of `options`, or was interrupted.
    fn solve(&self, model: &Model, root: &State, options: SolveOptions<'_>) -> Result<Solution, SolveError>;

    /// A [`Session`] for games of up to `model.horizon` steps under
    /// `options` (its node budget applies to each question).
    ///
    /// # Errors
    /// As [`Solver::preflight`] for the game at `root`.
    fn session<'a>(
        &self,
        model: &'a Model,
        root: &State,
        options: SolveOptions<'a>,
    ) -> Result<Box<dyn Session + 'a>, SolveError>;

    /// Checks, before any game of a run is solved, that the search of the
    /// game at `root` can fit the budgets of `options`: a run that cannot
    /// is refused at once rather than after its budget is spent. The
    /// default accepts everything.
    ///
    /// # Errors
    /// [`SolveError::TooManyNodes`] or [`SolveError::MemoryBudget`] with
    /// the estimate and what to change.
    fn preflight(&self, _model: &Model, _root: &State, _options: SolveOptions<'_>) -> Result<(), SolveError> {
        Ok(())
    }
}

/// A search that answers the two questions of a step, the attacker's move
/// and the defender's reply, in the uniform game of any number of steps
/// from any state (docs/MODEL.md, "Game forms"), and keeps what it learns
/// between questions. Every answer is the tie-broken subgame-perfect
/// choice that [`Solver::solve`]'s path would make there.
pub trait Session {
    /// The attacker's equilibrium move at `state` in the uniform game of
    /// `steps` steps, and both players' values of that game.
    ///
    /// # Errors
    /// As [`Solver::solve`]; the node budget applies to each question.
    fn attack(&mut self, state: &State, steps: usize) -> Result<(crate::game::Attack, Pair), SolveError>;

    /// The defender's equilibrium reply to `attack` at `state` in the
    /// uniform game of `steps` steps.
    ///
    /// # Errors
    /// As [`Session::attack`].
    fn reply(&mut self, state: &State, attack: crate::game::Attack, steps: usize) -> Result<EdgeSet, SolveError>;

    /// Nodes visited so far, over every question.
    fn nodes(&self) -> u64;
}

/// The equilibrium path of the uniform game of `model.horizon` steps from
/// `root` (its first `path_steps` steps), asked of `session`.
///
/// # Errors
/// As [`Session::attack`].
pub fn solve_path<S: Session + ?Sized>(
    session: &mut S,
    model: &Model,
    root: &State,
    path_steps: usize,
) -> Result<Solution, SolveError> {
    let h = model.horizon;
    let mut state = root.clone();
    let mut next = root.clone();
    let mut path = Vec::with_capacity(h);
    let mut root_value = Pair::default();
    for played in 0..path_steps.clamp(1, h) {
        let (attack, value) = session.attack(&state, h - played)?;
        if played == 0 {
            root_value = value;
        }
        let recovered = session.reply(&state, attack, h - played)?;
        let actions = StepActions { strong: attack.strong, normal: attack.normal, recovered };
        model.apply(&state, actions, &mut next);
        std::mem::swap(&mut state, &mut next);
        path.push(actions);
    }
    Ok(Solution {
        path,
        value: root_value.attacker,
        defender_value: root_value.defender,
        nodes: session.nodes(),
        bracket: None,
    })
}

/// Memory a run needs besides its search: the program, the run's records,
/// allocator slack.
pub(crate) const BASELINE_BYTES: u64 = 8 << 20;

/// Refuses a game whose attacker move lists cannot fit the memory budget;
/// returns their size. `bytes_at(depth)` is what one listed move costs at
/// that depth of the game (all lists a search holds there at once).
pub(crate) fn check_move_lists(
    solver: &'static str,
    model: &Model,
    root: &State,
    options: SolveOptions<'_>,
    bytes_at: impl Fn(usize) -> usize,
) -> Result<u64, SolveError> {
    let counts = estimate::attack_counts_by_depth(model, root);
    #[expect(clippy::cast_precision_loss, reason = "an estimate")]
    let bytes: f64 = counts.iter().enumerate().map(|(depth, &count)| count * bytes_at(depth) as f64).sum();
    #[expect(clippy::cast_precision_loss, reason = "a budget comparison")]
    let (allowed, baseline) = (options.max_memory.saturating_sub(BASELINE_BYTES) as f64, BASELINE_BYTES as f64);
    if bytes > allowed {
        let most = counts.iter().copied().fold(0.0, f64::max);
        let needed = bytes + baseline;
        return Err(SolveError::MemoryBudget {
            solver,
            what: format!(
                "the attacker's move lists (up to {} affordable moves at a position) and the program itself ({})",
                count_text(most),
                bytes_text(baseline)
            ),
            needed,
            max_memory: options.max_memory,
            advice: "lower the attacker's energy (attacker.kappa, attacker.rho), game.horizon or the number of \
                     edges, or raise game.max_memory"
                .to_string(),
        });
    }
    #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "0 <= bytes <= max_memory")]
    Ok(bytes as u64)
}

/// A backward-induction value function: what a brute-force-shaped search
/// provides so that [`equilibrium_path`] can read off the tie-broken path.
pub(crate) trait Values<B: Bits> {
    /// The attacker's utility over the rest of the game from `state`, with
    /// `steps_left >= 1` steps to go, both players playing the equilibrium.
    fn attacker_value(&mut self, model: &Model, state: &State, steps_left: usize) -> Result<f64, SolveError>;

    /// Nodes visited so far.
    fn nodes(&self) -> u64;

    /// Counts one node, failing past the budget.
    fn count_node(&mut self) -> Result<(), SolveError>;
}

/// The value of playing `actions` at `state`: its stage payoff plus the
/// equilibrium value of the rest of the game. Shared by every search so
/// that all of them add the same floats in the same order.
pub(crate) fn step_value<B: Bits, V: Values<B>>(
    values: &mut V,
    model: &Model,
    state: &State,
    actions: StepActions<B>,
    steps_left: usize,
    next: &mut State,
) -> Result<f64, SolveError> {
    values.count_node()?;
    let outcome = model.apply(state, actions, next);
    if steps_left > 1 {
        let rest = values.attacker_value(model, next, steps_left - 1)?;
        Ok(outcome.payoff + rest)
    } else {
        Ok(outcome.payoff)
    }
}

/// Reads the equilibrium path off a value function: at every step the
/// attacker's tie-broken best move, then the defender's tie-broken reply.
pub(crate) fn equilibrium_path<B: Bits, V: Values<B>>(
    values: &mut V,
    model: &Model,
    root: &State,
    path_steps: usize,
) -> Result<(Vec<StepActions<B>>, f64), SolveError> {
    let h = model.horizon;
    let mut state = root.clone();
    let mut next = root.clone();
    let mut path = Vec::with_capacity(h);
    let mut root_value = None;
    for played in 0..path_steps.clamp(1, h) {
        let steps_left = h - played;
        let (attack, value) = attacker_choice(values, model, &state, steps_left, &mut next)?;
        root_value.get_or_insert(value);
        let recovered = defender_choice(values, model, &state, attack, steps_left, &mut next)?;
        let actions = StepActions { strong: attack.strong, normal: attack.normal, recovered };
        path.push(actions);
        model.apply(&state, actions, &mut next);
        std::mem::swap(&mut state, &mut next);
    }
    Ok((path, root_value.unwrap_or(0.0)))
}

/// The attacker's tie-broken best move at `state` with `steps_left` steps
/// to go, and its value.
pub(crate) fn attacker_choice<B: Bits, V: Values<B>>(
    values: &mut V,
    model: &Model,
    state: &State,
    steps_left: usize,
    next: &mut State,
) -> Result<(crate::game::Attack<B>, f64), SolveError> {
    let rich_a = model.attacker_rich(state.e_a, steps_left);
    let attacks: Vec<crate::game::Attack<B>> = model.attacks(state.e_a);
    let mut scored = Vec::with_capacity(attacks.len());
    for &attack in &attacks {
        let v = defender_value(values, model, state, attack, steps_left, next)?;
        scored.push((model.attack_key(attack, rich_a), v));
    }
    let (ia, value) = model.choose_max(&scored).expect("the empty attack is always affordable");
    Ok((attacks[ia], value))
}

/// The defender's tie-broken best reply to `attack` at `state`.
pub(crate) fn defender_choice<B: Bits, V: Values<B>>(
    values: &mut V,
    model: &Model,
    state: &State,
    attack: crate::game::Attack<B>,
    steps_left: usize,
    next: &mut State,
) -> Result<B, SolveError> {
    let rich_d = model.defender_rich(state.e_d, steps_left);
    let defenses: Vec<_> = model.defenses(attack.normal, state.e_d).collect();
    let mut scored = Vec::with_capacity(defenses.len());
    for &recovered in &defenses {
        let actions = StepActions { strong: attack.strong, normal: attack.normal, recovered };
        let v = step_value(values, model, state, actions, steps_left, next)?;
        scored.push((Model::defense_key(recovered, rich_d), v));
    }
    let (id, _) = model.choose_min(&scored).expect("the empty recovery is always affordable");
    Ok(defenses[id])
}

/// The defender's equilibrium value (the attacker's utility it concedes)
/// after the attacker played `attack`.
pub(crate) fn defender_value<B: Bits, V: Values<B>>(
    values: &mut V,
    model: &Model,
    state: &State,
    attack: crate::game::Attack<B>,
    steps_left: usize,
    next: &mut State,
) -> Result<f64, SolveError> {
    let mut best = f64::INFINITY;
    for recovered in model.defenses(attack.normal, state.e_d) {
        let actions = StepActions { strong: attack.strong, normal: attack.normal, recovered };
        best = best.min(step_value(values, model, state, actions, steps_left, next)?);
    }
    Ok(best)
}
