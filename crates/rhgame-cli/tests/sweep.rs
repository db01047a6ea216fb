//! `rhgame sweep` and `rhgame merge` end to end: a sweep run whole, in
//! shards then merged, interrupted then resumed, and on 1 or 2 threads
//! gives byte-identical `cases.csv` and `aggregate.csv`; bad sweeps are
//! refused with exit status 2, a message naming the file and the key, and
//! nothing written.

use crate::common;

use common::rhgame;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn path4() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/path4.toml").display().to_string()
}

/// A sweep of 2 x 2 grid points x `states` initial states over path4.toml.
fn sweep_text(states: u64) -> String {
    format!(
        "base = {:?}\n[axes]\n\"game.horizon\" = [1, 2]\n\"game.a\" = {{ from = 0.85, to = 0.9, step = 0.05 }}\n\
         [initial_states]\ncount = {states}\nlow = -1.0\nhigh = 1.0\nseed = 11\n[derive]\n\"game.b\" = \"1 - game.a\"\n",
        path4()
    )
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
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

fn sweep(file: &str, out: &Path, extra: &[&str]) -> Output {
    let mut args = vec!["sweep", file, "--out", out.to_str().unwrap()];
    args.extend_from_slice(extra);
    rhgame(&args)
}

fn read(dir: &Path, name: &str) -> Vec<u8> {
    std::fs::read(dir.join(name)).unwrap_or_else(|e| panic!("{}/{name}: {e}", dir.display()))
}

fn assert_same_results(a: &Path, b: &Path) {
    for f in ["cases.csv", "aggregate.csv"] {
        assert!(read(a, f) == read(b, f), "{f} differs between {} and {}", a.display(), b.display());
    }
}

#[test]
fn repeated_axis_values_are_warned_about_on_stderr() {
    let tmp = tempfile::tempdir().unwrap();
    let text = format!("base = {:?}\n[axes]\n\"game.horizon\" = [1, 1]\n", path4());
    let file = write(tmp.path(), "s.sweep.toml", &text);
    let o = sweep(&file, &tmp.path().join("out"), &[]);
    ok(&o);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(
        stderr.contains(&format!("rhgame: warning: {file}: axis `game.horizon` has the value 1 2 times (values 1, 2)")),
        "{stderr}"
    );
    assert!(!String::from_utf8_lossy(&o.stdout).contains("warning"));
}

#[test]
fn whole_run_writes_the_documented_files() {
    let tmp = tempfile::tempdir().unwrap();
    let file = write(tmp.path(), "s.sweep.toml", &sweep_text(3));
    let out = tmp.path().join("out");
    let o = sweep(&file, &out, &[]);
    ok(&o);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("4 grid points x 3 initial states = 12 cases"), "{stdout}");
    let cases = String::from_utf8(read(&out, "cases.csv")).unwrap();
    let lines: Vec<&str> = cases.lines().collect();
    assert_eq!(
        lines[0],
        "case,point,state,game.horizon,game.a,game.b,total_applied_utility,final_z,clusters_by_links,\
         clusters_by_state,consensus,normal_attacks,strong_attacks,recoveries,nodes"
    );
    assert_eq!(lines.len(), 13);
    for (c, line) in lines[1..].iter().enumerate() {
        let cols: Vec<&str> = line.split(',').collect();
        assert_eq!(cols.len(), 15, "{line}");
        assert_eq!(cols[0], c.to_string());
        assert_eq!((cols[1], cols[2]), ((c / 3).to_string().as_str(), (c % 3).to_string().as_str()));
        assert!(!line.contains('e'), "plain decimals: {line}");
    }
    // Row-major: the first axis varies slowest; b = 1 - a exactly.
    assert!(lines[4].starts_with("3,1,0,1,0.9,0.1,"), "{}", lines[4]);
    assert!(lines[7].starts_with("6,2,0,2,0.85,0.15,"), "{}", lines[7]);
    let aggregate = String::from_utf8(read(&out, "aggregate.csv")).unwrap();
    let agg: Vec<&str> = aggregate.lines().collect();
    assert_eq!(agg.len(), 5);
    assert!(
        agg[0].starts_with(
            "point,game.horizon,game.a,game.b,cases,total_applied_utility_mean,total_applied_utility_std,"
        )
    );
    assert!(agg[0].ends_with(",nodes_mean,nodes_std,nodes_min,nodes_max"));
    assert!(agg[2].starts_with("1,1,0.9,0.1,3,"), "{}", agg[2]);
    let timings = String::from_utf8(read(&out, "timings.csv")).unwrap();
    assert_eq!(timings.lines().next(), Some("case,seconds"));
    assert_eq!(timings.lines().count(), 13);
    assert_eq!(String::from_utf8(read(&out, "journal.csv")).unwrap().lines().count(), 12);
    // A rerun finds everything done and rewrites the same files.
    let before = read(&out, "cases.csv");
    let o = sweep(&file, &out, &[]);
    ok(&o);
    assert!(String::from_utf8_lossy(&o.stdout).contains("ran 0 cases"), "{}", String::from_utf8_lossy(&o.stdout));
    assert_eq!(read(&out, "cases.csv"), before);
}

