//! The paper's results for one scenario, with its numbers filled in
//! (Secs. 5-6; docs/MODEL.md, "Theory"): the necessary conditions lem3.4 and lem3,
//! the sufficient conditions lem3.5 and lem3.2, the energy thresholds lem1
//! and lem1b of the first game, the recovery interval lem2, and the cluster
//! bounds lem5.5 and lem6.
//!
//! Every ratio, floor and ceiling is computed exactly on the fixed-point
//! energies ([`Energy::raw`]): a >= k b is decided as floor(a / b) >= k in
//! integers, never in floating point, so kappa = rho = beta_strong sits
//! exactly on its threshold.
//!
//! Each result also says whether it applies to the scenario's game form and
//! reading, and why (`theory/scope.rs`); where it carries over with other
//! numbers (the energy at step 0 under `supply = "before_step"`, a player's
//! own horizon and period, a first game cut at K), those are the numbers
//! filled in.

use std::fmt::Write as _;

use serde::{Deserialize, Serialize};

use super::connectivity::edge_connectivity;
use super::error::TheoryError;
use super::item::Item;
use super::lemma::Lemma;
use super::scope::{Form, NOT_ESTABLISHED, Verdict};
use super::theta::{Theta, theta};
use crate::energy::Energy;
use crate::game::Timing;
use crate::scenario::Scenario;
use crate::text::count;

/// What kind of statement a condition is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    /// Necessary for consensus not to happen.
    Necessary,
    /// Sufficient for consensus not to happen.
    Sufficient,
    /// An energy level above which a player acts on all edges.
    Threshold,
}

/// One result of the paper with the scenario's numbers filled in.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Condition {
    /// The result's `\label` in the paper (`lem3.4`).
    pub label: Lemma,
    /// Necessary, sufficient or an energy threshold.
    pub kind: Kind,
    /// Whether the result applies here: its hypotheses (b = 0, h = 1, a
    /// complete graph) hold and the scenario's game form and reading keep
    /// the assumptions of its proof.
    pub applies: bool,
    /// Why it applies, or which hypothesis or assumption fails (the result
    /// is then not established here, which is not to say it is false).
    pub reason: String,
    /// The inequality with the numbers filled in.
    pub inequality: String,
    /// Whether the inequality holds (`None` when the result does not apply).
    pub holds: Option<bool>,
    /// What the result says, and what follows here.
    pub implies: String,
}

/// The bound on the clusters at infinite time (lem5.5, lem6).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClusterBound {
    /// `lem5.5`.
    pub label: Lemma,
    /// Whether lem5.5 (and lem6) apply: b = 0 and the assumptions of the
    /// proof hold for this game.
    pub applies: bool,
    /// Why it applies, or what fails.
    pub reason: String,
    /// floor(rho_A / beta_strong): the edges the attacker can strongly
    /// attack at every step.
    pub index: usize,
    /// Theta at that index (1 when it is 0, n when it exceeds m).
    pub bound: usize,
    /// floor(rho_A / beta_strong) + 1, the bound without knowing G.
    pub graph_free_bound: usize,
    /// lem6's closed form, on a complete graph (equal to `bound`).
    pub complete_graph_bound: Option<usize>,
    /// The bound in words.
    pub text: String,
    /// How it is computed, with the numbers filled in.
    pub formula: String,
}

/// lem2's interval: a recovery, or no normal attack, at least once every
/// `steps` steps.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RecoveryInterval {
    /// `lem2`.
    pub label: Lemma,
    /// Whether lem2 applies to this game.
    pub applies: bool,
    /// Why it applies, or what fails.
    pub reason: String,
    /// ceil((h m beta_D - rho_D) / (rho_D T) + 1), with the defender's own
    /// h_D and T_D under non-uniform timing; `None` when rho_D = 0. For
    /// reference only when `applies` is false.
    pub steps: Option<u64>,
    /// The formula with the numbers filled in.
    pub formula: String,
    /// The claim in words.
    pub text: String,
}

