//! The page of the HTML report: the network at the first step drawn in
//! SVG (so the page shows it before any script runs), the run's data as
//! compact JSON in a `<script type="application/json">` element, and the
//! hand-written script (`page.js`) and style (`page.css`) inline; the
//! agents' colour scale; HTML escaping of every text the run supplies.

use std::fmt::Write as _;

use rhgame::format::run::EdgeStatus;
use serde::Serialize;

use super::data::ReportData;
use crate::color::{CLUSTER_TINTS, MISSING_COLOR, VIRIDIS, agent_color, state_range};

const STYLE: &str = include_str!("page.css");
const SCRIPT: &str = include_str!("page.js");
/// What the scripts of the run's page and the sweep's page share
/// (`common.js`): each page holds it before its own script.
pub(super) const COMMON_SCRIPT: &str = include_str!("common.js");

/// The word of a status in `data-status`.
fn status_word(status: EdgeStatus) -> &'static str {
    match status {
        EdgeStatus::Up => "up",
        EdgeStatus::Recovered => "recovered",
        EdgeStatus::Normal => "normal",
        EdgeStatus::Strong => "strong",
    }
}

pub(super) use crate::typeset::escape;

/// The smallest and largest finite state of the run (0 and 1 for none).
fn run_range(data: &ReportData) -> (f64, f64) {
    state_range(data.trajectory.iter().flatten().copied())
}

/// The components of G^D_k, the graph of the edges not attacked or
/// recovered at a step: 1-based agents, each component in increasing
/// order, components by their smallest agent.
pub(crate) fn link_clusters(n: usize, edges: &[(usize, usize)], status: &[EdgeStatus]) -> Vec<Vec<usize>> {
    fn root(parent: &mut [usize], mut v: usize) -> usize {
        while parent[v] != v {
            parent[v] = parent[parent[v]];
            v = parent[v];
        }
        v
    }
    let mut parent: Vec<usize> = (0..n).collect();
    for (&(i, j), &s) in edges.iter().zip(status) {
        if matches!(s, EdgeStatus::Up | EdgeStatus::Recovered) && i < n && j < n {
            let (a, b) = (root(&mut parent, i), root(&mut parent, j));
            // The smaller agent is the root, so each root is its component's smallest agent.
            parent[a.max(b)] = a.min(b);
        }
    }
    let mut out: Vec<Vec<usize>> = Vec::new();
    let mut slot = vec![usize::MAX; n];
    for v in 0..n {
        let r = root(&mut parent, v);
        if slot[r] == usize::MAX {
            slot[r] = out.len();
            out.push(Vec::new());
        }
        out[slot[r]].push(v + 1);
    }
    out
}

/// The data the script reads, with short keys to keep the page small.
#[derive(Serialize)]
struct Embedded<'a> {
    n: usize,
    /// "i-j" per edge.
    edges: Vec<String>,
    /// x\[k\] for k = 0..=K.
    x: &'a [Vec<f64>],
    /// Per step, the status code of each edge ([`EdgeStatus::code`]) as one
    /// digit per edge.
    status: Vec<String>,
    /// e_A\[k\] and e_D\[k\] per step.
    ea: Vec<f64>,
    ed: Vec<f64>,
    /// The components of G^D_k per step (1-based agents).
    clusters: Vec<Vec<Vec<usize>>>,
    games: Vec<Game<'a>>,
    beliefs: Vec<Belief<'a>>,
    scale: Scale,
}

#[derive(Serialize)]
struct Game<'a> {
    k: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    player: Option<&'a str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    v: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    lo: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    hi: Option<f64>,
}

#[derive(Serialize)]
struct Belief<'a> {
    label: String,
    p: &'a [f64],
}

/// The agents' colour scale: viridis from `anchors` over [min, max], and
/// the fill of a state that is not a number; the tints of the clusters.
#[derive(Serialize)]
struct Scale {
    min: f64,
    max: f64,
    anchors: [[u8; 3]; 9],
    missing: [u8; 3],
    tints: [[u8; 3]; 6],
}

