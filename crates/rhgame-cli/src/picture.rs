//! The picture options shared by `rhgame run` and `rhgame plot`: the
//! charts' size (`--size`), the PNG resolution (`--dpi`) and vector PDFs
//! beside the SVGs (`--pdf`), validated once into [`Pictures`].

use clap::Args;
use rhgame_plot::{Chart, Format, MAX_DPI, MAX_SIDE, MIN_DPI, MIN_SIDE, SVG_DPI};

/// The picture options of the command line.
#[derive(Debug, Args)]
pub struct PictureArgs {
    /// The size of every chart, WIDTHxHEIGHT in SVG units (1/96 inch;
    /// PNG pixels at 96 dpi), each side from 300 to 8192 (default: each
    /// chart's own).
    #[arg(long, value_name = "WxH", value_parser = parse_size)]
    size: Option<(u32, u32)>,
    /// The resolution of the PNGs, in dots per inch, from 10 to 1200
    /// (default 96: one pixel per SVG unit; 300 for print).
    #[arg(long, value_name = "DPI", value_parser = parse_dpi)]
    dpi: Option<f64>,
    /// Also write every chart as a vector PDF (one page each, its text in
    /// the embedded font).
    #[arg(long)]
    pdf: bool,
}

/// The picture options, checked.
#[derive(Clone, Copy, Debug)]
pub struct Pictures {
    /// Every chart at this size, when given.
    pub size: Option<(u32, u32)>,
    /// The PNG resolution.
    pub dpi: f64,
    /// PDFs too.
    pub pdf: bool,
}

impl Default for Pictures {
    fn default() -> Self {
        Pictures { size: None, dpi: SVG_DPI, pdf: false }
    }
}

impl PictureArgs {
    /// The options, checked by their parsers.
    pub fn pictures(&self) -> Pictures {
        Pictures { size: self.size, dpi: self.dpi.unwrap_or(SVG_DPI), pdf: self.pdf }
    }

    /// True when `--dpi` was given.
    pub fn dpi_given(&self) -> bool {
        self.dpi.is_some()
    }
}

impl Pictures {
    /// `chart` at the size asked for.
    pub fn sized(&self, chart: Chart) -> Chart {
        match self.size {
            Some((w, h)) => chart.with_size(w, h),
            None => chart,
        }
    }

    /// The formats to write beside the SVG: PNG when `png`, PDF when asked.
    pub fn formats(&self, png: bool) -> Vec<Format> {
        let mut formats = vec![Format::Svg];
        if png {
            formats.push(Format::Png);
        }
        if self.pdf {
            formats.push(Format::Pdf);
        }
        formats
    }

    /// `chart` (already sized) rendered in `format`.
    ///
    /// # Errors
    /// The chart cannot be drawn at this size and resolution.
    pub fn render(&self, chart: &Chart, format: Format) -> Result<Vec<u8>, rhgame_plot::PlotError> {
        chart.render(format, self.dpi)
    }
}

/// Parses `--size`: `WIDTHxHEIGHT`, whole numbers from [`MIN_SIDE`] to
/// [`MAX_SIDE`].
pub fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let bad = || format!("`--size` must be WIDTHxHEIGHT such as 1200x700, found \"{text}\"");
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    let side = |s: &str| s.trim().parse::<u32>().map_err(|_| bad());
    let (w, h) = (side(w)?, side(h)?);
    for (name, v) in [("width", w), ("height", h)] {
        if !(MIN_SIDE..=MAX_SIDE).contains(&v) {
            return Err(format!("`--size` {name} must be from {MIN_SIDE} to {MAX_SIDE}, found {v} in \"{text}\""));
        }
    }
    Ok((w, h))
}

/// Parses `--dpi`: a number from [`MIN_DPI`] to [`MAX_DPI`].
pub fn parse_dpi(text: &str) -> Result<f64, String> {
    let value: f64 = text.trim().parse().map_err(|_| format!("`--dpi` `{text}` is not a number"))?;
    if !(MIN_DPI..=MAX_DPI).contains(&value) {
        return Err(format!("`--dpi` must be from {MIN_DPI} to {MAX_DPI} dots per inch, found {text}"));
    }
    Ok(value)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_and_resolutions_are_checked() {
        assert_eq!(parse_size("1200x700"), Ok((1200, 700)));
        assert_eq!(parse_size("400X300"), Ok((400, 300)));
        for bad in ["1200", "x700", "12.5x700", "1200x", "axb"] {
            assert!(parse_size(bad).unwrap_err().contains("WIDTHxHEIGHT"), "{bad}");
        }
        assert!(parse_size("200x700").unwrap_err().contains("width must be from 300 to 8192, found 200"));
        assert!(parse_size("700x9000").unwrap_err().contains("height"));
        assert_eq!(parse_dpi("300"), Ok(300.0));
        assert!(parse_dpi("5").unwrap_err().contains("from 10 to 1200"));
        assert!(parse_dpi("NaN").unwrap_err().contains("from 10"));
        assert!(parse_dpi("lots").unwrap_err().contains("not a number"));
    }
}
