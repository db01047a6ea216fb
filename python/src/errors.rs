//! The library's errors as the Python exceptions of `rhgame.errors`, each
//! carrying the message the command line prints after `rhgame: error: `.
//!
//! Bad input (a scenario or sweep file, a value given from Python) raises
//! `ScenarioError`, a subclass of `ValueError` with `.file`, `.key` and
//! `.message`; a search over its node or memory budget raises
//! `BudgetError`, a subclass of `RuntimeError`.

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use rhgame::rolling::RunError;
use rhgame::theory::TheoryError;
use rhgame::{ScenarioError as LibScenarioError, SolveError, SweepError};

pyo3::import_exception!(rhgame.errors, ScenarioError);
pyo3::import_exception!(rhgame.errors, BudgetError);

/// `ScenarioError(file, key, message)`: `str()` is `"FILE: message"`.
pub fn scenario_error(file: &str, key: Option<&str>, message: &str) -> PyErr {
    ScenarioError::new_err((file.to_string(), key.map(str::to_string), message.to_string()))
}

/// A scenario the library refused.
pub fn from_scenario(err: &LibScenarioError) -> PyErr {
    scenario_error(&err.file, err.key.as_deref(), &err.message)
}

/// A sweep the library refused: its definition is bad input, like a
/// scenario's.
pub fn from_sweep(err: &SweepError) -> PyErr {
    match err {
        SweepError::Definition { file, key, message } => scenario_error(file, key.as_deref(), message),
        other => scenario_error("", None, &other.to_string()),
    }
}

/// A game that could not be solved, `BudgetError(context, message)`:
/// `str()` is `"CONTEXT: game l, solved at step k = t0: why"`, the context
/// naming the file (and for a sweep the case), as the command line words it.
/// An interrupted search is not reported this way: the signal handler's
/// exception that interrupted it is raised instead.
pub fn from_run(context: &str, err: &RunError) -> PyErr {
    match err.error {
        SolveError::Interrupted | SolveError::LinearProgram { .. } => {
            PyRuntimeError::new_err(format!("{context}: {err}"))
        }
        SolveError::TooManyNodes { .. } | SolveError::NodeBudget { .. } | SolveError::MemoryBudget { .. } => {
            BudgetError::new_err((context.to_string(), err.to_string()))
        }
        SolveError::Unsupported { .. } => scenario_error(context, Some("game.solver"), &err.to_string()),
    }
}

/// An analysis that could not be made: Theta over its budget is a budget
/// error, an overflow of the exact arithmetic is bad input, anything else
/// is a bug.
pub fn from_theory(file: &str, err: &TheoryError) -> PyErr {
    match err {
        // Python sets Theta's budget with an argument, not a flag.
        TheoryError::BudgetExceeded { .. } => BudgetError::new_err((
            file.to_string(),
            err.message_raising_budget_by("the theta_budget argument of rhgame.analyze"),
        )),
        _ if err.is_user_error() => scenario_error(file, None, &err.to_string()),
        _ => PyRuntimeError::new_err(format!("{file}: {err}")),
    }
}
