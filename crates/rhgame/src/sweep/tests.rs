//! Tests of the sweep module: sweep files and their checks, grids, initial states and result files.
#![expect(clippy::float_cmp, reason = "the values must be exact, bit for bit")]

use std::path::{Path, PathBuf};

use super::*;
use crate::report::Summary;
use crate::rolling;
use crate::scenario::Scenario;

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

fn sweep(text: &str) -> Result<Sweep, SweepError> {
    Sweep::from_toml_str(text, "s.sweep.toml", &examples())
}

/// The error's key and message; the message must contain every needle.
fn refused(text: &str, key: &str, needles: &[&str]) -> String {
    let e = sweep(text).unwrap_err();
    let SweepError::Definition { file, key: got, message } = &e else { panic!("{e:?}") };
    assert_eq!(file, "s.sweep.toml");
    assert_eq!(got.as_deref(), Some(key), "{message}");
    for n in needles {
        assert!(message.contains(n), "expected {n:?} in {message:?}");
    }
    message.clone()
}

const BASE: &str = "base = \"path4.toml\"\n";

#[test]
fn ranges_give_exact_decimals() {
    let s = sweep(&format!("{BASE}[axes]\n\"game.a\" = {{ from = 0.0, to = 1.0, step = 0.05 }}\n")).unwrap();
    assert_eq!(s.axes[0].values.len(), 21);
    assert_eq!(s.axes[0].values[7], toml::Value::Float(0.35));
    assert_eq!(s.points[7].columns, ["0.35"]);
    assert_eq!(s.points[7].scenario.model.a, 0.35);
    assert_eq!(s.points[20].columns, ["1"]);
    // Downwards, with an end off the grid, and in integers.
    let s = sweep(&format!("{BASE}[axes]\n\"game.a\" = {{ from = 1, to = 0.05, step = -0.3 }}\n")).unwrap();
    let got: Vec<String> = s.points.iter().map(|p| p.columns[0].clone()).collect();
    assert_eq!(got, ["1", "0.7", "0.4", "0.1"]);
    let s = sweep(&format!("{BASE}[axes]\n\"game.steps\" = {{ from = 5, to = 9, step = 2 }}\n")).unwrap();
    assert_eq!(s.axes[0].values, [5, 7, 9].map(toml::Value::Integer));
    let s = sweep(&format!("{BASE}[axes]\n\"game.a\" = {{ from = 0.5, to = 0.5, step = 1 }}\n")).unwrap();
    assert_eq!(s.points.len(), 1);
}

#[test]
fn grid_points_are_row_major_in_file_order() {
    let s = sweep(&format!("{BASE}[axes]\n\"game.horizon\" = [1, 2, 3]\n\"attacker.rho\" = [1.1, 2.6]\n")).unwrap();
    assert_eq!(s.columns(), ["game.horizon", "attacker.rho"]);
    let got: Vec<Vec<String>> = s.points.iter().map(|p| p.columns.clone()).collect();
    assert_eq!(got[..3], [vec!["1", "1.1"], vec!["1", "2.6"], vec!["2", "1.1"]]);
    assert_eq!(s.points[5].scenario.model.horizon, 3);
    assert_eq!(s.points[5].scenario.model.attacker.rho.to_string(), "2.6");
    assert_eq!(s.points[1].scenario.model.attacker.rho.to_string(), "2.6");
    assert_eq!(s.cases(), 6);
    assert_eq!(s.describe_point(1), "game.horizon = 1, attacker.rho = 2.6");
}

#[test]
fn nested_axis_tables_and_any_key_work() {
    let s =
        sweep(&format!("{BASE}[axes.game]\nhorizon = [1, 2]\n[axes.graph]\nkind = [\"path\", \"star\"]\n")).unwrap();
    assert_eq!(s.columns(), ["game.horizon", "graph.kind"]);
    assert_eq!(s.points[1].columns, ["1", "star"]);
    assert_eq!(s.points[1].scenario.model.graph.n(), 4);
}

