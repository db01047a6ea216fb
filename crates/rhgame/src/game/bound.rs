//! Upper bounds on the last step of a game, for branch and bound: part of
//! the rules, since only the rules know the payoff (paper Sec. 3's
//! r = a z - b c, Sec. 2's dynamics).
//!
//! At the last step energy has no further value, and the stage payoff of
//! removing the edge set U is r(U) = a z(U) - b c(U), with a, b >= 0. Two
//! facts make r cheap to bound over every superset of a partial U:
//! - x' is affine in the indicator of U: x' = x'_full + sum over e in U of
//!   g_e, where x'_full is the step with no edge removed and g_e undoes
//!   edge e's pull: a_ij (x_i - x_j) at agent i and a_ji (x_j - x_i) at
//!   agent j. For any constant m, z_c(x') <= n ||x' - m||^2 (the mean of
//!   x' minimises the right side; with symmetric weights it is the mean m
//!   of x), a quadratic in U whose pair terms <g_e, g_e'> vanish unless e
//!   and e' share an agent: a bound on adding at most s edges is the sum
//!   of the s largest positive marginal gains, where an edge's gain counts
//!   its own terms and only its s - 1 largest positive pair terms (it
//!   meets at most s - 1 other added edges). The graph Laplacian's z is at most
//!   z_c (L_c - L_G is a Laplacian), so the same bound serves both. When z
//!   measures x\[k\] (`model.z_state = "current"`) it does not depend on U.
//! - -c(U) never decreases as U grows, for every index of
//!   [`GroupIndex`]; its maximum over |U| = k is tabulated by enumeration
//!   where that is cheap, and bounded elsewhere by the cuts the parts of
//!   G minus U need ([`Model::negative_index_entry`]).
//!
//! For the general-sum search's shallow pruning, `SumCap` bounds the sum
//! U^A + U^D that a step can add (docs/MODEL.md, "General-sum utilities").

use std::collections::BTreeMap;
use std::sync::{Arc, Mutex, PoisonError};

use rayon::prelude::*;

use crate::bits::{Bits, EdgeSet, SubsetBlock, Subsets, binomial, with_width};
use crate::energy::Energy;
use crate::game::{GroupIndex, Model, State, ZState};
use crate::graph::{BridgeSides, flow_tree};
use crate::payoff::{ZLaplacian, state_difference};

/// Room for the rounding of the float sums that formed `value`: a bound
/// padded by it stays sound.
pub(crate) fn room(value: f64) -> f64 {
    1e-9 * value.abs().max(1.0)
}

/// Blocks a walk over removed sets is cut into to share it among threads
/// (whatever their number).
const PIECES: f64 = 64.0;

/// The quadratic model of z_c around the current states, in buffers that
/// a search reuses from one last-step position to the next.
#[derive(Default)]
struct Quadratic {
    n: f64,
    /// States after a step with no edge removed, minus the mean of x.
    base: Vec<f64>,
    /// Per edge e = (i, j): g_e at i and at j.
    coef: Vec<(f64, f64)>,
    symmetric: bool,
    ends: Vec<(usize, usize)>,
    /// Per agent, its edges.
    incident: Vec<Vec<usize>>,
    /// The adjacent edges e' with <g_e, g_e'> > 0 of each edge e, in edge
    /// order: `pairs[starts[e]..starts[e + 1]]`.
    pairs: Vec<(usize, f64)>,
    starts: Vec<usize>,
    /// Scratch: the edges adjacent to one edge.
    adjacent: Vec<usize>,
}

impl Quadratic {
    /// The model at states `x`, in the buffers of the last one.
    fn reset(&mut self, model: &Model, x: &[f64]) {
        let graph = &model.graph;
        let n = x.len();
        if self.ends.as_slice() != graph.edges() {
            self.ends = graph.edges().to_vec();
            self.incident = vec![Vec::new(); n];
            for (e, &(i, j)) in self.ends.iter().enumerate() {
                self.incident[i].push(e);
                self.incident[j].push(e);
            }
        }
        #[expect(clippy::cast_precision_loss, reason = "n is small")]
        let nf = n as f64;
        self.n = nf;
        self.symmetric = graph.reverse_weights().is_none();
        let mean = x.iter().sum::<f64>() / nf;
        self.base.resize(n, 0.0);
        with_width!(graph.m(), B => crate::dynamics::consensus_step(graph, x, graph.all_edges::<B>(), &mut self.base));
        for v in &mut self.base {
            *v -= mean;
        }
        self.coef.clear();
        self.coef.extend(self.ends.iter().enumerate().map(|(e, &(i, j))| {
            let (w, w_back) = graph.weight_pair(e);
            (w * (x[i] - x[j]), -(w_back * (x[i] - x[j])))
        }));
        let (ends, coef) = (&self.ends, &self.coef);
        let entry = |e: usize, v: usize| {
            let (i, j) = ends[e];
            if v == i {
                coef[e].0
            } else if v == j {
                coef[e].1
            } else {
                0.0
            }
        };
        self.pairs.clear();
        self.starts.clear();
        for (e, &(i, j)) in ends.iter().enumerate() {
            self.starts.push(self.pairs.len());
            self.adjacent.clear();
            self.adjacent.extend(self.incident[i].iter().chain(&self.incident[j]).copied().filter(|&f| f != e));
            self.adjacent.sort_unstable();
            let from = self.pairs.len();
            for &f in &self.adjacent {
                let inner = entry(e, i) * entry(f, i) + entry(e, j) * entry(f, j);
                if inner > 0.0 {
                    self.pairs.push((f, inner));
                }
            }
            // Largest first, so that the largest few are a prefix.
            self.pairs[from..].sort_by(|p, q| q.1.total_cmp(&p.1).then(p.0.cmp(&q.0)));
        }
        self.starts.push(self.pairs.len());
    }

    fn add(&self, v: &mut [f64], e: usize) {
        let (i, j) = self.ends[e];
        v[i] += self.coef[e].0;
        v[j] += self.coef[e].1;
    }

    /// A bound on what `edge` adds to z when it joins the removed set whose
    /// vector is `vector` together with at most `partners` other edges of
    /// `rest`: its own terms, and its largest `partners` positive pair
    /// terms <g_e, g_e'> with edges e' of `rest` (each edge of an added set
    /// meets at most that many others of it).
    fn gain<B: Bits>(&self, vector: &[f64], edge: usize, rest: B, partners: usize) -> f64 {
        let (from, to) = self.ends[edge];
        let (ci, cj) = self.coef[edge];
        let pair: f64 = self.pairs[self.starts[edge]..self.starts[edge + 1]]
            .iter()
            .filter(|&&(other, _)| rest.contains(other))
            .take(partners)
            .map(|&(_, p)| p)
            .sum();
        if self.symmetric {
            2.0 * ci * (vector[from] - vector[to]) + 2.0 * ci * ci + pair
        } else {
            2.0 * (ci * vector[from] + cj * vector[to]) + ci * ci + cj * cj + pair
        }
    }

