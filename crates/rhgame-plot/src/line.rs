//! Line charts: named series of (x, y) points over two labelled axes, with
//! optional vertical marker lines (a critical parameter value, say). The
//! legend sits in a column right of the plot, never over the data.
//!
//! Series take colours, point markers and dash patterns in turn (series i:
//! colour i mod 10, marker i mod 6, dash pattern floor(i / 6) mod 3), so
//! that any two of the first 18 differ in at least two of the three and
//! overlapping lines stay apart, also in gray-scale. The y axis follows the kind of
//! number plotted ([`Scale`]).

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::color::viridis;
use crate::error::PlotError;
use crate::labels::Scale;
use crate::style::{
    AXIS_DESC_SIZE, DASH, Dash, GAP, LEGEND_SIZE, MARKER_RADIUS, PALETTE, Sample, Shape, TICK_SIZE, axis_range,
    column_legend, draw_err, draw_marker, font, format_number, legend_width, nice_ticks, ticked, title_font,
    value_axis,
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
    /// The kind of the y values, which decides the y range: a fraction is
    /// drawn on 0..1, a count from 0 (or a round number), anything else on
    /// the data's range.
    pub y_scale: Scale,
    /// For many lines (the states of 30 agents and more): each line in the
    /// viridis colour of its position, first to last, thin, solid and
    /// without markers, and in place of the legend a colour bar captioned
    /// with this text, ticked at 1 and at the number of lines. `None`: the
    /// legend of colours, markers and dashes.
    pub gradient: Option<String>,
}

/// One named line of a [`LineChart`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Series {
    /// The legend entry (no entry when empty).
    pub name: String,
    /// The points, joined in order. A non-finite coordinate breaks the line
    /// there; a point with no finite neighbour shows as a dot.
    pub points: Vec<(f64, f64)>,
    /// Dashed (to tell two families of lines apart, as the paper's path vs
    /// complete graph curves); otherwise the dash pattern follows the
    /// series' position (solid for the first six).
    pub dashed: bool,
    /// The palette slot of its colour; `None`: its position in the chart.
    /// Two series with one slot share a colour (h = 2 solid and dashed).
    pub color: Option<usize>,
    /// A band (low, high) around each point, drawn light in the series'
    /// colour under the lines (a spread such as the mean +- one standard
    /// deviation); empty for none. One entry per point.
    pub band: Vec<(f64, f64)>,
}

impl Series {
    /// A solid series.
    #[must_use]
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series { name: name.into(), points, dashed: false, color: None, band: Vec::new() }
    }

    /// The same series with the band `band`, (low, high) per point.
    #[must_use]
    pub fn with_band(mut self, band: Vec<(f64, f64)>) -> Self {
        self.band = band;
        self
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

    /// The dash pattern of the series at `position`.
    fn dash_of(&self, position: usize) -> Dash {
        if self.dashed { Dash::Dashed } else { Dash::ALL[(position / Shape::ALL.len()) % Dash::ALL.len()] }
    }

    /// The legend sample of the series at `position`.
    fn sample(&self, position: usize) -> Sample {
        Sample::Line {
            color: self.color_of(position),
            width: LINE_WIDTH,
            dash: self.dash_of(position),
            marker: Some(shape_of(position)),
        }
    }
}

/// The marker shape of the series at `position`.
fn shape_of(position: usize) -> Shape {
    Shape::ALL[position % Shape::ALL.len()]
}

/// Markers on a series at most, spread evenly over its points.
const MARKERS_PER_SERIES: usize = 12;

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

/// For each series, the first earlier named series it coincides with:
/// the same x values and y values within 1e-9 of the larger magnitude (a
/// line drawn exactly over another, which its legend entry then says).
fn coinciding(series: &[Series]) -> Vec<Option<usize>> {
    let same = |a: &Series, b: &Series| {
        a.points.len() == b.points.len()
            && !a.points.is_empty()
            && a.points.iter().zip(&b.points).all(|(p, q)| {
                #[expect(clippy::float_cmp, reason = "the same sweep values")]
                let x = p.0 == q.0;
                x && ((p.1 - q.1).abs() <= 1e-9 * p.1.abs().max(q.1.abs()).max(1.0) || (p.1.is_nan() && q.1.is_nan()))
            })
    };
    (0..series.len()).map(|i| (0..i).find(|&j| !series[j].name.is_empty() && same(&series[i], &series[j]))).collect()
}

