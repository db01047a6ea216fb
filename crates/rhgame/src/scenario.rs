//! Scenario files (TOML): raw parsing, then validation into a [`Scenario`]
//! the rest of the library trusts (paper Secs. 2-4 parameters; MODEL.md).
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
//! Energies are read from the literal text of the number, so that a decimal
//! such as `1.1` means exactly 11/10 (MODEL.md, "Energy"). Every error names
//! the file, the dotted key and the fix; nothing deeper in the library
//! re-checks the input.

use std::collections::BTreeMap;
use std::ops::Range;
use std::path::Path;

use toml::Spanned;
use toml::de::{DeTable, DeValue};

use crate::energy::{Energy, EnergyError, MAX_INPUT};
use crate::game::{AttackerParams, DefenderParams, Model};
use crate::graph::{Graph, GraphError, MAX_EDGES, families};
use crate::payoff::ZLaplacian;
use crate::solver::SolverKind;

/// Default `game.max_nodes`: search budget per game.
pub const DEFAULT_MAX_NODES: u64 = 1_000_000_000;

/// A checked scenario: every invariant of MODEL.md holds.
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
    pub timing: crate::rolling::Timing,
    /// Number of simulated steps K (>= 1).
    pub steps: usize,
    /// Which solver to use.
    pub solver: SolverKind,
    /// W: the link clusters are the components of the union of `G^D_k` over
    /// the last W steps (>= 1, default 10).
    pub cluster_window: usize,
    /// State clusters: agents whose final states differ by at most this
    /// times the initial spread (single linkage; default 1e-3).
    pub cluster_tol: f64,
    /// Search budget per game, in nodes.
    pub max_nodes: u64,
    /// Memory budget of a run's searches, in bytes.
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
    let Some((section_name, name)) = dotted.split_once('.') else {
        return Err(unknown_top_level(dotted, &DeValue::Boolean(false)));
    };
    let Some(section) = SECTIONS.iter().find(|s| s.name == section_name) else {
        return Err(unknown_top_level(section_name, &DeValue::Table(DeTable::new())));
    };
    if section.keys.iter().any(|k| k.name == name) { Ok(()) } else { Err(unknown_key(section, name)) }
}

/// The 1-based line and column (in characters) of byte `offset` of `text`.
pub(crate) fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |p| p + 1);
    (line, before[line_start..].chars().count() + 1)
}

/// The text of an I/O error without the trailing "(os error N)".
pub(crate) fn io_reason(e: &std::io::Error) -> String {
    let text = e.to_string();
    match text.find(" (os error") {
        Some(pos) => text[..pos].to_string(),
        None => text,
    }
}

// ---------------------------------------------------------------------------
// The schema: sections, keys, what each key means (for messages).

/// Whether a key must be present.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Need {
    Required,
    Optional,
    /// Exactly one of this key and the named other key of the same section.
    OneOf(&'static str),
    /// Required unless the section's `kind` is this string (a grid knows n).
    RequiredUnlessKind(&'static str),
}

struct KeySpec {
    name: &'static str,
    need: Need,
    /// What the key is, for "missing key" messages.
    what: &'static str,
}

struct Section {
    name: &'static str,
    what: &'static str,
    keys: &'static [KeySpec],
}

const fn key(name: &'static str, need: Need, what: &'static str) -> KeySpec {
    KeySpec { name, need, what }
}

const SECTIONS: &[Section] = &[
    Section {
        name: "graph",
        what: "the network",
        keys: &[
            key("n", Need::RequiredUnlessKind("grid"), "the number of agents, an integer >= 2"),
            key("edges", Need::OneOf("kind"), "the edge list, pairs of 1-based agents such as [[1, 2], [2, 3]]"),
            key(
                "kind",
                Need::OneOf("edges"),
                "a graph family: \"path\", \"cycle\", \"complete\", \"star\", \"max_connectivity\", \"grid\" \
                 or \"erdos_renyi\"",
            ),
            key("weight", Need::OneOf("weights"), "the uniform edge weight a_ij, a number > 0"),
            key("weights", Need::OneOf("weight"), "one weight a_ij > 0 per edge, in edge order"),
            key("m", Need::Optional, "the number of edges of kind = \"max_connectivity\", an integer >= 1"),
            key("rows", Need::Optional, "the number of rows of kind = \"grid\", an integer >= 1"),
            key("cols", Need::Optional, "the number of columns of kind = \"grid\", an integer >= 1"),
            key("p", Need::Optional, "the edge probability of kind = \"erdos_renyi\", a number with 0 < p <= 1"),
            key("seed", Need::Optional, "the random seed of kind = \"erdos_renyi\", an integer >= 0"),
        ],
    },
    Section {
        name: "initial",
        what: "the initial states",
        keys: &[key("x", Need::Required, "the initial states x[0], one number per agent")],
    },
    Section {
        name: "attacker",
        what: "the attacker's energy parameters",
        keys: &[
            key("kappa", Need::Required, "the attacker's initial energy kappa_A, a number >= 0"),
            key("rho", Need::Required, "the attacker's recharge per step rho_A, a number >= 0"),
            key("beta", Need::Required, "the cost of a normal attack on one edge for one step, a number > 0"),
            key("beta_strong", Need::Required, "the cost of a strong attack on one edge for one step, a number > 0"),
        ],
    },
    Section {
        name: "defender",
        what: "the defender's energy parameters",
        keys: &[
            key("kappa", Need::Required, "the defender's initial energy kappa_D, a number >= 0"),
            key("rho", Need::Required, "the defender's recharge per step rho_D, a number >= 0"),
            key("beta", Need::Required, "the cost of recovering one edge for one step, a number > 0"),
        ],
    },
    Section {
        name: "game",
        what: "the game's settings",
        keys: &[
            key("a", Need::Required, "the weight of the state difference z in the utility, a number >= 0"),
            key("b", Need::Required, "the weight of the agent-group index c in the utility, a number >= 0"),
            key("horizon", Need::Required, "the horizon h, an integer >= 1"),
            key("period", Need::Optional, "the game period T, an integer with 1 <= T <= h"),
            key("steps", Need::Required, "the number of simulated steps K, an integer >= 1"),
            key("z_laplacian", Need::Optional, "\"complete\" or \"graph\""),
            key("solver", Need::Optional, "\"exact\" or \"brute\""),
            key("cluster_window", Need::Optional, "an integer >= 1"),
            key("cluster_tol", Need::Optional, "a number > 0"),
            key("max_nodes", Need::Optional, "a whole number >= 1"),
        ],
    },
];

/// Graph families accepted by `graph.kind`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Family {
    Path,
    Cycle,
    Complete,
    Star,
    MaxConnectivity,
    Grid,
    ErdosRenyi,
}

const FAMILIES: &[(&str, Family)] = &[
    ("path", Family::Path),
    ("cycle", Family::Cycle),
    ("complete", Family::Complete),
    ("star", Family::Star),
    ("max_connectivity", Family::MaxConnectivity),
    ("grid", Family::Grid),
    ("erdos_renyi", Family::ErdosRenyi),
];

/// The keys only some families use, and the family each belongs to.
const FAMILY_KEYS: &[(&str, Family)] = &[
    ("graph.m", Family::MaxConnectivity),
    ("graph.rows", Family::Grid),
    ("graph.cols", Family::Grid),
    ("graph.p", Family::ErdosRenyi),
    ("graph.seed", Family::ErdosRenyi),
];

/// Draws of `kind = "erdos_renyi"` before giving up.
const RANDOM_GRAPH_TRIES: usize = 1000;

impl Family {
    fn name(self) -> &'static str {
        match self {
            Family::Path => "path",
            Family::Cycle => "cycle",
            Family::Complete => "complete",
            Family::Star => "star",
            Family::MaxConnectivity => "max_connectivity",
            Family::Grid => "grid",
            Family::ErdosRenyi => "erdos_renyi",
        }
    }

    /// The number of edges of a fixed family on `n >= 1` agents, computed
    /// without building them (`None` for the families with parameters).
    fn edge_count(self, n: usize) -> Option<usize> {
        match self {
            Family::Cycle if n >= 3 => Some(n),
            Family::Path | Family::Star | Family::Cycle => Some(n.saturating_sub(1)),
            Family::Complete => Some(n.saturating_mul(n.saturating_sub(1)) / 2),
            Family::MaxConnectivity | Family::Grid | Family::ErdosRenyi => None,
        }
    }

    fn edges(self, n: usize) -> Vec<(usize, usize)> {
        match self {
            Family::Path => families::path(n),
            Family::Cycle => families::cycle(n),
            Family::Complete => families::complete(n),
            Family::Star => families::star(n),
            Family::MaxConnectivity | Family::Grid | Family::ErdosRenyi => Vec::new(),
        }
    }
}

/// The most agents a connected graph with at most [`MAX_EDGES`] edges has.
const MAX_AGENTS: usize = MAX_EDGES + 1;

// ---------------------------------------------------------------------------
// Small helpers.

type Value<'i> = Spanned<DeValue<'i>>;

/// Values read from an array, with the span of each item.
type Listed<T> = (Vec<T>, Vec<Range<usize>>);

