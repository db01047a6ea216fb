//! `rhgame sweep` and `rhgame merge`: run the cases of a sweep on every
//! core, resumably, optionally one shard of many; join shards.
//!
//! A sweep directory holds `sweep.json` (the [`Manifest`]: which sweep
//! and shard), `journal.csv` (one line per finished case, appended and
//! written out as each case finishes, in any order) and, once every case
//! of the shard is in the journal, the result files rendered from it. A
//! rerun reads the journal, drops a torn last line and runs only the
//! missing cases; a directory of another sweep is refused.

use std::collections::HashSet;
use std::fs::{self, File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, PoisonError};
use std::time::Instant;

use anyhow::{Context, Result};
use clap::Args;
use rhgame::format::files;
use rhgame::solver::Monitor;
use rhgame::sweep::results::{self, CaseResult, Manifest};
use rhgame::{Shard, Sweep, SweepError};

use crate::progress::{self, ProgressBar};
use crate::stdout::outln;
use crate::sweep_dir::{MANIFEST, read_manifest};
use rhgame_lab::output::Output;

const JOURNAL: &str = "journal.csv";

/// Arguments of `rhgame sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// The sweep file (TOML): a base scenario, axes, initial states.
    sweep: PathBuf,
    /// Directory for the journal and the result files (rerun the same
    /// command to resume).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Worker threads (default: every core).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
    threads: Option<u16>,
    /// Run only the cases whose index mod N is I, 0 <= I < N.
    #[arg(long, value_name = "I/N")]
    shard: Option<String>,
    /// No progress bar on stderr.
    #[arg(long)]
    quiet: bool,
    /// Also write the run directory of these cases, DIR/cases/C/ with the
    /// case's scenario.toml and its report.html, as `rhgame run
    /// scenario.toml --out . --report` writes it there: case numbers of
    /// cases.csv separated by commas, or `first` (initial state 0 of every
    /// grid point); at most 1000.
    #[arg(long, value_name = "CASES", value_parser = crate::case_reports::parse)]
    case_reports: Option<crate::case_reports::CaseList>,
}

/// Arguments of `rhgame merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// Directory for the merged results.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// The shard directories (`rhgame sweep --shard I/N --out SHARD_DIR`).
    #[arg(required = true, value_name = "SHARD_DIR")]
    shards: Vec<PathBuf>,
}

fn results_error(path: &Path, message: String) -> SweepError {
    SweepError::Results { path: path.display().to_string(), message }
}

/// The journal of `dir`, or an empty one.
fn read_journal(dir: &Path, manifest: &Manifest) -> Result<results::Journal> {
    let path = dir.join(JOURNAL);
    let text = match fs::read_to_string(&path) {
        Ok(text) => text,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
        Err(e) => return Err(e).with_context(|| format!("cannot read {}", path.display())),
    };
    Ok(results::parse_journal(&text, &path.display().to_string(), manifest)?)
}

/// Checks that `dir` is new or holds this very shard of this sweep, and
/// writes the manifest if it is new.
fn prepare(dir: &Path, manifest: &Manifest) -> Result<()> {
    match read_manifest(dir)? {
        Some(old) if old.fingerprint != manifest.fingerprint => Err(results_error(
            dir,
            format!(
                "holds results of another sweep (from {}, fingerprint {}, not {}): the sweep file, its base \
                 scenario or the rhgame version has changed; use another --out directory, or remove this one \
                 to start over",
                old.sweep, old.fingerprint, manifest.fingerprint
            ),
        )
        .into()),
        Some(old) if old.shard != manifest.shard => Err(results_error(
            dir,
            format!(
                "holds shard {} of this sweep, not {}; rerun with --shard {} or use another --out directory",
                old.shard, manifest.shard, old.shard
            ),
        )
        .into()),
        Some(_) => Ok(()),
        None if dir.join(JOURNAL).exists() => Err(results_error(
            dir,
            format!("has a {JOURNAL} but no {MANIFEST}: not a sweep directory; use another --out directory"),
        )
        .into()),
        None => {
            let mut out = Output::default();
            out.add(MANIFEST, manifest.to_json().into_bytes());
            out.commit(dir)?;
            Ok(())
        }
    }
}

