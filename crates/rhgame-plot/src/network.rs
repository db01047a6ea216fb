//! The network drawn at chosen steps of a run, as small multiples: one
//! panel per step k, the agents where [`crate::layout`] puts them and
//! coloured by their state x_i\[k\] (one colour bar for all panels), each
//! edge in the colour and shape of its status at k (the encoding and
//! legend of [`crate::edges_chart`]), and the groups of G^D_k, the link
//! clusters of that step, listed under the panel's title. The chart itself
//! is built by [`crate::network_chart`].

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use rhgame::format::run::EdgeStatus;
use rhgame::graph::{Groups, full_set};
use rhgame::rolling::Run;
use rhgame::{Graph, Scenario};

use crate::edges::{
    INTACT_WIDTH, LEGEND, NORMAL_COLOR, NORMAL_WIDTH, RECOVERED_COLOR, RECOVERED_WIDTH, STRONG_COLOR, label, sample,
};
use crate::error::PlotError;
use crate::heatmap::{MISSING, text_color, viridis};
use crate::layout::layout;
use crate::style::{
    DASH, DOUBLE_SPACING, GAP, LEGEND_SIZE, Shape, TICK_SIZE, TITLE_SIZE, axis_range, draw_err, draw_marker, font,
    format_number, nice_ticks, row_legend, row_legend_height,
};

/// The most panels one network chart draws.
pub const MAX_NETWORK_PANELS: usize = 12;

/// Panels per row.
const COLUMNS: usize = 3;
/// The size of a panel in pixels, with its title lines.
const PANEL: (u32, u32) = (380, 440);
/// Height of the chart's title row, pixels.
const TITLE_ROW: u32 = 52;
/// Width of the colour-bar column, pixels.
const SCALE_WIDTH: u32 = 130;
/// Pixels left of the legend.
const LEGEND_LEFT: i32 = 16;
/// Font sizes of a panel's title and of its groups line.
const PANEL_TITLE_SIZE: f64 = 26.0;
const GROUPS_SIZE: f64 = 17.0;
/// Agents labelled with their number when there are at most this many.
const MAX_LABELLED: usize = 40;
/// Edges beyond which the lines are drawn thinner, so that a dense network
/// stays legible.
const DENSE_EDGES: usize = 100;

/// The data of a network chart.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct NetworkPanels {
    title: String,
    /// Agent i at `points[i]`, in the unit square.
    points: Vec<(f64, f64)>,
    /// Endpoints of every edge, 0-based.
    edges: Vec<(usize, usize)>,
    /// The panels, in the order asked for.
    panels: Vec<Panel>,
    /// Why the chart cannot be drawn (a step outside the run, none asked,
    /// too many), checked when rendering.
    problem: Option<String>,
}

/// One step of the run, as a panel draws it.
#[derive(Clone, Debug, PartialEq)]
struct Panel {
    k: usize,
    /// Each edge's status at k.
    status: Vec<EdgeStatus>,
    /// x_i\[k\] of each agent.
    states: Vec<f64>,
    /// The groups of G^D_k: 0-based agents, ascending, groups in order of
    /// their smallest agent.
    groups: Vec<Vec<usize>>,
}

/// The data of [`network_chart`](crate::network_chart): the network of
/// `scenario` at the steps `steps` of `run`, laid out by [`layout`].
pub(crate) fn panels(scenario: &Scenario, run: &Run, steps: &[usize], title: &str) -> NetworkPanels {
    let graph = &scenario.model.graph;
    let mut problem = match steps.len() {
        0 => Some("no step to draw the network at".to_string()),
        len if len > MAX_NETWORK_PANELS => {
            Some(format!("{len} steps asked for; the network is drawn at most at {MAX_NETWORK_PANELS}"))
        }
        _ => None,
    };
    let mut panels = Vec::with_capacity(steps.len());
    for &k in steps.iter().take(MAX_NETWORK_PANELS) {
        match panel(graph, run, k) {
            Some(p) => panels.push(p),
            None => {
                problem.get_or_insert_with(|| {
                    format!("step {k} is not in the run, whose steps are 0 to {}", run.steps.len().saturating_sub(1))
                });
            }
        }
    }
    NetworkPanels {
        title: title.to_string(),
        points: layout(scenario).points,
        edges: graph.edges().to_vec(),
        panels,
        problem,
    }
}

