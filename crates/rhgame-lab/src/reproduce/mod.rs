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
//! open choices (the module `readings`), plus the user's own (`--reading
//! KEY=VALUE`); the report shows which of the paper's statements hold under
//! each and names the readings under which most hold. `period` also runs
//! the reading calibrated to Table tab3. Where the paper publishes a
//! table's numbers (Tables exnew and tab3), the experiment writes them
//! beside rhgame's, and the overview says under which reading they are
//! reproduced.
//!
//! `--quick` runs 50 random initial states instead of the sweep files'
//! 1000 (`horizon`, `period`, `nonuniform` on the path), the odd whole
//! ratios 1, 3, ..., 11 instead of every 0.5 (`clusters`) and Case 1 alone
//! of `nonuniform` on the 10-agent graph, 5 game seeds instead of 20 and
//! no search for the case (`incomplete`), and `gap`'s search for a reading
//! of Table exnew with `game.z_laplacian`, `game.period` and `game.steps`
//! at their first value; the other experiments are small and run in full.

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

use rhgame::text::count;

use crate::LabError;
use crate::output::Output;
use crate::progress::{Progress, Quiet};

mod clusters;
mod context;
mod gap;
mod horizon;
mod incomplete;
mod initial;
mod nonuniform;
mod readings;
mod table;
mod weights;

use context::{Ctx, Files, Links};
use readings::Reading;
use table::Table;
pub use table::Verdict;

/// What to reproduce and where, as given (the arguments of `rhgame
/// reproduce`); [`Options::settings`] checks it.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// Experiments to run: gap, weights, initial, clusters, horizon,
    /// period, nonuniform, incomplete, or all; none means all.
    pub names: Vec<String>,
    /// Directory for the results: `OUT/NAME/` per experiment and
    /// `OUT/REPRODUCTION.md`.
    pub out: PathBuf,
    /// Fewer random initial states (50), a coarser clusters grid and one
    /// initial state for nonuniform on the 10-agent graph.
    pub quick: bool,
    /// Worker threads (`None`: every core). Results do not depend on it.
    pub threads: Option<usize>,
    /// The directory of the experiments' scenario and sweep files (`None`:
    /// the copies built in, those of the repository's `examples/paper/`).
    pub examples: Option<PathBuf>,
    /// `KEY=VALUE` pairs (`model.supply=before_step`): together one more
    /// reading that gap, horizon and period are run and compared under.
    pub readings: Vec<String>,
    /// Also write `DOCS/REPRODUCTION.md` and `DOCS/figures/*.png` (needs all
    /// experiments in full); with `quick`, only records the run time in
    /// `DOCS/reproduce-times.csv`.
    pub docs: Option<PathBuf>,
}

impl Options {
    /// Every experiment in full into `out`, on every core, from the
    /// built-in files.
    pub fn new(out: impl Into<PathBuf>) -> Self {
        Options {
            names: Vec::new(),
            out: out.into(),
            quick: false,
            threads: None,
            examples: None,
            readings: Vec::new(),
            docs: None,
        }
    }

    /// The options checked: the experiments named, the readings, the
    /// examples directory.
    ///
    /// # Errors
    /// [`LabError::Input`] for an unknown experiment, `docs` without every
    /// experiment or with a reading, a bad reading, an examples directory
    /// that is not one, or `threads` = 0.
    pub fn settings(&self) -> Result<Settings, LabError> {
        let experiments = select(&self.names)?;
        if self.docs.is_some() && experiments != ALL {
            return Err(LabError::Input(
                "--docs writes the whole report and needs every experiment: use `rhgame reproduce all --docs DIR`"
                    .to_string(),
            ));
        }
        if self.docs.is_some() && !self.readings.is_empty() {
            return Err(LabError::Input(
                "--docs writes the report of the built-in readings; leave --reading out (without --docs the report \
                 in --out compares your reading too)"
                    .to_string(),
            ));
        }
        let readings = readings::readings(&self.readings)?;
        if let Some(dir) = self.examples.as_ref().filter(|d| !d.is_dir()) {
            return Err(LabError::Input(format!(
                "--examples {}: not a directory; pass the directory of gap.sweep.toml and the other experiment \
                 files, or leave --examples out to use the built-in copies",
                dir.display()
            )));
        }
        if self.threads == Some(0) {
            return Err(LabError::Input("--threads must be at least 1".to_string()));
        }
        Ok(Settings {
            experiments,
            readings,
            out: self.out.clone(),
            quick: self.quick,
            threads: self.threads,
            examples: self.examples.clone(),
            docs: self.docs.clone(),
        })
    }
}

