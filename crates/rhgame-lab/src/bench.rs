//! The solver benchmarks of `BENCHMARKS.md` (`rhgame bench`).
//!
//! For each instance (by default the scenarios of the repository's `bench/`,
//! built in), in one process so that ratios compare like with like: the
//! exact solver's whole run with all threads and with one thread (median of
//! `reps` runs each), its node count, and brute force on the same run when
//! its node count (computed from the budgets before running) fits
//! `brute_max_nodes`; otherwise the brute-force estimate and its expected
//! time at the rate brute force reached on the instances it did run. Both
//! solvers' steps are compared action for action. The result is a "Solver
//! benchmarks" Markdown section ([`Report::markdown`]); with `write` it
//! also replaces that section of a file and leaves any other section as it
//! is.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use rhgame::rolling::{self, GameRecord, Observer, Run};
use rhgame::solver::estimate;
use rhgame::text::count;
use rhgame::{Scenario, SolverKind, State};

use crate::LabError;
use crate::progress::{self, Bar, Progress};

/// What to benchmark and how (the arguments of `rhgame bench`).
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// Scenario files to benchmark, or names of the built-in instances
    /// ([`INSTANCES`]: `k5`, `scale-m12`, ...); none means every built-in
    /// instance.
    pub instances: Vec<PathBuf>,
    /// Timed runs per configuration; the median is reported.
    pub reps: usize,
    /// Run brute force only where its whole run needs at most this many
    /// nodes.
    pub brute_max_nodes: f64,
    /// Threads of the "all threads" columns (`None`: every core).
    pub threads: Option<usize>,
    /// Also write the report into this file: its "Solver benchmarks"
    /// section, other sections kept.
    pub write: Option<PathBuf>,
}

impl Default for Options {
    /// The built-in instances, 3 runs each, brute force up to 3e8 nodes, on
    /// every core, nothing written.
    fn default() -> Self {
        Options { instances: Vec::new(), reps: 3, brute_max_nodes: 3e8, threads: None, write: None }
    }
}

/// The benchmarks' result.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The "Solver benchmarks" section, in Markdown.
    pub markdown: String,
    /// The file whose section it replaced, with `write`.
    pub written: Option<PathBuf>,
}

/// Counts solved games on the progress bar, with the solver's node rate.
struct Games<'a> {
    bar: &'a dyn Bar,
    nodes: u64,
    seconds: f64,
}

impl Observer for Games<'_> {
    fn on_game(&mut self, game: &GameRecord) {
        self.nodes += game.nodes;
        self.seconds += game.seconds;
        self.bar.set_message(&progress::rate(self.nodes, std::time::Duration::from_secs_f64(self.seconds), "nodes"));
        self.bar.inc(1);
    }
}

struct Timed {
    run: Run,
    median: f64,
}

/// Games of one run of `scenario`.
fn games(scenario: &Scenario) -> u64 {
    scenario.steps.div_ceil(scenario.period) as u64
}

/// A pool of `threads` threads for timed solves.
fn pool(threads: usize) -> Result<rayon::ThreadPool, LabError> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| LabError::Failed(format!("cannot start threads: {e}")))
}

/// Runs `work` on `pool` and times it there: every timed solve goes through
/// this, so it runs on the thread count its column reports.
fn timed_in<T: Send>(pool: &rayon::ThreadPool, work: impl FnOnce() -> T + Send) -> (T, f64) {
    pool.install(|| {
        let clock = Instant::now();
        let out = work();
        (out, clock.elapsed().as_secs_f64())
    })
}

fn timed(scenario: &Scenario, kind: SolverKind, threads: usize, reps: usize, bar: &dyn Bar) -> Result<Timed, LabError> {
    let pool = pool(threads)?;
    let mut times = Vec::with_capacity(reps);
    let mut last = None;
    for _ in 0..reps.max(1) {
        let mut observer = Games { bar, nodes: 0, seconds: 0.0 };
        let (run, seconds) =
            timed_in(&pool, || rolling::simulate(scenario, kind.build().as_ref(), &mut [&mut observer]));
        times.push(seconds);
        last = Some(run?);
    }
    times.sort_by(f64::total_cmp);
    Ok(Timed { run: last.expect("at least one run"), median: times[times.len() / 2] })
}

