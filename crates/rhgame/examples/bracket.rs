//! The bounded solver's brackets against the exact values: for each
//! scenario file given, runs the rolling game with `solver = "bounded"`
//! (`game.candidates` as in the file, or `--candidates N`), and solves every
//! one of its games again, from the same position, with the exact solver.
//! Prints one CSV row per game: file, candidates, k, L, V, U, the gap
//! (U - L) / max(1, |U|) and how far each bound is from V, relative to
//! max(1, |V|); then the bounded run's seconds and the exact solves'.
//!
//! `cargo run --release -p rhgame --example bracket -- [--candidates N] FILE...`

use std::time::Instant;

use rhgame::Scenario;
use rhgame::rolling;
use rhgame::solver::bounded::Bounded;
use rhgame::solver::exact::Exact;
use rhgame::solver::{SolveOptions, Solver, SolverKind};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let mut candidates = None;
    if let Some(pos) = args.iter().position(|a| a == "--candidates") {
        candidates = Some(args.get(pos + 1).ok_or("--candidates needs a number")?.parse::<usize>()?);
        args.drain(pos..=pos + 1);
    }
    println!("file,candidates,k,lower,exact,upper,gap,lower_off,upper_off,bounded_s,exact_s");
    for file in &args {
        let mut scenario = Scenario::load(std::path::Path::new(file))?;
        scenario.solver = SolverKind::Bounded;
        if let Some(c) = candidates {
            scenario.candidates = c;
        }
        let clock = Instant::now();
        let run = rolling::simulate(&scenario, &Bounded, &mut [])?;
        let bounded_s = clock.elapsed().as_secs_f64();
        for game in &run.games {
            let k = game.start;
            let root = run.position(k).ok_or("a game starts past the last step")?;
            let model = rolling::game_model(&scenario.model, k, scenario.steps);
            let options = SolveOptions { max_nodes: scenario.max_nodes, ..SolveOptions::new(1) };
            let clock = Instant::now();
            let exact = Exact.solve(&model, &root, options)?;
            let exact_s = clock.elapsed().as_secs_f64();
            let bracket = game.bracket.ok_or("the bounded run reported no bracket")?;
            let scale = exact.value.abs().max(1.0);
            assert!(
                bracket.lower <= exact.value + 1e-9 * scale && exact.value <= bracket.upper + 1e-9 * scale,
                "{file}, game at k = {k}: the bracket [{}, {}] misses the exact value {}",
                bracket.lower,
                bracket.upper,
                exact.value
            );
            println!(
                "{file},{},{k},{},{},{},{},{},{},{bounded_s:.3},{exact_s:.3}",
                scenario.candidates,
                bracket.lower,
                exact.value,
                bracket.upper,
                bracket.gap(),
                (exact.value - bracket.lower) / scale,
                (bracket.upper - exact.value) / scale,
            );
        }
    }
    Ok(())
}
