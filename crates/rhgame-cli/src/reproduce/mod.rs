//! `rhgame reproduce`: every experiment of the paper's Secs. 5 and 8, its
//! data as CSV and its figures as SVG and PNG, and a report comparing what
//! rhgame shows with what the paper says (`REPRODUCTION.md`).
//!
//! Each experiment is a module: it loads its sweep files from
//! `examples/paper/` (every parameter, given by the paper or chosen, is in
//! those files with a comment saying which), runs their cases on the sweep
//! engine ([`rhgame::Sweep::map_runs`]: the engine's case generation,
//! seeding and parallel execution) and reduces each run to what its tables
//! and figures need. Every value is computed in case order, so the CSV and
//! SVG files are the same bytes on any number of threads. The verdicts in
//! the report are computed from the data, never written by hand.
//!
//! `gap`, `horizon` and `period` run under several readings of the model's
//! open choices ([`readings`]), plus the user's own (`--reading
//! KEY=VALUE`); the report shows which of the paper's statements hold under
//! each and names the readings under which most hold.
//!
//! `--quick` runs 50 random initial states instead of the sweep files'
//! 1000 (`horizon`, `period`, `nonuniform` on the path), the odd whole
//! ratios 1, 3, ..., 11 instead of every 0.5 (`clusters`) and Case 1 alone
//! of `nonuniform` on the 10-agent graph; the other experiments are small
//! and run in full.

use std::fmt::Write as _;
use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result};
use clap::Args;
use rhgame::text::count;

use crate::input::InputError;
use crate::output::Output;
use crate::progress;

mod clusters;
mod context;
mod gap;
mod horizon;
mod initial;
mod nonuniform;
mod readings;
mod table;
mod weights;

use context::{Ctx, Files, Links};
use readings::Reading;
use table::{Table, Verdict};

/// Arguments of `rhgame reproduce`.
#[derive(Debug, Args)]
pub struct ReproduceArgs {
    /// Experiments to run: gap, weights, initial, clusters, horizon, period,
    /// nonuniform, or all (the default).
    #[arg(value_name = "NAME")]
    names: Vec<String>,
    /// Directory for the results: DIR/NAME/ per experiment and
    /// DIR/REPRODUCTION.md.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Fewer random initial states (50), a coarser clusters grid and one
    /// initial state for nonuniform on the 10-agent graph: a check that
    /// everything runs, in well under two minutes.
    #[arg(long)]
    quick: bool,
    /// Also write DOCS/REPRODUCTION.md and DOCS/figures/*.png (needs all
    /// experiments in full). With --quick, only records the run time in
    /// DOCS/reproduce-times.csv, for the next full run's report.
    #[arg(long, value_name = "DOCS")]
    docs: Option<PathBuf>,
    /// Worker threads (default: every core). Results do not depend on it.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
    threads: Option<u16>,
    /// Read the experiments' scenario and sweep files from DIR instead of
    /// the copies built into rhgame (those of the repository's
    /// `examples/paper/`).
    #[arg(long, value_name = "DIR")]
    examples: Option<PathBuf>,
    /// No progress bar and no progress lines on stderr (errors are still
    /// printed).
    #[arg(long)]
    quiet: bool,
    /// A scenario key and value, such as model.defender_ties=spend_at_end:
    /// all --reading pairs together make one more reading that gap,
    /// horizon and period are run and compared under.
    #[arg(long = "reading", value_name = "KEY=VALUE")]
    readings: Vec<String>,
}

/// One experiment of the paper.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Experiment {
    Gap,
    Weights,
    Initial,
    Clusters,
    Horizon,
    Period,
    Nonuniform,
}

const ALL: [Experiment; 7] = [
    Experiment::Gap,
    Experiment::Weights,
    Experiment::Initial,
    Experiment::Clusters,
    Experiment::Horizon,
    Experiment::Period,
    Experiment::Nonuniform,
];

