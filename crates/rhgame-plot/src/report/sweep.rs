//! The HTML report of a parameter sweep: one self-contained page (inline
//! style, script and data; no network) over the sweep's `aggregate.csv`.
//! A selector picks the result column (every `*_mean` column, named
//! without `_mean`), one the horizontal axis and one a second axis (or
//! none); each other axis that the chosen ones do not determine (a derived
//! key such as `game.b = 1 - game.a` follows its axis) is fixed at a value
//! chosen with a selector of its own, its first value at first. With one
//! axis the page draws the mean against it with a band of +-1 std, with
//! two a heatmap of the mean on the viridis scale of [`heatmap`] with a
//! colour bar of its range. Hovering a point or cell shows its axis
//! values, mean, std, min, max and number of cases; a point or cell with
//! case reports (`rhgame sweep --case-reports`) links to them, and the
//! list below the plot names every case report of the view. Then the
//! sweep's summary (from `sweep.json`) and the sweep file's text.
//!
//! The page's contract, for tests and tools: heatmap cells are
//! `<rect class="cell" data-point="P" data-value="MEAN">` and line points
//! `<circle class="point" data-point="P" data-value="MEAN">`, where P is
//! `aggregate.csv`'s `point` and MEAN its mean of the chosen column, written
//! as JavaScript writes a number (the shortest text that reads back as the
//! same `f64`); the selectors are `<select id="column">`, `<select
//! id="x">` and `<select id="x2">` (whose value `""` is none), the tooltip
//! `<div id="tooltip">`, and the list of case reports `<ul
//! id="case-links">`. The page embeds the file's values exactly, as JSON
//! numbers in `<script type="application/json" id="sweep-data">`; the
//! script (`sweep.js`) draws the plot from them.
//!
//! [`heatmap`]: crate::heatmap()

use std::fmt::Write as _;

use rhgame::format;
use rhgame::sweep::results::{Manifest, ResultTable};
use serde::Serialize;

use super::error::ReportError;
use super::html::escape;
use crate::label;

const STYLE: &str = include_str!("sweep.css");
const SCRIPT: &str = include_str!("sweep.js");

/// The suffixes of a result column's statistics in `aggregate.csv`, in the
/// order of [`SweepPoint::stats`].
const STATISTICS: [&str; 4] = ["_mean", "_std", "_min", "_max"];

/// A column of the sweep page: an axis or a result.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepColumn {
    /// The column's name: a scenario key (`game.a`) or a result column
    /// without its statistic (`consensus`).
    pub name: String,
    /// The column in words ([`label`]): "utility weight a".
    pub label: String,
}

impl SweepColumn {
    fn new(name: &str) -> Self {
        SweepColumn { name: name.to_string(), label: label(name).text }
    }
}

/// The report of a case, linked from its grid point.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CaseLink {
    /// The case number (cases.csv's `case`).
    pub case: u64,
    /// The link to its `report.html`, relative to the page
    /// (`cases/17/report.html`).
    pub href: String,
}

/// One grid point: a row of `aggregate.csv`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepPoint {
    /// Its number, `aggregate.csv`'s `point`.
    pub point: u64,
    /// The values of the axis columns, as the file writes them.
    pub values: Vec<String>,
    /// The number of cases (initial states) of the point.
    pub cases: u64,
    /// Mean, std, min and max of every result column, in the order of
    /// [`SweepReportData::results`].
    pub stats: Vec<[f64; 4]>,
    /// The point's case reports, by case.
    pub reports: Vec<CaseLink>,
}

/// What the sweep page shows.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepReportData {
    /// The sweep file as `sweep.json` names it.
    pub sweep_file: String,
    /// The sweep file's text, or why it cannot be shown.
    pub sweep_text: Result<String, String>,
    /// The summary of `sweep.json`: cases, states, axes.
    pub summary: String,
    /// The axis columns (the sweep's axis keys, then its derived keys).
    pub axes: Vec<SweepColumn>,
    /// The result columns, each with its mean, std, min and max.
    pub results: Vec<SweepColumn>,
    /// The grid points, in the order of the file.
    pub points: Vec<SweepPoint>,
}