/// The legend's entries: each named series, saying which earlier one it
/// is drawn over; none for a chart with a gradient.
fn legend_entries(spec: &LineChart) -> Vec<(Sample, String)> {
    let over = coinciding(&spec.series);
    spec.series
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.name.is_empty() && spec.gradient.is_none())
        .map(|(i, s)| {
            let name = match over[i] {
                Some(j) => format!("{} (= {}, drawn over it)", s.name, spec.series[j].name),
                None => s.name.clone(),
            };
            (s.sample(i), name)
        })
        .collect()
}

/// The colour of line `i` of `count` in a chart with a gradient.
fn shade(i: usize, count: usize) -> RGBColor {
    #[expect(clippy::cast_precision_loss, reason = "a few thousand lines at most")]
    let level = if count > 1 { i as f64 / (count - 1) as f64 } else { 0.5 };
    viridis(level)
}

pub(crate) fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, spec: &LineChart) -> Result<(), PlotError> {
    let count = spec.series.len();
    let entries = legend_entries(spec);
    let (width, _) = root.dim_in_pixel();
    let labels: Vec<&str> = entries.iter().map(|e| e.1.as_str()).collect();
    let legend = if spec.gradient.is_some() {
        GRADIENT_WIDTH.min(width / 4)
    } else if entries.is_empty() {
        0
    } else {
        legend_width(root, &labels)?.min(width * 2 / 5)
    };
    let (plot_area, legend_area) = root.split_horizontally(width - legend);

    let xs = spec.series.iter().flat_map(|s| s.points.iter().map(|p| p.0)).chain(spec.markers.iter().map(|m| m.x));
    let x_range = axis_range(xs, 0.0);
    let y_values: Vec<f64> = spec
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1).chain(s.band.iter().flat_map(|&(lo, hi)| [lo, hi])))
        .collect();
    let (mut y_range, y_ticks) = value_axis(&y_values, spec.y_scale, 10);
    if spec.markers.iter().any(|m| m.x.is_finite() && !m.label.is_empty()) {
        // Headroom for the marker labels, which sit at the top of the plot.
        y_range.end += 0.08 * (y_range.end - y_range.start);
    }

    let mut chart = ChartBuilder::on(&plot_area)
        .caption(&spec.title, title_font(&plot_area, &spec.title))
        .margin(16)
        .x_label_area_size(64)
        .y_label_area_size(96)
        .build_cartesian_2d(ticked(&x_range, nice_ticks(&x_range, 12, spec.integer_x)), ticked(&y_range, y_ticks))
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

    // The bands first, under every line: one polygon per run of points
    // whose band ends are finite.
    for (i, s) in spec.series.iter().enumerate() {
        let color = s.color_of(i);
        let banded: Vec<(f64, f64, f64)> =
            s.points.iter().zip(&s.band).map(|(&(x, _), &(lo, hi))| (x, lo, hi)).collect();
        for run in banded.split(|(x, lo, hi)| !(x.is_finite() && lo.is_finite() && hi.is_finite())) {
            if run.len() < 2 {
                continue;
            }
            let outline: Vec<(f64, f64)> =
                run.iter().map(|&(x, lo, _)| (x, lo)).chain(run.iter().rev().map(|&(x, _, hi)| (x, hi))).collect();
            chart.draw_series(std::iter::once(Polygon::new(outline, color.mix(0.15).filled()))).map_err(draw_err)?;
        }
    }

    let (columns, rows) = chart.plotting_area().get_pixel_range();
    if spec.gradient.is_some() {
        for (i, s) in spec.series.iter().enumerate() {
            for run in finite_runs(&s.points) {
                let style = shade(i, count).stroke_width(1);
                if run.len() > 1 {
                    chart.draw_series(LineSeries::new(run.iter().copied(), style)).map_err(draw_err)?;
                } else {
                    draw_marker(root, Shape::Circle, chart.backend_coord(&run[0]), 2, shade(i, count))?;
                }
            }
        }
        return gradient_bar(&legend_area, spec.gradient.as_deref().unwrap_or_default(), count);
    }
    for (i, s) in spec.series.iter().enumerate() {
        let color = s.color_of(i);
        let style = color.stroke_width(LINE_WIDTH);
        for run in finite_runs(&s.points).filter(|run| run.len() > 1) {
            match s.dash_of(i).pattern() {
                Some((d, g)) => chart.draw_series(DashedLineSeries::new(run.iter().copied(), d, g, style)),
                None => chart.draw_series(LineSeries::new(run.iter().copied(), style)),
            }
            .map_err(draw_err)?;
        }
        // Markers on every few points (a point with no finite neighbour
        // always has one), staggered between series so they overlap less.
        let finite: Vec<(f64, f64)> =
            s.points.iter().copied().filter(|(x, y)| x.is_finite() && y.is_finite()).collect();
        let every = finite.len().div_ceil(MARKERS_PER_SERIES).max(1);
        let isolated = finite_runs(&s.points).filter(|run| run.len() == 1).map(|run| run[0]);
        let spread = finite.iter().copied().skip(i % every).step_by(every);
        for point in spread.chain(isolated) {
            let at = chart.backend_coord(&point);
            if columns.contains(&at.0) && rows.contains(&at.1) {
                draw_marker(root, shape_of(i), at, MARKER_RADIUS, color)?;
            }
        }
    }

    column_legend(&legend_area, 70, &entries)
}

