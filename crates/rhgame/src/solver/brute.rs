//! Brute force: the paper's exhaustive enumeration (Sec. 4), the reference
//! every other solver is checked against.
//!
//! Every affordable (S, N) of the attacker and every affordable D of the
//! defender is tried at every step of the horizon; values are combined by
//! backward induction (max for the attacker, min for the defender).

use std::marker::PhantomData;

use crate::bits::{Bits, EdgeSet, with_width};
use crate::game::{Attack, Model, State, StepActions};
use crate::solver::budget::{Meter, SolveError, count_text};
use crate::solver::estimate;
use crate::solver::general::plain::Plain;
use crate::solver::solve::{
    Limits, Pair, Preflight, Session, Solution, SolveOptions, Solver, SolverInfo, check_move_lists, solve_path,
};

/// The exhaustive reference solver.
#[derive(Clone, Copy, Debug, Default)]
pub struct Brute;

/// What to change when brute force is too slow.
const ADVICE: &str = "use solver = \"exact\" (the same equilibrium, far fewer nodes), a shorter game.horizon or \
                      fewer edges, or raise game.max_nodes if you can wait";

/// Brute force's declaration: every game form; its preflight, a count of
/// the tree, is cheap enough to repeat before every game.
pub const INFO: SolverInfo = SolverInfo {
    name: "brute",
    description: "exhaustive enumeration of every move of both players, the reference",
    note: "the reference",
    limits: Limits::NONE,
    reads: &[],
    preflight: Preflight::EachGame,
    node_advice: ADVICE,
    make: || Box::new(Brute),
};

/// A backward-induction value function: what a brute-force-shaped search
/// provides so that [`equilibrium_path`] can read off the tie-broken path.
trait Values<B: Bits> {
    /// The attacker's utility over the rest of the game from `state`, with
    /// `steps_left >= 1` steps to go, both players playing the equilibrium.
    fn attacker_value(&mut self, model: &Model, state: &State, steps_left: usize) -> Result<f64, SolveError>;

    /// Nodes visited so far.
    fn nodes(&self) -> u64;

    /// Counts one node, failing past the budget.
    fn count_node(&mut self) -> Result<(), SolveError>;
}

/// The value of playing `actions` at `state`: its stage payoff plus the
/// equilibrium value of the rest of the game. Shared by the value search
/// and the path read off it, so that both add the same floats in the same
/// order.
fn step_value<B: Bits, V: Values<B>>(
    values: &mut V,
    model: &Model,
    state: &State,
    actions: StepActions<B>,
    steps_left: usize,
    next: &mut State,
) -> Result<f64, SolveError> {
    values.count_node()?;
    let outcome = model.apply(state, actions, next);
    if steps_left > 1 {
        let rest = values.attacker_value(model, next, steps_left - 1)?;
        Ok(outcome.payoff + rest)
    } else {
        Ok(outcome.payoff)
    }
}

/// Reads the equilibrium path off a value function: at every step the
/// attacker's tie-broken best move, then the defender's tie-broken reply.
fn equilibrium_path<B: Bits, V: Values<B>>(
    values: &mut V,
    model: &Model,
    root: &State,
    path_steps: usize,
) -> Result<(Vec<StepActions<B>>, f64), SolveError> {
    let h = model.horizon;
    let mut state = root.clone();
    let mut next = root.clone();
    let mut path = Vec::with_capacity(h);
    let mut root_value = None;
    for played in 0..path_steps.clamp(1, h) {
        let steps_left = h - played;
        let (attack, value) = attacker_choice(values, model, &state, steps_left, &mut next)?;
        root_value.get_or_insert(value);
        let recovered = defender_choice(values, model, &state, attack, steps_left, &mut next)?;
        let actions = StepActions { strong: attack.strong, normal: attack.normal, recovered };
        path.push(actions);
        model.apply(&state, actions, &mut next);
        std::mem::swap(&mut state, &mut next);
    }
    Ok((path, root_value.unwrap_or(0.0)))
}

/// The attacker's tie-broken best move at `state` with `steps_left` steps
/// to go, and its value.
fn attacker_choice<B: Bits, V: Values<B>>(
    values: &mut V,
    model: &Model,
    state: &State,
    steps_left: usize,
    next: &mut State,
) -> Result<(Attack<B>, f64), SolveError> {
    let rich_a = model.attacker_rich(state.e_a, steps_left);
    let attacks: Vec<Attack<B>> = model.attacks(state.e_a);
    let mut scored = Vec::with_capacity(attacks.len());
    for &attack in &attacks {
        let v = defender_value(values, model, state, attack, steps_left, next)?;
        scored.push((model.attack_key(attack, rich_a), v));
    }
    let (ia, value) = model.choose_max(&scored).expect("the empty attack is always affordable");
    Ok((attacks[ia], value))
}

