//! Renders one chart of each kind into a directory, to look at:
//! `cargo run -p rhgame-plot --example gallery -- OUT_DIR`.
//!
//! The states and edge charts come from `examples/path4.toml`; the line
//! chart, the bar chart and the heatmap use made-up sweep data with a
//! marker and an overlay line.

use std::path::PathBuf;

use rhgame::{Scenario, rolling};
use rhgame_plot::{BarChart, Bars, Chart, Heatmap, LineChart, Marker, Overlay, Series};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "gallery".to_string()));
    std::fs::create_dir_all(&out)?;
    let example = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/path4.toml");
    let scenario = Scenario::load(&example)?;
    let run = rolling::simulate(&scenario, scenario.solver.build().as_ref(), &mut [])?;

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

    let charts: [(&str, Chart); 5] = [
        ("states", rhgame_plot::states_chart(&run, "path4: agent states")),
        ("edges", rhgame_plot::edges_chart(&scenario, &run, "path4: edges of G^D_k")),
        ("line", rhgame_plot::line_chart(&line)),
        ("bars", rhgame_plot::bar_chart(&bars)),
        ("heatmap", rhgame_plot::heatmap(&map)),
    ];
    for (name, chart) in charts {
        std::fs::write(out.join(format!("{name}.svg")), chart.svg()?)?;
        std::fs::write(out.join(format!("{name}.png")), chart.png()?)?;
    }
    println!("wrote {}/{{states,edges,line,bars,heatmap}}.{{svg,png}}", out.display());
    Ok(())
}
