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
//! The keys, what they need and how they are read are declared once, in
//! [`schema`]; [`read`] holds the typed value readers and [`check`] the
//! checks across keys. Every error names the file, the dotted key and the
//! fix; nothing deeper in the library re-checks the input.

use std::ops::Range;
use std::path::Path;

use toml::de::{DeTable, DeValue};

use crate::game::{AttackerParams, DefenderParams, Model};
use crate::graph::{Graph, MAX_EDGES};
use crate::input::{a_type, in_file_order, io_reason};

mod check;
mod read;
mod schema;

use read::{At, Values};
pub use schema::{KeyDoc, keys};
use schema::{Need, SECTIONS, Section};

/// Default `game.max_nodes`: search budget per game.
pub const DEFAULT_MAX_NODES: u64 = 1_000_000_000;

/// Default `game.max_memory`: memory budget of the solvers per run, 4GiB.
pub const DEFAULT_MAX_MEMORY: u64 = 4 * 1024 * 1024 * 1024;

/// The smallest `game.max_memory` accepted, 1MiB.
pub const MIN_MAX_MEMORY: u64 = 1024 * 1024;

/// The most agents a connected graph with at most [`MAX_EDGES`] edges has.
const MAX_AGENTS: usize = MAX_EDGES + 1;

/// A checked scenario: every invariant of docs/MODEL.md holds.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// The game's rules (graph, weights, horizon, budgets).
    pub model: Model,
    /// Initial states x\[0\], length n.
    pub x0: Vec<f64>,
    /// Game period T (1 <= T <= h).
    pub period: usize,
    /// Number of simulated steps K (>= 1).
    pub steps: usize,
    /// Which solver to use.
    pub solver: crate::solver::SolverKind,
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
    /// Non-fatal remarks (the paper's assumptions that do not hold).
    pub warnings: Vec<String>,
}

/// A scenario file that cannot be used, with the file, key and problem.
#[derive(Debug, thiserror::Error, Clone, PartialEq, Eq)]
#[error("{file}: {message}")]
pub struct ScenarioError {
    /// The file (as given by the user), or `<input>` for text.
    pub file: String,
    /// The dotted key at fault (`attacker.kappa`), when there is one.
    pub key: Option<String>,
    /// What is wrong and how to fix it, without the file name.
    pub message: String,
}

impl Scenario {
    /// Reads and validates a scenario file.
    ///
    /// # Errors
    /// [`ScenarioError`] naming the file, the key and the problem.
    pub fn load(path: &Path) -> Result<Self, ScenarioError> {
        let file = path.display().to_string();
        match std::fs::read_to_string(path) {
            Ok(text) => Self::from_toml_str(&text, &file),
            Err(e) => {
                Err(ScenarioError { file, key: None, message: format!("cannot read scenario file: {}", io_reason(&e)) })
            }
        }
    }

