//! Node budgets: `game.max_nodes` bounds every node of a game (each
//! question of a session, each parallel task of a search), the count a
//! game reports is the one the monitor (the progress bar) sees, a stop at
//! the budget is the same with any number of threads; and the exact
//! solver's preflight estimate refuses a game far over its budget and
//! names a long one in a warning.

use std::path::Path;

use rhgame::report::Summary;
use rhgame::rolling::{self, GameRecord, Observer};
use rhgame::solver::exact::Exact;
use rhgame::solver::{Monitor, Session, SolverInfo, estimate};
use rhgame::{Model, Scenario, Solution, SolveError, SolveOptions, Solver, State};

fn load(relative: &str) -> Scenario {
    Scenario::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").join(relative)).unwrap()
}

fn root(s: &Scenario) -> State {
    s.model.initial_state(&s.x0)
}

fn with_horizon(s: &Scenario, horizon: usize) -> Model {
    Model { horizon, ..s.model.clone() }
}

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap()
}

#[test]
fn the_questions_of_a_session_share_the_games_budget() {
    let s = load("bench/k5.toml");
    let (model, root) = (with_horizon(&s, 3), root(&s));
    let ask = |session: &mut Box<dyn Session + '_>| {
        let (attack, _) = session.attack(&root, 3)?;
        let after_attack = session.nodes();
        session.reply(&root, attack, 3)?;
        Ok::<_, SolveError>((after_attack, session.nodes()))
    };
    let mut free = Exact.session(&model, &root, SolveOptions::new(1)).unwrap();
    let (first, both) = ask(&mut free).unwrap();
    assert!(first > 0 && both > first, "{first} then {both}");
    // Each question fits the budget alone, the two together do not.
    let max_nodes = both - 1;
    assert!(first <= max_nodes && both - first <= max_nodes);
    let options = SolveOptions { max_nodes, ..SolveOptions::new(1) };
    let mut tight = Exact.session(&model, &root, options).unwrap();
    let error = ask(&mut tight).unwrap_err();
    assert!(matches!(error, SolveError::NodeBudget { max_nodes: m, .. } if m == max_nodes), "{error:?}");
    // The next game has a budget of its own.
    let mut two_games = Exact.session(&model, &root, SolveOptions { max_nodes: both, ..options }).unwrap();
    ask(&mut two_games).unwrap();
    two_games.next_game();
    let (attack, _) = two_games.attack(&root, 3).unwrap();
    two_games.reply(&root, attack, 3).unwrap();
}

/// Checks that each game's nodes are what the monitor counted while it
/// was solved.
struct CountsMatch<'m> {
    monitor: &'m Monitor,
    seen: u64,
    games: usize,
}

impl Observer for CountsMatch<'_> {
    fn on_game(&mut self, game: &GameRecord) {
        let now = self.monitor.nodes();
        assert_eq!(now - self.seen, game.nodes, "game {}", game.index);
        self.seen = now;
        self.games += 1;
    }
}

#[test]
fn a_games_nodes_are_what_the_monitor_counts() {
    // ten-h3 with a budget below its brute-force tree: the exact solver's
    // preflight probes shorter games first, and their nodes are no game's.
    let mut uniform = load("bench/ten-h3.toml");
    uniform.max_nodes = 200_000;
    let tree = estimate::brute_tree_size(&uniform.model, &root(&uniform));
    #[expect(clippy::cast_precision_loss, reason = "a budget comparison")]
    let probed = tree > uniform.max_nodes as f64;
    assert!(probed, "the preflight probes this game");
    // The non-uniform game form: one session for the whole run.
    let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/path4.toml"))
        .unwrap()
        .replace("[defender]\n", "[defender]\nhorizon = 1\n")
        .replace("[attacker]\n", "[attacker]\nhorizon = 3\nperiod = 2\n");
    let nonuniform = Scenario::from_toml_str(&text, "nonuniform").unwrap();
    assert!(!nonuniform.timing.is_uniform());
    for s in [&uniform, &nonuniform] {
        let solver = s.solver.build();
        let monitor = Monitor::new();
        let mut counts = CountsMatch { monitor: &monitor, seen: 0, games: 0 };
        let run = rolling::simulate_monitored(s, solver.as_ref(), &mut [&mut counts], Some(&monitor)).unwrap();
        assert!(counts.games > 1);
        assert_eq!(monitor.nodes(), run.nodes());
        assert_eq!(Summary::new("s.toml", s, &run).solver.nodes, run.nodes());
        assert!(run.games.iter().all(|g| g.nodes <= s.max_nodes));
    }
}