/// "a string", "an integer", ... for type errors.
pub(crate) fn a_type(v: &DeValue<'_>) -> &'static str {
    match v {
        DeValue::String(_) => "a string",
        DeValue::Integer(_) => "an integer",
        DeValue::Float(_) => "a float",
        DeValue::Boolean(_) => "a boolean",
        DeValue::Datetime(_) => "a date-time",
        DeValue::Array(_) => "an array",
        DeValue::Table(_) => "a table",
    }
}

/// Edit distance between two words (characters, case-insensitive).
fn levenshtein(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.to_lowercase().chars().collect();
    let b: Vec<char> = b.to_lowercase().chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    let mut cur = vec![0; b.len() + 1];
    for (i, ca) in a.iter().enumerate() {
        cur[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let substitute = prev[j] + usize::from(ca != cb);
            cur[j + 1] = substitute.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        std::mem::swap(&mut prev, &mut cur);
    }
    prev[b.len()]
}

/// The candidate closest to `word`, if it is close enough to be a typo:
/// at most 3 edits, and at most half the length of the longer word.
pub(crate) fn nearest<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let mut best: Option<(usize, &str)> = None;
    for c in candidates {
        let d = levenshtein(word, c);
        let longest = word.chars().count().max(c.chars().count());
        if d <= 3 && 2 * d <= longest && best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, c));
        }
    }
    best.map(|(_, c)| c)
}

/// Entries of a table in the order they appear in the file.
pub(crate) fn in_file_order<'t, 'i>(table: &'t DeTable<'i>) -> Vec<(&'t str, Range<usize>, &'t Value<'i>)> {
    let mut out: Vec<_> = table.iter().map(|(k, v)| (k.get_ref().as_ref(), k.span(), v)).collect();
    out.sort_by_key(|e| e.1.start);
    out
}

/// A number as written: an integer, or a float with its literal text.
#[derive(Clone, Copy)]
enum Num<'a> {
    Int(i64),
    Float(f64, &'a str),
}

impl Num<'_> {
    #[expect(clippy::cast_precision_loss, reason = "a TOML integer used as a real number")]
    fn to_f64(self) -> f64 {
        match self {
            Num::Int(i) => i as f64,
            Num::Float(f, _) => f,
        }
    }

    fn text(self) -> String {
        match self {
            Num::Int(i) => i.to_string(),
            Num::Float(_, t) => t.to_string(),
        }
    }
}

/// Where an error points: the key reported in [`ScenarioError::key`], the
/// name used in the message (`graph.edges[2]`), and the span in the text.
struct At<'a> {
    key: &'a str,
    label: &'a str,
    span: Range<usize>,
}

/// The energy parameters of one player as read.
#[derive(Default)]
struct PlayerRaw {
    kappa: Option<Energy>,
    rho: Option<Energy>,
    beta: Option<Energy>,
    beta_strong: Option<Energy>,
}

/// Every value after its own checks, before the checks across keys.
#[derive(Default)]
struct Raw {
    n: Option<usize>,
    /// 0-based endpoints, and the span of each pair.
    edges: Option<Listed<(usize, usize)>>,
    kind: Option<Family>,
    /// `graph.m`, `graph.rows`, `graph.cols`, `graph.p`, `graph.seed`.
    family_m: Option<usize>,
    rows: Option<usize>,
    cols: Option<usize>,
    p: Option<f64>,
    seed: Option<u64>,
    weight: Option<f64>,
    weights: Option<Listed<f64>>,
    x: Option<Vec<f64>>,
    attacker: PlayerRaw,
    defender: PlayerRaw,
    a: Option<f64>,
    b: Option<f64>,
    horizon: Option<usize>,
    period: Option<usize>,
    steps: Option<usize>,
    z_laplacian: Option<ZLaplacian>,
    solver: Option<SolverKind>,
    cluster_window: Option<usize>,
    cluster_tol: Option<f64>,
    max_nodes: Option<u64>,
    /// The span of every `section.key` value, for line numbers.
    spans: BTreeMap<String, Range<usize>>,
}