#[test]
fn derived_keys_are_exact() {
    let s = sweep(&format!(
        "{BASE}[axes]\n\"game.a\" = {{ from = 0.0, to = 1.0, step = 0.05 }}\n[derive]\n\"game.b\" = \"1 - game.a\"\n\"game.steps\" = \"2 * game.horizon + 1\"\n"
    ))
    .unwrap();
    assert_eq!(s.columns(), ["game.a", "game.b", "game.steps"]);
    assert_eq!(s.points[7].columns, ["0.35", "0.65", "5"]);
    assert_eq!(s.points[7].scenario.model.b, 0.65);
    assert_eq!(s.points[7].scenario.steps, 5);
    assert_eq!(s.points[0].columns[1], "1");
}

#[test]
fn random_initial_states_depend_on_seed_and_index_only() {
    let s = sweep(&format!(
        "{BASE}[axes]\n\"game.horizon\" = [1, 2]\n[initial_states]\ncount = 3\nlow = -1.0\nhigh = 1.0\nseed = 7\n"
    ))
    .unwrap();
    assert_eq!(s.cases(), 6);
    assert_eq!(s.locate(4), (1, 1));
    assert_eq!(s.scenario(1).x0, s.scenario(4).x0);
    assert_ne!(s.scenario(1).x0, s.scenario(2).x0);
    assert_eq!(s.scenario(1).x0, rng::initial_state(7, 1, 4, -1.0, 1.0));
    assert_eq!(s.scenario(4).model.horizon, 2);
    // The case's table holds its own state, so that it reads back as the case.
    let case = s.scenario(4);
    let again = Scenario::from_table(&case.table(), "again", None).unwrap();
    assert_eq!((again.x0, again.model.horizon), (case.x0, 2));
    // Without [initial_states]: the base's x, one state per point.
    let s = sweep(&format!("{BASE}[axes]\n\"game.horizon\" = [1, 2]\n")).unwrap();
    assert_eq!(s.cases(), 2);
    assert_eq!(s.scenario(1).x0, [1.0, 0.75, 0.75, -1.0]);
}

#[test]
fn seeds_give_one_case_per_game_seed() {
    let s = sweep(&format!("{BASE}[axes]\n\"game.horizon\" = [1, 2]\n[initial_states]\nseeds = 3\n")).unwrap();
    assert_eq!(s.cases(), 6);
    assert_eq!(s.locate(4), (1, 1));
    for case in 0..6 {
        let scenario = s.scenario(case);
        assert_eq!(scenario.seed, case % 3);
        assert_eq!(scenario.x0, [1.0, 0.75, 0.75, -1.0]);
        // The case's table holds its seed, so that it reads back as the case.
        let again = Scenario::from_table(&scenario.table(), "again", None).unwrap();
        assert_eq!(again.seed, case % 3);
    }
    refused(
        &format!("{BASE}[initial_states]\nseeds = 3\ncount = 2\n"),
        "initial_states.count",
        &["cannot be given with"],
    );
    refused(&format!("{BASE}[initial_states]\nseeds = 0\n"), "initial_states.seeds", &["integer >= 1"]);
    refused(
        &format!("{BASE}[axes]\n\"game.seed\" = [1, 2]\n[initial_states]\nseeds = 2\n"),
        "initial_states.seeds",
        &["keep one"],
    );
}

#[test]
fn run_case_matches_a_plain_run() {
    let s = sweep(&format!("{BASE}[axes]\n\"game.horizon\" = [1, 2]\n")).unwrap();
    let r = s.run_case(1).unwrap();
    let scenario = Scenario::load(&examples().join("path4.toml")).unwrap();
    let run = rolling::simulate(&scenario, scenario.solver.build().as_ref(), &mut []).unwrap();
    let summary = Summary::new("x", &scenario, &run);
    assert_eq!(r.case, 1);
    assert_eq!(r.total_applied_utility, summary.total_applied_utility);
    assert_eq!(r.nodes, summary.solver.nodes);
    assert_eq!(r.clusters_by_links, summary.clusters_by_links.len() as u64);
    assert_eq!(r.strong_attacks, summary.actions.strong);
}

