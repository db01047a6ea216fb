//! What a run reports (docs/MODEL.md, "What a run reports"): the per-step table
//! `steps.csv`, the states `trajectory.csv` and the `summary.json` object,
//! plus a one-screen text summary. Observers of [`crate::rolling`] and the
//! CLI use these writers; nothing here touches the file system.
//!
//! Numbers are plain decimals: energies exact (fixed point), floats in their
//! shortest round-trip form, never in exponent notation.

use std::fmt::Write as _;
use std::io::Write;

use serde::{Deserialize, Serialize};

use crate::rolling::Run;
use crate::scenario::Scenario;

/// The header of `steps.csv`.
pub const STEPS_HEADER: [&str; 12] = [
    "k",
    "strong",
    "normal",
    "recovered",
    "attacker_cost",
    "defender_cost",
    "attacker_energy",
    "defender_energy",
    "z",
    "c",
    "groups",
    "applied_utility",
];

/// A float in plain decimal notation (shortest round-trip digits, no
/// exponent, no negative zero).
#[must_use]
pub fn float(v: f64) -> String {
    format!("{}", v + 0.0)
}

/// `noun` in the plural (an `s` added) unless `n` is 1: every count that
/// rhgame prints goes through here or [`count`].
#[must_use]
pub fn plural(n: impl std::fmt::Display, noun: &str) -> String {
    if n.to_string() == "1" { noun.to_string() } else { format!("{noun}s") }
}

/// `n` and `noun`, in the plural unless `n` is 1: `count(1, "cluster")` is
/// "1 cluster", `count(3, "cluster")` "3 clusters".
#[must_use]
pub fn count(n: impl std::fmt::Display, noun: &str) -> String {
    let n = n.to_string();
    let word = plural(&n, noun);
    format!("{n} {word}")
}

/// max - min of `x` (0 for no agents).
fn spread(x: &[f64]) -> f64 {
    if x.is_empty() {
        return 0.0;
    }
    x.iter().copied().fold(f64::NEG_INFINITY, f64::max) - x.iter().copied().fold(f64::INFINITY, f64::min)
}

/// Writes `steps.csv`: one row per step k.
///
/// # Errors
/// Any I/O error of `out`.
pub fn write_steps_csv<W: Write>(out: W, scenario: &Scenario, run: &Run) -> std::io::Result<()> {
    let graph = &scenario.model.graph;
    let mut w = csv::Writer::from_writer(out);
    w.write_record(STEPS_HEADER)?;
    for s in &run.steps {
        w.write_record([
            s.k.to_string(),
            graph.format_edges(s.actions.strong),
            graph.format_edges(s.actions.normal),
            graph.format_edges(s.actions.recovered),
            s.attacker_cost.to_string(),
            s.defender_cost.to_string(),
            s.attacker_energy.to_string(),
            s.defender_energy.to_string(),
            float(s.outcome.z),
            s.outcome.group_index.to_string(),
            s.outcome.groups.to_string(),
            float(s.outcome.payoff),
        ])?;
    }
    w.flush()
}

/// Writes `trajectory.csv`: `k,x1,...,xn` for k = 0..=K.
///
/// # Errors
/// Any I/O error of `out`.
pub fn write_trajectory_csv<W: Write>(out: W, run: &Run) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    let n = run.trajectory.first().map_or(0, Vec::len);
    let header: Vec<String> = std::iter::once("k".to_string()).chain((1..=n).map(|i| format!("x{i}"))).collect();
    w.write_record(&header)?;
    for (k, x) in run.trajectory.iter().enumerate() {
        w.write_record(std::iter::once(k.to_string()).chain(x.iter().map(|&v| float(v))))?;
    }
    w.flush()
}

/// Totals of the players' actions over a run.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActionTotals {
    /// Edge-steps strongly attacked (sum of |S_k|).
    pub strong: u64,
    /// Edge-steps normally attacked (sum of |N_k|).
    pub normal: u64,
    /// Edge-steps recovered (sum of |D_k|).
    pub recovered: u64,
}

