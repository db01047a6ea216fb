//! `horizon` and `period`: the players' performance under varying horizon
//! length h (T = 1) and game period T (h = 3) on the 3-agent path and
//! complete graphs over 1000 random initial states (paper Sec. 8.2,
//! Figs. 11a and 13a, Tables tab2 and tab3), under every reading of the
//! model's open choices ([`super::readings`]) and both readings of the
//! paper's "beta_strong = 2 beta = 1".
//!
//! Every case is reduced to its per-step data (cumulative applied utility at
//! each k, S_0, cumulative attacks at k = 9 and 19); the means are summed in
//! case order, so they are the same bytes on any number of threads. The
//! paper's statements are checked one by one for each reading, and the
//! readings under which most of them hold are named. `period` also runs
//! Table tab3's rows h = 1, 2 (T = 1) and the tab3 calibration
//! ([`super::readings`]), and sets each of the table's 20 published numbers
//! beside rhgame's (`tab3.csv`).

use rhgame::bits::Bits as _;
use std::fmt::Write as _;

use rhgame::graph::EdgeSet;
use rhgame::text::float;
use rhgame_plot::{LineChart, Series};

use super::context::{Ctx, Files, Links};
use super::readings::Reading;
use super::table::{self, Claim, Table, Verdict, count_f64, fixed, verb};
use crate::LabError;

/// Which of the two experiments.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    /// h = 1, 2, 3 with T = 1.
    Horizon,
    /// T = 1, 2, 3 with h = 3.
    Period,
}

impl Kind {
    fn name(self) -> &'static str {
        match self {
            Kind::Horizon => "horizon",
            Kind::Period => "period",
        }
    }

    /// The sweep files it runs under every reading.
    fn files(self) -> &'static [&'static str] {
        match self {
            Kind::Horizon => &["horizon.sweep.toml"],
            Kind::Period => &["period.sweep.toml", "tab3.sweep.toml"],
        }
    }

    fn letter(self) -> &'static str {
        match self {
            Kind::Horizon => "h",
            Kind::Period => "T",
        }
    }
}

/// The steps at which the paper's Table tab3 counts attacks.
const AT: [usize; 2] = [9, 19];

/// The quantities of Table tab3, in the order of [`TAB3`]'s values: the
/// mean sums over m = 0..k of |N_m| (normal) and |S_m| (strong).
const TAB3_QUANTITIES: [&str; 4] = ["normal_k9", "normal_k19", "strong_k9", "strong_k19"];

/// The paper's Table tab3 ("Average total number of edges attacked in the
/// path graph", Sec. 8.2.2), as printed: (h, T) and the four quantities of
/// [`TAB3_QUANTITIES`].
const TAB3: [((usize, usize), [&str; 4]); 5] = [
    ((1, 1), ["7", "16", "5", "6"]),
    ((2, 1), ["0", "0", "8", "13.959"]),
    ((3, 1), ["0", "0", "7.993", "13.971"]),
    ((3, 2), ["0", "0", "8", "13.970"]),
    ((3, 3), ["2.970", "4.970", "7.003", "11.015"]),
];

/// How far one of rhgame's numbers may be from the paper's for Table tab3
/// to count as reproduced: the paper prints three decimals of means over
/// random initial states, whose sampling alone moves them by a few
/// hundredths.
const TAB3_TOLERANCE: f64 = 0.05;

/// One number of Table tab3 beside rhgame's.
#[derive(Clone, Debug)]
pub(crate) struct Tab3Cell {
    h: usize,
    t: usize,
    quantity: &'static str,
    /// As the paper prints it.
    paper_text: &'static str,
    paper: f64,
    rhgame: f64,
}

impl Tab3Cell {
    fn deviation(&self) -> f64 {
        (self.rhgame - self.paper).abs()
    }

    fn at(&self) -> String {
        format!("(h, T) = ({}, {}), {}", self.h, self.t, self.quantity)
    }
}

/// One case reduced to what the figures and tables need.
#[derive(Clone, Debug)]
pub(crate) struct CaseData {
    state: u64,
    x0: Vec<f64>,
    /// sum_{t <= k} r_t for every k.
    cum: Vec<f64>,
    /// S_0.
    s0: EdgeSet,
    /// Edge-steps normally and strongly attacked over k = 0..=AT[i].
    normal: [u64; 2],
    strong: [u64; 2],
}

/// The cases of one grid point and their means.
#[derive(Clone, Debug)]
pub(crate) struct Group {
    /// The reading of the model's open choices (its label).
    model: String,
    /// beta_strong and beta, exact decimals.
    beta_strong: String,
    beta: String,
    /// "path" or "complete".
    graph: String,
    h: usize,
    t: usize,
    /// The mean of sum_{t <= k} r_t for every k.
    pub(crate) mean_cum: Vec<f64>,
    pub(crate) mean_normal: [f64; 2],
    pub(crate) mean_strong: [f64; 2],
    cases: Vec<CaseData>,
    /// Edge names of the graph, for S_0.
    edge_names: Vec<String>,
}

impl Group {
    /// The whole reading: the model's, then beta_strong and beta.
    fn reading(&self) -> String {
        format!("{}; {}", self.model, self.betas())
    }

