//! What every chart shares: fonts, colours, number formatting, axis ranges
//! that survive any input, a tick axis with chosen key points, and a legend
//! drawn beside (never over) the data.

use std::ops::Range;

use plotters::coord::Shift;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::PlotError;
use crate::labels::Scale;

/// The one font family registered (the embedded DejaVu Sans).
pub(crate) const FAMILY: &str = "sans-serif";
/// Font sizes in pixels.
pub(crate) const TITLE_SIZE: f64 = 28.0;
pub(crate) const AXIS_DESC_SIZE: f64 = 22.0;
pub(crate) const TICK_SIZE: f64 = 17.0;
pub(crate) const LEGEND_SIZE: f64 = 18.0;

/// Line colours of series, in order (Tableau 10: distinct on white, and
/// distinguishable by most colour-blind readers).
pub(crate) const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Dash length and gap in pixels.
pub(crate) const DASH: u32 = 10;
pub(crate) const GAP: u32 = 6;

/// Radius of a point marker, in pixels.
pub(crate) const MARKER_RADIUS: i32 = 5;

pub(crate) fn font(size: f64) -> TextStyle<'static> {
    TextStyle::from((FAMILY, size).into_font()).color(&BLACK)
}

/// The font of a chart's title `text` over `area`: [`TITLE_SIZE`], or
/// smaller (down to [`MIN_TITLE_SIZE`]) so that a long title fits the
/// area's width rather than running off its left edge.
pub(crate) fn title_font<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, text: &str) -> TextStyle<'static> {
    let room = f64::from(area.dim_in_pixel().0) - 40.0;
    let mut size = TITLE_SIZE;
    while size > MIN_TITLE_SIZE {
        // As typeset: Greek letters and scripts in place of their ASCII names.
        let set = crate::typeset::flat(text);
        let wide = area.estimate_text_size(&set, &font(size)).map_or(0.0, |(w, _)| f64::from(w));
        if wide <= room {
            break;
        }
        size = (size * 0.92).max(MIN_TITLE_SIZE);
    }
    font(size)
}

/// The smallest font size [`title_font`] shrinks a title to.
pub(crate) const MIN_TITLE_SIZE: f64 = 16.0;

/// Turns any drawing error into a [`PlotError`].
pub(crate) fn draw_err<E: std::fmt::Display>(e: E) -> PlotError {
    PlotError::Draw(e.to_string())
}

/// A number for a tick label or a cell: at most 4 significant digits, no
/// trailing zeros, no negative zero, exponent notation only when very large
/// or very small.
pub(crate) fn format_number(v: f64) -> String {
    if !v.is_finite() {
        return String::new();
    }
    let v = v + 0.0;
    let a = v.abs();
    if a != 0.0 && !(1e-4..1e6).contains(&a) {
        let s = format!("{v:.3e}");
        return match s.split_once('e') {
            Some((mantissa, exp)) => format!("{}e{exp}", trim_zeros(mantissa)),
            None => s,
        };
    }
    // Enough decimals for 4 significant digits of this magnitude.
    #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "in 0..=7 for a in [1e-4, 1e6)")]
    let decimals = if a == 0.0 { 0 } else { (3.0 - a.log10().floor()).clamp(0.0, 8.0) as usize };
    let s = trim_zeros(&format!("{v:.decimals$}")).to_string();
    if s == "-0" { "0".to_string() } else { s }
}

/// The name of position `v` of a category axis, whose categories sit at
/// 0, 1, 2, ...: `names[v]` when `v` is one of those, else nothing.
pub(crate) fn name_at(names: &[String], v: f64) -> String {
    let i = v.round();
    if !v.is_finite() || (v - i).abs() > 1e-6 || i < 0.0 {
        return String::new();
    }
    #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "a whole number >= 0")]
    let index = i as usize;
    names.get(index).cloned().unwrap_or_default()
}

fn trim_zeros(s: &str) -> &str {
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.') } else { s }
}

/// The largest finite magnitude an axis end may have: beyond it the span
/// of an axis could overflow to infinity.
const AXIS_LIMIT: f64 = f64::MAX / 4.0;