#[test]
fn fingerprint_follows_what_determines_results() {
    let text = format!("{BASE}[axes]\n\"game.horizon\" = [1, 2]\n");
    let a = sweep(&text).unwrap().fingerprint;
    assert_eq!(a.len(), 16);
    assert_eq!(sweep(&format!("# a comment\n{text}")).unwrap().fingerprint, a);
    assert_ne!(sweep(&format!("{BASE}[axes]\n\"game.horizon\" = [1, 3]\n")).unwrap().fingerprint, a);
    assert_ne!(sweep(&text.replace("path4.toml", "path4-a01.toml")).unwrap().fingerprint, a);
    let with_states = format!("{text}[initial_states]\ncount = 2\nlow = 0\nhigh = 1\nseed = 1\n");
    let b = sweep(&with_states).unwrap().fingerprint;
    assert_ne!(b, a);
    assert_ne!(sweep(&with_states.replace("seed = 1", "seed = 2")).unwrap().fingerprint, b);
}

#[test]
fn unknown_keys_suggest_the_nearest() {
    refused("bse = \"path4.toml\"\n", "bse", &["unknown key `bse`; did you mean `base`?", "line 1"]);
    refused(&format!("{BASE}[axis]\n\"game.a\" = [0.1]\n"), "axis", &["did you mean `axes`?", "line 2"]);
    refused(
        &format!("{BASE}[axes]\n\"game.aa\" = [0.1]\n"),
        "axes.game.aa",
        &["axis `game.aa` is not a scenario key", "did you mean `game.a`?", "line 3"],
    );
    refused(
        &format!("{BASE}[axes]\n\"gme.a\" = [0.1]\n"),
        "axes.gme.a",
        &["unknown section [gme]; did you mean [game]?"],
    );
    refused(&format!("{BASE}[axes]\nhorizon = [1]\n"), "axes.horizon", &["did you mean `game.horizon`?"]);
    refused(
        &format!("{BASE}[axes]\n\"game.a\" = {{ from = 0, to = 1, stp = 0.1 }}\n"),
        "axes.game.a.stp",
        &["did you mean `step`?"],
    );
    refused(&format!("{BASE}[initial_states]\ncont = 3\n"), "initial_states.cont", &["did you mean `count`?"]);
    refused(&format!("{BASE}[derive]\n\"game.bb\" = \"1 - game.a\"\n"), "derive.game.bb", &["did you mean `game.b`?"]);
    refused(
        &format!("{BASE}[derive]\n\"game.b\" = \"1 - game.aa\"\n"),
        "derive.game.b",
        &["uses `game.aa`", "`game.a`?"],
    );
}

#[test]
fn bad_axes_are_refused() {
    refused(&format!("{BASE}[axes]\n\"game.horizon\" = []\n"), "axes.game.horizon", &["axis `game.horizon` is empty"]);
    refused(
        &format!("{BASE}[axes]\n\"game.a\" = {{ from = 0, to = 1, step = 0 }}\n"),
        "axes.game.a",
        &["step = 0; the step must not be 0"],
    );
    refused(
        &format!("{BASE}[axes]\n\"game.a\" = {{ from = 0, to = 1, step = -0.1 }}\n"),
        "axes.game.a",
        &["step = -0.1 but goes from 0 to 1", "sign"],
    );
    refused(&format!("{BASE}[axes]\n\"game.a\" = {{ from = 0, to = 1 }}\n"), "axes.game.a", &["missing step"]);
    refused(
        &format!("{BASE}[axes]\n\"game.a\" = {{ from = 0, to = \"1\", step = 1 }}\n"),
        "axes.game.a",
        &["`to`", "a string"],
    );
    refused(
        &format!("{BASE}[axes]\n\"game.a\" = 0.5\n"),
        "axes.game.a",
        &["must be a list of values", "found a float"],
    );
    refused(
        &format!("{BASE}[axes]\n\"game.a\" = {{ from = 0, to = 1, step = 1e-9 }}\n"),
        "axes.game.a",
        &["more than 1000000 values"],
    );
    refused(&format!("{BASE}[axes]\n\"game.a\" = [1]\n[axes.game]\na = [2]\n"), "axes.game.a", &["given twice"]);
    refused("[axes]\n\"game.a\" = [1]\n", "base", &["missing key `base`"]);
    refused(&format!("{BASE}axes = 3\n"), "axes", &["must be a table"]);
    refused("base = \"nope.toml\"\n", "base", &["cannot read base scenario", "nope.toml", "No such file"]);
}

