//! The scenario schema: every section and key of a scenario file, whether it
//! is needed, what it means, how its value is read and its default (paper
//! Secs. 2-4 parameters; docs/MODEL.md).
//!
//! [`SECTIONS`] is the one place a key is declared. It drives the unknown-
//! and missing-key checks and their suggestions, [`super::check_key`] for
//! sweeps, the reading of every value (its [`Kind`] picks the reader, and
//! the value lands in [`super::Values`] under its dotted name) and the key
//! list of [`keys`] for the documentation. Adding a plain key is one entry
//! here plus the line of `assemble` that puts its value in the [`Scenario`].
//! The options of the keys that name one are here too, the graph families
//! of `graph.kind` ([`FAMILIES`]) among them, and the defaults of the
//! budgets. A player's types (`[[attacker.types]]`, [`Kind::Types`]) may
//! give the section's energy keys ([`energy_keys`]); their dotted keys,
//! `attacker.types.NAME.KEY`, are keys for sweeps too ([`split_type_key`]).
//!
//! [`Scenario`]: super::Scenario

use toml::de::{DeTable, DeValue};

use crate::format::ColumnType;
use crate::game::{GroupIndex, LastGame, Supply, Ties, WeightsScheme, ZState};
use crate::input::{format_byte_size, nearest};
use crate::payoff::ZLaplacian;
use crate::solver::{DEFAULT_MAX_MEMORY, SolverKind};

/// Default `game.max_nodes`: search budget per game.
pub const DEFAULT_MAX_NODES: u64 = 1_000_000_000;

/// The smallest `game.max_memory` accepted, 1MiB.
pub const MIN_MAX_MEMORY: u64 = 1024 * 1024;

/// The most types one player may have (`[[attacker.types]]`).
pub const MAX_TYPES: usize = 16;

/// How far from 1 one player's priors may sum.
pub(crate) const PRIOR_TOLERANCE: f64 = 1e-9;

/// Whether a key must be present.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Need {
    Required,
    Optional,
    /// Exactly one key of this group of the section (the key is one of them).
    OneOf(&'static [&'static str]),
    /// At most one key of this group; and one of them unless one of the
    /// keys `unless` is given (whose value may stand in for them, checked
    /// when it is read: a graph file's weights, a weights scheme).
    OneOfUnless {
        group: &'static [&'static str],
        unless: &'static [&'static str],
    },
    /// Required unless the section's `kind` is `kind` (a grid knows n) or
    /// the key `unless` is given (a graph file knows n).
    RequiredUnless {
        kind: &'static str,
        unless: &'static str,
    },
    /// Used only with the section's `kind` equal to one of these families,
    /// and required with each of them (checked after the values are read).
    WithKinds(&'static [&'static str]),
}

/// The sign a real number must have.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Sign {
    Any,
    NonNegative,
    Positive,
    /// A fraction: 0 <= x < 1.
    Fraction,
}

/// What the items of an array belong to, for messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Items {
    Agents,
    Edges,
}

/// How a key's value is read, and what it becomes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Kind {
    /// The number of agents `graph.n`: a count >= 2 that a connected graph
    /// with at most [`crate::graph::MAX_EDGES`] edges can have.
    Agents,
    /// A count of things (`usize`), at least `min`.
    Count { min: u64 },
    /// A whole number (`u64`), at least `min`.
    Whole { min: u64 },
    /// A finite real number with a sign condition.
    Real(Sign),
    /// A probability, 0 < p <= 1.
    Probability,
    /// An array of finite reals with a sign condition, one per agent or
    /// per edge.
    Reals(Sign, Items),
    /// An exact energy >= 0, or > 0 when it is a cost.
    Energy { cost: bool },
    /// One of a fixed set of strings.
    Choice(&'static [&'static str]),
    /// The edge list: pairs of 1-based agents.
    Edges,
    /// A byte size such as `"4GiB"` or a whole number of bytes, at least
    /// `min`.
    Bytes { min: u64 },
    /// A file path (a string that is not empty), relative to the scenario's
    /// directory.
    Path,
    /// The private types of the player of section `player`: an array of
    /// tables (`[[attacker.types]]`), each with a `name`, a `prior` and any
    /// of the section's energy keys (docs/MODEL.md, "Incomplete
    /// information").
    Types { player: &'static str },
    /// The name of one of the section's types: a string of letters,
    /// digits, `_` and `-`.
    TypeName,
}

