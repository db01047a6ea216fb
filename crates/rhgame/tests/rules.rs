//! Hand-computed cases: the tie-break rules of docs/MODEL.md one by one, the energy
//! edge case kappa = rho = beta_strong, and the shipped examples (exact ==
//! brute on each).

use rhgame::bits::Bits as _;
use rhgame::solver::estimate;
use rhgame::{Scenario, SolverKind, State, rolling};

/// A scenario on `graph` lines with the given sections overriding defaults.
fn scenario(graph: &str, attacker: &str, defender: &str, game: &str, x: &str) -> Scenario {
    let text = format!(
        "[graph]\n{graph}\n[initial]\nx = {x}\n[attacker]\n{attacker}\n[defender]\n{defender}\n[game]\n{game}\n"
    );
    Scenario::from_toml_str(&text, "test.toml").unwrap_or_else(|e| panic!("{e}\n{text}"))
}

fn run(s: &Scenario) -> rolling::Run {
    let brute = rolling::simulate(s, SolverKind::Brute.build().as_ref(), &mut []).unwrap();
    let exact = rolling::simulate(s, SolverKind::Exact.build().as_ref(), &mut []).unwrap();
    assert_eq!(brute.steps, exact.steps, "brute and exact disagree");
    exact
}

const PATH3: &str = "n = 3\nkind = \"path\"\nweight = 0.2";
const FLAT: &str = "[0.0, 0.0, 0.0]";

#[test]
fn attacker_not_rich_saves_energy_on_ties() {
    // a = b = 0: every move is worth 0, so the poor attacker does nothing.
    let s = scenario(
        PATH3,
        "kappa = 3\nrho = 1\nbeta = 1\nbeta_strong = 2",
        "kappa = 0\nrho = 0.5\nbeta = 1",
        "a = 0\nb = 0\nhorizon = 2\nsteps = 3",
        "[1.0, 0.0, -1.0]",
    );
    let r = run(&s);
    assert!(r.steps.iter().all(|st| st.actions.strong == 0 && st.actions.normal == 0));
}

#[test]
fn attacker_not_rich_prefers_the_cheaper_of_equal_attacks() {
    // b = 1, a = 0, h = 1, a defender with no energy. With e_A = 3 < beta_strong m
    // the attacker is not rich; cutting both edges gives c = -6 whether as
    // strong e_0 + normal e_1 (cost 3) or as two normal jams (cost 2): it
    // takes the cheaper.
    let s = scenario(
        PATH3,
        "kappa = 3\nrho = 2\nbeta = 1\nbeta_strong = 2",
        "kappa = 0\nrho = 0\nbeta = 1",
        "a = 0\nb = 1\nhorizon = 1\nsteps = 3",
        FLAT,
    );
    let r = run(&s);
    for st in &r.steps {
        assert_eq!((st.actions.strong.to::<u64>(), st.actions.normal.to::<u64>()), (0, 0b11), "step {}", st.k);
        assert_eq!(st.outcome.group_index, -6);
    }
}

#[test]
fn equal_cost_ties_go_to_the_smaller_edge_set() {
    // Energy for one normal jam only: e_0 and e_1 split the path alike
    // (c = -4); the tie-break takes the smaller set, e_0.
    let s = scenario(
        PATH3,
        "kappa = 1\nrho = 1\nbeta = 1\nbeta_strong = 2",
        "kappa = 0\nrho = 0\nbeta = 1",
        "a = 0\nb = 1\nhorizon = 1\nsteps = 2",
        FLAT,
    );
    for st in &run(&s).steps {
        assert_eq!((st.actions.strong.to::<u64>(), st.actions.normal.to::<u64>()), (0, 0b01));
        assert_eq!(st.outcome.group_index, -4);
    }
}

