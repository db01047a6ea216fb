//! `rhgame report`: the interactive HTML report of a run directory
//! (`report.html`), and the report `rhgame run --report` writes beside
//! the run's files, the same page for the same run.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;
use rhgame::Scenario;
use rhgame::format::files;
use rhgame::rolling::Run;
use rhgame_lab::output::Output;
use rhgame_plot::{FileText, ReportData, RunFiles};

use crate::input::InputError;
use crate::stdout::outln;

/// The report's file name in a run directory.
pub const REPORT: &str = "report.html";

/// Arguments of `rhgame report`.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// A run directory, as `rhgame run --out DIR` writes it.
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

/// Writes the report of the run directory `args.dir`.
pub fn report(args: &ReportArgs) -> Result<()> {
    let dir = &args.dir;
    if !dir.is_dir() {
        return Err(InputError(format!("{}: not a directory (a run directory is wanted)", dir.display())).into());
    }
    let (summary_name, steps_name, trajectory_name) =
        (dir.join(files::SUMMARY), dir.join(files::STEPS), dir.join(files::TRAJECTORY));
    let summary_text = read(dir, files::SUMMARY)?;
    let steps_text = read(dir, files::STEPS)?;
    let trajectory_text = read(dir, files::TRAJECTORY)?;
    let summary_name = summary_name.display().to_string();
    let summary = rhgame_plot::read_summary(FileText { name: &summary_name, text: &summary_text })?;
    let path = Path::new(&summary.scenario);
    let scenario = Scenario::load(path)
        .with_context(|| format!("{summary_name}: the run's scenario file {} (key `scenario`)", summary.scenario))?;
    let text = scenario_text(path)?;
    let (steps_name, trajectory_name) = (steps_name.display().to_string(), trajectory_name.display().to_string());
    let run_files = RunFiles {
        summary: FileText { name: &summary_name, text: &summary_text },
        steps: FileText { name: &steps_name, text: &steps_text },
        trajectory: FileText { name: &trajectory_name, text: &trajectory_text },
    };
    let data = ReportData::from_files(&scenario, &text, &run_files)?;
    let html = rhgame_plot::report_html(&data);
    let target = args.out.clone().unwrap_or_else(|| dir.join(REPORT));
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| InputError(format!("--out {}: not a file name", target.display())))?;
    let parent = target.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let mut out = Output::default();
    out.add(&name, html.into_bytes());
    out.commit(parent)?;
    outln!("wrote {}", target.display())?;
    Ok(())
}
