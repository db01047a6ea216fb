//! What a run reports (docs/MODEL.md, "What a run reports"): the per-step table
//! `steps.csv`, the states `trajectory.csv` and the `summary.json` object,
//! plus a one-screen text summary. Observers of [`crate::rolling`] and the
//! CLI use these writers; nothing here touches the file system.
//!
//! The summary records what was computed, defaults included: the reading
//! of the model's open choices (docs/MODEL.md, "Model variants"), each
//! player's horizon and period ("Game forms") and the value of every game
//! solved. A general-sum game (docs/MODEL.md, "General-sum utilities") adds
//! the defender's utility r^D_k to the per-step table and its total to the
//! summary; a zero-sum game's files keep their columns. Private types
//! (docs/MODEL.md, "Incomplete information") add the public belief about
//! each type to the per-step table, and to the summary the types with
//! their priors and final posteriors, the seed and the belief each game
//! started from; a run without types writes the files it would without
//! them.
//!
//! The columns of the CSV files, their types and meanings, are those
//! [`crate::format::run`] describes; the keys of `summary.json` are the
//! fields of [`Summary`], each described by its doc comment. Numbers in the
//! CSV files are plain decimals: energies exact (fixed point), floats in
//! their shortest round-trip form, never in exponent notation.

use std::fmt::Write as _;
use std::io::Write;

use serde::{Deserialize, Serialize};

use crate::bits::Bits as _;
use crate::format::{self, Column, Value};
use crate::game::{GroupIndex, LastGame, Reading, Supply, Ties, WeightsScheme, ZState};
use crate::game::{Player, Timing};
use crate::incomplete::{Belief, PlayerTypes, Types};
use crate::rolling::{Run, StepRecord};
use crate::scenario::Scenario;
use crate::text::{count, float};

/// The columns of `steps.csv` for a run of `scenario`
/// ([`format::run::steps_columns`]): the defender's utility is the last
/// when the game is general-sum, then come the beliefs about the types of
/// each player that lists types.
#[must_use]
pub fn steps_columns(scenario: &Scenario) -> Vec<Column> {
    format::run::steps_columns(scenario.model.general.is_some(), &scenario.types)
}

/// The row of `steps.csv` for step `s` of `run`, a run of `scenario`, one
/// value per column of [`steps_columns`]. The beliefs are those of
/// `run.beliefs[s.k]`; a belief the run lacks is NaN.
#[must_use]
pub fn steps_row(scenario: &Scenario, run: &Run, s: &StepRecord) -> Vec<Value> {
    let graph = &scenario.model.graph;
    let general = scenario.model.general.is_some();
    let defender = general.then_some(Value::Float(s.outcome.defender_payoff));
    let row = [
        Value::Integer(s.k as i128),
        Value::EdgeSet(graph.format_edges(s.actions.strong)),
        Value::EdgeSet(graph.format_edges(s.actions.normal)),
        Value::EdgeSet(graph.format_edges(s.actions.recovered)),
        Value::Decimal(s.attacker_cost),
        Value::Decimal(s.defender_cost),
        Value::Decimal(s.attacker_energy),
        Value::Decimal(s.defender_energy),
        Value::Float(s.outcome.z),
        Value::Integer(i128::from(s.outcome.group_index)),
        Value::Integer(s.outcome.groups as i128),
        Value::Float(s.outcome.payoff),
    ];
    let belief = run.beliefs.get(s.k);
    let beliefs = belief_values(&scenario.types, belief).into_iter().map(Value::Float);
    row.into_iter().chain(defender).chain(beliefs).collect()
}

/// The probabilities of `belief` in the order of
/// [`format::run::belief_columns`]: each listed type of the attacker, then
/// of the defender, of a player that lists types; NaN for a type the
/// belief lacks.
fn belief_values(types: &Types, belief: Option<&Belief>) -> Vec<f64> {
    fn of(out: &mut Vec<f64>, declared: bool, count: usize, p: Option<&[f64]>) {
        if declared {
            out.extend((0..count).map(|i| p.and_then(|p| p.get(i)).map_or(f64::NAN, |&v| v + 0.0)));
        }
    }
    let mut out = Vec::new();
    of(&mut out, types.attacker.declared, types.attacker.len(), belief.map(|b| b.attacker.as_slice()));
    of(&mut out, types.defender.declared, types.defender.len(), belief.map(|b| b.defender.as_slice()));
    out
}

/// max - min of `x` (0 for no agents).
fn spread(x: &[f64]) -> f64 {
    if x.is_empty() {
        return 0.0;
    }
    x.iter().copied().fold(f64::NEG_INFINITY, f64::max) - x.iter().copied().fold(f64::INFINITY, f64::min)
}

/// Writes `steps.csv`: one row per step k ([`steps_row`]), the columns of
/// [`steps_columns`].
///
/// # Errors
/// Any I/O error of `out`.
pub fn write_steps_csv<W: Write>(out: W, scenario: &Scenario, run: &Run) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record(format::names(&steps_columns(scenario)))?;
    for s in &run.steps {
        w.write_record(steps_row(scenario, run, s).iter().map(Value::text))?;
    }
    w.flush()
}

