//! Equilibrium solvers for one game (paper Sec. 4): the subgame-perfect
//! equilibrium by backward induction, with MODEL.md's tie-break.
//!
//! One trait, [`Solver`], several strategies. [`brute::Brute`] is the
//! executable specification: it enumerates every move of both players at
//! every step, as the paper does. [`exact::Exact`] must return the same
//! equilibrium path, action for action; the test suite checks this on
//! thousands of seeded random games.
//!
//! The solvers a scenario can name are declared in one table, [`SOLVERS`]
//! (each solver's file holds its [`SolverInfo`]), from which [`SolverKind`],
//! name parsing and the scenario check of what a solver handles come. The
//! driver of a run, not the solver, runs the preflight ([`check_game`]).
//!
//! What every solver shares lives below this module: the traits, the
//! declarations and what a solve returns in `solve.rs`, the budgets and
//! [`SolveError`] in `budget.rs`, the table of solvers in `registry.rs`;
//! this module only declares the files and re-exports their public items.

pub use budget::{DEFAULT_MAX_MEMORY, Monitor, SolveError, bytes_text, count_text, nodes_text};
pub(crate) use registry::{KEY_TEXT, choices};
pub use registry::{NAMES, SOLVERS, SolverKind, find};
pub use solve::{
    Anytime, Bracket, DEFAULT_NODE_ADVICE, Feature, GameForm, Limits, Pair, Preflight, Session, Setting, Solution,
    SolveOptions, Solver, SolverInfo, Stop, check_game, relative_gap, solve_path,
};

pub mod bounded;
pub mod brute;
mod budget;
pub mod estimate;
pub mod exact;
mod general;
mod registry;
mod solve;
mod table;
mod tasks;
mod upper;
