//! `initial`: the same game from three initial states on the 10-agent
//! graph of the paper's Fig. 16 (Sec. 8.1.2, Figs. 7-9): the states and
//! edges of each case, and which agents end up apart.

use rhgame::bits::Bits as _;
use std::fmt::Write as _;

use rhgame::Scenario;
use rhgame::graph::EdgeSet;
use rhgame::rolling::Run;

use super::context::{Ctx, Files, Links};
use super::table::{Claim, Table, Verdict, count_f64, fixed, group, groups, num};
use crate::LabError;

const NAME: &str = "initial";

/// What the paper reports for a case.
#[derive(Clone, Copy, Debug)]
enum Finding {
    /// These agents (0-based) form a cluster of their own, the edge (0-based
    /// agents) attacked continuously.
    Apart(&'static [usize], (usize, usize)),
    /// Consensus.
    Consensus,
}

const FINDINGS: [Finding; 3] =
    [Finding::Apart(&[0, 1, 2], (2, 4)), Finding::Apart(&[7, 8, 9], (4, 7)), Finding::Consensus];

/// One case's run.
pub(crate) struct Case {
    scenario: Scenario,
    pub(crate) run: Run,
    finding: Finding,
    /// Edges removed from G^D_k at every one of the last `cluster_window` steps.
    always_cut: EdgeSet,
}

impl Case {
    fn edge_index(&self, edge: (usize, usize)) -> Option<usize> {
        self.scenario.model.graph.edges().iter().position(|&e| e == edge)
    }

    /// Steps at which `edge` is strongly attacked.
    fn strong_steps(&self, edge: (usize, usize)) -> usize {
        self.edge_index(edge).map_or(0, |e| self.run.steps.iter().filter(|s| s.actions.strong.contains(e)).count())
    }

    fn agrees(&self) -> bool {
        match self.finding {
            Finding::Apart(agents, _) => self.run.clusters.by_links.iter().any(|c| c.as_slice() == agents),
            Finding::Consensus => self.run.clusters.consensus(),
        }
    }

    /// c of the link clusters: sum of squared sizes minus n^2.
    fn cluster_index(&self) -> f64 {
        let n = count_f64(self.scenario.model.graph.n());
        self.run.clusters.by_links.iter().map(|c| count_f64(c.len()).powi(2)).sum::<f64>() - n * n
    }

    /// The largest a z_k of the run.
    fn max_az(&self) -> f64 {
        self.run.steps.iter().map(|s| self.scenario.model.a * s.outcome.z).fold(0.0, f64::max)
    }

