//! `rhgame sweep --case-reports CASES`: the run directory of chosen cases of
//! a sweep, `DIR/cases/C/`, with the case's full scenario as
//! `scenario.toml` and every file `rhgame run scenario.toml --out . --report`
//! writes there, the same bytes (the solver's wall-clock seconds in
//! summary.json aside, as between any two runs).
//!
//! Each case is run again from its `scenario.toml`, read back as
//! `rhgame run` reads it, so the two cannot differ; `report.html` is
//! written last, and a case directory that has it is complete and is not
//! written again (a resumed sweep writes the missing ones).

use std::path::Path;

use anyhow::{Context, Result};
use rhgame::{Scenario, Sweep, rolling};
use rhgame_lab::output::Output;

use crate::input::InputError;
use crate::run::RunOutput;
use crate::sweep_dir::case_dir;

/// The most case reports one sweep writes.
pub const MAX_CASE_REPORTS: usize = 1000;

/// The name of a case's scenario file in its directory.
pub const SCENARIO: &str = "scenario.toml";

/// The cases `--case-reports` asks for, as given.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CaseList {
    /// Initial state 0 of every grid point.
    First,
    /// These cases, ascending and distinct.
    Cases(Vec<u64>),
}

/// Parses `--case-reports`: `first`, or case numbers separated by commas.
///
/// # Errors
/// A message naming `--case-reports`: an empty list or item, a word that is
/// not a case number, more than [`MAX_CASE_REPORTS`] cases.
pub fn parse(text: &str) -> Result<CaseList, String> {
    let expected = "give case numbers of cases.csv's `case` column separated by commas, such as 0,17,40, or `first`";
    if text.trim() == "first" {
        return Ok(CaseList::First);
    }
    if text.trim().is_empty() {
        return Err(format!("`--case-reports` is empty; {expected}"));
    }
    let mut cases = Vec::new();
    for item in text.split(',') {
        let item = item.trim();
        if item.is_empty() {
            return Err(format!("`--case-reports` {text:?} has an empty item; {expected}"));
        }
        let case = item.parse::<u64>().map_err(|_| {
            format!("`--case-reports`: `{item}` is not a case number (a whole number >= 0); {expected}")
        })?;
        cases.push(case);
    }
    cases.sort_unstable();
    cases.dedup();
    if cases.len() > MAX_CASE_REPORTS {
        return Err(too_many(cases.len()));
    }
    Ok(CaseList::Cases(cases))
}

fn too_many(count: usize) -> String {
    format!(
        "`--case-reports` asks for {count} case reports, more than the {MAX_CASE_REPORTS} one sweep writes; list fewer cases"
    )
}

impl CaseList {
    /// The cases of `sweep` this list names, ascending.
    ///
    /// # Errors
    /// [`InputError`] naming `--case-reports` for a case past the sweep's
    /// last, or more than [`MAX_CASE_REPORTS`] of them.
    pub fn cases(&self, sweep: &Sweep) -> Result<Vec<u64>, InputError> {
        let cases = match self {
            CaseList::First => (0..sweep.points.len() as u64).map(|p| p * sweep.states.count()).collect(),
            CaseList::Cases(cases) => cases.clone(),
        };
        if cases.len() > MAX_CASE_REPORTS {
            return Err(InputError(format!("{}: {}", sweep.file, too_many(cases.len()))));
        }
        if let Some(case) = cases.iter().find(|&&c| c >= sweep.cases()) {
            return Err(InputError(format!(
                "`--case-reports`: {}: there is no case {case}; the sweep's cases are 0 to {} ({} grid points x {} \
                 initial states)",
                sweep.file,
                sweep.cases().saturating_sub(1),
                sweep.points.len(),
                sweep.states.count()
            )));
        }
        Ok(cases)
    }
}

/// The scenario of `case` as its `scenario.toml` reads, with a relative
/// `graph.file` made absolute (the file is elsewhere than the base
/// scenario's directory).
fn scenario_text(sweep: &Sweep, case: u64) -> Result<String> {
    let scenario = sweep.scenario(case);
    let relative = scenario
        .table()
        .get("graph")
        .and_then(|g| g.get("file"))
        .and_then(toml::Value::as_str)
        .filter(|f| Path::new(f).is_relative())
        .map(str::to_string);
    let Some(file) = relative else {
        return Ok(scenario.to_toml_string());
    };
    let path = scenario.origin.dir().unwrap_or(Path::new("")).join(&file);
    let absolute = std::fs::canonicalize(&path)
        .with_context(|| format!("{}: graph.file {}: cannot find it", sweep.base, path.display()))?;
    let value = toml::Value::String(absolute.display().to_string());
    Ok(scenario.with_values(&[("graph.file", value)])?.to_toml_string())
}

/// Writes the directory of `case` into `dir/cases/C/`, unless it has its
/// report already. Returns true when it was written.
fn write_case(sweep: &Sweep, dir: &Path, case: u64) -> Result<bool> {
    let target = case_dir(dir, case);
    if target.join(crate::report::REPORT).is_file() {
        return Ok(false);
    }
    let text = scenario_text(sweep, case)?;
    // Read back as `rhgame run scenario.toml` reads it in the case's directory.
    let scenario = Scenario::from_toml_str_in(&text, SCENARIO, &target)?;
    scenario.check_settings(SCENARIO)?;
    let run = rolling::simulate(&scenario, scenario.solver.build().as_ref(), &mut [])?;
    let network_steps = crate::input::check_steps(None, scenario.steps)?;
    let files = RunOutput {
        file: SCENARIO,
        caption: None,
        network_steps: &network_steps,
        png: false,
        pictures: crate::picture::Pictures::default(),
        attacked_only: None,
    };
    let mut out = Output::default();
    out.add(SCENARIO, text.clone().into_bytes());
    files.render(&mut out, &scenario, &run, Some(&text))?;
    out.commit(&target)?;
    Ok(true)
}

/// Writes the directories of `cases` of `sweep` that are missing into
/// `dir/cases/`, in parallel on the current rayon pool. Returns how many
/// were written.
///
/// # Errors
/// The lowest-numbered case whose run or files failed.
pub fn write(sweep: &Sweep, dir: &Path, cases: &[u64]) -> Result<usize> {
    let written = rhgame::sweep::try_map_cases(cases, |case| {
        write_case(sweep, dir, case).with_context(|| {
            let (point, state) = sweep.locate(case);
            format!(
                "{}: the report of case {case} (grid point {point}: {}; state {state})",
                sweep.file,
                sweep.describe_point(point)
            )
        })
    })
    .map_err(|(_, err)| err)?;
    Ok(written.into_iter().filter(|&w| w).count())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn case_lists_are_read_or_refused_naming_the_flag() {
        assert_eq!(parse("first"), Ok(CaseList::First));
        assert_eq!(parse("17, 3,3,0"), Ok(CaseList::Cases(vec![0, 3, 17])));
        for bad in ["", " ", "1,,2", "1,", "x", "-1", "1.5", "first,2"] {
            let e = parse(bad).unwrap_err();
            assert!(e.starts_with("`--case-reports`"), "{bad:?}: {e}");
        }
        let many: Vec<String> = (0..=MAX_CASE_REPORTS).map(|c| c.to_string()).collect();
        assert!(parse(&many.join(",")).unwrap_err().contains("more than the 1000"));
        assert!(parse(&many[1..].join(",")).is_ok());
    }
}
