//! What a sweep writes: one [`CaseResult`] per case, kept in a journal as
//! cases finish, then rendered into `cases.csv`, `aggregate.csv` and
//! `timings.csv`; and the [`Manifest`] that says which sweep a directory
//! holds. Nothing here touches the file system.
//!
//! The files' columns are those [`crate::format::sweep`] describes. Every
//! sweep has the result columns of [`format::sweep::RESULTS`] (totals over
//! the run, Sec. 8's quantities). A sweep with a general-sum grid point
//! adds the defender's total utility, and one with `report_steps` the
//! totals up to each listed step k ([`step_columns`]); the manifest records
//! both, so the journal can be read back without the sweep file.
//! [`ResultTable`] reads `cases.csv` and `aggregate.csv` back, by column
//! name, each cell of its column's type.
//!
//! The final files are always rendered from results read back from
//! journal text, whether the cases ran in one go, resumed after an
//! interruption, or came from several shards: floats are written in their
//! shortest round-trip form and read back to the same bits, so the files
//! are byte-identical in every case. Wall-clock time, the one thing that
//! differs between runs, goes to `timings.csv` only.

use crate::bits::Bits as _;
use std::io::Write;

use serde::{Deserialize, Serialize};

use super::types::{Shard, Sweep, SweepError};
use crate::format::{self, Column, Value};
use crate::graph::EdgeSet;
use crate::text::{count, float, plural};

/// Format version of the manifest and the journal.
pub const FORMAT: u32 = 1;

/// The names of the columns of report step `k` (`strong_to_9`, ...):
/// [`format::sweep::step_totals`].
#[must_use]
pub fn step_columns(k: usize, general_sum: bool) -> Vec<String> {
    format::sweep::step_totals(k, general_sum).into_iter().map(|c| c.name.into_owned()).collect()
}

/// The names of the result columns of `cases.csv` for a sweep with
/// `report_steps`, general-sum or not ([`format::sweep::result_columns`]),
/// the order of [`CaseResult::values`].
#[must_use]
pub fn result_columns(report_steps: &[usize], general_sum: bool) -> Vec<String> {
    format::sweep::result_columns(report_steps, general_sum).into_iter().map(|c| c.name.into_owned()).collect()
}

impl Sweep {
    /// The names of the result columns of `cases.csv`, in the order of
    /// [`CaseResult::values`]: those of every sweep, then those its
    /// general-sum points and report steps add ([`result_columns`]).
    #[must_use]
    pub fn result_columns(&self) -> Vec<String> {
        result_columns(&self.report_steps, self.general_sum)
    }
}

/// Totals over the steps 0..=k of a run, for one report step k.
#[derive(Clone, Debug, PartialEq)]
pub struct Cumulative {
    /// Edge-steps strongly attacked, sum of |S_t|.
    pub strong: u64,
    /// Edge-steps normally attacked, sum of |N_t|.
    pub normal: u64,
    /// Edge-steps recovered, sum of |D_t|.
    pub recovered: u64,
    /// Sum of the applied utilities r_t.
    pub utility: f64,
    /// Sum of the defender's utilities r^D_t (-r_t in a zero-sum game),
    /// in a sweep with a general-sum grid point only.
    pub defender_utility: Option<f64>,
}

impl Cumulative {
    /// The totals of `steps` (the steps 0..=k of a run); the defender's
    /// utility when `general_sum`.
    #[must_use]
    pub fn of(steps: &[crate::rolling::StepRecord], general_sum: bool) -> Self {
        let edges = |f: fn(&crate::game::StepActions) -> EdgeSet| {
            steps.iter().map(|s| u64::from(f(&s.actions).count())).sum::<u64>()
        };
        Cumulative {
            strong: edges(|a| a.strong),
            normal: edges(|a| a.normal),
            recovered: edges(|a| a.recovered),
            utility: steps.iter().map(|s| s.outcome.payoff).sum::<f64>() + 0.0,
            defender_utility: general_sum.then(|| steps.iter().map(|s| s.outcome.defender_payoff).sum::<f64>() + 0.0),
        }
    }
}

/// What one case produced.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseResult {
    /// The case index.
    pub case: u64,
    /// Sum of the applied utilities r_k.
    pub total_applied_utility: f64,
    /// z_{K-1}.
    pub final_z: f64,
    /// Number of link clusters.
    pub clusters_by_links: u64,
    /// Number of state clusters.
    pub clusters_by_state: u64,
    /// True iff the link clusters number one.
    pub consensus: bool,
    /// Edge-steps normally attacked.
    pub normal_attacks: u64,
    /// Edge-steps strongly attacked.
    pub strong_attacks: u64,
    /// Edge-steps recovered.
    pub recoveries: u64,
    /// Solver nodes over all games.
    pub nodes: u64,
    /// Sum of the defender's utilities r^D_k, in a sweep with a general-sum
    /// grid point only.
    pub total_defender_utility: Option<f64>,
    /// The totals up to each of the sweep's report steps, in their order.
    pub to_steps: Vec<Cumulative>,
    /// Wall-clock seconds of the case (journal and `timings.csv` only).
    pub seconds: f64,
}

