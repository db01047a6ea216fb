//! The exact equilibrium of a game with private types (docs/MODEL.md,
//! "Incomplete information"): the sequence-form linear programs (Koller,
//! Megiddo and von Stengel, 1996) of both players, and a certificate.
//!
//! A sequence of an attacker type is (type, node, attack): the type's own
//! moves so far, the defender's replies being public. The attacker's
//! realization plan x assigns each sequence the probability that the type
//! plays all its moves; at each of the type's information sets (type,
//! node) the plans of the node's arms sum to the plan of the arm that led
//! there (1 at the root). The defender's sequences are (type, node,
//! attack, reply) and its plan y the same way, with one information set
//! per (type, node, attack). A reply's stage payoff r is reached with
//! probability mu(theta_A) mu(theta_D) x y, so the expected sum of stage
//! payoffs is bilinear in (x, y), and
//! - the attacker's LP: max q_0 over x >= 0 and free q (one per defender
//!   information set, q_0 for the empty sequence) subject to E x = e and,
//!   for each defender sequence, q of its information set minus the q of
//!   the information sets it leads to at most the payoff it earns against
//!   x;
//! - the defender's LP, its mirror: min p_0 over y >= 0 and free p.
//!
//! At the game's last step a reply's stage payoff is the same for every
//! type, so each defender type's best reply there is the affordable one of
//! least payoff whatever it believes: the attacker's LP keeps only that
//! reply's row, and the defender's LP fixes its plan on it. Both values are
//! unchanged.
//!
//! Both values are the game's value V. Each plan gives a behavioural
//! strategy (a type's probabilities of each move at each of its
//! information sets; at one its own plan never reaches, the first
//! affordable move). The certificate evaluates each strategy against the
//! other player's best response by backward induction over the public
//! tree, which brackets V: lo <= V <= hi. rhgame reports the midpoint and
//! refuses a game whose bracket is wider than [`LP_TOLERANCE`] times
//! max(1, |V|).

use microlp::{ComparisonOp, OptimizationDirection, Problem, Variable};

use crate::energy::Energy;
use crate::game::Model;
use crate::solver::{SolveError, bytes_text};

use super::tree::{PublicTree, members};
use super::types::{Belief, Types};

/// The widest certified bracket accepted, relative to max(1, |V|).
pub const LP_TOLERANCE: f64 = 1e-9;

/// Probabilities below this (relative to the information set's total) are
/// read as 0: the simplex's round-off, never a move meant to be played.
const ZERO_PROBABILITY: f64 = 1e-12;

/// Bytes the two linear programs take per nonzero coefficient, with the
/// simplex's factorisation (measured on the games of the test suite, with
/// margin).
const BYTES_PER_NONZERO: f64 = 400.0;

/// The solved game: its value, the certificate's bracket and both
/// players' behavioural strategies.
#[derive(Clone, Debug)]
pub struct BayesSolution {
    /// The game's value V (the attacker's expected sum of stage payoffs).
    pub value: f64,
    /// The certificate: the attacker's strategy guarantees at least
    /// `lower`, the defender's at most `upper`.
    pub lower: f64,
    /// See `lower`.
    pub upper: f64,
    /// Steps in the public tree.
    pub nodes: u64,
    pub(crate) tree: PublicTree,
    /// Per arm, the probability of each attacker type playing it at its
    /// node (types.0 entries per arm).
    pub(crate) attack: Vec<f64>,
    /// Per reply, the probability of each defender type playing it after
    /// its arm (types.1 entries per reply).
    pub(crate) reply: Vec<f64>,
}

impl BayesSolution {
    /// Attacker type `i`'s probability of arm `arm` at its node.
    pub(crate) fn attack_probability(&self, arm: usize, i: usize) -> f64 {
        self.attack[arm * self.tree.types.0 + i]
    }

    /// Defender type `j`'s probability of reply `reply` after its arm.
    pub(crate) fn reply_probability(&self, reply: usize, j: usize) -> f64 {
        self.reply[reply * self.tree.types.1 + j]
    }
}

