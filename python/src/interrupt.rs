//! Long solves that Ctrl-C can interrupt and that do not hold the GIL.
//!
//! The work runs on a worker thread (and its rayon pool); the calling
//! thread detaches from the interpreter, so other Python threads run
//! meanwhile, and every [`POLL`] it attaches briefly to run Python's
//! signal handlers. When one raises (`KeyboardInterrupt` on Ctrl-C), the
//! work's [`Monitor`] is cancelled (its searches return
//! `SolveError::Interrupted`) and the exception is raised to the caller.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::{Arc, mpsc};
use std::time::Duration;

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use rhgame::solver::Monitor;

/// How often the waiting thread checks for signals.
const POLL: Duration = Duration::from_millis(50);

/// How long an interrupted call waits for its work to stop (a search
/// watched by the monitor stops within a few thousand nodes) before it
/// returns and leaves the worker to finish on its own.
const STOP_WAIT: Duration = Duration::from_secs(2);

/// Runs `work` on a worker thread without the GIL and returns its result;
/// a signal handler's exception (Ctrl-C) cancels the work and is raised.
///
/// # Errors
/// The signal handler's exception, or a `RuntimeError` if the work
/// panicked (a bug).
pub fn run<T, F>(py: Python<'_>, work: F) -> PyResult<T>
where
    T: Send + 'static,
    F: FnOnce(&Monitor) -> T + Send + 'static,
{
    let monitor = Arc::new(Monitor::new());
    let (tx, rx) = mpsc::channel();
    let worker_monitor = Arc::clone(&monitor);
    std::thread::Builder::new()
        .name("rhgame-solve".to_string())
        .spawn(move || {
            let outcome = catch_unwind(AssertUnwindSafe(|| work(&worker_monitor)));
            // The receiver is gone only after an interrupt: nobody wants the result.
            let _ = tx.send(outcome);
        })
        .map_err(|e| PyRuntimeError::new_err(format!("cannot start the solver thread: {e}")))?;
    let outcome = py.detach(move || {
        loop {
            match rx.recv_timeout(POLL) {
                Ok(outcome) => return Ok(outcome),
                Err(mpsc::RecvTimeoutError::Timeout) => {
                    #[expect(
                        clippy::redundant_closure_for_method_calls,
                        reason = "the method's lifetime is not general enough"
                    )]
                    let signals = Python::attach(|py| py.check_signals());
                    if let Err(err) = signals {
                        monitor.cancel();
                        // The work's result, if it comes, is not wanted.
                        let _ = rx.recv_timeout(STOP_WAIT);
                        return Err(err);
                    }
                }
                Err(mpsc::RecvTimeoutError::Disconnected) => {
                    return Err(PyRuntimeError::new_err("the solver thread stopped without a result"));
                }
            }
        }
    })?;
    outcome.map_err(|panic| {
        let what = panic
            .downcast_ref::<&str>()
            .map(ToString::to_string)
            .or_else(|| panic.downcast_ref::<String>().cloned())
            .unwrap_or_default();
        PyRuntimeError::new_err(format!("rhgame: internal error: {what}; please report it"))
    })
}