impl Experiment {
    fn name(self) -> &'static str {
        match self {
            Experiment::Gap => "gap",
            Experiment::Weights => "weights",
            Experiment::Initial => "initial",
            Experiment::Clusters => "clusters",
            Experiment::Horizon => "horizon",
            Experiment::Period => "period",
            Experiment::Nonuniform => "nonuniform",
        }
    }

    /// The sweep files this experiment runs under every reading (none: it
    /// runs under the defaults only).
    fn reading_files(self) -> &'static [&'static str] {
        match self {
            Experiment::Gap => &["gap.sweep.toml"],
            Experiment::Horizon => &["horizon.sweep.toml"],
            Experiment::Period => &["period.sweep.toml"],
            Experiment::Weights | Experiment::Initial | Experiment::Clusters | Experiment::Nonuniform => &[],
        }
    }

    fn paper(self) -> &'static str {
        match self {
            Experiment::Gap => "Sec. 5, the example after lem3.5 (Table exnew)",
            Experiment::Weights => "Sec. 8.1.1, varying the weights a and b (Figs. 1-5)",
            Experiment::Initial => "Sec. 8.1.2, varying the initial states (Figs. 7-9)",
            Experiment::Clusters => "Sec. 8.1.3, clusters against rho_A / beta_strong and |E| (Fig. 13)",
            Experiment::Horizon => "Sec. 8.2.1, varying the horizon h (Fig. 11a, Table tab2)",
            Experiment::Period => "Sec. 8.2.2, varying the game period T (Fig. 13a, Table tab3)",
            Experiment::Nonuniform => "Sec. 9 (conclusion), non-uniform horizons and periods: not in the paper",
        }
    }
}

/// The experiments named on the command line, in the order of [`ALL`],
/// each once.
fn select(names: &[String]) -> Result<Vec<Experiment>, InputError> {
    let valid = || format!("{} (or all)", ALL.map(Experiment::name).join(", "));
    let mut chosen = Vec::new();
    for name in names {
        if name == "all" {
            chosen.extend(ALL);
            continue;
        }
        match ALL.iter().find(|e| e.name() == name) {
            Some(&e) => chosen.push(e),
            None => {
                return Err(InputError(format!("unknown experiment `{name}`; the experiments are {}", valid())));
            }
        }
    }
    if chosen.is_empty() {
        chosen.extend(ALL);
    }
    Ok(ALL.into_iter().filter(|e| chosen.contains(e)).collect())
}

/// An experiment's results, kept for the report.
enum Body {
    Gap(gap::Gap),
    Weights(weights::Weights),
    Initial(initial::Initial),
    Clusters(clusters::Clusters),
    Horizon(horizon::Study),
    Period(horizon::Study),
    Nonuniform(nonuniform::Nonuniform),
}

struct Finished {
    experiment: Experiment,
    files: Files,
    body: Body,
    seconds: f64,
    runs: u64,
    /// The readings it ran under.
    readings: Vec<Reading>,
}

fn body_of(e: Experiment, ctx: &Ctx, files: &mut Files) -> Result<Body> {
    Ok(match e {
        Experiment::Gap => Body::Gap(gap::run(ctx, files)?),
        Experiment::Weights => Body::Weights(weights::run(ctx, files)?),
        Experiment::Initial => Body::Initial(initial::run(ctx, files)?),
        Experiment::Clusters => Body::Clusters(clusters::run(ctx, files)?),
        Experiment::Horizon => Body::Horizon(horizon::run(ctx, files, horizon::Kind::Horizon)?),
        Experiment::Period => Body::Period(horizon::run(ctx, files, horizon::Kind::Period)?),
        Experiment::Nonuniform => Body::Nonuniform(nonuniform::run(ctx, files)?),
    })
}

/// How an experiment is run: where its files are, the mode, the readings.
struct Setup<'a> {
    examples: Option<&'a Path>,
    quick: bool,
    quiet: bool,
    readings: &'a [Reading],
}

impl Setup<'_> {
    fn ctx(&self, e: Experiment) -> Ctx {
        // The total grows as the experiment loads its sweeps.
        let bar = progress::bar(0, "runs", self.quiet);
        bar.set_prefix(format!("{:>8} ", e.name()));
        let readings = if e.reading_files().is_empty() { self.readings[..1].to_vec() } else { self.readings.to_vec() };
        Ctx { examples: self.examples.map(Path::to_path_buf), quick: self.quick, bar, readings }
    }
}