    fn betas(&self) -> String {
        format!("beta_strong = {}, beta = {}", self.beta_strong, self.beta)
    }

    pub(crate) fn final_mean(&self) -> f64 {
        self.mean_cum.last().copied().unwrap_or(0.0)
    }

    fn set(&self, s: EdgeSet) -> String {
        let names: Vec<&str> =
            self.edge_names.iter().enumerate().filter(|&(e, _)| s.contains(e)).map(|(_, n)| n.as_str()).collect();
        names.join(" ")
    }
}

/// One of the paper's statements, checked.
#[derive(Clone, Debug)]
pub(crate) struct Check {
    pub(crate) paper: String,
    /// The test applied to the data.
    pub(crate) threshold: String,
    rhgame: String,
    pub(crate) holds: bool,
}

/// The experiment's results.
pub(crate) struct Study {
    kind: Kind,
    /// The readings of the model run, in order.
    models: Vec<Reading>,
    pub(crate) groups: Vec<Group>,
    states: u64,
}

fn mean(values: impl Iterator<Item = f64>, count: usize) -> f64 {
    values.sum::<f64>() / count_f64(count.max(1))
}

pub(crate) fn run(ctx: &Ctx, files: &mut Files, kind: Kind) -> Result<Study, LabError> {
    let mut groups = Vec::new();
    let mut states = 0;
    for reading in &ctx.readings {
        for file in kind.files() {
            let sweep = ctx.sweep_under(file, reading)?;
            states = sweep.states.count();
            groups.extend(run_reading(ctx, &sweep, reading)?);
        }
    }
    let study = Study { kind, models: ctx.readings.clone(), groups, states };
    study.write(files)?;
    Ok(study)
}

/// The groups of one reading's sweep, in point order.
fn run_reading(ctx: &Ctx, sweep: &rhgame::Sweep, reading: &Reading) -> Result<Vec<Group>, LabError> {
    let Some(kind_column) = sweep.columns().iter().position(|c| c == "graph.kind") else {
        return Err(LabError::Input(format!("{}: expected a `graph.kind` axis (path, complete)", sweep.file)));
    };
    let count = usize::try_from(sweep.states.count()).unwrap_or(usize::MAX);
    let data = ctx.runs(sweep, |case, scenario, run| {
        let mut cum = Vec::with_capacity(run.steps.len());
        let mut acc = 0.0;
        for s in &run.steps {
            acc += s.outcome.payoff;
            cum.push(acc);
        }
        let through = |k: usize, f: fn(&rhgame::StepActions) -> u32| {
            run.steps.iter().take(k + 1).map(|s| u64::from(f(&s.actions))).sum::<u64>()
        };
        CaseData {
            state: sweep.locate(case).1,
            x0: scenario.x0.clone(),
            cum,
            s0: run.steps.first().map_or(EdgeSet::EMPTY, |s| s.actions.strong),
            normal: AT.map(|k| through(k, |a| a.normal.count())),
            strong: AT.map(|k| through(k, |a| a.strong.count())),
        }
    })?;
    let mut groups = Vec::with_capacity(sweep.points.len());
    for (point, cases) in sweep.points.iter().zip(data.chunks(count.max(1))) {
        let s = &point.scenario;
        let steps = s.steps;
        let mean_cum =
            (0..steps).map(|k| mean(cases.iter().map(|c| c.cum.get(k).copied().unwrap_or(0.0)), cases.len())).collect();
        #[expect(clippy::cast_precision_loss, reason = "counts of a few dozen edge-steps")]
        let avg = |f: &dyn Fn(&CaseData) -> u64| mean(cases.iter().map(|c| f(c) as f64), cases.len());
        groups.push(Group {
            model: reading.label.clone(),
            beta_strong: s.model.attacker.beta_strong.to_string(),
            beta: s.model.attacker.beta.to_string(),
            graph: point.columns[kind_column].clone(),
            h: s.model.horizon,
            t: s.period,
            mean_cum,
            mean_normal: [avg(&|c| c.normal[0]), avg(&|c| c.normal[1])],
            mean_strong: [avg(&|c| c.strong[0]), avg(&|c| c.strong[1])],
            cases: cases.to_vec(),
            edge_names: s.model.graph.edges().iter().map(|&(i, j)| format!("{}-{}", i + 1, j + 1)).collect(),
        });
    }
    Ok(groups)
}

impl Study {
    /// Every reading run, in run order: each reading of the model by
    /// beta_strong.
    pub(crate) fn readings(&self) -> Vec<String> {
        let mut out: Vec<String> = Vec::new();
        for g in &self.groups {
            if !out.contains(&g.reading()) {
                out.push(g.reading());
            }
        }
        out
    }

    /// The first group of `reading`.
    fn first(&self, reading: &str) -> Option<&Group> {
        self.groups.iter().find(|g| g.reading() == reading)
    }

    /// The reading of the model that `reading` belongs to.
    fn model_of(&self, reading: &str) -> Option<&Reading> {
        let g = self.first(reading)?;
        self.models.iter().find(|m| m.label == g.model)
    }

