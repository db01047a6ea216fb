//! The theory module (Secs. 5-7) against independent computations and
//! against runs: lambda and Theta against brute force over edge subsets,
//! lem6's closed form against Theta, the most connected graphs, properties
//! that hold by the paper's proofs, and the hunt for counterexamples.
//! A failure prints its seed; `RHGAME_SEED=<seed>` replays one case.

#![allow(clippy::cast_precision_loss, clippy::cast_possible_truncation, clippy::cast_sign_loss)]

use crate::common;

use std::ops::ControlFlow;
use std::path::{Path, PathBuf};

use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use rhgame::bits::Bits;
use rhgame::energy::Energy;
use rhgame::graph::{Groups, families};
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
    let all = <u64 as Bits>::full(m);
    for removed in 0..=all {
        let j = removed.count_ones() as usize;
        let comps = Groups::of(n, edges, all & !removed).count();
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
        let all: rhgame::EdgeSet = s.model.graph.all_edges();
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
            assert!(step.actions.strong.is_empty() && step.actions.normal.is_empty(), "seed {seed}");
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
            let removed = st.actions.removed().count() as usize;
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

// ---------------------------------------------------------------------------
// Beyond the paper's game: which results each variant and game form keeps
// (docs/THEORY.md, "Beyond the paper's game").

/// The paper's game on K_4 with b = 0 and h = 1, where every result
/// applies: a strong defender (rich at every step), rho_A / beta_strong = 6
/// = m, and kappa >= rho for both players.
const K4: &str = "[graph]\nn = 4\nkind = \"complete\"\nweight = 0.2\n[initial]\nx = [-1, -0.2, 0.3, 1]\n\
    [attacker]\nkappa = 6\nrho = 6\nbeta = 0.5\nbeta_strong = 1\n\
    [defender]\nkappa = 6\nrho = 6\nbeta = 1\n[game]\na = 1\nb = 0\nhorizon = 1\nperiod = 1\nsteps = 12\n";

/// Every result `analyze` reports, in its order.
const RESULTS: [&str; 8] = ["lem3.4", "lem3", "lem3.5", "lem3.2", "lem1", "lem1b", "lem5.5", "lem2"];

/// `base` with the `(section, line)` pairs inserted at the end of their
/// sections (a section not in `base` is appended).
fn with_keys(base: &str, keys: &[(&str, &str)]) -> String {
    let mut out = base.to_string();
    for (section, line) in keys {
        let header = format!("[{section}]\n");
        if let Some(at) = out.find(&header) {
            out.insert_str(at + header.len(), &format!("{line}\n"));
        } else {
            out.push_str(&header);
            out.push_str(line);
            out.push('\n');
        }
    }
    out
}

fn analysis_of(text: &str) -> Analysis {
    let s = Scenario::from_toml_str(text, "t.toml").unwrap_or_else(|e| panic!("{e}\n{text}"));
    Analysis::new("t.toml", &s, DEFAULT_THETA_BUDGET).unwrap()
}

/// The results that do not apply, in `RESULTS` order, each checked for a
/// consistent report: no verdict, a reason, and the reason in its text.
fn not_applicable(a: &Analysis) -> Vec<&'static str> {
    let mut out = Vec::new();
    for label in RESULTS {
        let (applies, reason, text) = match label {
            "lem5.5" => (a.cluster_bound.applies, &a.cluster_bound.reason, &a.cluster_bound.text),
            "lem2" => (a.recovery_interval.applies, &a.recovery_interval.reason, &a.recovery_interval.text),
            _ => {
                let c = a.condition(label).unwrap();
                assert_eq!(c.holds.is_some(), c.applies, "{label}: {c:?}");
                (c.applies, &c.reason, &c.implies)
            }
        };
        assert!(!reason.is_empty(), "{label}");
        if !applies {
            assert!(text.contains(reason.as_str()) || label == "lem5.5", "{label}: {text:?} lacks {reason:?}");
            out.push(label);
        }
    }
    out
}

#[test]
fn the_paper_game_keeps_every_result() {
    let a = analysis_of(K4);
    assert!(a.variants.is_empty(), "{:?}", a.variants);
    assert!(not_applicable(&a).is_empty());
    assert!(a.zero_sum);
}