    /// The positive gains of the edges of `rest` joining the set whose
    /// vector is `v` with at most `partners` others, largest first, into
    /// `gains`.
    fn sorted_gains<B: Bits>(&self, v: &[f64], rest: B, partners: usize, gains: &mut Vec<f64>) {
        gains.clear();
        for e in rest.edges() {
            let g = self.gain(v, e, rest, partners);
            if g > 0.0 {
                gains.push(g);
            }
        }
        gains.sort_unstable_by(|a, b| b.total_cmp(a));
    }

    /// A bound on z over the removed sets of an attack of `strong` strong
    /// and `normal` normal jams, added to the set whose vector is `v`, when
    /// the defender recovers `recovered` of the normal ones, given `gains`
    /// ([`Quadratic::sorted_gains`] for at least as many partners as such a
    /// removed set has edges besides one). With u_1 >= u_2 >= ... those
    /// gains (zero past the last), the removed set's z is at most
    /// n (||v||^2 + the sum of u over its edges), and against the reply
    /// that recovers the normal jams of the largest u, the attacker does
    /// best with its strong jams on u_1..u_s and its normal ones on the
    /// next k: n (||v||^2 + u_1 + ... + u_s + u_(s+d+1) + ... + u_(s+k)).
    /// The defender's best reply is no worse for it than that one.
    fn z_upper_split(&self, v: &[f64], gains: &[f64], (strong, normal, recovered): (usize, usize, usize)) -> f64 {
        let kept = gains.iter().take(strong).sum::<f64>()
            + gains.iter().skip(strong + recovered).take(normal.saturating_sub(recovered)).sum::<f64>();
        let norm: f64 = v.iter().map(|t| t * t).sum();
        self.n * (norm + kept)
    }

    fn z_upper<B: Bits>(&self, v: &[f64], rest: B, slots: usize, gains: &mut Vec<f64>) -> f64 {
        // The `slots` largest positive gains.
        gains.clear();
        let partners = slots.saturating_sub(1);
        for e in rest.edges() {
            let g = self.gain(v, e, rest, partners);
            if g > 0.0 {
                gains.push(g);
            }
        }
        // Only the largest `slots` are summed: select them, then sort those
        // few, so that they are added in the same order as by a full sort.
        if gains.len() > slots {
            gains.select_nth_unstable_by(slots, |a, b| b.total_cmp(a));
            gains.truncate(slots);
        }
        gains.sort_unstable_by(|a, b| b.total_cmp(a));
        let norm: f64 = v.iter().map(|t| t * t).sum();
        self.n * (norm + gains.iter().sum::<f64>())
    }
}

/// What a table of [`IndexTable`] depends on.
#[derive(PartialEq, Eq)]
struct TableKey {
    n: usize,
    edges: Vec<(usize, usize)>,
    index: GroupIndex,
}

/// The first entries of the table of the largest -c(U) over removed sets
/// with at most k edges, k = 0, 1, ... (non-decreasing in k; by
/// enumeration where that is cheap, else by
/// [`Model::negative_index_entry`]; each entry the same however far the
/// table is built), and what the cut bound has found so far, kept so that
/// the table can be built further.
#[derive(Clone, Default)]
struct IndexTable {
    entries: Vec<i64>,
    cuts: Option<CutBound>,
}

/// What the cut bound on -c ([`Model::negative_index_entry`]) keeps from
/// one entry to the next: G's edge connectivity lambda, least degree
/// delta and flow-tree bound ([`Model::tree_boundaries`]), and the least
/// boundaries of connected parts found by walking the removed sets of
/// 0, 1, 2, ... edges ([`Model::walk_boundaries`]) as far as the entries
/// so far needed.
#[derive(Clone)]
struct CutBound {
    lambda: usize,
    delta: usize,
    tree: Vec<usize>,
    /// The least boundary found of a connected part of each size.
    least: Vec<usize>,
    /// The removed sets of 0..`levels` edges are walked: every connected
    /// part with a boundary of at most `levels` edges is found.
    levels: usize,
    /// The removed sets walked so far, and the most that may be.
    walked: f64,
    cap: f64,
}
impl IndexTable {
    /// Adds the entries up to size `sizes` (at most m) of `model`'s table.
    fn extend(&mut self, model: &Model, sizes: usize) {
        let graph = &model.graph;
        let m = graph.m();
        let mut previous = self.entries.last().copied().unwrap_or(i64::MIN);
        // Sizes whose sets are few are always enumerated; the others while
        // the sets walked fit the cap together.
        let mut left = enumeration_cap(graph.n(), m);
        for k in 0..=sizes.min(m) {
            let sets = binomial(m as u64, k as u64);
            let enumerate = sets <= FEW_SETS || sets <= left;
            if sets > FEW_SETS && enumerate {
                left -= sets;
            }
            if k < self.entries.len() {
                continue;
            }
            let value = if enumerate {
                let k32 = u32::try_from(k).unwrap_or(u32::MAX);
                with_width!(m, B => {
                    let all: B = graph.all_edges();
                    SubsetBlock::split(all, k32, binomial(m as u64, k as u64) / PIECES)
                        .into_par_iter()
                        .with_max_len(1)
                        .map(|block| block.sets().map(|u| -model.group_index(all & !u).0).max().unwrap_or(0))
                        .max()
                        .unwrap_or(0)
                })
            } else {
                let cuts = self.cuts.get_or_insert_with(|| model.cut_bound(boundary_cap(graph.n(), m)));
                model.negative_index_entry(k, cuts)
            };
            previous = previous.max(value);
            self.entries.push(previous);
        }
    }
}

/// The most work, in removed sets times agents and edges, that
/// [`IndexTable::extend`] spends enumerating removed sets (each set's
/// groups cost about n + m).
/// Once per network and index in a process: about a second on a network
/// of 78 edges, where the table then holds every removed set of up to 4.
const ENUMERATION_WORK: f64 = 3.5e8;

/// The most work, in removed sets times agents and edges, that
/// [`Model::walk_boundaries`] spends finding the least boundaries of
/// connected parts (one depth-first search per removed set): once per
/// network and index in a process, and only as far as the entries a game
/// reads need (the removed sets of up to k - 1 edges for entry k); about
/// 4 s on two cores on a network of 77 agents and 254 edges, where every
/// set of up to 3 edges is walked and the boundaries of up to 4 are known.
const BOUNDARY_WORK: f64 = 1.0e9;

