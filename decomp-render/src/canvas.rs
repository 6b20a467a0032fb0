//! The surface pictures are drawn on, and the part of it one panel owns.

use crate::Colour;
use crate::simplify::{self, simplified};

/// A line's colour and width, pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stroke {
    /// Colour and opacity.
    pub colour: Colour,
    /// Width, pixels.
    pub width: f64,
}

impl Stroke {
    /// A stroke of `colour`, `width` pixels wide.
    pub const fn new(colour: Colour, width: f64) -> Self {
        Stroke { colour, width }
    }
}

/// A surface to draw on, in pixels: x to the right, y downwards, (0, 0) the top-left corner.
/// Positions keep their fractions. Lines have round joins and caps.
///
/// Two surfaces implement it, [`crate::SvgCanvas`] and [`crate::RasterCanvas`]; a drawing made
/// of these calls looks the same on both.
///
/// ```
/// use decomp_render::{BLACK, Canvas, SvgCanvas, Stroke};
/// let mut c = SvgCanvas::new((100, 50));
/// c.polyline(&[(10.0, 10.0), (90.5, 40.25)], Stroke::new(BLACK, 2.0));
/// c.text((4.0, 2.0), 10.0, BLACK, "a < b");
/// let svg = c.finish();
/// assert!(svg.contains(r#"points="10,10 90.5,40.25""#) && svg.contains("a &lt; b"));
/// ```
pub trait Canvas {
    /// Width and height, pixels.
    fn size(&self) -> (u32, u32);
    /// A line through `points` (fewer than two points draw nothing).
    fn polyline(&mut self, points: &[(f64, f64)], stroke: Stroke);
    /// A circle of `radius` around `centre`, filled and/or outlined.
    fn circle(
        &mut self,
        centre: (f64, f64),
        radius: f64,
        fill: Option<Colour>,
        outline: Option<Stroke>,
    );
    /// A rectangle from `corner` (top left), `size` pixels, filled and/or outlined.
    fn rect(
        &mut self,
        corner: (f64, f64),
        size: (f64, f64),
        fill: Option<Colour>,
        outline: Option<Stroke>,
    );
    /// `text` in the shipped font, `size` pixels (em), its line's top-left corner at `top_left`.
    fn text(&mut self, top_left: (f64, f64), size: f64, colour: Colour, text: &str);

    /// A [`Canvas::polyline`] that draws what `mark` names (a segment): an SVG shows the
    /// mark's title when the pointer rests on the line (a `<title>`), and with hooks
    /// ([`crate::SvgCanvas::with_hooks`]) carries its segment number and primitive; pixels
    /// cannot.
    fn marked_polyline(&mut self, points: &[(f64, f64)], stroke: Stroke, mark: &Mark<'_>) {
        let _ = mark;
        self.polyline(points, stroke);
    }

    /// A [`Canvas::circle`] that draws what `mark` names (a rest, a dot), as
    /// [`Canvas::marked_polyline`] marks a line.
    fn marked_circle(
        &mut self,
        centre: (f64, f64),
        radius: f64,
        fill: Option<Colour>,
        outline: Option<Stroke>,
        mark: &Mark<'_>,
    ) {
        let _ = mark;
        self.circle(centre, radius, fill, outline);
    }
}

/// What a marked shape draws: a segment of a result, or a primitive of a gallery.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Mark<'a> {
    /// The segment's number in the picture, from 0 in the order of the strokes' segments (a
    /// gallery's primitive's index).
    pub segment: usize,
    /// The primitive's name (`rest` for a rest).
    pub primitive: &'a str,
    /// What the pointer shows: the name, or a line of what the segment is.
    pub title: &'a str,
}

/// The part of a canvas one panel of a picture owns: drawing calls in the panel's own pixels
/// (its top-left corner (0, 0)), moved to its place on the canvas.
pub struct Region<'c> {
    canvas: &'c mut dyn Canvas,
    origin: (f64, f64),
    size: (u32, u32),
}

