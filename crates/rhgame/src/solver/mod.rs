//! Equilibrium solvers for one game (paper Sec. 4): the subgame-perfect
//! equilibrium by backward induction, with MODEL.md's tie-break.
//!
//! One trait, [`Solver`], several strategies. [`brute::Brute`] is the
//! executable specification: it enumerates every move of both players at
//! every step, as the paper does. [`exact::Exact`] must return the same
//! equilibrium path, action for action; the test suite checks this on
//! thousands of seeded random games.
//!
//! The solvers a scenario can name are declared in one table, [`SOLVERS`]
//! (each solver's file holds its [`SolverInfo`]), from which [`SolverKind`],
//! name parsing and the scenario check of what a solver handles come. The
//! driver of a run, not the solver, runs the preflight ([`check_game`]).

use thiserror::Error;

pub(crate) use budget::Meter;
pub use budget::{Monitor, bytes_text, count_text, nodes_text};
pub use general::Pair;
pub use registry::{Feature, GameForm, Limits, NAMES, Preflight, SOLVERS, Setting, SolverInfo, SolverKind, find};
pub(crate) use registry::{KEY_TEXT, choices};

use crate::game::{Model, State, StepActions};
use crate::graph::EdgeSet;

pub mod bounded;
pub mod brute;
mod budget;
pub mod estimate;
pub mod exact;
mod general;
mod registry;
mod table;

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

/// What to change once `solver` used up its node budget, as it declares.
fn node_advice(solver: &str) -> &'static str {
    find(solver).map_or(DEFAULT_NODE_ADVICE, |info| info.node_advice)
}

/// What to change once a search used up its node budget, unless its
/// solver declares otherwise.
pub const DEFAULT_NODE_ADVICE: &str =
    "lower game.horizon or the players' energies, or raise game.max_nodes if you can wait";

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
    /// What the solver declares about itself (one of [`SOLVERS`] for the
    /// solvers a scenario can name).
    fn info(&self) -> &'static SolverInfo;

    /// Short name (`"brute"`, `"exact"`), its declaration's.
    fn name(&self) -> &'static str {
        self.info().name
    }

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
    /// A [`SolveError`] when the search's move lists cannot fit the memory
    /// budget, or the solver has no sessions.
    fn session<'a>(
        &self,
        model: &'a Model,
        root: &State,
        options: SolveOptions<'a>,
    ) -> Result<Box<dyn Session + 'a>, SolveError>;

    /// Checks, before any game of a run is solved, that the search of the
    /// game at `root` can fit the budgets of `options`: a run that cannot
    /// is refused at once rather than after its budget is spent. The driver
    /// of a run calls it ([`check_game`]), when the declaration's
    /// [`Preflight`] says; [`Solver::solve`] and [`Solver::session`] do
    /// not. The default accepts everything.
    ///
    /// # Errors
    /// [`SolveError::TooManyNodes`] or [`SolveError::MemoryBudget`] with
    /// the estimate and what to change.
    fn preflight(&self, _model: &Model, _root: &State, _options: SolveOptions<'_>) -> Result<(), SolveError> {
        Ok(())
    }
}

/// What the driver of a run does before it solves a game or opens a
/// session: refuses a game whose `form` the solver's declaration does not
/// handle ([`SolveError::Unsupported`]), then runs [`Solver::preflight`]
/// before the run's first game (`first`) and, for a solver whose
/// [`Preflight`] is [`Preflight::EachGame`], before every game.
///
/// # Errors
/// As [`Solver::preflight`], or [`SolveError::Unsupported`].
pub fn check_game(
    solver: &dyn Solver,
    form: GameForm,
    first: bool,
    model: &Model,
    root: &State,
    options: SolveOptions<'_>,
) -> Result<(), SolveError> {
    let info = solver.info();
    if let Some(feature) = info.refused(form) {
        return Err(info.unsupported(feature));
    }
    if first || info.preflight == Preflight::EachGame {
        solver.preflight(model, root, options)?;
    }
    Ok(())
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
