//! `rhgame._rhgame`: the native half of the `rhgame` Python package, thin
//! glue over the `rhgame` library (PyO3).
//!
//! It owns what must be exact or fast: checking scenarios and sweeps
//! (`scenario`, `sweep`), solving and simulating the rolling-horizon
//! game (paper Secs. 2-4, `run`), the paper's theory (Secs. 5-7), the
//! paper's experiments and the solver benchmarks (`lab`) and the library's
//! error messages (`errors`). Solves run without the GIL and
//! stop on Ctrl-C (`interrupt`). The pure-Python half (`python/rhgame/`)
//! turns the results into NumPy arrays, pandas tables and matplotlib plots.

use pyo3::prelude::*;

mod columns;
mod errors;
mod interrupt;
mod lab;
mod run;
mod scenario;
mod sweep;
mod values;

/// The native module `rhgame._rhgame`.
#[pymodule]
fn _rhgame(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<scenario::PyScenario>()?;
    m.add_class::<run::RunData>()?;
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_function(wrap_pyfunction!(run::analyze, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(lab::reproduce, m)?)?;
    m.add_function(wrap_pyfunction!(lab::bench, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
