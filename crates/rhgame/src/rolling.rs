//! The rolling-horizon simulation (paper Secs. 2.1 and 4; applied utility of
//! Sec. 8.2; clusters of Sec. 3).
//!
//! At t0 = 0, T, 2T, ... the players solve game l = t0/T + 1 over steps
//! t0..t0+h-1 from the actual state (x\[t0\], e_A\[t0\], e_D\[t0\]) and play the
//! first T steps of its equilibrium path; the run covers k = 0..K-1 and a
//! last game may be cut short at K (played only up to K; solved over its
//! whole h, or over the steps left under `model.last_game = "cut"`). The driver knows nothing of how an
//! equilibrium is found: it calls a [`Solver`] and hands every game solved
//! to the attached [`Observer`]s (progress). What it runs is a [`RunSpec`]:
//! the game, the initial states, both players' clocks, the number of steps
//! and the solver's budgets, as a checked scenario gives them
//! (`Scenario::spec`), or as built in code.

use std::time::Instant;

use crate::bits::Bits as _;
use crate::energy::Energy;
use crate::game::{LastGame, Model, Player, StageOutcome, State, StepActions, Timing};
use crate::graph::{EdgeSet, Graph, Groups};
use crate::incomplete::{Belief, Types, spend};
use crate::solver::{Anytime, Bracket, GameForm, Monitor, SolveError, SolveOptions, Solver, check_game};

/// What happened at one step k.
#[derive(Clone, Debug, PartialEq)]
pub struct StepRecord {
    /// The time step k.
    pub k: usize,
    /// S_k, N_k and D_k.
    pub actions: StepActions,
    /// The attacker's cost at k.
    pub attacker_cost: Energy,
    /// The defender's cost at k.
    pub defender_cost: Energy,
    /// e_A\[k\], before acting.
    pub attacker_energy: Energy,
    /// e_D\[k\], before acting.
    pub defender_energy: Energy,
    /// z_k, c(G^D_k), groups and the applied utility r_k.
    pub outcome: StageOutcome,
}

/// One solved game.
#[derive(Clone, Debug, PartialEq)]
pub struct GameRecord {
    /// The game index l (1-based).
    pub index: usize,
    /// Its first step t0 = (l-1) T.
    pub start: usize,
    /// The attacker's equilibrium utility U^A_l of the whole game.
    pub value: f64,
    /// The defender's equilibrium utility U^D_l (-U^A_l when zero-sum).
    pub defender_value: f64,
    /// Nodes the solver visited.
    pub nodes: u64,
    /// Wall-clock seconds the solver took.
    pub seconds: f64,
    /// Whose game it is in the non-uniform game form (`None`: the game
    /// both players share).
    pub player: Option<Player>,
    /// The bounded solver's bracket on the value of the whole game (`None`:
    /// `value` is the equilibrium value).
    pub bracket: Option<Bracket>,
    /// The public belief the game started from (`None`: complete
    /// information).
    pub belief: Option<Belief>,
}

/// Receives the progress of a simulation. Every method has an empty default.
pub trait Observer {
    /// A game has been solved (before its steps are played).
    fn on_game(&mut self, _game: &GameRecord) {}

    /// The solver's preflight remarked on the game about to be solved
    /// (the words [`Run::warnings`] keeps), before its search.
    fn on_warning(&mut self, _warning: &str) {}
}

/// What one simulation runs: the game, where it starts, both players'
/// clocks, how many steps, the solver's budgets and how the final clusters
/// are read. A checked scenario gives the spec of its run
/// (`Scenario::spec`, or `From<&Scenario>`, so that [`simulate`] takes the
/// scenario itself); the fields are those of the scenario it came from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunSpec<'a> {
    /// The game's rules (graph, weights, horizon, budgets).
    pub model: &'a Model,
    /// Initial states x\[0\], length n.
    pub x0: &'a [f64],
    /// Game period T (1 <= T <= h).
    pub period: usize,
    /// Each player's horizon and period (both (h, T) unless the game form
    /// is non-uniform).
    pub timing: Timing,
    /// Number of simulated steps K (>= 1).
    pub steps: usize,
    /// How many edges the bounded solver lets the attacker jam in each
    /// game.
    pub candidates: usize,
    /// The bounded solver's anytime search (`game.gap`, `game.time_limit`,
    /// `game.node_limit`).
    pub anytime: Anytime,
    /// W: the link clusters are the components of the union of `G^D_k` over
    /// the last W steps (>= 1).
    pub cluster_window: usize,
    /// State clusters: agents whose final states differ by at most this
    /// times the initial spread (single linkage).
    pub cluster_tol: f64,
    /// Search budget per game, in nodes.
    pub max_nodes: u64,
    /// Memory budget of the solvers per run, in bytes.
    pub max_memory: u64,
    /// The players' private types (`None`: complete information, one type
    /// per player, known to both).
    pub types: Option<&'a Types>,
    /// The random stream the true types draw their moves from.
    pub seed: u64,
}

