//! `rhgame hunt`: a seeded random search for runs that contradict the
//! paper's claims, keeping the smallest counterexample of each claim.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use rhgame::theory::hunt::{self, CaseOutcome, HuntConfig};

use crate::output::Output;

/// Arguments of `rhgame hunt`.
#[derive(Debug, Args)]
pub struct HuntArgs {
    /// Random scenarios to try.
    #[arg(long, value_name = "N", default_value_t = 200, value_parser = crate::analyze::parse_count)]
    cases: u64,
    /// Seed of the hunt (the same seed tries the same scenarios).
    #[arg(long, value_name = "S", default_value_t = 1)]
    seed: u64,
    /// Write the smallest counterexample of each claim to `DIR/<claim>.toml`.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// With --out, also write every finding as `DIR/case<N>-<claim>.toml`.
    #[arg(long, requires = "out")]
    all: bool,
}

/// Runs the hunt and reports what it found.
pub fn hunt(args: &HuntArgs) -> Result<()> {
    let cases = usize::try_from(args.cases).unwrap_or(usize::MAX);
    let config = HuntConfig { cases, seed: args.seed };
    let mut progress = |case: usize, outcome: &CaseOutcome| {
        if let CaseOutcome::Ran(items) = outcome {
            for item in items {
                println!("case {case}: {item}");
            }
        }
    };
    let summary = hunt::hunt(config, &mut progress);
    println!(
        "hunt --seed {}: {} cases run, {} skipped (a game over its node budget), {} contradictions",
        args.seed,
        summary.cases,
        summary.skipped,
        summary.findings.len()
    );
    let smallest = summary.smallest();
    for f in &smallest {
        let (n, m, h, k) = f.size;
        println!("  smallest against {}: case {} (n = {n}, m = {m}, h = {h}, K = {k})", f.label, f.case);
    }
    if let Some(dir) = &args.out {
        let mut out = Output::default();
        for f in &smallest {
            out.add(&format!("{}.toml", f.label), f.annotated_toml(args.seed).into_bytes());
        }
        if args.all {
            for f in &summary.findings {
                out.add(&format!("case{}-{}.toml", f.case, f.label), f.annotated_toml(args.seed).into_bytes());
            }
        }
        for path in out.commit(dir)? {
            println!("  wrote {}", path.display());
        }
    }
    Ok(())
}
