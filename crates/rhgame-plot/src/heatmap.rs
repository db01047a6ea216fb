//! Heatmaps: a value for every cell of a grid over two axes (a parameter
//! sweep, say), numeric or of named categories, the value written in its
//! cell, a colour scale
//! beside the plot and optional overlay lines in data coordinates (a
//! theoretical boundary such as rho_A / beta_strong = |E|), listed in a
//! legend below the plot.

use std::ops::Range;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::color::{MISSING, text_color, viridis};
use crate::error::PlotError;
use crate::labels::Scale;
use crate::style::{
    AXIS_DESC_SIZE, Dash, LEGEND_SIZE, Sample, TICK_SIZE, axis_range, draw_err, font, format_number, name_at,
    nice_ticks, row_legend, row_legend_height, ticked, title_font,
};

/// A heatmap: what [`crate::heatmap`] draws.
///
/// Cell (i, j) is centred on (`x[i]`, `y[j]`) and reaches halfway to its
/// neighbours, so uneven grids draw correctly; its value is `values[j][i]`
/// (one row of `values` per y, bottom row first). A NaN value leaves its
/// cell grey and blank.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Heatmap {
    /// The title above the plot.
    pub title: String,
    /// The label of the x axis.
    pub x_label: String,
    /// The label of the y axis.
    pub y_label: String,
    /// Column centres, strictly increasing.
    pub x: Vec<f64>,
    /// Row centres, strictly increasing.
    pub y: Vec<f64>,
    /// `values[j][i]` is the value at (`x[i]`, `y[j]`).
    pub values: Vec<Vec<f64>>,
    /// The caption of the colour scale.
    pub value_label: String,
    /// The kind of the values: a [`Scale::Count`] scale has whole-number
    /// ticks only.
    pub value_scale: Scale,
    /// Lines drawn over the cells.
    pub overlays: Vec<Overlay>,
}

/// A labelled polyline over a [`Heatmap`], in its data coordinates
/// (clipped to the grid).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Overlay {
    /// The legend entry.
    pub label: String,
    /// The points, joined in order; a non-finite coordinate breaks the line.
    pub points: Vec<(f64, f64)>,
}

impl Overlay {
    /// An overlay line labelled `label` through `points`.
    #[must_use]
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Overlay { label: label.into(), points }
    }
}

/// Colours of overlay lines, in order: visible on viridis and on white.
const OVERLAY_COLORS: [RGBColor; 4] =
    [RGBColor(230, 0, 0), RGBColor(255, 0, 255), RGBColor(0, 0, 0), RGBColor(255, 140, 0)];

/// Line width of overlays, in pixels.
const OVERLAY_WIDTH: u32 = 3;

/// The boundaries of cells centred on strictly increasing `centres`.
fn cell_edges(centres: &[f64]) -> Vec<f64> {
    match centres {
        [] => Vec::new(),
        [c] => {
            let half = (c.abs() * 0.1).max(0.5);
            vec![c - half, c + half]
        }
        _ => {
            let n = centres.len();
            let mut edges = Vec::with_capacity(n + 1);
            edges.push(centres[0] - (centres[1] / 2.0 - centres[0] / 2.0));
            edges.extend(centres.windows(2).map(|w| w[0] / 2.0 + w[1] / 2.0));
            edges.push(centres[n - 1] + (centres[n - 1] / 2.0 - centres[n - 2] / 2.0));
            edges
        }
    }
}

fn check_axis(name: &str, values: &[f64]) -> Result<(), PlotError> {
    if let Some(bad) = values.iter().find(|v| !v.is_finite()) {
        return Err(PlotError::Data(format!("heatmap {name} value {bad} is not finite")));
    }
    if let Some([before, after]) = values.windows(2).find(|w| w[0] >= w[1]) {
        return Err(PlotError::Data(format!(
            "heatmap {name} values must be strictly increasing, but {before} is followed by {after}"
        )));
    }
    Ok(())
}

