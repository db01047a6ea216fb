//! The bounded solver's anytime search (docs/MODEL.md, "The bounded
//! solver"): its bracket holds against the exact value whatever stopped
//! it, a limit reached before the first level finished leaves the
//! no-jamming bracket, it tightens as the node limit grows, with `gap = 0`
//! and no limits it is the exact solver, and a node limit gives the same
//! result on any number of threads.

use crate::common;

use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use rhgame::bits::Bits;
use rhgame::solver::bounded::{Bounded, candidates};
use rhgame::solver::exact::Exact;
use rhgame::solver::{Anytime, SolveOptions, Solver, Stop};
use rhgame::{EdgeSet, Model, Scenario, Solution, SolveError, SolverKind, State, report, rolling};

fn anytime(candidates: usize, path_steps: usize, anytime: Anytime) -> SolveOptions<'static> {
    SolveOptions { candidates, anytime, ..SolveOptions::new(path_steps) }
}

/// The game at `root` with the attacker jamming nothing, solved exactly.
fn no_jamming(model: &Model, root: &State, path_steps: usize) -> Solution {
    let quiet = Model { attackable: Some(EdgeSet::EMPTY), ..model.clone() };
    Exact.solve(&quiet, root, SolveOptions::new(path_steps)).unwrap()
}

#[test]
fn bracket_holds_whatever_stopped_the_search() {
    let mut failures = Vec::new();
    let mut stops = std::collections::BTreeMap::new();
    let mut first_over = 0;
    for seed in 0xa0_0000..0xa0_0000 + 300 {
        let scenario = common::random_variant(seed);
        if !scenario.model.is_zero_sum() {
            continue;
        }
        let (model, root) = (&scenario.model, scenario.model.initial_state(&scenario.x0));
        let mut rng = StdRng::seed_from_u64(seed);
        let cap = rng.random_range(1..=model.m().div_ceil(2));
        let path_steps = rng.random_range(1..=model.horizon);
        let settings = match seed % 4 {
            0 => Anytime { gap: Some(rng.random_range(0.0..0.9)), ..Anytime::default() },
            1 => Anytime { node_limit: Some(rng.random_range(1..=2000)), ..Anytime::default() },
            2 => Anytime { gap: Some(0.0), node_limit: Some(rng.random_range(1..=500)), ..Anytime::default() },
            // Small enough to stop the first level.
            _ => Anytime { node_limit: Some(rng.random_range(1..=50)), ..Anytime::default() },
        };
        let v = Exact.solve(model, &root, SolveOptions::new(1)).unwrap().value;
        let solution = Bounded.solve(model, &root, anytime(cap, path_steps, settings)).unwrap();
        let bracket = solution.bracket.unwrap();
        let stop = bracket.stopped_by.unwrap();
        *stops.entry(stop.as_str()).or_insert(0) += 1;
        let tol = 1e-9 * v.abs().max(1.0);
        if !(bracket.lower <= v + tol && v <= bracket.upper + tol)
            || solution.value.to_bits() != bracket.lower.to_bits()
        {
            failures.push(format!("seed {seed}: {settings:?}: L = {} V = {v} U = {}", bracket.lower, bracket.upper));
        }
        if solution.path.len() != path_steps {
            failures.push(format!("seed {seed}: {} steps played, {path_steps} asked", solution.path.len()));
        }
        if bracket.first_over != (bracket.levels == 0) || (bracket.first_over && stop != Stop::Nodes) {
            failures.push(format!("seed {seed}: {settings:?}: {bracket:?}"));
        }
        if bracket.first_over {
            first_over += 1;
            let quiet = no_jamming(model, &root, path_steps);
            if (quiet.value.to_bits(), &quiet.path) != (solution.value.to_bits(), &solution.path) {
                failures.push(format!("seed {seed}: the first level cut short, but not the no-jamming play"));
            }
        }
        if stop == Stop::Gap && bracket.gap() > settings.gap.unwrap() {
            failures.push(format!("seed {seed}: stopped by gap at gap {}", bracket.gap()));
        }
        if stop == Stop::Exact && bracket.lower.to_bits() != v.to_bits() {
            failures.push(format!("seed {seed}: stopped exact with L = {} != V = {v}", bracket.lower));
        }
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
    for stop in ["gap", "nodes", "exact"] {
        assert!(stops.get(stop).copied().unwrap_or(0) >= 5, "too few games stopped by {stop}: {stops:?}");
    }
    assert!(first_over >= 5, "only {first_over} games stopped within their first level");
}

#[test]
fn a_time_limit_stops_the_first_level() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../bench/bounded/geometric-n50-m120.toml");
    let scenario = Scenario::load(&path).unwrap();
    let (model, root) = (&scenario.model, scenario.model.initial_state(&scenario.x0));
    let settings = Anytime { time_limit: Some(1e-6), ..Anytime::default() };
    let options = SolveOptions { max_nodes: scenario.max_nodes, ..anytime(scenario.candidates, 1, settings) };
    let solution = Bounded.solve(model, &root, options).unwrap();
    let bracket = solution.bracket.unwrap();
    assert_eq!((bracket.stopped_by, bracket.levels, bracket.first_over), (Some(Stop::Time), 0, true), "{bracket:?}");
    let quiet = no_jamming(model, &root, 1);
    assert_eq!(bracket.lower.to_bits(), quiet.value.to_bits());
    assert_eq!(solution.value.to_bits(), bracket.lower.to_bits());
    assert_eq!(solution.path, quiet.path);
    assert!(bracket.lower <= bracket.upper, "{bracket:?}");
    // The first level alone takes far more than the nodes before the
    // search first looks at the clock.
    let restricted = Model { attackable: Some(candidates(model, &root, scenario.candidates)), ..model.clone() };
    let first = Exact.solve(&restricted, &root, SolveOptions { max_nodes: 100_000, ..SolveOptions::new(1) });
    assert!(matches!(first, Err(SolveError::NodeBudget { .. })), "{first:?}");
}