/// The most removed sets of one size that [`Model::walk_boundaries`]
/// walks: on narrow networks the sizes past it are many cheap sets whose
/// boundaries tighten the bound too little to repay them.
const LEVEL_SETS: f64 = 3.0e6;

/// Removed sets of one size few enough to enumerate whatever the cap.
const FEW_SETS: f64 = 2.0e5;

/// The most removed sets of `m` edges over `n` agents an enumeration may
/// walk within [`ENUMERATION_WORK`].
fn enumeration_cap(n: usize, m: usize) -> f64 {
    ENUMERATION_WORK / per_set(n, m)
}

/// The most removed sets of `m` edges over `n` agents that
/// [`Model::walk_boundaries`] may walk within [`BOUNDARY_WORK`].
fn boundary_cap(n: usize, m: usize) -> f64 {
    BOUNDARY_WORK / per_set(n, m)
}

/// The work of one removed set of `m` edges over `n` agents.
#[expect(clippy::cast_precision_loss, reason = "a budget")]
fn per_set(n: usize, m: usize) -> f64 {
    (n + m).max(1) as f64
}

/// The most removed sets of a first step over which
/// [`Model::game_upper_bound`] takes its bound one step deeper.
const EXPANDED_SETS: f64 = 2.0e4;

/// Bounds on z at each step of a game ([`Model::game_upper_bound`]).
struct StageZ {
    /// At the first step, by the most edges it removes.
    first: Vec<f64>,
    /// At the first step, for each of the root's relaxed moves (in the
    /// order of [`Model::relaxed_moves`]), at most `first` of its removed
    /// edges.
    first_moves: Vec<f64>,
    /// At step t >= 1 (index t).
    later: Vec<f64>,
}

/// How z is bounded at a last-step position.
enum ZBound {
    /// z depends on the removed set: the quadratic model.
    Quadratic,
    /// z measures the current states: a constant.
    Constant(f64),
}

/// An upper bound on the attacker's stage payoff at a last-step position
/// over every removed set that grows a partial one, with the vector the
/// bound tracks for the partial set. A search keeps one and resets it at
/// each position ([`Model::last_step_bound`]).
pub(crate) struct LastStepBound {
    z: ZBound,
    quadratic: Quadratic,
    a: f64,
    b: f64,
    /// The largest -c over removed sets of each size.
    negative_c: Arc<[i64]>,
}

impl Default for LastStepBound {
    fn default() -> Self {
        LastStepBound {
            z: ZBound::Constant(0.0),
            quadratic: Quadratic::default(),
            a: 0.0,
            b: 0.0,
            negative_c: Arc::from([]),
        }
    }
}

impl LastStepBound {
    /// Writes the vector of the empty removed set into `v`.
    pub(crate) fn start(&self, v: &mut Vec<f64>) {
        v.clear();
        if let ZBound::Quadratic = self.z {
            v.extend_from_slice(&self.quadratic.base);
        }
    }

    /// Updates `v` for edge `e` joining the removed set.
    pub(crate) fn add(&self, v: &mut [f64], e: usize) {
        if let ZBound::Quadratic = self.z {
            self.quadratic.add(v, e);
        }
    }

    /// A guide for ordering the edges: how much removing `e` alone may add
    /// to z.
    pub(crate) fn gain<B: Bits>(&self, v: &[f64], e: usize, rest: B) -> f64 {
        match self.z {
            ZBound::Quadratic => self.quadratic.gain(v, e, rest, usize::MAX),
            ZBound::Constant(_) => 0.0,
        }
    }

    /// What edge `e` adds to z when it joins the set whose vector is `v`
    /// together with at most `partners` other edges of `rest` (its own
    /// terms and its largest `partners` positive pair terms; 0 when z is a
    /// constant): z over such an added set is at most n (||v||^2 + the sum
    /// of these over its edges).
    pub(crate) fn partner_gain<B: Bits>(&self, v: &[f64], e: usize, rest: B, partners: usize) -> f64 {
        match self.z {
            ZBound::Quadratic => self.quadratic.gain(v, e, rest, partners),
            ZBound::Constant(_) => 0.0,
        }
    }

    /// The bound on r over removed sets of at most `grown` edges whose z is
    /// at most n (`norm` + `gains`), `norm` the squared norm of the vector
    /// of the set they grow and `gains` a bound on what their added edges
    /// add ([`LastStepBound::partner_gain`]).
    pub(crate) fn upper_from(&self, norm: f64, gains: f64, grown: usize) -> f64 {
        let z = match self.z {
            ZBound::Quadratic => self.quadratic.n * (norm + gains),
            ZBound::Constant(z) => z,
        };
        self.a * z + self.b * f64::from(i32::try_from(self.negative_c[grown]).unwrap_or(i32::MAX))
    }

    /// An upper bound on r over the removed sets that add at most `slots`
    /// edges of `rest` to the set whose vector is `v`, and have at most
    /// `grown` edges in all (`scratch` holds the gains meanwhile).
    pub(crate) fn upper<B: Bits>(&self, v: &[f64], rest: B, slots: usize, grown: usize, scratch: &mut Vec<f64>) -> f64 {
        let z = match self.z {
            ZBound::Quadratic => self.quadratic.z_upper(v, rest, slots, scratch),
            ZBound::Constant(z) => z,
        };
        self.a * z + self.b * f64::from(i32::try_from(self.negative_c[grown]).unwrap_or(i32::MAX))
    }
}

impl Model {
    /// Resets `bound` to the last-step bound at states `x`, given the table
    /// [`Model::shared_negative_index_table`]; false when the payoff admits none
    /// (a search then evaluates every move).
    pub(crate) fn last_step_bound(&self, x: &[f64], negative_c: &Arc<[i64]>, bound: &mut LastStepBound) -> bool {
        if !self.is_zero_sum() || self.a < 0.0 || self.b < 0.0 || negative_c.len() != self.m() + 1 {
            return false;
        }
        bound.z = match self.reading.z_state {
            ZState::Next => {
                bound.quadratic.reset(self, x);
                ZBound::Quadratic
            }
            ZState::Current => ZBound::Constant(self.state_difference(x)),
        };
        (bound.a, bound.b) = (self.a, self.b);
        if !Arc::ptr_eq(&bound.negative_c, negative_c) {
            bound.negative_c = Arc::clone(negative_c);
        }
        true
    }

