//! Which of the paper's results (Secs. 5-6) a scenario's game keeps when it
//! leaves the paper's game: the readings of docs/MODEL.md "Model variants"
//! (supply, ties, z state, index, last game, tolerance, weights scheme) and
//! its "Game forms" (each player's horizon and period, general-sum
//! utilities).
//!
//! The paper proves its results for the uniform zero-sum game under the
//! default reading. For each result this module lists what its proof uses
//! and checks it against the scenario: when an assumption fails, the result
//! is *not established* for the scenario (which is not to say it is false);
//! when it carries over, the reason says why, and which numbers change
//! (docs/THEORY.md, "Beyond the paper's game", has the reasoning per
//! result).

use std::fmt::Write as _;

use crate::energy::Energy;
use crate::game::{Clock, Timing};
use crate::game::{LastGame, Reading, Supply, Ties, ZState};
use crate::payoff::ZLaplacian;
use crate::scenario::Scenario;
use crate::text::float;

/// A way the scenario's game departs from the paper's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Variant {
    Supply,
    AttackerTies,
    DefenderTies,
    ZState,
    Index,
    LastGame,
    Tolerance,
    GraphLaplacian,
    Asymmetric,
    Timing,
    General,
}

/// The scenario's facts that the proofs depend on.
pub(super) struct Form {
    reading: Reading,
    laplacian: ZLaplacian,
    symmetric: bool,
    complete: bool,
    timing: Timing,
    steps: usize,
    zero_sum: bool,
    /// a_A, b_A, w_A.
    attacker: (f64, f64, f64),
    /// a_D, b_D, w_D (the attacker's a and b and 0 in the zero-sum game).
    defender: (f64, f64, f64),
    /// The energies available at step 0.
    e_a0: Energy,
    e_d0: Energy,
    rho_d: Energy,
    kappa_d: Energy,
    present: Vec<Variant>,
}

/// A result's verdict for a scenario: its own hypotheses that fail (b = 0,
/// h = 1, a complete graph), the assumptions of its proof that the game
/// breaks, and, when it applies, why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(super) struct Verdict {
    /// The result's stated hypotheses that fail ("needs b = 0 (here b = 1)").
    pub hypothesis: Option<String>,
    /// The assumptions of its proof that this game breaks.
    pub obstacles: Vec<String>,
    /// What the proof uses and how the game's departures leave it intact.
    pub carries: String,
}

impl Verdict {
    /// True when nothing fails.
    pub fn applies(&self) -> bool {
        self.hypothesis.is_none() && self.obstacles.is_empty()
    }

    /// The failures, or why it applies, in one text.
    pub fn reason(&self) -> String {
        if self.applies() {
            return self.carries.clone();
        }
        let mut parts: Vec<&str> = self.hypothesis.iter().map(String::as_str).collect();
        parts.extend(self.obstacles.iter().map(String::as_str));
        parts.join("; ")
    }

    /// What the result says here when it does not apply: "does not apply:
    /// ..." for a failed hypothesis, else "not established for this game:
    /// ...".
    pub fn not_applicable(&self) -> String {
        match &self.hypothesis {
            Some(_) => format!("does not apply: {}", self.reason()),
            None => format!("{NOT_ESTABLISHED}: {}", self.reason()),
        }
    }
}

/// How a result whose proof this game breaks is reported.
pub(super) const NOT_ESTABLISHED: &str = "not established for this game";

/// What a proof needs, gathered result by result.
struct Judge<'f> {
    form: &'f Form,
    hypothesis: Option<String>,
    broken: Vec<String>,
    notes: Vec<String>,
    seen: Vec<Variant>,
}

