//! `nonuniform`: the game form with each player's own horizon and period
//! (docs/MODEL.md, "Game forms"; the paper's conclusion, Sec. 9, names it
//! as the subject of the authors' companion work and gives no numbers for
//! it). The attacker's horizon h_A = 1..4 against the defender's h_D = 1, 2,
//! with both players solving a new game at every step (T_A = T_D = 1) or
//! only when their last one is played out (T_A = h_A, T_D = h_D), on the
//! 10-agent graph of Sec. 8.1.2 (the paper's three initial states) and on
//! the 3-agent path of Sec. 8.2 (random initial states).
//!
//! Every case is reduced to its cumulative applied utility at each k and
//! its clusters; the means are summed in case order, so they are the same
//! bytes on any number of threads. The statements of the report count how
//! often a longer horizon or a shorter period helps the attacker, computed
//! from the data alone. `--quick` runs 50 initial states on the path and
//! Case 1 alone on the 10-agent graph.

use rhgame::bits::Bits as _;
use std::fmt::Write as _;

use rhgame::game::Clock;
use rhgame::text::float;
use rhgame_plot::{LineChart, Series};

use super::context::{Ctx, Files, Links};
use super::table::{Table, Verdict, count_f64, fixed, groups};
use crate::LabError;

const NAME: &str = "nonuniform";

/// When the players solve their games.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Periods {
    /// At every step: T_A = T_D = 1.
    One,
    /// When the last game is played out: T_A = h_A, T_D = h_D.
    Horizon,
}

impl Periods {
    fn label(self) -> &'static str {
        match self {
            Periods::One => "T_A = T_D = 1",
            Periods::Horizon => "T_A = h_A, T_D = h_D",
        }
    }

    /// The value of the `periods` column and the file-name part.
    fn tag(self) -> &'static str {
        match self {
            Periods::One => "t1",
            Periods::Horizon => "th",
        }
    }

    /// True when both players' clocks follow this rule.
    fn fits(self, attacker: Clock, defender: Clock) -> bool {
        match self {
            Periods::One => attacker.period == 1 && defender.period == 1,
            Periods::Horizon => attacker.period == attacker.horizon && defender.period == defender.horizon,
        }
    }
}

const PERIODS: [Periods; 2] = [Periods::One, Periods::Horizon];

/// The two networks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Net {
    /// The 10-agent graph of Sec. 8.1.2.
    Ten,
    /// The 3-agent path of Sec. 8.2.
    Path,
}

impl Net {
    fn name(self) -> &'static str {
        match self {
            Net::Ten => "ten",
            Net::Path => "path",
        }
    }

    fn words(self) -> &'static str {
        match self {
            Net::Ten => "10-agent graph (Sec. 8.1.2)",
            Net::Path => "3-agent path (Sec. 8.2)",
        }
    }
}

const NETS: [Net; 2] = [Net::Ten, Net::Path];

/// The sweep files: the network and when the players solve their games.
const FILES: [(Net, Periods, &str); 4] = [
    (Net::Ten, Periods::One, "nonuniform-ten.sweep.toml"),
    (Net::Ten, Periods::Horizon, "nonuniform-ten-period.sweep.toml"),
    (Net::Path, Periods::One, "nonuniform-path.sweep.toml"),
    (Net::Path, Periods::Horizon, "nonuniform-path-period.sweep.toml"),
];

/// The horizons compared.
const ATTACKER_HORIZONS: [usize; 4] = [1, 2, 3, 4];
const DEFENDER_HORIZONS: [usize; 2] = [1, 2];

/// One case reduced to what the tables and figures need.
#[derive(Clone, Debug)]
struct CaseData {
    /// sum_{t <= k} r_t for every k.
    cum: Vec<f64>,
    /// The link clusters (0-based agents).
    clusters: Vec<Vec<usize>>,
    by_state: usize,
    /// The mean number of groups of G^D_k over the run.
    groups: f64,
    /// Edge-steps strongly and normally attacked, and recovered.
    strong: u64,
    normal: u64,
    recovered: u64,
}

/// The cases of one setting (network, periods, h_A, h_D), in case order.
#[derive(Clone, Debug)]
struct Group {
    net: Net,
    periods: Periods,
    attacker: Clock,
    defender: Clock,
    /// The initial state of each case: "Case 1" or the state's number.
    labels: Vec<String>,
    cases: Vec<CaseData>,
}

