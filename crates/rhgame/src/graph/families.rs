//! Standard graph families, as 0-based edge lists in a fixed order: path,
//! cycle, star, complete; the most connected graph of Fig. `fig13` (Harary
//! graphs), grids, seeded G(n, p) random graphs and seeded random geometric
//! graphs.

use super::groups::{Groups, full_set};
use crate::bits::MAX_EDGES;

/// The path 1-2-...-n.
#[must_use]
pub fn path(n: usize) -> Vec<(usize, usize)> {
    (1..n).map(|i| (i - 1, i)).collect()
}

/// The cycle 1-2-...-n-1 (a path for n < 3).
#[must_use]
pub fn cycle(n: usize) -> Vec<(usize, usize)> {
    let mut e = path(n);
    if n >= 3 {
        e.push((0, n - 1));
    }
    e
}

/// The complete graph, edges in lexicographic order (1-2, 1-3, ..., 2-3, ...).
#[must_use]
pub fn complete(n: usize) -> Vec<(usize, usize)> {
    (0..n).flat_map(|i| (i + 1..n).map(move |j| (i, j))).collect()
}

/// The star with centre agent 1.
#[must_use]
pub fn star(n: usize) -> Vec<(usize, usize)> {
    (1..n).map(|j| (0, j)).collect()
}

/// The most connected graph on `n >= 2` agents with `m` edges (the
/// topologies of the paper's Fig. `fig13`): the Harary graph H_{k,n}
/// with k = floor(2m/n), which is k-connected with ceil(kn/2) edges,
/// plus the remaining edges by increasing circular distance. Its edge
/// connectivity is floor(2m/n), the most any graph with n agents and m
/// edges can have (lambda <= minimum degree <= 2m/n).
///
/// Agents sit on a circle 1..n. For k = 1 the graph is the path.
/// `None` unless n - 1 <= m <= n(n-1)/2.
#[must_use]
pub fn max_connectivity(n: usize, m: usize) -> Option<Vec<(usize, usize)>> {
    fn push(edges: &mut Vec<(usize, usize)>, i: usize, j: usize) {
        let e = (i.min(j), i.max(j));
        if i != j && !edges.contains(&e) {
            edges.push(e);
        }
    }
    if n < 2 || m < n - 1 || m > n * (n - 1) / 2 {
        return None;
    }
    let k = 2 * m / n;
    let mut edges: Vec<(usize, usize)> = Vec::with_capacity(m);
    if k <= 1 {
        edges = path(n);
    } else {
        let r = k / 2;
        for d in 1..=r {
            for i in 0..n {
                push(&mut edges, i, (i + d) % n);
            }
        }
        if k % 2 == 1 {
            if n % 2 == 0 {
                for i in 0..n / 2 {
                    push(&mut edges, i, i + n / 2);
                }
            } else {
                for i in 0..=(n - 1) / 2 {
                    push(&mut edges, i, (i + n.div_ceil(2)) % n);
                }
            }
        }
    }
    let mut d = 1;
    while edges.len() < m && d < n {
        for i in 0..n {
            if edges.len() == m {
                break;
            }
            push(&mut edges, i, (i + d) % n);
        }
        d += 1;
    }
    (edges.len() == m).then_some(edges)
}

/// The `rows` x `cols` grid: agent `r * cols + c` (0-based) is joined to
/// its right and lower neighbours; horizontal edges of a row come first,
/// then the vertical edges below it.
#[must_use]
pub fn grid(rows: usize, cols: usize) -> Vec<(usize, usize)> {
    let mut edges = Vec::new();
    for r in 0..rows {
        for c in 0..cols {
            let v = r * cols + c;
            if c + 1 < cols {
                edges.push((v, v + 1));
            }
        }
        if r + 1 < rows {
            for c in 0..cols {
                let v = r * cols + c;
                edges.push((v, v + cols));
            }
        }
    }
    edges
}

/// The number of edges of the `rows` x `cols` grid, without building it.
#[must_use]
pub fn grid_edge_count(rows: usize, cols: usize) -> usize {
    rows.saturating_mul(cols.saturating_sub(1)).saturating_add(cols.saturating_mul(rows.saturating_sub(1)))
}

/// Why [`erdos_renyi`] found no usable graph.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RandomGraphFailure {
    /// Graphs drawn.
    pub tries: usize,
    /// Of those, how many were disconnected.
    pub disconnected: usize,
    /// Of those, how many had more than [`MAX_EDGES`] edges.
    pub too_many_edges: usize,
}

/// A seeded G(n, p) random graph: each pair i < j is an edge with
/// probability `p`, drawn in lexicographic order from a
/// [`crate::rng::SplitMix64`] stream seeded with `seed`. Graphs that are
/// disconnected or have more than [`MAX_EDGES`] edges are rejected
/// and redrawn (from the same stream), at most `tries` times. Edges come
/// in lexicographic order. The same arguments always give the same graph.
///
/// # Errors
/// [`RandomGraphFailure`] when every one of the `tries` draws was rejected.
pub fn erdos_renyi(n: usize, p: f64, seed: u64, tries: usize) -> Result<Vec<(usize, usize)>, RandomGraphFailure> {
    let mut rng = crate::rng::SplitMix64::new(seed);
    let mut failure = RandomGraphFailure { tries: 0, disconnected: 0, too_many_edges: 0 };
    while failure.tries < tries {
        failure.tries += 1;
        let mut edges = Vec::new();
        for i in 0..n {
            for j in i + 1..n {
                if rng.chance(p) {
                    edges.push((i, j));
                }
            }
        }
        if edges.len() > MAX_EDGES {
            failure.too_many_edges += 1;
        } else if Groups::of(n, &edges, full_set(edges.len())).count() != 1 {
            failure.disconnected += 1;
        } else {
            return Ok(edges);
        }
    }
    Err(failure)
}