impl SweepReportData {
    /// The page of the aggregate `table` of the sweep of `manifest`, read
    /// from the file named `file` in messages; `sweep_text` is the sweep
    /// file's text (or why it cannot be read). No case reports yet
    /// ([`SweepReportData::link`]).
    ///
    /// # Errors
    /// [`ReportError::File`] naming `file` when a cell that should be a
    /// number is not one, or the file has no result columns.
    pub fn from_aggregate(
        table: &ResultTable,
        file: &str,
        manifest: &Manifest,
        sweep_text: Result<String, String>,
    ) -> Result<Self, ReportError> {
        let bad = |problem: String| ReportError::File { file: file.to_string(), problem };
        let axes: Vec<SweepColumn> = table.point_columns().iter().map(|c| SweepColumn::new(&c.name)).collect();
        let results: Vec<SweepColumn> = table
            .columns()
            .iter()
            .filter_map(|c| c.name.strip_suffix("_mean"))
            .filter(|name| STATISTICS.iter().all(|s| table.column(&format!("{name}{s}")).is_some()))
            .map(SweepColumn::new)
            .collect();
        if results.is_empty() {
            return Err(bad("no result column (COLUMN_mean, _std, _min and _max)".to_string()));
        }
        let mut points = Vec::with_capacity(table.len());
        for (i, row) in table.rows().enumerate() {
            let line = i + 2;
            let whole = |name: &str| {
                let text = row.text(name).unwrap_or_default();
                text.parse::<u64>()
                    .map_err(|_| bad(format!("line {line}: `{text}` in column {name} is not a whole number >= 0")))
            };
            let point = whole(&format::sweep::AGGREGATE_POINT.name)?;
            let cases = whole(&format::sweep::AGGREGATE_CASES.name)?;
            let values = axes.iter().map(|a| row.text(&a.name).unwrap_or_default().to_string()).collect();
            let mut stats = Vec::with_capacity(results.len());
            for r in &results {
                let mut four = [0.0; 4];
                for (slot, suffix) in four.iter_mut().zip(STATISTICS) {
                    let name = format!("{}{suffix}", r.name);
                    let text = row.text(&name).unwrap_or_default();
                    *slot = text
                        .parse::<f64>()
                        .map_err(|_| bad(format!("line {line}: `{text}` in column {name} is not a number")))?;
                }
                stats.push(four);
            }
            points.push(SweepPoint { point, values, cases, stats, reports: Vec::new() });
        }
        Ok(SweepReportData {
            sweep_file: manifest.sweep.clone(),
            sweep_text,
            summary: summary(manifest),
            axes,
            results,
            points,
        })
    }

    /// Links the report of `case` at `href` from its grid point `point`;
    /// false when the page has no such point.
    pub fn link(&mut self, point: u64, case: u64, href: String) -> bool {
        let Some(p) = self.points.iter_mut().find(|p| p.point == point) else { return false };
        let at = p.reports.partition_point(|r| r.case < case);
        p.reports.insert(at, CaseLink { case, href });
        true
    }
}

/// The text summary of a sweep's manifest.
fn summary(m: &Manifest) -> String {
    let points = m.points.len();
    let mut out = format!(
        "{} grid {} x {} initial {} = {} {}\n",
        points,
        if points == 1 { "point" } else { "points" },
        m.states,
        if m.states == 1 { "state" } else { "states" },
        m.cases,
        if m.cases == 1 { "case" } else { "cases" }
    );
    let _ = writeln!(out, "axes (then derived keys): {}", m.columns.join(", "));
    for (i, name) in m.columns.iter().enumerate() {
        let mut values: Vec<&str> = Vec::new();
        for p in &m.points {
            if let Some(v) = p.get(i).filter(|v| !values.contains(&v.as_str())) {
                values.push(v);
            }
        }
        let _ = writeln!(out, "  {name} ({}): {}", label(name).text, values.join(", "));
    }
    if !m.report_steps.is_empty() {
        let steps: Vec<String> = m.report_steps.iter().map(ToString::to_string).collect();
        let _ = writeln!(out, "report steps: {}", steps.join(", "));
    }
    let _ = writeln!(out, "shard {}; rhgame {}; fingerprint {}", m.shard, m.rhgame, m.fingerprint);
    out
}

