//! Pictures of decompositions: the demonstration in grey, the reproduction coloured by segment,
//! the decomposition points as dots, optionally the primitives' names and the brush. Drawn with
//! plotters into SVG, PNG or GIF; text uses the font shipped in `cli/assets`, so no system font
//! library is needed.

use std::cell::RefCell;
use std::sync::Once;

use decomp_core::DecompositionRecord;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::error::{CliError, CliResult};

pub static FONT: &[u8] = include_bytes!("../assets/DejaVuSansMono.ttf");
static REGISTER: Once = Once::new();

/// Makes the shipped font the "sans-serif" family of plotters (once per process).
pub fn register_font() {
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

/// Colour of the ring drawn at a rest.
const REST: RGBColor = RGBColor(90, 90, 90);

/// Stroke width of a segment's reproduction, pixels. Tests find segments by it.
pub const SEGMENT_WIDTH: u32 = 2;
/// Stroke width of the demonstration, pixels.
const DEMONSTRATION_WIDTH: u32 = 6;

/// What to draw besides the demonstration, the reproduction and the decomposition points.
#[derive(Debug, Clone, Copy, Default)]
pub struct Style {
    /// Writes each segment's primitive name at its middle.
    pub names: bool,
    /// Shades the brush band (width w) around the reproduction.
    pub brush: bool,
    /// The view of 3D data.
    pub view: crate::projection::View3,
    /// Draws y downwards (tablets' and screens' convention).
    pub flip_y: bool,
}

/// One picture: the strokes of a demonstration and their decompositions, with a title. Each
/// record must carry its demonstration samples.
pub struct Panel<'a> {
    /// Shown above the drawing.
    pub title: String,
    /// One record per stroke.
    pub strokes: &'a [DecompositionRecord],
    /// Extras.
    pub style: Style,
}

/// Output picture size limits, pixels.
pub const MAX_SIDE: u32 = 8192;

/// Maps input coordinates (x, y) into a pixel box, keeping the aspect ratio, y upwards.
pub struct View {
    min: (f64, f64),
    scale: f64,
    offset: (f64, f64),
    height: f64,
}

impl View {
    /// The view that fits `points` into `size` below a title band of `top` pixels.
    pub fn fit<'p>(
        points: impl Iterator<Item = &'p [f64]>,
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
            x0 = x0.min(p[0]);
            y0 = y0.min(p[1]);
            x1 = x1.max(p[0]);
            y1 = y1.max(p[1]);
        }
        if !(x0.is_finite() && y0.is_finite() && x1.is_finite() && y1.is_finite()) {
            (x0, y0, x1, y1) = (0.0, 0.0, 1.0, 1.0);
        }
        let w = size.0.saturating_sub(2 * margin).max(1) as f64;
        let h = size.1.saturating_sub(top + 2 * margin).max(1) as f64;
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

    /// Pixels per input unit.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// The exact pixel position of an input point (fractions of a pixel kept).
    pub fn exact(&self, p: &[f64]) -> (f64, f64) {
        let x = self.offset.0 + (p[0] - self.min.0) * self.scale;
        let y = self.offset.1 + self.height - (p[1] - self.min.1) * self.scale;
        (x, y)
    }

    /// The pixel of an input point.
    pub fn px(&self, p: &[f64]) -> (i32, i32) {
        let (x, y) = self.exact(p);
        (x.round() as i32, y.round() as i32)
    }
}

type DrawResult = Result<(), String>;

/// A polyline's points in exact pixel positions.
type ExactLine = Vec<(f64, f64)>;

thread_local! {
    /// While [`svg`] draws: the exact pixel positions of every [`polyline`], in drawing order.
    static EXACT: RefCell<Option<Vec<ExactLine>>> = const { RefCell::new(None) };
}

