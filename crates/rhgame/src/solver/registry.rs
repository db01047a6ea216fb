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

use crate::game::Model;
use crate::solver::{SolveError, Solver};

/// A feature of a game that a solver may not handle (docs/MODEL.md,
/// "Game forms" and "General-sum utilities").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Feature {
    /// Per-player horizons or periods: the non-uniform game form.
    NonUniform,
    /// Per-player utilities: a general-sum game.
    GeneralSum,
}

impl Feature {
    /// Every feature, in the order a refusal looks for them.
    pub const ALL: [Feature; 2] = [Feature::NonUniform, Feature::GeneralSum];

    /// What a [`SolveError::Unsupported`] calls it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Feature::NonUniform => "non-uniform horizons or periods",
            Feature::GeneralSum => "general-sum games",
        }
    }

    /// What the scenario check calls it: the feature and the keys that give
    /// it.
    #[must_use]
    pub fn keys(self) -> &'static str {
        match self {
            Feature::NonUniform => "non-uniform horizons or periods (the per-player `horizon` and `period` keys)",
            Feature::GeneralSum => "general-sum utilities (the per-player `a`, `b` and `cost_weight` keys)",
        }
    }
}

/// The form of a game to solve: which [`Feature`]s it has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GameForm {
    /// Both players on one clock (docs/MODEL.md, "Game forms").
    pub uniform: bool,
    /// The defender's utility is minus the attacker's.
    pub zero_sum: bool,
}

impl GameForm {
    /// The form of `model`'s games, played on one clock (`uniform`) or not.
    #[must_use]
    pub fn of(model: &Model, uniform: bool) -> Self {
        GameForm { uniform, zero_sum: model.is_zero_sum() }
    }

    /// True when games of this form have `feature`.
    #[must_use]
    pub fn has(self, feature: Feature) -> bool {
        match feature {
            Feature::NonUniform => !self.uniform,
            Feature::GeneralSum => !self.zero_sum,
        }
    }
}

/// What a solver does not handle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// The game features it refuses.
    pub refuses: &'static [Feature],
    /// What it handles, as the scenario check's refusal words it after
    /// `` `game.solver` = "NAME" `` (empty when it refuses nothing).
    pub scope: &'static str,
}

impl Limits {
    /// A solver that handles every game.
    pub const NONE: Limits = Limits { refuses: &[], scope: "" };
}

/// A scenario setting that only some solvers read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Setting {
    /// `game.candidates`: how many edges the attacker may jam.
    Candidates,
}

/// When the driver of a run checks a game's budgets before solving it
/// ([`Solver::preflight`], called by [`check_game`](super::check_game)).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preflight {
    /// Before the run's first game only (an estimate that costs searches).
    FirstGame,
    /// Before every game (an estimate cheap enough to repeat).
    EachGame,
}

/// What a solver declares about itself.
#[derive(Clone, Copy, Debug)]
pub struct SolverInfo {
    /// Its name in scenario files and on the command line.
    pub name: &'static str,
    /// What it is, in one line.
    pub description: &'static str,
    /// What the `game.solver` key's description says of it, in
    /// parentheses after its name (empty: nothing).
    pub note: &'static str,
    /// The game forms it does not handle.
    pub limits: Limits,
    /// The settings it reads besides the ones every solver reads (and the
    /// summary reports with it).
    pub reads: &'static [Setting],
    /// When its preflight runs.
    pub preflight: Preflight,
    /// What a message advises once it used up its node budget.
    pub node_advice: &'static str,
    /// A solver of this kind.
    pub make: fn() -> Box<dyn Solver>,
}

impl SolverInfo {
    /// The first feature of `form` this solver refuses, if any.
    #[must_use]
    pub fn refused(&self, form: GameForm) -> Option<Feature> {
        Feature::ALL.into_iter().find(|&f| form.has(f) && self.limits.refuses.contains(&f))
    }

    /// The solve error for a game with `feature`.
    #[must_use]
    pub fn unsupported(&self, feature: Feature) -> SolveError {
        SolveError::Unsupported { solver: self.name, what: feature.name() }
    }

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

    /// True when it reads `setting`.
    #[must_use]
    pub fn reads(&self, setting: Setting) -> bool {
        self.reads.contains(&setting)
    }
}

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
