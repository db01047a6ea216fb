//! `gap`: the example after lem3.5 (paper Sec. 5). The bridge 1-2 plus the
//! triangle 2-3-4 under an attacker with 1 <= rho_A / beta_strong <= 2 (lem3's
//! necessary condition holds, lem3.5's sufficient one does not) and a
//! defender that recovers every normal attack: does consensus happen by
//! k = 20? A table of z_20 and the verdict per ratio under every reading of
//! the model ([`super::readings`]), and the states and edges of every run
//! under the defaults.

use rhgame::bits::Bits as _;
use std::fmt::Write as _;

use rhgame::Scenario;
use rhgame::graph::EdgeSet;
use rhgame::rolling::Run;
use rhgame::text::count;
use rhgame::theory::{self, DEFAULT_THETA_BUDGET};

use super::context::{Ctx, Files, Links};
use super::readings::Reading;
use super::table::{Claim, Table, Verdict, count_f64, fixed, groups, num};
use crate::LabError;

const NAME: &str = "gap";

/// One ratio's run and the theory's numbers for it.
pub(crate) struct Row {
    /// The reading of the model (its label).
    reading: String,
    pub(crate) ratio: f64,
    scenario: Scenario,
    run: Run,
    /// lambda, m and Theta_{floor(ratio)} (lem3, lem3.5, lem5.5).
    lambda: usize,
    m: usize,
    theta_bound: usize,
    /// Edges removed from G^D_k at every one of the last `cluster_window` steps.
    always_cut: EdgeSet,
}

impl Row {
    pub(crate) fn z_final(&self) -> f64 {
        self.run.steps.last().map_or(0.0, |s| s.outcome.z)
    }

    pub(crate) fn consensus(&self) -> bool {
        self.run.clusters.consensus()
    }

    fn label(&self) -> String {
        num(self.ratio)
    }

    fn paper_ratio(&self) -> bool {
        (1.0..=2.0).contains(&self.ratio)
    }
}

/// The experiment's results.
pub(crate) struct Gap {
    /// The readings run, in order.
    readings: Vec<Reading>,
    /// Every reading's rows, reading by reading.
    rows: Vec<Row>,
    z0: f64,
}

pub(crate) fn run(ctx: &Ctx, files: &mut Files) -> Result<Gap, LabError> {
    let mut rows = Vec::new();
    for reading in &ctx.readings {
        let sweep = ctx.sweep_under("gap.sweep.toml", reading)?;
        let runs = ctx.runs(&sweep, |_, scenario, run| (scenario.clone(), run.clone()))?;
        for (scenario, run) in runs {
            let graph = &scenario.model.graph;
            let attacker = &scenario.model.attacker;
            let ratio = attacker.rho.ratio(attacker.beta_strong);
            let theta = theory::theta(graph, DEFAULT_THETA_BUDGET)?;
            let window = &run.steps[run.steps.len().saturating_sub(scenario.cluster_window)..];
            let always_cut = window.iter().fold(graph.all_edges(), |acc, s| acc & s.actions.removed());
            rows.push(Row {
                reading: reading.label.clone(),
                ratio,
                lambda: theory::edge_connectivity(graph),
                m: graph.m(),
                theta_bound: theta
                    .at(usize::try_from(attacker.rho.units_of(attacker.beta_strong)).unwrap_or(usize::MAX)),
                always_cut,
                scenario,
                run,
            });
        }
    }
    let z0 = rows.first().map_or(0.0, |r| r.scenario.model.state_difference(&r.scenario.x0));
    let defaults = ctx.readings.iter().find(|r| r.is_default()).map(|r| r.label.clone());

    let mut table = Table::new(&[
        "reading",
        "ratio",
        "rho_A",
        "kappa_A",
        "z_20",
        "clusters_by_links",
        "clusters_by_state",
        "consensus",
        "cut_every_step_of_last_10",
        "strong_attacks",
        "normal_attacks",
        "recoveries",
        "lambda",
        "m",
        "lem3_necessary_holds",
        "lem3_5_sufficient_holds",
        "lem5_5_theta_bound",
    ]);
    let mut traj = Table::new(&["reading", "ratio", "k", "x1", "x2", "x3", "x4"]);
    for r in &rows {
        let a = &r.scenario.model.attacker;
        let sum =
            |f: fn(&rhgame::StepActions) -> u64| r.run.steps.iter().map(|s| f(&s.actions)).sum::<u64>().to_string();
        table.push(vec![
            r.reading.clone(),
            r.label(),
            a.rho.to_string(),
            a.kappa.to_string(),
            num(r.z_final()),
            r.run.clusters.by_links.len().to_string(),
            r.run.clusters.by_state.len().to_string(),
            u8::from(r.consensus()).to_string(),
            r.scenario.model.graph.format_edges(r.always_cut),
            sum(|a| u64::from(a.strong.count())),
            sum(|a| u64::from(a.normal.count())),
            sum(|a| u64::from(a.recovered.count())),
            r.lambda.to_string(),
            r.m.to_string(),
            u8::from(r.ratio >= count_f64(r.lambda)).to_string(),
            u8::from(r.ratio >= count_f64(r.m)).to_string(),
            r.theta_bound.to_string(),
        ]);
        for (k, x) in r.run.trajectory.iter().enumerate() {
            let mut row = vec![r.reading.clone(), r.label(), k.to_string()];
            row.extend(x.iter().map(|&v| num(v)));
            row.resize(7, String::new());
            traj.push(row);
        }
        // Figures of the defaults only: the tables compare the readings.
        if defaults.as_ref() != Some(&r.reading) {
            continue;
        }
        let title = format!("gap, rho_A/beta_strong = {}", r.label());
        files.chart(
            &format!("states-r{}", r.label()),
            &rhgame_plot::states_chart(&r.run, &format!("{title}: agent states")),
        )?;
        files.chart(
            &format!("edges-r{}", r.label()),
            &rhgame_plot::edges_chart(&r.scenario, &r.run, &format!("{title}: edges of G^D_k")),
        )?;
    }
    files.table("table.csv", &table)?;
    files.table("trajectories.csv", &traj)?;
    Ok(Gap { readings: ctx.readings.clone(), rows, z0 })
}