    /// The label of the reading of the model that `reading` belongs to.
    pub(crate) fn model_label(&self, reading: &str) -> Option<String> {
        self.first(reading).map(|g| g.model.clone())
    }

    /// True when `reading` has the model's default reading.
    pub(crate) fn is_default(&self, reading: &str) -> bool {
        self.model_of(reading).is_some_and(Reading::is_default)
    }

    fn find(&self, reading: &str, graph: &str, h: usize, t: usize) -> Option<&Group> {
        self.groups.iter().find(|g| g.reading() == reading && g.graph == graph && g.h == h && g.t == t)
    }

    /// The group of the varied parameter `p` (h or T).
    fn at(&self, reading: &str, graph: &str, p: usize) -> Option<&Group> {
        match self.kind {
            Kind::Horizon => self.find(reading, graph, p, 1),
            Kind::Period => self.find(reading, graph, 3, p),
        }
    }

    /// The chart of `reading` (a PNG name without `.png`).
    fn chart_name(&self, reading: &str) -> String {
        let bs = self.first(reading).map_or_else(String::new, |g| g.beta_strong.clone());
        let stem = format!("utility-bs{bs}");
        self.model_of(reading).map_or(stem.clone(), |m| m.file(&stem))
    }

    fn write(&self, files: &mut Files) -> Result<(), LabError> {
        let mut cum =
            Table::new(&["reading", "beta_strong", "beta", "graph", "h", "T", "k", "mean_cumulative_applied_utility"]);
        let mut attacks = Table::new(&[
            "reading",
            "beta_strong",
            "beta",
            "graph",
            "h",
            "T",
            "cases",
            "mean_normal_k9",
            "mean_strong_k9",
            "mean_normal_k19",
            "mean_strong_k19",
        ]);
        for g in &self.groups {
            let key = [
                g.model.clone(),
                g.beta_strong.clone(),
                g.beta.clone(),
                g.graph.clone(),
                g.h.to_string(),
                g.t.to_string(),
            ];
            for (k, v) in g.mean_cum.iter().enumerate() {
                let mut row = key.to_vec();
                row.extend([k.to_string(), float(*v)]);
                cum.push(row);
            }
            let mut row = key.to_vec();
            row.push(g.cases.len().to_string());
            row.extend([g.mean_normal[0], g.mean_strong[0], g.mean_normal[1], g.mean_strong[1]].map(float));
            attacks.push(row);
        }
        files.table("mean-cumulative-utility.csv", &cum)?;
        files.table("attacks.csv", &attacks)?;
        if self.kind == Kind::Period {
            let mut t = Table::new(&["reading", "h", "T", "quantity", "paper", "rhgame"]);
            for reading in self.readings() {
                for c in self.tab3(&reading) {
                    t.push(vec![
                        reading.clone(),
                        c.h.to_string(),
                        c.t.to_string(),
                        c.quantity.to_string(),
                        c.paper_text.to_string(),
                        float(c.rhgame),
                    ]);
                }
            }
            files.table("tab3.csv", &t)?;
        }
        if self.kind == Kind::Horizon {
            let mut t = Table::new(&[
                "reading",
                "beta_strong",
                "beta",
                "graph",
                "state",
                "x0",
                "strong_k0_h2",
                "strong_k0_h3",
                "strong_set_k0_h2",
                "strong_set_k0_h3",
                "total_applied_utility_h2",
                "total_applied_utility_h3",
            ]);
            for reading in self.readings() {
                for graph in ["path", "complete"] {
                    for (g2, c2, g3, c3) in self.tab2(&reading, graph) {
                        t.push(vec![
                            g2.model.clone(),
                            g2.beta_strong.clone(),
                            g2.beta.clone(),
                            graph.to_string(),
                            c2.state.to_string(),
                            c2.x0.iter().map(|&v| float(v)).collect::<Vec<_>>().join(" "),
                            c2.s0.count().to_string(),
                            c3.s0.count().to_string(),
                            g2.set(c2.s0),
                            g3.set(c3.s0),
                            float(c2.cum.last().copied().unwrap_or(0.0)),
                            float(c3.cum.last().copied().unwrap_or(0.0)),
                        ]);
                    }
                }
            }
            files.table("tab2.csv", &t)?;
        }
        for reading in self.readings() {
            files.chart(&self.chart_name(&reading), &self.chart(&reading))?;
        }
        Ok(())
    }

    /// The initial states of `graph` whose S_0 differs between h = 2 and
    /// h = 3 (Table tab2), in state order.
    fn tab2(&self, reading: &str, graph: &str) -> Vec<(&Group, &CaseData, &Group, &CaseData)> {
        let (Some(g2), Some(g3)) = (self.find(reading, graph, 2, 1), self.find(reading, graph, 3, 1)) else {
            return Vec::new();
        };
        g2.cases.iter().zip(&g3.cases).filter(|(a, b)| a.s0 != b.s0).map(|(a, b)| (g2, a, g3, b)).collect()
    }

