//! A chart ready to render ([`Chart`]), what it holds, its size and its
//! rendering in memory to SVG text or PNG bytes with the embedded font; and
//! the constructors of the generic charts.

use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::bar::{self, BarChart};
use crate::edges;
use crate::error::PlotError;
use crate::heatmap::{self, Heatmap};
use crate::line::{self, LineChart};
use crate::network::{self, NetworkPanels};
use crate::style;

/// The default picture size in pixels (SVG user units or PNG pixels).
pub const DEFAULT_SIZE: (u32, u32) = (1000, 600);
/// The smallest side of a chart, in pixels.
pub const MIN_SIDE: u32 = 300;
/// The largest side of a chart, in pixels.
pub const MAX_SIDE: u32 = 8192;

/// A chart ready to render, with its size. Build one with
/// [`states_chart`](crate::states_chart),
/// [`edges_chart`](crate::edges_chart),
/// [`network_chart`](crate::network_chart), [`line_chart`], [`bar_chart`],
/// [`heatmap`] or [`category_heatmap`].
#[derive(Clone, Debug, PartialEq)]
pub struct Chart {
    body: Body,
    width: u32,
    height: u32,
}

#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Body {
    Line(LineChart),
    Bar(BarChart),
    Heatmap(Heatmap, heatmap::Categories),
    Edges(edges::EdgeTimeline),
    Network(NetworkPanels),
}

/// A chart of named series of (x, y) points (see [`LineChart`]).
#[must_use]
pub fn line_chart(spec: &LineChart) -> Chart {
    Chart::new(Body::Line(spec.clone()), DEFAULT_SIZE)
}

/// A chart of values over named categories, one bar per series in each
/// (see [`BarChart`]).
#[must_use]
pub fn bar_chart(spec: &BarChart) -> Chart {
    Chart::new(Body::Bar(spec.clone()), DEFAULT_SIZE)
}

/// A chart of a grid of values with a colour scale (see [`Heatmap`]).
#[must_use]
pub fn heatmap(spec: &Heatmap) -> Chart {
    Chart::new(Body::Heatmap(spec.clone(), heatmap::Categories::default()), DEFAULT_SIZE)
}

/// A heatmap whose axes are named categories (the options of a reading,
/// say): `x_names[i]` names the column at x = i and `y_names[j]` the row at
/// y = j, so `spec.x` must be 0, 1, ..., `x_names.len()` - 1 when `x_names`
/// is not empty, and likewise `spec.y`; an empty list keeps that axis
/// numeric. Rendering checks this ([`PlotError::Data`]).
#[must_use]
pub fn category_heatmap(spec: &Heatmap, x_names: Vec<String>, y_names: Vec<String>) -> Chart {
    Chart::new(Body::Heatmap(spec.clone(), heatmap::Categories { x: x_names, y: y_names }), DEFAULT_SIZE)
}

impl Chart {
    pub(crate) fn new(body: Body, (width, height): (u32, u32)) -> Self {
        Chart { body, width, height }
    }

    /// The same chart at another size in pixels (checked when rendering).
    #[must_use]
    pub fn with_size(mut self, width: u32, height: u32) -> Self {
        self.width = width;
        self.height = height;
        self
    }

    /// The size in pixels, (width, height).
    #[must_use]
    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// The chart as an SVG document. Text stays text (`<text>` elements in
    /// the sans-serif family), so it is searchable and scales.
    ///
    /// # Errors
    /// [`PlotError::Size`] for a size outside [`MIN_SIDE`]..=[`MAX_SIDE`],
    /// [`PlotError::Data`] for inconsistent data, or a drawing failure.
    pub fn svg(&self) -> Result<String, PlotError> {
        self.check()?;
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, (self.width, self.height)).into_drawing_area();
            self.draw(&root)?;
            root.present().map_err(style::draw_err)?;
        }
        Ok(out)
    }

    /// The chart as a PNG image (8-bit RGB).
    ///
    /// # Errors
    /// As [`Chart::svg`], or [`PlotError::Encode`] if the encoder fails.
    pub fn png(&self) -> Result<Vec<u8>, PlotError> {
        use image::ImageEncoder as _;
        self.check()?;
        let (w, h) = (self.width as usize, self.height as usize);
        let mut pixels = vec![0_u8; w * h * 3];
        {
            let root = BitMapBackend::with_buffer(&mut pixels, (self.width, self.height)).into_drawing_area();
            self.draw(&root)?;
            root.present().map_err(style::draw_err)?;
        }
        let mut out = Vec::new();
        image::codecs::png::PngEncoder::new(&mut out)
            .write_image(&pixels, self.width, self.height, image::ExtendedColorType::Rgb8)
            .map_err(|e| PlotError::Encode(e.to_string()))?;
        Ok(out)
    }

    fn check(&self) -> Result<(), PlotError> {
        register_font()?;
        let ok = |side: u32| (MIN_SIDE..=MAX_SIDE).contains(&side);
        if ok(self.width) && ok(self.height) {
            Ok(())
        } else {
            Err(PlotError::Size { width: self.width, height: self.height, min: MIN_SIDE, max: MAX_SIDE })
        }
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        root.fill(&WHITE).map_err(style::draw_err)?;
        match &self.body {
            Body::Line(spec) => line::draw(root, spec),
            Body::Bar(spec) => bar::draw(root, spec),
            Body::Heatmap(spec, categories) => heatmap::draw(root, spec, categories),
            Body::Edges(spec) => edges::draw_edges(root, spec),
            Body::Network(spec) => network::draw_network(root, spec),
        }
    }
}

/// Registers the embedded DejaVu Sans as plotters' "sans-serif", once per
/// process.
fn register_font() -> Result<(), PlotError> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        plotters::style::register_font(style::FAMILY, FontStyle::Normal, dejavu::sans::regular()).is_ok()
    });
    if ok { Ok(()) } else { Err(PlotError::Font) }
}