impl Group {
    fn mean(&self, f: impl Fn(&CaseData) -> f64) -> f64 {
        self.cases.iter().map(f).sum::<f64>() / count_f64(self.cases.len().max(1))
    }

    fn mean_cum(&self) -> Vec<f64> {
        let steps = self.cases.first().map_or(0, |c| c.cum.len());
        (0..steps).map(|k| self.mean(|c| c.cum.get(k).copied().unwrap_or(0.0))).collect()
    }

    /// The mean total applied utility sum_k r_k.
    fn total(&self) -> f64 {
        self.mean(|c| c.cum.last().copied().unwrap_or(0.0))
    }

    fn clusters(&self) -> f64 {
        self.mean(|c| count_f64(c.clusters.len()))
    }

    fn groups(&self) -> f64 {
        self.mean(|c| c.groups)
    }

    #[expect(clippy::cast_precision_loss, reason = "counts of a few hundred edge-steps")]
    fn row(&self) -> Vec<String> {
        let consensus = self.mean(|c| if c.clusters.len() == 1 { 1.0 } else { 0.0 });
        vec![
            self.net.name().to_string(),
            self.periods.tag().to_string(),
            self.attacker.horizon.to_string(),
            self.attacker.period.to_string(),
            self.defender.horizon.to_string(),
            self.defender.period.to_string(),
            self.cases.len().to_string(),
            float(self.total()),
            float(self.clusters()),
            float(self.mean(|c| count_f64(c.by_state))),
            float(self.groups()),
            float(consensus),
            float(self.mean(|c| c.strong as f64)),
            float(self.mean(|c| c.normal as f64)),
            float(self.mean(|c| c.recovered as f64)),
        ]
    }
}

/// The experiment's results.
pub(crate) struct Nonuniform {
    groups: Vec<Group>,
    /// Initial states per setting on the path.
    path_states: usize,
    /// The 10-agent graph's initial states run (Cases 1-3, or 1 alone).
    ten_cases: usize,
}

pub(crate) fn run(ctx: &Ctx, files: &mut Files) -> Result<Nonuniform, LabError> {
    let mut groups: Vec<Group> = Vec::new();
    for (net, periods, file) in FILES {
        let sweep = ctx.sweep(file)?;
        // Quick mode: the first initial state of an `initial.x` axis.
        let x_column = sweep.columns().iter().position(|c| c == "initial.x");
        let points: Vec<usize> = (0..sweep.points.len())
            .filter(|&p| {
                !ctx.quick || x_column.is_none_or(|i| sweep.points[p].columns[i] == sweep.points[0].columns[i])
            })
            .collect();
        let count = sweep.states.count();
        let cases: Vec<u64> = points.iter().flat_map(|&p| (p as u64 * count)..((p as u64 + 1) * count)).collect();
        let data = ctx.runs_of(&sweep, &cases, |case, scenario, run| {
            let mut cum = Vec::with_capacity(run.steps.len());
            let mut acc = 0.0;
            for s in &run.steps {
                acc += s.outcome.payoff;
                cum.push(acc);
            }
            let sum = |f: fn(&rhgame::StepActions) -> u32| run.steps.iter().map(|s| u64::from(f(&s.actions))).sum();
            let (point, state) = sweep.locate(case);
            let label = match x_column {
                Some(axis) => format!("Case {}", value_index(&sweep, axis, point) + 1),
                None => state.to_string(),
            };
            let data = CaseData {
                cum,
                clusters: run.clusters.by_links.clone(),
                by_state: run.clusters.by_state.len(),
                groups: run.steps.iter().map(|s| count_f64(s.outcome.groups)).sum::<f64>()
                    / count_f64(run.steps.len().max(1)),
                strong: sum(|a| a.strong.count()),
                normal: sum(|a| a.normal.count()),
                recovered: sum(|a| a.recovered.count()),
            };
            (scenario.timing, label, data)
        })?;
        for (timing, label, case) in data {
            if !periods.fits(timing.attacker, timing.defender) {
                return Err(LabError::Input(format!(
                    "{}: expected {} at every grid point, found T_A = {}, T_D = {}",
                    sweep.file,
                    periods.label(),
                    timing.attacker.period,
                    timing.defender.period
                )));
            }
            let slot = groups.iter().position(|g| {
                g.net == net && g.periods == periods && g.attacker == timing.attacker && g.defender == timing.defender
            });
            let slot = slot.unwrap_or_else(|| {
                groups.push(Group {
                    net,
                    periods,
                    attacker: timing.attacker,
                    defender: timing.defender,
                    labels: Vec::new(),
                    cases: Vec::new(),
                });
                groups.len() - 1
            });
            groups[slot].labels.push(label);
            groups[slot].cases.push(case);
        }
    }
    let size = |net: Net| groups.iter().find(|g| g.net == net).map_or(0, |g| g.cases.len());
    let study = Nonuniform { path_states: size(Net::Path), ten_cases: size(Net::Ten), groups };
    study.write(files)?;
    Ok(study)
}