    /// A sound upper bound on the attacker's equilibrium value of the game of
    /// `self.horizon` steps from `root` (docs/MODEL.md, "The bounded
    /// solver"), or `None` when the payoff admits none here (a general-sum
    /// game, a negative weight a or b).
    ///
    /// Two relaxations, each of which can only raise the value. First, the
    /// defender plays one fixed strategy, recovering as many of the normally
    /// jammed edges as it can afford at every step (against any one
    /// defender strategy the attacker gets at least its equilibrium value);
    /// then r normal and s strong jams remove s + max(0, r - d) edges, d the
    /// recoveries the defender affords. Second, each step's payoff is
    /// bounded on its own, given only how many edges it removes: a z + b (-c)
    /// with -c from the table of the largest -c by removed-set size and z
    /// bounded over the states the dynamics can reach. At the first step z is bounded by the
    /// quadratic model of the last-step bound; later, every agent's state
    /// stays in the hull of its neighbours' earlier states (the weights of
    /// an agent sum to less than 1), and with symmetric weights z_c never
    /// grows from one step to the next. The jams of each step are then
    /// chosen, over both players' exact energies, to make the sum largest.
    ///
    /// When the game has more than one step and the first step removes few
    /// enough edges, the bound is taken one step deeper: the largest, over
    /// every removed set R of the first step, of its exact stage payoff plus
    /// this bound on the rest of the game from the states and energies R
    /// leads to, taken deeper in turn while the removed sets of all the
    /// steps expanded number at most 20,000 (the attacker's
    /// value is at most that for its best first move against the fixed
    /// defender), and the smaller of the two bounds is returned.
    #[must_use]
    pub fn game_upper_bound(&self, root: &State) -> Option<f64> {
        if !self.is_zero_sum() || self.a < 0.0 || self.b < 0.0 {
            return None;
        }
        Some(self.upper_bound_within(root, &self.shared_negative_index_table(root), EXPANDED_SETS))
    }

    /// [`Model::game_upper_bound`], taken deeper while the removed sets
    /// expanded number at most `budget`.
    pub(crate) fn upper_bound_within(&self, root: &State, negative_c: &[i64], budget: f64) -> f64 {
        let stepwise = self.stepwise_upper_bound(root, negative_c);
        if self.horizon < 2 {
            return stepwise;
        }
        let classes = self.relaxed_moves(root.e_a, root.e_d);
        let most = classes.iter().map(|c| c.3).max().unwrap_or(0);
        let m = self.m();
        let sets: f64 = (0..=most).map(|r| binomial(m as u64, r as u64)).sum();
        if sets > budget {
            return stepwise;
        }
        let rest = Model { horizon: self.horizon - 1, ..self.clone() };
        let mut scratch = vec![0.0; root.x.len()];
        let mut best = f64::NEG_INFINITY;
        with_width!(m, B => {
            let all: B = self.graph.all_edges();
            for r in 0..=most {
                for removed in Subsets::new(all, u32::try_from(r).unwrap_or(u32::MAX)) {
                    let payoff = self.removal_payoff(&root.x, removed, &mut scratch);
                    for &(strong, normal, recovered, _) in classes.iter().filter(|c| c.3 == r) {
                        let (e_a, e_d) = self.next_energies(
                            root.e_a,
                            root.e_d,
                            self.attack_cost_of(strong, normal),
                            self.defense_cost_of(recovered),
                        );
                        let next = State { x: scratch.clone(), e_a, e_d };
                        let value = payoff + rest.upper_bound_within(&next, negative_c, budget / sets);
                        best = best.max(value);
                    }
                }
            }
        });
        stepwise.min(best + room(best))
    }

    /// The moves of one step against the defender that recovers all it can:
    /// (strong, normal, recovered, edges removed) for every affordable count.
    pub(crate) fn relaxed_moves(&self, e_a: Energy, e_d: Energy) -> Vec<(u64, u64, u64, usize)> {
        let recoveries = self.max_recoveries(e_d);
        let mut out = Vec::new();
        for strong in 0..=self.max_strong(e_a) {
            for normal in 0..=self.max_normal(e_a, strong) {
                let removed = strong + normal.saturating_sub(recoveries);
                out.push((strong, normal, normal.min(recoveries), usize::try_from(removed).unwrap_or(usize::MAX)));
            }
        }
        out
    }

    /// [`Model::game_upper_bound`] with every step bounded on its own.
    fn stepwise_upper_bound(&self, root: &State, negative_c: &[i64]) -> f64 {
        let h = self.horizon.max(1);
        let first_slots = self.relaxed_moves(root.e_a, root.e_d).iter().map(|m| m.3).max().unwrap_or(0);
        let root_moves = self.relaxed_moves(root.e_a, root.e_d);
        let stage_z = self.stage_z_bounds(&root.x, first_slots, &root_moves);
        let mut positions: BTreeMap<(Energy, Energy), f64> = BTreeMap::from([((root.e_a, root.e_d), 0.0)]);
        for t in 0..h {
            let mut next: BTreeMap<(Energy, Energy), f64> = BTreeMap::new();
            for (&(e_a, e_d), &so_far) in &positions {
                for (index, (strong, normal, recovered, removed)) in
                    self.relaxed_moves(e_a, e_d).into_iter().enumerate()
                {
                    // At t = 0 the only position is the root's: its moves.
                    let z = if t == 0 {
                        stage_z.first_moves[index].min(stage_z.first[removed.min(first_slots)])
                    } else {
                        stage_z.later[t]
                    };
                    let c = negative_c.get(removed).copied().unwrap_or(i64::MAX);
                    #[expect(clippy::cast_precision_loss, reason = "-c is at most n^2")]
                    let value = so_far + self.a * z + self.b * c as f64;
                    let after = self.next_energies(
                        e_a,
                        e_d,
                        self.attack_cost_of(strong, normal),
                        self.defense_cost_of(recovered),
                    );
                    let slot = next.entry(after).or_insert(f64::NEG_INFINITY);
                    *slot = slot.max(value);
                }
            }
            positions = next;
        }
        let top = positions.into_values().fold(f64::NEG_INFINITY, f64::max);
        #[expect(clippy::cast_precision_loss, reason = "h is small")]
        let margin = 1e-9 * top.abs().max(1.0) * h as f64;
        top + margin
    }

