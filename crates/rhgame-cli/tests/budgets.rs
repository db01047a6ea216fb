//! Search budgets end to end: a run that cannot fit is refused before any
//! work with a message naming the game and what to change, the node-budget
//! messages report the budget the user set, and the memory budget bounds
//! the process's peak memory without changing any result.

use crate::common;

use std::path::Path;
use std::process::{Command, Stdio};

use common::{example, rhgame};

fn path4(horizon: usize, steps: usize, extra: &str) -> String {
    std::fs::read_to_string(example("path4.toml"))
        .unwrap()
        .replace("horizon = 2", &format!("horizon = {horizon}"))
        .replace("steps = 20", &format!("steps = {steps}"))
        .replace("solver = \"exact\"", &format!("solver = \"exact\"\n{extra}"))
}

/// Runs `rhgame run FILE --out DIR ARGS..`, sampling the child's peak
/// resident memory (VmHWM) until it exits. Returns its exit code, stderr
/// and the peak in KiB (0 where /proc is not available).
fn run_measured(file: &Path, out: &Path, args: &[&str]) -> (Option<i32>, String, u64) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_rhgame"))
        .args(["run", file.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let status_file = format!("/proc/{}/status", child.id());
    let mut peak = 0;
    let status = loop {
        if let Ok(text) = std::fs::read_to_string(&status_file) {
            let hwm = text.lines().find_map(|l| l.strip_prefix("VmHWM:")).and_then(|v| v.trim().strip_suffix(" kB"));
            peak = peak.max(hwm.and_then(|v| v.trim().parse().ok()).unwrap_or(0));
        }
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        std::thread::yield_now();
    };
    let mut stderr = String::new();
    std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut stderr).unwrap();
    (status.code(), stderr, peak)
}

#[test]
fn a_horizon_that_cannot_fit_is_refused_before_any_work() {
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("path4-h60.toml");
    std::fs::write(&file, path4(60, 20, "")).unwrap();
    let out = tmp.path().join("out");
    let (code, stderr, peak_kib) = run_measured(&file, &out, &["--max-memory", "256MiB"]);
    assert_eq!(code, Some(2), "{stderr}");
    for needle in [
        "path4-h60.toml",
        "game 1, solved at step k = 0",
        "the exact search would visit about",
        "more than game.max_nodes = 1e9",
        "lower game.horizon to at most",
        "use solver = \"bounded\"",
    ] {
        assert!(stderr.contains(needle), "expected {needle:?} in {stderr}");
    }
    assert!(!out.exists(), "no partial output");
    assert!(peak_kib < 256 * 1024, "peak {peak_kib} KiB over the 256 MiB budget");
}

#[test]
fn node_budget_messages_report_the_budget_given() {
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("tight.toml");
    std::fs::write(&file, path4(2, 20, "max_nodes = 10")).unwrap();
    let out = tmp.path().join("out");
    let exact = rhgame(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&exact.stderr);
    assert_eq!(exact.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("game 1, solved at step k = 0"), "{stderr}");
    assert!(stderr.contains("the exact search visited game.max_nodes = 10 nodes without finishing"), "{stderr}");
    assert!(!stderr.contains("solver = \"exact\""), "an exact run is not told to use exact: {stderr}");
    assert!(stderr.contains("use solver = \"bounded\" (a certified bracket"), "{stderr}");
    let brute = rhgame(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--solver", "brute"]);
    let stderr = String::from_utf8_lossy(&brute.stderr);
    assert_eq!(brute.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("the brute search would visit about 414 nodes"), "{stderr}");
    assert!(stderr.contains("more than game.max_nodes = 10;"), "{stderr}");
    assert!(stderr.contains("use solver = \"exact\""), "{stderr}");
    assert!(!out.exists());
}

#[test]
fn the_memory_budget_bounds_peak_memory_and_changes_no_result() {
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("path4-h7.toml");
    // Unbounded, this search holds a few hundred MiB of positions.
    std::fs::write(&file, path4(7, 2, "")).unwrap();
    let (small, roomy) = (tmp.path().join("small"), tmp.path().join("roomy"));
    let (code, stderr, peak_kib) = run_measured(&file, &small, &["--max-memory", "40MiB"]);
    assert_eq!(code, Some(0), "{stderr}");
    if peak_kib > 0 {
        assert!(peak_kib < 40 * 1024, "peak {peak_kib} KiB over the 40 MiB budget");
    }
    let o = rhgame(&["run", file.to_str().unwrap(), "--out", roomy.to_str().unwrap()]);
    assert!(o.status.success());
    for name in ["steps.csv", "trajectory.csv"] {
        assert_eq!(std::fs::read(small.join(name)).unwrap(), std::fs::read(roomy.join(name)).unwrap(), "{name}");
    }
}

#[test]
fn a_budget_too_small_for_the_program_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("p.toml");
    std::fs::write(&file, path4(2, 3, "")).unwrap();
    let out = tmp.path().join("out");
    let o = rhgame(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--max-memory", "4MiB"]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("more than game.max_memory = 4 MiB"), "{stderr}");
    assert!(!out.exists());
}

#[test]
fn memory_sizes_on_the_command_line_are_read_as_in_scenario_files() {
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("p.toml");
    std::fs::write(&file, path4(2, 3, "")).unwrap();
    let out = tmp.path().join("out");
    let run =
        |size: &str| rhgame(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--max-memory", size]);
    // Decimal units, as game.max_memory = "2GB" reads.
    let o = run("2GB");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
    assert!(summary.contains("\"steps\": 3"), "{summary}");
    std::fs::remove_dir_all(&out).unwrap();
    for (bad, words) in [
        ("4 gigs", "`--max-memory` must be a size such as \"4GiB\" or \"512MiB\", found \"4 gigs\""),
        ("64KiB", "`--max-memory` must be at least 1MiB (1048576 bytes), found \"64KiB\""),
    ] {
        let o = run(bad);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{bad}: {stderr}");
        assert!(stderr.contains("--max-memory <SIZE>") && stderr.contains(words), "{bad}: {stderr}");
        assert!(!out.exists());
    }
}
