//! The anytime search's benchmark (`rhgame bench --anytime`): how fast the
//! bounded solver's certified bracket on a game's value tightens with time
//! (the game of paper Sec. 4; docs/MODEL.md, "The bounded solver").
//!
//! For each instance its rolling game is first played with the bounded
//! solver at one candidate level (fast), to find the positions its games
//! start from. The first `games` of those games are then each solved again
//! from their position by the anytime search with `game.time_limit` =
//! `seconds` (no gap target, no node limit), while the bracket [L, U] the
//! search reports through its [`Monitor`] is read every `tick` seconds.
//! The gap (U - L) / max(1, |U|) read t seconds into a game is what a run
//! with `time_limit = t` knows at that moment; a game that ends earlier
//! (solved exactly) keeps its final bracket. The result is the "Anytime
//! search" section of `BENCHMARKS.md` (median and worst gap at the
//! checkpoints) and, optionally, a chart of the median gap against time.
//!
//! Times depend on the machine and its load, unlike node counts: the
//! section says when and where it was measured.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use rhgame::rolling::{self, RunSpec};
use rhgame::solver::bounded::Bounded;
use rhgame::solver::{Anytime, Bracket, Monitor, SolveOptions, Solver, relative_gap};
use rhgame::text::count;
use rhgame::{Model, Scenario, State};
use rhgame_plot::{LineChart, Scale, Series, line_chart};

use crate::LabError;
use crate::bench::{instances, write_section};
use crate::progress::Progress;

/// The heading of the section this benchmark writes.
pub const HEADING: &str = "## Anytime search";

/// The checkpoints of the table, in seconds into a game (those up to
/// `seconds`).
pub const CHECKPOINTS: [f64; 4] = [1.0, 5.0, 30.0, 60.0];

/// What to measure and how (the arguments of `rhgame bench --anytime`).
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// Scenario files (or names of built-in instances); at least one.
    pub instances: Vec<PathBuf>,
    /// Games per instance: the first ones of its run.
    pub games: usize,
    /// The time limit of each game, in seconds.
    pub seconds: f64,
    /// Seconds between two readings of the bracket.
    pub tick: f64,
    /// Also write the report into this file: its "Anytime search"
    /// section, other sections kept.
    pub write: Option<PathBuf>,
    /// Also draw the median gap against time into this file (`.svg` or
    /// `.png`).
    pub plot: Option<PathBuf>,
}

impl Default for Options {
    /// No instances, 3 games each, 60 s per game read every 0.25 s,
    /// nothing written.
    fn default() -> Self {
        Options { instances: Vec::new(), games: 3, seconds: 60.0, tick: 0.25, write: None, plot: None }
    }
}

/// The benchmark's result.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The "Anytime search" section, in Markdown.
    pub markdown: String,
    /// Each instance's traces.
    pub instances: Vec<Instance>,
}

/// One instance's games, as measured.
#[derive(Clone, Debug, PartialEq)]
pub struct Instance {
    /// Its name (the file's stem).
    pub name: String,
    /// Agents and edges.
    pub shape: (usize, usize),
    /// One trace per game.
    pub games: Vec<Trace>,
}

/// The bracket of one game over time.
#[derive(Clone, Debug, PartialEq)]
pub struct Trace {
    /// The step the game starts at.
    pub k: usize,
    /// The bracket read at `tick`, 2 `tick`, ... up to `seconds` (`None`:
    /// no bracket reported yet).
    pub samples: Vec<Option<(f64, f64)>>,
    /// The bracket the search returned.
    pub last: Bracket,
    /// Seconds the search took (it may pass the limit by a level's last
    /// few thousand nodes).
    pub seconds: f64,
    /// Nodes it visited.
    pub nodes: u64,
}

impl Trace {
    /// The gap known `t` seconds into the game (infinite before the first
    /// bracket).
    #[must_use]
    pub fn gap_at(&self, t: f64, tick: f64) -> f64 {
        if t >= self.seconds {
            return self.last.gap();
        }
        #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "a sample index")]
        let i = ((t / tick).round() as usize).saturating_sub(1);
        self.samples.get(i).copied().flatten().map_or(f64::INFINITY, |(l, u)| relative_gap(l, u))
    }
}