/// Brute-force nodes of the whole run: the tree of every game, at the
/// states the equilibrium path reaches (the same for every exact solver).
fn brute_estimate(scenario: &Scenario, run: &Run) -> f64 {
    run.games
        .iter()
        .map(|g| {
            let step = &run.steps[g.start];
            let root =
                State { x: run.trajectory[g.start].clone(), e_a: step.attacker_energy, e_d: step.defender_energy };
            estimate::brute_tree_size(&scenario.model, &root)
        })
        .sum()
}

/// One game solved by both solvers: (exact nodes, exact s, brute nodes, brute s).
type FirstGame = (u64, f64, Option<(u64, f64)>, f64);

struct Row {
    first_game: FirstGame,
    name: String,
    shape: String,
    exact_nodes: u64,
    exact_all: f64,
    exact_one: f64,
    brute: Option<(u64, f64)>,
    brute_estimate: f64,
}

/// The benchmark instances of the repository's `bench/`, built in, in
/// natural order (`scale-m8` before `scale-m12`).
const BUILT_IN: [(&str, &str); 11] = [
    ("harary12-m24", include_str!("../../../bench/harary12-m24.toml")),
    ("harary12-m30", include_str!("../../../bench/harary12-m30.toml")),
    ("k5", include_str!("../../../bench/k5.toml")),
    ("k5-4steps", include_str!("../../../bench/k5-4steps.toml")),
    ("scale-m12", include_str!("../../../bench/scale-m12.toml")),
    ("scale-m14", include_str!("../../../bench/scale-m14.toml")),
    ("scale-m16", include_str!("../../../bench/scale-m16.toml")),
    ("scale-m18", include_str!("../../../bench/scale-m18.toml")),
    ("scale-m20", include_str!("../../../bench/scale-m20.toml")),
    ("ten-h2", include_str!("../../../bench/ten-h2.toml")),
    ("ten-h3", include_str!("../../../bench/ten-h3.toml")),
];

/// The names of the built-in instances, in the order they run.
pub const INSTANCES: [&str; 11] = {
    let mut names = [""; 11];
    let mut i = 0;
    while i < BUILT_IN.len() {
        names[i] = BUILT_IN[i].0;
        i += 1;
    }
    names
};

/// The built-in instance `name`, checked.
fn built_in(name: &str, text: &str) -> Result<(String, Scenario), LabError> {
    Ok((name.to_string(), Scenario::from_toml_str(text, &format!("bench/{name}.toml"))?))
}

/// The instances to run, (name, scenario), every one checked before any
/// runs: the files or built-in instances named, or every built-in one. A
/// name that is not a file but a built-in instance's is that instance.
pub(crate) fn instances(paths: &[PathBuf]) -> Result<Vec<(String, Scenario)>, LabError> {
    if paths.is_empty() {
        return BUILT_IN.iter().map(|(name, text)| built_in(name, text)).collect();
    }
    paths
        .iter()
        .map(|path| {
            let named = BUILT_IN.iter().find(|(name, _)| Path::new(name) == path);
            match named {
                Some((name, text)) if !path.exists() => built_in(name, text),
                _ => {
                    let name = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
                    Ok((name, Scenario::load(path)?))
                }
            }
        })
        .collect()
}

/// The first game alone, exact against brute force (when its tree fits the
/// brute-force node limit), on `threads` threads: the per-game comparison.
fn first_game(scenario: &Scenario, options: &Options, threads: usize, bar: &dyn Bar) -> Result<FirstGame, LabError> {
    use rhgame::{SolveOptions, Solver};
    let model = &scenario.model;
    let root = model.initial_state(&scenario.x0);
    let solve_options = SolveOptions::new(scenario.period);
    let pool = pool(threads)?;
    let solve = |solver: &dyn Solver, reps: usize| -> Result<(rhgame::Solution, f64), LabError> {
        let mut times = Vec::new();
        let mut last = None;
        for _ in 0..reps.max(1) {
            let (solution, seconds) = timed_in(&pool, || solver.solve(model, &root, solve_options));
            last = Some(solution?);
            times.push(seconds);
            bar.inc(1);
        }
        times.sort_by(f64::total_cmp);
        Ok((last.expect("one solve"), times[times.len() / 2]))
    };
    let (exact, exact_s) = solve(SolverKind::Exact.build().as_ref(), options.reps)?;
    let tree = estimate::brute_tree_size(model, &root);
    let brute = if tree <= options.brute_max_nodes {
        let reps = if tree < 1e7 { options.reps } else { 1 };
        bar.inc_length(reps.max(1) as u64);
        let (brute, brute_s) = solve(SolverKind::Brute.build().as_ref(), reps)?;
        if brute.path != exact.path {
            return Err(LabError::Failed("brute force and exact disagree on the first game".to_string()));
        }
        Some((brute.nodes, brute_s))
    } else {
        None
    };
    Ok((exact.nodes, exact_s, brute, tree))
}

