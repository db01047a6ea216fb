//! The files rhgame writes, each described once (docs/MODEL.md, "What a run
//! reports"; README, "Running a scenario" and "Sweeps"): for every CSV file
//! its columns in order, each with its name, the [`ColumnType`] of its
//! values and what it means, the columns that depend on the scenario or
//! the sweep included (such as the beliefs of a scenario with private
//! types, [`run::belief_columns`]).
//!
//! | file | written by | columns |
//! |---|---|---|
//! | `steps.csv` | [`crate::report::write_steps_csv`] | [`run::steps_columns`] |
//! | `trajectory.csv` | [`crate::report::write_trajectory_csv`] | [`run::trajectory_columns`] |
//! | `summary.json` | [`crate::report::Summary::to_json`] | the fields of [`crate::report::Summary`] |
//! | `cases.csv` | [`crate::sweep::results::write_cases_csv`] | [`sweep::cases_columns`] |
//! | `aggregate.csv` | [`crate::sweep::results::write_aggregate_csv`] | [`sweep::aggregate_columns`] |
//! | `timings.csv` | [`crate::sweep::results::write_timings_csv`] | [`sweep::TIMINGS`] |
//!
//! The writers take their headers from here, the readers
//! ([`crate::sweep::results::ResultTable`]) their column types, and the
//! Python package the columns and types of its tables. `summary.json` is
//! the JSON of [`crate::report::Summary`]: its keys are the fields of that
//! struct and of the structs it holds, each described by its doc comment.
//!
//! A CSV cell holds its value as text ([`Value::text`]): integers in
//! decimal, floats in their shortest round-trip form without exponent or
//! negative zero, energies as exact decimals, booleans as `1` or `0`, edge
//! sets as space-separated 1-based `i-j` pairs.

use std::borrow::Cow;
use std::fmt;

use crate::energy::Energy;

pub mod run;
pub mod sweep;

/// The file names.
pub mod files {
    /// The per-step table of a run ([`super::run::steps_columns`]).
    pub const STEPS: &str = "steps.csv";
    /// The states of a run ([`super::run::trajectory_columns`]).
    pub const TRAJECTORY: &str = "trajectory.csv";
    /// The summary of a run ([`crate::report::Summary`]).
    pub const SUMMARY: &str = "summary.json";
    /// One row per case of a sweep ([`super::sweep::cases_columns`]).
    pub const CASES: &str = "cases.csv";
    /// One row per grid point of a sweep ([`super::sweep::aggregate_columns`]).
    pub const AGGREGATE: &str = "aggregate.csv";
    /// The wall-clock time of every case of a sweep ([`super::sweep::TIMINGS`]).
    pub const TIMINGS: &str = "timings.csv";
}

/// The type of the values of a column.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ColumnType {
    /// A whole number, in decimal.
    Integer,
    /// A real number, in its shortest round-trip decimal form.
    Float,
    /// An exact decimal (an energy: `2.6`, never `2.5999999`).
    Decimal,
    /// True or false, written `1` or `0`.
    Bool,
    /// Text, such as a named option (`spend_at_end`).
    Text,
    /// A set of edges: space-separated 1-based `i-j` pairs (i < j, in edge
    /// order), empty for none.
    EdgeSet,
}

impl ColumnType {
    /// Every type, in the order of the enum.
    pub const ALL: [ColumnType; 6] = [
        ColumnType::Integer,
        ColumnType::Float,
        ColumnType::Decimal,
        ColumnType::Bool,
        ColumnType::Text,
        ColumnType::EdgeSet,
    ];

