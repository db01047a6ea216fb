//! rhgame-plot: charts of rolling-horizon runs, kept out of the core library.
//!
//! Two charts follow the paper's Sec. 8.1 figures: [`states_chart`], the
//! agent states x_i\[k\] over k = 0..K (Figs. 1 and 3), and [`edges_chart`],
//! the status of every edge of G^D_k over k (Figs. 2 and 4, with a colour
//! and a shape per status: thick black = not attacked, blue double line =
//! recovered, red dashes = normally attacked and not recovered, a purple
//! cross and no line = strongly attacked). Two generic charts serve
//! parameter sweeps and paper reproductions: [`line_chart`] (named series
//! with distinct colours, markers and dashes; vertical markers),
//! [`bar_chart`] (a value per category and series, for axes of named
//! options such as a reading of the model) and [`heatmap`] (a value per
//! cell, a colour scale, overlay lines). [`label`]
//! turns scenario keys and result columns into axis words and says what
//! kind of range their axis needs.
//!
//! Every chart is a [`Chart`] value that renders in memory, to SVG text or
//! PNG bytes, with plotters; nothing here touches the file system. Text is
//! set in the embedded DejaVu Sans, so PNGs read the same on a machine
//! without fonts. Any input renders or returns a [`PlotError`]: NaN or
//! huge values, constant series, one step, no agents or no edges never
//! panic.
//!
//! ```
//! use rhgame::{Scenario, rolling};
//! let text = r#"
//! [graph]
//! n = 3
//! kind = "path"
//! weight = 0.2
//! [initial]
//! x = [1.0, 0.0, -1.0]
//! [attacker]
//! kappa = 1.0
//! rho = 1.0
//! beta = 0.5
//! beta_strong = 1.0
//! [defender]
//! kappa = 1.0
//! rho = 0.5
//! beta = 1.0
//! [game]
//! a = 1.0
//! b = 0.0
//! horizon = 2
//! steps = 5
//! "#;
//! let scenario = Scenario::from_toml_str(text, "example.toml").unwrap();
//! let run = rolling::simulate(&scenario, scenario.solver.build().as_ref(), &mut []).unwrap();
//! let svg = rhgame_plot::states_chart(&run, "3-agent path").svg().unwrap();
//! assert!(svg.contains("agent 1"));
//! let png = rhgame_plot::edges_chart(&scenario, &run, "edges").png().unwrap();
//! assert!(png.starts_with(b"\x89PNG"));
//! ```

use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;
use thiserror::Error;

mod bar;
mod heatmap;
mod labels;
mod line;
mod run;
mod style;

pub use bar::{BarChart, Bars};
pub use heatmap::{Heatmap, Overlay};
pub use labels::{Label, Scale, label};
pub use line::{LineChart, Marker, Series};
pub use run::{edges_chart, states_chart};

/// Why a chart could not be rendered.
#[derive(Debug, Error, Clone, PartialEq, Eq)]
pub enum PlotError {
    /// The embedded font could not be registered with plotters.
    #[error("cannot load the embedded DejaVu Sans font")]
    Font,
    /// The requested picture size is outside what can be drawn.
    #[error("a chart of {width}x{height} pixels cannot be drawn; use {min} to {max} pixels a side")]
    Size {
        /// The requested width.
        width: u32,
        /// The requested height.
        height: u32,
        /// The smallest side allowed.
        min: u32,
        /// The largest side allowed.
        max: u32,
    },
    /// The data given cannot form the chart (a heatmap whose values do not
    /// match its axes, say); the message says what is wrong.
    #[error("cannot plot: {0}")]
    Data(String),
    /// plotters failed while drawing.
    #[error("drawing failed: {0}")]
    Draw(String),
    /// The PNG encoder failed.
    #[error("PNG encoding failed: {0}")]
    Encode(String),
}

/// The default picture size in pixels (SVG user units or PNG pixels).
pub const DEFAULT_SIZE: (u32, u32) = (1000, 600);
/// The smallest side of a chart, in pixels.
pub const MIN_SIDE: u32 = 300;
/// The largest side of a chart, in pixels.
pub const MAX_SIDE: u32 = 8192;

/// A chart ready to render, with its size. Build one with
/// [`states_chart`], [`edges_chart`], [`line_chart`], [`bar_chart`],
/// [`heatmap`] or [`category_heatmap`].
#[derive(Clone, Debug, PartialEq)]
pub struct Chart {
    body: Body,
    width: u32,
    height: u32,
}

#[derive(Clone, Debug, PartialEq)]
enum Body {
    Line(LineChart),
    Bar(BarChart),
    Heatmap(Heatmap, heatmap::Categories),
    Edges(run::EdgeTimeline),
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
    fn new(body: Body, (width, height): (u32, u32)) -> Self {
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
            Body::Edges(spec) => run::draw_edges(root, spec),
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