/// Loads every sweep of the experiments under the reading given with
/// `--reading`, so that a bad value stops the command before anything runs.
fn check_given(experiments: &[Experiment], setup: &Setup<'_>) -> Result<()> {
    let Some(given) = setup.readings.iter().find(|r| r.given) else {
        return Ok(());
    };
    let using: Vec<Experiment> = experiments.iter().copied().filter(|e| !e.reading_files().is_empty()).collect();
    if using.is_empty() {
        return Err(InputError(format!(
            "--reading applies to gap, horizon and period, and none of them is selected (selected: {})",
            experiments.iter().map(|e| e.name()).collect::<Vec<_>>().join(", ")
        ))
        .into());
    }
    let quiet = Setup { quiet: true, ..*setup };
    for e in using {
        let ctx = quiet.ctx(e);
        for file in e.reading_files() {
            ctx.sweep_under(file, given)?;
        }
    }
    Ok(())
}

fn run_one(e: Experiment, setup: &Setup<'_>) -> Result<Finished> {
    let ctx = setup.ctx(e);
    let clock = Instant::now();
    let mut files = Files::default();
    let body = body_of(e, &ctx, &mut files);
    let runs = ctx.bar.position();
    ctx.bar.finish_and_clear();
    let body = body?;
    Ok(Finished { experiment: e, files, body, seconds: clock.elapsed().as_secs_f64(), runs, readings: ctx.readings })
}

/// The experiments and readings the arguments ask for, checked.
fn checked(args: &ReproduceArgs) -> Result<(Vec<Experiment>, Vec<Reading>)> {
    let experiments = select(&args.names)?;
    if args.docs.is_some() && experiments != ALL {
        return Err(InputError(
            "--docs writes the whole report and needs every experiment: use `rhgame reproduce all --docs DIR`"
                .to_string(),
        )
        .into());
    }
    if args.docs.is_some() && !args.readings.is_empty() {
        return Err(InputError(
            "--docs writes the report of the built-in readings; leave --reading out (without --docs the report \
             in --out compares your reading too)"
                .to_string(),
        )
        .into());
    }
    let readings = readings::readings(&args.readings)?;
    if let Some(dir) = args.examples.as_ref().filter(|d| !d.is_dir()) {
        return Err(InputError(format!(
            "--examples {}: not a directory; pass the directory of gap.sweep.toml and the other experiment \
             files, or leave --examples out to use the built-in copies",
            dir.display()
        ))
        .into());
    }
    Ok((experiments, readings))
}

/// `rhgame reproduce`.
pub fn reproduce(args: &ReproduceArgs) -> Result<()> {
    let (experiments, readings) = checked(args)?;
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(n) = args.threads {
        pool = pool.num_threads(usize::from(n));
    }
    let pool = pool.build().context("cannot start worker threads")?;
    let threads = pool.current_num_threads();
    let setup = Setup { examples: args.examples.as_deref(), quick: args.quick, quiet: args.quiet, readings: &readings };
    check_given(&experiments, &setup)?;
    let mode = if args.quick { "quick" } else { "full" };
    let note = |line: String| {
        if !args.quiet {
            eprintln!("{line}");
        }
    };
    note(format!(
        "rhgame: reproduce {} ({mode}, {}) into {}",
        experiments.iter().map(|e| e.name()).collect::<Vec<_>>().join(" "),
        count(threads, "thread"),
        args.out.display()
    ));
    let clock = Instant::now();
    let mut done = Vec::with_capacity(experiments.len());
    for &e in &experiments {
        note(format!("rhgame: {}: {} ...", e.name(), e.paper()));
        let finished = pool.install(|| run_one(e, &setup))?;
        note(format!("rhgame: {}: {} in {:.1} s", e.name(), count(finished.runs, "run"), finished.seconds));
        done.push(finished);
    }
    let total = clock.elapsed().as_secs_f64();

    let timing = Timing { mode, threads, total, per: done.iter().map(|f| (f.experiment, f.seconds)).collect() };
    for f in &done {
        let mut out = Output::default();
        for (name, bytes) in &f.files.files {
            out.add(name, bytes.clone());
        }
        out.commit(&args.out.join(f.experiment.name()))?;
    }
    let mut out = Output::default();
    out.add("REPRODUCTION.md", report(&done, Links::OutDir, &timing, &[]).into_bytes());
    out.commit(&args.out)?;
    // What was written, on stdout; a reader that has gone (a closed pipe)
    // does not stop the docs from being written.
    let mut stdout = std::io::stdout().lock();
    let _ = writeln!(
        stdout,
        "wrote {}/REPRODUCTION.md and {} in {total:.1} s",
        args.out.display(),
        if done.len() == 1 {
            "1 experiment directory".to_string()
        } else {
            format!("{} experiment directories", done.len())
        }
    );
    for f in &done {
        let v = verdict(&f.body);
        let _ = writeln!(stdout, "  {}: {}: {}", f.experiment.name(), v.word, v.text);
    }

    if let Some(docs) = &args.docs {
        let times_path = docs.join(TIMES);
        let mut times = read_times(&times_path)?;
        times.retain(|t| t.mode != mode);
        times.push(TimeRow { mode: mode.to_string(), threads, seconds: total });
        times.sort_by(|a, b| b.mode.cmp(&a.mode));
        let mut out = Output::default();
        out.add(TIMES, write_times(&times).into_bytes());
        if !args.quick {
            out.add("REPRODUCTION.md", report(&done, Links::Docs, &timing, &times).into_bytes());
        }
        out.commit(docs)?;
        if args.quick {
            let _ = writeln!(stdout, "recorded the quick run's time in {}", times_path.display());
        } else {
            let mut figures = Output::default();
            for f in &done {
                for name in &f.files.figures {
                    if let Some((_, bytes)) = f.files.files.iter().find(|(n, _)| n == name) {
                        figures.add(&format!("{}-{name}", f.experiment.name()), bytes.clone());
                    }
                }
            }
            figures.commit(&docs.join("figures"))?;
            let _ = writeln!(stdout, "wrote {}/REPRODUCTION.md and {}/figures/", docs.display(), docs.display());
        }
    }
    Ok(())
}