impl CaseResult {
    /// The result columns' values, in the order of
    /// [`format::sweep::result_columns`].
    #[must_use]
    pub fn cells(&self) -> Vec<Value> {
        let count = |n: u64| Value::Integer(i128::from(n));
        let mut out = vec![
            Value::Float(self.total_applied_utility),
            Value::Float(self.final_z),
            count(self.clusters_by_links),
            count(self.clusters_by_state),
            Value::Bool(self.consensus),
            count(self.normal_attacks),
            count(self.strong_attacks),
            count(self.recoveries),
            count(self.nodes),
        ];
        out.extend(self.total_defender_utility.map(Value::Float));
        for c in &self.to_steps {
            out.extend([count(c.strong), count(c.normal), count(c.recovered), Value::Float(c.utility)]);
            out.extend(c.defender_utility.map(Value::Float));
        }
        out
    }

    /// The result columns as numbers (a boolean is 1 or 0), in the order
    /// of [`result_columns`].
    #[must_use]
    pub fn values(&self) -> Vec<f64> {
        self.cells().iter().map(|v| v.number().unwrap_or(f64::NAN)).collect()
    }

    fn result_fields(&self) -> Vec<String> {
        self.cells().iter().map(Value::text).collect()
    }

    /// The journal line: `case,<result columns>,seconds` and a newline.
    #[must_use]
    pub fn journal_line(&self) -> String {
        let mut line = self.case.to_string();
        for field in self.result_fields() {
            line.push(',');
            line.push_str(&field);
        }
        line.push(',');
        line.push_str(&float(self.seconds));
        line.push('\n');
        line
    }

    /// Reads a journal line (without its newline) of the sweep of
    /// `manifest`, whose columns it must have; `None` when damaged.
    #[must_use]
    pub fn parse_journal_line(line: &str, manifest: &Manifest) -> Option<Self> {
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != 2 + manifest.result_columns().len() {
            return None;
        }
        let real = |s: &str| s.parse::<f64>().ok().filter(|v| v.is_finite());
        let mut rest = f[10..f.len() - 1].iter().copied();
        let mut next_real = || rest.next().and_then(real);
        let total_defender_utility = if manifest.general_sum { Some(next_real()?) } else { None };
        let mut to_steps = Vec::with_capacity(manifest.report_steps.len());
        for _ in &manifest.report_steps {
            let mut count = || rest.next().and_then(|s| s.parse::<u64>().ok());
            let (strong, normal, recovered) = (count()?, count()?, count()?);
            let utility = rest.next().and_then(real)?;
            let defender_utility = if manifest.general_sum { Some(rest.next().and_then(real)?) } else { None };
            to_steps.push(Cumulative { strong, normal, recovered, utility, defender_utility });
        }
        Some(CaseResult {
            case: f[0].parse().ok()?,
            total_applied_utility: real(f[1])?,
            final_z: real(f[2])?,
            clusters_by_links: f[3].parse().ok()?,
            clusters_by_state: f[4].parse().ok()?,
            consensus: match f[5] {
                "1" => true,
                "0" => false,
                _ => return None,
            },
            normal_attacks: f[6].parse().ok()?,
            strong_attacks: f[7].parse().ok()?,
            recoveries: f[8].parse().ok()?,
            nodes: f[9].parse().ok()?,
            total_defender_utility,
            to_steps,
            seconds: real(f[f.len() - 1])?,
        })
    }
}

/// `sweep.json`: which sweep, and which shard of it, a directory holds,
/// with everything needed to render its files without the sweep file.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    /// [`FORMAT`].
    pub format: u32,
    /// The rhgame version that wrote it.
    pub rhgame: String,
    /// [`Sweep::fingerprint`](super::Sweep::fingerprint).
    pub fingerprint: String,
    /// The sweep file as given (for people; not compared).
    pub sweep: String,
    /// The point columns: axis keys, then derived keys.
    pub columns: Vec<String>,
    /// Initial states per grid point.
    pub states: u64,
    /// Total cases of the sweep (all shards).
    pub cases: u64,
    /// The shard this directory runs, `I/N` (`0/1`: the whole sweep).
    pub shard: String,
    /// The point column values of every grid point.
    pub points: Vec<Vec<String>>,
    /// The sweep's report steps ([`Sweep::report_steps`](super::Sweep::report_steps)); absent when
    /// none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub report_steps: Vec<usize>,
    /// True when a grid point is general-sum: the defender's utility
    /// columns are written ([`Sweep::general_sum`](super::Sweep::general_sum)); absent when false.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub general_sum: bool,
}

impl Manifest {
    /// The manifest of shard `shard` of `sweep`.
    #[must_use]
    pub fn new(sweep: &Sweep, shard: Shard) -> Self {
        Manifest {
            format: FORMAT,
            rhgame: env!("CARGO_PKG_VERSION").to_string(),
            fingerprint: sweep.fingerprint.clone(),
            sweep: sweep.file.clone(),
            columns: sweep.columns(),
            states: sweep.states.count(),
            cases: sweep.cases(),
            shard: shard.to_string(),
            points: sweep.points.iter().map(|p| p.columns.clone()).collect(),
            report_steps: sweep.report_steps.clone(),
            general_sum: sweep.general_sum,
        }
    }