impl Judge<'_> {
    /// A stated hypothesis of the result that fails.
    fn needs(&mut self, variant: Option<Variant>, why: String) {
        self.seen.extend(variant);
        self.hypothesis = Some(why);
    }

    /// An assumption that fails (`variant`: the departure that breaks it).
    fn breaks(&mut self, variant: Option<Variant>, why: String) {
        self.seen.extend(variant);
        if !self.broken.contains(&why) {
            self.broken.push(why);
        }
    }

    /// A departure the proof survives, with how.
    fn note(&mut self, variant: Variant, how: String) {
        if self.form.present.contains(&variant) {
            self.seen.push(variant);
            self.notes.push(how);
        }
    }

    /// The verdict; `uses` says what the proof rests on.
    fn verdict(self, uses: &str) -> Verdict {
        let mut reason = uses.to_string();
        for note in &self.notes {
            reason.push_str("; ");
            reason.push_str(note);
        }
        let idle: Vec<String> =
            self.form.present.iter().filter(|v| !self.seen.contains(v)).map(|&v| self.form.name(v)).collect();
        if !idle.is_empty() {
            let verb = if idle.len() == 1 { "does" } else { "do" };
            let _ = write!(reason, "; {} {verb} not enter it", idle.join(", "));
        }
        Verdict { hypothesis: self.hypothesis, obstacles: self.broken, carries: reason }
    }
}

/// The proofs' use of a player's tie-break: rich in energy, it `acts` on
/// more edges among equally good moves, which `ties = "save"` never does.
fn rich_acts_more(judge: &mut Judge<'_>, variant: Variant, player: &str, ties: Ties, acts: &str) {
    if ties == Ties::Save {
        judge.breaks(
            Some(variant),
            format!(
                "{player}_ties = save: the proof's {player}, rich in energy, {acts} more edges among equally good \
                 moves (the paper's tie-break); under save it never does"
            ),
        );
    } else {
        judge.note(variant, format!("{player}_ties = {ties}: rich whenever the paper's test says so"));
    }
}

fn clock_text(name: &str, c: Clock) -> String {
    format!("h_{name} = {}, T_{name} = {}", c.horizon, c.period)
}

impl Form {
    /// The facts of `scenario`, whose graph is complete when `complete`.
    pub(super) fn of(scenario: &Scenario, complete: bool) -> Self {
        let model = &scenario.model;
        let (a, b) = (model.a, model.b);
        let (zero_sum, attacker, defender) = match &model.general {
            None => (true, (a, b, 0.0), (a, b, 0.0)),
            Some(g) => (false, (a, b, g.attacker_cost_weight), (g.defender.a, g.defender.b, g.defender.cost_weight)),
        };
        let start = model.initial_energies();
        let reading = model.reading;
        let default = Reading::default();
        let mut present = Vec::new();
        let mut mark = |on: bool, v: Variant| {
            if on {
                present.push(v);
            }
        };
        mark(reading.supply != default.supply, Variant::Supply);
        mark(reading.attacker_ties != default.attacker_ties, Variant::AttackerTies);
        mark(reading.defender_ties != default.defender_ties, Variant::DefenderTies);
        mark(reading.z_state != default.z_state, Variant::ZState);
        mark(reading.index != default.index, Variant::Index);
        mark(reading.last_game != default.last_game, Variant::LastGame);
        #[expect(clippy::float_cmp, reason = "a departure is any other value")]
        mark(reading.tie_tolerance != default.tie_tolerance, Variant::Tolerance);
        mark(model.z_laplacian == ZLaplacian::Graph, Variant::GraphLaplacian);
        let symmetric = model.graph.reverse_weights().is_none();
        mark(!symmetric, Variant::Asymmetric);
        mark(!scenario.timing.is_uniform(), Variant::Timing);
        mark(!zero_sum, Variant::General);
        Form {
            reading,
            laplacian: model.z_laplacian,
            symmetric,
            complete,
            timing: scenario.timing,
            steps: scenario.steps,
            zero_sum,
            attacker,
            defender,
            e_a0: start.0,
            e_d0: start.1,
            rho_d: model.defender.rho,
            kappa_d: model.defender.kappa,
            present,
        }
    }

    fn name(&self, v: Variant) -> String {
        let r = &self.reading;
        match v {
            Variant::Supply => format!("supply = {}", r.supply),
            Variant::AttackerTies => format!("attacker_ties = {}", r.attacker_ties),
            Variant::DefenderTies => format!("defender_ties = {}", r.defender_ties),
            Variant::ZState => format!("z_state = {}", r.z_state),
            Variant::Index => format!("index = {}", r.index),
            Variant::LastGame => format!("last_game = {}", r.last_game),
            Variant::Tolerance => format!("tie_tolerance = {}", float(r.tie_tolerance)),
            Variant::GraphLaplacian => "z_laplacian = graph".to_string(),
            Variant::Asymmetric => "weights that are not symmetric".to_string(),
            Variant::Timing => format!(
                "non-uniform timing ({}; {})",
                clock_text("A", self.timing.attacker),
                clock_text("D", self.timing.defender)
            ),
            Variant::General => {
                let ((aa, ba, wa), (ad, bd, wd)) = (self.attacker, self.defender);
                format!(
                    "general-sum utilities (a_A = {}, b_A = {}, w_A = {}; a_D = {}, b_D = {}, w_D = {})",
                    float(aa),
                    float(ba),
                    float(wa),
                    float(ad),
                    float(bd),
                    float(wd)
                )
            }
        }
    }

