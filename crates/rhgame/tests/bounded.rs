//! The bounded solver: its bracket holds (L <= V <= U against the exact
//! value), its restricted game is solved as brute force solves it, and with
//! every edge a candidate it is the exact solver.

use crate::common;

use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use rhgame::solver::bounded::{Bounded, candidates};
use rhgame::solver::brute::Brute;
use rhgame::solver::exact::Exact;
use rhgame::solver::{SolveOptions, Solver};
use rhgame::{Model, Scenario, State};

/// The first game of `scenario`: its model (cut as the run would cut it
/// does not matter here: every game is a game) and root.
fn first_game(scenario: &Scenario) -> (Model, State) {
    (scenario.model.clone(), scenario.model.initial_state(&scenario.x0))
}

fn options(candidates: usize) -> SolveOptions<'static> {
    SolveOptions { candidates, ..SolveOptions::new(1) }
}

/// Checks the bracket of the game at `root` with `cap` candidates.
fn bracket_holds(seed: u64, model: &Model, root: &State, cap: usize) -> Result<(), String> {
    let exact = Exact.solve(model, root, options(cap)).map_err(|e| format!("seed {seed}: exact: {e}"))?;
    let bounded = Bounded.solve(model, root, options(cap)).map_err(|e| format!("seed {seed}: bounded: {e}"))?;
    let bracket = bounded.bracket.ok_or(format!("seed {seed}: no bracket"))?;
    let v = exact.value;
    let tol = 1e-9 * v.abs().max(1.0);
    if !(bracket.lower <= v + tol && v <= bracket.upper + tol) {
        return Err(format!(
            "seed {seed}: {cap} candidates: L = {} V = {v} U = {} (m = {})",
            bracket.lower,
            bracket.upper,
            model.m()
        ));
    }
    if bounded.value.to_bits() != bracket.lower.to_bits() {
        return Err(format!("seed {seed}: the value played is not the lower bound"));
    }
    Ok(())
}