#[test]
fn a_grid_too_large_is_refused_from_its_axes_lengths_alone() {
    // Counted before the base is read or any value is compared: a missing
    // base is not what the message is about.
    let axes =
        "[axes]\n\"game.a\" = { from = 0, to = 1, step = 0.00001 }\n\"game.b\" = { from = 0, to = 1, step = 0.001 }\n";
    let message = refused(&format!("base = \"nope.toml\"\n{axes}"), "axes", &["more than 1000000 grid points"]);
    assert!(!message.contains("nope.toml"), "{message}");
    refused(
        "base = \"nope.toml\"\n[axes]\n\"game.a\" = [0.1, 0.2]\n[initial_states]\ncount = 60000000\nlow = 0\nhigh = 1\n\
         seed = 1\n",
        "initial_states.count",
        &["2 grid points x 60000000 initial states", "more than 100000000 cases"],
    );
}

#[test]
fn repeated_axis_values_are_warned_about() {
    let s = sweep(&format!("{BASE}[axes]\n\"game.a\" = [0.5, 0.25, 0.5, 0.50]\n\"game.horizon\" = [1, 2]\n")).unwrap();
    assert_eq!(
        s.file_warnings,
        ["axis `game.a` has the value 0.5 3 times (values 1, 3, 4); its grid points repeat the same cases".to_string()]
    );
    assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    let s =
        sweep(&format!("{BASE}[axes]\n\"game.horizon\" = [1, 2]\n\"game.a\" = {{ from = 0, to = 1, step = 0.5 }}\n"))
            .unwrap();
    assert!(s.file_warnings.is_empty(), "{:?}", s.file_warnings);
}

#[test]
fn axis_values_are_counted_from_1() {
    refused(
        &format!("{BASE}[axes]\n\"game.a\" = [0.5, {{ x = 1 }}]\n"),
        "axes.game.a",
        &["value 2 of axis `game.a` must be a number, string, boolean or array, found a table"],
    );
}

#[test]
fn invalid_grid_points_name_the_values_and_the_scenario_error() {
    let m = refused(
        &format!("{BASE}[axes]\n\"game.horizon\" = [3, 1]\n\"game.period\" = [1, 2]\n"),
        "game.period",
        &["grid point 3 (game.horizon = 1, game.period = 2) is not a valid scenario", "path4.toml", "T = 2, h = 1"],
    );
    assert!(!m.contains("(line"), "{m}");
    refused(
        &format!("{BASE}[axes]\n\"game.a\" = [0.5, -1]\n"),
        "game.a",
        &["grid point 1 (game.a = -1)", "must be >= 0"],
    );
    refused(&format!("{BASE}[axes]\n\"graph.kind\" = [\"ring\"]\n"), "graph.kind", &["\"ring\""]);
}

#[test]
fn bad_initial_states_and_derives_are_refused() {
    let states = |body: &str| format!("{BASE}[initial_states]\n{body}\n");
    refused(&states("count = 0\nlow = 0\nhigh = 1\nseed = 1"), "initial_states.count", &["integer >= 1"]);
    refused(&states("count = 2.5\nlow = 0\nhigh = 1\nseed = 1"), "initial_states.count", &["must be an integer"]);
    refused(&states("count = 2\nlow = 1\nhigh = 0\nseed = 1"), "initial_states.low", &["above"]);
    refused(&states("count = 2\nlow = 0\nhigh = 1\nseed = -1"), "initial_states.seed", &[">= 0"]);
    refused(&states("count = 2\nlow = 0\nhigh = 1"), "initial_states", &["missing seed"]);
    refused(&states("count = 2\nlow = 0\nhigh = nan\nseed = 1"), "initial_states.high", &["finite number"]);
    refused(
        &states("count = 100000001\nlow = 0\nhigh = 1\nseed = 1"),
        "initial_states.count",
        &["more than 100000000 cases"],
    );
    refused(
        &states("count = 100000001\nlow = 0\nhigh = 1\nseed = 1"),
        "initial_states.count",
        &["1 grid point x 100000001 initial states is more than"],
    );
    let m = format!("{BASE}[axes]\n\"initial.x\" = [[1, 0, 0, 0]]\n");
    assert!(sweep(&m).is_ok());
    refused(&format!("{m}[initial_states]\ncount = 2\nlow = 0\nhigh = 1\nseed = 1\n"), "initial_states", &["keep one"]);
    let derive = |body: &str| format!("{BASE}[axes]\n\"game.a\" = [0.5]\n[derive]\n{body}\n");
    refused(&derive("\"game.b\" = \"1 -\""), "derive.game.b", &["ends too early"]);
    refused(&derive("\"game.b\" = 1"), "derive.game.b", &["expression in a string"]);
    refused(&derive("\"game.a\" = \"1\""), "derive.game.a", &["both an axis and a derived key"]);
    refused(&derive("\"game.b\" = \"game.b + 1\""), "derive.game.b", &["uses itself"]);
    refused(&derive("\"game.b\" = \"game.steps\"\n\"game.steps\" = \"3\""), "derive.game.b", &["derived below it"]);
    refused(
        &derive("\"game.b\" = \"1 / (game.a - 0.5)\""),
        "derive.game.b",
        &["grid point 0 (game.a = 0.5)", "division by zero"],
    );
    refused(&derive("\"game.b\" = \"graph.kind\""), "derive.game.b", &["`graph.kind` is string, not a number"]);
    refused(&derive("\"game.b\" = \"game.cluster_tol\""), "derive.game.b", &["not set by the base scenario"]);
}

