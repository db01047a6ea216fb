//! The files of a parameter sweep (paper Sec. 8's quantities over a grid;
//! README, "Sweeps"): `cases.csv`, one row per case, `aggregate.csv`, one
//! row per grid point, and `timings.csv`.
//!
//! `cases.csv` is `case,point,state`, the point columns (the sweep's axis
//! keys, then its derived keys), then the result columns: [`RESULTS`] in
//! every sweep, [`DEFENDER_TOTAL`] in a sweep with a general-sum grid
//! point, then the [`step_totals`] of each report step. `aggregate.csv` is
//! `point`, the point columns, `cases`, then the [`STATISTICS`] of every
//! result column. A point column's type is that of the scenario key it
//! sets ([`point_column`]).

use std::borrow::Cow;

use super::{Column, ColumnType};

/// The first columns of `cases.csv`, before the point columns.
pub const CASE_COLUMNS: [Column; 3] = [
    Column::fixed("case", ColumnType::Integer, "the case index: point times the states per point, plus state"),
    Column::fixed("point", ColumnType::Integer, "the grid point, row-major in the order of the axes, from 0"),
    Column::fixed("state", ColumnType::Integer, "the initial state of the point, from 0"),
];

/// The result columns of every sweep, after the point columns of
/// `cases.csv`: totals over the run.
pub const RESULTS: [Column; 9] = [
    Column::fixed("total_applied_utility", ColumnType::Float, "the sum of the applied utilities r_k over the run"),
    Column::fixed("final_z", ColumnType::Float, "z_{K-1}, the state difference of x[K]"),
    Column::fixed("clusters_by_links", ColumnType::Integer, "the number of link clusters"),
    Column::fixed("clusters_by_state", ColumnType::Integer, "the number of state clusters"),
    Column::fixed("consensus", ColumnType::Bool, "1 iff the link clusters number one"),
    Column::fixed("normal_attacks", ColumnType::Integer, "edge-steps normally attacked, the sum of |N_k|"),
    Column::fixed("strong_attacks", ColumnType::Integer, "edge-steps strongly attacked, the sum of |S_k|"),
    Column::fixed("recoveries", ColumnType::Integer, "edge-steps recovered, the sum of |D_k|"),
    Column::fixed("nodes", ColumnType::Integer, "the solver's nodes over all games"),
];

/// The result column a sweep with a general-sum grid point adds after
/// [`RESULTS`].
pub const DEFENDER_TOTAL: Column = Column::fixed(
    "total_defender_utility",
    ColumnType::Float,
    "the sum of the defender's utilities r^D_k (-r_k at a zero-sum point)",
);

/// The totals up to a report step k, in the order of their columns: the
/// name before `_to_k`, the type and what is summed over the steps 0..=k.
const STEP_TOTALS: [(&str, ColumnType, &str); 4] = [
    ("strong", ColumnType::Integer, "edge-steps strongly attacked, the sum of |S_t|"),
    ("normal", ColumnType::Integer, "edge-steps normally attacked, the sum of |N_t|"),
    ("recovered", ColumnType::Integer, "edge-steps recovered, the sum of |D_t|"),
    ("utility", ColumnType::Float, "the sum of the applied utilities r_t"),
];

/// The total up to a report step that a sweep with a general-sum grid
/// point adds after [`STEP_TOTALS`].
const STEP_DEFENDER_TOTAL: (&str, ColumnType, &str) =
    ("defender_utility", ColumnType::Float, "the sum of the defender's utilities r^D_t");

/// The summary statistics of `aggregate.csv`, suffixed to each result
/// column (`final_z_mean`), and what they are over a grid point's initial
/// states.
pub const STATISTICS: [(&str, &str); 4] = [
    ("mean", "the mean"),
    ("std", "the population standard deviation"),
    ("min", "the least value"),
    ("max", "the greatest value"),
];

/// The columns of `timings.csv`.
pub const TIMINGS: [Column; 2] = [
    Column::fixed("case", ColumnType::Integer, "the case index"),
    Column::fixed("seconds", ColumnType::Float, "the wall-clock seconds of the case"),
];

/// The first column of `aggregate.csv`, before the point columns.
pub const AGGREGATE_POINT: Column =
    Column::fixed("point", ColumnType::Integer, "the grid point, row-major in the order of the axes, from 0");

/// The column of `aggregate.csv` after the point columns.
pub const AGGREGATE_CASES: Column =
    Column::fixed("cases", ColumnType::Integer, "the number of cases (initial states) of the grid point");

