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

use crate::game::{Model, State, StepActions};

mod bounds;
pub mod brute;
pub mod estimate;
pub mod exact;

/// Which solver a scenario asks for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SolverKind {
    /// Exhaustive enumeration, the reference.
    Brute,
    /// The fast exact search (same equilibrium as brute force).
    #[default]
    Exact,
}

impl SolverKind {
    /// The name used in scenario files and on the command line.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            SolverKind::Brute => "brute",
            SolverKind::Exact => "exact",
        }
    }

    /// A solver of this kind.
    #[must_use]
    pub fn build(self) -> Box<dyn Solver> {
        match self {
            SolverKind::Brute => Box::new(brute::Brute),
            SolverKind::Exact => Box::new(exact::Exact),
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
            other => Err(format!("unknown solver \"{other}\"; expected \"exact\" or \"brute\"")),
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
    /// Game-tree nodes visited (one node = one step evaluated: a pair of
    /// moves applied to a state).
    pub nodes: u64,
}

/// Why a game could not be solved.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SolveError {
    /// The search would need more nodes than the budget allows.
    #[error(
        "the {solver} search of this game would visit about {estimate:.3e} nodes, more than the budget game.max_nodes = {max_nodes:.3e}; \
         use solver = \"exact\", a shorter game.horizon or fewer edges, or raise game.max_nodes if you can wait"
    )]
    BudgetExceeded {
        /// The solver's name.
        solver: &'static str,
        /// Estimated (or, when the search ran out, at least this many) nodes.
        estimate: f64,
        /// The budget.
        max_nodes: u64,
    },
}

/// What a caller asks of a solve.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SolveOptions {
    /// Search budget in nodes; the solve fails rather than exceed it.
    pub max_nodes: u64,
    /// How many steps of the equilibrium path to return (1..=h): the
    /// rolling simulation plays only T of them.
    pub path_steps: usize,
}

impl SolveError {
    /// The search of `solver` has visited `nodes` nodes, more than `max_nodes`.
    pub(crate) fn ran_out(solver: &'static str, nodes: u64, max_nodes: u64) -> Self {
        #[expect(clippy::cast_precision_loss, reason = "reporting only")]
        SolveError::BudgetExceeded { solver, estimate: nodes as f64, max_nodes }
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
    /// [`SolveError::BudgetExceeded`] when the search would visit more than
    /// `options.max_nodes` nodes.
    fn solve(&self, model: &Model, root: &State, options: SolveOptions) -> Result<Solution, SolveError>;
}

/// A backward-induction value function: what a brute-force-shaped search
/// provides so that [`equilibrium_path`] can read off the tie-broken path.
pub(crate) trait Values {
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
pub(crate) fn step_value<V: Values>(
    values: &mut V,
    model: &Model,
    state: &State,
    actions: StepActions,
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
pub(crate) fn equilibrium_path<V: Values>(
    values: &mut V,
    model: &Model,
    root: &State,
    path_steps: usize,
) -> Result<(Vec<StepActions>, f64), SolveError> {
    use crate::game::{choose_max, choose_min};
    let h = model.horizon;
    let mut state = root.clone();
    let mut next = root.clone();
    let mut path = Vec::with_capacity(h);
    let mut root_value = None;
    for played in 0..path_steps.clamp(1, h) {
        let steps_left = h - played;
        let rich_a = model.attacker_rich(state.e_a, steps_left);
        let attacks = model.attacks(state.e_a);
        let mut scored = Vec::with_capacity(attacks.len());
        for &attack in &attacks {
            let v = defender_value(values, model, &state, attack, steps_left, &mut next)?;
            scored.push((model.attack_key(attack, rich_a), v));
        }
        let (ia, value) = choose_max(&scored).expect("the empty attack is always affordable");
        root_value.get_or_insert(value);
        let attack = attacks[ia];
        let rich_d = model.defender_rich(state.e_d, steps_left);
        let defenses: Vec<_> = model.defenses(attack.normal, state.e_d).collect();
        let mut scored = Vec::with_capacity(defenses.len());
        for &recovered in &defenses {
            let actions = StepActions { strong: attack.strong, normal: attack.normal, recovered };
            let v = step_value(values, model, &state, actions, steps_left, &mut next)?;
            scored.push((Model::defense_key(recovered, rich_d), v));
        }
        let (id, _) = choose_min(&scored).expect("the empty recovery is always affordable");
        let actions = StepActions { strong: attack.strong, normal: attack.normal, recovered: defenses[id] };
        path.push(actions);
        model.apply(&state, actions, &mut next);
        std::mem::swap(&mut state, &mut next);
    }
    Ok((path, root_value.unwrap_or(0.0)))
}

/// The defender's equilibrium value (the attacker's utility it concedes)
/// after the attacker played `attack`.
pub(crate) fn defender_value<V: Values>(
    values: &mut V,
    model: &Model,
    state: &State,
    attack: crate::game::Attack,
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
