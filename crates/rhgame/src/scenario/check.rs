//! The checks of a scenario that involve several keys (the network itself,
//! paper Sec. 2, is built and checked in `network.rs`, and the graph
//! families accepted by `graph.kind` are listed in `schema.rs`): the
//! initial states, the energy ever available (Sec. 2.2) and 1 <= T <= h
//! (Sec. 2.1); a player's true type and what private types are not covered
//! with (docs/MODEL.md, "Incomplete information"); and the paper's
//! assumptions that only earn a warning.

use super::checker::{Checker, Res};
use super::read::Values;
use super::schema::MAX_TIE_TOLERANCE;
use super::types::item_place;
use crate::energy::Energy;
use crate::game::{AttackerParams, DefenderParams};
use crate::input::nearest;
use crate::solver::SolverKind;
use crate::text::count;

/// True when kappa + rho * steps is an [`Energy`].
fn fits(kappa: Energy, rho: Energy, steps: usize) -> bool {
    u64::try_from(steps).ok().and_then(|k| rho.checked_mul(k)).and_then(|total| total.checked_add(kappa)).is_some()
}

impl Checker<'_> {
    pub(crate) fn check_states(&self, v: &Values) -> Res<()> {
        let n = v.count("graph.n").ok_or_else(|| self.missing("graph.n"))?;
        let x = v.reals("initial.x").ok_or_else(|| self.missing("initial.x"))?;
        if x.len() != n {
            // n is given, or follows from a grid or a graph file.
            let n_is = if v.given("graph.n") {
                format!("`graph.n` = {n}")
            } else {
                format!("the network has {}", count(n, "agent"))
            };
            let message =
                format!("`initial.x` has {} but {n_is}; give one initial state per agent", count(x.len(), "state"));
            return Err(self.fail("initial.x", v.span("initial.x"), &message));
        }
        Ok(())
    }

    /// The energy ever available, kappa + rho K, must fit in an [`Energy`].
    pub(crate) fn check_budget(&self, v: &Values, player: &str) -> Res<()> {
        let steps = v.count("game.steps").ok_or_else(|| self.missing("game.steps"))?;
        let energy = |name: &str| {
            let key = format!("{player}.{name}");
            v.energy(&key).ok_or_else(|| self.missing(&key))
        };
        let (kappa, rho) = (energy("kappa")?, energy("rho")?);
        if !fits(kappa, rho, steps) {
            let dotted = format!("{player}.rho");
            let message = format!(
                "`{dotted}` = {rho} is too large for `game.steps` = {steps}: the energy ever available, \
                 kappa + rho * steps, exceeds the supported range; use smaller energies or fewer steps"
            );
            return Err(self.fail(&dotted, v.span(&dotted), &message));
        }
        Ok(())
    }

    /// A player's types against its other keys: `player.type` names one of
    /// `player.types` (and is given only with them), and each type's energy
    /// ever available fits in an [`Energy`].
    pub(crate) fn check_types(&self, v: &Values, player: &str) -> Res<()> {
        let (types_key, truth_key) = (format!("{player}.types"), format!("{player}.type"));
        let types = v.types(&types_key);
        if let Some(name) = v.text(&truth_key) {
            let Some(types) = types else {
                let message = format!(
                    "`{truth_key}` = \"{name}\" names the {player}'s true type, but the {player} has no \
                     `{types_key}`; list its types in [[{types_key}]] sections, or drop `{truth_key}`"
                );
                return Err(self.fail(&truth_key, v.span(&truth_key), &message));
            };
            if !types.iter().any(|t| t.name == name) {
                let names: Vec<String> = types.iter().map(|t| format!("\"{}\"", t.name)).collect();
                let hint = nearest(name, types.iter().map(|t| t.name.as_str()))
                    .map(|n| format!("; did you mean \"{n}\"?"))
                    .unwrap_or_default();
                let message = format!(
                    "`{truth_key}` = \"{name}\" is not one of the types of `{types_key}`, which are {}{hint}",
                    names.join(", ")
                );
                return Err(self.fail(&truth_key, v.span(&truth_key), &message));
            }
        }
        let Some(types) = types else { return Ok(()) };
        let steps = v.count("game.steps").ok_or_else(|| self.missing("game.steps"))?;
        let energy = |name: &str| {
            let key = format!("{player}.{name}");
            v.energy(&key).ok_or_else(|| self.missing(&key))
        };
        let (kappa, rho) = (energy("kappa")?, energy("rho")?);
        for (i, t) in types.iter().enumerate() {
            let (kappa, rho) = (t.energy("kappa", kappa), t.energy("rho", rho));
            if !fits(kappa, rho, steps) {
                let message = format!(
                    "{} has kappa = {kappa} and rho = {rho}, too large for `game.steps` = {steps}: the energy ever \
                     available, kappa + rho * steps, exceeds the supported range; use smaller energies or fewer steps",
                    item_place(&types_key, i, Some(&t.name))
                );
                return Err(self.fail(&types_key, v.items(&types_key).get(i), &message));
            }
        }
        Ok(())
    }

    /// A player's own clock: 1 <= T_i <= h_i (each defaults to the game's).
    pub(crate) fn check_clock(&self, v: &Values, player: &str) -> Res<()> {
        let (h_key, t_key) = (format!("{player}.horizon"), format!("{player}.period"));
        let h = v.count(&h_key).ok_or_else(|| self.missing(&h_key))?;
        let t = v.count(&t_key).ok_or_else(|| self.missing(&t_key))?;
        if t > h && (v.given(&h_key) || v.given(&t_key)) {
            let (key, other) = if v.given(&t_key) { (&t_key, &h_key) } else { (&h_key, &t_key) };
            let message = format!(
                "`{t_key}` must satisfy 1 <= T <= h with `{h_key}` (here T = {t}, h = {h}); lower `{t_key}` or raise \
                 `{h_key}`{}",
                if v.given(other) { String::new() } else { format!(" (`{other}` is the game's)") }
            );
            return Err(self.fail(key, v.span(key), &message));
        }
        Ok(())
    }

    /// The `[model]` keys' own ranges.
    pub(crate) fn check_model(&self, v: &Values) -> Res<()> {
        let tol = v.real("model.tie_tolerance").ok_or_else(|| self.missing("model.tie_tolerance"))?;
        if tol > MAX_TIE_TOLERANCE {
            let message = format!(
                "`model.tie_tolerance` must be at most {MAX_TIE_TOLERANCE} (a relative tolerance; 0 means exact \
                 equality), found {tol}"
            );
            return Err(self.fail("model.tie_tolerance", v.span("model.tie_tolerance"), &message));
        }
        Ok(())
    }

    pub(crate) fn check_period(&self, v: &Values) -> Res<()> {
        let h = v.count("game.horizon").ok_or_else(|| self.missing("game.horizon"))?;
        let t = v.count("game.period").ok_or_else(|| self.missing("game.period"))?;
        if t > h {
            let message = format!(
                "`game.period` T must satisfy 1 <= T <= h (here T = {t}, h = {h}); lower `game.period` or raise `game.horizon`"
            );
            return Err(self.fail("game.period", v.span("game.period"), &message));
        }
        Ok(())
    }
}