/// Which value of axis `axis` grid point `point` has (the grid is
/// row-major in the order of the axes).
fn value_index(sweep: &rhgame::Sweep, axis: usize, point: usize) -> usize {
    let stride: usize = sweep.axes[axis + 1..].iter().map(|a| a.values.len()).product();
    (point / stride.max(1)) % sweep.axes[axis].values.len().max(1)
}

/// One comparison: how often the attacker's mean total utility (or the
/// mean number of clusters) goes up, down or stays from one setting to the
/// other.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Tally {
    up: usize,
    down: usize,
    same: usize,
}

impl Tally {
    fn add(&mut self, from: f64, to: f64) {
        // The solvers' tolerance for equal utilities (docs/MODEL.md).
        if (to - from).abs() <= 1e-9 * from.abs().max(to.abs()).max(1.0) {
            self.same += 1;
        } else if to > from {
            self.up += 1;
        } else {
            self.down += 1;
        }
    }

    fn total(self) -> usize {
        self.up + self.down + self.same
    }

    fn plus(self, other: Tally) -> Tally {
        Tally { up: self.up + other.up, down: self.down + other.down, same: self.same + other.same }
    }
}

/// A setting of one network: when the players solve their games, h_A and
/// h_D.
type Setting = (Periods, usize, usize);

/// A quantity the report compares between settings.
struct Measure {
    words: &'static str,
    /// The chart's title and y axis.
    title: &'static str,
    axis: &'static str,
    /// The figure's file name stem.
    file: &'static str,
    of: fn(&Group) -> f64,
}

const MEASURES: [Measure; 3] = [
    Measure {
        words: "the attacker's mean total applied utility",
        title: "Total applied utility (mean)",
        axis: "mean sum_k r_k",
        file: "utility",
        of: Group::total,
    },
    Measure {
        words: "the mean number of link clusters at the end",
        title: "Link clusters at the end (mean)",
        axis: "mean number of link clusters",
        file: "clusters",
        of: Group::clusters,
    },
    Measure {
        words: "the mean number of groups of G^D_k per step",
        title: "Groups of G^D_k per step (mean)",
        axis: "mean number of groups per step",
        file: "groups",
        of: Group::groups,
    },
];

/// A comparison the report counts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Change {
    /// h_A to h_A + 1 at the same h_D and periods.
    AttackerHorizon,
    /// h_D = 1 to 2 at the same h_A and periods.
    DefenderHorizon,
    /// T_i = h_i to T_A = T_D = 1 at the same horizons (not h_A = h_D = 1,
    /// where both are the same game).
    ShorterPeriods,
}

const CHANGES: [Change; 3] = [Change::AttackerHorizon, Change::DefenderHorizon, Change::ShorterPeriods];

impl Change {
    fn words(self) -> &'static str {
        match self {
            Change::AttackerHorizon => "a longer attacker horizon (h_A to h_A + 1, same h_D and periods)",
            Change::DefenderHorizon => "a longer defender horizon (h_D = 1 to 2, same h_A and periods)",
            Change::ShorterPeriods => {
                "shorter periods (T_i = h_i to T_A = T_D = 1, same horizons, other than h_A = h_D = 1)"
            }
        }
    }
}

impl Nonuniform {
    fn find(&self, net: Net, periods: Periods, h_a: usize, h_d: usize) -> Option<&Group> {
        self.groups
            .iter()
            .find(|g| g.net == net && g.periods == periods && g.attacker.horizon == h_a && g.defender.horizon == h_d)
    }