/// Runs the benchmarks and returns the report; with `write`, also
/// replaces the "Solver benchmarks" section of that file (creating it).
/// The bar on `progress` counts games; each phase (`k5: exact, 2 threads`)
/// is its prefix and a note of the bar.
///
/// # Errors
/// [`LabError`]: an instance that is not a valid scenario (before any
/// runs), a run over its budget, solvers that disagree, a file that cannot
/// be read or written, [`LabError::Stopped`].
pub fn bench(options: &Options, progress: &dyn Progress) -> Result<Report, LabError> {
    let threads = match options.threads {
        Some(0) => return Err(LabError::Input("threads must be at least 1".to_string())),
        Some(n) => n,
        None => std::thread::available_parallelism().map_or(1, std::num::NonZero::get),
    };
    let scenarios = instances(&options.instances)?;
    let reps = options.reps.max(1) as u64;
    // Exact runs on all threads and on one, and the first game alone; brute
    // force joins the total where it runs.
    let total = scenarios.iter().map(|(_, s)| 2 * reps * games(s) + reps).sum();
    let bar = progress.bar(total, "games");
    let bar = bar.as_ref();
    let phase = |name: &str, what: &str| {
        bar.set_prefix(&format!("{name}: {what} "));
        bar.note(&format!("bench: {name}: {what}"));
        if progress.stopped() { Err(LabError::Stopped) } else { Ok(()) }
    };
    let mut rows = Vec::new();
    for (name, scenario) in scenarios {
        phase(&name, &format!("exact, {}", count(threads, "thread")))?;
        let all = timed(&scenario, SolverKind::Exact, threads, options.reps, bar)?;
        phase(&name, "exact, 1 thread")?;
        let one = timed(&scenario, SolverKind::Exact, 1, options.reps, bar)?;
        if one.run.steps != all.run.steps || one.run.nodes() != all.run.nodes() {
            return Err(LabError::Failed(format!(
                "{name}: the exact solver's results or node counts depend on the thread count"
            )));
        }
        let estimate = brute_estimate(&scenario, &all.run);
        let brute = if estimate <= options.brute_max_nodes {
            phase(&name, &format!("brute force ({estimate:.2e} nodes)"))?;
            let reps = if estimate < 1e7 { options.reps } else { 1 };
            bar.inc_length(reps.max(1) as u64 * games(&scenario));
            let b = timed(&scenario, SolverKind::Brute, threads, reps, bar)?;
            if b.run.steps != all.run.steps {
                return Err(LabError::Failed(format!("{name}: brute force and exact disagree")));
            }
            Some((b.run.nodes(), b.median))
        } else {
            None
        };
        phase(&name, "first game")?;
        let first_game = first_game(&scenario, options, threads, bar)?;
        let model = &scenario.model;
        rows.push(Row {
            first_game,
            name,
            shape: format!(
                "n={} m={} h={} T={} K={}",
                model.graph.n(),
                model.graph.m(),
                model.horizon,
                scenario.period,
                scenario.steps
            ),
            exact_nodes: all.run.nodes(),
            exact_all: all.median,
            exact_one: one.median,
            brute,
            brute_estimate: estimate,
        });
    }
    bar.finish();
    let markdown = render(&rows, threads, options.reps);
    let Some(file) = &options.write else {
        return Ok(Report { markdown, written: None });
    };
    write_section(file, HEADING, &markdown)?;
    Ok(Report { markdown, written: Some(file.clone()) })
}