    fn chart(&self, reading: &str) -> rhgame_plot::Chart {
        let letter = self.kind.letter();
        let mut series = Vec::new();
        for graph in ["path", "complete"] {
            let curves: Vec<(usize, &Group)> =
                (1..=3).filter_map(|p| self.at(reading, graph, p).map(|g| (p, g))).collect();
            for &(p, g) in &curves {
                let points = g.mean_cum.iter().enumerate().map(|(k, &v)| (count_f64(k), v)).collect();
                // Lines drawn over each other would hide one another: say so.
                let same: Vec<String> = curves
                    .iter()
                    .filter(|(q, other)| *q != p && same_curve(&g.mean_cum, &other.mean_cum))
                    .map(|(q, _)| q.to_string())
                    .collect();
                let note = if same.is_empty() { String::new() } else { format!(" (= {letter} = {})", same.join(", ")) };
                let s = Series::new(format!("{graph}, {letter} = {p}{note}"), points).with_color(p - 1);
                series.push(if graph == "complete" { s.dashed() } else { s });
            }
        }
        let fixed_param = match self.kind {
            Kind::Horizon => "T = 1",
            Kind::Period => "h = 3",
        };
        // The defaults' titles name beta only.
        let what = match self.first(reading) {
            Some(g) if self.is_default(reading) => g.betas(),
            _ => reading.to_string(),
        };
        rhgame_plot::line_chart(&LineChart {
            title: format!("Mean cumulative utility, {fixed_param} ({what})"),
            x_label: "time step k".to_string(),
            y_label: "mean cumulative utility sum_{t <= k} r_t".to_string(),
            series,
            markers: Vec::new(),
            integer_x: true,
            y_scale: rhgame_plot::Scale::Auto,
            gradient: None,
        })
        .with_size(1200, 650)
    }

    /// Table tab3's rows for the path graph under `reading`, those run:
    /// (1, 1), (2, 1), (3, 1), (3, 2), (3, 3).
    fn tab3_rows(&self, reading: &str) -> Vec<&Group> {
        TAB3.iter().filter_map(|&((h, t), _)| self.find(reading, "path", h, t)).collect()
    }

    /// Table tab3's numbers beside rhgame's under `reading`, row by row;
    /// empty unless every row was run.
    pub(crate) fn tab3(&self, reading: &str) -> Vec<Tab3Cell> {
        let mut out = Vec::with_capacity(20);
        for &((h, t), paper) in &TAB3 {
            let Some(g) = self.find(reading, "path", h, t) else {
                return Vec::new();
            };
            let rhgame = [g.mean_normal[0], g.mean_normal[1], g.mean_strong[0], g.mean_strong[1]];
            for ((quantity, paper_text), rhgame) in TAB3_QUANTITIES.into_iter().zip(paper).zip(rhgame) {
                out.push(Tab3Cell {
                    h,
                    t,
                    quantity,
                    paper_text,
                    paper: paper_text.parse().unwrap_or(f64::NAN),
                    rhgame,
                });
            }
        }
        out
    }

    /// The largest deviation from Table tab3 under `reading`, and where;
    /// `None` when the table's rows were not all run.
    pub(crate) fn tab3_deviation(&self, reading: &str) -> Option<(f64, String)> {
        let cells = self.tab3(reading);
        let worst = cells.iter().max_by(|a, b| a.deviation().total_cmp(&b.deviation()))?;
        Some((worst.deviation(), worst.at()))
    }

    /// The readings under which every number of Table tab3 is within
    /// [`TAB3_TOLERANCE`] of the paper's.
    pub(crate) fn tab3_reproduced(&self) -> Vec<String> {
        self.readings()
            .into_iter()
            .filter(|r| self.tab3_deviation(r).is_some_and(|(d, _)| d <= TAB3_TOLERANCE))
            .collect()
    }

    fn final_of(&self, reading: &str, graph: &str, p: usize) -> f64 {
        self.at(reading, graph, p).map_or(f64::NAN, Group::final_mean)
    }

    /// The paper's statements about Fig. 11a / Table tab2 or Fig. 13a /
    /// Table tab3, for one reading. `horizon` supplies tab3's rows
    /// (1, 1) and (2, 1) to the period study.
    pub(crate) fn checks(&self, reading: &str) -> Vec<Check> {
        match self.kind {
            Kind::Horizon => self.horizon_checks(reading),
            Kind::Period => self.period_checks(reading),
        }
    }