#[test]
fn syntax_errors_give_the_line() {
    let e = sweep("base = \"path4.toml\"\n[axes]\n\"game.a\" = = 1\n").unwrap_err();
    assert!(e.to_string().starts_with("s.sweep.toml: TOML syntax error at line 3"), "{e}");
}

#[test]
fn shards_parse_and_partition() {
    assert_eq!("1/3".parse::<Shard>().unwrap(), Shard { index: 1, count: 3 });
    assert_eq!(Shard { index: 1, count: 3 }.to_string(), "1/3");
    for (spec, needle) in [
        ("3/3", "0 <= I < N; the shards of 3 are 0/3 to 2/3"),
        ("0/0", "N must be at least 1"),
        ("a/2", "I `a` is not a whole number"),
        ("-1/2", "not a whole number"),
        ("2", "expected I/N"),
    ] {
        let e = spec.parse::<Shard>().unwrap_err();
        assert!(e.to_string().contains(needle), "{spec}: {e}");
        assert!(e.to_string().starts_with(&format!("invalid --shard `{spec}`")), "{e}");
    }
    let shard = Shard { index: 1, count: 3 };
    assert_eq!(shard.cases(8).collect::<Vec<_>>(), [1, 4, 7]);
    assert!(shard.contains(4) && !shard.contains(5));
    assert_eq!(Shard::WHOLE.cases(3).collect::<Vec<_>>(), [0, 1, 2]);
}

#[test]
fn a_base_with_a_graph_file_resolves_it_against_its_own_directory() {
    // The tests run in crates/rhgame: the file resolves only against examples/.
    let s =
        sweep("base = \"ten-graphml.toml\"\n[axes]\n\"game.horizon\" = [1, 2]\n\"graph.weight\" = [0.05]\n").unwrap();
    assert_eq!(s.points.len(), 2);
    let g = &s.points[1].scenario.model.graph;
    assert_eq!((g.n(), g.m(), g.weights()[0]), (10, 13, 0.05));
    let listed = Scenario::load(&examples().join("../bench/ten-h3.toml")).unwrap();
    assert_eq!(g.edges(), listed.model.graph.edges());
    assert_eq!(s.points[1].scenario.origin.dir(), Some(examples().as_path()));
    let m = refused(
        "base = \"ten-graphml.toml\"\n[axes]\n\"graph.file\" = [\"graphs/nine.graphml\"]\n",
        "graph.file",
        &[
            "grid point 0 (graph.file = graphs/nine.graphml) is not a valid scenario",
            "nine.graphml: cannot read the file",
        ],
    );
    assert!(!m.contains("(line"), "{m}");
}

