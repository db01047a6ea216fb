//! The network drawn at chosen steps of a run, as small multiples: one
//! panel per step k, the agents where [`crate::layout`] puts them and
//! coloured by their state x_i\[k\] (one colour bar for all panels), each
//! edge in the colour and shape of its status at k (the encoding and
//! legend of [`crate::edges_chart`]), and the groups of G^D_k, the link
//! clusters of that step, drawn as tinted halos under the agents and
//! listed under the panel's title. The chart is laid out to be read at one
//! journal column's width ([`COLUMN_PT`]); it is built by
//! [`crate::network_chart`].

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use rhgame::format::run::EdgeStatus;
use rhgame::graph::{Groups, full_set};
use rhgame::rolling::Run;
use rhgame::{Graph, Scenario};

use crate::color::{CLUSTER_TINTS, agent_rgb, rgb, state_range, text_color, viridis};
use crate::edges::{
    INTACT_WIDTH, LEGEND, NORMAL_COLOR, NORMAL_WIDTH, RECOVERED_COLOR, RECOVERED_WIDTH, STRONG_COLOR, sample,
};
use crate::error::PlotError;
use crate::layout::layout;
use crate::style::{
    DASH, DOUBLE_SPACING, GAP, Sample, Shape, draw_err, draw_marker, font, format_number, nice_ticks,
    row_legend_height_sized, row_legend_sized,
};

/// The most panels one network chart draws.
pub const MAX_NETWORK_PANELS: usize = 12;

/// The width the chart is meant to be shown at: one journal column,
/// 3.5 in = 252 pt. Its smallest text reads at 6.5 pt there.
pub(crate) const COLUMN_PT: u32 = 252;
/// The chart's width in pixels: 4 pixels to the point at [`COLUMN_PT`].
const WIDTH: u32 = 4 * COLUMN_PT;
/// Panels per row, at most.
const COLUMNS: usize = 3;
/// Font sizes as plotters takes them, in pixels: the chart's title, a
/// panel's title, the groups line and the agents' numbers, the legend and
/// the colour bar. plotters' SVG writes each as a font-size 1.24 times
/// smaller, a quarter of that in points at one column: 6.6 pt for the
/// smallest.
const TITLE_SIZE: f64 = 42.0;
const PANEL_TITLE_SIZE: f64 = 38.0;
const SMALL_SIZE: f64 = 33.0;
const TEXT_SIZE: f64 = 34.0;
/// Height of the chart's title row, pixels.
const TITLE_ROW: u32 = 60;
/// Height of a panel's two title lines, pixels.
const PANEL_HEAD: i32 = 88;
/// Height of the colour bar's row under the panels, pixels.
const SCALE_ROW: u32 = 100;
/// Rows the legend takes (its five entries, two to a row at [`WIDTH`]).
const LEGEND_ROWS: u32 = 3;
/// Pixels left of the legend and of the colour bar's caption.
const LEGEND_LEFT: i32 = 16;
/// Agents labelled with their number when there are at most this many
/// (and the number fits in the agent's disc).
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
    /// The smallest and largest state of the whole run: the colour scale's
    /// ends.
    range: (f64, f64),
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
        range: state_range(run.trajectory.iter().flatten().copied()),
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

/// The panels per row and the rows for `count` panels.
fn grid(count: usize) -> (usize, usize) {
    let columns = count.clamp(1, COLUMNS);
    (columns, count.div_ceil(columns).max(1))
}

/// The height of one panel in pixels, `columns` to a row: the titles and
/// a square drawing as wide as the panel.
fn panel_height(columns: usize) -> u32 {
    let width = WIDTH / u32::try_from(columns).unwrap_or(1).max(1);
    width.saturating_sub(16) + PANEL_HEAD.unsigned_abs() + 10
}

/// Height of the legend's row, pixels.
fn legend_height() -> u32 {
    #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "a few dozen pixels")]
    let pitch = (TEXT_SIZE * 1.55).round() as u32;
    LEGEND_ROWS * pitch + 16
}

/// The picture size for `count` panels (before clamping to the sides a
/// chart may have): always [`WIDTH`] wide, so that its text has the same
/// size at one column's width whatever the count.
pub(crate) fn size(count: usize) -> (u32, u32) {
    let (columns, rows) = grid(count);
    let rows = u32::try_from(rows).unwrap_or(1);
    let height = rows.saturating_mul(panel_height(columns)).saturating_add(TITLE_ROW + SCALE_ROW + legend_height());
    (WIDTH, height)
}

