//! The theory module (Secs. 5-7) against independent computations and
//! against runs: lambda and Theta against brute force over edge subsets,
//! lem6's closed form against Theta, the most connected graphs, properties
//! that hold by the paper's proofs, and the hunt for counterexamples.
//! A failure prints its seed; `RHGAME_SEED=<seed>` replays one case.

#![allow(clippy::cast_precision_loss, clippy::cast_possible_truncation, clippy::cast_sign_loss)]

mod common;

use std::ops::ControlFlow;
use std::path::{Path, PathBuf};

use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use rhgame::energy::Energy;
use rhgame::graph::{Groups, families, full_set};
use rhgame::payoff::ZLaplacian;
use rhgame::theory::analysis::{Analysis, lem6_bound};
use rhgame::theory::{self, DEFAULT_THETA_BUDGET, check, hunt};
use rhgame::{Scenario, SolverKind, rolling};

fn seeds(count: u64, base: u64) -> Vec<u64> {
    match std::env::var("RHGAME_SEED").ok().and_then(|v| v.parse().ok()) {
        Some(seed) => vec![seed],
        None => (0..count).map(|i| base + i).collect(),
    }
}

/// A random graph on `n` agents: a random tree (when `connected`) plus
/// random extra edges, at most `max_m` in all, in shuffled order.
fn random_edges(rng: &mut StdRng, n: usize, max_m: usize, connected: bool) -> Vec<(usize, usize)> {
    let all: Vec<(usize, usize)> = (0..n).flat_map(|i| (i + 1..n).map(move |j| (i, j))).collect();
    let mut edges: Vec<(usize, usize)> =
        if connected { (1..n).map(|v| (rng.random_range(0..v), v)).collect() } else { Vec::new() };
    let target = rng.random_range(edges.len()..=max_m.min(all.len()).max(edges.len()));
    while edges.len() < target {
        let e = all[rng.random_range(0..all.len())];
        if !edges.contains(&e) {
            edges.push(e);
        }
    }
    for i in (1..edges.len()).rev() {
        edges.swap(i, rng.random_range(0..=i));
    }
    edges
}

/// Theta_j (j = 1..m) and lambda by listing every subset of removed edges.
fn brute_force(n: usize, edges: &[(usize, usize)]) -> (Vec<usize>, usize) {
    let m = edges.len();
    let mut theta = vec![0; m + 1];
    let mut lambda = usize::MAX;
    for removed in 0..=full_set(m) {
        let j = removed.count_ones() as usize;
        let comps = Groups::of(n, edges, full_set(m) & !removed).count();
        theta[j] = theta[j].max(comps);
        if comps > 1 {
            lambda = lambda.min(j);
        }
    }
    (theta[1..].to_vec(), if lambda == usize::MAX { 0 } else { lambda })
}