#[test]
fn rich_attacker_acts_on_every_edge() {
    // rho_A >= beta_strong m: rich. With a = b = 0 all moves tie; the rich
    // attacker jams the most edges (all), the cheapest way (all normal).
    let s = scenario(
        PATH3,
        "kappa = 4\nrho = 4\nbeta = 1\nbeta_strong = 2",
        "kappa = 0\nrho = 0.5\nbeta = 1",
        "a = 0\nb = 0\nhorizon = 1\nsteps = 2",
        FLAT,
    );
    let r = run(&s);
    for st in &r.steps {
        assert_eq!((st.actions.strong.to::<u64>(), st.actions.normal.to::<u64>()), (0, 0b11));
    }
}

#[test]
fn attacker_rich_by_stored_energy() {
    // rho_A < beta_strong m but e_A >= s beta_strong m at the only step.
    let s = scenario(
        PATH3,
        "kappa = 4\nrho = 0.5\nbeta = 1\nbeta_strong = 2",
        "kappa = 0\nrho = 0\nbeta = 1",
        "a = 0\nb = 0\nhorizon = 1\nsteps = 2",
        FLAT,
    );
    let r = run(&s);
    assert_eq!(r.steps[0].actions.normal, 0b11, "rich at k = 0 (e_A = 4 >= 1 * 2 * 2)");
    // e_A[1] = 4 - 2 + 0.5 = 2.5 < 4: not rich any more, saves energy.
    assert_eq!(r.steps[1].attacker_energy.to_string(), "2.5");
    assert_eq!(r.steps[1].actions.normal | r.steps[1].actions.strong, 0);
}

#[test]
fn defender_tie_break_poor_saves_rich_recovers_all() {
    // a = b = 0: the rich attacker jams both edges normally; a poor defender
    // recovers nothing, a rich one (rho_D >= beta_D m) recovers both.
    let attacker = "kappa = 4\nrho = 4\nbeta = 1\nbeta_strong = 2";
    let game = "a = 0\nb = 0\nhorizon = 1\nsteps = 1";
    let poor = run(&scenario(PATH3, attacker, "kappa = 1.5\nrho = 1\nbeta = 1", game, FLAT));
    assert_eq!(poor.steps[0].actions.recovered, 0);
    let rich = run(&scenario(PATH3, attacker, "kappa = 2\nrho = 2\nbeta = 1", game, FLAT));
    assert_eq!(rich.steps[0].actions.recovered, 0b11);
}

#[test]
fn strong_attack_forever_when_kappa_equals_rho_equals_beta_strong() {
    // 1.1 is not a binary fraction: float budgets would run dry at some k.
    let s = scenario(
        "n = 2\nedges = [[1, 2]]\nweight = 0.3",
        "kappa = 1.1\nrho = 1.1\nbeta = 0.5\nbeta_strong = 1.1",
        "kappa = 1\nrho = 1\nbeta = 1",
        "a = 0\nb = 1\nhorizon = 1\nsteps = 200",
        "[1.0, -1.0]",
    );
    let r = run(&s);
    for st in &r.steps {
        assert_eq!(st.actions.strong, 1, "step {}", st.k);
        assert_eq!(st.attacker_energy.to_string(), "1.1");
    }
    assert!(!r.clusters.consensus());
    assert_eq!(r.trajectory.last().unwrap(), &vec![1.0, -1.0]);
}

/// Examples whose first game's brute-force tree has more nodes than this
/// take too long for a test (`ten-graphml.toml`, the graph of Sec. 8.1.2
/// with h = 3: about 4e7 in its first game, more as energy builds up); they
/// run with the exact solver only.
const BRUTE_LIMIT: f64 = 1e7;

#[test]
fn examples_agree_between_solvers() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let s = Scenario::load(&path).unwrap();
            let root = State { x: s.x0.clone(), e_a: s.model.attacker.kappa, e_d: s.model.defender.kappa };
            if estimate::brute_tree_size(&s.model, &root) > BRUTE_LIMIT {
                // Too large for brute force: the example runs with its own
                // solver (the exact one, or the bounded one on networks
                // past exact search).
                rolling::simulate(&s, s.solver.build().as_ref(), &mut []).unwrap();
                continue;
            }
            run(&s);
            seen += 1;
        }
    }
    assert!(seen >= 3, "examples/ holds the paper's scenarios");
}
