//! SVG written directly: every position to 1/100 pixel, so that a dense trajectory draws as a
//! smooth line, and text in the shipped font's family.

use std::fmt::Write;

use crate::canvas::{Canvas, Stroke};
use crate::font::{FAMILY, ascent};
use crate::{Colour, WHITE};

/// A canvas that writes an SVG document; [`SvgCanvas::finish`] returns it.
pub struct SvgCanvas {
    out: String,
    size: (u32, u32),
}

/// A number with at most two decimals and no trailing zeros (`-0` written `0`).
pub(crate) fn decimal(v: f64) -> String {
    let s = format!("{v:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}

/// `text` with the characters XML gives a meaning escaped.
pub(crate) fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

fn paint(kind: &str, c: Colour) -> String {
    if c.alpha < 1.0 {
        format!(
            " {kind}=\"{}\" {kind}-opacity=\"{}\"",
            c.hex(),
            decimal(f64::from(c.alpha))
        )
    } else {
        format!(" {kind}=\"{}\"", c.hex())
    }
}

fn fill_and_outline(fill: Option<Colour>, outline: Option<Stroke>) -> String {
    let mut s = fill.map_or(" fill=\"none\"".to_string(), |c| paint("fill", c));
    if let Some(o) = outline {
        s += &paint("stroke", o.colour);
        s += &format!(" stroke-width=\"{}\"", decimal(o.width));
    }
    s
}

impl SvgCanvas {
    /// A white canvas of `size` pixels.
    pub fn new(size: (u32, u32)) -> Self {
        let (w, h) = size;
        let mut out = format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">\n"
        );
        let _ = writeln!(
            out,
            "<rect width=\"{w}\" height=\"{h}\"{}/>",
            paint("fill", WHITE)
        );
        SvgCanvas { out, size }
    }

    fn line(&mut self, points: &[(f64, f64)], stroke: Stroke, name: Option<&str>) {
        if points.len() < 2 {
            return;
        }
        let mut pts = String::with_capacity(points.len() * 14);
        for (k, &(x, y)) in points.iter().enumerate() {
            if k > 0 {
                pts.push(' ');
            }
            pts += &decimal(x);
            pts.push(',');
            pts += &decimal(y);
        }
        let _ = write!(
            self.out,
            "<polyline fill=\"none\"{} stroke-width=\"{}\" stroke-linejoin=\"round\" stroke-linecap=\"round\" points=\"{pts}\"",
            paint("stroke", stroke.colour),
            decimal(stroke.width)
        );
        match name {
            Some(n) => {
                let _ = writeln!(self.out, "><title>{}</title></polyline>", escape(n));
            }
            None => self.out.push_str("/>\n"),
        }
    }

    /// The document.
    pub fn finish(mut self) -> String {
        self.out.push_str("</svg>\n");
        self.out
    }
}

impl Canvas for SvgCanvas {
    fn size(&self) -> (u32, u32) {
        self.size
    }

    fn polyline(&mut self, points: &[(f64, f64)], stroke: Stroke) {
        self.line(points, stroke, None);
    }

    fn named_polyline(&mut self, points: &[(f64, f64)], stroke: Stroke, name: &str) {
        self.line(points, stroke, Some(name));
    }

    fn circle(
        &mut self,
        (x, y): (f64, f64),
        radius: f64,
        fill: Option<Colour>,
        outline: Option<Stroke>,
    ) {
        let _ = writeln!(
            self.out,
            "<circle cx=\"{}\" cy=\"{}\" r=\"{}\"{}/>",
            decimal(x),
            decimal(y),
            decimal(radius),
            fill_and_outline(fill, outline)
        );
    }

    fn rect(
        &mut self,
        (x, y): (f64, f64),
        (w, h): (f64, f64),
        fill: Option<Colour>,
        outline: Option<Stroke>,
    ) {
        let _ = writeln!(
            self.out,
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"{}/>",
            decimal(x),
            decimal(y),
            decimal(w),
            decimal(h),
            fill_and_outline(fill, outline)
        );
    }

    fn text(&mut self, (x, y): (f64, f64), size: f64, colour: Colour, text: &str) {
        let _ = writeln!(
            self.out,
            "<text x=\"{}\" y=\"{}\" font-family=\"{FAMILY}\" font-size=\"{}\"{} xml:space=\"preserve\">{}</text>",
            decimal(x),
            decimal(y + ascent(size)),
            decimal(size),
            paint("fill", colour),
            escape(text)
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimals_are_short() {
        assert_eq!(decimal(3.0), "3");
        assert_eq!(decimal(3.10), "3.1");
        assert_eq!(decimal(-0.001), "0");
        assert_eq!(decimal(12.346), "12.35");
    }

    #[test]
    fn translucent_paint_says_its_opacity() {
        let mut c = SvgCanvas::new((10, 10));
        c.polyline(
            &[(0.0, 0.0), (1.0, 1.0)],
            Stroke::new(WHITE.with_alpha(0.5), 3.0),
        );
        c.circle((1.0, 1.0), 2.0, None, Some(Stroke::new(crate::BLACK, 1.0)));
        let s = c.finish();
        assert!(
            s.contains("stroke=\"#FFFFFF\" stroke-opacity=\"0.5\" stroke-width=\"3\""),
            "{s}"
        );
        assert!(s.contains("fill=\"none\" stroke=\"#000000\""), "{s}");
        assert!(s.ends_with("</svg>\n"));
    }
}
