//! `gap`: the example after lem3.5 (paper Sec. 5). The bridge 1-2 plus the
//! triangle 2-3-4 under an attacker with 1 <= rho_A / beta_strong <= 2 (lem3's
//! necessary condition holds, lem3.5's sufficient one does not) and a
//! defender that recovers every normal attack: does consensus happen by
//! k = 20? A table of z_20 and the verdict per ratio under every reading of
//! the model ([`super::readings`]), and the states and edges of every run
//! under the defaults.
//!
//! The runs are compared number by number with the paper's Table exnew
//! ([`exnew`]), their consensus judged two ways: by links (a run's
//! `consensus`) and on the states at k = 20, as the paper does. A search over
//! every reading key at once ([`search`]) looks for a reading that
//! reproduces the table.

mod exnew;
mod search;

use rhgame::bits::Bits as _;
use std::fmt::Write as _;

use rhgame::Scenario;
use rhgame::graph::EdgeSet;
use rhgame::rolling::Run;
use rhgame::text::count;
use rhgame::theory::{self, DEFAULT_THETA_BUDGET};

use super::context::{Ctx, Files, Links};
use super::readings::Reading;
use super::table::{Claim, Table, Verdict, and_list, count_f64, fixed, groups, num};
use crate::LabError;
use exnew::{Judgement, Outcome, TABLE_EXNEW, yes};
use search::Search;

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
    /// What the comparison with Table exnew needs.
    outcome: Outcome,
}

impl Row {
    /// The state difference of the final state x[K].
    pub(crate) fn z_final(&self) -> f64 {
        self.outcome.z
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
    /// The search for a reading that reproduces Table exnew.
    search: Search,
}

/// The rows of `gap.sweep.toml` under every reading of `ctx`, reading by
/// reading.
fn rows(ctx: &Ctx) -> Result<Vec<Row>, LabError> {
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
                outcome: Outcome::of(&scenario, &run),
                scenario,
                run,
            });
        }
    }
    Ok(rows)
}

pub(crate) fn run(ctx: &Ctx, files: &mut Files) -> Result<Gap, LabError> {
    let rows = rows(ctx)?;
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
    let search = search::run(ctx)?;
    let gap = Gap { readings: ctx.readings.clone(), rows, z0, search };
    files.table("exnew.csv", &gap.exnew_table())?;
    files.table("search.csv", &gap.search.table())?;
    Ok(gap)
}

