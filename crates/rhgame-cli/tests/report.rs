//! `rhgame run --report` and `rhgame report DIR` end to end: the same page
//! for the same run on any thread count, one edge element per edge, and
//! bad run directories refused (exit status 2, the file named, nothing
//! written).

use crate::common;

use common::{example, rhgame};

use std::path::Path;

fn ok(o: &std::process::Output) {
    assert!(o.status.success(), "exit {:?}: {}", o.status.code(), String::from_utf8_lossy(&o.stderr));
}

fn run_with_report(scenario: &str, out: &Path, threads: &str) {
    ok(&rhgame(&["run", scenario, "--out", out.to_str().unwrap(), "--report", "--quiet", "--threads", threads]));
}

/// The names of the files in `dir`, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> =
        std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    names
}

#[test]
fn report_of_a_run_directory_is_the_report_of_the_run() {
    let tmp = tempfile::tempdir().unwrap();
    for name in ["path4.toml", "private-types.toml"] {
        let (one, two) = (tmp.path().join(format!("{name}-1")), tmp.path().join(format!("{name}-2")));
        run_with_report(&example(name), &one, "1");
        run_with_report(&example(name), &two, "3");
        let html = std::fs::read(one.join("report.html")).unwrap();
        assert_eq!(html, std::fs::read(two.join("report.html")).unwrap(), "{name}: the same on 1 and 3 threads");
        let elsewhere = tmp.path().join(format!("{name}.html"));
        ok(&rhgame(&["report", one.to_str().unwrap(), "--out", elsewhere.to_str().unwrap()]));
        assert_eq!(std::fs::read(&elsewhere).unwrap(), html, "{name}: rhgame report DIR --out FILE");
        std::fs::remove_file(two.join("report.html")).unwrap();
        ok(&rhgame(&["report", two.to_str().unwrap()]));
        assert_eq!(std::fs::read(two.join("report.html")).unwrap(), html, "{name}: rhgame report DIR");
        let text = String::from_utf8(html).unwrap();
        let summary: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(one.join("summary.json")).unwrap()).unwrap();
        let m = usize::try_from(summary["m"].as_u64().unwrap()).unwrap();
        assert_eq!(text.matches("<g class=\"edge\" data-edge=\"").count(), m, "{name}");
        assert!(text.contains("id=\"step\""));
    }
}

#[test]
fn a_run_without_report_writes_none() {
    let tmp = tempfile::tempdir().unwrap();
    ok(&rhgame(&["run", &example("path4.toml"), "--out", tmp.path().to_str().unwrap(), "--quiet"]));
    assert!(!tmp.path().join("report.html").exists());
}

/// Runs `rhgame report` on `dir`, expecting exit status 2 with every one
/// of `needles` in the message and nothing written.
fn refused(dir: &Path, needles: &[&str]) {
    let before = dir.is_dir().then(|| listing(dir));
    let out = dir.with_extension("html");
    let o = rhgame(&["report", dir.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{}: {err}", dir.display());
    for needle in needles {
        assert!(err.contains(needle), "no {needle:?} in: {err}");
    }
    assert!(!out.exists(), "{} written", out.display());
    assert_eq!(dir.is_dir().then(|| listing(dir)), before, "files changed in {}", dir.display());
    // Without --out, nothing is written into the directory either.
    let o = rhgame(&["report", dir.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(dir.is_dir().then(|| listing(dir)), before);
}

#[test]
fn bad_run_directories_exit_2_and_write_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let root = tmp.path();
    refused(&root.join("missing"), &["missing: not a directory"]);

    let empty = root.join("empty");
    std::fs::create_dir(&empty).unwrap();
    refused(&empty, &["neither a run directory (no summary.json", "nor a sweep directory (no sweep.json"]);

    // A scenario of our own, so that it can change or go.
    let scenario = root.join("s.toml");
    std::fs::copy(example("path4.toml"), &scenario).unwrap();
    let run = root.join("run");
    run_with_report(scenario.to_str().unwrap(), &run, "2");
    std::fs::remove_file(run.join("report.html")).unwrap();

    let text = std::fs::read_to_string(&scenario).unwrap();
    std::fs::write(
        &scenario,
        text.replace("n = 4\n", "n = 5\n").replace("x = [1.0, 0.75, 0.75, -1.0]", "x = [1.0, 0.75, 0.75, -1.0, 0.0]"),
    )
    .unwrap();
    refused(&run, &["summary.json: the run has n = 4 agents and m = 3 edges", "now has n = 5 and m = 4"]);
    std::fs::remove_file(&scenario).unwrap();
    refused(&run, &["s.toml", "cannot read scenario file"]);
    std::fs::write(&scenario, text).unwrap();

    let steps = std::fs::read_to_string(run.join("steps.csv")).unwrap();
    std::fs::write(run.join("steps.csv"), steps.replacen("\n0,", "\n0,9-9 ", 1)).unwrap();
    refused(&run, &["steps.csv: line 2, column `strong`: `9-9` is not an edge of the scenario's graph"]);
    std::fs::write(run.join("steps.csv"), &steps).unwrap();

    std::fs::write(run.join("summary.json"), "{\"n\": 4}").unwrap();
    refused(&run, &["summary.json: not the summary.json of a run"]);

    std::fs::remove_file(run.join("trajectory.csv")).unwrap();
    refused(&run, &["trajectory.csv: not found"]);
}
