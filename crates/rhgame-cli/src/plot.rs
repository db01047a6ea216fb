//! `rhgame plot DIR --x AXIS [--x2 AXIS] --y COLUMN`: a picture of a sweep.
//!
//! Reads `DIR/aggregate.csv` (one row per grid point: the axis values, then
//! `cases` and the mean, std, min and max of every result column). With one
//! axis it draws the mean of COLUMN against it, one line per combination of
//! the other axes; with two it draws a heatmap of the mean over both (the
//! other axes must then hold one value each). An axis whose values are not
//! all numbers (a reading of the model such as `model.attacker_ties`) is a
//! list of categories in the order of the sweep: on the horizontal axis of
//! lines it gives bars, one per combination of the other axes in each
//! category; on a heatmap, named rows or columns. Axes are labelled in words
//! ([`rhgame_plot::label`]) unless `--x-label` / `--y-label` say otherwise.
//! Writes `DIR/plot-COLUMN-vs-AXIS[-AXIS2].svg` and `.png`, or with `--out
//! FILE` the one file FILE in the format its extension names (`.svg`,
//! `.png` or `.pdf`); `--size`, `--dpi` and `--pdf` as for `rhgame run`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;
use rhgame_plot::{
    BarChart, Bars, Chart, Format, Heatmap, LineChart, Series, bar_chart, category_heatmap, heatmap, label, line_chart,
};

use rhgame::format::files;
use rhgame::sweep::results::{ResultTable, TableError};
use rhgame_lab::output::Output;

use crate::input::InputError;
use crate::stdout::outln;

/// Arguments of `rhgame plot`.
#[derive(Debug, Args)]
pub struct PlotArgs {
    /// A sweep's output directory (with aggregate.csv).
    dir: PathBuf,
    /// The axis on the horizontal axis (a sweep axis such as `game.a`).
    #[arg(long)]
    x: String,
    /// A second axis: draw a heatmap over (x, x2) instead of lines.
    #[arg(long)]
    x2: Option<String>,
    /// The result column to plot (its mean over initial states), e.g. `consensus`.
    #[arg(long)]
    y: String,
    /// Write only this file, as SVG, PNG or PDF by its extension (`.svg`,
    /// `.png`, `.pdf`); default: DIR/plot-COLUMN-vs-AXIS[-AXIS2].svg and
    /// .png (and .pdf with `--pdf`).
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    #[command(flatten)]
    pictures: crate::picture::PictureArgs,
    /// The title (default: the plotted column in words).
    #[arg(long, value_name = "TEXT")]
    title: Option<String>,
    /// The label of the horizontal axis (default: the axis in words, e.g.
    /// "utility weight a" for game.a).
    #[arg(long, value_name = "TEXT")]
    x_label: Option<String>,
    /// The label of the vertical axis: the plotted column for lines, the
    /// second axis for a heatmap (default: in words).
    #[arg(long, value_name = "TEXT")]
    y_label: Option<String>,
}

/// The picture format a file name's extension names, or a message naming
/// the formats there are.
fn format_of(path: &Path, flag: &str) -> Result<Format, InputError> {
    let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase());
    ext.as_deref().and_then(Format::from_extension).ok_or_else(|| {
        InputError(format!(
            "{flag} {}: {}; the file name must end in .svg, .png or .pdf, which decides the format",
            path.display(),
            ext.map_or_else(|| "no extension".to_string(), |e| format!("unknown picture format `.{e}`"))
        ))
    })
}

/// `DIR/aggregate.csv`, read by column name.
struct Table {
    /// The file, typed as [`rhgame::format`] describes it.
    file: ResultTable,
    /// The axis columns: the sweep's axis keys, then its derived keys.
    axes: Vec<String>,
}

/// `DIR/aggregate.csv` of a sweep directory, typed.
///
/// # Errors
/// [`InputError`] when the file cannot be read or is not an aggregate.
pub fn read_aggregate(dir: &Path) -> Result<ResultTable> {
    let path = dir.join(files::AGGREGATE);
    let cannot = |e: &dyn std::fmt::Display| {
        InputError(format!(
            "{}: cannot read the sweep's aggregate ({e}); is this a sweep output directory?",
            path.display()
        ))
    };
    let text = std::fs::File::open(&path).map_err(|e| cannot(&e))?;
    let file = ResultTable::read_aggregate(text, &path.display().to_string()).map_err(|e| match e {
        TableError::Csv(e) => anyhow::Error::from(e),
        columns @ TableError::Columns { .. } => InputError(columns.to_string()).into(),
    })?;
    Ok(file)
}