/// The defender's tie-broken best reply to `attack` at `state`.
fn defender_choice<B: Bits, V: Values<B>>(
    values: &mut V,
    model: &Model,
    state: &State,
    attack: Attack<B>,
    steps_left: usize,
    next: &mut State,
) -> Result<B, SolveError> {
    let rich_d = model.defender_rich(state.e_d, steps_left);
    let defenses: Vec<_> = model.defenses(attack.normal, state.e_d).collect();
    let mut scored = Vec::with_capacity(defenses.len());
    for &recovered in &defenses {
        let actions = StepActions { strong: attack.strong, normal: attack.normal, recovered };
        let v = step_value(values, model, state, actions, steps_left, next)?;
        scored.push((Model::defense_key(recovered, rich_d), v));
    }
    let (id, _) = model.choose_min(&scored).expect("the empty recovery is always affordable");
    Ok(defenses[id])
}

/// The defender's equilibrium value (the attacker's utility it concedes)
/// after the attacker played `attack`.
fn defender_value<B: Bits, V: Values<B>>(
    values: &mut V,
    model: &Model,
    state: &State,
    attack: Attack<B>,
    steps_left: usize,
    next: &mut State,
) -> Result<f64, SolveError> {
    let mut best = f64::INFINITY;
    for recovered in model.defenses(attack.normal, state.e_d) {
        let actions = StepActions { strong: attack.strong, normal: attack.normal, recovered };
        best = best.min(step_value(values, model, state, actions, steps_left, next)?);
    }
    Ok(best)
}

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
        let mut next = state.clone();
        let (attack, value) = attacker_choice(&mut self.search, self.model, state, steps, &mut next)?;
        self.search.meter.publish()?;
        Ok((attack.to(), Pair { attacker: value, defender: -value + 0.0 }))
    }

    fn reply(&mut self, state: &State, attack: Attack, steps: usize) -> Result<EdgeSet, SolveError> {
        let mut next = state.clone();
        let recovered = defender_choice(&mut self.search, self.model, state, attack.to(), steps, &mut next)?;
        self.search.meter.publish()?;
        Ok(recovered.to())
    }

    fn nodes(&self) -> u64 {
        self.search.meter.nodes()
    }

    fn next_game(&mut self) {
        self.search.meter.next_game();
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
        // through, which costs a fraction more than one tree; those nodes
        // are the game's too, and count against its budget.
        let meter = Meter::new(INFO.name, INFO.node_advice, options.max_nodes, options.monitor);
        if !model.is_zero_sum() {
            let mut search = Plain::<B> { model, meter, width: PhantomData };
            let solution = solve_path(&mut search, model, root, options.path_steps)?;
            search.meter.publish()?;
            return Ok(solution);
        }
        let mut search = Search::<B> { meter, width: PhantomData };
        let (path, value) = equilibrium_path(&mut search, model, root, options.path_steps)?;
        search.meter.publish()?;
        let path = path.into_iter().map(StepActions::to).collect();
        Ok(Solution { path, value, defender_value: -value + 0.0, nodes: search.nodes(), bracket: None })
    }

    /// [`Solver::session`] with edge sets of width `B`.
    fn session_as<'a, B: Bits>(model: &'a Model, options: SolveOptions<'a>) -> Box<dyn Session + 'a> {
        let meter = Meter::new(INFO.name, INFO.node_advice, options.max_nodes, options.monitor);
        if model.is_zero_sum() {
            Box::new(BruteSession::<B> { model, search: Search { meter, width: PhantomData } })
        } else {
            Box::new(Plain::<B> { model, meter, width: PhantomData })
        }
    }
}

impl Solver for Brute {
    fn info(&self) -> &'static SolverInfo {
        &INFO
    }

    fn solve(&self, model: &Model, root: &State, options: SolveOptions<'_>) -> Result<Solution, SolveError> {
        with_width!(model.m(), B => Self::solve_as::<B>(model, root, options))
    }

    fn session<'a>(
        &self,
        model: &'a Model,
        _root: &State,
        options: SolveOptions<'a>,
    ) -> Result<Box<dyn Session + 'a>, SolveError> {
        with_width!(model.m(), B => Ok(Self::session_as::<B>(model, options)))
    }

    fn preflight(&self, model: &Model, root: &State, options: SolveOptions<'_>) -> Result<Vec<String>, SolveError> {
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
                advice: ADVICE.to_string(),
            });
        }
        with_width!(model.m(), B => check_move_lists("brute", model, root, options, |depth| {
            bytes_per_move::<B>(depth, options.path_steps)
        }))
        .map(|_| Vec::new())
    }
}
