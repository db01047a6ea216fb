//! Brute force: the paper's exhaustive enumeration (Sec. 4), the reference
//! every other solver is checked against.
//!
//! Every affordable (S, N) of the attacker and every affordable D of the
//! defender is tried at every step of the horizon; values are combined by
//! backward induction (max for the attacker, min for the defender).

use std::marker::PhantomData;

use crate::bits::{Bits, EdgeSet, with_width};
use crate::game::{Attack, Model, State};
use crate::solver::budget::{Meter, SolveError, count_text};
use crate::solver::estimate;
use crate::solver::general::plain::Plain;
use crate::solver::solve::{
    Pair, Session, Solution, SolveOptions, Solver, Values, attacker_choice, check_move_lists, defender_choice,
    defender_value, equilibrium_path, solve_path,
};

/// The exhaustive reference solver.
#[derive(Clone, Copy, Debug, Default)]
pub struct Brute;

struct Search<'m, B> {
    meter: Meter<'m>,
    width: PhantomData<B>,
}

impl<B: Bits> Values<B> for Search<'_, B> {
    fn attacker_value(&mut self, model: &Model, state: &State, steps_left: usize) -> Result<f64, SolveError> {
        let mut next = state.clone();
        let mut best = f64::NEG_INFINITY;
        for attack in model.attacks::<B>(state.e_a) {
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
struct BruteSession<'a, B> {
    model: &'a Model,
    search: Search<'a, B>,
}

impl<B: Bits> Session for BruteSession<'_, B> {
    fn attack(&mut self, state: &State, steps: usize) -> Result<(Attack, Pair), SolveError> {
        self.search.meter.renew();
        let mut next = state.clone();
        let (attack, value) = attacker_choice(&mut self.search, self.model, state, steps, &mut next)?;
        self.search.meter.publish()?;
        Ok((attack.to(), Pair { attacker: value, defender: -value + 0.0 }))
    }

    fn reply(&mut self, state: &State, attack: Attack, steps: usize) -> Result<EdgeSet, SolveError> {
        self.search.meter.renew();
        let mut next = state.clone();
        let recovered = defender_choice(&mut self.search, self.model, state, attack.to(), steps, &mut next)?;
        self.search.meter.publish()?;
        Ok(recovered.to())
    }

    fn nodes(&self) -> u64 {
        self.search.meter.nodes()
    }
}

/// Bytes one listed attack takes: every depth lists the attacks of the
/// position searched there; the positions of the equilibrium path also
/// score them with their tie-break keys.
fn bytes_per_move<B: Bits>(depth: usize, path_steps: usize) -> usize {
    let listed = std::mem::size_of::<Attack<B>>();
    let scored = 2 * listed + std::mem::size_of::<(crate::game::AttackKey<B>, f64)>();
    if depth < path_steps { listed + scored } else { listed }
}

impl Brute {
    /// [`Solver::solve`] with edge sets of width `B`.
    fn solve_as<B: Bits>(model: &Model, root: &State, options: SolveOptions<'_>) -> Result<Solution, SolveError> {
        // The path is read off by re-searching the subtrees it passes
        // through, which costs a fraction more than one tree.
        let meter =
            Meter::new("brute", options.max_nodes, options.monitor).allowing(options.max_nodes.saturating_mul(2));
        if !model.is_zero_sum() {
            let mut search = Plain::<B> { model, meter, width: PhantomData };
            let solution = solve_path(&mut search, model, root, options.path_steps)?;
            search.meter.publish()?;
            return Ok(solution);
        }
        let mut search = Search::<B> { meter, width: PhantomData };
        let (path, value) = equilibrium_path(&mut search, model, root, options.path_steps)?;
        search.meter.publish()?;
        let path = path.into_iter().map(crate::game::StepActions::to).collect();
        Ok(Solution { path, value, defender_value: -value + 0.0, nodes: search.nodes(), bracket: None })
    }

    /// [`Solver::session`] with edge sets of width `B`.
    fn session_as<'a, B: Bits>(model: &'a Model, options: SolveOptions<'a>) -> Box<dyn Session + 'a> {
        let meter = Meter::new("brute", options.max_nodes, options.monitor);
        if model.is_zero_sum() {
            Box::new(BruteSession::<B> { model, search: Search { meter, width: PhantomData } })
        } else {
            Box::new(Plain::<B> { model, meter, width: PhantomData })
        }
    }
}

impl Solver for Brute {
    fn name(&self) -> &'static str {
        "brute"
    }

    fn solve(&self, model: &Model, root: &State, options: SolveOptions<'_>) -> Result<Solution, SolveError> {
        self.preflight(model, root, options)?;
        with_width!(model.m(), B => Self::solve_as::<B>(model, root, options))
    }

    fn session<'a>(
        &self,
        model: &'a Model,
        root: &State,
        options: SolveOptions<'a>,
    ) -> Result<Box<dyn Session + 'a>, SolveError> {
        self.preflight(model, root, options)?;
        with_width!(model.m(), B => Ok(Self::session_as::<B>(model, options)))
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
        with_width!(model.m(), B => check_move_lists("brute", model, root, options, |depth| {
            bytes_per_move::<B>(depth, options.path_steps)
        }))
        .map(|_| ())
    }
}