// ---------------------------------------------------------------------------
// The checker.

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
        let mut raw = Raw::default();
        for (section, table) in &sections {
            for (name, _, value) in in_file_order(table) {
                let dotted = format!("{}.{name}", section.name);
                raw.spans.insert(dotted.clone(), value.span());
                self.read_value(&mut raw, &dotted, value)?;
            }
        }
        self.check_family_keys(&mut raw)?;
        let mut graph = None;
        for (section, _) in &sections {
            match section.name {
                "graph" => graph = Some(self.build_graph(&raw)?),
                "initial" => self.check_states(&raw)?,
                "attacker" => self.check_budget(&raw, "attacker", &raw.attacker)?,
                "defender" => self.check_budget(&raw, "defender", &raw.defender)?,
                _ => self.check_period(&raw)?,
            }
        }
        let graph = match graph {
            Some(g) => g,
            None => self.build_graph(&raw)?,
        };
        self.assemble(raw, graph)
    }

    // -- errors -------------------------------------------------------------

    /// The 1-based line and column (in characters) of a byte offset.
    fn line_col(&self, offset: usize) -> (usize, usize) {
        line_col(self.text, offset)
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
                return Err(self.fail(name, Some(&span), &unknown_top_level(name, value.get_ref())));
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
                if section.keys.iter().all(|k| k.name != name) {
                    let dotted = format!("{}.{name}", section.name);
                    let message = unknown_key(section, name);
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
                    Need::RequiredUnlessKind(kind) => !kind_is(kind),
                    _ => spec.need == Need::Required,
                };
                match spec.need {
                    Need::Required | Need::RequiredUnlessKind(_) if required && !has(spec.name) => {
                        let message =
                            format!("missing key `{dotted}` ({}); add it to the [{}] section", spec.what, section.name);
                        return Err(self.error(Some(&dotted), message));
                    }
                    Need::Optional | Need::Required | Need::RequiredUnlessKind(_) => {}
                    Need::OneOf(other) => {
                        let other_dotted = format!("{}.{other}", section.name);
                        if !has(spec.name) && !has(other) {
                            let other_what = section.keys.iter().find(|k| k.name == other).map_or("", |k| k.what);
                            let message = format!(
                                "missing key `{dotted}` ({}) or `{other_dotted}` ({other_what}); give one of them",
                                spec.what
                            );
                            return Err(self.error(Some(&dotted), message));
                        }
                        if has(spec.name) && has(other) && spec.name > other {
                            let message =
                                format!("both `{other_dotted}` and `{dotted}` are given; give exactly one of them");
                            return Err(self.error(Some(&dotted), message));
                        }
                    }
                }
            }
        }
        Ok(())
    }

    // -- pass 4a: one value at a time ---------------------------------------

    fn read_value(&self, raw: &mut Raw, dotted: &str, value: &Value<'_>) -> Res<()> {
        let at = At { key: dotted, label: dotted, span: value.span() };
        let v = value.get_ref();
        match dotted {
            "graph.n" => {
                let n = self.count(&at, v, 2, " (a game needs at least one edge, so at least 2 agents)")?;
                if n > MAX_AGENTS {
                    return Err(self.fail_at(
                        &at,
                        &format!(
                            "`graph.n` = {n} is too large: a connected graph on n agents needs at least \
                         n - 1 edges and at most {MAX_EDGES} edges are supported, so n <= {MAX_AGENTS}"
                        ),
                    ));
                }
                raw.n = Some(n);
            }
            "graph.edges" => raw.edges = Some(self.edges(&at, v)?),
            "graph.kind" => raw.kind = Some(self.choice(&at, v, FAMILIES)?),
            "graph.m" => raw.family_m = Some(self.count(&at, v, 1, "")?),
            "graph.rows" => raw.rows = Some(self.count(&at, v, 1, "")?),
            "graph.cols" => raw.cols = Some(self.count(&at, v, 1, "")?),
            "graph.seed" => raw.seed = Some(self.whole(&at, v, 0, "")?),
            "graph.p" => {
                let p = self.real(&at, v, Sign::Positive)?;
                if p > 1.0 {
                    return Err(self.fail_at(&at, &format!("`graph.p` is a probability and must be <= 1, found {p}")));
                }
                raw.p = Some(p);
            }
            "graph.weight" => raw.weight = Some(self.real(&at, v, Sign::Positive)?),
            "graph.weights" => raw.weights = Some(self.reals(&at, v, Sign::Positive)?),
            "initial.x" => raw.x = Some(self.reals(&at, v, Sign::Any)?.0),
            "game.a" => raw.a = Some(self.real(&at, v, Sign::NonNegative)?),
            "game.b" => raw.b = Some(self.real(&at, v, Sign::NonNegative)?),
            "game.horizon" => raw.horizon = Some(self.count(&at, v, 1, "")?),
            "game.period" => raw.period = Some(self.count(&at, v, 1, "")?),
            "game.steps" => raw.steps = Some(self.count(&at, v, 1, "")?),
            "game.cluster_window" => raw.cluster_window = Some(self.count(&at, v, 1, "")?),
            "game.cluster_tol" => raw.cluster_tol = Some(self.real(&at, v, Sign::Positive)?),
            "game.max_nodes" => raw.max_nodes = Some(self.whole(&at, v, 1, "")?),
            "game.z_laplacian" => {
                let options = [("complete", ZLaplacian::Complete), ("graph", ZLaplacian::Graph)];
                raw.z_laplacian = Some(self.choice(&at, v, &options)?);
            }
            "game.solver" => {
                let options = [("exact", SolverKind::Exact), ("brute", SolverKind::Brute)];
                raw.solver = Some(self.choice(&at, v, &options)?);
            }
            _ => self.read_energy(raw, &at, v)?,
        }
        Ok(())
    }

    fn read_energy(&self, raw: &mut Raw, at: &At<'_>, v: &DeValue<'_>) -> Res<()> {
        let Some((player, name)) = at.key.split_once('.') else {
            return Ok(());
        };
        let params = match player {
            "attacker" => &mut raw.attacker,
            "defender" => &mut raw.defender,
            _ => return Ok(()),
        };
        let positive = name.starts_with("beta");
        let e = self.energy(at, v, positive)?;
        match name {
            "kappa" => params.kappa = Some(e),
            "rho" => params.rho = Some(e),
            "beta" => params.beta = Some(e),
            "beta_strong" => params.beta_strong = Some(e),
            _ => {}
        }
        Ok(())
    }

    /// Any number, finite.
    fn number<'v>(&self, at: &At<'_>, v: &'v DeValue<'_>) -> Res<Num<'v>> {
        match v {
            DeValue::Integer(i) => i64::from_str_radix(i.as_str(), i.radix())
                .map(Num::Int)
                .map_err(|_| self.fail_at(at, &format!("`{}` = {i} is too large", at.label))),
            DeValue::Float(f) => {
                let text = f.as_str();
                match text.parse::<f64>() {
                    Ok(x) if x.is_finite() => Ok(Num::Float(x, text)),
                    _ => Err(self.fail_at(
                        at,
                        &format!("`{}` must be a finite number, found {text}; nan and inf are not allowed", at.label),
                    )),
                }
            }
            other => Err(self.fail_at(at, &format!("`{}` must be a number, found {}", at.label, a_type(other)))),
        }
    }

    /// A finite real number with a sign condition.
    fn real(&self, at: &At<'_>, v: &DeValue<'_>, sign: Sign) -> Res<f64> {
        let num = self.number(at, v)?;
        let x = num.to_f64();
        let bad = match sign {
            Sign::Any => None,
            Sign::NonNegative => (x < 0.0).then_some(">= 0"),
            Sign::Positive => (x <= 0.0).then_some("> 0"),
        };
        match bad {
            Some(cond) => Err(self.fail_at(at, &format!("`{}` must be {cond}, found {}", at.label, num.text()))),
            None => Ok(x + 0.0),
        }
    }

    /// An array of finite reals, with the span of each.
    fn reals(&self, at: &At<'_>, v: &DeValue<'_>, sign: Sign) -> Res<Listed<f64>> {
        let DeValue::Array(items) = v else {
            return Err(self.fail_at(at, &format!("`{}` must be an array of numbers, found {}", at.label, a_type(v))));
        };
        let mut values = Vec::with_capacity(items.len());
        let mut spans = Vec::with_capacity(items.len());
        for (i, item) in items.iter().enumerate() {
            let label = format!("{}[{i}]", at.label);
            let item_at = At { key: at.key, label: &label, span: item.span() };
            values.push(self.real(&item_at, item.get_ref(), sign)?);
            spans.push(item.span());
        }
        Ok((values, spans))
    }

    /// A whole number >= `min` (an integer, or a float with no fraction).
    fn whole(&self, at: &At<'_>, v: &DeValue<'_>, min: u64, hint: &str) -> Res<u64> {
        let num = self.number(at, v)?;
        let too_small =
            || self.fail_at(at, &format!("`{}` must be an integer >= {min}{hint}, found {}", at.label, num.text()));
        match num {
            Num::Int(i) => u64::try_from(i).ok().filter(|&u| u >= min).ok_or_else(too_small),
            Num::Float(x, text) => {
                if x.fract() != 0.0 {
                    return Err(self.fail_at(at, &format!("`{}` must be a whole number, found {text}", at.label)));
                }
                #[expect(clippy::cast_precision_loss, reason = "min is a small bound")]
                let min_f = min as f64;
                if x < min_f {
                    return Err(too_small());
                }
                if x >= 18_446_744_073_709_551_616.0 {
                    return Err(self.fail_at(at, &format!("`{}` = {text} is too large", at.label)));
                }
                #[expect(
                    clippy::cast_possible_truncation,
                    clippy::cast_sign_loss,
                    reason = "x is a whole number in [min, 2^64)"
                )]
                Ok(x as u64)
            }
        }
    }

    /// A whole number >= `min` that is a count of things.
    fn count(&self, at: &At<'_>, v: &DeValue<'_>, min: u64, hint: &str) -> Res<usize> {
        let u = self.whole(at, v, min, hint)?;
        usize::try_from(u).map_err(|_| self.fail_at(at, &format!("`{}` = {u} is too large", at.label)))
    }

    /// An exact energy: >= 0, or > 0 when `positive` (a cost).
    fn energy(&self, at: &At<'_>, v: &DeValue<'_>, positive: bool) -> Res<Energy> {
        let num = self.number(at, v)?;
        let parsed = match num {
            Num::Int(i) if u128::from(i.unsigned_abs()) > MAX_INPUT.unsigned_abs() => Err(EnergyError::TooLarge),
            Num::Int(i) => Ok(Energy::from_int(i)),
            // The literal text, not the nearest double: `1.1` is 11/10.
            Num::Float(_, text) => Energy::parse_decimal(text),
        };
        let e = parsed.map_err(|err| self.fail_at(at, &format!("`{}` = {} {err}", at.label, num.text())))?;
        if positive && !e.is_positive() {
            return Err(self.fail_at(
                at,
                &format!(
                    "`{}` must be > 0 (it is the cost of acting on one edge for one step), found {}",
                    at.label,
                    num.text()
                ),
            ));
        }
        if e.is_negative() {
            return Err(self.fail_at(at, &format!("`{}` must be >= 0, found {}", at.label, num.text())));
        }
        Ok(e)
    }

    /// One of a fixed set of strings.
    fn choice<T: Copy>(&self, at: &At<'_>, v: &DeValue<'_>, options: &[(&str, T)]) -> Res<T> {
        let names: Vec<String> = options.iter().map(|(n, _)| format!("\"{n}\"")).collect();
        let DeValue::String(s) = v else {
            return Err(self.fail_at(
                at,
                &format!("`{}` must be a string, one of {}, found {}", at.label, names.join(", "), a_type(v)),
            ));
        };
        if let Some((_, t)) = options.iter().find(|(n, _)| *n == s.as_ref()) {
            return Ok(*t);
        }
        let hint =
            nearest(s, options.iter().map(|(n, _)| *n)).map(|n| format!("; did you mean \"{n}\"?")).unwrap_or_default();
        Err(self.fail_at(at, &format!("`{}` must be one of {}, found \"{s}\"{hint}", at.label, names.join(", "))))
    }

    /// The edge list: pairs of 1-based agents, returned 0-based.
    fn edges(&self, at: &At<'_>, v: &DeValue<'_>) -> Res<Listed<(usize, usize)>> {
        let DeValue::Array(items) = v else {
            return Err(self.fail_at(
                at,
                &format!(
                    "`{}` must be an array of pairs of agents such as [[1, 2], [2, 3]], found {}",
                    at.label,
                    a_type(v)
                ),
            ));
        };
        if items.len() > MAX_EDGES {
            let err = GraphError::TooManyEdges(items.len());
            return Err(self.fail_at(at, &format!("`graph.edges`: {err}; use a smaller network")));
        }
        if items.is_empty() {
            return Err(self.fail_at(at, "`graph.edges` is empty; a game needs at least one edge"));
        }
        let mut edges = Vec::with_capacity(items.len());
        let mut spans = Vec::with_capacity(items.len());
        for (index, item) in items.iter().enumerate() {
            let label = format!("{}[{index}]", at.label);
            let pair_at = At { key: at.key, label: &label, span: item.span() };
            let pair = match item.get_ref() {
                DeValue::Array(pair) if pair.len() == 2 => pair,
                DeValue::Array(other) => {
                    return Err(self.fail_at(
                        &pair_at,
                        &format!(
                            "`{label}` must be a pair of agents such as [1, 2], found an array of {} items",
                            other.len()
                        ),
                    ));
                }
                other => {
                    return Err(self.fail_at(
                        &pair_at,
                        &format!("`{label}` must be a pair of agents such as [1, 2], found {}", a_type(other)),
                    ));
                }
            };
            let mut ends = [0usize; 2];
            for (slot, end) in ends.iter_mut().zip(pair.iter()) {
                let end_at = At { key: at.key, label: &label, span: end.span() };
                *slot = self.count(&end_at, end.get_ref(), 1, " (agents are numbered from 1)")? - 1;
            }
            edges.push((ends[0], ends[1]));
            spans.push(item.span());
        }
        Ok((edges, spans))
    }

    // -- pass 4b: checks across keys ------------------------------------------

    fn build_graph(&self, raw: &Raw) -> Res<Graph> {
        let n = raw.n.ok_or_else(|| self.missing("graph.n"))?;
        let span_of = |k: &str| raw.spans.get(k).cloned();
        let (edges, edge_key, edge_spans) = match (&raw.edges, raw.kind) {
            (Some((edges, spans)), _) => (edges.clone(), "graph.edges", spans.clone()),
            (None, Some(family)) if family.edge_count(n).is_none() => {
                (self.family_edges(raw, family, n)?, "graph.kind", Vec::new())
            }
            (None, Some(family)) => {
                let m = family.edge_count(n).unwrap_or(0);
                if m > MAX_EDGES {
                    let err = GraphError::TooManyEdges(m);
                    let message = format!(
                        "`graph.kind` = \"{}\" with `graph.n` = {n}: {err}; use a smaller n, or list the edges in `graph.edges`",
                        family.name()
                    );
                    return Err(self.fail("graph.kind", span_of("graph.kind").as_ref(), &message));
                }
                (family.edges(n), "graph.kind", Vec::new())
            }
            (None, None) => return Err(self.missing("graph.edges")),
        };
        let (weights, weight_key, weight_spans) = match (raw.weight, &raw.weights) {
            (Some(w), _) => (vec![w; edges.len()], "graph.weight", Vec::new()),
            (None, Some((ws, spans))) => {
                if ws.len() != edges.len() {
                    let err = GraphError::WeightCount { weights: ws.len(), edges: edges.len() };
                    let message = format!("`graph.weights`: {err}; give exactly one weight per edge, in edge order");
                    return Err(self.fail("graph.weights", span_of("graph.weights").as_ref(), &message));
                }
                (ws.clone(), "graph.weights", spans.clone())
            }
            (None, None) => return Err(self.missing("graph.weight")),
        };
        Graph::new(n, &edges, &weights).map_err(|err| {
            let (key, span, hint) = match &err {
                GraphError::NoAgents => ("graph.n", span_of("graph.n"), "give at least 2 agents"),
                GraphError::EndpointOutOfRange { index, .. } => {
                    (edge_key, edge_spans.get(*index).cloned(), "fix the edge or raise `graph.n`")
                }
                GraphError::SelfLoop { index, .. } => {
                    (edge_key, edge_spans.get(*index).cloned(), "an edge must join two different agents")
                }
                GraphError::DuplicateEdge { index, .. } => {
                    (edge_key, edge_spans.get(*index).cloned(), "list each pair of agents once")
                }
                GraphError::TooManyEdges(_) => (edge_key, span_of(edge_key), "use a smaller network"),
                GraphError::Disconnected { .. } => {
                    (edge_key, span_of(edge_key), "add edges joining them to the rest of the network")
                }
                GraphError::WeightCount { .. } => (weight_key, span_of(weight_key), "give exactly one weight per edge"),
                GraphError::BadWeight { index, .. } => {
                    (weight_key, weight_spans.get(*index).cloned(), "use a positive weight")
                }
                GraphError::WeightSum { .. } if weight_key == "graph.weight" => (
                    weight_key,
                    span_of(weight_key),
                    "lower `graph.weight` (an agent with d neighbours needs weight < 1/d)",
                ),
                GraphError::WeightSum { .. } => {
                    (weight_key, span_of(weight_key), "lower the weights of that agent's edges")
                }
            };
            self.fail(key, span.as_ref(), &format!("`{key}`: {err}; {hint}"))
        })
    }

    /// The keys of one family only: each is given with its family and
    /// nowhere else; a grid's n is rows x cols.
    fn check_family_keys(&self, raw: &mut Raw) -> Res<()> {
        let present = |raw: &Raw, key: &str| match key {
            "graph.m" => raw.family_m.is_some(),
            "graph.rows" => raw.rows.is_some(),
            "graph.cols" => raw.cols.is_some(),
            "graph.p" => raw.p.is_some(),
            _ => raw.seed.is_some(),
        };
        let kind = if raw.edges.is_some() { None } else { raw.kind };
        for &(key, owner) in FAMILY_KEYS {
            let given = present(raw, key);
            if given && kind != Some(owner) {
                let here = match kind {
                    Some(f) => format!("here `graph.kind` = \"{}\"", f.name()),
                    None => "here the edges are listed in `graph.edges`".to_string(),
                };
                let message =
                    format!("`{key}` is only used with `graph.kind` = \"{}\" ({here}); remove it", owner.name());
                return Err(self.fail(key, raw.spans.get(key), &message));
            }
            if !given && kind == Some(owner) {
                let needs: Vec<String> =
                    FAMILY_KEYS.iter().filter(|(_, o)| *o == owner).map(|(k, _)| format!("`{k}`")).collect();
                let what = SECTIONS[0].keys.iter().find(|k| format!("graph.{}", k.name) == key).map_or("", |k| k.what);
                let message = format!(
                    "missing key `{key}` ({what}); `graph.kind` = \"{}\" needs {}",
                    owner.name(),
                    needs.join(" and ")
                );
                return Err(self.error(Some(key), message));
            }
        }
        if let (Some(Family::Grid), Some(rows), Some(cols)) = (kind, raw.rows, raw.cols) {
            let agents = rows.saturating_mul(cols);
            match raw.n {
                Some(n) if n != agents => {
                    let message = format!(
                        "`graph.n` = {n} but a {rows} x {cols} grid has {agents} agents; set `graph.n` = {agents} or \
                         leave it out"
                    );
                    return Err(self.fail("graph.n", raw.spans.get("graph.n"), &message));
                }
                _ if agents > MAX_AGENTS => {
                    let m = families::grid_edge_count(rows, cols);
                    let err = GraphError::TooManyEdges(m);
                    let message = format!(
                        "a {rows} x {cols} grid has {agents} agents: {err}; use fewer `graph.rows` or `graph.cols`"
                    );
                    return Err(self.fail("graph.rows", raw.spans.get("graph.rows"), &message));
                }
                Some(_) => {}
                None if agents < 2 => {
                    let message = format!(
                        "a {rows} x {cols} grid has {agents} agent and no edge; a game needs at least 2 agents, so \
                         raise `graph.rows` or `graph.cols`"
                    );
                    return Err(self.fail("graph.rows", raw.spans.get("graph.rows"), &message));
                }
                None => raw.n = Some(agents),
            }
        }
        Ok(())
    }

    /// The edges of a family with parameters (`max_connectivity`, `grid`,
    /// `erdos_renyi`), after [`Checker::check_family_keys`].
    fn family_edges(&self, raw: &Raw, family: Family, n: usize) -> Res<Vec<(usize, usize)>> {
        let span_of = |k: &str| raw.spans.get(k).cloned();
        match family {
            Family::MaxConnectivity => {
                let m = raw.family_m.ok_or_else(|| self.missing("graph.m"))?;
                let most = n.saturating_mul(n - 1) / 2;
                if m > MAX_EDGES {
                    let message = format!("`graph.m` = {m}: at most {MAX_EDGES} edges are supported; lower it");
                    return Err(self.fail("graph.m", span_of("graph.m").as_ref(), &message));
                }
                families::max_connectivity(n, m).ok_or_else(|| {
                    let message = format!(
                        "`graph.m` = {m} is out of range for `graph.n` = {n}: a connected graph on {n} agents has \
                         between {} and {most} edges",
                        n - 1
                    );
                    self.fail("graph.m", span_of("graph.m").as_ref(), &message)
                })
            }
            Family::Grid => {
                let rows = raw.rows.ok_or_else(|| self.missing("graph.rows"))?;
                let cols = raw.cols.ok_or_else(|| self.missing("graph.cols"))?;
                let m = families::grid_edge_count(rows, cols);
                if m > MAX_EDGES {
                    let err = GraphError::TooManyEdges(m);
                    let message = format!("a {rows} x {cols} grid: {err}; use fewer `graph.rows` or `graph.cols`");
                    return Err(self.fail("graph.rows", span_of("graph.rows").as_ref(), &message));
                }
                Ok(families::grid(rows, cols))
            }
            _ => {
                let p = raw.p.ok_or_else(|| self.missing("graph.p"))?;
                let seed = raw.seed.ok_or_else(|| self.missing("graph.seed"))?;
                families::erdos_renyi(n, p, seed, RANDOM_GRAPH_TRIES).map_err(|f| {
                    #[expect(clippy::cast_precision_loss, reason = "n <= 65")]
                    let nf = n as f64;
                    let hint = if f.too_many_edges > f.disconnected {
                        format!(
                            "lower `graph.p` (about n(n-1)/2 p = {:.1} edges are expected; at most {MAX_EDGES} fit)",
                            nf * (nf - 1.0) / 2.0 * p
                        )
                    } else {
                        format!(
                            "raise `graph.p` (G(n, p) is usually connected once p > ln(n)/n = {:.3}) or try another \
                             `graph.seed`",
                            nf.ln() / nf
                        )
                    };
                    let message = format!(
                        "`graph.kind` = \"erdos_renyi\" with n = {n}, p = {p}, seed = {seed} gave no connected graph \
                         with at most {MAX_EDGES} edges in {} tries ({} disconnected, {} with more than {MAX_EDGES} \
                         edges); {hint}",
                        f.tries, f.disconnected, f.too_many_edges
                    );
                    self.fail("graph.p", span_of("graph.p").as_ref(), &message)
                })
            }
        }
    }

    fn check_states(&self, raw: &Raw) -> Res<()> {
        let n = raw.n.ok_or_else(|| self.missing("graph.n"))?;
        let x = raw.x.as_ref().ok_or_else(|| self.missing("initial.x"))?;
        if x.len() != n {
            let message =
                format!("`initial.x` has {} states but `graph.n` = {n}; give one initial state per agent", x.len());
            return Err(self.fail("initial.x", raw.spans.get("initial.x"), &message));
        }
        Ok(())
    }

    /// The energy ever available, kappa + rho K, must fit in an [`Energy`].
    fn check_budget(&self, raw: &Raw, player: &str, params: &PlayerRaw) -> Res<()> {
        let steps = raw.steps.ok_or_else(|| self.missing("game.steps"))?;
        let kappa = params.kappa.ok_or_else(|| self.missing(&format!("{player}.kappa")))?;
        let rho = params.rho.ok_or_else(|| self.missing(&format!("{player}.rho")))?;
        let fits = u64::try_from(steps)
            .ok()
            .and_then(|k| rho.checked_mul(k))
            .and_then(|total| total.checked_add(kappa))
            .is_some();
        if !fits {
            let dotted = format!("{player}.rho");
            let message = format!(
                "`{dotted}` = {rho} is too large for `game.steps` = {steps}: the energy ever available, \
                 kappa + rho * steps, exceeds the supported range; use smaller energies or fewer steps"
            );
            return Err(self.fail(&dotted, raw.spans.get(&dotted), &message));
        }
        Ok(())
    }

    fn check_period(&self, raw: &Raw) -> Res<()> {
        let h = raw.horizon.ok_or_else(|| self.missing("game.horizon"))?;
        let t = raw.period.unwrap_or(1);
        if t > h {
            let message = format!(
                "`game.period` T must satisfy 1 <= T <= h (here T = {t}, h = {h}); lower `game.period` or raise `game.horizon`"
            );
            return Err(self.fail("game.period", raw.spans.get("game.period"), &message));
        }
        Ok(())
    }

    fn assemble(&self, raw: Raw, graph: Graph) -> Res<Scenario> {
        let player = |p: &PlayerRaw, name: &str| -> Res<[Energy; 3]> {
            Ok([
                p.kappa.ok_or_else(|| self.missing(&format!("{name}.kappa")))?,
                p.rho.ok_or_else(|| self.missing(&format!("{name}.rho")))?,
                p.beta.ok_or_else(|| self.missing(&format!("{name}.beta")))?,
            ])
        };
        let [a_kappa, a_rho, a_beta] = player(&raw.attacker, "attacker")?;
        let [d_kappa, d_rho, d_beta] = player(&raw.defender, "defender")?;
        let attacker = AttackerParams {
            kappa: a_kappa,
            rho: a_rho,
            beta: a_beta,
            beta_strong: raw.attacker.beta_strong.ok_or_else(|| self.missing("attacker.beta_strong"))?,
        };
        let defender = DefenderParams { kappa: d_kappa, rho: d_rho, beta: d_beta };
        let horizon = raw.horizon.ok_or_else(|| self.missing("game.horizon"))?;
        let model = Model {
            graph,
            a: raw.a.ok_or_else(|| self.missing("game.a"))?,
            b: raw.b.ok_or_else(|| self.missing("game.b"))?,
            horizon,
            z_laplacian: raw.z_laplacian.unwrap_or_default(),
            attacker,
            defender,
            reading: crate::game::Reading::default(),
            general: None,
        };
        let warnings = warnings(&attacker, &defender);
        Ok(Scenario {
            model,
            x0: raw.x.ok_or_else(|| self.missing("initial.x"))?,
            period: raw.period.unwrap_or(1),
            timing: crate::rolling::Timing::uniform(horizon, raw.period.unwrap_or(1)),
            steps: raw.steps.ok_or_else(|| self.missing("game.steps"))?,
            solver: raw.solver.unwrap_or_default(),
            cluster_window: raw.cluster_window.unwrap_or(10),
            cluster_tol: raw.cluster_tol.unwrap_or(1e-3),
            max_nodes: raw.max_nodes.unwrap_or(DEFAULT_MAX_NODES),
            max_memory: crate::solver::DEFAULT_MAX_MEMORY,
            warnings,
        })
    }
}

