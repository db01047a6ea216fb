//! Running a sweep's cases: one case to its totals ([`Sweep::run_case`], a
//! row of `cases.csv`), and for callers that need more than the per-case
//! totals of `cases.csv`: the cumulative utility at every step, the attacks
//! of one step, the trajectory. [`Sweep::map_runs`] runs the cases in
//! parallel on the current rayon pool, hands each case's whole
//! [`rolling::Run`] to a caller-supplied reducer and returns the reduced
//! values in the order the cases were given, so the result does not depend
//! on the number of threads or on which case finished first.
//! [`try_map_cases`] is the parallel loop under every runner of cases
//! (this one, `rhgame sweep` and the Python `sweep`): when cases fail, the
//! error is that of the lowest-numbered failing case, whatever the thread
//! count and timing.
//!
//! ```
//! use std::path::Path;
//! use rhgame::Sweep;
//! let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
//! let text = "base = \"path4.toml\"\n[axes]\n\"game.horizon\" = [1, 2]\n\
//!             [initial_states]\ncount = 3\nlow = -1.0\nhigh = 1.0\nseed = 5\n";
//! let sweep = Sweep::from_toml_str(text, "s.sweep.toml", &examples).unwrap();
//! let cases: Vec<u64> = (0..sweep.cases()).collect();
//! // The applied utility of the first step of every case.
//! let first = sweep.map_runs(&cases, |_case, _scenario, run| run.steps[0].outcome.payoff).unwrap();
//! assert_eq!(first.len(), 6);
//! ```

use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

use rayon::prelude::*;

use super::results::{self, CaseResult};
use super::types::Sweep;
use crate::report::Summary;
use crate::rolling::{self, Run, RunError};
use crate::scenario::Scenario;

/// A case of a sweep whose run failed.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
#[error("case {case} (grid point {point}: {point_description}; initial state {state})")]
pub struct CaseError {
    /// The case index.
    pub case: u64,
    /// Its grid point.
    pub point: usize,
    /// The grid point's columns, "game.a = 0.35, game.horizon = 2".
    pub point_description: String,
    /// Its initial state j.
    pub state: u64,
    /// Why the run failed.
    #[source]
    pub source: Box<RunError>,
}

/// Runs `work(case)` for every case of `cases` in parallel on the current
/// rayon pool and returns the values in the order of `cases`.
///
/// Once a case has failed, the cases numbered above it are not started
/// (their values would not be returned); those below it still run, as one
/// of them may fail too. So the work done after a failure is bounded, and
/// the error returned is always the same.
///
/// # Errors
/// The lowest-numbered failing case and its error, whatever the number of
/// threads and whichever case failed first.
pub fn try_map_cases<T, E, F>(cases: &[u64], work: F) -> Result<Vec<T>, (u64, E)>
where
    T: Send,
    E: Send,
    F: Fn(u64) -> Result<T, E> + Sync,
{
    let lowest_failed = AtomicU64::new(u64::MAX);
    let results: Vec<Option<Result<T, E>>> = cases
        .par_iter()
        .map(|&case| {
            if case > lowest_failed.load(Ordering::Relaxed) {
                return None;
            }
            let result = work(case);
            if result.is_err() {
                lowest_failed.fetch_min(case, Ordering::Relaxed);
            }
            Some(result)
        })
        .collect();
    let mut values = Vec::with_capacity(cases.len());
    let mut lowest: Option<(u64, E)> = None;
    for (&case, result) in cases.iter().zip(results) {
        match result {
            Some(Ok(value)) => values.push(value),
            Some(Err(e)) if lowest.as_ref().is_none_or(|(failed, _)| case < *failed) => lowest = Some((case, e)),
            // A case skipped above a failed one, or a higher failure.
            Some(Err(_)) | None => {}
        }
    }
    match lowest {
        Some(failure) => Err(failure),
        None => Ok(values),
    }
}

impl Sweep {
    /// Runs one case.
    ///
    /// # Errors
    /// A [`rolling::RunError`] when one of its games exceeds the node or
    /// memory budget.
    ///
    /// # Panics
    /// When `case >= self.cases()`.
    pub fn run_case(&self, case: u64) -> Result<CaseResult, rolling::RunError> {
        self.run_case_monitored(case, None)
    }

    /// As [`Sweep::run_case`], its searches watched by `monitor`.
    ///
    /// # Errors
    /// As [`Sweep::run_case`], and [`crate::SolveError::Interrupted`] (in
    /// the [`rolling::RunError`]) when the monitor was cancelled.
    ///
    /// # Panics
    /// When `case >= self.cases()`.
    pub fn run_case_monitored(
        &self,
        case: u64,
        monitor: Option<&crate::solver::Monitor>,
    ) -> Result<CaseResult, rolling::RunError> {
        let clock = Instant::now();
        let scenario = self.scenario(case);
        let run = rolling::simulate_monitored(&scenario, scenario.solver.build().as_ref(), &mut [], monitor)?;
        let summary = Summary::new(&self.base, &scenario, &run);
        let general = self.general_sum;
        Ok(CaseResult {
            case,
            total_applied_utility: summary.total_applied_utility,
            final_z: summary.final_z + 0.0,
            clusters_by_links: summary.clusters_by_links.len() as u64,
            clusters_by_state: summary.clusters_by_state.len() as u64,
            consensus: summary.consensus,
            normal_attacks: summary.actions.normal,
            strong_attacks: summary.actions.strong,
            recoveries: summary.actions.recovered,
            nodes: summary.solver.nodes,
            total_defender_utility: general
                .then(|| run.steps.iter().map(|s| s.outcome.defender_payoff).sum::<f64>() + 0.0),
            to_steps: self
                .report_steps
                .iter()
                .map(|&k| results::Cumulative::of(&run.steps[..=k.min(run.steps.len().saturating_sub(1))], general))
                .collect(),
            seconds: clock.elapsed().as_secs_f64(),
        })
    }