    /// Fig. 11a and Table tab2.
    fn horizon_checks(&self, reading: &str) -> Vec<Check> {
        let f = |graph: &str, p: usize| self.final_of(reading, graph, p);
        let two = |a: f64, b: f64| format!("{} vs {}", fixed(a, 2), fixed(b, 2));
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1e-12);
        let mut out = Vec::new();
        let (p1, p2, p3) = (f("path", 1), f("path", 2), f("path", 3));
        let (c1, c2, c3) = (f("complete", 1), f("complete", 2), f("complete", 3));
        out.push(Check {
            paper: "path: h = 1 is far below h = 2 and 3".to_string(),
            threshold: "h = 1 more than 5% below h = 2 and h = 3 at k = 19".to_string(),
            rhgame: format!("h = 1, 2, 3: {}, {}, {}", fixed(p1, 2), fixed(p2, 2), fixed(p3, 2)),
            holds: p1 < 0.95 * p2 && p1 < 0.95 * p3,
        });
        out.push(Check {
            paper: "path: h = 2 and h = 3 almost identical".to_string(),
            threshold: "within 5% at k = 19".to_string(),
            rhgame: format!("{} ({}% apart)", two(p2, p3), fixed(100.0 * rel(p3, p2), 1)),
            holds: rel(p3, p2) <= 0.05,
        });
        out.push(Check {
            paper: "complete: h = 3 above h = 2".to_string(),
            threshold: "h = 3 > h = 2 at k = 19".to_string(),
            rhgame: two(c3, c2),
            holds: c3 > c2,
        });
        out.push(Check {
            paper: "the gain from h = 1 to h = 2 is larger in the path than in the complete graph".to_string(),
            threshold: "path gain > complete gain at k = 19".to_string(),
            rhgame: format!("path {}, complete {}", fixed(p2 - p1, 2), fixed(c2 - c1, 2)),
            holds: p2 - p1 > c2 - c1,
        });
        let rows = self.tab2(reading, "path");
        let more = rows.iter().filter(|r| r.1.s0.count() > r.3.s0.count()).count();
        let differ = verb(rows.len(), "states differs", "states differ");
        let better = rows.iter().filter(|r| r.3.cum.last() > r.1.cum.last()).count();
        out.push(Check {
            paper: "tab2: where the first strong attacks differ (path), h = 2 attacks more edges at k = 0 \
                    than h = 3"
                .to_string(),
            threshold: "in more than half of those states".to_string(),
            rhgame: format!("{} of {} {}; h = 2 attacks more in {more}", rows.len(), self.states, differ),
            holds: !rows.is_empty() && 2 * more > rows.len(),
        });
        out.push(Check {
            paper: "tab2: there h = 3 ends with the higher applied utility".to_string(),
            threshold: "in more than half of those states".to_string(),
            rhgame: format!("h = 3 higher in {better} of {}", rows.len()),
            holds: !rows.is_empty() && 2 * better > rows.len(),
        });
        out
    }

    /// Fig. 13a and Table tab3; `horizon` supplies tab3's rows (1, 1) and
    /// (2, 1).
    fn period_checks(&self, reading: &str) -> Vec<Check> {
        let f = |graph: &str, p: usize| self.final_of(reading, graph, p);
        let two = |a: f64, b: f64| format!("{} vs {}", fixed(a, 2), fixed(b, 2));
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1e-12);
        let mut out = Vec::new();
        for graph in ["path", "complete"] {
            let (a, c) = (f(graph, 1), f(graph, 3));
            out.push(Check {
                paper: format!("{graph}: shorter T, higher applied utility"),
                threshold: "T = 1 > T = 3 at k = 19".to_string(),
                rhgame: format!("T = 1, 2, 3: {}, {}, {}", fixed(a, 2), fixed(f(graph, 2), 2), fixed(c, 2)),
                holds: a > c,
            });
        }
        let (p1, p2) = (f("path", 1), f("path", 2));
        out.push(Check {
            paper: "path: T = 1 and T = 2 almost identical".to_string(),
            threshold: "within 5% at k = 19".to_string(),
            rhgame: format!("{} ({}% apart)", two(p1, p2), fixed(100.0 * rel(p2, p1), 1)),
            holds: rel(p2, p1) <= 0.05,
        });
        let rows = self.tab3_rows(reading);
        let strict: Vec<&Group> = rows.iter().copied().filter(|g| g.h > g.t).collect();
        let equal: Vec<&Group> = rows.iter().copied().filter(|g| g.h == g.t).collect();
        let max_normal = strict.iter().map(|g| g.mean_normal[1]).fold(0.0, f64::max);
        let equal_normal = equal.iter().map(|g| g.mean_normal[1]).fold(0.0, f64::max);
        let rows_of = |gs: &[&Group]| gs.iter().map(|g| format!("({}, {})", g.h, g.t)).collect::<Vec<_>>().join(" ");
        out.push(Check {
            paper: "tab3 (path): for h > T the attacker never attacks normally, for h = T it does".to_string(),
            threshold: "mean normal attacks by k = 19: 0 for every h > T, above 0 for h = T".to_string(),
            rhgame: format!(
                "most mean normal attacks by k = 19 with h > T {} (rows {}), with h = T {} (rows {})",
                fixed(max_normal, 3),
                rows_of(&strict),
                fixed(equal_normal, 3),
                rows_of(&equal)
            ),
            holds: !strict.is_empty() && max_normal <= 0.0 && equal_normal > 0.0,
        });
        let min_strict = strict.iter().map(|g| g.mean_strong[1]).fold(f64::INFINITY, f64::min);
        let max_equal = equal.iter().map(|g| g.mean_strong[1]).fold(f64::NEG_INFINITY, f64::max);
        out.push(Check {
            paper: "tab3 (path): more strong attacks by k = 19 with h > T than with h = T".to_string(),
            threshold: "fewest with h > T above most with h = T".to_string(),
            rhgame: format!("fewest with h > T {}, most with h = T {}", fixed(min_strict, 2), fixed(max_equal, 2)),
            holds: !strict.is_empty() && !equal.is_empty() && min_strict > max_equal,
        });
        // "More than the other cases": (3, 1) alone at the top.
        let most = rows.iter().map(|g| g.mean_strong[1]).fold(f64::NEG_INFINITY, f64::max);
        let top: Vec<&Group> = rows.iter().copied().filter(|g| g.mean_strong[1] >= most).collect();
        let three_one = rows.iter().find(|g| g.h == 3 && g.t == 1).map(|g| g.mean_strong[1]);
        out.push(Check {
            paper: "tab3 (path): h = 3, T = 1 has the most strong attacks by k = 19".to_string(),
            threshold: format!(
                "(3, 1) within {} of the largest mean (the tab3 tolerance; the paper's own rows differ by 0.001)",
                fixed(TAB3_TOLERANCE, 2)
            ),
            rhgame: if top.is_empty() {
                String::new()
            } else {
                format!(
                    "most: {} with {}; (3, 1): {}",
                    rows_of(&top),
                    fixed(most, 3),
                    three_one.map_or_else(|| "not run".to_string(), |v| fixed(v, 3))
                )
            },
            holds: three_one.is_some_and(|v| v >= most - TAB3_TOLERANCE),
        });
        if self.kind == Kind::Period {
            let deviation = self.tab3_deviation(reading);
            out.push(Check {
                paper: "tab3 (path): its 20 numbers".to_string(),
                threshold: format!("each within {} of the paper's", fixed(TAB3_TOLERANCE, 2)),
                rhgame: deviation.as_ref().map_or_else(
                    || "not all of its rows were run".to_string(),
                    |(d, at)| format!("largest deviation {} at {at}", fixed(*d, 3)),
                ),
                holds: deviation.is_some_and(|(d, _)| d <= TAB3_TOLERANCE),
            });
        }
        out
    }

    /// How many of the paper's statements hold under `reading`, of how
    /// many.
    pub(crate) fn score(&self, reading: &str) -> (usize, usize) {
        let checks = self.checks(reading);
        (checks.iter().filter(|c| c.holds).count(), checks.len())
    }

    /// The readings under which most of the paper's statements hold, and
    /// the checks of every reading.
    fn judged(&self) -> (Vec<String>, Vec<(String, Vec<Check>)>) {
        let all: Vec<(String, Vec<Check>)> =
            self.readings().into_iter().map(|r| (r.clone(), self.checks(&r))).collect();
        let best = all.iter().map(|(_, c)| holding(c)).max().unwrap_or(0);
        let leaders = all.iter().filter(|(_, c)| holding(c) == best).map(|(r, _)| r.clone()).collect();
        (leaders, all)
    }

    pub(crate) fn verdict(&self) -> Verdict {
        let (leaders, all) = self.judged();
        let total = all.first().map_or(0, |(_, c)| c.len());
        let best = all.iter().find(|(r, _)| leaders.first() == Some(r));
        let most = best.map_or(0, |(_, c)| holding(c));
        let defaults: Vec<String> = all
            .iter()
            .filter(|(r, _)| self.is_default(r))
            .map(|(r, c)| format!("{} with {}", holding(c), self.first(r).map_or_else(String::new, Group::betas)))
            .collect();
        let text = format!(
            "at most {most} of the paper's {total} statements {} under one reading, under {}; under the \
             defaults {}",
            verb(most, "holds", "hold"),
            list(&leaders),
            defaults.join(" and ")
        );
        let claims = best
            .map(|(reading, c)| {
                c.iter()
                    .map(|c| {
                        Claim::new(c.paper.clone(), c.threshold.clone(), format!("{} ({reading})", c.rhgame), c.holds)
                    })
                    .collect()
            })
            .unwrap_or_default();
        Verdict::of(claims, text)
    }

    pub(crate) fn section(&self, links: Links) -> String {
        let name = self.kind.name();
        let mut s = String::new();
        let _ = write!(
            s,
            "Configuration: `examples/paper/horizon.toml` and {}. Given by the paper: n = 3, path and complete \
             graphs, rho_A = 1.1, kappa_A = 7, \"beta_strong = 2 beta = 1\", a_ij = a_hat < 1/3, up to 1000 initial \
             states uniform in [-1, 1], {}. Chosen: a_hat = 0.3, the defender kappa_D = 1, rho_D = 0.5, beta_D = 1, \
             a = 0.9, b = 0.1, K = 20 (k = 0..19), seed 1. \"beta_strong = 2 beta = 1\" is run both as \
             beta_strong = 1, beta = 0.5 and as beta_strong = 2, beta = 1, under each reading of the model \
             ([Readings](#readings)). This run: {} initial states per point.\n\n",
            table::and_list(&self.kind.files().iter().map(|f| format!("`{f}`")).collect::<Vec<_>>()),
            match self.kind {
                Kind::Horizon => "h = 1, 2, 3 with T = 1",
                Kind::Period => "T = 1, 2, 3 with h = 3, and h = 1, 2 with T = 1 on the path for Table tab3",
            },
            self.states
        );
        s.push_str(match self.kind {
            Kind::Horizon => {
                "**Paper.** In the path graph (solid) h = 2 and h = 3 give almost the same mean cumulative applied \
                 utility and h = 1 falls far below; in the complete graph (dashed) the differences are smaller, but \
                 h = 3 still beats h = 2. Where h = 2 and h = 3 differ at k = 0 (Table tab2), h = 2 attacks both \
                 edges while h = 3 saves energy, and ends with less utility.\n\n"
            }
            Kind::Period => {
                "**Paper.** A shorter period T gives the attacker more applied utility, especially later, in both \
                 graphs; in the path graph T = 1 and T = 2 are almost the same. Table tab3 (path graph): for h > T \
                 the attacker never attacks normally and attacks strongly more often than for h = T; h = 3, T = 1 \
                 has the most strong attacks at k = 19.\n\n"
            }
        });
        let readings = self.readings();
        let figures: Vec<(String, String)> = readings
            .iter()
            .map(|r| (format!("{}.png", self.chart_name(r)), format!("{r}: path solid, complete dashed")))
            .collect();
        // A row per reading of the model, a column per beta reading.
        let betas = readings.len().div_ceil(self.models.len().max(1)).clamp(1, 2);
        s.push_str(&super::context::image_grid(links, name, &figures, betas));
        s.push('\n');
        if self.kind == Kind::Period {
            s.push_str(&self.tab3_summary());
        }
        let (leaders, all) = self.judged();
        let mut statements = Table::new(&["", "the paper says"]);
        if let Some((_, checks)) = all.first() {
            for (i, c) in checks.iter().enumerate() {
                statements.push(vec![format!("S{}", i + 1), c.paper.clone()]);
            }
        }
        let _ = write!(s, "The paper's statements, checked under every reading:\n\n{}\n", statements.markdown());
        let n = all.first().map_or(0, |(_, c)| c.len());
        let mut header = vec!["reading".to_string()];
        header.extend((1..=n).map(|i| format!("S{i}")));
        header.push("hold".to_string());
        let mut matrix = Table::new(&header.iter().map(String::as_str).collect::<Vec<_>>());
        for (reading, checks) in &all {
            let mut row = vec![if leaders.contains(reading) { format!("**{reading}**") } else { reading.clone() }];
            row.extend(checks.iter().map(|c| if c.holds { "yes".to_string() } else { "no".to_string() }));
            row.push(format!("{} of {}", holding(checks), checks.len()));
            matrix.push(row);
        }
        s.push_str(&matrix.markdown());
        let _ = writeln!(s, "\nMost statements hold under {} (in bold).\n", list(&leaders));
        for (reading, checks) in &all {
            let open = if self.is_default(reading) { " open" } else { "" };
            let _ = write!(
                s,
                "<details{open}><summary>{reading}: {} of {} hold</summary>\n\n",
                holding(checks),
                checks.len()
            );
            let mut t = Table::new(&["the paper says", "threshold", "rhgame", "holds"]);
            for c in checks {
                t.push(vec![
                    c.paper.clone(),
                    c.threshold.clone(),
                    c.rhgame.clone(),
                    if c.holds { "yes".to_string() } else { "no".to_string() },
                ]);
            }
            s.push_str(&t.markdown());
            s.push('\n');
            match self.kind {
                Kind::Horizon => s.push_str(&self.tab2_markdown(reading)),
                Kind::Period => s.push_str(&self.tab3_markdown(reading)),
            }
            s.push_str("</details>\n\n");
        }
        let v = self.verdict();
        s.push_str(&v.markdown());
        s
    }

    /// Table tab3 number by number: the largest deviation under each
    /// reading, and the table beside rhgame's under the closest one.
    fn tab3_summary(&self) -> String {
        let mut t = Table::new(&["reading", "largest deviation", "at", "all 20 within"]);
        let mut closest: Option<(f64, String)> = None;
        for reading in self.readings() {
            let Some((d, at)) = self.tab3_deviation(&reading) else {
                continue;
            };
            if closest.as_ref().is_none_or(|c| d < c.0) {
                closest = Some((d, reading.clone()));
            }
            let within = if d <= TAB3_TOLERANCE { "yes" } else { "no" };
            t.push(vec![reading, fixed(d, 3), at, format!("{}: {within}", fixed(TAB3_TOLERANCE, 2))]);
        }
        let Some((_, best)) = closest else {
            return String::new();
        };
        format!(
            "**Table tab3, number by number.** `tab3.csv` sets each of the table's 20 numbers (path graph; rows \
             (h, T) = (1, 1), (2, 1), (3, 1), (3, 2), (3, 3)) beside rhgame's mean under every reading. The largest \
             deviation under each:\n\n{}\nThe table beside rhgame's under the closest reading, `{best}` \
             (paper / rhgame):\n\n{}\n",
            t.markdown(),
            self.tab3_markdown(&best)
        )
    }

    /// Table tab3 under `reading`, each cell the paper's number and
    /// rhgame's.
    fn tab3_markdown(&self, reading: &str) -> String {
        let cells = self.tab3(reading);
        let mut t = Table::new(&["(h, T)", "normal, k = 9", "normal, k = 19", "strong, k = 9", "strong, k = 19"]);
        for row in cells.chunks(TAB3_QUANTITIES.len()) {
            let mut line = vec![format!("({}, {})", row[0].h, row[0].t)];
            line.extend(row.iter().map(|c| format!("{} / {}", c.paper_text, fixed(c.rhgame, 3))));
            t.push(line);
        }
        if cells.is_empty() {
            return "Table tab3: not all of its rows were run.\n\n".to_string();
        }
        format!(
            "Table tab3, path graph, paper / rhgame: mean edge-steps attacked by k = 9 and k = 19 \
             (`tab3.csv`, `attacks.csv`):\n\n{}\n",
            t.markdown()
        )
    }

    fn tab2_markdown(&self, reading: &str) -> String {
        let rows = self.tab2(reading, "path");
        let mut s = format!(
            "Table tab2, path graph: {} of {} initial states have different strong attacks at k = 0 with h = 2 and \
             h = 3 (all in `tab2.csv`){}\n\n",
            rows.len(),
            self.states,
            if rows.is_empty() { "." } else { "; the first 10:" }
        );
        if rows.is_empty() {
            return s;
        }
        let mut t = Table::new(&["state", "x0", "S_0 (h = 2)", "S_0 (h = 3)", "sum r (h = 2)", "sum r (h = 3)"]);
        for (g2, c2, g3, c3) in rows.iter().take(10) {
            let set = |g: &Group, c: &CaseData| {
                format!("{} ({})", c.s0.count(), if c.s0 == 0 { "none".to_string() } else { g.set(c.s0) })
            };
            t.push(vec![
                c2.state.to_string(),
                format!("[{}]", c2.x0.iter().map(|&v| fixed(v, 3)).collect::<Vec<_>>().join(", ")),
                set(g2, c2),
                set(g3, c3),
                fixed(c2.cum.last().copied().unwrap_or(0.0), 3),
                fixed(c3.cum.last().copied().unwrap_or(0.0), 3),
            ]);
        }
        s.push_str(&t.markdown());
        s.push('\n');
        s
    }
}