/// The sign a real number must have.
#[derive(Clone, Copy)]
enum Sign {
    Any,
    NonNegative,
    Positive,
}

/// The message for an unknown top-level key or section.
fn unknown_top_level(name: &str, value: &DeValue<'_>) -> String {
    let is_table = matches!(value, DeValue::Table(_));
    if let Some(s) = nearest(name, SECTIONS.iter().map(|s| s.name)) {
        return if is_table {
            format!("unknown section [{name}]; did you mean [{s}]?")
        } else {
            format!("unknown key `{name}`; did you mean the section [{s}]?")
        };
    }
    let home = SECTIONS.iter().find(|s| s.keys.iter().any(|k| k.name == name));
    if let Some(home) = home.filter(|_| !is_table) {
        return format!(
            "unknown key `{name}`; did you mean `{}.{name}`? (put it under the [{}] section)",
            home.name, home.name
        );
    }
    let all: Vec<String> = SECTIONS.iter().map(|s| format!("[{}]", s.name)).collect();
    let what = if is_table { format!("section [{name}]") } else { format!("key `{name}`") };
    format!("unknown {what}; the sections are {}", all.join(", "))
}

/// The message for an unknown key of a known section.
fn unknown_key(section: &Section, name: &str) -> String {
    let s = section.name;
    if let Some(k) = nearest(name, section.keys.iter().map(|k| k.name)) {
        return format!("unknown key `{s}.{name}`; did you mean `{s}.{k}`?");
    }
    if let Some(home) = SECTIONS.iter().find(|o| o.keys.iter().any(|k| k.name == name)) {
        return format!(
            "unknown key `{s}.{name}`; did you mean `{}.{name}`? (it belongs in the [{}] section)",
            home.name, home.name
        );
    }
    let keys: Vec<&str> = section.keys.iter().map(|k| k.name).collect();
    format!("unknown key `{s}.{name}`; the keys of [{s}] are {}", keys.join(", "))
}

