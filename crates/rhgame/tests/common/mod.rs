//! Seeded random scenarios for the cross-check and property tests.

#![allow(dead_code)]
#![allow(
    clippy::cast_precision_loss,
    clippy::cast_possible_wrap,
    clippy::cast_lossless,
    clippy::struct_field_names,
    clippy::float_cmp
)]

use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use rhgame::game::{AttackerParams, DefenderParams};
use rhgame::payoff::ZLaplacian;
use rhgame::solver::estimate;
use rhgame::{Energy, Graph, Model, Scenario, SolverKind, State};

/// Limits of the random instances.
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    pub max_n: usize,
    pub max_m: usize,
    pub max_h: usize,
    pub max_steps: usize,
    /// Instances whose brute-force tree (first game) exceeds this are redrawn.
    pub max_tree: f64,
}

pub const SMALL: Limits = Limits { max_n: 5, max_m: 7, max_h: 3, max_steps: 6, max_tree: 3.0e4 };

fn decimal(rng: &mut StdRng, lo_tenths: i64, hi_tenths: i64) -> Energy {
    Energy::parse_decimal(&format!("{}", rng.random_range(lo_tenths..=hi_tenths) as f64 / 10.0)).unwrap()
}

fn random_graph(rng: &mut StdRng, n: usize, max_m: usize) -> Graph {
    let mut edges: Vec<(usize, usize)> = (1..n).map(|v| (rng.random_range(0..v), v)).collect();
    let all: Vec<(usize, usize)> = (0..n).flat_map(|i| (i + 1..n).map(move |j| (i, j))).collect();
    let max_m = max_m.min(all.len());
    let target = rng.random_range(edges.len()..=max_m.max(edges.len()));
    while edges.len() < target {
        let e = all[rng.random_range(0..all.len())];
        if !edges.contains(&e) {
            edges.push(e);
        }
    }
    // Shuffle edge order so that bit order is not the construction order.
    for i in (1..edges.len()).rev() {
        let j = rng.random_range(0..=i);
        edges.swap(i, j);
    }
    let mut degree = vec![0usize; n];
    for &(i, j) in &edges {
        degree[i] += 1;
        degree[j] += 1;
    }
    let weights: Vec<f64> = edges
        .iter()
        .map(|&(i, j)| {
            let cap = 0.99 / degree[i].max(degree[j]) as f64;
            (rng.random_range(1..=99) as f64 / 100.0 * cap * 1000.0).round() / 1000.0 + 0.001
        })
        .collect();
    Graph::new(n, &edges, &weights).expect("random graph is valid")
}