/// The experiment's verdict.
fn verdict(body: &Body) -> Verdict {
    match body {
        Body::Gap(g) => g.verdict(),
        Body::Weights(w) => w.verdict(),
        Body::Initial(i) => i.verdict(),
        Body::Clusters(c) => c.verdict(),
        Body::Horizon(s) | Body::Period(s) => s.verdict(),
        Body::Nonuniform(n) => n.verdict(),
    }
}

struct Timing {
    mode: &'static str,
    threads: usize,
    total: f64,
    per: Vec<(Experiment, f64)>,
}

/// The run times kept beside the docs' report.
const TIMES: &str = "reproduce-times.csv";

struct TimeRow {
    mode: String,
    threads: usize,
    seconds: f64,
}

fn read_times(path: &Path) -> Result<Vec<TimeRow>> {
    let text = match fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(e).with_context(|| format!("cannot read {}", path.display())),
    };
    // A damaged file only loses the old times.
    Ok(text
        .lines()
        .skip(1)
        .filter_map(|line| {
            let mut cols = line.split(',');
            let mode = cols.next()?.to_string();
            let threads = cols.next()?.parse().ok()?;
            let seconds = cols.next()?.parse().ok()?;
            Some(TimeRow { mode, threads, seconds })
        })
        .collect())
}

fn write_times(rows: &[TimeRow]) -> String {
    let mut s = "mode,threads,seconds\n".to_string();
    for r in rows {
        let _ = writeln!(s, "{},{},{:.1}", r.mode, r.threads, r.seconds);
    }
    s
}