/// The solver's part of the summary.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolverSummary {
    /// `"exact"` or `"brute"`.
    pub name: String,
    /// Games solved.
    pub games: usize,
    /// Nodes searched over all games.
    pub nodes: u64,
    /// Wall-clock seconds in the solver (the only field that differs
    /// between two runs of the same scenario).
    pub seconds: f64,
}

/// `summary.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Summary {
    /// The scenario file as given.
    pub scenario: String,
    /// Number of agents n.
    pub n: usize,
    /// Number of edges m.
    pub m: usize,
    /// Horizon h.
    pub horizon: usize,
    /// Game period T.
    pub period: usize,
    /// Steps simulated K.
    pub steps: usize,
    /// Sum of the applied utilities r_k, k = 0..K-1.
    pub total_applied_utility: f64,
    /// z_{K-1} (the state difference of x\[K\]).
    pub final_z: f64,
    /// Number of groups of G^D_{K-1}.
    pub final_groups: usize,
    /// Link clusters (1-based agents): components of the union of G^D_k
    /// over the last `cluster_window` steps.
    pub clusters_by_links: Vec<Vec<usize>>,
    /// State clusters (1-based agents): single-linkage groups of the final
    /// states within `cluster_tol` times the initial spread.
    pub clusters_by_state: Vec<Vec<usize>>,
    /// The spread of the final states, max_i x_i\[K\] - min_i x_i\[K\].
    pub final_spread: f64,
    /// True iff the link clusters number one.
    pub consensus: bool,
    /// Totals of attacks and recoveries.
    pub actions: ActionTotals,
    /// e_A\[K\], exact decimal.
    pub final_attacker_energy: String,
    /// e_D\[K\], exact decimal.
    pub final_defender_energy: String,
    /// Solver statistics.
    pub solver: SolverSummary,
    /// Warnings about the scenario (assumptions of the paper not met).
    pub warnings: Vec<String>,
}

fn one_based(clusters: &[Vec<usize>]) -> Vec<Vec<usize>> {
    clusters.iter().map(|c| c.iter().map(|v| v + 1).collect()).collect()
}

impl Summary {
    /// The summary of `run`, a run of `scenario` read from `file`.
    #[must_use]
    pub fn new(file: &str, scenario: &Scenario, run: &Run) -> Self {
        let model = &scenario.model;
        let last = run.steps.last();
        let count = |f: fn(&crate::game::StepActions) -> u64| run.steps.iter().map(|s| f(&s.actions)).sum::<u64>();
        let (final_a, final_d) = last.map_or((model.attacker.kappa, model.defender.kappa), |s| {
            (
                s.attacker_energy - s.attacker_cost + model.attacker.rho,
                s.defender_energy - s.defender_cost + model.defender.rho,
            )
        });
        Summary {
            scenario: file.to_string(),
            n: model.graph.n(),
            m: model.graph.m(),
            horizon: model.horizon,
            period: scenario.period,
            steps: run.steps.len(),
            total_applied_utility: run.total_applied_utility() + 0.0,
            final_z: last.map_or(0.0, |s| s.outcome.z),
            final_groups: last.map_or(1, |s| s.outcome.groups),
            clusters_by_links: one_based(&run.clusters.by_links),
            clusters_by_state: one_based(&run.clusters.by_state),
            final_spread: spread(run.trajectory.last().map_or(&[][..], Vec::as_slice)) + 0.0,
            consensus: run.clusters.consensus(),
            actions: ActionTotals {
                strong: count(|a| u64::from(a.strong.count_ones())),
                normal: count(|a| u64::from(a.normal.count_ones())),
                recovered: count(|a| u64::from(a.recovered.count_ones())),
            },
            final_attacker_energy: final_a.to_string(),
            final_defender_energy: final_d.to_string(),
            solver: SolverSummary {
                name: run.solver.to_string(),
                games: run.games.len(),
                nodes: run.nodes(),
                seconds: run.seconds(),
            },
            warnings: scenario.warnings.clone(),
        }
    }