/// An axis range covering the finite values of `values` with a margin of
/// `pad` times the span; never empty, never infinite, never NaN.
pub(crate) fn axis_range(values: impl IntoIterator<Item = f64>, pad: f64) -> Range<f64> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.into_iter().filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if lo > hi {
        return 0.0..1.0;
    }
    lo = lo.clamp(-AXIS_LIMIT, AXIS_LIMIT);
    hi = hi.clamp(-AXIS_LIMIT, AXIS_LIMIT);
    let span = hi - lo;
    if span <= f64::EPSILON * lo.abs().max(hi.abs()) {
        // A constant: +-10 % of its value, or -1..1 around 0.
        let half = if lo == 0.0 { 1.0 } else { (lo.abs() * 0.1).max(f64::MIN_POSITIVE) };
        return (lo - half).max(-AXIS_LIMIT * 2.0)..(hi + half).min(AXIS_LIMIT * 2.0);
    }
    (lo - pad * span)..(hi + pad * span)
}

/// Margin of a fraction axis beyond 0 and 1, so that points on 0 or 1 are
/// not cut by the frame.
const FRACTION_MARGIN: f64 = 0.03;

/// The range of a value axis of kind `scale` over `values` (see [`Scale`]),
/// with its ticks, fewer than `max_ticks`.
pub(crate) fn value_axis(values: &[f64], scale: Scale, max_ticks: usize) -> (Range<f64>, Vec<f64>) {
    let finite = || values.iter().copied().filter(|v| v.is_finite());
    let (lo, hi) = finite().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    match scale {
        Scale::Fraction if lo >= 0.0 && hi <= 1.0 || lo > hi => {
            let ticks = nice_ticks(&(0.0..1.0), max_ticks, false);
            (-FRACTION_MARGIN..1.0 + FRACTION_MARGIN, ticks)
        }
        Scale::Count if lo <= hi && lo.abs().max(hi.abs()) < 1e15 => {
            // From 0 when the data then fill at least a quarter of the axis.
            let start = if lo >= 0.0 && (lo <= 0.75 * hi || lo >= hi) {
                0.0
            } else {
                // A round number at or below the data.
                let step = nice_step(hi - lo, max_ticks, true);
                (lo / step).floor() * step
            };
            let end = if hi > start { hi + 0.05 * (hi - start) } else { start + 1.0 };
            let range = start..end;
            let ticks = nice_ticks(&range, max_ticks, true);
            (range, ticks)
        }
        _ => {
            let range = axis_range(finite(), 0.05);
            let ticks = nice_ticks(&range, max_ticks, false);
            (range, ticks)
        }
    }
}

/// The tick step [`nice_ticks`] takes over a span: 1, 2 or 5 times a power
/// of ten, so that fewer than `max` ticks fit; at least 1 when `integer`.
fn nice_step(span: f64, max: usize, integer: bool) -> f64 {
    #[expect(clippy::cast_precision_loss, reason = "a small count")]
    let max = max.max(2) as f64;
    if !(span.is_finite() && span > 0.0) {
        return 1.0;
    }
    let mut step = 10_f64.powf((span / max).log10().floor());
    if integer {
        step = step.max(1.0);
    }
    for m in [1.0, 2.0, 5.0, 10.0, 20.0] {
        if span / (step * m) < max {
            step *= m;
            break;
        }
    }
    step
}

/// "Nice" tick positions over `range`: multiples of 1, 2 or 5 times a
/// power of ten, fewer than `max` of them; only integers when `integer`.
pub(crate) fn nice_ticks(range: &Range<f64>, max: usize, integer: bool) -> Vec<f64> {
    let span = range.end - range.start;
    if !(span.is_finite() && span > 0.0) {
        return Vec::new();
    }
    let step = nice_step(span, max, integer);
    let first = (range.start / step).ceil() * step;
    let last = range.end + step * 1e-9;
    (0..1000).map(|i| first + f64::from(i) * step).take_while(|&t| t <= last).collect()
}

/// Every `ceil(len / max)`-th of `ticks`, so that at most `max` remain.
pub(crate) fn thin(ticks: &[f64], max: usize) -> Vec<f64> {
    let every = ticks.len().div_ceil(max.max(1)).max(1);
    ticks.iter().copied().step_by(every).collect()
}

