//! A stdout whose reader has gone (`rhgame run ... | head -1`): every
//! command that prints stops quietly with status 0 instead of panicking, and
//! keeps the files it wrote; any other failed write to stdout is an error
//! with status 1.

use crate::common;

use common::{example, rhgame};

use std::path::Path;
use std::process::{Command, Output, Stdio};

/// The write end of a pipe whose reader has gone: the read end is the
/// stdin of a program that reads nothing (`rhgame --version`), waited for.
fn closed_pipe() -> Stdio {
    let mut reader = Command::new(env!("CARGO_BIN_EXE_rhgame"))
        .arg("--version")
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .spawn()
        .expect("rhgame runs");
    let writer = reader.stdin.take().expect("a piped stdin");
    assert!(reader.wait().unwrap().success());
    Stdio::from(writer)
}

/// Runs `rhgame args` with stdout a pipe whose reader has gone before the
/// program starts, so its first write meets a broken pipe.
fn with_closed_stdout(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rhgame"))
        .args(args)
        .stdout(closed_pipe())
        .stderr(Stdio::piped())
        .output()
        .expect("rhgame runs")
}

#[track_caller]
fn quiet_success(args: &[&str]) {
    let o = with_closed_stdout(args);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!stderr.contains("panicked"), "rhgame {args:?} panicked: {stderr}");
    assert!(o.status.success(), "rhgame {args:?}: status {:?}: {stderr}", o.status);
    assert!(stderr.is_empty(), "rhgame {args:?}: nothing on stderr: {stderr}");
}

#[test]
fn run_stops_quietly_and_keeps_its_files() {
    let tmp = tempfile::tempdir().unwrap();
    for (dir, json) in [("text", false), ("json", true)] {
        let out = tmp.path().join(dir);
        let mut args = vec!["run", "--quiet", "--out", out.to_str().unwrap()];
        let path4 = example("path4.toml");
        args.push(&path4);
        if json {
            args.push("--json");
        }
        quiet_success(&args);
        for name in ["steps.csv", "trajectory.csv", "summary.json"] {
            assert!(out.join(name).is_file(), "{name} is written before the summary is printed");
        }
    }
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

#[test]
fn every_printing_command_stops_quietly() {
    let tmp = tempfile::tempdir().unwrap();
    let gap = example("gap.toml");
    quiet_success(&["analyze", &gap]);
    quiet_success(&["analyze", &gap, "--json"]);
    quiet_success(&["hunt", "--cases", "2"]);
    quiet_success(&["bench", &gap, "--reps", "1", "--brute-max-nodes", "0", "--quiet"]);

    let text = format!("base = {:?}\n[axes]\n\"game.horizon\" = [1, 2]\n", example("path4.toml"));
    let file = write(tmp.path(), "s.sweep.toml", &text);
    let out = tmp.path().join("sweep");
    quiet_success(&["sweep", &file, "--quiet", "--out", out.to_str().unwrap()]);
    assert!(out.join("cases.csv").is_file());
    let o = rhgame(&["sweep", &file, "--quiet", "--out", out.to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("were already done"), "the closed run finished every case");

    let plots = tmp.path().join("plots");
    quiet_success(&[
        "plot",
        out.to_str().unwrap(),
        "--x",
        "game.horizon",
        "--y",
        "final_z",
        "--out",
        plots.join("z.svg").to_str().unwrap(),
    ]);
    assert!(plots.join("z.svg").is_file());

    let shard = tmp.path().join("shard");
    let o = rhgame(&["sweep", &file, "--quiet", "--shard", "0/1", "--out", shard.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let merged = tmp.path().join("merged");
    quiet_success(&["merge", "--out", merged.to_str().unwrap(), shard.to_str().unwrap()]);
    assert!(merged.join("cases.csv").is_file());
}

#[test]
fn a_full_stdout_is_an_error_not_a_panic() {
    let full = Path::new("/dev/full");
    if !full.exists() {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_rhgame"))
        .args(["analyze", &example("gap.toml")])
        .current_dir(tmp.path())
        .stdout(std::fs::File::create(full).unwrap())
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(stderr.starts_with("rhgame: error: cannot write to stdout: "), "{stderr}");
}