/// Checked [`Options`]: what [`Settings::run`] runs.
#[derive(Clone, Debug)]
pub struct Settings {
    experiments: Vec<Experiment>,
    /// The built-in readings, then the one given, if any.
    readings: Vec<Reading>,
    out: PathBuf,
    quick: bool,
    threads: Option<usize>,
    examples: Option<PathBuf>,
    docs: Option<PathBuf>,
}

/// Checks `options` and runs them ([`Options::settings`], [`Settings::run`]).
///
/// # Errors
/// As those.
pub fn reproduce(options: &Options, progress: &dyn Progress) -> Result<Reproduction, LabError> {
    options.settings()?.run(progress)
}

/// What a reproduction did: what `rhgame reproduce` prints
/// ([`Reproduction::lines`]).
#[derive(Clone, Debug)]
pub struct Reproduction {
    /// The output directory: `OUT/REPRODUCTION.md` and `OUT/NAME/`.
    pub out: PathBuf,
    /// `"quick"` or `"full"`.
    pub mode: &'static str,
    /// Worker threads used.
    pub threads: usize,
    /// Wall-clock seconds of the experiments.
    pub seconds: f64,
    /// Each experiment run, in the paper's order.
    pub experiments: Vec<Outcome>,
    /// What went into the docs directory, with `docs`.
    pub docs: Option<Docs>,
}

/// One experiment of a [`Reproduction`].
#[derive(Clone, Debug)]
pub struct Outcome {
    /// Its name (`gap`, `weights`, ...): its files are in `OUT/NAME/`.
    pub name: &'static str,
    /// Where it is in the paper.
    pub paper: &'static str,
    /// What the data say against the paper's statements.
    pub verdict: Verdict,
    /// Rolling-horizon runs made.
    pub runs: u64,
    /// Wall-clock seconds.
    pub seconds: f64,
}

/// What a reproduction wrote into the docs directory.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Docs {
    /// A quick run: its time, in this file (`DOCS/reproduce-times.csv`).
    TimeRecorded(PathBuf),
    /// A full run: `DOCS/REPRODUCTION.md` and `DOCS/figures/`, in this
    /// directory.
    Written(PathBuf),
}

impl Reproduction {
    /// The lines `rhgame reproduce` prints on stdout: what was written, and
    /// each experiment's verdict.
    #[must_use]
    pub fn lines(&self) -> Vec<String> {
        let dirs = if self.experiments.len() == 1 {
            "1 experiment directory".to_string()
        } else {
            format!("{} experiment directories", self.experiments.len())
        };
        let mut lines =
            vec![format!("wrote {}/REPRODUCTION.md and {dirs} in {:.1} s", self.out.display(), self.seconds)];
        for e in &self.experiments {
            lines.push(format!("  {}: {}: {}", e.name, e.verdict.word, e.verdict.text));
        }
        match &self.docs {
            Some(Docs::TimeRecorded(path)) => {
                lines.push(format!("recorded the quick run's time in {}", path.display()));
            }
            Some(Docs::Written(docs)) => {
                lines.push(format!("wrote {}/REPRODUCTION.md and {}/figures/", docs.display(), docs.display()));
            }
            None => {}
        }
        lines
    }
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
    Incomplete,
}

const ALL: [Experiment; 8] = [
    Experiment::Gap,
    Experiment::Weights,
    Experiment::Initial,
    Experiment::Clusters,
    Experiment::Horizon,
    Experiment::Period,
    Experiment::Nonuniform,
    Experiment::Incomplete,
];