#[test]
fn shipped_sweeps_load() {
    let paper = Sweep::load(&examples().join("paper/horizon-path.sweep.toml")).unwrap();
    assert_eq!((paper.points.len(), paper.cases()), (3, 3000));
    assert_eq!(paper.columns(), ["game.horizon"]);
    let s = paper.scenario(2999);
    assert_eq!((s.model.graph.n(), s.model.graph.m(), s.model.horizon, s.period, s.steps), (3, 2, 3, 1, 20));
    assert_eq!(s.model.attacker.kappa.to_string(), "7");
    assert_eq!(s.model.attacker.beta_strong.to_string(), "1");
    assert!(s.x0.iter().all(|x| (-1.0..1.0).contains(x)));
    let forms = Sweep::load(&examples().join("sweeps/path4-forms.sweep.toml")).unwrap();
    assert_eq!((forms.points.len(), forms.cases(), forms.report_steps.as_slice()), (8, 160, &[9, 19][..]));
    assert!(forms.general_sum);
    let weights = Sweep::load(&examples().join("sweeps/path4-weights.sweep.toml")).unwrap();
    assert_eq!((weights.points.len(), weights.cases()), (189, 3780));
    assert_eq!(weights.points[7 * 9].columns, ["0.35", "1", "1", "0.65"]);
}

#[test]
fn a_base_from_memory_gives_the_same_sweep() {
    let text = format!("{BASE}[axes]\n\"game.a\" = [0.1, 0.9]\n");
    let from_dir = sweep(&text).unwrap();
    let base_text = std::fs::read_to_string(examples().join("path4.toml")).unwrap();
    let mut asked = None;
    let from_memory = Sweep::from_toml_str_with_base(&text, "s.sweep.toml", |base| {
        asked = Some(base.to_string());
        (from_dir.base.clone(), Ok(base_text.clone()))
    })
    .unwrap();
    assert_eq!(asked.as_deref(), Some("path4.toml"));
    assert_eq!(from_memory, from_dir);
    // A base the reader cannot supply is refused with the reader's name and reason.
    let e = Sweep::from_toml_str_with_base(&text, "s.sweep.toml", |_| {
        ("built-in path4.toml".to_string(), Err(std::io::Error::from(std::io::ErrorKind::NotFound)))
    })
    .unwrap_err();
    let SweepError::Definition { key, message, .. } = &e else { panic!("{e:?}") };
    assert_eq!(key.as_deref(), Some("base"));
    assert!(message.contains("cannot read base scenario built-in path4.toml"), "{message}");
}

#[test]
fn readings_and_player_keys_are_axes() {
    let s = sweep(&format!(
        "{BASE}[axes]\n\"model.attacker_ties\" = [\"paper\", \"spend_at_end\"]\n\"attacker.horizon\" = [1, 2, 3]\n"
    ))
    .unwrap();
    assert_eq!(s.columns(), ["model.attacker_ties", "attacker.horizon"]);
    assert_eq!(s.points[4].columns, ["spend_at_end", "2"]);
    assert_eq!(s.describe_point(3), "model.attacker_ties = spend_at_end, attacker.horizon = 1");
    let point = &s.points[3].scenario;
    assert_eq!(point.model.reading.attacker_ties, crate::game::Ties::SpendAtEnd);
    assert_eq!((point.timing.attacker.horizon, point.timing.defender.horizon), (1, 2));
    assert!(!point.timing.is_uniform() && s.points[4].scenario.timing.is_uniform());
    // A case runs as the scenario file with those keys would.
    let text = std::fs::read_to_string(examples().join("path4.toml")).unwrap();
    let text = text.replace("beta_strong = 2.0", "beta_strong = 2.0\nhorizon = 1")
        + "\n[model]\nattacker_ties = \"spend_at_end\"\n";
    let alone = Scenario::from_toml_str(&text, "p.toml").unwrap();
    let run = rolling::simulate(&alone, alone.solver.build().as_ref(), &mut []).unwrap();
    let r = s.run_case(3).unwrap();
    assert_eq!(r.total_applied_utility, run.total_applied_utility() + 0.0);
    assert_eq!(r.nodes, run.nodes());
    // String axes are refused with the scenario's message for a bad option.
    refused(
        &format!("{BASE}[axes]\n\"model.supply\" = [\"after_step\", \"later\"]\n"),
        "model.supply",
        &["grid point 1 (model.supply = later)", "\"before_step\""],
    );
}

/// The applied utility summed over steps 0..=k: with `last_game = "full"`
/// the first k + 1 steps of a run are those of a run of K = k + 1 steps.
fn utility_of_shorter_run(scenario: &Scenario, k: usize) -> (f64, u64) {
    let short = scenario.with_values(&[("game.steps", toml::Value::Integer(i64::try_from(k).unwrap() + 1))]).unwrap();
    let run = rolling::simulate(&short, short.solver.build().as_ref(), &mut []).unwrap();
    let summary = Summary::new("x", &short, &run);
    (summary.total_applied_utility, summary.actions.strong + summary.actions.normal + summary.actions.recovered)
}