    /// Bounds on the z of each step of a game from states `x` (as
    /// [`Model::game_upper_bound`] describes): `first[r]` for the first
    /// step when it removes at most r <= `first_slots` edges, `later[t]`
    /// for step t >= 1 whatever it removes.
    fn stage_z_bounds(&self, x: &[f64], first_slots: usize, moves: &[(u64, u64, u64, usize)]) -> StageZ {
        let h = self.horizon.max(1);
        let mut quadratic = Quadratic::default();
        quadratic.reset(self, x);
        let base = quadratic.base.clone();
        let mut gains = Vec::new();
        let first_next: Vec<f64> = with_width!(self.m(), B => {
            let all: B = self.graph.all_edges();
            (0..=first_slots).map(|r| quadratic.z_upper(&base, all, r, &mut gains)).collect()
        });
        // One list of gains for every move: partners enough for the move
        // that removes the most.
        with_width!(self.m(), B => {
            let all: B = self.graph.all_edges();
            quadratic.sorted_gains(&base, all, first_slots.saturating_sub(1), &mut gains);
        });
        let count = |c: u64| usize::try_from(c).unwrap_or(usize::MAX);
        let first_moves: Vec<f64> = moves
            .iter()
            .map(|&(s, k, d, _)| quadratic.z_upper_split(&base, &gains, (count(s), count(k), count(d))))
            .collect();
        #[expect(clippy::cast_precision_loss, reason = "n is small")]
        let nf = x.len() as f64;
        let z0 = state_difference(&self.graph, ZLaplacian::Complete, x);
        let symmetric = self.graph.reverse_weights().is_none();
        // With symmetric weights z_c(x[1]) <= z_c(x[0]) whatever is removed.
        let first_next: Vec<f64> =
            if symmetric { first_next.into_iter().map(|z| z.min(z0)).collect() } else { first_next };
        let reach_first = first_next.last().copied().unwrap_or(z0);
        // after[t]: a bound on z_c(x[t]), t >= 1, from the hull of the
        // states each agent can reach in t steps.
        let mut after = vec![f64::INFINITY; h + 2];
        let mut neighbours = vec![Vec::new(); x.len()];
        for &(i, j) in self.graph.edges() {
            neighbours[i].push(j);
            neighbours[j].push(i);
        }
        let (mut lo, mut hi) = (x.to_vec(), x.to_vec());
        for (t, slot) in after.iter_mut().enumerate().skip(1) {
            let (prev_lo, prev_hi) = (lo.clone(), hi.clone());
            for (i, near) in neighbours.iter().enumerate() {
                for &j in near {
                    lo[i] = lo[i].min(prev_lo[j]);
                    hi[i] = hi[i].max(prev_hi[j]);
                }
            }
            let low = lo.iter().copied().fold(f64::INFINITY, f64::min);
            let high = hi.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let centre = f64::midpoint(low, high);
            let boxed = nf * lo.iter().zip(&hi).map(|(l, u)| (u - centre).max(centre - l).powi(2)).sum::<f64>();
            *slot = match (t, symmetric) {
                (1, _) => boxed.min(reach_first),
                (_, true) => boxed.min(reach_first).min(z0),
                (_, false) => boxed,
            };
        }
        match self.reading.z_state {
            ZState::Next => StageZ { first: first_next, first_moves, later: after[1..].to_vec() },
            ZState::Current => StageZ {
                first: vec![self.state_difference(x); first_slots + 1],
                first_moves: vec![f64::INFINITY; moves.len()],
                later: after,
            },
        }
    }

    /// The table of [`IndexTable`] as a game from `root` reads it: its
    /// entries for removed sets of up to the most edges the attacker can
    /// jam at one step of the game (all its energy saved until the last
    /// step), and no bound (`i64::MAX`) beyond them, where no position of
    /// the game reads. Those entries are computed once per network and index in a
    /// process (a run's games and a sweep's cases share them) and only as
    /// far as a game needs: a small cache of the most recent tables. The
    /// table a game gets depends only on the network, the index and the
    /// game, never on what ran before it.
    pub(crate) fn shared_negative_index_table(&self, root: &State) -> Arc<[i64]> {
        const KEPT: usize = 16;
        static TABLES: Mutex<Vec<(TableKey, Arc<IndexTable>)>> = Mutex::new(Vec::new());
        let m = self.m();
        let steps = u64::try_from(self.horizon.saturating_sub(1)).unwrap_or(u64::MAX);
        let sizes = self.max_jammed(self.attacker_energy_saving(root.e_a, steps)).min(m);
        let key = TableKey { n: self.graph.n(), edges: self.graph.edges().to_vec(), index: self.reading.index };
        let cached = {
            let mut tables = TABLES.lock().unwrap_or_else(PoisonError::into_inner);
            tables.iter().position(|(k, _)| *k == key).map(|pos| {
                let found = tables.remove(pos);
                let table = Arc::clone(&found.1);
                tables.push(found);
                table
            })
        };
        let table = match cached {
            Some(table) if table.entries.len() > sizes => table,
            // Built further from what is kept: the walks of the sizes
            // already in it, and the cut bound, are not done again.
            cached => {
                let mut table = cached.map_or_else(IndexTable::default, |kept| (*kept).clone());
                table.extend(self, sizes);
                let table = Arc::new(table);
                let mut tables = TABLES.lock().unwrap_or_else(PoisonError::into_inner);
                tables.retain(|(k, _)| *k != key);
                if tables.len() >= KEPT {
                    tables.remove(0);
                }
                tables.push((key, Arc::clone(&table)));
                table
            }
        };
        let mut out = table.entries[..=sizes].to_vec();
        out.resize(m + 1, i64::MAX);
        out.into()
    }

    /// The largest -c(U) over removed sets with at most k edges, for k =
    /// 0..=`sizes` (at most m), under `model.index` (non-decreasing in k):
    /// by enumeration where that is cheap, else by
    /// [`Model::negative_index_entry`]. Each entry is the same whatever
    /// `sizes`.
    #[cfg(test)]
    pub(crate) fn negative_index_table(&self, sizes: usize) -> Vec<i64> {
        let mut table = IndexTable::default();
        table.extend(self, sizes);
        table.entries
    }