    /// The result columns of `cases.csv` ([`result_columns`]).
    #[must_use]
    pub fn result_columns(&self) -> Vec<String> {
        result_columns(&self.report_steps, self.general_sum)
    }

    /// The columns of this sweep's `cases.csv`
    /// ([`format::sweep::cases_columns`]).
    #[must_use]
    pub fn cases_columns(&self) -> Vec<Column> {
        format::sweep::cases_columns(&self.columns, &self.report_steps, self.general_sum)
    }

    /// The columns of this sweep's `aggregate.csv`
    /// ([`format::sweep::aggregate_columns`]).
    #[must_use]
    pub fn aggregate_columns(&self) -> Vec<Column> {
        format::sweep::aggregate_columns(&self.columns, &self.report_steps, self.general_sum)
    }

    /// As pretty JSON, newline-terminated.
    #[must_use]
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).unwrap_or_default();
        s.push('\n');
        s
    }

    /// Reads `sweep.json` text; `path` names it in messages.
    ///
    /// # Errors
    /// [`SweepError::Results`] when it is not a manifest of this format.
    pub fn from_json(text: &str, path: &str) -> Result<Self, SweepError> {
        let m: Manifest = serde_json::from_str(text).map_err(|e| SweepError::Results {
            path: path.to_string(),
            message: format!("not a sweep manifest ({e}); was this directory written by `rhgame sweep`?"),
        })?;
        let consistent = m.format == FORMAT
            && m.states >= 1
            && (m.points.len() as u64).checked_mul(m.states) == Some(m.cases)
            && m.points.iter().all(|p| p.len() == m.columns.len());
        if !consistent {
            return Err(SweepError::Results {
                path: path.to_string(),
                message: format!(
                    "manifest of format {} is not one this rhgame reads (format {FORMAT}), or is damaged",
                    m.format
                ),
            });
        }
        Ok(m)
    }

    /// The shard this manifest's directory runs.
    ///
    /// # Errors
    /// [`SweepError::Shard`] when the stored shard is damaged.
    pub fn shard(&self) -> Result<Shard, SweepError> {
        self.shard.parse()
    }
}

/// A journal read back: its complete lines, and the length in bytes of
/// the text they span (anything after is a torn last line, to be dropped).
#[derive(Clone, Debug, PartialEq)]
pub struct Journal {
    /// The results, in the order they finished, first of any repeats kept.
    pub records: Vec<CaseResult>,
    /// Bytes of complete lines.
    pub complete_len: usize,
    /// True when the text ended in a torn line.
    pub torn: bool,
}

/// Reads journal text of a directory holding `manifest`'s shard; `path`
/// names the file in messages. A last line without its newline (the
/// process was killed while writing it) is dropped; any other damaged
/// line, or a case outside the shard, is an error.
///
/// # Errors
/// [`SweepError::Results`] naming the line.
pub fn parse_journal(text: &str, path: &str, manifest: &Manifest) -> Result<Journal, SweepError> {
    let shard = manifest.shard()?;
    let complete_len = text.rfind('\n').map_or(0, |p| p + 1);
    let mut seen = std::collections::HashSet::new();
    let mut records = Vec::new();
    for (i, line) in text[..complete_len].lines().enumerate() {
        let record = CaseResult::parse_journal_line(line, manifest)
            .filter(|r| r.case < manifest.cases && shard.contains(r.case))
            .ok_or_else(|| SweepError::Results {
                path: path.to_string(),
                message: format!(
                    "line {} is damaged or not a case of shard {shard} ({line:?}); remove the directory to start over",
                    i + 1
                ),
            })?;
        if seen.insert(record.case) {
            records.push(record);
        }
    }
    Ok(Journal { records, complete_len, torn: complete_len < text.len() })
}

