//! How long work reports its progress: a bar per experiment (or per
//! benchmark run), and note lines.
//!
//! The lab never draws anything itself. The command line implements
//! [`Progress`] with its bars on stderr; [`Quiet`] shows nothing (Python,
//! tests, any quiet use). What is computed and written never depends on
//! the implementation, nor on whether a bar is shown.

use std::time::Duration;

/// Where work reports its progress. Shared by the worker threads.
pub trait Progress: Sync {
    /// A new bar counting `total` things named `unit` (`"runs"`,
    /// `"games"`); the total grows with [`Bar::inc_length`] when it is only
    /// known as the work goes.
    fn bar(&self, total: u64, unit: &str) -> Box<dyn Bar + '_>;

    /// A line telling what is being done or what was done (the command
    /// line prints it on stderr unless `--quiet`).
    fn note(&self, line: &str);

    /// True once the caller wants the work to stop (Ctrl-C in Python): it
    /// stops at the next check, between two sweeps or two timed runs, with
    /// [`crate::LabError::Stopped`], and writes nothing more.
    fn stopped(&self) -> bool {
        false
    }
}

/// One bar of a [`Progress`].
pub trait Bar: Sync {
    /// What the bar is counting now (the experiment's name, the instance
    /// and phase of a benchmark), shown before it.
    fn set_prefix(&self, prefix: &str);
    /// A note shown after the bar (a second rate, such as nodes per second).
    fn set_message(&self, message: &str);
    /// Grows the total by `delta`.
    fn inc_length(&self, delta: u64);
    /// Advances the bar by `delta`.
    fn inc(&self, delta: u64);
    /// A line for where no bar is drawn (the command line prints it on
    /// stderr when its bar is hidden and not `--quiet`): the phase a bar
    /// would show in its prefix.
    fn note(&self, line: &str);
    /// The work of this bar is done: the bar goes.
    fn finish(&self);
}

/// Progress that shows nothing and never stops the work.
#[derive(Clone, Copy, Debug, Default)]
pub struct Quiet;

impl Progress for Quiet {
    fn bar(&self, _total: u64, _unit: &str) -> Box<dyn Bar + '_> {
        Box::new(Quiet)
    }

    fn note(&self, _line: &str) {}
}

impl Bar for Quiet {
    fn set_prefix(&self, _prefix: &str) {}
    fn set_message(&self, _message: &str) {}
    fn inc_length(&self, _delta: u64) {}
    fn inc(&self, _delta: u64) {}
    fn note(&self, _line: &str) {}
    fn finish(&self) {}
}

/// `count` things named `unit` over `elapsed`, as a rate for a bar's
/// message: `"2.50e6 nodes/s"`, `"12.3 games/s"`; `"- UNIT/s"` before any
/// time has passed.
#[expect(clippy::cast_precision_loss, reason = "a rate to show")]
#[must_use]
pub fn rate(count: u64, elapsed: Duration, unit: &str) -> String {
    let seconds = elapsed.as_secs_f64();
    if seconds <= 0.0 {
        return format!("- {unit}/s");
    }
    format!("{} {unit}/s", number(count as f64 / seconds))
}

/// A rate in three significant figures: plain below 10^5, scientific
/// above, `-` when not finite.
#[must_use]
pub fn number(x: f64) -> String {
    if !x.is_finite() {
        "-".to_string()
    } else if x < 100_000.0 {
        format!("{x:.1}")
    } else {
        format!("{x:.2e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rates_read_per_second() {
        assert_eq!(rate(25, Duration::from_secs(2), "games"), "12.5 games/s");
        assert_eq!(rate(5_000_000, Duration::from_secs(2), "nodes"), "2.50e6 nodes/s");
        assert_eq!(rate(1, Duration::ZERO, "nodes"), "- nodes/s");
        assert_eq!(number(f64::INFINITY), "-");
    }

    #[test]
    fn quiet_progress_never_stops() {
        let bar = Quiet.bar(3, "runs");
        bar.inc(1);
        bar.finish();
        assert!(!Quiet.stopped());
    }
}
