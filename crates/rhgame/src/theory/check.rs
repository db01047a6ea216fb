//! The paper's predictions beside what one simulated run did
//! (`rhgame analyze --check`).
//!
//! Each [`Item`] pairs what a result of Secs. 5-6 predicts for the scenario
//! with what [`crate::rolling::simulate`] observed. Results about infinite
//! time (the necessary and sufficient conditions for consensus, the cluster
//! bounds) are judged on the end of a finite run: the link clusters of the
//! last W steps (docs/MODEL.md), also reported by state; results about every
//! step (lem1, lem1b, lem2) are judged on every step played. A result that
//! does not apply to the scenario's game (its hypotheses fail, or the game
//! form or reading breaks its proof) is listed as not checked, with the
//! reason, and never counts as contradicted.

use crate::bits::Bits as _;
use std::fmt::Write as _;

use super::analysis::{Analysis, Kind};
pub use super::item::Item;
use super::lemma::Lemma;
use crate::graph::EdgeSet;
use crate::rolling::{Run, StepRecord};
use crate::scenario::Scenario;
use crate::text::{count, plural};

/// What a run shows, as the checks read it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Observed {
    /// Link clusters (last W steps).
    pub by_links: usize,
    /// State clusters.
    pub by_state: usize,
    /// Consensus as docs/MODEL.md defines it: one link cluster.
    pub consensus: bool,
    /// The longest run of consecutive steps with a normal attack and no
    /// recovery, and the step it starts at.
    pub longest_without_recovery: (usize, usize),
}

impl Observed {
    /// Reads a run.
    #[must_use]
    pub fn of(run: &Run) -> Self {
        let mut best = (0, 0);
        let mut current = 0;
        for s in &run.steps {
            if !s.actions.normal.is_empty() && s.actions.recovered.is_empty() {
                current += 1;
                if current > best.0 {
                    best = (current, s.k + 1 - current);
                }
            } else {
                current = 0;
            }
        }
        Observed {
            by_links: run.clusters.by_links.len(),
            by_state: run.clusters.by_state.len(),
            consensus: run.clusters.consensus(),
            longest_without_recovery: best,
        }
    }

    fn clusters_text(&self) -> String {
        format!("{} by links, {} by state", count(self.by_links, "cluster"), self.by_state)
    }

    /// The run in words: its length, window and clusters.
    #[must_use]
    pub fn summary(&self, steps: usize, window: usize) -> String {
        format!(
            "K = {}; clusters: {} by links (last {}), {} by state; consensus: {}",
            count(steps, "step"),
            self.by_links,
            count(window.min(steps), "step"),
            self.by_state,
            if self.consensus { "yes" } else { "no" }
        )
    }
}

/// Fills `analysis.observed` and `analysis.check` from `run`, a run of
/// `scenario`.
pub fn attach(analysis: &mut Analysis, scenario: &Scenario, run: &Run) {
    analysis.observed = Some(Observed::of(run).summary(run.steps.len(), scenario.cluster_window));
    analysis.check = check(analysis, scenario, run);
}

/// The predictions of `analysis` beside `run`, a run of `scenario`: one item
/// per result that predicts something here.
#[must_use]
pub fn check(analysis: &Analysis, scenario: &Scenario, run: &Run) -> Vec<Item> {
    let obs = Observed::of(run);
    let window = scenario.cluster_window;
    let clusters = obs.clusters_text();
    let ri = &analysis.recovery_interval;
    let settle_note = match ri.steps {
        Some(l) if ri.applies && u64::try_from(window).unwrap_or(u64::MAX) < l => Some(format!(
            "the window W = {window} is shorter than lem2's interval {l}: the link clusters may not show the limit"
        )),
        _ => None,
    };
    let limit = |label: Lemma, prediction: String, agrees: Option<bool>| Item {
        label,
        prediction,
        observed: clusters.clone(),
        agrees,
        at_infinity: true,
        note: settle_note.clone(),
        not_checked: None,
    };
    let mut out = Vec::new();
    for c in &analysis.conditions {
        if !c.applies {
            out.push(Item::not_applicable(c.label, &c.reason, c.kind != Kind::Threshold));
            continue;
        }
        let holds = c.holds == Some(true);
        match c.label {
            Lemma::Lem3_4 | Lemma::Lem3 if !holds => {
                out.push(limit(c.label, "consensus (the necessary condition fails)".into(), Some(obs.consensus)));
            }
            Lemma::Lem3_5 if holds => {
                let n = analysis.n;
                out.push(limit(c.label, format!("n = {}", count(n, "cluster")), Some(obs.by_links == n)));
            }
            Lemma::Lem3_2 if holds => {
                out.push(limit(c.label, "no consensus".into(), Some(!obs.consensus)));
            }
            Lemma::Lem1 if holds => out.push(lem1_item(scenario, run)),
            Lemma::Lem1b if holds => out.push(lem1b_item(scenario, run)),
            _ => {}
        }
    }
    let cb = &analysis.cluster_bound;
    if cb.applies {
        out.push(limit(cb.label, format!("at most {}", count(cb.bound, "cluster")), Some(obs.by_links <= cb.bound)));
        if let Some(c) = cb.complete_graph_bound {
            out.push(limit(Lemma::Lem6, format!("at most {}", count(c, "cluster")), Some(obs.by_links <= c)));
        }
    } else {
        out.push(Item::not_applicable(cb.label, &cb.reason, true));
        if cb.complete_graph_bound.is_some() {
            out.push(Item::not_applicable(Lemma::Lem6, &cb.reason, true));
        }
    }
    if !ri.applies {
        out.push(Item::not_applicable(ri.label, &ri.reason, false));
        return out;
    }
    let (stretch, start) = obs.longest_without_recovery;
    let observed = if stretch == 0 {
        "no step with a normal attack left unrecovered".to_string()
    } else {
        format!("a longest stretch of {} without one (k = {start}..{})", count(stretch, "step"), start + stretch - 1)
    };
    let (prediction, agrees) = match analysis.recovery_interval.steps {
        Some(l) => (
            format!("a recovery or no normal attack at least once every {}", count(l, "step")),
            Some(u64::try_from(stretch).unwrap_or(u64::MAX) < l),
        ),
        None => ("nothing (no bound when rho_D = 0)".to_string(), None),
    };
    out.push(Item {
        label: Lemma::Lem2,
        prediction,
        observed,
        agrees,
        at_infinity: false,
        note: None,
        not_checked: None,
    });
    out
}