const HEADING: &str = "## Solver benchmarks";

/// Replaces the section under `heading` (a `## ` line, up to the next
/// one) of `file` with `section`, leaving the rest of the file as it is;
/// the section is added at the end when the file has none, and the file
/// is created when missing.
pub(crate) fn write_section(file: &Path, heading: &str, section: &str) -> Result<(), LabError> {
    let previous = match std::fs::read_to_string(file) {
        Ok(text) => text,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
        Err(e) => return Err(LabError::io(format!("cannot read {}", file.display()), e)),
    };
    let text = replace_section(&previous, heading, section);
    std::fs::write(file, text).map_err(|e| LabError::io(format!("cannot write {}", file.display()), e))
}

fn replace_section(previous: &str, heading: &str, section: &str) -> String {
    let mut out = String::new();
    if previous.trim().is_empty() {
        out.push_str("# Benchmarks\n\n");
        out.push_str(section);
        return out;
    }
    if let Some(start) = previous.find(heading) {
        let rest = &previous[start + heading.len()..];
        let end = rest.find("\n## ").map_or(previous.len(), |i| start + heading.len() + i + 1);
        out.push_str(&previous[..start]);
        out.push_str(section);
        // One blank line before the heading that follows.
        if end < previous.len() && !section.ends_with("\n\n") {
            out.push_str(if section.ends_with('\n') { "\n" } else { "\n\n" });
        }
        out.push_str(&previous[end..]);
    } else {
        out.push_str(previous.trim_end());
        out.push_str("\n\n");
        out.push_str(section);
    }
    out
}

#[expect(clippy::cast_precision_loss, reason = "reporting")]
fn render(rows: &[Row], threads: usize, reps: usize) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{HEADING}\n");
    let _ = writeln!(
        s,
        "Generated by `cargo run --release -- bench --write BENCHMARKS.md` ({} available; median of {} per \
         configuration, brute force once when its run needs 1e7 nodes or more). Times are whole runs \
         (every game of the scenario), all measured in the same process. Nodes: steps evaluated \
         (a pair of moves applied to a state).\n",
        count(threads, "thread"),
        count(reps, "run")
    );
    let _ = writeln!(
        s,
        "| instance | shape | exact nodes | brute nodes | node ratio | exact s ({threads} thr) | exact s (1 thr) | thread speed-up | brute s | time ratio |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|");
    let rate = rows.iter().filter_map(|r| r.brute).map(|(n, t)| n as f64 / t).fold(0.0, f64::max);
    for r in rows {
        let (brute_nodes, brute_time, time_ratio) = match r.brute {
            Some((n, t)) => (format!("{n}"), format!("{t:.3}"), format!("{:.0}x", t / r.exact_all)),
            None if rate > 0.0 => {
                let t = r.brute_estimate / rate;
                (
                    format!("~{:.2e} (estimate, not run)", r.brute_estimate),
                    format!("~{} (estimate)", human_time(t)),
                    format!("~{:.0}x", t / r.exact_all),
                )
            }
            None => (format!("~{:.2e} (estimate, not run)", r.brute_estimate), "-".into(), "-".into()),
        };
        let node_ratio = r.brute.map_or(r.brute_estimate, |(n, _)| n as f64) / r.exact_nodes.max(1) as f64;
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {:.0}x | {:.3} | {:.3} | {:.2}x | {} | {} |",
            r.name,
            r.shape,
            r.exact_nodes,
            brute_nodes,
            node_ratio,
            r.exact_all,
            r.exact_one,
            r.exact_one / r.exact_all,
            brute_time,
            time_ratio
        );
    }
    if rate > 0.0 {
        let _ = writeln!(s, "\nBrute force ran at up to {rate:.3e} nodes/s; estimates of runs not made use that rate.");
    }
    let _ = writeln!(
        s,
        "\n### First game only\n\nThe first game of each run, solved alone by both solvers where brute force's \
         tree fits the node limit (identical paths checked), on {}.\n",
        count(threads, "thread")
    );
    let _ = writeln!(s, "| instance | exact nodes | brute nodes | node ratio | exact s | brute s | time ratio |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|");
    for r in rows {
        let (exact_nodes, exact_s, brute, tree) = r.first_game;
        let (bn, bs, ratio) = match brute {
            Some((n, t)) => (n.to_string(), format!("{t:.3}"), format!("{:.0}x", t / exact_s.max(1e-9))),
            None => (format!("~{tree:.2e} (estimate, not run)"), "-".into(), "-".into()),
        };
        let node_ratio = brute.map_or(tree, |(n, _)| n as f64) / exact_nodes.max(1) as f64;
        let _ = writeln!(s, "| {} | {exact_nodes} | {bn} | {node_ratio:.0}x | {exact_s:.4} | {bs} | {ratio} |", r.name);
    }
    if let Some(best) = rows.iter().rfind(|r| r.name.starts_with("scale-") && r.exact_all <= 10.0) {
        let _ = writeln!(
            s,
            "\nHeadline: the largest `scale` instance solved within 10 s is **{}** ({:.2} s).",
            best.name, best.exact_all
        );
    }
    s
}