/// The legend: the edge statuses in short words (the samples are those of
/// the edge chart) and the halo of a link cluster.
fn legend() -> Vec<(Sample, String)> {
    let words = |s: EdgeStatus| match s {
        EdgeStatus::Up => "not attacked",
        EdgeStatus::Recovered => "attacked, recovered",
        EdgeStatus::Normal => "attacked, not recovered",
        EdgeStatus::Strong => "strongly attacked",
    };
    let mut entries: Vec<(Sample, String)> = LEGEND.iter().map(|&s| (sample(s), words(s).to_string())).collect();
    entries.push((Sample::Halo(rgb(CLUSTER_TINTS[0])), "link cluster".to_string()));
    entries
}

pub(crate) fn draw_network<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    spec: &NetworkPanels,
) -> Result<(), PlotError> {
    if let Some(problem) = &spec.problem {
        return Err(PlotError::Data(problem.clone()));
    }
    let entries = legend();
    let labels: Vec<&str> = entries.iter().map(|e| e.1.as_str()).collect();
    let legend_h = row_legend_height_sized(root, LEGEND_LEFT, &labels, TEXT_SIZE)? + 16;
    let (width, height) = root.dim_in_pixel();
    let (upper, legend_area) = root.split_vertically(height.saturating_sub(legend_h));
    let (upper, scale_area) = upper.split_vertically(height.saturating_sub(legend_h + SCALE_ROW));
    let (title_area, panels_area) = upper.split_vertically(TITLE_ROW);

    let centre = i32::try_from(width / 2).unwrap_or(0);
    let title_style = font(TITLE_SIZE).pos(Pos::new(HPos::Center, VPos::Center));
    title_area.draw(&Text::new(spec.title.clone(), (centre, 32), title_style)).map_err(draw_err)?;

    let (columns, rows) = grid(spec.panels.len());
    let cells = panels_area.split_evenly((rows, columns));
    for (p, cell) in spec.panels.iter().zip(&cells) {
        draw_panel(cell, spec, p)?;
    }
    draw_scale(&scale_area, spec.range)?;
    row_legend_sized(&legend_area, LEGEND_LEFT, &entries, TEXT_SIZE)
}

/// The groups of a panel in words: "G^D_k: {1,2} {3}".
fn groups_text(groups: &[Vec<usize>]) -> String {
    let listed: Vec<String> = groups
        .iter()
        .map(|g| format!("{{{}}}", g.iter().map(|v| (v + 1).to_string()).collect::<Vec<_>>().join(",")))
        .collect();
    format!("G^D_k: {}", listed.join(" "))
}

/// The same, counted: "G^D_k: 3 clusters".
fn groups_count(groups: &[Vec<usize>]) -> String {
    match groups.len() {
        1 => "G^D_k: connected".to_string(),
        g => format!("G^D_k: {g} clusters"),
    }
}

