//! The types of a checked sweep ([`Sweep`], its axes, derived keys, initial
//! states and grid points), its shards and errors, and what a sweep says
//! about its cases without running them: their number, grid point, initial
//! state and scenario.

use std::fmt;
use std::str::FromStr;

use super::exact::Expr;
use super::rng;
use crate::scenario::Scenario;
use crate::text;

/// Why a sweep cannot be run, or its results cannot be used.
#[derive(Debug, thiserror::Error, Clone, PartialEq, Eq)]
pub enum SweepError {
    /// The sweep file, its base scenario or one of its grid points is
    /// invalid.
    #[error("{file}: {message}")]
    Definition {
        /// The sweep file as given.
        file: String,
        /// The dotted key at fault (`axes.game.a`, `game.period`), if any.
        key: Option<String>,
        /// What is wrong and how to fix it.
        message: String,
    },
    /// A shard specification that is not `I/N` with `0 <= I < N`.
    #[error("invalid --shard `{spec}`: {message}")]
    Shard {
        /// The specification as given.
        spec: String,
        /// What is wrong.
        message: String,
    },
    /// Results on disk that do not belong to this sweep, or are damaged,
    /// or do not add up (merging).
    #[error("{path}: {message}")]
    Results {
        /// The directory or file at fault.
        path: String,
        /// What is wrong and what to do.
        message: String,
    },
}

/// The values of one axis.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// The dotted scenario key it sets.
    pub key: String,
    /// Its values, in order.
    pub values: Vec<toml::Value>,
}

/// A key computed from others at every grid point.
#[derive(Clone, Debug, PartialEq)]
pub struct Derived {
    /// The dotted scenario key it sets.
    pub key: String,
    /// The expression as written.
    pub text: String,
    /// The parsed expression.
    pub expr: Expr,
}

/// Where the initial states of the cases come from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum InitialStates {
    /// One state per grid point: its scenario's `initial.x`.
    Base,
    /// `count` states per grid point, state j uniform in [low, high) per
    /// agent, drawn from `(seed, j)` ([`rng::initial_state`]).
    Random {
        /// States per grid point.
        count: u64,
        /// Lower bound of every agent's state.
        low: f64,
        /// Upper bound.
        high: f64,
        /// The seed.
        seed: u64,
    },
    /// `count` cases per grid point, all from its scenario's `initial.x`,
    /// case j played with `game.seed = j`: the distribution of the outcomes
    /// of a game with private types over the random draws of its moves.
    Seeds {
        /// Seeds per grid point: 0, 1, ..., count - 1.
        count: u64,
    },
}

impl InitialStates {
    /// States per grid point.
    #[must_use]
    pub fn count(&self) -> u64 {
        match self {
            InitialStates::Base => 1,
            InitialStates::Random { count, .. } | InitialStates::Seeds { count } => *count,
        }
    }
}

/// One grid point: its validated scenario and the values of its columns.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// The values of the axis columns then the derived columns, as written
    /// to the result files.
    pub columns: Vec<String>,
    /// The scenario (with the base's `initial.x`, or state 0).
    pub scenario: Scenario,
}

/// A checked sweep: every grid point is a valid scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    /// The sweep file as given.
    pub file: String,
    /// The base scenario file (resolved against the sweep file's directory).
    pub base: String,
    /// The axes, in file order.
    pub axes: Vec<Axis>,
    /// The derived keys, in file order.
    pub derived: Vec<Derived>,
    /// The initial states.
    pub states: InitialStates,
    /// The grid points, row-major in the order of the axes.
    pub points: Vec<Point>,
    /// The steps k (0-based) up to which each case also reports its totals,
    /// in file order (`report_steps`; empty: none).
    pub report_steps: Vec<usize>,
    /// True when a grid point's game is general-sum: every case then also
    /// reports the defender's utilities.
    pub general_sum: bool,
    /// The distinct warnings of the points' scenarios (about the base
    /// scenario, or the values the axes give it).
    pub warnings: Vec<String>,
    /// Warnings about the sweep file itself, such as an axis that repeats a
    /// value.
    pub file_warnings: Vec<String>,
    /// A hash of everything that determines the results (16 hex digits):
    /// the points' full scenarios, the initial states, the columns, the
    /// report steps and the rhgame version.
    pub fingerprint: String,
}