/// The number of checks that hold.
fn holding(checks: &[Check]) -> usize {
    checks.iter().filter(|c| c.holds).count()
}

/// Readings in a sentence: "`A`", "each of the 3 readings `A`, `B` and
/// `C`".
pub(crate) fn list(readings: &[String]) -> String {
    match readings {
        [] => "no reading".to_string(),
        [one] => format!("`{one}`"),
        [init @ .., last] => {
            let quoted: Vec<String> = init.iter().map(|r| format!("`{r}`")).collect();
            format!("each of the {} readings {} and `{last}`", readings.len(), quoted.join(", "))
        }
    }
}

/// Two curves that look the same on a chart: within 0.1% of the larger
/// magnitude at every k.
fn same_curve(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-3 * x.abs().max(y.abs()).max(1e-12))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A period study of one reading whose tab3 rows have the paper's
    /// numbers, except `off` added to the (3, 3) strong k = 19 mean.
    fn tab3_study(off: f64) -> Study {
        let groups = TAB3
            .iter()
            .map(|&((h, t), paper)| {
                let v: Vec<f64> = paper.iter().map(|p| p.parse().unwrap()).collect();
                let extra = if (h, t) == (3, 3) { off } else { 0.0 };
                Group {
                    model: "defaults".to_string(),
                    beta_strong: "2".to_string(),
                    beta: "1".to_string(),
                    graph: "path".to_string(),
                    h,
                    t,
                    mean_cum: vec![0.0; 20],
                    mean_normal: [v[0], v[1]],
                    mean_strong: [v[2], v[3] + extra],
                    cases: Vec::new(),
                    edge_names: vec!["1-2".to_string(), "2-3".to_string()],
                }
            })
            .collect();
        Study { kind: Kind::Period, models: Vec::new(), groups, states: 1 }
    }

    #[test]
    fn tab3_sets_each_number_beside_the_papers_and_finds_the_largest_deviation() {
        let reading = "defaults; beta_strong = 2, beta = 1";
        let exact = tab3_study(0.0);
        let cells = exact.tab3(reading);
        assert_eq!(cells.len(), 20);
        assert!(cells.iter().all(|c| c.paper.is_finite() && c.deviation() == 0.0));
        assert_eq!((cells[3].h, cells[3].t, cells[3].quantity, cells[3].paper_text), (1, 1, "strong_k19", "6"));
        assert_eq!(exact.tab3_reproduced(), [reading]);
        let off = tab3_study(0.06);
        let (d, at) = off.tab3_deviation(reading).unwrap();
        assert!((d - 0.06).abs() < 1e-9, "{d}");
        assert_eq!(at, "(h, T) = (3, 3), strong_k19");
        assert!(off.tab3_reproduced().is_empty(), "0.06 is past the 0.05 tolerance");
        assert!(tab3_study(0.04).tab3_reproduced().len() == 1);
        // A reading without every row has no comparison.
        let mut partial = tab3_study(0.0);
        partial.groups.pop();
        assert!(partial.tab3(reading).is_empty() && partial.tab3_deviation(reading).is_none());
    }

    #[test]
    #[expect(clippy::float_cmp, reason = "the plain sum divided by the count, bit for bit")]
    fn means_are_plain() {
        assert_eq!(mean([1.0, 2.0, 4.0].into_iter(), 3), 7.0 / 3.0);
        assert_eq!(mean(std::iter::empty(), 0), 0.0);
    }
}