/// Width of the colour bar of a chart with a gradient, pixels.
const GRADIENT_WIDTH: u32 = 120;

/// The colour bar of a chart whose `count` lines are coloured by position:
/// viridis from line 1 at the bottom to line `count` at the top, the
/// caption above, ticks at both ends.
fn gradient_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    caption: &str,
    count: usize,
) -> Result<(), PlotError> {
    let (_, h) = area.dim_in_pixel();
    let h = i32::try_from(h).unwrap_or(0);
    let (left, right, top, bottom) = (16, 40, 64, h - 90);
    if bottom - top < 20 {
        return Ok(());
    }
    area.draw(&Text::new(caption.to_string(), (left, top - 30), font(LEGEND_SIZE))).map_err(draw_err)?;
    let span = f64::from(bottom - top);
    for y in top..bottom {
        let level = f64::from(bottom - y) / span;
        // Each strip overlaps the next by a unit, so that no seam shows where a PDF viewer antialiases.
        area.draw(&Rectangle::new([(left, y), (right, (y + 2).min(bottom))], viridis(level).filled()))
            .map_err(draw_err)?;
    }
    area.draw(&Rectangle::new([(left, top), (right, bottom)], BLACK.stroke_width(1))).map_err(draw_err)?;
    let tick = font(LEGEND_SIZE).pos(Pos::new(HPos::Left, VPos::Center));
    for (text, y) in [(count.max(1).to_string(), top), ("1".to_string(), bottom)] {
        area.draw(&PathElement::new(vec![(right, y), (right + 6, y)], BLACK.stroke_width(1))).map_err(draw_err)?;
        area.draw(&Text::new(text, (right + 10, y), tick.clone())).map_err(draw_err)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// (colour, marker, dash) of every series of `series`, by position.
    fn looks(series: &[Series]) -> Vec<(RGBColor, Shape, Dash)> {
        series.iter().enumerate().map(|(i, s)| (s.color_of(i), shape_of(i), s.dash_of(i))).collect()
    }

    fn differ_in_two(looks: &[(RGBColor, Shape, Dash)]) {
        for (i, a) in looks.iter().enumerate() {
            for (j, b) in looks.iter().enumerate().skip(i + 1) {
                let same = usize::from(a.0 == b.0) + usize::from(a.1 == b.1) + usize::from(a.2 == b.2);
                assert!(same <= 1, "series {i} and {j} share {same} of colour, marker, dash: {a:?} {b:?}");
            }
        }
    }

    #[test]
    fn a_series_drawn_over_another_is_named_in_its_legend_entry() {
        let up = vec![(0.0, 1.0), (1.0, 2.0), (2.0, 3.0)];
        let almost = vec![(0.0, 1.0), (1.0, 2.0 + 1e-12), (2.0, 3.0)];
        let other = vec![(0.0, 1.0), (1.0, 2.5), (2.0, 3.0)];
        let series = vec![
            Series::new("a", up.clone()),
            Series::new("b", other),
            Series::new("c", almost),
            Series::new("d", up[..2].to_vec()),
            Series::new("e", up),
        ];
        assert_eq!(coinciding(&series), [None, None, Some(0), None, Some(0)]);
        let chart = crate::line_chart(&LineChart { title: "t".into(), series, ..LineChart::default() });
        let svg = chart.svg().unwrap();
        assert!(svg.contains("c (= a, drawn over it)") && svg.contains("e (= a, drawn over it)"), "{svg}");
        assert!(!svg.contains("b (="), "b differs");
    }

    #[test]
    fn any_two_series_differ_in_two_of_colour_marker_and_dash() {
        let plain: Vec<Series> = (0..18).map(|i| Series::new(format!("s{i}"), Vec::new())).collect();
        differ_in_two(&looks(&plain));
        // Families sharing colours, one dashed (the paper's path and complete
        // graph curves per horizon).
        let families: Vec<Series> = (0..2)
            .flat_map(|f| {
                (0..3).map(move |h| {
                    let s = Series::new(format!("{f} {h}"), Vec::new()).with_color(h);
                    if f == 1 { s.dashed() } else { s }
                })
            })
            .collect();
        differ_in_two(&looks(&families));
    }
}
