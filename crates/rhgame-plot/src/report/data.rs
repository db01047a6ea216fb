//! What the HTML report of one run shows, as plain values: [`ReportData`],
//! built from a scenario and its run just after the run
//! ([`ReportData::from_run`]); the run directory's files give the same
//! values (`read.rs`). The agents' positions in the unit square and the
//! report's wording of the text summary are decided here.

use std::path::Path;

use rhgame::Scenario;
use rhgame::format::run::EdgeStatus;
use rhgame::report::{GameSummary, Summary};
use rhgame::rolling::Run;

/// Everything the report of one run shows. Its values are those of the
/// run's files (`steps.csv`, `trajectory.csv`, `summary.json`) and of the
/// scenario, so the report of a run and that of its directory are the same.
#[derive(Clone, Debug, PartialEq)]
pub struct ReportData {
    /// The run's name: the scenario file's stem.
    pub name: String,
    /// The scenario file as given (`summary.json`'s `scenario`).
    pub scenario_file: String,
    /// The number of agents n.
    pub n: usize,
    /// The edges (i, j) of the graph, 0-based with i < j, in the
    /// scenario's edge order (edge e is `steps.csv`'s pair `i+1-j+1`).
    pub edges: Vec<(usize, usize)>,
    /// Each agent's position in the unit square, for the network drawing
    /// ([`crate::layout`]).
    pub positions: Vec<(f64, f64)>,
    /// How the positions were decided ([`crate::Layout::method`]).
    pub layout: String,
    /// The states x\[k\], k = 0..=K, one row of n per k.
    pub trajectory: Vec<Vec<f64>>,
    /// One entry per step k = 0..K-1.
    pub steps: Vec<StepData>,
    /// Every game solved, in order.
    pub games: Vec<GameValue>,
    /// The public belief about each type over the steps (empty without
    /// private types).
    pub beliefs: Vec<BeliefSeries>,
    /// The text summary of the run ([`Summary::human`]) without the
    /// solver's wall-clock seconds, so that it reads the same on every run
    /// of the scenario.
    pub summary: String,
    /// The reading of the model (`summary.json`'s `model`), as JSON.
    pub model: String,
    /// The scenario file's text.
    pub scenario_text: String,
}

/// One step k of a run, as a row of `steps.csv` tells it.
#[derive(Clone, Debug, PartialEq)]
pub struct StepData {
    /// The step k.
    pub k: usize,
    /// The status of each edge at k, in edge order.
    pub status: Vec<EdgeStatus>,
    /// e_A\[k\], the attacker's energy before acting at k.
    pub attacker_energy: f64,
    /// e_D\[k\], the defender's energy before acting at k.
    pub defender_energy: f64,
    /// The number of components of G^D_k.
    pub groups: usize,
}

/// The value of one game, or the bracket [lower, upper] on it that the
/// bounded solver finds.
#[derive(Clone, Debug, PartialEq)]
pub struct GameValue {
    /// The step the game starts at.
    pub k: usize,
    /// Whose game it is in the non-uniform game form (`attacker` or
    /// `defender`); `None` for the game both players share.
    pub player: Option<String>,
    /// The attacker's equilibrium utility of the game.
    pub value: Option<f64>,
    /// A lower bound on it.
    pub lower: Option<f64>,
    /// An upper bound on it.
    pub upper: Option<f64>,
}

impl GameValue {
    /// The value of a game as `summary.json` records it.
    pub(crate) fn of(g: &GameSummary) -> Self {
        GameValue {
            k: g.k,
            player: g.player.map(|p| format!("{p:?}").to_ascii_lowercase()),
            value: g.value,
            lower: g.lower,
            upper: g.upper,
        }
    }
}

/// The public belief that one player is of one type, at each step.
#[derive(Clone, Debug, PartialEq)]
pub struct BeliefSeries {
    /// `attacker` or `defender`.
    pub player: String,
    /// The type's name.
    pub name: String,
    /// mu_k of the type before acting at k, for k = 0..K-1 (NaN where the
    /// run has none).
    pub values: Vec<f64>,
}

