//! Scenario files (TOML): raw parsing, then validation into a [`Scenario`]
//! the rest of the library trusts (paper Secs. 2-4 parameters; docs/MODEL.md).
//!
//! The text is parsed once into a span-carrying TOML tree, then checked in
//! four passes, and the first problem found is reported:
//! 1. TOML syntax (with line and column);
//! 2. unknown sections and keys (with the nearest valid spelling);
//! 3. missing required keys;
//! 4. types and values, section by section in the order of the file, then
//!    the checks that involve several keys (the network, the length of
//!    `initial.x`, `1 <= T <= h`, the energy ever available).
//!
//! The keys, what they need, how they are read and their defaults are
//! declared once, in the schema table of `scenario/schema.rs` ([`keys`]
//! lists them, with the graph families `graph.kind` names);
//! `scenario/read.rs` holds the typed value readers, `scenario/types.rs`
//! the tables of the players' private types (`[[attacker.types]]`),
//! `scenario/check.rs` the checks across keys and `scenario/checker.rs` the
//! checker they share and its errors. Every error names the file,
//! the dotted key and the fix; nothing deeper in the library re-checks the
//! input.
//!
//! A scenario can also be built in code from a TOML table
//! ([`Scenario::from_table`]), with the same checks and messages (without
//! line numbers), and a checked scenario keeps its table so that keys can be
//! changed and checked again ([`Scenario::with_values`]), as sweeps do for
//! each grid point; a key of one type, `attacker.types.NAME.KEY`, is set in
//! the table of the type named NAME.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use toml::de::{DeTable, DeValue};

use crate::game::{AttackerParams, Clock, DefenderParams, GeneralSum, Model, Reading, Timing, Utility, WeightsScheme};
use crate::graph::Graph;
use crate::input::{a_type, in_file_order, io_reason};
use crate::rolling::RunSpec;

mod check;
mod checker;
mod graph_file;
mod network;
mod read;
mod schema;
mod types;

pub use checker::ScenarioError;
use checker::{At, Checker, Res};
use read::Values;
pub(crate) use schema::column_type;
pub use schema::{DEFAULT_MAX_NODES, KeyDoc, MAX_TYPES, MIN_MAX_MEMORY, keys};
use schema::{Need, SECTIONS, Section};

/// Default `game.max_memory`: memory budget of the solvers per run, 4GiB.
pub use crate::solver::DEFAULT_MAX_MEMORY;

/// A checked scenario: every invariant of docs/MODEL.md holds.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// The game's rules (graph, weights, horizon, budgets).
    pub model: Model,
    /// Initial states x\[0\], length n.
    pub x0: Vec<f64>,
    /// Game period T (1 <= T <= h).
    pub period: usize,
    /// Each player's horizon and period (both (h, T) unless the game form
    /// is non-uniform).
    pub timing: Timing,
    /// Number of simulated steps K (>= 1).
    pub steps: usize,
    /// Which solver to use.
    pub solver: crate::solver::SolverKind,
    /// How many edges the bounded solver lets the attacker jam in each
    /// game (`game.candidates`).
    pub candidates: usize,
    /// The bounded solver's anytime search (`game.gap`, `game.time_limit`,
    /// `game.node_limit`; all `None` when not given).
    pub anytime: crate::solver::Anytime,
    /// W: the link clusters are the components of the union of `G^D_k` over
    /// the last W steps (>= 1, default 10).
    pub cluster_window: usize,
    /// State clusters: agents whose final states differ by at most this
    /// times the initial spread (single linkage; default 1e-3).
    pub cluster_tol: f64,
    /// Search budget per game, in nodes.
    pub max_nodes: u64,
    /// Memory budget of the solvers per run, in bytes (>= 1MiB, default
    /// [`DEFAULT_MAX_MEMORY`]).
    pub max_memory: u64,
    /// Each player's types (docs/MODEL.md, "Incomplete information");
    /// one type per player, known to both, when the scenario lists none.
    pub types: crate::incomplete::Types,
    /// `game.seed`: the random stream the true types draw their moves from
    /// (default 0).
    pub seed: u64,
    /// Non-fatal remarks (the paper's assumptions that do not hold).
    pub warnings: Vec<String>,
    /// Where the scenario was read from: its TOML table, its name and
    /// directory ([`Scenario::table`], [`Scenario::with_values`]).
    /// `Origin::default()` for a scenario built in code.
    pub origin: Origin,
}

