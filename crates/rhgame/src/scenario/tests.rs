//! Tests of the scenario module: reading scenario files, their checks and messages.
#![expect(clippy::float_cmp, reason = "the values are parsed, not computed")]
use super::*;
use crate::energy::Energy;
use crate::game::DefenderParams;
use crate::graph::families;
use crate::incomplete::{PlayerTypes, Types};
use crate::payoff::ZLaplacian;
use crate::solver::SolverKind;

const VALID: &str = r"# a comment
[graph]
n = 4
edges = [[1,2],[2,3],[3,4]]
weight = 0.2
[initial]
x = [1.0, 0.75, 0.75, -1.0]
[attacker]
kappa = 2.6
rho = 1.1
beta = 1.0
beta_strong = 2.0
[defender]
kappa = 0.8
rho = 0.3
beta = 1.0
[game]
a = 0.9
b = 0.1
horizon = 2
period = 1
steps = 20
";

fn dec(s: &str) -> Energy {
    Energy::parse_decimal(s).unwrap()
}

/// `VALID` with the line starting with `prefix` replaced by `line`
/// (removed when `line` is empty).
fn with(prefix: &str, line: &str) -> String {
    let mut found = false;
    let out: Vec<&str> = VALID
        .lines()
        .filter_map(|l| {
            if !found && l.starts_with(prefix) {
                found = true;
                (!line.is_empty()).then_some(line)
            } else {
                Some(l)
            }
        })
        .collect();
    assert!(found, "no line starts with {prefix}");
    out.join("\n") + "\n"
}

/// `VALID` with `extra` appended after the line starting with `after`.
fn insert(after: &str, extra: &str) -> String {
    let mut out = String::new();
    for l in VALID.lines() {
        out.push_str(l);
        out.push('\n');
        if l.starts_with(after) {
            out.push_str(extra);
            out.push('\n');
        }
    }
    out
}

fn err(text: &str) -> ScenarioError {
    match Scenario::from_toml_str(text, "s.toml") {
        Ok(s) => panic!("expected an error, got {s:?}"),
        Err(e) => e,
    }
}

#[track_caller]
fn assert_err(text: &str, key: &str, parts: &[&str]) -> ScenarioError {
    let e = err(text);
    assert_eq!(e.file, "s.toml");
    assert_eq!(e.key.as_deref(), Some(key), "message: {}", e.message);
    for p in parts {
        assert!(e.message.contains(p), "message {:?} lacks {p:?}", e.message);
    }
    e
}

#[test]
fn valid_scenario_parses_to_expected_values() {
    let s = Scenario::from_toml_str(VALID, "s.toml").unwrap();
    let m = &s.model;
    assert_eq!(m.graph.n(), 4);
    assert_eq!(m.graph.edges(), &[(0, 1), (1, 2), (2, 3)]);
    assert_eq!(m.graph.weights(), &[0.2, 0.2, 0.2]);
    assert_eq!(s.x0, vec![1.0, 0.75, 0.75, -1.0]);
    assert_eq!(m.attacker.kappa, dec("2.6"));
    assert_eq!(m.attacker.rho, dec("1.1"));
    assert_eq!(m.attacker.rho.raw(), 11 * crate::energy::SCALE / 10);
    assert_eq!(m.attacker.beta, Energy::from_int(1));
    assert_eq!(m.attacker.beta_strong, Energy::from_int(2));
    assert_eq!(m.defender, DefenderParams { kappa: dec("0.8"), rho: dec("0.3"), beta: Energy::from_int(1) });
    assert_eq!((m.a, m.b, m.horizon), (0.9, 0.1, 2));
    assert_eq!((s.period, s.steps), (1, 20));
    assert_eq!(m.z_laplacian, ZLaplacian::Complete);
    assert_eq!(s.solver, SolverKind::Exact);
    assert_eq!(s.cluster_window, 10);
    assert_eq!(s.cluster_tol, 1e-3);
    assert_eq!(s.max_nodes, DEFAULT_MAX_NODES);
    assert!(s.warnings.is_empty(), "{:?}", s.warnings);
}

#[test]
fn optional_keys_are_read() {
    let text = insert(
        "steps",
        "z_laplacian = \"graph\"\nsolver = \"brute\"\ncluster_window = 3\ncluster_tol = 1e-6\nmax_nodes = 1e9",
    );
    let s = Scenario::from_toml_str(&text, "s.toml").unwrap();
    assert_eq!(s.model.z_laplacian, ZLaplacian::Graph);
    assert_eq!(s.solver, SolverKind::Brute);
    assert_eq!(s.cluster_window, 3);
    assert_eq!(s.cluster_tol, 1e-6);
    assert_eq!(s.max_nodes, 1_000_000_000);
    let s = Scenario::from_toml_str(&with("horizon", "horizon = 3").replace("period = 1", "period = 3"), "s").unwrap();
    assert_eq!((s.model.horizon, s.period), (3, 3));
    let s = Scenario::from_toml_str(&with("period", ""), "s").unwrap();
    assert_eq!(s.period, 1);
}

#[test]
fn integer_and_float_spellings_are_both_accepted() {
    let text = VALID
        .replace("kappa = 2.6", "kappa = 3")
        .replace("beta = 1.0", "beta = 1")
        .replace("a = 0.9", "a = 1")
        .replace("steps = 20", "steps = 20.0")
        .replace("n = 4", "n = 4.0")
        .replace("[[1,2],[2,3],[3,4]]", "[[1.0,2],[2,3.0],[3,4]]")
        .replace("horizon = 2", "horizon = 2e0")
        .replace("x = [1.0, 0.75, 0.75, -1.0]", "x = [1, 0.75, 0.75, -1]");
    let s = Scenario::from_toml_str(&text, "s.toml").unwrap();
    assert_eq!(s.model.attacker.kappa, Energy::from_int(3));
    assert_eq!(s.model.attacker.beta, Energy::from_int(1));
    assert_eq!(s.model.defender.beta, Energy::from_int(1));
    assert_eq!(s.model.a, 1.0);
    assert_eq!((s.steps, s.model.horizon, s.model.graph.n()), (20, 2, 4));
    assert_eq!(s.model.graph.m(), 3);
    assert_eq!(s.x0, vec![1.0, 0.75, 0.75, -1.0]);
    let s = Scenario::from_toml_str(&insert("steps", "max_nodes = 5000"), "s").unwrap();
    assert_eq!(s.max_nodes, 5000);
}

#[test]
fn energies_use_the_decimal_written() {
    // 0.1 + 0.2 is exactly 0.3, and 17 significant digits are kept exactly.
    let text = VALID.replace("rho = 1.1", "rho = 0.30000000000000001");
    let s = Scenario::from_toml_str(&text, "s").unwrap();
    assert_eq!(s.model.attacker.rho, dec("0.30000000000000001"));
    let text = VALID.replace("rho = 1.1", "rho = 1_000.5");
    assert_eq!(Scenario::from_toml_str(&text, "s").unwrap().model.attacker.rho, dec("1000.5"));
}

#[test]
fn families_build_their_edges() {
    let text = with("edges", "kind = \"complete\"")
        .replace("n = 4", "n = 5")
        .replace("x = [1.0, 0.75, 0.75, -1.0]", "x = [1.0, 0.75, 0.75, -1.0, 0.0]");
    let text = text.replace("weight = 0.2", "weight = 0.1");
    let s = Scenario::from_toml_str(&text, "s").unwrap();
    assert_eq!(s.model.graph.m(), 10);
    assert_eq!(s.model.graph.edges(), families::complete(5).as_slice());
    for (kind, m) in [("path", 3), ("cycle", 4), ("star", 3)] {
        let s = Scenario::from_toml_str(&with("edges", &format!("kind = \"{kind}\"")), "s").unwrap();
        assert_eq!(s.model.graph.m(), m, "{kind}");
    }
}

/// `VALID` with its graph replaced by `graph` (the lines after `[graph]`
/// up to `weight`), and `n` initial states.
fn with_graph(graph: &str, n: usize) -> String {
    let x: Vec<String> = (0..n).map(|i| format!("{i}.0")).collect();
    VALID
        .replace("n = 4\nedges = [[1,2],[2,3],[3,4]]\nweight = 0.2", graph)
        .replace("x = [1.0, 0.75, 0.75, -1.0]", &format!("x = [{}]", x.join(", ")))
}

#[test]
fn generated_families() {
    let s = Scenario::from_toml_str(&with_graph("n = 6\nkind = \"max_connectivity\"\nm = 9\nweight = 0.1", 6), "s")
        .unwrap();
    assert_eq!(s.model.graph.m(), 9);
    assert_eq!(s.model.graph.edges(), families::max_connectivity(6, 9).unwrap().as_slice());
    let s = Scenario::from_toml_str(&with_graph("kind = \"grid\"\nrows = 2\ncols = 3\nweight = 0.2", 6), "s").unwrap();
    assert_eq!((s.model.graph.n(), s.model.graph.m()), (6, 7));
    let s = Scenario::from_toml_str(&with_graph("n = 6\nkind = \"grid\"\nrows = 3\ncols = 2\nweight = 0.2", 6), "s")
        .unwrap();
    assert_eq!(s.model.graph.edges(), families::grid(3, 2).as_slice());
    let text = with_graph("n = 7\nkind = \"erdos_renyi\"\np = 0.5\nseed = 3\nweight = 0.1", 7);
    let a = Scenario::from_toml_str(&text, "s").unwrap();
    let b = Scenario::from_toml_str(&text, "s").unwrap();
    assert_eq!(a.model.graph, b.model.graph, "deterministic given the seed");
    assert_eq!(a.model.graph.edges(), families::erdos_renyi(7, 0.5, 3, 1000).unwrap().as_slice());
    let text = with_graph("n = 9\nkind = \"geometric\"\nm = 14\nseed = 4\nweight = 0.05", 9);
    let a = Scenario::from_toml_str(&text, "s").unwrap();
    assert_eq!(a.model.graph, Scenario::from_toml_str(&text, "s").unwrap().model.graph, "deterministic given the seed");
    assert_eq!(a.model.graph.m(), 14);
    assert_eq!(a.model.graph.edges(), families::geometric(9, 14, 4, 1000).unwrap().as_slice());
}

