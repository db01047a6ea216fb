//! `rhgame.run` and `rhgame.analyze`: one rolling-horizon run of a scenario
//! (paper Secs. 2.1 and 4) and the paper's theory for it (Secs. 5-7).
//!
//! The run's data leave Rust in the form of the command line's files:
//! `steps.csv` as its columns, typed as [`rhgame::format`] describes them,
//! `trajectory.csv` as rows of floats and `summary.json` as its text, so
//! that Python sees the same values.

use std::sync::Arc;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rhgame::format::Value;
use rhgame::format::run::EdgeStatus;
use rhgame::report::{self, Summary};
use rhgame::rolling::RunError;
use rhgame::rolling::{self, Run};
use rhgame::solver::Monitor;
use rhgame::theory::analysis::Analysis;
use rhgame::theory::check;
use rhgame::{Scenario, SolverKind};

use crate::columns;
use crate::errors;
use crate::interrupt;
use crate::scenario::PyScenario;

/// A rayon pool of `threads` workers (`None`: every core), 1 to 65535 as
/// the command line's `--threads`.
pub fn pool(threads: Option<i64>) -> PyResult<rayon::ThreadPool> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(thread_count(threads)?.unwrap_or(0))
        .build()
        .map_err(|e| PyValueError::new_err(format!("cannot start the search threads: {e}")))
}

/// `threads` checked as the command line's `--threads`: 1 to 65535, or
/// `None` for every core.
///
/// # Errors
/// `ValueError` naming the bounds.
pub fn thread_count(threads: Option<i64>) -> PyResult<Option<usize>> {
    match threads {
        None => Ok(None),
        Some(n) => match u16::try_from(n) {
            Ok(n) if n >= 1 => Ok(Some(usize::from(n))),
            _ => Err(PyValueError::new_err(format!(
                "threads must be between 1 and 65535 (or None for every core), found {n}"
            ))),
        },
    }
}

/// The scenario with the solver `solver` (`None`: the scenario's own).
fn with_solver(scenario: &PyScenario, solver: Option<&str>) -> PyResult<Arc<Scenario>> {
    match solver {
        None => Ok(Arc::clone(&scenario.scenario)),
        Some(name) => {
            let kind: SolverKind = name.parse().map_err(PyValueError::new_err)?;
            let mut s = (*scenario.scenario).clone();
            s.solver = kind;
            Ok(Arc::new(s))
        }
    }
}

/// Simulates `scenario` on `threads` workers, interruptibly.
fn simulate(py: Python<'_>, scenario: Arc<Scenario>, threads: Option<i64>) -> PyResult<Result<Run, RunError>> {
    let pool = pool(threads)?;
    interrupt::run(py, move |monitor: &Monitor| {
        pool.install(|| {
            rolling::simulate_monitored(scenario.spec(), scenario.solver.build().as_ref(), &mut [], Some(monitor))
        })
    })
}

/// The results of one run, as the native half of `rhgame.Run`.
#[pyclass(frozen, module = "rhgame._rhgame")]
pub struct RunData {
    scenario: Arc<Scenario>,
    file: String,
    run: Run,
}

#[pymethods]
impl RunData {
    /// The columns of `steps.csv` ([`rhgame::format::run::steps_columns`]),
    /// by name: the name of each column's type and its values, one per
    /// step.
    fn steps_columns<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let columns = report::steps_columns(&self.scenario);
        let rows: Vec<Vec<Value>> =
            self.run.steps.iter().map(|s| report::steps_row(&self.scenario, &self.run, s)).collect();
        columns::table(py, columns.iter().enumerate().map(|(c, column)| (column, rows.iter().map(|r| &r[c]).collect())))
    }

    /// The states x[k] for k = 0..K, one row per k.
    fn trajectory(&self) -> Vec<Vec<f64>> {
        self.run.trajectory.iter().map(|x| x.iter().map(|v| v + 0.0).collect()).collect()
    }

    /// `summary.json`, as the command line writes it.
    fn summary_json(&self) -> String {
        Summary::new(&self.file, &self.scenario, &self.run).to_json()
    }

    /// Each edge's status at each step, as bytes, edge after edge (m rows
    /// of K): the codes of [`EdgeStatus::code`], 0 not attacked, 1
    /// recovered, 2 normally attacked and not recovered, 3 strongly
    /// attacked.
    fn edge_status(&self) -> Vec<u8> {
        let m = self.scenario.model.graph.m();
        let mut out = Vec::with_capacity(m * self.run.steps.len());
        for e in 0..m {
            out.extend(self.run.steps.iter().map(|s| EdgeStatus::of(&s.actions, e).code()));
        }
        out
    }

    /// The games solved: index l, first step t0, the attacker's
    /// equilibrium utility, nodes and seconds.
    fn games(&self) -> Vec<(usize, usize, f64, u64, f64)> {
        self.run.games.iter().map(|g| (g.index, g.start, g.value, g.nodes, g.seconds)).collect()
    }
}

/// Runs the rolling-horizon game of `scenario`.
#[pyfunction]
#[pyo3(signature = (scenario, solver = None, threads = None))]
pub fn run(py: Python<'_>, scenario: &PyScenario, solver: Option<&str>, threads: Option<i64>) -> PyResult<RunData> {
    let chosen = with_solver(scenario, solver)?;
    let run = simulate(py, Arc::clone(&chosen), threads)?.map_err(|e| errors::from_run(scenario.file(), &e))?;
    Ok(RunData { scenario: chosen, file: scenario.file().to_string(), run })
}

/// The paper's theory for `scenario` as the JSON text of `rhgame analyze --json`.
#[pyfunction]
#[pyo3(signature = (scenario, check = false, theta_budget = rhgame::theory::DEFAULT_THETA_BUDGET, solver = None, threads = None))]
pub fn analyze(
    py: Python<'_>,
    scenario: &PyScenario,
    check: bool,
    theta_budget: u64,
    solver: Option<&str>,
    threads: Option<i64>,
) -> PyResult<String> {
    let chosen = with_solver(scenario, solver)?;
    let file = scenario.file().to_string();
    let worked = Arc::clone(&chosen);
    let worked_file = file.clone();
    let mut analysis =
        interrupt::run(py, move |_monitor: &Monitor| Analysis::new(&worked_file, &worked, theta_budget))?
            .map_err(|e| errors::from_theory(&file, &e))?;
    if check {
        let run = simulate(py, Arc::clone(&chosen), threads)?.map_err(|e| errors::from_run(&file, &e))?;
        check::attach(&mut analysis, &chosen, &run);
    }
    Ok(analysis.to_json())
}