/// Joins the results of several directories of one sweep (`(name,
/// manifest, results)`, names for messages) into the results of the whole
/// sweep, sorted by case.
///
/// # Errors
/// [`SweepError::Results`] when the parts are of different sweeps, a case
/// is in two parts, or cases are missing.
pub fn merge(parts: &[(String, Manifest, Vec<CaseResult>)]) -> Result<(Manifest, Vec<CaseResult>), SweepError> {
    let Some((first_name, first, _)) = parts.first() else {
        return Err(SweepError::Results { path: String::new(), message: "no shard directories to merge".to_string() });
    };
    let (first_name, mut manifest) = (first_name.clone(), first.clone());
    // (case, part) for every record, sorted: repeats are neighbours, gaps are missing cases.
    let mut owned: Vec<(u64, usize)> = Vec::new();
    for (i, (name, m, records)) in parts.iter().enumerate() {
        let same = m.fingerprint == manifest.fingerprint
            && m.points == manifest.points
            && m.columns == manifest.columns
            && m.report_steps == manifest.report_steps
            && m.general_sum == manifest.general_sum;
        if !same {
            return Err(SweepError::Results {
                path: name.clone(),
                message: format!(
                    "holds another sweep than {first_name} (fingerprint {} from {}, not {} from {}); merge only shards of one sweep",
                    m.fingerprint, m.sweep, manifest.fingerprint, manifest.sweep
                ),
            });
        }
        owned.extend(records.iter().map(|r| (r.case, i)));
    }
    owned.sort_unstable();
    if let Some(w) = owned.windows(2).find(|w| w[0].0 == w[1].0) {
        return Err(SweepError::Results {
            path: parts[w[1].1].0.clone(),
            message: format!("case {} is also in {}; give each shard once", w[0].0, parts[w[0].1].0),
        });
    }
    if let Some(&(case, i)) = owned.last().filter(|(case, _)| *case >= manifest.cases) {
        return Err(SweepError::Results {
            path: parts[i].0.clone(),
            message: format!("case {case} is beyond the sweep's {}", count(manifest.cases, "case")),
        });
    }
    let present = owned.len() as u64;
    if present < manifest.cases {
        let mut missing = Vec::new();
        let mut next = 0;
        for &(case, _) in owned.iter().chain(std::iter::once(&(manifest.cases, 0))) {
            missing.extend((next..case).take(5 - missing.len()));
            next = case + 1;
            if missing.len() == 5 {
                break;
            }
        }
        let more = if manifest.cases - present > missing.len() as u64 { ", ..." } else { "" };
        let shown: Vec<String> = missing.iter().map(ToString::to_string).collect();
        let shards: Vec<&str> = parts.iter().map(|(_, m, _)| m.shard.as_str()).collect();
        return Err(SweepError::Results {
            path: parts[0].0.clone(),
            message: format!(
                "{} of the sweep's {} {} missing ({} {}{more}; shards given: {}); \
                 rerun the shard that holds case {} to finish it, or add its directory",
                manifest.cases - present,
                count(manifest.cases, "case"),
                if manifest.cases - present == 1 { "is" } else { "are" },
                plural(missing.len(), "case"),
                shown.join(", "),
                shards.join(", "),
                missing[0]
            ),
        });
    }
    let mut all: Vec<CaseResult> = parts.iter().flat_map(|(_, _, records)| records.iter().cloned()).collect();
    all.sort_by_key(|r| r.case);
    manifest.shard = Shard::WHOLE.to_string();
    Ok((manifest, all))
}

/// Writes `cases.csv`: one row per record (sorted by case):
/// `case,point,state,<point columns>,<result columns>`.
///
/// # Errors
/// Any I/O error of `out`.
pub fn write_cases_csv<W: Write>(out: W, manifest: &Manifest, records: &[CaseResult]) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record(format::names(&manifest.cases_columns()))?;
    for r in records {
        let (point, state) = (r.case / manifest.states, r.case % manifest.states);
        let columns = usize::try_from(point).ok().and_then(|p| manifest.points.get(p)).map_or(&[][..], Vec::as_slice);
        let row = [r.case.to_string(), point.to_string(), state.to_string()].into_iter().chain(columns.iter().cloned());
        w.write_record(row.chain(r.result_fields()))?;
    }
    w.flush()
}

/// The table `cases.csv` holds for `records` (sorted by case), column by
/// column: each column of [`Manifest::cases_columns`] with its values, one
/// per record, of the column's type. A point column whose text is not all
/// of its key's type (a manifest written by hand) is given as text, as
/// the file holds it.
#[must_use]
pub fn cases_table(manifest: &Manifest, records: &[CaseResult]) -> Vec<(Column, Vec<Value>)> {
    let states = manifest.states.max(1);
    let rows: Vec<Vec<Value>> = records
        .iter()
        .map(|r| {
            let index = [r.case, r.case / states, r.case % states].map(|i| Value::Integer(i.into()));
            let point = usize::try_from(r.case / states).ok().and_then(|p| manifest.points.get(p));
            let points = (0..manifest.columns.len())
                .map(|i| Value::Text(point.and_then(|p| p.get(i)).cloned().unwrap_or_default()));
            index.into_iter().chain(points).chain(r.cells()).collect()
        })
        .collect();
    let column_of = |c: usize| rows.iter().map(move |row| row.get(c).cloned().unwrap_or(Value::Float(f64::NAN)));
    manifest.cases_columns().into_iter().enumerate().map(|(c, column)| typed(column, column_of(c).collect())).collect()
}

/// `values` of `column`, the text of a point column read as the column's
/// type; all text, and the column text, when some value is not of it.
fn typed(column: Column, values: Vec<Value>) -> (Column, Vec<Value>) {
    let read = |v: &Value| match v {
        Value::Text(t) => column.ty.parse(t),
        other => Some(other.clone()),
    };
    match values.iter().map(read).collect::<Option<Vec<Value>>>() {
        Some(read) => (column, read),
        None => (Column { ty: format::ColumnType::Text, ..column }, values),
    }
}