/// The value a key takes when it is not given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum DefaultValue {
    None,
    Count(usize),
    Whole(u64),
    Real(f64),
    Choice(&'static str),
    Bytes(u64),
    /// The value of another key (given or defaulted), such as the game's
    /// horizon for a player's own.
    SameAs(&'static str),
}

impl DefaultValue {
    /// The default as it would be written in a scenario file.
    fn text(self) -> Option<String> {
        match self {
            DefaultValue::None => None,
            DefaultValue::Count(c) => Some(c.to_string()),
            DefaultValue::Whole(w) => Some(w.to_string()),
            DefaultValue::Real(r) => Some(r.to_string()),
            DefaultValue::Choice(c) => Some(format!("\"{c}\"")),
            DefaultValue::Bytes(b) => Some(format!("\"{}\"", format_byte_size(b))),
            DefaultValue::SameAs(key) => Some(format!("`{key}`")),
        }
    }
}

/// One key of a section.
#[derive(Debug)]
pub(crate) struct KeySpec {
    pub name: &'static str,
    pub need: Need,
    /// What the key is, for "missing key" messages and the key list.
    pub what: &'static str,
    pub kind: Kind,
    pub default: DefaultValue,
}

/// One section of a scenario file.
#[derive(Debug)]
pub(crate) struct Section {
    pub name: &'static str,
    pub what: &'static str,
    pub keys: &'static [KeySpec],
    /// A section whose keys are all optional may be left out.
    pub optional: bool,
}

impl Section {
    pub fn key(&self, name: &str) -> Option<&'static KeySpec> {
        self.keys.iter().find(|k| k.name == name)
    }
}

const fn key(name: &'static str, need: Need, what: &'static str, kind: Kind) -> KeySpec {
    KeySpec { name, need, what, kind, default: DefaultValue::None }
}

const fn optional(name: &'static str, what: &'static str, kind: Kind, default: DefaultValue) -> KeySpec {
    KeySpec { name, need: Need::Optional, what, kind, default }
}

