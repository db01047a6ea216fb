//! The solvers a scenario can name (paper Sec. 4's equilibrium, found in
//! several ways), in one table.
//!
//! Each solver's file declares what it is in a [`SolverInfo`]: its name and
//! a one-line description, the game forms it does not handle ([`Limits`]),
//! the scenario settings it reads ([`Setting`]), when its preflight runs
//! ([`Preflight`]) and how to build it. [`SOLVERS`] lists the declarations
//! and [`SolverKind`] is built from the same list, so that a new solver is
//! its file, its `mod` line and one entry below. Everything that names the
//! solvers asks this table: parsing a name, the names an error lists, the
//! `game.solver` key's description, the command line's `--solver` help,
//! the scenario check of what a solver handles, and what the summary
//! reports of a run's solver.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::solver::solve::{Feature, Solver, SolverInfo};

/// Builds [`SolverKind`] and [`SOLVERS`] from one list: a kind per
/// declaration, in the same order.
macro_rules! registry {
    ($($(#[$doc:meta])* $kind:ident => $info:path,)*) => {
        /// Which solver a scenario asks for: one kind per entry of
        /// [`SOLVERS`], in its order; the first is the default.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum SolverKind {
            $($(#[$doc])* $kind,)*
        }

        /// Every solver, in the order messages list their names.
        pub const SOLVERS: &[SolverInfo] = &[$($info,)*];

        impl SolverKind {
            /// Every kind, in the order of [`SOLVERS`].
            pub const ALL: &'static [SolverKind] = &[$(SolverKind::$kind,)*];
        }
    };
}

registry! {
    /// The fast exact search (same equilibrium as brute force).
    Exact => super::exact::INFO,
    /// Exhaustive enumeration, the reference.
    Brute => super::brute::INFO,
    /// Restricted play with a certified bracket on each game's value, for
    /// networks the exact search cannot finish.
    Bounded => super::bounded::INFO,
}

impl SolverKind {
    /// The default solver, the first of [`SOLVERS`].
    pub const DEFAULT: SolverKind = SolverKind::ALL[0];

    /// Its declaration.
    #[must_use]
    pub const fn info(self) -> &'static SolverInfo {
        &SOLVERS[self as usize]
    }

    /// The name used in scenario files and on the command line.
    #[must_use]
    pub const fn as_str(self) -> &'static str {
        self.info().name
    }

    /// A solver of this kind.
    #[must_use]
    pub fn build(self) -> Box<dyn Solver> {
        (self.info().make)()
    }
}

impl Default for SolverKind {
    fn default() -> Self {
        SolverKind::DEFAULT
    }
}

impl fmt::Display for SolverKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for SolverKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        SolverKind::ALL.iter().copied().find(|k| k.as_str() == s).ok_or_else(|| {
            let names: Vec<String> = SOLVERS.iter().map(|i| format!("\"{}\"", i.name)).collect();
            let listed = match names.split_last() {
                Some((last, init)) if !init.is_empty() => format!("{} or {last}", init.join(", ")),
                _ => names.concat(),
            };
            format!("unknown solver \"{s}\"; expected {listed}")
        })
    }
}

impl Serialize for SolverKind {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.as_str())
    }
}

impl<'de> Deserialize<'de> for SolverKind {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let name = String::deserialize(deserializer)?;
        name.parse().map_err(serde::de::Error::custom)
    }
}

impl SolverInfo {
    /// The scenario check's message for a scenario with `feature`, naming
    /// the first registered solver that handles it.
    #[must_use]
    pub fn refusal(&self, feature: Feature) -> String {
        let instead = SOLVERS.iter().find(|s| !s.limits.refuses.contains(&feature)).map_or("exact", |s| s.name);
        format!(
            "`game.solver` = \"{}\" {}, and this scenario has {}; use solver = \"{instead}\"",
            self.name,
            self.limits.scope,
            feature.keys()
        )
    }
}

/// The declaration of the solver named `name`.
#[must_use]
pub fn find(name: &str) -> Option<&'static SolverInfo> {
    SOLVERS.iter().find(|s| s.name == name)
}

