//! What a solver is and what it answers (paper Sec. 4): the [`Solver`]
//! and [`Session`] traits, what a solver declares about itself
//! ([`SolverInfo`]: the game forms it handles, the settings it reads, when
//! its preflight runs), the [`Solution`] of one game with the bounded
//! solver's [`Bracket`], the [`SolveOptions`] of a solve, what the driver
//! of a run checks before a game ([`check_game`]), and the reading of a
//! tie-broken equilibrium path off a session ([`solve_path`]).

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
    /// How the anytime search of the game ended (`None`: no anytime
    /// search, one candidate level).
    pub stopped_by: Option<Stop>,
    /// The candidate levels the anytime search completed (0 without one).
    pub levels: usize,
    /// True when the anytime search reached its node or time limit before
    /// its first candidate level finished: the lower bound is that of the
    /// attacker jamming nothing (`levels` is 0).
    pub first_over: bool,
}

/// What ended the anytime search of a game (docs/MODEL.md, "The bounded
/// solver").
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Stop {
    /// The relative gap met `game.gap`.
    Gap,
    /// `game.time_limit` was reached.
    Time,
    /// `game.node_limit` (or the game's node or memory budget) was reached.
    Nodes,
    /// Every edge became a candidate: the game was solved exactly.
    Exact,
}

impl Stop {
    /// The limit a search run with `options` stopped at when it failed
    /// with `error`: its node or memory budget, or its deadline (and not
    /// the monitor's cancellation); `None` for any other failure.
    #[must_use]
    pub(crate) fn of(error: &SolveError, options: &SolveOptions<'_>) -> Option<Stop> {
        match error {
            SolveError::NodeBudget { .. } | SolveError::TooManyNodes { .. } | SolveError::MemoryBudget { .. } => {
                Some(Stop::Nodes)
            }
            SolveError::Interrupted
                if options.deadline.is_some_and(|d| std::time::Instant::now() >= d)
                    && options.monitor.is_none_or(|m| !m.is_cancelled()) =>
            {
                Some(Stop::Time)
            }
            _ => None,
        }
    }

    /// Its name in summary.json and the text summary.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Stop::Gap => "gap",
            Stop::Time => "time",
            Stop::Nodes => "nodes",
            Stop::Exact => "exact",
        }
    }
}

/// The bounded solver's anytime search (`game.gap`, `game.time_limit`,
/// `game.node_limit`): absent settings are `None`, and with all three
/// absent a game is solved at one candidate level.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Anytime {
    /// Stop a game once its relative gap is at most this (0 <= gap < 1).
    pub gap: Option<f64>,
    /// Seconds per game (> 0).
    pub time_limit: Option<f64>,
    /// Nodes per game (>= 1).
    pub node_limit: Option<u64>,
}

impl Anytime {
    /// True when any of the three settings is given.
    #[must_use]
    pub fn is_on(&self) -> bool {
        self.gap.is_some() || self.time_limit.is_some() || self.node_limit.is_some()
    }
}

impl Bracket {
    /// The relative gap (upper - lower) / max(1, |upper|).
    #[must_use]
    pub fn gap(&self) -> f64 {
        relative_gap(self.lower, self.upper)
    }
}

/// The relative gap (upper - lower) / max(1, |upper|) of a bracket
/// [lower, upper]: what `game.gap` bounds.
#[must_use]
pub fn relative_gap(lower: f64, upper: f64) -> f64 {
    (upper - lower) / upper.abs().max(1.0)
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
    /// The bounded solver's anytime search; the other solvers ignore it.
    pub anytime: Anytime,
    /// The exact search stops with [`SolveError::Interrupted`] once this
    /// instant has passed (the anytime search's `game.time_limit`, for
    /// each of its levels; `None`: no deadline).
    pub deadline: Option<std::time::Instant>,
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
            anytime: Anytime::default(),
            deadline: None,
        }
    }
}

/// A feature of a game that a solver may not handle (docs/MODEL.md,
/// "Game forms" and "General-sum utilities").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Feature {
    /// Per-player horizons or periods: the non-uniform game form.
    NonUniform,
    /// Per-player utilities: a general-sum game.
    GeneralSum,
}

impl Feature {
    /// Every feature, in the order a refusal looks for them.
    pub const ALL: [Feature; 2] = [Feature::NonUniform, Feature::GeneralSum];

    /// What a [`SolveError::Unsupported`] calls it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Feature::NonUniform => "non-uniform horizons or periods",
            Feature::GeneralSum => "general-sum games",
        }
    }

    /// What the scenario check calls it: the feature and the keys that give
    /// it.
    #[must_use]
    pub fn keys(self) -> &'static str {
        match self {
            Feature::NonUniform => "non-uniform horizons or periods (the per-player `horizon` and `period` keys)",
            Feature::GeneralSum => "general-sum utilities (the per-player `a`, `b` and `cost_weight` keys)",
        }
    }
}

/// The form of a game to solve: which [`Feature`]s it has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GameForm {
    /// Both players on one clock (docs/MODEL.md, "Game forms").
    pub uniform: bool,
    /// The defender's utility is minus the attacker's.
    pub zero_sum: bool,
}

impl GameForm {
    /// The form of `model`'s games, played on one clock (`uniform`) or not.
    #[must_use]
    pub fn of(model: &Model, uniform: bool) -> Self {
        GameForm { uniform, zero_sum: model.is_zero_sum() }
    }

    /// True when games of this form have `feature`.
    #[must_use]
    pub fn has(self, feature: Feature) -> bool {
        match feature {
            Feature::NonUniform => !self.uniform,
            Feature::GeneralSum => !self.zero_sum,
        }
    }
}

