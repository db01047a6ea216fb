//! Charts of one rolling-horizon run, as the paper's Sec. 8.1 figures: the
//! agent states x_i\[k\] (Figs. 1 and 3) and the status of every edge of
//! G^D_k over k (Figs. 2 and 4); and, for a scenario with private types
//! (docs/MODEL.md, "Incomplete information"), the public belief about each
//! type over k; and the network itself at chosen steps of the run.

use rhgame::Scenario;
use rhgame::format::run::EdgeStatus;
use rhgame::incomplete::Belief;
use rhgame::rolling::Run;

use crate::chart::{Body, Chart, DEFAULT_SIZE, MAX_SIDE, MIN_SIDE, line_chart};
use crate::edges::{EdgeTimeline, step_x};
use crate::labels::Scale;
use crate::line::{LineChart, Series};
use crate::network::{self, MAX_NETWORK_PANELS};

/// The agent states x_i\[k\] of `run` over k = 0..K, one line per agent
/// (legend "agent i", 1-based; beyond [`MAX_LEGEND_AGENTS`] agents each
/// line in the viridis colour of its agent, with a colour bar "agent i"
/// instead), axes "time step k" and "agent state x_i\[k\]".
///
/// Rows of the trajectory shorter than the first count as missing values
/// (the line breaks there), as do NaN states.
#[must_use]
pub fn states_chart(run: &Run, title: &str) -> Chart {
    let n = run.trajectory.first().map_or(0, Vec::len);
    let series = (0..n)
        .map(|i| {
            let points = run
                .trajectory
                .iter()
                .enumerate()
                .map(|(k, x)| (step_x(k), x.get(i).copied().unwrap_or(f64::NAN)))
                .collect();
            Series::new(format!("agent {}", i + 1), points)
        })
        .collect();
    line_chart(&LineChart {
        title: title.to_string(),
        x_label: "time step k".to_string(),
        y_label: "agent state x_i[k]".to_string(),
        series,
        markers: Vec::new(),
        integer_x: true,
        y_scale: Scale::Auto,
        // Beyond 30 agents a legend cannot tell the lines apart: a colour bar by agent does.
        gradient: (n > MAX_LEGEND_AGENTS).then(|| "agent i".to_string()),
    })
}

/// What each chart of a run shows, the start of its default title
/// ([`run_title`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RunChart {
    /// [`states_chart`].
    States,
    /// [`edges_chart`].
    Edges,
    /// [`network_chart`].
    Network,
    /// [`beliefs_chart`].
    Beliefs,
}

impl RunChart {
    /// The chart's content in words and the paper's notation.
    #[must_use]
    pub fn words(self) -> &'static str {
        match self {
            RunChart::States => "Agent states x_i[k]",
            RunChart::Edges => "Edges of G^D_k by status",
            RunChart::Network => "The network G^D_k",
            RunChart::Beliefs => "Public beliefs mu_k about the types",
        }
    }
}

/// The default title of a chart of a run of `scenario`: what it shows, then
/// `caption` in brackets, or else the run's size and clock ("Agent states
/// x_i\[k\] (4 agents, 3 edges, h = 2, T = 1, K = 20)"; a non-uniform
/// game gives each player's h and T).
///
/// ```
/// # use rhgame::Scenario;
/// # let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/path4.toml");
/// let scenario = Scenario::load(&path).unwrap();
/// let title = rhgame_plot::run_title(rhgame_plot::RunChart::States, &scenario, None);
/// assert_eq!(title, "Agent states x_i[k] (4 agents, 3 edges, h = 2, T = 1, K = 20)");
/// assert_eq!(rhgame_plot::run_title(rhgame_plot::RunChart::Edges, &scenario, Some("path")), "Edges of G^D_k by status (path)");
/// ```
#[must_use]
pub fn run_title(chart: RunChart, scenario: &Scenario, caption: Option<&str>) -> String {
    let caption = caption.map_or_else(|| run_caption(scenario), str::to_string);
    format!("{} ({caption})", chart.words())
}