/// The experiments' names, in the paper's order.
#[must_use]
pub fn names() -> [&'static str; 8] {
    ALL.map(Experiment::name)
}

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
            Experiment::Incomplete => "incomplete",
        }
    }

    /// The sweep files this experiment runs under every reading (none: it
    /// runs under the defaults only).
    fn reading_files(self) -> &'static [&'static str] {
        match self {
            Experiment::Gap => &["gap.sweep.toml"],
            Experiment::Horizon => &["horizon.sweep.toml"],
            Experiment::Period => &["period.sweep.toml", "tab3.sweep.toml"],
            Experiment::Weights
            | Experiment::Initial
            | Experiment::Clusters
            | Experiment::Nonuniform
            | Experiment::Incomplete => &[],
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
            Experiment::Incomplete => "Sec. 9 (conclusion), incomplete information (private types): not in the paper",
        }
    }
}

/// The experiments named, in the order of [`ALL`], each once.
fn select(names: &[String]) -> Result<Vec<Experiment>, LabError> {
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
                return Err(LabError::Input(format!("unknown experiment `{name}`; the experiments are {}", valid())));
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
    Incomplete(Box<incomplete::Incomplete>),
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

fn body_of(e: Experiment, ctx: &Ctx<'_>, files: &mut Files) -> Result<Body, LabError> {
    Ok(match e {
        Experiment::Gap => Body::Gap(gap::run(ctx, files)?),
        Experiment::Weights => Body::Weights(weights::run(ctx, files)?),
        Experiment::Initial => Body::Initial(initial::run(ctx, files)?),
        Experiment::Clusters => Body::Clusters(clusters::run(ctx, files)?),
        Experiment::Horizon => Body::Horizon(horizon::run(ctx, files, horizon::Kind::Horizon)?),
        Experiment::Period => Body::Period(horizon::run(ctx, files, horizon::Kind::Period)?),
        Experiment::Nonuniform => Body::Nonuniform(nonuniform::run(ctx, files)?),
        Experiment::Incomplete => Body::Incomplete(Box::new(incomplete::run(ctx, files)?)),
    })
}

impl Settings {
    /// The names of the experiments to run, in the paper's order.
    #[must_use]
    pub fn experiments(&self) -> Vec<&'static str> {
        self.experiments.iter().map(|e| e.name()).collect()
    }

    /// The context of experiment `e`: its bar on `progress` and the
    /// readings it runs under.
    fn ctx<'a>(&'a self, e: Experiment, progress: &'a dyn Progress) -> Ctx<'a> {
        // The total grows as the experiment loads its sweeps.
        let bar = progress.bar(0, "runs");
        bar.set_prefix(&format!("{:>8} ", e.name()));
        let mut readings =
            if e.reading_files().is_empty() { self.readings[..1].to_vec() } else { self.readings.clone() };
        if e == Experiment::Period {
            readings.push(Reading::tab3());
        }
        Ctx { examples: self.examples.as_deref(), quick: self.quick, bar, progress, runs: AtomicU64::new(0), readings }
    }

    /// Loads every sweep of the experiments under the reading given with
    /// `--reading`, so that a bad value stops the command before anything
    /// runs.
    fn check_given(&self) -> Result<(), LabError> {
        let Some(given) = self.readings.iter().find(|r| r.given) else {
            return Ok(());
        };
        let using: Vec<Experiment> =
            self.experiments.iter().copied().filter(|e| !e.reading_files().is_empty()).collect();
        if using.is_empty() {
            return Err(LabError::Input(format!(
                "--reading applies to gap, horizon and period, and none of them is selected (selected: {})",
                self.experiments().join(", ")
            )));
        }
        for e in using {
            let ctx = self.ctx(e, &Quiet);
            for file in e.reading_files() {
                ctx.sweep_under(file, given)?;
            }
        }
        Ok(())
    }

    fn run_one(&self, e: Experiment, progress: &dyn Progress) -> Result<Finished, LabError> {
        if progress.stopped() {
            return Err(LabError::Stopped);
        }
        let ctx = self.ctx(e, progress);
        let clock = Instant::now();
        let mut files = Files::default();
        let body = body_of(e, &ctx, &mut files);
        ctx.bar.finish();
        let body = body?;
        Ok(Finished {
            experiment: e,
            files,
            body,
            seconds: clock.elapsed().as_secs_f64(),
            runs: ctx.runs.load(Ordering::Relaxed),
            readings: ctx.readings,
        })
    }

    /// Runs the experiments and writes their files: `OUT/NAME/*` and
    /// `OUT/REPRODUCTION.md`, and with `docs` the docs' report, figures
    /// and run times. Notes on `progress` say what runs (the lines
    /// `rhgame reproduce` prints on stderr). The CSV and SVG files are the
    /// same bytes on every run and thread count.
    ///
    /// # Errors
    /// [`LabError`]: bad input (an invalid experiment file or reading, a
    /// run over its budget) before anything is written, a file that cannot
    /// be written, [`LabError::Stopped`].
    pub fn run(&self, progress: &dyn Progress) -> Result<Reproduction, LabError> {
        let mut pool = rayon::ThreadPoolBuilder::new();
        if let Some(n) = self.threads {
            pool = pool.num_threads(n);
        }
        let pool = pool.build().map_err(|e| LabError::Failed(format!("cannot start worker threads: {e}")))?;
        let threads = pool.current_num_threads();
        self.check_given()?;
        let mode = if self.quick { "quick" } else { "full" };
        progress.note(&format!(
            "rhgame: reproduce {} ({mode}, {}) into {}",
            self.experiments().join(" "),
            count(threads, "thread"),
            self.out.display()
        ));
        let clock = Instant::now();
        let mut done = Vec::with_capacity(self.experiments.len());
        for &e in &self.experiments {
            progress.note(&format!("rhgame: {}: {} ...", e.name(), e.paper()));
            let finished = pool.install(|| self.run_one(e, progress))?;
            progress.note(&format!(
                "rhgame: {}: {} in {:.1} s",
                e.name(),
                count(finished.runs, "run"),
                finished.seconds
            ));
            done.push(finished);
        }
        let total = clock.elapsed().as_secs_f64();
        if progress.stopped() {
            return Err(LabError::Stopped);
        }

        let timing = Timing { mode, threads, total, per: done.iter().map(|f| (f.experiment, f.seconds)).collect() };
        for f in &done {
            let mut out = Output::default();
            for (name, bytes) in &f.files.files {
                out.add(name, bytes.clone());
            }
            out.commit(&self.out.join(f.experiment.name()))?;
        }
        let mut out = Output::default();
        out.add("REPRODUCTION.md", report(&done, Links::OutDir, &timing, &[]).into_bytes());
        out.commit(&self.out)?;
        let docs = match &self.docs {
            Some(docs) => Some(self.write_docs(docs, &done, &timing)?),
            None => None,
        };
        let experiments = done
            .iter()
            .map(|f| Outcome {
                name: f.experiment.name(),
                paper: f.experiment.paper(),
                verdict: verdict(&f.body),
                runs: f.runs,
                seconds: f.seconds,
            })
            .collect();
        Ok(Reproduction { out: self.out.clone(), mode, threads, seconds: total, experiments, docs })
    }

    /// The docs' run times, and after a full run their report and figures.
    fn write_docs(&self, docs: &Path, done: &[Finished], timing: &Timing) -> Result<Docs, LabError> {
        let times_path = docs.join(TIMES);
        let mut times = read_times(&times_path)?;
        times.retain(|t| t.mode != timing.mode);
        times.push(TimeRow { mode: timing.mode.to_string(), threads: timing.threads, seconds: timing.total });
        times.sort_by(|a, b| b.mode.cmp(&a.mode));
        let mut out = Output::default();
        out.add(TIMES, write_times(&times).into_bytes());
        if !self.quick {
            out.add("REPRODUCTION.md", report(done, Links::Docs, timing, &times).into_bytes());
        }
        out.commit(docs)?;
        if self.quick {
            return Ok(Docs::TimeRecorded(times_path));
        }
        let mut figures = Output::default();
        for f in done {
            for name in &f.files.figures {
                if let Some((_, bytes)) = f.files.files.iter().find(|(n, _)| n == name) {
                    figures.add(&format!("{}-{name}", f.experiment.name()), bytes.clone());
                }
            }
        }
        figures.commit(&docs.join("figures"))?;
        Ok(Docs::Written(docs.to_path_buf()))
    }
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
        Body::Incomplete(i) => i.verdict(),
    }
}

