//! The bounded solver: play on networks the exact search cannot finish,
//! with a certified bracket on every game's value (the game of paper
//! Sec. 4 with the attacker restricted; docs/MODEL.md, "The bounded
//! solver").
//!
//! Each game is played as a restricted game: the attacker may jam only the
//! edges of a candidate set C chosen by [`candidates`], the defender answers
//! exactly, and [`Exact`] solves that game exactly. Its value L is a lower
//! bound on the value V of the whole game: at each of its positions the
//! attacker maximises over a subset of its moves, and (by induction over
//! the steps left) every position it leads to is worth at most what it is
//! worth in the whole game, while the defender's options are the same. The
//! upper bound U comes from a relaxation of the whole game,
//! [`Model::game_upper_bound`]. So L <= V <= U; the path played is the
//! restricted game's equilibrium path. The bracket needs a zero-sum game
//! (in a general-sum one, restricting a player does not bound its value).
//!
//! With `game.gap`, `game.time_limit` or `game.node_limit` the search is
//! anytime ([`Anytime`]): each game starts from the game with no candidate
//! edges (a lower bound and a legal path for a few nodes), widens its
//! candidate set from C to 2C, 4C, ... edges up to all m, each level
//! within the limits, keeps the best lower bound found (with its path),
//! and stops once the gap target is met, a limit is reached, or every edge
//! is a candidate (then the restricted game is the whole game, solved
//! exactly). After the first level, the deep upper bound's search also
//! proves lower ends of the first-step outcomes the attacker can force
//! (strong jams only, so that the defender has no reply): the best of
//! them, played and the rest of the game solved over every edge, is a
//! lower bound too, and replaces the level's when larger.

use crate::bits::{Bits, EdgeSet};
use crate::game::bound::room;
use crate::game::{Model, State, StepActions};
use crate::solver::budget::SolveError;
use crate::solver::exact::Exact;
pub use crate::solver::solve::DEFAULT_CANDIDATES;
use crate::solver::solve::{
    Anytime, Bracket, DEFAULT_NODE_ADVICE, Feature, Limits, Preflight, Session, Setting, Solution, SolveOptions,
    Solver, SolverInfo, Stop,
};
use crate::solver::upper::{Forced, deep_upper};

/// The most nodes the deep upper bound takes per game without the anytime
/// search (with it, its limits apply).
pub const DEEP_NODES: u64 = 1_000_000;

/// The bounded solver.
#[derive(Clone, Copy, Debug, Default)]
pub struct Bounded;

/// The bounded solver's declaration: zero-sum games on one clock only (its
/// bracket needs a zero-sum game, and it has no sessions); it reads
/// `game.candidates` and the anytime search's `game.gap`,
/// `game.time_limit` and `game.node_limit`, and runs the exact solver's preflight on the
/// restricted game.
pub const INFO: SolverInfo = SolverInfo {
    name: "bounded",
    description: "the attacker restricted to candidate edges, with a certified bracket on each game's value",
    note: "the attacker restricted to candidate edges, with a certified bracket on each game's value",
    limits: Limits {
        refuses: &[Feature::NonUniform, Feature::GeneralSum],
        scope: "brackets the value of zero-sum games with uniform horizons only",
    },
    reads: &[Setting::Candidates, Setting::Gap, Setting::TimeLimit, Setting::NodeLimit],
    preflight: Preflight::FirstGame,
    node_advice: DEFAULT_NODE_ADVICE,
    make: || Box::new(Bounded),
};