/// Runs the benchmark; with `write`, also replaces the "Anytime search"
/// section of that file; with `plot`, draws the chart.
///
/// # Errors
/// [`LabError`]: no instance, an instance that is not a valid scenario or
/// that the bounded solver cannot bracket (before any runs), bad
/// settings, a run over its budget, a file that cannot be written,
/// [`LabError::Stopped`].
pub fn bench(options: &Options, progress: &dyn Progress) -> Result<Report, LabError> {
    if options.instances.is_empty() {
        return Err(LabError::Input("bench --anytime: name at least one scenario file".to_string()));
    }
    if !(options.seconds.is_finite() && options.seconds > 0.0) {
        return Err(LabError::Input(format!("bench --anytime: --seconds must be positive, got {}", options.seconds)));
    }
    if !(options.tick.is_finite() && options.tick > 0.0 && options.tick <= options.seconds) {
        return Err(LabError::Input("bench --anytime: the tick must be positive and at most --seconds".to_string()));
    }
    if options.games == 0 {
        return Err(LabError::Input("bench --anytime: --games must be at least 1".to_string()));
    }
    let scenarios = instances(&options.instances)?;
    for (name, scenario) in &scenarios {
        if !scenario.model.is_zero_sum() || !RunSpec::from(scenario).timing.is_uniform() {
            return Err(LabError::Input(format!(
                "{name}: the anytime search brackets zero-sum games with uniform horizons only"
            )));
        }
    }
    let started = Instant::now();
    let total = scenarios.iter().map(|(_, s)| games_of(s, options.games) as u64).sum();
    let bar = progress.bar(total, "games");
    let mut measured = Vec::new();
    for (name, scenario) in scenarios {
        if progress.stopped() {
            return Err(LabError::Stopped);
        }
        bar.set_prefix(&format!("{name}: "));
        bar.note(&format!("bench --anytime: {name}"));
        let positions = positions(&scenario, options.games)?;
        let mut games = Vec::new();
        for (k, model, root) in positions {
            games.push(trace(&scenario, &model, &root, k, options)?);
            bar.inc(1);
        }
        let model = &scenario.model;
        measured.push(Instance { name, shape: (model.graph.n(), model.graph.m()), games });
    }
    bar.finish();
    let markdown = render(&measured, options, started.elapsed().as_secs_f64());
    if let Some(file) = &options.write {
        write_section(file, HEADING, &markdown)?;
    }
    if let Some(file) = &options.plot {
        write_plot(file, &measured, options)?;
    }
    Ok(Report { markdown, instances: measured })
}

/// Games of `scenario`'s run that are measured: at most `games`.
fn games_of(scenario: &Scenario, games: usize) -> usize {
    scenario.steps.div_ceil(scenario.period).min(games)
}

/// The first `games` games of `scenario`'s run with the bounded solver at
/// one candidate level: (start step, game, root).
fn positions(scenario: &Scenario, games: usize) -> Result<Vec<(usize, Model, State)>, LabError> {
    let steps = scenario.steps.min(games * scenario.period);
    let mut spec = RunSpec::from(scenario);
    spec.steps = steps;
    spec.anytime = Anytime::default();
    let run = rolling::simulate(spec, &Bounded, &mut [])?;
    Ok(run
        .games
        .iter()
        .filter_map(|g| {
            let root = run.position(g.start)?;
            Some((g.start, rolling::game_model(&scenario.model, g.start, scenario.steps).into_owned(), root))
        })
        .collect())
}

/// One game solved by the anytime search, its bracket read every tick.
fn trace(scenario: &Scenario, model: &Model, root: &State, k: usize, options: &Options) -> Result<Trace, LabError> {
    let monitor = Monitor::new();
    let done = AtomicBool::new(false);
    let solve_options = SolveOptions {
        max_nodes: scenario.max_nodes,
        max_memory: scenario.max_memory,
        monitor: Some(&monitor),
        candidates: scenario.candidates,
        anytime: Anytime { time_limit: Some(options.seconds), ..Anytime::default() },
        ..SolveOptions::new(scenario.period)
    };
    let tick = Duration::from_secs_f64(options.tick);
    #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "a sample count")]
    let readings = (options.seconds / options.tick).round() as usize;
    let (result, samples, seconds) = std::thread::scope(|scope| {
        let start = Instant::now();
        let solver = scope.spawn(|| {
            let result = Bounded.solve(model, root, solve_options);
            done.store(true, Ordering::Release);
            result
        });
        let mut samples = Vec::with_capacity(readings);
        for i in 1..=readings {
            let at = start + tick * u32::try_from(i).unwrap_or(u32::MAX);
            while !done.load(Ordering::Acquire) && Instant::now() < at {
                std::thread::sleep((at - Instant::now().min(at)).min(Duration::from_millis(5)));
            }
            if done.load(Ordering::Acquire) {
                break;
            }
            samples.push(monitor.bracket());
        }
        let result = solver.join();
        (result, samples, start.elapsed().as_secs_f64())
    });
    let solution =
        result.map_err(|_| LabError::Failed(format!("the anytime search of the game at step {k} failed")))?;
    let solution = solution.map_err(|error| LabError::Failed(format!("the game at step {k}: {error}")))?;
    let last = solution.bracket.ok_or_else(|| LabError::Failed(format!("the game at step {k} reported no bracket")))?;
    Ok(Trace { k, samples, last, seconds, nodes: solution.nodes })
}