    /// How the scenario's game departs from the paper's, one entry each
    /// (empty for the paper's game).
    pub(super) fn variants(&self) -> Vec<String> {
        self.present.iter().map(|&v| self.name(v)).collect()
    }

    fn judge(&self) -> Judge<'_> {
        Judge { form: self, hypothesis: None, broken: Vec::new(), notes: Vec::new(), seen: Vec::new() }
    }

    /// True when the defender weighs z and c as the attacker does
    /// (a_D = a_A, b_D = b_A): its utility is then the attacker's z and c
    /// terms negated, less its own cost term.
    fn same_z_and_c(&self) -> bool {
        let ((a_a, b_a, _), (a_d, b_d, _)) = (self.attacker, self.defender);
        #[expect(clippy::float_cmp, reason = "the very same weights, as the scenario's zero-sum test")]
        let same = a_d == a_a && b_d == b_a;
        same
    }

    fn uniform(&self) -> bool {
        self.timing.is_uniform()
    }

    /// The attacker's first game: its horizon h_A, cut at K under
    /// `last_game = "cut"`.
    pub(super) fn first_attacker_horizon(&self) -> usize {
        self.first_horizon(self.timing.attacker)
    }

    /// The defender's first game: its horizon h_D, cut at K under
    /// `last_game = "cut"`.
    pub(super) fn first_defender_horizon(&self) -> usize {
        self.first_horizon(self.timing.defender)
    }

    fn first_horizon(&self, clock: Clock) -> usize {
        if self.reading.last_game == LastGame::Cut { clock.horizon.min(self.steps) } else { clock.horizon }
    }

    /// b = 0 in the paper's sense: b_A = 0, and b_D = 0 in a general-sum game.
    pub(super) fn b_text(&self) -> Option<String> {
        let (b_a, b_d) = (self.attacker.1, self.defender.1);
        if b_a == 0.0 && b_d == 0.0 {
            None
        } else if self.zero_sum {
            Some(format!("b = {}", float(b_a)))
        } else {
            Some(format!("b_A = {}, b_D = {}", float(b_a), float(b_d)))
        }
    }

    /// Why a step may raise z here (the proofs take z to be nonincreasing
    /// under the consensus dynamics).
    fn z_can_grow(&self, judge: &mut Judge<'_>) {
        if self.laplacian == ZLaplacian::Graph {
            judge.breaks(
                Some(Variant::GraphLaplacian),
                "z uses the Laplacian of G, under which a consensus step can raise z (the paper's remark after \
                 lem3.5), while the proof takes z to be nonincreasing"
                    .to_string(),
            );
        }
        if !self.symmetric {
            judge.breaks(
                Some(Variant::Asymmetric),
                "the weights are not symmetric (weights_scheme = \"out_degree\"): a consensus step need not \
                 preserve the average and can raise z, while the proof takes z to be nonincreasing"
                    .to_string(),
            );
        }
    }

    /// The consensus step of the necessary conditions: G^D_k connected at
    /// infinitely many steps (or over bounded intervals) gives consensus.
    fn consensus_dynamics(&self, judge: &mut Judge<'_>) {
        if !self.symmetric {
            judge.breaks(
                Some(Variant::Asymmetric),
                "the weights are not symmetric (weights_scheme = \"out_degree\"): the proof's step from a \
                 connected G^D_k to consensus rests on symmetric weights, under which z never grows and \
                 shrinks at every connected step; here a step can raise z"
                    .to_string(),
            );
        }
    }

    /// The recovery argument of lem1 (and so of lem2, lem3, lem5.5): the
    /// defender, rich in energy, recovers every normal attack of the
    /// equilibrium path, because an attack it would leave partly
    /// unrecovered is one the attacker does not choose.
    fn recovery(&self, judge: &mut Judge<'_>) {
        if !self.uniform() {
            judge.breaks(
                Some(Variant::Timing),
                format!(
                    "the proof has both players solve one game, so that the attacker never chooses a normal \
                     attack the defender would leave partly unrecovered; here each solves its own ({}; {})",
                    clock_text("A", self.timing.attacker),
                    clock_text("D", self.timing.defender)
                ),
            );
        }
        let ((a_a, b_a, w_a), (a_d, b_d, w_d)) = (self.attacker, self.defender);
        if !self.zero_sum {
            if !self.same_z_and_c() {
                judge.breaks(
                    Some(Variant::General),
                    format!(
                        "the proof uses U^D = -U^A (a normal attack the defender leaves partly unrecovered is \
                         then worse for the attacker than none); here (a_D, b_D) = ({}, {}) differs from \
                         (a_A, b_A) = ({}, {})",
                        float(a_d),
                        float(b_d),
                        float(a_a),
                        float(b_a)
                    ),
                );
            }
            if w_d > 0.0 {
                judge.breaks(
                    Some(Variant::General),
                    format!(
                        "the defender's cost weight w_D = {} makes every recovery cost it utility, so energy to \
                         spare no longer makes it recover every attacked edge",
                        float(w_d)
                    ),
                );
            }
            if self.same_z_and_c() && w_d == 0.0 {
                judge.note(
                    Variant::General,
                    format!(
                        "the defender's utility is the attacker's z and c terms negated, and w_A = {} only adds \
                         to the attacker's loss on a normal attack that is recovered",
                        float(w_a)
                    ),
                );
            }
        }
        rich_acts_more(judge, Variant::DefenderTies, "defender", self.reading.defender_ties, "recovers");
        if a_d > 0.0 {
            self.z_can_grow(judge);
        }
        judge.note(
            Variant::Index,
            format!("index = {}, like c, never decreases when an edge is recovered", self.reading.index),
        );
        judge.note(
            Variant::ZState,
            "z_state = current: where a step's recoveries no longer change its z, the moves tie and the rich \
             tie-break recovers every edge"
                .to_string(),
        );
    }

    /// What makes the attacker want every edge removed at every step
    /// (lem1b, lem3.5): its utility and its tie-break.
    fn attacker_wants(&self, judge: &mut Judge<'_>) {
        let (a_a, b_a, w_a) = self.attacker;
        if w_a > 0.0 {
            judge.breaks(
                Some(Variant::General),
                format!(
                    "the attacker's cost weight w_A = {} makes every attack cost it utility, so affording every \
                     edge no longer makes attacking it best",
                    float(w_a)
                ),
            );
        }
        if a_a == 0.0 && b_a == 0.0 {
            judge.breaks(None, "a_A = b_A = 0: removing edges gains the attacker nothing".to_string());
        } else if b_a == 0.0 && self.reading.z_state == ZState::Current {
            judge.breaks(
                Some(Variant::ZState),
                "z_state = current with b_A = 0: at the last step of a game the move no longer changes z_k, so \
                 every move ties and the tie-break, not the utility, decides"
                    .to_string(),
            );
        } else {
            judge.note(
                Variant::ZState,
                "z_state = current: b_A > 0 still makes removing every edge strictly best at a game's last step"
                    .to_string(),
            );
        }
        if a_a > 0.0 {
            self.z_can_grow(judge);
        } else {
            judge.note(Variant::GraphLaplacian, "with a_A = 0, z does not enter the attacker's utility".to_string());
            judge.note(Variant::Asymmetric, "with a_A = 0, z does not enter the attacker's utility".to_string());
        }
        rich_acts_more(judge, Variant::AttackerTies, "attacker", self.reading.attacker_ties, "attacks");
        if w_a == 0.0 {
            judge.note(Variant::General, "only the attacker's own utility enters, and w_A = 0".to_string());
        }
        judge.note(Variant::Index, format!("index = {} is, like c, least for the empty graph", self.reading.index));
        judge.note(
            Variant::Timing,
            format!("non-uniform timing: the attacker's own game ({})", clock_text("A", self.timing.attacker)),
        );
    }

    /// lem3.4: energy and the consensus dynamics only.
    pub(super) fn lem3_4(&self) -> Verdict {
        let mut j = self.judge();
        self.consensus_dynamics(&mut j);
        j.note(Variant::Supply, "supply = before_step does not change the recharge rho_A".to_string());
        j.verdict(
            "its proof uses only what the attacker can afford at every step (rho_A against lambda beta) and \
             consensus under symmetric weights",
        )
    }

    /// The chain lem1 -> lem2 -> lem3 and lem5.5 (b = 0): recoveries,
    /// the defender reconnecting the agents farthest apart, consensus.
    fn b0_chain(&self, j: &mut Judge<'_>) {
        if let Some(b) = self.b_text() {
            j.needs(None, format!("needs b = 0 (here {b})"));
        }
        self.recovery(j);
        self.lem2_energy(j);
        // Also the consensus step: with weights that are not symmetric z
        // can grow.
        self.z_can_grow(j);
        if self.reading.z_state == ZState::Current {
            j.breaks(
                Some(Variant::ZState),
                "z_state = current: a step's z_k no longer depends on its recoveries, through which the proof has \
                 the defender reconnect the agents farthest apart"
                    .to_string(),
            );
        }
        j.note(Variant::Supply, "supply = before_step does not change the recharges".to_string());
    }

    /// lem3 (b = 0).
    pub(super) fn lem3(&self) -> Verdict {
        let mut j = self.judge();
        self.b0_chain(&mut j);
        j.verdict(
            "its proof uses lem2's recoveries, the defender reconnecting the agents farthest apart (b = 0) and \
             consensus over bounded intervals",
        )
    }

    /// lem5.5 and lem6 (b = 0).
    pub(super) fn lem5_5(&self) -> Verdict {
        let mut j = self.judge();
        self.b0_chain(&mut j);
        j.verdict(
            "its proof counts the edges the attacker can strongly attack at every step and relies on lem3's \
             recoveries for the others (b = 0)",
        )
    }

    /// lem3.5: lem1b's recharge condition.
    pub(super) fn lem3_5(&self) -> Verdict {
        let mut j = self.judge();
        self.attacker_wants(&mut j);
        j.note(Variant::Supply, "supply = before_step only adds rho_A at step 0".to_string());
        j.verdict(
            "its proof uses lem1b: with rho_A >= m beta_strong the attacker's best move at every step it can afford \
             it is to attack every edge strongly",
        )
    }

    /// lem3.2 (b = 0, h = 1, complete graph): the attacker's one-step game.
    pub(super) fn lem3_2(&self) -> Verdict {
        let mut j = self.judge();
        let (b0, complete) = (self.b_text().is_none(), self.complete);
        let (h_a, h_d) = (self.timing.attacker.horizon, self.timing.defender.horizon);
        if !(b0 && h_a == 1 && h_d == 1 && complete) {
            let horizons = if self.uniform() { format!("h = {h_a}") } else { format!("h_A = {h_a}, h_D = {h_d}") };
            let weights = self.b_text().unwrap_or_else(|| "b = 0".to_string());
            let graph = if complete { "complete" } else { "not complete" };
            j.needs(
                (!self.uniform()).then_some(Variant::Timing),
                format!("needs b = 0, h = 1 and a complete graph (here {weights}, {horizons}, {graph})"),
            );
        }
        let (a_a, _, w_a) = self.attacker;
        if w_a > 0.0 {
            j.breaks(
                Some(Variant::General),
                format!("the attacker's cost weight w_A = {} makes spending its energy cost it utility", float(w_a)),
            );
        }
        if a_a == 0.0 && b0 {
            j.breaks(None, "a_A = 0 with b = 0: the attacker gains nothing by separating an agent".to_string());
        }
        if self.reading.z_state == ZState::Current {
            j.breaks(
                Some(Variant::ZState),
                "z_state = current: with h = 1 the attacker's move no longer changes its utility".to_string(),
            );
        }
        self.z_can_grow(&mut j);
        j.note(Variant::Supply, "supply = before_step does not change the recharge rho_A".to_string());
        j.note(Variant::General, "with b = 0 and w_A = 0 only the attacker's z enters".to_string());
        j.verdict("its proof uses the attacker's one-step game (h = 1, b = 0) on the complete graph")
    }

    /// lem1: the defender's energy threshold.
    pub(super) fn lem1(&self) -> Verdict {
        let mut j = self.judge();
        self.recovery(&mut j);
        j.note(Variant::Supply, "supply = before_step: the energy at step 0 is kappa_D + rho_D".to_string());
        let h1 = self.first_defender_horizon();
        if h1 < self.timing.defender.horizon {
            j.note(Variant::LastGame, format!("last_game = cut: game 1 has min(h, K) = {h1} steps"));
        }
        j.verdict("its proof uses one zero-sum game of both players, the defender's rich tie-break and its energy")
    }

    /// lem1b: the attacker's energy thresholds.
    pub(super) fn lem1b(&self) -> Verdict {
        let mut j = self.judge();
        self.attacker_wants(&mut j);
        j.note(Variant::Supply, "supply = before_step: the energy at step 0 is kappa_A + rho_A".to_string());
        let h1 = self.first_attacker_horizon();
        if h1 < self.timing.attacker.horizon {
            j.note(Variant::LastGame, format!("last_game = cut: game 1 has min(h, K) = {h1} steps"));
        }
        j.verdict(
            "its proof uses the attacker's utility (removing every edge maximises it), its rich tie-break and its \
             energy",
        )
    }

    /// lem2's own energy argument: after a recovery, and at step 0, the
    /// defender has at least rho_D.
    fn lem2_energy(&self, j: &mut Judge<'_>) {
        if self.e_d0 < self.rho_d {
            j.breaks(
                None,
                format!(
                    "lem2's worst case starts the defender with at least rho_D (the paper assumes kappa_D >= \
                     rho_D); here kappa_D = {} < rho_D = {}",
                    self.kappa_d, self.rho_d
                ),
            );
        }
    }

    /// lem2: the recovery interval.
    pub(super) fn lem2(&self) -> Verdict {
        let mut j = self.judge();
        self.recovery(&mut j);
        self.lem2_energy(&mut j);
        j.note(
            Variant::Supply,
            "supply = before_step: after a recovery the defender has at least rho_D as before, so the interval is \
             unchanged"
                .to_string(),
        );
        j.verdict(
            "its proof uses lem1 at the first step of a game and the defender's energy after any recovery (at least \
             rho_D)",
        )
    }

    /// Whether each step's supply arrives before its actions.
    pub(super) fn supply_before(&self) -> bool {
        self.reading.supply == Supply::BeforeStep
    }

    /// The energies at step 0.
    pub(super) fn initial_energies(&self) -> (Energy, Energy) {
        (self.e_a0, self.e_d0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BASE: &str = "[graph]\nn = 3\nkind = \"path\"\nweight = 0.2\n[initial]\nx = [1, 0, -1]\n\
        [attacker]\nkappa = 2\nrho = 2\nbeta = 0.5\nbeta_strong = 1\n\
        [defender]\nkappa = 4\nrho = 4\nbeta = 1\n[game]\na = 1\nb = 0\nhorizon = 2\nperiod = 1\nsteps = 3\n";

    fn form(extra: &str) -> Form {
        let s = Scenario::from_toml_str(&format!("{BASE}{extra}"), "t.toml").unwrap();
        Form::of(&s, false)
    }

    #[test]
    fn the_paper_game_has_no_variants() {
        let f = form("");
        assert!(f.variants().is_empty());
        for v in [f.lem3_4(), f.lem3(), f.lem3_5(), f.lem1(), f.lem1b(), f.lem2(), f.lem5_5()] {
            assert!(v.applies(), "{v:?}");
            assert!(!v.reason().contains("not enter"), "{v:?}");
        }
    }

    #[test]
    fn idle_variants_are_named() {
        let f = form("[model]\nindex = \"components\"\ntie_tolerance = 0\n");
        assert_eq!(f.variants(), ["index = components", "tie_tolerance = 0"]);
        let v = f.lem3_4();
        assert!(v.applies());
        assert!(v.reason().ends_with("; index = components, tie_tolerance = 0 do not enter it"), "{}", v.reason());
        let r = f.lem1b().reason();
        assert!(r.contains("index = components is, like c, least for the empty graph"), "{r}");
        assert!(r.ends_with("; tie_tolerance = 0 does not enter it"), "{r}");
    }
}