/// Solves the game `model` (horizon, graph, weights) with `types` under
/// `belief` from the agents' states `x` and the types' energies.
///
/// # Errors
/// [`SolveError::TooManyNodes`] or [`SolveError::MemoryBudget`] when the
/// public tree or the linear programs would not fit the budgets (checked
/// before building them), [`SolveError::NodeBudget`] past `max_nodes`, and
/// [`SolveError::LinearProgram`] when the simplex fails or its strategies
/// do not pass the certificate.
pub fn solve_game(
    model: &Model,
    types: &Types,
    belief: &Belief,
    x: &[f64],
    energies: (&[Energy], &[Energy]),
    (max_nodes, max_memory): (u64, u64),
) -> Result<BayesSolution, SolveError> {
    let (types_a, types_d) = (belief.attacker_support().len(), belief.defender_support().len());
    let bound = super::tree::tree_size_bound(model, types, belief, x, energies.0, energies.1);
    #[expect(clippy::cast_precision_loss, reason = "a budget compared with an estimate")]
    if bound > max_nodes as f64 {
        return Err(SolveError::TooManyNodes {
            solver: "exact",
            estimate: bound,
            max_nodes,
            basis: "the public tree of the game with private types, at most the sum of each type profile's tree"
                .to_string(),
            advice: "lower game.horizon, list fewer types, or raise game.max_nodes".to_string(),
        });
    }
    #[expect(clippy::cast_precision_loss, reason = "sizes to estimate")]
    let needed = bound * (types_a + types_d) as f64 * 2.0 * BYTES_PER_NONZERO;
    #[expect(clippy::cast_precision_loss, reason = "a budget compared with an estimate")]
    if needed > max_memory as f64 {
        return Err(SolveError::MemoryBudget {
            solver: "exact",
            what: format!("the linear programs of the game with private types (about {})", bytes_text(needed)),
            needed,
            max_memory,
            advice: "lower game.horizon, list fewer types, or raise game.max_memory".to_string(),
        });
    }
    let tree = PublicTree::build(model, types, belief, x, energies, max_nodes)?;
    let plans = Plans::of(&tree, belief);
    let attacker = plans.attacker()?;
    let defender = plans.defender()?;
    let attack = behaviour_attack(&tree, &attacker);
    let reply = behaviour_reply(&tree, &defender);
    let mut solution =
        BayesSolution { value: 0.0, lower: 0.0, upper: 0.0, nodes: tree.size() as u64, tree, attack, reply };
    let lower: f64 = members(solution.tree.nodes[0].live_d)
        .map(|j| belief.defender[j] * worst_reply(&solution, 0, j, &belief.attacker))
        .sum();
    let upper: f64 = members(solution.tree.nodes[0].live_a)
        .map(|i| belief.attacker[i] * best_attack(&solution, 0, i, &belief.defender))
        .sum();
    let value = 0.5 * (lower + upper);
    if upper - lower > LP_TOLERANCE * value.abs().max(1.0) || !value.is_finite() {
        return Err(SolveError::LinearProgram {
            problem: format!(
                "gave strategies whose value is only bracketed in [{lower}, {upper}], wider than {LP_TOLERANCE} \
                 relative"
            ),
        });
    }
    solution.value = value;
    solution.lower = lower;
    solution.upper = upper;
    Ok(solution)
}

/// The variables of both linear programs, by sequence and information set.
struct Plans<'t> {
    tree: &'t PublicTree,
    belief: &'t Belief,
    /// Per (arm, defender type) of the game's last step: the reply of least
    /// stage payoff the type affords (the first in order among equals).
    /// The stage payoff is the same for every type, so at the last step this
    /// reply is best for the defender whatever it believes: the attacker's
    /// program needs only its row, and the defender's program may fix it.
    myopic: Vec<Option<usize>>,
}

/// A solved plan: one value per (arm or reply, type) slot.
struct Plan(Vec<f64>);

