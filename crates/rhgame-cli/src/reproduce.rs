//! `rhgame reproduce`: the arguments of [`rhgame_lab::reproduce`], which
//! runs the paper's experiments and writes their data, figures and
//! `REPRODUCTION.md`; this prints what was written and each verdict.

use std::io::Write as _;
use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use rhgame_lab::reproduce::Options;

use crate::progress::Bars;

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

/// `rhgame reproduce`.
pub fn reproduce(args: &ReproduceArgs) -> Result<()> {
    let options = Options {
        names: args.names.clone(),
        out: args.out.clone(),
        quick: args.quick,
        threads: args.threads.map(usize::from),
        examples: args.examples.clone(),
        readings: args.readings.clone(),
        docs: args.docs.clone(),
    };
    let done = rhgame_lab::reproduce::reproduce(&options, &Bars { quiet: args.quiet })?;
    // What was written, on stdout; a reader that has gone (a closed pipe)
    // is no failure: the files are written.
    let mut stdout = std::io::stdout().lock();
    for line in done.lines() {
        let _ = writeln!(stdout, "{line}");
    }
    Ok(())
}