/// The data the script reads.
#[derive(Serialize)]
struct Embedded<'a> {
    axes: &'a [SweepColumn],
    results: &'a [SweepColumn],
    points: &'a [SweepPoint],
    /// The anchors of the viridis scale, from 0 to 1 in eighths.
    viridis: Vec<[u8; 3]>,
}

/// The HTML text of the report of a sweep: one self-contained page that
/// opens from a file with no network.
#[must_use]
pub fn sweep_report_html(data: &SweepReportData) -> String {
    let viridis = (0..=8u8)
        .map(|i| {
            let c = crate::heatmap::viridis(f64::from(i) / 8.0);
            [c.0, c.1, c.2]
        })
        .collect();
    let embedded = Embedded { axes: &data.axes, results: &data.results, points: &data.points, viridis };
    let json = serde_json::to_string(&embedded).unwrap_or_else(|_| "{}".to_string()).replace('<', "\\u003c");
    let title = escape(&data.sweep_file);
    let reports: usize = data.points.iter().map(|p| p.reports.len()).sum();
    let mut out = String::new();
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>rhgame sweep report: {title}</title>\n<style>\n{STYLE}</style>\n</head>\n<body>\n\
         <header><h1>rhgame sweep report: {title}</h1>\n<p>{} grid {}, {}; {} case {}</p></header>\n",
        data.points.len(),
        if data.points.len() == 1 { "point" } else { "points" },
        rhgame::text::count(data.points.iter().map(|p| p.cases).sum::<u64>() as usize, "case"),
        reports,
        if reports == 1 { "report" } else { "reports" },
    );
    let options = |columns: &[SweepColumn], selected: usize| {
        let mut s = String::new();
        for (i, c) in columns.iter().enumerate() {
            let _ = write!(
                s,
                "<option value=\"{}\"{}>{} ({})</option>",
                escape(&c.name),
                if i == selected { " selected" } else { "" },
                escape(&c.name),
                escape(&c.label)
            );
        }
        s
    };
    let _ = write!(
        out,
        "<div class=\"controls\">\
         <label>result <select id=\"column\">{}</select></label>\n\
         <label>horizontal axis <select id=\"x\">{}</select></label>\n\
         <label>second axis <select id=\"x2\"><option value=\"\">none</option>{}</select></label>\n\
         <span id=\"fixed\"></span></div>\n\
         <main>\n<figure><figcaption id=\"caption\"></figcaption>\
         <svg id=\"plot\" class=\"plot\" viewBox=\"0 0 900 520\" role=\"img\"></svg></figure>\n\
         <noscript><p>The plot is drawn by the page's script; aggregate.csv has the values.</p></noscript>\n\
         <div id=\"tooltip\" role=\"tooltip\" hidden></div>\n\
         <section class=\"links\"><h2>Case reports of this view</h2>\n<p class=\"note\" id=\"links-note\"></p>\
         <ul id=\"case-links\"></ul></section>\n</main>\n",
        options(&data.results, 0),
        options(&data.axes, 0),
        options(&data.axes, usize::MAX),
    );
    let sweep_text = match &data.sweep_text {
        Ok(text) => escape(text),
        Err(why) => format!("({})", escape(why)),
    };
    let _ = write!(
        out,
        "<section class=\"text\">\n<h2>Sweep</h2>\n<pre id=\"summary\">{}</pre>\n\
         <h2>Sweep file <code>{title}</code></h2>\n<pre id=\"sweep-file\">{sweep_text}</pre>\n</section>\n\
         <script type=\"application/json\" id=\"sweep-data\">{json}</script>\n<script>\n{SCRIPT}</script>\n\
         </body>\n</html>\n",
        escape(&data.summary),
    );
    out
}
