//! `rhgame run` on scenarios with private types (docs/MODEL.md,
//! "Incomplete information"): the belief columns and fields, the beliefs
//! plot, the same seed giving the same files, and the refusals.

use crate::common;

use common::{example, rhgame};

use std::path::Path;

fn run(scenario: &str, out: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["run", scenario, "--out", out.to_str().unwrap()];
    args.extend_from_slice(extra);
    rhgame(&args)
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn a_run_with_types_reports_beliefs_and_draws_them() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("types");
    let o = run(&example("private-types.toml"), &out, &[]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8(o.stdout).unwrap();
    assert!(stdout.contains("types: defender weak (true) 0.90 -> "), "{stdout}");

    let steps = read(&out.join("steps.csv"));
    let header: Vec<&str> = steps.lines().next().unwrap().split(',').collect();
    assert_eq!(&header[header.len() - 2..], ["belief_defender_weak", "belief_defender_strong"]);
    for row in steps.lines().skip(1) {
        let cols: Vec<f64> = row.split(',').rev().take(2).map(|v| v.parse().unwrap()).collect();
        assert!((cols[0] + cols[1] - 1.0).abs() < 1e-9, "{row}");
        assert!(cols[1] > 0.0, "the true type's belief is never 0: {row}");
    }

    let summary: serde_json::Value = serde_json::from_str(&read(&out.join("summary.json"))).unwrap();
    assert_eq!(summary["seed"], 0);
    assert_eq!(summary["types"]["defender"]["true"], "weak");
    assert_eq!(summary["types"]["defender"]["types"][0]["prior"], 0.9);
    assert_eq!(summary["games"][0]["belief"]["defender"]["weak"], 0.9);
    assert!(summary["games"][0]["value"].as_f64().is_some());
    assert!(summary["types"].get("attacker").is_none(), "the attacker has no types");

    let svg = read(&out.join("beliefs.svg"));
    assert!(svg.contains("defender weak") && svg.contains("defender strong"), "legend of beliefs.svg");

    // The same seed, the same files; the run depends on nothing else.
    let again = tmp.path().join("again");
    assert!(run(&example("private-types.toml"), &again, &["--threads", "1"]).status.success());
    for f in ["steps.csv", "trajectory.csv", "beliefs.svg"] {
        assert_eq!(read(&out.join(f)), read(&again.join(f)), "{f}");
    }
}

#[test]
fn types_are_refused_where_they_are_not_covered() {
    let tmp = tempfile::tempdir().unwrap();
    let text = read(Path::new(&example("private-types.toml")));
    for (change, key) in [
        (text.replace("prior = 0.1", "prior = 0.2"), "defender.types"),
        (text.replace("[game]\n", "[game]\nsolver = \"brute\"\n"), "game.solver"),
        (text.replace("type = \"weak\"", "type = \"average\""), "defender.type"),
    ] {
        let file = tmp.path().join("bad.toml");
        std::fs::write(&file, change).unwrap();
        let out = tmp.path().join("bad-out");
        let o = run(file.to_str().unwrap(), &out, &[]);
        assert_eq!(o.status.code(), Some(2));
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(stderr.contains(key) && stderr.contains("bad.toml"), "{key}: {stderr}");
        assert!(!out.exists(), "nothing written");
    }
}

#[test]
fn a_game_with_types_over_the_node_budget_is_refused_before_it_is_built() {
    let tmp = tempfile::tempdir().unwrap();
    let text = read(Path::new(&example("private-types.toml"))).replace("[game]\n", "[game]\nmax_nodes = 20\n");
    let file = tmp.path().join("small.toml");
    std::fs::write(&file, text).unwrap();
    let out = tmp.path().join("out");
    let o = run(file.to_str().unwrap(), &out, &[]);
    assert!(!o.status.success());
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(stderr.contains("game 1"), "{stderr}");
    assert!(stderr.contains("the public tree of the game with private types"), "{stderr}");
    assert!(stderr.contains("game.max_nodes = 20"), "{stderr}");
    assert!(!out.exists(), "nothing written");
}
