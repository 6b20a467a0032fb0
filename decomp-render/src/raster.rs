//! The same drawing calls painted into pixels with tiny-skia (anti-aliased), text from the
//! shipped font's glyph outlines, each glyph placed on one baseline.

use ab_glyph::{Font, PxScale, ScaleFont, point};
use tiny_skia::{
    FillRule, LineCap, LineJoin, Paint, PathBuilder, Pixmap, PremultipliedColorU8, Rect, Transform,
};

use crate::canvas::{Canvas, Stroke};
use crate::font::font;
use crate::{Colour, RenderError};

/// A canvas of pixels, white to begin with; [`RasterCanvas::into_rgb`] returns them.
pub struct RasterCanvas {
    pixmap: Pixmap,
}

fn paint(c: Colour) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(c.r, c.g, c.b, (c.alpha * 255.0).round() as u8);
    p.anti_alias = true;
    p
}

fn line(stroke: Stroke) -> tiny_skia::Stroke {
    tiny_skia::Stroke {
        width: stroke.width as f32,
        line_cap: LineCap::Round,
        line_join: LineJoin::Round,
        ..tiny_skia::Stroke::default()
    }
}

impl RasterCanvas {
    /// A white canvas of `size` pixels (each side 1 or more).
    pub fn new(size: (u32, u32)) -> Result<Self, RenderError> {
        let mut pixmap = Pixmap::new(size.0, size.1).ok_or(RenderError::Size {
            width: u64::from(size.0),
            height: u64::from(size.1),
        })?;
        pixmap.fill(tiny_skia::Color::WHITE);
        Ok(RasterCanvas { pixmap })
    }

    /// The pixels as RGB, row by row from the top.
    pub fn into_rgb(self) -> Vec<u8> {
        // The canvas is opaque everywhere (white beneath everything), so premultiplied colour is
        // the colour itself.
        let mut out = Vec::with_capacity(self.pixmap.data().len() / 4 * 3);
        for p in self.pixmap.data().chunks_exact(4) {
            out.extend_from_slice(&p[..3]);
        }
        out
    }

    /// Fills `path` and/or strokes its outline.
    fn paint_path(
        &mut self,
        path: &tiny_skia::Path,
        fill: Option<Colour>,
        outline: Option<Stroke>,
    ) {
        let at = Transform::identity();
        if let Some(c) = fill {
            self.pixmap
                .fill_path(path, &paint(c), FillRule::Winding, at, None);
        }
        if let Some(o) = outline {
            self.pixmap
                .stroke_path(path, &paint(o.colour), &line(o), at, None);
        }
    }

    fn blend(&mut self, (x, y): (i32, i32), c: Colour, coverage: f32) {
        let (w, h) = (self.pixmap.width() as i32, self.pixmap.height() as i32);
        if x < 0 || y < 0 || x >= w || y >= h {
            return;
        }
        let a = (coverage.min(1.0) * c.alpha).clamp(0.0, 1.0);
        let pixel = &mut self.pixmap.pixels_mut()[(y * w + x) as usize];
        let mix =
            |dst: u8, src: u8| (f32::from(dst) * (1.0 - a) + f32::from(src) * a).round() as u8;
        let (r, g, b) = (
            mix(pixel.red(), c.r),
            mix(pixel.green(), c.g),
            mix(pixel.blue(), c.b),
        );
        if let Some(p) = PremultipliedColorU8::from_rgba(r, g, b, 255) {
            *pixel = p;
        }
    }
}

impl Canvas for RasterCanvas {
    fn size(&self) -> (u32, u32) {
        (self.pixmap.width(), self.pixmap.height())
    }

