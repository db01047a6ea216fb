//! `rhgame analyze`: the paper's theory (Secs. 5-7) for one scenario, and
//! with `--check` its predictions beside a simulated run.

use std::path::PathBuf;

use crate::stdout::out;
use anyhow::{Context, Result};
use clap::Args;
use rhgame::theory::analysis::Analysis;
use rhgame::theory::{DEFAULT_THETA_BUDGET, check};
use rhgame::{Scenario, SolverKind, rolling};

/// Arguments of `rhgame analyze`.
#[derive(Debug, Args)]
pub struct AnalyzeArgs {
    /// The scenario file (TOML).
    scenario: PathBuf,
    /// Print one JSON object instead of the text report.
    #[arg(long)]
    json: bool,
    /// Also simulate the scenario and print each prediction beside what happened.
    #[arg(long)]
    check: bool,
    /// Search budget for Theta, in nodes (an integer, or e.g. 1e9).
    #[arg(long, value_name = "N", default_value_t = DEFAULT_THETA_BUDGET, value_parser = parse_count)]
    theta_budget: u64,
    /// Override the scenario's solver (for --check).
    #[arg(long, value_name = rhgame::solver::NAMES)]
    solver: Option<SolverKind>,
}

/// A whole number written as an integer or in exponent notation (`5e7`).
pub fn parse_count(text: &str) -> Result<u64, String> {
    if let Ok(v) = text.parse::<u64>() {
        return Ok(v);
    }
    match text.parse::<f64>() {
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "checked to be a whole number in range"
        )]
        Ok(v) if v.fract() == 0.0 && (0.0..1.8e19).contains(&v) => Ok(v as u64),
        _ => Err(format!("expected a whole number such as 50000000 or 5e7, found {text:?}")),
    }
}

/// Analyses the scenario (and with `--check` runs it) and prints the report.
pub fn analyze(args: &AnalyzeArgs) -> Result<()> {
    let file = args.scenario.display().to_string();
    let mut scenario = Scenario::load(&args.scenario)?;
    if let Some(kind) = args.solver {
        scenario.solver = kind;
    }
    let mut analysis = Analysis::new(&file, &scenario, args.theta_budget).with_context(|| file.clone())?;
    if args.check {
        let solver = scenario.solver.build();
        let run = rolling::simulate(&scenario, solver.as_ref(), &mut []).with_context(|| file.clone())?;
        check::attach(&mut analysis, &scenario, &run);
    }
    if args.json {
        out!("{}", analysis.to_json())?;
    } else {
        out!("{}", analysis.human())?;
    }
    Ok(())
}
