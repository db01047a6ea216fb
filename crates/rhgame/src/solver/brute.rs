//! Brute force: the paper's exhaustive enumeration (Sec. 4), the reference
//! every other solver is checked against.
//!
//! Every affordable (S, N) of the attacker and every affordable D of the
//! defender is tried at every step of the horizon; values are combined by
//! backward induction (max for the attacker, min for the defender).

use crate::game::Attack;
use crate::game::{Model, State};
use crate::graph::EdgeSet;
use crate::solver::general::plain::Plain;
use crate::solver::{
    Meter, Pair, Session, Solution, SolveError, SolveOptions, Solver, Values, attacker_choice, check_move_lists,
    count_text, defender_choice, defender_value, equilibrium_path, estimate,
};

/// The exhaustive reference solver.
#[derive(Clone, Copy, Debug, Default)]
pub struct Brute;

struct Search<'m> {
    meter: Meter<'m>,
}

impl Values for Search<'_> {
    fn attacker_value(&mut self, model: &Model, state: &State, steps_left: usize) -> Result<f64, SolveError> {
        let mut next = state.clone();
        let mut best = f64::NEG_INFINITY;
        for attack in model.attacks(state.e_a) {
            best = best.max(defender_value(self, model, state, attack, steps_left, &mut next)?);
        }
        Ok(best)
    }

    fn nodes(&self) -> u64 {
        self.meter.nodes()
    }

    fn count_node(&mut self) -> Result<(), SolveError> {
        self.meter.count()
    }
}

/// A brute-force session: every question searched afresh.
struct BruteSession<'a> {
    model: &'a Model,
    search: Search<'a>,
}

impl Session for BruteSession<'_> {
    fn attack(&mut self, state: &State, steps: usize) -> Result<(Attack, Pair), SolveError> {
        self.search.meter.renew();
        let mut next = state.clone();
        let (attack, value) = attacker_choice(&mut self.search, self.model, state, steps, &mut next)?;
        self.search.meter.publish()?;
        Ok((attack, Pair { attacker: value, defender: -value + 0.0 }))
    }

    fn reply(&mut self, state: &State, attack: Attack, steps: usize) -> Result<EdgeSet, SolveError> {
        self.search.meter.renew();
        let mut next = state.clone();
        let recovered = defender_choice(&mut self.search, self.model, state, attack, steps, &mut next)?;
        self.search.meter.publish()?;
        Ok(recovered)
    }

    fn nodes(&self) -> u64 {
        self.search.meter.nodes()
    }
}

/// Bytes one listed attack takes: every depth lists the attacks of the
/// position searched there; the positions of the equilibrium path also
/// score them with their tie-break keys.
fn bytes_per_move(depth: usize, path_steps: usize) -> usize {
    let listed = std::mem::size_of::<crate::game::Attack>();
    let scored = 2 * listed + std::mem::size_of::<(crate::game::AttackKey, f64)>();
    if depth < path_steps { listed + scored } else { listed }
}

impl Solver for Brute {
    fn name(&self) -> &'static str {
        "brute"
    }

    fn solve(&self, model: &Model, root: &State, options: SolveOptions<'_>) -> Result<Solution, SolveError> {
        self.preflight(model, root, options)?;
        // The path is read off by re-searching the subtrees it passes
        // through, which costs a fraction more than one tree.
        let meter =
            Meter::new("brute", options.max_nodes, options.monitor).allowing(options.max_nodes.saturating_mul(2));
        if !model.is_zero_sum() {
            let mut search = Plain { model, meter };
            let solution = crate::solver::solve_path(&mut search, model, root, options.path_steps)?;
            search.meter.publish()?;
            return Ok(solution);
        }
        let mut search = Search { meter };
        let (path, value) = equilibrium_path(&mut search, model, root, options.path_steps)?;
        search.meter.publish()?;
        Ok(Solution { path, value, defender_value: -value + 0.0, nodes: search.nodes() })
    }

    fn session<'a>(
        &self,
        model: &'a Model,
        root: &State,
        options: SolveOptions<'a>,
    ) -> Result<Box<dyn Session + 'a>, SolveError> {
        self.preflight(model, root, options)?;
        let meter = Meter::new("brute", options.max_nodes, options.monitor);
        if model.is_zero_sum() {
            Ok(Box::new(BruteSession { model, search: Search { meter } }))
        } else {
            Ok(Box::new(Plain { model, meter }))
        }
    }

    fn preflight(&self, model: &Model, root: &State, options: SolveOptions<'_>) -> Result<(), SolveError> {
        let (tree, exact) = estimate::brute_tree(model, root);
        #[expect(clippy::cast_precision_loss, reason = "a budget comparison")]
        if tree > options.max_nodes as f64 {
            let basis = if exact {
                "the size of this game's tree".to_string()
            } else {
                format!("a bound on the size of this game's tree, {} steps deep", count_text(model.horizon as f64))
            };
            return Err(SolveError::TooManyNodes {
                solver: "brute",
                estimate: tree,
                max_nodes: options.max_nodes,
                basis,
                advice: "use solver = \"exact\" (the same equilibrium, far fewer nodes), a shorter game.horizon or \
                         fewer edges, or raise game.max_nodes if you can wait"
                    .to_string(),
            });
        }
        check_move_lists("brute", model, root, options, |depth| bytes_per_move(depth, options.path_steps)).map(|_| ())
    }
}
