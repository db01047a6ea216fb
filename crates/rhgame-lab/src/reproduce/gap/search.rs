//! The search for a reading of the model that reproduces the paper's Table
//! exnew: the six ratios of the table under every combination of the
//! reading keys of `gap-search.sweep.toml` and `gap-search-schemes.sweep.toml`,
//! each reading's runs judged both by links and on the states
//! ([`super::exnew`]). A reading is a grid point's values of every axis but
//! rho_A; readings are kept in case order, so the results do not depend on
//! the number of threads.

use std::fmt::Write as _;

use rhgame::Sweep;
use rhgame::sweep::column_value;
use rhgame::text::count;

use super::exnew::{self, Judgement, Outcome, TABLE_EXNEW};
use crate::LabError;
use crate::reproduce::context::Ctx;
use crate::reproduce::table::{Table, and_list, fixed, num};

/// The search's sweep files, in order.
pub(crate) const FILES: [&str; 2] = ["gap-search.sweep.toml", "gap-search-schemes.sweep.toml"];

/// The axis of the table's ratios (beta_strong = 1 in the base files).
const RATIO_KEY: &str = "attacker.rho";

/// The axes that quick mode holds at their first value.
const QUICK_FIXED: [&str; 3] = ["game.z_laplacian", "game.period", "game.steps"];

/// One reading tried and its runs.
#[derive(Clone, Debug)]
pub(crate) struct Tried {
    /// The value of every key of [`Search::keys`] ("" where its sweep file
    /// does not set it).
    pub(crate) values: Vec<String>,
    /// Its runs, one per ratio, in case order.
    pub(crate) outcomes: Vec<Outcome>,
}

impl Tried {
    /// The paper's verdicts matched under `judgement`, of 6.
    pub(crate) fn matched(&self, judgement: Judgement) -> usize {
        exnew::matched(&self.outcomes, judgement)
    }

    /// The most verdicts matched under either judgement.
    pub(crate) fn best_matched(&self) -> usize {
        Judgement::ALL.iter().map(|&j| self.matched(j)).max().unwrap_or(0)
    }

    /// The largest factor between its z_20 and the paper's.
    pub(crate) fn factor(&self) -> f64 {
        exnew::worst(&self.outcomes).factor
    }
}

/// The search's results.
#[derive(Default)]
pub(crate) struct Search {
    /// The reading keys (every axis but rho_A, over both files, in file
    /// order).
    pub(crate) keys: Vec<String>,
    /// Every key swept and its values (over both files, as run).
    pub(crate) axes: Vec<(String, Vec<String>)>,
    /// The readings, in case order.
    pub(crate) tried: Vec<Tried>,
    /// Runs made.
    pub(crate) runs: usize,
    /// Quick mode: [`QUICK_FIXED`] at their first value.
    pub(crate) quick: bool,
}

/// The cases of `sweep` to run: all, or in quick mode those whose axes of
/// [`QUICK_FIXED`] have their first value.
pub(crate) fn cases(sweep: &Sweep, quick: bool) -> Vec<u64> {
    let fixed: Vec<(usize, String)> = sweep
        .axes
        .iter()
        .enumerate()
        .filter(|(_, a)| quick && QUICK_FIXED.contains(&a.key.as_str()))
        .filter_map(|(i, a)| Some((i, column_value(a.values.first()?))))
        .collect();
    (0..sweep.cases())
        .filter(|&case| {
            let point = &sweep.points[sweep.locate(case).0];
            fixed.iter().all(|(i, v)| point.columns[*i] == *v)
        })
        .collect()
}

/// "no reading", "1 reading", "2 readings".
fn readings(n: usize) -> String {
    if n == 0 { "no reading".to_string() } else { count(n, "reading") }
}

/// Runs the search.
pub(crate) fn run(ctx: &Ctx) -> Result<Search, LabError> {
    let mut search = Search { keys: Vec::new(), axes: Vec::new(), tried: Vec::new(), runs: 0, quick: ctx.quick };
    for file in FILES {
        let sweep = ctx.sweep(file)?;
        let cases = cases(&sweep, ctx.quick);
        for axis in &sweep.axes {
            let fixed = ctx.quick && QUICK_FIXED.contains(&axis.key.as_str());
            let values: Vec<String> =
                axis.values.iter().take(if fixed { 1 } else { usize::MAX }).map(column_value).collect();
            match search.axes.iter_mut().find(|(k, _)| *k == axis.key) {
                Some((_, known)) => {
                    for v in values {
                        if !known.contains(&v) {
                            known.push(v);
                        }
                    }
                }
                None => search.axes.push((axis.key.clone(), values)),
            }
            if axis.key != RATIO_KEY && !search.keys.contains(&axis.key) {
                search.keys.push(axis.key.clone());
            }
        }
        let outcomes = ctx.runs_of(&sweep, &cases, |case, scenario, run| (case, Outcome::of(scenario, run)))?;
        search.runs += outcomes.len();
        for (case, outcome) in outcomes {
            let columns = &sweep.points[sweep.locate(case).0].columns;
            let value = |key: &str| {
                sweep.axes.iter().position(|a| a.key == key).map_or_else(String::new, |i| columns[i].clone())
            };
            let values: Vec<String> = search.keys.iter().map(|k| value(k)).collect();
            // rho_A is the files' last axis: a reading's runs are consecutive.
            match search.tried.last_mut() {
                Some(last) if last.values == values => last.outcomes.push(outcome),
                _ => search.tried.push(Tried { values, outcomes: vec![outcome] }),
            }
        }
    }
    Ok(search)
}