fn failed(e: &microlp::Error) -> SolveError {
    SolveError::LinearProgram { problem: format!("could not be solved: {e}") }
}

fn options() -> microlp::SolveOptions {
    let mut options = microlp::SolveOptions::default();
    options.tolerances.feasibility = 1e-10;
    options
}

/// Solves `lp`; the value of each slot's variable (0 for an empty slot).
fn solve(lp: &Problem, slots: &[Option<Variable>]) -> Result<Plan, SolveError> {
    let solution = lp.solve_with(options()).map_err(|e| failed(&e))?.into_solution().map_err(|e| {
        SolveError::LinearProgram { problem: format!("stopped before a solution ({:?})", e.termination_reason()) }
    })?;
    Ok(Plan(slots.iter().map(|v| v.map_or(0.0, |v| solution.var_value(v))).collect()))
}

impl Plans<'_> {
    fn of<'t>(tree: &'t PublicTree, belief: &'t Belief) -> Plans<'t> {
        let nd = tree.types.1;
        let mut myopic = vec![None; tree.arms.len() * nd];
        for (u, arm) in tree.arms.iter().enumerate() {
            if arm.replies.clone().any(|r| tree.replies[r].child.is_some()) {
                continue;
            }
            for j in members(tree.nodes[arm.node].live_d) {
                myopic[u * nd + j] = arm
                    .replies
                    .clone()
                    .filter(|&r| tree.replies[r].afford >> j & 1 == 1)
                    .min_by(|&a, &b| tree.replies[a].payoff.total_cmp(&tree.replies[b].payoff).then(a.cmp(&b)));
            }
        }
        Plans { tree, belief, myopic }
    }

    /// False for a reply of the last step that is not its type's myopic
    /// reply: the programs leave it out.
    fn kept(&self, reply: usize, j: usize) -> bool {
        let arm = self.tree.replies[reply].arm;
        self.myopic[arm * self.tree.types.1 + j].is_none_or(|r| r == reply)
    }

    /// The attacker's LP: its realization plan.
    #[expect(clippy::many_single_char_names, reason = "the LP's notation: x, q, u, w")]
    fn attacker(&self) -> Result<Plan, SolveError> {
        let t = self.tree;
        let (na, nd) = t.types;
        let mut lp = Problem::new(OptimizationDirection::Maximize);
        let mut x: Vec<Option<Variable>> = vec![None; t.arms.len() * na];
        for (u, arm) in t.arms.iter().enumerate() {
            for i in members(arm.afford) {
                x[u * na + i] = Some(lp.add_var(0.0, (0.0, f64::INFINITY)));
            }
        }
        // q per defender information set (type, arm), and q_0.
        let mut q: Vec<Option<Variable>> = vec![None; t.arms.len() * nd];
        for (u, arm) in t.arms.iter().enumerate() {
            for j in members(t.nodes[arm.node].live_d) {
                q[u * nd + j] = Some(lp.add_var(0.0, (f64::NEG_INFINITY, f64::INFINITY)));
            }
        }
        let q0 = lp.add_var(1.0, (f64::NEG_INFINITY, f64::INFINITY));
        // E x = e: one row per attacker information set (type, node).
        for node in &t.nodes {
            for i in members(node.live_a) {
                let mut row: Vec<(Variable, f64)> =
                    node.arms.clone().filter_map(|u| x[u * na + i]).map(|v| (v, 1.0)).collect();
                let rhs = match node.parent {
                    None => 1.0,
                    Some(r) => {
                        row.push((x[t.replies[r].arm * na + i].expect("a live type played the arm"), -1.0));
                        0.0
                    }
                };
                lp.add_constraint(row.as_slice(), ComparisonOp::Eq, rhs);
            }
        }
        // F^T q <= A^T x: one row per defender sequence (type, reply).
        for (r, reply) in t.replies.iter().enumerate() {
            let u = reply.arm;
            for j in members(reply.afford).filter(|&j| self.kept(r, j)) {
                let mut row = vec![(q[u * nd + j].expect("a live type's information set"), 1.0)];
                if let Some(child) = reply.child {
                    row.extend(t.arms_of(child).map(|v| (q[v * nd + j].expect("a live type's information set"), -1.0)));
                }
                for i in members(t.arms[u].afford) {
                    let w = self.belief.attacker[i] * self.belief.defender[j] * reply.payoff;
                    if w != 0.0 {
                        row.push((x[u * na + i].expect("a type that affords the arm"), -w));
                    }
                }
                lp.add_constraint(row.as_slice(), ComparisonOp::Le, 0.0);
            }
        }
        let mut root = vec![(q0, 1.0)];
        for j in members(t.nodes[0].live_d) {
            root.extend(t.arms_of(0).map(|u| (q[u * nd + j].expect("a live type's information set"), -1.0)));
        }
        lp.add_constraint(root.as_slice(), ComparisonOp::Le, 0.0);
        solve(&lp, &x)
    }

    /// The defender's LP: its realization plan.
    fn defender(&self) -> Result<Plan, SolveError> {
        let t = self.tree;
        let (na, nd) = t.types;
        let mut lp = Problem::new(OptimizationDirection::Minimize);
        let mut y: Vec<Option<Variable>> = vec![None; t.replies.len() * nd];
        for (r, reply) in t.replies.iter().enumerate() {
            for j in members(reply.afford).filter(|&j| self.kept(r, j)) {
                y[r * nd + j] = Some(lp.add_var(0.0, (0.0, f64::INFINITY)));
            }
        }
        // p per attacker information set (type, node), and p_0.
        let mut p: Vec<Option<Variable>> = vec![None; t.nodes.len() * na];
        for (n, node) in t.nodes.iter().enumerate() {
            for i in members(node.live_a) {
                p[n * na + i] = Some(lp.add_var(0.0, (f64::NEG_INFINITY, f64::INFINITY)));
            }
        }
        let p0 = lp.add_var(1.0, (f64::NEG_INFINITY, f64::INFINITY));
        // F y = f: one row per defender information set (type, arm).
        for arm in &t.arms {
            let node = &t.nodes[arm.node];
            for j in members(node.live_d) {
                let mut row: Vec<(Variable, f64)> =
                    arm.replies.clone().filter_map(|r| y[r * nd + j]).map(|v| (v, 1.0)).collect();
                let rhs = match node.parent {
                    None => 1.0,
                    Some(r) => {
                        row.push((y[r * nd + j].expect("a live type played the reply"), -1.0));
                        0.0
                    }
                };
                lp.add_constraint(row.as_slice(), ComparisonOp::Eq, rhs);
            }
        }
        // E^T p >= A y: one row per attacker sequence (type, arm).
        for arm in &t.arms {
            for i in members(arm.afford) {
                let mut row = vec![(p[arm.node * na + i].expect("a live type's information set"), 1.0)];
                for r in arm.replies.clone() {
                    let reply = &t.replies[r];
                    if let Some(child) = reply.child {
                        row.push((p[child * na + i].expect("a live type's information set"), -1.0));
                    }
                    for j in members(reply.afford) {
                        let w = self.belief.attacker[i] * self.belief.defender[j] * reply.payoff;
                        if let (Some(v), true) = (y[r * nd + j], w != 0.0) {
                            row.push((v, -w));
                        }
                    }
                }
                lp.add_constraint(row.as_slice(), ComparisonOp::Ge, 0.0);
            }
        }
        let mut root = vec![(p0, 1.0)];
        for i in members(t.nodes[0].live_a) {
            root.push((p[i].expect("a live type's information set"), -1.0));
        }
        lp.add_constraint(root.as_slice(), ComparisonOp::Ge, 0.0);
        solve(&lp, &y)
    }
}