/// Draws one panel into `cell`.
fn draw_panel<DB: DrawingBackend>(
    cell: &DrawingArea<DB, Shift>,
    spec: &NetworkPanels,
    panel: &Panel,
) -> Result<(), PlotError> {
    let (cell_w, cell_h) = cell.dim_in_pixel();
    let (cell_w, cell_h) = (i32::try_from(cell_w).unwrap_or(0), i32::try_from(cell_h).unwrap_or(0));
    let centred = |size: f64| font(size).pos(Pos::new(HPos::Center, VPos::Center));
    cell.draw(&Text::new(format!("k = {}", panel.k), (cell_w / 2, 24), centred(PANEL_TITLE_SIZE))).map_err(draw_err)?;
    let mut words = groups_text(&panel.groups);
    let fits = cell.estimate_text_size(&words, &font(SMALL_SIZE)).map_err(draw_err)?.0 + 12;
    if i32::try_from(fits).unwrap_or(i32::MAX) > cell_w {
        words = groups_count(&panel.groups);
    }
    cell.draw(&Text::new(words, (cell_w / 2, 64), centred(SMALL_SIZE))).map_err(draw_err)?;

    // The drawing: a square under the titles, framed.
    let top = PANEL_HEAD;
    let side = (cell_w - 16).min(cell_h - top - 8).max(8);
    let (x0, y0) = ((cell_w - side) / 2, top);
    cell.draw(&Rectangle::new([(x0, y0), (x0 + side, y0 + side)], RGBColor(190, 190, 190).stroke_width(1)))
        .map_err(draw_err)?;
    let agents = spec.points.len();
    #[expect(clippy::cast_precision_loss, reason = "at most 1025 agents")]
    let spread = f64::from(side) / (4.0 * (agents.max(1) as f64).sqrt());
    // Each agent's distance to its nearest one, in pixels of a drawing with
    // the widest margin: discs with numbers must not overlap, the others
    // mostly not.
    let widest_pad = 40.0;
    let near = nearest(&spec.points, (f64::from(side) - 2.0 * widest_pad).max(1.0));
    let closest = near.iter().copied().fold(f64::INFINITY, f64::min);
    let typical = median(&near).unwrap_or(f64::INFINITY);
    // Numbers only in discs they fit in, at the smallest text size.
    let widest = cell.estimate_text_size(&agents.to_string(), &font(SMALL_SIZE)).map_err(draw_err)?.0;
    let big = spread.clamp(12.0, 24.0).min(closest / 2.0);
    let labelled = agents <= MAX_LABELLED && f64::from(widest) + 6.0 <= 2.0 * big;
    #[expect(clippy::cast_possible_truncation, reason = "a radius of a few pixels")]
    let radius = if labelled { big } else { spread.min(typical / 2.0).clamp(4.0, 10.0) } as i32;
    let halo = f64::from(radius) * 1.45 + 3.0;
    #[expect(clippy::cast_possible_truncation, reason = "a few pixels")]
    let pad = (halo.ceil() as i32 + 2).min(40);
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

    draw_halos(cell, spec, panel, &at, halo, f64::from(radius) * 1.3)?;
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
                    draw_marker(cell, Shape::Cross, middle, if thin { 4 } else { 7 }, STRONG_COLOR)?;
                }
            }
        }
    }
    let (min, max) = spec.range;
    for i in 0..agents {
        let state = panel.states.get(i).copied().unwrap_or(f64::NAN);
        let fill = rgb(agent_rgb(state, min, max));
        let p = at(i);
        cell.draw(&Circle::new(p, radius, fill.filled())).map_err(draw_err)?;
        cell.draw(&Circle::new(p, radius, BLACK.stroke_width(1))).map_err(draw_err)?;
        if labelled {
            let ink = text_color(fill);
            let style = font(SMALL_SIZE).color(&ink).pos(Pos::new(HPos::Center, VPos::Center));
            cell.draw(&Text::new((i + 1).to_string(), p, style)).map_err(draw_err)?;
        } else if agents <= MAX_LABELLED {
            // Discs too close for numbers inside: the number beside its disc, up and to the right.
            let style = font(SMALL_SIZE).color(&BLACK).pos(Pos::new(HPos::Left, VPos::Bottom));
            let beside = (p.0 + radius, p.1 - radius);
            cell.draw(&Text::new((i + 1).to_string(), beside, style)).map_err(draw_err)?;
        }
    }
    Ok(())
}

/// The halos of a panel's link clusters, under its edges: for each group
/// of two or more agents, in the next of [`CLUSTER_TINTS`], a disc of
/// radius `halo` around each agent and a band `band` pixels wide along each
/// of its edges that are not attacked or recovered (as the HTML report
/// draws them).
fn draw_halos<DB: DrawingBackend>(
    cell: &DrawingArea<DB, Shift>,
    spec: &NetworkPanels,
    panel: &Panel,
    at: &dyn Fn(usize) -> (i32, i32),
    halo: f64,
    band: f64,
) -> Result<(), PlotError> {
    let mut member = vec![usize::MAX; spec.points.len()];
    let drawn: Vec<&Vec<usize>> = panel.groups.iter().filter(|g| g.len() >= 2).collect();
    #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "a few pixels")]
    let (halo, band) = (halo.round() as i32, band.round().max(1.0) as u32);
    for (c, group) in drawn.iter().enumerate() {
        let tint = rgb(CLUSTER_TINTS[c % CLUSTER_TINTS.len()]);
        for &a in *group {
            if let Some(m) = member.get_mut(a) {
                *m = c;
            }
            cell.draw(&Circle::new(at(a), halo, tint.filled())).map_err(draw_err)?;
        }
        for (&(i, j), &s) in spec.edges.iter().zip(&panel.status) {
            let linked = matches!(s, EdgeStatus::Up | EdgeStatus::Recovered);
            if linked && member.get(i) == Some(&c) && member.get(j) == Some(&c) {
                line(cell, at(i), at(j), tint.stroke_width(band))?;
            }
        }
    }
    Ok(())
}

