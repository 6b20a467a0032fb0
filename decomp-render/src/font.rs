//! The one font of every picture, shipped in `assets/` (DejaVu Sans Mono, see its licence
//! there), so that no system font library is needed and an SVG's text and a PNG's text have the
//! same metrics.

use std::sync::OnceLock;

use ab_glyph::{Font, FontRef, PxScale, ScaleFont};

/// The font file's bytes.
pub static FONT: &[u8] = include_bytes!("../assets/DejaVuSansMono.ttf");

/// The family name SVG text asks for, with a generic fallback.
pub(crate) const FAMILY: &str = "DejaVu Sans Mono, monospace";

/// The parsed font. The file is compiled in; it parses, or every picture test fails.
pub(crate) fn font() -> Option<&'static FontRef<'static>> {
    static PARSED: OnceLock<Option<FontRef<'static>>> = OnceLock::new();
    PARSED
        .get_or_init(|| FontRef::try_from_slice(FONT).ok())
        .as_ref()
}

/// The width of `text` drawn `size` pixels high (em size), pixels: the glyphs' advances and
/// kerning.
pub fn text_width(size: f64, text: &str) -> f64 {
    let Some(font) = font() else {
        return 0.6 * size * text.chars().count() as f64;
    };
    let scaled = font.as_scaled(PxScale::from(size as f32));
    let mut width = 0.0f32;
    let mut previous = None;
    for c in text.chars() {
        let id = scaled.glyph_id(c);
        if let Some(p) = previous {
            width += scaled.kern(p, id);
        }
        width += scaled.h_advance(id);
        previous = Some(id);
    }
    f64::from(width)
}

/// The distance from the top of a line of text to its baseline, pixels.
pub fn ascent(size: f64) -> f64 {
    font().map_or(0.8 * size, |f| {
        f64::from(f.as_scaled(PxScale::from(size as f32)).ascent())
    })
}

/// The height of a line of text (ascent plus descent), pixels.
pub fn line_height(size: f64) -> f64 {
    font().map_or(size, |f| {
        let s = f.as_scaled(PxScale::from(size as f32));
        f64::from(s.ascent() - s.descent())
    })
}