    /// For each s = 0..=n, a lower bound on the edges of G joining any set
    /// of s agents to the rest, from a flow-equivalent tree of G
    /// ([`flow_tree`]): a set joined by d edges is crossed by no tree edge
    /// of weight above d (its ends are separated by those d edges), so it
    /// is a union of the components of the tree's edges of weight above
    /// d, and s is a sum of their sizes. The bound for s is the least
    /// tree weight d at which it is.
    fn tree_boundaries(&self) -> Vec<usize> {
        let graph = &self.graph;
        let n = graph.n();
        let tree = flow_tree(n, graph.edges());
        let mut weights: Vec<usize> = tree.iter().skip(1).map(|&(_, w)| w).collect();
        weights.sort_unstable();
        weights.dedup();
        let mut least = vec![usize::MAX; n + 1];
        for &d in &weights {
            // The components of the tree's edges heavier than d, by a
            // union-find over agents.
            let mut root: Vec<usize> = (0..n).collect();
            let find = |root: &mut Vec<usize>, mut v: usize| {
                while root[v] != v {
                    root[v] = root[root[v]];
                    v = root[v];
                }
                v
            };
            for (v, &(parent, w)) in tree.iter().enumerate().skip(1) {
                if w > d {
                    let (a, b) = (find(&mut root, v), find(&mut root, parent));
                    root[a] = b;
                }
            }
            let mut sizes = vec![0usize; n];
            for v in 0..n {
                let r = find(&mut root, v);
                sizes[r] += 1;
            }
            let mut sums = vec![false; n + 1];
            sums[0] = true;
            for &size in sizes.iter().filter(|&&size| size > 0) {
                for t in (size..=n).rev() {
                    sums[t] |= sums[t - size];
                }
            }
            for (slot, _) in least.iter_mut().zip(&sums).filter(|&(_, &reached)| reached) {
                *slot = (*slot).min(d);
            }
        }
        least
    }

    /// The cut bound's start ([`CutBound`]), its walks of removed sets
    /// limited to `cap` sets in all.
    fn cut_bound(&self, cap: f64) -> CutBound {
        let graph = &self.graph;
        CutBound {
            lambda: graph.edge_connectivity(graph.all_edges::<EdgeSet>()),
            delta: graph.degrees().into_iter().min().unwrap_or(0),
            tree: self.tree_boundaries(),
            least: vec![usize::MAX; graph.n() + 1],
            levels: 0,
            walked: 0.0,
            cap,
        }
    }

    /// Walks the removed sets of `cuts.levels` edges, when they are at
    /// most [`LEVEL_SETS`] and fit `cuts.cap` (else returns false),
    /// recording the least boundary of a connected part of each size: a
    /// connected part joined to the rest by t edges is a side of a bridge
    /// of G minus t - 1 of those edges ([`BridgeSides`]), so once the
    /// removed sets of up to t - 1 edges are walked, every part with a
    /// boundary of at most t has been found.
    fn walk_boundaries(&self, cuts: &mut CutBound) -> bool {
        let graph = &self.graph;
        let (n, m) = (graph.n(), graph.m());
        let t = cuts.levels;
        let sets = binomial(m as u64, t as u64);
        if t > m || sets > LEVEL_SETS || cuts.walked + sets > cuts.cap {
            return false;
        }
        let sides = &BridgeSides::new(n, graph.edges());
        // Each block's least boundaries by part size, merged by minimum:
        // the same whatever the threads.
        let found = with_width!(m, B => {
            let all: B = graph.all_edges();
            SubsetBlock::split(all, u32::try_from(t).unwrap_or(u32::MAX), sets / PIECES)
                .into_par_iter()
                .with_max_len(1)
                .map(|block| {
                    let mut best = vec![usize::MAX; n + 1];
                    let mut sides = sides.clone();
                    let mut list = Vec::with_capacity(t);
                    for removed in block.sets() {
                        list.clear();
                        list.extend(removed.edges());
                        sides.visit(&list, |size, edges| best[size] = best[size].min(edges));
                    }
                    best
                })
                .reduce(|| vec![usize::MAX; n + 1], |a, b| a.iter().zip(&b).map(|(&x, &y)| x.min(y)).collect())
        });
        for (slot, found) in cuts.least.iter_mut().zip(found) {
            *slot = (*slot).min(found);
        }
        cuts.walked += sets;
        cuts.levels += 1;
        true
    }

    /// An upper bound on -c(U) over removed sets of k edges (at most m),
    /// from the cuts they must contain. Removing U splits G into parts; a
    /// part of s agents is joined to the rest by at least
    /// b(s) = max(lambda, s (delta - s + 1), (n - s)(delta - n + s + 1))
    /// edges of G (lambda the edge connectivity, delta the least degree:
    /// each of its agents keeps at most s - 1 neighbours inside) and at
    /// least the flow tree's bound ([`Model::tree_boundaries`]), or exactly
    /// the least boundary found where that is at most the boundaries known
    /// ([`Model::walk_boundaries`]). Those edges are all in U, each
    /// counted by the two parts it joins, and no part has more than k. So
    /// parts of sizes s_p need sum b(s_p) <= 2k with each b(s_p) <= k, and
    /// a program over part sizes gives the largest n^2 - sum s_p^2 (or
    /// number of parts) within that budget. Before the program is taken,
    /// the removed sets of one more size are walked while that could lower
    /// it (the program with every size not yet found excluded is lower)
    /// and fits the cap, up to the sets of k - 1 edges (every part of a
    /// removal of k edges has a boundary of at most k). The table is built
    /// in order of k, so an entry depends only on the network, the index
    /// and k.
    fn negative_index_entry(&self, k: usize, cuts: &mut CutBound) -> i64 {
        loop {
            let value = self.index_program(k, cuts, false);
            if cuts.levels >= k || self.index_program(k, cuts, true) == value || !self.walk_boundaries(cuts) {
                return value;
            }
        }
    }