impl<'a> From<&RunSpec<'a>> for RunSpec<'a> {
    fn from(spec: &RunSpec<'a>) -> Self {
        *spec
    }
}

/// The clusters a run ends with (Sec. 3), 0-based agents, each cluster
/// ascending, clusters ordered by their smallest agent.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Clusters {
    /// Components of the union of G^D_k over the last W steps.
    pub by_links: Vec<Vec<usize>>,
    /// Single-linkage groups of final states within `cluster_tol` times the
    /// initial spread.
    pub by_state: Vec<Vec<usize>>,
}

impl Clusters {
    /// MODEL.md: consensus iff the link clusters number one.
    #[must_use]
    pub fn consensus(&self) -> bool {
        self.by_links.len() == 1
    }
}

/// Everything a run produced.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// The solver's name.
    pub solver: &'static str,
    /// One record per step k = 0..K-1.
    pub steps: Vec<StepRecord>,
    /// x\[k\] for k = 0..=K.
    pub trajectory: Vec<Vec<f64>>,
    /// One record per game solved.
    pub games: Vec<GameRecord>,
    /// The final clusters.
    pub clusters: Clusters,
    /// The public belief mu_k before acting at k, for k = 0..=K (the last
    /// is the final posterior); empty under complete information.
    pub beliefs: Vec<Belief>,
    /// What the solver's preflight remarked on the games it checked (a
    /// search that fits its budget but will be long), each naming its
    /// game; the same for every run of the same scenario.
    pub warnings: Vec<String>,
}

impl Run {
    /// The position (x\[k\], e_A\[k\], e_D\[k\]) the run reached at step
    /// k, before its actions (`None` past the last step played): the root
    /// of a game that starts at k.
    #[must_use]
    pub fn position(&self, k: usize) -> Option<State> {
        let step = self.steps.get(k)?;
        Some(State { x: self.trajectory[k].clone(), e_a: step.attacker_energy, e_d: step.defender_energy })
    }

    /// Sum of the applied utilities r_k over the run.
    #[must_use]
    pub fn total_applied_utility(&self) -> f64 {
        self.steps.iter().map(|s| s.outcome.payoff).sum()
    }

    /// Nodes searched over all games.
    #[must_use]
    pub fn nodes(&self) -> u64 {
        self.games.iter().map(|g| g.nodes).sum()
    }

    /// Solver wall-clock seconds over all games.
    #[must_use]
    pub fn seconds(&self) -> f64 {
        self.games.iter().map(|g| g.seconds).sum()
    }
}

/// A game of a run that could not be solved.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
#[error("game {game}, solved at step k = {k}: {error}")]
pub struct RunError {
    /// The game l (1-based).
    pub game: usize,
    /// Its first step t0.
    pub k: usize,
    /// Why it could not be solved.
    pub error: SolveError,
}

/// Runs the rolling-horizon game of `spec` (a [`RunSpec`], or a checked
/// scenario, which gives one) with `solver`.
///
/// # Errors
/// A [`RunError`] naming the game that exceeded the scenario's node or
/// memory budget (before any work when the first game's search obviously
/// cannot fit).
pub fn simulate<'a>(
    spec: impl Into<RunSpec<'a>>,
    solver: &dyn Solver,
    observers: &mut [&mut dyn Observer],
) -> Result<Run, RunError> {
    simulate_monitored(spec, solver, observers, None)
}