/// A linear f64 axis with given key points (ticks) and no light grid
/// lines. plotters' own `WithKeyPoints` would do, but it loses the f64
/// formatter that `configure_mesh` needs.
#[derive(Clone, Debug)]
pub(crate) struct TickAxis {
    range: Range<f64>,
    ticks: Vec<f64>,
}

/// `range` with ticks at `ticks`.
pub(crate) fn ticked(range: &Range<f64>, ticks: Vec<f64>) -> TickAxis {
    TickAxis { range: range.clone(), ticks }
}

impl Ranged for TickAxis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let span = self.range.end - self.range.start;
        let t = if span > 0.0 { (value - self.range.start) / span } else { 0.5 };
        let pixels = f64::from(limit.1) - f64::from(limit.0);
        // `as` saturates (and sends NaN to 0): far-away values land off the
        // plot instead of panicking.
        #[expect(clippy::cast_possible_truncation, reason = "pixel coordinates; saturation is the intent")]
        let p = (f64::from(limit.0) + t * pixels).round() as i32;
        p
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() { Vec::new() } else { self.ticks.clone() }
    }

    fn range(&self) -> Range<f64> {
        self.range.clone()
    }
}

/// How a line is stroked.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Dash {
    Solid,
    Dashed,
    Dotted,
}

impl Dash {
    /// The dash patterns series take in turn.
    pub(crate) const ALL: [Dash; 3] = [Dash::Solid, Dash::Dashed, Dash::Dotted];

    /// (dash, gap) in pixels; `None` for a solid line.
    pub(crate) fn pattern(self) -> Option<(u32, u32)> {
        match self {
            Dash::Solid => None,
            Dash::Dashed => Some((DASH, GAP)),
            Dash::Dotted => Some((DOT, DOT_GAP)),
        }
    }
}

/// Dot length and gap of a dotted line, in pixels.
pub(crate) const DOT: u32 = 2;
pub(crate) const DOT_GAP: u32 = 5;

/// The shape of a point marker.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Shape {
    Circle,
    Square,
    TriangleUp,
    Diamond,
    TriangleDown,
    Cross,
}

impl Shape {
    /// The shapes series take in turn.
    pub(crate) const ALL: [Shape; 6] =
        [Shape::Circle, Shape::Square, Shape::TriangleUp, Shape::Diamond, Shape::TriangleDown, Shape::Cross];
}

/// Draws a marker of `shape` centred on pixel `(x, y)` of `area`, `r`
/// pixels from centre to edge: filled shapes, or a cross of two strokes.
pub(crate) fn draw_marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    shape: Shape,
    (x, y): (i32, i32),
    r: i32,
    color: RGBColor,
) -> Result<(), PlotError> {
    let fill = color.filled();
    match shape {
        Shape::Circle => area.draw(&Circle::new((x, y), r, fill)),
        Shape::Square => area.draw(&Rectangle::new([(x - r + 1, y - r + 1), (x + r - 1, y + r - 1)], fill)),
        Shape::TriangleUp => area.draw(&Polygon::new(vec![(x, y - r), (x + r, y + r - 1), (x - r, y + r - 1)], fill)),
        Shape::TriangleDown => area.draw(&Polygon::new(vec![(x, y + r), (x + r, y - r + 1), (x - r, y - r + 1)], fill)),
        Shape::Diamond => area.draw(&Polygon::new(vec![(x, y - r), (x + r, y), (x, y + r), (x - r, y)], fill)),
        Shape::Cross => {
            let stroke = color.stroke_width(2);
            area.draw(&PathElement::new(vec![(x - r, y - r), (x + r, y + r)], stroke))
                .and_then(|()| area.draw(&PathElement::new(vec![(x - r, y + r), (x + r, y - r)], stroke)))
        }
    }
    .map_err(draw_err)
}

/// Draws the polyline `points` (pixels of `area`) in `color`, `width`
/// pixels wide, with dash pattern `dash`.
pub(crate) fn draw_path<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    points: Vec<(i32, i32)>,
    color: RGBColor,
    width: u32,
    dash: Dash,
) -> Result<(), PlotError> {
    let style = color.stroke_width(width);
    match dash.pattern() {
        None => area.draw(&PathElement::new(points, style)),
        Some((d, g)) => area.draw(&DashedPathElement::new(points, d, g, style)),
    }
    .map_err(draw_err)
}

