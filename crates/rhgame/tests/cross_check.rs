//! Every solver against brute force, action for action, on seeded random
//! games (minimax-rs style), under the default reading and under random
//! readings of the model. A failure prints the seed to replay it:
//! `RHGAME_SEED=<seed> cargo test --release --test integration cross_check::NAME`.

use crate::common;

use rhgame::{Scenario, SolverKind, rolling};

fn compare(seed: u64, scenario: &Scenario) -> Result<(), String> {
    let brute = rolling::simulate(scenario, SolverKind::Brute.build().as_ref(), &mut []).map_err(|e| e.to_string())?;
    let exact = rolling::simulate(scenario, SolverKind::Exact.build().as_ref(), &mut []).map_err(|e| e.to_string())?;
    for (b, e) in brute.steps.iter().zip(&exact.steps) {
        if b != e {
            return Err(format!(
                "seed {seed}: step {} differs\n brute: {b:?}\n exact: {e:?}\n scenario: {scenario:?}",
                b.k
            ));
        }
    }
    for (b, e) in brute.games.iter().zip(&exact.games) {
        if b.value.to_bits() != e.value.to_bits() {
            return Err(format!("seed {seed}: game {} value brute {} exact {}", b.index, b.value, e.value));
        }
    }
    if brute.trajectory != exact.trajectory || brute.clusters != exact.clusters {
        return Err(format!("seed {seed}: trajectories or clusters differ"));
    }
    Ok(())
}

/// Compares the solvers on `RHGAME_CROSS_CHECK_CASES` (default 2000) seeds
/// from `first`, or on `RHGAME_SEED` alone.
fn cross_check(first: u64, draw: impl Fn(u64) -> Scenario) {
    let count: u64 = std::env::var("RHGAME_CROSS_CHECK_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(2000);
    let seeds: Vec<u64> = match std::env::var("RHGAME_SEED").ok().and_then(|v| v.parse().ok()) {
        Some(seed) => vec![seed],
        None => (0..count).map(|i| first + i).collect(),
    };
    let mut failures = Vec::new();
    for &seed in &seeds {
        if let Err(e) = compare(seed, &draw(seed)) {
            failures.push(e);
        }
    }
    assert!(failures.is_empty(), "{} of {} seeds disagree:\n{}", failures.len(), seeds.len(), failures.join("\n"));
}

#[test]
fn exact_equals_brute_on_random_games() {
    cross_check(0x5eed_0000, |seed| common::random_scenario(seed, common::SMALL));
}

/// Every reading of the model (`[model]` keys, weights schemes), drawn at
/// random: brute force is the specification of each.
#[test]
fn exact_equals_brute_on_random_model_variants() {
    cross_check(0x7a71_0000, common::random_variant);
}

/// General-sum games: each player maximises its own utility; the fast
/// search must make the choices of plain backward induction.
#[test]
fn exact_equals_brute_on_random_general_sum_games() {
    cross_check(0x6e5e_0000, common::random_general);
}

/// Non-uniform horizons and periods (docs/MODEL.md, "Game forms"), zero-sum
/// and general-sum.
#[test]
fn exact_equals_brute_on_random_nonuniform_games() {
    cross_check(0x40f0_0000, common::random_nonuniform);
}

/// Networks past 64 edges and 65 agents, where edge sets are wider than one
/// machine word: `RHGAME_WIDE_CASES` (default 60) seeds.
#[test]
fn exact_equals_brute_on_networks_past_64_edges() {
    let count: u64 = std::env::var("RHGAME_WIDE_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(60);
    let mut failures = Vec::new();
    for seed in (0..count).map(|i| 0x71de_0000 + i) {
        let scenario = common::random_wide(seed);
        assert!(scenario.model.graph.m() > 64);
        if let Err(e) = compare(seed, &scenario) {
            failures.push(e);
        }
    }
    assert!(failures.is_empty(), "{} disagree:\n{}", failures.len(), failures.join("\n"));
}