/// Writes `trajectory.csv`: the columns of
/// [`format::run::trajectory_columns`], `k,x1,...,xn`, for k = 0..=K.
///
/// # Errors
/// Any I/O error of `out`.
pub fn write_trajectory_csv<W: Write>(out: W, run: &Run) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    let n = run.trajectory.first().map_or(0, Vec::len);
    w.write_record(format::names(&format::run::trajectory_columns(n)))?;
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
    /// `"exact"`, `"brute"` or `"bounded"`.
    pub name: String,
    /// The candidate edges per game (`game.candidates`), for a solver that
    /// reads them (the bounded solver).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub candidates: Option<usize>,
    /// Games solved.
    pub games: usize,
    /// Nodes searched over all games.
    pub nodes: u64,
    /// Wall-clock seconds in the solver (the only field that differs
    /// between two runs of the same scenario).
    pub seconds: f64,
}

/// The reading of the model a run used (docs/MODEL.md, "Model variants"):
/// every `[model]` key and the weights scheme, defaults included.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelSummary {
    /// `model.supply`.
    pub supply: Supply,
    /// `model.attacker_ties`.
    pub attacker_ties: Ties,
    /// `model.defender_ties`.
    pub defender_ties: Ties,
    /// `model.z_state`.
    pub z_state: ZState,
    /// `model.index`.
    pub index: GroupIndex,
    /// `model.last_game`.
    pub last_game: LastGame,
    /// `model.tie_tolerance`.
    pub tie_tolerance: f64,
    /// `graph.weights_scheme`.
    pub weights_scheme: WeightsScheme,
    /// `graph.weight_scale`.
    pub weight_scale: f64,
}

impl ModelSummary {
    /// The reading `reading` with weights from `scheme` times `scale`.
    #[must_use]
    pub fn new(reading: &Reading, scheme: WeightsScheme, scale: f64) -> Self {
        ModelSummary {
            supply: reading.supply,
            attacker_ties: reading.attacker_ties,
            defender_ties: reading.defender_ties,
            z_state: reading.z_state,
            index: reading.index,
            last_game: reading.last_game,
            tie_tolerance: reading.tie_tolerance,
            weights_scheme: scheme,
            weight_scale: scale,
        }
    }

    /// The `[model]` part, as a [`Reading`].
    #[must_use]
    pub fn reading(&self) -> Reading {
        Reading {
            supply: self.supply,
            attacker_ties: self.attacker_ties,
            defender_ties: self.defender_ties,
            z_state: self.z_state,
            index: self.index,
            last_game: self.last_game,
            tie_tolerance: self.tie_tolerance,
        }
    }

    /// The keys whose value is not the default, as `key = value` in key
    /// order ("supply = before_step"); empty for the paper's reading.
    #[must_use]
    pub fn changed(&self) -> Vec<String> {
        let default = ModelSummary::new(&Reading::default(), WeightsScheme::default(), 1.0);
        let mut out = Vec::new();
        let mut note = |key: &str, value: String, default: String| {
            if value != default {
                out.push(format!("{key} = {value}"));
            }
        };
        note("supply", self.supply.to_string(), default.supply.to_string());
        note("attacker_ties", self.attacker_ties.to_string(), default.attacker_ties.to_string());
        note("defender_ties", self.defender_ties.to_string(), default.defender_ties.to_string());
        note("z_state", self.z_state.to_string(), default.z_state.to_string());
        note("index", self.index.to_string(), default.index.to_string());
        note("last_game", self.last_game.to_string(), default.last_game.to_string());
        note("tie_tolerance", float(self.tie_tolerance), float(default.tie_tolerance));
        note("weights_scheme", self.weights_scheme.to_string(), default.weights_scheme.to_string());
        note("weight_scale", float(self.weight_scale), float(default.weight_scale));
        out
    }
}

/// A warning for each game whose anytime search reached `game.node_limit`
/// or `game.time_limit` before its first candidate level finished: its
/// lower bound is that of the attacker jamming nothing.
fn limit_warnings(scenario: &Scenario, run: &Run) -> Vec<String> {
    run.games
        .iter()
        .filter_map(|g| {
            let bracket = g.bracket?;
            let key = match bracket.stopped_by? {
                crate::solver::Stop::Nodes => "game.node_limit",
                crate::solver::Stop::Time => "game.time_limit",
                crate::solver::Stop::Gap | crate::solver::Stop::Exact => return None,
            };
            bracket.first_over.then(|| {
                format!(
                    "the game at step {} reached `{key}` before its first candidate level ({} edges) finished: \
                     its lower bound is that of no jamming",
                    g.start, scenario.candidates
                )
            })
        })
        .collect()
}

/// One game solved in a run: where it starts and its equilibrium values.
/// A solver that brackets a game's value rather than finding it reports
/// `lower`, `upper` and `gap` instead of `value`; absent fields are left
/// out of the JSON.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GameSummary {
    /// The step k the game starts at.
    pub k: usize,
    /// Whose game it is in the non-uniform game form (absent: the game both
    /// players share).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub player: Option<Player>,
    /// The attacker's equilibrium utility of the whole game, U^A_l.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub value: Option<f64>,
    /// The defender's equilibrium utility U^D_l, in a general-sum game only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub defender_value: Option<f64>,
    /// A lower bound on the attacker's value.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lower: Option<f64>,
    /// An upper bound on the attacker's value.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub upper: Option<f64>,
    /// The relative gap (upper - lower) / max(1, |upper|).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gap: Option<f64>,
    /// Nodes the game's anytime search visited (only in a run with
    /// `game.gap`, `game.time_limit` or `game.node_limit`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nodes: Option<u64>,
    /// Seconds the game's anytime search took (as `nodes`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seconds: Option<f64>,
    /// What ended the game's anytime search: `gap`, `time`, `nodes` or
    /// `exact` (as `nodes`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stopped_by: Option<crate::solver::Stop>,
    /// The public belief the game started from, mu_{t0} (only in a run
    /// with private types).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub belief: Option<BeliefSummary>,
}