/// How a legend entry's sample is drawn.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Sample {
    /// A line with a dash pattern and, optionally, a marker in its middle.
    Line { color: RGBColor, width: u32, dash: Dash, marker: Option<Shape> },
    /// Two thin parallel lines.
    Double(RGBColor, u32),
    /// No line, a cross in the middle of the gap.
    Cross(RGBColor),
    /// A filled box with a black marker on it, as a bar chart's bars.
    Bar { color: RGBColor, marker: Shape },
    /// Two agents joined by an edge on a tinted halo, as a network chart
    /// draws a link cluster.
    Halo(RGBColor),
}

/// Pixels between the two strokes of a [`Sample::Double`] line, centre to
/// centre.
pub(crate) const DOUBLE_SPACING: i32 = 6;

/// Width of a legend entry's line sample, in pixels.
const SAMPLE_WIDTH: i32 = 44;

/// Width in pixels a column legend of these labels needs.
pub(crate) fn legend_width<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    labels: &[&str],
) -> Result<u32, PlotError> {
    let style = font(LEGEND_SIZE);
    let mut widest = 0;
    for l in labels {
        widest = widest.max(area.estimate_text_size(l, &style).map_err(draw_err)?.0);
    }
    Ok(widest + SAMPLE_WIDTH.unsigned_abs() + 40)
}

/// Draws one legend entry with its sample starting at `(x, y)` (the
/// vertical centre of the entry).
pub(crate) fn legend_entry<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (x, y): (i32, i32),
    sample: Sample,
    label: &str,
    size: f64,
) -> Result<(), PlotError> {
    let ends = vec![(x, y), (x + SAMPLE_WIDTH, y)];
    let middle = (x + SAMPLE_WIDTH / 2, y);
    match sample {
        Sample::Line { color, width, dash, marker } => {
            draw_path(area, ends, color, width, dash)?;
            if let Some(shape) = marker {
                draw_marker(area, shape, middle, MARKER_RADIUS, color)?;
            }
        }
        Sample::Double(color, width) => {
            let half = DOUBLE_SPACING / 2;
            draw_path(area, vec![(x, y - half), (x + SAMPLE_WIDTH, y - half)], color, width, Dash::Solid)?;
            draw_path(area, vec![(x, y + half), (x + SAMPLE_WIDTH, y + half)], color, width, Dash::Solid)?;
        }
        Sample::Cross(color) => draw_marker(area, Shape::Cross, middle, MARKER_RADIUS + 1, color)?,
        Sample::Bar { color, marker } => {
            let corners = [(x + 8, y - 9), (x + SAMPLE_WIDTH - 8, y + 9)];
            area.draw(&Rectangle::new(corners, color.filled())).map_err(draw_err)?;
            area.draw(&Rectangle::new(corners, BLACK.stroke_width(1))).map_err(draw_err)?;
            draw_marker(area, marker, middle, MARKER_RADIUS, BLACK)?;
        }
        Sample::Halo(tint) => {
            let (a, b) = ((x + 9, y), (x + SAMPLE_WIDTH - 9, y));
            area.draw(&Rectangle::new([(a.0, y - 6), (b.0, y + 6)], tint.filled())).map_err(draw_err)?;
            draw_path(area, vec![a, b], BLACK, 2, Dash::Solid)?;
            for end in [a, b] {
                area.draw(&Circle::new(end, 9, tint.filled())).map_err(draw_err)?;
                area.draw(&Circle::new(end, 5, WHITE.filled())).map_err(draw_err)?;
                area.draw(&Circle::new(end, 5, BLACK.stroke_width(1))).map_err(draw_err)?;
            }
            draw_path(area, vec![(a.0 + 5, y), (b.0 - 5, y)], BLACK, 2, Dash::Solid)?;
        }
    }
    let style = font(size).pos(Pos::new(HPos::Left, VPos::Center));
    area.draw(&Text::new(label.to_string(), (x + SAMPLE_WIDTH + 10, y), style)).map_err(draw_err)
}

