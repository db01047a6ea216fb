//! Parameter sweeps: a base scenario, axes over any of its keys, derived
//! (tied) keys and a family of random initial states, expanded into
//! numbered cases that can run in any order, on any number of threads or
//! machines, and always give the same results.
//!
//! A sweep file (TOML) reads
//!
//! ```toml
//! base = "path4.toml"                 # relative to the sweep file's directory
//! [axes]                              # row-major: the first axis varies slowest
//! "game.a" = { from = 0.0, to = 1.0, step = 0.05 }
//! "game.horizon" = [1, 2, 3]
//! [initial_states]                    # optional: default, the base's initial.x
//! count = 1000
//! low = -1.0
//! high = 1.0
//! seed = 7
//! [derive]                            # optional tied keys, in order
//! "game.b" = "1 - game.a"
//! ```
//!
//! A top-level `report_steps = [9, 19]` (0-based steps, each below every
//! point's K) adds to each case the totals over the steps 0..=k of the
//! attacks, recoveries and utilities ([`results::step_columns`]). Any
//! scenario key is an axis, the readings of `[model]` and each player's
//! `[attacker]`/`[defender]` keys included (docs/MODEL.md, "Model
//! variants" and "Game forms"); string values name their option.
//!
//! Every grid point is the base scenario's TOML table with the axis keys
//! set, then the derived keys, validated as
//! [`Scenario::with_values`](crate::scenario::Scenario::with_values)
//! validates a scenario with changed keys, so that every check and message
//! of a scenario file applies (relative paths such as `graph.file` still
//! resolve against the base scenario's directory); all points are
//! validated before anything runs. Range values `from + i step` and derived
//! values are computed exactly ([`exact`]), so 0.05 steps give 0.35.
//!
//! Case `c = p * count + j` is initial state j (drawn by [`rng`] from
//! `(seed, j)` alone) at grid point p. [`results`] turns finished cases
//! into `cases.csv` and `aggregate.csv`, and holds the journal and
//! manifest formats that make a sweep resumable and shardable.
//!
//! `types.rs` holds the types of a checked sweep and its shards, `read.rs`
//! reads a sweep file into a [`Sweep`] ([`Sweep::load`],
//! [`Sweep::from_toml_str`]) and [`runs`] runs its cases.

pub mod exact;
mod read;
pub mod results;
pub mod rng;
pub mod runs;
mod types;

pub use read::{MAX_AXIS_VALUES, MAX_CASES, MAX_POINTS};
pub use runs::{CaseError, try_map_cases};
pub use types::{Axis, Derived, InitialStates, Point, Shard, Sweep, SweepError, column_value};

#[cfg(test)]
mod tests;