/// Writes `timings.csv`: `case,seconds`, one row per record.
///
/// # Errors
/// Any I/O error of `out`.
pub fn write_timings_csv<W: Write>(out: W, records: &[CaseResult]) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record(format::names(&format::sweep::TIMINGS))?;
    for r in records {
        w.write_record([r.case.to_string(), float(r.seconds)])?;
    }
    w.flush()
}

/// Mean, population standard deviation, min and max of `values` (two
/// passes, in order, so the same values always give the same bits).
#[must_use]
pub fn statistics(values: &[f64]) -> [f64; 4] {
    if values.is_empty() {
        return [f64::NAN; 4];
    }
    #[expect(clippy::cast_precision_loss, reason = "a count of cases")]
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let variance = values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n;
    let min = values.iter().copied().fold(f64::INFINITY, f64::min);
    let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    [mean, variance.sqrt(), min, max]
}

/// Writes `aggregate.csv`: one row per grid point with results,
/// `point,<point columns>,cases`, then for each result column its mean,
/// population standard deviation, min and max over the point's cases.
/// `records` must be sorted by case.
///
/// # Errors
/// Any I/O error of `out`.
pub fn write_aggregate_csv<W: Write>(out: W, manifest: &Manifest, records: &[CaseResult]) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record(format::names(&manifest.aggregate_columns()))?;
    let results = manifest.result_columns().len();
    for group in records.chunk_by(|a, b| a.case / manifest.states == b.case / manifest.states) {
        let point = group[0].case / manifest.states;
        let columns = usize::try_from(point).ok().and_then(|p| manifest.points.get(p)).map_or(&[][..], Vec::as_slice);
        let mut row: Vec<String> = vec![point.to_string()];
        row.extend(columns.iter().cloned());
        row.push(group.len().to_string());
        let values: Vec<Vec<f64>> = group.iter().map(CaseResult::values).collect();
        for c in 0..results {
            let column: Vec<f64> = values.iter().map(|v| v.get(c).copied().unwrap_or(f64::NAN)).collect();
            row.extend(statistics(&column).iter().map(|&s| float(s)));
        }
        w.write_record(&row)?;
    }
    w.flush()
}

/// Why a result file cannot be read back.
#[derive(Debug, thiserror::Error)]
pub enum TableError {
    /// The text is not CSV, or a row has more or fewer cells than the
    /// header.
    #[error(transparent)]
    Csv(#[from] csv::Error),
    /// The header is not that of the file.
    #[error("{path}: {message}")]
    Columns {
        /// The file, as named to the reader.
        path: String,
        /// What is wrong.
        message: String,
    },
}

/// `cases.csv` or `aggregate.csv` read back: its columns, typed as
/// [`crate::format::sweep`] describes them, and its rows, each cell read
/// by column name. Columns the format does not know are text.
#[derive(Clone, Debug)]
pub struct ResultTable {
    columns: Vec<Column>,
    /// The positions of the point columns (axis keys, then derived keys).
    points: std::ops::Range<usize>,
    /// The position of each column name (the first, for a repeated name).
    index: std::collections::HashMap<String, usize>,
    rows: Vec<csv::StringRecord>,
}

impl ResultTable {
    /// Reads `aggregate.csv` text: `point`, the point columns, `cases`, then
    /// statistic columns; `path` names the file in messages.
    ///
    /// # Errors
    /// [`TableError::Csv`] for text that is not CSV, [`TableError::Columns`]
    /// when there is no `cases` column (or `point` comes after it).
    pub fn read_aggregate<R: std::io::Read>(text: R, path: &str) -> Result<Self, TableError> {
        let mut reader = csv::Reader::from_reader(text);
        let header: Vec<String> = reader.headers()?.iter().map(str::to_string).collect();
        let fail = |message: &str| TableError::Columns { path: path.to_string(), message: message.to_string() };
        let start = header.iter().position(|c| *c == format::sweep::AGGREGATE_POINT.name).map_or(0, |p| p + 1);
        let end = header
            .iter()
            .position(|c| *c == format::sweep::AGGREGATE_CASES.name)
            .ok_or_else(|| fail("no `cases` column"))?;
        if start > end {
            return Err(fail("the `point` column comes after the `cases` column"));
        }
        let columns = header
            .iter()
            .enumerate()
            .map(|(i, name)| match i {
                _ if i + 1 == start => format::sweep::AGGREGATE_POINT,
                _ if i == end => format::sweep::AGGREGATE_CASES,
                _ if (start..end).contains(&i) => format::sweep::point_column(name),
                _ if i > end => {
                    format::sweep::statistic_column_named(name).unwrap_or_else(|| format::sweep::unknown_column(name))
                }
                _ => format::sweep::unknown_column(name),
            })
            .collect();
        Self::new(columns, start..end, reader)
    }