/// A legend in one column, entries spaced to fit `area`'s height.
pub(crate) fn column_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    top: i32,
    entries: &[(Sample, String)],
) -> Result<(), PlotError> {
    if entries.is_empty() {
        return Ok(());
    }
    let height = i32::try_from(area.dim_in_pixel().1).unwrap_or(i32::MAX);
    let count = i32::try_from(entries.len()).unwrap_or(i32::MAX);
    let pitch = ((height - top - 10) / count).clamp(1, 28);
    let size = (f64::from(pitch) * 0.75).min(LEGEND_SIZE);
    for (i, (sample, label)) in entries.iter().enumerate() {
        let i = i32::try_from(i).unwrap_or(i32::MAX);
        legend_entry(area, (10, top + pitch / 2 + i * pitch), *sample, label, size)?;
    }
    Ok(())
}

/// The grid of a legend in rows with labels of `size`: (column width,
/// columns), every column as wide as the widest entry.
fn legend_grid<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    left: i32,
    labels: &[&str],
    size: f64,
) -> Result<(i32, usize), PlotError> {
    let width = i32::try_from(area.dim_in_pixel().0).unwrap_or(i32::MAX);
    let style = font(size);
    let mut widest = 0;
    for l in labels {
        widest = widest.max(i32::try_from(area.estimate_text_size(l, &style).map_err(draw_err)?.0).unwrap_or(0));
    }
    let column = SAMPLE_WIDTH + 10 + widest + 36;
    let columns = usize::try_from((width - left) / column.max(1)).unwrap_or(1).max(1);
    Ok((column, columns))
}

/// Pixels from one row of a legend to the next, for labels of `size`
/// (28 for [`LEGEND_SIZE`]).
fn row_pitch(size: f64) -> i32 {
    #[expect(clippy::cast_possible_truncation, reason = "a font size of a few dozen pixels")]
    let pitch = (size * 1.55).round() as i32;
    pitch.max(1)
}

/// A legend in rows across `area`, starting `left` pixels in, as many
/// aligned columns as fit.
pub(crate) fn row_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    left: i32,
    entries: &[(Sample, String)],
) -> Result<(), PlotError> {
    row_legend_sized(area, left, entries, LEGEND_SIZE)
}

/// [`row_legend`] with labels of `size` pixels.
pub(crate) fn row_legend_sized<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    left: i32,
    entries: &[(Sample, String)],
    size: f64,
) -> Result<(), PlotError> {
    let labels: Vec<&str> = entries.iter().map(|e| e.1.as_str()).collect();
    let (column, columns) = legend_grid(area, left, &labels, size)?;
    let pitch = row_pitch(size);
    for (n, (sample, label)) in entries.iter().enumerate() {
        let (row, col) = (i32::try_from(n / columns).unwrap_or(0), i32::try_from(n % columns).unwrap_or(0));
        legend_entry(area, (left + col * column, pitch / 2 + row * pitch), *sample, label, size)?;
    }
    Ok(())
}

/// Height in pixels [`row_legend`] needs for these labels.
pub(crate) fn row_legend_height<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    left: i32,
    labels: &[&str],
) -> Result<u32, PlotError> {
    row_legend_height_sized(area, left, labels, LEGEND_SIZE)
}

