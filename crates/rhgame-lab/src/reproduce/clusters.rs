//! `clusters`: the number of clusters at k = 50 with b = 0 on the most
//! connected 5-agent graph with |E| edges, against rho_A / beta_strong
//! (paper Sec. 8.1.3, Fig. 13): a heatmap with the counts in the cells,
//! lem3.5's line rho_A / beta_strong = |E| and lem3's rho_A / beta_strong =
//! lambda on it, and the theory's numbers per cell.

use std::fmt::Write as _;

use rhgame::text::count;
use rhgame::theory::{self, DEFAULT_THETA_BUDGET};
use rhgame_plot::{Heatmap, Overlay};

use super::context::{Ctx, Files, Links};
use super::table::{Claim, Table, Verdict, count_f64, fixed, num, verb};
use crate::LabError;

const NAME: &str = "clusters";

/// One cell of the heatmap.
#[derive(Clone, Debug)]
pub(crate) struct Cell {
    /// |E|.
    pub(crate) m: usize,
    /// rho_A / beta_strong.
    pub(crate) ratio: f64,
    lambda: usize,
    /// lem5.5: Theta_{floor(ratio)}.
    theta_bound: usize,
    /// Link clusters (docs/MODEL.md), the heatmap's value.
    pub(crate) clusters: usize,
    by_state: usize,
}

/// The experiment's results.
pub(crate) struct Clusters {
    pub(crate) cells: Vec<Cell>,
    n: usize,
}

fn ratio_of(scenario: &rhgame::Scenario) -> f64 {
    let a = &scenario.model.attacker;
    a.rho.ratio(a.beta_strong)
}

/// Where a threshold falls on a grid of increasing `centres`: halfway
/// between the last centre below it and the first at or above it (the grid's
/// end, half a cell out, when there is none).
fn boundary(centres: &[f64], threshold: f64) -> f64 {
    let first = centres.iter().position(|&c| c >= threshold);
    let half = |i: usize, j: usize| (centres[j] - centres[i]) / 2.0;
    match (first, centres.len()) {
        (_, 0) => threshold,
        (Some(0), n) => centres[0] - if n > 1 { half(0, 1) } else { 0.5 },
        (Some(i), _) => centres[i - 1] / 2.0 + centres[i] / 2.0,
        (None, n) => centres[n - 1] + if n > 1 { half(n - 2, n - 1) } else { 0.5 },
    }
}

/// Quick mode's ratios: the odd whole ones.
fn quick_ratio(r: f64) -> bool {
    (r.rem_euclid(2.0) - 1.0).abs() < 1e-9
}

pub(crate) fn run(ctx: &Ctx, files: &mut Files) -> Result<Clusters, LabError> {
    let mut sweep = ctx.sweep("clusters.sweep.toml")?;
    if ctx.quick {
        sweep.points.retain(|p| quick_ratio(ratio_of(&p.scenario)));
    }
    let runs = ctx.runs(&sweep, |_, scenario, run| {
        (scenario.model.graph.clone(), ratio_of(scenario), scenario.model.attacker, run.clusters.clone())
    })?;
    let n = sweep.points.first().map_or(0, |p| p.scenario.model.graph.n());
    let mut cells = Vec::with_capacity(runs.len());
    for (graph, ratio, attacker, clusters) in runs {
        let theta = theory::theta(&graph, DEFAULT_THETA_BUDGET)?;
        let floor = usize::try_from(attacker.rho.units_of(attacker.beta_strong)).unwrap_or(usize::MAX);
        cells.push(Cell {
            m: graph.m(),
            ratio,
            lambda: theory::edge_connectivity(&graph),
            theta_bound: theta.at(floor),
            clusters: clusters.by_links.len(),
            by_state: clusters.by_state.len(),
        });
    }

    let mut table =
        Table::new(&["edges", "ratio", "lambda", "lem5_5_theta_bound", "clusters_by_links", "clusters_by_state"]);
    for c in &cells {
        table.push(vec![
            c.m.to_string(),
            num(c.ratio),
            c.lambda.to_string(),
            c.theta_bound.to_string(),
            c.clusters.to_string(),
            c.by_state.to_string(),
        ]);
    }
    files.table("cells.csv", &table)?;
    let result = Clusters { cells, n };
    files.chart("heatmap", &rhgame_plot::heatmap(&result.heatmap()).with_size(1200, 700))?;
    Ok(result)
}