    /// Means over the run of a z_k and of -b c(G^D_k).
    #[expect(clippy::cast_precision_loss, reason = "means of a few dozen steps")]
    fn utility_parts(&self) -> (f64, f64) {
        let model = &self.scenario.model;
        let steps = self.run.steps.len().max(1) as f64;
        let z: f64 = self.run.steps.iter().map(|s| model.a * s.outcome.z).sum();
        let c: f64 = self.run.steps.iter().map(|s| -model.b * s.outcome.group_index as f64).sum();
        (z / steps, c / steps)
    }
}

/// The experiment's results.
pub(crate) struct Initial {
    pub(crate) cases: Vec<Case>,
}

pub(crate) fn run(ctx: &Ctx, files: &mut Files) -> Result<Initial, LabError> {
    let sweep = ctx.sweep("initial.sweep.toml")?;
    if sweep.cases() != FINDINGS.len() as u64 {
        return Err(LabError::Input(format!(
            "{}: expected the paper's {} initial states, found {} cases",
            sweep.file,
            FINDINGS.len(),
            sweep.cases()
        )));
    }
    let runs = ctx.runs(&sweep, |_, scenario, run| (scenario.clone(), run.clone()))?;
    let mut cases = Vec::with_capacity(runs.len());
    let mut table = Table::new(&[
        "case",
        "x0",
        "clusters_by_links",
        "link_clusters",
        "clusters_by_state",
        "consensus",
        "final_z",
        "cut_every_step_of_last_10",
        "strong_attacks",
        "normal_attacks",
        "recoveries",
        "mean_a_z",
        "mean_minus_b_c",
    ]);
    let mut traj = Table::new(&["case", "k", "x1", "x2", "x3", "x4", "x5", "x6", "x7", "x8", "x9", "x10"]);
    for (i, ((scenario, run), finding)) in runs.into_iter().zip(FINDINGS).enumerate() {
        let graph = &scenario.model.graph;
        let window = &run.steps[run.steps.len().saturating_sub(scenario.cluster_window)..];
        let always_cut = window.iter().fold(graph.all_edges(), |acc, s| acc & s.actions.removed());
        let case = Case { scenario, run, finding, always_cut };
        let n = i + 1;
        let title = format!("Case {n}");
        files.chart(
            &format!("states-case{n}"),
            &rhgame_plot::states_chart(&case.run, &format!("{title}: agent states (Fig. {})", 6 + n)),
        )?;
        files.chart(
            &format!("edges-case{n}"),
            &rhgame_plot::edges_chart(&case.scenario, &case.run, &format!("{title}: edges of G^D_k")),
        )?;
        let sum =
            |f: fn(&rhgame::StepActions) -> u32| case.run.steps.iter().map(|s| u64::from(f(&s.actions))).sum::<u64>();
        let (z, c) = case.utility_parts();
        table.push(vec![
            n.to_string(),
            case.scenario.x0.iter().map(|&v| num(v)).collect::<Vec<_>>().join(" "),
            case.run.clusters.by_links.len().to_string(),
            groups(&case.run.clusters.by_links),
            case.run.clusters.by_state.len().to_string(),
            u8::from(case.run.clusters.consensus()).to_string(),
            num(case.run.steps.last().map_or(0.0, |s| s.outcome.z)),
            case.scenario.model.graph.format_edges(case.always_cut),
            sum(|a| a.strong.count()).to_string(),
            sum(|a| a.normal.count()).to_string(),
            sum(|a| a.recovered.count()).to_string(),
            num(z),
            num(c),
        ]);
        for (k, x) in case.run.trajectory.iter().enumerate() {
            let mut row = vec![n.to_string(), k.to_string()];
            row.extend(x.iter().map(|&v| num(v)));
            row.resize(12, String::new());
            traj.push(row);
        }
        cases.push(case);
    }
    files.table("cases.csv", &table)?;
    files.table("trajectories.csv", &traj)?;
    Ok(Initial { cases })
}

fn edge_name((i, j): (usize, usize)) -> String {
    format!("{}-{}", i + 1, j + 1)
}

impl Initial {
    fn case_text(n: usize, case: &Case) -> String {
        let cut = case.scenario.model.graph.format_edges(case.always_cut);
        let cut = match case.always_cut.count() {
            0 => "no edge".to_string(),
            1 => format!("edge {cut}"),
            _ => format!("edges {cut}"),
        };
        let steps = case.run.steps.len();
        match case.finding {
            Finding::Apart(agents, edge) => format!(
                "Case {n}: link clusters {} (paper: {} apart, edge {} attacked continuously); {} strongly attacked at \
                 {} of {steps} steps; {cut} removed at each of the last 10",
                groups(&case.run.clusters.by_links),
                group(agents),
                edge_name(edge),
                edge_name(edge),
                case.strong_steps(edge)
            ),
            Finding::Consensus => {
                let (z, c) = case.utility_parts();
                format!(
                    "Case {n}: link clusters {} (paper: consensus); {cut} removed at each of the last 10; per step \
                     the attacker earns {} from -b c(G^D_k) against {} from a z_k",
                    groups(&case.run.clusters.by_links),
                    fixed(c, 3),
                    fixed(z, 3)
                )
            }
        }
    }

