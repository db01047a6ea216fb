//! The network drawing end to end: a layout that is reproducible, inside
//! the unit square and true to a graph's own coordinates, and a chart with
//! one titled panel per step, the edge legend and the agents' numbers,
//! which refuses steps the run lacks and survives degenerate networks.

use std::path::Path;

use rhgame::Scenario;
use rhgame::graph::families;
use rhgame::rolling::{self, Run};
use rhgame_plot::{Layout, MAX_NETWORK_PANELS, PlotError, layout, network_chart};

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

/// The texts of the SVG's `<text>` elements.
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text ")
        .skip(1)
        .filter_map(|t| Some(t.split_once('>')?.1.split_once("</text>")?.0.trim().to_string()))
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
        ["not attacked", "normally attacked and recovered", "normally attacked, not recovered", "strongly attacked"]
    {
        assert!(words.iter().any(|w| w.starts_with(legend)), "{legend}: {words:?}");
    }
    // Each panel: its title, its groups, then its agents' labels 1 to 4.
    for (i, _) in words.iter().enumerate().filter(|(_, w)| w.starts_with("k = ")) {
        assert!(words[i + 1].starts_with("groups of G^D_k: {"), "{words:?}");
        assert_eq!(words[i + 2..i + 6], ["1", "2", "3", "4"], "{words:?}");
    }
    assert!(words.contains(&"state x_i[k]".to_string()));
    assert_eq!(svg, network_chart(&s, &run, &[0, 10, 19], "path4: the network").svg().unwrap(), "the same bytes");
    let (w, h) = chart.size();
    assert!((1000..=1400).contains(&w) && (400..=700).contains(&h), "{w}x{h}");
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
