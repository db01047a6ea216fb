//! `rhgame reproduce` end to end: each experiment writes its CSV data and
//! its figures, the data obey what the paper's own theory guarantees
//! (lem1: a rich defender recovers every normal attack; lem3.5: with
//! rho_A / beta_strong >= |E| every agent is its own cluster; the energy
//! budget), the files are the same bytes on every run and thread count,
//! and bad arguments exit with status 2.

mod common;

use common::{rhgame, rhgame_in};

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Output;

fn examples() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/paper").display().to_string()
}

fn ok(o: &Output) {
    assert!(
        o.status.success(),
        "status {:?}\nstdout: {}\nstderr: {}",
        o.status,
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

/// `rhgame reproduce NAMES --quick --out OUT --examples examples/paper EXTRA`.
fn reproduce(names: &[&str], out: &Path, extra: &[&str]) -> Output {
    let examples = examples();
    let mut args = vec!["reproduce"];
    args.extend_from_slice(names);
    args.extend_from_slice(&["--quick", "--out", out.to_str().unwrap(), "--examples", &examples]);
    args.extend_from_slice(extra);
    rhgame(&args)
}

/// A CSV file as rows of column name -> value.
fn csv(path: &Path) -> Vec<BTreeMap<String, String>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(str::to_string).collect();
    lines
        .map(|line| {
            let cells: Vec<&str> = line.split(',').collect();
            assert_eq!(cells.len(), header.len(), "{}: {line}", path.display());
            header.iter().cloned().zip(cells.iter().map(|c| (*c).to_string())).collect()
        })
        .collect()
}

fn f(row: &BTreeMap<String, String>, key: &str) -> f64 {
    row[key].parse().unwrap_or_else(|_| panic!("{key} = {:?} is not a number", row[key]))
}

/// Every file of a directory tree: relative path -> bytes.
fn files(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else {
                out.insert(path.strip_prefix(dir).unwrap().to_path_buf(), std::fs::read(&path).unwrap());
            }
        }
    }
    out
}

fn assert_figure(dir: &Path, name: &str) {
    let svg = std::fs::read_to_string(dir.join(format!("{name}.svg"))).unwrap();
    assert!(svg.starts_with("<svg"), "{name}.svg");
    let png = std::fs::read(dir.join(format!("{name}.png"))).unwrap();
    assert!(png.starts_with(b"\x89PNG"), "{name}.png");
}

#[test]
fn gap_writes_its_table_and_figures_and_obeys_the_theory() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("repro");
    let o = reproduce(&["gap"], &out, &[]);
    ok(&o);
    let dir = out.join("gap");
    let rows = csv(&dir.join("table.csv"));
    let ratios: Vec<&str> = rows.iter().map(|r| r["ratio"].as_str()).collect();
    assert_eq!(ratios, ["1", "1.1", "1.2", "1.4", "1.8", "2", "4"]);
    for r in &rows {
        let ratio = f(r, "ratio");
        // lem1: the defender (kappa_D = rho_D = m beta_D) is rich at every
        // step and recovers every normal attack.
        assert_eq!(r["normal_attacks"], r["recoveries"], "{r:?}");
        // The energy budget at the last step, k = 19: strong attacks cost 1.
        assert!(f(r, "strong_attacks") + 0.5 * f(r, "normal_attacks") <= ratio * 20.0 + 1e-9, "{r:?}");
        assert_eq!(r["lambda"], "1");
        assert_eq!(r["m"], "4");
        assert_eq!(r["lem3_necessary_holds"], "1");
        let clusters = f(r, "clusters_by_links");
        assert!((1.0..=4.0).contains(&clusters));
        assert_eq!(r["consensus"] == "1", r["clusters_by_links"] == "1");
        if ratio >= 4.0 {
            // lem3.5: every edge is cut at every step, the states never move.
            assert_eq!(r["lem3_5_sufficient_holds"], "1");
            assert_eq!(r["clusters_by_links"], "4");
            assert_eq!(r["z_20"], "1875", "z of x0 = [-5, 0, -20, 10]");
            assert_eq!(r["cut_every_step_of_last_10"], "1-2 2-3 2-4 3-4");
            assert_eq!(r["strong_attacks"], "80");
        } else {
            assert_eq!(r["lem3_5_sufficient_holds"], "0");
            assert!(f(r, "z_20") < 1875.0);
        }
    }
    let traj = csv(&dir.join("trajectories.csv"));
    assert_eq!(traj.len(), 7 * 21);
    assert_eq!(traj[0]["x3"], "-20");
    for r in ["1", "1.1", "1.2", "1.4", "1.8", "2", "4"] {
        assert_figure(&dir, &format!("states-r{r}"));
        assert_figure(&dir, &format!("edges-r{r}"));
    }
    let report = std::fs::read_to_string(out.join("REPRODUCTION.md")).unwrap();
    assert!(report.contains("## gap"), "{report}");
    assert!(report.contains("**Verdict: "), "{report}");
    assert!(report.contains("(gap/states-r1.4.png)"), "{report}");
    assert!(!report.contains("## weights"));
}

