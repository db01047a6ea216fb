//! Upper bounds on the last step of a game, for branch and bound (paper
//! Sec. 3's payoff r = a z - b c, Sec. 2's dynamics).
//!
//! At the last step energy has no further value, and the stage payoff of
//! removing the edge set U is r(U) = a z(x'(U)) - b c(U). Two facts make
//! r cheap to bound over every superset of a partial U:
//! - x' is affine in the indicator of U: x' = x'_full + sum over e in U of
//!   g_e, where x'_full is the step with no edge removed and
//!   g_e = a_e (x_i - x_j) (1_i - 1_j) undoes edge e's pull. So
//!   z_c(U) = n ||x'(U) - mean||^2 is a quadratic in U whose pair terms
//!   <g_e, g_e'> vanish unless e and e' share an agent; a bound on adding
//!   edges is the sum of the largest positive marginal gains. The graph
//!   Laplacian's z is at most z_c (L_c - L_G is a Laplacian), so the same
//!   bound serves both settings.
//! - -c(U) only grows as U grows; its maximum over |U| = k is tabulated by
//!   enumeration where that is cheap and bounded by n^2 - ceil(n^2 / p),
//!   p = min(n, k + 1) components, elsewhere.

use crate::game::Model;
use crate::graph::{EdgeSet, Subsets};

/// The quadratic model of z_c around the current states.
pub(crate) struct Quadratic {
    n: f64,
    /// States after a step with no edge removed, minus their mean.
    pub(crate) base: Vec<f64>,
    coef: Vec<f64>,
    ends: Vec<(usize, usize)>,
    /// For each edge, the adjacent edges e' with <g_e, g_e'> > 0.
    pairs: Vec<Vec<(usize, f64)>>,
}

impl Quadratic {
    /// The model at states `x`.
    pub(crate) fn new(model: &Model, x: &[f64]) -> Self {
        let graph = &model.graph;
        let n = x.len();
        #[expect(clippy::cast_precision_loss, reason = "n <= 65")]
        let nf = n as f64;
        let mean = x.iter().sum::<f64>() / nf;
        let mut base = vec![0.0; n];
        crate::dynamics::consensus_step(graph, x, graph.all_edges(), &mut base);
        for v in &mut base {
            *v -= mean;
        }
        let ends = graph.edges().to_vec();
        let coef: Vec<f64> = ends.iter().zip(graph.weights()).map(|(&(i, j), &w)| w * (x[i] - x[j])).collect();
        let entry = |e: usize, v: usize| {
            let (i, j) = ends[e];
            if v == i {
                coef[e]
            } else if v == j {
                -coef[e]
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
        Quadratic { n: nf, base, coef, ends, pairs }
    }

    /// Adds g_e to `v` (edge e joins the removed set).
    pub(crate) fn add(&self, v: &mut [f64], e: usize) {
        let (i, j) = self.ends[e];
        v[i] += self.coef[e];
        v[j] -= self.coef[e];
    }

    /// An upper bound on the gain in ||v||^2 from adding e, given that the
    /// other added edges come from `rest`.
    pub(crate) fn gain(&self, vector: &[f64], edge: usize, rest: EdgeSet) -> f64 {
        let (from, to) = self.ends[edge];
        let coef = self.coef[edge];
        let pair: f64 = self.pairs[edge].iter().filter(|&&(other, _)| rest >> other & 1 == 1).map(|&(_, p)| p).sum();
        2.0 * coef * (vector[from] - vector[to]) + 2.0 * coef * coef + pair
    }

    /// An upper bound on z_c(U') over the removed sets U' that add at most
    /// `slots` edges of `rest` to the set whose vector is `v`.
    pub(crate) fn z_upper(&self, v: &[f64], rest: EdgeSet, slots: usize) -> f64 {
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

/// The largest -c(U) over removed sets of each size k = 0..=m.
pub(crate) fn max_negative_group_index(model: &Model) -> Vec<i64> {
    const ENUMERATION_CAP: f64 = 2.0e5;
    let graph = &model.graph;
    let (n, m) = (graph.n(), graph.m());
    let n2 = i64::try_from(n * n).unwrap_or(i64::MAX);
    let mut out = Vec::with_capacity(m + 1);
    let mut previous = 0i64;
    for k in 0..=m {
        let p = i64::try_from(n.min(k + 1)).unwrap_or(1);
        let crude = n2 - (n2 + p - 1) / p;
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
                .map(|u| -graph.group_stats(graph.all_edges() & !u).0)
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
