//! rhgame-plot: charts of rolling-horizon runs, kept out of the core library.
//!
//! Two charts follow the paper's Sec. 8.1 figures: [`states_chart`], the
//! agent states x_i\[k\] over k = 0..K (Figs. 1 and 3), and [`edges_chart`],
//! the status of every edge of G^D_k over k (Figs. 2 and 4, with a colour
//! and a shape per status: thick black = not attacked, blue double line =
//! recovered, red dashes = normally attacked and not recovered, a purple
//! cross and no line = strongly attacked). A scenario with private types
//! adds [`beliefs_chart`], the public belief about each type over k.
//! [`network_chart`] draws the network itself at chosen steps, one panel
//! per step: the agents where [`layout`] puts them (the graph's own
//! coordinates, else a deterministic force-directed layout) coloured by
//! their state, the edges in the statuses of the edge chart. Two
//! generic charts serve parameter sweeps and paper reproductions:
//! [`line_chart`] (named series
//! with distinct colours, markers and dashes; vertical markers),
//! [`bar_chart`] (a value per category and series, for axes of named
//! options such as a reading of the model) and [`heatmap`] (a value per
//! cell, a colour scale, overlay lines). [`label`]
//! turns scenario keys and result columns into axis words and says what
//! kind of range their axis needs.
//!
//! [`report_html`] writes the interactive HTML report of one run (a
//! self-contained page: the network at a step chosen with a slider, linked
//! plots of the states, energies, game values and beliefs, the run's
//! text), from the [`ReportData`] of a run or of its directory's files;
//! [`sweep_report_html`] the report of a parameter sweep (its aggregate as
//! a line or heatmap chosen with selectors, values on hover, links to the
//! reports of chosen cases), from its [`SweepReportData`].
//!
//! Every chart is a [`Chart`] value that renders in memory: plotters draws
//! it as SVG text, whose labels are then typeset ([`typeset`]: x_i\[k\]
//! with a subscript, G^D_k, Greek rho_A and beta, sums); resvg rasterises
//! that SVG to a PNG at any resolution and svg2pdf converts it to a vector
//! PDF. Nothing here touches the file system. Text is set in the embedded
//! DejaVu Sans, so PNGs and PDFs read the same on a machine without fonts. Any input renders or returns a [`PlotError`]: NaN or
//! huge values, constant series, one step, no agents or no edges never
//! panic.
//!
//! ```
//! use rhgame::{Scenario, rolling};
//! let text = r#"
//! [graph]
//! n = 3
//! kind = "path"
//! weight = 0.2
//! [initial]
//! x = [1.0, 0.0, -1.0]
//! [attacker]
//! kappa = 1.0
//! rho = 1.0
//! beta = 0.5
//! beta_strong = 1.0
//! [defender]
//! kappa = 1.0
//! rho = 0.5
//! beta = 1.0
//! [game]
//! a = 1.0
//! b = 0.0
//! horizon = 2
//! steps = 5
//! "#;
//! let scenario = Scenario::from_toml_str(text, "example.toml").unwrap();
//! let run = rolling::simulate(&scenario, scenario.solver.build().as_ref(), &mut []).unwrap();
//! let svg = rhgame_plot::states_chart(&run, "3-agent path").svg().unwrap();
//! assert!(svg.contains("agent 1"));
//! let png = rhgame_plot::edges_chart(&scenario, &run, "edges").png().unwrap();
//! assert!(png.starts_with(b"\x89PNG"));
//! ```

mod bar;
mod chart;
mod color;
mod edges;
mod error;
mod heatmap;
mod labels;
mod layout;
mod line;
mod network;
mod report;
mod run;
mod style;
pub mod typeset;

pub use bar::{BarChart, Bars};
pub use chart::{
    Chart, DEFAULT_SIZE, Format, MAX_DPI, MAX_PIXELS, MAX_SIDE, MIN_DPI, MIN_SIDE, SVG_DPI, bar_chart,
    category_heatmap, heatmap, line_chart,
};
pub use color::{CLUSTER_TINTS, MISSING_COLOR, VIRIDIS, agent_color, agent_rgb, viridis_rgb};
pub use error::PlotError;
pub use heatmap::{Heatmap, Overlay};
pub use labels::{Label, Scale, label};
pub use layout::{Layout, layout};
pub use line::{LineChart, Marker, Series};
pub use network::MAX_NETWORK_PANELS;
pub use report::{
    BeliefSeries, CaseLink, FileText, GameValue, ReportData, ReportError, RunFiles, StepData, SweepColumn, SweepPoint,
    SweepReportData, read_summary, report_html, sweep_report_html,
};
pub use run::{
    ATTACKED_ONLY_ABOVE, MAX_LEGEND_AGENTS, RunChart, beliefs_chart, default_network_steps, edges_chart,
    edges_chart_of, network_chart, run_caption, run_title, states_chart,
};