impl<'a> From<&'a Scenario> for RunSpec<'a> {
    fn from(scenario: &'a Scenario) -> Self {
        scenario.spec()
    }
}

/// Where a checked scenario came from: the TOML table it was checked from,
/// the name its messages give it and the directory its relative paths
/// (`graph.file`) resolve against.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Origin {
    /// The table as given; shared by the scenarios derived from it.
    base: Arc<toml::Table>,
    /// Keys set on top of `base`, in order (later ones win).
    values: Vec<(String, toml::Value)>,
    name: String,
    dir: Option<PathBuf>,
}

impl Origin {
    /// The file or name that messages give the scenario.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The directory relative paths resolve against (`None`: the current
    /// directory).
    #[must_use]
    pub fn dir(&self) -> Option<&Path> {
        self.dir.as_deref()
    }

    /// The table with every value set (a value that cannot be set, a key
    /// of a type the table does not list, is left out).
    fn table(&self) -> toml::Table {
        self.build().0
    }

    /// The table with every value set, and the first key that could not be
    /// set with the message saying why.
    fn build(&self) -> (toml::Table, Option<(String, String)>) {
        let mut table = (*self.base).clone();
        let mut failed = None;
        for (key, value) in &self.values {
            if let Err(message) = set_key(&mut table, key, value.clone()) {
                failed = failed.or(Some((key.clone(), message)));
            }
        }
        (table, failed)
    }

    /// The value of `section.key`, as set last.
    pub(crate) fn get(&self, dotted: &str) -> Option<&toml::Value> {
        match self.values.iter().rev().find(|(k, _)| k == dotted) {
            Some((_, v)) => Some(v),
            None => get_key(&self.base, dotted),
        }
    }

    /// The value of `section.key` in the table as given, before any value
    /// was set.
    pub(crate) fn base_get(&self, dotted: &str) -> Option<&toml::Value> {
        get_key(&self.base, dotted)
    }

    /// Sets `section.key` (a key that [`check_key`] accepts) without
    /// checking the scenario again: for values the caller has checked.
    pub(crate) fn set(&mut self, dotted: &str, value: toml::Value) {
        self.values.push((dotted.to_string(), value));
    }
}

/// The value at a dotted path of a table; in an array of tables (a
/// player's types), a part of the path names the table whose `name` it is
/// (`attacker.types.weak.kappa`).
pub(crate) fn get_key<'a>(table: &'a toml::Table, dotted: &str) -> Option<&'a toml::Value> {
    let mut parts = dotted.split('.');
    let mut value = table.get(parts.next()?)?;
    for part in parts {
        value = match value {
            toml::Value::Table(inner) => inner.get(part)?,
            toml::Value::Array(items) => items.iter().find(|item| is_named(item, part))?,
            _ => return None,
        };
    }
    Some(value)
}

/// True when `item` is a table whose `name` is `name`.
fn is_named(item: &toml::Value, name: &str) -> bool {
    item.get("name").and_then(toml::Value::as_str) == Some(name)
}

