//! Play of a solved game with private types (docs/MODEL.md, "Incomplete
//! information", "Play"): the true type's move is drawn from its
//! equilibrium strategy with the run's random stream, and the public
//! belief is updated by Bayes' rule with every type's probability of the
//! move seen.

use crate::rng::SplitMix64;

use super::lp::BayesSolution;
use super::tree::{Mask, members};
use super::types::update;

/// Draws one of `options` (indices) with the probabilities `probability`
/// gives them: the first whose cumulative probability passes a uniform
/// draw, never one of probability 0.
fn draw(options: impl Iterator<Item = usize>, probability: impl Fn(usize) -> f64, rng: &mut SplitMix64) -> usize {
    let u = rng.next_f64();
    let mut cumulative = 0.0;
    let mut last = None;
    for option in options {
        let p = probability(option);
        if p <= 0.0 {
            continue;
        }
        cumulative += p;
        last = Some(option);
        if u < cumulative {
            return option;
        }
    }
    // Round-off left the cumulative sum just under the draw.
    last.expect("a strategy gives some move positive probability")
}

impl BayesSolution {
    /// The attack attacker type `truth` plays at `node`: an arm index.
    pub(crate) fn draw_attack(&self, node: usize, truth: usize, rng: &mut SplitMix64) -> usize {
        draw(self.tree.arms_of(node), |u| self.attack_probability(u, truth), rng)
    }

    /// The reply defender type `truth` plays to arm `arm`: a reply index.
    pub(crate) fn draw_reply(&self, arm: usize, truth: usize, rng: &mut SplitMix64) -> usize {
        draw(self.tree.arms[arm].replies.clone(), |r| self.reply_probability(r, truth), rng)
    }

    /// The attacker belief after arm `arm` is seen.
    pub(crate) fn observe_attack(&self, arm: usize, belief: &mut [f64]) {
        let live: Mask = self.tree.nodes[self.tree.arms[arm].node].live_a;
        let likelihood = likelihoods(belief.len(), live, |i| self.attack_probability(arm, i));
        update(belief, &likelihood);
    }

    /// The defender belief after reply `reply` is seen.
    pub(crate) fn observe_reply(&self, reply: usize, belief: &mut [f64]) {
        let arm = self.tree.replies[reply].arm;
        let live: Mask = self.tree.nodes[self.tree.arms[arm].node].live_d;
        let likelihood = likelihoods(belief.len(), live, |j| self.reply_probability(reply, j));
        update(belief, &likelihood);
    }

    /// The node a reply leads to.
    pub(crate) fn child(&self, reply: usize) -> Option<usize> {
        self.tree.replies[reply].child
    }

    /// The step a reply plays.
    pub(crate) fn actions(&self, reply: usize) -> crate::game::StepActions {
        self.tree.actions(reply)
    }
}

/// Each type's probability of the move seen (0 for a type not live).
fn likelihoods(count: usize, live: Mask, probability: impl Fn(usize) -> f64) -> Vec<f64> {
    let mut out = vec![0.0; count];
    for i in members(live) {
        out[i] = probability(i);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_skip_moves_of_probability_zero() {
        let p = [0.0, 0.25, 0.0, 0.75];
        let mut rng = SplitMix64::new(3);
        for _ in 0..200 {
            let k = draw(0..4, |i| p[i], &mut rng);
            assert!(k == 1 || k == 3, "drew {k}");
        }
    }

    #[test]
    fn bayes_rule_zeroes_types_that_never_play_the_move() {
        let mut belief = vec![0.5, 0.25, 0.25];
        update(&mut belief, &[0.5, 0.0, 1.0]);
        assert!((belief[0] - 0.5).abs() < 1e-15 && belief[1] == 0.0 && (belief[2] - 0.5).abs() < 1e-15);
    }
}