/// Normalises the plan values `values` of one information set into
/// probabilities, in place; an information set its plan never reaches
/// gets the first move.
fn normalise(values: &mut [f64]) {
    for v in values.iter_mut() {
        *v = v.max(0.0);
    }
    let total: f64 = values.iter().sum();
    if total <= ZERO_PROBABILITY {
        values.iter_mut().enumerate().for_each(|(k, v)| *v = if k == 0 { 1.0 } else { 0.0 });
        return;
    }
    for v in values.iter_mut() {
        *v /= total;
        if *v < ZERO_PROBABILITY {
            *v = 0.0;
        }
    }
    let total: f64 = values.iter().sum();
    for v in values.iter_mut() {
        *v /= total;
    }
}

/// Each attacker type's move probabilities at each of its nodes.
fn behaviour_attack(t: &PublicTree, plan: &Plan) -> Vec<f64> {
    let na = t.types.0;
    let mut out = vec![0.0; t.arms.len() * na];
    for node in &t.nodes {
        for i in members(node.live_a) {
            let arms: Vec<usize> = node.arms.clone().filter(|&u| t.arms[u].afford >> i & 1 == 1).collect();
            let mut values: Vec<f64> = arms.iter().map(|&u| plan.0[u * na + i]).collect();
            normalise(&mut values);
            for (&u, v) in arms.iter().zip(values) {
                out[u * na + i] = v;
            }
        }
    }
    out
}

