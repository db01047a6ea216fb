//! `rhgame run`: one scenario, one rolling-horizon run, its result files and
//! plots.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use rhgame::format::files;
use rhgame::report::{self, Summary};
use rhgame::rolling::{GameRecord, Observer, Run};
use rhgame::solver::Monitor;
use rhgame::{Scenario, SolverKind, rolling};
use rhgame_plot::RunChart;

use crate::picture::Pictures;
use crate::progress::{self, ProgressBar};
use crate::stdout::{out, outln};
use rhgame_lab::output::Output;

/// Arguments of `rhgame run`.
#[derive(Debug, Args)]
#[expect(clippy::struct_excessive_bools, reason = "independent on/off flags of the command line")]
pub struct RunArgs {
    /// The scenario file (TOML).
    scenario: PathBuf,
    /// Directory for steps.csv, trajectory.csv, summary.json, states.svg,
    /// edges.svg, network.svg and, with private types, beliefs.svg.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Print summary.json on stdout instead of the text summary.
    #[arg(long)]
    json: bool,
    /// Override the scenario's solver.
    #[arg(long, value_name = rhgame::solver::NAMES)]
    solver: Option<SolverKind>,
    /// Threads for the search (default: all cores). Results do not depend on it.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
    threads: Option<u16>,
    /// Also write the plots as states.png, edges.png and network.png (and
    /// beliefs.png).
    #[arg(long)]
    png: bool,
    #[command(flatten)]
    pictures: crate::picture::PictureArgs,
    /// The caption of the plots' titles, after what each shows (default:
    /// the run's size and clock, "4 agents, 3 edges, h = 2, T = 1, K = 20").
    #[arg(long, value_name = "TEXT")]
    title: Option<String>,
    /// The steps k network.svg draws the network at, e.g. 0,10,19, each
    /// from 0 to K-1 (default: the first, middle and last step).
    #[arg(long, value_name = "K,K,...", value_parser = crate::input::parse_steps)]
    network_steps: Option<crate::input::StepList>,
    /// edges.svg draws only the edges ever attacked (the default above 40
    /// edges).
    #[arg(long, conflicts_with = "all_edges")]
    attacked_only: bool,
    /// edges.svg draws every edge, attacked or not (the default up to 40
    /// edges).
    #[arg(long)]
    all_edges: bool,
    /// Override the scenario's node budget per game (game.max_nodes).
    #[arg(long, value_name = "N", value_parser = crate::input::parse_budget)]
    max_nodes: Option<u64>,
    /// Override the scenario's memory budget (game.max_memory), e.g. 4GiB or 2GB.
    #[arg(long, value_name = "SIZE", value_parser = crate::input::parse_memory)]
    max_memory: Option<u64>,
    /// Override the scenario's gap target of the bounded solver's anytime
    /// search (game.gap, 0 <= gap < 1).
    #[arg(long, value_name = "GAP", value_parser = crate::input::parse_gap)]
    gap: Option<f64>,
    /// Override the scenario's seconds per game of the bounded solver's
    /// anytime search (game.time_limit, > 0).
    #[arg(long, value_name = "SECONDS", value_parser = crate::input::parse_time_limit)]
    time_limit: Option<f64>,
    /// Override the scenario's nodes per game of the bounded solver's
    /// anytime search (game.node_limit, >= 1; the same result on every
    /// machine).
    #[arg(long, value_name = "N", value_parser = crate::input::parse_node_limit)]
    node_limit: Option<u64>,
    /// No progress bar on stderr.
    #[arg(long)]
    quiet: bool,
    /// Also write report.html, the run's interactive HTML report (as
    /// `rhgame report DIR` writes it).
    #[arg(long)]
    report: bool,
}

/// Advances a progress bar by one per game solved, and tells the solver's
/// warnings on stderr (the scenario file named) as they come.
struct GameCounter<'b>(&'b ProgressBar, &'b str);

impl Observer for GameCounter<'_> {
    fn on_game(&mut self, _game: &GameRecord) {
        self.0.inc(1);
    }

    /// A long search ahead: said at once, before the wait.
    fn on_warning(&mut self, warning: &str) {
        self.0.suspend(|| eprintln!("rhgame: warning: {}: {warning}", self.1));
    }
}

/// How the files of a run are named and drawn: what `rhgame run` writes
/// into its output directory, and `rhgame sweep --case-reports` into the
/// directory of each case.
pub struct RunOutput<'a> {
    /// The scenario file as given, as summary.json names it.
    pub file: &'a str,
    /// The caption of the plots' titles (`None`: the run's size and clock).
    pub caption: Option<&'a str>,
    /// The steps network.svg draws.
    pub network_steps: &'a [usize],
    /// Also the PNG pictures.
    pub png: bool,
    /// The pictures' size, resolution and PDFs.
    pub pictures: Pictures,
    /// edges.svg with a row only for the edges ever attacked (`None`: so
    /// above [`rhgame_plot::ATTACKED_ONLY_ABOVE`] edges).
    pub attacked_only: Option<bool>,
}

