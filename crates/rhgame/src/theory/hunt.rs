//! A seeded random search for runs that contradict the paper's claims
//! (`rhgame hunt`).
//!
//! Each case is a small random scenario written as TOML text (so a finding
//! is a file anyone can rerun), parsed by [`crate::scenario`], analysed
//! ([`super::analysis`]), simulated with its solver and checked
//! ([`super::check`]). The scenarios respect the paper's assumptions
//! (beta_strong > beta, kappa >= rho, rho_D > 0, z with the complete
//! Laplacian) so that a contradiction is about the claims, not about a
//! setting the paper excludes.
//!
//! Claims about infinite time are judged on a finite run; to count, such a
//! contradiction must be *persistent*: it shows in the link clusters of
//! every window ending in the last W steps and in the state clusters, the
//! window W covers lem2's recovery interval, and the attacker ends the run
//! with at least the energy it had W steps before (it is not spending a
//! reserve that will run out); and all of this again on a run
//! [`CONFIRM_FACTOR`] times longer.

use std::fmt::Write as _;
use std::ops::ControlFlow;

use super::analysis::Analysis;
use super::check::check;
use super::item::Item;
use super::lemma::Lemma;
use super::theta::DEFAULT_THETA_BUDGET;
use crate::rng::SplitMix64;
use crate::rolling::{self, Run};
use crate::scenario::Scenario;

/// Settings of a hunt.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct HuntConfig {
    /// Random scenarios to try.
    pub cases: usize,
    /// Seed of the whole hunt (case seeds are drawn from it).
    pub seed: u64,
}

/// A case whose run contradicts a claim.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Finding {
    /// The claim contradicted (`lem5.5`).
    pub label: Lemma,
    /// The case number in its hunt (0-based).
    pub case: usize,
    /// The case's own seed ([`case_toml`]).
    pub case_seed: u64,
    /// Agents, edges, horizon and steps of the scenario (to pick the smallest).
    pub size: (usize, usize, usize, usize),
    /// The contradicted prediction and what happened.
    pub item: Item,
    /// The scenario, as TOML.
    pub toml: String,
}

impl Finding {
    /// The scenario with a comment explaining the contradiction, ready to
    /// be saved as a counterexample file.
    #[must_use]
    pub fn annotated_toml(&self, hunt_seed: u64) -> String {
        let mut out = String::new();
        let _ = writeln!(
            out,
            "# Counterexample to {} found by `rhgame hunt --seed {hunt_seed}` (case {}).",
            self.label, self.case
        );
        let _ = writeln!(out, "# contradicts: {}", self.label);
        let _ = writeln!(out, "# {} {}; observed {}.", self.item.label, self.item.prediction, self.item.observed);
        let _ = writeln!(out, "# Rerun: rhgame analyze THIS_FILE --check (see docs/THEORY.md).");
        out.push_str(&self.toml);
        out
    }
}

/// What a hunt found.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct HuntSummary {
    /// Cases run to the end.
    pub cases: usize,
    /// Cases skipped (a game over its node budget).
    pub skipped: usize,
    /// Every contradiction, in case order.
    pub findings: Vec<Finding>,
}

impl HuntSummary {
    /// The smallest finding of each claim (fewest agents, then edges,
    /// horizon, steps), in label order.
    #[must_use]
    pub fn smallest(&self) -> Vec<&Finding> {
        let mut best: Vec<&Finding> = Vec::new();
        for f in &self.findings {
            match best.iter_mut().find(|b| b.label == f.label) {
                Some(b) if (f.size, f.case) < (b.size, b.case) => *b = f,
                Some(_) => {}
                None => best.push(f),
            }
        }
        best.sort_by(|a, b| a.label.label().cmp(b.label.label()));
        best
    }
}

/// The outcome of one case.
#[derive(Clone, Debug, PartialEq)]
pub enum CaseOutcome {
    /// The run ended; the contradictions found (possibly none).
    Ran(Vec<Item>),
    /// The case was skipped, with the reason.
    Skipped(String),
}

/// The seed of case `case` of a hunt seeded with `seed`.
#[must_use]
pub fn case_seed(seed: u64, case: usize) -> u64 {
    let mut rng = SplitMix64::new(seed ^ 0xA076_1D64_78BD_642F);
    let mut out = rng.next_u64();
    for _ in 0..case {
        out = rng.next_u64();
    }
    out
}