/// Each defender type's reply probabilities after each arm.
fn behaviour_reply(t: &PublicTree, plan: &Plan) -> Vec<f64> {
    let nd = t.types.1;
    let mut out = vec![0.0; t.replies.len() * nd];
    for arm in &t.arms {
        for j in members(t.nodes[arm.node].live_d) {
            let replies: Vec<usize> = arm.replies.clone().filter(|&r| t.replies[r].afford >> j & 1 == 1).collect();
            let mut values: Vec<f64> = replies.iter().map(|&r| plan.0[r * nd + j]).collect();
            normalise(&mut values);
            for (&r, v) in replies.iter().zip(values) {
                out[r * nd + j] = v;
            }
        }
    }
    out
}

/// What the attacker's strategy earns from `node` against defender type
/// `j`'s best reply, with each attacker type weighted by `weights` (its
/// probability times the chance its own moves reach `node`).
fn worst_reply(s: &BayesSolution, node: usize, j: usize, weights: &[f64]) -> f64 {
    let t = &s.tree;
    let mut total = 0.0;
    for u in t.arms_of(node) {
        let arm = &t.arms[u];
        let mut next = vec![0.0; weights.len()];
        for i in members(arm.afford) {
            next[i] = weights[i] * s.attack_probability(u, i);
        }
        let mass: f64 = next.iter().sum();
        if mass == 0.0 {
            continue;
        }
        let mut best = f64::INFINITY;
        for r in arm.replies.clone() {
            let reply = &t.replies[r];
            if reply.afford >> j & 1 == 0 {
                continue;
            }
            let later = reply.child.map_or(0.0, |c| worst_reply(s, c, j, &next));
            best = best.min(reply.payoff * mass + later);
        }
        total += best;
    }
    total
}

/// What attacker type `i`'s best reply earns from `node` against the
/// defender's strategy, with each defender type weighted by `weights`.
fn best_attack(s: &BayesSolution, node: usize, i: usize, weights: &[f64]) -> f64 {
    let t = &s.tree;
    let mut best = f64::NEG_INFINITY;
    for u in t.arms_of(node) {
        let arm = &t.arms[u];
        if arm.afford >> i & 1 == 0 {
            continue;
        }
        let mut total = 0.0;
        for r in arm.replies.clone() {
            let reply = &t.replies[r];
            let mut next = vec![0.0; weights.len()];
            for j in members(reply.afford) {
                next[j] = weights[j] * s.reply_probability(r, j);
            }
            let mass: f64 = next.iter().sum();
            if mass == 0.0 {
                continue;
            }
            total += reply.payoff * mass + reply.child.map_or(0.0, |c| best_attack(s, c, i, &next));
        }
        best = best.max(total);
    }
    best
}