/// As [`simulate`], with a [`Monitor`] that sees the nodes searched and can
/// interrupt the run ([`SolveError::Interrupted`]).
///
/// # Errors
/// As [`simulate`].
pub fn simulate_monitored<'a>(
    spec: impl Into<RunSpec<'a>>,
    solver: &dyn Solver,
    observers: &mut [&mut dyn Observer],
    monitor: Option<&Monitor>,
) -> Result<Run, RunError> {
    let spec = spec.into();
    if let Some(types) = spec.types {
        let true_model = types.true_model(spec.model);
        let spec = RunSpec { model: &true_model, ..spec };
        let mut recorder = Recorder::new(&spec, observers);
        with_types(&spec, types, solver, monitor, &mut recorder)?;
        return Ok(recorder.finish(&spec, solver));
    }
    let mut recorder = Recorder::new(&spec, observers);
    if spec.timing.is_uniform() {
        uniform(&spec, solver, monitor, &mut recorder)?;
    } else {
        nonuniform(&spec, solver, monitor, &mut recorder)?;
    }
    Ok(recorder.finish(&spec, solver))
}

/// What a run has recorded so far, and the observers that see it.
struct Recorder<'o, 'r> {
    observers: &'o mut [&'r mut dyn Observer],
    model: &'o Model,
    steps: Vec<StepRecord>,
    trajectory: Vec<Vec<f64>>,
    games: Vec<GameRecord>,
    beliefs: Vec<Belief>,
    warnings: Vec<String>,
    state: State,
    next: State,
}

impl<'o, 'r> Recorder<'o, 'r> {
    fn new(spec: &RunSpec<'o>, observers: &'o mut [&'r mut dyn Observer]) -> Self {
        let state = spec.model.initial_state(spec.x0);
        let mut trajectory = Vec::with_capacity(spec.steps + 1);
        trajectory.push(state.x.clone());
        Recorder {
            observers,
            model: spec.model,
            steps: Vec::with_capacity(spec.steps),
            trajectory,
            games: Vec::new(),
            beliefs: Vec::new(),
            warnings: Vec::new(),
            next: state.clone(),
            state,
        }
    }

    /// The run recorded.
    fn finish(self, spec: &RunSpec<'_>, solver: &dyn Solver) -> Run {
        let Recorder { steps, trajectory, games, beliefs, warnings, .. } = self;
        let clusters = clusters(spec, &steps, &trajectory);
        Run { solver: solver.name(), steps, trajectory, games, clusters, beliefs, warnings }
    }

    fn k(&self) -> usize {
        self.steps.len()
    }

    /// The error of the game about to be recorded.
    fn failed(&self, error: SolveError) -> RunError {
        RunError { game: self.games.len() + 1, k: self.k(), error }
    }

    /// Keeps the preflight's `remarks` on the game about to be recorded,
    /// naming it as a [`RunError`] would.
    fn remark(&mut self, remarks: Vec<String>) {
        let (game, k) = (self.games.len() + 1, self.k());
        for remark in remarks {
            let warning = format!("game {game}, solved at step k = {k}: {remark}");
            for o in self.observers.iter_mut() {
                o.on_warning(&warning);
            }
            self.warnings.push(warning);
        }
    }

    fn game(&mut self, game: GameRecord) {
        for o in self.observers.iter_mut() {
            o.on_game(&game);
        }
        self.games.push(game);
    }

    /// Solves the complete game `model` at the current position with
    /// `solver` (after its preflight) and records it, with the belief it
    /// started from; returns its equilibrium path.
    fn complete_game(
        &mut self,
        spec: &RunSpec<'_>,
        solver: &dyn Solver,
        monitor: Option<&Monitor>,
        model: &Model,
        belief: Option<Belief>,
    ) -> Result<Vec<StepActions>, RunError> {
        let k = self.k();
        let clock = Instant::now();
        let options = SolveOptions {
            max_nodes: spec.max_nodes,
            max_memory: spec.max_memory,
            path_steps: spec.period.min(spec.steps - k),
            monitor,
            candidates: spec.candidates,
            anytime: spec.anytime,
            deadline: None,
        };
        let form = GameForm::of(model, true);
        let remarks = check_game(solver, form, k == 0, model, &self.state, options).map_err(|e| self.failed(e))?;
        self.remark(remarks);
        let solution = solver.solve(model, &self.state, options).map_err(|e| self.failed(e))?;
        self.game(GameRecord {
            index: self.games.len() + 1,
            start: k,
            value: solution.value,
            defender_value: solution.defender_value,
            nodes: solution.nodes,
            seconds: clock.elapsed().as_secs_f64(),
            player: None,
            bracket: solution.bracket,
            belief,
        });
        Ok(solution.path)
    }

    /// Plays `actions` at the current step.
    fn play(&mut self, actions: &StepActions) {
        let model = self.model;
        let outcome = model.apply(&self.state, *actions, &mut self.next);
        let record = StepRecord {
            k: self.k(),
            actions: *actions,
            attacker_cost: model.attack_cost(actions.attack()),
            defender_cost: model.defense_cost(actions.recovered),
            attacker_energy: self.state.e_a,
            defender_energy: self.state.e_d,
            outcome,
        };
        self.steps.push(record);
        self.trajectory.push(self.next.x.clone());
        std::mem::swap(&mut self.state, &mut self.next);
    }
}

/// The game solved at step k of a run of `steps` steps: `model` itself,
/// or under `model.last_game = "cut"` a game that would run past K cut to
/// the steps left.
#[must_use]
pub fn game_model(model: &Model, k: usize, steps: usize) -> std::borrow::Cow<'_, Model> {
    if model.reading.last_game == LastGame::Cut && k + model.horizon > steps {
        std::borrow::Cow::Owned(Model { horizon: steps - k, ..model.clone() })
    } else {
        std::borrow::Cow::Borrowed(model)
    }
}

