//! The charts end to end: real text in the SVG, one line per agent, the
//! paper's edge legend drawn exactly where the run says, PNGs that decode
//! and show something, and no panic on degenerate input.

use std::collections::BTreeSet;

use rhgame::bits::Bits as _;
use rhgame::rolling::{self, Run};
use rhgame::{EdgeSet, Scenario};
use rhgame_plot::{
    BarChart, Bars, Chart, Heatmap, LineChart, Marker, Overlay, PlotError, Series, bar_chart, category_heatmap,
    edges_chart, heatmap, line_chart,
};

/// A scenario on the path of `n` agents with initial states `x` and the
/// given `[attacker]` / `[defender]` energies (kappa, rho, beta[, beta_strong]).
fn scenario(n: usize, x: &str, attacker: [f64; 4], defender: [f64; 3], steps: usize) -> Scenario {
    let [ka, ra, ba, bs] = attacker;
    let [kd, rd, bd] = defender;
    let text = format!(
        "[graph]\nn = {n}\nkind = \"path\"\nweight = 0.2\n[initial]\nx = {x}\n\
         [attacker]\nkappa = {ka}\nrho = {ra}\nbeta = {ba}\nbeta_strong = {bs}\n\
         [defender]\nkappa = {kd}\nrho = {rd}\nbeta = {bd}\n\
         [game]\na = 1.0\nb = 0.0\nhorizon = 2\nsteps = {steps}\n"
    );
    Scenario::from_toml_str(&text, "test.toml").unwrap()
}

fn simulate(s: &Scenario) -> Run {
    rolling::simulate(s, s.solver.build().as_ref(), &mut []).unwrap()
}

fn example(name: &str) -> Scenario {
    Scenario::load(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name)).unwrap()
}

/// An attacker that can afford one normal attack per step against a
/// defender with no energy: edges normally attacked and never recovered.
fn unrecovered() -> Scenario {
    scenario(3, "[1.0, 0.0, -1.0]", [1.0, 1.0, 1.0, 10.0], [0.0, 0.0, 1.0], 6)
}

/// An attacker with no energy: nothing is ever attacked.
fn peaceful() -> Scenario {
    scenario(3, "[1.0, 0.0, -1.0]", [0.0, 0.0, 1.0, 2.0], [1.0, 1.0, 1.0], 6)
}

/// The texts of the SVG's `<text>` elements with their `y` and anchor,
/// read back from their typeset form to the notation (`rho_A`).
fn texts(svg: &str) -> Vec<(i32, String, String)> {
    svg.split("<text ")
        .skip(1)
        .map(|t| {
            let (attrs, rest) = t.split_once('>').unwrap();
            let body = rhgame_plot::typeset::read_back(rest.split_once("</text>").unwrap().0.trim());
            (attr(attrs, "y").parse().unwrap(), attr(attrs, "text-anchor"), body)
        })
        .collect()
}

fn attr(attrs: &str, name: &str) -> String {
    let start = attrs
        .find(&format!(" {name}=\""))
        .map(|i| i + name.len() + 3)
        .or_else(|| attrs.starts_with(&format!("{name}=\"")).then_some(name.len() + 2));
    let start = start.unwrap_or_else(|| panic!("no {name} in {attrs}"));
    attrs[start..].split('"').next().unwrap().to_string()
}

/// A `<polyline>` of an SVG.
struct Polyline {
    stroke: String,
    width: String,
    points: Vec<(i32, i32)>,
}

