//! Consensus dynamics under attack (paper Sec. 2, eqs. (1)-(2)).
//!
//! x_i\[k+1\] = x_i\[k\] + sum over neighbours j of i in G^D_k of a_ij (x_j\[k\] - x_i\[k\]).
//! With symmetric weights the average of x is preserved; with
//! sum_j a_ij < 1 for every agent (symmetric or not) each new state is a
//! convex combination of old ones, so the states never spread apart.

use crate::bits::Bits;
use crate::graph::Graph;

/// One consensus step over the subgraph (V, `active`): writes x\[k+1\] into `out`.
///
/// `x` and `out` must both have length n.
pub fn consensus_step<B: Bits>(graph: &Graph, x: &[f64], active: B, out: &mut [f64]) {
    out.copy_from_slice(x);
    match graph.reverse_weights() {
        None => {
            for (idx, (&(i, j), &w)) in graph.edges().iter().zip(graph.weights()).enumerate() {
                if active.contains(idx) {
                    let flow = w * (x[j] - x[i]);
                    out[i] += flow;
                    out[j] -= flow;
                }
            }
        }
        Some(reverse) => {
            for (idx, ((&(i, j), &w), &w_back)) in graph.edges().iter().zip(graph.weights()).zip(reverse).enumerate() {
                if active.contains(idx) {
                    out[i] += w * (x[j] - x[i]);
                    out[j] += w_back * (x[i] - x[j]);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::families;

    #[test]
    fn one_step_by_hand() {
        // Path 1-2-3, weights 0.1 and 0.8, x = [10, 0, -5] (the remark after lem3.5).
        let g = Graph::new(3, &families::path(3), &[0.1, 0.8]).unwrap();
        let mut out = [0.0; 3];
        consensus_step(&g, &[10.0, 0.0, -5.0], 0b11, &mut out);
        // x1 = 10 + 0.1(0-10) = 9; x2 = 0 + 0.1(10) + 0.8(-5) = -3; x3 = -5 + 0.8(5) = -1.
        assert!((out[0] - 9.0).abs() < 1e-12);
        assert!((out[1] + 3.0).abs() < 1e-12);
        assert!((out[2] + 1.0).abs() < 1e-12);
        // With edge 2-3 removed only agents 1 and 2 move.
        consensus_step(&g, &[10.0, 0.0, -5.0], 0b01, &mut out);
        assert!(out.iter().zip([9.0, 1.0, -5.0]).all(|(a, b)| (a - b).abs() < 1e-12));
    }
}