#[test]
fn a_node_budget_stop_is_the_same_with_any_number_of_threads() {
    // k5 over 3 steps: the root and the tie-break scan run parallel tasks.
    let s = load("bench/k5.toml");
    let (model, root) = (with_horizon(&s, 3), root(&s));
    let solve = |threads: usize, max_nodes: u64| {
        let monitor = Monitor::new();
        let options = SolveOptions { max_nodes, monitor: Some(&monitor), ..SolveOptions::new(3) };
        let outcome = pool(threads).install(|| Exact.solve(&model, &root, options));
        (outcome, monitor.nodes())
    };
    let (whole, counted) = solve(2, u64::MAX);
    let whole = whole.unwrap();
    assert_eq!(counted, whole.nodes);
    for max_nodes in [whole.nodes / 3, whole.nodes / 2, whole.nodes - 1, whole.nodes] {
        let outcomes: Vec<(Result<Solution, SolveError>, u64)> = [1, 2].map(|t| solve(t, max_nodes)).into();
        assert_eq!(outcomes[0].0, outcomes[1].0, "max_nodes {max_nodes}");
        match &outcomes[0].0 {
            Ok(solution) => {
                assert_eq!(max_nodes, whole.nodes);
                assert_eq!(solution, &whole);
            }
            Err(error) => {
                assert!(matches!(error, SolveError::NodeBudget { .. }), "{error:?}");
                // The tasks running together see each other's nodes every
                // few thousand: a stop overshoots the budget by no more.
                for (_, visited) in &outcomes {
                    assert!(*visited <= max_nodes + (1 << 16), "{visited} nodes visited for {max_nodes}");
                }
            }
        }
    }
}

#[test]
fn a_two_step_game_far_over_its_budget_is_refused_with_its_estimate() {
    let s = load("bench/harary12-m24.toml");
    assert_eq!(s.model.horizon, 2);
    let root = root(&s);
    let solve = |max_nodes: u64| Exact.solve(&s.model, &root, SolveOptions { max_nodes, ..SolveOptions::new(1) });
    let two_steps = solve(u64::MAX).unwrap().nodes;
    let one_step = Exact.solve(&with_horizon(&s, 1), &root, SolveOptions::new(1)).unwrap().nodes;
    // Budgets at which the one-step probe finishes or not, both far below
    // the game's needs.
    for max_nodes in [two_steps / 5, (one_step + 1).max(two_steps / 20)] {
        let options = SolveOptions { max_nodes, ..SolveOptions::new(1) };
        let error = Exact.preflight(&s.model, &root, options).unwrap_err();
        let SolveError::TooManyNodes { estimate, .. } = &error else { panic!("{error:?}") };
        #[expect(clippy::cast_precision_loss, reason = "a budget comparison")]
        let (far_over, low) = (*estimate > 4.0 * max_nodes as f64, *estimate <= two_steps as f64);
        assert!(far_over, "{error}");
        // The estimate errs low.
        assert!(low, "{estimate} > {two_steps}");
        let message = error.to_string();
        assert!(message.contains("solver = \"bounded\""), "{message}");
        assert!(solve(max_nodes).is_err());
    }
}