/// The paper's rolling horizon: a game every T steps, its first T steps
/// played.
fn uniform(
    spec: &RunSpec<'_>,
    solver: &dyn Solver,
    monitor: Option<&Monitor>,
    recorder: &mut Recorder<'_, '_>,
) -> Result<(), RunError> {
    while recorder.k() < spec.steps {
        let k = recorder.k();
        let game_model = game_model(spec.model, k, spec.steps);
        let path = recorder.complete_game(spec, solver, monitor, game_model.as_ref(), None)?;
        for actions in path.iter().take(spec.period.min(spec.steps - k)) {
            recorder.play(actions);
        }
    }
    Ok(())
}

/// The rolling horizon with private types (docs/MODEL.md, "Incomplete
/// information"): each game is solved under the current public belief and
/// its first T steps played, the true types' moves drawn from their
/// equilibrium strategies and the belief updated after each. While the
/// belief is sure of both types, the game is the complete game of those
/// types, solved by `solver` with its tie-break.
fn with_types(
    spec: &RunSpec<'_>,
    types: &Types,
    solver: &dyn Solver,
    monitor: Option<&Monitor>,
    recorder: &mut Recorder<'_, '_>,
) -> Result<(), RunError> {
    let base = spec.model;
    let attackers: Vec<Model> = (0..types.attacker.len()).map(|i| types.profile_model(base, i, 0)).collect();
    let defenders: Vec<Model> = (0..types.defender.len()).map(|j| types.profile_model(base, 0, j)).collect();
    let mut e_a: Vec<Energy> = attackers.iter().map(|m| m.initial_energies().0).collect();
    let mut e_d: Vec<Energy> = defenders.iter().map(|m| m.initial_energies().1).collect();
    let (truth_a, truth_d) = (types.attacker.truth, types.defender.truth);
    let mut belief = types.prior();
    let mut rng = crate::rng::SplitMix64::new(spec.seed);
    while recorder.k() < spec.steps {
        let k = recorder.k();
        let clock = Instant::now();
        let played = spec.period.min(spec.steps - k);
        let game_model = game_model(base, k, spec.steps);
        let game_model = game_model.as_ref();
        let start = belief.clone();
        let (support_a, support_d) = (belief.attacker_support(), belief.defender_support());
        if support_a.len() == 1 && support_d.len() == 1 {
            let profile = types.profile_model(game_model, support_a[0], support_d[0]);
            let path = recorder.complete_game(spec, solver, monitor, &profile, Some(start))?;
            for actions in path.iter().take(played) {
                recorder.beliefs.push(belief.clone());
                recorder.play(actions);
                spend((&attackers, &defenders), (&mut e_a, &mut e_d), actions);
            }
            continue;
        }
        let x = recorder.state.x.clone();
        let solution = crate::incomplete::solve_game(
            game_model,
            types,
            &belief,
            &x,
            (&e_a, &e_d),
            (spec.max_nodes, spec.max_memory),
        )
        .map_err(|e| recorder.failed(e))?;
        if monitor.is_some_and(Monitor::is_cancelled) {
            return Err(recorder.failed(SolveError::Interrupted));
        }
        recorder.game(GameRecord {
            index: recorder.games.len() + 1,
            start: k,
            value: solution.value,
            defender_value: -solution.value + 0.0,
            nodes: solution.nodes,
            seconds: clock.elapsed().as_secs_f64(),
            player: None,
            bracket: None,
            belief: Some(start),
        });
        let mut node = Some(0);
        for _ in 0..played {
            let here = node.expect("a game covers the steps it plays");
            let arm = solution.draw_attack(here, truth_a, &mut rng);
            let reply = solution.draw_reply(arm, truth_d, &mut rng);
            recorder.beliefs.push(belief.clone());
            solution.observe_attack(arm, &mut belief.attacker);
            solution.observe_reply(reply, &mut belief.defender);
            let actions = solution.actions(reply);
            recorder.play(&actions);
            spend((&attackers, &defenders), (&mut e_a, &mut e_d), &actions);
            node = solution.child(reply);
        }
    }
    recorder.beliefs.push(belief);
    Ok(())
}

