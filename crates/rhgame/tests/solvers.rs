//! Solver-level checks: every registered solver agrees with brute force,
//! path for path and run for run, on the game forms it declares it handles;
//! the exact solver gives the same answer with any number of threads; and
//! the brute-force tree count (perft) matches an independent enumeration.

use crate::common;

use std::path::Path;

use rhgame::solver::{GameForm, SOLVERS, SolverInfo, brute::Brute, estimate, exact::Exact};
use rhgame::{Model, Scenario, SolveOptions, Solver, SolverKind, State, StepActions, rolling};

fn root(s: &Scenario) -> State {
    State { x: s.x0.clone(), e_a: s.model.attacker.kappa, e_d: s.model.defender.kappa }
}

/// The registered solvers that declare they handle the games of `s`.
fn handling(s: &Scenario) -> impl Iterator<Item = &'static SolverInfo> {
    let form = GameForm::of(&s.model, s.timing.is_uniform());
    SOLVERS.iter().filter(move |info| info.refused(form).is_none())
}

#[test]
fn full_paths_and_values_agree_on_random_games() {
    let mut solved = vec![0; SOLVERS.len()];
    for seed in 0..400u64 {
        // Up to 7 edges, all of them candidates of the bounded solver.
        let s = common::random_scenario(0xface_0000 + seed, common::SMALL);
        let options = SolveOptions::new(s.model.horizon);
        let b = Brute.solve(&s.model, &root(&s), options).unwrap();
        assert_eq!(b.path.len(), s.model.horizon);
        for info in handling(&s) {
            let x = (info.make)().solve(&s.model, &root(&s), options).unwrap();
            assert_eq!(b.path, x.path, "seed {seed}: {}", info.name);
            assert_eq!(b.value.to_bits(), x.value.to_bits(), "seed {seed}: {}: {} vs {}", info.name, b.value, x.value);
            solved[SOLVERS.iter().position(|i| i.name == info.name).unwrap()] += 1;
        }
    }
    assert!(solved.iter().all(|&n| n == 400), "every solver handles these games: {solved:?}");
}

