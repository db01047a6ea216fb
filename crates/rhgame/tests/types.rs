//! Games with private types (docs/MODEL.md, "Incomplete information"):
//! properties of the exact value on seeded random games, the beliefs of a
//! run, and the complete run when each player has one type.

#![allow(clippy::cast_precision_loss, clippy::float_cmp)]

use crate::common;

use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use rhgame::game::{AttackerParams, DefenderParams};
use rhgame::incomplete::{Belief, PlayerTypes, TypeOf, Types, solve_game};
use rhgame::rolling::simulate;
use rhgame::{Energy, Model, Scenario, SolverKind};

/// Small games: the public tree of a few types stays in the thousands.
const TINY: common::Limits = common::Limits { max_n: 4, max_m: 4, max_h: 2, max_steps: 5, max_tree: 2.0e3 };

const SEEDS: u64 = 40;

fn tenths(rng: &mut StdRng, lo: i64, hi: i64) -> Energy {
    Energy::parse_decimal(&format!("{}", rng.random_range(lo..=hi) as f64 / 10.0)).unwrap()
}

fn attacker_type(rng: &mut StdRng, base: AttackerParams) -> AttackerParams {
    AttackerParams { kappa: tenths(rng, 0, 30), rho: tenths(rng, 0, 20), ..base }
}

fn defender_type(rng: &mut StdRng, base: DefenderParams) -> DefenderParams {
    DefenderParams { kappa: tenths(rng, 0, 20), rho: tenths(rng, 0, 15), ..base }
}

fn listed<P: Copy>(params: &[P], priors: &[f64]) -> PlayerTypes<P> {
    PlayerTypes {
        types: params
            .iter()
            .zip(priors)
            .enumerate()
            .map(|(i, (&params, &prior))| TypeOf { name: format!("t{i}"), prior, params })
            .collect(),
        truth: 0,
        declared: true,
    }
}

fn priors(rng: &mut StdRng, count: usize) -> Vec<f64> {
    let w: Vec<f64> = (0..count).map(|_| f64::from(rng.random_range(1..=4u32))).collect();
    let total: f64 = w.iter().sum();
    w.iter().map(|v| v / total).collect()
}

/// The value of the first game of `scenario` under `types`.
fn value(scenario: &Scenario, types: &Types) -> f64 {
    let model: &Model = &scenario.model;
    let belief = types.prior();
    let e_a: Vec<Energy> =
        (0..types.attacker.len()).map(|i| types.profile_model(model, i, 0).initial_energies().0).collect();
    let e_d: Vec<Energy> =
        (0..types.defender.len()).map(|j| types.profile_model(model, 0, j).initial_energies().1).collect();
    solve_game(model, types, &belief, &scenario.x0, (&e_a, &e_d), (u64::MAX, u64::MAX)).unwrap().value
}

/// The complete game's value with the types (`i`, `j`) known.
fn known_value(scenario: &Scenario, types: &Types, i: usize, j: usize) -> f64 {
    let model = types.profile_model(&scenario.model, i, j);
    let root = model.initial_state(&scenario.x0);
    let options = rhgame::solver::SolveOptions::new(1);
    SolverKind::Exact.build().solve(&model, &root, options).unwrap().value
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-7 * a.abs().max(b.abs()).max(1.0)
}

#[test]
fn attacker_types_are_worth_at_least_the_average_of_known_types() {
    for seed in 0..SEEDS {
        let scenario = common::random_scenario(seed, TINY);
        let mut rng = StdRng::seed_from_u64(seed);
        let count = rng.random_range(2..=3);
        let params: Vec<_> = (0..count).map(|_| attacker_type(&mut rng, scenario.model.attacker)).collect();
        let p = priors(&mut rng, count);
        let types = Types { attacker: listed(&params, &p), defender: PlayerTypes::known(scenario.model.defender) };
        let v = value(&scenario, &types);
        let average: f64 = (0..count).map(|i| p[i] * known_value(&scenario, &types, i, 0)).sum();
        assert!(v >= average - 1e-7 * average.abs().max(1.0), "seed {seed}: V = {v} < {average}");
    }
}

#[test]
fn defender_types_are_worth_at_most_the_average_of_known_types() {
    for seed in 0..SEEDS {
        let scenario = common::random_scenario(seed, TINY);
        let mut rng = StdRng::seed_from_u64(seed + 1000);
        let count = rng.random_range(2..=3);
        let params: Vec<_> = (0..count).map(|_| defender_type(&mut rng, scenario.model.defender)).collect();
        let p = priors(&mut rng, count);
        let types = Types { attacker: PlayerTypes::known(scenario.model.attacker), defender: listed(&params, &p) };
        let v = value(&scenario, &types);
        let average: f64 = (0..count).map(|j| p[j] * known_value(&scenario, &types, 0, j)).sum();
        assert!(v <= average + 1e-7 * average.abs().max(1.0), "seed {seed}: V = {v} > {average}");
    }
}

#[test]
fn identical_types_give_the_complete_value() {
    for seed in 0..SEEDS {
        let scenario = common::random_scenario(seed, TINY);
        let a = scenario.model.attacker;
        let d = scenario.model.defender;
        let types = Types { attacker: listed(&[a, a], &[0.3, 0.7]), defender: listed(&[d, d, d], &[0.2, 0.3, 0.5]) };
        let v = value(&scenario, &types);
        let complete = known_value(&scenario, &types, 0, 0);
        assert!(close(v, complete), "seed {seed}: V = {v}, complete {complete}");
    }
}

