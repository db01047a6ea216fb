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
//! `--quick` runs 50 random initial states instead of the sweep files'
//! 1000 (`horizon`, `period`) and the odd whole ratios 1, 3, ..., 11
//! instead of every 0.5 (`clusters`); the other experiments are small and
//! run in full.

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result};
use clap::Args;
use rhgame::Sweep;
use rhgame::report::count;
use rhgame::rolling::Run;
use rhgame::sweep::InitialStates;

use crate::InputError;
use crate::output::Output;
use crate::progress::{self, ProgressBar};

mod clusters;
mod gap;
mod horizon;
mod initial;
mod table;
mod weights;

use table::{Table, Verdict};

/// Arguments of `rhgame reproduce`.
#[derive(Debug, Args)]
pub struct ReproduceArgs {
    /// Experiments to run: gap, weights, initial, clusters, horizon, period,
    /// or all (the default).
    #[arg(value_name = "NAME")]
    names: Vec<String>,
    /// Directory for the results: DIR/NAME/ per experiment and
    /// DIR/REPRODUCTION.md.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Fewer random initial states (50) and a coarser clusters grid: a
    /// check that everything runs, in well under two minutes.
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
}

const ALL: [Experiment; 6] = [
    Experiment::Gap,
    Experiment::Weights,
    Experiment::Initial,
    Experiment::Clusters,
    Experiment::Horizon,
    Experiment::Period,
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

/// The experiments' files as they are in the repository's `examples/paper/`,
/// built into the binary so that `rhgame reproduce` runs from any directory.
const BUILT_IN: [(&str, &str); 14] = [
    ("gap.toml", include_str!("../../../../examples/paper/gap.toml")),
    ("gap.sweep.toml", include_str!("../../../../examples/paper/gap.sweep.toml")),
    ("weights.toml", include_str!("../../../../examples/paper/weights.toml")),
    ("weights.sweep.toml", include_str!("../../../../examples/paper/weights.sweep.toml")),
    ("weights-aij.sweep.toml", include_str!("../../../../examples/paper/weights-aij.sweep.toml")),
    ("initial.toml", include_str!("../../../../examples/paper/initial.toml")),
    ("initial.sweep.toml", include_str!("../../../../examples/paper/initial.sweep.toml")),
    ("clusters.toml", include_str!("../../../../examples/paper/clusters.toml")),
    ("clusters.sweep.toml", include_str!("../../../../examples/paper/clusters.sweep.toml")),
    ("horizon.toml", include_str!("../../../../examples/paper/horizon.toml")),
    ("horizon.sweep.toml", include_str!("../../../../examples/paper/horizon.sweep.toml")),
    ("period.sweep.toml", include_str!("../../../../examples/paper/period.sweep.toml")),
    ("horizon-path.toml", include_str!("../../../../examples/paper/horizon-path.toml")),
    ("horizon-path.sweep.toml", include_str!("../../../../examples/paper/horizon-path.sweep.toml")),
];

/// The built-in copy of experiment file `name`, with the name it goes by in
/// messages.
fn built_in(name: &str) -> (String, std::io::Result<String>) {
    let label = format!("examples/paper/{name} (built in)");
    let text = BUILT_IN.iter().find(|(n, _)| *n == name).map(|(_, t)| (*t).to_string()).ok_or_else(|| {
        std::io::Error::new(std::io::ErrorKind::NotFound, "not one of the experiment files built into rhgame")
    });
    (label, text)
}

/// What every experiment gets: where its files are (`None`: built in),
/// the mode, a progress bar.
pub(crate) struct Ctx {
    examples: Option<PathBuf>,
    quick: bool,
    bar: ProgressBar,
}

impl Ctx {
    /// Loads sweep file `name` (from the examples directory, or built in),
    /// with 50 initial states in quick mode.
    fn sweep(&self, name: &str) -> Result<Sweep> {
        let mut sweep = if let Some(dir) = &self.examples {
            Sweep::load(&dir.join(name))?
        } else {
            let (file, text) = built_in(name);
            let text = text.map_err(|e| InputError(format!("{file}: {e}")))?;
            Sweep::from_toml_str_with_base(&text, &file, built_in)?
        };
        if self.quick {
            if let InitialStates::Random { count, .. } = &mut sweep.states {
                *count = (*count).min(QUICK_STATES);
            }
        }
        Ok(sweep)
    }

    /// Runs every case of `sweep` and reduces each run, in case order.
    fn runs<T, F>(&self, sweep: &Sweep, reduce: F) -> Result<Vec<T>>
    where
        T: Send,
        F: Fn(u64, &rhgame::Scenario, &Run) -> T + Sync,
    {
        let cases: Vec<u64> = (0..sweep.cases()).collect();
        self.bar.inc_length(cases.len() as u64);
        let out = sweep
            .map_runs(&cases, |case, scenario, run| {
                let value = reduce(case, scenario, run);
                self.bar.inc(1);
                value
            })
            .with_context(|| sweep.file.clone())?;
        Ok(out)
    }
}

/// Initial states per grid point in quick mode.
const QUICK_STATES: u64 = 50;

/// The files an experiment writes into DIR/NAME/, and which PNGs the
/// report shows.
#[derive(Default)]
pub(crate) struct Files {
    files: Vec<(String, Vec<u8>)>,
    figures: Vec<String>,
}

impl Files {
    fn add(&mut self, name: &str, bytes: Vec<u8>) {
        self.files.push((name.to_string(), bytes));
    }

    fn table(&mut self, name: &str, table: &Table) -> Result<()> {
        self.add(name, table.csv()?);
        Ok(())
    }

    /// `NAME.svg` and `NAME.png`; the PNG goes into the report.
    fn chart(&mut self, name: &str, chart: &rhgame_plot::Chart) -> Result<()> {
        self.add(&format!("{name}.svg"), chart.svg()?.into_bytes());
        self.add(&format!("{name}.png"), chart.png()?);
        self.figures.push(format!("{name}.png"));
        Ok(())
    }
}

/// How the report links to figures.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Links {
    /// DIR/REPRODUCTION.md: `NAME/file.png`.
    OutDir,
    /// DOCS/REPRODUCTION.md: `figures/NAME-file.png`.
    Docs,
}

