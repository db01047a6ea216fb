//! The exact solver users run: the same equilibrium as brute force, found
//! with less work (paper Sec. 4; MODEL.md's tie-break).
//!
//! Sound reductions over brute force:
//! - outcome merging: the subtree after a step depends only on the removed
//!   edge set R = S + (N \ D) and on both costs, so within one attacker node
//!   each distinct (R, cost_A, cost_D) is searched once;
//! - shallow cut-off: once the defender has a reply worth no more to the
//!   attacker than the attacker's best move so far, the rest of that move's
//!   replies cannot change the attacker's value.
//!
//! Values are the same floats as brute force's (same additions in the same
//! order, and max/min are exact), and the path is read off with the same
//! tie-break code, so both agree action for action.

use std::collections::HashMap;

use crate::energy::Energy;
use crate::game::{Model, State, StepActions};
use crate::graph::EdgeSet;
use crate::solver::{Solution, SolveError, Solver, Values, equilibrium_path, estimate, step_value};

/// The fast exact solver.
#[derive(Clone, Copy, Debug, Default)]
pub struct Exact;

struct Search {
    nodes: u64,
    max_nodes: u64,
}

impl Search {
    fn over_budget(&self, estimate: f64) -> SolveError {
        SolveError::BudgetExceeded { solver: "exact", estimate, max_nodes: self.max_nodes }
    }
}

impl Values for Search {
    fn attacker_value(&mut self, model: &Model, state: &State, steps_left: usize) -> Result<f64, SolveError> {
        let branching = estimate::attack_count(model, state.e_a);
        #[expect(clippy::cast_precision_loss, reason = "a budget comparison")]
        if branching > self.max_nodes as f64 {
            return Err(self.over_budget(branching));
        }
        let mut merged: HashMap<(EdgeSet, Energy, Energy), f64> = HashMap::new();
        let mut next = state.clone();
        let mut best = f64::NEG_INFINITY;
        for attack in model.attacks(state.e_a) {
            let attack_cost = model.attack_cost(attack);
            let mut reply = f64::INFINITY;
            for recovered in model.defenses(attack.normal, state.e_d) {
                let actions = StepActions { strong: attack.strong, normal: attack.normal, recovered };
                let key = (actions.removed(), attack_cost, model.defense_cost(recovered));
                let v = if let Some(&v) = merged.get(&key) {
                    v
                } else {
                    let v = step_value(self, model, state, actions, steps_left, &mut next)?;
                    merged.insert(key, v);
                    v
                };
                reply = reply.min(v);
                if reply <= best {
                    break;
                }
            }
            best = best.max(reply);
        }
        Ok(best)
    }

    fn nodes(&self) -> u64 {
        self.nodes
    }

    fn count_node(&mut self) -> Result<(), SolveError> {
        self.nodes += 1;
        if self.nodes > self.max_nodes {
            #[expect(clippy::cast_precision_loss, reason = "reporting only")]
            return Err(self.over_budget(self.nodes as f64));
        }
        Ok(())
    }
}

impl Solver for Exact {
    fn name(&self) -> &'static str {
        "exact"
    }

    fn solve(&self, model: &Model, root: &State, max_nodes: u64) -> Result<Solution, SolveError> {
        let mut search = Search { nodes: 0, max_nodes };
        let (path, value) = equilibrium_path(&mut search, model, root)?;
        Ok(Solution { path, value, nodes: search.nodes() })
    }
}
