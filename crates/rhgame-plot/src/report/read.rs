//! Reading the report of a run back from the run's directory: the text of
//! `summary.json`, `steps.csv` and `trajectory.csv` (the formats of
//! `rhgame::format::run`) checked against the scenario they came from and
//! turned into the [`ReportData`] that [`ReportData::from_run`] gives for
//! the run itself.

use std::collections::HashMap;

use rhgame::Scenario;
use rhgame::format::run::{EdgeStatus, belief_columns};
use rhgame::report::Summary;

use super::data::{BeliefSeries, ReportData, StepData};
use super::error::ReportError;

/// The text of one file of a run directory and the name messages give it
/// (its path).
#[derive(Clone, Copy, Debug)]
pub struct FileText<'a> {
    /// The file's path, as messages name it.
    pub name: &'a str,
    /// Its content.
    pub text: &'a str,
}

/// The three files of a run directory that the report reads.
#[derive(Clone, Copy, Debug)]
pub struct RunFiles<'a> {
    /// `summary.json`.
    pub summary: FileText<'a>,
    /// `steps.csv`.
    pub steps: FileText<'a>,
    /// `trajectory.csv`.
    pub trajectory: FileText<'a>,
}

fn bad(file: &FileText<'_>, problem: impl Into<String>) -> ReportError {
    ReportError::File { file: file.name.to_string(), problem: problem.into() }
}

/// The summary of a run from the text of its `summary.json`.
///
/// # Errors
/// [`ReportError::File`] when the text is not the summary of a run.
pub fn read_summary(file: FileText<'_>) -> Result<Summary, ReportError> {
    serde_json::from_str(file.text).map_err(|e| bad(&file, format!("not the summary.json of a run: {e}")))
}

/// The rows of a CSV file: its header and records, every record as long
/// as the header.
fn rows(file: &FileText<'_>) -> Result<(Vec<String>, Vec<csv::StringRecord>), ReportError> {
    let mut reader = csv::ReaderBuilder::new().has_headers(true).from_reader(file.text.as_bytes());
    let header: Vec<String> =
        reader.headers().map_err(|e| bad(file, format!("not a CSV file: {e}")))?.iter().map(str::to_string).collect();
    let records = reader
        .records()
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| bad(file, format!("not a CSV file of {} columns: {e}", header.len())))?;
    Ok((header, records))
}

/// The CSV line of record `r` (the header is line 1).
fn line(r: usize) -> usize {
    r + 2
}

/// The index of column `name` in `header`.
fn column(file: &FileText<'_>, header: &[String], name: &str) -> Result<usize, ReportError> {
    header.iter().position(|h| h == name).ok_or_else(|| bad(file, format!("no column `{name}`")))
}

fn number(file: &FileText<'_>, r: usize, name: &str, text: &str) -> Result<f64, ReportError> {
    text.parse::<f64>()
        .map(|v| v + 0.0)
        .map_err(|_| bad(file, format!("line {}, column `{name}`: `{text}` is not a number", line(r))))
}

fn whole(file: &FileText<'_>, r: usize, name: &str, text: &str) -> Result<usize, ReportError> {
    text.parse::<usize>()
        .map_err(|_| bad(file, format!("line {}, column `{name}`: `{text}` is not a whole number", line(r))))
}

impl ReportData {
    /// The report of the run whose files are `files`, a run of `scenario`
    /// (re-loaded from the file `summary.json` names), whose text is
    /// `scenario_text`: the same as [`ReportData::from_run`] gives for the
    /// run itself.
    ///
    /// # Errors
    /// [`ReportError::File`] naming the file and the problem: a file not in
    /// its format, a scenario whose n or m differ from the summary's, a
    /// table of the wrong number of rows or columns, an edge not of the
    /// scenario's graph.
    pub fn from_files(scenario: &Scenario, scenario_text: &str, files: &RunFiles<'_>) -> Result<Self, ReportError> {
        let summary = read_summary(files.summary)?;
        let graph = &scenario.model.graph;
        let (n, m) = (graph.n(), graph.m());
        if (summary.n, summary.m) != (n, m) {
            return Err(bad(
                &files.summary,
                format!(
                    "the run has n = {} agents and m = {} edges, but its scenario file {} now has n = {n} and m = {m}",
                    summary.n, summary.m, summary.scenario
                ),
            ));
        }
        let steps = read_steps(scenario, &files.steps, summary.steps)?;
        let beliefs = read_beliefs(scenario, &files.steps)?;
        let trajectory = read_trajectory(&files.trajectory, n, summary.steps)?;
        Ok(ReportData::assemble(scenario, scenario_text, &summary, trajectory, steps, beliefs))
    }
}