/// The data as JSON that cannot end the script element it sits in (every
/// `<` written `\u003c`, which JSON reads back as `<`).
fn embedded_json(data: &ReportData, clusters: Vec<Vec<Vec<usize>>>, (min, max): (f64, f64)) -> String {
    let embedded = Embedded {
        n: data.n,
        edges: data.edges.iter().map(|&(i, j)| format!("{}-{}", i + 1, j + 1)).collect(),
        x: &data.trajectory,
        status: data.steps.iter().map(|s| s.status.iter().map(|st| char::from(b'0' + st.code())).collect()).collect(),
        ea: data.steps.iter().map(|s| s.attacker_energy).collect(),
        ed: data.steps.iter().map(|s| s.defender_energy).collect(),
        clusters,
        games: data
            .games
            .iter()
            .map(|g| Game { k: g.k, player: g.player.as_deref(), v: g.value, lo: g.lower, hi: g.upper })
            .collect(),
        beliefs: data
            .beliefs
            .iter()
            .map(|b| Belief { label: format!("{} {}", b.player, b.name), p: &b.values })
            .collect(),
        scale: Scale { min, max, anchors: VIRIDIS, missing: MISSING_COLOR, tints: CLUSTER_TINTS },
    };
    serde_json::to_string(&embedded).unwrap_or_else(|_| "{}".to_string()).replace('<', "\\u003c")
}

/// Side of the network's drawing, in SVG user units.
const SIDE: f64 = 1000.0;
/// Margin around the unit square in the drawing.
const MARGIN: f64 = 60.0;

fn place((x, y): (f64, f64)) -> (f64, f64) {
    let fit = |v: f64| if v.is_finite() { MARGIN + (SIDE - 2.0 * MARGIN) * v.clamp(0.0, 1.0) } else { SIDE / 2.0 };
    // y grows upwards, as in network.svg; SVG's grows downwards.
    (fit(x), fit(1.0 - y))
}

/// The radius of an agent's circle in the drawing, by the number of agents.
fn agent_radius(n: usize) -> f64 {
    #[expect(clippy::cast_precision_loss, reason = "agent counts far below 2^52")]
    let radius = (220.0 / (n.max(1) as f64).sqrt()).clamp(7.0, 36.0);
    radius
}

/// `rgb(r,g,b)`.
fn css_rgb([r, g, b]: [u8; 3]) -> String {
    format!("rgb({r},{g},{b})")
}

/// The link clusters of one step drawn as halos: for each component of
/// G^D_k of two or more agents, a `<g class="cluster" data-agents="1 2 5">`
/// in the next of [`CLUSTER_TINTS`], a disc around each of its agents and a
/// band along each of its edges (not attacked or recovered). The page's
/// script draws the same for the step it shows.
fn clusters_svg(
    out: &mut String,
    data: &ReportData,
    clusters: &[Vec<usize>],
    status: &[EdgeStatus],
    at: &dyn Fn(usize) -> (f64, f64),
    halo: f64,
) {
    let mut member = vec![usize::MAX; data.n];
    let drawn: Vec<&Vec<usize>> = clusters.iter().filter(|c| c.len() >= 2).collect();
    for (c, agents) in drawn.iter().enumerate() {
        for &a in *agents {
            if let Some(m) = member.get_mut(a.wrapping_sub(1)) {
                *m = c;
            }
        }
    }
    for (c, agents) in drawn.iter().enumerate() {
        let tint = css_rgb(CLUSTER_TINTS[c % CLUSTER_TINTS.len()]);
        let names: Vec<String> = agents.iter().map(ToString::to_string).collect();
        let _ =
            write!(out, "<g class=\"cluster\" data-agents=\"{}\" fill=\"{tint}\" stroke=\"{tint}\">", names.join(" "));
        for &a in *agents {
            let (cx, cy) = at(a.wrapping_sub(1));
            let _ = write!(out, "<circle cx=\"{cx:.1}\" cy=\"{cy:.1}\" r=\"{halo:.1}\"/>");
        }
        for (&(i, j), &s) in data.edges.iter().zip(status) {
            let linked = matches!(s, EdgeStatus::Up | EdgeStatus::Recovered);
            if linked && member.get(i) == Some(&c) && member.get(j) == Some(&c) {
                let ((x1, y1), (x2, y2)) = (at(i), at(j));
                let _ = write!(out, "<line x1=\"{x1:.1}\" y1=\"{y1:.1}\" x2=\"{x2:.1}\" y2=\"{y2:.1}\"/>");
            }
        }
        out.push_str("</g>\n");
    }
}

