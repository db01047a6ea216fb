//! Charts of one rolling-horizon run, as the paper's Sec. 8.1 figures: the
//! agent states x_i\[k\] (Figs. 1 and 3) and the status of every edge of
//! G^D_k over k (Figs. 2 and 4).

use plotters::coord::Shift;
use plotters::prelude::*;

use rhgame::Scenario;
use rhgame::rolling::Run;

use crate::line::{LineChart, Series};
use crate::style::{
    AXIS_DESC_SIZE, DASH, GAP, Sample, TICK_SIZE, TITLE_SIZE, draw_err, font, nice_ticks, row_legend,
    row_legend_height, thin, ticked,
};
use crate::{Body, Chart, DEFAULT_SIZE, MAX_SIDE, PlotError, line_chart};

/// The agent states x_i\[k\] of `run` over k = 0..K, one line per agent
/// (legend "agent i", 1-based), axes "k" and "x_i\[k\]".
///
/// Rows of the trajectory shorter than the first count as missing values
/// (the line breaks there), as do NaN states.
#[must_use]
pub fn states_chart(run: &Run, title: &str) -> Chart {
    let n = run.trajectory.first().map_or(0, Vec::len);
    let series = (0..n)
        .map(|i| {
            let points = run
                .trajectory
                .iter()
                .enumerate()
                .map(|(k, x)| (step_x(k), x.get(i).copied().unwrap_or(f64::NAN)))
                .collect();
            Series::new(format!("agent {}", i + 1), points)
        })
        .collect();
    line_chart(&LineChart {
        title: title.to_string(),
        x_label: "k".to_string(),
        y_label: "x_i[k]".to_string(),
        series,
        markers: Vec::new(),
        integer_x: true,
    })
}

#[expect(clippy::cast_precision_loss, reason = "a step index, far below 2^52")]
fn step_x(k: usize) -> f64 {
    k as f64
}

/// What an edge is at one step, in the paper's legend.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Status {
    /// In S_k: no line.
    Strong,
    /// In N_k and not in D_k: dashed red.
    Normal,
    /// In N_k and in D_k: dashed black.
    Recovered,
    /// Not attacked: solid black.
    Intact,
}

impl Status {
    fn sample(self) -> Sample {
        match self {
            Status::Strong => Sample::Empty,
            Status::Normal => Sample::Dashed(RED, EDGE_WIDTH),
            Status::Recovered => Sample::Dashed(BLACK, EDGE_WIDTH),
            Status::Intact => Sample::Solid(BLACK, EDGE_WIDTH),
        }
    }

    fn label(self) -> &'static str {
        match self {
            Status::Strong => "strongly attacked (no line)",
            Status::Normal => "normally attacked, not recovered",
            Status::Recovered => "recovered",
            Status::Intact => "not attacked",
        }
    }
}

const EDGE_WIDTH: u32 = 3;

/// Vertical pixels per edge row beyond which the chart grows taller.
const ROW_PITCH: u32 = 30;

/// The data of an edge-status chart.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct EdgeTimeline {
    title: String,
    /// "i-j" per edge, in edge order.
    labels: Vec<String>,
    /// Per step: its k and every edge's status.
    steps: Vec<(usize, Vec<Status>)>,
}

/// The status of every edge of `scenario`'s graph at every step of `run`:
/// one row per edge (labelled "i-j", first edge on top), step k drawn over
/// [k, k+1] with no line when strongly attacked, dashed red when normally
/// attacked and not recovered, dashed black when recovered and solid black
/// when not attacked; a legend below the plot explains the four.
///
/// Consecutive steps of one status are drawn as one line, so dashes run on
/// evenly. The chart grows taller than 600 pixels for graphs of more than
/// about 15 edges.
#[must_use]
pub fn edges_chart(scenario: &Scenario, run: &Run, title: &str) -> Chart {
    let graph = &scenario.model.graph;
    let labels: Vec<String> = graph.edges().iter().map(|&(i, j)| format!("{}-{}", i + 1, j + 1)).collect();
    let steps = run
        .steps
        .iter()
        .map(|s| {
            let a = s.actions;
            let status = (0..labels.len())
                .map(|e| {
                    let bit = |set: u64| set >> e & 1 == 1;
                    if bit(a.strong) {
                        Status::Strong
                    } else if bit(a.normal) {
                        if bit(a.recovered) { Status::Recovered } else { Status::Normal }
                    } else {
                        Status::Intact
                    }
                })
                .collect();
            (s.k, status)
        })
        .collect();
    let rows = u32::try_from(labels.len()).unwrap_or(u32::MAX);
    let height = rows.saturating_mul(ROW_PITCH).saturating_add(180).clamp(DEFAULT_SIZE.1, MAX_SIDE);
    Chart::new(Body::Edges(EdgeTimeline { title: title.to_string(), labels, steps }), (DEFAULT_SIZE.0, height))
}