fn human_time(seconds: f64) -> String {
    if seconds < 120.0 {
        format!("{seconds:.0} s")
    } else if seconds < 7200.0 {
        format!("{:.0} min", seconds / 60.0)
    } else if seconds < 172_800.0 {
        format!("{:.0} h", seconds / 3600.0)
    } else {
        format!("{:.0} days", seconds / 86400.0)
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;

    #[test]
    fn timed_work_runs_on_the_pool_it_is_given() {
        for threads in [1, 3] {
            let (seen, seconds) = timed_in(&pool(threads).unwrap(), rayon::current_num_threads);
            assert_eq!(seen, threads);
            assert!(seconds >= 0.0);
        }
    }

    #[test]
    fn replaces_only_its_own_section() {
        let before = "# Benchmarks\n\n## Solver benchmarks\nold\n\n## Sweep throughput\nkeep\n";
        let after = replace_section(before, HEADING, "## Solver benchmarks\nnew\n\n");
        assert_eq!(after, "# Benchmarks\n\n## Solver benchmarks\nnew\n\n## Sweep throughput\nkeep\n");
        let appended =
            replace_section("# Benchmarks\n\n## Sweep throughput\nkeep\n", HEADING, "## Solver benchmarks\nnew\n");
        assert!(appended.contains("keep") && appended.ends_with("new\n"));
        assert!(replace_section("", HEADING, "## Solver benchmarks\nx\n").starts_with("# Benchmarks"));
        // A section without its closing blank line still leaves one before
        // the next heading.
        let tight = replace_section(before, HEADING, "## Solver benchmarks\nnew\n");
        assert_eq!(tight, "# Benchmarks\n\n## Solver benchmarks\nnew\n\n## Sweep throughput\nkeep\n");
    }

    #[test]
    fn instances_are_files_or_the_names_of_built_in_ones() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../bench");
        let options =
            |names: &[&str]| Options { instances: names.iter().map(PathBuf::from).collect(), ..Options::default() };
        let got = instances(&options(&["k5", dir.join("ten-h2.toml").to_str().unwrap()]).instances).unwrap();
        let names: Vec<&str> = got.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, ["k5", "ten-h2"]);
        assert_eq!(got[0].1.model.graph.n(), 5);
        let all = instances(&Options::default().instances).unwrap();
        assert_eq!(all.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>(), INSTANCES);
        let err = instances(&options(&["k9"]).instances).unwrap_err();
        assert!(err.is_input());
        assert!(err.to_string().starts_with("k9: cannot read scenario file"), "{err}");
    }

    #[test]
    fn every_instance_of_bench_is_built_in() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../bench");
        let mut on_disk: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .filter_map(|e| e.unwrap().file_name().to_string_lossy().strip_suffix(".toml").map(str::to_string))
            .collect();
        on_disk.sort();
        let mut built: Vec<String> = BUILT_IN.iter().map(|(n, _)| (*n).to_string()).collect();
        built.sort();
        assert_eq!(built, on_disk);
        for (name, text) in BUILT_IN {
            assert_eq!(std::fs::read_to_string(dir.join(format!("{name}.toml"))).unwrap(), text);
        }
    }
}