/// What private types are not covered with (docs/MODEL.md, "Incomplete
/// information"): general-sum utilities, non-uniform horizons or periods,
/// and solvers other than `exact`. For a scenario whose types are those of
/// `types_key` (`attacker.types`), the key to name and the message of the
/// first of them it has.
pub(crate) fn types_refusal(
    types_key: &str,
    general_sum: bool,
    uniform: bool,
    solver: SolverKind,
) -> Option<(String, String)> {
    let not_covered = |what: &str, keys: &str| {
        let message = format!(
            "private types (`{types_key}`) are not covered with {what} (the per-player {keys} keys); drop those \
             keys or the types"
        );
        Some((types_key.to_string(), message))
    };
    if general_sum {
        return not_covered("general-sum utilities", "`a`, `b` and `cost_weight`");
    }
    if !uniform {
        return not_covered("non-uniform horizons or periods", "`horizon` and `period`");
    }
    if solver != SolverKind::Exact {
        let message = format!(
            "private types (`{types_key}`) are not covered with `game.solver` = \"{}\"; use solver = \"exact\"",
            solver.as_str()
        );
        return Some(("game.solver".to_string(), message));
    }
    None
}

/// The paper's assumptions that the parameters break, and settings that
/// make part of the run meaningless (not errors).
pub(crate) fn warnings(attacker: &AttackerParams, defender: &DefenderParams, v: &Values) -> Vec<String> {
    let mut out = Vec::new();
    if attacker.beta_strong <= attacker.beta {
        out.push(format!(
            "attacker.beta_strong = {} is not greater than attacker.beta = {}; the paper assumes \
             beta_strong > beta (a strong attack costs more than a normal one)",
            attacker.beta_strong, attacker.beta
        ));
    }
    if attacker.kappa < attacker.rho {
        out.push(format!(
            "attacker.kappa = {} is less than attacker.rho = {}; the paper assumes kappa >= rho",
            attacker.kappa, attacker.rho
        ));
    }
    if defender.kappa < defender.rho {
        out.push(format!(
            "defender.kappa = {} is less than defender.rho = {}; the paper assumes kappa >= rho",
            defender.kappa, defender.rho
        ));
    }
    if let (Some(window), Some(steps)) = (v.count("game.cluster_window"), v.count("game.steps")) {
        if v.given("game.cluster_window") && window > steps {
            out.push(format!(
                "game.cluster_window = {window} is more than game.steps = {steps}; the window covers the whole run"
            ));
        }
    }
    if v.real("game.a") == Some(0.0) && v.real("game.b") == Some(0.0) {
        out.push(
            "game.a = 0 and game.b = 0; every utility is zero, so only the tie-break decides the moves".to_string(),
        );
    }
    out
}