fn step_total(k: usize, (what, ty, meaning): (&str, ColumnType, &str)) -> Column {
    Column::new(format!("{what}_to_{k}"), ty, format!("{meaning}, t = 0..={k}"))
}

/// The columns of report step `k` (`strong_to_9`, ...): the strong, normal
/// and recovered edge-steps and the applied utility summed over the steps
/// 0..=k, then the defender's utility when `general_sum`.
#[must_use]
pub fn step_totals(k: usize, general_sum: bool) -> Vec<Column> {
    let defender = general_sum.then_some(STEP_DEFENDER_TOTAL);
    STEP_TOTALS.into_iter().chain(defender).map(|total| step_total(k, total)).collect()
}

/// The result columns of a sweep with `report_steps`, general-sum or not:
/// [`RESULTS`], then [`DEFENDER_TOTAL`] when general-sum, then the
/// [`step_totals`] of each report step.
#[must_use]
pub fn result_columns(report_steps: &[usize], general_sum: bool) -> Vec<Column> {
    let mut out = RESULTS.to_vec();
    if general_sum {
        out.push(DEFENDER_TOTAL);
    }
    for &k in report_steps {
        out.extend(step_totals(k, general_sum));
    }
    out
}

/// The result column named `name`, of any sweep (`final_z`,
/// `defender_utility_to_9`); `None` for a name that is none.
#[must_use]
pub fn result_column(name: &str) -> Option<Column> {
    if let Some(c) = RESULTS.iter().chain([&DEFENDER_TOTAL]).find(|c| c.name == name) {
        return Some(c.clone());
    }
    let (what, digits) = name.rsplit_once("_to_")?;
    let k: usize = digits.parse().ok().filter(|k: &usize| k.to_string() == digits)?;
    STEP_TOTALS.into_iter().chain([STEP_DEFENDER_TOTAL]).find(|t| t.0 == what).map(|total| step_total(k, total))
}

/// The column of the scenario key `key` (an axis or derived key of a
/// sweep): of the type of the key's values (integer for counts, float for
/// numbers and energies, text for named options, byte sizes, files and
/// arrays), text for a key that is not a scenario key.
#[must_use]
pub fn point_column(key: &str) -> Column {
    let (ty, what) = crate::scenario::column_type(key).unwrap_or((ColumnType::Text, "not a scenario key"));
    Column::new(key.to_string(), ty, format!("the value of `{key}` at the grid point: {what}"))
}

/// The columns of `cases.csv` for a sweep with the point columns `points`
/// (axis keys, then derived keys), `report_steps`, general-sum or not.
#[must_use]
pub fn cases_columns(points: &[String], report_steps: &[usize], general_sum: bool) -> Vec<Column> {
    let mut out = CASE_COLUMNS.to_vec();
    out.extend(points.iter().map(|key| point_column(key)));
    out.extend(result_columns(report_steps, general_sum));
    out
}

/// The column of statistic `statistic` (one of [`STATISTICS`]) of the
/// result column `result`.
fn statistic_column(result: &Column, (statistic, what): (&str, &str)) -> Column {
    Column::new(
        format!("{}_{statistic}", result.name),
        ColumnType::Float,
        format!("{what} of {} over the point's initial states", result.name),
    )
}

/// The columns of `aggregate.csv` for a sweep with the point columns
/// `points`, `report_steps`, general-sum or not.
#[must_use]
pub fn aggregate_columns(points: &[String], report_steps: &[usize], general_sum: bool) -> Vec<Column> {
    let mut out = vec![AGGREGATE_POINT];
    out.extend(points.iter().map(|key| point_column(key)));
    out.push(AGGREGATE_CASES);
    for result in result_columns(report_steps, general_sum) {
        out.extend(STATISTICS.iter().map(|&s| statistic_column(&result, s)));
    }
    out
}

/// The statistic column of `aggregate.csv` named `name`
/// (`consensus_mean`); `None` for a name that is none.
#[must_use]
pub fn statistic_column_named(name: &str) -> Option<Column> {
    STATISTICS.iter().find_map(|&s| {
        let result = result_column(name.strip_suffix(s.0)?.strip_suffix('_')?)?;
        Some(statistic_column(&result, s))
    })
}

/// A column that rhgame does not write, read back from a file: text.
#[must_use]
pub fn unknown_column(name: &str) -> Column {
    Column {
        name: Cow::Owned(name.to_string()),
        ty: ColumnType::Text,
        meaning: Cow::Borrowed("not a column rhgame writes"),
    }
}
