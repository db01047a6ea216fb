//! `rhgame sweep --case-reports` and `rhgame report` on a sweep directory
//! end to end: the case directories are those of a plain `rhgame run` of
//! their scenario.toml, on any thread count and after a resume; the sweep
//! page embeds aggregate.csv exactly and links the case reports written;
//! bad lists and directories of neither kind exit 2 and write nothing.

use crate::common;

use std::path::{Path, PathBuf};

use common::{examples_dir, rhgame, rhgame_in};

fn ok(o: &std::process::Output) -> String {
    assert!(o.status.success(), "exit {:?}: {}", o.status.code(), String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// A 3 x 2 sweep of path4 with 2 initial states per point (12 cases).
fn sweep_file(dir: &Path) -> PathBuf {
    let base = examples_dir().join("path4.toml");
    let text = format!(
        "base = {:?}\n[axes]\n\"game.a\" = [0.0, 0.5, 1.0]\n\"attacker.rho\" = [1.0, 2.5]\n\
         [derive]\n\"game.b\" = \"1 - game.a\"\n\
         [initial_states]\ncount = 2\nlow = -1.0\nhigh = 1.0\nseed = 4\n",
        base.display().to_string()
    );
    let path = dir.join("s.sweep.toml");
    std::fs::write(&path, text).unwrap();
    path
}

fn sweep(file: &Path, out: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["sweep", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"];
    args.extend_from_slice(extra);
    rhgame(&args)
}

/// The names of the files in `dir`, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> =
        std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    names
}

/// A file's bytes; summary.json without the solver's wall-clock seconds
/// (the one value that differs between two runs).
fn content(path: &Path) -> Vec<u8> {
    let bytes = std::fs::read(path).unwrap();
    if path.file_name().is_some_and(|n| n == "summary.json") {
        let mut v: serde_json::Value = serde_json::from_slice(&bytes).unwrap();
        v["solver"]["seconds"] = 0.into();
        return v.to_string().into_bytes();
    }
    bytes
}

/// Asserts that the directories `a` and `b` hold the same files.
fn same_dirs(a: &Path, b: &Path) {
    assert_eq!(listing(a), listing(b), "{} vs {}", a.display(), b.display());
    for name in listing(a) {
        assert!(content(&a.join(&name)) == content(&b.join(&name)), "{name}: {} vs {}", a.display(), b.display());
    }
}

#[test]
fn case_reports_are_plain_runs_of_their_scenario_on_any_thread_count() {
    let tmp = tempfile::tempdir().unwrap();
    let file = sweep_file(tmp.path());
    let (one, two) = (tmp.path().join("one"), tmp.path().join("two"));
    let said = ok(&sweep(&file, &one, &["--case-reports", "7,0,3", "--threads", "1"]));
    assert!(said.contains("case reports: 3 of 3 written"), "{said}");
    ok(&sweep(&file, &two, &["--case-reports", "0, 3,7", "--threads", "2"]));
    assert_eq!(listing(&one.join("cases")), ["0", "3", "7"]);
    let cases = std::fs::read_to_string(one.join("cases.csv")).unwrap();
    for case in ["0", "3", "7"] {
        let dir = one.join("cases").join(case);
        same_dirs(&dir, &two.join("cases").join(case));
        // The case's own initial state is in its scenario.
        let row = cases.lines().find(|l| l.split(',').next() == Some(case)).unwrap();
        let scenario = std::fs::read_to_string(dir.join("scenario.toml")).unwrap();
        let steps = std::fs::read_to_string(dir.join("trajectory.csv")).unwrap();
        let x0: Vec<f64> = steps.lines().nth(1).unwrap().split(',').skip(1).map(|v| v.parse().unwrap()).collect();
        assert!(x0.iter().all(|x| scenario.contains(&x.to_string())), "{case}: {x0:?} in {scenario}");
        let column = cases.lines().next().unwrap().split(',').position(|c| c == "total_applied_utility").unwrap();
        let utility = row.split(',').nth(column).unwrap();
        let summary: serde_json::Value =
            serde_json::from_slice(&std::fs::read(dir.join("summary.json")).unwrap()).unwrap();
        assert_eq!(summary["total_applied_utility"].as_f64(), utility.parse().ok(), "case {case}: cases.csv's total");
        // A plain run of the scenario there writes the same files.
        let plain = tmp.path().join(format!("plain-{case}"));
        std::fs::create_dir(&plain).unwrap();
        std::fs::copy(dir.join("scenario.toml"), plain.join("scenario.toml")).unwrap();
        ok(&rhgame_in(&plain, &["run", "scenario.toml", "--out", ".", "--report", "--quiet"]));
        same_dirs(&dir, &plain);
        // And `rhgame report` on the case directory gives its report again.
        let again = tmp.path().join(format!("again-{case}.html"));
        ok(&rhgame(&["report", dir.to_str().unwrap(), "--out", again.to_str().unwrap()]));
        assert!(std::fs::read(&again).unwrap() == std::fs::read(dir.join("report.html")).unwrap(), "case {case}");
    }

    // Resuming writes the missing case directories, and only those.
    std::fs::remove_dir_all(one.join("cases").join("3")).unwrap();
    std::fs::remove_file(one.join("cases").join("7").join("report.html")).unwrap();
    let kept = std::fs::read(one.join("cases").join("0").join("steps.csv")).unwrap();
    let said = ok(&sweep(&file, &one, &["--case-reports", "0,3,7"]));
    assert!(said.contains("ran 0 cases") && said.contains("case reports: 2 of 3 written"), "{said}");
    for case in ["0", "3", "7"] {
        same_dirs(&one.join("cases").join(case), &two.join("cases").join(case));
    }
    assert_eq!(std::fs::read(one.join("cases").join("0").join("steps.csv")).unwrap(), kept);
}

/// The JSON a sweep page embeds.
fn embedded(html: &str) -> serde_json::Value {
    let start = "<script type=\"application/json\" id=\"sweep-data\">";
    let json = html.split_once(start).expect("the page's data").1.split_once("</script>").unwrap().0;
    serde_json::from_str(json).unwrap()
}

#[test]
fn the_sweep_page_embeds_the_aggregate_and_links_the_case_reports() {
    let tmp = tempfile::tempdir().unwrap();
    let file = sweep_file(tmp.path());
    let out = tmp.path().join("out");
    ok(&sweep(&file, &out, &["--case-reports", "first"]));
    assert_eq!(listing(&out.join("cases")), ["0", "10", "2", "4", "6", "8"], "state 0 of each of 6 points");
    ok(&rhgame(&["report", out.to_str().unwrap()]));
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    let elsewhere = tmp.path().join("elsewhere").join("page.html");
    std::fs::create_dir(elsewhere.parent().unwrap()).unwrap();
    ok(&rhgame(&["report", out.to_str().unwrap(), "--out", elsewhere.to_str().unwrap()]));
    let json = embedded(&html);

    let text = std::fs::read_to_string(out.join("aggregate.csv")).unwrap();
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let header: Vec<String> = reader.headers().unwrap().iter().map(str::to_string).collect();
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    let cell = |row: &csv::StringRecord, name: &str| row[header.iter().position(|h| h == name).unwrap()].to_string();
    let results: Vec<&str> = header.iter().filter_map(|h| h.strip_suffix("_mean")).collect();
    let names: Vec<&str> = json["results"].as_array().unwrap().iter().map(|r| r["name"].as_str().unwrap()).collect();
    assert_eq!(names, results, "every result column of aggregate.csv");
    let axes: Vec<&str> = json["axes"].as_array().unwrap().iter().map(|a| a["name"].as_str().unwrap()).collect();
    assert_eq!(axes, ["game.a", "attacker.rho", "game.b"]);
    let points = json["points"].as_array().unwrap();
    assert_eq!(points.len(), rows.len());
    let mut linked = Vec::new();
    for (row, point) in rows.iter().zip(points) {
        assert_eq!(point["point"].to_string(), cell(row, "point"));
        assert_eq!(point["cases"].to_string(), cell(row, "cases"));
        let values: Vec<String> = axes.iter().map(|a| cell(row, a)).collect();
        assert_eq!(point["values"], serde_json::json!(values));
        for (i, name) in results.iter().enumerate() {
            for (j, stat) in ["mean", "std", "min", "max"].iter().enumerate() {
                let file: f64 = cell(row, &format!("{name}_{stat}")).parse().unwrap();
                let page = point["stats"][i][j].as_f64().unwrap();
                assert_eq!(page.to_bits(), file.to_bits(), "point {}: {name}_{stat}", cell(row, "point"));
            }
        }
        for link in point["reports"].as_array().unwrap() {
            let href = link["href"].as_str().unwrap();
            let case = link["case"].as_u64().unwrap();
            assert_eq!(href, format!("cases/{case}/report.html"));
            assert!(out.join(href).is_file(), "{href}");
            assert_eq!(case / 2, point["point"].as_u64().unwrap(), "case {case} at its point");
            linked.push(case);
        }
    }
    assert_eq!(linked, [0, 2, 4, 6, 8, 10]);
    // Written elsewhere, the page links the same reports from there.
    let other = embedded(&std::fs::read_to_string(&elsewhere).unwrap());
    let href = other["points"][0]["reports"][0]["href"].as_str().unwrap();
    assert_eq!(href, "../out/cases/0/report.html");
    assert!(elsewhere.parent().unwrap().join(href).is_file());
    // The sweep file's text and the summary are shown.
    assert!(html.contains("[initial_states]") && html.contains("6 grid points x 2 initial states = 12 cases"));
}

#[test]
fn bad_case_report_lists_exit_2_before_anything_is_written() {
    let tmp = tempfile::tempdir().unwrap();
    let file = sweep_file(tmp.path());
    let many: Vec<String> = (0..1001).map(|c| c.to_string()).collect();
    let many = many.join(",");
    for bad in ["", "x", "1,,2", "3,", "-1", "12", "0,99", many.as_str()] {
        let out = tmp.path().join("out");
        let o = sweep(&file, &out, &[&format!("--case-reports={bad}")]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{bad:?}: {err}");
        assert!(err.contains("--case-reports"), "{bad:?}: {err}");
        assert!(!out.exists(), "{bad:?}: {} written", out.display());
    }
    let o = sweep(&file, &tmp.path().join("out"), &["--case-reports", "12"]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("there is no case 12; the sweep's cases are 0 to 11"));
}

#[test]
fn report_refuses_directories_of_neither_kind_and_shards() {
    let tmp = tempfile::tempdir().unwrap();
    let empty = tmp.path().join("empty");
    std::fs::create_dir(&empty).unwrap();
    let o = rhgame(&["report", empty.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("neither a run directory (no summary.json") && err.contains("no sweep.json"), "{err}");
    assert_eq!(listing(&empty), Vec::<String>::new());

    let file = sweep_file(tmp.path());
    let shard = tmp.path().join("shard");
    ok(&sweep(&file, &shard, &["--shard", "0/2"]));
    let before = listing(&shard);
    let o = rhgame(&["report", shard.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("holds shard 0/2") && err.contains("rhgame merge"), "{err}");
    assert_eq!(listing(&shard), before, "nothing written");
}
