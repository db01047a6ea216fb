//! The `rhgame` command line: thin glue over the `rhgame` library.
//!
//! Raw arguments are parsed by clap, turned once into checked settings, and
//! every failure is mapped to an exit status in [`main`]: 2 for bad input
//! (scenario files, arguments, a search over its budget), 1 for anything
//! else (such as a write error), 0 on success and when the reader of stdout
//! has gone (a closed pipe, [`stdout`]).

use std::process::ExitCode;

use clap::{Parser, Subcommand};
use input::InputError;

mod analyze;
mod bench;
mod case_reports;
mod hunt;
mod input;
mod picture;
mod plot;
pub mod progress;
mod report;
mod reproduce;
mod run;
mod stdout;
mod sweep;
mod sweep_dir;

/// Rolling-horizon attack/recovery games on consensus networks.
#[derive(Debug, Parser)]
#[command(name = "rhgame", version, about, propagate_version = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run the rolling-horizon game of a scenario file and write its results.
    Run(run::RunArgs),
    /// Benchmark the solvers: a Markdown report on stdout, or into a file with --write.
    Bench(bench::BenchArgs),
    /// Run the cases of a parameter sweep (resumable; --shard for clusters).
    Sweep(sweep::SweepArgs),
    /// Join the directories of a sharded sweep into the files of one run.
    Merge(sweep::MergeArgs),
    /// Plot a result column of a sweep against one or two of its axes.
    Plot(plot::PlotArgs),
    /// Print the paper's theory for a scenario: lambda, Theta, conditions and bounds.
    Analyze(analyze::AnalyzeArgs),
    /// Search random scenarios for runs that contradict the paper's claims.
    Hunt(hunt::HuntArgs),
    /// Write the interactive HTML report of a run or sweep directory (report.html).
    Report(report::ReportArgs),
    /// Reproduce the paper's experiments: data, figures and REPRODUCTION.md.
    Reproduce(reproduce::ReproduceArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Run(args) => run::run(&args),
        Command::Bench(args) => bench::bench(&args),
        Command::Sweep(args) => sweep::sweep(&args),
        Command::Merge(args) => sweep::merge(&args),
        Command::Plot(args) => plot::plot(&args),
        Command::Analyze(args) => analyze::analyze(&args),
        Command::Hunt(args) => hunt::hunt(&args),
        Command::Report(args) => report::report(&args),
        Command::Reproduce(args) => reproduce::reproduce(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        // The reader of stdout has gone (`rhgame run ... | head -1`):
        // nothing more is wanted, and that is not a failure.
        Err(err) if err.chain().any(<dyn std::error::Error>::is::<stdout::Closed>) => ExitCode::SUCCESS,
        Err(err) => {
            let user = is_user_error(&err);
            eprintln!("rhgame: error: {err:#}");
            if user { ExitCode::from(2) } else { ExitCode::from(1) }
        }
    }
}

fn is_user_error(err: &anyhow::Error) -> bool {
    err.chain().any(|cause| {
        cause.is::<rhgame::ScenarioError>()
            || cause.is::<rhgame::SolveError>()
            || cause.is::<rhgame::rolling::RunError>()
            || cause.is::<rhgame::SweepError>()
            || cause.is::<InputError>()
            || cause.is::<rhgame_plot::ReportError>()
            || cause.downcast_ref::<rhgame_lab::LabError>().is_some_and(rhgame_lab::LabError::is_input)
            || cause
                .downcast_ref::<rhgame::theory::TheoryError>()
                .is_some_and(rhgame::theory::TheoryError::is_user_error)
    })
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeSet;

    #[test]
    fn memory_sizes_are_read_as_in_scenario_files() {
        assert_eq!(super::input::parse_memory("2GB"), Ok(2_000_000_000));
        assert_eq!(super::input::parse_memory("512MiB"), Ok(512 << 20));
        let e = super::input::parse_memory("4 gigs").unwrap_err();
        assert_eq!(e, "`--max-memory` must be a size such as \"4GiB\" or \"512MiB\", found \"4 gigs\"");
        let e = super::input::parse_memory("64KiB").unwrap_err();
        assert_eq!(e, "`--max-memory` must be at least 1MiB (1048576 bytes), found \"64KiB\"");
    }

    use clap::CommandFactory;

    /// The `--flags` written in backticks in `text`.
    fn flags_in(text: &str) -> BTreeSet<String> {
        text.split("`--")
            .skip(1)
            .map(|rest| {
                let name: String = rest.chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '-').collect();
                format!("--{name}")
            })
            .collect()
    }

    #[test]
    fn the_readme_documents_every_flag_of_every_subcommand() {
        let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../README.md")).unwrap();
        let reference = readme.split_once("\n## Command reference\n").expect("a Command reference section").1;
        let reference = reference.split("\n## ").next().unwrap_or_default();
        let sections: Vec<&str> = reference.split("\n### ").skip(1).collect();
        let cli = super::Cli::command();
        let mut names = Vec::new();
        for sub in cli.get_subcommands() {
            let name = sub.get_name();
            names.push(name.to_string());
            let heading = format!("`rhgame {name}");
            let section = sections
                .iter()
                .find(|s| s.starts_with(&format!("{heading} ")) || s.starts_with(&format!("{heading}`")))
                .unwrap_or_else(|| panic!("README: no section `### {heading} ...`"));
            let title = section.lines().next().unwrap_or_default();
            let flags: BTreeSet<String> = sub
                .get_arguments()
                .filter_map(clap::Arg::get_long)
                .filter(|l| !matches!(*l, "help" | "version"))
                .map(|l| format!("--{l}"))
                .collect();
            assert_eq!(flags_in(section), flags, "README section {title}: documented flags vs the program's");
            for arg in sub.get_positionals() {
                let value = arg
                    .get_value_names()
                    .and_then(|v| v.first())
                    .map_or_else(|| arg.get_id().as_str().to_ascii_uppercase(), ToString::to_string);
                assert!(title.contains(&value), "README section {title}: no positional {value}");
            }
        }
        assert_eq!(sections.len(), names.len(), "README: a section for each of {names:?}, and no other");
    }
}
