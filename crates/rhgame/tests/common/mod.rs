//! Seeded random scenarios for the cross-check and property tests.

#![allow(dead_code)]
#![allow(clippy::cast_precision_loss, clippy::cast_possible_wrap, clippy::cast_lossless, clippy::struct_field_names)]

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
        return Scenario {
            model,
            x0,
            period,
            steps: rng.random_range(1..=limits.max_steps),
            solver: SolverKind::Brute,
            cluster_window: rng.random_range(1..=10),
            cluster_tol: 1e-3,
            max_nodes: 1_000_000_000,
            max_memory: rhgame::scenario::DEFAULT_MAX_MEMORY,
            warnings: Vec::new(),
            origin: rhgame::scenario::Origin::default(),
        };
    }
}