#[test]
fn one_and_two_threads_give_identical_files() {
    let tmp = tempfile::tempdir().unwrap();
    let file = write(tmp.path(), "s.sweep.toml", &sweep_text(5));
    let (one, two) = (tmp.path().join("one"), tmp.path().join("two"));
    ok(&sweep(&file, &one, &["--threads", "1"]));
    ok(&sweep(&file, &two, &["--threads", "2"]));
    assert_same_results(&one, &two);
}

#[test]
fn three_shards_merged_equal_a_whole_run() {
    let tmp = tempfile::tempdir().unwrap();
    let file = write(tmp.path(), "s.sweep.toml", &sweep_text(5));
    let whole = tmp.path().join("whole");
    ok(&sweep(&file, &whole, &[]));
    let shards: Vec<PathBuf> = (0..3).map(|i| tmp.path().join(format!("shard-{i}"))).collect();
    for (i, dir) in shards.iter().enumerate() {
        let o = sweep(&file, dir, &["--shard", &format!("{i}/3"), "--threads", "1"]);
        ok(&o);
        assert!(String::from_utf8_lossy(&o.stdout).contains(&format!("shard {i}/3: ")));
        assert!(!dir.join("aggregate.csv").exists(), "a shard has no aggregate");
        let cases = String::from_utf8(read(dir, "cases.csv")).unwrap();
        assert!(cases.lines().skip(1).all(|l| l.split(',').next().unwrap().parse::<usize>().unwrap() % 3 == i));
    }
    let merged = tmp.path().join("merged");
    let mut args = vec!["merge", "--out", merged.to_str().unwrap()];
    // Any order of the shard directories.
    args.extend(shards.iter().rev().map(|d| d.to_str().unwrap()));
    ok(&rhgame(&args));
    assert_same_results(&whole, &merged);
    // The merged directory is a sweep directory of the whole sweep.
    let o = sweep(&file, &merged, &[]);
    ok(&o);
    assert!(String::from_utf8_lossy(&o.stdout).contains("ran 0 cases"));
    assert_same_results(&whole, &merged);

    // Missing, duplicated and foreign shards are refused, nothing written.
    let refused = |dirs: &[&Path], needle: &str| {
        let out = tmp.path().join("refused");
        let mut args = vec!["merge", "--out", out.to_str().unwrap()];
        args.extend(dirs.iter().map(|d| d.to_str().unwrap()));
        let o = rhgame(&args);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{stderr}");
        assert!(stderr.contains(needle), "expected {needle:?} in {stderr}");
        assert!(!out.exists());
    };
    refused(&[&shards[0], &shards[1]], "cases are missing");
    refused(&[&shards[0], &shards[1], &shards[2], &shards[1]], "is also in");
    let other_file = write(tmp.path(), "other.sweep.toml", &sweep_text(5).replace("seed = 11", "seed = 12"));
    let other = tmp.path().join("other-shard-2");
    ok(&sweep(&other_file, &other, &["--shard", "2/3"]));
    refused(&[&shards[0], &shards[1], &other], "another sweep");
    refused(&[tmp.path()], "not a sweep directory");
}

