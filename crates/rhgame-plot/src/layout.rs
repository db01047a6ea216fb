//! Where the agents of a network are drawn: a point per agent in the unit
//! square (y upwards), the same for the same scenario on every run.
//!
//! A network that comes with coordinates keeps them: the points a random
//! geometric graph was drawn from (`graph.kind = "geometric"`), or the
//! node keys `x` and `y` of a GraphML file. Coordinates inside the unit
//! square are used as they are; others are scaled uniformly (keeping their
//! aspect ratio) and centred into [0.05, 0.95]^2.
//!
//! Any other network gets a force-directed layout (Fruchterman and
//! Reingold, 1991): agents start evenly on a circle, agent i at angle
//! 2 pi i / n, and for a fixed number of iterations every pair repels with
//! force k^2 / d and every edge attracts with force d^2 / k, where
//! k = sqrt(1 / n) is the ideal distance; each agent moves along its net
//! force by at most a temperature that cools linearly from 0.1 to 0. No
//! randomness and a fixed order of floating-point operations make the
//! points reproducible; the result is scaled into [0.05, 0.95]^2 as above.
//! Each iteration costs O(n^2 + m): well under a second for 250 agents.

use rhgame::Scenario;

/// Where each agent is drawn, in the unit square, and how that was decided.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// Agent i (0-based) at `points[i]`, both coordinates in [0, 1], y
    /// upwards.
    pub points: Vec<(f64, f64)>,
    /// How the points were found, in words ("the graph's coordinates",
    /// "Fruchterman-Reingold, 300 iterations from a circle").
    pub method: String,
}

/// Iterations of the force-directed layout.
const ITERATIONS: usize = 300;
/// The starting temperature: the longest step an agent takes, in the units
/// of the unit square.
const START_TEMPERATURE: f64 = 0.1;
/// The margin left on each side when scaling points into the unit square.
const MARGIN: f64 = 0.05;

/// The layout of `scenario`'s network: the graph's own coordinates when it
/// has them, else a deterministic force-directed layout (see the module
/// documentation).
#[must_use]
pub fn layout(scenario: &Scenario) -> Layout {
    let graph = &scenario.model.graph;
    if let Some(points) = graph.positions().filter(|p| p.len() == graph.n()) {
        let inside = points.iter().all(|&(x, y)| (0.0..=1.0).contains(&x) && (0.0..=1.0).contains(&y));
        let points = if inside { points.to_vec() } else { fit(points) };
        return Layout { points, method: "the graph's coordinates".to_string() };
    }
    let points = fit(&fruchterman_reingold(graph.n(), graph.edges(), ITERATIONS));
    Layout { points, method: format!("Fruchterman-Reingold, {ITERATIONS} iterations from a circle") }
}

/// The force-directed layout of `n` agents joined by `edges`, from a
/// circle, after `iterations` steps (unscaled).
#[expect(clippy::cast_precision_loss, reason = "agent counts and indices are small")]
fn fruchterman_reingold(n: usize, edges: &[(usize, usize)], iterations: usize) -> Vec<(f64, f64)> {
    let mut points: Vec<(f64, f64)> = (0..n)
        .map(|i| {
            let angle = std::f64::consts::TAU * i as f64 / n as f64;
            (0.5 + 0.5 * angle.cos(), 0.5 + 0.5 * angle.sin())
        })
        .collect();
    if n < 2 {
        return points;
    }
    let k = (1.0 / n as f64).sqrt();
    let k2 = k * k;
    let mut moves = vec![(0.0_f64, 0.0_f64); n];
    for step in 0..iterations {
        moves.fill((0.0, 0.0));
        for i in 0..n {
            for j in i + 1..n {
                let (mut dx, mut dy) = (points[i].0 - points[j].0, points[i].1 - points[j].1);
                let mut d2 = dx * dx + dy * dy;
                if d2 < 1e-18 {
                    // Agents on one spot: part them along a direction fixed
                    // by their indices, never at random.
                    let angle = (i * 7 + j * 13) as f64;
                    (dx, dy) = (1e-6 * angle.cos(), 1e-6 * angle.sin());
                    d2 = dx * dx + dy * dy;
                }
                // Repulsion k^2 / d along the unit vector (dx, dy) / d.
                let f = k2 / d2;
                moves[i].0 += dx * f;
                moves[i].1 += dy * f;
                moves[j].0 -= dx * f;
                moves[j].1 -= dy * f;
            }
        }
        for &(i, j) in edges {
            let (dx, dy) = (points[i].0 - points[j].0, points[i].1 - points[j].1);
            // Attraction d^2 / k along the unit vector: d / k times (dx, dy).
            let f = (dx * dx + dy * dy).sqrt() / k;
            moves[i].0 -= dx * f;
            moves[i].1 -= dy * f;
            moves[j].0 += dx * f;
            moves[j].1 += dy * f;
        }
        let temperature = START_TEMPERATURE * (1.0 - step as f64 / iterations as f64);
        for (p, &(mx, my)) in points.iter_mut().zip(&moves) {
            let length = (mx * mx + my * my).sqrt();
            if length > 0.0 && length.is_finite() {
                let step = length.min(temperature) / length;
                p.0 += mx * step;
                p.1 += my * step;
            }
        }
    }
    points
}

/// `points` scaled uniformly and centred into [MARGIN, 1 - MARGIN]^2; a
/// single spot (or no finite extent) goes to the centre.
fn fit(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let finite = || points.iter().filter(|p| p.0.is_finite() && p.1.is_finite());
    let (mut lo, mut hi) = ((f64::INFINITY, f64::INFINITY), (f64::NEG_INFINITY, f64::NEG_INFINITY));
    for &(x, y) in finite() {
        lo = (lo.0.min(x), lo.1.min(y));
        hi = (hi.0.max(x), hi.1.max(y));
    }
    let span = (hi.0 - lo.0).max(hi.1 - lo.1);
    if !(span.is_finite() && span > 0.0) {
        return vec![(0.5, 0.5); points.len()];
    }
    let scale = (1.0 - 2.0 * MARGIN) / span;
    let centre = (f64::midpoint(lo.0, hi.0), f64::midpoint(lo.1, hi.1));
    points
        .iter()
        .map(|&(x, y)| {
            let place = |v: f64, c: f64| if v.is_finite() { (0.5 + (v - c) * scale).clamp(0.0, 1.0) } else { 0.5 };
            (place(x, centre.0), place(y, centre.1))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fitting_keeps_the_aspect_ratio_inside_the_margin() {
        let fitted = fit(&[(0.0, 0.0), (10.0, 5.0), (4.0, 1.0)]);
        let near = |p: (f64, f64), q: (f64, f64)| (p.0 - q.0).abs() < 1e-12 && (p.1 - q.1).abs() < 1e-12;
        assert!(near(fitted[0], (0.05, 0.275)) && near(fitted[1], (0.95, 0.725)), "{fitted:?}");
        assert!(near(fitted[2], (0.41, 0.365)), "{fitted:?}");
        assert_eq!(fit(&[(3.0, 3.0), (3.0, 3.0)]), vec![(0.5, 0.5); 2]);
        assert!(fit(&[]).is_empty());
    }

    #[test]
    fn a_path_is_laid_out_with_neighbours_closer_than_its_ends() {
        let points = fruchterman_reingold(5, &[(0, 1), (1, 2), (2, 3), (3, 4)], ITERATIONS);
        let d = |a: usize, b: usize| (points[a].0 - points[b].0).hypot(points[a].1 - points[b].1);
        for i in 0..4 {
            assert!(d(i, i + 1) < d(0, 4), "{points:?}");
        }
    }
}