/// The median of `values` (the upper one of an even count), infinite when
/// empty.
fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    values.get(values.len() / 2).copied().unwrap_or(f64::INFINITY)
}

fn percent(gap: f64) -> String {
    if gap.is_finite() { format!("{:.1}%", 100.0 * gap) } else { "no bound yet".to_string() }
}

fn render(measured: &[Instance], options: &Options, seconds: f64) -> String {
    let checkpoints: Vec<f64> = CHECKPOINTS.iter().copied().filter(|&t| t <= options.seconds).collect();
    let mut s = String::new();
    let _ = writeln!(s, "{HEADING}\n");
    let _ = writeln!(
        s,
        "Generated by `cargo run --release -- bench --anytime --games {} --seconds {} FILE... --write BENCHMARKS.md \
         --plot docs/anytime-gap.svg`: for each scenario, its first {} solved again from their positions by \
         the anytime search (`game.time_limit = {}`, no gap target), the bracket [L, U] read every {} s. The gap \
         (U - L) / max(1, |U|) at t seconds is what a run with `time_limit = t` knows at that moment; a game \
         solved exactly before t keeps its final bracket. Median and worst over the games; times are wall \
         seconds on every core.\n",
        options.games,
        options.seconds,
        count(options.games, "game"),
        options.seconds,
        options.tick,
    );
    let mut header = "| instance | agents / edges | games |".to_string();
    let mut rule = "|---|---|---|".to_string();
    for t in &checkpoints {
        let _ = write!(header, " median gap at {t} s |");
        rule.push_str("---|");
    }
    header.push_str(" worst gap at the end | solved exactly | longest game s |");
    rule.push_str("---|---|---|");
    let _ = writeln!(s, "{header}\n{rule}");
    for instance in measured {
        let _ =
            write!(s, "| {} | {} / {} | {} |", instance.name, instance.shape.0, instance.shape.1, instance.games.len());
        for &t in &checkpoints {
            let mut gaps: Vec<f64> = instance.games.iter().map(|g| g.gap_at(t, options.tick)).collect();
            let _ = write!(s, " {} |", percent(median(&mut gaps)));
        }
        let worst = instance.games.iter().map(|g| g.last.gap()).fold(0.0, f64::max);
        let exact = instance.games.iter().filter(|g| g.last.stopped_by == Some(rhgame::solver::Stop::Exact)).count();
        let longest = instance.games.iter().map(|g| g.seconds).fold(0.0, f64::max);
        let _ = writeln!(s, " {} | {exact} of {} | {longest:.1} |", percent(worst), instance.games.len());
    }
    let cores = std::thread::available_parallelism().map_or(1, std::num::NonZero::get);
    let took =
        format!("{cores} {}; the whole run took {:.1} min.", if cores == 1 { "core" } else { "cores" }, seconds / 60.0);
    match &options.plot {
        Some(plot) => {
            // The chart's path as the Markdown file sees it.
            let base = options.write.as_deref().and_then(Path::parent).filter(|p| !p.as_os_str().is_empty());
            let shown = base.and_then(|base| plot.strip_prefix(base).ok()).unwrap_or(plot).display().to_string();
            let _ = writeln!(
                s,
                "\n![Median gap against time]({shown})\n\n`{shown}`: the median over the {} of each network of \
                 the gap known t seconds into a game (no line before a game's first bracket). {took}",
                count(options.games, "game")
            );
        }
        None => {
            let _ = writeln!(s, "\n{took}");
        }
    }
    s.push('\n');
    s
}