/// The non-uniform game form: each player recomputes at multiples of its
/// own period and plays the subgame-perfect strategy of its own game, which
/// at step k is the choice at the root of the uniform game of its steps
/// left from the actual state.
fn nonuniform(
    spec: &RunSpec<'_>,
    solver: &dyn Solver,
    monitor: Option<&Monitor>,
    recorder: &mut Recorder<'_, '_>,
) -> Result<(), RunError> {
    let Timing { attacker, defender } = spec.timing;
    let cut = spec.model.reading.last_game == LastGame::Cut;
    let longest = Model { horizon: attacker.horizon.max(defender.horizon), ..spec.model.clone() };
    let options = SolveOptions {
        max_nodes: spec.max_nodes,
        max_memory: spec.max_memory,
        path_steps: 1,
        monitor,
        candidates: spec.candidates,
        anytime: spec.anytime,
        deadline: None,
    };
    let form = GameForm::of(&longest, false);
    let remarks = check_game(solver, form, true, &longest, &recorder.state, options).map_err(|e| recorder.failed(e))?;
    recorder.remark(remarks);
    let mut session = solver.session(&longest, &recorder.state, options).map_err(|e| recorder.failed(e))?;
    let mut counted = 0;
    // A game's nodes are those of the questions since the game recorded
    // before it (the questions after the last one are the last game's), so
    // each game's budget starts afresh once the game before it is
    // recorded.
    let games =
        (0..spec.steps).map(|k| usize::from(attacker.recomputes(k)) + usize::from(defender.recomputes(k))).sum();
    let next_game = |session: &mut Box<dyn crate::solver::Session + '_>, recorded: usize| {
        if recorded < games {
            session.next_game();
        }
    };
    while recorder.k() < spec.steps {
        let k = recorder.k();
        let (s_a, s_d) = (attacker.steps_left(k, spec.steps, cut), defender.steps_left(k, spec.steps, cut));
        let clock = Instant::now();
        let state = recorder.state.clone();
        let (attack, value) = session.attack(&state, s_a).map_err(|e| recorder.failed(e))?;
        if attacker.recomputes(k) {
            let nodes = session.nodes() - std::mem::replace(&mut counted, session.nodes());
            recorder.game(GameRecord {
                index: recorder.games.len() + 1,
                start: k,
                value: value.attacker,
                defender_value: value.defender,
                nodes,
                seconds: clock.elapsed().as_secs_f64(),
                player: Some(Player::Attacker),
                bracket: None,
                belief: None,
            });
            next_game(&mut session, recorder.games.len());
        }
        if defender.recomputes(k) {
            let clock = Instant::now();
            let (_, value) = session.attack(&state, s_d).map_err(|e| recorder.failed(e))?;
            let nodes = session.nodes() - std::mem::replace(&mut counted, session.nodes());
            recorder.game(GameRecord {
                index: recorder.games.len() + 1,
                start: k,
                value: value.attacker,
                defender_value: value.defender,
                nodes,
                seconds: clock.elapsed().as_secs_f64(),
                player: Some(Player::Defender),
                bracket: None,
                belief: None,
            });
            next_game(&mut session, recorder.games.len());
        }
        let recovered = session.reply(&state, attack, s_d).map_err(|e| recorder.failed(e))?;
        recorder.play(&StepActions { strong: attack.strong, normal: attack.normal, recovered });
    }
    if let Some(last) = recorder.games.last_mut() {
        last.nodes += session.nodes() - counted;
    }
    Ok(())
}