/// Sets the value at a dotted path of a table, making the tables on the way
/// (and replacing what is not a table). A key of one type,
/// `attacker.types.NAME.KEY`, is set in the table of `attacker.types` whose
/// `name` is NAME; the message says why when there is none.
fn set_key(table: &mut toml::Table, dotted: &str, value: toml::Value) -> Result<(), String> {
    if let Some((player, name, key)) = schema::split_type_key(dotted) {
        let types = table.get_mut(player).and_then(|t| t.get_mut("types"));
        let listed: Vec<String> = match types.as_deref() {
            Some(toml::Value::Array(items)) => {
                items.iter().filter_map(|i| i.get("name").and_then(toml::Value::as_str)).map(str::to_string).collect()
            }
            _ => Vec::new(),
        };
        let found = types
            .and_then(toml::Value::as_array_mut)
            .and_then(|items| items.iter_mut().find(|item| is_named(item, name)))
            .and_then(toml::Value::as_table_mut);
        if let Some(found) = found {
            found.insert(key.to_string(), value);
            return Ok(());
        }
        let quoted: Vec<String> = listed.iter().map(|n| format!("\"{n}\"")).collect();
        return Err(if quoted.is_empty() {
            format!("`{dotted}` names the type \"{name}\", but the scenario has no `{player}.types`")
        } else {
            format!(
                "`{dotted}` names the type \"{name}\", but `{player}.types` has no type of that name; its types are {}",
                quoted.join(", ")
            )
        });
    }
    set_path(table, dotted, value);
    Ok(())
}

/// Sets the value at a dotted path of a table, making the tables on the way
/// (and replacing what is not a table).
fn set_path(table: &mut toml::Table, dotted: &str, value: toml::Value) {
    match dotted.split_once('.') {
        None => {
            table.insert(dotted.to_string(), value);
        }
        Some((head, rest)) => {
            let entry = table.entry(head.to_string()).or_insert_with(|| toml::Value::Table(toml::Table::new()));
            if !entry.is_table() {
                *entry = toml::Value::Table(toml::Table::new());
            }
            if let toml::Value::Table(inner) = entry {
                set_path(inner, rest, value);
            }
        }
    }
}