    /// The summary as pretty JSON, newline-terminated.
    #[must_use]
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).unwrap_or_default();
        s.push('\n');
        s
    }

    /// A one-screen human-readable summary, each verdict beside what it
    /// means: consensus is one cluster by links (the union of G^D_k over
    /// the last W steps connected); clusters by state group the final
    /// states within `cluster_tol` times the initial spread.
    #[must_use]
    pub fn human(&self, scenario: &Scenario) -> String {
        let sets = |c: &[Vec<usize>]| {
            c.iter()
                .map(|g| format!("{{{}}}", g.iter().map(ToString::to_string).collect::<Vec<_>>().join(",")))
                .collect::<Vec<_>>()
                .join(" ")
        };
        let window = count(scenario.cluster_window, "step");
        let mut out = String::new();
        let _ = writeln!(
            out,
            "{}: {}, {}, h = {}, T = {}, K = {}, solver {}",
            self.scenario,
            count(self.n, "agent"),
            count(self.m, "edge"),
            self.horizon,
            self.period,
            count(self.steps, "step"),
            self.solver.name
        );
        for w in &self.warnings {
            let _ = writeln!(out, "  warning: {w}");
        }
        let _ = writeln!(
            out,
            "  attacks: {} strong, {} normal (edge-steps); recoveries: {}",
            self.actions.strong, self.actions.normal, self.actions.recovered
        );
        let _ = writeln!(
            out,
            "  total applied utility {}   final z {}   final groups {}",
            float(self.total_applied_utility),
            float(self.final_z),
            self.final_groups
        );
        let _ = writeln!(
            out,
            "  clusters by links (components of the union of G^D_k over the last {window}): {}",
            sets(&self.clusters_by_links)
        );
        let _ = writeln!(
            out,
            "  consensus (links jointly connected over the last {window}): {}",
            if self.consensus { "yes" } else { "no" }
        );
        let _ = writeln!(
            out,
            "  clusters by state (final states within {} x initial spread {}): {}; final spread {}",
            float(scenario.cluster_tol),
            float(spread(&scenario.x0)),
            sets(&self.clusters_by_state),
            float(self.final_spread)
        );
        let _ = writeln!(
            out,
            "  energy left: attacker {}, defender {}",
            self.final_attacker_energy, self.final_defender_energy
        );
        let _ = writeln!(
            out,
            "  solver: {}, {}, {:.3} s",
            count(self.solver.games, "game"),
            count(self.solver.nodes, "node"),
            self.solver.seconds
        );
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_agree_with_their_number() {
        assert_eq!(count(1, "cluster"), "1 cluster");
        assert_eq!(count(0_u64, "cluster"), "0 clusters");
        assert_eq!(count(2_usize, "contradiction"), "2 contradictions");
        assert_eq!(plural(1, "step"), "step");
        assert_eq!(plural(11, "step"), "steps");
    }

    #[test]
    fn the_summary_says_what_its_verdicts_mean() {
        let text = "[graph]\nn = 2\nedges = [[1, 2]]\nweight = 0.25\n[initial]\nx = [2.0, 0.0]\n\
                    [attacker]\nkappa = 1\nrho = 1\nbeta = 0.5\nbeta_strong = 1\n\
                    [defender]\nkappa = 1\nrho = 1\nbeta = 1\n\
                    [game]\na = 1\nb = 0\nhorizon = 1\nsteps = 1\ncluster_window = 1\n";
        let scenario = Scenario::from_toml_str(text, "two.toml").unwrap();
        let run = crate::rolling::simulate(&scenario, scenario.solver.build().as_ref(), &mut []).unwrap();
        let summary = Summary::new("two.toml", &scenario, &run);
        // The attacker cuts the one edge at the one step: the states stay apart.
        assert_eq!(summary.clusters_by_state, [vec![1], vec![2]]);
        assert!((summary.final_spread - 2.0).abs() < 1e-12);
        let human = summary.human(&scenario);
        assert!(human.starts_with("two.toml: 2 agents, 1 edge, h = 1, T = 1, K = 1 step, solver exact\n"), "{human}");
        assert!(human.contains("\n  consensus (links jointly connected over the last 1 step): no\n"), "{human}");
        assert!(
            human.contains(
                "\n  clusters by state (final states within 0.001 x initial spread 2): {1} {2}; final spread 2\n"
            ),
            "{human}"
        );
        assert!(human.contains("solver: 1 game, "), "{human}");
    }
}