#[test]
fn report_steps_give_totals_up_to_each_step() {
    let s = sweep(&format!(
        "{BASE}report_steps = [0, 9, 19]\n[axes]\n\"game.horizon\" = [1, 2]\n\
         [initial_states]\ncount = 2\nlow = -1\nhigh = 1\nseed = 3\n"
    ))
    .unwrap();
    assert_eq!(s.report_steps, [0, 9, 19]);
    assert!(!s.general_sum);
    for case in 0..s.cases() {
        let r = s.run_case(case).unwrap();
        assert_eq!(r.total_defender_utility, None);
        assert_eq!(r.to_steps.len(), 3);
        let scenario = s.scenario(case);
        for (&k, c) in s.report_steps.iter().zip(&r.to_steps) {
            let (utility, edge_steps) = utility_of_shorter_run(&scenario, k);
            assert!((c.utility - utility).abs() <= 1e-12 * utility.abs().max(1.0), "case {case}, k = {k}");
            assert_eq!(c.strong + c.normal + c.recovered, edge_steps, "case {case}, k = {k}");
            assert_eq!(c.defender_utility, None);
        }
        // Up to the last step: the run's totals.
        let last = &r.to_steps[2];
        assert_eq!((last.strong, last.normal, last.recovered), (r.strong_attacks, r.normal_attacks, r.recoveries));
        assert_eq!(last.utility, r.total_applied_utility);
        // Totals grow with k: edge-steps never come undone.
        assert!(r.to_steps.windows(2).all(|w| w[0].strong <= w[1].strong && w[0].recovered <= w[1].recovered));
    }
    let manifest = results::Manifest::new(&s, Shard::WHOLE);
    assert!(manifest.result_columns().contains(&"recovered_to_9".to_string()));
}

#[test]
fn a_general_sum_point_adds_the_defender_utility() {
    let s = sweep(&format!("{BASE}report_steps = [4]\n[axes]\n\"defender.cost_weight\" = [0, 1.5]\n")).unwrap();
    assert!(s.general_sum);
    assert!(s.points[0].scenario.model.general.is_none() && s.points[1].scenario.model.general.is_some());
    // The zero-sum point: r^D = -r, so the defender's totals are the attacker's negated.
    let zero = s.run_case(0).unwrap();
    assert_eq!(zero.total_defender_utility, Some(-zero.total_applied_utility));
    let c = &zero.to_steps[0];
    assert_eq!(c.defender_utility, Some(-c.utility));
    // The general-sum point: the sum of r^D_k that the run reports.
    let general = s.run_case(1).unwrap();
    let scenario = s.scenario(1);
    let run = rolling::simulate(&scenario, scenario.solver.build().as_ref(), &mut []).unwrap();
    let summary = Summary::new("x", &scenario, &run);
    assert_eq!(general.total_defender_utility, summary.total_defender_utility);
    let columns = results::Manifest::new(&s, Shard::WHOLE).result_columns();
    assert_eq!(
        columns[9..],
        [
            "total_defender_utility",
            "strong_to_4",
            "normal_to_4",
            "recovered_to_4",
            "utility_to_4",
            "defender_utility_to_4"
        ]
    );
}

#[test]
fn bad_report_steps_are_refused() {
    refused(
        &format!("{BASE}report_steps = [9, 20]\n[axes]\n\"game.horizon\" = [1, 2]\n"),
        "report_steps",
        &[
            "item 2 of `report_steps`, k = 20, is not a step of grid point 0 (game.horizon = 1)",
            "K = 20 steps (k = 0..=19)",
            "line 2",
        ],
    );
    // Each point's own K.
    refused(
        &format!("{BASE}report_steps = [9]\n[axes]\n\"game.steps\" = [20, 9]\n"),
        "report_steps",
        &["k = 9, is not a step of grid point 1 (game.steps = 9)"],
    );
    let m = refused(&format!("{BASE}report_steps = [20]\n"), "report_steps", &["grid point 0, whose run has"]);
    assert!(!m.contains("()"), "{m}");
    refused(&format!("{BASE}report_steps = 9\n"), "report_steps", &["must be a list of steps such as [9, 19]"]);
    refused(&format!("{BASE}report_steps = [1, -1]\n"), "report_steps", &["item 2", "whole number >= 0, found -1"]);
    refused(&format!("{BASE}report_steps = [1.5]\n"), "report_steps", &["found 1.5"]);
    refused(&format!("{BASE}report_steps = [\"9\"]\n"), "report_steps", &["found a string"]);
    refused(&format!("{BASE}report_steps = [3, 1, 3]\n"), "report_steps", &["lists k = 3 twice (items 1 and 3)"]);
    refused(&format!("{BASE}report_step = [3]\n"), "report_step", &["did you mean `report_steps`?"]);
}