/// The network at step 0: the link clusters' halos, one `<g>` per edge,
/// then one circle per agent.
fn network_svg(out: &mut String, data: &ReportData, clusters: Option<&Vec<Vec<usize>>>, (min, max): (f64, f64)) {
    let first = data.steps.first();
    let x0 = data.trajectory.first();
    let radius = agent_radius(data.n);
    let halo = radius * 1.45 + 4.0;
    let _ = write!(
        out,
        "<svg id=\"network\" viewBox=\"0 0 {SIDE} {SIDE}\" role=\"img\" aria-label=\"the network at step k\" \
         data-scale=\"viridis\" data-color-min=\"{}\" data-color-max=\"{}\" data-x-min=\"{}\" data-x-max=\"{}\">\n\
         <g id=\"link-clusters\" data-r=\"{halo:.1}\" stroke-width=\"{:.1}\">\n",
        agent_color(min, min, max),
        agent_color(max, min, max),
        rhgame::text::float(min),
        rhgame::text::float(max),
        radius * 1.3,
    );
    let at = |v: usize| place(data.positions.get(v).copied().unwrap_or((0.5, 0.5)));
    if let (Some(c), Some(step)) = (clusters, first) {
        clusters_svg(out, data, c, &step.status, &at, halo);
    }
    out.push_str("</g>\n<g id=\"edges\">\n");
    for (e, &(i, j)) in data.edges.iter().enumerate() {
        let status = first.and_then(|s| s.status.get(e)).copied().unwrap_or(EdgeStatus::Up);
        let ((x1, y1), (x2, y2)) = (at(i), at(j));
        let (mx, my) = (f64::midpoint(x1, x2), f64::midpoint(y1, y2));
        let c = 9.0;
        let label = format!("{}-{}", i + 1, j + 1);
        let _ = writeln!(
            out,
            "<g class=\"edge\" data-edge=\"{label}\" data-status=\"{}\"><title>edge {label}</title>\
             <line class=\"a\" x1=\"{x1:.1}\" y1=\"{y1:.1}\" x2=\"{x2:.1}\" y2=\"{y2:.1}\"/>\
             <line class=\"b\" x1=\"{x1:.1}\" y1=\"{y1:.1}\" x2=\"{x2:.1}\" y2=\"{y2:.1}\"/>\
             <path class=\"c\" d=\"M{:.1} {:.1}L{:.1} {:.1}M{:.1} {:.1}L{:.1} {:.1}\"/></g>",
            status_word(status),
            mx - c,
            my - c,
            mx + c,
            my + c,
            mx - c,
            my + c,
            mx + c,
            my - c
        );
    }
    out.push_str("</g>\n<g id=\"agents\">\n");
    let labelled = data.n <= 40;
    for v in 0..data.n {
        let (cx, cy) = at(v);
        let x = x0.and_then(|x| x.get(v)).copied().unwrap_or(f64::NAN);
        let _ = write!(
            out,
            "<circle class=\"agent\" data-agent=\"{a}\" data-x=\"{xs}\" cx=\"{cx:.1}\" cy=\"{cy:.1}\" r=\"{radius:.1}\" \
             fill=\"{fill}\"><title>agent {a}: x = {xs}</title></circle>",
            a = v + 1,
            xs = rhgame::text::float(x),
            fill = agent_color(x, min, max),
        );
        if labelled {
            let _ = write!(
                out,
                "<text class=\"agent-label\" x=\"{cx:.1}\" y=\"{cy:.1}\" font-size=\"{:.1}\">{}</text>",
                radius * 0.9,
                v + 1
            );
        }
        out.push('\n');
    }
    out.push_str("</g>\n</svg>\n");
}

