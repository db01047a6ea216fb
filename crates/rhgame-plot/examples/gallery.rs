//! Renders one chart of each kind into a directory, as SVG, PNG (at 144
//! dpi) and PDF, with an index `README.md`, to look at:
//! `cargo run --release -p rhgame-plot --example gallery -- docs/figures/gallery`.
//!
//! The states, edge and network charts come from `examples/path4.toml`,
//! the states of many agents from `examples/sensor-50.toml`, the beliefs
//! from `examples/private-types.toml`; the line chart, the bar chart and
//! the heatmap use made-up sweep data with a marker and an overlay line.

use std::fmt::Write as _;
use std::path::PathBuf;

use rhgame::{Scenario, rolling};
use rhgame_plot::{BarChart, Bars, Chart, Heatmap, LineChart, Marker, Overlay, RunChart, Series};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "gallery".to_string()));
    std::fs::create_dir_all(&out)?;
    let examples = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let load = |name: &str| -> Result<(Scenario, rolling::Run), Box<dyn std::error::Error>> {
        let scenario = Scenario::load(&examples.join(name))?;
        let run = rolling::simulate(&scenario, scenario.solver.build().as_ref(), &mut [])?;
        Ok((scenario, run))
    };
    let (scenario, run) = load("path4.toml")?;
    let (sensors, sensors_run) = load("sensor-50.toml")?;
    let (typed, typed_run) = load("private-types.toml")?;
    let title = |chart, scenario: &Scenario| rhgame_plot::run_title(chart, scenario, None);

    let (line, map, bars) = made_up();
    let beliefs = rhgame_plot::beliefs_chart(&typed, &typed_run, &title(RunChart::Beliefs, &typed))
        .ok_or("examples/private-types.toml lists no types")?;
    let steps = rhgame_plot::default_network_steps(scenario.steps);
    let charts: [(&str, &str, Chart); 9] = [
        ("states", "agent states, path4", rhgame_plot::states_chart(&run, &title(RunChart::States, &scenario))),
        (
            "states-50",
            "agent states of 50 agents (colour bar by agent), sensor-50",
            rhgame_plot::states_chart(&sensors_run, &title(RunChart::States, &sensors)),
        ),
        (
            "edges",
            "edge status over k, path4",
            rhgame_plot::edges_chart(&scenario, &run, &title(RunChart::Edges, &scenario)),
        ),
        (
            "network",
            "the network at three steps, path4",
            rhgame_plot::network_chart(&scenario, &run, &steps, &title(RunChart::Network, &scenario)),
        ),
        ("beliefs", "public beliefs about the types, private-types", beliefs),
        ("line", "a sweep's line chart with a marker (made-up data)", rhgame_plot::line_chart(&line)),
        ("bars", "a bar chart over named options (made-up data)", rhgame_plot::bar_chart(&bars)),
        ("heatmap", "a heatmap with an overlay line (made-up data)", rhgame_plot::heatmap(&map)),
        (
            "edges-sensors",
            "edge status of the edges ever attacked, sensor-50",
            rhgame_plot::edges_chart_of(&sensors, &sensors_run, &title(RunChart::Edges, &sensors), true),
        ),
    ];
    let mut index = String::from(
        "# Chart gallery\n\nOne chart of each kind that rhgame draws, as SVG, PNG (144 dpi) and PDF. Regenerate \
         with\n\n```sh\ncargo run --release -p rhgame-plot --example gallery -- docs/figures/gallery\n```\n\n",
    );
    for (name, what, chart) in charts {
        std::fs::write(out.join(format!("{name}.svg")), chart.svg()?)?;
        std::fs::write(out.join(format!("{name}.png")), chart.png_at(144.0)?)?;
        std::fs::write(out.join(format!("{name}.pdf")), chart.pdf()?)?;
        let _ = write!(index, "## {name}\n\n{what}: [SVG]({name}.svg), [PDF]({name}.pdf)\n\n![{what}]({name}.png)\n\n");
    }
    std::fs::write(out.join("README.md"), index)?;
    println!("wrote {}/README.md and each chart's .svg, .png and .pdf", out.display());
    Ok(())
}

/// The made-up sweep data of the line chart, the heatmap and the bar chart.
fn made_up() -> (LineChart, Heatmap, BarChart) {
    let utility = |a: f64, h: f64| (1.0 - (-h * a).exp()) * 10.0 / (1.0 + a);
    let line = LineChart {
        title: "Total applied utility against a".to_string(),
        x_label: rhgame_plot::label("game.a").text,
        y_label: rhgame_plot::label("total_applied_utility").text,
        series: (1..=3)
            .map(|h| {
                let h = f64::from(h);
                Series::new(
                    format!("path, h = {h}"),
                    (0..=20).map(|i| f64::from(i) / 20.0).map(|a| (a, utility(a, h))).collect(),
                )
            })
            .chain(std::iter::once(
                Series::new(
                    "complete, h = 2",
                    (0..=20).map(|i| f64::from(i) / 20.0).map(|a| (a, 0.6 * utility(a, 2.0))).collect(),
                )
                .dashed(),
            ))
            .collect(),
        markers: vec![Marker::new(0.35, "critical a")],
        integer_x: false,
        y_scale: rhgame_plot::Scale::Auto,
        gradient: None,
    };

    let rho: Vec<f64> = (1..=8).map(|i| f64::from(i) * 0.5).collect();
    let beta: Vec<f64> = (1..=6).map(|i| f64::from(i) * 0.5).collect();
    let map = Heatmap {
        title: "Clusters at k = K".to_string(),
        x_label: rhgame_plot::label("attacker.rho").text,
        y_label: rhgame_plot::label("attacker.beta_strong").text,
        values: beta.iter().map(|&b| rho.iter().map(|&r| (r / b).floor().min(3.0) + 1.0).collect()).collect(),
        x: rho,
        y: beta,
        value_label: rhgame_plot::label("clusters").text,
        value_scale: rhgame_plot::label("clusters").scale,
        overlays: vec![Overlay::new("rho_A / beta_strong = |E| (lem3.5)", vec![(0.0, 0.0), (4.5, 1.5)])],
    };

    let bars = BarChart {
        title: "Consensus by the attacker's tie-break".to_string(),
        x_label: rhgame_plot::label("model.attacker_ties").text,
        y_label: rhgame_plot::label("consensus").text,
        categories: ["paper", "save", "spend", "spend_at_end"].map(String::from).to_vec(),
        series: vec![
            Bars::new("h_A = 1", vec![0.6, 0.7, 0.35, 0.55]),
            Bars::new("h_A = 2", vec![0.45, 0.5, 0.2, 0.4]),
            Bars::new("h_A = 3", vec![0.3, 0.4, 0.1, 0.25]),
        ],
        y_scale: rhgame_plot::label("consensus").scale,
    };

    (line, map, bars)
}