#[test]
fn family_keys_are_checked() {
    let g = |graph: &str, n| with_graph(graph, n);
    assert_err(
        &g("n = 6\nkind = \"max_connectivity\"\nweight = 0.1", 6),
        "graph.m",
        &["missing key `graph.m`", "\"max_connectivity\" needs `graph.m`"],
    );
    assert_err(
        &g("n = 6\nkind = \"max_connectivity\"\nm = 4\nweight = 0.1", 6),
        "graph.m",
        &["`graph.m` = 4 is out of range for `graph.n` = 6", "between 5 and 15 edges"],
    );
    assert_err(&g("n = 50\nkind = \"max_connectivity\"\nm = 1025\nweight = 0.001", 50), "graph.m", &["at most 1024"]);
    assert_err(
        &g("n = 4\nkind = \"path\"\nm = 3\nweight = 0.2", 4),
        "graph.m",
        &[
            "`graph.m` is only used with `graph.kind` = \"max_connectivity\" or \"geometric\" (here `graph.kind` = \"path\")",
        ],
    );
    assert_err(
        &g("n = 4\nedges = [[1,2],[2,3],[3,4]]\nrows = 2\nweight = 0.2", 4),
        "graph.rows",
        &["only used with `graph.kind` = \"grid\"", "listed in `graph.edges`"],
    );
    assert_err(
        &g("kind = \"grid\"\nrows = 2\nweight = 0.2", 4),
        "graph.cols",
        &["needs `graph.rows` and `graph.cols`"],
    );
    assert_err(&g("kind = \"path\"\nweight = 0.2", 4), "graph.n", &["missing key `graph.n`"]);
    assert_err(
        &g("n = 5\nkind = \"grid\"\nrows = 2\ncols = 3\nweight = 0.2", 5),
        "graph.n",
        &["2 x 3 grid has 6 agents"],
    );
    assert_err(&g("kind = \"grid\"\nrows = 1\ncols = 1\nweight = 0.2", 1), "graph.rows", &["at least 2 agents"]);
    assert_err(
        &g("kind = \"grid\"\nrows = 24\ncols = 24\nweight = 0.2", 576),
        "graph.rows",
        &["1104 edges", "at most 1024"],
    );
    assert_err(&g("kind = \"grid\"\nrows = 0\ncols = 3\nweight = 0.2", 3), "graph.rows", &[">= 1"]);
    assert_err(
        &g("kind = \"grid\"\nrows = 1000000000000\ncols = 1000000000\nweight = 0.2", 3),
        "graph.rows",
        &["1000000000000 x 1000000000 grid", "at most 1024"],
    );
    assert_err(&g("kind = \"grid\"\nrows = 2\ncols = 3\nweight = 0.4", 6), "graph.weight", &["agent 2"]);
    assert_err(&g("n = 7\nkind = \"erdos_renyi\"\np = 0.5\nweight = 0.1", 7), "graph.seed", &["missing key"]);
    assert_err(&g("n = 7\nkind = \"erdos_renyi\"\np = 1.5\nseed = 1\nweight = 0.1", 7), "graph.p", &["<= 1"]);
    assert_err(&g("n = 7\nkind = \"erdos_renyi\"\np = 0\nseed = 1\nweight = 0.1", 7), "graph.p", &["> 0"]);
    assert_err(&g("n = 7\nkind = \"erdos_renyi\"\np = 0.5\nseed = -1\nweight = 0.1", 7), "graph.seed", &[">= 0"]);
    assert_err(
        &g("n = 30\nkind = \"erdos_renyi\"\np = 0.01\nseed = 1\nweight = 0.01", 30),
        "graph.p",
        &["no connected graph", "1000 tries", "raise `graph.p`"],
    );
    assert_err(
        &g("n = 60\nkind = \"erdos_renyi\"\np = 0.9\nseed = 1\nweight = 0.001", 60),
        "graph.p",
        &["more than 1024 edges", "lower `graph.p`"],
    );
    assert_err(
        &g("n = 7\nkind = \"erdos_renyi\"\np = 0.5\nseed = 1\nm = 9\nweight = 0.1", 7),
        "graph.m",
        &[
            "`graph.m` is only used with `graph.kind` = \"max_connectivity\" or \"geometric\" (here `graph.kind` = \"erdos_renyi\")",
        ],
    );
    assert_err(
        &g("n = 6\nkind = \"max_connectivity\"\nm = 9\nseed = 1\nweight = 0.1", 6),
        "graph.seed",
        &[
            "`graph.seed` is only used with `graph.kind` = \"erdos_renyi\" or \"geometric\" (here `graph.kind` = \"max_connectivity\")",
        ],
    );
    assert_err(&g("n = 4\nkind = \"grd\"\nweight = 0.2", 4), "graph.kind", &["did you mean \"grid\"?"]);
    assert_err(&g("n = 4\nkind = \"path\"\nsed = 3\nweight = 0.2", 4), "graph.sed", &["did you mean `graph.seed`?"]);
}

#[test]
fn geometric_keys_are_checked() {
    let g = |graph: &str, n| with_graph(graph, n);
    assert_err(
        &g("n = 6\nkind = \"geometric\"\nm = 4\nseed = 1\nweight = 0.1", 6),
        "graph.m",
        &["`graph.m` = 4 is out of range for `graph.n` = 6", "between 5 and 15 edges"],
    );
    assert_err(
        &g("n = 6\nkind = \"geometric\"\nm = 16\nseed = 1\nweight = 0.1", 6),
        "graph.m",
        &["`graph.m` = 16 is out of range for `graph.n` = 6", "between 5 and 15 edges"],
    );
    assert_err(
        &g("n = 2\nkind = \"geometric\"\nm = 2\nseed = 1\nweight = 0.1", 2),
        "graph.m",
        &["`graph.m` = 2 is out of range for `graph.n` = 2", "exactly 1 edge"],
    );
    assert_err(
        &g("n = 60\nkind = \"geometric\"\nm = 1025\nseed = 1\nweight = 0.001", 60),
        "graph.m",
        &["at most 1024"],
    );
    assert_err(
        &g("n = 6\nkind = \"geometric\"\nm = 9\nweight = 0.1", 6),
        "graph.seed",
        &["missing key `graph.seed`", "`graph.kind` = \"geometric\" needs `graph.m` and `graph.seed`"],
    );
    assert_err(
        &g("n = 6\nkind = \"geometric\"\nseed = 1\nweight = 0.1", 6),
        "graph.m",
        &["missing key `graph.m`", "`graph.kind` = \"geometric\" needs `graph.m` and `graph.seed`"],
    );
    assert_err(
        &g("n = 6\nkind = \"geometric\"\nm = 9\nseed = 1\np = 0.5\nweight = 0.1", 6),
        "graph.p",
        &["`graph.p` is only used with `graph.kind` = \"erdos_renyi\" (here `graph.kind` = \"geometric\")"],
    );
    assert_err(&g("n = 6\nkind = \"geometric\"\nm = 9\nseed = -1\nweight = 0.1", 6), "graph.seed", &[">= 0"]);
    // A tree of closest pairs on 40 random points: every drawing fails.
    assert_err(
        &g("n = 40\nkind = \"geometric\"\nm = 39\nseed = 1\nweight = 0.01", 40),
        "graph.m",
        &[
            "`graph.m` = 39 is too few edges for `graph.kind` = \"geometric\" with n = 40, seed = 1",
            "each of 1000 drawings",
            "raise `graph.m` (at most 780) or try another `graph.seed`",
        ],
    );
}

#[test]
fn unknown_family_lists_the_valid_ones() {
    assert_err(
        &with("edges", "kind = \"ring\""),
        "graph.kind",
        &["\"ring\"", "\"path\"", "\"cycle\"", "\"complete\"", "\"star\"", "line 4"],
    );
    assert_err(&with("edges", "kind = \"compete\""), "graph.kind", &["did you mean \"complete\"?"]);
    assert_err(&with("edges", "kind = 3"), "graph.kind", &["must be a string", "found an integer"]);
}

#[test]
fn complete_graph_too_big_is_rejected_before_building() {
    let x: Vec<String> = (0..46).map(|_| "0.0".to_string()).collect();
    let text = with("edges", "kind = \"complete\"")
        .replace("n = 4", "n = 46")
        .replace("x = [1.0, 0.75, 0.75, -1.0]", &format!("x = [{}]", x.join(", ")))
        .replace("weight = 0.2", "weight = 0.001");
    assert_err(&text, "graph.kind", &["1035 edges", "at most 1024"]);
    // A cycle on 1025 agents has 1025 edges.
    let x: Vec<String> = (0..1025).map(|_| "0.0".to_string()).collect();
    let text = with("edges", "kind = \"cycle\"")
        .replace("n = 4", "n = 1025")
        .replace("x = [1.0, 0.75, 0.75, -1.0]", &format!("x = [{}]", x.join(", ")));
    assert_err(&text, "graph.kind", &["1025 edges", "at most 1024"]);
}

#[test]
fn too_many_listed_edges() {
    let edges: Vec<String> = (1..=1025).map(|i| format!("[{i},{}]", i + 1)).collect();
    let text = with("edges", &format!("edges = [{}]", edges.join(",")));
    assert_err(&text, "graph.edges", &["1025 edges", "at most 1024"]);
}

#[test]
fn syntax_error_gives_line_and_column() {
    let text = "[graph]\nn = 4\nedges = = [[1,2]]\n";
    let e = err(text);
    assert_eq!(e.key, None);
    assert!(e.message.starts_with("TOML syntax error at line 3, column 9"), "{}", e.message);
    let e = err("[graph\nn = 4\n");
    assert!(e.message.contains("line 1"), "{}", e.message);
    let e = err(&format!("{VALID}steps = 5\n"));
    assert!(e.message.contains("line 23") && e.message.contains("duplicate key"), "{}", e.message);
    assert_eq!(e.to_string(), format!("s.toml: {}", e.message));
}

#[test]
fn unknown_keys_suggest_the_nearest() {
    let e = assert_err(
        &VALID.replace("kappa = 2.6", "kapa = 2.6"),
        "attacker.kapa",
        &["unknown key `attacker.kapa`; did you mean `attacker.kappa`?", "line 9"],
    );
    assert!(!e.message.contains("missing"));
    assert_err(&insert("beta_strong", "steps = 3"), "attacker.steps", &["did you mean `game.steps`?"]);
    assert_err(
        &insert("steps", "zzzzzz = 3"),
        "game.zzzzzz",
        &["unknown key `game.zzzzzz`", "a, b, horizon, period, steps"],
    );
    assert_err(&insert("steps", "step = 3"), "game.step", &["did you mean `game.steps`?"]);
}

