//! A line chart: a line and dots per series, axes with ticks (linear or logarithmic), a key.
//! How `decomp eval --plot` draws segments and retention against set size, and how the
//! benchmark reports draw time against samples.

use crate::canvas::{Region, Stroke};
use crate::font::text_width;
use crate::picture::Picture;
use crate::{BLACK, Colour, PALETTE, WHITE};

/// One axis of a chart.
#[derive(Debug, Clone, Default)]
pub struct Axis {
    /// What the axis measures, written beside it.
    pub label: String,
    /// Logarithmic (base 10); values <= 0 are then left out.
    pub log: bool,
}

/// One line of a chart.
#[derive(Debug, Clone)]
pub struct Series {
    /// Its name in the key.
    pub name: String,
    /// Its points (x, y), joined in this order.
    pub points: Vec<(f64, f64)>,
}

/// A line chart, one panel; a slice of them is a picture of charts side by side.
///
/// ```
/// use decomp_render::{Axis, LineChart, Series, svg};
/// let chart = LineChart {
///     caption: "time".into(),
///     x: Axis { label: "samples".into(), log: true },
///     y: Axis { label: "seconds".into(), log: true },
///     series: vec![Series { name: "refined".into(), points: vec![(10.0, 0.001), (1000.0, 0.1)] }],
///     key: true,
/// };
/// let text = svg(&[chart][..], 1, (600, 400)).unwrap();
/// assert!(text.contains(">refined</text>") && text.contains(">1000</text>"));
/// ```
#[derive(Debug, Clone, Default)]
pub struct LineChart {
    /// Written above the chart (nothing when empty).
    pub caption: String,
    /// The horizontal axis.
    pub x: Axis,
    /// The vertical axis.
    pub y: Axis,
    /// The lines, coloured in turn from [`PALETTE`].
    pub series: Vec<Series>,
    /// Draws a key naming each series (upper left inside the axes).
    pub key: bool,
}

/// Where a value lands along an axis: `log10 v` or `v`.
fn scaled(v: f64, log: bool) -> f64 {
    if log { v.log10() } else { v }
}

/// The drawn range of values `lo..=hi`: a factor 1.3 beyond on a log axis, 5 % of the range (or
/// of the value, or 1) on a linear one.
fn padded((lo, hi): (f64, f64), log: bool) -> (f64, f64) {
    if log {
        (lo / 1.3, hi * 1.3)
    } else {
        let span = hi - lo;
        let pad = if span > 0.0 {
            0.05 * span
        } else {
            (0.05 * lo.abs()).max(1e-9)
        };
        (lo - pad, hi + pad)
    }
}

/// Tick values and the decimals their labels need: multiples of 1, 2 or 5 times a power of ten
/// (about six of them) on a linear axis; powers of ten on a log axis, with 2 and 5 times them
/// when fewer than two powers fall in the range.
fn ticks((lo, hi): (f64, f64), log: bool) -> Vec<(f64, usize)> {
    let decimals = |step: f64| (-step.log10().floor()).max(0.0) as usize;
    if log {
        let (a, b) = (lo.log10().ceil() as i32, hi.log10().floor() as i32);
        let mut out: Vec<(f64, usize)> = (a..=b)
            .map(|k| (10f64.powi(k), (-k).max(0) as usize))
            .collect();
        if out.len() < 2 {
            out = (a - 1..=b)
                .flat_map(|k| [1.0, 2.0, 5.0].map(|m| (m * 10f64.powi(k), (-k).max(0) as usize)))
                .filter(|&(v, _)| v >= lo && v <= hi)
                .collect();
        }
        return out;
    }
    let raw = (hi - lo) / 6.0;
    if !(raw.is_finite() && raw > 0.0) {
        return vec![];
    }
    let mag = 10f64.powf(raw.log10().floor());
    let step = mag
        * match raw / mag {
            n if n < 1.5 => 1.0,
            n if n < 3.5 => 2.0,
            n if n < 7.5 => 5.0,
            _ => 10.0,
        };
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last)
        .map(|k| (k as f64 * step, decimals(step)))
        .collect()
}

impl LineChart {
    fn range(&self, coordinate: fn(&(f64, f64)) -> f64, log: bool) -> Option<(f64, f64)> {
        let values = self.series.iter().flat_map(|s| &s.points).map(coordinate);
        let values = values.filter(|v| v.is_finite() && (!log || *v > 0.0));
        let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
        (lo <= hi).then(|| padded((lo, hi), log))
    }
}

const LABEL: f64 = 12.0;

impl Picture for [LineChart] {
    fn panels(&self) -> usize {
        self.len()
    }

