//! The bounded solver's anytime search (docs/MODEL.md, "The bounded
//! solver"): its bracket holds against the exact value whatever stopped
//! it, it tightens as the node limit grows, with `gap = 0` and no limits it
//! is the exact solver, and a node limit gives the same result on any
//! number of threads.

mod common;

use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use rhgame::solver::bounded::Bounded;
use rhgame::solver::exact::Exact;
use rhgame::solver::{Anytime, SolveOptions, Solver, Stop};
use rhgame::{Scenario, SolverKind, report, rolling};

fn anytime(candidates: usize, path_steps: usize, anytime: Anytime) -> SolveOptions<'static> {
    SolveOptions { candidates, anytime, ..SolveOptions::new(path_steps) }
}

#[test]
fn bracket_holds_whatever_stopped_the_search() {
    let mut failures = Vec::new();
    let mut stops = std::collections::BTreeMap::new();
    for seed in 0xa0_0000..0xa0_0000 + 300 {
        let scenario = common::random_variant(seed);
        if !scenario.model.is_zero_sum() {
            continue;
        }
        let (model, root) = (&scenario.model, scenario.model.initial_state(&scenario.x0));
        let mut rng = StdRng::seed_from_u64(seed);
        let cap = rng.random_range(1..=model.m().div_ceil(2));
        let settings = match seed % 3 {
            0 => Anytime { gap: Some(rng.random_range(0.0..0.9)), ..Anytime::default() },
            1 => Anytime { node_limit: Some(rng.random_range(1..=2000)), ..Anytime::default() },
            _ => Anytime { gap: Some(0.0), node_limit: Some(rng.random_range(1..=500)), ..Anytime::default() },
        };
        let v = Exact.solve(model, &root, SolveOptions::new(1)).unwrap().value;
        let solution = Bounded.solve(model, &root, anytime(cap, 1, settings)).unwrap();
        let bracket = solution.bracket.unwrap();
        let stop = bracket.stopped_by.unwrap();
        *stops.entry(stop.as_str()).or_insert(0) += 1;
        let tol = 1e-9 * v.abs().max(1.0);
        if !(bracket.lower <= v + tol && v <= bracket.upper + tol)
            || solution.value.to_bits() != bracket.lower.to_bits()
        {
            failures.push(format!("seed {seed}: {settings:?}: L = {} V = {v} U = {}", bracket.lower, bracket.upper));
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