#[test]
fn unknown_sections_suggest_the_nearest() {
    assert_err(
        &VALID.replace("[attacker]", "[atacker]"),
        "atacker",
        &["unknown section [atacker]; did you mean [attacker]?", "line 8"],
    );
    assert_err(&format!("{VALID}[plot]\nx = 1\n"), "plot", &["unknown section [plot]", "[graph], [initial]"]);
    assert_err(&format!("steps = 3\n{VALID}"), "steps", &["did you mean `game.steps`?"]);
    assert_err(&format!("{VALID}[game.extra]\nq = 1\n"), "game.extra", &["unknown key `game.extra`"]);
}

#[test]
fn unknown_keys_come_before_missing_and_value_errors() {
    let text = with("horizon", "").replace("kappa = 2.6", "kappa = \"x\"") + "[game2]\n";
    assert_err(&text, "game2", &["unknown section"]);
    let text = with("horizon", "").replace("kappa = 2.6", "kappa = \"x\"");
    assert_err(&text, "game.horizon", &["missing key"]);
}

#[test]
fn section_must_be_a_table() {
    let text = format!("initial = 3\n{}", VALID.replace("[initial]\nx = [1.0, 0.75, 0.75, -1.0]\n", ""));
    assert_err(&text, "initial", &["`initial` must be a table", "found an integer", "line 1"]);
    let text = format!("{VALID}[[game]]\nq = 1\n");
    assert!(err(&text).message.contains("duplicate key"), "{}", err(&text).message);
}

#[test]
fn missing_keys_say_what_they_are() {
    assert_err(&with("horizon", ""), "game.horizon", &["missing key `game.horizon` (the horizon h, an integer >= 1)"]);
    assert_err(&with("beta_strong", ""), "attacker.beta_strong", &["missing key `attacker.beta_strong`"]);
    assert_err(&with("n =", ""), "graph.n", &["missing key `graph.n`"]);
    assert_err(&with("edges", ""), "graph.edges", &["`graph.edges`", "`graph.kind`"]);
    assert_err(&with("weight", ""), "graph.weight", &["`graph.weight`", "`graph.weights`"]);
    let text = VALID.replace("[defender]\nkappa = 0.8\nrho = 0.3\nbeta = 1.0\n", "");
    assert_err(&text, "defender", &["missing section [defender]", "kappa, rho, beta"]);
    // Every missing section says what it needs, one-of pairs included.
    let e = assert_err("", "graph", &[]);
    assert_eq!(
        e.message,
        "missing section [graph] (the network); add it with the keys n (unless kind = \"grid\" or a file is \
         given), one of edges, kind or file, one of weight or weights (unless file or weights_scheme gives them)"
    );
    let text = VALID.replace("[initial]\nx = [1.0, 0.75, 0.75, -1.0]\n", "");
    assert_err(&text, "initial", &["missing section [initial] (the initial states); add it with the keys x"]);
    let text = VALID[..VALID.find("[game]").unwrap()].to_string();
    assert_err(&text, "game", &["add it with the keys a, b, horizon, steps"]);
}

#[test]
fn exactly_one_of_a_pair() {
    assert_err(&insert("weight", "kind = \"path\""), "graph.kind", &["both", "exactly one"]);
    assert_err(&insert("weight", "weights = [0.1, 0.1, 0.1]"), "graph.weights", &["both", "exactly one"]);
}

#[test]
fn wrong_types() {
    assert_err(
        &VALID.replace("kappa = 2.6", "kappa = \"2.6\""),
        "attacker.kappa",
        &["`attacker.kappa` must be a number, found a string", "line 9"],
    );
    assert_err(&with("horizon", "horizon = true"), "game.horizon", &["must be a number, found a boolean"]);
    assert_err(&with("x =", "x = 1.0"), "initial.x", &["must be an array of numbers, found a float"]);
    assert_err(&with("x =", "x = [1.0, \"a\", 0, 0]"), "initial.x", &["`initial.x` item 2 (agent 2) must be a number"]);
    assert_err(&insert("steps", "solver = 1"), "game.solver", &["must be a string", "found an integer"]);
    assert_err(&insert("steps", "solver = \"fast\""), "game.solver", &["\"exact\", \"brute\"", "\"fast\""]);
    assert_err(&insert("steps", "z_laplacian = \"grap\""), "game.z_laplacian", &["did you mean \"graph\"?"]);
}

#[test]
fn integer_keys_need_whole_numbers() {
    assert_err(&with("steps", "steps = 20.5"), "game.steps", &["`game.steps` must be a whole number, found 20.5"]);
    assert_err(&with("steps", "steps = 0"), "game.steps", &["`game.steps` must be an integer >= 1, found 0"]);
    assert_err(&with("steps", "steps = -3"), "game.steps", &["found -3"]);
    assert_err(&with("horizon", "horizon = 0"), "game.horizon", &["`game.horizon` must be an integer >= 1"]);
    assert_err(&with("period", "period = 0"), "game.period", &["`game.period` must be an integer >= 1"]);
    assert_err(&insert("steps", "cluster_window = 0"), "game.cluster_window", &[">= 1"]);
    let s = Scenario::from_toml_str(&insert("steps", "max_nodes = 1.5e3"), "s").unwrap();
    assert_eq!(s.max_nodes, 1500);
    assert_err(&insert("steps", "max_nodes = 1.5"), "game.max_nodes", &["whole number"]);
    assert_err(&insert("steps", "max_nodes = 0"), "game.max_nodes", &[">= 1"]);
    assert_err(&insert("steps", "max_nodes = 1e30"), "game.max_nodes", &["too large"]);
    assert_err(&with("steps", "steps = 99999999999999999999"), "game.steps", &["too large"]);
}

#[test]
fn n_must_be_between_2_and_1025() {
    assert_err(&with("n =", "n = 1"), "graph.n", &["`graph.n` must be an integer >= 2", "at least one edge"]);
    assert_err(&with("n =", "n = 1026"), "graph.n", &["n <= 1025"]);
    assert_err(&with("n =", "n = 1e12"), "graph.n", &["n <= 1025"]);
}

#[test]
fn period_must_not_exceed_horizon() {
    assert_err(
        &with("period", "period = 3"),
        "game.period",
        &["game.period` T must satisfy 1 <= T <= h (here T = 3, h = 2)", "line 21"],
    );
}

#[test]
fn initial_states_match_n() {
    assert_err(&with("x =", "x = [1.0, 2.0]"), "initial.x", &["2 states", "`graph.n` = 4"]);
    assert_err(&with("x =", "x = [1.0]"), "initial.x", &["`initial.x` has 1 state but `graph.n` = 4"]);
    assert_err(
        &with_graph("kind = \"grid\"\nrows = 2\ncols = 3\nweight = 0.2", 5),
        "initial.x",
        &["`initial.x` has 5 states but the network has 6 agents"],
    );
}

#[test]
fn nan_and_inf_are_rejected_everywhere() {
    assert_err(
        &with("x =", "x = [1.0, nan, 0, 0]"),
        "initial.x",
        &["`initial.x` item 2 (agent 2) must be a finite number"],
    );
    assert_err(&with("a =", "a = inf"), "game.a", &["finite"]);
    assert_err(&VALID.replace("kappa = 2.6", "kappa = -inf"), "attacker.kappa", &["finite"]);
    assert_err(&with("weight", "weight = nan"), "graph.weight", &["finite"]);
    assert_err(&insert("steps", "cluster_tol = +inf"), "game.cluster_tol", &["finite"]);
    assert_err(&with("steps", "steps = inf"), "game.steps", &["finite"]);
}

#[test]
fn negative_numbers_are_rejected() {
    assert_err(&with("a =", "a = -0.5"), "game.a", &["`game.a` must be >= 0, found -0.5"]);
    assert_err(&with("b =", "b = -1"), "game.b", &["`game.b` must be >= 0, found -1"]);
    assert_err(&VALID.replace("kappa = 2.6", "kappa = -1"), "attacker.kappa", &["must be >= 0"]);
    assert_err(&VALID.replace("rho = 0.3", "rho = -0.3"), "defender.rho", &["must be >= 0"]);
    assert_err(&insert("steps", "cluster_tol = 0"), "game.cluster_tol", &["must be > 0"]);
    assert_err(&with("weight", "weight = 0"), "graph.weight", &["must be > 0"]);
    assert_err(
        &with("weight", "weights = [0.1, -0.1, 0.1]"),
        "graph.weights",
        &["`graph.weights` item 2 (edge 2-3) must be > 0"],
    );
    // kappa and rho may be zero.
    let text = VALID.replace("kappa = 2.6", "kappa = 0").replace("rho = 0.3", "rho = 0.0");
    assert!(Scenario::from_toml_str(&text, "s").is_ok());
}

#[test]
fn costs_must_be_positive() {
    let text = VALID.replacen("beta = 1.0", "beta = 0", 1);
    assert_err(&text, "attacker.beta", &["`attacker.beta` must be > 0", "cost"]);
    assert_err(&with("beta_strong", "beta_strong = 0.0"), "attacker.beta_strong", &["must be > 0"]);
    let text = VALID.replace("rho = 0.3\nbeta = 1.0", "rho = 0.3\nbeta = -2");
    assert_err(&text, "defender.beta", &["must be > 0"]);
}

#[test]
fn energies_must_be_representable() {
    let text = VALID.replace("kappa = 2.6", "kappa = 0.1234567890123456789");
    assert_err(&text, "attacker.kappa", &["more than 18 decimal places"]);
    let text = VALID.replace("kappa = 2.6", "kappa = 1e16");
    assert_err(&text, "attacker.kappa", &["`attacker.kappa` = 1e16 is too large"]);
    let text = VALID.replace("kappa = 2.6", "kappa = 10000000000000000");
    assert_err(&text, "attacker.kappa", &["too large"]);
}

#[test]
fn energy_ever_available_must_fit() {
    let text = VALID.replace("rho = 1.1", "rho = 1e15").replace("steps = 20", "steps = 1000000");
    assert_err(&text, "attacker.rho", &["too large", "kappa + rho * steps"]);
    let text = VALID.replace("rho = 0.3", "rho = 1e15").replace("steps = 20", "steps = 1000000");
    assert_err(&text, "defender.rho", &["too large"]);
}