/// The legend of the edge statuses, drawn as the network draws them, and
/// of the link clusters' halos.
fn edge_legend(out: &mut String) {
    out.push_str("<ul class=\"legend\" id=\"edge-legend\">\n");
    for (word, text) in [
        ("up", "not attacked (black line)"),
        ("recovered", "normally attacked and recovered (blue double line)"),
        ("normal", "normally attacked, not recovered (red dashes)"),
        ("strong", "strongly attacked (purple cross, no line)"),
    ] {
        let _ = writeln!(
            out,
            "<li><svg viewBox=\"0 0 60 20\" width=\"60\" height=\"20\"><g class=\"edge\" data-legend=\"{word}\">\
             <line class=\"a\" x1=\"4\" y1=\"10\" x2=\"56\" y2=\"10\"/><line class=\"b\" x1=\"4\" y1=\"10\" x2=\"56\" y2=\"10\"/>\
             <path class=\"c\" d=\"M23 3L37 17M23 17L37 3\"/></g></svg> {text}</li>"
        );
    }
    let tint = css_rgb(CLUSTER_TINTS[0]);
    let _ = writeln!(
        out,
        "<li data-legend=\"cluster\"><svg viewBox=\"0 0 60 20\" width=\"60\" height=\"20\">\
         <g class=\"halo-sample\" fill=\"{tint}\" stroke=\"{tint}\" stroke-width=\"8\"><circle cx=\"12\" cy=\"10\" r=\"9\"/>\
         <circle cx=\"48\" cy=\"10\" r=\"9\"/><line x1=\"12\" y1=\"10\" x2=\"48\" y2=\"10\"/></g>\
         <circle cx=\"12\" cy=\"10\" r=\"5\" class=\"sample\"/><circle cx=\"48\" cy=\"10\" r=\"5\" class=\"sample\"/>\
         <line x1=\"17\" y1=\"10\" x2=\"43\" y2=\"10\" class=\"sample\"/></svg> \
         link cluster: a component of G^D_k of two or more agents (one tint each)</li>"
    );
    out.push_str("</ul>\n");
}

/// The colour bar of the agents' states: the viridis anchors as the stops
/// of a gradient, from the run's smallest state to its largest.
fn color_bar(out: &mut String, (min, max): (f64, f64)) {
    #[expect(clippy::cast_precision_loss, reason = "nine anchors")]
    let last = (VIRIDIS.len() - 1) as f64;
    let mut stops = String::new();
    for (i, &c) in VIRIDIS.iter().enumerate() {
        #[expect(clippy::cast_precision_loss, reason = "nine anchors")]
        let offset = i as f64 / last;
        let _ = write!(stops, "<stop offset=\"{offset}\" stop-color=\"{}\"/>", css_rgb(c));
    }
    let _ = writeln!(
        out,
        "<div class=\"colorbar\" id=\"colorbar\"><span>x_i[k]: {}</span>\
         <svg viewBox=\"0 0 200 16\" width=\"200\" height=\"16\" aria-label=\"colour scale\">\
         <defs><linearGradient id=\"scale\">{stops}</linearGradient></defs>\
         <rect width=\"200\" height=\"16\" fill=\"url(#scale)\"/></svg><span>{}</span>\
         <small>(viridis, as in network.svg, from the run's smallest state to its largest)</small></div>",
        rhgame::text::float(min),
        rhgame::text::float(max),
    );
}

