//! The public tree of one game with private types (docs/MODEL.md,
//! "Incomplete information"): every history of public actions that some
//! pair of types in the belief's support can play.
//!
//! A node is a position before the attacker moves; its arms are the
//! attacks some live attacker type can afford, each arm's replies the
//! recoveries some live defender type can afford. A type is live at a node
//! when it could afford every move of the history that leads there (its
//! energy follows from its own parameters and the moves seen); the masks
//! say which. Positions, stage payoffs and the group index are common to
//! every type (a and b are), so each reply carries the stage payoff r of
//! its step. Moves are listed in a fixed order (attacks by (S, N), replies
//! by D as the integers they spell), so the same game builds the same tree.

use std::collections::BTreeMap;

use crate::energy::Energy;
use crate::game::{Attack, Model, State, StepActions};
use crate::graph::EdgeSet;
use crate::solver::{SolveError, estimate};

use super::types::{Belief, Types, spend};

/// A set of types of one player, as bits (at most 64 types).
pub(crate) type Mask = u64;

/// A position before the attacker moves.
#[derive(Clone, Debug)]
pub(crate) struct Node {
    /// The attacker types live here.
    pub live_a: Mask,
    /// The defender types live here.
    pub live_d: Mask,
    /// The node's arms: `arms[first..end]`.
    pub arms: std::ops::Range<usize>,
    /// The reply that leads here (`None` at the root).
    pub parent: Option<usize>,
}

/// One attack at a node.
#[derive(Clone, Debug)]
pub(crate) struct Arm {
    pub attack: Attack,
    /// The node it is played at.
    pub node: usize,
    /// The live attacker types that can afford it.
    pub afford: Mask,
    /// Its replies: `replies[first..end]`.
    pub replies: std::ops::Range<usize>,
}

/// One recovery in reply to an arm.
#[derive(Clone, Debug)]
pub(crate) struct Reply {
    pub recovered: EdgeSet,
    /// The arm it replies to.
    pub arm: usize,
    /// The live defender types that can afford it.
    pub afford: Mask,
    /// The stage payoff r of the step.
    pub payoff: f64,
    /// The node it leads to (`None` at the game's last step).
    pub child: Option<usize>,
}

/// The public tree of a game.
#[derive(Clone, Debug)]
pub struct PublicTree {
    pub(crate) nodes: Vec<Node>,
    pub(crate) arms: Vec<Arm>,
    pub(crate) replies: Vec<Reply>,
    /// Number of attacker and defender types (live or not).
    pub(crate) types: (usize, usize),
}

/// Where the tree's search is: the agents' states and every type's energy.
struct Position {
    x: Vec<f64>,
    e_a: Vec<Energy>,
    e_d: Vec<Energy>,
}

/// Bits of the listed types with positive probability.
pub(crate) fn mask_of(support: &[usize]) -> Mask {
    support.iter().fold(0, |m, &i| m | (1 << i))
}

/// An upper bound on the replies (steps) of the public tree of the game at
/// `x`, with the types' energies `e_a`, `e_d`, over the belief's support:
/// the sum over the support's type profiles of each complete game's tree
/// (the public tree's histories are those some profile can play).
#[must_use]
pub fn tree_size_bound(
    model: &Model,
    types: &Types,
    belief: &Belief,
    x: &[f64],
    e_a: &[Energy],
    e_d: &[Energy],
) -> f64 {
    let mut total = 0.0;
    for i in belief.attacker_support() {
        for j in belief.defender_support() {
            let profile = types.profile_model(model, i, j);
            total += estimate::brute_tree_size(&profile, &State { x: x.to_vec(), e_a: e_a[i], e_d: e_d[j] });
        }
    }
    total
}

impl PublicTree {
    /// Builds the tree of the game `model` (its horizon, graph and
    /// weights; the energy parameters come from `types`) from the states
    /// `x`, with the types' energies `e_a`, `e_d`, over the support of
    /// `belief`, counting one node per reply against `max_nodes`.
    ///
    /// # Errors
    /// [`SolveError::NodeBudget`] past `max_nodes` replies.
    pub(crate) fn build(
        model: &Model,
        types: &Types,
        belief: &Belief,
        x: &[f64],
        (e_a, e_d): (&[Energy], &[Energy]),
        max_nodes: u64,
    ) -> Result<Self, SolveError> {
        let attackers: Vec<Model> = (0..types.attacker.len()).map(|i| types.profile_model(model, i, 0)).collect();
        let defenders: Vec<Model> = (0..types.defender.len()).map(|j| types.profile_model(model, 0, j)).collect();
        let mut builder = Builder {
            model,
            attackers: &attackers,
            defenders: &defenders,
            tree: PublicTree {
                nodes: Vec::new(),
                arms: Vec::new(),
                replies: Vec::new(),
                types: (types.attacker.len(), types.defender.len()),
            },
            max_nodes,
        };
        let root = Position { x: x.to_vec(), e_a: e_a.to_vec(), e_d: e_d.to_vec() };
        let live = (mask_of(&belief.attacker_support()), mask_of(&belief.defender_support()));
        builder.node(&root, live, None, model.horizon)?;
        Ok(builder.tree)
    }

