//! The colour scales the charts and the HTML report share: viridis
//! (matplotlib's, at nine anchors, linearly interpolated) for heatmap cells
//! and for the agents' states, the state of an agent placed on the run's
//! range [min, max] of x, the grey of a missing value, the ink that reads
//! on a fill, and the light tints of the link clusters. The report's script
//! colours the agents from the same anchors (the page embeds them), with
//! the same arithmetic, so that its colours equal these.

use plotters::style::{BLACK, RGBColor, WHITE};

/// The anchors of the viridis scale, at t = 0, 1/8, ..., 1 (matplotlib's
/// `viridis` at those points, rounded to whole channels); between two
/// anchors the scale is their linear interpolation in RGB.
pub const VIRIDIS: [[u8; 3]; 9] = [
    [68, 1, 84],
    [71, 44, 122],
    [59, 81, 139],
    [44, 113, 142],
    [33, 144, 141],
    [39, 173, 129],
    [92, 200, 99],
    [170, 220, 50],
    [253, 231, 37],
];

/// The colour of a value that is not a finite number (a heatmap cell
/// without a value, an agent whose state is NaN).
pub const MISSING_COLOR: [u8; 3] = [200, 200, 200];

/// [`MISSING_COLOR`] for plotters.
pub(crate) const MISSING: RGBColor = rgb(MISSING_COLOR);

/// The fills of the link clusters, in turn by the cluster's place in its
/// step's list: light tints (Tableau's light colours), far from viridis'
/// saturated ones and from the edges' colours, so that a cluster's halo
/// reads apart from the agents' states.
pub const CLUSTER_TINTS: [[u8; 3]; 6] =
    [[174, 199, 232], [255, 187, 120], [152, 223, 138], [255, 152, 150], [197, 176, 213], [196, 156, 148]];

/// An RGB triple as a plotters colour.
pub(crate) const fn rgb([r, g, b]: [u8; 3]) -> RGBColor {
    RGBColor(r, g, b)
}

/// The viridis scale at `level` in [0, 1] (clamped; a level that is not a
/// number is 0): the interpolation between the two [`VIRIDIS`] anchors
/// around it, each channel rounded to the nearest integer.
#[must_use]
pub fn viridis_rgb(level: f64) -> [u8; 3] {
    #[expect(clippy::cast_precision_loss, reason = "nine anchors")]
    let segments = (VIRIDIS.len() - 1) as f64;
    let pos = if level.is_finite() { level.clamp(0.0, 1.0) } else { 0.0 } * segments;
    let base = pos.floor().min(segments - 1.0);
    #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "base is 0 to 7")]
    let index = base as usize;
    let frac = pos - base;
    let (lo, hi) = (VIRIDIS[index], VIRIDIS[index + 1]);
    #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "between two u8 values")]
    let mix = |c: usize| (f64::from(lo[c]) + (f64::from(hi[c]) - f64::from(lo[c])) * frac).round() as u8;
    [mix(0), mix(1), mix(2)]
}

/// [`viridis_rgb`] for plotters.
pub(crate) fn viridis(level: f64) -> RGBColor {
    rgb(viridis_rgb(level))
}

/// The smallest and largest finite value of `values` (0 and 1 for none):
/// the range the agents' colour scale spans.
pub(crate) fn state_range(values: impl IntoIterator<Item = f64>) -> (f64, f64) {
    let finite = values.into_iter().filter(|v| v.is_finite());
    let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if lo <= hi { (lo + 0.0, hi + 0.0) } else { (0.0, 1.0) }
}

/// The colour of an agent of state `x` on the run's scale from `min` to
/// `max`: viridis at t = (x - min) / (max - min), clamped to [0, 1]
/// (t = 1/2 for every state when min = max), as [`viridis_rgb`] computes
/// it; [`MISSING_COLOR`] for a state that is not a finite number.
#[must_use]
pub fn agent_rgb(x: f64, min: f64, max: f64) -> [u8; 3] {
    if !x.is_finite() {
        return MISSING_COLOR;
    }
    let t = if max > min { ((x - min) / (max - min)).clamp(0.0, 1.0) } else { 0.5 };
    viridis_rgb(t)
}

/// [`agent_rgb`] as CSS writes it: `rgb(r,g,b)`.
#[must_use]
pub fn agent_color(x: f64, min: f64, max: f64) -> String {
    let [r, g, b] = agent_rgb(x, min, max);
    format!("rgb({r},{g},{b})")
}

/// Black or white, whichever reads better on `c`.
pub(crate) fn text_color(c: RGBColor) -> RGBColor {
    let luminance = 0.299 * f64::from(c.0) + 0.587 * f64::from(c.1) + 0.114 * f64::from(c.2);
    if luminance > 140.0 { BLACK } else { WHITE }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scale_runs_through_its_anchors() {
        assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
        assert_eq!(viridis(1.0), RGBColor(253, 231, 37));
        assert_eq!(viridis(f64::NAN), RGBColor(68, 1, 84));
        for (i, anchor) in VIRIDIS.iter().enumerate() {
            #[expect(clippy::cast_precision_loss, reason = "nine anchors")]
            let t = i as f64 / 8.0;
            assert_eq!(viridis_rgb(t), *anchor, "{t}");
        }
        // Halfway between the first two anchors, rounded per channel.
        assert_eq!(viridis_rgb(1.0 / 16.0), [70, 23, 103]);
        assert_eq!(text_color(viridis(0.0)), WHITE);
        assert_eq!(text_color(viridis(1.0)), BLACK);
    }

    #[test]
    fn agents_take_the_run_range() {
        assert_eq!(agent_color(-1.0, -1.0, 3.0), "rgb(68,1,84)");
        assert_eq!(agent_color(3.0, -1.0, 3.0), "rgb(253,231,37)");
        assert_eq!(agent_color(1.0, -1.0, 3.0), "rgb(33,144,141)");
        assert_eq!(agent_color(9.0, -1.0, 3.0), "rgb(253,231,37)");
        assert_eq!(agent_color(2.0, 2.0, 2.0), "rgb(33,144,141)");
        assert_eq!(agent_color(f64::NAN, 0.0, 1.0), "rgb(200,200,200)");
        assert_eq!(state_range([f64::NAN, 2.0, -0.5, f64::INFINITY]), (-0.5, 2.0));
        assert_eq!(state_range([f64::NAN]), (0.0, 1.0));
    }
}