    /// Reads `cases.csv` text: `case,point,state`, the point columns, then
    /// the result columns from `total_applied_utility` on; `path` names
    /// the file in messages.
    ///
    /// # Errors
    /// [`TableError::Csv`] for text that is not CSV, [`TableError::Columns`]
    /// when the header does not start with `case,point,state` or has no
    /// result columns.
    pub fn read_cases<R: std::io::Read>(text: R, path: &str) -> Result<Self, TableError> {
        let mut reader = csv::Reader::from_reader(text);
        let header: Vec<String> = reader.headers()?.iter().map(str::to_string).collect();
        let fixed = &format::sweep::CASE_COLUMNS;
        if header.len() < fixed.len() || header.iter().zip(fixed).any(|(h, c)| *h != c.name) {
            return Err(TableError::Columns {
                path: path.to_string(),
                message: format!("the columns do not start with {}", format::names(fixed).join(",")),
            });
        }
        let first = &format::sweep::RESULTS[0].name;
        let end = header
            .iter()
            .position(|c| c == first)
            .ok_or_else(|| TableError::Columns { path: path.to_string(), message: format!("no `{first}` column") })?;
        let columns = header
            .iter()
            .enumerate()
            .map(|(i, name)| match i {
                _ if i < fixed.len() => fixed[i].clone(),
                _ if i < end => format::sweep::point_column(name),
                _ => format::sweep::result_column(name).unwrap_or_else(|| format::sweep::unknown_column(name)),
            })
            .collect();
        Self::new(columns, fixed.len()..end, reader)
    }

    fn new<R: std::io::Read>(
        columns: Vec<Column>,
        points: std::ops::Range<usize>,
        mut reader: csv::Reader<R>,
    ) -> Result<Self, TableError> {
        let rows = reader.records().collect::<Result<Vec<_>, _>>()?;
        let mut index = std::collections::HashMap::new();
        for (i, c) in columns.iter().enumerate() {
            index.entry(c.name.to_string()).or_insert(i);
        }
        Ok(ResultTable { columns, points, index, rows })
    }

    /// The columns, in the order of the header.
    #[must_use]
    pub fn columns(&self) -> &[Column] {
        &self.columns
    }

    /// The column named `name`.
    #[must_use]
    pub fn column(&self, name: &str) -> Option<&Column> {
        self.index.get(name).map(|&i| &self.columns[i])
    }

    /// The point columns: the sweep's axis keys, then its derived keys.
    #[must_use]
    pub fn point_columns(&self) -> &[Column] {
        &self.columns[self.points.clone()]
    }

    /// The number of rows.
    #[must_use]
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// True when there are no rows.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// Row `i` (from 0, in the order of the file).
    ///
    /// # Panics
    /// When `i >= self.len()`.
    #[must_use]
    pub fn row(&self, i: usize) -> Row<'_> {
        Row { table: self, record: &self.rows[i] }
    }

    /// The rows, in the order of the file.
    pub fn rows(&self) -> impl Iterator<Item = Row<'_>> {
        self.rows.iter().map(|record| Row { table: self, record })
    }
}

/// One row of a [`ResultTable`].
#[derive(Clone, Copy, Debug)]
pub struct Row<'a> {
    table: &'a ResultTable,
    record: &'a csv::StringRecord,
}

impl<'a> Row<'a> {
    /// The text of the cell of column `name`; `None` when there is no such
    /// column.
    #[must_use]
    pub fn text(&self, name: &str) -> Option<&'a str> {
        self.table.index.get(name).and_then(|&i| self.record.get(i))
    }

    /// The value of the cell of column `name`, of the column's type;
    /// `None` when there is no such column or the text is not of its type.
    #[must_use]
    pub fn value(&self, name: &str) -> Option<Value> {
        self.table.column(name)?.ty.parse(self.text(name)?)
    }

    /// The cell of column `name` as a number, whatever the column's type;
    /// `None` when there is no such column or the text is not a number.
    #[must_use]
    pub fn number(&self, name: &str) -> Option<f64> {
        self.text(name)?.parse().ok()
    }
}

#[cfg(test)]
#[expect(clippy::float_cmp, reason = "the values must be exact, bit for bit")]
mod tests {
    use super::*;

    fn record(case: u64, utility: f64) -> CaseResult {
        CaseResult {
            case,
            total_applied_utility: utility,
            final_z: 0.1 + 0.2,
            clusters_by_links: 2,
            clusters_by_state: 3,
            consensus: case % 2 == 0,
            normal_attacks: 4,
            strong_attacks: 5,
            recoveries: 6,
            nodes: 700,
            total_defender_utility: None,
            to_steps: Vec::new(),
            seconds: 0.001_25,
        }
    }

    /// `record` of a sweep with report steps 3 and 9, general-sum.
    fn extended(case: u64) -> CaseResult {
        let step = |k: u32, general: f64| Cumulative {
            strong: u64::from(k),
            normal: 2 * u64::from(k),
            recovered: u64::from(k / 2),
            utility: 0.1 * f64::from(k) + 0.2,
            defender_utility: Some(general),
        };
        CaseResult {
            total_defender_utility: Some(-2.5),
            to_steps: vec![step(3, -0.75), step(9, 1.0 / 3.0)],
            ..record(case, 1.5)
        }
    }

