//! `rhgame hunt`: a seeded random search for runs that contradict the
//! paper's claims, keeping the smallest counterexample of each claim.
//!
//! The default, 2000 cases from seed 1, finds the lem3.2 counterexample of
//! docs/THEORY.md (at case 664) in a few seconds. With `--out` the hunt
//! stops at the first case that contradicts a claim and writes it, unless
//! `--all` asks for every case.

use std::ops::ControlFlow;
use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use rhgame::text::count;
use rhgame::theory::hunt::{self, CaseOutcome, HuntConfig};

use crate::stdout::outln;
use rhgame_lab::output::Output;

/// Arguments of `rhgame hunt`.
#[derive(Debug, Args)]
pub struct HuntArgs {
    /// Random scenarios to try (an integer, or e.g. 1e4).
    #[arg(long, value_name = "N", default_value_t = 2000, value_parser = crate::analyze::parse_count)]
    cases: u64,
    /// Seed of the hunt (the same seed tries the same scenarios).
    #[arg(long, value_name = "S", default_value_t = 1)]
    seed: u64,
    /// Write the counterexamples to `DIR/<claim>.toml`; the hunt stops at the
    /// first case that contradicts a claim (see --all).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// With --out, run every case instead of stopping at the first find:
    /// write the smallest counterexample of each claim to `DIR/<claim>.toml`
    /// and every finding as `DIR/case<N>-<claim>.toml`.
    #[arg(long, requires = "out")]
    all: bool,
}

/// Runs the hunt and reports what it found.
pub fn hunt(args: &HuntArgs) -> Result<()> {
    let cases = usize::try_from(args.cases).unwrap_or(usize::MAX);
    let config = HuntConfig { cases, seed: args.seed };
    let stop_at_first = args.out.is_some() && !args.all;
    // A line that cannot be printed (stdout closed) stops the hunt.
    let mut unprinted = None;
    let mut progress = |case: usize, outcome: &CaseOutcome| {
        if let CaseOutcome::Ran(items) = outcome {
            for item in items {
                if let Err(err) = outln!("case {case}: {item}") {
                    unprinted = Some(err);
                    return ControlFlow::Break(());
                }
            }
            if stop_at_first && !items.is_empty() {
                return ControlFlow::Break(());
            }
        }
        ControlFlow::Continue(())
    };
    let summary = hunt::hunt(config, &mut progress);
    if let Some(err) = unprinted {
        return Err(err);
    }
    let tried = summary.cases + summary.skipped;
    let stopped = if tried < cases { " (stopped at the first contradiction; --all runs every case)" } else { "" };
    outln!(
        "hunt --seed {}: {} run, {} skipped (a game over its node budget), {}{stopped}",
        args.seed,
        count(summary.cases, "case"),
        summary.skipped,
        count(summary.findings.len(), "contradiction")
    )?;
    let smallest = summary.smallest();
    for f in &smallest {
        let (n, m, h, k) = f.size;
        outln!("  smallest against {}: case {} (n = {n}, m = {m}, h = {h}, K = {k})", f.label, f.case)?;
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
            outln!("  wrote {}", path.display())?;
        }
    }
    Ok(())
}