/// The legend entries of the edge chart, in the paper's order of
/// appearance on a typical plot.
const LEGEND: [Status; 4] = [Status::Intact, Status::Recovered, Status::Normal, Status::Strong];

pub(crate) fn draw_edges<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    spec: &EdgeTimeline,
) -> Result<(), PlotError> {
    const LEFT: u32 = 16 + 90;
    let left = i32::try_from(LEFT).unwrap_or(0);
    let labels: Vec<&str> = LEGEND.iter().map(|s| s.label()).collect();
    let legend_h = row_legend_height(root, left, &labels)? + 16;
    let (_, height) = root.dim_in_pixel();
    let (plot_area, legend_area) = root.split_vertically(height.saturating_sub(legend_h));

    let m = spec.labels.len();
    let end = spec.steps.iter().map(|s| s.0.saturating_add(1)).max().unwrap_or(1);
    let x_range = 0.0..step_x(end);
    #[expect(clippy::cast_precision_loss, reason = "at most 64 rows")]
    let y_range = -0.5..(m.max(1) as f64 - 0.5);
    // Row r (0-based, from the top) is edge r, at y = m - 1 - r.
    let row_y = |e: usize| step_x(m - 1 - e);
    let rows: Vec<f64> = (0..m).rev().map(row_y).collect();
    let max_rows = usize::try_from(plot_area.dim_in_pixel().1 / 18).unwrap_or(1);

    let mut chart = ChartBuilder::on(&plot_area)
        .caption(&spec.title, font(TITLE_SIZE))
        .margin(16)
        .margin_bottom(0)
        .x_label_area_size(64)
        .y_label_area_size(LEFT - 16)
        .build_cartesian_2d(ticked(&x_range, nice_ticks(&x_range, 22, true)), ticked(&y_range, thin(&rows, max_rows)))
        .map_err(draw_err)?;

    // Alternate shaded bands keep the rows apart.
    let band = RGBColor(236, 236, 236).filled();
    chart
        .draw_series((0..m).filter(|e| e % 2 == 0).map(|e| {
            let y = row_y(e);
            Rectangle::new([(x_range.start, y - 0.5), (x_range.end, y + 0.5)], band)
        }))
        .map_err(draw_err)?;

    let label_of = |y: &f64| {
        #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "a row index checked below")]
        let row = y.round().max(0.0) as usize;
        m.checked_sub(row + 1).and_then(|e| spec.labels.get(e)).cloned().unwrap_or_default()
    };
    chart
        .configure_mesh()
        .disable_y_mesh()
        .x_desc("k")
        .y_desc("edge")
        .axis_desc_style(font(AXIS_DESC_SIZE))
        .label_style(font(TICK_SIZE))
        .x_label_formatter(&|v| crate::style::format_number(*v))
        .y_label_formatter(&label_of)
        .draw()
        .map_err(draw_err)?;

    for e in 0..m {
        let y = row_y(e);
        for (status, from, to) in status_runs(&spec.steps, e) {
            let ends = [(step_x(from), y), (step_x(to), y)];
            match status.sample() {
                Sample::Solid(c, w) => chart.draw_series(LineSeries::new(ends, c.stroke_width(w))),
                Sample::Dashed(c, w) => chart.draw_series(DashedLineSeries::new(ends, DASH, GAP, c.stroke_width(w))),
                Sample::Empty => continue,
            }
            .map_err(draw_err)?;
        }
    }

    let entries: Vec<(Sample, String)> = LEGEND.iter().map(|s| (s.sample(), s.label().to_string())).collect();
    row_legend(&legend_area, left, &entries)
}

/// The runs of one status of edge `e`: (status, first k, last k + 1), with
/// consecutive steps merged.
fn status_runs(steps: &[(usize, Vec<Status>)], e: usize) -> Vec<(Status, usize, usize)> {
    let mut out: Vec<(Status, usize, usize)> = Vec::new();
    for (k, status) in steps {
        let Some(&s) = status.get(e) else { continue };
        match out.last_mut() {
            Some(last) if last.0 == s && last.2 == *k => last.2 = k.saturating_add(1),
            _ => out.push((s, *k, k.saturating_add(1))),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_merge_consecutive_steps() {
        use Status::{Intact, Normal, Strong};
        let steps: Vec<(usize, Vec<Status>)> =
            [Intact, Intact, Normal, Strong, Strong].iter().enumerate().map(|(k, &s)| (k, vec![s])).collect();
        assert_eq!(status_runs(&steps, 0), vec![(Intact, 0, 2), (Normal, 2, 3), (Strong, 3, 5)]);
        assert!(status_runs(&steps, 1).is_empty());
    }
}