#[test]
fn the_node_budget_still_fails_the_first_level() {
    let mut checked = 0;
    for seed in 0xa4_0000..0xa4_0000 + 100 {
        let scenario = common::random_variant(seed);
        if !scenario.model.is_zero_sum() {
            continue;
        }
        let (model, root) = (&scenario.model, scenario.model.initial_state(&scenario.x0));
        let nodes = Exact.solve(model, &root, SolveOptions::new(1)).unwrap().nodes;
        let max_nodes = nodes / 2;
        if max_nodes <= 4 * no_jamming(model, &root, 1).nodes {
            continue;
        }
        let solve = |settings: Anytime| {
            let options = SolveOptions { max_nodes, ..anytime(model.m(), 1, settings) };
            Bounded.solve(model, &root, options)
        };
        // The game's own budget: the run fails, as without the limits.
        for settings in [
            Anytime { time_limit: Some(1e9), ..Anytime::default() },
            Anytime { node_limit: Some(2 * max_nodes), ..Anytime::default() },
        ] {
            let error = solve(settings).unwrap_err();
            assert!(
                matches!(
                    error,
                    SolveError::NodeBudget { solver: "bounded", .. }
                        | SolveError::TooManyNodes { solver: "bounded", .. }
                ),
                "seed {seed}: {settings:?}: {error:?}"
            );
        }
        // A smaller node limit: the game stops with the no-jamming bracket,
        // unless a position has more moves than the game's own budget.
        let settings = Anytime { node_limit: Some(max_nodes - 1), ..Anytime::default() };
        match solve(settings) {
            Ok(solution) => {
                let bracket = solution.bracket.unwrap();
                let stop = (bracket.stopped_by, bracket.levels, bracket.first_over);
                assert_eq!(stop, (Some(Stop::Nodes), 0, true), "seed {seed}");
                assert_eq!(bracket.lower.to_bits(), no_jamming(model, &root, 1).value.to_bits(), "seed {seed}");
                checked += 1;
            }
            #[expect(clippy::cast_precision_loss, reason = "a budget comparison")]
            Err(SolveError::TooManyNodes { estimate, .. }) if estimate > max_nodes as f64 => {}
            Err(error) => panic!("seed {seed}: {error:?}"),
        }
    }
    assert!(checked >= 10, "only {checked} games stopped by the node limit");
}

#[test]
fn bracket_tightens_as_the_node_limit_grows() {
    for seed in 0xa1_0000..0xa1_0000 + 100 {
        let scenario = common::random_variant(seed);
        if !scenario.model.is_zero_sum() {
            continue;
        }
        let (model, root) = (&scenario.model, scenario.model.initial_state(&scenario.x0));
        let mut last: Option<(f64, f64)> = None;
        for limit in [1, 10, 100, 1000, 10_000, u64::MAX] {
            let settings = Anytime { node_limit: Some(limit), ..Anytime::default() };
            let bracket = Bounded.solve(model, &root, anytime(1, 1, settings)).unwrap().bracket.unwrap();
            if let Some((lower, upper)) = last {
                assert!(bracket.lower >= lower && bracket.upper <= upper, "seed {seed}: limit {limit}: {bracket:?}");
            }
            last = Some((bracket.lower, bracket.upper));
        }
    }
}