#[test]
fn the_fingerprint_follows_the_report_steps() {
    let text = format!("{BASE}[axes]\n\"game.horizon\" = [1, 2]\n");
    let plain = sweep(&text).unwrap().fingerprint;
    assert_eq!(sweep(&format!("report_steps = []\n{text}")).unwrap().fingerprint, plain);
    let nine = sweep(&format!("report_steps = [9]\n{text}")).unwrap().fingerprint;
    assert_ne!(nine, plain);
    assert_ne!(sweep(&format!("report_steps = [9, 10]\n{text}")).unwrap().fingerprint, nine);
    assert_ne!(sweep(&format!("report_steps = [10]\n{text}")).unwrap().fingerprint, nine);
}

/// A sweep of `text` whose base is `path4.toml` with two attacker types.
fn typed_sweep(text: &str) -> Result<Sweep, SweepError> {
    let base = std::fs::read_to_string(examples().join("path4.toml")).unwrap()
        + "[[attacker.types]]\nname = \"weak\"\nprior = 0.5\nkappa = 1.0\n\
           [[attacker.types]]\nname = \"strong\"\nprior = 0.5\n";
    Sweep::from_toml_str_with_base(&format!("{BASE}{text}"), "s.sweep.toml", |_| ("typed.toml".to_string(), Ok(base)))
}

#[test]
fn the_keys_of_a_type_are_axes_and_derived_keys() {
    let s = typed_sweep(
        "[axes]\n\"attacker.types.weak.kappa\" = [0.5, 2]\n\"attacker.types.weak.prior\" = [0.25, 0.5]\n\
         [derive]\n\"attacker.types.strong.prior\" = \"1 - attacker.types.weak.prior\"\n",
    )
    .unwrap();
    assert_eq!(s.columns(), ["attacker.types.weak.kappa", "attacker.types.weak.prior", "attacker.types.strong.prior"]);
    assert_eq!(s.points[2].columns, ["2", "0.25", "0.75"]);
    let types = &s.points[2].scenario.types.attacker;
    assert_eq!(types.priors(), [0.25, 0.75]);
    assert_eq!(
        (types.types[0].params.kappa.to_string(), types.types[1].params.kappa.to_string()),
        ("2".into(), "2.6".into())
    );
    let column = crate::format::sweep::point_column("attacker.types.weak.kappa");
    assert_eq!(column.ty, crate::format::ColumnType::Float);
    // Priors that do not sum to 1, a type the base does not list, a key no type has.
    let refused = |text: &str, want: &str, needles: &[&str]| {
        let e = typed_sweep(text).unwrap_err();
        let SweepError::Definition { key, message, .. } = &e else { panic!("{e:?}") };
        assert_eq!(key.as_deref(), Some(want), "{message}");
        for n in needles {
            assert!(message.contains(n), "expected {n:?} in {message:?}");
        }
    };
    refused(
        "[axes]\n\"attacker.types.weak.prior\" = [0.5, 0.25]\n",
        "attacker.types",
        &["grid point 1 (attacker.types.weak.prior = 0.25)", "sum to 0.75, not 1"],
    );
    refused(
        "[axes]\n\"attacker.types.medium.kappa\" = [1]\n",
        "attacker.types.medium.kappa",
        &["has no type of that name; its types are \"weak\", \"strong\""],
    );
    refused(
        "[axes]\n\"attacker.types.weak.horizon\" = [1]\n",
        "axes.attacker.types.weak.horizon",
        &["a type may override only the energy keys"],
    );
}