fn clusters(spec: &RunSpec<'_>, steps: &[StepRecord], trajectory: &[Vec<f64>]) -> Clusters {
    let window = &steps[steps.len().saturating_sub(spec.cluster_window)..];
    let by_links = union_groups(&spec.model.graph, window).members();
    let by_state = state_clusters(&trajectory[0], &trajectory[trajectory.len() - 1], spec.cluster_tol);
    Clusters { by_links, by_state }
}

/// Single-linkage clusters of `final_x`: neighbours in sorted order join
/// when they differ by at most `tol` times the spread of `initial_x`.
#[must_use]
pub fn state_clusters(initial_x: &[f64], final_x: &[f64], tol: f64) -> Vec<Vec<usize>> {
    let spread = initial_x.iter().copied().fold(f64::NEG_INFINITY, f64::max)
        - initial_x.iter().copied().fold(f64::INFINITY, f64::min);
    let threshold = tol * spread;
    let mut order: Vec<usize> = (0..final_x.len()).collect();
    order.sort_by(|&i, &j| final_x[i].total_cmp(&final_x[j]).then(i.cmp(&j)));
    let mut out: Vec<Vec<usize>> = Vec::new();
    for (pos, &agent) in order.iter().enumerate() {
        let joins = pos > 0 && final_x[agent] - final_x[order[pos - 1]] <= threshold;
        match out.last_mut() {
            Some(last) if joins => last.push(agent),
            _ => out.push(vec![agent]),
        }
    }
    for c in &mut out {
        c.sort_unstable();
    }
    out.sort();
    out
}

/// The groups of `graph` under the union of the active edges of `steps`
/// (for callers that want link clusters over another window).
#[must_use]
pub fn union_groups(graph: &Graph, steps: &[StepRecord]) -> Groups {
    let union: EdgeSet =
        steps.iter().fold(EdgeSet::EMPTY, |acc, s| acc | (graph.all_edges::<EdgeSet>() & !s.actions.removed()));
    graph.groups(union)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;
    use crate::solver::SolverKind;

    /// docs/MODEL.md: with equal horizons and periods the game form's
    /// per-step play is exactly the paper's rolling horizon.
    #[test]
    fn per_step_play_with_one_clock_is_the_rolling_horizon() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/vectors");
        let mut files: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "toml"))
            .collect();
        files.sort();
        assert!(files.len() >= 30);
        for file in files {
            let mut scenario = Scenario::load(&file).unwrap();
            scenario.steps = scenario.steps.min(8);
            for kind in [SolverKind::Exact, SolverKind::Brute] {
                let solver = kind.build();
                let spec = scenario.spec();
                let mut a = Recorder::new(&spec, &mut []);
                uniform(&spec, solver.as_ref(), None, &mut a).unwrap();
                let mut b = Recorder::new(&spec, &mut []);
                nonuniform(&spec, solver.as_ref(), None, &mut b).unwrap();
                assert_eq!(a.steps, b.steps, "{} with {kind}", file.display());
            }
        }
    }

    #[test]
    fn state_clusters_single_linkage() {
        let c = state_clusters(&[0.0, 1.0, 2.0, 10.0], &[5.0, 5.0005, 5.001, 7.0], 1e-3);
        // spread 10, threshold 0.01: the first three chain together.
        assert_eq!(c, vec![vec![0, 1, 2], vec![3]]);
        let c = state_clusters(&[1.0, 1.0], &[1.0, 1.0], 1e-3);
        assert_eq!(c, vec![vec![0, 1]]);
    }
}
