//! `rhgame.reproduce` and `rhgame.bench`: the paper's experiments and the
//! solver benchmarks of [`rhgame_lab`], the very code behind `rhgame
//! reproduce` and `rhgame bench`, so they write the same files. They run
//! without the GIL; Ctrl-C stops them at the next sweep or timed run, and
//! nothing more is written.

use std::path::PathBuf;

use pyo3::exceptions::{PyOSError, PyRuntimeError};
use pyo3::prelude::*;
use rhgame::SolveError;
use rhgame::solver::Monitor;
use rhgame_lab::progress::{Bar, Progress, Quiet};
use rhgame_lab::{LabError, bench as lab_bench, reproduce as lab_reproduce};

use crate::errors;
use crate::interrupt;
use crate::run::thread_count;

/// No progress shown; the work stops once the call is interrupted.
struct Interruptible<'a>(&'a Monitor);

impl Progress for Interruptible<'_> {
    fn bar(&self, _total: u64, _unit: &str) -> Box<dyn Bar + '_> {
        Box::new(Quiet)
    }

    fn note(&self, _line: &str) {}

    fn stopped(&self) -> bool {
        self.0.is_cancelled()
    }
}

/// A lab error as the package's exception, `str()` its message as the
/// command line prints it: bad input is a `ScenarioError` (its `file` the
/// contexts and file that the message names before the error, its `key`
/// the key at fault), a run over its budget a `BudgetError`, a file that
/// cannot be read or written an `OSError`, anything else a `RuntimeError`.
fn error(err: &LabError) -> PyErr {
    let mut contexts = Vec::new();
    let mut inner = err;
    while let LabError::Context { context, error } = inner {
        contexts.push(context.as_str());
        inner = error;
    }
    let at = |file: &str| {
        let mut parts = contexts.clone();
        parts.extend((!file.is_empty()).then_some(file));
        parts.join(": ")
    };
    match inner {
        LabError::Sweep(rhgame::SweepError::Definition { file, key, message }) => {
            errors::scenario_error(&at(file), key.as_deref(), message)
        }
        LabError::Scenario(e) => errors::scenario_error(&at(&e.file), e.key.as_deref(), &e.message),
        LabError::Run(e) => errors::from_run(&at(""), e),
        LabError::Solve(
            e @ (SolveError::TooManyNodes { .. } | SolveError::NodeBudget { .. } | SolveError::MemoryBudget { .. }),
        ) => errors::BudgetError::new_err((at(""), e.to_string())),
        LabError::Io { .. } => PyOSError::new_err(err.to_string()),
        _ if err.is_input() => {
            let message = inner.to_string();
            errors::scenario_error(&at(""), None, &message)
        }
        _ => PyRuntimeError::new_err(err.to_string()),
    }
}

/// One experiment of a reproduction, as Python receives it: name, paper
/// section, verdict word and text, the claims (statement, threshold,
/// rhgame, holds), runs and seconds.
type Experiment = (String, String, String, String, Vec<(String, String, String, bool)>, u64, f64);

/// Runs the experiments `names` into `out`; returns (out, mode, threads,
/// seconds, per experiment (name, paper, word, text, runs, seconds), the
/// lines `rhgame reproduce` prints).
#[pyfunction]
#[pyo3(signature = (names, out, quick = false, threads = None, readings = Vec::new(), examples = None, docs = None))]
#[expect(clippy::too_many_arguments, clippy::type_complexity, reason = "the keywords of rhgame.reproduce")]
pub fn reproduce(
    py: Python<'_>,
    names: Vec<String>,
    out: PathBuf,
    quick: bool,
    threads: Option<i64>,
    readings: Vec<String>,
    examples: Option<PathBuf>,
    docs: Option<PathBuf>,
) -> PyResult<(String, String, usize, f64, Vec<Experiment>, Vec<String>)> {
    let options =
        lab_reproduce::Options { names, out, quick, threads: thread_count(threads)?, examples, readings, docs };
    let done =
        interrupt::run(py, move |monitor: &Monitor| lab_reproduce::reproduce(&options, &Interruptible(monitor)))?
            .map_err(|e| error(&e))?;
    let experiments = done
        .experiments
        .iter()
        .map(|e| {
            let v = &e.verdict;
            let claims = v
                .claims
                .iter()
                .map(|c| (c.statement.clone(), c.threshold.clone(), c.rhgame.clone(), c.holds))
                .collect();
            (e.name.to_string(), e.paper.to_string(), v.word.to_string(), v.text.clone(), claims, e.runs, e.seconds)
        })
        .collect();
    let lines = done.lines();
    Ok((done.out.display().to_string(), done.mode.to_string(), done.threads, done.seconds, experiments, lines))
}

/// Runs the solver benchmarks; returns the Markdown report.
#[pyfunction]
#[pyo3(signature = (instances = Vec::new(), reps = 3, brute_max_nodes = None, write = None, threads = None))]
pub fn bench(
    py: Python<'_>,
    instances: Vec<PathBuf>,
    reps: usize,
    brute_max_nodes: Option<f64>,
    write: Option<PathBuf>,
    threads: Option<i64>,
) -> PyResult<String> {
    let defaults = lab_bench::Options::default();
    let options = lab_bench::Options {
        instances,
        reps,
        brute_max_nodes: brute_max_nodes.unwrap_or(defaults.brute_max_nodes),
        threads: thread_count(threads)?,
        write,
    };
    let report = interrupt::run(py, move |monitor: &Monitor| lab_bench::bench(&options, &Interruptible(monitor)))?
        .map_err(|e| error(&e))?;
    Ok(report.markdown)
}