fn check(spec: &Heatmap) -> Result<(), PlotError> {
    check_axis("x", &spec.x)?;
    check_axis("y", &spec.y)?;
    if spec.values.len() != spec.y.len() {
        return Err(PlotError::Data(format!(
            "heatmap has {} rows of values for {} y values",
            spec.values.len(),
            spec.y.len()
        )));
    }
    if let Some((j, row)) = spec.values.iter().enumerate().find(|(_, r)| r.len() != spec.x.len()) {
        return Err(PlotError::Data(format!("heatmap row {j} has {} values for {} x values", row.len(), spec.x.len())));
    }
    Ok(())
}

/// The range an axis covers: its cells, or a unit range when it has none.
fn grid_range(edges: &[f64]) -> Range<f64> {
    match (edges.first(), edges.last()) {
        (Some(&a), Some(&b)) if a < b => a..b,
        _ => 0.0..1.0,
    }
}

/// Clips segment `a`-`b` to the rectangle `x` by `y` (Liang-Barsky).
#[expect(clippy::many_single_char_names, reason = "the algorithm's own notation")]
fn clip(a: (f64, f64), b: (f64, f64), x: &Range<f64>, y: &Range<f64>) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    if !(dx.is_finite() && dy.is_finite()) {
        return None;
    }
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for (p, q) in [(-dx, a.0 - x.start), (dx, x.end - a.0), (-dy, a.1 - y.start), (dy, y.end - a.1)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    (t0 <= t1).then_some(((a.0 + t0 * dx, a.1 + t0 * dy), (a.0 + t1 * dx, a.1 + t1 * dy)))
}

/// Width of the colour-scale column, in pixels.
const SCALE_WIDTH: u32 = 150;

/// The width of the y label area in pixels, unless category names need more.
const Y_LABEL_AREA: u32 = 96;

/// Names for the columns or rows of a heatmap whose axis is a list of
/// categories rather than numbers (empty: numbers).
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Categories {
    /// `x[i]` names the column centred on i.
    pub x: Vec<String>,
    /// `y[j]` names the row centred on j.
    pub y: Vec<String>,
}

fn check_categories(name: &str, names: &[String], centres: &[f64]) -> Result<(), PlotError> {
    #[expect(clippy::cast_precision_loss, clippy::float_cmp, reason = "small whole numbers, exactly")]
    let at_positions = centres.len() == names.len() && centres.iter().enumerate().all(|(i, &c)| c == i as f64);
    if names.is_empty() || at_positions {
        Ok(())
    } else {
        Err(PlotError::Data(format!(
            "heatmap has {} {name} categories; its {name} values must be 0, 1, ..., {}",
            names.len(),
            names.len().saturating_sub(1)
        )))
    }
}

