//! `weights`: varying the utility weights a and b = 1 - a on the 4-agent
//! path (paper Sec. 8.1.1, Figs. 1-5). The states and edges at a = 0.1 and
//! a = 0.9, and z_20 and -sum c against a, with the critical a where z_20
//! jumps; and the same critical a for other weights a_ij, which the paper
//! does not give.

use rhgame::bits::Bits as _;
use std::fmt::Write as _;

use rhgame::Scenario;
use rhgame::rolling::Run;
use rhgame_plot::{LineChart, Marker, Scale, Series};

use super::context::{Ctx, Files, Links};
use super::table::{Claim, Table, Verdict, fixed, num};
use crate::LabError;

const NAME: &str = "weights";

/// One value of a.
#[derive(Clone, Debug)]
pub(crate) struct Point {
    pub(crate) a: f64,
    b: f64,
    weight: f64,
    /// z of x[20].
    pub(crate) z: f64,
    /// -sum of c(G^D_k) over the run.
    pub(crate) neg_sum_c: i64,
    total: f64,
    clusters: usize,
    consensus: bool,
    /// Steps at which edge 3-4 is in G^D_k (not attacked, or recovered).
    edge34_present: usize,
}

fn point(scenario: &Scenario, run: &Run) -> Point {
    let graph = &scenario.model.graph;
    let e34 = graph.edges().iter().position(|&(i, j)| (i, j) == (2, 3));
    Point {
        a: scenario.model.a,
        b: scenario.model.b,
        weight: graph.weights().first().copied().unwrap_or(0.0),
        z: run.steps.last().map_or(0.0, |s| s.outcome.z),
        neg_sum_c: -run.steps.iter().map(|s| s.outcome.group_index).sum::<i64>(),
        total: run.total_applied_utility(),
        clusters: run.clusters.by_links.len(),
        consensus: run.clusters.consensus(),
        edge34_present: e34.map_or(0, |e| run.steps.iter().filter(|s| !s.actions.removed().contains(e)).count()),
    }
}

/// The largest jump of z_20 between neighbouring values of a: (index of
/// the lower a, jump), `None` when z_20 never changes.
pub(crate) fn critical(points: &[Point]) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for (i, w) in points.windows(2).enumerate() {
        let jump = (w[1].z - w[0].z).abs();
        if jump > best.map_or(1e-9, |b| b.1) {
            best = Some((i, jump));
        }
    }
    best.map(|b| b.0)
}

/// The experiment's results.
pub(crate) struct Weights {
    pub(crate) points: Vec<Point>,
    /// One panel per a of Figs. 1-4: (a, consensus, steps with 3-4 present).
    panels: Vec<(f64, bool, usize, usize)>,
    /// (a_ij, the points of its a sweep).
    by_weight: Vec<(f64, Vec<Point>)>,
}

