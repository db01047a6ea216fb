//! `rhgame.sweep`: every case of a parameter sweep, run in parallel, as the
//! columns of `cases.csv` (the table `rhgame sweep` writes), typed as
//! [`rhgame::format`] describes them.
//!
//! Cases run on a rayon pool in any order and are returned by case index,
//! each computed from its own scenario and initial state alone, so the
//! table is the same whatever the number of threads. Nothing is written to
//! disk: a sweep from Python has no journal and does not resume.

use std::path::PathBuf;
use std::sync::Arc;

use pyo3::prelude::*;
use pyo3::types::PyDict;
use rhgame::Shard;
use rhgame::Sweep;
use rhgame::rolling::RunError;
use rhgame::solver::Monitor;
use rhgame::sweep::results::{self, CaseResult, Manifest};

use crate::columns;
use crate::errors;
use crate::interrupt;
use crate::run::pool;
use crate::scenario::Source;
use crate::values;

/// The sweep's message without the " (line N)" that points into TOML text
/// generated from a dict.
fn strip_line(err: rhgame::SweepError) -> rhgame::SweepError {
    match err {
        rhgame::SweepError::Definition { file, key, message } => {
            let message = match message.rfind(" (line ") {
                Some(start) if message.ends_with(')') => message[..start].to_string(),
                _ => message,
            };
            rhgame::SweepError::Definition { file, key, message }
        }
        other => other,
    }
}

/// The sweep of a path, TOML text or a dict; `name` names text or a dict.
fn load(source: &Bound<'_, PyAny>, name: Option<String>) -> PyResult<Sweep> {
    let here = std::env::current_dir().unwrap_or_else(|_| PathBuf::from("."));
    if source.is_instance_of::<PyDict>() {
        let file = name.unwrap_or_else(|| "<dict>".to_string());
        let table = values::table(source, "").map_err(|bad| {
            let key = (!bad.key.is_empty()).then_some(bad.key.as_str());
            errors::scenario_error(&file, key, &bad.message)
        })?;
        let text = toml::to_string(&table).map_err(|e| errors::scenario_error(&file, None, &e.to_string()))?;
        return Sweep::from_toml_str(&text, &file, &here).map_err(|e| errors::from_sweep(&strip_line(e)));
    }
    let sweep = match Source::of(source)? {
        Source::Path(path, _) => Sweep::load(&path),
        Source::Text(text) => Sweep::from_toml_str(&text, &name.unwrap_or_else(|| "<input>".to_string()), &here),
    };
    sweep.map_err(|e| errors::from_sweep(&e))
}

/// Runs every case of `sweep`; the lowest failing case's error, if any
/// ([`rhgame::sweep::runs::try_map_cases`]).
fn run_all(sweep: &Sweep, monitor: &Monitor) -> Result<Vec<CaseResult>, (u64, RunError)> {
    let cases: Vec<u64> = (0..sweep.cases()).collect();
    rhgame::sweep::runs::try_map_cases(&cases, |case| sweep.run_case_monitored(case, Some(monitor)))
}

/// Runs a sweep (a sweep file's path, TOML text or a dict) and returns the
/// columns of its `cases.csv` ([`results::cases_table`]: `case`, `point`,
/// `state`, the axis and derived keys, then the result columns), each as
/// the name of its type and its values, and the distinct warnings of its
/// grid points' scenarios (`"BASE: remark"`).
#[pyfunction]
#[pyo3(signature = (source, threads = None, *, name = None))]
pub fn sweep<'py>(
    py: Python<'py>,
    source: &Bound<'py, PyAny>,
    threads: Option<i64>,
    name: Option<String>,
) -> PyResult<(Bound<'py, PyDict>, Vec<String>)> {
    let sweep = Arc::new(load(source, name)?);
    let pool = pool(threads)?;
    let worked = Arc::clone(&sweep);
    let records = interrupt::run(py, move |monitor: &Monitor| pool.install(|| run_all(&worked, monitor)))?;
    let records = records.map_err(|(case, e)| {
        let (point, state) = sweep.locate(case);
        let context =
            format!("{}: case {case} (grid point {point}: {}; state {state})", sweep.file, sweep.describe_point(point));
        errors::from_run(&context, &e)
    })?;
    let manifest = Manifest::new(&sweep, Shard::WHOLE);
    let table = results::cases_table(&manifest, &records);
    let cols = columns::table(py, table.iter().map(|(column, values)| (column, values.iter().collect())))?;
    let remarks = sweep.warnings.iter().map(|w| format!("{}: {w}", sweep.base)).collect();
    Ok((cols, remarks))
}
