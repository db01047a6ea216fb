//! `rhgame report`: the interactive HTML report of a run directory
//! (`report.html`), and the report `rhgame run --report` writes beside
//! the run's files, the same page for the same run; and the report of a
//! sweep directory (recognised by its `sweep.json`): the page of its
//! `aggregate.csv` ([`rhgame_plot::sweep_report_html`]), linking the case
//! reports `rhgame sweep --case-reports` wrote under `cases/`.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;
use rhgame::Scenario;
use rhgame::Shard;
use rhgame::format::files;
use rhgame::rolling::Run;
use rhgame::sweep::results::Manifest;
use rhgame_lab::output::Output;
use rhgame_plot::{FileText, ReportData, RunFiles, SweepReportData};

use crate::sweep_dir::{CASES_DIR, MANIFEST, case_dir, read_manifest};

use crate::input::InputError;
use crate::stdout::outln;

/// The report's file name in a run directory.
pub const REPORT: &str = "report.html";

/// Arguments of `rhgame report`.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// A run directory, as `rhgame run --out DIR` writes it, or a sweep
    /// directory, as `rhgame sweep --out DIR` writes it (with sweep.json):
    /// the page of its aggregate.csv, linking the reports of the cases
    /// written with `--case-reports`.
    dir: PathBuf,
    /// Where to write the report (default: DIR/report.html).
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

/// The text of a scenario file, for the report to show.
///
/// # Errors
/// [`InputError`] naming the file that cannot be read.
pub fn scenario_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path)
        .map_err(|e| InputError(format!("{}: cannot read the scenario file: {e}", path.display())).into())
}

/// The report of `run`, a run of `scenario` whose file (named `file` in
/// summary.json) reads `text`, as `rhgame run --report` writes it.
#[must_use]
pub fn of_run(file: &str, text: &str, scenario: &Scenario, run: &Run) -> Vec<u8> {
    rhgame_plot::report_html(&ReportData::from_run(file, text, scenario, run)).into_bytes()
}

/// Reads a file of the run directory `dir`.
fn read(dir: &Path, name: &str) -> Result<String> {
    let path = dir.join(name);
    std::fs::read_to_string(&path).map_err(|e| {
        let why = if e.kind() == std::io::ErrorKind::NotFound {
            format!("not found: {} is not a run directory (`rhgame run SCENARIO --out DIR` writes one)", dir.display())
        } else {
            format!("cannot read it: {e}")
        };
        InputError(format!("{}: {why}", path.display())).into()
    })
}

/// The scenario file a run directory's summary names: relative to the
/// directory when it is there (a case directory of a sweep names its own
/// `scenario.toml`), else as given (relative to the current directory).
fn scenario_path(dir: &Path, named: &str) -> PathBuf {
    let path = Path::new(named);
    let beside = dir.join(path);
    if path.is_relative() && beside.is_file() { beside } else { path.to_path_buf() }
}

/// The page of the run directory `dir`.
fn run_page(dir: &Path) -> Result<String> {
    let (summary_name, steps_name, trajectory_name) =
        (dir.join(files::SUMMARY), dir.join(files::STEPS), dir.join(files::TRAJECTORY));
    let summary_text = read(dir, files::SUMMARY)?;
    let steps_text = read(dir, files::STEPS)?;
    let trajectory_text = read(dir, files::TRAJECTORY)?;
    let summary_name = summary_name.display().to_string();
    let summary = rhgame_plot::read_summary(FileText { name: &summary_name, text: &summary_text })?;
    let path = scenario_path(dir, &summary.scenario);
    let scenario = Scenario::load(&path)
        .with_context(|| format!("{summary_name}: the run's scenario file {} (key `scenario`)", summary.scenario))?;
    let text = scenario_text(&path)?;
    let (steps_name, trajectory_name) = (steps_name.display().to_string(), trajectory_name.display().to_string());
    let run_files = RunFiles {
        summary: FileText { name: &summary_name, text: &summary_text },
        steps: FileText { name: &steps_name, text: &steps_text },
        trajectory: FileText { name: &trajectory_name, text: &trajectory_text },
    };
    let data = ReportData::from_files(&scenario, &text, &run_files)?;
    Ok(rhgame_plot::report_html(&data))
}