fn read(dir: &Path) -> Result<Table> {
    let file = read_aggregate(dir)?;
    let axes = file.point_columns().iter().map(|c| c.name.to_string()).collect();
    Ok(Table { file, axes })
}

impl Table {
    /// The cell of column `col` in row `row`.
    fn text(&self, row: usize, col: &str) -> &str {
        self.file.row(row).text(col).unwrap_or_default()
    }

    fn rows(&self) -> std::ops::Range<usize> {
        0..self.file.len()
    }

    /// `name`, when the file has such a column.
    fn column(&self, name: &str, what: &str) -> Result<String> {
        if self.file.column(name).is_some() {
            return Ok(name.to_string());
        }
        let valid: Vec<&str> = self.file.columns().iter().filter_map(|c| c.name.strip_suffix("_mean")).collect();
        Err(InputError(format!(
            "unknown {what} `{}`; the sweep has: {}",
            name.trim_end_matches("_mean"),
            valid.join(", ")
        ))
        .into())
    }

    fn axis(&self, name: &str, flag: &str) -> Result<String> {
        if !self.axes.iter().any(|a| a == name) {
            return Err(InputError(format!(
                "{flag}: `{name}` is not an axis of this sweep; its axes are: {}",
                self.axes.join(", ")
            ))
            .into());
        }
        self.column(name, "axis")
    }

    /// True when column `col` has one value for each combination of `by`.
    fn determined_by(&self, by: &[&str], col: &str) -> bool {
        let mut map: BTreeMap<Vec<&str>, &str> = BTreeMap::new();
        self.rows().all(|row| {
            let key: Vec<&str> = by.iter().map(|&b| self.text(row, b)).collect();
            *map.entry(key).or_insert(self.text(row, col)) == self.text(row, col)
        })
    }

    /// True when every value of column `col` is a number; otherwise the
    /// column is a list of categories.
    fn numeric(&self, col: &str) -> bool {
        self.file.rows().all(|row| row.number(col).is_some())
    }

    /// The distinct values of column `col` in the order of the rows (the
    /// order of the sweep's axis).
    fn categories(&self, col: &str) -> Vec<String> {
        let mut out: Vec<String> = Vec::new();
        for row in self.rows() {
            let value = self.text(row, col);
            if !out.iter().any(|v| v == value) {
                out.push(value.to_string());
            }
        }
        out
    }

    /// The positions of column `col` on a plot axis: its numbers, sorted
    /// and distinct, or for categories 0, 1, 2, ... with their names; and
    /// the position of each row.
    fn positions(&self, col: &str) -> Result<(Vec<f64>, Vec<String>, Vec<f64>)> {
        if self.numeric(col) {
            let at: Vec<f64> = self.rows().map(|r| self.number(r, col)).collect::<Result<_>>()?;
            let mut values = at.clone();
            values.sort_by(f64::total_cmp);
            values.dedup();
            return Ok((values, Vec::new(), at));
        }
        let names = self.categories(col);
        #[expect(clippy::cast_precision_loss, reason = "a small count of categories")]
        let index = |v: &str| names.iter().position(|n| n == v).unwrap_or(0) as f64;
        let at = self.rows().map(|row| index(self.text(row, col))).collect();
        #[expect(clippy::cast_precision_loss, reason = "a small count of categories")]
        let values = (0..names.len()).map(|i| i as f64).collect();
        Ok((values, names, at))
    }

    fn number(&self, row: usize, col: &str) -> Result<f64> {
        self.file.row(row).number(col).ok_or_else(|| {
            let text = self.text(row, col);
            InputError(format!("{}: `{text}` in column {col} is not a number", files::AGGREGATE)).into()
        })
    }
}