    /// Runs `cases` (indices below [`Sweep::cases`]) in parallel on the
    /// current rayon pool and returns `reduce(case, scenario, run)` for each,
    /// in the order of `cases`. `reduce` may be called from several threads
    /// at once and in any order (a progress counter can live in it); what it
    /// returns for a case depends on that case alone.
    ///
    /// # Errors
    /// The [`CaseError`] of the lowest-numbered case in `cases` whose run
    /// failed (a game over the scenario's node budget), whatever the number
    /// of threads ([`try_map_cases`]).
    ///
    /// # Panics
    /// When a case is not below [`Sweep::cases`].
    pub fn map_runs<T, F>(&self, cases: &[u64], reduce: F) -> Result<Vec<T>, CaseError>
    where
        T: Send,
        F: Fn(u64, &Scenario, &Run) -> T + Sync,
    {
        try_map_cases(cases, |case| {
            let scenario = self.scenario(case);
            match rolling::simulate(&scenario, scenario.solver.build().as_ref(), &mut []) {
                Ok(run) => Ok(reduce(case, &scenario, &run)),
                Err(source) => {
                    let (point, state) = self.locate(case);
                    Err(CaseError {
                        case,
                        point,
                        point_description: self.describe_point(point),
                        state,
                        source: Box::new(source),
                    })
                }
            }
        })
        .map_err(|(_, err)| err)
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;

    fn sweep(text: &str) -> Sweep {
        let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
        Sweep::from_toml_str(text, "s.sweep.toml", &examples).unwrap()
    }

    #[test]
    fn results_come_in_case_order_and_match_single_runs() {
        let s = sweep(
            "base = \"path4.toml\"\n[axes]\n\"game.horizon\" = [1, 2]\n\
             [initial_states]\ncount = 4\nlow = -1.0\nhigh = 1.0\nseed = 9\n",
        );
        let cases: Vec<u64> = (0..s.cases()).rev().collect();
        let got = s.map_runs(&cases, |case, scenario, run| (case, scenario.x0.clone(), run.clone())).unwrap();
        assert_eq!(got.iter().map(|g| g.0).collect::<Vec<_>>(), cases);
        for (case, x0, run) in &got {
            let scenario = s.scenario(*case);
            assert_eq!(&scenario.x0, x0);
            let alone = rolling::simulate(&scenario, scenario.solver.build().as_ref(), &mut []).unwrap();
            assert_eq!(alone.steps, run.steps);
            // The same totals as the sweep's own case runner.
            let record = s.run_case(*case).unwrap();
            assert_eq!(record.total_applied_utility.to_bits(), (run.total_applied_utility() + 0.0).to_bits());
        }
        // One thread gives the same values.
        let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
        let one = pool.install(|| s.map_runs(&cases, |_, _, run| run.total_applied_utility())).unwrap();
        assert_eq!(one, got.iter().map(|g| g.2.total_applied_utility()).collect::<Vec<_>>());
    }

    #[test]
    fn the_lowest_failing_case_is_reported_on_any_number_of_threads() {
        // Cases 3, 7, 8 and 40 fail; the work does not depend on timing.
        let work = |case: u64| if [3, 7, 8, 40].contains(&case) { Err(format!("case {case}")) } else { Ok(case * 2) };
        let cases: Vec<u64> = (0..64).collect();
        let ok: Vec<u64> = (0..64).filter(|c| ![3, 7, 8, 40].contains(c)).collect();
        for threads in [1, 2, 4] {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            for _ in 0..20 {
                assert_eq!(pool.install(|| try_map_cases(&cases, work)), Err((3, "case 3".to_string())), "{threads}");
                // Given in any order, the lowest-numbered one still.
                let reversed: Vec<u64> = cases.iter().rev().copied().collect();
                assert_eq!(pool.install(|| try_map_cases(&reversed, work)).unwrap_err().0, 3, "{threads}");
                let values = pool.install(|| try_map_cases(&ok, work)).unwrap();
                assert_eq!(values, ok.iter().map(|c| c * 2).collect::<Vec<_>>());
            }
        }
    }

    #[test]
    fn a_failing_case_is_named() {
        let s = sweep("base = \"path4.toml\"\n[axes]\n\"game.max_nodes\" = [1000000000, 10]\n");
        let err = s.map_runs(&[0, 1], |_, _, run| run.steps.len()).unwrap_err();
        assert_eq!((err.case, err.point, err.state), (1, 1, 0));
        assert!(err.source.to_string().contains("game.max_nodes = 10 nodes"), "{}", err.source);
        assert_eq!((err.source.game, err.source.k), (1, 0));
        assert!(matches!(err.source.error, crate::SolveError::NodeBudget { max_nodes: 10, .. }));
        // Two failing cases, given highest first: the lower one is named.
        let s = sweep("base = \"path4.toml\"\n[axes]\n\"game.max_nodes\" = [1000000000, 10, 20]\n");
        for threads in [1, 2] {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            for _ in 0..5 {
                let err = pool.install(|| s.map_runs(&[2, 1, 0], |_, _, run| run.steps.len())).unwrap_err();
                assert_eq!(err.case, 1, "{threads} threads");
            }
        }
    }
}
