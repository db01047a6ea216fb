//! A chart ready to render ([`Chart`]), what it holds, its size and its
//! rendering in memory to SVG text (its notation typeset), PNG bytes at a
//! chosen resolution or a PDF, all with the embedded font; and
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
use crate::typeset;

/// The default picture size in pixels (SVG user units or PNG pixels).
pub const DEFAULT_SIZE: (u32, u32) = (1000, 600);
/// The smallest side of a chart, in pixels.
pub const MIN_SIDE: u32 = 300;
/// The largest side of a chart, in pixels.
pub const MAX_SIDE: u32 = 8192;
/// SVG units per inch (CSS pixels): a PNG at this resolution has one pixel
/// per unit.
pub const SVG_DPI: f64 = 96.0;
/// The lowest PNG resolution, in dots per inch.
pub const MIN_DPI: f64 = 10.0;
/// The highest PNG resolution, in dots per inch.
pub const MAX_DPI: f64 = 1200.0;
/// The largest side of a PNG, in pixels.
pub const MAX_PIXELS: u32 = 20_000;

/// A picture format: the chart's SVG, rasterised to PNG, or converted to
/// PDF.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// SVG text.
    Svg,
    /// A PNG image.
    Png,
    /// A one-page vector PDF.
    Pdf,
}

impl Format {
    /// Every format, in the order of their file extensions in messages.
    pub const ALL: [Format; 3] = [Format::Svg, Format::Png, Format::Pdf];

    /// The format a file extension names (`svg`, `png`, `pdf`, any case).
    #[must_use]
    pub fn from_extension(ext: &str) -> Option<Format> {
        Format::ALL.into_iter().find(|f| f.extension().eq_ignore_ascii_case(ext))
    }