    /// The pairs of settings (from, to) that `change` compares on `net`.
    fn pairs(&self, change: Change, net: Net) -> Vec<(&Group, &Group)> {
        let mut settings: Vec<(Setting, Setting)> = Vec::new();
        match change {
            Change::AttackerHorizon => {
                for periods in PERIODS {
                    for h_d in DEFENDER_HORIZONS {
                        for w in ATTACKER_HORIZONS.windows(2) {
                            settings.push(((periods, w[0], h_d), (periods, w[1], h_d)));
                        }
                    }
                }
            }
            Change::DefenderHorizon => {
                for periods in PERIODS {
                    for h_a in ATTACKER_HORIZONS {
                        settings.push(((periods, h_a, 1), (periods, h_a, 2)));
                    }
                }
            }
            Change::ShorterPeriods => {
                for h_a in ATTACKER_HORIZONS {
                    for h_d in DEFENDER_HORIZONS.into_iter().filter(|&h_d| h_a > 1 || h_d > 1) {
                        settings.push(((Periods::Horizon, h_a, h_d), (Periods::One, h_a, h_d)));
                    }
                }
            }
        }
        settings
            .into_iter()
            .filter_map(|((p, a, d), (q, b, e))| Some((self.find(net, p, a, d)?, self.find(net, q, b, e)?)))
            .collect()
    }

    fn tally(&self, change: Change, net: Net, of: fn(&Group) -> f64) -> Tally {
        let mut t = Tally::default();
        for (a, b) in self.pairs(change, net) {
            t.add(of(a), of(b));
        }
        t
    }

    fn write(&self, files: &mut Files) -> Result<(), LabError> {
        let key = ["graph", "periods", "h_A", "T_A", "h_D", "T_D"];
        let mut summary = Table::new(
            &[
                &key[..],
                &[
                    "cases",
                    "mean_total_applied_utility",
                    "mean_clusters_by_links",
                    "mean_clusters_by_state",
                    "mean_groups_per_step",
                    "consensus_share",
                    "mean_strong_attacks",
                    "mean_normal_attacks",
                    "mean_recoveries",
                ],
            ]
            .concat(),
        );
        let mut cum = Table::new(&[&key[..], &["k", "mean_cumulative_applied_utility"]].concat());
        let mut ten = Table::new(&[
            "periods",
            "case",
            "h_A",
            "T_A",
            "h_D",
            "T_D",
            "total_applied_utility",
            "clusters_by_links",
            "link_clusters",
        ]);
        for g in &self.groups {
            let row = g.row();
            summary.push(row.clone());
            for (k, v) in g.mean_cum().into_iter().enumerate() {
                let mut r = row[..key.len()].to_vec();
                r.extend([k.to_string(), float(v)]);
                cum.push(r);
            }
            if g.net == Net::Ten {
                for (label, c) in g.labels.iter().zip(&g.cases) {
                    ten.push(vec![
                        g.periods.tag().to_string(),
                        label.trim_start_matches("Case ").to_string(),
                        g.attacker.horizon.to_string(),
                        g.attacker.period.to_string(),
                        g.defender.horizon.to_string(),
                        g.defender.period.to_string(),
                        float(c.cum.last().copied().unwrap_or(0.0)),
                        c.clusters.len().to_string(),
                        groups(&c.clusters),
                    ]);
                }
            }
        }
        files.table("summary.csv", &summary)?;
        files.table("mean-cumulative-utility.csv", &cum)?;
        files.table("ten-cases.csv", &ten)?;
        for net in NETS {
            for periods in PERIODS {
                files.chart(&format!("utility-{}-{}", net.name(), periods.tag()), &self.utility_chart(net, periods))?;
            }
            for m in MEASURES.iter().skip(1) {
                files.chart(&format!("{}-{}", m.file, net.name()), &self.measure_chart(net, m))?;
            }
        }
        Ok(())
    }