#[test]
fn gap_and_weights_give_the_same_bytes_on_every_run() {
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    ok(&reproduce(&["gap", "weights"], &a, &[]));
    ok(&reproduce(&["weights", "gap"], &b, &["--threads", "1"]));
    let (fa, fb) = (files(&a), files(&b));
    assert_eq!(fa.keys().collect::<Vec<_>>(), fb.keys().collect::<Vec<_>>());
    for (name, bytes) in &fa {
        if name.ends_with("REPRODUCTION.md") {
            continue; // holds the run time
        }
        assert!(bytes == &fb[name], "{} differs between two runs", name.display());
    }
    assert!(fa.keys().any(|k| k.ends_with("weights/sweep.csv")));
    assert!(fa.keys().any(|k| k.ends_with("weights/z20.svg")));
}

#[test]
fn the_built_in_experiment_files_run_from_any_directory() {
    let tmp = tempfile::tempdir().unwrap();
    let elsewhere = tmp.path().join("elsewhere");
    std::fs::create_dir(&elsewhere).unwrap();
    let (built_in, given) = (tmp.path().join("built-in"), tmp.path().join("given"));
    // No examples/ below the working directory: the built-in copies are used.
    let o = rhgame_in(&elsewhere, &["reproduce", "gap", "--quick", "--quiet", "--out", built_in.to_str().unwrap()]);
    ok(&o);
    assert!(o.stderr.is_empty(), "--quiet: {}", String::from_utf8_lossy(&o.stderr));
    ok(&reproduce(&["gap"], &given, &[]));
    let (a, b) = (files(&built_in), files(&given));
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    for (name, bytes) in &a {
        if !name.ends_with("REPRODUCTION.md") {
            assert!(bytes == &b[name], "{} differs between the built-in and the repository's files", name.display());
        }
    }
}

#[test]
fn weights_marks_a_critical_a_and_shows_the_panels() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("repro");
    ok(&reproduce(&["weights"], &out, &[]));
    let dir = out.join("weights");
    let rows = csv(&dir.join("sweep.csv"));
    assert_eq!(rows.len(), 21);
    assert_eq!(rows[7]["a"], "0.35");
    assert_eq!(rows[7]["b"], "0.65");
    for r in &rows {
        assert!(f(r, "neg_sum_c") >= 0.0, "c <= 0 at every step");
        assert!(f(r, "z_20") >= 0.0);
    }
    for name in ["states-a0.1", "edges-a0.1", "states-a0.9", "edges-a0.9", "z20", "sum-c"] {
        assert_figure(&dir, name);
    }
    let z20 = std::fs::read_to_string(dir.join("z20.svg")).unwrap();
    assert!(z20.contains("critical a in ("), "the jump is marked");
    let crit = csv(&dir.join("critical-a-by-aij.csv"));
    assert_eq!(crit.len(), 8);
    assert_eq!(csv(&dir.join("aij.csv")).len(), 8 * 21);
}