    fn manifest(points: usize, states: u64, shard: &str) -> Manifest {
        Manifest {
            format: FORMAT,
            rhgame: "x".to_string(),
            fingerprint: "f".to_string(),
            sweep: "s.toml".to_string(),
            columns: vec!["game.a".to_string()],
            states,
            cases: points as u64 * states,
            shard: shard.to_string(),
            points: (0..points).map(|p| vec![format!("0.{p}")]).collect(),
            report_steps: Vec::new(),
            general_sum: false,
        }
    }

    #[test]
    fn journal_lines_round_trip_exactly() {
        let m = manifest(1, 1, "0/1");
        let r = record(12, -1.0 / 3.0);
        let line = r.journal_line();
        assert_eq!(line, "12,-0.3333333333333333,0.30000000000000004,2,3,1,4,5,6,700,0.00125\n");
        assert_eq!(CaseResult::parse_journal_line(line.trim_end(), &m), Some(r));
        assert_eq!(CaseResult::parse_journal_line("12,1,2", &m), None);
        assert_eq!(CaseResult::parse_journal_line("12,nan,0,2,3,1,4,5,6,700,0", &m), None);
        assert_eq!(CaseResult::parse_journal_line("12,0,0,2,3,yes,4,5,6,700,0", &m), None);
    }

    #[test]
    fn report_steps_and_the_defender_add_columns_that_round_trip() {
        let m = Manifest { report_steps: vec![3, 9], general_sum: true, ..manifest(1, 2, "0/1") };
        assert_eq!(
            m.result_columns()[format::sweep::RESULTS.len()..],
            [
                "total_defender_utility",
                "strong_to_3",
                "normal_to_3",
                "recovered_to_3",
                "utility_to_3",
                "defender_utility_to_3",
                "strong_to_9",
                "normal_to_9",
                "recovered_to_9",
                "utility_to_9",
                "defender_utility_to_9"
            ]
        );
        let r = extended(1);
        let line = r.journal_line();
        assert_eq!(
            line,
            "1,1.5,0.30000000000000004,2,3,0,4,5,6,700,-2.5,3,6,1,0.5,-0.75,9,18,4,1.1,0.3333333333333333,0.00125\n"
        );
        assert_eq!(r.values().len(), m.result_columns().len());
        assert_eq!(CaseResult::parse_journal_line(line.trim_end(), &m), Some(r.clone()));
        // A line of another layout is damaged for this one.
        assert_eq!(CaseResult::parse_journal_line(line.trim_end(), &manifest(1, 2, "0/1")), None);
        let zero_sum = Manifest { general_sum: false, ..m.clone() };
        assert_eq!(CaseResult::parse_journal_line(line.trim_end(), &zero_sum), None);
        assert_eq!(CaseResult::parse_journal_line(&line.replace(",3,6,1,", ",3,6.5,1,"), &m), None);
        // The manifest keeps the layout; a plain sweep's manifest has no such keys.
        let json = m.to_json();
        assert!(json.contains("\"report_steps\"") && json.contains("\"general_sum\": true"), "{json}");
        assert_eq!(Manifest::from_json(&json, "m").unwrap(), m);
        let plain = manifest(1, 2, "0/1").to_json();
        assert!(!plain.contains("report_steps") && !plain.contains("general_sum"), "{plain}");
        // Both files carry the columns; the aggregate their statistics.
        let records = [extended(0), r];
        let mut cases = Vec::new();
        write_cases_csv(&mut cases, &m, &records).unwrap();
        let cases = String::from_utf8(cases).unwrap();
        assert!(cases.lines().next().unwrap().ends_with(",nodes,total_defender_utility,strong_to_3,normal_to_3,recovered_to_3,utility_to_3,defender_utility_to_3,strong_to_9,normal_to_9,recovered_to_9,utility_to_9,defender_utility_to_9"));
        assert!(cases.lines().nth(2).unwrap().ends_with(",700,-2.5,3,6,1,0.5,-0.75,9,18,4,1.1,0.3333333333333333"));
        let mut agg = Vec::new();
        write_aggregate_csv(&mut agg, &m, &records).unwrap();
        let agg = String::from_utf8(agg).unwrap();
        let header: Vec<&str> = agg.lines().next().unwrap().split(',').collect();
        assert_eq!(header.len(), 3 + 4 * m.result_columns().len());
        let row: Vec<&str> = agg.lines().nth(1).unwrap().split(',').collect();
        let at = |name: &str| row[header.iter().position(|h| *h == name).unwrap()];
        assert_eq!((at("strong_to_9_mean"), at("strong_to_9_std"), at("utility_to_3_max")), ("9", "0", "0.5"));
    }

    #[test]
    fn torn_last_lines_are_dropped_and_repeats_ignored() {
        let m = manifest(2, 2, "0/1");
        let text = format!(
            "{}{}{}3,0.5,0",
            record(1, 1.0).journal_line(),
            record(0, 2.0).journal_line(),
            record(1, 9.0).journal_line()
        );
        let j = parse_journal(&text, "j", &m).unwrap();
        assert!(j.torn);
        assert_eq!(j.records, [record(1, 1.0), record(0, 2.0)]);
        assert_eq!(&text[j.complete_len..], "3,0.5,0");
        let j = parse_journal("", "j", &m).unwrap();
        assert!(!j.torn && j.records.is_empty());
    }