/// Draws a polyline through pixel positions that keep their fractions. plotters places points
/// on whole pixels; in an SVG, [`svg`] afterwards writes these exact positions (to 1/100 pixel)
/// into the polyline, so that a dense, slightly noisy trajectory draws as a smooth line rather
/// than a staircase. Bitmaps are drawn on whole pixels anyway.
pub fn polyline<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    points: Vec<(f64, f64)>,
    style: ShapeStyle,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let rounded: Vec<(i32, i32)> = points
        .iter()
        .map(|&(x, y)| (x.round() as i32, y.round() as i32))
        .collect();
    EXACT.with(|exact| {
        if let Some(list) = exact.borrow_mut().as_mut() {
            let (bx, by) = area.get_base_pixel();
            let (bx, by) = (f64::from(bx), f64::from(by));
            list.push(points.iter().map(|&(x, y)| (x + bx, y + by)).collect());
        }
    });
    area.draw(&PathElement::new(rounded, style))
}

/// A pixel position with at most two decimals and no trailing zeros.
fn decimal(v: f64) -> String {
    let s = format!("{v:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}

/// The whole-pixel point list of one `points="..."` attribute.
fn whole_points(attr: &str) -> Option<Vec<(i64, i64)>> {
    attr.split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',')?;
            Some((x.parse().ok()?, y.parse().ok()?))
        })
        .collect()
}

/// Rewrites the polylines of an SVG drawn by plotters with the exact positions recorded by
/// [`polyline`]: each recorded line replaces the next polyline whose whole-pixel points are
/// exactly its points rounded (so a polyline drawn otherwise is never touched).
fn exact_polylines(svg: &str, exact: &[ExactLine]) -> String {
    const KEY: &str = " points=\"";
    let mut out = String::with_capacity(svg.len() + svg.len() / 2);
    let mut rest = svg;
    let mut lines = exact.iter().peekable();
    while let Some(at) = rest.find(KEY) {
        let start = at + KEY.len();
        let Some(len) = rest[start..].find('"') else {
            break;
        };
        out.push_str(&rest[..start]);
        let attr = &rest[start..start + len];
        let matches = |line: &ExactLine| {
            whole_points(attr).is_some_and(|whole| {
                whole.len() == line.len()
                    && whole
                        .iter()
                        .zip(line)
                        .all(|(w, p)| w.0 == p.0.round() as i64 && w.1 == p.1.round() as i64)
            })
        };
        match lines.peek() {
            Some(line) if matches(line) => {
                for (x, y) in line.iter() {
                    out.push_str(&decimal(*x));
                    out.push(',');
                    out.push_str(&decimal(*y));
                    out.push(' ');
                }
                lines.next();
            }
            _ => out.push_str(attr),
        }
        rest = &rest[start + len..];
    }
    out.push_str(rest);
    out
}

fn draw_panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, panel: &Panel<'_>) -> DrawResult {
    let size = area.dim_in_pixel();
    let all = panel.strokes.iter().flat_map(|r| {
        r.demonstration
            .iter()
            .chain(&r.reproduction)
            .map(Vec::as_slice)
    });
    let view = View::fit(all, size, 28, 16);
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let line = |pts: &[Vec<f64>]| pts.iter().map(|p| view.exact(p)).collect::<Vec<_>>();
    for r in panel.strokes {
        polyline(
            area,
            line(&r.demonstration),
            RGBColor(200, 200, 200).stroke_width(DEMONSTRATION_WIDTH),
        )
        .map_err(e)?;
    }
    if panel.style.brush {
        for r in panel.strokes {
            let width = ((r.brush * view.scale()).round() as u32).clamp(1, 400);
            polyline(
                area,
                line(&r.reproduction),
                RGBColor(255, 221, 120).mix(0.5).stroke_width(width),
            )
            .map_err(e)?;
        }
    }
    let mut colour = 0;
    for r in panel.strokes {
        for s in &r.segments {
            if s.kind() == decomp_core::KindLabel::Dot {
                // A stroke of one sample: a dot of the segment's colour.
                if let Some(p) = r.reproduction.first() {
                    let c = PALETTE[colour % PALETTE.len()];
                    area.draw(&Circle::new(view.px(p), 4, c.filled()))
                        .map_err(e)?;
                }
                colour += 1;
                continue;
            }
            let end = s.end.min(r.reproduction.len().saturating_sub(1));
            if s.kind() == decomp_core::KindLabel::Rest {
                // A rest: a grey ring where the trajectory stays still.
                if let Some(p) = r.reproduction.get(s.start) {
                    area.draw(&Circle::new(view.px(p), 7, REST.stroke_width(2)))
                        .map_err(e)?;
                }
                continue;
            }
            let pts = line(&r.reproduction[s.start.min(end)..=end]);
            polyline(
                area,
                pts,
                PALETTE[colour % PALETTE.len()].stroke_width(SEGMENT_WIDTH),
            )
            .map_err(e)?;
            colour += 1;
        }
    }
    for r in panel.strokes.iter().filter(|r| r.samples > 1) {
        for &k in &r.decomposition_points {
            let Some(p) = r.reproduction.get(k) else {
                continue;
            };
            let c = view.px(p);
            area.draw(&Circle::new(c, 3, WHITE.filled())).map_err(e)?;
            area.draw(&Circle::new(c, 3, BLACK.stroke_width(1)))
                .map_err(e)?;
        }
    }
    if panel.style.names {
        draw_names(area, panel, &view, size).map_err(e)?;
    }
    let font = ("sans-serif", 13).into_font().color(&BLACK);
    let title = fitted(area, &panel.title, &font, size.0.saturating_sub(20)).map_err(e)?;
    crate::text::draw_text(area, &title, (10, 8), 13.0, BLACK).map_err(e)?;
    Ok(())
}