/// Every `<polyline>` of `svg`.
fn polylines(svg: &str) -> Vec<Polyline> {
    svg.split("<polyline ")
        .skip(1)
        .map(|p| {
            let attrs = p.split_once("/>").unwrap().0;
            let points = attr(attrs, "points")
                .split_whitespace()
                .map(|xy| {
                    let (x, y) = xy.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect();
            Polyline { stroke: attr(attrs, "stroke"), width: attr(attrs, "stroke-width"), points }
        })
        .collect()
}

#[test]
fn states_svg_has_real_text_and_one_line_per_agent() {
    let s = example("path4.toml");
    let run = simulate(&s);
    let svg = rhgame_plot::states_chart(&run, "Path of four").svg().unwrap();
    let bodies: Vec<String> = texts(&svg).into_iter().map(|t| t.2).collect();
    for needle in ["Path of four", "time step k", "agent state x_i[k]", "agent 1", "agent 2", "agent 3", "agent 4"] {
        assert!(bodies.iter().any(|b| b == needle), "no text {needle:?} in {bodies:?}");
    }
    assert!(!bodies.iter().any(|b| b == "agent 5"));
    let k_points = run.trajectory.len();
    let lines: Vec<_> = polylines(&svg).into_iter().filter(|p| p.points.len() == k_points).collect();
    assert_eq!(lines.len(), 4, "one polyline of K+1 points per agent");
    let colours: BTreeSet<&String> = lines.iter().map(|l| &l.stroke).collect();
    assert_eq!(colours.len(), 4, "agents have distinct colours");
}

#[test]
fn svg_escapes_text() {
    let s = unrecovered();
    let svg = rhgame_plot::states_chart(&simulate(&s), "a < b & c").svg().unwrap();
    assert!(svg.contains("a &lt; b &amp; c"), "{}", &svg[..400]);
}

/// An edge's status at one step, as the run says or as the SVG draws it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Drawn {
    Intact,
    Recovered,
    Normal,
    Strong,
}

/// What the run says edge `e` was at step index `k`.
fn status(run: &Run, k: usize, e: usize) -> Drawn {
    let a = run.steps[k].actions;
    let bit = |set: EdgeSet| set.contains(e);
    match (bit(a.strong), bit(a.normal), bit(a.recovered)) {
        (true, _, _) => Drawn::Strong,
        (false, true, true) => Drawn::Recovered,
        (false, true, false) => Drawn::Normal,
        _ => Drawn::Intact,
    }
}

/// The x pixel of every step boundary k = 0..=K, read off the x tick labels
/// (every integer is labelled on a short run).
fn step_pixels(svg: &str, steps: usize) -> Vec<i32> {
    let labels: Vec<(i32, i32, String)> = svg
        .split("<text ")
        .skip(1)
        .filter_map(|t| {
            let (attrs, rest) = t.split_once('>').unwrap();
            let body = rest.split_once("</text>").unwrap().0.trim().to_string();
            (attr(attrs, "text-anchor") == "middle")
                .then(|| (attr(attrs, "x").parse().unwrap(), attr(attrs, "y").parse().unwrap(), body))
        })
        .collect();
    let bottom = labels.iter().filter(|l| l.2 == "0").map(|l| l.1).max().unwrap();
    (0..=steps)
        .map(|k| labels.iter().find(|l| l.1 == bottom && l.2 == k.to_string()).unwrap_or_else(|| panic!("tick {k}")).0)
        .collect()
}

/// For every edge and step of an edge chart, the statuses whose drawing
/// appears in its cell, read off the SVG: a thick black line across the
/// cell, two thin blue lines 3 pixels above and below the row, red dashes
/// inside the cell, or a purple cross (diagonal strokes).
fn drawn(scenario: &Scenario, svg: &str, steps: usize) -> Vec<Vec<BTreeSet<Drawn>>> {
    let xs = step_pixels(svg, steps);
    let lines = polylines(svg);
    scenario
        .model
        .graph
        .edges()
        .iter()
        .map(|&(i, j)| {
            let label = format!("{}-{}", i + 1, j + 1);
            let y = texts(svg)
                .into_iter()
                .find(|t| t.1 == "end" && t.2 == label)
                .unwrap_or_else(|| panic!("row {label}"))
                .0;
            (0..steps)
                .map(|k| {
                    let (x0, x1) = (xs[k], xs[k + 1]);
                    let mut found = BTreeSet::new();
                    for l in &lines {
                        let inside = l.points.iter().all(|p| p.0 >= x0 && p.0 <= x1 && (p.1 - y).abs() <= 8);
                        if !inside || l.points.len() < 2 {
                            continue;
                        }
                        let flat = l.points.iter().all(|p| p.1 == l.points[0].1);
                        let (first, last) = (l.points[0].0, l.points[l.points.len() - 1].0);
                        match (l.stroke.as_str(), l.width.as_str()) {
                            ("#000000", "4") if flat && l.points[0].1 == y && first == x0 && last == x1 => {
                                found.insert(Drawn::Intact);
                            }
                            ("#005AC8", "2") if flat && (l.points[0].1 - y).abs() == 3 && first == x0 && last == x1 => {
                                found.insert(Drawn::Recovered);
                            }
                            ("#FF0000", "3") if flat && l.points[0].1 == y && first > x0 && last < x1 => {
                                found.insert(Drawn::Normal);
                            }
                            ("#960096", _) if !flat => {
                                found.insert(Drawn::Strong);
                            }
                            _ => {}
                        }
                    }
                    found
                })
                .collect()
        })
        .collect()
}

/// Checks that every cell of the edge chart of `run` draws its status and
/// nothing else; returns the statuses seen.
fn cells_match(s: &Scenario, run: &Run) -> BTreeSet<Drawn> {
    let svg = edges_chart(s, run, "edges").svg().unwrap();
    let cells = drawn(s, &svg, run.steps.len());
    let mut seen = BTreeSet::new();
    for (e, row) in cells.iter().enumerate() {
        for (k, found) in row.iter().enumerate() {
            let want = status(run, k, e);
            assert_eq!(found, &BTreeSet::from([want]), "edge {e}, step {k}");
            seen.insert(want);
        }
    }
    seen
}

#[test]
fn every_status_is_drawn_apart_even_for_one_step() {
    // Edge 1-2 alternates strong attack and no attack (which must not read
    // as a dashed line), and both edges pass through every status for
    // single steps.
    let s = unrecovered();
    let mut run = simulate(&s);
    let pattern = [
        [Drawn::Strong, Drawn::Recovered],
        [Drawn::Intact, Drawn::Normal],
        [Drawn::Strong, Drawn::Recovered],
        [Drawn::Intact, Drawn::Strong],
        [Drawn::Normal, Drawn::Intact],
        [Drawn::Recovered, Drawn::Normal],
    ];
    for (step, statuses) in run.steps.iter_mut().zip(pattern) {
        let (mut strong, mut normal, mut recovered) = (0u64, 0u64, 0u64);
        for (e, st) in statuses.iter().enumerate() {
            let bit = 1 << e;
            match st {
                Drawn::Strong => strong |= bit,
                Drawn::Normal => normal |= bit,
                Drawn::Recovered => {
                    normal |= bit;
                    recovered |= bit;
                }
                Drawn::Intact => {}
            }
        }
        (step.actions.strong, step.actions.normal, step.actions.recovered) =
            (EdgeSet::from(strong), EdgeSet::from(normal), EdgeSet::from(recovered));
    }
    let seen = cells_match(&s, &run);
    assert_eq!(seen.len(), 4, "the crafted run has every status");
    // The legend names all four, each beside its own sample.
    let svg = edges_chart(&s, &run, "edges").svg().unwrap();
    let bodies: Vec<String> = texts(&svg).into_iter().map(|t| t.2).collect();
    for needle in [
        "not attacked (black line)",
        "normally attacked and recovered (blue double line)",
        "normally attacked, not recovered (red dashes)",
        "strongly attacked (cross, no line)",
        "time step k",
    ] {
        assert!(bodies.iter().any(|b| b == needle), "no text {needle:?} in {bodies:?}");
    }
    for colour in ["#005AC8", "#FF0000", "#960096"] {
        assert!(polylines(&svg).iter().any(|l| l.stroke == colour && l.points[0].1 > 500), "legend sample {colour}");
    }
}

#[test]
fn edge_charts_of_real_runs_draw_each_step_as_the_run_says() {
    let mut seen = BTreeSet::new();
    for s in [unrecovered(), peaceful(), example("path4.toml"), example("path4-a01.toml"), example("gap.toml")] {
        seen.extend(cells_match(&s, &simulate(&s)));
    }
    assert!(seen.len() >= 3, "{seen:?}");
}

/// Decodes a PNG: its size and how many colours it uses.
fn decode(png: &[u8]) -> ((u32, u32), usize, image::RgbImage) {
    assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"), "PNG signature");
    let img = image::load_from_memory_with_format(png, image::ImageFormat::Png).unwrap().to_rgb8();
    let colours: BTreeSet<[u8; 3]> = img.pixels().map(|p| p.0).collect();
    (img.dimensions(), colours.len(), img)
}

#[test]
fn pngs_decode_and_show_text_and_lines() {
    let s = example("path4.toml");
    let run = simulate(&s);
    for chart in [rhgame_plot::states_chart(&run, "states"), edges_chart(&s, &run, "edges")] {
        let ((w, h), colours, img) = decode(&chart.png().unwrap());
        assert_eq!((w, h), chart.size());
        assert!(colours > 20, "antialiased text and lines use many colours, found {colours}");
        // The title is drawn: dark pixels in the top band.
        let dark_in_title =
            (0..w).flat_map(|x| (0..45).map(move |y| (x, y))).filter(|&(x, y)| img.get_pixel(x, y).0[0] < 100).count();
        assert!(dark_in_title > 50, "title text rendered ({dark_in_title} dark pixels)");
    }
    // Colour of the first agent's line appears.
    let ((_, _), _, img) = decode(&rhgame_plot::states_chart(&run, "states").png().unwrap());
    assert!(img.pixels().any(|p| p.0 == [31, 119, 180]));
}

#[test]
fn sizes_are_checked() {
    let s = unrecovered();
    let chart = rhgame_plot::states_chart(&simulate(&s), "t");
    assert_eq!(chart.size(), (1000, 600));
    for (w, h) in [(0, 0), (10, 600), (1000, 100_000)] {
        assert!(matches!(chart.clone().with_size(w, h).png(), Err(PlotError::Size { .. })));
        assert!(matches!(chart.clone().with_size(w, h).svg(), Err(PlotError::Size { .. })));
    }
    let ((w, h), _, _) = decode(&chart.with_size(640, 480).png().unwrap());
    assert_eq!((w, h), (640, 480));
}

/// Renders both ways and checks the output is whole. With
/// `RHGAME_PLOT_DUMP=DIR` set, also writes the PNG there to look at.
fn renders(chart: &Chart) {
    let svg = chart.svg().unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    let png = chart.png().unwrap();
    decode(&png);
    if let Some(dir) = std::env::var_os("RHGAME_PLOT_DUMP") {
        static COUNT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let n = COUNT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let dir = std::path::PathBuf::from(dir);
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join(format!("{}-{n:02}.png", std::thread::current().name().unwrap_or("chart"))), png)
            .unwrap();
    }
}

