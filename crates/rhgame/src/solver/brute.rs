//! Brute force: the paper's exhaustive enumeration (Sec. 4), the reference
//! every other solver is checked against.
//!
//! Every affordable (S, N) of the attacker and every affordable D of the
//! defender is tried at every step of the horizon; values are combined by
//! backward induction (max for the attacker, min for the defender).

use crate::game::{Model, State};
use crate::solver::{Solution, SolveError, SolveOptions, Solver, Values, defender_value, equilibrium_path, estimate};

/// The exhaustive reference solver.
#[derive(Clone, Copy, Debug, Default)]
pub struct Brute;

struct Search {
    nodes: u64,
    max_nodes: u64,
}

impl Values for Search {
    fn attacker_value(&mut self, model: &Model, state: &State, steps_left: usize) -> Result<f64, SolveError> {
        let mut next = state.clone();
        let mut best = f64::NEG_INFINITY;
        for attack in model.attacks(state.e_a) {
            best = best.max(defender_value(self, model, state, attack, steps_left, &mut next)?);
        }
        Ok(best)
    }

    fn nodes(&self) -> u64 {
        self.nodes
    }

    fn count_node(&mut self) -> Result<(), SolveError> {
        self.nodes += 1;
        if self.nodes > self.max_nodes {
            return Err(SolveError::ran_out("brute", self.nodes, self.max_nodes));
        }
        Ok(())
    }
}

impl Solver for Brute {
    fn name(&self) -> &'static str {
        "brute"
    }

    fn solve(&self, model: &Model, root: &State, options: SolveOptions) -> Result<Solution, SolveError> {
        let max_nodes = options.max_nodes;
        let tree = estimate::brute_tree_size(model, root);
        #[expect(clippy::cast_precision_loss, reason = "a budget comparison")]
        if tree > max_nodes as f64 {
            return Err(SolveError::BudgetExceeded { solver: "brute", estimate: tree, max_nodes });
        }
        // The path is read off by re-searching the subtrees it passes
        // through, which costs a fraction more than one tree.
        let mut search = Search { nodes: 0, max_nodes: max_nodes.saturating_mul(2) };
        let (path, value) = equilibrium_path(&mut search, model, root, options.path_steps)?;
        Ok(Solution { path, value, nodes: search.nodes() })
    }
}