/// Waits until `path` has at least `lines` complete lines.
fn wait_for_lines(path: &Path, lines: usize, child: &mut std::process::Child) {
    let deadline = Instant::now() + Duration::from_secs(120);
    loop {
        let n = std::fs::read_to_string(path).map_or(0, |t| t.matches('\n').count());
        if n >= lines {
            return;
        }
        assert!(child.try_wait().unwrap().is_none(), "the sweep ended before it could be interrupted");
        assert!(Instant::now() < deadline, "no journal lines after 120 s");
        std::thread::yield_now();
    }
}

#[test]
fn an_interrupted_sweep_resumes_to_the_same_files() {
    let tmp = tempfile::tempdir().unwrap();
    let file = write(tmp.path(), "s.sweep.toml", &sweep_text(250));
    let out = tmp.path().join("out");
    let mut child = Command::new(env!("CARGO_BIN_EXE_rhgame"))
        .args(["sweep", &file, "--out", out.to_str().unwrap(), "--threads", "2"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let journal = out.join("journal.csv");
    wait_for_lines(&journal, 5, &mut child);
    child.kill().unwrap(); // SIGKILL
    let status = child.wait().unwrap();
    assert!(!status.success(), "killed, not finished");
    assert!(!out.join("cases.csv").exists());
    let done = std::fs::read_to_string(&journal).unwrap().matches('\n').count();
    assert!(done < 1000, "interrupted mid-run: {done} of 1000 cases done");
    // A torn last line, as a kill in the middle of a write leaves.
    let mut text = std::fs::read_to_string(&journal).unwrap();
    text.push_str("999,12.5,0.0");
    std::fs::write(&journal, text).unwrap();

    let o = sweep(&file, &out, &[]);
    ok(&o);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains(&format!("ran {} cases", 1000 - done)), "{stdout}");
    assert!(stdout.contains(&format!("{done} were already done")), "{stdout}");
    let whole = tmp.path().join("whole");
    ok(&sweep(&file, &whole, &[]));
    assert_same_results(&whole, &out);
    assert_eq!(std::fs::read_to_string(&journal).unwrap().lines().count(), 1000);
}

#[test]
fn a_changed_sweep_or_base_in_the_same_directory_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let base = write(tmp.path(), "base.toml", &std::fs::read_to_string(path4()).unwrap());
    let text = sweep_text(2).replace(&format!("{:?}", path4()), "\"base.toml\"");
    let file = write(tmp.path(), "s.sweep.toml", &text);
    let out = tmp.path().join("out");
    ok(&sweep(&file, &out, &[]));
    let before = read(&out, "cases.csv");
    let expect_refusal = |needle: &str| {
        let o = sweep(&file, &out, &[]);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{stderr}");
        assert!(stderr.contains(&out.display().to_string()) && stderr.contains(needle), "{stderr}");
        assert_eq!(read(&out, "cases.csv"), before, "results untouched");
    };
    write(tmp.path(), "s.sweep.toml", &text.replace("count = 2", "count = 3"));
    expect_refusal("another sweep");
    write(tmp.path(), "s.sweep.toml", &text);
    std::fs::write(&base, std::fs::read_to_string(path4()).unwrap().replace("kappa = 0.8", "kappa = 0.9")).unwrap();
    expect_refusal("has changed");
    std::fs::write(&base, std::fs::read_to_string(path4()).unwrap()).unwrap();
    let o = sweep(&file, &out, &["--shard", "1/2"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("holds shard 0/1 of this sweep, not 1/2"));
    ok(&sweep(&file, &out, &[]));
}

/// A bad sweep: exit 2, stderr names the file and contains every needle,
/// and the output directory is not created.
fn refused(text: &str, extra: &[&str], needles: &[&str]) {
    let tmp = tempfile::tempdir().unwrap();
    let file = write(tmp.path(), "bad.sweep.toml", text);
    let out = tmp.path().join("out");
    let o = sweep(&file, &out, extra);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "stderr: {stderr}");
    assert!(stderr.contains("rhgame: error: "), "{stderr}");
    for n in needles {
        assert!(stderr.contains(n), "expected {n:?} in: {stderr}");
    }
    assert!(!out.exists(), "nothing written");
    assert!(o.stdout.is_empty());
}

