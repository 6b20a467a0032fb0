//! SVG written directly: every position to 1/100 pixel, so that a dense trajectory draws as a
//! smooth line, and text in the shipped font's family.

use std::fmt::Write;

use crate::canvas::{Canvas, Mark, Stroke};
use crate::font::{FAMILY, ascent};
use crate::{Colour, WHITE};

/// A canvas that writes an SVG document; [`SvgCanvas::finish`] returns it.
pub struct SvgCanvas {
    out: String,
    size: (u32, u32),
    /// Whether marked shapes carry `data-segment`, `data-primitive` and `tabindex` (the hooks
    /// of a report's detail view).
    hooks: bool,
    /// The segments whose first shape has been written: a segment drawn again (in another
    /// view of 3D data) carries `data-also` instead, so that each segment has one hooked shape.
    hooked: std::collections::HashSet<usize>,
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
        SvgCanvas {
            out,
            size,
            hooks: false,
            hooked: std::collections::HashSet::new(),
        }
    }

    /// A canvas like [`SvgCanvas::new`] whose marked shapes carry hooks for scripts and tests:
    /// `data-segment="K"` (K from 0, in the picture's order of segments), `data-primitive` and
    /// `tabindex="0"` (so that a keyboard can focus each segment). A segment is hooked once: its
    /// shapes in the other views of a 3D picture carry `data-also="K"`.
    ///
    /// ```
    /// use decomp_render::{BLACK, Canvas, Mark, SvgCanvas, Stroke};
    /// let mut c = SvgCanvas::with_hooks((100, 50));
    /// let mark = Mark { segment: 0, primitive: "arc", title: "arc: samples 0-9" };
    /// c.marked_polyline(&[(10.0, 10.0), (90.0, 40.0)], Stroke::new(BLACK, 2.0), &mark);
    /// let svg = c.finish();
    /// assert!(svg.contains(r#"data-segment="0" data-primitive="arc""#));
    /// assert!(svg.contains("<title>arc: samples 0-9</title>"));
    /// ```
    pub fn with_hooks(size: (u32, u32)) -> Self {
        SvgCanvas {
            hooks: true,
            ..SvgCanvas::new(size)
        }
    }

    /// The attributes and the closing of a marked shape `tag` (its `<title>` inside).
    fn close_marked(&mut self, tag: &str, mark: Option<&Mark<'_>>) {
        match mark {
            Some(m) => {
                if self.hooks && self.hooked.insert(m.segment) {
                    let _ = write!(
                        self.out,
                        " data-segment=\"{}\" data-primitive=\"{}\" tabindex=\"0\"",
                        m.segment,
                        escape(m.primitive)
                    );
                } else if self.hooks {
                    let _ = write!(self.out, " data-also=\"{}\"", m.segment);
                }
                let _ = writeln!(self.out, "><title>{}</title></{tag}>", escape(m.title));
            }
            None => self.out.push_str("/>\n"),
        }
    }

    fn line(&mut self, points: &[(f64, f64)], stroke: Stroke, mark: Option<&Mark<'_>>) {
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
        self.close_marked("polyline", mark);
    }

    fn round(
        &mut self,
        (x, y): (f64, f64),
        radius: f64,
        fill: Option<Colour>,
        outline: Option<Stroke>,
        mark: Option<&Mark<'_>>,
    ) {
        let _ = write!(
            self.out,
            "<circle cx=\"{}\" cy=\"{}\" r=\"{}\"{}",
            decimal(x),
            decimal(y),
            decimal(radius),
            fill_and_outline(fill, outline)
        );
        self.close_marked("circle", mark);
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

    fn marked_polyline(&mut self, points: &[(f64, f64)], stroke: Stroke, mark: &Mark<'_>) {
        self.line(points, stroke, Some(mark));
    }

    fn circle(
        &mut self,
        centre: (f64, f64),
        radius: f64,
        fill: Option<Colour>,
        outline: Option<Stroke>,
    ) {
        self.round(centre, radius, fill, outline, None);
    }

    fn marked_circle(
        &mut self,
        centre: (f64, f64),
        radius: f64,
        fill: Option<Colour>,
        outline: Option<Stroke>,
        mark: &Mark<'_>,
    ) {
        self.round(centre, radius, fill, outline, Some(mark));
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