/// The panel of step `k`, `None` when the run has no step k.
fn panel(graph: &Graph, run: &Run, k: usize) -> Option<Panel> {
    let step = run.steps.get(k)?;
    let x_k = run.trajectory.get(k).cloned().unwrap_or_default();
    let status: Vec<EdgeStatus> = (0..graph.m()).map(|e| EdgeStatus::of(&step.actions, e)).collect();
    let linked: Vec<(usize, usize)> = graph
        .edges()
        .iter()
        .zip(&status)
        .filter(|(_, s)| matches!(s, EdgeStatus::Up | EdgeStatus::Recovered))
        .map(|(&e, _)| e)
        .collect();
    let groups = Groups::of(graph.n(), &linked, full_set(linked.len())).members();
    Some(Panel { k, status, states: x_k, groups })
}

/// The picture size for `count` panels (before clamping to the sides a
/// chart may have).
pub(crate) fn size(count: usize) -> (u32, u32) {
    let columns = count.clamp(1, COLUMNS);
    let rows = count.div_ceil(columns).max(1);
    let width = u32::try_from(columns).unwrap_or(1).saturating_mul(PANEL.0).saturating_add(SCALE_WIDTH);
    // The legend's rows, about as many as `row_legend` will take at this
    // width (its columns are some 560 pixels wide).
    let legend_columns = (width / 560).clamp(1, 4);
    let legend = 4_u32.div_ceil(legend_columns) * 28 + 24;
    let height = u32::try_from(rows).unwrap_or(1).saturating_mul(PANEL.1).saturating_add(TITLE_ROW + legend);
    (width, height)
}

pub(crate) fn draw_network<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    spec: &NetworkPanels,
) -> Result<(), PlotError> {
    if let Some(problem) = &spec.problem {
        return Err(PlotError::Data(problem.clone()));
    }
    let labels: Vec<&str> = LEGEND.iter().map(|&s| label(s)).collect();
    let legend_h = row_legend_height(root, LEGEND_LEFT, &labels)? + 16;
    let (width, height) = root.dim_in_pixel();
    let (upper, legend_area) = root.split_vertically(height.saturating_sub(legend_h));
    let (title_area, body) = upper.split_vertically(TITLE_ROW);
    let (panels_area, scale_area) = body.split_horizontally(width.saturating_sub(SCALE_WIDTH));

    let centre = i32::try_from(width / 2).unwrap_or(0);
    let title_style = font(TITLE_SIZE).pos(Pos::new(HPos::Center, VPos::Center));
    title_area.draw(&Text::new(spec.title.clone(), (centre, 28), title_style)).map_err(draw_err)?;

    let values = spec.panels.iter().flat_map(|p| p.states.iter().copied());
    let range = axis_range(values, 0.0);
    let color_of = |v: f64| {
        if v.is_finite() { viridis((v - range.start) / (range.end - range.start)) } else { MISSING }
    };

    let count = spec.panels.len().max(1);
    let columns = count.min(COLUMNS);
    let rows = count.div_ceil(columns);
    let cells = panels_area.split_evenly((rows, columns));
    for (p, cell) in spec.panels.iter().zip(&cells) {
        draw_panel(cell, spec, p, &color_of)?;
    }
    draw_scale(&scale_area, &range)?;
    let entries: Vec<_> = LEGEND.iter().map(|&s| (sample(s), label(s).to_string())).collect();
    row_legend(&legend_area, LEGEND_LEFT, &entries)
}

/// The groups of a panel in words: "groups of G^D_k: {1,2} {3}".
fn groups_text(groups: &[Vec<usize>]) -> String {
    let listed: Vec<String> = groups
        .iter()
        .map(|g| format!("{{{}}}", g.iter().map(|v| (v + 1).to_string()).collect::<Vec<_>>().join(",")))
        .collect();
    format!("groups of G^D_k: {}", listed.join(" "))
}

/// The same, counted: "G^D_k: 3 groups".
fn groups_count(groups: &[Vec<usize>]) -> String {
    match groups.len() {
        1 => "G^D_k: 1 group (connected)".to_string(),
        g => format!("G^D_k: {g} groups"),
    }
}