/// Opens the journal for appending, first cutting off a torn last line.
fn open_journal(dir: &Path, journal: &results::Journal) -> Result<File> {
    let path = dir.join(JOURNAL);
    let file = OpenOptions::new()
        .create(true)
        .append(true)
        .open(&path)
        .with_context(|| format!("cannot open {}", path.display()))?;
    if journal.torn {
        file.set_len(journal.complete_len as u64).with_context(|| format!("cannot repair {}", path.display()))?;
    }
    Ok(file)
}

/// Runs `cases` on `threads` workers (0: every core), appending each
/// result to `journal` as it finishes.
fn run_cases(sweep: &Sweep, cases: &[u64], threads: usize, journal: File, quiet: bool) -> Result<()> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().context("cannot start worker threads")?;
    let journal = Mutex::new(journal);
    let monitor = Monitor::new();
    progress::with_node_rate(cases.len() as u64, "cases", quiet, &monitor, |bar| {
        pool.install(|| run_all(sweep, cases, &journal, &monitor, bar))
    })
}

/// Runs `cases`, appending each result to `journal` as it finishes. When
/// cases fail, the error is the lowest-numbered failing case's, whatever
/// the thread count ([`rhgame::sweep::runs::try_map_cases`]).
fn run_all(sweep: &Sweep, cases: &[u64], journal: &Mutex<File>, monitor: &Monitor, bar: &ProgressBar) -> Result<()> {
    rhgame::sweep::runs::try_map_cases(cases, |case| -> Result<()> {
        let result = sweep.run_case_monitored(case, Some(monitor)).with_context(|| {
            let (point, state) = sweep.locate(case);
            format!("{}: case {case} (grid point {point}: {}; state {state})", sweep.file, sweep.describe_point(point))
        })?;
        let line = result.journal_line();
        // One write per line: a kill can tear only the last line.
        journal
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .write_all(line.as_bytes())
            .context("cannot write the journal")?;
        bar.inc(1);
        Ok(())
    })
    .map(drop)
    .map_err(|(_, err)| err)
}

/// Writes the result files of `records` (sorted by case) into `dir`; the
/// aggregate only for a whole sweep. With `journal`, also rewrites the
/// manifest and the journal (a merged directory is a sweep directory).
fn write_results(dir: &Path, manifest: &Manifest, records: &[CaseResult], journal: bool) -> Result<Vec<&'static str>> {
    let mut out = Output::default();
    let mut names = Vec::new();
    let mut add = |name: &'static str, bytes: Vec<u8>| {
        out.add(name, bytes);
        names.push(name);
    };
    if journal {
        add(MANIFEST, manifest.to_json().into_bytes());
        add(JOURNAL, records.iter().map(CaseResult::journal_line).collect::<String>().into_bytes());
    }
    let mut cases = Vec::new();
    results::write_cases_csv(&mut cases, manifest, records)?;
    add(files::CASES, cases);
    if manifest.shard == Shard::WHOLE.to_string() {
        let mut aggregate = Vec::new();
        results::write_aggregate_csv(&mut aggregate, manifest, records)?;
        add(files::AGGREGATE, aggregate);
    }
    let mut timings = Vec::new();
    results::write_timings_csv(&mut timings, records)?;
    add(files::TIMINGS, timings);
    out.commit(dir)?;
    Ok(names)
}