/// "all m edges", or "the edge" when there is one.
fn all_edges(m: usize) -> String {
    if m == 1 { "the edge".to_string() } else { format!("all {m} edges") }
}

/// "k = 0" or "k = 0..n-1" for the first `n >= 1` steps.
fn steps_text(n: usize) -> String {
    if n <= 1 { "k = 0".to_string() } else { format!("k = 0..{}", n - 1) }
}

/// The steps of the defender's game 1 that were played: k = 0..min(T_D, K)
/// (T_D = T in the uniform game, the only one where lem1 applies).
fn first_game(scenario: &Scenario, run: &Run) -> usize {
    scenario.timing.defender.period.min(run.steps.len())
}

fn lem1_item(scenario: &Scenario, run: &Run) -> Item {
    let played = &run.steps[..first_game(scenario, run)];
    let attacked: u32 = played.iter().map(|s| s.actions.normal.count()).sum();
    let recovered: u32 = played.iter().map(|s| s.actions.recovered.count()).sum();
    Item {
        label: Lemma::Lem1,
        prediction: format!(
            "the defender recovers every normally attacked edge at {} (game 1)",
            steps_text(played.len())
        ),
        observed: format!("{recovered} of {attacked} normally attacked {} recovered", plural(attacked, "edge-step")),
        agrees: Some(played.iter().all(|s| s.actions.recovered == s.actions.normal)),
        at_infinity: false,
        note: None,
        not_checked: None,
    }
}

fn lem1b_item(scenario: &Scenario, run: &Run) -> Item {
    let model = &scenario.model;
    let all: EdgeSet = model.graph.all_edges();
    let per_step = model.attacker.beta_strong.saturating_mul(u64::try_from(model.m()).unwrap_or(u64::MAX));
    let by_rho = model.attacker.rho >= per_step;
    let (steps, prediction): (Vec<&StepRecord>, String) = if by_rho {
        (
            run.steps.iter().filter(|s| s.attacker_energy >= per_step).collect(),
            format!(
                "the attacker removes {} at every step it can afford to strongly attack them",
                all_edges(model.m())
            ),
        )
    } else {
        let played = scenario.timing.attacker.period.min(run.steps.len());
        (
            run.steps[..played].iter().collect(),
            format!(
                "the attacker removes (strongly attacks) {} at {} (game 1)",
                all_edges(model.m()),
                steps_text(played)
            ),
        )
    };
    // A normal attack that the defender cannot or does not recover removes
    // the edge as a strong one does: the same outcome, an equally good move,
    // which the tie-break of docs/MODEL.md (fewest costs first among equals)
    // may pick.
    let removed = steps.iter().filter(|s| s.actions.removed() == all).count();
    let strong = steps.iter().filter(|s| s.actions.strong == all).count();
    let mut observed =
        format!("every edge removed at {removed} of {} such {}", steps.len(), plural(steps.len(), "step"));
    if strong < removed {
        let _ = write!(
            observed,
            " ({} of them by normal attacks left unrecovered, a tie with strong attacks)",
            removed - strong
        );
    }
    Item {
        label: Lemma::Lem1b,
        prediction,
        observed,
        agrees: Some(removed == steps.len()),
        at_infinity: false,
        note: None,
        not_checked: None,
    }
}
