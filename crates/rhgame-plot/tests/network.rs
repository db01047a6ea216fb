//! The network drawing end to end: a layout that is reproducible, inside
//! the unit square and true to a graph's own coordinates, and a chart with
//! one titled panel per step, the edge legend and the agents' numbers,
//! agents on the report's viridis scale and link clusters drawn, text
//! that reads at one journal column's width, which refuses steps the run
//! lacks and survives degenerate networks.

use std::path::Path;

use rhgame::Scenario;
use rhgame::format::run::EdgeStatus;
use rhgame::graph::families;
use rhgame::rolling::{self, Run};
use rhgame_plot::{CLUSTER_TINTS, Layout, MAX_NETWORK_PANELS, PlotError, agent_rgb, layout, network_chart};

fn simulate(s: &Scenario) -> Run {
    rolling::simulate(s, s.solver.build().as_ref(), &mut []).unwrap()
}

fn example(name: &str) -> Scenario {
    Scenario::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name)).unwrap()
}

/// A scenario whose `[graph]` section is `graph`, on `n` agents, with an
/// attacker of energy `attack` (kappa = rho), `steps` steps of horizon 1.
fn scenario(graph: &str, n: usize, attack: f64, steps: usize) -> Scenario {
    let x: Vec<String> = (0..n).map(|i| format!("{}", i % 7)).collect();
    let text = format!(
        "[graph]\n{graph}\n[initial]\nx = [{}]\n[attacker]\nkappa = {attack}\nrho = {attack}\nbeta = 0.5\n\
         beta_strong = 1.0\n[defender]\nkappa = 1.0\nrho = 0.5\nbeta = 1.0\n[game]\na = 1.0\nb = 0.0\nhorizon = 1\n\
         steps = {steps}\n",
        x.join(", ")
    );
    Scenario::from_toml_str(&text, "network.toml").unwrap()
}

fn inside(l: &Layout) -> bool {
    l.points.iter().all(|&(x, y)| (0.0..=1.0).contains(&x) && (0.0..=1.0).contains(&y))
}

#[test]
fn layouts_are_reproducible_inside_the_unit_square_and_apart() {
    for s in [
        example("path4.toml"),
        scenario("n = 6\nkind = \"cycle\"\nweight = 0.1", 6, 1.0, 2),
        scenario("n = 5\nkind = \"complete\"\nweight = 0.1", 5, 1.0, 2),
        scenario("n = 9\nkind = \"grid\"\nrows = 3\ncols = 3\nweight = 0.1", 9, 1.0, 2),
    ] {
        let (a, b) = (layout(&s), layout(&s));
        assert_eq!(a, b, "two calls, the same points");
        assert_eq!(a.method, "Fruchterman-Reingold, 300 iterations from a circle");
        assert_eq!(a.points.len(), s.model.graph.n());
        assert!(inside(&a), "{:?}", a.points);
        for (i, p) in a.points.iter().enumerate() {
            for q in &a.points[i + 1..] {
                assert!((p.0 - q.0).hypot(p.1 - q.1) > 0.05, "agents too close: {:?}", a.points);
            }
        }
    }
}

#[test]
fn geometric_graphs_are_drawn_at_their_points() {
    let s = scenario("n = 12\nkind = \"geometric\"\nm = 20\nseed = 5\nweight = 0.02", 12, 1.0, 2);
    let l = layout(&s);
    let (points, edges) = families::geometric_points(12, 20, 5, 1000).unwrap();
    assert_eq!(edges, s.model.graph.edges());
    assert_eq!(l.points, points);
    assert_eq!(l.method, "the graph's coordinates");
}

#[test]
fn coordinates_outside_the_unit_square_are_scaled_into_it() {
    let mut s = example("path4.toml");
    let graph = s.model.graph.clone().with_positions(vec![(0.0, 0.0), (10.0, 0.0), (20.0, 5.0), (30.0, 0.0)]);
    s.model.graph = graph;
    let l = layout(&s);
    assert_eq!(l.method, "the graph's coordinates");
    assert!(inside(&l));
    // Uniform scaling: the x order is kept and y spans a sixth of x.
    assert!(l.points.windows(2).all(|w| w[0].0 < w[1].0), "{:?}", l.points);
    let (dx, dy) = (l.points[3].0 - l.points[0].0, l.points[2].1 - l.points[0].1);
    assert!((dx / dy - 6.0).abs() < 1e-9, "{:?}", l.points);
}