#[test]
fn bad_edges() {
    assert_err(
        &with("edges", "edges = [[1,2],[2,3],[3,5]]"),
        "graph.edges",
        &["edge 3 of `graph.edges` (3-5) names agent 5, but agents are numbered 1 to 4; fix the edge", "line 4"],
    );
    assert_err(
        &with("edges", "edges = [[1,2],[2,3],[3,3],[3,4]]"),
        "graph.edges",
        &["edge 3 of `graph.edges` (3-3) is a self-loop"],
    );
    assert_err(
        &with("edges", "edges = [[1,2],[2,3],[3,4],[2,1]]"),
        "graph.edges",
        &["edge 4 of `graph.edges` (1-2) repeats edge 1;"],
    );
    assert_err(&with("edges", "edges = [[1,2],[3,4]]"), "graph.edges", &["not connected", "[3, 4]"]);
    assert_err(
        &with("edges", "edges = [[1,2],[2,3],[0,4]]"),
        "graph.edges",
        &["edge 3 of `graph.edges` must be an integer >= 1 (agents are numbered from 1), found 0"],
    );
    assert_err(
        &with("edges", "edges = [[1,2],[2,3],[3,4,1]]"),
        "graph.edges",
        &["edge 3 of `graph.edges` must be a pair", "array of 3 items"],
    );
    assert_err(
        &with("edges", "edges = [[1,2],[2,3],[3]]"),
        "graph.edges",
        &["edge 3 of `graph.edges` must be a pair", "found an array of 1 item (line 4)"],
    );
    assert_err(&with("edges", "edges = [[1,2],[2,3],\"3-4\"]"), "graph.edges", &["found a string"]);
    assert_err(&with("edges", "edges = [[1,2],[2,3],[3,\"4\"]]"), "graph.edges", &["must be a number"]);
    assert_err(&with("edges", "edges = [[1,2],[2,3],[3,4.5]]"), "graph.edges", &["whole number"]);
    assert_err(&with("edges", "edges = []"), "graph.edges", &["empty"]);
    assert_err(&with("edges", "edges = 3"), "graph.edges", &["must be an array of pairs"]);
}

#[test]
fn bad_weights() {
    assert_err(&with("weight", "weights = [0.1, 0.1]"), "graph.weights", &["2 weights were given for 3 edges"]);
    assert_err(
        &with("weight", "weights = [0.1]"),
        "graph.weights",
        &["`graph.weights`: 1 weight was given for 3 edges"],
    );
    let text = with("edges", "kind = \"path\"").replace("weight = 0.2", "weights = [0.1, -0.1, 0.1]");
    assert_err(&text, "graph.weights", &["`graph.weights` item 2 (the weight of edge 2) must be > 0"]);
    let text = with("weight", "weights = [0.1, 0.2, 0.3]").replace("[[1,2],[2,3],[3,4]]", "[[1,2],[2,3],[3,4],[1,3]]");
    assert_err(&text, "graph.weights", &["`graph.weights`: 3 weights were given for 4 edges"]);
    assert_err(
        &with("weight", "weight = 0.5"),
        "graph.weight",
        &["the weights of agent 2 sum to 1", "lower `graph.weight`"],
    );
    assert_err(&with("weight", "weights = [0.1, 0.6, 0.6]"), "graph.weights", &["agent 3"]);
}

#[test]
fn warnings_are_produced() {
    let text = VALID
        .replace("beta_strong = 2.0", "beta_strong = 1.0")
        .replace("kappa = 2.6", "kappa = 1.0")
        .replace("kappa = 0.8", "kappa = 0.2");
    let s = Scenario::from_toml_str(&text, "s").unwrap();
    assert_eq!(s.warnings.len(), 3, "{:?}", s.warnings);
    assert!(s.warnings[0].contains("the paper assumes beta_strong > beta"));
    assert!(s.warnings[1].contains("attacker.kappa = 1 is less than attacker.rho = 1.1"));
    assert!(s.warnings[2].contains("defender.kappa") && s.warnings[2].contains("kappa >= rho"));
}

#[test]
fn warnings_for_a_window_longer_than_the_run_and_zero_utilities() {
    let s = Scenario::from_toml_str(&insert("steps", "cluster_window = 21"), "s").unwrap();
    assert_eq!(
        s.warnings,
        ["game.cluster_window = 21 is more than game.steps = 20; the window covers the whole run".to_string()]
    );
    assert!(Scenario::from_toml_str(&insert("steps", "cluster_window = 20"), "s").unwrap().warnings.is_empty());
    // The default window is not the user's choice: no warning for short runs.
    assert!(Scenario::from_toml_str(&with("steps", "steps = 3"), "s").unwrap().warnings.is_empty());
    let s = Scenario::from_toml_str(&with("a =", "a = 0").replace("b = 0.1", "b = 0.0"), "s").unwrap();
    assert_eq!(s.warnings.len(), 1, "{:?}", s.warnings);
    assert!(s.warnings[0].contains("every utility is zero, so only the tie-break decides the moves"));
    assert!(Scenario::from_toml_str(&with("a =", "a = 0"), "s").unwrap().warnings.is_empty());
}

#[test]
fn counts_in_messages_agree_with_their_number() {
    let g = |graph: &str| with_graph(graph, 2);
    assert_err(
        &g("n = 2\nkind = \"max_connectivity\"\nm = 2\nweight = 0.1"),
        "graph.m",
        &["a connected graph on 2 agents has exactly 1 edge"],
    );
    assert_err(
        &with_graph("n = 2\nkind = \"grid\"\nrows = 1\ncols = 1\nweight = 0.1", 2),
        "graph.n",
        &["grid has 1 agent;"],
    );
}

#[test]
fn values_are_checked_in_file_order() {
    // [game] before [attacker]: the game error is reported first.
    let text = VALID.replace("kappa = 2.6", "kappa = -1").replace("steps = 20", "steps = 0");
    assert_err(&text, "attacker.kappa", &[]);
    let (head, game) = text.split_at(text.find("[game]").unwrap());
    let reordered = format!("{game}{head}");
    assert_err(&reordered, "game.steps", &[]);
}