/// What a solver does not handle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// The game features it refuses.
    pub refuses: &'static [Feature],
    /// What it handles, as the scenario check's refusal words it after
    /// `` `game.solver` = "NAME" `` (empty when it refuses nothing).
    pub scope: &'static str,
}

impl Limits {
    /// A solver that handles every game.
    pub const NONE: Limits = Limits { refuses: &[], scope: "" };
}

/// A scenario setting that only some solvers read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Setting {
    /// `game.candidates`: how many edges the attacker may jam.
    Candidates,
    /// `game.gap`: the anytime search's gap target.
    Gap,
    /// `game.time_limit`: the anytime search's seconds per game.
    TimeLimit,
    /// `game.node_limit`: the anytime search's nodes per game.
    NodeLimit,
}

impl Setting {
    /// The settings of the anytime search.
    pub const ANYTIME: [Setting; 3] = [Setting::Gap, Setting::TimeLimit, Setting::NodeLimit];

    /// Its key in a scenario file.
    #[must_use]
    pub fn key(self) -> &'static str {
        match self {
            Setting::Candidates => "game.candidates",
            Setting::Gap => "game.gap",
            Setting::TimeLimit => "game.time_limit",
            Setting::NodeLimit => "game.node_limit",
        }
    }
}

/// When the driver of a run checks a game's budgets before solving it
/// ([`Solver::preflight`], called by [`check_game`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preflight {
    /// Before the run's first game only (an estimate that costs searches).
    FirstGame,
    /// Before every game (an estimate cheap enough to repeat).
    EachGame,
}

/// What a solver declares about itself.
#[derive(Clone, Copy, Debug)]
pub struct SolverInfo {
    /// Its name in scenario files and on the command line.
    pub name: &'static str,
    /// What it is, in one line.
    pub description: &'static str,
    /// What the `game.solver` key's description says of it, in
    /// parentheses after its name (empty: nothing).
    pub note: &'static str,
    /// The game forms it does not handle.
    pub limits: Limits,
    /// The settings it reads besides the ones every solver reads (and the
    /// summary reports with it).
    pub reads: &'static [Setting],
    /// When its preflight runs.
    pub preflight: Preflight,
    /// What a message advises once it used up its node budget.
    pub node_advice: &'static str,
    /// A solver of this kind.
    pub make: fn() -> Box<dyn Solver>,
}

impl SolverInfo {
    /// The first feature of `form` this solver refuses, if any.
    #[must_use]
    pub fn refused(&self, form: GameForm) -> Option<Feature> {
        Feature::ALL.into_iter().find(|&f| form.has(f) && self.limits.refuses.contains(&f))
    }

    /// The solve error for a game with `feature`.
    #[must_use]
    pub fn unsupported(&self, feature: Feature) -> SolveError {
        SolveError::Unsupported { solver: self.name, what: feature.name() }
    }

    /// True when it reads `setting`.
    #[must_use]
    pub fn reads(&self, setting: Setting) -> bool {
        self.reads.contains(&setting)
    }
}

/// What to change once a search used up its node budget, unless its
/// solver declares otherwise.
pub const DEFAULT_NODE_ADVICE: &str =
    "lower game.horizon or the players' energies, or raise game.max_nodes if you can wait";

/// An equilibrium solver for one rolling-horizon game.
///
/// Implementations must agree with [`Brute`](crate::solver::brute::Brute) action for action: the
/// same equilibrium path under MODEL.md's tie-break.
pub trait Solver: Send + Sync {
    /// What the solver declares about itself (one of [`SOLVERS`](crate::solver::SOLVERS) for the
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
    /// `options` (its node budget bounds all the questions of a game:
    /// those asked since the session opened or since
    /// [`Session::next_game`]).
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
    /// not. Returns the remarks worth a warning (a search that fits but
    /// will be long), in words that depend only on the game and the
    /// budgets. The default accepts everything and remarks nothing.
    ///
    /// # Errors
    /// [`SolveError::TooManyNodes`] or [`SolveError::MemoryBudget`] with
    /// the estimate and what to change.
    fn preflight(&self, _model: &Model, _root: &State, _options: SolveOptions<'_>) -> Result<Vec<String>, SolveError> {
        Ok(Vec::new())
    }
}

/// What the driver of a run does before it solves a game or opens a
/// session: refuses a game whose `form` the solver's declaration does not
/// handle ([`SolveError::Unsupported`]), then runs [`Solver::preflight`]
/// before the run's first game (`first`) and, for a solver whose
/// [`Preflight`] is [`Preflight::EachGame`], before every game. Returns
/// the preflight's remarks (none when it did not run).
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
) -> Result<Vec<String>, SolveError> {
    let info = solver.info();
    if let Some(feature) = info.refused(form) {
        return Err(info.unsupported(feature));
    }
    if first || info.preflight == Preflight::EachGame {
        return solver.preflight(model, root, options);
    }
    Ok(Vec::new())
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
    /// As [`Solver::solve`]; the node budget bounds every question of the
    /// game together.
    fn attack(&mut self, state: &State, steps: usize) -> Result<(crate::game::Attack, Pair), SolveError>;

    /// The defender's equilibrium reply to `attack` at `state` in the
    /// uniform game of `steps` steps.
    ///
    /// # Errors
    /// As [`Session::attack`].
    fn reply(&mut self, state: &State, attack: crate::game::Attack, steps: usize) -> Result<EdgeSet, SolveError>;

    /// Nodes visited so far, over every question.
    fn nodes(&self) -> u64;

    /// The questions from now on belong to the next game, whose node
    /// budget starts afresh (the count of [`Session::nodes`] goes on).
    fn next_game(&mut self);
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