#[test]
fn a_large_network_is_laid_out_quickly() {
    let s = scenario("n = 250\nkind = \"erdos_renyi\"\np = 0.032\nseed = 3\nweight = 0.002", 250, 0.0, 1);
    assert!(s.model.graph.m() > 800, "{}", s.model.graph.m());
    let start = std::time::Instant::now();
    let l = layout(&s);
    assert!(start.elapsed().as_secs_f64() < 5.0, "{:?}", start.elapsed());
    assert!(inside(&l) && l.points.len() == 250);
    let run = simulate(&s);
    let svg = network_chart(&s, &run, &[0], "250 agents").svg().unwrap();
    assert!(svg.contains("k = 0"));
    network_chart(&s, &run, &[0], "250 agents").png().unwrap();
}

/// The texts of the SVG's `<text>` elements, read back to the notation (`G^D_k`).
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text ")
        .skip(1)
        .filter_map(|t| Some(rhgame_plot::typeset::read_back(t.split_once('>')?.1.split_once("</text>")?.0.trim())))
        .collect()
}

#[test]
fn the_svg_has_a_panel_per_step_the_legend_and_the_agents() {
    let s = example("path4.toml");
    let run = simulate(&s);
    let chart = network_chart(&s, &run, &[0, 10, 19], "path4: the network");
    let svg = chart.svg().unwrap();
    let words = texts(&svg);
    for k in [0, 10, 19] {
        assert_eq!(words.iter().filter(|w| **w == format!("k = {k}")).count(), 1, "k = {k}: {words:?}");
    }
    assert_eq!(words.iter().filter(|w| w.starts_with("k = ")).count(), 3);
    for legend in
        ["not attacked", "attacked, recovered", "attacked, not recovered", "strongly attacked", "link cluster"]
    {
        assert_eq!(words.iter().filter(|w| *w == legend).count(), 1, "{legend}: {words:?}");
    }
    // Each panel: its title, its groups, then its agents' labels 1 to 4.
    for (i, _) in words.iter().enumerate().filter(|(_, w)| w.starts_with("k = ")) {
        assert!(words[i + 1].starts_with("G^D_k: {"), "{words:?}");
        assert_eq!(words[i + 2..i + 6], ["1", "2", "3", "4"], "{words:?}");
    }
    assert!(words.contains(&"state x_i[k]".to_string()));
    assert_eq!(svg, network_chart(&s, &run, &[0, 10, 19], "path4: the network").svg().unwrap(), "the same bytes");
    let (w, h) = chart.size();
    assert!((900..=1100).contains(&w) && (500..=800).contains(&h), "{w}x{h}");
}

/// The value of attribute `name` in the opening tag `tag`.
fn attribute<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    Some(tag.split_once(&format!(" {name}=\""))?.1.split('"').next().unwrap_or(""))
}

/// The opening tags of the SVG's elements named `element`, from the space
/// before their first attribute.
fn tags<'a>(svg: &'a str, element: &str) -> Vec<&'a str> {
    let open = format!("<{element}");
    svg.split(&open).skip(1).filter(|t| t.starts_with(' ')).filter_map(|t| t.split_once('>').map(|t| t.0)).collect()
}

fn hex([r, g, b]: [u8; 3]) -> String {
    format!("#{r:02X}{g:02X}{b:02X}")
}