/// Which of the paper's published tables the experiment reproduces number
/// by number, and under which reading ("-" for an experiment without one).
fn reproduced(body: &Body) -> String {
    let readings = |r: &[String]| r.iter().map(|r| format!("`{r}`")).collect::<Vec<_>>().join(", ");
    match body {
        Body::Period(p) => {
            let found = p.tab3_reproduced();
            if found.is_empty() {
                "Table tab3: under no reading".to_string()
            } else {
                format!("Table tab3, all 20 numbers, under {}", readings(&found))
            }
        }
        Body::Gap(g) => g.reproduced(),
        _ => "-".to_string(),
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

fn read_times(path: &Path) -> Result<Vec<TimeRow>, LabError> {
    let text = match fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(LabError::io(format!("cannot read {}", path.display()), e)),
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
    s.push_str(match links {
        Links::Docs => {
            "Generated by `rhgame reproduce`; do not edit by hand. Regenerate it (and `docs/figures/`) with\n\n\
             ```sh\n\
             cargo run --release -- reproduce all --quick --out /tmp/repro-quick --docs docs   # records the quick \
             time\n\
             cargo run --release -- reproduce all --out repro --docs docs\n\
             ```\n\n"
        }
        Links::OutDir => {
            "Generated by `rhgame reproduce`. Run it again, here or anywhere, with\n\n\
             ```sh\n\
             rhgame reproduce all --out repro          # every experiment in full\n\
             rhgame reproduce all --quick --out repro  # a smaller sample, in a fraction of the time\n\
             ```\n\n"
        }
    });
    s.push_str(
        "Every parameter, given by the paper or chosen here, is in the experiment's files under \
         `examples/paper/` (comments say which); the numbers below are computed from the data in \
         `repro/NAME/*.csv`, and so are the verdicts. Each experiment sets what the paper's text states \
         about its tables and figures beside what rhgame computes.\n\n",
    );
    let mut overview = Table::new(&["experiment", "paper", "verdict", "published numbers reproduced"]);
    for f in done {
        let name = f.experiment.name();
        overview.push(vec![
            format!("[`{name}`](#{name})"),
            f.experiment.paper().to_string(),
            verdict(&f.body).word.to_string(),
            reproduced(&f.body),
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
    for f in done {
        let name = f.experiment.name();
        let _ = writeln!(s, "## {name}\n\n{}.\n", f.experiment.paper());
        let section = match &f.body {
            Body::Gap(g) => g.section(links),
            Body::Weights(w) => w.section(links),
            Body::Initial(i) => i.section(links),
            Body::Clusters(c) => c.section(links),
            Body::Horizon(h) | Body::Period(h) => h.section(links),
            Body::Nonuniform(n) => n.section(links),
            Body::Incomplete(i) => i.section(links),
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
    let mut gap_models: Vec<String> = Vec::new();
    for f in done {
        match &f.body {
            Body::Gap(g) => {
                gap = Some(g);
                gap_models = f.readings.iter().map(|r| r.label.clone()).collect();
            }
            Body::Horizon(h) => horizon = Some(h),
            Body::Period(p) => period = Some(p),
            _ => {}
        }
    }
    let models: Vec<Reading> = done.iter().find(|f| !f.experiment.reading_files().is_empty())?.readings.clone();
    // A row per reading: each of the model by beta_strong where horizon or
    // period ran (gap has no beta reading: its score is its model's), those
    // of horizon first, then those only period ran.
    let mut rows: Vec<(String, String)> = Vec::new();
    for study in [horizon, period].into_iter().flatten() {
        for r in study.readings() {
            if let Some(model) = study.model_label(&r).filter(|_| !rows.iter().any(|(_, x)| *x == r)) {
                rows.push((model, r));
            }
        }
    }
    if rows.is_empty() {
        rows = models.iter().map(|m| (m.label.clone(), m.label.clone())).collect();
    }
    let mut header = vec!["reading"];
    header.extend(gap.map(|_| "gap"));
    header.extend(horizon.map(|_| "horizon"));
    header.extend(period.map(|_| "period"));
    header.push("all");
    let mut scored = Vec::with_capacity(rows.len());
    for (model, reading) in &rows {
        let ran = |study: &horizon::Study| study.readings().contains(reading);
        let mut cells: Vec<Option<(usize, usize)>> = Vec::new();
        cells.extend(gap.map(|g| gap_models.contains(model).then(|| g.score(model))));
        cells.extend(horizon.map(|h| ran(h).then(|| h.score(reading))));
        cells.extend(period.map(|p| ran(p).then(|| p.score(reading))));
        // A reading that not every experiment ran is shown, not ranked.
        let all = cells.iter().try_fold((0, 0), |acc, c| c.map(|c| (acc.0 + c.0, acc.1 + c.1)));
        scored.push((reading.clone(), cells, all));
    }
    let best = scored.iter().filter_map(|s| s.2).map(|a| a.0).max().unwrap_or(0);
    let leaders: Vec<String> =
        scored.iter().filter(|s| s.2.is_some_and(|a| a.0 == best)).map(|s| s.0.clone()).collect();
    let mut t = Table::new(&header);
    let score = |c: &Option<(usize, usize)>| c.map_or_else(|| "-".to_string(), |(h, n)| format!("{h} of {n}"));
    for (reading, cells, all) in &scored {
        let name = if leaders.contains(reading) { format!("**{reading}**") } else { reading.clone() };
        let mut row = vec![name];
        row.extend(cells.iter().chain([all]).map(score));
        t.push(row);
    }
    let total = scored.iter().find_map(|s| s.2).map_or(0, |a| a.1);
    let sentence = format!(
        "**Best reading:** of the paper's {total} statements checked in {}, most ({best}) hold under {}{}.",
        table::and_list(&header[1..header.len() - 1]),
        horizon::list(&leaders),
        if leaders.len() > 1 { format!(", a tie of {} readings", leaders.len()) } else { String::new() }
    );
    let notes = [("horizon", horizon), ("period", period)]
        .into_iter()
        .filter_map(|(name, study)| Some(statement_notes(name, study?)))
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
        "`period` runs one more reading, the tab3 calibration, under which it reproduces the 20 numbers of \
         Table tab3 (see its section); the other experiments do not run it (\"-\"), so it is shown but not \
         ranked. The statements are the ones checked in each experiment's section; a reading's score is how \
         many of them hold.\n\n",
    );
    s.push_str(&t.markdown());
    let _ = writeln!(s, "\n{sentence}\n");
    s.push_str(&notes);
    Some((s, sentence))
}

/// The statements of `study` (experiment `name`) that hold under no
/// reading, and those that hold under some reading but under none of the
/// defaults: a list, or nothing.
fn statement_notes(name: &str, study: &horizon::Study) -> String {
    let all: Vec<(String, Vec<horizon::Check>)> =
        study.readings().into_iter().map(|r| (r.clone(), study.checks(&r))).collect();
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
    use super::context::{BUILT_IN, built_in};
    use super::*;

    #[test]
    fn names_select_experiments_in_paper_order() {
        let names = |v: &[&str]| select(&v.iter().map(ToString::to_string).collect::<Vec<_>>());
        assert_eq!(names(&[]).unwrap(), ALL);
        assert_eq!(names(&["all"]).unwrap(), ALL);
        assert_eq!(names(&["period", "gap", "gap"]).unwrap(), [Experiment::Gap, Experiment::Period]);
        let err = names(&["gap", "gaps"]).unwrap_err().to_string();
        assert!(err.contains("unknown experiment `gaps`"), "{err}");
        assert!(
            err.contains("gap, weights, initial, clusters, horizon, period, nonuniform, incomplete (or all)"),
            "{err}"
        );
    }

    #[test]
    fn every_experiment_file_is_built_in() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/paper");
        let mut on_disk: Vec<String> = fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
            .collect();
        on_disk.sort();
        let mut built: Vec<String> = BUILT_IN.iter().map(|(n, _)| (*n).to_string()).collect();
        built.sort();
        assert_eq!(built, on_disk);
        assert!(built_in("nope.toml").1.is_err());
    }
}