fn report(done: &[Finished], links: Links, timing: &Timing, times: &[TimeRow]) -> String {
    let mut s = String::new();
    s.push_str("# Reproducing the paper's experiments\n\n");
    s.push_str(
        "Generated by `rhgame reproduce`; do not edit by hand. Regenerate it (and `docs/figures/`) with\n\n\
         ```sh\n\
         cargo run --release -- reproduce all --quick --out /tmp/repro-quick --docs docs   # records the quick time\n\
         cargo run --release -- reproduce all --out repro --docs docs\n\
         ```\n\n\
         Every parameter, given by the paper or chosen here, is in the experiment's files under \
         `examples/paper/` (comments say which); the numbers below are computed from the data in \
         `repro/NAME/*.csv`, and so are the verdicts. Each experiment sets what the paper's text states \
         about its tables and figures beside what rhgame computes.\n\n",
    );
    let mut overview = Table::new(&["experiment", "paper", "verdict"]);
    for f in done {
        let name = f.experiment.name();
        overview.push(vec![
            format!("[`{name}`](#{name})"),
            f.experiment.paper().to_string(),
            verdict(&f.body).word.to_string(),
        ]);
    }
    s.push_str(&overview.markdown());
    s.push('\n');
    let readings = readings_section(done);
    if let Some((_, best)) = &readings {
        let _ = writeln!(s, "{best} See [Readings](#readings).\n");
    }
    s.push_str("## Run times\n\n");
    if times.is_empty() {
        let _ = writeln!(
            s,
            "This {} run took {:.1} s on {}.\n",
            timing.mode,
            timing.total,
            count(timing.threads, "thread")
        );
    } else {
        s.push_str("Wall-clock time of `rhgame reproduce all` (release build), as last measured:\n\n| mode | threads | seconds |\n|---|---|---|\n");
        for t in times {
            let _ = writeln!(s, "| {} | {} | {:.1} |", t.mode, t.threads, t.seconds);
        }
        s.push_str(
            "\n(On a machine shared with other work the times vary; `--quick` is meant to stay under 90 s and \
             the full run under 10 minutes on 2 cores.)\n\n",
        );
    }
    s.push_str("Per experiment, this run:\n\n| experiment | runs | seconds |\n|---|---|---|\n");
    for f in done {
        let seconds = timing.per.iter().find(|(e, _)| *e == f.experiment).map_or(0.0, |p| p.1);
        let _ = writeln!(s, "| {} | {} | {seconds:.1} |", f.experiment.name(), f.runs);
    }
    s.push('\n');
    if let Some((section, _)) = &readings {
        s.push_str(section);
    }
    let horizon = done.iter().find_map(|f| match &f.body {
        Body::Horizon(h) => Some(h),
        _ => None,
    });
    for f in done {
        let name = f.experiment.name();
        let _ = writeln!(s, "## {name}\n\n{}.\n", f.experiment.paper());
        let section = match &f.body {
            Body::Gap(g) => g.section(links),
            Body::Weights(w) => w.section(links),
            Body::Initial(i) => i.section(links),
            Body::Clusters(c) => c.section(links),
            Body::Horizon(h) => h.section(links, None),
            Body::Period(p) => p.section(links, horizon),
            Body::Nonuniform(n) => n.section(links),
        };
        s.push_str(&section);
        s.push('\n');
    }
    s
}

