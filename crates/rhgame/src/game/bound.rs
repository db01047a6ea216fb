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
//!   and e' share an agent: a bound on adding edges is the sum of the
//!   largest positive marginal gains. The graph Laplacian's z is at most
//!   z_c (L_c - L_G is a Laplacian), so the same bound serves both. When z
//!   measures x\[k\] (`model.z_state = "current"`) it does not depend on U.
//! - -c(U) never decreases as U grows, for every index of
//!   [`GroupIndex`]; its maximum over |U| = k is tabulated by enumeration
//!   where that is cheap, and bounded elsewhere: by n^2 - ceil(n^2 / p),
//!   p = min(n, k + 1) components, for the squared group sizes, by
//!   min(n - 1, k) for the others.

use crate::game::{GroupIndex, Model, ZState};
use crate::graph::{EdgeSet, Subsets};

/// The quadratic model of z_c around the current states.
struct Quadratic {
    n: f64,
    /// States after a step with no edge removed, minus the mean of x.
    base: Vec<f64>,
    /// Per edge e = (i, j): g_e at i and at j.
    coef: Vec<(f64, f64)>,
    symmetric: bool,
    ends: Vec<(usize, usize)>,
    /// For each edge, the adjacent edges e' with <g_e, g_e'> > 0.
    pairs: Vec<Vec<(usize, f64)>>,
}

impl Quadratic {
    fn new(model: &Model, x: &[f64]) -> Self {
        let graph = &model.graph;
        let n = x.len();
        #[expect(clippy::cast_precision_loss, reason = "n is small")]
        let nf = n as f64;
        let mean = x.iter().sum::<f64>() / nf;
        let mut base = vec![0.0; n];
        crate::dynamics::consensus_step(graph, x, graph.all_edges(), &mut base);
        for v in &mut base {
            *v -= mean;
        }
        let ends = graph.edges().to_vec();
        let coef: Vec<(f64, f64)> = ends
            .iter()
            .enumerate()
            .map(|(e, &(i, j))| {
                let (w, w_back) = graph.weight_pair(e);
                (w * (x[i] - x[j]), -(w_back * (x[i] - x[j])))
            })
            .collect();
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
        let mut pairs = vec![Vec::new(); ends.len()];
        for e in 0..ends.len() {
            for f in 0..ends.len() {
                if e == f {
                    continue;
                }
                let (i, j) = ends[e];
                let inner = entry(e, i) * entry(f, i) + entry(e, j) * entry(f, j);
                if inner > 0.0 {
                    pairs[e].push((f, inner));
                }
            }
        }
        Quadratic { n: nf, base, coef, symmetric: graph.reverse_weights().is_none(), ends, pairs }
    }

    fn add(&self, v: &mut [f64], e: usize) {
        let (i, j) = self.ends[e];
        v[i] += self.coef[e].0;
        v[j] += self.coef[e].1;
    }

    fn gain(&self, vector: &[f64], edge: usize, rest: EdgeSet) -> f64 {
        let (from, to) = self.ends[edge];
        let (ci, cj) = self.coef[edge];
        let pair: f64 = self.pairs[edge].iter().filter(|&&(other, _)| rest >> other & 1 == 1).map(|&(_, p)| p).sum();
        if self.symmetric {
            2.0 * ci * (vector[from] - vector[to]) + 2.0 * ci * ci + pair
        } else {
            2.0 * (ci * vector[from] + cj * vector[to]) + ci * ci + cj * cj + pair
        }
    }

    fn z_upper(&self, v: &[f64], rest: EdgeSet, slots: usize) -> f64 {
        let mut gains: Vec<f64> = Vec::new();
        let mut set = rest;
        while set != 0 {
            let e = set.trailing_zeros() as usize;
            set &= set - 1;
            let g = self.gain(v, e, rest);
            if g > 0.0 {
                gains.push(g);
            }
        }
        gains.sort_by(|a, b| b.total_cmp(a));
        let norm: f64 = v.iter().map(|t| t * t).sum();
        self.n * (norm + gains.iter().take(slots).sum::<f64>())
    }
}

/// How z is bounded at a last-step position.
enum ZBound {
    /// z depends on the removed set: the quadratic model.
    Quadratic(Quadratic),
    /// z measures the current states: a constant.
    Constant(f64),
}

/// An upper bound on the attacker's stage payoff at a last-step position
/// over every removed set that grows a partial one, with the vector the
/// bound tracks for the partial set.
pub(crate) struct LastStepBound<'t> {
    z: ZBound,
    a: f64,
    b: f64,
    /// The largest -c over removed sets of each size.
    negative_c: &'t [i64],
}

