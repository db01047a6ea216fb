//! The `rhgame` binary end to end: outputs, their format, determinism, and
//! bad input (exit status 2, a message naming file and key, nothing written).

use crate::common;

use common::{example, examples_dir, rhgame, rhgame_in};

use std::path::{Path, PathBuf};

use rhgame::report::Summary;

fn out_dir(tmp: &tempfile::TempDir, name: &str) -> PathBuf {
    tmp.path().join(name)
}

#[test]
fn run_writes_three_files_with_the_documented_format() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "path4");
    let o = rhgame(&["run", &example("path4.toml"), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8(o.stdout).unwrap();
    assert!(stdout.contains("4 agents, 3 edges"), "{stdout}");
    assert!(stdout.contains("consensus (links jointly connected over the last 10 steps): "), "{stdout}");

    let steps = std::fs::read_to_string(out.join("steps.csv")).unwrap();
    let mut lines = steps.lines();
    assert_eq!(
        lines.next(),
        Some(
            "k,strong,normal,recovered,attacker_cost,defender_cost,attacker_energy,defender_energy,z,c,groups,applied_utility"
        )
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 20);
    for (k, row) in rows.iter().enumerate() {
        let cols: Vec<&str> = row.split(',').collect();
        assert_eq!(cols.len(), 12, "{row}");
        assert_eq!(cols[0], k.to_string());
        for set in &cols[1..4] {
            assert!(set.split(' ').filter(|s| !s.is_empty()).all(|e| {
                let (i, j) = e.split_once('-').unwrap();
                i.parse::<usize>().unwrap() < j.parse::<usize>().unwrap()
            }));
        }
        assert!(!row.contains('e') && !row.contains('E'), "plain decimals only: {row}");
    }
    assert_eq!(rows[0].split(',').nth(6), Some("2.6"), "e_A[0] = kappa_A");

    let traj = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    assert_eq!(traj.lines().next(), Some("k,x1,x2,x3,x4"));
    assert_eq!(traj.lines().nth(1), Some("0,1,0.75,0.75,-1"));
    assert_eq!(traj.lines().count(), 22);

    let summary: Summary = serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary.steps, 20);
    assert_eq!(summary.solver.name, "exact");
    assert_eq!(summary.solver.games, 20);
    assert!(summary.solver.nodes > 0);
    assert_eq!(summary.consensus, summary.clusters_by_links.len() == 1);
    let total: f64 = rows.iter().map(|r| r.rsplit(',').next().unwrap().parse::<f64>().unwrap()).sum();
    assert!((total - summary.total_applied_utility).abs() <= 1e-9 * total.abs().max(1.0));
}

#[test]
fn summary_json_has_the_documented_fields() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "path4");
    assert!(rhgame(&["run", &example("path4.toml"), "--out", out.to_str().unwrap()]).status.success());
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let keys: Vec<&str> = json.as_object().unwrap().keys().map(String::as_str).collect();
    let mut documented = vec![
        "scenario",
        "n",
        "m",
        "horizon",
        "period",
        "timing",
        "model",
        "steps",
        "total_applied_utility",
        "final_z",
        "final_groups",
        "clusters_by_links",
        "clusters_by_state",
        "final_spread",
        "consensus",
        "actions",
        "final_attacker_energy",
        "final_defender_energy",
        "solver",
        "warnings",
        "games",
    ];
    documented.sort_unstable();
    assert_eq!(keys, documented, "serde_json's maps are sorted");
    assert_eq!(json["timing"]["attacker"], serde_json::json!({"horizon": 2, "period": 1}));
    assert_eq!(json["timing"]["defender"], json["timing"]["attacker"]);
    assert_eq!(json["model"]["attacker_ties"], "paper");
    assert_eq!(json["model"]["weights_scheme"], "uniform");
    // T = 1, K = 20: a game at every step, each with its value only.
    let games = json["games"].as_array().unwrap();
    assert_eq!(games.len(), 20);
    for (k, g) in games.iter().enumerate() {
        let fields: Vec<&str> = g.as_object().unwrap().keys().map(String::as_str).collect();
        assert_eq!(fields, ["k", "value"], "sorted");
        assert_eq!(g["k"], k);
    }
}