/// The probability of each type of one player, in the order the types are
/// listed: in JSON an object from each type's name to its probability,
/// `{"strong": 0.5, "weak": 0.5}`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TypeProbabilities(pub Vec<(String, f64)>);

impl TypeProbabilities {
    /// The probabilities `p` of the types of `types`, by name (a type `p`
    /// lacks has NaN, written `null`).
    fn of<P>(types: &PlayerTypes<P>, p: &[f64]) -> Self {
        TypeProbabilities(
            types
                .types
                .iter()
                .enumerate()
                .map(|(i, t)| (t.name.clone(), p.get(i).map_or(f64::NAN, |&v| v + 0.0)))
                .collect(),
        )
    }

    /// The probability of the type named `name`.
    #[must_use]
    pub fn get(&self, name: &str) -> Option<f64> {
        self.0.iter().find(|(n, _)| n == name).map(|&(_, p)| p)
    }
}

impl Serialize for TypeProbabilities {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap as _;
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for (name, p) in &self.0 {
            map.serialize_entry(name, p)?;
        }
        map.end()
    }
}

impl<'de> Deserialize<'de> for TypeProbabilities {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl<'de> serde::de::Visitor<'de> for Visitor {
            type Value = TypeProbabilities;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("an object from type names to probabilities")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
                let mut out: Vec<(String, f64)> = Vec::new();
                while let Some((name, p)) = map.next_entry::<String, Option<f64>>()? {
                    if out.iter().any(|(n, _)| *n == name) {
                        return Err(serde::de::Error::custom(format!("type `{name}` twice")));
                    }
                    out.push((name, p.unwrap_or(f64::NAN)));
                }
                Ok(TypeProbabilities(out))
            }
        }
        deserializer.deserialize_map(Visitor)
    }
}

/// A public belief: for each player that lists types (docs/MODEL.md,
/// "Incomplete information"), the probability of each of its types; a
/// player without types is left out.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BeliefSummary {
    /// The probability of each attacker type.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub attacker: Option<TypeProbabilities>,
    /// The probability of each defender type.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub defender: Option<TypeProbabilities>,
}

impl BeliefSummary {
    /// `belief` under `types`, the players without types left out.
    fn new(types: &Types, belief: &Belief) -> Self {
        BeliefSummary {
            attacker: types.attacker.declared.then(|| TypeProbabilities::of(&types.attacker, &belief.attacker)),
            defender: types.defender.declared.then(|| TypeProbabilities::of(&types.defender, &belief.defender)),
        }
    }
}

/// One type of a player, in the summary of a run with private types.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TypeSummary {
    /// The type's name.
    pub name: String,
    /// Its prior probability, mu_0.
    pub prior: f64,
    /// Its final posterior, mu_K: the public belief after the last step.
    pub posterior: f64,
    /// True for the type nature drew (the player's `type`).
    #[serde(rename = "true")]
    pub is_true: bool,
}

/// The types of one player that lists types.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlayerTypesSummary {
    /// The name of the true type, the one nature drew.
    #[serde(rename = "true")]
    pub truth: String,
    /// Every type, in the order listed.
    pub types: Vec<TypeSummary>,
}

impl PlayerTypesSummary {
    /// The types of `types` with their final posteriors `posterior`.
    fn new<P>(types: &PlayerTypes<P>, posterior: &[f64]) -> Self {
        PlayerTypesSummary {
            truth: types.types.get(types.truth).map(|t| t.name.clone()).unwrap_or_default(),
            types: types
                .types
                .iter()
                .enumerate()
                .map(|(i, t)| TypeSummary {
                    name: t.name.clone(),
                    prior: t.prior + 0.0,
                    posterior: posterior.get(i).map_or(f64::NAN, |&p| p + 0.0),
                    is_true: i == types.truth,
                })
                .collect(),
        }
    }

    /// The text summary's words on the types: `strong (true) 0.50 -> 1.00,
    /// weak 0.50 -> 0.00`, each type's prior and final posterior.
    fn human(&self) -> String {
        let two = |p: f64| format!("{:.2}", p + 0.0);
        self.types
            .iter()
            .map(|t| {
                let mark = if t.is_true { " (true)" } else { "" };
                format!("{}{mark} {} -> {}", t.name, two(t.prior), two(t.posterior))
            })
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// Both players' types in the summary of a run with private types: each
/// player that lists types, with the true type, each type's prior and its
/// final posterior; a player without types is left out.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TypesSummary {
    /// The attacker's types.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub attacker: Option<PlayerTypesSummary>,
    /// The defender's types.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub defender: Option<PlayerTypesSummary>,
}

impl TypesSummary {
    /// The types of `types`, with the final belief `last` (the priors when
    /// there is none).
    fn new(types: &Types, last: Option<&Belief>) -> Self {
        let prior = types.prior();
        let last = last.unwrap_or(&prior);
        TypesSummary {
            attacker: types.attacker.declared.then(|| PlayerTypesSummary::new(&types.attacker, &last.attacker)),
            defender: types.defender.declared.then(|| PlayerTypesSummary::new(&types.defender, &last.defender)),
        }
    }
}

/// `summary.json`: its keys are these fields (and those of the structs
/// they hold), each meaning what its doc comment says.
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
    /// Each player's horizon and period (the same for both but in the
    /// non-uniform game form).
    pub timing: Timing,
    /// The reading of the model, defaults included.
    pub model: ModelSummary,
    /// `game.seed`, the random stream the true types draw their moves from
    /// (only in a run with private types).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// The players' types, priors, final posteriors and true types (only
    /// in a run with private types).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub types: Option<TypesSummary>,
    /// Steps simulated K.
    pub steps: usize,
    /// Sum of the applied utilities r_k, k = 0..K-1.
    pub total_applied_utility: f64,
    /// Sum of the defender's utilities r^D_k, in a general-sum game only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub total_defender_utility: Option<f64>,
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
    /// Warnings about the scenario (assumptions of the paper not met), the
    /// solver's remarks before its games (a search that will be long) and
    /// the games the anytime search left at no jamming.
    pub warnings: Vec<String>,
    /// Every game solved, in order.
    pub games: Vec<GameSummary>,
}