/// A reading's label in a sentence: "the defaults", or the label.
fn the(label: &str) -> String {
    if label == "defaults" { "the defaults".to_string() } else { label.to_string() }
}

impl Gap {
    /// The rows of `reading` (a label).
    fn rows_of<'a>(&'a self, reading: &'a str) -> impl Iterator<Item = &'a Row> + 'a {
        self.rows.iter().filter(move |r| r.reading == reading)
    }

    /// The reading whose rows the tables and figures show in detail: the
    /// defaults, or the first reading run.
    fn shown(&self) -> &str {
        self.readings.iter().find(|r| r.is_default()).or(self.readings.first()).map_or("", |r| r.label.as_str())
    }

    /// The ratios in [1, 2] at which consensus is prevented and reached
    /// under `reading`.
    fn outcome(&self, reading: &str) -> (Vec<String>, Vec<String>) {
        let paper: Vec<&Row> = self.rows_of(reading).filter(|r| r.paper_ratio()).collect();
        let prevented = paper.iter().filter(|r| !r.consensus()).map(|r| r.label()).collect();
        let reached = paper.iter().filter(|r| r.consensus()).map(|r| r.label()).collect();
        (prevented, reached)
    }

    /// How many of the paper's statements hold under `reading` (one: that
    /// consensus can be prevented in the gap), of how many.
    pub(crate) fn score(&self, reading: &str) -> (usize, usize) {
        (usize::from(!self.outcome(reading).0.is_empty()), 1)
    }

    pub(crate) fn verdict(&self) -> Verdict {
        let list = |v: &[String]| match v.len() {
            0 => "no ratio".to_string(),
            1 => format!("ratio {}", v[0]),
            _ => format!("ratios {}", v.join(", ")),
        };
        let sentence = |reading: &str| {
            let (prevented, reached) = self.outcome(reading);
            format!("consensus is prevented at {} and reached at {}", list(&prevented), list(&reached))
        };
        let shown = self.shown();
        let mut text = format!(
            "with 1 <= rho_A/beta_strong <= 2 (below lem3.5's |E| = 4) {}{}",
            sentence(shown),
            if self.readings.len() > 1 { format!(" under {}", the(shown)) } else { String::new() }
        );
        let others: Vec<&Reading> = self.readings.iter().filter(|r| r.label != shown).collect();
        let differ: Vec<&&Reading> = others.iter().filter(|r| self.outcome(&r.label) != self.outcome(shown)).collect();
        if !others.is_empty() && differ.is_empty() {
            let _ = write!(text, ", and the same under each of the other {}", count(others.len(), "reading"));
        }
        for r in differ {
            let _ = write!(text, "; under {} {}", the(&r.label), sentence(&r.label));
        }
        let holds = self.readings.iter().any(|r| self.score(&r.label).0 == 1);
        let claim = Claim::new(
            "with 1 <= rho_A/beta_strong <= 2 consensus can still be prevented",
            "no consensus at some ratio in [1, 2] under some reading",
            self.readings
                .iter()
                .map(|r| format!("{}: {}", r.label, list(&self.outcome(&r.label).0)))
                .collect::<Vec<_>>()
                .join("; "),
            holds,
        );
        Verdict::of(vec![claim], text)
    }

    pub(crate) fn section(&self, links: Links) -> String {
        let mut s = String::new();
        s.push_str(
            "Configuration: `examples/paper/gap.toml` and `gap.sweep.toml`. Given by the paper: the graph (bridge \
             1-2, triangle 2-3-4), x0 = [-5, 0, -20, 10], h = 2, kappa_A = rho_A, a = 1, b = 0, a defender that \
             recovers any normal attack. Chosen: beta_strong = 1, beta = 0.5, a_ij = 0.2, the defender \
             kappa_D = rho_D = 4 = m beta_D (rich at every step), K = 20 steps; z_20 is the state difference of \
             x[20]. The ratio 4 = |E| is a control row added here (lem3.5 holds there).\n\n",
        );
        s.push_str(
            "**Paper.** With 1 <= rho_A/beta_strong <= 2 the attacker can afford one strong attack per step \
             forever, enough for the min-cut edge 1-2 (lem3's necessary condition holds) but far from lem3.5's \
             |E| = 4; the paper's Table exnew shows that consensus can still be prevented in this gap.\n\n",
        );
        let mut t = Table::new(&[
            "rho_A/beta_strong",
            "z_20",
            "clusters (links)",
            "consensus",
            "cut at each of the last 10 steps",
            "link clusters",
            "lem5.5 bound",
        ]);
        let shown = self.shown();
        for r in self.rows_of(shown) {
            let cut = r.scenario.model.graph.format_edges(r.always_cut);
            t.push(vec![
                if r.paper_ratio() { r.label() } else { format!("{} (control)", r.label()) },
                fixed(r.z_final(), 3),
                r.run.clusters.by_links.len().to_string(),
                if r.consensus() { "yes".to_string() } else { "no".to_string() },
                if cut.is_empty() { "none".to_string() } else { cut },
                groups(&r.run.clusters.by_links),
                r.theta_bound.to_string(),
            ]);
        }
        let _ = write!(
            s,
            "**rhgame**, under {}: z at k = 0 is {}. Consensus is one link cluster, as docs/MODEL.md defines it (the \
             union of G^D_k over k = 10..19 is connected). `table.csv` has every column for every reading, \
             `trajectories.csv` the states.\n\n{}\n",
            the(shown),
            fixed(self.z0, 1),
            t.markdown()
        );
        let figures: Vec<(String, String)> = self
            .rows_of(shown)
            .map(|r| (format!("states-r{}.png", r.label()), format!("rho_A/beta_strong = {}", r.label())))
            .collect();
        s.push_str(&super::context::image_grid(links, NAME, &figures, 2));
        s.push_str("\nEdge timelines: ");
        let edges: Vec<String> = self
            .rows_of(shown)
            .map(|r| format!("[{}]({})", r.label(), links.path(NAME, &format!("edges-r{}.png", r.label()))))
            .collect();
        s.push_str(&edges.join(", "));
        s.push_str(".\n\n");
        if self.readings.len() > 1 {
            let mut header = vec!["rho_A/beta_strong".to_string()];
            header.extend(self.readings.iter().map(|r| r.label.clone()));
            let mut by = Table::new(&header.iter().map(String::as_str).collect::<Vec<_>>());
            for r in self.rows_of(shown) {
                let mut row = vec![r.label()];
                for reading in &self.readings {
                    let cell =
                        self.rows_of(&reading.label).find(|o| o.label() == r.label()).map_or_else(String::new, |o| {
                            format!(
                                "{}, z_20 = {}",
                                if o.consensus() { "consensus" } else { "no consensus" },
                                fixed(o.z_final(), 3)
                            )
                        });
                    row.push(cell);
                }
                by.push(row);
            }
            let _ = write!(
                s,
                "Under every reading of the model ([Readings](#readings); `table.csv`):\n\n{}\n",
                by.markdown()
            );
        }
        let v = self.verdict();
        s.push_str(&v.markdown());
        s
    }
}