    /// The program of [`Model::negative_index_entry`] over what `cuts`
    /// knows; `hopeful`: with every size whose least boundary is not yet
    /// known excluded, as if no part of it had a boundary of k or less.
    fn index_program(&self, k: usize, cuts: &CutBound, hopeful: bool) -> i64 {
        const NONE: i64 = i64::MAX;
        let n = self.graph.n();
        let CutBound { lambda, delta, ref tree, ref least, levels: known, .. } = *cuts;
        let cut = |s: usize| {
            let inside = |s: usize| s * (delta + 1).saturating_sub(s);
            let general = lambda.max(inside(s)).max(inside(n - s)).max(tree[s]);
            if least[s] <= known {
                least[s]
            } else if hopeful {
                usize::MAX
            } else {
                general.max(known + 1)
            }
        };
        let budget = 2 * k;
        // fewest[t][b]: the least sum of squares of parts (each of fewer than
        // n agents and joined to the rest by at most k edges) covering t
        // agents with boundaries summing to b at most; most[t][b]: the most
        // parts.
        let allowed: Vec<Option<usize>> = (0..n).map(|s| Some(cut(s)).filter(|&c| c <= k)).collect();
        let mut fewest = vec![vec![NONE; budget + 1]; n + 1];
        let mut most = vec![vec![i64::MIN; budget + 1]; n + 1];
        fewest[0].fill(0);
        most[0].fill(0);
        for t in 1..=n {
            for b in 0..=budget {
                for s in 1..=t.min(n - 1) {
                    let Some(c) = allowed[s] else { continue };
                    if c > b || fewest[t - s][b - c] == NONE {
                        continue;
                    }
                    let square = i64::try_from(s * s).unwrap_or(i64::MAX);
                    fewest[t][b] = fewest[t][b].min(fewest[t - s][b - c] + square);
                    most[t][b] = most[t][b].max(most[t - s][b - c] + 1);
                }
            }
        }
        let split = fewest[n][budget] != NONE;
        let n2 = i64::try_from(n * n).unwrap_or(i64::MAX);
        let lambda = i64::try_from(lambda).unwrap_or(i64::MAX);
        match self.reading.index {
            GroupIndex::GroupsSquared => {
                if split {
                    n2 - fewest[n][budget]
                } else {
                    0
                }
            }
            GroupIndex::Components | GroupIndex::Connectivity => {
                // Still connected: -(edge connectivity) >= k - lambda
                // under the connectivity index, 0 under components.
                let whole = if self.reading.index == GroupIndex::Connectivity {
                    i64::try_from(k).unwrap_or(i64::MAX) - lambda
                } else {
                    0
                };
                if split { whole.max(most[n][budget] - 1) } else { whole }
            }
        }
    }

    /// [`Model::negative_index_entry`] for k = 0..=m, its walks of removed
    /// sets limited to `cap` sets in all.
    #[cfg(test)]
    fn negative_index_bound_walking(&self, cap: f64) -> Vec<i64> {
        let mut cuts = self.cut_bound(cap);
        (0..=self.graph.m()).map(|k| self.negative_index_entry(k, &mut cuts)).collect()
    }
}

/// A bound on U^A + U^D per step: (a_A - a_D) z - (b_A - b_D) c minus
/// both players' weighted costs, with z at most its value at the
/// current state (consensus never spreads the states) and c within
/// its range.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SumCap {
    z_weight: f64,
    c_part: f64,
    symmetric: bool,
}

impl SumCap {
    /// The bound of the general-sum `model`.
    pub(crate) fn new(model: &Model) -> Self {
        let g = model.general.expect("a general-sum model");
        let n = i64::try_from(model.graph.n()).unwrap_or(i64::MAX);
        let (c_lo, c_hi) = match model.reading.index {
            GroupIndex::GroupsSquared => (n - n * n, 0),
            GroupIndex::Components => (1 - n, 0),
            GroupIndex::Connectivity => (
                1 - n,
                i64::try_from(model.graph.edge_connectivity(model.graph.all_edges::<EdgeSet>())).unwrap_or(i64::MAX),
            ),
        };
        let db = model.b - g.defender.b;
        #[expect(clippy::cast_precision_loss, reason = "|c| <= n^2 is small")]
        let c_part = if db >= 0.0 { -db * c_lo as f64 } else { -db * c_hi as f64 };
        SumCap {
            z_weight: (model.a - g.defender.a).max(0.0),
            c_part,
            symmetric: model.graph.reverse_weights().is_none(),
        }
    }