#[test]
fn degenerate_runs_do_not_panic() {
    // One step; constant states.
    let s = scenario(2, "[0.5, 0.5]", [1.0, 1.0, 1.0, 2.0], [0.0, 0.0, 1.0], 1);
    let run = simulate(&s);
    assert_eq!(run.steps.len(), 1);
    renders(&rhgame_plot::states_chart(&run, "one step"));
    renders(&edges_chart(&s, &run, "one step"));

    let base = simulate(&unrecovered());
    let with = |f: &dyn Fn(&mut Run)| {
        let mut r = base.clone();
        f(&mut r);
        r
    };
    let odd_runs = [
        with(&|r| r.trajectory.iter_mut().flatten().for_each(|x| *x = f64::NAN)),
        with(&|r| r.trajectory[2][1] = f64::NAN),
        with(&|r| {
            r.trajectory.iter_mut().enumerate().for_each(|(k, x)| x[0] = if k % 2 == 0 { 1e300 } else { -1e300 });
        }),
        with(&|r| r.trajectory.iter_mut().for_each(|x| x.fill(f64::MAX))),
        with(&|r| r.trajectory[0] = vec![f64::INFINITY, f64::NEG_INFINITY, 0.0]),
        with(&|r| r.trajectory[3].truncate(1)),
        with(&|r| r.trajectory.truncate(1)),
        with(&|r| {
            r.trajectory.clear();
            r.steps.clear();
        }),
        with(&|r| r.trajectory.iter_mut().for_each(Vec::clear)),
        with(&|r| r.steps[0].k = 1_000_000),
        with(&|r| r.steps[1].actions.strong = EdgeSet::from(u64::MAX)),
    ];
    let s = unrecovered();
    for run in &odd_runs {
        renders(&rhgame_plot::states_chart(run, ""));
        renders(&edges_chart(&s, run, ""));
    }
    // A run of another scenario (more edges than the graph has).
    renders(&edges_chart(&scenario(2, "[1.0, 0.0]", [1.0, 1.0, 1.0, 2.0], [0.0, 0.0, 1.0], 3), &base, "mismatch"));
}