/// The text of the components of G^D_k.
fn clusters_text(clusters: Option<&Vec<Vec<usize>>>) -> String {
    let Some(c) = clusters else { return String::new() };
    let sets: Vec<String> =
        c.iter().map(|g| format!("{{{}}}", g.iter().map(ToString::to_string).collect::<Vec<_>>().join(","))).collect();
    format!("{}: {}", rhgame::text::count(c.len(), "component"), sets.join(" "))
}

/// The HTML text of the report of a run: one self-contained page that
/// opens from a file with no network.
#[must_use]
pub fn report_html(data: &ReportData) -> String {
    let range = run_range(data);
    let clusters: Vec<Vec<Vec<usize>>> =
        data.steps.iter().map(|s| link_clusters(data.n, &data.edges, &s.status)).collect();
    let clusters_now = clusters_text(clusters.first());
    let steps = data.steps.len();
    let last = steps.saturating_sub(1);
    let title = escape(&data.name);
    let mut out = String::new();
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>rhgame report: {title}</title>\n<style>\n{STYLE}</style>\n</head>\n<body>\n\
         <header><h1>rhgame report: {title}</h1>\n<p>{} {}, {} {}, K = {steps} {}; scenario file <code>{}</code></p></header>\n",
        data.n,
        if data.n == 1 { "agent" } else { "agents" },
        data.edges.len(),
        if data.edges.len() == 1 { "edge" } else { "edges" },
        if steps == 1 { "step" } else { "steps" },
        escape(&data.scenario_file),
    );
    let _ = write!(
        out,
        "<div class=\"controls\"><button id=\"play\" type=\"button\">play</button>\n\
         <label for=\"step\">step k</label> <input type=\"range\" id=\"step\" min=\"0\" max=\"{last}\" value=\"0\" step=\"1\">\n\
         <output id=\"k\" for=\"step\">0</output> <span class=\"of\">of 0..{last}</span></div>\n\
         <main>\n<section class=\"network\"><h2>The network at step k: edges of G^D_k, agents coloured by x_i[k]</h2>\n"
    );
    network_svg(&mut out, data, clusters.first(), range);
    edge_legend(&mut out);
    color_bar(&mut out, range);
    let _ = write!(
        out,
        "<p>Link clusters (components of G^D_k): <span id=\"clusters\">{}</span></p>\n\
         <p class=\"note\" id=\"layout\">Agents placed by {}.</p>\n</section>\n\
         <section class=\"plots\">\n",
        escape(&clusters_now),
        escape(&data.layout)
    );
    let mut figure = |id: &str, caption: &str| {
        let _ = writeln!(
            out,
            "<figure><figcaption>{caption}</figcaption><svg id=\"{id}\" class=\"plot\"></svg>\
             <div class=\"plot-legend\" id=\"{id}-legend\"></div></figure>"
        );
    };
    figure("plot-states", "Agent states x_i[k] over k");
    figure("plot-energy", "Energies before acting at k: attacker e_A[k], defender e_D[k]");
    figure("plot-games", "Each game's value for the attacker, at its first step (a bracket [L, U] when bounded)");
    if !data.beliefs.is_empty() {
        figure("plot-beliefs", "Public beliefs mu_k about the private types");
    }
    let _ = write!(
        out,
        "</section>\n</main>\n<section class=\"text\">\n<h2>Summary</h2>\n<pre id=\"summary-text\">{}</pre>\n\
         <p class=\"note\">The solver's wall-clock seconds are left out, so that the report of a run is the same \
         on every run; summary.json has them.</p>\n\
         <h2>Model reading</h2>\n<pre id=\"model\">{}</pre>\n\
         <h2>Scenario file <code>{}</code></h2>\n<pre id=\"scenario\">{}</pre>\n</section>\n",
        escape(&data.summary),
        escape(&data.model),
        escape(&data.scenario_file),
        escape(&data.scenario_text),
    );
    let _ = write!(
        out,
        "<script type=\"application/json\" id=\"report-data\">{}</script>\n<script>\n{COMMON_SCRIPT}{SCRIPT}</script>\n</body>\n</html>\n",
        embedded_json(data, clusters, range)
    );
    out
}
