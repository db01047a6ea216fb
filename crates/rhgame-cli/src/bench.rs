//! `rhgame bench`: the arguments of [`rhgame_lab::bench`], the solver
//! benchmarks of `BENCHMARKS.md`, and with `--anytime` of
//! [`rhgame_lab::anytime`], the anytime search's gap against time; the
//! report goes to stdout, or with `--write FILE` into that file's section.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use rhgame_lab::bench::Options;

use crate::progress::Bars;
use crate::stdout::{out, outln};

/// Arguments of `rhgame bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Scenario files to benchmark, or names of the instances of the
    /// repository's `bench/` built into rhgame (k5, scale-m12, ...; default:
    /// all of those).
    instances: Vec<PathBuf>,
    /// Write the report into FILE (its "Solver benchmarks" section, other
    /// sections kept) instead of printing it.
    #[arg(long, value_name = "FILE")]
    write: Option<PathBuf>,
    /// Timed runs per configuration; the median is reported.
    #[arg(long, value_name = "N", default_value_t = 3)]
    reps: usize,
    /// Run brute force only where its whole run needs at most this many nodes.
    #[arg(long, value_name = "N", default_value_t = 3e8)]
    brute_max_nodes: f64,
    /// No progress bar and no progress lines on stderr.
    #[arg(long)]
    quiet: bool,
    /// Measure the bounded solver's anytime search instead: the gap of each
    /// game's bracket against time (section "Anytime search").
    #[arg(long, conflicts_with_all = ["reps", "brute_max_nodes"])]
    anytime: bool,
    /// With --anytime: games measured per instance (the first of its run).
    #[arg(long, value_name = "N", default_value_t = 3, requires = "anytime")]
    games: usize,
    /// With --anytime: each game's time limit, in seconds.
    #[arg(long, value_name = "S", default_value_t = 60.0, requires = "anytime")]
    seconds: f64,
    /// With --anytime: also draw the median gap against time into FILE
    /// (.svg, .png or .pdf, by its extension; SVG otherwise).
    #[arg(long, value_name = "FILE", requires = "anytime")]
    plot: Option<PathBuf>,
}

/// Runs the benchmarks and prints or writes the report.
pub fn bench(args: &BenchArgs) -> Result<()> {
    if args.anytime {
        return anytime(args);
    }
    let options = Options {
        instances: args.instances.clone(),
        reps: args.reps,
        brute_max_nodes: args.brute_max_nodes,
        threads: None,
        write: args.write.clone(),
    };
    let report = rhgame_lab::bench::bench(&options, &Bars { quiet: args.quiet })?;
    match &report.written {
        Some(file) => outln!("wrote the \"Solver benchmarks\" section of {}", file.display())?,
        None => out!("{}", report.markdown)?,
    }
    Ok(())
}

/// `rhgame bench --anytime`.
fn anytime(args: &BenchArgs) -> Result<()> {
    let options = rhgame_lab::anytime::Options {
        instances: args.instances.clone(),
        games: args.games,
        seconds: args.seconds,
        write: args.write.clone(),
        plot: args.plot.clone(),
        ..rhgame_lab::anytime::Options::default()
    };
    let report = rhgame_lab::anytime::bench(&options, &Bars { quiet: args.quiet })?;
    match &options.write {
        Some(file) => outln!("wrote the \"Anytime search\" section of {}", file.display())?,
        None => out!("{}", report.markdown)?,
    }
    Ok(())
}