    fn utility_chart(&self, net: Net, periods: Periods) -> rhgame_plot::Chart {
        let mut series = Vec::new();
        for h_d in DEFENDER_HORIZONS {
            for h_a in ATTACKER_HORIZONS {
                let Some(g) = self.find(net, periods, h_a, h_d) else { continue };
                let points = g.mean_cum().into_iter().enumerate().map(|(k, v)| (count_f64(k), v)).collect();
                let s = Series::new(format!("h_A = {h_a}, h_D = {h_d}"), points).with_color(h_a - 1);
                series.push(if h_d == 2 { s.dashed() } else { s });
            }
        }
        rhgame_plot::line_chart(&LineChart {
            title: format!("Mean cumulative utility, {}, {}", net.words(), periods.label()),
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

    /// `measure` against h_A, a line per h_D and periods.
    fn measure_chart(&self, net: Net, measure: &Measure) -> rhgame_plot::Chart {
        let mut series = Vec::new();
        for (i, periods) in PERIODS.into_iter().enumerate() {
            for h_d in DEFENDER_HORIZONS {
                let points = ATTACKER_HORIZONS
                    .iter()
                    .filter_map(|&h_a| self.find(net, periods, h_a, h_d).map(|g| (count_f64(h_a), (measure.of)(g))))
                    .collect();
                let s = Series::new(format!("h_D = {h_d}, {}", periods.label()), points).with_color(2 * i + h_d - 1);
                series.push(if periods == Periods::Horizon { s.dashed() } else { s });
            }
        }
        rhgame_plot::line_chart(&LineChart {
            title: format!("{}, {}", measure.title, net.words()),
            x_label: "attacker horizon h_A".to_string(),
            y_label: measure.axis.to_string(),
            series,
            markers: Vec::new(),
            integer_x: true,
            // Means of counts: the data's range.
            y_scale: rhgame_plot::Scale::Auto,
            gradient: None,
        })
        .with_size(1100, 600)
    }

    /// The computed statements: per change and measure, on each network
    /// and in all.
    fn statements(&self) -> Vec<(Change, &'static Measure, [Tally; 2], Tally)> {
        let mut out = Vec::new();
        for change in CHANGES {
            for m in &MEASURES {
                let per = NETS.map(|net| self.tally(change, net, m.of));
                out.push((change, m, per, per[0].plus(per[1])));
            }
        }
        out
    }

    pub(crate) fn verdict(&self) -> Verdict {
        let utility = |change, [up, down, same]: [&str; 3]| {
            let t = NETS.iter().fold(Tally::default(), |acc, &net| acc.plus(self.tally(change, net, Group::total)));
            format!(
                "{up} it in {} of {} comparisons, {down} it in {} and {same} it in {}",
                t.up,
                t.total(),
                t.down,
                t.same
            )
        };
        let text = format!(
            "the paper has no numbers to compare with. On both networks together, a longer attacker horizon {}; a \
             longer defender horizon {}; shorter periods {} (it: the attacker's mean total applied utility)",
            utility(Change::AttackerHorizon, ["raises", "lowers", "leaves"]),
            utility(Change::DefenderHorizon, ["raises", "lowers", "leaves"]),
            utility(Change::ShorterPeriods, ["raise", "lower", "leave"]),
        );
        Verdict::not_in_paper(Vec::new(), text)
    }

    pub(crate) fn section(&self, links: Links) -> String {
        let mut s = String::new();
        let _ = write!(
            s,
            "Configuration: `examples/paper/nonuniform-{{ten,ten-period,path,path-period}}.sweep.toml` on \
             `initial.toml` (the 10-agent graph with the parameters of Sec. 8.1.2, the paper's Cases 1-3 as \
             initial states, K = 30) and `horizon.toml` (the 3-agent path of Sec. 8.2, beta_strong = 2, beta = 1, \
             random initial states, K = 20). The attacker's horizon h_A = 1, 2, 3, 4 against the defender's \
             h_D = 1, 2, with both players solving a new game at every step (T_A = T_D = 1) or only when their \
             last one is played out (T_A = h_A, T_D = h_D). Each player plays the subgame-perfect strategy of its \
             own game (docs/MODEL.md, \"Game forms\"); with h_A = h_D and T_A = T_D this is the paper's uniform \
             game. This run: {} on the 10-agent graph, {} initial states per setting on the path.\n\n",
            if self.ten_cases == 1 { "Case 1".to_string() } else { format!("Cases 1-{}", self.ten_cases) },
            self.path_states
        );
        s.push_str(
            "**Paper.** Not in the paper: its conclusion names non-uniform horizon lengths and game periods as \
             the subject of the authors' companion work (its reference yuracc21), and the paper has no numbers \
             for them. Nothing here is compared with the paper; the statements below only count what rhgame \
             computes.\n\n",
        );
        let mut figures = Vec::new();
        for net in NETS {
            for periods in PERIODS {
                figures.push((
                    format!("utility-{}-{}.png", net.name(), periods.tag()),
                    format!("{}, {}: h_D = 1 solid, h_D = 2 dashed", net.words(), periods.label()),
                ));
            }
        }
        for m in MEASURES.iter().skip(1) {
            for net in NETS {
                figures.push((format!("{}-{}.png", m.file, net.name()), format!("{}, {}", m.title, net.words())));
            }
        }
        s.push_str(&super::context::image_grid(links, NAME, &figures, 2));
        s.push('\n');
        for net in NETS {
            let mut header = vec!["h_A".to_string()];
            for periods in PERIODS {
                for h_d in DEFENDER_HORIZONS {
                    header.push(format!("h_D = {h_d}, {}", periods.label()));
                }
            }
            let header: Vec<&str> = header.iter().map(String::as_str).collect();
            let _ = writeln!(s, "**{}** (`summary.csv`):\n", net.words());
            for (m, digits) in MEASURES.iter().zip([3, 2, 2]) {
                let mut t = Table::new(&header);
                for h_a in ATTACKER_HORIZONS {
                    let mut row = vec![h_a.to_string()];
                    for periods in PERIODS {
                        for h_d in DEFENDER_HORIZONS {
                            let g = self.find(net, periods, h_a, h_d);
                            row.push(g.map_or_else(String::new, |g| fixed((m.of)(g), digits)));
                        }
                    }
                    t.push(row);
                }
                let _ = write!(s, "{}:\n\n{}\n", super::table::sentence(m.words), t.markdown());
            }
        }
        let mut ten = Table::new(&["case", "h_A = 1", "h_A = 2", "h_A = 3", "h_A = 4"]);
        for case in 1..=self.ten_cases {
            let label = format!("Case {case}");
            let mut row = vec![label.clone()];
            for h_a in ATTACKER_HORIZONS {
                let cell = self
                    .find(Net::Ten, Periods::One, h_a, 1)
                    .and_then(|g| g.labels.iter().position(|l| *l == label).map(|i| groups(&g.cases[i].clusters)));
                row.push(cell.unwrap_or_default());
            }
            ten.push(row);
        }
        let _ = write!(
            s,
            "Link clusters on the 10-agent graph with h_D = 1, T_A = T_D = 1 (every setting in \
             `ten-cases.csv`):\n\n{}\n",
            ten.markdown()
        );
        let mut t = Table::new(&["change", "of", "on the 10-agent graph", "on the path", "in all"]);
        for (change, m, per, all) in self.statements() {
            let cell = |t: Tally| format!("up {}, down {}, same {} (of {})", t.up, t.down, t.same, t.total());
            t.push(vec![change.words().to_string(), m.words.to_string(), cell(per[0]), cell(per[1]), cell(all)]);
        }
        let _ = write!(
            s,
            "**rhgame.** How often a change of the setting moves each quantity up or down (the same: equal within \
             the solvers' tolerance for utilities), over the pairs of settings it compares:\n\n{}\n",
            t.markdown()
        );
        let v = self.verdict();
        s.push_str(&v.markdown());
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tally_counts_ups_downs_and_ties_within_the_tolerance() {
        let mut t = Tally::default();
        t.add(1.0, 2.0);
        t.add(2.0, 1.0);
        t.add(1.0, 1.0 + 1e-12);
        t.add(1e6, 1e6 + 1e-4);
        assert_eq!(t, Tally { up: 1, down: 1, same: 2 });
        assert_eq!(t.total(), 4);
    }

    #[test]
    fn periods_are_checked_against_the_clocks() {
        let clock = |horizon, period| Clock { horizon, period };
        assert!(Periods::One.fits(clock(3, 1), clock(2, 1)));
        assert!(!Periods::Horizon.fits(clock(3, 1), clock(2, 1)));
        assert!(Periods::Horizon.fits(clock(3, 3), clock(2, 2)));
        assert!(Periods::One.fits(clock(1, 1), clock(1, 1)) && Periods::Horizon.fits(clock(1, 1), clock(1, 1)));
        assert!(!Periods::One.fits(clock(3, 2), clock(2, 2)) && !Periods::Horizon.fits(clock(3, 2), clock(2, 2)));
    }
}