fn one_based(clusters: &[Vec<usize>]) -> Vec<Vec<usize>> {
    clusters.iter().map(|c| c.iter().map(|v| v + 1).collect()).collect()
}

impl Summary {
    /// The summary of `run`, a run of `scenario` read from `file`.
    #[must_use]
    pub fn new(file: &str, scenario: &Scenario, run: &Run) -> Self {
        let model = &scenario.model;
        let general = model.general.is_some();
        let (scheme, scale) = scenario.weights_scheme();
        let last = run.steps.last();
        let count = |f: fn(&crate::game::StepActions) -> u64| run.steps.iter().map(|s| f(&s.actions)).sum::<u64>();
        let types = scenario.types.declared().then_some(&scenario.types);
        // The true types' energies: those of the players' own parameters
        // without types.
        let attacker = types.and_then(|t| t.attacker.types.get(t.attacker.truth)).map_or(model.attacker, |t| t.params);
        let defender = types.and_then(|t| t.defender.types.get(t.defender.truth)).map_or(model.defender, |t| t.params);
        let (final_a, final_d) = last.map_or((attacker.kappa, defender.kappa), |s| {
            (s.attacker_energy - s.attacker_cost + attacker.rho, s.defender_energy - s.defender_cost + defender.rho)
        });
        Summary {
            scenario: file.to_string(),
            n: model.graph.n(),
            m: model.graph.m(),
            horizon: model.horizon,
            period: scenario.period,
            timing: scenario.timing,
            model: ModelSummary::new(&model.reading, scheme, scale),
            seed: types.map(|_| scenario.seed),
            types: types.map(|t| TypesSummary::new(t, run.beliefs.last())),
            steps: run.steps.len(),
            total_applied_utility: run.total_applied_utility() + 0.0,
            total_defender_utility: general
                .then(|| run.steps.iter().map(|s| s.outcome.defender_payoff).sum::<f64>() + 0.0),
            final_z: last.map_or(0.0, |s| s.outcome.z),
            final_groups: last.map_or(1, |s| s.outcome.groups),
            clusters_by_links: one_based(&run.clusters.by_links),
            clusters_by_state: one_based(&run.clusters.by_state),
            final_spread: spread(run.trajectory.last().map_or(&[][..], Vec::as_slice)) + 0.0,
            consensus: run.clusters.consensus(),
            actions: ActionTotals {
                strong: count(|a| u64::from(a.strong.count())),
                normal: count(|a| u64::from(a.normal.count())),
                recovered: count(|a| u64::from(a.recovered.count())),
            },
            final_attacker_energy: final_a.to_string(),
            final_defender_energy: final_d.to_string(),
            solver: SolverSummary {
                name: run.solver.to_string(),
                candidates: crate::solver::find(run.solver)
                    .is_some_and(|info| info.reads(crate::solver::Setting::Candidates))
                    .then_some(scenario.candidates),
                games: run.games.len(),
                nodes: run.nodes(),
                seconds: run.seconds(),
            },
            warnings: scenario
                .warnings
                .iter()
                .cloned()
                .chain(run.warnings.iter().cloned())
                .chain(limit_warnings(scenario, run))
                .collect(),
            games: run
                .games
                .iter()
                .map(|g| GameSummary {
                    k: g.start,
                    player: g.player,
                    value: g.bracket.is_none().then_some(g.value + 0.0),
                    defender_value: general.then_some(g.defender_value + 0.0),
                    lower: g.bracket.map(|b| b.lower + 0.0),
                    upper: g.bracket.map(|b| b.upper + 0.0),
                    gap: g.bracket.map(|b| b.gap() + 0.0),
                    nodes: g.bracket.and_then(|b| b.stopped_by).map(|_| g.nodes),
                    seconds: g.bracket.and_then(|b| b.stopped_by).map(|_| g.seconds + 0.0),
                    stopped_by: g.bracket.and_then(|b| b.stopped_by),
                    belief: types.and_then(|t| g.belief.as_ref().map(|b| BeliefSummary::new(t, b))),
                })
                .collect(),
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
        let changed = self.model.changed();
        if !changed.is_empty() {
            let _ = writeln!(out, "  model: {}", changed.join(", "));
        }
        if !self.timing.is_uniform() {
            let Timing { attacker: a, defender: d } = self.timing;
            let _ = writeln!(
                out,
                "  game form: attacker h = {}, T = {}; defender h = {}, T = {}",
                a.horizon, a.period, d.horizon, d.period
            );
        }
        if let Some(general) = &scenario.model.general {
            let own = general.defender;
            let _ = writeln!(
                out,
                "  general-sum: r^A = {} z - {} c - {} cost_A; r^D = -{} z + {} c - {} cost_D",
                float(scenario.model.a),
                float(scenario.model.b),
                float(general.attacker_cost_weight),
                float(own.a),
                float(own.b),
                float(own.cost_weight)
            );
        }
        if let Some(types) = &self.types {
            for (player, t) in [("attacker", &types.attacker), ("defender", &types.defender)] {
                if let Some(t) = t {
                    let _ = writeln!(out, "  types: {player} {}", t.human());
                }
            }
        }
        for w in &self.warnings {
            let _ = writeln!(out, "  warning: {w}");
        }
        let _ = writeln!(
            out,
            "  attacks: {} strong, {} normal (edge-steps); recoveries: {}",
            self.actions.strong, self.actions.normal, self.actions.recovered
        );
        let totals = match self.total_defender_utility {
            Some(d) => format!(
                "total utility: attacker {} (applied), defender {}",
                float(self.total_applied_utility),
                float(d)
            ),
            None => format!("total applied utility {}", float(self.total_applied_utility)),
        };
        let _ = writeln!(out, "  {totals}   final z {}   final groups {}", float(self.final_z), self.final_groups);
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
        out.push_str(&self.bracket_lines());
        out
    }

    /// The text summary's lines on the bounded solver's brackets and how
    /// its anytime searches stopped (empty for the other solvers).
    fn bracket_lines(&self) -> String {
        let mut out = String::new();
        if let Some((median, worst)) = self.gaps() {
            let _ = writeln!(
                out,
                "  bracket on the game values (bounded solver): relative gap median {:.2}%, worst {:.2}%",
                100.0 * median,
                100.0 * worst
            );
        }
        let stops = self.stops();
        if !stops.is_empty() {
            let parts: Vec<String> =
                stops.iter().map(|(stop, count)| format!("{count} by {}", stop.as_str())).collect();
            let _ = writeln!(out, "  stopped: {}", parts.join(", ").replace("by exact", "exact"));
        }
        out
    }

    /// How the games' anytime searches stopped, as counts by
    /// [`Stop`](crate::solver::Stop) in the order gap, time, nodes, exact
    /// (empty without an anytime search).
    #[must_use]
    pub fn stops(&self) -> Vec<(crate::solver::Stop, usize)> {
        use crate::solver::Stop;
        [Stop::Gap, Stop::Time, Stop::Nodes, Stop::Exact]
            .into_iter()
            .map(|stop| (stop, self.games.iter().filter(|g| g.stopped_by == Some(stop)).count()))
            .filter(|&(_, count)| count > 0)
            .collect()
    }

    /// The median and largest relative gap of the bounded solver's
    /// brackets (`None` for the other solvers).
    #[must_use]
    pub fn gaps(&self) -> Option<(f64, f64)> {
        let mut gaps: Vec<f64> = self.games.iter().filter_map(|g| g.gap).collect();
        gaps.sort_by(f64::total_cmp);
        let half = gaps.len() / 2;
        let median = match gaps.len() {
            0 => return None,
            len if len % 2 == 1 => gaps[half],
            _ => f64::midpoint(gaps[half - 1], gaps[half]),
        };
        Some((median, gaps[gaps.len() - 1]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
        // The paper's reading and game form are not announced.
        assert!(!human.contains("model:") && !human.contains("game form:") && !human.contains("general-sum"));
    }

    /// A 3-agent path over `steps` steps, with `extra` lines appended to
    /// the file (sections of their own, after [game]).
    fn path3(steps: usize, period: usize, extra: &str) -> Scenario {
        let text = format!(
            "[graph]\nn = 3\nkind = \"path\"\nweight = 0.2\n[initial]\nx = [1.0, 0.0, -1.0]\n\
             [attacker]\nkappa = 1\nrho = 1\nbeta = 0.5\nbeta_strong = 1\n\
             [defender]\nkappa = 1\nrho = 0.5\nbeta = 0.5\n\
             [game]\na = 1\nb = 0.5\nhorizon = 2\nperiod = {period}\nsteps = {steps}\n{extra}"
        );
        Scenario::from_toml_str(&text, "p3.toml").unwrap()
    }

    fn run_of(scenario: &Scenario) -> Run {
        crate::rolling::simulate(scenario, scenario.solver.build().as_ref(), &mut []).unwrap()
    }

    fn steps_rows(scenario: &Scenario, run: &Run) -> (Vec<String>, Vec<Vec<String>>) {
        let mut out = Vec::new();
        write_steps_csv(&mut out, scenario, run).unwrap();
        let mut reader = csv::Reader::from_reader(out.as_slice());
        let header = reader.headers().unwrap().iter().map(str::to_string).collect();
        let rows = reader.records().map(|r| r.unwrap().iter().map(str::to_string).collect()).collect();
        (header, rows)
    }

    #[test]
    fn the_summary_records_the_default_reading_timing_and_games() {
        let scenario = path3(5, 2, "");
        let run = run_of(&scenario);
        let summary = Summary::new("p3.toml", &scenario, &run);
        assert_eq!(summary.model.reading(), Reading::default());
        assert_eq!((summary.model.weights_scheme, summary.model.weight_scale), (WeightsScheme::Uniform, 1.0));
        assert!(summary.model.changed().is_empty());
        assert_eq!(summary.timing, Timing::uniform(2, 2));
        // Games start at t0 = 0, T, 2T, ... below K = 5.
        let starts: Vec<usize> = summary.games.iter().map(|g| g.k).collect();
        assert_eq!(starts, [0, 2, 4]);
        for (g, record) in summary.games.iter().zip(&run.games) {
            assert_eq!(g.value, Some(record.value));
            assert_eq!((g.player, g.defender_value, g.lower, g.upper, g.gap), (None, None, None, None, None));
        }
        // Zero-sum: no defender column or total, the JSON parses back.
        let (header, _) = steps_rows(&scenario, &run);
        assert_eq!(header, format::names(&format::run::STEPS));
        assert_eq!(summary.total_defender_utility, None);
        let json = summary.to_json();
        assert!(!json.contains("defender_utility") && !json.contains("defender_value"), "{json}");
        assert!(!json.contains("\"player\"") && !json.contains("\"lower\""), "{json}");
        assert_eq!(serde_json::from_str::<Summary>(&json).unwrap(), summary);
        let object: serde_json::Value = serde_json::from_str(&json).unwrap();
        let mut model: Vec<String> = object["model"].as_object().unwrap().keys().cloned().collect();
        let mut keys: Vec<String> = crate::scenario::keys()
            .iter()
            .filter_map(|k| k.key.strip_prefix("model.").map(str::to_string))
            .chain(["weights_scheme".to_string(), "weight_scale".to_string()])
            .collect();
        model.sort_unstable();
        keys.sort_unstable();
        assert_eq!(model, keys, "every [model] key and the weights scheme");
    }

    #[test]
    fn a_changed_reading_is_recorded_and_named() {
        let scenario =
            path3(3, 1, "[model]\nsupply = \"before_step\"\nattacker_ties = \"spend_at_end\"\ntie_tolerance = 0\n");
        let summary = Summary::new("p3.toml", &scenario, &run_of(&scenario));
        assert_eq!(summary.model.supply, Supply::BeforeStep);
        assert_eq!(summary.model.attacker_ties, Ties::SpendAtEnd);
        assert_eq!(summary.model.defender_ties, Ties::Paper);
        let json = summary.to_json();
        assert!(json.contains("\"supply\": \"before_step\""), "{json}");
        assert!(json.contains("\"tie_tolerance\": 0.0"), "{json}");
        let human = summary.human(&scenario);
        assert!(
            human.contains("\n  model: supply = before_step, attacker_ties = spend_at_end, tie_tolerance = 0\n"),
            "{human}"
        );
        // Weights from a scheme, scaled.
        let text = "[graph]\nn = 3\nkind = \"path\"\nweights_scheme = \"metropolis\"\nweight_scale = 0.5\n\
                    [initial]\nx = [1.0, 0.0, -1.0]\n[attacker]\nkappa = 1\nrho = 1\nbeta = 0.5\nbeta_strong = 1\n\
                    [defender]\nkappa = 1\nrho = 0.5\nbeta = 0.5\n[game]\na = 1\nb = 0\nhorizon = 1\nsteps = 2\n";
        let scenario = Scenario::from_toml_str(text, "m.toml").unwrap();
        let summary = Summary::new("m.toml", &scenario, &run_of(&scenario));
        assert_eq!((summary.model.weights_scheme, summary.model.weight_scale), (WeightsScheme::Metropolis, 0.5));
        assert!(summary.human(&scenario).contains("\n  model: weights_scheme = metropolis, weight_scale = 0.5\n"));
        // A key set on the table again (as a sweep does) is the one recorded.
        let swept = scenario.with_values(&[("graph.weights_scheme", toml::Value::from("out_degree"))]).unwrap();
        assert_eq!(swept.weights_scheme(), (WeightsScheme::OutDegree, 0.5));
    }

    #[test]
    fn general_sum_runs_report_the_defender_utility() {
        let scenario = path3(4, 1, "");
        let general = scenario
            .with_values(&[
                ("defender.a", toml::Value::Float(0.5)),
                ("defender.cost_weight", toml::Value::Float(2.0)),
                ("attacker.cost_weight", toml::Value::Float(0.25)),
            ])
            .unwrap();
        let run = run_of(&general);
        let (header, rows) = steps_rows(&general, &run);
        assert_eq!(header.len(), format::run::STEPS.len() + 1);
        assert_eq!(header.last().map(String::as_str), Some("defender_utility"));
        let col = |name: &str| header.iter().position(|h| h == name).unwrap();
        let mut total = 0.0;
        for row in &rows {
            let num = |name: &str| row[col(name)].parse::<f64>().unwrap();
            // docs/MODEL.md: r^D = -a_D z + b_D c - w_D cost_D, here a_D = 0.5,
            // b_D = b_A = 0.5, w_D = 2; r^A = a z - b c - w_A cost_A.
            let r_d = -0.5 * num("z") + 0.5 * num("c") - 2.0 * num("defender_cost");
            let r_a = num("z") - 0.5 * num("c") - 0.25 * num("attacker_cost");
            assert!((num("defender_utility") - r_d).abs() < 1e-12, "{row:?}");
            assert!((num("applied_utility") - r_a).abs() < 1e-12, "{row:?}");
            total += num("defender_utility");
        }
        let summary = Summary::new("g.toml", &general, &run);
        let got = summary.total_defender_utility.unwrap();
        assert!((got - total).abs() < 1e-12 * total.abs().max(1.0), "{got} vs {total}");
        assert!(summary.games.iter().zip(&run.games).all(|(g, r)| g.defender_value == Some(r.defender_value)));
        assert_eq!(serde_json::from_str::<Summary>(&summary.to_json()).unwrap(), summary);
        let human = summary.human(&general);
        assert!(human.contains("\n  general-sum: r^A = 1 z - 0.5 c - 0.25 cost_A; r^D = -0.5 z + 0.5 c - 2 cost_D\n"));
        assert!(human.contains(&format!(
            "\n  total utility: attacker {} (applied), defender {}   final z",
            float(summary.total_applied_utility),
            float(got)
        )));
    }

    #[test]
    fn the_non_uniform_form_names_each_players_games() {
        let scenario = path3(4, 1, "").with_values(&[("attacker.horizon", toml::Value::Integer(1))]).unwrap();
        let run = run_of(&scenario);
        let summary = Summary::new("n.toml", &scenario, &run);
        assert_eq!(summary.timing.attacker, crate::game::Clock { horizon: 1, period: 1 });
        assert_eq!(summary.timing.defender, crate::game::Clock { horizon: 2, period: 1 });
        // Both players recompute at every step: one game each per step.
        let games: Vec<(usize, Option<Player>)> = summary.games.iter().map(|g| (g.k, g.player)).collect();
        let expected: Vec<(usize, Option<Player>)> =
            (0..4).flat_map(|k| [(k, Some(Player::Attacker)), (k, Some(Player::Defender))]).collect();
        assert_eq!(games, expected);
        let json = summary.to_json();
        assert!(json.contains("\"player\": \"attacker\"") && json.contains("\"player\": \"defender\""));
        assert_eq!(serde_json::from_str::<Summary>(&json).unwrap(), summary);
        let human = summary.human(&scenario);
        assert!(human.contains("\n  game form: attacker h = 1, T = 1; defender h = 2, T = 1\n"), "{human}");
    }

    /// `path3` with two attacker types, `strong` (the true one, the
    /// scenario's own energies) and `weak` (no energy at all), of prior 1/2
    /// each, and a defender without types: exact solver, seed 7.
    fn typed_path3(steps: usize) -> Scenario {
        use crate::incomplete::{PlayerTypes, TypeOf};
        let mut scenario = path3(steps, 1, "solver = \"exact\"\n");
        let strong = scenario.model.attacker;
        let weak = crate::game::AttackerParams { kappa: crate::Energy::ZERO, rho: crate::Energy::ZERO, ..strong };
        scenario.types.attacker = PlayerTypes {
            types: vec![
                TypeOf { name: "strong".to_string(), prior: 0.5, params: strong },
                TypeOf { name: "weak".to_string(), prior: 0.5, params: weak },
            ],
            truth: 0,
            declared: true,
        };
        scenario.seed = 7;
        scenario
    }

    #[test]
    fn a_run_with_types_reports_the_beliefs() {
        let scenario = typed_path3(4);
        let run = run_of(&scenario);
        assert_eq!(run.beliefs.len(), 5);

        // steps.csv: the two attacker belief columns after the others, mu_k per row.
        let (header, rows) = steps_rows(&scenario, &run);
        let mut expected: Vec<String> = format::run::STEPS.iter().map(|c| c.name.to_string()).collect();
        expected.extend(["belief_attacker_strong".to_string(), "belief_attacker_weak".to_string()]);
        assert_eq!(header, expected);
        assert_eq!(rows.len(), 4);
        for (k, row) in rows.iter().enumerate() {
            let beliefs: Vec<f64> = row[12..].iter().map(|c| c.parse().unwrap()).collect();
            assert_eq!(beliefs, run.beliefs[k].attacker, "row {k}");
            let total: f64 = beliefs.iter().sum();
            assert!((total - 1.0).abs() < 1e-9, "row {k}: {total}");
        }
        assert_eq!(rows[0][12..], ["0.5", "0.5"]);
        // The weak type has no energy: the first attack tells them apart.
        let last = &run.beliefs[4].attacker;
        assert_eq!(last, &[1.0, 0.0], "{:?}", run.beliefs);

        // summary.json: the seed, the types and each game's starting belief.
        let summary = Summary::new("t.toml", &scenario, &run);
        assert_eq!(summary.seed, Some(7));
        let types = summary.types.as_ref().unwrap();
        assert_eq!(types.defender, None);
        let attacker = types.attacker.as_ref().unwrap();
        assert_eq!(attacker.truth, "strong");
        let listed: Vec<(&str, f64, f64, bool)> =
            attacker.types.iter().map(|t| (t.name.as_str(), t.prior, t.posterior, t.is_true)).collect();
        assert_eq!(listed, [("strong", 0.5, 1.0, true), ("weak", 0.5, 0.0, false)]);
        assert_eq!(summary.games.len(), run.games.len());
        for (g, record) in summary.games.iter().zip(&run.games) {
            assert_eq!(g.value, Some(record.value));
            let belief = g.belief.as_ref().unwrap();
            assert_eq!(belief.defender, None);
            let start = &record.belief.as_ref().unwrap().attacker;
            let probabilities = belief.attacker.as_ref().unwrap();
            assert_eq!(probabilities.0, [("strong".to_string(), start[0]), ("weak".to_string(), start[1])]);
            assert_eq!(probabilities.get("weak"), Some(start[1]));
        }
        let json = summary.to_json();
        assert_eq!(serde_json::from_str::<Summary>(&json).unwrap(), summary);
        let object: serde_json::Value = serde_json::from_str(&json).unwrap();
        assert_eq!(object["seed"], 7);
        assert_eq!(
            object["types"],
            serde_json::json!({"attacker": {"true": "strong", "types": [
                {"name": "strong", "prior": 0.5, "posterior": 1.0, "true": true},
                {"name": "weak", "prior": 0.5, "posterior": 0.0, "true": false},
            ]}})
        );
        assert_eq!(object["games"][0]["belief"], serde_json::json!({"attacker": {"strong": 0.5, "weak": 0.5}}));
        assert!(object["games"][0]["value"].is_f64());
        // The types are listed in their order, not by name.
        let at = |s: &str| json.find(s).unwrap();
        assert!(at("\"strong\": 0.5") < at("\"weak\": 0.5"), "{json}");
        // The energy left is the true type's.
        let step = run.steps.last().unwrap();
        let left = step.attacker_energy - step.attacker_cost + scenario.model.attacker.rho;
        assert_eq!(summary.final_attacker_energy, left.to_string());

        // The text summary: prior -> final posterior, the true type marked.
        let human = summary.human(&scenario);
        assert!(human.contains("\n  types: attacker strong (true) 0.50 -> 1.00, weak 0.50 -> 0.00\n"), "{human}");
        assert!(!human.contains("types: defender"), "{human}");
    }

    #[test]
    fn a_type_the_truth_and_the_energy_left_are_those_of_the_true_type() {
        // The weak type is the true one: its energy (none) is what is left.
        let mut scenario = typed_path3(2);
        scenario.types.attacker.truth = 1;
        let run = run_of(&scenario);
        assert!(run.steps.iter().all(|s| s.actions.strong.count() + s.actions.normal.count() == 0));
        let summary = Summary::new("t.toml", &scenario, &run);
        assert_eq!(summary.final_attacker_energy, "0");
        let attacker = summary.types.as_ref().unwrap().attacker.as_ref().unwrap();
        assert_eq!(attacker.truth, "weak");
        assert!(summary.human(&scenario).contains("  types: attacker strong 0.50 -> "));
        assert!(summary.human(&scenario).contains(", weak (true) 0.50 -> "));
    }

    #[test]
    fn a_run_without_types_reports_no_beliefs() {
        let scenario = path3(4, 1, "");
        assert!(!scenario.types.declared());
        let run = run_of(&scenario);
        assert!(run.beliefs.is_empty());
        let (header, rows) = steps_rows(&scenario, &run);
        assert_eq!(header, format::names(&format::run::STEPS));
        assert!(rows.iter().all(|r| r.len() == format::run::STEPS.len()));
        assert!(!header.iter().any(|h| h.starts_with("belief")));
        let summary = Summary::new("p3.toml", &scenario, &run);
        assert_eq!((summary.seed, summary.types.as_ref()), (None, None));
        assert!(summary.games.iter().all(|g| g.belief.is_none()));
        let json = summary.to_json();
        assert!(!json.contains("\"seed\"") && !json.contains("\"types\"") && !json.contains("belief"), "{json}");
        assert!(!summary.human(&scenario).contains("types:"));
    }

    #[test]
    fn type_probabilities_read_back_in_their_order() {
        let text = r#"{"k": 0, "value": 1.0, "belief": {"attacker": {"weak": 0.25, "strong": 0.75}}}"#;
        let game: GameSummary = serde_json::from_str(text).unwrap();
        let belief = game.belief.as_ref().unwrap();
        let attacker = belief.attacker.as_ref().unwrap();
        assert_eq!(attacker.0, [("weak".to_string(), 0.25), ("strong".to_string(), 0.75)]);
        assert_eq!(belief.defender, None);
        assert_eq!(
            serde_json::to_string(&game).unwrap(),
            r#"{"k":0,"value":1.0,"belief":{"attacker":{"weak":0.25,"strong":0.75}}}"#
        );
        for bad in [
            r#"{"k": 0, "belief": {"attacker": {"a": 0.5, "a": 0.5}}}"#,
            r#"{"k": 0, "belief": {"attacker": [0.5, 0.5]}}"#,
            r#"{"k": 0, "belief": {"nature": {"a": 1}}}"#,
            r#"{"k": 0, "belief": {"attacker": {"a": "half"}}}"#,
        ] {
            assert!(serde_json::from_str::<GameSummary>(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn bracketed_game_values_have_their_own_fields() {
        let text = r#"{"k": 3, "lower": 1.5, "upper": 2.0, "gap": 0.5}"#;
        let game: GameSummary = serde_json::from_str(text).unwrap();
        assert_eq!((game.k, game.value, game.lower, game.upper, game.gap), (3, None, Some(1.5), Some(2.0), Some(0.5)));
        assert_eq!(serde_json::to_string(&game).unwrap(), r#"{"k":3,"lower":1.5,"upper":2.0,"gap":0.5}"#);
        assert!(serde_json::from_str::<GameSummary>(r#"{"k": 3, "bound": 1}"#).is_err());
    }
}