/// The attacker's candidate edges for the game at `root`, at most `cap` of
/// them (docs/MODEL.md, "The bounded solver"). With J the most edges the
/// attacker can jam at one step of the game (all its energy saved until
/// the last step):
/// 1. **edges of small cuts**, up to half of `cap`: first the bridges (an
///    edge whose removal alone splits the network), the ones whose
///    removal lowers the index c the most first; then, agent by agent, the
///    edges that isolate an agent of degree at most J, cheapest agent (least
///    degree) first, ties to the agent farthest from the mean state, while
///    they fit;
/// 2. **edges between far-apart states**, until `cap` edges are chosen:
///    the largest pull a_ij |x_i - x_j| + a_ji |x_j - x_i| first.
///
/// Remaining ties go to the lower edge or agent number. With `cap >= m`
/// every edge is a candidate, and the restricted game is the whole game.
#[must_use]
pub fn candidates(model: &Model, root: &State, cap: usize) -> EdgeSet {
    let graph = &model.graph;
    let m = graph.m();
    let all: EdgeSet = graph.all_edges();
    if cap >= m {
        return all;
    }
    let x = &root.x;
    let mut chosen = EdgeSet::EMPTY;
    let mut count = 0;
    let cut_slots = cap / 2;
    // Bridges, the largest split first.
    let mut bridges: Vec<(i64, usize)> = (0..m)
        .filter_map(|e| {
            let (index, groups) = model.group_index(all & !EdgeSet::bit(e));
            (groups > 1).then_some((index, e))
        })
        .collect();
    bridges.sort_unstable();
    for &(_, e) in &bridges {
        if count < cut_slots {
            chosen |= EdgeSet::bit(e);
            count += 1;
        }
    }
    // Agents cheap to isolate.
    let reach = model.max_jammed(model.attacker_energy_saving(root.e_a, model.horizon.saturating_sub(1) as u64));
    let mut incident = vec![EdgeSet::EMPTY; graph.n()];
    for (e, &(i, j)) in graph.edges().iter().enumerate() {
        incident[i] |= EdgeSet::bit(e);
        incident[j] |= EdgeSet::bit(e);
    }
    #[expect(clippy::cast_precision_loss, reason = "n is small")]
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    let mut agents: Vec<usize> = (0..graph.n()).collect();
    agents.sort_by(|&u, &v| {
        let (du, dv) = (incident[u].count(), incident[v].count());
        du.cmp(&dv).then((x[v] - mean).abs().total_cmp(&(x[u] - mean).abs())).then(u.cmp(&v))
    });
    for &agent in &agents {
        let edges = incident[agent];
        let degree = edges.count() as usize;
        if degree == 0 || degree > reach {
            continue;
        }
        let new = (edges & !chosen).count() as usize;
        if count + new <= cut_slots {
            chosen |= edges;
            count += new;
        }
    }
    // Far-apart states.
    let mut pulls: Vec<(f64, usize)> = graph
        .edges()
        .iter()
        .enumerate()
        .filter(|&(e, _)| !chosen.contains(e))
        .map(|(e, &(i, j))| {
            let (w, back) = graph.weight_pair(e);
            (w * (x[i] - x[j]).abs() + back * (x[j] - x[i]).abs(), e)
        })
        .collect();
    pulls.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    for &(_, e) in pulls.iter().take(cap - count) {
        chosen |= EdgeSet::bit(e);
    }
    chosen
}

impl Bounded {
    /// The restricted game of the game at `root`.
    fn restricted(model: &Model, root: &State, cap: usize) -> Model {
        Model { attackable: Some(candidates(model, root, cap)), ..model.clone() }
    }

