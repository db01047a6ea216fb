//! Long solves that Ctrl-C can interrupt and that do not hold the GIL.
//!
//! The work runs on a worker thread (and its rayon pool); the calling
//! thread detaches from the interpreter, so other Python threads run
//! meanwhile, and every [`POLL`] it attaches briefly to run Python's
//! signal handlers. When one raises (`KeyboardInterrupt` on Ctrl-C), the
//! work's [`Monitor`] is cancelled (its searches return
//! `SolveError::Interrupted`) and the exception is raised to the caller.
//! A watched call ([`run_watched`]) also hands the monitor to a progress
//! function about every quarter second, under the same rule.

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

/// How often a watched call reports its progress (every this many polls).
const TICK_POLLS: u32 = 5;

/// A function that sees the work's monitor every [`TICK_POLLS`] polls,
/// with the GIL held (a progress report); its error stops the work.
pub type Tick<'t> = &'t mut dyn FnMut(Python<'_>, &Monitor) -> PyResult<()>;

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
    run_watched(py, work, None)
}

/// [`run`], calling `tick` (if any) about every quarter second while the
/// work runs; an exception it raises cancels the work and is raised.
///
/// # Errors
/// As [`run`], and the exception `tick` raises.
pub fn run_watched<T, F>(py: Python<'_>, work: F, mut tick: Option<Tick<'_>>) -> PyResult<T>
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
    // The waiting happens without the GIL; signals and reports with it.
    let mut rx = rx;
    let mut polls = 0u32;
    let outcome = loop {
        let (back, got) = py.detach(move || {
            let got = rx.recv_timeout(POLL);
            (rx, got)
        });
        rx = back;
        match got {
            Ok(outcome) => break outcome,
            Err(mpsc::RecvTimeoutError::Timeout) => {
                polls = polls.wrapping_add(1);
                let report = polls % TICK_POLLS == 0;
                let checked = py.check_signals().and_then(|()| match tick.as_mut() {
                    Some(tick) if report => tick(py, &monitor),
                    _ => Ok(()),
                });
                if let Err(err) = checked {
                    monitor.cancel();
                    // The work's result, if it comes, is not wanted.
                    let _ = py.detach(move || rx.recv_timeout(STOP_WAIT).is_ok());
                    return Err(err);
                }
            }
            Err(mpsc::RecvTimeoutError::Disconnected) => {
                return Err(PyRuntimeError::new_err("the solver thread stopped without a result"));
            }
        }
    };
    outcome.map_err(|panic| {
        let what = panic
            .downcast_ref::<&str>()
            .map(ToString::to_string)
            .or_else(|| panic.downcast_ref::<String>().cloned())
            .unwrap_or_default();
        PyRuntimeError::new_err(format!("rhgame: internal error: {what}; please report it"))
    })
}
