//! One of the paper's predictions beside what a simulated run did
//! ([`Item`]): the record `rhgame analyze --check` lists and `rhgame hunt`
//! reports, made by `check.rs` and held by an `Analysis`.

use std::fmt;

use serde::{Deserialize, Serialize};

use super::lemma::Lemma;

/// One prediction and what happened.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Item {
    /// The result (its label, `lem3.5`, in JSON).
    pub label: Lemma,
    /// What the result predicts here, in words.
    pub prediction: String,
    /// What the run did, in words.
    pub observed: String,
    /// `Some(true)` when the run agrees, `Some(false)` when it contradicts
    /// the prediction, `None` when nothing is predicted.
    pub agrees: Option<bool>,
    /// Whether the result is about infinite time (judged on the run's end).
    pub at_infinity: bool,
    /// A caveat about judging this run, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
    /// Why the result was not checked: it does not apply to this game
    /// (`agrees` is then `None`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub not_checked: Option<String>,
}

impl Item {
    /// The item of a result that does not apply here, for `reason` (the
    /// analysis' reason: "needs b = 0 (here b = 1)", or an assumption of
    /// the proof that fails).
    pub(super) fn not_applicable(label: Lemma, reason: &str, at_infinity: bool) -> Self {
        let reason = if reason.starts_with("needs ") { format!("it {reason}") } else { reason.to_string() };
        Item {
            label,
            prediction: "nothing here".to_string(),
            observed: "not compared".to_string(),
            agrees: None,
            at_infinity,
            note: None,
            not_checked: Some(reason),
        }
    }
}

impl fmt::Display for Item {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(reason) = &self.not_checked {
            return write!(f, "{:<7} not checked: does not apply because {reason}", self.label);
        }
        let verdict = match self.agrees {
            Some(true) => "agrees",
            Some(false) => "CONTRADICTS",
            None => "nothing to check",
        };
        write!(f, "{:<7} predicts {}; observed {}: {verdict}", self.label, self.prediction, self.observed)?;
        if let Some(note) = &self.note {
            write!(f, " ({note})")?;
        }
        Ok(())
    }
}