#[test]
fn general_sum_non_uniform_runs_report_both_players() {
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("forms.toml");
    let text = valid()
        .replace("beta_strong = 2.0", "beta_strong = 2.0\nhorizon = 1\ncost_weight = 0.5")
        .replace("rho = 0.3", "rho = 0.3\ncost_weight = 1.0");
    let text = format!("{text}\n[model]\nattacker_ties = \"spend_at_end\"\n");
    std::fs::write(&file, text).unwrap();
    let out = out_dir(&tmp, "out");
    let o = rhgame(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8(o.stdout).unwrap();
    for line in [
        "\n  model: attacker_ties = spend_at_end\n",
        "\n  game form: attacker h = 1, T = 1; defender h = 2, T = 1\n",
        "\n  general-sum: r^A = 0.9 z - 0.1 c - 0.5 cost_A; r^D = -0.9 z + 0.1 c - 1 cost_D\n",
        "\n  total utility: attacker ",
    ] {
        assert!(stdout.contains(line), "{line:?} in {stdout}");
    }
    let steps = std::fs::read_to_string(out.join("steps.csv")).unwrap();
    assert!(steps.lines().next().unwrap().ends_with(",applied_utility,defender_utility"));
    let defender: f64 = steps.lines().skip(1).map(|r| r.rsplit(',').next().unwrap().parse::<f64>().unwrap()).sum();
    let summary: Summary = serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let total = summary.total_defender_utility.unwrap();
    assert!((total - defender).abs() <= 1e-9 * total.abs().max(1.0), "{total} vs {defender}");
    assert_eq!(summary.games.len(), 40, "each player's game at each of the 20 steps");
    assert!(summary.games.iter().all(|g| g.player.is_some() && g.defender_value.is_some()));
}

#[test]
fn json_flag_prints_the_summary_and_solver_flag_overrides() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "gap");
    let o = rhgame(&["run", &example("gap.toml"), "--out", out.to_str().unwrap(), "--json", "--solver", "brute"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let printed: Summary = serde_json::from_slice(&o.stdout).unwrap();
    let written: Summary = serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(printed, written);
    assert_eq!(printed.solver.name, "brute");
}

#[test]
fn same_scenario_gives_byte_identical_files() {
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (out_dir(&tmp, "a"), out_dir(&tmp, "b"));
    for dir in [&a, &b] {
        assert!(rhgame(&["run", &example("path4-a01.toml"), "--out", dir.to_str().unwrap()]).status.success());
    }
    for f in ["steps.csv", "trajectory.csv"] {
        assert_eq!(std::fs::read(a.join(f)).unwrap(), std::fs::read(b.join(f)).unwrap(), "{f}");
    }
    let strip = |p: &Path| {
        let mut s: Summary = serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap();
        s.solver.seconds = 0.0;
        s
    };
    assert_eq!(strip(&a.join("summary.json")), strip(&b.join("summary.json")));
}

/// Runs a bad scenario: exit 2, stderr names the file and contains every
/// `needle`, and the output directory is not created.
fn refused(text: &str, needles: &[&str]) {
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("bad.toml");
    std::fs::write(&file, text).unwrap();
    let out = out_dir(&tmp, "out");
    let o = rhgame(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "stderr: {stderr}");
    assert!(stderr.contains("bad.toml"), "names the file: {stderr}");
    for n in needles {
        assert!(stderr.contains(n), "expected {n:?} in: {stderr}");
    }
    assert!(!out.exists(), "no partial output");
    assert!(o.stdout.is_empty());
}

fn valid() -> String {
    std::fs::read_to_string(example("path4.toml")).unwrap()
}

#[test]
fn missing_file_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "out");
    let o = rhgame(&["run", "no/such/file.toml", "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("no/such/file.toml"));
    assert!(!out.exists());
}

#[test]
fn syntax_error_gives_line_and_column() {
    refused(&valid().replace("rho = 2.6", "rho = = 2.6"), &["line 16"]);
}

#[test]
fn unknown_key_suggests_the_nearest() {
    refused(&valid().replace("kappa = 2.6", "kapa = 2.6"), &["kapa", "kappa"]);
}

#[test]
fn wrong_type_names_the_key() {
    refused(&valid().replace("horizon = 2", "horizon = \"two\""), &["horizon"]);
}

#[test]
fn bad_graphs_are_refused() {
    refused(&valid().replace("kind = \"path\"", "edges = [[1,2],[2,5]]"), &["graph.edges", "5"]);
    refused(&valid().replace("kind = \"path\"", "edges = [[1,2],[2,2]]"), &["self-loop"]);
    refused(&valid().replace("kind = \"path\"", "edges = [[1,2],[2,1]]"), &["repeats"]);
    refused(&valid().replace("kind = \"path\"", "edges = [[1,2],[3,4]]"), &["not connected"]);
    refused(&valid().replace("weight = 0.2", "weight = 0.6"), &["agent 2"]);
    refused(&valid().replace("weight = 0.2", "weight = 0"), &["weight"]);
}

#[test]
fn bad_game_parameters_are_refused() {
    refused(&valid().replace("x = [1.0, 0.75, 0.75, -1.0]", "x = [1.0, 0.75]"), &["initial.x"]);
    refused(&valid().replace("horizon = 2", "horizon = 0"), &["horizon"]);
    refused(&valid().replace("period = 1", "period = 3"), &["period"]);
    refused(&valid().replace("steps = 20", "steps = 0"), &["steps"]);
    refused(&valid().replace("rho = 0.3", "rho = -0.3"), &["defender.rho"]);
    refused(&valid().replace("a = 0.9", "a = nan"), &["game.a"]);
}

#[test]
fn the_solver_names_listed_are_the_registrys() {
    use rhgame::solver::{NAMES, SOLVERS};
    let names: Vec<&str> = SOLVERS.iter().map(|info| info.name).collect();
    assert_eq!(NAMES, names.join("|"));
    for command in ["run", "analyze"] {
        let help = String::from_utf8(rhgame(&[command, "--help"]).stdout).unwrap();
        assert!(help.contains(&format!("--solver <{NAMES}>")), "{command} --help: {help}");
    }
    // On the command line: the registry's own message.
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "out");
    let o = rhgame(&["run", &example("path4.toml"), "--out", out.to_str().unwrap(), "--solver", "fast"]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "stderr: {stderr}");
    let message = "fast".parse::<rhgame::SolverKind>().unwrap_err();
    assert!(message.ends_with("expected \"exact\", \"brute\" or \"bounded\""), "{message}");
    assert!(stderr.contains(&message), "expected {message:?} in: {stderr}");
    assert!(!out.exists());
    // In a scenario file: the registry's names, in its order.
    let quoted: Vec<String> = names.iter().map(|n| format!("\"{n}\"")).collect();
    let listed = format!("`game.solver` must be one of {}, found \"fast\"", quoted.join(", "));
    refused(&valid().replace("solver = \"exact\"", "solver = \"fast\""), &[&listed]);
}