/// A 3-agent path whose attacker is `strong` (its own energies, the true
/// type) or `weak` (no energy) and whose defender is `calm` or `keen` (of
/// twice the initial energy, the true type), of prior 1/2 each.
fn typed() -> Scenario {
    use rhgame::incomplete::{PlayerTypes, TypeOf};
    let mut s = scenario(3, "[1.0, 0.0, -1.0]", [1.0, 1.0, 0.5, 1.0], [1.0, 0.5, 0.5], 4);
    let (a, d) = (s.model.attacker, s.model.defender);
    let weak = rhgame::game::AttackerParams { kappa: rhgame::Energy::ZERO, rho: rhgame::Energy::ZERO, ..a };
    let keen = rhgame::game::DefenderParams { kappa: d.kappa + d.kappa, ..d };
    let of = |name: &str, params| TypeOf { name: name.to_string(), prior: 0.5, params };
    s.types.attacker = PlayerTypes { types: vec![of("strong", a), of("weak", weak)], truth: 0, declared: true };
    s.types.defender = PlayerTypes {
        types: vec![
            TypeOf { name: "calm".to_string(), prior: 0.5, params: d },
            TypeOf { name: "keen".to_string(), prior: 0.5, params: keen },
        ],
        truth: 1,
        declared: true,
    };
    s.solver = rhgame::SolverKind::Exact;
    s
}