/// What one plot is made of: the table and its chosen columns, and the
/// words of its title and horizontal axis.
struct Request<'a> {
    args: &'a PlotArgs,
    table: Table,
    /// The `--x` column.
    first_col: String,
    /// The mean of the `--y` column.
    value_col: String,
    /// Its standard deviation over the initial states, when the file has it.
    std_col: Option<String>,
    /// The other axes (neither `--x` nor `--x2`).
    others: Vec<String>,
    title: String,
    x_label: String,
}

impl Request<'_> {
    /// The other axes that vary with x: derived columns that follow from x
    /// (such as b = 1 - a) do not split lines or bars.
    fn splitting(&self) -> Vec<&str> {
        self.others.iter().map(String::as_str).filter(|o| !self.table.determined_by(&[&self.first_col], o)).collect()
    }

    /// The legend key of `row`'s series: `h = 2, rho_A = 1` over `axes`.
    fn series_key(&self, axes: &[&str], row: usize) -> Vec<String> {
        axes.iter().map(|&o| format!("{} = {}", label(o).symbol, self.table.text(row, o))).collect()
    }

    fn y_label(&self) -> String {
        self.args.y_label.clone().unwrap_or_else(|| label(&self.args.y).text)
    }

    /// A heatmap of the mean over x and `x2_name`.
    fn heatmap(&self, x2_name: &str) -> Result<Chart> {
        let (table, first_col) = (&self.table, self.first_col.as_str());
        let second_col = table.axis(x2_name, "--x2")?;
        let second_col = second_col.as_str();
        // Every (x, x2) cell must be one grid point: another independent axis
        // would need a heatmap per value.
        let mut seen = std::collections::BTreeSet::new();
        for row in table.rows() {
            if !seen.insert((table.text(row, first_col), table.text(row, second_col))) {
                let varying: Vec<&str> = self
                    .others
                    .iter()
                    .map(String::as_str)
                    .filter(|o| !table.determined_by(&[first_col, second_col], o))
                    .collect();
                return Err(InputError(format!(
                    "a heatmap over {} and {x2_name} needs one grid point per cell, but {} also vary; sweep them in separate runs or plot lines",
                    self.args.x,
                    varying.join(", ")
                ))
                .into());
            }
        }
        let (xs, x_names, x_at) = table.positions(first_col)?;
        let (ys, y_names, y_at) = table.positions(second_col)?;
        let mut cells = BTreeMap::new();
        for row in table.rows() {
            cells.insert((x_at[row].to_bits(), y_at[row].to_bits()), table.number(row, &self.value_col)?);
        }
        let values = ys
            .iter()
            .map(|b| xs.iter().map(|a| cells.get(&(a.to_bits(), b.to_bits())).copied().unwrap_or(f64::NAN)).collect())
            .collect();
        let y_words = label(&self.args.y);
        let spec = Heatmap {
            title: self.title.clone(),
            x_label: self.x_label.clone(),
            y_label: self.args.y_label.clone().unwrap_or_else(|| label(x2_name).text),
            x: xs,
            y: ys,
            values,
            value_label: y_words.text,
            value_scale: y_words.scale,
            overlays: Vec::new(),
        };
        Ok(if x_names.is_empty() && y_names.is_empty() {
            heatmap(&spec)
        } else {
            category_heatmap(&spec, x_names, y_names)
        })
    }

    /// Categories along x: bars, one series per combination of the other
    /// axes.
    fn bars(&self) -> Result<Chart> {
        let table = &self.table;
        let splitting = self.splitting();
        let categories = table.categories(&self.first_col);
        let mut groups: BTreeMap<Vec<String>, Vec<f64>> = BTreeMap::new();
        for row in table.rows() {
            let slot = categories.iter().position(|c| c == table.text(row, &self.first_col)).unwrap_or(0);
            groups.entry(self.series_key(&splitting, row)).or_insert_with(|| vec![f64::NAN; categories.len()])[slot] =
                table.number(row, &self.value_col)?;
        }
        let series = groups.into_iter().map(|(key, values)| Bars::new(key.join(", "), values)).collect();
        Ok(bar_chart(&BarChart {
            title: self.title.clone(),
            x_label: self.x_label.clone(),
            y_label: self.y_label(),
            categories,
            series,
            y_scale: label(&self.args.y).scale,
        }))
    }

    /// Numbers along x: one line per combination of the other axes.
    fn lines(&self) -> Result<Chart> {
        let table = &self.table;
        let splitting = self.splitting();
        // Each point with its spread: the mean +- one standard deviation
        // over the initial states (aggregate.csv's `_std`), when there is one.
        let mut groups: BTreeMap<Vec<String>, Vec<(f64, f64, f64)>> = BTreeMap::new();
        for row in table.rows() {
            let std = match &self.std_col {
                Some(col) => table.number(row, col)?,
                None => f64::NAN,
            };
            let point = (table.number(row, &self.first_col)?, table.number(row, &self.value_col)?, std);
            groups.entry(self.series_key(&splitting, row)).or_default().push(point);
        }
        let y_words = label(&self.args.y);
        let series = groups
            .into_iter()
            .map(|(key, mut points)| {
                points.sort_by(|p, q| p.0.total_cmp(&q.0));
                let name = if key.is_empty() { y_words.symbol.clone() } else { key.join(", ") };
                let spread = points.iter().any(|p| p.2 > 0.0);
                let band =
                    if spread { points.iter().map(|&(_, y, sd)| (y - sd, y + sd)).collect() } else { Vec::new() };
                Series::new(name, points.into_iter().map(|(x, y, _)| (x, y)).collect()).with_band(band)
            })
            .collect();
        Ok(line_chart(&LineChart {
            title: self.title.clone(),
            x_label: self.x_label.clone(),
            y_label: self.y_label(),
            series,
            markers: Vec::new(),
            integer_x: label(&self.args.x).scale == rhgame_plot::Scale::Count,
            y_scale: y_words.scale,
            gradient: None,
        }))
    }
}