#[test]
fn a_long_search_within_the_budget_is_named_in_a_warning() {
    // karate with one more unit of attacker energy (kappa = 5) over 2
    // steps: some 2.9e7 moves at the root, within the default budget of 1e9
    // (the one-step probe does not fit 1/1000 of it: the estimate is the
    // root's moves). k5 over 6 steps: probed over 1 to 3 steps (a fraction
    // of a second), extrapolated to some 4e7 nodes.
    let mut karate = load("bench/real/karate-exact3.toml");
    karate.model.attacker.kappa = rhgame::Energy::from_int(5);
    let k5 = load("bench/k5.toml");
    let cases = [(with_horizon(&karate, 2), root(&karate)), (with_horizon(&k5, 6), root(&k5))];
    for (model, root) in &cases {
        let remarks = |threads: usize| {
            // Room for the root's moves: the preflight allocates none of it.
            let options = SolveOptions { max_nodes: 1_000_000_000, max_memory: 1 << 34, ..SolveOptions::new(1) };
            pool(threads).install(|| Exact.preflight(model, root, options).unwrap())
        };
        let one = remarks(1);
        assert_eq!(one.len(), 1, "{one:?}");
        for words in ["the exact search needs about", "nodes/s", "consider solver = \"bounded\""] {
            assert!(one[0].contains(words), "{}", one[0]);
        }
        // The words depend on the game alone.
        assert_eq!(remarks(2), one);
    }
    // Small games: no warning, with or without probes.
    for (file, horizon) in [("examples/path4.toml", 2), ("bench/ten-h3.toml", 3), ("bench/real/karate-exact3.toml", 2)]
    {
        let s = load(file);
        let model = with_horizon(&s, horizon);
        let options = SolveOptions { max_nodes: s.max_nodes, ..SolveOptions::new(1) };
        assert_eq!(Exact.preflight(&model, &root(&s), options).unwrap(), Vec::<String>::new(), "{file}");
    }
}

/// The exact solver with a preflight that always remarks.
struct Remarking;

impl Solver for Remarking {
    fn info(&self) -> &'static SolverInfo {
        Exact.info()
    }

    fn solve(&self, model: &Model, root: &State, options: SolveOptions<'_>) -> Result<Solution, SolveError> {
        Exact.solve(model, root, options)
    }

    fn session<'a>(
        &self,
        model: &'a Model,
        root: &State,
        options: SolveOptions<'a>,
    ) -> Result<Box<dyn Session + 'a>, SolveError> {
        Exact.session(model, root, options)
    }

    fn preflight(&self, _: &Model, _: &State, _: SolveOptions<'_>) -> Result<Vec<String>, SolveError> {
        Ok(vec!["a remark".to_string()])
    }
}

/// What a run tells its observers, in order.
#[derive(Default)]
struct Told(Vec<String>);

impl Observer for Told {
    fn on_game(&mut self, game: &GameRecord) {
        self.0.push(format!("game {}", game.index));
    }

    fn on_warning(&mut self, warning: &str) {
        self.0.push(warning.to_string());
    }
}

#[test]
fn the_preflights_remarks_reach_the_run_and_its_summary() {
    let s = load("examples/path4.toml");
    let mut told = Told::default();
    let run = rolling::simulate(&s, &Remarking, &mut [&mut told]).unwrap();
    let remark = "game 1, solved at step k = 0: a remark".to_string();
    assert_eq!(run.warnings, vec![remark.clone()]);
    // Said before the game's search, as soon as the preflight is done.
    assert_eq!(told.0[..2], [remark.clone(), "game 1".to_string()]);
    let summary = Summary::new("path4.toml", &s, &run);
    assert!(summary.warnings.contains(&remark), "{:?}", summary.warnings);
    assert!(summary.human(&s).contains(&format!("warning: {remark}")));
    let plain = rolling::simulate(&s, &Exact, &mut []).unwrap();
    assert!(plain.warnings.is_empty());
}