#[test]
fn bracket_holds_on_random_zero_sum_games() {
    let mut failures = Vec::new();
    let mut checked = 0;
    for seed in 0xb0_0000..0xb0_0000 + 400 {
        let scenario = common::random_variant(seed);
        if !scenario.model.is_zero_sum() {
            continue;
        }
        let (model, root) = first_game(&scenario);
        let mut rng = StdRng::seed_from_u64(seed);
        let cap = rng.random_range(1..=model.m());
        checked += 1;
        if let Err(e) = bracket_holds(seed, &model, &root, cap) {
            failures.push(e);
        }
    }
    assert!(checked >= 300, "only {checked} zero-sum instances");
    assert!(failures.is_empty(), "{} brackets fail:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn bracket_holds_past_64_edges() {
    let mut failures = Vec::new();
    for seed in 0xb1_0000..0xb1_0000 + 30 {
        let scenario = common::random_wide(seed);
        let (model, root) = first_game(&scenario);
        let cap = [4, 8, 16][usize::try_from(seed % 3).unwrap()];
        if let Err(e) = bracket_holds(seed, &model, &root, cap) {
            failures.push(e);
        }
    }
    assert!(failures.is_empty(), "{} brackets fail:\n{}", failures.len(), failures.join("\n"));
}

/// The restricted game is a game of the rules: brute force, which
/// enumerates the rules' moves, finds the same equilibrium as the exact
/// search on it.
#[test]
fn restricted_games_agree_with_brute_force() {
    for seed in 0xb2_0000..0xb2_0000 + 300 {
        let scenario = common::random_variant(seed);
        let (model, root) = first_game(&scenario);
        let mut rng = StdRng::seed_from_u64(seed);
        let cap = rng.random_range(1..=model.m());
        let restricted = Model { attackable: Some(candidates(&model, &root, cap)), ..model.clone() };
        let h = restricted.horizon;
        let brute = Brute.solve(&restricted, &root, SolveOptions::new(h)).unwrap();
        let exact = Exact.solve(&restricted, &root, SolveOptions::new(h)).unwrap();
        assert_eq!(brute.path, exact.path, "seed {seed}");
        assert_eq!(brute.value.to_bits(), exact.value.to_bits(), "seed {seed}");
        let allowed = restricted.attackable::<rhgame::graph::EdgeSet>();
        for step in &exact.path {
            assert!((step.strong | step.normal) & !allowed == rhgame::graph::EdgeSet::from(0), "seed {seed}");
        }
    }
}

#[test]
fn every_edge_a_candidate_is_the_exact_game() {
    for seed in 0xb3_0000..0xb3_0000 + 100 {
        let scenario = common::random_variant(seed);
        if !scenario.model.is_zero_sum() {
            continue;
        }
        let (model, root) = first_game(&scenario);
        let h = model.horizon;
        let wide = SolveOptions { candidates: model.m(), ..SolveOptions::new(h) };
        let exact = Exact.solve(&model, &root, wide).unwrap();
        let bounded = Bounded.solve(&model, &root, wide).unwrap();
        assert_eq!(exact.path, bounded.path, "seed {seed}");
        let bracket = bounded.bracket.unwrap();
        assert_eq!((bracket.lower.to_bits(), bracket.upper.to_bits()), (exact.value.to_bits(), exact.value.to_bits()));
        assert!(bracket.gap() == 0.0);
    }
}

#[test]
fn candidates_follow_the_rule() {
    // A path 1-2-3-4-5-6 and a triangle 6-7-8: the path's edges are
    // bridges; with states far apart across 7-8, that edge is the first
    // far-apart candidate.
    let text = "[graph]\nn = 8\nedges = [[1,2],[2,3],[3,4],[4,5],[5,6],[6,7],[7,8],[6,8]]\nweight = 0.1\n\
                [initial]\nx = [0, 0.1, 0.2, 0.3, 0.4, 0.5, -5, 5]\n\
                [attacker]\nkappa = 1\nrho = 1\nbeta = 1\nbeta_strong = 2\n\
                [defender]\nkappa = 1\nrho = 1\nbeta = 1\n[game]\na = 1\nb = 1\nhorizon = 1\nsteps = 1\n";
    let scenario = Scenario::from_toml_str(text, "s.toml").unwrap();
    let (model, root) = first_game(&scenario);
    let edges = |cap: usize| candidates(&model, &root, cap).edges().collect::<Vec<_>>();
    assert_eq!(edges(8).len(), 8);
    // Half of 4 slots to cuts: the bridges splitting the network most
    // evenly first (4-5 splits 4 | 4; 3-4 and 5-6 split 3 | 5, the lower
    // edge first), then the largest pulls (7-8, then 6-7).
    assert_eq!(edges(4), vec![2, 3, 5, 6]);
    assert_eq!(edges(1), vec![6]);
    assert_eq!(candidates(&model, &root, 4), candidates(&model, &root, 4));
}

use rhgame::bits::Bits as _;

#[test]
fn bounded_refuses_what_it_cannot_bracket() {
    let base = "[graph]\nn = 3\nkind = \"path\"\nweight = 0.2\n[initial]\nx = [0, 1, 2]\n\
                [attacker]\nkappa = 1\nrho = 1\nbeta = 1\nbeta_strong = 2\n";
    let general = format!(
        "{base}cost_weight = 0.5\n[defender]\nkappa = 1\nrho = 1\nbeta = 1\n[game]\na = 1\nb = 1\nhorizon = 2\nsteps = 2\nsolver = \"bounded\"\n"
    );
    let e = Scenario::from_toml_str(&general, "g.toml").unwrap_err().to_string();
    assert!(e.contains("game.solver") && e.contains("general-sum"), "{e}");
    let nonuniform = format!(
        "{base}horizon = 1\n[defender]\nkappa = 1\nrho = 1\nbeta = 1\n[game]\na = 1\nb = 1\nhorizon = 2\nsteps = 2\nsolver = \"bounded\"\n"
    );
    let e = Scenario::from_toml_str(&nonuniform, "n.toml").unwrap_err().to_string();
    assert!(e.contains("game.solver") && e.contains("non-uniform"), "{e}");
}

/// The deep upper bound (the first step relaxed, the rest searched) is
/// never above the cheap relaxation of the whole game, never below the
/// value, and closes the bracket on most small random games: the first
/// step's relaxation is usually what the defender plays.
#[test]
fn deep_upper_bound_tightens_the_cheap_one() {
    let (mut checked, mut tighter, mut closed) = (0, 0, 0);
    let mut failures = Vec::new();
    for seed in 0xd0_0000..0xd0_0000 + 200 {
        let scenario = common::random_variant(seed);
        if !scenario.model.is_zero_sum() || scenario.model.horizon < 2 {
            continue;
        }
        let (model, root) = first_game(&scenario);
        let Some(cheap) = model.game_upper_bound(&root) else { continue };
        let cap = 1.max(model.m() / 2);
        let (Ok(exact), Ok(bounded)) =
            (Exact.solve(&model, &root, options(cap)), Bounded.solve(&model, &root, options(cap)))
        else {
            continue;
        };
        let bracket = bounded.bracket.expect("a bracket");
        let v = exact.value;
        let tol = 1e-9 * v.abs().max(1.0);
        checked += 1;
        if bracket.upper > cheap + tol || bracket.upper < v - tol {
            failures.push(format!("seed {seed}: V = {v} U = {} cheap = {cheap}", bracket.upper));
        }
        tighter += usize::from(bracket.upper < cheap - tol);
        closed += usize::from(bracket.upper <= v + 1e-6 * v.abs().max(1.0));
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(checked >= 50, "only {checked} games with two or more steps");
    assert!(tighter * 2 >= checked, "the deep bound is tighter on only {tighter} of {checked} games");
    assert!(closed * 2 >= checked, "the deep bound closes the bracket on only {closed} of {checked} games");
}

/// A monitor shows the bounded solver's bracket: after a solve, the one
/// the solution reports, which an exact solve leaves as it was.
#[test]
fn monitor_shows_the_bracket() {
    let monitor = rhgame::solver::Monitor::new();
    assert_eq!(monitor.bracket(), None);
    let mut shown = 0;
    for seed in 0xe0_0000..0xe0_0000 + 40 {
        let scenario = common::random_variant(seed);
        if !scenario.model.is_zero_sum() {
            continue;
        }
        let (model, root) = first_game(&scenario);
        let options = SolveOptions { monitor: Some(&monitor), ..options(1.max(model.m() / 2)) };
        let Ok(solution) = Bounded.solve(&model, &root, options) else { continue };
        let bracket = solution.bracket.expect("a bracket");
        assert_eq!(monitor.bracket(), Some((bracket.lower, bracket.upper)), "seed {seed}");
        shown += 1;
        let Ok(_) = Exact.solve(&model, &root, options) else { continue };
        assert_eq!(
            monitor.bracket(),
            Some((bracket.lower, bracket.upper)),
            "seed {seed}: the exact solver leaves it as it was"
        );
    }
    assert!(shown >= 10, "only {shown} games");
}