    fn polyline(&mut self, points: &[(f64, f64)], stroke: Stroke) {
        let [first, rest @ ..] = points else { return };
        if rest.is_empty() {
            return;
        }
        let mut pb = PathBuilder::new();
        pb.move_to(first.0 as f32, first.1 as f32);
        for p in rest {
            pb.line_to(p.0 as f32, p.1 as f32);
        }
        if let Some(path) = pb.finish() {
            self.pixmap.stroke_path(
                &path,
                &paint(stroke.colour),
                &line(stroke),
                Transform::identity(),
                None,
            );
        }
    }

    fn circle(
        &mut self,
        (x, y): (f64, f64),
        radius: f64,
        fill: Option<Colour>,
        outline: Option<Stroke>,
    ) {
        if let Some(path) = PathBuilder::from_circle(x as f32, y as f32, radius as f32) {
            self.paint_path(&path, fill, outline);
        }
    }

    fn rect(
        &mut self,
        (x, y): (f64, f64),
        (w, h): (f64, f64),
        fill: Option<Colour>,
        outline: Option<Stroke>,
    ) {
        if let Some(r) = Rect::from_xywh(x as f32, y as f32, w as f32, h as f32) {
            self.paint_path(&PathBuilder::from_rect(r), fill, outline);
        }
    }

    fn text(&mut self, (x, y): (f64, f64), size: f64, colour: Colour, text: &str) {
        let Some(font) = font() else { return };
        let scaled = font.as_scaled(PxScale::from(size as f32));
        let baseline = y as f32 + scaled.ascent();
        let mut pen = x as f32;
        let mut previous = None;
        for c in text.chars() {
            let id = scaled.glyph_id(c);
            if let Some(p) = previous {
                pen += scaled.kern(p, id);
            }
            previous = Some(id);
            let glyph = id.with_scale_and_position(scaled.scale(), point(pen, baseline));
            if let Some(outline) = font.outline_glyph(glyph) {
                let b = outline.px_bounds();
                let mut ink = Vec::new();
                outline.draw(|gx, gy, coverage| ink.push((gx, gy, coverage)));
                for (gx, gy, coverage) in ink {
                    if coverage > 0.02 {
                        let at = (b.min.x as i32 + gx as i32, b.min.y as i32 + gy as i32);
                        self.blend(at, colour, coverage);
                    }
                }
            }
            pen += scaled.h_advance(id);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::BLACK;

    /// The lowest row with ink in columns [x0, x1) of an RGB buffer `w` wide.
    fn lowest_ink(buf: &[u8], w: usize, (x0, x1): (usize, usize)) -> Option<usize> {
        (0..buf.len() / (3 * w))
            .filter(|&y| (x0..x1).any(|x| buf[3 * (y * w + x)] < 128))
            .max()
    }

    #[test]
    fn a_period_sits_on_the_baseline_of_the_digits_beside_it() {
        let (w, h) = (60usize, 30usize);
        let mut c = RasterCanvas::new((w as u32, h as u32)).unwrap();
        c.text((2.0, 2.0), 11.0, BLACK, "0.5");
        let buf = c.into_rgb();
        let advance = crate::text_width(11.0, "0");
        let column = |k: f64| {
            (
                (2.0 + k * advance) as usize,
                (2.0 + (k + 1.0) * advance) as usize,
            )
        };
        let zero = lowest_ink(&buf, w, column(0.0)).expect("the 0 is drawn");
        let period = lowest_ink(&buf, w, column(1.0)).expect("the period is drawn");
        assert!(
            zero.abs_diff(period) <= 1,
            "0 ends on row {zero}, . on row {period}"
        );
    }

    #[test]
    fn a_line_inks_the_pixels_it_crosses_and_no_others() {
        let mut c = RasterCanvas::new((20, 20)).unwrap();
        c.polyline(&[(2.0, 10.0), (18.0, 10.0)], Stroke::new(BLACK, 2.0));
        let buf = c.into_rgb();
        let dark = |x: usize, y: usize| buf[3 * (y * 20 + x)] < 128;
        assert!(dark(10, 9) && dark(10, 10));
        assert!(!dark(10, 3) && !dark(10, 16));
    }
}