    pub(crate) fn verdict(&self) -> Verdict {
        let claims = self
            .cases
            .iter()
            .enumerate()
            .map(|(i, c)| {
                let (claim, threshold) = match c.finding {
                    Finding::Apart(agents, edge) => (
                        format!(
                            "Case {}: agents {} end apart, edge {} attacked continuously",
                            i + 1,
                            group(agents),
                            edge_name(edge)
                        ),
                        format!("{} is one of the link clusters", group(agents)),
                    ),
                    Finding::Consensus => (format!("Case {}: consensus", i + 1), "one link cluster".to_string()),
                };
                Claim::new(claim, threshold, format!("link clusters {}", groups(&c.run.clusters.by_links)), c.agrees())
            })
            .collect();
        let texts: Vec<String> = self.cases.iter().enumerate().map(|(i, c)| Self::case_text(i + 1, c)).collect();
        Verdict::of(claims, texts.join("; "))
    }

    pub(crate) fn section(&self, links: Links) -> String {
        let mut s = String::new();
        s.push_str(
            "Configuration: `examples/paper/initial.toml` and `initial.sweep.toml`. Given by the paper: the graph \
             (edges 1-2 1-3 2-3 3-5 4-5 4-6 5-6 4-7 6-7 5-8 8-9 8-10 9-10), beta = beta_D = 1, beta_strong = 2, \
             kappa_A = rho_A = 2.1, kappa_D = rho_D = 0.7, a = 0.9, b = 0.1, h = 2, the three initial states. \
             Chosen: a_ij = 0.2, T = 1, K = 30.\n\n",
        );
        s.push_str(
            "**Paper.** Case 1: agents 1-3 converge together, apart from the rest, edge 3-5 being attacked; \
             Case 2: agents 8-10 are separated by continuous attacks on edge 5-8; Case 3 (states spread evenly) \
             reaches consensus: the attacker cannot keep attacking any edge.\n\n",
        );
        let mut figures = Vec::new();
        for n in 1..=self.cases.len() {
            figures.push((format!("states-case{n}.png"), format!("Case {n}: states (Fig. {})", 6 + n)));
            figures.push((format!("edges-case{n}.png"), format!("Case {n}: edges")));
        }
        s.push_str(&super::context::image_grid(links, NAME, &figures, 2));
        let mut t = Table::new(&[
            "case",
            "link clusters",
            "consensus",
            "removed at each of the last 10 steps",
            "mean a z_k",
            "mean -b c",
        ]);
        for (i, c) in self.cases.iter().enumerate() {
            let (z, cc) = c.utility_parts();
            let cut = c.scenario.model.graph.format_edges(c.always_cut);
            t.push(vec![
                (i + 1).to_string(),
                groups(&c.run.clusters.by_links),
                if c.run.clusters.consensus() { "yes".to_string() } else { "no".to_string() },
                if cut.is_empty() { "none".to_string() } else { cut },
                fixed(z, 3),
                fixed(cc, 3),
            ]);
        }
        let _ = write!(s, "\n**rhgame** (`cases.csv`, `trajectories.csv`):\n\n{}\n", t.markdown());
        let v = self.verdict();
        s.push_str(&v.markdown());
        for (i, c) in
            self.cases.iter().enumerate().filter(|(_, c)| matches!(c.finding, Finding::Consensus) && !c.agrees())
        {
            let _ = writeln!(
                s,
                "\nWhy Case {} differs: keeping the link clusters {} apart makes c(G^D_k) at most {} over the \
                 last 10 steps, which pays the attacker -b c >= {} per step, while a z_k is at most {} over the run, and rho_A / beta_strong \
                 = {} pays for one strong attack at every step. With the paper's a and b, separating these agents \
                 is worth more to the attacker than the state difference it gives up; the paper's consensus would \
                 need a smaller b (or a differently scaled c).",
                i + 1,
                groups(&c.run.clusters.by_links),
                fixed(c.cluster_index(), 0),
                fixed(-c.scenario.model.b * c.cluster_index(), 3),
                fixed(c.max_az(), 3),
                num(c.scenario.model.attacker.rho.ratio(c.scenario.model.attacker.beta_strong)),
            );
        }
        s
    }
}
