//! [`ReportError`]: why the files of a run directory give no report.

/// A run directory's file that the report cannot read.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ReportError {
    /// A file not in its format, or not of the run's scenario.
    #[error("{file}: {problem}")]
    File {
        /// The file's path.
        file: String,
        /// What is wrong with it.
        problem: String,
    },
}