impl Scenario {
    /// What a simulation of the scenario runs: its game, initial states,
    /// clocks, steps, budgets and cluster readings, for
    /// [`crate::rolling::simulate`] (which also takes the scenario itself).
    #[must_use]
    pub fn spec(&self) -> RunSpec<'_> {
        RunSpec {
            model: &self.model,
            x0: &self.x0,
            period: self.period,
            timing: self.timing,
            steps: self.steps,
            candidates: self.candidates,
            anytime: self.anytime,
            cluster_window: self.cluster_window,
            cluster_tol: self.cluster_tol,
            max_nodes: self.max_nodes,
            max_memory: self.max_memory,
            types: self.types.declared().then_some(&self.types),
            seed: self.seed,
        }
    }

    /// Reads and validates a scenario file; `graph.file` is relative to its
    /// directory.
    ///
    /// # Errors
    /// [`ScenarioError`] naming the file, the key and the problem.
    pub fn load(path: &Path) -> Result<Self, ScenarioError> {
        let file = path.display().to_string();
        match std::fs::read_to_string(path) {
            Ok(text) => Self::from_toml_str_in(&text, &file, path.parent().unwrap_or(Path::new(""))),
            Err(e) => {
                Err(ScenarioError { file, key: None, message: format!("cannot read scenario file: {}", io_reason(&e)) })
            }
        }
    }

    /// Validates scenario text; `file` names it in messages, and
    /// `graph.file` is relative to the current directory.
    ///
    /// # Errors
    /// [`ScenarioError`] naming the file, the key and the problem.
    pub fn from_toml_str(text: &str, file: &str) -> Result<Self, ScenarioError> {
        Self::check_text(text, file, None)
    }

    /// Validates scenario text whose `graph.file` is relative to `dir`.
    ///
    /// # Errors
    /// [`ScenarioError`] naming the file, the key and the problem.
    pub fn from_toml_str_in(text: &str, file: &str, dir: &Path) -> Result<Self, ScenarioError> {
        Self::check_text(text, file, Some(dir))
    }

    fn check_text(text: &str, file: &str, dir: Option<&Path>) -> Result<Self, ScenarioError> {
        let mut scenario = Checker { text, file, lines: true, dir }.check()?;
        let table: toml::Table = toml::from_str(text).map_err(|e| ScenarioError {
            file: file.to_string(),
            key: None,
            message: format!("TOML syntax error: {}", e.message()),
        })?;
        scenario.origin = Origin {
            base: Arc::new(table),
            values: Vec::new(),
            name: file.to_string(),
            dir: dir.map(Path::to_path_buf),
        };
        Ok(scenario)
    }

    /// Validates a scenario given as a TOML table (built in code rather than
    /// read from a file), with the same checks and messages as a file;
    /// `name` names it in messages, which cite no line numbers, and
    /// `graph.file` is relative to `dir` (`None`: the current directory).
    ///
    /// # Errors
    /// [`ScenarioError`] naming `name`, the key and the problem.
    pub fn from_table(table: &toml::Table, name: &str, dir: Option<&Path>) -> Result<Self, ScenarioError> {
        let origin = Origin {
            base: Arc::new(table.clone()),
            values: Vec::new(),
            name: name.to_string(),
            dir: dir.map(Path::to_path_buf),
        };
        Ok(Self::from_origin(origin)?.0)
    }

    /// Checks the scenario of `origin`; also returns its TOML text.
    pub(crate) fn from_origin(origin: Origin) -> Result<(Self, String), ScenarioError> {
        let fail = |message: String| ScenarioError { file: origin.name.clone(), key: None, message };
        let (table, failed) = origin.build();
        if let Some((key, message)) = failed {
            return Err(ScenarioError { file: origin.name.clone(), key: Some(key), message });
        }
        let text = toml::to_string(&table).map_err(|e| fail(format!("cannot be written as TOML: {e}")))?;
        let checker = Checker { text: &text, file: &origin.name, lines: false, dir: origin.dir.as_deref() };
        let mut scenario = checker.check()?;
        scenario.origin = origin;
        Ok((scenario, text))
    }

    /// The scenario's TOML table, with every value set: what
    /// [`Scenario::from_table`] would check again (comments and the order
    /// of the file are not kept).
    #[must_use]
    pub fn table(&self) -> toml::Table {
        self.origin.table()
    }

    /// How the edge weights were derived: `graph.weights_scheme` and
    /// `graph.weight_scale` as checked, or their defaults (`uniform`, 1)
    /// when the scenario does not set them, as for a scenario built in code
    /// without a table, whose weights are those of its graph.
    #[must_use]
    pub fn weights_scheme(&self) -> (WeightsScheme, f64) {
        let scheme = self
            .origin
            .get("graph.weights_scheme")
            .and_then(toml::Value::as_str)
            .and_then(|s| s.parse().ok())
            .unwrap_or_default();
        #[expect(clippy::cast_precision_loss, reason = "a checked scale written as an integer is small")]
        let scale = match self.origin.get("graph.weight_scale") {
            Some(toml::Value::Float(f)) => *f,
            Some(toml::Value::Integer(i)) => *i as f64,
            _ => 1.0,
        };
        (scheme, scale)
    }

    /// The scenario's table as TOML text.
    #[must_use]
    pub fn to_toml_string(&self) -> String {
        // The table was written as TOML when it was checked, so it can be again.
        toml::to_string(&self.origin.table()).unwrap_or_default()
    }

    /// The scenario with the given keys (`("game.horizon", 3.into())`) set
    /// to new values, checked again as a whole; the other keys, the name
    /// and the directory stay. A key of one type,
    /// `("attacker.types.weak.kappa", 0.5.into())`, sets that key in the
    /// table of `attacker.types` named `weak`.
    ///
    /// # Errors
    /// [`ScenarioError`] for an unknown key (with the nearest valid
    /// spelling), a key of a type the scenario does not list, or a scenario
    /// that the new values make invalid; messages cite no line numbers.
    pub fn with_values<K: AsRef<str>>(&self, values: &[(K, toml::Value)]) -> Result<Self, ScenarioError> {
        let mut origin = self.origin.clone();
        origin.extend(values)?;
        Ok(Self::from_origin(origin)?.0)
    }
}