#[test]
fn beliefs_svg_has_one_legend_entry_and_one_line_per_type() {
    let s = typed();
    let run = simulate(&s);
    assert_eq!(run.beliefs.len(), run.trajectory.len());
    let svg = rhgame_plot::beliefs_chart(&s, &run, "typed: beliefs").unwrap().svg().unwrap();
    let bodies: Vec<String> = texts(&svg).into_iter().map(|t| t.2).collect();
    for needle in ["typed: beliefs", "time step k", "belief mu_k (probability of the type)"] {
        assert!(bodies.iter().any(|b| b == needle), "no text {needle:?} in {bodies:?}");
    }
    let legend: Vec<&String> =
        bodies.iter().filter(|b| b.starts_with("attacker ") || b.starts_with("defender ")).collect();
    // The defender's two types keep the prior 1/2 each: their lines coincide, and the legend says so.
    assert_eq!(
        legend,
        ["attacker strong", "attacker weak", "defender calm", "defender keen (= defender calm, drawn over it)"]
    );
    let lines: Vec<_> = polylines(&svg).into_iter().filter(|p| p.points.len() == run.beliefs.len()).collect();
    assert_eq!(lines.len(), 4, "one polyline of K+1 points per type");
    let colours: BTreeSet<&String> = lines.iter().map(|l| &l.stroke).collect();
    assert_eq!(colours.len(), 4, "types have distinct colours");

    // Only the players that list types have lines.
    let mut one = s.clone();
    one.types.defender = rhgame::incomplete::PlayerTypes::known(one.model.defender);
    let svg = rhgame_plot::beliefs_chart(&one, &simulate(&one), "").unwrap().svg().unwrap();
    let bodies: Vec<String> = texts(&svg).into_iter().map(|t| t.2).collect();
    assert!(bodies.iter().any(|b| b == "attacker weak") && !bodies.iter().any(|b| b.starts_with("defender ")));
}

#[test]
fn no_beliefs_chart_without_types() {
    let s = peaceful();
    assert!(!s.types.declared());
    assert_eq!(rhgame_plot::beliefs_chart(&s, &simulate(&s), "none"), None);
    // A run that lacks beliefs, or some of them, still plots.
    let typed = typed();
    let run = simulate(&typed);
    renders(&rhgame_plot::beliefs_chart(&typed, &simulate(&s), "complete run").unwrap());
    let mut short = run.clone();
    short.beliefs.truncate(2);
    short.beliefs[1].attacker.clear();
    short.beliefs[0].defender = vec![f64::NAN, f64::INFINITY];
    renders(&rhgame_plot::beliefs_chart(&typed, &short, "short").unwrap());
    renders(&rhgame_plot::beliefs_chart(&typed, &run, "typed").unwrap());
}

#[test]
fn a_graph_without_edges_still_plots() {
    // Scenario files need two agents; the library's types allow one.
    let mut s = unrecovered();
    let run = simulate(&s);
    s.model.graph = rhgame::Graph::new(1, &[], &[]).unwrap();
    assert_eq!(s.model.graph.m(), 0);
    renders(&edges_chart(&s, &run, "alone"));
}

#[test]
fn many_edges_make_a_taller_edge_chart() {
    let text =
        std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/path4.toml"))
            .unwrap()
            .replace("n = 4\nkind = \"path\"\nweight = 0.2", "n = 9\nkind = \"complete\"\nweight = 0.01")
            .replace("x = [1.0, 0.75, 0.75, -1.0]", "x = [1, 2, 3, 4, 5, 6, 7, 8, 9]")
            .replace("steps = 20", "steps = 2")
            .replace("horizon = 2", "horizon = 1");
    let s = Scenario::from_toml_str(&text, "big.toml").unwrap();
    let run = simulate(&s);
    let chart = edges_chart(&s, &run, "36 edges");
    assert!(chart.size().1 > 600);
    let svg = chart.svg().unwrap();
    assert!(svg.contains("8-9"));
    renders(&chart);
}

