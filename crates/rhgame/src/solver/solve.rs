//! What a solver is and what it answers (paper Sec. 4): the [`Solver`]
//! and [`Session`] traits, the [`Solution`] of one game with the bounded
//! solver's [`Bracket`], the [`SolveOptions`] of a solve, and the reading of
//! a tie-broken equilibrium path off a session ([`solve_path`]) or off a
//! backward-induction value function ([`Values`]), which every search
//! shares so that all of them add the same floats in the same order.

use crate::bits::Bits;
use crate::game::{Model, State, StepActions};
use crate::graph::EdgeSet;
use crate::solver::budget::{BASELINE_BYTES, DEFAULT_MAX_MEMORY, Monitor, SolveError, bytes_text, count_text};
use crate::solver::estimate;

/// The default size of the attacker's candidate set (`game.candidates`).
pub const DEFAULT_CANDIDATES: usize = 16;

/// Both players' utilities over the rest of a game.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Pair {
    /// The attacker's U^A.
    pub attacker: f64,
    /// The defender's U^D.
    pub defender: f64,
}

impl Pair {
    pub(crate) fn plus(self, stage: (f64, f64)) -> Pair {
        Pair { attacker: stage.0 + self.attacker, defender: stage.1 + self.defender }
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
            candidates: DEFAULT_CANDIDATES,
        }
    }
}

/// An equilibrium solver for one rolling-horizon game.
///
/// Implementations must agree with [`Brute`](crate::solver::brute::Brute) action for action: the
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