/// Draws one panel into `cell`.
fn draw_panel<DB: DrawingBackend>(
    cell: &DrawingArea<DB, Shift>,
    spec: &NetworkPanels,
    panel: &Panel,
    color_of: &dyn Fn(f64) -> RGBColor,
) -> Result<(), PlotError> {
    let (cell_w, cell_h) = cell.dim_in_pixel();
    let (cell_w, cell_h) = (i32::try_from(cell_w).unwrap_or(0), i32::try_from(cell_h).unwrap_or(0));
    let centred = |size: f64| font(size).pos(Pos::new(HPos::Center, VPos::Center));
    cell.draw(&Text::new(format!("k = {}", panel.k), (cell_w / 2, 18), centred(PANEL_TITLE_SIZE))).map_err(draw_err)?;
    let mut words = groups_text(&panel.groups);
    let fits = cell.estimate_text_size(&words, &font(GROUPS_SIZE)).map_err(draw_err)?.0 + 12;
    if i32::try_from(fits).unwrap_or(i32::MAX) > cell_w {
        words = groups_count(&panel.groups);
    }
    cell.draw(&Text::new(words, (cell_w / 2, 46), centred(GROUPS_SIZE))).map_err(draw_err)?;

    // The drawing: a square under the titles, framed.
    let top = 62;
    let side = (cell_w - 16).min(cell_h - top - 8).max(8);
    let (x0, y0) = ((cell_w - side) / 2, top);
    cell.draw(&Rectangle::new([(x0, y0), (x0 + side, y0 + side)], RGBColor(190, 190, 190).stroke_width(1)))
        .map_err(draw_err)?;
    let agents = spec.points.len();
    #[expect(clippy::cast_precision_loss, reason = "at most 1025 agents")]
    let spread = f64::from(side) / (4.0 * (agents.max(1) as f64).sqrt());
    let labelled = agents <= MAX_LABELLED;
    #[expect(clippy::cast_possible_truncation, reason = "a radius of a few pixels")]
    let radius = if labelled { spread.clamp(10.0, 16.0) } else { spread.clamp(3.0, 10.0) } as i32;
    let pad = radius + 6;
    let inner = f64::from((side - 2 * pad).max(1));
    let at = |i: usize| {
        let (x, y) = spec.points.get(i).copied().unwrap_or((0.5, 0.5));
        #[expect(clippy::cast_possible_truncation, reason = "pixel coordinates inside the panel")]
        let p = (
            x0 + pad + (x.clamp(0.0, 1.0) * inner).round() as i32,
            y0 + pad + ((1.0 - y.clamp(0.0, 1.0)) * inner).round() as i32,
        );
        p
    };

    let thin = spec.edges.len() > DENSE_EDGES;
    let stroke = |pixels: u32| if thin { pixels.div_ceil(2).max(1) } else { pixels };
    // Lines first, the crosses of strong attacks on them, the agents on top.
    for pass in [EdgeStatus::Up, EdgeStatus::Recovered, EdgeStatus::Normal, EdgeStatus::Strong] {
        for (&(i, j), &s) in spec.edges.iter().zip(&panel.status) {
            if s != pass {
                continue;
            }
            let (a, b) = (at(i), at(j));
            match s {
                EdgeStatus::Up => line(cell, a, b, BLACK.stroke_width(stroke(INTACT_WIDTH)))?,
                EdgeStatus::Recovered => {
                    let (ox, oy) = normal_offset(a, b, if thin { 1.5 } else { f64::from(DOUBLE_SPACING) / 2.0 });
                    let style = RECOVERED_COLOR.stroke_width(stroke(RECOVERED_WIDTH));
                    line(cell, (a.0 + ox, a.1 + oy), (b.0 + ox, b.1 + oy), style)?;
                    line(cell, (a.0 - ox, a.1 - oy), (b.0 - ox, b.1 - oy), style)?;
                }
                EdgeStatus::Normal => {
                    let style = NORMAL_COLOR.stroke_width(stroke(NORMAL_WIDTH));
                    cell.draw(&DashedPathElement::new(vec![a, b], DASH, GAP, style)).map_err(draw_err)?;
                }
                EdgeStatus::Strong => {
                    let middle = ((a.0 + b.0) / 2, (a.1 + b.1) / 2);
                    draw_marker(cell, Shape::Cross, middle, if thin { 3 } else { 6 }, STRONG_COLOR)?;
                }
            }
        }
    }
    let label_size = (f64::from(radius) * 1.1).min(16.0);
    for i in 0..agents {
        let state = panel.states.get(i).copied().unwrap_or(f64::NAN);
        let fill = color_of(state);
        let p = at(i);
        cell.draw(&Circle::new(p, radius, fill.filled())).map_err(draw_err)?;
        cell.draw(&Circle::new(p, radius, BLACK.stroke_width(1))).map_err(draw_err)?;
        if labelled {
            let ink = text_color(fill);
            let style = font(label_size).color(&ink).pos(Pos::new(HPos::Center, VPos::Center));
            cell.draw(&Text::new((i + 1).to_string(), p, style)).map_err(draw_err)?;
        }
    }
    Ok(())
}