/// Everything `rhgame analyze` reports about a scenario.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Analysis {
    /// The scenario file as given.
    pub scenario: String,
    /// Agents n.
    pub n: usize,
    /// Edges m.
    pub m: usize,
    /// Horizon h (the longer of h_A and h_D under non-uniform timing).
    pub horizon: usize,
    /// Game period T (`game.period`).
    pub period: usize,
    /// Each player's horizon and period.
    pub timing: Timing,
    /// Utility weight a (the attacker's a_A).
    pub a: f64,
    /// Utility weight b (the attacker's b_A).
    pub b: f64,
    /// Whether the game is zero-sum (U^D = -U^A).
    pub zero_sum: bool,
    /// How the game departs from the paper's (the readings of docs/MODEL.md
    /// "Model variants" and its "Game forms"), one entry each; empty for
    /// the paper's game.
    pub variants: Vec<String>,
    /// Whether G is complete.
    pub complete_graph: bool,
    /// lambda, the edge connectivity of G.
    pub lambda: usize,
    /// Theta_j for j = 1..m (entry j - 1).
    pub theta: Vec<usize>,
    /// c(G), the agent-group index of G itself under `model.index` (0 for
    /// the connected G, except under `index = "connectivity"`: lambda).
    pub group_index: i64,
    /// lem3.4, lem3, lem3.5, lem3.2, lem1, lem1b.
    pub conditions: Vec<Condition>,
    /// lem5.5 (and lem6 on complete graphs).
    pub cluster_bound: ClusterBound,
    /// lem2.
    pub recovery_interval: RecoveryInterval,
    /// Search nodes spent on Theta.
    pub theta_nodes: u64,
    /// The scenario's warnings (paper assumptions not met).
    pub warnings: Vec<String>,
    /// What the simulated run showed, in words (`analyze --check`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub observed: Option<String>,
    /// Predictions beside what the simulated run did (`analyze --check`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub check: Vec<Item>,
}

// ---------------------------------------------------------------------------
// Exact arithmetic on fixed-point energies.

/// floor(a / b) for b > 0.
fn floor_div(a: Energy, b: Energy) -> i128 {
    a.raw().div_euclid(b.raw().max(1))
}

/// floor(a / b) as a count (0 when negative, saturating).
fn floor_count(a: Energy, b: Energy) -> usize {
    usize::try_from(floor_div(a, b).max(0)).unwrap_or(usize::MAX)
}

/// a >= k b, exactly (b > 0, k an integer): floor(a / b) >= k.
fn at_least(a: Energy, k: u64, b: Energy) -> bool {
    floor_div(a, b) >= i128::from(k)
}

/// ceil(p / q) for q > 0.
fn ceil_div(p: i128, q: i128) -> i128 {
    -((-p).div_euclid(q))
}

/// a / b as an exact decimal when it has at most 6 decimals, else its first
/// 6 decimals followed by "...".
#[must_use]
pub fn ratio_text(a: Energy, b: Energy) -> String {
    let (num, den) = (a.raw(), b.raw().max(1));
    let int = num.div_euclid(den);
    let mut rem = num.rem_euclid(den);
    let mut digits = String::new();
    for _ in 0..6 {
        if rem == 0 {
            break;
        }
        rem *= 10;
        digits.push(char::from(b'0' + u8::try_from(rem / den).unwrap_or(0)));
        rem %= den;
    }
    match (digits.is_empty(), rem == 0) {
        (true, _) => int.to_string(),
        (false, true) => format!("{int}.{digits}"),
        (false, false) => format!("{int}.{digits}..."),
    }
}

fn u64_of(v: usize) -> u64 {
    u64::try_from(v).unwrap_or(u64::MAX)
}

/// k e exactly, or an overflow error naming `what`.
fn times(e: Energy, k: usize, what: &str) -> Result<Energy, TheoryError> {
    e.checked_mul(u64_of(k)).ok_or_else(|| TheoryError::Overflow(what.to_string()))
}

fn yes_no(holds: bool) -> &'static str {
    if holds { "holds" } else { "fails" }
}

// ---------------------------------------------------------------------------