/// The `## Readings` section: how many of the paper's statements hold
/// under each reading, over gap, horizon and period (those of them that
/// ran); and the sentence naming the readings under which most hold.
/// `None` when none of them ran.
fn readings_section(done: &[Finished]) -> Option<(String, String)> {
    let (mut gap, mut horizon, mut period) = (None, None, None);
    for f in done {
        match &f.body {
            Body::Gap(g) => gap = Some(g),
            Body::Horizon(h) => horizon = Some(h),
            Body::Period(p) => period = Some(p),
            _ => {}
        }
    }
    let models: Vec<Reading> = done.iter().find(|f| !f.experiment.reading_files().is_empty())?.readings.clone();
    // A row per reading: each of the model by beta_strong where horizon or
    // period ran (gap has no beta reading: its score is its model's).
    let rows: Vec<(String, String)> = match horizon.or(period) {
        Some(study) => study.readings().into_iter().filter_map(|r| Some((study.model_label(&r)?, r))).collect(),
        None => models.iter().map(|m| (m.label.clone(), m.label.clone())).collect(),
    };
    let mut header = vec!["reading"];
    header.extend(gap.map(|_| "gap"));
    header.extend(horizon.map(|_| "horizon"));
    header.extend(period.map(|_| "period"));
    header.push("all");
    let mut scored = Vec::with_capacity(rows.len());
    for (model, reading) in &rows {
        let mut cells = Vec::new();
        cells.extend(gap.map(|g| g.score(model)));
        cells.extend(horizon.map(|h| h.score(reading, None)));
        cells.extend(period.map(|p| p.score(reading, horizon)));
        let all = cells.iter().fold((0, 0), |acc, c| (acc.0 + c.0, acc.1 + c.1));
        scored.push((reading.clone(), cells, all));
    }
    let best = scored.iter().map(|s| s.2.0).max().unwrap_or(0);
    let leaders: Vec<String> = scored.iter().filter(|s| s.2.0 == best).map(|s| s.0.clone()).collect();
    let mut t = Table::new(&header);
    for (reading, cells, all) in &scored {
        let name = if leaders.contains(reading) { format!("**{reading}**") } else { reading.clone() };
        let mut row = vec![name];
        row.extend(cells.iter().chain([all]).map(|(h, n)| format!("{h} of {n}")));
        t.push(row);
    }
    let total = scored.first().map_or(0, |s| s.2.1);
    let sentence = format!(
        "**Best reading:** of the paper's {total} statements checked in {}, most ({best}) hold under {}{}.",
        table::and_list(&header[1..header.len() - 1]),
        horizon::list(&leaders),
        if leaders.len() > 1 { format!(", a tie of {} readings", leaders.len()) } else { String::new() }
    );
    let notes = [("horizon", horizon, None), ("period", period, horizon)]
        .into_iter()
        .filter_map(|(name, study, h)| Some(statement_notes(name, study?, h)))
        .collect::<String>();
    let mut s = String::from("## Readings\n\n");
    s.push_str(
        "The paper leaves open when a step's energy supply arrives and how a player breaks ties near the end \
         of a game (docs/MODEL.md, \"Model variants\"), and its \"beta_strong = 2 beta = 1\" (Sec. 8.2) has \
         two readings. `gap`, `horizon` and `period` run under each reading of the model: the defaults of \
         docs/MODEL.md, `model.supply = before_step` (a step's supply arrives before its actions), \
         `model.attacker_ties = spend_at_end` (the attacker spends at the last step of each game, where saved \
         energy has no value) and both together - the product of the two choices, since each changes how \
         much energy the attacker has or when it spends it, and they can interact. `horizon` and `period` run \
         each of these with beta_strong = 1, beta = 0.5 and with beta_strong = 2, beta = 1 (8 readings); \
         `gap` sets beta_strong = 1 and beta = 0.5 itself (the paper gives only their ratio there), so the \
         beta readings do not apply to it and its score is that of the model's reading. ",
    );
    if let Some(given) = models.iter().find(|m| m.given) {
        let _ = write!(s, "This run adds the reading given with `--reading`: {}. ", given.label);
    }
    s.push_str(
        "The statements are the ones checked in each experiment's section; a reading's score is how many \
         of them hold.\n\n",
    );
    s.push_str(&t.markdown());
    let _ = writeln!(s, "\n{sentence}\n");
    s.push_str(&notes);
    Some((s, sentence))
}

/// The statements of `study` (experiment `name`) that hold under no
/// reading, and those that hold under some reading but under none of the
/// defaults: a list, or nothing.
fn statement_notes(name: &str, study: &horizon::Study, horizon: Option<&horizon::Study>) -> String {
    let all: Vec<(String, Vec<horizon::Check>)> =
        study.readings().into_iter().map(|r| (r.clone(), study.checks(&r, horizon))).collect();
    let n = all.first().map_or(0, |(_, c)| c.len());
    let mut s = String::new();
    for i in 0..n {
        let holding: Vec<&String> = all.iter().filter(|(_, c)| c[i].holds).map(|(r, _)| r).collect();
        let paper = &all[0].1[i].paper;
        if holding.is_empty() {
            let _ = writeln!(s, "- `{name}` S{}, \"{paper}\", holds under no reading.", i + 1);
        } else if holding.iter().all(|r| !study.is_default(r)) {
            let readings: Vec<String> = holding.iter().map(|r| (*r).clone()).collect();
            let _ = writeln!(
                s,
                "- `{name}` S{}, \"{paper}\", holds under none of the defaults, but under {}.",
                i + 1,
                horizon::list(&readings)
            );
        }
    }
    s.push_str(if s.is_empty() { "" } else { "\n" });
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_select_experiments_in_paper_order() {
        let names = |v: &[&str]| select(&v.iter().map(ToString::to_string).collect::<Vec<_>>());
        assert_eq!(names(&[]).unwrap(), ALL);
        assert_eq!(names(&["all"]).unwrap(), ALL);
        assert_eq!(names(&["period", "gap", "gap"]).unwrap(), [Experiment::Gap, Experiment::Period]);
        let err = names(&["gap", "gaps"]).unwrap_err().0;
        assert!(err.contains("unknown experiment `gaps`"), "{err}");
        assert!(err.contains("gap, weights, initial, clusters, horizon, period, nonuniform (or all)"), "{err}");
    }
}