impl LastStepBound<'_> {
    /// The vector of the empty removed set.
    pub(crate) fn start(&self) -> Vec<f64> {
        match &self.z {
            ZBound::Quadratic(q) => q.base.clone(),
            ZBound::Constant(_) => Vec::new(),
        }
    }

    /// Updates `v` for edge `e` joining the removed set.
    pub(crate) fn add(&self, v: &mut [f64], e: usize) {
        if let ZBound::Quadratic(q) = &self.z {
            q.add(v, e);
        }
    }

    /// A guide for ordering the edges: how much removing `e` alone may add
    /// to z.
    pub(crate) fn gain(&self, v: &[f64], e: usize, rest: EdgeSet) -> f64 {
        match &self.z {
            ZBound::Quadratic(q) => q.gain(v, e, rest),
            ZBound::Constant(_) => 0.0,
        }
    }

    /// An upper bound on r over the removed sets that add at most `slots`
    /// edges of `rest` to the set whose vector is `v`, and have at most
    /// `grown` edges in all.
    pub(crate) fn upper(&self, v: &[f64], rest: EdgeSet, slots: usize, grown: usize) -> f64 {
        let z = match &self.z {
            ZBound::Quadratic(q) => q.z_upper(v, rest, slots),
            ZBound::Constant(z) => *z,
        };
        self.a * z + self.b * f64::from(i32::try_from(self.negative_c[grown]).unwrap_or(i32::MAX))
    }
}

impl Model {
    /// The last-step bound at states `x`, given the table
    /// [`Model::negative_index_table`]; `None` when the payoff admits none
    /// (a search then evaluates every move).
    pub(crate) fn last_step_bound<'t>(&self, x: &[f64], negative_c: &'t [i64]) -> Option<LastStepBound<'t>> {
        if !self.is_zero_sum() || self.a < 0.0 || self.b < 0.0 || negative_c.len() != self.m() + 1 {
            return None;
        }
        let z = match self.reading.z_state {
            ZState::Next => ZBound::Quadratic(Quadratic::new(self, x)),
            ZState::Current => ZBound::Constant(self.state_difference(x)),
        };
        Some(LastStepBound { z, a: self.a, b: self.b, negative_c })
    }

    /// The largest -c(U) over removed sets with at most k edges, k = 0..=m,
    /// under `model.index` (non-decreasing in k).
    pub(crate) fn negative_index_table(&self) -> Vec<i64> {
        const ENUMERATION_CAP: f64 = 2.0e5;
        let graph = &self.graph;
        let (n, m) = (graph.n(), graph.m());
        let n2 = i64::try_from(n * n).unwrap_or(i64::MAX);
        let mut out = Vec::with_capacity(m + 1);
        let mut previous = i64::MIN;
        for k in 0..=m {
            let crude = match self.reading.index {
                GroupIndex::GroupsSquared => {
                    let p = i64::try_from(n.min(k + 1)).unwrap_or(1);
                    n2 - (n2 + p - 1) / p
                }
                GroupIndex::Components | GroupIndex::Connectivity => i64::try_from(k.min(n - 1)).unwrap_or(i64::MAX),
            };
            let mut ways = 1.0_f64;
            for i in 0..k {
                #[expect(clippy::cast_precision_loss, reason = "an estimate")]
                {
                    ways = ways * (m - i) as f64 / (i + 1) as f64;
                }
            }
            let value = if ways <= ENUMERATION_CAP {
                let k32 = u32::try_from(k).unwrap_or(u32::MAX);
                Subsets::new(graph.all_edges(), k32)
                    .map(|u| -self.group_index(graph.all_edges() & !u).0)
                    .max()
                    .unwrap_or(0)
            } else {
                crude
            };
            previous = previous.max(value);
            out.push(previous);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::energy::Energy;
    use crate::game::{AttackerParams, DefenderParams, Reading};
    use crate::graph::{Graph, families};
    use crate::payoff::ZLaplacian;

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
                    let table = m.negative_index_table();
                    let bound = m.last_step_bound(&x, &table).unwrap();
                    let all = m.graph.all_edges();
                    let mut scratch = [0.0; 4];
                    for partial in 0..=all {
                        let mut v = bound.start();
                        for e in 0..m.m() {
                            if partial >> e & 1 == 1 {
                                bound.add(&mut v, e);
                            }
                        }
                        let rest = all & !partial;
                        let slots = rest.count_ones() as usize;
                        let upper = bound.upper(&v, rest, slots, m.m()) + 1e-9;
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