/// The components of G^D_k at step `k` of `run` with two or more agents:
/// the agents linked by the edges neither attacked nor recovered.
fn linked_groups(s: &Scenario, run: &Run, k: usize) -> Vec<Vec<usize>> {
    let n = s.model.graph.n();
    let mut label: Vec<usize> = (0..n).collect();
    // Relabel until no linked pair differs (small graphs: plain fixpoint).
    loop {
        let mut changed = false;
        for (e, &(i, j)) in s.model.graph.edges().iter().enumerate() {
            let status = EdgeStatus::of(&run.steps[k].actions, e);
            if matches!(status, EdgeStatus::Up | EdgeStatus::Recovered) && label[i] != label[j] {
                let low = label[i].min(label[j]);
                label[i] = low;
                label[j] = low;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    (0..n).map(|root| (0..n).filter(|&v| label[v] == root).collect::<Vec<_>>()).filter(|g| g.len() >= 2).collect()
}

#[test]
fn agents_take_the_run_scale_and_clusters_are_drawn() {
    let s = example("path4.toml");
    let run = simulate(&s);
    let steps = [0, 10, 19];
    let svg = network_chart(&s, &run, &steps, "path4").svg().unwrap();
    let all = run.trajectory.iter().flatten().copied();
    let (min, max) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    // Agents are the filled discs their outline follows, one per agent and
    // panel, in order (the legend's two white discs aside).
    let circles = tags(&svg, "circle");
    let same = |a: &str, b: &str, key: &str| attribute(a, key) == attribute(b, key);
    let outlined: Vec<&str> = circles
        .windows(2)
        .filter(|w| attribute(w[1], "fill") == Some("none") && same(w[0], w[1], "r") && same(w[0], w[1], "cx"))
        .map(|w| attribute(w[0], "fill").unwrap())
        .filter(|&fill| fill != "#FFFFFF")
        .collect();
    let expected: Vec<String> =
        steps.iter().flat_map(|&k| run.trajectory[k].iter().map(move |&x| hex(agent_rgb(x, min, max)))).collect();
    assert_eq!(outlined, expected);
    // A tinted disc around each agent of each cluster of two or more (the
    // legend's sample has two more).
    let tints: Vec<String> = CLUSTER_TINTS.iter().map(|&c| hex(c)).collect();
    let halos = circles.iter().filter(|c| attribute(c, "fill").is_some_and(|f| tints.iter().any(|t| t == f))).count();
    let members: usize = steps.iter().map(|&k| linked_groups(&s, &run, k).iter().map(Vec::len).sum::<usize>()).sum();
    assert!(members > 0);
    assert_eq!(halos, members + 2);
}

#[test]
fn the_text_reads_at_one_column_width() {
    // One journal column: 3.5 in = 252 pt.
    const COLUMN_PT: f64 = 252.0;
    for name in ["ten-graphml.toml", "sensor-50.toml"] {
        let mut s = example(name);
        s.steps = 3;
        let run = simulate(&s);
        let svg = network_chart(&s, &run, &[0, 1, 2], name).svg().unwrap();
        let width: f64 = attribute(tags(&svg, "svg")[0], "width").unwrap().parse().unwrap();
        let sizes: Vec<f64> =
            tags(&svg, "text").iter().map(|t| attribute(t, "font-size").unwrap().parse().unwrap()).collect();
        assert!(sizes.len() > 10, "{name}: {} texts", sizes.len());
        let smallest = sizes.iter().copied().fold(f64::INFINITY, f64::min) * COLUMN_PT / width;
        assert!(smallest >= 6.0, "{name}: the smallest text is {smallest:.2} pt at one column");
    }
}

#[test]
fn steps_the_run_lacks_are_refused_when_rendering() {
    let s = example("path4.toml");
    let run = simulate(&s);
    for steps in [vec![], vec![0, 20], vec![usize::MAX], (0..=MAX_NETWORK_PANELS).collect()] {
        let chart = network_chart(&s, &run, &steps, "bad");
        assert!(matches!(chart.svg(), Err(PlotError::Data(_))), "{steps:?}");
        assert!(matches!(chart.png(), Err(PlotError::Data(_))), "{steps:?}");
    }
    assert!(network_chart(&s, &run, &[19; 2], "twice").svg().is_ok());
}

#[test]
fn degenerate_networks_and_runs_still_draw() {
    // One step only.
    let s = scenario("n = 2\nkind = \"path\"\nweight = 0.2", 2, 1.0, 1);
    let run = simulate(&s);
    assert!(network_chart(&s, &run, &[0], "K = 1").svg().unwrap().contains("k = 0"));
    // One agent and no edge (the library's types allow it).
    let mut alone = s.clone();
    alone.model.graph = rhgame::Graph::new(1, &[], &[]).unwrap();
    let l = layout(&alone);
    assert_eq!(l.points, [(0.5, 0.5)]);
    let svg = network_chart(&alone, &run, &[0], "alone").svg().unwrap();
    assert!(texts(&svg).contains(&"1".to_string()));
    network_chart(&alone, &run, &[0], "alone").png().unwrap();
    // States that are not numbers.
    let mut odd = run.clone();
    odd.trajectory[0] = vec![f64::NAN, f64::INFINITY];
    network_chart(&s, &odd, &[0], "odd").svg().unwrap();
    odd.trajectory.clear();
    network_chart(&s, &odd, &[0], "no states").png().unwrap();
}