/// A run's size and clock, the default caption of its charts' titles:
/// "4 agents, 3 edges, h = 2, T = 1, K = 20", each player's h and T in a
/// non-uniform game ("h_A = 2, T_A = 1, h_D = 1, T_D = 1").
#[must_use]
pub fn run_caption(scenario: &Scenario) -> String {
    let (a, d) = (scenario.timing.attacker, scenario.timing.defender);
    let clock = if a == d {
        format!("h = {}, T = {}", a.horizon, a.period)
    } else {
        format!("h_A = {}, T_A = {}, h_D = {}, T_D = {}", a.horizon, a.period, d.horizon, d.period)
    };
    let graph = &scenario.model.graph;
    format!("{} agents, {} edges, {clock}, K = {}", graph.n(), graph.m(), scenario.steps)
}

/// Up to this many agents the states chart names each line in a legend;
/// beyond, a colour bar by agent number replaces it.
pub const MAX_LEGEND_AGENTS: usize = 30;

/// The public belief mu_k about each type over k = 0..K of `run`, a run of
/// `scenario`: one line per type of each player that lists types, the
/// attacker's first, in the order listed (legend "attacker NAME",
/// "defender NAME"), axes "time step k" and "belief mu_k (probability of
/// the type)" from 0 to 1. `None` when the scenario lists no types.
///
/// A belief the run lacks (a run of complete information, a probability
/// missing) is a missing value: the line breaks there.
#[must_use]
pub fn beliefs_chart(scenario: &Scenario, run: &Run, title: &str) -> Option<Chart> {
    let types = &scenario.types;
    if !types.declared() {
        return None;
    }
    let line = |player: &str, i: usize, name: &str, of: fn(&Belief) -> &[f64]| {
        let steps = run.beliefs.len().max(run.trajectory.len());
        let points = (0..steps)
            .map(|k| (step_x(k), run.beliefs.get(k).and_then(|b| of(b).get(i)).copied().unwrap_or(f64::NAN)))
            .collect();
        Series::new(format!("{player} {name}"), points)
    };
    let attacker = types.attacker.types.iter().enumerate().filter(|_| types.attacker.declared);
    let defender = types.defender.types.iter().enumerate().filter(|_| types.defender.declared);
    let series = attacker
        .map(|(i, t)| line("attacker", i, &t.name, |b| &b.attacker))
        .chain(defender.map(|(j, t)| line("defender", j, &t.name, |b| &b.defender)))
        .collect();
    Some(line_chart(&LineChart {
        title: title.to_string(),
        x_label: "time step k".to_string(),
        y_label: "belief mu_k (probability of the type)".to_string(),
        series,
        markers: Vec::new(),
        integer_x: true,
        y_scale: Scale::Fraction,
        gradient: None,
    }))
}

/// Vertical pixels per edge row beyond which the chart grows taller.
const ROW_PITCH: u32 = 30;

/// The status of every edge of `scenario`'s graph at every step of `run`:
/// one row per edge (labelled "i-j", first edge on top), step k drawn over
/// [k, k+1] as a thick black line when not attacked, a thin blue double
/// line when normally attacked and recovered, red dashes (a gap in every
/// step) when normally attacked and not recovered, and no line but a
/// purple cross when strongly attacked; a legend below the plot explains
/// the four (the paper's Figs. 2 and 4 tell them apart by line style
/// alone).
///
/// Every step is drawn on its own, so a status that lasts one step shows,
/// and each status differs from the others in colour and in shape. The
/// chart grows taller than 600 pixels for graphs of more than about 15
/// edges.
///
/// Above [`ATTACKED_ONLY_ABOVE`] edges only the edges ever attacked get a
/// row ([`edges_chart_of`] chooses).
#[must_use]
pub fn edges_chart(scenario: &Scenario, run: &Run, title: &str) -> Chart {
    edges_chart_of(scenario, run, title, scenario.model.graph.m() > ATTACKED_ONLY_ABOVE)
}

/// Graphs with more edges than this draw, by default, only the edges
/// ever attacked in [`edges_chart`].
pub const ATTACKED_ONLY_ABOVE: usize = 40;