#[test]
fn lambda_and_theta_match_brute_force_on_random_graphs() {
    let mut failures = Vec::new();
    for seed in seeds(400, 0x7e7a_0000) {
        let mut rng = StdRng::seed_from_u64(seed);
        let n = rng.random_range(2..=8);
        let connected = rng.random_bool(0.9);
        let edges = random_edges(&mut rng, n, 15, connected);
        let (theta, lambda) = brute_force(n, &edges);
        let got = theory::theta_of(n, &edges, DEFAULT_THETA_BUDGET).unwrap().values;
        let got_lambda = theory::edge_connectivity_of(n, &edges);
        if got != theta || (connected && got_lambda != lambda) {
            failures.push(format!(
                "seed {seed}: n = {n}, edges {edges:?}: Theta {got:?} vs brute {theta:?}, lambda {got_lambda} vs {lambda}"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn theta_of_the_paper_gap_example() {
    // The graph after lem3.5 (Fig. `difhorb`): bridge 1-2, triangle 2-3-4.
    let edges = [(0, 1), (1, 2), (1, 3), (2, 3)];
    assert_eq!(theory::theta_of(4, &edges, DEFAULT_THETA_BUDGET).unwrap().values, vec![2, 2, 3, 4]);
    assert_eq!(brute_force(4, &edges), (vec![2, 2, 3, 4], 1));
    assert_eq!(theory::edge_connectivity_of(4, &edges), 1);
}

#[test]
fn theta_and_lambda_agree_on_larger_graphs() {
    // lambda is the first j with Theta_j >= 2, on graphs too big for brute force.
    for seed in seeds(40, 0x7e7b_0000) {
        let mut rng = StdRng::seed_from_u64(seed);
        let n = rng.random_range(9..=20);
        let edges = random_edges(&mut rng, n, 40, true);
        let theta = theory::theta_of(n, &edges, DEFAULT_THETA_BUDGET).unwrap().values;
        let lambda = theory::edge_connectivity_of(n, &edges);
        let first = theta.iter().position(|&t| t >= 2).map_or(0, |p| p + 1);
        assert_eq!(first, lambda, "seed {seed}: n = {n}, edges {edges:?}, Theta {theta:?}");
        assert!(theta.windows(2).all(|w| w[0] <= w[1] && w[1] <= w[0] + 1), "seed {seed}: {theta:?}");
        assert_eq!(theta.last(), Some(&n), "seed {seed}");
    }
}

#[test]
fn lem6_equals_theta_on_complete_graphs() {
    let beta_strong = Energy::parse_decimal("0.7").unwrap();
    for n in 2..=8 {
        let edges = families::complete(n);
        let th = theory::theta_of(n, &edges, DEFAULT_THETA_BUDGET).unwrap();
        for ratio in 0..=edges.len() + 1 {
            // rho_A / beta_strong just at `ratio`, and just below it.
            let at = beta_strong.saturating_mul(ratio as u64);
            let below = at - Energy::from_raw(1);
            for rho in [at, below] {
                if rho.is_negative() {
                    continue;
                }
                let index = (rho.raw() / beta_strong.raw()) as usize;
                assert_eq!(lem6_bound(n, rho, beta_strong).unwrap(), th.at(index), "K_{n}, rho_A = {rho}");
            }
        }
    }
}

#[test]
fn max_connectivity_reaches_the_most_edge_connectivity() {
    for n in 2..=12 {
        for m in n - 1..=n * (n - 1) / 2 {
            let edges = families::max_connectivity(n, m).unwrap();
            assert_eq!(edges.len(), m, "n = {n}, m = {m}");
            let lambda = theory::edge_connectivity_of(n, &edges);
            assert_eq!(lambda, 2 * m / n, "n = {n}, m = {m}: {edges:?}");
            let mut sorted = edges.clone();
            sorted.sort_unstable();
            sorted.dedup();
            assert_eq!(sorted.len(), m, "n = {n}, m = {m}: repeated edges");
        }
    }
}

/// Initial states spread at least 0.1 apart, so that keeping any edge
/// changes z by far more than the tie tolerance.
fn distinct_states(rng: &mut StdRng, n: usize) -> Vec<f64> {
    let mut x: Vec<f64> = Vec::new();
    while x.len() < n {
        let v = f64::from(rng.random_range(-20..=20_i32)) / 10.0;
        if x.iter().all(|&w| (w - v).abs() >= 0.1) {
            x.push(v);
        }
    }
    x
}

#[test]
fn rich_attacker_separates_every_agent_lem3_5() {
    // rho_A / beta_strong >= m (and kappa_A >= rho_A, the paper's assumption),
    // z with the complete Laplacian, a > 0: every edge is strongly attacked
    // at every step and all n agents stay apart. kappa_D >= beta_D so that
    // the defender could always recover a normal attack: a normal attack is
    // then strictly worse than a strong one, never a tie.
    // A rich attacker can afford every attack (4^m moves a step): small trees.
    let limits = common::Limits { max_m: 5, max_h: 2, max_steps: 4, ..common::SMALL };
    for seed in seeds(100, 0x35_0000) {
        let mut s = common::random_scenario(seed, limits);
        let mut rng = StdRng::seed_from_u64(seed ^ 0x35);
        let m = s.model.m() as u64;
        let att = &mut s.model.attacker;
        att.rho = att.beta_strong.saturating_mul(m)
            + Energy::from_raw(i128::from(rng.random_range(0..3_i32)) * 10i128.pow(17));
        att.kappa = att.rho + Energy::from_raw(i128::from(rng.random_range(0..3_i32)) * 10i128.pow(17));
        s.model.defender.kappa = s.model.defender.kappa.max(s.model.defender.beta);
        s.model.z_laplacian = ZLaplacian::Complete;
        s.model.a = s.model.a.max(0.1);
        s.x0 = distinct_states(&mut rng, s.model.graph.n());
        s.solver = SolverKind::Exact;
        let run = rolling::simulate(&s, s.solver.build().as_ref(), &mut []).unwrap();
        let all = s.model.graph.all_edges();
        for step in &run.steps {
            assert_eq!(step.actions.strong, all, "seed {seed}: step {} is not all-strong: {step:?}", step.k);
        }
        assert_eq!(run.clusters.by_links.len(), s.model.graph.n(), "seed {seed}");
        assert_eq!(run.trajectory.last(), Some(&s.x0), "seed {seed}: the states moved");
    }
}

#[test]
fn attacker_that_can_never_afford_an_attack_attacks_nothing() {
    // e_A[k] <= kappa_A + rho_A k; with kappa_A + rho_A (K - 1) < beta (the
    // cheapest attack, beta < beta_strong) no attack is affordable at any
    // step k = 0..K-1, so nothing is attacked and nothing recovered.
    for seed in seeds(150, 0x0a_0000) {
        let mut s = common::random_scenario(seed, common::SMALL);
        let mut rng = StdRng::seed_from_u64(seed ^ 0x0a);
        let k = s.steps as u64;
        let att = &mut s.model.attacker;
        let cheapest = att.beta.min(att.beta_strong);
        // rho_A (K - 1) < beta / 2, kappa_A < beta / 2: chosen in raw units.
        let half = cheapest.raw() / 2;
        att.rho = Energy::from_raw(rng.random_range(0..=half / i128::from(k.max(1)).max(1)));
        att.kappa = Energy::from_raw(rng.random_range(0..half));
        let most = att.kappa + att.rho.saturating_mul(k.saturating_sub(1));
        assert!(most < cheapest, "seed {seed}: the construction");
        let run = rolling::simulate(&s, s.solver.build().as_ref(), &mut []).unwrap();
        for step in &run.steps {
            assert_eq!((step.actions.strong, step.actions.normal, step.actions.recovered), (0, 0, 0), "seed {seed}");
        }
        assert!(run.clusters.consensus(), "seed {seed}: G^D = G at every step");
    }
}

#[test]
fn disconnected_steps_are_paid_for_lem3_4() {
    // The energy argument of lem3.4's proof, over a finite run: every step
    // with G^D_k disconnected removes at least lambda edges at a cost of at
    // least lambda min(beta, beta_strong), and the attacker never spends
    // more than kappa_A + rho_A K. A step's groups never exceed Theta of the
    // number of edges it removed.
    for seed in seeds(200, 0x34_0000) {
        let s = common::random_scenario(seed, common::SMALL);
        let run = rolling::simulate(&s, SolverKind::Exact.build().as_ref(), &mut []).unwrap();
        let graph = &s.model.graph;
        let lambda = theory::edge_connectivity(graph) as u64;
        let th = theory::theta(graph, DEFAULT_THETA_BUDGET).unwrap();
        let att = &s.model.attacker;
        let cheapest = att.beta.min(att.beta_strong);
        let disconnected = run.steps.iter().filter(|st| st.outcome.groups > 1).count() as u64;
        let ever = att.kappa + att.rho.saturating_mul(run.steps.len() as u64);
        assert!(
            cheapest.saturating_mul(lambda * disconnected) <= ever,
            "seed {seed}: {disconnected} disconnected steps"
        );
        for st in &run.steps {
            let removed = st.actions.removed().count_ones() as usize;
            assert!(st.outcome.groups <= th.at(removed), "seed {seed}: step {}", st.k);
        }
    }
}

fn examples_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

/// The shipped counterexamples: each file says `# contradicts: LABEL`.
fn counterexamples() -> Vec<(PathBuf, String)> {
    let dir = examples_dir().join("counterexamples");
    let mut out = Vec::new();
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let text = std::fs::read_to_string(&path).unwrap();
            let label = text
                .lines()
                .find_map(|l| l.strip_prefix("# contradicts: "))
                .unwrap_or_else(|| panic!("{} lacks a `# contradicts: LABEL` line", path.display()))
                .trim()
                .to_string();
            out.push((path, label));
        }
    }
    out.sort();
    out
}

#[test]
fn shipped_counterexamples_still_contradict_their_claim() {
    let found = counterexamples();
    assert!(!found.is_empty(), "examples/counterexamples/ is empty");
    for (path, label) in found {
        let text = std::fs::read_to_string(&path).unwrap();
        let (_, contradictions) = hunt::run_case(&text, &path.display().to_string()).unwrap();
        assert!(
            contradictions.iter().any(|i| i.label == label),
            "{} no longer contradicts {label}: {contradictions:?}",
            path.display()
        );
    }
}

#[test]
fn a_small_hunt_is_reproducible() {
    // A fixed budget from a fixed seed: whatever it finds must be found
    // again from the scenario text alone (the file a user would get).
    let config = hunt::HuntConfig { cases: 25, seed: 20_240_601 };
    let summary = hunt::hunt(config, &mut |_, _| ControlFlow::Continue(()));
    assert_eq!(summary.cases + summary.skipped, 25);
    for f in &summary.findings {
        assert_eq!(hunt::case_seed(config.seed, f.case), f.case_seed, "case {}", f.case);
        assert_eq!(hunt::case_toml(f.case_seed), f.toml, "case {}", f.case);
        let annotated = f.annotated_toml(config.seed);
        let (_, again) = hunt::run_case(&annotated, "again.toml").unwrap();
        assert!(again.iter().any(|i| i.label == f.label && *i == f.item), "case {}: {again:?}", f.case);
    }
    assert_eq!(hunt::hunt(config, &mut |_, _| ControlFlow::Continue(())), summary, "same seed, same hunt");
}

#[test]
fn a_hunt_stops_where_its_observer_says() {
    let config = hunt::HuntConfig { cases: 25, seed: 20_240_601 };
    let mut seen = Vec::new();
    let summary = hunt::hunt(config, &mut |case, _| {
        seen.push(case);
        if case == 2 { ControlFlow::Break(()) } else { ControlFlow::Continue(()) }
    });
    assert_eq!(seen, [0, 1, 2]);
    assert_eq!(summary.cases + summary.skipped, 3);
}

#[test]
fn analysis_of_the_gap_example() {
    let path = examples_dir().join("gap.toml");
    let s = Scenario::load(&path).unwrap();
    let mut a = Analysis::new("gap.toml", &s, DEFAULT_THETA_BUDGET).unwrap();
    assert_eq!((a.n, a.m, a.lambda, a.group_index), (4, 4, 1, 0));
    assert_eq!(a.theta, vec![2, 2, 3, 4]);
    let holds = |a: &Analysis, l: &str| a.condition(l).unwrap().holds;
    assert_eq!(holds(&a, "lem3.4"), Some(true)); // floor(1.4 / 0.5) = 2 >= 1
    assert_eq!(holds(&a, "lem3"), Some(true)); // 1.4 >= 1
    assert_eq!(holds(&a, "lem3.5"), Some(false)); // 1.4 < 4
    assert_eq!(holds(&a, "lem3.2"), None); // h = 2, not complete
    assert_eq!((a.cluster_bound.index, a.cluster_bound.bound, a.cluster_bound.graph_free_bound), (1, 2, 2));
    assert_eq!(a.recovery_interval.steps, Some(2)); // ceil((8 - 4) / 4 + 1)
    let run = rolling::simulate(&s, s.solver.build().as_ref(), &mut []).unwrap();
    check::attach(&mut a, &s, &run);
    assert!(a.check.iter().all(|i| i.agrees != Some(false)), "{:?}", a.check);
    let json: Analysis = serde_json::from_str(&a.to_json()).unwrap();
    assert_eq!(json, a);
}

#[test]
fn thresholds_are_exact() {
    // kappa = rho = beta_strong * m exactly, with decimals that are not
    // binary fractions: lem3.5, lem1b and lem5.5's index sit on the threshold.
    let text = "[graph]\nn = 3\nkind = \"path\"\nweight = 0.1\n[initial]\nx = [1, 0, -1]\n\
        [attacker]\nkappa = 0.6\nrho = 0.6\nbeta = 0.1\nbeta_strong = 0.3\n\
        [defender]\nkappa = 0.2\nrho = 0.1\nbeta = 0.1\n[game]\na = 1\nb = 0\nhorizon = 1\nsteps = 3\n";
    let s = Scenario::from_toml_str(text, "t.toml").unwrap();
    let a = Analysis::new("t.toml", &s, DEFAULT_THETA_BUDGET).unwrap();
    assert_eq!(a.condition("lem3.5").unwrap().holds, Some(true), "0.6 / 0.3 = 2 = m");
    assert_eq!(a.condition("lem1b").unwrap().holds, Some(true));
    assert_eq!(a.condition("lem1").unwrap().holds, Some(true), "0.2 = 1 * 2 * 0.1");
    assert_eq!(a.cluster_bound.index, 2);
    assert_eq!(a.cluster_bound.bound, 3);
    // lem2: ceil((1*2*0.1 - 0.1)/(0.1*1) + 1) = 2.
    assert_eq!(a.recovery_interval.steps, Some(2));
}
