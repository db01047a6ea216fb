//! `rhgame bench` as a smoke test on one tiny instance (brute force off, one
//! repetition): the report goes to stdout and touches no file unless
//! `--write FILE` is given, which replaces only its own section of FILE.

use crate::common;

use common::{example, rhgame_in};

/// `rhgame bench gap.toml` in `dir`, quick: one repetition, no brute force.
fn bench(dir: &std::path::Path, extra: &[&str]) -> std::process::Output {
    let gap = example("gap.toml");
    let mut args = vec!["bench", &gap, "--reps", "1", "--brute-max-nodes", "0", "--quiet"];
    args.extend_from_slice(extra);
    rhgame_in(dir, &args)
}

#[test]
fn bench_prints_its_report_and_writes_only_when_asked() {
    let tmp = tempfile::tempdir().unwrap();
    let o = bench(tmp.path(), &[]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(o.stderr.is_empty(), "--quiet: {}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8(o.stdout).unwrap();
    assert!(stdout.starts_with("## Solver benchmarks\n"), "{stdout}");
    assert!(stdout.contains("| gap | n=4 m=4 h=2 T=1 K=20 |"), "{stdout}");
    assert_eq!(std::fs::read_dir(tmp.path()).unwrap().count(), 0, "no file written without --write");

    let file = tmp.path().join("B.md");
    std::fs::write(&file, "# Benchmarks\n\n## Solver benchmarks\n\nold\n\n## Sweep throughput\n\nkept\n").unwrap();
    let o = bench(tmp.path(), &["--write", file.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&file).unwrap();
    assert!(text.starts_with("# Benchmarks\n\n## Solver benchmarks\n"), "{text}");
    assert!(text.contains("| gap |") && !text.contains("old"), "{text}");
    assert!(text.ends_with("## Sweep throughput\n\nkept\n"), "{text}");
    assert!(String::from_utf8_lossy(&o.stdout).contains("B.md"));
}