/// The median gap of each instance against time.
fn write_plot(file: &Path, measured: &[Instance], options: &Options) -> Result<(), LabError> {
    #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "a sample count")]
    let readings = (options.seconds / options.tick).round() as usize;
    let series = measured
        .iter()
        .map(|instance| {
            #[expect(clippy::cast_precision_loss, reason = "a reading's time")]
            let points = (1..=readings)
                .map(|i| {
                    let t = i as f64 * options.tick;
                    let mut gaps: Vec<f64> = instance.games.iter().map(|g| g.gap_at(t, options.tick)).collect();
                    let gap = median(&mut gaps);
                    (t, if gap.is_finite() { gap } else { f64::NAN })
                })
                .collect();
            Series::new(format!("{} ({} edges)", instance.name, instance.shape.1), points)
        })
        .collect();
    let chart = line_chart(&LineChart {
        title: "Anytime search: the bracket's gap against time".to_string(),
        x_label: "seconds into the game".to_string(),
        y_label: "median gap (U - L) / max(1, |U|)".to_string(),
        series,
        y_scale: Scale::Fraction,
        ..LineChart::default()
    });
    let format = file.extension().and_then(|e| rhgame_plot::Format::from_extension(&e.to_string_lossy()));
    let bytes = chart.render(format.unwrap_or(rhgame_plot::Format::Svg), rhgame_plot::SVG_DPI)?;
    std::fs::write(file, bytes).map_err(|e| LabError::io(format!("cannot write {}", file.display()), e))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bracket(lower: f64, upper: f64) -> Bracket {
        Bracket { lower, upper, stopped_by: None, levels: 1, first_over: false }
    }

    #[test]
    fn the_gap_at_a_time_is_the_last_reading_before_it_or_the_final_one() {
        let trace = Trace {
            k: 0,
            samples: vec![None, Some((1.0, 2.0)), Some((1.5, 2.0))],
            last: bracket(2.0, 2.0),
            seconds: 0.8,
            nodes: 10,
        };
        assert!(trace.gap_at(0.25, 0.25).is_infinite());
        assert!((trace.gap_at(0.5, 0.25) - 0.5).abs() < 1e-12);
        assert!((trace.gap_at(0.75, 0.25) - 0.25).abs() < 1e-12);
        assert!(trace.gap_at(1.0, 0.25).abs() < 1e-12);
    }

    #[test]
    fn bad_settings_are_refused_before_any_run() {
        let quiet = crate::progress::Quiet;
        let err = bench(&Options::default(), &quiet).unwrap_err();
        assert!(err.is_input() && err.to_string().contains("at least one scenario"), "{err}");
        let named = Options { instances: vec![PathBuf::from("k5")], seconds: 0.0, ..Options::default() };
        assert!(bench(&named, &quiet).unwrap_err().to_string().contains("--seconds"));
        let named = Options { instances: vec![PathBuf::from("k5")], games: 0, ..Options::default() };
        assert!(bench(&named, &quiet).unwrap_err().to_string().contains("--games"));
    }

    #[test]
    fn measures_a_small_instance_and_writes_its_section() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("BENCHMARKS.md");
        std::fs::write(&file, "# Benchmarks\n\n## Sweep throughput\nkeep\n").unwrap();
        let plot = dir.path().join("gap.svg");
        let options = Options {
            instances: vec![PathBuf::from("k5")],
            games: 2,
            seconds: 1.0,
            tick: 0.5,
            write: Some(file.clone()),
            plot: Some(plot.clone()),
        };
        let report = bench(&options, &crate::progress::Quiet).unwrap();
        let k5 = &report.instances[0];
        assert_eq!(k5.games.len(), 2);
        for game in &k5.games {
            assert!(game.last.lower <= game.last.upper);
            assert!(game.gap_at(1.0, 0.5).is_finite());
        }
        let text = std::fs::read_to_string(&file).unwrap();
        assert!(text.contains("keep") && text.contains("| k5 | 5 / 10 | 2 |"), "{text}");
        // The chart is referred to beside the Markdown file, by its name.
        assert!(text.contains("![Median gap against time](gap.svg)"), "{text}");
        assert!(std::fs::read_to_string(&plot).unwrap().contains("k5 (10 edges)"));
    }
}