impl Links {
    pub(crate) fn path(self, experiment: &str, file: &str) -> String {
        match self {
            Links::OutDir => format!("{experiment}/{file}"),
            Links::Docs => format!("figures/{experiment}-{file}"),
        }
    }

    /// A Markdown image of figure `file` (a PNG name) of `experiment`.
    pub(crate) fn image(self, experiment: &str, file: &str, alt: &str) -> String {
        format!("![{alt}]({})", self.path(experiment, file))
    }
}

/// Figures side by side, `cols` to a row, each captioned: a Markdown
/// table of images (GitHub scales them to the column width).
pub(crate) fn image_grid(links: Links, experiment: &str, figures: &[(String, String)], cols: usize) -> String {
    let cols = cols.max(1);
    let mut s = format!("|{}\n|{}\n", " |".repeat(cols), "---|".repeat(cols));
    for row in figures.chunks(cols) {
        s.push('|');
        for (file, caption) in row {
            let _ = write!(s, " {caption}<br>{} |", links.image(experiment, file, caption));
        }
        s.push_str(&" |".repeat(cols - row.len()));
        s.push('\n');
    }
    s
}

/// An experiment's results, kept for the report.
enum Body {
    Gap(gap::Gap),
    Weights(weights::Weights),
    Initial(initial::Initial),
    Clusters(clusters::Clusters),
    Horizon(horizon::Study),
    Period(horizon::Study),
}

struct Finished {
    experiment: Experiment,
    files: Files,
    body: Body,
    seconds: f64,
    runs: u64,
}

fn body_of(e: Experiment, ctx: &Ctx, files: &mut Files) -> Result<Body> {
    Ok(match e {
        Experiment::Gap => Body::Gap(gap::run(ctx, files)?),
        Experiment::Weights => Body::Weights(weights::run(ctx, files)?),
        Experiment::Initial => Body::Initial(initial::run(ctx, files)?),
        Experiment::Clusters => Body::Clusters(clusters::run(ctx, files)?),
        Experiment::Horizon => Body::Horizon(horizon::run(ctx, files, horizon::Kind::Horizon)?),
        Experiment::Period => Body::Period(horizon::run(ctx, files, horizon::Kind::Period)?),
    })
}

fn run_one(e: Experiment, examples: Option<&Path>, quick: bool, quiet: bool) -> Result<Finished> {
    // The total grows as the experiment loads its sweeps.
    let bar = progress::bar(0, "runs", quiet);
    bar.set_prefix(format!("{:>8} ", e.name()));
    let ctx = Ctx { examples: examples.map(Path::to_path_buf), quick, bar };
    let clock = Instant::now();
    let mut files = Files::default();
    let body = body_of(e, &ctx, &mut files);
    let runs = ctx.bar.position();
    ctx.bar.finish_and_clear();
    let body = body?;
    Ok(Finished { experiment: e, files, body, seconds: clock.elapsed().as_secs_f64(), runs })
}

/// `rhgame reproduce`.
pub fn reproduce(args: &ReproduceArgs) -> Result<()> {
    let experiments = select(&args.names)?;
    if args.docs.is_some() && experiments != ALL {
        return Err(InputError(
            "--docs writes the whole report and needs every experiment: use `rhgame reproduce all --docs DIR`"
                .to_string(),
        )
        .into());
    }
    if let Some(dir) = args.examples.as_ref().filter(|d| !d.is_dir()) {
        return Err(InputError(format!(
            "--examples {}: not a directory; pass the directory of gap.sweep.toml and the other experiment \
             files, or leave --examples out to use the built-in copies",
            dir.display()
        ))
        .into());
    }
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(n) = args.threads {
        pool = pool.num_threads(usize::from(n));
    }
    let pool = pool.build().context("cannot start worker threads")?;
    let threads = pool.current_num_threads();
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
        let finished = pool.install(|| run_one(e, args.examples.as_deref(), args.quick, args.quiet))?;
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
    println!(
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
        println!("  {}: {}: {}", f.experiment.name(), v.word, v.text);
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
            println!("recorded the quick run's time in {}", times_path.display());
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
            println!("wrote {}/REPRODUCTION.md and {}/figures/", docs.display(), docs.display());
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
            "\n(On a machine shared with other work the times vary; `--quick` must stay under 2 minutes and \
             the full run under 10 minutes on 2 cores.)\n\n",
        );
    }
    s.push_str("Per experiment, this run:\n\n| experiment | runs | seconds |\n|---|---|---|\n");
    for f in done {
        let seconds = timing.per.iter().find(|(e, _)| *e == f.experiment).map_or(0.0, |p| p.1);
        let _ = writeln!(s, "| {} | {} | {seconds:.1} |", f.experiment.name(), f.runs);
    }
    s.push('\n');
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
        };
        s.push_str(&section);
        s.push('\n');
    }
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
        assert!(err.contains("gap, weights, initial, clusters, horizon, period (or all)"), "{err}");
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
