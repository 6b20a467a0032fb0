//! Pictures of decompositions: the demonstration in grey, the reproduction coloured by segment,
//! the decomposition points as dots. Drawn with plotters; text uses the font shipped in
//! `cli/assets`, so no system font library is needed.

use std::sync::Once;

use decomp_core::{Decomposition, Vec3};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::error::{CliError, CliResult};

static FONT: &[u8] = include_bytes!("../assets/DejaVuSansMono.ttf");
static REGISTER: Once = Once::new();

fn register_font() {
    REGISTER.call_once(|| {
        // The font is compiled in; it parses, or the test suite fails.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// Segment colours (Tableau 10).
pub const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// One picture: a demonstration and its decomposition, with a title.
pub struct Panel<'a> {
    /// Shown above the drawing.
    pub title: String,
    /// The input samples.
    pub demonstration: &'a [Vec3],
    /// The result to draw over them.
    pub result: &'a Decomposition,
}

/// Maps input coordinates (x, y) into a pixel box, keeping the aspect ratio, y upwards.
struct View {
    min: (f64, f64),
    scale: f64,
    offset: (f64, f64),
    height: f64,
}

impl View {
    fn fit(
        points: impl Iterator<Item = Vec3> + Clone,
        size: (u32, u32),
        top: u32,
        margin: u32,
    ) -> Self {
        let (mut x0, mut y0, mut x1, mut y1) = (
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        );
        for p in points {
            x0 = x0.min(p.x);
            y0 = y0.min(p.y);
            x1 = x1.max(p.x);
            y1 = y1.max(p.y);
        }
        let (w, h) = (
            (size.0 - 2 * margin) as f64,
            (size.1 - top - 2 * margin) as f64,
        );
        let (dx, dy) = ((x1 - x0).max(1e-12), (y1 - y0).max(1e-12));
        let scale = (w / dx).min(h / dy);
        View {
            min: (x0, y0),
            scale,
            offset: (
                margin as f64 + (w - dx * scale) / 2.0,
                (top + margin) as f64 + (h - dy * scale) / 2.0,
            ),
            height: dy * scale,
        }
    }

    fn px(&self, p: &Vec3) -> (i32, i32) {
        let x = self.offset.0 + (p.x - self.min.0) * self.scale;
        let y = self.offset.1 + self.height - (p.y - self.min.1) * self.scale;
        (x.round() as i32, y.round() as i32)
    }
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel<'_>,
) -> Result<(), String> {
    let size = area.dim_in_pixel();
    let r = panel.result;
    let all = panel.demonstration.iter().chain(&r.reproduction).copied();
    let view = View::fit(all, size, 28, 16);
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    area.draw(&PathElement::new(
        panel
            .demonstration
            .iter()
            .map(|p| view.px(p))
            .collect::<Vec<_>>(),
        RGBColor(200, 200, 200).stroke_width(6),
    ))
    .map_err(e)?;
    for (i, s) in r.segments.iter().enumerate() {
        let pts: Vec<(i32, i32)> = r.reproduction[s.start..=s.end]
            .iter()
            .map(|p| view.px(p))
            .collect();
        area.draw(&PathElement::new(
            pts,
            PALETTE[i % PALETTE.len()].stroke_width(2),
        ))
        .map_err(e)?;
    }
    for &k in &r.decomposition_points() {
        let c = view.px(&r.reproduction[k]);
        area.draw(&Circle::new(c, 3, WHITE.filled())).map_err(e)?;
        area.draw(&Circle::new(c, 3, BLACK.stroke_width(1)))
            .map_err(e)?;
    }
    area.draw(&Text::new(
        panel.title.clone(),
        (10, 8),
        ("sans-serif", 13).into_font().color(&BLACK),
    ))
    .map_err(e)?;
    Ok(())
}

/// Draws `panels` in a grid of `cols` columns, each `panel_size` pixels, into an SVG document.
pub fn svg(panels: &[Panel<'_>], cols: usize, panel_size: (u32, u32)) -> CliResult<String> {
    register_font();
    let cols = cols.clamp(1, panels.len().max(1));
    let rows = panels.len().div_ceil(cols).max(1);
    let size = (panel_size.0 * cols as u32, panel_size.1 * rows as u32);
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, size).into_drawing_area();
        let fail = |m: String| CliError::runtime(format!("drawing failed: {m}"));
        root.fill(&WHITE).map_err(|e| fail(e.to_string()))?;
        let areas = root.split_evenly((rows, cols));
        for (area, panel) in areas.iter().zip(panels) {
            draw_panel(area, panel).map_err(fail)?;
        }
        root.present().map_err(|e| fail(e.to_string()))?;
    }
    Ok(out)
}
