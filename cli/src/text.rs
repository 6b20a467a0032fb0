//! Text in pictures. SVG gets `<text>` elements (plotters'); PNG and GIF frames get glyphs
//! rasterised here with ab_glyph, each placed on one baseline. With plotters 0.3.7's bitmap text,
//! the names in decomp's PNGs showed `.` raised above the digits around them ("0·50"); plotters
//! positions each glyph from its own pixel bounds (`style/font/ab_glyph.rs`), which is the
//! likely cause.

use std::cell::Cell;

use ab_glyph::{Font, FontRef, PxScale, ScaleFont, point};
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::render::FONT;

thread_local! {
    /// Whether the picture being drawn on this thread is a bitmap.
    static RASTER: Cell<bool> = const { Cell::new(false) };
}

/// Runs `f` with text drawn as glyphs (for bitmap backends).
pub fn rasterised<T>(f: impl FnOnce() -> T) -> T {
    let before = RASTER.with(|r| r.replace(true));
    let out = f();
    RASTER.with(|r| r.set(before));
    out
}

/// Draws `text` with its top-left corner at `pos`, `size` pixels high, in `colour`.
pub fn draw_text<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    pos: (i32, i32),
    size: f64,
    colour: RGBColor,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    if !RASTER.with(Cell::get) {
        let font = ("sans-serif", size).into_font().color(&colour);
        return area.draw(&Text::new(text.to_string(), pos, font));
    }
    let Ok(font) = FontRef::try_from_slice(FONT) else {
        return Ok(());
    };
    let scaled = font.as_scaled(PxScale::from(size as f32));
    let baseline = pos.1 as f32 + scaled.ascent();
    let mut x = pos.0 as f32;
    let mut previous = None;
    for c in text.chars() {
        let id = scaled.glyph_id(c);
        if let Some(p) = previous {
            x += scaled.kern(p, id);
        }
        previous = Some(id);
        let glyph = id.with_scale_and_position(scaled.scale(), point(x, baseline));
        if let Some(outline) = font.outline_glyph(glyph) {
            let b = outline.px_bounds();
            let mut pixels = Vec::new();
            outline.draw(|gx, gy, coverage| pixels.push((gx, gy, coverage)));
            for (gx, gy, coverage) in pixels {
                if coverage > 0.02 {
                    let at = (b.min.x as i32 + gx as i32, b.min.y as i32 + gy as i32);
                    area.draw_pixel(at, &colour.mix(f64::from(coverage.min(1.0))))?;
                }
            }
        }
        x += scaled.h_advance(id);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The lowest row with ink in columns [x0, x1) of an RGB buffer `w` wide.
    fn lowest_ink(buf: &[u8], w: usize, (x0, x1): (usize, usize)) -> Option<usize> {
        (0..buf.len() / (3 * w))
            .filter(|&y| (x0..x1).any(|x| buf[3 * (y * w + x)] < 128))
            .max()
    }

    #[test]
    fn a_period_sits_on_the_baseline_of_the_digits_beside_it() {
        crate::render::register_font();
        let (w, h) = (60usize, 30usize);
        let mut buf = vec![0u8; w * h * 3];
        {
            let root =
                BitMapBackend::with_buffer(&mut buf, (w as u32, h as u32)).into_drawing_area();
            root.fill(&WHITE).unwrap();
            rasterised(|| draw_text(&root, "0.5", (2, 2), 11.0, BLACK)).unwrap();
        }
        let font = FontRef::try_from_slice(FONT).unwrap();
        let advance = font
            .as_scaled(PxScale::from(11.0))
            .h_advance(font.glyph_id('0'));
        let column = |k: f32| {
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
}
