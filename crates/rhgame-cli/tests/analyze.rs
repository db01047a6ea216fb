//! `rhgame analyze` and `rhgame hunt` end to end: the text and JSON reports
//! on every shipped example, `--check`, the generated graph families, and
//! bad input (exit status 2 with a message).

use crate::common;

use common::{example, examples_dir, rhgame, rhgame_in};

use std::path::Path;
use std::process::Output;

use rhgame::theory::analysis::Analysis;
use serde_json::Value;

/// Every scenario file under examples/ (not the sweep files), sorted.
fn every_example() -> Vec<String> {
    fn walk(dir: &Path, out: &mut Vec<String>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(&path, out);
            } else if path.extension().is_some_and(|e| e == "toml") && !path.to_string_lossy().ends_with(".sweep.toml")
            {
                out.push(path.display().to_string());
            }
        }
    }
    let mut out = Vec::new();
    walk(&examples_dir(), &mut out);
    out.sort();
    assert!(out.len() >= 4, "{out:?}");
    out
}

fn stdout_of(o: &Output) -> String {
    assert!(o.status.success(), "exit {:?}: {}", o.status.code(), String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn json_of(args: &[&str]) -> Value {
    serde_json::from_str(&stdout_of(&rhgame(args))).unwrap()
}

#[test]
fn text_report_on_every_example() {
    for file in every_example() {
        let text = stdout_of(&rhgame(&["analyze", &file]));
        for needle in ["lambda = ", "Theta = [", "lem3.4", "lem3.5", "lem1b", "lem5.5", "lem2"] {
            assert!(text.contains(needle), "{file}: no {needle:?} in\n{text}");
        }
        assert!(text.lines().count() <= 30, "{file}: more than one screen:\n{text}");
    }
}

#[test]
fn json_report_on_every_example_has_the_documented_keys() {
    for file in every_example() {
        let v = json_of(&["analyze", &file, "--json"]);
        for key in ["n", "m", "lambda", "theta", "group_index", "conditions", "cluster_bound", "recovery_interval"] {
            assert!(v.get(key).is_some(), "{file}: no key {key}");
        }
        let m = v["m"].as_u64().unwrap();
        assert_eq!(v["theta"].as_array().unwrap().len() as u64, m, "{file}: one Theta_j per edge");
        assert_eq!(v["group_index"], 0, "{file}: G is connected");
        for c in v["conditions"].as_array().unwrap() {
            for key in ["label", "inequality", "holds", "implies", "applies", "reason"] {
                assert!(c.get(key).is_some(), "{file}: a condition lacks {key}: {c}");
            }
            // A verdict exactly when the result applies.
            assert_eq!(c["holds"].is_null(), c["applies"] == false, "{file}: {c}");
        }
        for part in ["cluster_bound", "recovery_interval"] {
            for key in ["applies", "reason"] {
                assert!(v[part].get(key).is_some(), "{file}: {part} lacks {key}");
            }
        }
        // The shipped examples are the paper's game.
        assert_eq!(v["variants"], serde_json::json!([]), "{file}");
        assert_eq!(v["zero_sum"], true, "{file}");
        assert!(v.get("check").is_none(), "{file}: no check without --check");
        // The format is pinned: it parses back into the library's type.
        let _: Analysis = serde_json::from_value(v).unwrap();
    }
}

#[test]
fn gap_example_values() {
    let v = json_of(&["analyze", &example("gap.toml"), "--json"]);
    assert_eq!(v["theta"], serde_json::json!([2, 2, 3, 4]));
    assert_eq!(v["lambda"], 1);
    assert_eq!((v["n"].as_u64(), v["m"].as_u64()), (Some(4), Some(4)));
    assert_eq!(v["cluster_bound"]["bound"], 2);
    assert_eq!(v["cluster_bound"]["graph_free_bound"], 2);
    assert_eq!(v["recovery_interval"]["steps"], 2);
    let cond = |label: &str| v["conditions"].as_array().unwrap().iter().find(|c| c["label"] == label).unwrap().clone();
    assert_eq!(cond("lem3.4")["holds"], true);
    assert_eq!(cond("lem3.4")["inequality"], "floor(rho_A/beta) = floor(1.4/0.5) = 2 >= lambda = 1");
    assert_eq!(cond("lem3")["holds"], true);
    assert_eq!(cond("lem3.5")["holds"], false);
    assert_eq!(cond("lem3.2")["holds"], Value::Null);
    assert_eq!(cond("lem3.2")["applies"], false);
}

#[test]
fn check_on_every_example() {
    for file in every_example() {
        let text = stdout_of(&rhgame(&["analyze", &file, "--check"]));
        assert!(text.contains("check: one run of K = "), "{file}:\n{text}");
        assert!(text.contains("lem2    predicts "), "{file}:\n{text}");
        let v = json_of(&["analyze", &file, "--check", "--json"]);
        let items = v["check"].as_array().unwrap();
        assert!(!items.is_empty(), "{file}");
        for item in items {
            for key in ["label", "prediction", "observed", "agrees"] {
                assert!(item.get(key).is_some(), "{file}: a check item lacks {key}: {item}");
            }
        }
    }
}

#[test]
fn check_shows_predictions_beside_the_run() {
    let text = stdout_of(&rhgame(&["analyze", &example("gap.toml"), "--check"]));
    assert!(text.contains("lem5.5  predicts at most 2 clusters; observed 1 cluster by links"), "{text}");
    assert!(text.contains("lem2    predicts a recovery or no normal attack at least once every 2 steps"), "{text}");
    assert!(!text.contains("CONTRADICTS"), "{text}");
    let file = example("counterexamples/lem3.2-complete4.toml");
    let text = stdout_of(&rhgame(&["analyze", &file, "--check"]));
    assert!(
        text.contains("lem3.2  predicts no consensus; observed 1 cluster by links, 1 by state: CONTRADICTS"),
        "{text}"
    );
    let v = json_of(&["analyze", &file, "--check", "--json"]);
    let item = v["check"].as_array().unwrap().iter().find(|i| i["label"] == "lem3.2").unwrap().clone();
    assert_eq!(item["agrees"], false);
}

fn write(tmp: &tempfile::TempDir, name: &str, text: &str) -> String {
    let path = tmp.path().join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

const REST: &str = "[attacker]\nkappa = 2\nrho = 2\nbeta = 0.5\nbeta_strong = 1\n\
    [defender]\nkappa = 1\nrho = 1\nbeta = 1\n[game]\na = 1\nb = 0\nhorizon = 1\nsteps = 3\n";

#[test]
fn generated_graphs_are_analysed() {
    let tmp = tempfile::tempdir().unwrap();
    let x9 = "[initial]\nx = [1, 2, 3, 4, 5, 6, 7, 8, 9]\n";
    let grid =
        write(&tmp, "grid.toml", &format!("[graph]\nkind = \"grid\"\nrows = 3\ncols = 3\nweight = 0.2\n{x9}{REST}"));
    let v = json_of(&["analyze", &grid, "--json"]);
    assert_eq!((v["n"].as_u64(), v["m"].as_u64(), v["lambda"].as_u64()), (Some(9), Some(12), Some(2)));
    // Checked by listing all 4096 edge subsets.
    assert_eq!(v["theta"], serde_json::json!([1, 2, 2, 3, 4, 4, 5, 6, 6, 7, 8, 9]));
    let most = write(
        &tmp,
        "most.toml",
        &format!("[graph]\nn = 9\nkind = \"max_connectivity\"\nm = 20\nweight = 0.1\n{x9}{REST}"),
    );
    let v = json_of(&["analyze", &most, "--json"]);
    assert_eq!(v["lambda"], 4, "floor(2 m / n) = floor(40 / 9)");
    let random = write(
        &tmp,
        "er.toml",
        &format!("[graph]\nn = 9\nkind = \"erdos_renyi\"\np = 0.4\nseed = 5\nweight = 0.1\n{x9}{REST}"),
    );
    assert_eq!(json_of(&["analyze", &random, "--json"]), json_of(&["analyze", &random, "--json"]));
}

/// A refused command: exit 2, nothing on stdout, stderr contains every needle.
fn refused(args: &[&str], needles: &[&str]) {
    let o = rhgame(args);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "stderr: {stderr}");
    assert!(o.stdout.is_empty(), "{}", String::from_utf8_lossy(&o.stdout));
    for n in needles {
        assert!(stderr.contains(n), "expected {n:?} in: {stderr}");
    }
}

#[test]
fn bad_input_exits_2() {
    refused(&["analyze", "no/such/file.toml"], &["no/such/file.toml", "cannot read"]);
    let tmp = tempfile::tempdir().unwrap();
    let bad = write(
        &tmp,
        "bad.toml",
        &format!("[graph]\nkind = \"grid\"\nrows = 2\nweight = 0.2\n[initial]\nx = [1]\n{REST}"),
    );
    refused(&["analyze", &bad], &["bad.toml", "graph.cols"]);
    let x = "[initial]\nx = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n";
    let k10 = write(&tmp, "k10.toml", &format!("[graph]\nn = 10\nkind = \"complete\"\nweight = 0.1\n{x}{REST}"));
    refused(&["analyze", &k10, "--theta-budget", "100"], &["k10.toml", "budget of 100", "--theta-budget"]);
    assert!(rhgame(&["analyze", &k10, "--theta-budget", "1e7"]).status.success());
    refused(&["analyze", &k10, "--theta-budget", "lots"], &["--theta-budget", "whole number"]);
    refused(&["hunt", "--cases", "many"], &["--cases", "whole number"]);
}

#[test]
fn hunt_runs_and_writes_the_smallest_findings() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("found");
    let text = stdout_of(&rhgame(&["hunt", "--cases", "4", "--seed", "5", "--out", out.to_str().unwrap()]));
    assert!(text.contains("hunt --seed 5: "), "{text}");
    assert!(text.contains("cases run"), "{text}");
    assert!(out.is_dir());
    let again = stdout_of(&rhgame(&["hunt", "--cases", "4", "--seed", "5"]));
    let strip = |s: &str| s.lines().filter(|l| !l.contains("wrote")).collect::<Vec<_>>().join("\n");
    assert_eq!(strip(&text), strip(&again), "same seed, same hunt");
}

#[test]
fn the_default_hunt_finds_the_lem3_2_counterexample_and_out_stops_there() {
    let text = stdout_of(&rhgame(&["hunt"]));
    let summary = text.lines().find(|l| l.starts_with("hunt --seed 1: ")).unwrap_or_else(|| panic!("{text}"));
    assert!(summary.contains("2000 cases run"), "{summary}");
    assert!(text.contains("smallest against lem3.2: case "), "{text}");
    let first = text.lines().find(|l| l.starts_with("case ")).unwrap_or_else(|| panic!("{text}"));
    let first_case: usize = first["case ".len()..].split(':').next().unwrap().parse().unwrap();

    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("found");
    let text = stdout_of(&rhgame(&["hunt", "--out", out.to_str().unwrap()]));
    assert!(text.contains(&format!("{} cases run", first_case + 1)), "stops at case {first_case}: {text}");
    assert!(text.contains("stopped at the first contradiction"), "{text}");
    assert_eq!(text.lines().filter(|l| l.starts_with("case ")).count(), 1, "{text}");
    // The file written contradicts lem3.2 when rerun on its own.
    let file = out.join("lem3.2.toml");
    let check = stdout_of(&rhgame(&["analyze", file.to_str().unwrap(), "--check"]));
    assert!(check.lines().any(|l| l.trim_start().starts_with("lem3.2") && l.ends_with("CONTRADICTS")), "{check}");
    // --all runs every case.
    let all = stdout_of(&rhgame(&["hunt", "--cases", "700", "--out", out.to_str().unwrap(), "--all"]));
    assert!(all.contains("700 cases run") && !all.contains("stopped"), "{all}");
}

/// Lines of `text` where a count of 1 takes a plural noun ("1 clusters").
fn plural_slips(text: &str) -> Vec<String> {
    const NOUNS: [&str; 11] = [
        "clusters",
        "contradictions",
        "steps",
        "agents",
        "edges",
        "games",
        "nodes",
        "runs",
        "cases",
        "cells",
        "threads",
    ];
    text.lines()
        .filter(|line| {
            let words: Vec<&str> = line.split(|c: char| !c.is_alphanumeric() && c != '.').collect();
            words.windows(2).any(|w| w[0] == "1" && NOUNS.contains(&w[1]))
        })
        .map(str::to_string)
        .collect()
}

#[test]
fn a_count_of_one_takes_the_singular() {
    let tmp = tempfile::tempdir().unwrap();
    // One edge, K = 1 step, W = 1, rho_A / beta_strong = 1/2: at most 1 cluster.
    let one = write(
        &tmp,
        "one.toml",
        "[graph]\nn = 2\nedges = [[1, 2]]\nweight = 0.2\n[initial]\nx = [1, 0]\n\
         [attacker]\nkappa = 1\nrho = 1\nbeta = 0.5\nbeta_strong = 2\n[defender]\nkappa = 1\nrho = 1\nbeta = 1\n\
         [game]\na = 1\nb = 0\nhorizon = 1\nsteps = 1\ncluster_window = 1\n",
    );
    let text = stdout_of(&rhgame(&["analyze", &one, "--check"]));
    assert!(text.contains("at most 1 cluster at infinite time"), "{text}");
    assert!(text.contains("n = 2 agents, m = 1 edge (complete),"), "{text}");
    let out = tmp.path().join("run");
    let run = stdout_of(&rhgame(&["run", &one, "--out", out.to_str().unwrap()]));
    assert!(run.contains("K = 1 step,") && run.contains("1 game,"), "{run}");
    let hunt = stdout_of(&rhgame(&["hunt", "--cases", "1"]));
    assert!(hunt.contains("1 case run"), "{hunt}");
    let mut all = vec![text, run, hunt];
    for file in every_example() {
        all.push(stdout_of(&rhgame(&["analyze", &file, "--check"])));
    }
    let slips: Vec<String> = all.iter().flat_map(|t| plural_slips(t)).collect();
    assert!(slips.is_empty(), "{slips:#?}");
}

#[test]
fn the_readme_shows_the_report_of_the_gap_example() {
    // The paper's game prints no word about variants: the README's sample
    // is the report as it is.
    let root = examples_dir().join("..");
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let start = readme.find("$ rhgame analyze examples/gap.toml\n").expect("the sample in the README");
    let sample = &readme[start..];
    let sample = &sample[sample.find('\n').unwrap() + 1..];
    let sample = &sample[..sample.find("```").unwrap()];
    let text = stdout_of(&rhgame_in(&root, &["analyze", "examples/gap.toml"]));
    assert_eq!(text, sample);
    // The sample beyond the paper's game: K_4 with the attacker on its own
    // horizon; each line shown is a line of the report.
    let start = readme.find("$ rhgame analyze own-horizon.toml").expect("the sample in the README");
    let sample = &readme[start..];
    let sample = &sample[sample.find('\n').unwrap() + 1..];
    let sample = &sample[..sample.find("```").unwrap()];
    let tmp = tempfile::tempdir().unwrap();
    write(&tmp, "own-horizon.toml", &k4("horizon = 2\n", "", ""));
    let text = stdout_of(&rhgame_in(tmp.path(), &["analyze", "own-horizon.toml"]));
    let lines: Vec<&str> = text.lines().collect();
    for line in sample.lines().filter(|l| l.trim() != "...") {
        assert!(lines.contains(&line), "{line:?} is not in\n{text}");
    }
}

/// A scenario on K_4 (b = 0, h = 1) where every result of the paper
/// applies, with `extra` keys in its sections.
fn k4(attacker: &str, defender: &str, model: &str) -> String {
    format!(
        "[graph]\nn = 4\nkind = \"complete\"\nweight = 0.2\n[initial]\nx = [-1, -0.2, 0.3, 1]\n\
         [attacker]\nkappa = 6\nrho = 6\nbeta = 0.5\nbeta_strong = 1\n{attacker}\
         [defender]\nkappa = 6\nrho = 6\nbeta = 1\n{defender}\
         [game]\na = 1\nb = 0\nhorizon = 1\nperiod = 1\nsteps = 12\n{model}"
    )
}

#[test]
fn variants_and_game_forms_say_what_applies() {
    let tmp = tempfile::tempdir().unwrap();
    let paper = write(&tmp, "paper.toml", &k4("", "", ""));
    let v = json_of(&["analyze", &paper, "--json"]);
    let applies = |v: &Value| -> Vec<bool> {
        let mut out: Vec<bool> = v["conditions"].as_array().unwrap().iter().map(|c| c["applies"] == true).collect();
        out.push(v["cluster_bound"]["applies"] == true);
        out.push(v["recovery_interval"]["applies"] == true);
        out
    };
    assert!(applies(&v).iter().all(|&a| a), "{v}");
    let text = stdout_of(&rhgame(&["analyze", &paper]));
    assert!(!text.contains("beyond the paper's game") && !text.contains("applies here"), "{text}");

    // Each player its own horizon: the shared-game results are not
    // established; lem3.4, lem3.5 and lem1b carry over.
    let own = write(&tmp, "own.toml", &k4("horizon = 2\n", "", ""));
    let v = json_of(&["analyze", &own, "--json"]);
    assert_eq!(v["variants"], serde_json::json!(["non-uniform timing (h_A = 2, T_A = 1; h_D = 1, T_D = 1)"]));
    // lem3.4, lem3, lem3.5, lem3.2, lem1, lem1b, lem5.5, lem2
    assert_eq!(applies(&v), [true, false, true, false, false, true, false, false]);
    let text = stdout_of(&rhgame(&["analyze", &own]));
    assert!(text.contains("h_A = 2, T_A = 1, h_D = 1, T_D = 1, a = 1, b = 0"), "{text}");
    assert!(text.contains("  beyond the paper's game: non-uniform timing"), "{text}");
    assert!(
        text.contains("  lem1     not established for this game: the proof has both players solve one game"),
        "{text}"
    );
    assert!(text.contains("           for reference: kappa_D = 6 >= h_D m beta_D = 1*6*1 = 6"), "{text}");
    assert!(text.contains("           applies here: its proof uses only what the attacker can afford"), "{text}");
    assert!(text.lines().count() <= 40, "{text}");

    // General-sum: the attacker pays for its attacks.
    let paid = write(&tmp, "paid.toml", &k4("cost_weight = 0.5\n", "", ""));
    let v = json_of(&["analyze", &paid, "--json"]);
    assert_eq!(v["zero_sum"], false);
    assert_eq!(applies(&v), [true, true, false, false, true, false, true, true]);
    let lem1b = v["conditions"].as_array().unwrap().iter().find(|c| c["label"] == "lem1b").unwrap().clone();
    assert_eq!(lem1b["holds"], Value::Null);
    assert!(lem1b["reason"].as_str().unwrap().contains("w_A = 0.5"), "{lem1b}");
}

#[test]
fn check_on_a_nonuniform_and_a_general_sum_run_marks_what_does_not_apply() {
    let tmp = tempfile::tempdir().unwrap();
    let cases = [
        (
            "own.toml",
            k4("horizon = 2\n", "horizon = 1\n", ""),
            &["lem3", "lem3.2", "lem1", "lem5.5", "lem6", "lem2"][..],
        ),
        ("paid.toml", k4("cost_weight = 100\n", "", ""), &["lem3.5", "lem3.2", "lem1b"][..]),
        (
            "both.toml",
            k4("horizon = 2\n", "cost_weight = 0.3\n", "[model]\nsupply = \"before_step\"\n"),
            &["lem3", "lem3.2", "lem1", "lem5.5", "lem6", "lem2"][..],
        ),
    ];
    for (name, text, skipped) in cases {
        let file = write(&tmp, name, &text);
        let out = stdout_of(&rhgame(&["analyze", &file, "--check"]));
        assert!(!out.contains("CONTRADICTS"), "{name}:\n{out}");
        for label in skipped {
            let line = format!("    {label:<7} not checked: does not apply because ");
            assert!(out.contains(&line), "{name}: no {line:?} in\n{out}");
        }
        let v = json_of(&["analyze", &file, "--check", "--json"]);
        let items = v["check"].as_array().unwrap();
        let not_checked: Vec<&str> =
            items.iter().filter(|i| i.get("not_checked").is_some()).map(|i| i["label"].as_str().unwrap()).collect();
        assert_eq!(not_checked, skipped, "{name}");
        for i in items.iter().filter(|i| i.get("not_checked").is_some()) {
            assert_eq!(i["agrees"], Value::Null, "{name}: {i}");
        }
        let _: Analysis = serde_json::from_value(v).unwrap();
    }
    // The attacker paying 100 per unit of energy never attacks: the run
    // reaches consensus, which lem3.5 (rho_A / beta_strong = m) would call a
    // contradiction if it applied.
    let file = write(&tmp, "paid.toml", &k4("cost_weight = 100\n", "", ""));
    let out = stdout_of(&rhgame(&["analyze", &file, "--check"]));
    assert!(out.contains("consensus: yes"), "{out}");
    assert!(out.contains("lem3.5  not checked: does not apply because the attacker's cost weight w_A = 100"), "{out}");
}