/// Why [`geometric`] found no usable graph.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GeometricFailure {
    /// No connected graph on n agents has m edges that fit: m is below
    /// n - 1, above n(n-1)/2 or above [`MAX_EDGES`] (or n < 2).
    EdgeCount,
    /// Each of `tries` drawings left the graph of its m closest pairs
    /// disconnected.
    Disconnected {
        /// Drawings made.
        tries: usize,
    },
}

/// A seeded random geometric graph with `m` edges: `n` points drawn
/// uniformly in the unit square from a [`crate::rng::SplitMix64`] stream
/// seeded with `seed` (x then y of each point, in agent order), and its
/// `m` closest pairs as the edges ([`closest_pairs`]). A drawing whose
/// closest pairs leave the graph disconnected is rejected and redrawn
/// from the same stream, at most `tries` times. Edges come in
/// lexicographic order. The same arguments always give the same graph.
///
/// # Errors
/// [`GeometricFailure::EdgeCount`] unless n >= 2 and
/// n - 1 <= m <= min(n(n-1)/2, [`MAX_EDGES`]);
/// [`GeometricFailure::Disconnected`] when every drawing was rejected.
pub fn geometric(n: usize, m: usize, seed: u64, tries: usize) -> Result<Vec<(usize, usize)>, GeometricFailure> {
    geometric_points(n, m, seed, tries).map(|(_, edges)| edges)
}

/// As [`geometric`], with the points of the drawing that was kept: agent
/// i at `points[i]` in the unit square, and the edges.
///
/// # Errors
/// As [`geometric`].
pub fn geometric_points(n: usize, m: usize, seed: u64, tries: usize) -> Result<GeometricGraph, GeometricFailure> {
    if n < 2 || m < n - 1 || m > n * (n - 1) / 2 || m > MAX_EDGES {
        return Err(GeometricFailure::EdgeCount);
    }
    let mut rng = crate::rng::SplitMix64::new(seed);
    for _ in 0..tries {
        let points: Vec<(f64, f64)> = (0..n).map(|_| (rng.next_f64(), rng.next_f64())).collect();
        let edges = closest_pairs(&points, m);
        if Groups::of(n, &edges, full_set(edges.len())).count() == 1 {
            return Ok((points, edges));
        }
    }
    Err(GeometricFailure::Disconnected { tries })
}

/// The points of a random geometric graph (agent i at `.0[i]`) and its
/// edges (`.1`, as [`geometric`] gives them).
pub type GeometricGraph = (Vec<(f64, f64)>, Vec<(usize, usize)>);

/// The `m` closest pairs i < j of `points`, in lexicographic order.
/// Pairs are ranked by the squared Euclidean distance
/// (x_i - x_j)^2 + (y_i - y_j)^2 computed in f64, ties by (i, j)
/// lexicographic; all pairs when `m` is larger than their number.
#[must_use]
pub fn closest_pairs(points: &[(f64, f64)], m: usize) -> Vec<(usize, usize)> {
    let n = points.len();
    let mut pairs: Vec<(f64, usize, usize)> = Vec::with_capacity(n * n.saturating_sub(1) / 2);
    for (i, &(xi, yi)) in points.iter().enumerate() {
        for (j, &(xj, yj)) in points.iter().enumerate().skip(i + 1) {
            let (dx, dy) = (xi - xj, yi - yj);
            pairs.push((dx * dx + dy * dy, i, j));
        }
    }
    let rank = |a: &(f64, usize, usize), b: &(f64, usize, usize)| a.0.total_cmp(&b.0).then((a.1, a.2).cmp(&(b.1, b.2)));
    if m < pairs.len() {
        // Only the m smallest are wanted: select them, then order them.
        if m > 0 {
            pairs.select_nth_unstable_by(m - 1, rank);
        }
        pairs.truncate(m);
    }
    let mut edges: Vec<(usize, usize)> = pairs.iter().map(|&(_, i, j)| (i, j)).collect();
    edges.sort_unstable();
    edges
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closest_pairs_break_ties_lexicographically() {
        // The corners of the unit square: four sides of length 1, then the
        // two diagonals; points 0-3 are (0,0), (1,0), (0,1), (1,1).
        let square = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)];
        assert_eq!(closest_pairs(&square, 3), vec![(0, 1), (0, 2), (1, 3)]);
        assert_eq!(closest_pairs(&square, 4), vec![(0, 1), (0, 2), (1, 3), (2, 3)]);
        assert_eq!(closest_pairs(&square, 5), vec![(0, 1), (0, 2), (0, 3), (1, 3), (2, 3)]);
        assert_eq!(closest_pairs(&square, 9).len(), 6);
        assert_eq!(closest_pairs(&square, 0), vec![]);
    }

    #[test]
    fn families_have_expected_sizes() {
        assert_eq!(complete(5).len(), 10);
        assert_eq!(cycle(5).len(), 5);
        assert_eq!(star(5).len(), 4);
        assert_eq!(path(1).len(), 0);
    }
}