/// A model reading crossed with a judgement of consensus:
/// "defaults; consensus by links".
fn judged(reading: &str, judgement: Judgement) -> String {
    format!("{reading}; {}", judgement.words())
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

    /// How many of the paper's statements hold under `reading`, of how
    /// many: that consensus can be prevented in the gap, that Table exnew's
    /// 6 consensus verdicts are all matched (by links or on the states),
    /// and that its z_20 values are (each within 10%).
    pub(crate) fn score(&self, reading: &str) -> (usize, usize) {
        let outcomes = self.outcomes(reading);
        let prevented = !self.outcome(reading).0.is_empty();
        let verdicts = Judgement::ALL.iter().any(|&j| exnew::matched(&outcomes, j) == TABLE_EXNEW.len());
        let z = exnew::z_reproduced(&outcomes);
        ([prevented, verdicts, z].iter().filter(|&&b| b).count(), 3)
    }

    /// The outcomes of the runs of `reading` (a label), the control ratio
    /// included.
    fn outcomes(&self, reading: &str) -> Vec<Outcome> {
        self.rows_of(reading).map(|r| r.outcome).collect()
    }

    /// `exnew.csv`: the paper's Table exnew beside rhgame's numbers, 6 rows
    /// per model reading and judgement of consensus.
    fn exnew_table(&self) -> Table {
        let mut t = Table::new(&["reading", "ratio", "paper_z20", "rhgame_z20", "paper_consensus", "rhgame_consensus"]);
        for reading in &self.readings {
            let outcomes = self.outcomes(&reading.label);
            for j in Judgement::ALL {
                for (p, o) in exnew::paired(&outcomes) {
                    t.push(vec![
                        judged(&reading.label, j),
                        num(p.ratio),
                        num(p.z20),
                        o.map_or_else(String::new, |o| num(o.z)),
                        yes(p.consensus).to_string(),
                        o.map_or_else(String::new, |o| yes(o.consensus(j)).to_string()),
                    ]);
                }
            }
        }
        t
    }

    /// The most of Table exnew's verdicts a model reading matches under
    /// `judgement`, and the readings that match that many.
    fn best_matched(&self, judgement: Judgement) -> (usize, Vec<&str>) {
        let matched: Vec<(usize, &str)> = self
            .readings
            .iter()
            .map(|r| (exnew::matched(&self.outcomes(&r.label), judgement), r.label.as_str()))
            .collect();
        let best = matched.iter().map(|m| m.0).max().unwrap_or(0);
        (best, matched.iter().filter(|m| m.0 == best).map(|m| m.1).collect())
    }

    /// Which of Table exnew's numbers are reproduced and under which
    /// reading, for the report's overview.
    pub(crate) fn reproduced(&self) -> String {
        let n = TABLE_EXNEW.len();
        let mut parts = Vec::new();
        for j in Judgement::ALL {
            let (best, readings) = self.best_matched(j);
            if best == n {
                parts.push(format!(
                    "Table exnew, its {n} consensus verdicts with {}, {}",
                    j.words(),
                    self.under(&readings)
                ));
            }
        }
        if self.readings.iter().any(|r| exnew::z_reproduced(&self.outcomes(&r.label))) {
            parts.push("its z_20".to_string());
        } else {
            parts.push("not its z_20 under any reading".to_string());
        }
        if parts.len() == 1 {
            return format!("Table exnew: none of its consensus verdicts sets, {}", parts[0]);
        }
        parts.join("; ")
    }

    /// The model reading whose z_20 are closest to the paper's (the smallest
    /// largest factor; the first such), with that factor, where it is and
    /// rhgame's z_20 there.
    fn closest(&self) -> Option<(&str, exnew::Worst)> {
        self.readings
            .iter()
            .map(|r| (r.label.as_str(), exnew::worst(&self.outcomes(&r.label))))
            .reduce(|a, b| if b.1.factor < a.1.factor { b } else { a })
    }

    /// "under the defaults", "under every reading", "under A and B".
    fn under(&self, readings: &[&str]) -> String {
        if readings.len() == self.readings.len() && readings.len() > 1 {
            "under every reading".to_string()
        } else {
            format!("under {}", and_list(&readings.iter().map(|r| the(r)).collect::<Vec<_>>()))
        }
    }

    /// The claims on Table exnew: its consensus verdicts under each
    /// judgement, its z_20, and the search.
    fn exnew_claims(&self) -> Vec<Claim> {
        let n = TABLE_EXNEW.len();
        let mut claims = Vec::new();
        for j in Judgement::ALL {
            let (best, readings) = self.best_matched(j);
            claims.push(Claim::new(
                format!("Table exnew: the 6 consensus verdicts, {}", j.words()),
                format!("all {n} match under one reading"),
                format!("best: {best} of {n} {}", self.under(&readings)),
                best == n,
            ));
        }
        if let Some((reading, exnew::Worst { factor: f, at, z })) = self.closest() {
            claims.push(Claim::new(
                "Table exnew: z_20 at each ratio",
                format!("each within {}% of the paper's value under one reading", fixed(100.0 * exnew::Z_TOLERANCE, 0)),
                format!(
                    "closest {}: off by a factor of up to {} (rho_A/beta_strong = {}: {} against {})",
                    self.under(&[reading]),
                    fixed(f, 1),
                    num(at.ratio),
                    z.map_or_else(|| "no run".to_string(), |z| fixed(z, 3)),
                    num(at.z20)
                ),
                self.readings.iter().any(|r| exnew::z_reproduced(&self.outcomes(&r.label))),
            ));
        }
        let search = &self.search;
        let both = search.tried.iter().filter(|t| t.best_matched() == n && exnew::z_reproduced(&t.outcomes)).count();
        claims.push(Claim::new(
            "Table exnew: some reading reproduces it",
            format!("a reading of the search matches all {n} verdicts and each z_20 within 10%"),
            format!(
                "of {}, {} match all {n} verdicts by links, {} on the states; {} every z_20 within 10% (closest: a \
                 factor of {})",
                count(search.tried.len(), "reading"),
                search.reproducing(Judgement::Links),
                search.reproducing(Judgement::States),
                match search.z_reproducing() {
                    0 => "none has".to_string(),
                    1 => "1 has".to_string(),
                    k => format!("{k} have"),
                },
                search.closest().map_or_else(|| "none".to_string(), |t| fixed(t.factor(), 1)),
            ),
            both > 0,
        ));
        claims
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
        let holds = self.readings.iter().any(|r| !self.outcome(&r.label).0.is_empty());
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
        let n = TABLE_EXNEW.len();
        let best: Vec<String> = Judgement::ALL
            .iter()
            .map(|&j| {
                let (best, readings) = self.best_matched(j);
                format!("{best} {} ({})", j.short(), self.under(&readings))
            })
            .collect();
        let _ = write!(text, "; of Table exnew's {n} consensus verdicts at best {} match", and_list(&best));
        if let Some((reading, exnew::Worst { factor: f, at, .. })) = self.closest() {
            let _ = write!(
                text,
                ", but not its z_20 (the closest reading, {}, is off by a factor of {} at rho_A/beta_strong = {}; \
                 the search's closest by {})",
                the(reading),
                fixed(f, 1),
                num(at.ratio),
                self.search.closest().map_or_else(|| "none".to_string(), |t| fixed(t.factor(), 1)),
            );
        }
        let mut claims = vec![claim];
        claims.extend(self.exnew_claims());
        Verdict::of(claims, text)
    }

    /// The comparison with Table exnew, number by number: the defaults and
    /// the search's best reading side by side, every model reading's
    /// verdicts matched, and the search.
    fn exnew_section(&self) -> String {
        let n = TABLE_EXNEW.len();
        let mut s = format!(
            "**Table exnew, number by number** (`exnew.csv`). The paper judges consensus \"based on agent states \
             at time k = 20\"; a run's `consensus` is one link cluster (docs/MODEL.md). Both judgements are set \
             beside the paper's: *by links*, and *on the states*, one by-state cluster of x[20] at cluster_tol = \
             {} (docs/MODEL.md section 8, \"Judging consensus on the states\": the paper calls z_20 = 0.115 \
             consensus and 1.3405 not). ",
            exnew::STATE_TOL
        );
        let shown = self.shown();
        let defaults = self.outcomes(shown);
        let best = self.search.best();
        let mut header = vec!["rho_A/beta_strong", "paper z_20", "paper consensus"];
        let tag = if self.readings.len() > 1 { the(shown) } else { shown.to_string() };
        let columns = [format!("{tag}: z_20"), format!("{tag}: by links"), format!("{tag}: on the states")];
        header.extend(columns.iter().map(String::as_str));
        let best_columns = ["best: z_20", "best: by links", "best: on the states"];
        if best.is_some() {
            header.extend(best_columns);
        }
        let mut t = Table::new(&header);
        let best_pairs = best.map(|b| exnew::paired(&b.outcomes));
        for (i, (p, o)) in exnew::paired(&defaults).into_iter().enumerate() {
            let cells = |o: Option<Outcome>| {
                o.map_or_else(
                    || vec![String::new(); 3],
                    |o| {
                        vec![
                            fixed(o.z, 3),
                            yes(o.consensus(Judgement::Links)).to_string(),
                            yes(o.consensus(Judgement::States)).to_string(),
                        ]
                    },
                )
            };
            let mut row = vec![num(p.ratio), num(p.z20), yes(p.consensus).to_string()];
            row.extend(cells(o));
            if let Some(pairs) = &best_pairs {
                row.extend(cells(pairs[i].1));
            }
            t.push(row);
        }
        if let Some(b) = best {
            let _ = write!(
                s,
                "\"best\" is the search's reading with the most verdicts matched, then the closest z_20: {}.",
                self.search.label(b)
            );
        }
        let _ = write!(s, "\n\n{}\n", t.markdown());
        let mut per = Table::new(&[
            "reading",
            "verdicts matched by links",
            "on the states",
            "tolerances reproducing all 6 on the states",
            "largest z_20 factor",
        ]);
        for r in &self.readings {
            let outcomes = self.outcomes(&r.label);
            let exnew::Worst { factor: f, at, .. } = exnew::worst(&outcomes);
            per.push(vec![
                r.label.clone(),
                format!("{} of {n}", exnew::matched(&outcomes, Judgement::Links)),
                format!("{} of {n}", exnew::matched(&outcomes, Judgement::States)),
                exnew::interval(exnew::tolerances(&outcomes)),
                format!("{} (at {})", fixed(f, 1), num(at.ratio)),
            ]);
        }
        let _ = write!(
            s,
            "Per reading of the model: the verdicts matched, the cluster_tol at which judging on the states \
             matches all {n} (a run's critical tolerance is its largest gap between neighbouring sorted final \
             states over the initial spread; its states are one cluster at any tol at or above it), and the \
             largest factor between rhgame's z_20 and the paper's.\n\n{}\n",
            per.markdown()
        );
        s.push_str(&self.search.paragraph());
        s.push('\n');
        s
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
        s.push_str(&self.exnew_section());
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::progress::Quiet;
    use crate::reproduce::{Experiment, Options};

    /// The experiment's runs under the built-in readings, without the
    /// search.
    fn gap() -> Gap {
        let options = Options { names: vec!["gap".to_string()], ..Options::new("/nonexistent") };
        let settings = options.settings().unwrap();
        let ctx = settings.ctx(Experiment::Gap, &Quiet);
        let rows = rows(&ctx).unwrap();
        Gap { readings: ctx.readings.clone(), rows, z0: 0.0, search: Search::default() }
    }

    #[test]
    fn exnew_csv_sets_the_papers_table_beside_every_reading_and_judgement() {
        let gap = gap();
        let csv = gap.exnew_table().csv().unwrap();
        let mut reader = csv::Reader::from_reader(csv.as_slice());
        let header: Vec<String> = reader.headers().unwrap().iter().map(ToString::to_string).collect();
        assert_eq!(header, ["reading", "ratio", "paper_z20", "rhgame_z20", "paper_consensus", "rhgame_consensus"]);
        let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
        assert_eq!(gap.readings.len(), 4);
        assert_eq!(rows.len(), 6 * 2 * gap.readings.len(), "6 rows per reading and judgement");
        let paper = [
            ["1", "0.113", "yes"],
            ["1.1", "0.115", "yes"],
            ["1.2", "1.3405", "no"],
            ["1.4", "235.345", "no"],
            ["1.8", "706.8", "no"],
            ["2", "1354", "no"],
        ];
        for (block, chunk) in rows.chunks(6).enumerate() {
            let reading = &gap.readings[block / 2];
            let judgement = Judgement::ALL[block % 2];
            for (row, published) in chunk.iter().zip(paper) {
                assert_eq!(&row[0], judged(&reading.label, judgement));
                assert_eq!([&row[1], &row[2], &row[4]], published);
                // rhgame's columns are those of its run at that ratio.
                let run = gap
                    .rows_of(&reading.label)
                    .find(|r| num(r.ratio) == row[1])
                    .unwrap_or_else(|| panic!("no run at ratio {}", &row[1]));
                let (x0, x) = (&run.run.trajectory[0], run.run.trajectory.last().unwrap());
                assert_eq!(&row[3], num(run.scenario.model.state_difference(x)), "{row:?}");
                let consensus = match judgement {
                    Judgement::Links => run.run.clusters.consensus(),
                    Judgement::States => exnew::consensus_on_states(x0, x, exnew::STATE_TOL),
                };
                assert_eq!(&row[5], yes(consensus), "{row:?}");
            }
        }
        assert!(rows.iter().all(|r| &r[1] != "4"), "the control ratio is not in the paper's table");
        assert!(rows[6][0].contains("consensus on the states at k = 20 (cluster_tol = 0.01)"));
    }

    #[test]
    fn on_the_runs_judging_on_the_states_flips_at_each_critical_tolerance() {
        let gap = gap();
        for r in gap.rows_of("defaults") {
            let (x0, x) = (&r.run.trajectory[0], r.run.trajectory.last().unwrap());
            let critical = r.outcome.critical;
            assert!(critical > 0.0 && critical.is_finite(), "ratio {}: {critical}", r.ratio);
            assert!(exnew::consensus_on_states(x0, x, critical * (1.0 + 1e-9)), "ratio {}", r.ratio);
            assert!(!exnew::consensus_on_states(x0, x, critical * (1.0 - 1e-9)), "ratio {}", r.ratio);
            assert_eq!(r.outcome.on_states, critical <= exnew::STATE_TOL, "ratio {}", r.ratio);
        }
        // The interval of tolerances that reproduce the verdicts holds the
        // critical tolerances it is built from.
        let outcomes = gap.outcomes("defaults");
        if let Some((low, high)) = exnew::tolerances(&outcomes) {
            for (p, o) in exnew::paired(&outcomes) {
                let o = o.unwrap();
                assert_eq!(o.critical <= low, p.consensus);
                assert_eq!(o.critical >= high, !p.consensus);
            }
        }
        let (held, of) = gap.score("defaults");
        assert_eq!(of, 3);
        assert!(held <= of);
    }

    #[test]
    fn the_search_in_quick_mode_holds_its_fixed_axes_at_their_first_value() {
        let options = Options { names: vec!["gap".to_string()], quick: true, ..Options::new("/nonexistent") };
        let settings = options.settings().unwrap();
        let ctx = settings.ctx(Experiment::Gap, &Quiet);
        for file in search::FILES {
            let sweep = ctx.sweep(file).unwrap();
            let quick = search::cases(&sweep, true);
            assert_eq!(quick.len() as u64 * 8, sweep.cases(), "{file}");
            assert_eq!(search::cases(&sweep, false).len() as u64, sweep.cases());
            let steps = sweep.axes.iter().position(|a| a.key == "game.steps").unwrap();
            assert!(quick.iter().all(|&c| sweep.points[sweep.locate(c).0].columns[steps] == "20"));
            // rho_A is the last axis: a reading's six runs are consecutive.
            assert_eq!(sweep.axes.last().unwrap().key, "attacker.rho");
            assert_eq!(sweep.axes.last().unwrap().values.len(), TABLE_EXNEW.len());
        }
    }
}
