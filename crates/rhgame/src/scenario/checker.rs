//! The checker of one scenario text and the errors it reports (docs/MODEL.md,
//! scenario files): every error names the file, the dotted key and the
//! problem, and cites the line of the text when the text is the user's. The
//! passes of the checker (in `scenario/mod.rs`, `read.rs` and `check.rs`)
//! all report through here.

use std::ops::Range;
use std::path::Path;

/// A scenario file that cannot be used, with the file, key and problem.
#[derive(Debug, thiserror::Error, Clone, PartialEq, Eq)]
#[error("{file}: {message}")]
pub struct ScenarioError {
    /// The file (as given by the user), or `<input>` for text.
    pub file: String,
    /// The dotted key at fault (`attacker.kappa`), when there is one.
    pub key: Option<String>,
    /// What is wrong and how to fix it, without the file name.
    pub message: String,
}

/// The checker of one scenario text.
pub(crate) struct Checker<'t> {
    pub text: &'t str,
    pub file: &'t str,
    /// Whether messages cite lines of `text` (not for generated text).
    pub lines: bool,
    /// The directory relative paths resolve against.
    pub dir: Option<&'t Path>,
}

pub(crate) type Res<T> = Result<T, ScenarioError>;

/// Where an error points: the key reported in [`ScenarioError::key`],
/// what the message calls the value (`` `game.a` ``, "edge 3 of
/// `` `graph.edges` ``", 1-based like the agents), and its span in the text.
pub(crate) struct At<'a> {
    pub key: &'a str,
    pub label: &'a str,
    pub span: Range<usize>,
}

impl Checker<'_> {
    /// The 1-based line and column (in characters) of a byte offset.
    pub(crate) fn line_col(&self, offset: usize) -> (usize, usize) {
        crate::input::line_col(self.text, offset)
    }

    pub(crate) fn error(&self, key: Option<&str>, message: String) -> ScenarioError {
        ScenarioError { file: self.file.to_string(), key: key.map(str::to_string), message }
    }

    /// An error at a place in the text: the message ends with its line.
    pub(crate) fn fail(&self, key: &str, span: Option<&Range<usize>>, message: &str) -> ScenarioError {
        let message = match span {
            Some(span) if self.lines => format!("{message} (line {})", self.line_col(span.start).0),
            _ => message.to_string(),
        };
        self.error(Some(key), message)
    }

    pub(crate) fn fail_at(&self, at: &At<'_>, message: &str) -> ScenarioError {
        self.fail(at.key, Some(&at.span), message)
    }

    pub(crate) fn syntax_error(&self, e: &toml::de::Error) -> ScenarioError {
        let message = match e.span() {
            Some(span) if self.lines => {
                let (line, col) = self.line_col(span.start);
                format!("TOML syntax error at line {line}, column {col}: {}", e.message())
            }
            _ => format!("TOML syntax error: {}", e.message()),
        };
        self.error(None, message)
    }

    /// An internal fallback: the checker's passes make this unreachable.
    pub(crate) fn missing(&self, dotted: &str) -> ScenarioError {
        self.error(Some(dotted), format!("missing key `{dotted}`"))
    }
}