/// The paper's assumptions that the parameters break (not errors).
fn warnings(attacker: &AttackerParams, defender: &DefenderParams) -> Vec<String> {
    let mut out = Vec::new();
    if attacker.beta_strong <= attacker.beta {
        out.push(format!(
            "attacker.beta_strong = {} is not greater than attacker.beta = {}; the paper assumes \
             beta_strong > beta (a strong attack costs more than a normal one)",
            attacker.beta_strong, attacker.beta
        ));
    }
    if attacker.kappa < attacker.rho {
        out.push(format!(
            "attacker.kappa = {} is less than attacker.rho = {}; the paper assumes kappa >= rho",
            attacker.kappa, attacker.rho
        ));
    }
    if defender.kappa < defender.rho {
        out.push(format!(
            "defender.kappa = {} is less than defender.rho = {}; the paper assumes kappa >= rho",
            defender.kappa, defender.rho
        ));
    }
    out
}

#[cfg(test)]
#[expect(clippy::float_cmp, reason = "the values are parsed, not computed")]
mod tests {
    use super::*;

    const VALID: &str = r"# a comment
[graph]
n = 4
edges = [[1,2],[2,3],[3,4]]
weight = 0.2
[initial]
x = [1.0, 0.75, 0.75, -1.0]
[attacker]
kappa = 2.6
rho = 1.1
beta = 1.0
beta_strong = 2.0
[defender]
kappa = 0.8
rho = 0.3
beta = 1.0
[game]
a = 0.9
b = 0.1
horizon = 2
period = 1
steps = 20
";

    fn dec(s: &str) -> Energy {
        Energy::parse_decimal(s).unwrap()
    }

    /// `VALID` with the line starting with `prefix` replaced by `line`
    /// (removed when `line` is empty).
    fn with(prefix: &str, line: &str) -> String {
        let mut found = false;
        let out: Vec<&str> = VALID
            .lines()
            .filter_map(|l| {
                if !found && l.starts_with(prefix) {
                    found = true;
                    (!line.is_empty()).then_some(line)
                } else {
                    Some(l)
                }
            })
            .collect();
        assert!(found, "no line starts with {prefix}");
        out.join("\n") + "\n"
    }

    /// `VALID` with `extra` appended after the line starting with `after`.
    fn insert(after: &str, extra: &str) -> String {
        let mut out = String::new();
        for l in VALID.lines() {
            out.push_str(l);
            out.push('\n');
            if l.starts_with(after) {
                out.push_str(extra);
                out.push('\n');
            }
        }
        out
    }

    fn err(text: &str) -> ScenarioError {
        match Scenario::from_toml_str(text, "s.toml") {
            Ok(s) => panic!("expected an error, got {s:?}"),
            Err(e) => e,
        }
    }

    #[track_caller]
    fn assert_err(text: &str, key: &str, parts: &[&str]) -> ScenarioError {
        let e = err(text);
        assert_eq!(e.file, "s.toml");
        assert_eq!(e.key.as_deref(), Some(key), "message: {}", e.message);
        for p in parts {
            assert!(e.message.contains(p), "message {:?} lacks {p:?}", e.message);
        }
        e
    }

    #[test]
    fn valid_scenario_parses_to_expected_values() {
        let s = Scenario::from_toml_str(VALID, "s.toml").unwrap();
        let m = &s.model;
        assert_eq!(m.graph.n(), 4);
        assert_eq!(m.graph.edges(), &[(0, 1), (1, 2), (2, 3)]);
        assert_eq!(m.graph.weights(), &[0.2, 0.2, 0.2]);
        assert_eq!(s.x0, vec![1.0, 0.75, 0.75, -1.0]);
        assert_eq!(m.attacker.kappa, dec("2.6"));
        assert_eq!(m.attacker.rho, dec("1.1"));
        assert_eq!(m.attacker.rho.raw(), 11 * crate::energy::SCALE / 10);
        assert_eq!(m.attacker.beta, Energy::from_int(1));
        assert_eq!(m.attacker.beta_strong, Energy::from_int(2));
        assert_eq!(m.defender, DefenderParams { kappa: dec("0.8"), rho: dec("0.3"), beta: Energy::from_int(1) });
        assert_eq!((m.a, m.b, m.horizon), (0.9, 0.1, 2));
        assert_eq!((s.period, s.steps), (1, 20));
        assert_eq!(m.z_laplacian, ZLaplacian::Complete);
        assert_eq!(s.solver, SolverKind::Exact);
        assert_eq!(s.cluster_window, 10);
        assert_eq!(s.cluster_tol, 1e-3);
        assert_eq!(s.max_nodes, DEFAULT_MAX_NODES);
        assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    }