pub(crate) fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    spec: &Heatmap,
    categories: &Categories,
) -> Result<(), PlotError> {
    check(spec)?;
    check_categories("x", &categories.x, &spec.x)?;
    check_categories("y", &categories.y, &spec.y)?;
    let (xe, ye) = (cell_edges(&spec.x), cell_edges(&spec.y));
    let (x_range, y_range) = (grid_range(&xe), grid_range(&ye));
    let v_range = axis_range(spec.values.iter().flatten().copied(), 0.0);
    let color_of = |v: f64| {
        if v.is_finite() { viridis((v - v_range.start) / (v_range.end - v_range.start)) } else { MISSING }
    };

    // Room for the longest row name beside the axis description.
    let mut y_area = Y_LABEL_AREA;
    for name in &categories.y {
        y_area = y_area.max(root.estimate_text_size(name, &font(TICK_SIZE)).map_err(draw_err)?.0 + 48);
    }
    let y_area = y_area.min(root.dim_in_pixel().0 / 3);
    // Pixels left of the plot: the margin and the y label area.
    let left = 16 + i32::try_from(y_area).unwrap_or(0);
    let labels: Vec<&str> = spec.overlays.iter().map(|o| o.label.as_str()).collect();
    let legend_h = if labels.is_empty() { 0 } else { row_legend_height(root, left, &labels)? + 16 };
    let (width, height) = root.dim_in_pixel();
    let (upper, legend_area) = root.split_vertically(height.saturating_sub(legend_h));
    let (plot_area, scale_area) = upper.split_horizontally(width.saturating_sub(SCALE_WIDTH));

    let max_x = usize::try_from(plot_area.dim_in_pixel().0 / 70).unwrap_or(1);
    let max_y = usize::try_from(plot_area.dim_in_pixel().1 / 30).unwrap_or(1);
    // Label every cell centre when they fit (always for categories), else
    // round values.
    let ticks = |centres: &[f64], range: &Range<f64>, max: usize, named: bool| {
        if !centres.is_empty() && (named || centres.len() <= max) {
            centres.to_vec()
        } else {
            nice_ticks(range, max, false)
        }
    };
    let x_ticks = ticks(&spec.x, &x_range, max_x, !categories.x.is_empty());
    let y_ticks = ticks(&spec.y, &y_range, max_y, !categories.y.is_empty());
    let tick_text = |names: &[String], v: f64| if names.is_empty() { format_number(v) } else { name_at(names, v) };
    let mut chart = ChartBuilder::on(&plot_area)
        .caption(&spec.title, title_font(&plot_area, &spec.title))
        .margin(16)
        .x_label_area_size(64)
        .y_label_area_size(y_area)
        .build_cartesian_2d(ticked(&x_range, x_ticks), ticked(&y_range, y_ticks))
        .map_err(draw_err)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(&spec.x_label)
        .y_desc(&spec.y_label)
        .axis_desc_style(font(AXIS_DESC_SIZE))
        .label_style(font(TICK_SIZE))
        .x_label_formatter(&|v| tick_text(&categories.x, *v))
        .y_label_formatter(&|v| tick_text(&categories.y, *v))
        .draw()
        .map_err(draw_err)?;

    for (j, row) in spec.values.iter().enumerate() {
        for (i, &v) in row.iter().enumerate() {
            let (x0, x1, y0, y1) = (xe[i], xe[i + 1], ye[j], ye[j + 1]);
            let fill = color_of(v);
            chart
                .draw_series(std::iter::once(Rectangle::new([(x0, y0), (x1, y1)], fill.filled())))
                .map_err(draw_err)?;
            let text = format_number(v);
            if text.is_empty() {
                continue;
            }
            let (p0, p1) = (chart.backend_coord(&(x0, y0)), chart.backend_coord(&(x1, y1)));
            let (w, h) = (f64::from((p1.0 - p0.0).abs()), f64::from((p1.1 - p0.1).abs()));
            #[expect(clippy::cast_precision_loss, reason = "a short label's length")]
            let letters = text.chars().count() as f64;
            let size = (h * 0.45).min(w * 0.9 / (letters * 0.62)).min(LEGEND_SIZE);
            if size < 8.0 {
                continue;
            }
            let ink = text_color(fill);
            let style = font(size).color(&ink).pos(Pos::new(HPos::Center, VPos::Center));
            let centre = (x0 / 2.0 + x1 / 2.0, y0 / 2.0 + y1 / 2.0);
            chart.draw_series(std::iter::once(Text::new(text, centre, style))).map_err(draw_err)?;
        }
    }

    let mut entries = Vec::new();
    for (n, o) in spec.overlays.iter().enumerate() {
        // Colour and dash pattern both differ between overlays.
        let color = OVERLAY_COLORS[n % OVERLAY_COLORS.len()];
        let dash = Dash::ALL[n % Dash::ALL.len()];
        let style = color.stroke_width(OVERLAY_WIDTH);
        for w in o.points.windows(2) {
            if let Some((a, b)) = clip(w[0], w[1], &x_range, &y_range) {
                match dash.pattern() {
                    Some((d, g)) => chart.draw_series(DashedLineSeries::new([a, b], d, g, style)),
                    None => chart.draw_series(LineSeries::new([a, b], style)),
                }
                .map_err(draw_err)?;
            }
        }
        entries.push((Sample::Line { color, width: OVERLAY_WIDTH, dash, marker: None }, o.label.clone()));
    }

    let (_, rows) = chart.plotting_area().get_pixel_range();
    draw_scale(&scale_area, spec, &v_range, rows)?;
    row_legend(&legend_area, left, &entries)
}