#[test]
fn beliefs_stay_distributions_and_the_truth_stays_possible() {
    for seed in 0..SEEDS {
        let mut scenario = common::random_scenario(seed, TINY);
        let mut rng = StdRng::seed_from_u64(seed + 2000);
        let (na, nd) = (rng.random_range(1..=3), rng.random_range(1..=3));
        let pa: Vec<_> = (0..na).map(|_| attacker_type(&mut rng, scenario.model.attacker)).collect();
        let pd: Vec<_> = (0..nd).map(|_| defender_type(&mut rng, scenario.model.defender)).collect();
        let mut types =
            Types { attacker: listed(&pa, &priors(&mut rng, na)), defender: listed(&pd, &priors(&mut rng, nd)) };
        types.attacker.truth = rng.random_range(0..na);
        types.defender.truth = rng.random_range(0..nd);
        scenario.types = types;
        scenario.seed = seed;
        scenario.solver = SolverKind::Exact;
        let run = simulate(&scenario, SolverKind::Exact.build().as_ref(), &mut []).unwrap();
        assert_eq!(run.beliefs.len(), run.steps.len() + 1, "seed {seed}");
        for belief in &run.beliefs {
            for (p, truth) in
                [(&belief.attacker, scenario.types.attacker.truth), (&belief.defender, scenario.types.defender.truth)]
            {
                let total: f64 = p.iter().sum();
                assert!((total - 1.0).abs() < 1e-9, "seed {seed}: beliefs sum to {total}");
                assert!(p[truth] > 0.0, "seed {seed}: the true type's posterior is 0");
            }
        }
        let mut again = simulate(&scenario, SolverKind::Exact.build().as_ref(), &mut []).unwrap();
        for (g, h) in again.games.iter_mut().zip(&run.games) {
            g.seconds = h.seconds;
        }
        assert_eq!(run, again, "seed {seed}: the same seed gives the same run");
    }
}

#[test]
fn one_declared_type_each_is_the_complete_run() {
    for seed in 0..SEEDS {
        let mut scenario = common::random_scenario(seed, TINY);
        scenario.solver = SolverKind::Exact;
        let complete = simulate(&scenario, SolverKind::Exact.build().as_ref(), &mut []).unwrap();
        scenario.types = Types {
            attacker: listed(&[scenario.model.attacker], &[1.0]),
            defender: listed(&[scenario.model.defender], &[1.0]),
        };
        let typed = simulate(&scenario, SolverKind::Exact.build().as_ref(), &mut []).unwrap();
        assert_eq!(typed.steps, complete.steps, "seed {seed}");
        assert_eq!(typed.trajectory, complete.trajectory, "seed {seed}");
        let values = |run: &rhgame::rolling::Run| run.games.iter().map(|g| (g.value, g.nodes)).collect::<Vec<_>>();
        assert_eq!(values(&typed), values(&complete), "seed {seed}");
        assert!(typed.beliefs.iter().all(|b| b == &Belief { attacker: vec![1.0], defender: vec![1.0] }));
        // What the files say: every column of the complete run, the same.
        let complete_scenario = Scenario { types: Types::complete(&scenario.model), ..scenario.clone() };
        let csv = |s: &Scenario, r: &rhgame::rolling::Run| {
            let mut out = Vec::new();
            rhgame::report::write_steps_csv(&mut out, s, r).unwrap();
            String::from_utf8(out).unwrap()
        };
        let (typed_csv, complete_csv) = (csv(&scenario, &typed), csv(&complete_scenario, &complete));
        for (t, c) in typed_csv.lines().zip(complete_csv.lines()) {
            let t: Vec<&str> = t.split(',').collect();
            let c: Vec<&str> = c.split(',').collect();
            assert_eq!(&t[..c.len()], &c[..], "seed {seed}: steps.csv");
            assert_eq!(t.len(), c.len() + 2, "seed {seed}: one belief column per declared type");
        }
        let json = |s: &Scenario, r: &rhgame::rolling::Run| {
            let mut v: serde_json::Value =
                serde_json::from_str(&rhgame::report::Summary::new("x", s, r).to_json()).unwrap();
            let map = v.as_object_mut().unwrap();
            map.remove("types");
            map.remove("seed");
            map.remove("solver");
            for g in map["games"].as_array_mut().unwrap() {
                g.as_object_mut().unwrap().remove("belief");
            }
            v
        };
        assert_eq!(json(&scenario, &typed), json(&complete_scenario, &complete), "seed {seed}: summary.json");
    }
}

#[test]
fn analysis_of_a_scenario_with_types_is_that_of_the_true_types() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/private-types.toml");
    let text = std::fs::read_to_string(&path).unwrap().replace("type = \"weak\"", "type = \"strong\"");
    let scenario = Scenario::from_toml_str(&text, "types.toml").unwrap();
    let analysis = rhgame::theory::analysis::Analysis::new("types.toml", &scenario, 1_000_000).unwrap();
    let human = analysis.human();
    assert!(
        human.contains("private types: the conditions are computed for the true types (defender strong)"),
        "{human}"
    );
    assert!(human.contains("kappa_D = 3.8"), "the strong type's kappa_D: {human}");
}