impl ReportData {
    /// The report of `run`, a run of `scenario` read from `file` (the
    /// scenario file as given, as `summary.json` records it), whose text
    /// is `scenario_text`.
    #[must_use]
    pub fn from_run(file: &str, scenario_text: &str, scenario: &Scenario, run: &Run) -> Self {
        let summary = Summary::new(file, scenario, run);
        let m = scenario.model.graph.m();
        let steps = run
            .steps
            .iter()
            .map(|s| StepData {
                k: s.k,
                status: (0..m).map(|e| EdgeStatus::of(&s.actions, e)).collect(),
                attacker_energy: decimal(s.attacker_energy),
                defender_energy: decimal(s.defender_energy),
                groups: s.outcome.groups,
            })
            .collect();
        let types = &scenario.types;
        let mut beliefs = Vec::new();
        for (player, declared, names) in [
            (
                "attacker",
                types.attacker.declared,
                types.attacker.types.iter().map(|t| t.name.clone()).collect::<Vec<_>>(),
            ),
            ("defender", types.defender.declared, types.defender.types.iter().map(|t| t.name.clone()).collect()),
        ] {
            if !declared {
                continue;
            }
            for (i, name) in names.into_iter().enumerate() {
                let values = run
                    .steps
                    .iter()
                    .map(|s| {
                        let belief = run.beliefs.get(s.k);
                        let p =
                            belief.and_then(|b| if player == "attacker" { &b.attacker } else { &b.defender }.get(i));
                        p.map_or(f64::NAN, |&v| v + 0.0)
                    })
                    .collect();
                beliefs.push(BeliefSeries { player: player.to_string(), name, values });
            }
        }
        ReportData::assemble(
            scenario,
            scenario_text,
            &summary,
            run.trajectory.iter().map(|x| x.iter().map(|v| v + 0.0).collect()).collect(),
            steps,
            beliefs,
        )
    }

    /// The page's data from what both sources give: the scenario and its
    /// text, the run's summary (naming the scenario file), its states,
    /// steps and beliefs; the layout and the texts are derived here.
    pub(crate) fn assemble(
        scenario: &Scenario,
        scenario_text: &str,
        summary: &Summary,
        trajectory: Vec<Vec<f64>>,
        steps: Vec<StepData>,
        beliefs: Vec<BeliefSeries>,
    ) -> Self {
        let placed = crate::layout(scenario);
        ReportData {
            name: run_name(&summary.scenario),
            scenario_file: summary.scenario.clone(),
            n: scenario.model.graph.n(),
            edges: scenario.model.graph.edges().to_vec(),
            positions: placed.points,
            layout: placed.method,
            trajectory,
            steps,
            games: summary.games.iter().map(GameValue::of).collect(),
            beliefs,
            summary: untimed_summary(summary, scenario),
            model: model_text(summary),
            scenario_text: scenario_text.to_string(),
        }
    }
}

/// An energy as `steps.csv` holds it (an exact decimal) read as a float.
fn decimal(e: rhgame::Energy) -> f64 {
    e.to_string().parse::<f64>().map_or(f64::NAN, |v| v + 0.0)
}

/// The run's name: the stem of the scenario file.
pub(crate) fn run_name(file: &str) -> String {
    Path::new(file).file_stem().map_or_else(|| file.to_string(), |s| s.to_string_lossy().into_owned())
}

/// The text summary without the solver's wall-clock seconds (the one value
/// that differs between two runs of a scenario; `summary.json` keeps it).
pub(crate) fn untimed_summary(summary: &Summary, scenario: &Scenario) -> String {
    let seconds = format!(", {:.3} s", summary.solver.seconds);
    summary
        .human(scenario)
        .lines()
        .map(|line| match line.strip_suffix(&seconds) {
            Some(rest) if line.starts_with("  solver: ") => rest,
            _ => line,
        })
        .fold(String::new(), |mut out, line| {
            out.push_str(line);
            out.push('\n');
            out
        })
}

/// The reading of the model as `summary.json` writes it, and the keys that
/// differ from the paper's reading.
pub(crate) fn model_text(summary: &Summary) -> String {
    let mut out = serde_json::to_string_pretty(&summary.model).unwrap_or_default();
    out.push('\n');
    let changed = summary.model.changed();
    if changed.is_empty() {
        out.push_str("(the paper's reading: every key at its default)\n");
    } else {
        out.push_str("changed from the paper's reading: ");
        out.push_str(&changed.join(", "));
        out.push('\n');
    }
    out
}