/// The names of a list of choices, for [`Kind::Choice`].
pub(crate) const fn names<T: Copy, const N: usize>(options: &[(&'static str, T); N]) -> [&'static str; N] {
    let mut out = [""; N];
    let mut i = 0;
    while i < N {
        out[i] = options[i].0;
        i += 1;
    }
    out
}

/// Graph families accepted by `graph.kind`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Family {
    Path,
    Cycle,
    Complete,
    Star,
    MaxConnectivity,
    Grid,
    ErdosRenyi,
    Geometric,
}

pub(crate) const FAMILIES: [(&str, Family); 8] = [
    ("path", Family::Path),
    ("cycle", Family::Cycle),
    ("complete", Family::Complete),
    ("star", Family::Star),
    ("max_connectivity", Family::MaxConnectivity),
    ("grid", Family::Grid),
    ("erdos_renyi", Family::ErdosRenyi),
    ("geometric", Family::Geometric),
];

pub(crate) const FAMILY_NAMES: [&str; 8] = names(&FAMILIES);

pub(crate) const Z_LAPLACIANS: [(&str, ZLaplacian); 2] =
    [("complete", ZLaplacian::Complete), ("graph", ZLaplacian::Graph)];
const Z_LAPLACIAN_NAMES: [&str; 2] = names(&Z_LAPLACIANS);
pub(crate) const SOLVERS: [(&str, SolverKind); SolverKind::ALL.len()] = crate::solver::choices();
const SOLVER_NAMES: [&str; SolverKind::ALL.len()] = names(&SOLVERS);

pub(crate) const SUPPLIES: [(&str, Supply); 2] = choices(Supply::OPTIONS);
pub(crate) const TIES: [(&str, Ties); 4] = choices(Ties::OPTIONS);
pub(crate) const Z_STATES: [(&str, ZState); 2] = choices(ZState::OPTIONS);
pub(crate) const INDICES: [(&str, GroupIndex); 3] = choices(GroupIndex::OPTIONS);
pub(crate) const LAST_GAMES: [(&str, LastGame); 2] = choices(LastGame::OPTIONS);
pub(crate) const WEIGHTS_SCHEMES: [(&str, WeightsScheme); 3] = choices(WeightsScheme::OPTIONS);
const SUPPLY_NAMES: [&str; 2] = names(&SUPPLIES);
const TIE_NAMES: [&str; 4] = names(&TIES);
const Z_STATE_NAMES: [&str; 2] = names(&Z_STATES);
const INDEX_NAMES: [&str; 3] = names(&INDICES);
const LAST_GAME_NAMES: [&str; 2] = names(&LAST_GAMES);
const WEIGHTS_SCHEME_NAMES: [&str; 3] = names(&WEIGHTS_SCHEMES);

/// A reading's options as a fixed-size list (the option lists of
/// [`crate::game::reading`] are slices).
const fn choices<T: Copy, const N: usize>(options: &'static [(&'static str, T)]) -> [(&'static str, T); N] {
    assert!(options.len() == N);
    let mut out = [options[0]; N];
    let mut i = 0;
    while i < N {
        out[i] = options[i];
        i += 1;
    }
    out
}

/// The largest `model.tie_tolerance` accepted.
pub(crate) const MAX_TIE_TOLERANCE: f64 = 1e-3;

/// Where the edges come from: exactly one of these keys.
const EDGE_SOURCES: &[&str] = &["edges", "kind", "file"];
/// The weights: at most one of these keys, and one unless a graph file
/// or a weights scheme gives weights.
const WEIGHTS: Need = Need::OneOfUnless { group: &["weight", "weights"], unless: &["file", "weights_scheme"] };
const ENERGY: Kind = Kind::Energy { cost: false };
const COST: Kind = Kind::Energy { cost: true };
const POSITIVE_COUNT: Kind = Kind::Count { min: 1 };

/// Every section and key of a scenario file, in the order of messages.
pub(crate) const SECTIONS: &[Section] = &[
    Section {
        name: "graph",
        what: "the network",
        optional: false,
        keys: &[
            key(
                "n",
                Need::RequiredUnless { kind: "grid", unless: "file" },
                "the number of agents, an integer >= 2",
                Kind::Agents,
            ),
            key(
                "edges",
                Need::OneOf(EDGE_SOURCES),
                "the edge list, pairs of 1-based agents such as [[1, 2], [2, 3]]",
                Kind::Edges,
            ),
            key(
                "kind",
                Need::OneOf(EDGE_SOURCES),
                "a graph family: \"path\", \"cycle\", \"complete\", \"star\", \"max_connectivity\", \"grid\", \
                 \"erdos_renyi\" or \"geometric\"",
                Kind::Choice(&FAMILY_NAMES),
            ),
            key(
                "file",
                Need::OneOf(EDGE_SOURCES),
                "a graph file, a .csv edge list or a .graphml file, relative to the scenario file's directory",
                Kind::Path,
            ),
            optional(
                "first_id",
                "the number of the first agent in a .csv `graph.file`: 1 (agents 1..n) or 0 (agents 0..n-1, as \
                 NetworkX and pandas write them; read as agents 1..n)",
                Kind::Whole { min: 0 },
                DefaultValue::Whole(1),
            ),
            key("weight", WEIGHTS, "the uniform edge weight a_ij, a number > 0", Kind::Real(Sign::Positive)),
            key(
                "weights",
                WEIGHTS,
                "one weight a_ij > 0 per edge, in edge order",
                Kind::Reals(Sign::Positive, Items::Edges),
            ),
            optional(
                "weights_scheme",
                "how the weights are derived: \"uniform\" (from `graph.weight`, `graph.weights` or the graph \
                 file), \"metropolis\" (a_ij = 1/(1 + max(d_i, d_j))) or \"out_degree\" (a_ij = 1/(1 + d_i) in the \
                 update of agent i, not symmetric)",
                Kind::Choice(&WEIGHTS_SCHEME_NAMES),
                DefaultValue::Choice("uniform"),
            ),
            optional(
                "weight_scale",
                "a factor > 0 that multiplies every weight of the scheme",
                Kind::Real(Sign::Positive),
                DefaultValue::Real(1.0),
            ),
            key(
                "m",
                Need::WithKinds(&["max_connectivity", "geometric"]),
                "the number of edges of kind = \"max_connectivity\" or \"geometric\", an integer >= 1",
                POSITIVE_COUNT,
            ),
            key(
                "rows",
                Need::WithKinds(&["grid"]),
                "the number of rows of kind = \"grid\", an integer >= 1",
                POSITIVE_COUNT,
            ),
            key(
                "cols",
                Need::WithKinds(&["grid"]),
                "the number of columns of kind = \"grid\", an integer >= 1",
                POSITIVE_COUNT,
            ),
            key(
                "p",
                Need::WithKinds(&["erdos_renyi"]),
                "the edge probability of kind = \"erdos_renyi\", a number with 0 < p <= 1",
                Kind::Probability,
            ),
            key(
                "seed",
                Need::WithKinds(&["erdos_renyi", "geometric"]),
                "the random seed of kind = \"erdos_renyi\" or \"geometric\", an integer >= 0",
                Kind::Whole { min: 0 },
            ),
        ],
    },
    Section {
        name: "initial",
        what: "the initial states",
        optional: false,
        keys: &[key(
            "x",
            Need::Required,
            "the initial states x[0], one number per agent",
            Kind::Reals(Sign::Any, Items::Agents),
        )],
    },
    Section {
        name: "attacker",
        what: "the attacker's energy parameters",
        optional: false,
        keys: &[
            key("kappa", Need::Required, "the attacker's initial energy kappa_A, a number >= 0", ENERGY),
            key("rho", Need::Required, "the attacker's recharge per step rho_A, a number >= 0", ENERGY),
            key("beta", Need::Required, "the cost of a normal attack on one edge for one step, a number > 0", COST),
            key(
                "beta_strong",
                Need::Required,
                "the cost of a strong attack on one edge for one step, a number > 0",
                COST,
            ),
            optional(
                "horizon",
                "the attacker's own horizon h_A (non-uniform game form), an integer >= 1",
                POSITIVE_COUNT,
                DefaultValue::SameAs("game.horizon"),
            ),
            optional(
                "period",
                "the attacker's own period T_A, an integer with 1 <= T_A <= h_A",
                POSITIVE_COUNT,
                DefaultValue::SameAs("game.period"),
            ),
            optional(
                "a",
                "the weight a_A of z in the attacker's utility, a number >= 0",
                Kind::Real(Sign::NonNegative),
                DefaultValue::SameAs("game.a"),
            ),
            optional(
                "b",
                "the weight b_A of c in the attacker's utility, a number >= 0",
                Kind::Real(Sign::NonNegative),
                DefaultValue::SameAs("game.b"),
            ),
            optional(
                "cost_weight",
                "the weight w_A of the attacker's energy cost in its utility (general-sum), a number >= 0",
                Kind::Real(Sign::NonNegative),
                DefaultValue::Real(0.0),
            ),
            key(
                "types",
                Need::Optional,
                "the attacker's private types, an array of tables [[attacker.types]], each with a `name` (letters, \
                 digits, `_`, `-`; unique), a `prior` > 0 (the priors sum to 1) and any of kappa, rho, beta, \
                 beta_strong, which replace the attacker's own for that type",
                Kind::Types { player: "attacker" },
            ),
            key(
                "type",
                Need::Optional,
                "the attacker's true type, the name of one of `attacker.types` (default: the first listed)",
                Kind::TypeName,
            ),
        ],
    },
    Section {
        name: "defender",
        what: "the defender's energy parameters",
        optional: false,
        keys: &[
            key("kappa", Need::Required, "the defender's initial energy kappa_D, a number >= 0", ENERGY),
            key("rho", Need::Required, "the defender's recharge per step rho_D, a number >= 0", ENERGY),
            key("beta", Need::Required, "the cost of recovering one edge for one step, a number > 0", COST),
            optional(
                "horizon",
                "the defender's own horizon h_D (non-uniform game form), an integer >= 1",
                POSITIVE_COUNT,
                DefaultValue::SameAs("game.horizon"),
            ),
            optional(
                "period",
                "the defender's own period T_D, an integer with 1 <= T_D <= h_D",
                POSITIVE_COUNT,
                DefaultValue::SameAs("game.period"),
            ),
            optional(
                "a",
                "the weight a_D of z in the defender's utility (general-sum), a number >= 0",
                Kind::Real(Sign::NonNegative),
                DefaultValue::SameAs("attacker.a"),
            ),
            optional(
                "b",
                "the weight b_D of c in the defender's utility (general-sum), a number >= 0",
                Kind::Real(Sign::NonNegative),
                DefaultValue::SameAs("attacker.b"),
            ),
            optional(
                "cost_weight",
                "the weight w_D of the defender's energy cost in its utility (general-sum), a number >= 0",
                Kind::Real(Sign::NonNegative),
                DefaultValue::Real(0.0),
            ),
            key(
                "types",
                Need::Optional,
                "the defender's private types, an array of tables [[defender.types]], each with a `name` (letters, \
                 digits, `_`, `-`; unique), a `prior` > 0 (the priors sum to 1) and any of kappa, rho, beta, which \
                 replace the defender's own for that type",
                Kind::Types { player: "defender" },
            ),
            key(
                "type",
                Need::Optional,
                "the defender's true type, the name of one of `defender.types` (default: the first listed)",
                Kind::TypeName,
            ),
        ],
    },
    Section {
        name: "game",
        what: "the game's settings",
        optional: false,
        keys: &[
            key(
                "a",
                Need::Required,
                "the weight of the state difference z in the utility, a number >= 0",
                Kind::Real(Sign::NonNegative),
            ),
            key(
                "b",
                Need::Required,
                "the weight of the agent-group index c in the utility, a number >= 0",
                Kind::Real(Sign::NonNegative),
            ),
            key("horizon", Need::Required, "the horizon h, an integer >= 1", POSITIVE_COUNT),
            optional(
                "period",
                "the game period T, an integer with 1 <= T <= h",
                POSITIVE_COUNT,
                DefaultValue::Count(1),
            ),
            key("steps", Need::Required, "the number of simulated steps K, an integer >= 1", POSITIVE_COUNT),
            optional(
                "z_laplacian",
                "the Laplacian of z: \"complete\" (the complete graph) or \"graph\" (G itself)",
                Kind::Choice(&Z_LAPLACIAN_NAMES),
                DefaultValue::Choice("complete"),
            ),
            optional(
                "solver",
                crate::solver::KEY_TEXT,
                Kind::Choice(&SOLVER_NAMES),
                DefaultValue::Choice(SolverKind::DEFAULT.as_str()),
            ),
            optional(
                "candidates",
                "the number of edges the bounded solver lets the attacker jam in each game, an integer >= 1",
                POSITIVE_COUNT,
                DefaultValue::Count(crate::solver::bounded::DEFAULT_CANDIDATES),
            ),
            key(
                "gap",
                Need::Optional,
                "the bounded solver's anytime search stops a game once its relative gap is at most this, a number \
                 with 0 <= gap < 1",
                Kind::Real(Sign::Fraction),
            ),
            key(
                "time_limit",
                Need::Optional,
                "the bounded solver's anytime search: seconds per game, a number > 0",
                Kind::Real(Sign::Positive),
            ),
            key(
                "node_limit",
                Need::Optional,
                "the bounded solver's anytime search: nodes per game, a whole number >= 1",
                Kind::Whole { min: 1 },
            ),
            optional(
                "cluster_window",
                "the link clusters are the components of the union of G^D_k over the last W steps; W, an integer >= 1",
                POSITIVE_COUNT,
                DefaultValue::Count(10),
            ),
            optional(
                "cluster_tol",
                "the state clusters join agents whose final states differ by at most this times the initial spread, \
                 a number > 0",
                Kind::Real(Sign::Positive),
                DefaultValue::Real(1e-3),
            ),
            optional(
                "max_nodes",
                "the search budget per game in nodes, a whole number >= 1",
                Kind::Whole { min: 1 },
                DefaultValue::Whole(DEFAULT_MAX_NODES),
            ),
            optional(
                "max_memory",
                "the memory budget of the solvers per run, a size such as \"4GiB\" or \"512MiB\" (at least 1MiB)",
                Kind::Bytes { min: MIN_MAX_MEMORY },
                DefaultValue::Bytes(DEFAULT_MAX_MEMORY),
            ),
            optional(
                "seed",
                "the seed of the random stream the true types draw their moves from (private types), a whole number \
                 >= 0",
                Kind::Whole { min: 0 },
                DefaultValue::Whole(0),
            ),
        ],
    },
    Section {
        name: "model",
        what: "the reading of the model's open choices (every key optional)",
        optional: true,
        keys: &[
            optional(
                "supply",
                "when a step's energy supply arrives: \"after_step\" (e[k] = kappa + rho k - spent) or \
                 \"before_step\" (e[k] = kappa + rho (k + 1) - spent)",
                Kind::Choice(&SUPPLY_NAMES),
                DefaultValue::Choice("after_step"),
            ),
            optional(
                "attacker_ties",
                "the attacker's tie-break: \"paper\", \"save\" (never rich), \"spend\" (always rich) or \
                 \"spend_at_end\" (paper, and rich at a game's last step)",
                Kind::Choice(&TIE_NAMES),
                DefaultValue::Choice("paper"),
            ),
            optional(
                "defender_ties",
                "the defender's tie-break: \"paper\", \"save\", \"spend\" or \"spend_at_end\"",
                Kind::Choice(&TIE_NAMES),
                DefaultValue::Choice("paper"),
            ),
            optional(
                "z_state",
                "the state z_k measures: \"next\" (x[k+1]) or \"current\" (x[k])",
                Kind::Choice(&Z_STATE_NAMES),
                DefaultValue::Choice("next"),
            ),
            optional(
                "index",
                "the agent-group index c: \"groups_squared\" (sum |V_p|^2 - n^2), \"components\" \
                 (-(components - 1)) or \"connectivity\" (edge connectivity when connected, else -(components - 1))",
                Kind::Choice(&INDEX_NAMES),
                DefaultValue::Choice("groups_squared"),
            ),
            optional(
                "last_game",
                "a game that would run past the last step: solved over its \"full\" horizon or \"cut\" at the end",
                Kind::Choice(&LAST_GAME_NAMES),
                DefaultValue::Choice("full"),
            ),
            optional(
                "tie_tolerance",
                "utilities within this relative tolerance are equal, a number with 0 <= tol <= 0.001 (0: exact \
                 equality)",
                Kind::Real(Sign::NonNegative),
                DefaultValue::Real(crate::game::reading::DEFAULT_TIE_TOLERANCE),
            ),
        ],
    },
];

/// What a section needs, for the message of a missing section: "kappa,
/// rho, beta", "n (unless kind = "grid"), one of edges or kind, ...".
pub(crate) fn needs(section: &Section) -> String {
    let mut parts = Vec::new();
    for spec in section.keys {
        match spec.need {
            Need::Required => parts.push(spec.name.to_string()),
            Need::RequiredUnless { kind, unless } => {
                parts.push(format!("{} (unless kind = \"{kind}\" or a {unless} is given)", spec.name));
            }
            Need::OneOf(group) if group.first() == Some(&spec.name) => parts.push(one_of(group)),
            Need::OneOfUnless { group, unless } if group.first() == Some(&spec.name) => {
                parts.push(format!("{} (unless {} gives them)", one_of(group), unless.join(" or ")));
            }
            Need::OneOf(_) | Need::OneOfUnless { .. } | Need::Optional | Need::WithKinds(_) => {}
        }
    }
    parts.join(", ")
}

/// The families of a [`Need::WithKinds`] key as a message gives them:
/// "\"grid\"", "\"max_connectivity\" or \"geometric\"".
pub(crate) fn kind_list(kinds: &[&str]) -> String {
    let quoted: Vec<String> = kinds.iter().map(|k| format!("\"{k}\"")).collect();
    match quoted.split_last() {
        Some((last, init)) if !init.is_empty() => format!("{} or {last}", init.join(", ")),
        _ => quoted.join(""),
    }
}

/// "one of edges, kind or file".
fn one_of(group: &[&str]) -> String {
    let (last, init) = group.split_last().unwrap_or((&"", &[]));
    format!("one of {} or {last}", init.join(", "))
}

/// The section a misplaced key most likely belongs to: [game], which holds
/// the settings both players share, before the sections that override them.
fn home_of(name: &str) -> Option<&'static Section> {
    let game = SECTIONS.iter().find(|s| s.name == "game").filter(|s| s.key(name).is_some());
    game.or_else(|| SECTIONS.iter().find(|s| s.key(name).is_some()))
}