fn sample_line_chart() -> LineChart {
    LineChart {
        title: "utility against a".into(),
        x_label: "a".into(),
        y_label: "sum r_k".into(),
        series: vec![
            Series::new("h = 1", vec![(0.0, 0.0), (0.5, 1.0), (1.0, 1.5)]),
            Series::new("h = 2", vec![(0.0, 0.0), (0.5, 2.0), (1.0, 2.5)]).dashed(),
        ],
        markers: vec![Marker::new(0.3, "critical a")],
        integer_x: false,
        y_scale: rhgame_plot::Scale::Auto,
        gradient: None,
    }
}

#[test]
fn line_chart_shows_series_markers_and_labels() {
    let svg = line_chart(&sample_line_chart()).svg().unwrap();
    let bodies: Vec<String> = texts(&svg).into_iter().map(|t| t.2).collect();
    for needle in ["utility against a", "a", "sum r_k", "h = 1", "h = 2", "critical a", "0.5"] {
        assert!(bodies.iter().any(|b| b == needle), "no text {needle:?} in {bodies:?}");
    }
    // One 3-point line in the first series' colour (a dash of the dashed
    // series can also turn at a vertex, so the colour is part of the test).
    let solid = polylines(&svg).into_iter().filter(|p| p.points.len() == 3 && p.stroke == "#1F77B4").count();
    assert_eq!(solid, 1, "the solid series");
    renders(&line_chart(&sample_line_chart()));
}

#[test]
fn line_chart_degenerate_inputs() {
    let nan = f64::NAN;
    let cases = [
        LineChart::default(),
        LineChart { series: vec![Series::new("", vec![])], ..LineChart::default() },
        LineChart { series: vec![Series::new("dot", vec![(1.0, 1.0)])], ..LineChart::default() },
        LineChart { series: vec![Series::new("flat", vec![(0.0, 3.0), (1.0, 3.0)])], ..LineChart::default() },
        LineChart {
            series: vec![Series::new("nan", vec![(nan, nan), (1.0, nan), (2.0, 1.0), (nan, 2.0)])],
            ..LineChart::default()
        },
        LineChart {
            series: vec![Series::new("huge", vec![(-f64::MAX, f64::MAX), (f64::MAX, -f64::MAX)]).dashed()],
            markers: vec![Marker::new(nan, "nowhere"), Marker::new(1e300, "far")],
            ..LineChart::default()
        },
        LineChart {
            series: (0..40).map(|i| Series::new(format!("s{i}"), vec![(0.0, f64::from(i)), (1.0, 0.0)])).collect(),
            integer_x: true,
            ..LineChart::default()
        },
    ];
    for c in &cases {
        renders(&line_chart(c));
    }
}

fn sample_heatmap() -> Heatmap {
    Heatmap {
        title: "clusters".into(),
        x_label: "rho_A".into(),
        y_label: "beta_strong".into(),
        x: vec![1.0, 2.0, 3.0],
        y: vec![0.5, 1.0],
        values: vec![vec![2.0, 3.0, 4.0], vec![1.0, f64::NAN, 2.5]],
        value_label: "groups".into(),
        value_scale: rhgame_plot::Scale::Auto,
        overlays: vec![Overlay::new("rho_A/beta_strong = |E|", vec![(0.0, 0.0), (10.0, 5.0)])],
    }
}

#[test]
fn heatmap_writes_values_axes_and_overlay_legend() {
    let svg = heatmap(&sample_heatmap()).svg().unwrap();
    let bodies: Vec<String> = texts(&svg).into_iter().map(|t| t.2).collect();
    for needle in ["clusters", "rho_A", "beta_strong", "groups", "rho_A/beta_strong = |E|", "2", "3", "4", "1", "2.5"] {
        assert!(bodies.iter().any(|b| b == needle), "no text {needle:?} in {bodies:?}");
    }
    // Five finite cells are written; the NaN cell stays blank.
    assert!(!bodies.iter().any(|b| b.eq_ignore_ascii_case("nan")));
    renders(&heatmap(&sample_heatmap()));
}