impl Analysis {
    /// Analyses `scenario` (read from `file`), computing Theta within
    /// `theta_budget` search nodes.
    ///
    /// # Errors
    /// [`TheoryError::BudgetExceeded`] when Theta needs more nodes,
    /// [`TheoryError::Overflow`] when a threshold does not fit the exact
    /// arithmetic, [`TheoryError::Internal`] if lem6 and Theta disagree.
    pub fn new(file: &str, scenario: &Scenario, theta_budget: u64) -> Result<Self, TheoryError> {
        // With private types, the players are the true types.
        let true_game;
        let mut warnings = scenario.warnings.clone();
        let scenario = if scenario.types.declared() {
            let types = &scenario.types;
            let mut truths = Vec::new();
            if types.attacker.declared {
                truths.push(format!("attacker {}", types.attacker.types[types.attacker.truth].name));
            }
            if types.defender.declared {
                truths.push(format!("defender {}", types.defender.types[types.defender.truth].name));
            }
            warnings.push(format!(
                "private types: the conditions are computed for the true types ({}); the paper proves them under \
                 complete information, and a belief can change what the players do",
                truths.join(", ")
            ));
            true_game = Scenario { model: types.true_model(&scenario.model), ..scenario.clone() };
            &true_game
        } else {
            scenario
        };
        let model = &scenario.model;
        let graph = &model.graph;
        let (n, m) = (graph.n(), graph.m());
        let lambda = edge_connectivity(graph);
        let th = theta(graph, theta_budget)?;
        // Two independent computations: a single edge disconnects the
        // connected G (lambda = 1) exactly when Theta_1 >= 2.
        if m > 0 && (th.at(1) >= 2) != (lambda == 1) {
            return Err(TheoryError::Internal(format!("lambda = {lambda} but Theta_1 = {}", th.at(1))));
        }
        let complete = m == n * (n - 1) / 2;
        let p = Params::of(scenario, lambda, complete);
        let variants = p.form.variants();
        let mut conditions = vec![p.lem3_4(), p.lem3(), p.lem3_5(), p.lem3_2()];
        conditions.push(p.lem1()?);
        conditions.push(p.lem1b()?);
        let cluster_bound = p.cluster_bound(&th)?;
        let recovery_interval = p.lem2()?;
        Ok(Analysis {
            scenario: file.to_string(),
            n,
            m,
            horizon: model.horizon,
            period: scenario.period,
            timing: scenario.timing,
            a: model.a,
            b: model.b,
            zero_sum: model.is_zero_sum(),
            variants,
            complete_graph: complete,
            lambda,
            theta: th.values,
            group_index: model.group_index(graph.all_edges::<crate::bits::EdgeSet>()).0,
            conditions,
            cluster_bound,
            recovery_interval,
            theta_nodes: th.nodes,
            warnings,
            observed: None,
            check: Vec::new(),
        })
    }

    /// The condition of `lemma`, if any: a [`Lemma`] or its label
    /// (`"lem3.4"`).
    #[must_use]
    pub fn condition<L: Copy>(&self, lemma: L) -> Option<&Condition>
    where
        Lemma: PartialEq<L>,
    {
        self.conditions.iter().find(|c| c.label == lemma)
    }

