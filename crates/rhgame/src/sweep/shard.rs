//! What every part of a sweep shares: the shards a sweep's cases are split
//! into for several machines ([`Shard`], `--shard I/N`), and why a sweep
//! cannot be run or its results cannot be used ([`SweepError`]).

use std::fmt;
use std::str::FromStr;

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