fn line<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    a: (i32, i32),
    b: (i32, i32),
    style: ShapeStyle,
) -> Result<(), PlotError> {
    area.draw(&PathElement::new(vec![a, b], style)).map_err(draw_err)
}

/// A vector `half` pixels long at right angles to the segment `a`-`b`
/// (zero for a segment of no length).
fn normal_offset(a: (i32, i32), b: (i32, i32), half: f64) -> (i32, i32) {
    let (dx, dy) = (f64::from(b.0 - a.0), f64::from(b.1 - a.1));
    let length = dx.hypot(dy);
    if length < 1.0 {
        return (0, 0);
    }
    #[expect(clippy::cast_possible_truncation, reason = "a few pixels")]
    let offset = ((-dy / length * half).round() as i32, (dx / length * half).round() as i32);
    offset
}

/// The colour bar of the agent states, with ticks, in `area`.
fn draw_scale<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    range: &std::ops::Range<f64>,
) -> Result<(), PlotError> {
    let (_, h) = area.dim_in_pixel();
    let h = i32::try_from(h).unwrap_or(0);
    let (top, bottom, left, right) = (62, h - 20, 14, 38);
    if bottom - top < 20 {
        return Ok(());
    }
    let caption = font(LEGEND_SIZE).pos(Pos::new(HPos::Left, VPos::Center));
    area.draw(&Text::new("state x_i[k]", (6, top - 22), caption)).map_err(draw_err)?;
    let span = f64::from(bottom - top);
    for y in top..bottom {
        let level = f64::from(bottom - y) / span;
        area.draw(&Rectangle::new([(left, y), (right, y + 1)], viridis(level).filled())).map_err(draw_err)?;
    }
    area.draw(&Rectangle::new([(left, top), (right, bottom)], BLACK.stroke_width(1))).map_err(draw_err)?;
    let max_ticks = usize::try_from((bottom - top) / 40).unwrap_or(2).max(2);
    let tick_style = font(TICK_SIZE).pos(Pos::new(HPos::Left, VPos::Center));
    for t in nice_ticks(range, max_ticks, false) {
        let frac = (t - range.start) / (range.end - range.start);
        #[expect(clippy::cast_possible_truncation, reason = "a pixel row inside the bar")]
        let y = bottom - (frac * span).round() as i32;
        area.draw(&PathElement::new(vec![(right, y), (right + 5, y)], BLACK.stroke_width(1))).map_err(draw_err)?;
        area.draw(&Text::new(format_number(t), (right + 9, y), tick_style.clone())).map_err(draw_err)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_read_one_based() {
        let groups = vec![vec![0, 1, 2], vec![3]];
        assert_eq!(groups_text(&groups), "groups of G^D_k: {1,2,3} {4}");
        assert_eq!(groups_count(&groups), "G^D_k: 2 groups");
        assert_eq!(groups_count(&[vec![0]]), "G^D_k: 1 group (connected)");
    }

    #[test]
    fn sizes_fit_the_panels() {
        assert_eq!(size(3), (3 * PANEL.0 + SCALE_WIDTH, PANEL.1 + TITLE_ROW + 2 * 28 + 24));
        let (w, h) = size(MAX_NETWORK_PANELS);
        assert!(w <= crate::MAX_SIDE && h <= crate::MAX_SIDE && h > 4 * PANEL.1);
        assert!(size(1).0 >= crate::MIN_SIDE);
    }

    #[test]
    fn offsets_are_at_right_angles() {
        assert_eq!(normal_offset((0, 0), (10, 0), 3.0), (0, 3));
        assert_eq!(normal_offset((0, 0), (0, 10), 3.0), (-3, 0));
        assert_eq!(normal_offset((5, 5), (5, 5), 3.0), (0, 0));
    }
}