pub(crate) fn run(ctx: &Ctx, files: &mut Files) -> Result<Weights, LabError> {
    let sweep = ctx.sweep("weights.sweep.toml")?;
    let runs = ctx.runs(&sweep, |_, scenario, run| (scenario.clone(), run.clone()))?;
    let points: Vec<Point> = runs.iter().map(|(s, r)| point(s, r)).collect();
    let mut panels = Vec::new();
    for target in [0.1, 0.9] {
        let Some((scenario, run)) = runs.iter().find(|(s, _)| (s.model.a - target).abs() < 1e-12) else {
            return Err(LabError::Input(format!(
                "{}: no grid point with game.a = {target} (the panels of Figs. 1-4)",
                sweep.file
            )));
        };
        let label = num(target);
        let title = format!("path, a = {label}, b = {}", num(scenario.model.b));
        files.chart(&format!("states-a{label}"), &rhgame_plot::states_chart(run, &format!("{title}: agent states")))?;
        files.chart(
            &format!("edges-a{label}"),
            &rhgame_plot::edges_chart(scenario, run, &format!("{title}: edges of G^D_k")),
        )?;
        let p = point(scenario, run);
        panels.push((target, p.consensus, p.edge34_present, run.steps.len()));
    }

    let mut table = Table::new(&[
        "a",
        "b",
        "z_20",
        "neg_sum_c",
        "total_applied_utility",
        "clusters_by_links",
        "consensus",
        "steps_with_edge_3_4",
    ]);
    for p in &points {
        table.push(vec![
            num(p.a),
            num(p.b),
            num(p.z),
            p.neg_sum_c.to_string(),
            num(p.total),
            p.clusters.to_string(),
            u8::from(p.consensus).to_string(),
            p.edge34_present.to_string(),
        ]);
    }
    files.table("sweep.csv", &table)?;

    let marker = critical(&points).map(|i| {
        let (lo, hi) = (points[i].a, points[i + 1].a);
        Marker::new(lo / 2.0 + hi / 2.0, format!("critical a in ({}, {})", fixed(lo, 2), fixed(hi, 2)))
    });
    let line = |title: &str, y_label: &str, y_scale: Scale, values: Vec<(f64, f64)>| {
        rhgame_plot::line_chart(&LineChart {
            title: title.to_string(),
            x_label: format!("{} (b = 1 - a)", rhgame_plot::label("game.a").text),
            y_label: y_label.to_string(),
            series: vec![Series::new("", values)],
            markers: marker.clone().into_iter().collect(),
            integer_x: false,
            y_scale,
            gradient: None,
        })
    };
    let z = points.iter().map(|p| (p.a, p.z)).collect();
    files.chart("z20", &line("path: z at k = 20 against a", "state difference z_20", Scale::Auto, z))?;
    #[expect(clippy::cast_precision_loss, reason = "a sum of at most 20 small integers")]
    let c_points = points.iter().map(|p| (p.a, p.neg_sum_c as f64)).collect();
    files.chart(
        "sum-c",
        &line(
            "path: -sum of c(G^D_k), k = 0..19, against a",
            "agent-group index, -sum_k c(G^D_k)",
            Scale::Count,
            c_points,
        ),
    )?;

    let aij = ctx.sweep("weights-aij.sweep.toml")?;
    let all: Vec<Point> = ctx.runs(&aij, |_, scenario, run| point(scenario, run))?;
    let mut by_weight: Vec<(f64, Vec<Point>)> = Vec::new();
    for p in all {
        match by_weight.last_mut() {
            Some((w, ps)) if (*w - p.weight).abs() < 1e-12 => ps.push(p),
            _ => by_weight.push((p.weight, vec![p])),
        }
    }
    let mut t = Table::new(&["a_ij", "a", "z_20", "neg_sum_c", "consensus"]);
    let mut crit = Table::new(&["a_ij", "critical_a_low", "critical_a_high", "z_20_low", "z_20_high"]);
    for (w, ps) in &by_weight {
        for p in ps {
            t.push(vec![num(*w), num(p.a), num(p.z), p.neg_sum_c.to_string(), u8::from(p.consensus).to_string()]);
        }
        let row = match critical(ps) {
            Some(i) => vec![num(*w), num(ps[i].a), num(ps[i + 1].a), num(ps[i].z), num(ps[i + 1].z)],
            None => vec![num(*w), String::new(), String::new(), String::new(), String::new()],
        };
        crit.push(row);
    }
    files.table("aij.csv", &t)?;
    files.table("critical-a-by-aij.csv", &crit)?;
    Ok(Weights { points, panels, by_weight })
}

impl Weights {
    fn critical_text(points: &[Point]) -> String {
        critical(points).map_or_else(
            || "none (z_20 is the same for every a)".to_string(),
            |i| format!("between a = {} and {}", fixed(points[i].a, 2), fixed(points[i + 1].a, 2)),
        )
    }

    /// The critical interval lies in the paper's 0.4 < a < 0.5.
    fn in_paper_interval(points: &[Point]) -> bool {
        critical(points).is_some_and(|i| points[i].a >= 0.4 - 1e-9 && points[i + 1].a <= 0.5 + 1e-9)
    }