    /// The anytime search of the game at `root` (docs/MODEL.md, "The
    /// bounded solver"): first the game with no candidate edges (the
    /// attacker jamming nothing), whose value is a lower bound and whose
    /// path is a legal play; then candidate levels C, 2C, 4C, ... up to all
    /// m edges, each solved exactly within what is left of the node limit
    /// and of the node budget, and stopped at the time limit. The gap
    /// target and the limits are checked after each level; a level cut
    /// short by the node limit or the time limit ends the search with the
    /// levels before it (none: the no-jamming bracket). The first level
    /// cut short by the game's own node or memory budget fails the solve.
    fn widen(
        model: &Model,
        root: &State,
        options: SolveOptions<'_>,
        anytime: Anytime,
        mut relaxed: f64,
    ) -> Result<Solution, SolveError> {
        let clock = std::time::Instant::now();
        let time_limit = anytime
            .time_limit
            .and_then(|limit| std::time::Duration::try_from_secs_f64(limit).ok())
            .and_then(|limit| clock.checked_add(limit));
        let m = model.m();
        let mut cap = options.candidates.max(1);
        // The attacker jamming nothing: a few nodes a step.
        let quiet = Self::restricted(model, root, 0);
        let mut best = Exact.solve(&quiet, root, SolveOptions { deadline: None, ..options }).map_err(renamed)?;
        let mut nodes = best.nodes;
        if let Some(monitor) = options.monitor {
            monitor.report_bracket(best.value, relaxed.max(best.value));
        }
        let mut levels = 0;
        let stop = loop {
            if anytime.node_limit.is_some_and(|limit| nodes >= limit) {
                break Stop::Nodes;
            }
            let restricted = Self::restricted(model, root, cap);
            let whole = restricted.attackable_count() == m;
            // What is left of the game's budget, and of the node limit.
            let left = options.max_nodes.saturating_sub(nodes);
            let budget = anytime.node_limit.map_or(left, |limit| left.min(limit.saturating_sub(nodes)));
            let level_options = SolveOptions { max_nodes: budget, deadline: time_limit, ..options };
            let solution = match Exact.solve(&restricted, root, level_options) {
                Ok(solution) => solution,
                Err(error) => match Stop::of(&error, &level_options) {
                    Some(_) if levels == 0 && !Self::limited(&error, budget, left, options.max_nodes) => {
                        return Err(renamed(error));
                    }
                    Some(Stop::Nodes) => {
                        nodes = nodes.saturating_add(budget);
                        break Stop::Nodes;
                    }
                    Some(stop) => break stop,
                    None => return Err(renamed(error)),
                },
            };
            levels += 1;
            nodes = nodes.saturating_add(solution.nodes);
            // The first level's game contains the no-jamming one (ties go to
            // the level); a later level replaces the best only with a larger
            // L.
            let replaces = if levels == 1 { solution.value >= best.value } else { solution.value > best.value };
            if whole || replaces {
                best = solution;
            }
            let lower = best.value;
            if whole {
                break Stop::Exact;
            }
            if let Some(monitor) = options.monitor {
                monitor.report_bracket(lower, relaxed.max(lower));
            }
            if levels == 1 {
                // The deep upper bound, lowered until it meets the gap target,
                // and the forced first step it finds best.
                let gap = anytime.gap.filter(|&g| g > 0.0).unwrap_or(0.0);
                let mut budget = options.max_nodes.saturating_sub(nodes);
                if let Some(limit) = anytime.node_limit {
                    budget = budget.min(limit.saturating_sub(nodes));
                }
                let deep_options = SolveOptions { max_nodes: budget, deadline: time_limit, ..options };
                if let Some(deep) = deep_upper(model, root, lower, gap, deep_options)? {
                    relaxed = relaxed.min(deep.upper);
                    nodes = nodes.saturating_add(deep.nodes);
                    let budget = budget.saturating_sub(deep.nodes);
                    let forced_options = SolveOptions { max_nodes: budget, deadline: time_limit, ..options };
                    if let Some(forced) = Self::forced(model, root, deep.forced, lower, forced_options)? {
                        nodes = nodes.saturating_add(forced.nodes);
                        if forced.value > best.value {
                            best = forced;
                            if let Some(monitor) = options.monitor {
                                monitor.report_bracket(best.value, relaxed.max(best.value));
                            }
                        }
                    }
                }
            }
            let lower = best.value;
            let gap = Bracket { lower, upper: relaxed.max(lower), stopped_by: None, levels, first_over: false }.gap();
            if anytime.gap.is_some_and(|target| target > 0.0 && gap <= target) {
                break Stop::Gap;
            }
            if anytime.node_limit.is_some_and(|limit| nodes >= limit) {
                break Stop::Nodes;
            }
            if anytime.time_limit.is_some_and(|limit| clock.elapsed().as_secs_f64() >= limit) {
                break Stop::Time;
            }
            cap = cap.saturating_mul(2).min(m);
        };
        let mut solution = best;
        let lower = solution.value;
        let upper = if stop == Stop::Exact { lower } else { relaxed.max(lower) };
        if let Some(monitor) = options.monitor {
            monitor.report_bracket(lower, upper);
        }
        let first_over = levels == 0 && matches!(stop, Stop::Nodes | Stop::Time);
        solution.nodes = nodes;
        solution.bracket = Some(Bracket { lower, upper, stopped_by: Some(stop), levels, first_over });
        Ok(solution)
    }