impl Search {
    /// `search.csv`: a row per reading and judgement: the reading's keys,
    /// the judgement, the verdicts matched of 6, the z_20 at each of the
    /// paper's ratios and the largest factor from the paper's z_20.
    pub(crate) fn table(&self) -> Table {
        let mut header: Vec<String> = self.keys.clone();
        header.extend(["judgement".to_string(), "verdicts_matched".to_string()]);
        header.extend(TABLE_EXNEW.iter().map(|p| format!("z20_ratio_{}", num(p.ratio))));
        header.push("largest_factor".to_string());
        let mut t = Table::new(&header.iter().map(String::as_str).collect::<Vec<_>>());
        for tried in &self.tried {
            let z: Vec<String> =
                exnew::paired(&tried.outcomes).iter().map(|(_, o)| o.map_or_else(String::new, |o| num(o.z))).collect();
            for j in Judgement::ALL {
                let mut row = tried.values.clone();
                row.extend([j.name().to_string(), tried.matched(j).to_string()]);
                row.extend(z.iter().cloned());
                row.push(num(tried.factor()));
                t.push(row);
            }
        }
        t
    }

    /// A reading in words: every key its file sets, with its value.
    pub(crate) fn label(&self, tried: &Tried) -> String {
        self.keys
            .iter()
            .zip(&tried.values)
            .map(|(k, v)| format!("{k} = {v}"))
            .filter(|p| !p.ends_with("= "))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The reading that matches most verdicts (under either judgement),
    /// then has the smallest z_20 factor; the first such.
    pub(crate) fn best(&self) -> Option<&Tried> {
        self.tried.iter().reduce(|a, b| {
            let better = b.best_matched() > a.best_matched()
                || b.best_matched() == a.best_matched() && b.factor().total_cmp(&a.factor()).is_lt();
            if better { b } else { a }
        })
    }

    /// The reading whose z_20 are closest to the paper's (smallest largest
    /// factor), then matches most verdicts; the first such.
    pub(crate) fn closest(&self) -> Option<&Tried> {
        self.tried.iter().reduce(|a, b| {
            let better = match b.factor().total_cmp(&a.factor()) {
                std::cmp::Ordering::Less => true,
                std::cmp::Ordering::Equal => b.best_matched() > a.best_matched(),
                std::cmp::Ordering::Greater => false,
            };
            if better { b } else { a }
        })
    }

    /// How many readings reproduce all 6 verdicts under `judgement`.
    pub(crate) fn reproducing(&self, judgement: Judgement) -> usize {
        self.tried.iter().filter(|t| t.matched(judgement) == TABLE_EXNEW.len()).count()
    }

    /// How many readings reproduce all 6 verdicts on the states at some
    /// tolerance.
    pub(crate) fn reproducing_at_some_tolerance(&self) -> usize {
        self.tried.iter().filter(|t| exnew::tolerances(&t.outcomes).is_some()).count()
    }

    /// How many readings have every z_20 within 10% of the paper's.
    pub(crate) fn z_reproducing(&self) -> usize {
        self.tried.iter().filter(|t| exnew::z_reproduced(&t.outcomes)).count()
    }

    /// The report's paragraph on the search.
    pub(crate) fn paragraph(&self) -> String {
        let axes: Vec<String> = self.axes.iter().map(|(k, v)| format!("{k} ({})", v.join(", "))).collect();
        let mut s = format!(
            "**Search.** `gap-search.sweep.toml` and `gap-search-schemes.sweep.toml` run the table's ratios under \
             every combination of {}{}: {} ({}), each judged by links and on the final states (cluster_tol = {}). They cover the example's open points: game.steps = 21 reads \"k = 20\" as x[21], and \
             model.supply reads kappa_A = rho_A as e_A[0] = kappa_A (after_step) or e_A[0] = kappa_A + rho_A \
             (before_step). ",
            and_list(&axes),
            if self.quick {
                " (quick mode: game.z_laplacian, game.period and game.steps at their first value)"
            } else {
                ""
            },
            count(self.tried.len(), "reading"),
            count(self.runs, "run"),
            exnew::STATE_TOL,
        );
        let links = self.reproducing(Judgement::Links);
        let states = self.reproducing(Judgement::States);
        let _ = write!(
            s,
            "All 6 consensus verdicts are reproduced by {} judged by links and by {} judged on the states \
             ({} at some tolerance). ",
            readings(links),
            readings(states),
            self.reproducing_at_some_tolerance(),
        );
        if let Some(closest) = self.closest() {
            let exnew::Worst { factor: f, at, z } = exnew::worst(&closest.outcomes);
            let _ = write!(
                s,
                "{} every z_20 within 10% of the paper's. The closest z_20 are those of {}: off by a \
                 factor of up to {} (at rho_A/beta_strong = {}: {} against the paper's {}), with {} and {} of the \
                 6 verdicts matched by links and on the states. ",
                match self.z_reproducing() {
                    0 => "None of them has".to_string(),
                    1 => "1 of them has".to_string(),
                    n => format!("{n} of them have"),
                },
                self.label(closest),
                fixed(f, 1),
                num(at.ratio),
                z.map_or_else(|| "no run".to_string(), |z| fixed(z, 3)),
                num(at.z20),
                closest.matched(Judgement::Links),
                closest.matched(Judgement::States),
            );
        }
        s.push_str("`search.csv` has every reading, judgement, z_20 and factor.\n");
        s
    }
}
