//! What a run reports (MODEL.md, "What a run reports"): the per-step table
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
    /// State clusters (1-based agents).
    pub clusters_by_state: Vec<Vec<usize>>,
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

    /// A one-screen human-readable summary.
    #[must_use]
    pub fn human(&self, scenario: &Scenario) -> String {
        let sets = |c: &[Vec<usize>]| {
            c.iter()
                .map(|g| format!("{{{}}}", g.iter().map(ToString::to_string).collect::<Vec<_>>().join(",")))
                .collect::<Vec<_>>()
                .join(" ")
        };
        let mut out = String::new();
        let _ = writeln!(
            out,
            "{}: {} agents, {} edges, h = {}, T = {}, K = {} steps, solver {}",
            self.scenario, self.n, self.m, self.horizon, self.period, self.steps, self.solver.name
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
            "  clusters by links (last {} steps): {}",
            scenario.cluster_window,
            sets(&self.clusters_by_links)
        );
        let _ = writeln!(out, "  clusters by state (tol {}): {}", scenario.cluster_tol, sets(&self.clusters_by_state));
        let _ = writeln!(
            out,
            "  consensus: {}   energy left: attacker {}, defender {}",
            if self.consensus { "yes" } else { "no" },
            self.final_attacker_energy,
            self.final_defender_energy
        );
        let _ = writeln!(
            out,
            "  solver: {} games, {} nodes, {:.3} s",
            self.solver.games, self.solver.nodes, self.solver.seconds
        );
        out
    }
}