/// [`edges_chart`] with a row for every edge, or with `attacked_only` a
/// row for each edge attacked (normally or strongly) at some step, in edge
/// order; the title then says how many of the graph's edges are shown.
/// A run that attacks no edge keeps every row.
#[must_use]
pub fn edges_chart_of(scenario: &Scenario, run: &Run, title: &str, attacked_only: bool) -> Chart {
    let graph = &scenario.model.graph;
    let m = graph.m();
    let status_of = |e: usize| run.steps.iter().map(move |s| EdgeStatus::of(&s.actions, e));
    let attacked: Vec<usize> = (0..m).filter(|&e| status_of(e).any(|s| s != EdgeStatus::Up)).collect();
    let (shown, title) = if attacked_only && !attacked.is_empty() && attacked.len() < m {
        let note = format!("the {} of {m} edges ever attacked", attacked.len());
        // Inside a title's closing bracket, as its last item.
        let note = match title.strip_suffix(')') {
            Some(open) if open.contains('(') => format!("{open}; {note})"),
            _ => format!("{title} ({note})"),
        };
        (attacked, note)
    } else {
        ((0..m).collect(), title.to_string())
    };
    let labels: Vec<String> =
        shown.iter().map(|&e| graph.edges()[e]).map(|(i, j)| format!("{}-{}", i + 1, j + 1)).collect();
    let steps = run
        .steps
        .iter()
        .map(|s| {
            let status = shown.iter().map(|&e| EdgeStatus::of(&s.actions, e)).collect();
            (s.k, status)
        })
        .collect();
    let title = title.as_str();
    let rows = u32::try_from(labels.len()).unwrap_or(u32::MAX);
    let height = rows.saturating_mul(ROW_PITCH).saturating_add(180).clamp(DEFAULT_SIZE.1, MAX_SIDE);
    Chart::new(Body::Edges(EdgeTimeline { title: title.to_string(), labels, steps }), (DEFAULT_SIZE.0, height))
}

/// The steps [`network_chart`] draws by default in a run of `steps` = K
/// steps: the first, middle and last (0, floor(K/2), K-1, without
/// repeats).
///
/// ```
/// assert_eq!(rhgame_plot::default_network_steps(20), [0, 10, 19]);
/// assert_eq!(rhgame_plot::default_network_steps(1), [0]);
/// ```
#[must_use]
pub fn default_network_steps(steps: usize) -> Vec<usize> {
    let mut chosen = vec![0, steps / 2, steps.saturating_sub(1)];
    chosen.dedup();
    chosen
}

/// The network of `scenario` at the steps `steps` of `run` (a run of
/// `scenario`), one panel per step in the order given, titled "k = 10":
/// the agents placed by [`layout`](crate::layout) (labelled 1, 2, ... when there are at
/// most 40 and the numbers fit) and filled with the colour of x_i\[k\] on
/// one viridis scale for every panel, from the run's smallest to its
/// largest state ([`agent_color`](crate::agent_color); the bar under the
/// panels), the link clusters (components of G^D_k of two or more agents)
/// as tinted halos under the edges, each edge drawn as in
/// [`edges_chart`](crate::edges_chart) (a thick black line when not
/// attacked, a blue double line when normally attacked and recovered, red
/// dashes when normally attacked and not recovered, no line but a purple
/// cross at its middle when strongly attacked; the legend below says so),
/// and under each title the groups of G^D_k (the agents still linked at
/// step k), or their number when the list does not fit.
///
/// Panels come three to a row, in a chart 1008 pixels wide whose
/// smallest text reads at 6.5 pt when shown at one journal column (3.5
/// in). Rendering fails with
/// [`PlotError::Data`](crate::PlotError::Data)
/// when `steps` is empty, names a step outside 0..K-1 of the run, or has
/// more than [`MAX_NETWORK_PANELS`] steps.
#[must_use]
pub fn network_chart(scenario: &Scenario, run: &Run, steps: &[usize], title: &str) -> Chart {
    let (width, height) = network::size(steps.len().clamp(1, MAX_NETWORK_PANELS));
    let size = (width.clamp(MIN_SIDE, MAX_SIDE), height.clamp(MIN_SIDE, MAX_SIDE));
    Chart::new(Body::Network(network::panels(scenario, run, steps, title)), size)
}
