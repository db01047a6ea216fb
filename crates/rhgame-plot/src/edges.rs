//! The edge-status chart of one run, as the paper's Figs. 2 and 4 (with a
//! colour and a shape per status): what it shows of each edge at each step
//! and how it is drawn.

use plotters::coord::Shift;
use plotters::prelude::*;
use rhgame::format::run::EdgeStatus;

use crate::error::PlotError;
use crate::style::{
    AXIS_DESC_SIZE, DOUBLE_SPACING, Dash, MARKER_RADIUS, Sample, Shape, TICK_SIZE, draw_err, draw_marker, draw_path,
    font, nice_ticks, row_legend, row_legend_height, thin, ticked, title_font,
};

#[expect(clippy::cast_precision_loss, reason = "a step index, far below 2^52")]
pub(crate) fn step_x(k: usize) -> f64 {
    k as f64
}

/// How the chart draws an edge's status at one step. Each status has its
/// own colour and its own shape, so that none can pass for another in
/// gray-scale or at one step long: [`EdgeStatus::Strong`] no line but a
/// purple cross, [`EdgeStatus::Normal`] a red dash (at least one gap per
/// step), [`EdgeStatus::Recovered`] a thin blue double line,
/// [`EdgeStatus::Up`] a thick black line.
pub(crate) fn sample(status: EdgeStatus) -> Sample {
    match status {
        EdgeStatus::Strong => Sample::Cross(STRONG_COLOR),
        EdgeStatus::Normal => {
            Sample::Line { color: NORMAL_COLOR, width: NORMAL_WIDTH, dash: Dash::Dashed, marker: None }
        }
        EdgeStatus::Recovered => Sample::Double(RECOVERED_COLOR, RECOVERED_WIDTH),
        EdgeStatus::Up => Sample::Line { color: BLACK, width: INTACT_WIDTH, dash: Dash::Solid, marker: None },
    }
}

/// The legend's words for a status.
pub(crate) fn label(status: EdgeStatus) -> &'static str {
    match status {
        EdgeStatus::Strong => "strongly attacked (cross, no line)",
        EdgeStatus::Normal => "normally attacked, not recovered (red dashes)",
        EdgeStatus::Recovered => "normally attacked and recovered (blue double line)",
        EdgeStatus::Up => "not attacked (black line)",
    }
}

/// Colours and widths (pixels) of the four statuses.
pub(crate) const STRONG_COLOR: RGBColor = RGBColor(150, 0, 150);
pub(crate) const NORMAL_COLOR: RGBColor = RGBColor(255, 0, 0);
pub(crate) const RECOVERED_COLOR: RGBColor = RGBColor(0, 90, 200);
pub(crate) const INTACT_WIDTH: u32 = 4;
pub(crate) const NORMAL_WIDTH: u32 = 3;
pub(crate) const RECOVERED_WIDTH: u32 = 2;

/// The data of an edge-status chart.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct EdgeTimeline {
    pub(crate) title: String,
    /// "i-j" per edge, in edge order.
    pub(crate) labels: Vec<String>,
    /// Per step: its k and every edge's status.
    pub(crate) steps: Vec<(usize, Vec<EdgeStatus>)>,
}

/// The legend entries of the edge chart.
pub(crate) const LEGEND: [EdgeStatus; 4] =
    [EdgeStatus::Up, EdgeStatus::Recovered, EdgeStatus::Normal, EdgeStatus::Strong];

pub(crate) fn draw_edges<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    spec: &EdgeTimeline,
) -> Result<(), PlotError> {
    const LEFT: u32 = 16 + 90;
    let left = i32::try_from(LEFT).unwrap_or(0);
    let labels: Vec<&str> = LEGEND.iter().map(|&s| label(s)).collect();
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
        .caption(&spec.title, title_font(&plot_area, &spec.title))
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
        .x_desc("time step k")
        .y_desc("edge i-j")
        .axis_desc_style(font(AXIS_DESC_SIZE))
        .label_style(font(TICK_SIZE))
        .x_label_formatter(&|v| crate::style::format_number(*v))
        .y_label_formatter(&label_of)
        .draw()
        .map_err(draw_err)?;

    let (columns, _) = chart.plotting_area().get_pixel_range();
    for (k, status) in &spec.steps {
        let (x0, _) = chart.backend_coord(&(step_x(*k), 0.0));
        let (x1, _) = chart.backend_coord(&(step_x(k.saturating_add(1)), 0.0));
        if x1 <= columns.start || x0 >= columns.end {
            continue;
        }
        let (x0, x1) = (x0.max(columns.start), x1.min(columns.end));
        for (e, &s) in status.iter().enumerate().take(m) {
            let (_, y) = chart.backend_coord(&(0.0, row_y(e)));
            draw_step(root, s, x0, x1, y)?;
        }
    }

    let entries: Vec<(Sample, String)> = LEGEND.iter().map(|&s| (sample(s), label(s).to_string())).collect();
    row_legend(&legend_area, left, &entries)
}

/// Draws one step of one edge, over pixels `x0..x1` of row `y`.
fn draw_step<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    status: EdgeStatus,
    x0: i32,
    x1: i32,
    y: i32,
) -> Result<(), PlotError> {
    let w = x1 - x0;
    match status {
        EdgeStatus::Up => draw_path(root, vec![(x0, y), (x1, y)], BLACK, INTACT_WIDTH, Dash::Solid),
        EdgeStatus::Recovered => {
            let half = DOUBLE_SPACING / 2;
            draw_path(root, vec![(x0, y - half), (x1, y - half)], RECOVERED_COLOR, RECOVERED_WIDTH, Dash::Solid)?;
            draw_path(root, vec![(x0, y + half), (x1, y + half)], RECOVERED_COLOR, RECOVERED_WIDTH, Dash::Solid)
        }
        EdgeStatus::Normal => {
            // Dashes that start afresh in every step, with a gap at both
            // ends, so even a one-step attack reads as dashed.
            let inset = if w >= 16 { 3 } else { (w / 4).max(1) };
            let (a, b) = (x0 + inset, x1 - inset);
            if b <= a {
                return Ok(());
            }
            let dash = if w >= 16 { Dash::Dashed } else { Dash::Solid };
            draw_path(root, vec![(a, y), (b, y)], NORMAL_COLOR, NORMAL_WIDTH, dash)
        }
        EdgeStatus::Strong => {
            let r = (w / 2 - 1).clamp(2, MARKER_RADIUS + 1);
            draw_marker(root, Shape::Cross, ((x0 + x1) / 2, y), r, STRONG_COLOR)
        }
    }
}