    /// The file extension, without its dot.
    #[must_use]
    pub fn extension(self) -> &'static str {
        match self {
            Format::Svg => "svg",
            Format::Png => "png",
            Format::Pdf => "pdf",
        }
    }
}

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
    /// the sans-serif family, the notation of [`typeset`](crate::typeset)
    /// set with `<tspan>` subscripts and superscripts), so it is searchable
    /// and scales. One unit is one CSS pixel (1/96 inch).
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
        // Rectangles (cells, bands, colour-bar steps) are axis-aligned: drawn crisp, abutting ones show no
        // antialiased seam between them.
        Ok(typeset::typeset_svg(&out).replace("<rect ", "<rect shape-rendering=\"crispEdges\" "))
    }

    /// The chart as a PNG image (8-bit RGBA) of one pixel per SVG unit:
    /// [`Chart::png_at`] 96 dots per inch.
    ///
    /// # Errors
    /// As [`Chart::svg`], or [`PlotError::Encode`] if the encoder fails.
    pub fn png(&self) -> Result<Vec<u8>, PlotError> {
        self.png_at(SVG_DPI)
    }

    /// The chart as a PNG image at `dpi` dots per inch, the SVG rasterised
    /// (one SVG unit is 1/96 inch, so 300 dpi draws a 1000-unit-wide chart
    /// 3125 pixels wide). The PNG records its resolution.
    ///
    /// # Errors
    /// As [`Chart::svg`]; [`PlotError::Dpi`] for a resolution outside
    /// [`MIN_DPI`]..=[`MAX_DPI`] or a picture wider or taller than
    /// [`MAX_PIXELS`]; [`PlotError::Encode`] if the encoder fails.
    pub fn png_at(&self, dpi: f64) -> Result<Vec<u8>, PlotError> {
        self.check()?;
        let scale = self.scale(dpi)?;
        let tree = self.tree()?;
        #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "checked by `scale`")]
        let side = |units: u32| (f64::from(units) * scale).round().max(1.0) as u32;
        let mut pixmap = resvg::tiny_skia::Pixmap::new(side(self.width), side(self.height))
            .ok_or_else(|| PlotError::Encode("cannot allocate the picture".to_string()))?;
        pixmap.fill(resvg::tiny_skia::Color::WHITE);
        #[expect(clippy::cast_possible_truncation, reason = "a scale factor between 0.1 and 13")]
        let s = scale as f32;
        resvg::render(&tree, resvg::tiny_skia::Transform::from_scale(s, s), &mut pixmap.as_mut());
        png_with_dpi(&pixmap, dpi)
    }

    /// The chart as a one-page vector PDF, its text in the embedded font
    /// (subset), the page the SVG's size at 96 units per inch.
    ///
    /// # Errors
    /// As [`Chart::svg`], or [`PlotError::Encode`] if the conversion fails.
    pub fn pdf(&self) -> Result<Vec<u8>, PlotError> {
        let tree = self.tree()?;
        #[expect(clippy::cast_possible_truncation, reason = "96, exactly a float")]
        let page = svg2pdf::PageOptions { dpi: SVG_DPI as f32 };
        let pdf = svg2pdf::to_pdf(&tree, svg2pdf::ConversionOptions::default(), page)
            .map_err(|e| PlotError::Encode(format!("PDF: {e}")))?;
        Ok(sorted_resources(&pdf))
    }

    /// The chart in `format`, PNG at `dpi` dots per inch.
    ///
    /// # Errors
    /// As [`Chart::svg`], [`Chart::png_at`] or [`Chart::pdf`].
    pub fn render(&self, format: Format, dpi: f64) -> Result<Vec<u8>, PlotError> {
        match format {
            Format::Svg => Ok(self.svg()?.into_bytes()),
            Format::Png => self.png_at(dpi),
            Format::Pdf => self.pdf(),
        }
    }

    /// The SVG parsed for rasterising or converting, with the embedded font.
    fn tree(&self) -> Result<resvg::usvg::Tree, PlotError> {
        let svg = self.svg()?;
        let options = resvg::usvg::Options { fontdb: fonts(), ..resvg::usvg::Options::default() };
        resvg::usvg::Tree::from_str(&svg, &options).map_err(|e| PlotError::Draw(format!("reading the SVG back: {e}")))
    }

    /// Pixels per SVG unit at `dpi`, once `dpi` and the picture's pixel
    /// size are checked.
    fn scale(&self, dpi: f64) -> Result<f64, PlotError> {
        let scale = dpi / SVG_DPI;
        let pixels = f64::from(self.width.max(self.height)) * scale;
        if (MIN_DPI..=MAX_DPI).contains(&dpi) && pixels <= f64::from(MAX_PIXELS) {
            Ok(scale)
        } else {
            Err(PlotError::Dpi {
                dpi,
                width: self.width,
                height: self.height,
                min: MIN_DPI,
                max: MAX_DPI,
                pixels: MAX_PIXELS,
            })
        }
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

/// The fonts of rasterising and PDF: the embedded DejaVu Sans as
/// "sans-serif", loaded once per process.
fn fonts() -> std::sync::Arc<resvg::usvg::fontdb::Database> {
    static FONTS: OnceLock<std::sync::Arc<resvg::usvg::fontdb::Database>> = OnceLock::new();
    FONTS
        .get_or_init(|| {
            let mut db = resvg::usvg::fontdb::Database::new();
            db.load_font_data(dejavu::sans::regular().to_vec());
            db.set_sans_serif_family("DejaVu Sans");
            std::sync::Arc::new(db)
        })
        .clone()
}

/// `pdf` with the entries of its resource dictionaries in order of name.
/// svg2pdf lists a page's resources (`/xo3 12 0 R`, one per line) in the
/// order of a hash map, which differs from run to run; sorting each run of
/// such lines gives the same bytes every time, and since the lines are only
/// permuted every object keeps its offset, so the cross-reference table
/// stays right.
fn sorted_resources(pdf: &[u8]) -> Vec<u8> {
    fn is_entry(line: &[u8]) -> bool {
        let body = line.trim_ascii_start();
        let indented = body.len() < line.len();
        let Some(rest) = body.strip_prefix(b"/") else { return false };
        let parts: Vec<&[u8]> = rest.split(|&b| b == b' ').collect();
        indented
            && parts.len() == 4
            && parts[0].iter().all(u8::is_ascii_alphanumeric)
            && parts[1].iter().all(u8::is_ascii_digit)
            && !parts[1].is_empty()
            && parts[2] == b"0"
            && parts[3] == b"R"
    }
    let mut lines: Vec<&[u8]> = pdf.split(|&b| b == b'\n').collect();
    let mut i = 0;
    while i < lines.len() {
        let start = i;
        while i < lines.len() && is_entry(lines[i]) {
            i += 1;
        }
        if i - start > 1 {
            lines[start..i].sort_unstable();
        }
        i = i.max(start + 1);
    }
    lines.join(&b'\n')
}

/// `pixmap` as PNG bytes (RGBA), with a `pHYs` chunk recording `dpi`.
fn png_with_dpi(pixmap: &resvg::tiny_skia::Pixmap, dpi: f64) -> Result<Vec<u8>, PlotError> {
    let png = pixmap.encode_png().map_err(|e| PlotError::Encode(e.to_string()))?;
    // The chunks after the signature (8 bytes) and IHDR (25 bytes).
    let at = 33;
    if png.len() < at || &png[12..16] != b"IHDR" {
        return Err(PlotError::Encode("unexpected PNG layout".to_string()));
    }
    #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "dpi is checked to 10..=1200")]
    let per_metre = (dpi / 0.0254).round() as u32;
    let mut data = Vec::with_capacity(9);
    data.extend_from_slice(&per_metre.to_be_bytes());
    data.extend_from_slice(&per_metre.to_be_bytes());
    data.push(1);
    let mut chunk = Vec::with_capacity(21);
    chunk.extend_from_slice(&9_u32.to_be_bytes());
    chunk.extend_from_slice(b"pHYs");
    chunk.extend_from_slice(&data);
    chunk.extend_from_slice(&crc32(&chunk[4..]).to_be_bytes());
    let mut out = Vec::with_capacity(png.len() + chunk.len());
    out.extend_from_slice(&png[..at]);
    out.extend_from_slice(&chunk);
    out.extend_from_slice(&png[at..]);
    Ok(out)
}

/// The CRC-32 of a PNG chunk (ISO 3309, as the PNG specification gives it).
fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = 0xFFFF_FFFF_u32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 == 1 { 0xEDB8_8320 ^ (crc >> 1) } else { crc >> 1 };
        }
    }
    !crc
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