/// A random scenario from `seed`, small enough for brute force.
pub fn random_scenario(seed: u64, limits: Limits) -> Scenario {
    let mut rng = StdRng::seed_from_u64(seed);
    loop {
        let n = rng.random_range(2..=limits.max_n);
        let graph = random_graph(&mut rng, n, limits.max_m);
        let horizon = rng.random_range(1..=limits.max_h);
        let period = rng.random_range(1..=horizon);
        let beta = decimal(&mut rng, 5, 10);
        let beta_strong = beta + decimal(&mut rng, 0, 10);
        let model = Model {
            graph,
            a: rng.random_range(0..=100) as f64 / 100.0,
            b: rng.random_range(0..=100) as f64 / 100.0,
            horizon,
            z_laplacian: if rng.random_bool(0.5) { ZLaplacian::Complete } else { ZLaplacian::Graph },
            attacker: AttackerParams {
                kappa: decimal(&mut rng, 0, 40),
                rho: decimal(&mut rng, 1, 25),
                beta,
                beta_strong,
            },
            defender: DefenderParams {
                kappa: decimal(&mut rng, 0, 30),
                rho: decimal(&mut rng, 1, 20),
                beta: decimal(&mut rng, 5, 15),
            },
            reading: rhgame::game::Reading::default(),
            general: None,
            attackable: None,
        };
        let x0: Vec<f64> = (0..n).map(|_| (rng.random_range(-1000..=1000) as f64) / 1000.0).collect();
        let root = State { x: x0.clone(), e_a: model.attacker.kappa, e_d: model.defender.kappa };
        // Later games have more energy; bound by the richest first game.
        let richest = State {
            x: x0.clone(),
            e_a: model.attacker.kappa + model.attacker.rho.saturating_mul(limits.max_steps as u64),
            e_d: model.defender.kappa + model.defender.rho.saturating_mul(limits.max_steps as u64),
        };
        if estimate::brute_tree_size(&model, &root) > limits.max_tree
            || estimate::brute_tree_size(&model, &richest) > limits.max_tree * 20.0
        {
            continue;
        }
        let types = rhgame::incomplete::Types::complete(&model);
        return Scenario {
            types,
            model,
            x0,
            period,
            timing: rhgame::game::Timing::uniform(horizon, period),
            steps: rng.random_range(1..=limits.max_steps),
            solver: SolverKind::Brute,
            candidates: rhgame::solver::bounded::DEFAULT_CANDIDATES,
            anytime: rhgame::solver::Anytime::default(),
            cluster_window: rng.random_range(1..=10),
            cluster_tol: 1e-3,
            max_nodes: 1_000_000_000,
            max_memory: rhgame::scenario::DEFAULT_MAX_MEMORY,
            seed: 0,
            warnings: Vec::new(),
            origin: rhgame::scenario::Origin::default(),
        };
    }
}

/// A random scenario from `seed` under a random reading of the model
/// (every `[model]` option and weights scheme), small enough for brute
/// force.
pub fn random_variant(seed: u64) -> Scenario {
    use rhgame::game::{GroupIndex, LastGame, Reading, Supply, Ties, ZState};
    fn pick<T: Copy>(rng: &mut StdRng, options: &[(&str, T)]) -> T {
        options[rng.random_range(0..options.len())].1
    }
    let mut scenario = random_scenario(seed, SMALL);
    let mut rng = StdRng::seed_from_u64(seed ^ 0x7a71_a7e5);
    scenario.model.reading = Reading {
        supply: pick(&mut rng, Supply::OPTIONS),
        attacker_ties: pick(&mut rng, Ties::OPTIONS),
        defender_ties: pick(&mut rng, Ties::OPTIONS),
        z_state: pick(&mut rng, ZState::OPTIONS),
        index: pick(&mut rng, GroupIndex::OPTIONS),
        last_game: pick(&mut rng, LastGame::OPTIONS),
        tie_tolerance: [1e-9, 0.0, 1e-6][rng.random_range(0..3)],
    };
    let scale = [1.0, 0.8, 0.5][rng.random_range(0..3)];
    let degree = scenario.model.graph.degrees();
    let graph = &scenario.model.graph;
    scenario.model.graph = match rng.random_range(0..3) {
        0 => graph.clone(),
        1 => graph
            .reweighted(|i, j| {
                let w = scale / (1 + degree[i].max(degree[j])) as f64;
                (w, w)
            })
            .expect("metropolis weights are valid"),
        _ => graph
            .reweighted(|i, j| (scale / (1 + degree[i]) as f64, scale / (1 + degree[j]) as f64))
            .expect("out-degree weights are valid"),
    };
    scenario
}

/// A random general-sum scenario from `seed`: a random reading as in
/// [`random_variant`], and the players' own utility weights.
pub fn random_general(seed: u64) -> Scenario {
    use rhgame::game::{GeneralSum, Utility};
    let mut scenario = random_variant(seed);
    let mut rng = StdRng::seed_from_u64(seed ^ 0x9e4e_7a15);
    let model = &mut scenario.model;
    let weights = [0.0, 0.1, 0.5, 1.0];
    let defender = Utility {
        a: [model.a, 0.0, 0.3, 1.0][rng.random_range(0..4)],
        b: [model.b, 0.0, 0.2, 1.0][rng.random_range(0..4)],
        cost_weight: weights[rng.random_range(0..4)],
    };
    let attacker_cost_weight = weights[rng.random_range(0..4)];
    let zero_sum =
        defender.a == model.a && defender.b == model.b && defender.cost_weight == 0.0 && attacker_cost_weight == 0.0;
    model.general =
        Some(GeneralSum { attacker_cost_weight: if zero_sum { 0.25 } else { attacker_cost_weight }, defender });
    scenario
}