/// How a page in the directory `from` links to the directory `to`: a
/// relative path ending in `/`, empty when they are the same; the absolute
/// path of `to` when `from` does not exist yet.
fn link_prefix(from: &Path, to: &Path) -> String {
    let (Ok(from), Ok(to)) = (std::fs::canonicalize(from), std::fs::canonicalize(to)) else {
        let to = std::fs::canonicalize(to).unwrap_or_else(|_| to.to_path_buf());
        return format!("{}/", to.display());
    };
    let (a, b): (Vec<_>, Vec<_>) = (from.components().collect(), to.components().collect());
    let common = a.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let mut parts: Vec<String> = vec!["..".to_string(); a.len() - common];
    parts.extend(b[common..].iter().map(|c| c.as_os_str().to_string_lossy().into_owned()));
    parts.iter().flat_map(|p| [p.as_str(), "/"]).collect()
}

/// The page of the sweep directory `dir` of `manifest`, to be written into
/// the directory `page_dir`.
fn sweep_page(dir: &Path, manifest: &Manifest, page_dir: &Path) -> Result<String> {
    if manifest.shard != Shard::WHOLE.to_string() {
        return Err(InputError(format!(
            "{}: holds shard {} of the sweep, which has no {}; join the shards with `rhgame merge --out DIR \
             SHARD_DIR...` and report DIR",
            dir.display(),
            manifest.shard,
            files::AGGREGATE
        ))
        .into());
    }
    let table = crate::plot::read_aggregate(dir)?;
    let sweep_text = std::fs::read_to_string(&manifest.sweep).map_err(|e| {
        format!("cannot read {}: {e}; sweep.json names the sweep file as given to rhgame sweep", manifest.sweep)
    });
    let aggregate = dir.join(files::AGGREGATE).display().to_string();
    let mut data = SweepReportData::from_aggregate(&table, &aggregate, manifest, sweep_text)?;
    let prefix = link_prefix(page_dir, dir);
    let cases_dir = dir.join(CASES_DIR);
    let mut cases: Vec<u64> = match std::fs::read_dir(&cases_dir) {
        Ok(entries) => entries
            .filter_map(|e| e.ok()?.file_name().to_str()?.parse::<u64>().ok())
            .filter(|&c| c < manifest.cases && case_dir(dir, c).join(REPORT).is_file())
            .collect(),
        Err(_) => Vec::new(),
    };
    cases.sort_unstable();
    for case in cases {
        data.link(case / manifest.states, case, format!("{prefix}{CASES_DIR}/{case}/{REPORT}"));
    }
    Ok(rhgame_plot::sweep_report_html(&data))
}

/// Writes the report of the run or sweep directory `args.dir`.
pub fn report(args: &ReportArgs) -> Result<()> {
    let dir = &args.dir;
    if !dir.is_dir() {
        return Err(
            InputError(format!("{}: not a directory (a run or sweep directory is wanted)", dir.display())).into()
        );
    }
    let target = args.out.clone().unwrap_or_else(|| dir.join(REPORT));
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| InputError(format!("--out {}: not a file name", target.display())))?;
    let parent = target.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let html = if let Some(manifest) = read_manifest(dir)? {
        sweep_page(dir, &manifest, parent)?
    } else if dir.join(files::SUMMARY).exists() {
        run_page(dir)?
    } else {
        return Err(InputError(format!(
            "{}: neither a run directory (no {}, as `rhgame run SCENARIO --out DIR` writes) nor a sweep directory \
             (no {}, as `rhgame sweep SWEEP --out DIR` writes)",
            dir.display(),
            files::SUMMARY,
            MANIFEST
        ))
        .into());
    };
    let mut out = Output::default();
    out.add(&name, html.into_bytes());
    out.commit(parent)?;
    outln!("wrote {}", target.display())?;
    Ok(())
}