    /// The analysis as pretty JSON, newline-terminated.
    #[must_use]
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).unwrap_or_default();
        s.push('\n');
        s
    }

    /// A one-screen text report.
    #[must_use]
    pub fn human(&self) -> String {
        const INDENT: &str = "           ";
        let mut out = String::new();
        let Timing { attacker, defender } = self.timing;
        let clocks = if self.timing.is_uniform() {
            format!("h = {}, T = {}", attacker.horizon, attacker.period)
        } else {
            format!(
                "h_A = {}, T_A = {}, h_D = {}, T_D = {}",
                attacker.horizon, attacker.period, defender.horizon, defender.period
            )
        };
        let _ = writeln!(
            out,
            "{}: n = {}, m = {}{}, {clocks}, a = {}, b = {}",
            self.scenario,
            count(self.n, "agent"),
            count(self.m, "edge"),
            if self.complete_graph { " (complete)" } else { "" },
            crate::text::float(self.a),
            crate::text::float(self.b)
        );
        if !self.variants.is_empty() {
            let _ = writeln!(out, "  beyond the paper's game: {}", self.variants.join("; "));
        }
        for w in &self.warnings {
            let _ = writeln!(out, "  warning: {w}");
        }
        let theta: Vec<String> = self.theta.iter().map(ToString::to_string).collect();
        let _ = writeln!(
            out,
            "  lambda = {} (edge connectivity), c(G) = {}{}",
            self.lambda,
            self.group_index,
            if self.group_index == 0 { " (G is connected)" } else { "" }
        );
        let _ = writeln!(
            out,
            "  Theta = [{}]   (Theta_j: most groups of G minus j edges, j = 1..{})",
            theta.join(", "),
            self.m
        );
        // Beyond the paper's game, say why each result still applies; for
        // one whose proof the game breaks, show its numbers for reference.
        let beyond = !self.variants.is_empty();
        let why = |out: &mut String, applies: bool, reason: &str| {
            if applies && beyond {
                let _ = writeln!(out, "{INDENT}applies here: {reason}");
            }
        };
        for c in &self.conditions {
            if let Some(h) = c.holds {
                let _ = writeln!(out, "  {:<8} {}: {}", c.label, c.inequality, yes_no(h));
                let _ = writeln!(out, "{INDENT}{}", c.implies);
            } else {
                let _ = writeln!(out, "  {:<8} {}", c.label, c.implies);
                if c.implies.starts_with(NOT_ESTABLISHED) {
                    let _ = writeln!(out, "{INDENT}for reference: {}", c.inequality);
                }
            }
            why(&mut out, c.applies, &c.reason);
        }
        let cb = &self.cluster_bound;
        let _ = writeln!(out, "  {:<8} {}", cb.label, cb.text);
        let _ = writeln!(out, "{INDENT}{}", cb.formula);
        why(&mut out, cb.applies, &cb.reason);
        let ri = &self.recovery_interval;
        let _ = writeln!(out, "  {:<8} {}", ri.label, ri.text);
        let _ = writeln!(out, "{INDENT}{}", ri.formula);
        why(&mut out, ri.applies, &ri.reason);
        if let Some(run) = &self.observed {
            let _ = writeln!(out, "  check: one run of {run}");
            for item in &self.check {
                let _ = writeln!(out, "    {item}");
            }
        }
        out
    }
}

/// The scenario's numbers as the conditions use them.
struct Params {
    n: usize,
    m: usize,
    lambda: usize,
    complete: bool,
    /// What the game form and reading keep of each proof.
    form: Form,
    /// The attacker's first game: its horizon (cut at K under
    /// `last_game = "cut"`), and whether it was cut.
    h_a1: (usize, bool),
    /// The defender's first game, likewise.
    h_d1: (usize, bool),
    /// The defender's h_D and T_D (the shared h and T when uniform).
    h_d: usize,
    t_d: usize,
    uniform: bool,
    /// The energies available at step 0.
    e_a0: Energy,
    e_d0: Energy,
    kappa_a: Energy,
    rho_a: Energy,
    beta: Energy,
    beta_s: Energy,
    kappa_d: Energy,
    rho_d: Energy,
    beta_d: Energy,
}

impl Params {
    fn of(scenario: &Scenario, lambda: usize, complete: bool) -> Self {
        let model = &scenario.model;
        let form = Form::of(scenario, complete);
        let start = form.initial_energies();
        let first = (form.first_attacker_horizon(), form.first_defender_horizon());
        let Timing { attacker, defender } = scenario.timing;
        Params {
            n: model.graph.n(),
            m: model.graph.m(),
            lambda,
            complete,
            h_a1: (first.0, first.0 < attacker.horizon),
            h_d1: (first.1, first.1 < defender.horizon),
            h_d: defender.horizon,
            t_d: defender.period,
            uniform: scenario.timing.is_uniform(),
            form,
            e_a0: start.0,
            e_d0: start.1,
            kappa_a: model.attacker.kappa,
            rho_a: model.attacker.rho,
            beta: model.attacker.beta,
            beta_s: model.attacker.beta_strong,
            kappa_d: model.defender.kappa,
            rho_d: model.defender.rho,
            beta_d: model.defender.beta,
        }
    }

    /// rho_A / beta_strong as text.
    fn ratio_s(&self) -> String {
        format!("{}/{} = {}", self.rho_a, self.beta_s, ratio_text(self.rho_a, self.beta_s))
    }

    /// The name of a player's horizon in a formula: h, h_A or h_D, as
    /// min(h, K) when the first game is cut at K.
    fn h_name(&self, player: &str, cut: bool) -> String {
        let h = if self.uniform { "h".to_string() } else { format!("h_{player}") };
        if cut { format!("min({h}, K)") } else { h }
    }