/// Every registered solver plays brute force's runs, step for step and
/// game value for game value, on seeded random games of each form it
/// declares it handles (every edge a candidate: the bounded solver's
/// restricted game is then the whole game). A failure names the seed.
#[test]
fn every_registered_solver_plays_brute_forces_runs() {
    type Draw = fn(u64) -> Scenario;
    let draws: [(u64, Draw); 4] = [
        (0x4e91_0000, |seed| common::random_scenario(seed, common::SMALL)),
        (0x4e92_0000, common::random_variant),
        (0x4e93_0000, common::random_general),
        (0x4e94_0000, common::random_nonuniform),
    ];
    let mut failures = Vec::new();
    let mut runs = vec![0; SOLVERS.len()];
    for (first, draw) in draws {
        for seed in first..first + 100 {
            let mut s = draw(seed);
            s.candidates = s.model.m();
            let brute = rolling::simulate(&s, &Brute, &mut []).unwrap_or_else(|e| panic!("seed {seed}: brute: {e}"));
            let form = GameForm::of(&s.model, s.timing.is_uniform());
            for (i, info) in SOLVERS.iter().enumerate() {
                if info.refused(form).is_some() {
                    continue;
                }
                runs[i] += 1;
                let run = match rolling::simulate(&s, (info.make)().as_ref(), &mut []) {
                    Ok(run) => run,
                    Err(e) => {
                        failures.push(format!("seed {seed}: {}: {e}", info.name));
                        continue;
                    }
                };
                let values = |r: &rolling::Run| r.games.iter().map(|g| g.value.to_bits()).collect::<Vec<_>>();
                if run.steps != brute.steps || values(&run) != values(&brute) {
                    failures.push(format!("seed {seed}: {} plays another run than brute force", info.name));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{} disagree:\n{}", failures.len(), failures.join("\n"));
    // Each solver ran on every form it handles: all 400 draws, or the 200
    // zero-sum games on one clock.
    assert!(runs.iter().all(|&n| n >= 200), "runs per solver: {runs:?}");
}

fn bench_scenario(name: &str, steps: usize) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../bench").join(name);
    let mut s = Scenario::load(&path).unwrap();
    s.steps = steps;
    s
}

#[test]
fn exact_is_the_same_with_one_thread_and_all_threads() {
    // Instances large enough for the parallel root search to split and for
    // the tie-break scan to go parallel (harary12-m24).
    for (name, steps) in [("k5.toml", 3), ("ten-h2.toml", 6), ("scale-m12.toml", 1), ("harary12-m24.toml", 1)] {
        let s = bench_scenario(name, steps);
        let run = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            pool.install(|| rolling::simulate(&s, SolverKind::Exact.build().as_ref(), &mut []).unwrap())
        };
        let (one, many) = (run(1), run(4));
        assert_eq!(one.steps, many.steps, "{name}");
        assert_eq!(one.nodes(), many.nodes(), "{name}: node counts depend on threads");
        let values: Vec<u64> = one.games.iter().map(|g| g.value.to_bits()).collect();
        assert_eq!(values, many.games.iter().map(|g| g.value.to_bits()).collect::<Vec<_>>());
    }
}

#[test]
fn the_parallel_tie_break_scan_picks_brute_forces_move() {
    // An attacker that breaks ties by acting on more edges (its tie-break
    // order walks the largest attacks first), paid only by the number of
    // groups it makes (a = 0), against a defender that cannot recover: on
    // most of these networks of 14 edges its move lies past the first 256
    // moves, which the scan tries one by one before it goes parallel.
    let mut past = 0;
    for seed in 0..12u64 {
        let mut s = common::random_scenario(0x5ca1_0000 + seed, common::SMALL);
        let mut pairs: Vec<(usize, usize)> = (0..7).flat_map(|i| (i + 1..7).map(move |j| (i, j))).collect();
        let mut draw = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
        for i in (1..pairs.len()).rev() {
            draw ^= draw << 13;
            draw ^= draw >> 7;
            draw ^= draw << 17;
            pairs.swap(i, usize::try_from(draw % (i as u64 + 1)).unwrap());
        }
        pairs.truncate(14);
        s.model.graph = rhgame::Graph::new(7, &pairs, &[0.1; 14]).unwrap();
        s.x0 = (0..7).map(|i| f64::from(i) / 7.0).collect();
        (s.model.a, s.model.b, s.model.horizon) = (0.0, 1.0, 2);
        s.model.attackable = None;
        let e = |v: i64| rhgame::Energy::from_int(v);
        s.model.attacker = rhgame::game::AttackerParams { kappa: e(4), rho: e(0), beta: e(1), beta_strong: e(9) };
        s.model.defender = rhgame::game::DefenderParams { kappa: e(0), rho: e(0), beta: e(1) };
        s.model.reading = rhgame::game::Reading {
            attacker_ties: rhgame::game::Ties::Spend,
            index: rhgame::game::GroupIndex::Components,
            ..rhgame::game::Reading::default()
        };
        s.model.general = None;
        let options = SolveOptions::new(2);
        let b = Brute.solve(&s.model, &root(&s), options).unwrap();
        let x = Exact.solve(&s.model, &root(&s), options).unwrap();
        assert_eq!(b.path, x.path, "seed {seed}");
        assert_eq!(b.value.to_bits(), x.value.to_bits(), "seed {seed}");
        let rich = s.model.attacker_rich(s.model.attacker.kappa, 2);
        let first = b.path[0].attack().to::<u64>();
        let at = s.model.attacks_by_key::<u64>(s.model.attacker.kappa, rich).position(|a| a == first).unwrap();
        past += usize::from(at >= 256);
    }
    assert!(past > 0, "no equilibrium move lay past the first 256 of the scan");
}

#[test]
fn exact_equals_brute_on_the_k5_benchmark_first_game() {
    let s = bench_scenario("k5.toml", 1);
    let options = SolveOptions::new(2);
    let b = Brute.solve(&s.model, &root(&s), options).unwrap();
    let e = Exact.solve(&s.model, &root(&s), options).unwrap();
    assert_eq!(b.path, e.path);
    assert_eq!(b.value.to_bits(), e.value.to_bits());
    assert!(e.nodes * 100 <= b.nodes, "exact {} nodes, brute {}", e.nodes, b.nodes);
}

/// Counts the brute-force tree by walking it.
fn walk(model: &Model, state: &State, steps_left: usize) -> u64 {
    if steps_left == 0 {
        return 0;
    }
    let mut next = state.clone();
    let mut count = 0;
    for attack in model.attacks::<u64>(state.e_a) {
        for recovered in model.defenses(attack.normal, state.e_d) {
            let actions = StepActions { strong: attack.strong, normal: attack.normal, recovered };
            model.apply(state, actions, &mut next);
            count += 1 + walk(model, &next, steps_left - 1);
        }
    }
    count
}

#[test]
fn perft_counts_the_brute_force_tree() {
    // By hand for the 4-agent path of examples/path4.toml at depth 1:
    // e_A = 2.6 with beta = 1, beta_strong = 2 gives 7 normal-only attacks
    // (0, 1 or 2 of 3 edges) and 3 single strong ones; e_D = 0.8 < beta_D
    // allows no recovery: 10 move pairs.
    let path4 = Scenario::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/path4.toml")).unwrap();
    let mut depth1 = path4.model.clone();
    depth1.horizon = 1;
    assert_eq!(walk(&depth1, &root(&path4), 1), 10);
    assert!((estimate::brute_tree_size(&depth1, &root(&path4)) - 10.0).abs() < 0.5);
    // The closed-form count equals the walk on random games, depth 1..=3.
    for seed in 0..60u64 {
        let s = common::random_scenario(0xbeef_0000 + seed, common::SMALL);
        let walked = walk(&s.model, &root(&s), s.model.horizon);
        #[expect(clippy::cast_precision_loss, reason = "small counts")]
        let walked = walked as f64;
        assert!((estimate::brute_tree_size(&s.model, &root(&s)) - walked).abs() < 0.5, "seed {seed}");
    }
}

#[test]
fn a_small_memory_budget_changes_no_equilibrium() {
    // Large enough games that tables of a megabyte or two must forget
    // positions; the equilibrium path and value stay those of a roomy run.
    let path4 = Scenario::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/path4.toml")).unwrap();
    let mut deep = path4.clone();
    deep.model.horizon = 7;
    let mut shallower = path4.clone();
    shallower.model.horizon = 6;
    let games = [(deep, 2), (shallower, 3), (bench_scenario("ten-h3.toml", 1), 3)];
    let mut forgot = 0;
    for (s, path_steps) in games {
        let roomy = SolveOptions::new(path_steps);
        let tight = SolveOptions { max_memory: 12 << 20, ..roomy };
        let a = Exact.solve(&s.model, &root(&s), roomy).unwrap();
        let b = Exact.solve(&s.model, &root(&s), tight).unwrap();
        assert_eq!(a.path, b.path);
        assert_eq!(a.value.to_bits(), b.value.to_bits());
        forgot += usize::from(b.nodes != a.nodes);
    }
    assert!(forgot >= 1, "the budget was small enough to matter");
}