impl Origin {
    /// The origin of `table` (shared), named `name`, relative to `dir`.
    pub(crate) fn new(table: Arc<toml::Table>, name: &str, dir: Option<&Path>) -> Self {
        Origin { base: table, values: Vec::new(), name: name.to_string(), dir: dir.map(Path::to_path_buf) }
    }

    /// Sets the given keys, refusing the unknown ones.
    pub(crate) fn extend<K: AsRef<str>>(&mut self, values: &[(K, toml::Value)]) -> Result<(), ScenarioError> {
        for (key, value) in values {
            let key = key.as_ref();
            check_key(key).map_err(|message| ScenarioError {
                file: self.name.clone(),
                key: Some(key.to_string()),
                message,
            })?;
            self.values.push((key.to_string(), value.clone()));
        }
        Ok(())
    }
}

/// Checks that `dotted` (`section.key`, such as `game.a`) names a key of
/// scenario files, for tools that set keys programmatically (sweeps).
///
/// # Errors
/// The message a scenario file with that key would get, with the nearest
/// valid spelling when there is one.
pub fn check_key(dotted: &str) -> Result<(), String> {
    schema::check_key(dotted)
}

impl Checker<'_> {
    fn check(&self) -> Res<Scenario> {
        let doc = DeTable::parse(self.text).map_err(|e| self.syntax_error(&e))?;
        let sections = self.sections(doc.get_ref())?;
        self.check_unknown_keys(&sections)?;
        self.check_missing_keys(&sections)?;
        let mut values = Values::default();
        for (section, table) in &sections {
            for (name, _, value) in in_file_order(table) {
                let Some(spec) = section.key(name) else { continue };
                let dotted = format!("{}.{name}", section.name);
                let label = format!("`{dotted}`");
                let at = At { key: &dotted, label: &label, span: value.span() };
                self.read_value(&mut values, &at, spec.kind, value.get_ref())?;
            }
        }
        for section in SECTIONS {
            values.fill_defaults(section.name, section.keys);
        }
        for section in SECTIONS {
            values.fill_same_as(section.name, section.keys);
        }
        self.check_family_keys(&mut values)?;
        let file = self.read_graph_file(&mut values)?;
        let mut graph = None;
        for (section, _) in &sections {
            match section.name {
                "graph" => graph = Some(self.build_graph(&values, file.as_ref())?),
                "initial" => self.check_states(&values)?,
                "attacker" | "defender" => {
                    self.check_budget(&values, section.name)?;
                    self.check_clock(&values, section.name)?;
                    self.check_types(&values, section.name)?;
                }
                "model" => self.check_model(&values)?,
                _ => self.check_period(&values)?,
            }
        }
        let graph = match graph {
            Some(g) => g,
            None => self.build_graph(&values, file.as_ref())?,
        };
        self.assemble(&values, graph)
    }

    // -- pass 2: unknown sections and keys ------------------------------------

    /// The known sections present, in file order; rejects unknown top-level
    /// keys and sections that are not tables.
    fn sections<'d, 'i>(&self, doc: &'d DeTable<'i>) -> Res<Vec<(&'static Section, &'d DeTable<'i>)>> {
        let mut out = Vec::new();
        for (name, span, value) in in_file_order(doc) {
            let Some(section) = SECTIONS.iter().find(|s| s.name == name) else {
                return Err(self.fail(name, Some(&span), &schema::unknown_top_level(name, value.get_ref())));
            };
            let DeValue::Table(table) = value.get_ref() else {
                let message =
                    format!("`{name}` must be a table (a [{name}] section), found {}", a_type(value.get_ref()));
                return Err(self.fail(name, Some(&span), &message));
            };
            out.push((section, table));
        }
        Ok(out)
    }

    fn check_unknown_keys(&self, sections: &[(&'static Section, &DeTable<'_>)]) -> Res<()> {
        for (section, table) in sections {
            for (name, span, _) in in_file_order(table) {
                if section.key(name).is_none() {
                    let dotted = format!("{}.{name}", section.name);
                    let message = schema::unknown_key(section, name);
                    return Err(self.fail(&dotted, Some(&span), &message));
                }
            }
            self.check_unknown_type_keys(section, table)?;
        }
        Ok(())
    }

    // -- pass 3: missing keys -----------------------------------------------

    fn check_missing_keys(&self, sections: &[(&'static Section, &DeTable<'_>)]) -> Res<()> {
        for section in SECTIONS {
            let Some((_, table)) = sections.iter().find(|(s, _)| s.name == section.name) else {
                if section.optional {
                    continue;
                }
                let message = format!(
                    "missing section [{}] ({}); add it with the keys {}",
                    section.name,
                    section.what,
                    schema::needs(section)
                );
                return Err(self.error(Some(section.name), message));
            };
            self.check_missing_type_keys(section, table)?;
            let has = |name: &str| table.iter().any(|(k, _)| k.get_ref() == name);
            let kind_is = |kind: &str| {
                table
                    .iter()
                    .any(|(k, v)| k.get_ref() == "kind" && matches!(v.get_ref(), DeValue::String(s) if s == kind))
            };
            for spec in section.keys {
                let dotted = format!("{}.{}", section.name, spec.name);
                let required = match spec.need {
                    Need::Required => true,
                    Need::RequiredUnless { kind, unless } => !kind_is(kind) && !has(unless),
                    Need::Optional | Need::WithKinds(_) | Need::OneOf(_) | Need::OneOfUnless { .. } => false,
                };
                if required && !has(spec.name) {
                    let message =
                        format!("missing key `{dotted}` ({}); add it to the [{}] section", spec.what, section.name);
                    return Err(self.error(Some(&dotted), message));
                }
                let (group, unless) = match spec.need {
                    Need::OneOf(group) => (group, None),
                    Need::OneOfUnless { group, unless } => (group, Some(unless)),
                    _ => continue,
                };
                if group.first() != Some(&spec.name) {
                    continue;
                }
                let given: Vec<&str> = group.iter().copied().filter(|k| has(k)).collect();
                let quoted = |k: &str| format!("`{}.{k}`", section.name);
                match given.as_slice() {
                    [] if unless.is_some_and(|keys| keys.iter().any(|k| has(k))) => {}
                    [] => {
                        let alternatives: Vec<String> = group
                            .iter()
                            .map(|k| format!("{} ({})", quoted(k), section.key(k).map_or("", |s| s.what)))
                            .collect();
                        let message = format!("missing key {}; give one of them", or_list(&alternatives));
                        return Err(self.error(Some(&dotted), message));
                    }
                    [_] => {}
                    [first, second] => {
                        let message = format!(
                            "both {} and {} are given; give exactly one of them",
                            quoted(first),
                            quoted(second)
                        );
                        return Err(self.error(Some(&format!("{}.{second}", section.name)), message));
                    }
                    [.., last] => {
                        let all: Vec<String> = given.iter().map(|k| quoted(k)).collect();
                        let message = format!(
                            "{} and {} are all given; give exactly one of them",
                            all[..all.len() - 1].join(", "),
                            quoted(last)
                        );
                        return Err(self.error(Some(&format!("{}.{last}", section.name)), message));
                    }
                }
            }
        }
        Ok(())
    }

    // -- the checked scenario -------------------------------------------------

    /// The option chosen for `key` (given or its default).
    fn chosen<T: Copy>(&self, v: &Values, key: &str, options: &[(&str, T)]) -> Res<T> {
        v.choice(key, options).ok_or_else(|| self.missing(key))
    }

    fn assemble(&self, v: &Values, graph: Graph) -> Res<Scenario> {
        let energy = |key: &str| v.energy(key).ok_or_else(|| self.missing(key));
        let count = |key: &str| v.count(key).ok_or_else(|| self.missing(key));
        let real = |key: &str| v.real(key).ok_or_else(|| self.missing(key));
        let attacker = AttackerParams {
            kappa: energy("attacker.kappa")?,
            rho: energy("attacker.rho")?,
            beta: energy("attacker.beta")?,
            beta_strong: energy("attacker.beta_strong")?,
        };
        let defender = DefenderParams {
            kappa: energy("defender.kappa")?,
            rho: energy("defender.rho")?,
            beta: energy("defender.beta")?,
        };
        let reading = Reading {
            supply: self.chosen(v, "model.supply", &schema::SUPPLIES)?,
            attacker_ties: self.chosen(v, "model.attacker_ties", &schema::TIES)?,
            defender_ties: self.chosen(v, "model.defender_ties", &schema::TIES)?,
            z_state: self.chosen(v, "model.z_state", &schema::Z_STATES)?,
            index: self.chosen(v, "model.index", &schema::INDICES)?,
            last_game: self.chosen(v, "model.last_game", &schema::LAST_GAMES)?,
            tie_tolerance: real("model.tie_tolerance")?,
        };
        let (a, b) = (real("attacker.a")?, real("attacker.b")?);
        let own =
            Utility { a: real("defender.a")?, b: real("defender.b")?, cost_weight: real("defender.cost_weight")? };
        let attacker_cost_weight = real("attacker.cost_weight")?;
        #[expect(clippy::float_cmp, reason = "zero-sum means the very same weights")]
        let zero_sum = own.a == a && own.b == b && own.cost_weight == 0.0 && attacker_cost_weight == 0.0;
        let clock = |player: &str| -> Res<Clock> {
            Ok(Clock { horizon: count(&format!("{player}.horizon"))?, period: count(&format!("{player}.period"))? })
        };
        let timing = Timing { attacker: clock("attacker")?, defender: clock("defender")? };
        let model = Model {
            graph,
            a,
            b,
            horizon: timing.attacker.horizon.max(timing.defender.horizon),
            z_laplacian: v
                .choice("game.z_laplacian", &schema::Z_LAPLACIANS)
                .ok_or_else(|| self.missing("game.z_laplacian"))?,
            attacker,
            defender,
            reading,
            general: (!zero_sum).then_some(GeneralSum { attacker_cost_weight, defender: own }),
            attackable: None,
        };
        let warnings = check::warnings(&attacker, &defender, v);
        let solver = self.chosen(v, "game.solver", &schema::SOLVERS)?;
        let form = crate::solver::GameForm::of(&model, timing.is_uniform());
        if let Some(feature) = solver.info().refused(form) {
            return Err(self.error(Some("game.solver"), solver.info().refusal(feature)));
        }
        let anytime = crate::solver::Anytime {
            gap: v.real("game.gap"),
            time_limit: v.real("game.time_limit"),
            node_limit: v.whole("game.node_limit"),
        };
        if let Some((key, message)) = unread_setting(solver, anytime) {
            return Err(self.error(Some(key), message));
        }
        let types = crate::incomplete::Types {
            attacker: self.player_types(v, "attacker", attacker, |p, name, e| match name {
                "kappa" => p.kappa = e,
                "rho" => p.rho = e,
                "beta" => p.beta = e,
                "beta_strong" => p.beta_strong = e,
                _ => {}
            })?,
            defender: self.player_types(v, "defender", defender, |p, name, e| match name {
                "kappa" => p.kappa = e,
                "rho" => p.rho = e,
                "beta" => p.beta = e,
                _ => {}
            })?,
        };
        if let Some(types_key) = types_key(&types) {
            let refusal = check::types_refusal(types_key, model.general.is_some(), timing.is_uniform(), solver);
            if let Some((key, message)) = refusal {
                return Err(self.error(Some(&key), message));
            }
        }
        Ok(Scenario {
            model,
            x0: v.reals("initial.x").ok_or_else(|| self.missing("initial.x"))?.to_vec(),
            period: if timing.is_uniform() { timing.attacker.period } else { count("game.period")? },
            timing,
            steps: count("game.steps")?,
            solver,
            candidates: count("game.candidates")?,
            anytime,
            cluster_window: count("game.cluster_window")?,
            cluster_tol: real("game.cluster_tol")?,
            max_nodes: v.whole("game.max_nodes").ok_or_else(|| self.missing("game.max_nodes"))?,
            max_memory: v.bytes("game.max_memory").ok_or_else(|| self.missing("game.max_memory"))?,
            types,
            seed: v.whole("game.seed").ok_or_else(|| self.missing("game.seed"))?,
            warnings,
            origin: Origin::default(),
        })
    }
}

