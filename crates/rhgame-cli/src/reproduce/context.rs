//! What every experiment of `rhgame reproduce` works with: its sweep files
//! (from an examples directory, or built into the binary), the mode and
//! readings it runs under with a progress bar ([`Ctx`]), the files it
//! writes ([`Files`]) and how the report links to its figures ([`Links`]).

use std::fmt::Write as _;
use std::fs;
use std::path::PathBuf;

use anyhow::{Context, Result};
use rhgame::Sweep;
use rhgame::rolling::Run;
use rhgame::sweep::InitialStates;

use super::readings::{self, Reading};
use super::table::Table;
use crate::input::InputError;
use crate::progress::ProgressBar;

/// The experiments' files as they are in the repository's `examples/paper/`,
/// built into the binary so that `rhgame reproduce` runs from any directory.
pub(super) const BUILT_IN: [(&str, &str); 18] = [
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
    ("nonuniform-ten.sweep.toml", include_str!("../../../../examples/paper/nonuniform-ten.sweep.toml")),
    ("nonuniform-ten-period.sweep.toml", include_str!("../../../../examples/paper/nonuniform-ten-period.sweep.toml")),
    ("nonuniform-path.sweep.toml", include_str!("../../../../examples/paper/nonuniform-path.sweep.toml")),
    ("nonuniform-path-period.sweep.toml", include_str!("../../../../examples/paper/nonuniform-path-period.sweep.toml")),
];

/// The built-in copy of experiment file `name`, with the name it goes by in
/// messages.
pub(super) fn built_in(name: &str) -> (String, std::io::Result<String>) {
    let label = format!("examples/paper/{name} (built in)");
    let text = BUILT_IN.iter().find(|(n, _)| *n == name).map(|(_, t)| (*t).to_string()).ok_or_else(|| {
        std::io::Error::new(std::io::ErrorKind::NotFound, "not one of the experiment files built into rhgame")
    });
    (label, text)
}

/// What every experiment gets: where its files are (`None`: built in),
/// the mode, a progress bar, the readings to run under.
pub(crate) struct Ctx {
    pub(super) examples: Option<PathBuf>,
    pub(super) quick: bool,
    pub(super) bar: ProgressBar,
    /// The built-in readings, then the one given with `--reading`.
    pub(super) readings: Vec<Reading>,
}

impl Ctx {
    /// Loads sweep file `name` (from the examples directory, or built in),
    /// with 50 initial states in quick mode.
    pub(super) fn sweep(&self, name: &str) -> Result<Sweep> {
        self.load(name, None)
    }

    /// As [`Ctx::sweep`], with `reading` laid over the sweep; an error
    /// names the reading.
    pub(super) fn sweep_under(&self, name: &str, reading: &Reading) -> Result<Sweep> {
        if reading.is_default() {
            return self.sweep(name);
        }
        self.load(name, Some(reading)).with_context(|| {
            if reading.given {
                format!("--reading {}", reading.label)
            } else {
                format!("the reading {}", reading.label)
            }
        })
    }

    pub(super) fn load(&self, name: &str, reading: Option<&Reading>) -> Result<Sweep> {
        let laid = |text: &str| reading.map_or_else(|| text.to_string(), |r| readings::lay_over(text, r));
        let mut sweep = if let Some(dir) = &self.examples {
            let path = dir.join(name);
            match (reading, fs::read_to_string(&path)) {
                (Some(_), Ok(text)) => Sweep::from_toml_str(&laid(&text), &path.display().to_string(), dir)?,
                // The sweep engine words the error of a file it cannot read.
                _ => Sweep::load(&path)?,
            }
        } else {
            let (file, text) = built_in(name);
            let text = text.map_err(|e| InputError(format!("{file}: {e}")))?;
            Sweep::from_toml_str_with_base(&laid(&text), &file, built_in)?
        };
        if self.quick {
            if let InitialStates::Random { count, .. } = &mut sweep.states {
                *count = (*count).min(QUICK_STATES);
            }
        }
        Ok(sweep)
    }

    /// Runs every case of `sweep` and reduces each run, in case order.
    pub(super) fn runs<T, F>(&self, sweep: &Sweep, reduce: F) -> Result<Vec<T>>
    where
        T: Send,
        F: Fn(u64, &rhgame::Scenario, &Run) -> T + Sync,
    {
        let cases: Vec<u64> = (0..sweep.cases()).collect();
        self.runs_of(sweep, &cases, reduce)
    }

    /// Runs the cases `cases` of `sweep` and reduces each run, in the order
    /// of `cases`.
    pub(super) fn runs_of<T, F>(&self, sweep: &Sweep, cases: &[u64], reduce: F) -> Result<Vec<T>>
    where
        T: Send,
        F: Fn(u64, &rhgame::Scenario, &Run) -> T + Sync,
    {
        self.bar.inc_length(cases.len() as u64);
        let out = sweep
            .map_runs(cases, |case, scenario, run| {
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
    pub(super) files: Vec<(String, Vec<u8>)>,
    pub(super) figures: Vec<String>,
}

impl Files {
    pub(super) fn add(&mut self, name: &str, bytes: Vec<u8>) {
        self.files.push((name.to_string(), bytes));
    }

    pub(super) fn table(&mut self, name: &str, table: &Table) -> Result<()> {
        self.add(name, table.csv()?);
        Ok(())
    }

    /// `NAME.svg` and `NAME.png`; the PNG goes into the report.
    pub(super) fn chart(&mut self, name: &str, chart: &rhgame_plot::Chart) -> Result<()> {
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

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;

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