/// Cases `index mod count == index` of a sweep (`0/1` is the whole sweep).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// I, with 0 <= I < N.
    pub index: u64,
    /// N >= 1.
    pub count: u64,
}

impl Shard {
    /// The whole sweep, `0/1`.
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };

    /// True when `case` belongs to this shard.
    #[must_use]
    pub fn contains(self, case: u64) -> bool {
        case % self.count == self.index
    }

    /// The cases of this shard among `0..total`, ascending.
    pub fn cases(self, total: u64) -> impl Iterator<Item = u64> {
        (self.index..total).step_by(usize::try_from(self.count).unwrap_or(usize::MAX))
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl FromStr for Shard {
    type Err = SweepError;

    /// Parses `I/N`.
    fn from_str(spec: &str) -> Result<Self, SweepError> {
        let fail = |message: String| SweepError::Shard { spec: spec.to_string(), message };
        let Some((i, n)) = spec.split_once('/') else {
            return Err(fail("expected I/N, such as 0/4 (shard I of N, 0 <= I < N)".to_string()));
        };
        let parse = |s: &str, what: &str| {
            s.trim()
                .parse::<u64>()
                .map_err(|_| fail(format!("{what} `{s}` is not a whole number >= 0; expected I/N, such as 0/4")))
        };
        let (index, count) = (parse(i, "I")?, parse(n, "N")?);
        if count == 0 {
            return Err(fail("N must be at least 1".to_string()));
        }
        if index >= count {
            return Err(fail(format!(
                "I must satisfy 0 <= I < N; the shards of {count} are 0/{count} to {}/{count}",
                count - 1
            )));
        }
        Ok(Shard { index, count })
    }
}

impl Sweep {
    /// Total number of cases: grid points times states per point.
    #[must_use]
    pub fn cases(&self) -> u64 {
        self.points.len() as u64 * self.states.count()
    }

    /// The names of the point columns: the axis keys then the derived keys.
    #[must_use]
    pub fn columns(&self) -> Vec<String> {
        self.axes.iter().map(|a| a.key.clone()).chain(self.derived.iter().map(|d| d.key.clone())).collect()
    }

    /// The grid point and initial state of a case.
    #[must_use]
    pub fn locate(&self, case: u64) -> (usize, u64) {
        let count = self.states.count();
        (usize::try_from(case / count).unwrap_or(usize::MAX), case % count)
    }

    /// The scenario of a case: its point's, with its initial state.
    ///
    /// # Panics
    /// When `case >= self.cases()`.
    #[must_use]
    pub fn scenario(&self, case: u64) -> Scenario {
        let (point, state) = self.locate(case);
        let mut scenario = self.points[point].scenario.clone();
        if let InitialStates::Random { low, high, seed, .. } = self.states {
            scenario.x0 = rng::initial_state(seed, state, scenario.model.graph.n(), low, high);
            let x = scenario.x0.iter().map(|&x| toml::Value::Float(x)).collect();
            scenario.origin.set("initial.x", toml::Value::Array(x));
        }
        if let InitialStates::Seeds { .. } = self.states {
            scenario.seed = state;
            scenario.origin.set("game.seed", toml::Value::Integer(i64::try_from(state).unwrap_or(i64::MAX)));
        }
        scenario
    }

    /// "game.a = 0.35, game.horizon = 2": the columns of a point.
    #[must_use]
    pub fn describe_point(&self, point: usize) -> String {
        describe(&self.columns(), &self.points[point].columns)
    }
}

/// "game.a = 0.35, game.horizon = 2": point columns `names` with their `values`.
pub(super) fn describe(names: &[String], values: &[String]) -> String {
    names.iter().zip(values).map(|(k, v)| format!("{k} = {v}")).collect::<Vec<_>>().join(", ")
}

/// How a value is written in a result column: plain decimals for numbers,
/// strings as they are, anything else as TOML.
#[must_use]
pub fn column_value(v: &toml::Value) -> String {
    match v {
        toml::Value::Float(f) => text::float(*f),
        toml::Value::Integer(i) => i.to_string(),
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}