/// Keys set on K4, the variant it makes, the results it flags.
type Case<'a> = (&'a [(&'a str, &'a str)], &'a str, &'a [&'a str]);

#[test]
fn each_variant_and_game_form_flags_exactly_the_results_its_proofs_lose() {
    // Each row: the keys set on K4, the variant named, the results flagged.
    // Why each is flagged (or kept) is in docs/THEORY.md, "Beyond the
    // paper's game".
    let cases: &[Case] = &[
        // Energy at step 0 only: every result keeps its proof.
        (&[("model", "supply = \"before_step\"")], "supply = before_step", &[]),
        // The rich tie-break of the attacker carries lem1b and lem3.5.
        (&[("model", "attacker_ties = \"save\"")], "attacker_ties = save", &["lem3.5", "lem1b"]),
        // The defender's carries lem1, hence lem2, lem3 and lem5.5.
        (&[("model", "defender_ties = \"save\"")], "defender_ties = save", &["lem3", "lem1", "lem5.5", "lem2"]),
        // Always rich, or rich at the end: rich whenever the paper's test is.
        (
            &[("model", "attacker_ties = \"spend\""), ("model", "defender_ties = \"spend_at_end\"")],
            "attacker_ties = spend",
            &[],
        ),
        // With b = 0, the stage's z no longer moves with its moves.
        (&[("model", "z_state = \"current\"")], "z_state = current", &["lem3", "lem3.5", "lem3.2", "lem1b", "lem5.5"]),
        // Any of the three indices is nondecreasing in the edges.
        (&[("model", "index = \"connectivity\"")], "index = connectivity", &[]),
        (&[("model", "index = \"components\"")], "index = components", &[]),
        (&[("model", "last_game = \"cut\"")], "last_game = cut", &[]),
        (&[("model", "tie_tolerance = 0")], "tie_tolerance = 0", &[]),
        // The paper's remark after lem3.5: z with the Laplacian of G can grow.
        (
            &[("game", "z_laplacian = \"graph\"")],
            "z_laplacian = graph",
            &["lem3", "lem3.5", "lem3.2", "lem1", "lem1b", "lem5.5", "lem2"],
        ),
        // Each player its own clock: the shared-game argument of lem1 is lost.
        (&[("attacker", "horizon = 2")], "non-uniform timing", &["lem3", "lem3.2", "lem1", "lem5.5", "lem2"]),
        (
            &[("defender", "horizon = 3"), ("defender", "period = 2")],
            "non-uniform timing",
            &["lem3", "lem3.2", "lem1", "lem5.5", "lem2"],
        ),
        // The attacker pays for attacks in utility.
        (&[("attacker", "cost_weight = 0.1")], "general-sum", &["lem3.5", "lem3.2", "lem1b"]),
        // The defender pays for recoveries in utility.
        (&[("defender", "cost_weight = 0.1")], "general-sum", &["lem3", "lem1", "lem5.5", "lem2"]),
        // The defender weighs z otherwise: U^D = -U^A is lost.
        (&[("defender", "a = 2")], "general-sum", &["lem3", "lem1", "lem5.5", "lem2"]),
        // b_D > 0: lem3 and lem5.5 assume b = 0 for both.
        (&[("defender", "b = 1")], "general-sum", &["lem3", "lem3.2", "lem1", "lem5.5", "lem2"]),
    ];
    for (keys, variant, expected) in cases {
        let text = with_keys(K4, keys);
        let a = analysis_of(&text);
        assert!(a.variants.iter().any(|v| v.starts_with(variant)), "{keys:?}: {:?}", a.variants);
        assert_eq!(not_applicable(&a), *expected, "{keys:?}");
    }
}

#[test]
fn readings_that_are_not_variants_of_the_form_flag_what_their_proofs_need() {
    // b = 1 in the paper's game: the results stated for b = 0.
    let a = analysis_of(&K4.replace("\nb = 0\n", "\nb = 1\n"));
    assert_eq!(not_applicable(&a), ["lem3", "lem3.2", "lem5.5"]);
    assert_eq!(a.condition("lem3").unwrap().implies, "does not apply: needs b = 0 (here b = 1)");
    // ... and under z_state = current b > 0 still makes removing every edge
    // strictly best for the attacker: lem1b and lem3.5 keep their proof.
    let a = analysis_of(&with_keys(&K4.replace("\nb = 0\n", "\nb = 1\n"), &[("model", "z_state = \"current\"")]));
    assert_eq!(not_applicable(&a), ["lem3", "lem3.2", "lem5.5"]);
    // a = b = 0: removing edges gains the attacker nothing.
    let a = analysis_of(&K4.replace("\na = 1\n", "\na = 0\n"));
    assert_eq!(not_applicable(&a), ["lem3.5", "lem3.2", "lem1b"]);
    // kappa_D < rho_D: lem2's worst case (the defender starts with rho_D)
    // fails, and with it lem3 and lem5.5; unless the supply of step 0
    // arrives first.
    let low = K4.replace("[defender]\nkappa = 6", "[defender]\nkappa = 5");
    assert_eq!(not_applicable(&analysis_of(&low)), ["lem3", "lem5.5", "lem2"]);
    let early = with_keys(&low, &[("model", "supply = \"before_step\"")]);
    assert!(not_applicable(&analysis_of(&early)).is_empty());
}

#[test]
fn weights_that_are_not_symmetric_lose_the_consensus_arguments() {
    // A star: out_degree weights differ between the centre and a leaf.
    let star = "[graph]\nn = 4\nkind = \"star\"\nweights_scheme = \"out_degree\"\n[initial]\nx = [-1, -0.2, 0.3, 1]\n\
        [attacker]\nkappa = 3\nrho = 3\nbeta = 0.5\nbeta_strong = 1\n\
        [defender]\nkappa = 6\nrho = 6\nbeta = 1\n[game]\na = 1\nb = 0\nhorizon = 1\nperiod = 1\nsteps = 12\n";
    let a = analysis_of(star);
    assert!(a.variants.iter().any(|v| v.contains("not symmetric")), "{:?}", a.variants);
    // lem3.2 also for its own hypothesis (a star is not complete).
    assert_eq!(not_applicable(&a), RESULTS);
    // With a = 0 z leaves the utilities: only the consensus steps are lost
    // (and the results stated for b = 0).
    let a = analysis_of(&star.replace("a = 1\nb = 0\n", "a = 0\nb = 1\n"));
    assert_eq!(not_applicable(&a), ["lem3.4", "lem3", "lem3.2", "lem5.5"]);
    // Metropolis weights are symmetric: the paper's game.
    let a = analysis_of(&star.replace("out_degree", "metropolis"));
    assert!(a.variants.is_empty(), "{:?}", a.variants);
    assert_eq!(not_applicable(&a), ["lem3.2"]);
}

#[test]
fn carried_results_have_their_numbers_adjusted() {
    // kappa_D = 3 < h m beta_D = 4 <= kappa_D + rho_D: lem1 holds only when
    // step 0's supply arrives first; likewise lem1b's kappa part, 3 < 4 <= 4.
    let text = "[graph]\nn = 3\nkind = \"path\"\nweight = 0.2\n[initial]\nx = [1, 0, -1]\n\
        [attacker]\nkappa = 3\nrho = 1\nbeta = 0.5\nbeta_strong = 1\n\
        [defender]\nkappa = 3\nrho = 1\nbeta = 1\n[game]\na = 1\nb = 0\nhorizon = 2\nperiod = 1\nsteps = 5\n";
    let paper = analysis_of(text);
    let early = analysis_of(&with_keys(text, &[("model", "supply = \"before_step\"")]));
    let (lem1, lem1_early) = (paper.condition("lem1").unwrap(), early.condition("lem1").unwrap());
    assert_eq!(lem1.holds, Some(false), "{}", lem1.inequality);
    assert_eq!(lem1_early.holds, Some(true), "{}", lem1_early.inequality);
    assert_eq!(lem1_early.inequality, "kappa_D + rho_D = 4 >= h m beta_D = 2*2*1 = 4");
    let lem1b = early.condition("lem1b").unwrap();
    assert_eq!(lem1b.holds, Some(true), "{}", lem1b.inequality);
    assert!(lem1b.inequality.contains("kappa_A + rho_A = 4 >= h m beta_strong = 4 (holds)"), "{}", lem1b.inequality);
    assert!(early.condition("lem1").unwrap().reason.contains("supply = before_step"), "{lem1_early:?}");
    // lem2's interval is the same: after any recovery the defender has at
    // least rho_D under either reading. 1 + ceil((2*2*1 - 1)/(1*1)) = 4.
    assert_eq!((paper.recovery_interval.steps, early.recovery_interval.steps), (Some(4), Some(4)));

    // The attacker's own clock: lem1b's game 1 has h_A = 1 step, so
    // kappa_A = 3 >= 1*2*1 holds (with the shared h = 2 it would not).
    let own = analysis_of(&with_keys(text, &[("attacker", "horizon = 1")]));
    let lem1b = own.condition("lem1b").unwrap();
    assert!(lem1b.applies, "{lem1b:?}");
    assert!(lem1b.inequality.contains("kappa_A = 3 >= h_A m beta_strong = 2 (holds)"), "{}", lem1b.inequality);
    // lem2 for reference in the defender's own game: h_D = 3, T_D = 2,
    // 1 + ceil((3*2*1 - 1)/(1*2)) = 4.
    let own = analysis_of(&with_keys(text, &[("defender", "horizon = 3"), ("defender", "period = 2")]));
    assert!(!own.recovery_interval.applies);
    assert_eq!(own.recovery_interval.steps, Some(4));
    assert!(
        own.recovery_interval.formula.starts_with("for reference: ceil((h_D m beta_D"),
        "{}",
        own.recovery_interval.formula
    );

    // A first game cut at K = 1 < h = 2: lem1's threshold is 1*2*1 = 2.
    let cut = analysis_of(&with_keys(&text.replace("steps = 5", "steps = 1"), &[("model", "last_game = \"cut\"")]));
    let lem1 = cut.condition("lem1").unwrap();
    assert_eq!(lem1.inequality, "kappa_D = 3 >= min(h, K) m beta_D = 1*2*1 = 2");
    assert_eq!(lem1.holds, Some(true));

    // c(G) under the connectivity index is lambda: 3 on K_4.
    let a = analysis_of(&with_keys(K4, &[("model", "index = \"connectivity\"")]));
    assert_eq!((a.group_index, a.lambda), (3, 3));
}

#[test]
fn check_marks_what_does_not_apply_as_not_checked() {
    // Runs where a result that does not apply would be contradicted if it
    // were checked: it is listed as not checked, never as contradicted.
    let general = with_keys(K4, &[("attacker", "cost_weight = 100")]);
    let current = with_keys(K4, &[("model", "z_state = \"current\"")]);
    for (text, why) in [(general, "cost weight w_A = 100"), (current, "z_state = current")] {
        let s = Scenario::from_toml_str(&text, "t.toml").unwrap();
        let mut a = Analysis::new("t.toml", &s, DEFAULT_THETA_BUDGET).unwrap();
        let run = rolling::simulate(&s, s.solver.build().as_ref(), &mut []).unwrap();
        // rho_A / beta_strong = m, yet the agents reach consensus: with a
        // cost of at least 100 * 0.5 per attack against z <= 4 * 2^2 the
        // attacker never attacks; with z on x[k] every move of the one-step
        // game ties, the rich attacker jams every edge normally (the
        // cheapest way to act on the most edges) and the rich defender
        // recovers them all.
        assert!(run.clusters.consensus(), "{why}: {:?}", run.clusters);
        assert!(run.steps.iter().all(|st| st.actions.removed().is_empty()), "{why}");
        check::attach(&mut a, &s, &run);
        let item = a.check.iter().find(|i| i.label == "lem3.5").unwrap();
        assert_eq!(item.agrees, None, "{why}: {item:?}");
        assert!(item.not_checked.as_deref().unwrap().contains(why), "{item:?}");
        assert!(item.to_string().starts_with("lem3.5  not checked: does not apply because "), "{item}");
        assert!(a.check.iter().all(|i| i.agrees != Some(false)), "{why}: {:?}", a.check);
        // The same run judged as if lem3.5 applied is a contradiction.
        let mut paper = a.clone();
        for c in &mut paper.conditions {
            c.applies = true;
            c.holds = Some(c.label == "lem3.5");
        }
        let judged = check::check(&paper, &s, &run);
        assert!(judged.iter().any(|i| i.label == "lem3.5" && i.agrees == Some(false)), "{why}: {judged:?}");
    }
}

#[test]
fn check_lists_every_result_that_does_not_apply() {
    // Non-uniform timing with a general-sum defender: each result that does
    // not apply has its "not checked" item, and no item contradicts.
    let text = with_keys(K4, &[("attacker", "horizon = 2"), ("defender", "cost_weight = 0.2")]);
    let s = Scenario::from_toml_str(&text, "t.toml").unwrap();
    let mut a = Analysis::new("t.toml", &s, DEFAULT_THETA_BUDGET).unwrap();
    let run = rolling::simulate(&s, s.solver.build().as_ref(), &mut []).unwrap();
    check::attach(&mut a, &s, &run);
    let mut skipped: Vec<&str> = a.check.iter().filter(|i| i.not_checked.is_some()).map(|i| i.label.label()).collect();
    skipped.sort_unstable();
    let mut expected = not_applicable(&a);
    expected.push("lem6"); // K_4 is complete: lem6 goes with lem5.5
    expected.sort_unstable();
    assert_eq!(skipped, expected);
    assert!(a.check.iter().all(|i| i.agrees != Some(false)), "{:?}", a.check);
    assert!(a.check.iter().filter(|i| i.not_checked.is_some()).all(|i| i.agrees.is_none()));
    let json: Analysis = serde_json::from_str(&a.to_json()).unwrap();
    assert_eq!(json, a);
}

#[test]
fn out_degree_weights_can_make_keeping_edges_pay_and_check_does_not_count_it() {
    // The star 1-2, 1-3, 1-4, 1-5 with out_degree weights (1/5 for the
    // centre, 1/2 for a leaf) at x = [-2, -1, -1, 2, 2], z = 70. Removing
    // every edge keeps z = 70; removing 1-4 and 1-5 only moves the centre
    // to -2 + 2/5 = -1.6 and agents 2, 3 to -1.5, and z grows to 74.94
    // (0.01 * 2 + 3.6^2 * 2 + 3.5^2 * 4). So a rich one-step attacker
    // (rho_A = m beta_strong) does not remove every edge: lem1b's proof,
    // which takes z to be nonincreasing, is lost, and the run would
    // contradict lem1b if it were checked.
    let text = "[graph]\nn = 5\nkind = \"star\"\nweights_scheme = \"out_degree\"\n[initial]\nx = [-2, -1, -1, 2, 2]\n\
        [attacker]\nkappa = 4\nrho = 4\nbeta = 0.5\nbeta_strong = 1\n\
        [defender]\nkappa = 4\nrho = 4\nbeta = 1\n[game]\na = 1\nb = 0\nhorizon = 1\nperiod = 1\nsteps = 3\n";
    let s = Scenario::from_toml_str(text, "star.toml").unwrap();
    let mut a = Analysis::new("star.toml", &s, DEFAULT_THETA_BUDGET).unwrap();
    let run = rolling::simulate(&s, s.solver.build().as_ref(), &mut []).unwrap();
    let first = &run.steps[0];
    assert!((first.outcome.z - 74.94).abs() < 1e-9, "{first:?}");
    assert!(
        run.steps.iter().all(|st| st.actions.removed() != s.model.graph.all_edges::<rhgame::EdgeSet>()),
        "{:?}",
        run.steps
    );
    check::attach(&mut a, &s, &run);
    for label in ["lem1b", "lem3.5"] {
        let item = a.check.iter().find(|i| i.label == label).unwrap();
        assert!(item.not_checked.as_deref().unwrap().contains("not symmetric"), "{item:?}");
    }
    assert!(a.check.iter().all(|i| i.agrees != Some(false)), "{:?}", a.check);
    let mut paper = a.clone();
    for c in &mut paper.conditions {
        c.applies = true;
        c.holds = Some(c.label == "lem1b");
    }
    let judged = check::check(&paper, &s, &run);
    assert!(judged.iter().any(|i| i.label == "lem1b" && i.agrees == Some(false)), "{judged:?}");
}