/// `scenario` played by `kind`, with the anytime search's `settings`: its
/// steps.csv and its games' values.
fn played(scenario: &Scenario, kind: SolverKind, settings: Anytime, candidates: usize) -> (Vec<u8>, Vec<u64>) {
    let scenario = Scenario { solver: kind, anytime: settings, candidates, ..scenario.clone() };
    let run = rolling::simulate(&scenario, kind.build().as_ref(), &mut []).unwrap();
    let mut steps = Vec::new();
    report::write_steps_csv(&mut steps, &scenario, &run).unwrap();
    let values = run.games.iter().map(|g| g.bracket.map_or(g.value, |b| b.lower).to_bits()).collect();
    (steps, values)
}

#[test]
fn gap_zero_without_limits_is_the_exact_solver() {
    let mut checked = 0;
    for seed in 0xa2_0000..0xa2_0000 + 150 {
        let scenario = common::random_variant(seed);
        if !scenario.model.is_zero_sum() {
            continue;
        }
        checked += 1;
        let exact = played(&scenario, SolverKind::Exact, Anytime::default(), 16);
        let cap = 1 + usize::try_from(seed % 3).unwrap();
        let settings = Anytime { gap: Some(0.0), ..Anytime::default() };
        let bounded = played(&scenario, SolverKind::Bounded, settings, cap);
        assert!(
            exact == bounded,
            "seed {seed}: {}\n{}",
            String::from_utf8_lossy(&exact.0),
            String::from_utf8_lossy(&bounded.0)
        );
    }
    assert!(checked >= 50, "only {checked} zero-sum instances");
}

#[test]
fn node_limit_results_do_not_depend_on_threads() {
    let pool = |threads: usize| rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    let (one, two) = (pool(1), pool(2));
    for seed in 0xa3_0000..0xa3_0000 + 40 {
        let scenario = common::random_wide(seed);
        if !scenario.model.is_zero_sum() {
            continue;
        }
        let (model, root) = (&scenario.model, scenario.model.initial_state(&scenario.x0));
        let mut rng = StdRng::seed_from_u64(seed);
        let settings = Anytime { node_limit: Some(rng.random_range(1..=20_000)), ..Anytime::default() };
        let options = anytime(4, model.horizon, settings);
        let a = one.install(|| Bounded.solve(model, &root, options)).unwrap();
        let b = two.install(|| Bounded.solve(model, &root, options)).unwrap();
        assert_eq!(a, b, "seed {seed}: {settings:?}");
    }
}

#[test]
fn a_forced_first_step_is_a_lower_bound_and_is_played() {
    // With one candidate edge, the best strong-only first step found by the
    // deep upper bound often beats the restricted game: the attacker plays
    // it, the defender has no reply, and the game's value is at least its
    // stage payoff plus the exact value of the rest.
    let mut failures = Vec::new();
    let (mut forced, mut tried) = (0, 0);
    for seed in 0xa3_0000..0xa3_0000 + 200 {
        let scenario = common::random_variant(seed);
        let (model, root) = (&scenario.model, scenario.model.initial_state(&scenario.x0));
        if !model.is_zero_sum() || model.horizon < 2 {
            continue;
        }
        // A gap target stops the search right after the deep upper bound.
        let settings = Anytime { gap: Some(0.2), ..Anytime::default() };
        let solution = Bounded.solve(model, &root, anytime(1, 1, settings)).unwrap();
        let restricted = Model { attackable: Some(candidates(model, &root, 1)), ..model.clone() };
        let level = Exact.solve(&restricted, &root, SolveOptions::new(1)).unwrap().value;
        let v = Exact.solve(model, &root, SolveOptions::new(1)).unwrap().value;
        let tol = 1e-9 * v.abs().max(1.0);
        let first = solution.path[0];
        tried += 1;
        if solution.value > v + tol {
            failures.push(format!("seed {seed}: L = {} > V = {v}", solution.value));
        }
        if solution.value <= level + tol || !first.normal.is_empty() {
            continue;
        }
        // Any first step without normal jams is worth at least L.
        let mut next = root.clone();
        let stage = model.apply(&root, first, &mut next);
        let rest = Model { horizon: model.horizon - 1, ..model.clone() };
        let played = stage.payoff + Exact.solve(&rest, &next, SolveOptions::new(1)).unwrap().value;
        if solution.value > played + tol {
            failures.push(format!("seed {seed}: L = {}, its first step is worth {played}", solution.value));
        }
        forced +=
            usize::from(solution.value >= played - tol && solution.bracket.unwrap().stopped_by != Some(Stop::Exact));
    }
    println!("{forced} of {tried} games played a forced first step");
    assert!(forced > 0, "no game played a forced first step");
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}
