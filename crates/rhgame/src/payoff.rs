//! Payoffs of the zero-sum game (paper Sec. 3, eqs. (5)-(8)).
//!
//! The state difference z_k = x[k+1]^T L x[k+1], with L the Laplacian of the
//! complete graph (default: z = sum over pairs i<j of (x_i - x_j)^2) or, with
//! `z_laplacian = "graph"`, the (unweighted) Laplacian of G itself (the
//! remark after lem3.5). The stage payoff to the attacker is
//! r_k = a z_k - b c(G^D_k); the defender receives -r_k.

use serde::{Deserialize, Serialize};

use crate::graph::Graph;

/// Which Laplacian measures the agents' state difference z.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ZLaplacian {
    /// The complete graph on n agents (the paper's L_c).
    #[default]
    Complete,
    /// The underlying graph G, unweighted.
    Graph,
}

impl ZLaplacian {
    /// The scenario-file spelling.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            ZLaplacian::Complete => "complete",
            ZLaplacian::Graph => "graph",
        }
    }
}

/// z = x^T L x for the chosen Laplacian.
#[must_use]
pub fn state_difference(graph: &Graph, laplacian: ZLaplacian, x: &[f64]) -> f64 {
    match laplacian {
        ZLaplacian::Complete => {
            // sum_{i<j} (x_i - x_j)^2 = n * sum_i (x_i - mean)^2, in O(n).
            #[expect(clippy::cast_precision_loss, reason = "n <= 1025")]
            let n = x.len() as f64;
            let mean = x.iter().sum::<f64>() / n;
            n * x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>()
        }
        ZLaplacian::Graph => graph.edges().iter().map(|&(i, j)| (x[i] - x[j]) * (x[i] - x[j])).sum(),
    }
}

/// The attacker's stage payoff r = a z - b c (never negative zero).
#[must_use]
pub fn stage_payoff(a: f64, b: f64, z: f64, group_index: i64) -> f64 {
    #[expect(clippy::cast_precision_loss, reason = "|c| <= n^2 is small")]
    let c = group_index as f64;
    a * z - b * c + 0.0
}

/// MODEL.md's equality of utilities: |u - v| <= 1e-9 * max(1, |u|, |v|).
#[must_use]
pub fn utilities_equal(u: f64, v: f64) -> bool {
    (u - v).abs() <= 1e-9 * 1f64.max(u.abs()).max(v.abs())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::families;

    #[test]
    fn z_complete_is_sum_of_pairwise_squares() {
        let g = Graph::new(3, &families::path(3), &[0.1, 0.1]).unwrap();
        let x = [1.0, 0.5, -1.0];
        let pairwise = 0.25 + 4.0 + 2.25;
        assert!((state_difference(&g, ZLaplacian::Complete, &x) - pairwise).abs() < 1e-12);
        // On the path only pairs 1-2 and 2-3 count.
        assert!((state_difference(&g, ZLaplacian::Graph, &x) - 2.5).abs() < 1e-12);
    }

    #[test]
    fn remark_after_lem3_5_graph_laplacian_values() {
        // Path 1-2-3, x0 = [10, 0, -5], a12 = 0.1, a23 = 0.8, a = 1, b = 0:
        // U = 148 without attack, 125 with both edges attacked.
        let g = Graph::new(3, &families::path(3), &[0.1, 0.8]).unwrap();
        let mut next = [0.0; 3];
        crate::dynamics::consensus_step(&g, &[10.0, 0.0, -5.0], 0b11, &mut next);
        assert!((state_difference(&g, ZLaplacian::Graph, &next) - 148.0).abs() < 1e-9);
        assert!((state_difference(&g, ZLaplacian::Graph, &[10.0, 0.0, -5.0]) - 125.0).abs() < 1e-9);
    }

    #[test]
    fn stage_payoff_and_tolerance() {
        assert!((stage_payoff(0.5, 2.0, 4.0, -12) - 26.0).abs() < 1e-12);
        assert!(stage_payoff(0.0, 1.0, 0.0, 0).is_sign_positive());
        assert!(utilities_equal(1.0, 1.0 + 1e-10));
        assert!(!utilities_equal(1.0, 1.0 + 1e-8));
        assert!(utilities_equal(1e6, 1e6 * (1.0 + 5e-10)));
        assert!(!utilities_equal(0.0, 2e-9));
    }
}