    #[test]
    fn damaged_lines_and_foreign_cases_are_refused() {
        let m = manifest(2, 2, "1/2");
        let e = parse_journal("1,garbage\n", "dir/journal.csv", &m).unwrap_err();
        assert!(e.to_string().starts_with("dir/journal.csv: line 1 is damaged"), "{e}");
        let e = parse_journal(&record(2, 1.0).journal_line(), "j", &m).unwrap_err();
        assert!(e.to_string().contains("shard 1/2"), "{e}");
        let e = parse_journal(&record(9, 1.0).journal_line(), "j", &manifest(2, 2, "0/1")).unwrap_err();
        assert!(e.to_string().contains("line 1"), "{e}");
    }

    #[test]
    fn merge_checks_sweep_duplicates_and_gaps() {
        let part = |shard: &str, cases: &[u64]| {
            (format!("dir-{shard}"), manifest(2, 2, shard), cases.iter().map(|&c| record(c, 1.0)).collect::<Vec<_>>())
        };
        let (m, all) = merge(&[part("1/2", &[3, 1]), part("0/2", &[0, 2])]).unwrap();
        assert_eq!(m.shard, "0/1");
        assert_eq!(all.iter().map(|r| r.case).collect::<Vec<_>>(), [0, 1, 2, 3]);
        let e = merge(&[part("1/2", &[1, 3]), part("1/2", &[1, 3])]).unwrap_err();
        assert!(e.to_string().contains("case 1 is also in dir-1/2"), "{e}");
        let e = merge(&[part("0/2", &[0, 2])]).unwrap_err();
        assert!(e.to_string().contains("2 of the sweep's 4 cases are missing (cases 1, 3"), "{e}");
        let e = merge(&[part("0/2", &[0, 2]), part("1/2", &[1])]).unwrap_err();
        assert!(e.to_string().contains("1 of the sweep's 4 cases is missing (case 3;"), "{e}");
        let e = merge(&[part("0/2", &[0, 2, 4])]).unwrap_err();
        assert!(e.to_string().contains("case 4 is beyond the sweep's 4 cases"), "{e}");
        let mut other = part("1/2", &[1, 3]);
        other.1.fingerprint = "g".to_string();
        let e = merge(&[part("0/2", &[0, 2]), other]).unwrap_err();
        assert!(e.to_string().contains("another sweep"), "{e}");
        let mut other = part("1/2", &[1, 3]);
        other.1.report_steps = vec![1];
        let e = merge(&[part("0/2", &[0, 2]), other]).unwrap_err();
        assert!(e.to_string().contains("another sweep"), "{e}");
        assert!(merge(&[]).is_err());
    }

    #[test]
    fn statistics_are_population_and_ordered() {
        let [mean, std, min, max] = statistics(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!((mean, min, max), (2.5, 1.0, 4.0));
        assert!((std - 1.25f64.sqrt()).abs() < 1e-15);
        assert_eq!(statistics(&[7.0])[1], 0.0);
    }

    #[test]
    fn csv_files_have_stable_columns() {
        let m = manifest(2, 2, "0/1");
        let records: Vec<CaseResult> = (0..4).map(|c| record(c, f64::from(u8::try_from(c).unwrap()))).collect();
        let mut cases = Vec::new();
        write_cases_csv(&mut cases, &m, &records).unwrap();
        let cases = String::from_utf8(cases).unwrap();
        let mut lines = cases.lines();
        assert_eq!(
            lines.next(),
            Some(
                "case,point,state,game.a,total_applied_utility,final_z,clusters_by_links,clusters_by_state,consensus,normal_attacks,strong_attacks,recoveries,nodes"
            )
        );
        assert_eq!(lines.next(), Some("0,0,0,0.0,0,0.30000000000000004,2,3,1,4,5,6,700"));
        assert_eq!(lines.nth(2), Some("3,1,1,0.1,3,0.30000000000000004,2,3,0,4,5,6,700"));
        let mut agg = Vec::new();
        write_aggregate_csv(&mut agg, &m, &records).unwrap();
        let agg = String::from_utf8(agg).unwrap();
        let header: Vec<&str> = agg.lines().next().unwrap().split(',').collect();
        assert_eq!(header[..4], ["point", "game.a", "cases", "total_applied_utility_mean"]);
        assert_eq!(header.len(), 3 + 4 * format::sweep::RESULTS.len());
        let row: Vec<&str> = agg.lines().nth(2).unwrap().split(',').collect();
        assert_eq!(row[..7], ["1", "0.1", "2", "2.5", "0.5", "2", "3"]);
        let mut timings = Vec::new();
        write_timings_csv(&mut timings, &records[..1]).unwrap();
        assert_eq!(String::from_utf8(timings).unwrap(), "case,seconds\n0,0.00125\n");
    }
}