/// The `(name, kind)` choices of the `game.solver` key.
pub(crate) const fn choices<const N: usize>() -> [(&'static str, SolverKind); N] {
    let mut out = [("", SolverKind::DEFAULT); N];
    let mut i = 0;
    while i < N {
        out[i] = (SolverKind::ALL[i].as_str(), SolverKind::ALL[i]);
        i += 1;
    }
    out
}

/// The `game.solver` key's description: every name, with its note.
pub(crate) const KEY_TEXT: &str = text(&KEY_BYTES);
const KEY_BYTES: [u8; measure(true)] = bytes(true);

/// The names joined by `|`, as the command line's `--solver` shows its
/// value (`exact|brute|bounded`).
pub const NAMES: &str = text(&NAMES_BYTES);
const NAMES_BYTES: [u8; measure(false)] = bytes(false);

/// Writes the names into `out` as far as it reaches and returns the length
/// of the whole text: `key`, the `game.solver` key's description; else the
/// names joined by `|`.
const fn list(out: &mut [u8], key: bool) -> usize {
    let mut at = if key { put(out, 0, "the equilibrium solver: ") } else { 0 };
    let mut i = 0;
    while i < SOLVERS.len() {
        let info = &SOLVERS[i];
        if i > 0 {
            at = put(
                out,
                at,
                if !key {
                    "|"
                } else if i + 1 == SOLVERS.len() {
                    " or "
                } else {
                    ", "
                },
            );
        }
        if key {
            at = put(out, at, "\"");
            at = put(out, at, info.name);
            at = put(out, at, "\"");
            if !info.note.is_empty() {
                at = put(out, at, " (");
                at = put(out, at, info.note);
                at = put(out, at, ")");
            }
        } else {
            at = put(out, at, info.name);
        }
        i += 1;
    }
    at
}

/// Writes `s` into `out` from `at`, as far as it reaches; returns its end.
const fn put(out: &mut [u8], at: usize, s: &str) -> usize {
    let s = s.as_bytes();
    let mut i = 0;
    while i < s.len() {
        if at + i < out.len() {
            out[at + i] = s[i];
        }
        i += 1;
    }
    at + s.len()
}

/// The length of [`list`]'s text.
const fn measure(key: bool) -> usize {
    list(&mut [], key)
}

/// [`list`]'s text, `N` bytes long.
const fn bytes<const N: usize>(key: bool) -> [u8; N] {
    let mut out = [0; N];
    list(&mut out, key);
    out
}

/// `bytes` as text.
const fn text(bytes: &'static [u8]) -> &'static str {
    match std::str::from_utf8(bytes) {
        Ok(s) => s,
        Err(_) => panic!("the solvers' names and notes are text"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::solve::GameForm;

    #[test]
    fn the_lists_name_every_solver_in_order() {
        assert_eq!(NAMES, "exact|brute|bounded");
        assert_eq!(
            KEY_TEXT,
            "the equilibrium solver: \"exact\", \"brute\" (the reference) or \"bounded\" (the attacker \
             restricted to candidate edges, with a certified bracket on each game's value)"
        );
        assert_eq!(
            "x".parse::<SolverKind>().unwrap_err(),
            "unknown solver \"x\"; expected \"exact\", \"brute\" or \"bounded\""
        );
        for (i, &kind) in SolverKind::ALL.iter().enumerate() {
            assert_eq!(kind.info().name, SOLVERS[i].name);
            assert_eq!(kind.as_str().parse::<SolverKind>(), Ok(kind));
            assert_eq!(kind.build().name(), kind.as_str());
            assert_eq!(find(kind.as_str()).map(|i| i.name), Some(kind.as_str()));
            assert!(!kind.info().description.is_empty());
            assert_eq!(kind.info().limits.refuses.is_empty(), kind.info().limits.scope.is_empty());
        }
        assert_eq!(SolverKind::default(), SolverKind::Exact);
        assert_eq!(find("x").map(|i| i.name), None);
    }

    #[test]
    fn a_refusal_names_the_first_feature_refused() {
        let bounded = SolverKind::Bounded.info();
        let form = |uniform, zero_sum| GameForm { uniform, zero_sum };
        assert_eq!(bounded.refused(form(true, true)), None);
        assert_eq!(bounded.refused(form(false, false)), Some(Feature::NonUniform));
        assert_eq!(bounded.refused(form(true, false)), Some(Feature::GeneralSum));
        for kind in [SolverKind::Exact, SolverKind::Brute] {
            assert_eq!(kind.info().refused(form(false, false)), None);
        }
        assert_eq!(
            bounded.unsupported(Feature::GeneralSum).to_string(),
            "the bounded solver does not handle general-sum games; use solver = \"exact\""
        );
    }
}