    /// The energy at step 0 of a player: kappa, or kappa + rho when the
    /// supply of a step arrives before its actions.
    fn step0(&self, player: &str, kappa: Energy, e0: Energy) -> String {
        if self.form.supply_before() {
            format!("kappa_{player} + rho_{player} = {e0}")
        } else {
            format!("kappa_{player} = {kappa}")
        }
    }

    /// A condition with `verdict` deciding whether `holds` is reported.
    fn condition(
        label: Lemma,
        kind: Kind,
        verdict: &Verdict,
        inequality: String,
        holds: bool,
        implies: impl FnOnce() -> String,
    ) -> Condition {
        let applies = verdict.applies();
        Condition {
            label,
            kind,
            applies,
            reason: verdict.reason(),
            inequality,
            holds: applies.then_some(holds),
            implies: if applies { implies() } else { verdict.not_applicable() },
        }
    }

    fn lem3_4(&self) -> Condition {
        let q = floor_count(self.rho_a, self.beta);
        let holds = q >= self.lambda;
        Self::condition(
            Lemma::Lem3_4,
            Kind::Necessary,
            &self.form.lem3_4(),
            format!("floor(rho_A/beta) = floor({}/{}) = {q} >= lambda = {}", self.rho_a, self.beta, self.lambda),
            holds,
            || necessary_text(holds, ""),
        )
    }

    fn lem3(&self) -> Condition {
        let holds = at_least(self.rho_a, u64_of(self.lambda), self.beta_s);
        Self::condition(
            Lemma::Lem3,
            Kind::Necessary,
            &self.form.lem3(),
            format!("rho_A/beta_strong = {} >= lambda = {}", self.ratio_s(), self.lambda),
            holds,
            || necessary_text(holds, ", b = 0"),
        )
    }

    fn lem3_5(&self) -> Condition {
        let holds = at_least(self.rho_a, u64_of(self.m), self.beta_s);
        let implies = || {
            let mut implies = if holds {
                format!(
                    "sufficient for no consensus: the attacker strongly attacks every edge at every step and all n = \
                     {} agents stay apart",
                    self.n
                )
            } else {
                "sufficient for no consensus: no conclusion".to_string()
            };
            if holds && !at_least(self.e_a0, u64_of(self.m), self.beta_s) {
                let _ = write!(
                    implies,
                    " (from step 1: at step 0 {} < m beta_strong = {})",
                    self.step0("A", self.kappa_a, self.e_a0),
                    self.beta_s.saturating_mul(u64_of(self.m))
                );
            }
            implies
        };
        Self::condition(
            Lemma::Lem3_5,
            Kind::Sufficient,
            &self.form.lem3_5(),
            format!("rho_A/beta_strong = {} >= m = {}", self.ratio_s(), self.m),
            holds,
            implies,
        )
    }

    fn lem3_2(&self) -> Condition {
        let holds = at_least(self.rho_a, u64_of(self.n - 1), self.beta_s);
        Self::condition(
            Lemma::Lem3_2,
            Kind::Sufficient,
            &self.form.lem3_2(),
            format!("rho_A/beta_strong = {} >= n - 1 = {}", self.ratio_s(), self.n - 1),
            holds,
            || {
                if holds {
                    "sufficient for no consensus (complete graph, b = 0, h = 1): consensus is prevented".to_string()
                } else {
                    "sufficient for no consensus (complete graph, b = 0, h = 1): no conclusion".to_string()
                }
            },
        )
    }

    fn lem1(&self) -> Result<Condition, TheoryError> {
        let (h, cut) = self.h_d1;
        let need = times(self.beta_d, h.saturating_mul(self.m), "lem1's h m beta_D")?;
        let holds = self.e_d0 >= need;
        Ok(Self::condition(
            Lemma::Lem1,
            Kind::Threshold,
            &self.form.lem1(),
            format!(
                "{} >= {} m beta_D = {h}*{}*{} = {need}",
                self.step0("D", self.kappa_d, self.e_d0),
                self.h_name("D", cut),
                self.m,
                self.beta_d
            ),
            holds,
            || {
                if holds {
                    "the defender recovers every normally attacked edge from step 1 of game 1".to_string()
                } else {
                    "below this threshold the defender may save energy in game 1: no conclusion".to_string()
                }
            },
        ))
    }