    /// U^A + U^D over `steps` steps from states `x`, at most.
    pub(crate) fn over(&self, x: &[f64], steps: usize) -> f64 {
        #[expect(clippy::cast_precision_loss, reason = "n and h are small")]
        let (n, steps) = (x.len() as f64, steps as f64);
        let z_cap = if self.z_weight == 0.0 {
            0.0
        } else if self.symmetric {
            let mean = x.iter().sum::<f64>() / n;
            n * x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>()
        } else {
            let hi = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let lo = x.iter().copied().fold(f64::INFINITY, f64::min);
            n * n * (hi - lo) * (hi - lo) / 4.0
        };
        steps * (self.z_weight * z_cap + self.c_part)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::energy::Energy;
    use crate::game::{AttackerParams, DefenderParams, Reading};
    use crate::graph::{Graph, families};
    use crate::rng::SplitMix64;

    fn model(graph: Graph, reading: Reading) -> Model {
        let e = Energy::from_int(1);
        Model {
            graph,
            a: 0.7,
            b: 0.3,
            horizon: 1,
            z_laplacian: ZLaplacian::Complete,
            attacker: AttackerParams { kappa: e, rho: e, beta: e, beta_strong: e },
            defender: DefenderParams { kappa: e, rho: e, beta: e },
            reading,
            general: None,
            attackable: None,
        }
    }

    /// A game's table is the whole table as far as the game can read it
    /// (the most edges its attacker can jam at one step), and bounds
    /// nothing beyond, whatever tables were built before it.
    #[test]
    fn a_games_table_is_the_whole_table_as_far_as_the_game_reaches() {
        let graph = Graph::new(8, &families::max_connectivity(8, 14).unwrap(), &[0.05; 14]).unwrap();
        for &(_, index) in GroupIndex::OPTIONS {
            let mut m = model(graph.clone(), Reading { index, ..Reading::default() });
            m.horizon = 2;
            let whole = m.negative_index_table(m.m());
            for e_a in [1, 3, 0, 6, 2, 20, 4] {
                let root = State { x: vec![0.0; 8], e_a: Energy::from_int(e_a), e_d: Energy::from_int(1) };
                let table = m.shared_negative_index_table(&root);
                let reach = m.max_jammed(m.attacker_energy_saving(root.e_a, 1));
                assert_eq!(table.len(), m.m() + 1);
                assert_eq!(&table[..=reach], &whole[..=reach], "{index:?}, e_a = {e_a}");
                assert!(table[reach + 1..].iter().all(|&v| v == i64::MAX), "{index:?}, e_a = {e_a}");
            }
        }
    }

    /// A connected graph of 4 to 9 agents drawn from `seed`: a random
    /// spanning tree and random further edges.
    fn random_graph(seed: u64) -> Graph {
        let mut rng = SplitMix64::new(seed);
        let mut next = |bound: usize| rng.index(bound);
        let n = 4 + next(6);
        let mut edges: Vec<(usize, usize)> = (1..n).map(|v| (next(v), v)).collect();
        for _ in 0..next(2 * n) {
            let (i, j) = (next(n), next(n));
            let pair = (i.min(j), i.max(j));
            if i != j && !edges.iter().any(|&(a, b)| (a.min(b), a.max(b)) == pair) {
                edges.push(pair);
            }
        }
        let weights = vec![0.05; edges.len()];
        Graph::new(n, &edges, &weights).unwrap()
    }

    /// The flow tree's least weight on each path is that pair's minimum
    /// cut, and its bound on the edges joining s agents to the rest holds
    /// for every set of agents (all of them enumerated), on random graphs.
    #[test]
    fn the_flow_tree_bounds_the_boundary_of_every_set() {
        for seed in 0..60 {
            let graph = random_graph(seed);
            let n = graph.n();
            let least = model(graph.clone(), Reading::default()).tree_boundaries();
            let tree = flow_tree(n, graph.edges());
            let mut pair_cut = vec![vec![usize::MAX; n]; n];
            for mask in 1u32..(1 << n) - 1 {
                let inside = |v: usize| mask >> v & 1 == 1;
                let boundary = graph.edges().iter().filter(|&&(i, j)| inside(i) != inside(j)).count();
                let s = mask.count_ones() as usize;
                assert!(least[s] <= boundary, "seed {seed}: {s} agents joined by {boundary} edges, bound {}", least[s]);
                for u in (0..n).filter(|&u| inside(u)) {
                    for v in (0..n).filter(|&v| !inside(v)) {
                        pair_cut[u][v] = pair_cut[u][v].min(boundary);
                    }
                }
            }
            // The least weight on the tree path from u to every agent.
            for u in 0..n {
                let mut least_on_path = vec![usize::MAX; n];
                let mut stack = vec![u];
                let mut seen = vec![false; n];
                seen[u] = true;
                while let Some(a) = stack.pop() {
                    for b in 0..n {
                        let weight = if tree[b].0 == a && b != 0 {
                            tree[b].1
                        } else if tree[a].0 == b && a != 0 {
                            tree[a].1
                        } else {
                            continue;
                        };
                        if !seen[b] {
                            seen[b] = true;
                            least_on_path[b] = least_on_path[a].min(weight);
                            stack.push(b);
                        }
                    }
                }
                for v in (0..n).filter(|&v| v != u) {
                    assert_eq!(least_on_path[v], pair_cut[u][v], "seed {seed}: agents {u} and {v}");
                }
            }
        }
        // Not vacuous: two complete graphs of 5 joined by one edge. Lambda is
        // 1, but only the halves are split off by one edge; any other part
        // needs 4 at least.
        let mut edges = families::complete(5);
        edges.extend(families::complete(5).into_iter().map(|(i, j)| (i + 5, j + 5)));
        edges.push((0, 5));
        let graph = Graph::new(10, &edges, &[0.05; 21]).unwrap();
        let least = model(graph, Reading::default()).tree_boundaries();
        assert_eq!((least[5], least[2], least[9]), (1, 4, 4));
    }

    /// The cut bound on -c is at least the true maximum (by enumeration)
    /// for every number of removed edges, under every index.
    #[test]
    fn the_cut_bound_holds_for_every_size() {
        let graphs = [
            Graph::new(5, &families::complete(5), &[0.1; 10]).unwrap(),
            Graph::new(8, &families::max_connectivity(8, 14).unwrap(), &[0.05; 14]).unwrap(),
            Graph::new(6, &families::path(6), &[0.2; 5]).unwrap(),
            Graph::new(9, &families::grid(3, 3), &[0.1; 12]).unwrap(),
        ];
        // Random graphs, with the boundaries enumerated only over removed
        // sets of up to none, one or two edges.
        let caps = [1.0, 1.0 + 30.0, 1.0 + 30.0 + 435.0];
        let random = (0..30).map(|seed| (random_graph(seed), caps[usize::try_from(seed % 3).unwrap()]));
        let fixed = graphs.into_iter().map(|graph| (graph, f64::INFINITY));
        for (graph, cap) in fixed.chain(random) {
            for &(_, index) in GroupIndex::OPTIONS {
                let m = model(graph.clone(), Reading { index, ..Reading::default() });
                let bound = m.negative_index_bound_walking(cap);
                // Every size whose removed sets are few enough to walk.
                let walked = (0..=m.graph.m()).filter(|&k| binomial(m.graph.m() as u64, k as u64) <= 2e5);
                for (k, &b) in walked.map(|k| (k, &bound[k])) {
                    let k32 = u32::try_from(k).unwrap();
                    let all: u64 = m.graph.all_edges();
                    let truth = Subsets::new(all, k32).map(|u| -m.group_index(all & !u).0).max().unwrap();
                    assert!(b >= truth, "{index:?}, k = {k}, cap {cap}: bound {b} < {truth}");
                }
                // Not vacuous: on the complete graph no cut of fewer than n - 1 edges splits it.
                if m.graph.m() == 10 && m.graph.n() == 5 && index == GroupIndex::GroupsSquared {
                    assert_eq!(&bound[..4], &[0, 0, 0, 0]);
                }
            }
        }
    }

    /// Every removed set's payoff is at most the bound from any of its
    /// subsets, for every index, both z readings and asymmetric weights.
    #[test]
    fn bounds_hold_over_every_superset() {
        let symmetric = Graph::new(4, &families::complete(4), &[0.1, 0.2, 0.15, 0.05, 0.1, 0.2]).unwrap();
        let own = [0.05, 0.09, 0.13, 0.17];
        let asymmetric = symmetric.reweighted(|i, j| (own[i], 0.3 - own[j])).unwrap();
        let x = [1.0, -0.4, 0.3, 0.9];
        for graph in [symmetric, asymmetric] {
            for &(_, index) in GroupIndex::OPTIONS {
                for &(_, z_state) in ZState::OPTIONS {
                    let m = model(graph.clone(), Reading { z_state, index, ..Reading::default() });
                    let table: Arc<[i64]> = m.negative_index_table(m.m()).into();
                    let mut bound = LastStepBound::default();
                    assert!(m.last_step_bound(&x, &table, &mut bound));
                    let all = m.graph.all_edges();
                    let mut scratch = [0.0; 4];
                    let mut v = Vec::new();
                    for partial in 0..=all {
                        bound.start(&mut v);
                        for e in 0..m.m() {
                            if partial >> e & 1 == 1 {
                                bound.add(&mut v, e);
                            }
                        }
                        let rest = all & !partial;
                        let slots = rest.count_ones() as usize;
                        let upper = bound.upper(&v, rest, slots, m.m(), &mut Vec::new()) + 1e-9;
                        let mut superset = rest;
                        loop {
                            let r = m.removal_payoff(&x, partial | superset, &mut scratch);
                            assert!(r <= upper, "{index:?} {z_state:?}: r({:b}) = {r} > {upper}", partial | superset);
                            if superset == 0 {
                                break;
                            }
                            superset = (superset - 1) & rest;
                        }
                    }
                }
            }
        }
    }
}
