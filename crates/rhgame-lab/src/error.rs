//! Why an experiment or a benchmark could not be run or written.

use rhgame::rolling::RunError;
use rhgame::theory::TheoryError;
use rhgame::{ScenarioError, SolveError, SweepError};

/// An error of [`crate::reproduce`], [`crate::bench`] or [`crate::output`].
///
/// Its `Display` is the whole message, each cause after the context it was
/// met in (`"gap.sweep.toml: case 3 (...): game 1, solved at step k = 0:
/// ..."`), word for word what `rhgame` prints after `rhgame: error: `; none
/// of the variants reports a further [`std::error::Error::source`], so the
/// message is never repeated by a printer that walks the chain.
/// [`LabError::is_input`] tells bad input (the command line exits with
/// status 2) from other failures (status 1).
#[derive(Debug, thiserror::Error)]
pub enum LabError {
    /// Bad input found by the lab itself: an unknown experiment, a bad
    /// `--reading`, an experiment file without what the experiment needs.
    #[error("{0}")]
    Input(String),
    /// An invalid scenario file.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// An invalid sweep file, base scenario or grid point.
    #[error(transparent)]
    Sweep(#[from] SweepError),
    /// A game of a run that could not be solved (over its budget).
    #[error(transparent)]
    Run(#[from] RunError),
    /// A game that could not be solved.
    #[error(transparent)]
    Solve(#[from] SolveError),
    /// The paper's theory could not be computed.
    #[error(transparent)]
    Theory(#[from] TheoryError),
    /// A figure could not be drawn.
    #[error(transparent)]
    Plot(#[from] rhgame_plot::PlotError),
    /// A file or directory could not be read or written: what was being
    /// done (`"cannot write DIR/x.csv"`) and the system's reason.
    #[error("{context}: {error}")]
    Io {
        /// What was being done.
        context: String,
        /// Why it failed.
        error: std::io::Error,
    },
    /// `error`, met while doing what `context` says (a file, a reading).
    #[error("{context}: {error}")]
    Context {
        /// Where the error was met.
        context: String,
        /// The error.
        error: Box<LabError>,
    },
    /// Any other failure (not bad input): a check that failed, threads
    /// that could not start.
    #[error("{0}")]
    Failed(String),
    /// The work was stopped through [`crate::progress::Progress::stopped`]
    /// before it ended; nothing more was written.
    #[error("stopped before the end")]
    Stopped,
}

impl LabError {
    /// `error` met while doing what `context` says: its message becomes
    /// `"CONTEXT: MESSAGE"`.
    pub fn context(context: impl Into<String>, error: impl Into<LabError>) -> Self {
        LabError::Context { context: context.into(), error: Box::new(error.into()) }
    }

    /// An I/O failure while doing what `context` says.
    pub fn io(context: impl Into<String>, error: std::io::Error) -> Self {
        LabError::Io { context: context.into(), error }
    }

    /// True for bad input (exit status 2 on the command line): the lab's
    /// own checks, invalid scenarios and sweeps, searches over their budget
    /// and theory the input makes impossible to compute; false for failures
    /// to write, failed checks and bugs (status 1).
    #[must_use]
    pub fn is_input(&self) -> bool {
        match self {
            LabError::Input(_) | LabError::Scenario(_) | LabError::Sweep(_) | LabError::Run(_) | LabError::Solve(_) => {
                true
            }
            LabError::Theory(e) => e.is_user_error(),
            LabError::Context { error, .. } => error.is_input(),
            LabError::Plot(_) | LabError::Io { .. } | LabError::Failed(_) | LabError::Stopped => false,
        }
    }
}

/// A sweep's failed case, in the words `rhgame` uses: `"case 3 (grid point
/// 0: ...; initial state 3): game 1, ..."`.
impl From<rhgame::sweep::runs::CaseError> for LabError {
    fn from(err: rhgame::sweep::runs::CaseError) -> Self {
        let case = err.to_string();
        LabError::context(case, *err.source)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_chain_their_contexts_and_input_is_told_from_failures() {
        let sweep = SweepError::Definition { file: "s.toml".into(), key: None, message: "bad".into() };
        let err = LabError::context("--reading x = 1", sweep);
        assert_eq!(err.to_string(), "--reading x = 1: s.toml: bad");
        assert!(err.is_input());
        assert!(std::error::Error::source(&err).is_none());
        let io = LabError::io("cannot write d/x", std::io::Error::other("disk full"));
        assert_eq!(io.to_string(), "cannot write d/x: disk full");
        assert!(!io.is_input() && !LabError::context("a", io).is_input());
        assert!(LabError::Input("unknown experiment".into()).is_input());
        assert!(!LabError::Failed("brute force and exact disagree".into()).is_input());
    }
}