#[test]
fn heatmap_rejects_inconsistent_data_and_survives_odd_data() {
    let bad = [
        Heatmap { values: vec![vec![1.0]], ..sample_heatmap() },
        Heatmap { x: vec![1.0, 1.0, 2.0], ..sample_heatmap() },
        Heatmap { y: vec![f64::NAN, 1.0], ..sample_heatmap() },
        Heatmap { values: vec![vec![1.0, 2.0, 3.0], vec![1.0]], ..sample_heatmap() },
    ];
    for h in &bad {
        assert!(matches!(heatmap(h).svg(), Err(PlotError::Data(_))), "{h:?}");
        assert!(matches!(heatmap(h).png(), Err(PlotError::Data(_))));
    }
    let odd = [
        Heatmap::default(),
        Heatmap { x: vec![5.0], y: vec![1e300], values: vec![vec![7.0]], ..Heatmap::default() },
        Heatmap { values: vec![vec![1.0; 3]; 2], ..sample_heatmap() },
        Heatmap { values: vec![vec![f64::NAN; 3]; 2], ..sample_heatmap() },
        Heatmap {
            values: vec![vec![f64::MAX, -f64::MAX, 0.0], vec![1e-300, 1e300, f64::INFINITY]],
            ..sample_heatmap()
        },
        Heatmap {
            overlays: vec![Overlay::new("far", vec![(1e300, 1e300), (f64::NAN, 0.0), (-1e300, 5.0)])],
            ..sample_heatmap()
        },
        Heatmap {
            x: (0..200).map(f64::from).collect(),
            y: (0..100).map(f64::from).collect(),
            values: vec![(0..200).map(f64::from).collect(); 100],
            ..Heatmap::default()
        },
    ];
    for h in &odd {
        renders(&heatmap(h));
    }
}

#[test]
fn series_share_a_colour_by_palette_slot() {
    let spec = LineChart {
        series: vec![
            Series::new("path, h = 2", vec![(0.0, 0.0), (1.0, 1.0), (2.0, 3.0)]).with_color(1),
            Series::new("complete, h = 2", vec![(0.0, 0.0), (1.0, 0.5), (2.0, 1.0)]).dashed().with_color(1),
        ],
        ..LineChart::default()
    };
    let svg = line_chart(&spec).svg().unwrap();
    let strokes: Vec<String> = polylines(&svg).into_iter().filter(|p| p.width == "2").map(|p| p.stroke).collect();
    // Palette slot 1 (orange) for both lines and both legend samples, and no
    // slot 0 (blue), which the first series would take by its position.
    assert!(strokes.iter().any(|s| s == "#FF7F0E"), "{strokes:?}");
    assert!(!strokes.iter().any(|s| s == "#1F77B4"), "{strokes:?}");
    renders(&line_chart(&spec));
}

/// `(x, y, width, height)` of every `<rect>` filled with `fill`.
fn rects(svg: &str, fill: &str) -> Vec<(i32, i32, i32, i32)> {
    svg.split("<rect ")
        .skip(1)
        .map(|r| r.split_once("/>").unwrap().0)
        .filter(|attrs| attrs.contains(&format!("fill=\"{fill}\"")))
        .map(|a| {
            let n = |name: &str| attr(a, name).parse::<i32>().unwrap();
            (n("x"), n("y"), n("width"), n("height"))
        })
        .collect()
}

fn sample_bar_chart() -> BarChart {
    BarChart {
        title: "consensus by tie-break".into(),
        x_label: "tie-break of the attacker (attacker_ties)".into(),
        y_label: "fraction".into(),
        categories: vec!["paper".into(), "save".into(), "spend_at_end".into()],
        series: vec![Bars::new("h_A = 1", vec![0.25, 0.5, 1.0]), Bars::new("h_A = 2", vec![0.75, f64::NAN, 0.0])],
        y_scale: rhgame_plot::Scale::Fraction,
    }
}

#[test]
fn bar_chart_names_its_categories_and_draws_one_bar_per_value() {
    let svg = bar_chart(&sample_bar_chart()).svg().unwrap();
    let bodies: Vec<String> = texts(&svg).into_iter().map(|t| t.2).collect();
    for needle in ["consensus by tie-break", "paper", "save", "spend_at_end", "h_A = 1", "h_A = 2", "fraction"] {
        assert!(bodies.iter().any(|b| b == needle), "no text {needle:?} in {bodies:?}");
    }
    // Series 0 (blue): three bars and a legend box; the taller the value,
    // the taller the bar, all standing on one baseline.
    let blue = rects(&svg, "#1F77B4");
    assert_eq!(blue.len(), 4, "{blue:?}");
    let bars = &blue[..3];
    assert!(bars[0].3 < bars[1].3 && bars[1].3 < bars[2].3, "{bars:?}");
    let bottoms: BTreeSet<i32> = bars.iter().map(|b| b.1 + b.3).collect();
    assert_eq!(bottoms.len(), 1, "{bars:?}");
    assert!(bars[0].0 < bars[1].0 && bars[1].0 < bars[2].0, "left to right in category order");
    // Series 1 (orange): no bar for NaN; its bar in a category is right of series 0's.
    let orange = rects(&svg, "#FF7F0E");
    assert_eq!(orange.len(), 3, "two bars (one of height 0) and a legend box: {orange:?}");
    assert!(orange[0].0 > bars[0].0 && orange[0].0 < bars[1].0);
    renders(&bar_chart(&sample_bar_chart()));
}

