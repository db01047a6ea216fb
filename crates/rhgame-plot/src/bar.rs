//! Bar charts over categories: a value for each named category (the options
//! of a reading such as `model.attacker_ties`, which have no order or
//! distance between them) and each series, the bars of one category side by
//! side. The legend sits in a column right of the plot, as for line charts.
//!
//! Series take colours and point markers in turn (series i: colour i mod
//! 10, marker i mod 6, the marker drawn on top of each of its bars), so
//! that bars stay apart also in gray-scale. The y axis follows the kind of
//! number plotted ([`Scale`]) and always shows 0, where the bars stand.

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::PlotError;
use crate::labels::Scale;
use crate::line::series_color;
use crate::style::{
    AXIS_DESC_SIZE, MARKER_RADIUS, Sample, Shape, TICK_SIZE, column_legend, draw_err, draw_marker, font, format_number,
    legend_width, name_at, ticked, title_font, value_axis,
};

/// A bar chart: what [`crate::bar_chart`] draws.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BarChart {
    /// The title above the plot.
    pub title: String,
    /// The label of the x axis (what the categories are).
    pub x_label: String,
    /// The label of the y axis.
    pub y_label: String,
    /// The categories along the x axis, in order.
    pub categories: Vec<String>,
    /// The series: one bar in every category each, drawn left to right in
    /// this order.
    pub series: Vec<Bars>,
    /// The kind of the values, which decides the y range.
    pub y_scale: Scale,
}

/// One named series of a [`BarChart`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Bars {
    /// The legend entry (no entry when empty).
    pub name: String,
    /// One value per category, in the order of [`BarChart::categories`]; a
    /// non-finite value draws no bar.
    pub values: Vec<f64>,
}

impl Bars {
    /// A series named `name` with `values`, one per category.
    #[must_use]
    pub fn new(name: impl Into<String>, values: Vec<f64>) -> Self {
        Bars { name: name.into(), values }
    }
}

/// The share of a category's width its bars fill.
const GROUP_WIDTH: f64 = 0.8;

/// The marker shape of the series at `position`.
fn shape_of(position: usize) -> Shape {
    Shape::ALL[position % Shape::ALL.len()]
}

fn check(spec: &BarChart) -> Result<(), PlotError> {
    let n = spec.categories.len();
    if let Some(s) = spec.series.iter().find(|s| s.values.len() != n) {
        return Err(PlotError::Data(format!(
            "bar series {:?} has {} values for {n} categories",
            s.name,
            s.values.len()
        )));
    }
    Ok(())
}

pub(crate) fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, spec: &BarChart) -> Result<(), PlotError> {
    check(spec)?;
    let entries: Vec<(Sample, String)> = spec
        .series
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.name.is_empty())
        .map(|(i, s)| (Sample::Bar { color: series_color(i), marker: shape_of(i) }, s.name.clone()))
        .collect();
    let (width, _) = root.dim_in_pixel();
    let labels: Vec<&str> = entries.iter().map(|e| e.1.as_str()).collect();
    let legend = if entries.is_empty() { 0 } else { legend_width(root, &labels)?.min(width * 2 / 5) };
    let (plot_area, legend_area) = root.split_horizontally(width - legend);

    #[expect(clippy::cast_precision_loss, reason = "a small count of categories")]
    let n = spec.categories.len().max(1) as f64;
    let x_range = -0.5..n - 0.5;
    #[expect(clippy::cast_precision_loss, reason = "a small count of categories")]
    let x_ticks: Vec<f64> = (0..spec.categories.len()).map(|i| i as f64).collect();
    // The bars stand on 0, so 0 is on the axis whatever the values.
    let mut values: Vec<f64> = spec.series.iter().flat_map(|s| s.values.iter().copied()).collect();
    values.push(0.0);
    let (y_range, y_ticks) = value_axis(&values, spec.y_scale, 10);
    let baseline = 0.0_f64.clamp(y_range.start, y_range.end);

    let mut chart = ChartBuilder::on(&plot_area)
        .caption(&spec.title, title_font(&plot_area, &spec.title))
        .margin(16)
        .x_label_area_size(64)
        .y_label_area_size(96)
        .build_cartesian_2d(ticked(&x_range, x_ticks), ticked(&y_range, y_ticks))
        .map_err(draw_err)?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_desc(&spec.x_label)
        .y_desc(&spec.y_label)
        .axis_desc_style(font(AXIS_DESC_SIZE))
        .label_style(font(TICK_SIZE))
        .x_label_formatter(&|v| name_at(&spec.categories, *v))
        .y_label_formatter(&|v| format_number(*v))
        .draw()
        .map_err(draw_err)?;

    #[expect(clippy::cast_precision_loss, reason = "a small count of series")]
    let bar = GROUP_WIDTH / spec.series.len().max(1) as f64;
    let (columns, rows) = chart.plotting_area().get_pixel_range();
    for (i, s) in spec.series.iter().enumerate() {
        let color = series_color(i);
        for (c, &v) in s.values.iter().enumerate() {
            if !v.is_finite() {
                continue;
            }
            // Values beyond the axis are drawn to its end.
            let top = v.clamp(y_range.start, y_range.end);
            #[expect(clippy::cast_precision_loss, reason = "small counts")]
            let left = c as f64 - GROUP_WIDTH / 2.0 + i as f64 * bar;
            let corners = [(left + 0.05 * bar, baseline), (left + 0.95 * bar, top)];
            chart.draw_series(std::iter::once(Rectangle::new(corners, color.filled()))).map_err(draw_err)?;
            chart.draw_series(std::iter::once(Rectangle::new(corners, BLACK.stroke_width(1)))).map_err(draw_err)?;
            let at = chart.backend_coord(&(left + bar / 2.0, top));
            if columns.contains(&at.0) && rows.contains(&at.1) {
                draw_marker(root, shape_of(i), at, MARKER_RADIUS, BLACK)?;
            }
        }
    }

    column_legend(&legend_area, 70, &entries)
}