/// A random non-uniform game from `seed`: each player its own horizon and
/// period (not both equal), a random reading, and half the time
/// general-sum utilities.
pub fn random_nonuniform(seed: u64) -> Scenario {
    use rhgame::game::{Clock, Timing};
    let mut rng = StdRng::seed_from_u64(seed ^ 0x40f0_12a5);
    // A draw with h >= 2, so that the players' horizons (at most h, which
    // keeps the trees small enough for brute force) can differ.
    let mut draw = seed;
    let mut scenario = loop {
        let s = if draw % 2 == 0 { random_variant(draw) } else { random_general(draw) };
        if s.model.horizon >= 2 {
            break s;
        }
        draw = draw.wrapping_mul(0x9e37_79b9_7f4a_7c15).wrapping_add(1);
    };
    let h = scenario.model.horizon;
    loop {
        let mut clock = || {
            let horizon = rng.random_range(1..=h);
            Clock { horizon, period: rng.random_range(1..=horizon) }
        };
        let timing = Timing { attacker: clock(), defender: clock() };
        if !timing.is_uniform() {
            scenario.timing = timing;
            scenario.model.horizon = timing.attacker.horizon.max(timing.defender.horizon);
            return scenario;
        }
    }
}

/// A random scenario from `seed` on a network of 65 to 140 edges (edge sets
/// wider than 64 bits), budgets small enough for brute force: at most a
/// couple of jams and one recovery a step.
pub fn random_wide(seed: u64) -> Scenario {
    let mut rng = StdRng::seed_from_u64(seed ^ 0x3d1d_e5e7);
    loop {
        let n = rng.random_range(14..=40);
        let max_m = (n * (n - 1) / 2).min(140);
        if max_m < 65 {
            continue;
        }
        let mut graph = random_graph(&mut rng, n, max_m);
        if graph.m() < 65 {
            continue;
        }
        // Weights small enough for every agent of a dense graph.
        let degree = graph.degrees();
        graph = graph
            .reweighted(|i, j| {
                let w = 0.9 / (1 + degree[i].max(degree[j])) as f64;
                (w, w)
            })
            .expect("metropolis-like weights are valid");
        let mut scenario = random_variant(seed);
        // The edge-connectivity index costs a max-flow per position: the
        // small-graph cross-checks cover it.
        if scenario.model.reading.index == rhgame::game::GroupIndex::Connectivity {
            scenario.model.reading.index = rhgame::game::GroupIndex::GroupsSquared;
        }
        let horizon = rng.random_range(1..=2);
        scenario.model.graph = graph;
        scenario.model.horizon = horizon;
        scenario.period = 1;
        scenario.timing = rhgame::game::Timing::uniform(horizon, 1);
        scenario.model.reading.last_game = rhgame::game::LastGame::Full;
        scenario.steps = rng.random_range(1..=2);
        scenario.x0 = (0..n).map(|_| (rng.random_range(-1000..=1000) as f64) / 1000.0).collect();
        scenario.model.attacker = AttackerParams {
            kappa: decimal(&mut rng, 5, 12),
            rho: decimal(&mut rng, 5, 12),
            beta: Energy::from_int(1),
            beta_strong: decimal(&mut rng, 10, 20),
        };
        scenario.model.defender = DefenderParams {
            kappa: decimal(&mut rng, 0, 12),
            rho: decimal(&mut rng, 0, 12),
            beta: Energy::from_int(1),
        };
        let root = scenario.model.initial_state(&scenario.x0);
        if estimate::brute_tree_size(&scenario.model, &root) > 3.0e5 {
            continue;
        }
        return scenario;
    }
}
