//! `decomp eval --plot`: segments and retention against the size of each set, one line per
//! dataset and strategy.

use plotters::prelude::*;

use crate::error::{CliError, CliResult};
use crate::render::{PALETTE, register_font};

/// One point of the chart: a set of `size` primitives evaluated on a dataset.
#[derive(Debug, Clone)]
pub struct SizePoint {
    /// The line the point is on: the dataset, strategy and the set's family (its name without a
    /// trailing `-N`, so that `minjerk-7` and `minjerk-51`, or `uci-5` ... `uci-60`, make one).
    pub series: String,
    /// Number of primitives in the set.
    pub size: usize,
    /// Mean segments per trajectory.
    pub segments: f64,
    /// Retention, on labelled data.
    pub retention: Option<f64>,
}

/// What a panel shows of a point.
type Measure = fn(&SizePoint) -> Option<f64>;

fn err(e: impl std::fmt::Display) -> CliError {
    CliError::runtime(format!("drawing the chart: {e}"))
}

/// Two panels side by side, as SVG: mean segments (left) and retention (right) against the
/// number of primitives (log scale), a line per series, every set a dot.
///
/// A set's family: its name without a trailing `-N`.
pub fn sizes_svg(points: &[SizePoint]) -> CliResult<String> {
    register_font();
    let mut series: Vec<&str> = vec![];
    for p in points {
        if !series.contains(&p.series.as_str()) {
            series.push(&p.series);
        }
    }
    let max_size = points.iter().map(|p| p.size).max().unwrap_or(1).max(2) as f64;
    let min_size = points.iter().map(|p| p.size).min().unwrap_or(1).max(1) as f64;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1000, 420)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let panels = root.split_evenly((1, 2));
        let panel_specs: [(&str, Measure); 2] = [
            ("mean segments per trajectory", |p| Some(p.segments)),
            ("retention", |p| p.retention),
        ];
        for (area, (label, value)) in panels.iter().zip(panel_specs.iter()) {
            let values: Vec<f64> = points.iter().filter_map(value).collect();
            if values.is_empty() {
                continue;
            }
            let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let pad = ((hi - lo) * 0.1).max(0.01);
            let mut chart = ChartBuilder::on(area)
                .margin(12)
                .x_label_area_size(36)
                .y_label_area_size(52)
                .caption(*label, ("sans-serif", 16))
                .build_cartesian_2d(
                    (min_size / 1.3..max_size * 1.3).log_scale(),
                    (lo - pad)..(hi + pad),
                )
                .map_err(err)?;
            chart
                .configure_mesh()
                .light_line_style(WHITE)
                .x_desc("primitives in the set")
                .label_style(("sans-serif", 12))
                .draw()
                .map_err(err)?;
            for (k, s) in series.iter().enumerate() {
                let colour = PALETTE[k % PALETTE.len()];
                let mut line: Vec<(f64, f64)> = points
                    .iter()
                    .filter(|p| p.series == *s)
                    .filter_map(|p| value(p).map(|v| (p.size as f64, v)))
                    .collect();
                line.sort_by(|a, b| a.0.total_cmp(&b.0));
                chart
                    .draw_series(LineSeries::new(line.clone(), colour.stroke_width(2)))
                    .map_err(err)?
                    .label(*s)
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 16, y)], colour.stroke_width(2))
                    });
                chart
                    .draw_series(
                        line.iter()
                            .map(|&(x, y)| Circle::new((x, y), 4, colour.filled())),
                    )
                    .map_err(err)?;
            }
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::LowerLeft)
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .label_font(("sans-serif", 11))
                .draw()
                .map_err(err)?;
        }
        root.present().map_err(err)?;
    }
    Ok(svg)
}