/// `text` shortened from the left (a path's folders go first), with `...` in front, until it is
/// at most `width` pixels wide.
fn fitted<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    font: &TextStyle<'_>,
    width: u32,
) -> Result<String, DrawingAreaErrorKind<DB::ErrorType>> {
    if area.estimate_text_size(text, font)?.0 <= width {
        return Ok(text.to_string());
    }
    // The input's folders first: `data/uci/a_01.csv | ...` becomes `.../a_01.csv | ...`.
    let (head, tail) = text.split_once(" | ").unwrap_or((text, ""));
    let text = match head.rsplit_once(['/', '\\']) {
        Some((_, name)) if tail.is_empty() => format!(".../{name}"),
        Some((_, name)) => format!(".../{name} | {tail}"),
        None => text.to_string(),
    };
    if area.estimate_text_size(&text, font)?.0 <= width {
        return Ok(text);
    }
    let chars: Vec<char> = text.chars().collect();
    for skip in 1..chars.len() {
        let short: String = std::iter::once('.')
            .chain(std::iter::repeat_n('.', 2))
            .chain(chars[skip..].iter().copied())
            .collect();
        if area.estimate_text_size(&short, font)?.0 <= width {
            return Ok(short);
        }
    }
    Ok(String::new())
}

/// A label's box in pixels: left, top, right, bottom.
type LabelBox = (i32, i32, i32, i32);

fn overlaps(a: LabelBox, b: LabelBox) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

/// Each segment's primitive name beside its middle: at the first of four places around the
/// point (above right, below right, above left, below left) where it stays inside the panel and
/// clear of the title and of the names placed before it; a name with no such place is left out.
fn draw_names<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel<'_>,
    view: &View,
    size: (u32, u32),
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let font = ("sans-serif", 11).into_font().color(&RGBColor(60, 60, 60));
    let (w_max, h_max) = (size.0 as i32, size.1 as i32);
    // The title band is taken.
    let mut placed: Vec<LabelBox> = vec![(0, 0, w_max, 26)];
    for r in panel.strokes {
        for s in &r.segments {
            let Some(p) = r.reproduction.get((s.start + s.end) / 2) else {
                continue;
            };
            let (x, y) = view.px(p);
            let (w, h) = area.estimate_text_size(&s.primitive, &font)?;
            let (w, h) = (w as i32, h as i32);
            let spots = [
                (x + 4, y - 4 - h),
                (x + 4, y + 4),
                (x - 4 - w, y - 4 - h),
                (x - 4 - w, y + 4),
            ];
            let free = spots
                .into_iter()
                .map(|(l, t)| (l, t, l + w, t + h))
                .find(|b| {
                    b.0 >= 0
                        && b.1 >= 0
                        && b.2 <= w_max
                        && b.3 <= h_max
                        && !placed.iter().any(|q| overlaps(*b, *q))
                });
            if let Some(b) = free {
                crate::text::draw_text(area, &s.primitive, (b.0, b.1), 11.0, RGBColor(60, 60, 60))?;
                placed.push(b);
            }
        }
    }
    Ok(())
}

