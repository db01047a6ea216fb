//! `rhgame reproduce` end to end: each experiment writes its CSV data and
//! its figures, the data obey what the paper's own theory guarantees
//! (lem1: a rich defender recovers every normal attack; lem3.5: with
//! rho_A / beta_strong >= |E| every agent is its own cluster; the energy
//! budget under each reading of the energy supply; with h_A = h_D the
//! non-uniform game is the uniform one), the files are the same bytes on
//! every run and thread count, a reading given with `--reading` is laid
//! over the experiments, and bad arguments exit with status 2.

use crate::common;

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
    let mut reader = csv::Reader::from_path(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let header: Vec<String> = reader.headers().unwrap().iter().map(str::to_string).collect();
    reader
        .records()
        .map(|record| {
            let record = record.unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            assert_eq!(record.len(), header.len(), "{}: {record:?}", path.display());
            header.iter().cloned().zip(record.iter().map(str::to_string)).collect()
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
    let readings: Vec<&str> = rows.iter().map(|r| r["reading"].as_str()).step_by(7).collect();
    assert_eq!(
        readings,
        [
            "defaults",
            "model.supply = before_step",
            "model.attacker_ties = spend_at_end",
            "model.supply = before_step, model.attacker_ties = spend_at_end"
        ]
    );
    for chunk in rows.chunks(7) {
        let ratios: Vec<&str> = chunk.iter().map(|r| r["ratio"].as_str()).collect();
        assert_eq!(ratios, ["1", "1.1", "1.2", "1.4", "1.8", "2", "4"]);
    }
    for r in &rows {
        let ratio = f(r, "ratio");
        // lem1: the defender (kappa_D = rho_D = m beta_D) is rich at every
        // step and recovers every normal attack.
        assert_eq!(r["normal_attacks"], r["recoveries"], "{r:?}");
        // The energy budget by the last step, k = 19 (strong attacks cost 1,
        // kappa_A = rho_A = ratio): kappa_A + 19 rho_A, and one supply more
        // when it arrives before the step's actions.
        let supplies = if r["reading"].contains("before_step") { 20.0 } else { 19.0 };
        assert!(f(r, "strong_attacks") + 0.5 * f(r, "normal_attacks") <= ratio * (1.0 + supplies) + 1e-9, "{r:?}");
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
    assert_eq!(traj.len(), 4 * 7 * 21, "4 readings, 7 ratios, x[0..=20]");
    assert_eq!(traj[0]["x3"], "-20");
    for r in ["1", "1.1", "1.2", "1.4", "1.8", "2", "4"] {
        assert_figure(&dir, &format!("states-r{r}"));
        assert_figure(&dir, &format!("edges-r{r}"));
    }
    let report = std::fs::read_to_string(out.join("REPRODUCTION.md")).unwrap();
    assert!(report.contains("## gap"), "{report}");
    assert!(report.contains("**Verdict: "), "{report}");
    assert!(report.contains("(gap/states-r1.4.png)"), "{report}");
    assert!(report.contains("## Readings"), "{report}");
    assert!(!report.contains("## weights"));
    // The copy in the user's directory tells them the command they have,
    // not the developers' one.
    assert!(report.contains("rhgame reproduce all --out repro"), "{report}");
    assert!(!report.contains("cargo ") && !report.contains("--docs"), "{report}");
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
        // 4 readings of the model x 2 of beta x 2 graphs x 3 values; period
        // adds the rows h = 1, 2 of Table tab3 (path) under each, and its
        // tab3 calibration (one beta, 2 x 3 + 2 groups).
        let groups = if exp == "period" { 4 * 12 + 4 * 2 * 2 + 8 } else { 4 * 12 };
        assert_eq!(attacks.len(), groups);
        for r in &attacks {
            assert_eq!(r["cases"], "50", "--quick runs 50 initial states");
            // The attacker's budget by k = 19: kappa_A + 19 rho_A = 27.9,
            // 29 when the supply arrives before the step's actions, 28 with
            // the tab3 calibration's kappa_A = 7.1.
            let budget = if r["reading"].contains("before_step") {
                29.0
            } else if r["reading"].contains("attacker.kappa = 7.1") {
                28.0
            } else {
                27.9
            };
            let spent = f(r, "mean_strong_k19") * f(r, "beta_strong") + f(r, "mean_normal_k19") * f(r, "beta");
            assert!(spent <= budget + 1e-9, "{r:?}");
            assert!(f(r, "mean_strong_k19") >= f(r, "mean_strong_k9"));
            assert!(f(r, "mean_normal_k19") >= f(r, "mean_normal_k9"));
        }
        let cum = csv(&dir.join("mean-cumulative-utility.csv"));
        assert_eq!(cum.len(), groups * 20);
        for bs in ["bs1", "bs2"] {
            for tag in ["", "-before-step", "-spend-at-end", "-before-step-spend-at-end"] {
                assert_figure(&dir, &format!("utility-{bs}{tag}"));
            }
        }
    }
    assert_figure(&one.join("period"), "utility-bs2-tab3");
    // Table tab3 beside rhgame's: 20 numbers per reading, the paper's as
    // printed, and every one within 0.05 under the tab3 calibration.
    let paper: [(&str, &str, [&str; 4]); 5] = [
        ("1", "1", ["7", "16", "5", "6"]),
        ("2", "1", ["0", "0", "8", "13.959"]),
        ("3", "1", ["0", "0", "7.993", "13.971"]),
        ("3", "2", ["0", "0", "8", "13.970"]),
        ("3", "3", ["2.970", "4.970", "7.003", "11.015"]),
    ];
    let tab3_text = std::fs::read_to_string(one.join("period/tab3.csv")).unwrap();
    assert!(tab3_text.starts_with("reading,h,T,quantity,paper,rhgame\n"), "{tab3_text}");
    let tab3 = csv(&one.join("period/tab3.csv"));
    assert_eq!(tab3.len(), 9 * 20, "8 readings and the tab3 calibration");
    for (i, r) in tab3.iter().enumerate() {
        let (h, t, values) = paper[(i % 20) / 4];
        let quantity = ["normal_k9", "normal_k19", "strong_k9", "strong_k19"][i % 4];
        assert_eq!((r["h"].as_str(), r["T"].as_str(), r["quantity"].as_str()), (h, t, quantity), "{r:?}");
        assert_eq!(r["paper"], values[i % 4], "{r:?}");
        if r["reading"].starts_with("tab3 calibration") {
            assert!((f(r, "rhgame") - f(r, "paper")).abs() <= 0.05, "{r:?}");
        }
    }
    let tab2 = csv(&one.join("horizon/tab2.csv"));
    for r in &tab2 {
        assert_ne!(r["strong_set_k0_h2"], r["strong_set_k0_h3"], "tab2 lists only states whose S_0 differ");
    }
    let report = std::fs::read_to_string(one.join("REPRODUCTION.md")).unwrap();
    assert!(report.contains("Table tab3, path graph"), "{report}");
    assert!(report.contains("| (1, 1) | 7 / "), "tab3 sets the paper's numbers beside rhgame's");
    assert!(report.contains("Table tab3, all 20 numbers, under `tab3 calibration"), "{report}");
    assert!(report.contains("## Readings"), "{report}");
    assert!(
        report.contains("**Best reading:** of the paper's 13 statements checked in horizon and period"),
        "{report}"
    );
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
    let texts = common::svg_texts(&svg);
    assert!(
        texts.iter().any(|t| t.starts_with("lem3.5: rho_A/beta_strong = |E|")),
        "the overlay is in the legend: {texts:?}"
    );
}

#[test]
fn incomplete_quick_runs_the_informed_and_the_uninformed_attacker() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("repro");
    ok(&reproduce(&["incomplete"], &out, &[]));
    let dir = out.join("incomplete");
    let priors = csv(&dir.join("priors.csv"));
    let want = ["0.1", "0.3", "0.5", "0.7", "0.9"];
    assert_eq!(priors.iter().map(|r| r["prior_weak"].as_str()).collect::<Vec<_>>(), want);
    for row in &priors {
        assert_eq!(row["seeds"], "5", "5 game seeds in quick mode");
        assert!((0.0..=5.0).contains(&f(row, "consensus")), "{row:?}");
    }
    for figure in ["states-informed", "edges-uninformed", "beliefs-uninformed"] {
        assert_figure(&dir, figure);
    }
    let report = std::fs::read_to_string(out.join("REPRODUCTION.md")).unwrap();
    let section = &report[report.find("## incomplete").expect("the section")..];
    assert!(section.contains("the informed attacker prevents consensus"), "{section}");
    assert!(section.contains("**Verdict: "), "{section}");
}

#[test]
fn an_unknown_experiment_is_refused_with_the_valid_names() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("repro");
    let o = reproduce(&["gap", "clustrs"], &out, &[]);
    assert_eq!(o.status.code(), Some(2), "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("unknown experiment `clustrs`"), "{err}");
    assert!(err.contains("gap, weights, initial, clusters, horizon, period, nonuniform, incomplete (or all)"), "{err}");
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

#[test]
fn nonuniform_quick_is_the_same_on_one_and_two_threads_and_uniform_where_the_clocks_agree() {
    let tmp = tempfile::tempdir().unwrap();
    let (one, two) = (tmp.path().join("one"), tmp.path().join("two"));
    ok(&reproduce(&["horizon", "nonuniform"], &one, &["--threads", "1"]));
    ok(&reproduce(&["nonuniform"], &two, &["--threads", "2"]));
    let (a, b) = (files(&one.join("nonuniform")), files(&two.join("nonuniform")));
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    for (name, bytes) in &a {
        assert!(bytes == &b[name], "{} differs between 1 and 2 threads", name.display());
    }
    let dir = one.join("nonuniform");
    for net in ["ten", "path"] {
        for name in ["utility-NET-t1", "utility-NET-th", "clusters-NET", "groups-NET"] {
            assert_figure(&dir, &name.replace("NET", net));
        }
    }
    let summary = csv(&dir.join("summary.csv"));
    assert_eq!(summary.len(), 2 * 2 * 4 * 2, "2 graphs x 2 period rules x h_A = 1..4 x h_D = 1, 2");
    for r in &summary {
        let (h_a, t_a, h_d, t_d) = (f(r, "h_A"), f(r, "T_A"), f(r, "h_D"), f(r, "T_D"));
        assert!((1.0..=4.0).contains(&h_a) && (1.0..=2.0).contains(&h_d), "{r:?}");
        let want = if r["periods"] == "t1" { (1.0, 1.0) } else { (h_a, h_d) };
        assert_eq!((t_a, t_d), want, "{r:?}");
        // The budgets by the last step: kappa + (K - 1) rho.
        let (cases, attacker, defender) = if r["graph"] == "ten" {
            ("1", 2.1 + 29.0 * 2.1, 0.7 + 29.0 * 0.7) // --quick: Case 1 alone; beta_strong = 2, beta = 1
        } else {
            ("50", 7.0 + 19.0 * 1.1, 1.0 + 19.0 * 0.5) // beta_strong = 2, beta = 1
        };
        assert_eq!(r["cases"], cases, "{r:?}");
        let spent = 2.0 * f(r, "mean_strong_attacks") + f(r, "mean_normal_attacks");
        assert!(spent <= attacker + 1e-9, "{r:?}");
        assert!(f(r, "mean_recoveries") <= defender + 1e-9, "{r:?}");
        assert!(f(r, "mean_recoveries") <= f(r, "mean_normal_attacks") + 1e-9, "only normal attacks are recovered");
    }
    // h_A = h_D = 1: both period rules are T = 1, the same game.
    for net in ["ten", "path"] {
        let at = |periods: &str| {
            let r = summary
                .iter()
                .find(|r| r["graph"] == net && r["periods"] == periods && r["h_A"] == "1" && r["h_D"] == "1")
                .unwrap();
            let mut r = r.clone();
            r.remove("periods");
            r
        };
        assert_eq!(at("t1"), at("th"), "{net}");
    }
    // With h_A = h_D = h and T_A = T_D = 1 each player's game is the
    // uniform game of horizon h (docs/MODEL.md): the path's curves are the
    // horizon experiment's (same base, beta_strong = 2, same 50 states).
    let uniform = csv(&one.join("horizon/mean-cumulative-utility.csv"));
    let nonuniform = csv(&dir.join("mean-cumulative-utility.csv"));
    for h in ["1", "2"] {
        let want: Vec<&str> = uniform
            .iter()
            .filter(|r| r["reading"] == "defaults" && r["beta_strong"] == "2" && r["graph"] == "path")
            .filter(|r| r["h"] == h && r["T"] == "1")
            .map(|r| r["mean_cumulative_applied_utility"].as_str())
            .collect();
        let got: Vec<&str> = nonuniform
            .iter()
            .filter(|r| r["graph"] == "path" && r["periods"] == "t1" && r["h_A"] == h && r["h_D"] == h)
            .map(|r| r["mean_cumulative_applied_utility"].as_str())
            .collect();
        assert_eq!(got.len(), 20, "k = 0..19");
        assert_eq!(got, want, "h = {h}");
    }
    let report = std::fs::read_to_string(one.join("REPRODUCTION.md")).unwrap();
    assert!(report.contains("## nonuniform"), "{report}");
    assert!(report.contains("**Verdict: not in the paper.**"), "{report}");
    assert!(report.contains("the paper has no numbers for them"), "{report}");
}

#[test]
fn a_given_reading_is_run_beside_the_built_in_ones() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("repro");
    // The same keys as a built-in reading give the same rows.
    ok(&reproduce(&["gap"], &out, &["--reading", "model.supply=before_step"]));
    let rows = csv(&out.join("gap/table.csv"));
    assert_eq!(rows.len(), 5 * 7, "4 built-in readings and the given one");
    let of = |reading: &str| -> Vec<BTreeMap<String, String>> {
        rows.iter()
            .filter(|r| r["reading"] == reading)
            .map(|r| {
                let mut r = r.clone();
                r.remove("reading");
                r
            })
            .collect()
    };
    let given = of("model.supply = before_step");
    assert_eq!(given.len(), 2 * 7, "the built-in reading and the given one have one label");
    assert_eq!(given[..7], given[7..]);
    assert_ne!(of("defaults"), given[..7], "the supply reading changes the runs");
    let report = std::fs::read_to_string(out.join("REPRODUCTION.md")).unwrap();
    assert!(report.contains("This run adds the reading given with `--reading`"), "{report}");

    // A reading wins over the sweep's axis of the same key, and the sweep's
    // derived keys still follow it: beta_strong = 2 (beta = 1) alone.
    let out = tmp.path().join("beta");
    ok(&reproduce(&["horizon"], &out, &["--reading", "attacker.beta_strong=2.0"]));
    let attacks = csv(&out.join("horizon/attacks.csv"));
    let strip = |r: &BTreeMap<String, String>| {
        let mut r = r.clone();
        r.remove("reading");
        r
    };
    let given: Vec<_> = attacks.iter().filter(|r| r["reading"] == "attacker.beta_strong = 2").map(strip).collect();
    let defaults: Vec<_> =
        attacks.iter().filter(|r| r["reading"] == "defaults" && r["beta_strong"] == "2").map(strip).collect();
    assert_eq!(given.len(), 6, "2 graphs x 3 horizons, beta_strong = 2 only");
    assert!(given.iter().all(|r| r["beta"] == "1"), "{given:?}");
    assert_eq!(given, defaults);
    assert_figure(&out.join("horizon"), "utility-bs2-given");
}

#[test]
fn bad_readings_exit_with_status_2_and_write_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("repro");
    let fails = |names: &[&str], extra: &[&str], words: &[&str]| {
        let o = reproduce(names, &out, extra);
        let err = String::from_utf8_lossy(&o.stderr).into_owned();
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {err}");
        for w in words {
            assert!(err.contains(w), "{extra:?}: {err}");
        }
        assert!(!out.exists(), "{extra:?}: nothing is written");
    };
    fails(&["gap"], &["--reading", "model.supply"], &["--reading model.supply", "expected KEY=VALUE"]);
    fails(&["gap"], &["--reading", "supply=before_step"], &["unknown key `supply`", "did you mean `model.supply`?"]);
    fails(&["gap"], &["--reading", "model.suply=before_step"], &["did you mean `model.supply`?"]);
    fails(
        &["gap", "horizon"],
        &["--reading", "model.supply=later"],
        &["--reading model.supply = later", "`model.supply` must be one of \"after_step\", \"before_step\""],
    );
    // Valid for the period sweep (h = 3), not for the horizon sweep (h = 1).
    fails(&["period", "horizon"], &["--reading", "game.period=2"], &["horizon.sweep.toml", "1 <= T <= h"]);
    fails(&["gap"], &["--reading", "game.a=1", "--reading", "game.a=2"], &["given twice"]);
    fails(&["weights"], &["--reading", "game.a=1"], &["gap, horizon and period"]);
    let docs = tmp.path().join("docs");
    fails(&["all"], &["--reading", "game.a=1", "--docs", docs.to_str().unwrap()], &["--docs", "--reading"]);
    assert!(!docs.exists());
}

#[test]
fn a_closed_stdout_does_not_stop_the_run() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("repro");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_rhgame"))
        .args(["reproduce", "gap", "--quick", "--quiet", "--examples", &examples(), "--out", out.to_str().unwrap()])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // The reader goes away before rhgame prints its summary (`| head -0`).
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    assert!(o.status.success(), "status {:?}: {}", o.status, String::from_utf8_lossy(&o.stderr));
    assert!(out.join("REPRODUCTION.md").is_file());
}