    /// Validates scenario text; `file` names it in messages.
    ///
    /// # Errors
    /// [`ScenarioError`] naming the file, the key and the problem.
    pub fn from_toml_str(text: &str, file: &str) -> Result<Self, ScenarioError> {
        Checker { text, file }.check()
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

/// The checker of one scenario text.
struct Checker<'t> {
    text: &'t str,
    file: &'t str,
}

type Res<T> = Result<T, ScenarioError>;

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
                let at = At { key: &dotted, label: &dotted, span: value.span() };
                self.read_value(&mut values, &at, spec.kind, value.get_ref())?;
            }
        }
        for section in SECTIONS {
            values.fill_defaults(section.name, section.keys);
        }
        self.check_family_keys(&mut values)?;
        let mut graph = None;
        for (section, _) in &sections {
            match section.name {
                "graph" => graph = Some(self.build_graph(&values)?),
                "initial" => self.check_states(&values)?,
                "attacker" | "defender" => self.check_budget(&values, section.name)?,
                _ => self.check_period(&values)?,
            }
        }
        let graph = match graph {
            Some(g) => g,
            None => self.build_graph(&values)?,
        };
        self.assemble(&values, graph)
    }

    // -- errors -------------------------------------------------------------

    /// The 1-based line and column (in characters) of a byte offset.
    fn line_col(&self, offset: usize) -> (usize, usize) {
        crate::input::line_col(self.text, offset)
    }

    fn error(&self, key: Option<&str>, message: String) -> ScenarioError {
        ScenarioError { file: self.file.to_string(), key: key.map(str::to_string), message }
    }

    /// An error at a place in the text: the message ends with its line.
    fn fail(&self, key: &str, span: Option<&Range<usize>>, message: &str) -> ScenarioError {
        let message = match span {
            Some(span) => format!("{message} (line {})", self.line_col(span.start).0),
            None => message.to_string(),
        };
        self.error(Some(key), message)
    }

    fn fail_at(&self, at: &At<'_>, message: &str) -> ScenarioError {
        self.fail(at.key, Some(&at.span), message)
    }

    fn syntax_error(&self, e: &toml::de::Error) -> ScenarioError {
        let message = match e.span() {
            Some(span) => {
                let (line, col) = self.line_col(span.start);
                format!("TOML syntax error at line {line}, column {col}: {}", e.message())
            }
            None => format!("TOML syntax error: {}", e.message()),
        };
        self.error(None, message)
    }

    /// An internal fallback: the passes above make this unreachable.
    fn missing(&self, dotted: &str) -> ScenarioError {
        self.error(Some(dotted), format!("missing key `{dotted}`"))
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
        }
        Ok(())
    }

    // -- pass 3: missing keys -----------------------------------------------

    fn check_missing_keys(&self, sections: &[(&'static Section, &DeTable<'_>)]) -> Res<()> {
        for section in SECTIONS {
            let Some((_, table)) = sections.iter().find(|(s, _)| s.name == section.name) else {
                let keys: Vec<&str> =
                    section.keys.iter().filter(|k| k.need == Need::Required).map(|k| k.name).collect();
                let message = format!(
                    "missing section [{}] ({}); add it with the keys {}",
                    section.name,
                    section.what,
                    keys.join(", ")
                );
                return Err(self.error(Some(section.name), message));
            };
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
                    Need::RequiredUnlessKind(kind) => !kind_is(kind),
                    Need::Optional | Need::WithKind(_) | Need::OneOf(_) => false,
                };
                if required && !has(spec.name) {
                    let message =
                        format!("missing key `{dotted}` ({}); add it to the [{}] section", spec.what, section.name);
                    return Err(self.error(Some(&dotted), message));
                }
                let Need::OneOf(group) = spec.need else { continue };
                if group.first() != Some(&spec.name) {
                    continue;
                }
                let given: Vec<&str> = group.iter().copied().filter(|k| has(k)).collect();
                let quoted = |k: &str| format!("`{}.{k}`", section.name);
                match given.as_slice() {
                    [] => {
                        let alternatives: Vec<String> = group
                            .iter()
                            .map(|k| format!("{} ({})", quoted(k), section.key(k).map_or("", |s| s.what)))
                            .collect();
                        let message = format!("missing key {}; give one of them", or_list(&alternatives));
                        return Err(self.error(Some(&dotted), message));
                    }
                    [_] => {}
                    [first, second, ..] => {
                        let message = format!(
                            "both {} and {} are given; give exactly one of them",
                            quoted(first),
                            quoted(second)
                        );
                        return Err(self.error(Some(&format!("{}.{second}", section.name)), message));
                    }
                }
            }
        }
        Ok(())
    }

    // -- the checked scenario -------------------------------------------------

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
        let model = Model {
            graph,
            a: real("game.a")?,
            b: real("game.b")?,
            horizon: count("game.horizon")?,
            z_laplacian: v
                .choice("game.z_laplacian", &schema::Z_LAPLACIANS)
                .ok_or_else(|| self.missing("game.z_laplacian"))?,
            attacker,
            defender,
        };
        let warnings = check::warnings(&attacker, &defender);
        Ok(Scenario {
            model,
            x0: v.reals("initial.x").ok_or_else(|| self.missing("initial.x"))?.to_vec(),
            period: count("game.period")?,
            steps: count("game.steps")?,
            solver: v.choice("game.solver", &schema::SOLVERS).ok_or_else(|| self.missing("game.solver"))?,
            cluster_window: count("game.cluster_window")?,
            cluster_tol: real("game.cluster_tol")?,
            max_nodes: v.whole("game.max_nodes").ok_or_else(|| self.missing("game.max_nodes"))?,
            max_memory: v.bytes("game.max_memory").ok_or_else(|| self.missing("game.max_memory"))?,
            warnings,
        })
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