#[test]
fn horizon_and_period_quick_are_the_same_on_one_and_two_threads() {
    let tmp = tempfile::tempdir().unwrap();
    let (one, two) = (tmp.path().join("one"), tmp.path().join("two"));
    ok(&reproduce(&["horizon", "period"], &one, &["--threads", "1"]));
    ok(&reproduce(&["horizon", "period"], &two, &["--threads", "2"]));
    let (a, b) = (files(&one), files(&two));
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    for (name, bytes) in &a {
        let ext = name.extension().and_then(|e| e.to_str()).unwrap_or("");
        if ext == "csv" || ext == "svg" {
            assert!(bytes == &b[name], "{} differs between 1 and 2 threads", name.display());
        }
    }

    for exp in ["horizon", "period"] {
        let dir = one.join(exp);
        let attacks = csv(&dir.join("attacks.csv"));
        assert_eq!(attacks.len(), 12, "2 readings x 2 graphs x 3 values");
        for r in &attacks {
            assert_eq!(r["cases"], "50", "--quick runs 50 initial states");
            // The attacker's budget by k = 19: kappa_A + 19 rho_A = 27.9.
            let spent = f(r, "mean_strong_k19") * f(r, "beta_strong") + f(r, "mean_normal_k19") * f(r, "beta");
            assert!(spent <= 27.9 + 1e-9, "{r:?}");
            assert!(f(r, "mean_strong_k19") >= f(r, "mean_strong_k9"));
            assert!(f(r, "mean_normal_k19") >= f(r, "mean_normal_k9"));
        }
        let cum = csv(&dir.join("mean-cumulative-utility.csv"));
        assert_eq!(cum.len(), 12 * 20);
        assert_figure(&dir, "utility-bs1");
        assert_figure(&dir, "utility-bs2");
    }
    let tab2 = csv(&one.join("horizon/tab2.csv"));
    for r in &tab2 {
        assert_ne!(r["strong_set_k0_h2"], r["strong_set_k0_h3"], "tab2 lists only states whose S_0 differ");
    }
    let report = std::fs::read_to_string(one.join("REPRODUCTION.md")).unwrap();
    assert!(report.contains("Table tab3, path graph"), "{report}");
    assert!(report.contains("| (1, 1) |"), "tab3 has the horizon rows when both run");
    assert!(report.contains("Both experiments (Secs. 8.2.1 and 8.2.2) together"), "{report}");
}

#[test]
fn clusters_quick_has_every_agent_apart_where_lem3_5_holds() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("repro");
    ok(&reproduce(&["clusters"], &out, &[]));
    let dir = out.join("clusters");
    let cells = csv(&dir.join("cells.csv"));
    assert_eq!(cells.len(), 7 * 6, "|E| = 4..10 by the odd ratios 1..11");
    for c in &cells {
        let (m, ratio, clusters) = (f(c, "edges"), f(c, "ratio"), f(c, "clusters_by_links"));
        assert!((1.0..=5.0).contains(&clusters), "{c:?}");
        if ratio >= m {
            assert_eq!(c["clusters_by_links"], "5", "lem3.5 at |E| = {m}, ratio {ratio}");
        }
    }
    // lambda of the most connected graphs: floor(2 |E| / n).
    let lambda: Vec<(String, String)> =
        cells.iter().filter(|c| c["ratio"] == "1").map(|c| (c["edges"].clone(), c["lambda"].clone())).collect();
    let want = [("4", "1"), ("5", "2"), ("6", "2"), ("7", "2"), ("8", "3"), ("9", "3"), ("10", "4")];
    assert_eq!(lambda, want.map(|(a, b)| (a.to_string(), b.to_string())));
    assert_figure(&dir, "heatmap");
    let svg = std::fs::read_to_string(dir.join("heatmap.svg")).unwrap();
    assert!(svg.contains("lem3.5: rho_A/beta_strong = |E|"), "the overlay is in the legend");
}

#[test]
fn an_unknown_experiment_is_refused_with_the_valid_names() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("repro");
    let o = reproduce(&["gap", "clustrs"], &out, &[]);
    assert_eq!(o.status.code(), Some(2), "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("unknown experiment `clustrs`"), "{err}");
    assert!(err.contains("gap, weights, initial, clusters, horizon, period (or all)"), "{err}");
    assert!(!out.exists(), "nothing is written");
}

#[test]
fn bad_arguments_exit_with_status_2_and_write_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("repro");
    let docs = tmp.path().join("docs");
    let o = reproduce(&["gap"], &out, &["--docs", docs.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--docs"), "{}", String::from_utf8_lossy(&o.stderr));
    let o = rhgame(&[
        "reproduce",
        "gap",
        "--out",
        out.to_str().unwrap(),
        "--examples",
        tmp.path().join("nope").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--examples"), "{}", String::from_utf8_lossy(&o.stderr));
    let o = reproduce(&["gap"], &out, &["--threads", "0"]);
    assert_eq!(o.status.code(), Some(2));
    // A directory without the experiment's files.
    std::fs::create_dir(tmp.path().join("empty")).unwrap();
    let o = rhgame(&[
        "reproduce",
        "gap",
        "--out",
        out.to_str().unwrap(),
        "--examples",
        tmp.path().join("empty").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stderr).contains("gap.sweep.toml"));
    assert!(!out.exists() && !docs.exists());
}
