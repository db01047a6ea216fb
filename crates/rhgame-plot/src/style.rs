//! What every chart shares: fonts, colours, number formatting, axis ranges
//! that survive any input, a tick axis with chosen key points, and a legend
//! drawn beside (never over) the data.

use std::ops::Range;

use plotters::coord::Shift;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::PlotError;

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

pub(crate) fn font(size: f64) -> TextStyle<'static> {
    TextStyle::from((FAMILY, size).into_font()).color(&BLACK)
}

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
        // A constant: a unit-wide window, or +-10 % for large magnitudes.
        let half = (lo.abs() * 0.1).max(0.5);
        return (lo - half).max(-AXIS_LIMIT * 2.0)..(hi + half).min(AXIS_LIMIT * 2.0);
    }
    (lo - pad * span)..(hi + pad * span)
}

/// "Nice" tick positions over `range`: multiples of 1, 2 or 5 times a
/// power of ten, fewer than `max` of them; only integers when `integer`.
pub(crate) fn nice_ticks(range: &Range<f64>, max: usize, integer: bool) -> Vec<f64> {
    let span = range.end - range.start;
    if !(span.is_finite() && span > 0.0) {
        return Vec::new();
    }
    #[expect(clippy::cast_precision_loss, reason = "a small count")]
    let max = max.max(2) as f64;
    let mut step = 10_f64.powf((span / max).log10().floor());
    if integer {
        step = step.max(1.0);
    }
    // The smallest of 1, 2, 5, 10 times that power giving fewer than `max`.
    for m in [1.0, 2.0, 5.0, 10.0, 20.0] {
        if span / (step * m) < max {
            step *= m;
            break;
        }
    }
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

/// How a legend entry's sample is drawn.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Sample {
    /// A solid line.
    Solid(RGBColor, u32),
    /// A dashed line.
    Dashed(RGBColor, u32),
    /// Nothing (the label says what the absence of a line means).
    Empty,
}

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
    match sample {
        Sample::Solid(c, w) => area.draw(&PathElement::new(ends, c.stroke_width(w))).map_err(draw_err)?,
        Sample::Dashed(c, w) => {
            area.draw(&DashedPathElement::new(ends, DASH, GAP, c.stroke_width(w))).map_err(draw_err)?;
        }
        Sample::Empty => {}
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

/// The grid of a legend in rows: (column width, columns), every column as
/// wide as the widest entry.
fn legend_grid<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    left: i32,
    labels: &[&str],
) -> Result<(i32, usize), PlotError> {
    let width = i32::try_from(area.dim_in_pixel().0).unwrap_or(i32::MAX);
    let style = font(LEGEND_SIZE);
    let mut widest = 0;
    for l in labels {
        widest = widest.max(i32::try_from(area.estimate_text_size(l, &style).map_err(draw_err)?.0).unwrap_or(0));
    }
    let column = SAMPLE_WIDTH + 10 + widest + 36;
    let columns = usize::try_from((width - left) / column.max(1)).unwrap_or(1).max(1);
    Ok((column, columns))
}

const ROW_PITCH: i32 = 28;

/// A legend in rows across `area`, starting `left` pixels in, as many
/// aligned columns as fit.
pub(crate) fn row_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    left: i32,
    entries: &[(Sample, String)],
) -> Result<(), PlotError> {
    let labels: Vec<&str> = entries.iter().map(|e| e.1.as_str()).collect();
    let (column, columns) = legend_grid(area, left, &labels)?;
    for (n, (sample, label)) in entries.iter().enumerate() {
        let (row, col) = (i32::try_from(n / columns).unwrap_or(0), i32::try_from(n % columns).unwrap_or(0));
        legend_entry(area, (left + col * column, 14 + row * ROW_PITCH), *sample, label, LEGEND_SIZE)?;
    }
    Ok(())
}

/// Height in pixels [`row_legend`] needs for these labels.
pub(crate) fn row_legend_height<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    left: i32,
    labels: &[&str],
) -> Result<u32, PlotError> {
    let (_, columns) = legend_grid(area, left, labels)?;
    let rows = u32::try_from(labels.len().div_ceil(columns)).unwrap_or(u32::MAX);
    Ok(rows.saturating_mul(ROW_PITCH.unsigned_abs()))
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
    fn ranges_are_never_empty_or_infinite() {
        for vals in [vec![], vec![f64::NAN], vec![3.0], vec![1e300, -1e300], vec![f64::MAX, f64::MIN], vec![0.0, 1.0]] {
            let r = axis_range(vals, 0.05);
            assert!(r.start.is_finite() && r.end.is_finite() && r.start < r.end, "{r:?}");
            assert!((r.end - r.start).is_finite());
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
