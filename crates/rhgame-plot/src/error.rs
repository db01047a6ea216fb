//! Why a chart could not be rendered: the one error of the crate, which
//! every chart returns rather than panic.

use thiserror::Error;

/// Why a chart could not be rendered.
#[derive(Debug, Error, Clone, PartialEq)]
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
    /// The PNG resolution asked for is outside what can be drawn.
    #[error(
        "a {width}x{height} chart at {dpi} dpi cannot be drawn; use {min} to {max} dpi, and at most {pixels} pixels a side"
    )]
    Dpi {
        /// The resolution asked for, in dots per inch.
        dpi: f64,
        /// The chart's width in SVG units.
        width: u32,
        /// The chart's height in SVG units.
        height: u32,
        /// The lowest resolution allowed.
        min: f64,
        /// The highest resolution allowed.
        max: f64,
        /// The largest side of a picture, in pixels.
        pixels: u32,
    },
    /// The PNG or PDF encoder failed.
    #[error("encoding failed: {0}")]
    Encode(String),
}