/// The colour scale: a bar from the smallest to the largest value as high
/// as the plot (`rows`, its pixel rows), its caption above and tick values
/// beside it. Drawn by hand rather than as a plotters axis, whose tick
/// marks before "3" read as "-3".
fn draw_scale<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    spec: &Heatmap,
    v_range: &Range<f64>,
    rows: Range<i32>,
) -> Result<(), PlotError> {
    // The bar fills x in [0, BAR] of the column; labels follow it.
    const BAR: f64 = 0.3;
    const STEPS: u32 = 128;
    let height = i32::try_from(area.dim_in_pixel().1).unwrap_or(i32::MAX);
    let caption = font(LEGEND_SIZE).pos(Pos::new(HPos::Left, VPos::Bottom));
    // The caption, wrapped to the column's width, its last line just above
    // the bar.
    let room = area.dim_in_pixel().0.saturating_sub(14);
    let mut lines: Vec<String> = Vec::new();
    for word in spec.value_label.split_whitespace() {
        let joined = lines.last().map(|l| format!("{l} {word}"));
        match joined {
            Some(j) if area.estimate_text_size(&j, &caption).map_err(draw_err)?.0 <= room => {
                *lines.last_mut().unwrap_or(&mut String::new()) = j;
            }
            _ => lines.push(word.to_string()),
        }
    }
    let pitch = i32::try_from(area.estimate_text_size("Ag", &caption).map_err(draw_err)?.1).unwrap_or(18) + 4;
    for (i, line) in lines.iter().rev().enumerate() {
        let y = rows.start - 8 - i32::try_from(i).unwrap_or(0) * pitch;
        area.draw(&Text::new(line.clone(), (10, y), caption.clone())).map_err(draw_err)?;
    }
    let mut bar = ChartBuilder::on(area)
        .margin_top(rows.start.max(0))
        .margin_bottom((height - rows.end).max(0))
        .margin_left(10)
        .margin_right(4)
        .build_cartesian_2d(0.0..1.0, v_range.clone())
        .map_err(draw_err)?;
    let span = v_range.end - v_range.start;
    bar.draw_series((0..STEPS).map(|s| {
        let (t0, t1) = (f64::from(s) / f64::from(STEPS), f64::from(s + 1) / f64::from(STEPS));
        // Each step overlaps the next by half a step, so that no seam shows where a viewer antialiases.
        let t2 = (t1 + 0.5 / f64::from(STEPS)).min(1.0);
        let (v0, v1) = (v_range.start + t0 * span, v_range.start + t2 * span);
        Rectangle::new([(0.0, v0), (BAR, v1)], viridis(t0 / 2.0 + t1 / 2.0).filled())
    }))
    .map_err(draw_err)?;
    bar.draw_series(std::iter::once(Rectangle::new([(0.0, v_range.start), (BAR, v_range.end)], BLACK.stroke_width(1))))
        .map_err(draw_err)?;
    let style = font(TICK_SIZE).pos(Pos::new(HPos::Left, VPos::Center));
    bar.draw_series(nice_ticks(v_range, 8, spec.value_scale == Scale::Count).into_iter().map(|v| {
        EmptyElement::at((BAR, v))
            + PathElement::new([(-6, 0), (0, 0)], BLACK.stroke_width(1))
            + Text::new(format_number(v), (8, 0), style.clone())
    }))
    .map_err(draw_err)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_reach_halfway_to_neighbours() {
        assert_eq!(cell_edges(&[1.0, 2.0, 4.0]), vec![0.5, 1.5, 3.0, 5.0]);
        assert_eq!(cell_edges(&[3.0]), vec![2.5, 3.5]);
        assert!(cell_edges(&[]).is_empty());
        let huge = cell_edges(&[-f64::MAX, f64::MAX]);
        assert!(huge.iter().all(|e| !e.is_nan()));
    }

    #[test]
    fn clipping() {
        let (x, y) = (0.0..1.0, 0.0..1.0);
        assert_eq!(clip((-1.0, 0.5), (2.0, 0.5), &x, &y), Some(((0.0, 0.5), (1.0, 0.5))));
        assert_eq!(clip((2.0, 2.0), (3.0, 3.0), &x, &y), None);
        assert_eq!(clip((0.2, 0.2), (0.4, 0.4), &x, &y), Some(((0.2, 0.2), (0.4, 0.4))));
        assert_eq!(clip((f64::NAN, 0.0), (0.5, 0.5), &x, &y), None);
    }
}