/// The message for an unknown top-level key or section.
pub(crate) fn unknown_top_level(name: &str, value: &DeValue<'_>) -> String {
    let is_table = matches!(value, DeValue::Table(_));
    if let Some(s) = nearest(name, SECTIONS.iter().map(|s| s.name)) {
        return if is_table {
            format!("unknown section [{name}]; did you mean [{s}]?")
        } else {
            format!("unknown key `{name}`; did you mean the section [{s}]?")
        };
    }
    let home = home_of(name);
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
pub(crate) fn unknown_key(section: &Section, name: &str) -> String {
    let s = section.name;
    if let Some(k) = nearest(name, section.keys.iter().map(|k| k.name)) {
        return format!("unknown key `{s}.{name}`; did you mean `{s}.{k}`?");
    }
    if let Some(home) = home_of(name) {
        return format!(
            "unknown key `{s}.{name}`; did you mean `{}.{name}`? (it belongs in the [{}] section)",
            home.name, home.name
        );
    }
    let keys: Vec<&str> = section.keys.iter().map(|k| k.name).collect();
    format!("unknown key `{s}.{name}`; the keys of [{s}] are {}", keys.join(", "))
}

/// Checks that `dotted` names a key; the message a file with it would get.
/// A key of one type, `attacker.types.NAME.KEY`, is a key too (its type is
/// looked up when the key is set).
pub(crate) fn check_key(dotted: &str) -> Result<(), String> {
    let Some((section_name, name)) = dotted.split_once('.') else {
        return Err(unknown_top_level(dotted, &DeValue::Boolean(false)));
    };
    let Some(section) = SECTIONS.iter().find(|s| s.name == section_name) else {
        return Err(unknown_top_level(section_name, &DeValue::Table(DeTable::new())));
    };
    if section.key(name).is_some() {
        return Ok(());
    }
    match name.strip_prefix("types.") {
        Some(rest) if has_types(section) => check_type_key(section, rest),
        _ => Err(unknown_key(section, name)),
    }
}

/// True when the players of `section` may have types (`[[attacker.types]]`).
fn has_types(section: &Section) -> bool {
    section.key("types").is_some_and(|k| matches!(k.kind, Kind::Types { .. }))
}

/// What one key of a type is.
#[derive(Clone, Copy, Debug)]
pub(crate) enum TypeField {
    Name,
    Prior,
    /// One of the player's energy keys, which the type overrides.
    Energy(&'static KeySpec),
}

/// What a message says a type's `prior` is.
const PRIOR_WHAT: &str = "a type's prior probability, a number > 0 (the player's priors sum to 1)";

/// The key `name` of a type of the player of `section`, if it is one.
pub(crate) fn type_field(section: &'static Section, name: &str) -> Option<TypeField> {
    match name {
        "name" => Some(TypeField::Name),
        "prior" => Some(TypeField::Prior),
        _ => energy_keys(section).find(|k| k.name == name).map(TypeField::Energy),
    }
}

/// The energy keys of `section`, which a type may override.
pub(crate) fn energy_keys(section: &'static Section) -> impl Iterator<Item = &'static KeySpec> {
    section.keys.iter().filter(|k| matches!(k.kind, Kind::Energy { .. }))
}

/// "kappa, rho, beta, beta_strong".
pub(crate) fn energy_list(section: &'static Section) -> String {
    energy_keys(section).map(|k| k.name).collect::<Vec<_>>().join(", ")
}

/// What is wrong with `name` as the name of a type, if anything.
pub(crate) fn type_name_problem(name: &str) -> Option<&'static str> {
    if name.is_empty() {
        Some("is empty; a type's name is a string of letters, digits, `_` and `-`")
    } else if !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-') {
        Some("may contain only letters (a-z, A-Z), digits, `_` and `-`")
    } else {
        None
    }
}

/// The message for a key `name` that a type of `section` does not have:
/// `place` says where it was written ("`attacker.types` item 2"), and
/// `prefix` is what the keys of the type are written after ("" in a file,
/// "attacker.types.weak." for a dotted key).
pub(crate) fn unknown_type_key(section: &'static Section, name: &str, place: &str, prefix: &str) -> String {
    let energies = energy_list(section);
    let home = if section.key(name).is_some() { Some(section) } else { home_of(name) };
    if let Some(home) = home {
        let why = if home.name == section.name {
            format!("`{}.{name}` is the same for every type", home.name)
        } else {
            format!("`{name}` belongs in the [{}] section", home.name)
        };
        return format!(
            "{place} sets `{name}`, but a type may override only the energy keys {energies} (besides its name and \
             prior); {why}"
        );
    }
    let fields = ["name", "prior"].into_iter().chain(energy_keys(section).map(|k| k.name));
    if let Some(near) = nearest(name, fields) {
        return format!("unknown key `{prefix}{name}` in {place}; did you mean `{prefix}{near}`?");
    }
    format!("unknown key `{prefix}{name}` in {place}; the keys of a type are name, prior and {energies}")
}

/// Checks `rest` of a dotted key `section.types.rest`: `NAME.KEY`, the key
/// `KEY` (the prior or an energy) of the type named `NAME`.
fn check_type_key(section: &'static Section, rest: &str) -> Result<(), String> {
    let s = section.name;
    let settable = format!("prior, {}", energy_list(section));
    let Some((type_name, name)) = rest.split_once('.') else {
        return Err(format!(
            "`{s}.types.{rest}` is not a key; a key of one type is `{s}.types.NAME.KEY`, with NAME the type's name \
             and KEY one of {settable}"
        ));
    };
    if let Some(problem) = type_name_problem(type_name) {
        return Err(format!("`{s}.types.{rest}` names the type \"{type_name}\", which {problem}"));
    }
    match type_field(section, name) {
        Some(TypeField::Prior | TypeField::Energy(_)) => Ok(()),
        Some(TypeField::Name) => Err(format!(
            "`{s}.types.{rest}` cannot be set: the key finds its type by its name; set `{s}.types` to rename types"
        )),
        None => Err(unknown_type_key(
            section,
            name,
            &format!("the type \"{type_name}\" of `{s}.types`"),
            &format!("{s}.types.{type_name}."),
        )),
    }
}

/// A dotted key of one type, `attacker.types.NAME.KEY`, as its section's
/// name, the type's name and the key; `None` for any other key.
pub(crate) fn split_type_key(dotted: &str) -> Option<(&str, &str, &str)> {
    let (section_name, rest) = dotted.split_once('.')?;
    let section = SECTIONS.iter().find(|s| s.name == section_name).filter(|s| has_types(s))?;
    let (type_name, name) = rest.strip_prefix("types.")?.split_once('.')?;
    Some((section.name, type_name, name))
}

/// The type of the values of the key `dotted` in the columns of a sweep's
/// result files ([`crate::format::sweep::point_column`]), and what the key
/// is; `None` when it is not a key.
pub(crate) fn column_type(dotted: &str) -> Option<(ColumnType, &'static str)> {
    let (section_name, name) = dotted.split_once('.')?;
    let section = SECTIONS.iter().find(|s| s.name == section_name)?;
    let Some(spec) = section.key(name) else {
        let (_, _, field) = split_type_key(dotted)?;
        return match type_field(section, field)? {
            TypeField::Prior => Some((ColumnType::Float, PRIOR_WHAT)),
            TypeField::Energy(spec) => Some((ColumnType::Float, spec.what)),
            TypeField::Name => None,
        };
    };
    let ty = match spec.kind {
        Kind::Agents | Kind::Count { .. } | Kind::Whole { .. } => ColumnType::Integer,
        Kind::Real(_) | Kind::Probability | Kind::Energy { .. } => ColumnType::Float,
        Kind::Reals(..)
        | Kind::Choice(_)
        | Kind::Edges
        | Kind::Bytes { .. }
        | Kind::Path
        | Kind::Types { .. }
        | Kind::TypeName => ColumnType::Text,
    };
    Some((ty, spec.what))
}

/// One key of scenario files, for documentation.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct KeyDoc {
    /// The dotted key, `section.key`.
    pub key: String,
    /// Whether it must be given: "required", "optional", "one of ...", ...
    pub need: String,
    /// What it is, as in the messages.
    pub description: &'static str,
    /// Its default as written in a file, for an optional key that has one.
    pub default: Option<String>,
}