/// Runs a hunt; `progress` sees every case as it ends and may stop the hunt
/// there ([`ControlFlow::Break`], e.g. at the first contradiction).
pub fn hunt(config: HuntConfig, progress: &mut dyn FnMut(usize, &CaseOutcome) -> ControlFlow<()>) -> HuntSummary {
    let mut summary = HuntSummary::default();
    let mut rng = SplitMix64::new(config.seed ^ 0xA076_1D64_78BD_642F);
    for case in 0..config.cases {
        let seed = rng.next_u64();
        let text = case_toml(seed);
        let outcome = match run_case(&text, &format!("case{case}.toml")) {
            Ok((scenario, contradictions)) => {
                summary.cases += 1;
                let model = &scenario.model;
                for item in &contradictions {
                    summary.findings.push(Finding {
                        label: item.label,
                        case,
                        case_seed: seed,
                        size: (model.graph.n(), model.m(), model.horizon, scenario.steps),
                        item: item.clone(),
                        toml: text.clone(),
                    });
                }
                CaseOutcome::Ran(contradictions)
            }
            Err(reason) => {
                summary.skipped += 1;
                CaseOutcome::Skipped(reason)
            }
        };
        if progress(case, &outcome).is_break() {
            break;
        }
    }
    summary
}

/// Parses, analyses, simulates and checks one scenario text; returns the
/// scenario and its persistent contradictions.
///
/// # Errors
/// The reason, as text, when the scenario is invalid, Theta is over budget
/// or a game exceeds the scenario's node budget.
pub fn run_case(text: &str, file: &str) -> Result<(Scenario, Vec<Item>), String> {
    let scenario = Scenario::from_toml_str(text, file).map_err(|e| e.to_string())?;
    let analysis = Analysis::new(file, &scenario, DEFAULT_THETA_BUDGET).map_err(|e| e.to_string())?;
    let solver = scenario.solver.build();
    let run = rolling::simulate(&scenario, solver.as_ref(), &mut []).map_err(|e| e.to_string())?;
    let contradicted = |items: Vec<Item>, scenario: &Scenario, run: &Run| -> Vec<Item> {
        items.into_iter().filter(|i| i.agrees == Some(false) && persistent(i, &analysis, scenario, run)).collect()
    };
    let mut contradictions = contradicted(check(&analysis, &scenario, &run), &scenario, &run);
    if contradictions.iter().any(|i| i.at_infinity) {
        // Confirm claims about infinite time on a run CONFIRM_FACTOR times
        // longer: a transient pattern (the attacker baiting a defender whose
        // choice changes as the states converge) would fade there.
        let mut long = scenario.clone();
        long.steps = scenario.steps.saturating_mul(CONFIRM_FACTOR);
        let long_run = rolling::simulate(&long, solver.as_ref(), &mut []).map_err(|e| e.to_string())?;
        let confirmed = contradicted(check(&analysis, &long, &long_run), &long, &long_run);
        contradictions.retain(|i| !i.at_infinity || confirmed.iter().any(|c| c.label == i.label));
    }
    Ok((scenario, contradictions))
}

/// How much longer the confirming run of a claim about infinite time is.
pub const CONFIRM_FACTOR: usize = 5;

/// Whether a contradicted claim about infinite time shows robustly at the
/// end of the run (see the module docs); claims about every step always do.
fn persistent(item: &Item, analysis: &Analysis, scenario: &Scenario, run: &Run) -> bool {
    if !item.at_infinity {
        return true;
    }
    let steps = &run.steps;
    let w = scenario.cluster_window;
    if steps.len() < 2 * w {
        return false;
    }
    if analysis.recovery_interval.steps.is_none_or(|l| l > u64::try_from(w).unwrap_or(u64::MAX)) {
        return false;
    }
    // Link clusters of every window ending in the last W steps.
    let counts: Vec<usize> = (steps.len() - w..=steps.len())
        .map(|end| rolling::union_groups(&scenario.model.graph, &steps[end - w..end]).count())
        .collect();
    let by_state = run.clusters.by_state.len();
    let sustained = {
        let last = &steps[steps.len() - 1];
        let end_energy = last.attacker_energy - last.attacker_cost + scenario.model.attacker.rho;
        end_energy >= steps[steps.len() - w].attacker_energy
    };
    match item.label {
        // Predicted consensus, observed none.
        Lemma::Lem3_4 | Lemma::Lem3 => sustained && by_state > 1 && counts.iter().all(|&c| c > 1),
        // Predicted at most B clusters, observed more.
        Lemma::Lem5_5 | Lemma::Lem6 => {
            let bound = analysis.cluster_bound.bound;
            sustained && by_state > bound && counts.iter().all(|&c| c > bound)
        }
        // Predicted no consensus (lem3.2) or n clusters (lem3.5), observed fewer.
        Lemma::Lem3_2 => counts.iter().all(|&c| c == 1),
        _ => counts.iter().all(|&c| c < analysis.n),
    }
}

// ---------------------------------------------------------------------------
// Random scenarios.

/// `k` tenths as a decimal (`13` is `1.3`).
fn tenths(k: u64) -> String {
    if k % 10 == 0 { format!("{}", k / 10) } else { format!("{}.{}", k / 10, k % 10) }
}