#[test]
fn load_reads_files_and_reports_missing_ones() {
    let e = Scenario::load(Path::new("/nonexistent/dir/s.toml")).unwrap_err();
    assert_eq!(e.file, "/nonexistent/dir/s.toml");
    assert_eq!(e.key, None);
    assert_eq!(e.message, "cannot read scenario file: No such file or directory");
    let dir = std::env::temp_dir().join(format!("rhgame-scenario-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("ok.toml");
    std::fs::write(&path, VALID).unwrap();
    let s = Scenario::load(&path).unwrap();
    assert_eq!(s.steps, 20);
    std::fs::write(&path, "[graph]\nn = \n").unwrap();
    let e = Scenario::load(&path).unwrap_err();
    assert_eq!(e.file, path.display().to_string());
    assert!(e.message.contains("line 2"), "{}", e.message);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn shipped_examples_and_vectors_parse() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let dirs = [root.join("examples"), root.join("crates/rhgame/tests/vectors")];
    let mut parsed = 0;
    for dir in dirs {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            let result = path.extension().filter(|e| *e == "toml").map(|_| Scenario::load(&path));
            match result {
                Some(Err(e)) => panic!("{e}"),
                Some(Ok(_)) => parsed += 1,
                None => {}
            }
        }
    }
    assert!(parsed >= 33, "the examples and the 30 vectors: {parsed}");
}

/// The lines of the README's scenario-file block under `[section]`.
fn readme_section(block: &str, section: &str) -> String {
    let header = format!("[{section}]");
    let mut lines = block.lines().skip_while(|l| l.trim() != header).skip(1);
    let mut out = String::new();
    for line in lines.by_ref().take_while(|l| !l.starts_with('[')) {
        out.push_str(line);
        out.push('\n');
    }
    out
}

/// True when `text` sets `name = ...`, in a line or a comment.
fn sets(text: &str, name: &str) -> bool {
    text.match_indices(name).any(|(at, _)| {
        let before = text[..at].chars().next_back();
        let after = text[at + name.len()..].trim_start();
        !before.is_some_and(|c| c.is_alphanumeric() || c == '_') && after.starts_with('=')
    })
}

#[test]
fn readme_scenario_block_mentions_every_key() {
    let readme = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../README.md")).unwrap();
    let section = &readme[readme.find("## Scenario files").expect("a scenario-file section")..];
    let start = section.find("```toml\n").expect("a toml block") + "```toml\n".len();
    let block = &section[start..start + section[start..].find("```").expect("the end of the block")];
    let all = keys();
    assert!(all.len() >= 28, "{}", all.len());
    for key in &all {
        let (section, name) = key.key.split_once('.').unwrap();
        // An array of tables is written as its tables, `[[attacker.types]]`.
        let text = readme_section(block, section);
        let tables = text.contains(&format!("[[{}]]", key.key));
        assert!(sets(&text, name) || tables, "the README's scenario block lacks `{}`", key.key);
    }
    assert!(!sets("weights = [1]", "weight") && sets("# with m = 6", "m") && !sets("seed = 1", "d"));
}

#[test]
fn key_list_gives_needs_and_defaults() {
    let all = keys();
    let find = |k: &str| all.iter().find(|d| d.key == k).unwrap_or_else(|| panic!("{k}"));
    assert_eq!(find("game.max_memory").default.as_deref(), Some("\"4GiB\""));
    assert_eq!(find("game.cluster_window").default.as_deref(), Some("10"));
    assert_eq!(find("game.solver").default.as_deref(), Some("\"exact\""));
    assert_eq!(find("game.steps").need, "required");
    assert_eq!(find("game.steps").default, None);
    assert!(find("graph.kind").need.starts_with("exactly one of `graph.edges`, `graph.kind`"));
    assert_eq!(find("graph.rows").need, "required with `graph.kind` = \"grid\", and only then");
    assert_eq!(
        find("graph.m").need,
        "required with `graph.kind` = \"max_connectivity\" or \"geometric\", and only then"
    );
    // Every default is read back as the value it stands for.
    let s = Scenario::from_toml_str(VALID, "s").unwrap();
    let text = all.iter().filter(|k| k.key.starts_with("game.")).fold(VALID.to_string(), |text, k| match &k.default {
        Some(d) if !text.contains(&format!("\n{} =", &k.key[5..])) => format!("{text}{} = {d}\n", &k.key[5..]),
        _ => text,
    });
    assert_eq!(game(&Scenario::from_toml_str(&text, "s").unwrap()), game(&s), "{text}");
}

#[test]
fn max_memory_takes_a_size() {
    assert_eq!(Scenario::from_toml_str(VALID, "s").unwrap().max_memory, DEFAULT_MAX_MEMORY);
    for (written, bytes) in
        [("\"512MiB\"", 512 << 20), ("\"1.5 GiB\"", 3 << 29), ("\"2gb\"", 2_000_000_000), ("1048576", 1 << 20)]
    {
        let s = Scenario::from_toml_str(&insert("steps", &format!("max_memory = {written}")), "s").unwrap();
        assert_eq!(s.max_memory, bytes, "{written}");
    }
    assert_err(
        &insert("steps", "max_memory = \"4 gigs\""),
        "game.max_memory",
        &["`game.max_memory` must be a size such as \"4GiB\" or \"512MiB\", found \"4 gigs\"", "line 23"],
    );
    assert_err(
        &insert("steps", "max_memory = \"64KiB\""),
        "game.max_memory",
        &["`game.max_memory` must be at least 1MiB (1048576 bytes), found \"64KiB\""],
    );
    assert_err(&insert("steps", "max_memory = 1000"), "game.max_memory", &["at least 1MiB", "found 1000"]);
    assert_err(&insert("steps", "max_memory = true"), "game.max_memory", &["must be a size", "found a boolean"]);
    assert_err(&insert("steps", "max_memory = -5"), "game.max_memory", &["integer >= 0"]);
    assert_err(&insert("steps", "max_memory = \"99999999TiB\""), "game.max_memory", &["too large"]);
}

/// The scenario without its origin: what the game is, however it was written.
fn game(s: &Scenario) -> Scenario {
    Scenario { origin: Origin::default(), ..s.clone() }
}

fn table(text: &str) -> toml::Table {
    toml::from_str(text).unwrap()
}

#[test]
fn tables_give_the_scenario_of_their_text() {
    let from_text = Scenario::from_toml_str(VALID, "s.toml").unwrap();
    let from_table = Scenario::from_table(&table(VALID), "mine", None).unwrap();
    assert_eq!(game(&from_table), game(&from_text));
    assert_eq!(from_table.origin.name(), "mine");
    assert_eq!(from_text.table(), table(VALID));
    assert_eq!(from_table.table(), table(VALID));
    // The text of the table reads back as the same scenario, energies exact.
    let again = Scenario::from_toml_str(&from_text.to_toml_string(), "again").unwrap();
    assert_eq!(game(&again), game(&from_text));
    assert_eq!(again.model.attacker.rho, dec("1.1"));
}

#[test]
fn table_messages_are_those_of_files_without_lines() {
    for (text, key) in [
        (VALID.replace("kappa = 2.6", "kappa = -1"), "attacker.kappa"),
        (with("edges", "edges = [[1,2],[2,3],[3,5]]"), "graph.edges"),
        (with("period", "period = 3"), "game.period"),
        (VALID.replace("kappa = 2.6", "kapa = 2.6"), "attacker.kapa"),
        (with("x =", "x = [1.0, \"a\", 0, 0]"), "initial.x"),
    ] {
        let from_file = err(&text);
        let e = Scenario::from_table(&table(&text), "s.toml", None).unwrap_err();
        assert_eq!(e.key.as_deref(), Some(key));
        assert_eq!(e.file, "s.toml");
        let line = from_file.message.rfind(" (line ").expect("the file's message cites a line");
        assert_eq!(e.message, from_file.message[..line], "{text}");
    }
    let mut t = table(VALID);
    t.insert("game".to_string(), toml::Value::Integer(3));
    let e = Scenario::from_table(&t, "t", None).unwrap_err();
    assert_eq!(e.message, "`game` must be a table (a [game] section), found an integer");
}

#[test]
fn with_values_checks_the_scenario_again() {
    let s = Scenario::from_toml_str(VALID, "s.toml").unwrap();
    let longer =
        s.with_values(&[("game.horizon", toml::Value::Integer(3)), ("game.period", toml::Value::Integer(2))]).unwrap();
    assert_eq!((longer.model.horizon, longer.period, longer.steps), (3, 2, 20));
    assert_eq!(s.model.horizon, 2, "the original is unchanged");
    assert_eq!(longer.table()["game"]["horizon"], toml::Value::Integer(3));
    // Later values win, and values chain.
    let twice = longer.with_values(&[("game.horizon".to_string(), toml::Value::Integer(4))]).unwrap();
    assert_eq!((twice.model.horizon, twice.period), (4, 2));
    let e = s.with_values(&[("game.horizon", toml::Value::Integer(0))]).unwrap_err();
    assert_eq!((e.file.as_str(), e.key.as_deref()), ("s.toml", Some("game.horizon")));
    assert_eq!(e.message, "`game.horizon` must be an integer >= 1, found 0");
    let e = s.with_values(&[("game.horizn", toml::Value::Integer(3))]).unwrap_err();
    assert_eq!(e.key.as_deref(), Some("game.horizn"));
    assert_eq!(e.message, "unknown key `game.horizn`; did you mean `game.horizon`?");
    let e = s.with_values(&[("horizon", toml::Value::Integer(3))]).unwrap_err();
    assert!(e.message.contains("did you mean `game.horizon`?"), "{}", e.message);
    let e = s.with_values(&[("gme.a", toml::Value::Float(0.5))]).unwrap_err();
    assert!(e.message.contains("unknown section [gme]; did you mean [game]?"), "{}", e.message);
    // A value that makes another key wrong is reported at that key.
    let e = s.with_values(&[("graph.n", toml::Value::Integer(5))]).unwrap_err();
    assert_eq!(e.key.as_deref(), Some("graph.edges"), "{}", e.message);
}

/// A fresh directory for the files of one test.
fn temp_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("rhgame-scenario-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `VALID` with its graph read from `graph` (the [graph] lines).
fn with_file_graph(graph: &str) -> String {
    VALID.replace("n = 4\nedges = [[1,2],[2,3],[3,4]]\nweight = 0.2", graph)
}

/// Loads `scenario` as `s.toml` in `dir`, with `files` (name, text) beside it.
fn load_in(dir: &Path, scenario: &str, files: &[(&str, &str)]) -> Result<Scenario, ScenarioError> {
    for (name, text) in files {
        std::fs::write(dir.join(name), text).unwrap();
    }
    std::fs::write(dir.join("s.toml"), scenario).unwrap();
    Scenario::load(&dir.join("s.toml"))
}

const PATH4_GRAPHML: &str = r#"<?xml version="1.0"?>
<graphml xmlns="http://graphml.graphdrawing.org/xmlns">
  <key id="w" for="edge" attr.name="weight" attr.type="double"/>
  <graph edgedefault="undirected">
    <node id="n1"/><node id="n2"/><node id="n3"/><node id="n4"/>
    <edge source="n1" target="n2"><data key="w">0.2</data></edge>
    <edge source="n2" target="n3"><data key="w">0.2</data></edge>
    <edge source="n3" target="n4"><data key="w">0.2</data></edge>
  </graph>
</graphml>
"#;

#[test]
fn graph_files_give_the_graph_of_the_edge_list() {
    let dir = temp_dir("same-graph");
    let listed = game(&Scenario::from_toml_str(VALID, "s").unwrap());
    std::fs::create_dir_all(dir.join("nets")).unwrap();
    let files = [("nets/p.csv", "i,j,weight\n1,2,0.2\n2,3,0.2\n3,4,0.2\n"), ("p.graphml", PATH4_GRAPHML)];
    for graph in ["file = \"nets/p.csv\"", "file = \"p.graphml\"", "n = 4\nfile = \"p.graphml\""] {
        let s = load_in(&dir, &with_file_graph(graph), &files).unwrap_or_else(|e| panic!("{graph}: {e}"));
        assert_eq!(game(&s), listed, "{graph}");
    }
    // Weights in the scenario override the file's; a file without weights needs them.
    let s = load_in(
        &dir,
        &with_file_graph("file = \"p.csv\"\nweight = 0.1"),
        &[("p.csv", "source,target\n1,2\n2,3\n3,4\n")],
    )
    .unwrap();
    assert_eq!(s.model.graph.weights(), [0.1; 3]);
    let s = load_in(&dir, &with_file_graph("file = \"nets/p.csv\"\nweights = [0.1, 0.2, 0.3]"), &[]).unwrap();
    assert_eq!(s.model.graph.weights(), [0.1, 0.2, 0.3]);
    let e = load_in(&dir, &with_file_graph("file = \"p.csv\""), &[]).unwrap_err();
    assert_eq!(e.key.as_deref(), Some("graph.weight"));
    assert!(e.message.contains("give the weights in") && e.message.contains("p.csv"), "{}", e.message);
    let e = load_in(&dir, &with_file_graph("file = \"nets/p.csv\"\nweights = [0.1]"), &[]).unwrap_err();
    assert!(e.message.contains("1 weight was given for 3 edges"), "{}", e.message);
    // An absolute path, and a table whose directory is given.
    let absolute = dir.join("p.graphml").display().to_string();
    let text = with_file_graph(&format!("file = {absolute:?}"));
    assert_eq!(game(&Scenario::from_toml_str(&text, "s").unwrap()), listed);
    let t = table(&with_file_graph("file = \"p.graphml\""));
    assert_eq!(game(&Scenario::from_table(&t, "t", Some(&dir)).unwrap()), listed);
    let moved = Scenario::from_table(&t, "t", Some(&dir)).unwrap().with_values(&[("game.steps", 5.into())]).unwrap();
    assert_eq!((moved.steps, moved.model.graph.m()), (5, 3));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_csv_numbered_from_0_is_read_with_first_id_0() {
    let dir = temp_dir("first-id");
    let listed = game(&Scenario::from_toml_str(VALID, "s").unwrap());
    // As `networkx.to_pandas_edgelist(G).to_csv()` writes the path 0-1-2-3.
    let files = [("p.csv", ",source,target,weight\n0,0,1,0.2\n1,1,2,0.2\n2,2,3,0.2\n")];
    let s = load_in(&dir, &with_file_graph("file = \"p.csv\"\nfirst_id = 0"), &files).unwrap();
    assert_eq!(game(&s), listed);
    // Without the key, agent 0 is refused with the message naming it.
    let e = load_in(&dir, &with_file_graph("file = \"p.csv\""), &files).unwrap_err();
    assert_eq!(e.key.as_deref(), Some("graph.file"));
    assert!(e.message.contains("line 2: agent source \"0\" must be an integer >= 1"), "{}", e.message);
    assert!(e.message.contains("set `graph.first_id` = 0"), "{}", e.message);
    for (graph, needle) in [
        ("file = \"p.csv\"\nfirst_id = 2", "`graph.first_id` = 2: the first agent of a graph file is numbered 1"),
        ("file = \"p.graphml\"\nfirst_id = 0", "applies to a .csv `graph.file` only"),
        ("n = 4\nedges = [[1,2],[2,3],[3,4]]\nweight = 0.2\nfirst_id = 0", "and there is none; remove it"),
    ] {
        let e = load_in(&dir, &with_file_graph(graph), &[("p.graphml", PATH4_GRAPHML)]).unwrap_err();
        assert_eq!(e.key.as_deref(), Some("graph.first_id"), "{graph}: {e}");
        assert!(e.message.contains(needle), "{graph}: {}", e.message);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn graph_file_errors_name_both_files_and_the_line() {
    let dir = temp_dir("errors");
    let shown = |name: &str| dir.join(name).display().to_string();
    let scenario = |name: &str| with_file_graph(&format!("file = \"{name}\""));
    let fails = |name: &str, text: &str, key: &str, parts: &[&str]| {
        let e = load_in(&dir, &scenario(name), &[(name, text)]).unwrap_err();
        assert_eq!(e.file, shown("s.toml"));
        assert_eq!(e.key.as_deref(), Some(key), "{}", e.message);
        for p in parts {
            assert!(e.message.contains(p), "message {:?} lacks {p:?}", e.message);
        }
    };
    let e = load_in(&dir, &scenario("none.csv"), &[]).unwrap_err();
    assert_eq!(e.key.as_deref(), Some("graph.file"));
    assert_eq!(
        e.message,
        format!("`graph.file`: {}: cannot read the file: No such file or directory (line 3)", shown("none.csv"))
    );
    fails("g.txt", "", "graph.file", &["`graph.file` = \"g.txt\": a graph file is read by its extension", ".graphml"]);
    let csv = shown("g.csv");
    fails(
        "g.csv",
        "a,b\n1,2\n",
        "graph.file",
        &[&format!("{csv} line 1: the header row must name the columns i and j")],
    );
    fails(
        "g.csv",
        "i,j,weight\n1,2,0.2\n2,x,0.2\n",
        "graph.file",
        &[&format!("{csv} line 3: agent j \"x\" must be an integer >= 1")],
    );
    fails(
        "g.csv",
        "i,j,weight\n1,2,0.2\n2,3,0\n3,4,0.2\n",
        "graph.file",
        &[&format!("{csv} line 3: weight \"0\" must be")],
    );
    fails(
        "g.csv",
        "i,j,weight\n1,2,0.2\n2,2,0.2\n3,4,0.2\n",
        "graph.file",
        &[&format!("`graph.file`: edge 2 of {csv} (line 3: 2-2) is a self-loop")],
    );
    fails(
        "g.csv",
        "i,j,weight\n1,2,0.2\n2,3,0.2\n3,4,0.2\n2,1,0.2\n",
        "graph.file",
        &[&format!("edge 4 of {csv} (line 5: 1-2) repeats edge 1 (line 2)")],
    );
    fails("g.csv", "i,j,weight\n1,2,0.2\n3,4,0.2\n", "graph.file", &["`graph.file`: the graph is not connected"]);
    fails("g.csv", "i,j,weight\n1,2,0.6\n2,3,0.6\n3,4,0.2\n", "graph.file", &["agent 2 sum to 1.2", "in", "g.csv"]);
    let rows = (1..=1025).map(|k| format!("{k},{},0.0001\n", k + 1)).collect::<Vec<_>>().concat();
    fails("g.csv", &format!("i,j,weight\n{rows}"), "graph.file", &["line 1026: more than 1024 edges"]);
    // n from a CSV file is its largest agent; a given n is checked against the edges.
    let e = load_in(
        &dir,
        &with_file_graph("n = 3\nfile = \"g.csv\""),
        &[("g.csv", "i,j,weight\n1,2,0.2\n2,3,0.2\n3,4,0.2\n")],
    );
    assert!(e.unwrap_err().message.contains("edge 3 of"), "names agent 4");
    let graphml = shown("g.graphml");
    fails(
        "g.graphml",
        &PATH4_GRAPHML.replace("target=\"n4\"", "target=\"n9\""),
        "graph.file",
        &[&format!("{graphml} line 8: the target \"n9\" of this <edge> is not a <node>")],
    );
    fails("g.graphml", "<graphml>", "graph.file", &[&format!("{graphml}: not valid XML")]);
    let e =
        load_in(&dir, &with_file_graph("n = 5\nfile = \"g.graphml\""), &[("g.graphml", PATH4_GRAPHML)]).unwrap_err();
    assert_eq!(e.key.as_deref(), Some("graph.n"));
    assert!(
        e.message.starts_with(&format!("`graph.n` = 5 but {graphml} has 4 nodes; set `graph.n` = 4")),
        "{}",
        e.message
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_graph_file_is_one_of_three_edge_sources() {
    let t = |graph: &str| with_file_graph(graph);
    assert_err(
        &t("n = 4\nedges = [[1,2],[2,3],[3,4]]\nfile = \"p.csv\"\nweight = 0.2"),
        "graph.file",
        &["both `graph.edges` and `graph.file` are given; give exactly one of them"],
    );
    assert_err(
        &t("n = 4\nedges = [[1,2],[2,3],[3,4]]\nkind = \"path\"\nfile = \"p.csv\"\nweight = 0.2"),
        "graph.file",
        &["`graph.edges`, `graph.kind` and `graph.file` are all given; give exactly one of them"],
    );
    assert_err(
        &t("n = 4\nweight = 0.2"),
        "graph.edges",
        &["missing key `graph.edges`", "`graph.kind`", "or `graph.file` (a graph file"],
    );
    assert_err(&t("file = \"\"\nweight = 0.2"), "graph.file", &["`graph.file` is empty; name a file"]);
    assert_err(
        &t("file = 3\nweight = 0.2"),
        "graph.file",
        &["`graph.file` must be a string, a file name, found an integer"],
    );
    assert_err(
        &t("file = \"p.csv\"\nrows = 2\nweight = 0.2"),
        "graph.rows",
        &["here the edges come from `graph.file`"],
    );
    assert_err(
        &t("file = \"p.csv\"\nweight = 0.2\nweights = [0.2]"),
        "graph.weights",
        &["both `graph.weight` and `graph.weights`"],
    );
}

#[test]
fn model_keys_choose_the_reading() {
    use crate::game::{GroupIndex, LastGame, Supply, Ties, ZState};
    let s = Scenario::from_toml_str(VALID, "s").unwrap();
    assert_eq!(s.model.reading, crate::game::Reading::default());
    assert!(s.model.is_zero_sum() && s.timing.is_uniform());
    let text = format!(
        "{VALID}[model]\nsupply = \"before_step\"\nattacker_ties = \"spend_at_end\"\ndefender_ties = \"save\"\n\
         z_state = \"current\"\nindex = \"connectivity\"\nlast_game = \"cut\"\ntie_tolerance = 0\n"
    );
    let r = Scenario::from_toml_str(&text, "s").unwrap().model.reading;
    assert_eq!(
        (r.supply, r.attacker_ties, r.defender_ties, r.z_state, r.index, r.last_game),
        (Supply::BeforeStep, Ties::SpendAtEnd, Ties::Save, ZState::Current, GroupIndex::Connectivity, LastGame::Cut)
    );
    assert_eq!(r.tie_tolerance, 0.0);
    assert_err(&format!("{VALID}[model]\nindex = \"groups\"\n"), "model.index", &["\"groups_squared\""]);
    assert_err(&format!("{VALID}[model]\ntie_tolerance = 0.01\n"), "model.tie_tolerance", &["at most 0.001"]);
    assert_err(&format!("{VALID}[model]\nsuply = \"after_step\"\n"), "model.suply", &["did you mean `model.supply`?"]);
}

#[test]
fn players_may_have_their_own_clocks_and_utilities() {
    let text = insert("beta_strong", "horizon = 3\nperiod = 2\ncost_weight = 0.5")
        .replace("beta = 1.0\n[game]", "beta = 1.0\na = 0.4\n[game]");
    let s = Scenario::from_toml_str(&text, "s").unwrap();
    assert_eq!(s.timing.attacker, crate::game::Clock { horizon: 3, period: 2 });
    assert_eq!(s.timing.defender, crate::game::Clock { horizon: 2, period: 1 });
    assert_eq!(s.model.horizon, 3);
    let general = s.model.general.expect("general-sum");
    assert_eq!((general.attacker_cost_weight, general.defender.a, general.defender.b), (0.5, 0.4, 0.1));
    // The defender's weights default to the attacker's own.
    let s = Scenario::from_toml_str(&insert("beta_strong", "a = 0.7"), "s").unwrap();
    assert_eq!((s.model.a, s.model.general), (0.7, None));
    // A player's period may not exceed its horizon (its own or the game's).
    assert_err(
        &insert("beta_strong", "period = 3"),
        "attacker.period",
        &["T = 3, h = 2", "`attacker.horizon` is the game's"],
    );
    assert_err(&insert("beta_strong", "cost_weight = -1"), "attacker.cost_weight", &[">= 0"]);
}

#[test]
fn weights_schemes_derive_the_weights() {
    let path =
        |scheme: &str, scale: &str| with("weight", &format!("weights_scheme = \"{scheme}\"\nweight_scale = {scale}"));
    // Path 1-2-3-4: degrees 1, 2, 2, 1.
    let m = Scenario::from_toml_str(&path("metropolis", "0.9"), "s").unwrap().model.graph;
    assert_eq!(m.weights(), &[0.9 / 3.0, 0.9 / 3.0, 0.9 / 3.0]);
    assert!(m.reverse_weights().is_none());
    let o = Scenario::from_toml_str(&path("out_degree", "1.0"), "s").unwrap().model.graph;
    assert_eq!((o.weight_pair(0), o.weight_pair(1)), ((0.5, 1.0 / 3.0), (1.0 / 3.0, 1.0 / 3.0)));
    assert_err(&insert("weight = 0.2", "weights_scheme = \"metropolis\""), "graph.weight", &["not used with"]);
    assert_err(&path("metropolis", "3.5"), "graph.weight_scale", &["lower `graph.weight_scale`"]);
    assert_err(&with("weight", "weights_scheme = \"uniform\""), "graph.weight", &["missing key `graph.weight`"]);
    // A scale multiplies given weights too; a scale of 1 changes no bit.
    let scaled = Scenario::from_toml_str(&insert("weight = 0.2", "weight_scale = 0.5"), "s").unwrap();
    assert_eq!(scaled.model.graph.weights(), &[0.1, 0.1, 0.1]);
    let same = Scenario::from_toml_str(&insert("weight = 0.2", "weight_scale = 1"), "s").unwrap();
    assert_eq!(same.model, Scenario::from_toml_str(VALID, "s").unwrap().model);
}

#[test]
fn the_check_refuses_what_a_solver_declares_with_its_message() {
    use crate::solver::{Feature, SOLVERS};
    let with_feature = |feature: Feature| match feature {
        Feature::NonUniform => insert("beta_strong", "horizon = 1"),
        Feature::GeneralSum => insert("rho = 0.3", "cost_weight = 0.5"),
    };
    let mut refused = 0;
    for info in SOLVERS {
        for feature in Feature::ALL {
            // `VALID` ends in its [game] section.
            let text = with_feature(feature) + &format!("solver = \"{}\"\n", info.name);
            if info.limits.refuses.contains(&feature) {
                let e = assert_err(&text, "game.solver", &[]);
                assert_eq!(e.message, info.refusal(feature), "{} with {feature:?}", info.name);
                refused += 1;
            } else {
                let s = Scenario::from_toml_str(&text, "s.toml").unwrap_or_else(|e| panic!("{}: {e}", info.name));
                assert_eq!(s.solver.as_str(), info.name);
            }
        }
    }
    assert!(refused >= 2, "some solver refuses each feature");
    // The bounded solver's words, as its declaration gives them.
    let e = err(&(insert("rho = 0.3", "cost_weight = 0.5") + "solver = \"bounded\"\n"));
    assert_eq!(
        e.message,
        "`game.solver` = \"bounded\" brackets the value of zero-sum games with uniform horizons only, and this \
         scenario has general-sum utilities (the per-player `a`, `b` and `cost_weight` keys); use solver = \"exact\""
    );
    let e = err(&(insert("beta_strong", "horizon = 1") + "solver = \"bounded\"\n"));
    assert!(e.message.contains("this scenario has non-uniform horizons or periods (the per-player"), "{}", e.message);
}

/// Two attacker types: "weak" overrides kappa, "strong" rho and beta_strong.
const ATTACKER_TYPES: &str = "[[attacker.types]]\nname = \"weak\"\nprior = 0.25\nkappa = 1.5\n\
                              [[attacker.types]]\nname = \"strong\"\nprior = 0.75\nrho = 2\nbeta_strong = 1.5\n";

/// Two defender types: "slow" overrides nothing, "fast-1" rho and beta.
const DEFENDER_TYPES: &str = "[[defender.types]]\nname = \"slow\"\nprior = 0.5\n\
                              [[defender.types]]\nname = \"fast-1\"\nprior = 0.5\nrho = 0.6\nbeta = 0.5\n";

/// `VALID` (ending in its [game] section) with both players' types.
fn typed() -> String {
    format!("{VALID}{ATTACKER_TYPES}{DEFENDER_TYPES}")
}

/// `VALID` with the attacker's types, `replace` applied to their text.
fn attacker_typed(from: &str, to: &str) -> String {
    format!("{VALID}{}", ATTACKER_TYPES.replacen(from, to, 1))
}

/// The names of a player's types, in the order listed.
fn names<P>(t: &[crate::incomplete::TypeOf<P>]) -> Vec<&str> {
    t.iter().map(|t| t.name.as_str()).collect()
}

#[test]
fn types_give_each_players_types_and_the_true_one() {
    use crate::game::AttackerParams;
    let text = insert("beta_strong", "type = \"strong\"") + "seed = 7\n" + ATTACKER_TYPES + DEFENDER_TYPES;
    let s = Scenario::from_toml_str(&text, "s.toml").unwrap();
    let (a, d) = (&s.types.attacker, &s.types.defender);
    assert!(a.declared && d.declared && s.types.declared());
    assert_eq!(names(&a.types), ["weak", "strong"]);
    assert_eq!(names(&d.types), ["slow", "fast-1"]);
    assert_eq!((a.priors(), d.priors()), (vec![0.25, 0.75], vec![0.5, 0.5]));
    assert_eq!((a.truth, d.truth), (1, 0));
    let own = |kappa, rho, beta_strong| AttackerParams { kappa, rho, beta: Energy::from_int(1), beta_strong };
    // Overridden keys replace the player's value; the others are inherited.
    assert_eq!(a.types[0].params, own(dec("1.5"), dec("1.1"), Energy::from_int(2)));
    assert_eq!(a.types[1].params, own(dec("2.6"), Energy::from_int(2), dec("1.5")));
    assert_eq!(d.types[0].params, s.model.defender);
    assert_eq!(d.types[1].params, DefenderParams { kappa: dec("0.8"), rho: dec("0.6"), beta: dec("0.5") });
    // The player's own parameters stay in the model.
    assert_eq!(s.model.attacker, own(dec("2.6"), dec("1.1"), Energy::from_int(2)));
    assert_eq!(a.true_params(), a.types[1].params);
    assert_eq!(s.seed, 7);
    assert!(s.spec().types.is_some());
    // The true type defaults to the first listed; one player may have types alone.
    let s = Scenario::from_toml_str(&format!("{VALID}{DEFENDER_TYPES}"), "s").unwrap();
    assert_eq!((&s.types.attacker, s.types.defender.truth, s.seed), (&PlayerTypes::known(s.model.attacker), 0, 0));
    assert!(s.types.declared());
    // Inline tables are an array of tables too.
    let inline = VALID.replace(
        "beta = 1.0\n[game]",
        "beta = 1.0\ntypes = [{ name = \"a\", prior = 0.5 }, { name = \"b\", prior = 0.5 }]\n[game]",
    );
    assert_eq!(Scenario::from_toml_str(&inline, "s").unwrap().types.defender.len(), 2);
}

#[test]
fn without_types_the_game_is_complete() {
    let s = Scenario::from_toml_str(VALID, "s").unwrap();
    assert_eq!(s.types, Types::complete(&s.model));
    assert!(!s.types.declared() && !s.types.attacker.declared && !s.types.defender.declared);
    assert_eq!(s.seed, 0);
    assert!(s.spec().types.is_none());
    assert_eq!(Scenario::from_toml_str(&insert("steps", "seed = 12"), "s").unwrap().seed, 12);
    assert_err(&insert("steps", "seed = -1"), "game.seed", &["`game.seed` must be an integer >= 0, found -1"]);
    assert_err(&insert("steps", "seed = 0.5"), "game.seed", &["whole number"]);
}

#[test]
fn priors_must_sum_to_one() {
    let e = assert_err(
        &attacker_typed("prior = 0.75", "prior = 0.7"),
        "attacker.types",
        &["the priors of `attacker.types` (0.25, 0.7) sum to 0.95, not 1", "within 1e-9", "line 23"],
    );
    assert!(!e.message.contains("item"), "{}", e.message);
    assert_err(
        &format!("{VALID}[[defender.types]]\nname = \"slow\"\nprior = 0.5\n"),
        "defender.types",
        &["(0.5) sum to 0.5, not 1"],
    );
    // Within 1e-9 is 1.
    let close = attacker_typed("prior = 0.75", "prior = 0.750_000_000_1");
    assert_eq!(Scenario::from_toml_str(&close, "s").unwrap().types.attacker.priors(), [0.25, 0.750_000_000_1]);
    let three = format!(
        "{VALID}{}",
        [0.1, 0.2, 0.7].map(|p| format!("[[attacker.types]]\nname = \"t{p}\"\nprior = {p}\n")).concat()
    );
    assert!(Scenario::from_toml_str(&three.replace("t0.", "t"), "s").is_ok());
}

#[test]
fn type_names_are_unique_and_well_formed() {
    assert_err(
        &attacker_typed("name = \"strong\"", "name = \"weak\""),
        "attacker.types",
        &["`attacker.types` item 2 repeats the name \"weak\" of item 1; give each type its own name", "line 27"],
    );
    assert_err(
        &attacker_typed("name = \"strong\"\n", ""),
        "attacker.types",
        &["`attacker.types` item 2 has no `name`", "line 27"],
    );
    assert_err(
        &attacker_typed("\"strong\"", "\"very strong\""),
        "attacker.types",
        &["`name` of `attacker.types` item 2 = \"very strong\" may contain only letters", "digits, `_` and `-`"],
    );
    assert_err(
        &attacker_typed("\"weak\"", "\"\""),
        "attacker.types",
        &["`name` of `attacker.types` item 1 = \"\" is empty"],
    );
    assert_err(&attacker_typed("\"weak\"", "7"), "attacker.types", &["must be a string", "found an integer"]);
}

#[test]
fn priors_are_positive_and_given() {
    assert_err(
        &attacker_typed("prior = 0.25", "prior = 0"),
        "attacker.types",
        &["`prior` of `attacker.types` item 1 (\"weak\") must be > 0, found 0", "line 25"],
    );
    assert_err(&attacker_typed("prior = 0.25", "prior = -0.25"), "attacker.types", &["must be > 0, found -0.25"]);
    assert_err(&attacker_typed("prior = 0.25", "prior = \"a quarter\""), "attacker.types", &["must be a number"]);
    assert_err(
        &attacker_typed("prior = 0.75\n", ""),
        "attacker.types",
        &["`attacker.types` item 2 (\"strong\") has no `prior`", "a number > 0"],
    );
}

#[test]
fn type_energies_are_read_exactly_and_checked() {
    let s = Scenario::from_toml_str(&attacker_typed("kappa = 1.5", "kappa = 0.30000000000000001"), "s").unwrap();
    assert_eq!(s.types.attacker.types[0].params.kappa, dec("0.30000000000000001"));
    assert_err(
        &attacker_typed("kappa = 1.5", "kappa = -1"),
        "attacker.types",
        &["`kappa` of `attacker.types` item 1 (\"weak\") must be >= 0, found -1"],
    );
    assert_err(
        &attacker_typed("beta_strong = 1.5", "beta_strong = 0"),
        "attacker.types",
        &["`beta_strong` of `attacker.types` item 2 (\"strong\") must be > 0 (it is the cost"],
    );
    assert_err(
        &format!("{VALID}{}", DEFENDER_TYPES.replace("beta = 0.5", "beta = 0")),
        "defender.types",
        &["must be > 0"],
    );
    // A type's energy ever available must fit, as the player's own.
    let text = attacker_typed("rho = 2", "rho = 1e15").replace("steps = 20", "steps = 1000000");
    assert_err(
        &text,
        "attacker.types",
        &["`attacker.types` item 2 (\"strong\") has kappa = 2.6 and rho = 1000000000000000", "kappa + rho * steps"],
    );
}

#[test]
fn the_true_type_is_one_of_the_types() {
    assert_err(
        &(insert("beta_strong", "type = \"medium\"") + ATTACKER_TYPES),
        "attacker.type",
        &[
            "`attacker.type` = \"medium\" is not one of the types of `attacker.types`, which are \"weak\", \"strong\"",
            "line 13",
        ],
    );
    assert_err(
        &(insert("beta_strong", "type = \"stron\"") + ATTACKER_TYPES),
        "attacker.type",
        &["did you mean \"strong\"?"],
    );
    assert_err(
        &VALID.replace("beta = 1.0\n[game]", "beta = 1.0\ntype = \"slow\"\n[game]"),
        "defender.type",
        &["`defender.type` = \"slow\" names the defender's true type, but the defender has no `defender.types`"],
    );
    assert_err(&insert("beta_strong", "type = 1"), "attacker.type", &["must be a string, the name of a type"]);
}

#[test]
fn a_type_overrides_only_energy_keys() {
    assert_err(
        &attacker_typed("kappa = 1.5", "horizon = 3"),
        "attacker.types",
        &[
            "`attacker.types` item 1 (\"weak\") sets `horizon`, but a type may override only the energy keys kappa, rho, \
             beta, beta_strong",
            "`attacker.horizon` is the same for every type",
            "line 26",
        ],
    );
    assert_err(
        &format!("{VALID}{}", DEFENDER_TYPES.replace("beta = 0.5", "beta_strong = 0.5")),
        "defender.types",
        &["only the energy keys kappa, rho, beta (besides", "`beta_strong` belongs in the [attacker] section"],
    );
    assert_err(
        &attacker_typed("kappa = 1.5", "steps = 3"),
        "attacker.types",
        &["`steps` belongs in the [game] section"],
    );
    assert_err(
        &attacker_typed("kappa = 1.5", "kapa = 1.5"),
        "attacker.types",
        &["unknown key `kapa` in `attacker.types` item 1 (\"weak\"); did you mean `kappa`?"],
    );
    assert_err(
        &attacker_typed("kappa = 1.5", "zzzzzz = 1.5"),
        "attacker.types",
        &["the keys of a type are name, prior and kappa, rho, beta, beta_strong"],
    );
    // Unknown keys come before missing keys and values, as elsewhere.
    let text = attacker_typed("kappa = 1.5", "kapa = 1.5").replace("prior = 0.75", "prior = -1");
    assert_err(&text.replace("steps = 20", "steps = 0"), "attacker.types", &["did you mean `kappa`?"]);
}

#[test]
fn types_are_an_array_of_at_most_16_tables() {
    let listed = |n: usize| {
        (0..n).map(|i| format!("[[attacker.types]]\nname = \"t{i}\"\nprior = 0.0625\n")).collect::<Vec<_>>().concat()
    };
    let many = listed(17);
    assert_err(
        &format!("{VALID}{many}"),
        "attacker.types",
        &["`attacker.types` lists 17 types; at most 16 types per player are supported"],
    );
    let sixteen = listed(16);
    assert_eq!(Scenario::from_toml_str(&format!("{VALID}{sixteen}"), "s").unwrap().types.attacker.len(), MAX_TYPES);
    assert_err(
        &insert("beta_strong", "types = 3"),
        "attacker.types",
        &[
            "`attacker.types` must be an array of tables, one [[attacker.types]] section per type",
            "found an integer",
            "line 13",
        ],
    );
    assert_err(
        &insert("beta_strong", "types = [1, 2]"),
        "attacker.types",
        &["`attacker.types` item 1 must be a table (a [[attacker.types]] section), found an integer"],
    );
    assert_err(&insert("beta_strong", "types = []"), "attacker.types", &["`attacker.types` is empty"]);
    assert_err(&format!("{VALID}[attacker.types]\nname = \"a\"\n"), "attacker.types", &["found a table"]);
}

#[test]
fn types_are_not_covered_with_general_sum_non_uniform_or_other_solvers() {
    assert_err(
        &(insert("rho = 0.3", "cost_weight = 0.5") + ATTACKER_TYPES),
        "attacker.types",
        &["private types (`attacker.types`) are not covered with general-sum utilities"],
    );
    assert_err(
        &(insert("beta_strong", "horizon = 1") + DEFENDER_TYPES),
        "defender.types",
        &["private types (`defender.types`) are not covered with non-uniform horizons or periods"],
    );
    assert_err(
        &(insert("steps", "solver = \"brute\"") + ATTACKER_TYPES + DEFENDER_TYPES),
        "game.solver",
        &["private types (`attacker.types`) are not covered with `game.solver` = \"brute\"; use solver = \"exact\""],
    );
    // A solver set after loading is checked as loading does.
    let mut s = Scenario::from_toml_str(&format!("{VALID}{DEFENDER_TYPES}"), "s").unwrap();
    assert!(s.check_settings("s").is_ok());
    s.solver = SolverKind::Bounded;
    let e = s.check_settings("s").unwrap_err();
    assert_eq!(e.key.as_deref(), Some("game.solver"));
    assert!(e.message.contains("private types (`defender.types`)"), "{}", e.message);
}

#[test]
fn sweeps_set_the_keys_of_a_type_by_its_name() {
    let s = Scenario::from_toml_str(&typed(), "s.toml").unwrap();
    let set = |values: &[(&str, toml::Value)]| s.with_values(values);
    let t =
        set(&[("attacker.types.weak.kappa", toml::Value::Float(0.5)), ("game.seed", toml::Value::Integer(3))]).unwrap();
    assert_eq!(t.types.attacker.types[0].params.kappa, dec("0.5"));
    assert_eq!(t.seed, 3);
    assert_eq!(t.table()["attacker"]["types"][0]["kappa"], toml::Value::Float(0.5));
    // A key the type does not override is added to its table.
    let t = set(&[("defender.types.slow.beta", toml::Value::Float(2.0))]).unwrap();
    assert_eq!(t.types.defender.types[0].params.beta, Energy::from_int(2));
    // A type inherits the player's keys it does not override.
    let t = set(&[("attacker.kappa", toml::Value::Float(3.0))]).unwrap();
    assert_eq!(
        (t.types.attacker.types[0].params.kappa, t.types.attacker.types[1].params.kappa),
        (dec("1.5"), dec("3"))
    );
    // Priors set by a sweep must still sum to 1.
    let e = set(&[("defender.types.slow.prior", toml::Value::Float(0.25))]).unwrap_err();
    assert_eq!(e.key.as_deref(), Some("defender.types"));
    assert!(e.message.contains("sum to 0.75, not 1"), "{}", e.message);
    let t = set(&[
        ("defender.types.slow.prior", toml::Value::Float(0.25)),
        ("defender.types.fast-1.prior", toml::Value::Float(0.75)),
    ])
    .unwrap();
    assert_eq!(t.types.defender.priors(), [0.25, 0.75]);
    // Values are checked as in a file.
    let e = set(&[("attacker.types.strong.rho", toml::Value::Float(-1.0))]).unwrap_err();
    assert_eq!(e.key.as_deref(), Some("attacker.types"));
    assert_eq!(e.message, "`rho` of `attacker.types` item 2 (\"strong\") must be >= 0, found -1.0");
    // A type that is not listed.
    let e = set(&[("attacker.types.medium.kappa", toml::Value::Float(1.0))]).unwrap_err();
    assert_eq!((e.file.as_str(), e.key.as_deref()), ("s.toml", Some("attacker.types.medium.kappa")));
    assert_eq!(
        e.message,
        "`attacker.types.medium.kappa` names the type \"medium\", but `attacker.types` has no type of that name; its \
         types are \"weak\", \"strong\""
    );
    let plain = Scenario::from_toml_str(VALID, "s.toml").unwrap();
    let e = plain.with_values(&[("attacker.types.weak.kappa", toml::Value::Float(1.0))]).unwrap_err();
    assert_eq!(
        e.message,
        "`attacker.types.weak.kappa` names the type \"weak\", but the scenario has no `attacker.types`"
    );
    // Their values are found by name, for derived keys.
    assert_eq!(s.origin.get("attacker.types.strong.rho"), Some(&toml::Value::Integer(2)));
    assert_eq!(s.origin.get("defender.types.fast-1.prior"), Some(&toml::Value::Float(0.5)));
    assert_eq!(s.origin.get("attacker.types.strong.kappa"), None);
    assert_eq!(s.origin.get("attacker.types.medium.rho"), None);
}

#[test]
fn the_keys_of_a_type_are_checked_by_name() {
    for ok in ["attacker.types.weak.kappa", "attacker.types.w-2_x.beta_strong", "defender.types.a.prior", "game.seed"] {
        assert_eq!(check_key(ok), Ok(()), "{ok}");
    }
    let refused = |key: &str, part: &str| {
        let message = check_key(key).unwrap_err();
        assert!(message.contains(part), "{key}: {message}");
    };
    refused("attacker.types.weak.horizon", "a type may override only the energy keys kappa, rho, beta, beta_strong");
    refused("defender.types.weak.beta_strong", "only the energy keys kappa, rho, beta (besides");
    refused(
        "attacker.types.weak.kapa",
        "unknown key `attacker.types.weak.kapa` in the type \"weak\" of `attacker.types`; did you mean `attacker.types.weak.kappa`?",
    );
    refused("attacker.types.weak", "a key of one type is `attacker.types.NAME.KEY`");
    refused("attacker.types.a b.kappa", "names the type \"a b\", which may contain only letters");
    refused("attacker.types.weak.name", "cannot be set");
    refused("game.types.weak.kappa", "unknown key `game.types.weak.kappa`");
    assert_eq!(column_type("attacker.types.weak.kappa").map(|c| c.0), Some(crate::format::ColumnType::Float));
    assert_eq!(column_type("defender.types.weak.prior").map(|c| c.0), Some(crate::format::ColumnType::Float));
    assert_eq!(column_type("attacker.types.weak.horizon"), None);
}