impl Clusters {
    fn ratios(&self) -> Vec<f64> {
        let mut r: Vec<f64> = self.cells.iter().map(|c| c.ratio).collect();
        r.sort_by(f64::total_cmp);
        r.dedup();
        r
    }

    fn edges(&self) -> Vec<usize> {
        let mut e: Vec<usize> = self.cells.iter().map(|c| c.m).collect();
        e.sort_unstable();
        e.dedup();
        e
    }

    fn heatmap(&self) -> Heatmap {
        let (x, y) = (self.ratios(), self.edges());
        let values = y
            .iter()
            .map(|&m| {
                x.iter()
                    .map(|&r| {
                        self.cells
                            .iter()
                            .find(|c| c.m == m && (c.ratio - r).abs() < 1e-12)
                            .map_or(f64::NAN, |c| count_f64(c.clusters))
                    })
                    .collect()
            })
            .collect();
        // Both conditions are drawn along cell boundaries, between the last
        // ratio below the threshold and the first at or above it, so that
        // the lines never cover a count.
        let stairs = |threshold: &dyn Fn(&Cell) -> f64| {
            let mut points = Vec::new();
            for &m in &y {
                if let Some(c) = self.cells.iter().find(|c| c.m == m) {
                    let row = count_f64(m);
                    let b = boundary(&x, threshold(c));
                    points.push((b, row - 0.5));
                    points.push((b, row + 0.5));
                }
            }
            points
        };
        let sufficient = Overlay::new(
            "lem3.5: rho_A/beta_strong = |E| (right of it, sufficient for 5 clusters)",
            stairs(&|c| count_f64(c.m)),
        );
        let necessary = Overlay::new(
            "lem3: rho_A/beta_strong = lambda (left of it, consensus must happen)",
            stairs(&|c| count_f64(c.lambda)),
        );
        Heatmap {
            title: format!("Clusters at k = 50 (link clusters), n = {}, b = 0, most connected graphs", self.n),
            x_label: "ratio rho_A / beta_strong (strong attacks affordable per step)".to_string(),
            y_label: "number of edges |E|".to_string(),
            x,
            y: y.iter().map(|&m| count_f64(m)).collect(),
            values,
            value_label: "number of clusters".to_string(),
            value_scale: rhgame_plot::Scale::Count,
            overlays: vec![sufficient, necessary],
        }
    }

    /// Cells where lem3.5's condition holds.
    fn sufficient(&self) -> impl Iterator<Item = &Cell> {
        self.cells.iter().filter(|c| c.ratio >= count_f64(c.m))
    }

    /// Cells where lem3's necessary condition fails.
    fn below_necessary(&self) -> impl Iterator<Item = &Cell> {
        self.cells.iter().filter(|c| c.ratio < count_f64(c.lambda))
    }

    /// Mean clusters per |E|, ascending |E|.
    fn row_means(&self) -> Vec<(usize, f64)> {
        self.edges()
            .into_iter()
            .map(|m| {
                let row: Vec<&Cell> = self.cells.iter().filter(|c| c.m == m).collect();
                (m, row.iter().map(|c| count_f64(c.clusters)).sum::<f64>() / count_f64(row.len().max(1)))
            })
            .collect()
    }