    /// Its name, in one word: `integer`, `float`, `decimal`, `bool`, `text`,
    /// `edge_set`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            ColumnType::Integer => "integer",
            ColumnType::Float => "float",
            ColumnType::Decimal => "decimal",
            ColumnType::Bool => "bool",
            ColumnType::Text => "text",
            ColumnType::EdgeSet => "edge_set",
        }
    }

    /// The value a cell's text stands for; `None` when the text is not a
    /// value of this type.
    #[must_use]
    pub fn parse(self, text: &str) -> Option<Value> {
        match self {
            ColumnType::Integer => text.parse().ok().map(Value::Integer),
            ColumnType::Float => text.parse().ok().map(Value::Float),
            ColumnType::Decimal => Energy::parse_decimal(text).ok().map(Value::Decimal),
            ColumnType::Bool => match text {
                "1" => Some(Value::Bool(true)),
                "0" => Some(Value::Bool(false)),
                _ => None,
            },
            ColumnType::Text => Some(Value::Text(text.to_string())),
            ColumnType::EdgeSet => Some(Value::EdgeSet(text.to_string())),
        }
    }
}

impl fmt::Display for ColumnType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// One value of a cell, of the type of its column.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// Of a [`ColumnType::Integer`] column.
    Integer(i128),
    /// Of a [`ColumnType::Float`] column.
    Float(f64),
    /// Of a [`ColumnType::Decimal`] column.
    Decimal(Energy),
    /// Of a [`ColumnType::Bool`] column.
    Bool(bool),
    /// Of a [`ColumnType::Text`] column.
    Text(String),
    /// Of a [`ColumnType::EdgeSet`] column, as written.
    EdgeSet(String),
}

impl Value {
    /// The type of the value.
    #[must_use]
    pub fn column_type(&self) -> ColumnType {
        match self {
            Value::Integer(_) => ColumnType::Integer,
            Value::Float(_) => ColumnType::Float,
            Value::Decimal(_) => ColumnType::Decimal,
            Value::Bool(_) => ColumnType::Bool,
            Value::Text(_) => ColumnType::Text,
            Value::EdgeSet(_) => ColumnType::EdgeSet,
        }
    }

    /// The value as a CSV cell holds it.
    #[must_use]
    pub fn text(&self) -> String {
        match self {
            Value::Integer(i) => i.to_string(),
            Value::Float(v) => crate::text::float(*v),
            Value::Decimal(e) => e.to_string(),
            Value::Bool(b) => u8::from(*b).to_string(),
            Value::Text(s) | Value::EdgeSet(s) => s.clone(),
        }
    }

    /// The value as a number (a boolean is 1 or 0); `None` for text and
    /// edge sets.
    #[must_use]
    #[expect(clippy::cast_precision_loss, reason = "counts far below 2^53")]
    pub fn number(&self) -> Option<f64> {
        match self {
            Value::Integer(i) => Some(*i as f64),
            Value::Float(v) => Some(*v),
            Value::Decimal(e) => e.to_string().parse().ok(),
            Value::Bool(b) => Some(f64::from(u8::from(*b))),
            Value::Text(_) | Value::EdgeSet(_) => None,
        }
    }
}

/// One column of a CSV file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Column {
    /// Its name in the header.
    pub name: Cow<'static, str>,
    /// The type of its values.
    pub ty: ColumnType,
    /// What it holds, in one line.
    pub meaning: Cow<'static, str>,
}

impl Column {
    /// A column of a fixed name and meaning.
    #[must_use]
    pub const fn fixed(name: &'static str, ty: ColumnType, meaning: &'static str) -> Self {
        Column { name: Cow::Borrowed(name), ty, meaning: Cow::Borrowed(meaning) }
    }

    /// A column whose name or meaning depends on the scenario or the sweep.
    #[must_use]
    pub fn new(name: impl Into<Cow<'static, str>>, ty: ColumnType, meaning: impl Into<Cow<'static, str>>) -> Self {
        Column { name: name.into(), ty, meaning: meaning.into() }
    }
}

/// The names of `columns`, in order: a CSV header.
#[must_use]
pub fn names(columns: &[Column]) -> Vec<&str> {
    columns.iter().map(|c| c.name.as_ref()).collect()
}

#[cfg(test)]
mod tests;
