//! What every experiment of a reproduction works with: its sweep files
//! (from an examples directory, or built into the library), the mode and
//! readings it runs under with a progress bar ([`Ctx`]), the files it
//! writes ([`Files`]) and how the report links to its figures ([`Links`]).

use std::fmt::Write as _;
use std::fs;
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

use rhgame::Sweep;
use rhgame::rolling::Run;
use rhgame::sweep::InitialStates;

use super::readings::{self, Reading};
use super::table::Table;
use crate::LabError;
use crate::progress::{Bar, Progress};

/// The experiments' files as they are in the repository's `examples/paper/`,
/// built into the library so that a reproduction runs from any directory.
pub(crate) const BUILT_IN: [(&str, &str); 24] = [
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
    ("tab3.sweep.toml", include_str!("../../../../examples/paper/tab3.sweep.toml")),
    ("horizon-path.toml", include_str!("../../../../examples/paper/horizon-path.toml")),
    ("horizon-path.sweep.toml", include_str!("../../../../examples/paper/horizon-path.sweep.toml")),
    ("nonuniform-ten.sweep.toml", include_str!("../../../../examples/paper/nonuniform-ten.sweep.toml")),
    ("nonuniform-ten-period.sweep.toml", include_str!("../../../../examples/paper/nonuniform-ten-period.sweep.toml")),
    ("nonuniform-path.sweep.toml", include_str!("../../../../examples/paper/nonuniform-path.sweep.toml")),
    ("nonuniform-path-period.sweep.toml", include_str!("../../../../examples/paper/nonuniform-path-period.sweep.toml")),
    ("incomplete.toml", include_str!("../../../../examples/paper/incomplete.toml")),
    ("incomplete.sweep.toml", include_str!("../../../../examples/paper/incomplete.sweep.toml")),
    ("gap-schemes.toml", include_str!("../../../../examples/paper/gap-schemes.toml")),
    ("gap-search.sweep.toml", include_str!("../../../../examples/paper/gap-search.sweep.toml")),
    ("gap-search-schemes.sweep.toml", include_str!("../../../../examples/paper/gap-search-schemes.sweep.toml")),
];

/// The built-in copy of experiment file `name`, with the name it goes by in
/// messages.
pub(crate) fn built_in(name: &str) -> (String, std::io::Result<String>) {
    let label = format!("examples/paper/{name} (built in)");
    let text = BUILT_IN.iter().find(|(n, _)| *n == name).map(|(_, t)| (*t).to_string()).ok_or_else(|| {
        std::io::Error::new(std::io::ErrorKind::NotFound, "not one of the experiment files built into rhgame")
    });
    (label, text)
}

/// What every experiment gets: where its files are (`None`: built in),
/// the mode, a progress bar, the readings to run under.
pub(crate) struct Ctx<'a> {
    pub(crate) examples: Option<&'a Path>,
    pub(crate) quick: bool,
    pub(crate) bar: Box<dyn Bar + 'a>,
    pub(crate) progress: &'a dyn Progress,
    /// Runs made so far.
    pub(crate) runs: AtomicU64,
    /// The built-in readings, then the one given with `--reading`.
    pub(crate) readings: Vec<Reading>,
}

impl Ctx<'_> {
    /// Loads sweep file `name` (from the examples directory, or built in),
    /// with 50 initial states (5 game seeds) in quick mode.
    pub(crate) fn sweep(&self, name: &str) -> Result<Sweep, LabError> {
        self.load(name, None)
    }

    /// As [`Ctx::sweep`], with `reading` laid over the sweep; an error
    /// names the reading.
    pub(crate) fn sweep_under(&self, name: &str, reading: &Reading) -> Result<Sweep, LabError> {
        if reading.is_default() {
            return self.sweep(name);
        }
        self.load(name, Some(reading)).map_err(|e| {
            let context = if reading.given {
                format!("--reading {}", reading.label)
            } else {
                format!("the reading {}", reading.label)
            };
            LabError::context(context, e)
        })
    }

    pub(crate) fn load(&self, name: &str, reading: Option<&Reading>) -> Result<Sweep, LabError> {
        let mut sweep = if let Some(dir) = self.examples {
            let path = dir.join(name);
            match (reading, fs::read_to_string(&path)) {
                (Some(reading), Ok(text)) => {
                    let read_base = |base: &str| {
                        let path = dir.join(base);
                        (path.display().to_string(), fs::read_to_string(&path))
                    };
                    readings::sweep_under(&text, &path.display().to_string(), reading, read_base)?
                }
                // The sweep engine words the error of a file it cannot read.
                _ => Sweep::load(&path)?,
            }
        } else {
            let (file, text) = built_in(name);
            let text = text.map_err(|e| LabError::Input(format!("{file}: {e}")))?;
            match reading {
                Some(reading) => readings::sweep_under(&text, &file, reading, built_in)?,
                None => Sweep::from_toml_str_with_base(&text, &file, built_in)?,
            }
        };
        if self.quick {
            match &mut sweep.states {
                InitialStates::Random { count, .. } => *count = (*count).min(QUICK_STATES),
                InitialStates::Seeds { count } => *count = (*count).min(QUICK_SEEDS),
                InitialStates::Base => {}
            }
        }
        Ok(sweep)
    }

    /// Runs every case of `sweep` and reduces each run, in case order.
    pub(crate) fn runs<T, F>(&self, sweep: &Sweep, reduce: F) -> Result<Vec<T>, LabError>
    where
        T: Send,
        F: Fn(u64, &rhgame::Scenario, &Run) -> T + Sync,
    {
        let cases: Vec<u64> = (0..sweep.cases()).collect();
        self.runs_of(sweep, &cases, reduce)
    }

    /// Runs the cases `cases` of `sweep` and reduces each run, in the order
    /// of `cases`.
    pub(crate) fn runs_of<T, F>(&self, sweep: &Sweep, cases: &[u64], reduce: F) -> Result<Vec<T>, LabError>
    where
        T: Send,
        F: Fn(u64, &rhgame::Scenario, &Run) -> T + Sync,
    {
        if self.progress.stopped() {
            return Err(LabError::Stopped);
        }
        self.bar.inc_length(cases.len() as u64);
        let out = sweep
            .map_runs(cases, |case, scenario, run| {
                let value = reduce(case, scenario, run);
                self.runs.fetch_add(1, Ordering::Relaxed);
                self.bar.inc(1);
                value
            })
            .map_err(|e| LabError::context(sweep.file.clone(), e))?;
        Ok(out)
    }
}

/// Initial states per grid point in quick mode.
pub(crate) const QUICK_STATES: u64 = 50;

/// Game seeds per grid point in quick mode.
pub(crate) const QUICK_SEEDS: u64 = 5;

/// The files an experiment writes into DIR/NAME/, and which PNGs the
/// report shows.
#[derive(Default)]
pub(crate) struct Files {
    pub(crate) files: Vec<(String, Vec<u8>)>,
    pub(crate) figures: Vec<String>,
}

impl Files {
    pub(crate) fn add(&mut self, name: &str, bytes: Vec<u8>) {
        self.files.push((name.to_string(), bytes));
    }

    pub(crate) fn table(&mut self, name: &str, table: &Table) -> Result<(), LabError> {
        self.add(name, table.csv()?);
        Ok(())
    }

    /// `NAME.svg` and `NAME.png`; the PNG goes into the report.
    pub(crate) fn chart(&mut self, name: &str, chart: &rhgame_plot::Chart) -> Result<(), LabError> {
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