    fn lem1b(&self) -> Result<Condition, TheoryError> {
        let (h, cut) = self.h_a1;
        let per_step = times(self.beta_s, self.m, "lem1b's m beta_strong")?;
        let per_game = times(per_step, h, "lem1b's h m beta_strong")?;
        let by_rho = self.rho_a >= per_step;
        let by_kappa = self.e_a0 >= per_game;
        Ok(Self::condition(
            Lemma::Lem1b,
            Kind::Threshold,
            &self.form.lem1b(),
            format!(
                "rho_A = {} >= m beta_strong = {per_step} ({}) or {} >= {} m beta_strong = {per_game} ({})",
                self.rho_a,
                yes_no(by_rho),
                self.step0("A", self.kappa_a, self.e_a0),
                self.h_name("A", cut),
                yes_no(by_kappa)
            ),
            by_rho || by_kappa,
            || {
                if by_rho {
                    "the attacker strongly attacks all edges at every step of every game (once it can afford it)"
                        .to_string()
                } else if by_kappa {
                    "the attacker strongly attacks all edges at every step of game 1".to_string()
                } else {
                    "below both thresholds the attacker may save energy: no conclusion".to_string()
                }
            },
        ))
    }

    fn lem2(&self) -> Result<RecoveryInterval, TheoryError> {
        let label = Lemma::Lem2;
        let verdict = self.form.lem2();
        let (applies, reason) = (verdict.applies(), verdict.reason());
        let (h, t) = if self.uniform { ("h", "T") } else { ("h_D", "T_D") };
        let filled = format!(
            "ceil(({h} m beta_D - rho_D)/(rho_D {t}) + 1) = ceil(({}*{}*{} - {rho})/({rho}*{}) + 1)",
            self.h_d,
            self.m,
            self.beta_d,
            self.t_d,
            rho = self.rho_d
        );
        let reference = |formula: String| if applies { formula } else { format!("for reference: {formula}") };
        if !self.rho_d.is_positive() {
            return Ok(RecoveryInterval {
                label,
                applies,
                reason,
                steps: None,
                formula: reference(format!("{filled}: undefined for rho_D = 0")),
                text: if applies {
                    "no bound: with rho_D = 0 the defender never recharges".to_string()
                } else {
                    verdict.not_applicable()
                },
            });
        }
        let overflow = || TheoryError::Overflow("lem2's interval".to_string());
        let hmb = times(self.beta_d, self.h_d.saturating_mul(self.m), "lem2's h m beta_D")?;
        let num = hmb.raw().checked_sub(self.rho_d.raw()).ok_or_else(overflow)?;
        let den =
            self.rho_d.raw().checked_mul(i128::try_from(self.t_d).map_err(|_| overflow())?).ok_or_else(overflow)?;
        let steps = ceil_div(num, den).checked_add(1).ok_or_else(overflow)?;
        let steps = u64::try_from(steps.max(1)).map_err(|_| overflow())?;
        Ok(RecoveryInterval {
            label,
            applies,
            reason,
            steps: Some(steps),
            formula: reference(format!("{filled} = {steps}")),
            text: if applies {
                format!("a recovery, or no normal attack, at least once every {}", count(steps, "step"))
            } else {
                verdict.not_applicable()
            },
        })
    }