    /// Replies (steps) in the tree.
    #[must_use]
    pub fn size(&self) -> usize {
        self.replies.len()
    }

    /// The arms of `node`, as indices.
    pub(crate) fn arms_of(&self, node: usize) -> std::ops::Range<usize> {
        self.nodes[node].arms.clone()
    }

    /// The step a reply plays.
    pub(crate) fn actions(&self, reply: usize) -> StepActions {
        let r = &self.replies[reply];
        StepActions::of(self.arms[r.arm].attack, r.recovered)
    }
}

struct Builder<'a> {
    model: &'a Model,
    attackers: &'a [Model],
    defenders: &'a [Model],
    tree: PublicTree,
    max_nodes: u64,
}

/// The indices of the set bits of `mask`.
pub(crate) fn members(mask: Mask) -> impl Iterator<Item = usize> {
    (0..64).filter(move |i| mask >> i & 1 == 1)
}

impl Builder<'_> {
    /// Adds the node at `at` with `steps` steps left; returns its index.
    fn node(
        &mut self,
        at: &Position,
        (live_a, live_d): (Mask, Mask),
        parent: Option<usize>,
        steps: usize,
    ) -> Result<usize, SolveError> {
        let index = self.tree.nodes.len();
        self.tree.nodes.push(Node { live_a, live_d, arms: 0..0, parent });
        // Every attack some live type affords, in (S, N) order.
        let mut attacks: BTreeMap<(EdgeSet, EdgeSet), Mask> = BTreeMap::new();
        for i in members(live_a) {
            for attack in self.attackers[i].attacks::<EdgeSet>(at.e_a[i]) {
                *attacks.entry((attack.strong, attack.normal)).or_default() |= 1 << i;
            }
        }
        let first = self.tree.arms.len();
        for (&(strong, normal), &afford) in &attacks {
            self.tree.arms.push(Arm { attack: Attack { strong, normal }, node: index, afford, replies: 0..0 });
        }
        let end = self.tree.arms.len();
        self.tree.nodes[index].arms = first..end;
        let mut next = State { x: Vec::new(), e_a: Energy::ZERO, e_d: Energy::ZERO };
        let here = State { x: at.x.clone(), e_a: Energy::ZERO, e_d: Energy::ZERO };
        for arm in first..end {
            let (attack, afford_a) = (self.tree.arms[arm].attack, self.tree.arms[arm].afford);
            let mut replies: BTreeMap<EdgeSet, Mask> = BTreeMap::new();
            for j in members(live_d) {
                for recovered in self.defenders[j].defenses::<EdgeSet>(attack.normal, at.e_d[j]) {
                    *replies.entry(recovered).or_default() |= 1 << j;
                }
            }
            let first_reply = self.tree.replies.len();
            let mut children = Vec::new();
            for (&recovered, &afford_d) in &replies {
                if self.tree.replies.len() as u64 >= self.max_nodes {
                    return Err(SolveError::NodeBudget {
                        solver: "exact",
                        max_nodes: self.max_nodes,
                        advice: "the public tree of the game with private types has more steps; lower game.horizon, \
                                 list fewer types, or raise game.max_nodes",
                    });
                }
                let outcome = self.model.apply(&here, StepActions::of(attack, recovered), &mut next);
                self.tree.replies.push(Reply { recovered, arm, afford: afford_d, payoff: outcome.payoff, child: None });
                if steps > 1 {
                    let (mut e_a, mut e_d) = (at.e_a.clone(), at.e_d.clone());
                    spend((self.attackers, self.defenders), (&mut e_a, &mut e_d), &StepActions::of(attack, recovered));
                    children.push(Position { x: next.x.clone(), e_a, e_d });
                }
            }
            self.tree.arms[arm].replies = first_reply..self.tree.replies.len();
            for (reply, child) in (first_reply..).zip(&children) {
                let live = (afford_a, self.tree.replies[reply].afford);
                let node = self.node(child, live, Some(reply), steps - 1)?;
                self.tree.replies[reply].child = Some(node);
            }
        }
        Ok(index)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn members_lists_set_bits() {
        assert_eq!(members(0b1011).collect::<Vec<_>>(), vec![0, 1, 3]);
        assert_eq!(mask_of(&[0, 2]), 0b101);
    }
}