#[test]
fn a_graphml_graph_gives_the_steps_of_its_edge_list() {
    let tmp = tempfile::tempdir().unwrap();
    let (graphml, listed) = (out_dir(&tmp, "graphml"), out_dir(&tmp, "listed"));
    let bench = examples_dir().join("../bench/ten-h3.toml").display().to_string();
    for (scenario, out) in [(example("ten-graphml.toml"), &graphml), (bench, &listed)] {
        let o = rhgame(&["run", &scenario, "--out", out.to_str().unwrap()]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    for f in ["steps.csv", "trajectory.csv"] {
        let (a, b) = (std::fs::read(graphml.join(f)).unwrap(), std::fs::read(listed.join(f)).unwrap());
        assert!(a == b, "{f} differs");
        assert!(a.len() > 100);
    }
}

#[test]
fn bad_graph_files_are_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let scenario = valid().replace("n = 4\nkind = \"path\"\nweight = 0.2", "file = \"net.csv\"");
    let cases = [
        (None, &["`graph.file`", "net.csv: cannot read the file"][..]),
        (Some("a,b\n1,2\n"), &["net.csv line 1: the header row must name the columns i and j"][..]),
        (Some("i,j,weight\n1,2,0.2\n2,3,0.2\n3,3,0.2\n"), &["edge 3 of", "net.csv (line 4: 3-3) is a self-loop"][..]),
    ];
    for (graph, needles) in cases {
        let file = tmp.path().join("bad.toml");
        std::fs::write(&file, &scenario).unwrap();
        match graph {
            Some(text) => std::fs::write(tmp.path().join("net.csv"), text).unwrap(),
            None => {
                let _ = std::fs::remove_file(tmp.path().join("net.csv"));
            }
        }
        let out = out_dir(&tmp, "out");
        let o = rhgame(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "stderr: {stderr}");
        assert!(stderr.contains("bad.toml: "), "{stderr}");
        for n in needles {
            assert!(stderr.contains(n), "expected {n:?} in: {stderr}");
        }
        assert!(!out.exists() && o.stdout.is_empty());
    }
}

#[test]
fn more_than_1024_edges_is_refused() {
    let x: Vec<String> = (1..=46).map(|i| i.to_string()).collect();
    let text = valid()
        .replace("n = 4\nkind = \"path\"\nweight = 0.2", "n = 46\nkind = \"complete\"\nweight = 0.001")
        .replace("x = [1.0, 0.75, 0.75, -1.0]", &format!("x = [{}]", x.join(", ")));
    refused(&text, &["1035 edges", "1024"]);
}

#[test]
fn networks_past_64_edges_and_65_agents_run() {
    // The complete graph on 13 agents (78 edges), and a path of 100 agents.
    let dir = tempfile::tempdir().unwrap();
    let x13: Vec<String> = (0..13).map(|i| format!("{}", f64::from(i) / 13.0)).collect();
    let x100: Vec<String> = (0..100).map(|i| format!("{}", f64::from(i) / 100.0)).collect();
    let budget = "[attacker]\nkappa = 1\nrho = 1\nbeta = 1\nbeta_strong = 1\n\
                  [defender]\nkappa = 1\nrho = 1\nbeta = 1\n\
                  [game]\na = 1\nb = 0.1\nhorizon = 2\nsteps = 3\n";
    for (name, graph, x, m) in [
        ("k13", "n = 13\nkind = \"complete\"\nweight = 0.01", x13, 78),
        ("path100", "n = 100\nkind = \"path\"\nweight = 0.3", x100, 99),
    ] {
        let file = dir.path().join(format!("{name}.toml"));
        std::fs::write(&file, format!("[graph]\n{graph}\n[initial]\nx = [{}]\n{budget}", x.join(", "))).unwrap();
        let out = dir.path().join(name);
        let o = rhgame(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--json"]);
        assert!(o.status.success(), "{name}: {}", String::from_utf8_lossy(&o.stderr));
        let summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(summary["m"], m, "{name}");
        // One strong jam a step: the attacker cuts an edge at every step.
        let steps = std::fs::read_to_string(out.join("steps.csv")).unwrap();
        assert_eq!(steps.lines().skip(1).filter(|l| l.split(',').nth(1).is_some_and(|s| !s.is_empty())).count(), 3);
    }
}

#[test]
fn bounded_runs_report_a_bracket_per_game() {
    // A 30-agent random network: the attacker limited to 8 candidates.
    let dir = tempfile::tempdir().unwrap();
    let x: Vec<String> = (0..30).map(|i| format!("{}", f64::from((i * 7) % 30) / 15.0 - 1.0)).collect();
    let text = format!(
        "[graph]\nn = 30\nkind = \"erdos_renyi\"\np = 0.15\nseed = 4\nweights_scheme = \"metropolis\"\n\
         [initial]\nx = [{}]\n\
         [attacker]\nkappa = 3\nrho = 3\nbeta = 1\nbeta_strong = 2\n\
         [defender]\nkappa = 1\nrho = 1\nbeta = 1\n\
         [game]\na = 0.9\nb = 0.1\nhorizon = 2\nsteps = 4\nsolver = \"bounded\"\ncandidates = 8\n",
        x.join(", ")
    );
    let file = dir.path().join("net.toml");
    std::fs::write(&file, text).unwrap();
    let out = dir.path().join("out");
    let o = rhgame(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("relative gap median"), "{text}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let games = summary["games"].as_array().unwrap();
    assert_eq!(games.len(), 4);
    for (k, game) in games.iter().enumerate() {
        assert_eq!(game["k"], k);
        assert!(game.get("value").is_none(), "{game}");
        let (lower, upper, gap) =
            (game["lower"].as_f64().unwrap(), game["upper"].as_f64().unwrap(), game["gap"].as_f64().unwrap());
        assert!(lower <= upper, "{game}");
        assert!((gap - (upper - lower) / upper.abs().max(1.0)).abs() < 1e-12, "{game}");
    }
    // The same steps on one thread.
    let again = dir.path().join("again");
    let o = rhgame(&["run", file.to_str().unwrap(), "--out", again.to_str().unwrap(), "--threads", "1"]);
    assert!(o.status.success());
    assert_eq!(std::fs::read(out.join("steps.csv")).unwrap(), std::fs::read(again.join("steps.csv")).unwrap());
}

#[test]
fn a_search_over_budget_stops_with_the_estimate() {
    let text = valid().replace("solver = \"exact\"", "solver = \"brute\"\nmax_nodes = 1000");
    refused(&text, &["max_nodes", "nodes"]);
}

#[test]
fn paper_assumption_violations_warn_but_run() {
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("warn.toml");
    std::fs::write(&file, valid().replace("beta_strong = 2.0", "beta_strong = 1.0")).unwrap();
    let out = out_dir(&tmp, "out");
    let o = rhgame(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("warning"));
    assert!(out.join("steps.csv").exists());
}

#[test]
fn run_writes_svg_plots_and_pngs_on_request() {
    let tmp = tempfile::tempdir().unwrap();
    let (svg_only, with_png) = (out_dir(&tmp, "svg"), out_dir(&tmp, "png"));
    let o = rhgame(&["run", &example("path4.toml"), "--out", svg_only.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in ["states.svg", "edges.svg", "network.svg"] {
        let svg = std::fs::read_to_string(svg_only.join(f)).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("(4 agents, 3 edges, h = 2, T = 1, K = 20)"), "{f}");
    }
    assert!(!svg_only.join("states.png").exists() && !svg_only.join("edges.png").exists());
    assert!(!svg_only.join("network.png").exists());
    // By default the first, middle and last of the K = 20 steps.
    let network = std::fs::read_to_string(svg_only.join("network.svg")).unwrap();
    for k in ["\nk = 0\n", "\nk = 10\n", "\nk = 19\n"] {
        assert_eq!(network.matches(k).count(), 1, "{k}");
    }
    // No types, no belief chart.
    assert!(!svg_only.join("beliefs.svg").exists());

    let o = rhgame(&["run", &example("path4.toml"), "--out", with_png.to_str().unwrap(), "--png"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for (f, png) in [
        ("states.svg", false),
        ("edges.svg", false),
        ("network.svg", false),
        ("states.png", true),
        ("edges.png", true),
        ("network.png", true),
    ] {
        let bytes = std::fs::read(with_png.join(f)).unwrap();
        assert!(bytes.len() > 1000, "{f}");
        assert_eq!(bytes.starts_with(b"\x89PNG\r\n\x1a\n"), png, "{f}");
    }
    assert_eq!(
        std::fs::read(svg_only.join("edges.svg")).unwrap(),
        std::fs::read(with_png.join("edges.svg")).unwrap(),
        "plots are deterministic"
    );
    assert!(!with_png.join("beliefs.svg").exists() && !with_png.join("beliefs.png").exists());
    let stdout = String::from_utf8(o.stdout).unwrap();
    assert!(stdout.contains("network.svg, states.png, edges.png, network.png"), "{stdout}");
    assert_eq!(
        std::fs::read(svg_only.join("network.svg")).unwrap(),
        std::fs::read(with_png.join("network.svg")).unwrap(),
        "the network drawing is deterministic"
    );
}

#[test]
fn network_steps_choose_the_panels() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "out");
    let o = rhgame(&["run", &example("path4.toml"), "--out", out.to_str().unwrap(), "--network-steps", "3, 7,3"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let network = std::fs::read_to_string(out.join("network.svg")).unwrap();
    assert_eq!(network.matches("\nk = ").count(), 2);
    assert!(network.contains("\nk = 3\n") && network.contains("\nk = 7\n"));
}

/// Bad `--network-steps` exit 2 naming the flag, before anything is run
/// or written.
#[test]
fn bad_network_steps_are_refused_and_nothing_is_written() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "out");
    let many = (0..13).map(|k| k.to_string()).collect::<Vec<_>>().join(",");
    for (bad, needle) in [
        ("20", "step 20 is not in the run"),
        ("0,25", "0 to 19"),
        ("", "empty"),
        ("1,,2", "empty"),
        ("-1", "\"-1\""),
        ("x", "\"x\" is not a step"),
        ("2.5", "\"2.5\""),
        (many.as_str(), "at most"),
    ] {
        let o =
            rhgame(&["run", &example("path4.toml"), "--out", out.to_str().unwrap(), &format!("--network-steps={bad}")]);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{bad}: {stderr}");
        assert!(stderr.contains("--network-steps") && stderr.contains(needle), "{bad}: {stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
        assert!(!out.exists(), "{bad}: nothing written");
    }
}

/// The anytime keys: out of range, or with a solver other than
/// "bounded", in the scenario or on the command line, exit 2 naming the
/// key, with nothing written.
#[test]
fn anytime_keys_out_of_range_or_with_another_solver_are_refused() {
    let bounded = valid().replace("solver = \"exact\"", "solver = \"bounded\"");
    for (line, key, problem) in [
        ("gap = -0.1", "game.gap", ">= 0 and < 1"),
        ("gap = 1", "game.gap", ">= 0 and < 1"),
        ("gap = 1.5", "game.gap", ">= 0 and < 1"),
        ("time_limit = 0", "game.time_limit", "> 0"),
        ("time_limit = -1", "game.time_limit", "> 0"),
        ("node_limit = 0", "game.node_limit", ">= 1"),
    ] {
        refused(&format!("{bounded}{line}\n"), &[key, problem]);
    }
    for solver in ["exact", "brute"] {
        let text = bounded.replace("solver = \"bounded\"", &format!("solver = \"{solver}\""));
        for line in ["gap = 0.1", "time_limit = 5", "node_limit = 1000"] {
            let key = format!("game.{}", line.split(' ').next().unwrap());
            refused(&format!("{text}{line}\n"), &[&key, "use solver = \"bounded\""]);
        }
    }
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("bad.toml");
    std::fs::write(&file, &bounded).unwrap();
    let out = out_dir(&tmp, "out");
    let (file, out) = (file.to_str().unwrap(), out.to_str().unwrap());
    for extra in [
        &["--gap", "1"][..],
        &["--gap=-0.5"],
        &["--time-limit", "0"],
        &["--node-limit", "0"],
        &["--node-limit", "1", "--solver", "exact"],
        &["--gap", "0.1", "--solver", "brute"],
        &["--time-limit", "3", "--solver", "exact"],
    ] {
        let mut args = vec!["run", file, "--out", out];
        args.extend_from_slice(extra);
        let o = rhgame(&args);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {stderr}");
        let key = extra[0].trim_start_matches("--").split('=').next().unwrap().replace('-', "_");
        assert!(stderr.contains(&key), "{extra:?} names the key: {stderr}");
        assert!(!Path::new(out).exists(), "{extra:?}: no partial output");
    }
}

/// An anytime run reports each game's nodes, seconds and what stopped it,
/// and the text summary counts the stops; without the keys none of that
/// appears.
#[test]
fn anytime_runs_report_how_games_stopped() {
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("path4.toml");
    let text = valid().replace("solver = \"exact\"", "solver = \"bounded\"\ncandidates = 1");
    std::fs::write(&file, &text).unwrap();
    let run = |name: &str, extra: &[&str]| {
        let out = out_dir(&tmp, name);
        let mut args = vec!["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"];
        args.extend_from_slice(extra);
        let o = rhgame(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let json: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
        (String::from_utf8(o.stdout).unwrap(), json)
    };
    let (stdout, json) = run("plain", &[]);
    assert!(!stdout.contains("stopped:"), "{stdout}");
    for g in json["games"].as_array().unwrap() {
        let fields: Vec<&str> = g.as_object().unwrap().keys().map(String::as_str).collect();
        assert_eq!(fields, ["gap", "k", "lower", "upper"]);
    }
    let (stdout, json) = run("exact", &["--gap", "0"]);
    assert!(stdout.contains("stopped: 20 exact"), "{stdout}");
    for g in json["games"].as_array().unwrap() {
        let fields: Vec<&str> = g.as_object().unwrap().keys().map(String::as_str).collect();
        assert_eq!(fields, ["gap", "k", "lower", "nodes", "seconds", "stopped_by", "upper"]);
        assert_eq!((g["stopped_by"].as_str(), g["gap"].as_f64()), (Some("exact"), Some(0.0)));
    }
    let (stdout, json) = run("nodes", &["--node-limit", "1"]);
    assert!(stdout.contains("stopped: 20 by nodes"), "{stdout}");
    assert!(json["games"].as_array().unwrap().iter().all(|g| g["stopped_by"] == "nodes"));
    let stopped = "`game.node_limit` before its first candidate level (1 edges) finished";
    let warned = |w: &serde_json::Value| w.as_str().is_some_and(|w| w.contains(stopped) && w.contains("no jamming"));
    assert!(json["warnings"].as_array().unwrap().iter().any(warned), "the limit stopped the first level: {json}");
}

#[test]
fn the_readme_opens_with_the_summary_the_first_command_prints() {
    let root = examples_dir().join("..");
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let start = readme.find("The first command above prints a summary such as\n\n```\n").expect("the README's sample");
    let sample = &readme[start..];
    let sample = &sample[sample.find("```\n").unwrap() + 4..];
    let sample = &sample[..sample.find("```").unwrap()];
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("path4");
    let run = rhgame_in(&root, &["run", "examples/path4.toml", "--out", out.to_str().unwrap()]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let printed = String::from_utf8_lossy(&run.stdout);
    // The same lines, but for the solver's seconds and the files written.
    let untimed = |line: &str| match line.rfind(", ") {
        Some(at) if line.starts_with("  solver: ") => line[..at].to_string(),
        _ => line.to_string(),
    };
    let shown: Vec<String> = sample.lines().map(untimed).collect();
    let got: Vec<String> = printed.lines().filter(|l| !l.starts_with("  wrote ")).map(untimed).collect();
    assert_eq!(shown, got);
}

/// Width, height and the `pHYs` pixels per metre of a PNG.
fn png_size_and_density(png: &[u8]) -> (u32, u32, Option<u32>) {
    let be = |b: &[u8]| u32::from_be_bytes([b[0], b[1], b[2], b[3]]);
    let mut at = 8;
    let mut density = None;
    while at + 8 <= png.len() {
        if &png[at + 4..at + 8] == b"pHYs" {
            density = Some(be(&png[at + 8..]));
        }
        at += 12 + be(&png[at..]) as usize;
    }
    (be(&png[16..20]), be(&png[20..24]), density)
}

#[test]
fn run_writes_pictures_at_a_size_and_resolution_and_pdfs() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "print");
    let args = ["run", &example("path4.toml"), "--out", out.to_str().unwrap(), "--png", "--dpi", "300", "--pdf"];
    let o = rhgame(&[&args[..], &["--size", "1200x700", "--title", "path, a = 0.9"]].concat());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for chart in ["states", "edges", "network"] {
        let svg = std::fs::read_to_string(out.join(format!("{chart}.svg"))).unwrap();
        assert!(svg.contains("width=\"1200\" height=\"700\""), "{chart}.svg at the size asked for");
        assert!(common::svg_texts(&svg).iter().any(|t| t.ends_with("(path, a = 0.9)")), "{chart}: the caption");
        let png = std::fs::read(out.join(format!("{chart}.png"))).unwrap();
        assert_eq!(png_size_and_density(&png), (3750, 2188, Some(11811)), "{chart}.png at 300 dpi");
        let pdf = std::fs::read(out.join(format!("{chart}.pdf"))).unwrap();
        let text = String::from_utf8_lossy(&pdf);
        assert!(text.starts_with("%PDF-") && text.contains("/MediaBox [0 0 900 525]"), "{chart}.pdf");
    }
    // The typeset axis label, in the SVG and as it reads back.
    let states = std::fs::read_to_string(out.join("states.svg")).unwrap();
    assert!(states.contains("agent state x<tspan"));
    assert!(common::svg_texts(&states).iter().any(|t| t == "agent state x_i[k]"));

    // Bad values exit 2 naming the flag, with nothing written.
    for (bad, says) in [
        (&["--size", "100x700"][..], "`--size` width must be from 300 to 8192"),
        (&["--size", "big"][..], "WIDTHxHEIGHT"),
        (&["--png", "--dpi", "2"][..], "`--dpi` must be from 10 to 1200"),
        (&["--dpi", "300"][..], "`--dpi` sets the resolution of the PNGs: give `--png` too"),
    ] {
        let none = out_dir(&tmp, "none");
        let o = rhgame(&[&["run", &example("path4.toml"), "--out", none.to_str().unwrap()][..], bad].concat());
        assert_eq!(o.status.code(), Some(2), "{bad:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(says), "{bad:?}: {err}");
        assert!(!none.exists(), "{bad:?}: nothing written");
    }
}

/// The edge labels ("i-j") among the texts of an SVG chart, in file order.
fn edge_rows(svg: &str) -> Vec<String> {
    svg.split("<text ")
        .skip(1)
        .filter_map(|t| t.split_once('>')?.1.split_once("</text>").map(|(body, _)| body.trim().to_string()))
        .filter(|t| t.split_once('-').is_some_and(|(i, j)| i.parse::<usize>().is_ok() && j.parse::<usize>().is_ok()))
        .collect()
}

#[test]
fn edges_chart_rows_are_the_edges_ever_attacked_above_40_edges() {
    let tmp = tempfile::tempdir().unwrap();
    let run = |name: &str, extra: &[&str]| {
        let out = out_dir(&tmp, name);
        let mut args = vec!["run", "examples/sensor-50.toml", "--out", out.to_str().unwrap(), "--quiet"];
        args.extend_from_slice(extra);
        let o = rhgame_in(&examples_dir().join(".."), &args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        out
    };
    let default = run("default", &[]);
    // The edges attacked at some step, from steps.csv's strong and normal sets.
    let steps = std::fs::read_to_string(default.join("steps.csv")).unwrap();
    let mut attacked = std::collections::BTreeSet::new();
    for line in steps.lines().skip(1) {
        let cells: Vec<&str> = line.split(',').collect();
        for cell in &cells[1..3] {
            attacked.extend(cell.split_whitespace().map(str::to_string));
        }
    }
    let rows = edge_rows(&std::fs::read_to_string(default.join("edges.svg")).unwrap());
    assert!(!attacked.is_empty() && attacked.len() < 120, "{attacked:?}");
    assert_eq!(rows.iter().cloned().collect::<std::collections::BTreeSet<_>>(), attacked);
    let all = run("all", &["--all-edges"]);
    let every = edge_rows(&std::fs::read_to_string(all.join("edges.svg")).unwrap());
    assert!(every.len() > rows.len(), "every edge has a row: {} > {}", every.len(), rows.len());
}