#[test]
fn bad_sweep_files_are_refused_naming_file_and_key() {
    let good = sweep_text(2);
    let f = "bad.sweep.toml";
    refused(
        &good.replace("[initial_states]", "[initial_state]"),
        &[],
        &[f, "unknown key `initial_state`; did you mean `initial_states`?"],
    );
    refused(
        &good.replace("\"game.horizon\" = [1, 2]", "\"game.horizon\" = []"),
        &[],
        &[f, "axis `game.horizon` is empty"],
    );
    refused(&good.replace("step = 0.05", "step = 0"), &[], &[f, "axis `game.a` has step = 0"]);
    refused(
        &good.replace("step = 0.05", "step = -0.05"),
        &[],
        &[f, "`game.a` has step = -0.05 but goes from 0.85 to 0.9"],
    );
    refused(
        &good.replace("\"game.horizon\" = [1, 2]", "\"game.horizn\" = [1, 2]"),
        &[],
        &[f, "axis `game.horizn` is not a scenario key", "did you mean `game.horizon`?"],
    );
    refused(
        &good.replace("\"game.horizon\" = [1, 2]", "\"game.horizon\" = [1, 0]"),
        &[],
        &[
            f,
            "grid point 2 (game.horizon = 0, game.a = 0.85, game.b = 0.15) is not a valid scenario",
            "path4.toml",
            "game.horizon",
        ],
    );
    refused(&good.replace("count = 2", "count = 0"), &[], &[f, "initial_states.count"]);
    refused(&good.replace("\"1 - game.a\"", "\"1 - game.aa\""), &[], &[f, "uses `game.aa`"]);
    refused("base = \"missing.toml\"\n", &[], &[f, "cannot read base scenario"]);
}

