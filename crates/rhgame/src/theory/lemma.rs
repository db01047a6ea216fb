//! The results of the paper (Secs. 5-6) that `rhgame analyze` reports and
//! `rhgame hunt` checks, by their `\label` in the paper: [`Lemma`].
//!
//! A result is written by its label everywhere the user sees it (the JSON
//! `label` fields, the text reports, the counterexample files `lem3.2.toml`),
//! and matched on as a [`Lemma`] in the code.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// A result of the paper, by its `\label`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(into = "&'static str", try_from = "String")]
pub enum Lemma {
    /// `lem1`: the defender's energy threshold, above which it recovers
    /// every normally attacked edge in game 1.
    Lem1,
    /// `lem1b`: the attacker's energy thresholds, above which it strongly
    /// attacks every edge.
    Lem1b,
    /// `lem2`: the recovery interval.
    Lem2,
    /// `lem3`: the necessary condition rho_A / beta_strong >= lambda (b = 0).
    Lem3,
    /// `lem3.2`: the sufficient condition on a complete graph (b = 0, h = 1).
    Lem3_2,
    /// `lem3.4`: the necessary condition floor(rho_A / beta) >= lambda.
    Lem3_4,
    /// `lem3.5`: the sufficient condition rho_A / beta_strong >= m.
    Lem3_5,
    /// `lem5.5`: the bound Theta on the clusters at infinite time (b = 0).
    Lem5_5,
    /// `lem6`: lem5.5's bound in closed form on a complete graph.
    Lem6,
}

impl Lemma {
    /// Every result, in the order of their labels.
    pub const ALL: [Lemma; 9] = [
        Lemma::Lem1,
        Lemma::Lem1b,
        Lemma::Lem2,
        Lemma::Lem3,
        Lemma::Lem3_2,
        Lemma::Lem3_4,
        Lemma::Lem3_5,
        Lemma::Lem5_5,
        Lemma::Lem6,
    ];

    /// The result's `\label` in the paper (`lem3.4`).
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Lemma::Lem1 => "lem1",
            Lemma::Lem1b => "lem1b",
            Lemma::Lem2 => "lem2",
            Lemma::Lem3 => "lem3",
            Lemma::Lem3_2 => "lem3.2",
            Lemma::Lem3_4 => "lem3.4",
            Lemma::Lem3_5 => "lem3.5",
            Lemma::Lem5_5 => "lem5.5",
            Lemma::Lem6 => "lem6",
        }
    }
}

/// The label, padded as the formatter asks (`{:<8}`).
impl fmt::Display for Lemma {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(self.label())
    }
}

/// A text that is not the label of a [`Lemma`].
#[derive(Debug, Error, Clone, PartialEq, Eq)]
#[error(
    "`{0}` is not the label of a result; the labels are lem1, lem1b, lem2, lem3, lem3.2, lem3.4, lem3.5, lem5.5 and lem6"
)]
pub struct UnknownLemma(pub String);

impl FromStr for Lemma {
    type Err = UnknownLemma;

    /// The result labelled `label` (`lem3.4`).
    fn from_str(label: &str) -> Result<Self, UnknownLemma> {
        Lemma::ALL.into_iter().find(|l| l.label() == label).ok_or_else(|| UnknownLemma(label.to_string()))
    }
}

impl From<Lemma> for &'static str {
    fn from(lemma: Lemma) -> Self {
        lemma.label()
    }
}

impl TryFrom<String> for Lemma {
    type Error = UnknownLemma;

    fn try_from(label: String) -> Result<Self, UnknownLemma> {
        label.parse()
    }
}

/// A result equals its label.
impl PartialEq<str> for Lemma {
    fn eq(&self, label: &str) -> bool {
        self.label() == label
    }
}

/// A result equals its label.
impl PartialEq<&str> for Lemma {
    fn eq(&self, label: &&str) -> bool {
        self.label() == *label
    }
}

/// A result equals its label.
impl PartialEq<String> for Lemma {
    fn eq(&self, label: &String) -> bool {
        self.label() == label
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_round_trip() {
        for lemma in Lemma::ALL {
            assert_eq!(lemma.label().parse::<Lemma>(), Ok(lemma));
            assert_eq!(lemma.to_string(), lemma.label());
            assert_eq!(serde_json::to_string(&lemma).unwrap(), format!("\"{}\"", lemma.label()));
            assert_eq!(serde_json::from_str::<Lemma>(&format!("\"{lemma}\"")).unwrap(), lemma);
            let owned: String = lemma.label().into();
            assert!(lemma == lemma.label() && lemma == *lemma.label() && lemma == owned);
        }
        assert!(Lemma::ALL.windows(2).all(|w| w[0].label() < w[1].label()), "ALL is in label order");
        assert_eq!("lem4".parse::<Lemma>(), Err(UnknownLemma("lem4".to_string())));
        assert!(serde_json::from_str::<Lemma>("\"lem3.3\"").unwrap_err().to_string().contains("lem3.3"));
        assert_eq!(format!("{:<8}|", Lemma::Lem3_4), "lem3.4  |");
        assert_eq!(format!("{:<7}|", Lemma::Lem1b), "lem1b  |");
    }
}