    pub(crate) fn verdict(&self) -> Verdict {
        let small = self.panels.iter().find(|p| p.0 < 0.5);
        let large = self.panels.iter().find(|p| p.0 > 0.5);
        let consensus_small = small.is_some_and(|p| p.1);
        let none_large = large.is_some_and(|p| !p.1);
        let no_black_34 = large.is_some_and(|p| p.2 == 0);
        let interval = Self::in_paper_interval(&self.points);
        let matching: Vec<String> =
            self.by_weight.iter().filter(|(_, ps)| Self::in_paper_interval(ps)).map(|(w, _)| num(*w)).collect();
        let text = format!(
            "consensus at a = 0.1: {}; at a = 0.9: {}; edge 3-4 in G^D_k at {} of the steps at a = 0.9 (paper: \
             never); z_20 jumps {} (paper: 0.4 < a < 0.5){}",
            if consensus_small { "yes (paper: yes)" } else { "no (paper: yes)" },
            if none_large { "no (paper: no)" } else { "yes (paper: no)" },
            large.map_or(0, |p| p.2),
            Self::critical_text(&self.points),
            if interval {
                String::new()
            } else if matching.is_empty() {
                "; no a_ij tried puts the jump there".to_string()
            } else {
                format!("; a_ij = {} would put it there", matching.join(", "))
            }
        );
        let yes_no = |b: bool| if b { "yes" } else { "no" };
        let claims = vec![
            Claim::new(
                "with a = 0.1 the agents reach consensus",
                "one link cluster at a = 0.1",
                format!("consensus: {}", yes_no(small.is_some_and(|p| p.1))),
                consensus_small,
            ),
            Claim::new(
                "with a = 0.9 there is no consensus",
                "more than one link cluster at a = 0.9",
                format!("consensus: {}", yes_no(large.is_some_and(|p| p.1))),
                none_large,
            ),
            Claim::new(
                "with a = 0.9 edge 3-4 is never in G^D_k",
                "3-4 in G^D_k at 0 of the 20 steps",
                format!("at {} of the 20 steps", large.map_or(0, |p| p.2)),
                no_black_34,
            ),
            Claim::new(
                "z_20 changes at a critical value 0.4 < a < 0.5",
                "the largest jump of z_20 between neighbouring a lies in [0.4, 0.5]",
                Self::critical_text(&self.points),
                interval,
            ),
        ];
        Verdict::of(claims, text)
    }

    pub(crate) fn section(&self, links: Links) -> String {
        let mut s = String::new();
        s.push_str(
            "Configuration: `examples/paper/weights.toml`, `weights.sweep.toml` (a = 0, 0.05, ..., 1, b = 1 - a) \
             and `weights-aij.sweep.toml`. Given by the paper: the path, x0, beta = beta_D = 1, h = beta_strong = 2, \
             kappa_A = rho_A = 2.6, rho_D = 0.3, kappa_D = 0.8. Chosen: a_ij = 0.2, T = 1, K = 20; z_20 is the state \
             difference of x[20], -sum c is over k = 0..19.\n\n",
        );
        s.push_str(
            "**Paper.** With small a (a = 0.1) the attacker splits the agents into groups often but consensus \
             happens; with large a (a = 0.9) it keeps the states apart, edge 3-4 is never present, and there is no \
             consensus. z_20 and -sum c stay nearly constant over ranges of a and change at a critical value \
             0.4 < a < 0.5.\n\n",
        );
        let figures = [
            ("states-a0.1.png", "a = 0.1: states (Fig. 1)"),
            ("states-a0.9.png", "a = 0.9: states (Fig. 3)"),
            ("edges-a0.1.png", "a = 0.1: edges (Fig. 2)"),
            ("edges-a0.9.png", "a = 0.9: edges (Fig. 4)"),
            ("z20.png", "z_20 against a (Fig. 5)"),
            ("sum-c.png", "-sum c against a (Fig. 5)"),
        ]
        .map(|(f, c)| (f.to_string(), c.to_string()));
        s.push_str(&super::context::image_grid(links, NAME, &figures, 2));
        let mut t = Table::new(&["a", "z_20", "-sum c", "clusters (links)", "consensus"]);
        for p in &self.points {
            t.push(vec![
                fixed(p.a, 2),
                fixed(p.z, 3),
                p.neg_sum_c.to_string(),
                p.clusters.to_string(),
                if p.consensus { "yes".to_string() } else { "no".to_string() },
            ]);
        }
        let _ = write!(s, "\n**rhgame** (`sweep.csv`):\n\n{}\n", t.markdown());
        let mut c = Table::new(&["a_ij", "z_20 jumps", "from", "to"]);
        for (w, ps) in &self.by_weight {
            let (lo, hi) =
                critical(ps).map_or((String::new(), String::new()), |i| (fixed(ps[i].z, 3), fixed(ps[i + 1].z, 3)));
            c.push(vec![num(*w), Self::critical_text(ps), lo, hi]);
        }
        let _ = write!(
            s,
            "The weights a_ij are not in the paper; the critical a for other uniform a_ij \
             (`critical-a-by-aij.csv`, all points in `aij.csv`):\n\n{}\n",
            c.markdown()
        );
        let v = self.verdict();
        s.push_str(&v.markdown());
        s
    }
}