    #[test]
    fn optional_keys_are_read() {
        let text = insert(
            "steps",
            "z_laplacian = \"graph\"\nsolver = \"brute\"\ncluster_window = 3\ncluster_tol = 1e-6\nmax_nodes = 1e9",
        );
        let s = Scenario::from_toml_str(&text, "s.toml").unwrap();
        assert_eq!(s.model.z_laplacian, ZLaplacian::Graph);
        assert_eq!(s.solver, SolverKind::Brute);
        assert_eq!(s.cluster_window, 3);
        assert_eq!(s.cluster_tol, 1e-6);
        assert_eq!(s.max_nodes, 1_000_000_000);
        let s =
            Scenario::from_toml_str(&with("horizon", "horizon = 3").replace("period = 1", "period = 3"), "s").unwrap();
        assert_eq!((s.model.horizon, s.period), (3, 3));
        let s = Scenario::from_toml_str(&with("period", ""), "s").unwrap();
        assert_eq!(s.period, 1);
    }

    #[test]
    fn integer_and_float_spellings_are_both_accepted() {
        let text = VALID
            .replace("kappa = 2.6", "kappa = 3")
            .replace("beta = 1.0", "beta = 1")
            .replace("a = 0.9", "a = 1")
            .replace("steps = 20", "steps = 20.0")
            .replace("n = 4", "n = 4.0")
            .replace("[[1,2],[2,3],[3,4]]", "[[1.0,2],[2,3.0],[3,4]]")
            .replace("horizon = 2", "horizon = 2e0")
            .replace("x = [1.0, 0.75, 0.75, -1.0]", "x = [1, 0.75, 0.75, -1]");
        let s = Scenario::from_toml_str(&text, "s.toml").unwrap();
        assert_eq!(s.model.attacker.kappa, Energy::from_int(3));
        assert_eq!(s.model.attacker.beta, Energy::from_int(1));
        assert_eq!(s.model.defender.beta, Energy::from_int(1));
        assert_eq!(s.model.a, 1.0);
        assert_eq!((s.steps, s.model.horizon, s.model.graph.n()), (20, 2, 4));
        assert_eq!(s.model.graph.m(), 3);
        assert_eq!(s.x0, vec![1.0, 0.75, 0.75, -1.0]);
        let s = Scenario::from_toml_str(&insert("steps", "max_nodes = 5000"), "s").unwrap();
        assert_eq!(s.max_nodes, 5000);
    }

    #[test]
    fn energies_use_the_decimal_written() {
        // 0.1 + 0.2 is exactly 0.3, and 17 significant digits are kept exactly.
        let text = VALID.replace("rho = 1.1", "rho = 0.30000000000000001");
        let s = Scenario::from_toml_str(&text, "s").unwrap();
        assert_eq!(s.model.attacker.rho, dec("0.30000000000000001"));
        let text = VALID.replace("rho = 1.1", "rho = 1_000.5");
        assert_eq!(Scenario::from_toml_str(&text, "s").unwrap().model.attacker.rho, dec("1000.5"));
    }

    #[test]
    fn families_build_their_edges() {
        let text = with("edges", "kind = \"complete\"")
            .replace("n = 4", "n = 5")
            .replace("x = [1.0, 0.75, 0.75, -1.0]", "x = [1.0, 0.75, 0.75, -1.0, 0.0]");
        let text = text.replace("weight = 0.2", "weight = 0.1");
        let s = Scenario::from_toml_str(&text, "s").unwrap();
        assert_eq!(s.model.graph.m(), 10);
        assert_eq!(s.model.graph.edges(), families::complete(5).as_slice());
        for (kind, m) in [("path", 3), ("cycle", 4), ("star", 3)] {
            let s = Scenario::from_toml_str(&with("edges", &format!("kind = \"{kind}\"")), "s").unwrap();
            assert_eq!(s.model.graph.m(), m, "{kind}");
        }
    }

    /// `VALID` with its graph replaced by `graph` (the lines after `[graph]`
    /// up to `weight`), and `n` initial states.
    fn with_graph(graph: &str, n: usize) -> String {
        let x: Vec<String> = (0..n).map(|i| format!("{i}.0")).collect();
        VALID
            .replace("n = 4\nedges = [[1,2],[2,3],[3,4]]\nweight = 0.2", graph)
            .replace("x = [1.0, 0.75, 0.75, -1.0]", &format!("x = [{}]", x.join(", ")))
    }

    #[test]
    fn generated_families() {
        let s = Scenario::from_toml_str(&with_graph("n = 6\nkind = \"max_connectivity\"\nm = 9\nweight = 0.1", 6), "s")
            .unwrap();
        assert_eq!(s.model.graph.m(), 9);
        assert_eq!(s.model.graph.edges(), families::max_connectivity(6, 9).unwrap().as_slice());
        let s =
            Scenario::from_toml_str(&with_graph("kind = \"grid\"\nrows = 2\ncols = 3\nweight = 0.2", 6), "s").unwrap();
        assert_eq!((s.model.graph.n(), s.model.graph.m()), (6, 7));
        let s =
            Scenario::from_toml_str(&with_graph("n = 6\nkind = \"grid\"\nrows = 3\ncols = 2\nweight = 0.2", 6), "s")
                .unwrap();
        assert_eq!(s.model.graph.edges(), families::grid(3, 2).as_slice());
        let text = with_graph("n = 7\nkind = \"erdos_renyi\"\np = 0.5\nseed = 3\nweight = 0.1", 7);
        let a = Scenario::from_toml_str(&text, "s").unwrap();
        let b = Scenario::from_toml_str(&text, "s").unwrap();
        assert_eq!(a.model.graph, b.model.graph, "deterministic given the seed");
        assert_eq!(a.model.graph.edges(), families::erdos_renyi(7, 0.5, 3, 1000).unwrap().as_slice());
    }

    #[test]
    fn family_keys_are_checked() {
        let g = |graph: &str, n| with_graph(graph, n);
        assert_err(
            &g("n = 6\nkind = \"max_connectivity\"\nweight = 0.1", 6),
            "graph.m",
            &["missing key `graph.m`", "\"max_connectivity\" needs `graph.m`"],
        );
        assert_err(
            &g("n = 6\nkind = \"max_connectivity\"\nm = 4\nweight = 0.1", 6),
            "graph.m",
            &["`graph.m` = 4 is out of range for `graph.n` = 6", "between 5 and 15 edges"],
        );
        assert_err(&g("n = 12\nkind = \"max_connectivity\"\nm = 65\nweight = 0.01", 12), "graph.m", &["at most 64"]);
        assert_err(
            &g("n = 4\nkind = \"path\"\nm = 3\nweight = 0.2", 4),
            "graph.m",
            &["`graph.m` is only used with `graph.kind` = \"max_connectivity\" (here `graph.kind` = \"path\")"],
        );
        assert_err(
            &g("n = 4\nedges = [[1,2],[2,3],[3,4]]\nrows = 2\nweight = 0.2", 4),
            "graph.rows",
            &["only used with `graph.kind` = \"grid\"", "listed in `graph.edges`"],
        );
        assert_err(
            &g("kind = \"grid\"\nrows = 2\nweight = 0.2", 4),
            "graph.cols",
            &["needs `graph.rows` and `graph.cols`"],
        );
        assert_err(&g("kind = \"path\"\nweight = 0.2", 4), "graph.n", &["missing key `graph.n`"]);
        assert_err(
            &g("n = 5\nkind = \"grid\"\nrows = 2\ncols = 3\nweight = 0.2", 5),
            "graph.n",
            &["2 x 3 grid has 6 agents"],
        );
        assert_err(&g("kind = \"grid\"\nrows = 1\ncols = 1\nweight = 0.2", 1), "graph.rows", &["at least 2 agents"]);
        assert_err(
            &g("kind = \"grid\"\nrows = 6\ncols = 7\nweight = 0.2", 42),
            "graph.rows",
            &["71 edges", "at most 64"],
        );
        assert_err(&g("kind = \"grid\"\nrows = 0\ncols = 3\nweight = 0.2", 3), "graph.rows", &[">= 1"]);
        assert_err(
            &g("kind = \"grid\"\nrows = 1000000000000\ncols = 1000000000\nweight = 0.2", 3),
            "graph.rows",
            &["1000000000000 x 1000000000 grid", "at most 64"],
        );
        assert_err(&g("kind = \"grid\"\nrows = 2\ncols = 3\nweight = 0.4", 6), "graph.weight", &["agent 2"]);
        assert_err(&g("n = 7\nkind = \"erdos_renyi\"\np = 0.5\nweight = 0.1", 7), "graph.seed", &["missing key"]);
        assert_err(&g("n = 7\nkind = \"erdos_renyi\"\np = 1.5\nseed = 1\nweight = 0.1", 7), "graph.p", &["<= 1"]);
        assert_err(&g("n = 7\nkind = \"erdos_renyi\"\np = 0\nseed = 1\nweight = 0.1", 7), "graph.p", &["> 0"]);
        assert_err(&g("n = 7\nkind = \"erdos_renyi\"\np = 0.5\nseed = -1\nweight = 0.1", 7), "graph.seed", &[">= 0"]);
        assert_err(
            &g("n = 30\nkind = \"erdos_renyi\"\np = 0.01\nseed = 1\nweight = 0.01", 30),
            "graph.p",
            &["no connected graph", "1000 tries", "raise `graph.p`"],
        );
        assert_err(
            &g("n = 30\nkind = \"erdos_renyi\"\np = 0.9\nseed = 1\nweight = 0.01", 30),
            "graph.p",
            &["more than 64 edges", "lower `graph.p`"],
        );
        assert_err(&g("n = 4\nkind = \"grd\"\nweight = 0.2", 4), "graph.kind", &["did you mean \"grid\"?"]);
        assert_err(
            &g("n = 4\nkind = \"path\"\nsed = 3\nweight = 0.2", 4),
            "graph.sed",
            &["did you mean `graph.seed`?"],
        );
    }