impl<'c> Region<'c> {
    /// The whole of `canvas`.
    pub fn whole(canvas: &'c mut dyn Canvas) -> Self {
        let size = canvas.size();
        Region {
            canvas,
            origin: (0.0, 0.0),
            size,
        }
    }

    /// Width and height of the region, pixels.
    pub fn size(&self) -> (u32, u32) {
        self.size
    }

    /// The rows `top..bottom` (pixels, clamped to the region) of this region, its full width.
    pub fn rows(&mut self, top: u32, bottom: u32) -> Region<'_> {
        let bottom = bottom.min(self.size.1);
        let top = top.min(bottom);
        Region {
            origin: (self.origin.0, self.origin.1 + f64::from(top)),
            size: (self.size.0, bottom - top),
            canvas: &mut *self.canvas,
        }
    }

    /// Cell (`row`, `col`) of this region cut into `rows` x `cols` cells of (nearly) equal size;
    /// cell edges fall on whole pixels.
    pub fn cell(&mut self, (row, col): (usize, usize), (rows, cols): (usize, usize)) -> Region<'_> {
        let edge =
            |k: usize, n: usize, len: u32| (u64::from(len) * k as u64 / n.max(1) as u64) as u32;
        let (x0, x1) = (
            edge(col, cols, self.size.0),
            edge(col + 1, cols, self.size.0),
        );
        let (y0, y1) = (
            edge(row, rows, self.size.1),
            edge(row + 1, rows, self.size.1),
        );
        Region {
            origin: (self.origin.0 + f64::from(x0), self.origin.1 + f64::from(y0)),
            size: (x1 - x0, y1 - y0),
            canvas: &mut *self.canvas,
        }
    }

    fn at(&self, (x, y): (f64, f64)) -> (f64, f64) {
        (x + self.origin.0, y + self.origin.1)
    }

    /// See [`Canvas::polyline`]; drawn at the picture's resolution, without the points that lie
    /// within a tenth of a pixel of the line through the others.
    pub fn polyline(&mut self, points: &[(f64, f64)], stroke: Stroke) {
        let moved: Vec<(f64, f64)> = points.iter().map(|&p| self.at(p)).collect();
        self.canvas
            .polyline(&simplified(&moved, simplify::TOLERANCE), stroke);
    }

    /// See [`Canvas::marked_polyline`]; simplified as [`Region::polyline`] is.
    pub fn marked_polyline(&mut self, points: &[(f64, f64)], stroke: Stroke, mark: &Mark<'_>) {
        let moved: Vec<(f64, f64)> = points.iter().map(|&p| self.at(p)).collect();
        self.canvas
            .marked_polyline(&simplified(&moved, simplify::TOLERANCE), stroke, mark);
    }

    /// See [`Canvas::marked_circle`].
    pub fn marked_circle(
        &mut self,
        centre: (f64, f64),
        radius: f64,
        fill: Option<Colour>,
        outline: Option<Stroke>,
        mark: &Mark<'_>,
    ) {
        let c = self.at(centre);
        self.canvas.marked_circle(c, radius, fill, outline, mark);
    }

    /// See [`Canvas::circle`].
    pub fn circle(
        &mut self,
        centre: (f64, f64),
        radius: f64,
        fill: Option<Colour>,
        outline: Option<Stroke>,
    ) {
        let c = self.at(centre);
        self.canvas.circle(c, radius, fill, outline);
    }

    /// See [`Canvas::rect`].
    pub fn rect(
        &mut self,
        corner: (f64, f64),
        size: (f64, f64),
        fill: Option<Colour>,
        outline: Option<Stroke>,
    ) {
        let c = self.at(corner);
        self.canvas.rect(c, size, fill, outline);
    }

    /// See [`Canvas::text`].
    pub fn text(&mut self, top_left: (f64, f64), size: f64, colour: Colour, text: &str) {
        let p = self.at(top_left);
        self.canvas.text(p, size, colour, text);
    }
}