/// Every key of scenario files, section by section, with what it needs,
/// what it is and its default.
#[must_use]
pub fn keys() -> Vec<KeyDoc> {
    let mut out = Vec::new();
    for section in SECTIONS {
        let dotted = |k: &str| format!("`{}.{k}`", section.name);
        for spec in section.keys {
            let need = match spec.need {
                Need::Required => "required".to_string(),
                Need::Optional => "optional".to_string(),
                Need::OneOf(group) => {
                    let names: Vec<String> = group.iter().map(|k| dotted(k)).collect();
                    format!("exactly one of {}", names.join(", "))
                }
                Need::OneOfUnless { group, unless } => {
                    let names: Vec<String> = group.iter().map(|k| dotted(k)).collect();
                    let excuses: Vec<String> = unless.iter().map(|k| dotted(k)).collect();
                    format!("exactly one of {}, unless {} gives them", names.join(", "), excuses.join(" or "))
                }
                Need::RequiredUnless { kind, unless } => {
                    format!("required unless {} = \"{kind}\" or {} is given", dotted("kind"), dotted(unless))
                }
                Need::WithKinds(kinds) => {
                    format!("required with {} = {}, and only then", dotted("kind"), kind_list(kinds))
                }
            };
            out.push(KeyDoc {
                key: format!("{}.{}", section.name, spec.name),
                need,
                description: spec.what,
                default: spec.default.text(),
            });
        }
    }
    out
}