/// `k` hundredths as a decimal.
fn hundredths(k: u64) -> String {
    let s = format!("{}.{:02}", k / 100, k % 100);
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// A random connected graph on `n` agents with at most `max_m` edges,
/// 0-based, smaller endpoint first.
fn random_graph(rng: &mut SplitMix64, n: usize, max_m: usize) -> Vec<(usize, usize)> {
    let mut edges: Vec<(usize, usize)> = (1..n).map(|v| (rng.index(v), v)).collect();
    let all: Vec<(usize, usize)> = (0..n).flat_map(|i| (i + 1..n).map(move |j| (i, j))).collect();
    let target = edges.len() + rng.index(max_m.min(all.len()) - edges.len() + 1);
    while edges.len() < target {
        let e = all[rng.index(all.len())];
        if !edges.contains(&e) {
            edges.push(e);
        }
    }
    edges
}

/// The scenario of one hunt case, as TOML: 2-5 agents, at most 6 edges,
/// h <= 2 (h = 1 above 4 edges), parameters in tenths or hundredths,
/// b = 0 in most cases.
#[must_use]
pub fn case_toml(seed: u64) -> String {
    let mut rng = SplitMix64::new(seed);
    let n = 2 + rng.index(4);
    let edges = match rng.index(6) {
        0 => crate::graph::families::path(n),
        1 if n >= 3 => crate::graph::families::cycle(n),
        2 if n <= 4 => crate::graph::families::complete(n),
        3 => crate::graph::families::star(n),
        _ => random_graph(&mut rng, n, 6),
    };
    let m = edges.len();
    let mut degree = vec![0u64; n];
    for &(i, j) in &edges {
        degree[i] += 1;
        degree[j] += 1;
    }
    let max_degree = degree.iter().copied().max().unwrap_or(1);
    // Uniform weight in hundredths, below 1 / max degree.
    let weight = 5 + rng.range(0, (95 / max_degree).saturating_sub(5));
    // Distinct states in halves, -10..10.
    let mut halves: Vec<i64> = Vec::new();
    while halves.len() < n {
        let v = i64::try_from(rng.range(0, 40)).unwrap_or(0) - 20;
        if !halves.contains(&v) {
            halves.push(v);
        }
    }
    // Two-step games on more than 4 edges take seconds each; keep cases fast.
    let horizon = if m <= 4 { 1 + rng.index(2) } else { 1 };
    let period = 1 + rng.index(horizon);
    let beta = 3 + rng.range(0, 7);
    let beta_s = beta + 1 + rng.range(0, 15);
    // rho_A / beta_strong uniform in tenths over [0.1, m + 1].
    let ratio = 1 + rng.range(0, 10 * (m as u64 + 1) - 1);
    let rho_a = ratio * beta_s; // hundredths
    let kappa_a = rho_a + 10 * rng.range(0, 20);
    let beta_d = 5 + rng.range(0, 10);
    let (mut rho_d, mut interval) = (0, u64::MAX);
    for _ in 0..20 {
        rho_d = 1 + rng.range(0, 29);
        // lem2's interval, 1 + ceil((h m beta_D - rho_D) / (rho_D T)), in tenths.
        let num = (horizon * m) as u64 * beta_d;
        interval = 1 + (num.saturating_sub(rho_d)).div_ceil(rho_d * period as u64);
        if interval <= 20 {
            break;
        }
    }
    let kappa_d = rho_d + rng.range(0, 20);
    let window = interval.clamp(10, 20);
    let steps = window + 30;
    let weight_a = 1 + rng.range(0, 9);
    let weight_b = if rng.chance(0.7) { 0 } else { rng.range(1, 10) };
    let edge_list: Vec<String> = edges.iter().map(|&(i, j)| format!("[{}, {}]", i + 1, j + 1)).collect();
    let xs: Vec<String> = halves
        .iter()
        .map(|v| format!("{}{}.{}", if *v < 0 { "-" } else { "" }, v.abs() / 2, if v % 2 == 0 { 0 } else { 5 }))
        .collect();
    let mut out = String::new();
    let _ = writeln!(out, "# rhgame hunt case (case seed {seed}).");
    let _ = writeln!(out, "[graph]\nn = {n}\nedges = [{}]\nweight = {}", edge_list.join(", "), hundredths(weight));
    let _ = writeln!(out, "\n[initial]\nx = [{}]", xs.join(", "));
    let _ = writeln!(
        out,
        "\n[attacker]\nkappa = {}\nrho = {}\nbeta = {}\nbeta_strong = {}",
        hundredths(kappa_a),
        hundredths(rho_a),
        tenths(beta),
        tenths(beta_s)
    );
    let _ =
        writeln!(out, "\n[defender]\nkappa = {}\nrho = {}\nbeta = {}", tenths(kappa_d), tenths(rho_d), tenths(beta_d));
    let _ = writeln!(
        out,
        "\n[game]\na = {}\nb = {}\nhorizon = {horizon}\nperiod = {period}\nsteps = {steps}\ncluster_window = {window}\nmax_nodes = 2000000",
        tenths(weight_a),
        tenths(weight_b)
    );
    out
}