#[test]
fn bar_chart_rejects_mismatched_series_and_survives_odd_data() {
    let bad = BarChart { series: vec![Bars::new("short", vec![1.0])], ..sample_bar_chart() };
    assert!(matches!(bar_chart(&bad).svg(), Err(PlotError::Data(_))));
    let odd = [
        BarChart::default(),
        BarChart { series: Vec::new(), ..sample_bar_chart() },
        BarChart { series: vec![Bars::new("", vec![f64::NAN; 3])], ..sample_bar_chart() },
        BarChart { series: vec![Bars::new("neg", vec![-3.0, -1e300, f64::INFINITY])], ..sample_bar_chart() },
        BarChart {
            series: (0..25).map(|i| Bars::new(format!("s{i}"), vec![f64::from(i); 3])).collect(),
            y_scale: rhgame_plot::Scale::Count,
            ..sample_bar_chart()
        },
    ];
    for c in &odd {
        renders(&bar_chart(c));
    }
}

#[test]
fn category_heatmaps_name_their_rows_and_columns() {
    let spec = Heatmap {
        x: vec![0.0, 1.0],
        y: vec![0.0, 1.0, 2.0],
        values: vec![vec![1.0, 2.0], vec![3.0, 4.0], vec![5.0, 6.0]],
        overlays: Vec::new(),
        ..sample_heatmap()
    };
    let names = |v: &[&str]| v.iter().map(ToString::to_string).collect::<Vec<_>>();
    let chart =
        category_heatmap(&spec, names(&["next", "current"]), names(&["groups_squared", "components", "connectivity"]));
    let svg = chart.svg().unwrap();
    let bodies: Vec<String> = texts(&svg).into_iter().map(|t| t.2).collect();
    for needle in ["next", "current", "groups_squared", "components", "connectivity", "6"] {
        assert!(bodies.iter().any(|b| b == needle), "no text {needle:?} in {bodies:?}");
    }
    assert!(!bodies.iter().any(|b| b == "0.5"), "no numeric ticks on a category axis: {bodies:?}");
    renders(&chart);
    // One numeric axis, one of categories.
    renders(&category_heatmap(&Heatmap { x: vec![0.5, 0.75], ..spec.clone() }, Vec::new(), names(&["a", "b", "c"])));
    // Categories must sit at 0, 1, 2, ...
    let bad = category_heatmap(&Heatmap { x: vec![0.5, 0.75], ..spec.clone() }, names(&["a", "b"]), Vec::new());
    assert!(matches!(bad.svg(), Err(PlotError::Data(_))));
    let bad = category_heatmap(&spec, names(&["only one"]), Vec::new());
    assert!(matches!(bad.png(), Err(PlotError::Data(_))));
}

#[test]
fn states_of_many_agents_have_a_colour_bar_by_agent_instead_of_a_legend() {
    let run = simulate(&example("sensor-50.toml"));
    let svg = rhgame_plot::states_chart(&run, "sensors").svg().unwrap();
    let bodies: Vec<String> = texts(&svg).into_iter().map(|t| t.2).collect();
    assert!(bodies.iter().all(|b| !b.starts_with("agent 1")), "no legend entries: {bodies:?}");
    assert!(bodies.iter().any(|b| b == "agent i") && bodies.iter().any(|b| b == "50"), "{bodies:?}");
    // One line per agent, each in a colour of its own.
    let lines: Vec<_> = polylines(&svg).into_iter().filter(|p| p.points.len() == run.trajectory.len()).collect();
    assert_eq!(lines.len(), 50);
    let colours: std::collections::BTreeSet<&str> = lines.iter().map(|p| p.stroke.as_str()).collect();
    assert_eq!(colours.len(), 50, "{colours:?}");
    // Ten agents keep their legend.
    let ten = simulate(&example("ten-graphml.toml"));
    let svg = rhgame_plot::states_chart(&ten, "ten").svg().unwrap();
    let bodies: Vec<String> = texts(&svg).into_iter().map(|t| t.2).collect();
    assert!(bodies.iter().any(|b| b == "agent 10") && !bodies.iter().any(|b| b == "agent i"), "{bodies:?}");
}