/// The size of a grid of `count` panels in `cols` columns, checked against [`MAX_SIDE`].
fn grid(
    count: usize,
    cols: usize,
    panel_size: (u32, u32),
) -> CliResult<(usize, usize, (u32, u32))> {
    let cols = cols.clamp(1, count.max(1));
    let rows = count.div_ceil(cols).max(1);
    let w = u64::from(panel_size.0) * cols as u64;
    let h = u64::from(panel_size.1) * rows as u64;
    if panel_size.0 < 64 || panel_size.1 < 64 || w > u64::from(MAX_SIDE) || h > u64::from(MAX_SIDE)
    {
        return Err(CliError::input(format!(
            "picture size {w}x{h} pixels: each side must lie in 64..={MAX_SIDE}"
        )));
    }
    Ok((rows, cols, (w as u32, h as u32)))
}

fn draw_all<DB: DrawingBackend, P: Picture + ?Sized>(
    root: DrawingArea<DB, Shift>,
    (rows, cols): (usize, usize),
    picture: &P,
) -> CliResult {
    let fail = |m: String| CliError::runtime(format!("drawing failed: {m}"));
    root.fill(&WHITE).map_err(|e| fail(e.to_string()))?;
    let areas = root.split_evenly((rows, cols));
    for (k, area) in areas.iter().enumerate().take(picture.panels()) {
        picture.draw(k, area).map_err(fail)?;
    }
    root.present().map_err(|e| fail(e.to_string()))
}

/// Something drawn as a grid of panels.
pub trait Picture {
    /// Number of panels.
    fn panels(&self) -> usize;
    /// Draws panel `k`.
    fn draw<DB: DrawingBackend>(&self, k: usize, area: &DrawingArea<DB, Shift>) -> DrawResult;
}

impl Picture for [Panel<'_>] {
    fn panels(&self) -> usize {
        self.len()
    }

    fn draw<DB: DrawingBackend>(&self, k: usize, area: &DrawingArea<DB, Shift>) -> DrawResult {
        let panel = &self[k];
        let three_d = panel.strokes.iter().any(|r| r.dim == 3);
        if !three_d && !panel.style.flip_y {
            return draw_panel(area, panel);
        }
        // 3D: each view labelled, side by side; 2D with y flipped: one view.
        let views = if three_d {
            panel.style.view.views()
        } else {
            vec![crate::projection::View3::Xy]
        };
        let areas = area.split_evenly((1, views.len()));
        for (i, (v, sub)) in views.iter().zip(&areas).enumerate() {
            let strokes = v.records(panel.strokes, panel.style.flip_y);
            let title = match (three_d, i) {
                (false, _) => format!("{} (y down)", panel.title),
                (true, 0) => format!("{} - {}", panel.title, v.label()),
                (true, _) => v.label().to_string(),
            };
            draw_panel(
                sub,
                &Panel {
                    title,
                    strokes: &strokes,
                    style: panel.style,
                },
            )?;
        }
        Ok(())
    }
}

/// Draws `picture` in a grid of `cols` columns, each `panel_size` pixels, as an SVG document.
pub fn svg<P: Picture + ?Sized>(
    picture: &P,
    cols: usize,
    panel_size: (u32, u32),
) -> CliResult<String> {
    register_font();
    let (rows, cols, size) = grid(picture.panels(), cols, panel_size)?;
    let mut out = String::new();
    EXACT.with(|exact| *exact.borrow_mut() = Some(Vec::new()));
    let drawn = {
        let root = SVGBackend::with_string(&mut out, size).into_drawing_area();
        draw_all(root, (rows, cols), picture)
    };
    let exact = EXACT
        .with(|exact| exact.borrow_mut().take())
        .unwrap_or_default();
    drawn?;
    Ok(exact_polylines(&out, &exact))
}

