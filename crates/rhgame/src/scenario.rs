//! Scenario files (TOML): raw parsing, then validation into a [`Scenario`]
//! the rest of the library trusts (paper Secs. 2-4 parameters; MODEL.md).
//!
//! STUB: being implemented. The public API below is fixed.

use std::path::Path;

use crate::game::Model;
use crate::solver::SolverKind;

/// Default `game.max_nodes`: search budget per game.
pub const DEFAULT_MAX_NODES: u64 = 1_000_000_000;

/// A checked scenario: every invariant of MODEL.md holds.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// The game's rules (graph, weights, horizon, budgets).
    pub model: Model,
    /// Initial states x[0], length n.
    pub x0: Vec<f64>,
    /// Game period T (1 <= T <= h).
    pub period: usize,
    /// Number of simulated steps K (>= 1).
    pub steps: usize,
    /// Which solver to use.
    pub solver: SolverKind,
    /// W: the link clusters are the components of the union of G^D_k over
    /// the last W steps (>= 1, default 10).
    pub cluster_window: usize,
    /// State clusters: agents whose final states differ by at most this
    /// times the initial spread (single linkage; default 1e-3).
    pub cluster_tol: f64,
    /// Search budget per game, in nodes.
    pub max_nodes: u64,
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
        let _ = path;
        unimplemented!()
    }

    /// Validates scenario text; `file` names it in messages.
    ///
    /// # Errors
    /// [`ScenarioError`] naming the file, the key and the problem.
    pub fn from_toml_str(text: &str, file: &str) -> Result<Self, ScenarioError> {
        let _ = (text, file);
        unimplemented!()
    }
}