#[test]
fn bad_shard_specs_are_refused() {
    let good = sweep_text(2);
    refused(&good, &["--shard", "3/3"], &["invalid --shard `3/3`", "0 <= I < N"]);
    refused(&good, &["--shard", "0/0"], &["N must be at least 1"]);
    refused(&good, &["--shard", "one/3"], &["not a whole number"]);
    let o = rhgame(&["sweep", "x.toml", "--out", "/nonexistent/out", "--threads", "0"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn missing_sweep_file_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let o = sweep("no/such/sweep.toml", &out, &[]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("no/such/sweep.toml: cannot read sweep file"));
    assert!(!out.exists());
}

/// A sweep over readings, a player's horizon and a general-sum key, with
/// report steps.
fn forms_sweep_text(states: u64) -> String {
    format!(
        "base = {:?}\nreport_steps = [4, 19]\n[axes]\n\"model.attacker_ties\" = [\"paper\", \"spend_at_end\"]\n\
         \"attacker.horizon\" = [1, 2]\n\"defender.cost_weight\" = [0, 0.5]\n\
         [initial_states]\ncount = {states}\nlow = -1.0\nhigh = 1.0\nseed = 5\n",
        path4()
    )
}

#[test]
fn report_steps_and_string_axes_are_deterministic_across_threads_shards_and_resumes() {
    let tmp = tempfile::tempdir().unwrap();
    let file = write(tmp.path(), "forms.sweep.toml", &forms_sweep_text(3));
    let (one, two) = (tmp.path().join("one"), tmp.path().join("two"));
    ok(&sweep(&file, &one, &["--threads", "1"]));
    ok(&sweep(&file, &two, &["--threads", "2"]));
    assert_same_results(&one, &two);
    let cases = String::from_utf8(read(&one, "cases.csv")).unwrap();
    let header: Vec<&str> = cases.lines().next().unwrap().split(',').collect();
    assert_eq!(header[3..6], ["model.attacker_ties", "attacker.horizon", "defender.cost_weight"]);
    assert_eq!(
        header[15..],
        [
            "total_defender_utility",
            "strong_to_4",
            "normal_to_4",
            "recovered_to_4",
            "utility_to_4",
            "defender_utility_to_4",
            "strong_to_19",
            "normal_to_19",
            "recovered_to_19",
            "utility_to_19",
            "defender_utility_to_19"
        ]
    );
    // The string axis is written as its option's name.
    let row =
        |case: usize| -> Vec<String> { cases.lines().nth(case + 1).unwrap().split(',').map(str::to_string).collect() };
    assert_eq!(row(0)[3..6], ["paper", "1", "0"]);
    assert_eq!(row(12)[3..6], ["spend_at_end", "1", "0"]);
    // Up to k = 19 = K - 1: the run's totals.
    for case in 0..24 {
        let r = row(case);
        let col = |name: &str| &r[header.iter().position(|h| *h == name).unwrap()];
        assert_eq!(col("strong_to_19"), col("strong_attacks"), "case {case}");
        assert_eq!(col("utility_to_19"), col("total_applied_utility"), "case {case}");
        assert_eq!(col("defender_utility_to_19"), col("total_defender_utility"), "case {case}");
    }
    let aggregate = String::from_utf8(read(&one, "aggregate.csv")).unwrap();
    assert!(aggregate.lines().next().unwrap().contains(",utility_to_4_mean,utility_to_4_std,"));
    assert!(aggregate.lines().nth(1).unwrap().starts_with("0,paper,1,0,3,"));

    // Two shards merged.
    let shards: Vec<PathBuf> = (0..2).map(|i| tmp.path().join(format!("shard-{i}"))).collect();
    for (i, dir) in shards.iter().enumerate() {
        ok(&sweep(&file, dir, &["--shard", &format!("{i}/2")]));
    }
    let merged = tmp.path().join("merged");
    ok(&rhgame(&[
        "merge",
        "--out",
        merged.to_str().unwrap(),
        shards[0].to_str().unwrap(),
        shards[1].to_str().unwrap(),
    ]));
    assert_same_results(&one, &merged);

    // Resumed from a journal cut short, its last line torn.
    let journal = String::from_utf8(read(&two, "journal.csv")).unwrap();
    let kept: String = journal.split_inclusive('\n').take(7).collect();
    std::fs::write(two.join("journal.csv"), format!("{kept}5,1.25,0.5")).unwrap();
    std::fs::remove_file(two.join("cases.csv")).unwrap();
    let o = sweep(&file, &two, &[]);
    ok(&o);
    assert!(String::from_utf8_lossy(&o.stdout).contains("ran 17 cases"), "{}", String::from_utf8_lossy(&o.stdout));
    assert_same_results(&one, &two);

    // Changing the report steps is another sweep.
    write(tmp.path(), "forms.sweep.toml", &forms_sweep_text(3).replace("[4, 19]", "[4, 18]"));
    let o = sweep(&file, &one, &[]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("another sweep"), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn a_report_step_beyond_the_run_is_refused() {
    refused(
        &sweep_text(2).replace("[axes]", "report_steps = [5, 20]\n[axes]"),
        &[],
        &["bad.sweep.toml", "item 2 of `report_steps`, k = 20, is not a step of grid point 0", "k = 0..=19"],
    );
}

#[test]
fn the_lowest_failing_case_is_reported_whatever_the_threads() {
    // Cases 1 and 2 exceed their node budget at once; case 0, before case
    // 1, takes a while (the 10-agent game of ten-graphml.toml), so on two
    // threads case 2 fails first.
    let tmp = tempfile::tempdir().unwrap();
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/ten-graphml.toml");
    let text = format!(
        "base = {:?}\n[axes]\n\"game.max_nodes\" = [1000000000000, 10, 20, 1000000000001]\n",
        base.display().to_string()
    );
    let file = write(tmp.path(), "s.sweep.toml", &text);
    for threads in ["1", "2"] {
        for attempt in 0..5 {
            let out = tmp.path().join(format!("out-{threads}-{attempt}"));
            let o = sweep(&file, &out, &["--threads", threads, "--quiet"]);
            let stderr = String::from_utf8_lossy(&o.stderr);
            assert_eq!(o.status.code(), Some(2), "{stderr}");
            assert!(
                stderr.contains(&format!("{file}: case 1 (grid point 1: game.max_nodes = 10; state 0)")),
                "{threads} threads, attempt {attempt}: {stderr}"
            );
            assert!(!stderr.contains("case 2"), "{stderr}");
        }
    }
}