    pub(crate) fn verdict(&self) -> Verdict {
        let suff: Vec<&Cell> = self.sufficient().collect();
        let suff_ok = suff.iter().filter(|c| c.clusters == self.n).count();
        let below: Vec<&Cell> = self.below_necessary().collect();
        let below_ok = below.iter().filter(|c| c.clusters == 1).count();
        let means = self.row_means();
        let decreasing = means.windows(2).all(|w| w[1].1 <= w[0].1 + 1e-12);
        let over = self.cells.iter().filter(|c| c.clusters > c.theta_bound).count();
        let early = self.cells.iter().filter(|c| c.ratio < count_f64(c.m) && c.clusters == self.n).count();
        let text = format!(
            "{suff_ok} of the {} with rho_A/beta_strong >= |E| {} {} (lem3.5), {} below |E| {}; {below_ok} of the \
             {} with rho_A/beta_strong < lambda {} 1 (lem3); the mean number of clusters per |E| = {} is {} ({}); \
             {} {} lem5.5's bound Theta_floor(rho_A/beta_strong)",
            count(suff.len(), "cell"),
            verb(suff_ok, "has", "have"),
            count(self.n, "cluster"),
            count(early, "cell"),
            verb(early, "does", "do"),
            count(below.len(), "cell"),
            verb(below_ok, "has", "have"),
            means.iter().map(|m| m.0.to_string()).collect::<Vec<_>>().join(", "),
            means.iter().map(|m| fixed(m.1, 2)).collect::<Vec<_>>().join(", "),
            if decreasing { "fewer clusters in more connected graphs" } else { "not decreasing in |E|" },
            count(over, "cell"),
            verb(over, "exceeds", "exceed"),
        );
        let claims = vec![
            Claim::new(
                "lem3.5: with rho_A/beta_strong >= |E| every agent is its own cluster",
                format!("{} clusters in every such cell", self.n),
                format!("{suff_ok} of {}", count(suff.len(), "cell")),
                suff_ok == suff.len(),
            ),
            Claim::new(
                "lem3: with rho_A/beta_strong < lambda the agents reach consensus",
                "1 cluster in every such cell",
                format!("{below_ok} of {}", count(below.len(), "cell")),
                below_ok == below.len(),
            ),
            Claim::new(
                "Fig. 13: fewer clusters in more connected graphs",
                "the mean over the ratios does not increase with |E|",
                means.iter().map(|m| format!("{}: {}", m.0, fixed(m.1, 2))).collect::<Vec<_>>().join(", "),
                decreasing,
            ),
        ];
        Verdict::of(claims, text)
    }

    pub(crate) fn section(&self, links: Links) -> String {
        let mut s = String::new();
        s.push_str(
            "Configuration: `examples/paper/clusters.toml` and `clusters.sweep.toml`. Given by the paper: n = 5, the \
             most connected graph for each |E| = 4..10, b = 0, clusters at k = 50. Chosen: a = 1, h = 2, T = 1, \
             beta_strong = 1, beta = 0.5, kappa_A = rho_A, a defender that recovers every normal attack \
             (kappa_D = rho_D = 10), a_ij = 0.2, x0 = [0.9, 0.4, -0.2, -0.5, -1.0], K = 50. Clusters are \
             counted by links: the components of the union of G^D_k over k = 40..49.\n\n",
        );
        s.push_str(
            "**Paper.** With rho_A/beta_strong >= |E| all 5 agents are separated (lem3.5), in the other corner \
             the agents reach one cluster, and more connected graphs form fewer clusters.\n\n",
        );
        s.push_str(&super::context::image_grid(
            links,
            NAME,
            &[("heatmap.png".to_string(), "Clusters at k = 50 (Fig. 13)".to_string())],
            1,
        ));
        let means = self.row_means();
        let mut t = Table::new(&["|E|", "lambda", "mean clusters", "first ratio with 5 clusters"]);
        for (m, mean) in &means {
            let lambda = self.cells.iter().find(|c| c.m == *m).map_or(0, |c| c.lambda);
            let first = self
                .cells
                .iter()
                .filter(|c| c.m == *m && c.clusters == self.n)
                .map(|c| c.ratio)
                .fold(None, |acc: Option<f64>, r| Some(acc.map_or(r, |a| a.min(r))));
            t.push(vec![
                m.to_string(),
                lambda.to_string(),
                fixed(*mean, 2),
                first.map_or_else(|| "none".to_string(), num),
            ]);
        }
        let _ = write!(s, "\n**rhgame** (`cells.csv`):\n\n{}\n", t.markdown());
        let v = self.verdict();
        s.push_str(&v.markdown());
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[expect(clippy::float_cmp, reason = "halves of exact binary fractions")]
    fn boundaries_fall_between_cells() {
        let x = [0.5, 1.0, 1.5, 2.0];
        assert_eq!(boundary(&x, 1.0), 0.75);
        assert_eq!(boundary(&x, 1.2), 1.25);
        assert_eq!(boundary(&x, 0.1), 0.25);
        assert_eq!(boundary(&x, 9.0), 2.25);
        assert!(quick_ratio(3.0) && !quick_ratio(2.0) && !quick_ratio(1.5));
    }
}