    fn cluster_bound(&self, th: &Theta) -> Result<ClusterBound, TheoryError> {
        let verdict = self.form.lem5_5();
        let applies = verdict.applies();
        let index = floor_count(self.rho_a, self.beta_s);
        let bound = th.at(index);
        let complete_graph_bound = if self.complete { Some(self.lem6()?) } else { None };
        if let Some(c) = complete_graph_bound {
            if c != bound {
                return Err(TheoryError::Internal(format!(
                    "lem6 gives {} but Theta_{index} = {bound} on the complete graph K_{}",
                    count(c, "cluster"),
                    self.n
                )));
            }
        }
        let graph_free_bound = index.saturating_add(1);
        let at = match index {
            0 => "Theta_0 = 1".to_string(),
            i if i > self.m => format!("Theta_{i} = n = {} (index > m)", self.n),
            i => format!("Theta_{i} = {bound}"),
        };
        let mut formula = format!(
            "floor(rho_A/beta_strong) = floor({}) = {index}, {at}; without G: floor(rho_A/beta_strong)+1 = \
             {graph_free_bound}",
            ratio_text(self.rho_a, self.beta_s)
        );
        if let Some(c) = complete_graph_bound {
            let _ = write!(formula, "; lem6 (complete graph): {c}");
        }
        let clusters = count(bound, "cluster");
        let text = match (self.form.b_text(), verdict.obstacles.is_empty()) {
            (None, true) => format!("at most {clusters} at infinite time (b = 0)"),
            (Some(b), true) => format!("at most {clusters} if b were 0 (lem5.5 assumes b = 0; here {b})"),
            (Some(b), false) => format!(
                "at most {clusters} if b were 0 (lem5.5 assumes b = 0; here {b}), and not established for this game \
                 even then: {}",
                verdict.obstacles.join("; ")
            ),
            (None, false) => {
                formula = format!("for reference: {formula}");
                verdict.not_applicable()
            }
        };
        Ok(ClusterBound {
            label: Lemma::Lem5_5,
            applies,
            reason: verdict.reason(),
            index,
            bound,
            graph_free_bound,
            complete_graph_bound,
            text,
            formula,
        })
    }

    /// lem6: 1 + sum_{j=1}^{n-1} min{1, floor(2 rho_A / (j beta_strong (2n-j-1)))}.
    fn lem6(&self) -> Result<usize, TheoryError> {
        lem6_bound(self.n, self.rho_a, self.beta_s)
    }
}

/// lem6's closed form for the complete graph on `n` agents:
/// 1 + sum_{j=1}^{n-1} min{1, floor(2 rho_A / (j beta_strong (2n-j-1)))},
/// exactly.
///
/// # Errors
/// [`TheoryError::Overflow`] when the numbers do not fit the exact
/// arithmetic.
pub fn lem6_bound(n: usize, rho_a: Energy, beta_strong: Energy) -> Result<usize, TheoryError> {
    let overflow = || TheoryError::Overflow("lem6's sum".to_string());
    let two_rho = rho_a.raw().checked_mul(2).ok_or_else(overflow)?;
    let mut total = 1;
    for j in 1..n {
        let factor = i128::try_from(j * (2 * n - j - 1)).map_err(|_| overflow())?;
        let den = beta_strong.raw().checked_mul(factor).ok_or_else(overflow)?;
        if two_rho.div_euclid(den.max(1)) >= 1 {
            total += 1;
        }
    }
    Ok(total)
}

fn necessary_text(holds: bool, assumption: &str) -> String {
    if holds {
        format!("consensus can be prevented only if this holds (necessary{assumption}): no conclusion")
    } else {
        format!("consensus can be prevented only if this holds (necessary{assumption}): consensus is reached")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn e(s: &str) -> Energy {
        Energy::parse_decimal(s).unwrap()
    }

    #[test]
    fn exact_ratios_and_divisions() {
        assert_eq!(ratio_text(e("2.6"), e("2")), "1.3");
        assert_eq!(ratio_text(e("1"), e("3")), "0.333333...");
        assert_eq!(ratio_text(e("4"), e("2")), "2");
        assert_eq!(floor_count(e("2.6"), e("1.3")), 2);
        assert_eq!(floor_count(e("2.5999"), e("1.3")), 1);
        // 1.1 = 11/10 exactly: 3.3 / 1.1 is 3, not 2.9999.
        assert!(at_least(e("3.3"), 3, e("1.1")));
        assert!(!at_least(e("3.2999"), 3, e("1.1")));
        assert_eq!(ceil_div(7, 2), 4);
        assert_eq!(ceil_div(-1, 2), 0);
        assert_eq!(ceil_div(6, 3), 2);
    }

    #[test]
    fn lem6_counts_the_isolation_costs() {
        // K_4: isolating one agent costs 3 edges, a second 2 more, the last 1.
        let b = e("1");
        let got: Vec<usize> = (0..=7).map(|r| lem6_bound(4, Energy::from_int(r), b).unwrap()).collect();
        assert_eq!(got, vec![1, 1, 1, 2, 2, 3, 4, 4]);
    }
}