/// Each point's distance to its nearest other point, the unit square drawn
/// `side` pixels wide (infinite for a point alone).
fn nearest(points: &[(f64, f64)], side: f64) -> Vec<f64> {
    points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let others = points.iter().enumerate().filter(|&(j, _)| j != i);
            others.map(|(_, q)| (p.0 - q.0).hypot(p.1 - q.1) * side).fold(f64::INFINITY, f64::min)
        })
        .collect()
}

/// The median of `values` (`None` for none).
fn median(values: &[f64]) -> Option<f64> {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted.get(sorted.len() / 2).copied()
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

/// The colour bar of the agent states across `area`, from the run's
/// smallest state `min` to its largest `max`, with ticks under it (one
/// colour and one tick when all states are equal).
fn draw_scale<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, (min, max): (f64, f64)) -> Result<(), PlotError> {
    let (w, _) = area.dim_in_pixel();
    let w = i32::try_from(w).unwrap_or(0);
    let caption = font(TEXT_SIZE).pos(Pos::new(HPos::Left, VPos::Center));
    let (top, bottom) = (14, 40);
    let caption_w = area.estimate_text_size("state x_i[k]", &font(TEXT_SIZE)).map_err(draw_err)?.0;
    let left = LEGEND_LEFT + i32::try_from(caption_w).unwrap_or(0) + 24;
    let right = w - 36;
    if right - left < 40 {
        return Ok(());
    }
    area.draw(&Text::new("state x_i[k]", (LEGEND_LEFT, (top + bottom) / 2), caption)).map_err(draw_err)?;
    let span = f64::from(right - left);
    let spread = max > min;
    for x in left..right {
        let level = if spread { f64::from(x - left) / span } else { 0.5 };
        // Each strip overlaps the next by a unit, so that no seam shows where a PDF viewer antialiases.
        area.draw(&Rectangle::new([(x, top), ((x + 2).min(right), bottom)], viridis(level).filled()))
            .map_err(draw_err)?;
    }
    area.draw(&Rectangle::new([(left, top), (right, bottom)], BLACK.stroke_width(1))).map_err(draw_err)?;
    let ticks = if spread { nice_ticks(&(min..max), 6, false) } else { vec![min] };
    let tick_style = font(TEXT_SIZE).pos(Pos::new(HPos::Center, VPos::Top));
    for t in ticks {
        let frac = if spread { (t - min) / (max - min) } else { 0.5 };
        #[expect(clippy::cast_possible_truncation, reason = "a pixel column inside the bar")]
        let x = left + (frac * span).round() as i32;
        area.draw(&PathElement::new(vec![(x, bottom), (x, bottom + 6)], BLACK.stroke_width(1))).map_err(draw_err)?;
        area.draw(&Text::new(format_number(t), (x, bottom + 10), tick_style.clone())).map_err(draw_err)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_read_one_based() {
        let groups = vec![vec![0, 1, 2], vec![3]];
        assert_eq!(groups_text(&groups), "G^D_k: {1,2,3} {4}");
        assert_eq!(groups_count(&groups), "G^D_k: 2 clusters");
        assert_eq!(groups_count(&[vec![0]]), "G^D_k: connected");
    }

    #[test]
    fn sizes_fit_the_panels() {
        assert_eq!(size(3), (WIDTH, panel_height(3) + TITLE_ROW + SCALE_ROW + legend_height()));
        let (w, h) = size(MAX_NETWORK_PANELS);
        assert!(w <= crate::MAX_SIDE && h <= crate::MAX_SIDE && h > 4 * panel_height(3));
        assert!(size(1).0 >= crate::MIN_SIDE && size(1).1 > panel_height(1));
    }

    #[test]
    fn the_smallest_text_reads_at_one_column() {
        // How much smaller plotters' SVG writes a font's size than it is given.
        const SVG_FONT_RATIO: f64 = 1.24;
        let smallest = [TITLE_SIZE, PANEL_TITLE_SIZE, SMALL_SIZE, TEXT_SIZE].into_iter().fold(f64::INFINITY, f64::min);
        assert!(smallest / SVG_FONT_RATIO * f64::from(COLUMN_PT) / f64::from(WIDTH) >= 6.5);
    }

    #[test]
    fn offsets_are_at_right_angles() {
        assert_eq!(normal_offset((0, 0), (10, 0), 3.0), (0, 3));
        assert_eq!(normal_offset((0, 0), (0, 10), 3.0), (-3, 0));
        assert_eq!(normal_offset((5, 5), (5, 5), 3.0), (0, 0));
    }
}