    /// The forced first step `forced` of the deep upper bound played, and
    /// the rest of the game solved exactly: its value is a lower bound on
    /// the game's (docs/MODEL.md, "The bounded solver"). When only the
    /// first step of the path is asked for, the rest's value alone is
    /// searched (above the proven lower end; that end itself when the
    /// search meets a limit). `None` when it cannot beat `lower`, or when a
    /// longer path is asked for and the rest's search meets a node budget,
    /// the deadline or its memory budget (the lower bound stays as it is).
    ///
    /// # Errors
    /// An interruption by the monitor.
    fn forced(
        model: &Model,
        root: &State,
        forced: Option<Forced>,
        lower: f64,
        options: SolveOptions<'_>,
    ) -> Result<Option<Solution>, SolveError> {
        let Some(forced) = forced.filter(|forced| forced.lower > lower) else {
            return Ok(None);
        };
        let first = StepActions { strong: forced.removed, normal: EdgeSet::EMPTY, recovered: EdgeSet::EMPTY };
        let mut next = root.clone();
        let stage = model.apply(root, first, &mut next);
        let rest = Model { horizon: model.horizon - 1, ..model.clone() };
        let (path, rest_value, nodes) = if options.path_steps <= 1 {
            // V' is proven at least `alpha`: a fail-soft search above it
            // returns V' itself.
            let alpha = forced.lower - stage.payoff;
            match Exact::window(&rest, &next, alpha - room(alpha), f64::INFINITY, options) {
                Ok((value, nodes)) => (vec![first], value.max(alpha), nodes),
                Err(error) if Stop::of(&error, &options).is_some() => (vec![first], alpha, options.max_nodes),
                Err(error) => return Err(error),
            }
        } else {
            let rest_options = SolveOptions { path_steps: options.path_steps - 1, ..options };
            match Exact.solve(&rest, &next, rest_options) {
                Ok(solved) => {
                    let mut path = vec![first];
                    path.extend(solved.path.into_iter().take(options.path_steps.min(model.horizon) - 1));
                    (path, solved.value, solved.nodes)
                }
                Err(error) if Stop::of(&error, &rest_options).is_some() => return Ok(None),
                Err(error) => return Err(error),
            }
        };
        // Both are lower bounds on the game's value; the proven end is also
        // what the monitor was shown.
        let value = (stage.payoff + rest_value).max(forced.lower);
        Ok(Some(Solution { path, value, defender_value: -value + 0.0, nodes, bracket: None }))
    }

    /// True when a level's search, run within `budget` nodes, failed with
    /// `error` because of the node limit or the time limit rather than the
    /// game's own node budget `max_nodes` (`left` of it for the level) or
    /// its memory budget: a deadline, or a node budget below `left` (a
    /// branching refused only when it fits `max_nodes`, as the game's own
    /// budget would refuse it too).
    fn limited(error: &SolveError, budget: u64, left: u64, max_nodes: u64) -> bool {
        #[expect(clippy::cast_precision_loss, reason = "a budget comparison")]
        match error {
            SolveError::Interrupted => true,
            SolveError::NodeBudget { .. } => budget < left,
            SolveError::TooManyNodes { estimate, .. } => budget < left && *estimate <= max_nodes as f64,
            _ => false,
        }
    }