/// The steps of `steps.csv`: `count` rows, k = 0..count-1, every edge set
/// made of the scenario's edges.
fn read_steps(scenario: &Scenario, file: &FileText<'_>, count: usize) -> Result<Vec<StepData>, ReportError> {
    let graph = &scenario.model.graph;
    let index: HashMap<String, usize> =
        graph.edges().iter().enumerate().map(|(e, &(i, j))| (format!("{}-{}", i + 1, j + 1), e)).collect();
    let (header, records) = rows(file)?;
    if records.len() != count {
        return Err(bad(file, format!("{} rows of steps, but summary.json says steps = {count}", records.len())));
    }
    let at = |name: &str| column(file, &header, name);
    let (k_col, strong, normal, recovered) = (at("k")?, at("strong")?, at("normal")?, at("recovered")?);
    let (ea, ed, groups) = (at("attacker_energy")?, at("defender_energy")?, at("groups")?);
    let set = |r: usize, col: usize, text: &str| -> Result<Vec<usize>, ReportError> {
        text.split_whitespace()
            .map(|pair| {
                index.get(pair).copied().ok_or_else(|| {
                    bad(
                        file,
                        format!(
                            "line {}, column `{}`: `{pair}` is not an edge of the scenario's graph",
                            line(r),
                            header[col]
                        ),
                    )
                })
            })
            .collect()
    };
    let mut out = Vec::with_capacity(records.len());
    for (r, rec) in records.iter().enumerate() {
        let cell = |c: usize| rec.get(c).unwrap_or_default();
        let k = whole(file, r, "k", cell(k_col))?;
        if k != r {
            return Err(bad(file, format!("line {}: step k = {k} where k = {r} was expected", line(r))));
        }
        let mut status = vec![EdgeStatus::Up; graph.m()];
        for e in set(r, normal, cell(normal))? {
            status[e] = EdgeStatus::Normal;
        }
        for e in set(r, recovered, cell(recovered))? {
            if status[e] != EdgeStatus::Normal {
                return Err(bad(
                    file,
                    format!("line {}: edge {} recovered but not normally attacked", line(r), format_edge(graph, e)),
                ));
            }
            status[e] = EdgeStatus::Recovered;
        }
        for e in set(r, strong, cell(strong))? {
            status[e] = EdgeStatus::Strong;
        }
        out.push(StepData {
            k,
            status,
            attacker_energy: number(file, r, "attacker_energy", cell(ea))?,
            defender_energy: number(file, r, "defender_energy", cell(ed))?,
            groups: whole(file, r, "groups", cell(groups))?,
        });
    }
    Ok(out)
}

fn format_edge(graph: &rhgame::Graph, e: usize) -> String {
    graph.edges().get(e).map(|&(i, j)| format!("{}-{}", i + 1, j + 1)).unwrap_or_default()
}

/// The belief columns of `steps.csv` the scenario's types call for.
fn read_beliefs(scenario: &Scenario, file: &FileText<'_>) -> Result<Vec<BeliefSeries>, ReportError> {
    let (header, records) = rows(file)?;
    let types = &scenario.types;
    let names = types
        .attacker
        .types
        .iter()
        .filter(|_| types.attacker.declared)
        .map(|t| ("attacker", &t.name))
        .chain(types.defender.types.iter().filter(|_| types.defender.declared).map(|t| ("defender", &t.name)));
    names
        .zip(belief_columns(types))
        .map(|((player, name), col)| {
            let c = column(file, &header, &col.name)?;
            let values = records
                .iter()
                .enumerate()
                .map(|(r, rec)| number(file, r, &col.name, rec.get(c).unwrap_or_default()))
                .collect::<Result<_, _>>()?;
            Ok(BeliefSeries { player: player.to_string(), name: name.clone(), values })
        })
        .collect()
}

/// The states of `trajectory.csv`: columns `k, x1..xn`, steps + 1 rows.
fn read_trajectory(file: &FileText<'_>, n: usize, steps: usize) -> Result<Vec<Vec<f64>>, ReportError> {
    let (header, records) = rows(file)?;
    let expected: Vec<String> = std::iter::once("k".to_string()).chain((1..=n).map(|i| format!("x{i}"))).collect();
    if header != expected {
        return Err(bad(file, format!("the header is not `k,x1,...,x{n}` for the scenario's {n} agents")));
    }
    if records.len() != steps + 1 {
        return Err(bad(
            file,
            format!(
                "{} rows of states, but summary.json says steps = {steps} (K + 1 = {} rows)",
                records.len(),
                steps + 1
            ),
        ));
    }
    records
        .iter()
        .enumerate()
        .map(|(r, rec)| {
            (1..=n).map(|i| number(file, r, &header[i], rec.get(i).unwrap_or_default())).collect::<Result<Vec<_>, _>>()
        })
        .collect()
}