    fn draw(&self, k: usize, area: &mut Region<'_>) {
        let chart = &self[k];
        let (w, h) = (f64::from(area.size().0), f64::from(area.size().1));
        let band = if chart.caption.is_empty() { 8.0 } else { 30.0 };
        if !chart.caption.is_empty() {
            let cw = text_width(16.0, &chart.caption);
            area.text(((w - cw) / 2.0, 6.0), 16.0, BLACK, &chart.caption);
        }
        area.text((8.0, band), LABEL, BLACK, &chart.y.label);
        let (left, right, top, bottom) = (72.0, w - 16.0, band + 22.0, h - 44.0);
        let (Some(xr), Some(yr)) = (
            chart.range(|p| p.0, chart.x.log),
            chart.range(|p| p.1, chart.y.log),
        ) else {
            return;
        };
        let along = |v: f64, (lo, hi): (f64, f64), log: bool, a: f64, b: f64| {
            let (lo, hi, v) = (scaled(lo, log), scaled(hi, log), scaled(v, log));
            a + (v - lo) / (hi - lo) * (b - a)
        };
        let px = |(x, y): (f64, f64)| {
            (
                along(x, xr, chart.x.log, left, right),
                along(y, yr, chart.y.log, bottom, top),
            )
        };
        let axis = Stroke::new(BLACK, 1.0);
        area.polyline(&[(left, top), (left, bottom), (right, bottom)], axis);
        for (v, d) in ticks(xr, chart.x.log) {
            let x = along(v, xr, chart.x.log, left, right);
            let label = format!("{v:.d$}");
            area.polyline(&[(x, bottom), (x, bottom + 5.0)], axis);
            area.text(
                (x - text_width(LABEL, &label) / 2.0, bottom + 7.0),
                LABEL,
                BLACK,
                &label,
            );
        }
        for (v, d) in ticks(yr, chart.y.log) {
            let y = along(v, yr, chart.y.log, bottom, top);
            let label = format!("{v:.d$}");
            area.polyline(&[(left - 5.0, y), (left, y)], axis);
            area.text(
                (left - 8.0 - text_width(LABEL, &label), y - 7.0),
                LABEL,
                BLACK,
                &label,
            );
        }
        let xw = text_width(LABEL, &chart.x.label);
        area.text(
            ((left + right - xw) / 2.0, h - 20.0),
            LABEL,
            BLACK,
            &chart.x.label,
        );
        let keep = |&&(x, y): &&(f64, f64)| {
            x.is_finite() && y.is_finite() && (!chart.x.log || x > 0.0) && (!chart.y.log || y > 0.0)
        };
        for (i, s) in chart.series.iter().enumerate() {
            let colour = PALETTE[i % PALETTE.len()];
            let pts: Vec<(f64, f64)> = s.points.iter().filter(keep).map(|&p| px(p)).collect();
            area.polyline(&pts, Stroke::new(colour, 2.0));
            for &p in &pts {
                area.circle(p, 4.0, Some(colour), None);
            }
        }
        if chart.key && !chart.series.is_empty() {
            let row = 18.0;
            let names = chart.series.iter().map(|s| text_width(LABEL, &s.name));
            let bw = 16.0 + 8.0 + names.fold(0.0, f64::max) + 16.0;
            let bh = row * chart.series.len() as f64 + 8.0;
            let (x0, y0) = (left + 10.0, top + 6.0);
            area.rect(
                (x0, y0),
                (bw, bh),
                Some(WHITE.with_alpha(0.8)),
                Some(Stroke::new(BLACK, 1.0)),
            );
            for (i, s) in chart.series.iter().enumerate() {
                let y = y0 + 4.0 + row * i as f64;
                let colour: Colour = PALETTE[i % PALETTE.len()];
                area.polyline(
                    &[(x0 + 8.0, y + row / 2.0), (x0 + 24.0, y + row / 2.0)],
                    Stroke::new(colour, 2.0),
                );
                area.text((x0 + 32.0, y + 2.0), LABEL, BLACK, &s.name);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_ticks_are_round_numbers_inside_the_range() {
        let t = ticks((0.13, 0.97), false);
        assert_eq!(t.first().unwrap().0, 0.2);
        assert!(t.iter().all(|&(v, d)| (0.13..=0.97).contains(&v) && d == 1));
        assert_eq!(ticks((0.0, 0.0), false), vec![]);
    }

    #[test]
    fn log_ticks_are_powers_of_ten_or_one_two_five() {
        let t: Vec<f64> = ticks((5.0, 20000.0), true).iter().map(|t| t.0).collect();
        assert_eq!(t, vec![10.0, 100.0, 1000.0, 10000.0]);
        let t: Vec<f64> = ticks((3.0, 60.0), true).iter().map(|t| t.0).collect();
        assert_eq!(t, vec![5.0, 10.0, 20.0, 50.0]);
    }
}