/// `rhgame sweep`.
pub fn sweep(args: &SweepArgs) -> Result<()> {
    let shard = match &args.shard {
        Some(spec) => spec.parse::<Shard>()?,
        None => Shard::WHOLE,
    };
    let sweep = Sweep::load(&args.sweep)?;
    for w in &sweep.file_warnings {
        eprintln!("rhgame: warning: {}: {w}", sweep.file);
    }
    for w in sweep.warnings.iter().take(5) {
        eprintln!("rhgame: warning: {}: {w}", sweep.base);
    }
    if sweep.warnings.len() > 5 {
        eprintln!("rhgame: warning: {}: ... and {} more warnings", sweep.base, sweep.warnings.len() - 5);
    }
    let reports = match &args.case_reports {
        Some(list) => list.cases(&sweep)?.into_iter().filter(|&c| shard.contains(c)).collect(),
        None => Vec::new(),
    };
    let manifest = Manifest::new(&sweep, shard);
    prepare(&args.out, &manifest)?;
    let journal = read_journal(&args.out, &manifest)?;
    let done: HashSet<u64> = journal.records.iter().map(|r| r.case).collect();
    let todo: Vec<u64> = shard.cases(sweep.cases()).filter(|c| !done.contains(c)).collect();
    let file = open_journal(&args.out, &journal)?;
    let threads = args.threads.map_or(0, usize::from);
    let clock = Instant::now();
    run_cases(&sweep, &todo, threads, file, args.quiet)?;
    let seconds = clock.elapsed().as_secs_f64();

    // Render from the journal as written, so a resumed run, a single run
    // and merged shards give the same bytes.
    let mut records = read_journal(&args.out, &manifest)?.records;
    records.sort_by_key(|r| r.case);
    let expected = shard.cases(sweep.cases()).count();
    if records.len() != expected {
        anyhow::bail!("{}: {} of {expected} cases are in the journal after the run", args.out.display(), records.len());
    }
    let names = write_results(&args.out, &manifest, &records, false)?;
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().context("cannot start worker threads")?;
    let reports_written = pool.install(|| crate::case_reports::write(&sweep, &args.out, &reports))?;

    let shard_note = if shard == Shard::WHOLE { String::new() } else { format!("; shard {shard}: {expected} cases") };
    outln!(
        "{}: {} grid points x {} initial states = {} cases{shard_note}",
        sweep.file,
        sweep.points.len(),
        sweep.states.count(),
        sweep.cases()
    )?;
    #[expect(clippy::cast_precision_loss, reason = "a rate for people")]
    let rate = todo.len() as f64 / seconds.max(1e-9);
    outln!(
        "  ran {} cases in {seconds:.3} s ({rate:.1} cases/s, {} threads); {} were already done",
        todo.len(),
        if threads == 0 { rayon::current_num_threads() } else { threads },
        done.len()
    )?;
    outln!("  wrote {}/{{{}}}", args.out.display(), names.join(", "))?;
    if !reports.is_empty() {
        outln!(
            "  case reports: {} of {} written into {}/{}/C/ ({} were there already)",
            reports_written,
            reports.len(),
            args.out.display(),
            crate::sweep_dir::CASES_DIR,
            reports.len() - reports_written
        )?;
    }
    if shard != Shard::WHOLE {
        outln!("  when every shard is done: rhgame merge --out DIR SHARD_DIR...")?;
    }
    Ok(())
}

/// `rhgame merge`.
pub fn merge(args: &MergeArgs) -> Result<()> {
    let mut parts = Vec::with_capacity(args.shards.len());
    for dir in &args.shards {
        let manifest = read_manifest(dir)?.ok_or_else(|| {
            results_error(dir, format!("no {MANIFEST}: not a sweep directory (written by `rhgame sweep --out`)"))
        })?;
        let journal = read_journal(dir, &manifest)?;
        parts.push((dir.display().to_string(), manifest, journal.records));
    }
    let (manifest, records) = results::merge(&parts)?;
    if let Some(old) = read_manifest(&args.out)? {
        if old.fingerprint != manifest.fingerprint {
            return Err(results_error(
                &args.out,
                format!(
                    "holds results of another sweep (fingerprint {}, not {}); use another --out directory",
                    old.fingerprint, manifest.fingerprint
                ),
            )
            .into());
        }
    }
    let names = write_results(&args.out, &manifest, &records, true)?;
    outln!("merged {} shard directories: {} cases of {}", args.shards.len(), records.len(), manifest.sweep)?;
    outln!("  wrote {}/{{{}}}", args.out.display(), names.join(", "))?;
    Ok(())
}
