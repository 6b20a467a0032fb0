//! `decomp chart`: a line chart of two columns of a CSV table (one line per value of a series
//! column), as SVG - how the benchmark reports draw time against samples.

use std::collections::BTreeMap;
use std::path::PathBuf;

use clap::Args;
use plotters::prelude::*;

use crate::error::{CliError, CliResult, display};
use crate::io::{outln, read_text, write_atomic};
use crate::render::{PALETTE, register_font};

/// `decomp chart` arguments.
#[derive(Debug, Clone, Args)]
#[command(after_help = "Examples:
  decomp chart docs/scaling.csv --x samples --y seconds --series series --log --svg scaling.svg
  decomp chart results/summary.csv --x samples --y segments --svg segments.svg")]
pub struct ChartArgs {
    /// A CSV table with a header row.
    pub table: PathBuf,
    /// The column drawn along x (numbers).
    #[arg(long)]
    pub x: String,
    /// The column drawn along y (numbers).
    #[arg(long)]
    pub y: String,
    /// A column whose values each get a line of their own (one line when omitted).
    #[arg(long)]
    pub series: Option<String>,
    /// Logarithmic axes (both); rows with values <= 0 are then left out.
    #[arg(long)]
    pub log: bool,
    /// Writes the chart as SVG here (`-` for stdout).
    #[arg(long, value_name = "PATH")]
    pub svg: PathBuf,
}

type Lines = BTreeMap<String, Vec<(f64, f64)>>;

/// Reads the table's lines: (x, y) per series, in the order of the rows.
fn read_lines(args: &ChartArgs) -> CliResult<(Lines, Vec<String>)> {
    let text = read_text(&args.table)?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    let bad = |m: String| CliError::in_file(&args.table, m);
    let mut reader = csv::ReaderBuilder::new().from_reader(text.as_bytes());
    let header: Vec<String> = reader
        .headers()
        .map_err(|e| bad(e.to_string()))?
        .iter()
        .map(str::to_string)
        .collect();
    let column = |name: &str| {
        header.iter().position(|h| h == name).ok_or_else(|| {
            bad(format!(
                "no `{name}` column; the columns are {}",
                header.join(", ")
            ))
        })
    };
    let (cx, cy) = (column(&args.x)?, column(&args.y)?);
    let cs = args.series.as_deref().map(column).transpose()?;
    let mut lines = Lines::new();
    let mut order = Vec::new();
    for (k, record) in reader.records().enumerate() {
        let record = record.map_err(|e| bad(e.to_string()))?;
        let line = k + 2;
        let number = |c: usize, name: &str| -> CliResult<f64> {
            let v = record.get(c).unwrap_or("");
            v.trim()
                .parse::<f64>()
                .map_err(|_| bad(format!("line {line}: `{name}` is `{v}`, not a number")))
        };
        let (x, y) = (number(cx, &args.x)?, number(cy, &args.y)?);
        if !(x.is_finite() && y.is_finite()) || (args.log && (x <= 0.0 || y <= 0.0)) {
            continue;
        }
        let name = cs.map_or(String::new(), |c| record.get(c).unwrap_or("").to_string());
        if !lines.contains_key(&name) {
            order.push(name.clone());
        }
        lines.entry(name).or_default().push((x, y));
    }
    if lines.is_empty() {
        return Err(bad("no row to draw".into()));
    }
    Ok((lines, order))
}

fn err(e: impl std::fmt::Display) -> CliError {
    CliError::runtime(format!("drawing the chart: {e}"))
}

/// The chart as SVG: a line and dots per series, in the order they first appear.
fn chart_svg(args: &ChartArgs, lines: &Lines, order: &[String]) -> CliResult<String> {
    register_font();
    let all = || lines.values().flatten();
    let range = |f: fn(&(f64, f64)) -> f64| {
        let lo = all().map(f).fold(f64::INFINITY, f64::min);
        let hi = all().map(f).fold(f64::NEG_INFINITY, f64::max);
        (lo, hi)
    };
    let ((x0, x1), (y0, y1)) = (range(|p| p.0), range(|p| p.1));
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (760, 480)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut builder = ChartBuilder::on(&root);
        builder
            .margin(16)
            .x_label_area_size(40)
            .y_label_area_size(64);
        macro_rules! draw {
            ($chart:expr) => {{
                let mut chart = $chart.map_err(err)?;
                chart
                    .configure_mesh()
                    .light_line_style(WHITE)
                    .x_desc(args.x.as_str())
                    .y_desc(args.y.as_str())
                    .label_style(("sans-serif", 12))
                    .draw()
                    .map_err(err)?;
                for (k, name) in order.iter().enumerate() {
                    let colour = PALETTE[k % PALETTE.len()];
                    let points = lines[name].clone();
                    chart
                        .draw_series(LineSeries::new(points.clone(), colour.stroke_width(2)))
                        .map_err(err)?
                        .label(name.as_str())
                        .legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + 16, y)], colour.stroke_width(2))
                        });
                    chart
                        .draw_series(points.iter().map(|&p| Circle::new(p, 4, colour.filled())))
                        .map_err(err)?;
                }
                if args.series.is_some() {
                    chart
                        .configure_series_labels()
                        .position(SeriesLabelPosition::UpperLeft)
                        .background_style(WHITE.mix(0.8))
                        .border_style(BLACK)
                        .label_font(("sans-serif", 12))
                        .draw()
                        .map_err(err)?;
                }
            }};
        }
        if args.log {
            draw!(builder.build_cartesian_2d(
                (x0 / 1.5..x1 * 1.5).log_scale(),
                (y0 / 1.5..y1 * 1.5).log_scale()
            ));
        } else {
            let pad = |lo: f64, hi: f64| ((hi - lo) * 0.05).max(1e-9);
            let (px, py) = (pad(x0, x1), pad(y0, y1));
            draw!(builder.build_cartesian_2d(x0 - px..x1 + px, y0 - py..y1 + py));
        }
        root.present().map_err(err)?;
    }
    Ok(svg)
}

/// Runs `decomp chart`.
pub fn run(args: &ChartArgs) -> CliResult {
    let (lines, order) = read_lines(args)?;
    let svg = chart_svg(args, &lines, &order)?;
    write_atomic(&args.svg, svg.as_bytes())?;
    if args.svg != std::path::Path::new("-") {
        outln!("picture: {}", display(&args.svg));
    }
    Ok(())
}