impl RunOutput<'_> {
    /// Adds the files of `run`, a run of `scenario`, to `out` and returns
    /// its summary; with `report` (the scenario file's text), report.html
    /// too.
    ///
    /// # Errors
    /// A chart cannot be drawn, or a file rendered.
    pub fn render(&self, out: &mut Output, scenario: &Scenario, run: &Run, report: Option<&str>) -> Result<Summary> {
        let file = self.file;
        let summary = Summary::new(file, scenario, run);
        let mut steps = Vec::new();
        report::write_steps_csv(&mut steps, scenario, run)?;
        let mut trajectory = Vec::new();
        report::write_trajectory_csv(&mut trajectory, run)?;
        out.add(files::STEPS, steps);
        out.add(files::TRAJECTORY, trajectory);
        out.add(files::SUMMARY, summary.to_json().into_bytes());
        let title = |chart| rhgame_plot::run_title(chart, scenario, self.caption);
        let attacked_only = self.attacked_only.unwrap_or(scenario.model.graph.m() > rhgame_plot::ATTACKED_ONLY_ABOVE);
        let mut charts = vec![
            ("states", rhgame_plot::states_chart(run, &title(RunChart::States))),
            ("edges", rhgame_plot::edges_chart_of(scenario, run, &title(RunChart::Edges), attacked_only)),
            ("network", rhgame_plot::network_chart(scenario, run, self.network_steps, &title(RunChart::Network))),
        ];
        if let Some(beliefs) = rhgame_plot::beliefs_chart(scenario, run, &title(RunChart::Beliefs)) {
            charts.push(("beliefs", beliefs));
        }
        for format in self.pictures.formats(self.png) {
            for (name, chart) in &charts {
                let chart = self.pictures.sized(chart.clone());
                out.add(&format!("{name}.{}", format.extension()), self.pictures.render(&chart, format)?);
            }
        }
        if let Some(text) = report {
            out.add(crate::report::REPORT, crate::report::of_run(file, text, scenario, run));
        }
        Ok(summary)
    }
}

/// Runs the scenario and writes its results.
pub fn run(args: &RunArgs) -> Result<()> {
    let file = args.scenario.display().to_string();
    let mut scenario = Scenario::load(&args.scenario)?;
    if let Some(kind) = args.solver {
        scenario.solver = kind;
    }
    if let Some(n) = args.max_nodes {
        scenario.max_nodes = n;
    }
    if let Some(bytes) = args.max_memory {
        scenario.max_memory = bytes;
    }
    if args.gap.is_some() {
        scenario.anytime.gap = args.gap;
    }
    if args.time_limit.is_some() {
        scenario.anytime.time_limit = args.time_limit;
    }
    if args.node_limit.is_some() {
        scenario.anytime.node_limit = args.node_limit;
    }
    scenario.check_settings(&file)?;
    let network_steps = crate::input::check_steps(args.network_steps.as_ref().map(|s| s.0.as_slice()), scenario.steps)?;
    for w in &scenario.warnings {
        eprintln!("rhgame: warning: {file}: {w}");
    }
    let solver = scenario.solver.build();
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(n) = args.threads {
        pool = pool.num_threads(usize::from(n));
    }
    let pool = pool.build().context("cannot start the search threads")?;
    let monitor = Monitor::new();
    let games = scenario.steps.div_ceil(scenario.period) as u64;
    let run = progress::with_node_rate(games, "games", args.quiet, &monitor, |bar| {
        pool.install(|| {
            rolling::simulate_monitored(&scenario, solver.as_ref(), &mut [&mut GameCounter(bar, &file)], Some(&monitor))
        })
    })
    .with_context(|| file.clone())?;
    let report_text = if args.report { Some(crate::report::scenario_text(&args.scenario)?) } else { None };
    let attacked_only = if args.attacked_only {
        Some(true)
    } else if args.all_edges {
        Some(false)
    } else {
        None
    };
    if args.pictures.dpi_given() && !args.png {
        return Err(
            crate::input::InputError("`--dpi` sets the resolution of the PNGs: give `--png` too".to_string()).into()
        );
    }
    let files = RunOutput {
        file: &file,
        caption: args.title.as_deref(),
        network_steps: &network_steps,
        png: args.png,
        pictures: args.pictures.pictures(),
        attacked_only,
    };
    let mut out = Output::default();
    let summary = files.render(&mut out, &scenario, &run, report_text.as_deref())?;
    let json = summary.to_json();
    let written = out.commit(&args.out)?;
    if args.json {
        out!("{json}")?;
    } else {
        out!("{}", summary.human(&scenario))?;
        let names: Vec<_> = written.iter().filter_map(|p| p.file_name()).map(|n| n.to_string_lossy()).collect();
        outln!("  wrote {}/{{{}}}", args.out.display(), names.join(", "))?;
    }
    Ok(())
}