/// Draws the plot.
pub fn plot(args: &PlotArgs) -> Result<()> {
    let format = args.out.as_deref().map(|p| format_of(p, "--out")).transpose()?;
    let table = read(&args.dir)?;
    let first_col = table.axis(&args.x, "--x")?;
    let value_col = table.column(&format!("{}_mean", args.y), "result column")?;
    let others: Vec<String> = table
        .axes
        .iter()
        .filter(|a| **a != args.x && Some(*a) != args.x2.as_ref())
        .map(|a| table.axis(a, "axis"))
        .collect::<Result<_>>()?;
    let std_name = format!("{}_std", args.y);
    let std_col = table.file.column(&std_name).is_some().then_some(std_name);
    let banded = std_col.is_some() && args.x2.is_none() && table.numeric(&first_col);
    let over = if banded { "mean \u{b1} one std over initial states, shaded" } else { "mean over initial states" };
    let title = args.title.clone().unwrap_or_else(|| format!("{} ({over})", label(&args.y).text));
    let x_label = args.x_label.clone().unwrap_or_else(|| label(&args.x).text);
    let request = Request { args, table, first_col, value_col, std_col, others, title, x_label };
    let (chart, stem) = if let Some(x2_name) = &args.x2 {
        (request.heatmap(x2_name)?, format!("plot-{}-vs-{}-{}", args.y, args.x, x2_name))
    } else if request.table.numeric(&request.first_col) {
        (request.lines()?, format!("plot-{}-vs-{}", args.y, args.x))
    } else {
        (request.bars()?, format!("plot-{}-vs-{}", args.y, args.x))
    };
    write(args, format, &chart, &stem)
}

/// Writes `chart`: to `--out` in its format, or as `DIR/STEM.svg` and
/// `DIR/STEM.png` (and `DIR/STEM.pdf` with `--pdf`).
fn write(args: &PlotArgs, format: Option<Format>, chart: &Chart, stem: &str) -> Result<()> {
    let pictures = args.pictures.pictures();
    let chart = pictures.sized(chart.clone());
    let mut out = Output::default();
    let dir = if let (Some(path), Some(format)) = (&args.out, format) {
        let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        out.add(&name, pictures.render(&chart, format)?);
        path.parent().filter(|d| !d.as_os_str().is_empty()).map_or_else(|| PathBuf::from("."), Path::to_path_buf)
    } else {
        for format in pictures.formats(true) {
            out.add(&format!("{stem}.{}", format.extension()), pictures.render(&chart, format)?);
        }
        args.dir.clone()
    };
    for p in out.commit(&dir).context("writing the plot")? {
        outln!("wrote {}", p.display())?;
    }
    Ok(())
}