    #[test]
    fn unknown_family_lists_the_valid_ones() {
        assert_err(
            &with("edges", "kind = \"ring\""),
            "graph.kind",
            &["\"ring\"", "\"path\"", "\"cycle\"", "\"complete\"", "\"star\"", "line 4"],
        );
        assert_err(&with("edges", "kind = \"compete\""), "graph.kind", &["did you mean \"complete\"?"]);
        assert_err(&with("edges", "kind = 3"), "graph.kind", &["must be a string", "found an integer"]);
    }

    #[test]
    fn complete_graph_too_big_is_rejected_before_building() {
        let x: Vec<String> = (0..12).map(|_| "0.0".to_string()).collect();
        let text = with("edges", "kind = \"complete\"")
            .replace("n = 4", "n = 12")
            .replace("x = [1.0, 0.75, 0.75, -1.0]", &format!("x = [{}]", x.join(", ")))
            .replace("weight = 0.2", "weight = 0.01");
        assert_err(&text, "graph.kind", &["66 edges", "at most 64"]);
        // A cycle on 65 agents has 65 edges.
        let x: Vec<String> = (0..65).map(|_| "0.0".to_string()).collect();
        let text = with("edges", "kind = \"cycle\"")
            .replace("n = 4", "n = 65")
            .replace("x = [1.0, 0.75, 0.75, -1.0]", &format!("x = [{}]", x.join(", ")));
        assert_err(&text, "graph.kind", &["65 edges", "at most 64"]);
    }

    #[test]
    fn too_many_listed_edges() {
        let edges: Vec<String> = (1..=65).map(|i| format!("[{i},{}]", i + 1)).collect();
        let text = with("edges", &format!("edges = [{}]", edges.join(",")));
        assert_err(&text, "graph.edges", &["65 edges", "at most 64"]);
    }

    #[test]
    fn syntax_error_gives_line_and_column() {
        let text = "[graph]\nn = 4\nedges = = [[1,2]]\n";
        let e = err(text);
        assert_eq!(e.key, None);
        assert!(e.message.starts_with("TOML syntax error at line 3, column 9"), "{}", e.message);
        let e = err("[graph\nn = 4\n");
        assert!(e.message.contains("line 1"), "{}", e.message);
        let e = err(&format!("{VALID}steps = 5\n"));
        assert!(e.message.contains("line 23") && e.message.contains("duplicate key"), "{}", e.message);
        assert_eq!(e.to_string(), format!("s.toml: {}", e.message));
    }

    #[test]
    fn line_col_counts_characters() {
        let c = Checker { text: "ab\nçd\n", file: "f" };
        assert_eq!(c.line_col(0), (1, 1));
        assert_eq!(c.line_col(3), (2, 1));
        assert_eq!(c.line_col(5), (2, 2)); // after the 2-byte 'ç'
        assert_eq!(c.line_col(4), (2, 1)); // inside 'ç': clamped to its start
        assert_eq!(c.line_col(100), (3, 1));
    }

    #[test]
    fn unknown_keys_suggest_the_nearest() {
        let e = assert_err(
            &VALID.replace("kappa = 2.6", "kapa = 2.6"),
            "attacker.kapa",
            &["unknown key `attacker.kapa`; did you mean `attacker.kappa`?", "line 9"],
        );
        assert!(!e.message.contains("missing"));
        assert_err(&insert("beta_strong", "horizon = 3"), "attacker.horizon", &["did you mean `game.horizon`?"]);
        assert_err(
            &insert("steps", "zzzzzz = 3"),
            "game.zzzzzz",
            &["unknown key `game.zzzzzz`", "a, b, horizon, period, steps"],
        );
        assert_err(&insert("steps", "step = 3"), "game.step", &["did you mean `game.steps`?"]);
    }

    #[test]
    fn unknown_sections_suggest_the_nearest() {
        assert_err(
            &VALID.replace("[attacker]", "[atacker]"),
            "atacker",
            &["unknown section [atacker]; did you mean [attacker]?", "line 8"],
        );
        assert_err(&format!("{VALID}[plot]\nx = 1\n"), "plot", &["unknown section [plot]", "[graph], [initial]"]);
        assert_err(&format!("steps = 3\n{VALID}"), "steps", &["did you mean `game.steps`?"]);
        assert_err(&format!("{VALID}[game.extra]\nq = 1\n"), "game.extra", &["unknown key `game.extra`"]);
    }

    #[test]
    fn unknown_keys_come_before_missing_and_value_errors() {
        let text = with("horizon", "").replace("kappa = 2.6", "kappa = \"x\"") + "[game2]\n";
        assert_err(&text, "game2", &["unknown section"]);
        let text = with("horizon", "").replace("kappa = 2.6", "kappa = \"x\"");
        assert_err(&text, "game.horizon", &["missing key"]);
    }

    #[test]
    fn section_must_be_a_table() {
        let text = format!("initial = 3\n{}", VALID.replace("[initial]\nx = [1.0, 0.75, 0.75, -1.0]\n", ""));
        assert_err(&text, "initial", &["`initial` must be a table", "found an integer", "line 1"]);
        let text = format!("{VALID}[[game]]\nq = 1\n");
        assert!(err(&text).message.contains("duplicate key"), "{}", err(&text).message);
    }

    #[test]
    fn missing_keys_say_what_they_are() {
        assert_err(
            &with("horizon", ""),
            "game.horizon",
            &["missing key `game.horizon` (the horizon h, an integer >= 1)"],
        );
        assert_err(&with("beta_strong", ""), "attacker.beta_strong", &["missing key `attacker.beta_strong`"]);
        assert_err(&with("n =", ""), "graph.n", &["missing key `graph.n`"]);
        assert_err(&with("edges", ""), "graph.edges", &["`graph.edges`", "`graph.kind`"]);
        assert_err(&with("weight", ""), "graph.weight", &["`graph.weight`", "`graph.weights`"]);
        let text = VALID.replace("[defender]\nkappa = 0.8\nrho = 0.3\nbeta = 1.0\n", "");
        assert_err(&text, "defender", &["missing section [defender]", "kappa, rho, beta"]);
        assert_err("", "graph", &["missing section [graph]"]);
    }

    #[test]
    fn exactly_one_of_a_pair() {
        assert_err(&insert("weight", "kind = \"path\""), "graph.kind", &["both", "exactly one"]);
        assert_err(&insert("weight", "weights = [0.1, 0.1, 0.1]"), "graph.weights", &["both", "exactly one"]);
    }

    #[test]
    fn wrong_types() {
        assert_err(
            &VALID.replace("kappa = 2.6", "kappa = \"2.6\""),
            "attacker.kappa",
            &["`attacker.kappa` must be a number, found a string", "line 9"],
        );
        assert_err(&with("horizon", "horizon = true"), "game.horizon", &["must be a number, found a boolean"]);
        assert_err(&with("x =", "x = 1.0"), "initial.x", &["must be an array of numbers, found a float"]);
        assert_err(&with("x =", "x = [1.0, \"a\", 0, 0]"), "initial.x", &["`initial.x[1]` must be a number"]);
        assert_err(&insert("steps", "solver = 1"), "game.solver", &["must be a string", "found an integer"]);
        assert_err(&insert("steps", "solver = \"fast\""), "game.solver", &["\"exact\", \"brute\"", "\"fast\""]);
        assert_err(&insert("steps", "z_laplacian = \"grap\""), "game.z_laplacian", &["did you mean \"graph\"?"]);
    }

    #[test]
    fn integer_keys_need_whole_numbers() {
        assert_err(&with("steps", "steps = 20.5"), "game.steps", &["`game.steps` must be a whole number, found 20.5"]);
        assert_err(&with("steps", "steps = 0"), "game.steps", &["`game.steps` must be an integer >= 1, found 0"]);
        assert_err(&with("steps", "steps = -3"), "game.steps", &["found -3"]);
        assert_err(&with("horizon", "horizon = 0"), "game.horizon", &["`game.horizon` must be an integer >= 1"]);
        assert_err(&with("period", "period = 0"), "game.period", &["`game.period` must be an integer >= 1"]);
        assert_err(&insert("steps", "cluster_window = 0"), "game.cluster_window", &[">= 1"]);
        let s = Scenario::from_toml_str(&insert("steps", "max_nodes = 1.5e3"), "s").unwrap();
        assert_eq!(s.max_nodes, 1500);
        assert_err(&insert("steps", "max_nodes = 1.5"), "game.max_nodes", &["whole number"]);
        assert_err(&insert("steps", "max_nodes = 0"), "game.max_nodes", &[">= 1"]);
        assert_err(&insert("steps", "max_nodes = 1e30"), "game.max_nodes", &["too large"]);
        assert_err(&with("steps", "steps = 99999999999999999999"), "game.steps", &["too large"]);
    }