/// The first anytime setting of `anytime` (`game.gap`, `game.time_limit`,
/// `game.node_limit`) that `solver` does not read, as its key and what a
/// refusal says.
fn unread_setting(
    solver: crate::solver::SolverKind,
    anytime: crate::solver::Anytime,
) -> Option<(&'static str, String)> {
    use crate::solver::Setting;
    let given = |setting: Setting| match setting {
        Setting::Gap => anytime.gap.is_some(),
        Setting::TimeLimit => anytime.time_limit.is_some(),
        Setting::NodeLimit => anytime.node_limit.is_some(),
        Setting::Candidates => false,
    };
    let info = solver.info();
    Setting::ANYTIME.into_iter().find(|&s| given(s) && !info.reads(s)).map(|s| {
        let readers: Vec<String> = crate::solver::SOLVERS
            .iter()
            .filter(|other| other.reads(s))
            .map(|other| format!("solver = \"{}\"", other.name))
            .collect();
        let key = s.key();
        (
            key,
            format!(
                "`{key}` is read only by the anytime search of {0}, not by solver = \"{1}\": use {0}, or drop `{key}`",
                or_list(&readers),
                info.name
            ),
        )
    })
}

impl Scenario {
    /// Checks that the scenario's solver covers its private types and reads
    /// its anytime settings, as loading does; for a solver set after
    /// loading (`rhgame run --solver`), with `file` naming the scenario.
    ///
    /// # Errors
    /// A [`ScenarioError`] naming `game.solver` when the scenario has
    /// private types and the solver is not `exact`, or the first setting
    /// the solver does not read.
    pub fn check_settings(&self, file: &str) -> Result<(), ScenarioError> {
        let fail =
            |key: &str, message| Err(ScenarioError { file: file.to_string(), key: Some(key.to_string()), message });
        if let Some(types_key) = types_key(&self.types) {
            let refusal =
                check::types_refusal(types_key, self.model.general.is_some(), self.timing.is_uniform(), self.solver);
            if let Some((key, message)) = refusal {
                return fail(&key, message);
            }
        }
        match unread_setting(self.solver, self.anytime) {
            Some((key, message)) => fail(key, message),
            None => Ok(()),
        }
    }
}

/// The key of the first player's declared types (`attacker.types`), if
/// either player has them.
fn types_key(types: &crate::incomplete::Types) -> Option<&'static str> {
    if types.attacker.declared {
        Some("attacker.types")
    } else if types.defender.declared {
        Some("defender.types")
    } else {
        None
    }
}

/// "`a`, `b` or `c`".
fn or_list(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    }
}

#[cfg(test)]
mod tests;
