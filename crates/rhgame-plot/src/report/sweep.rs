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
use super::html::{COMMON_SCRIPT, escape};
use crate::labels::label;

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
    let viridis = crate::color::VIRIDIS.to_vec();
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
        rhgame::text::count(
            usize::try_from(data.points.iter().map(|p| p.cases).sum::<u64>()).unwrap_or(usize::MAX),
            "case"
        ),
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
         <script type=\"application/json\" id=\"sweep-data\">{json}</script>\n<script>\n{COMMON_SCRIPT}{SCRIPT}</script>\n\
         </body>\n</html>\n",
        escape(&data.summary),
    );
    out
}

#[cfg(test)]
mod tests {
    use rhgame::sweep::results::{Manifest, ResultTable};
    use serde_json::Value;

    use super::*;

    const AGGREGATE: &str = "point,game.a,game.b,cases,final_z_mean,final_z_std,final_z_min,final_z_max,\
                             consensus_mean,consensus_std,consensus_min,consensus_max\n\
                             0,0,1,3,0.1,0.30000000000000004,1e-7,2.5,1,0,1,1\n\
                             1,0.5,0.5,3,0.00002349694143057459,0,-0,123456789012345680000,0.3333333333333333,0.5,0,1\n";

    fn manifest(sweep: &str) -> Manifest {
        Manifest {
            format: 1,
            rhgame: "0.1.0".to_string(),
            fingerprint: "0123456789abcdef".to_string(),
            sweep: sweep.to_string(),
            columns: vec!["game.a".to_string(), "game.b".to_string()],
            states: 3,
            cases: 6,
            shard: "0/1".to_string(),
            points: vec![vec!["0".to_string(), "1".to_string()], vec!["0.5".to_string(), "0.5".to_string()]],
            report_steps: Vec::new(),
            general_sum: false,
        }
    }

    fn data(text: &str, sweep_text: Result<String, String>) -> Result<SweepReportData, ReportError> {
        let table = ResultTable::read_aggregate(text.as_bytes(), "out/aggregate.csv").unwrap();
        SweepReportData::from_aggregate(&table, "out/aggregate.csv", &manifest("a </script> <b>.toml"), sweep_text)
    }

    /// The JSON the page embeds.
    fn embedded(html: &str) -> Value {
        let start = "<script type=\"application/json\" id=\"sweep-data\">";
        let json = html.split_once(start).unwrap().1.split_once("</script>").unwrap().0;
        serde_json::from_str(json).unwrap()
    }

    #[test]
    fn the_page_embeds_every_point_exactly_and_escapes_the_text() {
        let mut d =
            data(AGGREGATE, Ok("base = \"x\"\n# </script><script>alert(1)</script> & more\n".to_string())).unwrap();
        assert_eq!(d.results.iter().map(|r| r.name.as_str()).collect::<Vec<_>>(), ["final_z", "consensus"]);
        assert_eq!(d.axes[0].label, "utility weight a");
        assert!(d.link(1, 5, "cases/5/report.html".to_string()));
        assert!(d.link(1, 4, "cases/4/report.html".to_string()));
        assert!(!d.link(7, 21, "cases/21/report.html".to_string()), "no point 7");
        let html = sweep_report_html(&d);
        assert_eq!(html, sweep_report_html(&d), "the same page for the same data");
        assert_eq!(html.matches("</script>").count(), 2, "only the page's own scripts end");
        assert!(html.contains("&lt;/script&gt;&lt;script&gt;alert(1)&lt;/script&gt; &amp; more"));
        for id in ["id=\"column\"", "id=\"x\"", "id=\"x2\"", "id=\"tooltip\"", "id=\"case-links\""] {
            assert!(html.contains(id), "{id}");
        }
        let json = embedded(&html);
        let table = ResultTable::read_aggregate(AGGREGATE.as_bytes(), "a.csv").unwrap();
        let points = json["points"].as_array().unwrap();
        assert_eq!(points.len(), table.len());
        for (row, point) in table.rows().zip(points) {
            assert_eq!(point["point"].to_string(), row.text("point").unwrap());
            assert_eq!(point["cases"].to_string(), row.text("cases").unwrap());
            for (i, name) in ["final_z", "consensus"].iter().enumerate() {
                for (j, stat) in STATISTICS.iter().enumerate() {
                    let file: f64 = row.text(&format!("{name}{stat}")).unwrap().parse().unwrap();
                    let page = point["stats"][i][j].as_f64().unwrap();
                    assert_eq!(page.to_bits(), file.to_bits(), "point {point}: {name}{stat}");
                }
            }
        }
        let links: Vec<&str> =
            points[1]["reports"].as_array().unwrap().iter().map(|r| r["href"].as_str().unwrap()).collect();
        assert_eq!(links, ["cases/4/report.html", "cases/5/report.html"], "by case");
        assert_eq!(json["viridis"].as_array().unwrap().len(), 9);
        assert_eq!(json["viridis"][0], serde_json::json!([68, 1, 84]));
    }

    #[test]
    fn an_unreadable_sweep_file_is_said_and_bad_cells_are_named() {
        let html = sweep_report_html(&data(AGGREGATE, Err("cannot read s.toml: gone".to_string())).unwrap());
        assert!(html.contains("(cannot read s.toml: gone)"));
        let bad = AGGREGATE.replace(",0.1,0.30000000000000004,", ",0.1,x,");
        let e = data(&bad, Ok(String::new())).unwrap_err();
        assert_eq!(e.to_string(), "out/aggregate.csv: line 2: `x` in column final_z_std is not a number");
        let e = data("point,game.a,cases\n0,1,3\n", Ok(String::new())).unwrap_err();
        assert!(e.to_string().contains("no result column"), "{e}");
    }
}