    fn check(model: &Model) -> Result<(), SolveError> {
        if model.is_zero_sum() { Ok(()) } else { Err(INFO.unsupported(Feature::GeneralSum)) }
    }
}

/// An error of the exact search of a restricted game, as the bounded
/// solver's: its name, and the candidate count among the advice.
fn renamed(error: SolveError) -> SolveError {
    let advise = |advice: String| format!("lower game.candidates, or {advice}");
    match error {
        SolveError::TooManyNodes { estimate, max_nodes, basis, advice, .. } => {
            SolveError::TooManyNodes { solver: "bounded", estimate, max_nodes, basis, advice: advise(advice) }
        }
        SolveError::NodeBudget { max_nodes, .. } => {
            SolveError::NodeBudget { solver: INFO.name, max_nodes, advice: INFO.node_advice }
        }
        SolveError::MemoryBudget { what, needed, max_memory, advice, .. } => {
            SolveError::MemoryBudget { solver: "bounded", what, needed, max_memory, advice: advise(advice) }
        }
        other => other,
    }
}

impl Solver for Bounded {
    fn info(&self) -> &'static SolverInfo {
        &INFO
    }

    fn solve(&self, model: &Model, root: &State, options: SolveOptions<'_>) -> Result<Solution, SolveError> {
        Self::check(model)?;
        if let Some(monitor) = options.monitor {
            monitor.clear_bracket();
        }
        let upper = model
            .game_upper_bound(root)
            .ok_or(SolveError::Unsupported { solver: "bounded", what: "negative payoff weights a or b" })?;
        if options.anytime.is_on() {
            return Self::widen(model, root, options, options.anytime, upper);
        }
        let restricted = Self::restricted(model, root, options.candidates);
        let whole = restricted.attackable_count() == model.m();
        let mut solution = Exact.solve(&restricted, root, options).map_err(renamed)?;
        let lower = solution.value;
        let mut upper = upper;
        if let Some(monitor) = options.monitor {
            monitor.report_bracket(lower, upper.max(lower));
        }
        if !whole {
            let budget = options.max_nodes.saturating_sub(solution.nodes).min(DEEP_NODES);
            let options = SolveOptions { max_nodes: budget, ..options };
            if let Some(deep) = deep_upper(model, root, lower, 0.0, options)? {
                upper = upper.min(deep.upper);
                solution.nodes = solution.nodes.saturating_add(deep.nodes);
            }
        }
        // Every edge a candidate: the restricted game is the whole game.
        let upper = if whole { lower } else { upper.max(lower) };
        if let Some(monitor) = options.monitor {
            monitor.report_bracket(lower, upper);
        }
        solution.bracket = Some(Bracket { lower, upper, stopped_by: None, levels: 0, first_over: false });
        Ok(solution)
    }

    fn session<'a>(
        &self,
        _model: &'a Model,
        _root: &State,
        _options: SolveOptions<'a>,
    ) -> Result<Box<dyn Session + 'a>, SolveError> {
        Err(INFO.unsupported(Feature::NonUniform))
    }

    fn preflight(&self, model: &Model, root: &State, options: SolveOptions<'_>) -> Result<Vec<String>, SolveError> {
        Self::check(model)?;
        let restricted = Self::restricted(model, root, options.candidates);
        Exact::check_memory(&restricted, root, options).map_err(renamed)?;
        let estimate = Exact::estimate(&restricted, root, options).map_err(renamed)?;
        // The anytime search's limits bound a long level; without them, a
        // long restricted game is worth a warning of its own.
        if options.anytime.is_on() {
            return Ok(Vec::new());
        }
        Ok(estimate
            .map(|estimate| {
                format!(
                    "{} (the game restricted to {} candidate edges); consider a lower game.candidates, or \
                     game.node_limit or game.time_limit (the anytime search)",
                    estimate.text(),
                    restricted.attackable_count()
                )
            })
            .into_iter()
            .collect())
    }
}