    #[test]
    fn n_must_be_between_2_and_65() {
        assert_err(&with("n =", "n = 1"), "graph.n", &["`graph.n` must be an integer >= 2", "at least one edge"]);
        assert_err(&with("n =", "n = 66"), "graph.n", &["n <= 65"]);
        assert_err(&with("n =", "n = 1e12"), "graph.n", &["n <= 65"]);
    }

    #[test]
    fn period_must_not_exceed_horizon() {
        assert_err(
            &with("period", "period = 3"),
            "game.period",
            &["game.period` T must satisfy 1 <= T <= h (here T = 3, h = 2)", "line 21"],
        );
    }

    #[test]
    fn initial_states_match_n() {
        assert_err(&with("x =", "x = [1.0, 2.0]"), "initial.x", &["2 states", "`graph.n` = 4"]);
    }

    #[test]
    fn nan_and_inf_are_rejected_everywhere() {
        assert_err(&with("x =", "x = [1.0, nan, 0, 0]"), "initial.x", &["`initial.x[1]` must be a finite number"]);
        assert_err(&with("a =", "a = inf"), "game.a", &["finite"]);
        assert_err(&VALID.replace("kappa = 2.6", "kappa = -inf"), "attacker.kappa", &["finite"]);
        assert_err(&with("weight", "weight = nan"), "graph.weight", &["finite"]);
        assert_err(&insert("steps", "cluster_tol = +inf"), "game.cluster_tol", &["finite"]);
        assert_err(&with("steps", "steps = inf"), "game.steps", &["finite"]);
    }

    #[test]
    fn negative_numbers_are_rejected() {
        assert_err(&with("a =", "a = -0.5"), "game.a", &["`game.a` must be >= 0, found -0.5"]);
        assert_err(&with("b =", "b = -1"), "game.b", &["`game.b` must be >= 0, found -1"]);
        assert_err(&VALID.replace("kappa = 2.6", "kappa = -1"), "attacker.kappa", &["must be >= 0"]);
        assert_err(&VALID.replace("rho = 0.3", "rho = -0.3"), "defender.rho", &["must be >= 0"]);
        assert_err(&insert("steps", "cluster_tol = 0"), "game.cluster_tol", &["must be > 0"]);
        assert_err(&with("weight", "weight = 0"), "graph.weight", &["must be > 0"]);
        assert_err(&with("weight", "weights = [0.1, -0.1, 0.1]"), "graph.weights", &["`graph.weights[1]` must be > 0"]);
        // kappa and rho may be zero.
        let text = VALID.replace("kappa = 2.6", "kappa = 0").replace("rho = 0.3", "rho = 0.0");
        assert!(Scenario::from_toml_str(&text, "s").is_ok());
    }

    #[test]
    fn costs_must_be_positive() {
        let text = VALID.replacen("beta = 1.0", "beta = 0", 1);
        assert_err(&text, "attacker.beta", &["`attacker.beta` must be > 0", "cost"]);
        assert_err(&with("beta_strong", "beta_strong = 0.0"), "attacker.beta_strong", &["must be > 0"]);
        let text = VALID.replace("rho = 0.3\nbeta = 1.0", "rho = 0.3\nbeta = -2");
        assert_err(&text, "defender.beta", &["must be > 0"]);
    }

    #[test]
    fn energies_must_be_representable() {
        let text = VALID.replace("kappa = 2.6", "kappa = 0.1234567890123456789");
        assert_err(&text, "attacker.kappa", &["more than 18 decimal places"]);
        let text = VALID.replace("kappa = 2.6", "kappa = 1e16");
        assert_err(&text, "attacker.kappa", &["`attacker.kappa` = 1e16 is too large"]);
        let text = VALID.replace("kappa = 2.6", "kappa = 10000000000000000");
        assert_err(&text, "attacker.kappa", &["too large"]);
    }

    #[test]
    fn energy_ever_available_must_fit() {
        let text = VALID.replace("rho = 1.1", "rho = 1e15").replace("steps = 20", "steps = 1000000");
        assert_err(&text, "attacker.rho", &["too large", "kappa + rho * steps"]);
        let text = VALID.replace("rho = 0.3", "rho = 1e15").replace("steps = 20", "steps = 1000000");
        assert_err(&text, "defender.rho", &["too large"]);
    }

    #[test]
    fn bad_edges() {
        assert_err(
            &with("edges", "edges = [[1,2],[2,3],[3,5]]"),
            "graph.edges",
            &["edge 2 (3-5) names agent 5, but agents are numbered 1 to 4", "line 4"],
        );
        assert_err(&with("edges", "edges = [[1,2],[2,3],[3,3],[3,4]]"), "graph.edges", &["self-loop"]);
        assert_err(&with("edges", "edges = [[1,2],[2,3],[3,4],[2,1]]"), "graph.edges", &["repeats edge 0"]);
        assert_err(&with("edges", "edges = [[1,2],[3,4]]"), "graph.edges", &["not connected", "[3, 4]"]);
        assert_err(
            &with("edges", "edges = [[1,2],[2,3],[0,4]]"),
            "graph.edges",
            &["`graph.edges[2]` must be an integer >= 1 (agents are numbered from 1), found 0"],
        );
        assert_err(
            &with("edges", "edges = [[1,2],[2,3],[3,4,1]]"),
            "graph.edges",
            &["`graph.edges[2]` must be a pair", "array of 3 items"],
        );
        assert_err(&with("edges", "edges = [[1,2],[2,3],\"3-4\"]"), "graph.edges", &["found a string"]);
        assert_err(&with("edges", "edges = [[1,2],[2,3],[3,\"4\"]]"), "graph.edges", &["must be a number"]);
        assert_err(&with("edges", "edges = [[1,2],[2,3],[3,4.5]]"), "graph.edges", &["whole number"]);
        assert_err(&with("edges", "edges = []"), "graph.edges", &["empty"]);
        assert_err(&with("edges", "edges = 3"), "graph.edges", &["must be an array of pairs"]);
    }

    #[test]
    fn bad_weights() {
        assert_err(&with("weight", "weights = [0.1, 0.1]"), "graph.weights", &["2 weights were given for 3 edges"]);
        assert_err(
            &with("weight", "weight = 0.5"),
            "graph.weight",
            &["the weights of agent 2 sum to 1", "lower `graph.weight`"],
        );
        assert_err(&with("weight", "weights = [0.1, 0.6, 0.6]"), "graph.weights", &["agent 3"]);
    }

    #[test]
    fn warnings_are_produced() {
        let text = VALID
            .replace("beta_strong = 2.0", "beta_strong = 1.0")
            .replace("kappa = 2.6", "kappa = 1.0")
            .replace("kappa = 0.8", "kappa = 0.2");
        let s = Scenario::from_toml_str(&text, "s").unwrap();
        assert_eq!(s.warnings.len(), 3, "{:?}", s.warnings);
        assert!(s.warnings[0].contains("the paper assumes beta_strong > beta"));
        assert!(s.warnings[1].contains("attacker.kappa = 1 is less than attacker.rho = 1.1"));
        assert!(s.warnings[2].contains("defender.kappa") && s.warnings[2].contains("kappa >= rho"));
    }

    #[test]
    fn values_are_checked_in_file_order() {
        // [game] before [attacker]: the game error is reported first.
        let text = VALID.replace("kappa = 2.6", "kappa = -1").replace("steps = 20", "steps = 0");
        assert_err(&text, "attacker.kappa", &[]);
        let (head, game) = text.split_at(text.find("[game]").unwrap());
        let reordered = format!("{game}{head}");
        assert_err(&reordered, "game.steps", &[]);
    }

    #[test]
    fn load_reads_files_and_reports_missing_ones() {
        let e = Scenario::load(Path::new("/nonexistent/dir/s.toml")).unwrap_err();
        assert_eq!(e.file, "/nonexistent/dir/s.toml");
        assert_eq!(e.key, None);
        assert_eq!(e.message, "cannot read scenario file: No such file or directory");
        let dir = std::env::temp_dir().join(format!("rhgame-scenario-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("ok.toml");
        std::fs::write(&path, VALID).unwrap();
        let s = Scenario::load(&path).unwrap();
        assert_eq!(s.steps, 20);
        std::fs::write(&path, "[graph]\nn = \n").unwrap();
        let e = Scenario::load(&path).unwrap_err();
        assert_eq!(e.file, path.display().to_string());
        assert!(e.message.contains("line 2"), "{}", e.message);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn shipped_examples_and_vectors_parse() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        let dirs = [root.join("examples"), root.join("crates/rhgame/tests/vectors")];
        let mut parsed = 0;
        for dir in dirs {
            for entry in std::fs::read_dir(&dir).unwrap() {
                let path = entry.unwrap().path();
                let result = path.extension().filter(|e| *e == "toml").map(|_| Scenario::load(&path));
                match result {
                    Some(Err(e)) => panic!("{e}"),
                    Some(Ok(_)) => parsed += 1,
                    None => {}
                }
            }
        }
        assert!(parsed >= 33, "the examples and the 30 vectors: {parsed}");
    }

    #[test]
    fn levenshtein_and_nearest() {
        assert_eq!(levenshtein("kapa", "kappa"), 1);
        assert_eq!(levenshtein("", "abc"), 3);
        assert_eq!(levenshtein("flaw", "lawn"), 2);
        assert_eq!(nearest("kapa", ["kappa", "rho"]), Some("kappa"));
        assert_eq!(nearest("foo", ["kappa", "rho"]), None);
    }
}
