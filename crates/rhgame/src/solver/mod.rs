//! Equilibrium solvers for one game (paper Sec. 4): the subgame-perfect
//! equilibrium by backward induction, with MODEL.md's tie-break.
//!
//! One trait, [`Solver`], several strategies. [`brute::Brute`] is the
//! executable specification: it enumerates every move of both players at
//! every step, as the paper does. [`exact::Exact`] must return the same
//! equilibrium path, action for action; the test suite checks this on
//! thousands of seeded random games.
//!
//! What every solver shares lives below this module: the traits and what
//! they return in `solve.rs`, the budgets and [`SolveError`] in `budget.rs`;
//! this module names the solvers ([`SolverKind`]).

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

pub use budget::{DEFAULT_MAX_MEMORY, Monitor, SolveError, bytes_text, count_text, nodes_text};
pub use solve::{Bracket, Pair, Session, Solution, SolveOptions, Solver, solve_path};

pub mod bounded;
pub mod brute;
mod budget;
pub mod estimate;
pub mod exact;
mod general;
mod solve;
mod table;

/// Which solver a scenario asks for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SolverKind {
    /// Exhaustive enumeration, the reference.
    Brute,
    /// The fast exact search (same equilibrium as brute force).
    #[default]
    Exact,
    /// Restricted play with a certified bracket on each game's value, for
    /// networks the exact search cannot finish.
    Bounded,
}

impl SolverKind {
    /// The name used in scenario files and on the command line.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            SolverKind::Brute => "brute",
            SolverKind::Exact => "exact",
            SolverKind::Bounded => "bounded",
        }
    }

    /// A solver of this kind.
    #[must_use]
    pub fn build(self) -> Box<dyn Solver> {
        match self {
            SolverKind::Brute => Box::new(brute::Brute),
            SolverKind::Exact => Box::new(exact::Exact),
            SolverKind::Bounded => Box::new(bounded::Bounded),
        }
    }
}

impl fmt::Display for SolverKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for SolverKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "brute" => Ok(SolverKind::Brute),
            "exact" => Ok(SolverKind::Exact),
            "bounded" => Ok(SolverKind::Bounded),
            other => Err(format!("unknown solver \"{other}\"; expected \"exact\", \"brute\" or \"bounded\"")),
        }
    }
}