/// Draws `picture` like [`svg`] into an RGB buffer; returns it with its size.
pub fn rgb<P: Picture + ?Sized>(
    picture: &P,
    cols: usize,
    panel_size: (u32, u32),
) -> CliResult<(Vec<u8>, (u32, u32))> {
    register_font();
    let (rows, cols, size) = grid(picture.panels(), cols, panel_size)?;
    let mut buf = vec![0u8; size.0 as usize * size.1 as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut buf, size).into_drawing_area();
        crate::text::rasterised(|| draw_all(root, (rows, cols), picture))?;
    }
    Ok((buf, size))
}

/// Draws `picture` like [`svg`] as a PNG file's bytes.
pub fn png<P: Picture + ?Sized>(
    picture: &P,
    cols: usize,
    panel_size: (u32, u32),
) -> CliResult<Vec<u8>> {
    let (buf, size) = rgb(picture, cols, panel_size)?;
    encode_png(&buf, size)
}

/// Encodes an RGB buffer as PNG.
pub fn encode_png(rgb: &[u8], size: (u32, u32)) -> CliResult<Vec<u8>> {
    let fail = |e: png::EncodingError| CliError::runtime(format!("PNG encoding failed: {e}"));
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, size.0, size.1);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut w = enc.write_header().map_err(fail)?;
        w.write_image_data(rgb).map_err(fail)?;
        w.finish().map_err(fail)?;
    }
    Ok(out)
}

/// Encodes RGB frames of one size as an endlessly looping GIF, `delay_ms` per frame.
pub fn encode_gif(frames: &[Vec<u8>], size: (u32, u32), delay_ms: u32) -> CliResult<Vec<u8>> {
    let fail = |e: gif::EncodingError| CliError::runtime(format!("GIF encoding failed: {e}"));
    let (w, h) = (
        u16::try_from(size.0)
            .map_err(|_| CliError::input("GIF frames are at most 65535 pixels wide"))?,
        u16::try_from(size.1)
            .map_err(|_| CliError::input("GIF frames are at most 65535 pixels high"))?,
    );
    let mut out = Vec::new();
    {
        let mut enc = gif::Encoder::new(&mut out, w, h, &[]).map_err(fail)?;
        enc.set_repeat(gif::Repeat::Infinite).map_err(fail)?;
        for rgb in frames {
            // Speed 10: a coarse palette is plenty for a few flat colours.
            let mut frame = gif::Frame::from_rgb_speed(w, h, rgb, 10);
            frame.delay = u16::try_from(delay_ms / 10).unwrap_or(u16::MAX);
            enc.write_frame(&frame).map_err(fail)?;
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polylines_get_their_exact_positions() {
        let svg = r#"<svg><polyline fill="none" points="10,20 11,21 "/><polyline points="1,1 2,2 "/><circle cx="3" cy="4"/></svg>"#;
        let exact = vec![vec![(10.25, 19.5), (11.0, 21.126)]];
        let out = exact_polylines(svg, &exact);
        assert!(out.contains(r#"points="10.25,19.5 11,21.13 ""#), "{out}");
        // The second polyline was not recorded: untouched.
        assert!(out.contains(r#"points="1,1 2,2 ""#), "{out}");
        assert!(out.ends_with(r#"<circle cx="3" cy="4"/></svg>"#));
    }

    #[test]
    fn a_polyline_that_does_not_round_to_the_record_is_left_alone() {
        let svg = r#"<polyline points="10,20 11,21 "/>"#;
        let exact = vec![vec![(12.2, 19.5), (11.0, 21.0)]];
        assert_eq!(exact_polylines(svg, &exact), svg);
    }

    #[test]
    fn decimals_are_short() {
        assert_eq!(decimal(3.0), "3");
        assert_eq!(decimal(3.10), "3.1");
        assert_eq!(decimal(-0.001), "0");
        assert_eq!(decimal(12.346), "12.35");
    }
}
