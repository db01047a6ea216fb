//! Criterion benchmarks of one game solve on the seeded benchmark
//! instances of `bench/` (the first game of each run), exact against brute
//! force where brute force takes seconds, not hours.
//!
//! `cargo bench -p rhgame`; the whole-run comparison with ratios and thread
//! scaling is `cargo run --release -- bench --write BENCHMARKS.md`.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use rhgame::solver::{brute::Brute, exact::Exact};
use rhgame::{Scenario, SolveOptions, Solver, State};

fn load(name: &str) -> (Scenario, State) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../bench").join(name);
    let s = Scenario::load(&path).expect("benchmark instance");
    let root = s.model.initial_state(&s.x0);
    (s, root)
}

fn first_game(c: &mut Criterion) {
    let options = SolveOptions::new(1);
    let mut group = c.benchmark_group("first game");
    group.sample_size(10);
    for name in ["k5.toml", "ten-h2.toml", "ten-h3.toml", "scale-m12.toml", "scale-m16.toml", "scale-m20.toml"] {
        let (s, root) = load(name);
        group.bench_function(format!("exact {name}"), |b| {
            b.iter(|| Exact.solve(black_box(&s.model), &root, options).unwrap());
        });
    }
    // Brute force where one game takes seconds: ten-h2 (13 edges, h = 2).
    let (s, root) = load("ten-h2.toml");
    group.bench_function("brute ten-h2.toml", |b| {
        b.iter(|| Brute.solve(black_box(&s.model), &root, options).unwrap());
    });
    group.finish();
}

criterion_group!(benches, first_game);
criterion_main!(benches);