/// Height in pixels [`row_legend_sized`] needs for these labels at `size`.
pub(crate) fn row_legend_height_sized<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    left: i32,
    labels: &[&str],
    size: f64,
) -> Result<u32, PlotError> {
    let (_, columns) = legend_grid(area, left, labels, size)?;
    let rows = u32::try_from(labels.len().div_ceil(columns)).unwrap_or(u32::MAX);
    Ok(rows.saturating_mul(row_pitch(size).unsigned_abs()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_and_plain() {
        assert_eq!(format_number(0.0), "0");
        assert_eq!(format_number(-0.0), "0");
        assert_eq!(format_number(2.5), "2.5");
        assert_eq!(format_number(20.0), "20");
        assert_eq!(format_number(0.123_456), "0.1235");
        assert_eq!(format_number(-1.0), "-1");
        assert_eq!(format_number(1234.5678), "1235");
        assert_eq!(format_number(1e300), "1e300");
        assert_eq!(format_number(f64::NAN), "");
    }

    #[test]
    fn category_ticks_name_their_position_only() {
        let names = vec!["paper".to_string(), "save".to_string()];
        assert_eq!(name_at(&names, 0.0), "paper");
        assert_eq!(name_at(&names, 1.000_000_1), "save");
        for v in [0.5, 2.0, -1.0, f64::NAN, f64::INFINITY, 1e300] {
            assert_eq!(name_at(&names, v), "", "{v}");
        }
    }

    #[test]
    fn ranges_are_never_empty_or_infinite() {
        for vals in [vec![], vec![f64::NAN], vec![3.0], vec![1e300, -1e300], vec![f64::MAX, f64::MIN], vec![0.0, 1.0]] {
            let r = axis_range(vals, 0.05);
            assert!(r.start.is_finite() && r.end.is_finite() && r.start < r.end, "{r:?}");
            assert!((r.end - r.start).is_finite());
        }
    }

    #[test]
    #[expect(clippy::float_cmp, reason = "axis ends chosen to be round")]
    fn value_axes_fit_their_kind() {
        // A fraction, constant or not, is drawn on 0..1 with ticks inside.
        for data in [vec![1.0, 1.0], vec![0.2, 0.4], vec![0.0]] {
            let (r, ticks) = value_axis(&data, Scale::Fraction, 10);
            assert!(r.start < 0.0 && r.start > -0.1 && r.end > 1.0 && r.end < 1.1, "{r:?}");
            assert_eq!((ticks[0], ticks[ticks.len() - 1]), (0.0, 1.0));
        }
        // Out of [0, 1] it is no fraction: the data decide.
        assert!(value_axis(&[0.5, 3.0], Scale::Fraction, 10).0.end > 3.0);
        // A constant gets a small range around its value, not +-0.5.
        let (r, _) = value_axis(&[1.0, 1.0], Scale::Auto, 10);
        assert!(r.start >= 0.85 && r.end <= 1.15 && r.start < 1.0 && r.end > 1.0, "{r:?}");
        // Counts start at 0, or at a round number below data far from 0.
        let (r, ticks) = value_axis(&[3.0, 4.0, 5.0], Scale::Count, 10);
        assert_eq!(r.start, 0.0);
        assert!(r.end >= 5.0 && ticks.iter().all(|t| t.fract() == 0.0), "{r:?} {ticks:?}");
        let (r, _) = value_axis(&[1040.0, 1080.0], Scale::Count, 10);
        assert!(r.start <= 1040.0 && r.start >= 1000.0 && r.start % 10.0 == 0.0, "{r:?}");
        assert_eq!(value_axis(&[4.0, 4.0], Scale::Count, 10).0.start, 0.0);
        assert_eq!(value_axis(&[0.0, 0.0], Scale::Count, 10).0, 0.0..1.0);
        for scale in [Scale::Auto, Scale::Fraction, Scale::Count] {
            for data in [vec![], vec![f64::NAN], vec![-f64::MAX, f64::MAX], vec![-5.0, -2.0]] {
                let (r, _) = value_axis(&data, scale, 10);
                assert!(r.start.is_finite() && r.end.is_finite() && r.start < r.end, "{scale:?} {data:?} {r:?}");
            }
        }
    }

    #[test]
    fn ticks_are_few_and_nice() {
        assert_eq!(nice_ticks(&(0.0..4.0), 10, true), vec![0.0, 1.0, 2.0, 3.0, 4.0]);
        assert_eq!(nice_ticks(&(0.0..1.0), 10, true), vec![0.0, 1.0]);
        assert_eq!(nice_ticks(&(0.0..20.0), 12, true).len(), 11);
        assert_eq!(nice_ticks(&(0.0..1.0), 8, false).len(), 6);
        assert!(nice_ticks(&(0.0..1e9), 10, false).len() <= 10);
        assert!(nice_ticks(&(-1e300..1e300), 10, false).len() <= 10);
        assert!(nice_ticks(&(0.0..0.0), 10, false).is_empty());
        assert_eq!(thin(&[1.0, 2.0, 3.0, 4.0, 5.0], 2), vec![1.0, 4.0]);
        assert!(thin(&[], 3).is_empty());
    }
}
