//! Line charts: named series of (x, y) points over two labelled axes, with
//! optional vertical marker lines (a critical parameter value, say). The
//! legend sits in a column right of the plot, never over the data.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::PlotError;
use crate::style::{
    AXIS_DESC_SIZE, DASH, GAP, LEGEND_SIZE, PALETTE, Sample, TICK_SIZE, TITLE_SIZE, axis_range, column_legend,
    draw_err, font, format_number, legend_width, nice_ticks, ticked,
};

/// A line chart: what [`crate::line_chart`] draws.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LineChart {
    /// The title above the plot.
    pub title: String,
    /// The label of the x axis.
    pub x_label: String,
    /// The label of the y axis.
    pub y_label: String,
    /// The lines, drawn in order, coloured by position.
    pub series: Vec<Series>,
    /// Vertical marker lines.
    pub markers: Vec<Marker>,
    /// The x values are integers (time steps, horizons): ticks only at
    /// integers.
    pub integer_x: bool,
}

/// One named line of a [`LineChart`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Series {
    /// The legend entry (no entry when empty).
    pub name: String,
    /// The points, joined in order. A non-finite coordinate breaks the line
    /// there; a point with no finite neighbour shows as a dot.
    pub points: Vec<(f64, f64)>,
    /// Dashed instead of solid (to tell two families of lines apart, as
    /// the paper's path vs complete graph curves).
    pub dashed: bool,
    /// The palette slot of its colour; `None`: its position in the chart.
    /// Two series with one slot share a colour (h = 2 solid and dashed).
    pub color: Option<usize>,
}

impl Series {
    /// A solid series.
    #[must_use]
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series { name: name.into(), points, dashed: false, color: None }
    }

    /// The same series, dashed.
    #[must_use]
    pub fn dashed(mut self) -> Self {
        self.dashed = true;
        self
    }

    /// The same series in the colour of palette slot `slot`.
    #[must_use]
    pub fn with_color(mut self, slot: usize) -> Self {
        self.color = Some(slot);
        self
    }

    fn color_of(&self, position: usize) -> RGBColor {
        series_color(self.color.unwrap_or(position))
    }
}

/// A vertical line at `x` across the plot, with a label at its top.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Marker {
    /// Where the line stands on the x axis.
    pub x: f64,
    /// Its label, such as "critical a".
    pub label: String,
}

impl Marker {
    /// A marker at `x` labelled `label`.
    #[must_use]
    pub fn new(x: f64, label: impl Into<String>) -> Self {
        Marker { x, label: label.into() }
    }
}

/// The colour of series number `i`.
pub(crate) fn series_color(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

const LINE_WIDTH: u32 = 2;

/// The runs of consecutive finite points of `points`.
fn finite_runs(points: &[(f64, f64)]) -> impl Iterator<Item = &[(f64, f64)]> {
    points.split(|(x, y)| !(x.is_finite() && y.is_finite())).filter(|run| !run.is_empty())
}

pub(crate) fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, spec: &LineChart) -> Result<(), PlotError> {
    let entries: Vec<(Sample, String)> = spec
        .series
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.name.is_empty())
        .map(|(i, s)| {
            let c = s.color_of(i);
            (if s.dashed { Sample::Dashed(c, LINE_WIDTH) } else { Sample::Solid(c, LINE_WIDTH) }, s.name.clone())
        })
        .collect();
    let (width, _) = root.dim_in_pixel();
    let labels: Vec<&str> = entries.iter().map(|e| e.1.as_str()).collect();
    let legend = if entries.is_empty() { 0 } else { legend_width(root, &labels)?.min(width * 2 / 5) };
    let (plot_area, legend_area) = root.split_horizontally(width - legend);

    let xs = spec.series.iter().flat_map(|s| s.points.iter().map(|p| p.0)).chain(spec.markers.iter().map(|m| m.x));
    let x_range = axis_range(xs, 0.0);
    let y_values = spec.series.iter().flat_map(|s| s.points.iter().map(|p| p.1));
    let mut y_range = axis_range(y_values, 0.05);
    if spec.markers.iter().any(|m| m.x.is_finite() && !m.label.is_empty()) {
        // Headroom for the marker labels, which sit at the top of the plot.
        y_range.end += 0.08 * (y_range.end - y_range.start);
    }

    let mut chart = ChartBuilder::on(&plot_area)
        .caption(&spec.title, font(TITLE_SIZE))
        .margin(16)
        .x_label_area_size(64)
        .y_label_area_size(96)
        .build_cartesian_2d(
            ticked(&x_range, nice_ticks(&x_range, 12, spec.integer_x)),
            ticked(&y_range, nice_ticks(&y_range, 10, false)),
        )
        .map_err(draw_err)?;
    chart
        .configure_mesh()
        .x_desc(&spec.x_label)
        .y_desc(&spec.y_label)
        .axis_desc_style(font(AXIS_DESC_SIZE))
        .label_style(font(TICK_SIZE))
        .x_label_formatter(&|v| format_number(*v))
        .y_label_formatter(&|v| format_number(*v))
        .draw()
        .map_err(draw_err)?;

    let grey = RGBColor(90, 90, 90);
    for m in spec.markers.iter().filter(|m| m.x.is_finite()) {
        let ends = [(m.x, y_range.start), (m.x, y_range.end)];
        chart.draw_series(DashedLineSeries::new(ends, DASH, GAP, grey.stroke_width(2))).map_err(draw_err)?;
        // Labels of markers near the right end go left of their line, so
        // that they stay inside the plot.
        let right_end = m.x > x_range.start + 0.75 * (x_range.end - x_range.start);
        let (anchor, dx) = if right_end { (HPos::Right, -6) } else { (HPos::Left, 6) };
        let style = font(LEGEND_SIZE).color(&grey).pos(Pos::new(anchor, VPos::Top));
        let label = EmptyElement::at((m.x, y_range.end)) + Text::new(m.label.clone(), (dx, 6), style);
        chart.draw_series(std::iter::once(label)).map_err(draw_err)?;
    }

    for (i, s) in spec.series.iter().enumerate() {
        let style = s.color_of(i).stroke_width(LINE_WIDTH);
        for run in finite_runs(&s.points) {
            if run.len() == 1 {
                chart.draw_series(std::iter::once(Circle::new(run[0], 3, style.filled()))).map_err(draw_err)?;
            } else if s.dashed {
                chart.draw_series(DashedLineSeries::new(run.iter().copied(), DASH, GAP, style)).map_err(draw_err)?;
            } else {
                chart.draw_series(LineSeries::new(run.iter().copied(), style)).map_err(draw_err)?;
            }
        }
    }

    column_legend(&legend_area, 70, &entries)
}
